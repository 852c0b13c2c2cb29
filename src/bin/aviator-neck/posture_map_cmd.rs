//! `aviator-neck posture-map`: the largest +Gz load factor at which a fresh neck holds each
//! posture of a grid of head yaw × head extension × torso yaw, as CSV and PNG heat maps.
//!
//! Each posture is a *static* hold: the simulator's state is set to the posture target with zero
//! speed, so the PD law asks for no acceleration and the load sharing only has to balance gravity
//! (the load factor), the bushings and the muscles' passive forces. The posture counts as held at
//! a load factor when `Outputs::posture_held` is true there (every unmet torque within 5 % of its
//! requirement plus 0.05 N·m). The largest such load factor is found by bisection between
//! `--g-min` and `--g-max`, assuming that a posture held at some G is held at every smaller G
//! down to `--g-min` (checked at the two ends only). Fatigue is off.

use std::path::PathBuf;

use aviator_neck::dynamics::{Coupling, CouplingMode};
use aviator_neck::fatigue::FatigueModelKind;
use aviator_neck::model::osim::read_osim_file;
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::model::pilot::{
    HEAD_PITCH_COORDINATES, HEAD_YAW_COORDINATES, coordinate_targets,
};
use aviator_neck::model::pilot::{PosturePreset, PostureTarget};
use aviator_neck::sim::{
    Inputs, LOAD_FACTOR_LIMIT_G, Parameters, Simulator, State, SuprahyoidMode,
};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::prelude::*;

/// What the suprahyoid muscles contribute (the `muscles.suprahyoid` FMU parameter).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Suprahyoid {
    /// As in the model file (default of the FMU)
    AsInModel,
    /// Active force only, passive force zero
    NoPassiveForce,
    /// Left out of the load sharing
    Excluded,
}

/// Options of `aviator-neck posture-map` (the command's description is in `main.rs`).
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct PostureMapArgs {
    /// Model file (.osim) [default: the HYOID 1.2 neck in the data/ folder of the source tree
    /// this program was built from]
    #[arg(long, value_name = "OSIM")]
    pub model: Option<PathBuf>,
    /// Head yaw relative to the trunk, in degrees, left turn positive: FROM:TO:STEP or a
    /// comma-separated list; within the model's axial-rotation range (±65°)
    #[arg(
        long,
        value_name = "DEG",
        allow_hyphen_values = true,
        default_value = "0:60:10"
    )]
    pub head_yaw: String,
    /// Head extension relative to the trunk, in degrees (extension positive, flexion negative):
    /// FROM:TO:STEP or a list; within the model's pitch range (−49° … +72°)
    #[arg(
        long,
        value_name = "DEG",
        allow_hyphen_values = true,
        default_value = "0:40:10"
    )]
    pub head_extension: String,
    /// Torso yaw relative to the seat, in degrees, left turn positive: FROM:TO:STEP or a list;
    /// within ±180°
    #[arg(
        long,
        value_name = "DEG",
        allow_hyphen_values = true,
        default_value = "0,45"
    )]
    pub torso_yaw: String,
    /// Head roll relative to the trunk, right ear down positive, in degrees (fixed for the map)
    #[arg(long, value_name = "DEG", default_value_t = 0.0)]
    pub head_roll: f64,
    /// Torso pitch relative to the seat, forward lean positive, in degrees (fixed for the map)
    #[arg(long, value_name = "DEG", default_value_t = 0.0)]
    pub torso_pitch: f64,
    /// Torso roll relative to the seat, right shoulder down positive, in degrees (fixed)
    #[arg(long, value_name = "DEG", default_value_t = 0.0)]
    pub torso_roll: f64,
    /// Lowest load factor tried, in g (+Gz, head to seat); at least 0
    #[arg(long, value_name = "G", default_value_t = 1.0)]
    pub g_min: f64,
    /// Highest load factor tried, in g; at most 15
    #[arg(long, value_name = "G", default_value_t = 12.0)]
    pub g_max: f64,
    /// Bisection stops when the bracket is narrower than this, in g
    #[arg(long, value_name = "G", default_value_t = 0.05)]
    pub g_tolerance: f64,
    /// What the 14 suprahyoid muscles contribute (HYOID 1.2 fixes their hyoid ends to C1 and C3,
    /// so axial rotation stretches them; docs/postures.md)
    #[arg(long, value_enum, default_value_t = Suprahyoid::AsInModel)]
    pub suprahyoid: Suprahyoid,
    /// Output folder: posture_map.csv and one heat map PNG per torso yaw
    #[arg(long, value_name = "DIR", default_value = "out/posture-map")]
    pub out: PathBuf,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// One grid axis from `FROM:TO:STEP` or `a,b,c` (degrees), checked against [lo, hi].
