//! In-place Cholesky factorization and solve of a small dense symmetric positive-definite
//! matrix stored column-major in a slice, for the load-sharing Newton systems (n ≤ a few dozen),
//! without allocation.

/// Factors the n×n SPD matrix `a` (column-major; only the lower triangle is read) into L·Lᵀ,
/// writing L into the lower triangle. Returns false if a pivot is not positive and finite.
///
/// Each entry receives its subtractions `l_ik·l_jk` in the order k = 0, 1, … and its division
/// last, as the textbook row-by-row (left-looking) order gives them: the same L to the bit
/// whichever of the two forms below runs.
pub(crate) fn cholesky_in_place(a: &mut [f64], n: usize) -> bool {
    by_size!(n, factor_fixed, factor_dynamic, (a, n))
}

/// Solves L·Lᵀ x = b in place (`b` becomes x), with L from [`cholesky_in_place`].
pub(crate) fn cholesky_solve_in_place(l: &[f64], n: usize, b: &mut [f64]) {
    by_size!(n, solve_fixed, solve_dynamic, (l, n, b))
}

/// Calls `$f::<N>` for N = n when 1 ≤ n ≤ 12 (the sizes the load-sharing kernels unroll) or
/// n = 24 (the neck's rotations all independent: fixed loop bounds save a quarter of the
/// factorization's instructions there), else `$dynamic`.
macro_rules! by_size {
    ($n:expr, $f:ident, $dynamic:ident, ($($arg:expr),*)) => {
        match $n {
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            24 => $f::<24>($($arg),*),
            _ => $dynamic($($arg),*),
        }
    };
}
use by_size;

/// The factorization for a size known at compile time: left-looking, column by column, the
/// sums of up to eight rows side by side (vector lanes sharing each load of `l_jk`). The
/// right-looking form of [`factor_dynamic`] took twice the instructions at N = 24: each of its
/// N²/2 column updates is a short loop of its own, with the compiler's alias and remainder
/// checks around it.
fn factor_fixed<const N: usize>(a: &mut [f64], _n: usize) -> bool {
    let (cols, _) = a.as_chunks_mut::<N>();
    let cols: &mut [[f64; N]; N] = (&mut cols[..N]).try_into().expect("N columns");
    for j in 0..N {
        let (done, rest) = cols.split_at_mut(j);
        let target = &mut rest[0];
        let mut d = target[j];
        for c in done.iter() {
            d -= c[j] * c[j];
        }
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let d = d.sqrt();
        target[j] = d;
        let mut i = j + 1;
        while i + 8 <= N {
            rows_below::<N, 8>(done, j, i, d, target);
            i += 8;
        }
        if i + 4 <= N {
            rows_below::<N, 4>(done, j, i, d, target);
            i += 4;
        }
        if i + 2 <= N {
            rows_below::<N, 2>(done, j, i, d, target);
            i += 2;
        }
        if i < N {
            rows_below::<N, 1>(done, j, i, d, target);
        }
    }
    true
}

/// Rows i..i + B of column j of L: `(a_ij − Σ_k l_ik·l_jk) / d` over the finished columns
/// `done`, the B sums side by side (vector lanes), each in the order k = 0, 1, …
#[inline(always)]
fn rows_below<const N: usize, const B: usize>(
    done: &[[f64; N]],
    j: usize,
    i: usize,
    d: f64,
    target: &mut [f64; N],
) {
    let mut s: [f64; B] = target[i..i + B].try_into().expect("B rows");
    for c in done {
        let l_jk = c[j];
        let rows: &[f64; B] = c[i..i + B].try_into().expect("B rows");
        for (s, &l_ik) in s.iter_mut().zip(rows) {
            *s -= l_ik * l_jk;
        }
    }
    for (t, s) in target[i..i + B].iter_mut().zip(s) {
        *t = s / d;
    }
}

/// [`cholesky_solve_in_place`] for a size known at compile time, as [`solve_dynamic`] computes it.
fn solve_fixed<const N: usize>(l: &[f64], _n: usize, b: &mut [f64]) {
    let (cols, _) = l.as_chunks::<N>();
    let cols: &[[f64; N]; N] = cols[..N].try_into().expect("N columns");
    let x: &mut [f64; N] = b.try_into().expect("N entries");
    if N > 12 && N.is_multiple_of(FORWARD_BLOCK) {
        for i0 in (0..N).step_by(FORWARD_BLOCK) {
            forward_block(cols, x, i0);
        }
    } else {
        for k in 0..N {
            x[k] /= cols[k][k];
            let y_k = x[k];
            for i in k + 1..N {
                x[i] -= cols[k][i] * y_k;
            }
        }
    }
    for i in (0..N).rev() {
        let mut s = x[i];
        for k in i + 1..N {
            s -= cols[i][k] * x[k];
        }
        x[i] = s / cols[i][i];
    }
}

/// Rows of the forward solve taken together by [`forward_block`].
const FORWARD_BLOCK: usize = 8;

