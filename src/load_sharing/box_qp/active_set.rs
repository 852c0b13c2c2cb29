//! Primal active-set method for the box QP (Nocedal & Wright, "Numerical Optimization", 2nd ed.,
//! §16.5), with subproblems reduced to an n_coord × n_coord system.
//!
//! Eliminating the reserves, r = τ − R·F, leaves a strictly convex quadratic in F over a box,
//! with gradient `∇f = W F − Rᵀλ`, λ = w_res·r. The working set holds the forces fixed at a
//! bound; on it the minimiser is explicit: with the fixed forces moved to the right-hand side,
//! τ' = τ − Σ_fixed Rᵢ Fᵢ, the free forces are `F_F = W_F⁻¹ R_Fᵀ λ`, `λ = M⁻¹ τ'`,
//! `M = R_F W_F⁻¹ R_Fᵀ + I / w_res` (the Sherman–Morrison–Woodbury form of the free-set Newton
//! step). Each iteration steps from the current feasible point towards that minimiser; if a free
//! force meets a bound first it joins the working set; otherwise every fixed force whose
//! multiplier has the wrong sign (natural residual |∇ᵢ|/wᵢ above the tolerance) leaves it — all at
//! once, which still descends by convexity, except those the step would turn straight back,
//! which are fixed again (a single released force always moves inwards). The objective decreases strictly, so the method terminates.

use super::super::dense::{cholesky_in_place, cholesky_solve_in_place};
use super::{Bound, BoxQp, BoxQpData, BoxQpFailure, form_newton_matrix, kernels};

/// Multiple of the machine epsilon taken as the round-off of a gradient entry, relative to the
/// magnitude of its terms.
const ROUND_OFF: f64 = 64.0 * f64::EPSILON;

/// Most steps of iterative refinement of a subproblem's λ.
const REFINEMENT_STEPS: usize = 3;

/// Buffers of the active-set method.
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    /// Bound each force was released from at the last multiplier check (Free: not released).
    released: Vec<Bound>,
    /// τ', then the subproblem's λ.
    rhs: Vec<f64>,
    /// τ' kept for refinement, and the refinement correction.
    tau_free: Vec<f64>,
    refine: Vec<f64>,
}

impl Workspace {
    pub(super) fn new(n_c: usize, n_m: usize) -> Self {
        Workspace {
            released: vec![Bound::Free; n_m],
            rhs: vec![0.0; n_c],
            tau_free: vec![0.0; n_c],
            refine: vec![0.0; n_c],
        }
    }
}