fn grid(text: &str, option: &str, lo: f64, hi: f64) -> Result<Vec<f64>, String> {
    let bad = |why: String| format!("{option} \"{text}\": {why}");
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(format!("\"{s}\" is not a number")))
    };
    let values: Vec<f64> = if text.contains(':') {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("a range is FROM:TO:STEP (degrees)".into()));
        }
        let (from, to, step) = (number(parts[0])?, number(parts[1])?, number(parts[2])?);
        if step <= 0.0 {
            return Err(bad(format!("STEP {step} must be positive")));
        }
        if to < from {
            return Err(bad(format!("TO {to} is below FROM {from}")));
        }
        let n = ((to - from) / step + 1e-9).floor() as usize + 1;
        if n > 10_000 {
            return Err(bad(format!("{n} values; at most 10000")));
        }
        (0..n).map(|k| from + k as f64 * step).collect()
    } else {
        text.split(',').map(number).collect::<Result<_, _>>()?
    };
    if values.is_empty() {
        return Err(bad("no values".into()));
    }
    for &v in &values {
        if v < lo - 1e-9 || v > hi + 1e-9 {
            return Err(bad(format!(
                "{v}° is outside the allowed range [{lo:.1}, {hi:.1}]°"
            )));
        }
    }
    Ok(values)
}

fn check(option: &str, v: f64, lo: f64, hi: f64, unit: &str) -> Result<(), String> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(format!(
            "{option} = {v} is outside the allowed range [{lo}, {hi}] {unit}"
        ))
    }
}

/// One evaluated posture.
struct Row {
    head_yaw: f64,
    head_extension: f64,
    torso_yaw: f64,
    /// Largest load factor held (g); NaN when not held at `--g-min`.
    max_g: f64,
    /// Whether it is still held at `--g-max`.
    held_at_max: bool,
    /// The coordinate with the largest unmet torque just above `max_g`.
    limiting: String,
    /// C7–T1 reaction moment about z (extension positive) at 1 G (N·m).
    c7_t1_reaction_moment_1g: f64,
    /// C7–T1 net intersegmental moment about z at 1 G (the moment that holds the weight above
    /// it; extension positive, N·m).
    c7_t1_net_moment_1g: f64,
}

/// A simulator for static holds of custom postures.
struct Holder {
    sim: Simulator,
    coupling: Coupling,
    state: State,
    inputs: Inputs,
    full: Vec<f64>,
}

