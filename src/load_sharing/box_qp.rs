//! The box-constrained, diagonally weighted least-norm problem behind every quadratic load-sharing
//! criterion:
//!
//! minimise ½ Σᵢ wᵢ Fᵢ² + ½ w_res ‖r‖² subject to R·F + r = τ, lo ≤ F ≤ hi,
//!
//! strictly convex, with one multiplier vector λ (n_coord) for the equality, λ = w_res·r at the
//! optimum. Two methods share the work:
//!
//! 1. [`dual_newton`]: a semismooth Newton method on the n_coord-dimensional dual, warm-started
//!    from the previous λ. When the active set is unchanged it is exact in one iteration, which
//!    is the common case from one millisecond to the next; each iteration costs one
//!    n_coord × n_coord system.
//! 2. [`active_set`]: a primal active-set method, started from where the dual method stopped. It
//!    finishes the cases the dual method handles badly — when the reserves carry large torques the
//!    dual is nearly piecewise linear and Newton steps stall at its kinks — and terminates
//!    finitely in every regime.
//!
//! A warm solve first checks the working set at hand (usually the previous step's) with one
//! subproblem — [`BoxQp::canonical`] and the multipliers' signs — and only if it is not optimal
//! runs the two methods, from the warm λ.
//!
//! The dual method's working set always goes through the active-set method at the end: when it is
//! optimal that is a single subproblem whose answer depends on the problem and the working set
//! only, so a warm start (from the previous step) and a cold one give bit-identical answers. The
//! reserves are then r = τ − R·F, so torque balance holds exactly.

mod active_set;
mod band;
mod dual_newton;
mod kernels;

use super::dense::cholesky_solve_in_place;
pub(crate) use kernels::{Capped, shifted_torque};

/// Which bound, if any, holds a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Bound {
    /// Fᵢ = loᵢ.
    Lower,
    /// Between the bounds.
    Free,
    /// Fᵢ = hiᵢ.
    Upper,
}

/// Values of one box QP; `r` is n_coord × n_muscle, column-major (one column per muscle).
#[derive(Debug, Clone, Copy)]
pub(crate) struct BoxQpData<'a> {
    pub r: &'a [f64],
    /// Per muscle, the rows `start..end` outside which its column of `r` is exactly zero
    /// ([`nonzero_bands`]; the whole column for the unrolled sizes, which do not read it).
    pub band: &'a [(u32, u32)],
    pub tau: &'a [f64],
    pub w: &'a [f64],
    /// 1/wᵢ.
    pub inv_w: &'a [f64],
    pub lo: &'a [f64],
    pub hi: &'a [f64],
    pub w_res: f64,
}

impl BoxQpData<'_> {
    /// The rows of column i of R (muscle i's moment arms) that can be nonzero, and the first.
    fn column_band(&self, i: usize) -> (usize, &[f64]) {
        let n_c = self.tau.len();
        let (a, b) = self.band[i];
        let (a, b) = (a as usize, b as usize);
        (a, &self.r[i * n_c + a..i * n_c + b])
    }

    /// (Rᵀx)ᵢ over the rows of muscle i's band: the sum over the whole column less terms that
    /// are exactly zero, which do not change it.
    fn column_dot(&self, i: usize, x: &[f64]) -> f64 {
        let (a, col) = self.column_band(i);
        dot(col, &x[a..a + col.len()])
    }
}

pub(crate) use kernels::{UNROLLED_ROWS, nonzero_bands};

/// Tolerances of one solve.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tolerances {
    /// Equality residual at which the dual method stops (N·m).
    pub torque: f64,
    /// Natural residual of a wrong-signed multiplier at which the active-set method stops (N).
    pub force: f64,
    /// Iterations allowed to each method.
    pub max_iterations: u32,
}

/// The solver gave up: iterations used and the residual left (force natural residual) (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BoxQpFailure {
    pub iterations: u32,
    pub residual: f64,
}

/// Dual Newton iterations before handing over to the active-set method.
const DUAL_ITERATIONS: u32 = 12;

