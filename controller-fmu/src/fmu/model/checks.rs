//! Checks of the controller model that are not on the hot path: a restored (deserialized) state
//! passes the same checks as `fmi2SetReal` input before it is accepted, and a control law that
//! is not finite is reported with its real cause.

use super::super::variables::VARIABLES;
use super::ControllerModel;
use fmi_shell::{Causality, Model, ModelError, ModelResult, VarType};
use region_control::allocation::AllocatorKind;
use region_control::controller::Inputs;

fn restored_error(what: String) -> ModelError {
    ModelError::error(format!("serialized controller state refused: {what}"))
}

/// Every Real of the table finite; every input and parameter within its `[min, max]` and
/// accepted by `check_real` (health in [0, 1], region_scale > 0, F_max > 0,
/// ...); the clock and the named vectors (θ̂, the allocator's memory) finite; the Integer
/// parameters valid. A state that fails is refused by name instead of being restored: a NaN
/// health once made the next fmi2GetReal loop forever in the allocator's SVD.
pub(super) fn restored(m: &ControllerModel, vectors: &[(&str, &[f64])]) -> ModelResult<()> {
    for v in VARIABLES.iter().filter(|v| v.var_type() == VarType::Real) {
        let Some(&x) = m.reals.get(v.value_reference as usize) else { continue };
        if !x.is_finite() {
            return Err(restored_error(format!("{} = {x} is not finite", v.name)));
        }
        if !matches!(v.causality, Causality::Input | Causality::Parameter) {
            continue;
        }
        let below = v.min.is_some_and(|min| x < min);
        let above = v.max.is_some_and(|max| x > max);
        if below || above {
            return Err(restored_error(format!(
                "{} = {x} is outside [{}, {}]",
                v.name,
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY)
            )));
        }
        m.check_real(v.value_reference, x).map_err(|e| restored_error(e.message))?;
    }
    if !m.time.is_finite() {
        return Err(restored_error(format!("time = {} is not finite", m.time)));
    }
    for (name, values) in vectors {
        if let Some((i, x)) = values.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(restored_error(format!("{name}[{}] = {x} is not finite", i + 1)));
        }
    }
    if !(0..=1).contains(&m.reference) {
        return Err(restored_error(format!("reference = {} is not 0 or 1", m.reference)));
    }
    AllocatorKind::from_i32(m.allocator).map_err(restored_error)?;
    Ok(())
}

/// Why the control law is not finite: the Euler-angle Jacobian only where the pitch is at
/// (or within 1e-6 rad of) ±π/2; otherwise an overflow, naming the input of largest magnitude.
pub(super) fn law_not_finite(time: f64, inputs: &Inputs, reals: &[f64]) -> ModelError {
    let pitch = inputs.eta[4];
    if pitch.cos().abs() < 1e-6 {
        return ModelError::error(format!("the control law is not finite at t = {time}: pitch {pitch} rad is at ±pi/2, where the Euler-angle Jacobian is singular"));
    }
    let largest = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Input && v.var_type() == VarType::Real)
        .filter_map(|v| reals.get(v.value_reference as usize).map(|x| (v.name.as_str(), *x)))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    let (name, x) = largest.unwrap_or(("eta[1]", inputs.eta[0]));
    ModelError::error(format!(
        "the control law is not finite at t = {time}: it overflows (the Euler-angle Jacobian is regular, pitch {pitch} rad); the input of largest magnitude is {name} = {x:e}"
    ))
}
