//! Strength and EMG validation of the packaged neck (docs/validation.md):
//!
//! 1. the maximal isometric head-on-T1 moments in six directions ([`aviator_neck::strength`]),
//!    per level, against Vasavada et al. 2001 and Fice et al. 2014 (`strength.csv`, and the
//!    muscle activations at each maximum in `strength_activations.csv`);
//! 2. the muscle activations at +1 … +7 Gz, fatigue off, in the look-ahead and check-6 presets,
//!    grouped by muscle, against in-flight EMG (`emg.csv`);
//! 3. the mass above C7–T1 against de Leva 1996, and the C7–T1 compression at 7.5 G with the
//!    model's masses and with de Leva's (`masses.csv`).
//!
//! `cargo run --release --example neck_strength -- [--out out/strength] [--pose pitch2=0.2]
//! [--preset check-6] [--lever-arm 0.32]
//! [--gz 1,3,4,5,7] [--settle 0.5] [--skip-emg]`

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use aviator_neck::fatigue::{FatigueModelKind, FatigueSettings};
use aviator_neck::model::Model;
use aviator_neck::model::anthropometry::REFERENCE_BODY_MASS;
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::{self, HELMET_BODY, SKULL_BODY};
use aviator_neck::model::pilot::{PosturePreset, PostureTarget};
use aviator_neck::sim::{Inputs, Parameters, Simulator};
use aviator_neck::strength::{Direction, Level, Loading, OffAxis, StrengthError, StrengthProblem};
use clap::Parser;
use nalgebra::DVector;

#[derive(Debug, Parser)]
#[command(about = "Maximal isometric neck moments, activations under +Gz, and segment masses")]
struct Args {
    /// Output folder.
    #[arg(long, default_value = "out/strength")]
    out: PathBuf,
    /// Pose of the strength computation, NAME=VALUE in rad (independent coordinates; repeatable;
    /// default neutral).
    #[arg(long = "pose", value_parser = parse_pose)]
    pose: Vec<(String, f64)>,
    /// Pose of the strength computation from a posture preset's head angles (look-ahead or
    /// check-6; the neck's 6 independent coordinates as the simulator sets them; the torso is
    /// fixed here); `--pose` values override it.
    #[arg(long)]
    preset: Option<String>,
    /// Lever arm of the force loading: height of the head pad above the C7–T1 joint centre (m).
    #[arg(long, default_value_t = 0.32)]
    lever_arm: f64,
    /// +Gz levels of the EMG comparison, comma-separated (g).
    #[arg(long, default_value = "1,3,4,5,7", value_delimiter = ',')]
    gz: Vec<f64>,
    /// Time the neck settles at each level before the activations are read (s).
    #[arg(long, default_value_t = 0.5)]
    settle: f64,
    /// +Gz of the C7–T1 compression comparison of the mass section (g).
    #[arg(long, default_value_t = 7.5)]
    compression_gz: f64,
    /// Skip the simulations (EMG and compression); strength and masses only.
    #[arg(long)]
    skip_emg: bool,
    /// Neck model (default: the HYOID 1.2 neck in data/).
    #[arg(long)]
    model: Option<PathBuf>,
}

fn parse_pose(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("'{s}': expected NAME=VALUE"))?;
    let v: f64 = value
        .parse()
        .map_err(|_| format!("'{s}': {value} is not a number"))?;
    Ok((name.to_string(), v))
}

fn main() {
    let args = Args::parse();
    if let Err(e) = run(&args) {
        eprintln!("neck_strength: {e}");
        std::process::exit(1);
    }
}

fn run(args: &Args) -> Result<(), String> {
    let path = args
        .model
        .clone()
        .unwrap_or_else(|| PackagedModel::HyoidNeck.osim());
    let neck = read_osim_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    strength(&neck, args)?;
    masses(&neck, args)?;
    if !args.skip_emg {
        emg(&neck, args)?;
    }
    Ok(())
}

fn create(dir: &Path, name: &str) -> Result<File, String> {
    let p = dir.join(name);
    File::create(&p).map_err(|e| format!("{}: {e}", p.display()))
}

fn io(e: std::io::Error) -> String {
    e.to_string()
}

// ---- 1. Strength ----

