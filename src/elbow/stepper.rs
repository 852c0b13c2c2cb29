//! The elbow stepped one instant at a time, for a host that sets the hand load and the elbow
//! angle as it goes (the ElbowFatigue FMU): quasi-static, as the paper's static hold (§2.1.3).
//! At each instant: the required elbow moment of the forearm's and hand's weight and the load at
//! the hand (inverse dynamics at rest), each actuator's force bounds with its 3CCr capacity
//! (eq. 21), static optimisation over the one elbow row, the activations (eq. 8); then
//! [`ElbowStepper::advance`] moves the fatigue compartments over a step with those activations
//! as the target loads — the same order as [`static_hold`](super::static_hold), so a held load
//! at a fixed angle gives its numbers.
//!
//! The arm should be tabulated ([`ElbowArm::tabulate`]): then an instant costs microseconds,
//! not the path model's milliseconds.

use super::arm::{ElbowArm, ElbowReaction};
use super::error::ElbowError;
use super::model::{ElbowModel, ModelKind};
use super::static_hold::{ElbowSharing, available_moment, elbow_sharing};
use crate::fatigue::presets::find_preset;
use crate::fatigue::{FatigueModel, FixedStepFatigue, MuscleFatigue, ThreeCcr};
use crate::load_sharing::Criterion;
use crate::muscle::hill::ForceBounds;

/// One instant of the elbow.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ElbowInstant {
    /// Elbow flexion (rad).
    pub angle: f64,
    /// Mass held at the hand's centre of mass (kg).
    pub load: f64,
    /// Elbow flexion moment the actuators must supply (N·m).
    pub required: f64,
    /// Available maximum elbow flexion moment: flexors at their fatigued F_max, extensors
    /// passive (eq. 9 with eq. 21) (N·m).
    pub available: f64,
    /// Moment the reserve actuator carries (N·m): non-zero only when the muscles cannot.
    pub reserve: f64,
    /// Actuator forces (N).
    pub force: Vec<f64>,
    /// The seven muscles' forces (N) ([`ElbowModel::muscle_forces`]).
    pub muscle_force: Vec<f64>,
    /// The elbow joint's reaction with those forces along the model's paths, the forearm's and
    /// hand's weight and the load.
    pub reaction: ElbowReaction,
    /// Activations (1), relative to the fresh actuator.
    pub activation: Vec<f64>,
    /// MA, MR, MF per actuator (1), before this instant's step.
    pub compartments: Vec<[f64; 3]>,
}

impl ElbowInstant {
    /// Whether the task fails at this instant: the available moment is below the required one
    /// (the hold's failure, §3.1).
    pub fn failed(&self) -> bool {
        self.available < self.required
    }
}

/// An elbow model on an arm, its fatigue state and its last instant.
#[derive(Debug)]
pub struct ElbowStepper {
    arm: ElbowArm,
    model: ElbowModel,
    sharing: ElbowSharing,
    fatigue: Vec<MuscleFatigue>,
    /// The fatigue models prepared for the last step length (a host's steps are mostly equal).
    fixed: Vec<FixedStepFatigue>,
    bounds: Vec<ForceBounds>,
    last: ElbowInstant,
}

impl ElbowStepper {
    /// `model` on `arm`, rested, evaluated at `angle` (rad) with `load` (kg) at the hand.
    pub fn new(
        mut arm: ElbowArm,
        model: ElbowModel,
        angle: f64,
        load: f64,
    ) -> Result<Self, ElbowError> {
        let probe = model.actuators(&arm.state(angle, 0.0, 0.0)?.muscles)?;
        let n = probe.len();
        if model.fatigue.len() != n {
            return Err(ElbowError::Setting {
                name: "number of fatigue models",
                value: model.fatigue.len() as f64,
                range: "one per actuator",
            });
        }
        let sharing = elbow_sharing(&probe, &model.fatigue, model.criterion)?;
        let fatigue = model.fatigue.iter().map(MuscleFatigue::rested).collect();
        let mut s = ElbowStepper {
            arm,
            model,
            sharing,
            fatigue,
            fixed: Vec::new(),
            bounds: vec![ForceBounds::default(); n],
            last: ElbowInstant::default(),
        };
        s.evaluate(angle, load)?;
        Ok(s)
    }

    /// The model.
    pub fn model(&self) -> &ElbowModel {
        &self.model
    }

    /// The last instant evaluated.
    pub fn last(&self) -> &ElbowInstant {
        &self.last
    }

    /// Each actuator's fatigue state.
    pub fn fatigue(&self) -> &[MuscleFatigue] {
        &self.fatigue
    }

    /// Replaces the fatigue states (one per actuator); the last instant is not re-evaluated.
    pub fn set_fatigue(&mut self, fatigue: &[MuscleFatigue]) -> Result<(), ElbowError> {
        if fatigue.len() != self.fatigue.len() {
            return Err(ElbowError::Setting {
                name: "number of fatigue states",
                value: fatigue.len() as f64,
                range: "one per actuator",
            });
        }
        self.fatigue.copy_from_slice(fatigue);
        Ok(())
    }

