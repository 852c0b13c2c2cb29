//! The closed-form one-row load sharing (`elbow::OneRowSharing`) against the general solver
//! (`load_sharing::LoadSharing`, its fast solver) on random one-row problems: the same forces,
//! reserve and multiplier to 1e-9, for the three least-squares criteria, with muscles at either
//! bound, negative moment arms (antagonists), zero moment arms and reserves carrying what the
//! muscles cannot; and warm starts from a previous problem give what a cold start gives.

use aviator_neck::elbow::OneRowSharing;
use aviator_neck::load_sharing::{Criterion, LoadSharing, Settings};
use proptest::prelude::*;

#[derive(Debug, Clone)]
struct Case {
    f0: Vec<f64>,
    arms: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    rates: Vec<f64>,
    tau: f64,
}

fn case() -> impl Strategy<Value = Case> {
    (1usize..=14)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(50.0f64..2000.0, n),
                prop::collection::vec(prop_oneof![8 => -0.05f64..0.05, 1 => Just(0.0)], n),
                prop::collection::vec((0.0f64..0.3, 0.0f64..1.0), n),
                prop::collection::vec(0.0005f64..0.05, n),
                -150.0f64..150.0,
            )
        })
        .prop_map(|(f0, arms, bounds, rates, tau)| {
            let lo: Vec<f64> = f0.iter().zip(&bounds).map(|(f, b)| f * b.0).collect();
            let hi: Vec<f64> = lo
                .iter()
                .zip(&f0)
                .zip(&bounds)
                .map(|((l, f), b)| l + (f - l) * b.1)
                .collect();
            Case {
                f0,
                arms,
                lo,
                hi,
                rates,
                tau,
            }
        })
}

fn criterion() -> impl Strategy<Value = Criterion> {
    prop_oneof![
        Just(Criterion::SumForceSquared),
        Just(Criterion::SumEffortSquared),
        Just(Criterion::FatigueWeighted),
    ]
}

/// Forces (N), reserve (N·m) and multiplier of one solve.
type Answer = (Vec<f64>, f64, f64);

/// The answers of both solvers on `c`; `one` may be warm from an earlier case.
fn solve_both(one: &mut OneRowSharing, general: &mut LoadSharing, c: &Case) -> (Answer, Answer) {
    let fill = |p: &mut aviator_neck::load_sharing::Problem| {
        p.moment_arms.copy_from_slice(&c.arms);
        p.f_min.copy_from_slice(&c.lo);
        p.f_max.copy_from_slice(&c.hi);
        p.fatigue_rate.copy_from_slice(&c.rates);
        p.tau[0] = c.tau;
    };
    fill(one.problem_mut());
    fill(general.problem_mut());
    let a = one.solve().unwrap();
    let a = (a.force.as_slice().to_vec(), a.reserve[0], a.multiplier[0]);
    let b = general.solve().unwrap();
    let b = (b.force.as_slice().to_vec(), b.reserve[0], b.multiplier[0]);
    (a, b)
}

fn assert_same(c: &Case, a: &Answer, b: &Answer, tol: f64) {
    for (i, (x, y)) in a.0.iter().zip(&b.0).enumerate() {
        assert!(
            (x - y).abs() <= tol * c.f0[i],
            "force {i}: closed form {x}, general {y} ({c:?})"
        );
    }
    assert!(
        (a.1 - b.1).abs() <= tol * (1.0 + c.tau.abs()),
        "reserve: closed form {}, general {} ({c:?})",
        a.1,
        b.1
    );
    // The multiplier is w_res·r: compare it on the reserve's scale.
    assert!(
        (a.2 - b.2).abs() <= 1e6 * tol * (1.0 + c.tau.abs()),
        "multiplier: closed form {}, general {} ({c:?})",
        a.2,
        b.2
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn the_closed_form_is_the_general_solution(c in case(), warm in case(), k in criterion()) {
        let settings = Settings { criterion: k, ..Settings::default() };
        let mut one = OneRowSharing::new(&c.f0, settings).unwrap();
        let mut general = LoadSharing::new(1, &c.f0, settings).unwrap();
        let (a, b) = solve_both(&mut one, &mut general, &c);
        assert_same(&c, &a, &b, 1e-9);
        // Moments balance: Σ R F + r = τ.
        let m: f64 = a.0.iter().zip(&c.arms).map(|(f, r)| f * r).sum::<f64>() + a.1;
        prop_assert!((m - c.tau).abs() <= 1e-9 * (1.0 + c.tau.abs()));
        // Warm from another problem of the same size (its bounds and τ), then this one again:
        // the same bits as cold.
        if warm.f0.len() == c.f0.len() {
            let w = Case { f0: c.f0.clone(), ..warm };
            solve_both(&mut one, &mut general, &w);
            let (again, _) = solve_both(&mut one, &mut general, &c);
            prop_assert_eq!(&again.0, &a.0);
            prop_assert_eq!(again.1.to_bits(), a.1.to_bits());
        }
    }
}

#[test]
fn a_hold_warm_starts_and_min_max_is_refused() {
    let f0 = [600.0, 400.0, 900.0];
    let s = Settings {
        criterion: Criterion::SumForceSquared,
        ..Settings::default()
    };
    let mut one = OneRowSharing::new(&f0, s).unwrap();
    let p = one.problem_mut();
    p.moment_arms.copy_from_slice(&[0.03, 0.02, -0.025]);
    p.f_min.copy_from_slice(&[0.0, 0.0, 40.0]);
    p.f_max.copy_from_slice(&[600.0, 400.0, 900.0]);
    p.tau[0] = 20.0;
    let cold = one.solve().unwrap().clone();
    assert!(cold.iterations > 0, "the first solve sorts the breakpoints");
    let warm = one.solve().unwrap().clone();
    assert_eq!(
        warm.iterations, 0,
        "the same problem again is the last set's"
    );
    assert_eq!(warm.force, cold.force);
    // The antagonist stays at its passive force; the flexors share 20 + 0.025·40 N·m.
    assert_eq!(cold.force[2], 40.0);
    let m = 0.03 * cold.force[0] + 0.02 * cold.force[1];
    assert!((m + cold.reserve[0] - 21.0).abs() < 1e-12);
    let min_max = Settings {
        criterion: Criterion::MinMaxEffort,
        ..Settings::default()
    };
    assert!(OneRowSharing::new(&f0, min_max).is_err());
}
