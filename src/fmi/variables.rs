//! The one variable table: every FMU variable, built from a [`Simulator`] (per-level rows from
//! [`CERVICAL_LEVELS`], per-muscle rows from the model's muscles, per-coordinate rows from
//! [`Simulator::controlled_coordinates`]). It drives the value references, get/set dispatch,
//! the modelDescription, the documentation and the GUID.
//!
//! Value references are the row indices, so they are unique across all base types; the
//! ScalarVariable index of a row (used in `<ModelStructure>`) is its value reference + 1.

use std::fmt::Write as _;

use sha2::{Digest, Sha256};

pub use crate::units::{BaseUnit, Unit};

use super::fmu_model::FmuModel;
use super::neck::AviatorNeck;
use crate::sim::{
    ANGLES, AXES, CERVICAL_LEVELS, Extent, INPUT_TABLE, Output, OutputLayout, PARAMETER_TABLE,
    ParameterField, Simulator, Value,
};

/// What a row is and how its value is read and written.
#[derive(Debug, Clone, Copy)]
pub enum Kind<M: FmuModel = AviatorNeck> {
    /// A fixed Real parameter, a field of the model's parameters.
    RealParameter {
        /// Unit.
        unit: Unit,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// Reads the field.
        get: fn(&M::Parameters) -> f64,
        /// Writes the field (the value is already range-checked).
        set: fn(&mut M::Parameters, f64),
    },
    /// A fixed Integer parameter coding an enum of the model's parameters.
    IntegerParameter {
        /// Smallest code.
        min: i32,
        /// Largest code.
        max: i32,
        /// Reads the code.
        get: fn(&M::Parameters) -> i32,
        /// Writes the enum from its code; false if the code names no variant.
        set: fn(&mut M::Parameters, i32) -> bool,
    },
    /// A continuous Real input, a field of the model's inputs.
    RealInput {
        /// Unit.
        unit: Unit,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// Reads the field.
        get: fn(&M::Inputs) -> f64,
        /// Writes the field (the value is already range-checked).
        set: fn(&mut M::Inputs, f64),
    },
    /// A continuous Real output.
    RealOutput {
        /// Unit.
        unit: Unit,
        /// Physical lower bound, if any.
        min: Option<f64>,
        /// Physical upper bound, if any.
        max: Option<f64>,
        /// Where the value lives.
        source: M::RealSource,
    },
    /// A discrete Boolean output.
    BooleanOutput(M::BooleanSource),
}

impl<M: FmuModel> Kind<M> {
    /// A Real parameter with its unit, closed range and accessors.
    pub fn real_parameter(
        unit: Unit,
        min: f64,
        max: f64,
        get: fn(&M::Parameters) -> f64,
        set: fn(&mut M::Parameters, f64),
    ) -> Self {
        Kind::RealParameter {
            unit,
            min,
            max,
            get,
            set,
        }
    }

    /// A Real output with its unit, physical bounds if any, and where its value lives.
    pub fn real_output(
        unit: Unit,
        min: Option<f64>,
        max: Option<f64>,
        source: M::RealSource,
    ) -> Self {
        Kind::RealOutput {
            unit,
            min,
            max,
            source,
        }
    }
}

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BaseType {
    /// fmi2Real
    Real,
    /// fmi2Integer
    Integer,
    /// fmi2Boolean
    Boolean,
}

impl BaseType {
    /// The element name in the modelDescription.
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
        }
    }
}

/// FMI causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set before the run, fixed during it.
    Parameter,
    /// Set by the host at every communication point.
    Input,
    /// Computed by the FMU.
    Output,
}

impl Causality {
    /// The attribute value in the modelDescription.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// A start value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    /// Real start value.
    Real(f64),
    /// Integer start value.
    Integer(i32),
}

/// One FMU variable.
#[derive(Debug, Clone)]
pub struct Variable<M: FmuModel = AviatorNeck> {
    /// Structured name (FMI 2.0 §2.2.9, `variableNamingConvention="structured"`).
    pub name: String,
    /// Value reference (= row index).
    pub value_reference: u32,
    /// What it is, with its unit [in brackets].
    pub description: String,
    /// Kind, unit, range and accessors.
    pub kind: Kind<M>,
}

