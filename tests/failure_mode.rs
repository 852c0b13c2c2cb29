//! `FailureMode::HeadMoves`: when the muscles cannot supply the torque, the deficit is not
//! supplied and the head moves (droops under G) until the muscles and the joint-limit springs
//! hold it; everything stays finite, and the coordinates stay near their ranges. Where the
//! muscles suffice, it agrees with the reserve mode.

mod dynamics_models;

use aviator_neck::fatigue::FatigueModelKind;
use aviator_neck::model::pilot::{PosturePreset, PostureTarget};
use aviator_neck::sim::{FailureMode, Inputs, Parameters, Simulator};
use dynamics_models::hyoid_csv::osim_model as neck;
use nalgebra::Vector3;

fn params(failure: FailureMode) -> Parameters {
    let mut p = Parameters {
        posture: PosturePreset::Custom,
        failure,
        ..Parameters::default()
    };
    p.fatigue.model = FatigueModelKind::None;
    p
}

/// A simulator holding `posture` at 1 G (3 s to reach it from neutral under the PD law), then
/// `g` for `hold` s,
/// checked after every 10 ms; returns it with the largest posture error seen (rad).
fn run(failure: FailureMode, posture: PostureTarget, g: f64, hold: f64) -> (Simulator, f64) {
    let mut sim = Simulator::new(neck(), params(failure), 0.0).unwrap();
    let mut inputs = Inputs {
        posture,
        ..Inputs::default()
    };
    sim.set_inputs(inputs).unwrap();
    sim.advance(3.0).unwrap();
    inputs.load_factor = Vector3::new(0.0, 0.0, -g);
    sim.set_inputs(inputs).unwrap();
    let model = sim.model().clone();
    let mut worst: f64 = 0.0;
    for _ in 0..(hold / 0.01).round() as usize {
        sim.advance(0.01).unwrap();
        let (s, o) = (sim.state(), sim.outputs());
        assert!(s.q.iter().chain(&s.qd).all(|v| v.is_finite()));
        assert!(o.values().iter().all(|v| v.is_finite()));
        assert!(o.posture_error().is_finite());
        worst = worst.max(o.posture_error());
        // No coordinate far beyond its range: the limit springs stop it (a few degrees).
        for (name, q) in sim
            .controlled_coordinates()
            .iter()
            .zip(reduced_values(&sim))
        {
            let c = &model.coordinates[model.coordinate_index(name).unwrap()];
            let margin = 0.3; // rad, about 17°
            assert!(
                q > c.range[0] - margin && q < c.range[1] + margin,
                "{name} = {q} rad, range {:?}",
                c.range
            );
        }
    }
    (sim, worst)
}

/// The muscle-driven coordinates' values, in `controlled_coordinates` order.
fn reduced_values(sim: &Simulator) -> Vec<f64> {
    let model = sim.model();
    let coupling =
        aviator_neck::dynamics::Coupling::new(model, aviator_neck::dynamics::CouplingMode::Coupled)
            .unwrap();
    sim.controlled_coordinates()
        .iter()
        .map(|name| {
            let i = model.coordinate_index(name).unwrap();
            let r = coupling.independent.iter().position(|&x| x == i).unwrap();
            sim.state().q[r]
        })
        .collect()
}

fn flexed(angle: f64) -> PostureTarget {
    PostureTarget {
        head_pitch: angle,
        ..PostureTarget::default()
    }
}

#[test]
fn a_posture_the_muscles_hold_is_the_same_in_both_modes() {
    let (reserves, _) = run(FailureMode::ReservesHold, flexed(0.3), 5.0, 0.5);
    let (moves, worst) = run(FailureMode::HeadMoves, flexed(0.3), 5.0, 0.5);
    // The step to 5 G leaves a transient deficit within the reserves' round-off tolerance for a
    // few steps; here it moves the head by hundredths of a degree.
    assert!(worst < 1e-3, "posture error {worst} rad");
    assert!(moves.outputs().posture_held());
    let (a, b) = (reserves.outputs(), moves.outputs());
    let d = (a.level_reaction_force(7) - b.level_reaction_force(7)).norm();
    assert!(
        d < 1e-3 * a.level_reaction_force(7).norm(),
        "C7–T1 differs by {d} N"
    );
}

/// A flexed head at 12 G needs more extension moment than the extensors have: with the
/// reserves it is held exactly (and `posture_held` is false); without them it droops further
/// into flexion, comes to rest on the limit springs, and stays there.
#[test]
fn a_head_the_muscles_cannot_hold_droops_under_g_and_comes_to_rest() {
    let (reserves, worst_reserves) = run(FailureMode::ReservesHold, flexed(0.5), 12.0, 1.5);
    assert!(worst_reserves < 1e-6);
    assert!(!reserves.outputs().posture_held());

    let (sim, worst) = run(FailureMode::HeadMoves, flexed(0.5), 12.0, 1.5);
    let o = sim.outputs();
    eprintln!(
        "flexed 0.5 rad at 12 G: posture error {:.1} deg at rest (largest {:.1} deg)",
        o.posture_error().to_degrees(),
        worst.to_degrees()
    );
    assert!(!o.posture_held());
    // The head pitch moves towards flexion (the model's pitch is extension-positive).
    assert!(
        o.head_orientation_error().x < -10f64.to_radians(),
        "pitch error {:?} deg",
        o.head_orientation_error().map(f64::to_degrees)
    );
    assert!(
        worst > 10f64.to_radians() && worst < 60f64.to_radians(),
        "{worst} rad"
    );
    // At rest again: the droop has ended.
    assert!(
        sim.state().qd.iter().all(|v| v.abs() < 0.05),
        "{:?}",
        sim.state().qd
    );
}

/// Back at 1 G, the muscles lift the drooped head to its target again.
#[test]
fn the_head_recovers_when_the_load_drops() {
    let (mut sim, _) = run(FailureMode::HeadMoves, flexed(0.5), 12.0, 1.0);
    assert!(sim.outputs().posture_error() > 10f64.to_radians());
    let inputs = Inputs {
        posture: flexed(0.5),
        ..Inputs::default()
    };
    sim.set_inputs(inputs).unwrap();
    sim.advance(2.0).unwrap();
    let o = sim.outputs();
    assert!(
        o.posture_error() < 1f64.to_radians(),
        "{} rad",
        o.posture_error()
    );
    assert!(o.posture_held());
}
