//! The dynamics and path stages allocate nothing after construction (counting global allocator).

mod alloc_counter;
mod dynamics_models;

use alloc_counter::count_allocations;
use aviator_neck::dynamics::{
    BaseMotion, CouplingMode, DynamicsWorkspace, FreeForces, JointReaction, ReducedDynamics,
    bushing_forces, crba, forward_kinematics, joint_reactions, rnea, semi_implicit_euler,
};
use aviator_neck::muscle::path::{PathWorkspace, muscle_paths};
use aviator_neck::spatial::SpatialForce;
use dynamics_models::hyoid_csv::{hyoid_from_csv, with_plausible_vertebra_inertia};
use nalgebra::Vector3;

#[test]
fn a_dynamics_step_allocates_nothing() {
    let model = with_plausible_vertebra_inertia(hyoid_from_csv());
    let mut ws = DynamicsWorkspace::new(&model).unwrap();
    let mut rd = ReducedDynamics::new(&model, CouplingMode::Coupled).unwrap();
    let cp = rd.coupling.clone();
    let mut pws = PathWorkspace::new(&model, &ws, Some(&cp)).unwrap();
    let n = model.coordinates.len();
    let nr = cp.n_reduced();
    let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
    let (mut q_red, mut qd_red, mut qdd_red) = (
        vec![0.1, 0.0, -0.2, 0.1, 0.05, 0.3],
        vec![0.0; nr],
        vec![0.0; nr],
    );
    let zeros = vec![0.0; n];
    let mut tau = vec![0.0; n];
    let mut tau_passive = vec![0.0; n];
    let tension = vec![30.0; model.muscles.len()];
    let mut wrench = vec![SpatialForce::zero(); model.bodies.len()];
    let mut reactions = vec![JointReaction::default(); model.joints.len()];
    let base = BaseMotion {
        angular_velocity: Vector3::new(0.0, 0.2, 0.0),
        angular_acceleration: Vector3::zeros(),
        specific_force: Vector3::new(0.0, 73.5, 0.0),
    };
    let allocations = count_allocations(|| {
        for _ in 0..100 {
            cp.expand_positions(&q_red, &mut q).unwrap();
            cp.expand_rates(&qd_red, &mut qd).unwrap();
            forward_kinematics(&model, &q, &qd, &mut ws).unwrap();
            rnea(&model, &q, &qd, &zeros, &base, None, &mut ws, &mut tau).unwrap();
            muscle_paths(&model, &q, &qd, &mut ws, &mut pws).unwrap();
            bushing_forces(&model, &q, &qd, &mut ws, &mut tau_passive).unwrap();
            crba(&model, &q, &mut ws).unwrap();
            rd.forward_dynamics(
                &model,
                &q,
                &qd,
                &base,
                &tau_passive,
                &zeros[..nr],
                None,
                &mut ws,
                &mut qdd_red,
            )
            .unwrap();
            wrench.copy_from_slice(&ws.bushing_wrench);
            pws.add_muscle_wrenches(&tension, &mut wrench).unwrap();
            joint_reactions(
                &model,
                &q,
                &qd,
                &rd.qdd_full,
                &base,
                Some(&wrench),
                FreeForces::Recompute,
                &mut ws,
                &mut tau,
                &mut reactions,
            )
            .unwrap();
            semi_implicit_euler(&mut q_red, &mut qd_red, &qdd_red, 1e-3).unwrap();
        }
    });
    assert_eq!(allocations, 0, "{allocations} allocations in 100 steps");
    assert!(q_red.iter().all(|x| x.is_finite()));
}
