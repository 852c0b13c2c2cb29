//! One force generator of the elbow: a rigid-tendon Hill muscle at one instant (its musculotendon
//! length, lengthening speed and elbow moment arm; during a static hold they do not change).

use crate::muscle::hill::{ForceBounds, HillError, HillMuscle};

/// A muscle, or a lumped joint-level actuator, at the held elbow angle.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    /// Hill parameters (F0, l_opt, l_Ts, fibre width, v_max, a_min).
    pub hill: HillMuscle,
    /// Musculotendon length l_MT at the angle (m).
    pub length: f64,
    /// Musculotendon lengthening speed dl_MT/dt (m/s) (0 in a static hold).
    pub speed: f64,
    /// Elbow moment arm −∂l_MT/∂q (m); positive for a flexor.
    pub moment_arm: f64,
}

impl Actuator {
    /// Force bounds at the actuator's length and speed with fatigue capacity `capacity` =
    /// 1 − M_F (1) (eqs. 6, 7, 21).
    pub fn bounds(&self, capacity: f64) -> Result<ForceBounds, HillError> {
        self.hill.bounds(self.length, self.speed, capacity)
    }

    /// f_L + f_PE at the actuator's length (1), pennation left out as in the paper's eq. 13.
    pub fn isometric_force_length(&self) -> Result<f64, HillError> {
        let kin = self.hill.fibre_kinematics(self.length, 0.0)?;
        let b = self.hill.force_bounds(&kin, 1.0)?;
        let scale = self.hill.max_isometric_force * kin.cos_pennation;
        Ok((b.active_max + b.passive) / scale)
    }

    /// Whether the actuator flexes the elbow at the held angle (moment arm > 0).
    pub fn is_flexor(&self) -> bool {
        self.moment_arm > 0.0
    }
}
