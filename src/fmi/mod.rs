//! The FMI 2.0 Co-Simulation layer: the only unsafe code of the crate.
//!
//! * [`export`]: the 34 exported `fmi2*` functions (null checks, panic guard, state machine);
//! * [`models`]: the models the library serves and `fmi2Instantiate`'s choice by GUID;
//! * [`fmu_model`]: what a served model provides ([`FmuModel`]); [`neck`] (AviatorNeck, the
//!   [`crate::sim::Simulator`]) and [`g_profile_source`] (GProfileSource, a +Gz profile);
//! * [`osim_task`]: a user's OpenSim model and config (OsimTask, [`crate::osim_task`]);
//! * [`quasi_static`]: what the two quasi-static FMUs (elbow, task) share: state, outputs, steps;
//! * [`component`]: an instance of any model as the exported functions see it;
//! * [`instance`]: one instance: values, simulator, outputs, saved states;
//! * [`state_machine`]: the allowed calls per state;
//! * [`variables`]: the one variable table (value references, get/set, XML, GUID);
//! * [`description`]: modelDescription.xml and documentation/index.html from the table;
//! * [`fmu_state`]: saved FMU states and their versioned, checksummed bytes;
//! * [`logging`]: messages through the host's logger;
//! * [`resources`]: `fmuResourceLocation` and the model file in `resources/`.
//!
//! No global state: everything lives in the [`instance::Instance`] behind each handle and is
//! freed in `fmi2FreeInstance`, so instances are independent in any thread and the library
//! unloads cleanly.

pub mod component;
pub mod description;
pub mod elbow;
pub mod export;
pub mod fmu_model;
pub mod fmu_state;
pub mod g_profile_source;
pub mod instance;
pub mod logging;
pub mod models;
pub mod neck;
pub mod osim_task;
pub mod quasi_static;
pub mod resources;
pub mod state_machine;
#[cfg(test)]
pub(crate) mod test_support;
pub mod variables;

pub use fmu_model::FmuModel;

/// `modelIdentifier` of AviatorNeck: the name of the FMU and of its shared library.
pub const MODEL_IDENTIFIER: &str = "AviatorNeck";
/// `DefaultExperiment` stop time (s).
pub const DEFAULT_STOP_TIME: f64 = 10.0;
/// `DefaultExperiment` communication step (s).
pub const DEFAULT_STEP_SIZE: f64 = 0.01;

/// Everything the packager writes from one model: the variable table, modelDescription.xml and
/// documentation/index.html.
#[derive(Debug, Clone)]
pub struct Description<M: FmuModel = neck::AviatorNeck> {
    /// The variable table.
    pub table: variables::VariableTable<M>,
    /// modelDescription.xml.
    pub model_description: String,
    /// documentation/index.html.
    pub documentation: String,
    /// `modelIdentifier`: the FMU's and its shared library's name.
    pub identifier: String,
}

impl Description {
    /// Builds the table and both documents for the neck `model`, exactly as an instance built
    /// from the same model file would see it.
    pub fn new(model: &crate::model::Model) -> Result<Self, instance::InstantiateError> {
        Description::of(model)
    }
}

impl<M: FmuModel> Description<M> {
    /// Builds the table and both documents of `M` with `data`.
    pub fn of(data: &M::Data) -> Result<Self, instance::InstantiateError> {
        let table = instance::table_of::<M>(data)?;
        let name = M::data_name(data);
        let identifier = M::identifier(data);
        Ok(Description {
            model_description: description::model_description_xml_as(
                &table,
                &name,
                &identifier,
                &M::license(data),
            ),
            documentation: M::documentation(&table, &name),
            table,
            identifier,
        })
    }
}
