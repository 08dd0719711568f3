//! Creation, destruction, logging switches and the initialization / termination calls.

use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::{instance_mut, with_instance};
use crate::fmi3::instance::{log_raw, Core, Instance};
use crate::fmi3::state::{Call, State};
use crate::fmi3::types::*;
use crate::shared::ffi::{read_slice, read_str};
use crate::shared::{panic_text, transition, CallResult, Outcomes, Refusal};
use crate::{Model, Status};

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// fmi3InstantiateCoSimulation: NULL (after telling logMessage why) unless the name and the
/// instantiation token are right and the importer asks for nothing this FMU declares it does
/// not have (Event Mode, intermediate variables). `earlyReturnAllowed` is accepted either way:
/// the FMU never returns early. The intermediateUpdate callback is never called.
///
/// # Safety
/// Pointer arguments must be NULL or valid for reads (strings NUL-terminated,
/// `required_intermediate` for `n_required` elements).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String, instantiation_token: fmi3String, _resource_path: fmi3String, _visible: fmi3Boolean, logging_on: fmi3Boolean, event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean, required_intermediate: *const fmi3ValueReference, n_required: usize, environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback, _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let outcome = catch_unwind(AssertUnwindSafe(|| -> CallResult<Box<Instance<M>>> {
        read_str(instance_name, "instanceName")?;
        let info = M::info();
        let token = read_str(instantiation_token, "instantiationToken")?;
        if token != info.guid {
            return Err(Refusal::error(format!("instantiationToken mismatch: the importer expects {token}, this binary of {} is {}", info.fmi3_identifier(), info.guid)));
        }
        if event_mode_used != fmi3False {
            return Err(Refusal::error("eventModeUsed = true, but this FMU has no Event Mode (hasEventMode=\"false\")"));
        }
        let required = read_slice(required_intermediate, n_required, "requiredIntermediateVariables")?;
        if let Some(vr) = required.first() {
            return Err(Refusal::error(format!(
                "requiredIntermediateVariables lists value reference {vr}, but no variable has intermediateUpdate=\"true\" (providesIntermediateUpdate=\"false\")"
            )));
        }
        Ok(Box::new(Instance::<M>::new(environment, log_message, logging_on != fmi3False)))
    }));
    let refuse = |text: &str| {
        log_raw(log_message, environment, Status::Error, "logStatusError", &format!("fmi3InstantiateCoSimulation: {text}"));
        std::ptr::null_mut()
    };
    match outcome {
        Ok(Ok(inst)) => Box::into_raw(inst) as fmi3Instance,
        Ok(Err(refusal)) => refuse(&refusal.message),
        Err(payload) => refuse(&format!("panic while creating the model: {}", panic_text(payload.as_ref()))),
    }
}

/// Model Exchange is not provided (no `<ModelExchange>` element): NULL, with a message.
///
/// # Safety
/// `log_message` NULL or callable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_model_exchange<M: Model>(
    _instance_name: fmi3String, _instantiation_token: fmi3String, _resource_path: fmi3String, _visible: fmi3Boolean, _logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment, log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let text = format!("fmi3InstantiateModelExchange: not supported: {} is a co-simulation FMU only", M::info().fmi3_identifier());
    log_raw(log_message, environment, Status::Error, "logStatusError", &text);
    std::ptr::null_mut()
}

/// Scheduled Execution is not provided (no `<ScheduledExecution>` element): NULL, with a message.
///
/// # Safety
/// `log_message` NULL or callable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_scheduled_execution<M: Model>(
    _instance_name: fmi3String, _instantiation_token: fmi3String, _resource_path: fmi3String, _visible: fmi3Boolean, _logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment, log_message: fmi3LogMessageCallback, _clock_update: fmi3ClockUpdateCallback, _lock_preemption: fmi3LockPreemptionCallback,
    _unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let text = format!("fmi3InstantiateScheduledExecution: not supported: {} is a co-simulation FMU only", M::info().fmi3_identifier());
    log_raw(log_message, environment, Status::Error, "logStatusError", &text);
    std::ptr::null_mut()
}

