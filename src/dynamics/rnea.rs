//! Recursive Newton–Euler inverse dynamics on a moving base (Featherstone, RBDA §5.3), with the
//! spatial force transmitted by every joint kept for the joint reactions.
//!
//! Forward pass, body i with parent λ (body coordinates):
//! `vᵢ = ⁱX_λ v_λ + S q̇`, `aᵢ = ⁱX_λ a_λ + S q̈ + c_J + vᵢ × v_J`,
//! `fᵢ = Iᵢ aᵢ + vᵢ ×* Iᵢ vᵢ − fᵢ^ext`; backward pass: `τ = Sᵀ fᵢ`, `f_λ += ⁱX_λᵀ fᵢ`.
//! The base (ground, the seat) enters as `v₀ = (ω, 0)` and `a₀ = (α, a_O − g)`; see
//! [`BaseMotion`].

use crate::model::Model;
use crate::spatial::{SpatialForce, SpatialMotion};

use super::kinematics::{ensure_velocities, same_bits};
use super::workspace::{DynamicsWorkspace, check_len};
use super::{BaseMotion, DynamicsError};

/// Inverse dynamics: the generalized forces `tau` (N·m or N) (full coordinate vector) that give
/// the accelerations `qdd` at (q, q̇) with the seat moving as `base` and the external wrenches
/// `f_ext` acting on the bodies.
///
/// `f_ext[b]`, if given, is the wrench applied to body b, in ground coordinates about the ground
/// origin (N·m, N) (indexed by body; entry 0 is ignored). After the call,
/// `ws.joint_force[j]` holds the force the parent exerts on the child through joint j.
#[allow(clippy::too_many_arguments)]
pub fn rnea(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base: &BaseMotion,
    f_ext: Option<&[SpatialForce]>,
    ws: &mut DynamicsWorkspace,
    tau: &mut [f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, ws, [q, qd, qdd, tau], f_ext)?;
    ensure_velocities(ws, q, qd);
    rnea_core(ws, qdd, base, f_ext, tau);
    Ok(())
}

/// Checks the workspace against the model and the sizes of `[q, q̇, q̈, τ]` and `f_ext`.
pub(crate) fn check_inputs(
    model: &Model,
    ws: &DynamicsWorkspace,
    [q, qd, qdd, tau]: [&[f64]; 4],
    f_ext: Option<&[SpatialForce]>,
) -> Result<(), DynamicsError> {
    ws.check_model(model)?;
    let n = ws.n_coordinates();
    check_len("q", q.len(), n)?;
    check_len("qd", qd.len(), n)?;
    check_len("qdd", qdd.len(), n)?;
    check_len("tau", tau.len(), n)?;
    if let Some(f) = f_ext {
        check_len("f_ext", f.len(), ws.n_bodies())?;
    }
    Ok(())
}

/// RNEA on a workspace whose kinematics are valid for (q, q̇); sizes already checked.
pub(crate) fn rnea_core(
    ws: &mut DynamicsWorkspace,
    qdd: &[f64],
    base: &BaseMotion,
    f_ext: Option<&[SpatialForce]>,
    tau: &mut [f64],
) {
    // The velocity recursion and the velocity products do not depend on q̈ or the external
    // wrenches: reuse them if the last call was at the same (q, q̇) and seat angular velocity.
    let reuse = ws.velocity_products_omega == Some(base.angular_velocity);
    ws.v_inertial[0] = SpatialMotion::new(base.angular_velocity, nalgebra::Vector3::zeros());
    ws.a_inertial[0] = SpatialMotion::new(base.angular_acceleration, base.specific_force);
    for j in 0..ws.joints.len() {
        let joint = &ws.joints[j];
        let k = &ws.joint_kinematics[j];
        let (p, c) = (joint.parent, joint.child);
        let inertia = &ws.body_inertia[c];
        let (v_cross_vj, gyroscopic) = if reuse {
            ws.velocity_products[j]
        } else {
            let v = k.x_parent_child.inverse_apply_motion(&ws.v_inertial[p]) + k.v_joint;
            ws.v_inertial[c] = v;
            let products = (
                v.cross_motion(&k.v_joint),
                v.cross_force(&inertia.mul_motion(&v)),
            );
            ws.velocity_products[j] = products;
            products
        };
        let mut a =
            k.x_parent_child.inverse_apply_motion(&ws.a_inertial[p]) + k.c_joint + v_cross_vj;
        for (d, &coord) in joint.coordinates.iter().enumerate() {
            a += k.s[d] * qdd[coord];
        }
        let mut f = inertia.mul_motion(&a) + gyroscopic;
        if let Some(fe) = f_ext {
            f -= ws.x_ground_body[c].inverse_apply_force(&fe[c]);
        }
        ws.a_inertial[c] = a;
        ws.joint_force[j] = f;
    }
    ws.velocity_products_omega = Some(base.angular_velocity);
    for j in (0..ws.joints.len()).rev() {
        let joint = &ws.joints[j];
        let k = &ws.joint_kinematics[j];
        let f = ws.joint_force[j];
        for (d, &coord) in joint.coordinates.iter().enumerate() {
            tau[coord] = k.s[d].dot(&f);
        }
        if let Some(pj) = ws.parent_joint[j] {
            let f_parent = k.x_parent_child.apply_force(&f);
            ws.joint_force[pj] += f_parent;
        }
    }
    if f_ext.is_none() {
        // Keep the wrench-free joint forces for the joint reactions at this state.
        ws.free_joint_force.copy_from_slice(&ws.joint_force);
        ws.free_qdd.copy_from_slice(qdd);
        ws.free_base = Some(*base);
    }
}

