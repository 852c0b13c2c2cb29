//! One force generator of the quasi-static elbow: a rigid-tendon Hill muscle frozen at the held
//! angle (its musculotendon length and elbow moment arm do not change during a static hold).

use crate::muscle::hill::{ForceBounds, HillError, HillMuscle};

/// A muscle, or a lumped joint-level actuator, at the held elbow angle.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    /// Hill parameters (F0, l_opt, l_Ts, fibre width, v_max, a_min).
    pub hill: HillMuscle,
    /// Musculotendon length l_MT at the angle (m).
    pub length: f64,
    /// Elbow moment arm −∂l_MT/∂q (m); positive for a flexor.
    pub moment_arm: f64,
}

impl Actuator {
    /// Force bounds at zero speed with fatigue capacity `capacity` = 1 − M_F (1) (eqs. 6, 21).
    pub fn bounds(&self, capacity: f64) -> Result<ForceBounds, HillError> {
        self.hill.bounds(self.length, 0.0, capacity)
    }

    /// Whether the actuator flexes the elbow at the held angle (moment arm > 0).
    pub fn is_flexor(&self) -> bool {
        self.moment_arm > 0.0
    }
}
