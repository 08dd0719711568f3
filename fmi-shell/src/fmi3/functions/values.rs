//! fmi3Get/Set of Float64, Int32 and Boolean over the model's scalar `get_*`/`set_*`.
//!
//! A value reference names an FMI 3.0 variable (a scalar, or an array by its first
//! element's value reference); `nValues` must be the total number of elements of the listed
//! variables (FMI 3.0, 2.2.6.2). Element `k` of the array with value reference `vr` is the
//! scalar `vr + k` of the table ([`crate::fmi3::arrays`]). Every value reference, type,
//! causality/variability and value is checked before the model sees any, and a Set call is
//! validated in full before its first element is applied.

use super::with_instance;
use crate::fmi3::arrays::{Fmi3Variable, Target};
use crate::fmi3::instance::Instance;
use crate::fmi3::state::{Call, State};
use crate::fmi3::types::*;
use crate::shared::checks::{check_range, may_set};
use crate::shared::ffi::{read_slice, write_slice};
use crate::shared::{CallResult, Refusal};
use crate::{Model, ModelResult, Status, VarType, Variable};

pub(crate) fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
    }
}

/// What one value reference of a Get/Set call addresses.
enum Resolved<'v> {
    Variable(&'v Fmi3Variable),
    Time,
}

impl Resolved<'_> {
    fn len(&self) -> usize {
        match self {
            Resolved::Variable(v) => v.len,
            Resolved::Time => 1,
        }
    }
}

/// The FMI 3.0 variable with value reference `vr` and type `t`.
fn resolve<M: Model>(inst: &Instance<M>, vr: u32, t: VarType) -> CallResult<Resolved<'static>> {
    let view = inst.view;
    match view.target(vr) {
        None => Err(Refusal::error(format!("unknown value reference {vr}: no {} variable has it", type_name(t)))),
        Some(Target::Element(i, k)) => {
            let v = &view.variables[i];
            Err(Refusal::error(format!(
                "value reference {vr} is element {} of array {} (value reference {}): an FMI 3.0 array is addressed by its own value reference",
                k + 1,
                v.name,
                v.value_reference
            )))
        }
        Some(Target::Time) if t == VarType::Real => Ok(Resolved::Time),
        Some(Target::Time) => Err(Refusal::error(format!("value reference {vr} (time) is a Float64 variable, not {}", type_name(t)))),
        Some(Target::Variable(i)) => {
            let v = &view.variables[i];
            if v.var_type != t {
                return Err(Refusal::error(format!("value reference {vr} ({}) is a {} variable, not {}", v.name, type_name(v.var_type), type_name(t))));
            }
            Ok(Resolved::Variable(v))
        }
    }
}

