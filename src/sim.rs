//! The [`Simulator`]: one neck model, its [`State`], and the step pipeline (see the crate docs):
//! `sim/pipeline.rs` holds the stages, each owned by the part it runs on, and `Pipeline::step`
//! runs them in order; an internal step that fails says which stage and why ([`StepError`]).
//!
//! This is the only type the FMI layer talks to. Its interface (the [`Inputs`], [`Parameters`],
//! [`Outputs`] and [`State`] types and the methods of [`Simulator`]) is the contract between the
//! core and `src/fmi/`; the FMI variable table is generated from it.

use std::sync::Arc;
use std::time::Instant;

use nalgebra::Vector3;
use thiserror::Error;

use crate::dynamics::CouplingMode;
use crate::fatigue::{FatigueError, FatigueSettings, MuscleFatigue};
use crate::load_sharing::Criterion;
use crate::model::Model;
use crate::model::pilot::{self, Helmet, PilotError, PilotSettings, PosturePreset, PostureTarget};
use crate::range::{Num, OutOfRange, check_range};

mod outputs;
mod parameter_table;
mod pipeline;
mod step_error;

pub use outputs::{ANGLES, AXES, Extent, Output, OutputLayout, OutputSpec, Outputs, Value};
pub use parameter_table::{CodedField, INPUT_TABLE, PARAMETER_TABLE, ParameterField, RealField};
use pipeline::{NoClock, Observed, Pipeline, StageClock};
pub use step_error::{Stage, StepError};

/// The thresholds of [`Outputs::posture_held`] on the unmet torque, owned by the load sharing.
pub use crate::load_sharing::coordinate_rows::{POSTURE_UNMET_ALLOWANCE, POSTURE_UNMET_FRACTION};

/// Names of the 8 cervical levels, top to bottom, as the outputs are numbered.
pub const CERVICAL_LEVELS: [&str; 8] = [
    "skull_C1", "C1_C2", "C2_C3", "C3_C4", "C4_C5", "C5_C6", "C6_C7", "C7_T1",
];

/// Errors of the simulation core. Each names the variable or element and the allowed range.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// An input or parameter outside its allowed range, or not finite.
    #[error(
        "{name} = {} is outside the allowed range [{}, {}]{unit}",
        Num(*.value),
        Num(*.min),
        Num(*.max)
    )]
    OutOfRange {
        /// Variable name as in the FMU.
        name: String,
        /// The rejected value.
        value: f64,
        /// Lower bound.
        min: f64,
        /// Upper bound.
        max: f64,
        /// Unit, with a leading space, or empty.
        unit: String,
    },
    /// The model cannot be simulated as given.
    #[error("model error: {0}")]
    Model(String),
    /// A step could not be completed (solver failure, non-finite state).
    #[error("step failed at t = {time} s: {reason}")]
    StepFailed {
        /// Simulation time at the start of the failed internal step (s).
        time: f64,
        /// What went wrong.
        reason: String,
    },
    /// A saved state does not fit this simulator.
    #[error("state does not fit this model: {0}")]
    BadState(String),
}

impl From<OutOfRange> for SimError {
    fn from(e: OutOfRange) -> Self {
        SimError::OutOfRange {
            name: e.name,
            value: e.value,
            min: e.min,
            max: e.max,
            unit: e.unit,
        }
    }
}

impl From<PilotError> for SimError {
    fn from(e: PilotError) -> Self {
        match e {
            PilotError::OutOfRange(r) => r.into(),
            PilotError::Model(m) => SimError::Model(m),
        }
    }
}

impl From<FatigueError> for SimError {
    fn from(e: FatigueError) -> Self {
        match e {
            FatigueError::OutOfRange {
                name,
                value,
                min,
                max,
                unit,
            } => SimError::OutOfRange {
                name: name.to_string(),
                value,
                min,
                max,
                unit: unit.to_string(),
            },
            FatigueError::BadState { .. } | FatigueError::WrongLength { .. } => {
                SimError::BadState(e.to_string())
            }
            other => SimError::Model(other.to_string()),
        }
    }
}

