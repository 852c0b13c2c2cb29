//! Dynamics and muscle paths on the HYOID 1.2 neck (docs/models.md §4), read from its .osim file by
//! the OpenSim reader, cross-checked against the same model built independently from the CSV
//! tables.

mod dynamics_models;

use aviator_neck::dynamics::{
    BaseMotion, CoordinateRole, CouplingMode, DynamicsError, DynamicsWorkspace, FreeForces,
    JointReaction, ReducedDynamics, bushing_forces, joint_reactions, rnea,
};
use aviator_neck::model::{JointKind, Model};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};
use aviator_neck::spatial::SpatialForce;
use dynamics_models::hyoid_csv::{hyoid_from_csv, osim_model, with_plausible_vertebra_inertia};
use dynamics_models::{G, Rng};
use nalgebra::Vector3;

fn model() -> Model {
    with_plausible_vertebra_inertia(osim_model())
}

#[test]
fn reader_and_csv_models_give_the_same_kinematics_and_paths() {
    let a = osim_model();
    let b = hyoid_from_csv();
    let n = a.coordinates.len();
    assert_eq!(n, b.coordinates.len());
    assert_eq!(a.muscles.len(), b.muscles.len());
    let rd = ReducedDynamics::new(&a, CouplingMode::Coupled).unwrap();
    let (mut wa, mut wb) = (
        DynamicsWorkspace::new(&a).unwrap(),
        DynamicsWorkspace::new(&b).unwrap(),
    );
    let mut pa = PathWorkspace::new(&a, &wa, None).unwrap();
    let mut pb = PathWorkspace::new(&b, &wb, None).unwrap();
    let mut rng = Rng::new(12);
    let zeros = vec![0.0; n];
    for _ in 0..10 {
        let q_red = random_pose(&a, &rd, &mut rng);
        let mut qa = vec![0.0; n];
        rd.coupling.expand_positions(&q_red, &mut qa).unwrap();
        // The same pose by coordinate name in the CSV model.
        let qb: Vec<f64> = b
            .coordinates
            .iter()
            .map(|c| qa[a.coordinate_index(&c.name).unwrap()])
            .collect();
        muscle_paths(&a, &qa, &zeros, &mut wa, &mut pa).unwrap();
        muscle_paths(&b, &qb, &zeros, &mut wb, &mut pb).unwrap();
        for (ib, body) in b.bodies.iter().enumerate() {
            let ia = a.body_index(&body.name).unwrap();
            let (xa, xb) = (&wa.x_ground_body[ia], &wb.x_ground_body[ib]);
            assert!(
                (xa.translation - xb.translation).norm() < 1e-12
                    && (xa.rotation - xb.rotation).norm() < 1e-12,
                "{}",
                body.name
            );
        }
        for (mb, muscle) in b.muscles.iter().enumerate() {
            let ma = a.muscle_index(&muscle.name).unwrap();
            assert!(
                (pa.length[ma] - pb.length[mb]).abs() < 1e-12,
                "{}",
                muscle.name
            );
            for (cb, c) in b.coordinates.iter().enumerate() {
                let ca = a.coordinate_index(&c.name).unwrap();
                assert!(
                    (pa.moment_arm[(ma, ca)] - pb.moment_arm[(mb, cb)]).abs() < 1e-12,
                    "{} / {}",
                    muscle.name,
                    c.name
                );
            }
        }
    }
}

/// A random reduced pose inside the independent coordinates' ranges.
fn random_pose(model: &Model, rd: &ReducedDynamics, rng: &mut Rng) -> Vec<f64> {
    rd.coupling
        .independent
        .iter()
        .map(|&i| {
            let [lo, hi] = model.coordinates[i].range;
            rng.uniform(lo, hi)
        })
        .collect()
}

