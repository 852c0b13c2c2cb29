//! A user's own model as a task (`osim_task`, docs/own-model.md), through the core: the example
//! configs build; the required moment is the derivative of the potential energy; with one muscle
//! under Σ F² the muscle's moment is the required one; a heavier dumbbell fails sooner; config
//! errors name the key, the file and the allowed values; forces the task would not apply are
//! refused with class, name and line; the MoBL-ARMS 41 7M config gives `elbow::ElbowAtAngle`'s
//! required moment and moment arms.

use std::path::PathBuf;

use aviator_neck::dynamics::{DynamicsWorkspace, forward_kinematics_positions};
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::osim_task::{TaskEngine, TaskError, TaskSpec};

fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples/own-model")
        .join(name)
}

fn arm26_text() -> String {
    std::fs::read_to_string(PackagedModel::Arm26.osim()).unwrap()
}

fn arm26_config() -> String {
    std::fs::read_to_string(example("arm26.toml")).unwrap()
}

fn arm26_with(config: &str) -> Result<TaskSpec, TaskError> {
    TaskSpec::build(&arm26_text(), "arm26.osim", config, "my-task.toml")
}

/// The potential energy of the model and the loads (J) at the model's locked pose with the
/// controlled coordinates at `targets`: V = −Σ m g·c over bodies and loads.
fn potential_energy(spec: &TaskSpec, targets: &[f64], masses: &[f64]) -> f64 {
    let model = &spec.model;
    let mut q: Vec<f64> = model.coordinates.iter().map(|c| c.default_value).collect();
    for (c, &x) in spec.controlled.iter().zip(targets) {
        q[c.index] = x;
    }
    let mut ws = DynamicsWorkspace::new(model).unwrap();
    forward_kinematics_positions(model, &q, &mut ws).unwrap();
    let g = model.gravity;
    let mut v = 0.0;
    for (b, body) in model.bodies.iter().enumerate().skip(1) {
        v -= body.mass * g.dot(&ws.x_ground_body[b].transform_point(&body.com));
    }
    for (l, &m) in spec.loads.iter().zip(masses) {
        v -= m * g.dot(&ws.x_ground_body[l.body].transform_point(&l.point));
    }
    v
}

#[test]
fn the_required_moment_is_the_derivative_of_the_potential_energy() {
    let spec = arm26_with(&arm26_config()).unwrap();
    let mut engine = TaskEngine::new(spec.clone()).unwrap();
    for (angle, mass) in [(0.3, 0.0), (1.2, 4.0), (1.9, 12.5)] {
        let i = engine.evaluate(&[angle], &[mass]).unwrap();
        let h = 1e-5;
        let dv = (potential_energy(&spec, &[angle + h], &[mass])
            - potential_energy(&spec, &[angle - h], &[mass]))
            / (2.0 * h);
        let tau = i.required[0];
        assert!(
            (tau - dv).abs() <= 1e-7 * (1.0 + dv.abs()),
            "at {angle} rad with {mass} kg: RNEA {tau} N·m, dV/dq {dv} N·m"
        );
    }
}

#[test]
fn one_muscle_under_sum_of_squared_forces_supplies_the_required_moment() {
    let config = arm26_config().replace(
        r#"muscles = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"]"#,
        r#"muscles = ["BRA"]"#,
    );
    let spec = arm26_with(&config).unwrap();
    assert_eq!(spec.model.muscles.len(), 1);
    let mut engine = TaskEngine::new(spec).unwrap();
    let i = engine.evaluate(&[1.4], &[2.0]).unwrap();
    let (f, r, tau) = (i.force[0], i.moment_arm[(0, 0)], i.required[0]);
    assert!(
        r > 0.0 && tau > 0.0 && f > 0.0,
        "F {f} N, R {r} m, tau {tau} N·m"
    );
    // R F + reserve = tau exactly, and the reserve (weight 1e6) carries a negligible part.
    assert!((r * f + i.reserve[0] - tau).abs() <= 1e-9 * tau);
    assert!(
        (r * f - tau).abs() <= 1e-6 * tau,
        "F·R = {} N·m, tau = {tau} N·m",
        r * f
    );
    assert!(!i.failed());
}

/// Seconds until the task fails holding `mass` at `angle`, stepping 0.1 s (None within 1200 s).
fn time_to_failure(engine: &mut TaskEngine, angle: f64, mass: f64) -> Option<f64> {
    let dt = 0.1;
    for k in 0..12_000 {
        if engine.evaluate(&[angle], &[mass]).unwrap().failed() {
            return Some(k as f64 * dt);
        }
        engine.advance(dt).unwrap();
    }
    None
}

#[test]
fn a_heavier_dumbbell_fails_sooner_and_fatigue_rises_while_holding() {
    let spec = arm26_with(&arm26_config()).unwrap();
    let angle = std::f64::consts::FRAC_PI_2;
    let light = time_to_failure(&mut TaskEngine::new(spec.clone()).unwrap(), angle, 6.0);
    let heavy = time_to_failure(&mut TaskEngine::new(spec.clone()).unwrap(), angle, 9.0);
    let (light, heavy) = (light.expect("6 kg fails"), heavy.expect("9 kg fails"));
    assert!(
        heavy < light && heavy > 0.0,
        "9 kg {heavy} s, 6 kg {light} s"
    );
    let mut e = TaskEngine::new(spec).unwrap();
    e.evaluate(&[angle], &[6.0]).unwrap();
    let mf0: f64 = e.last().compartments.iter().map(|c| c[2]).sum();
    for _ in 0..100 {
        e.advance(0.1).unwrap();
        e.evaluate(&[angle], &[6.0]).unwrap();
    }
    let mf1: f64 = e.last().compartments.iter().map(|c| c[2]).sum();
    assert!(mf1 > mf0, "fatigue {mf0} -> {mf1}");
}

