//! Property tests: conservation and bounds under random target profiles, for every model, and
//! agreement of the exact step with many small RK4 steps.

use aviator_neck::fatigue::{
    Compartments, FatigueModel, FibreSplit, FixedStepFatigue, Integrator, Liu, MuscleFatigue,
    RestRule, ThreeCc, ThreeCcr, ZhouZa,
};
use proptest::prelude::*;

fn three_cc() -> impl Strategy<Value = ThreeCc> {
    (0.0..0.2f64, 0.0..0.05f64, 0.05..200.0f64, 0.05..200.0f64).prop_map(|(f, r, ld, lr)| ThreeCc {
        fatigue_rate: f,
        recovery_rate: r,
        development_gain: ld,
        relaxation_gain: lr,
    })
}

fn three_ccr() -> impl Strategy<Value = ThreeCcr> {
    (
        three_cc(),
        1.0..60.0f64,
        prop_oneof![Just(None), (0.0..0.2f64).prop_map(Some)],
    )
        .prop_map(|(base, mult, th)| ThreeCcr {
            base,
            rest_multiplier: mult,
            rest_rule: th.map_or(RestRule::MaGeTl, |threshold| RestRule::TlZero { threshold }),
        })
}

fn model() -> impl Strategy<Value = FatigueModel> {
    prop_oneof![
        three_cc().prop_map(FatigueModel::ThreeCc),
        three_ccr().prop_map(FatigueModel::ThreeCcr),
        (0.0..0.2f64, 0.0..0.05f64, 0.002..0.1f64, 0.005..0.2f64).prop_map(|(f, r, ta, td)| {
            FatigueModel::Zhou(ZhouZa {
                fatigue_rate: f,
                recovery_rate: r,
                activation_time_constant: ta,
                deactivation_time_constant: td,
            })
        }),
        (0.0..0.2f64, 0.0..0.05f64, 0.0..50.0f64).prop_map(|(f, r, b)| FatigueModel::Liu(Liu {
            fatigue_rate: f,
            recovery_rate: r,
            effort_rate: b,
        })),
        (0.05..0.95f64, three_ccr(), three_ccr()).prop_map(|(phi, a, b)| {
            FatigueModel::FibreSplit(FibreSplit {
                fraction_a: phi,
                group_a: a,
                group_b: b,
            })
        }),
    ]
}

/// Targets with a good share of exact 0 and 1, durations from 1 ms to 200 s.
fn profile() -> impl Strategy<Value = Vec<(f64, f64)>> {
    let target = prop_oneof![Just(0.0), Just(1.0), 0.0..=1.0f64];
    let dt = prop_oneof![Just(1e-3), Just(0.01), Just(0.1), Just(1.0), 0.0..200.0f64];
    prop::collection::vec((target, dt), 1..40)
}

/// The largest jump of a recovery rate under the `MaGeTl` rule, (r − 1)·R (1/s), over the
/// model's groups (0 when no group uses the rule): R becomes r·R when MA reaches TL.
fn ma_ge_tl_jump(m: &FatigueModel) -> f64 {
    let jump = |p: &ThreeCcr| match p.rest_rule {
        RestRule::MaGeTl => (p.rest_multiplier - 1.0) * p.base.recovery_rate,
        _ => 0.0,
    };
    match m {
        FatigueModel::ThreeCcr(p) => jump(p),
        FatigueModel::FibreSplit(s) => jump(&s.group_a).max(jump(&s.group_b)),
        _ => 0.0,
    }
}

fn uses_ma_ge_tl(m: &FatigueModel) -> bool {
    let rule = |p: &ThreeCcr| p.rest_rule == RestRule::MaGeTl;
    match m {
        FatigueModel::ThreeCcr(p) => rule(p),
        FatigueModel::FibreSplit(s) => rule(&s.group_a) || rule(&s.group_b),
        _ => false,
    }
}

fn bits(s: &MuscleFatigue) -> [u64; MuscleFatigue::N_VALUES] {
    let mut v = [0.0; MuscleFatigue::N_VALUES];
    s.write_values(&mut v).unwrap();
    v.map(f64::to_bits)
}

