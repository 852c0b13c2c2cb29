//! The packaged FMU through the `fmi` crate's FMI 2.0 importer: the full call sequence (against
//! the core run directly), independent instances (alternated and in threads), reset, saved and
//! serialized states, every illegal call sequence, refused values and refused state bytes.
//!
//! Needs `target/fmu/AviatorNeck.fmu`: `cargo run --release -p fmu-build` first.

mod fmi_support;

use std::ffi::CString;

use aviator_neck::fmi::fmu_state;
use aviator_neck::fmi::variables::Kind;
use aviator_neck::sim::{Inputs, Parameters, Simulator};
use fmi::fmi2::Fmi2Error;
use fmi::fmi2::binding;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};
use fmi_support::*;

const H: f64 = 0.01;

#[test]
fn full_call_sequence_matches_the_core_run_directly() {
    let import = import();
    let mut inst = import.instantiate_cs("sequence", false, true).unwrap();
    assert_eq!(Common::get_version(&inst), "2.0");
    assert_eq!(Common::get_types_platform(&inst), "default");
    Common::set_debug_logging(&mut inst, true, &["logAll"]).unwrap();
    // Inputs and parameters set while instantiated, as fmpy does.
    inst.set_real(&[vr(&import, "load_factor.z")], &[-3.0])
        .unwrap();
    inst.set_real(&[vr(&import, "helmet.mass")], &[2.0])
        .unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(1.0)).unwrap();
    inst.set_integer(&[vr(&import, "posture_preset")], &[0])
        .unwrap();
    let outputs = real_variables(&import);
    let mut y0 = vec![f64::NAN; outputs.len()];
    inst.get_real(&outputs, &mut y0).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let rows = run(&import, &mut inst, 0.0, H, 20, |k| -3.0 - 0.1 * k as f64);
    let mut held = [0];
    inst.get_boolean(&[vr(&import, "posture_held")], &mut held)
        .unwrap();
    assert!(held[0] == 0 || held[0] == 1);
    assert_eq!(inst.last_successful_time().unwrap(), 20.0 * H);
    assert!(!inst.terminated().unwrap());
    FmiInstance::terminate(&mut inst).unwrap();

    // The same run on the core directly.
    let model = aviator_neck::model::osim::read_osim_file(&neck_model_file()).unwrap();
    let mut params = Parameters::default();
    params.helmet.mass = 2.0;
    let mut sim = Simulator::new(model, params, 0.0).unwrap();
    let table = description().table;
    let read = |sim: &Simulator| -> Vec<f64> {
        table
            .variables()
            .iter()
            .filter_map(|v| match v.kind {
                Kind::RealParameter { get, .. } => Some(get(sim.parameters())),
                Kind::RealInput { get, .. } => Some(get(sim.inputs())),
                Kind::RealOutput { source, .. } => Some(sim.outputs().values()[source]),
                _ => None,
            })
            .collect()
    };
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -3.0;
    sim.set_inputs(inputs).unwrap();
    sim.refresh_outputs().unwrap();
    assert_eq!(read(&sim), y0, "every Real after initialisation");
    for (k, row) in rows.iter().enumerate() {
        let mut inputs = Inputs::default();
        inputs.load_factor.z = -3.0 - 0.1 * k as f64;
        sim.set_inputs(inputs).unwrap();
        sim.advance(H).unwrap();
        for (a, b) in read(&sim).iter().zip(row) {
            assert!(
                (a - b).abs() <= 1e-9 * (1.0 + a.abs()),
                "step {k}: core {a}, FMU {b}"
            );
        }
    }
}

#[test]
fn two_instances_stepped_alternately_equal_each_alone() {
    let import = import();
    let gz_a = |k: usize| -2.0 - 0.05 * k as f64;
    let gz_b = |k: usize| -6.0 + 0.05 * k as f64;
    let alone_a = run(
        &import,
        &mut initialised(&import, "alone-a", &[("helmet.mass", 1.0)]),
        0.0,
        H,
        30,
        gz_a,
    );
    let alone_b = run(
        &import,
        &mut initialised(&import, "alone-b", &[("helmet.mass", 3.0)]),
        0.0,
        H,
        30,
        gz_b,
    );
    let mut a = initialised(&import, "alt-a", &[("helmet.mass", 1.0)]);
    let mut b = initialised(&import, "alt-b", &[("helmet.mass", 3.0)]);
    for k in 0..30 {
        let ra = run(&import, &mut a, k as f64 * H, H, 1, |_| gz_a(k));
        let rb = run(&import, &mut b, k as f64 * H, H, 1, |_| gz_b(k));
        assert_eq!(ra[0], alone_a[k], "a at step {k}");
        assert_eq!(rb[0], alone_b[k], "b at step {k}");
    }
    // Their states differ (inputs and parameters are per instance).
    let sa = a.get_fmu_state().unwrap();
    let sb = b.get_fmu_state().unwrap();
    assert_ne!(
        a.serialize_fmu_state(&sa).unwrap(),
        b.serialize_fmu_state(&sb).unwrap()
    );
}

