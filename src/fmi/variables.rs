//! The one variable table: every FMU variable, built from a [`Simulator`] (per-level rows from
//! [`CERVICAL_LEVELS`], per-muscle rows from the model's muscles, per-coordinate rows from
//! [`Simulator::controlled_coordinates`]). It drives the value references, get/set dispatch,
//! the modelDescription, the documentation and the GUID.
//!
//! Value references are the row indices, so they are unique across all base types; the
//! ScalarVariable index of a row (used in `<ModelStructure>`) is its value reference + 1.

use std::fmt::Write as _;

use sha2::{Digest, Sha256};

use super::fmu_model::FmuModel;
use super::neck::AviatorNeck;
use crate::dynamics::CouplingMode;
use crate::fatigue::{FatigueModelKind, RestRuleKind};
use crate::load_sharing::Criterion;
use crate::model::pilot::PosturePreset;
use crate::sim::{
    ANGULAR_ACCELERATION_LIMIT, ANGULAR_VELOCITY_LIMIT, CERVICAL_LEVELS, FailureMode, InputRange,
    Inputs, LOAD_FACTOR_LIMIT_G, LOAD_FACTOR_POINT_LIMIT, Outputs, POSTURE_TARGET_LIMIT,
    POSTURE_UNMET_ALLOWANCE, POSTURE_UNMET_FRACTION, Parameters, Simulator, SuprahyoidMode,
};

/// The units used by the FMU's Real variables, each with its SI definition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Unit {
    /// Dimensionless.
    One,
    /// Second.
    Second,
    /// Per second.
    PerSecond,
    /// Per second squared.
    PerSecondSquared,
    /// Metre.
    Metre,
    /// Kilogram.
    Kilogram,
    /// Kilogram square metre (moment of inertia).
    KilogramMetreSquared,
    /// Newton.
    Newton,
    /// Newton metre.
    NewtonMetre,
    /// Radian.
    Radian,
    /// Radian per second.
    RadianPerSecond,
    /// Radian per second squared.
    RadianPerSecondSquared,
    /// Standard gravity, 9.80665 m/s² (load factor).
    StandardGravity,
}

/// Exponents of the SI base units of a [`Unit`] and its factor: value_SI = factor · value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseUnit {
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
    /// Factor to SI.
    pub factor: f64,
}

impl Unit {
    /// The unit's name as written in the modelDescription.
    pub fn name(self) -> &'static str {
        match self {
            Unit::One => "1",
            Unit::Second => "s",
            Unit::PerSecond => "1/s",
            Unit::PerSecondSquared => "1/s2",
            Unit::Metre => "m",
            Unit::Kilogram => "kg",
            Unit::KilogramMetreSquared => "kg.m2",
            Unit::Newton => "N",
            Unit::NewtonMetre => "N.m",
            Unit::Radian => "rad",
            Unit::RadianPerSecond => "rad/s",
            Unit::RadianPerSecondSquared => "rad/s2",
            Unit::StandardGravity => "g",
        }
    }

    /// The unit in SI base units.
    pub fn base(self) -> BaseUnit {
        let b = |kg, m, s, rad| BaseUnit {
            kg,
            m,
            s,
            rad,
            factor: 1.0,
        };
        match self {
            Unit::One => b(0, 0, 0, 0),
            Unit::Second => b(0, 0, 1, 0),
            Unit::PerSecond => b(0, 0, -1, 0),
            Unit::PerSecondSquared => b(0, 0, -2, 0),
            Unit::Metre => b(0, 1, 0, 0),
            Unit::Kilogram => b(1, 0, 0, 0),
            Unit::KilogramMetreSquared => b(1, 2, 0, 0),
            Unit::Newton => b(1, 1, -2, 0),
            Unit::NewtonMetre => b(1, 2, -2, 0),
            Unit::Radian => b(0, 0, 0, 1),
            Unit::RadianPerSecond => b(0, 0, -1, 1),
            Unit::RadianPerSecondSquared => b(0, 0, -2, 1),
            Unit::StandardGravity => BaseUnit {
                factor: 9.80665,
                ..b(0, 1, -2, 0)
            },
        }
    }
}