impl Holder {
    fn new(path: &std::path::Path, suprahyoid: SuprahyoidMode) -> Result<Self, String> {
        let neck = read_osim_file(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut params = Parameters {
            posture: PosturePreset::Custom,
            suprahyoid,
            ..Parameters::default()
        };
        params.fatigue.model = FatigueModelKind::None;
        let sim = Simulator::new(neck, params, 0.0).map_err(|e| e.to_string())?;
        let coupling =
            Coupling::new(sim.model(), CouplingMode::Coupled).map_err(|e| e.to_string())?;
        let state = sim.state().clone();
        let full = vec![0.0; sim.model().coordinates.len()];
        Ok(Holder {
            full,
            sim,
            coupling,
            state,
            inputs: Inputs::default(),
        })
    }

    /// Puts the neck at rest at `target`.
    fn set_posture(&mut self, target: PostureTarget) -> Result<(), String> {
        self.full = coordinate_targets(self.sim.model(), &target).map_err(|e| e.to_string())?;
        self.coupling
            .reduced_from_full(&self.full, &mut self.state.q)
            .map_err(|e| e.to_string())?;
        self.state.qd.fill(0.0);
        self.inputs.posture = target;
        Ok(())
    }

    /// Evaluates the static hold at `g`: (held, limiting coordinate, C7–T1 joint reaction moment
    /// about z, C7–T1 net intersegmental moment about z; N·m, extension positive).
    fn hold(&mut self, g: f64) -> Result<(bool, String, f64, f64), String> {
        self.inputs.load_factor.z = -g;
        self.sim
            .set_inputs(self.inputs)
            .map_err(|e| e.to_string())?;
        self.sim.set_state(&self.state).map_err(|e| e.to_string())?;
        let out = self.sim.outputs();
        let (mut worst, mut which) = (0.0f64, String::new());
        for (u, name) in out
            .unmet_torque()
            .iter()
            .zip(self.sim.controlled_coordinates())
        {
            if u.abs() > worst {
                worst = u.abs();
                which = name.clone();
            }
        }
        Ok((
            out.posture_held(),
            which,
            out.level_reaction_moment(7).z,
            out.level_net_moment(7).z,
        ))
    }
}

/// Runs `aviator-neck posture-map`.
pub fn run(a: &PostureMapArgs) -> Result<(), String> {
    check("--g-min", a.g_min, 0.0, LOAD_FACTOR_LIMIT_G, "g")?;
    check("--g-max", a.g_max, 0.0, LOAD_FACTOR_LIMIT_G, "g")?;
    if a.g_max <= a.g_min {
        return Err(format!(
            "--g-max = {} must be above --g-min = {}",
            a.g_max, a.g_min
        ));
    }
    check("--g-tolerance", a.g_tolerance, 1e-4, 10.0, "g")?;
    check("--head-roll", a.head_roll, -180.0, 180.0, "degrees")?;
    check("--torso-pitch", a.torso_pitch, -180.0, 180.0, "degrees")?;
    check("--torso-roll", a.torso_roll, -180.0, 180.0, "degrees")?;
    let path = match &a.model {
        Some(p) => p.clone(),
        None => PackagedModel::HyoidNeck.existing_osim()?,
    };
    let suprahyoid = match a.suprahyoid {
        Suprahyoid::AsInModel => SuprahyoidMode::AsInModel,
        Suprahyoid::NoPassiveForce => SuprahyoidMode::NoPassiveForce,
        Suprahyoid::Excluded => SuprahyoidMode::Excluded,
    };
    let mut holder = Holder::new(&path, suprahyoid)?;
    // The head's range on T1: the independent groups' limits added.
    let range = |names: [&str; 2]| -> Result<(f64, f64), String> {
        let m = holder.sim.model();
        let mut lo = 0.0;
        let mut hi = 0.0;
        for n in names {
            let c = m
                .coordinate_index(n)
                .ok_or_else(|| format!("{}: no coordinate \"{n}\"", path.display()))?;
            lo += m.coordinates[c].range[0];
            hi += m.coordinates[c].range[1];
        }
        Ok((lo.to_degrees(), hi.to_degrees()))
    };
    let (yaw_lo, yaw_hi) = range(HEAD_YAW_COORDINATES)?;
    // Model pitch is extension positive.
    let (ext_lo, ext_hi) = range(HEAD_PITCH_COORDINATES)?;
    let head_yaw = grid(&a.head_yaw, "--head-yaw", yaw_lo, yaw_hi)?;
    let head_ext = grid(&a.head_extension, "--head-extension", ext_lo, ext_hi)?;
    let torso_yaw = grid(&a.torso_yaw, "--torso-yaw", -180.0, 180.0)?;
    std::fs::create_dir_all(&a.out).map_err(|e| format!("{}: {e}", a.out.display()))?;

    let n = head_yaw.len() * head_ext.len() * torso_yaw.len();
    let bar = if a.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(n as u64)
    };
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} postures, {elapsed} ({eta} left)")
            .map_err(|e| e.to_string())?,
    );
    let mut rows = Vec::with_capacity(n);
    for &ty in &torso_yaw {
        for &he in &head_ext {
            for &hy in &head_yaw {
                let target = PostureTarget {
                    head_pitch: -he.to_radians(),
                    head_roll: a.head_roll.to_radians(),
                    head_yaw: hy.to_radians(),
                    torso_pitch: a.torso_pitch.to_radians(),
                    torso_roll: a.torso_roll.to_radians(),
                    torso_yaw: ty.to_radians(),
                };
                holder.set_posture(target)?;
                let at = |g: f64, e: String| {
                    format!("head yaw {hy}°, extension {he}°, torso yaw {ty}°, {g} G: {e}")
                };
                let (_, _, moment_1g, required) = holder.hold(1.0).map_err(|e| at(1.0, e))?;
                let (held_lo, why_lo, ..) = holder.hold(a.g_min).map_err(|e| at(a.g_min, e))?;
                let (held_hi, why_hi, ..) = holder.hold(a.g_max).map_err(|e| at(a.g_max, e))?;
                let (max_g, limiting) = if !held_lo {
                    (f64::NAN, why_lo)
                } else if held_hi {
                    (a.g_max, String::new())
                } else {
                    let (mut lo, mut hi, mut why) = (a.g_min, a.g_max, why_hi);
                    while hi - lo > a.g_tolerance {
                        let mid = 0.5 * (lo + hi);
                        let (held, w, ..) = holder.hold(mid).map_err(|e| at(mid, e))?;
                        if held {
                            lo = mid;
                        } else {
                            hi = mid;
                            why = w;
                        }
                    }
                    (lo, why)
                };
                rows.push(Row {
                    head_yaw: hy,
                    head_extension: he,
                    torso_yaw: ty,
                    max_g,
                    held_at_max: held_hi,
                    limiting,
                    c7_t1_reaction_moment_1g: moment_1g,
                    c7_t1_net_moment_1g: required,
                });
                bar.inc(1);
            }
        }
    }
    bar.finish_and_clear();

    let csv_path = a.out.join("posture_map.csv");
    write_csv(&csv_path, &rows, a)?;
    let mut pngs = Vec::new();
    for &ty in &torso_yaw {
        let png = a.out.join(format!("max_g_torso_yaw_{ty}.png"));
        heat_map(&png, &rows, ty, &head_yaw, &head_ext, a)?;
        pngs.push(png);
    }
    println!("wrote {}", csv_path.display());
    for p in pngs {
        println!("wrote {}", p.display());
    }
    Ok(())
}

