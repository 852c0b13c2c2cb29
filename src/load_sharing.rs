//! Load sharing: the muscle redundancy problem of one step (Michaud et al. 2023 eq. 1; Zhou et al.
//! §2.2), with reserve actuators so that every step is feasible.
//!
//! Given moment arms R (n_coord × n_muscle) (m), the required generalized forces τ (N·m) and the
//! force bounds F_min ≤ F ≤ F_max (N), find muscle forces F and reserve torques r with
//! `R·F + r = τ` minimising
//!
//! `J = ½ Σᵢ wᵢ Fᵢ² + ½ w_res Σⱼ rⱼ²`, or for min–max `J = t/ε + ½ Σᵢ wᵢ (Fᵢ − F_minᵢ)² + ½ w_res Σⱼ rⱼ²`,
//!
//! where the weights wᵢ encode the [`Criterion`] (normalised so that all criteria share one
//! scale and one reserve weight w_res; scaling J does not change the minimiser):
//!
//! | criterion | wᵢ | |
//! |---|---|---|
//! | [`Criterion::SumForceSquared`] | 1 / F̄0² | Σ F² (Michaud eq. 2); F̄0 the mean maximum isometric force |
//! | [`Criterion::SumEffortSquared`] | 1 / F_maxᵢ² | Σ (F/F_max)² |
//! | [`Criterion::FatigueWeighted`] | (ρᵢ/ρ_max)² / F̄0² | Σ (F·ρ)² (Michaud eq. 24), ρᵢ muscle i's fatigue rate |
//! | [`Criterion::MinMaxEffort`] | 1 / ΔFᵢ² | min t s.t. Fᵢ − F_minᵢ ≤ t·ΔFᵢ (Zhou), ΔFᵢ = F_maxᵢ − F_minᵢ |
//!
//! **Effort** is the fraction of a muscle's available force range in use, (F − F_min)/(F_max −
//! F_min). With a_min = 0 it is a/c, activation over fatigue capacity: Zhou's "force over maximum
//! attainable force after fatigue" for the active force. (Counting passive force as effort would
//! make a stretched, exhausted muscle sit at effort ≈ 1 and let every other muscle rise to it.)
//! The min–max criterion is an LP with many optimal force sets; the effort-squared term, weighted
//! ε = 10⁻³ (default) relative to t, picks the one with the least effort spread, which makes the
//! answer unique and continuous in time. (Weighting t by 1/ε rather than the squares by ε keeps
//! the muscle weights on the same scale as the other criteria's, which matters for round-off
//! when large reserves make the multipliers large.) ΔF and F_max in a weight are floored at
//! 10⁻⁶·F0ᵢ and a fatigue rate at 10⁻⁶·ρ_max so weights stay finite; both solvers see the same
//! weights.
//!
//! Reserves carry what the muscles cannot: with w_res large (default 10⁶ per (N·m)²) they carry a
//! negligible torque while the muscles suffice, and the unmet torque when they do not — Zhou's
//! switch to joint torques, made continuous. `λ = w_res·r` is the multiplier of the equality.
//!
//! Two solvers serve the same problem: [`FastSolver`] (a warm-started semismooth Newton method on
//! the n_coord-dimensional dual, finished when it stalls by a primal active-set method, and for
//! min–max a safeguarded Newton search on the effort level t over that box-QP solver) and
//! [`ClarabelSolver`], the interior-point reference. [`LoadSharing`] holds one of them, built once
//! per simulator; per step only values change and the fast solver allocates nothing. The fast
//! solver's answer is recomputed at the end from the final working set alone (and for min–max the
//! level t from it), so a warm start from the previous step and a cold start give bit-identical
//! results: warm starts carry no hidden history into a restored simulator state.
//!
//! Accuracy: the fast solver meets the KKT conditions ([`kkt`]) to ~1e-9 when the muscles suffice;
//! when the reserves carry large torques (λ ~ w_res·r large), the free muscles' forces follow from
//! a near-cancellation in Rᵀλ, and the problem fixes them only to ~1e-7 relative in double
//! precision. Clarabel (tolerance 1e-9) has accurate objectives but less accurate forces in flat
//! directions, and in that saturated regime much less (seen up to 0.13·F0 on random problems);
//! it also stops without a solution on rare extreme problems.

