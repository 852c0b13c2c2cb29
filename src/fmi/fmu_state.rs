//! Saved FMU states (`fmi2GetFMUstate`) and their serialized form.
//!
//! Layout of the bytes (little-endian):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `AVNECKst` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 32 | model hash: SHA-256 of the variable table, crate version and model ([`model_hash`]) |
//! | 8 | payload length n |
//! | n | payload: the fields of [`SavedState`], parameters/inputs/outputs in table order |
//! | 4 | CRC-32 of everything before it |
//!
//! Reading checks each of these in turn, then every value (ranges of parameters and inputs,
//! sizes of the simulator state), so bytes from another model, another version or random
//! garbage are refused with a message saying why.

use sha2::{Digest, Sha256};

use super::fmu_model::FmuModel;
use super::neck::AviatorNeck;
use super::state_machine::Phase;
use super::variables::{Kind, VariableTable};
use crate::range::check_range;

/// Magic bytes opening every serialized state.
pub const MAGIC: [u8; 8] = *b"AVNECKst";
/// Version of the byte layout; bumped whenever it changes.
pub const FORMAT_VERSION: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 32 + 8;

/// What the host sets: parameters and inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Values<M: FmuModel = AviatorNeck> {
    /// Parameters.
    pub parameters: M::Parameters,
    /// Inputs.
    pub inputs: M::Inputs,
}

/// `fmi2SetupExperiment`'s arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Start time (s).
    pub start_time: f64,
    /// Stop time, if defined (s).
    pub stop_time: Option<f64>,
    /// Tolerance, if defined (recorded; the fixed-step core does not use it) (1).
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// A copy of everything an instance needs to continue from a point, bit for bit.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedState<M: FmuModel = AviatorNeck> {
    /// State-machine phase.
    pub phase: Phase,
    /// Experiment settings.
    pub experiment: Experiment,
    /// Communication time (s).
    pub time: f64,
    /// End of the last completed communication step (s).
    pub last_successful_time: f64,
    /// Whether the FMU asked to stop (after a discarded step).
    pub terminated: bool,
    /// Parameters and inputs as set.
    pub values: Values<M>,
    /// Outputs of the last completed step.
    pub outputs: M::Outputs,
    /// The simulator's parameters and state, once it exists.
    pub simulator: Option<(M::Parameters, M::State)>,
}

/// Why bytes were refused.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum StateError {
    /// Fewer bytes than a header and checksum.
    #[error("serialized FMU state is {0} bytes, shorter than the {min} bytes of its header and checksum", min = HEADER_LEN + 4)]
    TooShort(usize),
    /// The magic bytes are wrong.
    #[error(
        "serialized FMU state does not start with the aviator-neck magic bytes; it is not an aviator-neck state"
    )]
    Magic,
    /// Another layout version.
    #[error("serialized FMU state has format version {0}; this FMU reads version {FORMAT_VERSION}")]
    Version(u32),
    /// The length field disagrees with the byte count.
    #[error("serialized FMU state declares {declared} payload bytes but holds {actual}")]
    Length {
        /// Declared.
        declared: u64,
        /// Present.
        actual: usize,
    },
    /// The checksum does not match.
    #[error("serialized FMU state is corrupt: CRC-32 {stored:08x} stored, {computed:08x} computed")]
    Checksum {
        /// In the bytes.
        stored: u32,
        /// Of the bytes.
        computed: u32,
    },
    /// Saved by a different model or version.
    #[error(
        "serialized FMU state was saved by another model or another version of this FMU (model hash differs)"
    )]
    ModelHash,
    /// The payload is malformed.
    #[error("serialized FMU state payload: {0}")]
    Payload(String),
}

/// The hash that ties a state to this model and build: the variable table, the crate version
/// and the model itself.
pub fn model_hash<M: FmuModel>(table: &VariableTable<M>, model: &M::Data) -> [u8; 32] {
    let mut h = Sha256::new();
    h.update(b"aviator-neck FMU state\n");
    h.update(table.digest());
    h.update(format!("{model:?}").as_bytes());
    h.finalize().into()
}

