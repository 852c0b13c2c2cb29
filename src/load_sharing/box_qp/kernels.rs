//! The two inner loops of the box-QP solvers, over the muscles: evaluating the dual at λ, and
//! forming the Newton matrix M. They are written once generic in the number of coordinates N, so
//! that for the sizes a neck has (up to 12 independent coordinates) the per-muscle work — short
//! dot products and a rank-one update of an N × N triangle — is unrolled by the compiler; other
//! sizes (Zhou's 24 independent rotations) take the same code with a run-time N, over each
//! muscle's band of rows only: a muscle spans a few contiguous cervical levels, so half of R is
//! exactly zero there (888 of 1728 entries for the HYOID neck's 24 rotations), and the Newton
//! matrix costs Σ kᵢ(kᵢ+1)/2 rather than n_muscle·N(N+1)/2 (7.9 k against 21.6 k updates).
//! Skipping exact zeros leaves every sum as it was: adding ±0 changes a nonzero sum not at all and
//! a zero one at most in its sign (a column that is zero throughout, which no neck muscle has).
//! So do the 24-row kernels' torques of fixed forces, which skip a force that is exactly zero
//! (the min–max problem's forces at their lower bound, a third of the neck's muscles).

use super::band::{self, by_band_length};
use super::{Bound, BoxQpData, dot};

/// What the dual evaluation at one λ produces besides F, u and the states.
#[derive(Debug, Clone, Copy)]
pub(super) struct DualValue {
    /// d(λ).
    pub dual: f64,
    /// ‖g‖∞ (N·m).
    pub grad_norm: f64,
}

/// Output slices of the dual evaluation.
pub(super) struct DualOut<'a> {
    pub u: &'a mut [f64],
    pub force: &'a mut [f64],
    pub state: &'a mut [Bound],
    pub grad: &'a mut [f64],
}

/// The largest number of coordinates with kernels unrolled for it.
pub(crate) const UNROLLED_ROWS: usize = 12;

/// Per muscle, the smallest row range `start..end` outside which its column of `r` (n_c rows,
/// column-major) is exactly zero (`0..0` for a zero column). `band` holds the last problem's
/// bands: from one step to the next a muscle's moment arms keep their zero pattern, and
/// checking that a band still fits (nonzero ends, only zeros outside, without a branch per
/// entry) costs less than searching for it.
pub(crate) fn nonzero_bands(r: &[f64], n_c: usize, band: &mut [(u32, u32)]) {
    for (b, col) in band.iter_mut().zip(r.chunks_exact(n_c)) {
        let (start, end) = (b.0 as usize, b.1 as usize);
        let still_tight = start < end
            && end <= n_c
            && col[start] != 0.0
            && col[end - 1] != 0.0
            && all_zero(&col[..start])
            && all_zero(&col[end..]);
        if !still_tight {
            let start = col.iter().position(|&a| a != 0.0).unwrap_or(0);
            let end = col.iter().rposition(|&a| a != 0.0).map_or(start, |e| e + 1);
            // Rows fit u32 (the problem's coordinates).
            *b = (start as u32, end as u32);
        }
    }
}

/// Whether every value is ±0: the bits ORed together, the sign dropped at the end (a
/// reduction without a branch per value, unlike a search that stops at the first nonzero).
fn all_zero(x: &[f64]) -> bool {
    x.iter().fold(0u64, |m, v| m | v.to_bits()) << 1 == 0
}

/// Column `col` of muscle `i` cut to its band, with the band's first row.
#[inline(always)]
fn banded<'a>(d: &BoxQpData, i: usize, col: &'a [f64]) -> (usize, &'a [f64]) {
    let (a, b) = d.band[i];
    (a as usize, &col[a as usize..b as usize])
}

/// Calls `$f::<N>` for N = n_c when 1 ≤ n_c ≤ 12 ([`UNROLLED_ROWS`]), else `$dynamic`.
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
            _ => $dynamic($($arg),*),
        }
    };
}

/// F(λ) = clip(Rᵀλ/w, lo, hi), u = Rᵀλ, the states, g = τ − R F − λ/w_res and d(λ).
pub(super) fn evaluate_dual(d: &BoxQpData, lambda: &[f64], out: DualOut) -> DualValue {
    by_size!(
        d.tau.len(),
        evaluate_fixed,
        evaluate_dynamic,
        (d, lambda, out)
    )
}

/// M = Σ_{state = Free} Rᵢ Rᵢᵀ / wᵢ + I / w_res, lower triangle, column-major (the strict
/// upper triangle is zeroed below 24 rows and left as it was at 24).
pub(super) fn newton_matrix(m: &mut [f64], d: &BoxQpData, state: &[Bound]) {
    match d.tau.len() {
        // The neck's rotations all independent: the banded sums in a local array.
        24 => newton_banded::<24>(m, d, state),
        n => by_size!(n, newton_fixed, newton_dynamic, (m, d, state)),
    }
}

/// The clip of one muscle: force and state from u.
#[inline(always)]
fn clip(u: f64, inv_w: f64, lo: f64, hi: f64) -> (f64, Bound) {
    let x = u * inv_w;
    if x < lo {
        (lo, Bound::Lower)
    } else if x > hi {
        (hi, Bound::Upper)
    } else {
        (x, Bound::Free)
    }
}

