//! The modelDescription.xml writer and the documentation/index.html generator, both driven
//! by the [`VariableTable`]. The XML is written in the FMI 2.0 XSD's element order, with units,
//! ranges and explicit `dependencies` on every Unknown, and is byte-for-byte reproducible (no
//! generation date).

use std::fmt::Write as _;

use super::MODEL_IDENTIFIER;
use super::fmu_model::FmuModel;
use super::logging::Category;
use super::variables::{BaseType, Causality, Start, Unit, Variable, VariableTable};

/// Escapes text for an XML attribute value or element content.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

/// An xs:double: shortest round-trip form (`1.47`, `100.0`, `1e-5`); never `inf` or `NaN`.
///
/// # Panics
/// On a non-finite value: the table holds only finite bounds and starts.
pub fn xml_double(v: f64) -> String {
    assert!(
        v.is_finite(),
        "non-finite value {v} in the modelDescription"
    );
    format!("{v:?}")
}

fn start_attr<M: FmuModel>(v: &Variable<M>) -> String {
    match v.start() {
        Some(Start::Real(x)) => format!(" start=\"{}\"", xml_double(x)),
        Some(Start::Integer(i)) => format!(" start=\"{i}\""),
        None => String::new(),
    }
}

fn bounds_attr<M: FmuModel>(v: &Variable<M>) -> String {
    let mut s = String::new();
    let fmt = |x: f64| match v.base_type() {
        BaseType::Integer => format!("{}", x as i64),
        _ => xml_double(x),
    };
    if let Some(min) = v.min() {
        let _ = write!(s, " min=\"{}\"", fmt(min));
    }
    if let Some(max) = v.max() {
        let _ = write!(s, " max=\"{}\"", fmt(max));
    }
    s
}

/// The modelDescription.xml of `M` with this table, its data named `model_name`.
pub fn model_description_xml<M: FmuModel>(table: &VariableTable<M>, model_name: &str) -> String {
    model_description_xml_as(table, model_name, M::IDENTIFIER, M::LICENSE)
}

