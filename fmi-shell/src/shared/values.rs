//! Get and Set of values, once for both adapters: every value reference, type,
//! causality/variability and value is checked before the model sees any of them, and a Set
//! call is validated in full before its first element is applied (a refused call changes
//! nothing). How a value reference resolves is the adapter's ([`Fmi::resolve`]: FMI 2.0
//! scalars; FMI 3.0 scalars, arrays and `time`).

use std::ffi::c_void;
use std::mem::MaybeUninit;

use super::checks::{check_range, may_set};
use super::ffi::{read_slice, write_slice};
use super::instance::{with_instance, Fmi, Instance, Resolved};
use super::refusal::{CallResult, Refusal};
use crate::{Model, ModelResult, Status, VarType, Variable};

/// Resolves every value reference and checks that their elements add up to `n_values`.
fn check_n_values<M: Model, V: Fmi>(
    inst: &Instance<M, V>, vrs: &[u32], n_values: usize, t: VarType,
) -> CallResult {
    let mut total = 0usize;
    for &r in vrs {
        total += V::resolve::<M>(inst.extra, r, t)?.values();
    }
    if total != n_values {
        return Err(Refusal::error(format!(
            "nValues is {n_values}, but the {} value references have {total} values",
            vrs.len()
        )));
    }
    Ok(())
}

/// The Get functions: `n_values` is FMI 3.0's nValues (FMI 2.0 passes `nvr`); `time` gives
/// the value of the independent variable (reached only for Float64).
///
/// # Safety
/// `c` NULL or a live instance; `vr` NULL or valid for `nvr`, `values` for `n_values` elements.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn get_values<M: Model, V: Fmi, T: Copy, C>(
    c: *mut c_void, function: &str, call: V::Call, vr: *const u32, nvr: usize, values: *mut C,
    n_values: usize, t: VarType, get: impl Fn(&mut M, u32) -> ModelResult<T>,
    time: impl Fn(f64) -> C, to_c: impl Fn(T) -> C,
) -> Status {
    with_instance::<M, V>(c, function, |inst| {
        inst.check_state(call)?;
        let vrs = read_slice(vr, nvr, V::VR_ARG)?;
        if V::HAS_N_VALUES {
            check_n_values(inst, vrs, n_values, t)?;
        }
        let out = write_slice(values, n_values, V::VALUES_ARG)?;
        if !V::HAS_N_VALUES {
            check_n_values(inst, vrs, n_values, t)?;
        }
        let mut at = 0;
        for &r in vrs {
            match V::resolve::<M>(inst.extra, r, t)? {
                Resolved::Time => {
                    out[at] = time(inst.core.time);
                    at += 1;
                }
                Resolved::Scalars(scalars) => {
                    for s in scalars {
                        out[at] = to_c(get(&mut inst.core.model, s.value_reference)?);
                        at += 1;
                    }
                }
            }
        }
        Ok(Status::Ok)
    })
}

/// The Set functions: `from_c` checks and converts a C value for its scalar, `check` is the
/// model's own check; both run for every element before `set` runs for the first.
///
/// # Safety
/// `c` NULL or a live instance; `vr` NULL or valid for `nvr`, `values` for `n_values` elements.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn set_values<M: Model, V: Fmi, T: Copy, C: Copy>(
    c: *mut c_void, function: &str, call: V::Call, vr: *const u32, nvr: usize, values: *const C,
    n_values: usize, t: VarType, from_c: impl Fn(&Variable, C) -> CallResult<T>,
    check: impl Fn(&M, u32, T) -> ModelResult<()>, set: impl Fn(&mut M, u32, T) -> ModelResult<()>,
) -> Status {
    with_instance::<M, V>(c, function, |inst: &mut Instance<M, V>| {
        inst.check_state(call)?;
        let vrs = read_slice(vr, nvr, V::VR_ARG)?;
        if V::HAS_N_VALUES {
            check_n_values(inst, vrs, n_values, t)?;
        }
        let vals = read_slice(values, n_values, V::VALUES_ARG)?;
        let state = inst.core.state;
        let before_init_end = crate::shared::MachineState::before_init_end(state);
        // Two passes: nothing is applied unless every element passed. The first keeps the
        // checked values, on the stack (not even zeroed) for the calls a master makes every
        // step, so the second only applies them.
        const STACK: usize = 64;
        let mut stack = [const { MaybeUninit::<(u32, T)>::uninit() }; STACK];
        let mut heap: Vec<(u32, T)> = Vec::new();
        let mut at = 0;
        for &r in vrs {
            let scalars = match V::resolve::<M>(inst.extra, r, t)? {
                Resolved::Time => {
                    return Err(Refusal::error(format!(
                        "cannot set value reference {r} (time): it is the independent variable"
                    )))
                }
                Resolved::Scalars(scalars) => scalars,
            };
            for s in scalars {
                may_set(s, before_init_end, V::EXIT_INITIALIZATION, &state)?;
                // `at < n_values`: FMI 3.0 counted the elements above; FMI 2.0 has one a value reference.
                let value = from_c(s, vals[at])?;
                check(&inst.core.model, s.value_reference, value)?;
                if n_values <= STACK {
                    stack[at].write((s.value_reference, value));
                } else {
                    heap.push((s.value_reference, value));
                }
                at += 1;
            }
        }
        for applied in 0..n_values {
            // SAFETY: the first pass returned early or wrote every stack[0..n_values].
            let (r, value) = if n_values <= STACK {
                unsafe { stack[applied].assume_init() }
            } else {
                heap[applied]
            };
            set(&mut inst.core.model, r, value).map_err(|e| {
                let mut refusal = Refusal::from(e);
                if applied > 0 {
                    refusal.message +=
                        &format!(" ({applied} of {n_values} values were applied before this one)");
                }
                refusal
            })?;
        }
        Ok(Status::Ok)
    })
}

