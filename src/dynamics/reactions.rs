//! Joint reaction loads, as OpenSim's `JointReaction` analysis defines them: the force and
//! moment the parent body exerts on the child through the joint, when every force element (muscle
//! point forces at their path points, bushings, gravity/base acceleration) is applied to the
//! bodies and the bodies move with the given accelerations. The load is everything the joint
//! transmits: constraint load plus whatever generalized force the joint itself carries (reserve
//! or PD torques). It is reported at the origin of the joint's child frame B.
//!
//! For the neck, each cervical level is reported in the lower vertebra's frame (the joint's
//! parent body), as a [`SpinalLoad`] with named components.

use nalgebra::Vector3;

use crate::model::Model;
use crate::spatial::SpatialForce;

use super::kinematics::ensure_velocities;
use super::rnea::{check_inputs, free_forces_match, rnea_core, rnea_superposed};
use super::workspace::{DynamicsWorkspace, check_len};
use super::{BaseMotion, DynamicsError};

/// Load on a joint's child from its parent, at the origin of the child joint frame B.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointReaction {
    /// Force on the child, child body axes (N).
    pub force_in_child: Vector3<f64>,
    /// Moment on the child about B's origin, child body axes (N·m).
    pub moment_in_child: Vector3<f64>,
    /// Force on the child, parent body axes (N).
    pub force_in_parent: Vector3<f64>,
    /// Moment on the child about B's origin, parent body axes (N·m).
    pub moment_in_parent: Vector3<f64>,
}

/// A spinal joint load in the lower vertebra's axes (OpenSim: x anterior, y superior, z right),
/// as the load the lower vertebra exerts on the upper one.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpinalLoad {
    /// Axial force along y, positive when the lower vertebra pushes the upper one up
    /// (compression of the joint) (N).
    pub compression: f64,
    /// Force along x on the upper vertebra, positive anterior (N).
    pub anterior_shear: f64,
    /// Force along z on the upper vertebra, positive to the right (N).
    pub lateral_shear: f64,
    /// Moment about z on the upper vertebra, positive in extension (turns x toward y) (N·m).
    pub extension_moment: f64,
    /// Moment about x on the upper vertebra, positive bending to the right (turns y toward z) (N·m).
    pub lateral_bending_moment: f64,
    /// Moment about y on the upper vertebra, positive turning to the left (turns z toward x) (N·m).
    pub axial_moment: f64,
}

impl JointReaction {
    /// The parent-frame load with named spinal components.
    pub fn spinal_load(&self) -> SpinalLoad {
        let f = &self.force_in_parent;
        let m = &self.moment_in_parent;
        SpinalLoad {
            compression: f.y,
            anterior_shear: f.x,
            lateral_shear: f.z,
            extension_moment: m.z,
            lateral_bending_moment: m.x,
            axial_moment: m.y,
        }
    }
}

/// How [`joint_reactions`] gets the joint forces: the caller says which algorithm runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FreeForces {
    /// A full RNEA with the wrenches.
    Recompute,
    /// Superposition on the wrench-free joint forces of the last [`rnea`](super::rnea::rnea) on
    /// the workspace without external wrenches, which the caller ran at exactly this state (the
    /// simulator's inverse dynamics of stage 3, when stage 7 kept its accelerations). Only the
    /// external wrenches' subtree sums are subtracted (the RNEA is linear in them; a few
    /// additions and one transform per joint); the result agrees with a full RNEA to round-off,
    /// not bit for bit. The claim is checked (same bits of q, q̇, q̈ and `base`; the kinematics
    /// clear the stored forces when they recompute) and refused with
    /// [`DynamicsError::StaleFreeForces`] if it does not hold.
    Reuse,
}

/// Reaction at every joint (`out[j]` for joint j) for the motion (q, q̇, q̈) (full vectors) with
/// the seat moving as `base` and the wrenches `f_ext` applied to the bodies (ground coordinates
/// about the ground origin; muscle forces as point forces, bushings), the joint forces found as
/// `free` says. `tau_scratch` receives the generalized forces the joints carry (full vector).
#[allow(clippy::too_many_arguments)]
pub fn joint_reactions(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base: &BaseMotion,
    f_ext: Option<&[SpatialForce]>,
    free: FreeForces,
    ws: &mut DynamicsWorkspace,
    tau_scratch: &mut [f64],
    out: &mut [JointReaction],
) -> Result<(), DynamicsError> {
    check_len("reactions", out.len(), ws.joints.len())?;
    joint_forces(model, q, qd, qdd, base, f_ext, free, ws, tau_scratch)?;
    for (j, r) in out.iter_mut().enumerate() {
        *r = reaction_of(ws, j);
    }
    Ok(())
}

/// The joint forces of [`joint_reactions`] in the workspace, without the reactions, for a caller
/// that reads [`reaction_of`] only at the joints it reports (the simulator's cervical levels).
#[allow(clippy::too_many_arguments)]
pub fn joint_forces(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base: &BaseMotion,
    f_ext: Option<&[SpatialForce]>,
    free: FreeForces,
    ws: &mut DynamicsWorkspace,
    tau_scratch: &mut [f64],
) -> Result<(), DynamicsError> {
    check_inputs(model, ws, [q, qd, qdd, tau_scratch], f_ext)?;
    // Recomputes the kinematics (and so clears the wrench-free forces) if (q, q̇) changed.
    ensure_velocities(ws, q, qd);
    match free {
        FreeForces::Reuse => {
            if !free_forces_match(ws, qdd, base) {
                return Err(DynamicsError::StaleFreeForces);
            }
            rnea_superposed(ws, f_ext, tau_scratch);
        }
        FreeForces::Recompute => rnea_core(ws, qdd, base, f_ext, tau_scratch),
    }
    ws.reactions_superposed = free == FreeForces::Reuse;
    Ok(())
}

/// The reaction at joint `j` from the joint forces of the last `rnea`.
pub fn reaction_of(ws: &DynamicsWorkspace, j: usize) -> JointReaction {
    let joint = &ws.joints[j];
    let f_child = ws.joint_force[j];
    // About B's origin, still in child axes.
    let p_b = joint.x_child_b.translation;
    let moment_child = f_child.moment_about(&p_b);
    let r_parent_child = ws.joint_kinematics[j].x_parent_child.rotation;
    JointReaction {
        force_in_child: f_child.linear,
        moment_in_child: moment_child,
        force_in_parent: r_parent_child * f_child.linear,
        moment_in_parent: r_parent_child * moment_child,
    }
}