/// The loads reported at each cervical level (see [`Outputs`] for their definitions).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LevelLoad {
    /// `level_reaction_force`: the joint reaction with every force element applied.
    ReactionForce,
    /// `level_reaction_moment`.
    ReactionMoment,
    /// `level_net_force`: the net intersegmental force (no force element applied).
    NetForce,
    /// `level_net_moment`.
    NetMoment,
}

impl LevelLoad {
    /// Every level load, in the order of the variable table.
    pub const ALL: [LevelLoad; 4] = [
        LevelLoad::NetForce,
        LevelLoad::NetMoment,
        LevelLoad::ReactionForce,
        LevelLoad::ReactionMoment,
    ];

    fn of(self, o: &Outputs) -> &Vec<nalgebra::Vector3<f64>> {
        match self {
            LevelLoad::ReactionForce => &o.level_reaction_force,
            LevelLoad::ReactionMoment => &o.level_reaction_moment,
            LevelLoad::NetForce => &o.level_net_force,
            LevelLoad::NetMoment => &o.level_net_moment,
        }
    }

    fn of_mut(self, o: &mut Outputs) -> &mut Vec<nalgebra::Vector3<f64>> {
        match self {
            LevelLoad::ReactionForce => &mut o.level_reaction_force,
            LevelLoad::ReactionMoment => &mut o.level_reaction_moment,
            LevelLoad::NetForce => &mut o.level_net_force,
            LevelLoad::NetMoment => &mut o.level_net_moment,
        }
    }
}

/// Where a Real output's value lives in [`Outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RealOutput {
    /// One component of a load at a cervical level.
    Level {
        /// Index into [`CERVICAL_LEVELS`].
        level: usize,
        /// Which load.
        load: LevelLoad,
        /// 0, 1, 2 for x, y, z.
        axis: usize,
    },
    /// `muscle_force[i]`
    MuscleForce(usize),
    /// `muscle_activation[i]`
    MuscleActivation(usize),
    /// `muscle_active[i]`
    MuscleActive(usize),
    /// `muscle_fatigued[i]`
    MuscleFatigued(usize),
    /// `unmet_torque[i]`
    UnmetTorque(usize),
    /// `head_orientation[axis]`
    HeadOrientation(usize),
    /// `head_orientation_error[axis]`
    HeadOrientationError(usize),
    /// `posture_error`
    PostureError,
}

impl RealOutput {
    /// Reads the value from `o`; an index past the end (outputs of another shape) reads NaN.
    pub fn read(self, o: &Outputs) -> f64 {
        let v = match self {
            RealOutput::Level { level, load, axis } => load.of(o).get(level).map(|f| f[axis]),
            RealOutput::MuscleForce(i) => o.muscle_force.get(i).copied(),
            RealOutput::MuscleActivation(i) => o.muscle_activation.get(i).copied(),
            RealOutput::MuscleActive(i) => o.muscle_active.get(i).copied(),
            RealOutput::MuscleFatigued(i) => o.muscle_fatigued.get(i).copied(),
            RealOutput::UnmetTorque(i) => o.unmet_torque.get(i).copied(),
            RealOutput::HeadOrientation(axis) => Some(o.head_orientation[axis]),
            RealOutput::HeadOrientationError(axis) => Some(o.head_orientation_error[axis]),
            RealOutput::PostureError => Some(o.posture_error),
        };
        v.unwrap_or(f64::NAN)
    }

    /// Writes the value into `o` (used when restoring a serialized state); false if `o` has no
    /// such slot.
    pub fn write(self, o: &mut Outputs, v: f64) -> bool {
        let slot = match self {
            RealOutput::Level { level, load, axis } => {
                load.of_mut(o).get_mut(level).map(|f| &mut f[axis])
            }
            RealOutput::MuscleForce(i) => o.muscle_force.get_mut(i),
            RealOutput::MuscleActivation(i) => o.muscle_activation.get_mut(i),
            RealOutput::MuscleActive(i) => o.muscle_active.get_mut(i),
            RealOutput::MuscleFatigued(i) => o.muscle_fatigued.get_mut(i),
            RealOutput::UnmetTorque(i) => o.unmet_torque.get_mut(i),
            RealOutput::HeadOrientation(axis) => Some(&mut o.head_orientation[axis]),
            RealOutput::HeadOrientationError(axis) => Some(&mut o.head_orientation_error[axis]),
            RealOutput::PostureError => Some(&mut o.posture_error),
        };
        match slot {
            Some(s) => {
                *s = v;
                true
            }
            None => false,
        }
    }
}

