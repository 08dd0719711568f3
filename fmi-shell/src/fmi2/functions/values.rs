//! fmi2Get*/fmi2Set*: every value reference, type, causality/variability and value is
//! checked against `M::variables()` before the model sees any of them, and a Set call is
//! validated in full before its first element is applied.

use super::{read_slice, with_instance, write_slice};
use crate::fmi2::instance::{CallResult, Instance, Refusal};
use crate::fmi2::state::{Call, State};
use crate::fmi2::types::*;
use crate::{Model, ModelResult, Status, VarType, Variable};
use std::mem::MaybeUninit;

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

pub(crate) use crate::shared::checks::{check_range, find_variable};

/// The variable with value reference `vr` and type `t`.
pub(crate) fn lookup<M: Model>(vr: u32, t: VarType) -> CallResult<&'static Variable> {
    match find_variable(M::variables(), vr) {
        None => Err(Refusal::error(format!("unknown value reference {vr}: no {} variable has it", type_name(t)))),
        Some(v) if v.var_type() != t => Err(Refusal::error(format!("value reference {vr} ({}) is a {} variable, not {}", v.name, type_name(v.var_type()), type_name(t)))),
        Some(v) => Ok(v),
    }
}

/// Whether `v` may be set in `state`: inputs and tunable parameters until the end,
/// fixed parameters only before fmi2ExitInitializationMode, nothing else ever.
pub(crate) fn may_set(v: &Variable, state: State) -> CallResult {
    let before_init_end = matches!(state, State::Instantiated | State::InitializationMode);
    crate::shared::checks::may_set(v, before_init_end, "fmi2ExitInitializationMode", &state)
}

#[allow(clippy::too_many_arguments)]
unsafe fn get_values<M: Model, T: Copy, C>(
    c: fmi2Component, function: &str, vr: *const fmi2ValueReference, nvr: usize, value: *mut C, t: VarType, get: impl Fn(&mut M, u32) -> ModelResult<T>, to_c: impl Fn(T) -> C,
) -> fmi2Status {
    with_instance::<M>(c, function, |inst| {
        inst.check_state(Call::Get)?;
        let vrs = read_slice(vr, nvr, "vr")?;
        let out = write_slice(value, nvr, "value")?;
        for &r in vrs {
            lookup::<M>(r, t)?;
        }
        for (slot, &r) in out.iter_mut().zip(vrs) {
            *slot = to_c(get(&mut inst.core.model, r)?);
        }
        Ok(Status::Ok)
    })
}

#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: Model, T: Copy, C: Copy>(
    c: fmi2Component, function: &str, vr: *const fmi2ValueReference, nvr: usize, value: *const C, t: VarType, from_c: impl Fn(&Variable, C) -> CallResult<T>,
    check: impl Fn(&M, u32, T) -> ModelResult<()>, set: impl Fn(&mut M, u32, T) -> ModelResult<()>,
) -> fmi2Status {
    with_instance::<M>(c, function, |inst: &mut Instance<M>| {
        inst.check_state(Call::Set)?;
        let vrs = read_slice(vr, nvr, "vr")?;
        let vals = read_slice(value, nvr, "value")?;
        // Two passes: nothing is applied unless every element passed (a refused call changes
        // nothing). The first keeps the checked values, on the stack (not even zeroed) for the
        // calls a master makes every step, so the second only applies them.
        const STACK: usize = 64;
        let mut stack = [const { MaybeUninit::<T>::uninit() }; STACK];
        let mut heap: Vec<T> = Vec::new();
        for (i, (&r, &x)) in vrs.iter().zip(vals).enumerate() {
            let v = lookup::<M>(r, t)?;
            may_set(v, inst.core.state)?;
            let value = from_c(v, x)?;
            check(&inst.core.model, r, value)?;
            if nvr <= STACK {
                stack[i].write(value);
            } else {
                heap.push(value);
            }
        }
        for (applied, &r) in vrs.iter().enumerate() {
            // SAFETY: the first pass returned early or wrote every stack[0..nvr].
            let value = if nvr <= STACK { unsafe { stack[applied].assume_init() } } else { heap[applied] };
            set(&mut inst.core.model, r, value).map_err(|e| {
                let mut refusal = Refusal::from(e);
                if applied > 0 {
                    refusal.message += &format!(" ({applied} of {nvr} values were applied before this one)");
                }
                refusal
            })?;
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live component of this model; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn get_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    get_values::<M, f64, fmi2Real>(c, "fmi2GetReal", vr, nvr, value, VarType::Real, M::get_real, |x| x)
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
    get_values::<M, i32, fmi2Integer>(c, "fmi2GetInteger", vr, nvr, value, VarType::Integer, M::get_integer, |x| x)
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status {
    get_values::<M, bool, fmi2Boolean>(c, "fmi2GetBoolean", vr, nvr, value, VarType::Boolean, M::get_boolean, |b| if b { fmi2True } else { fmi2False })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_real<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    set_values::<M, f64, fmi2Real>(
        c,
        "fmi2SetReal",
        vr,
        nvr,
        value,
        VarType::Real,
        |v, x| {
            if !x.is_finite() {
                return Err(Refusal::error(format!("value {x} for value reference {} ({}) is not finite", v.value_reference, v.name)));
            }
            check_range(v, x)?;
            Ok(x)
        },
        M::check_real,
        M::set_real,
    )
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_integer<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
    set_values::<M, i32, fmi2Integer>(
        c,
        "fmi2SetInteger",
        vr,
        nvr,
        value,
        VarType::Integer,
        |v, x| {
            check_range(v, f64::from(x))?;
            Ok(x)
        },
        M::check_integer,
        M::set_integer,
    )
}

/// Any non-zero fmi2Boolean is true (the C convention).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_boolean<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status {
    set_values::<M, bool, fmi2Boolean>(c, "fmi2SetBoolean", vr, nvr, value, VarType::Boolean, |_, x| Ok(x != fmi2False), |_, _, _| Ok(()), M::set_boolean)
}

/// The models have no String variables: an empty request succeeds, any value reference is
/// unknown.
unsafe fn no_strings<M: Model>(c: fmi2Component, function: &str, call: Call, vr: *const fmi2ValueReference, nvr: usize, value_is_null: bool) -> fmi2Status {
    with_instance::<M>(c, function, |inst| {
        inst.check_state(call)?;
        let vrs = read_slice(vr, nvr, "vr")?;
        if nvr > 0 && value_is_null {
            return Err(Refusal::error(format!("value is NULL but its length is {nvr}")));
        }
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(r) => Err(Refusal::error(format!("unknown value reference {r}: the model has no String variables"))),
        }
    })
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    no_strings::<M>(c, "fmi2GetString", Call::Get, vr, nvr, value.is_null())
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_string<M: Model>(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    no_strings::<M>(c, "fmi2SetString", Call::Set, vr, nvr, value.is_null())
}
