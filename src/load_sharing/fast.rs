//! The dedicated load-sharing solver: the dual semismooth Newton box QP of [`super::box_qp`] for
//! the quadratic criteria, and for min–max a one-dimensional search on the effort level t over
//! that box QP.
//!
//! Min–max: in shifted forces F' = F − F_min ∈ [0, t·ΔF] (ΔF = F_max − F_min) the problem is
//! min over t ∈ [0, 1] of φ(t) = t/ε + G(t), G(t) the optimal value of the regularised box QP with
//! upper bounds t·ΔF and torque τ − R·F_min. G is convex (partial minimisation of a jointly
//! convex problem), so φ is convex; by the envelope theorem φ'(t) = 1/ε − Σ_U μᵢ ΔFᵢ with
//! μᵢ = (Rᵀλ)ᵢ − wᵢ t ΔFᵢ ≥ 0 the multipliers of the capped muscles U, and on a fixed active set
//! φ' is affine with slope φ'' = Σ_U wᵢ ΔFᵢ² + vᵀ M⁻¹ v, v = Σ_U Rᵢ ΔFᵢ (differentiate the dual
//! optimality conditions in t). φ' is continuous, piecewise linear and non-decreasing, and in
//! practice concave (φ'' grows as t falls and more muscles are capped), so Newton steps from
//! below approach the root monotonically and are exact within a piece. Newton is safeguarded by
//! a bracket (regula falsi or bisection when it would leave it), and every box QP is
//! warm-started from the previous one.

use super::box_qp::{
    Bound, BoxQp, BoxQpData, Capped, Tolerances, UNROLLED_ROWS, nonzero_bands, shifted_torque,
};

/// The shifted min–max box QP with the current caps `hi`, borrowing the solver's fields one by
/// one (so that `qp` stays free to borrow mutably).
macro_rules! min_max_data {
    ($s:ident, $problem:expr) => {
        BoxQpData {
            r: $problem.moment_arms.as_slice(),
            band: &$s.band,
            tau: &$s.tau_shift,
            w: &$s.w,
            inv_w: &$s.inv_w,
            lo: &$s.zeros,
            hi: &$s.hi,
            w_res: $s.settings.reserve_weight,
        }
    };
}

/// The capped terms' inputs at the current caps `hi`, borrowing the solver's fields one by one
/// as [`min_max_data!`] does (so that `qp`, `v` and `y` stay free to borrow mutably).
macro_rules! capped {
    ($s:ident, $problem:expr, $kappa:expr, $with_effort:expr) => {
        Capped {
            r: $problem.moment_arms.as_slice(),
            band: &$s.band,
            range: &$s.range,
            w: &$s.w,
            hi: &$s.hi,
            kappa: $kappa,
            with_effort: $with_effort,
        }
    };
}

/// xᵀy.
fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}
use super::{
    Criterion, LoadSharingError, Problem, Settings, Solution, all_finite, criterion_weights,
    force_reference, max_effort, objective,
};

/// Tolerance on φ'(t), relative to the marginal cost of effort 1/ε (1).
const EFFORT_SLOPE_TOLERANCE: f64 = 1e-9;
/// Resolution of the effort level t: a Newton correction or a bracket below it ends the search (1).
const EFFORT_RESOLUTION: f64 = 1e-12;
/// Joint Newton steps on (λ, t) tried before the safeguarded search.
const JOINT_STEPS: u32 = 3;