/// Compartments with MA + MR = TL − `offset` (MF = 1 − TL + offset, inside [0, 1]) and MA the
/// share `ma_share` of what is left: on the tracking/exhausted boundary, or just off it.
fn on_boundary(tl: f64, offset: f64, ma_share: f64) -> Compartments {
    let mf = ((1.0 - tl) + offset).clamp(0.0, 1.0);
    let ma = ma_share * (1.0 - mf).min(tl);
    Compartments::from_values(ma, ((1.0 - mf) - ma).max(0.0), mf).unwrap()
}

/// The plain exact step, and [`FixedStepFatigue::step_values`] on the values of the same
/// muscle, `n` steps from `start` under targets `tl + k·drift` (clamped to [0, 1]); every
/// step's values and outputs must be the same bits.
fn fixed_values_follow_plain(
    m: &FatigueModel,
    h: f64,
    start: MuscleFatigue,
    tl: f64,
    drift: f64,
    n: usize,
) -> Result<(), TestCaseError> {
    let fixed = FixedStepFatigue::new(*m, h).unwrap();
    let mut plain = start;
    let mut values = [0.0; MuscleFatigue::N_VALUES];
    start.write_values(&mut values).unwrap();
    // The same muscle through the loop over all muscles, with a rested one beside it.
    let mut all = [[0.0; MuscleFatigue::N_VALUES]; 2];
    MuscleFatigue::rested(m).write_values(&mut all[0]).unwrap();
    all[1] = values;
    let mut rested = MuscleFatigue::rested(m);
    for k in 0..n {
        let target = (tl + k as f64 * drift).clamp(0.0, 1.0);
        plain.step(m, target, h).unwrap();
        let (active, fatigued) = fixed.step_values(&mut values, target).unwrap();
        prop_assert_eq!(values.map(f64::to_bits), bits(&plain), "step {}", k);
        prop_assert_eq!(active.to_bits(), plain.active().to_bits());
        prop_assert_eq!(fatigued.to_bits(), plain.fatigued().to_bits());
        let (mut all_active, mut all_fatigued) = ([0.0; 2], [0.0; 2]);
        fixed
            .step_all_values(&mut all, &[0.5, target], &mut all_active, &mut all_fatigued)
            .unwrap();
        rested.step(m, 0.5, h).unwrap();
        prop_assert_eq!(all[0].map(f64::to_bits), bits(&rested));
        prop_assert_eq!(all[1].map(f64::to_bits), values.map(f64::to_bits));
        prop_assert_eq!(
            all_active.map(f64::to_bits),
            [rested.active(), active].map(f64::to_bits)
        );
        prop_assert_eq!(
            all_fatigued.map(f64::to_bits),
            [rested.fatigued(), fatigued].map(f64::to_bits)
        );
        let mut back = MuscleFatigue::rested(m);
        back.read_trusted_values(&values);
        prop_assert_eq!(
            fixed.capacity_of_values(&values).to_bits(),
            back.capacity().to_bits()
        );
    }
    Ok(())
}

fn check(s: &MuscleFatigue) -> Result<(), TestCaseError> {
    let groups = [s.group_a(), s.group_b()];
    for g in groups {
        for v in [g.active(), g.resting(), g.fatigued()] {
            prop_assert!(
                (0.0..=1.0).contains(&v),
                "compartment {v} outside [0, 1]: {s:?}"
            );
        }
        prop_assert!((g.active() + g.resting() + g.fatigued() - 1.0).abs() <= 1e-12);
    }
    prop_assert!((s.active() + s.resting() + s.fatigued() - 1.0).abs() <= 1e-12);
    Ok(())
}

