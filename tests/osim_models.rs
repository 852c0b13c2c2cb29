//! The OpenSim reader on the two elbow models in `data/`: arm26 (CC BY 3.0; the
//! OpenSim team after Holzbaur et al. 2005) and MoBL-ARMS 41 (Saul et al. 2015, McFarland et
//! al. 2019; BSD-3-Clause, non-commercial), checked against their CSV tables. Both have
//! wrapping surfaces: arm26's cylinders and ellipsoids are read; MoBL-ARMS's whole file is read
//! too, with its `WrapTorus` surfaces, and its `Ligament`s and `CoordinateLimitForce`s, which are
//! carried but not applied (refused where a model is put to use).

use std::collections::HashMap;

use aviator_neck::model::osim::{ReadOptions, read_osim_file, read_osim_str_with};
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::{
    Function, JointKind, Model, MuscleKind, PathPointKind, UnappliedForceKind, WrapShape,
};
use nalgebra::Vector3;

fn table(folder: PackagedModel, name: &str) -> Vec<HashMap<String, String>> {
    let path = folder.csv(name);
    let mut reader = csv::Reader::from_path(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
    let headers = reader.headers().unwrap().clone();
    reader
        .records()
        .map(|r| {
            let r = r.unwrap();
            headers
                .iter()
                .zip(r.iter())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect()
        })
        .collect()
}

fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key]
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("{key} = {:?}", row[key]))
}

fn nums(text: &str) -> Vec<f64> {
    text.split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

fn last_segment(path: &str) -> &str {
    path.rsplit('/').next().unwrap()
}

fn line_of(text: &str, needle: &str) -> u32 {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle} not in text"));
    text[..at].matches('\n').count() as u32 + 1
}

/// Checks bodies and joints of `m` against the bodies and joints tables of `folder`.
fn check_bodies_and_joints(m: &Model, folder: PackagedModel, prefix: &str) {
    for r in &table(folder, &format!("{prefix}_bodies.csv")) {
        let b = &m.bodies[m.body_index(&r["body"]).expect(&r["body"])];
        assert_eq!(b.mass, num(r, "mass_kg"), "{}", b.name);
        let com = Vector3::new(num(r, "com_x_m"), num(r, "com_y_m"), num(r, "com_z_m"));
        assert_eq!(b.com, com, "{}", b.name);
        assert_eq!(b.inertia[(0, 0)], num(r, "Ixx_kgm2"));
        assert_eq!(b.inertia[(1, 2)], num(r, "Iyz_kgm2"));
        assert_eq!(b.inertia[(2, 1)], num(r, "Iyz_kgm2"));
    }
    for r in &table(folder, &format!("{prefix}_joints.csv")) {
        let j = m
            .joints
            .iter()
            .find(|j| j.name == r["joint"])
            .expect(&r["joint"]);
        assert_eq!(m.bodies[j.parent].name, last_segment(&r["parent_body"]));
        assert_eq!(m.bodies[j.child].name, last_segment(&r["child_body"]));
        let t = nums(&r["parent_offset_translation_m"]);
        assert_eq!(
            j.x_parent_p.translation.vector,
            Vector3::new(t[0], t[1], t[2])
        );
        if r["type"] == "WeldJoint" {
            assert_eq!(j.kind, JointKind::Weld);
            continue;
        }
        let JointKind::Custom {
            rotations,
            translations,
        } = &j.kind
        else {
            panic!("{}", j.name)
        };
        let name = r["transform_axis"].as_str();
        let k: usize = name[name.len() - 1..].parse().unwrap();
        let axis = if name.starts_with("rotation") {
            &rotations[k - 1]
        } else {
            &translations[k - 1]
        };
        let a = nums(&r["axis"]);
        let a = Vector3::new(a[0], a[1], a[2]);
        assert!(
            (axis.axis.into_inner() - a.normalize()).norm() < 1e-15,
            "{} {name}",
            j.name
        );
        let c = &m.coordinates[axis.coordinates[0]];
        assert_eq!(c.name, r["coordinate"], "{} {name}", j.name);
        assert_eq!(c.default_value, num(r, "coord_default_rad"), "{}", c.name);
        let range = nums(&r["coord_range"]);
        assert_eq!(c.range, [range[0], range[1]], "{}", c.name);
        assert_eq!(c.locked, r["coord_locked"] == "true", "{}", c.name);
    }
    for (k, j) in m.joints.iter().enumerate() {
        assert_eq!(j.child, k + 1, "topological numbering");
        assert!(j.parent <= k);
    }
}

