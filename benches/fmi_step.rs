//! What the FMI layer adds to a step (issue 12 item 2): one `fmi2DoStep` of 10 ms through the
//! `fmi` crate's importer on the packaged FMU, against `Simulator::advance(10 ms)` — the same 10
//! internal steps — run in the same process from the same state, and `fmi2GetReal` of every Real
//! output against a plain copy of the core's output buffer.
//!
//! Three engines advance in lockstep at a constant load factor: FMU instance A (doStep only),
//! FMU instance B (what a host does: set the three load-factor inputs, doStep, get every Real
//! output) and the core simulator. Each block times K communication steps of each, in turn, so
//! that the machine's drift hits all three alike; the bench reports the median over blocks of
//! each and of the per-block ratio. After every block the muscle forces, activations and
//! fatigue of both instances are checked against the core's, bit for bit: the three did the same
//! work.
//!
//! `cargo bench --bench fmi_step [-- --blocks 40 --block 20 --g 7.5 --posture look-ahead]`
//! (package the FMU first: `cargo run --release -p fmu-build`).

#[path = "common/args.rs"]
mod args;
#[path = "common/context.rs"]
mod context;

use args::arg;

use std::path::PathBuf;
use std::time::Instant;

use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::sim::{Inputs, Parameters, Simulator};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::{FmiImport, FmiInstance};

/// Communication step (s).
const H: f64 = 0.01;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn fmu() -> Fmi2Import {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let path = std::env::var_os("AVIATOR_NECK_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/fmu/AviatorNeck.fmu"));
    fmi::import::from_path(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; build it with `cargo run --release -p fmu-build`",
            path.display()
        )
    })
}

/// The value references of the named variables; panics naming one the FMU lacks.
fn references(import: &Fmi2Import, names: &[String]) -> Vec<u32> {
    let md = import.model_description();
    names
        .iter()
        .map(|n| {
            md.model_variable_by_name(n)
                .unwrap_or_else(|e| panic!("the FMU has no variable {n}: {e}"))
                .value_reference
        })
        .collect()
}

