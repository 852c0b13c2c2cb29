//! The static hold of Michaud et al. 2023 on the uncalibrated MoBL-ARMS 41 elbow at the paper's
//! posture (2M and 7M):
//! fatigue only rises, the available moment only falls, failure comes, and it comes where the
//! available moment meets the required one; a one-muscle hold fails when the fatigue library
//! alone says it must, and near the 3CCr closed form.

use aviator_neck::elbow::{
    Actuator, DUMBBELL_SHARE_OF_MVC, ElbowAtAngle, HoldRun, HoldSettings, STATIC_HOLD_ANGLE_DEG,
    lump_two_muscle, static_hold,
};
use aviator_neck::fatigue::presets::find_preset;
use aviator_neck::fatigue::{
    FatigueModel, Integrator, MuscleFatigue, TargetProfile, ThreeCcr, first_failure,
};
use aviator_neck::load_sharing::Criterion;
use aviator_neck::muscle::hill::HillMuscle;

const DT: f64 = 0.01;

fn settings() -> HoldSettings {
    HoldSettings {
        dt: DT,
        max_time: 600.0,
        criterion: Criterion::SumForceSquared,
    }
}

fn check_hold(label: &str, actuators: &[Actuator], run: &HoldRun) {
    let t_fail = run
        .failure_time
        .unwrap_or_else(|| panic!("{label}: no failure within 600 s"));
    assert!(
        t_fail.is_finite() && t_fail > 1.0,
        "{label}: failure at {t_fail} s"
    );
    let s = &run.samples;
    assert!(s.len() > 2);
    let required = s[0].required;
    for w in s.windows(2) {
        // The available moment never rises during the hold.
        assert!(
            w[1].available <= w[0].available + 1e-12,
            "{label} at {} s: available {} after {}",
            w[1].time,
            w[1].available,
            w[0].available
        );
        for (i, a) in actuators.iter().enumerate() {
            let (mf0, mf1) = (w[0].compartments[i][2], w[1].compartments[i][2]);
            assert!(
                mf1 >= mf0 - 1e-12,
                "{label} {} at {} s: MF {mf1} after {mf0}",
                a.hill.name,
                w[1].time
            );
        }
    }
    let first = &s[0];
    let last = &s[s.len() - 1];
    assert!(
        last.available < first.available - 1.0,
        "{label}: barely fell"
    );
    for (i, a) in actuators.iter().enumerate() {
        let mf = last.compartments[i][2];
        if a.is_flexor() {
            assert!(mf > 0.05, "{label} {}: MF {mf} at failure", a.hill.name);
        }
    }
    // The muscles carry the whole moment before failure (no reserve), to the solver's tolerance.
    for x in &s[..s.len() - 1] {
        let moment: f64 = actuators
            .iter()
            .zip(&x.force)
            .map(|(a, f)| a.moment_arm * f)
            .sum();
        assert!(
            (moment - required).abs() < 1e-6 * required && x.reserve.abs() < 1e-6,
            "{label} at {} s: muscles {moment} + reserve {} for {required}",
            x.time,
            x.reserve
        );
    }
    // Failure is where the available moment crosses the required one, within one step.
    let before = &s[s.len() - 2];
    assert!(before.available >= required && last.available < required);
    let drop = before.available - last.available;
    assert!(
        drop < 1e-3 * required,
        "{label}: the available moment fell {drop} N·m in the failing step"
    );
}

#[test]
fn two_and_seven_muscle_holds_fatigue_and_fail_where_the_moments_meet() {
    let arm = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians()).unwrap();
    assert!(
        arm.gravity_moment > 0.0 && arm.moment_per_kg > 0.0,
        "{arm:?}"
    );
    let fatigue = find_preset("rakshit-2021-elbow-flexor-male").unwrap().model;
    let seven = arm.muscles.clone();
    let two = lump_two_muscle(&seven);
    assert_eq!(two.len(), 2);
    let f0 = |flexor: bool| -> f64 {
        seven
            .iter()
            .filter(|a| a.is_flexor() == flexor)
            .map(|a| a.hill.max_isometric_force)
            .sum()
    };
    assert!((two[0].hill.max_isometric_force - f0(true)).abs() < 1e-9);
    assert!((two[1].hill.max_isometric_force - f0(false)).abs() < 1e-9);
    assert_eq!(seven.iter().filter(|a| a.is_flexor()).count(), 4);
    for (label, actuators) in [("2M", two), ("7M", seven)] {
        let mvc = ElbowAtAngle::mvc(&actuators).unwrap();
        let mass = arm
            .dumbbell_mass(&actuators, DUMBBELL_SHARE_OF_MVC)
            .unwrap();
        let required = arm.required_moment(mass);
        assert!(
            required < mvc && required > 0.5 * mvc,
            "{label}: {required} of {mvc}"
        );
        let run = static_hold(
            &actuators,
            &vec![fatigue; actuators.len()],
            required,
            &settings(),
        )
        .unwrap();
        assert!((run.samples[0].available - mvc).abs() < 1e-9 * mvc);
        check_hold(label, &actuators, &run);
    }
}

