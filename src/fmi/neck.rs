//! AviatorNeck: the fatigable neck model served as an FMU, its engine the [`Simulator`].

use std::path::Path;

use super::description;
use super::fmu_model::FmuModel;
use super::resources::{self, ResourceError};
use super::variables::{TableError, VariableTable};
use crate::model::Model;
use crate::sim::{InputRange, Inputs, Outputs, Parameters, SimError, Simulator, State};

/// The neck FMU (a marker: everything lives in the [`Simulator`] and the instance).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AviatorNeck;

impl FmuModel for AviatorNeck {
    type Data = Model;
    type Engine = Simulator;
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type State = State;
    /// The value's offset in the output buffer ([`Outputs::values`]).
    type RealSource = usize;
    /// The value's offset in the output buffer (1 true, 0 false).
    type BooleanSource = usize;

    const IDENTIFIER: &'static str = super::MODEL_IDENTIFIER;
    const LICENSE: &'static str = "Code: MIT OR Apache-2.0. Model data in resources/: MIT Use \
         Agreement (Mortensen, Vasavada and Merryweather 2018), see \
         resources/LICENSE-MIT-Use-Agreement.txt";
    const DEFAULT_STOP_TIME: f64 = super::DEFAULT_STOP_TIME;
    const DEFAULT_STEP_SIZE: f64 = super::DEFAULT_STEP_SIZE;
    const TIME_SLACK_NAME: &'static str = "half an internal step";
    const STATE_PARTS: &'static [&'static str] = &["q", "qd", "fatigue", "activation"];

    fn load(resource_dir: &Path) -> Result<Model, ResourceError> {
        resources::load_model(resource_dir)
    }

    fn data_name(data: &Model) -> String {
        data.name.clone()
    }

    fn table(engine: &Simulator) -> Result<VariableTable<Self>, TableError> {
        VariableTable::new(engine)
    }

    fn description(data_name: &str) -> String {
        format!(
            "Fatigable neck musculoskeletal model of a fighter pilot (neck model: {data_name}): \
             cervical joint loads, muscle forces, activations and fatigue under aircraft load \
             factor"
        )
    }

    fn documentation(table: &VariableTable<Self>, data_name: &str) -> String {
        description::documentation_html(table, data_name)
    }

    fn build(data: &Model, parameters: Parameters, start_time: f64) -> Result<Simulator, SimError> {
        Simulator::new(data.clone(), parameters, start_time)
    }

    fn parameters(engine: &Simulator) -> &Parameters {
        engine.parameters()
    }

    fn inputs(engine: &Simulator) -> &Inputs {
        engine.inputs()
    }

    fn set_inputs(engine: &mut Simulator, inputs: Inputs) -> Result<(), SimError> {
        engine.set_inputs(inputs)
    }

    fn refresh_outputs(engine: &mut Simulator) -> Result<(), SimError> {
        engine.refresh_outputs()
    }

    fn outputs(engine: &Simulator) -> &Outputs {
        engine.outputs()
    }

    fn advance_from(engine: &mut Simulator, t: f64, h: f64) -> Result<(), SimError> {
        engine.advance_from(t, h)
    }

    fn state(engine: &Simulator) -> &State {
        engine.state()
    }

    fn set_state(engine: &mut Simulator, state: &State) -> Result<(), SimError> {
        engine.set_state(state)
    }

    fn state_shape(s: &State) -> Vec<usize> {
        vec![s.q.len(), s.qd.len(), s.fatigue.len(), s.activation.len()]
    }

    fn flat_len(shape: &[usize]) -> usize {
        // time and step count, then every part
        2 + shape.iter().sum::<usize>()
    }

    fn flatten_state(state: &State) -> Vec<f64> {
        state.flatten()
    }

    fn unflatten_state(shape: &[usize], flat: &[f64]) -> Result<State, SimError> {
        let part = |k: usize| vec![0.0; shape.get(k).copied().unwrap_or(0)];
        let mut state = State {
            time: 0.0,
            steps: 0,
            q: part(0),
            qd: part(1),
            fatigue: part(2),
            activation: part(3),
        };
        state.unflatten(flat)?;
        Ok(state)
    }

    fn output_shape(o: &Outputs) -> Vec<usize> {
        let l = o.layout();
        vec![l.n_muscles(), l.n_coordinates()]
    }

    fn read_real(offset: usize, outputs: &Outputs) -> f64 {
        outputs.values().get(offset).copied().unwrap_or(f64::NAN)
    }

    fn write_real(offset: usize, outputs: &mut Outputs, value: f64) -> bool {
        match outputs.values_mut().get_mut(offset) {
            Some(slot) => {
                *slot = value;
                true
            }
            None => false,
        }
    }

    fn read_boolean(offset: usize, outputs: &Outputs) -> bool {
        outputs.values().get(offset).is_some_and(|v| *v != 0.0)
    }

    fn write_boolean(offset: usize, outputs: &mut Outputs, value: bool) {
        if let Some(slot) = outputs.values_mut().get_mut(offset) {
            *slot = f64::from(u8::from(value));
        }
    }

    fn input_range(parameters: &Parameters) -> InputRange {
        parameters.input_range
    }

    fn time_slack(parameters: &Parameters) -> f64 {
        // A host replaying rounded times (a CSV with 6 decimals) may be off by far more than
        // round-off: up to half an internal step it continues from the host's time.
        0.5 * parameters.internal_step
    }
}
