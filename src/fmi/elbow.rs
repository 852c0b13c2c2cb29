//! ElbowFatigue: the fatigable elbow of Michaud et al. 2023 ([`crate::elbow`]) served as an FMU.
//! The engine is the core's [`ElbowStepper`] on the MoBL-ARMS 41 arm at the paper's posture,
//! read from the FMU's `resources/` and tabulated over the elbow angle once at instantiate; this
//! file is the variable table, the parameters and the state's numbers.
//!
//! The outputs are per muscle of the seven, so that 2M, 7M and 14M share one variable table: for
//! 14M a muscle's force is the sum of its groups A and B, and its activation and compartments
//! are the F0-weighted means φ·A + (1 − φ)·B (what the muscle as a whole shows, eq. 23); for 2M
//! each muscle shows its group's (flexor or extensor) activation and compartments and the
//! group's force shared in proportion to the muscles' F0 (the lumped F0 is their sum, §2.6.1),
//! so that a group's muscle forces sum to the lumped actuator's.

use std::path::Path;

use super::description::{html_escape, variable_rows_html};
use super::fmu_model::FmuModel;
use super::quasi_static::{self, FatigueState, FlatOutputs, QuasiStatic, quasi_static_fmu_methods};
use super::resources::ResourceError;
use super::variables::{Kind, TableError, Unit, VariableTable};
use crate::elbow::{
    ElbowArm, ElbowError, ElbowModel, ElbowStepper, MICHAUD_2023_FATIGUE, MICHAUD_2023_GROUP_B,
    ModelKind, STATIC_HOLD_ANGLE_DEG, michaud2023_model,
};
use crate::fatigue::{MuscleFatigue, ThreeCcr};
use crate::load_sharing::Criterion;
use crate::model::elbow::ArmPosture;
use crate::model::packaged::PackagedModel;
use crate::sim::SimError;

/// Path-table node spacing (deg): lengths within 1.4e-7 m of the path model (docs/elbow.md).
pub const TABLE_STEP_DEG: f64 = 0.25;

/// Largest elbow flexion the input accepts (rad) (MoBL-ARMS 41's range).
pub const MAX_ANGLE: f64 = 2.269;

/// Largest mass at the hand the input accepts (kg).
pub const MAX_LOAD: f64 = 50.0;

/// Which model (integer codes 0 = 2M, 1 = 7M, 2 = 14M).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ElbowModelCode {
    /// One flexor and one extensor, lumped from the seven muscles (§2.6.1).
    Two,
    /// The seven MoBL-ARMS 41 muscles.
    #[default]
    Seven,
    /// Each muscle split into fibre groups A and B (§2.6.2).
    Fourteen,
}

/// The FMU's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// 2M, 7M or 14M.
    pub model: ElbowModelCode,
    /// Load-sharing criterion; `None`: the paper's (Σ F² for 2M and 7M, eq. 24 for 14M).
    pub criterion: Option<Criterion>,
    /// 2M's and 7M's fatigue rate F (1/s).
    pub fatigue_rate: f64,
    /// 2M's and 7M's recovery rate R (1/s).
    pub recovery_rate: f64,
    /// 2M's and 7M's rest multiplier r (1).
    pub rest_multiplier: f64,
    /// Internal step (s).
    pub internal_step: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        let (f, r, rm) = MICHAUD_2023_FATIGUE;
        Parameters {
            model: ElbowModelCode::Seven,
            criterion: None,
            fatigue_rate: f,
            recovery_rate: r,
            rest_multiplier: rm,
            internal_step: 0.01,
        }
    }
}

/// What the host sets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Mass held at the hand's centre of mass (kg).
    pub hand_load_mass: f64,
    /// Elbow flexion to hold (rad).
    pub angle_target: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            hand_load_mass: 0.0,
            angle_target: STATIC_HOLD_ANGLE_DEG.to_radians(),
        }
    }
}

/// The outputs as one flat buffer, offsets given by the table's rows: required, available and
/// reserve moments, then force, activation, MA, MR, MF of each muscle, then the elbow reaction's
/// force and moment (x, y, z each, humerus axes), then `task_failed` (1, 0).
pub type Outputs = FlatOutputs;

/// Numbers per muscle in [`Outputs`].
const PER_MUSCLE: usize = 5;
/// Moments before the muscles in [`Outputs`].
const MOMENTS: usize = 3;
/// The elbow reaction's force and moment after the muscles in [`Outputs`].
const REACTION: usize = 6;

