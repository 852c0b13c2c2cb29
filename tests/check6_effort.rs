//! Why the check-6 preset needs 89.5 % effort at 1 G (docs/check6-effort.md): the required
//! generalized forces at the preset, split into gravity and helmet, bushings and the muscles'
//! passive forces; what the active muscles can add about each coordinate; and which coordinate
//! binds the min–max effort. `cargo test --release --test check6_effort -- --nocapture` prints
//! the tables the document quotes.

mod dynamics_models;

use aviator_neck::inspect::{Inspector, Report, Request};
use aviator_neck::load_sharing::{LoadSharing, Settings};
use aviator_neck::model::pilot::{
    PosturePreset, PostureTarget, coordinate_targets, is_suprahyoid, posture_targets,
};
use aviator_neck::sim::{Parameters, PilotModel};
use dynamics_models::hyoid_csv::osim_model as neck;

/// The six muscle-driven coordinates, in the order printed.
const NECK: [&str; 6] = ["pitch1", "roll1", "yaw1", "pitch2", "roll2", "yaw2"];

/// What the suprahyoid muscles contribute (as `muscles.suprahyoid`).
#[derive(Clone, Copy, PartialEq, Debug)]
enum Supra {
    AsInModel,
    NoPassiveForce,
    Excluded,
}

/// One muscle's data at the pose: moment arms on [`NECK`] (m), passive force and bounds (N).
struct MuscleAt {
    name: String,
    arm: [f64; 6],
    passive: f64,
    f_min: f64,
    f_max: f64,
    lt: f64,
    f0: f64,
    lopt: f64,
    lts: f64,
    cos_pen: f64,
    a_min: f64,
}

/// The check-6 (or any preset's) pose at `g` (+Gz), inspected on the assembled pilot.
fn inspect_preset(preset: PosturePreset, g: f64, head_yaw_scale: f64) -> (Report, Vec<MuscleAt>) {
    let mut target = posture_targets(preset);
    target.head_yaw *= head_yaw_scale;
    inspect_at(&target, g, None)
}

/// The pose of `target` at `g` (+Gz); with `yaw1_share`, the head yaw is split that way between
/// `yaw1` (skull–C2) and `yaw2` (C2–T1) instead of in proportion to their ranges.
fn inspect_at(target: &PostureTarget, g: f64, yaw1_share: Option<f64>) -> (Report, Vec<MuscleAt>) {
    let params = Parameters::default();
    let pilot = PilotModel::assemble(&neck(), &params).unwrap();
    let model = pilot.model().clone();
    let mut q = coordinate_targets(&model, target).unwrap();
    if let Some(share) = yaw1_share {
        let (i1, i2) = (
            model.coordinate_index("yaw1").unwrap(),
            model.coordinate_index("yaw2").unwrap(),
        );
        q[i1] = target.head_yaw * share;
        q[i2] = target.head_yaw * (1.0 - share);
    }
    let mut inspector = Inspector::new(model.clone()).unwrap();
    let pose = inspector
        .independent_names()
        .into_iter()
        .map(|n| {
            let i = model.coordinate_index(&n).unwrap();
            (n, q[i])
        })
        .collect();
    let request = Request {
        pose,
        gravity: aviator_neck::inspect::Gravity::LoadFactor(nalgebra::Vector3::new(0.0, 0.0, -g)),
        ..Request::default()
    };
    let report = inspector.inspect(&request).unwrap();
    let muscles = report
        .muscles
        .iter()
        .zip(&model.muscles)
        .map(|(m, mm)| MuscleAt {
            name: m.name.clone(),
            arm: NECK.map(|c| m.moment_arm[c]),
            passive: m.passive_force.unwrap(),
            f_min: m.f_min.unwrap(),
            f_max: m.f_max.unwrap(),
            lt: m.normalized_fiber_length.unwrap(),
            f0: mm.max_isometric_force,
            lopt: mm.optimal_fiber_length,
            lts: mm.tendon_slack_length,
            cos_pen: m.cos_pennation.unwrap(),
            a_min: mm.minimum_activation,
        })
        .collect();
    (report, muscles)
}