    /// Evaluates the instant at elbow flexion `angle` (rad), in [0, 2.269], with `load` (kg),
    /// >= 0, at the hand, with the present fatigue.
    pub fn evaluate(&mut self, angle: f64, load: f64) -> Result<&ElbowInstant, ElbowError> {
        self.arm.set_dumbbell(load)?;
        let state = self.arm.state(angle, 0.0, 0.0)?;
        let actuators = self.model.actuators(&state.muscles)?;
        for ((b, a), m) in self.bounds.iter_mut().zip(&actuators).zip(&self.fatigue) {
            *b = a.bounds(m.capacity().clamp(0.0, 1.0))?;
        }
        let available = available_moment(&actuators, &self.bounds);
        let p = self.sharing.problem_mut();
        for (i, (a, b)) in actuators.iter().zip(&self.bounds).enumerate() {
            p.moment_arms[(0, i)] = a.moment_arm;
            // a = 0 is allowed, as in the paper's eq. 6 (F_min is the passive force).
            p.f_min[i] = b.passive;
            p.f_max[i] = b.f_max;
        }
        p.tau[0] = state.required;
        let solution = self.sharing.solve()?;
        let last = &mut self.last;
        last.angle = angle;
        last.load = load;
        last.required = state.required;
        last.available = available;
        last.reserve = solution.reserve[0];
        last.force.clear();
        last.force.extend(solution.force.iter().copied());
        self.model
            .muscle_forces(&state.muscles, &last.force, &mut last.muscle_force);
        last.reaction = self.arm.reaction(angle, load, &last.muscle_force)?;
        last.activation.clear();
        last.activation.extend(
            self.bounds
                .iter()
                .zip(&last.force)
                .map(|(b, &f)| b.activation(f)),
        );
        last.compartments.clear();
        last.compartments.extend(
            self.fatigue
                .iter()
                .map(|m| [m.active(), m.resting(), m.fatigued()]),
        );
        Ok(&self.last)
    }

    /// Advances the fatigue over `dt` (s), > 0, with the last instant's activations as the
    /// target loads (the previous instant's activations set this step's TL, as in the paper).
    pub fn advance(&mut self, dt: f64) -> Result<(), ElbowError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ElbowError::Setting {
                name: "fatigue step dt (s)",
                value: dt,
                range: "(0, inf)",
            });
        }
        if self.fixed.first().is_none_or(|f| f.step() != dt) {
            self.fixed = self
                .model
                .fatigue
                .iter()
                .map(|m| FixedStepFatigue::new(*m, dt))
                .collect::<Result<_, _>>()?;
        }
        for ((m, f), &a) in self
            .fatigue
            .iter_mut()
            .zip(&self.fixed)
            .zip(&self.last.activation)
        {
            m.step_fixed(f, a)?;
        }
        Ok(())
    }
}

/// The calibration of docs/elbow.md on the synthetic subject (`cargo run --release --example
/// elbow_study`; tests/elbow_stepper.rs checks these against `calibrate_models`): k1 (eq. 14) and
/// k2 (eq. 16) of 2M, 7M and 14M, in that order.
pub const MICHAUD_2023_K1_K2: [(f64, f64); 3] = [
    (0.507_631_77, 0.617_854_47),
    (0.59, 0.929_155_29),
    (0.59, 0.929_155_29),
];

/// F, R, r fitted for 2M and 7M: the subject's to 1e-9 relative (docs/elbow.md) (1/s, 1/s, 1).
pub const MICHAUD_2023_FATIGUE: (f64, f64, f64) = (0.0097, 0.00094, 15.0);

/// 14M's share of F0 in group A, φ = 1 − 0.9·%decay (eq. 22) (1), and group B's fitted F_B
/// (1/s) and r_B (1) (docs/elbow.md; R_B is the paper's, preset `michaud-2023-group-b`).
pub const MICHAUD_2023_GROUP_B: (f64, f64, f64) = (0.582_036_74, 0.023_867_04, 7.677_822_32);

/// A 3CCr preset by name.
fn three_ccr(name: &str) -> Result<ThreeCcr, ElbowError> {
    match find_preset(name)?.model {
        FatigueModel::ThreeCcr(p) => Ok(p),
        _ => Err(ElbowError::Missing {
            what: "3CCr preset",
            name: name.to_string(),
        }),
    }
}

/// The calibrated model `kind` on `arm` (2M and 7M with `fatigue` for every actuator; 14M with
/// the paper's group A and the fitted group B), with `criterion`, or the paper's (Σ F² for 2M
/// and 7M, eq. 24 for 14M) when `None`. The 14M's φ is [`MICHAUD_2023_GROUP_B`]'s whatever
/// `kind` carries.
pub fn michaud2023_model(
    arm: &mut ElbowArm,
    kind: ModelKind,
    fatigue: ThreeCcr,
    criterion: Option<Criterion>,
) -> Result<ElbowModel, ElbowError> {
    let hold = super::arm::STATIC_HOLD_ANGLE_DEG.to_radians();
    let flexor: Vec<bool> = arm
        .state(hold, 0.0, 0.0)?
        .muscles
        .iter()
        .map(|a| a.is_flexor())
        .collect();
    let j0 = arm.moment_arms_at_extension()?;
    let (fraction_a, f_b, r_b) = MICHAUD_2023_GROUP_B;
    let (k, kind, a, b, paper) = match kind {
        ModelKind::TwoMuscle => (0, kind, fatigue, None, Criterion::SumForceSquared),
        ModelKind::SevenMuscle => (1, kind, fatigue, None, Criterion::SumForceSquared),
        ModelKind::FourteenMuscle { .. } => {
            let mut b = three_ccr("michaud-2023-group-b")?;
            b.base.fatigue_rate = f_b;
            b.rest_multiplier = r_b;
            (
                2,
                ModelKind::FourteenMuscle { fraction_a },
                three_ccr("michaud-2023-group-a")?,
                Some(b),
                Criterion::FatigueWeighted,
            )
        }
    };
    let (k1, k2) = MICHAUD_2023_K1_K2[k];
    ElbowModel::new(kind, k1, k2, j0, flexor, a, b, criterion.unwrap_or(paper))
}
