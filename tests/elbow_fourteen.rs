//! 14M (Michaud et al. 2023 §2.6.2): with identical A and B groups it is 7M; calibrated, with the
//! fatigue-weighted criterion (eq. 24), group A carries the load before group B and the hold lasts at
//! least as long as 7M's (the paper: 7M 56.6 s ≤ 14M 56.9 s).

use aviator_neck::elbow::{
    ElbowArm, ElbowAtAngle, ElbowModel, HoldRun, HoldSettings, ModelKind, SyntheticSubject,
    calibrate_models, michaud2023_synthetic_dir, static_hold,
};
use aviator_neck::fatigue::ThreeCcr;
use aviator_neck::load_sharing::Criterion;
use aviator_neck::model::elbow::ArmPosture;

fn settings(criterion: Criterion) -> HoldSettings {
    HoldSettings {
        dt: 0.01,
        max_time: 600.0,
        criterion,
    }
}

fn hold(model: &ElbowModel, at: &ElbowAtAngle, required: f64) -> HoldRun {
    let act = model.actuators(&at.muscles).unwrap();
    static_hold(&act, &model.fatigue, required, &settings(model.criterion)).unwrap()
}

/// Sum of each muscle's two group forces, in 7M order.
fn pair_sums(v: &[f64]) -> Vec<f64> {
    v.chunks(2).map(|c| c[0] + c[1]).collect()
}