/// The reserve terms of d(λ) and g: g ← τ − λ/w_res − (R F), d += λᵀτ − ‖λ‖²/(2 w_res).
#[inline(always)]
fn finish(d: &BoxQpData, lambda: &[f64], rf: &[f64], grad: &mut [f64], mut dual: f64) -> DualValue {
    let mut grad_norm = 0.0f64;
    for (((g, &t), &l), &s) in grad.iter_mut().zip(d.tau).zip(lambda).zip(rf) {
        dual += l * (t - 0.5 * l / d.w_res);
        *g = t - l / d.w_res - s;
        grad_norm = grad_norm.max(g.abs());
    }
    DualValue { dual, grad_norm }
}

fn evaluate_fixed<const N: usize>(d: &BoxQpData, lambda: &[f64], out: DualOut) -> DualValue {
    let (cols, _) = d.r.as_chunks::<N>();
    let lam: &[f64; N] = lambda.try_into().expect("λ has n_coord entries");
    let mut rf = [0.0f64; N];
    let mut dual = 0.0;
    let muscles = cols
        .iter()
        .zip(d.w.iter().zip(d.inv_w))
        .zip(d.lo.iter().zip(d.hi))
        .zip(
            out.u
                .iter_mut()
                .zip(out.force.iter_mut())
                .zip(out.state.iter_mut()),
        );
    for (((col, (&w, &inv)), (&lo, &hi)), ((u_out, f_out), s_out)) in muscles {
        let mut u = 0.0;
        for j in 0..N {
            u += col[j] * lam[j];
        }
        let (f, s) = clip(u, inv, lo, hi);
        *u_out = u;
        *f_out = f;
        *s_out = s;
        dual += f * (0.5 * w * f - u);
        for j in 0..N {
            rf[j] += col[j] * f;
        }
    }
    finish(d, lambda, &rf, out.grad, dual)
}

fn evaluate_dynamic(d: &BoxQpData, lambda: &[f64], out: DualOut) -> DualValue {
    let n_c = d.tau.len();
    // R·F accumulates in `grad`, finished below.
    out.grad.fill(0.0);
    let mut dual = 0.0;
    for (i, col) in d.r.chunks_exact(n_c).enumerate() {
        let (a0, col) = banded(d, i, col);
        let u = dot(col, &lambda[a0..]);
        let (f, s) = clip(u, d.inv_w[i], d.lo[i], d.hi[i]);
        out.u[i] = u;
        out.force[i] = f;
        out.state[i] = s;
        dual += f * (0.5 * d.w[i] * f - u);
        for (g, a) in out.grad[a0..].iter_mut().zip(col) {
            *g += a * f;
        }
    }
    let mut grad_norm = 0.0f64;
    for (j, g) in out.grad.iter_mut().enumerate() {
        let l = lambda[j];
        dual += l * (d.tau[j] - 0.5 * l / d.w_res);
        *g = d.tau[j] - l / d.w_res - *g;
        grad_norm = grad_norm.max(g.abs());
    }
    DualValue { dual, grad_norm }
}

fn newton_fixed<const N: usize>(m: &mut [f64], d: &BoxQpData, state: &[Bound]) {
    let (cols, _) = d.r.as_chunks::<N>();
    let mut acc = [[0.0f64; N]; N];
    for ((col, s), &inv) in cols.iter().zip(state).zip(d.inv_w) {
        if *s != Bound::Free {
            continue;
        }
        for k in 0..N {
            let a = col[k] * inv;
            for j in k..N {
                acc[k][j] += a * col[j];
            }
        }
    }
    for k in 0..N {
        for j in 0..N {
            m[j + k * N] = if j >= k { acc[k][j] } else { 0.0 };
        }
        m[k + k * N] += 1.0 / d.w_res;
    }
}

/// [`newton_dynamic`]'s sums, in the same order (the diagonal from 1/w_res, then the free
/// muscles' bands), straight into `m` as N columns of N: with the column also copied, the
/// compiler knows that the short inner loops' stores cannot touch what they read, and drops its
/// run-time overlap checks around each of them (a third of the instructions at N = 24). Only
/// the lower triangle is written (the rest is never read); a local N×N array zeroed and copied
/// out cost a 4.6 kB memset and 24 copies per matrix.
fn newton_banded<const N: usize>(m: &mut [f64], d: &BoxQpData, state: &[Bound]) {
    let (cols, _) = d.r.as_chunks::<N>();
    let (out, _) = m.as_chunks_mut::<N>();
    // acc[k][j], j ≥ k: column k, row j (column-major).
    let acc: &mut [[f64; N]; N] = (&mut out[..N]).try_into().expect("N columns");
    for (k, column) in acc.iter_mut().enumerate() {
        column[k] = 1.0 / d.w_res;
        column[k + 1..].fill(0.0);
    }
    let muscles = cols.iter().zip(state).zip(d.inv_w).zip(d.band);
    for (((col, s), &inv), &(a0, b0)) in muscles {
        if *s != Bound::Free {
            continue;
        }
        let col: [f64; N] = *col;
        let (a0, b0) = (a0 as usize, b0 as usize);
        by_band_length!(b0 - a0, L => band::rank_one::<N, L>(acc, &col, a0, inv), _ => {
            for k in a0..b0 {
                let a = col[k] * inv;
                for (mj, &cj) in acc[k][k..b0].iter_mut().zip(&col[k..b0]) {
                    *mj += a * cj;
                }
            }
        });
    }
}