impl<M: FmuModel> Variable<M> {
    /// Base type.
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::RealParameter { .. } | Kind::RealInput { .. } | Kind::RealOutput { .. } => {
                BaseType::Real
            }
            Kind::IntegerParameter { .. } => BaseType::Integer,
            Kind::BooleanOutput(_) => BaseType::Boolean,
        }
    }

    /// Causality.
    pub fn causality(&self) -> Causality {
        match self.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } => Causality::Parameter,
            Kind::RealInput { .. } => Causality::Input,
            Kind::RealOutput { .. } | Kind::BooleanOutput(_) => Causality::Output,
        }
    }

    /// Variability attribute.
    pub fn variability(&self) -> &'static str {
        match self.kind {
            Kind::RealParameter { .. } | Kind::IntegerParameter { .. } => "fixed",
            Kind::RealInput { .. } | Kind::RealOutput { .. } => "continuous",
            Kind::BooleanOutput(_) => "discrete",
        }
    }

    /// Initial attribute (none for inputs, which the spec forbids).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality() {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output => Some("calculated"),
        }
    }

    /// Start value: what the FMU holds after `fmi2Instantiate` (taken from the defaults, so
    /// the XML and the binary cannot disagree). Outputs are calculated and have none.
    pub fn start(&self) -> Option<Start> {
        match self.kind {
            Kind::RealParameter { get, .. } => Some(Start::Real(get(&M::Parameters::default()))),
            Kind::IntegerParameter { get, .. } => {
                Some(Start::Integer(get(&M::Parameters::default())))
            }
            Kind::RealInput { get, .. } => Some(Start::Real(get(&M::Inputs::default()))),
            Kind::RealOutput { .. } | Kind::BooleanOutput(_) => None,
        }
    }

    /// Unit of a Real variable.
    pub fn unit(&self) -> Option<Unit> {
        match self.kind {
            Kind::RealParameter { unit, .. }
            | Kind::RealInput { unit, .. }
            | Kind::RealOutput { unit, .. } => Some(unit),
            Kind::IntegerParameter { .. } | Kind::BooleanOutput(_) => None,
        }
    }

    /// Lower bound, if declared.
    pub fn min(&self) -> Option<f64> {
        match self.kind {
            Kind::RealParameter { min, .. } | Kind::RealInput { min, .. } => Some(min),
            Kind::IntegerParameter { min, .. } => Some(f64::from(min)),
            Kind::RealOutput { min, .. } => min,
            Kind::BooleanOutput(_) => None,
        }
    }

    /// Upper bound, if declared.
    pub fn max(&self) -> Option<f64> {
        match self.kind {
            Kind::RealParameter { max, .. } | Kind::RealInput { max, .. } => Some(max),
            Kind::IntegerParameter { max, .. } => Some(f64::from(max)),
            Kind::RealOutput { max, .. } => max,
            Kind::BooleanOutput(_) => None,
        }
    }

    /// ScalarVariable index (1-based) used in `<ModelStructure>`.
    pub fn index(&self) -> usize {
        self.value_reference as usize + 1
    }
}

/// Why a table could not be built from a model.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TableError {
    /// Two rows would share a name (e.g. two muscles of the same name).
    #[error("two FMU variables would be named \"{0}\"; muscle and coordinate names must be unique")]
    DuplicateName(String),
}

/// The table of all variables, ordered parameters, inputs, outputs.
#[derive(Debug, Clone)]
pub struct VariableTable<M: FmuModel = AviatorNeck> {
    variables: Vec<Variable<M>>,
    /// Each value reference's Real output slot (`None`: not a Real output), so that
    /// `fmi2GetReal` of outputs reads a short dense array instead of the wide rows.
    real_outputs: Vec<Option<M::RealSource>>,
    /// Digest of data the rows do not show (a user's model and config), part of the GUID;
    /// empty for the project's own models.
    content: String,
}

