//! A user's own model as an FMU: `fmu-build --osim data/arm26/arm26.osim --config
//! examples/own-model/arm26.toml` packages Arm26Hold.fmu, which the `fmi` crate's FMI 2.0
//! importer loads; a held dumbbell gives the core `TaskEngine`'s numbers to 1e-9, a heavier one
//! fails sooner, the GUID follows the model's and the config's contents, and a bad config is
//! refused with its key and a non-zero exit.
//!
//! The test runs the packager itself: the `fmu-build` binary and FMU library that `cargo run
//! --release -p fmu-build` last built (scripts/test.sh builds them before the tests); a stale
//! FMU shows as a GUID that differs from the code's.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use aviator_neck::fmi::Description;
use aviator_neck::fmi::osim_task::{OsimTask, TaskData};
use aviator_neck::model::packaged::PackagedModel;
use aviator_neck::osim_task::{TaskEngine, TaskSpec};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance};

const MUSCLES: [&str; 6] = ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"];
/// Communication step (s); the FMU's internal step is its default, 0.01 s.
const H: f64 = 0.1;
const INTERNAL: f64 = 0.01;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn config() -> PathBuf {
    root().join("examples/own-model/arm26.toml")
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

/// The packager as `cargo run --release -p fmu-build` last built it, with `--no-build` (the FMU's
/// library as it last built it): running cargo from here would rebuild the crate with
/// fmu-build's features and make the next `cargo test` rebuild it back.
fn fmu_build() -> std::process::Command {
    let exe = target_dir().join("release").join("fmu-build");
    assert!(
        exe.is_file(),
        "{} does not exist: run `cargo run --release -p fmu-build -- --osim \
         data/arm26/arm26.osim --config examples/own-model/arm26.toml` first (scripts/test.sh does)",
        exe.display()
    );
    let mut c = std::process::Command::new(exe);
    c.current_dir(root()).arg("--no-build");
    c
}

/// Packages the arm26 example once per test run and returns the FMU's path.
fn packaged() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let status = fmu_build()
            .arg("--osim")
            .arg(PackagedModel::Arm26.osim())
            .arg("--config")
            .arg(config())
            .status()
            .expect("fmu-build runs");
        assert!(status.success(), "fmu-build failed: {status}");
        let fmu = target_dir().join("fmu").join("Arm26Hold.fmu");
        assert!(fmu.is_file(), "{} was not written", fmu.display());
        fmu
    })
}

fn data() -> TaskData {
    TaskData::read(&PackagedModel::Arm26.osim(), &config()).unwrap()
}

fn import() -> Fmi2Import {
    let import: Fmi2Import = fmi::import::from_path(packaged()).unwrap();
    let want = Description::<OsimTask>::of(&data()).unwrap();
    let md = import.model_description();
    assert_eq!(md.guid, want.table.guid());
    assert_eq!(md.model_name, "Arm26Hold");
    import
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("no variable {name}"))
        .value_reference
}

/// The Real outputs compared, in order: required and reserve, then each muscle's force,
/// activation, MA, MR, MF.
fn output_names() -> Vec<String> {
    let mut names = vec![
        "r_elbow_flex.moment_required".to_string(),
        "r_elbow_flex.moment_reserve".to_string(),
    ];
    for m in MUSCLES {
        for q in ["force", "activation", "MA", "MR", "MF"] {
            names.push(format!("{m}.{q}"));
        }
    }
    names
}

fn read(import: &Fmi2Import, inst: &mut InstanceCS) -> (Vec<f64>, bool) {
    let vrs: Vec<u32> = output_names().iter().map(|n| vr(import, n)).collect();
    let mut y = vec![f64::NAN; vrs.len()];
    inst.get_real(&vrs, &mut y).unwrap();
    let mut failed = [0];
    inst.get_boolean(&[vr(import, "task_failed")], &mut failed)
        .unwrap();
    (y, failed[0] != 0)
}