mod box_qp;
mod clarabel;
pub mod coordinate_rows;
mod dense;
mod fast;
pub mod kinetic_metric;
pub mod kkt;

pub use clarabel::ClarabelSolver;
pub use coordinate_rows::CoordinateSharing;
pub use fast::FastSolver;
pub use kinetic_metric::KineticMetric;

use nalgebra::{DMatrix, DVector};
use thiserror::Error;

/// Floor on F_max in effort weights, relative to the muscle's maximum isometric force.
const FORCE_FLOOR: f64 = 1e-6;
/// Floor on a fatigue rate in the fatigue-weighted criterion, relative to the largest rate.
const RATE_FLOOR: f64 = 1e-6;

/// Load-sharing criteria (docs/architecture.md, pipeline step 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// min max(F/F_max) (Zhou et al.)
    MinMaxEffort = 0,
    /// Σ F² (Michaud eq. 2)
    SumForceSquared = 1,
    /// Σ (F/F_max)²
    SumEffortSquared = 2,
    /// Σ (F·F_i)², fatigue-weighted (Michaud eq. 24)
    FatigueWeighted = 3,
}

crate::integer_codes!(Criterion: MinMaxEffort, SumForceSquared, SumEffortSquared, FatigueWeighted);

/// Errors of load sharing. Each names what was wrong and where.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LoadSharingError {
    /// A problem array has the wrong shape.
    #[error("load sharing: {what} is {got_rows}×{got_cols}, expected {rows}×{cols}")]
    Shape {
        /// Which array.
        what: &'static str,
        /// Rows found.
        got_rows: usize,
        /// Columns found.
        got_cols: usize,
        /// Rows expected.
        rows: usize,
        /// Columns expected.
        cols: usize,
    },
    /// A value is NaN or infinite.
    #[error("load sharing: {what}[{index}] = {value} is not finite")]
    NotFinite {
        /// Which array.
        what: &'static str,
        /// Flat index (column-major for the moment arms).
        index: usize,
        /// The value.
        value: f64,
    },
    /// Muscle bounds are not 0 ≤ F_min ≤ F_max.
    #[error(
        "load sharing: muscle {muscle} has bounds F_min = {f_min} N, F_max = {f_max} N (need 0 <= F_min <= F_max)"
    )]
    Bounds {
        /// Muscle index.
        muscle: usize,
        /// Lower bound (N).
        f_min: f64,
        /// Upper bound (N).
        f_max: f64,
    },
    /// A fatigue rate is negative, or all are zero, under the fatigue-weighted criterion.
    #[error(
        "load sharing: fatigue rates must be >= 0 with at least one > 0 (muscle {muscle}: {value} 1/s)"
    )]
    FatigueRate {
        /// Offending muscle (or 0 if all are zero).
        muscle: usize,
        /// Its rate (1/s).
        value: f64,
    },
    /// A setting is out of range.
    #[error("load sharing: setting {name} = {value} is out of range ({range})")]
    Setting {
        /// Setting name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        range: &'static str,
    },
    /// The fast solver did not reach the tolerance.
    #[error(
        "load sharing ({solver}): no convergence after {iterations} iterations, residual {residual:e}"
    )]
    NotConverged {
        /// Which part of the solver.
        solver: &'static str,
        /// Iterations used.
        iterations: u32,
        /// Residual left (equality residual in N·m, or the effort-level derivative).
        residual: f64,
    },
    /// Clarabel could not be set up or did not solve the problem.
    #[error("load sharing (Clarabel): {0}")]
    Clarabel(String),
    /// The inverse mass matrix of the reserves' metric is not positive definite.
    #[error("load sharing: kinetic metric: {0}")]
    Metric(String),
}

/// Which solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverKind {
    /// The dedicated warm-started dual Newton solver ([`FastSolver`]).
    Fast,
    /// The Clarabel interior-point reference ([`ClarabelSolver`]).
    Clarabel,
}

