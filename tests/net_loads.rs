//! The net intersegmental loads (`Outputs::level_net_*`) against statics: for a posture held at
//! rest on a seat that does not rotate, the segments above a level need from below exactly the
//! opposite of their weight under the load factor, and the moment of that weight about the joint
//! centre. Beside them, the joint reactions (muscles applied) are a different quantity.

mod dynamics_models;

use aviator_neck::dynamics::{
    Coupling, CouplingMode, DynamicsWorkspace, forward_kinematics_positions,
};
use aviator_neck::fatigue::FatigueModelKind;
use aviator_neck::load_sharing::Criterion;
use aviator_neck::model::Model;
use aviator_neck::model::pilot::PosturePreset;
use aviator_neck::sim::{
    CERVICAL_JOINTS, Inputs, Parameters, STANDARD_GRAVITY, Simulator, aircraft_to_model,
};
use dynamics_models::hyoid_csv::osim_model as neck;
use nalgebra::Vector3;

fn fresh(posture: PosturePreset) -> Parameters {
    let mut p = Parameters {
        posture,
        ..Parameters::default()
    };
    p.fatigue.model = FatigueModelKind::None;
    p
}

fn held_at(params: Parameters, load_factor: Vector3<f64>) -> Simulator {
    let mut sim = Simulator::new(neck(), params, 0.0).unwrap();
    let inputs = Inputs {
        load_factor,
        ..Inputs::default()
    };
    sim.set_inputs(inputs).unwrap();
    sim.advance(0.05).unwrap();
    // The reserves hold every posture at rest, so statics apply (held by the muscles or not).
    assert!(sim.state().qd.iter().all(|v| v.abs() < 1e-9));
    assert!(sim.outputs().posture_error() < 1e-9);
    sim
}

/// Bodies on the far side of joint `j` from ground.
fn above(model: &Model, j: usize) -> Vec<bool> {
    let mut above = vec![false; model.bodies.len()];
    above[model.joints[j].child] = true;
    for jt in &model.joints[j + 1..] {
        if above[jt.parent] {
            above[jt.child] = true;
        }
    }
    above
}

/// Weight-and-lever statics at every level, in ground axes: the net force on the segments above
/// is m·(−g_eff) reversed, i.e. m·a with a = the specific force; the moment about the joint
/// centre is that of the same force at their centre of mass. The outputs are in the lower
/// vertebra's axes, so the comparison is of magnitudes and of the moment's magnitude.
#[test]
fn net_loads_are_the_weight_above_and_its_moment_about_the_joint() {
    for (posture, n) in [
        (PosturePreset::LookAhead, Vector3::new(0.0, 0.0, -1.0)),
        (PosturePreset::LookAhead, Vector3::new(0.0, 0.0, -7.5)),
        (PosturePreset::LookAhead, Vector3::new(0.4, -0.6, -3.0)),
        (PosturePreset::Check6, Vector3::new(0.0, 0.0, -1.0)),
    ] {
        let sim = held_at(fresh(posture), n);
        let model = sim.model();
        let mut ws = DynamicsWorkspace::new(model).unwrap();
        let mut q = vec![0.0; model.coordinates.len()];
        // The held posture: every coordinate at the state the simulator reached (q̇ = 0).
        let coupling = Coupling::new(model, CouplingMode::Coupled).unwrap();
        coupling.expand_positions(&sim.state().q, &mut q).unwrap();
        forward_kinematics_positions(model, &q, &mut ws).unwrap();
        let specific = aircraft_to_model(&n) * STANDARD_GRAVITY;
        for (k, name) in CERVICAL_JOINTS.iter().enumerate() {
            let j = model.joints.iter().position(|jt| &jt.name == name).unwrap();
            let up = above(model, j);
            let (mut mass, mut first) = (0.0, Vector3::zeros());
            for (b, body) in model.bodies.iter().enumerate().filter(|(b, _)| up[*b]) {
                let x = &ws.x_ground_body[b];
                let com = x.rotation * body.com + x.translation;
                mass += body.mass;
                first += body.mass * com;
            }
            let com = first / mass;
            // The joint centre in ground: the origin of the joint's frame on its child body.
            let child = &ws.x_ground_body[model.joints[j].child];
            let centre =
                child.rotation * model.joints[j].x_child_b.translation.vector + child.translation;
            let force = mass * specific;
            let moment = (com - centre).cross(&force);
            let o = sim.outputs();
            let (f, m) = (o.level_net_force(k), o.level_net_moment(k));
            assert!(
                (f.norm() - force.norm()).abs() < 1e-9 * force.norm(),
                "{posture:?} {n:?} {name}: |F| {} vs m·a {}",
                f.norm(),
                force.norm()
            );
            assert!(
                (m.norm() - moment.norm()).abs() < 1e-9 * (1.0 + moment.norm()),
                "{posture:?} {n:?} {name}: |M| {} vs (c − p) × F {}",
                m.norm(),
                moment.norm()
            );
        }
    }
}

/// In look-ahead the head's centre of mass is anterior to every cervical joint, so every level
/// needs an extension moment from below, growing with G; the joint reactions, with the muscles
/// carrying that moment, are much smaller at the lower levels.
#[test]
fn look_ahead_needs_an_extension_moment_at_every_level_that_scales_with_g() {
    let at = |g: f64| held_at(fresh(PosturePreset::LookAhead), Vector3::new(0.0, 0.0, -g));
    let (one, five) = (at(1.0), at(5.0));
    for k in 0..CERVICAL_JOINTS.len() {
        let m1 = one.outputs().level_net_moment(k);
        let m5 = five.outputs().level_net_moment(k);
        assert!(m1.z > 0.0, "level {k}: net moment {m1:?} at 1 G");
        assert!(
            (m5 - 5.0 * m1).norm() < 1e-9 * m5.norm(),
            "{m5:?} vs 5 × {m1:?}"
        );
    }
    let (net, reaction) = (
        five.outputs().level_net_moment(7).z,
        five.outputs().level_reaction_moment(7).z,
    );
    assert!(net > 7.0 && net < 9.0, "C7–T1 net moment at 5 G {net} N·m");
    assert!(
        reaction.abs() < net,
        "reaction {reaction} N·m vs net {net} N·m"
    );
}

/// The net loads follow from the motion alone: changing how the muscles share the load moves the
/// joint reactions but not the net loads.
#[test]
fn net_loads_do_not_depend_on_the_load_sharing_criterion() {
    let n = Vector3::new(0.0, 0.0, -5.0);
    let min_max = held_at(fresh(PosturePreset::LookAhead), n);
    let squared = held_at(
        Parameters {
            criterion: Criterion::SumForceSquared,
            ..fresh(PosturePreset::LookAhead)
        },
        n,
    );
    let (a, b) = (min_max.outputs(), squared.outputs());
    for k in 0..CERVICAL_JOINTS.len() {
        assert!((a.level_net_moment(k) - b.level_net_moment(k)).norm() < 1e-9);
        assert!((a.level_net_force(k) - b.level_net_force(k)).norm() < 1e-9);
    }
    let moved = (a.level_reaction_force(7) - b.level_reaction_force(7)).norm();
    assert!(
        moved > 1.0,
        "the criteria moved the C7–T1 reaction by only {moved} N"
    );
}
