//! The rigid-tendon Hill model (Michaud et al. 2023 eqs. 3–8, 21): fibre kinematics with
//! constant-thickness pennation, force bounds with fatigue, activation from force.

use aviator_neck::model::{Muscle, MuscleKind};
use aviator_neck::muscle::curves;
use aviator_neck::muscle::hill::*;
use proptest::prelude::*;

fn muscle(f0: f64, l_opt: f64, l_ts: f64, alpha: f64, a_min: f64) -> Muscle {
    Muscle {
        name: "test_muscle".into(),
        kind: MuscleKind::DeGrooteFregly2016,
        max_isometric_force: f0,
        optimal_fiber_length: l_opt,
        tendon_slack_length: l_ts,
        pennation_angle_at_optimal: alpha,
        max_contraction_velocity: 10.0,
        activation_time_constant: 0.015,
        deactivation_time_constant: 0.06,
        minimum_activation: a_min,
        path: Vec::new(),
    }
}

#[test]
fn without_pennation_the_fibre_is_the_musculotendon_minus_the_tendon() {
    let h = HillMuscle::from_muscle(&muscle(100.0, 0.1, 0.05, 0.0, 0.0)).unwrap();
    let k = h.fibre_kinematics(0.17, -0.2).unwrap();
    assert!((k.length - 0.12).abs() < 1e-15);
    assert!((k.norm_length - 1.2).abs() < 1e-14);
    assert_eq!(k.cos_pennation, 1.0);
    assert!((k.velocity + 0.2).abs() < 1e-15);
    // ṽ = v / (10 l_opt/s · 0.1 m)
    assert!((k.norm_velocity + 0.2).abs() < 1e-14);
}

#[test]
fn at_optimal_length_pennation_equals_its_optimal_value() {
    let alpha = 0.3;
    let h = HillMuscle::from_muscle(&muscle(100.0, 0.08, 0.12, alpha, 0.0)).unwrap();
    let k = h.fibre_kinematics(0.12 + 0.08 * alpha.cos(), 0.0).unwrap();
    assert!((k.norm_length - 1.0).abs() < 1e-14);
    assert!((k.cos_pennation - alpha.cos()).abs() < 1e-14);
}

proptest! {
    #[test]
    fn fibre_thickness_is_constant_and_velocity_is_the_length_derivative(
        l_opt in 0.01f64..0.2, alpha in 0.0f64..0.5, stretch in 0.5f64..1.6, v_mt in -0.5f64..0.5
    ) {
        let l_ts = 0.05;
        let h = HillMuscle::from_muscle(&muscle(200.0, l_opt, l_ts, alpha, 0.0)).unwrap();
        let l_mt = l_ts + stretch * l_opt;
        let k = h.fibre_kinematics(l_mt, v_mt).unwrap();
        let sin = (1.0 - k.cos_pennation.powi(2)).sqrt();
        prop_assert!((k.length * sin - l_opt * alpha.sin()).abs() < 1e-12);
        // v_M = dl_M/dl_MT · v_MT, by central differences of the length.
        let dl = 1e-7;
        let lp = h.fibre_kinematics(l_mt + dl, 0.0).unwrap().length;
        let lm = h.fibre_kinematics(l_mt - dl, 0.0).unwrap().length;
        let v_fd = (lp - lm) / (2.0 * dl) * v_mt;
        prop_assert!((k.velocity - v_fd).abs() < 1e-7, "{} vs {}", k.velocity, v_fd);
    }

    #[test]
    fn f_max_scales_its_active_part_with_capacity(
        stretch in 0.6f64..1.5, v_mt in -0.3f64..0.3, c in 0.0f64..=1.0, alpha in 0.0f64..0.4
    ) {
        let h = HillMuscle::from_muscle(&muscle(300.0, 0.1, 0.06, alpha, 0.0)).unwrap();
        let k = h.fibre_kinematics(0.06 + stretch * 0.1, v_mt).unwrap();
        let fresh = h.force_bounds(&k, 1.0).unwrap();
        let tired = h.force_bounds(&k, c).unwrap();
        prop_assert_eq!(tired.passive, fresh.passive);
        let expected = fresh.passive + c * (fresh.f_max - fresh.passive);
        prop_assert!((tired.f_max - expected).abs() < 1e-9 * fresh.f_max);
        // a_min = 0: F_min is the passive force whatever the fatigue (eq. 6).
        prop_assert_eq!(tired.f_min, tired.passive);
        prop_assert!(tired.f_min <= tired.f_max);
    }

    #[test]
    fn activation_inverts_force(a in 0.0f64..=1.0, stretch in 0.6f64..1.5, v_mt in -0.3f64..0.3) {
        let h = HillMuscle::from_muscle(&muscle(150.0, 0.05, 0.1, 0.2, 0.0)).unwrap();
        let b = h.bounds(0.1 + stretch * 0.05, v_mt, 1.0).unwrap();
        let back = b.activation(b.force_at_activation(a));
        prop_assert!((back - a).abs() < 1e-12, "{a} -> {back}");
    }

    #[test]
    fn bounds_match_equations_6_7_and_21(
        stretch in 0.6f64..1.5, v_mt in -0.3f64..0.3, c in 0.0f64..=1.0, a_min in 0.0f64..0.2
    ) {
        // Eqs. 6, 7, 21 written out from the curves and the kinematics.
        let (f0, l_opt, l_ts, alpha) = (250.0, 0.07, 0.09, 0.25);
        let h = HillMuscle::from_muscle(&muscle(f0, l_opt, l_ts, alpha, a_min)).unwrap();
        let l_mt = l_ts + stretch * l_opt;
        let k = h.fibre_kinematics(l_mt, v_mt).unwrap();
        let b = h.force_bounds(&k, c).unwrap();
        let (fl, fv, fpe) = (
            curves::active_force_length(k.norm_length),
            curves::force_velocity(k.norm_velocity),
            curves::passive_force_length(k.norm_length),
        );
        let cos = k.cos_pennation;
        let f_max = (fl * fv * c + fpe) * f0 * cos;
        let f_min = (a_min.min(c) * fl * fv + fpe) * f0 * cos;
        prop_assert!((b.f_max - f_max).abs() < 1e-9 * f0);
        prop_assert!((b.f_min - f_min).abs() < 1e-9 * f0);
        // Eq. 8 with F_CE,max = F0 f_L f_V: the activation at F_max is the capacity.
        let a = (b.f_max / cos - f0 * fpe) / (f0 * fl * fv);
        prop_assert!((b.activation(b.f_max) - a).abs() < 1e-9);
        prop_assert!((a - c).abs() < 1e-9);
    }
}

