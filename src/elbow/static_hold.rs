//! The static hold of Michaud et al. 2023 (§2.1.3, Fig. 5): at each step, force bounds with each
//! muscle's 3CCr capacity (eq. 21), static optimisation over the one elbow row (eq. 1), the
//! activation from the force (eq. 8), then the fatigue compartments advanced over the step with
//! that activation as the target load — the previous step's activations set this step's TL, as
//! in the paper. Failure: the available maximum elbow flexion moment falls below the required
//! moment (§3.1).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use super::actuator::Actuator;
use super::error::ElbowError;
use super::one_row_sharing::OneRowSharing;
use crate::fatigue::{FatigueModel, FixedStepFatigue, MuscleFatigue};
use crate::load_sharing::{Criterion, LoadSharing, LoadSharingError, Problem, Settings, Solution};
use crate::muscle::hill::ForceBounds;

/// How the hold is run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoldSettings {
    /// Step (s), in (0, 1].
    pub dt: f64,
    /// Longest hold simulated if failure does not come first (s).
    pub max_time: f64,
    /// Load-sharing criterion (the paper's eq. 2, Σ F², for 2M and 7M; eq. 24 for 14M).
    pub criterion: Criterion,
}

/// One step of the hold, before the fatigue update of that step.
#[derive(Debug, Clone, PartialEq)]
pub struct HoldSample {
    /// Time since the dumbbell was taken (s).
    pub time: f64,
    /// Required elbow moment (N·m).
    pub required: f64,
    /// Available maximum elbow flexion moment (N·m).
    pub available: f64,
    /// Muscle forces from load sharing (N).
    pub force: Vec<f64>,
    /// Moment the reserve actuator carries (N·m) (non-zero only once the muscles cannot).
    pub reserve: f64,
    /// Activations (1), relative to the fresh muscle.
    pub activation: Vec<f64>,
    /// Active, resting, fatigued fractions MA, MR, MF per muscle (1).
    pub compartments: Vec<[f64; 3]>,
}

/// A whole hold.
#[derive(Debug, Clone, PartialEq)]
pub struct HoldRun {
    /// Every step, the failing one last when failure came.
    pub samples: Vec<HoldSample>,
    /// First sample time at which the available moment is below the required one (s).
    pub failure_time: Option<f64>,
}

impl HoldRun {
    /// The run as CSV: time (s), required, available and reserve moments (N·m), then each
    /// actuator's force (N), activation, MA, MR and MF (1), under `names`' headings.
    pub fn write_csv(&self, names: &[String], path: &Path) -> std::io::Result<()> {
        let mut out = BufWriter::new(File::create(path)?);
        write!(out, "time_s,required_Nm,available_Nm,reserve_Nm")?;
        for n in names {
            write!(out, ",{n}_force_N,{n}_activation,{n}_MA,{n}_MR,{n}_MF")?;
        }
        writeln!(out)?;
        for s in &self.samples {
            write!(
                out,
                "{:.3},{:.6},{:.6},{:.6}",
                s.time, s.required, s.available, s.reserve
            )?;
            for i in 0..names.len() {
                let [ma, mr, mf] = s.compartments[i];
                write!(
                    out,
                    ",{:.6},{:.6},{:.6},{:.6},{:.6}",
                    s.force[i], s.activation[i], ma, mr, mf
                )?;
            }
            writeln!(out)?;
        }
        out.flush()
    }
}

/// Available maximum elbow flexion moment (N·m): flexors at their F_max, extensors at their
/// passive force (no co-contraction, the paper's eq. 9).
pub fn available_moment(actuators: &[Actuator], bounds: &[ForceBounds]) -> f64 {
    actuators
        .iter()
        .zip(bounds)
        .map(|(a, b)| a.moment_arm * if a.is_flexor() { b.f_max } else { b.passive })
        .sum()
}

/// `fresh` (the bounds of `actuator` at capacity 1) at fatigue capacity `capacity` (1), in
/// [0, 1]: eqs. 6 and 21 as `HillMuscle::force_bounds` assembles them, without the curves again
/// (the same numbers, bit for bit).
fn with_capacity(
    fresh: &ForceBounds,
    actuator: &Actuator,
    capacity: f64,
) -> Result<ForceBounds, ElbowError> {
    if !(0.0..=1.0).contains(&capacity) {
        return Err(ElbowError::Setting {
            name: "fatigue capacity",
            value: capacity,
            range: "[0, 1]",
        });
    }
    let a_low = actuator.hill.minimum_activation.min(capacity);
    Ok(ForceBounds {
        active_max: fresh.active_max,
        passive: fresh.passive,
        f_min: fresh.passive + a_low * fresh.active_max,
        f_max: fresh.passive + capacity * fresh.active_max,
    })
}

/// The fatigue rate F of a 3CC/3CCr model (1/s), the weight of the paper's eq. 24 (1 otherwise).
pub fn fatigue_rate(model: &FatigueModel) -> f64 {
    match model {
        FatigueModel::ThreeCc(p) => p.fatigue_rate,
        FatigueModel::ThreeCcr(p) => p.base.fatigue_rate,
        _ => 1.0,
    }
}

/// The elbow row's load sharing: the closed form ([`OneRowSharing`]) for the least-squares
/// criteria, the general solver for min–max.
#[derive(Debug)]
pub enum ElbowSharing {
    /// Σ F², Σ (F/F_max)², eq. 24: the closed form.
    OneRow(OneRowSharing),
    /// Min–max effort: the general solver.
    General(LoadSharing),
}

