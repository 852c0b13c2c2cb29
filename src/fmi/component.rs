//! The face every instance shows the exported functions, whatever its model: the calls of
//! [`Instance`] as an object-safe trait, so that `export.rs` is written once for all models and
//! a component handle is the address of a [`Handle`] holding a `Box<dyn Component>`.

use fmi_sys::fmi2::fmi2StatusKind;

use super::fmu_model::FmuModel;
use super::instance::{Failure, INSTANCE_MAGIC, Instance, StateHandle};
use super::logging::Logger;
use super::state_machine::Phase;

/// What the host gets from `fmi2Instantiate`: a magic number, checked before every use so that
/// a freed or foreign handle is refused, then the instance.
#[repr(C)]
pub struct Handle {
    /// [`INSTANCE_MAGIC`] while the instance is alive.
    pub magic: u64,
    /// The instance, of whichever model the GUID chose.
    pub component: Box<dyn Component>,
}

impl Handle {
    /// A live handle of `component`.
    pub fn new(component: Box<dyn Component>) -> Self {
        Handle {
            magic: INSTANCE_MAGIC,
            component,
        }
    }
}

/// The calls of the FMI 2.0 Co-Simulation interface on one instance (see [`Instance`]).
#[allow(missing_docs)]
pub trait Component {
    /// The instance itself, for tests that reach into a model's instance.
    fn as_any(&mut self) -> &mut dyn std::any::Any;
    fn logger(&mut self) -> &mut Logger;
    fn phase(&self) -> Phase;
    fn set_phase(&mut self, phase: Phase);
    fn guid(&self) -> &str;
    fn flush_warnings(&mut self, function: &str) -> bool;
    fn report(&mut self, function: &str, failure: &Failure);
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Failure>;
    fn enter_initialization_mode(&mut self) -> Result<(), Failure>;
    fn exit_initialization_mode(&mut self) -> Result<(), Failure>;
    fn terminate(&mut self) -> Result<(), Failure>;
    fn reset(&mut self) -> Result<(), Failure>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Failure>;
    fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, Failure>;
    fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, Failure>;
    fn unavailable_status(&self, kind: fmi2StatusKind) -> Failure;
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Failure>;
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Failure>;
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), Failure>;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure>;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure>;
    fn set_boolean(&mut self, vrs: &[u32]) -> Result<(), Failure>;
    fn no_string(&self, vrs: &[u32]) -> Result<(), Failure>;
    fn get_fmu_state(&mut self, existing: Option<StateHandle>) -> Result<StateHandle, Failure>;
    fn set_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure>;
    fn free_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure>;
    fn serialize_fmu_state(&self, handle: StateHandle) -> Result<Vec<u8>, Failure>;
    fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<StateHandle, Failure>;
}

impl<M: FmuModel> Component for Instance<M> {
    fn as_any(&mut self) -> &mut dyn std::any::Any {
        self
    }

    fn logger(&mut self) -> &mut Logger {
        &mut self.logger
    }

    fn phase(&self) -> Phase {
        Instance::<M>::phase(self)
    }

    fn set_phase(&mut self, phase: Phase) {
        Instance::<M>::set_phase(self, phase)
    }

    fn guid(&self) -> &str {
        Instance::<M>::guid(self)
    }

    fn flush_warnings(&mut self, function: &str) -> bool {
        Instance::<M>::flush_warnings(self, function)
    }

    fn report(&mut self, function: &str, failure: &Failure) {
        Instance::<M>::report(self, function, failure)
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Failure> {
        Instance::<M>::setup_experiment(self, tolerance, start_time, stop_time)
    }

    fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        Instance::<M>::enter_initialization_mode(self)
    }

    fn exit_initialization_mode(&mut self) -> Result<(), Failure> {
        Instance::<M>::exit_initialization_mode(self)
    }

    fn terminate(&mut self) -> Result<(), Failure> {
        Instance::<M>::terminate(self)
    }

    fn reset(&mut self) -> Result<(), Failure> {
        Instance::<M>::reset(self)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Failure> {
        Instance::<M>::do_step(self, t, h)
    }

    fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, Failure> {
        Instance::<M>::real_status(self, kind)
    }

    fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, Failure> {
        Instance::<M>::boolean_status(self, kind)
    }

    fn unavailable_status(&self, kind: fmi2StatusKind) -> Failure {
        Instance::<M>::unavailable_status(self, kind)
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Failure> {
        Instance::<M>::get_real(self, vrs, out)
    }

    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Failure> {
        Instance::<M>::get_integer(self, vrs, out)
    }

    fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), Failure> {
        Instance::<M>::get_boolean(self, vrs, out)
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        Instance::<M>::set_real(self, vrs, values)
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        Instance::<M>::set_integer(self, vrs, values)
    }

    fn set_boolean(&mut self, vrs: &[u32]) -> Result<(), Failure> {
        Instance::<M>::set_boolean(self, vrs)
    }

    fn no_string(&self, vrs: &[u32]) -> Result<(), Failure> {
        Instance::<M>::no_string(self, vrs)
    }

    fn get_fmu_state(&mut self, existing: Option<StateHandle>) -> Result<StateHandle, Failure> {
        Instance::<M>::get_fmu_state(self, existing)
    }

    fn set_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure> {
        Instance::<M>::set_fmu_state(self, handle)
    }

    fn free_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure> {
        Instance::<M>::free_fmu_state(self, handle)
    }

    fn serialize_fmu_state(&self, handle: StateHandle) -> Result<Vec<u8>, Failure> {
        Instance::<M>::serialize_fmu_state(self, handle)
    }

    fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<StateHandle, Failure> {
        Instance::<M>::deserialize_fmu_state(self, bytes)
    }
}
