//! The simulator's parameters and inputs, each declared once: FMU name, unit, allowed range,
//! meaning and accessors. [`Simulator`](super::Simulator) checks its parameters and every input
//! against these rows, and the FMI layer builds its variable table (ranges in the
//! modelDescription, checks at `fmi2Set*`) from the same rows, so the two cannot drift. Defaults
//! are those of [`Parameters::default`] and [`Inputs::default`].
//!
//! Ranges that belong to a lower module are its constants (the helmet's and the seat's are the
//! pilot assembly's); the rest are the simulator's own, narrower than what the libraries below
//! accept (the fatigue library takes rates up to 1e3 1/s, the product up to 10 1/s).

use super::{
    ANGULAR_ACCELERATION_LIMIT, ANGULAR_VELOCITY_LIMIT, FailureMode, InputRange, Inputs,
    LOAD_FACTOR_LIMIT_G, LOAD_FACTOR_POINT_LIMIT, POSTURE_TARGET_LIMIT, Parameters, SuprahyoidMode,
};
use crate::dynamics::CouplingMode;
use crate::fatigue::{FatigueModelKind, RestRuleKind};
use crate::load_sharing::Criterion;
use crate::model::pilot::{
    HELMET_COM_LIMIT, HELMET_INERTIA_MAX, HELMET_MASS_MAX, PosturePreset, SEAT_BACK_ANGLE_RANGE,
};
use crate::range::{OutOfRange, check_range};
use crate::units::Unit;

/// A Real field of `T` (the parameters or the inputs).
#[derive(Debug, Clone, Copy)]
pub struct RealField<T: 'static> {
    /// FMU variable name (structured: `helmet.com.x`).
    pub name: &'static str,
    /// Unit of the value.
    pub unit: Unit,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// What it is (no unit: [`RealField::unit`] says it).
    pub description: &'static str,
    /// Reads the field.
    pub get: fn(&T) -> f64,
    /// Writes the field (range checks are the caller's).
    pub set: fn(&mut T, f64),
}

impl<T> RealField<T> {
    /// Checks the field of `x` against the closed range; NaN and ±Inf are always refused.
    pub fn check(&self, x: &T) -> Result<(), OutOfRange> {
        check_range(
            self.name,
            (self.get)(x),
            self.min,
            self.max,
            self.unit.name(),
        )
    }
}

/// An enum field of `T` coded as the integers `0..count` (its codes from
/// [`crate::integer_codes!`]).
#[derive(Debug, Clone, Copy)]
pub struct CodedField<T: 'static> {
    /// FMU variable name.
    pub name: &'static str,
    /// What it is, with the meaning of every code.
    pub description: &'static str,
    /// Number of codes.
    pub count: i32,
    /// Reads the code.
    pub get: fn(&T) -> i32,
    /// Writes the variant of a code; false if the code names none.
    pub set: fn(&mut T, i32) -> bool,
}

/// One parameter row.
#[derive(Debug, Clone, Copy)]
pub enum ParameterField {
    /// A Real parameter.
    Real(RealField<Parameters>),
    /// An enum parameter.
    Coded(CodedField<Parameters>),
}

impl ParameterField {
    /// The FMU variable name.
    pub fn name(&self) -> &'static str {
        match self {
            ParameterField::Real(f) => f.name,
            ParameterField::Coded(f) => f.name,
        }
    }
}

macro_rules! real {
    ($name:literal, $unit:ident, $min:expr, $max:expr, $($field:ident).+, $description:expr) => {
        ParameterField::Real(RealField {
            name: $name,
            unit: Unit::$unit,
            min: $min,
            max: $max,
            description: $description,
            get: |p: &Parameters| p.$($field).+,
            set: |p: &mut Parameters, v: f64| p.$($field).+ = v,
        })
    };
}

macro_rules! coded {
    ($name:literal, $t:ident, $($field:ident).+, $description:expr) => {
        ParameterField::Coded(CodedField {
            name: $name,
            description: $description,
            count: $t::ALL.len() as i32,
            get: |p: &Parameters| p.$($field).+.code(),
            set: |p: &mut Parameters, c: i32| $t::from_code(c).map(|x| p.$($field).+ = x).is_some(),
        })
    };
}

