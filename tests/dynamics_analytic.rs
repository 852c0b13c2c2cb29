#![allow(clippy::needless_range_loop)] // index-heavy reference computations, clearer with indices
//! Dynamics and muscle-path tests on small models built in code: analytic cases first, then
//! internal cross-checks (CRBA vs RNEA, forward ∘ inverse, finite differences).

mod dynamics_models;

use aviator_neck::dynamics::{
    BaseMotion, CouplingMode, DynamicsError, DynamicsWorkspace, FreeForces, JointReaction,
    ReducedDynamics, bushing_forces, crba, forward_kinematics, generalized_forces, joint_reactions,
    rnea, semi_implicit_euler,
};
use aviator_neck::model::{Bushing, Function, Model};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};
use aviator_neck::spatial::SpatialForce;
use dynamics_models::*;
use nalgebra::{Isometry3, Vector3};

fn at_rest(model: &Model) -> BaseMotion {
    BaseMotion::at_rest(model.gravity)
}

fn inverse_dynamics(
    model: &Model,
    ws: &mut DynamicsWorkspace,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base: &BaseMotion,
) -> Vec<f64> {
    let mut tau = vec![0.0; q.len()];
    rnea(model, q, qd, qdd, base, None, ws, &mut tau).unwrap();
    tau
}

#[test]
fn pendulum_static_torque_is_mgl_sin_theta() {
    let (m, l) = (2.0, 0.7);
    let model = pendulum(m, l);
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    for &theta in &[-1.2, -0.3, 0.0, 0.4, 1.0, 2.5] {
        let tau = inverse_dynamics(&model, &mut ws, &[theta], &[0.0], &[0.0], &at_rest(&model));
        let expected = m * G * l * f64::sin(theta);
        assert!(
            (tau[0] - expected).abs() < 1e-12,
            "θ = {theta}: τ = {} vs {expected}",
            tau[0]
        );
    }
    // With acceleration: τ = m l² θ̈ + m g l sin θ (velocity does not enter for a pin).
    let tau = inverse_dynamics(&model, &mut ws, &[0.3], &[1.7], &[-2.0], &at_rest(&model));
    let expected = m * l * l * -2.0 + m * G * l * f64::sin(0.3);
    assert!((tau[0] - expected).abs() < 1e-12);
}

#[test]
fn pendulum_small_oscillation_period() {
    let (m, l) = (1.5, 0.5);
    let model = pendulum(m, l);
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let base = at_rest(&model);
    let h = 1e-4;
    let (mut q, mut qd) = (vec![0.02], vec![0.0]);
    let mut qdd = vec![0.0];
    let mut t = 0.0;
    let mut crossings = Vec::new();
    while crossings.len() < 5 && t < 10.0 {
        let q_before = q[0];
        rd.forward_dynamics(
            &model,
            &q,
            &qd,
            &base,
            &[0.0],
            &[0.0],
            None,
            &mut ws,
            &mut qdd,
        )
        .unwrap();
        semi_implicit_euler(&mut q, &mut qd, &qdd, h).unwrap();
        t += h;
        if q_before > 0.0 && q[0] <= 0.0 {
            // Linear interpolation of the downward zero crossing.
            crossings.push(t - h * q[0] / (q[0] - q_before));
        }
    }
    let period = (crossings[4] - crossings[0]) / 4.0;
    let expected = 2.0 * std::f64::consts::PI * (l / G).sqrt();
    assert!(
        (period / expected - 1.0).abs() < 2e-4,
        "period {period} vs {expected}"
    );
}

#[test]
fn crba_columns_equal_rnea_differences() {
    let model = chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let base = at_rest(&model);
    let mut rng = Rng::new(7);
    let n = model.coordinates.len();
    for _ in 0..10 {
        let q = rng.vec(n, -1.5, 1.5);
        let zeros = vec![0.0; n];
        crba(&model, &q, &mut ws).unwrap();
        let m = ws.mass_matrix.clone();
        let tau0 = inverse_dynamics(&model, &mut ws, &q, &zeros, &zeros, &base);
        for j in 0..n {
            let mut e = zeros.clone();
            e[j] = 1.0;
            let tau = inverse_dynamics(&model, &mut ws, &q, &zeros, &e, &base);
            for i in 0..n {
                let col = tau[i] - tau0[i];
                assert!(
                    (m[(i, j)] - col).abs() < 1e-12,
                    "M[{i},{j}] = {} vs {col}",
                    m[(i, j)]
                );
            }
        }
        assert!((&m - m.transpose()).abs().max() < 1e-14);
    }
}

