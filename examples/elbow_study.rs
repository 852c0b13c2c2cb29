//! The elbow study of Michaud et al. 2023 on the synthetic subject: calibration of 2M, 7M and
//! 14M (k1, k2, F, R, r; φ and group B), the static hold at 50° until failure, the hammer-curl
//! training session, figures like the paper's Figs. 7, 9, 11, 12 and tables like its Tables 2–3.
//!
//! `cargo run --release --example elbow_study [OUT_DIR]` (default `out/elbow`) writes
//! * `calibration.md`, `static_hold.md`, `table2_mvc_rmse.md`, `table3_first_peak.md` (also
//!   printed);
//! * `fig7_static_hold.png` (available maximum elbow moment of the three models and the required
//!   moment), `fig7_forces.png` (7M and 14M flexor forces during the hold),
//!   `fig9_session_mvc.png` (available maximum elbow moment at 50° in the rests and MVCs),
//!   `fig11_biclong_groups.png` (14M BIClong groups A and B in the last set),
//!   `fig12_biclong_compartments.png` (7M BIClong MA, MR, MF over the session);
//! * the runs as CSV: `static_hold_{2M,7M,14M}.csv`, `session_{2M,7M,14M}.csv` (every 0.1 s).

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use aviator_neck::elbow::{
    ElbowArm, ElbowAtAngle, HoldSettings, SessionProtocol, SessionRun, SessionSettings,
    SyntheticSubject, calibrate_models, michaud2023_synthetic_dir, static_hold, training_session,
};
use aviator_neck::model::elbow::ArmPosture;
use aviator_neck::report::{Line, plot_lines};

/// Step of the hold and the session (s).
const DT: f64 = 0.01;
/// The first part of each pull left out of Tables 2–3: the subject's force rises over it (its
/// controller, LD = 10 1/s), the model's eq. 9 maximum does not (s).
const PULL_RISE: f64 = 0.5;

type Out = Result<(), Box<dyn std::error::Error>>;

fn session_csv(path: &Path, names: &[String], run: &SessionRun) -> std::io::Result<()> {
    let mut out = BufWriter::new(File::create(path)?);
    write!(
        out,
        "time_s,phase,cycle,index,angle_deg,required_Nm,available_Nm,reserve_Nm"
    )?;
    for n in names {
        write!(out, ",{n}_force_N,{n}_TL,{n}_MA,{n}_MR,{n}_MF")?;
    }
    writeln!(out)?;
    for s in &run.samples {
        write!(
            out,
            "{:.2},{},{},{},{:.3},{:.6},{:.6},{:.6}",
            s.time,
            s.phase.name(),
            s.cycle,
            s.index,
            s.angle.to_degrees(),
            s.required,
            s.available,
            s.reserve
        )?;
        for i in 0..names.len() {
            let [ma, mr, mf] = s.compartments[i];
            write!(
                out,
                ",{:.6},{:.6},{:.6},{:.6},{:.6}",
                s.force[i], s.target[i], ma, mr, mf
            )?;
        }
        writeln!(out)?;
    }
    out.flush()
}

fn save(dir: &Path, name: &str, text: &str) -> Out {
    std::fs::write(dir.join(name), text)?;
    println!("{text}");
    Ok(())
}

