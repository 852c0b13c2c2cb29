//! The three elbow models of Michaud et al. 2023 built from the seven MoBL-ARMS 41 muscles at
//! one instant, with the calibrated moment-arm scale k1 (eq. 14) and force scale k2 (eq. 16):
//!
//! * **2M** (§2.6.1): one flexor and one extensor, mean parameters, F0 summed
//!   ([`lump_two_muscle_by`](super::lump_two_muscle_by));
//! * **7M**: the seven muscles;
//! * **14M** (§2.6.2): each muscle split into fibre groups A (types I and IIa) and B (type IIx)
//!   with F0_A = φ·F0*, F0_B = (1 − φ)·F0* (eqs. 22–23, φ = 1 − 0.9·%decay); the geometry (l_MT,
//!   v_MT, moment arm) is the muscle's for both, and so is the passive force, shared in
//!   proportion to F0 (so the pair's passive force is the muscle's). Group A is listed first.

use super::actuator::Actuator;
use super::error::ElbowError;
use super::two_muscle::lump_two_muscle_by;
use crate::fatigue::{FatigueModel, ThreeCcr};
use crate::load_sharing::Criterion;

/// Which of the paper's models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelKind {
    /// One flexor, one extensor (§2.6.1).
    TwoMuscle,
    /// The seven muscles.
    SevenMuscle,
    /// Fourteen: groups A and B of each muscle, φ = F0_A/F0 (1) (§2.6.2).
    FourteenMuscle {
        /// Share of F0 in group A (1), in (0, 1).
        fraction_a: f64,
    },
}

impl ModelKind {
    /// "2M", "7M" or "14M".
    pub fn label(&self) -> &'static str {
        match self {
            ModelKind::TwoMuscle => "2M",
            ModelKind::SevenMuscle => "7M",
            ModelKind::FourteenMuscle { .. } => "14M",
        }
    }
}

/// The paper's moment-arm correction (eq. 14): J* = k1·(J − J(0°)) + J(0°)/k1 (m).
pub fn scaled_moment_arm(arm: f64, arm_at_extension: f64, k1: f64) -> f64 {
    k1 * (arm - arm_at_extension) + arm_at_extension / k1
}

/// One calibrated model: how the seven muscles become its actuators, and each actuator's
/// fatigue model.
#[derive(Debug, Clone, PartialEq)]
pub struct ElbowModel {
    /// 2M, 7M or 14M.
    pub kind: ModelKind,
    /// Moment-arm scale k1 (1) (eq. 14), > 0.
    pub k1: f64,
    /// F0 scale k2 (1) (eq. 16), > 0, for every muscle (the paper takes the extensors' as the
    /// flexors', §2.4.3).
    pub k2: f64,
    /// Each muscle's elbow moment arm at full extension J(0°) (m), in the model's order.
    pub arms_at_extension: Vec<f64>,
    /// Whether each muscle is a flexor (its moment arm at the hold's 50° is positive); fixes the
    /// 2M groups over a curl.
    pub flexor: Vec<bool>,
    /// Fatigue model of each actuator, in [`ElbowModel::actuators`] order.
    pub fatigue: Vec<FatigueModel>,
    /// Load-sharing criterion.
    pub criterion: Criterion,
}