/// As [`model_description_xml`], with this `modelIdentifier` and `license` (those of the data,
/// [`FmuModel::identifier`] and [`FmuModel::license`]).
pub fn model_description_xml_as<M: FmuModel>(
    table: &VariableTable<M>,
    model_name: &str,
    identifier: &str,
    license: &str,
) -> String {
    let mut x = String::new();
    let version = env!("CARGO_PKG_VERSION");
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription\n  fmiVersion=\"2.0\"\n  modelName=\"{identifier}\"\n  \
         guid=\"{}\"\n  description=\"{}\"\n  version=\"{version}\"\n  license=\"{}\"\n  \
         generationTool=\"aviator-neck {version}\"\n  variableNamingConvention=\"structured\"\n  \
         numberOfEventIndicators=\"0\">",
        table.guid(),
        xml_escape(&M::description(model_name)),
        xml_escape(license),
    );
    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{identifier}\"\n    \
         needsExecutionTool=\"false\"\n    canHandleVariableCommunicationStepSize=\"true\"\n    \
         canInterpolateInputs=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    \
         canRunAsynchronuously=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    \
         canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    \
         canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>"
    );

    x.push_str("  <UnitDefinitions>\n");
    for unit in table.units() {
        let b = unit.base();
        let mut attrs = String::new();
        for (name, e) in [("kg", b.kg), ("m", b.m), ("s", b.s), ("rad", b.rad)] {
            if e != 0 {
                let _ = write!(attrs, " {name}=\"{e}\"");
            }
        }
        if b.factor != 1.0 {
            let _ = write!(attrs, " factor=\"{}\"", xml_double(b.factor));
        }
        let _ = writeln!(
            x,
            "    <Unit name=\"{}\">\n      <BaseUnit{attrs}/>\n    </Unit>",
            xml_escape(unit.name())
        );
    }
    x.push_str("  </UnitDefinitions>\n");

    x.push_str("  <LogCategories>\n");
    for c in Category::ALL {
        let _ = writeln!(
            x,
            "    <Category name=\"{}\" description=\"{}\"/>",
            c.name(),
            xml_escape(c.description())
        );
    }
    let _ = writeln!(
        x,
        "    <Category name=\"{}\" description=\"All of the above\"/>",
        Category::LOG_ALL
    );
    x.push_str("  </LogCategories>\n");

    let _ = writeln!(
        x,
        "  <DefaultExperiment startTime=\"0.0\" stopTime=\"{}\" stepSize=\"{}\"/>",
        xml_double(M::DEFAULT_STOP_TIME),
        xml_double(M::DEFAULT_STEP_SIZE)
    );

    x.push_str("  <ModelVariables>\n");
    for v in table.variables() {
        let _ = writeln!(x, "    <!-- {} -->", v.index());
        let initial = v
            .initial()
            .map(|i| format!(" initial=\"{i}\""))
            .unwrap_or_default();
        let _ = writeln!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" \
             causality=\"{}\" variability=\"{}\"{initial}>",
            xml_escape(&v.name),
            v.value_reference,
            xml_escape(&v.description),
            v.causality().name(),
            v.variability()
        );
        let unit = v
            .unit()
            .map(|u| format!(" unit=\"{}\"", xml_escape(u.name())))
            .unwrap_or_default();
        let _ = writeln!(
            x,
            "      <{}{unit}{}{}/>",
            v.base_type().name(),
            bounds_attr(v),
            start_attr(v)
        );
        x.push_str("    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<&Variable<M>> = table
        .variables()
        .iter()
        .filter(|v| v.causality() == Causality::Output)
        .collect();
    // Outputs reflect the last completed step: no input acts on them within a step.
    x.push_str("    <Outputs>\n");
    for v in &outputs {
        let _ = writeln!(
            x,
            "      <Unknown index=\"{}\" dependencies=\"\"/>",
            v.index()
        );
    }
    x.push_str("    </Outputs>\n");
    // After initialisation the outputs are those of the simulator built from the parameters,
    // evaluated with the initial inputs: they depend on every Known of initialisation.
    let knowns: Vec<String> = table
        .variables()
        .iter()
        .filter(|v| matches!(v.causality(), Causality::Parameter | Causality::Input))
        .map(|v| v.index().to_string())
        .collect();
    let knowns = knowns.join(" ");
    x.push_str("    <InitialUnknowns>\n");
    for v in &outputs {
        let _ = writeln!(
            x,
            "      <Unknown index=\"{}\" dependencies=\"{knowns}\"/>",
            v.index()
        );
    }
    x.push_str("    </InitialUnknowns>\n");
    x.push_str("  </ModelStructure>\n");
    x.push_str("</fmiModelDescription>\n");
    x
}

