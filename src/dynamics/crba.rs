//! Composite-rigid-body algorithm (Featherstone, RBDA §6.2): the joint-space mass matrix
//! `M(q)` over all coordinates, written into `ws.mass_matrix`.
//!
//! Written in ground coordinates: with `Iᶜ` the composite inertia of the subtree a joint carries
//! (ground coordinates) and `S` the motion-subspace columns in ground coordinates (from forward
//! kinematics), `M_ij = S_iᵀ Iᶜ_j S_j` for joint i an ancestor of (or equal to) joint j. No force
//! needs re-expressing while walking up the tree, only dot products.

use crate::model::Model;
use crate::spatial::{SpatialForce, SpatialInertia, Transform};

use super::DynamicsError;
use super::joint::{JointModel, MAX_JOINT_DOFS};
use super::kinematics::ensure_positions;
use super::workspace::{DynamicsWorkspace, check_len};

/// Mass matrix at the coordinates `q` (full vector) into `ws.mass_matrix`.
pub fn crba(model: &Model, q: &[f64], ws: &mut DynamicsWorkspace) -> Result<(), DynamicsError> {
    ws.check_model(model)?;
    check_len("q", q.len(), ws.n_coordinates())?;
    ensure_positions(ws, q);
    ws.mass_matrix.fill(0.0);
    crba_core(ws);
    ws.mass_matrix.fill_upper_triangle_with_lower_triangle();
    Ok(())
}

/// CRBA on valid kinematics into the lower triangle of `ws.mass_matrix` (the upper one is not
/// written: M is symmetric and [`super::Coupling::reduce_matrix`] reads only the lower one).
pub(crate) fn crba_core(ws: &mut DynamicsWorkspace) {
    let DynamicsWorkspace {
        joints,
        parent_joint,
        body_inertia,
        joint_kinematics,
        x_ground_body,
        mass_matrix,
        composite,
        ..
    } = ws;
    composite_inertias(joints, body_inertia, x_ground_body, composite);
    let n = mass_matrix.nrows();
    let m = mass_matrix.as_mut_slice();
    let mut f = [SpatialForce::zero(); MAX_JOINT_DOFS];
    for (j, joint) in joints.iter().enumerate() {
        let dj = &joint.coordinates;
        if dj.is_empty() {
            continue;
        }
        let k = &joint_kinematics[j];
        let ic = &composite[joint.child];
        for (fd, s) in f.iter_mut().zip(&k.s_ground[..dj.len()]) {
            *fd = ic.mul_motion(s);
        }
        let mut ancestor = Some(j);
        while let Some(i) = ancestor {
            let ki = &joint_kinematics[i];
            for (sa, &ca) in ki.s_ground.iter().zip(&joints[i].coordinates) {
                for (fb, &cb) in f.iter().zip(dj) {
                    // Column-major storage: entry (r, c) at r + c·n, with r ≥ c.
                    m[ca.max(cb) + ca.min(cb) * n] = sa.dot(fb);
                }
            }
            ancestor = parent_joint[i];
        }
    }
}

/// The composite inertia of the subtree each body carries, ground coordinates about the ground
/// origin, into `composite` (entry 0, ground, is not written).
pub(crate) fn composite_inertias(
    joints: &[JointModel],
    body_inertia: &[SpatialInertia],
    x_ground_body: &[Transform],
    composite: &mut [SpatialInertia],
) {
    // Ground's composite is never read; a massless body (all of its inertia exactly zero, as the
    // HYOID scapulae, clavicles, rib cage and jaw) contributes exactly zero, so it is not
    // transformed.
    for ((c, i), x) in composite
        .iter_mut()
        .zip(body_inertia)
        .zip(x_ground_body)
        .skip(1)
    {
        *c = if i.is_zero() {
            SpatialInertia::zero()
        } else {
            i.transformed(x)
        };
    }
    for joint in joints.iter().rev() {
        if joint.parent != 0 {
            let ic = composite[joint.child];
            composite[joint.parent] += ic;
        }
    }
}