/// # Safety
/// `c` must be NULL or a live instance of this model; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    let Some(inst) = instance_mut::<M>(c) else { return };
    // Clear the tag so that a second free of the same pointer is recognised (while the
    // allocator has not reused the memory).
    inst.tag = 0;
    let boxed = Box::from_raw(inst as *mut Instance<M>);
    let (log_message, environment) = (boxed.log_message, boxed.environment);
    if let Err(payload) = catch_unwind(AssertUnwindSafe(move || drop(boxed))) {
        log_raw(log_message, environment, Status::Fatal, "logStatusFatal", &format!("fmi3FreeInstance: panic while dropping the model: {}", panic_text(payload.as_ref())));
    }
}

/// # Safety
/// `c` an instance of this model; `categories` NULL or `n_categories` valid C strings.
pub unsafe fn set_debug_logging<M: Model>(c: fmi3Instance, logging_on: fmi3Boolean, n_categories: usize, categories: *const fmi3String) -> fmi3Status {
    with_instance::<M>(c, "fmi3SetDebugLogging", |inst| {
        inst.check_state(Call::SetDebugLogging)?;
        let names = read_slice(categories, n_categories, "categories")?
            .iter()
            .enumerate()
            .map(|(i, &s)| read_str(s, &format!("categories[{i}]")))
            .collect::<CallResult<Vec<String>>>()?;
        inst.filter.set(logging_on != fmi3False, &names).map_err(Refusal::error)?;
        Ok(Status::Ok)
    })
}

/// FMI 3.0 folds fmi2SetupExperiment into this call: start time (the clock), stop time
/// (checked). The tolerance is not used (the model integrates with fixed sub-steps).
///
/// # Safety
/// `c` must be NULL or a live instance of this model.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance, _tolerance_defined: fmi3Boolean, _tolerance: fmi3Float64, start_time: fmi3Float64, stop_time_defined: fmi3Boolean, stop_time: fmi3Float64,
) -> fmi3Status {
    with_instance::<M>(c, "fmi3EnterInitializationMode", |inst| {
        inst.check_state(Call::EnterInitializationMode)?;
        if !start_time.is_finite() {
            return Err(Refusal::error(format!("startTime {start_time} is not finite")));
        }
        let stop = if stop_time_defined != fmi3False {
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
        inst.core.state = State::InitializationMode;
        Ok(Status::Ok)
    })
}

/// Runs a model call and moves the state machine (to `ok`, `StepDiscarded`, `Error` or
/// `Fatal`), logging a warning.
pub(crate) fn model_transition<M: Model>(inst: &mut Instance<M>, f: impl FnOnce(&mut M) -> crate::ModelResult<()>, ok: State) -> CallResult<Status> {
    let to = Outcomes { ok, discarded: State::StepDiscarded, error: State::Error, fatal: State::Fatal };
    match transition(&mut inst.core, f, to)? {
        None => Ok(Status::Ok),
        Some(warning) => {
            inst.log(Status::Warning, "logStatusWarning", &warning);
            Ok(Status::Warning)
        }
    }
}

/// To Step Mode (eventModeUsed is always false for this FMU, so never to Event Mode).
///
/// # Safety
/// `c` must be NULL or a live instance of this model.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3ExitInitializationMode", |inst| {
        inst.check_state(Call::ExitInitializationMode)?;
        let start = inst.core.start_time;
        let status = model_transition(inst, |m| m.exit_initialization(start), State::StepMode);
        // Initialization cannot be "discarded": a Discard from the model is an error here.
        if inst.core.state == State::StepDiscarded {
            inst.core.state = State::Error;
        }
        status
    })
}

/// # Safety
/// `c` must be NULL or a live instance of this model.
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3Terminate", |inst| {
        inst.check_state(Call::Terminate)?;
        inst.core.state = State::Terminated;
        Ok(Status::Ok)
    })
}

/// Back to `Instantiated` with every start value; the logging switches are kept.
///
/// # Safety
/// `c` must be NULL or a live instance of this model.
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    with_instance::<M>(c, "fmi3Reset", |inst| {
        inst.check_state(Call::Reset)?;
        inst.core = Core::fresh();
        Ok(Status::Ok)
    })
}