#[test]
fn forward_dynamics_inverts_inverse_dynamics_on_a_moving_base() {
    let model = chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::AllIndependent).unwrap();
    let n = model.coordinates.len();
    let mut rng = Rng::new(11);
    for _ in 0..10 {
        let q = rng.vec(n, -1.5, 1.5);
        let qd = rng.vec(n, -3.0, 3.0);
        let qdd = rng.vec(n, -10.0, 10.0);
        let base = BaseMotion {
            angular_velocity: Vector3::new(
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
            ),
            angular_acceleration: Vector3::new(
                rng.uniform(-5.0, 5.0),
                rng.uniform(-5.0, 5.0),
                rng.uniform(-5.0, 5.0),
            ),
            specific_force: Vector3::new(
                rng.uniform(-20.0, 20.0),
                rng.uniform(-80.0, 80.0),
                rng.uniform(-20.0, 20.0),
            ),
        };
        let f_ext: Vec<SpatialForce> = (0..model.bodies.len())
            .map(|_| {
                SpatialForce::new(
                    Vector3::from_fn(|_, _| rng.uniform(-2.0, 2.0)),
                    Vector3::from_fn(|_, _| rng.uniform(-20.0, 20.0)),
                )
            })
            .collect();
        let mut tau = vec![0.0; n];
        rnea(
            &model,
            &q,
            &qd,
            &qdd,
            &base,
            Some(&f_ext),
            &mut ws,
            &mut tau,
        )
        .unwrap();
        let mut qdd_back = vec![0.0; n];
        rd.forward_dynamics(
            &model,
            &q,
            &qd,
            &base,
            &tau,
            &vec![0.0; n],
            Some(&f_ext),
            &mut ws,
            &mut qdd_back,
        )
        .unwrap();
        for i in 0..n {
            assert!(
                (qdd_back[i] - qdd[i]).abs() < 1e-8 * (1.0 + qdd[i].abs()),
                "q̈[{i}] {} vs {}",
                qdd_back[i],
                qdd[i]
            );
        }
    }
}

/// The spatial accelerations RNEA propagates (which use the joints' velocity-product terms c_J)
/// equal the time derivative of the spatial velocities along q(t) = q + q̇t + ½q̈t².
#[test]
fn body_accelerations_match_finite_differences_of_velocities() {
    let model = chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let nb = model.bodies.len();
    let mut rng = Rng::new(3);
    let base = BaseMotion {
        angular_velocity: Vector3::zeros(),
        angular_acceleration: Vector3::zeros(),
        specific_force: Vector3::zeros(),
    };
    for _ in 0..5 {
        let q = rng.vec(n, -1.2, 1.2);
        let qd = rng.vec(n, -2.0, 2.0);
        let qdd = rng.vec(n, -4.0, 4.0);
        let mut tau = vec![0.0; n];
        rnea(&model, &q, &qd, &qdd, &base, None, &mut ws, &mut tau).unwrap();
        let a_ground: Vec<_> = (1..nb)
            .map(|b| ws.x_ground_body[b].apply_motion(&ws.a_inertial[b]))
            .collect();
        let eps = 1e-5;
        let mut v_at = |t: f64| {
            let qt: Vec<f64> = (0..n)
                .map(|i| q[i] + qd[i] * t + 0.5 * qdd[i] * t * t)
                .collect();
            let qdt: Vec<f64> = (0..n).map(|i| qd[i] + qdd[i] * t).collect();
            forward_kinematics(&model, &qt, &qdt, &mut ws).unwrap();
            (1..nb)
                .map(|b| ws.x_ground_body[b].apply_motion(&ws.v_body[b]))
                .collect::<Vec<_>>()
        };
        let vp = v_at(eps);
        let vm = v_at(-eps);
        for b in 0..nb - 1 {
            let fd = (vp[b] - vm[b]) * (0.5 / eps);
            let err =
                (fd.angular - a_ground[b].angular).norm() + (fd.linear - a_ground[b].linear).norm();
            assert!(
                err < 1e-6,
                "body {}: finite difference {fd:?} vs {:?}",
                b + 1,
                a_ground[b]
            );
        }
    }
}

