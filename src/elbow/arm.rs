//! The MoBL-ARMS 41 elbow (the 7M muscles of `model::elbow`) frozen at one flexion angle: what a
//! static hold needs from the path model and the multibody dynamics, computed once.

use nalgebra::Vector3;

use super::actuator::Actuator;
use super::error::ElbowError;
use super::static_hold::available_moment;
use crate::dynamics::{BaseMotion, DynamicsWorkspace, forward_kinematics_positions, rnea};
use crate::model::Model;
use crate::model::elbow::{ArmPosture, ELBOW_FLEXION, mobl_elbow};
use crate::muscle::hill::HillMuscle;
use crate::muscle::path::{PathWorkspace, muscle_paths};
use crate::spatial::SpatialForce;

/// Elbow flexion of the static hold (deg) (Michaud et al. 2023 §2.1.3).
pub const STATIC_HOLD_ANGLE_DEG: f64 = 50.0;

/// Dumbbell as a share of the subject's maximal force (1) (Michaud et al. 2023 §2.1.2: 65 %).
pub const DUMBBELL_SHARE_OF_MVC: f64 = 0.65;

/// The body whose centre of mass carries the dumbbell (the paper's Fig. 2).
const HAND: &str = "hand";

/// The elbow at one angle, the other coordinates locked.
#[derive(Debug, Clone)]
pub struct ElbowAtAngle {
    /// Elbow flexion (rad).
    pub angle: f64,
    /// The seven muscles at the angle, in the model's order.
    pub muscles: Vec<Actuator>,
    /// Elbow moment the actuators must supply against the forearm's and hand's own weight, at
    /// rest (N·m) (RNEA with zero speed and acceleration; flexion positive).
    pub gravity_moment: f64,
    /// Elbow moment per kilogram held at the hand's centre of mass, in the model's gravity
    /// (N·m/kg) (RNEA with the load as the only force).
    pub moment_per_kg: f64,
}

impl ElbowAtAngle {
    /// The MoBL-ARMS 41 seven-muscle elbow at flexion `angle` (rad), in [0, 2.269], the other
    /// coordinates at the paper's posture ([`ArmPosture::MICHAUD_2023`]).
    pub fn mobl(angle: f64) -> Result<Self, ElbowError> {
        Self::mobl_in(angle, &ArmPosture::MICHAUD_2023)
    }

    /// As [`ElbowAtAngle::mobl`], the other coordinates at `posture`.
    pub fn mobl_in(angle: f64, posture: &ArmPosture) -> Result<Self, ElbowError> {
        if !(0.0..=2.269).contains(&angle) {
            return Err(ElbowError::Setting {
                name: "elbow angle",
                value: angle,
                range: "[0, 2.269] rad",
            });
        }
        let (mut model, _report) = mobl_elbow()?;
        posture
            .apply(&mut model)
            .map_err(|name| ElbowError::Missing {
                what: "coordinate",
                name: name.to_string(),
            })?;
        Self::from_model(&model, angle)
    }

    /// `model` (with `elbow_flexion` and a `hand` body) at elbow flexion `angle` (rad).
    pub fn from_model(model: &Model, angle: f64) -> Result<Self, ElbowError> {
        let elbow = model
            .coordinate_index(ELBOW_FLEXION)
            .ok_or_else(|| ElbowError::Missing {
                what: "coordinate",
                name: ELBOW_FLEXION.to_string(),
            })?;
        let hand = model.body_index(HAND).ok_or_else(|| ElbowError::Missing {
            what: "body",
            name: HAND.to_string(),
        })?;
        let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
        q[elbow] = angle;
        let zero = vec![0.0; q.len()];
        let mut ws = DynamicsWorkspace::new(model)?;
        let mut pws = PathWorkspace::new(model, &ws, None)?;
        muscle_paths(model, &q, &zero, &mut ws, &mut pws)?;
        let mut muscles = Vec::with_capacity(model.muscles.len());
        for (i, m) in model.muscles.iter().enumerate() {
            muscles.push(Actuator {
                hill: HillMuscle::from_muscle(m)?,
                length: pws.length[i],
                moment_arm: pws.moment_arm[(i, elbow)],
            });
        }

        let mut tau = vec![0.0; q.len()];
        rnea(
            model,
            &q,
            &zero,
            &zero,
            &BaseMotion::at_rest(model.gravity),
            None,
            &mut ws,
            &mut tau,
        )?;
        let gravity_moment = tau[elbow];

        // One kilogram at the hand's centre of mass under the model's gravity, and nothing else.
        forward_kinematics_positions(model, &q, &mut ws)?;
        let com = ws.x_ground_body[hand].transform_point(&model.bodies[hand].com);
        let mut f_ext = vec![SpatialForce::zero(); ws.n_bodies()];
        f_ext[hand] = SpatialForce::from_point_force(&com, &model.gravity);
        rnea(
            model,
            &q,
            &zero,
            &zero,
            &BaseMotion::at_rest(Vector3::zeros()),
            Some(&f_ext),
            &mut ws,
            &mut tau,
        )?;
        Ok(ElbowAtAngle {
            angle,
            muscles,
            gravity_moment,
            moment_per_kg: tau[elbow],
        })
    }

    /// MVC: the largest elbow flexion moment of fresh `actuators` at this angle (N·m), flexors at
    /// full activation and extensors passive (the paper's eq. 9).
    pub fn mvc(actuators: &[Actuator]) -> Result<f64, ElbowError> {
        let bounds = actuators
            .iter()
            .map(|a| a.bounds(1.0))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(available_moment(actuators, &bounds))
    }

    /// Dumbbell mass (kg) whose weight at the hand is `share` of what the fresh `actuators` can
    /// pull at the hand: the MVC less the arm's own gravity moment, as a rope at the hand would
    /// measure it (the paper chose the dumbbell from the rope's force, §2.1.2).
    pub fn dumbbell_mass(&self, actuators: &[Actuator], share: f64) -> Result<f64, ElbowError> {
        let pull = Self::mvc(actuators)? - self.gravity_moment;
        if !(pull > 0.0 && self.moment_per_kg > 0.0) {
            return Err(ElbowError::Setting {
                name: "MVC less the arm's gravity moment (N·m)",
                value: pull,
                range: "(0, inf) with a flexion moment per kilogram at the hand",
            });
        }
        Ok(share * pull / self.moment_per_kg)
    }

    /// Elbow moment required to hold `mass` (kg) at the hand (N·m).
    pub fn required_moment(&self, mass: f64) -> f64 {
        self.gravity_moment + mass * self.moment_per_kg
    }
}