/// Required reduced generalized force on each of [`NECK`] (N·m): what muscles and reserves must
/// supply (inverse dynamics under gravity less the bushings, through the couplers).
fn required(report: &Report) -> [f64; 6] {
    NECK.map(|c| {
        report
            .coordinates
            .iter()
            .find(|r| r.name == c)
            .unwrap()
            .required_reduced
            .unwrap()
    })
}

/// Bounds (f_min, f_max) of a muscle under the suprahyoid switch.
fn bounds(m: &MuscleAt, supra: Supra) -> (f64, f64) {
    if !is_suprahyoid(&m.name) {
        return (m.f_min, m.f_max);
    }
    match supra {
        Supra::AsInModel => (m.f_min, m.f_max),
        Supra::NoPassiveForce => (m.f_min - m.passive, m.f_max - m.passive),
        Supra::Excluded => (0.0, 0.0),
    }
}

/// Min–max effort load sharing, as the simulator's stage 5, on the coordinates `rows` of
/// [`NECK`], with the requirement `tau`: (effort, reserve on each row, muscle forces).
fn min_max(
    muscles: &[MuscleAt],
    tau: &[f64; 6],
    rows: &[usize],
    supra: Supra,
) -> (f64, Vec<f64>, Vec<f64>) {
    let f0: Vec<f64> = muscles.iter().map(|m| m.f0).collect();
    let mut ls = LoadSharing::new(rows.len(), &f0, Settings::default()).unwrap();
    let p = ls.problem_mut();
    for (k, &r) in rows.iter().enumerate() {
        p.tau[k] = tau[r];
        for (i, m) in muscles.iter().enumerate() {
            p.moment_arms[(k, i)] = m.arm[r];
        }
    }
    for (i, m) in muscles.iter().enumerate() {
        let (lo, hi) = bounds(m, supra);
        p.f_min[i] = lo;
        p.f_max[i] = hi;
    }
    let s = ls.solve().unwrap();
    (
        s.effort,
        s.reserve.iter().copied().collect(),
        s.force.iter().copied().collect(),
    )
}

/// Σ r·F over the muscles for the given forces, per coordinate (N·m).
fn moment(muscles: &[MuscleAt], f: impl Fn(&MuscleAt) -> f64) -> [f64; 6] {
    let mut t = [0.0; 6];
    for m in muscles {
        let fm = f(m);
        for (k, tk) in t.iter_mut().enumerate() {
            *tk += m.arm[k] * fm;
        }
    }
    t
}

/// A piecewise-linear stand-in for the active force–length curve the model file specifies
/// (Millard 2012, `ActiveForceLengthCurve`: zero at 0.4441, the steep ascending limb up to the
/// transition at 0.73, then the shallow ascending limb of slope 0.8616 up to 1 at l̃ = 1, and
/// the descending limb to zero at 1.8123). The Bézier curve OpenSim builds on these points
/// rounds the corners; this stand-in does not.
fn millard_like_fl(l: f64) -> f64 {
    let (lmin, lt, lmax, slope) = (0.4441, 0.73, 1.8123, 0.8616);
    let ft = 1.0 - slope * (1.0 - lt);
    if l <= lmin || l >= lmax {
        0.0
    } else if l < lt {
        ft * (l - lmin) / (lt - lmin)
    } else if l < 1.0 {
        1.0 - slope * (1.0 - l)
    } else {
        (lmax - l) / (lmax - 1.0)
    }
}

/// The muscles with their active force at zero speed from [`millard_like_fl`].
fn with_millard_like_fl(muscles: &[MuscleAt]) -> Vec<MuscleAt> {
    muscles
        .iter()
        .map(|m| {
            let active = m.f0 * m.cos_pen * millard_like_fl(m.lt);
            MuscleAt {
                name: m.name.clone(),
                f_min: m.passive + m.a_min * active,
                f_max: m.passive + active,
                ..*m
            }
        })
        .collect()
}