/// The fast solver, with all memory sized at construction.
#[derive(Debug, Clone)]
pub struct FastSolver {
    n_c: usize,
    n_m: usize,
    settings: Settings,
    f0: Vec<f64>,
    force_ref: f64,
    qp: BoxQp,
    /// Per muscle, the rows of R outside which its column is exactly zero (refreshed per problem
    /// beyond the unrolled sizes, whose kernels do not read it).
    band: Vec<(u32, u32)>,
    w: Vec<f64>,
    inv_w: Vec<f64>,
    hi: Vec<f64>,
    /// Min–max: F_max − F_min, zeros (the shifted lower bounds), τ − R·F_min, shifted forces.
    range: Vec<f64>,
    zeros: Vec<f64>,
    tau_shift: Vec<f64>,
    v: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    /// δλ of a joint Newton step.
    step: Vec<f64>,
    /// The warm λ, kept while the warm working set is tried.
    lambda_start: Vec<f64>,
    /// A working set, to see whether the finish changed it.
    snapshot: Vec<Bound>,
    /// Effort level of the last min–max solve (warm start), and whether it was interior.
    t_last: Option<(f64, Level)>,
    /// The level of the last [`Self::evaluate_effort`] of this solve, whose box-QP answer is
    /// still in `qp`.
    t_evaluated: Option<f64>,
    /// h₀ when `v` and `z` = M⁻¹v hold the capped terms of the box QP's current answer at the
    /// current caps (left by a converged joint Newton step for the finish to reuse).
    capped_memo: Option<f64>,
}

/// How the search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Level {
    /// φ'(t) = 0 inside (0, 1): t follows from the working set.
    Interior,
    /// t at a bound of [0, 1], or at the largest effort with no muscle capped: t is given.
    Fixed,
}

/// The box QP at one effort level.
#[derive(Debug, Clone, Copy)]
struct EffortPoint {
    iterations: u32,
    /// φ'(t) (1).
    slope: f64,
    /// φ''(t) on the current active set (1); NaN (not computed) if [`pushed_to_bound`].
    curvature: f64,
    /// maxᵢ Fᵢ/F_maxᵢ of the box-QP solution (1).
    effort: f64,
}

/// Whether R's values are finite, or false (then [`Problem::validate`] decides), from the
/// shifted torque τ' = τ − Σᵢ Rᵢ·F_minᵢ of finite τ and F_min: a column with F_minᵢ > 0 and a
/// NaN or ±∞ makes τ' NaN or infinite (and so does only an overflow of finite values), and the
/// columns with F_minᵢ = 0, which τ' skips, are checked here.
fn arms_finite(r: &[f64], f_min: &[f64], tau_shift: &[f64]) -> bool {
    all_finite(tau_shift)
        && r.chunks_exact(tau_shift.len())
            .zip(f_min)
            .all(|(col, &lo)| lo != 0.0 || all_finite(col))
}

/// Whether t sits at a bound of [0, 1] that φ'(t) = `slope` pushes against: the optimal level.
fn pushed_to_bound(t: f64, slope: f64) -> bool {
    (slope > 0.0 && t <= 0.0) || (slope < 0.0 && t >= 1.0)
}

/// Where the min–max search stands on one side of the bracket.
#[derive(Debug, Clone, Copy)]
struct End {
    t: f64,
    /// φ'(t), if evaluated.
    slope: Option<f64>,
}

impl FastSolver {
    /// Builds the solver for `n_coord` coordinates and muscles with maximum isometric forces
    /// `f0` (N).
    pub fn new(n_coord: usize, f0: &[f64], settings: Settings) -> Result<Self, LoadSharingError> {
        settings.validate()?;
        let force_ref = force_reference(f0)?;
        let n_m = f0.len();
        Ok(FastSolver {
            n_c: n_coord,
            n_m,
            settings,
            f0: f0.to_vec(),
            force_ref,
            qp: BoxQp::new(n_coord, n_m),
            band: vec![(0, u32::try_from(n_coord).unwrap_or(u32::MAX)); n_m],
            w: vec![0.0; n_m],
            inv_w: vec![0.0; n_m],
            hi: vec![0.0; n_m],
            range: vec![0.0; n_m],
            zeros: vec![0.0; n_m],
            tau_shift: vec![0.0; n_coord],
            v: vec![0.0; n_coord],
            y: vec![0.0; n_coord],
            z: vec![0.0; n_coord],
            step: vec![0.0; n_coord],
            lambda_start: vec![0.0; n_coord],
            snapshot: vec![Bound::Free; n_m],
            t_last: None,
            t_evaluated: None,
            capped_memo: None,
        })
    }

