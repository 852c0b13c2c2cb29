//! Semismooth Newton on the dual of the box QP.
//!
//! For multipliers λ the Lagrangian separates per variable, so the minimisers are explicit:
//! `Fᵢ(λ) = clip((Rᵀλ)ᵢ / wᵢ, loᵢ, hiᵢ)`, `r(λ) = λ / w_res`. The dual function
//! `d(λ) = λᵀτ − ‖λ‖²/(2 w_res) + Σᵢ (½ wᵢ Fᵢ² − (Rᵀλ)ᵢ Fᵢ)` is concave, piecewise quadratic and
//! once continuously differentiable, with gradient `g = τ − R·F(λ) − r(λ)` (the equality
//! residual) and generalized Hessian `−M`, `M = Σ_free Rᵢ Rᵢᵀ / wᵢ + I / w_res`.
//!
//! Each iteration takes the Newton direction Δ = M⁻¹ g and an exact line search along it: on the
//! ray, ψ(α) = d(λ + αΔ) is concave and piecewise quadratic and ψ' piecewise linear with
//! breakpoints where a force meets a bound, so its root is found by sorting the breakpoints and
//! sweeping them (only when the full step overshoots, ψ'(1) = Δᵀ g(λ + Δ) < 0). Stationarity and the bounds
//! hold exactly at every iterate; the equality residual is driven to the tolerance.

use super::super::dense::{cholesky_in_place, cholesky_solve_in_place};
use super::kernels::{DualOut, evaluate_dual};
use super::{Bound, BoxQp, BoxQpData, dot, form_newton_matrix};

/// Everything evaluated at one λ.
#[derive(Debug, Clone)]
struct Point {
    lambda: Vec<f64>,
    force: Vec<f64>,
    u: Vec<f64>,
    state: Vec<Bound>,
    grad: Vec<f64>,
    dual: f64,
    grad_norm: f64,
}

impl Point {
    fn new(n_c: usize, n_m: usize) -> Self {
        Point {
            lambda: vec![0.0; n_c],
            force: vec![0.0; n_m],
            u: vec![0.0; n_m],
            state: vec![Bound::Free; n_m],
            grad: vec![0.0; n_c],
            dual: 0.0,
            grad_norm: 0.0,
        }
    }

    /// Fills F(λ), Rᵀλ, the active set, the dual value and gradient from `self.lambda`.
    fn evaluate(&mut self, d: &BoxQpData) {
        let out = DualOut {
            u: &mut self.u,
            force: &mut self.force,
            state: &mut self.state,
            grad: &mut self.grad,
        };
        let v = evaluate_dual(d, &self.lambda, out);
        self.dual = v.dual;
        self.grad_norm = v.grad_norm;
    }
}

/// Buffers of the dual method.
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    current: Point,
    trial: Point,
    dir: Vec<f64>,
    /// RᵀΔ.
    du: Vec<f64>,
    /// Line-search breakpoints: (α, muscle, +1 entering the free band / −1 leaving it).
    events: Vec<(f64, u32, i8)>,
}

impl Workspace {
    pub(super) fn new(n_c: usize, n_m: usize) -> Self {
        Workspace {
            current: Point::new(n_c, n_m),
            trial: Point::new(n_c, n_m),
            dir: vec![0.0; n_c],
            du: vec![0.0; n_m],
            events: Vec::with_capacity(2 * n_m),
        }
    }

