//! `Simulator::advance` must not allocate: all memory is sized when the simulator is built.
//! Nor must the FMU's communication step (set the inputs, `fmi2DoStep`, get every output): the
//! outputs are copied into the instance's buffer and read at their offsets. A counting global
//! allocator sees every allocation made by this test binary.

mod dynamics_models;

mod alloc_counter;

use alloc_counter::count_allocations;

use aviator_neck::fmi::instance::Instance;
use aviator_neck::fmi::neck::AviatorNeck;
use aviator_neck::fmi::variables::{BaseType, Causality};
use aviator_neck::sim::{Inputs, Parameters, Simulator};
use dynamics_models::hyoid_csv::osim_model;

#[test]
fn the_counter_sees_allocations() {
    // Guards the guard: if counting were broken, the real test below would pass vacuously.
    let n = count_allocations(|| {
        let v: Vec<u8> = std::hint::black_box(Vec::with_capacity(64));
        drop(v);
    });
    assert_eq!(n, 1);
}

#[test]
fn advance_allocates_nothing() {
    let model = osim_model();
    let mut sim = Simulator::new(model, Parameters::default(), 0.0).unwrap();
    let mut inputs = Inputs::default();
    inputs.load_factor.z = -7.5;
    sim.set_inputs(inputs).unwrap();
    sim.advance(0.01).unwrap(); // warm-up: first step may settle solver state
    let n = count_allocations(|| {
        for _ in 0..20 {
            sim.advance(0.01).unwrap();
        }
    });
    assert_eq!(n, 0, "Simulator::advance allocated {n} times in 20 steps");
}

#[test]
fn an_fmu_communication_step_allocates_nothing() {
    let callbacks = fmi_sys::fmi2::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mut inst = Instance::<AviatorNeck>::new(osim_model(), callbacks, "alloc", false).unwrap();
    let vr = |name: &str| inst.table().by_name(name).unwrap().value_reference;
    let inputs = [
        vr("load_factor.x"),
        vr("load_factor.y"),
        vr("load_factor.z"),
    ];
    let outputs: Vec<u32> = inst
        .table()
        .variables()
        .iter()
        .filter(|v| v.causality() == Causality::Output && v.base_type() == BaseType::Real)
        .map(|v| v.value_reference)
        .collect();
    assert!(outputs.len() > 300, "{} Real outputs", outputs.len());
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut y = vec![0.0; outputs.len()];
    let mut t = 0.0;
    let mut step = |inst: &mut Instance<AviatorNeck>, y: &mut [f64]| {
        inst.set_real(&inputs, &[0.0, 0.0, -7.5]).unwrap();
        inst.do_step(t, 0.01).unwrap();
        inst.get_real(&outputs, y).unwrap();
        t += 0.01;
    };
    step(&mut inst, &mut y); // warm-up
    let n = count_allocations(|| {
        for _ in 0..10 {
            step(&mut inst, &mut y);
        }
    });
    assert_eq!(n, 0, "10 communication steps allocated {n} times");
    assert!(y.iter().any(|v| *v != 0.0) && y.iter().all(|v| v.is_finite()));
}