fn newton_dynamic(m: &mut [f64], d: &BoxQpData, state: &[Bound]) {
    let n_c = d.tau.len();
    m.fill(0.0);
    for j in 0..n_c {
        m[j * (n_c + 1)] = 1.0 / d.w_res;
    }
    for (i, ((col, s), &inv)) in d.r.chunks_exact(n_c).zip(state).zip(d.inv_w).enumerate() {
        if *s != Bound::Free {
            continue;
        }
        let (a0, col) = banded(d, i, col);
        for (k, &ck) in col.iter().enumerate() {
            let a = ck * inv;
            let row = a0 + k;
            let mk = &mut m[row * n_c + row..row * n_c + a0 + col.len()];
            for (mj, &cj) in mk.iter_mut().zip(&col[k..]) {
                *mj += a * cj;
            }
        }
    }
}

/// The inputs of [`capped_terms`] besides the box QP's answer.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Capped<'a> {
    /// R, n_coord × n_muscle column-major (m).
    pub r: &'a [f64],
    /// R's nonzero band of each muscle, as [`BoxQpData::band`].
    pub band: &'a [(u32, u32)],
    /// ΔFᵢ = F_maxᵢ − F_minᵢ (N).
    pub range: &'a [f64],
    /// The muscles' weights wᵢ = 1/ΔFᵢ² in the objective [1/N²].
    pub w: &'a [f64],
    /// The caps t·ΔFᵢ (N).
    pub hi: &'a [f64],
    /// The marginal cost of effort 1/ε (1).
    pub kappa: f64,
    /// Whether to find the largest effort too (one division per muscle; else 0 is returned).
    pub with_effort: bool,
}

/// Over the capped muscles U of an answer (u = Rᵀλ, states, forces): φ'(t) = κ − Σ_U μᵢ ΔFᵢ
/// (μᵢ = uᵢ − wᵢ·hiᵢ), h₀ = Σ_U wᵢ ΔFᵢ², v = Σ_U Rᵢ ΔFᵢ (into `v`), and the largest effort
/// maxᵢ Fᵢ/ΔFᵢ if [`Capped::with_effort`]. One pass; the sums run in muscle order.
pub(super) fn capped_terms(
    c: &Capped,
    u: &[f64],
    state: &[Bound],
    force: &[f64],
    v: &mut [f64],
) -> (f64, f64, f64) {
    match v.len() {
        24 => capped_banded::<24>(c, u, state, force, v),
        n => by_size!(n, capped_fixed, capped_dynamic, (c, u, state, force, v)),
    }
}

/// [`capped_dynamic`]'s sums, in the same order, with v in a local array (as
/// [`newton_banded`]).
fn capped_banded<const N: usize>(
    c: &Capped,
    u: &[f64],
    state: &[Bound],
    force: &[f64],
    v: &mut [f64],
) -> (f64, f64, f64) {
    let (cols, _) = c.r.as_chunks::<N>();
    let (mut slope, mut curvature, mut effort) = (c.kappa, 0.0, 0.0f64);
    let mut acc = [0.0f64; N];
    let muscles = cols
        .iter()
        .zip(c.band)
        .zip(c.range.iter().zip(c.w.iter().zip(c.hi)))
        .zip(u.iter().zip(state.iter().zip(force)));
    for (((col, &(a0, b0)), (&dr, (&w, &hi))), (&ui, (&s, &f))) in muscles {
        if dr <= 0.0 {
            continue;
        }
        if c.with_effort {
            effort = effort.max(f / dr);
        }
        let mu = ui - w * hi;
        if is_capped(s, f, hi, mu) {
            slope -= mu * dr;
            curvature += w * dr * dr;
            let (a0, b0) = (a0 as usize, b0 as usize);
            by_band_length!(b0 - a0, L => band::add_scaled::<L>(&mut acc[a0..], &col[a0..], dr), _ => {
                for (vj, a) in acc[a0..b0].iter_mut().zip(&col[a0..b0]) {
                    *vj += a * dr;
                }
            });
        }
    }
    v.copy_from_slice(&acc);
    (slope, curvature, effort)
}

/// Whether muscle i counts as capped: at the cap with the gradient pushing up (also when t = 0
/// pins the force at F_min = cap, where the working set calls it fixed at the lower bound).
#[inline(always)]
fn is_capped(state: Bound, force: f64, hi: f64, mu: f64) -> bool {
    state != Bound::Free && force >= hi && mu > 0.0
}

fn capped_fixed<const N: usize>(
    c: &Capped,
    u: &[f64],
    state: &[Bound],
    force: &[f64],
    v: &mut [f64],
) -> (f64, f64, f64) {
    let (cols, _) = c.r.as_chunks::<N>();
    let (mut slope, mut curvature, mut effort) = (c.kappa, 0.0, 0.0f64);
    let mut acc = [0.0f64; N];
    let muscles = cols
        .iter()
        .zip(c.range.iter().zip(c.w.iter().zip(c.hi)))
        .zip(u.iter().zip(state.iter().zip(force)));
    for ((col, (&dr, (&w, &hi))), (&ui, (&s, &f))) in muscles {
        if dr <= 0.0 {
            continue;
        }
        if c.with_effort {
            effort = effort.max(f / dr);
        }
        let mu = ui - w * hi;
        if is_capped(s, f, hi, mu) {
            slope -= mu * dr;
            curvature += w * dr * dr;
            for j in 0..N {
                acc[j] += col[j] * dr;
            }
        }
    }
    v.copy_from_slice(&acc);
    (slope, curvature, effort)
}

