//! The closed-loop FMU's variables: this table is the single source of truth for value
//! references, causality, units and start values, from which `modelDescription.xml` is generated.
//! Value references start at 1: 0 is the FMI 3.0 face's `time`.

use crate::scenarios::{observer_index, Scenario};
use fmi_shell::units;
use fmi_shell::{Causality, Initial, ModelInfo, Start, Table, Unit, Variability, Variable};
use navigation::ObserverKind;
use scenario::cases::{DURATION, KAPPA_REGION, STEP};
use scenario::numbered::range;
use scenario::{Allocator, Law};
use std::sync::LazyLock;

/// Value references. Reals first, each block a structured array.
pub mod vr {
    /// The FMI 3.0 face's independent variable `time`; no variable of the table takes it.
    pub const FMI3_TIME: u32 = 0;
    pub const KAPPA_R: u32 = 1;
    pub const FAULT_TIME: u32 = 2;
    pub const ETA: u32 = 3;
    pub const NU: u32 = 9;
    pub const ETA_D: u32 = 15;
    pub const ETA_D_DOT: u32 = 21;
    pub const ETA_D_DDOT: u32 = 27;
    pub const F_TH: u32 = 33;
    pub const THRUSTER_HEALTH: u32 = 41;
    pub const TOTAL_INPUT: u32 = 49;
    /// One past the last Real (the slots 0..N_REAL of the model's Reals).
    pub const N_REAL: usize = 50;
    /// Integer parameters: the controller's law and allocator, numbered as its FMU's.
    pub const LAW: u32 = 50;
    pub const ALLOCATOR: u32 = 51;
    /// Boolean parameters `thruster_fails[1..8]`.
    pub const THRUSTER_FAILS: u32 = 52;
    /// Boolean output: the controller's f ≤ 0.
    pub const INSIDE_REGION: u32 = 60;
    /// Integer parameters appended after the first table: the scenario and the observer.
    pub const SCENARIO: u32 = 61;
    pub const OBSERVER: u32 = 62;
    /// Real outputs `eta_hat[1..6]`: the pose the controller was given.
    pub const ETA_HAT: u32 = 63;
    /// One past the largest value reference.
    pub const N_VR: usize = 69;

    /// Whether a Real value reference is an output (computed by the loop).
    pub fn is_real_output(vr: u32) -> bool {
        (ETA..N_REAL as u32).contains(&vr) || (ETA_HAT..ETA_HAT + 6).contains(&vr)
    }
}

pub const GUID: &str = "{3c0f6d8e-2b7a-4e15-9c4d-81a5f0e7b962}";

static UNITS: [Unit; 9] = units::concat(&[
    &units::POSE_AND_VELOCITY,
    &units::ACCELERATIONS,
    &[units::NEWTON, Unit::si("N.s", 1, 1, -1, 0), Unit::si("s", 0, 0, 1, 0)],
]);

pub static INFO: ModelInfo = ModelInfo {
    model_name: "OdinClosedLoop",
    model_identifier: "OdinClosedLoop",
    guid: GUID,
    description: "The paper's experiment as one FMU: the ODIN AUV (rapier plant, Fossen hydrodynamics; calm water and ideal sensors, or \
                  odin-sim's harbour with its current, waves, noisy sensors and navigation observer) under adaptive region tracking \
                  control with fault-tolerant thrust allocation on scenario.md's path, stepped every 0.01 s in odin-sim's order (its \
                  outputs are odin-sim's run); NED / SNAME conventions",
    version: env!("CARGO_PKG_VERSION"),
    units: &UNITS,
    default_experiment: (0.0, DURATION, STEP),
    // A state is a clone of the loop (plant-rapier's plant rebuilds its world from the body's
    // state); serializing it would need the plant's, the controller's and the allocator's layouts
    // in one format, which nothing asks for yet.
    can_serialize_fmu_state: false,
    fmi3_model_identifier: Some("OdinClosedLoop3"),
    ..ModelInfo::WORKSPACE
};

fn scalar(
    name: String, causality: Causality, start: Start, bounds: Option<(f64, f64)>, description: &str,
) -> Variable {
    let parameter = causality == Causality::Parameter;
    Variable {
        name,
        value_reference: 0,
        causality,
        variability: if parameter { Variability::Fixed } else { Variability::Discrete },
        initial: Some(if parameter { Initial::Exact } else { Initial::Calculated }),
        start,
        unit: None,
        min: bounds.map(|b| b.0),
        max: bounds.map(|b| b.1),
        description: description.into(),
        feedthrough: false,
    }
}

fn numbered(name: &str, start: i32, range: std::ops::RangeInclusive<i32>, what: &str) -> Variable {
    let bounds = Some((f64::from(*range.start()), f64::from(*range.end())));
    scalar(name.into(), Causality::Parameter, Start::Integer(Some(start)), bounds, what)
}

/// The numbers 0..n of an enumeration of n choices.
fn last(n: usize) -> std::ops::RangeInclusive<i32> {
    0..=(n as i32 - 1)
}

