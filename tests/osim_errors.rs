//! The OpenSim reader on small hand-written documents: what it accepts, the semantics it
//! gives, and the errors it raises (each naming the element, its name, the object it is in,
//! the file and the line).

use aviator_neck::model::osim::{OsimError, ReadOptions, read_osim_str, read_osim_str_with};
use aviator_neck::model::{
    Function, JointKind, MotionType, MuscleKind, PathPointKind, Quadrant, WrapMethod, WrapShape,
};
use nalgebra::{Point3, UnitQuaternion, Vector3};

/// A pendulum on a pin with one DeGroote muscle; markers `@BODY@`, `@JOINTS@`, `@FORCES@`,
/// `@CONSTRAINTS@` and `@MODEL@` are places to insert test material.
const TEMPLATE: &str = r#"<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <Model name="pendulum">
    <Ground name="ground">
      <FrameGeometry name="frame_geometry"><socket_frame>..</socket_frame></FrameGeometry>
    </Ground>
    <gravity>0 -9.80665 0</gravity>
    @MODEL@
    <BodySet name="bodyset">
      <objects>
        <Body name="link">
          <mass>2</mass>
          <mass_center>0 -0.5 0</mass_center>
          <inertia>0.1 0.01 0.1 0 0 0</inertia>
          @BODY@
        </Body>
      </objects>
    </BodySet>
    <JointSet name="jointset">
      <objects>
        <PinJoint name="hinge">
          <socket_parent_frame>ground_offset</socket_parent_frame>
          <socket_child_frame>link_offset</socket_child_frame>
          <coordinates>
            <Coordinate name="theta">
              <default_value>0.1</default_value>
              <range>-3 3</range>
            </Coordinate>
          </coordinates>
          <frames>
            <PhysicalOffsetFrame name="ground_offset">
              <socket_parent>/ground</socket_parent>
              <translation>0 1 0</translation>
              <orientation>0 0 0</orientation>
            </PhysicalOffsetFrame>
            <PhysicalOffsetFrame name="link_offset">
              <socket_parent>/bodyset/link</socket_parent>
              <translation>0 0 0</translation>
              <orientation>0 0 0</orientation>
            </PhysicalOffsetFrame>
          </frames>
        </PinJoint>
        @JOINTS@
      </objects>
    </JointSet>
    <ConstraintSet name="constraintset">
      <objects>
        @CONSTRAINTS@
      </objects>
    </ConstraintSet>
    <ForceSet name="forceset">
      <objects>
        <DeGrooteFregly2016Muscle name="m1">
          <max_isometric_force>100</max_isometric_force>
          <optimal_fiber_length>0.1</optimal_fiber_length>
          <tendon_slack_length>0.2</tendon_slack_length>
          <GeometryPath name="geometrypath">
            <PathPointSet>
              <objects>
                <PathPoint name="origin">
                  <socket_parent_frame>/ground</socket_parent_frame>
                  <location>0.1 1 0</location>
                </PathPoint>
                <PathPoint name="insertion">
                  <socket_parent_frame>/bodyset/link</socket_parent_frame>
                  <location>0.05 -0.3 0</location>
                </PathPoint>
              </objects>
            </PathPointSet>
          </GeometryPath>
        </DeGrooteFregly2016Muscle>
        @FORCES@
      </objects>
    </ForceSet>
  </Model>
</OpenSimDocument>
"#;

/// The template with the markers replaced (unlisted markers removed).
fn doc(inserts: &[(&str, &str)]) -> String {
    let mut s = TEMPLATE.to_string();
    for (marker, text) in inserts {
        s = s.replace(marker, text);
    }
    for marker in ["@BODY@", "@JOINTS@", "@FORCES@", "@CONSTRAINTS@", "@MODEL@"] {
        s = s.replace(marker, "");
    }
    s
}

/// 1-based line of the first occurrence of `needle`.
fn line_of(text: &str, needle: &str) -> u32 {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in text"));
    text[..at].matches('\n').count() as u32 + 1
}