impl ElbowSharing {
    /// The problem values, to overwrite before [`Self::solve`].
    pub fn problem_mut(&mut self) -> &mut Problem {
        match self {
            ElbowSharing::OneRow(s) => s.problem_mut(),
            ElbowSharing::General(s) => s.problem_mut(),
        }
    }

    /// Solves the present problem.
    pub fn solve(&mut self) -> Result<&Solution, LoadSharingError> {
        match self {
            ElbowSharing::OneRow(s) => s.solve(),
            ElbowSharing::General(s) => s.solve(),
        }
    }
}

/// The one-row load-sharing problem (the elbow flexion moment) of `actuators` under `criterion`,
/// each actuator's fatigue rate from `fatigue` as its weight in eq. 24; moment arms and the
/// required moment are the caller's to set.
pub fn elbow_sharing(
    actuators: &[Actuator],
    fatigue: &[FatigueModel],
    criterion: Criterion,
) -> Result<ElbowSharing, ElbowError> {
    let f0: Vec<f64> = actuators
        .iter()
        .map(|a| a.hill.max_isometric_force)
        .collect();
    let settings = Settings {
        criterion,
        ..Settings::default()
    };
    let mut sharing = if criterion == Criterion::MinMaxEffort {
        ElbowSharing::General(LoadSharing::new(1, &f0, settings)?)
    } else {
        ElbowSharing::OneRow(OneRowSharing::new(&f0, settings)?)
    };
    for (i, m) in fatigue.iter().enumerate() {
        sharing.problem_mut().fatigue_rate[i] = fatigue_rate(m);
    }
    Ok(sharing)
}

/// Holds `required` (N·m) of elbow flexion moment with `actuators`, actuator i fatiguing by
/// `fatigue[i]`, until failure or `settings.max_time`.
pub fn static_hold(
    actuators: &[Actuator],
    fatigue: &[FatigueModel],
    required: f64,
    settings: &HoldSettings,
) -> Result<HoldRun, ElbowError> {
    let bad = |name, value, range| Err(ElbowError::Setting { name, value, range });
    if !(settings.dt > 0.0 && settings.dt <= 1.0) {
        return bad("dt (s)", settings.dt, "(0, 1]");
    }
    if !(settings.max_time.is_finite() && settings.max_time > 0.0) {
        return bad("max_time (s)", settings.max_time, "(0, inf)");
    }
    if !(required.is_finite() && required > 0.0) {
        return bad("required elbow flexion moment (N·m)", required, "(0, inf)");
    }
    if actuators.is_empty() {
        return bad("number of actuators", 0.0, ">= 1");
    }
    if fatigue.len() != actuators.len() {
        return bad(
            "number of fatigue models",
            fatigue.len() as f64,
            "one per actuator",
        );
    }
    for m in fatigue {
        m.validate()?;
    }
    let models = fatigue;
    let n = actuators.len();
    let mut sharing = elbow_sharing(actuators, models, settings.criterion)?;
    {
        let p = sharing.problem_mut();
        for (i, a) in actuators.iter().enumerate() {
            p.moment_arms[(0, i)] = a.moment_arm;
        }
        p.tau[0] = required;
    }
    let mut fatigue: Vec<MuscleFatigue> = models.iter().map(MuscleFatigue::rested).collect();
    // Every step has the same length: the exact step's propagators once per regime, not per
    // step (the same numbers, bit for bit).
    let fixed = models
        .iter()
        .map(|m| FixedStepFatigue::new(*m, settings.dt))
        .collect::<Result<Vec<_>, _>>()?;
    // The length and speed are fixed: f_L, f_V and f_PE are the fresh bounds', and only the
    // capacity changes from step to step.
    let fresh = actuators
        .iter()
        .map(|a| a.bounds(1.0))
        .collect::<Result<Vec<_>, _>>()?;
    let mut bounds = vec![ForceBounds::default(); n];
    let mut samples = Vec::new();
    let mut step = 0u64;
    loop {
        let time = step as f64 * settings.dt;
        for (((b, f), a), m) in bounds.iter_mut().zip(&fresh).zip(actuators).zip(&fatigue) {
            *b = with_capacity(f, a, m.capacity().clamp(0.0, 1.0))?;
        }
        let available = available_moment(actuators, &bounds);
        let p = sharing.problem_mut();
        for (i, b) in bounds.iter().enumerate() {
            // a = 0 is allowed, as in the paper's eq. 6 (F_min is the passive force).
            p.f_min[i] = b.passive;
            p.f_max[i] = b.f_max;
        }
        let solution = sharing.solve()?;
        let force: Vec<f64> = solution.force.iter().copied().collect();
        let activation: Vec<f64> = bounds
            .iter()
            .zip(&force)
            .map(|(b, &f)| b.activation(f))
            .collect();
        samples.push(HoldSample {
            time,
            required,
            available,
            reserve: solution.reserve[0],
            compartments: fatigue
                .iter()
                .map(|m| [m.active(), m.resting(), m.fatigued()])
                .collect(),
            force,
            activation,
        });
        if available < required {
            return Ok(HoldRun {
                samples,
                failure_time: Some(time),
            });
        }
        if time >= settings.max_time {
            return Ok(HoldRun {
                samples,
                failure_time: None,
            });
        }
        let last = samples.last().map(|s| &s.activation);
        for ((m, f), &a) in fatigue
            .iter_mut()
            .zip(&fixed)
            .zip(last.into_iter().flatten())
        {
            m.step_fixed(f, a)?;
        }
        step += 1;
    }
}