#[test]
fn structure_matches_models_md() {
    let model = model();
    assert_eq!(model.bodies.len(), 16);
    assert_eq!(model.muscles.len(), 72);
    assert_eq!(
        model.muscles.iter().map(|m| m.path.len()).sum::<usize>(),
        186
    );
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let names: Vec<&str> = rd
        .coupling
        .independent
        .iter()
        .map(|&i| model.coordinates[i].name.as_str())
        .collect();
    assert_eq!(
        names,
        ["pitch2", "roll2", "yaw2", "pitch1", "roll1", "yaw1"]
    );
    let dependent = rd
        .coupling
        .roles
        .iter()
        .filter(|r| matches!(r, CoordinateRole::Dependent(_)))
        .count();
    assert_eq!(dependent, 18);
    let zhou = ReducedDynamics::new(&model, CouplingMode::AllIndependent).unwrap();
    assert_eq!(zhou.coupling.n_reduced(), 24);
}

#[test]
fn coupled_coordinates_reproduce_the_models_md_fractions() {
    // docs/models.md §4.2: the share of each independent coordinate taken by each joint.
    #[allow(clippy::type_complexity)] // a literal table, read once
    let table: [(&str, [&str; 6], [[f64; 6]; 3]); 1] = [(
        "lower",
        [
            "auxt1jnt", "aux7jnt", "aux6jnt", "aux5jnt", "aux4jnt", "aux3jnt",
        ],
        [
            [0.099, 0.187, 0.220, 0.220, 0.165, 0.110],
            [0.078, 0.137, 0.157, 0.216, 0.216, 0.196],
            [0.063, 0.188, 0.219, 0.219, 0.219, 0.094],
        ],
    )];
    let upper: ([&str; 2], [[f64; 2]; 3]) = (
        ["aux2jnt", "aux1jnt"],
        [[0.444, 0.556], [0.500, 0.500], [0.889, 0.111]],
    );
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let n = model.coordinates.len();
    // Axis amount of rotation k (0 = Z pitch, 1 = X roll, 2 = Y yaw) of a joint at q_full.
    let amount = |joint: &str, k: usize, q: &[f64]| -> f64 {
        let j = model.joints.iter().find(|j| j.name == joint).unwrap();
        let JointKind::Custom { rotations, .. } = &j.kind else {
            panic!("{joint} is not a CustomJoint")
        };
        let ax = &rotations[k];
        ax.function.value(q[ax.coordinates[0]])
    };
    for (axis, fractions) in table[0].2.iter().enumerate() {
        let mut q_red = vec![0.0; 6];
        q_red[axis] = 1.0;
        let mut q = vec![0.0; n];
        rd.coupling.expand_positions(&q_red, &mut q).unwrap();
        let mut sum = 0.0;
        for (jn, &f) in table[0].1.iter().zip(fractions) {
            let a = amount(jn, axis, &q);
            assert!((a - f).abs() < 6e-4, "{jn} axis {axis}: {a} vs {f}");
            sum += a;
        }
        assert!((sum - 1.0).abs() < 3e-3, "lower sum {sum}");
    }
    for (axis, fractions) in upper.1.iter().enumerate() {
        let mut q_red = vec![0.0; 6];
        q_red[3 + axis] = 1.0;
        let mut q = vec![0.0; n];
        rd.coupling.expand_positions(&q_red, &mut q).unwrap();
        for (jn, &f) in upper.0.iter().zip(fractions) {
            let a = amount(jn, axis, &q);
            assert!((a - f).abs() < 6e-4, "{jn} axis {axis}: {a} vs {f}");
        }
    }
}