    /// The settings the solver was built with.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Forgets the warm start.
    pub fn reset(&mut self) {
        self.qp.reset();
        self.t_last = None;
    }

    /// Solves `problem` into `out`; allocates nothing. On error `out` is left untouched.
    pub fn solve(&mut self, problem: &Problem, out: &mut Solution) -> Result<(), LoadSharingError> {
        let s = self.settings;
        // Min–max checks R's values on τ − R·F_min, which reads R anyway (`solve_min_max`),
        // where its columns are long: at 6 rows the pass over the muscles costs more than the
        // sum over R it saves (0.2 k instructions more per step, measured).
        if self.defers_arm_check() {
            problem.validate_but_arm_values(self.n_c, self.n_m)?;
        } else {
            problem.validate(self.n_c, self.n_m)?;
        }
        // New data: no factor of M from the last problem may be reused.
        self.qp.begin_problem();
        if self.n_c > UNROLLED_ROWS {
            nonzero_bands(problem.moment_arms.as_slice(), self.n_c, &mut self.band);
        }
        criterion_weights(s.criterion, problem, &self.f0, self.force_ref, &mut self.w)?;
        for (inv, w) in self.inv_w.iter_mut().zip(&self.w) {
            *inv = 1.0 / w;
        }
        let tau_norm = problem
            .tau
            .as_slice()
            .iter()
            .fold(0.0f64, |m, t| m.max(t.abs()));
        let tol = Tolerances {
            torque: s.tolerance * (1.0 + tau_norm),
            force: s.tolerance * self.force_ref,
            max_iterations: s.max_iterations,
        };
        let f_min = problem.f_min.as_slice();
        let (iterations, t) = match s.criterion {
            Criterion::MinMaxEffort => {
                let (it, t) = self.solve_min_max(problem, &tol)?;
                (it, Some(t))
            }
            _ => {
                let data = BoxQpData {
                    r: problem.moment_arms.as_slice(),
                    band: &self.band,
                    tau: problem.tau.as_slice(),
                    w: &self.w,
                    inv_w: &self.inv_w,
                    lo: f_min,
                    hi: problem.f_max.as_slice(),
                    w_res: s.reserve_weight,
                };
                let it =
                    self.qp
                        .solve(&data, &tol)
                        .map_err(|e| LoadSharingError::NotConverged {
                            solver: "fast box QP",
                            iterations: e.iterations,
                            residual: e.residual,
                        })?;
                (it, None)
            }
        };
        // Min–max solved for F' = F − F_min. (Slices, not nalgebra's strided iterators, which
        // test an inner end per element.)
        let shift = t.is_some();
        let forces = out.force.as_mut_slice().iter_mut();
        for ((f, &x), &lo) in forces.zip(self.qp.force()).zip(f_min) {
            *f = x + if shift { lo } else { 0.0 };
        }
        out.multiplier
            .as_mut_slice()
            .copy_from_slice(self.qp.lambda());
        out.reserve
            .as_mut_slice()
            .copy_from_slice(self.qp.reserve());
        out.effort =
            t.unwrap_or_else(|| max_effort(out.force.as_slice(), f_min, problem.f_max.as_slice()));
        out.objective = objective(
            &self.w,
            out.force.as_slice(),
            f_min,
            s.reserve_weight,
            out.reserve.as_slice(),
            t.map(|t| t / s.min_max_regularization),
        );
        out.iterations = iterations;
        Ok(())
    }

    /// Whether [`Self::solve`] leaves R's finiteness to [`arms_finite`] (min–max, more rows
    /// than the unrolled sizes).
    fn defers_arm_check(&self) -> bool {
        self.settings.criterion == Criterion::MinMaxEffort && self.n_c > UNROLLED_ROWS
    }