/// Where a Boolean output's value lives in [`Outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BooleanOutput {
    /// `posture_held`
    PostureHeld,
}

impl BooleanOutput {
    /// Reads the value from `o`.
    pub fn read(self, o: &Outputs) -> bool {
        match self {
            BooleanOutput::PostureHeld => o.posture_held,
        }
    }

    /// Writes the value into `o`.
    pub fn write(self, o: &mut Outputs, v: bool) {
        match self {
            BooleanOutput::PostureHeld => o.posture_held = v,
        }
    }
}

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

const AXES: [&str; 3] = ["x", "y", "z"];
const ANGLES: [&str; 3] = ["pitch", "roll", "yaw"];

macro_rules! real_parameter {
    ($unit:expr, $min:expr, $max:expr, $($field:ident).+) => {
        Kind::RealParameter {
            unit: $unit,
            min: $min,
            max: $max,
            get: |p: &Parameters| p.$($field).+,
            set: |p: &mut Parameters, v: f64| p.$($field).+ = v,
        }
    };
}

/// An Integer parameter coding the enum `$t` (its codes from [`crate::integer_codes!`]) in the
/// field `$field` of [`Parameters`].
macro_rules! integer_parameter {
    ($t:ident, $($field:ident).+) => {
        Kind::IntegerParameter {
            min: 0,
            max: $t::ALL.len() as i32 - 1,
            get: |p: &Parameters| p.$($field).+.code(),
            set: |p: &mut Parameters, c: i32| $t::from_code(c).map(|x| p.$($field).+ = x).is_some(),
        }
    };
}

macro_rules! real_input {
    ($unit:expr, $limit:expr, $($field:ident).+) => {
        Kind::RealInput {
            unit: $unit,
            min: -$limit,
            max: $limit,
            get: |i: &Inputs| i.$($field).+,
            set: |i: &mut Inputs, v: f64| i.$($field).+ = v,
        }
    };
}

/// Name, description and unit of one component of a cervical level's load.
fn level_row(level_name: &str, load: LevelLoad, axis: usize, a: &str) -> (String, String, Unit) {
    let lower = level_name.rsplit('_').next().unwrap_or(level_name);
    let frame = format!(
        "{a} axis of the lower vertebra's ({lower}) frame (x anterior, y superior, z right)"
    );
    let (group, what, meaning) = match load {
        LevelLoad::NetForce | LevelLoad::NetMoment => (
            "net",
            "Net intersegmental",
            "what everything above the level needs from below it (inverse dynamics, no muscle, \
             bushing or reserve applied; muscles, tissues and bone together transmit it)",
        ),
        LevelLoad::ReactionForce | LevelLoad::ReactionMoment => (
            "reaction",
            "Joint reaction",
            "what the joint itself transmits once every muscle and bushing is applied \
             (OpenSim JointReaction: bone-on-bone load plus any reserve torque)",
        ),
    };
    match load {
        LevelLoad::NetForce | LevelLoad::ReactionForce => (
            format!("level.{level_name}.{group}.force.{a}"),
            format!(
                "{what} force at {level_name} on the upper vertebra from the lower one, {frame}: \
                 {meaning}{} [N]",
                if axis == 1 {
                    "; positive is compression"
                } else {
                    ""
                }
            ),
            Unit::Newton,
        ),
        LevelLoad::NetMoment | LevelLoad::ReactionMoment => (
            format!("level.{level_name}.{group}.moment.{a}"),
            format!(
                "{what} moment at {level_name} on the upper vertebra from the lower one, about \
                 the {frame}, at the joint centre: {meaning}{} [N.m]",
                match axis {
                    0 => "; positive bends to the right",
                    1 => "; positive turns to the left",
                    _ => "; positive is extension",
                }
            ),
            Unit::NewtonMetre,
        ),
    }
}

