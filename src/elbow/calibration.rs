//! Subject-specific calibration of the elbow models (Michaud et al. 2023 §2.4.2, §2.4.3, §2.6):
//!
//! * **k1** (eq. 14): the moment-arm scale that makes the actuator force extracted from MVCs at
//!   several elbow angles, F0 = Q*/(J_Flex·(f_L + f_PE)) (eq. 13; α = 0, isometric so f_V = 1),
//!   the same at every angle — the k1 minimising the standard deviation of the estimates. J_Flex
//!   and f_L + f_PE are the flexor actuators' means, Q* the measured moment less the extensors'
//!   passive moment (eqs. 10–11);
//! * **k2** (eqs. 15–16): max over the MVC samples of the measured moment over the model's
//!   maximum moment (eq. 9) at the MVC angle;
//! * **F, R, r** of 2M and 7M: the fatigue library's least-squares fit to the MVC decay
//!   ([`crate::fatigue::calibration`], tools feature);
//! * **14M**: φ = 1 − 0.9·%decay from the decay of the long MVC (eq. 22), group A fixed at the
//!   paper's F_A = 0.004, R_A = 0.01 1/s, r_A = 1, R_B = 0.001 1/s, and F_B, r_B fitted to the
//!   same MVC series with the muscle's force φ·MA_A + (1 − φ)·MA_B (§2.6.2.2; the paper prints
//!   neither, so they are fitted here as it did, by least squares) ([`fit_group_b`], tools).

use super::actuator::Actuator;
use super::arm::ElbowAtAngle;
use super::error::ElbowError;
use super::model::ElbowModel;

/// One isometric elbow-flexion MVC (a measured moment at an angle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PositionMvc {
    /// Elbow flexion (deg).
    pub angle_deg: f64,
    /// Trial number at this angle (1-based).
    pub trial: u32,
    /// Measured elbow flexion moment (N·m).
    pub moment: f64,
}

/// The flexor actuators' mean moment arm J_Flex (m), their mean f_L + f_PE (1), and the
/// extensors' passive moment J_Extᵀ·F_Ext,min (N·m) (eqs. 9–13).
pub fn flexor_means(actuators: &[Actuator]) -> Result<(f64, f64, f64), ElbowError> {
    let (mut arm, mut fl, mut n, mut ext) = (0.0, 0.0, 0usize, 0.0);
    for a in actuators {
        if a.is_flexor() {
            arm += a.moment_arm;
            fl += a.isometric_force_length()?;
            n += 1;
        } else {
            ext += a.moment_arm * a.bounds(1.0)?.passive;
        }
    }
    if n == 0 {
        return Err(ElbowError::Setting {
            name: "number of flexor actuators",
            value: 0.0,
            range: ">= 1",
        });
    }
    Ok((arm / n as f64, fl / n as f64, ext))
}

/// The actuator force of eq. 13 that `model` extracts from a measured `moment` (N·m) with its
/// actuators `actuators` at the MVC's angle (N).
pub fn actuator_force_estimate(actuators: &[Actuator], moment: f64) -> Result<f64, ElbowError> {
    let (arm, fl, ext) = flexor_means(actuators)?;
    Ok((moment - ext) / (arm * fl))
}

/// The moment (N·m) a subject whose flexor actuator has force `force` (N) produces with the
/// geometry of `actuators` (eq. 13 solved for Q): the inverse of [`actuator_force_estimate`].
pub fn moment_from_actuator_force(actuators: &[Actuator], force: f64) -> Result<f64, ElbowError> {
    let (arm, fl, ext) = flexor_means(actuators)?;
    Ok(force * arm * fl + ext)
}

/// Mean and standard deviation (population) of `v`.
pub fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// The actuator forces `model` (its k1 used, k2 ignored) extracts from `mvcs`, with
/// `muscles_at(angle_deg)` the seven uncalibrated muscles at each MVC's angle.
pub fn force_estimates(
    model: &ElbowModel,
    mvcs: &[PositionMvc],
    muscles_at: &mut dyn FnMut(f64) -> Result<Vec<Actuator>, ElbowError>,
) -> Result<Vec<f64>, ElbowError> {
    let mut m = model.clone();
    m.k2 = 1.0;
    mvcs.iter()
        .map(|x| actuator_force_estimate(&m.actuators(&muscles_at(x.angle_deg)?)?, x.moment))
        .collect()
}

/// Range searched for k1 (1).
pub const K1_RANGE: (f64, f64) = (0.3, 3.0);

/// k1 of eq. 14: minimises the standard deviation of [`force_estimates`] over `mvcs` (a grid
/// over [`K1_RANGE`], then golden-section search around the best grid point, to 1e-10).
pub fn calibrate_k1(
    model: &ElbowModel,
    mvcs: &[PositionMvc],
    muscles_at: &mut dyn FnMut(f64) -> Result<Vec<Actuator>, ElbowError>,
) -> Result<f64, ElbowError> {
    if mvcs.len() < 2 {
        return Err(ElbowError::Setting {
            name: "number of position MVCs",
            value: mvcs.len() as f64,
            range: ">= 2",
        });
    }
    // The geometry at each angle once; only k1 changes in the search.
    let muscles: Vec<Vec<Actuator>> = mvcs
        .iter()
        .map(|x| muscles_at(x.angle_deg))
        .collect::<Result<_, _>>()?;
    let sd = |k1: f64| -> Result<f64, ElbowError> {
        let mut m = model.clone();
        m.k1 = k1;
        m.k2 = 1.0;
        let est = mvcs
            .iter()
            .zip(&muscles)
            .map(|(x, mu)| actuator_force_estimate(&m.actuators(mu)?, x.moment))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(mean_sd(&est).1)
    };
    let steps = 270;
    let h = (K1_RANGE.1 - K1_RANGE.0) / steps as f64;
    let (mut best, mut best_sd) = (K1_RANGE.0, f64::INFINITY);
    for i in 0..=steps {
        let k = K1_RANGE.0 + h * i as f64;
        let s = sd(k)?;
        if s < best_sd {
            (best, best_sd) = (k, s);
        }
    }
    let (mut a, mut b) = ((best - h).max(K1_RANGE.0), (best + h).min(K1_RANGE.1));
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (sd(c)?, sd(d)?);
    while b - a > 1e-10 {
        if fc < fd {
            (b, d, fd) = (d, c, fc);
            c = b - g * (b - a);
            fc = sd(c)?;
        } else {
            (a, c, fc) = (c, d, fd);
            d = a + g * (b - a);
            fd = sd(d)?;
        }
    }
    Ok(0.5 * (a + b))
}