fn capped_dynamic(
    c: &Capped,
    u: &[f64],
    state: &[Bound],
    force: &[f64],
    v: &mut [f64],
) -> (f64, f64, f64) {
    let n_c = v.len();
    let (mut slope, mut curvature, mut effort) = (c.kappa, 0.0, 0.0f64);
    v.fill(0.0);
    for (i, col) in c.r.chunks_exact(n_c).enumerate() {
        let dr = c.range[i];
        if dr <= 0.0 {
            continue;
        }
        if c.with_effort {
            effort = effort.max(force[i] / dr);
        }
        let mu = u[i] - c.w[i] * c.hi[i];
        if is_capped(state[i], force[i], c.hi[i], mu) {
            slope -= mu * dr;
            curvature += c.w[i] * dr * dr;
            let (a, b) = c.band[i];
            for (vj, a) in v[a as usize..].iter_mut().zip(&col[a as usize..b as usize]) {
                *vj += a * dr;
            }
        }
    }
    (slope, curvature, effort)
}

/// [`capped_terms`]' h₀ = Σ_U wᵢ ΔFᵢ² and v = Σ_U Rᵢ ΔFᵢ (into `v`) for U the forces that
/// `state` holds at their upper bound (with ΔFᵢ > 0), in muscle order and over each muscle's
/// band: when U is the set [`capped_terms`] finds, the same bits (a skipped term is an exact
/// zero). A function of the working set alone, for the finish from a warm working set.
pub(super) fn upper_terms(c: &Capped, state: &[Bound], v: &mut [f64]) -> f64 {
    by_size!(v.len(), upper_fixed, upper_dynamic, (c, state, v))
}

fn upper_fixed<const N: usize>(c: &Capped, state: &[Bound], v: &mut [f64]) -> f64 {
    let (cols, _) = c.r.as_chunks::<N>();
    let mut curvature = 0.0;
    let mut acc = [0.0f64; N];
    let muscles = cols.iter().zip(state).zip(c.range.iter().zip(c.w));
    for ((col, &s), (&dr, &w)) in muscles {
        if s != Bound::Upper || dr <= 0.0 {
            continue;
        }
        curvature += w * dr * dr;
        for j in 0..N {
            acc[j] += col[j] * dr;
        }
    }
    v.copy_from_slice(&acc);
    curvature
}

fn upper_dynamic(c: &Capped, state: &[Bound], v: &mut [f64]) -> f64 {
    let n_c = v.len();
    let mut curvature = 0.0;
    v.fill(0.0);
    for (i, (col, &s)) in c.r.chunks_exact(n_c).zip(state).enumerate() {
        let dr = c.range[i];
        if s != Bound::Upper || dr <= 0.0 {
            continue;
        }
        curvature += c.w[i] * dr * dr;
        let (a, b) = c.band[i];
        for (vj, a) in v[a as usize..].iter_mut().zip(&col[a as usize..b as usize]) {
            *vj += a * dr;
        }
    }
    curvature
}

/// `out` = τ − Σᵢ Rᵢ·F_minᵢ, subtracting muscle by muscle in order and skipping F_minᵢ = 0: the
/// torque left to the shifted forces F − F_min of the min–max problem (N·m).
pub(crate) fn shifted_torque(r: &[f64], tau: &[f64], f_min: &[f64], out: &mut [f64]) {
    match tau.len() {
        // The same sums over whole columns: at 24 rows the fixed loop bounds take half the
        // instructions (and fewer than over each muscle's band, tried).
        24 => shifted_fixed::<24>(r, tau, f_min, out),
        n => by_size!(n, shifted_fixed, shifted_dynamic, (r, tau, f_min, out)),
    }
}

fn shifted_fixed<const N: usize>(r: &[f64], tau: &[f64], f_min: &[f64], out: &mut [f64]) {
    let (cols, _) = r.as_chunks::<N>();
    let mut acc: [f64; N] = tau.try_into().expect("τ has n_coord entries");
    for (col, &lo) in cols.iter().zip(f_min) {
        if lo != 0.0 {
            for j in 0..N {
                acc[j] -= col[j] * lo;
            }
        }
    }
    out.copy_from_slice(&acc);
}

fn shifted_dynamic(r: &[f64], tau: &[f64], f_min: &[f64], out: &mut [f64]) {
    out.copy_from_slice(tau);
    for (col, &lo) in r.chunks_exact(tau.len()).zip(f_min) {
        if lo != 0.0 {
            for (o, a) in out.iter_mut().zip(col) {
                *o -= a * lo;
            }
        }
    }
}

/// τ' = τ − Σ_fixed Rᵢ Fᵢ, the torque left to the free forces.
pub(super) fn fixed_rhs(d: &BoxQpData, state: &[Bound], force: &[f64], rhs: &mut [f64]) {
    match d.tau.len() {
        24 => fixed_rhs_banded::<24>(d, state, force, rhs),
        n => by_size!(
            n,
            fixed_rhs_fixed,
            fixed_rhs_dynamic,
            (d, state, force, rhs)
        ),
    }
}

