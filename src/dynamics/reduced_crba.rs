//! The reduced mass matrix `M_r = Cᵀ M C` straight from the tree, without the full M.
//!
//! With `J̃_b` the Jacobian of body b in reduced coordinates (ground coordinates, `6 × n_r`),
//! `M_r = Σ_b J̃_bᵀ I_b J̃_b`. Each joint j adds the reduced columns `S̃_j = S_j C_j` (its motion
//! subspace in ground coordinates times its rows of C), so `J̃_child = J̃_parent + S̃_j`.
//! Grouping the pairs of joints on one path by the deeper one, with `Iᶜ_j` the composite
//! inertia j carries and `F_j = Iᶜ_j S̃_j`,
//!
//! `M_r = Σ_j [ S̃_jᵀ F_j + J̃_pᵀ F_j + F_jᵀ J̃_p ]`, `J̃_p` the parent body's Jacobian.
//!
//! On the HYOID neck (9 reduced coordinates, 30 full) this needs about half the dot products of
//! the full CRBA restricted to the coupled coordinates, and no `Cᵀ M C` afterwards. It equals
//! `Cᵀ M C` up to round-off (the sums are taken in another order).

use nalgebra::DMatrix;

use crate::model::Model;
use crate::spatial::{SpatialForce, SpatialMotion};

use super::coupling::Coupling;
use super::crba::composite_inertias;
use super::joint::MAX_JOINT_DOFS;
use super::workspace::DynamicsWorkspace;

/// Precomputed structure of the reduced CRBA plus its scratch.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ReducedCrba {
    nr: usize,
    /// Joint j's reduced columns are `columns[col_start[j]..col_start[j + 1]]`, as (reduced
    /// coordinate r, range of `terms`).
    col_start: Vec<usize>,
    columns: Vec<(usize, usize, usize)>,
    /// (local dof d, C entry): `S̃_j[:, r] = Σ C · S_j[:, d]`.
    terms: Vec<(usize, f64)>,
    /// Joint j's parent-body Jacobian has nonzero columns `ancestor_cols[anc_start[j]..]`.
    anc_start: Vec<usize>,
    ancestor_cols: Vec<usize>,
    /// Where each dot product of [`ReducedCrba::compute`] is added, in the order it computes
    /// them: the lower-triangle cell of `M_r` (column-major index) and whether it is a
    /// diagonal cell of the `J̃_pᵀ F_j + F_jᵀ J̃_p` term (which gets the product twice).
    targets: Vec<(usize, bool)>,
    /// Scratch: `S̃` of every joint column (same order as `columns`).
    s_red: Vec<SpatialMotion>,
    /// Scratch: `J̃` of each joint's child body, `nr` columns per joint.
    jacobian: Vec<SpatialMotion>,
}

impl ReducedCrba {
    pub(crate) fn new(model: &Model, coupling: &Coupling) -> Self {
        let nj = model.joints.len();
        let nr = coupling.n_reduced();
        let mut col_start = vec![0];
        let mut columns = Vec::new();
        let mut terms = Vec::new();
        for joint in &model.joints {
            for r in 0..nr {
                let begin = terms.len();
                for (d, &c) in joint.coordinates.iter().enumerate() {
                    for &(i, er, v) in &coupling.entries {
                        if i == c && er == r {
                            terms.push((d, v));
                        }
                    }
                }
                if terms.len() > begin {
                    columns.push((r, begin, terms.len()));
                }
            }
            col_start.push(columns.len());
        }
        // Parent joints (the tree as DynamicsWorkspace::new checks it; lookups guarded).
        let mut body_joint = vec![None; model.bodies.len()];
        let mut parent_joint = vec![None; nj];
        for (j, joint) in model.joints.iter().enumerate() {
            parent_joint[j] = body_joint.get(joint.parent).copied().flatten();
            if let Some(b) = body_joint.get_mut(joint.child) {
                *b = Some(j);
            }
        }
        let mut anc_start = vec![0];
        let mut ancestor_cols = Vec::new();
        for j in 0..nj {
            let mut used = vec![false; nr];
            let mut a = parent_joint[j];
            while let Some(i) = a {
                for &(r, _, _) in &columns[col_start[i]..col_start[i + 1]] {
                    used[r] = true;
                }
                a = parent_joint[i];
            }
            ancestor_cols.extend((0..nr).filter(|&r| used[r]));
            anc_start.push(ancestor_cols.len());
        }
        let cell = |a: usize, b: usize| a.max(b) + a.min(b) * nr;
        let mut targets = Vec::new();
        for j in 0..nj {
            let cols = &columns[col_start[j]..col_start[j + 1]];
            if cols.is_empty() {
                continue;
            }
            for (ai, &(ra, _, _)) in cols.iter().enumerate() {
                for &(rb, _, _) in &cols[..=ai] {
                    targets.push((cell(ra, rb), false));
                }
            }
            for &a in &ancestor_cols[anc_start[j]..anc_start[j + 1]] {
                for &(rb, _, _) in cols {
                    targets.push((cell(a, rb), a == rb));
                }
            }
        }
        ReducedCrba {
            nr,
            targets,
            s_red: vec![SpatialMotion::zero(); columns.len()],
            jacobian: vec![SpatialMotion::zero(); nj * nr],
            col_start,
            columns,
            terms,
            anc_start,
            ancestor_cols,
        }
    }