#[test]
fn moment_arms_match_finite_differences_at_random_poses() {
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = &rd.coupling;
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, Some(cp)).unwrap();
    pws.full_moment_arms = true;
    let n = model.coordinates.len();
    let zeros = vec![0.0; n];
    let mut rng = Rng::new(2018);
    let mut q = vec![0.0; n];
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let q_red = random_pose(&model, &rd, &mut rng);
        cp.expand_positions(&q_red, &mut q).unwrap();
        muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
        let r_red = pws.moment_arm_reduced.clone();
        let r_full = pws.moment_arm.clone();
        // The body-Jacobian reduced moment arms equal R·C from the full ones.
        let mut rc = r_red.clone();
        cp.reduce_columns(&r_full, &mut rc).unwrap();
        assert!(
            (&rc - &r_red).abs().max() < 1e-14,
            "R C differs from the reduced moment arms"
        );
        let eps = 1e-6;
        for i in 0..cp.n_reduced() {
            let mut qp = q_red.clone();
            qp[i] += eps;
            cp.expand_positions(&qp, &mut q).unwrap();
            muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
            let lp = pws.length.clone();
            qp[i] -= 2.0 * eps;
            cp.expand_positions(&qp, &mut q).unwrap();
            muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
            for m in 0..model.muscles.len() {
                let fd = -(lp[m] - pws.length[m]) / (2.0 * eps);
                worst = worst.max((fd - r_red[(m, i)]).abs());
                assert!(
                    (fd - r_red[(m, i)]).abs() < 1e-9,
                    "{}: reduced {i}: {} vs {fd}",
                    model.muscles[m].name,
                    r_red[(m, i)]
                );
            }
        }
        // Full moment arms about a few dependent coordinates too.
        cp.expand_positions(&q_red, &mut q).unwrap();
        for &c in &[6usize, 10, 17, 25] {
            let mut qp = q.clone();
            qp[c] += eps;
            muscle_paths(&model, &qp, &zeros, &mut ws, &mut pws).unwrap();
            let lp = pws.length.clone();
            qp[c] -= 2.0 * eps;
            muscle_paths(&model, &qp, &zeros, &mut ws, &mut pws).unwrap();
            for m in 0..model.muscles.len() {
                let fd = -(lp[m] - pws.length[m]) / (2.0 * eps);
                assert!(
                    (fd - r_full[(m, c)]).abs() < 1e-9,
                    "{}: q{c}: {} vs {fd}",
                    model.muscles[m].name,
                    r_full[(m, c)]
                );
            }
        }
    }
    eprintln!("worst |moment arm − finite difference| = {worst:.2e} m");
}

#[test]
fn reduced_forward_dynamics_inverts_inverse_dynamics() {
    let model = model();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = rd.coupling.clone();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let mut rng = Rng::new(4);
    let base = BaseMotion {
        angular_velocity: Vector3::new(0.1, -0.3, 0.5),
        angular_acceleration: Vector3::new(1.0, 0.0, -2.0),
        specific_force: Vector3::new(5.0, 7.5 * G, -3.0),
    };
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for _ in 0..10 {
        let q_red = random_pose(&model, &rd, &mut rng);
        let qd_red = rng.vec(6, -3.0, 3.0);
        let qdd_red = rng.vec(6, -30.0, 30.0);
        cp.expand_positions(&q_red, &mut q).unwrap();
        cp.expand_rates(&qd_red, &mut qd).unwrap();
        cp.expand_rates(&qdd_red, &mut qdd).unwrap();
        let mut tau = vec![0.0; n];
        rnea(&model, &q, &qd, &qdd, &base, None, &mut ws, &mut tau).unwrap();
        let mut back = vec![0.0; 6];
        rd.forward_dynamics(
            &model, &q, &qd, &base, &tau, &[0.0; 6], None, &mut ws, &mut back,
        )
        .unwrap();
        for i in 0..6 {
            assert!(
                (back[i] - qdd_red[i]).abs() < 1e-7 * (1.0 + qdd_red[i].abs()),
                "{i}: {} vs {}",
                back[i],
                qdd_red[i]
            );
        }
        let m = &rd.mass_reduced;
        assert!((m - m.transpose()).abs().max() < 1e-15);
    }
}

