//! The main study: the 300 s idealized aerial-combat-manoeuvring G profile in the look-ahead and
//! check-6 postures, run through the packaged FMU with the `fmi` crate's FMI 2.0 importer, as a
//! host program would. Writes, per posture, every Real input and output and `posture_held` as CSV
//! and, with `--format parquet` or `both`, as a zstd-compressed Parquet table (row by row, so a
//! run that stops early keeps what it wrote) and PNG figures of the cervical
//! loads (joint compression, the net intersegmental moment Zhou et al. plot, the joint reaction
//! moment), the unmet torque, the posture, and the most active muscles' activation and fatigue.
//!
//! The two postures run at the same time, each in its own thread with its own FMU instance
//! (`--jobs 1` runs them one after the other). `--output-interval` thins the table's rows and
//! `--variables` picks its columns by name patterns; the figures always use every communication
//! point.
//!
//! `cargo run --release --example acm_study -- [--fmu target/fmu/AviatorNeck.fmu] [--out out/acm]
//! [--duration 300] [--step 0.01] [--output-interval 0.01] [--variables 'level.*,muscle.*.fatigued']
//! [--postures look-ahead,check-6] [--jobs 2] [--format csv|parquet|both]` (scripts/study.sh builds
//! the FMU and runs this).

use std::path::{Path, PathBuf};

#[path = "common/parquet_log.rs"]
mod parquet_log;
#[path = "common/study_series.rs"]
mod study_series;

use aviator_neck::report::CsvLog;
use aviator_neck::scenario::GProfile;
use clap::Parser;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::fmi2::schema::{Causality, ScalarVariableElement};
use fmi::traits::{FmiImport, FmiInstance};
use indicatif::MultiProgress;
use parquet_log::ParquetLog;
use study_series::{Columns, Series, progress_bar};
use wildmatch::WildMatch;

/// The postures of the study: the name used for folders and `--postures`, and the
/// `posture_preset` code.
const POSTURES: [(&str, i32); 2] = [("look-ahead", 0), ("check-6", 1)];

#[derive(Debug, Parser)]
#[command(about = "300 s ACM study in the look-ahead and check-6 postures, through the FMU")]
struct Args {
    /// The packaged FMU.
    #[arg(long, default_value = "target/fmu/AviatorNeck.fmu")]
    fmu: PathBuf,
    /// Output folder (the table and PNG figures per posture).
    #[arg(long, default_value = "out/acm")]
    out: PathBuf,
    /// Simulated duration (s) (the profile holds its last value beyond 300 s).
    #[arg(long, default_value_t = 300.0)]
    duration: f64,
    /// Communication step (s) (the FMU's internal step is 1 ms).
    #[arg(long, default_value_t = 0.01)]
    step: f64,
    /// Interval between table rows (s), a whole multiple of --step; default: every step.
    #[arg(long)]
    output_interval: Option<f64>,
    /// Table columns beside time_s and gz_g: comma-separated FMU variable names, `*` matching any
    /// text (for example `level.C7_T1.*,muscle.*.fatigued`); default: every Real input and output
    /// and posture_held.
    #[arg(long, value_delimiter = ',')]
    variables: Vec<String>,
    /// Postures to run (look-ahead, check-6).
    #[arg(long, value_delimiter = ',', default_values_t = POSTURES.map(|p| p.0.to_string()))]
    postures: Vec<String>,
    /// Postures run at the same time, each in a thread of its own (1 or 2).
    #[arg(long, default_value_t = 2)]
    jobs: usize,
    /// Table of each posture: csv (outputs.csv), parquet (outputs.parquet: columnar, zstd) or
    /// both.
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
}

/// The table format(s) written per posture.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Format {
    Csv,
    Parquet,
    Both,
}

/// What the table of one posture holds: every `rows_every`-th communication point, the columns of
/// the full row (time, +Gz, the Real inputs, the Real outputs, posture_held) at `columns`.
struct TablePlan {
    header: Vec<String>,
    columns: Vec<usize>,
    rows_every: usize,
}