/// documentation/index.html: what the FMU does, the equations in brief, every variable with
/// unit and description, and the citations.
pub fn documentation_html(table: &VariableTable, model_name: &str) -> String {
    let mut h = String::new();
    let version = env!("CARGO_PKG_VERSION");
    let _ = write!(
        h,
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{MODEL_IDENTIFIER} {version}</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 0.9em; }}
td, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
code {{ background: #f4f4f4; }}
</style>
</head>
<body>
<h1>{MODEL_IDENTIFIER} {version}: fatigable neck model of a fighter pilot</h1>
<p>FMI 2.0 Co-Simulation FMU, GUID <code>{guid}</code>, neck model <code>{model}</code>.
Give it the aircraft's load factor at the seat (and optionally the aircraft's angular velocity and
acceleration and posture targets); it returns the joint reaction force and moment at each of the
eight cervical levels (the joint reaction and the net intersegmental load), every muscle's
force, activation and fatigue, the torque the muscles could
not supply, and whether they still hold the posture.</p>

<h2>Conventions</h2>
<ul>
<li>Inputs are held constant over each communication step; outputs are those of the end of the
last completed step (no direct feedthrough: every output's <code>dependencies</code> is empty).</li>
<li>Load factor: specific force at the seat divided by standard gravity, aircraft body axes (x
forward, y right, z down), in g. Level flight is (0, 0, &minus;1), as JSBSim's
<code>n-pilot-*-norm</code>.</li>
<li>Model frames follow OpenSim: x anterior, y superior, z right. Joint loads are expressed in the
frame of the lower vertebra of each level.</li>
<li>Enumerations are Integer parameters with their codes in the description.</li>
<li>Values out of their declared range, NaN or Inf are refused with fmi2Error and a message naming
the variable.</li>
</ul>

<h2>Frames and groups of variables</h2>
<table>
<tr><th>group</th><th>causality</th><th>frame and sign</th></tr>
<tr><td><code>load_factor.{{x,y,z}}</code></td><td>input</td><td>aircraft body axes (x forward, y right, z down), g; level flight (0, 0, &minus;1); measured at <code>load_factor_point</code> (default: the seat)</td></tr>
<tr><td><code>angular_velocity.*</code>, <code>angular_acceleration.*</code></td><td>input</td><td>aircraft body axes, rad/s and rad/s&sup2;</td></tr>
<tr><td><code>posture.*</code></td><td>input</td><td>head relative to the trunk and torso relative to the seat, rad; pitch flexion +, roll right ear down +, yaw left +; used with <code>posture_preset</code> = 2</td></tr>
<tr><td><code>level.&lt;L&gt;.net.*</code></td><td>output</td><td>net intersegmental load on the upper vertebra of level L from everything below, lower vertebra's axes (x anterior, y superior, z right); moment z extension +: the moment the posture requires (Zhou et al.'s joint moment)</td></tr>
<tr><td><code>level.&lt;L&gt;.reaction.*</code></td><td>output</td><td>joint reaction with every muscle and bushing applied (OpenSim JointReaction), same axes; force y is the compression</td></tr>
<tr><td><code>muscle.&lt;m&gt;.*</code></td><td>output</td><td>force N; activation, active MA and fatigued MF fractions, 1</td></tr>
<tr><td><code>unmet_torque.&lt;c&gt;</code></td><td>output</td><td>about each muscle-driven coordinate, N&middot;m</td></tr>
<tr><td><code>head_orientation.*</code>, <code>head_orientation_error.*</code>, <code>posture_error</code></td><td>output</td><td>skull relative to the seat, R = Rz Rx Ry, rad; pitch about z (extension +), roll about x, yaw about y</td></tr>
</table>
<p>Every parameter (<code>posture_preset</code>, <code>helmet.*</code>, <code>fatigue.*</code>,
<code>load_sharing.criterion</code>, <code>dynamics.coupling</code>, <code>failure_mode</code>,
<code>input_range</code>, <code>load_factor_point.*</code>, <code>control.*</code>,
<code>internal_step</code>, &hellip;) is fixed: set it after fmi2Instantiate and before
fmi2ExitInitializationMode. Inputs may be set at any time.</p>
<p><b>Why the C7&ndash;T1 compression is not monotonic in <code>load_factor.x</code>.</b> The head's
centre of gravity is in front of C7&ndash;T1, so at 1 G the neck needs an extension moment and the
extensors pull (compression 241 N at n<sub>x</sub> = 0). A forward load factor (eyeballs in)
loads the head backwards, which cancels that moment near n<sub>x</sub> &asymp; 0.12 g (net moment
+1.61, +0.29, &minus;0.37 N&middot;m at 0, 0.1, 0.15 g): the muscles pull least there (199 N at
0.15 g), and beyond it the flexors must hold the head (357 N at 0.5 g, 587 N at 1 g).</p>

<h2>Host recipes</h2>
<p><b>fmpy, in one call:</b></p>
<pre>from fmpy import simulate_fmu
r = simulate_fmu("AviatorNeck.fmu", stop_time=60, output_interval=0.01,
                 start_values={{"posture_preset": 1, "load_factor.z": -5.0, "fatigue.model": 0}},
                 output=["level.C7_T1.reaction.force.y", "level.C7_T1.net.moment.z", "posture_held"])</pre>
<p><b>fmpy, step by step</b> (a host loop, e.g. coupled to a flight model):</p>
<pre>from fmpy import read_model_description, extract
from fmpy.fmi2 import FMU2Slave
md = read_model_description(fmu); vr = {{v.name: v.valueReference for v in md.modelVariables}}
neck = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu),
                 modelIdentifier=md.coSimulation.modelIdentifier, instanceName="neck")
