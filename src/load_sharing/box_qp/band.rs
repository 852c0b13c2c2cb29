//! Arithmetic over one muscle's band of rows (the rows outside which its column of R is exactly
//! zero, [`super::kernels::nonzero_bands`]) with the band's length L known at compile time, for
//! the 24-row kernels. With the 24 rotations independent a muscle's band is the cervical levels
//! it crosses, three rotations each, so L is a multiple of 3; [`by_band_length`] picks the
//! function for that L, and any other length takes the caller's loops with run-time bounds. The
//! short loops then unroll completely: at run-time lengths of 3 to 18 their set-up and
//! remainder code cost more than their arithmetic. Each function does the operations of the
//! run-time loop it stands for, in the same order, so the results are the same bits.

/// Evaluates `$fixed` with the constant `$l` = `$len` when that is a multiple of 3 up to 24,
/// else `$dynamic`.
macro_rules! by_band_length {
    ($len:expr, $l:ident => $fixed:expr, _ => $dynamic:expr) => {
        match $len {
            3 => {
                const $l: usize = 3;
                $fixed
            }
            6 => {
                const $l: usize = 6;
                $fixed
            }
            9 => {
                const $l: usize = 9;
                $fixed
            }
            12 => {
                const $l: usize = 12;
                $fixed
            }
            15 => {
                const $l: usize = 15;
                $fixed
            }
            18 => {
                const $l: usize = 18;
                $fixed
            }
            21 => {
                const $l: usize = 21;
                $fixed
            }
            24 => {
                const $l: usize = 24;
                $fixed
            }
            _ => $dynamic,
        }
    };
}
pub(super) use by_band_length;

/// The first L entries of `x`, as an array.
#[inline(always)]
fn head<const L: usize>(x: &[f64]) -> &[f64; L] {
    x[..L].try_into().expect("the band lies inside the column")
}

/// Σⱼ cⱼ·xⱼ over the first L entries, from −0 in order: `Iterator::sum` of the products, as
/// `super::dot` computes it.
#[inline(always)]
pub(super) fn dot<const L: usize>(c: &[f64], x: &[f64]) -> f64 {
    let (c, x) = (head::<L>(c), head::<L>(x));
    let mut s = -0.0;
    for j in 0..L {
        s += c[j] * x[j];
    }
    s
}

/// accⱼ −= cⱼ·f over the first L entries.
#[inline(always)]
pub(super) fn sub_scaled<const L: usize>(acc: &mut [f64], c: &[f64], f: f64) {
    let c = head::<L>(c);
    let acc: &mut [f64; L] = (&mut acc[..L]).try_into().expect("the band lies inside");
    for j in 0..L {
        acc[j] -= c[j] * f;
    }
}

/// accⱼ += cⱼ·f over the first L entries.
#[inline(always)]
pub(super) fn add_scaled<const L: usize>(acc: &mut [f64], c: &[f64], f: f64) {
    let c = head::<L>(c);
    let acc: &mut [f64; L] = (&mut acc[..L]).try_into().expect("the band lies inside");
    for j in 0..L {
        acc[j] += c[j] * f;
    }
}

/// One free muscle's term of the Newton matrix over its band a0..a0 + L: column k, rows j ≥ k
/// of `m` (column-major, lower triangle) receive (c_k·inv_w)·c_j.
#[inline(always)]
pub(super) fn rank_one<const N: usize, const L: usize>(
    m: &mut [[f64; N]; N],
    col: &[f64; N],
    a0: usize,
    inv_w: f64,
) {
    let c = head::<L>(&col[a0..]);
    for (k, column) in m[a0..a0 + L].iter_mut().enumerate() {
        let a = c[k] * inv_w;
        let rows: &mut [f64; L] = (&mut column[a0..a0 + L]).try_into().expect("inside");
        for j in k..L {
            rows[j] += a * c[j];
        }
    }
}