impl TablePlan {
    /// Picks the columns of `full` (the names of the full row) matching `patterns` (all when
    /// empty; time_s and gz_g always); an error names a pattern that matches nothing.
    fn new(args: &Args, full: &[String]) -> Result<Self, String> {
        let ratio = args.output_interval.unwrap_or(args.step) / args.step;
        let rows_every = ratio.round();
        if !(rows_every >= 1.0 && (ratio - rows_every).abs() < 1e-9 * ratio) {
            return Err(format!(
                "--output-interval = {} s is not a whole multiple (1, 2, ...) of --step = {} s",
                args.output_interval.unwrap_or(f64::NAN),
                args.step
            ));
        }
        let mut columns: Vec<usize> = vec![0, 1];
        if args.variables.is_empty() {
            columns.extend(2..full.len());
        } else {
            let patterns: Vec<WildMatch> =
                args.variables.iter().map(|p| WildMatch::new(p)).collect();
            for (p, m) in args.variables.iter().zip(&patterns) {
                if !full[2..].iter().any(|n| m.matches(n)) {
                    return Err(format!(
                        "--variables: `{p}` matches no variable of the FMU (names as in its \
                         modelDescription.xml, `*` for any text)"
                    ));
                }
            }
            columns
                .extend((2..full.len()).filter(|&i| patterns.iter().any(|m| m.matches(&full[i]))));
        }
        Ok(TablePlan {
            header: columns.iter().map(|&i| full[i].clone()).collect(),
            columns,
            rows_every: rows_every as usize,
        })
    }
}

fn main() {
    let args = Args::parse();
    if let Err(e) = run(&args) {
        eprintln!("acm_study: {e}");
        std::process::exit(1);
    }
}

