//! A user's own OpenSim model served as an FMU ([`crate::osim_task`], docs/own-model.md): the
//! engine is the core's [`TaskEngine`] on the model and config the FMU carries in `resources/`
//! ([`CONFIG_FILE`] and the one `.osim`); this file is the variable table, the parameters and
//! the state's numbers. The config names the FMU (its modelIdentifier), and the GUID covers the
//! two files' bytes, so that every model and config gets its own.
//!
//! The FMI layer reads and writes inputs through plain function pointers, so the inputs are a
//! fixed array of [`MAX_INPUTS`] slots: the controlled coordinates' targets first, then the
//! loads' masses. Their start value is 0 (a config's input ranges contain 0).

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::description::{html_escape, variable_rows_html};
use super::fmu_model::FmuModel;
use super::quasi_static::{self, FatigueState, FlatOutputs, QuasiStatic, quasi_static_fmu_methods};
use super::resources::{ResourceError, find_model_file};
use super::variables::{Kind, TableError, Unit, VariableTable, structured_identifier};
use crate::fatigue::MuscleFatigue;
use crate::load_sharing::Criterion;
use crate::osim_task::{MAX_CONTROLLED, MAX_LOADS, TaskEngine, TaskError, TaskSpec};
use crate::sim::SimError;

/// The config's name in `resources/`.
pub const CONFIG_FILE: &str = "task.toml";

/// Input slots: every controlled coordinate's target, then every load's mass.
pub const MAX_INPUTS: usize = MAX_CONTROLLED + MAX_LOADS;

/// The FMU's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// Load-sharing criterion; `None`: the config's.
    pub criterion: Option<Criterion>,
    /// Internal step (s).
    pub internal_step: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            criterion: None,
            internal_step: 0.01,
        }
    }
}

/// What the host sets: slot k < n_controlled is coordinate k's target (rad or m), slot
/// n_controlled + k load k's mass (kg); the others are unused.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// The slots.
    pub values: [f64; MAX_INPUTS],
}

macro_rules! input_slots {
    ($($k:literal)+) => {
        /// Reads slot K.
        const GET: [fn(&Inputs) -> f64; MAX_INPUTS] = [$(|i: &Inputs| i.values[$k]),+];
        /// Writes slot K.
        const SET: [fn(&mut Inputs, f64); MAX_INPUTS] =
            [$(|i: &mut Inputs, v: f64| i.values[$k] = v),+];
    };
}
input_slots!(0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);

/// The outputs as one flat buffer: required and reserve of each controlled coordinate, then
/// force, activation, MA, MR, MF of each muscle, then `task_failed` (1, 0).
pub type Outputs = FlatOutputs;

/// Numbers per controlled coordinate in [`Outputs`].
const PER_COORDINATE: usize = 2;
/// Numbers per muscle in [`Outputs`].
const PER_MUSCLE: usize = 5;

/// Time (s) and each muscle's fatigue compartments.
pub type State = FatigueState;

/// The task read from resources: what every instance starts from.
#[derive(Debug, Clone)]
pub struct TaskData {
    spec: TaskSpec,
    osim_name: String,
    /// SHA-256 of the model file's and the config's bytes (hex).
    content: String,
}

impl TaskData {
    /// The task of the model text `osim_text` (file `osim_file`) and the config text
    /// `config_text` (file `config_file`).
    pub fn new(
        osim_text: &str,
        osim_file: &Path,
        config_text: &str,
        config_file: &Path,
    ) -> Result<Self, TaskError> {
        let spec = TaskSpec::build(
            osim_text,
            &osim_file.display().to_string(),
            config_text,
            &config_file.display().to_string(),
        )?;
        let mut h = Sha256::new();
        h.update(b"osim ");
        h.update(osim_text.as_bytes());
        h.update(b"\nconfig ");
        h.update(config_text.as_bytes());
        let content = h.finalize().iter().map(|b| format!("{b:02x}")).collect();
        let osim_name = osim_file
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        Ok(TaskData {
            spec,
            osim_name,
            content,
        })
    }

    /// The task of the files `osim` and `config`.
    pub fn read(osim: &Path, config: &Path) -> Result<Self, TaskError> {
        let read = |p: &Path| {
            std::fs::read_to_string(p).map_err(|e| {
                TaskError::Config(crate::osim_task::ConfigError {
                    file: p.display().to_string(),
                    key: "(file)".into(),
                    message: format!("cannot be read: {e}"),
                    allowed: "a readable UTF-8 file".into(),
                })
            })
        };
        Self::new(&read(osim)?, osim, &read(config)?, config)
    }

    /// The checked task.
    pub fn spec(&self) -> &TaskSpec {
        &self.spec
    }
}

/// The task engine, its settings and its outputs.
#[derive(Debug)]
pub struct Engine {
    parameters: Parameters,
    inputs: Inputs,
    task: TaskEngine,
    n_controlled: usize,
    n_loads: usize,
    muscles: Vec<String>,
    /// The data's content digest, part of the GUID.
    content: String,
    state: State,
    outputs: Outputs,
}

impl QuasiStatic for Engine {
    type Error = TaskError;