macro_rules! input {
    ($name:literal, $unit:ident, $limit:expr, $($field:ident).+, $description:expr) => {
        RealField {
            name: $name,
            unit: Unit::$unit,
            min: -$limit,
            max: $limit,
            description: $description,
            get: |i: &Inputs| i.$($field).+,
            set: |i: &mut Inputs, v: f64| i.$($field).+ = v,
        }
    };
}

/// Every parameter, in the order of the FMU's variables.
pub static PARAMETER_TABLE: [ParameterField; 30] = [
    coded!(
        "posture_preset",
        PosturePreset,
        posture,
        "Posture preset: 0 look-ahead (seated upright, looking ahead), 1 check-6 (head turned \
             40 deg and extended 25 deg, torso turned 45 deg, to look behind), 2 custom (targets from the posture.* inputs)"
    ),
    real!(
        "helmet.mass",
        Kilogram,
        0.0,
        HELMET_MASS_MAX,
        helmet.mass,
        "Helmet mass, fixed on the skull"
    ),
    real!(
        "helmet.com.x",
        Metre,
        -HELMET_COM_LIMIT,
        HELMET_COM_LIMIT,
        helmet.com.x,
        "Helmet centre of mass in the skull frame, x (anterior)"
    ),
    real!(
        "helmet.com.y",
        Metre,
        -HELMET_COM_LIMIT,
        HELMET_COM_LIMIT,
        helmet.com.y,
        "Helmet centre of mass in the skull frame, y (superior)"
    ),
    real!(
        "helmet.com.z",
        Metre,
        -HELMET_COM_LIMIT,
        HELMET_COM_LIMIT,
        helmet.com.z,
        "Helmet centre of mass in the skull frame, z (right)"
    ),
    real!(
        "helmet.inertia.x",
        KilogramMetreSquared,
        0.0,
        HELMET_INERTIA_MAX,
        helmet.inertia.x,
        "Helmet principal moment of inertia about its centre of mass, skull x axis; the \
             three must satisfy the triangle inequality"
    ),
    real!(
        "helmet.inertia.y",
        KilogramMetreSquared,
        0.0,
        HELMET_INERTIA_MAX,
        helmet.inertia.y,
        "Helmet principal moment of inertia about its centre of mass, skull y axis"
    ),
    real!(
        "helmet.inertia.z",
        KilogramMetreSquared,
        0.0,
        HELMET_INERTIA_MAX,
        helmet.inertia.z,
        "Helmet principal moment of inertia about its centre of mass, skull z axis"
    ),
    real!(
        "seat_back_angle",
        Radian,
        SEAT_BACK_ANGLE_RANGE.0,
        SEAT_BACK_ANGLE_RANGE.1,
        seat_back_angle,
        "Seat back angle from vertical, reclined positive"
    ),
    coded!(
        "fatigue.model",
        FatigueModelKind,
        fatigue.model,
        "Fatigue model of every muscle: 0 none, 1 3CC (Xia and Frey-Law 2008), 2 3CCr \
             (Looft et al. 2018), 3 Zhou et al. (excitation-driven)"
    ),
    real!(
        "fatigue.fatigue_rate",
        PerSecond,
        0.0,
        10.0,
        fatigue.fatigue_rate,
        "Fatigue rate F of the three-compartment models"
    ),
    real!(
        "fatigue.recovery_rate",
        PerSecond,
        0.0,
        10.0,
        fatigue.recovery_rate,
        "Recovery rate R of the three-compartment models"
    ),
    real!(
        "fatigue.rest_multiplier",
        One,
        1.0,
        100.0,
        fatigue.rest_multiplier,
        "Rest recovery multiplier r of 3CCr (recovery is r R while resting)"
    ),
    coded!(
        "fatigue.rest_rule",
        RestRuleKind,
        fatigue.rest_rule,
        "When the 3CCr rest multiplier applies: 0 while the target load is at most \
             fatigue.rest_threshold (Looft et al. 2018), 1 whenever MA >= TL (older MyoSuite, \
             for comparison only)"
    ),
    real!(
        "fatigue.rest_threshold",
        One,
        0.0,
        1.0,
        fatigue.rest_threshold,
        "Target load at or below which a muscle rests under rest rule 0 (3CCr)"
    ),
    real!(
        "fatigue.development_gain",
        PerSecond,
        1e-3,
        1000.0,
        fatigue.development_gain,
        "Force development gain LD of 3CC and 3CCr"
    ),
    real!(
        "fatigue.relaxation_gain",
        PerSecond,
        1e-3,
        1000.0,
        fatigue.relaxation_gain,
        "Relaxation gain LR of 3CC and 3CCr"
    ),
    real!(
        "fatigue.activation_time_constant",
        Second,
        1e-4,
        1.0,
        fatigue.activation_time_constant,
        "Activation time constant of the Zhou model"
    ),
    real!(
        "fatigue.deactivation_time_constant",
        Second,
        1e-4,
        1.0,
        fatigue.deactivation_time_constant,
        "Deactivation time constant of the Zhou model"
    ),
    coded!(
        "load_sharing.criterion",
        Criterion,
        criterion,
        "Load-sharing criterion: 0 min-max effort (Zhou et al.), 1 sum of squared forces, 2 \
             sum of squared efforts F/F_max, 3 fatigue-weighted (Michaud et al. 2023, eq. 24)"
    ),
    coded!(
        "dynamics.coupling",
        CouplingMode,
        coupling,
        "How the 24 cervical rotations move: 0 driven by the model's couplers (6 independent \
             coordinates), 1 each independent and PD-controlled (Zhou et al.); unmet_torque is \
             reported per coupled coordinate in both"
    ),
    coded!(
        "failure_mode",
        FailureMode,
        failure,
        "What happens when the muscles cannot supply the torque the posture needs: 0 reserve \
             actuators supply it and the posture is held (Zhou et al.; failure shows in \
             unmet_torque and posture_held), 1 it is not supplied and the head moves (the PD \
             controller keeps trying; joint-limit springs stop the head at its range of motion; \
             see posture_error)"
    ),
    real!(
        "load_factor_point.x",
        Metre,
        -LOAD_FACTOR_POINT_LIMIT,
        LOAD_FACTOR_POINT_LIMIT,
        load_factor_point.x,
        "Where load_factor is measured, from the seat reference point, aircraft x (forward); \
             with a nonzero point the FMU moves the load factor to the seat with the angular \
             inputs, n_seat = n - (angular_acceleration x r + angular_velocity x (angular_velocity \
             x r))/g0 (JSBSim's n-pilot is at the eyepoint: F-16 (0, 0, -0.749) m)"
    ),
    real!(
        "load_factor_point.y",
        Metre,
        -LOAD_FACTOR_POINT_LIMIT,
        LOAD_FACTOR_POINT_LIMIT,
        load_factor_point.y,
        "Where load_factor is measured, from the seat reference point, aircraft y (right)"
    ),
    real!(
        "load_factor_point.z",
        Metre,
        -LOAD_FACTOR_POINT_LIMIT,
        LOAD_FACTOR_POINT_LIMIT,
        load_factor_point.z,
        "Where load_factor is measured, from the seat reference point, aircraft z (down; the \
             eyepoint above the seat is negative)"
    ),
    coded!(
        "input_range",
        InputRange,
        input_range,
        "What an input outside its range does: 0 fmi2Error naming the variable and the range \
             (the input is not taken), 1 it is clamped to the range with fmi2Warning naming the \
             variable, the value and the range (NaN is always refused)"
    ),
    coded!(
        "muscles.suprahyoid",
        SuprahyoidMode,
        suprahyoid,
        "What the 14 suprahyoid muscles (digastric, geniohyoid, mylohyoid, stylohyoid) \
             contribute: 0 as in the model file, 1 active force only (passive force zero: the \
             model has no hyoid body, so axial rotation stretches them far beyond optimal \
             length), 2 left out of the load sharing"
    ),
    real!(
        "control.kp",
        PerSecondSquared,
        0.0,
        1e5,
        kp,
        "Posture PD position gain K_p; with internal_step h, h2*K_p + 2*h*K_d <= 4 (step stability)"
    ),
    real!(
        "control.kd",
        PerSecond,
        0.0,
        1e3,
        kd,
        "Posture PD velocity gain K_d; with internal_step h, h2*K_p + 2*h*K_d <= 4 (step stability)"
    ),
    real!(
        "internal_step",
        Second,
        1e-5,
        1e-2,
        internal_step,
        "Internal integration step; each communication step is split into steps of at most \
             this size"
    ),
];