fn fmt6(v: &[f64; 6]) -> String {
    v.iter()
        .map(|x| format!("{x:+8.3}"))
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn check6_effort_decomposition() {
    let (report, muscles) = inspect_preset(PosturePreset::Check6, 1.0, 1.0);
    let tau = required(&report);
    let coord = |c: &str| report.coordinates.iter().find(|r| r.name == c).unwrap();
    println!(
        "coordinates            {}",
        NECK.map(|c| format!("{c:>8}")).join(" ")
    );
    println!(
        "value (rad)            {}",
        fmt6(&NECK.map(|c| coord(c).value))
    );
    println!("required, reduced      {}", fmt6(&tau));
    // How the couplers spread the head yaw over the levels (dependent yaw coordinates `…_r2`).
    let levels: Vec<String> = report
        .coordinates
        .iter()
        .filter(|c| c.name.ends_with("jnt_r2") || c.name == "yaw1" || c.name == "yaw2")
        .map(|c| format!("{} {:.1}°", c.name, c.value.to_degrees()))
        .collect();
    println!("yaw per joint: {}", levels.join(", "));
    let (report0, _) = inspect_preset(PosturePreset::Check6, 0.0, 1.0);
    let bush = required(&report0);
    println!("  of which bushings    {}", fmt6(&bush));
    println!(
        "  gravity and helmet   {}",
        fmt6(&std::array::from_fn(|k| tau[k] - bush[k]))
    );
    let passive = moment(&muscles, |m| m.passive);
    println!("muscle passive R·F_PE  {}", fmt6(&passive));
    let active_need: [f64; 6] = std::array::from_fn(|k| tau[k] - passive[k]);
    println!("active needed          {}", fmt6(&active_need));
    // What the active parts alone can add about one coordinate, every other one left free.
    let pos: [f64; 6] = std::array::from_fn(|k| {
        muscles
            .iter()
            .map(|m| (m.arm[k] * (m.f_max - m.f_min)).max(0.0))
            .sum()
    });
    let neg: [f64; 6] = std::array::from_fn(|k| {
        muscles
            .iter()
            .map(|m| (m.arm[k] * (m.f_max - m.f_min)).min(0.0))
            .sum()
    });
    println!("active capacity +      {}", fmt6(&pos));
    println!("active capacity -      {}", fmt6(&neg));

    println!("\nmuscles with l̃ > 1.2 or |r_yaw1·F_PE| > 0.1 N·m (N, m):");
    println!(
        "{:<22} {:>6} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8} {:>8}",
        "muscle", "l̃", "F_PE", "F0", "l_opt", "l_ts", "r_yaw1", "r_roll1", "r_pitch1"
    );
    let mut sorted: Vec<&MuscleAt> = muscles.iter().collect();
    sorted.sort_by(|a, b| b.lt.total_cmp(&a.lt));
    for m in sorted
        .iter()
        .filter(|m| m.lt > 1.2 || (m.arm[2] * m.passive).abs() > 0.1)
    {
        println!(
            "{:<22} {:>6.3} {:>7.1} {:>7.1} {:>7.4} {:>7.4} {:>8.4} {:>8.4} {:>8.4}",
            m.name, m.lt, m.passive, m.f0, m.lopt, m.lts, m.arm[2], m.arm[1], m.arm[0]
        );
    }

    let all: Vec<usize> = (0..6).collect();
    println!("\nmin–max effort at 1 G (fresh):");
    let mut efforts = Vec::new();
    let mut dropped = Vec::new();
    for supra in [Supra::AsInModel, Supra::NoPassiveForce, Supra::Excluded] {
        let (e, r, _) = min_max(&muscles, &tau, &all, supra);
        println!("  {supra:?}: effort {e:.3}, reserves {r:+.3?}");
        efforts.push(e);
        for (drop, name) in NECK.iter().enumerate() {
            let rows: Vec<usize> = all.iter().copied().filter(|&k| k != drop).collect();
            let (e, _, _) = min_max(&muscles, &tau, &rows, supra);
            println!("    without the {name:<6} equation: effort {e:.3}");
            if supra == Supra::AsInModel {
                dropped.push(e);
            }
        }
        for (zero, name) in NECK.iter().enumerate() {
            let mut t = tau;
            t[zero] = 0.0;
            let (e, _, _) = min_max(&muscles, &t, &all, supra);
            println!("    with {name:<6} required 0: effort {e:.3}");
        }
    }
    let (e, _, f) = min_max(&muscles, &tau, &all, Supra::AsInModel);
    println!("\nmuscles at the effort level (as in the model):");
    for (m, fi) in muscles.iter().zip(&f) {
        let eff = (fi - m.f_min) / (m.f_max - m.f_min);
        if eff > 0.5 * e {
            println!(
                "  {:<22} effort {eff:.3}  F {fi:7.1} N  r {}",
                m.name,
                fmt6(&m.arm)
            );
        }
    }

    println!("\nmin–max effort against head yaw (as in the model; no passive suprahyoids):");
    for scale in [0.0, 0.25, 0.5, 0.625, 0.75, 0.875, 1.0] {
        let (rep, mus) = inspect_preset(PosturePreset::Check6, 1.0, scale);
        let t = required(&rep);
        let (e0, _, _) = min_max(&mus, &t, &all, Supra::AsInModel);
        let (e1, _, _) = min_max(&mus, &t, &all, Supra::NoPassiveForce);
        let p = moment(&mus, |m| m.passive);
        println!(
            "  head yaw {:5.1}°: effort {e0:.3} / {e1:.3}; required yaw1 {:+.3}, roll1 {:+.3}; \
             muscle passive yaw1 {:+.3}, roll1 {:+.3} N·m",
            40.0 * scale,
            t[2],
            t[1],
            p[2],
            p[1]
        );
    }

    println!(
        "\nleft rotators of yaw1 (r_yaw1 > 2 mm at neutral or at check-6): neutral -> check-6"
    );
    let (_, neutral) = inspect_preset(PosturePreset::Check6, 1.0, 0.0);
    let (_, c6) = inspect_preset(PosturePreset::Check6, 1.0, 1.0);
    let (_, la) = inspect_preset(PosturePreset::LookAhead, 1.0, 1.0);
    let cap = |ms: &[MuscleAt]| -> f64 {
        ms.iter()
            .map(|m| (m.arm[2] * (m.f_max - m.f_min)).max(0.0))
            .sum()
    };
    println!(
        "  yaw1 active capacity, left (+), others free: look-ahead {:.2}, check-6 without the \
         head turn {:.2}, check-6 {:.2} N·m",
        cap(&la),
        cap(&neutral),
        cap(&c6)
    );
    // Thought experiment for wrapping: each muscle keeps the moment arms it has without the head
    // turn (25° extension only), with its check-6 lengths and force bounds.
    let kept: Vec<MuscleAt> = neutral
        .iter()
        .zip(&c6)
        .map(|(a, b)| MuscleAt {
            name: b.name.clone(),
            arm: a.arm,
            ..*b
        })
        .collect();
    let (e_kept, _, _) = min_max(&kept, &tau, &(0..6).collect::<Vec<_>>(), Supra::AsInModel);
    println!(
        "  moment arms of the unturned head with check-6 forces: effort {e_kept:.3}, yaw1 left \
         capacity {:.2} N·m",
        cap(&kept)
    );
    let mut arm_only: Vec<MuscleAt> = Vec::new();
    for (a, b) in neutral.iter().zip(&c6) {
        let mut arm = b.arm;
        arm[2] = a.arm[2];
        arm_only.push(MuscleAt {
            name: b.name.clone(),
            arm,
            ..*b
        });
    }
    let (e_arm, _, _) = min_max(
        &arm_only,
        &tau,
        &(0..6).collect::<Vec<_>>(),
        Supra::AsInModel,
    );
    println!("  only the yaw1 moment arms of the unturned head: effort {e_arm:.3}");
    for (a, b) in neutral.iter().zip(&c6) {
        if a.arm[2] > 0.002 || b.arm[2] > 0.002 {
            println!(
                "  {:<22} r_yaw1 {:+.4} -> {:+.4} m, l̃ {:.3} -> {:.3}, active F_max {:6.1} -> {:6.1} N, \
                 r·ΔF {:+.3} -> {:+.3} N·m",
                a.name,
                a.arm[2],
                b.arm[2],
                a.lt,
                b.lt,
                a.f_max - a.f_min,
                b.f_max - b.f_min,
                a.arm[2] * (a.f_max - a.f_min),
                b.arm[2] * (b.f_max - b.f_min)
            );
        }
    }

    let all6: Vec<usize> = (0..6).collect();
    let millard = with_millard_like_fl(&muscles);
    let (e_m, _, _) = min_max(&millard, &tau, &all6, Supra::AsInModel);
    let (e_m1, _, _) = min_max(&millard, &tau, &all6, Supra::NoPassiveForce);
    let cap_m: f64 = millard
        .iter()
        .map(|m| (m.arm[2] * (m.f_max - m.f_min)).max(0.0))
        .sum();
    println!(
        "\nwith the piecewise-linear Millard-like f_L: effort {e_m:.3} (no passive suprahyoids \
         {e_m1:.3}); yaw1 left capacity {cap_m:.2} N·m"
    );
    println!(
        "\nmin–max effort at 1 G against the yaw1 share of the 40° head yaw (range share 0.585):"
    );
    let c6t = posture_targets(PosturePreset::Check6);
    for share in [0.4, 0.5, 0.585, 0.7, 0.8] {
        let (rep, mus) = inspect_at(&c6t, 1.0, Some(share));
        let t = required(&rep);
        let (e0, _, _) = min_max(&mus, &t, &all6, Supra::AsInModel);
        let (e1, _, _) = min_max(&mus, &t, &all6, Supra::NoPassiveForce);
        println!("  yaw1 share {share:.3}: effort {e0:.3} (no passive suprahyoids {e1:.3})");
    }
    let (e_nb, _, _) = min_max(
        &muscles,
        &std::array::from_fn(|k| tau[k] - bush[k]),
        &all6,
        Supra::AsInModel,
    );
    let mut t_ny = tau;
    t_ny[2] -= bush[2];
    let (e_ny, _, _) = min_max(&muscles, &t_ny, &all6, Supra::AsInModel);
    println!(
        "\nmin–max effort at 1 G without the bushings: {e_nb:.3}; without their yaw1 part only: {e_ny:.3}"
    );
    println!("\nmin–max effort at 1 G against head extension, 40° yaw:");
    for ext in [0.0, 10.0, 15.0, 20.0, 25.0, 30.0] {
        let mut t6 = c6t;
        t6.head_pitch = -ext * std::f64::consts::PI / 180.0;
        let (rep, mus) = inspect_at(&t6, 1.0, None);
        let t = required(&rep);
        let (e0, _, _) = min_max(&mus, &t, &all6, Supra::AsInModel);
        let (e1, _, _) = min_max(&mus, &t, &all6, Supra::NoPassiveForce);
        let c: f64 = mus
            .iter()
            .map(|m| (m.arm[2] * (m.f_max - m.f_min)).max(0.0))
            .sum();
        println!(
            "  extension {ext:4.1}°: effort {e0:.3} (no passive suprahyoids {e1:.3}); yaw1 left \
             capacity {c:.2} N·m"
        );
    }

    // The simulator's check-6 effort at t = 0 (activation 0.895 with a_min = 0.01) is this
    // problem's answer: the static pose at 1 G with zero speed.
    assert!(
        (efforts[0] - 0.894).abs() < 0.01,
        "effort {} at the check-6 pose",
        efforts[0]
    );
    // yaw1 alone binds it: without its equation the effort falls below 0.4, without any other
    // it stays above 0.8.
    for (k, e) in dropped.iter().enumerate() {
        if NECK[k] == "yaw1" {
            assert!(*e < 0.4, "effort {e} without the yaw1 equation");
        } else {
            assert!(*e > 0.8, "effort {e} without the {} equation", NECK[k]);
        }
    }
    // The left-turn capacity about yaw1 is what collapses (both sides measured, others free).
    assert!(
        pos[2] < 5.0 && neg[2] < -20.0,
        "yaw1 capacity {} / {}",
        pos[2],
        neg[2]
    );
    assert!(
        active_need[2] > 0.7 * pos[2],
        "yaw1 needs {} of {}",
        active_need[2],
        pos[2]
    );
    assert!(
        efforts[1] < efforts[0] - 0.1,
        "no passive suprahyoids: {}",
        efforts[1]
    );
}