/// An identifier in FMI's structured-name grammar: a B-name as is, anything else as a Q-name
/// (`'...'`, with `'`, `"`, `\` escaped and characters outside the grammar replaced by `_`).
pub fn structured_identifier(name: &str) -> String {
    let mut chars = name.chars();
    let is_b_name = matches!(chars.next(), Some(c) if c == '_' || c.is_ascii_alphabetic())
        && chars.all(|c| c == '_' || c.is_ascii_alphanumeric());
    if is_b_name {
        return name.to_string();
    }
    let mut q = String::from("'");
    for c in name.chars() {
        match c {
            '\'' => q.push_str("\\'"),
            '"' => q.push_str("\\\""),
            '\\' => q.push_str("\\\\"),
            c if c.is_ascii_alphanumeric() || "_!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(c) => {
                q.push(c)
            }
            _ => q.push('_'),
        }
    }
    q.push('\'');
    q
}

impl VariableTable<AviatorNeck> {
    /// Builds the table for the model, parameters and controlled coordinates of `sim`:
    /// the core's parameter and input rows, then every [`Output`] at its buffer offsets.
    /// Consecutive outputs over the same elements (levels, muscles, coordinates) are listed
    /// element by element, so a muscle's force, activation and fatigue sit together.
    pub fn new(sim: &Simulator) -> Result<Self, TableError> {
        let mut rows: Vec<(String, String, Kind)> = parameter_rows();
        rows.extend(input_rows());
        let layout = sim.outputs().layout();
        let muscles: Vec<&str> = sim
            .model()
            .muscles
            .iter()
            .map(|m| m.name.as_str())
            .collect();
        let coordinates: Vec<&str> = sim
            .controlled_coordinates()
            .iter()
            .map(String::as_str)
            .collect();
        let mut k = 0;
        while k < Output::ALL.len() {
            let extent = Output::ALL[k].spec().extent;
            let mut run = k + 1;
            while extent.is_per_element()
                && run < Output::ALL.len()
                && Output::ALL[run].spec().extent == extent
            {
                run += 1;
            }
            let elements: &[&str] = match extent {
                Extent::PerLevel => &CERVICAL_LEVELS,
                Extent::PerMuscle => &muscles,
                Extent::PerCoordinate => &coordinates,
                Extent::Angles | Extent::Scalar => &[""],
            };
            for (e, element) in elements.iter().enumerate() {
                for &output in &Output::ALL[k..run] {
                    output_rows(output, layout, e, element, &mut rows);
                }
            }
            k = run;
        }
        VariableTable::from_rows(rows)
    }
}

