//! Physics sanity of the whole pipeline on the assembled pilot (HYOID 1.2 neck, helmet, torso):
//! the cervical load carries at least the weight above it, grows about linearly with G, a fresh
//! neck holds the look-ahead posture at 7.5 G with its muscles alone, both posture presets for
//! 10 s at 1 G and 5 G, and the suprahyoid switch removes their passive force.

mod dynamics_models;

use aviator_neck::dynamics::CouplingMode;
use aviator_neck::fatigue::FatigueModelKind;
use aviator_neck::model::Model;
use aviator_neck::model::pilot::is_suprahyoid;
use aviator_neck::model::pilot::{PosturePreset, PostureTarget};
use aviator_neck::sim::{
    CERVICAL_JOINTS, Inputs, POSTURE_UNMET_ALLOWANCE, Parameters, STANDARD_GRAVITY, SimError,
    Simulator, SuprahyoidMode,
};
use dynamics_models::hyoid_csv::osim_model as neck;

/// No fatigue: the loads then depend on G alone, not on how long it has been held.
fn fresh(posture: PosturePreset) -> Parameters {
    let mut p = Parameters {
        posture,
        ..Parameters::default()
    };
    p.fatigue.model = FatigueModelKind::None;
    p
}

/// Mass of every body on the far side of `joint` from ground (kg).
fn mass_above(model: &Model, joint: &str) -> f64 {
    let j = model.joints.iter().position(|j| j.name == joint).unwrap();
    let mut above = vec![false; model.bodies.len()];
    above[model.joints[j].child] = true;
    // Joints are in topological order: a body is above when its parent is.
    for jt in &model.joints[j + 1..] {
        if above[jt.parent] {
            above[jt.child] = true;
        }
    }
    (0..model.bodies.len())
        .filter(|&b| above[b])
        .map(|b| model.bodies[b].mass)
        .sum()
}

/// C7–T1 compression after holding `g` (head-to-seat, +Gz) for `settle` seconds (N).
fn c7_t1_compression(sim: &mut Simulator, g: f64, settle: f64) -> f64 {
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -g;
    sim.set_inputs(inputs).unwrap();
    sim.advance(settle).unwrap();
    sim.outputs().level_reaction_force(7).y
}

#[test]
fn c7_t1_compression_is_at_least_the_weight_above_it_at_1g() {
    let mut sim = Simulator::new(neck(), fresh(PosturePreset::LookAhead), 0.0).unwrap();
    let mass = mass_above(sim.model(), CERVICAL_JOINTS[7]);
    let helmet = Parameters::default().helmet.mass;
    // Head, helmet, C1–C7 and the hyoid: several kilograms, helmet included.
    assert!(
        mass > 5.0 + helmet && mass < 12.0,
        "mass above C7–T1 {mass} kg"
    );
    let weight = mass * STANDARD_GRAVITY;
    let compression = c7_t1_compression(&mut sim, 1.0, 0.3);
    eprintln!(
        "1 G: C7–T1 compression {compression:.1} N, weight above {weight:.1} N ({mass:.2} kg)"
    );
    assert!(
        compression >= weight,
        "C7–T1 compression {compression} N < weight above {weight} N"
    );
}

#[test]
fn c7_t1_compression_grows_about_linearly_with_g_up_to_9g() {
    let mut sim = Simulator::new(neck(), fresh(PosturePreset::LookAhead), 0.0).unwrap();
    let gs = [1.0, 3.0, 5.0, 7.0, 9.0];
    let loads: Vec<f64> = gs
        .iter()
        .map(|&g| c7_t1_compression(&mut sim, g, 0.3))
        .collect();
    for w in loads.windows(2) {
        assert!(w[1] > w[0], "compression does not grow with G: {loads:?}");
    }
    // Least-squares line through the five points; every point within 5 % of the 9 G load.
    let n = gs.len() as f64;
    let (sx, sy) = (gs.iter().sum::<f64>(), loads.iter().sum::<f64>());
    let sxx: f64 = gs.iter().map(|x| x * x).sum();
    let sxy: f64 = gs.iter().zip(&loads).map(|(x, y)| x * y).sum();
    let slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    let intercept = (sy - slope * sx) / n;
    let worst = gs
        .iter()
        .zip(&loads)
        .map(|(x, y)| (y - (intercept + slope * x)).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "C7–T1 compression {loads:.1?} N at {gs:?} G; line {slope:.1} N/G + {intercept:.1} N, worst deviation {worst:.1} N"
    );
    assert!(
        worst <= 0.05 * loads[4],
        "largest deviation from a line {worst} N (loads {loads:?} N at {gs:?} G)"
    );
    assert!(
        slope > 0.0 && intercept.abs() < loads[0],
        "{slope} N/G, {intercept} N"
    );
}

