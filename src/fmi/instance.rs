//! One FMU instance of a model `M` ([`FmuModel`]): the state machine's phase, the values the
//! host set, the model's engine (for the neck the [`crate::sim::Simulator`])
//! (built at `fmi2ExitInitializationMode`), the outputs of the last completed step and the
//! saved FMU states. Safe Rust only; `export.rs` turns C arguments into the slices used here.

use fmi_sys::fmi2::{
    fmi2CallbackFunctions, fmi2StatusKind, fmi2StatusKind_fmi2DoStepStatus,
    fmi2StatusKind_fmi2LastSuccessfulTime, fmi2StatusKind_fmi2PendingStatus,
    fmi2StatusKind_fmi2Terminated,
};

use super::fmu_model::FmuModel;
use super::fmu_state::{self, Experiment, SavedState, Values};
use super::logging::{Category, Logger};
use super::neck::AviatorNeck;
use super::state_machine::Phase;
use super::variables::{BaseType, Causality, Kind, TableError, Variable, VariableTable};
use crate::model::Model;
use crate::range::check_range;
use crate::sim::{InputRange, SimError};

/// How a call failed.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// `fmi2Error`: the instance enters the error phase.
    Error(String),
    /// `fmi2Discard`: the call could not be completed; the phase is set by the call.
    Discard(String),
}

/// Shorthand for an `fmi2Error` failure.
fn error<T>(message: impl Into<String>) -> Result<T, Failure> {
    Err(Failure::Error(message.into()))
}

/// Marks live instances; cleared when freed, so a stale handle is refused rather than used.
pub const INSTANCE_MAGIC: u64 = 0x4156_4e45_434b_464d;

/// An opaque handle of a saved FMU state, as given to the host (the address of a
/// [`SavedState`] of the instance's model).
pub type StateHandle = *const ();

/// Relative tolerance on the host's `currentCommunicationPoint` and `stopTime`.
const TIME_TOLERANCE: f64 = 1e-9;

/// One instance of the FMU of model `M`.
#[derive(Debug)]
pub struct Instance<M: FmuModel = AviatorNeck> {
    /// The host's logger.
    pub logger: Logger,
    phase: Phase,
    model: M::Data,
    table: VariableTable<M>,
    guid: String,
    model_hash: [u8; 32],
    /// Outputs and state sizes of a simulator with default parameters.
    initial_outputs: M::Outputs,
    state_shape: Vec<usize>,
    values: Values<M>,
    outputs: M::Outputs,
    /// Built at exit of initialisation (or earlier, to answer `fmi2GetReal` in initialisation
    /// mode); dropped when a parameter changes before that.
    simulator: Option<M::Engine>,
    experiment: Experiment,
    time: f64,
    last_successful_time: f64,
    terminated: bool,
    /// Boxed so that each handle given to the host keeps its address while the list grows.
    #[allow(clippy::vec_box)]
    saved: Vec<Box<SavedState<M>>>,
    /// Warnings of the current call: the call returns fmi2Warning and logs them.
    warnings: Vec<String>,
    /// Test seam: the next step fails with this error instead of advancing.
    #[cfg(test)]
    pub(crate) inject_step_failure: Option<SimError>,
}