fn put_f64(out: &mut Vec<u8>, v: f64) {
    out.extend_from_slice(&v.to_le_bytes());
}

fn put_option(out: &mut Vec<u8>, v: Option<f64>) {
    out.push(u8::from(v.is_some()));
    put_f64(out, v.unwrap_or(0.0));
}

/// The values of the parameter rows, in table order (Integer codes as exact f64).
fn parameter_values<M: FmuModel>(table: &VariableTable<M>, p: &M::Parameters) -> Vec<f64> {
    table
        .variables()
        .iter()
        .filter_map(|v| match v.kind {
            Kind::RealParameter { get, .. } => Some(get(p)),
            Kind::IntegerParameter { get, .. } => Some(f64::from(get(p))),
            _ => None,
        })
        .collect()
}

/// Serializes `s` for the model with hash `hash`.
pub fn serialize<M: FmuModel>(
    s: &SavedState<M>,
    table: &VariableTable<M>,
    hash: &[u8; 32],
) -> Vec<u8> {
    let mut p = Vec::new();
    p.push(s.phase.code());
    p.push(u8::from(s.terminated));
    put_f64(&mut p, s.experiment.start_time);
    put_option(&mut p, s.experiment.stop_time);
    put_option(&mut p, s.experiment.tolerance);
    put_f64(&mut p, s.time);
    put_f64(&mut p, s.last_successful_time);
    for v in parameter_values(table, &s.values.parameters) {
        put_f64(&mut p, v);
    }
    for v in table.variables() {
        match v.kind {
            Kind::RealInput { get, .. } => put_f64(&mut p, get(&s.values.inputs)),
            Kind::RealOutput { source, .. } => put_f64(&mut p, M::read_real(source, &s.outputs)),
            Kind::BooleanOutput(source) => p.push(u8::from(M::read_boolean(source, &s.outputs))),
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } => {}
        }
    }
    match &s.simulator {
        None => p.push(0),
        Some((params, state)) => {
            p.push(1);
            for v in parameter_values(table, params) {
                put_f64(&mut p, v);
            }
            for n in M::state_shape(state) {
                p.extend_from_slice(&(n as u64).to_le_bytes());
            }
            for v in M::flatten_state(state) {
                put_f64(&mut p, v);
            }
        }
    }

    let mut out = Vec::with_capacity(HEADER_LEN + p.len() + 4);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(hash);
    out.extend_from_slice(&(p.len() as u64).to_le_bytes());
    out.extend_from_slice(&p);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// A bounds-checked reader over the payload.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], StateError> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| {
            StateError::Payload(format!(
                "ends at byte {} while reading {what}",
                self.bytes.len()
            ))
        })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn u8(&mut self, what: &str) -> Result<u8, StateError> {
        Ok(self.take(1, what)?[0])
    }

    fn bool(&mut self, what: &str) -> Result<bool, StateError> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::Payload(format!("{what} is {b}, not 0 or 1"))),
        }
    }

    fn u64(&mut self, what: &str) -> Result<u64, StateError> {
        let b = self.take(8, what)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }

    fn f64(&mut self, what: &str) -> Result<f64, StateError> {
        let b = self.take(8, what)?;
        Ok(f64::from_le_bytes(b.try_into().expect("8 bytes")))
    }

    fn finite(&mut self, what: &str) -> Result<f64, StateError> {
        let v = self.f64(what)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(StateError::Payload(format!("{what} = {v} is not finite")))
        }
    }

    fn option(&mut self, what: &str) -> Result<Option<f64>, StateError> {
        let some = self.bool(what)?;
        let v = self.finite(what)?;
        Ok(some.then_some(v))
    }
}

