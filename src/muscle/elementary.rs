//! exp and ln for the Hill curves, written without branches or library calls so that a loop of
//! them over all muscles compiles to SIMD code (two lanes with the baseline x86-64 SSE2, more
//! where the target has them), where each `f64::exp`/`f64::ln` is a call into libm that the
//! compiler cannot vectorise.
//!
//! Both follow the textbook reductions (Muller, "Elementary Functions: Algorithms and
//! Implementation", 3rd ed., 2016, ch. 11; the two-constant ln 2 of Cody & Waite, "Software
//! Manual for the Elementary Functions", 1980): exp by `x = k·ln 2 + r`, |r| ≤ ½ ln 2, and the
//! Taylor polynomial of degree 13 (truncation below 5e-18 relative); ln by `y = 2^e·m`,
//! m ∈ [√½, √2), and `ln m = 2·atanh(s)`, s = (m − 1)/(m + 1), |s| ≤ 0.172, as the odd series to
//! s²¹ (truncation below 2e-17), arranged as fdlibm's `log` arranges it. Both are within a few units in the last place of the correctly
//! rounded value (the tests bound them against libm), not bit-identical to libm.
//!
//! Domain: exp saturates to 0 below −708 (true values there are below 3.4e-308) and to +∞ above
//! 709 (within a factor 2.2 of overflow); ln takes positive normal numbers (the curves' arguments
//! are at least 1) and returns NaN for NaN. NaN passes through exp.

use std::f64::consts::{LOG2_E, SQRT_2};

/// 1.5·2⁵²: adding it rounds a double of magnitude below 2⁵¹ to an integer held in the low
/// bits of the sum's significand.
const ROUND_SHIFT: f64 = 6_755_399_441_055_744.0;
/// ln 2 split so that k·LN2_HI is exact for |k| < 2²¹ (its low 21 bits are zero) (fdlibm's
/// constants).
const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
/// ln 2 − LN2_HI.
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// Largest argument exp evaluates; above it the result is +∞.
const EXP_MAX: f64 = 709.0;
/// Smallest argument exp evaluates; below it the result is 0.
const EXP_MIN: f64 = -708.0;

/// 1/n! for n = 2 … 13, highest first (Horner order).
const EXP_TAYLOR: [f64; 12] = [
    1.0 / 6_227_020_800.0,
    1.0 / 479_001_600.0,
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    0.5,
];

/// e^x (1) of a dimensionless `x`.
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    let mut lanes = [x];
    exp_lanes(&mut lanes);
    lanes[0]
}

/// e^x of every lane of `x`, in place: [`exp`]'s operations on each lane, so the same bits.
///
/// The Horner steps go step by step across the lanes, not lane by lane: each lane's polynomial
/// is a chain of 26 dependent multiply–adds, and with the lanes' chains side by side (four
/// pairs of SSE2 lanes for eight lanes) the processor works on several at once, where a loop
/// of whole exponentials waits on one chain at a time.
#[inline(always)]
pub fn exp_lanes<const N: usize>(x: &mut [f64; N]) {
    let mut shifted = [0.0; N];
    let mut r = [0.0; N];
    for j in 0..N {
        // NaN stays NaN through the clamp (and then through the polynomial).
        let xc = x[j].clamp(EXP_MIN, EXP_MAX);
        shifted[j] = xc * LOG2_E + ROUND_SHIFT;
        let k = shifted[j] - ROUND_SHIFT;
        r[j] = (xc - k * LN2_HI) - k * LN2_LO;
    }
    let mut p = [EXP_TAYLOR[0]; N];
    for &c in &EXP_TAYLOR[1..] {
        for j in 0..N {
            p[j] = p[j] * r[j] + c;
        }
    }
    for j in 0..N {
        p[j] = p[j] * r[j] + 1.0;
    }
    for j in 0..N {
        p[j] = p[j] * r[j] + 1.0;
    }
    for j in 0..N {
        // 2^k from k's bits in the shifted sum: k + 1023 is in [1, 2046] for the clamped range.
        let biased = shifted[j]
            .to_bits()
            .wrapping_sub(ROUND_SHIFT.to_bits())
            .wrapping_add(1023);
        let y = p[j] * f64::from_bits(biased << 52);
        // Two selects, not an if–else chain: the chain leaves branches that keep the lanes from
        // being vectorised.
        let y = if x[j] > EXP_MAX { f64::INFINITY } else { y };
        x[j] = if x[j] < EXP_MIN { 0.0 } else { y };
    }
}

