//! fmi3Get/Set of Float64, Int32 and Boolean: the shared Get/Set ([`crate::shared::values`])
//! over the model's scalar `get_*`/`set_*`.
//!
//! A value reference names an FMI 3.0 variable (a scalar, or an array by its first
//! element's value reference); `nValues` must be the total number of elements of the listed
//! variables (FMI 3.0, 2.2.6.2). Element `k` of the array with value reference `vr` is the
//! scalar `vr + k` of the table ([`crate::fmi3::arrays`], [`crate::fmi3::instance::Fmi3`]'s
//! `resolve`). Every value reference, type, causality/variability and value is checked before
//! the model sees any, and a Set call is validated in full before its first element is applied.

use crate::fmi3::instance::Fmi3;
use crate::fmi3::state::Call;
use crate::fmi3::types::*;
use crate::shared::values::{get_values, set_numbers, set_values};
use crate::{Model, VarType};

/// `time` is a Float64: [`Fmi3`]'s `resolve` refuses it for the other types.
fn time_is_float64<C>(_: f64) -> C {
    unreachable!("time is Float64")
}

/// # Safety
/// `c` a live instance of this model; `vr` valid for `nvr`, `values` for `n_values` elements (or NULL).
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, Fmi3, f64, fmi3Float64>(
        c,
        "fmi3GetFloat64",
        Call::Get,
        vr,
        nvr,
        values,
        n_values,
        VarType::Real,
        M::get_real,
        |t| t,
        |x| x,
    )
    .into()
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, Fmi3, i32, fmi3Int32>(
        c,
        "fmi3GetInt32",
        Call::Get,
        vr,
        nvr,
        values,
        n_values,
        VarType::Integer,
        M::get_integer,
        time_is_float64,
        |x| x,
    )
    .into()
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let to_c = |b: bool| if b { fmi3True } else { fmi3False };
    get_values::<M, Fmi3, bool, fmi3Boolean>(
        c,
        "fmi3GetBoolean",
        Call::Get,
        vr,
        nvr,
        values,
        n_values,
        VarType::Boolean,
        M::get_boolean,
        time_is_float64,
        to_c,
    )
    .into()
}

/// # Safety
/// As [`get_float64`] (values read).
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    set_numbers::<M, Fmi3, _>(c, "fmi3SetFloat64", Call::Set, vr, nvr, values, n_values).into()
}

/// # Safety
/// As [`set_float64`].
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    set_numbers::<M, Fmi3, _>(c, "fmi3SetInt32", Call::Set, vr, nvr, values, n_values).into()
}

/// Any non-zero byte is true (read as `u8`, see [`crate::fmi3::types`]).
///
/// # Safety
/// As [`set_float64`].
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    let from_c = |_: &_, x| Ok(x != fmi3False);
    set_values::<M, Fmi3, bool, fmi3Boolean>(
        c,
        "fmi3SetBoolean",
        Call::Set,
        vr,
        nvr,
        values,
        n_values,
        VarType::Boolean,
        from_c,
        |_, _, _| Ok(()),
        M::set_boolean,
    )
    .into()
}