/// Workspace of both methods, sized once.
#[derive(Debug, Clone)]
pub(crate) struct BoxQp {
    n_c: usize,
    n_m: usize,
    /// The answer: forces, which bound holds each, λ, u = Rᵀλ, r = τ − R·F.
    force: Vec<f64>,
    state: Vec<Bound>,
    lambda: Vec<f64>,
    /// The warm λ, kept while the warm working set is checked.
    lambda_start: Vec<f64>,
    u: Vec<f64>,
    reserve: Vec<f64>,
    /// The equality residual g = τ − R·F − λ/w_res at the answer (dual method).
    grad: Vec<f64>,
    /// Whether `lambda` and `state` hold a previous solve's answer to start from.
    warm: bool,
    /// The Newton matrix M = Σ_free Rᵢ Rᵢᵀ / wᵢ + I / w_res, then its Cholesky factor.
    m: Vec<f64>,
    /// Whether `m` holds the factor for the free set of `state`.
    factor_valid: bool,
    /// `state` before an [`Self::evaluate_at`], to see whether the factor survives it.
    state_before: Vec<Bound>,
    /// Whether the answer is [`Self::polish`]'s first branch — canonical on its working set with
    /// every multiplier agreeing — for the data of the last call, so that polishing again with
    /// the same data would reproduce it bit for bit.
    polished: bool,
    dual: dual_newton::Workspace,
    primal: active_set::Workspace,
}

impl BoxQp {
    pub(crate) fn new(n_c: usize, n_m: usize) -> Self {
        BoxQp {
            n_c,
            n_m,
            force: vec![0.0; n_m],
            state: vec![Bound::Lower; n_m],
            lambda: vec![0.0; n_c],
            lambda_start: vec![0.0; n_c],
            u: vec![0.0; n_m],
            reserve: vec![0.0; n_c],
            grad: vec![0.0; n_c],
            warm: false,
            m: vec![0.0; n_c * n_c],
            factor_valid: false,
            state_before: vec![Bound::Lower; n_m],
            polished: false,
            dual: dual_newton::Workspace::new(n_c, n_m),
            primal: active_set::Workspace::new(n_c, n_m),
        }
    }

    /// Marks the start of a new problem (new R or weights): a factor of M or a polished answer
    /// left from the last one is stale. Within one problem only τ and the bounds may change
    /// between calls, and M depends on neither.
    pub(crate) fn begin_problem(&mut self) {
        self.factor_valid = false;
        self.polished = false;
    }

    /// Forgets the warm start.
    pub(crate) fn reset(&mut self) {
        self.warm = false;
    }

    /// Equality multipliers λ at the last solve (objective units per N·m).
    pub(crate) fn lambda(&self) -> &[f64] {
        &self.lambda
    }

    /// Reserves r = τ − R·F at the last solve (N·m).
    pub(crate) fn reserve(&self) -> &[f64] {
        &self.reserve
    }

    /// Muscle forces at the last solve (N).
    pub(crate) fn force(&self) -> &[f64] {
        &self.force
    }

    /// Which bound holds each force at the last solve.
    pub(crate) fn state(&self) -> &[Bound] {
        &self.state
    }

    /// Solves the box QP; returns the iterations of both methods together.
    pub(crate) fn solve(&mut self, d: &BoxQpData, tol: &Tolerances) -> Result<u32, BoxQpFailure> {
        self.polished = false;
        if self.warm {
            // From one millisecond to the next the working set at hand (the previous answer's,
            // or the clip at the warm λ) is usually still optimal: one subproblem on it checks
            // that, cheaper than the first Newton step. If it is not, the dual method starts
            // from the warm λ as if this check had not been made.
            self.lambda_start.copy_from_slice(&self.lambda);
            if self.canonical(d, tol.force) && self.multipliers_agree(d, tol.force) {
                self.polished = true;
                return Ok(1);
            }
            self.lambda.copy_from_slice(&self.lambda_start);
        } else {
            self.lambda.fill(0.0);
        }
        let budget = DUAL_ITERATIONS.min(tol.max_iterations);
        let (converged, dual_iterations) = self.dual_newton(d, tol.torque, budget);
        if converged && self.canonical(d, tol.force) {
            self.warm = true;
            return Ok(dual_iterations);
        }
        let it = self.polish(d, tol).map_err(|e| BoxQpFailure {
            iterations: e.iterations + dual_iterations,
            residual: e.residual,
        })?;
        Ok(it + dual_iterations)
    }

    /// The answer from the current working set: computed from it directly if its multipliers
    /// agree, else after the active-set method has corrected it. Either way the answer is
    /// [`Self::canonical`]'s, a function of the problem and the final working set alone — not of
    /// the path that found it — so warm and cold starts give bit-identical results.
    pub(crate) fn polish(&mut self, d: &BoxQpData, tol: &Tolerances) -> Result<u32, BoxQpFailure> {
        if self.polish_if_optimal(d, tol) {
            return Ok(1);
        }
        let it = self
            .active_set(d, tol.force, tol.max_iterations)
            .inspect_err(|_| {
                self.warm = false;
            })?;
        if !self.canonical(d, f64::INFINITY) {
            self.warm = false;
            return Err(BoxQpFailure {
                iterations: it,
                residual: f64::INFINITY,
            });
        }
        self.warm = true;
        Ok(it)
    }