/// Why an instance could not be created.
#[derive(Debug, thiserror::Error)]
pub enum InstantiateError {
    /// The simulator rejects the model.
    #[error("the model cannot be simulated: {0}")]
    Simulator(#[from] SimError),
    /// The variable table cannot be built.
    #[error("the variable table cannot be built: {0}")]
    Table(#[from] TableError),
}

/// The variable table of `M` with `data`, from an engine with default parameters.
pub fn table_of<M: FmuModel>(data: &M::Data) -> Result<VariableTable<M>, InstantiateError> {
    let engine = M::build(data, M::Parameters::default(), 0.0)?;
    Ok(M::table(&engine)?)
}

/// The variable table of the neck `model`, from a simulator with default parameters.
pub fn table_for(model: &Model) -> Result<VariableTable, InstantiateError> {
    table_of::<AviatorNeck>(model)
}

impl<M: FmuModel> Instance<M> {
    /// A new instance in the instantiated phase, every value at its default.
    pub fn new(
        model: M::Data,
        callbacks: fmi2CallbackFunctions,
        instance_name: &str,
        logging_on: bool,
    ) -> Result<Self, InstantiateError> {
        let sim = M::build(&model, M::Parameters::default(), 0.0)?;
        let table = M::table(&sim)?;
        let guid = table.guid();
        let model_hash = fmu_state::model_hash(&table, &model);
        let initial_outputs = M::outputs(&sim).clone();
        let state_shape = M::state_shape(M::state(&sim));
        Ok(Instance {
            logger: Logger::new(callbacks, instance_name, logging_on),
            phase: Phase::Instantiated,
            model,
            table,
            guid,
            model_hash,
            outputs: initial_outputs.clone(),
            initial_outputs,
            state_shape,
            values: Values::default(),
            simulator: None,
            experiment: Experiment::default(),
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            saved: Vec::new(),
            warnings: Vec::new(),
            #[cfg(test)]
            inject_step_failure: None,
        })
    }

    /// The GUID of this model's variable table.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The variable table.
    pub fn table(&self) -> &VariableTable<M> {
        &self.table
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Forces the phase (used by the export layer after Error/Fatal returns).
    pub fn set_phase(&mut self, phase: Phase) {
        self.phase = phase;
    }

    /// Communication time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Number of saved FMU states alive.
    pub fn saved_state_count(&self) -> usize {
        self.saved.len()
    }

    // ---- lifecycle ----

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Failure> {
        check_range("startTime", start_time, -1e9, 1e9, "s").map_err(fail_sim)?;
        if let Some(stop) = stop_time
            && !(stop.is_finite() && stop >= start_time)
        {
            return error(format!(
                "stopTime = {stop} s must be finite and not before startTime = {start_time} s"
            ));
        }
        if let Some(tol) = tolerance
            && !(tol.is_finite() && tol > 0.0)
        {
            return error(format!("tolerance = {tol} must be finite and positive"));
        }
        self.experiment = Experiment {
            start_time,
            stop_time,
            tolerance,
        };
        self.time = start_time;
        self.last_successful_time = start_time;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Failure> {
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`: builds the simulator from the parameters set.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Failure> {
        self.build_simulator()?;
        self.time = self.experiment.start_time;
        self.last_successful_time = self.time;
        self.terminated = false;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), Failure> {
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the state right after instantiate, every value at its default.
    /// Saved FMU states stay valid.
    pub fn reset(&mut self) -> Result<(), Failure> {
        self.phase = Phase::Instantiated;
        self.values = Values::default();
        self.outputs.clone_from(&self.initial_outputs);
        self.simulator = None;
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.terminated = false;
        Ok(())
    }

    /// Builds the simulator from the current parameters if there is none.
    fn build_simulator(&mut self) -> Result<(), Failure> {
        if self.simulator.is_some() {
            return Ok(());
        }
        let sim = M::build(
            &self.model,
            self.values.parameters,
            self.experiment.start_time,
        )
        .map_err(|e| Failure::Error(format!("the simulator cannot be built: {e}")))?;
        self.check_output_shape(M::outputs(&sim))?;
        let mut sim = sim;
        // The outputs at the end of initialisation are those of the initial inputs.
        M::set_inputs(&mut sim, self.values.inputs).map_err(fail_sim)?;
        M::refresh_outputs(&mut sim).map_err(fail_sim)?;
        self.outputs.clone_from(M::outputs(&sim));
        self.simulator = Some(sim);
        Ok(())
    }

    /// The table's output rows were sized from default parameters; refuse a simulator whose
    /// outputs have another shape rather than report wrong numbers.
    fn check_output_shape(&self, o: &M::Outputs) -> Result<(), Failure> {
        let t = &self.initial_outputs;
        let sizes = M::output_shape;
        if sizes(o) == sizes(t) {
            Ok(())
        } else {
            error(format!(
                "with these parameters the simulator has outputs of sizes {:?}, but the FMU's \
                 variables were built for {:?}",
                sizes(o),
                sizes(t)
            ))
        }
    }

    // ---- stepping ----

    /// `fmi2DoStep` from `t` over `h`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Failure> {
        if !(h.is_finite() && h > 0.0) {
            return error(format!(
                "communicationStepSize = {h} s must be finite and positive"
            ));
        }
        let tol = TIME_TOLERANCE * (1.0 + self.time.abs().max(t.abs()));
        let drift = t - self.time;
        // A host replaying rounded times (a CSV with 6 decimals) may be off by far more than
        // round-off: up to the model's slack (the neck: half an internal step) it continues
        // from the host's time, with a warning; beyond that the host is really out of step.
        let slack = M::time_slack(&self.values.parameters);
        let slack_name = M::TIME_SLACK_NAME;
        if !(t.is_finite() && drift.abs() <= tol.max(slack)) {
            return error(format!(
                "currentCommunicationPoint = {t} s does not match the FMU's time {} s (at most \
                 {slack_name}, {slack} s, apart)",
                self.time
            ));
        }
        if drift.abs() > tol {
            self.warnings.push(format!(
                "currentCommunicationPoint = {t} s differs from the FMU's time {} s by {drift:e} \
                 s (within {slack_name}); continuing from the host's time",
                self.time
            ));
        }
        let t_end = t + h;
        if let Some(stop) = self.experiment.stop_time
            && t_end > stop + tol
        {
            return error(format!(
                "the step from {t} s to {t_end} s goes past stopTime = {stop} s"
            ));
        }
        let inputs = self.values.inputs;
        let Some(sim) = self.simulator.as_mut() else {
            return error("no simulator: fmi2ExitInitializationMode did not complete");
        };
        if *M::inputs(sim) != inputs {
            M::set_inputs(sim, inputs).map_err(fail_sim)?;
        }
        // Integrate over h from the host's t, so the time never drifts from the host's (and the
        // core snaps a whole number of internal steps to the exact internal step, so hosts that
        // sum their time differently get the same numbers to the last bit).
        #[cfg(test)]
        let result = match self.inject_step_failure.take() {
            Some(e) => Err(e),
            None => M::advance_from(sim, t, h),
        };
        #[cfg(not(test))]
        let result = M::advance_from(sim, t, h);
        match result {
            Ok(()) => {
                self.outputs.clone_from(M::outputs(sim));
                self.time = t_end;
                self.last_successful_time = t_end;
                Ok(())
            }
            Err(SimError::StepFailed { time, reason }) => {
                self.outputs.clone_from(M::outputs(sim));
                self.time = time;
                self.last_successful_time = time;
                self.terminated = true;
                self.phase = Phase::StepFailed;
                Err(Failure::Discard(format!(
                    "the step from {t} s to {t_end} s could not be completed: {reason}; the \
                     simulation stops at {time} s (fmi2Terminated = true)"
                )))
            }
            Err(e) => Err(fail_sim(e)),
        }
    }

    /// `fmi2GetRealStatus`.
    pub fn real_status(&self, kind: fmi2StatusKind) -> Result<f64, Failure> {
        if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
            Ok(self.last_successful_time)
        } else {
            Err(self.unavailable_status(kind))
        }
    }

    /// `fmi2GetBooleanStatus`.
    pub fn boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, Failure> {
        if kind == fmi2StatusKind_fmi2Terminated {
            Ok(self.terminated)
        } else {
            Err(self.unavailable_status(kind))
        }
    }

    /// The answer to a status query this FMU cannot give: fmi2Discard with the reason.
    pub fn unavailable_status(&self, kind: fmi2StatusKind) -> Failure {
        let what = if kind == fmi2StatusKind_fmi2DoStepStatus
            || kind == fmi2StatusKind_fmi2PendingStatus
        {
            "it exists only after fmi2DoStep returned fmi2Pending, which this synchronous FMU \
             never does"
        } else {
            "this FMU provides only fmi2LastSuccessfulTime (Real) and fmi2Terminated (Boolean)"
        };
        Failure::Discard(format!("status kind {kind} is not available: {what}"))
    }

    // ---- values ----

    fn variable(&self, vr: u32, base: BaseType) -> Result<&Variable<M>, Failure> {
        match self.table.get(vr) {
            Some(v) if v.base_type() == base => Ok(v),
            Some(v) => error(format!(
                "value reference {vr} is {} ({}), not a {} variable",
                v.name,
                v.base_type().name(),
                base.name()
            )),
            None => error(format!(
                "no {} variable has value reference {vr}",
                base.name()
            )),
        }
    }

    /// In initialisation mode the outputs come from a simulator built from the parameters
    /// set so far.
    fn prepare_get(&mut self) -> Result<(), Failure> {
        if self.phase == Phase::InitializationMode {
            self.build_simulator()?;
        }
        Ok(())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Failure> {
        self.prepare_get()?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Some(source) = self.table.real_output(*vr) {
                *o = M::read_real(source, &self.outputs);
                continue;
            }
            *o = match self.variable(*vr, BaseType::Real)?.kind {
                Kind::RealParameter { get, .. } => get(&self.values.parameters),
                Kind::RealInput { get, .. } => get(&self.values.inputs),
                Kind::RealOutput { source, .. } => M::read_real(source, &self.outputs),
                Kind::IntegerParameter { .. } | Kind::BooleanOutput(_) => unreachable!("base type"),
            };
        }
        Ok(())
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Failure> {
        self.prepare_get()?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match self.variable(*vr, BaseType::Integer)?.kind {
                Kind::IntegerParameter { get, .. } => get(&self.values.parameters),
                _ => unreachable!("base type"),
            };
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), Failure> {
        self.prepare_get()?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match self.variable(*vr, BaseType::Boolean)?.kind {
                Kind::BooleanOutput(source) => M::read_boolean(source, &self.outputs),
                _ => unreachable!("base type"),
            };
        }
        Ok(())
    }

    /// Refuses setting `v` in the current phase, by causality.
    fn check_settable(&self, v: &Variable<M>) -> Result<(), Failure> {
        match v.causality() {
            Causality::Input => Ok(()),
            Causality::Parameter
                if matches!(self.phase, Phase::Instantiated | Phase::InitializationMode) =>
            {
                Ok(())
            }
            Causality::Parameter => error(format!(
                "{} is a fixed parameter; it can be set only before fmi2ExitInitializationMode \
                 (now in {})",
                v.name, self.phase
            )),
            Causality::Output => error(format!("{} is an output and cannot be set", v.name)),
        }
    }

    /// Applies new values at once (all were checked).
    fn commit(&mut self, new: Values<M>) {
        // Before the end of initialisation the simulator is a preview built from the values
        // set so far (the initial outputs depend on parameters and inputs): rebuild it on change.
        let initialising = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        if new.parameters != self.values.parameters
            || (initialising && new.inputs != self.values.inputs)
        {
            self.simulator = None;
        }
        self.values = new;
    }

    /// `fmi2SetReal`: every value is checked (finite, within the variable's min/max) before
    /// any is applied; a refusal names the variable.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Failure> {
        let mut new = self.values;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(vr, BaseType::Real)?;
            self.check_settable(v)?;
            match v.kind {
                Kind::RealParameter {
                    unit,
                    min,
                    max,
                    set,
                    ..
                } => {
                    check_range(&v.name, x, min, max, unit.name()).map_err(fail_sim)?;
                    set(&mut new.parameters, x);
                }
                Kind::RealInput {
                    unit,
                    min,
                    max,
                    set,
                    ..
                } => {
                    let checked = check_range(&v.name, x, min, max, unit.name());
                    let x = match (checked, M::input_range(&new.parameters)) {
                        (Ok(()), _) => x,
                        // NaN has no nearest value in the range: always refused.
                        (Err(e), InputRange::Clamp) if !x.is_nan() => {
                            let clamped = x.clamp(min, max);
                            self.warnings
                                .push(format!("{e}; clamped to {clamped} (input_range = 1)"));
                            clamped
                        }
                        (Err(e), _) => return Err(fail_sim(e)),
                    };
                    set(&mut new.inputs, x);
                }
                _ => return error(format!("{} cannot be set", v.name)),
            }
        }
        self.commit(new);
        Ok(())
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Failure> {
        let mut new = self.values;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.variable(vr, BaseType::Integer)?;
            self.check_settable(v)?;
            match v.kind {
                Kind::IntegerParameter { min, max, set, .. } => {
                    if x < min || x > max || !set(&mut new.parameters, x) {
                        return error(format!(
                            "{} = {x} is outside the allowed range [{min}, {max}]",
                            v.name
                        ));
                    }
                }
                _ => return error(format!("{} cannot be set", v.name)),
            }
        }
        self.commit(new);
        Ok(())
    }

    /// `fmi2SetBoolean`: no Boolean variable is settable.
    pub fn set_boolean(&mut self, vrs: &[u32]) -> Result<(), Failure> {
        for &vr in vrs {
            let v = self.variable(vr, BaseType::Boolean)?;
            self.check_settable(v)?;
        }
        Ok(())
    }

    /// `fmi2GetString` / `fmi2SetString`: this FMU has no String variables.
    pub fn no_string(&self, vrs: &[u32]) -> Result<(), Failure> {
        match vrs.first() {
            Some(vr) => error(format!("no String variable has value reference {vr}")),
            None => Ok(()),
        }
    }

    // ---- FMU states ----

    fn snapshot(&self) -> SavedState<M> {
        SavedState {
            phase: self.phase,
            experiment: self.experiment,
            time: self.time,
            last_successful_time: self.last_successful_time,
            terminated: self.terminated,
            values: self.values,
            outputs: self.outputs.clone(),
            simulator: self
                .simulator
                .as_ref()
                .map(|s| (*M::parameters(s), M::state(s).clone())),
        }
    }

    fn find_saved(&self, handle: StateHandle) -> Result<usize, Failure> {
        self.saved
            .iter()
            .position(|s| std::ptr::eq((&**s as *const SavedState<M>).cast::<()>(), handle))
            .ok_or_else(|| {
                Failure::Error(format!(
                    "FMU state {handle:p} was not created by this instance (or was freed)"
                ))
            })
    }

    fn register(&mut self, s: SavedState<M>) -> StateHandle {
        let b = Box::new(s);
        let handle: StateHandle = (&*b as *const SavedState<M>).cast();
        self.saved.push(b);
        handle
    }

    /// `fmi2GetFMUstate`: into `existing` if given (it must be one of ours), else a new state.
    pub fn get_fmu_state(&mut self, existing: Option<StateHandle>) -> Result<StateHandle, Failure> {
        let snapshot = self.snapshot();
        match existing {
            Some(handle) => {
                let i = self.find_saved(handle)?;
                *self.saved[i] = snapshot;
                Ok(handle)
            }
            None => Ok(self.register(snapshot)),
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure> {
        let i = self.find_saved(handle)?;
        let s = (*self.saved[i]).clone();
        self.restore(&s)
    }

    fn restore(&mut self, s: &SavedState<M>) -> Result<(), Failure> {
        match &s.simulator {
            Some((params, state)) => {
                let reuse = matches!(&self.simulator, Some(sim) if M::parameters(sim) == params);
                if !reuse {
                    let sim =
                        M::build(&self.model, *params, s.experiment.start_time).map_err(|e| {
                            Failure::Error(format!("the saved state cannot be restored: {e}"))
                        })?;
                    self.check_output_shape(M::outputs(&sim))?;
                    self.simulator = Some(sim);
                }
                let sim = self.simulator.as_mut().expect("just built");
                M::set_state(sim, state).map_err(fail_sim)?;
            }
            None => self.simulator = None,
        }
        self.phase = s.phase;
        self.experiment = s.experiment;
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.terminated = s.terminated;
        self.values = s.values;
        self.outputs.clone_from(&s.outputs);
        Ok(())
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_fmu_state(&mut self, handle: StateHandle) -> Result<(), Failure> {
        let i = self.find_saved(handle)?;
        self.saved.swap_remove(i);
        Ok(())
    }

    /// `fmi2SerializeFMUstate` (and its size).
    pub fn serialize_fmu_state(&self, handle: StateHandle) -> Result<Vec<u8>, Failure> {
        let i = self.find_saved(handle)?;
        Ok(fmu_state::serialize(
            &self.saved[i],
            &self.table,
            &self.model_hash,
        ))
    }

    /// `fmi2DeSerializeFMUstate`: checks the bytes and keeps them as a new saved state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<StateHandle, Failure> {
        let s = fmu_state::deserialize(
            bytes,
            &self.table,
            &self.model_hash,
            &self.state_shape,
            &self.initial_outputs,
        )
        .map_err(|e| Failure::Error(e.to_string()))?;
        Ok(self.register(s))
    }

    // ---- messages ----

    /// Logs the warnings of the call `function` (fmi2Warning) and forgets them; whether there
    /// were any.
    pub fn flush_warnings(&mut self, function: &str) -> bool {
        let any = !self.warnings.is_empty();
        for w in self.warnings.drain(..) {
            self.logger
                .log(Category::StatusWarning, &format!("{function}: {w}"));
        }
        any
    }

    /// Logs a failure of `function` and sets the phase it leads to.
    pub fn report(&mut self, function: &str, failure: &Failure) {
        match failure {
            Failure::Error(m) => {
                if self.phase != Phase::Fatal {
                    self.phase = Phase::Error;
                }
                self.logger.error(&format!("{function}: {m}"));
            }
            Failure::Discard(m) => self
                .logger
                .log(Category::StatusDiscard, &format!("{function}: {m}")),
        }
    }
}

fn fail_sim(e: impl std::fmt::Display) -> Failure {
    Failure::Error(e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::{capturing_callbacks, messages, neck_model, neck_model_renamed};

    fn instance(name: &str) -> Instance {
        Instance::new(neck_model(), capturing_callbacks(), name, true).unwrap()
    }

    fn vr(inst: &Instance, name: &str) -> u32 {
        inst.table()
            .by_name(name)
            .unwrap_or_else(|| panic!("{name}"))
            .value_reference
    }

    fn initialised(name: &str, stop: Option<f64>) -> Instance {
        let mut i = instance(name);
        i.setup_experiment(None, 0.0, stop).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }

    fn error_text(r: Result<(), Failure>) -> String {
        match r {
            Err(Failure::Error(m)) => m,
            other => panic!("expected an error, got {other:?}"),
        }
    }

    #[test]
    fn values_set_while_instantiated_survive_initialisation() {
        let mut i = instance("set-instantiated");
        let lz = vr(&i, "load_factor.z");
        let mass = vr(&i, "helmet.mass");
        i.set_real(&[lz, mass], &[-7.0, 2.0]).unwrap();
        i.setup_experiment(None, 1.5, Some(3.0)).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let mut out = [0.0; 2];
        i.get_real(&[lz, mass], &mut out).unwrap();
        assert_eq!(out, [-7.0, 2.0]);
        assert_eq!(i.simulator.as_ref().unwrap().parameters().helmet.mass, 2.0);
        assert_eq!(i.time(), 1.5);
        i.do_step(1.5, 0.5).unwrap();
        assert_eq!(i.time(), 2.0);
        assert_eq!(i.simulator.as_ref().unwrap().inputs().load_factor.z, -7.0);
    }

    #[test]
    fn get_real_of_every_real_variable_reads_its_row() {
        let mut i = initialised("get-every-real", None);
        i.do_step(0.0, 0.05).unwrap();
        // Every Real variable, outputs mixed with parameters and inputs, in reverse order.
        let rows: Vec<(u32, f64)> = i
            .table()
            .variables()
            .iter()
            .rev()
            .filter_map(|v| {
                let expected = match v.kind {
                    Kind::RealParameter { get, .. } => get(&i.values.parameters),
                    Kind::RealInput { get, .. } => get(&i.values.inputs),
                    Kind::RealOutput { source, .. } => i.outputs.values()[source],
                    _ => return None,
                };
                Some((v.value_reference, expected))
            })
            .collect();
        let vrs: Vec<u32> = rows.iter().map(|r| r.0).collect();
        let mut got = vec![f64::NAN; vrs.len()];
        i.get_real(&vrs, &mut got).unwrap();
        assert!(rows.iter().any(|r| r.1 != 0.0));
        for ((vr, expected), got) in rows.iter().zip(&got) {
            assert_eq!(got.to_bits(), expected.to_bits(), "value reference {vr}");
        }
        // A Boolean's or a missing value reference is still refused by name.
        let held = vr(&i, "posture_held");
        let m = error_text(i.get_real(&[vrs[0], held], &mut [0.0; 2]));
        assert!(
            m.contains("posture_held") && m.contains("not a Real"),
            "{m}"
        );
        let m = error_text(i.get_real(&[99_999], &mut [0.0]));
        assert!(m.contains("99999"), "{m}");
    }

    #[test]
    fn bad_values_are_refused_with_the_variable_name_and_change_nothing() {
        let mut i = initialised("bad-values", None);
        let lx = vr(&i, "load_factor.x");
        let lz = vr(&i, "load_factor.z");
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e9, -15.000001] {
            let m = error_text(i.set_real(&[lx, lz], &[0.5, bad]));
            assert!(m.contains("load_factor.z"), "{m}");
            let mut out = [0.0; 2];
            i.get_real(&[lx, lz], &mut out).unwrap();
            assert_eq!(out, [0.0, -1.0], "nothing applied after refusing {bad}");
        }
        i.set_real(&[lz], &[-15.0]).unwrap();
    }

    #[test]
    fn parameters_are_fixed_after_initialisation_and_outputs_never_settable() {
        let mut i = initialised("fixed", None);
        let m = error_text(i.set_real(&[vr(&i, "helmet.mass")], &[1.0]));
        assert!(m.contains("helmet.mass is a fixed parameter"), "{m}");
        let m = error_text(i.set_integer(&[vr(&i, "fatigue.model")], &[1]));
        assert!(m.contains("fatigue.model"), "{m}");
        let m = error_text(i.set_real(&[vr(&i, "muscle.stern_mast.force")], &[1.0]));
        assert!(m.contains("muscle.stern_mast.force is an output"), "{m}");
        let m = error_text(i.set_boolean(&[vr(&i, "posture_held")]));
        assert!(m.contains("posture_held is an output"), "{m}");
    }

    #[test]
    fn integer_codes_outside_their_enum_and_wrong_types_are_refused() {
        let mut i = instance("codes");
        let criterion = vr(&i, "load_sharing.criterion");
        i.set_integer(&[criterion], &[3]).unwrap();
        assert_eq!(
            i.values.parameters.criterion,
            crate::load_sharing::Criterion::FatigueWeighted
        );
        let m = error_text(i.set_integer(&[criterion], &[4]));
        assert!(m.contains("load_sharing.criterion = 4"), "{m}");
        let m = error_text(i.set_real(&[criterion], &[1.0]));
        assert!(m.contains("not a Real variable"), "{m}");
        let m = error_text(i.set_real(&[99_999], &[1.0]));
        assert!(m.contains("99999"), "{m}");
        let m = error_text(i.no_string(&[0]));
        assert!(m.contains("String"), "{m}");
    }

    #[test]
    fn steps_must_start_at_the_fmu_time_and_stop_at_stop_time() {
        let mut i = initialised("times", Some(1.0));
        assert!(error_text(i.do_step(0.0, 0.0)).contains("communicationStepSize"));
        assert!(error_text(i.do_step(0.0, f64::NAN)).contains("communicationStepSize"));
        assert!(error_text(i.do_step(0.1, 0.1)).contains("does not match"));
        i.do_step(0.0, 0.25).unwrap();
        // Tiny drift of the host's clock is tolerated; the FMU ends at the host's t + h.
        i.do_step(0.25 + 1e-13, 0.25).unwrap();
        assert_eq!(i.time(), 0.25 + 1e-13 + 0.25);
        assert!(error_text(i.do_step(i.time(), 0.6)).contains("past stopTime"));
    }

    #[test]
    fn a_step_that_fails_is_discarded_and_reports_terminated_at_the_last_good_time() {
        let mut i = initialised("discard", None);
        i.do_step(0.0, 0.5).unwrap();
        i.inject_step_failure = Some(SimError::StepFailed {
            time: 0.7,
            reason: "load sharing did not converge".into(),
        });
        match i.do_step(0.5, 0.5) {
            Err(Failure::Discard(m)) => {
                assert!(m.contains("did not converge") && m.contains("0.7"), "{m}")
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(i.phase(), Phase::StepFailed);
        assert_eq!(
            i.real_status(fmi2StatusKind_fmi2LastSuccessfulTime),
            Ok(0.7)
        );
        assert_eq!(i.boolean_status(fmi2StatusKind_fmi2Terminated), Ok(true));
        assert!(matches!(
            i.real_status(fmi2StatusKind_fmi2DoStepStatus),
            Err(Failure::Discard(_))
        ));
        i.terminate().unwrap();
    }

    fn run(i: &mut Instance, steps: usize) -> Vec<u8> {
        let lz = vr(i, "load_factor.z");
        for k in 0..steps {
            i.set_real(&[lz], &[-1.0 - k as f64]).unwrap();
            let t = i.time();
            i.do_step(t, 0.01).unwrap();
        }
        let h = i.get_fmu_state(None).unwrap();
        let bytes = i.serialize_fmu_state(h).unwrap();
        i.free_fmu_state(h).unwrap();
        bytes
    }

    #[test]
    fn reset_restores_every_default_and_a_rerun_is_identical() {
        let mut i = instance("reset");
        let fresh = {
            let h = i.get_fmu_state(None).unwrap();
            let b = i.serialize_fmu_state(h).unwrap();
            i.free_fmu_state(h).unwrap();
            b
        };
        let mass = vr(&i, "helmet.mass");
        i.set_real(&[mass], &[3.0]).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let first = run(&mut i, 5);
        i.reset().unwrap();
        assert_eq!(i.phase(), Phase::Instantiated);
        let after_reset = {
            let h = i.get_fmu_state(None).unwrap();
            let b = i.serialize_fmu_state(h).unwrap();
            i.free_fmu_state(h).unwrap();
            b
        };
        assert_eq!(
            after_reset, fresh,
            "reset gives the state right after instantiate"
        );
        i.set_real(&[mass], &[3.0]).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(run(&mut i, 5), first);
    }

    #[test]
    fn saved_states_restore_and_continue_identically() {
        let mut a = initialised("save-a", None);
        run(&mut a, 3);
        let h = a.get_fmu_state(None).unwrap();
        let saved_bytes = a.serialize_fmu_state(h).unwrap();
        let outputs_at_save = a.outputs.clone();
        let straight = run(&mut a, 4);
        let straight_states = {
            a.set_fmu_state(h).unwrap();
            trajectory(&mut a, 4)
        };
        a.set_fmu_state(h).unwrap();
        assert_eq!(a.serialize_fmu_state(h).unwrap(), saved_bytes);
        assert_eq!(run(&mut a, 4), straight, "restored in place: bit for bit");

        let mut b = instance("save-b");
        let hb = b.deserialize_fmu_state(&saved_bytes).unwrap();
        b.set_fmu_state(hb).unwrap();
        assert_eq!(b.phase(), Phase::StepComplete);
        assert_eq!(b.outputs, outputs_at_save, "outputs restored exactly");
        assert_eq!(
            trajectory(&mut b, 4),
            straight_states,
            "restored in another instance"
        );
        // Updating a state in place reuses the handle.
        assert_eq!(b.get_fmu_state(Some(hb)).unwrap(), hb);
        assert_eq!(b.saved_state_count(), 1);
        b.free_fmu_state(hb).unwrap();
        assert!(error_text(b.set_fmu_state(hb)).contains("not created by this instance"));
        assert!(error_text(b.free_fmu_state(h)).contains("not created by this instance"));
    }

    /// The simulator state and every Real output after each of `steps` steps of [`run`]'s
    /// input sequence.
    fn trajectory(i: &mut Instance, steps: usize) -> Vec<Vec<f64>> {
        let lz = vr(i, "load_factor.z");
        let outputs: Vec<u32> = i
            .table()
            .variables()
            .iter()
            .filter(|v| v.causality() == Causality::Output && v.base_type() == BaseType::Real)
            .map(|v| v.value_reference)
            .collect();
        (0..steps)
            .map(|k| {
                i.set_real(&[lz], &[-1.0 - k as f64]).unwrap();
                let t = i.time();
                i.do_step(t, 0.01).unwrap();
                let mut row = i.simulator.as_ref().unwrap().state().flatten();
                let mut y = vec![0.0; outputs.len()];
                i.get_real(&outputs, &mut y).unwrap();
                row.extend(y);
                row
            })
            .collect()
    }

    #[test]
    fn states_of_another_model_are_refused() {
        let mut a = initialised("other-a", None);
        let h = a.get_fmu_state(None).unwrap();
        let bytes = a.serialize_fmu_state(h).unwrap();
        let mut other: Instance = Instance::new(
            neck_model_renamed(0, "renamed"),
            capturing_callbacks(),
            "other-b",
            true,
        )
        .unwrap();
        let m = match other.deserialize_fmu_state(&bytes) {
            Err(Failure::Error(m)) => m,
            r => panic!("{r:?}"),
        };
        assert!(m.contains("another model"), "{m}");
        assert_eq!(other.saved_state_count(), 0);
    }

    #[test]
    fn reports_go_to_the_host_logger_and_move_to_the_error_phase() {
        let mut i = instance("report");
        i.report(
            "fmi2SetReal",
            &Failure::Error("helmet.mass = NaN is outside".into()),
        );
        assert_eq!(i.phase(), Phase::Error);
        let log = messages("report");
        assert!(
            log.iter()
                .any(|m| m == "fmi2SetReal: helmet.mass = NaN is outside"),
            "{log:?}"
        );
    }
}
