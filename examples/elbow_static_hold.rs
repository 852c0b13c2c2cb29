//! The static hold of Michaud et al. 2023 (§2.1.3) on the *uncalibrated* MoBL-ARMS 41 elbow at
//! the paper's posture, for the 2M and 7M models: the dumbbell at 65 % of each model's own MVC at
//! 50° of flexion, held until the available maximum elbow moment falls below the required one.
//! The calibrated study of all three models is `examples/elbow_study.rs`.
//!
//! `cargo run --release --example elbow_static_hold [OUT_DIR]` writes
//! `OUT_DIR/static_hold_2M.csv` and `static_hold_7M.csv` (default `out/elbow-uncalibrated`) and prints
//! the failure times.

use std::path::PathBuf;

use aviator_neck::elbow::{
    Actuator, DUMBBELL_SHARE_OF_MVC, ElbowAtAngle, HoldSettings, STATIC_HOLD_ANGLE_DEG,
    lump_two_muscle, static_hold,
};
use aviator_neck::fatigue::presets::find_preset;
use aviator_neck::load_sharing::Criterion;

/// F, R, r of every muscle: the paper's own fit is not published, so a published elbow-flexor
/// 3CCr set stands in (docs/elbow.md).
const FATIGUE_PRESET: &str = "rakshit-2021-elbow-flexor-male";

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out_dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "out/elbow-uncalibrated".to_string()),
    );
    std::fs::create_dir_all(&out_dir)?;
    let arm = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians())?;
    let preset = find_preset(FATIGUE_PRESET)?;
    let settings = HoldSettings {
        dt: 0.01,
        max_time: 600.0,
        criterion: Criterion::SumForceSquared,
    };
    println!(
        "elbow at {STATIC_HOLD_ANGLE_DEG}°: own-weight moment {:.3} N·m, {:.4} N·m per kg at the hand",
        arm.gravity_moment, arm.moment_per_kg
    );
    println!("fatigue: {} ({})", preset.name, preset.citation);
    let seven = arm.muscles.clone();
    let two = lump_two_muscle(&seven);
    let models: [(&str, Vec<Actuator>); 2] = [("2M", two), ("7M", seven)];
    for (label, actuators) in &models {
        let names: Vec<String> = actuators.iter().map(|a| a.hill.name.clone()).collect();
        for a in actuators {
            let b = a.bounds(1.0)?;
            println!(
                "  {label} {:<9} F0 {:7.1} N  r {:+.4} m  l_MT {:.4} m  F_max {:7.1} N  passive {:6.1} N",
                a.hill.name, a.hill.max_isometric_force, a.moment_arm, a.length, b.f_max, b.passive
            );
        }
        let mvc = ElbowAtAngle::mvc(actuators)?;
        let mass = arm.dumbbell_mass(actuators, DUMBBELL_SHARE_OF_MVC)?;
        let required = arm.required_moment(mass);
        // The flexors' relative active load: what 3CCr's failure time depends on (docs/elbow.md).
        let (mut passive, mut active) = (0.0, 0.0);
        for a in actuators {
            let b = a.bounds(1.0)?;
            passive += a.moment_arm * b.passive;
            if a.is_flexor() {
                active += a.moment_arm * b.active_max;
            }
        }
        println!(
            "{label}: passive moment {passive:.3} N·m, flexors' active maximum {active:.2} N·m, relative active load {:.4}",
            (required - passive) / active
        );
        let run = static_hold(
            actuators,
            &vec![preset.model; actuators.len()],
            required,
            &settings,
        )?;
        let path = out_dir.join(format!("static_hold_{label}.csv"));
        run.write_csv(&names, &path)?;
        match run.failure_time {
            Some(t) => println!(
                "{label}: MVC {mvc:.2} N·m, dumbbell {mass:.2} kg, required {required:.2} N·m, failure at {t:.2} s ({})",
                path.display()
            ),
            None => println!(
                "{label}: MVC {mvc:.2} N·m, dumbbell {mass:.2} kg, required {required:.2} N·m, no failure within {} s",
                settings.max_time
            ),
        }
    }
    // The same dumbbell for both, as the paper's subject held one: 2M with the 7M's load, and 7M
    // under the other criteria.
    let mass_7m = arm.dumbbell_mass(&models[1].1, DUMBBELL_SHARE_OF_MVC)?;
    let required_7m = arm.required_moment(mass_7m);
    let cases = [
        (
            "2M, 7M's dumbbell, sum F^2",
            &models[0].1,
            Criterion::SumForceSquared,
        ),
        (
            "7M, sum (F/F_max)^2",
            &models[1].1,
            Criterion::SumEffortSquared,
        ),
        ("7M, min max F/F_max", &models[1].1, Criterion::MinMaxEffort),
    ];
    for (label, actuators, criterion) in cases {
        let run = static_hold(
            actuators,
            &vec![preset.model; actuators.len()],
            required_7m,
            &HoldSettings {
                criterion,
                ..settings
            },
        )?;
        match run.failure_time {
            Some(t) => println!("{label}: required {required_7m:.2} N·m, failure at {t:.2} s"),
            None => println!("{label}: no failure within {} s", settings.max_time),
        }
    }
    println!(
        "Michaud et al. 2023 §3.1: subject 57.0 s; 2M 54.5 s, 7M 56.6 s, 14M 56.9 s (calibrated)"
    );
    Ok(())
}