impl BoxQp {
    /// The active-set method from `force` and `state` (clipped to the box); stops when no fixed
    /// force's natural residual exceeds `tol` (N). Leaves forces, states, λ and u.
    pub(super) fn active_set(
        &mut self,
        d: &BoxQpData,
        tol: f64,
        max_iterations: u32,
    ) -> Result<u32, BoxQpFailure> {
        self.clip_start(d);
        self.factor_valid = false;
        self.primal.released.fill(Bound::Free);
        let mut n_released = 0usize;
        let mut residual = f64::INFINITY;
        for it in 0..max_iterations {
            if !self.subproblem(d) {
                return Err(BoxQpFailure {
                    iterations: it,
                    residual,
                });
            }
            let lam = &self.primal.rhs;
            if n_released > 1 {
                // Releasing several forces at once may turn some straight back outwards: fix
                // those again, all together, and retry with the others.
                let mut turned = 0;
                for i in 0..self.n_m {
                    let from = self.primal.released[i];
                    if from == Bound::Free {
                        continue;
                    }
                    let p = d.column_dot(i, lam) / d.w[i] - self.force[i];
                    if (from == Bound::Lower && p < 0.0) || (from == Bound::Upper && p > 0.0) {
                        self.state[i] = from;
                        self.primal.released[i] = Bound::Free;
                        turned += 1;
                    }
                }
                if turned > 0 {
                    n_released -= turned;
                    continue;
                }
            }
            // Step towards the subproblem minimiser F*_F = W_F⁻¹ R_Fᵀ λ, up to the first bound.
            let mut alpha = 1.0f64;
            let mut blocking = None;
            for i in 0..self.n_m {
                if self.state[i] != Bound::Free {
                    continue;
                }
                let p = d.column_dot(i, lam) / d.w[i] - self.force[i];
                let (bound, limit) = if p > 0.0 {
                    (Bound::Upper, d.hi[i])
                } else if p < 0.0 {
                    (Bound::Lower, d.lo[i])
                } else {
                    continue;
                };
                // A single released force moves inwards in exact arithmetic; only round-off
                // could block it at the bound it left.
                if self.primal.released[i] == bound {
                    continue;
                }
                let a = ((limit - self.force[i]) / p).max(0.0);
                if a < alpha {
                    alpha = a;
                    blocking = Some((i, bound));
                }
            }
            for i in 0..self.n_m {
                if self.state[i] == Bound::Free {
                    let target = d.column_dot(i, lam) / d.w[i];
                    self.force[i] = if alpha == 1.0 {
                        target
                    } else {
                        self.force[i] + alpha * (target - self.force[i])
                    };
                }
            }
            if alpha > 0.0 && n_released > 0 {
                // The released forces have moved inwards: from here on they are ordinary free
                // forces.
                self.primal.released.fill(Bound::Free);
                n_released = 0;
            }
            if let Some((i, bound)) = blocking {
                self.force[i] = if bound == Bound::Upper {
                    d.hi[i]
                } else {
                    d.lo[i]
                };
                self.state[i] = bound;
                continue;
            }
            // At the working set's minimiser. λ comes from the subproblem, not w_res·r: r is a
            // small difference of large torques when the muscles suffice, and w_res would magnify
            // its round-off.
            self.lambda.copy_from_slice(&self.primal.rhs);
            for i in 0..self.n_m {
                self.u[i] = d.column_dot(i, &self.lambda);
            }
            // Release every fixed force whose multiplier has the wrong sign, measured as the
            // natural residual |∇ᵢ|/wᵢ (how far Fᵢ = clip(uᵢ/wᵢ) would move) less the round-off
            // of ∇ᵢ = wᵢFᵢ − uᵢ, which is large when λ is.
            self.primal.released.fill(Bound::Free);
            n_released = 0;
            residual = 0.0;
            for i in 0..self.n_m {
                let g = d.w[i] * self.force[i] - self.u[i];
                let wrong = match self.state[i] {
                    Bound::Lower if d.hi[i] > d.lo[i] => -g,
                    Bound::Upper if d.hi[i] > d.lo[i] => g,
                    _ => continue,
                };
                let (a0, col) = d.column_band(i);
                let scale: f64 = col
                    .iter()
                    .zip(&self.lambda[a0..])
                    .map(|(a, l)| (a * l).abs())
                    .sum::<f64>()
                    + (d.w[i] * self.force[i]).abs();
                let excess = (wrong - ROUND_OFF * scale) / d.w[i];
                if excess > tol {
                    self.primal.released[i] = self.state[i];
                    self.state[i] = Bound::Free;
                    n_released += 1;
                    residual = residual.max(excess);
                }
            }
            if n_released == 0 {
                // The last subproblem's factor is that of the final free set.
                self.factor_valid = true;
                self.label_pinned(d);
                return Ok(it + 1);
            }
        }
        Err(BoxQpFailure {
            iterations: max_iterations,
            residual,
        })
    }

    /// A feasible start: forces clipped to the box, fixed forces on their bound.
    fn clip_start(&mut self, d: &BoxQpData) {
        for i in 0..self.n_m {
            let (lo, hi) = (d.lo[i], d.hi[i]);
            self.force[i] = match self.state[i] {
                Bound::Lower => lo,
                Bound::Upper => hi,
                Bound::Free => self.force[i].clamp(lo, hi),
            };
            if hi <= lo {
                // Pinned: fixed, keeping the label it came with (see `label_pinned`).
                if self.state[i] == Bound::Free {
                    self.state[i] = Bound::Lower;
                }
                self.force[i] = lo;
            }
        }
    }

    /// Labels each pinned force (lo = hi) by the bound its multiplier presses against, so that a
    /// warm start on a wider box (the min–max search moving t up from 0) starts it at the right one.
    fn label_pinned(&mut self, d: &BoxQpData) {
        for i in 0..self.n_m {
            if d.hi[i] <= d.lo[i] {
                let g = d.w[i] * self.force[i] - self.u[i];
                self.state[i] = if g < 0.0 { Bound::Upper } else { Bound::Lower };
            }
        }
    }

    /// Forms τ' and M for the working set, factors M and leaves λ = M⁻¹τ' in `primal.rhs`, with
    /// iterative refinement (M is ill-conditioned, with entries from 1/w_res to ‖R‖²/w, and the
    /// residual of M λ = τ' is exactly the consistency λ = w_res·r the answer must meet).
    fn subproblem(&mut self, d: &BoxQpData) -> bool {
        self.subproblem_with(d, false)
    }

