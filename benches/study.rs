//! What users wait for: the main job's wall time and a sweep's throughput.
//!
//! * **Main job**: `target/release/examples/acm_study` (300 s of the ACM profile in look-ahead
//!   and check-6 through `target/fmu/AviatorNeck.fmu`, every CSV row and the PNG figures), run
//!   `--repeats` times into a temporary folder, as `bash scripts/study.sh` runs it. The bench
//!   builds both first (`cargo build --release --example acm_study`, `cargo run --release -p
//!   fmu-build`), so it times the code of this checkout.
//! * **Sweep**: `--runs` configurations (posture × helmet mass, the ACM profile for
//!   `--duration` s, no CSV) through [`run_study`], the function behind the findings tests and
//!   `aviator-neck study`, first on one thread, then on two threads taking runs from one queue:
//!   runs per second, simulated seconds per wall second and the speed-up.
//!
//! The load average is printed beside the figures: this machine's wall clock moves with it.
//!
//! `cargo bench --bench study [-- --repeats 2 --runs 8 --duration 30 --no-main-job]`

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[path = "common/args.rs"]
mod args;
#[path = "common/context.rs"]
mod context;

use args::arg;

use aviator_neck::model::Model;
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::{Helmet, PosturePreset};
use aviator_neck::scenario::GProfile;
use aviator_neck::sim::Parameters;
use aviator_neck::study::{StudyConfig, run_study};

fn flag(name: &str) -> bool {
    std::env::args().any(|a| a == name)
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// Runs `cargo args` in the repository; exits naming the command if it fails.
fn cargo(args: &[&str]) {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo).args(args).current_dir(root()).status();
    if !matches!(status, Ok(s) if s.success()) {
        eprintln!("study bench: `cargo {}` failed: {status:?}", args.join(" "));
        std::process::exit(1);
    }
}

fn main_job(repeats: usize) {
    cargo(&["build", "--release", "-q", "--example", "acm_study"]);
    cargo(&["run", "--release", "-q", "-p", "fmu-build"]);
    let binary = target_dir().join("release/examples/acm_study");
    let fmu = target_dir().join("fmu/AviatorNeck.fmu");
    let out = tempfile::tempdir().expect("temporary folder");
    let mut walls = Vec::new();
    for k in 0..repeats {
        let load = context::load_average();
        let start = Instant::now();
        let status = Command::new(&binary)
            .arg("--fmu")
            .arg(&fmu)
            .arg("--out")
            .arg(out.path())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status();
        let wall = start.elapsed().as_secs_f64();
        if !matches!(status, Ok(s) if s.success()) {
            eprintln!("study bench: {} failed: {status:?}", binary.display());
            std::process::exit(1);
        }
        let bytes = csv_bytes(out.path());
        println!(
            "main job, run {}: both postures, 300 s, full CSV ({:.0} MB) and figures: {wall:.2} s \
             wall (load average before: {load})",
            k + 1,
            bytes / 1e6
        );
        walls.push(wall);
    }
    let best = walls.iter().copied().fold(f64::INFINITY, f64::min);
    println!(
        "main job: best {best:.2} s of {repeats} (goal: 6 s), {:.0}x real time for 600 s simulated",
        600.0 / best
    );
}

fn csv_bytes(dir: &Path) -> f64 {
    ["look-ahead", "check-6"]
        .iter()
        .filter_map(|p| std::fs::metadata(dir.join(p).join("outputs.csv")).ok())
        .map(|m| m.len() as f64)
        .sum()
}

/// The sweep's configurations: the two postures × helmet masses from 1.0 kg up by 0.25 kg.
fn sweep(runs: usize, duration: f64) -> Vec<StudyConfig> {
    (0..runs)
        .map(|k| {
            let mut params = Parameters {
                posture: if k % 2 == 0 {
                    PosturePreset::LookAhead
                } else {
                    PosturePreset::Check6
                },
                ..Parameters::default()
            };
            params.helmet = Helmet {
                mass: 1.0 + 0.25 * (k / 2) as f64,
                ..params.helmet
            };
            StudyConfig {
                params,
                profile: GProfile::acm_idealized(),
                duration,
                sample_interval: 0.01,
            }
        })
        .collect()
}

/// Runs every configuration on `threads` threads taking them from one queue; seconds taken.
fn run_sweep(neck: &Model, configs: &[StudyConfig], threads: usize) -> f64 {
    let next = AtomicUsize::new(0);
    let start = Instant::now();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                while let Some(c) = configs.get(next.fetch_add(1, Ordering::Relaxed)) {
                    run_study(neck, c, |_, _, _| {}).expect("study run");
                }
            });
        }
    });
    start.elapsed().as_secs_f64()
}

fn main() {
    let repeats = arg("--repeats", 2usize);
    let runs = arg("--runs", 8usize).max(2);
    let duration = arg("--duration", 30.0f64);
    println!("{}", context::banner("study bench"));
    if !flag("--no-main-job") {
        main_job(repeats.max(1));
    }
    let neck = read_osim_file(&PackagedModel::HyoidNeck.osim()).expect("HYOID model");
    let configs = sweep(runs, duration);
    let simulated = runs as f64 * duration;
    let mut secs = [0.0; 2];
    for (threads, slot) in [1, 2].into_iter().zip(&mut secs) {
        let load = context::load_average();
        *slot = run_sweep(&neck, &configs, threads);
        println!(
            "sweep on {threads} thread(s): {runs} runs of {duration} s in {:.2} s: {:.2} runs/s, \
             {:.0} simulated s per wall s (load average before: {load})",
            *slot,
            runs as f64 / *slot,
            simulated / *slot
        );
    }
    println!(
        "sweep speed-up of 2 threads over 1: {:.2}",
        secs[0] / secs[1]
    );
}
