//! The dimensionless Hill-muscle curves of De Groote, Kinney, Rao & Fregly 2016, "Evaluation of
//! direct collocation optimal control problem formulations for solving the muscle redundancy
//! problem", Ann. Biomed. Eng. 44(10):2922–2936, supplementary material — in the form OpenSim's
//! `DeGrooteFregly2016Muscle` evaluates them (opensim-core `OpenSim/Actuators/DeGrooteFregly2016Muscle.h`),
//! so that a cross-check against OpenSim is exact.
//!
//! * Active force–length `f_L(l̃)`: a sum of three Gaussian-like terms
//!   `b1·exp(−½ (l̃ − b2)² / (b3 + b4·l̃)²)`. The supplement rounds the constants to three digits
//!   (b11 = 0.815, b21 = 1.055, b31 = 0.162, b41 = 0.063, b12 = 0.433, b22 = 0.717, b32 = −0.030,
//!   b42 = 0.200, b13 = 0.1, b23 = 1, b33 = 0.354, b43 = 0); OpenSim uses the full-precision
//!   values of the authors' code (simtk.org project `optcntrlmuscle`) with b11 adjusted so that
//!   f_L(1) = 1. Those are the values below.
//! * Passive force–length `f_PE(l̃) = (exp(kPE (l̃ − 1)/e0) − o) / (exp(kPE) − o)` with
//!   `o = exp(kPE (l̃_min − 1)/e0)`, kPE = 4, e0 = 0.6: the supplement's curve shifted, as OpenSim
//!   4.6's DeGrooteFregly2016Muscle does, to 0 at l̃_min = 0.2 (never negative in the allowed
//!   range) and rescaled so that f_PE(1 + e0) = 1 exactly.
//! * Force–velocity `f_V(ṽ) = d1·ln(d2 ṽ + d3 + √((d2 ṽ + d3)² + 1)) + d4`, d2 = −8.149,
//!   d3 = −0.374; the supplement's d1 = −0.318, d4 = 0.886 are rounded, and OpenSim re-solves them
//!   so the curve passes exactly through (−1, 0) and (0, 1): the values below.
//!
//! The exponentials and the logarithm are [`super::elementary`]'s, within a few ulps of libm's
//! and vectorisable: [`super::hill::compute_bounds_in_passes`] evaluates them over all muscles
//! at once, with the same bits as these functions.
//!
//! `l̃` is fibre length over optimal fibre length, `ṽ` fibre lengthening speed over
//! (maximum contraction velocity × optimal fibre length); lengthening is positive.

use super::elementary::{exp, ln};

/// Active force–length constants (b1, b2, b3, b4) of the three Gaussian-like terms.
const ACTIVE_FL: [[f64; 4]; 3] = [
    [
        0.8150671134243542,
        1.055033428970575,
        0.162384573599574,
        0.063303448465465,
    ],
    [
        0.433004984392647,
        0.716775413397760,
        -0.029947116970696,
        0.200356847296188,
    ],
    // b33 = ½·√½
    [0.1, 1.0, 0.353553390593274, 0.0],
];

/// Passive force–length exponential shape factor kPE (1).
pub const PASSIVE_SHAPE: f64 = 4.0;
/// Passive fibre strain at one normalized force, e0 (1).
pub const PASSIVE_STRAIN_AT_ONE_NORM_FORCE: f64 = 0.6;
/// Shortest normalized fibre length of the curves' domain (OpenSim `m_minNormFiberLength`) (1).
pub const MIN_NORM_FIBER_LENGTH: f64 = 0.2;
/// Longest normalized fibre length of the curves' domain (OpenSim `m_maxNormFiberLength`) (1).
pub const MAX_NORM_FIBER_LENGTH: f64 = 1.8;

/// Force–velocity constant d1 (1).
const D1: f64 = -0.3211346127989808;
/// Force–velocity constant d2 (1).
const D2: f64 = -8.149;
/// Force–velocity constant d3 (1).
const D3: f64 = -0.374;
/// Force–velocity constant d4 (1).
const D4: f64 = 0.8825327733249912;

/// The exponent −½ (x − b2)² / (b3 + b4 x)² of one Gaussian-like term.
#[inline(always)]
fn gaussian_exponent(x: f64, [_, b2, b3, b4]: [f64; 4]) -> f64 {
    let s = b3 + b4 * x;
    let d = x - b2;
    -0.5 * d * d / (s * s)
}

/// One Gaussian-like term b1·exp(−½ (x − b2)² / (b3 + b4 x)²) and its derivative in x.
fn gaussian_like(x: f64, b: [f64; 4]) -> (f64, f64) {
    let [b1, b2, b3, b4] = b;
    let s = b3 + b4 * x;
    let d = x - b2;
    let y = b1 * exp(gaussian_exponent(x, b));
    // d/dx of the exponent −½ d²/s² is −d/s² + d² b4/s³.
    let dy = y * (-d / (s * s) + d * d * b4 / (s * s * s));
    (y, dy)
}

/// Active force–length multiplier f_L(l̃) (1) at normalized fibre length `l` (1).
pub fn active_force_length(l: f64) -> f64 {
    active_force_length_with_derivative(l).0
}

/// f_L(l̃) (1) and its derivative df_L/dl̃ (1).
pub fn active_force_length_with_derivative(l: f64) -> (f64, f64) {
    ACTIVE_FL.iter().fold((0.0, 0.0), |(y, dy), &b| {
        let (yi, dyi) = gaussian_like(l, b);
        (y + yi, dy + dyi)
    })
}