neck.instantiate(); neck.setupExperiment(startTime=0.0); neck.enterInitializationMode()
neck.setInteger([vr["posture_preset"]], [0]); neck.exitInitializationMode()
for k in range(n):
    neck.setReal([vr["load_factor.z"]], [-gz(k * h)])
    neck.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
    compression, = neck.getReal([vr["level.C7_T1.reaction.force.y"]])
neck.terminate(); neck.freeInstance()</pre>
<p><b>JSBSim</b> (Python wheel <code>jsbsim</code>): run JSBSim first over each step, then feed
<code>accelerations/n-pilot-{{x,y,z}}-norm</code> into <code>load_factor.*</code> unchanged and the
inertial rates <code>velocities/{{p,q,r}}i-rad_sec</code> and
<code>accelerations/{{p,q,r}}idot-rad_sec2</code> of the <em>previous</em> JSBSim step into
<code>angular_velocity.*</code>, <code>angular_acceleration.*</code> (n-pilot is computed from
the rates at the start of the step). n-pilot is read at the eyepoint: set
<code>load_factor_point</code> to it relative to the seat (F-16: (0, 0, &minus;0.749) m). Keep
<code>fcs/fbw-override</code> at 0 and rate-limit the stick. The repository's
<code>examples/jsbsim_f16.py</code> does all of this.</p>
<p><b>libcosimpy</b>: <code>execution = CosimExecution.from_step_size(step_size=int(h * 1e9))</code>
(nanoseconds), <code>index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu,
instance_name="neck"))</code>, parameters and initial inputs by
<code>execution.integer_initial_value</code> / <code>real_initial_value(slave_index=index,
variable_reference=&hellip;, value=&hellip;)</code>, an observer
(<code>CosimObserver.create_last_value()</code>), then <code>simulate_until(target_time=&hellip;)</code>;
the repository's <code>tests/python/test_libcosim.py</code> requires the same outputs as fmpy to
the last bit.</p>
<p><b>SSP, a system of FMUs</b> (fmpy, libcosimpy, ecospy): the repository's
<code>examples/ssp/SystemStructure.ssd</code> connects <code>GProfileSource.fmu</code> (a +Gz
profile from the same library, its <code>load_factor.*</code> outputs in this FMU's input
convention) to this FMU and binds <code>profile</code> = 1 (the idealized ACM) and
<code>posture_preset</code> = 1; <code>cargo run --release -p fmu-build -- --model g-profile</code>
and <code>-- --ssp examples/ssp/SystemStructure.ssd</code> assemble
<code>target/ssp/NeckUnderGz.ssp</code>. Ecos applies the SSD's parameter sets by name:</p>
<pre>from ecospy import EcosSimulation
sim = EcosSimulation(ssp_path=ssp, step_size=0.01)
sim.init(parameter_set="initialValues")
sim.step(600)
compression = sim.get_real("neck::level.C7_T1.reaction.force.y")
sim.terminate(); sim.free()</pre>
<p>libcosimpy: <code>CosimExecution.from_ssp_file(ssp_path=ssp, step_size=10_000_000)</code>
(nanoseconds; it applies the bindings itself). fmpy: <code>fmpy.ssp.simulation.simulate_ssp</code>
applies only the <code>parameter_set</code> it is given (not the SSD's bindings) and starts every
connection at 0.0, so the neck's first step sees 0 g; <code>examples/ssp_system.py</code> runs all
three hosts (fmpy through the pieces of <code>fmpy.ssp</code>, passing the initial outputs on
first) and <code>tests/python/test_ssp.py</code> requires them to agree to the last bit.</p>
<p><b>Time and bad values:</b> a communication point within half an internal step of the FMU's
time is taken with fmi2Warning; one doStep takes at most 10<sup>6</sup> internal steps; an input
out of range is refused (or clamped with fmi2Warning when <code>input_range</code> = 1).</p>

<h2>Equations in brief</h2>
<p>Each communication step is split into internal steps of at most <code>internal_step</code>;
in each internal step:</p>
<ol>
<li>PD posture control: q&#776;<sub>des</sub> = q&#776;<sub>ref</sub> + K<sub>d</sub>
(q&#775;<sub>ref</sub> &minus; q&#775;) + K<sub>p</sub> (q<sub>ref</sub> &minus; q) for every
controlled coordinate (Zhou et al.).</li>
<li>Inverse dynamics with the moving seat as base: &tau;<sub>required</sub> = ID(q, q&#775;,
q&#776;<sub>des</sub>).</li>
<li>Muscle kinematics and Hill-type curves give moment arms R = &minus;&part;L/&part;q and force
bounds F<sub>min</sub>, F<sub>max</sub>, reduced by fatigue.</li>
<li>Load sharing: minimise the chosen criterion subject to R&middot;F + &tau;<sub>reserve</sub> =
&tau;<sub>required</sub> and F<sub>min</sub> &le; F &le; F<sub>max</sub> (Zhou et al.; Michaud
et al. 2023, eqs. 1, 2, 24). What the reserve actuators carry is the unmet torque.</li>
<li>Activation from force drives the three fatigue compartments (resting, active MA, fatigued
MF) of each muscle: 3CC (Xia and Frey Law 2008), 3CCr (Looft et al. 2018) or Zhou et al.'s
excitation-driven variant, integrated exactly over the step.</li>
<li>Forward dynamics advances q, q&#775;; at every cervical level the joint reaction (every
muscle and bushing applied) and the net intersegmental load (nothing applied) are computed.
With <code>failure_mode</code> = 1 the unmet torque is not supplied and the head moves; joint-limit
springs stop it beyond each coordinate's range.</li>
</ol>

<h2>Variables</h2>
<table>
<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>min</th><th>max</th><th>start</th><th>description</th></tr>
"#,
        guid = table.guid(),
        model = html_escape(model_name),
    );
    h.push_str(&variable_rows_html(table));
    h.push_str(
        r#"</table>

<h2>Citations</h2>
<ul>
<li>Zhou X, Whitley P, Przekwas A. A fatigable musculoskeletal model for prediction of neck
maneuvering loadings on aviators. CFD Research Corporation, Huntsville, AL.</li>
<li>Michaud et al. (2023). Applying a muscle fatigue model when optimizing load-sharing between
muscles for short-duration high-intensity exercise: a preliminary study.</li>
<li>Mortensen JD, Vasavada AN, Merryweather AS (2018). The inclusion of hyoid muscles improve
moment generating capacity and dynamic simulations in musculoskeletal models of the head and
neck. PLoS ONE 13(6): e0199912. (The packaged neck model; licence in
<code>resources/LICENSE-MIT-Use-Agreement.txt</code>.)</li>
<li>Vasavada AN, Li S, Delp SL (1998). Influence of muscle morphometry and moment arms on the
moment-generating capacity of human neck muscles. Spine 23(4):412&ndash;422.</li>
<li>Xia T, Frey-Law LA (2008). J Biomech 41:3046 (the 3CC fatigue model).</li>
<li>Looft JM, Herkert N, Frey-Law L (2018). J Biomech 77:16 (the 3CCr fatigue model).</li>
</ul>
</body>
</html>
"#,
    );
    h
}

