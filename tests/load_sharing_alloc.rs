//! The fast load-sharing solver allocates nothing per solve: all memory is sized at construction.
//! A counting global allocator sees every allocation made by this test binary.

mod alloc_counter;

use alloc_counter::count_allocations;

mod load_sharing_support;

use aviator_neck::load_sharing::{
    ClarabelSolver, Criterion, FastSolver, LoadSharing, Settings, Solution, SolverKind,
};
use load_sharing_support::{Demand, neck_problem, sequence_step};

const CRITERIA: [Criterion; 4] = [
    Criterion::MinMaxEffort,
    Criterion::SumForceSquared,
    Criterion::SumEffortSquared,
    Criterion::FatigueWeighted,
];

#[test]
fn fast_solves_allocate_nothing() {
    // Guards the guard: if counting were broken, the checks below would pass vacuously.
    let n = count_allocations(|| {
        let v: Vec<u8> = std::hint::black_box(Vec::with_capacity(64));
        drop(v);
    });
    assert_eq!(n, 1);

    for n_c in [6, 9] {
        for demand in [Demand::Feasible, Demand::Excessive] {
            let (base, f0) = neck_problem(n_c, demand, 42);
            for criterion in CRITERIA {
                let settings = Settings {
                    criterion,
                    ..Settings::default()
                };
                let mut fast = FastSolver::new(n_c, &f0, settings).unwrap();
                let mut ls = LoadSharing::new(n_c, &f0, settings).unwrap();
                let mut p = base.clone();
                let mut out = Solution::new(n_c, f0.len());
                fast.solve(&p, &mut out).unwrap();
                // Warm steps along a sequence, cold starts, and the wrapper.
                let n = count_allocations(|| {
                    for k in 0..50 {
                        sequence_step(&base, 20 * k, &mut p);
                        fast.solve(&p, &mut out).unwrap();
                    }
                    fast.reset();
                    fast.solve(&p, &mut out).unwrap();
                });
                assert_eq!(
                    n, 0,
                    "{criterion:?}, {n_c} coordinates, {demand:?}: {n} allocations"
                );
                *ls.problem_mut() = p.clone();
                let n = count_allocations(|| {
                    for _ in 0..5 {
                        ls.solve().unwrap();
                    }
                });
                assert_eq!(n, 0, "LoadSharing {criterion:?}: {n} allocations");
            }
        }
    }

    // For the record (not a requirement): what a Clarabel solve allocates.
    let (p, f0) = neck_problem(6, Demand::Feasible, 42);
    let settings = Settings {
        criterion: Criterion::SumEffortSquared,
        solver: SolverKind::Clarabel,
        ..Settings::default()
    };
    let mut clarabel = ClarabelSolver::new(6, &f0, settings).unwrap();
    let mut out = Solution::new(6, f0.len());
    clarabel.solve(&p, &mut out).unwrap();
    let n = count_allocations(|| clarabel.solve(&p, &mut out).unwrap());
    eprintln!("a Clarabel solve made {n} allocations");
}
