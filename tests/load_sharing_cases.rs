//! Load sharing on analytic and degenerate cases, both solvers, and the errors of bad input.

mod load_sharing_support;

use aviator_neck::load_sharing::kkt::kkt_residuals;
use aviator_neck::load_sharing::{
    ClarabelSolver, Criterion, FastSolver, LoadSharing, LoadSharingError, Problem, Settings,
    Solution, SolverKind,
};
use load_sharing_support::compare::{assert_agree, compare, solve_both};
use load_sharing_support::{Demand, neck_problem};

const CRITERIA: [Criterion; 4] = [
    Criterion::MinMaxEffort,
    Criterion::SumForceSquared,
    Criterion::SumEffortSquared,
    Criterion::FatigueWeighted,
];

fn settings(criterion: Criterion) -> Settings {
    Settings {
        criterion,
        ..Settings::default()
    }
}

/// Both solvers on `p`; asserts they agree and returns (fast, Clarabel).
fn both(p: &Problem, f0: &[f64], criterion: Criterion) -> (Solution, Solution) {
    let s = settings(criterion);
    let (a, b) = solve_both(p, f0, s);
    assert_agree(&compare(p, f0, s, &a, &b), &format!("{criterion:?}"));
    (a, b)
}

fn one_coordinate(arms: &[f64], f_max: &[f64], tau: f64) -> Problem {
    let mut p = Problem::new(1, arms.len());
    for (i, (&a, &f)) in arms.iter().zip(f_max).enumerate() {
        p.moment_arms[(0, i)] = a;
        p.f_max[i] = f;
    }
    p.tau[0] = tau;
    p
}

#[test]
fn sum_of_squared_forces_on_one_coordinate_is_the_least_norm_solution() {
    // Slack bounds: F = a λ / w with λ = τ / (Σ a²/w + 1/w_res), w = 1/F̄0².
    let arms = [0.01, 0.02, 0.03, 0.015];
    let f0 = [100.0, 200.0, 300.0, 400.0];
    let p = one_coordinate(&arms, &[1e4; 4], 3.0);
    let w = 1.0 / 250.0f64.powi(2);
    let w_res = Settings::default().reserve_weight;
    let lambda = 3.0 / (arms.iter().map(|a| a * a / w).sum::<f64>() + 1.0 / w_res);
    for solution in [
        both(&p, &f0, Criterion::SumForceSquared).0,
        both(&p, &f0, Criterion::SumForceSquared).1,
    ] {
        for (i, a) in arms.iter().enumerate() {
            let expected = a * lambda / w;
            assert!(
                (solution.force[i] - expected).abs() < 1e-6 * expected,
                "{i}: {} vs {expected}",
                solution.force[i]
            );
        }
        assert!((solution.reserve[0] - lambda / w_res).abs() < 1e-9);
    }
}

#[test]
fn min_max_on_one_coordinate_caps_every_agonist_at_the_same_effort() {
    // All arms positive: every muscle at t·ΔF, and with κ = 1/ε, S = Σ aᵢΔFᵢ, n muscles:
    // κ = λS − n t (stationarity in t) and λ = w_res (τ − tS) (the reserve), so
    // t = (w_res S τ − κ) / (w_res S² + n).
    let arms = [0.01, 0.02, 0.03];
    let f_max = [150.0, 80.0, 300.0];
    let tau = 5.0;
    let p = one_coordinate(&arms, &f_max, tau);
    let s = Settings::default();
    let kappa = 1.0 / s.min_max_regularization;
    let sum: f64 = arms.iter().zip(&f_max).map(|(a, f)| a * f).sum();
    let t = (s.reserve_weight * sum * tau - kappa) / (s.reserve_weight * sum * sum + 3.0);
    let (a, b) = both(&p, &f_max, Criterion::MinMaxEffort);
    assert!((a.effort - t).abs() < 1e-12, "{} vs {t}", a.effort);
    assert!((b.effort - t).abs() < 1e-6, "{} vs {t}", b.effort);
    for (f, m) in a.force.iter().zip(&f_max) {
        assert!((f - t * m).abs() < 1e-9 * m);
    }
    // The reserve's leak, κ/(w_res S) N·m, lowers t by about κ/(w_res S²) from the LP's τ/S.
    let shift = kappa / (s.reserve_weight * sum * sum);
    assert!(
        (tau / sum - t - shift).abs() < 0.01 * shift,
        "{} vs {shift}",
        tau / sum - t
    );
}

#[test]
fn an_antagonist_pair_does_not_co_contract_under_the_quadratic_criteria() {
    let p = one_coordinate(&[0.02, -0.02], &[500.0, 500.0], 4.0);
    for criterion in &CRITERIA[1..] {
        let (a, _) = both(&p, &[500.0, 500.0], *criterion);
        assert!(
            (a.force[0] - 200.0).abs() < 1e-3,
            "{criterion:?}: {}",
            a.force[0]
        );
        assert_eq!(a.force[1], 0.0, "{criterion:?}");
    }
}

