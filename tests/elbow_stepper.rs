//! The elbow one instant at a time (`ElbowStepper`, the ElbowFatigue FMU's engine): its
//! calibrated defaults are what `calibrate_models` finds on the synthetic subject, and a held
//! dumbbell at 50° stepped instant by instant fails when `static_hold` says it does.

use aviator_neck::elbow::{
    ElbowArm, ElbowAtAngle, ElbowStepper, HoldSettings, MICHAUD_2023_FATIGUE, MICHAUD_2023_GROUP_B,
    MICHAUD_2023_K1_K2, ModelKind, STATIC_HOLD_ANGLE_DEG, SyntheticSubject, calibrate_models,
    michaud2023_model, michaud2023_synthetic_dir, static_hold,
};
use aviator_neck::fatigue::ThreeCcr;
use aviator_neck::model::elbow::ArmPosture;

const DT: f64 = 0.01;

fn arm() -> ElbowArm {
    ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap()
}

fn close(label: &str, ours: f64, calibrated: f64) {
    assert!(
        (ours - calibrated).abs() <= 1e-7 * calibrated.abs(),
        "{label}: default {ours}, calibration {calibrated}"
    );
}

#[test]
fn the_defaults_are_the_calibration_on_the_synthetic_subject() {
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let c = calibrate_models(&subject, &mut arm()).unwrap();
    for (m, &(k1, k2)) in c.models.iter().zip(&MICHAUD_2023_K1_K2) {
        println!("{}: k1 {:.8}, k2 {:.8}", m.kind.label(), m.k1, m.k2);
        close("k1", k1, m.k1);
        close("k2", k2, m.k2);
    }
    let (f, r, rm) = MICHAUD_2023_FATIGUE;
    let fit = c.fatigue.model;
    close("F", f, fit.base.fatigue_rate);
    close("R", r, fit.base.recovery_rate);
    close("r", rm, fit.rest_multiplier);
    let (phi, f_b, r_b) = MICHAUD_2023_GROUP_B;
    let b = c.group_b.split.group_b;
    println!(
        "phi {:.8}, F_B {:.8}, r_B {:.8}",
        c.group_b.split.fraction_a, b.base.fatigue_rate, b.rest_multiplier
    );
    close("phi", phi, c.group_b.split.fraction_a);
    close("F_B", f_b, b.base.fatigue_rate);
    close("r_B", r_b, b.rest_multiplier);
}

#[test]
fn a_held_dumbbell_stepped_instant_by_instant_fails_with_the_static_hold() {
    let angle = STATIC_HOLD_ANGLE_DEG.to_radians();
    let at = ElbowAtAngle::mobl(angle).unwrap();
    let (f, r, rm) = MICHAUD_2023_FATIGUE;
    for kind in [
        ModelKind::TwoMuscle,
        ModelKind::SevenMuscle,
        ModelKind::FourteenMuscle { fraction_a: 0.5 },
    ] {
        let mut arm = arm();
        let model = michaud2023_model(&mut arm, kind, ThreeCcr::new(f, r, rm), None).unwrap();
        let mvc = ElbowAtAngle::mvc(&model.actuators(&at.muscles).unwrap()).unwrap();
        let mass = at.dumbbell_for_mvc(mvc, 0.65).unwrap();
        // The hold's own numbers, from the path model at 50°.
        let hold = static_hold(
            &model.actuators(&at.muscles).unwrap(),
            &model.fatigue,
            at.required_moment(mass),
            &HoldSettings {
                dt: DT,
                max_time: 600.0,
                criterion: model.criterion,
            },
        )
        .unwrap();
        let t_hold = hold.failure_time.expect("the hold fails");
        arm.tabulate(0.25).unwrap();
        let mut s = ElbowStepper::new(arm, model, angle, mass).unwrap();
        let first = s.last().clone();
        let mut k = 0u32;
        let t_step = loop {
            let i = s.evaluate(angle, mass).unwrap();
            if i.failed() {
                break k as f64 * DT;
            }
            assert!(k < 60_000, "{}: no failure in 600 s", kind.label());
            s.advance(DT).unwrap();
            k += 1;
        };
        let last = s.last();
        println!(
            "{}: hold fails at {t_hold:.2} s, stepper at {t_step:.2} s; required {:.4} / {:.4} N·m",
            kind.label(),
            hold.samples[0].required,
            first.required
        );
        assert!(
            (first.required - hold.samples[0].required).abs() < 1e-6,
            "{}: required {} against the hold's {}",
            kind.label(),
            first.required,
            hold.samples[0].required
        );
        // The table stands in for the path model at 50°: within a step of the hold's failure.
        assert!(
            (t_step - t_hold).abs() <= 2.0 * DT,
            "{}: stepper {t_step} s, hold {t_hold} s",
            kind.label()
        );
        assert!(last.available < first.available - 1.0);
        let mf = |i: &aviator_neck::elbow::ElbowInstant| -> f64 {
            i.compartments.iter().map(|c| c[2]).sum()
        };
        assert!(mf(last) > mf(&first) + 0.05, "{}", kind.label());
    }
}