/// The loop over all muscles stops at the first bad target, naming its muscle, with the
/// muscles before it stepped and those after it left as they were.
#[test]
fn step_all_values_stops_at_the_first_bad_target() {
    let models = [
        FatigueModel::Zhou(ZhouZa {
            fatigue_rate: 0.01,
            recovery_rate: 0.002,
            activation_time_constant: 0.01,
            deactivation_time_constant: 0.04,
        }),
        FatigueModel::None,
    ];
    for m in models {
        let fixed = FixedStepFatigue::new(m, 1e-3).unwrap();
        let mut rested = [0.0; MuscleFatigue::N_VALUES];
        MuscleFatigue::rested(&m).write_values(&mut rested).unwrap();
        let mut all = [rested; 3];
        let (mut active, mut fatigued) = ([0.0; 3], [0.0; 3]);
        let err = fixed
            .step_all_values(&mut all, &[0.5, f64::NAN, 0.5], &mut active, &mut fatigued)
            .unwrap_err();
        assert_eq!(err.0, 1, "{m:?}");
        let mut first = rested;
        let stepped = fixed.step_values(&mut first, 0.5).unwrap();
        assert_eq!(all[0].map(f64::to_bits), first.map(f64::to_bits), "{m:?}");
        assert_eq!((active[0], fatigued[0]), stepped, "{m:?}");
        assert_eq!(all[2], rested, "{m:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn exact_step_conserves_and_stays_in_bounds(m in model(), prof in profile()) {
        let mut s = MuscleFatigue::rested(&m);
        for (tl, dt) in prof {
            s.step(&m, tl, dt).unwrap();
            check(&s)?;
        }
    }

    #[test]
    fn exact_step_matches_fine_rk4(m in model(), prof in prop::collection::vec((0.0..=1.0f64, 0.0..3.0f64), 1..6)) {
        // One exact step per segment against RK4 at ~1e-4 s: independent implementations. A
        // fibre split re-balances its groups at every step, so there both take the same steps.
        let split = matches!(m, FatigueModel::FibreSplit(_));
        let mut exact = MuscleFatigue::rested(&m);
        let mut refr = exact;
        for (tl, dt) in prof {
            let n = (dt / 1e-4).ceil().max(1.0) as usize;
            if split {
                for _ in 0..n {
                    exact.step(&m, tl, dt / n as f64).unwrap();
                }
            } else {
                exact.step(&m, tl, dt).unwrap();
            }
            for _ in 0..n {
                refr.step_with(&m, tl, dt / n as f64, Integrator::Rk4).unwrap();
            }
            // The `MaGeTl` rule switches R → r·R with the state, a jump in the right-hand side
            // where RK4 is only first order: its error is about h·(r − 1)·R per crossing of
            // MA = TL (4e-6 at h = 1e-4 for typical rates), converging to the exact step as h
            // shrinks; in a fibre split group A's jump also reaches group B through the
            // re-balanced targets (seen: 1.6e-4 at h = 1e-4 with (r − 1)·R = 2.5 /s, 1.3e-5 at
            // 1e-5, 1.3e-6 at 1e-6). So the bound grows with the jump, 4 crossings' worth.
            let tol = if uses_ma_ge_tl(&m) {
                1e-4 + 4.0 * 1e-4 * ma_ge_tl_jump(&m)
            } else {
                1e-6
            };
            for (a, b) in [(exact.group_a(), refr.group_a()), (exact.group_b(), refr.group_b())] {
                prop_assert!((a.active() - b.active()).abs() < tol, "{a:?} vs {b:?}");
                prop_assert!((a.fatigued() - b.fatigued()).abs() < tol, "{a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn step_splitting_is_consistent(m in model(), tl in 0.0..=1.0f64, dt in 0.0..100.0f64, k in 2usize..20) {
        // One exact step of dt equals k exact steps of dt/k (the semigroup property).
        let mut one = MuscleFatigue::rested(&m);
        one.step(&m, 0.7, 30.0).unwrap();
        let mut many = one;
        one.step(&m, tl, dt).unwrap();
        // A fibre split re-balances its groups at every step, so only single-group models
        // have the semigroup property exactly.
        prop_assume!(!matches!(m, FatigueModel::FibreSplit(_)));
        for _ in 0..k {
            many.step(&m, tl, dt / k as f64).unwrap();
        }
        prop_assert!((one.active() - many.active()).abs() < 1e-9);
        prop_assert!((one.fatigued() - many.fatigued()).abs() < 1e-9);
    }

    #[test]
    fn fixed_step_tables_give_the_plain_exact_step_bit_for_bit(
        m in model(),
        h in prop_oneof![Just(1e-3), 1e-4..0.5f64],
        prof in prop::collection::vec((prop_oneof![Just(0.0), Just(1.0), 0.0..=1.0f64], 1usize..400), 1..12),
    ) {
        // Every regime (exhausted too: long holds at 1) and both rest states (holds at 0) are
        // met; the fixed-step tables must stand for exactly the flows they replace.
        let fixed = FixedStepFatigue::new(m, h).unwrap();
        let mut plain = MuscleFatigue::rested(&m);
        let mut tabled = plain;
        for (tl, n) in prof {
            for _ in 0..n {
                plain.step(&m, tl, h).unwrap();
                tabled.step_fixed(&fixed, tl).unwrap();
                prop_assert_eq!(plain, tabled);
            }
        }
    }

    #[test]
    fn fixed_step_values_give_the_plain_exact_step_bit_for_bit(
        m in model(),
        h in prop_oneof![Just(1e-3), 1e-4..0.5f64],
        prof in prop::collection::vec((prop_oneof![Just(0.0), Just(1.0), 0.0..=1.0f64], 1usize..400), 1..12),
    ) {
        // The simulator's per-muscle step on its state values, through every regime.
        let mut start = MuscleFatigue::rested(&m);
        for (tl, n) in prof {
            fixed_values_follow_plain(&m, h, start, tl, 0.0, n)?;
            for _ in 0..n {
                start.step(&m, tl, h).unwrap();
            }
        }
    }

    #[test]
    fn fixed_step_on_the_exhaustion_boundary_gives_the_plain_exact_step_bit_for_bit(
        m in model(),
        h in prop_oneof![Just(1e-3), 1e-4..0.05f64],
        tl in prop_oneof![Just(1.0), 0.0..=1.0f64],
        offset in prop_oneof![Just(0.0), -4e-15..4e-15f64, -1e-6..1e-6f64],
        ma_share in prop_oneof![Just(0.0), Just(1.0), 0.0..=1.0f64],
        drift in prop_oneof![Just(0.0), -1e-5..1e-5f64],
        n in 1usize..200,
    ) {
        // A muscle sliding along MA + MR = TL: it starts on the boundary (to round-off) or just
        // off it, on either side, under a target held or drifting a little, as the simulator's
        // saturated muscles do; the fast paths' switch at t = 0 and their exhausted steps must
        // be those of the piece loop.
        let c = on_boundary(tl, offset, ma_share);
        let start = MuscleFatigue::from_groups(&m, c, c);
        fixed_values_follow_plain(&m, h, start, tl, drift, n)?;
        let mut plain = start;
        let mut tabled = start;
        let fixed = FixedStepFatigue::new(m, h).unwrap();
        for k in 0..n {
            let target = (tl + k as f64 * drift).clamp(0.0, 1.0);
            plain.step(&m, target, h).unwrap();
            tabled.step_fixed(&fixed, target).unwrap();
            prop_assert_eq!(bits(&plain), bits(&tabled), "step {}", k);
        }
    }

    #[test]
    fn values_round_trip(m in model(), prof in profile()) {
        let mut s = MuscleFatigue::rested(&m);
        for (tl, dt) in prof {
            s.step(&m, tl, dt).unwrap();
        }
        let mut v = [0.0; MuscleFatigue::N_VALUES];
        s.write_values(&mut v).unwrap();
        let mut back = MuscleFatigue::rested(&m);
        back.read_values(&v).unwrap();
        prop_assert_eq!(back.group_a().active(), s.group_a().active());
        prop_assert_eq!(back.group_a().fatigued(), s.group_a().fatigued());
        prop_assert_eq!(back.group_b().active(), s.group_b().active());
        prop_assert!((back.capacity() - s.capacity()).abs() < 1e-15);
    }
}