#[test]
fn excess_torque_goes_to_the_reserve_with_the_muscles_at_their_maximum() {
    let p = one_coordinate(&[0.02, 0.01], &[100.0, 50.0], 10.0);
    for criterion in CRITERIA {
        let (a, _) = both(&p, &[100.0, 50.0], criterion);
        assert!(
            (a.force[0] - 100.0).abs() < 1e-9 && (a.force[1] - 50.0).abs() < 1e-9,
            "{criterion:?}"
        );
        // Unmet torque 10 − 2.5 N·m, exactly: R·F + r = τ.
        assert!(
            (a.reserve[0] - 7.5).abs() < 1e-12,
            "{criterion:?}: {}",
            a.reserve[0]
        );
    }
}

#[test]
fn zero_torque_needs_no_force() {
    let (mut p, f0) = neck_problem(6, Demand::Feasible, 3);
    p.tau.fill(0.0);
    p.f_min.fill(0.0);
    for criterion in CRITERIA {
        let (a, _) = both(&p, &f0, criterion);
        assert!(a.force.amax() < 1e-9, "{criterion:?}: {}", a.force.amax());
        assert!(a.reserve.amax() < 1e-12, "{criterion:?}");
    }
}

#[test]
fn a_coordinate_no_muscle_spans_is_held_by_its_reserve_alone() {
    let (mut p, f0) = neck_problem(6, Demand::Feasible, 5);
    let (reference, _) = solve_both(&p, &f0, settings(Criterion::SumForceSquared));
    p.moment_arms.row_mut(6 - 1).fill(0.0);
    p.tau[5] = 12.0;
    for criterion in CRITERIA {
        let (a, _) = both(&p, &f0, criterion);
        assert!(
            (a.reserve[5] - 12.0).abs() < 1e-12,
            "{criterion:?}: {}",
            a.reserve[5]
        );
    }
    let (a, _) = both(&p, &f0, Criterion::SumForceSquared);
    // The other coordinates lose the muscles' contribution to coordinate 5 only through the
    // moment arms zeroed; their reserves stay negligible.
    assert!(a.reserve.rows(0, 5).amax() < 1e-4 * p.tau.rows(0, 5).amax());
    assert!(reference.reserve.amax() < 1e-4 * p.tau.amax());
}

#[test]
fn pinned_and_exhausted_muscles_leave_the_torque_to_the_reserves() {
    let (mut p, f0) = neck_problem(9, Demand::Feasible, 8);
    // Every muscle pinned at its passive force: no freedom left.
    p.f_max.copy_from(&p.f_min);
    let passive = &p.moment_arms * &p.f_min;
    for criterion in CRITERIA {
        let (a, _) = both(&p, &f0, criterion);
        assert_eq!(a.force, p.f_min, "{criterion:?}");
        assert!(
            (&a.reserve - (&p.tau - &passive)).amax() < 1e-12,
            "{criterion:?}"
        );
    }
    // No force at all: the reserves carry τ.
    p.f_min.fill(0.0);
    p.f_max.fill(0.0);
    for criterion in CRITERIA {
        let (a, _) = both(&p, &f0, criterion);
        assert!(
            a.force.amax() == 0.0 && (&a.reserve - &p.tau).amax() < 1e-12,
            "{criterion:?}"
        );
    }
}

#[test]
fn identical_muscles_share_equally() {
    let (mut p, mut f0) = neck_problem(6, Demand::Feasible, 9);
    let col = p.moment_arms.column(0).into_owned();
    p.moment_arms.set_column(1, &col);
    p.f_min[1] = p.f_min[0];
    p.f_max[1] = p.f_max[0];
    p.fatigue_rate[1] = p.fatigue_rate[0];
    f0[1] = f0[0];
    for criterion in CRITERIA {
        let (a, _) = both(&p, &f0, criterion);
        assert!(
            (a.force[0] - a.force[1]).abs() < 1e-9 * f0[0],
            "{criterion:?}: {} vs {}",
            a.force[0],
            a.force[1]
        );
    }
}

#[test]
fn the_fatigue_weighted_criterion_recruits_the_fatigue_resistant_fibres_first() {
    // Michaud eq. 24: two identical muscles, one ten times more fatigable, share unequally.
    let mut p = one_coordinate(&[0.02, 0.02], &[200.0, 200.0], 2.0);
    p.fatigue_rate[0] = 0.004;
    p.fatigue_rate[1] = 0.04;
    let (a, _) = both(&p, &[200.0, 200.0], Criterion::FatigueWeighted);
    // Weights in the ratio 1 : 100, so forces in the ratio 100 : 1.
    assert!(
        (a.force[0] / a.force[1] - 100.0).abs() < 1e-6,
        "{:?}",
        a.force
    );
}

