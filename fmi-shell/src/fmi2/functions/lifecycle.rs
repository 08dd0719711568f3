//! Creation, destruction, logging switches and the initialization / termination calls.

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{instance_mut, panic_text, read_slice, read_str, with_instance};
use crate::fmi2::instance::{c_string, log_raw, CallResult, Core, Instance, Refusal};
use crate::fmi2::state::{Call, State};
use crate::fmi2::types::*;
use crate::{Model, Status};

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate: NULL (after telling the logger why) unless the callbacks, the name, the
/// type (co-simulation only) and the GUID are right.
///
/// # Safety
/// Pointer arguments must be NULL or valid for reads (strings NUL-terminated).
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String, fmu_type: fmi2Type, fmu_guid: fmi2String, _fmu_resource_location: fmi2String, functions: *const fmi2CallbackFunctions, _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // Without callbacks and a logger the environment could never learn why a call failed.
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let callbacks = *functions;
    if callbacks.logger.is_none() {
        return std::ptr::null_mut();
    }
    let outcome = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Instance<M>>, (String, String)> {
        let name = read_str(instance_name, "instanceName").map_err(|r| ("?".to_string(), r.message))?;
        let info = M::info();
        if fmu_type != fmi2Type::fmi2CoSimulation {
            let what = if fmu_type == fmi2Type::fmi2ModelExchange { "fmi2ModelExchange".to_string() } else { format!("fmuType {}", fmu_type.0) };
            return Err((name, format!("{what} is not supported: {} is a co-simulation FMU only", info.model_identifier)));
        }
        let guid = read_str(fmu_guid, "fmuGUID").map_err(|r| (name.clone(), r.message))?;
        if guid != info.guid {
            return Err((name, format!("GUID mismatch: the environment expects {guid}, this binary of {} is {}", info.model_identifier, info.guid)));
        }
        Ok(Box::new(Instance::<M>::new(&name, callbacks, logging_on != fmi2False)))
    }));
    let refuse = |name: &str, text: &str| {
        log_raw(&callbacks, &c_string(name), Status::Error, "logStatusError", &format!("fmi2Instantiate: {text}"));
        std::ptr::null_mut()
    };
    match outcome {
        Ok(Ok(inst)) => Box::into_raw(inst) as fmi2Component,
        Ok(Err((name, text))) => refuse(&name, &text),
        Err(payload) => refuse("?", &format!("panic while creating the model: {}", panic_text(payload.as_ref()))),
    }
}

/// # Safety
/// `c` must be NULL or a live component of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let Some(inst) = instance_mut::<M>(c) else { return };
    // Clear the tag so that a second free of the same pointer is recognised (while the
    // allocator has not reused the memory).
    inst.tag = 0;
    let boxed = Box::from_raw(inst as *mut Instance<M>);
    let callbacks = boxed.callbacks;
    let name = boxed.name.clone();
    if let Err(payload) = catch_unwind(AssertUnwindSafe(move || drop(boxed))) {
        log_raw(&callbacks, &name, Status::Fatal, "logStatusFatal", &format!("fmi2FreeInstance: panic while dropping the model: {}", panic_text(payload.as_ref())));
    }
}

/// # Safety
/// `c` a component of this model; `categories` NULL or `n_categories` valid C strings.
pub unsafe fn set_debug_logging<M: Model>(c: fmi2Component, logging_on: fmi2Boolean, n_categories: usize, categories: *const fmi2String) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        inst.check_state(Call::SetDebugLogging)?;
        let names = read_slice(categories, n_categories, "categories")?
            .iter()
            .enumerate()
            .map(|(i, &s)| read_str(s, &format!("categories[{i}]")))
            .collect::<CallResult<Vec<String>>>()?;
        inst.filter.set(logging_on != fmi2False, &names).map_err(Refusal::error)?;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this model.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component, _tolerance_defined: fmi2Boolean, _tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.check_state(Call::SetupExperiment)?;
        if !start_time.is_finite() {
            return Err(Refusal::error(format!("startTime {start_time} is not finite")));
        }
        let stop = if stop_time_defined != fmi2False {
            if !stop_time.is_finite() || stop_time < start_time {
                return Err(Refusal::error(format!("stopTime {stop_time} is not a finite time after startTime {start_time}")));
            }
            Some(stop_time)
        } else {
            None
        };
        inst.core.start_time = start_time;
        inst.core.time = start_time;
        inst.core.stop_time = stop;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this model.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |inst| {
        inst.check_state(Call::EnterInitializationMode)?;
        inst.core.time = inst.core.start_time;
        inst.core.state = State::InitializationMode;
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` must be NULL or a live component of this model.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", |inst| {
        inst.check_state(Call::ExitInitializationMode)?;
        let start = inst.core.start_time;
        model_transition(inst, |m| m.exit_initialization(start), State::StepComplete, State::Error)
    })
}

/// Runs a model function that moves the state machine: to `ok` on success (or a warning),
/// to `discarded` on fmi2Discard, `error` on fmi2Error, `fatal` on fmi2Fatal.
pub(crate) fn model_transition<M: Model>(inst: &mut Instance<M>, f: impl FnOnce(&mut M) -> crate::ModelResult<()>, ok: State, discarded: State) -> CallResult<Status> {
    let to = crate::shared::Outcomes { ok, discarded, error: State::Error, fatal: State::Fatal };
    match crate::shared::transition(&mut inst.core, f, to)? {
        None => Ok(Status::Ok),
        Some(warning) => {
            inst.log(Status::Warning, "logStatusWarning", &warning);
            Ok(Status::Warning)
        }
    }
}

/// # Safety
/// `c` must be NULL or a live component of this model.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |inst| {
        inst.check_state(Call::Terminate)?;
        inst.core.state = State::Terminated;
        Ok(Status::Ok)
    })
}

/// Back to `instantiated` with every start value; the logging switches are kept.
///
/// # Safety
/// `c` must be NULL or a live component of this model.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |inst| {
        inst.check_state(Call::Reset)?;
        inst.core = Core::fresh();
        Ok(Status::Ok)
    })
}
