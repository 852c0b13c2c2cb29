//! A G profile in the look-ahead and check-6 postures, run through the simulation core directly
//! (no FMU): the quickest way to see what the neck does under a load. Writes, per posture, the
//! outputs as CSV (row by row, so a run that stops early keeps what it wrote) and PNG figures of
//! the cervical loads, the unmet torques, and the most active muscles' activation and fatigue.
//!
//! `cargo run --release --example core_run -- [--profile constant:7.5] [--duration 300]
//! [--out out/constant-7.5g] [--step 0.01] [--coupling coupled|independent]`
//!
//! Profiles: `constant:G`, `plateau:G` (1 G, then a 1 G/s onset to G), `acm` (the main study's),
//! `sacm` (Burton's SACM), or a CSV file `time_s,gz_g`. G is +Gz (eyeballs down) (g).

#[path = "common/study_series.rs"]
mod study_series;

use std::path::{Path, PathBuf};

use aviator_neck::dynamics::CouplingMode;
use aviator_neck::fmi::variables::{Kind, VariableTable};
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::report::CsvLog;
use aviator_neck::scenario::GProfile;
use aviator_neck::sim::{Inputs, Parameters, Simulator};
use clap::Parser;
use study_series::{Columns, Series, progress_bar};

#[derive(Debug, Parser)]
#[command(about = "A G profile in both postures through the simulation core, with CSV and PNGs")]
struct Args {
    /// G profile: constant:G, plateau:G, acm, sacm, or a CSV file (time_s, gz_g) [+Gz, g].
    #[arg(long, default_value = "constant:7.5")]
    profile: String,
    /// Simulated duration (s).
    #[arg(long, default_value_t = 300.0)]
    duration: f64,
    /// Output interval (s) (the core's internal step is 1 ms).
    #[arg(long, default_value_t = 0.01)]
    step: f64,
    /// Output folder (CSV and PNG per posture).
    #[arg(long, default_value = "out/constant-7.5g")]
    out: PathBuf,
    /// Neck model (default: the HYOID 1.2 neck in data/).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Cervical rotations: `coupled` (the model's couplers) or `independent` (all 24, Zhou).
    #[arg(long, default_value = "coupled")]
    coupling: String,
}

fn main() {
    let args = Args::parse();
    if let Err(e) = run(&args) {
        eprintln!("core_run: {e}");
        std::process::exit(1);
    }
}

fn profile(spec: &str) -> Result<GProfile, String> {
    let level = |s: &str| {
        s.parse::<f64>()
            .ok()
            .filter(|g| g.is_finite() && (-15.0..=15.0).contains(g))
            .ok_or_else(|| format!("--profile {spec}: the level must be a number in [-15, 15] g"))
    };
    match spec.split_once(':') {
        Some(("constant", g)) => Ok(GProfile::constant(level(g)?)),
        Some(("plateau", g)) => Ok(GProfile::plateau(level(g)?, 1.0)),
        _ if spec == "acm" => Ok(GProfile::acm_idealized()),
        _ if spec == "sacm" => Ok(GProfile::sacm_burton()),
        _ if Path::new(spec).is_file() => {
            GProfile::from_csv(Path::new(spec)).map_err(|e| e.to_string())
        }
        _ => Err(format!(
            "--profile {spec}: expected constant:G, plateau:G, acm, sacm or an existing CSV file"
        )),
    }
}

fn run(args: &Args) -> Result<(), String> {
    if !(args.step >= 1e-3 && args.step <= 1.0) {
        return Err(format!("--step = {} is outside [0.001, 1] s", args.step));
    }
    if !(args.duration > 0.0 && args.duration <= 3600.0) {
        return Err(format!(
            "--duration = {} is outside (0, 3600] s",
            args.duration
        ));
    }
    let profile = profile(&args.profile)?;
    let coupling = match args.coupling.as_str() {
        "coupled" => CouplingMode::Coupled,
        "independent" => CouplingMode::AllIndependent,
        other => {
            return Err(format!(
                "--coupling {other}: expected coupled or independent"
            ));
        }
    };
    let path = match &args.model {
        Some(p) => p.clone(),
        None => PackagedModel::HyoidNeck.osim(),
    };
    let neck = read_osim_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    for (preset, name) in [
        (PosturePreset::LookAhead, "look-ahead"),
        (PosturePreset::Check6, "check-6"),
    ] {
        let dir = args.out.join(name);
        let params = Parameters {
            posture: preset,
            coupling,
            ..Parameters::default()
        };
        let sim = Simulator::new(neck.clone(), params, 0.0).map_err(|e| e.to_string())?;
        let s = simulate(sim, &profile, name, args, &dir)?;
        s.figures(name, &profile.name, &dir)?;
        println!("{name}: {}; results in {}", s.summary(), dir.display());
    }
    Ok(())
}

/// Runs the profile and logs every output of the FMU's variable table (so the columns are named
/// and ordered as the FMU's outputs), then `posture_held`.
fn simulate(
    mut sim: Simulator,
    profile: &GProfile,
    name: &str,
    args: &Args,
    dir: &Path,
) -> Result<Series, String> {
    let table = VariableTable::new(&sim).map_err(|e| e.to_string())?;
    let outputs: Vec<(String, usize)> = table
        .variables()
        .iter()
        .filter_map(|v| match v.kind {
            Kind::RealOutput { source, .. } => Some((v.name.clone(), source)),
            _ => None,
        })
        .collect();
    let names: Vec<String> = outputs.iter().map(|o| o.0.clone()).collect();
    let mut header = vec!["time_s".to_string(), "gz_g".to_string()];
    header.extend(names.iter().cloned());
    header.push("posture_held".into());
    let mut log = CsvLog::create(&dir.join("outputs.csv"), &header).map_err(|e| e.to_string())?;
    let n = (args.duration / args.step).round() as usize;
    let bar = progress_bar(n, name)?;
    let mut s = Series::new(n + 1, Columns::new(&names)?);
    let mut y = vec![0.0; outputs.len()];
    let mut row = Vec::with_capacity(header.len());
    for k in 0..=n {
        let t = k as f64 * args.step;
        if k > 0 {
            // Sample and hold: the input over [t − h, t] is the profile at t − h.
            let t0 = (k - 1) as f64 * args.step;
            let inputs = Inputs {
                load_factor: nalgebra::Vector3::new(0.0, 0.0, -profile.gz(t0)),
                ..Inputs::default()
            };
            sim.set_inputs(inputs)
                .map_err(|e| format!("t = {t0} s: {e}"))?;
            sim.advance(args.step).map_err(|e| e.to_string())?;
            bar.inc(1);
        }
        let o = sim.outputs();
        for (v, (_, source)) in y.iter_mut().zip(&outputs) {
            *v = o.values()[*source];
        }
        let gz = profile.gz(t);
        row.clear();
        row.extend([t, gz]);
        row.extend(&y);
        row.push(if o.posture_held() { 1.0 } else { 0.0 });
        log.row(&row).map_err(|e| e.to_string())?;
        s.push(t, gz, &y, o.posture_held());
    }
    bar.finish();
    log.flush().map_err(|e| e.to_string())?;
    Ok(s)
}