/// What the suprahyoid muscles (digastric, geniohyoid, mylohyoid, stylohyoid; 14 of the HYOID
/// model's 72) contribute to the load sharing. HYOID 1.2 has no hyoid body: their hyoid ends are
/// fixed to C1 (digastric_post to C3), so axial rotation of the head stretches them far beyond
/// their optimal length and their passive force turns them into head rotators, which a floating
/// hyoid would not allow (docs/postures.md, docs/models.md §4.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SuprahyoidMode {
    /// As in the model file: active and passive force on the fixed paths.
    AsInModel = 0,
    /// Active force only: their passive force is taken as zero.
    NoPassiveForce = 1,
    /// Left out of the load sharing: no force at all.
    Excluded = 2,
}

/// What happens when the muscles cannot supply the torque the posture needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureMode {
    /// Reserve actuators supply the deficit, so the posture is held exactly whatever the
    /// muscles can do (Zhou et al. §2.2: "we switch to use the joint torque directly");
    /// failure shows only in `unmet_torque` and `posture_held`.
    ReservesHold = 0,
    /// The deficit is not supplied: only the muscles (and the passive elements) act, the PD
    /// controller keeps asking for the posture, and the head moves under the load until the
    /// muscles or the joint-limit springs hold it.
    HeadMoves = 1,
}

/// What a host's out-of-range input does (the FMI layer applies it; the core always refuses).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputRange {
    /// Refused with fmi2Error naming the variable and its range.
    Refuse = 0,
    /// Clamped to the range with fmi2Warning naming the variable, the value and the range, so
    /// that one spike of a coupled model does not end a long run. NaN is always refused.
    Clamp = 1,
}

/// Everything fixed before a run starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// Posture preset.
    pub posture: PosturePreset,
    /// Helmet on the skull.
    pub helmet: Helmet,
    /// Seat back angle from vertical, reclined positive (rad).
    pub seat_back_angle: f64,
    /// Fatigue model and parameters.
    pub fatigue: FatigueSettings,
    /// Load-sharing criterion.
    pub criterion: Criterion,
    /// PD position gain K_p (1/s²).
    pub kp: f64,
    /// PD velocity gain K_d (1/s).
    pub kd: f64,
    /// Internal integration step (s).
    pub internal_step: f64,
    /// How the cervical rotations move: the model's couplers (6 independent coordinates), or
    /// each of them PD-controlled on its own (Zhou et al.).
    pub coupling: CouplingMode,
    /// What happens when the muscles cannot supply the required torque.
    pub failure: FailureMode,
    /// What an out-of-range input does.
    pub input_range: InputRange,
    /// Where the given load factor is measured, from the seat reference point (the model's
    /// ground origin), aircraft body axes (x forward, y right, z down), m. Zero (the default)
    /// means at the seat; otherwise the seat's load factor is found by the rigid-body transfer
    /// n_seat = n_point − (ω̇ × r + ω × (ω × r))/g0 from the angular inputs. JSBSim's
    /// `n-pilot-*-norm` is read at the eyepoint: for the F-16, 29.5 in (0.749 m) above the
    /// pilot point, r = (0, 0, −0.749).
    pub load_factor_point: Vector3<f64>,
    /// What the suprahyoid muscles contribute (default: as in the model file).
    pub suprahyoid: SuprahyoidMode,
}

/// Inputs, sampled and held over each communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Specific force at the seat divided by standard gravity, aircraft body axes
    /// (x forward, y right, z down) (g). Level flight is (0, 0, −1) (JSBSim `n-pilot-*-norm`).
    pub load_factor: Vector3<f64>,
    /// Aircraft angular velocity, body axes (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// Aircraft angular acceleration, body axes (rad/s²).
    pub angular_acceleration: Vector3<f64>,
    /// Posture targets (used when the preset is `Custom`).
    pub posture: PostureTarget,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            load_factor: Vector3::new(0.0, 0.0, -1.0),
            angular_velocity: Vector3::zeros(),
            angular_acceleration: Vector3::zeros(),
            posture: PostureTarget::default(),
        }
    }
}

