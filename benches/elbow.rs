//! One elbow step of Michaud et al. 2023 (14M, 7M and 2M, fatigue on) with its real-time factor at
//! 1 kHz, beside OpenSim 4.6's StaticOptimization on arm26 run from the same process
//! (`benches/opensim_so.py --model arm26`, in the test venv).
//!
//! * **hold step**: `elbow::static_hold` at 50° with 1 ms steps (force bounds with the 3CCr
//!   capacities, static optimisation over the elbow row, activations, the fatigue update, and the
//!   step's sample), timed over a hold of fixed length shorter than the failure time;
//! * **wrapped paths**: one evaluation of the 7M's seven wrapped paths (lengths and the moment
//!   arms about elbow flexion, `muscle::path::muscle_paths` on `model::elbow::mobl_elbow`) at
//!   angles swept over 0–130°, which a moving elbow adds to each step (the hold's angle is fixed,
//!   so the hold computes them once).
//!
//! MyoSuite's fatigable elbow (`benches/myosuite_elbow.py`) runs too when its separate venv
//! `target/myosuite-venv` exists (the script says how to make it).
//!
//! `cargo bench --bench elbow` (`-- --no-opensim` to skip the peers; `-- --seconds S` for the
//! simulated hold, default 20 s; `-- --paths-only` for one sweep of the reduced path evaluation,
//! to profile; `-- --hold-only 2M|7M|14M` for one timed hold alone, to profile; `-- --instantiate`
//! for what ElbowFatigue's instantiate costs: the model read and the path table built). Wall-clock times on a shared machine: the bench prints the
//! median and the best of several repeats.

use std::path::Path;
use std::process::Command;
use std::time::Instant;

use aviator_neck::dynamics::{Coupling, CouplingMode, DynamicsWorkspace};
use aviator_neck::elbow::{
    Actuator, DUMBBELL_SHARE_OF_MVC, ElbowAtAngle, HoldSettings, MICHAUD_2023_GROUP_B,
    STATIC_HOLD_ANGLE_DEG, lump_two_muscle, split_fibre_groups, static_hold,
};
use aviator_neck::fatigue::FatigueModel;
use aviator_neck::fatigue::presets::find_preset;
use aviator_neck::fmi::elbow::{ElbowData, TABLE_STEP_DEG};
use aviator_neck::load_sharing::Criterion;
use aviator_neck::model::elbow::{ELBOW_FLEXION, mobl_elbow};
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};

const REPEATS: usize = 7;

/// Median and best of `REPEATS` runs of `f`, each returning seconds per unit of work.
fn repeat(mut f: impl FnMut() -> f64) -> (f64, f64) {
    let mut t: Vec<f64> = (0..REPEATS).map(|_| f()).collect();
    t.sort_by(f64::total_cmp);
    (t[REPEATS / 2], t[0])
}

/// One of the bench's models at the hold: its actuators, fatigue models and criterion.
struct BenchModel {
    label: &'static str,
    actuators: Vec<Actuator>,
    fatigue: Vec<FatigueModel>,
    criterion: Criterion,
}

/// 14M, 7M and 2M on the file's seven muscles at 50° (k1 and k2 not applied): 2M and 7M with
/// Rakshit et al.'s male elbow-flexor 3CCr and Σ F²; 14M with the paper's group A, group B with
/// the fitted F_B and r_B, φ of the calibration, and eq. 24.
fn bench_models(seven: &[Actuator]) -> Vec<BenchModel> {
    let preset = find_preset("rakshit-2021-elbow-flexor-male")
        .expect("preset")
        .model;
    let group = |name: &str| find_preset(name).expect("preset").model;
    let (phi, f_b, r_b) = MICHAUD_2023_GROUP_B;
    let a = group("michaud-2023-group-a");
    let b = match group("michaud-2023-group-b") {
        FatigueModel::ThreeCcr(mut p) => {
            p.base.fatigue_rate = f_b;
            p.rest_multiplier = r_b;
            FatigueModel::ThreeCcr(p)
        }
        _ => panic!("group B is a 3CCr preset"),
    };
    let two = lump_two_muscle(seven);
    vec![
        BenchModel {
            label: "14M",
            actuators: split_fibre_groups(seven, phi),
            fatigue: (0..seven.len()).flat_map(|_| [a, b]).collect(),
            criterion: Criterion::FatigueWeighted,
        },
        BenchModel {
            label: "7M",
            actuators: seven.to_vec(),
            fatigue: vec![preset; seven.len()],
            criterion: Criterion::SumForceSquared,
        },
        BenchModel {
            label: "2M",
            fatigue: vec![preset; two.len()],
            actuators: two,
            criterion: Criterion::SumForceSquared,
        },
    ]
}

