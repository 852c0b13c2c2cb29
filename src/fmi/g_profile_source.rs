//! GProfileSource: a +Gz profile of [`crate::scenario`] served as an FMU whose outputs are
//! AviatorNeck's `load_factor.*` inputs, so that a system simulation (an SSP file) can connect
//! the two. The profile is evaluated in the core ([`GProfile::gz`]); this file is only the
//! variable table and the engine the FMI layer steps.

use std::path::Path;

use super::description::{html_escape, variable_rows_html};
use super::fmu_model::FmuModel;
use super::resources::ResourceError;
use super::variables::{Kind, TableError, Unit, VariableTable};
use crate::scenario::GProfile;
use crate::sim::{InputRange, LOAD_FACTOR_LIMIT_G, SimError};

/// Which profile the source plays (integer codes 0, 1, 2 in this order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ProfileKind {
    /// `constant_gz` from t = 0.
    #[default]
    Constant,
    /// The idealized 300 s aerial-combat profile of the main study ([`GProfile::acm_idealized`]).
    AcmIdealized,
    /// Burton 1980's simulated aerial combat manoeuvre ([`GProfile::sacm_burton`]).
    SacmBurton,
}

crate::integer_codes!(ProfileKind: Constant, AcmIdealized, SacmBurton);

/// The source's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// Which profile.
    pub profile: ProfileKind,
    /// +Gz of the constant profile (g).
    pub constant_gz: f64,
    /// Factor on +Gz (1).
    pub scale: f64,
    /// Constant load factor along aircraft x (forward) (g).
    pub load_factor_x: f64,
    /// Constant load factor along aircraft y (right) (g).
    pub load_factor_y: f64,
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            profile: ProfileKind::Constant,
            constant_gz: 1.0,
            scale: 1.0,
            load_factor_x: 0.0,
            load_factor_y: 0.0,
        }
    }
}

/// The source has no inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs;

/// The load factor at the seat, aircraft body axes (x forward, y right, z down) (g), and +Gz.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// `load_factor.{x,y,z}` (g).
    pub load_factor: [f64; 3],
    /// +Gz = −`load_factor.z` (g).
    pub gz: f64,
}

/// Where a Real output lives: 0, 1, 2 the load factor's axes, 3 +Gz.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Slot(pub usize);

/// The source has no Boolean output.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoBoolean {}

/// Time resolution of the profile's clock (s): the host's time is rounded to it before the
/// profile is read, so that hosts that count time differently (sums of the step, integer
/// nanoseconds) read the same numbers.
pub const TIME_RESOLUTION: f64 = 1e-6;

/// The profile at a time: what the FMU steps.
#[derive(Debug, Clone)]
pub struct Engine {
    parameters: Parameters,
    profile: GProfile,
    time: f64,
    outputs: Outputs,
}

impl Engine {
    fn evaluate(&mut self) {
        let t = (self.time / TIME_RESOLUTION).round() * TIME_RESOLUTION;
        let gz = self.parameters.scale * self.profile.gz(t);
        let p = &self.parameters;
        self.outputs = Outputs {
            load_factor: [p.load_factor_x, p.load_factor_y, -gz],
            gz,
        };
    }
}

/// The G-profile source FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GProfileSource;

fn rows() -> Vec<(String, String, Kind<GProfileSource>)> {
    let l = LOAD_FACTOR_LIMIT_G;
    let mut rows = vec![
        (
            "profile".to_string(),
            "Which +Gz profile: 0 constant (constant_gz), 1 the idealized 300 s aerial-combat \
             profile of the study (1 to 7.5 G), 2 Burton 1980's simulated aerial combat \
             manoeuvre (90 s, peaks 10, 8, 6 G); held at its last value after its end"
                .to_string(),
            Kind::IntegerParameter {
                min: 0,
                max: ProfileKind::ALL.len() as i32 - 1,
                get: |p: &Parameters| p.profile.code(),
                set: |p: &mut Parameters, c: i32| {
                    ProfileKind::from_code(c).map(|k| p.profile = k).is_some()
                },
            },
        ),
        (
            "constant_gz".to_string(),
            "+Gz of the constant profile (profile = 0), head-to-foot, eyeballs down positive [g]"
                .to_string(),
            Kind::<GProfileSource>::real_parameter(
                Unit::StandardGravity,
                -l,
                l,
                |p| p.constant_gz,
                |p, v| p.constant_gz = v,
            ),
        ),
        (
            "scale".to_string(),
            "Factor on the profile's +Gz; the scaled profile must stay within +-15 g [1]"
                .to_string(),
            Kind::<GProfileSource>::real_parameter(
                Unit::One,
                0.0,
                10.0,
                |p| p.scale,
                |p, v| p.scale = v,
            ),
        ),
        (
            "load_factor_x".to_string(),
            "Constant load factor along aircraft x (forward), output as load_factor.x [g]"
                .to_string(),
            Kind::<GProfileSource>::real_parameter(
                Unit::StandardGravity,
                -l,
                l,
                |p| p.load_factor_x,
                |p, v| p.load_factor_x = v,
            ),
        ),
        (
            "load_factor_y".to_string(),
            "Constant load factor along aircraft y (right), output as load_factor.y [g]"
                .to_string(),
            Kind::<GProfileSource>::real_parameter(
                Unit::StandardGravity,
                -l,
                l,
                |p| p.load_factor_y,
                |p, v| p.load_factor_y = v,
            ),
        ),
    ];
    let words = ["forward", "right", "down; -1 in level flight"];
    for (k, a) in ["x", "y", "z"].iter().enumerate() {
        rows.push((
            format!("load_factor.{a}"),
            format!(
                "Load factor at the seat (specific force / standard gravity), aircraft body axis \
                 {a} ({}), as AviatorNeck's input load_factor.{a} [g]",
                words[k]
            ),
            Kind::RealOutput {
                unit: Unit::StandardGravity,
                min: Some(-l),
                max: Some(l),
                source: Slot(k),
            },
        ));
    }
    rows.push((
        "gz".to_string(),
        "+Gz of the profile at the FMU's time, scaled: -load_factor.z [g]".to_string(),
        Kind::RealOutput {
            unit: Unit::StandardGravity,
            min: Some(-l),
            max: Some(l),
            source: Slot(3),
        },
    ));
    rows
}