/// out = Σ_free Rᵢ (Rᵢᵀλ)/wᵢ, the free forces' torque at λ.
pub(super) fn free_torque(d: &BoxQpData, state: &[Bound], lambda: &[f64], out: &mut [f64]) {
    match d.tau.len() {
        24 => free_torque_banded::<24>(d, state, lambda, out),
        n => by_size!(
            n,
            free_torque_fixed,
            free_torque_dynamic,
            (d, state, lambda, out)
        ),
    }
}

/// u = Rᵀλ; free forces clip(uᵢ/wᵢ); reserves r = τ − R·F. Returns how far the farthest free
/// uᵢ/wᵢ lay outside its box (N).
pub(super) fn answer(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    u: &mut [f64],
    force: &mut [f64],
    reserve: &mut [f64],
) -> f64 {
    match d.tau.len() {
        24 => answer_banded::<24>(d, state, lambda, u, force, reserve),
        n => by_size!(
            n,
            answer_fixed,
            answer_dynamic,
            (d, state, lambda, u, force, reserve)
        ),
    }
}

fn fixed_rhs_fixed<const N: usize>(d: &BoxQpData, state: &[Bound], force: &[f64], rhs: &mut [f64]) {
    let (cols, _) = d.r.as_chunks::<N>();
    let mut acc = [0.0f64; N];
    for ((col, s), &f) in cols.iter().zip(state).zip(force) {
        if *s != Bound::Free {
            for j in 0..N {
                acc[j] += col[j] * f;
            }
        }
    }
    for ((r, &t), a) in rhs.iter_mut().zip(d.tau).zip(acc) {
        *r = t - a;
    }
}

/// [`fixed_rhs_dynamic`]'s sums, in the same order, in a local array (as [`newton_banded`]).
fn fixed_rhs_banded<const N: usize>(
    d: &BoxQpData,
    state: &[Bound],
    force: &[f64],
    rhs: &mut [f64],
) {
    let (cols, _) = d.r.as_chunks::<N>();
    let mut acc: [f64; N] = d.tau.try_into().expect("τ has n_coord entries");
    let muscles = cols.iter().zip(state).zip(force).zip(d.band);
    for (((col, s), &f), &(a0, b0)) in muscles {
        // A force fixed at zero (the min–max problem's lower bounds) subtracts only zeros.
        if *s != Bound::Free && f != 0.0 {
            let (a0, b0) = (a0 as usize, b0 as usize);
            by_band_length!(b0 - a0, L => band::sub_scaled::<L>(&mut acc[a0..], &col[a0..], f), _ => {
                for (r, a) in acc[a0..b0].iter_mut().zip(&col[a0..b0]) {
                    *r -= a * f;
                }
            });
        }
    }
    rhs.copy_from_slice(&acc);
}

fn fixed_rhs_dynamic(d: &BoxQpData, state: &[Bound], force: &[f64], rhs: &mut [f64]) {
    rhs.copy_from_slice(d.tau);
    for (i, ((col, s), &f)) in
        d.r.chunks_exact(d.tau.len())
            .zip(state)
            .zip(force)
            .enumerate()
    {
        if *s != Bound::Free && f != 0.0 {
            let (a0, col) = banded(d, i, col);
            for (r, a) in rhs[a0..].iter_mut().zip(col) {
                *r -= a * f;
            }
        }
    }
}

fn free_torque_fixed<const N: usize>(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    out: &mut [f64],
) {
    let (cols, _) = d.r.as_chunks::<N>();
    let lam: &[f64; N] = lambda.try_into().expect("λ has n_coord entries");
    let mut acc = [0.0f64; N];
    for ((col, s), &inv) in cols.iter().zip(state).zip(d.inv_w) {
        if *s == Bound::Free {
            let mut u = 0.0;
            for j in 0..N {
                u += col[j] * lam[j];
            }
            let f = u * inv;
            for j in 0..N {
                acc[j] += col[j] * f;
            }
        }
    }
    out.copy_from_slice(&acc);
}

/// [`free_torque_dynamic`]'s sums, in the same order, with λ and the torque in local arrays
/// (as [`newton_banded`]).
fn free_torque_banded<const N: usize>(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    out: &mut [f64],
) {
    let (cols, _) = d.r.as_chunks::<N>();
    let lam: [f64; N] = lambda.try_into().expect("λ has n_coord entries");
    let mut acc = [0.0f64; N];
    let muscles = cols.iter().zip(state).zip(d.inv_w).zip(d.band);
    for (((col, s), &inv), &(a0, b0)) in muscles {
        if *s == Bound::Free {
            let (a0, b0) = (a0 as usize, b0 as usize);
            by_band_length!(b0 - a0, L => {
                let f = band::dot::<L>(&col[a0..], &lam[a0..]) * inv;
                band::add_scaled::<L>(&mut acc[a0..], &col[a0..], f);
            }, _ => {
                let col = &col[a0..b0];
                let f = dot(col, &lam[a0..]) * inv;
                for (o, a) in acc[a0..b0].iter_mut().zip(col) {
                    *o += a * f;
                }
            });
        }
    }
    out.copy_from_slice(&acc);
}

