//! The joint-level 2M model of Michaud et al. 2023 §2.6.1: "one flexor and one extensor (2M),
//! using the mean parameters of the corresponding muscles (distinguishing between flexors and
//! extensors), except in the case of F0, for which the sum was used".
//!
//! Read here as: F0 = Σ F0,i; l_opt, l_Ts, the pennation angle at l_opt, the maximum
//! contraction velocity (in l_opt/s) and a_min are the group means; the lumped actuator's
//! musculotendon length and moment arm at the held angle are the group means of the members'
//! (§2.4.2 also takes the actuator's moment arm J_Flex as the flexors' mean). Flexor or extensor
//! is the sign of the moment arm at the held angle.

use super::actuator::Actuator;
use crate::muscle::hill::HillMuscle;

fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    sum / n as f64
}

/// One actuator standing for `members` (which must not be empty), named `name`.
fn lump(name: &str, members: &[&Actuator]) -> Actuator {
    let m = || members.iter().map(|a| &a.hill);
    let l_opt = mean(m().map(|h| h.optimal_fiber_length));
    // Pennation at l_opt, α = asin(w/l_opt): its mean, not the mean width, is the parameter.
    let alpha = mean(m().map(|h| {
        (h.fiber_width / h.optimal_fiber_length)
            .clamp(0.0, 1.0)
            .asin()
    }));
    let v_max = mean(m().map(|h| h.max_contraction_velocity / h.optimal_fiber_length));
    Actuator {
        hill: HillMuscle {
            name: name.to_string(),
            max_isometric_force: m().map(|h| h.max_isometric_force).sum(),
            optimal_fiber_length: l_opt,
            tendon_slack_length: mean(m().map(|h| h.tendon_slack_length)),
            fiber_width: l_opt * alpha.sin(),
            max_contraction_velocity: v_max * l_opt,
            minimum_activation: mean(m().map(|h| h.minimum_activation)),
        },
        length: mean(members.iter().map(|a| a.length)),
        speed: mean(members.iter().map(|a| a.speed)),
        moment_arm: mean(members.iter().map(|a| a.moment_arm)),
    }
}

/// The 2M model from individual muscles: `[flexor, extensor]`, or only the groups present;
/// flexor or extensor is the sign of each muscle's moment arm now.
pub fn lump_two_muscle(muscles: &[Actuator]) -> Vec<Actuator> {
    let flexor: Vec<bool> = muscles.iter().map(Actuator::is_flexor).collect();
    lump_two_muscle_by(muscles, &flexor)
}

/// As [`lump_two_muscle`] with the groups given (`flexor[i]` for muscle i): over a curl the
/// flexors' moment arms pass through zero near full extension, and the groups must not change.
pub fn lump_two_muscle_by(muscles: &[Actuator], flexor: &[bool]) -> Vec<Actuator> {
    let flexors: Vec<&Actuator> = muscles
        .iter()
        .zip(flexor)
        .filter(|(_, f)| **f)
        .map(|(a, _)| a)
        .collect();
    let extensors: Vec<&Actuator> = muscles
        .iter()
        .zip(flexor)
        .filter(|(_, f)| !**f)
        .map(|(a, _)| a)
        .collect();
    let mut out = Vec::with_capacity(2);
    if !flexors.is_empty() {
        out.push(lump("flexor", &flexors));
    }
    if !extensors.is_empty() {
        out.push(lump("extensor", &extensors));
    }
    out
}
