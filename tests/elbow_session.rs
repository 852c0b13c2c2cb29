//! The hammer-curl training session (Michaud et al. 2023 §2.1.2, §3.2–3.3) for the calibrated
//! 2M, 7M and 14M: fatigue rises in the curls and the MVCs and falls in the rests, the model's MVC
//! falls within an MVC block and recovers over the next cycle's rests, 14M recruits group A before
//! group B in the curls; the tabulated path matches the path model.

use aviator_neck::elbow::{
    ElbowArm, SessionPhase, SessionProtocol, SessionRun, SessionSettings, SyntheticSubject,
    calibrate_models, michaud2023_synthetic_dir, training_session,
};
use aviator_neck::model::elbow::ArmPosture;

#[test]
fn the_path_table_matches_the_path_model() {
    let mut direct = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let mut table = direct.clone();
    table.tabulate(0.25).unwrap();
    let mut worst = 0.0f64;
    for i in 0..60 {
        let q = 0.02 + 0.037 * i as f64;
        let (a, b) = (
            direct.state(q, 1.5, 0.0).unwrap(),
            table.state(q, 1.5, 0.0).unwrap(),
        );
        assert!((a.required - b.required).abs() < 1e-12);
        for (x, y) in a.muscles.iter().zip(&b.muscles) {
            assert!((x.length - y.length).abs() < 1e-5, "{} at {q}", x.hill.name);
            let e = (x.moment_arm - y.moment_arm).abs();
            worst = worst.max(e);
            // BRA's conditional points switch at 0.813 rad, a kink the table rounds off.
            assert!(
                e < 5e-4,
                "{} at {q}: {} vs {}",
                x.hill.name,
                x.moment_arm,
                y.moment_arm
            );
            assert!((y.speed + y.moment_arm * 1.5).abs() < 1e-12);
        }
    }
    println!("largest moment-arm difference {worst:e} m");
    assert!(table.tabulate(0.0).is_err());
}

#[test]
fn at_its_nodes_the_table_is_the_path_model() {
    // The table's moment arms are differenced along the elbow alone (the locked coordinates
    // reduced away); the path model's along every coordinate a muscle spans.
    let mut direct = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let mut table = direct.clone();
    table.tabulate(0.25).unwrap();
    let n = (2.269f64 / 0.25f64.to_radians()).ceil() as usize;
    let step = 2.269 / n as f64;
    let (mut dl, mut dr) = (0.0f64, 0.0f64);
    for k in (0..=n).step_by(7) {
        let q = k as f64 * step;
        let (a, b) = (
            direct.state(q, 0.0, 0.0).unwrap(),
            table.state(q, 0.0, 0.0).unwrap(),
        );
        for (x, y) in a.muscles.iter().zip(&b.muscles) {
            dl = dl.max((x.length - y.length).abs());
            dr = dr.max((x.moment_arm - y.moment_arm).abs());
        }
    }
    println!("at the nodes: lengths within {dl:e} m, moment arms within {dr:e} m");
    assert!(dl < 1e-12 && dr < 1e-10, "{dl:e} {dr:e}");
}

fn flexor_mf(run: &SessionRun, i: usize, k: usize) -> f64 {
    run.samples[k].compartments[i][2]
}