/// A NaN or ±∞ in R is named as `Problem::validate` names it, before a bad τ, at 6 rows and at
/// 24 (where min–max checks R's values on τ − R·F_min), in a column with F_min > 0 and in one
/// with F_min = 0; the previous solution is kept.
#[test]
fn bad_moment_arms_are_named_at_both_sizes() {
    for n_coord in [6, 24] {
        let (p, f0) = neck_problem(n_coord, Demand::Feasible, 1);
        let mut ls = LoadSharing::new(n_coord, &f0, Settings::default()).unwrap();
        *ls.problem_mut() = p.clone();
        let good = ls.solve().unwrap().clone();
        for (muscle, zero_f_min, bad_tau) in [(4, false, false), (9, true, false), (4, false, true)]
        {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                *ls.problem_mut() = p.clone();
                if zero_f_min {
                    ls.problem_mut().f_min[muscle] = 0.0;
                }
                if bad_tau {
                    ls.problem_mut().tau[1] = f64::NAN;
                }
                ls.problem_mut().moment_arms[(3, muscle)] = bad;
                match ls.solve() {
                    Err(LoadSharingError::NotFinite { what, index, .. }) => {
                        let at = (what, index);
                        assert_eq!(
                            at,
                            ("moment_arms", muscle * n_coord + 3),
                            "{n_coord}: {bad}"
                        );
                    }
                    other => panic!("{n_coord}: {bad}: {other:?}"),
                }
                assert_eq!(ls.solution(), &good);
            }
        }
        // And the same problem, valid again, solves to the same bits (warm: fewer iterations).
        *ls.problem_mut() = p.clone();
        let mut again = ls.solve().unwrap().clone();
        again.iterations = good.iterations;
        assert_eq!(again, good);
    }
}

#[test]
fn bad_input_is_a_named_error_and_keeps_the_previous_solution() {
    let (p, f0) = neck_problem(6, Demand::Feasible, 1);
    for solver in [SolverKind::Fast, SolverKind::Clarabel] {
        let mut ls = LoadSharing::new(
            6,
            &f0,
            Settings {
                solver,
                ..Settings::default()
            },
        )
        .unwrap();
        *ls.problem_mut() = p.clone();
        let good = ls.solve().unwrap().clone();

        ls.problem_mut().tau[2] = f64::NAN;
        let e = ls.solve().unwrap_err();
        assert!(
            matches!(
                e,
                LoadSharingError::NotFinite {
                    what: "tau",
                    index: 2,
                    ..
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("tau[2]"));
        assert_eq!(ls.solution(), &good);

        *ls.problem_mut() = p.clone();
        ls.problem_mut().f_min[7] = ls.problem().f_max[7] + 1.0;
        assert!(matches!(
            ls.solve(),
            Err(LoadSharingError::Bounds { muscle: 7, .. })
        ));

        *ls.problem_mut() = p.clone();
        ls.problem_mut().moment_arms = nalgebra::DMatrix::zeros(5, 72);
        assert!(matches!(
            ls.solve(),
            Err(LoadSharingError::Shape {
                what: "moment_arms",
                ..
            })
        ));
        assert_eq!(ls.solution(), &good);
    }
    let s = Settings {
        criterion: Criterion::FatigueWeighted,
        ..Settings::default()
    };
    let mut fast = FastSolver::new(6, &f0, s).unwrap();
    let mut q = p.clone();
    q.fatigue_rate.fill(0.0);
    let mut out = Solution::new(6, 72);
    assert!(matches!(
        fast.solve(&q, &mut out),
        Err(LoadSharingError::FatigueRate { .. })
    ));

    for bad in [
        Settings {
            reserve_weight: 0.0,
            ..Settings::default()
        },
        Settings {
            min_max_regularization: f64::NAN,
            ..Settings::default()
        },
        Settings {
            tolerance: 0.0,
            ..Settings::default()
        },
        Settings {
            max_iterations: 0,
            ..Settings::default()
        },
    ] {
        assert!(matches!(
            FastSolver::new(6, &f0, bad),
            Err(LoadSharingError::Setting { .. })
        ));
        assert!(matches!(
            ClarabelSolver::new(6, &f0, bad),
            Err(LoadSharingError::Setting { .. })
        ));
    }
    assert!(matches!(
        FastSolver::new(6, &[100.0, -1.0], Settings::default()),
        Err(LoadSharingError::Setting { .. })
    ));
    assert!(matches!(
        FastSolver::new(6, &[], Settings::default()),
        Err(LoadSharingError::Setting { .. })
    ));
}

#[test]
fn the_solver_is_selected_at_run_time_and_both_answer_alike() {
    let (p, f0) = neck_problem(9, Demand::Feasible, 21);
    for criterion in CRITERIA {
        let s = settings(criterion);
        let mut ls = LoadSharing::new(9, &f0, s).unwrap();
        *ls.problem_mut() = p.clone();
        let fast = ls.solve().unwrap().clone();
        ls.set_solver(SolverKind::Clarabel).unwrap();
        assert_eq!(ls.settings().solver, SolverKind::Clarabel);
        let clarabel = ls.solve().unwrap().clone();
        assert_agree(
            &compare(&p, &f0, s, &fast, &clarabel),
            &format!("{criterion:?}"),
        );
        ls.set_solver(SolverKind::Fast).unwrap();
        ls.reset_warm_start();
        let again = ls.solve().unwrap();
        assert!((&again.force - &fast.force).amax() < 1e-9);
        let k = kkt_residuals(&p, &s, &f0, again).unwrap();
        assert!(k.max_scaled(p.tau.amax()) < 1e-9, "{k:?}");
    }
}