#[test]
fn one_muscle_hold_fails_when_the_fatigue_library_alone_says() {
    let actuator = Actuator {
        hill: HillMuscle {
            name: "flexor".to_string(),
            max_isometric_force: 1000.0,
            optimal_fiber_length: 0.1,
            tendon_slack_length: 0.2,
            fiber_width: 0.0,
            max_contraction_velocity: 1.0,
            minimum_activation: 0.0,
        },
        length: 0.3,
        speed: 0.0,
        moment_arm: 0.04,
    };
    let (f, r) = (0.01, 0.002);
    let model = FatigueModel::ThreeCcr(ThreeCcr::new(f, r, 3.0));
    let fresh = actuator.bounds(1.0).unwrap();
    let tl = 0.6;
    let required = actuator.moment_arm * fresh.force_at_activation(tl);
    let run = static_hold(
        std::slice::from_ref(&actuator),
        &[model],
        required,
        &settings(),
    )
    .unwrap();
    check_hold("one muscle", std::slice::from_ref(&actuator), &run);
    let t_hold = run.failure_time.unwrap();
    // Until the failing step, where F_max no longer reaches the required force.
    for s in &run.samples[..run.samples.len() - 1] {
        assert!(
            (s.activation[0] - tl).abs() < 1e-9,
            "{} s: a = {}",
            s.time,
            s.activation[0]
        );
    }
    let profile = TargetProfile::constant(tl, 600.0).unwrap();
    let t_lib = first_failure(
        &model,
        MuscleFatigue::rested(&model),
        &profile,
        DT,
        Integrator::Exact,
    )
    .unwrap()
    .unwrap();
    assert!(
        t_hold >= t_lib - 1e-9 && t_hold <= t_lib + DT + 1e-9,
        "hold {t_hold} s, library {t_lib} s"
    );
    // With M_A = TL throughout, dM_F/dt = F·TL − R·M_F, and 1 − M_F = TL at
    // t* = −ln(1 − R(1 − TL)/(F·TL))/R; the controller's lag (LD = 10 1/s) delays it slightly.
    let closed = -(1.0 - r * (1.0 - tl) / (f * tl)).ln() / r;
    println!("one muscle: hold {t_hold} s, library {t_lib} s, closed form {closed} s");
    assert!(
        t_hold > closed && t_hold < closed + 0.5,
        "hold {t_hold} s, closed form {closed} s"
    );
}

#[test]
fn out_of_range_inputs_are_refused_by_name() {
    let arm = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians()).unwrap();
    let fatigue = find_preset("rakshit-2021-elbow-flexor-male").unwrap().model;
    let bad_step = HoldSettings {
        dt: 0.0,
        ..settings()
    };
    let models = vec![fatigue; arm.muscles.len()];
    let e = static_hold(&arm.muscles, &models, 30.0, &bad_step).unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
    let e = static_hold(&arm.muscles, &models, -1.0, &settings()).unwrap_err();
    assert!(e.to_string().contains("required"), "{e}");
    let e = static_hold(&arm.muscles, &models[..3], 30.0, &settings()).unwrap_err();
    assert!(e.to_string().contains("fatigue models"), "{e}");
    let e = static_hold(&arm.muscles, &models, f64::NAN, &settings()).unwrap_err();
    assert!(e.to_string().contains("required"), "{e}");
    let e = ElbowAtAngle::mobl(3.0).unwrap_err();
    assert!(e.to_string().contains("elbow angle"), "{e}");
}

/// 3CCr is linear in M_A at fixed F and R: with one parameter set for all muscles, the
/// moment-weighted fatigue of the flexors follows the one-muscle law whatever the sharing, so the
/// criterion moves the failure time by no more than the controller's lag (docs/elbow.md).
#[test]
fn seven_muscle_failure_time_does_not_depend_on_the_criterion() {
    let arm = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians()).unwrap();
    let fatigue = find_preset("rakshit-2021-elbow-flexor-male").unwrap().model;
    let mass = arm
        .dumbbell_mass(&arm.muscles, DUMBBELL_SHARE_OF_MVC)
        .unwrap();
    let required = arm.required_moment(mass);
    let time = |criterion| {
        static_hold(
            &arm.muscles,
            &vec![fatigue; 7],
            required,
            &HoldSettings {
                criterion,
                ..settings()
            },
        )
        .unwrap()
        .failure_time
        .unwrap()
    };
    let reference = time(Criterion::SumForceSquared);
    for c in [Criterion::SumEffortSquared, Criterion::MinMaxEffort] {
        let t = time(c);
        assert!(
            (t - reference).abs() <= 2.0 * DT,
            "{c:?}: {t} s against {reference} s"
        );
    }
}