/// The rows of `output` for element `e` named `element` ("" for angles and scalars).
fn output_rows(
    output: Output,
    layout: &OutputLayout,
    e: usize,
    element: &str,
    rows: &mut Vec<(String, String, Kind)>,
) {
    let spec = output.spec();
    let components: &[&str] = match spec.extent {
        Extent::PerLevel => &AXES,
        Extent::Angles => &ANGLES,
        Extent::PerMuscle | Extent::PerCoordinate | Extent::Scalar => &[""],
    };
    for (c, component) in components.iter().enumerate() {
        let name = [
            Some(spec.group.to_string()),
            (!element.is_empty()).then(|| structured_identifier(element)),
            spec.suffix.map(str::to_string),
            (!component.is_empty()).then(|| component.to_string()),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join(".");
        let text = (spec.describe)(element, c);
        let offset = layout.offset(output, e, c);
        let (description, kind) = match spec.value {
            Value::Real { unit, min, max } => (
                with_unit(&text, unit),
                Kind::RealOutput {
                    unit,
                    min,
                    max,
                    source: offset,
                },
            ),
            Value::Boolean => (text, Kind::BooleanOutput(offset)),
        };
        rows.push((name, description, kind));
    }
}

impl<M: FmuModel> VariableTable<M> {
    /// The table of these rows (name, description, kind), their value references in order.
    pub fn from_rows(rows: Vec<(String, String, Kind<M>)>) -> Result<Self, TableError> {
        let mut seen = std::collections::HashSet::new();
        for (name, _, _) in &rows {
            if !seen.insert(name.clone()) {
                return Err(TableError::DuplicateName(name.clone()));
            }
        }
        let variables: Vec<Variable<M>> = rows
            .into_iter()
            .enumerate()
            .map(|(vr, (name, description, kind))| Variable {
                name,
                value_reference: vr as u32,
                description,
                kind,
            })
            .collect();
        let real_outputs = variables
            .iter()
            .map(|v| match v.kind {
                Kind::RealOutput { source, .. } => Some(source),
                _ => None,
            })
            .collect();
        Ok(VariableTable {
            variables,
            real_outputs,
            content: String::new(),
        })
    }

    /// The same table whose GUID also covers `content` (a digest of the data behind the rows,
    /// so that two models with the same variables get different GUIDs).
    pub fn with_content(mut self, content: &str) -> Self {
        self.content = content.to_string();
        self
    }

    /// Every variable, in value-reference order.
    pub fn variables(&self) -> &[Variable<M>] {
        &self.variables
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable<M>> {
        self.variables.get(vr as usize)
    }

    /// The slot of the Real output with value reference `vr`; `None` when `vr` is not one.
    #[inline]
    pub fn real_output(&self, vr: u32) -> Option<M::RealSource> {
        self.real_outputs.get(vr as usize).copied().flatten()
    }

    /// The variable named `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable<M>> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The units used, each once, in a fixed order.
    pub fn units(&self) -> Vec<Unit> {
        let mut units: Vec<Unit> = self.variables.iter().filter_map(|v| v.unit()).collect();
        units.sort();
        units.dedup();
        units
    }

    /// Canonical text of the table: one line per variable with every attribute.
    pub fn canonical_text(&self) -> String {
        let mut s = String::new();
        for v in &self.variables {
            let _ = writeln!(
                s,
                "{}|{}|{}|{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{}",
                v.value_reference,
                v.name,
                v.base_type().name(),
                v.causality().name(),
                v.variability(),
                v.initial(),
                v.start(),
                v.unit().map(Unit::name),
                v.min(),
                v.max(),
                v.description
            );
        }
        s
    }

    /// SHA-256 of the canonical table text and the crate version (and the content digest of
    /// [`VariableTable::with_content`], if any).
    pub fn digest(&self) -> [u8; 32] {
        let mut h = Sha256::new();
        h.update(b"aviator-neck ");
        h.update(env!("CARGO_PKG_VERSION").as_bytes());
        h.update(b"\n");
        h.update(self.canonical_text().as_bytes());
        if !self.content.is_empty() {
            h.update(b"content ");
            h.update(self.content.as_bytes());
        }
        h.finalize().into()
    }

    /// The GUID: the first 16 bytes of [`VariableTable::digest`] as `{8-4-4-4-12}` hex.
    pub fn guid(&self) -> String {
        let d = self.digest();
        let hex: String = d[..16].iter().map(|b| format!("{b:02x}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &hex[0..8],
            &hex[8..12],
            &hex[12..16],
            &hex[16..20],
            &hex[20..32]
        )
    }
}

/// A Real row's description: the core's text and its unit.
fn with_unit(description: &str, unit: Unit) -> String {
    format!("{description} [{}]", unit.name())
}

/// The parameter rows, from the core's [`PARAMETER_TABLE`].
fn parameter_rows() -> Vec<(String, String, Kind)> {
    PARAMETER_TABLE
        .iter()
        .map(|row| match *row {
            ParameterField::Real(f) => (
                f.name.to_string(),
                with_unit(f.description, f.unit),
                Kind::RealParameter {
                    unit: f.unit,
                    min: f.min,
                    max: f.max,
                    get: f.get,
                    set: f.set,
                },
            ),
            ParameterField::Coded(f) => (
                f.name.to_string(),
                f.description.to_string(),
                Kind::IntegerParameter {
                    min: 0,
                    max: f.count - 1,
                    get: f.get,
                    set: f.set,
                },
            ),
        })
        .collect()
}

/// The input rows, from the core's [`INPUT_TABLE`].
fn input_rows() -> Vec<(String, String, Kind)> {
    INPUT_TABLE
        .iter()
        .map(|f| {
            (
                f.name.to_string(),
                with_unit(f.description, f.unit),
                Kind::RealInput {
                    unit: f.unit,
                    min: f.min,
                    max: f.max,
                    get: f.get,
                    set: f.set,
                },
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::{neck_model, neck_model_renamed};
    use crate::sim::{Inputs, Parameters};

    fn table(model: &crate::model::Model) -> VariableTable {
        crate::fmi::instance::table_for(model).unwrap()
    }

    /// FMI 2.0 §2.2.9 structured names: B-names and Q-names joined by dots.
    fn is_structured_name(name: &str) -> bool {
        let mut rest = name;
        loop {
            let (part, tail) = if let Some(q) = rest.strip_prefix('\'') {
                let mut end = None;
                let mut escaped = false;
                for (k, c) in q.char_indices() {
                    if escaped {
                        escaped = false;
                    } else if c == '\\' {
                        escaped = true;
                    } else if c == '\'' {
                        end = Some(k);
                        break;
                    }
                }
                let Some(end) = end else { return false };
                if end == 0 {
                    return false;
                }
                (&rest[..end + 2], &q[end + 1..])
            } else {
                let end = rest.find('.').unwrap_or(rest.len());
                let part = &rest[..end];
                let mut c = part.chars();
                if !matches!(c.next(), Some(x) if x == '_' || x.is_ascii_alphabetic())
                    || !c.all(|x| x == '_' || x.is_ascii_alphanumeric())
                {
                    return false;
                }
                (part, &rest[end..])
            };
            let _ = part;
            if tail.is_empty() {
                return true;
            }
            match tail.strip_prefix('.') {
                Some(t) => rest = t,
                None => return false,
            }
        }
    }

    #[test]
    fn identifiers_outside_the_b_name_grammar_are_quoted() {
        assert_eq!(structured_identifier("stern_mast_L"), "stern_mast_L");
        assert_eq!(structured_identifier("SCM R"), "'SCM R'");
        assert_eq!(structured_identifier("2nd"), "'2nd'");
        assert_eq!(structured_identifier("a'b\"c\\"), "'a\\'b\\\"c\\\\'");
        assert_eq!(structured_identifier("é"), "'_'");
        for n in ["SCM R", "2nd", "a'b\"c\\", "é", "x.y"] {
            let name = format!("muscle.{}.force", structured_identifier(n));
            assert!(is_structured_name(&name), "{name}");
        }
        assert!(!is_structured_name("muscle.SCM R.force"));
        assert!(!is_structured_name("2nd.force"));
    }

    #[test]
    fn rows_come_from_the_model_and_are_well_formed() {
        let model = neck_model_renamed(0, "SCM R");
        let t = table(&model);
        let v = t.variables();
        assert_eq!(
            v.iter().filter(|v| v.name.starts_with("muscle.")).count(),
            4 * model.muscles.len()
        );
        assert_eq!(
            v.iter().filter(|v| v.name.starts_with("level.")).count(),
            8 * 4 * 3
        );
        let sim = Simulator::new(model.clone(), Parameters::default(), 0.0).unwrap();
        let unmet: Vec<&str> = v
            .iter()
            .filter_map(|v| v.name.strip_prefix("unmet_torque."))
            .collect();
        assert_eq!(unmet, sim.controlled_coordinates());
        assert!(t.by_name("muscle.'SCM R'.activation").is_some());
        assert!(t.by_name("level.C4_C5.net.moment.z").is_some());
        assert!(t.by_name("level.C4_C5.reaction.moment.z").is_some());
        let mut names = std::collections::HashSet::new();
        for (k, var) in v.iter().enumerate() {
            assert_eq!(var.value_reference as usize, k);
            assert!(names.insert(var.name.clone()), "duplicate {}", var.name);
            assert!(is_structured_name(&var.name), "{}", var.name);
            assert!(!var.description.is_empty(), "{}", var.name);
            if var.base_type() == BaseType::Real {
                let unit = var
                    .unit()
                    .unwrap_or_else(|| panic!("{} has no unit", var.name));
                assert!(t.units().contains(&unit));
                if unit != Unit::One {
                    assert!(
                        var.description.ends_with(&format!("[{}]", unit.name())),
                        "{}",
                        var.name
                    );
                }
            }
            if let (Some(lo), Some(hi)) = (var.min(), var.max()) {
                assert!(lo < hi, "{}", var.name);
            }
            match var.causality() {
                Causality::Input => assert!(var.initial().is_none() && var.start().is_some()),
                Causality::Parameter => assert!(var.start().is_some()),
                Causality::Output => assert!(var.start().is_none()),
            }
        }
        assert_eq!(
            t.by_name("load_factor.z").unwrap().start(),
            Some(Start::Real(-1.0)),
            "level flight"
        );
    }

    #[test]
    fn duplicate_muscle_names_are_refused() {
        let first = neck_model().muscles[0].name.clone();
        let m = neck_model_renamed(1, &first);
        let sim = Simulator::new(m, Parameters::default(), 0.0).unwrap();
        assert_eq!(
            VariableTable::new(&sim).unwrap_err(),
            TableError::DuplicateName(format!("muscle.{first}.force"))
        );
    }

    #[test]
    fn every_parameter_bound_is_accepted_by_the_simulator() {
        let model = neck_model();
        let t = table(&model);
        for v in t.variables() {
            for bound in [v.min(), v.max()] {
                let mut p = Parameters::default();
                match v.kind {
                    // The three principal moments are bounded together (triangle inequality).
                    Kind::RealParameter { .. } if v.name.starts_with("helmet.inertia.") => {
                        p.helmet.inertia = nalgebra::Vector3::repeat(bound.unwrap())
                    }
                    Kind::RealParameter { set, .. } => set(&mut p, bound.unwrap()),
                    Kind::IntegerParameter { set, .. } => {
                        assert!(set(&mut p, bound.unwrap() as i32))
                    }
                    _ => continue,
                }
                Simulator::new(model.clone(), p, 0.0)
                    .unwrap_or_else(|e| panic!("{} = {:?}: {e}", v.name, bound));
            }
        }
    }

    #[test]
    fn start_values_are_within_bounds_and_accessors_round_trip() {
        let t = table(&neck_model());
        let sim = Simulator::new(neck_model(), Parameters::default(), 0.0).unwrap();
        for v in t.variables() {
            if let (Some(Start::Real(s)), Some(lo), Some(hi)) = (v.start(), v.min(), v.max()) {
                assert!(lo <= s && s <= hi, "{}", v.name);
            }
            match v.kind {
                Kind::RealParameter { get, set, .. } => {
                    let mut p = Parameters::default();
                    set(&mut p, 0.123);
                    assert_eq!(get(&p), 0.123, "{}", v.name);
                }
                Kind::RealInput { get, set, .. } => {
                    let mut i = Inputs::default();
                    set(&mut i, 0.123);
                    assert_eq!(get(&i), 0.123, "{}", v.name);
                }
                Kind::RealOutput { source, .. } => {
                    let mut o = sim.outputs().clone();
                    assert!(AviatorNeck::write_real(source, &mut o, 0.123));
                    assert_eq!(AviatorNeck::read_real(source, &o), 0.123, "{}", v.name);
                }
                _ => {}
            }
        }
    }

    #[test]
    fn the_guid_is_a_hash_of_the_table() {
        let a = table(&neck_model());
        assert_eq!(a.guid(), table(&neck_model()).guid());
        assert_ne!(a.guid(), table(&neck_model_renamed(3, "other")).guid());
        let g = a.guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
    }

    #[test]
    fn the_neck_model_gives_72_muscles_and_6_controlled_coordinates() {
        let t = table(&neck_model());
        let count = |prefix: &str| {
            t.variables()
                .iter()
                .filter(|v| v.name.starts_with(prefix))
                .count()
        };
        assert_eq!(count("muscle."), 4 * 72);
        assert_eq!(count("unmet_torque."), 6);
        assert!(t.by_name("muscle.stern_mast_L.fatigued").is_some());
        assert!(t.by_name("unmet_torque.pitch2").is_some());
    }
}