#[test]
fn isometric_at_optimal_length_a_fresh_muscle_gives_f0_plus_its_passive_force() {
    let h = HillMuscle::from_muscle(&muscle(400.0, 0.1, 0.2, 0.0, 0.0)).unwrap();
    let b = h.bounds(0.3, 0.0, 1.0).unwrap();
    let f_pe = curves::passive_force_length(1.0);
    assert!((b.active_max - 400.0).abs() < 1e-6);
    assert!((b.f_max - 400.0 * (1.0 + f_pe)).abs() < 1e-6);
}

#[test]
fn minimum_activation_above_the_capacity_pins_the_force() {
    let h = HillMuscle::from_muscle(&muscle(100.0, 0.1, 0.1, 0.0, 0.05)).unwrap();
    let b = h.bounds(0.2, 0.0, 0.02).unwrap();
    assert_eq!(b.f_min, b.f_max);
    let fresh = h.bounds(0.2, 0.0, 1.0).unwrap();
    assert!((fresh.f_min - (fresh.passive + 0.05 * fresh.active_max)).abs() < 1e-12);
}

#[test]
fn fast_shortening_and_very_short_fibres_do_not_push() {
    let h = HillMuscle::from_muscle(&muscle(100.0, 0.1, 0.1, 0.0, 0.0)).unwrap();
    // ṽ = −1.5: beyond the maximum shortening speed.
    let b = h.bounds(0.2, -1.5, 1.0).unwrap();
    assert!(b.active_max == 0.0 && b.f_max >= 0.0);
    // l̃ = 0.15 < 0.2: the passive curve would be negative.
    let b = h.bounds(0.115, 0.0, 1.0).unwrap();
    assert_eq!(b.passive, 0.0);
    assert!(b.f_min >= 0.0);
}