fn free_torque_dynamic(d: &BoxQpData, state: &[Bound], lambda: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    let columns = d.r.chunks_exact(d.tau.len()).zip(state).zip(d.inv_w);
    for (i, ((col, s), &inv)) in columns.enumerate() {
        if *s == Bound::Free {
            let (a0, col) = banded(d, i, col);
            let f = dot(col, &lambda[a0..]) * inv;
            for (o, a) in out[a0..].iter_mut().zip(col) {
                *o += a * f;
            }
        }
    }
}

fn answer_fixed<const N: usize>(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    u: &mut [f64],
    force: &mut [f64],
    reserve: &mut [f64],
) -> f64 {
    let (cols, _) = d.r.as_chunks::<N>();
    let lam: &[f64; N] = lambda.try_into().expect("λ has n_coord entries");
    let mut rf = [0.0f64; N];
    let mut outside = 0.0f64;
    let muscles = cols
        .iter()
        .zip(state)
        .zip(d.inv_w.iter().zip(d.lo.iter().zip(d.hi)))
        .zip(u.iter_mut().zip(force.iter_mut()));
    for (((col, s), (&inv, (&lo, &hi))), (u_out, f_out)) in muscles {
        let mut ui = 0.0;
        for j in 0..N {
            ui += col[j] * lam[j];
        }
        *u_out = ui;
        if *s == Bound::Free {
            let x = ui * inv;
            outside = outside.max(lo - x).max(x - hi);
            *f_out = x.clamp(lo, hi);
        }
        let f = *f_out;
        for j in 0..N {
            rf[j] += col[j] * f;
        }
    }
    for ((r, &t), a) in reserve.iter_mut().zip(d.tau).zip(rf) {
        *r = t - a;
    }
    outside
}

/// [`answer_dynamic`]'s sums, in the same order, with λ and the reserves in local arrays (as
/// [`newton_banded`]).
fn answer_banded<const N: usize>(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    u: &mut [f64],
    force: &mut [f64],
    reserve: &mut [f64],
) -> f64 {
    let (cols, _) = d.r.as_chunks::<N>();
    let lam: [f64; N] = lambda.try_into().expect("λ has n_coord entries");
    let mut acc: [f64; N] = d.tau.try_into().expect("τ has n_coord entries");
    let mut outside = 0.0f64;
    for (i, col) in cols.iter().enumerate().take(u.len()) {
        let (a0, b0) = d.band[i];
        let (a0, b0) = (a0 as usize, b0 as usize);
        let ui = by_band_length!(b0 - a0, L => band::dot::<L>(&col[a0..], &lam[a0..]), _ => {
            dot(&col[a0..b0], &lam[a0..])
        });
        u[i] = ui;
        if state[i] == Bound::Free {
            let x = ui * d.inv_w[i];
            outside = outside.max(d.lo[i] - x).max(x - d.hi[i]);
            force[i] = x.clamp(d.lo[i], d.hi[i]);
        }
        let f = force[i];
        if f == 0.0 {
            continue;
        }
        by_band_length!(b0 - a0, L => band::sub_scaled::<L>(&mut acc[a0..], &col[a0..], f), _ => {
            for (r, a) in acc[a0..b0].iter_mut().zip(&col[a0..b0]) {
                *r -= a * f;
            }
        });
    }
    reserve.copy_from_slice(&acc);
    outside
}