impl VariableTable<AviatorNeck> {
    /// Builds the table for the model, parameters and controlled coordinates of `sim`.
    pub fn new(sim: &Simulator) -> Result<Self, TableError> {
        let mut rows: Vec<(String, String, Kind)> = Vec::new();
        let mut add = |name: String, description: String, kind: Kind| {
            rows.push((name, description, kind));
        };
        for (name, description, kind) in parameter_rows() {
            add(name.to_string(), description.to_string(), kind);
        }
        for (name, description, kind) in input_rows() {
            add(name, description, kind);
        }

        for (level, level_name) in CERVICAL_LEVELS.iter().enumerate() {
            for load in LevelLoad::ALL {
                for (axis, a) in AXES.iter().enumerate() {
                    let (name, description, unit) = level_row(level_name, load, axis, a);
                    add(
                        name,
                        description,
                        Kind::RealOutput {
                            unit,
                            min: None,
                            max: None,
                            source: RealOutput::Level { level, load, axis },
                        },
                    );
                }
            }
        }

        for (i, muscle) in sim.model().muscles.iter().enumerate() {
            let id = structured_identifier(&muscle.name);
            let m = &muscle.name;
            let unit_interval = |source| Kind::RealOutput {
                unit: Unit::One,
                min: Some(0.0),
                max: Some(1.0),
                source,
            };
            add(
                format!("muscle.{id}.force"),
                format!("Tendon force of muscle {m} [N]"),
                Kind::RealOutput {
                    unit: Unit::Newton,
                    min: Some(0.0),
                    max: None,
                    source: RealOutput::MuscleForce(i),
                },
            );
            add(
                format!("muscle.{id}.activation"),
                format!("Activation of muscle {m} [1]"),
                unit_interval(RealOutput::MuscleActivation(i)),
            );
            add(
                format!("muscle.{id}.active"),
                format!("Active fraction MA of the motor units of muscle {m} (fatigue model) [1]"),
                unit_interval(RealOutput::MuscleActive(i)),
            );
            add(
                format!("muscle.{id}.fatigued"),
                format!(
                    "Fatigued fraction MF of the motor units of muscle {m} (fatigue model) [1]"
                ),
                unit_interval(RealOutput::MuscleFatigued(i)),
            );
        }

        for (i, coordinate) in sim.controlled_coordinates().iter().enumerate() {
            add(
                format!("unmet_torque.{}", structured_identifier(coordinate)),
                format!(
                    "Torque about coordinate {coordinate} that the muscles could not supply \
                     (carried by the reserve actuator) [N.m]"
                ),
                Kind::RealOutput {
                    unit: Unit::NewtonMetre,
                    min: None,
                    max: None,
                    source: RealOutput::UnmetTorque(i),
                },
            );
        }
        add(
            "posture_held".to_string(),
            format!(
                "True while the muscles alone hold the posture: every unmet torque within {} % \
                 of the torque required there plus {} N.m",
                POSTURE_UNMET_FRACTION * 100.0,
                POSTURE_UNMET_ALLOWANCE
            ),
            Kind::BooleanOutput(BooleanOutput::PostureHeld),
        );
        for (axis, a) in ANGLES.iter().enumerate() {
            add(
                format!("head_orientation.{a}"),
                format!(
                    "Head (skull) {a} relative to the seat, about the model {} axis \
                     (rotation R = Rz Rx Ry) [rad]",
                    ["z (right)", "x (anterior)", "y (superior)"][axis]
                ),
                Kind::RealOutput {
                    unit: Unit::Radian,
                    min: None,
                    max: None,
                    source: RealOutput::HeadOrientation(axis),
                },
            );
        }

        for (axis, a) in ANGLES.iter().enumerate() {
            add(
                format!("head_orientation_error.{a}"),
                format!(
                    "head_orientation.{a} minus its value at the posture target, wrapped to \
                     (-pi, pi]; nonzero when the head leaves the posture (failure_mode 1) [rad]"
                ),
                Kind::RealOutput {
                    unit: Unit::Radian,
                    min: None,
                    max: None,
                    source: RealOutput::HeadOrientationError(axis),
                },
            );
        }
        add(
            "posture_error".to_string(),
            "Angle of the rotation from the head's target orientation to its actual one; 0 \
             while the posture is held exactly [rad]"
                .to_string(),
            Kind::RealOutput {
                unit: Unit::Radian,
                min: Some(0.0),
                max: None,
                source: RealOutput::PostureError,
            },
        );

        VariableTable::from_rows(rows)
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
        let variables = rows
            .into_iter()
            .enumerate()
            .map(|(vr, (name, description, kind))| Variable {
                name,
                value_reference: vr as u32,
                description,
                kind,
            })
            .collect();
        Ok(VariableTable { variables })
    }

