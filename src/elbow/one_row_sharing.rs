//! Load sharing over one row (the elbow flexion moment) in closed form: the weighted least
//! squares of [`crate::load_sharing`], `½ Σ wᵢ Fᵢ² + ½ w_res r²` subject to `Σ Rᵢ Fᵢ + r = τ` and
//! `loᵢ ≤ Fᵢ ≤ hiᵢ`, for the criteria with fixed weights (Σ F², Σ (F/F_max)², eq. 24).
//!
//! With one multiplier λ the optimality conditions give every force at once:
//! `Fᵢ(λ) = clamp(λ Rᵢ / wᵢ, loᵢ, hiᵢ)` and `r = λ / w_res`, so λ is the root of
//! `g(λ) = Σ Rᵢ Fᵢ(λ) + λ / w_res − τ`, which is piecewise linear and strictly increasing
//! (each `Rᵢ Fᵢ(λ)` is non-decreasing whatever the sign of Rᵢ, and the reserve's term has slope
//! 1/w_res > 0). Between two consecutive breakpoints (where some λ Rᵢ/wᵢ meets a bound) the set
//! of muscles at a bound is fixed and g is a line, whose root is
//! `λ = (τ − Σ_bound Rᵢ cᵢ) / (Σ_free Rᵢ²/wᵢ + 1/w_res)`. The solve first tries the last
//! solve's set (in a hold it rarely changes): if that λ leaves every muscle where the set says,
//! it is the root. Otherwise it sorts the breakpoints, finds the piece where g changes sign by
//! bisection over them, and takes that piece's root. No iteration, no tolerance: the answer is
//! exact up to round-off, and a warm and a cold start agree (the root comes from the set alone).
//!
//! The general solver ([`LoadSharing`](crate::load_sharing::LoadSharing)) solves the same
//! problem with the same weights ([`criterion_weights`]); tests/elbow_one_row_sharing.rs checks
//! the two against each other.

use crate::load_sharing::{
    Criterion, LoadSharingError, Problem, Settings, Solution, criterion_weights,
};

/// Where a muscle sits at the solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Lower,
    Free,
    Upper,
}

/// The closed-form one-row solver: the problem's values, the last solution and its set.
#[derive(Debug, Clone)]
pub struct OneRowSharing {
    problem: Problem,
    solution: Solution,
    f0: Vec<f64>,
    force_ref: f64,
    settings: Settings,
    w: Vec<f64>,
    /// Rᵢ / wᵢ: Fᵢ = λ·slope when free (m/objective unit).
    slope: Vec<f64>,
    side: Vec<Side>,
    breakpoints: Vec<f64>,
}

impl OneRowSharing {
    /// The solver for muscles with maximum isometric forces `max_isometric_force` (N), > 0 (their
    /// mean scales the criteria as in [`crate::load_sharing`]), under `settings` (its criterion
    /// one of Σ F², Σ (F/F_max)² or the fatigue-weighted; min–max is not a least squares).
    pub fn new(max_isometric_force: &[f64], settings: Settings) -> Result<Self, LoadSharingError> {
        settings.validate()?;
        if settings.criterion == Criterion::MinMaxEffort {
            return Err(LoadSharingError::Setting {
                name: "criterion (one-row closed form)",
                value: f64::from(settings.criterion.code()),
                range: "a weighted least squares: Σ F², Σ (F/F_max)² or fatigue-weighted",
            });
        }
        let n = max_isometric_force.len();
        if n == 0 {
            return Err(LoadSharingError::Setting {
                name: "n_muscle",
                value: 0.0,
                range: ">= 1",
            });
        }
        if let Some(&value) = max_isometric_force
            .iter()
            .find(|f| !(f.is_finite() && **f > 0.0))
        {
            return Err(LoadSharingError::Setting {
                name: "max_isometric_force",
                value,
                range: "(0, inf) N for every muscle",
            });
        }
        Ok(OneRowSharing {
            problem: Problem::new(1, n),
            solution: Solution::new(1, n),
            f0: max_isometric_force.to_vec(),
            force_ref: max_isometric_force.iter().sum::<f64>() / n as f64,
            settings,
            w: vec![0.0; n],
            slope: vec![0.0; n],
            side: vec![Side::Free; n],
            breakpoints: Vec::with_capacity(2 * n),
        })
    }

    /// The settings.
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

    /// The last solution.
    pub fn solution(&self) -> &Solution {
        &self.solution
    }