#[test]
fn free_chain_conserves_energy() {
    let model = chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::AllIndependent).unwrap();
    let base = at_rest(&model);
    let n = model.coordinates.len();
    let energy = |ws: &mut DynamicsWorkspace, q: &[f64], qd: &[f64]| {
        crba(&model, q, ws).unwrap();
        let qdv = nalgebra::DVector::from_column_slice(qd);
        let kinetic = 0.5 * qdv.dot(&(&ws.mass_matrix * &qdv));
        let mut potential = 0.0;
        for (b, body) in model.bodies.iter().enumerate().skip(1) {
            potential -= body.mass
                * model
                    .gravity
                    .dot(&ws.x_ground_body[b].transform_point(&body.com));
        }
        kinetic + potential
    };
    let mut q = vec![0.3, -0.2, 0.5, 0.4, 0.7, -0.3];
    let mut qd = vec![1.0, -0.5, 0.8, 0.0, -1.2, 0.6];
    let mut qdd = vec![0.0; n];
    let e0 = energy(&mut ws, &q, &qd);
    let scale = model.bodies.iter().map(|b| b.mass).sum::<f64>() * G * 0.5;
    let h = 1e-4;
    let mut max_drift: f64 = 0.0;
    for _ in 0..10_000 {
        rd.forward_dynamics(
            &model,
            &q,
            &qd,
            &base,
            &vec![0.0; n],
            &vec![0.0; n],
            None,
            &mut ws,
            &mut qdd,
        )
        .unwrap();
        semi_implicit_euler(&mut q, &mut qd, &qdd, h).unwrap();
        max_drift = max_drift.max((energy(&mut ws, &q, &qd) - e0).abs());
    }
    assert!(
        max_drift < 2e-3 * scale,
        "energy drift {max_drift} J over 1 s (scale {scale} J)"
    );
}

#[test]
fn rotating_base_loads_a_point_mass_centripetally() {
    // A point mass on a pin about z at the origin, at radius r along x; the seat spins about y.
    let (m, r, w, alpha) = (0.8, 0.25, 3.0, 2.0);
    let mut model = empty_model("spin");
    model
        .bodies
        .push(body("bob", m, [r, 0.0, 0.0], [0.0, 0.0, 0.0]));
    model.coordinates.push(coordinate("theta", 0));
    model.joints.push(pin(
        "pin",
        0,
        1,
        0,
        Isometry3::identity(),
        Isometry3::identity(),
    ));
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let base = BaseMotion {
        angular_velocity: Vector3::new(0.0, w, 0.0),
        angular_acceleration: Vector3::new(0.0, alpha, 0.0),
        specific_force: Vector3::zeros(),
    };
    let mut reactions = [JointReaction::default()];
    let mut tau = [0.0];
    joint_reactions(
        &model,
        &[0.0],
        &[0.0],
        &[0.0],
        &base,
        None,
        FreeForces::Recompute,
        &mut ws,
        &mut tau,
        &mut reactions,
    )
    .unwrap();
    // Acceleration of the mass: −ω² r x̂ (centripetal) + α ŷ × r x̂ = −α r ẑ.
    let expected_force = Vector3::new(-m * w * w * r, 0.0, -m * alpha * r);
    let expected_moment = Vector3::new(0.0, m * r * r * alpha, 0.0);
    assert!(
        (reactions[0].force_in_parent - expected_force).norm() < 1e-12,
        "{:?}",
        reactions[0]
    );
    assert!(
        (reactions[0].moment_in_parent - expected_moment).norm() < 1e-12,
        "{:?}",
        reactions[0]
    );
    assert!(tau[0].abs() < 1e-12);
}