    /// `M_r(q)` at the positions in `ws` (kinematics valid) into `m_red` (`nr × nr`, checked by
    /// the caller); `ws.composite` is overwritten.
    pub(crate) fn compute(&mut self, ws: &mut DynamicsWorkspace, m_red: &mut DMatrix<f64>) {
        let DynamicsWorkspace {
            joints,
            parent_joint,
            body_inertia,
            joint_kinematics,
            x_ground_body,
            composite,
            ..
        } = ws;
        composite_inertias(joints, body_inertia, x_ground_body, composite);
        let nr = self.nr;
        m_red.fill(0.0);
        let m = m_red.as_mut_slice();
        let mut targets = self.targets.iter();
        let mut f = [SpatialForce::zero(); MAX_JOINT_DOFS];
        for (j, joint) in joints.iter().enumerate() {
            let k = &joint_kinematics[j];
            let cols = self.col_start[j]..self.col_start[j + 1];
            // S̃_j in ground coordinates.
            for (s, &(_, begin, end)) in self.s_red[cols.clone()]
                .iter_mut()
                .zip(&self.columns[cols.clone()])
            {
                let mut sum = SpatialMotion::zero();
                for &(d, c) in &self.terms[begin..end] {
                    sum += k.s_ground[d] * c;
                }
                *s = sum;
            }
            // J̃ of the child body = J̃ of the parent body + S̃_j.
            let (before, rest) = self.jacobian.split_at_mut(j * nr);
            let jac = &mut rest[..nr];
            match parent_joint[j] {
                Some(p) => jac.copy_from_slice(&before[p * nr..(p + 1) * nr]),
                None => jac.fill(SpatialMotion::zero()),
            }
            if cols.is_empty() {
                continue;
            }
            let columns = &self.columns[cols.clone()];
            let s_red = &self.s_red[cols];
            let ic = &composite[joint.child];
            let f = &mut f[..columns.len()];
            for (fb, s) in f.iter_mut().zip(s_red) {
                *fb = ic.mul_motion(s);
            }
            // S̃_jᵀ F_j (symmetric: lower triangle).
            for (ai, sa) in s_red.iter().enumerate() {
                for (fb, &(c, _)) in f[..=ai].iter().zip(targets.by_ref()) {
                    m[c] += sa.dot(fb);
                }
            }
            // J̃_pᵀ F_j + F_jᵀ J̃_p: cell {a, b} gets J̃_p[a]·F[b], the diagonal twice.
            let parent_jac: &[SpatialMotion] = match parent_joint[j] {
                Some(p) => &before[p * nr..(p + 1) * nr],
                None => &[],
            };
            for &a in &self.ancestor_cols[self.anc_start[j]..self.anc_start[j + 1]] {
                let ja = &parent_jac[a];
                for (fb, &(c, diagonal)) in f.iter().zip(targets.by_ref()) {
                    let v = ja.dot(fb);
                    m[c] += if diagonal { v + v } else { v };
                }
            }
            for (jc, &(r, _, _)) in columns.iter().enumerate() {
                jac[r] += s_red[jc];
            }
        }
        m_red.fill_upper_triangle_with_lower_triangle();
    }
}