/// Seconds per 1 ms step of the static hold of `m` against `required` (N·m) over `seconds` of
/// simulated time.
fn hold_step(m: &BenchModel, required: f64, seconds: f64) -> f64 {
    let settings = HoldSettings {
        dt: 1e-3,
        max_time: seconds,
        criterion: m.criterion,
    };
    let start = Instant::now();
    let run = static_hold(&m.actuators, &m.fatigue, required, &settings).expect("hold");
    let elapsed = start.elapsed().as_secs_f64();
    assert!(
        run.failure_time.is_none(),
        "{}: the timed hold must not fail early",
        m.label
    );
    elapsed / run.samples.len() as f64
}

/// Seconds per evaluation of the 7M's wrapped paths, elbow swept over 0–130°: with the moment
/// arms about every coordinate each muscle spans (`reduced` false, what `ElbowAtAngle` computes
/// once), or about the one free coordinate (the locked ones reduced away).
fn path_evaluation(reduced: bool) -> f64 {
    let (model, _) = mobl_elbow().expect("7M");
    let elbow = model.coordinate_index(ELBOW_FLEXION).expect("elbow");
    let mut dws = DynamicsWorkspace::new(&model).expect("kinematics");
    let coupling = Coupling::new(&model, CouplingMode::AllIndependent).expect("coupling");
    assert_eq!(coupling.n_reduced(), 1);
    let mut pws = PathWorkspace::new(&model, &dws, reduced.then_some(&coupling)).expect("paths");
    let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    let qd = vec![0.0; q.len()];
    let n = 2000;
    let start = Instant::now();
    for k in 0..n {
        q[elbow] = (130.0f64).to_radians() * (k % 131) as f64 / 130.0;
        muscle_paths(&model, &q, &qd, &mut dws, &mut pws).expect("paths");
    }
    start.elapsed().as_secs_f64() / n as f64
}