#[test]
fn static_hanging_chain_reaction_is_its_weight() {
    let model = coupled_chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let base = at_rest(&model);
    let n = model.coordinates.len();
    let mut reactions = vec![JointReaction::default(); model.joints.len()];
    let mut tau = vec![0.0; n];
    joint_reactions(
        &model,
        &[0.0; 3],
        &[0.0; 3],
        &[0.0; 3],
        &base,
        None,
        FreeForces::Recompute,
        &mut ws,
        &mut tau,
        &mut reactions,
    )
    .unwrap();
    let masses: Vec<f64> = model.bodies.iter().map(|b| b.mass).collect();
    let carried = [
        masses[1] + masses[2] + masses[3],
        masses[2] + masses[3],
        masses[3],
    ];
    for j in 0..3 {
        let load = reactions[j].spinal_load();
        // The parent frames of p1 and p2 are rotated, so compare magnitudes and the ground-vertical.
        assert!((reactions[j].force_in_parent.norm() - carried[j] * G).abs() < 1e-10);
        let r_ground_parent = ws.x_ground_body[model.joints[j].parent].rotation;
        let f_ground = r_ground_parent * reactions[j].force_in_parent;
        assert!(
            (f_ground - Vector3::new(0.0, carried[j] * G, 0.0)).norm() < 1e-10,
            "joint {j}: {f_ground:?}"
        );
        if j == 0 {
            assert!((load.compression - carried[0] * G).abs() < 1e-10);
            assert!(load.anterior_shear.abs() < 1e-12 && load.lateral_shear.abs() < 1e-12);
        }
    }
}

#[test]
fn one_muscle_over_one_joint_has_the_analytic_moment_arm() {
    // Origin A = (a, 0, 0) on ground, insertion B = (0, b, 0) on the child of a pin about z:
    // l² = a² + b² + 2ab sin θ, so r = −dl/dθ = −ab cos θ / l.
    let (a, b) = (0.08, 0.12);
    let mut model = pendulum(1.0, 0.3);
    model.muscles.push(muscle(
        "m",
        vec![point("A", 0, [a, 0.0, 0.0]), point("B", 1, [0.0, b, 0.0])],
    ));
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    for &theta in &[-1.0, -0.2, 0.0, 0.5, 1.3] {
        let qd = 0.7;
        muscle_paths(&model, &[theta], &[qd], &mut ws, &mut pws).unwrap();
        let l = (a * a + b * b + 2.0 * a * b * f64::sin(theta)).sqrt();
        let r = -a * b * f64::cos(theta) / l;
        assert!((pws.length[0] - l).abs() < 1e-14);
        assert!(
            (pws.moment_arm[(0, 0)] - r).abs() < 1e-14,
            "θ = {theta}: {} vs {r}",
            pws.moment_arm[(0, 0)]
        );
        assert!((pws.lengthening_speed[0] + r * qd).abs() < 1e-14);
    }
}

#[test]
fn moment_arms_match_central_differences_of_length() {
    let model = chain_with_muscles();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    let mut rng = Rng::new(5);
    let zeros = vec![0.0; n];
    let mut checked_conditional_both_ways = [false, false];
    for _ in 0..40 {
        let q = rng.vec(n, -1.0, 1.0);
        if (q[1] + 0.5).abs() < 1e-3 {
            continue;
        }
        checked_conditional_both_ways[usize::from(q[1] > -0.5)] = true;
        muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
        let r = pws.moment_arm.clone();
        let eps = 1e-6;
        for j in 0..n {
            let mut qp = q.clone();
            qp[j] += eps;
            muscle_paths(&model, &qp, &zeros, &mut ws, &mut pws).unwrap();
            let lp = pws.length.clone();
            qp[j] -= 2.0 * eps;
            muscle_paths(&model, &qp, &zeros, &mut ws, &mut pws).unwrap();
            for m in 0..model.muscles.len() {
                let fd = -(lp[m] - pws.length[m]) / (2.0 * eps);
                assert!(
                    (fd - r[(m, j)]).abs() < 1e-8,
                    "muscle {m}, q{j}: analytic {} vs fd {fd}",
                    r[(m, j)]
                );
            }
        }
    }
    assert!(checked_conditional_both_ways[0] && checked_conditional_both_ways[1]);
}