/// One `<tr>` per variable: name, causality, type, unit, min, max, start, description.
pub fn variable_rows_html<M: FmuModel>(table: &VariableTable<M>) -> String {
    let mut h = String::new();
    for v in table.variables() {
        let num = |x: Option<f64>| x.map(|x| format!("{x}")).unwrap_or_default();
        let start = match v.start() {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(i)) => format!("{i}"),
            None => String::new(),
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            html_escape(&v.name),
            v.causality().name(),
            v.base_type().name(),
            v.unit().map(Unit::name).unwrap_or(""),
            num(v.min()),
            num(v.max()),
            start,
            html_escape(&v.description)
        );
    }
    h
}

/// Escapes text for HTML.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::neck_model;

    fn xml() -> (VariableTable, String) {
        let table = crate::fmi::instance::table_for(&neck_model()).unwrap();
        let x = model_description_xml(&table, "small");
        (table, x)
    }

    #[test]
    fn doubles_are_xsd_doubles() {
        assert_eq!(xml_double(1.47), "1.47");
        assert_eq!(xml_double(100.0), "100.0");
        assert_eq!(xml_double(1e-5), "1e-5");
        assert_eq!(xml_double(-15.0), "-15.0");
        assert_eq!(xml_double(9.80665), "9.80665");
        assert!(std::panic::catch_unwind(|| xml_double(f64::INFINITY)).is_err());
    }

    #[test]
    fn escaping_covers_markup() {
        assert_eq!(
            xml_escape("a<b & \"c\" 'd'>"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;"
        );
    }

    #[test]
    fn elements_follow_the_xsd_order_and_model_structure_is_exact() {
        let (table, x) = xml();
        let doc = roxmltree::Document::parse(&x).unwrap();
        let root = doc.root_element();
        assert_eq!(root.attribute("guid"), Some(table.guid().as_str()));
        let order: Vec<&str> = root
            .children()
            .filter(|n| n.is_element())
            .map(|n| n.tag_name().name())
            .collect();
        assert_eq!(
            order,
            [
                "CoSimulation",
                "UnitDefinitions",
                "LogCategories",
                "DefaultExperiment",
                "ModelVariables",
                "ModelStructure"
            ]
        );
        let vars: Vec<roxmltree::Node> = root
            .children()
            .find(|n| n.has_tag_name("ModelVariables"))
            .unwrap()
            .children()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .collect();
        assert_eq!(vars.len(), table.variables().len());
        let units: Vec<&str> = root
            .descendants()
            .filter(|n| n.has_tag_name("Unit"))
            .filter_map(|n| n.attribute("name"))
            .collect();
        let mut outputs = Vec::new();
        let mut knowns = Vec::new();
        for (k, v) in vars.iter().enumerate() {
            let index = k + 1;
            let typed = v.children().find(|n| n.is_element()).unwrap();
            if let Some(u) = typed.attribute("unit") {
                assert!(units.contains(&u), "unit {u} undefined");
            }
            match v.attribute("causality") {
                Some("output") => outputs.push(index.to_string()),
                Some("parameter") => knowns.push(index.to_string()),
                Some("input") => {
                    assert!(v.attribute("initial").is_none(), "inputs carry no initial");
                    knowns.push(index.to_string());
                }
                c => panic!("{c:?}"),
            }
        }
        let structure = root
            .children()
            .find(|n| n.has_tag_name("ModelStructure"))
            .unwrap();
        let unknowns = |tag: &str| -> Vec<(String, String)> {
            structure
                .children()
                .find(|n| n.has_tag_name(tag))
                .unwrap()
                .children()
                .filter(|n| n.has_tag_name("Unknown"))
                .map(|n| {
                    (
                        n.attribute("index").unwrap().to_string(),
                        n.attribute("dependencies").unwrap().to_string(),
                    )
                })
                .collect()
        };
        let outs = unknowns("Outputs");
        assert_eq!(
            outs.iter().map(|(i, _)| i.clone()).collect::<Vec<_>>(),
            outputs
        );
        assert!(
            outs.iter().all(|(_, d)| d.is_empty()),
            "no direct feedthrough"
        );
        let init = unknowns("InitialUnknowns");
        // Exactly the outputs (all initial="calculated"), in ascending index order, each
        // depending on the Knowns of initialisation (parameters and inputs), in ascending order.
        assert_eq!(
            init.iter().map(|(i, _)| i.clone()).collect::<Vec<_>>(),
            outputs
        );
        for (_, deps) in &init {
            assert_eq!(
                deps.split(' ').map(String::from).collect::<Vec<_>>(),
                knowns
            );
        }
    }

    #[test]
    fn documentation_lists_every_variable_with_its_unit() {
        let table = crate::fmi::instance::table_for(&neck_model()).unwrap();
        let html = documentation_html(&table, "small");
        for v in table.variables() {
            assert!(
                html.contains(&format!("<code>{}</code>", html_escape(&v.name))),
                "{}",
                v.name
            );
        }
        assert!(html.contains("<td>N.m</td>") && html.contains("Mortensen"));
    }
}