/// 2/(2n + 1) for n = 10 … 1, highest first (Horner order): ln m = 2s + s·Σ 2/(2n+1)·s²ⁿ.
const LN_SERIES: [f64; 10] = [
    2.0 / 21.0,
    2.0 / 19.0,
    2.0 / 17.0,
    2.0 / 15.0,
    2.0 / 13.0,
    2.0 / 11.0,
    2.0 / 9.0,
    2.0 / 7.0,
    2.0 / 5.0,
    2.0 / 3.0,
];

/// 2⁵²: or-ing an integer below 2⁵² into its significand and subtracting it converts the
/// integer to a double without an integer-to-float instruction (which SSE2 lacks for 64 bits).
const TWO_52: f64 = 4_503_599_627_370_496.0;

/// ln y (1) of a positive normal `y`.
#[inline(always)]
pub fn ln(y: f64) -> f64 {
    let mut lanes = [y];
    ln_lanes(&mut lanes);
    lanes[0]
}

/// ln y of every lane of `y`, in place: [`ln`]'s operations on each lane, so the same bits;
/// the series goes step by step across the lanes, as in [`exp_lanes`].
#[inline(always)]
pub fn ln_lanes<const N: usize>(y: &mut [f64; N]) {
    let mut e = [0.0; N];
    let mut f = [0.0; N];
    let mut s = [0.0; N];
    let mut z = [0.0; N];
    for j in 0..N {
        let bits = y[j].to_bits();
        // Significand scaled into [1, 2), and the biased exponent as a double.
        let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
        let biased = f64::from_bits(TWO_52.to_bits() | (bits >> 52)) - TWO_52;
        let high = m > SQRT_2;
        let m = if high { 0.5 * m } else { m };
        e[j] = biased - 1023.0 + if high { 1.0 } else { 0.0 };
        // ln(1 + f) = f − (f²/2 − s·(f²/2 + R)), R = 2s²/3 + 2s⁴/5 + … (= ln(1+f) − 2s, with
        // 2s = f − s·f): f is exact and the rest a small correction, which keeps the error near
        // an ulp where s·(2 + R) would round three times in its leading term.
        f[j] = m - 1.0;
        s[j] = f[j] / (2.0 + f[j]);
        z[j] = s[j] * s[j];
    }
    let mut p = [LN_SERIES[0]; N];
    for &c in &LN_SERIES[1..] {
        for j in 0..N {
            p[j] = p[j] * z[j] + c;
        }
    }
    for j in 0..N {
        let r_series = z[j] * p[j];
        let half_f2 = 0.5 * f[j] * f[j];
        let r = e[j] * LN2_HI - ((half_f2 - (s[j] * (half_f2 + r_series) + e[j] * LN2_LO)) - f[j]);
        y[j] = if y[j].is_nan() { y[j] } else { r };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::LN_2;

    /// Units in the last place between `a` and `b`.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    fn samples(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        (0..n).map(move |_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (hi - lo) * ((seed >> 11) as f64 / (1u64 << 53) as f64)
        })
    }

    #[test]
    fn split_ln2_is_ln2() {
        assert_eq!(LN2_HI + LN2_LO, LN_2);
        assert_eq!(LN2_HI.to_bits() & 0x1f_ffff, 0);
    }

    #[test]
    fn exp_is_within_two_ulps_of_libm() {
        let mut worst = 0;
        for x in samples(-30.0, 30.0, 200_000).chain(samples(-708.0, 709.0, 100_000)) {
            worst = worst.max(ulps(exp(x), x.exp()));
        }
        assert!(worst <= 2, "{worst} ulps");
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5 * LN_2,
            -0.5 * LN_2,
            1e-300,
            -1e-300,
        ] {
            assert!(ulps(exp(x), x.exp()) <= 1, "exp({x})");
        }
    }

    #[test]
    fn exp_saturates_outside_its_range_and_keeps_nan() {
        assert_eq!(exp(-708.5), 0.0);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp(709.5), f64::INFINITY);
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert!(exp(f64::NAN).is_nan());
        assert!(ulps(exp(EXP_MIN), EXP_MIN.exp()) <= 2);
        assert!(ulps(exp(EXP_MAX), EXP_MAX.exp()) <= 2);
    }

    #[test]
    fn ln_is_within_two_ulps_of_libm() {
        let mut worst = 0;
        let ranges = samples(1.0, 4.0, 200_000)
            .chain(samples(0.5, 2.0, 100_000))
            .chain(samples(1.0, 1e12, 100_000))
            .chain(samples(1e-300, 1e-290, 10_000));
        for y in ranges {
            worst = worst.max(ulps(ln(y), y.ln()));
        }
        assert!(worst <= 2, "{worst} ulps");
        assert_eq!(ln(1.0), 0.0);
        assert!(ulps(ln(2.0), LN_2) <= 1);
        assert!(ulps(ln(f64::MAX), f64::MAX.ln()) <= 1);
        assert!(ln(f64::NAN).is_nan());
    }
}