#[test]
fn a_fresh_neck_holds_look_ahead_at_7_5g_with_its_muscles() {
    let mut sim = Simulator::new(neck(), fresh(PosturePreset::LookAhead), 0.0).unwrap();
    c7_t1_compression(&mut sim, 7.5, 0.5);
    let out = sim.outputs();
    // posture_held: |unmet| ≤ 5 % of the required torque (+ 0.05 N·m) on every coordinate.
    assert!(
        out.posture_held(),
        "unmet torques {:?} N·m on {:?}",
        out.unmet_torque(),
        sim.controlled_coordinates()
    );
    let worst = out
        .unmet_torque()
        .iter()
        .fold(0.0_f64, |m, t| m.max(t.abs()));
    eprintln!("look-ahead 7.5 G: largest unmet torque {worst:.2e} N·m");
    assert!(worst < 0.05, "largest unmet torque {worst} N·m");
}

/// Holds `preset` from t = 0 at `g` (+Gz) for 10 s in 10 ms communication steps, fatigue off;
/// panics at the first step where the posture is not held or an unmet torque exceeds the
/// absolute allowance. Returns the C7–T1 reaction force and moment at the end (lower vertebra's
/// axes).
fn hold_for_10_s(
    preset: PosturePreset,
    g: f64,
) -> (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>) {
    let mut sim = Simulator::new(neck(), fresh(preset), 0.0).unwrap();
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -g;
    sim.set_inputs(inputs).unwrap();
    for step in 1..=1000 {
        sim.advance(0.01).unwrap();
        let out = sim.outputs();
        let t = 0.01 * step as f64;
        assert!(
            out.posture_held(),
            "{preset:?} at {g} G, t = {t:.2} s: not held; unmet {:?} N·m on {:?}",
            out.unmet_torque(),
            sim.controlled_coordinates()
        );
        for (u, name) in out.unmet_torque().iter().zip(sim.controlled_coordinates()) {
            assert!(
                u.abs() <= POSTURE_UNMET_ALLOWANCE,
                "{preset:?} at {g} G, t = {t:.2} s: {u} N·m unmet on {name}"
            );
        }
    }
    (
        sim.outputs().level_reaction_force(7),
        sim.outputs().level_reaction_moment(7),
    )
}

#[test]
fn a_fresh_neck_holds_both_presets_for_10_s_at_1g_and_5g() {
    for preset in [PosturePreset::LookAhead, PosturePreset::Check6] {
        for g in [1.0, 5.0] {
            let (f, m) = hold_for_10_s(preset, g);
            eprintln!(
                "{preset:?} {g} G: held 10 s; C7–T1 reaction force (x anterior, y compression, z \
                 right) {:.1} {:.1} {:.1} N, moment (x lateral bending, y axial, z extension) \
                 {:.3} {:.3} {:.3} N·m",
                f.x, f.y, f.z, m.x, m.y, m.z
            );
        }
    }
}

#[test]
fn check_6_at_9g_needs_the_reserves() {
    // The counterpart that makes the test above able to fail: check-6 is held statically up to
    // 7.6 G (aviator-neck posture-map, docs/postures.md); beyond, the muscles' capacity is
    // exceeded.
    let mut sim = Simulator::new(neck(), fresh(PosturePreset::Check6), 0.0).unwrap();
    c7_t1_compression(&mut sim, 9.0, 0.5);
    let out = sim.outputs();
    let worst = out
        .unmet_torque()
        .iter()
        .fold(0.0_f64, |m, t| m.max(t.abs()));
    eprintln!("check-6 9 G: largest unmet torque {worst:.2} N·m");
    assert!(!out.posture_held());
    assert!(worst > 0.5, "largest unmet torque {worst} N·m");
}

/// Turns the head `yaw_deg` left at 1 G (custom posture, 1.5 s to settle), fatigue off.
fn turned(yaw_deg: f64, suprahyoid: SuprahyoidMode) -> Simulator {
    let params = Parameters {
        suprahyoid,
        ..fresh(PosturePreset::Custom)
    };
    let mut sim = Simulator::new(neck(), params, 0.0).unwrap();
    let inputs = Inputs {
        posture: PostureTarget {
            head_yaw: yaw_deg.to_radians(),
            ..PostureTarget::default()
        },
        ..Inputs::default()
    };
    sim.set_inputs(inputs).unwrap();
    sim.advance(1.5).unwrap();
    sim
}