    /// Evaluates the instant at the inputs and writes the outputs.
    fn evaluate(&mut self) -> Result<(), TaskError> {
        let (nc, nl) = (self.n_controlled, self.n_loads);
        let v = self.inputs.values;
        let i = self.task.evaluate(&v[..nc], &v[nc..nc + nl])?;
        let o = &mut self.outputs;
        for j in 0..nc {
            o[PER_COORDINATE * j] = i.required[j];
            o[PER_COORDINATE * j + 1] = i.reserve[j];
        }
        let base = PER_COORDINATE * nc;
        for k in 0..self.muscles.len() {
            let slot = &mut o[base + PER_MUSCLE * k..base + PER_MUSCLE * (k + 1)];
            slot[0] = i.force[k];
            slot[1] = i.activation[k];
            slot[2..5].copy_from_slice(&i.compartments[k]);
        }
        let last = o.len() - 1;
        o[last] = f64::from(u8::from(i.failed()));
        Ok(())
    }

    fn step_fatigue(&mut self, dt: f64) -> Result<(), TaskError> {
        self.task.advance(dt)
    }

    fn fatigue(&self) -> &[MuscleFatigue] {
        self.task.fatigue()
    }

    fn set_fatigue(&mut self, fatigue: &[MuscleFatigue]) -> Result<(), TaskError> {
        self.task.set_fatigue(fatigue)
    }

    fn internal_step(&self) -> f64 {
        self.parameters.internal_step
    }

    fn state_mut(&mut self) -> &mut State {
        &mut self.state
    }
}

fn task_error(e: TaskError) -> SimError {
    SimError::Model(e.to_string())
}

/// A user's task FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OsimTask;