#[test]
fn bad_parameters_and_states_are_named_errors() {
    let err = HillMuscle::from_muscle(&muscle(-1.0, 0.1, 0.1, 0.0, 0.0)).unwrap_err();
    assert!(
        err.to_string().contains("test_muscle") && err.to_string().contains("max_isometric_force")
    );
    assert!(HillMuscle::from_muscle(&muscle(1.0, 0.0, 0.1, 0.0, 0.0)).is_err());
    assert!(HillMuscle::from_muscle(&muscle(1.0, 0.1, 0.1, 1.6, 0.0)).is_err());
    assert!(HillMuscle::from_muscle(&muscle(1.0, 0.1, 0.1, 0.0, 1.0)).is_err());
    assert!(HillMuscle::from_muscle(&muscle(1.0, 0.1, f64::NAN, 0.0, 0.0)).is_err());

    let h = HillMuscle::from_muscle(&muscle(100.0, 0.1, 0.1, 0.2, 0.0)).unwrap();
    // Not longer than its tendon: slack, no force either way (not an error: a head that the
    // muscles cannot hold may move there).
    let slack = h.fibre_kinematics(0.1, -0.3).unwrap();
    assert_eq!((slack.cos_pennation, slack.velocity), (0.0, 0.0));
    let b = h.force_bounds(&slack, 1.0).unwrap();
    assert_eq!((b.f_min, b.f_max, b.activation(0.0)), (0.0, 0.0, 0.0));
    assert!(matches!(
        h.fibre_kinematics(f64::NAN, 0.0),
        Err(HillError::State { .. })
    ));
    assert!(matches!(
        h.fibre_kinematics(0.2, f64::INFINITY),
        Err(HillError::State { .. })
    ));
    assert!(matches!(
        h.bounds(0.2, 0.0, 1.2),
        Err(HillError::State { .. })
    ));
    assert!(matches!(
        h.bounds(0.2, 0.0, f64::NAN),
        Err(HillError::State { .. })
    ));
}

#[test]
fn compute_bounds_fills_every_muscle_and_checks_lengths() {
    let ms = [
        muscle(100.0, 0.1, 0.1, 0.0, 0.0),
        muscle(200.0, 0.05, 0.1, 0.1, 0.01),
    ];
    let hs = hill_muscles(&ms).unwrap();
    let mut out = [ForceBounds::default(); 2];
    compute_bounds(&hs, &[0.2, 0.15], &[0.0, 0.1], &[1.0, 0.5], &mut out).unwrap();
    assert_eq!(out[0], hs[0].bounds(0.2, 0.0, 1.0).unwrap());
    assert_eq!(out[1], hs[1].bounds(0.15, 0.1, 0.5).unwrap());
    let err = compute_bounds(&hs, &[0.2], &[0.0, 0.1], &[1.0, 0.5], &mut out).unwrap_err();
    assert_eq!(
        err,
        HillError::Length {
            what: "l_mt",
            got: 1,
            expected: 2
        }
    );
}

proptest! {
    #[test]
    fn bounds_in_passes_are_the_per_muscle_bounds_bit_for_bit(
        states in prop::collection::vec(
            (30.0..900.0f64, 0.02..0.15f64, 0.0..0.3f64, 0.0..0.4f64, -0.6..1.7f64, -1.2..1.2f64, 0.0..=1.0f64),
            1..12,
        ),
    ) {
        // Muscles of different sizes and pennation at lengths across the curves' range and
        // shorter than the tendon (slack: the blocks' branch-free select), shortening fast (f_V
        // floored at 0) to lengthening, fresh to exhausted.
        let ms: Vec<Muscle> = states
            .iter()
            .map(|&(f0, l_opt, alpha, a_min, ..)| muscle(f0, l_opt, 0.1, alpha, a_min))
            .collect();
        let hs = hill_muscles(&ms).unwrap();
        let l_mt: Vec<f64> = states.iter().map(|s| 0.1 + s.4 * s.1).collect();
        let v_mt: Vec<f64> = states.iter().map(|s| s.5 * 10.0 * s.1).collect();
        let cap: Vec<f64> = states.iter().map(|s| s.6).collect();
        let mut out = vec![ForceBounds::default(); hs.len()];
        compute_bounds_in_passes(&hs, &l_mt, &v_mt, &cap, &mut out).unwrap();
        for (i, h) in hs.iter().enumerate() {
            prop_assert_eq!(out[i], h.bounds(l_mt[i], v_mt[i], cap[i]).unwrap());
        }
        // A bad state is the same named error as the sequential computation gives.
        let mut bad = cap.clone();
        let last = bad.len() - 1;
        bad[last] = 1.5;
        let err = compute_bounds_in_passes(&hs, &l_mt, &v_mt, &bad, &mut out);
        prop_assert_eq!(err, compute_bounds(&hs, &l_mt, &v_mt, &bad, &mut out));
    }
}