    /// Every variable, in value-reference order.
    pub fn variables(&self) -> &[Variable<M>] {
        &self.variables
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable<M>> {
        self.variables.get(vr as usize)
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

    /// SHA-256 of the canonical table text and the crate version.
    pub fn digest(&self) -> [u8; 32] {
        let mut h = Sha256::new();
        h.update(b"aviator-neck ");
        h.update(env!("CARGO_PKG_VERSION").as_bytes());
        h.update(b"\n");
        h.update(self.canonical_text().as_bytes());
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

/// The parameter rows (fixed for every model).
fn parameter_rows() -> Vec<(&'static str, &'static str, Kind)> {
    use Unit::*;
    vec![
        (
            "posture_preset",
            "Posture preset: 0 look-ahead (seated upright, looking ahead), 1 check-6 (head turned \
             40 deg and extended 25 deg, torso turned 45 deg, to look behind), 2 custom (targets from the posture.* inputs)",
            integer_parameter!(PosturePreset, posture),
        ),
        (
            "helmet.mass",
            "Helmet mass, fixed on the skull [kg]",
            real_parameter!(Kilogram, 0.0, 5.0, helmet.mass),
        ),
        (
            "helmet.com.x",
            "Helmet centre of mass in the skull frame, x (anterior) [m]",
            real_parameter!(Metre, -0.3, 0.3, helmet.com.x),
        ),
        (
            "helmet.com.y",
            "Helmet centre of mass in the skull frame, y (superior) [m]",
            real_parameter!(Metre, -0.3, 0.3, helmet.com.y),
        ),
        (
            "helmet.com.z",
            "Helmet centre of mass in the skull frame, z (right) [m]",
            real_parameter!(Metre, -0.3, 0.3, helmet.com.z),
        ),
        (
            "helmet.inertia.x",
            "Helmet principal moment of inertia about its centre of mass, skull x axis; the \
             three must satisfy the triangle inequality [kg.m2]",
            real_parameter!(KilogramMetreSquared, 0.0, 0.5, helmet.inertia.x),
        ),
        (
            "helmet.inertia.y",
            "Helmet principal moment of inertia about its centre of mass, skull y axis [kg.m2]",
            real_parameter!(KilogramMetreSquared, 0.0, 0.5, helmet.inertia.y),
        ),
        (
            "helmet.inertia.z",
            "Helmet principal moment of inertia about its centre of mass, skull z axis [kg.m2]",
            real_parameter!(KilogramMetreSquared, 0.0, 0.5, helmet.inertia.z),
        ),
        (
            "seat_back_angle",
            "Seat back angle from vertical, reclined positive [rad]",
            real_parameter!(Radian, -0.2, 1.2, seat_back_angle),
        ),
        (
            "fatigue.model",
            "Fatigue model of every muscle: 0 none, 1 3CC (Xia and Frey-Law 2008), 2 3CCr \
             (Looft et al. 2018), 3 Zhou et al. (excitation-driven)",
            integer_parameter!(FatigueModelKind, fatigue.model),
        ),
        (
            "fatigue.fatigue_rate",
            "Fatigue rate F of the three-compartment models [1/s]",
            real_parameter!(PerSecond, 0.0, 10.0, fatigue.fatigue_rate),
        ),
        (
            "fatigue.recovery_rate",
            "Recovery rate R of the three-compartment models [1/s]",
            real_parameter!(PerSecond, 0.0, 10.0, fatigue.recovery_rate),
        ),
        (
            "fatigue.rest_multiplier",
            "Rest recovery multiplier r of 3CCr (recovery is r R while resting) [1]",
            real_parameter!(One, 1.0, 100.0, fatigue.rest_multiplier),
        ),
        (
            "fatigue.rest_rule",
            "When the 3CCr rest multiplier applies: 0 while the target load is at most \
             fatigue.rest_threshold (Looft et al. 2018), 1 whenever MA >= TL (older MyoSuite, \
             for comparison only)",
            integer_parameter!(RestRuleKind, fatigue.rest_rule),
        ),
        (
            "fatigue.rest_threshold",
            "Target load at or below which a muscle rests under rest rule 0 (3CCr) [1]",
            real_parameter!(One, 0.0, 1.0, fatigue.rest_threshold),
        ),
        (
            "fatigue.development_gain",
            "Force development gain LD of 3CC and 3CCr [1/s]",
            real_parameter!(PerSecond, 1e-3, 1000.0, fatigue.development_gain),
        ),
        (
            "fatigue.relaxation_gain",
            "Relaxation gain LR of 3CC and 3CCr [1/s]",
            real_parameter!(PerSecond, 1e-3, 1000.0, fatigue.relaxation_gain),
        ),
        (
            "fatigue.activation_time_constant",
            "Activation time constant of the Zhou model [s]",
            real_parameter!(Second, 1e-4, 1.0, fatigue.activation_time_constant),
        ),
        (
            "fatigue.deactivation_time_constant",
            "Deactivation time constant of the Zhou model [s]",
            real_parameter!(Second, 1e-4, 1.0, fatigue.deactivation_time_constant),
        ),
        (
            "load_sharing.criterion",
            "Load-sharing criterion: 0 min-max effort (Zhou et al.), 1 sum of squared forces, 2 \
             sum of squared efforts F/F_max, 3 fatigue-weighted (Michaud et al. 2023, eq. 24)",
            integer_parameter!(Criterion, criterion),
        ),
        (
            "dynamics.coupling",
            "How the 24 cervical rotations move: 0 driven by the model's couplers (6 independent \
             coordinates), 1 each independent and PD-controlled (Zhou et al.); unmet_torque is \
             reported per coupled coordinate in both",
            integer_parameter!(CouplingMode, coupling),
        ),
        (
            "failure_mode",
            "What happens when the muscles cannot supply the torque the posture needs: 0 reserve \
             actuators supply it and the posture is held (Zhou et al.; failure shows in \
             unmet_torque and posture_held), 1 it is not supplied and the head moves (the PD \
             controller keeps trying; joint-limit springs stop the head at its range of motion; \
             see posture_error)",
            integer_parameter!(FailureMode, failure),
        ),
        (
            "load_factor_point.x",
            "Where load_factor is measured, from the seat reference point, aircraft x (forward); \
             with a nonzero point the FMU moves the load factor to the seat with the angular \
             inputs, n_seat = n - (angular_acceleration x r + angular_velocity x (angular_velocity \
             x r))/g0 (JSBSim's n-pilot is at the eyepoint: F-16 (0, 0, -0.749) m) [m]",
            real_parameter!(
                Metre,
                -LOAD_FACTOR_POINT_LIMIT,
                LOAD_FACTOR_POINT_LIMIT,
                load_factor_point.x
            ),
        ),
        (
            "load_factor_point.y",
            "Where load_factor is measured, from the seat reference point, aircraft y (right) [m]",
            real_parameter!(
                Metre,
                -LOAD_FACTOR_POINT_LIMIT,
                LOAD_FACTOR_POINT_LIMIT,
                load_factor_point.y
            ),
        ),
        (
            "load_factor_point.z",
            "Where load_factor is measured, from the seat reference point, aircraft z (down; the \
             eyepoint above the seat is negative) [m]",
            real_parameter!(
                Metre,
                -LOAD_FACTOR_POINT_LIMIT,
                LOAD_FACTOR_POINT_LIMIT,
                load_factor_point.z
            ),
        ),
        (
            "input_range",
            "What an input outside its range does: 0 fmi2Error naming the variable and the range \
             (the input is not taken), 1 it is clamped to the range with fmi2Warning naming the \
             variable, the value and the range (NaN is always refused)",
            integer_parameter!(InputRange, input_range),
        ),
        (
            "muscles.suprahyoid",
            "What the 14 suprahyoid muscles (digastric, geniohyoid, mylohyoid, stylohyoid) \
             contribute: 0 as in the model file, 1 active force only (passive force zero: the \
             model has no hyoid body, so axial rotation stretches them far beyond optimal \
             length), 2 left out of the load sharing",
            integer_parameter!(SuprahyoidMode, suprahyoid),
        ),
        (
            "control.kp",
            "Posture PD position gain K_p; with internal_step h, h2*K_p + 2*h*K_d <= 4 (step stability) [1/s2]",
            real_parameter!(PerSecondSquared, 0.0, 1e5, kp),
        ),
        (
            "control.kd",
            "Posture PD velocity gain K_d; with internal_step h, h2*K_p + 2*h*K_d <= 4 (step stability) [1/s]",
            real_parameter!(PerSecond, 0.0, 1e3, kd),
        ),
        (
            "internal_step",
            "Internal integration step; each communication step is split into steps of at most \
             this size [s]",
            real_parameter!(Second, 1e-5, 1e-2, internal_step),
        ),
    ]
}

/// The input rows (fixed for every model).
fn input_rows() -> Vec<(String, String, Kind)> {
    use Unit::*;
    let mut rows = Vec::new();
    let axis_word = ["forward", "right", "down"];
    for (k, a) in AXES.iter().enumerate() {
        let kind = match k {
            0 => real_input!(StandardGravity, LOAD_FACTOR_LIMIT_G, load_factor.x),
            1 => real_input!(StandardGravity, LOAD_FACTOR_LIMIT_G, load_factor.y),
            _ => real_input!(StandardGravity, LOAD_FACTOR_LIMIT_G, load_factor.z),
        };
        rows.push((
            format!("load_factor.{a}"),
            format!(
                "Aircraft load factor at the seat (specific force / standard gravity), body axis \
                 {a} ({}); level flight is z = -1 (JSBSim n-pilot-{a}-norm) [g]",
                axis_word[k]
            ),
            kind,
        ));
    }
    for (k, a) in AXES.iter().enumerate() {
        let kind = match k {
            0 => real_input!(RadianPerSecond, ANGULAR_VELOCITY_LIMIT, angular_velocity.x),
            1 => real_input!(RadianPerSecond, ANGULAR_VELOCITY_LIMIT, angular_velocity.y),
            _ => real_input!(RadianPerSecond, ANGULAR_VELOCITY_LIMIT, angular_velocity.z),
        };
        rows.push((
            format!("angular_velocity.{a}"),
            format!(
                "Aircraft angular velocity, body axis {a} ({}) [rad/s]",
                axis_word[k]
            ),
            kind,
        ));
    }
    for (k, a) in AXES.iter().enumerate() {
        let kind = match k {
            0 => real_input!(
                RadianPerSecondSquared,
                ANGULAR_ACCELERATION_LIMIT,
                angular_acceleration.x
            ),
            1 => real_input!(
                RadianPerSecondSquared,
                ANGULAR_ACCELERATION_LIMIT,
                angular_acceleration.y
            ),
            _ => real_input!(
                RadianPerSecondSquared,
                ANGULAR_ACCELERATION_LIMIT,
                angular_acceleration.z
            ),
        };
        rows.push((
            format!("angular_acceleration.{a}"),
            format!(
                "Aircraft angular acceleration, body axis {a} ({}) [rad/s2]",
                axis_word[k]
            ),
            kind,
        ));
    }
    let l = POSTURE_TARGET_LIMIT;
    let targets: [(&str, &str, Kind); 6] = [
        (
            "head_pitch",
            "Head pitch target relative to the trunk, flexion positive",
            real_input!(Radian, l, posture.head_pitch),
        ),
        (
            "head_roll",
            "Head roll target relative to the trunk, right ear down positive",
            real_input!(Radian, l, posture.head_roll),
        ),
        (
            "head_yaw",
            "Head yaw target relative to the trunk, left turn positive",
            real_input!(Radian, l, posture.head_yaw),
        ),
        (
            "torso_pitch",
            "Torso pitch target relative to the seat",
            real_input!(Radian, l, posture.torso_pitch),
        ),
        (
            "torso_roll",
            "Torso roll target relative to the seat",
            real_input!(Radian, l, posture.torso_roll),
        ),
        (
            "torso_yaw",
            "Torso yaw target relative to the seat",
            real_input!(Radian, l, posture.torso_yaw),
        ),
    ];
    for (name, what, kind) in targets {
        rows.push((
            format!("posture.{name}"),
            format!("{what}; used when posture_preset = 2 (custom) [rad]"),
            kind,
        ));
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::test_support::{neck_model, neck_model_renamed};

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
                    assert!(source.write(&mut o, 0.123));
                    assert_eq!(source.read(&o), 0.123, "{}", v.name);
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