fn build() -> Vec<Variable> {
    // The outputs are the loop's state at the end of the last step: no inputs, no feedthrough.
    let mut t = Table::new(false);
    assert_eq!(t.reserve(), vr::FMI3_TIME);
    t.parameters("kappa_r", &[KAPPA_REGION], &[], "Region half-size kappa_r the controller aims for and the run is scored with, >= 0 (odin-sim: 0.25 region control, 0.001 conventional tracking)");
    t.parameters(
        "fault_time",
        &[120.0],
        &["s"],
        "When the thrusters of thruster_fails fail completely, >= 0 (the paper's case 2: 120 s)",
    );
    t.outputs(
        "eta",
        6,
        &units::POSE,
        "The vehicle's pose [x, y, z, phi, theta, psi] (NED, ZYX Euler angles)",
    );
    t.outputs("nu", 6, &units::VELOCITY, "The vehicle's body velocity [u, v, w, p, q, r]");
    t.outputs(
        "eta_d",
        6,
        &units::POSE,
        "The region's reference point on scenario.md's path, as the controller is given it",
    );
    t.outputs("eta_d_dot", 6, &units::VELOCITY, "Time derivative of eta_d");
    t.outputs("eta_d_ddot", 6, &units::ACCELERATION, "Second time derivative of eta_d");
    t.outputs(
        "F_th",
        8,
        &["N"; 8],
        "The controller's thruster commands at this time (thrusters 1-4 horizontal, 5-8 vertical), applied over the next step",
    );
    t.outputs("thruster_health", 8, &[], "Thruster health at this time: 1 healthy, 0 failed");
    t.outputs("total_input", 1, &["N.s"], "Table 1's total input so far: the step times the sum, over the samples from t = 0 to this time, of ||F_th[1..4]||_2 + ||F_th[5..8]||_2 (summary.json's total_input_Ns at the run's end)");
    debug_assert_eq!(t.next_vr() as usize, vr::N_REAL);
    t.bound(vr::KAPPA_R, 2, Some(0.0), None);
    t.push(numbered("law", Law::default().index(), range::<Law>(), &Law::description()));
    t.push(numbered(
        "allocator",
        Allocator::default().index(),
        range::<Allocator>(),
        "Thrust allocation: 0 = weighted pseudoinverse (paper eq. 20), 1 = saturation-weighted, 2 = l-infinity minimax, 3 = box-constrained least squares (docs/allocation.md)",
    ));
    for i in 1..=8 {
        t.push(scalar(
            format!("thruster_fails[{i}]"),
            Causality::Parameter,
            Start::Boolean(Some(false)),
            None,
            "Whether this thruster fails completely at fault_time; none, the default, is the paper's case 1 (no fault), [1] and [5] its case 2",
        ));
    }
    t.push(scalar(
        "inside_region".into(),
        Causality::Output,
        Start::Boolean(None),
        None,
        "True when the controller's region function f <= 0",
    ));
    t.push(numbered(
        "scenario",
        Scenario::default().index(),
        last(Scenario::ALL.len()),
        Scenario::DESCRIPTION,
    ));
    t.push(numbered(
        "observer",
        observer_index(ObserverKind::None),
        last(ObserverKind::ALL.len()),
        "What stands between the sensors and the controller, as odin-sim's --observer: 0 = none (the readings as they are), 1 = kf (an EKF filtering noise), 2 = wave_filter (the DP observer: the controller acts on the low-frequency motion, its region shrunk by the wave margin, law 1 with its sea tuning; docs/navigation.md)",
    ));
    t.outputs(
        "eta_hat",
        6,
        &units::POSE,
        "The pose the controller was given at this time: the observer's estimate, or the sensors' reading without one (eta with ideal sensors)",
    );
    debug_assert_eq!(t.next_vr() as usize, vr::N_VR);
    t.into_vec()
}

pub static VARIABLES: LazyLock<Vec<Variable>> = LazyLock::new(build);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_reference_constants_name_the_right_variables() {
        let named = [
            ("kappa_r", vr::KAPPA_R),
            ("fault_time", vr::FAULT_TIME),
            ("eta[1]", vr::ETA),
            ("nu[1]", vr::NU),
            ("eta_d[1]", vr::ETA_D),
            ("eta_d_dot[1]", vr::ETA_D_DOT),
            ("eta_d_ddot[1]", vr::ETA_D_DDOT),
            ("F_th[1]", vr::F_TH),
            ("thruster_health[8]", vr::THRUSTER_HEALTH + 7),
            ("total_input", vr::TOTAL_INPUT),
            ("law", vr::LAW),
            ("allocator", vr::ALLOCATOR),
            ("thruster_fails[1]", vr::THRUSTER_FAILS),
            ("thruster_fails[8]", vr::THRUSTER_FAILS + 7),
            ("inside_region", vr::INSIDE_REGION),
            ("scenario", vr::SCENARIO),
            ("observer", vr::OBSERVER),
            ("eta_hat[1]", vr::ETA_HAT),
            ("eta_hat[6]", vr::ETA_HAT + 5),
        ];
        let faults = fmi_shell::table::faults(&VARIABLES, &UNITS, &named);
        assert!(faults.is_empty(), "{faults:#?}");
        assert!(
            VARIABLES.iter().map(|v| v.value_reference).eq(1..vr::N_VR as u32),
            "value references are dense from 1 and sorted"
        );
    }
}
