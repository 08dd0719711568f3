//! The generic FMI 3.0 entry points, `M` being the model. `export_fmi3!` emits one
//! `#[no_mangle] extern "C"` wrapper per function that forwards here.
//!
//! Every function that takes an instance goes through [`with_instance`]: NULL and foreign
//! pointers are refused, panics are caught (the instance goes to `Fatal`), the model's
//! queued messages are logged, and a refusal is logged as `"<function>: <why>"`.

mod fmu_state;
mod lifecycle;
mod refused;
mod stepping;
mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use refused::*;
pub use stepping::*;
pub use values::*;

use super::instance::{Instance, INSTANCE_TAG};
use super::types::*;
use crate::shared::{guarded, CallResult};
use crate::{Model, Status};

/// The instance behind `c`, or None for NULL or a pointer that is not one of ours.
///
/// # Safety
/// `c` must be NULL or point to readable memory of at least an `Instance<M>`.
pub(crate) unsafe fn instance_mut<'a, M: Model>(c: fmi3Instance) -> Option<&'a mut Instance<M>> {
    let p = c as *mut Instance<M>;
    if p.is_null() || !p.is_aligned() {
        return None;
    }
    let inst = &mut *p;
    (inst.tag == INSTANCE_TAG).then_some(inst)
}

/// Runs `body` on the instance behind `c` ([`crate::shared::guarded`]) and turns its outcome
/// into an `fmi3Status`.
///
/// # Safety
/// `c` must be NULL or a instance returned by [`instantiate_co_simulation`] of the same `M` and not freed.
pub(crate) unsafe fn with_instance<M: Model>(c: fmi3Instance, function: &str, body: impl FnOnce(&mut Instance<M>) -> CallResult<Status>) -> fmi3Status {
    // Without an instance there is no logger to tell: the status is all the caller gets.
    let Some(inst) = instance_mut::<M>(c) else { return fmi3Status::fmi3Error };
    guarded(inst, function, body).into()
}