    /// Solves the shifted box QP with caps t·ΔF and evaluates φ'(t), φ''(t).
    fn evaluate_effort(
        &mut self,
        problem: &Problem,
        t: f64,
        tol: &Tolerances,
    ) -> Result<EffortPoint, LoadSharingError> {
        for (h, m) in self.hi.iter_mut().zip(&self.range) {
            *h = t * m;
        }
        let data = BoxQpData {
            r: problem.moment_arms.as_slice(),
            band: &self.band,
            tau: &self.tau_shift,
            w: &self.w,
            inv_w: &self.inv_w,
            lo: &self.zeros,
            hi: &self.hi,
            w_res: self.settings.reserve_weight,
        };
        let it = self
            .qp
            .solve(&data, tol)
            .map_err(|e| LoadSharingError::NotConverged {
                solver: "fast min-max box QP",
                iterations: e.iterations,
                residual: e.residual,
            })?;
        self.t_evaluated = Some(t);
        // φ'(t) = 1/ε − Σ_U μᵢ ΔFᵢ and φ''(t) = Σ_U wᵢ ΔFᵢ² + vᵀ M⁻¹ v on this active set.
        let kappa = 1.0 / self.settings.min_max_regularization;
        let (slope, mut curvature, effort) = self
            .qp
            .capped_terms(&capped!(self, problem, kappa, true), &mut self.v);
        // At a bound that φ' pushes against the search stops here and needs no curvature.
        if pushed_to_bound(t, slope) {
            curvature = f64::NAN;
        } else if curvature > 0.0 {
            if !self.qp.factor(&data) {
                return Err(LoadSharingError::NotConverged {
                    solver: "fast min-max Newton matrix",
                    iterations: it,
                    residual: f64::INFINITY,
                });
            }
            self.y.copy_from_slice(&self.v);
            self.qp.solve_factored(&mut self.y);
            curvature += self.v.iter().zip(&self.y).map(|(a, b)| a * b).sum::<f64>();
        }
        Ok(EffortPoint {
            iterations: it,
            slope,
            curvature,
            effort,
        })
    }

    /// Warm-started Newton on (λ, t) together: the optimality conditions g(λ, t) = 0 (torque
    /// balance of the box QP with caps t·ΔF) and φ'(λ, t) = 0 are piecewise linear, with Jacobian
    /// [[−M, −v], [−vᵀ, h₀]] (h₀ = Σ_U wᵢΔFᵢ²), so on an unchanged active set one step is exact.
    /// Eliminating δλ = M⁻¹(g − v δt) leaves δt = (vᵀM⁻¹g − φ')/(h₀ + vᵀM⁻¹v). Returns the
    /// iterations and t if it converged within JOINT_STEPS, None to fall back to the safeguarded
    /// search (active-set changes, t leaving [0, 1]).
    fn joint_newton(&mut self, problem: &Problem, tol: &Tolerances, t0: f64) -> Option<(u32, f64)> {
        let kappa = 1.0 / self.settings.min_max_regularization;
        let mut t = t0;
        let mut stepped = false;
        for k in 0..JOINT_STEPS {
            for (h, m) in self.hi.iter_mut().zip(&self.range) {
                *h = t * m;
            }
            let data = BoxQpData {
                r: problem.moment_arms.as_slice(),
                band: &self.band,
                tau: &self.tau_shift,
                w: &self.w,
                inv_w: &self.inv_w,
                lo: &self.zeros,
                hi: &self.hi,
                w_res: self.settings.reserve_weight,
            };
            let step = if stepped { Some(&self.step[..]) } else { None };
            let g_norm = self.qp.evaluate_at(&data, step);
            let (slope, h0, _) = self
                .qp
                .capped_terms(&capped!(self, problem, kappa, false), &mut self.v);
            if !self.qp.factor(&data) {
                return None;
            }
            self.z.copy_from_slice(&self.v);
            self.qp.solve_factored(&mut self.z);
            let h = h0 + dot(&self.v, &self.z);
            let slope_tol = (EFFORT_SLOPE_TOLERANCE * kappa).max(EFFORT_RESOLUTION * h);
            if g_norm <= tol.torque && slope.abs() <= slope_tol {
                self.capped_memo = Some(h0);
                return Some((k + 1, t));
            }
            // A NaN curvature falls back too.
            if h.is_nan() || h <= 0.0 {
                return None;
            }
            // M⁻¹g only for a step: a converged point does not need it.
            self.y.copy_from_slice(self.qp.equality_residual());
            self.qp.solve_factored(&mut self.y);
            let dt = (dot(&self.v, &self.y) - slope) / h;
            let t_next = t + dt;
            if !(0.0..=1.0).contains(&t_next) {
                return None;
            }
            for ((s, y), z) in self.step.iter_mut().zip(&self.y).zip(&self.z) {
                *s = y - z * dt;
            }
            t = t_next;
            stepped = true;
        }
        None
    }

