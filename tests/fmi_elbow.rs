//! The packaged ElbowFatigue.fmu through the `fmi` crate's FMI 2.0 importer: 60 s of a held
//! dumbbell at 50° (2M, 7M and 14M) gives the core engine's numbers (`ElbowStepper` called
//! directly), fatigue rises, the available moment falls, and `task_failed` turns true when
//! `static_hold` fails; a saved FMU state replays the same steps.
//!
//! Needs `target/fmu/ElbowFatigue.fmu`: `cargo run --release -p fmu-build -- --model elbow` first.

use std::path::PathBuf;

use aviator_neck::elbow::{
    ElbowArm, ElbowAtAngle, ElbowStepper, HoldSettings, MICHAUD_2023_FATIGUE, MICHAUD_2023_GROUP_B,
    ModelKind, STATIC_HOLD_ANGLE_DEG, michaud2023_model, static_hold,
};
use aviator_neck::fatigue::ThreeCcr;
use aviator_neck::fmi::Description;
use aviator_neck::fmi::elbow::{ElbowData, ElbowFatigue, TABLE_STEP_DEG};
use aviator_neck::model::elbow::ArmPosture;
use aviator_neck::model::packaged::PackagedModel;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};

const H: f64 = 0.01;
const STEPS: usize = 6000;

fn fmu_path() -> PathBuf {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"))
        .join("fmu")
        .join("ElbowFatigue.fmu")
}

fn import() -> Fmi2Import {
    let path = fmu_path();
    assert!(
        path.is_file(),
        "{} does not exist: build it with `cargo run --release -p fmu-build -- --model elbow`",
        path.display()
    );
    let import: Fmi2Import = fmi::import::from_path(&path).unwrap();
    let data = ElbowData::read(&PackagedModel::MoblArms41.osim()).unwrap();
    let want = Description::<ElbowFatigue>::of(&data).unwrap().table.guid();
    assert_eq!(
        import.model_description().guid,
        want,
        "{} is stale: rebuild it with `cargo run --release -p fmu-build -- --model elbow`",
        path.display()
    );
    import
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|_| panic!("no variable {name}"))
        .value_reference
}

const MUSCLES: [&str; 7] = [
    "TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA", "BRD",
];

/// (required, available, Σ MF over the muscles, task_failed, BIClong force) after a step.
type Row = (f64, f64, f64, bool, f64);

fn read(import: &Fmi2Import, inst: &mut InstanceCS) -> Row {
    let mut names = vec![
        "elbow.moment_required".to_string(),
        "elbow.moment_available".to_string(),
        "BIClong.force".to_string(),
    ];
    names.extend(MUSCLES.iter().map(|m| format!("{m}.MF")));
    let vrs: Vec<u32> = names.iter().map(|n| vr(import, n)).collect();
    let mut y = vec![f64::NAN; vrs.len()];
    inst.get_real(&vrs, &mut y).unwrap();
    let mut failed = [0];
    inst.get_boolean(&[vr(import, "task_failed")], &mut failed)
        .unwrap();
    (y[0], y[1], y[3..].iter().sum(), failed[0] != 0, y[2])
}

/// The dumbbell of the paper's hold for `kind`: 65 % of the fresh model's MVC at 50° less the
/// arm's own weight (kg), and the hold's failure time (s) from `static_hold`.
fn dumbbell_and_hold(kind: ModelKind) -> (f64, f64) {
    let at = ElbowAtAngle::mobl(STATIC_HOLD_ANGLE_DEG.to_radians()).unwrap();
    let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
    let (f, r, rm) = MICHAUD_2023_FATIGUE;
    let model = michaud2023_model(&mut arm, kind, ThreeCcr::new(f, r, rm), None).unwrap();
    let actuators = model.actuators(&at.muscles).unwrap();
    let mass = at
        .dumbbell_for_mvc(ElbowAtAngle::mvc(&actuators).unwrap(), 0.65)
        .unwrap();
    let run = static_hold(
        &actuators,
        &model.fatigue,
        at.required_moment(mass),
        &HoldSettings {
            dt: H,
            max_time: 600.0,
            criterion: model.criterion,
        },
    )
    .unwrap();
    (mass, run.failure_time.expect("the hold fails"))
}