/// Rows i0..i0 + [`FORWARD_BLOCK`] of L y = b (y over b in `x`, rows above i0 done): the finished
/// rows' terms side by side (vector lanes), then the block's own triangle in order, so each
/// y_i still receives its subtractions `l_ik·y_k` in the order k = 0, 1, … and its division
/// last. At N = 24 the row-by-row loops' short inner loops cost twice the instructions.
#[inline(always)]
fn forward_block<const N: usize>(cols: &[[f64; N]; N], x: &mut [f64; N], i0: usize) {
    const B: usize = FORWARD_BLOCK;
    let mut s: [f64; B] = x[i0..i0 + B].try_into().expect("B rows");
    for (col, &y_k) in cols[..i0].iter().zip(x.iter()) {
        let rows: &[f64; B] = col[i0..i0 + B].try_into().expect("B rows");
        for (s, &l_ik) in s.iter_mut().zip(rows) {
            *s -= l_ik * y_k;
        }
    }
    for t in 0..B {
        let y = s[t] / cols[i0 + t][i0 + t];
        x[i0 + t] = y;
        for u in t + 1..B {
            s[u] -= cols[i0 + t][i0 + u] * y;
        }
    }
}

/// Right-looking: once column k of L is known it is subtracted from the trailing columns, so
/// every inner loop runs down a contiguous column.
fn factor_dynamic(a: &mut [f64], n: usize) -> bool {
    for k in 0..n {
        let (done, rest) = a.split_at_mut((k + 1) * n);
        let col = &mut done[k * n..];
        let d = col[k];
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        let d = d.sqrt();
        col[k] = d;
        for l in &mut col[k + 1..] {
            *l /= d;
        }
        let col = &col[..];
        for (j, target) in rest.chunks_exact_mut(n).enumerate() {
            let j = k + 1 + j;
            let l_jk = col[j];
            for (t, &l_ik) in target[j..].iter_mut().zip(&col[j..]) {
                *t -= l_ik * l_jk;
            }
        }
    }
    true
}

fn solve_dynamic(l: &[f64], n: usize, b: &mut [f64]) {
    // Forward, L y = b, by columns of L (contiguous): y_i receives its subtractions l_ik·y_k in
    // the order k = 0, 1, … and its division last, as the row-by-row sum gives them.
    for (k, col) in l.chunks_exact(n).enumerate().take(n) {
        b[k] /= col[k];
        let y_k = b[k];
        for (bi, &l_ik) in b[k + 1..].iter_mut().zip(&col[k + 1..]) {
            *bi -= l_ik * y_k;
        }
    }
    // Backward, Lᵀ x = y: row i of Lᵀ is column i of L below the diagonal, contiguous.
    for i in (0..n).rev() {
        let col = &l[i * n..(i + 1) * n];
        let mut s = b[i];
        for (&l_ki, &x_k) in col[i + 1..].iter().zip(&b[i + 1..]) {
            s -= l_ki * x_k;
        }
        b[i] = s / col[i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    #[test]
    fn solves_a_random_spd_system_like_nalgebra() {
        let n = 7;
        let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
        let a = &b * b.transpose() + DMatrix::identity(n, n);
        let rhs = DVector::from_fn(n, |i, _| i as f64 - 2.0);
        let expected = a.clone().cholesky().unwrap().solve(&rhs);
        let mut buf = a.as_slice().to_vec();
        assert!(cholesky_in_place(&mut buf, n));
        let mut x = rhs.as_slice().to_vec();
        cholesky_solve_in_place(&buf, n, &mut x);
        for i in 0..n {
            assert!((x[i] - expected[i]).abs() < 1e-10 * (1.0 + expected[i].abs()));
        }
    }

    /// The textbook row-by-row (left-looking) factorization and solve, the order the faster
    /// forms must reproduce.
    fn textbook(a: &mut [f64], n: usize, b: &mut [f64]) {
        for j in 0..n {
            let mut d = a[j + j * n];
            for k in 0..j {
                d -= a[j + k * n] * a[j + k * n];
            }
            let d = d.sqrt();
            a[j + j * n] = d;
            for i in (j + 1)..n {
                let mut s = a[i + j * n];
                for k in 0..j {
                    s -= a[i + k * n] * a[j + k * n];
                }
                a[i + j * n] = s / d;
            }
        }
        for i in 0..n {
            let mut s = b[i];
            for k in 0..i {
                s -= a[i + k * n] * b[k];
            }
            b[i] = s / a[i + i * n];
        }
        for i in (0..n).rev() {
            let mut s = b[i];
            for k in (i + 1)..n {
                s -= a[k + i * n] * b[k];
            }
            b[i] = s / a[i + i * n];
        }
    }

    #[test]
    fn unrolled_and_run_time_sizes_reproduce_the_textbook_order_bit_for_bit() {
        for n in [1, 2, 6, 12, 13, 24] {
            let b = DMatrix::from_fn(n, n, |i, j| (((i * 7 + j * 3) % 11) as f64 - 5.0) / 3.0);
            let a = &b * b.transpose() + DMatrix::identity(n, n) * 1e-3;
            let rhs: Vec<f64> = (0..n).map(|i| (i as f64 - 2.0) / 7.0).collect();
            let (mut l_ref, mut x_ref) = (a.as_slice().to_vec(), rhs.clone());
            textbook(&mut l_ref, n, &mut x_ref);
            let (mut l, mut x) = (a.as_slice().to_vec(), rhs.clone());
            assert!(cholesky_in_place(&mut l, n));
            cholesky_solve_in_place(&l, n, &mut x);
            for j in 0..n {
                for i in j..n {
                    assert_eq!(
                        l[i + j * n].to_bits(),
                        l_ref[i + j * n].to_bits(),
                        "n = {n}"
                    );
                }
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&x), bits(&x_ref), "n = {n}");
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let mut a = vec![1.0, 2.0, 2.0, 1.0];
        assert!(!cholesky_in_place(&mut a, 2));
    }
}
