//! Calibration of the elbow models on the synthetic subject (Michaud et al. 2023 §2.4, §2.6):
//! the data files are the generator's output; k1 (eq. 14), k2 (eqs. 15–16) and F, R, r recover
//! the parameters the subject was generated with; group B's fit recovers F_B and r_B from a
//! curve generated with them; bad data are refused by name.

use aviator_neck::elbow::calibration::{
    fit_group_b, flexor_means, force_estimates, mean_sd, predict_split,
};
use aviator_neck::elbow::{
    ElbowArm, ElbowAtAngle, ElbowModel, ModelKind, SubjectParameters, SyntheticSubject,
    calibrate_models, michaud2023_synthetic_dir, mvc0_series,
};
use aviator_neck::fatigue::calibration::{MvcSample, MvcSeries, Phase};
use aviator_neck::fatigue::{FibreSplit, ThreeCcr};
use aviator_neck::load_sharing::Criterion;
use aviator_neck::model::elbow::ArmPosture;

fn arm() -> ElbowArm {
    ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap()
}

#[test]
fn the_data_files_are_what_the_generator_writes_from_subject_csv() {
    let dir = michaud2023_synthetic_dir();
    let stored = SyntheticSubject::read(&dir).unwrap();
    let fresh = SyntheticSubject::generate(stored.parameters.clone(), &mut arm()).unwrap();
    assert_eq!(stored.positions.len(), fresh.positions.len());
    for (a, b) in stored.positions.iter().zip(&fresh.positions) {
        assert_eq!((a.angle_deg, a.trial), (b.angle_deg, b.trial));
        assert!((a.moment - b.moment).abs() < 1e-8, "{a:?} vs {b:?}");
    }
    assert_eq!(stored.mvc0.len(), fresh.mvc0.len());
    for (a, b) in stored.mvc0.iter().zip(&fresh.mvc0) {
        assert!(
            (a.time - b.time).abs() < 1e-9 && a.effort == b.effort,
            "{a:?} vs {b:?}"
        );
        assert!((a.fraction - b.fraction).abs() < 1e-11, "{a:?} vs {b:?}");
    }
    let p = &stored.parameters;
    assert_eq!((p.age, p.height, p.body_mass), (31.0, 1.80, 80.0));
    assert_eq!((p.mvc_angle_deg, p.dumbbell_share), (50.0, 0.65));
    // Ideal 3CC endurance at 65 % MVC with the subject's F and R: the paper's 57.0 s.
    let tl = 0.65;
    let t = -(1.0 - p.recovery_rate * (1.0 - tl) / (p.fatigue_rate * tl)).ln() / p.recovery_rate;
    assert!((t - 57.0).abs() < 0.05, "{t}");
}

#[test]
fn k1_k2_and_fatigue_parameters_recover_the_subjects() {
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let p = subject.parameters.clone();
    let mut arm = arm();
    let c = calibrate_models(&subject, &mut arm).unwrap();
    let seven = &c.models[1];
    assert_eq!(seven.kind, ModelKind::SevenMuscle);
    println!(
        "k1: 2M {:.6}, 7M {:.6}, 14M {:.6}; k2: {:.6}, {:.6}, {:.6}",
        c.models[0].k1,
        c.models[1].k1,
        c.models[2].k1,
        c.models[0].k2,
        c.models[1].k2,
        c.models[2].k2
    );
    // The subject was generated on the 7M's flexor geometry: its k1 comes back.
    assert!((seven.k1 - p.k1).abs() < 1e-6, "{}", seven.k1);
    // 14M splits each muscle with the same geometry: same flexor means, same k1 and k2.
    assert!((c.models[2].k1 - seven.k1).abs() < 1e-9);
    assert!((c.models[2].k2 - seven.k2).abs() < 1e-9);
    // 2M's lumped flexor has other f_L: another k1, which must still flatten the estimates.
    let mut muscles_at = |deg: f64| Ok(arm.state(deg.to_radians(), 0.0, 0.0)?.muscles);
    for m in &c.models[..2] {
        let mut raw = m.clone();
        raw.k1 = 1.0;
        let before = force_estimates(&raw, &subject.positions, &mut muscles_at).unwrap();
        let after = force_estimates(m, &subject.positions, &mut muscles_at).unwrap();
        let (mb, sb) = mean_sd(&before);
        let (ma, sa) = mean_sd(&after);
        println!(
            "{}: actuator force {mb:.1} ± {sb:.1} N uncalibrated, {ma:.1} ± {sa:.1} N with k1",
            m.kind.label()
        );
        assert!(sa < 0.2 * sb, "{}: SD {sa} against {sb}", m.kind.label());
        if m.kind == ModelKind::SevenMuscle {
            // The subject's k1 reproduces the paper's Table 1 spread: F(15°)/F(60°) = 1.591.
            let ratio = before[0] / before[before.len() - 1];
            println!("uncalibrated 7M: F(15°)/F(60°) = {ratio:.4}");
            assert!((ratio - 1.591).abs() < 0.01, "{ratio}");
            assert!(
                (ma - p.actuator_force).abs() < 1e-6 * p.actuator_force,
                "{ma}"
            );
        }
    }
    // k2: each calibrated model's MVC at 50° is the subject's measured MVC.
    let at = ElbowAtAngle::from_model(arm.model(), 50f64.to_radians()).unwrap();
    for m in &c.models {
        let mvc = ElbowAtAngle::mvc(&m.actuators(&at.muscles).unwrap()).unwrap();
        assert!(
            (mvc - c.mvc).abs() < 1e-9 * c.mvc,
            "{}: {mvc}",
            m.kind.label()
        );
    }
    // F, R, r from the MVC0 series, started from another published set.
    let f = c.fatigue.model;
    println!("F, R, r = {:?}, rmse {:e}", f, c.fatigue.rmse);
    assert!((f.base.fatigue_rate / p.fatigue_rate - 1.0).abs() < 1e-4);
    assert!((f.base.recovery_rate / p.recovery_rate - 1.0).abs() < 1e-4);
    assert!((f.rest_multiplier / p.rest_multiplier - 1.0).abs() < 1e-3);
    // φ from MVC0-2's decay (eq. 22) and group B fitted: a fibre split cannot reproduce a
    // one-group subject exactly, but it follows it to a few percent of MVC.
    assert!((c.group_b.split.fraction_a - (1.0 - 0.9 * c.decay)).abs() < 1e-12);
    println!(
        "decay {:.4}, group B {:?}, rmse {:.4}",
        c.decay, c.group_b.split.group_b, c.group_b.rmse
    );
    assert!(c.group_b.rmse < 0.05, "{}", c.group_b.rmse);
    assert!(c.group_b.split.group_b.base.fatigue_rate > c.group_b.split.group_a.base.fatigue_rate);
    // The dumbbell: 65 % of the rope force at the hand.
    let pull = c.mvc - at.gravity_moment;
    assert!((c.dumbbell * at.moment_per_kg - 0.65 * pull).abs() < 1e-9);
}