/// Settings fixed when a solver is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// The criterion.
    pub criterion: Criterion,
    /// Which solver.
    pub solver: SolverKind,
    /// Reserve weight w_res [1/(N·m)², objective units].
    pub reserve_weight: f64,
    /// ε: weight of the min–max criterion's tie-breaking effort-squared term relative to t (1).
    pub min_max_regularization: f64,
    /// Fast solver: tolerance of the equality residual relative to 1 + ‖τ‖∞, and of the
    /// stationarity (natural residual) relative to the mean maximum isometric force F̄0 (1).
    pub tolerance: f64,
    /// Fast solver: iterations allowed to the active-set method per box QP (the dual Newton phase
    /// takes at most 12 before it), and effort-level iterations for min–max.
    pub max_iterations: u32,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            criterion: Criterion::MinMaxEffort,
            solver: SolverKind::Fast,
            reserve_weight: 1e6,
            min_max_regularization: 1e-3,
            tolerance: 1e-10,
            max_iterations: 200,
        }
    }
}

impl Settings {
    /// Rejects settings out of range.
    pub fn validate(&self) -> Result<(), LoadSharingError> {
        let bad = |name, value, range| Err(LoadSharingError::Setting { name, value, range });
        if !(self.reserve_weight.is_finite() && self.reserve_weight > 0.0) {
            return bad("reserve_weight", self.reserve_weight, "(0, inf)");
        }
        let eps = self.min_max_regularization;
        if !(eps.is_finite() && eps > 0.0 && eps <= 1.0) {
            return bad("min_max_regularization", eps, "(0, 1]");
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0 && self.tolerance < 1e-2) {
            return bad("tolerance", self.tolerance, "(0, 0.01)");
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", 0.0, ">= 1");
        }
        Ok(())
    }
}

/// The values of one step's problem. Sized once; overwrite the values each step.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// Moment arms R, n_coord × n_muscle: generalized force per unit muscle force (m).
    pub moment_arms: DMatrix<f64>,
    /// Required generalized forces τ (N·m).
    pub tau: DVector<f64>,
    /// Lower force bounds F_min (N).
    pub f_min: DVector<f64>,
    /// Upper force bounds F_max (N).
    pub f_max: DVector<f64>,
    /// Fatigue rate ρᵢ per muscle (1/s) (weights of [`Criterion::FatigueWeighted`]).
    pub fatigue_rate: DVector<f64>,
}

impl Problem {
    /// A zero problem of this size (F_max = 0, fatigue rates 1).
    pub fn new(n_coord: usize, n_muscle: usize) -> Self {
        Problem {
            moment_arms: DMatrix::zeros(n_coord, n_muscle),
            tau: DVector::zeros(n_coord),
            f_min: DVector::zeros(n_muscle),
            f_max: DVector::zeros(n_muscle),
            fatigue_rate: DVector::from_element(n_muscle, 1.0),
        }
    }

    /// Number of coordinates (rows of R).
    pub fn n_coord(&self) -> usize {
        self.moment_arms.nrows()
    }

    /// Number of muscles (columns of R).
    pub fn n_muscle(&self) -> usize {
        self.moment_arms.ncols()
    }

    /// Checks shapes against (n_coord, n_muscle), finiteness, and 0 ≤ F_min ≤ F_max.
    pub fn validate(&self, n_coord: usize, n_muscle: usize) -> Result<(), LoadSharingError> {
        self.validate_shapes(n_coord, n_muscle)?;
        if all_finite(self.moment_arms.as_slice()) && self.other_values_hold() {
            return Ok(());
        }
        self.find_invalid_value()
    }

    /// [`Self::validate`] but for the finiteness of R, which the caller checks on a product
    /// that reads all of R anyway and, if that check fails, calls [`Self::validate`] for the
    /// error (so the errors, and which one comes first, stay those of [`Self::validate`]).
    pub(crate) fn validate_but_arm_values(
        &self,
        n_coord: usize,
        n_muscle: usize,
    ) -> Result<(), LoadSharingError> {
        self.validate_shapes(n_coord, n_muscle)?;
        if self.other_values_hold() {
            return Ok(());
        }
        self.find_invalid_value()
    }

    /// Whether τ and the fatigue rates are finite and the bounds hold, without a branch per
    /// value (see `all_finite` and `bounds_hold`): the fast path of [`Self::validate`].
    fn other_values_hold(&self) -> bool {
        all_finite(self.tau.as_slice())
            && all_finite(self.fatigue_rate.as_slice())
            && bounds_hold(self.f_min.as_slice(), self.f_max.as_slice())
    }

