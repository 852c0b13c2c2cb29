//! `aviator-neck study` run as a sweep runs it: its JSON equals `run_study` called directly on
//! the configuration the options describe (so the options reach the parameters, the helmet and
//! the profile), and bad input exits non-zero with a message naming the variable and its range.

use std::process::{Command, Output};

use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::scenario::GProfile;
use aviator_neck::sim::Parameters;
use aviator_neck::study::{StudyConfig, run_study};
use serde_json::Value;

fn study(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aviator-neck"))
        .arg("study")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the aviator-neck binary runs")
}

/// Equal up to the last digit that a JSON round trip may change (serde_json's default parser
/// is not always correctly rounded).
fn assert_same(name: &str, got: &Value, want: &Value) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!(
                (a - b).abs() <= 1e-14 * b.abs().max(1e-300),
                "{name}: {a} from the command, {b} from run_study"
            );
        }
        (Value::Array(a), Value::Array(b)) => {
            assert_eq!(a.len(), b.len(), "{name}");
            for (x, y) in a.iter().zip(b) {
                assert_same(name, x, y);
            }
        }
        _ => assert_eq!(got, want, "{name}"),
    }
}

#[test]
fn json_equals_run_study_on_the_same_configuration() {
    let out = study(&[
        "--posture",
        "check-6",
        "--helmet-mass",
        "2.5",
        "--peak-g",
        "9",
        "--duration",
        "12",
        "--param",
        "fatigue.fatigue_rate=0.02",
        "--param",
        "load_sharing.criterion=1",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got: Value = serde_json::from_slice(&out.stdout).expect("one JSON object");

    let neck = read_osim_file(&PackagedModel::HyoidNeck.osim()).unwrap();
    let mut params = Parameters {
        posture: PosturePreset::Check6,
        ..Parameters::default()
    };
    params.helmet.mass = 2.5;
    params.fatigue.fatigue_rate = 0.02;
    assert!(
        aviator_neck::load_sharing::Criterion::from_code(1)
            .map(|c| params.criterion = c)
            .is_some()
    );
    let config = StudyConfig {
        params,
        profile: GProfile::acm_idealized().scaled_to_peak(9.0).unwrap(),
        duration: 12.0,
        sample_interval: 0.01,
    };
    let metrics = run_study(&neck, &config, |_, _, _| {}).unwrap();
    let want = serde_json::to_value(&metrics).unwrap();
    let (Value::Object(g), Value::Object(w)) = (&got, &want) else {
        panic!("not an object: {got}");
    };
    let keys = |m: &serde_json::Map<String, Value>| m.keys().cloned().collect::<Vec<_>>();
    assert_eq!(keys(g), keys(w));
    for (name, v) in w {
        assert_same(name, &g[name], v);
    }
    // The profile was scaled: at 12 s the ACM profile's 5.5 G plateau is 1 + 4.5·8/6.5 G, and
    // the check-6 neck with a 2.5 kg helmet loses its posture within the run.
    let gz_end = got["gz_compared"][1].as_f64().unwrap();
    assert!((gz_end - (1.0 + 4.5 * 8.0 / 6.5)).abs() < 1e-12, "{gz_end}");
    assert!(got["posture_first_lost"].as_f64().is_some(), "{got}");
}

#[test]
fn text_output_lists_every_metric() {
    let out = study(&["--duration", "2", "--peak-g", "3"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for name in [
        "compression_per_g",
        "posture_first_lost",
        "mean_fatigue_end",
    ] {
        assert!(
            text.lines()
                .any(|l| l.split_whitespace().next() == Some(name)),
            "{name} missing from\n{text}"
        );
    }
}

#[test]
fn bad_input_names_the_variable_and_its_range() {
    let cases: [(&[&str], &[&str]); 8] = [
        (&["--helmet-mass", "7"], &["helmet.mass = 7", "[0, 5] kg"]),
        (
            &["--param", "fatigue.fatigue_rate=-1"],
            &["fatigue.fatigue_rate = -1", "allowed range"],
        ),
        (
            &["--param", "fatigue.model=9"],
            &["fatigue.model = 9", "[0, 3]"],
        ),
        (
            &["--param", "helmet.mass=heavy"],
            &["helmet.mass", "\"heavy\" is not a number"],
        ),
        (
            &["--param", "no.such=1"],
            &["no.such", "no FMU parameter", "helmet.mass"],
        ),
        (
            &["--param", "load_factor.z=-1"],
            &["load_factor.z is an input"],
        ),
        (&["--peak-g", "20"], &["--peak-g", "peak = 20", "[1, 15] g"]),
        (&["--duration", "0.5"], &["--duration = 0.5", "[1, 300] s"]),
    ];
    for (args, expected) in cases {
        let out = study(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(out.stdout.is_empty(), "{args:?} printed a result");
        for e in expected {
            assert!(stderr.contains(e), "{args:?}: \"{e}\" not in {stderr}");
        }
    }
}
