//! The 34 exported FMI 2.0 functions (common + Co-Simulation). Each one: null checks, then
//! `catch_unwind`, then the state-machine check, then delegation to the instance (a
//! [`Component`]: an [`super::instance::Instance`] of whichever model the GUID chose). A panic
//! becomes `fmi2Fatal` with a log message, never an unwind into the host. Every signature is
//! checked at compile time against the fmi-sys typedefs (`const _: fmi2XxxTYPE = ...`).

#![allow(non_snake_case)]

use std::ffi::{CStr, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use fmi_sys::fmi2::*;

use super::component::{Component, Handle};
use super::instance::{Failure, INSTANCE_MAGIC, StateHandle};
use super::logging::Logger;
use super::models::{self, Request};
use super::resources;
use super::state_machine::{Call, Phase, allowed};

/// The host's C string: `Ok(None)` for NULL, an error naming `what` if it is not UTF-8.
unsafe fn c_str<'a>(p: fmi2String, what: &str) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: the host passes NUL-terminated strings that live for the duration of the call.
    let bytes = unsafe { CStr::from_ptr(p) };
    bytes.to_str().map(Some).map_err(|e| {
        format!(
            "{what} is not valid UTF-8 (invalid byte at offset {} of {})",
            e.valid_up_to(),
            bytes.to_bytes().len()
        )
    })
}

/// `n` elements at `p` (an empty slice for n = 0 whatever `p` is); None for a null `p`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the host promises `n` valid elements at `p` for the duration of the call.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Mutable counterpart of [`slice`].
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: as for `slice`, and the host gives us exclusive use of the buffer.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// The instance behind a component handle; None for NULL or a handle that is not a live
/// instance of this FMU.
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut dyn Component> {
    if c.is_null() {
        return None;
    }
    // SAFETY: a non-null component is one we returned from fmi2Instantiate; the magic number
    // catches a freed or foreign handle in the common cases.
    let handle = unsafe { &mut *(c as *mut Handle) };
    (handle.magic == INSTANCE_MAGIC).then_some(&mut *handle.component)
}

fn null_argument(what: &str) -> Failure {
    Failure::Error(format!("{what} is NULL"))
}

/// Runs `body` for `function` under the panic guard and the state machine, and turns its
/// result into a status (logging failures and moving to the error phase on fmi2Error).
pub(crate) fn run(
    inst: &mut dyn Component,
    function: &str,
    call: Call,
    body: impl FnOnce(&mut dyn Component) -> Result<(), Failure>,
) -> fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        if !allowed(call, inst.phase()) {
            let mut message = format!(
                "illegal call sequence: {function} in state {}",
                inst.phase()
            );
            if call == Call::CancelStep {
                message.push_str(
                    " (this FMU steps synchronously and never returns fmi2Pending, so there is \
                     no step to cancel)",
                );
            }
            inst.logger().error(&message);
            if inst.phase() != Phase::Fatal {
                inst.set_phase(Phase::Error);
            }
            return fmi2Status_fmi2Error;
        }
        let result = body(inst);
        let warned = inst.flush_warnings(function);
        match result {
            Ok(()) if warned => fmi2Status_fmi2Warning,
            Ok(()) => fmi2Status_fmi2OK,
            Err(failure) => {
                inst.report(function, &failure);
                match failure {
                    Failure::Error(_) => fmi2Status_fmi2Error,
                    Failure::Discard(_) => fmi2Status_fmi2Discard,
                }
            }
        }
    }));
    outcome.unwrap_or_else(|payload| {
        inst.set_phase(Phase::Fatal);
        inst.logger().fatal(&format!(
            "{function}: internal error (panic: {}); this instance cannot be used any more",
            panic_message(&*payload)
        ));
        fmi2Status_fmi2Fatal
    })
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "no message".to_string()
    }
}

/// Null check of the component, then [`run`].
unsafe fn guarded(
    c: fmi2Component,
    function: &str,
    call: Call,
    body: impl FnOnce(&mut dyn Component) -> Result<(), Failure>,
) -> fmi2Status {
    // SAFETY: forwarded contract of the exported function.
    match unsafe { instance(c) } {
        Some(inst) => run(inst, function, call, body),
        None => fmi2Status_fmi2Error,
    }
}

// ---- inquiry ----