/// k2 of eqs. 15–16: the largest measured moment over `moments` (N·m) divided by the maximum
/// moment (eq. 9) of `model` (its k1, k2 = 1) with `muscles`, the seven muscles at the MVC angle.
pub fn calibrate_k2(
    model: &ElbowModel,
    muscles: &[Actuator],
    moments: &[f64],
) -> Result<f64, ElbowError> {
    let mut m = model.clone();
    m.k2 = 1.0;
    let q_max = ElbowAtAngle::mvc(&m.actuators(muscles)?)?;
    let peak = moments.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !(peak > 0.0 && q_max > 0.0) {
        return Err(ElbowError::Setting {
            name: "largest measured MVC moment (N·m)",
            value: peak,
            range: "(0, inf), with a model able to flex",
        });
    }
    Ok(peak / q_max)
}

#[cfg(feature = "tools")]
pub use fit::{GroupBFit, fit_group_b, predict_split};

#[cfg(feature = "tools")]
mod fit {
    use argmin::core::{CostFunction, Error as ArgminError};

    use super::ElbowError;
    use crate::fatigue::calibration::{MvcSeries, Phase, restarted_nelder_mead};
    use crate::fatigue::{FatigueError, FatigueModel, FibreSplit, MuscleFatigue, ThreeCcr};

    /// The force (fraction of fresh MVC) of a fibre-split muscle at every sample of `series`,
    /// maximal effort in work intervals and rest otherwise, from rest at the first sample.
    pub fn predict_split(split: &FibreSplit, series: &MvcSeries) -> Result<Vec<f64>, FatigueError> {
        let model = FatigueModel::FibreSplit(*split);
        let mut m = MuscleFatigue::rested(&model);
        let s = series.samples();
        let mut out = Vec::with_capacity(s.len());
        out.push(m.active());
        for w in s.windows(2) {
            let tl = if w[1].phase == Phase::Work { 1.0 } else { 0.0 };
            m.step(&model, tl, w[1].time - w[0].time)?;
            out.push(m.active());
        }
        Ok(out)
    }

    fn cost(split: &FibreSplit, series: &MvcSeries) -> f64 {
        let Ok(p) = predict_split(split, series) else {
            return 1e30;
        };
        p.iter()
            .zip(series.samples())
            .skip(1)
            .filter(|(_, s)| s.phase == Phase::Work)
            .map(|(m, s)| (m - s.force).powi(2))
            .sum()
    }

    /// Group B's fitted parameters.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct GroupBFit {
        /// The split with group B's F_B and r_B fitted.
        pub split: FibreSplit,
        /// Root-mean-square residual over the work samples (1 of fresh MVC).
        pub rmse: f64,
    }

    struct Problem<'a> {
        series: &'a MvcSeries,
        base: FibreSplit,
    }

    impl Problem<'_> {
        fn split(&self, theta: &[f64]) -> FibreSplit {
            let mut s = self.base;
            s.group_b.base.fatigue_rate = theta[0].exp();
            s.group_b.rest_multiplier = 1.0 + theta[1].exp();
            s
        }
    }

    impl CostFunction for Problem<'_> {
        type Param = Vec<f64>;
        type Output = f64;
        fn cost(&self, theta: &Self::Param) -> Result<f64, ArgminError> {
            let s = self.split(theta);
            if s.validate().is_err() {
                return Ok(1e30);
            }
            Ok(cost(&s, self.series))
        }
    }

    /// F_B and r_B of group B fitted to `series` by least squares (Nelder–Mead over ln F_B and
    /// ln(r_B − 1), restarted until it stops improving), φ, group A and R_B held at `initial`'s.
    pub fn fit_group_b(initial: &FibreSplit, series: &MvcSeries) -> Result<GroupBFit, ElbowError> {
        initial.validate()?;
        let g: ThreeCcr = initial.group_b;
        let theta = vec![
            g.base.fatigue_rate.max(1e-6).ln(),
            (g.rest_multiplier - 1.0).max(1e-3).ln(),
        ];
        let problem = Problem {
            series,
            base: *initial,
        };
        let calib = |e: ArgminError| ElbowError::Fatigue(FatigueError::Calibration(e.to_string()));
        let best = problem.cost(&theta).map_err(calib)?;
        let make = || Problem {
            series,
            base: *initial,
        };
        let (theta, _, _) = restarted_nelder_mead(make, theta, best, 2000).map_err(calib)?;
        let split = problem.split(&theta);
        let n = series.residual_count() as f64;
        Ok(GroupBFit {
            split,
            rmse: (cost(&split, series) / n).sqrt(),
        })
    }
}