    fn validate_shapes(&self, n_coord: usize, n_muscle: usize) -> Result<(), LoadSharingError> {
        let shape = |what, m: (usize, usize), e: (usize, usize)| {
            if m == e {
                Ok(())
            } else {
                Err(LoadSharingError::Shape {
                    what,
                    got_rows: m.0,
                    got_cols: m.1,
                    rows: e.0,
                    cols: e.1,
                })
            }
        };
        shape("moment_arms", self.moment_arms.shape(), (n_coord, n_muscle))?;
        shape("tau", self.tau.shape(), (n_coord, 1))?;
        shape("f_min", self.f_min.shape(), (n_muscle, 1))?;
        shape("f_max", self.f_max.shape(), (n_muscle, 1))?;
        shape("fatigue_rate", self.fatigue_rate.shape(), (n_muscle, 1))
    }

    /// The first value that fails [`Self::validate`], in its order (finiteness array by array,
    /// then the bounds muscle by muscle); Ok if there is none (the fast path failed on an
    /// overflowing sum of finite values).
    fn find_invalid_value(&self) -> Result<(), LoadSharingError> {
        let (f_min, f_max) = (self.f_min.as_slice(), self.f_max.as_slice());
        let arrays = [
            ("moment_arms", self.moment_arms.as_slice()),
            ("tau", self.tau.as_slice()),
            ("f_min", f_min),
            ("f_max", f_max),
            ("fatigue_rate", self.fatigue_rate.as_slice()),
        ];
        for (what, values) in arrays {
            if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(LoadSharingError::NotFinite { what, index, value });
            }
        }
        for (i, (&lo, &hi)) in f_min.iter().zip(f_max).enumerate() {
            if !(lo >= 0.0 && lo <= hi) {
                return Err(LoadSharingError::Bounds {
                    muscle: i,
                    f_min: lo,
                    f_max: hi,
                });
            }
        }
        Ok(())
    }
}

/// Whether 0 ≤ F_minᵢ ≤ F_maxᵢ < ∞ for every muscle, that is both bounds finite and ordered (a
/// NaN fails every comparison): the checks of [`Problem::validate`] on the bounds, ANDed
/// without a branch per muscle.
fn bounds_hold(f_min: &[f64], f_max: &[f64]) -> bool {
    f_min.iter().zip(f_max).fold(true, |ok, (&lo, &hi)| {
        ok & (lo >= 0.0) & (lo <= hi) & (hi < f64::INFINITY)
    })
}

/// Whether every value is finite, or false (then [`Problem::validate`] searches for the
/// culprit): a NaN or ±∞ makes a sum NaN or infinite, and so does only an overflow of finite
/// values, which the search then clears. Eight independent partial sums let the compiler
/// vectorise the loop, and no branch per value is needed.
pub(crate) fn all_finite(values: &[f64]) -> bool {
    let mut acc = [0.0f64; 8];
    let (chunks, rest) = values.as_chunks::<8>();
    for chunk in chunks {
        for (a, x) in acc.iter_mut().zip(chunk) {
            *a += x;
        }
    }
    for x in rest {
        acc[0] += x;
    }
    acc.iter().sum::<f64>().is_finite()
}

/// The answer of one solve.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Muscle forces F (N).
    pub force: DVector<f64>,
    /// Reserve torques r = unmet generalized force (N·m).
    pub reserve: DVector<f64>,
    /// Equality multipliers λ (∂J/∂τ) [1/(N·m), objective units].
    pub multiplier: DVector<f64>,
    /// Largest effort maxᵢ (Fᵢ − F_minᵢ)/(F_maxᵢ − F_minᵢ) over muscles with a force range; for
    /// min–max the level t (1).
    pub effort: f64,
    /// Objective J at the solution (objective units).
    pub objective: f64,
    /// Iterations: dual Newton plus active-set iterations summed over box QPs (fast), or
    /// interior-point iterations (Clarabel).
    pub iterations: u32,
}

impl Solution {
    /// A zero solution of this size.
    pub fn new(n_coord: usize, n_muscle: usize) -> Self {
        Solution {
            force: DVector::zeros(n_muscle),
            reserve: DVector::zeros(n_coord),
            multiplier: DVector::zeros(n_coord),
            effort: 0.0,
            objective: 0.0,
            iterations: 0,
        }
    }
}