#[test]
fn forward_dynamics_from_a_known_inverse_equals_the_full_forward_dynamics() {
    // The simulator's stage 7: the inverse dynamics at (q, q̇, q̈_ref) is known, and the applied
    // forces exceed what it required by a residual.
    let model = model();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = rd.coupling.clone();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let mut rng = Rng::new(11);
    let base = BaseMotion {
        angular_velocity: Vector3::new(-0.4, 0.2, 0.7),
        angular_acceleration: Vector3::new(0.5, -1.5, 3.0),
        specific_force: Vector3::new(-2.0, 6.0 * G, 1.0),
    };
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for _ in 0..10 {
        let q_red = random_pose(&model, &rd, &mut rng);
        let qd_red = rng.vec(6, -3.0, 3.0);
        let qdd_ref = rng.vec(6, -30.0, 30.0);
        let residual = rng.vec(6, -2.0, 2.0);
        cp.expand_positions(&q_red, &mut q).unwrap();
        cp.expand_rates(&qd_red, &mut qd).unwrap();
        cp.expand_rates(&qdd_ref, &mut qdd).unwrap();
        // Passive forces as the simulator has them, and the requirement net of them.
        let mut passive = vec![0.0; n];
        bushing_forces(&model, &q, &qd, &mut ws, &mut passive).unwrap();
        let mut tau = vec![0.0; n];
        rnea(&model, &q, &qd, &qdd, &base, None, &mut ws, &mut tau).unwrap();
        let net: Vec<f64> = tau.iter().zip(&passive).map(|(t, p)| t - p).collect();
        let mut required = vec![0.0; 6];
        cp.reduce_forces(&net, &mut required).unwrap();
        let applied: Vec<f64> = required.iter().zip(&residual).map(|(r, e)| r + e).collect();
        let mut full = vec![0.0; 6];
        rd.forward_dynamics(
            &model, &q, &qd, &base, &passive, &applied, None, &mut ws, &mut full,
        )
        .unwrap();
        let mut fast = vec![0.0; 6];
        rd.forward_dynamics_from_inverse(&model, &q, &qdd_ref, &residual, &mut ws, &mut fast)
            .unwrap();
        for i in 0..6 {
            assert!(
                (fast[i] - full[i]).abs() < 1e-9 * (1.0 + full[i].abs()),
                "{i}: {} vs {}",
                fast[i],
                full[i]
            );
        }
        // A residual really moves the accelerations away from the reference.
        assert!(fast.iter().zip(&qdd_ref).any(|(a, r)| (a - r).abs() > 1e-3));
    }
}

#[test]
fn c7_t1_compression_is_the_weight_above_and_linear_in_g() {
    let model = model();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let zeros = vec![0.0; n];
    let t1 = model
        .joints
        .iter()
        .position(|j| j.name == "auxt1jnt")
        .unwrap();
    let above: f64 = (0..model.bodies.len())
        .filter(|&b| ws.in_subtree(b, t1))
        .map(|b| model.bodies[b].mass)
        .sum();
    assert!((above - 7.719).abs() < 0.001, "mass above T1 {above}");
    let mut reactions = vec![JointReaction::default(); model.joints.len()];
    let mut tau = vec![0.0; n];
    for g_load in [1.0, 3.0, 7.5, 9.0] {
        let base = BaseMotion {
            angular_velocity: Vector3::zeros(),
            angular_acceleration: Vector3::zeros(),
            specific_force: Vector3::new(0.0, g_load * G, 0.0),
        };
        joint_reactions(
            &model,
            &zeros,
            &zeros,
            &zeros,
            &base,
            None,
            FreeForces::Recompute,
            &mut ws,
            &mut tau,
            &mut reactions,
        )
        .unwrap();
        let load = reactions[t1].spinal_load();
        assert!(
            (load.compression - g_load * above * G).abs() < 1e-9,
            "{g_load} G: {load:?}"
        );
        assert!(load.anterior_shear.abs() < 1e-9 && load.lateral_shear.abs() < 1e-9);
        // Each cervical level carries the weight above it.
        for (j, joint) in model
            .joints
            .iter()
            .enumerate()
            .filter(|(_, j)| j.name.starts_with("aux"))
        {
            let m: f64 = (0..model.bodies.len())
                .filter(|&b| ws.in_subtree(b, j))
                .map(|b| model.bodies[b].mass)
                .sum();
            assert!(
                (reactions[j].spinal_load().compression - g_load * m * G).abs() < 1e-9,
                "{}",
                joint.name
            );
        }
    }
}

