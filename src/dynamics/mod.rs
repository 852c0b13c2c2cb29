//! Multibody dynamics of the neck on a moving seat: forward kinematics, recursive Newton–Euler
//! inverse dynamics with joint reactions, the composite-rigid-body mass matrix, exact reduced
//! coordinates for linear couplers, CRBA + Cholesky forward dynamics, bushing forces and
//! semi-implicit Euler integration.
//!
//! All algorithms are free functions over `(&Model, …, &mut DynamicsWorkspace)`; the workspace
//! is sized in [`DynamicsWorkspace::new`] and nothing allocates afterwards. Vectors of
//! generalized coordinates are "full" (every model coordinate, in model order) unless named
//! `_red`/`_reduced` ([`Coupling`]).
//!
//! Conventions: spatial vectors as in [`crate::spatial`]; body quantities in body coordinates;
//! external wrenches in ground coordinates about the ground origin, indexed by body.

pub mod bushing;
mod bushing_model;
pub mod cholesky;
pub mod coordinate_limit;
pub mod coupling;
pub mod crba;
pub mod forward;
pub mod generalized;
pub mod integrate;
pub mod joint;
pub mod kinematics;
pub mod reactions;
mod reduced_crba;
pub mod required;
pub mod rnea;
pub mod workspace;

use nalgebra::Vector3;
use thiserror::Error;

pub use bushing::bushing_forces;
pub use coordinate_limit::{CoordinateLimit, CoordinateLimits, stable_frequency};
pub use coupling::{CoordinateRole, Coupling, CouplingMode};
pub use crba::crba;
pub use forward::ReducedDynamics;
pub use generalized::generalized_forces;
pub use integrate::semi_implicit_euler;
pub use kinematics::{forward_kinematics, forward_kinematics_positions};
pub use reactions::{
    FreeForces, JointReaction, SpinalLoad, joint_forces, joint_reactions, reaction_of,
};
pub use required::{RequiredForces, required_forces};
pub use rnea::rnea;
pub use workspace::DynamicsWorkspace;

/// Motion of the ground frame (the aircraft seat) relative to an inertial frame, in ground axes.
///
/// The dynamics are written in an inertial frame that momentarily coincides with the seat frame
/// and moves with the seat origin's velocity at that instant. Such a frame is inertial (Newton's
/// laws are invariant under a constant-velocity change of frame), so at that instant the base
/// has spatial velocity `(ω, 0)` and spatial acceleration `(α, a_O)`, and every body's velocity
/// and acceleration follow exactly from the tree recursion; the Coriolis and centripetal effects
/// of the rotating seat come out of the velocity-product terms `v × v_J` and `v ×* I v`. Gravity
/// acts on every body as `m g` at its centre of mass, which is exactly the effect of an extra
/// base acceleration `−g` (Featherstone's trick), so the base acceleration is `(α, a_O − g)`,
/// and `a_O − g` is the specific force an accelerometer fixed to the seat reads. Nothing is
/// linearized; the only requirement is that ω, α and the specific force describe the same
/// instant as (q, q̇).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseMotion {
    /// Angular velocity of the seat, ground axes (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// Angular acceleration of the seat, ground axes (rad/s²).
    pub angular_acceleration: Vector3<f64>,
    /// Specific force at the ground origin: its acceleration minus gravity, ground axes (m/s²)
    /// (on a seat at rest on Earth this is `−g`, pointing up).
    pub specific_force: Vector3<f64>,
}

impl BaseMotion {
    /// A seat at rest in the gravity field `gravity` (m/s²) (ground axes).
    pub fn at_rest(gravity: Vector3<f64>) -> Self {
        BaseMotion {
            angular_velocity: Vector3::zeros(),
            angular_acceleration: Vector3::zeros(),
            specific_force: -gravity,
        }
    }
}

/// Errors of the dynamics: what was wrong and where.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DynamicsError {
    /// The model's tree cannot be handled.
    #[error("model topology: {0}")]
    Topology(String),
    /// A joint the dynamics cannot represent.
    #[error("joint '{joint}': {reason}")]
    UnsupportedJoint {
        /// Joint name.
        joint: String,
        /// What is unsupported.
        reason: String,
    },
    /// A coupler that cannot be reduced exactly.
    #[error("coupler '{coupler}': {reason}")]
    UnsupportedCoupler {
        /// Coupler name.
        coupler: String,
        /// What is unsupported.
        reason: String,
    },
    /// A bushing with invalid data.
    #[error("bushing '{bushing}': {reason}")]
    Bushing {
        /// Bushing name.
        bushing: String,
        /// What is wrong.
        reason: String,
    },
    /// A vector or matrix of the wrong size.
    #[error("{what} has length {got}, expected {expected}")]
    Dimension {
        /// Which argument.
        what: &'static str,
        /// Length required.
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// The (reduced) mass matrix is not positive definite.
    #[error("mass matrix is not positive definite: pivot {pivot} at reduced coordinate {index}")]
    NotPositiveDefinite {
        /// Row of the failing pivot.
        index: usize,
        /// Its value.
        pivot: f64,
    },
    /// A setting the dynamics cannot run with, with the bound it breaks.
    #[error("{0}")]
    Unstable(String),
    /// [`FreeForces::Reuse`] was asked for, but the workspace's last wrench-free RNEA ran at
    /// another state (q, q̇, q̈ or base motion) or none has run since the kinematics changed.
    #[error(
        "joint reactions: the wrench-free joint forces to reuse are not those of this state \
         (run rnea without external wrenches at the same q, qd, qdd and base motion first, or \
         use FreeForces::Recompute)"
    )]
    StaleFreeForces,
}