fn config_error(config: &str) -> String {
    match arm26_with(config) {
        Ok(_) => panic!("accepted:\n{config}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn config_errors_name_the_key_the_file_and_the_allowed_values() {
    let base = arm26_config();
    let m = config_error(&base.replace(
        r#"coordinate = "r_elbow_flex""#,
        r#"coordinate = "r_wrist_flex""#,
    ));
    assert!(
        m.contains("my-task.toml")
            && m.contains("controlled[0].coordinate")
            && m.contains("r_wrist_flex")
            && m.contains("r_shoulder_elev, r_elbow_flex"),
        "{m}"
    );
    let m = config_error(&base.replace(r#"body = "r_ulna_radius_hand""#, r#"body = "r_hand""#));
    assert!(
        m.contains("my-task.toml")
            && m.contains("load[0].body")
            && m.contains("r_hand")
            && m.contains("base, r_humerus, r_ulna_radius_hand"),
        "{m}"
    );
    let m = config_error(&base.replace("range = [0.0, 2.2689280300000001]", "range = [0.0, 3.0]"));
    assert!(
        m.contains("my-task.toml")
            && m.contains("controlled[0].range")
            && m.contains("[0, 2.26892803] rad"),
        "{m}"
    );
    let m = config_error(&base.replace("r_shoulder_elev = 0.0", "r_shoulder_elev = 4.0"));
    assert!(
        m.contains("locked.r_shoulder_elev") && m.contains("[-1.57079633, 3.14159265] rad"),
        "{m}"
    );
    let m = config_error(&base.replace("\"TRIlat\"", "\"TRIwide\""));
    assert!(
        m.contains("muscles[1]") && m.contains("TRIwide") && m.contains("BICshort"),
        "{m}"
    );
    let m = config_error(&base.replace("rakshit-2021-elbow-flexor", "no-such-preset"));
    assert!(
        m.contains("fatigue.preset") && m.contains("frey-law-2012-elbow"),
        "{m}"
    );
    let m = config_error(&base.replace("max_mass = 20.0", "max_mass = 20.0\ncolour = 1"));
    assert!(m.contains("my-task.toml") && m.contains("colour"), "{m}");
}

#[test]
fn forces_the_task_would_not_apply_are_refused_with_class_name_and_line() {
    // MoBL-ARMS 41 whole: its Ligaments and CoordinateLimitForces are refused, the first named
    // with its line, unless `muscles` selects the forces to use.
    let osim = PackagedModel::MoblArms41.osim();
    let text = std::fs::read_to_string(example("mobl-arms-41-7m.toml")).unwrap();
    let all = text
        .lines()
        .filter(|l| !l.starts_with("muscles = "))
        .collect::<Vec<_>>()
        .join("\n");
    let dir = tempfile::tempdir().unwrap();
    let config = dir.path().join("all.toml");
    std::fs::write(&config, all).unwrap();
    let m = TaskSpec::from_files(&osim, &config)
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("Ligament") && m.contains("CoordinateLimitForce") && m.contains("at line "),
        "{m}"
    );
    let spec = TaskSpec::from_files(&osim, &example("mobl-arms-41-7m.toml")).unwrap();
    assert_eq!(spec.model.muscles.len(), 7);
    let mut e = TaskEngine::new(spec).unwrap();
    let i = e.evaluate(&[50f64.to_radians()], &[5.0]).unwrap();
    assert!(i.required[0] > 0.0 && !i.failed(), "{i:?}");
}

#[test]
fn the_mobl_7m_config_gives_the_elbow_modules_required_moment_and_moment_arms() {
    // The same model and posture reached two ways: the config's preset and couplers, and
    // elbow::ElbowAtAngle (ArmPosture::MICHAUD_2023, the dumbbell through its own RNEA).
    use aviator_neck::elbow::ElbowAtAngle;
    let spec = TaskSpec::from_files(
        &PackagedModel::MoblArms41.osim(),
        &example("mobl-arms-41-7m.toml"),
    )
    .unwrap();
    let names: Vec<String> = spec.model.muscles.iter().map(|m| m.name.clone()).collect();
    let mut e = TaskEngine::new(spec).unwrap();
    for (deg, mass) in [(20.0f64, 0.0), (50.0, 10.0), (110.0, 4.5)] {
        let angle = deg.to_radians();
        let at = ElbowAtAngle::mobl(angle).unwrap();
        let i = e.evaluate(&[angle], &[mass]).unwrap();
        let want = at.required_moment(mass);
        assert!(
            (i.required[0] - want).abs() <= 1e-9 * (1.0 + want.abs()),
            "{deg} deg, {mass} kg: task {} N·m, elbow {want} N·m",
            i.required[0]
        );
        let muscles = ElbowAtAngle::mobl(angle).unwrap().muscles;
        assert_eq!(muscles.len(), names.len());
        for (k, name) in names.iter().enumerate() {
            assert_eq!(&muscles[k].hill.name, name);
            let (a, b) = (i.moment_arm[(k, 0)], muscles[k].moment_arm);
            assert!(
                (a - b).abs() <= 1e-12,
                "{name} at {deg} deg: {a} m vs {b} m"
            );
        }
    }
}
