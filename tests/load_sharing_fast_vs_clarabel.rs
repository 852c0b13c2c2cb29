//! The fast load-sharing solver against the Clarabel reference on the same problems: objective,
//! forces, reserves and KKT residuals, for every criterion, on random neck-like problems with
//! active bounds and on problems whose torque needs reserves.

mod load_sharing_support;

use aviator_neck::load_sharing::{
    ClarabelSolver, Criterion, FastSolver, Settings, Solution, SolverKind,
};
use load_sharing_support::compare::{
    assert_agree, check, compare, fast_kkt, reached_effort, solve_both, try_solve_both,
};
use load_sharing_support::{Demand, neck_problem, sequence_step};
use proptest::prelude::*;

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

/// Two fast solvers (to be started warm and cold) and the Clarabel reference, for the
/// six-coordinate neck problem with rested forces `f0`.
fn warm_cold_and_clarabel(f0: &[f64], s: Settings) -> (FastSolver, FastSolver, ClarabelSolver) {
    let clarabel = Settings {
        solver: SolverKind::Clarabel,
        ..s
    };
    (
        FastSolver::new(6, f0, s).unwrap(),
        FastSolver::new(6, f0, s).unwrap(),
        ClarabelSolver::new(6, f0, clarabel).unwrap(),
    )
}

#[test]
fn every_criterion_agrees_on_feasible_and_excessive_neck_problems() {
    for n_c in [6, 9] {
        for demand in [Demand::Feasible, Demand::Excessive] {
            for seed in 0..3 {
                let (p, f0) = neck_problem(n_c, demand, seed);
                for criterion in CRITERIA {
                    let s = settings(criterion);
                    let (a, b) = solve_both(&p, &f0, s);
                    let c = compare(&p, &f0, s, &a, &b);
                    assert_agree(
                        &c,
                        &format!("{criterion:?} n_c={n_c} {demand:?} seed={seed}"),
                    );
                }
            }
        }
    }
}

#[test]
fn feasible_problems_leave_almost_nothing_to_the_reserves_and_excessive_ones_do_not() {
    for criterion in CRITERIA {
        let (p, f0) = neck_problem(6, Demand::Feasible, 11);
        let (a, _) = solve_both(&p, &f0, settings(criterion));
        let unmet = a.reserve.amax() / p.tau.amax();
        assert!(unmet < 1e-4, "{criterion:?}: unmet fraction {unmet}");
        // Some bounds are active in realistic problems: the test exercises the active set.
        let active = (0..p.n_muscle())
            .filter(|&i| a.force[i] <= p.f_min[i] + 1e-9 || a.force[i] >= p.f_max[i] - 1e-9)
            .count();
        assert!(active > 0, "{criterion:?}: no active bound");

        let (p, f0) = neck_problem(6, Demand::Excessive, 11);
        let (a, _) = solve_both(&p, &f0, settings(criterion));
        let unmet = a.reserve.amax() / p.tau.amax();
        assert!(unmet > 0.05, "{criterion:?}: unmet fraction {unmet}");
    }
}

#[test]
fn min_max_effort_is_no_larger_than_that_of_any_other_criterion() {
    for seed in 0..4 {
        let (p, f0) = neck_problem(9, Demand::Feasible, 100 + seed);
        let (mm, _) = solve_both(&p, &f0, settings(Criterion::MinMaxEffort));
        for criterion in &CRITERIA[1..] {
            let (other, _) = solve_both(&p, &f0, settings(*criterion));
            assert!(
                mm.effort <= other.effort + 1e-6,
                "{criterion:?}: {} vs {}",
                mm.effort,
                other.effort
            );
        }
        // t is the largest effort actually reached.
        let reached = reached_effort(&p, &mm);
        assert!(
            (reached - mm.effort).abs() < 1e-9,
            "{reached} vs {}",
            mm.effort
        );
    }
}