/// Allowed range of each load-factor component (g).
pub const LOAD_FACTOR_LIMIT_G: f64 = 15.0;
/// Allowed range of each aircraft angular-velocity component (rad/s).
pub const ANGULAR_VELOCITY_LIMIT: f64 = 20.0;
/// Allowed range of each aircraft angular-acceleration component (rad/s²).
pub const ANGULAR_ACCELERATION_LIMIT: f64 = 200.0;
/// Allowed range of each component of [`Parameters::load_factor_point`] (m).
pub const LOAD_FACTOR_POINT_LIMIT: f64 = 5.0;
/// Allowed range of each posture target (rad).
pub const POSTURE_TARGET_LIMIT: f64 = std::f64::consts::PI;

impl Inputs {
    /// Rejects non-finite or out-of-range inputs, naming the FMU variable ([`INPUT_TABLE`]).
    pub fn validate(&self) -> Result<(), SimError> {
        Ok(self.check_ranges()?)
    }
}

impl Parameters {
    /// What the pilot assembly takes of these parameters.
    pub fn pilot(&self) -> PilotSettings {
        PilotSettings {
            helmet: self.helmet,
            seat_back_angle: self.seat_back_angle,
        }
    }
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            posture: PosturePreset::LookAhead,
            helmet: Helmet::default(),
            seat_back_angle: 0.0,
            fatigue: FatigueSettings::default(),
            criterion: Criterion::MinMaxEffort,
            kp: 100.0,
            kd: 20.0,
            internal_step: 1e-3,
            coupling: CouplingMode::Coupled,
            failure: FailureMode::ReservesHold,
            input_range: InputRange::Refuse,
            load_factor_point: Vector3::zeros(),
            suprahyoid: SuprahyoidMode::AsInModel,
        }
    }
}

/// The minimum needed to restart a run: get/set/serialize FMU state copies exactly this.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Simulation time (s).
    pub time: f64,
    /// Internal steps taken since the start (time = start + steps·h).
    pub steps: u64,
    /// Independent generalized coordinates (rad).
    pub q: Vec<f64>,
    /// Their rates (rad/s).
    pub qd: Vec<f64>,
    /// Fatigue compartments, muscle after muscle, as many per muscle as the model has.
    pub fatigue: Vec<f64>,
    /// Muscle activations (1).
    pub activation: Vec<f64>,
}

impl State {
    /// The state as a flat list of numbers (for serialization), in a fixed order.
    pub fn flatten(&self) -> Vec<f64> {
        let mut v =
            Vec::with_capacity(2 + self.q.len() * 2 + self.fatigue.len() + self.activation.len());
        v.push(self.time);
        v.push(self.steps as f64);
        v.extend_from_slice(&self.q);
        v.extend_from_slice(&self.qd);
        v.extend_from_slice(&self.fatigue);
        v.extend_from_slice(&self.activation);
        v
    }

    /// Reads back what [`State::flatten`] wrote into a state of the same shape.
    pub fn unflatten(&mut self, data: &[f64]) -> Result<(), SimError> {
        let n = 2 + self.q.len() + self.qd.len() + self.fatigue.len() + self.activation.len();
        if data.len() != n {
            return Err(SimError::BadState(format!(
                "expected {n} numbers, got {}",
                data.len()
            )));
        }
        if data.iter().any(|x| !x.is_finite()) {
            return Err(SimError::BadState("non-finite number".into()));
        }
        self.time = data[0];
        self.steps = data[1] as u64;
        let mut rest = &data[2..];
        for dst in [
            &mut self.q,
            &mut self.qd,
            &mut self.fatigue,
            &mut self.activation,
        ] {
            let (head, tail) = rest.split_at(dst.len());
            dst.copy_from_slice(head);
            rest = tail;
        }
        Ok(())
    }
}

/// The neck seated as a pilot (helmet, torso, seat back) once, for any number of simulators with
/// the same pilot parameters: they share it, read-only.
#[derive(Debug, Clone)]
pub struct PilotModel {
    model: Arc<Model>,
    settings: PilotSettings,
}

