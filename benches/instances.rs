//! Many simulators in one process: memory per instance and throughput on 1 and 2 threads.
//!
//! * Memory: the resident set (from `/proc/self/statm`) grows by this much per [`Simulator`]
//!   built, over `--instances` of them (look-ahead, default parameters), each with its own
//!   assembled model and all sharing one ([`PilotModel`]), beside the size of the model alone.
//! * Throughput: `--instances` simulators each advanced `--steps` internal steps at 7.5 G, all on
//!   one thread, then split over two threads; internal steps per second, the real-time factor per
//!   instance-step (1 ms of simulated time per step) and the speed-up of two threads over one.
//!
//! `cargo bench --bench instances [-- --instances 8 --steps 2000]`

#[path = "common/args.rs"]
mod args;
#[path = "common/context.rs"]
mod context;

use args::arg;

use std::time::Instant;

use aviator_neck::model::Model;
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::assemble_pilot;
use aviator_neck::sim::{Inputs, Parameters, PilotModel, Simulator};

/// Resident set size of this process (bytes), from /proc/self/statm (pages × 4096).
fn resident_bytes() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(f64::NAN);
    pages * 4096.0
}

fn simulator(neck: &Model, shared: Option<&PilotModel>) -> Simulator {
    let params = Parameters::default();
    let mut sim = match shared {
        Some(pilot) => Simulator::with_pilot(pilot, params, 0.0),
        None => Simulator::new(neck.clone(), params, 0.0),
    }
    .expect("simulator");
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -7.5;
    sim.set_inputs(inputs).expect("inputs");
    sim
}

/// Advances every simulator of `sims` by `steps` internal steps; returns the seconds taken.
fn run(sims: &mut [Simulator], steps: usize) -> f64 {
    let start = Instant::now();
    for _ in 0..steps {
        for s in sims.iter_mut() {
            s.advance(1e-3).expect("step");
        }
    }
    start.elapsed().as_secs_f64()
}

fn main() {
    println!("{}", context::banner("instances"));
    let n = arg("--instances", 8).max(2);
    let steps = arg("--steps", 2000);
    let neck = read_osim_file(&PackagedModel::HyoidNeck.osim()).expect("HYOID model");

    // Everything stays alive until the end, so that no measurement reuses memory another freed.
    let pilot = PilotModel::assemble(&neck, &Parameters::default()).expect("pilot");
    let before = resident_bytes();
    let mut sims: Vec<Simulator> = (0..n).map(|_| simulator(&neck, Some(&pilot))).collect();
    let per_shared = (resident_bytes() - before) / n as f64;
    let before = resident_bytes();
    let own: Vec<Simulator> = (0..n).map(|_| simulator(&neck, None)).collect();
    let per_own = (resident_bytes() - before) / n as f64;
    let before = resident_bytes();
    let models: Vec<Model> = (0..n)
        .map(|_| assemble_pilot(&neck, &Parameters::default().pilot()).expect("pilot"))
        .collect();
    let per_model = (resident_bytes() - before) / n as f64;
    println!(
        "memory per simulator ({n} built, resident set growth): {:.0} kB with its own model, \
         {:.0} kB sharing one; the assembled model alone is {:.0} kB",
        per_own / 1e3,
        per_shared / 1e3,
        per_model / 1e3
    );
    drop((own, models));

    run(&mut sims, 100); // warm up
    let one = run(&mut sims, steps);
    let total = (n * steps) as f64;
    let (left, right) = sims.split_at_mut(n / 2);
    let start = Instant::now();
    std::thread::scope(|s| {
        s.spawn(|| run(left, steps));
        s.spawn(|| run(right, steps));
    });
    let two = start.elapsed().as_secs_f64();
    for (threads, secs) in [(1, one), (2, two)] {
        println!(
            "{threads} thread(s): {n} simulators x {steps} steps in {secs:.3} s: {:.0} steps/s, \
             {:.1} us per step, {:.0}x real time per instance-step",
            total / secs,
            secs / total * 1e6,
            total * 1e-3 / secs
        );
    }
    println!("speed-up of 2 threads over 1: {:.2}", one / two);
}