fn started(import: &Fmi2Import, name: &str, angle: f64, mass: f64) -> InstanceCS {
    let mut inst = import.instantiate_cs(name, false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    inst.set_real(
        &[
            vr(import, "r_elbow_flex.angle_target"),
            vr(import, "dumbbell.mass"),
        ],
        &[angle, mass],
    )
    .unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    inst
}

/// The engine's outputs in [`output_names`] order.
fn engine_row(e: &TaskEngine) -> (Vec<f64>, bool) {
    let i = e.last();
    let mut y = vec![i.required[0], i.reserve[0]];
    for k in 0..MUSCLES.len() {
        y.push(i.force[k]);
        y.push(i.activation[k]);
        y.extend_from_slice(&i.compartments[k]);
    }
    (y, i.failed())
}

#[test]
fn a_held_dumbbell_gives_the_core_engines_numbers() {
    let import = import();
    let (angle, mass) = (std::f64::consts::FRAC_PI_2, 6.0);
    let mut inst = started(&import, "hold", angle, mass);
    let spec = TaskSpec::from_files(&PackagedModel::Arm26.osim(), &config()).unwrap();
    let mut engine = TaskEngine::new(spec).unwrap();
    engine.evaluate(&[angle], &[mass]).unwrap();
    let (y0, _) = read(&import, &mut inst);
    assert_eq!(y0, engine_row(&engine).0, "after initialisation");
    let per_step = (H / INTERNAL).round() as usize;
    let mut failed_at = None;
    let mut largest = 0.0f64;
    let mut reserve_held = 0.0f64;
    for k in 0..3000 {
        inst.do_step(k as f64 * H, H, true).unwrap();
        engine.evaluate(&[angle], &[mass]).unwrap();
        for _ in 0..per_step {
            engine.advance(INTERNAL).unwrap();
            engine.evaluate(&[angle], &[mass]).unwrap();
        }
        let (fmu, fmu_failed) = read(&import, &mut inst);
        let (core, core_failed) = engine_row(&engine);
        for ((name, a), b) in output_names().iter().zip(&fmu).zip(&core) {
            let d = (a - b).abs();
            largest = largest.max(d / (1.0 + b.abs()));
            assert!(
                d <= 1e-9 * (1.0 + b.abs()),
                "{name} at step {k}: {a} vs {b}"
            );
        }
        assert_eq!(fmu_failed, core_failed, "task_failed at step {k}");
        if fmu_failed && failed_at.is_none() {
            failed_at = Some((k + 1) as f64 * H);
        }
        if failed_at.is_none() {
            reserve_held = reserve_held.max(fmu[1].abs());
        }
    }
    let mf: f64 = (0..MUSCLES.len())
        .map(|k| read(&import, &mut inst).0[6 + 5 * k])
        .sum();
    assert!(mf > 0.5, "fatigue sum {mf}");
    let t = failed_at.expect("6 kg at 90 deg fails within 300 s");
    println!(
        "6 kg at 90 deg: required {:.3} N·m, reserve at the start {:.1e} N·m and at most \
         {reserve_held:.1e} N·m before task_failed at {t:.1} s; largest FMU-core difference \
         {largest:e}",
        y0[0], y0[1]
    );
}

fn time_to_failure(import: &Fmi2Import, mass: f64) -> f64 {
    let mut inst = started(
        import,
        &format!("m{mass}"),
        std::f64::consts::FRAC_PI_2,
        mass,
    );
    for k in 0..6000 {
        inst.do_step(k as f64 * H, H, true).unwrap();
        if read(import, &mut inst).1 {
            return (k + 1) as f64 * H;
        }
    }
    panic!("{mass} kg did not fail within 600 s");
}

#[test]
fn a_heavier_dumbbell_fails_sooner() {
    let import = import();
    let (light, heavy) = (time_to_failure(&import, 6.0), time_to_failure(&import, 9.0));
    assert!(heavy < light, "9 kg at {heavy} s, 6 kg at {light} s");
    println!("task_failed: 6 kg at {light:.1} s, 9 kg at {heavy:.1} s");
}

#[test]
fn the_guid_follows_the_model_and_the_config() {
    let osim = std::fs::read_to_string(PackagedModel::Arm26.osim()).unwrap();
    let text = std::fs::read_to_string(config()).unwrap();
    let guid = |osim: &str, config: &str| {
        let d = TaskData::new(osim, Path::new("arm26.osim"), config, Path::new("t.toml")).unwrap();
        Description::<OsimTask>::of(&d).unwrap().table.guid()
    };
    let base = guid(&osim, &text);
    assert_eq!(
        base,
        Description::<OsimTask>::of(&data()).unwrap().table.guid()
    );
    // The same variables, another fatigue preset: another GUID.
    let other = text.replace("rakshit-2021-elbow-flexor", "frey-law-2012-elbow");
    assert_ne!(guid(&osim, &other), base);
    // The same variables, a stronger BRA in the model file: another GUID.
    let stronger = osim.replacen(
        "<max_isometric_force>987.25999999999999</max_isometric_force>",
        "<max_isometric_force>1087.26</max_isometric_force>",
        1,
    );
    assert_ne!(stronger, osim, "the file has the BRA's F0 as expected");
    assert_ne!(guid(&stronger, &text), base);
}

#[test]
fn fmu_build_refuses_a_bad_config_naming_the_key_with_a_nonzero_exit() {
    packaged();
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(config()).unwrap();
    std::fs::write(
        &bad,
        text.replace(r#"body = "r_ulna_radius_hand""#, r#"body = "r_hand""#),
    )
    .unwrap();
    let out = fmu_build()
        .arg("--osim")
        .arg(PackagedModel::Arm26.osim())
        .arg("--config")
        .arg(&bad)
        .output()
        .expect("fmu-build runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(
        stderr.contains("bad.toml: load[0].body")
            && stderr.contains("\"r_hand\"")
            && stderr.contains("base, r_humerus, r_ulna_radius_hand"),
        "{stderr}"
    );
}

#[test]
fn the_fmu_ships_the_model_its_licence_config_and_provenance() {
    let path = packaged();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let arm26 = PackagedModel::Arm26;
    for (entry, file) in [
        (format!("resources/{}", arm26.osim_name()), arm26.osim()),
        (
            format!("resources/{}", arm26.license_name()),
            arm26.license(),
        ),
        ("resources/task.toml".to_string(), config()),
        (
            "resources/SOURCE.md".to_string(),
            arm26.dir().join("SOURCE.md"),
        ),
    ] {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(
            &mut zip
                .by_name(&entry)
                .unwrap_or_else(|_| panic!("{entry} missing from {}", path.display())),
            &mut bytes,
        )
        .unwrap();
        assert_eq!(bytes, std::fs::read(&file).unwrap(), "{entry}");
    }
}
