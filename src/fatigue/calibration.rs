//! Calibration of F, R and r of 3CCr to a series of maximal contractions, by least squares
//! (the approach of Frey-Law & Urban 2019 and Michaud et al. 2023 §2.6.1).
//!
//! Data: samples (time (s), measured force as a fraction of fresh MVC (1), phase). The phase
//! of a sample is what the subject did during the interval that ends at that sample: `work` is
//! a maximal effort (TL = 1), `rest` is TL = 0. The model, started rested at the first sample,
//! predicts the force of every later work sample as MA (force = MA × fresh F_max); rest samples
//! carry no information on force and enter no residual.
//!
//! The cost Σ (MA − measured)² is minimised over ln F, ln R and ln(r − 1) (so that F, R > 0 and
//! r ≥ 1) with argmin's Nelder–Mead simplex, restarted from its best point until it stops
//! improving. LD, LR and the rest rule are held at the values of the initial model. Data with
//! rest phases are needed to identify r (Frey-Law, Schaffer & Urban 2021: MVCs spread over the
//! task keep the fit robust; first-half-only MVCs bias F and R upwards).

use argmin::core::{CostFunction, Error as ArgminError, Executor, State};
use argmin::solver::neldermead::NelderMead;

use super::compartments::Compartments;
use super::error::{FatigueError, check_range};
use super::integrator::Law;
use super::profile::TargetProfile;
use super::three_cc::{MAX_RATE, MAX_REST_MULTIPLIER, ThreeCcr};

/// What the subject did during the interval ending at a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Maximal voluntary contraction (TL = 1).
    Work,
    /// Rest (TL = 0).
    Rest,
}

/// One measurement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MvcSample {
    /// Time (s).
    pub time: f64,
    /// Measured force as a fraction of the fresh MVC (1).
    pub force: f64,
    /// Phase of the interval ending here.
    pub phase: Phase,
}

/// Measured forces outside this range are rejected as malformed (1).
pub const FORCE_RANGE: (f64, f64) = (-0.5, 2.0);

/// A validated series of maximal contractions and rests.
#[derive(Debug, Clone, PartialEq)]
pub struct MvcSeries {
    samples: Vec<MvcSample>,
}

impl MvcSeries {
    /// Checks the samples: at least two, finite strictly increasing times, finite forces in
    /// [`FORCE_RANGE`], and at least one work sample after the first. Errors name the row
    /// (counting from 1).
    pub fn new(samples: Vec<MvcSample>) -> Result<Self, FatigueError> {
        for (i, s) in samples.iter().enumerate() {
            let bad = |reason: String| FatigueError::BadSeries { row: i + 1, reason };
            if !s.time.is_finite() {
                return Err(bad(format!(
                    "time = {} is not a finite number of seconds",
                    s.time
                )));
            }
            if i > 0 && s.time <= samples[i - 1].time {
                return Err(bad(format!(
                    "time = {} s does not increase (previous row has {} s)",
                    s.time,
                    samples[i - 1].time
                )));
            }
            check_range("force", s.force, FORCE_RANGE.0, FORCE_RANGE.1, "")
                .map_err(|e| bad(e.to_string()))?;
        }
        if samples.len() < 2 || !samples[1..].iter().any(|s| s.phase == Phase::Work) {
            return Err(FatigueError::BadSeries {
                row: samples.len().max(1),
                reason: "need at least one work sample after the first row".into(),
            });
        }
        Ok(MvcSeries { samples })
    }

    /// The samples.
    pub fn samples(&self) -> &[MvcSample] {
        &self.samples
    }

    /// Number of samples that enter the residuals (work samples after the first).
    pub fn residual_count(&self) -> usize {
        self.samples[1..]
            .iter()
            .filter(|s| s.phase == Phase::Work)
            .count()
    }

    /// The target profile implied by the phases: TL = 1 over work intervals, 0 over rest.
    pub fn target_profile(&self) -> Result<TargetProfile, FatigueError> {
        let rows = self
            .samples
            .windows(2)
            .map(|w| (w[0].time, target(w[1].phase)))
            .collect();
        TargetProfile::new(rows, self.samples[self.samples.len() - 1].time)
    }
}

fn target(phase: Phase) -> f64 {
    match phase {
        Phase::Work => 1.0,
        Phase::Rest => 0.0,
    }
}

/// The model's force (MA) at every sample, from rest at the first one.
pub fn predict(model: &ThreeCcr, series: &MvcSeries) -> Vec<f64> {
    let law = Law::Xia(model.law());
    let mut c = Compartments::RESTED;
    let mut out = Vec::with_capacity(series.samples.len());
    out.push(c.active());
    for w in series.samples.windows(2) {
        c = law.advance(
            c,
            target(w[1].phase),
            w[1].time - w[0].time,
            Default::default(),
        );
        out.push(c.active());
    }
    out
}

/// Sum of squared residuals over the work samples.
fn sum_of_squares(model: &ThreeCcr, series: &MvcSeries) -> f64 {
    predict(model, series)
        .iter()
        .zip(&series.samples)
        .skip(1)
        .filter(|(_, s)| s.phase == Phase::Work)
        .map(|(m, s)| (m - s.force).powi(2))
        .sum()
}