/// Checks the muscles listed in the tables of `folder` (parameters and path points).
fn check_muscles(m: &Model, folder: PackagedModel, prefix: &str, kind: MuscleKind) {
    let rows = table(folder, &format!("{prefix}_muscles.csv"));
    assert!(!rows.is_empty());
    for r in &rows {
        let mu = &m.muscles[m.muscle_index(&r["muscle"]).expect(&r["muscle"])];
        assert_eq!(mu.kind, kind);
        assert_eq!(mu.max_isometric_force, num(r, "max_isometric_force_N"));
        assert_eq!(mu.optimal_fiber_length, num(r, "optimal_fiber_length_m"));
        assert_eq!(mu.tendon_slack_length, num(r, "tendon_slack_length_m"));
        assert_eq!(
            mu.pennation_angle_at_optimal,
            num(r, "pennation_angle_at_optimal_rad")
        );
        assert_eq!(
            mu.max_contraction_velocity,
            num(r, "max_contraction_velocity_lo_per_s")
        );
        assert_eq!(
            mu.path.len(),
            num(r, "n_path_points") as usize,
            "{}",
            mu.name
        );
    }
    for r in &table(folder, &format!("{prefix}_muscle_path_points.csv")) {
        let mu = &m.muscles[m.muscle_index(&r["muscle"]).unwrap()];
        let order: usize = r["order"].parse().unwrap();
        let p = &mu.path[order - 1];
        assert_eq!(p.name, r["point_name"], "{} {order}", mu.name);
        assert_eq!(m.bodies[p.body].name, r["body"], "{} {order}", mu.name);
        match (r["point_type"].as_str(), &p.kind) {
            ("PathPoint", PathPointKind::Fixed) => {}
            ("ConditionalPathPoint", PathPointKind::Conditional { coordinate, range }) => {
                // extra: "coordinate=/jointset/elbow/elbow_flexion; range=0 0.813149"
                let extra: HashMap<&str, &str> = r["extra"]
                    .split(';')
                    .filter_map(|kv| kv.trim().split_once('='))
                    .collect();
                assert_eq!(
                    m.coordinates[*coordinate].name,
                    last_segment(extra["coordinate"])
                );
                let want = nums(extra["range"]);
                assert_eq!(range, &[want[0], want[1]]);
            }
            (
                "MovingPathPoint",
                PathPointKind::Moving {
                    location,
                    coordinates,
                },
            ) => {
                // The stored location is the functions' value at the default pose.
                for k in 0..3 {
                    let q = m.coordinates[coordinates[k]].default_value;
                    assert_eq!(p.location[k], location[k].value(q), "{} {order}", mu.name);
                }
                continue;
            }
            (t, kind) => panic!("{} {order}: {t} read as {kind:?}", mu.name),
        }
        let loc = Vector3::new(num(r, "x_m"), num(r, "y_m"), num(r, "z_m"));
        assert_eq!(p.location, loc, "{} {order}", mu.name);
    }
}

#[test]
fn arm26_reads_with_its_wrap_objects_as_its_table_lists_them() {
    let m = read_osim_file(&PackagedModel::Arm26.osim()).unwrap_or_else(|e| panic!("{e}"));
    let wraps = table(PackagedModel::Arm26, "arm26_wrap_objects.csv");
    assert_eq!(m.wrapping.surfaces.len(), wraps.len());
    for w in &wraps {
        let s = m
            .wrapping
            .surfaces
            .iter()
            .find(|s| s.name == w["wrap_object"])
            .unwrap_or_else(|| panic!("{}", w["wrap_object"]));
        assert_eq!(m.bodies[s.body].name, w["body"]);
        let t = nums(&w["translation_m"]);
        assert_eq!(
            s.x_body_surface.translation.vector,
            Vector3::new(t[0], t[1], t[2])
        );
        let kind = match s.shape {
            WrapShape::Cylinder { .. } => "WrapCylinder",
            WrapShape::Sphere { .. } => "WrapSphere",
            WrapShape::Ellipsoid { .. } => "WrapEllipsoid",
            WrapShape::Torus { .. } => "WrapTorus",
        };
        assert_eq!(kind, w["type"]);
    }
    // 7 PathWraps (docs/models.md §4.6), TRIlong's three in its PathWrapSet order.
    assert_eq!(m.wrapping.path_wraps.len(), 7);
    let tri = m.muscle_index("TRIlong").unwrap();
    let order: Vec<&str> = m
        .wrapping
        .of_muscle(tri)
        .map(|w| m.wrapping.surfaces[w.surface].name.as_str())
        .collect();
    assert_eq!(order, ["TRI", "TRIlonghh", "TRIlongglen"]);
}