/// Time (s) and each actuator's fatigue compartments.
pub type State = FatigueState;

/// The arm read from resources, tabulated: what every instance starts from.
#[derive(Debug, Clone)]
pub struct ElbowData {
    arm: ElbowArm,
    names: Vec<String>,
}

impl ElbowData {
    /// The MoBL-ARMS 41 elbow at the paper's posture from `osim`, tabulated.
    pub fn read(osim: &Path) -> Result<Self, ElbowError> {
        let mut arm = ElbowArm::mobl_file(osim, &ArmPosture::MICHAUD_2023)?;
        arm.tabulate(TABLE_STEP_DEG)?;
        let names = arm.model().muscles.iter().map(|m| m.name.clone()).collect();
        Ok(ElbowData { arm, names })
    }
}

/// The stepper, its settings and its outputs.
#[derive(Debug)]
pub struct Engine {
    parameters: Parameters,
    inputs: Inputs,
    stepper: ElbowStepper,
    names: Vec<String>,
    fraction_a: f64,
    /// 2M: each muscle's actuator (0 flexor, 1 extensor).
    groups: Vec<usize>,
    state: State,
    outputs: Outputs,
}

impl QuasiStatic for Engine {
    type Error = ElbowError;

    /// Evaluates the instant at the inputs and writes the outputs.
    fn evaluate(&mut self) -> Result<(), ElbowError> {
        let model = self.parameters.model;
        let i = self
            .stepper
            .evaluate(self.inputs.angle_target, self.inputs.hand_load_mass)?;
        let o = &mut self.outputs;
        o[0] = i.required;
        o[1] = i.available;
        o[2] = i.reserve;
        let phi = self.fraction_a;
        for k in 0..self.names.len() {
            let slot = &mut o[MOMENTS + PER_MUSCLE * k..MOMENTS + PER_MUSCLE * (k + 1)];
            let (force, a, c) = match model {
                ElbowModelCode::Fourteen => {
                    let (ia, ib) = (2 * k, 2 * k + 1);
                    let mix = |x: f64, y: f64| phi * x + (1.0 - phi) * y;
                    let (ca, cb) = (i.compartments[ia], i.compartments[ib]);
                    (
                        i.muscle_force[k],
                        mix(i.activation[ia], i.activation[ib]),
                        [mix(ca[0], cb[0]), mix(ca[1], cb[1]), mix(ca[2], cb[2])],
                    )
                }
                ElbowModelCode::Seven => (i.muscle_force[k], i.activation[k], i.compartments[k]),
                ElbowModelCode::Two => {
                    let g = self.groups[k];
                    (i.muscle_force[k], i.activation[g], i.compartments[g])
                }
            };
            slot[0] = force;
            slot[1] = a;
            slot[2..5].copy_from_slice(&c);
        }
        let at = MOMENTS + PER_MUSCLE * self.names.len();
        let r = &i.reaction;
        o[at..at + 3].copy_from_slice(r.force.as_slice());
        o[at + 3..at + 6].copy_from_slice(r.moment.as_slice());
        let last = o.len() - 1;
        o[last] = f64::from(u8::from(i.failed()));
        Ok(())
    }

    fn step_fatigue(&mut self, dt: f64) -> Result<(), ElbowError> {
        self.stepper.advance(dt)
    }

    fn fatigue(&self) -> &[MuscleFatigue] {
        self.stepper.fatigue()
    }

    fn set_fatigue(&mut self, fatigue: &[MuscleFatigue]) -> Result<(), ElbowError> {
        self.stepper.set_fatigue(fatigue)
    }

    fn internal_step(&self) -> f64 {
        self.parameters.internal_step
    }

    fn state_mut(&mut self) -> &mut State {
        &mut self.state
    }
}

fn elbow_error(e: ElbowError) -> SimError {
    SimError::Model(e.to_string())
}

/// The elbow FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ElbowFatigue;