fn main() {
    println!("{}", context::banner("fmi_step"));
    let blocks: usize = arg("--blocks", 40);
    let per_block: usize = arg("--block", 20);
    let g: f64 = arg("--g", 7.5);
    let posture: String = arg("--posture", "look-ahead".to_string());
    let (preset, posture_code) = match posture.as_str() {
        "look-ahead" => (PosturePreset::LookAhead, 0),
        "check-6" => (PosturePreset::Check6, 1),
        other => panic!("--posture {other}: expected look-ahead or check-6"),
    };
    assert!(
        blocks > 0 && per_block > 0,
        "--blocks and --block must be positive"
    );

    let import = fmu();
    let md = import.model_description();
    let outputs: Vec<u32> = md
        .model_variables
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter(|v| matches!(v.elem, ScalarVariableElement::Real(_)))
        .map(|v| v.value_reference)
        .collect();
    let inputs = references(
        &import,
        &["load_factor.x", "load_factor.y", "load_factor.z"].map(String::from),
    );
    let input_values = [0.0, 0.0, -g];
    let posture_vr = references(&import, &["posture_preset".to_string()])[0];

    let neck = read_osim_file(&PackagedModel::HyoidNeck.osim()).expect("HYOID model");
    let params = Parameters {
        posture: preset,
        ..Parameters::default()
    };
    let mut core = Simulator::new(neck, params, 0.0).expect("simulator");
    let mut core_inputs = Inputs::default();
    core_inputs.load_factor.z = -g;
    core.set_inputs(core_inputs).expect("inputs");
    let muscles: Vec<String> = core
        .model()
        .muscles
        .iter()
        .map(|m| m.name.clone())
        .collect();
    let watched: Vec<String> = ["force", "activation", "fatigued"]
        .iter()
        .flat_map(|q| muscles.iter().map(move |m| format!("muscle.{m}.{q}")))
        .collect();
    let watched_vr = references(&import, &watched);

    let start = |name: &str| -> InstanceCS {
        let mut inst = import
            .instantiate_cs(name, false, false)
            .expect("instantiate");
        inst.set_integer(&[posture_vr], &[posture_code])
            .expect("posture_preset");
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).expect("init");
        FmiInstance::exit_initialization_mode(&mut inst).expect("init");
        inst.set_real(&inputs, &input_values).expect("inputs");
        inst
    };
    let mut plain = start("doStep");
    let mut host = start("host");
    let mut y = vec![0.0; outputs.len()];
    let mut watched_y = vec![0.0; watched_vr.len()];
    let mut t = 0.0;
    // Settle 0.1 s, untimed.
    for _ in 0..10 {
        plain.do_step(t, H, true).expect("doStep");
        host.do_step(t, H, true).expect("doStep");
        core.advance(H).expect("advance");
        t += H;
    }

    let (mut fmu_s, mut host_s, mut core_s, mut ratio) = (vec![], vec![], vec![], vec![]);
    let (mut get_s, mut copy_s) = (vec![], vec![]);
    let mut copy = vec![0.0; core.outputs().values().len()];
    for _ in 0..blocks {
        let t0 = t;
        let clock = Instant::now();
        for k in 0..per_block {
            plain.do_step(t0 + k as f64 * H, H, true).expect("doStep");
        }
        let a = clock.elapsed().as_secs_f64();
        let clock = Instant::now();
        for k in 0..per_block {
            host.set_real(&inputs, &input_values).expect("set");
            host.do_step(t0 + k as f64 * H, H, true).expect("doStep");
            host.get_real(&outputs, &mut y).expect("get");
        }
        let b = clock.elapsed().as_secs_f64();
        let clock = Instant::now();
        for _ in 0..per_block {
            core.advance(H).expect("advance");
        }
        let c = clock.elapsed().as_secs_f64();
        t = t0 + per_block as f64 * H;
        let clock = Instant::now();
        for _ in 0..per_block {
            plain.get_real(&outputs, &mut y).expect("get");
        }
        let get = clock.elapsed().as_secs_f64();
        let clock = Instant::now();
        for _ in 0..per_block {
            copy.copy_from_slice(core.outputs().values());
            std::hint::black_box(&copy);
        }
        let cp = clock.elapsed().as_secs_f64();
        let per = |s: f64| s / per_block as f64;
        fmu_s.push(per(a));
        host_s.push(per(b));
        core_s.push(per(c));
        ratio.push(a / c);
        get_s.push(per(get));
        copy_s.push(per(cp));

        let out = core.outputs();
        let expected: Vec<f64> = [
            out.muscle_force(),
            out.muscle_activation(),
            out.muscle_fatigued(),
        ]
        .concat();
        for (inst, label) in [(&mut plain, "doStep"), (&mut host, "host")] {
            inst.get_real(&watched_vr, &mut watched_y).expect("get");
            if let Some(i) =
                (0..expected.len()).find(|&i| watched_y[i].to_bits() != expected[i].to_bits())
            {
                panic!(
                    "at t = {t} s instance {label}'s {} = {} differs from the core's {}",
                    watched[i], watched_y[i], expected[i]
                );
            }
        }
    }

    let us = |v: &[f64]| median(v.to_vec()) * 1e6;
    println!(
        "{posture}, {g} G, {blocks} blocks of {per_block} communication steps of {} ms \
         (median over blocks):",
        H * 1e3
    );
    println!(
        "  fmi2DoStep (importer, FMU)               {:>9.2} µs per call",
        us(&fmu_s)
    );
    println!(
        "  Simulator::advance (core, same steps)    {:>9.2} µs per call ({:.2} µs per internal \
         step, {:.1}× real time)",
        us(&core_s),
        us(&core_s) / 10.0,
        H / (us(&core_s) * 1e-6)
    );
    println!(
        "  doStep / advance, per block              {:>9.4}   (goal ≤ 1.05)",
        median(ratio)
    );
    println!(
        "  set 3 inputs + doStep + get {} Reals    {:>9.2} µs per call",
        outputs.len(),
        us(&host_s)
    );
    println!(
        "  fmi2GetReal of {} outputs              {:>9.3} µs; copy of the core's {} values: \
         {:.3} µs",
        outputs.len(),
        us(&get_s),
        copy.len(),
        us(&copy_s)
    );
    println!(
        "  both instances' muscle forces, activations and fatigue equal the core's bit for bit \
         after every block ({} values each)",
        watched_vr.len()
    );
}
