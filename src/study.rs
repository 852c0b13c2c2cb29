//! The aviator study as one function: a configuration (simulator parameters, G profile,
//! duration) in, the metrics of Zhou et al.'s findings out. The findings tests, the sensitivity
//! table of `docs/study.md` and sweeps all call [`run_study`], so they measure the same things.
//!
//! The run goes through the simulation core (the FMU's main job runs the same pipeline through
//! the FMI layer; `tests/fmi_cosim.rs` checks that both give the same numbers). The metrics,
//! Zhou et al. §4 in order:
//!
//! * (a) C7–T1 compression against +Gz: least-squares slope and intercept and the correlation;
//! * (b) the net intersegmental flexion–extension moment at C7–T1 per +Gz (slope through the
//!   samples), whose sign and size the postures are compared by;
//! * (c) the share of the muscle force in the posterior (extensor) muscles, time-averaged;
//! * (d) the fatigued fraction MF at the end, mean and largest over the muscles;
//! * (e) the correlation of the activation pattern (all muscles) at the end with that at 1 s,
//!   and the load factors at those two times (the comparison is meant at equal G);
//! * extra 1: when the posture is first lost, whether it is held at the end, and the largest
//!   unmet torque over the last 10 s;
//! * extra 2: how the compression differs among the levels at high G (G ≥ 6): the spread
//!   (max − min)/mean over the 8 levels and the ratio of the skull–C1 compression to C7–T1's,
//!   both averaged over those samples.

use nalgebra::Vector3;

use crate::inspect::{Gravity, Inspector, Request};
use crate::model::Model;
use crate::scenario::GProfile;
use crate::sim::{CERVICAL_LEVELS, Inputs, Outputs, Parameters, SimError, Simulator};

/// One run of the study.
#[derive(Debug, Clone)]
pub struct StudyConfig {
    /// Simulator parameters (posture preset, helmet, fatigue, criterion, coupling, …).
    pub params: Parameters,
    /// The +Gz profile, sampled and held over each sample interval.
    pub profile: GProfile,
    /// Simulated time (s).
    pub duration: f64,
    /// Interval between samples of the metrics (s).
    pub sample_interval: f64,
}

/// What [`run_study`] measures (see the module documentation). Serialized (as by
/// `aviator-neck study --json`) with these field names.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct StudyMetrics {
    /// (a) Slope of the C7–T1 compression against +Gz (N/g).
    pub compression_per_g: f64,
    /// (a) Its intercept (N).
    pub compression_intercept: f64,
    /// (a) Correlation of the C7–T1 compression with +Gz (1).
    pub compression_correlation: f64,
    /// Largest C7–T1 compression (N).
    pub compression_peak: f64,
    /// (b) Slope of the C7–T1 net flexion–extension moment against +Gz, extension positive
    /// (N·m/g).
    pub net_moment_per_g: f64,
    /// (b) The C7–T1 net moment at the largest +Gz of the run, extension positive (N·m).
    pub net_moment_at_peak_g: f64,
    /// (c) Share of the muscle force carried by the posterior (extensor) muscles (1).
    pub posterior_force_share: f64,
    /// (c) Mean activation of the posterior muscles over the run (1).
    pub posterior_activation: f64,
    /// (c) Mean activation of the anterior muscles over the run (1).
    pub anterior_activation: f64,
    /// (d) Mean fatigued fraction MF over the muscles at the end (1).
    pub mean_fatigue_end: f64,
    /// (d) Largest MF at the end (1).
    pub max_fatigue_end: f64,
    /// (e) Correlation of the activations at the end with those at 1 s (1).
    pub activation_pattern_correlation: f64,
    /// (e) The +Gz at 1 s and at the end (g).
    pub gz_compared: [f64; 2],
    /// Extra 1: when `posture_held` first turned false (s), if it did.
    pub posture_first_lost: Option<f64>,
    /// Extra 1: whether the posture is held at the end.
    pub posture_held_at_end: bool,
    /// Extra 1: largest unmet torque over the last 10 s (N·m).
    pub unmet_end: f64,
    /// Extra 2: (max − min)/mean of the compression over the 8 levels at G ≥ 6 (1).
    pub level_compression_spread: f64,
    /// Extra 2: skull–C1 over C7–T1 compression at G ≥ 6 (1).
    pub superior_compression_ratio: f64,
}

/// Which muscles are posterior: a positive moment arm about the summed head-pitch coordinates
/// (`pitch1` + `pitch2`, extension positive) at the neck model's default pose.
pub fn posterior_muscles(neck: &Model) -> Result<Vec<bool>, SimError> {
    let err = |e: crate::inspect::InspectError| SimError::Model(format!("muscle groups: {e}"));
    let mut inspector = Inspector::new(neck.clone()).map_err(err)?;
    let report = inspector
        .inspect(&Request {
            pose: Vec::new(),
            speed: Vec::new(),
            acceleration: Vec::new(),
            gravity: Gravity::default(),
            static_optimization: None,
        })
        .map_err(err)?;
    Ok(report
        .muscles
        .iter()
        .map(|m| {
            let arm = |c: &str| m.moment_arm.get(c).copied().unwrap_or(0.0);
            arm("pitch1") + arm("pitch2") > 0.0
        })
        .collect())
}