#[test]
fn reduced_moment_arms_and_speeds_equal_the_full_ones_times_c() {
    // Couple q5 (used by joint j1 and by the moving point) to q4, lock q3.
    let mut model = chain_with_muscles();
    model.couplers.push(aviator_neck::model::CouplerConstraint {
        name: "q5_from_q4".into(),
        independent: vec![4],
        dependent: 5,
        function: Function::Linear {
            slope: -0.6,
            intercept: 0.2,
        },
    });
    model.coordinates[3].locked = true;
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = &rd.coupling;
    assert_eq!(cp.n_reduced(), 4);
    let mut pws = PathWorkspace::new(&model, &ws, Some(cp)).unwrap();
    pws.full_moment_arms = true;
    let mut rng = Rng::new(21);
    let (mut q, mut qd) = (vec![0.0; 6], vec![0.0; 6]);
    for _ in 0..10 {
        cp.expand_positions(&rng.vec(4, -1.0, 1.0), &mut q).unwrap();
        cp.expand_rates(&rng.vec(4, -2.0, 2.0), &mut qd).unwrap();
        muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
        let mut rc = pws.moment_arm_reduced.clone();
        cp.reduce_columns(&pws.moment_arm, &mut rc).unwrap();
        assert!((&rc - &pws.moment_arm_reduced).abs().max() < 1e-14);
        for m in 0..model.muscles.len() {
            let full_speed: f64 = (0..6).map(|c| -pws.moment_arm[(m, c)] * qd[c]).sum();
            assert!((full_speed - pws.lengthening_speed[m]).abs() < 1e-13);
        }
    }
}

#[test]
fn lengthening_speed_matches_finite_differences() {
    let model = chain_with_muscles();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    let q = vec![0.2, 0.1, -0.4, 0.3, 0.5, -0.2];
    let qd = vec![0.9, -1.1, 0.4, 2.0, -0.7, 1.3];
    muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
    let speed = pws.lengthening_speed.clone();
    let eps = 1e-6;
    let at = |s: f64| {
        q.iter()
            .zip(&qd)
            .map(|(a, b)| a + s * b)
            .collect::<Vec<_>>()
    };
    muscle_paths(&model, &at(eps), &qd, &mut ws, &mut pws).unwrap();
    let lp = pws.length.clone();
    muscle_paths(&model, &at(-eps), &qd, &mut ws, &mut pws).unwrap();
    for m in 0..model.muscles.len() {
        let fd = (lp[m] - pws.length[m]) / (2.0 * eps);
        assert!(
            (fd - speed[m]).abs() < 1e-8,
            "muscle {m}: {} vs {fd}",
            speed[m]
        );
    }
}

