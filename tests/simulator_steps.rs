//! How `Simulator::advance` splits a communication step: a step that is a whole number of
//! internal steps up to the host's round-off integrates with exactly the internal step, so hosts
//! that sum their time differently (fmpy passes (n+1)·Δ − n·Δ, libcosim integer nanoseconds) get
//! the same numbers; other lengths are split evenly.

mod dynamics_models;

use aviator_neck::sim::{FailureMode, Inputs, Parameters, Simulator};
use dynamics_models::hyoid_csv::osim_model;

fn simulator() -> Simulator {
    simulator_with(Parameters::default())
}

fn simulator_with(params: Parameters) -> Simulator {
    let neck = osim_model();
    let mut sim = Simulator::new(neck, params, 0.0).unwrap();
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -5.0;
    sim.set_inputs(inputs).unwrap();
    sim
}

#[test]
fn steps_that_differ_by_round_off_integrate_identically() {
    let (mut a, mut b) = (simulator(), simulator());
    let mut t = 0.0;
    let mut off_by_round_off = 0;
    for n in 0..30 {
        // fmpy's communication points and step sizes.
        let next = (n + 1) as f64 * 0.01;
        off_by_round_off += usize::from(next - t != 0.01);
        b.advance_from(t, next - t).unwrap();
        t = next;
        a.advance(0.01).unwrap();
    }
    assert!(off_by_round_off > 0, "some step sizes differ from 0.01 s");
    assert_eq!(a.state().q, b.state().q);
    assert_eq!(a.state().qd, b.state().qd);
    assert_eq!(a.state().fatigue, b.state().fatigue);
    assert_eq!(a.outputs(), b.outputs());
    assert_eq!(b.state().time, 0.3);
}

#[test]
fn other_step_lengths_are_split_evenly_and_end_on_time() {
    let (mut a, mut b) = (simulator(), simulator());
    a.advance(0.0105).unwrap(); // 11 internal steps of 0.954… ms
    b.advance(0.0105 * (1.0 + 1e-6)).unwrap();
    assert_eq!(a.state().steps, 11);
    assert_eq!(a.state().time, 0.0105);
    // A real difference in length is a (small) difference in the result. (The neck holds its
    // posture exactly here, so the muscles' fatigue is what moves.)
    assert_ne!(a.state().fatigue, b.state().fatigue);
}

/// The internal steps before a communication point skip the joint reactions, net loads and head
/// orientation outputs (no state depends on them): one advance of 10 ms must give the bits of
/// ten advances of 1 ms, each of which computes them, whether the reserves hold the posture or
/// the head moves (where the head's outputs can also clear `posture_held`).
#[test]
fn unobserved_internal_steps_change_no_output() {
    for failure in [FailureMode::ReservesHold, FailureMode::HeadMoves] {
        let params = Parameters {
            failure,
            ..Parameters::default()
        };
        let (mut whole, mut split) = (simulator_with(params), simulator_with(params));
        for _ in 0..20 {
            whole.advance(0.01).unwrap();
            for _ in 0..10 {
                split.advance(0.001).unwrap();
            }
            assert_eq!(whole.state().q, split.state().q, "{failure:?}");
            assert_eq!(whole.state().fatigue, split.state().fatigue, "{failure:?}");
            assert_eq!(whole.outputs(), split.outputs(), "{failure:?}");
        }
        let out = whole.outputs();
        assert!(
            out.level_net_moment(7).iter().any(|m| *m != 0.0),
            "the compared outputs include the net loads"
        );
        assert!(
            out.head_orientation().iter().any(|a| *a != 0.0),
            "the compared outputs include the head's orientation"
        );
    }
}