/// `fmi2GetTypesPlatform`: "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

/// `fmi2GetVersion`: "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    fmi2Version.as_ptr().cast()
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetDebugLogging", Call::SetDebugLogging, |inst| {
            let list = slice(categories, nCategories).ok_or_else(|| null_argument("categories"))?;
            let mut names = Vec::with_capacity(list.len());
            for &p in list {
                let name = c_str(p, "a category name").map_err(Failure::Error)?;
                names.push(name.ok_or_else(|| null_argument("a category name"))?);
            }
            inst.logger()
                .set_debug_logging(loggingOn != 0, &names)
                .map_err(Failure::Error)
        })
    }
}
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

// ---- creation and destruction ----

/// `fmi2Instantiate`: the model whose GUID the host gives ([`models::MODELS`]), with its data
/// from `resources/`; NULL (after logging the reason, when there is a logger) on any failure.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null; valid only during this call, so it is copied.
    let callbacks = unsafe { *functions };
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: host strings valid during the call.
        let name = unsafe { c_str(instanceName, "instanceName") };
        let logger = Logger::new(
            callbacks,
            name.clone().ok().flatten().unwrap_or(""),
            loggingOn != 0,
        );
        let fail = |m: String| {
            logger.error(&format!("fmi2Instantiate: {m}"));
            std::ptr::null_mut()
        };
        let name = match name {
            Err(e) => return fail(e),
            Ok(None) => return fail("instanceName is NULL".into()),
            Ok(Some("")) => return fail("instanceName is empty".into()),
            Ok(Some(n)) => n,
        };
        if fmuType != fmi2Type_fmi2CoSimulation {
            return fail(format!(
                "fmuType = {fmuType}: this FMU supports Co-Simulation ({}) only",
                fmi2Type_fmi2CoSimulation
            ));
        }
        let guid = match unsafe { c_str(fmuGUID, "fmuGUID") } {
            Ok(Some(g)) => g,
            Ok(None) => return fail("fmuGUID is NULL".into()),
            Err(e) => return fail(e),
        };
        let location = match unsafe { c_str(fmuResourceLocation, "fmuResourceLocation") } {
            Ok(Some(l)) => l,
            Ok(None) => return fail("fmuResourceLocation is NULL".into()),
            Err(e) => return fail(e),
        };
        let dir = match resources::resource_dir_from_uri(location) {
            Ok(d) => d,
            Err(e) => return fail(e.to_string()),
        };
        let request = Request {
            guid,
            resource_dir: &dir,
            callbacks,
            instance_name: name,
            logging_on: loggingOn != 0,
        };
        match models::instantiate_by_guid(&request) {
            Ok(component) => Box::into_raw(Box::new(Handle::new(component))) as fmi2Component,
            Err(reason) => fail(reason),
        }
    }));
    result.unwrap_or_else(|payload| {
        // SAFETY: as above.
        let name = unsafe { c_str(instanceName, "instanceName") };
        Logger::new(callbacks, name.ok().flatten().unwrap_or(""), true).fatal(&format!(
            "fmi2Instantiate: internal error (panic: {})",
            panic_message(&*payload)
        ));
        std::ptr::null_mut()
    })
}
const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

/// `fmi2FreeInstance`: frees the instance and its saved states; NULL is a no-op.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: see `instance`.
    if unsafe { instance(c) }.is_none() {
        return;
    }
    // SAFETY: `c` is a live handle (checked above) from Box::into_raw in fmi2Instantiate, freed
    // only here; clearing the magic first makes a second free a no-op in the common case.
    let mut boxed = unsafe { Box::from_raw(c as *mut Handle) };
    boxed.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(move || drop(boxed)));
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

// ---- initialisation, termination, reset ----

/// `fmi2SetupExperiment`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetupExperiment", Call::SetupExperiment, |inst| {
            inst.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            )
        })
    }
}
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded(
            c,
            "fmi2EnterInitializationMode",
            Call::EnterInitializationMode,
            |inst| inst.enter_initialization_mode(),
        )
    }
}
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

/// `fmi2ExitInitializationMode`: builds the simulator from the parameters set.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe {
        guarded(
            c,
            "fmi2ExitInitializationMode",
            Call::ExitInitializationMode,
            |inst| inst.exit_initialization_mode(),
        )
    }
}
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

