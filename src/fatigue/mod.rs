//! Muscle fatigue: three-compartment models (resting / active / fatigued motor units), their
//! exact integration, endurance and recovery, named parameter presets and calibration.
//!
//! Models (docs/fatigue-equations.md):
//! * **3CC**, Xia & Frey-Law 2008, with controller gains LD, LR ([`ThreeCc`]);
//! * **3CCr**, Looft et al. 2018, rest multiplier r and an explicit [`RestRule`] ([`ThreeCcr`]);
//! * **Zhou et al.**, excitation-driven — *this project's reconstruction Z-A*, not the published
//!   equations, which are unavailable ([`ZhouZa`]);
//! * **Liu et al. 2002**, brain-effort driven ([`Liu`]);
//! * **fibre types** A and B with their own compartments (Michaud et al. 2023, [`FibreSplit`]).
//!
//! The core steps one [`MuscleFatigue`] per muscle with [`MuscleFatigue::step_fixed`] (exact
//! for any step, allocation-free; [`FixedStepFatigue`] holds the propagators of its step
//! length) and reads [`MuscleFatigue::capacity`] into F_max (Michaud eq. 21).
//! Two compartments are integrated and the third follows from MA + MR + MF = 1 (see
//! [`Compartments`]). States are never clipped.
//!
//! Units: rates F, R, LD, LR, B in 1/s; time constants and times in s; compartments, targets
//! and capacity as fractions of fresh maximal force (1).

mod affine;
#[cfg(feature = "tools")]
pub mod calibration;
mod compartmental;
mod compartments;
pub mod endurance;
mod error;
mod euler;
mod exact_step;
mod fibre;
mod fixed_step;
mod integrator;
mod liu;
mod model;
mod muscle;
pub mod presets;
mod profile;
mod rhs;
mod rk4;
mod settings;
mod three_cc;
mod zhou;

pub use compartments::{Compartments, SUM_TOLERANCE};
pub use error::FatigueError;
pub use fibre::{DECAY_SHARE_B, FibreSplit};
pub use fixed_step::FixedStepFatigue;
pub use integrator::Integrator;
pub use liu::Liu;
pub use model::FatigueModel;
pub use muscle::{MAX_STEP, MuscleFatigue};
pub use profile::{Sample, Simulation, TargetProfile, first_failure, simulate};
pub use settings::{FatigueModelKind, FatigueSettings, RestRuleKind};
pub use three_cc::{
    MAX_GAIN, MAX_RATE, MAX_REST_MULTIPLIER, MIN_GAIN, RestRule, ThreeCc, ThreeCcr,
};
pub use zhou::{MAX_TIME_CONSTANT, MIN_TIME_CONSTANT, ZhouZa};