fn write_csv(path: &std::path::Path, rows: &[Row], a: &PostureMapArgs) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let mut w = csv::Writer::from_path(path).map_err(|e| err(&e))?;
    w.write_record([
        "head_yaw_deg",
        "head_extension_deg",
        "torso_yaw_deg",
        "head_roll_deg",
        "torso_pitch_deg",
        "torso_roll_deg",
        "max_g",
        "held_at_g_max",
        "limiting_coordinate",
        "c7_t1_reaction_moment_z_1g_Nm",
        "c7_t1_net_moment_z_1g_Nm",
    ])
    .map_err(|e| err(&e))?;
    for r in rows {
        w.write_record([
            r.head_yaw.to_string(),
            r.head_extension.to_string(),
            r.torso_yaw.to_string(),
            a.head_roll.to_string(),
            a.torso_pitch.to_string(),
            a.torso_roll.to_string(),
            if r.max_g.is_nan() {
                String::new()
            } else {
                format!("{:.3}", r.max_g)
            },
            r.held_at_max.to_string(),
            r.limiting.clone(),
            format!("{:.4}", r.c7_t1_reaction_moment_1g),
            format!("{:.4}", r.c7_t1_net_moment_1g),
        ])
        .map_err(|e| err(&e))?;
    }
    w.flush().map_err(|e| err(&e))
}