/// Every input, in the order of the FMU's variables.
pub static INPUT_TABLE: [RealField<Inputs>; 15] = [
    input!(
        "load_factor.x",
        StandardGravity,
        LOAD_FACTOR_LIMIT_G,
        load_factor.x,
        "Aircraft load factor at the seat (specific force / standard gravity), body axis x \
         (forward); level flight is z = -1 (JSBSim n-pilot-x-norm)"
    ),
    input!(
        "load_factor.y",
        StandardGravity,
        LOAD_FACTOR_LIMIT_G,
        load_factor.y,
        "Aircraft load factor at the seat (specific force / standard gravity), body axis y \
         (right); level flight is z = -1 (JSBSim n-pilot-y-norm)"
    ),
    input!(
        "load_factor.z",
        StandardGravity,
        LOAD_FACTOR_LIMIT_G,
        load_factor.z,
        "Aircraft load factor at the seat (specific force / standard gravity), body axis z \
         (down); level flight is z = -1 (JSBSim n-pilot-z-norm)"
    ),
    input!(
        "angular_velocity.x",
        RadianPerSecond,
        ANGULAR_VELOCITY_LIMIT,
        angular_velocity.x,
        "Aircraft angular velocity, body axis x (forward)"
    ),
    input!(
        "angular_velocity.y",
        RadianPerSecond,
        ANGULAR_VELOCITY_LIMIT,
        angular_velocity.y,
        "Aircraft angular velocity, body axis y (right)"
    ),
    input!(
        "angular_velocity.z",
        RadianPerSecond,
        ANGULAR_VELOCITY_LIMIT,
        angular_velocity.z,
        "Aircraft angular velocity, body axis z (down)"
    ),
    input!(
        "angular_acceleration.x",
        RadianPerSecondSquared,
        ANGULAR_ACCELERATION_LIMIT,
        angular_acceleration.x,
        "Aircraft angular acceleration, body axis x (forward)"
    ),
    input!(
        "angular_acceleration.y",
        RadianPerSecondSquared,
        ANGULAR_ACCELERATION_LIMIT,
        angular_acceleration.y,
        "Aircraft angular acceleration, body axis y (right)"
    ),
    input!(
        "angular_acceleration.z",
        RadianPerSecondSquared,
        ANGULAR_ACCELERATION_LIMIT,
        angular_acceleration.z,
        "Aircraft angular acceleration, body axis z (down)"
    ),
    input!(
        "posture.head_pitch",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.head_pitch,
        "Head pitch target relative to the trunk, flexion positive; used when posture_preset = \
         2 (custom)"
    ),
    input!(
        "posture.head_roll",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.head_roll,
        "Head roll target relative to the trunk, right ear down positive; used when \
         posture_preset = 2 (custom)"
    ),
    input!(
        "posture.head_yaw",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.head_yaw,
        "Head yaw target relative to the trunk, left turn positive; used when posture_preset = \
         2 (custom)"
    ),
    input!(
        "posture.torso_pitch",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.torso_pitch,
        "Torso pitch target relative to the seat; used when posture_preset = 2 (custom)"
    ),
    input!(
        "posture.torso_roll",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.torso_roll,
        "Torso roll target relative to the seat; used when posture_preset = 2 (custom)"
    ),
    input!(
        "posture.torso_yaw",
        Radian,
        POSTURE_TARGET_LIMIT,
        posture.torso_yaw,
        "Torso yaw target relative to the seat; used when posture_preset = 2 (custom)"
    ),
];