fn rows(names: &[String]) -> Vec<(String, String, Kind<ElbowFatigue>)> {
    let s = |t: &str| t.to_string();
    let mut rows = vec![
        (
            s("model"),
            s(
                "Which model of Michaud et al. 2023: 0 2M (one flexor and one extensor lumped \
               from the seven muscles; each muscle's outputs are its group's, the force shared \
               by F0), 1 7M (the seven MoBL-ARMS 41 muscles), 2 14M (each muscle split into \
               fibre groups A and B, eqs. 22-24)",
            ),
            Kind::IntegerParameter {
                min: 0,
                max: 2,
                get: |p: &Parameters| match p.model {
                    ElbowModelCode::Two => 0,
                    ElbowModelCode::Seven => 1,
                    ElbowModelCode::Fourteen => 2,
                },
                set: |p: &mut Parameters, c: i32| {
                    p.model = match c {
                        0 => ElbowModelCode::Two,
                        1 => ElbowModelCode::Seven,
                        2 => ElbowModelCode::Fourteen,
                        _ => return false,
                    };
                    true
                },
            },
        ),
        (
            s("criterion"),
            s(
                "Load-sharing criterion: -1 the paper's (sum F^2 for 2M and 7M, the \
               fatigue-weighted eq. \
               24 for 14M), 0 min max(F/F_max), 1 sum F^2, 2 sum (F/F_max)^2, 3 fatigue-weighted \
               sum (F*F_i)^2",
            ),
            Kind::IntegerParameter {
                min: -1,
                max: Criterion::ALL.len() as i32 - 1,
                get: |p: &Parameters| p.criterion.map_or(-1, |c| c.code()),
                set: |p: &mut Parameters, c: i32| {
                    if c == -1 {
                        p.criterion = None;
                        return true;
                    }
                    Criterion::from_code(c)
                        .map(|k| p.criterion = Some(k))
                        .is_some()
                },
            },
        ),
        (
            s("fatigue.F"),
            s(
                "2M and 7M: fatigue rate F of every actuator's 3CCr, calibrated on the synthetic subject \
               (docs/elbow.md) [1/s]; 14M uses its calibrated groups A and B",
            ),
            Kind::<ElbowFatigue>::real_parameter(
                Unit::PerSecond,
                1e-5,
                1.0,
                |p| p.fatigue_rate,
                |p, v| p.fatigue_rate = v,
            ),
        ),
        (
            s("fatigue.R"),
            s("2M and 7M: recovery rate R of every actuator's 3CCr [1/s]"),
            Kind::<ElbowFatigue>::real_parameter(
                Unit::PerSecond,
                1e-6,
                1.0,
                |p| p.recovery_rate,
                |p, v| p.recovery_rate = v,
            ),
        ),
        (
            s("fatigue.r"),
            s(
                "2M and 7M: rest multiplier r of every actuator's 3CCr (recovery r*R while the target load \
               is 0) [1]",
            ),
            Kind::<ElbowFatigue>::real_parameter(
                Unit::One,
                1.0,
                100.0,
                |p| p.rest_multiplier,
                |p, v| p.rest_multiplier = v,
            ),
        ),
        (
            s("internal_step"),
            s(
                "Largest internal step: a communication step h is split into ceil(h / \
               internal_step) equal steps [s]",
            ),
            Kind::<ElbowFatigue>::real_parameter(
                Unit::Second,
                1e-4,
                0.1,
                |p| p.internal_step,
                |p, v| p.internal_step = v,
            ),
        ),
        (
            s("hand_load.mass"),
            format!(
                "Mass held at the hand's centre of mass (a dumbbell), in the model's gravity, \
                 0 to {MAX_LOAD} [kg]"
            ),
            Kind::RealInput {
                unit: Unit::Kilogram,
                min: 0.0,
                max: MAX_LOAD,
                get: |i: &Inputs| i.hand_load_mass,
                set: |i: &mut Inputs, v| i.hand_load_mass = v,
            },
        ),
        (
            s("elbow.angle_target"),
            format!(
                "Elbow flexion held, quasi-static (0 full extension, {MAX_ANGLE}); the other \
                 coordinates at the paper's posture, upper arm horizontal forward [rad]"
            ),
            Kind::RealInput {
                unit: Unit::Radian,
                min: 0.0,
                max: MAX_ANGLE,
                get: |i: &Inputs| i.angle_target,
                set: |i: &mut Inputs, v| i.angle_target = v,
            },
        ),
        (
            s("elbow.moment_required"),
            s(
                "Elbow flexion moment the muscles must supply: forearm, hand and hand load at \
               rest [N.m]",
            ),
            Kind::real_output(Unit::NewtonMetre, None, None, 0),
        ),
        (
            s("elbow.moment_available"),
            s(
                "Available maximum elbow flexion moment: flexors at their fatigued F_max, \
               extensors passive (eqs. 9, 21) [N.m]",
            ),
            Kind::real_output(Unit::NewtonMetre, None, None, 1),
        ),
        (
            s("elbow.moment_reserve"),
            s(
                "Part of the required moment the muscles cannot supply (0 unless task_failed) \
               [N.m]",
            ),
            Kind::real_output(Unit::NewtonMetre, None, None, 2),
        ),
    ];
    for (k, name) in names.iter().enumerate() {
        let at = MOMENTS + PER_MUSCLE * k;
        rows.push((
            format!("{name}.force"),
            format!(
                "Force of {name} from load sharing (14M: groups A + B; 2M: its group's, \
                 shared by F0) [N]"
            ),
            Kind::real_output(Unit::Newton, Some(0.0), None, at),
        ));
        rows.push((
            format!("{name}.activation"),
            format!(
                "Activation of {name}, relative to the fresh muscle (eq. 8) (2M: its group's) [1]"
            ),
            Kind::real_output(Unit::One, None, None, at + 1),
        ));
        for (j, (c, what)) in [("MA", "active"), ("MR", "resting"), ("MF", "fatigued")]
            .iter()
            .enumerate()
        {
            rows.push((
                format!("{name}.{c}"),
                format!(
                    "3CCr {what} fraction {c} of {name} (14M: phi*A + (1 - phi)*B; 2M: its \
                     group's) [1]"
                ),
                Kind::real_output(Unit::One, Some(0.0), Some(1.0), at + 2 + j),
            ));
        }
    }
    let at = MOMENTS + PER_MUSCLE * names.len();
    for (j, axis) in ["x", "y", "z"].iter().enumerate() {
        rows.push((
            format!("elbow.reaction.force.{axis}"),
            format!(
                "Elbow (humero-ulnar joint) reaction: force of the humerus on the forearm, \
                 {axis} of the humerus's axes (MoBL-ARMS 41 humerus frame: y along the upper \
                 arm toward the shoulder, so -y presses the joint; at the paper's posture x is \
                 up, z horizontal), balancing the forearm's and hand's weight, the hand load \
                 and the muscle forces along the model's paths [N]"
            ),
            Kind::real_output(Unit::Newton, None, None, at + j),
        ));
    }
    for (j, axis) in ["x", "y", "z"].iter().enumerate() {
        rows.push((
            format!("elbow.reaction.moment.{axis}"),
            format!(
                "Elbow reaction: moment of the humerus on the forearm about the joint centre, \
                 {axis} of the humerus's axes; its part about the flexion axis is what the \
                 muscle forces along the model's paths leave unbalanced (the reserve, and the \
                 calibrated moment arms' difference from the paths') [N.m]"
            ),
            Kind::real_output(Unit::NewtonMetre, None, None, at + 3 + j),
        ));
    }
    rows.push((
        s("task_failed"),
        s(
            "The available maximum elbow moment is below the required one: the static hold's \
           failure (Michaud et al. 2023 sec. 3.1)",
        ),
        Kind::BooleanOutput(MOMENTS + PER_MUSCLE * names.len() + REACTION),
    ));
    rows
}

