//! Where the time of one internal step goes: the full pipeline on the assembled pilot (HYOID 1.2
//! neck, 72 muscles, helmet, torso) at 1 kHz and a constant 7.5 G, split by stage, with the
//! real-time factor; then OpenSim 4.6's StaticOptimization on the same .osim, run from the same
//! process (`benches/opensim_so.py` in the test venv), and the ratio per frame. The mode with
//! every cervical rotation independent (Zhou et al.) is timed too.
//!
//! `cargo bench --bench step_stages` (`-- --steps N` to change the number of timed steps;
//! `-- --no-opensim` to skip the peer; `-- --only look-ahead|check-6|independent` to run one
//! mode, as for counting its instructions under callgrind).
//!
//! The whole step is timed twice, untimed by stage: one 1 ms `advance` per step, so that every
//! step's outputs are read (the joint reactions and net loads computed each step), and 10 ms
//! `advance`s, as the FMU's `fmi2DoStep` runs them in the main job, where the outputs are
//! computed once per communication step.

#[path = "common/args.rs"]
mod args;
#[path = "common/context.rs"]
mod context;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use aviator_neck::dynamics::CouplingMode;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::sim::{Inputs, Parameters, STAGES, Simulator, StageTimes};

fn model_path() -> PathBuf {
    PackagedModel::HyoidNeck.osim()
}

/// Steps per timed block of the untimed run.
const BLOCK: u64 = 500;

/// The median and the best of the time per internal step over blocks of [`BLOCK`] steps (s),
/// advancing by `interval` (s) at a time (this VM's clock rate and neighbours vary from block to
/// block; the best block is the least disturbed).
#[derive(Clone, Copy)]
struct Untimed {
    median: f64,
    best: f64,
}

impl Untimed {
    fn run(sim: &mut Simulator, interval: f64, steps: u64) -> Self {
        let per_block = (BLOCK as f64 * sim_step(sim) / interval).round() as u64;
        let mut blocks = Vec::new();
        for _ in 0..steps.div_ceil(BLOCK) {
            let start = Instant::now();
            for _ in 0..per_block {
                sim.advance(interval).expect("step");
            }
            blocks.push(start.elapsed().as_secs_f64() / BLOCK as f64);
        }
        blocks.sort_by(f64::total_cmp);
        Untimed {
            median: blocks[blocks.len() / 2],
            best: blocks[0],
        }
    }

    fn print(&self, what: &str) {
        println!(
            "  whole step, untimed, {what}: median {:.2} µs, best {:.2} µs (blocks of {BLOCK} \
             steps); real-time factor at 1 kHz: {:.1}× (median), {:.1}× (best)",
            self.median * 1e6,
            self.best * 1e6,
            1e-3 / self.median,
            1e-3 / self.best
        );
    }
}

/// The internal step (s) of `sim`.
fn sim_step(sim: &Simulator) -> f64 {
    sim.parameters().internal_step
}

/// The communication step of the main job (s): `examples/acm_study.rs`'s default `--step`.
const COMMUNICATION_STEP: f64 = 0.01;

/// The whole step untimed by stage, outputs read every step and every [`COMMUNICATION_STEP`];
/// and the stage split over `steps` timed steps.
fn measure(
    preset: PosturePreset,
    coupling: CouplingMode,
    steps: u64,
) -> (Untimed, Untimed, StageTimes) {
    let neck = aviator_neck::model::osim::read_osim_file(&model_path()).expect("HYOID model");
    let params = Parameters {
        posture: preset,
        coupling,
        ..Parameters::default()
    };
    let h = params.internal_step;
    let mut sim = Simulator::new(neck, params, 0.0).expect("simulator");
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -7.5;
    sim.set_inputs(inputs).expect("inputs");
    sim.advance(0.2).expect("settle");
    let every_step = Untimed::run(&mut sim, h, steps);
    let communication = Untimed::run(&mut sim, COMMUNICATION_STEP, steps);
    let mut times = StageTimes::default();
    for _ in 0..steps {
        sim.advance_timed(h, &mut times).expect("step");
    }
    (every_step, communication, times)
}