impl FmuModel for GProfileSource {
    type Data = ();
    type Engine = Engine;
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type State = f64;
    type RealSource = Slot;
    type BooleanSource = NoBoolean;

    const IDENTIFIER: &'static str = "GProfileSource";
    const LICENSE: &'static str = "MIT OR Apache-2.0";
    const DEFAULT_STOP_TIME: f64 = 300.0;
    const DEFAULT_STEP_SIZE: f64 = 0.01;
    const TIME_SLACK_NAME: &'static str = "half a millisecond";
    const STATE_PARTS: &'static [&'static str] = &[];

    fn load(_resource_dir: &Path) -> Result<(), ResourceError> {
        Ok(())
    }

    fn data_name(_data: &()) -> String {
        "built-in profiles".to_string()
    }

    fn table(_engine: &Engine) -> Result<VariableTable<Self>, TableError> {
        VariableTable::from_rows(rows())
    }

    fn description(_data_name: &str) -> String {
        "Aircraft +Gz profile source for AviatorNeck: a constant, the idealized 300 s aerial-combat \
         profile or Burton's SACM, output as the load factor at the seat (aircraft body axes)"
            .to_string()
    }

    fn documentation(table: &VariableTable<Self>, _data_name: &str) -> String {
        let version = env!("CARGO_PKG_VERSION");
        format!(
            r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>GProfileSource {version}</title>
</head>
<body>
<h1>GProfileSource {version}: +Gz profile source for AviatorNeck</h1>
<p>FMI 2.0 Co-Simulation FMU, GUID <code>{guid}</code>, built from the same library as
AviatorNeck. It has no inputs; its outputs <code>load_factor.{{x,y,z}}</code> are in
AviatorNeck's input convention (aircraft body axes x forward, y right, z down, in g; level flight
(0, 0, &minus;1)), so they connect one to one. <code>load_factor.z</code> = &minus;scale &middot;
Gz(t), with the host's time rounded to {res} s before the profile is read. Outputs are those of
the FMU's time: after <code>fmi2DoStep(t, h)</code> the profile at t + h.</p>
<p>Used in the repository's SSP system <code>examples/ssp/SystemStructure.ssd</code> (fmpy,
libcosimpy and ecospy run it; see AviatorNeck's documentation and docs/hosts.md).</p>
<h2>Variables</h2>
<table>
<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
            guid = html_escape(&table.guid()),
            res = TIME_RESOLUTION,
            rows = variable_rows_html(table),
        )
    }

    fn build(_data: &(), parameters: Parameters, start_time: f64) -> Result<Engine, SimError> {
        let profile = match parameters.profile {
            ProfileKind::Constant => GProfile::constant(parameters.constant_gz),
            ProfileKind::AcmIdealized => GProfile::acm_idealized(),
            ProfileKind::SacmBurton => GProfile::sacm_burton(),
        };
        // The profile is piecewise linear, so its extremes are at knots.
        let peak = profile
            .knots()
            .iter()
            .map(|&(_, g)| (parameters.scale * g).abs())
            .fold(0.0, f64::max);
        if peak > LOAD_FACTOR_LIMIT_G {
            return Err(SimError::Model(format!(
                "scale = {} makes profile {} reach {peak} g; the load factor must stay within \
                 [-{LOAD_FACTOR_LIMIT_G}, {LOAD_FACTOR_LIMIT_G}] g",
                parameters.scale,
                parameters.profile.code()
            )));
        }
        let mut engine = Engine {
            parameters,
            profile,
            time: start_time,
            outputs: Outputs::default(),
        };
        engine.evaluate();
        Ok(engine)
    }

    fn parameters(engine: &Engine) -> &Parameters {
        &engine.parameters
    }

    fn inputs(_engine: &Engine) -> &Inputs {
        &Inputs
    }

    fn set_inputs(_engine: &mut Engine, _inputs: Inputs) -> Result<(), SimError> {
        Ok(())
    }

    fn refresh_outputs(engine: &mut Engine) -> Result<(), SimError> {
        engine.evaluate();
        Ok(())
    }

    fn outputs(engine: &Engine) -> &Outputs {
        &engine.outputs
    }

    fn advance_from(engine: &mut Engine, t: f64, h: f64) -> Result<(), SimError> {
        engine.time = t + h;
        engine.evaluate();
        Ok(())
    }

    fn state(engine: &Engine) -> &f64 {
        &engine.time
    }

    fn set_state(engine: &mut Engine, state: &f64) -> Result<(), SimError> {
        engine.time = *state;
        engine.evaluate();
        Ok(())
    }

    fn state_shape(_state: &f64) -> Vec<usize> {
        Vec::new()
    }

    fn flat_len(_shape: &[usize]) -> usize {
        1
    }

    fn flatten_state(state: &f64) -> Vec<f64> {
        vec![*state]
    }

    fn unflatten_state(_shape: &[usize], flat: &[f64]) -> Result<f64, SimError> {
        match flat {
            [t] if t.is_finite() => Ok(*t),
            _ => Err(SimError::BadState(format!(
                "expected one finite time, got {flat:?}"
            ))),
        }
    }

    fn output_shape(_outputs: &Outputs) -> Vec<usize> {
        Vec::new()
    }

    fn read_real(source: Slot, outputs: &Outputs) -> f64 {
        match source.0 {
            k @ 0..=2 => outputs.load_factor[k],
            3 => outputs.gz,
            _ => f64::NAN,
        }
    }

    fn write_real(source: Slot, outputs: &mut Outputs, value: f64) -> bool {
        match source.0 {
            k @ 0..=2 => outputs.load_factor[k] = value,
            3 => outputs.gz = value,
            _ => return false,
        }
        true
    }

    fn read_boolean(source: NoBoolean, _outputs: &Outputs) -> bool {
        match source {}
    }

    fn write_boolean(source: NoBoolean, _outputs: &mut Outputs, _value: bool) {
        match source {}
    }

    fn input_range(_parameters: &Parameters) -> InputRange {
        InputRange::Refuse
    }

    fn time_slack(_parameters: &Parameters) -> f64 {
        5e-4
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::{Instance, table_of};
    use crate::fmi::test_support::capturing_callbacks;

    #[test]
    fn outputs_follow_the_profile_at_the_fmu_time() {
        let table = table_of::<GProfileSource>(&()).unwrap();
        let vr = |n: &str| table.by_name(n).unwrap().value_reference;
        let mut i: Instance<GProfileSource> =
            Instance::new((), capturing_callbacks(), "profile", true).unwrap();
        i.set_integer(&[vr("profile")], &[1]).unwrap();
        i.set_real(&[vr("scale")], &[2.0]).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let lz = [vr("load_factor.z")];
        let mut out = [0.0];
        i.get_real(&lz, &mut out).unwrap();
        assert_eq!(out, [-2.0]);
        let acm = GProfile::acm_idealized();
        let mut t = 0.0;
        for _ in 0..600 {
            i.do_step(t, 0.01).unwrap();
            t += 0.01;
            i.get_real(&lz, &mut out).unwrap();
            let expected = -2.0 * acm.gz((t / TIME_RESOLUTION).round() * TIME_RESOLUTION);
            assert_eq!(out[0], expected, "t = {t}");
        }
        assert_eq!(
            out,
            [-6.5],
            "3.25 G at 6 s (halfway up the 1 to 5.5 G onset), scaled by 2"
        );
    }

    #[test]
    fn a_scale_that_leaves_the_load_factor_range_is_refused() {
        let mut p = Parameters {
            profile: ProfileKind::SacmBurton,
            ..Parameters::default()
        };
        p.scale = 1.5;
        assert!(GProfileSource::build(&(), p, 0.0).is_ok());
        p.scale = 1.6;
        let e = GProfileSource::build(&(), p, 0.0).unwrap_err().to_string();
        assert!(e.contains("scale = 1.6") && e.contains("[-15, 15]"), "{e}");
    }

    #[test]
    fn its_guid_differs_from_the_neck_and_states_round_trip() {
        let t = table_of::<GProfileSource>(&()).unwrap();
        let neck =
            crate::fmi::instance::table_for(&crate::fmi::test_support::neck_model()).unwrap();
        assert_ne!(t.guid(), neck.guid());
        let mut i: Instance<GProfileSource> =
            Instance::new((), capturing_callbacks(), "profile-state", true).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(0.0, 0.5).unwrap();
        let h = i.get_fmu_state(None).unwrap();
        let bytes = i.serialize_fmu_state(h).unwrap();
        let mut j: Instance<GProfileSource> =
            Instance::new((), capturing_callbacks(), "profile-state-2", true).unwrap();
        let hj = j.deserialize_fmu_state(&bytes).unwrap();
        j.set_fmu_state(hj).unwrap();
        assert_eq!(j.time(), 0.5);
    }
}