    /// [`Self::polish`]'s first branch alone: the answer [`Self::canonical`] computes from the
    /// current working set, kept (true) if its multipliers agree. On false the working set is
    /// not optimal and the answer is not one; λ is then [`Self::canonical`]'s, not the warm one.
    pub(crate) fn polish_if_optimal(&mut self, d: &BoxQpData, tol: &Tolerances) -> bool {
        self.polished = false;
        if self.canonical(d, tol.force) && self.multipliers_agree(d, tol.force) {
            self.warm = true;
            self.polished = true;
            return true;
        }
        false
    }

    /// Whether `state` and `lambda` hold a previous solve's answer.
    pub(crate) fn is_warm(&self) -> bool {
        self.warm
    }

    /// Puts back the λ a solve starts from (after a failed [`Self::polish_if_optimal`]).
    pub(crate) fn set_lambda(&mut self, lambda: &[f64]) {
        self.lambda.copy_from_slice(lambda);
    }

    /// The min–max terms of the working set's upper-bound forces, see
    /// [`kernels::upper_terms`]: h₀, v into `v`.
    pub(crate) fn upper_terms(&self, c: &Capped, v: &mut [f64]) -> f64 {
        kernels::upper_terms(c, &self.state, v)
    }

    /// Evaluates the dual at λ + `step` (no step if None) and makes that point the answer:
    /// F(λ), states, u, the equality residual g and reserves. Returns ‖g‖∞ (N·m). The min–max
    /// search uses it for Newton steps on (λ, t) together.
    pub(crate) fn evaluate_at(&mut self, d: &BoxQpData, step: Option<&[f64]>) -> f64 {
        if let Some(step) = step {
            for (l, s) in self.lambda.iter_mut().zip(step) {
                *l += s;
            }
        }
        if self.factor_valid {
            self.state_before.copy_from_slice(&self.state);
        }
        let out = kernels::DualOut {
            u: &mut self.u,
            force: &mut self.force,
            state: &mut self.state,
            grad: &mut self.grad,
        };
        let v = kernels::evaluate_dual(d, &self.lambda, out);
        for ((r, &l), &g) in self.reserve.iter_mut().zip(&self.lambda).zip(&self.grad) {
            *r = l / d.w_res + g;
        }
        // M depends on the free set only: its factor stays valid if the new point's free set
        // is the old one (what one Newton step on an unchanged active set leaves).
        self.factor_valid = self.factor_valid && same_free_set(&self.state_before, &self.state);
        self.polished = false;
        self.warm = true;
        v.grad_norm
    }

    /// Whether [`Self::polish`] with the data of the last call would return its answer unchanged
    /// (in one iteration): the caller may then skip it, if the data are the same.
    pub(crate) fn is_polished(&self) -> bool {
        self.polished
    }

    /// The equality residual g = τ − R·F − λ/w_res at the answer (N·m).
    pub(crate) fn equality_residual(&self) -> &[f64] {
        &self.grad
    }

    /// The min–max terms of the answer's capped muscles, see [`kernels::capped_terms`]:
    /// (φ'(t), h₀, largest effort), v into `v`.
    pub(crate) fn capped_terms(&self, c: &Capped, v: &mut [f64]) -> (f64, f64, f64) {
        kernels::capped_terms(c, &self.u, &self.state, &self.force, v)
    }

    /// Forms and factors M over the forces marked Free in `state`.
    fn factor_free(&mut self, d: &BoxQpData) -> bool {
        form_newton_matrix(&mut self.m, d, &self.state);
        super::dense::cholesky_in_place(&mut self.m, self.n_c)
    }

    /// Factors M over the free forces of the last solve (for the min–max curvature), unless the
    /// solve left that factor in place.
    pub(crate) fn factor(&mut self, d: &BoxQpData) -> bool {
        if self.factor_valid {
            return true;
        }
        self.factor_valid = self.factor_free(d);
        self.factor_valid
    }

    /// x ← M⁻¹ x with the factor from the last [`Self::factor`].
    pub(crate) fn solve_factored(&self, x: &mut [f64]) {
        cholesky_solve_in_place(&self.m, self.n_c, x);
    }
}

/// M = Σ_{state = Free} Rᵢ Rᵢᵀ / wᵢ + I / w_res (lower triangle, column-major).
fn form_newton_matrix(m: &mut [f64], d: &BoxQpData, state: &[Bound]) {
    kernels::newton_matrix(m, d, state);
}

/// Whether the two working sets free the same forces (then they have the same M).
fn same_free_set(a: &[Bound], b: &[Bound]) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (*x == Bound::Free) == (*y == Bound::Free))
}

/// xᵀy.
fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}