fn site_of(e: &OsimError) -> &aviator_neck::model::osim::Site {
    match e {
        OsimError::NotAModel { site, .. }
        | OsimError::Unsupported { site, .. }
        | OsimError::BadValue { site, .. }
        | OsimError::Missing { site, .. }
        | OsimError::UnresolvedSocket { site, .. }
        | OsimError::Invalid { site, .. } => site,
        other => panic!("no site in {other}"),
    }
}

#[test]
fn the_template_reads_with_opensim_semantics_and_defaults() {
    let m = read_osim_str(&doc(&[]), "pendulum.osim").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.bodies.len(), 2);
    let j = &m.joints[0];
    assert_eq!((j.parent, j.child), (0, 1));
    assert_eq!(j.x_parent_p.translation.vector, Vector3::new(0.0, 1.0, 0.0));
    let JointKind::Custom {
        rotations,
        translations,
    } = &j.kind
    else {
        panic!("a pin is a custom joint")
    };
    // PinJoint: rotation about z, driven 1:1 by its coordinate.
    assert_eq!(rotations[0].axis.into_inner(), Vector3::z());
    assert_eq!(rotations[0].coordinates, vec![0]);
    assert_eq!(rotations[0].function, Function::identity());
    for a in rotations[1..].iter().chain(translations.iter()) {
        assert!(a.coordinates.is_empty());
        assert_eq!(a.function, Function::Constant(0.0));
    }
    let c = &m.coordinates[0];
    assert_eq!((c.default_value, c.range), (0.1, [-3.0, 3.0]));
    // OpenSim's Coordinate defaults.
    assert!(!c.clamped && !c.locked);
    assert_eq!(c.motion_type, MotionType::Rotational);
    let mu = &m.muscles[0];
    assert_eq!(mu.kind, MuscleKind::DeGrooteFregly2016);
    // DeGrooteFregly2016Muscle defaults.
    assert_eq!(mu.activation_time_constant, 0.015);
    assert_eq!(mu.deactivation_time_constant, 0.060);
    assert_eq!(mu.minimum_activation, 0.0);
    assert_eq!(mu.max_contraction_velocity, 10.0);
    assert_eq!(mu.pennation_angle_at_optimal, 0.0);
    assert_eq!(mu.path[1].body, 1);
}