/// Options of [`calibrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationOptions {
    /// Initial guess of F, R, r; its LD, LR and rest rule are kept fixed.
    pub initial: ThreeCcr,
    /// Fit r as well (otherwise it stays at the initial value).
    pub fit_rest_multiplier: bool,
    /// Most Nelder–Mead iterations per run.
    pub max_iterations: u64,
}

impl Default for CalibrationOptions {
    /// Initial guess: Frey-Law et al. 2012's general F = 0.0097, R = 0.00091 1/s with r = 15
    /// (Looft & Frey-Law 2020), LD = LR = 10 1/s; r is fitted.
    fn default() -> Self {
        CalibrationOptions {
            initial: ThreeCcr::new(0.0097, 0.00091, 15.0),
            fit_rest_multiplier: true,
            max_iterations: 2000,
        }
    }
}

/// Result of [`calibrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calibration {
    /// The fitted model.
    pub model: ThreeCcr,
    /// Root-mean-square residual over the work samples [1 of fresh MVC].
    pub rmse: f64,
    /// Number of residuals.
    pub residuals: usize,
    /// Nelder–Mead iterations, all runs together.
    pub iterations: u64,
}

/// Minimises the cost of `problem()` from `theta` (whose cost is `cost`) with argmin's
/// Nelder–Mead simplex, restarted from the best point with a fresh simplex (steps of 0.7 in
/// every parameter, then 0.3) until a run improves the cost by less than 1e-9 relative, at most
/// 8 runs of at most `max_iterations` each: Nelder–Mead can stall on a collapsed simplex. Returns
/// the best parameters, their cost and the iterations used.
pub fn restarted_nelder_mead<P>(
    problem: impl Fn() -> P,
    mut theta: Vec<f64>,
    mut best: f64,
    max_iterations: u64,
) -> Result<(Vec<f64>, f64, u64), ArgminError>
where
    P: CostFunction<Param = Vec<f64>, Output = f64>,
{
    let mut iterations = 0;
    for run in 0..8 {
        let step = if run == 0 { 0.7 } else { 0.3 };
        let mut simplex = vec![theta.clone()];
        for k in 0..theta.len() {
            let mut v = theta.clone();
            v[k] += step;
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex).with_sd_tolerance((1e-10 * best).max(1e-20))?;
        let result = Executor::new(problem(), solver)
            .configure(|s| s.max_iters(max_iterations))
            .run()?;
        let state = result.state();
        iterations += state.get_iter();
        let cost = state.get_best_cost();
        let Some(p) = state.get_best_param() else {
            break;
        };
        let improved = cost < best * (1.0 - 1e-9);
        if cost <= best {
            best = cost;
            theta = p.clone();
        }
        if !improved {
            break;
        }
    }
    Ok((theta, best, iterations))
}

/// The cost over the unconstrained parameters θ = (ln F, ln R[, ln(r − 1)]).
struct Problem<'a> {
    series: &'a MvcSeries,
    base: ThreeCcr,
    fit_r: bool,
}

impl Problem<'_> {
    fn model(&self, theta: &[f64]) -> ThreeCcr {
        let mut m = self.base;
        m.base.fatigue_rate = theta[0].exp();
        m.base.recovery_rate = theta[1].exp();
        if self.fit_r {
            m.rest_multiplier = 1.0 + theta[2].exp();
        }
        m
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, theta: &Self::Param) -> Result<f64, ArgminError> {
        let m = self.model(theta);
        // Outside the valid parameter range the cost is huge, so the simplex turns back.
        if m.validate().is_err() || m.base.fatigue_rate < 1e-9 || m.base.recovery_rate < 1e-9 {
            return Ok(1e30);
        }
        Ok(sum_of_squares(&m, self.series))
    }
}

/// Fits F, R (and r) to `series` by least squares. Fails if the initial model is invalid.
pub fn calibrate(
    series: &MvcSeries,
    options: &CalibrationOptions,
) -> Result<Calibration, FatigueError> {
    let init = options.initial;
    init.validate()?;
    check_range(
        "initial fatigue_rate",
        init.base.fatigue_rate,
        1e-9,
        MAX_RATE,
        " 1/s",
    )?;
    check_range(
        "initial recovery_rate",
        init.base.recovery_rate,
        1e-9,
        MAX_RATE,
        " 1/s",
    )?;
    if options.fit_rest_multiplier {
        check_range(
            "initial rest_multiplier",
            init.rest_multiplier,
            1.0 + 1e-9,
            MAX_REST_MULTIPLIER,
            "",
        )?;
    }
    let problem = Problem {
        series,
        base: init,
        fit_r: options.fit_rest_multiplier,
    };
    let mut theta = vec![init.base.fatigue_rate.ln(), init.base.recovery_rate.ln()];
    if options.fit_rest_multiplier {
        theta.push((init.rest_multiplier - 1.0).ln());
    }
    let best = problem
        .cost(&theta)
        .map_err(|e| FatigueError::Calibration(e.to_string()))?;
    let (theta, _, iterations) = restarted_nelder_mead(
        || Problem {
            series,
            base: init,
            fit_r: options.fit_rest_multiplier,
        },
        theta,
        best,
        options.max_iterations,
    )
    .map_err(|e| FatigueError::Calibration(e.to_string()))?;
    let model = problem.model(&theta);
    let n = series.residual_count();
    Ok(Calibration {
        model,
        rmse: (sum_of_squares(&model, series) / n as f64).sqrt(),
        residuals: n,
        iterations,
    })
}
