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

/// Which mass-matrix entries [`crba_core`] computes: for every joint, its coordinates that are
/// "active", as (index among the joint's coordinates, model coordinate). Only entries between
/// two active coordinates are written. Built once, so the hot loop tests no flags.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CrbaPlan {
    /// `dofs[start[j]..start[j + 1]]` are joint j's active (local dof, coordinate) pairs.
    start: Vec<usize>,
    dofs: Vec<(usize, usize)>,
}

impl CrbaPlan {
    /// The plan for `model` with the coordinates for which `active(c)` holds.
    pub(crate) fn new(model: &Model, active: impl Fn(usize) -> bool) -> Self {
        let mut start = Vec::with_capacity(model.joints.len() + 1);
        let mut dofs = Vec::new();
        start.push(0);
        for joint in &model.joints {
            for (d, &c) in joint.coordinates.iter().enumerate() {
                if active(c) {
                    dofs.push((d, c));
                }
            }
            start.push(dofs.len());
        }
        CrbaPlan { start, dofs }
    }

    /// Active (local dof, coordinate) pairs of joint j.
    #[inline]
    fn of(&self, j: usize) -> &[(usize, usize)] {
        &self.dofs[self.start[j]..self.start[j + 1]]
    }
}

/// Mass matrix at the coordinates `q` (full vector) into `ws.mass_matrix`.
pub fn crba(model: &Model, q: &[f64], ws: &mut DynamicsWorkspace) -> Result<(), DynamicsError> {
    ws.check_model(model)?;
    check_len("q", q.len(), ws.n_coordinates())?;
    ensure_positions(ws, q);
    ws.mass_matrix.fill(0.0);
    crba_core(ws, None);
    ws.mass_matrix.fill_upper_triangle_with_lower_triangle();
    Ok(())
}

/// CRBA on valid kinematics into the lower triangle of `ws.mass_matrix` (the upper one is not
/// written: M is symmetric and [`super::Coupling::reduce_matrix`] reads only the lower one).
/// Only the entries between the coordinates `plan` marks active are computed (the others are
/// left as they were), which is what `Cᵀ M C` needs when locked coordinates have zero rows in C.
/// `None`: every coordinate.
pub(crate) fn crba_core(ws: &mut DynamicsWorkspace, plan: Option<&CrbaPlan>) {
    let DynamicsWorkspace {
        joints,
        parent_joint,
        body_inertia,
        joint_kinematics,
        x_ground_body,
        mass_matrix,
        composite,
        crba_all,
        ..
    } = ws;
    let plan = plan.unwrap_or(crba_all);
    composite_inertias(joints, body_inertia, x_ground_body, composite);
    let n = mass_matrix.nrows();
    let m = mass_matrix.as_mut_slice();
    let mut f = [SpatialForce::zero(); MAX_JOINT_DOFS];
    for (j, joint) in joints.iter().enumerate() {
        let dj = plan.of(j);
        if dj.is_empty() {
            continue;
        }
        let k = &joint_kinematics[j];
        let ic = &composite[joint.child];
        for (fd, &(d, _)) in f.iter_mut().zip(dj) {
            *fd = ic.mul_motion(&k.s_ground[d]);
        }
        let mut ancestor = Some(j);
        while let Some(i) = ancestor {
            let ki = &joint_kinematics[i];
            for &(a, ca) in plan.of(i) {
                let sa = &ki.s_ground[a];
                for (fb, &(_, cb)) in f.iter().zip(dj) {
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