    /// g(λ) + τ with each muscle placed by λ (the sum of the moments and the reserve's).
    fn moment_at(&self, lambda: f64) -> f64 {
        let p = &self.problem;
        let mut m = lambda / self.settings.reserve_weight;
        for i in 0..self.w.len() {
            let f = (lambda * self.slope[i]).clamp(p.f_min[i], p.f_max[i]);
            m += p.moment_arms[(0, i)] * f;
        }
        m
    }

    /// Places every muscle by λ into the set.
    fn classify(&mut self, lambda: f64) {
        let p = &self.problem;
        for (i, side) in self.side.iter_mut().enumerate() {
            let x = lambda * self.slope[i];
            *side = if x <= p.f_min[i] {
                Side::Lower
            } else if x >= p.f_max[i] {
                Side::Upper
            } else {
                Side::Free
            };
        }
    }

    /// The root of the line on which the present set holds.
    fn root_of_set(&self) -> f64 {
        let p = &self.problem;
        let mut rhs = p.tau[0];
        let mut slope = 1.0 / self.settings.reserve_weight;
        for (i, side) in self.side.iter().enumerate() {
            let r = p.moment_arms[(0, i)];
            match side {
                Side::Lower => rhs -= r * p.f_min[i],
                Side::Upper => rhs -= r * p.f_max[i],
                Side::Free => slope += r * self.slope[i],
            }
        }
        rhs / slope
    }

    /// Whether λ leaves every muscle where the set says (a bound counts for either side).
    fn set_holds(&self, lambda: f64) -> bool {
        let p = &self.problem;
        self.side.iter().enumerate().all(|(i, side)| {
            let x = lambda * self.slope[i];
            match side {
                Side::Lower => x <= p.f_min[i],
                Side::Upper => x >= p.f_max[i],
                Side::Free => p.f_min[i] <= x && x <= p.f_max[i],
            }
        })
    }

    /// Solves the present problem. On error the previous solution is kept.
    pub fn solve(&mut self) -> Result<&Solution, LoadSharingError> {
        let n = self.w.len();
        self.problem.validate(1, n)?;
        criterion_weights(
            self.settings.criterion,
            &self.problem,
            &self.f0,
            self.force_ref,
            &mut self.w,
        )?;
        for i in 0..n {
            self.slope[i] = self.problem.moment_arms[(0, i)] / self.w[i];
        }
        let tau = self.problem.tau[0];
        let mut iterations = 0;
        let mut lambda = self.root_of_set();
        if !self.set_holds(lambda) {
            // The piece where g changes sign: bisection over the sorted breakpoints.
            self.breakpoints.clear();
            for i in 0..n {
                let s = self.slope[i];
                if s != 0.0 {
                    self.breakpoints.push(self.problem.f_min[i] / s);
                    self.breakpoints.push(self.problem.f_max[i] / s);
                }
            }
            self.breakpoints.sort_unstable_by(f64::total_cmp);
            // The first breakpoint with g >= 0 (the root is at or below it).
            let (mut lo, mut hi) = (0, self.breakpoints.len());
            while lo < hi {
                let mid = (lo + hi) / 2;
                iterations += 1;
                if self.moment_at(self.breakpoints[mid]) >= tau {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            let b = &self.breakpoints;
            // A point inside the piece (b[lo-1], b[lo]), or beyond the first or last breakpoint.
            let inside = match (lo.checked_sub(1).map(|k| b[k]), b.get(lo)) {
                (Some(a), Some(&c)) => 0.5 * (a + c),
                (None, Some(&c)) => c - 1.0 - c.abs(),
                (Some(a), None) => a + 1.0 + a.abs(),
                (None, None) => 0.0,
            };
            self.classify(inside);
            lambda = self.root_of_set();
        }
        let p = &self.problem;
        let out = &mut self.solution;
        let mut objective = 0.0;
        let mut effort = 0.0f64;
        for i in 0..n {
            let f = match self.side[i] {
                Side::Lower => p.f_min[i],
                Side::Upper => p.f_max[i],
                Side::Free => lambda * self.slope[i],
            };
            out.force[i] = f;
            objective += 0.5 * self.w[i] * f * f;
            let range = p.f_max[i] - p.f_min[i];
            if range > 0.0 {
                effort = effort.max((f - p.f_min[i]) / range);
            }
        }
        let w_res = self.settings.reserve_weight;
        let reserve = lambda / w_res;
        out.reserve[0] = reserve;
        out.multiplier[0] = lambda;
        out.effort = effort;
        out.objective = objective + 0.5 * w_res * reserve * reserve;
        out.iterations = iterations;
        Ok(&self.solution)
    }
}