#[test]
fn muscle_loads_close_the_free_body_balance_above_t1() {
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut pws = PathWorkspace::new(&model, &ws, Some(&rd.coupling)).unwrap();
    pws.full_moment_arms = true;
    let n = model.coordinates.len();
    let nb = model.bodies.len();
    let mut rng = Rng::new(77);
    let q_red = random_pose(&model, &rd, &mut rng);
    let mut q = vec![0.0; n];
    rd.coupling.expand_positions(&q_red, &mut q).unwrap();
    let zeros = vec![0.0; n];
    muscle_paths(&model, &q, &zeros, &mut ws, &mut pws).unwrap();
    let tension = rng.vec(model.muscles.len(), 0.0, 200.0);
    let mut wrench = vec![SpatialForce::zero(); nb];
    pws.add_muscle_wrenches(&tension, &mut wrench).unwrap();
    let base = BaseMotion {
        angular_velocity: Vector3::zeros(),
        angular_acceleration: Vector3::zeros(),
        specific_force: Vector3::new(0.0, 7.5 * G, 0.0),
    };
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
    let t1 = model
        .joints
        .iter()
        .position(|j| j.name == "auxt1jnt")
        .unwrap();
    let joint = &model.joints[t1];
    let r_ground_parent = ws.x_ground_body[joint.parent].rotation;
    let origin = ws.x_ground_body[joint.child].transform_point(&joint.x_child_b.translation.vector);
    let f = r_ground_parent * reactions[t1].force_in_parent;
    let mut total = SpatialForce::new(
        r_ground_parent * reactions[t1].moment_in_parent + origin.cross(&f),
        f,
    );
    for b in (0..nb).filter(|&b| ws.in_subtree(b, t1)) {
        let body = &model.bodies[b];
        let com = ws.x_ground_body[b].transform_point(&body.com);
        total += SpatialForce::from_point_force(&com, &(-base.specific_force * body.mass));
        total += wrench[b];
    }
    assert!(
        total.linear.norm() < 1e-8 && total.angular.norm() < 1e-8,
        "{total:?}"
    );
    // The muscles' generalized forces are the moment arms times the tensions.
    let mut tau_m = vec![0.0; n];
    aviator_neck::dynamics::generalized_forces(&model, &q, &wrench, &mut ws, &mut tau_m).unwrap();
    #[allow(clippy::needless_range_loop)] // c indexes the moment-arm columns too
    for c in 0..n {
        let rt: f64 = (0..model.muscles.len())
            .map(|m| pws.moment_arm[(m, c)] * tension[m])
            .sum();
        assert!(
            (tau_m[c] - rt).abs() < 1e-9 * (1.0 + rt.abs()),
            "{}: {} vs {rt}",
            model.coordinates[c].name,
            tau_m[c]
        );
    }
}

#[test]
fn bushings_resist_small_rotations_with_their_stiffness() {
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let mut q = vec![0.0; n];
    let mut tau = vec![0.0; n];
    // A small pitch: every bushing sees a z rotation equal to its joint's pitch amount.
    let theta = 1e-4;
    rd.coupling
        .expand_positions(&[theta, 0.0, 0.0, 0.0, 0.0, 0.0], &mut q)
        .unwrap();
    bushing_forces(&model, &q, &vec![0.0; n], &mut ws, &mut tau).unwrap();
    let c7_pitch = model.coordinate_index("aux7jnt_r3").unwrap();
    let angle = rd.coupling.c[(c7_pitch, 0)] * theta;
    assert!(
        (tau[c7_pitch] + 27.5 * angle).abs() < 1e-6 * 27.5 * angle,
        "{} vs {}",
        tau[c7_pitch],
        -27.5 * angle
    );
}