/// Resolves every value reference and checks that their elements add up to `n_values`.
fn resolve_all<M: Model>(inst: &Instance<M>, vrs: &[u32], n_values: usize, t: VarType) -> CallResult {
    let mut total = 0usize;
    for &r in vrs {
        total += resolve(inst, r, t)?.len();
    }
    if total != n_values {
        return Err(Refusal::error(format!("nValues is {n_values}, but the {} value references have {total} values", vrs.len())));
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
unsafe fn get_values<M: Model, T: Copy, C>(
    c: fmi3Instance, function: &str, vr: *const fmi3ValueReference, nvr: usize, values: *mut C, n_values: usize, t: VarType, get: impl Fn(&mut M, u32) -> ModelResult<T>,
    time: impl Fn(f64) -> C, to_c: impl Fn(T) -> C,
) -> fmi3Status {
    with_instance::<M>(c, function, |inst| {
        inst.check_state(Call::Get)?;
        let vrs = read_slice(vr, nvr, "valueReferences")?;
        resolve_all(inst, vrs, n_values, t)?;
        let out = write_slice(values, n_values, "values")?;
        let mut at = 0;
        for &r in vrs {
            match resolve(inst, r, t)? {
                Resolved::Time => {
                    out[at] = time(inst.core.time);
                    at += 1;
                }
                Resolved::Variable(v) => {
                    for k in 0..v.len {
                        out[at] = to_c(get(&mut inst.core.model, v.value_reference + k as u32)?);
                        at += 1;
                    }
                }
            }
        }
        Ok(Status::Ok)
    })
}

#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: Model, T: Copy, C: Copy>(
    c: fmi3Instance, function: &str, vr: *const fmi3ValueReference, nvr: usize, values: *const C, n_values: usize, t: VarType, from_c: impl Fn(&Variable, C) -> CallResult<T>,
    check: impl Fn(&M, u32, T) -> ModelResult<()>, set: impl Fn(&mut M, u32, T) -> ModelResult<()>,
) -> fmi3Status {
    with_instance::<M>(c, function, |inst: &mut Instance<M>| {
        inst.check_state(Call::Set)?;
        let vrs = read_slice(vr, nvr, "valueReferences")?;
        resolve_all(inst, vrs, n_values, t)?;
        let vals = read_slice(values, n_values, "values")?;
        let table = M::variables();
        let state = inst.core.state;
        let before_init_end = matches!(state, State::Instantiated | State::InitializationMode);
        // Two passes instead of a buffer of checked values: the hot path allocates nothing,
        // and nothing is applied unless every element passed (a refused call changes nothing).
        let mut at = 0;
        for &r in vrs {
            match resolve(inst, r, t)? {
                Resolved::Time => return Err(Refusal::error(format!("cannot set value reference {r} (time): it is the independent variable"))),
                Resolved::Variable(v) => {
                    for k in 0..v.len {
                        let scalar = v.element(table, k);
                        may_set(scalar, before_init_end, "fmi3ExitInitializationMode", &state)?;
                        check(&inst.core.model, scalar.value_reference, from_c(scalar, vals[at])?)?;
                        at += 1;
                    }
                }
            }
        }
        let mut at = 0;
        for &r in vrs {
            let Resolved::Variable(v) = resolve(inst, r, t)? else { unreachable!("time was refused in the first pass") };
            for k in 0..v.len {
                let scalar = v.element(table, k);
                let x = from_c(scalar, vals[at])?;
                set(&mut inst.core.model, scalar.value_reference, x).map_err(|e| {
                    let mut refusal = Refusal::from(e);
                    if at > 0 {
                        refusal.message += &format!(" ({at} of {n_values} values were applied before this one)");
                    }
                    refusal
                })?;
                at += 1;
            }
        }
        Ok(Status::Ok)
    })
}

/// # Safety
/// `c` a live instance of this model; `vr` valid for `nvr`, `values` for `n_values` elements (or NULL).
pub unsafe fn get_float64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64, n_values: usize) -> fmi3Status {
    get_values::<M, f64, fmi3Float64>(c, "fmi3GetFloat64", vr, nvr, values, n_values, VarType::Real, M::get_real, |t| t, |x| x)
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int32<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32, n_values: usize) -> fmi3Status {
    get_values::<M, i32, fmi3Int32>(c, "fmi3GetInt32", vr, nvr, values, n_values, VarType::Integer, M::get_integer, |_| unreachable!("time is Float64"), |x| x)
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_boolean<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean, n_values: usize) -> fmi3Status {
    get_values::<M, bool, fmi3Boolean>(
        c,
        "fmi3GetBoolean",
        vr,
        nvr,
        values,
        n_values,
        VarType::Boolean,
        M::get_boolean,
        |_| unreachable!("time is Float64"),
        |b| {
            if b {
                fmi3True
            } else {
                fmi3False
            }
        },
    )
}

/// # Safety
/// As [`get_float64`] (values read).
pub unsafe fn set_float64<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64, n_values: usize) -> fmi3Status {
    set_values::<M, f64, fmi3Float64>(
        c,
        "fmi3SetFloat64",
        vr,
        nvr,
        values,
        n_values,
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
/// As [`set_float64`].
pub unsafe fn set_int32<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32, n_values: usize) -> fmi3Status {
    set_values::<M, i32, fmi3Int32>(
        c,
        "fmi3SetInt32",
        vr,
        nvr,
        values,
        n_values,
        VarType::Integer,
        |v, x| {
            check_range(v, f64::from(x))?;
            Ok(x)
        },
        M::check_integer,
        M::set_integer,
    )
}

/// Any non-zero byte is true (read as `u8`, see [`crate::fmi3::types`]).
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_boolean<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Boolean, n_values: usize) -> fmi3Status {
    set_values::<M, bool, fmi3Boolean>(c, "fmi3SetBoolean", vr, nvr, values, n_values, VarType::Boolean, |_, x| Ok(x != fmi3False), |_, _, _| Ok(()), M::set_boolean)
}

/// The types the models have no variables of (Float32, the other integer types, String,
/// Binary, Clock): an empty request succeeds (nothing is asked), any value reference is
/// refused with fmi3Error and a message naming the function (through the entry point) and
/// the type. The state is checked like that of a Get/Set of the types that exist.
///
/// # Safety
/// `c` NULL or a live instance; `vr` NULL or valid for `nvr` elements.
pub(crate) unsafe fn no_such_type<M: Model>(c: fmi3Instance, function: &str, call: Call, type_name: &str, vr: *const fmi3ValueReference, nvr: usize) -> fmi3Status {
    with_instance::<M>(c, function, |inst| {
        inst.check_state(call)?;
        let vrs = read_slice(vr, nvr, "valueReferences")?;
        match vrs.first() {
            None => Ok(Status::Ok),
            Some(r) => Err(Refusal::error(format!("unknown value reference {r}: the model has no {type_name} variables"))),
        }
    })
}