fn run(args: &Args) -> Result<(), String> {
    if !(args.step > 0.0 && args.step <= 1.0) {
        return Err(format!("--step = {} is outside (0, 1] s", args.step));
    }
    if !(args.duration > 0.0 && args.duration <= 3600.0) {
        return Err(format!(
            "--duration = {} is outside (0, 3600] s",
            args.duration
        ));
    }
    if !(1..=2).contains(&args.jobs) {
        return Err(format!("--jobs = {} is outside 1..=2", args.jobs));
    }
    let postures = args
        .postures
        .iter()
        .map(|p| {
            POSTURES
                .iter()
                .copied()
                .find(|q| q.0 == p)
                .ok_or_else(|| format!("--postures: `{p}` is not one of look-ahead, check-6"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let profile = GProfile::acm_idealized();
    let bars = MultiProgress::new();
    // Each posture loads the FMU itself: an importer's instances are not `Send`, and two loads
    // keep the runs as independent as two host processes.
    let one = |(name, code): (&str, i32)| -> Result<String, String> {
        let import: Fmi2Import = fmi::import::from_path(&args.fmu).map_err(|e| {
            format!(
                "{}: {e} (build it with `cargo run --release -p fmu-build`)",
                args.fmu.display()
            )
        })?;
        let dir = args.out.join(name);
        let s = simulate(&import, &profile, code, name, args, &dir, &bars)
            .map_err(|e| format!("{name}: {e}"))?;
        s.figures(name, &profile.name, &dir)
            .map_err(|e| format!("{name}: {e}"))?;
        Ok(format!(
            "{name}: {}; results in {}",
            s.summary(),
            dir.display()
        ))
    };
    let results: Vec<Result<String, String>> = if args.jobs == 1 {
        postures.into_iter().map(one).collect()
    } else {
        std::thread::scope(|scope| {
            let handles: Vec<_> = postures
                .into_iter()
                .map(|p| scope.spawn(move || one(p)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().unwrap_or_else(|_| Err("the run panicked".into())))
                .collect()
        })
    };
    // Every posture reports; a failed one does not hide what the other wrote.
    let mut failed = Vec::new();
    for r in results {
        match r {
            Ok(line) => println!("{line}"),
            Err(e) => failed.push(e),
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(failed.join("\nacm_study: "))
    }
}

fn simulate(
    import: &Fmi2Import,
    profile: &GProfile,
    posture_code: i32,
    name: &str,
    args: &Args,
    dir: &Path,
    bars: &MultiProgress,
) -> Result<Series, String> {
    let md = import.model_description();
    let vr = |n: &str| {
        md.model_variable_by_name(n)
            .map(|v| v.value_reference)
            .map_err(|e| format!("FMU variable {n}: {e}"))
    };
    let reals = |causality: Causality| -> (Vec<String>, Vec<u32>) {
        md.model_variables
            .variables
            .iter()
            .filter(|v| v.causality == causality)
            .filter(|v| matches!(v.elem, ScalarVariableElement::Real(_)))
            .map(|v| (v.name.clone(), v.value_reference))
            .unzip()
    };
    let (input_names, input_vrs) = reals(Causality::Input);
    let (output_names, output_vrs) = reals(Causality::Output);
    let columns = Columns::new(&output_names).map_err(|e| format!("the FMU's {e}"))?;

    let lz = vr("load_factor.z")?;
    let held_vr = vr("posture_held")?;
    let mut inst = import
        .instantiate_cs(name, false, true)
        .map_err(|e| format!("instantiate: {e}"))?;
    inst.set_integer(&[vr("posture_preset")?], &[posture_code])
        .map_err(fail("posture_preset"))?;
    inst.set_real(&[lz], &[-profile.gz(0.0)])
        .map_err(fail("load_factor.z"))?;
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(args.duration))
        .map_err(fail("enter initialization"))?;
    FmiInstance::exit_initialization_mode(&mut inst).map_err(fail("exit initialization"))?;

    // Columns: time, the profile, every Real input as the FMU holds it, every Real output, and
    // posture_held (1 or 0).
    let mut header = vec!["time_s".to_string(), "gz_g".to_string()];
    header.extend(input_names.iter().cloned());
    header.extend(output_names.iter().cloned());
    header.push("posture_held".to_string());
    let plan = TablePlan::new(args, &header)?;
    let mut csv_log = match args.format {
        Format::Csv | Format::Both => Some(
            CsvLog::create(&dir.join("outputs.csv"), &plan.header).map_err(|e| e.to_string())?,
        ),
        Format::Parquet => None,
    };
    let mut parquet_log = match args.format {
        Format::Parquet | Format::Both => Some(ParquetLog::create(
            &dir.join("outputs.parquet"),
            &plan.header,
        )?),
        Format::Csv => None,
    };
    let n = (args.duration / args.step).round() as usize;
    let bar = bars.add(progress_bar(n, name)?);
    let mut u = vec![0.0; input_vrs.len()];
    let mut y = vec![0.0; output_vrs.len()];
    let mut held = [0];
    let mut s = Series::new(n + 1, columns);
    let mut row = vec![0.0; header.len()];
    let mut picked = vec![0.0; plan.columns.len()];
    for k in 0..=n {
        let t = k as f64 * args.step;
        if k > 0 {
            // Sample and hold: the input over [t − h, t] is the profile at t − h.
            let t0 = (k - 1) as f64 * args.step;
            inst.set_real(&[lz], &[-profile.gz(t0)])
                .map_err(fail("load_factor.z"))?;
            inst.do_step(t0, args.step, true)
                .map_err(|e| format!("fmi2DoStep at t = {t0} s: {e}"))?;
            bar.inc(1);
        }
        inst.get_real(&input_vrs, &mut u)
            .map_err(fail("fmi2GetReal (inputs)"))?;
        inst.get_real(&output_vrs, &mut y)
            .map_err(fail("fmi2GetReal"))?;
        inst.get_boolean(&[held_vr], &mut held)
            .map_err(fail("fmi2GetBoolean"))?;
        let gz = profile.gz(t);
        row[0] = t;
        row[1] = gz;
        row[2..2 + u.len()].copy_from_slice(&u);
        row[2 + u.len()..2 + u.len() + y.len()].copy_from_slice(&y);
        row[header.len() - 1] = f64::from(held[0]);
        if k % plan.rows_every == 0 {
            for (p, &c) in picked.iter_mut().zip(&plan.columns) {
                *p = row[c];
            }
            if let Some(log) = csv_log.as_mut() {
                log.row(&picked).map_err(|e| e.to_string())?;
            }
            if let Some(log) = parquet_log.as_mut() {
                log.row(&picked)?;
            }
        }
        s.push(t, gz, &y, held[0] != 0);
    }
    bar.finish();
    if let Some(log) = csv_log.as_mut() {
        log.flush().map_err(|e| e.to_string())?;
    }
    if let Some(log) = parquet_log {
        log.finish()?;
    }
    FmiInstance::terminate(&mut inst).map_err(fail("terminate"))?;
    Ok(s)
}

/// Prefixes an importer error with the call that failed.
fn fail<E: std::fmt::Display>(what: &'static str) -> impl FnOnce(E) -> String {
    move |e| format!("{what}: {e}")
}
