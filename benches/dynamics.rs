//! Criterion benchmarks of the dynamics stages on the HYOID neck (15 bodies, 30 coordinates of
//! which 6 independent, 72 muscles, 186 path points, 8 bushings), built from the CSV tables.
//!
//! Run: `cargo bench --bench dynamics`.

#[path = "../tests/dynamics_models/hyoid_csv.rs"]
mod hyoid_csv;

use std::hint::black_box;

use aviator_neck::dynamics::{
    BaseMotion, CouplingMode, DynamicsWorkspace, FreeForces, JointReaction, ReducedDynamics,
    bushing_forces, crba, forward_kinematics, joint_reactions, rnea,
};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};
use aviator_neck::spatial::SpatialForce;
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector3;

struct Setup {
    model: aviator_neck::model::Model,
    ws: DynamicsWorkspace,
    pws: PathWorkspace,
    rd: ReducedDynamics,
    q: [Vec<f64>; 2],
    qd: Vec<f64>,
    base: BaseMotion,
}

fn setup() -> Setup {
    let model = hyoid_csv::with_plausible_vertebra_inertia(hyoid_csv::hyoid_from_csv());
    let ws = DynamicsWorkspace::new(&model).unwrap();
    let rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let pws = PathWorkspace::new(&model, &ws, Some(&rd.coupling)).unwrap();
    let n = model.coordinates.len();
    let mut q = [vec![0.0; n], vec![0.0; n]];
    rd.coupling
        .expand_positions(&[0.1, 0.02, -0.2, 0.3, 0.1, 0.15], &mut q[0])
        .unwrap();
    rd.coupling
        .expand_positions(&[0.11, 0.021, -0.19, 0.29, 0.12, 0.14], &mut q[1])
        .unwrap();
    let mut qd = vec![0.0; n];
    rd.coupling
        .expand_rates(&[0.5, -0.1, 0.3, 0.2, 0.0, -0.4], &mut qd)
        .unwrap();
    let base = BaseMotion {
        angular_velocity: Vector3::new(0.0, 0.0, 0.3),
        angular_acceleration: Vector3::zeros(),
        specific_force: Vector3::new(0.0, 7.5 * 9.80665, 0.0),
    };
    Setup {
        model,
        ws,
        pws,
        rd,
        q,
        qd,
        base,
    }
}

fn bench(c: &mut Criterion) {
    let mut s = setup();
    let n = s.model.coordinates.len();
    let nr = s.rd.coupling.n_reduced();
    let nb = s.model.bodies.len();
    let nm = s.model.muscles.len();
    let zeros = vec![0.0; n];
    let mut tau = vec![0.0; n];
    let mut tau_passive = vec![0.0; n];
    let mut qdd_r = vec![0.0; nr];
    let tension = vec![50.0; nm];
    let mut wrench = vec![SpatialForce::zero(); nb];
    let mut reactions = vec![JointReaction::default(); s.model.joints.len()];
    let mut flip = 0usize;

    c.bench_function("forward_kinematics (positions + velocities)", |b| {
        b.iter(|| {
            flip ^= 1;
            forward_kinematics(&s.model, &s.q[flip], &s.qd, &mut s.ws).unwrap();
            black_box(&s.ws.x_ground_body);
        })
    });
    forward_kinematics(&s.model, &s.q[0], &s.qd, &mut s.ws).unwrap();
    c.bench_function("rnea (kinematics cached)", |b| {
        b.iter(|| {
            rnea(
                &s.model, &s.q[0], &s.qd, &zeros, &s.base, None, &mut s.ws, &mut tau,
            )
            .unwrap();
            black_box(&tau);
        })
    });
    c.bench_function("muscle_paths 72 muscles (kinematics cached)", |b| {
        b.iter(|| {
            muscle_paths(&s.model, &s.q[0], &s.qd, &mut s.ws, &mut s.pws).unwrap();
            black_box(&s.pws.moment_arm_reduced);
        })
    });
    c.bench_function("bushing_forces 8 bushings (kinematics cached)", |b| {
        b.iter(|| {
            bushing_forces(&s.model, &s.q[0], &s.qd, &mut s.ws, &mut tau_passive).unwrap();
            black_box(&tau_passive);
        })
    });
    c.bench_function("crba (kinematics cached)", |b| {
        b.iter(|| {
            crba(&s.model, &s.q[0], &mut s.ws).unwrap();
            black_box(&s.ws.mass_matrix);
        })
    });
    c.bench_function(
        "forward_dynamics reduced (CRBA + bias RNEA + Cholesky)",
        |b| {
            b.iter(|| {
                s.rd.forward_dynamics(
                    &s.model,
                    &s.q[0],
                    &s.qd,
                    &s.base,
                    &tau_passive,
                    &zeros[..nr],
                    None,
                    &mut s.ws,
                    &mut qdd_r,
                )
                .unwrap();
                black_box(&qdd_r);
            })
        },
    );
    c.bench_function("joint_reactions with muscle wrenches", |b| {
        b.iter(|| {
            wrench.copy_from_slice(&s.ws.bushing_wrench);
            s.pws.add_muscle_wrenches(&tension, &mut wrench).unwrap();
            joint_reactions(
                &s.model,
                &s.q[0],
                &s.qd,
                &s.rd.qdd_full,
                &s.base,
                Some(&wrench),
                FreeForces::Recompute,
                &mut s.ws,
                &mut tau,
                &mut reactions,
            )
            .unwrap();
            black_box(&reactions);
        })
    });
    c.bench_function("all dynamics stages of one step (fresh state)", |b| {
        b.iter(|| {
            flip ^= 1;
            let q = &s.q[flip];
            forward_kinematics(&s.model, q, &s.qd, &mut s.ws).unwrap();
            rnea(
                &s.model, q, &s.qd, &zeros, &s.base, None, &mut s.ws, &mut tau,
            )
            .unwrap();
            muscle_paths(&s.model, q, &s.qd, &mut s.ws, &mut s.pws).unwrap();
            bushing_forces(&s.model, q, &s.qd, &mut s.ws, &mut tau_passive).unwrap();
            s.rd.forward_dynamics(
                &s.model,
                q,
                &s.qd,
                &s.base,
                &tau_passive,
                &zeros[..nr],
                None,
                &mut s.ws,
                &mut qdd_r,
            )
            .unwrap();
            wrench.copy_from_slice(&s.ws.bushing_wrench);
            s.pws.add_muscle_wrenches(&tension, &mut wrench).unwrap();
            joint_reactions(
                &s.model,
                q,
                &s.qd,
                &s.rd.qdd_full,
                &s.base,
                Some(&wrench),
                FreeForces::Recompute,
                &mut s.ws,
                &mut tau,
                &mut reactions,
            )
            .unwrap();
            black_box(&reactions);
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
