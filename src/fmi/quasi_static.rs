//! What the quasi-static fatigable FMUs share (ElbowFatigue, [`super::elbow`]; a user's task,
//! [`super::osim_task`]): each instant is evaluated from the inputs (static optimisation at
//! rest), and only the muscles' fatigue compartments carry over from one instant to the next.
//! So their state is the time and the compartments, their outputs one flat buffer, and a
//! communication step is whole internal fatigue steps with an evaluation after each. A model
//! supplies [`QuasiStatic`]; its `FmuModel` methods call the functions here.

use crate::fatigue::MuscleFatigue;
use crate::sim::SimError;

/// Time (s) and each muscle's [`MuscleFatigue::write_values`].
#[derive(Debug, Clone, PartialEq)]
pub struct FatigueState {
    /// The FMU's time (s).
    pub time: f64,
    /// [`MuscleFatigue::N_VALUES`] numbers per muscle or actuator.
    pub fatigue: Vec<f64>,
}

/// The outputs: one flat buffer, each output at its offset.
pub type FlatOutputs = Vec<f64>;

/// A quasi-static engine as its FMU drives it.
pub trait QuasiStatic {
    /// The engine's own error.
    type Error: std::fmt::Display;
    /// Evaluates the instant at the current inputs and writes the outputs.
    fn evaluate(&mut self) -> Result<(), Self::Error>;
    /// Moves the fatigue compartments over `dt` (s) with the last instant's activations.
    fn step_fatigue(&mut self, dt: f64) -> Result<(), Self::Error>;
    /// Each muscle's fatigue state.
    fn fatigue(&self) -> &[MuscleFatigue];
    /// Replaces every muscle's fatigue state.
    fn set_fatigue(&mut self, fatigue: &[MuscleFatigue]) -> Result<(), Self::Error>;
    /// The internal fatigue step (s).
    fn internal_step(&self) -> f64;
    /// The FMU's state.
    fn state_mut(&mut self) -> &mut FatigueState;
}

fn model_error(e: impl std::fmt::Display) -> SimError {
    SimError::Model(e.to_string())
}

fn bad_state(e: impl std::fmt::Display) -> SimError {
    SimError::BadState(e.to_string())
}

/// Evaluates the instant at the current inputs (`refresh_outputs`).
pub fn refresh<E: QuasiStatic>(engine: &mut E) -> Result<(), SimError> {
    engine.evaluate().map_err(model_error)
}

/// Copies the engine's compartments into its FMU state.
pub fn write_state<E: QuasiStatic>(engine: &mut E) -> Result<(), SimError> {
    let n = MuscleFatigue::N_VALUES;
    let fatigue = engine.fatigue().to_vec();
    let state = engine.state_mut();
    for (k, m) in fatigue.iter().enumerate() {
        m.write_values(&mut state.fatigue[n * k..n * (k + 1)])
            .map_err(bad_state)?;
    }
    Ok(())
}

/// Advances from the host's time `t` (s) by `h` (s): the instant at the inputs now, then whole
/// internal fatigue steps, each followed by an evaluation.
pub fn advance_from<E: QuasiStatic>(engine: &mut E, t: f64, h: f64) -> Result<(), SimError> {
    let fail = |time: f64, e: E::Error| SimError::StepFailed {
        time,
        reason: e.to_string(),
    };
    let step = engine.internal_step();
    let n = (h / step - 1e-9).ceil().max(1.0);
    // Hosts that count time differently (sums of the step, integer nanoseconds) pass an h off
    // by an ulp or so: a whole number of internal steps is taken with the internal step itself,
    // so that every host reads the same numbers.
    let dt = if (n * step - h).abs() <= 1e-9 * h {
        step
    } else {
        h / n
    };
    // The inputs may have changed since the last evaluation: the first step's target loads are
    // those of the inputs now.
    engine.evaluate().map_err(|e| fail(t, e))?;
    for k in 0..n as u64 {
        let time = t + k as f64 * dt;
        engine.step_fatigue(dt).map_err(|e| fail(time, e))?;
        engine.evaluate().map_err(|e| fail(time, e))?;
    }
    engine.state_mut().time = t + h;
    write_state(engine)
}

/// Restores a saved state: its compartments into the engine, then the instant evaluated.
pub fn set_state<E: QuasiStatic>(engine: &mut E, state: &FatigueState) -> Result<(), SimError> {
    let n = MuscleFatigue::N_VALUES;
    let mut fatigue = engine.fatigue().to_vec();
    if state.fatigue.len() != n * fatigue.len() {
        return Err(SimError::BadState(format!(
            "{} fatigue numbers for {} muscles ({n} each)",
            state.fatigue.len(),
            fatigue.len()
        )));
    }
    for (k, m) in fatigue.iter_mut().enumerate() {
        m.read_values(&state.fatigue[n * k..n * (k + 1)])
            .map_err(bad_state)?;
    }
    engine.set_fatigue(&fatigue).map_err(bad_state)?;
    *engine.state_mut() = state.clone();
    refresh(engine)
}

/// The state's shape: the number of compartment values.
pub fn state_shape(state: &FatigueState) -> Vec<usize> {
    vec![state.fatigue.len()]
}

/// The flat length of a state of `shape`: the time and the compartments.
pub fn flat_len(shape: &[usize]) -> usize {
    1 + shape.iter().sum::<usize>()
}