/// Least-squares slope, intercept and correlation of `y` on `x`.
fn regression(x: &[f64], y: &[f64]) -> (f64, f64, f64) {
    let n = x.len().max(1) as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
        sxy += (a - mx) * (b - my);
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { f64::NAN };
    (slope, my - slope * mx, sxy / (sxx * syy).sqrt())
}

/// Runs `config` on the neck model `neck` and measures it; `on_sample` sees every sample
/// (time in s, +Gz in g, the outputs), e.g. to write a CSV.
pub fn run_study(
    neck: &Model,
    config: &StudyConfig,
    mut on_sample: impl FnMut(f64, f64, &Outputs),
) -> Result<StudyMetrics, SimError> {
    let h = config.sample_interval;
    if !(h.is_finite() && h > 0.0 && config.duration >= 1.0) {
        return Err(SimError::Model(format!(
            "study: sample_interval = {h} s must be positive and duration = {} s at least 1 s",
            config.duration
        )));
    }
    let posterior = posterior_muscles(neck)?;
    let mut sim = Simulator::new(neck.clone(), config.params, 0.0)?;
    let n = (config.duration / h).round() as usize;
    let k_one = (1.0 / h).round() as usize;
    let (mut gz, mut compression, mut net_moment) = (Vec::new(), Vec::new(), Vec::new());
    let (mut f_post, mut f_all, mut a_post, mut a_ant) = (0.0, 0.0, 0.0, 0.0);
    let n_post = posterior.iter().filter(|&&p| p).count().max(1) as f64;
    let n_ant = (posterior.len() as f64 - n_post).max(1.0);
    let (mut spread, mut ratio, mut high) = (0.0, 0.0, 0usize);
    let mut activation_one = Vec::new();
    let mut first_lost = None;
    let mut unmet_end: f64 = 0.0;
    for k in 0..=n {
        let t = k as f64 * h;
        if k > 0 {
            let t0 = t - h;
            let inputs = Inputs {
                load_factor: Vector3::new(0.0, 0.0, -config.profile.gz(t0)),
                ..Inputs::default()
            };
            sim.set_inputs(inputs)?;
            sim.advance(h)?;
        }
        let g = config.profile.gz(t);
        let o = sim.outputs();
        on_sample(t, g, o);
        gz.push(g);
        compression.push(o.level_reaction_force(7).y);
        net_moment.push(o.level_net_moment(7).z);
        for (m, &p) in posterior.iter().enumerate() {
            let (f, a) = (o.muscle_force()[m], o.muscle_activation()[m]);
            f_all += f;
            if p {
                f_post += f;
                a_post += a / n_post;
            } else {
                a_ant += a / n_ant;
            }
        }
        if g >= 6.0 {
            let c: Vec<f64> = (0..CERVICAL_LEVELS.len())
                .map(|k| o.level_reaction_force(k).y)
                .collect();
            let mean = c.iter().sum::<f64>() / c.len() as f64;
            let (lo, hi) = c
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, u), &v| (l.min(v), u.max(v)));
            spread += (hi - lo) / mean;
            ratio += c[0] / c[7];
            high += 1;
        }
        if k == k_one {
            activation_one = o.muscle_activation().to_vec();
        }
        if first_lost.is_none() && !o.posture_held() {
            first_lost = Some(t);
        }
        if t >= config.duration - 10.0 {
            unmet_end = o
                .unmet_torque()
                .iter()
                .fold(unmet_end, |u, x| u.max(x.abs()));
        }
    }
    let o = sim.outputs();
    let (slope, intercept, r) = regression(&gz, &compression);
    let (moment_slope, _, _) = regression(&gz, &net_moment);
    let peak = gz
        .iter()
        .enumerate()
        .fold(0, |best, (i, &g)| if g > gz[best] { i } else { best });
    let (_, _, pattern) = regression(&activation_one, o.muscle_activation());
    let samples = (n + 1) as f64;
    let high = high.max(1) as f64;
    Ok(StudyMetrics {
        compression_per_g: slope,
        compression_intercept: intercept,
        compression_correlation: r,
        compression_peak: compression.iter().cloned().fold(f64::MIN, f64::max),
        net_moment_per_g: moment_slope,
        net_moment_at_peak_g: net_moment[peak],
        posterior_force_share: f_post / f_all,
        posterior_activation: a_post / samples,
        anterior_activation: a_ant / samples,
        mean_fatigue_end: o.muscle_fatigued().iter().sum::<f64>()
            / o.muscle_fatigued().len() as f64,
        max_fatigue_end: o.muscle_fatigued().iter().cloned().fold(0.0, f64::max),
        activation_pattern_correlation: pattern,
        gz_compared: [config.profile.gz(k_one as f64 * h), gz[n]],
        posture_first_lost: first_lost,
        posture_held_at_end: o.posture_held(),
        unmet_end,
        level_compression_spread: spread / high,
        superior_compression_ratio: ratio / high,
    })
}

#[cfg(test)]
mod tests {
    use super::regression;

    #[test]
    fn regression_of_a_line_is_exact() {
        let x = [1.0, 2.0, 4.0, 7.5];
        let y: Vec<f64> = x.iter().map(|v| 3.0 * v - 2.0).collect();
        let (m, b, r) = regression(&x, &y);
        assert!((m - 3.0).abs() < 1e-12 && (b + 2.0).abs() < 1e-12 && (r - 1.0).abs() < 1e-12);
        let (_, _, r) = regression(&x, &[4.0, 3.0, 2.0, 1.0]);
        assert!(r < -0.9);
    }
}