#[test]
fn mobl_arms_reads_whole_with_its_tori_ligaments_and_limit_forces() {
    let path = PackagedModel::MoblArms41.osim();
    let m = read_osim_file(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.muscles.len(), 50);
    let count =
        |f: fn(&WrapShape) -> bool| m.wrapping.surfaces.iter().filter(|s| f(&s.shape)).count();
    // 49 cylinders, 4 spheres, 23 ellipsoids, 11 tori (grep of the file).
    assert_eq!(m.wrapping.surfaces.len(), 87);
    assert_eq!(count(|s| matches!(s, WrapShape::Cylinder { .. })), 49);
    assert_eq!(count(|s| matches!(s, WrapShape::Sphere { .. })), 4);
    assert_eq!(count(|s| matches!(s, WrapShape::Ellipsoid { .. })), 23);
    assert_eq!(count(|s| matches!(s, WrapShape::Torus { .. })), 11);
    let delt3 = &m.wrapping.surfaces[m
        .wrapping
        .surfaces
        .iter()
        .position(|s| s.name == "Delt3")
        .unwrap()];
    assert_eq!(
        delt3.shape,
        WrapShape::Torus {
            inner: 0.04,
            outer: 0.06
        }
    );
    let class = |c: &str| {
        m.unapplied_forces
            .iter()
            .filter(|f| f.kind.class() == c)
            .count()
    };
    assert_eq!((class("Ligament"), class("CoordinateLimitForce")), (4, 14));
    let elbow = m.coordinate_index("elbow_flexion").unwrap();
    let limit = m
        .unapplied_forces
        .iter()
        .find(|f| f.name == "elbow_flexion_ligaments")
        .unwrap();
    assert_eq!(
        limit.kind,
        UnappliedForceKind::CoordinateLimit {
            coordinate: elbow,
            upper_stiffness: 0.3037,
            upper_limit: 85.0,
            lower_stiffness: 100.0,
            lower_limit: 14.0,
            damping: 0.0,
            transition: 139.5813,
        }
    );
    let text = std::fs::read_to_string(&path).unwrap();
    let coracohum = m
        .unapplied_forces
        .iter()
        .find(|f| f.name == "coracohum")
        .unwrap();
    assert_eq!(
        coracohum.line,
        line_of(&text, "<Ligament name=\"coracohum\">")
    );
    let UnappliedForceKind::Ligament {
        path,
        path_wraps,
        resting_length,
        pcsa_force,
        force_length_curve,
    } = &coracohum.kind
    else {
        panic!("{coracohum:?}")
    };
    assert_eq!(path.len(), 2);
    assert_eq!(path_wraps.len(), 1);
    assert_eq!(m.wrapping.surfaces[path_wraps[0].surface].name, "LIGhh_s");
    assert_eq!((*resting_length, *pcsa_force), (0.0501, 1120.87));
    assert!((force_length_curve.value(1.1) - 0.07).abs() < 1e-12);
    // Put to use, the model is refused, its unapplied forces named; the pilot assembly (the
    // simulator's and the FMU's way in) refuses it so.
    let e = m.require_applied_forces().unwrap_err().to_string();
    assert!(
        e.contains("4 Ligament") && e.contains("14 CoordinateLimitForce") && e.contains("line"),
        "{e}"
    );
    let settings = aviator_neck::model::pilot::PilotSettings::default();
    let e = aviator_neck::model::pilot::assemble_pilot(&m, &settings).unwrap_err();
    assert!(e.to_string().contains("Ligament"), "{e}");
}