impl ElbowModel {
    /// A model of `kind` whose actuators all fatigue by `fatigue` (2M, 7M: the paper's one F, R,
    /// r for all muscles, §2.6.1); for 14M, group A by `fatigue` and group B by `group_b`.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        kind: ModelKind,
        k1: f64,
        k2: f64,
        arms_at_extension: Vec<f64>,
        flexor: Vec<bool>,
        fatigue: ThreeCcr,
        group_b: Option<ThreeCcr>,
        criterion: Criterion,
    ) -> Result<Self, ElbowError> {
        let bad = |name, value, range| Err(ElbowError::Setting { name, value, range });
        if !(k1.is_finite() && k1 > 0.0) {
            return bad("k1", k1, "(0, inf)");
        }
        if !(k2.is_finite() && k2 > 0.0) {
            return bad("k2", k2, "(0, inf)");
        }
        if flexor.len() != arms_at_extension.len() {
            return bad(
                "number of flexor flags",
                flexor.len() as f64,
                "one per muscle",
            );
        }
        let n = arms_at_extension.len();
        let a = FatigueModel::ThreeCcr(fatigue);
        let fatigue = match kind {
            ModelKind::TwoMuscle => vec![a; 2],
            ModelKind::SevenMuscle => vec![a; n],
            ModelKind::FourteenMuscle { fraction_a } => {
                if !(fraction_a > 0.0 && fraction_a < 1.0) {
                    return bad("fibre fraction_a", fraction_a, "(0, 1)");
                }
                let b = FatigueModel::ThreeCcr(group_b.unwrap_or(fatigue));
                (0..n).flat_map(|_| [a, b]).collect()
            }
        };
        for m in &fatigue {
            m.validate()?;
        }
        Ok(ElbowModel {
            kind,
            k1,
            k2,
            arms_at_extension,
            flexor,
            fatigue,
            criterion,
        })
    }

    /// The seven muscles with k1 applied to their moment arms and k2 to their F0.
    pub fn calibrated_muscles(&self, muscles: &[Actuator]) -> Result<Vec<Actuator>, ElbowError> {
        if muscles.len() != self.arms_at_extension.len() {
            return Err(ElbowError::Setting {
                name: "number of muscles",
                value: muscles.len() as f64,
                range: "the model's (7 for MoBL-ARMS 41)",
            });
        }
        Ok(muscles
            .iter()
            .zip(&self.arms_at_extension)
            .map(|(m, &j0)| {
                let mut a = m.clone();
                a.moment_arm = scaled_moment_arm(m.moment_arm, j0, self.k1);
                a.hill.max_isometric_force *= self.k2;
                a
            })
            .collect())
    }

    /// The model's actuators from the seven muscles at one instant (2 for 2M, 7, or 14 with
    /// each muscle's group A then group B).
    pub fn actuators(&self, muscles: &[Actuator]) -> Result<Vec<Actuator>, ElbowError> {
        let seven = self.calibrated_muscles(muscles)?;
        Ok(match self.kind {
            ModelKind::TwoMuscle => lump_two_muscle_by(&seven, &self.flexor),
            ModelKind::SevenMuscle => seven,
            ModelKind::FourteenMuscle { fraction_a } => split_fibre_groups(&seven, fraction_a),
        })
    }

    /// Each of the seven muscles' force (N) from the actuators' `force` (N, in
    /// [`ElbowModel::actuators`] order), into `out`: 7M the same, 14M group A + group B, 2M the
    /// lumped actuator's force shared among its muscles in proportion to their F0 (`muscles`,
    /// the seven at the instant), so that a group's forces sum to its actuator's.
    pub fn muscle_forces(&self, muscles: &[Actuator], force: &[f64], out: &mut Vec<f64>) {
        out.clear();
        match self.kind {
            ModelKind::SevenMuscle => out.extend_from_slice(force),
            ModelKind::FourteenMuscle { .. } => {
                out.extend(force.chunks_exact(2).map(|ab| ab[0] + ab[1]));
            }
            ModelKind::TwoMuscle => {
                let f0 = |flexor: bool| -> f64 {
                    muscles
                        .iter()
                        .zip(&self.flexor)
                        .filter(|(_, f)| **f == flexor)
                        .map(|(m, _)| m.hill.max_isometric_force)
                        .sum()
                };
                let (flexors, extensors) = (f0(true), f0(false));
                // lump_two_muscle_by lists the flexor first, and only the groups present.
                let extensor = usize::from(flexors > 0.0);
                out.extend(muscles.iter().zip(&self.flexor).map(|(m, &flexor)| {
                    let (group, total) = if flexor {
                        (0, flexors)
                    } else {
                        (extensor, extensors)
                    };
                    force[group] * m.hill.max_isometric_force / total
                }));
            }
        }
    }

    /// Names of the actuators, in [`ElbowModel::actuators`] order.
    pub fn actuator_names(&self, muscle_names: &[String]) -> Vec<String> {
        match self.kind {
            ModelKind::TwoMuscle => vec!["flexor".into(), "extensor".into()],
            ModelKind::SevenMuscle => muscle_names.to_vec(),
            ModelKind::FourteenMuscle { .. } => muscle_names
                .iter()
                .flat_map(|n| [format!("{n}_A"), format!("{n}_B")])
                .collect(),
        }
    }
}

/// Each muscle as its fibre groups A and B (eqs. 22–23), A first: F0 split φ : 1 − φ, the same
/// geometry.
pub fn split_fibre_groups(muscles: &[Actuator], fraction_a: f64) -> Vec<Actuator> {
    muscles
        .iter()
        .flat_map(|m| {
            let mut a = m.clone();
            let mut b = m.clone();
            a.hill.name = format!("{}_A", m.hill.name);
            b.hill.name = format!("{}_B", m.hill.name);
            a.hill.max_isometric_force *= fraction_a;
            b.hill.max_isometric_force *= 1.0 - fraction_a;
            [a, b]
        })
        .collect()
}