#[test]
fn an_unknown_element_is_an_error_naming_it_its_owner_and_line() {
    let text = doc(&[("@BODY@", "<Frobnicator name=\"fro\">1</Frobnicator>")]);
    let e = read_osim_str(&text, "pendulum.osim").unwrap_err();
    let OsimError::Unsupported { site, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(site.element, "Frobnicator");
    assert_eq!(site.name, "fro");
    assert_eq!(site.within, "Body \"link\"");
    assert_eq!(site.file, "pendulum.osim");
    assert_eq!(site.line, line_of(&text, "<Frobnicator"));
    let message = e.to_string();
    assert!(
        message.starts_with(&format!("pendulum.osim:{}:", site.line)),
        "{message}"
    );
    assert!(
        message.contains("<Frobnicator name=\"fro\"> in Body \"link\""),
        "{message}"
    );
}

#[test]
fn unknown_forces_joints_and_constraints_are_errors_unless_switched_off() {
    let limit = "<PointActuator name=\"lim\"><appliesForce>{}</appliesForce>\
                 <body>b</body></PointActuator>";
    let on = doc(&[("@FORCES@", &limit.replace("{}", "true"))]);
    let e = read_osim_str(&on, "f.osim").unwrap_err();
    assert!(matches!(e, OsimError::Unsupported { .. }), "{e}");
    assert_eq!(site_of(&e).element, "PointActuator");
    assert_eq!(site_of(&e).line, line_of(&on, "<PointActuator"));
    // Switched off, it applies no force: skipped and listed.
    let off = doc(&[("@FORCES@", &limit.replace("{}", "false"))]);
    let (_, report) = read_osim_str_with(&off, "f.osim", &ReadOptions::default()).unwrap();
    assert!(
        report
            .skipped
            .iter()
            .any(|s| s.element == "PointActuator" && s.name == "lim")
    );
    // A CoordinateLimitForce is read (not applied); its coordinate must exist.
    let clf = "<CoordinateLimitForce name=\"lim\"><coordinate>@C@</coordinate>\
               </CoordinateLimitForce>";
    let m = read_osim_str(
        &doc(&[("@FORCES@", &clf.replace("@C@", "theta"))]),
        "f.osim",
    )
    .unwrap();
    assert_eq!(m.unapplied_forces.len(), 1);
    assert!(m.require_applied_forces().is_err());
    let e = read_osim_str(
        &doc(&[("@FORCES@", &clf.replace("@C@", "nothing"))]),
        "f.osim",
    )
    .unwrap_err();
    assert!(
        matches!(&e, OsimError::UnresolvedSocket { path, .. } if path == "nothing"),
        "{e}"
    );
    let ball = doc(&[("@JOINTS@", "<BallJoint name=\"ball\"/>")]);
    let e = read_osim_str(&ball, "j.osim").unwrap_err();
    assert_eq!(
        (site_of(&e).element.as_str(), site_of(&e).name.as_str()),
        ("BallJoint", "ball")
    );
    let weld = doc(&[("@CONSTRAINTS@", "<WeldConstraint name=\"w\"/>")]);
    let e = read_osim_str(&weld, "c.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "WeldConstraint");
    assert_eq!(site_of(&e).line, line_of(&weld, "<WeldConstraint"));
}

#[test]
fn malformed_numbers_name_the_property_and_its_owner() {
    for (bad, tag) in [
        ("<mass>2</mass>", "<mass>2.0.1</mass>"),
        ("<mass>2</mass>", "<mass>NaN</mass>"),
        (
            "<inertia>0.1 0.01 0.1 0 0 0</inertia>",
            "<inertia>0.1 0.01 0.1 0 0</inertia>",
        ),
        ("<range>-3 3</range>", "<range>-3 three</range>"),
        (
            "<location>0.05 -0.3 0</location>",
            "<location>0.05, -0.3, 0</location>",
        ),
    ] {
        let text = doc(&[]).replace(bad, tag);
        let e = read_osim_str(&text, "n.osim").unwrap_err();
        let OsimError::BadValue { site, text: t, .. } = &e else {
            panic!("{tag}: {e}")
        };
        assert_eq!(site.line, line_of(&text, tag), "{tag}");
        assert!(tag.contains(t.as_str()), "{tag}: {t}");
        assert!(!site.within.is_empty(), "{tag}: names its owner");
    }
    let text = doc(&[]).replace("<mass>2</mass>", "<mass>-2</mass>");
    assert!(matches!(
        read_osim_str(&text, "n.osim"),
        Err(OsimError::Invalid { .. })
    ));
}

#[test]
fn a_missing_socket_target_is_an_error_with_the_path() {
    let text = doc(&[]).replace(
        "<socket_parent>/bodyset/link</socket_parent>",
        "<socket_parent>/bodyset/lnk</socket_parent>",
    );
    let e = read_osim_str(&text, "s.osim").unwrap_err();
    let OsimError::UnresolvedSocket { site, path, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(path, "/bodyset/lnk");
    assert_eq!(site.element, "socket_parent");
    assert_eq!(site.within, "PhysicalOffsetFrame \"link_offset\"");
    assert_eq!(site.line, line_of(&text, "/bodyset/lnk"));

    let text = doc(&[]).replace(
        "<socket_child_frame>link_offset</socket_child_frame>",
        "<socket_child_frame>nowhere</socket_child_frame>",
    );
    let e = read_osim_str(&text, "s.osim").unwrap_err();
    assert!(
        matches!(&e, OsimError::UnresolvedSocket { path, .. } if path == "nowhere"),
        "{e}"
    );
    assert_eq!(site_of(&e).within, "PinJoint \"hinge\"");

    let text = doc(&[]).replace(
        "<socket_parent_frame>/bodyset/link</socket_parent_frame>",
        "<socket_parent_frame>/bodyset/arm</socket_parent_frame>",
    );
    let e = read_osim_str(&text, "s.osim").unwrap_err();
    assert_eq!(site_of(&e).within, "PathPoint \"insertion\"");

    let coupler = "<CoordinateCouplerConstraint name=\"cc\">\
        <coupled_coordinates_function><LinearFunction><coefficients>1 0</coefficients>\
        </LinearFunction></coupled_coordinates_function>\
        <independent_coordinate_names>phi</independent_coordinate_names>\
        <dependent_coordinate_name>theta</dependent_coordinate_name>\
        </CoordinateCouplerConstraint>";
    let e = read_osim_str(&doc(&[("@CONSTRAINTS@", coupler)]), "s.osim").unwrap_err();
    assert!(
        matches!(&e, OsimError::UnresolvedSocket { path, target: "coordinate", .. } if path == "phi"),
        "{e}"
    );
}

#[test]
fn malformed_xml_and_old_documents_are_rejected_with_a_position() {
    let text = doc(&[]).replace("</Body>", "</Bdy>");
    let e = read_osim_str(&text, "x.osim").unwrap_err();
    let OsimError::Xml { line, file, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(file, "x.osim");
    assert_eq!(*line, line_of(&text, "</Bdy>"));
    let old = doc(&[]).replace("Version=\"40000\"", "Version=\"30000\"");
    let e = read_osim_str(&old, "x.osim").unwrap_err();
    assert!(matches!(e, OsimError::NotAModel { .. }), "{e}");
    assert!(e.to_string().contains("30000"));
    let e = read_osim_str("<Model name=\"m\"/>", "x.osim").unwrap_err();
    assert!(matches!(e, OsimError::NotAModel { .. }), "{e}");
}

#[test]
fn display_only_elements_are_skipped_and_listed() {
    let mesh = "<attached_geometry><Mesh name=\"bone\"><mesh_file>bone.vtp</mesh_file>\
                <Appearance><color>1 1 1</color></Appearance></Mesh></attached_geometry>";
    let text = doc(&[("@BODY@", mesh)]);
    let (m, report) = read_osim_str_with(&text, "d.osim", &ReadOptions::default()).unwrap();
    assert_eq!(m.bodies[1].mass, 2.0);
    let s = report
        .skipped
        .iter()
        .find(|s| s.element == "attached_geometry")
        .unwrap();
    assert_eq!(s.name, "link");
    assert_eq!(s.line, line_of(&text, "<attached_geometry"));
    assert!(report.skipped.iter().any(|s| s.element == "FrameGeometry"));
}

#[test]
fn joints_are_put_in_topological_order_whatever_the_file_order() {
    // A second link hung on the first, its joint listed before the first link's.
    let body = "</Body><Body name=\"link2\"><mass>1</mass></Body><Body name=\"x\"><mass>0</mass>";
    let joints = "<WeldJoint name=\"weld_x\"><socket_parent_frame>/bodyset/link2\
        </socket_parent_frame><socket_child_frame>/bodyset/x</socket_child_frame></WeldJoint>";
    let text = doc(&[("@BODY@", body), ("@JOINTS@", joints)]).replace(
        "<PinJoint name=\"hinge\">",
        "<PinJoint name=\"knee\"><socket_parent_frame>/bodyset/link</socket_parent_frame>\
         <socket_child_frame>/bodyset/link2</socket_child_frame><coordinates>\
         <Coordinate name=\"phi\"/></coordinates></PinJoint><PinJoint name=\"hinge\">",
    );
    let m = read_osim_str(&text, "t.osim").unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = m.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["hinge", "knee", "weld_x"]);
    let bodies: Vec<&str> = m.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(bodies, ["ground", "link", "link2", "x"]);
    let coords: Vec<&str> = m.coordinates.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(coords, ["theta", "phi"]);
    assert_eq!(m.coordinates[1].joint, 1);
    assert_eq!(
        m.coordinates[1].range,
        [-10.0, 10.0],
        "OpenSim's default range"
    );
    for (k, j) in m.joints.iter().enumerate() {
        assert_eq!(j.child, k + 1);
        assert!(j.parent <= k);
    }
}

#[test]
fn bodies_without_joints_loops_and_reversed_joints_are_errors() {
    let lonely = doc(&[("@BODY@", "</Body><Body name=\"lonely\"><mass>1</mass>")]);
    let e = read_osim_str(&lonely, "t.osim").unwrap_err();
    assert_eq!(site_of(&e).name, "lonely");
    assert!(e.to_string().contains("no joint"), "{e}");
    let second_parent = doc(&[(
        "@JOINTS@",
        "<WeldJoint name=\"again\"><socket_parent_frame>/ground</socket_parent_frame>\
         <socket_child_frame>/bodyset/link</socket_child_frame></WeldJoint>",
    )]);
    let e = read_osim_str(&second_parent, "t.osim").unwrap_err();
    assert_eq!(site_of(&e).name, "again");
    assert!(e.to_string().contains("loops"), "{e}");
    let reversed = doc(&[(
        "@JOINTS@",
        "<WeldJoint name=\"r\"><socket_parent_frame>/bodyset/link</socket_parent_frame>\
         <socket_child_frame>/ground</socket_child_frame></WeldJoint>",
    )]);
    let e = read_osim_str(&reversed, "t.osim").unwrap_err();
    assert!(matches!(e, OsimError::Unsupported { .. }), "{e}");
}

const CUSTOM: &str =
    r#"</Body><Body name="slider"><mass>1</mass></Body><Body name="b3"><mass>1</mass>"#;

/// A CustomJoint ground → slider with the given SpatialTransform body.
fn custom(transform: &str, coords: &str) -> String {
    let joint = format!(
        "<CustomJoint name=\"cj\"><socket_parent_frame>/ground</socket_parent_frame>\
         <socket_child_frame>/bodyset/slider</socket_child_frame>\
         <coordinates>{coords}</coordinates><SpatialTransform>{transform}</SpatialTransform>\
         </CustomJoint><WeldJoint name=\"w3\"><socket_parent_frame>frame_a\
         </socket_parent_frame><socket_child_frame>/bodyset/b3</socket_child_frame><frames>\
         <PhysicalOffsetFrame name=\"frame_a\"><socket_parent>../frame_b</socket_parent>\
         <translation>1 0 0</translation><orientation>0 0 1.5707963267948966</orientation>\
         </PhysicalOffsetFrame><PhysicalOffsetFrame name=\"frame_b\">\
         <socket_parent>/bodyset/slider</socket_parent><translation>0 2 0</translation>\
         <orientation>1.5707963267948966 0 0</orientation></PhysicalOffsetFrame></frames>\
         </WeldJoint>"
    );
    doc(&[("@BODY@", CUSTOM), ("@JOINTS@", &joint)])
}

#[test]
fn custom_joint_functions_defaults_and_chained_frames() {
    let transform = r#"
        <TransformAxis name="rotation1"><coordinates>s</coordinates><axis>2 0 0</axis>
          <MultiplierFunction name="function"><function><SimmSpline>
            <x>0 1 2 3</x><y>0 0.5 0.7 2</y></SimmSpline></function><scale>2</scale>
          </MultiplierFunction></TransformAxis>
        <TransformAxis name="translation1"><coordinates>s</coordinates><axis>1 0 0</axis>
        </TransformAxis>
        <TransformAxis name="translation2"><axis>0 1 0</axis>
          <Constant name="function"><value>0.25</value></Constant></TransformAxis>"#;
    let text = custom(transform, "<Coordinate name=\"s\"/>");
    let m = read_osim_str(&text, "c.osim").unwrap_or_else(|e| panic!("{e}"));
    let j = m.joints.iter().find(|j| j.name == "cj").unwrap();
    let JointKind::Custom {
        rotations,
        translations,
    } = &j.kind
    else {
        panic!()
    };
    // The axis is normalised; the multiplier wraps the spline.
    assert_eq!(rotations[0].axis.into_inner(), Vector3::x());
    assert!(matches!(
        &rotations[0].function,
        Function::Multiplier { scale, inner } if *scale == 2.0
            && matches!(**inner, Function::SimmSpline { .. })
    ));
    assert!((rotations[0].function.value(2.0) - 1.4).abs() < 1e-12);
    // Missing rotation axes default to y and z, constant 0 (OpenSim's SpatialTransform).
    assert_eq!(rotations[1].axis.into_inner(), Vector3::y());
    assert_eq!(rotations[2].function, Function::Constant(0.0));
    // A TransformAxis without a function is the identity of its coordinate.
    assert_eq!(translations[0].function, Function::identity());
    assert_eq!(translations[1].function, Function::Constant(0.25));
    assert_eq!(
        m.coordinates[m.coordinate_index("s").unwrap()].motion_type,
        MotionType::Coupled
    );
    // w3's parent frame_a sits on frame_b, which sits on slider: poses compose.
    let w = m.joints.iter().find(|j| j.name == "w3").unwrap();
    assert_eq!(m.bodies[w.parent].name, "slider");
    let half_pi = std::f64::consts::FRAC_PI_2;
    let r_b = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), half_pi);
    let r_a = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), half_pi);
    let p = w.x_parent_p * Point3::new(0.0, 0.0, 0.0);
    let expected = Vector3::new(0.0, 2.0, 0.0) + r_b * Vector3::new(1.0, 0.0, 0.0);
    assert!((p.coords - expected).norm() < 1e-12);
    assert!(w.x_parent_p.rotation.angle_to(&(r_b * r_a)) < 1e-12);
}

