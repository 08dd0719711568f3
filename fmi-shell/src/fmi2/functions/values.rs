//! fmi2Get*/fmi2Set*: the shared Get/Set ([`crate::shared::values`]) over FMI 2.0's scalar
//! value references; every value reference, type, causality/variability and value is checked
//! against `M::variables()` before the model sees any of them, and a Set call is validated in
//! full before its first element is applied.

use crate::fmi2::instance::Fmi2;
use crate::fmi2::state::Call;
use crate::fmi2::types::*;
use crate::shared::values::{get_values, no_such_type, set_numbers, set_values};
use crate::{Model, VarType};

/// The time of the FMI 3.0 face; an FMI 2.0 value reference never resolves to it.
fn no_time<C>(_: f64) -> C {
    unreachable!("FMI 2.0 has no independent variable to get")
}

/// # Safety
/// `c` a live component of this model; `vr` and `value` NULL or valid for `nvr` elements.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real,
) -> fmi2Status {
    get_values::<M, Fmi2, f64, fmi2Real>(
        c,
        "fmi2GetReal",
        Call::Get,
        vr,
        nvr,
        value,
        nvr,
        VarType::Real,
        M::get_real,
        no_time,
        |x| x,
    )
    .into()
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer,
) -> fmi2Status {
    get_values::<M, Fmi2, i32, fmi2Integer>(
        c,
        "fmi2GetInteger",
        Call::Get,
        vr,
        nvr,
        value,
        nvr,
        VarType::Integer,
        M::get_integer,
        no_time,
        |x| x,
    )
    .into()
}

/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean,
) -> fmi2Status {
    let to_c = |b: bool| if b { fmi2True } else { fmi2False };
    get_values::<M, Fmi2, bool, fmi2Boolean>(
        c,
        "fmi2GetBoolean",
        Call::Get,
        vr,
        nvr,
        value,
        nvr,
        VarType::Boolean,
        M::get_boolean,
        no_time,
        to_c,
    )
    .into()
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_real<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real,
) -> fmi2Status {
    set_numbers::<M, Fmi2, _>(c, "fmi2SetReal", Call::Set, vr, nvr, value, nvr).into()
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer,
) -> fmi2Status {
    set_numbers::<M, Fmi2, _>(c, "fmi2SetInteger", Call::Set, vr, nvr, value, nvr).into()
}

/// Any non-zero fmi2Boolean is true (the C convention).
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean,
) -> fmi2Status {
    let from_c = |_: &_, x| Ok(x != fmi2False);
    set_values::<M, Fmi2, bool, fmi2Boolean>(
        c,
        "fmi2SetBoolean",
        Call::Set,
        vr,
        nvr,
        value,
        nvr,
        VarType::Boolean,
        from_c,
        |_, _, _| Ok(()),
        M::set_boolean,
    )
    .into()
}

/// The models have no String variables: an empty request succeeds, any value reference is
/// unknown.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_string<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String,
) -> fmi2Status {
    no_such_type::<M, Fmi2>(c, "fmi2GetString", Call::Get, "String", vr, nvr, value.is_null())
        .into()
}

/// # Safety
/// As [`get_real`].
pub unsafe fn set_string<M: Model>(
    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String,
) -> fmi2Status {
    no_such_type::<M, Fmi2>(c, "fmi2SetString", Call::Set, "String", vr, nvr, value.is_null())
        .into()
}