/// The one JSON line a peer script prints, run with `python`.
fn peer(python: &Path, script: &str, args: &[&str]) -> Result<serde_json::Value, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let script = root.join(script);
    if !python.is_file() {
        return Err(format!("{} missing", python.display()));
    }
    let out = Command::new(python)
        .arg(&script)
        .args(args)
        .output()
        .map_err(|e| format!("{}: {e}", script.display()))?;
    if !out.status.success() {
        return Err(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .next()
        .ok_or_else(|| format!("no JSON line in: {text}"))
}

/// OpenSim's static optimisation cost per frame on arm26 (s), from `benches/opensim_so.py`.
fn opensim_so_per_frame() -> Result<f64, String> {
    let python = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python");
    let v = peer(&python, "benches/opensim_so.py", &["--model", "arm26"])?;
    v.get("ms_per_frame")
        .and_then(|x| x.as_f64())
        .map(|ms| ms * 1e-3)
        .ok_or_else(|| format!("no ms_per_frame in {v}"))
}

/// MyoSuite's fatigable elbow: environment steps per second and simulated seconds per step.
fn myosuite_elbow() -> Result<(f64, f64), String> {
    let python = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/myosuite-venv/bin/python");
    let v = peer(&python, "benches/myosuite_elbow.py", &[])?;
    let get = |k: &str| {
        v.get(k)
            .and_then(|x| x.as_f64())
            .ok_or_else(|| format!("no {k} in {v}"))
    };
    Ok((get("steps_per_s")?, get("sim_s_per_step")?))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seconds = args
        .iter()
        .position(|a| a == "--seconds")
        .and_then(|i| args.get(i + 1))
        .map_or(20.0, |s| s.parse().expect("--seconds S"));
    let with_opensim = !args.iter().any(|a| a == "--no-opensim");
    if args.iter().any(|a| a == "--instantiate") {
        // What ElbowFatigue's fmi2Instantiate costs: the model read from its file and the path
        // table built (docs/elbow-bench.md).
        let osim = PackagedModel::MoblArms41.osim();
        let (median, best) = repeat(|| {
            let start = Instant::now();
            ElbowData::read(&osim).expect("ElbowFatigue's data");
            start.elapsed().as_secs_f64()
        });
        println!(
            "ElbowFatigue instantiate (read MoBL-ARMS 41, tabulate the paths every \
             {TABLE_STEP_DEG}°): median {:.3} s, best {:.3} s",
            median, best
        );
        return;
    }
    if args.iter().any(|a| a == "--paths-only") {
        // One sweep of the reduced path evaluation alone, for callgrind (docs/elbow-bench.md).
        println!("{:.2} µs per evaluation", path_evaluation(true) * 1e6);
        return;
    }
    let arm = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians()).expect("7M at 50°");
    let models = bench_models(&arm.muscles);
    let required = |m: &BenchModel| {
        let mass = arm
            .dumbbell_mass(&m.actuators, DUMBBELL_SHARE_OF_MVC)
            .expect("dumbbell");
        arm.required_moment(mass)
    };
    if let Some(label) = args
        .iter()
        .position(|a| a == "--hold-only")
        .and_then(|i| args.get(i + 1))
    {
        // One hold alone, for callgrind (docs/elbow-bench.md).
        let m = models
            .iter()
            .find(|m| m.label == label)
            .expect("--hold-only 2M|7M|14M");
        let step = hold_step(m, required(m), seconds);
        println!("{label} hold step: {:.3} µs", step * 1e6);
        return;
    }
    println!("elbow step at 1 kHz, fatigue on (3CCr), static hold at {STATIC_HOLD_ANGLE_DEG}°:");
    let mut step_7m = 0.0;
    for m in &models {
        let required = required(m);
        let (median, best) = repeat(|| hold_step(m, required, seconds));
        if m.label == "7M" {
            step_7m = median;
        }
        println!(
            "  {} hold step: median {:.3} µs, best {:.3} µs; real-time factor {:.0}× \
             (median), {:.0}× (best)",
            m.label,
            median * 1e6,
            best * 1e6,
            1e-3 / median,
            1e-3 / best
        );
    }
    let (median, best) = repeat(|| path_evaluation(false));
    println!(
        "  7M wrapped paths, moment arms about every spanned coordinate: median {:.2} µs, best \
         {:.2} µs per evaluation",
        median * 1e6,
        best * 1e6
    );
    let (median, best) = repeat(|| path_evaluation(true));
    println!(
        "  7M wrapped paths, moment arms about the free elbow only: median {:.2} µs, best \
         {:.2} µs per evaluation",
        median * 1e6,
        best * 1e6
    );
    println!(
        "  7M hold step with one path evaluation (a moving elbow): {:.2} µs; real-time factor \
         {:.0}×",
        (step_7m + median) * 1e6,
        1e-3 / (step_7m + median)
    );
    if with_opensim {
        match opensim_so_per_frame() {
            Ok(so) => println!(
                "\nOpenSim 4.6 StaticOptimization on arm26 (6 muscles): {:.2} ms/frame, \
                 {:.0} frames/s; the 7M hold step is {:.0}× faster per frame",
                so * 1e3,
                1.0 / so,
                so / step_7m
            ),
            Err(e) => println!("\nOpenSim peer not run: {e}"),
        }
        match myosuite_elbow() {
            Ok((rate, dt)) => println!(
                "MyoSuite 3.0.0 myoFatiElbowPose1D6MRandom-v0 (6 muscles, CumulativeFatigue, \
                 MuJoCo): {rate:.0} steps/s of {dt} s: real-time factor {:.0}×; per step the 7M \
                 hold step is {:.0}× faster",
                rate * dt,
                1.0 / (rate * step_7m)
            ),
            Err(e) => {
                println!("MyoSuite peer not run ({e}; see benches/myosuite_elbow.py for its venv)")
            }
        }
    }
}