#[test]
fn custom_joint_errors() {
    let collinear = r#"<TransformAxis name="rotation1"><coordinates>s</coordinates>
        <axis>1 0 0</axis></TransformAxis>
        <TransformAxis name="rotation2"><axis>2 0 0</axis></TransformAxis>"#;
    let e = read_osim_str(&custom(collinear, "<Coordinate name=\"s\"/>"), "c.osim").unwrap_err();
    assert!(e.to_string().contains("collinear"), "{e}");
    assert_eq!(site_of(&e).element, "SpatialTransform");

    let unused = r#"<TransformAxis name="rotation1"><coordinates>s</coordinates>
        <axis>1 0 0</axis></TransformAxis>"#;
    let e = read_osim_str(
        &custom(unused, "<Coordinate name=\"s\"/><Coordinate name=\"u\"/>"),
        "c.osim",
    )
    .unwrap_err();
    assert_eq!(site_of(&e).name, "u");

    let bad_knots = r#"<TransformAxis name="rotation1"><coordinates>s</coordinates>
        <axis>1 0 0</axis><SimmSpline name="function"><x>0 2 1</x><y>0 1 2</y></SimmSpline>
        </TransformAxis>"#;
    let text = custom(bad_knots, "<Coordinate name=\"s\"/>");
    let e = read_osim_str(&text, "c.osim").unwrap_err();
    assert!(e.to_string().contains("increasing"), "{e}");
    assert_eq!(site_of(&e).line, line_of(&text, "<x>0 2 1</x>"));

    let gcv = r#"<TransformAxis name="rotation1"><coordinates>s</coordinates>
        <axis>1 0 0</axis><GCVSpline name="function"/></TransformAxis>"#;
    let e = read_osim_str(&custom(gcv, "<Coordinate name=\"s\"/>"), "c.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "GCVSpline");
}

#[test]
fn conditional_and_moving_path_points() {
    let points = r#"
        <ConditionalPathPoint name="via">
          <socket_parent_frame>/bodyset/link</socket_parent_frame>
          <location>0 -0.1 0</location>
          <socket_coordinate>/jointset/hinge/theta</socket_coordinate>
          <range>-0.5 1</range>
        </ConditionalPathPoint>
        <MovingPathPoint name="slide">
          <socket_parent_frame>/bodyset/link</socket_parent_frame>
          <socket_x_coordinate>/jointset/hinge/theta</socket_x_coordinate>
          <socket_y_coordinate>theta</socket_y_coordinate>
          <socket_z_coordinate>/jointset/hinge/theta</socket_z_coordinate>
          <x_location><LinearFunction><coefficients>2 1</coefficients></LinearFunction></x_location>
          <y_location><PiecewiseLinearFunction><x>0 1</x><y>0 -1</y></PiecewiseLinearFunction></y_location>
          <z_location><Constant><value>0.3</value></Constant></z_location>
        </MovingPathPoint>
        <PathPoint name="insertion">"#;
    let text = doc(&[]).replace("<PathPoint name=\"insertion\">", points);
    let m = read_osim_str(&text, "p.osim").unwrap_or_else(|e| panic!("{e}"));
    let path = &m.muscles[0].path;
    assert_eq!(path.len(), 4);
    assert_eq!(
        path[1].kind,
        PathPointKind::Conditional {
            coordinate: 0,
            range: [-0.5, 1.0]
        }
    );
    let PathPointKind::Moving {
        location,
        coordinates,
    } = &path[2].kind
    else {
        panic!()
    };
    assert_eq!(*coordinates, [0, 0, 0]);
    assert_eq!(location[0].value(0.5), 2.0);
    // At the default pose (theta = 0.1): (2·0.1 + 1, −0.1, 0.3).
    assert!((path[2].location - Vector3::new(1.2, -0.1, 0.3)).norm() < 1e-12);
    let wrong = text.replace(
        "<socket_coordinate>/jointset/hinge/theta</socket_coordinate>",
        "<socket_coordinate>/jointset/hinge/phi</socket_coordinate>",
    );
    let e = read_osim_str(&wrong, "p.osim").unwrap_err();
    assert!(
        matches!(
            &e,
            OsimError::UnresolvedSocket {
                target: "coordinate",
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(site_of(&e).within, "ConditionalPathPoint \"via\"");
}

#[test]
fn muscle_defaults_per_class_and_unimplemented_degroote_variants() {
    let millard = doc(&[]).replace("DeGrooteFregly2016Muscle", "Millard2012EquilibriumMuscle");
    let m = read_osim_str(&millard, "m.osim").unwrap();
    let mu = &m.muscles[0];
    assert_eq!(
        (
            mu.activation_time_constant,
            mu.deactivation_time_constant,
            mu.minimum_activation
        ),
        (0.010, 0.040, 0.01)
    );
    let thelen = doc(&[]).replace("DeGrooteFregly2016Muscle", "Thelen2003Muscle");
    let mu = read_osim_str(&thelen, "m.osim").unwrap().muscles[0].clone();
    assert_eq!(
        (
            mu.activation_time_constant,
            mu.deactivation_time_constant,
            mu.kind
        ),
        (0.015, 0.050, MuscleKind::Thelen2003)
    );
    let widened = doc(&[]).replace(
        "<max_isometric_force>100</max_isometric_force>",
        "<max_isometric_force>100</max_isometric_force>\
         <active_force_width_scale>1.5</active_force_width_scale><min_control>0.02</min_control>",
    );
    let e = read_osim_str(&widened, "m.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "active_force_width_scale");
    let floor = widened.replace(
        "<active_force_width_scale>1.5",
        "<active_force_width_scale>1",
    );
    assert_eq!(
        read_osim_str(&floor, "m.osim").unwrap().muscles[0].minimum_activation,
        0.02
    );
    let no_force = doc(&[]).replace("<max_isometric_force>100</max_isometric_force>", "");
    let e = read_osim_str(&no_force, "m.osim").unwrap_err();
    assert!(matches!(&e, OsimError::Missing { missing, .. } if missing == "max_isometric_force"));
    let one_point = doc(&[]).replace(
        "<PathPoint name=\"origin\">\n                  <socket_parent_frame>/ground</socket_parent_frame>\n                  <location>0.1 1 0</location>\n                </PathPoint>",
        "",
    );
    let e = read_osim_str(&one_point, "m.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "GeometryPath");
}

#[test]
fn wrap_objects_and_path_wraps_are_read_and_unsupported_ones_named() {
    let cylinder = "<WrapObjectSet name=\"wrapobjectset\"><objects><WrapCylinder name=\"cyl\">\
        <translation>0 -0.1 0</translation><quadrant>-x</quadrant>\
        <radius>0.02</radius></WrapCylinder></objects><groups/></WrapObjectSet>";
    let path_wrap = "</PathPointSet><PathWrapSet><objects><PathWrap name=\"pw\">\
        <wrap_object>cyl</wrap_object><method>midpoint</method><range>1 2</range></PathWrap>\
        </objects></PathWrapSet>";
    let text = doc(&[("@BODY@", cylinder)]).replacen("</PathPointSet>", path_wrap, 1);
    let m = read_osim_str(&text, "w.osim").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.wrapping.surfaces.len(), 1);
    let s = &m.wrapping.surfaces[0];
    assert_eq!((s.name.as_str(), s.body, s.active), ("cyl", 1, true));
    assert_eq!(s.quadrant, Quadrant { axis: 0, sign: -1 });
    assert_eq!(s.x_body_surface.translation.vector.y, -0.1);
    // OpenSim's default length, 1 m.
    assert_eq!(
        s.shape,
        WrapShape::Cylinder {
            radius: 0.02,
            length: 1.0
        }
    );
    let w = &m.wrapping.path_wraps[0];
    assert_eq!((w.muscle, w.surface, w.range), (0, 0, [1, 2]));
    assert_eq!(w.method, WrapMethod::Midpoint);
    // An unknown surface, a range beyond the path, an unsupported shape and method.
    let e = read_osim_str(
        &text.replace("<wrap_object>cyl", "<wrap_object>nothing"),
        "w.osim",
    )
    .unwrap_err();
    assert!(
        matches!(&e, OsimError::UnresolvedSocket { path, .. } if path == "nothing"),
        "{e}"
    );
    let e = read_osim_str(&text.replace("<range>1 2", "<range>1 3"), "w.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "PathWrap");
    let e = read_osim_str(&text.replace("midpoint", "axial"), "w.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "method");
    let torus = doc(&[(
        "@BODY@",
        &cylinder.replace("WrapCylinder", "WrapDoubleCylinderObst"),
    )]);
    let e = read_osim_str(&torus, "w.osim").unwrap_err();
    assert_eq!(site_of(&e).element, "WrapDoubleCylinderObst");
    assert_eq!(site_of(&e).name, "cyl");
    assert!(e.to_string().contains("ignore_wrapping"), "{e}");
    // Ignored: surfaces and path wraps left out and listed.
    let options = ReadOptions {
        ignore_wrapping: true,
        ..Default::default()
    };
    let (m, report) = read_osim_str_with(&torus, "w.osim", &options).unwrap();
    assert!(m.wrapping.surfaces.is_empty());
    assert!(report.skipped.iter().any(|s| s.name == "cyl"));
    let (m, report) = read_osim_str_with(&text, "w.osim", &options).unwrap();
    assert!(m.wrapping.is_empty());
    assert!(report.skipped.iter().any(|s| s.element == "PathWrap"));
    // An inactive surface is kept, marked inactive (OpenSim skips it when wrapping).
    let inactive = text.replace("<radius>", "<active>false</active><radius>");
    let m = read_osim_str(&inactive, "w.osim").unwrap();
    assert!(!m.wrapping.surfaces[0].active);
}