/// OpenSim's static optimisation cost per frame (s), from `benches/opensim_so.py` (the slope
/// between two AnalyzeTool runs of different length, so model loading is not counted).
fn opensim_so_per_frame() -> Result<f64, String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let python = root.join(".venv/bin/python");
    let script = root.join("benches/opensim_so.py");
    if !python.is_file() {
        return Err(format!(
            "{} missing (run scripts/setup.sh)",
            python.display()
        ));
    }
    let out = Command::new(&python)
        .arg(&script)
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
        .find_map(|v| v.get("ms_per_frame")?.as_f64())
        .map(|ms| ms * 1e-3)
        .ok_or_else(|| format!("no JSON line with ms_per_frame in: {text}"))
}

fn main() {
    println!("{}", context::banner("step_stages"));
    let steps: u64 = args::arg("--steps", 5000);
    let with_opensim = !std::env::args().any(|a| a == "--no-opensim");
    let only: String = args::arg("--only", String::new());
    if !["", "look-ahead", "check-6", "independent"].contains(&only.as_str()) {
        eprintln!("bench: --only {only}: expected look-ahead, check-6 or independent");
        std::process::exit(2);
    }
    let mut per_step = Vec::new();
    for (key, preset, coupling, label) in [
        (
            "look-ahead",
            PosturePreset::LookAhead,
            CouplingMode::Coupled,
            "look-ahead",
        ),
        (
            "check-6",
            PosturePreset::Check6,
            CouplingMode::Coupled,
            "check-6",
        ),
        (
            "independent",
            PosturePreset::LookAhead,
            CouplingMode::AllIndependent,
            "look-ahead, 24 independent rotations (Zhou)",
        ),
    ] {
        if !only.is_empty() && only != key {
            continue;
        }
        let (every_step, communication, times) = measure(preset, coupling, steps);
        let total: f64 = times.seconds.iter().sum::<f64>() / times.steps as f64;
        println!("\n{label}, 7.5 G, {steps} steps of 1 ms:");
        println!("  {:<32} {:>9} {:>7}", "stage", "µs/step", "share");
        for (name, s) in STAGES.iter().zip(times.seconds) {
            let us = s / times.steps as f64 * 1e6;
            println!(
                "  {name:<32} {us:>9.2} {:>6.1}%",
                100.0 * us / (total * 1e6)
            );
        }
        println!("  {:<32} {:>9.2}", "sum of stages", total * 1e6);
        every_step.print("outputs every step");
        communication.print(&format!(
            "outputs every {:.0} ms (the main job's doStep)",
            COMMUNICATION_STEP * 1e3
        ));
        if coupling == CouplingMode::Coupled {
            per_step.push((every_step.median, communication.median));
        }
    }
    if with_opensim && !per_step.is_empty() {
        match opensim_so_per_frame() {
            Ok(so) => {
                let slowest =
                    |f: fn(&(f64, f64)) -> f64| per_step.iter().map(f).fold(0.0, f64::max);
                let (ours, ours_comm) = (slowest(|p| p.0), slowest(|p| p.1));
                println!(
                    "\nOpenSim 4.6 StaticOptimization: {:.1} ms/frame; one whole step here \
                     (slower posture, median) {:.2} µs with outputs every step: {:.0}× faster \
                     per frame; {:.2} µs in {:.0} ms doSteps: {:.0}×",
                    so * 1e3,
                    ours * 1e6,
                    so / ours,
                    ours_comm * 1e6,
                    COMMUNICATION_STEP * 1e3,
                    so / ours_comm
                );
            }
            Err(e) => println!("\nOpenSim peer not run: {e}"),
        }
    }
}
