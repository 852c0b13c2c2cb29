//! The fatigable elbow of Michaud et al. 2023 as a quasi-static system: muscles at a fixed
//! flexion angle, a dumbbell at the hand, physiological static optimisation over the one elbow
//! row with 3CCr capacities in F_max (eq. 21), and the static hold until failure (§2.1.3).
//!
//! * [`Actuator`]: one muscle (or a lumped joint-level actuator) at the held angle;
//! * [`lump_two_muscle`]: the 2M joint-level model of §2.6.1 from the seven muscles;
//! * [`ElbowAtAngle`]: the MoBL-ARMS 41 elbow at an angle — moment arms, lengths, the arm's own
//!   gravity moment and the moment per kilogram at the hand's centre of mass;
//! * [`static_hold`]: the hold, step by step, until the available maximum elbow moment falls
//!   below the required one.
//!
//! See docs/elbow.md for the choices and the measured failure times.

mod actuator;
mod arm;
mod error;
mod static_hold;
mod two_muscle;

pub use actuator::Actuator;
pub use arm::{DUMBBELL_SHARE_OF_MVC, ElbowAtAngle, STATIC_HOLD_ANGLE_DEG};
pub use error::ElbowError;
pub use static_hold::{HoldRun, HoldSample, HoldSettings, available_moment, static_hold};
pub use two_muscle::lump_two_muscle;