/// Whether `ws.free_joint_force` is valid for exactly these q̈ and base motion (same bits) at
/// the workspace's current kinematics: the kinematics caches clear the key whenever they
/// recompute, so a hit also means the same (q, q̇).
pub(crate) fn free_forces_match(ws: &DynamicsWorkspace, qdd: &[f64], base: &BaseMotion) -> bool {
    let Some(b) = &ws.free_base else {
        return false;
    };
    let base_bits = |m: &BaseMotion| {
        [m.angular_velocity, m.angular_acceleration, m.specific_force].map(|v| v.map(f64::to_bits))
    };
    base_bits(b) == base_bits(base) && same_bits(&ws.free_qdd, qdd)
}

/// The joint forces with the external wrenches `f_ext` by superposition on the wrench-free
/// ones of the last `rnea` (valid only if [`free_forces_match`]): the RNEA is linear in the
/// external wrenches, and a wrench on body b enters the force of every joint on b's path to
/// ground, so `f_j = f_j^free − ᶜX_G* Σ_{b ∈ subtree(c)} f_b^ext` with c the joint's child.
/// The subtree sums are accumulated in ground coordinates about the ground origin (where the
/// wrenches are given: additions only) and each is moved to its child's coordinates once;
/// the full RNEA instead moves each wrench to its body and the partial sums up the tree,
/// so the two agree to round-off, not bit for bit. Writes `ws.joint_force` and `tau`
/// (N·m or N) (full vector) as [`rnea`] does.
pub(crate) fn rnea_superposed(
    ws: &mut DynamicsWorkspace,
    f_ext: Option<&[SpatialForce]>,
    tau: &mut [f64],
) {
    let DynamicsWorkspace {
        joints,
        joint_kinematics,
        x_ground_body,
        joint_force,
        free_joint_force,
        subtree_wrench,
        ..
    } = ws;
    let Some(fe) = f_ext else {
        // No wrenches: the joint forces are the wrench-free ones.
        joint_force.copy_from_slice(free_joint_force);
        for (joint, (k, f)) in joints
            .iter()
            .zip(joint_kinematics.iter().zip(joint_force.iter()))
        {
            for (d, &coord) in joint.coordinates.iter().enumerate() {
                tau[coord] = k.s[d].dot(f);
            }
        }
        return;
    };
    subtree_wrench.copy_from_slice(fe);
    // Reverse topological order: every descendant of joint j's child has been added to its
    // subtree sum before j is reached.
    for j in (0..joints.len()).rev() {
        let joint = &joints[j];
        let w = subtree_wrench[joint.child];
        let f = free_joint_force[j] - x_ground_body[joint.child].inverse_apply_force(&w);
        joint_force[j] = f;
        let k = &joint_kinematics[j];
        for (d, &coord) in joint.coordinates.iter().enumerate() {
            tau[coord] = k.s[d].dot(&f);
        }
        subtree_wrench[joint.parent] += w;
    }
}