    /// Min–max: the effort level from [`Self::search_min_max`], then the canonical finish.
    fn solve_min_max(
        &mut self,
        problem: &Problem,
        tol: &Tolerances,
    ) -> Result<(u32, f64), LoadSharingError> {
        self.t_evaluated = None;
        self.capped_memo = None;
        let f_min = problem.f_min.as_slice();
        shifted_torque(
            problem.moment_arms.as_slice(),
            problem.tau.as_slice(),
            f_min,
            &mut self.tau_shift,
        );
        if self.defers_arm_check()
            && !arms_finite(problem.moment_arms.as_slice(), f_min, &self.tau_shift)
        {
            // The error `Problem::validate` names; Ok if finite values only overflowed.
            problem.validate(self.n_c, self.n_m)?;
        }
        let f_max = problem.f_max.as_slice();
        for ((dr, &hi), &lo) in self.range.iter_mut().zip(f_max).zip(f_min) {
            *dr = hi - lo;
        }
        if let Some((_, Level::Interior)) = self.t_last
            && let Some(t) = self.finish_from_working_set(problem, tol)
        {
            self.t_last = Some((t, Level::Interior));
            return Ok((1, t));
        }
        let (it, t, level) = self.search_min_max(problem, tol)?;
        let (more, t) = self.finish_min_max(problem, tol, t, level)?;
        self.t_last = Some((t, level));
        Ok((it + more, t))
    }