#[test]
fn a_warm_started_sequence_matches_clarabel_and_cold_starts_bit_for_bit() {
    for criterion in CRITERIA {
        let (base, f0) = neck_problem(6, Demand::Feasible, 7);
        let s = settings(criterion);
        let (mut warm, mut cold, mut clarabel) = warm_cold_and_clarabel(&f0, s);
        let mut p = base.clone();
        let [mut a, mut b, mut c] = [(); 3].map(|_| Solution::new(6, 72));
        let (mut warm_iterations, mut cold_iterations) = (0, 0);
        for k in (0..2000).step_by(10) {
            sequence_step(&base, k, &mut p);
            warm.solve(&p, &mut a).unwrap();
            cold.reset();
            cold.solve(&p, &mut b).unwrap();
            warm_iterations += a.iterations;
            cold_iterations += b.iterations;
            // The answer depends on the problem and the final working set only: warm and cold
            // starts agree bit for bit (what a restored simulator state needs).
            assert_eq!(
                a.force, b.force,
                "{criterion:?} step {k}: warm and cold forces differ"
            );
            assert_eq!(a.reserve, b.reserve, "{criterion:?} step {k}");
            assert_eq!(a.effort, b.effort, "{criterion:?} step {k}");
            if k % 100 == 0 {
                clarabel.solve(&p, &mut c).unwrap();
                assert_agree(
                    &compare(&p, &f0, s, &a, &c),
                    &format!("{criterion:?} step {k}"),
                );
            }
        }
        assert!(
            warm_iterations < cold_iterations,
            "{criterion:?}: warm {warm_iterations} >= cold {cold_iterations}"
        );
    }
}

/// Min–max at an interior effort level, one millisecond apart: the warm start's working set is
/// usually still optimal, and the finish then runs from it without the joint Newton steps (a
/// min–max solve of one box-QP iteration, which no other path gives). Warm and cold starts
/// must agree bit for bit on every step, whichever path the warm one took, and the answers
/// must agree with Clarabel's.
#[test]
fn interior_min_max_finishes_from_the_warm_working_set_bit_for_bit() {
    let (base, f0) = neck_problem(6, Demand::Feasible, 7);
    let s = settings(Criterion::MinMaxEffort);
    let (mut warm, mut cold, mut clarabel) = warm_cold_and_clarabel(&f0, s);
    let mut p = base.clone();
    let [mut a, mut b, mut c] = [(); 3].map(|_| Solution::new(6, 72));
    let mut from_working_set = 0;
    let steps = 600;
    for k in 0..steps {
        sequence_step(&base, k, &mut p);
        warm.solve(&p, &mut a).unwrap();
        cold.reset();
        cold.solve(&p, &mut b).unwrap();
        assert!(
            a.effort > 0.0 && a.effort < 1.0,
            "step {k}: t = {}",
            a.effort
        );
        from_working_set += usize::from(a.iterations == 1);
        for (x, y) in a.force.iter().zip(b.force.iter()) {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "step {k}: warm and cold forces differ"
            );
        }
        for (x, y) in a.reserve.iter().zip(b.reserve.iter()) {
            assert_eq!(x.to_bits(), y.to_bits(), "step {k}: reserves differ");
        }
        assert_eq!(a.effort.to_bits(), b.effort.to_bits(), "step {k}");
        if k % 50 == 0 {
            clarabel.solve(&p, &mut c).unwrap();
            assert_agree(&compare(&p, &f0, s, &a, &c), &format!("step {k}"));
        }
    }
    assert!(
        from_working_set > steps / 2,
        "only {from_working_set} of {steps} warm solves finished from the working set"
    );
}

