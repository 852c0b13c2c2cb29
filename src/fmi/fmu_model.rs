//! What a model must provide to be served by this FMI layer as its own FMU.
//!
//! The FMI machinery (the exported functions with their null checks and panic guard, the state
//! machine, the instance's lifecycle, times and statuses, the checks of every value set, saved
//! FMU states and their serialized bytes, logging, modelDescription.xml) is written once, generic
//! over [`FmuModel`]. A model supplies its engine (the thing that steps), its variable table and
//! a few facts about its state; [`super::models`] lists the models the one shared library
//! serves, and `fmi2Instantiate` picks among them by the GUID the host passes.

use std::fmt::Debug;
use std::path::Path;

use super::resources::ResourceError;
use super::variables::{TableError, VariableTable};
use crate::sim::{InputRange, SimError};

/// A model served as an FMU: its types and the calls the FMI layer makes on its engine. The
/// implementor is a marker (a unit struct), so the generic types built on it derive their traits.
pub trait FmuModel: Sized + Copy + Debug + PartialEq + Default + 'static {
    /// What `fmi2Instantiate` reads from the FMU's `resources/` (the neck: its `.osim` model).
    type Data: Clone + Debug;
    /// What integrates the model; built at `fmi2ExitInitializationMode` from the parameters.
    type Engine: Debug;
    /// Settings fixed before the end of initialisation.
    type Parameters: Copy + PartialEq + Default + Debug;
    /// Values the host sets at every communication point.
    type Inputs: Copy + PartialEq + Default + Debug;
    /// Values of the last completed step.
    type Outputs: Clone + PartialEq + Debug;
    /// What saving and restoring an FMU state copies, bit for bit.
    type State: Clone + PartialEq + Debug;
    /// Where a Real output lives in [`FmuModel::Outputs`].
    type RealSource: Copy + PartialEq + Debug;
    /// Where a Boolean output lives in [`FmuModel::Outputs`].
    type BooleanSource: Copy + PartialEq + Debug;

    /// `modelIdentifier`: the FMU's name and that of its shared library.
    const IDENTIFIER: &'static str;
    /// `license` attribute of the modelDescription.
    const LICENSE: &'static str;
    /// `DefaultExperiment` stop time (s).
    const DEFAULT_STOP_TIME: f64;
    /// `DefaultExperiment` communication step (s).
    const DEFAULT_STEP_SIZE: f64;
    /// What [`FmuModel::time_slack`] is, in words for the messages ("half an internal step").
    const TIME_SLACK_NAME: &'static str;
    /// The names of the parts of [`FmuModel::State`], in the order of [`FmuModel::state_shape`].
    const STATE_PARTS: &'static [&'static str];

    /// `modelIdentifier` with `data`: [`FmuModel::IDENTIFIER`] unless the data names its own
    /// (a user's task, whose config names the FMU).
    fn identifier(_data: &Self::Data) -> String {
        Self::IDENTIFIER.to_string()
    }
    /// `license` attribute with `data`: [`FmuModel::LICENSE`] unless the data has its own.
    fn license(_data: &Self::Data) -> String {
        Self::LICENSE.to_string()
    }

    /// Reads the model's data from the FMU's resources folder.
    fn load(resource_dir: &Path) -> Result<Self::Data, ResourceError>;
    /// A short name of the data for the descriptions (the neck: the model's name).
    fn data_name(data: &Self::Data) -> String;
    /// The variable table, from an engine with default parameters.
    fn table(engine: &Self::Engine) -> Result<VariableTable<Self>, TableError>;
    /// The modelDescription's `description` attribute.
    fn description(data_name: &str) -> String;
    /// documentation/index.html.
    fn documentation(table: &VariableTable<Self>, data_name: &str) -> String;

    /// An engine from `data` and `parameters`, starting at `start_time` (s).
    fn build(
        data: &Self::Data,
        parameters: Self::Parameters,
        start_time: f64,
    ) -> Result<Self::Engine, SimError>;
    /// The parameters the engine was built with.
    fn parameters(engine: &Self::Engine) -> &Self::Parameters;
    /// The inputs the engine holds.
    fn inputs(engine: &Self::Engine) -> &Self::Inputs;
    /// Sets the inputs held over the next steps (checked by the engine).
    fn set_inputs(engine: &mut Self::Engine, inputs: Self::Inputs) -> Result<(), SimError>;
    /// Recomputes the outputs of the current state and inputs.
    fn refresh_outputs(engine: &mut Self::Engine) -> Result<(), SimError>;
    /// The outputs of the last completed step.
    fn outputs(engine: &Self::Engine) -> &Self::Outputs;
    /// Advances from the host's time `t` over `h` (s); [`SimError::StepFailed`] ends the run.
    fn advance_from(engine: &mut Self::Engine, t: f64, h: f64) -> Result<(), SimError>;
    /// The engine's state.
    fn state(engine: &Self::Engine) -> &Self::State;
    /// Restores a state of the same shape.
    fn set_state(engine: &mut Self::Engine, state: &Self::State) -> Result<(), SimError>;

    /// The sizes of the parts of a state, one per [`FmuModel::STATE_PARTS`].
    fn state_shape(state: &Self::State) -> Vec<usize>;
    /// How many numbers [`FmuModel::flatten_state`] writes for a state of `shape`.
    fn flat_len(shape: &[usize]) -> usize;
    /// The state as numbers, in a fixed order.
    fn flatten_state(state: &Self::State) -> Vec<f64>;
    /// The state of `shape` from [`FmuModel::flatten_state`]'s numbers.
    fn unflatten_state(shape: &[usize], flat: &[f64]) -> Result<Self::State, SimError>;
    /// The sizes of the output vectors: a simulator whose outputs have another shape than the
    /// table was built for is refused.
    fn output_shape(outputs: &Self::Outputs) -> Vec<usize>;

    /// Reads a Real output; NaN when `outputs` has no such slot.
    fn read_real(source: Self::RealSource, outputs: &Self::Outputs) -> f64;
    /// Writes a Real output; false when `outputs` has no such slot.
    fn write_real(source: Self::RealSource, outputs: &mut Self::Outputs, value: f64) -> bool;
    /// Reads a Boolean output.
    fn read_boolean(source: Self::BooleanSource, outputs: &Self::Outputs) -> bool;
    /// Writes a Boolean output.
    fn write_boolean(source: Self::BooleanSource, outputs: &mut Self::Outputs, value: bool);

    /// What an input outside its range does with these parameters.
    fn input_range(parameters: &Self::Parameters) -> InputRange;
    /// How far the host's communication point may be from the FMU's time and still be taken,
    /// with a warning (s).
    fn time_slack(parameters: &Self::Parameters) -> f64;
}
