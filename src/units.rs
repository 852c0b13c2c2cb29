//! The units of the simulator's parameters, inputs and outputs, each with its SI definition
//! (what the FMU's `<UnitDefinitions>` declare and messages print).
//!
//! This module uses nothing else of the crate, so every module may use it.

/// The units used by the Real parameters, inputs and outputs, each with its SI definition.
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