/// The saturated regime: the torques exceed what the muscles can give, the reserves carry the
/// rest and min–max sits at t = 1 step after step — where the warm start checks the previous
/// working set first and skips the joint Newton step on (λ, t). Warm and cold starts must still
/// agree bit for bit, and the answer must meet the KKT conditions.
#[test]
fn a_warm_started_saturated_sequence_matches_cold_starts_bit_for_bit() {
    for criterion in CRITERIA {
        let (base, f0) = neck_problem(6, Demand::Excessive, 11);
        let s = settings(criterion);
        let mut warm = FastSolver::new(6, &f0, s).unwrap();
        let mut cold = FastSolver::new(6, &f0, s).unwrap();
        let mut p = base.clone();
        let (mut a, mut b) = (Solution::new(6, 72), Solution::new(6, 72));
        for k in (0..2000).step_by(10) {
            sequence_step(&base, k, &mut p);
            warm.solve(&p, &mut a).unwrap();
            cold.reset();
            cold.solve(&p, &mut b).unwrap();
            assert_eq!(a.force, b.force, "{criterion:?} step {k}: forces differ");
            assert_eq!(a.reserve, b.reserve, "{criterion:?} step {k}");
            assert_eq!(a.effort, b.effort, "{criterion:?} step {k}");
            if k % 200 == 0 {
                let (kkt, engaged) = fast_kkt(&p, &f0, s, &a);
                assert!(
                    kkt < if engaged { 1e-6 } else { 1e-9 },
                    "{criterion:?} step {k}: KKT {kkt}"
                );
            }
        }
        if criterion == Criterion::MinMaxEffort {
            assert_eq!(a.effort, 1.0, "the sequence should saturate");
        }
    }
}

fn arbitrary_criterion() -> impl Strategy<Value = Criterion> {
    prop::sample::select(CRITERIA.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_problems_agree(
        seed in any::<u64>(),
        n_c in 1usize..=9,
        excessive in any::<bool>(),
        criterion in arbitrary_criterion(),
        pin in 0usize..10,
    ) {
        let demand = if excessive { Demand::Excessive } else { Demand::Feasible };
        let (mut p, f0) = neck_problem(n_c, demand, seed);
        // Pin some muscles (F_min = F_max), as fatigue and stretch can.
        for i in (0..p.n_muscle()).step_by(pin + 3) {
            p.f_max[i] = p.f_min[i];
        }
        let s = settings(criterion);
        match try_solve_both(&p, &f0, s) {
            (a, Ok(b)) => {
                let c = compare(&p, &f0, s, &a, &b);
                prop_assert!(check(&c).is_ok(), "{}", check(&c).unwrap_err());
            }
            // Clarabel occasionally stops without a solution ("insufficient progress") on
            // extreme saturated problems; the fast solver must still meet the KKT conditions.
            (a, Err(_)) => {
                let (k, engaged) = fast_kkt(&p, &f0, s, &a);
                prop_assert!(k < if engaged { 1e-6 } else { 1e-9 }, "fast KKT {k} (Clarabel failed)");
            }
        }
    }

    #[test]
    fn a_warm_start_from_an_unrelated_problem_reaches_the_cold_answer(
        first in any::<u64>(),
        second in any::<u64>(),
        n_c in 1usize..=9,
        excessive in (any::<bool>(), any::<bool>()),
        criterion in arbitrary_criterion(),
    ) {
        let demand = |e: bool| if e { Demand::Excessive } else { Demand::Feasible };
        let (a, f0) = neck_problem(n_c, demand(excessive.0), first);
        let (b, _) = neck_problem(n_c, demand(excessive.1), second);
        // The solver keeps the first problem's F0 (its scales); the second brings another pose,
        // torque and bounds.
        let s = settings(criterion);
        let mut warm = FastSolver::new(n_c, &f0, s).unwrap();
        let mut cold = FastSolver::new(n_c, &f0, s).unwrap();
        let (mut x, mut y) = (Solution::new(n_c, 72), Solution::new(n_c, 72));
        warm.solve(&a, &mut x).unwrap();
        warm.solve(&b, &mut x).unwrap();
        cold.solve(&b, &mut y).unwrap();
        let (k, engaged) = fast_kkt(&b, &f0, s, &x);
        prop_assert!(k < if engaged { 1e-6 } else { 1e-9 }, "warm KKT {k}");
        // Bit for bit: the answer depends on the final working set only.
        prop_assert_eq!(&x.force, &y.force);
        prop_assert_eq!(&x.reserve, &y.reserve);
        prop_assert_eq!(x.effort, y.effort);
    }
}