/// The numbers the models take: FMI 2.0's Real and Integer, FMI 3.0's Float64 and Int32 (the
/// same C types in both), with what a Set of them checks and calls.
pub(crate) trait Number: Copy {
    const TYPE: VarType;
    /// The check of a value from C against its variable.
    fn from_c(v: &Variable, x: Self) -> CallResult<Self>;
    fn check<M: Model>(m: &M, vr: u32, x: Self) -> ModelResult<()>;
    fn set<M: Model>(m: &mut M, vr: u32, x: Self) -> ModelResult<()>;
}

macro_rules! number {
    ($t:ty, $type:ident, $from_c:ident, $check:ident, $set:ident) => {
        impl Number for $t {
            const TYPE: VarType = VarType::$type;
            fn from_c(v: &Variable, x: $t) -> CallResult<$t> {
                $from_c(v, x)
            }
            fn check<M: Model>(m: &M, vr: u32, x: $t) -> ModelResult<()> {
                m.$check(vr, x)
            }
            fn set<M: Model>(m: &mut M, vr: u32, x: $t) -> ModelResult<()> {
                m.$set(vr, x)
            }
        }
    };
}
number!(f64, Real, real_from_c, check_real, set_real);
number!(i32, Integer, integer_from_c, check_integer, set_integer);

/// A Set of [`Number`]s: [`set_values`] with the type's checks and the model's setter.
///
/// # Safety
/// As [`set_values`].
pub(crate) unsafe fn set_numbers<M: Model, V: Fmi, T: Number>(
    c: *mut c_void, function: &str, call: V::Call, vr: *const u32, nvr: usize, values: *const T,
    n_values: usize,
) -> Status {
    set_values::<M, V, T, T>(
        c,
        function,
        call,
        vr,
        nvr,
        values,
        n_values,
        T::TYPE,
        T::from_c,
        T::check::<M>,
        T::set::<M>,
    )
}

/// A Real from C: finite and within the variable's `[min, max]`.
pub(crate) fn real_from_c(v: &Variable, x: f64) -> CallResult<f64> {
    if !x.is_finite() {
        return Err(Refusal::error(format!(
            "value {x} for value reference {} ({}) is not finite",
            v.value_reference, v.name
        )));
    }
    check_range(v, x)?;
    Ok(x)
}

/// An Integer from C: within the variable's `[min, max]`.
pub(crate) fn integer_from_c(v: &Variable, x: i32) -> CallResult<i32> {
    check_range(v, f64::from(x))?;
    Ok(x)
}

/// Get/Set of a type the models have no variables of (FMI 2.0: String; FMI 3.0: Float32, the
/// other integer types, String, Binary, Clock): an empty request succeeds (nothing is asked),
/// any value reference is refused with a message naming the type. The state is checked like
/// that of a Get/Set of the types that exist. `value_is_null` is checked where the standard's
/// array has `nvr` elements (FMI 2.0); FMI 3.0 passes false (its values are never read).
///
/// # Safety
/// `c` NULL or a live instance; `vr` NULL or valid for `nvr` elements.
pub(crate) unsafe fn no_such_type<M: Model, V: Fmi>(
    c: *mut c_void, function: &str, call: V::Call, type_name: &str, vr: *const u32, nvr: usize,
    value_is_null: bool,
) -> Status {
    with_instance::<M, V>(c, function, |inst| {
        inst.check_state(call)?;
        let vrs = read_slice(vr, nvr, V::VR_ARG)?;
        if nvr > 0 && value_is_null {
            return Err(Refusal::error(format!(
                "{} is NULL but its length is {nvr}",
                V::VALUES_ARG
            )));
        }
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(r) => Err(Refusal::error(format!(
                "unknown value reference {r}: the model has no {type_name} variables"
            ))),
        }
    })
}