/// The state as numbers: the time, then the compartments.
pub fn flatten_state(state: &FatigueState) -> Vec<f64> {
    let mut v = Vec::with_capacity(1 + state.fatigue.len());
    v.push(state.time);
    v.extend_from_slice(&state.fatigue);
    v
}

/// [`flatten_state`] undone, refusing a wrong length or a non-finite time.
pub fn unflatten_state(shape: &[usize], flat: &[f64]) -> Result<FatigueState, SimError> {
    let want = flat_len(shape);
    match flat {
        [time, fatigue @ ..] if flat.len() == want && time.is_finite() => Ok(FatigueState {
            time: *time,
            fatigue: fatigue.to_vec(),
        }),
        _ => Err(SimError::BadState(format!(
            "expected a finite time and {} fatigue numbers, got {} numbers",
            want - 1,
            flat.len()
        ))),
    }
}

/// The outputs' shape: the buffer's length.
pub fn output_shape(outputs: &FlatOutputs) -> Vec<usize> {
    vec![outputs.len()]
}

/// The Real output at `offset` (NaN beyond the buffer).
pub fn read_real(offset: usize, outputs: &FlatOutputs) -> f64 {
    outputs.get(offset).copied().unwrap_or(f64::NAN)
}

/// Writes the Real output at `offset`; false beyond the buffer.
pub fn write_real(offset: usize, outputs: &mut FlatOutputs, value: f64) -> bool {
    match outputs.get_mut(offset) {
        Some(slot) => {
            *slot = value;
            true
        }
        None => false,
    }
}

/// The Boolean output at `offset` (stored as 0 or 1).
pub fn read_boolean(offset: usize, outputs: &FlatOutputs) -> bool {
    outputs.get(offset).is_some_and(|v| *v != 0.0)
}

/// Writes the Boolean output at `offset` as 0 or 1.
pub fn write_boolean(offset: usize, outputs: &mut FlatOutputs, value: bool) {
    if let Some(slot) = outputs.get_mut(offset) {
        *slot = f64::from(u8::from(value));
    }
}

/// The `FmuModel` methods of a quasi-static model (the accessors, and each function of this
/// module of its name); written inside `impl FmuModel for M` whose `Engine` implements
/// [`QuasiStatic`] and has the fields `parameters` (with `internal_step`, s), `inputs`, `state`
/// and `outputs`, and whose `State` and `Outputs` are [`FatigueState`] and [`FlatOutputs`].
macro_rules! quasi_static_fmu_methods {
    () => {
        fn parameters(engine: &Self::Engine) -> &Self::Parameters {
            &engine.parameters
        }

        fn inputs(engine: &Self::Engine) -> &Self::Inputs {
            &engine.inputs
        }

        fn set_inputs(
            engine: &mut Self::Engine,
            inputs: Self::Inputs,
        ) -> Result<(), $crate::sim::SimError> {
            engine.inputs = inputs;
            Ok(())
        }

        fn input_range(_parameters: &Self::Parameters) -> $crate::sim::InputRange {
            $crate::sim::InputRange::Refuse
        }

        fn time_slack(parameters: &Self::Parameters) -> f64 {
            0.5 * parameters.internal_step
        }

        fn refresh_outputs(engine: &mut Self::Engine) -> Result<(), $crate::sim::SimError> {
            $crate::fmi::quasi_static::refresh(engine)
        }

        fn outputs(engine: &Self::Engine) -> &Self::Outputs {
            &engine.outputs
        }

        fn advance_from(
            engine: &mut Self::Engine,
            t: f64,
            h: f64,
        ) -> Result<(), $crate::sim::SimError> {
            $crate::fmi::quasi_static::advance_from(engine, t, h)
        }

        fn state(engine: &Self::Engine) -> &Self::State {
            &engine.state
        }

        fn set_state(
            engine: &mut Self::Engine,
            state: &Self::State,
        ) -> Result<(), $crate::sim::SimError> {
            $crate::fmi::quasi_static::set_state(engine, state)
        }

        fn state_shape(state: &Self::State) -> Vec<usize> {
            $crate::fmi::quasi_static::state_shape(state)
        }

        fn flat_len(shape: &[usize]) -> usize {
            $crate::fmi::quasi_static::flat_len(shape)
        }

        fn flatten_state(state: &Self::State) -> Vec<f64> {
            $crate::fmi::quasi_static::flatten_state(state)
        }

        fn unflatten_state(
            shape: &[usize],
            flat: &[f64],
        ) -> Result<Self::State, $crate::sim::SimError> {
            $crate::fmi::quasi_static::unflatten_state(shape, flat)
        }

        fn output_shape(outputs: &Self::Outputs) -> Vec<usize> {
            $crate::fmi::quasi_static::output_shape(outputs)
        }

        fn read_real(offset: usize, outputs: &Self::Outputs) -> f64 {
            $crate::fmi::quasi_static::read_real(offset, outputs)
        }

        fn write_real(offset: usize, outputs: &mut Self::Outputs, value: f64) -> bool {
            $crate::fmi::quasi_static::write_real(offset, outputs, value)
        }

        fn read_boolean(offset: usize, outputs: &Self::Outputs) -> bool {
            $crate::fmi::quasi_static::read_boolean(offset, outputs)
        }

        fn write_boolean(offset: usize, outputs: &mut Self::Outputs, value: bool) {
            $crate::fmi::quasi_static::write_boolean(offset, outputs, value)
        }
    };
}
pub(crate) use quasi_static_fmu_methods;