#[test]
fn a_held_dumbbell_fatigues_and_fails_with_the_core_engine() {
    let import = import();
    let angle = STATIC_HOLD_ANGLE_DEG.to_radians();
    for (code, kind) in [
        (0, ModelKind::TwoMuscle),
        (1, ModelKind::SevenMuscle),
        (
            2,
            ModelKind::FourteenMuscle {
                fraction_a: MICHAUD_2023_GROUP_B.0,
            },
        ),
    ] {
        let (mass, t_hold) = dumbbell_and_hold(kind);
        let mut inst = import.instantiate_cs("elbow", false, true).unwrap();
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(60.0)).unwrap();
        inst.set_integer(&[vr(&import, "model")], &[code]).unwrap();
        inst.set_real(
            &[
                vr(&import, "hand_load.mass"),
                vr(&import, "elbow.angle_target"),
            ],
            &[mass, angle],
        )
        .unwrap();
        FmiInstance::exit_initialization_mode(&mut inst).unwrap();
        let mut rows = vec![read(&import, &mut inst)];
        let mut saved = None;
        for k in 0..STEPS {
            if k == 2000 {
                saved = Some(inst.get_fmu_state().unwrap());
            }
            inst.do_step(k as f64 * H, H, true).unwrap();
            rows.push(read(&import, &mut inst));
        }
        let names: Vec<String> = ["force", "moment"]
            .iter()
            .flat_map(|q| ["x", "y", "z"].map(|a| format!("elbow.reaction.{q}.{a}")))
            .collect();
        let vrs: Vec<u32> = names.iter().map(|n| vr(&import, n)).collect();
        let mut y = vec![f64::NAN; 6];
        inst.get_real(&vrs, &mut y).unwrap();
        // A saved state replays the same steps, bit for bit.
        inst.set_fmu_state(saved.as_ref().unwrap()).ok().unwrap();
        for k in 2000..2100 {
            inst.do_step(k as f64 * H, H, true).unwrap();
            let again = read(&import, &mut inst);
            assert_eq!(again, rows[k + 1], "replayed step {k}");
        }
        FmiInstance::terminate(&mut inst).unwrap();

        // The core engine directly, on the same tabulated arm.
        let mut arm = ElbowArm::mobl(&ArmPosture::MICHAUD_2023).unwrap();
        arm.tabulate(TABLE_STEP_DEG).unwrap();
        let (f, r, rm) = MICHAUD_2023_FATIGUE;
        let model = michaud2023_model(&mut arm, kind, ThreeCcr::new(f, r, rm), None).unwrap();
        // 2M: BIClong shows the lumped flexor's force in proportion to its F0.
        let biclong_share = {
            let f0 = |i: usize| arm.model().muscles[i].max_isometric_force;
            let flexors: f64 = (0..MUSCLES.len())
                .filter(|&i| model.flexor[i])
                .map(f0)
                .sum();
            f0(MUSCLES.iter().position(|m| *m == "BIClong").unwrap()) / flexors
        };
        let mut core = ElbowStepper::new(arm, model, angle, mass).unwrap();
        for (k, row) in rows.iter().enumerate() {
            if k > 0 {
                core.advance(H).unwrap();
            }
            let i = core.evaluate(angle, mass).unwrap();
            let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
            assert!(
                same(row.0, i.required) && same(row.1, i.available) && row.3 == i.failed(),
                "{} step {k}: FMU {row:?}, core required {} available {} failed {}",
                kind.label(),
                i.required,
                i.available,
                i.failed()
            );
            let biclong = match kind {
                ModelKind::TwoMuscle => biclong_share * i.force[0],
                ModelKind::SevenMuscle => i.force[3],
                ModelKind::FourteenMuscle { .. } => i.force[6] + i.force[7],
            };
            assert!(
                same(row.4, biclong),
                "{} step {k}: BIClong force {} in the FMU, {biclong} from the core",
                kind.label(),
                row.4
            );
        }

        // The elbow reaction of the last step is the core's.
        let r = core.last().reaction;
        let want: Vec<f64> = r.force.iter().chain(r.moment.iter()).copied().collect();
        for (name, (a, b)) in names.iter().zip(y.iter().zip(&want)) {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "{}: {name} {a} in the FMU, {b} from the core",
                kind.label()
            );
        }
        println!(
            "{}: elbow reaction at 60 s, humerus axes: force {:.2?} N, moment {:.3?} N·m",
            kind.label(),
            &y[..3],
            &y[3..]
        );

        let first = rows[0];
        let last = rows[STEPS];
        let t_fmu = rows
            .iter()
            .position(|r| r.3)
            .expect("task_failed turns true") as f64
            * H;
        println!(
            "{}: {mass:.3} kg, required {:.3} N·m, available {:.3} -> {:.3} N·m, sum MF {:.4} -> \
             {:.4}; task_failed from {t_fmu:.2} s, static_hold fails at {t_hold:.2} s",
            kind.label(),
            first.0,
            first.1,
            last.1,
            first.2,
            last.2
        );
        assert!(!first.3 && first.1 > first.0);
        assert!(
            last.2 > first.2 + 0.5,
            "{}: fatigue barely rose",
            kind.label()
        );
        for w in rows.windows(2) {
            assert!(w[1].1 <= w[0].1 + 1e-12, "the available moment rose");
            assert!(w[1].2 >= w[0].2 - 1e-12, "fatigue fell");
        }
        // Once failed, it stays failed while the load is held.
        let k_fail = (t_fmu / H).round() as usize;
        assert!(rows[k_fail..].iter().all(|r| r.3));
        // The FMU's path table against the hold's path model at 50°: within two steps.
        assert!(
            (t_fmu - t_hold).abs() <= 2.0 * H,
            "{}: task_failed at {t_fmu} s, static_hold at {t_hold} s",
            kind.label()
        );
    }
}

#[test]
fn inputs_outside_their_ranges_are_refused() {
    let import = import();
    let initialised = |name: &str| {
        let mut inst = import.instantiate_cs(name, false, true).unwrap();
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(&mut inst).unwrap();
        inst
    };
    // An fmi2Error ends an instance's useful life: one instance per refusal.
    for (name, value) in [("elbow.angle_target", 2.5), ("hand_load.mass", -1.0)] {
        let mut inst = initialised(name);
        assert!(inst.set_real(&[vr(&import, name)], &[value]).is_err());
    }
    let mut inst = initialised("elbow-5kg");
    inst.set_real(&[vr(&import, "hand_load.mass")], &[5.0])
        .unwrap();
    inst.do_step(0.0, 0.1, true).unwrap();
    let mut y = [0.0];
    inst.get_real(&[vr(&import, "elbow.moment_required")], &mut y)
        .unwrap();
    assert!(y[0] > 5.0, "required {} N·m for 5 kg at 50°", y[0]);
}

#[test]
fn the_fmu_ships_the_model_its_licence_and_its_required_citation() {
    let path = fmu_path();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
    let mobl = PackagedModel::MoblArms41;
    for (entry, file) in [
        (format!("resources/{}", mobl.osim_name()), mobl.osim()),
        (format!("resources/{}", mobl.license_name()), mobl.license()),
        (
            "resources/SOURCE.md".to_string(),
            mobl.dir().join("SOURCE.md"),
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