impl PilotModel {
    /// Assembles the pilot of `params` (its helmet and seat back) around `neck`.
    pub fn assemble(neck: &Model, params: &Parameters) -> Result<Self, SimError> {
        let settings = params.pilot();
        Ok(PilotModel {
            model: Arc::new(pilot::assemble_pilot(neck, &settings)?),
            settings,
        })
    }

    /// The assembled model.
    pub fn model(&self) -> &Model {
        &self.model
    }
}

/// One neck simulation: model, parameters, inputs, state and the outputs of the last step.
///
/// Lifecycle: [`Simulator::new`] (assembles the pilot, validates and sizes everything), then
/// [`Simulator::set_inputs`] and [`Simulator::advance`] repeatedly; [`Simulator::outputs`]
/// reflect the last completed internal step (or the initial state right after `new`).
#[derive(Debug)]
pub struct Simulator {
    model: Arc<Model>,
    params: Parameters,
    inputs: Inputs,
    state: State,
    outputs: Outputs,
    controlled: Vec<String>,
    pipe: Pipeline,
}

/// With [`FailureMode::HeadMoves`] the posture also counts as lost while the head is further
/// than this from its target orientation (rad): 2°.
pub const POSTURE_ERROR_ALLOWANCE: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// Most internal steps one [`Simulator::advance`] (one `fmi2DoStep`) takes, so that a single
/// call returns in seconds (about 13 s at the measured 13 µs per step) and a host is never held
/// for hours by one legal-looking step: 10⁶ steps, 1000 s with the default 1 ms internal step.
pub const MAX_INTERNAL_STEPS_PER_ADVANCE: u64 = 1_000_000;

/// Refuses PD gains that the semi-implicit Euler step makes diverge.
///
/// The reserves make the closed loop track q̈ = −K_p·e − K_d·ė exactly, so the discrete loop is
/// v⁺ = (1 − h·K_d)·v − h·K_p·e, e⁺ = e + h·v⁺. Its matrix has determinant 1 − h·K_d and trace
/// 2 − h²·K_p − h·K_d; the Jury conditions reduce to h²·K_p + 2·h·K_d ≤ 4 for K_p, K_d ≥ 0.
fn check_pd_stability(kp: f64, kd: f64, h: f64) -> Result<(), SimError> {
    let kd_max = (4.0 - h * h * kp) / (2.0 * h);
    if kd_max < 0.0 {
        return Ok(check_range(
            "control.kp",
            kp,
            0.0,
            4.0 / (h * h),
            "1/s2 (h²·kp ≤ 4 with internal_step h)",
        )?);
    }
    Ok(check_range(
        "control.kd",
        kd,
        0.0,
        kd_max,
        "1/s (h²·kp + 2·h·kd ≤ 4 with internal_step h)",
    )?)
}

/// The stages of one internal step, in pipeline order, as [`StageTimes`] reports them.
pub const STAGES: [&str; 9] = [
    "kinematics and PD control",
    "inverse dynamics",
    "muscle paths",
    "muscle force bounds",
    "load sharing",
    "activation and fatigue",
    "forward dynamics",
    "joint reactions",
    "integration",
];

/// Wall-clock time spent in each stage by [`Simulator::advance_timed`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StageTimes {
    /// Time per stage, summed over the steps, in [`STAGES`] order (s).
    pub seconds: [f64; STAGES.len()],
    /// Internal steps timed.
    pub steps: u64,
}

struct Laps<'a> {
    times: &'a mut StageTimes,
    last: Instant,
}

impl StageClock for Laps<'_> {
    fn lap(&mut self, stage: usize) {
        let now = Instant::now();
        self.times.seconds[stage] += (now - self.last).as_secs_f64();
        self.last = now;
    }
}

impl Simulator {
    /// Builds a simulator for the neck model `neck` (as read from its .osim; the pilot is
    /// assembled here from `params`) at time `start_time` (s).
    pub fn new(neck: Model, params: Parameters, start_time: f64) -> Result<Self, SimError> {
        Self::with_pilot(&PilotModel::assemble(&neck, &params)?, params, start_time)
    }