    /// [`Self::subproblem`], reusing the factor of M if it is that of the working set.
    fn subproblem_with(&mut self, d: &BoxQpData, reuse_factor: bool) -> bool {
        let n_c = self.n_c;
        let ws = &mut self.primal;
        kernels::fixed_rhs(d, &self.state, &self.force, &mut ws.rhs);
        if !(reuse_factor && self.factor_valid) {
            form_newton_matrix(&mut self.m, d, &self.state);
            self.factor_valid = cholesky_in_place(&mut self.m, n_c);
            if !self.factor_valid {
                return false;
            }
        }
        ws.tau_free.copy_from_slice(&ws.rhs);
        cholesky_solve_in_place(&self.m, n_c, &mut ws.rhs);
        let scale = 1.0 + ws.tau_free.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        let mut last = f64::INFINITY;
        for _ in 0..REFINEMENT_STEPS {
            // ρ = τ' − λ/w_res − Σ_free Rᵢ (Rᵢᵀλ)/wᵢ, the residual of M λ = τ'.
            kernels::free_torque(d, &self.state, &ws.rhs, &mut ws.refine);
            for ((c, &t), &l) in ws.refine.iter_mut().zip(&ws.tau_free).zip(&ws.rhs) {
                *c = t - l / d.w_res - *c;
            }
            let worst = ws.refine.iter().fold(0.0f64, |m, c| m.max(c.abs()));
            // Done at round-off, or once a step no longer halves the residual (Wilkinson's
            // rule, as LAPACK's dgerfs stops): when many muscles are at a bound, M's condition
            // leaves 1e-12 to 1e-9 however many steps follow.
            if worst <= 4.0 * f64::EPSILON * scale || 2.0 * worst > last {
                break;
            }
            last = worst;
            cholesky_solve_in_place(&self.m, n_c, &mut ws.refine);
            for (l, c) in ws.rhs.iter_mut().zip(&ws.refine) {
                *l += c;
            }
        }
        true
    }

    /// The answer on the current working set, computed from it alone: fixed forces on their
    /// bounds, λ from the subproblem (factor reused if valid, then refined), free forces
    /// clip(Rᵢᵀλ/wᵢ), u = Rᵀλ, reserves r = τ − R·F. Path-independent: two solves that end on
    /// the same working set give bit-identical answers. False if M cannot be factored, or if a
    /// free force's Rᵢᵀλ/wᵢ lies outside its box by more than `tol` (N) (the working set is then
    /// not optimal and the clip would break λ = w_res·r).
    pub(super) fn canonical(&mut self, d: &BoxQpData, tol: f64) -> bool {
        let bounds = d.lo.iter().zip(d.hi);
        for ((s, f), (&lo, &hi)) in self.state.iter_mut().zip(&mut self.force).zip(bounds) {
            if hi <= lo && *s == Bound::Free {
                // A pinned force is fixed; the factor, if it counted it free, is stale.
                *s = Bound::Lower;
                self.factor_valid = false;
            }
            match *s {
                Bound::Lower => *f = lo,
                Bound::Upper => *f = if hi <= lo { lo } else { hi },
                Bound::Free => {}
            }
        }
        if !self.subproblem_with(d, true) {
            return false;
        }
        self.lambda.copy_from_slice(&self.primal.rhs);
        let outside = kernels::answer(
            d,
            &self.state,
            &self.lambda,
            &mut self.u,
            &mut self.force,
            &mut self.reserve,
        );
        outside <= tol
    }

    /// Whether the fixed forces' multipliers all have the right sign (natural residual within
    /// `tol` (N), less a round-off allowance) at the current answer.
    pub(super) fn multipliers_agree(&self, d: &BoxQpData, tol: f64) -> bool {
        let bounds = d.lo.iter().zip(d.hi);
        let weights = d.w.iter().zip(d.inv_w);
        let answer = self.state.iter().zip(self.force.iter().zip(&self.u));
        bounds
            .zip(weights)
            .zip(answer)
            .all(|(((&lo, &hi), (&w, &inv_w)), (&s, (&f, &u)))| {
                let g = w * f - u;
                let wrong = match s {
                    Bound::Lower if hi > lo => -g,
                    Bound::Upper if hi > lo => g,
                    _ => return true,
                };
                (wrong - ROUND_OFF * (u.abs() + (w * f).abs())) * inv_w <= tol
            })
    }
}