#[test]
fn a_second_rnea_at_the_same_state_equals_a_fresh_one_exactly() {
    // rnea reuses the velocity products of the previous call at the same (q, q̇, ω_seat); the
    // result must be bit-for-bit what a fresh workspace computes, and a change of ω must not
    // reuse them.
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = &rd.coupling;
    let n = model.coordinates.len();
    let mut rng = Rng::new(21);
    let base = |w: f64| BaseMotion {
        angular_velocity: Vector3::new(0.1, w, 0.5),
        angular_acceleration: Vector3::new(1.0, 0.0, -2.0),
        specific_force: Vector3::new(5.0, 7.5 * G, -3.0),
    };
    let (mut q, mut qd, mut qdd1, mut qdd2) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    cp.expand_positions(&random_pose(&model, &rd, &mut rng), &mut q)
        .unwrap();
    cp.expand_rates(&rng.vec(6, -3.0, 3.0), &mut qd).unwrap();
    cp.expand_rates(&rng.vec(6, -30.0, 30.0), &mut qdd1)
        .unwrap();
    cp.expand_rates(&rng.vec(6, -30.0, 30.0), &mut qdd2)
        .unwrap();
    let f_ext: Vec<SpatialForce> = (0..model.bodies.len())
        .map(|_| {
            let m = rng.vec(3, -1.0, 1.0);
            SpatialForce::new(Vector3::from_column_slice(&m), Vector3::new(0.0, 2.0, -1.0))
        })
        .collect();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let (mut t1, mut t2) = (vec![0.0; n], vec![0.0; n]);
    for w in [-0.3, -0.3, 0.7] {
        rnea(&model, &q, &qd, &qdd1, &base(w), None, &mut ws, &mut t1).unwrap();
        rnea(
            &model,
            &q,
            &qd,
            &qdd2,
            &base(w),
            Some(&f_ext),
            &mut ws,
            &mut t1,
        )
        .unwrap();
        let mut fresh = DynamicsWorkspace::new(&model).unwrap();
        rnea(
            &model,
            &q,
            &qd,
            &qdd2,
            &base(w),
            Some(&f_ext),
            &mut fresh,
            &mut t2,
        )
        .unwrap();
        assert_eq!(t1, t2, "ω_y = {w}");
        assert_eq!(ws.joint_force, fresh.joint_force);
    }
}

#[test]
fn reduced_mass_matrix_of_forward_dynamics_equals_c_t_m_c() {
    // Forward dynamics builds M_r straight from the tree; it must equal Cᵀ M C of the full CRBA
    // to round-off.
    let model = model();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = rd.coupling.clone();
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let n = model.coordinates.len();
    let nr = cp.n_reduced();
    let mut rng = Rng::new(33);
    let base = BaseMotion::at_rest(Vector3::new(0.0, -G, 0.0));
    let (mut q, zeros) = (vec![0.0; n], vec![0.0; n]);
    for _ in 0..10 {
        cp.expand_positions(&random_pose(&model, &rd, &mut rng), &mut q)
            .unwrap();
        let mut qdd = vec![0.0; nr];
        rd.forward_dynamics(
            &model,
            &q,
            &zeros,
            &base,
            &zeros,
            &vec![0.0; nr],
            None,
            &mut ws,
            &mut qdd,
        )
        .unwrap();
        let direct = rd.mass_reduced.clone();
        rd.mass_matrix(&model, &q, &mut ws).unwrap();
        let scale = rd.mass_reduced.abs().max();
        assert!(
            (&direct - &rd.mass_reduced).abs().max() < 1e-14 * scale,
            "{direct} vs {}",
            rd.mass_reduced
        );
        assert_eq!(direct, direct.transpose());
    }
}