    /// The finish of [`Self::finish_min_max`] straight from the warm working set (the last
    /// solve's), without the joint Newton steps, when that set is still optimal: U its forces at
    /// the upper bound, t from the working set, the box QP's canonical answer at t, and then
    /// the checks that this answer is optimal — every force inside its box, the fixed forces'
    /// multipliers agreeing, φ'(t) within the joint Newton steps' tolerance, and the answer's
    /// own capped set U (the one [`Self::finish_min_max`] takes) giving v and h₀ to the bit.
    /// The answer is then a function of the problem and the working set alone, the one
    /// [`Self::finish_min_max`] computes from that working set (on which the joint Newton steps
    /// also end when it is optimal): warm and cold starts still agree bit for bit. Otherwise
    /// the warm λ is put back and None returned, for the search as before.
    fn finish_from_working_set(&mut self, problem: &Problem, tol: &Tolerances) -> Option<f64> {
        if !self.qp.is_warm() {
            return None;
        }
        let kappa = 1.0 / self.settings.min_max_regularization;
        self.lambda_start.copy_from_slice(self.qp.lambda());
        let h0 = self
            .qp
            .upper_terms(&capped!(self, problem, kappa, false), &mut self.v);
        let t = 'finish: {
            if h0.is_nan() || h0 <= 0.0 {
                break 'finish None;
            }
            let data = min_max_data!(self, problem);
            if !self.qp.factor(&data) {
                break 'finish None;
            }
            // The expressions of `finish_min_max`, so that t has the same bits.
            self.y.copy_from_slice(&self.tau_shift);
            self.qp.solve_factored(&mut self.y);
            self.z.copy_from_slice(&self.v);
            self.qp.solve_factored(&mut self.z);
            let h = dot(&self.v, &self.z) + h0;
            let t = (dot(&self.v, &self.y) - kappa) / h;
            if !(t > 0.0 && t < 1.0) {
                break 'finish None;
            }
            for (hi, m) in self.hi.iter_mut().zip(&self.range) {
                *hi = t * m;
            }
            self.snapshot.copy_from_slice(self.qp.state());
            let data = min_max_data!(self, problem);
            if !self.qp.polish_if_optimal(&data, tol) || self.snapshot != self.qp.state() {
                break 'finish None;
            }
            // `y` is free again: the answer's own capped terms.
            let (slope, h0_answer, _) = self
                .qp
                .capped_terms(&capped!(self, problem, kappa, false), &mut self.y);
            let slope_tol = (EFFORT_SLOPE_TOLERANCE * kappa).max(EFFORT_RESOLUTION * h);
            let same_u = h0_answer.to_bits() == h0.to_bits()
                && self
                    .y
                    .iter()
                    .zip(&self.v)
                    .all(|(a, b)| a.to_bits() == b.to_bits());
            (same_u && slope.abs() <= slope_tol).then_some(t)
        };
        if t.is_none() {
            self.qp.set_lambda(&self.lambda_start);
        }
        t
    }

    /// Recomputes t and the forces from the final working set alone, so that the answer does not
    /// depend on the search's path (warm and cold starts agree bit for bit). For an interior t the
    /// optimality conditions on the working set — capped U, lower L, free F — are linear:
    /// M λ + v t = τ' and vᵀλ − h₀ t = κ, so t = (vᵀM⁻¹τ' − κ)/(vᵀM⁻¹v + h₀); then the box QP is
    /// polished at that t from the same working set (one subproblem). Repeated if that changes
    /// the working set (round-off at a kink), at most three times.
    fn finish_min_max(
        &mut self,
        problem: &Problem,
        tol: &Tolerances,
        t: f64,
        level: Level,
    ) -> Result<(u32, f64), LoadSharingError> {
        let kappa = 1.0 / self.settings.min_max_regularization;
        let mut t = t;
        let mut iterations = 0;
        for _ in 0..3 {
            for (h, m) in self.hi.iter_mut().zip(&self.range) {
                *h = t * m;
            }
            if level == Level::Interior {
                // The joint Newton step that converged left v, M⁻¹v and h₀ of this very answer
                // and caps (same t): the same values recomputed would be the same bits.
                let memo = self.capped_memo.take();
                let h0 = match memo {
                    Some(h0) => h0,
                    None => {
                        self.qp
                            .capped_terms(&capped!(self, problem, kappa, false), &mut self.v)
                            .1
                    }
                };
                let data = min_max_data!(self, problem);
                if h0 > 0.0 && self.qp.factor(&data) {
                    self.y.copy_from_slice(&self.tau_shift);
                    self.qp.solve_factored(&mut self.y);
                    if memo.is_none() {
                        self.z.copy_from_slice(&self.v);
                        self.qp.solve_factored(&mut self.z);
                    }
                    let t_c = (dot(&self.v, &self.y) - kappa) / (dot(&self.v, &self.z) + h0);
                    if t_c.is_finite() {
                        t = t_c.clamp(0.0, 1.0);
                    }
                }
                for (h, m) in self.hi.iter_mut().zip(&self.range) {
                    *h = t * m;
                }
            }
            if level == Level::Fixed && self.t_evaluated == Some(t) && self.qp.is_polished() {
                // The search's last box QP, at this very t, is already polished: polishing it
                // again would reproduce it bit for bit, in one iteration.
                iterations += 1;
                break;
            }
            self.snapshot.copy_from_slice(self.qp.state());
            let data = min_max_data!(self, problem);
            iterations +=
                self.qp
                    .polish(&data, tol)
                    .map_err(|e| LoadSharingError::NotConverged {
                        solver: "fast min-max finish",
                        iterations: e.iterations,
                        residual: e.residual,
                    })?;
            if level == Level::Fixed || self.snapshot == self.qp.state() {
                break;
            }
        }
        Ok((iterations, t))
    }

    /// The safeguarded Newton search on t ∈ [0, 1]; returns total box-QP iterations and t.
    fn search_min_max(
        &mut self,
        problem: &Problem,
        tol: &Tolerances,
    ) -> Result<(u32, f64, Level), LoadSharingError> {
        let mut lo = End {
            t: 0.0,
            slope: None,
        };
        let mut hi = End {
            t: 1.0,
            slope: None,
        };
        let mut t = self.t_last.map_or(1.0, |(t, _)| t.clamp(0.0, 1.0));
        let mut iterations = 0;
        // Joint Newton only from an interior level: from a fixed one (t at a bound of [0, 1], or
        // no muscle capped) its first step leaves [0, 1] or has no curvature while the level
        // stays fixed, and the search below settles it at its first evaluation — as a cold start
        // does from t = 1.
        if let Some((_, Level::Interior)) = self.t_last {
            if let Some((it, t_opt)) = self.joint_newton(problem, tol, t) {
                return Ok((it, t_opt, Level::Interior));
            }
            iterations += JOINT_STEPS;
        }
        let mut last_moved: Option<bool> = None;
        for _ in 0..self.settings.max_iterations {
            let p = self.evaluate_effort(problem, t, tol)?;
            iterations += p.iterations;
            let slope = p.slope;
            // Converged when φ' vanishes, or when the Newton correction to t is below t's
            // resolution (where reserves dominate, φ'' is of order w_res and φ' is only known to
            // round-off), or at a bound of [0, 1] that φ' pushes against.
            let kappa = 1.0 / self.settings.min_max_regularization;
            if pushed_to_bound(t, slope) {
                return Ok((iterations, t, Level::Fixed));
            }
            if slope.abs() <= (EFFORT_SLOPE_TOLERANCE * kappa).max(EFFORT_RESOLUTION * p.curvature)
            {
                return Ok((iterations, t, Level::Interior));
            }
            let moved_hi = slope > 0.0;
            if moved_hi && p.curvature == 0.0 && p.effort <= lo.t {
                // No muscle capped: the box-QP solution, hence φ' = 1/ε > 0, is the same for every
                // level down to the largest effort reached, which the bracket reaches: that level
                // is optimal and the current solution is its solution.
                return Ok((iterations, p.effort.max(lo.t), Level::Fixed));
            }
            if moved_hi {
                // With no muscle capped the solution, hence φ' = 1/ε, is the same for every level
                // down to the largest effort reached.
                let t_hi = if p.curvature == 0.0 {
                    p.effort.clamp(lo.t, t)
                } else {
                    t
                };
                hi = End {
                    t: t_hi,
                    slope: Some(slope),
                };
            } else {
                lo = End {
                    t,
                    slope: Some(slope),
                };
            }
            if hi.t - lo.t <= EFFORT_RESOLUTION {
                return Ok((iterations, t, Level::Interior));
            }
            // Newton if it stays inside the bracket; else regula falsi, but bisection when the
            // same end moved twice running (regula falsi stalls on one side of a kink of φ', where
            // Newton from that side overshoots).
            let same_end = last_moved == Some(moved_hi);
            last_moved = Some(moved_hi);
            let newton = if p.curvature > 0.0 {
                t - slope / p.curvature
            } else {
                f64::NAN
            };
            let mid = 0.5 * (lo.t + hi.t);
            t = if newton > lo.t && newton < hi.t {
                newton
            } else if let (Some(sa), Some(sb)) = (lo.slope, hi.slope) {
                let secant = lo.t - sa * (hi.t - lo.t) / (sb - sa);
                if !same_end && secant > lo.t && secant < hi.t {
                    secant
                } else {
                    mid
                }
            } else if lo.slope.is_none() {
                lo.t
            } else {
                hi.t
            };
        }
        Err(LoadSharingError::NotConverged {
            solver: "fast min-max effort search",
            iterations: self.settings.max_iterations,
            residual: hi.t - lo.t,
        })
    }
}
