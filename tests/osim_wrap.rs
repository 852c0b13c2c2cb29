//! Wrapped muscle paths on arm26 (two cylinders and two ellipsoids, TRIlong over three of them):
//! a path that touches no surface is the straight one; wrapping only lengthens arm26's paths;
//! moment arms are −∂l/∂q (checked against a central difference with another step); the speed is
//! −R·q̇; and evaluating wrapped paths allocates nothing after construction. The comparison with
//! OpenSim 4.6 itself is `tests/python/test_opensim_wrap.py`.

mod alloc_counter;

use alloc_counter::count_allocations;
use aviator_neck::dynamics::DynamicsWorkspace;
use aviator_neck::model::Model;
use aviator_neck::model::osim::{ReadOptions, read_osim_file, read_osim_file_with};
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};

fn arm26() -> (Model, Model) {
    let path = PackagedModel::Arm26.osim();
    let wrapped = read_osim_file(&path).unwrap();
    let options = ReadOptions {
        ignore_wrapping: true,
        ..Default::default()
    };
    let straight = read_osim_file_with(&path, &options).unwrap().0;
    (wrapped, straight)
}

/// Lengths (m) and full moment arms of every muscle at `q`.
fn paths(model: &Model, q: &[f64], qd: &[f64]) -> (Vec<f64>, nalgebra::DMatrix<f64>, Vec<f64>) {
    let mut ws = DynamicsWorkspace::new(model).unwrap();
    let mut pws = PathWorkspace::new(model, &ws, None).unwrap();
    muscle_paths(model, q, qd, &mut ws, &mut pws).unwrap();
    (
        pws.length.clone(),
        pws.moment_arm.clone(),
        pws.lengthening_speed.clone(),
    )
}

#[test]
fn wrapping_lengthens_arm26_paths_or_leaves_them_straight_and_switches_along_the_elbow() {
    let (wrapped, straight) = arm26();
    let elbow = wrapped.coordinate_index("r_elbow_flex").unwrap();
    let [lo, hi] = wrapped.coordinates[elbow].range;
    let n = wrapped.muscles.len();
    let (mut touched, mut free) = (vec![false; n], vec![false; n]);
    for k in 0..=100 {
        let mut q = vec![0.0; 2];
        q[elbow] = lo + (hi - lo) * k as f64 / 100.0;
        let (lw, _, _) = paths(&wrapped, &q, &[0.0; 2]);
        let (ls, _, _) = paths(&straight, &q, &[0.0; 2]);
        for m in 0..n {
            assert!(
                lw[m] >= ls[m] - 1e-15,
                "{}: {} < {}",
                wrapped.muscles[m].name,
                lw[m],
                ls[m]
            );
            if lw[m] == ls[m] {
                free[m] = true;
            } else {
                touched[m] = true;
            }
        }
    }
    // The triceps wrap over the elbow's cylinder when flexed and leave it when extended.
    for name in ["TRIlat", "TRImed", "TRIlong"] {
        let m = wrapped.muscle_index(name).unwrap();
        assert!(
            touched[m] && free[m],
            "{name}: wraps {} / straight {}",
            touched[m],
            free[m]
        );
    }
}

#[test]
fn wrapped_moment_arms_are_the_derivative_of_the_length_and_give_the_speed() {
    let (model, _) = arm26();
    let h = 1e-5;
    for (k, q) in [[0.3, 0.2], [1.0, 1.2], [1.8, 2.0], [-0.5, 1.6], [2.5, 0.9]]
        .iter()
        .enumerate()
    {
        let qd = [0.4, -1.3];
        let (_, arms, speed) = paths(&model, q, &qd);
        for c in 0..2 {
            let mut plus = q.to_vec();
            let mut minus = q.to_vec();
            plus[c] += h;
            minus[c] -= h;
            let (lp, _, _) = paths(&model, &plus, &qd);
            let (lm, _, _) = paths(&model, &minus, &qd);
            for m in 0..model.muscles.len() {
                let fd = -(lp[m] - lm[m]) / (2.0 * h);
                assert!(
                    (fd - arms[(m, c)]).abs() < 1e-6,
                    "pose {k}, {} about {c}: {} vs {fd}",
                    model.muscles[m].name,
                    arms[(m, c)]
                );
            }
        }
        for m in 0..model.muscles.len() {
            let expected = -(arms[(m, 0)] * qd[0] + arms[(m, 1)] * qd[1]);
            assert!((speed[m] - expected).abs() < 1e-15);
        }
    }
}

#[test]
fn wrapped_paths_allocate_nothing_after_construction() {
    let (model, _) = arm26();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    let mut q = vec![0.5, 1.5];
    let qd = vec![0.1, 0.2];
    muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
    let allocations = count_allocations(|| {
        for k in 0..50 {
            q[1] = 2.2 * k as f64 / 50.0;
            muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
        }
    });
    assert_eq!(allocations, 0);
}

/// Remembered segment wraps change no result: a workspace that has been through other poses gives
/// bitwise the lengths and moment arms of a fresh one, on arm26 and the 7M elbow.
#[test]
fn remembered_wraps_give_bitwise_the_fresh_results() {
    let (arm26, _) = arm26();
    let (elbow, _) = aviator_neck::model::elbow::mobl_elbow().unwrap();
    for model in [&arm26, &elbow] {
        let n = model.coordinates.len();
        let q0: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
        let pose = |k: usize| {
            let mut q = q0.clone();
            for (i, c) in model.coordinates.iter().enumerate() {
                if !c.locked {
                    q[i] = c.range[0] + (c.range[1] - c.range[0]) * (0.1 + 0.08 * k as f64);
                }
            }
            q
        };
        let qd = vec![0.0; n];
        let mut ws = DynamicsWorkspace::new(model).unwrap();
        let mut used = PathWorkspace::new(model, &ws, None).unwrap();
        for k in 0..10 {
            let q = pose(k);
            muscle_paths(model, &q, &qd, &mut ws, &mut used).unwrap();
            let mut fresh_ws = DynamicsWorkspace::new(model).unwrap();
            let mut fresh = PathWorkspace::new(model, &fresh_ws, None).unwrap();
            muscle_paths(model, &q, &qd, &mut fresh_ws, &mut fresh).unwrap();
            for m in 0..model.muscles.len() {
                assert_eq!(used.length[m].to_bits(), fresh.length[m].to_bits());
                for c in 0..n {
                    assert_eq!(
                        used.moment_arm[(m, c)].to_bits(),
                        fresh.moment_arm[(m, c)].to_bits(),
                        "{} about {c} at pose {k}",
                        model.muscles[m].name
                    );
                }
            }
            // And again at the same pose, everything remembered.
            muscle_paths(model, &q, &qd, &mut ws, &mut used).unwrap();
            assert_eq!(used.length, fresh.length);
        }
    }
}
