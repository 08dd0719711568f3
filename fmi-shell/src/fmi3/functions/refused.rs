//! The functions of features this FMU declares it does not have. Each returns fmi3Error
//! and logs `"<function>: <reason>"` (the state is checked first, so a call in `Fatal` says
//! that instead); none touches its other arguments, so NULL pointers there are harmless.

use super::with_instance;
use crate::fmi3::state::Call;
use crate::fmi3::types::*;
use crate::shared::Refusal;
use crate::Model;

pub const NO_MODEL_EXCHANGE: &str = "a Model Exchange function: this FMU is co-simulation only (no <ModelExchange> element)";
pub const NO_SCHEDULED_EXECUTION: &str = "a Scheduled Execution function: this FMU is co-simulation only (no <ScheduledExecution> element)";
pub const NO_EVENT_MODE: &str = "this FMU has no Event Mode (hasEventMode=\"false\"): the importer never enters it";
pub const NO_CLOCKS: &str = "the model has no clocks";
pub const NO_CONFIGURATION: &str = "the model has no structural parameters, so there is no Configuration Mode";
pub const NO_DIRECTIONAL: &str = "not provided (providesDirectionalDerivatives=\"false\")";
pub const NO_ADJOINT: &str = "not provided (providesAdjointDerivatives=\"false\")";
pub const NO_DEPENDENCIES: &str = "not provided (providesPerElementDependencies=\"false\"; the dependencies are in <ModelStructure>)";
pub const NO_OUTPUT_DERIVATIVES: &str = "not provided (maxOutputDerivativeOrder=\"0\")";

/// fmi3Error with `why`, after the state check.
///
/// # Safety
/// `c` must be NULL or a live instance of this model.
pub unsafe fn not_provided<M: Model>(c: fmi3Instance, function: &str, why: &'static str) -> fmi3Status {
    with_instance::<M>(c, function, |inst| {
        inst.check_state(Call::NotProvided)?;
        Err(Refusal::error(why))
    })
}

/// fmi3Get/Set of a type the model has no variables of: see [`super::values::no_such_type`].
///
/// # Safety
/// `c` NULL or a live instance; `vr` NULL or valid for `nvr` elements.
pub unsafe fn no_such_type_get<M: Model>(c: fmi3Instance, function: &str, type_name: &str, vr: *const fmi3ValueReference, nvr: usize) -> fmi3Status {
    super::values::no_such_type::<M>(c, function, Call::Get, type_name, vr, nvr)
}

/// # Safety
/// As [`no_such_type_get`].
pub unsafe fn no_such_type_set<M: Model>(c: fmi3Instance, function: &str, type_name: &str, vr: *const fmi3ValueReference, nvr: usize) -> fmi3Status {
    super::values::no_such_type::<M>(c, function, Call::Set, type_name, vr, nvr)
}
