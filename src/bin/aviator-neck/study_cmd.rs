//! `aviator-neck study`: one run of the aviator study ([`aviator_neck::study::run_study`]) on
//! the idealized ACM profile scaled to a peak +Gz, with any FMU parameter set by its name, and
//! its metrics printed (as JSON with `--json`). Sweeps (`examples/ray_sweep.py`) call this, so a
//! sweep measures what the findings tests and the sensitivity table measure.
//!
//! Parameters are looked up in the FMU's variable table
//! ([`aviator_neck::fmi::variables::VariableTable`]) and checked against the same ranges as
//! `fmi2SetReal` / `fmi2SetInteger`, so a name and a value that the FMU accepts are accepted here
//! and mean the same.

use std::path::PathBuf;

use aviator_neck::fmi::variables::{Causality, Kind, VariableTable};
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::range::check_range;
use aviator_neck::scenario::GProfile;
use aviator_neck::sim::{Parameters, Simulator};
use aviator_neck::study::{StudyConfig, run_study};
use clap::{Args, ValueEnum};

/// The posture presets a study runs (the `posture_preset` FMU parameter; custom postures take
/// their targets from inputs, which the study leaves at zero).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Posture {
    /// Seated upright, looking ahead (posture_preset = 0)
    LookAhead,
    /// Head turned and extended, torso turned, to look behind (posture_preset = 1)
    #[value(name = "check-6")]
    Check6,
}

impl Posture {
    fn preset(self) -> PosturePreset {
        match self {
            Posture::LookAhead => PosturePreset::LookAhead,
            Posture::Check6 => PosturePreset::Check6,
        }
    }
}

/// Options of `aviator-neck study` (the command's description is in `main.rs`).
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct StudyArgs {
    /// Model file (.osim) [default: the HYOID 1.2 neck in the data/ folder of the source tree
    /// this program was built from]
    #[arg(long, value_name = "OSIM")]
    pub model: Option<PathBuf>,
    /// Posture preset (the posture_preset parameter)
    #[arg(long, value_enum, default_value_t = Posture::LookAhead)]
    pub posture: Posture,
    /// Helmet mass, in kg (the helmet.mass parameter; 0 to 5) [default: the HGU-68/P's 1.47]
    #[arg(long, value_name = "KG")]
    pub helmet_mass: Option<f64>,
    /// Peak +Gz of the idealized ACM profile, in g: its excursions above 1 G are stretched so
    /// that its 7.5 G peaks become this (1 to 15)
    #[arg(long, value_name = "G", default_value_t = 7.5)]
    pub peak_g: f64,
    /// Simulated time, in s (1 to 300, the profile's length)
    #[arg(long, value_name = "S", default_value_t = 300.0)]
    pub duration: f64,
    /// Interval between the samples the metrics are computed from, in s (0.001 to 1)
    #[arg(long, value_name = "S", default_value_t = 0.01)]
    pub sample_interval: f64,
    /// Any FMU parameter by its name, NAME=VALUE (e.g. fatigue.fatigue_rate=0.02,
    /// load_sharing.criterion=1); repeatable; applied after --posture and --helmet-mass
    #[arg(long = "param", value_name = "NAME=VALUE")]
    pub params: Vec<String>,
    /// Print the metrics as one JSON object (the fields of aviator_neck::study::StudyMetrics)
    #[arg(long)]
    pub json: bool,
}

/// Sets the parameter `name` of `params` to `text`, as `fmi2SetReal` / `fmi2SetInteger` would.
fn set_parameter(
    table: &VariableTable,
    params: &mut Parameters,
    name: &str,
    text: &str,
) -> Result<(), String> {
    let v = table.by_name(name).ok_or_else(|| {
        let names: Vec<&str> = table
            .variables()
            .iter()
            .filter(|v| v.causality() == Causality::Parameter)
            .map(|v| v.name.as_str())
            .collect();
        format!(
            "--param {name}: no FMU parameter of that name; the parameters are {}",
            names.join(", ")
        )
    })?;
    let text = text.trim();
    match v.kind {
        Kind::RealParameter {
            unit,
            min,
            max,
            set,
            ..
        } => {
            let x: f64 = text
                .parse()
                .map_err(|_| format!("--param {name}: \"{text}\" is not a number"))?;
            check_range(name, x, min, max, unit.name()).map_err(|e| e.to_string())?;
            set(params, x);
            Ok(())
        }
        Kind::IntegerParameter { min, max, set, .. } => {
            let x: i32 = text
                .parse()
                .map_err(|_| format!("--param {name}: \"{text}\" is not an integer code"))?;
            if x < min || x > max || !set(params, x) {
                return Err(format!(
                    "{name} = {x} is outside the allowed range [{min}, {max}]"
                ));
            }
            Ok(())
        }
        _ => Err(format!(
            "--param {name}: {name} is an {}, not a parameter",
            v.causality().name()
        )),
    }
}

/// Runs `aviator-neck study`.
pub fn run(a: &StudyArgs) -> Result<(), String> {
    let range = |option: &str, v: f64, lo: f64, hi: f64| {
        check_range(option, v, lo, hi, "s").map_err(|e| e.to_string())
    };
    range("--duration", a.duration, 1.0, 300.0)?;
    range("--sample-interval", a.sample_interval, 1e-3, 1.0)?;
    let profile = GProfile::acm_idealized()
        .scaled_to_peak(a.peak_g)
        .map_err(|e| format!("--peak-g: {e}"))?;
    let path = match &a.model {
        Some(p) => p.clone(),
        None => PackagedModel::HyoidNeck.existing_osim()?,
    };
    let neck = read_osim_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    // The table's parameter rows do not depend on the model, but the table is built from a
    // simulator; a default one is cheap next to the run.
    let table = Simulator::new(neck.clone(), Parameters::default(), 0.0)
        .map_err(|e| format!("{}: {e}", path.display()))
        .and_then(|sim| VariableTable::new(&sim).map_err(|e| e.to_string()))?;
    let mut params = Parameters::default();
    let mut assignments = vec![(
        "posture_preset".to_string(),
        a.posture.preset().code().to_string(),
    )];
    if let Some(m) = a.helmet_mass {
        assignments.push(("helmet.mass".to_string(), m.to_string()));
    }
    for p in &a.params {
        let (name, value) = p
            .split_once('=')
            .ok_or_else(|| format!("--param \"{p}\": expected NAME=VALUE"))?;
        assignments.push((name.trim().to_string(), value.to_string()));
    }
    for (name, value) in &assignments {
        set_parameter(&table, &mut params, name, value)?;
    }
    let config = StudyConfig {
        params,
        profile,
        duration: a.duration,
        sample_interval: a.sample_interval,
    };
    let metrics = run_study(&neck, &config, |_, _, _| {}).map_err(|e| e.to_string())?;
    let value = serde_json::to_value(&metrics).map_err(|e| e.to_string())?;
    if a.json {
        println!("{value}");
    } else if let serde_json::Value::Object(fields) = value {
        for (name, v) in fields {
            println!("{name:32} {v}");
        }
    }
    Ok(())
}
