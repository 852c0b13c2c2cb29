//! The paper's posture on MoBL-ARMS 41 (Michaud et al. 2023 §2.1, §4; `ArmPosture::MICHAUD_2023`):
//! the upper arm horizontal and forward on the armrest, the elbow flexing in a vertical plane, the
//! forearm in neutral rotation, and the shoulder girdle where the file's couplers put it.

use aviator_neck::dynamics::{DynamicsWorkspace, forward_kinematics_positions};
use aviator_neck::elbow::ElbowAtAngle;
use aviator_neck::model::Model;
use aviator_neck::model::elbow::{ArmPosture, ELBOW_FLEXION, mobl_elbow};

fn posed() -> Model {
    let (mut model, _) = mobl_elbow().unwrap();
    ArmPosture::MICHAUD_2023.apply(&mut model).unwrap();
    model
}

/// Angle above the horizontal of the line from the elbow centre to the hand's centre of mass
/// (deg), and the humerus long axis' vertical component (1), at elbow flexion `deg`.
fn geometry(model: &Model, deg: f64) -> (f64, f64) {
    let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    q[model.coordinate_index(ELBOW_FLEXION).unwrap()] = deg.to_radians();
    let mut ws = DynamicsWorkspace::new(model).unwrap();
    forward_kinematics_positions(model, &q, &mut ws).unwrap();
    let humerus = model.body_index("humerus").unwrap();
    let hand = model.body_index("hand").unwrap();
    let joint = model.joints.iter().find(|j| j.name == "elbow").unwrap();
    let elbow = ws.x_ground_body[humerus].transform_point(&joint.x_parent_p.translation.vector);
    let com = ws.x_ground_body[hand].transform_point(&model.bodies[hand].com);
    let d = (com - elbow).normalize();
    let up = -model.gravity.normalize();
    let humerus_axis = ws.x_ground_body[humerus].rotation.column(1).into_owned();
    (d.dot(&up).asin().to_degrees(), humerus_axis.dot(&up))
}

#[test]
fn the_upper_arm_lies_horizontal_and_the_forearm_rises_from_it() {
    let model = posed();
    let (at0, humerus_up) = geometry(&model, 0.0);
    let (at50, _) = geometry(&model, 50.0);
    let (at90, _) = geometry(&model, 90.0);
    println!(
        "hand above the elbow's horizontal: {at0:.1}° at 0°, {at50:.1}° at 50°, {at90:.1}° at 90°"
    );
    assert!(
        humerus_up.abs() < 0.05,
        "humerus vertical component {humerus_up}"
    );
    assert!(at0.abs() < 5.0, "{at0}");
    assert!((at50 - 50.0).abs() < 5.0, "{at50}");
    assert!(at90 > 75.0, "{at90}");
}

#[test]
fn neutral_forearm_puts_the_distal_radius_in_front_of_the_rotation_axis() {
    let model = posed();
    let j = model
        .joints
        .iter()
        .find(|j| j.name == "radioulnar")
        .unwrap();
    let c = &model.coordinates[j.coordinates[0]];
    assert_eq!(c.name, "pro_sup");
    assert_eq!(c.default_value, 0.0);
    // The radiocarpal joint centre in the radius frame, from the file.
    let wrist = model
        .joints
        .iter()
        .find(|j| j.name == "radiocarpal")
        .unwrap();
    let p = wrist.x_parent_p.translation.vector;
    let aviator_neck::model::JointKind::Custom { rotations, .. } = &j.kind else {
        panic!("radioulnar is not a CustomJoint");
    };
    let axis = rotations[0].axis.into_inner();
    // At pro_sup = 0 the radius frame is the joint frame: the offset from the axis is p minus
    // its axial part, in the ulna frame (x anterior, z lateral for the right arm).
    let off = p - axis * axis.dot(&p);
    println!("distal radius from the rotation axis at pro_sup = 0: {off:?}");
    assert!(off.x > 2.0 * off.z.abs(), "{off:?}");
}

#[test]
fn couplers_follow_the_shoulder_elevation_and_the_arm_differs_from_the_file_default() {
    let model = posed();
    for cc in &model.couplers {
        let x = model.coordinates[cc.independent[0]].default_value;
        let y = model.coordinates[cc.dependent].default_value;
        assert!((cc.function.value(x) - y).abs() < 1e-12, "{}", cc.name);
    }
    let paper = ElbowAtAngle::mobl(50f64.to_radians()).unwrap();
    let (file, _) = mobl_elbow().unwrap();
    let file = ElbowAtAngle::from_model(&file, 50f64.to_radians()).unwrap();
    println!(
        "at 50°: own-weight moment {:.3} N·m, {:.4} N·m/kg at the hand (file default pose {:.3}, {:.4})",
        paper.gravity_moment, paper.moment_per_kg, file.gravity_moment, file.moment_per_kg
    );
    // Forearm 50° above the horizontal: the lever of a weight at the hand is ~cos 50° of the
    // forearm, against ~sin(50° + 30°) with the file's 30° of shoulder flexion.
    assert!(paper.moment_per_kg < file.moment_per_kg);
    assert!(paper.gravity_moment > 0.0 && paper.moment_per_kg > 0.0);
}
