//! A user's own OpenSim model as a quasi-static fatigable task (issue 11 item 7; docs/own-model.md):
//! the coordinates a host drives, the others locked, masses at points on bodies, the muscles
//! that share the load by static optimisation with reserves, and their fatigue.
//!
//! * [`TaskConfig`], [`TaskSpec`]: the TOML config as written, and checked against the model;
//! * [`POSTURE_PRESETS`]: named values for the locked coordinates;
//! * [`TaskEngine`]: one instant at a time, then the fatigue over a step (the FMU's engine);
//! * [`TaskError`], [`ConfigError`]: what went wrong, naming the config key and the file.

mod config;
mod engine;
mod error;
mod posture;

pub use config::{
    CRITERION_NAMES, Controlled, ControlledConfig, DEFAULT_MAX_MASS, FatigueConfig, Load,
    LoadConfig, MAX_CONTROLLED, MAX_LOADS, TaskConfig, TaskSpec, criterion_name,
};
pub use engine::{RESERVE_TOLERANCE, TaskEngine, TaskInstant};
pub use error::{ConfigError, TaskError};
pub use posture::{POSTURE_PRESETS, PosturePreset};