/// The three exponents of f_L(l̃), for evaluating their exponentials over many muscles at once
/// ([`active_force_length_from_exponentials`]).
#[inline(always)]
pub(crate) fn active_force_length_exponents(l: f64) -> [f64; 3] {
    ACTIVE_FL.map(|b| gaussian_exponent(l, b))
}

/// f_L (1) from the exponentials of [`active_force_length_exponents`]: the same bits as
/// [`active_force_length`].
#[inline(always)]
pub(crate) fn active_force_length_from_exponentials(e: [f64; 3]) -> f64 {
    (0..3).fold(0.0, |y, i| y + ACTIVE_FL[i][0] * e[i])
}

/// Passive force–length multiplier f_PE(l̃) (1) at normalized fibre length `l` (1).
pub fn passive_force_length(l: f64) -> f64 {
    passive_force_length_with_derivative(l).0
}

/// f_PE(l̃) (1) and its derivative df_PE/dl̃ (1).
pub fn passive_force_length_with_derivative(l: f64) -> (f64, f64) {
    let k = PASSIVE_SHAPE / PASSIVE_STRAIN_AT_ONE_NORM_FORCE;
    let (offset, denom) = passive_constants();
    let e = exp(passive_exponent(l));
    ((e - offset) / denom, k * e / denom)
}

/// The curve's offset exp(kPE (l̃_min − 1)/e0) and denominator exp(kPE) − offset, from constants
/// (evaluated by the compiler).
#[inline(always)]
fn passive_constants() -> (f64, f64) {
    let k = PASSIVE_SHAPE / PASSIVE_STRAIN_AT_ONE_NORM_FORCE;
    let offset = (k * (MIN_NORM_FIBER_LENGTH - 1.0)).exp();
    (offset, PASSIVE_SHAPE.exp() - offset)
}

/// The exponent kPE (l̃ − 1)/e0 of f_PE(l̃).
#[inline(always)]
pub(crate) fn passive_exponent(l: f64) -> f64 {
    let k = PASSIVE_SHAPE / PASSIVE_STRAIN_AT_ONE_NORM_FORCE;
    k * (l - 1.0)
}

/// f_PE (1) from the exponential of [`passive_exponent`]: the same bits as
/// [`passive_force_length`].
#[inline(always)]
pub(crate) fn passive_force_length_from_exponential(e: f64) -> f64 {
    let (offset, denom) = passive_constants();
    (e - offset) / denom
}

/// Force–velocity multiplier f_V(ṽ) (1) at normalized fibre velocity `v` (1) (lengthening > 0).
pub fn force_velocity(v: f64) -> f64 {
    force_velocity_with_derivative(v).0
}

/// f_V(ṽ) (1) and its derivative df_V/dṽ (1).
pub fn force_velocity_with_derivative(v: f64) -> (f64, f64) {
    let z = D2 * v + D3;
    let root = (z * z + 1.0).sqrt();
    // ln(z + √(z²+1)) = asinh(z); its derivative is 1/√(z²+1).
    let asinh = asinh_from_log(z, ln(asinh_log_argument(z, root)));
    (D1 * asinh + D4, D1 * D2 / root)
}

/// The argument of the one logarithm of f_V(ṽ), for evaluating the logarithms of many muscles at
/// once ([`force_velocity_from_logarithm`]).
#[inline(always)]
pub(crate) fn force_velocity_log_argument(v: f64) -> f64 {
    let z = D2 * v + D3;
    asinh_log_argument(z, (z * z + 1.0).sqrt())
}

/// f_V(ṽ) (1) from the logarithm of [`force_velocity_log_argument`]: the same bits as
/// [`force_velocity`].
#[inline(always)]
pub(crate) fn force_velocity_from_logarithm(v: f64, log: f64) -> f64 {
    D1 * asinh_from_log(D2 * v + D3, log) + D4
}

/// asinh(z) = sign(z)·ln(|z| + √(z²+1)) given `root` = √(z²+1): one logarithm, where
/// `f64::asinh` costs a `hypot` and a `ln_1p` (three times the instructions). The odd form
/// avoids the cancellation of z + √(z²+1) for z < 0. Near z = 0 the error is ~1e-16 absolute
/// rather than relative, which f_V = d1·asinh + d4 (≈ 0.88 there) does not see. This is the
/// logarithm's argument; [`asinh_from_log`] finishes.
#[inline(always)]
fn asinh_log_argument(z: f64, root: f64) -> f64 {
    let a = z.abs();
    // z² overflows beyond 1e154: asinh |z| = ln 2|z| to double precision there.
    if a > 1e150 { a } else { a + root }
}

/// asinh(z) from the logarithm of [`asinh_log_argument`].
#[inline(always)]
fn asinh_from_log(z: f64, log: f64) -> f64 {
    let big = z.abs() > 1e150;
    (if big {
        log + std::f64::consts::LN_2
    } else {
        log
    })
    .copysign(z)
}

/// Normalized fibre velocity ṽ (1) at which f_V(ṽ) = `f` (1): the inverse of [`force_velocity`].
pub fn force_velocity_inverse(f: f64) -> f64 {
    (((f - D4) / D1).sinh() - D3) / D2
}