/// The weights wᵢ of ½ Σ wᵢ Fᵢ² for `criterion` (see the module table), into `w`.
///
/// `force_ref` is F̄0, `f0` the maximum isometric forces (for the F_max floor).
pub fn criterion_weights(
    criterion: Criterion,
    problem: &Problem,
    f0: &[f64],
    force_ref: f64,
    w: &mut [f64],
) -> Result<(), LoadSharingError> {
    let floor = |x: f64, i: usize| x.max(FORCE_FLOOR * f0[i]);
    match criterion {
        Criterion::SumForceSquared => w.fill(1.0 / (force_ref * force_ref)),
        Criterion::SumEffortSquared => {
            for (i, wi) in w.iter_mut().enumerate() {
                *wi = 1.0 / floor(problem.f_max[i], i).powi(2);
            }
        }
        Criterion::MinMaxEffort => {
            let bounds = problem
                .f_min
                .as_slice()
                .iter()
                .zip(problem.f_max.as_slice());
            for (i, (wi, (&lo, &hi))) in w.iter_mut().zip(bounds).enumerate() {
                *wi = 1.0 / floor(hi - lo, i).powi(2);
            }
        }
        Criterion::FatigueWeighted => {
            let rates = problem.fatigue_rate.as_slice();
            if let Some((muscle, &value)) = rates.iter().enumerate().find(|(_, r)| **r < 0.0) {
                return Err(LoadSharingError::FatigueRate { muscle, value });
            }
            let max = rates.iter().fold(0.0f64, |m, r| m.max(*r));
            if max <= 0.0 {
                return Err(LoadSharingError::FatigueRate {
                    muscle: 0,
                    value: max,
                });
            }
            for (wi, r) in w.iter_mut().zip(rates) {
                let rho = r.max(RATE_FLOOR * max) / max;
                *wi = rho * rho / (force_ref * force_ref);
            }
        }
    }
    Ok(())
}

/// Mean of the maximum isometric forces, checked: the force scale F̄0 of the criteria (N).
fn force_reference(f0: &[f64]) -> Result<f64, LoadSharingError> {
    if let Some(&value) = f0.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
        return Err(LoadSharingError::Setting {
            name: "max_isometric_force",
            value,
            range: "(0, inf) N for every muscle",
        });
    }
    if f0.is_empty() {
        return Err(LoadSharingError::Setting {
            name: "n_muscle",
            value: 0.0,
            range: ">= 1",
        });
    }
    Ok(f0.iter().sum::<f64>() / f0.len() as f64)
}

/// The solver a [`LoadSharing`] holds.
#[derive(Debug)]
enum Backend {
    Fast(Box<FastSolver>),
    Clarabel(Box<ClarabelSolver>),
}

/// One load-sharing solver per simulator: the problem values, the chosen solver and its answer.
///
/// ```
/// use aviator_neck::load_sharing::{LoadSharing, Settings};
/// let mut ls = LoadSharing::new(1, &[100.0, 100.0], Settings::default()).unwrap();
/// let p = ls.problem_mut();
/// p.moment_arms.copy_from_slice(&[0.02, 0.01]);
/// p.f_max.fill(100.0);
/// p.tau[0] = 1.0;
/// let s = ls.solve().unwrap();
/// assert!((0.02 * s.force[0] + 0.01 * s.force[1] + s.reserve[0] - 1.0).abs() < 1e-9);
/// ```
#[derive(Debug)]
pub struct LoadSharing {
    problem: Problem,
    backend: Backend,
    solution: Solution,
    f0: Vec<f64>,
    settings: Settings,
}

impl LoadSharing {
    /// Builds the solver for `n_coord` coordinates and muscles with maximum isometric forces
    /// `max_isometric_force` (N) (their number is n_muscle; they scale the criteria).
    pub fn new(
        n_coord: usize,
        max_isometric_force: &[f64],
        settings: Settings,
    ) -> Result<Self, LoadSharingError> {
        let n_muscle = max_isometric_force.len();
        let backend = Self::build(n_coord, max_isometric_force, &settings)?;
        Ok(LoadSharing {
            problem: Problem::new(n_coord, n_muscle),
            backend,
            solution: Solution::new(n_coord, n_muscle),
            f0: max_isometric_force.to_vec(),
            settings,
        })
    }