impl Parameters {
    /// Checks every Real parameter against its row of [`PARAMETER_TABLE`], naming the first
    /// one out of range. (Conditions across parameters, such as the PD step bound and the
    /// helmet's triangle inequality, are checked where they are used.)
    pub fn check_ranges(&self) -> Result<(), OutOfRange> {
        for row in &PARAMETER_TABLE {
            if let ParameterField::Real(f) = row {
                f.check(self)?;
            }
        }
        Ok(())
    }
}

impl Inputs {
    /// Checks every input against its row of [`INPUT_TABLE`], naming the first one out of
    /// range.
    pub fn check_ranges(&self) -> Result<(), OutOfRange> {
        for f in &INPUT_TABLE {
            f.check(self)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The value just outside `[min, max]` on each side (a relative step for large bounds).
    fn outside(min: f64, max: f64) -> [f64; 2] {
        let step = |x: f64| 1e-9_f64.max(x.abs() * 1e-9);
        [min - step(min), max + step(max)]
    }

    #[test]
    fn every_real_parameter_takes_its_bounds_and_refuses_beyond_them_by_name() {
        for row in &PARAMETER_TABLE {
            let ParameterField::Real(f) = row else {
                continue;
            };
            for v in [f.min, f.max] {
                let mut p = Parameters::default();
                (f.set)(&mut p, v);
                assert_eq!(p.check_ranges(), Ok(()), "{} = {v}", f.name);
            }
            for v in outside(f.min, f.max).into_iter().chain([f64::NAN]) {
                let mut p = Parameters::default();
                (f.set)(&mut p, v);
                let e = p.check_ranges().expect_err(f.name);
                assert_eq!(e.name, f.name);
                assert!(e.to_string().contains(f.unit.name()), "{e}");
            }
        }
    }

    #[test]
    fn every_input_takes_its_bounds_and_refuses_beyond_them_by_name() {
        for f in &INPUT_TABLE {
            for v in [f.min, f.max] {
                let mut i = Inputs::default();
                (f.set)(&mut i, v);
                assert_eq!(i.check_ranges(), Ok(()), "{} = {v}", f.name);
            }
            for v in outside(f.min, f.max).into_iter().chain([f64::INFINITY]) {
                let mut i = Inputs::default();
                (f.set)(&mut i, v);
                assert_eq!(i.check_ranges().expect_err(f.name).name, f.name);
            }
        }
    }

    #[test]
    fn accessors_round_trip_and_defaults_are_in_range() {
        assert_eq!(Parameters::default().check_ranges(), Ok(()));
        assert_eq!(Inputs::default().check_ranges(), Ok(()));
        let mut names = std::collections::HashSet::new();
        for row in &PARAMETER_TABLE {
            assert!(names.insert(row.name()), "{} twice", row.name());
            match row {
                ParameterField::Real(f) => {
                    let mut p = Parameters::default();
                    let v = 0.5 * (f.min + f.max);
                    (f.set)(&mut p, v);
                    assert_eq!((f.get)(&p), v, "{}", f.name);
                }
                ParameterField::Coded(f) => {
                    for c in 0..f.count {
                        let mut p = Parameters::default();
                        assert!((f.set)(&mut p, c), "{} code {c}", f.name);
                        assert_eq!((f.get)(&p), c, "{}", f.name);
                    }
                    let mut p = Parameters::default();
                    assert!(!(f.set)(&mut p, f.count), "{}", f.name);
                    assert!(!(f.set)(&mut p, -1), "{}", f.name);
                    assert_eq!(p, Parameters::default());
                }
            }
        }
        for f in &INPUT_TABLE {
            assert!(names.insert(f.name), "{} twice", f.name);
            let mut i = Inputs::default();
            (f.set)(&mut i, 0.25 * f.max);
            assert_eq!((f.get)(&i), 0.25 * f.max, "{}", f.name);
        }
    }
}
