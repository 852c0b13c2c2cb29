//! Why the calibrated 7M fails before 2M in the hold (docs/elbow.md), and what would change it:
//! the flexors' relative active load at 50° is (required − Σ rᵢ·passiveᵢ) / (Σ_flexors rᵢ·active
//! maxᵢ), and the stretched triceps' passive force (the upper arm horizontal stretches TRIlong,
//! which crosses the shoulder) raises it for 7M above 2M's. With one F, R, r for all actuators
//! the hold fails near the closed-form 3CC endurance at that load, so the order of those loads is
//! the order of the failure times. Here, at the hold's required moment (the paper's dumbbell at
//! the paper's posture, 30.342 N·m) and with k2 rescaled so that every variant's MVC at 50° is the
//! subject's, the loads for shoulder elevations from 0 to 90° and for k1 (eq. 14) applied to
//! every muscle (ours) or to the flexors only; printed with `--nocapture`. With the MVC fixed the
//! load is (required − P)/(MVC − P): 7M outlasts 2M only if its net passive moment P exceeds 2M's,
//! and lumping (f_PE of the mean length, convex) gives 2M the smaller extensor passive force.

use aviator_neck::elbow::{
    Actuator, ElbowArm, ElbowAtAngle, MICHAUD_2023_FATIGUE, ModelKind, STATIC_HOLD_ANGLE_DEG,
    lump_two_muscle_by, michaud2023_model,
};
use aviator_neck::fatigue::ThreeCcr;
use aviator_neck::model::elbow::ArmPosture;

/// The hold's required moment at the paper's posture (N·m) (docs/elbow.md).
const REQUIRED: f64 = 30.342;

/// The subject's MVC at 50° (N·m), every calibrated model's (docs/elbow.md).
const MVC: f64 = 45.651;

/// (flexors' relative active load (1), Σ rᵢ·passiveᵢ (N·m)) of `actuators` against `required`,
/// with F0 rescaled (k2, eq. 16) so that the MVC at 50° (flexors at F_max, extensors passive,
/// eq. 9) is the subject's: every force is proportional to F0, so the MVC is k2·(A + P) with A
/// the flexors' active moment and P every muscle's passive moment.
fn flexor_load(actuators: &[Actuator], required: f64) -> (f64, f64) {
    let mut passive = 0.0;
    let mut active = 0.0;
    for a in actuators {
        let b = a.bounds(1.0).unwrap();
        passive += a.moment_arm * b.passive;
        if a.is_flexor() {
            active += a.moment_arm * b.active_max;
        }
    }
    let k = MVC / (active + passive);
    ((required - k * passive) / (k * active), k * passive)
}

/// The 3CC endurance at relative load `tl` (s): t* = −ln(1 − R(1 − TL)/(F·TL))/R.
fn endurance(tl: f64) -> f64 {
    let (f, r, _) = MICHAUD_2023_FATIGUE;
    -(1.0 - r * (1.0 - tl) / (f * tl)).ln() / r
}

/// 2M's and 7M's (load, passive moment) at shoulder elevation `elevation_deg` (deg), k1 on
/// every muscle or (`flexors_only`) on the flexors only.
fn loads(elevation_deg: f64, flexors_only: bool) -> [(f64, f64); 2] {
    let posture = ArmPosture {
        shoulder_elevation: elevation_deg.to_radians(),
        ..ArmPosture::MICHAUD_2023
    };
    let at = ElbowAtAngle::mobl_in(STATIC_HOLD_ANGLE_DEG.to_radians(), &posture).unwrap();
    let mut arm = ElbowArm::mobl(&posture).unwrap();
    let (f, r, rm) = MICHAUD_2023_FATIGUE;
    // Each model with its own calibration (2M's k1 and k2 are not 7M's).
    [ModelKind::TwoMuscle, ModelKind::SevenMuscle].map(|kind| {
        let model = michaud2023_model(&mut arm, kind, ThreeCcr::new(f, r, rm), None).unwrap();
        let mut muscles = model.calibrated_muscles(&at.muscles).unwrap();
        if flexors_only {
            for ((m, raw), &flexor) in muscles.iter_mut().zip(&at.muscles).zip(&model.flexor) {
                if !flexor {
                    m.moment_arm = raw.moment_arm;
                }
            }
        }
        let actuators = match kind {
            ModelKind::TwoMuscle => lump_two_muscle_by(&muscles, &model.flexor),
            _ => muscles,
        };
        flexor_load(&actuators, REQUIRED)
    })
}

#[test]
fn the_stretched_triceps_put_7m_before_2m() {
    println!(
        "shoulder elevation, k1 on: 2M flexor load (net passive moment N·m) -> 3CC endurance; \
         7M the same"
    );
    let mut rows = Vec::new();
    for flexors_only in [false, true] {
        for elevation in [0.0, 30.0, 60.0, 90.0] {
            let [(l2, p2), (l7, p7)] = loads(elevation, flexors_only);
            println!(
                "{elevation:>4}°, k1 on {}: 2M {l2:.4} ({p2:+.3}) -> {:.2} s; 7M {l7:.4} \
                 ({p7:+.3}) -> {:.2} s",
                if flexors_only { "flexors" } else { "all" },
                endurance(l2),
                endurance(l7)
            );
            rows.push((flexors_only, elevation, l2, p2, l7, p7));
        }
    }
    // Ours (k1 on all, the upper arm horizontal): docs/elbow.md's 0.6615 and 0.7092, −6.990 N·m.
    let ours = rows.iter().find(|r| !r.0 && r.1 == 90.0).unwrap();
    assert!(
        (ours.2 - 0.6615).abs() < 5e-4 && (ours.4 - 0.7092).abs() < 5e-4,
        "{ours:?}"
    );
    assert!((ours.5 + 6.990).abs() < 5e-3, "{ours:?}");
    // The triceps' pull falls as the upper arm comes down (TRIlong shortens over the shoulder),
    // and 7M's load with it.
    // The mechanism: 7M's flexors work harder than 2M's exactly where its passive moment is
    // below 2M's.
    for r in &rows {
        assert_eq!(r.4 > r.2, r.5 < r.3, "{r:?}");
    }
    for k in [false, true] {
        let p: Vec<&(bool, f64, f64, f64, f64, f64)> = rows.iter().filter(|r| r.0 == k).collect();
        assert!(
            p.windows(2).all(|w| w[1].5 <= w[0].5),
            "passive moments {p:?}"
        );
        assert!(p.windows(2).all(|w| w[1].4 >= w[0].4), "7M loads {p:?}");
    }
}