/// For 2M, each muscle's lumped actuator: 0 the flexor, 1 the extensor (the order of
/// [`crate::elbow::lump_two_muscle_by`], which lists only the groups present).
fn two_muscle_groups(model: &ElbowModel) -> Vec<usize> {
    let has_flexor = model.flexor.iter().any(|f| *f);
    model
        .flexor
        .iter()
        .map(|&flexor| if flexor { 0 } else { usize::from(has_flexor) })
        .collect()
}

/// The MoBL-ARMS 41 file the FMU carries in `resources/`.
pub fn resource_model_file(resource_dir: &Path) -> std::path::PathBuf {
    resource_dir.join(PackagedModel::MoblArms41.osim_name())
}

impl FmuModel for ElbowFatigue {
    type Data = ElbowData;
    type Engine = Engine;
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type State = State;
    type RealSource = usize;
    type BooleanSource = usize;

    const IDENTIFIER: &'static str = "ElbowFatigue";
    const LICENSE: &'static str = "Code: MIT OR Apache-2.0. Model data in resources/: MoBL-ARMS \
         41 (Saul et al. 2015, McFarland et al. 2019), BSD 3-Clause non-commercial, see \
         resources/LICENSE-BSD-3-Clause-NonCommercial.txt; cite as resources/SOURCE.md says";
    const DEFAULT_STOP_TIME: f64 = 60.0;
    const DEFAULT_STEP_SIZE: f64 = 0.01;
    const TIME_SLACK_NAME: &'static str = "half an internal step";
    const STATE_PARTS: &'static [&'static str] = &["fatigue"];

    fn load(resource_dir: &Path) -> Result<ElbowData, ResourceError> {
        let path = resource_model_file(resource_dir);
        if !path.is_file() {
            return Err(ResourceError::ModelFile {
                dir: resource_dir.to_path_buf(),
                reason: format!("holds no {}", PackagedModel::MoblArms41.osim_name()),
            });
        }
        ElbowData::read(&path).map_err(|e| ResourceError::Model {
            path,
            reason: e.to_string(),
        })
    }

    fn data_name(data: &ElbowData) -> String {
        data.arm.model().name.clone()
    }

    fn table(engine: &Engine) -> Result<VariableTable<Self>, TableError> {
        VariableTable::from_rows(rows(&engine.names))
    }

    fn description(data_name: &str) -> String {
        format!(
            "Fatigable elbow of Michaud et al. 2023 (2M, 7M or 14M, arm model: {data_name}): a load \
             held at the hand at a set elbow angle, muscle forces and activations by static \
             optimisation, 3CCr fatigue, the available maximum elbow moment and task failure"
        )
    }

    fn documentation(table: &VariableTable<Self>, data_name: &str) -> String {
        let version = env!("CARGO_PKG_VERSION");
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>ElbowFatigue {version}</title>
</head>
<body>
<h1>ElbowFatigue {version}: the fatigable elbow of Michaud et al. 2023</h1>
<p>FMI 2.0 Co-Simulation FMU, GUID <code>{guid}</code>, built from the same library as
AviatorNeck. Arm model: {model} (resources/), elbow flexion free, the other coordinates at the
paper's posture (upper arm horizontal forward, forearm in neutral pronation). Quasi-static: at each
internal step the elbow is at <code>elbow.angle_target</code> with <code>hand_load.mass</code> at
the hand's centre of mass; the required moment is inverse dynamics at rest, the muscle forces
come from static optimisation with each muscle's force bounds reduced by its 3CCr capacity, and
the fatigue is advanced over the step with the activations as target loads. Defaults: the
calibration on the project's synthetic subject (docs/elbow.md). The elbow reaction is the
humerus's load on the forearm at the elbow joint, in the humerus's axes. Outputs are those of the FMU's time.</p>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
            guid = html_escape(&table.guid()),
            model = html_escape(data_name),
            rows = variable_rows_html(table),
        )
    }

    fn build(
        data: &ElbowData,
        parameters: Parameters,
        start_time: f64,
    ) -> Result<Engine, SimError> {
        let mut arm = data.arm.clone();
        let fatigue = ThreeCcr::new(
            parameters.fatigue_rate,
            parameters.recovery_rate,
            parameters.rest_multiplier,
        );
        let kind = match parameters.model {
            ElbowModelCode::Two => ModelKind::TwoMuscle,
            ElbowModelCode::Seven => ModelKind::SevenMuscle,
            ElbowModelCode::Fourteen => ModelKind::FourteenMuscle {
                fraction_a: MICHAUD_2023_GROUP_B.0,
            },
        };
        let model = michaud2023_model(&mut arm, kind, fatigue, parameters.criterion)
            .map_err(elbow_error)?;
        let groups = two_muscle_groups(&model);
        let inputs = Inputs::default();
        let stepper = ElbowStepper::new(arm, model, inputs.angle_target, inputs.hand_load_mass)
            .map_err(elbow_error)?;
        let n_act = stepper.fatigue().len();
        let mut engine = Engine {
            parameters,
            inputs,
            stepper,
            names: data.names.clone(),
            fraction_a: MICHAUD_2023_GROUP_B.0,
            groups,
            state: State {
                time: start_time,
                fatigue: vec![0.0; MuscleFatigue::N_VALUES * n_act],
            },
            outputs: vec![0.0; MOMENTS + PER_MUSCLE * data.names.len() + REACTION + 1],
        };
        engine.evaluate().map_err(elbow_error)?;
        quasi_static::write_state(&mut engine)?;
        Ok(engine)
    }

    quasi_static_fmu_methods!();
}