    /// Builds a simulator on an assembled pilot shared with others (sweeps over inputs, or many
    /// instances with the same helmet and seat, hold one copy of the model); `params` must
    /// have the pilot parameters it was assembled with.
    pub fn with_pilot(
        pilot: &PilotModel,
        params: Parameters,
        start_time: f64,
    ) -> Result<Self, SimError> {
        if params.pilot() != pilot.settings {
            return Err(SimError::Model(format!(
                "the shared pilot model was assembled with {:?}, the parameters ask for {:?}",
                pilot.settings,
                params.pilot()
            )));
        }
        params.check_ranges()?;
        check_range("start_time", start_time, -1e9, 1e9, "s")?;
        check_pd_stability(params.kp, params.kd, params.internal_step)?;
        let model = Arc::clone(&pilot.model);
        let (pipe, controlled) = Pipeline::new(&model, &params)?;
        let inputs = Inputs::default();
        let n_muscles = model.muscles.len();
        let nr = pipe.control.q_ref.len();
        let mut rested = [0.0; MuscleFatigue::N_VALUES];
        pipe.fatigue
            .rested
            .write_values(&mut rested)
            .map_err(|e| SimError::BadState(e.to_string()))?;
        // Start at rest in the target posture, every muscle rested.
        let state = State {
            time: start_time,
            steps: 0,
            q: pipe.control.q_ref.clone(),
            qd: vec![0.0; nr],
            fatigue: rested.repeat(n_muscles),
            activation: vec![0.0; n_muscles],
        };
        let outputs = Outputs::new(OutputLayout::new(n_muscles, controlled.len()));
        let mut sim = Simulator {
            model,
            params,
            inputs,
            state,
            outputs,
            controlled,
            pipe,
        };
        // Outputs at the start: the pipeline evaluated at the initial state, without advancing.
        sim.pipe
            .evaluate(&sim.model, &sim.inputs, &sim.state, &mut sim.outputs)
            .map_err(|e| SimError::StepFailed {
                time: start_time,
                reason: e.to_string(),
            })?;
        Ok(sim)
    }

    /// The assembled pilot model simulated.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The parameters in force.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// Names of the muscle-driven coordinates, in the order of [`Outputs::unmet_torque`].
    pub fn controlled_coordinates(&self) -> &[String] {
        &self.controlled
    }

    /// Sets the inputs held over the next [`Simulator::advance`]; rejects bad values.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), SimError> {
        inputs.validate()?;
        if self.params.posture == PosturePreset::Custom && inputs.posture != self.inputs.posture {
            self.pipe.set_targets(&self.model, &self.params, &inputs)?;
        }
        self.inputs = inputs;
        Ok(())
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// Advances from the current time by `h` (s) in internal steps of at most
    /// `params.internal_step`, ending exactly at `time + h`. On error the state is that of the
    /// last completed internal step. The outputs are those of the last internal step; the steps
    /// before it skip the joint reactions and net loads, which no state depends on.
    pub fn advance(&mut self, h: f64) -> Result<(), SimError> {
        self.advance_with(h, &mut NoClock, &mut 0)
    }

    /// [`Simulator::advance`] by `h` (s) from the host's time `t` (s) (the FMI layer has checked
    /// that it matches the simulator's time to round-off): the state then ends at exactly
    /// `t + h`, whatever the host's time arithmetic.
    pub fn advance_from(&mut self, t: f64, h: f64) -> Result<(), SimError> {
        check_range("currentCommunicationPoint", t, -1e12, 1e12, "s")?;
        self.state.time = t;
        self.advance(h)
    }

    /// [`Simulator::advance`], adding the time spent in each stage to `times` (for benchmarks:
    /// each stage adds one clock read).
    pub fn advance_timed(&mut self, h: f64, times: &mut StageTimes) -> Result<(), SimError> {
        let mut steps = 0;
        let mut clock = Laps {
            times,
            last: Instant::now(),
        };
        let result = self.advance_with(h, &mut clock, &mut steps);
        clock.times.steps += steps;
        result
    }

