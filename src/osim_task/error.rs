//! Errors of a user's OpenSim task: the layer that failed, with its own message.

use thiserror::Error;

use crate::dynamics::DynamicsError;
use crate::fatigue::FatigueError;
use crate::load_sharing::LoadSharingError;
use crate::model::UnappliedForcesError;
use crate::model::osim::OsimError;
use crate::muscle::hill::HillError;
use crate::muscle::path::PathError;

/// A config key that is missing, unknown, of the wrong type or out of range, against the model.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{file}: {key}: {message} (allowed: {allowed})")]
pub struct ConfigError {
    /// The config file.
    pub file: String,
    /// The key, as written in the file (`controlled[0].coordinate`, `locked.r_shoulder_elev`).
    pub key: String,
    /// What is wrong.
    pub message: String,
    /// What the key accepts.
    pub allowed: String,
}

/// What went wrong in building or running a task.
#[derive(Debug, Error)]
pub enum TaskError {
    /// The config is not valid TOML, or not valid against the model.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// The model file could not be read (the reader names the element, its name and line).
    #[error(transparent)]
    Osim(#[from] OsimError),
    /// The model carries forces the task would not apply (class, name and line of the first).
    #[error("{0}; in a task config, list the muscles to use (key `muscles`)")]
    Unapplied(#[from] UnappliedForcesError),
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
    /// An input or step outside its allowed range.
    #[error("task: {name} = {value} is outside the allowed range {range}")]
    Input {
        /// The input.
        name: String,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: String,
    },
}
