//! One set of motor-unit compartments: active MA, resting MR and fatigued MF, with MA + MR + MF = 1.
//!
//! Two compartments are integrated and the third is derived from MA + MR + MF = 1, so
//! conservation holds by construction to round-off (docs/fatigue-equations.md §4.5):
//! MR = 1 − MA − MF in the tracking and relaxing regimes, where MR is bounded away from zero; the
//! largest compartment in the exhausted regime and in Liu's model, where MR itself tends to zero
//! and must be integrated to keep its relative accuracy. All three are stored.

use super::compartmental::close_sum;
use super::error::FatigueError;

/// Fractions of a motor-unit pool (notation of docs/fatigue-equations.md). The rested state is
/// (0, 1, 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compartments {
    ma: f64,
    mr: f64,
    mf: f64,
}

/// Tolerance on |MA + MR + MF − 1| accepted when reading serialized values (1).
pub const SUM_TOLERANCE: f64 = 1e-9;

/// |MA + MR + MF − 1| beyond which trusted values have their largest compartment re-derived
/// (round-off of a closed sum) (1).
const ROUND_OFF_SUM: f64 = 1e-15;

impl Default for Compartments {
    fn default() -> Self {
        Self::RESTED
    }
}

impl Compartments {
    /// The rested state: MA = 0, MR = 1, MF = 0.
    pub const RESTED: Compartments = Compartments {
        ma: 0.0,
        mr: 1.0,
        mf: 0.0,
    };

    /// Builds from MA and MF (MR = 1 − MA − MF); rejects values outside the simplex.
    pub fn new(ma: f64, mf: f64) -> Result<Self, FatigueError> {
        let mr = 1.0 - ma - mf;
        Self::from_values(ma, mr, mf)
    }

    /// Builds from all three fractions, checking bounds and |Σ − 1| ≤ [`SUM_TOLERANCE`]. Values
    /// whose sum is off by more than round-off (1e-15) have their largest compartment
    /// re-derived from the other two; others are kept bit for bit.
    pub fn from_values(ma: f64, mr: f64, mf: f64) -> Result<Self, FatigueError> {
        for (index, what, v) in [(0, "MA", ma), (1, "MR", mr), (2, "MF", mf)] {
            if !v.is_finite() {
                return Err(FatigueError::BadState {
                    index,
                    what,
                    value: v,
                    reason: "not finite",
                });
            }
            if !(0.0..=1.0).contains(&v) {
                return Err(FatigueError::BadState {
                    index,
                    what,
                    value: v,
                    reason: "outside the allowed range [0, 1]",
                });
            }
        }
        let sum = ma + mr + mf;
        if (sum - 1.0).abs() > SUM_TOLERANCE {
            return Err(FatigueError::BadState {
                index: 1,
                what: "MA + MR + MF",
                value: sum,
                reason: "compartments must sum to 1 (tolerance 1e-9)",
            });
        }
        Ok(Self::from_trusted_values(ma, mr, mf))
    }

    /// [`Compartments::from_values`] for values already checked (written by this library): the
    /// same arithmetic, without the checks.
    #[inline]
    pub(crate) fn from_trusted_values(ma: f64, mr: f64, mf: f64) -> Self {
        let sum = ma + mr + mf;
        let [ma, mr, mf] = if (sum - 1.0).abs() > ROUND_OFF_SUM {
            close_sum([ma, mr, mf])
        } else {
            [ma, mr, mf]
        };
        Compartments { ma, mr, mf }
    }

    /// Whether [`Compartments::from_trusted_values`] re-derives values (MA, MR, MF) = `y` (the
    /// same test): their sum is off by more than round-off. Otherwise it keeps their bits.
    #[inline(always)]
    pub(crate) fn drifted(y: [f64; 3]) -> bool {
        let sum = y[0] + y[1] + y[2];
        (sum - 1.0).abs() > ROUND_OFF_SUM
    }

    /// Integrator result with MR derived (no checks).
    #[inline]
    pub(crate) fn raw(ma: f64, mf: f64) -> Self {
        Compartments {
            ma,
            mr: 1.0 - ma - mf,
            mf,
        }
    }

    /// Integrator result with all three given (no checks).
    #[inline]
    pub(crate) const fn raw3(y: [f64; 3]) -> Self {
        Compartments {
            ma: y[0],
            mr: y[1],
            mf: y[2],
        }
    }

    /// (MA, MR, MF).
    #[inline]
    pub(crate) const fn values(&self) -> [f64; 3] {
        [self.ma, self.mr, self.mf]
    }

    /// Active fraction MA (1); force output = MA × fresh F_max.
    pub fn active(&self) -> f64 {
        self.ma
    }

    /// Resting (recruitable) fraction MR = 1 − MA − MF (1).
    pub fn resting(&self) -> f64 {
        self.mr
    }

    /// Fatigued fraction MF (1).
    pub fn fatigued(&self) -> f64 {
        self.mf
    }

    /// Remaining capacity MA + MR = 1 − MF, as a fraction of fresh F_max (1) (Michaud eq. 21).
    pub fn capacity(&self) -> f64 {
        1.0 - self.mf
    }

    /// Task failure for target `target`: capacity below target, `MA + MR < TL`
    /// (docs/fatigue-equations.md §1.2).
    pub fn failed(&self, target: f64) -> bool {
        self.capacity() < target
    }
}
