//! The paper's three models calibrated on a subject (tools feature: the fatigue fits use
//! argmin): k1 and k2 per model (§2.4.2–2.4.3), F, R, r of 2M and 7M fitted to the MVC0 series
//! (§2.6.1), and 14M's φ from MVC0-2's decay with group B's F_B, r_B fitted (§2.6.2), and the
//! dumbbell the subject would hold.

use super::arm::{ElbowArm, ElbowAtAngle};
use super::calibration::{GroupBFit, calibrate_k1, calibrate_k2, fit_group_b};
use super::error::ElbowError;
use super::model::{ElbowModel, ModelKind};
use super::subject::SyntheticSubject;
use crate::fatigue::calibration::{
    Calibration, CalibrationOptions, MvcSample, MvcSeries, Phase, calibrate,
};
use crate::fatigue::presets::find_preset;
use crate::fatigue::{FatigueModel, FibreSplit, ThreeCcr};
use crate::load_sharing::Criterion;

/// The calibration's results.
#[derive(Debug, Clone)]
pub struct CalibratedModels {
    /// 2M, 7M, 14M, in that order.
    pub models: Vec<ElbowModel>,
    /// F, R, r fitted to the MVC0 series (2M, 7M).
    pub fatigue: Calibration,
    /// 14M: φ and group B's fit.
    pub group_b: GroupBFit,
    /// MVC0-2's force decay (1) (eqs. 22–23's %decay as a fraction).
    pub decay: f64,
    /// The subject's fresh MVC at the MVC angle (N·m).
    pub mvc: f64,
    /// The dumbbell (kg): `dumbbell_share` of the rope force at the hand.
    pub dumbbell: f64,
    /// Elbow moment required to hold it at the MVC angle (N·m).
    pub required: f64,
}

/// The MVC0 series as the fatigue library's calibration reads it: force as a fraction of the
/// fresh MVC, work in the pulls and rest between them.
pub fn mvc0_series(subject: &SyntheticSubject) -> Result<MvcSeries, ElbowError> {
    Ok(MvcSeries::new(
        subject
            .mvc0
            .iter()
            .map(|s| MvcSample {
                time: s.time,
                force: s.fraction,
                phase: if s.effort > 0 {
                    Phase::Work
                } else {
                    Phase::Rest
                },
            })
            .collect(),
    )?)
}

fn three_ccr(name: &str) -> Result<ThreeCcr, ElbowError> {
    match find_preset(name)?.model {
        FatigueModel::ThreeCcr(p) => Ok(p),
        _ => Err(ElbowError::Missing {
            what: "3CCr preset",
            name: name.to_string(),
        }),
    }
}

/// Calibrates 2M, 7M and 14M on `subject` with the geometry of `arm`.
pub fn calibrate_models(
    subject: &SyntheticSubject,
    arm: &mut ElbowArm,
) -> Result<CalibratedModels, ElbowError> {
    let p = &subject.parameters;
    let angle = p.mvc_angle_deg.to_radians();
    let muscles = arm.state(angle, 0.0, 0.0)?.muscles;
    let flexor: Vec<bool> = muscles.iter().map(|a| a.is_flexor()).collect();
    let j0 = arm.moment_arms_at_extension()?;
    let series = mvc0_series(subject)?;
    // Started away from the subject's values, from a published elbow-flexor set.
    let start = three_ccr("rakshit-2021-elbow-flexor-male")?;
    let fatigue = calibrate(
        &series,
        &CalibrationOptions {
            initial: start,
            ..CalibrationOptions::default()
        },
    )?;
    let decay = subject.mvc02_decay();
    let fraction_a = FibreSplit::fraction_a_from_decay(decay)?;
    let group_a = three_ccr("michaud-2023-group-a")?;
    let mut group_b0 = three_ccr("michaud-2023-group-b")?;
    group_b0.base.fatigue_rate = 0.02;
    group_b0.rest_multiplier = 5.0;
    let group_b = fit_group_b(
        &FibreSplit {
            fraction_a,
            group_a,
            group_b: group_b0,
        },
        &series,
    )?;
    let moments: Vec<f64> = subject.mvc0.iter().map(|s| s.moment).collect();
    let mut models = Vec::new();
    for kind in [
        ModelKind::TwoMuscle,
        ModelKind::SevenMuscle,
        ModelKind::FourteenMuscle { fraction_a },
    ] {
        let (a, b, criterion) = match kind {
            ModelKind::FourteenMuscle { .. } => (
                group_a,
                Some(group_b.split.group_b),
                Criterion::FatigueWeighted,
            ),
            _ => (fatigue.model, None, Criterion::SumForceSquared),
        };
        let mut m = ElbowModel::new(kind, 1.0, 1.0, j0.clone(), flexor.clone(), a, b, criterion)?;
        m.k1 = calibrate_k1(&m, &subject.positions, &mut |deg| {
            Ok(arm.state(deg.to_radians(), 0.0, 0.0)?.muscles)
        })?;
        m.k2 = calibrate_k2(&m, &muscles, &moments)?;
        models.push(m);
    }
    let at = ElbowAtAngle::from_model(arm.model(), angle)?;
    let mvc = subject.measured_mvc();
    let dumbbell = at.dumbbell_for_mvc(mvc, p.dumbbell_share)?;
    Ok(CalibratedModels {
        models,
        fatigue,
        group_b,
        decay,
        mvc,
        dumbbell,
        required: at.required_moment(dumbbell),
    })
}