/// Colour of a load factor on a white (not held at `--g-min`) → red → yellow → green scale.
fn colour(g: f64, g_min: f64, g_max: f64) -> RGBColor {
    if g.is_nan() {
        return RGBColor(235, 235, 235);
    }
    let t = ((g - g_min) / (g_max - g_min)).clamp(0.0, 1.0);
    let mix = |a: f64, b: f64, s: f64| (a + (b - a) * s).round() as u8;
    if t < 0.5 {
        let s = t / 0.5;
        RGBColor(
            mix(200.0, 240.0, s),
            mix(30.0, 200.0, s),
            mix(30.0, 40.0, s),
        )
    } else {
        let s = (t - 0.5) / 0.5;
        RGBColor(
            mix(240.0, 30.0, s),
            mix(200.0, 150.0, s),
            mix(40.0, 60.0, s),
        )
    }
}

fn heat_map(
    path: &std::path::Path,
    rows: &[Row],
    torso_yaw: f64,
    head_yaw: &[f64],
    head_ext: &[f64],
    a: &PostureMapArgs,
) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("cannot draw {}: {e}", path.display());
    // Cell edges halfway between grid values.
    let edges = |v: &[f64]| -> Vec<f64> {
        if v.len() == 1 {
            return vec![v[0] - 0.5, v[0] + 0.5];
        }
        let mut e = vec![v[0] - 0.5 * (v[1] - v[0])];
        for w in v.windows(2) {
            e.push(0.5 * (w[0] + w[1]));
        }
        let k = v.len();
        e.push(v[k - 1] + 0.5 * (v[k - 1] - v[k - 2]));
        e
    };
    let mut xs = head_yaw.to_vec();
    let mut ys = head_ext.to_vec();
    xs.sort_by(f64::total_cmp);
    ys.sort_by(f64::total_cmp);
    let (ex, ey) = (edges(&xs), edges(&ys));
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (main, legend) = root.split_horizontally(860);
    let title = format!(
        "largest load factor held, fresh neck (torso yaw {torso_yaw}°, head roll {}°, torso \
         pitch {}°, roll {}°)",
        a.head_roll, a.torso_pitch, a.torso_roll
    );
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 17))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(ex[0]..ex[ex.len() - 1], ey[0]..ey[ey.len() - 1])
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("head yaw, left [deg]")
        .y_desc("head extension [deg]")
        .draw()
        .map_err(|e| fail(&e))?;
    let index = |v: &[f64], x: f64| v.iter().position(|&y| y == x);
    for r in rows.iter().filter(|r| r.torso_yaw == torso_yaw) {
        let (Some(i), Some(j)) = (index(&xs, r.head_yaw), index(&ys, r.head_extension)) else {
            continue;
        };
        let c = colour(r.max_g, a.g_min, a.g_max);
        chart
            .draw_series([Rectangle::new(
                [(ex[i], ey[j]), (ex[i + 1], ey[j + 1])],
                c.filled(),
            )])
            .map_err(|e| fail(&e))?;
        let label = if r.max_g.is_nan() {
            format!("<{}", a.g_min)
        } else if r.held_at_max {
            format!("≥{:.0}", a.g_max)
        } else {
            format!("{:.1}", r.max_g)
        };
        chart
            .draw_series([Text::new(
                label,
                (0.5 * (ex[i] + ex[i + 1]), 0.5 * (ey[j] + ey[j + 1])),
                ("sans-serif", 14).into_font().color(&BLACK),
            )])
            .map_err(|e| fail(&e))?;
    }
    // Colour scale.
    let mut scale = ChartBuilder::on(&legend)
        .margin_top(60)
        .margin_bottom(60)
        .margin_right(10)
        .y_label_area_size(50)
        .build_cartesian_2d(0.0..1.0, a.g_min..a.g_max)
        .map_err(|e| fail(&e))?;
    scale
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_desc("G held")
        .draw()
        .map_err(|e| fail(&e))?;
    let steps = 100;
    let dg = (a.g_max - a.g_min) / steps as f64;
    scale
        .draw_series((0..steps).map(|k| {
            let g = a.g_min + k as f64 * dg;
            Rectangle::new(
                [(0.0, g), (1.0, g + dg)],
                colour(g + 0.5 * dg, a.g_min, a.g_max).filled(),
            )
        }))
        .map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}
