//! The fatigable elbow of Michaud et al. 2023: the MoBL-ARMS 41 elbow at the paper's posture,
//! a dumbbell at the hand, physiological static optimisation over the one elbow row with 3CCr
//! capacities in F_max (eq. 21), the 2M, 7M and 14M models, their calibration on a (synthetic)
//! subject, the static hold until failure (§2.1.3) and the hammer-curl training session
//! (§2.1.2).
//!
//! * [`Actuator`]: one muscle (or a lumped or fibre-group actuator) at one instant;
//! * [`ElbowArm`], [`ElbowAtAngle`]: the arm at any angle, or frozen at one;
//! * [`OneRowSharing`]: static optimisation over the one elbow row in closed form;
//! * [`ElbowModel`]: 2M, 7M or 14M with k1 (eq. 14) and k2 (eq. 16), and its fatigue models;
//! * [`calibration`]: k1, k2, and (tools feature) group B's fit;
//! * [`SyntheticSubject`]: the subject of `data/subjects/michaud2023-synthetic/`;
//! * [`static_hold`]: the hold, step by step, until the available maximum elbow moment falls
//!   below the required one;
//! * [`ElbowStepper`]: the elbow one instant at a time, load and angle set by the caller (the
//!   ElbowFatigue FMU);
//! * [`training_session`]: 3 cycles × 3 sets × 10 curls with rests and MVCs.
//!
//! See docs/elbow.md for the choices and the measured results.

mod actuator;
mod arm;
pub mod calibration;
mod error;
mod model;
mod one_row_sharing;
mod session;
mod static_hold;
mod stepper;
#[cfg(feature = "tools")]
mod study;
mod subject;
mod two_muscle;

pub use actuator::Actuator;
pub use arm::{
    ArmState, DUMBBELL_SHARE_OF_MVC, ElbowArm, ElbowAtAngle, ElbowReaction, STATIC_HOLD_ANGLE_DEG,
};
pub use error::ElbowError;
pub use model::{ElbowModel, ModelKind, scaled_moment_arm, split_fibre_groups};
pub use one_row_sharing::OneRowSharing;
pub use session::{
    SessionPhase, SessionProtocol, SessionRun, SessionSample, SessionSettings, training_session,
};
pub use static_hold::{
    ElbowSharing, HoldRun, HoldSample, HoldSettings, available_moment, elbow_sharing, fatigue_rate,
    static_hold,
};
pub use stepper::{
    ElbowInstant, ElbowStepper, MICHAUD_2023_FATIGUE, MICHAUD_2023_GROUP_B, MICHAUD_2023_K1_K2,
    michaud2023_model,
};
#[cfg(feature = "tools")]
pub use study::{CalibratedModels, calibrate_models, mvc0_series};
pub use subject::{Mvc0Sample, SubjectParameters, SyntheticSubject, michaud2023_synthetic_dir};
pub use two_muscle::{lump_two_muscle, lump_two_muscle_by};