#[test]
fn instances_in_parallel_threads_equal_the_sequential_run() {
    let import = import();
    let sequential: Vec<Vec<Vec<f64>>> = (0..3)
        .map(|i| {
            let mut inst = initialised(
                &import,
                &format!("seq-{i}"),
                &[("load_factor.x", 0.1 * i as f64)],
            );
            run(&import, &mut inst, 0.0, H, 25, |k| -1.0 - 0.2 * k as f64)
        })
        .collect();
    // Instance<CS> is !Send, so the threads drive the raw binding of one loaded library.
    let binding = import.binding("AviatorNeck").unwrap();
    let guid = CString::new(import.model_description().guid.clone()).unwrap();
    let location = CString::new(import.canonical_resource_path_string()).unwrap();
    let outputs = real_variables(&import);
    let lx = vr(&import, "load_factor.x");
    let lz = vr(&import, "load_factor.z");
    let parallel: Vec<Vec<Vec<f64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..3)
            .map(|i| {
                let (binding, guid, location, outputs) = (&binding, &guid, &location, &outputs);
                s.spawn(move || unsafe {
                    let callbacks = fmi::fmi2::CallbackFunctions::default();
                    let name = CString::new(format!("par-{i}")).unwrap();
                    let c = binding.fmi2Instantiate(
                        name.as_ptr(),
                        binding::fmi2Type_fmi2CoSimulation,
                        guid.as_ptr(),
                        location.as_ptr(),
                        (&callbacks as *const fmi::fmi2::CallbackFunctions).cast(),
                        0,
                        0,
                    );
                    assert!(!c.is_null());
                    assert_eq!(binding.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
                    assert_eq!(binding.fmi2EnterInitializationMode(c), 0);
                    assert_eq!(binding.fmi2SetReal(c, &lx, 1, &(0.1 * i as f64)), 0);
                    assert_eq!(binding.fmi2ExitInitializationMode(c), 0);
                    let mut rows = Vec::new();
                    for k in 0..25 {
                        assert_eq!(binding.fmi2SetReal(c, &lz, 1, &(-1.0 - 0.2 * k as f64)), 0);
                        assert_eq!(binding.fmi2DoStep(c, k as f64 * H, H, 1), 0);
                        let mut y = vec![0.0; outputs.len()];
                        assert_eq!(
                            binding.fmi2GetReal(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()),
                            0
                        );
                        rows.push(y);
                    }
                    binding.fmi2FreeInstance(c);
                    rows
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel, sequential);
}

#[test]
fn reset_then_rerun_gives_the_same_numbers_and_the_defaults() {
    let import = import();
    let mut inst = import.instantiate_cs("reset", false, true).unwrap();
    let mass = vr(&import, "helmet.mass");
    let lz = vr(&import, "load_factor.z");
    let first_run = |inst: &mut fmi::fmi2::instance::InstanceCS| {
        inst.set_real(&[mass], &[2.5]).unwrap();
        FmiInstance::enter_initialization_mode(inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(inst).unwrap();
        run(&import, inst, 0.0, H, 15, |k| -1.0 - 0.3 * k as f64)
    };
    let first = first_run(&mut inst);
    FmiInstance::terminate(&mut inst).unwrap();
    FmiInstance::reset(&mut inst).unwrap();
    // Right after reset: every value at its default (read in initialisation mode).
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    let mut v = [0.0; 2];
    inst.get_real(&[mass, lz], &mut v).unwrap();
    assert_eq!(
        v,
        [
            Parameters::default().helmet.mass,
            Inputs::default().load_factor.z
        ]
    );
    FmiInstance::reset(&mut inst).unwrap();
    assert_eq!(first_run(&mut inst), first);
}

#[test]
fn get_set_and_serialize_round_trips_continue_bit_identically() {
    let import = import();
    let mut inst = initialised(&import, "roundtrip", &[("load_factor.z", -4.0)]);
    run(&import, &mut inst, 0.0, H, 10, |_| -4.0);
    let saved = inst.get_fmu_state().unwrap();
    let bytes = inst.serialize_fmu_state(&saved).unwrap();
    let gz = |k: usize| -4.0 - 0.1 * k as f64;
    let straight = run(&import, &mut inst, 10.0 * H, H, 10, gz);

    // Get/set in place, after the instance has moved on.
    inst.set_fmu_state(&saved).ok().unwrap();
    assert_eq!(inst.serialize_fmu_state(&saved).unwrap(), bytes);
    assert_eq!(run(&import, &mut inst, 10.0 * H, H, 10, gz), straight);

    // Serialize / deserialize into the same instance.
    let restored = inst.deserialize_fmu_state(&bytes).unwrap();
    inst.set_fmu_state(&restored).ok().unwrap();
    assert_eq!(inst.serialize_fmu_state(&restored).unwrap(), bytes);
    assert_eq!(run(&import, &mut inst, 10.0 * H, H, 10, gz), straight);

    // Into a fresh instance of the same FMU, even one never initialised.
    let mut other = import.instantiate_cs("roundtrip-2", false, true).unwrap();
    let s = other.deserialize_fmu_state(&bytes).unwrap();
    other.set_fmu_state(&s).ok().unwrap();
    assert_eq!(run(&import, &mut other, 10.0 * H, H, 10, gz), straight);
}

/// Runs `call` on a fresh instance brought to `phase` and checks it returns fmi2Error with the
/// illegal-sequence message.
fn expect_illegal(
    import: &fmi::fmi2::import::Fmi2Import,
    phase: &str,
    function: &str,
    call: impl FnOnce(&mut fmi::fmi2::instance::InstanceCS) -> Result<(), Fmi2Error>,
) {
    let name = format!("illegal-{function}-{phase}");
    let mut inst = import.instantiate_cs(&name, false, true).unwrap();
    let prepare: &[&str] = match phase {
        "instantiated" => &[],
        "initializationMode" => &["enter"],
        "stepComplete" => &["enter", "exit"],
        "terminated" => &["enter", "exit", "terminate"],
        "error" => &["error"],
        p => panic!("{p}"),
    };
    for step in prepare {
        match *step {
            "enter" => FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None)
                .map(|_| ())
                .unwrap(),
            "exit" => FmiInstance::exit_initialization_mode(&mut inst)
                .map(|_| ())
                .unwrap(),
            "terminate" => FmiInstance::terminate(&mut inst).map(|_| ()).unwrap(),
            "error" => assert!(inst.do_step(0.0, H, true).is_err()),
            _ => unreachable!(),
        }
    }
    assert!(
        matches!(call(&mut inst), Err(Fmi2Error::Error)),
        "{function} in {phase}"
    );
    assert_logged(
        &name,
        &format!("illegal call sequence: {function} in state {phase}"),
    );
    // The instance is now in the error state, from which reset recovers.
    FmiInstance::reset(&mut inst).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
}

#[test]
fn every_illegal_call_sequence_returns_error_without_crashing() {
    let import = import();
    let lz = vr(&import, "load_factor.z");
    for phase in ["initializationMode", "stepComplete", "terminated", "error"] {
        expect_illegal(&import, phase, "fmi2SetupExperiment", |i| {
            Common::setup_experiment(i, None, 0.0, None).map(|_| ())
        });
        expect_illegal(&import, phase, "fmi2EnterInitializationMode", |i| {
            Common::enter_initialization_mode(i).map(|_| ())
        });
    }
    for phase in ["instantiated", "stepComplete", "terminated", "error"] {
        expect_illegal(&import, phase, "fmi2ExitInitializationMode", |i| {
            Common::exit_initialization_mode(i).map(|_| ())
        });
    }
    for phase in ["instantiated", "initializationMode", "terminated", "error"] {
        expect_illegal(&import, phase, "fmi2DoStep", |i| {
            i.do_step(0.0, H, true).map(|_| ())
        });
    }
    for phase in ["instantiated", "initializationMode", "terminated", "error"] {
        expect_illegal(&import, phase, "fmi2Terminate", |i| {
            Common::terminate(i).map(|_| ())
        });
    }
    expect_illegal(&import, "instantiated", "fmi2GetReal", |i| {
        i.get_real(&[lz], &mut [0.0]).map(|_| ())
    });
    for phase in ["terminated", "error"] {
        expect_illegal(&import, phase, "fmi2SetReal", |i| {
            i.set_real(&[lz], &[-1.0]).map(|_| ())
        });
    }
    for phase in ["instantiated", "initializationMode", "stepComplete"] {
        expect_illegal(&import, phase, "fmi2CancelStep", |i| {
            i.cancel_step().map(|_| ())
        });
    }
    for phase in ["instantiated", "initializationMode"] {
        expect_illegal(&import, phase, "fmi2GetRealStatus", |i| {
            i.last_successful_time().map(|_| ())
        });
        expect_illegal(&import, phase, "fmi2GetBooleanStatus", |i| {
            i.terminated().map(|_| ())
        });
    }
}

#[test]
fn nan_inf_and_absurd_inputs_are_refused_with_the_variable_name() {
    let import = import();
    for (k, value) in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e9]
        .into_iter()
        .enumerate()
    {
        for name in [
            "load_factor.z",
            "angular_velocity.x",
            "posture.head_yaw",
            "helmet.mass",
        ] {
            let inst_name = format!("absurd-{k}-{name}");
            let mut inst = import.instantiate_cs(&inst_name, false, true).unwrap();
            assert!(matches!(
                inst.set_real(&[vr(&import, name)], &[value]),
                Err(Fmi2Error::Error)
            ));
            assert_logged(&inst_name, &format!("fmi2SetReal: {name} = "));
        }
    }
    let mut inst = import.instantiate_cs("absurd-code", false, true).unwrap();
    assert!(
        inst.set_integer(&[vr(&import, "fatigue.model")], &[7])
            .is_err()
    );
    assert_logged(
        "absurd-code",
        "fatigue.model = 7 is outside the allowed range [0, 3]",
    );
}

#[test]
fn stop_time_is_enforced_and_steps_must_be_positive() {
    let import = import();
    let mut inst = import.instantiate_cs("stop", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, Some(0.05)).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    inst.do_step(0.0, 0.02, true).unwrap();
    inst.do_step(0.02, 0.03, true).unwrap();
    assert!(inst.do_step(0.05, 0.01, true).is_err());
    assert_logged("stop", "past stopTime = 0.05 s");
    let inst = initialised(&import, "step-size", &[]);
    assert!(inst.do_step(0.0, 0.0, true).is_err());
    assert_logged(
        "step-size",
        "communicationStepSize = 0 s must be finite and positive",
    );
    // A legal-looking huge step is refused at once, naming the bound (10⁶ internal steps), not
    // run for hours.
    let inst = initialised(&import, "step-huge", &[]);
    assert!(inst.do_step(0.0, 1e6, true).is_err());
    assert_logged(
        "step-huge",
        "communicationStepSize = 1000000 is outside the allowed range [0, 1000] s (at most \
         1000000 internal steps per call)",
    );
    let inst = initialised(&import, "step-time", &[]);
    assert!(inst.do_step(1.0, 0.1, true).is_err());
    assert_logged(
        "step-time",
        "currentCommunicationPoint = 1 s does not match the FMU's time 0 s",
    );
}

#[test]
fn garbage_other_version_and_other_model_states_are_refused() {
    let import = import();
    let mut inst = initialised(&import, "bytes", &[]);
    let s = inst.get_fmu_state().unwrap();
    let good = inst.serialize_fmu_state(&s).unwrap();
    let reseal = |mut b: Vec<u8>| {
        let n = b.len() - 4;
        let crc = crc32fast::hash(&b[..n]);
        b[n..].copy_from_slice(&crc.to_le_bytes());
        b
    };
    let mut other_version = good.clone();
    other_version[8..12].copy_from_slice(&(fmu_state::FORMAT_VERSION + 1).to_le_bytes());
    let mut other_model = good.clone();
    other_model[20] ^= 0xff;
    let mut flipped = good.clone();
    flipped[good.len() / 3] ^= 0x10;
    let cases: Vec<(Vec<u8>, &str)> = vec![
        (Vec::new(), "shorter than"),
        (vec![0xA5; 4096], "magic bytes"),
        (
            (0..good.len()).map(|i| (i * 7919 % 251) as u8).collect(),
            "magic bytes",
        ),
        (reseal(other_version), "format version 2"),
        (reseal(other_model), "another model or another version"),
        (flipped, "CRC-32"),
        (good[..good.len() - 1].to_vec(), "payload bytes"),
    ];
    for (k, (bytes, reason)) in cases.into_iter().enumerate() {
        let name = format!("bytes-{k}");
        let mut fresh = import.instantiate_cs(&name, false, true).unwrap();
        assert!(
            matches!(fresh.deserialize_fmu_state(&bytes), Err(Fmi2Error::Error)),
            "{reason}"
        );
        assert_logged(&name, reason);
    }
    // The good bytes still load.
    let mut fresh = import.instantiate_cs("bytes-good", false, true).unwrap();
    fresh.deserialize_fmu_state(&good).unwrap();
}

#[test]
fn unsupported_functions_and_instantiate_failures_are_errors_with_a_reason() {
    let import = import();
    let binding = import.binding("AviatorNeck").unwrap();
    let callbacks = fmi::fmi2::CallbackFunctions::default();
    let location = CString::new(import.canonical_resource_path_string()).unwrap();
    let name = CString::new("wrong-guid").unwrap();
    let c = unsafe {
        binding.fmi2Instantiate(
            name.as_ptr(),
            binding::fmi2Type_fmi2CoSimulation,
            c"{00000000-0000-0000-0000-000000000000}".as_ptr(),
            location.as_ptr(),
            (&callbacks as *const fmi::fmi2::CallbackFunctions).cast(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert_logged("wrong-guid", "does not match this FMU's");
    let inst = initialised(&import, "unsupported", &[]);
    let lz = vr(&import, "load_factor.z");
    let out = vr(&import, "muscle.stern_mast.force");
    assert!(
        inst.get_directional_derivative(&[out], &[lz], &[1.0], &mut [0.0])
            .is_err()
    );
    assert_logged("unsupported", "providesDirectionalDerivative");
}

/// A host whose times are rounded (a CSV replay) is off by much more than round-off: within half
/// an internal step the FMU continues from the host's time with fmi2Warning naming the drift;
/// further off it is an error.
#[test]
fn communication_points_within_half_an_internal_step_are_taken_with_a_warning() {
    let import = import();
    let inst = initialised(&import, "drift", &[]);
    assert!(matches!(
        inst.do_step(0.0, 1.0 / 120.0, true),
        Ok(fmi::fmi2::Fmi2Res::OK)
    ));
    let rounded = 0.008333;
    assert!(matches!(
        inst.do_step(rounded, 1.0 / 120.0, true),
        Ok(fmi::fmi2::Fmi2Res::Warning)
    ));
    assert_logged(
        "drift",
        "currentCommunicationPoint = 0.008333 s differs from the FMU's time",
    );
    assert!(matches!(
        inst.do_step(rounded + 1.0 / 120.0, 1.0 / 120.0, true),
        Ok(fmi::fmi2::Fmi2Res::OK)
    ));
    let t = rounded + 2.0 / 120.0;
    assert!(inst.do_step(t + 6e-4, 0.01, true).is_err());
    assert_logged("drift", "at most half an internal step, 0.0005 s, apart");
}

/// `input_range` = 1: an out-of-range input (a crashed flight model's 354 G) is clamped with
/// fmi2Warning naming the variable, the value and the range, and the run goes on; NaN is still
/// refused; the default refuses.
#[test]
fn out_of_range_inputs_are_clamped_with_a_warning_when_asked() {
    let import = import();
    let lz = vr(&import, "load_factor.z");
    let mut inst = import.instantiate_cs("clamp", false, true).unwrap();
    inst.set_integer(&[vr(&import, "input_range")], &[1])
        .unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    assert!(matches!(
        inst.set_real(&[lz], &[-354.0]),
        Ok(fmi::fmi2::Fmi2Res::Warning)
    ));
    assert_logged(
        "clamp",
        "load_factor.z = -354 is outside the allowed range [-15, 15] g; clamped to -15",
    );
    let mut got = [0.0];
    inst.get_real(&[lz], &mut got).unwrap();
    assert_eq!(got[0], -15.0);
    inst.do_step(0.0, H, true).unwrap();
    assert!(inst.set_real(&[lz], &[f64::NAN]).is_err());

    let mut refusing = initialised(&import, "refuse", &[]);
    assert!(refusing.set_real(&[lz], &[-354.0]).is_err());
    assert_logged(
        "refuse",
        "load_factor.z = -354 is outside the allowed range [-15, 15] g",
    );
}