    fn advance_with(
        &mut self,
        h: f64,
        clock: &mut impl StageClock,
        steps: &mut u64,
    ) -> Result<(), SimError> {
        let max = MAX_INTERNAL_STEPS_PER_ADVANCE as f64 * self.params.internal_step;
        if !(h.is_finite() && (0.0..=max).contains(&h)) {
            // The unit names the bound; built only on the error path (the step allocates
            // nothing).
            let unit =
                format!("s (at most {MAX_INTERNAL_STEPS_PER_ADVANCE} internal steps per call)");
            check_range("communicationStepSize", h, 0.0, max, &unit)?;
        }
        let t_end = self.state.time + h;
        let hi = self.params.internal_step;
        let n_steps = (h / hi - 1e-9).ceil().max(1.0) as u64;
        let mut dt = h / n_steps as f64;
        // A communication step that is a whole number of internal steps up to the round-off of
        // the host's time arithmetic (fmpy passes (n+1)·Δ − n·Δ) integrates with exactly the
        // internal step, so every host gets the same numbers to the last bit.
        if (dt - hi).abs() <= 1e-9 * hi {
            dt = hi;
        }
        let t0 = self.state.time;
        for k in 0..n_steps {
            let time = self.state.time;
            self.pipe
                .step(
                    &self.model,
                    &self.inputs,
                    &mut self.state,
                    &mut self.outputs,
                    dt,
                    if k + 1 == n_steps {
                        Observed::Yes
                    } else {
                        Observed::No
                    },
                    clock,
                )
                .map_err(|e| SimError::StepFailed {
                    time,
                    reason: e.to_string(),
                })?;
            self.state.steps += 1;
            *steps += 1;
            // t = t0 + k·dt, no accumulated drift; the last step lands exactly on t_end.
            self.state.time = if k + 1 == n_steps {
                t_end
            } else {
                t0 + (k + 1) as f64 * dt
            };
        }
        Ok(())
    }

    /// Outputs of the last completed step.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// The restartable state.
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Restores a state taken from this simulator (or one of the same shape).
    pub fn set_state(&mut self, state: &State) -> Result<(), SimError> {
        let s = &self.state;
        if state.q.len() != s.q.len()
            || state.qd.len() != s.qd.len()
            || state.fatigue.len() != s.fatigue.len()
            || state.activation.len() != s.activation.len()
        {
            return Err(SimError::BadState(
                "state sizes differ from this model's".into(),
            ));
        }
        // Checked once here; the fatigue stage then reads its own state unchecked.
        let values = state.fatigue.chunks_exact(MuscleFatigue::N_VALUES);
        for (m, v) in values.enumerate() {
            let mut muscle = self.pipe.fatigue.rested;
            muscle.read_values(v).map_err(|e| {
                SimError::BadState(format!("muscle {}: {e}", self.model.muscles[m].name))
            })?;
        }
        self.state = state.clone();
        self.pipe
            .evaluate(&self.model, &self.inputs, &self.state, &mut self.outputs)
            .map_err(|e| SimError::StepFailed {
                time: self.state.time,
                reason: e.to_string(),
            })
    }
}

/// The HYOID joints of the cervical levels, in [`CERVICAL_LEVELS`] order (docs/models.md §4.2).
pub const CERVICAL_JOINTS: [&str; 8] = [
    "aux1jnt", "aux2jnt", "aux3jnt", "aux4jnt", "aux5jnt", "aux6jnt", "aux7jnt", "auxt1jnt",
];

/// Aerospace body axes (x forward, y right, z down) to model axes (x anterior, y up, z right);
/// a proper rotation, so it maps axial vectors (rates) the same way.
pub fn aircraft_to_model(v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, -v.z, v.y)
}