/// `fmi2Terminate`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { guarded(c, "fmi2Terminate", Call::Terminate, |inst| inst.terminate()) }
}
const _: fmi2TerminateTYPE = Some(fmi2Terminate);

/// `fmi2Reset`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { guarded(c, "fmi2Reset", Call::Reset, |inst| inst.reset()) }
}
const _: fmi2ResetTYPE = Some(fmi2Reset);

// ---- getting and setting values ----

/// `fmi2GetReal`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetReal", Call::GetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            let out = slice_mut(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.get_real(vr, out)
        })
    }
}
const _: fmi2GetRealTYPE = Some(fmi2GetReal);

/// `fmi2GetInteger`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetInteger", Call::GetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            let out = slice_mut(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.get_integer(vr, out)
        })
    }
}
const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

/// `fmi2GetBoolean`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetBoolean", Call::GetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            let out = slice_mut(value, nvr).ok_or_else(|| null_argument("value"))?;
            let mut flags = vec![false; nvr];
            inst.get_boolean(vr, &mut flags)?;
            for (o, f) in out.iter_mut().zip(flags) {
                *o = if f {
                    fmi2True as fmi2Boolean
                } else {
                    fmi2False as fmi2Boolean
                };
            }
            Ok(())
        })
    }
}
const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

/// `fmi2GetString`: there are no String variables.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetString", Call::GetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            slice_mut(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.no_string(vr)
        })
    }
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

/// `fmi2SetReal`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetReal", Call::SetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            let values = slice(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.set_real(vr, values)
        })
    }
}
const _: fmi2SetRealTYPE = Some(fmi2SetReal);

/// `fmi2SetInteger`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetInteger", Call::SetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            let values = slice(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.set_integer(vr, values)
        })
    }
}
const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

/// `fmi2SetBoolean`: no Boolean variable is settable.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetBoolean", Call::SetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            slice(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.set_boolean(vr)
        })
    }
}
const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

/// `fmi2SetString`: there are no String variables.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetString", Call::SetValues, |inst| {
            let vr = slice(vr, nvr).ok_or_else(|| null_argument("vr"))?;
            slice(value, nvr).ok_or_else(|| null_argument("value"))?;
            inst.no_string(vr)
        })
    }
}
const _: fmi2SetStringTYPE = Some(fmi2SetString);

// ---- FMU states ----

/// `fmi2GetFMUstate`: a new state, or into `*FMUstate` if it is one of this instance's.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetFMUstate", Call::FmuState, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            let existing = *FMUstate;
            let handle =
                inst.get_fmu_state((!existing.is_null()).then_some(existing as StateHandle))?;
            *FMUstate = handle as fmi2FMUstate;
            Ok(())
        })
    }
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

/// `fmi2SetFMUstate`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SetFMUstate", Call::FmuState, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            inst.set_fmu_state(FMUstate as StateHandle)
        })
    }
}
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL; a NULL state is ignored.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2FreeFMUstate", Call::FmuState, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            if (*FMUstate).is_null() {
                return Ok(());
            }
            inst.free_fmu_state(*FMUstate as StateHandle)?;
            *FMUstate = std::ptr::null_mut();
            Ok(())
        })
    }
}
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SerializedFMUstateSize", Call::FmuState, |inst| {
            if FMUstate.is_null() || size.is_null() {
                return Err(null_argument("FMUstate or size"));
            }
            *size = inst.serialize_fmu_state(FMUstate as StateHandle)?.len();
            Ok(())
        })
    }
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

/// `fmi2SerializeFMUstate`: `size` must be at least what fmi2SerializedFMUstateSize said.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2SerializeFMUstate", Call::FmuState, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            let bytes = inst.serialize_fmu_state(FMUstate as StateHandle)?;
            if size < bytes.len() {
                return Err(Failure::Error(format!(
                    "size = {size} bytes is smaller than the serialized state ({} bytes, from \
                     fmi2SerializedFMUstateSize)",
                    bytes.len()
                )));
            }
            let out = slice_mut(serializedState as *mut u8, bytes.len())
                .ok_or_else(|| null_argument("serializedState"))?;
            out.copy_from_slice(&bytes);
            Ok(())
        })
    }
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