#[test]
fn superposed_joint_reactions_equal_a_full_rnea_with_the_wrenches() {
    // After a wrench-free rnea at (q, q̇, q̈, seat motion), joint_reactions at the same state
    // reuses its joint forces and adds only the external wrenches' subtree sums; that must match
    // a full RNEA with the wrenches to round-off, at every joint (a wrench left out of, or counted
    // twice in, a subtree sum changes the forces by its own size, far above the tolerance).
    let model = model();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = &rd.coupling;
    let n = model.coordinates.len();
    let nj = model.joints.len();
    let mut rng = Rng::new(33);
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut tau_id, mut tau_sup, mut tau_full) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut sup = vec![JointReaction::default(); nj];
    let mut full = vec![JointReaction::default(); nj];
    for trial in 0..20 {
        cp.expand_positions(&random_pose(&model, &rd, &mut rng), &mut q)
            .unwrap();
        cp.expand_rates(&rng.vec(6, -3.0, 3.0), &mut qd).unwrap();
        cp.expand_rates(&rng.vec(6, -30.0, 30.0), &mut qdd).unwrap();
        let v = |rng: &mut Rng, s: f64| Vector3::from_column_slice(&rng.vec(3, -s, s));
        let base = BaseMotion {
            angular_velocity: v(&mut rng, 2.0),
            angular_acceleration: v(&mut rng, 20.0),
            specific_force: Vector3::new(0.0, 7.5 * G, 0.0) + v(&mut rng, 10.0),
        };
        // Point forces of tens of newtons somewhere near each body (the muscles' scale).
        let f_ext: Vec<SpatialForce> = (0..model.bodies.len())
            .map(|_| {
                SpatialForce::from_point_force(&v(&mut rng, 0.3), &v(&mut rng, 50.0))
                    + SpatialForce::new(v(&mut rng, 2.0), Vector3::zeros())
            })
            .collect();
        rnea(&model, &q, &qd, &qdd, &base, None, &mut ws, &mut tau_id).unwrap();
        joint_reactions(
            &model,
            &q,
            &qd,
            &qdd,
            &base,
            Some(&f_ext),
            FreeForces::Reuse,
            &mut ws,
            &mut tau_sup,
            &mut sup,
        )
        .unwrap();
        assert!(ws.reactions_superposed(), "trial {trial}: not superposed");
        let mut fresh = DynamicsWorkspace::new(&model).unwrap();
        joint_reactions(
            &model,
            &q,
            &qd,
            &qdd,
            &base,
            Some(&f_ext),
            FreeForces::Recompute,
            &mut fresh,
            &mut tau_full,
            &mut full,
        )
        .unwrap();
        assert!(!fresh.reactions_superposed());
        let scale = full
            .iter()
            .map(|r| r.force_in_parent.norm().max(r.moment_in_parent.norm()))
            .fold(1.0, f64::max);
        for (j, (s, f)) in sup.iter().zip(&full).enumerate() {
            for (a, b) in [
                (s.force_in_parent, f.force_in_parent),
                (s.moment_in_parent, f.moment_in_parent),
                (s.force_in_child, f.force_in_child),
                (s.moment_in_child, f.moment_in_child),
            ] {
                assert!(
                    (a - b).norm() <= 1e-12 * scale,
                    "trial {trial}, {}: {a:?} vs {b:?}",
                    model.joints[j].name
                );
            }
        }
        for (a, b) in tau_sup.iter().zip(&tau_full) {
            assert!((a - b).abs() <= 1e-12 * scale, "τ {a} vs {b}");
        }
        // Without wrenches, the reactions are the inverse dynamics' own joint forces.
        joint_reactions(
            &model,
            &q,
            &qd,
            &qdd,
            &base,
            None,
            FreeForces::Reuse,
            &mut ws,
            &mut tau_sup,
            &mut sup,
        )
        .unwrap();
        assert!(ws.reactions_superposed());
        assert_eq!(tau_sup, tau_id);
        // Another q̈ (as after a forward dynamics) cannot reuse them: asked to, the reactions
        // refuse; recomputed, they run the full RNEA.
        qdd[cp.independent[0]] += 1.0;
        let mut reactions = |free| {
            joint_reactions(
                &model,
                &q,
                &qd,
                &qdd,
                &base,
                None,
                free,
                &mut ws,
                &mut tau_sup,
                &mut sup,
            )
        };
        assert_eq!(
            reactions(FreeForces::Reuse),
            Err(DynamicsError::StaleFreeForces)
        );
        reactions(FreeForces::Recompute).unwrap();
        assert!(!ws.reactions_superposed());
        // Nor after the kinematics moved on to another q.
        let mut q2 = q.clone();
        q2[cp.independent[1]] += 0.01;
        let stale = joint_reactions(
            &model,
            &q2,
            &qd,
            &qdd,
            &base,
            Some(&f_ext),
            FreeForces::Reuse,
            &mut ws,
            &mut tau_sup,
            &mut sup,
        );
        assert_eq!(stale, Err(DynamicsError::StaleFreeForces));
    }
}