fn rows(spec: &TaskSpec) -> Vec<(String, String, Kind<OsimTask>)> {
    let s = |t: &str| t.to_string();
    let config = crate::osim_task::criterion_name(spec.criterion);
    let mut rows = vec![
        (
            s("criterion"),
            format!(
                "Load-sharing criterion: -1 the config's ({config}), 0 min max(F/F_max), 1 sum \
                 F^2, 2 sum (F/F_max)^2, 3 fatigue-weighted sum (F*F_i)^2"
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
            s("internal_step"),
            s(
                "Largest internal step: a communication step h is split into ceil(h / \
                 internal_step) equal steps [s]",
            ),
            Kind::<OsimTask>::real_parameter(
                Unit::Second,
                1e-4,
                1.0,
                |p| p.internal_step,
                |p, v| p.internal_step = v,
            ),
        ),
    ];
    for (k, c) in spec.controlled.iter().enumerate() {
        let (unit, u) = if c.translational {
            (Unit::Metre, "m")
        } else {
            (Unit::Radian, "rad")
        };
        rows.push((
            format!("{}.angle_target", structured_identifier(&c.name)),
            format!(
                "Value of coordinate {} held, quasi-static, {} to {} [{u}]",
                c.name, c.range[0], c.range[1]
            ),
            Kind::RealInput {
                unit,
                min: c.range[0],
                max: c.range[1],
                get: GET[k],
                set: SET[k],
            },
        ));
    }
    let nc = spec.controlled.len();
    for (k, l) in spec.loads.iter().enumerate() {
        let body = &spec.model.bodies[l.body].name;
        rows.push((
            format!("{}.mass", l.name),
            format!(
                "Mass held at ({}, {}, {}) m on body {body}, in the model's gravity, 0 to {} [kg]",
                l.point.x, l.point.y, l.point.z, l.max_mass
            ),
            Kind::RealInput {
                unit: Unit::Kilogram,
                min: 0.0,
                max: l.max_mass,
                get: GET[nc + k],
                set: SET[nc + k],
            },
        ));
    }
    for (j, c) in spec.controlled.iter().enumerate() {
        let (unit, u) = if c.translational {
            (Unit::Newton, "N")
        } else {
            (Unit::NewtonMetre, "N.m")
        };
        let name = structured_identifier(&c.name);
        rows.push((
            format!("{name}.moment_required"),
            format!(
                "Generalized force about {} the muscles must supply: the model's and the loads' \
                 weight at rest [{u}]",
                c.name
            ),
            Kind::real_output(unit, None, None, PER_COORDINATE * j),
        ));
        rows.push((
            format!("{name}.moment_reserve"),
            format!(
                "Part of {}'s required generalized force the muscles cannot supply (about 0 \
                 unless task_failed) [{u}]",
                c.name
            ),
            Kind::real_output(unit, None, None, PER_COORDINATE * j + 1),
        ));
    }
    let base = PER_COORDINATE * nc;
    for (k, m) in spec.model.muscles.iter().enumerate() {
        let at = base + PER_MUSCLE * k;
        let name = structured_identifier(&m.name);
        rows.push((
            format!("{name}.force"),
            format!("Force of {} from load sharing [N]", m.name),
            Kind::real_output(Unit::Newton, Some(0.0), None, at),
        ));
        rows.push((
            format!("{name}.activation"),
            format!(
                "Activation of {}, relative to the fresh muscle (Michaud et al. 2023 eq. 8) [1]",
                m.name
            ),
            Kind::real_output(Unit::One, None, None, at + 1),
        ));
        for (j, (c, what)) in [("MA", "active"), ("MR", "resting"), ("MF", "fatigued")]
            .iter()
            .enumerate()
        {
            rows.push((
                format!("{name}.{c}"),
                format!("Fatigue model's {what} fraction {c} of {} [1]", m.name),
                Kind::real_output(Unit::One, Some(0.0), Some(1.0), at + 2 + j),
            ));
        }
    }
    rows.push((
        s("task_failed"),
        s("A reserve carries load: the muscles cannot hold the targets with the loads"),
        Kind::BooleanOutput(base + PER_MUSCLE * spec.model.muscles.len()),
    ));
    rows
}

/// The model file and the config the FMU carries in `resources_dir`.
pub fn resource_files(resource_dir: &Path) -> Result<(PathBuf, PathBuf), ResourceError> {
    let config = resource_dir.join(CONFIG_FILE);
    if !config.is_file() {
        return Err(ResourceError::ModelFile {
            dir: resource_dir.to_path_buf(),
            reason: format!("holds no {CONFIG_FILE}"),
        });
    }
    Ok((find_model_file(resource_dir)?, config))
}

impl FmuModel for OsimTask {
    type Data = TaskData;
    type Engine = Engine;
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type State = State;
    type RealSource = usize;
    type BooleanSource = usize;

    const IDENTIFIER: &'static str = "OsimTask";
    const LICENSE: &'static str = "Code: MIT OR Apache-2.0. Model data in resources/: under the \
         licence shipped beside it in resources/";
    const DEFAULT_STOP_TIME: f64 = 60.0;
    const DEFAULT_STEP_SIZE: f64 = 0.01;
    const TIME_SLACK_NAME: &'static str = "half an internal step";
    const STATE_PARTS: &'static [&'static str] = &["fatigue"];

    fn identifier(data: &TaskData) -> String {
        data.spec.name.clone()
    }

    fn license(data: &TaskData) -> String {
        format!(
            "Code: MIT OR Apache-2.0. Model data in resources/: {}, under the licence shipped \
             beside it in resources/",
            data.osim_name
        )
    }

    fn load(resource_dir: &Path) -> Result<TaskData, ResourceError> {
        let (osim, config) = resource_files(resource_dir)?;
        TaskData::read(&osim, &config).map_err(|e| ResourceError::Model {
            path: config,
            reason: e.to_string(),
        })
    }

    fn data_name(data: &TaskData) -> String {
        data.spec.description.clone()
    }

    fn table(engine: &Engine) -> Result<VariableTable<Self>, TableError> {
        Ok(VariableTable::from_rows(rows(engine.task.spec()))?.with_content(&engine.content))
    }

    fn description(data_name: &str) -> String {
        data_name.to_string()
    }

    fn documentation(table: &VariableTable<Self>, data_name: &str) -> String {
        let version = env!("CARGO_PKG_VERSION");
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>A user's OpenSim task {version}</title>
</head>
<body>
<h1>A user's OpenSim task (aviator-neck {version})</h1>
<p>{what}</p>
<p>FMI 2.0 Co-Simulation FMU, GUID <code>{guid}</code>, built by <code>fmu-build --osim FILE
--config FILE</code> from the same library as AviatorNeck (docs/own-model.md). The model and the
config are in resources/. Quasi-static: at each internal step the controlled coordinates are at
their targets and the other coordinates locked; the required generalized forces are inverse
dynamics at rest with each load's weight at its point, the muscle forces come from static
optimisation with one reserve per controlled coordinate and each muscle's force bounds reduced
by its fatigue capacity, and the fatigue is advanced over the step with the activations as
target loads. <code>task_failed</code>: a reserve carries load. Outputs are those of the FMU's
time.</p>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
            what = html_escape(data_name),
            guid = html_escape(&table.guid()),
            rows = variable_rows_html(table),
        )
    }

    fn build(data: &TaskData, parameters: Parameters, start_time: f64) -> Result<Engine, SimError> {
        let mut spec = data.spec.clone();
        if let Some(c) = parameters.criterion {
            spec.criterion = c;
        }
        let (n_controlled, n_loads) = (spec.controlled.len(), spec.loads.len());
        let muscles: Vec<String> = spec.model.muscles.iter().map(|m| m.name.clone()).collect();
        let task = TaskEngine::new(spec).map_err(task_error)?;
        let nm = muscles.len();
        let mut engine = Engine {
            parameters,
            inputs: Inputs::default(),
            task,
            n_controlled,
            n_loads,
            state: State {
                time: start_time,
                fatigue: vec![0.0; MuscleFatigue::N_VALUES * nm],
            },
            outputs: vec![0.0; PER_COORDINATE * n_controlled + PER_MUSCLE * nm + 1],
            muscles,
            content: data.content.clone(),
        };
        engine.evaluate().map_err(task_error)?;
        quasi_static::write_state(&mut engine)?;
        Ok(engine)
    }

    quasi_static_fmu_methods!();
}