/// `fmi2DeSerializeFMUstate`: refuses bytes from another model or version, or corrupt ones.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2DeSerializeFMUstate", Call::FmuState, |inst| {
            if FMUstate.is_null() {
                return Err(null_argument("FMUstate"));
            }
            let bytes = slice(serializedState as *const u8, size)
                .ok_or_else(|| null_argument("serializedState"))?;
            let handle = inst.deserialize_fmu_state(bytes)?;
            *FMUstate = handle as fmi2FMUstate;
            Ok(())
        })
    }
}
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

// ---- not provided (capability flags false) ----

/// `fmi2GetDirectionalDerivative`: not provided (`providesDirectionalDerivative="false"`).
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(
            c,
            "fmi2GetDirectionalDerivative",
            Call::GetDirectionalDerivative,
            |_| {
                Err(Failure::Error(
                    "not provided by this FMU (providesDirectionalDerivative=\"false\")".into(),
                ))
            },
        )
    }
}
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

/// `fmi2SetRealInputDerivatives`: not provided (`canInterpolateInputs="false"`).
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(
            c,
            "fmi2SetRealInputDerivatives",
            Call::SetRealInputDerivatives,
            |_| {
                Err(Failure::Error(
                    "not provided by this FMU (canInterpolateInputs=\"false\"): inputs are held \
                 constant over each communication step"
                        .into(),
                ))
            },
        )
    }
}
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

/// `fmi2GetRealOutputDerivatives`: not provided (`maxOutputDerivativeOrder="0"`).
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(
            c,
            "fmi2GetRealOutputDerivatives",
            Call::GetRealOutputDerivatives,
            |_| {
                Err(Failure::Error(
                    "not provided by this FMU (maxOutputDerivativeOrder=\"0\")".into(),
                ))
            },
        )
    }
}
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

// ---- stepping ----

/// `fmi2DoStep`: advances exactly to `currentCommunicationPoint + communicationStepSize`.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2DoStep", Call::DoStep, |inst| {
            inst.do_step(currentCommunicationPoint, communicationStepSize)
        })
    }
}
const _: fmi2DoStepTYPE = Some(fmi2DoStep);

/// `fmi2CancelStep`: always an illegal call (there is never a step in progress).
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsafe { guarded(c, "fmi2CancelStep", Call::CancelStep, |_| Ok(())) }
}
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

/// `fmi2GetStatus`: fmi2DoStepStatus exists only for asynchronous steps; fmi2Discard.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetStatus", Call::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            Err(inst.unavailable_status(s))
        })
    }
}
const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetRealStatus", Call::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            *value = inst.real_status(s)?;
            Ok(())
        })
    }
}
const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

/// `fmi2GetIntegerStatus`: no Integer status kind exists; fmi2Discard.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetIntegerStatus", Call::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            Err(inst.unavailable_status(s))
        })
    }
}
const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

/// `fmi2GetBooleanStatus`: fmi2Terminated (true after a discarded step).
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetBooleanStatus", Call::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            let b = inst.boolean_status(s)?;
            *value = if b {
                fmi2True as fmi2Boolean
            } else {
                fmi2False as fmi2Boolean
            };
            Ok(())
        })
    }
}
const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

