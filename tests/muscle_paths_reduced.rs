//! The reduced moment arms and lengthening speeds of `muscle_paths` (summed over the body
//! Jacobians, structural zeros and columns that sum to zero left out) against the full moment
//! arms reduced by the coupling, at random poses and speeds, with both coupling modes; and the
//! columns of coordinates a muscle does not span are exactly zero (the load sharing relies on it).

mod dynamics_models;

use aviator_neck::dynamics::{CouplingMode, DynamicsWorkspace, ReducedDynamics};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};
use dynamics_models::Rng;
use dynamics_models::hyoid_csv::osim_model;

#[test]
fn reduced_moment_arms_and_speeds_match_the_full_ones() {
    let model = osim_model();
    for mode in [CouplingMode::Coupled, CouplingMode::AllIndependent] {
        let rd = ReducedDynamics::new(&model, mode).unwrap();
        let cp = &rd.coupling;
        let mut ws = DynamicsWorkspace::new(&model).unwrap();
        let mut pws = PathWorkspace::new(&model, &ws, Some(cp)).unwrap();
        pws.full_moment_arms = true;
        let (n, nr) = (model.coordinates.len(), cp.n_reduced());
        let mut rng = Rng::new(7);
        let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
        for _ in 0..20 {
            let q_red: Vec<f64> = cp
                .independent
                .iter()
                .map(|&i| {
                    let [lo, hi] = model.coordinates[i].range;
                    rng.uniform(lo, hi)
                })
                .collect();
            let qd_red: Vec<f64> = (0..nr).map(|_| rng.uniform(-2.0, 2.0)).collect();
            cp.expand_positions(&q_red, &mut q).unwrap();
            cp.expand_rates(&qd_red, &mut qd).unwrap();
            muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
            let mut rc = pws.moment_arm_reduced.clone();
            cp.reduce_columns(&pws.moment_arm, &mut rc).unwrap();
            assert!(
                (&rc - &pws.moment_arm_reduced).abs().max() < 1e-14,
                "{mode:?}: R C differs from the reduced moment arms"
            );
            for m in 0..model.muscles.len() {
                let full_speed: f64 = (0..n).map(|c| -pws.moment_arm[(m, c)] * qd[c]).sum();
                assert!(
                    (full_speed - pws.lengthening_speed[m]).abs() < 1e-13,
                    "{mode:?}, {}: speed {} vs {full_speed}",
                    model.muscles[m].name,
                    pws.lengthening_speed[m]
                );
                for r in 0..nr {
                    let spanned = pws.spanned_coordinates(m).iter().any(|&c| {
                        c == cp.independent[r]
                            || cp
                                .entries
                                .iter()
                                .any(|&(i, col, v)| i == c && col == r && v != 0.0)
                    });
                    if !spanned {
                        assert_eq!(
                            pws.moment_arm_reduced[(m, r)].to_bits(),
                            0.0f64.to_bits(),
                            "{mode:?}, {}: reduced coordinate {r} is not spanned",
                            model.muscles[m].name
                        );
                    }
                }
            }
        }
    }
}