#[test]
fn fourteen_with_identical_groups_is_seven() {
    let at = ElbowAtAngle::mobl(50f64.to_radians()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let j0 = arm.moment_arms_at_extension().unwrap();
    let flexor: Vec<bool> = at.muscles.iter().map(|a| a.is_flexor()).collect();
    let f = ThreeCcr::new(0.0097, 0.00094, 15.0);
    let build = |kind, criterion| {
        ElbowModel::new(
            kind,
            0.59,
            0.93,
            j0.clone(),
            flexor.clone(),
            f,
            Some(f),
            criterion,
        )
        .unwrap()
    };
    let seven = build(ModelKind::SevenMuscle, Criterion::SumForceSquared);
    let mvc = ElbowAtAngle::mvc(&seven.actuators(&at.muscles).unwrap()).unwrap();
    let required = 0.66 * mvc;
    // With φ = 1/2 each criterion splits a muscle's force equally between its halves and
    // weighs every muscle by the same factor: 7M exactly. (Eq. 24 with equal rates is Σ F².)
    for (phi, c14, c7) in [
        (0.5, Criterion::SumForceSquared, Criterion::SumForceSquared),
        (0.5, Criterion::FatigueWeighted, Criterion::SumForceSquared),
        (
            0.5,
            Criterion::SumEffortSquared,
            Criterion::SumEffortSquared,
        ),
    ] {
        let fourteen = build(ModelKind::FourteenMuscle { fraction_a: phi }, c14);
        let seven = build(ModelKind::SevenMuscle, c7);
        let r14 = hold(&fourteen, &at, required);
        let r7 = hold(&seven, &at, required);
        let (t14, t7) = (r14.failure_time.unwrap(), r7.failure_time.unwrap());
        println!("φ = {phi}, {c14:?}: 14M {t14} s, 7M {t7} s");
        assert_eq!(r14.samples.len(), r7.samples.len(), "{c14:?}");
        assert!((t14 - t7).abs() < 1e-9, "{c14:?}: {t14} vs {t7}");
        for (a, b) in r14.samples.iter().zip(&r7.samples) {
            assert!((a.available - b.available).abs() < 1e-6, "{}", a.time);
            for (x, y) in pair_sums(&a.force).iter().zip(&b.force) {
                assert!(
                    (x - y).abs() < 1e-5 * (1.0 + y.abs()),
                    "{} s: {x} vs {y}",
                    a.time
                );
            }
        }
    }
}

/// With φ ≠ 1/2 the halves share unequally (Σ F² splits equally, Σ (F/F_max)² as F_max²), but
/// with one F, R, r for all groups 3CCr is linear in the active load, so the hold still fails
/// at 7M's time (docs/elbow.md).
#[test]
fn identical_groups_fail_at_sevens_time_whatever_the_split() {
    let at = ElbowAtAngle::mobl(50f64.to_radians()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let j0 = arm.moment_arms_at_extension().unwrap();
    let flexor: Vec<bool> = at.muscles.iter().map(|a| a.is_flexor()).collect();
    let f = ThreeCcr::new(0.0097, 0.00094, 15.0);
    let seven = ElbowModel::new(
        ModelKind::SevenMuscle,
        0.59,
        0.93,
        j0.clone(),
        flexor.clone(),
        f,
        None,
        Criterion::SumForceSquared,
    )
    .unwrap();
    let required = 0.66 * ElbowAtAngle::mvc(&seven.actuators(&at.muscles).unwrap()).unwrap();
    let t7 = hold(&seven, &at, required).failure_time.unwrap();
    for phi in [0.3, 0.7] {
        for c in [Criterion::SumForceSquared, Criterion::SumEffortSquared] {
            let m = ElbowModel::new(
                ModelKind::FourteenMuscle { fraction_a: phi },
                0.59,
                0.93,
                j0.clone(),
                flexor.clone(),
                f,
                Some(f),
                c,
            )
            .unwrap();
            let t = hold(&m, &at, required).failure_time.unwrap();
            assert!(
                (t - t7).abs() <= 0.02 + 1e-9,
                "φ {phi}, {c:?}: {t} s vs {t7} s"
            );
        }
    }
}

#[test]
fn calibrated_fourteen_recruits_group_a_first_and_outlasts_seven() {
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let c = calibrate_models(&subject, &mut arm).unwrap();
    let at = ElbowAtAngle::from_model(arm.model(), 50f64.to_radians()).unwrap();
    let fourteen = &c.models[2];
    assert_eq!(fourteen.criterion, Criterion::FatigueWeighted);
    let r14 = hold(fourteen, &at, c.required);
    let r7 = hold(&c.models[1], &at, c.required);
    let (t14, t7) = (r14.failure_time.unwrap(), r7.failure_time.unwrap());
    println!("failure: 7M {t7} s, 14M {t14} s");
    assert!(t7 <= t14, "7M {t7} s, 14M {t14} s");
    let act = fourteen.actuators(&at.muscles).unwrap();
    let mut b_used = false;
    for s in &r14.samples[..r14.samples.len() - 1] {
        for (m, pair) in act.chunks(2).enumerate() {
            if !pair[0].is_flexor() {
                continue;
            }
            let (aa, ab) = (s.activation[2 * m], s.activation[2 * m + 1]);
            let cap_a = 1.0 - s.compartments[2 * m][2];
            // Eq. 24's weights F_A < F_B: group B works harder than group A (relative to their
            // F0) only once group A gives all it has left.
            if ab > 1e-6 {
                b_used = true;
                assert!(
                    ab < aa || aa >= cap_a - 1e-4,
                    "{} s, {}: B at {ab} while A at {aa} of {cap_a}",
                    s.time,
                    pair[0].hill.name
                );
            }
        }
    }
    assert!(b_used, "group B never worked");
    // Fatigue: group B's MF rises faster than group A's wherever it works.
    let last = &r14.samples[r14.samples.len() - 2];
    let flexor_mf: Vec<(f64, f64)> = act
        .chunks(2)
        .enumerate()
        .filter(|(_, p)| p[0].is_flexor())
        .map(|(m, _)| (last.compartments[2 * m][2], last.compartments[2 * m + 1][2]))
        .collect();
    println!("flexors' (MF_A, MF_B) before failure: {flexor_mf:?}");
    assert!(flexor_mf.iter().any(|(a, b)| b > a));
}
