//! The generalized forces the actuators must supply for a motion: inverse dynamics less the
//! passive bushing forces, τ_req = ID(q, q̇, q̈; base) − τ_bushing(q, q̇), in full coordinates and
//! reduced onto the independent ones (τ_red = Cᵀ·τ_req). The step's stage 3 and `inspect` both
//! compute it here, so the report shows what the simulator solves for.

use super::{BaseMotion, Coupling, DynamicsError, DynamicsWorkspace, bushing_forces, rnea};
use crate::model::Model;

/// Where [`required_forces`] writes: full-coordinate vectors except `reduced`.
pub struct RequiredForces<'a> {
    /// ID(q, q̇, q̈; base), no external wrench (N·m or N).
    pub inverse_dynamics: &'a mut [f64],
    /// The bushings' generalized forces (N·m or N).
    pub passive: &'a mut [f64],
    /// τ_req = inverse dynamics − passive (N·m or N).
    pub full: &'a mut [f64],
    /// Cᵀ·τ_req on the independent coordinates (N·m or N).
    pub reduced: &'a mut [f64],
}

/// τ_req at (q, q̇, q̈) (full coordinates) under `base`. The bushings go first: they leave their
/// wrenches in `ws.bushing_wrench`, and the inverse dynamics leaves its wrench-free joint forces
/// in `ws.joint_force`, both for the joint reactions later in the step.
#[allow(clippy::too_many_arguments)]
pub fn required_forces(
    model: &Model,
    coupling: &Coupling,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    base: &BaseMotion,
    ws: &mut DynamicsWorkspace,
    out: RequiredForces,
) -> Result<(), DynamicsError> {
    bushing_forces(model, q, qd, ws, out.passive)?;
    rnea(model, q, qd, qdd, base, None, ws, out.inverse_dynamics)?;
    for (t, (id, p)) in out
        .full
        .iter_mut()
        .zip(out.inverse_dynamics.iter().zip(out.passive.iter()))
    {
        *t = id - p;
    }
    coupling.reduce_forces(out.full, out.reduced)
}