/// `fmi2GetStringStatus`: fmi2PendingStatus exists only for asynchronous steps; fmi2Discard.
///
/// # Safety
/// FMI 2.0 calling contract.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        guarded(c, "fmi2GetStringStatus", Call::GetStatus, |inst| {
            if value.is_null() {
                return Err(null_argument("value"));
            }
            Err(inst.unavailable_status(s))
        })
    }
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Description;
    use crate::fmi::test_support::{capturing_callbacks, messages, neck_model_file};
    use std::ffi::CString;
    use std::path::PathBuf;

    /// A resources folder whose path has a space and a '#', holding the neck model.
    struct Resources {
        _dir: tempfile::TempDir,
        path: PathBuf,
        guid: CString,
    }

    fn resources() -> Resources {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("my fmu #1").join("resources");
        std::fs::create_dir_all(&path).unwrap();
        let osim = neck_model_file();
        std::fs::copy(&osim, path.join(osim.file_name().unwrap())).unwrap();
        let model = crate::fmi::resources::load_model(&path).unwrap();
        let guid = CString::new(Description::new(&model).unwrap().table.guid()).unwrap();
        Resources {
            _dir: dir,
            path,
            guid,
        }
    }

    fn uri(path: &std::path::Path) -> CString {
        CString::new(url::Url::from_file_path(path).unwrap().as_str()).unwrap()
    }

    unsafe fn instantiate(name: &str, r: &Resources, location: &CString) -> fmi2Component {
        let name = CString::new(name).unwrap();
        let callbacks = capturing_callbacks();
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                r.guid.as_ptr(),
                location.as_ptr(),
                &callbacks,
                0,
                1,
            )
        }
    }

    /// The neck instance behind a live handle.
    fn neck<'a>(c: fmi2Component) -> &'a mut crate::fmi::instance::Instance {
        unsafe { instance(c) }
            .unwrap()
            .as_any()
            .downcast_mut()
            .expect("a neck instance")
    }

    fn vr(c: fmi2Component, name: &str) -> u32 {
        neck(c).table().by_name(name).unwrap().value_reference
    }

    #[test]
    fn inquiry_functions() {
        let platform = unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) };
        assert_eq!(platform.to_str(), Ok("default"));
        let version = unsafe { CStr::from_ptr(fmi2GetVersion()) };
        assert_eq!(version.to_str(), Ok("2.0"));
    }

    #[test]
    fn full_sequence_through_the_c_interface() {
        let r = resources();
        unsafe {
            let c = instantiate("c-full", &r, &uri(&r.path));
            assert!(!c.is_null(), "{:?}", messages("c-full"));
            let lz = vr(c, "load_factor.z");
            let preset = vr(c, "posture_preset");
            let held = vr(c, "posture_held");
            let force = vr(c, "level.C7_T1.reaction.force.y");
            assert_eq!(
                fmi2SetReal(c, &lz, 1, &-7.0),
                fmi2Status_fmi2OK,
                "inputs settable when instantiated"
            );
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0),
                fmi2Status_fmi2OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2SetInteger(c, &preset, 1, &1), fmi2Status_fmi2OK);
            let mut y = f64::NAN;
            assert_eq!(
                fmi2GetReal(c, &force, 1, &mut y),
                fmi2Status_fmi2OK,
                "outputs in init mode"
            );
            assert!(y.is_finite());
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            for k in 0..4 {
                assert_eq!(fmi2DoStep(c, 0.25 * k as f64, 0.25, 1), fmi2Status_fmi2OK);
            }
            let mut b = 7;
            assert_eq!(fmi2GetBoolean(c, &held, 1, &mut b), fmi2Status_fmi2OK);
            assert!(b == 0 || b == 1);
            let mut code = -1;
            assert_eq!(fmi2GetInteger(c, &preset, 1, &mut code), fmi2Status_fmi2OK);
            assert_eq!(code, 1);
            let mut t = 0.0;
            assert_eq!(
                fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t),
                fmi2Status_fmi2OK
            );
            assert_eq!(t, 1.0);
            let mut term = 1;
            assert_eq!(
                fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut term),
                fmi2Status_fmi2OK
            );
            assert_eq!(term, 0);
            assert_eq!(
                fmi2DoStep(c, 1.0, 0.25, 1),
                fmi2Status_fmi2Error,
                "past stopTime"
            );
            assert!(
                messages("c-full")
                    .iter()
                    .any(|m| m.contains("past stopTime"))
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn resource_location_forms_are_understood() {
        let r = resources();
        let plain = r.path.to_str().unwrap();
        for (k, location) in [
            uri(&r.path),
            CString::new(format!("{}/", uri(&r.path).to_str().unwrap())).unwrap(),
            CString::new(format!(
                "file:{}",
                uri(&r.path).to_str().unwrap().trim_start_matches("file://")
            ))
            .unwrap(),
            CString::new(plain).unwrap(),
        ]
        .iter()
        .enumerate()
        {
            let name = format!("c-uri-{k}");
            let c = unsafe { instantiate(&name, &r, location) };
            assert!(!c.is_null(), "{location:?}: {:?}", messages(&name));
            unsafe { fmi2FreeInstance(c) };
        }
    }

    #[test]
    fn instantiate_refuses_bad_arguments_with_a_logged_reason() {
        let r = resources();
        let good = uri(&r.path);
        let name = CString::new("c-bad").unwrap();
        let callbacks = capturing_callbacks();
        let call = |name: &CString,
                    kind,
                    guid: &CString,
                    location: *const c_char,
                    cb: *const fmi2CallbackFunctions| unsafe {
            fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), location, cb, 0, 0)
        };
        assert!(
            call(
                &name,
                fmi2Type_fmi2CoSimulation,
                &r.guid,
                good.as_ptr(),
                std::ptr::null()
            )
            .is_null()
        );
        let cases: [(fmi2Type, CString, *const c_char, &str); 7] = [
            (
                fmi2Type_fmi2CoSimulation,
                CString::new(b"{bad \xff utf-8}".to_vec()).unwrap(),
                good.as_ptr(),
                "fmuGUID is not valid UTF-8 (invalid byte at offset 5 of 13)",
            ),
            (
                fmi2Type_fmi2CoSimulation,
                r.guid.clone(),
                c"file:///caf\xe9/resources".as_ptr(),
                "fmuResourceLocation is not valid UTF-8",
            ),
            (
                fmi2Type_fmi2ModelExchange,
                r.guid.clone(),
                good.as_ptr(),
                "Co-Simulation",
            ),
            (
                fmi2Type_fmi2CoSimulation,
                CString::new("{wrong}").unwrap(),
                good.as_ptr(),
                "does not match",
            ),
            (
                fmi2Type_fmi2CoSimulation,
                r.guid.clone(),
                std::ptr::null(),
                "fmuResourceLocation is NULL",
            ),
            (
                fmi2Type_fmi2CoSimulation,
                r.guid.clone(),
                c"http://x/resources".as_ptr(),
                "scheme \"http\"",
            ),
            (
                fmi2Type_fmi2CoSimulation,
                r.guid.clone(),
                c"file:///nonexistent/resources".as_ptr(),
                "cannot be read",
            ),
        ];
        // An instance name that is not UTF-8 is said to be so, not NULL (logged under no name).
        let bad_name = CString::new(b"n\xc3".to_vec()).unwrap();
        let before = messages("").len();
        assert!(
            call(
                &bad_name,
                fmi2Type_fmi2CoSimulation,
                &r.guid,
                good.as_ptr(),
                &callbacks
            )
            .is_null()
        );
        let log = messages("");
        assert!(
            log[before..]
                .iter()
                .any(|m| m.contains("instanceName is not valid UTF-8")),
            "{log:?}"
        );
        for (kind, guid, location, reason) in cases {
            let before = messages("c-bad").len();
            assert!(
                call(&name, kind, &guid, location, &callbacks).is_null(),
                "{reason}"
            );
            let log = messages("c-bad");
            assert!(
                log[before..].iter().any(|m| m.contains(reason)),
                "{reason}: {log:?}"
            );
        }
        // A corrupt model file.
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("neck.osim"),
            "<OpenSimDocument><Model name=",
        )
        .unwrap();
        let corrupt = uri(dir.path());
        assert!(
            call(
                &name,
                fmi2Type_fmi2CoSimulation,
                &r.guid,
                corrupt.as_ptr(),
                &callbacks
            )
            .is_null()
        );
        assert!(messages("c-bad").iter().any(|m| m.contains("neck.osim")));
        // An empty instance name.
        let empty = CString::new("").unwrap();
        assert!(
            call(
                &empty,
                fmi2Type_fmi2CoSimulation,
                &r.guid,
                good.as_ptr(),
                &callbacks
            )
            .is_null()
        );
        assert!(messages("").iter().any(|m| m.contains("instanceName")));
        // A NULL logger is tolerated.
        let mut quiet = callbacks;
        quiet.logger = None;
        let c = call(
            &name,
            fmi2Type_fmi2CoSimulation,
            &r.guid,
            good.as_ptr(),
            &quiet,
        );
        assert!(!c.is_null());
        unsafe { fmi2FreeInstance(c) };
    }

    #[test]
    fn null_pointers_are_errors_not_crashes() {
        let r = resources();
        unsafe {
            let null = std::ptr::null_mut();
            assert_eq!(fmi2EnterInitializationMode(null), fmi2Status_fmi2Error);
            fmi2FreeInstance(null);
            let c = instantiate("c-null", &r, &uri(&r.path));
            assert_eq!(
                fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null()),
                fmi2Status_fmi2OK
            );
            assert_eq!(
                fmi2SetReal(c, std::ptr::null(), 2, std::ptr::null()),
                fmi2Status_fmi2Error
            );
            assert!(
                messages("c-null")
                    .iter()
                    .any(|m| m == "fmi2SetReal: vr is NULL")
            );
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            assert_eq!(
                fmi2GetFMUstate(c, std::ptr::null_mut()),
                fmi2Status_fmi2Error
            );
            fmi2Reset(c);
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                fmi2FreeFMUstate(c, &mut s),
                fmi2Status_fmi2OK,
                "freeing NULL is ignored"
            );
            let mut foreign = 0u64;
            assert_eq!(
                fmi2SetFMUstate(c, (&mut foreign as *mut u64).cast()),
                fmi2Status_fmi2Error
            );
            fmi2Reset(c);
            assert_eq!(
                fmi2SetDebugLogging(c, 1, 1, std::ptr::null()),
                fmi2Status_fmi2Error
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn illegal_calls_and_unsupported_functions_say_why() {
        let r = resources();
        unsafe {
            let c = instantiate("c-illegal", &r, &uri(&r.path));
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2Status_fmi2Error);
            assert!(
                messages("c-illegal")
                    .iter()
                    .any(|m| m == "illegal call sequence: fmi2DoStep in state instantiated")
            );
            assert_eq!(instance(c).unwrap().phase(), Phase::Error);
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            let d: *mut f64 = &mut 0.0;
            let calls: [(&dyn Fn() -> fmi2Status, &str); 4] = [
                (
                    &|| {
                        fmi2GetDirectionalDerivative(
                            c,
                            std::ptr::null(),
                            0,
                            std::ptr::null(),
                            0,
                            std::ptr::null(),
                            d,
                        )
                    },
                    "providesDirectionalDerivative",
                ),
                (
                    &|| {
                        fmi2SetRealInputDerivatives(
                            c,
                            std::ptr::null(),
                            0,
                            std::ptr::null(),
                            std::ptr::null(),
                        )
                    },
                    "canInterpolateInputs",
                ),
                (
                    &|| fmi2GetRealOutputDerivatives(c, std::ptr::null(), 0, std::ptr::null(), d),
                    "maxOutputDerivativeOrder",
                ),
                (&|| fmi2CancelStep(c), "no step to cancel"),
            ];
            for (call, reason) in calls {
                assert_eq!(call(), fmi2Status_fmi2Error, "{reason}");
                assert!(
                    messages("c-illegal").iter().any(|m| m.contains(reason)),
                    "{reason}"
                );
                assert_eq!(instance(c).unwrap().phase(), Phase::Error);
                fmi2Reset(c);
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
                fmi2EnterInitializationMode(c);
                fmi2ExitInitializationMode(c);
            }
            // No String variables, and no settable Boolean.
            let held = vr(c, "posture_held");
            let mut text: fmi2String = std::ptr::null();
            assert_eq!(fmi2GetString(c, &held, 1, &mut text), fmi2Status_fmi2Error);
            assert!(
                messages("c-illegal")
                    .iter()
                    .any(|m| m.contains("no String variable has value reference"))
            );
            fmi2Reset(c);
            let none = c"x".as_ptr();
            assert_eq!(fmi2SetString(c, &held, 1, &none), fmi2Status_fmi2Error);
            fmi2Reset(c);
            assert_eq!(fmi2SetBoolean(c, &held, 1, &1), fmi2Status_fmi2Error);
            assert!(
                messages("c-illegal")
                    .iter()
                    .any(|m| m.contains("posture_held is an output"))
            );
            fmi2Reset(c);
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            let mut st = fmi2Status_fmi2OK;
            assert_eq!(
                fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut st),
                fmi2Status_fmi2Discard
            );
            let mut i = 0;
            assert_eq!(
                fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
                fmi2Status_fmi2Discard
            );
            let mut s: fmi2String = std::ptr::null();
            assert_eq!(
                fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut s),
                fmi2Status_fmi2Discard
            );
            assert_eq!(
                instance(c).unwrap().phase(),
                Phase::StepComplete,
                "discarded queries change nothing"
            );
            let unknown = CString::new("logEvents").unwrap();
            let list = [unknown.as_ptr()];
            assert_eq!(
                fmi2SetDebugLogging(c, 1, 1, list.as_ptr()),
                fmi2Status_fmi2Error
            );
            assert!(
                messages("c-illegal")
                    .iter()
                    .any(|m| m.contains("unknown log category \"logEvents\""))
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn a_discarded_step_reports_terminated_and_the_last_good_time_through_the_c_interface() {
        // No input within the validated ranges makes the core fail a step, so the failure is
        // injected; everything from fmi2DoStep's return status on is the exported code path a
        // host (fmpy: fmi2Discard, then fmi2GetBooleanStatus(fmi2Terminated)) walks.
        let r = resources();
        unsafe {
            let c = instantiate("c-discard", &r, &uri(&r.path));
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            fmi2ExitInitializationMode(c);
            assert_eq!(fmi2DoStep(c, 0.0, 0.01, 1), fmi2Status_fmi2OK);
            neck(c).inject_step_failure = Some(crate::sim::SimError::StepFailed {
                time: 0.015,
                reason: "the state became non-finite".into(),
            });
            assert_eq!(fmi2DoStep(c, 0.01, 0.01, 1), fmi2Status_fmi2Discard);
            assert!(
                messages("c-discard")
                    .iter()
                    .any(|m| m.contains("non-finite") && m.contains("fmi2Terminated = true"))
            );
            let mut term = 0;
            assert_eq!(
                fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut term),
                fmi2Status_fmi2OK
            );
            assert_eq!(term, 1);
            let mut t = f64::NAN;
            assert_eq!(
                fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t),
                fmi2Status_fmi2OK
            );
            assert_eq!(t, 0.015);
            // Outputs stay readable; further steps are refused rather than retried.
            let force = vr(c, "level.C7_T1.reaction.force.y");
            let mut y = f64::NAN;
            assert_eq!(fmi2GetReal(c, &force, 1, &mut y), fmi2Status_fmi2OK);
            assert!(y.is_finite());
            assert_eq!(fmi2DoStep(c, 0.015, 0.01, 1), fmi2Status_fmi2Error);
            assert!(
                messages("c-discard")
                    .iter()
                    .any(|m| m.contains("illegal call sequence: fmi2DoStep"))
            );
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2OK);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn a_panic_becomes_fatal_and_the_instance_refuses_everything_after() {
        let r = resources();
        unsafe {
            let c = instantiate("c-panic", &r, &uri(&r.path));
            let inst = instance(c).unwrap();
            let status = run(inst, "fmi2DoStep", Call::DoStep, |_| Ok(()));
            assert_eq!(
                status, fmi2Status_fmi2Error,
                "DoStep is illegal when instantiated"
            );
            fmi2Reset(c);
            let status = run(instance(c).unwrap(), "fmi2SetReal", Call::SetValues, |_| {
                panic!("boom")
            });
            assert_eq!(status, fmi2Status_fmi2Fatal);
            assert!(
                messages("c-panic")
                    .iter()
                    .any(|m| m.contains("fmi2SetReal: internal error (panic: boom)"))
            );
            assert_eq!(fmi2Reset(c), fmi2Status_fmi2Error);
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                fmi2Status_fmi2Error
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn serialized_states_through_the_c_interface() {
        let r = resources();
        unsafe {
            let c = instantiate("c-serial", &r, &uri(&r.path));
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Status_fmi2OK);
            let mut n = 0usize;
            assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), fmi2Status_fmi2OK);
            let mut buf = vec![0 as fmi2Byte; n];
            assert_eq!(
                fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n - 1),
                fmi2Status_fmi2Error
            );
            fmi2Reset(c);
            assert_eq!(
                fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), n),
                fmi2Status_fmi2OK
            );
            let mut t: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut t),
                fmi2Status_fmi2OK
            );
            assert!(!t.is_null() && t != s);
            assert_eq!(fmi2SetFMUstate(c, t), fmi2Status_fmi2OK);
            buf[n / 2] = buf[n / 2].wrapping_add(1);
            let mut u: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr(), n, &mut u),
                fmi2Status_fmi2Error
            );
            assert!(u.is_null());
            assert!(messages("c-serial").iter().any(|m| m.contains("CRC-32")));
            fmi2Reset(c);
            assert_eq!(fmi2FreeFMUstate(c, &mut s), fmi2Status_fmi2OK);
            assert!(s.is_null());
            // t is still owned by the instance and freed with it.
            fmi2FreeInstance(c);
        }
    }
}
