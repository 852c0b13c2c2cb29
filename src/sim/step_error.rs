//! Why an internal step failed: the stage and the error of the part that failed, typed, so a
//! caller can tell a solver that did not converge from a state that became non-finite. The
//! simulator reports it as [`super::SimError::StepFailed`] with the step's time.

use thiserror::Error;

use crate::control::ControlLengthError;
use crate::dynamics::DynamicsError;
use crate::fatigue::FatigueError;
use crate::load_sharing::LoadSharingError;
use crate::muscle::hill::HillError;
use crate::muscle::path::PathError;

/// The stages of the step, in order, as the errors name them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// Full coordinates and rates from the reduced state.
    Coordinates,
    /// 2. PD posture control.
    Control,
    /// 3. Inverse dynamics and the passive forces.
    InverseDynamics,
    /// 4. Muscle paths.
    MusclePaths,
    /// 4. Muscle force bounds.
    MuscleBounds,
    /// 5. Load sharing.
    LoadSharing,
    /// 5. The reserves reported per coordinate.
    UnmetTorque,
    /// 6. Activation and fatigue.
    Fatigue,
    /// 7. Forward dynamics.
    ForwardDynamics,
    /// 8. Joint reactions with the force elements applied.
    JointReactions,
    /// 8. Net intersegmental loads.
    NetLoads,
    /// 9. Integration.
    Integration,
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Stage::Coordinates => "coordinates",
            Stage::Control => "control",
            Stage::InverseDynamics => "inverse dynamics",
            Stage::MusclePaths => "muscle paths",
            Stage::MuscleBounds => "muscle bounds",
            Stage::LoadSharing => "load sharing",
            Stage::UnmetTorque => "unmet torque",
            Stage::Fatigue => "fatigue",
            Stage::ForwardDynamics => "forward dynamics",
            Stage::JointReactions => "joint reactions",
            Stage::NetLoads => "net intersegmental loads",
            Stage::Integration => "integration",
        })
    }
}

/// An internal step that could not be completed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum StepError {
    /// The multibody dynamics (coupling, bushings, RNEA, mass matrix, reactions, integration).
    #[error("{stage}: {source}")]
    Dynamics {
        /// Where.
        stage: Stage,
        /// What.
        source: DynamicsError,
    },
    /// The PD controller was given slices of the wrong length.
    #[error("{0}")]
    Control(#[from] ControlLengthError),
    /// The muscle path model.
    #[error("{stage}: {source}")]
    Path {
        /// Where.
        stage: Stage,
        /// What.
        source: PathError,
    },
    /// A muscle's fibre state or force bounds.
    #[error("muscle bounds: {0}")]
    Bounds(#[from] HillError),
    /// The load-sharing solver.
    #[error("{0}")]
    LoadSharing(#[from] LoadSharingError),
    /// A muscle's fatigue compartments.
    #[error("fatigue of {muscle}: {source}")]
    Fatigue {
        /// The muscle's name.
        muscle: String,
        /// What.
        source: FatigueError,
    },
    /// The integrated state has a NaN or an infinity.
    #[error("the state became non-finite")]
    NonFinite,
}

/// Tags a dynamics error with its stage.
pub(super) fn dynamics(stage: Stage) -> impl FnOnce(DynamicsError) -> StepError {
    move |source| StepError::Dynamics { stage, source }
}

/// Tags a path error with its stage.
pub(super) fn path(stage: Stage) -> impl FnOnce(PathError) -> StepError {
    move |source| StepError::Path { stage, source }
}