#[test]
fn group_b_fit_recovers_the_parameters_of_a_curve_generated_with_them() {
    let truth = FibreSplit {
        fraction_a: 0.6,
        group_a: ThreeCcr::new(0.004, 0.01, 1.0),
        group_b: ThreeCcr::new(0.03, 0.001, 6.0),
    };
    // Two maximal efforts separated by a rest, sampled every 0.1 s.
    let mut samples = Vec::new();
    let mut t = 0.0;
    for (phase, dur) in [
        (Phase::Work, 30.0),
        (Phase::Rest, 20.0),
        (Phase::Work, 10.0),
    ] {
        for _ in 0..(dur * 10.0) as usize {
            samples.push(MvcSample {
                time: t,
                force: 0.0,
                phase,
            });
            t += 0.1;
        }
    }
    samples[0].phase = Phase::Work;
    let series = MvcSeries::new(samples.clone()).unwrap();
    let force = predict_split(&truth, &series).unwrap();
    for (s, f) in samples.iter_mut().zip(&force) {
        s.force = *f;
    }
    let series = MvcSeries::new(samples).unwrap();
    let mut start = truth;
    start.group_b.base.fatigue_rate = 0.01;
    start.group_b.rest_multiplier = 2.0;
    let fit = fit_group_b(&start, &series).unwrap();
    let b = fit.split.group_b;
    println!(
        "fitted F_B {} r_B {} rmse {:e}",
        b.base.fatigue_rate, b.rest_multiplier, fit.rmse
    );
    assert!((b.base.fatigue_rate / 0.03 - 1.0).abs() < 1e-4, "{b:?}");
    assert!((b.rest_multiplier / 6.0 - 1.0).abs() < 1e-3, "{b:?}");
}

#[test]
fn bad_subject_data_are_refused_by_file_and_name() {
    let dir = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(michaud2023_synthetic_dir().join("subject.csv")).unwrap();
    let path = dir.path().join("subject.csv");
    std::fs::write(&path, good.replace("k1,0.59,", "k1,abc,")).unwrap();
    let e = SubjectParameters::read(&path).unwrap_err().to_string();
    assert!(e.contains("subject.csv") && e.contains("k1"), "{e}");
    std::fs::write(
        &path,
        good.replace("dumbbell_share,0.65,", "dumbbell_share,1.5,"),
    )
    .unwrap();
    let e = SubjectParameters::read(&path).unwrap_err().to_string();
    assert!(e.contains("dumbbell_share"), "{e}");
    let e = SubjectParameters::read(&dir.path().join("missing.csv"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing.csv"), "{e}");
    let e = ElbowModel::new(
        ModelKind::SevenMuscle,
        -1.0,
        1.0,
        vec![0.0; 7],
        vec![true; 7],
        ThreeCcr::new(0.01, 0.001, 2.0),
        None,
        Criterion::SumForceSquared,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("k1"), "{e}");
    // flexor_means refuses actuators without a flexor.
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let _ = mvc0_series(&subject).unwrap();
    let at = ElbowAtAngle::mobl(50f64.to_radians()).unwrap();
    let extensors: Vec<_> = at
        .muscles
        .iter()
        .filter(|a| !a.is_flexor())
        .cloned()
        .collect();
    let e = flexor_means(&extensors).unwrap_err().to_string();
    assert!(e.contains("flexor"), "{e}");
}