#[test]
fn arm26_reads_without_wrapping_and_matches_its_tables() {
    let path = PackagedModel::Arm26.osim();
    let text = std::fs::read_to_string(&path).unwrap();
    let options = ReadOptions {
        ignore_wrapping: true,
        ..Default::default()
    };
    let (m, report) =
        read_osim_str_with(&text, "arm26.osim", &options).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(m.bodies.len(), 4);
    assert_eq!(m.joints.len(), 3);
    assert_eq!(m.coordinates.len(), 2);
    assert!(m.couplers.is_empty() && m.bushings.is_empty());
    check_bodies_and_joints(&m, PackagedModel::Arm26, "arm26");
    check_muscles(&m, PackagedModel::Arm26, "arm26", MuscleKind::Thelen2003);
    // Thelen time constants are in the file here.
    for mu in &m.muscles {
        assert!(mu.activation_time_constant > 0.0 && mu.deactivation_time_constant > 0.0);
    }
    // 4 wrapping surfaces and 7 PathWraps (docs/models.md §4.6, the wrap table), all listed.
    let wraps = table(PackagedModel::Arm26, "arm26_wrap_objects.csv");
    for w in &wraps {
        assert!(
            report
                .skipped
                .iter()
                .any(|s| s.name == w["wrap_object"] && s.element == w["type"]),
            "{}",
            w["wrap_object"]
        );
    }
    assert_eq!(
        report
            .skipped
            .iter()
            .filter(|s| s.element == "PathWrap")
            .count(),
        7
    );
    // The elbow: r_elbow_flex in [0, 2.269] rad (docs/models.md §4.6).
    let elbow = &m.coordinates[m.coordinate_index("r_elbow_flex").unwrap()];
    assert!((elbow.range[1] - 2.269).abs() < 1e-3);
}

/// Removes every `<tag ...>...</tag>` block from the text.
fn without(text: &str, tag: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    let open = format!("<{tag} ");
    let close = format!("</{tag}>");
    while let Some(at) = rest.find(&open) {
        out.push_str(&rest[..at]);
        let end = at + rest[at..].find(&close).unwrap() + close.len();
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

#[test]
fn mobl_arms_without_ligaments_and_limit_forces_matches_its_tables() {
    let path = PackagedModel::MoblArms41.osim();
    let text = std::fs::read_to_string(&path).unwrap();
    let text = without(&without(&text, "Ligament"), "CoordinateLimitForce");
    let options = ReadOptions {
        ignore_wrapping: true,
        ..Default::default()
    };
    let (m, report) = read_osim_str_with(&text, "MOBL_ARMS_41 (edited).osim", &options)
        .unwrap_or_else(|e| panic!("{e}"));
    // docs/models.md §4.6: 12 bodies, 12 CustomJoints, 26 coordinates (13 coupled), 50 muscles.
    assert_eq!(m.bodies.len(), 13);
    assert_eq!(m.joints.len(), 12);
    assert_eq!(m.coordinates.len(), 26);
    assert_eq!(m.muscles.len(), 50);
    assert!(
        m.muscles
            .iter()
            .all(|mu| mu.kind == MuscleKind::Millard2012Equilibrium)
    );
    check_bodies_and_joints(&m, PackagedModel::MoblArms41, "mobl41");
    check_muscles(
        &m,
        PackagedModel::MoblArms41,
        "mobl41",
        MuscleKind::Millard2012Equilibrium,
    );
    let rows = table(PackagedModel::MoblArms41, "mobl41_coordinate_couplers.csv");
    assert_eq!(m.couplers.len(), rows.len());
    for r in &rows {
        let c = m
            .couplers
            .iter()
            .find(|c| c.name == r["constraint"])
            .unwrap();
        assert_eq!(
            m.coordinates[c.independent[0]].name,
            r["independent_coordinate"]
        );
        assert_eq!(m.coordinates[c.dependent].name, r["dependent_coordinate"]);
        let (x, y) = match (&c.function, r["function_type"].as_str()) {
            (Function::SimmSpline { x, y }, "SimmSpline") => (x, y),
            (Function::PiecewiseLinear { x, y }, "PiecewiseLinearFunction") => (x, y),
            (f, t) => panic!("{}: {t} read as {f:?}", c.name),
        };
        assert_eq!(x, &nums(&r["x_points"]));
        assert_eq!(y, &nums(&r["y_points"]));
    }
    // docs/models.md §4.6: 23 moving and 11 conditional points over the 50 muscles.
    let kinds = m.muscles.iter().flat_map(|mu| mu.path.iter());
    let moving = kinds
        .clone()
        .filter(|p| matches!(p.kind, PathPointKind::Moving { .. }))
        .count();
    let conditional = kinds
        .filter(|p| matches!(p.kind, PathPointKind::Conditional { .. }))
        .count();
    assert_eq!((moving, conditional), (23, 11));
    let wraps = report
        .skipped
        .iter()
        .filter(|s| s.element.starts_with("Wrap") && s.element != "WrapObjectSet")
        .count();
    assert_eq!(wraps, 87);
}
