//! The main job's program (`examples/acm_study.rs`, which scripts/study.sh runs) as a user runs
//! it, on a short run through the packaged FMU: the two postures in parallel write the same CSV
//! as one after the other, `--output-interval` thins the rows, `--variables` picks the columns,
//! and bad options exit non-zero naming the option and what is allowed.
//!
//! `cargo test` builds the example beside this test (`<target>/<profile>/examples/`); the FMU is
//! packaged first by the test command (`cargo run --release -p fmu-build`).

mod fmi_support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The example binary built by `cargo test` next to this test's own binary.
fn example() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    // <target>/<profile>/deps/<this test> → <target>/<profile>/examples/acm_study
    let profile_dir = exe.parent().and_then(Path::parent).unwrap();
    profile_dir.join("examples").join("acm_study")
}

fn acm_study(out: &Path, extra: &[&str]) -> Output {
    let fmu = fmi_support::fmu_path();
    Command::new(example())
        .args([
            "--fmu",
            fmu.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(["--duration", "0.5", "--step", "0.01"])
        .args(extra)
        .output()
        .expect("the acm_study example runs (cargo test builds it)")
}

fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|row| row.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn parallel_postures_write_what_sequential_ones_do_and_options_select_rows_and_columns() {
    fmi_support::import(); // fails with the packaging instruction if the FMU is missing or stale
    let dir = tempfile::tempdir().unwrap();
    let (seq, par) = (dir.path().join("seq"), dir.path().join("par"));
    for (out, jobs) in [(&seq, "1"), (&par, "2")] {
        let run = acm_study(out, &["--jobs", jobs]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let said = String::from_utf8_lossy(&run.stdout);
        assert!(
            said.contains("look-ahead:") && said.contains("check-6:"),
            "{said}"
        );
    }
    for posture in ["look-ahead", "check-6"] {
        let a = std::fs::read(seq.join(posture).join("outputs.csv")).unwrap();
        let b = std::fs::read(par.join(posture).join("outputs.csv")).unwrap();
        assert!(
            a == b,
            "{posture}: --jobs 2 wrote another CSV than --jobs 1"
        );
        assert!(par.join(posture).join("compression.png").is_file());
    }
    let (header, rows) = csv(&seq.join("check-6").join("outputs.csv"));
    assert_eq!(rows.len(), 51, "0 to 0.5 s every 10 ms");
    assert_eq!(&header[..2], ["time_s", "gz_g"]);
    assert_eq!(header.last().unwrap(), "posture_held");
    assert!(
        header.iter().any(|h| h == "load_factor.z"),
        "inputs are logged"
    );
    assert!(
        header.len() > 400,
        "every Real output: {} columns",
        header.len()
    );

    let thin = dir.path().join("thin");
    let run = acm_study(
        &thin,
        &[
            "--postures",
            "check-6",
            "--output-interval",
            "0.05",
            "--variables",
            "level.C7_T1.reaction.*,muscle.*.fatigued,posture_held",
        ],
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(
        !thin.join("look-ahead").exists(),
        "only the posture asked for"
    );
    let (h, r) = csv(&thin.join("check-6").join("outputs.csv"));
    assert_eq!(r.len(), 11, "0 to 0.5 s every 50 ms");
    let fatigued = h.iter().filter(|n| n.ends_with(".fatigued")).count();
    assert_eq!(fatigued, 72, "one column per muscle: {h:?}");
    assert_eq!(
        h.len(),
        2 + 6 + 72 + 1,
        "time, gz, 3+3 reaction, 72 MF, held: {h:?}"
    );
    // The thinned rows are the full run's rows at 0, 50, 100 ms, … for the same columns.
    for (k, row) in r.iter().enumerate() {
        let full = &rows[5 * k];
        for (name, value) in h.iter().zip(row) {
            let c = header.iter().position(|n| n == name).unwrap();
            assert_eq!(value.to_bits(), full[c].to_bits(), "{name} at row {k}");
        }
    }
}

#[test]
fn bad_options_exit_non_zero_and_name_the_option() {
    let dir = tempfile::tempdir().unwrap();
    for (args, says) in [
        (
            &["--variables", "nonsense.*"][..],
            "`nonsense.*` matches no variable",
        ),
        (
            &["--output-interval", "0.015"][..],
            "--output-interval = 0.015 s",
        ),
        (&["--postures", "check-3"][..], "`check-3` is not one of"),
        (&["--jobs", "3"][..], "--jobs = 3 is outside 1..=2"),
    ] {
        let run = acm_study(dir.path(), args);
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(!run.status.success(), "{args:?} was accepted");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}