#[test]
fn muscle_wrenches_give_the_moment_arm_torques_and_balance_the_reactions() {
    // Static chain held by muscles: the generalized forces of the muscles' body wrenches equal
    // Rᵀ F, and the reaction at the root joint closes the free-body balance of everything above.
    let model = chain_with_muscles();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let nb = model.bodies.len();
    let mut pws = PathWorkspace::new(&model, &ws, None).unwrap();
    let q = vec![0.3, -0.2, 0.4, 0.2, -0.6, 0.5];
    let zeros = vec![0.0; n];
    muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
    let tension = [120.0, 45.0, 80.0];
    let mut wrench = vec![SpatialForce::zero(); nb];
    pws.add_muscle_wrenches(&tension, &mut wrench).unwrap();
    let mut tau_m = vec![0.0; n];
    generalized_forces(&model, &q, &wrench, &mut ws, &mut tau_m).unwrap();
    pws.add_moving_point_forces(&tension, &mut tau_m).unwrap();
    for j in 0..n {
        let rt_f: f64 = (0..3).map(|m| pws.moment_arm[(m, j)] * tension[m]).sum();
        assert!(
            (tau_m[j] - rt_f).abs() < 1e-10,
            "q{j}: {} vs {rt_f}",
            tau_m[j]
        );
    }
    let base = at_rest(&model);
    let mut reactions = vec![JointReaction::default(); model.joints.len()];
    let mut tau = vec![0.0; n];
    joint_reactions(
        &model,
        &q,
        &zeros,
        &zeros,
        &base,
        Some(&wrench),
        FreeForces::Recompute,
        &mut ws,
        &mut tau,
        &mut reactions,
    )
    .unwrap();
    // Root joint: reaction + gravity + muscle loads on bodies 1..3 sum to zero (force), and so do
    // their moments about the joint point.
    // The reaction acts about the origin of the child joint frame B; the parent is ground.
    let origin = ws.x_ground_body[1].transform_point(&model.joints[0].x_child_b.translation.vector);
    let mut total = SpatialForce::new(reactions[0].moment_in_parent, reactions[0].force_in_parent);
    total.angular += origin.cross(&total.linear); // moment about the ground origin
    for b in 1..nb {
        let body = &model.bodies[b];
        let com = ws.x_ground_body[b].transform_point(&body.com);
        total += SpatialForce::from_point_force(&com, &(model.gravity * body.mass));
        total += wrench[b];
    }
    assert!(
        total.linear.norm() < 1e-9 && total.angular.norm() < 1e-9,
        "unbalanced: {total:?}"
    );
}

#[test]
fn reduced_dynamics_are_consistent_with_the_full_ones() {
    let model = coupled_chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = rd.coupling.clone();
    assert_eq!(cp.n_reduced(), 1);
    // q1 = 0.5 q0 + 0.1; q2 locked at 0.3.
    let mut q = vec![0.0; 3];
    cp.expand_positions(&[0.4], &mut q).unwrap();
    assert!((q[0] - 0.4).abs() < 1e-15 && (q[1] - 0.3).abs() < 1e-15 && (q[2] - 0.3).abs() < 1e-15);
    let mut qd = vec![0.0; 3];
    cp.expand_rates(&[1.5], &mut qd).unwrap();
    let base = at_rest(&model);
    // Pick q̈_r, compute τ_full by RNEA on q̈ = C q̈_r, reduce it, and solve back.
    let qdd_r = [2.3];
    let mut qdd = vec![0.0; 3];
    cp.expand_rates(&qdd_r, &mut qdd).unwrap();
    let tau = inverse_dynamics(&model, &mut ws, &q, &qd, &qdd, &base);
    let mut tau_r = [0.0];
    cp.reduce_forces(&tau, &mut tau_r).unwrap();
    let mut back = [0.0];
    rd.forward_dynamics(
        &model, &q, &qd, &base, &[0.0; 3], &tau_r, None, &mut ws, &mut back,
    )
    .unwrap();
    assert!(
        (back[0] - qdd_r[0]).abs() < 1e-10,
        "{} vs {}",
        back[0],
        qdd_r[0]
    );
    // M_r = Cᵀ M C = energy-consistent: ½ q̇_rᵀ M_r q̇_r equals the full kinetic energy.
    crba(&model, &q, &mut ws).unwrap();
    let qdv = nalgebra::DVector::from_column_slice(&qd);
    let t_full = 0.5 * qdv.dot(&(&ws.mass_matrix * &qdv));
    let t_red = 0.5 * 1.5 * rd.mass_reduced[(0, 0)] * 1.5;
    assert!((t_full - t_red).abs() < 1e-12);
}

#[test]
fn non_affine_coupler_is_a_clear_error() {
    let mut model = coupled_chain();
    model.couplers[0].function = Function::SimmSpline {
        x: vec![-1.0, 0.0, 1.0],
        y: vec![-0.5, 0.1, 0.4],
    };
    match ReducedDynamics::new(&model, CouplingMode::Coupled) {
        Err(DynamicsError::UnsupportedCoupler { coupler, reason }) => {
            assert_eq!(coupler, "q1_from_q0");
            assert!(reason.contains("not affine"), "{reason}");
        }
        other => panic!("expected an UnsupportedCoupler error, got {other:?}"),
    }
    // Ignoring couplers (Zhou's mode) is fine.
    let rd = ReducedDynamics::new(&model, CouplingMode::AllIndependent).unwrap();
    assert_eq!(rd.coupling.n_reduced(), 2);
}