#[test]
fn the_suprahyoid_switch_removes_their_passive_force_in_axial_rotation() {
    let muscles: Vec<String> = Simulator::new(neck(), fresh(PosturePreset::Custom), 0.0)
        .unwrap()
        .model()
        .muscles
        .iter()
        .map(|m| m.name.clone())
        .collect();
    let supra: Vec<usize> = (0..muscles.len())
        .filter(|&m| is_suprahyoid(&muscles[m]))
        .collect();
    assert_eq!(
        supra.len(),
        14,
        "digastric ×2, geniohyoid, mylohyoid ×2, stylohyoid ×2, both sides"
    );
    let dig = muscles
        .iter()
        .position(|m| m == "digastric_post_L")
        .unwrap();
    // At the old check-6 yaw (56°, 86 % of the range) the stretched posterior digastric carries
    // more than its F_max (109.6 N) passively; without passive force it carries only what the
    // load sharing asks of it.
    let model = turned(56.0, SuprahyoidMode::AsInModel);
    let f = model.outputs().muscle_force()[dig];
    eprintln!("56° yaw: digastric_post_L {f:.1} N as in the model");
    assert!(f > 109.6, "{f} N");
    assert!(!model.outputs().posture_held());
    let no_passive = turned(56.0, SuprahyoidMode::NoPassiveForce);
    let f = no_passive.outputs().muscle_force()[dig];
    eprintln!("56° yaw: digastric_post_L {f:.1} N without passive force");
    assert!(f < 20.0, "{f} N");
    // 45° is held without the suprahyoids' passive force, not with it (posture-map: the model
    // holds up to 43°, 46° without it).
    assert!(
        !turned(45.0, SuprahyoidMode::AsInModel)
            .outputs()
            .posture_held()
    );
    assert!(
        turned(45.0, SuprahyoidMode::NoPassiveForce)
            .outputs()
            .posture_held()
    );
    // Left out, they carry nothing.
    let excluded = turned(30.0, SuprahyoidMode::Excluded);
    for &m in &supra {
        assert_eq!(excluded.outputs().muscle_force()[m], 0.0, "{}", muscles[m]);
    }
    // The default is the model's, and look-ahead does not depend on the switch at rest.
    assert_eq!(Parameters::default().suprahyoid, SuprahyoidMode::AsInModel);
}

#[test]
fn pd_gains_that_make_the_step_diverge_are_refused() {
    for (kp, kd, h, name) in [
        (100.0, 900.0, 5e-3, "control.kd"),
        (1e5, 0.0, 1e-2, "control.kp"),
    ] {
        let params = Parameters {
            kp,
            kd,
            internal_step: h,
            ..Parameters::default()
        };
        match Simulator::new(neck(), params, 0.0) {
            Err(SimError::OutOfRange { name: n, .. }) => assert_eq!(n, name),
            other => panic!("kp {kp}, kd {kd}: {other:?}"),
        }
    }
    // The edge of the stable region is allowed: h²·kp + 2·h·kd = 4 (h = 2⁻⁸ s, exact in binary).
    let params = Parameters {
        kp: 0.0,
        kd: 512.0,
        internal_step: 1.0 / 256.0,
        ..Parameters::default()
    };
    assert!(Simulator::new(neck(), params, 0.0).is_ok());
}

#[test]
fn every_cervical_rotation_independent_as_zhou_carries_the_same_head() {
    let coupled_load = {
        let mut sim = Simulator::new(neck(), fresh(PosturePreset::LookAhead), 0.0).unwrap();
        c7_t1_compression(&mut sim, 7.5, 0.5)
    };
    let params = Parameters {
        coupling: CouplingMode::AllIndependent,
        ..fresh(PosturePreset::LookAhead)
    };
    let mut sim = Simulator::new(neck(), params, 0.0).unwrap();
    let n_coupled = Simulator::new(neck(), fresh(PosturePreset::LookAhead), 0.0)
        .unwrap()
        .state()
        .q
        .len();
    // 24 cervical rotations (8 levels × 3) instead of 6, plus what both share (torso, hyoid).
    assert_eq!(sim.state().q.len(), n_coupled + 24 - 6);
    assert_eq!(
        sim.controlled_coordinates().len(),
        6,
        "reported per coupled coordinate"
    );
    let load = c7_t1_compression(&mut sim, 7.5, 0.5);
    let out = sim.outputs();
    let worst = out
        .unmet_torque()
        .iter()
        .fold(0.0_f64, |m, t| m.max(t.abs()));
    eprintln!(
        "7.5 G look-ahead, C7–T1 compression: independent {load:.1} N, coupled {coupled_load:.1} N; \
         largest unmet {worst:.3} N·m, held {}",
        out.posture_held()
    );
    assert!(out.unmet_torque().iter().all(|t| t.is_finite()));
    // The same weight and posture; steering each level on its own takes more co-contraction
    // (measured: 1272 N against 1034 N coupled), but not a different order of load.
    assert!(
        load > 0.8 * coupled_load && load < 1.5 * coupled_load,
        "independent {load} N vs coupled {coupled_load} N"
    );
}