#[test]
fn fatigue_rises_in_work_and_recovers_in_rest() {
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let c = calibrate_models(&subject, &mut arm).unwrap();
    arm.tabulate(0.25).unwrap();
    let protocol = SessionProtocol::MICHAUD_2023;
    let settings = SessionSettings {
        dt: 0.01,
        record_every: 10,
    };
    for model in &c.models {
        let label = model.kind.label();
        let run = training_session(&mut arm, model, c.dumbbell, &protocol, &settings).unwrap();
        let s = &run.samples;
        let expected = (protocol.duration() / 0.1).round() as usize;
        assert!(
            s.len().abs_diff(expected) <= 1,
            "{label}: {} samples",
            s.len()
        );
        // Segment boundaries: indices where (phase, cycle, index) changes.
        let mut starts = vec![0];
        for k in 1..s.len() {
            if (s[k].phase, s[k].cycle, s[k].index)
                != (s[k - 1].phase, s[k - 1].cycle, s[k - 1].index)
            {
                starts.push(k);
            }
        }
        starts.push(s.len());
        let flexors: Vec<usize> = (0..s[0].force.len())
            .filter(|&i| {
                s.iter()
                    .any(|x| x.phase == SessionPhase::Curl && x.target[i] > 0.05)
            })
            .collect();
        assert!(!flexors.is_empty(), "{label}");
        for w in starts.windows(2) {
            let (a, b) = (w[0], w[1] - 1);
            let phase = s[a].phase;
            // Total fatigue over the working actuators, at the segment's start and end.
            let mf = |k| flexors.iter().map(|&i| flexor_mf(&run, i, k)).sum::<f64>();
            let (start, end) = (mf(a), mf(b));
            match phase {
                SessionPhase::Curl | SessionPhase::Mvc => {
                    assert!(
                        end > start,
                        "{label} {phase:?} at {} s: MF {start} -> {end}",
                        s[a].time
                    )
                }
                SessionPhase::Rest => {
                    assert!(
                        end < start,
                        "{label} rest at {} s: MF {start} -> {end}",
                        s[a].time
                    )
                }
            }
        }
        // The model's MVC: falls over each block's three pulls, recovers by the next block.
        let first: Vec<f64> = run.mvcs.iter().map(|m| m.3[0]).collect();
        println!(
            "{label}: MVC pulls {:?} N·m; reserve in {} steps (max {:.2} N·m)",
            first
                .iter()
                .map(|x| (x * 100.0).round() / 100.0)
                .collect::<Vec<_>>(),
            run.short_steps,
            run.max_reserve
        );
        assert_eq!(first.len(), 9);
        for b in 0..3 {
            assert!(first[3 * b] > first[3 * b + 1] && first[3 * b + 1] > first[3 * b + 2]);
            if b > 0 {
                assert!(
                    first[3 * b] > first[3 * b - 1],
                    "{label}: no recovery before block {}",
                    b + 1
                );
            }
        }
        // Eq. 24: weights F_A < F_B make group A carry the load first: a group B works harder
        // than its group A (relative to their F0) only once group A gives all it has left.
        if let aviator_neck::elbow::ModelKind::FourteenMuscle { .. } = model.kind {
            let mut b_used = 0;
            for x in s
                .iter()
                .filter(|x| x.phase == SessionPhase::Curl && x.reserve.abs() < 1e-6)
            {
                for m in 0..x.force.len() / 2 {
                    let (ta, tb) = (x.target[2 * m], x.target[2 * m + 1]);
                    if tb > 1e-6 {
                        b_used += 1;
                        let cap_a = 1.0 - x.compartments[2 * m][2];
                        assert!(
                            tb < ta || ta >= cap_a - 1e-3,
                            "{} s: B {tb} with A {ta} of {cap_a}",
                            x.time
                        );
                    }
                }
            }
            println!("14M: group B worked in {b_used} (sample, muscle) pairs");
            assert!(b_used > 0);
        }
    }
}

#[test]
fn bad_session_settings_are_refused_by_name() {
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let c = calibrate_models(&subject, &mut arm).unwrap();
    let mut p = SessionProtocol::MICHAUD_2023;
    p.low_deg = 140.0;
    let s = SessionSettings {
        dt: 0.01,
        record_every: 1,
    };
    let e = training_session(&mut arm, &c.models[1], c.dumbbell, &p, &s).unwrap_err();
    assert!(e.to_string().contains("low_deg"), "{e}");
    let e = training_session(
        &mut arm,
        &c.models[1],
        c.dumbbell,
        &SessionProtocol::MICHAUD_2023,
        &SessionSettings {
            dt: 0.5,
            record_every: 1,
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
    assert!(
        arm.set_dumbbell(-1.0)
            .unwrap_err()
            .to_string()
            .contains("dumbbell")
    );
}