#[test]
fn bushing_torque_is_the_negative_energy_gradient_and_damping_dissipates() {
    let mut model = chain();
    let k = Vector3::new(27.5, 13.75, 20.0);
    model.bushings.push(Bushing {
        name: "b01".into(),
        body1: 0,
        x_body1_frame: model.joints[0].x_parent_p,
        body2: 1,
        x_body2_frame: model.joints[0].x_child_b,
        rotational_stiffness: k,
        rotational_damping: k * 0.1,
        translational_stiffness: Vector3::new(100.0, 50.0, 80.0),
        translational_damping: Vector3::new(1.0, 2.0, 3.0),
    });
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let zeros = vec![0.0; n];
    let bm = model.bushings[0].clone();
    let energy = |ws: &mut DynamicsWorkspace, q: &[f64]| {
        forward_kinematics(&model, q, &zeros, ws).unwrap();
        let x_f = ws.x_ground_body[0].to_isometry() * bm.x_body1_frame;
        let x_m = ws.x_ground_body[1].to_isometry() * bm.x_body2_frame;
        let x_fm = x_f.inverse() * x_m;
        let th = aviator_neck::dynamics::bushing::body_fixed_xyz(
            x_fm.rotation.to_rotation_matrix().matrix(),
        );
        let p = x_fm.translation.vector;
        0.5 * (0..3)
            .map(|i| {
                bm.rotational_stiffness[i] * th[i] * th[i]
                    + bm.translational_stiffness[i] * p[i] * p[i]
            })
            .sum::<f64>()
    };
    let mut rng = Rng::new(9);
    for _ in 0..10 {
        let q = rng.vec(n, -0.6, 0.6);
        let mut tau = vec![0.0; n];
        bushing_forces(&model, &q, &zeros, &mut ws, &mut tau).unwrap();
        let eps = 1e-6;
        for j in 0..n {
            let mut qp = q.clone();
            qp[j] += eps;
            let ep = energy(&mut ws, &qp);
            qp[j] -= 2.0 * eps;
            let em = energy(&mut ws, &qp);
            let fd = -(ep - em) / (2.0 * eps);
            assert!(
                (fd - tau[j]).abs() < 1e-6,
                "q{j}: τ {} vs −∂V/∂q {fd}",
                tau[j]
            );
        }
        // Damping only (at the zero-stiffness reference pose the spring part is zero).
        let qd = rng.vec(n, -2.0, 2.0);
        let mut tau_s = vec![0.0; n];
        bushing_forces(&model, &q, &zeros, &mut ws, &mut tau_s).unwrap();
        bushing_forces(&model, &q, &qd, &mut ws, &mut tau).unwrap();
        let power: f64 = (0..n).map(|j| (tau[j] - tau_s[j]) * qd[j]).sum();
        assert!(power < 0.0, "damping power {power} must be negative");
        // Equal and opposite wrenches: the ground reaction is the negative of body 1's.
        let w = &ws.bushing_wrench;
        assert!(
            (w[0].linear + w[1].linear).norm() < 1e-12
                && (w[0].angular + w[1].angular).norm() < 1e-12
        );
    }
}

#[test]
fn wrong_sizes_are_errors_not_panics() {
    let model = chain();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut tau = vec![0.0; 6];
    let base = at_rest(&model);
    let err = rnea(
        &model, &[0.0; 5], &[0.0; 6], &[0.0; 6], &base, None, &mut ws, &mut tau,
    )
    .unwrap_err();
    assert_eq!(
        err,
        DynamicsError::Dimension {
            what: "q",
            expected: 6,
            got: 5
        }
    );
    let other = pendulum(1.0, 1.0);
    assert!(matches!(
        crba(&other, &[0.0], &mut ws),
        Err(DynamicsError::Topology(_))
    ));
}
