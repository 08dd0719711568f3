//! The generic FMI 2.0 co-simulation entry points, `M` being the model. `export_fmi2!`
//! emits one `#[no_mangle] extern "C"` wrapper per function that forwards here.
//!
//! Every function that takes an instance goes through [`with_instance`]: NULL and foreign
//! pointers are refused, panics are caught (the instance goes to `fatal`), the model's queued
//! messages are logged, and a refusal is logged as `"<function>: <why>"`.

mod fmu_state;
mod lifecycle;
mod stepping;
mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use stepping::*;
pub use values::*;

use super::instance::{CallResult, Instance, INSTANCE_TAG};
use super::types::*;
use crate::shared::guarded;
use crate::{Model, Status};

pub(crate) use crate::shared::ffi::{read_slice, read_str, write_slice};
pub(crate) use crate::shared::refusal::panic_text;

/// The instance behind `c`, or None for NULL or a pointer that is not one of ours.
///
/// # Safety
/// `c` must be NULL or point to readable memory of at least an `Instance<M>`.
pub(crate) unsafe fn instance_mut<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    let p = c as *mut Instance<M>;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    let inst = &mut *p;
    (inst.tag == INSTANCE_TAG).then_some(inst)
}

/// Runs `body` on the instance behind `c` ([`crate::shared::guarded`]) and turns its outcome
/// into an `fmi2Status`.
///
/// # Safety
/// `c` must be NULL or a component returned by [`instantiate`] of the same `M` and not freed.
pub(crate) unsafe fn with_instance<M: Model>(c: fmi2Component, function: &str, body: impl FnOnce(&mut Instance<M>) -> CallResult<Status>) -> fmi2Status {
    // Without an instance there is no logger to tell: the status is all the caller gets.
    let Some(inst) = instance_mut::<M>(c) else { return fmi2Status::fmi2Error };
    guarded(inst, function, body).into()
}
