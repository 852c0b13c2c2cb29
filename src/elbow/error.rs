//! Errors of the elbow system: the layer that failed, with its own message.

use thiserror::Error;

use crate::dynamics::DynamicsError;
use crate::fatigue::FatigueError;
use crate::load_sharing::LoadSharingError;
use crate::model::osim::OsimError;
use crate::muscle::hill::HillError;
use crate::muscle::path::PathError;

/// What went wrong in building or running the elbow.
#[derive(Debug, Error)]
pub enum ElbowError {
    /// The model file could not be read.
    #[error(transparent)]
    Osim(#[from] OsimError),
    /// Kinematics or inverse dynamics refused the model or the state.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// A muscle path could not be computed.
    #[error(transparent)]
    Path(#[from] PathError),
    /// A muscle's Hill parameters or state are out of range.
    #[error(transparent)]
    Hill(#[from] HillError),
    /// Load sharing failed.
    #[error(transparent)]
    LoadSharing(#[from] LoadSharingError),
    /// The fatigue model refused a parameter or a step.
    #[error(transparent)]
    Fatigue(#[from] FatigueError),
    /// A setting or input outside its allowed range.
    #[error("elbow: {name} = {value} is outside the allowed range {range}")]
    Setting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: &'static str,
    },
    /// A data file could not be read or written, or holds something it should not.
    #[error("elbow: {file}: {message}")]
    Data {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// Something the model must contain is missing.
    #[error("elbow: the model has no {what} named `{name}`")]
    Missing {
        /// Body, coordinate or muscle.
        what: &'static str,
        /// The name looked for.
        name: String,
    },
}