    /// The maximiser of ψ(α) = d(λ + αΔ) for α ∈ (0, 1) when ψ'(1) < 0: the root of the
    /// piecewise-linear ψ', by a sweep over the sorted breakpoints.
    fn line_search(&mut self, d: &BoxQpData, slope: f64) -> f64 {
        // Curvature of ψ on the first piece: ‖Δ‖²/w_res + Σ over forces free just after α = 0.
        let base = dot(&self.dir, &self.dir) / d.w_res;
        let mut curvature = base;
        self.events.clear();
        for i in 0..d.w.len() {
            let du = self.du[i];
            if du == 0.0 {
                continue;
            }
            let u = self.current.u[i];
            let a_lo = (d.w[i] * d.lo[i] - u) / du;
            let a_hi = (d.w[i] * d.hi[i] - u) / du;
            let (enter, leave) = if du > 0.0 { (a_lo, a_hi) } else { (a_hi, a_lo) };
            let c = du * du / d.w[i];
            if enter <= 0.0 && leave > 0.0 {
                curvature += c;
            }
            if enter > 0.0 && enter < 1.0 {
                self.events.push((enter, i as u32, 1));
            }
            if leave > 0.0 && leave < 1.0 {
                self.events.push((leave, i as u32, -1));
            }
        }
        self.events.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let (mut at, mut value) = (0.0, slope);
        for &(alpha, i, sign) in &self.events {
            let next = value - curvature * (alpha - at);
            if next <= 0.0 {
                break;
            }
            at = alpha;
            value = next;
            let i = i as usize;
            curvature = (curvature + f64::from(sign) * self.du[i] * self.du[i] / d.w[i]).max(base);
        }
        (at + value / curvature).min(1.0)
    }
}

impl BoxQp {
    /// Dual Newton from `self.lambda` for at most `max_iterations`; leaves its last point in
    /// `force`, `state`, `lambda`, `u`. Returns whether the equality residual reached `tol`
    /// (N·m), and the iterations taken.
    pub(super) fn dual_newton(
        &mut self,
        d: &BoxQpData,
        tol: f64,
        max_iterations: u32,
    ) -> (bool, u32) {
        let n_c = self.n_c;
        let ws = &mut self.dual;
        ws.current.lambda.copy_from_slice(&self.lambda);
        ws.current.evaluate(d);
        let mut converged = ws.current.grad_norm <= tol;
        let mut iterations = 0;
        self.factor_valid = false;
        while !converged && iterations < max_iterations {
            iterations += 1;
            form_newton_matrix(&mut self.m, d, &ws.current.state);
            if !cholesky_in_place(&mut self.m, n_c) {
                break;
            }
            ws.dir.copy_from_slice(&ws.current.grad);
            cholesky_solve_in_place(&self.m, n_c, &mut ws.dir);
            let slope = dot(&ws.dir, &ws.current.grad);
            if !(slope > 0.0 && slope.is_finite()) {
                break;
            }
            // Full step first: ψ'(1) = Δᵀ g(λ + Δ) comes with the trial point. Only if the step
            // overshoots the maximum along the ray is the breakpoint sweep needed.
            for j in 0..n_c {
                ws.trial.lambda[j] = ws.current.lambda[j] + ws.dir[j];
            }
            ws.trial.evaluate(d);
            let mut alpha = 1.0;
            if dot(&ws.dir, &ws.trial.grad) < 0.0 {
                for (i, du) in ws.du.iter_mut().enumerate() {
                    *du = d.column_dot(i, &ws.dir);
                }
                alpha = ws.line_search(d, slope);
                for j in 0..n_c {
                    ws.trial.lambda[j] = ws.current.lambda[j] + alpha * ws.dir[j];
                }
                ws.trial.evaluate(d);
            }
            // A (nearly) full step that does not halve the residual means round-off (large λ
            // when reserves carry torque) or a kink: hand over to the active-set method, which
            // finishes from here exactly.
            let stalled = alpha > 0.5 && ws.trial.grad_norm > 0.5 * ws.current.grad_norm;
            if stalled && ws.trial.grad_norm > ws.current.grad_norm {
                // Keep the current point, whose active set `m` was formed for.
                self.factor_valid = true;
            } else {
                // The factor stays valid for the new point if its active set is unchanged.
                self.factor_valid = ws.trial.state == ws.current.state;
                std::mem::swap(&mut ws.current, &mut ws.trial);
            }
            converged = ws.current.grad_norm <= tol;
            if stalled {
                break;
            }
        }
        self.lambda.copy_from_slice(&ws.current.lambda);
        self.force.copy_from_slice(&ws.current.force);
        self.state.copy_from_slice(&ws.current.state);
        self.u.copy_from_slice(&ws.current.u);
        self.grad.copy_from_slice(&ws.current.grad);
        (converged, iterations)
    }
}