fn answer_dynamic(
    d: &BoxQpData,
    state: &[Bound],
    lambda: &[f64],
    u: &mut [f64],
    force: &mut [f64],
    reserve: &mut [f64],
) -> f64 {
    reserve.copy_from_slice(d.tau);
    let mut outside = 0.0f64;
    for (i, col) in d.r.chunks_exact(d.tau.len()).enumerate() {
        let (a0, col) = banded(d, i, col);
        let ui = dot(col, &lambda[a0..]);
        u[i] = ui;
        if state[i] == Bound::Free {
            let x = ui * d.inv_w[i];
            outside = outside.max(d.lo[i] - x).max(x - d.hi[i]);
            force[i] = x.clamp(d.lo[i], d.hi[i]);
        }
        let f = force[i];
        if f != 0.0 {
            for (r, a) in reserve[a0..].iter_mut().zip(col) {
                *r -= a * f;
            }
        }
    }
    outside
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 24-row problem whose columns are zero outside random bands, as the neck's are.
    struct Banded {
        r: Vec<f64>,
        tau: Vec<f64>,
        w: Vec<f64>,
        inv_w: Vec<f64>,
        lo: Vec<f64>,
        hi: Vec<f64>,
        lambda: Vec<f64>,
    }

    const N_C: usize = 24;
    const N_M: usize = 40;

    fn banded_problem() -> Banded {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut r = vec![0.0; N_C * N_M];
        for (i, col) in r.chunks_exact_mut(N_C).enumerate() {
            let (a, b) = if i % 2 == 0 {
                // Whole levels of three rotations, as the neck's muscles span (the band
                // lengths with loops of fixed length).
                let a = 3 * (next() * 8.0) as usize;
                (a, a + 3 * (1 + (next() * ((N_C - a) / 3) as f64) as usize))
            } else {
                let a = (next() * N_C as f64) as usize;
                (a, a + 1 + (next() * (N_C - a) as f64) as usize)
            };
            for x in &mut col[a..b.min(N_C)] {
                *x = 0.05 * (next() - 0.5);
            }
        }
        let w: Vec<f64> = (0..N_M).map(|_| 1e-4 * (0.5 + next())).collect();
        // Every fourth lower bound zero, as the min–max problem's shifted bounds all are.
        let lo: Vec<f64> = (0..N_M)
            .map(|i| {
                let x = 10.0 * next();
                if i % 4 == 0 { 0.0 } else { x }
            })
            .collect();
        Banded {
            r,
            tau: (0..N_C).map(|_| 20.0 * (next() - 0.5)).collect(),
            inv_w: w.iter().map(|w| 1.0 / w).collect(),
            w,
            hi: lo.iter().map(|l| l + 200.0 * next()).collect(),
            lo,
            lambda: (0..N_C).map(|_| 0.2 * (next() - 0.5)).collect(),
        }
    }

    fn data<'a>(p: &'a Banded, band: &'a [(u32, u32)]) -> BoxQpData<'a> {
        BoxQpData {
            r: &p.r,
            band,
            tau: &p.tau,
            w: &p.w,
            inv_w: &p.inv_w,
            lo: &p.lo,
            hi: &p.hi,
            w_res: 1e6,
        }
    }

    /// The lower triangle of an N_C × N_C column-major matrix, column by column.
    fn lower(m: &[f64]) -> Vec<f64> {
        m.chunks_exact(N_C)
            .enumerate()
            .flat_map(|(k, column)| column[k..].to_vec())
            .collect()
    }

    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    #[test]
    fn bands_bound_the_nonzeros() {
        let mut p = banded_problem();
        let check = |r: &[f64], band: &[(u32, u32)]| {
            for (col, &(a, b)) in r.chunks_exact(N_C).zip(band) {
                let (a, b) = (a as usize, b as usize);
                assert!(col[..a].iter().chain(&col[b..]).all(|&x| x == 0.0));
                assert!(col[a] != 0.0 && col[b - 1] != 0.0);
            }
        };
        let mut band = vec![(0, 0); N_M];
        nonzero_bands(&p.r, N_C, &mut band);
        check(&p.r, &band);
        // The next problem: the same pattern but for a column grown at its start, one shrunk
        // at its end, one with a new nonzero outside (a zero at either end of a band is a -0.0),
        // and a stale band that ran past the rows.
        let old = band.clone();
        let grown = (0..N_M)
            .find(|&i| old[i].0 > 0)
            .expect("a band below row 0");
        p.r[grown * N_C + old[grown].0 as usize - 1] = 0.01;
        let shrunk = (0..N_M)
            .find(|&i| i != grown && old[i].1 - old[i].0 >= 2)
            .expect("a band of two rows");
        p.r[shrunk * N_C + old[shrunk].1 as usize - 1] = -0.0;
        let outside = (0..N_M)
            .find(|&i| i != grown && i != shrunk && old[i].1 + 1 < N_C as u32)
            .expect("a band ending two rows early");
        p.r[outside * N_C + N_C - 1] = -0.02;
        let stale = (0..N_M)
            .find(|&i| ![grown, shrunk, outside].contains(&i))
            .expect("a fourth muscle");
        band[stale] = (0, N_C as u32 + 3);
        nonzero_bands(&p.r, N_C, &mut band);
        check(&p.r, &band);
        let mut fresh = vec![(0, 0); N_M];
        nonzero_bands(&p.r, N_C, &mut fresh);
        assert_eq!(band, fresh);
        for i in [grown, shrunk, outside] {
            assert_ne!(band[i], old[i], "muscle {i}");
        }
    }

    /// At 24 rows the shifted torque takes the fixed-size loops: the same bits as the
    /// run-time-size ones.
    #[test]
    fn shifted_torque_at_24_rows_matches_the_run_time_size_loops() {
        let p = banded_problem();
        let f_min: Vec<f64> =
            p.lo.iter()
                .enumerate()
                .map(|(i, &l)| if i % 5 == 0 { 0.0 } else { l })
                .collect();
        let (mut fixed, mut dynamic) = (vec![0.0; N_C], vec![0.0; N_C]);
        shifted_torque(&p.r, &p.tau, &f_min, &mut fixed);
        shifted_dynamic(&p.r, &p.tau, &f_min, &mut dynamic);
        assert_eq!(bits(&fixed), bits(&dynamic));
    }

    /// The working set's upper-bound terms are the capped terms' v and h₀ to the bit when the
    /// capped muscles are exactly those the working set holds at the upper bound, at 24 rows
    /// (run-time size, banded) and at 6 (unrolled).
    #[test]
    fn upper_terms_match_the_capped_terms_on_the_same_set() {
        let p = banded_problem();
        for n in [N_C, 6] {
            // The first n rows of every column (a column zero there is fine: it adds zeros).
            let r: Vec<f64> =
                p.r.chunks_exact(N_C)
                    .flat_map(|c| c[..n].to_vec())
                    .collect();
            let mut band = vec![(0, n as u32); N_M];
            if n > UNROLLED_ROWS {
                nonzero_bands(&r, n, &mut band);
            }
            let range: Vec<f64> = p.hi.iter().zip(&p.lo).map(|(h, l)| h - l).collect();
            let c = Capped {
                r: &r,
                band: &band,
                range: &range,
                w: &p.w,
                hi: &p.hi,
                kappa: 1e3,
                with_effort: false,
            };
            // Every third muscle at its cap with the gradient pushing up (u > w·hi), the
            // others free or at the lower bound.
            let state: Vec<Bound> = (0..N_M)
                .map(|i| match i % 3 {
                    0 => Bound::Upper,
                    1 => Bound::Free,
                    _ => Bound::Lower,
                })
                .collect();
            let force: Vec<f64> = (0..N_M)
                .map(|i| {
                    if state[i] == Bound::Upper {
                        p.hi[i]
                    } else {
                        p.lo[i]
                    }
                })
                .collect();
            let u: Vec<f64> = (0..N_M).map(|i| 2.0 * p.w[i] * p.hi[i] + 1.0).collect();
            let (mut v_capped, mut v_upper) = (vec![0.0; n], vec![0.0; n]);
            let (_, h0_capped, _) = capped_terms(&c, &u, &state, &force, &mut v_capped);
            let h0_upper = upper_terms(&c, &state, &mut v_upper);
            assert!(h0_capped > 0.0 && v_capped.iter().any(|&x| x != 0.0));
            assert_eq!(h0_upper.to_bits(), h0_capped.to_bits(), "n = {n}");
            assert_eq!(bits(&v_upper), bits(&v_capped), "n = {n}");
        }
    }

    /// Every run-time-size kernel gives the same bits over the bands as over whole columns.
    #[test]
    fn banded_kernels_match_whole_columns_bit_for_bit() {
        let p = banded_problem();
        let full = vec![(0, N_C as u32); N_M];
        let mut band = vec![(0, 0); N_M];
        nonzero_bands(&p.r, N_C, &mut band);
        let run = |band: &[(u32, u32)]| {
            let d = data(&p, band);
            let (mut u, mut force, mut grad) = (vec![0.0; N_M], vec![0.0; N_M], vec![0.0; N_C]);
            let mut state = vec![Bound::Free; N_M];
            let out = DualOut {
                u: &mut u,
                force: &mut force,
                state: &mut state,
                grad: &mut grad,
            };
            let v = evaluate_dual(&d, &p.lambda, out);
            let mut m = vec![0.0; N_C * N_C];
            newton_matrix(&mut m, &d, &state);
            // N_C = 24 takes the local-array form; the run-time-size one gives the same bits.
            let mut m_dynamic = vec![0.0; N_C * N_C];
            newton_dynamic(&mut m_dynamic, &d, &state);
            assert_eq!(bits(&lower(&m)), bits(&lower(&m_dynamic)));
            let mut rhs = vec![0.0; N_C];
            fixed_rhs(&d, &state, &force, &mut rhs);
            let mut rhs_dynamic = vec![0.0; N_C];
            fixed_rhs_dynamic(&d, &state, &force, &mut rhs_dynamic);
            assert_eq!(bits(&rhs), bits(&rhs_dynamic));
            let mut torque = vec![0.0; N_C];
            free_torque(&d, &state, &p.lambda, &mut torque);
            let mut torque_dynamic = vec![0.0; N_C];
            free_torque_dynamic(&d, &state, &p.lambda, &mut torque_dynamic);
            assert_eq!(bits(&torque), bits(&torque_dynamic));
            let (mut u2, mut force2, mut reserve) = (vec![0.0; N_M], force.clone(), vec![0.0; N_C]);
            let outside = answer(&d, &state, &p.lambda, &mut u2, &mut force2, &mut reserve);
            let (mut u3, mut force3, mut reserve3) =
                (vec![0.0; N_M], force.clone(), vec![0.0; N_C]);
            let outside3 =
                answer_dynamic(&d, &state, &p.lambda, &mut u3, &mut force3, &mut reserve3);
            assert_eq!(
                [u2.clone(), force2.clone(), reserve.clone(), vec![outside]].map(|x| bits(&x)),
                [u3, force3, reserve3, vec![outside3]].map(|x| bits(&x))
            );
            let range: Vec<f64> = p.hi.iter().zip(&p.lo).map(|(h, l)| h - l).collect();
            let mut v_capped = vec![0.0; N_C];
            let c = Capped {
                r: &p.r,
                band,
                range: &range,
                w: &p.w,
                hi: &p.hi,
                kappa: 1e3,
                with_effort: true,
            };
            let (slope, curvature, effort) = capped_terms(&c, &u, &state, &force, &mut v_capped);
            // N_C = 24 takes the local-array form; the run-time-size one gives the same bits.
            let mut v_dynamic = vec![0.0; N_C];
            let scalars_dynamic = capped_dynamic(&c, &u, &state, &force, &mut v_dynamic);
            assert_eq!(bits(&v_capped), bits(&v_dynamic));
            assert_eq!(
                bits(&[slope, curvature, effort]),
                bits(&[scalars_dynamic.0, scalars_dynamic.1, scalars_dynamic.2])
            );
            let scalars = [v.dual, v.grad_norm, outside, slope, curvature, effort];
            (
                state,
                [
                    u,
                    force,
                    grad,
                    m,
                    rhs,
                    torque,
                    u2,
                    force2,
                    reserve,
                    v_capped,
                    scalars.to_vec(),
                ]
                .map(|x| bits(&x)),
            )
        };
        let (state_full, values_full) = run(&full);
        let (state_band, values_band) = run(&band);
        for s in [Bound::Lower, Bound::Free, Bound::Upper] {
            assert!(state_full.contains(&s), "no {s:?} force: {state_full:?}");
        }
        assert_eq!(state_full, state_band);
        assert_eq!(values_full, values_band);
    }
}