/// Standard gravity g0 (m/s²) (the unit of the load factor).
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// Pitch (about z), roll (about x), yaw (about y) of a rotation R = Rz·Rx·Ry (rad).
pub fn zxy_angles(r: &nalgebra::Matrix3<f64>) -> Vector3<f64> {
    let roll = r[(2, 1)].clamp(-1.0, 1.0).asin();
    let yaw = (-r[(2, 0)]).atan2(r[(2, 2)]);
    let pitch = (-r[(0, 1)]).atan2(r[(1, 1)]);
    Vector3::new(pitch, roll, yaw)
}

/// `a` (rad) wrapped to (−π, π].
fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = a - TAU * (a / TAU).round();
    if w <= -PI { w + TAU } else { w }
}

/// Angle of the rotation `r` (rad, in [0, π]), from its skew part and trace: accurate near 0,
/// where acos of the trace alone loses half the digits.
fn rotation_angle(r: &nalgebra::Matrix3<f64>) -> f64 {
    let s = Vector3::new(
        r[(2, 1)] - r[(1, 2)],
        r[(0, 2)] - r[(2, 0)],
        r[(1, 0)] - r[(0, 1)],
    )
    .norm()
        / 2.0;
    let c = (r.trace() - 1.0) / 2.0;
    s.atan2(c)
}

// ---- Output refresh for the FMI layer (its outputs after initialisation) ----

impl Simulator {
    /// Recomputes [`Simulator::outputs`] at the current state with the current inputs, without
    /// advancing (the FMU's outputs at the end of initialisation reflect the initial inputs).
    pub fn refresh_outputs(&mut self) -> Result<(), SimError> {
        self.pipe
            .evaluate(&self.model, &self.inputs, &self.state, &mut self.outputs)
            .map_err(|e| SimError::StepFailed {
                time: self.state.time,
                reason: e.to_string(),
            })
    }
}

// ---- Integer codes of the enum parameters (used by the FMI layer's Integer parameters) ----

crate::integer_codes!(InputRange: Refuse, Clamp);

crate::integer_codes!(FailureMode: ReservesHold, HeadMoves);

crate::integer_codes!(SuprahyoidMode: AsInModel, NoPassiveForce, Excluded);

#[cfg(test)]
mod enum_code_tests {
    use super::*;
    use crate::fatigue::{FatigueModelKind, RestRuleKind};

    /// Every variant's code is its index, and the code reads back as the variant.
    fn round_trip<T: Copy + PartialEq + std::fmt::Debug>(
        all: &[T],
        code: fn(T) -> i32,
        from_code: fn(i32) -> Option<T>,
    ) {
        for (i, &v) in all.iter().enumerate() {
            assert_eq!(code(v), i as i32);
            assert_eq!(from_code(i as i32), Some(v));
        }
        for bad in [-1, all.len() as i32, i32::MAX] {
            assert_eq!(from_code(bad), None, "{all:?}");
        }
    }

    #[test]
    fn codes_are_indices_and_round_trip() {
        round_trip(
            &PosturePreset::ALL,
            PosturePreset::code,
            PosturePreset::from_code,
        );
        round_trip(&Criterion::ALL, Criterion::code, Criterion::from_code);
        round_trip(
            &FatigueModelKind::ALL,
            FatigueModelKind::code,
            FatigueModelKind::from_code,
        );
        round_trip(
            &RestRuleKind::ALL,
            RestRuleKind::code,
            RestRuleKind::from_code,
        );
        round_trip(
            &CouplingMode::ALL,
            CouplingMode::code,
            CouplingMode::from_code,
        );
        round_trip(&FailureMode::ALL, FailureMode::code, FailureMode::from_code);
        round_trip(&InputRange::ALL, InputRange::code, InputRange::from_code);
        round_trip(
            &SuprahyoidMode::ALL,
            SuprahyoidMode::code,
            SuprahyoidMode::from_code,
        );
    }
}

#[cfg(test)]
mod forward_dynamics_tests {
    use super::*;
    use crate::model::osim::read_osim_file;
    use crate::model::packaged::PackagedModel;

    fn neck_model() -> Model {
        read_osim_file(&PackagedModel::HyoidNeck.osim()).unwrap()
    }