    fn build(n_coord: usize, f0: &[f64], settings: &Settings) -> Result<Backend, LoadSharingError> {
        Ok(match settings.solver {
            SolverKind::Fast => Backend::Fast(Box::new(FastSolver::new(n_coord, f0, *settings)?)),
            SolverKind::Clarabel => {
                Backend::Clarabel(Box::new(ClarabelSolver::new(n_coord, f0, *settings)?))
            }
        })
    }

    /// Switches solver (builds the new one now, so this allocates; steps after it do not).
    pub fn set_solver(&mut self, solver: SolverKind) -> Result<(), LoadSharingError> {
        if solver != self.settings.solver {
            let settings = Settings {
                solver,
                ..self.settings
            };
            self.backend = Self::build(self.problem.n_coord(), &self.f0, &settings)?;
            self.settings = settings;
        }
        Ok(())
    }

    /// The settings in force.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The problem values, to overwrite before [`Self::solve`].
    pub fn problem_mut(&mut self) -> &mut Problem {
        &mut self.problem
    }

    /// The problem values.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// Solves the current problem. On error the previous solution is kept and nothing is NaN.
    pub fn solve(&mut self) -> Result<&Solution, LoadSharingError> {
        match &mut self.backend {
            Backend::Fast(s) => s.solve(&self.problem, &mut self.solution)?,
            Backend::Clarabel(s) => s.solve(&self.problem, &mut self.solution)?,
        }
        Ok(&self.solution)
    }

    /// The last solution.
    pub fn solution(&self) -> &Solution {
        &self.solution
    }

    /// Forgets the fast solver's warm start (no effect on Clarabel, which always starts cold).
    pub fn reset_warm_start(&mut self) {
        if let Backend::Fast(s) = &mut self.backend {
            s.reset();
        }
    }
}

/// Largest effort maxᵢ (Fᵢ − F_minᵢ)/(F_maxᵢ − F_minᵢ) over muscles with a force range (1).
fn max_effort(force: &[f64], f_min: &[f64], f_max: &[f64]) -> f64 {
    let mut e = 0.0f64;
    for i in 0..force.len() {
        let range = f_max[i] - f_min[i];
        if range > 0.0 {
            e = e.max((force[i] - f_min[i]) / range);
        }
    }
    e
}

/// J = ½ Σ wᵢ (Fᵢ − cᵢ)² + ½ w_res ‖r‖² (+ t/ε), c = F_min for min–max (`t_cost` = t/ε given),
/// else 0.
fn objective(
    w: &[f64],
    force: &[f64],
    f_min: &[f64],
    w_res: f64,
    reserve: &[f64],
    t_cost: Option<f64>,
) -> f64 {
    let t = t_cost;
    let mut j = t.unwrap_or(0.0);
    for i in 0..force.len() {
        let x = if t.is_some() {
            force[i] - f_min[i]
        } else {
            force[i]
        };
        j += 0.5 * w[i] * x * x;
    }
    j + reserve.iter().map(|r| 0.5 * w_res * r * r).sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Finite values whose sum overflows fail the fast check but pass validation; a NaN or an
    /// infinity anywhere is named.
    #[test]
    fn validation_tells_overflowing_sums_from_values_that_are_not_finite() {
        let mut p = Problem::new(3, 20);
        p.f_max.fill(100.0);
        p.moment_arms.fill(1.5e308);
        assert!(!all_finite(p.moment_arms.as_slice()));
        assert_eq!(p.validate(3, 20), Ok(()));
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut q = p.clone();
            q.moment_arms[(2, 17)] = bad;
            match q.validate(3, 20) {
                Err(LoadSharingError::NotFinite { what, index, .. }) => {
                    assert_eq!((what, index), ("moment_arms", 17 * 3 + 2));
                }
                other => panic!("{bad}: {other:?}"),
            }
        }
    }

    /// The branch-free bounds check holds exactly when both bounds are finite and
    /// 0 ≤ F_min ≤ F_max, the checks the slow path makes one by one.
    #[test]
    fn bounds_hold_is_finite_and_ordered_bounds() {
        let values = [
            f64::NAN,
            f64::NEG_INFINITY,
            -1.0,
            -0.0,
            0.0,
            f64::MIN_POSITIVE,
            2.5,
            f64::MAX,
            f64::INFINITY,
        ];
        for lo in values {
            for hi in values {
                let expected = lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi;
                assert_eq!(bounds_hold(&[1.0, lo], &[2.0, hi]), expected, "{lo}, {hi}");
            }
        }
    }
}