fn strength(neck: &Model, args: &Args) -> Result<(), String> {
    if !(args.lever_arm > 0.0 && args.lever_arm <= 1.0) {
        return Err(format!(
            "--lever-arm = {} is outside (0, 1] m",
            args.lever_arm
        ));
    }
    let mut given = match args.preset.as_deref() {
        None => Vec::new(),
        Some(name) => {
            let preset = match name {
                "look-ahead" => PosturePreset::LookAhead,
                "check-6" => PosturePreset::Check6,
                _ => return Err(format!("--preset {name}: expected look-ahead or check-6")),
            };
            let q = pilot::coordinate_targets(neck, &pilot::posture_targets(preset))
                .map_err(|e| e.to_string())?;
            [
                pilot::HEAD_PITCH_COORDINATES,
                pilot::HEAD_ROLL_COORDINATES,
                pilot::HEAD_YAW_COORDINATES,
            ]
            .concat()
            .into_iter()
            .filter_map(|c| neck.coordinate_index(c).map(|i| (c.to_string(), q[i])))
            .collect()
        }
    };
    given.retain(|(n, _)| !args.pose.iter().any(|(m, _)| m == n));
    given.extend(args.pose.iter().cloned());
    let problem = StrengthProblem::new(neck, &given).map_err(|e| e.to_string())?;
    let pose = if given.is_empty() {
        "neutral".to_string()
    } else {
        given
            .iter()
            .map(|(n, v)| format!("{n}={v:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let force = Loading::Force {
        lever_arm: args.lever_arm,
    };
    println!("== 1. Maximal isometric moments of the head on T1, fresh, pose {pose} ==");
    println!(
        "LP: max d·M s.t. R·F + tau_passive = G·load, F_min <= F <= F_max, no gravity; the skull \
         origin is {:.3} m above and {:.3} m anterior of the C7-T1 centre, so the force loading's \
         point is {:.3} m above the skull origin",
        problem.skull_origin.y,
        problem.skull_origin.x,
        args.lever_arm - problem.skull_origin.y
    );
    let mut csv = create(&args.out, "strength.csv")?;
    writeln!(
        csv,
        "direction,loading,off_axis,level,moment_Nm,head_mx_Nm,head_my_Nm,head_mz_Nm,\
         head_force_N,residual_Nm,muscles_at_fmax,vasavada2001_mean_Nm,vasavada2001_sd_Nm,\
         fice2014_mean_Nm,fice2014_sd_Nm,ratio_vasavada,ratio_fice"
    )
    .map_err(io)?;
    let mut table = Vec::new();
    let mut activations = Vec::new();
    let nm = problem.muscles.len();
    for d in Direction::ALL {
        let p = d.published();
        let mut row = Vec::new();
        for loading in [Loading::Moment, force] {
            for off in [OffAxis::Zero, OffAxis::Free] {
                for level in Level::ALL {
                    let s = match problem.solve(d, off, level, loading) {
                        Ok(s) => s,
                        Err(StrengthError::Infeasible { .. }) => {
                            writeln!(
                                csv,
                                "{},{},{},{},infeasible,,,,,,,{},{},{},{},,",
                                d.name(),
                                loading.name(),
                                off.name(),
                                level.name(),
                                p.vasavada_mean,
                                p.vasavada_sd,
                                p.fice_mean,
                                p.fice_sd
                            )
                            .map_err(io)?;
                            if off == OffAxis::Zero && level == Level::HeadOnT1 {
                                activations.push((loading, DVector::from_element(nm, f64::NAN)));
                            }
                            if off == OffAxis::Zero || level == Level::HeadOnT1 {
                                row.push(f64::NAN);
                            }
                            continue;
                        }
                        Err(e) => return Err(e.to_string()),
                    };
                    let at_max = (0..s.force.len())
                        .filter(|&m| problem.f_max[m] - s.force[m] <= 1e-6 * problem.f0[m])
                        .count();
                    writeln!(
                        csv,
                        "{},{},{},{},{:.4},{:.4},{:.4},{:.4},{:.3},{:.2e},{},{},{},{},{},{:.3},{:.3}",
                        d.name(),
                        loading.name(),
                        off.name(),
                        level.name(),
                        s.moment,
                        s.head_moment.x,
                        s.head_moment.y,
                        s.head_moment.z,
                        s.head_force.norm(),
                        s.residual,
                        at_max,
                        p.vasavada_mean,
                        p.vasavada_sd,
                        p.fice_mean,
                        p.fice_sd,
                        s.moment / p.vasavada_mean,
                        s.moment / p.fice_mean
                    )
                    .map_err(io)?;
                    if off == OffAxis::Zero && level == Level::HeadOnT1 {
                        activations.push((loading, s.activation.clone()));
                    }
                    if off == OffAxis::Zero || level == Level::HeadOnT1 {
                        row.push(s.moment);
                    }
                }
            }
        }
        table.push((d, row));
    }
    let mut act = create(&args.out, "strength_activations.csv")?;
    write!(act, "muscle").map_err(io)?;
    for (loading, _) in activations.iter().take(2) {
        for d in Direction::ALL {
            write!(act, ",{}_{}", d.name(), loading.name()).map_err(io)?;
        }
    }
    writeln!(act).map_err(io)?;
    for (m, name) in problem.muscles.iter().enumerate() {
        write!(act, "{name}").map_err(io)?;
        for k in [0, 1] {
            for (_, a) in activations.iter().skip(k).step_by(2) {
                write!(act, ",{:.4}", a[m]).map_err(io)?;
            }
        }
        writeln!(act).map_err(io)?;
    }
    // Row layout: moment (head/T1, skull-C2, C2-T1, free), force (the same).
    println!(
        "{:<22} | {:^31} | {:^31} | {:^17} | {:^11}",
        "",
        "pure moment (N.m)",
        format!("force at {} m above C7-T1 (N.m)", args.lever_arm),
        "published (N.m)",
        "model/Vas."
    );
    println!(
        "{:<22} | {:>7}{:>8}{:>8}{:>8} | {:>7}{:>8}{:>8}{:>8} | {:>8} {:>8} | {:>5} {:>5}",
        "direction",
        "head",
        "skl-C2",
        "C2-T1",
        "free",
        "head",
        "skl-C2",
        "C2-T1",
        "free",
        "Vasavada",
        "Fice",
        "mom.",
        "force"
    );
    for (d, r) in &table {
        let p = d.published();
        println!(
            "{:<22} | {:>7.1}{:>8.1}{:>8.1}{:>8.1} | {:>7.1}{:>8.1}{:>8.1}{:>8.1} | {:>4.0} ± {:<2.0} {:>4.0} ± {:<2.0} | {:>5.2} {:>5.2}",
            d.name(),
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
            r[6],
            r[7],
            p.vasavada_mean,
            p.vasavada_sd,
            p.fice_mean,
            p.fice_sd,
            r[0] / p.vasavada_mean,
            r[4] / p.vasavada_mean
        );
    }
    println!(
        "head: both groups in series, off-axis moments zero; skl-C2, C2-T1: that group's rows \
         only (the other braced); free: head with the off-axis moments free. Axial rotation is a \
         couple under both loadings. NaN: infeasible, the muscles cannot balance the pose's \
         passive moments with such a load (a negative value: not even with none)."
    );
    let get = |d: Direction, k: usize| table.iter().find(|(x, _)| *x == d).map(|(_, r)| r[k]);
    let mut worst: f64 = 0.0;
    for d in Direction::ALL {
        for k in 0..8 {
            if let (Some(a), Some(b)) = (get(d, k), get(d.mirror(), k)) {
                worst = worst.max((a - b).abs() / a.abs().max(1e-12));
            }
        }
    }
    println!("largest left/right difference: {worst:.2e} (relative; a check in a symmetric pose)");
    // The file's left/right pairs (X, X_L): pitch moment arms equal, roll and yaw opposite.
    let mut pair = (0.0_f64, String::new());
    for (m, name) in problem.muscles.iter().enumerate() {
        let Some(k) = name
            .strip_suffix("_L")
            .and_then(|b| problem.muscles.iter().position(|n| n == b))
        else {
            continue;
        };
        for (r, c) in problem.coordinates.iter().enumerate() {
            let s = if c.starts_with("pitch") { 1.0 } else { -1.0 };
            let diff = (problem.moment_arms[(r, k)] - s * problem.moment_arms[(r, m)]).abs();
            if diff > pair.0 {
                pair = (diff, format!("{} / {name} about {c}", problem.muscles[k]));
            }
        }
    }
    println!(
        "largest left/right moment-arm difference of a muscle pair: {:.2} mm ({})",
        1e3 * pair.0,
        pair.1
    );
    let ratio = |k: usize| {
        get(Direction::Extension, k).unwrap_or(f64::NAN)
            / get(Direction::Flexion, k).unwrap_or(f64::NAN)
    };
    println!(
        "extension/flexion: model {:.2} (moment), {:.2} (force); Vasavada 2001 {:.2}, Fice 2014 {:.2}",
        ratio(0),
        ratio(4),
        Direction::Extension.published().vasavada_mean
            / Direction::Flexion.published().vasavada_mean,
        Direction::Extension.published().fice_mean / Direction::Flexion.published().fice_mean
    );
    // Which muscles carry each maximum (the five largest active forces).
    for (loading, a) in &activations {
        let d = Direction::ALL[activations
            .iter()
            .position(|(l, x)| l == loading && std::ptr::eq(x, a))
            .unwrap_or(0)
            / 2];
        let mut idx: Vec<usize> = (0..a.len()).collect();
        idx.sort_by(|&i, &j| {
            let (fi, fj) = (a[i] * problem.active_max[i], a[j] * problem.active_max[j]);
            fj.total_cmp(&fi)
        });
        let top: Vec<String> = idx
            .iter()
            .take(5)
            .map(|&m| {
                format!(
                    "{} {:.0} N",
                    problem.muscles[m],
                    a[m] * problem.active_max[m]
                )
            })
            .collect();
        println!(
            "  {:<22} {:<16} largest active forces: {}",
            d.name(),
            loading.name(),
            top.join(", ")
        );
    }
    println!(
        "wrote {}, {}",
        args.out.join("strength.csv").display(),
        args.out.join("strength_activations.csv").display()
    );
    Ok(())
}

// ---- 2. Activations under +Gz ----

/// Muscle groups of the EMG comparison: name and the name prefixes of its muscles (both sides).
const GROUPS: [(&str, &[&str]); 9] = [
    (
        "extensors (semispinalis, splenius, longissimus, iliocostalis)",
        &["semi_", "splen_", "longissi_", "iliocost_"],
    ),
    ("trapezius", &["trap_"]),
    ("levator scapulae", &["levator_"]),
    ("suboccipitals", &["rectcap_", "obl_cap_"]),
    ("sternocleidomastoid", &["stern_mast", "cleid_"]),
    ("scalenes", &["scalenus_"]),
    ("longus capitis/colli", &["long_cap", "long_col"]),
    (
        "hyoids",
        &[
            "digastric",
            "Geniohyoid",
            "Mylohyoid",
            "Stylohyoid",
            "Sterno_hyoid",
            "SternoThyroid",
            "Omo_hyoid",
        ],
    ),
    ("all 72", &[""]),
];

/// What [`settled`] returns.
struct Settled {
    /// Activation of each muscle at the end (1).
    activation: Vec<f64>,
    /// Largest change of an activation over the last 0.1 s (1).
    drift: f64,
    /// C7–T1 compression (N).
    compression: f64,
    /// Whether the muscles alone hold the posture.
    held: bool,
    /// Largest unmet (reserve) torque and its coordinate (N·m).
    unmet: (f64, String),
}

/// Activations after `settle` s (s) at +`gz` (g) from rest in the posture `posture` (with
/// [`PosturePreset::Custom`] the targets `custom`), fatigue off, other parameters default.
fn settled(
    neck: &Model,
    posture: PosturePreset,
    custom: PostureTarget,
    gz: f64,
    settle: f64,
) -> Result<Settled, String> {
    let params = Parameters {
        posture,
        fatigue: FatigueSettings {
            model: FatigueModelKind::None,
            ..FatigueSettings::default()
        },
        ..Parameters::default()
    };
    let mut sim = Simulator::new(neck.clone(), params, 0.0).map_err(|e| e.to_string())?;
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -gz;
    inputs.posture = custom;
    sim.set_inputs(inputs).map_err(|e| e.to_string())?;
    let last = settle.min(0.1);
    sim.advance(settle - last).map_err(|e| e.to_string())?;
    let before = sim.outputs().muscle_activation().to_vec();
    sim.advance(last).map_err(|e| e.to_string())?;
    let o = sim.outputs();
    let drift = o
        .muscle_activation()
        .iter()
        .zip(&before)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let (k, u) = o
        .unmet_torque()
        .iter()
        .enumerate()
        .fold((0, 0.0_f64), |(k, u), (i, &v)| {
            if v.abs() > u.abs() { (i, v) } else { (k, u) }
        });
    Ok(Settled {
        activation: o.muscle_activation().to_vec(),
        drift,
        compression: o.level_reaction_force(7).y,
        held: o.posture_held(),
        unmet: (u, sim.controlled_coordinates()[k].clone()),
    })
}

fn group_members(neck: &Model, prefixes: &[&str]) -> Vec<usize> {
    neck.muscles
        .iter()
        .enumerate()
        .filter(|(_, m)| prefixes.iter().any(|p| m.name.starts_with(p)))
        .map(|(i, _)| i)
        .collect()
}

fn emg(neck: &Model, args: &Args) -> Result<(), String> {
    if !(args.settle > 0.0 && args.settle <= 60.0) {
        return Err(format!("--settle = {} is outside (0, 60] s", args.settle));
    }
    println!();
    println!(
        "== 2. Activations (F/F_max of each muscle, fresh) after {} s at +Gz, fatigue off ==",
        args.settle
    );
    let mut csv = create(&args.out, "emg.csv")?;
    writeln!(
        csv,
        "posture,gz_g,group,n_muscles,mean_activation,max_activation,c7t1_compression_N,posture_held,\
         largest_unmet_torque_Nm,unmet_coordinate,activation_drift_last_0.1s"
    )
    .map_err(io)?;
    let groups: Vec<(&str, Vec<usize>)> = GROUPS
        .iter()
        .map(|(name, p)| (*name, group_members(neck, p)))
        .collect();
    for (label, preset) in [
        ("look-ahead", PosturePreset::LookAhead),
        ("check-6", PosturePreset::Check6),
    ] {
        let mut rows = Vec::new();
        for &gz in &args.gz {
            let r = settled(neck, preset, PostureTarget::default(), gz, args.settle)?;
            let mut cells = Vec::new();
            for (name, members) in &groups {
                let a = &r.activation;
                let mean = members.iter().map(|&m| a[m]).sum::<f64>() / members.len() as f64;
                let max = members.iter().map(|&m| a[m]).fold(0.0, f64::max);
                writeln!(
                    csv,
                    "{label},{gz},\"{name}\",{},{mean:.4},{max:.4},{:.1},{},{:.3},{},{:.2e}",
                    members.len(),
                    r.compression,
                    r.held,
                    r.unmet.0,
                    r.unmet.1,
                    r.drift
                )
                .map_err(io)?;
                cells.push((mean, max));
            }
            rows.push((gz, cells, r));
        }
        println!("{label}: mean (max) activation per group, % of F_max");
        print!("{:<66}", "group [muscles]");
        for (gz, ..) in &rows {
            print!(" {:>13}", format!("+{gz} Gz"));
        }
        println!();
        for (k, (name, members)) in groups.iter().enumerate() {
            print!("{:<66}", format!("{name} [{}]", members.len()));
            for (_, cells, _) in &rows {
                let (mean, max) = cells[k];
                print!(
                    " {:>13}",
                    format!("{:.1} ({:.0})", 100.0 * mean, 100.0 * max)
                );
            }
            println!();
        }
        print!("{:<66}", "C7-T1 compression (N)");
        for (_, _, r) in &rows {
            print!(" {:>13.0}", r.compression);
        }
        println!();
        print!(
            "{:<66}",
            "posture held by the muscles; largest unmet torque (N.m)"
        );
        for (_, _, r) in &rows {
            let held = if r.held { "yes" } else { "no" };
            print!(" {:>13}", format!("{held} {:.2}", r.unmet.0.abs()));
        }
        println!();
        let drift = rows.iter().map(|(_, _, r)| r.drift).fold(0.0, f64::max);
        println!("largest activation change over the last 0.1 s: {drift:.1e}");
        if let Some((_, _, r)) = rows.iter().find(|(_, _, r)| !r.held) {
            println!("  unmet torque is on {}", r.unmet.1);
        }
    }
    println!(
        "published (% MVC): Hamalainen 1993 cervical erector spinae 9.5/8.8 at +4 Gz, 20.2/17.1 at \
         +7 Gz (heavier/lighter helmet); Netto & Burnett 2006 check-6 +5 Gz mean of all muscles \
         51; Netto et al. 2007 +3 Gz 9-40, +5 Gz 16-53 (by muscle)."
    );
    println!("wrote {}", args.out.join("emg.csv").display());
    Ok(())
}

// ---- 3. Masses above C7–T1 ----

/// Head-and-neck mass as a fraction of body mass, males (de Leva 1996, Table 4: the "head"
/// segment, vertex to cervicale, which contains the neck) (1).
const DE_LEVA_HEAD_NECK_FRACTION: f64 = 0.0694;

fn masses(neck: &Model, args: &Args) -> Result<(), String> {
    let params = Parameters::default();
    let pilot = pilot::assemble_pilot(neck, &params.pilot()).map_err(|e| e.to_string())?;
    println!();
    println!("== 3. Mass above C7-T1 (assembled pilot) ==");
    let mut csv = create(&args.out, "masses.csv")?;
    writeln!(csv, "item,mass_kg").map_err(io)?;
    let mass = |name: &str| {
        pilot
            .bodies
            .iter()
            .find(|b| b.name == name)
            .map(|b| b.mass)
            .unwrap_or(0.0)
    };
    let skull = mass(SKULL_BODY) + mass("jaw");
    let cervical: f64 = pilot
        .bodies
        .iter()
        .filter(|b| b.name.starts_with("cerv"))
        .map(|b| b.mass)
        .sum();
    let helmet = mass(HELMET_BODY);
    let de_leva = DE_LEVA_HEAD_NECK_FRACTION * REFERENCE_BODY_MASS;
    for (item, m) in [
        ("skull_and_jaw", skull),
        ("cervical_vertebrae_C1_C7", cervical),
        ("head_and_neck_model", skull + cervical),
        ("helmet", helmet),
        ("above_C7_T1_with_helmet", skull + cervical + helmet),
        ("de_leva_1996_head_and_neck", de_leva),
    ] {
        writeln!(csv, "{item},{m:.4}").map_err(io)?;
        println!("{item:<30} {m:>7.3} kg");
    }
    println!(
        "de Leva 1996: 6.94 % of {REFERENCE_BODY_MASS} kg (REFERENCE_BODY_MASS); model head+neck / \
         de Leva = {:.2}",
        (skull + cervical) / de_leva
    );
    if args.skip_emg {
        return Ok(());
    }
    // The same pilot with de Leva's head-and-neck mass: the skull kept, the vertebrae scaled so
    // that skull + vertebrae = de Leva (their inertias follow their masses in the assembly).
    let scale = ((de_leva - skull) / cervical).max(0.0);
    let mut light = neck.clone();
    for b in light
        .bodies
        .iter_mut()
        .filter(|b| b.name.starts_with("cerv"))
    {
        b.mass *= scale;
    }
    let g = args.compression_gz;
    let model_run = settled(
        neck,
        PosturePreset::LookAhead,
        PostureTarget::default(),
        g,
        args.settle,
    )?;
    let light_run = settled(
        &light,
        PosturePreset::LookAhead,
        PostureTarget::default(),
        g,
        args.settle,
    )?;
    let (c_model, held_model) = (model_run.compression, model_run.held);
    let (c_light, held_light) = (light_run.compression, light_run.held);
    let weight = |m: f64| m * g * aviator_neck::sim::STANDARD_GRAVITY;
    println!(
        "look-ahead, +{g} Gz, fatigue off, after {} s: C7-T1 compression {c_model:.0} N with the \
         model's masses (held {held_model}), {c_light:.0} N with de Leva's (vertebrae x{scale:.3}, \
         held {held_light}); weight above C7-T1 x {g} G: {:.0} N vs {:.0} N",
        args.settle,
        weight(skull + cervical + helmet),
        weight(de_leva + helmet)
    );
    writeln!(csv, "c7t1_compression_model_masses_N,{c_model:.1}").map_err(io)?;
    writeln!(csv, "c7t1_compression_de_leva_masses_N,{c_light:.1}").map_err(io)?;
    println!("wrote {}", args.out.join("masses.csv").display());
    Ok(())
}
