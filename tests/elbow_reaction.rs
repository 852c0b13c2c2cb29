//! The elbow (humero-ulnar) joint reaction of `ElbowArm::reaction` and the stepper: with the
//! muscles off it is the statics of the forearm and hand as one free body (their weight and the
//! load's, and the moment of those weights about the joint centre); the table agrees with the
//! path model between its nodes; with the muscles on, the muscles press the forearm onto the
//! humerus far beyond the weights.

use aviator_neck::dynamics::{DynamicsWorkspace, forward_kinematics_positions};
use aviator_neck::elbow::{
    ElbowArm, ElbowStepper, MICHAUD_2023_FATIGUE, ModelKind, STATIC_HOLD_ANGLE_DEG,
    michaud2023_model,
};
use aviator_neck::fatigue::ThreeCcr;
use aviator_neck::model::Model;
use aviator_neck::model::elbow::{ArmPosture, ELBOW_FLEXION};
use nalgebra::Vector3;

fn arm() -> ElbowArm {
    ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap()
}

/// Bodies distal to the joint of elbow flexion (its child and everything below), and the joint.
fn distal(model: &Model) -> (usize, Vec<bool>) {
    let elbow = model.coordinate_index(ELBOW_FLEXION).unwrap();
    let j = model
        .joints
        .iter()
        .position(|j| j.coordinates.contains(&elbow))
        .unwrap();
    let mut below = vec![false; model.bodies.len()];
    below[model.joints[j].child] = true;
    // Joints are in topological order: a parent is marked before its children.
    for joint in &model.joints {
        if below[joint.parent] {
            below[joint.child] = true;
        }
    }
    (j, below)
}

#[test]
fn with_the_muscles_off_the_reaction_is_the_forearm_and_hand_statics() {
    let mut arm = arm();
    let model = arm.model().clone();
    let (j, below) = distal(&model);
    let hand = model.body_index("hand").unwrap();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    let elbow = model.coordinate_index(ELBOW_FLEXION).unwrap();
    let g = model.gravity;
    let forearm: f64 = (0..model.bodies.len())
        .filter(|&b| below[b])
        .map(|b| model.bodies[b].mass)
        .sum();
    println!("forearm and hand: {forearm:.4} kg; gravity {g:?}");
    let off = vec![0.0; model.muscles.len()];
    for deg in [0.0, 30.0, 50.0, 90.0, 120.0] {
        for load in [0.0, 5.0, 15.378] {
            let angle = f64::to_radians(deg);
            let r = arm.reaction(angle, load, &off).unwrap();
            q[elbow] = angle;
            forward_kinematics_positions(&model, &q, &mut ws).unwrap();
            let joint = &model.joints[j];
            let humerus = ws.x_ground_body[joint.parent].rotation;
            if deg == 0.0 && load == 0.0 {
                println!(
                    "humerus axes in ground (x forward, y up, z right): x {:.4?}, y {:.4?}, z {:.4?}",
                    humerus.column(0).as_slice(),
                    humerus.column(1).as_slice(),
                    humerus.column(2).as_slice()
                );
                let c = ws.x_ground_body[joint.child]
                    .transform_point(&joint.x_child_b.translation.vector);
                let o = ws.x_ground_body[joint.parent].translation;
                println!(
                    "elbow centre - humerus origin (ground): {:.4?}",
                    (c - o).as_slice()
                );
            }
            let centre =
                ws.x_ground_body[joint.child].transform_point(&joint.x_child_b.translation.vector);
            // The weights on the free body, and their moment about the joint centre.
            let mut weight_moment = Vector3::zeros();
            for b in (0..model.bodies.len()).filter(|&b| below[b]) {
                let m = model.bodies[b].mass + if b == hand { load } else { 0.0 };
                let com = ws.x_ground_body[b].transform_point(&model.bodies[b].com);
                weight_moment += (com - centre).cross(&(g * m));
            }
            let force = humerus * r.force;
            let moment = humerus * r.moment;
            let want = -g * (forearm + load);
            println!(
                "{deg}°, {load} kg: force (ground) {:.6?} N, want {:.6?}; moment {:.6?} N·m",
                force.as_slice(),
                want.as_slice(),
                moment.as_slice()
            );
            assert!(
                (force - want).norm() <= 1e-9 * want.norm(),
                "{deg}°, {load} kg: force {force:?}, weight {want:?}"
            );
            assert!(
                (moment + weight_moment).norm() <= 1e-9 * weight_moment.norm(),
                "{deg}°, {load} kg: moment {moment:?}, weights' moment {weight_moment:?}"
            );
        }
    }
}

#[test]
fn the_table_follows_the_path_model_between_its_nodes() {
    let mut direct = arm();
    let mut table = arm();
    table.tabulate(0.25).unwrap();
    let n = direct.model().muscles.len();
    let tension: Vec<f64> = (0..n).map(|i| 100.0 + 50.0 * i as f64).collect();
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..12 {
        // Angles between nodes, over the range.
        let angle = (0.0371 + 0.19 * k as f64).min(2.26);
        let a = direct.reaction(angle, 7.0, &tension).unwrap();
        let b = table.reaction(angle, 7.0, &tension).unwrap();
        worst.0 = worst.0.max((a.force - b.force).norm() / a.force.norm());
        worst.1 = worst.1.max((a.moment - b.moment).norm());
    }
    println!(
        "table (0.25°) against the path model: force {:.2e} relative, moment {:.2e} N·m",
        worst.0, worst.1
    );
    assert!(worst.0 < 1e-4 && worst.1 < 1e-3, "{worst:?}");
}

#[test]
fn in_the_hold_the_muscles_press_the_forearm_onto_the_humerus() {
    let mut a = arm();
    a.tabulate(0.25).unwrap();
    let (f, r, rm) = MICHAUD_2023_FATIGUE;
    let angle = STATIC_HOLD_ANGLE_DEG.to_radians();
    let mass = 15.378;
    for kind in [ModelKind::TwoMuscle, ModelKind::SevenMuscle] {
        let mut arm = a.clone();
        let model = michaud2023_model(&mut arm, kind, ThreeCcr::new(f, r, rm), None).unwrap();
        let mut s = ElbowStepper::new(arm, model, angle, mass).unwrap();
        let i = s.evaluate(angle, mass).unwrap();
        let total: f64 = i.force.iter().sum();
        let seven: f64 = i.muscle_force.iter().sum();
        println!(
            "{}: required {:.3} N·m, muscle forces {seven:.1} N, reaction force {:.3?} N \
             (|F| {:.1} N), moment {:.3?} N·m",
            kind.label(),
            i.required,
            i.reaction.force.as_slice(),
            i.reaction.force.norm(),
            i.reaction.moment.as_slice()
        );
        // The seven muscles' forces are the actuators' (2M shares its two by F0).
        assert!((total - seven).abs() <= 1e-9 * total);
        assert!(i.reaction.force.norm() > 0.5 * seven);
    }
}