    /// Turning from look-ahead towards check-6 at 7.5 G while the aircraft rolls (the reserves
    /// grow large as the head turns): the PD accelerations that stand for the forward dynamics
    /// when the torque balance is round-off agree with the full forward dynamics to round-off,
    /// along a 0.3 s run.
    #[test]
    fn round_off_residual_shortcut_equals_the_full_forward_dynamics() {
        let check_6 = pilot::posture_targets(PosturePreset::Check6);
        for target in [PostureTarget::default(), check_6] {
            let params = Parameters {
                posture: PosturePreset::Custom,
                ..Parameters::default()
            };
            let mut inputs = Inputs::default();
            inputs.load_factor.z = -7.5;
            inputs.angular_velocity.x = 0.5;
            inputs.angular_acceleration.x = 2.0;
            inputs.posture = target;
            let mut fast = Simulator::new(neck_model(), params, 0.0).unwrap();
            let mut full = Simulator::new(neck_model(), params, 0.0).unwrap();
            full.pipe.motion.round_off_residual = -1.0;
            // Start from the other posture, so the neck moves.
            let mut start = inputs;
            start.posture = if target == check_6 {
                PostureTarget::default()
            } else {
                check_6
            };
            fast.set_inputs(start).unwrap();
            full.set_inputs(start).unwrap();
            fast.advance(1e-3).unwrap();
            full.advance(1e-3).unwrap();
            fast.set_inputs(inputs).unwrap();
            full.set_inputs(inputs).unwrap();
            for _ in 0..300 {
                fast.advance(1e-3).unwrap();
                full.advance(1e-3).unwrap();
            }
            let (a, b) = (fast.state(), full.state());
            for (x, y) in a.q.iter().zip(&b.q).chain(a.qd.iter().zip(&b.qd)) {
                assert!(
                    (x - y).abs() <= 1e-10 * (1.0 + y.abs()),
                    "{target:?}: {x} vs {y}"
                );
            }
            for level in 0..CERVICAL_LEVELS.len() {
                let x = fast.outputs().level_reaction_force(level);
                let y = full.outputs().level_reaction_force(level);
                assert!(
                    (x - y).norm() <= 1e-8 * (1.0 + y.norm()),
                    "{target:?}: {x} vs {y}"
                );
            }
            let moved: f64 = a.qd.iter().map(|v| v.abs()).sum();
            assert!(moved > 1e-2, "the neck is at rest: Σ|q̇| = {moved}");
        }
    }
}

#[cfg(test)]
mod shared_pilot_tests {
    use super::*;
    use crate::model::osim::read_osim_file;
    use crate::model::packaged::PackagedModel;

    #[test]
    fn simulators_on_one_pilot_share_it_and_step_as_simulators_of_their_own() {
        let neck = read_osim_file(&PackagedModel::HyoidNeck.osim()).unwrap();
        let params = Parameters {
            posture: PosturePreset::Check6,
            ..Parameters::default()
        };
        let pilot = PilotModel::assemble(&neck, &params).unwrap();
        let mut a = Simulator::with_pilot(&pilot, params, 0.0).unwrap();
        let b = Simulator::with_pilot(&pilot, params, 0.0).unwrap();
        let mut own = Simulator::new(neck.clone(), params, 0.0).unwrap();
        assert!(std::ptr::eq(a.model(), b.model()) && std::ptr::eq(a.model(), pilot.model()));
        assert!(!std::ptr::eq(a.model(), own.model()));
        let mut inputs = Inputs::default();
        inputs.load_factor.z = -7.5;
        a.set_inputs(inputs).unwrap();
        own.set_inputs(inputs).unwrap();
        a.advance(0.05).unwrap();
        own.advance(0.05).unwrap();
        assert_eq!(a.state(), own.state());
        assert_eq!(a.outputs(), own.outputs());

        let heavier = Parameters {
            helmet: Helmet {
                mass: params.helmet.mass + 0.5,
                ..params.helmet
            },
            ..params
        };
        let err = Simulator::with_pilot(&pilot, heavier, 0.0).unwrap_err();
        assert!(err.to_string().contains("shared pilot model"), "{err}");
    }
}