fn main() -> Out {
    let out = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "out/elbow".into()),
    );
    std::fs::create_dir_all(&out)?;
    let subject = SyntheticSubject::read(&michaud2023_synthetic_dir())?;
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023)?;
    let c = calibrate_models(&subject, &mut arm)?;
    let p = &subject.parameters;
    let names: Vec<String> = arm.model().muscles.iter().map(|m| m.name.clone()).collect();

    // Calibration.
    let mut md = String::new();
    writeln!(
        md,
        "## Calibration on the synthetic subject (data/subjects/michaud2023-synthetic)\n"
    )?;
    writeln!(
        md,
        "| | k1 (eq. 14) | k2 (eqs. 15–16) | F (1/s) | R (1/s) | r | criterion |"
    )?;
    writeln!(md, "|---|---|---|---|---|---|---|")?;
    writeln!(
        md,
        "| subject (generated with) | {:.4} | | {:.5} | {:.5} | {:.2} | |",
        p.k1, p.fatigue_rate, p.recovery_rate, p.rest_multiplier
    )?;
    let f = c.fatigue.model;
    let b = c.group_b.split;
    for m in &c.models {
        let (ff, rr, r) = match m.kind.label() {
            "14M" => (
                format!(
                    "A {:.4}, B {:.5}",
                    b.group_a.base.fatigue_rate, b.group_b.base.fatigue_rate
                ),
                format!(
                    "A {:.4}, B {:.4}",
                    b.group_a.base.recovery_rate, b.group_b.base.recovery_rate
                ),
                format!(
                    "A {:.2}, B {:.3}",
                    b.group_a.rest_multiplier, b.group_b.rest_multiplier
                ),
            ),
            _ => (
                format!("{:.6}", f.base.fatigue_rate),
                format!("{:.6}", f.base.recovery_rate),
                format!("{:.3}", f.rest_multiplier),
            ),
        };
        writeln!(
            md,
            "| {} | {:.4} | {:.4} | {ff} | {rr} | {r} | {:?} |",
            m.kind.label(),
            m.k1,
            m.k2,
            m.criterion
        )?;
    }
    writeln!(
        md,
        "\nF, R, r fit RMSE {:.2e} of MVC; MVC0-2 decay {:.4}, φ = F0_A/F0 = {:.4}; group B fit RMSE {:.4} of MVC.",
        c.fatigue.rmse, c.decay, b.fraction_a, c.group_b.rmse
    )?;
    writeln!(
        md,
        "Subject's MVC at 50°: {:.3} N·m; dumbbell {:.3} kg; required moment in the hold {:.3} N·m.",
        c.mvc, c.dumbbell, c.required
    )?;
    save(&out, "calibration.md", &md)?;

    // Static hold.
    let at = ElbowAtAngle::from_model(arm.model(), p.mvc_angle_deg.to_radians())?;
    let mut holds = Vec::new();
    let mut md = String::from(
        "## Static hold at 50° until failure\n\n| model | failure (s) | paper (s) |\n|---|---|---|\n",
    );
    let paper = [54.5, 56.6, 56.9];
    for (m, paper) in c.models.iter().zip(paper) {
        let act = m.actuators(&at.muscles)?;
        let run = static_hold(
            &act,
            &m.fatigue,
            c.required,
            &HoldSettings {
                dt: DT,
                max_time: 600.0,
                criterion: m.criterion,
            },
        )?;
        let t = run.failure_time.ok_or("no failure within 600 s")?;
        writeln!(md, "| {} | {t:.2} | {paper} |", m.kind.label())?;
        let an = m.actuator_names(&names);
        run.write_csv(
            &an,
            &out.join(format!("static_hold_{}.csv", m.kind.label())),
        )?;
        holds.push((m.kind.label(), an, run));
    }
    writeln!(md, "| subject | | 57.0 |")?;
    save(&out, "static_hold.md", &md)?;
    let longest = holds
        .iter()
        .max_by_key(|h| h.2.samples.len())
        .map(|h| h.2.samples.iter().map(|s| s.time).collect::<Vec<_>>())
        .unwrap_or_default();
    let avail: Vec<Vec<f64>> = holds
        .iter()
        .map(|h| h.2.samples.iter().map(|s| s.available).collect())
        .collect();
    let required = vec![c.required; longest.len()];
    let mut lines: Vec<Line> = holds
        .iter()
        .zip(&avail)
        .map(|(h, v)| Line {
            label: h.0,
            values: v,
        })
        .collect();
    lines.push(Line {
        label: "required (dumbbell)",
        values: &required,
    });
    plot_lines(
        &out.join("fig7_static_hold.png"),
        "Static hold at 50°: available maximum elbow flexion moment (cf. Michaud et al. 2023 Fig. 7)",
        "elbow moment [N·m]",
        &longest,
        &lines,
    )?;
    // Flexor forces: 7M's muscles and 14M's (A + B).
    let mut force_lines: Vec<(String, Vec<f64>)> = Vec::new();
    for (label, an, run) in &holds[1..] {
        let act = if *label == "7M" { 1 } else { 2 };
        for (k, n) in names.iter().enumerate() {
            if n.starts_with("TRI") {
                continue;
            }
            let v = run
                .samples
                .iter()
                .map(|s| s.force[act * k..act * (k + 1)].iter().sum())
                .collect();
            let _ = an;
            force_lines.push((format!("{label} {n}"), v));
        }
    }
    let fl: Vec<Line> = force_lines
        .iter()
        .map(|(l, v)| Line {
            label: l,
            values: v,
        })
        .collect();
    plot_lines(
        &out.join("fig7_forces.png"),
        "Static hold: flexor forces, 7M and 14M (A + B) (cf. Fig. 7)",
        "force [N]",
        &longest,
        &fl,
    )?;

    // Training session.
    arm.tabulate(0.25)?;
    let protocol = SessionProtocol::MICHAUD_2023;
    let settings = SessionSettings {
        dt: DT,
        record_every: 10,
    };
    let truth = subject.session_mvcs(&mut arm, c.dumbbell, &protocol, DT)?;
    let mut sessions = Vec::new();
    for m in &c.models {
        let run = training_session(&mut arm, m, c.dumbbell, &protocol, &settings)?;
        let an = m.actuator_names(&names);
        session_csv(
            &out.join(format!("session_{}.csv", m.kind.label())),
            &an,
            &run,
        )?;
        println!(
            "{} session: muscles short of the required moment in {} of {} steps (largest reserve {:.2} N·m)",
            m.kind.label(),
            run.short_steps,
            (protocol.duration() / DT).round(),
            run.max_reserve
        );
        sessions.push((m.kind.label(), an, run));
    }
    let skip = (PULL_RISE / DT).round() as usize;
    let rmse = |model: &[f64], subject: &[f64]| {
        let n = model.len().min(subject.len());
        let e: f64 = (skip..n).map(|k| (model[k] - subject[k]).powi(2)).sum();
        (e / (n - skip) as f64).sqrt()
    };
    let peak = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut t2 = String::from(
        "## RMSE of the maximum elbow moment during each MVC (N·m) (cf. Table 2)\n\n| | 2M | 7M | 14M | paper 2M | 7M | 14M |\n|---|---|---|---|---|---|---|\n",
    );
    let paper2 = [
        [3.10, 4.20, 6.50],
        [5.09, 6.07, 8.80],
        [8.07, 8.57, 11.16],
        [4.07, 3.38, 3.18],
        [4.06, 4.82, 7.52],
        [4.76, 5.55, 8.36],
        [5.36, 4.34, 2.61],
        [1.63, 1.76, 3.86],
        [3.43, 3.99, 6.43],
    ];
    let mut totals = [0.0; 3];
    for (k, (cycle, pull, subj)) in truth.iter().enumerate() {
        let e: Vec<f64> = sessions
            .iter()
            .map(|s| rmse(&s.2.mvcs[k].3, subj))
            .collect();
        for (t, x) in totals.iter_mut().zip(&e) {
            *t += x / truth.len() as f64;
        }
        writeln!(
            t2,
            "| MVC{cycle}-{pull} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} |",
            e[0], e[1], e[2], paper2[k][0], paper2[k][1], paper2[k][2]
        )?;
    }
    writeln!(
        t2,
        "| mean | {:.2} | {:.2} | {:.2} | 4.40 | 4.74 | 6.49 |\n\nThe first {PULL_RISE} s of each pull is left out (the subject's force rises over it).",
        totals[0], totals[1], totals[2]
    )?;
    save(&out, "table2_mvc_rmse.md", &t2)?;
    let mut t3 = String::from(
        "## First elbow moment peak error, model − subject (N·m) (cf. Table 3)\n\n| | 2M | 7M | 14M | paper 2M | 7M | 14M |\n|---|---|---|---|---|---|---|\n",
    );
    let paper3 = [
        [-3.43, -4.67, -6.57],
        [3.69, 2.42, 0.13],
        [6.69, 5.41, 3.31],
    ];
    let mut abs = [0.0; 3];
    for (b, k) in [0usize, 3, 6].iter().enumerate() {
        let subj = peak(&truth[*k].2);
        let e: Vec<f64> = sessions
            .iter()
            .map(|s| peak(&s.2.mvcs[*k].3) - subj)
            .collect();
        for (a, x) in abs.iter_mut().zip(&e) {
            *a += x.abs() / 3.0;
        }
        writeln!(
            t3,
            "| MVC{}-1 | {:+.2} | {:+.2} | {:+.2} | {:+.2} | {:+.2} | {:+.2} |",
            b + 1,
            e[0],
            e[1],
            e[2],
            paper3[b][0],
            paper3[b][1],
            paper3[b][2]
        )?;
    }
    writeln!(
        t3,
        "| mean of the absolute error | {:.2} | {:.2} | {:.2} | 4.60 | 4.17 | 3.34 |",
        abs[0], abs[1], abs[2]
    )?;
    save(&out, "table3_first_peak.md", &t3)?;

    let time: Vec<f64> = sessions[0].2.samples.iter().map(|s| s.time).collect();
    // The available moment at the isometric 50° of the rests and MVC pulls, as the paper's
    // Fig. 9 tracks the MVC: during a curl it follows the angle and the speed instead (down to
    // a few N·m at the top of a curl), which hides the fatigue and recovery.
    let avail: Vec<Vec<f64>> = sessions
        .iter()
        .map(|s| {
            s.2.samples
                .iter()
                .map(|x| match x.phase {
                    aviator_neck::elbow::SessionPhase::Curl => f64::NAN,
                    _ => x.available,
                })
                .collect()
        })
        .collect();
    let lines: Vec<Line> = sessions
        .iter()
        .zip(&avail)
        .map(|(s, v)| Line {
            label: s.0,
            values: v,
        })
        .collect();
    plot_lines(
        &out.join("fig9_session_mvc.png"),
        "Training session: available maximum elbow flexion moment at 50°, curls left out (cf. Fig. 9)",
        "elbow moment [N·m]",
        &time,
        &lines,
    )?;
    // Fig. 11: 14M BIClong groups in the last set.
    let bic = names
        .iter()
        .position(|n| n == "BIClong")
        .ok_or("no BIClong")?;
    let s14 = &sessions[2].2;
    let last: Vec<_> = s14
        .samples
        .iter()
        .filter(|s| {
            s.phase == aviator_neck::elbow::SessionPhase::Curl
                && s.cycle == protocol.cycles
                && s.index == protocol.sets
        })
        .collect();
    let t: Vec<f64> = last.iter().map(|s| s.time).collect();
    let ta: Vec<f64> = last.iter().map(|s| s.target[2 * bic]).collect();
    let tb: Vec<f64> = last.iter().map(|s| s.target[2 * bic + 1]).collect();
    let ang: Vec<f64> = last.iter().map(|s| s.angle.to_degrees() / 120.0).collect();
    plot_lines(
        &out.join("fig11_biclong_groups.png"),
        "14M BIClong, last set: activation of groups A and B (cf. Fig. 11)",
        "activation [1]",
        &t,
        &[
            Line {
                label: "group A",
                values: &ta,
            },
            Line {
                label: "group B",
                values: &tb,
            },
            Line {
                label: "elbow angle / 120°",
                values: &ang,
            },
        ],
    )?;
    // Fig. 12: 7M BIClong compartments over the session.
    let s7 = &sessions[1].2;
    let comp = |j: usize| -> Vec<f64> {
        s7.samples
            .iter()
            .map(|s| 100.0 * s.compartments[bic][j])
            .collect()
    };
    let (ma, mr, mf) = (comp(0), comp(1), comp(2));
    plot_lines(
        &out.join("fig12_biclong_compartments.png"),
        "7M BIClong over the training session: MA, MR, MF (cf. Fig. 12)",
        "motor units [%]",
        &time,
        &[
            Line {
                label: "resting MR",
                values: &mr,
            },
            Line {
                label: "active MA",
                values: &ma,
            },
            Line {
                label: "fatigued MF",
                values: &mf,
            },
        ],
    )?;
    println!("figures and CSVs in {}", out.display());
    Ok(())
}