/// Reads the parameter rows into `Parameters`, each range-checked as `fmi2SetReal` would.
fn read_parameters<M: FmuModel>(
    r: &mut Reader,
    table: &VariableTable<M>,
) -> Result<M::Parameters, StateError> {
    let mut p = M::Parameters::default();
    for v in table.variables() {
        match v.kind {
            Kind::RealParameter {
                unit,
                min,
                max,
                set,
                ..
            } => {
                let x = r.f64(&v.name)?;
                check_range(&v.name, x, min, max, unit.name())
                    .map_err(|e| StateError::Payload(e.to_string()))?;
                set(&mut p, x);
            }
            Kind::IntegerParameter { min, max, set, .. } => {
                let x = r.f64(&v.name)?;
                let code = x as i32;
                if f64::from(code) != x || code < min || code > max || !set(&mut p, code) {
                    return Err(StateError::Payload(format!(
                        "{} = {x} is not an integer code in [{min}, {max}]",
                        v.name
                    )));
                }
            }
            _ => {}
        }
    }
    Ok(p)
}

/// Reads bytes written by [`serialize`] for this table, model hash and simulator state shape,
/// into a state shaped like `outputs_template`.
pub fn deserialize<M: FmuModel>(
    bytes: &[u8],
    table: &VariableTable<M>,
    hash: &[u8; 32],
    shape: &[usize],
    outputs_template: &M::Outputs,
) -> Result<SavedState<M>, StateError> {
    if bytes.len() < HEADER_LEN + 4 {
        return Err(StateError::TooShort(bytes.len()));
    }
    if bytes[..8] != MAGIC {
        return Err(StateError::Magic);
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(StateError::Version(version));
    }
    let declared = u64::from_le_bytes(bytes[44..52].try_into().expect("8 bytes"));
    let actual = bytes.len() - HEADER_LEN - 4;
    if declared != actual as u64 {
        return Err(StateError::Length { declared, actual });
    }
    let (body, tail) = bytes.split_at(bytes.len() - 4);
    let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
    let computed = crc32fast::hash(body);
    if stored != computed {
        return Err(StateError::Checksum { stored, computed });
    }
    if bytes[12..44] != hash[..] {
        return Err(StateError::ModelHash);
    }

    let mut r = Reader {
        bytes: &body[HEADER_LEN..],
        at: 0,
    };
    let code = r.u8("phase")?;
    let phase = Phase::from_code(code)
        .ok_or_else(|| StateError::Payload(format!("phase code {code} is unknown")))?;
    let terminated = r.bool("terminated flag")?;
    let experiment = Experiment {
        start_time: r.finite("start time")?,
        stop_time: r.option("stop time")?,
        tolerance: r.option("tolerance")?,
    };
    let time = r.finite("time")?;
    let last_successful_time = r.finite("last successful time")?;
    let parameters = read_parameters(&mut r, table)?;
    let mut inputs = M::Inputs::default();
    let mut outputs = outputs_template.clone();
    for v in table.variables() {
        match v.kind {
            Kind::RealInput {
                unit,
                min,
                max,
                set,
                ..
            } => {
                let x = r.f64(&v.name)?;
                check_range(&v.name, x, min, max, unit.name())
                    .map_err(|e| StateError::Payload(e.to_string()))?;
                set(&mut inputs, x);
            }
            Kind::RealOutput { source, .. } => {
                let x = r.finite(&v.name)?;
                if !M::write_real(source, &mut outputs, x) {
                    return Err(StateError::Payload(format!("{} has no slot", v.name)));
                }
            }
            Kind::BooleanOutput(source) => M::write_boolean(source, &mut outputs, r.bool(&v.name)?),
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } => {}
        }
    }
    let simulator = if r.bool("simulator flag")? {
        let params = read_parameters(&mut r, table)?;
        let mut got = vec![0usize; M::STATE_PARTS.len()];
        for (g, what) in got.iter_mut().zip(M::STATE_PARTS) {
            let n = r.u64(&format!("length of {what}"))?;
            *g = usize::try_from(n).unwrap_or(usize::MAX);
        }
        if got != shape {
            return Err(StateError::Payload(format!(
                "simulator state sizes ({}) are {got:?}; this model's are {shape:?}",
                M::STATE_PARTS.join(", ")
            )));
        }
        let n = M::flat_len(shape);
        let mut flat = Vec::with_capacity(n);
        for _ in 0..n {
            flat.push(r.f64("simulator state")?);
        }
        let state =
            M::unflatten_state(shape, &flat).map_err(|e| StateError::Payload(e.to_string()))?;
        Some((params, state))
    } else {
        None
    };
    if r.at != r.bytes.len() {
        return Err(StateError::Payload(format!(
            "{} bytes left over after the last field",
            r.bytes.len() - r.at
        )));
    }
    Ok(SavedState {
        phase,
        experiment,
        time,
        last_successful_time,
        terminated,
        values: Values { parameters, inputs },
        outputs,
        simulator,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::neck_model;
    use crate::sim::{Inputs, Output, Outputs, Parameters, Simulator};
    use proptest::prelude::*;

    struct Fixture {
        table: VariableTable,
        hash: [u8; 32],
        shape: Vec<usize>,
        outputs: Outputs,
        state: SavedState,
    }

    fn fixture() -> Fixture {
        let model = neck_model();
        let sim = Simulator::new(model.clone(), Parameters::default(), 0.0).unwrap();
        let table = VariableTable::new(&sim).unwrap();
        let mut outputs = sim.outputs().clone();
        outputs.get_mut(Output::MuscleForce)[1] = 12.5;
        outputs.set_posture_held(false);
        let mut sim_state = sim.state().clone();
        sim_state.time = 0.25;
        sim_state.steps = 250;
        sim_state.q[2] = -0.1;
        let mut params = Parameters::default();
        params.helmet.mass = 2.5;
        let mut inputs = Inputs::default();
        inputs.load_factor.z = -7.0;
        let state = SavedState {
            phase: Phase::StepComplete,
            experiment: Experiment {
                start_time: 0.0,
                stop_time: Some(60.0),
                tolerance: None,
            },
            time: 0.25,
            last_successful_time: 0.25,
            terminated: false,
            values: Values {
                parameters: params,
                inputs,
            },
            outputs: outputs.clone(),
            simulator: Some((params, sim_state)),
        };
        Fixture {
            hash: model_hash(&table, &model),
            shape: AviatorNeck::state_shape(sim.state()),
            outputs: sim.outputs().clone(),
            table,
            state,
        }
    }

    fn read(f: &Fixture, bytes: &[u8]) -> Result<SavedState, StateError> {
        deserialize(bytes, &f.table, &f.hash, &f.shape, &f.outputs)
    }

    /// Rewrites the CRC so that a deliberate change reaches the later checks.
    fn reseal(bytes: &mut [u8]) {
        let n = bytes.len() - 4;
        let crc = crc32fast::hash(&bytes[..n]);
        bytes[n..].copy_from_slice(&crc.to_le_bytes());
    }

    #[test]
    fn round_trip_is_exact() {
        let f = fixture();
        let bytes = serialize(&f.state, &f.table, &f.hash);
        assert_eq!(read(&f, &bytes).unwrap(), f.state);
        let mut no_sim = f.state.clone();
        no_sim.simulator = None;
        no_sim.phase = Phase::Instantiated;
        assert_eq!(
            read(&f, &serialize(&no_sim, &f.table, &f.hash)).unwrap(),
            no_sim
        );
    }

    #[test]
    fn each_header_check_names_its_reason() {
        let f = fixture();
        let good = serialize(&f.state, &f.table, &f.hash);
        assert_eq!(read(&f, &good[..20]), Err(StateError::TooShort(20)));
        let mut b = good.clone();
        b[0] = b'X';
        assert_eq!(read(&f, &b), Err(StateError::Magic));
        let mut b = good.clone();
        b[8..12].copy_from_slice(&2u32.to_le_bytes());
        reseal(&mut b);
        assert_eq!(read(&f, &b), Err(StateError::Version(2)));
        assert!(StateError::Version(2).to_string().contains("version 2"));
        let mut b = good.clone();
        b[12] ^= 1;
        reseal(&mut b);
        assert_eq!(read(&f, &b), Err(StateError::ModelHash));
        let mut b = good.clone();
        b.truncate(b.len() - 9);
        assert!(matches!(read(&f, &b), Err(StateError::Length { .. })));
        let mut b = good.clone();
        let mid = b.len() / 2;
        b[mid] ^= 0x40;
        assert!(matches!(read(&f, &b), Err(StateError::Checksum { .. })));
    }

    #[test]
    fn sealed_but_invalid_payloads_are_refused_naming_the_value() {
        let f = fixture();
        let mut s = f.state.clone();
        s.values.parameters.helmet.mass = f64::NAN;
        let mut b = serialize(&s, &f.table, &f.hash);
        reseal(&mut b);
        match read(&f, &b) {
            Err(StateError::Payload(m)) => assert!(m.contains("helmet.mass"), "{m}"),
            r => panic!("{r:?}"),
        }
        let mut s = f.state.clone();
        s.values.inputs.load_factor.x = 1e9;
        match read(&f, &serialize(&s, &f.table, &f.hash)) {
            Err(StateError::Payload(m)) => assert!(m.contains("load_factor.x"), "{m}"),
            r => panic!("{r:?}"),
        }
        // A stored output that is not finite (its block is checked like every other field).
        let mut s = f.state.clone();
        let k = s.outputs.layout().offset(Output::LevelNetMoment, 3, 2);
        s.outputs.values_mut()[k] = f64::NAN;
        match read(&f, &serialize(&s, &f.table, &f.hash)) {
            Err(StateError::Payload(m)) => {
                assert!(
                    m.contains("level.C3_C4.net.moment.z") && m.contains("NaN"),
                    "{m}"
                )
            }
            r => panic!("{r:?}"),
        }
        // A state of another shape (e.g. more coordinates) is refused.
        let mut s = f.state.clone();
        if let Some((_, st)) = &mut s.simulator {
            st.q.push(0.0);
        }
        match read(&f, &serialize(&s, &f.table, &f.hash)) {
            Err(StateError::Payload(m)) => assert!(m.contains("sizes"), "{m}"),
            r => panic!("{r:?}"),
        }
        // The phase byte (first of the payload) must name a phase.
        let mut b = serialize(&f.state, &f.table, &f.hash);
        b[HEADER_LEN] = 200;
        reseal(&mut b);
        match read(&f, &b) {
            Err(StateError::Payload(m)) => assert!(m.contains("phase code 200"), "{m}"),
            r => panic!("{r:?}"),
        }
    }

    proptest! {
        #[test]
        fn random_bytes_are_refused_without_panicking(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
            let f = fixture();
            prop_assert!(read(&f, &bytes).is_err());
        }

        #[test]
        fn any_single_corrupted_byte_is_refused(at in any::<prop::sample::Index>(), flip in 1u8..=255) {
            let f = fixture();
            let mut b = serialize(&f.state, &f.table, &f.hash);
            let i = at.index(b.len());
            b[i] ^= flip;
            prop_assert!(read(&f, &b).is_err());
        }

        #[test]
        fn resealed_random_payloads_never_panic(garbage in proptest::collection::vec(any::<u8>(), 0..400)) {
            let f = fixture();
            let mut b = serialize(&f.state, &f.table, &f.hash);
            b.truncate(HEADER_LEN);
            b[44..52].copy_from_slice(&(garbage.len() as u64).to_le_bytes());
            b.extend_from_slice(&garbage);
            b.extend_from_slice(&[0; 4]);
            reseal(&mut b);
            let _ = read(&f, &b);
        }
    }
}
