//! The plant FMU's variable table, built here and nowhere else: the value references, the
//! inputs and outputs of the model itself, and the parameter blocks' rows
//! ([`crate::fmu::params`]), merged in value-reference order.

use super::params;
use fmi_shell::units;
use fmi_shell::{Causality, Element, ModelInfo, Table, Unit, Variability, Variable};
use plant_rapier::config::{PlantConfig, DEFAULT_F_MAX};
use vehicle::N_THRUSTERS;

/// First value reference of each array; entry i (0-based) is `VR_… + i`.
pub const VR_F_TH: u32 = 0;
pub const VR_HEALTH: u32 = 8;
pub const VR_CURRENT: u32 = 16;
pub const VR_ETA: u32 = 19;
pub const VR_NU: u32 = 25;
pub const VR_ETA_START: u32 = 31;
pub const VR_NU_START: u32 = 37;
pub const VR_F_MAX: u32 = 43;
pub const VR_TIME_CONSTANT: u32 = 44;
/// The independent variable `time` of OdinPlant3.fmu (FMI 3.0); no variable of the table takes it.
pub const VR_FMI3_TIME: u32 = 45;
/// The varying current (docs/ocean.md): Integer `current_model` (0 constant, 1 Gauss–Markov),
/// Integer `current_seed`, then Reals: the three processes' [speed, direction, vertical
/// direction] mean, sigma, time constant, min and max, and the depth gradient.
pub const VR_CURRENT_MODEL: u32 = 46;
pub const VR_CURRENT_SEED: u32 = 47;
pub const VR_CURRENT_MEAN: u32 = 48;
pub const VR_CURRENT_SIGMA: u32 = 51;
pub const VR_CURRENT_TIME_CONSTANT: u32 = 54;
pub const VR_CURRENT_MIN: u32 = 57;
pub const VR_CURRENT_MAX: u32 = 60;
pub const VR_CURRENT_DEPTH_GRADIENT: u32 = 63;
/// The thrusters' dynamics (docs/ocean.md): Integer `thruster_model` (0 the lag of
/// `thruster_time_constant`, 1 Yoerger's rotor), then its alpha, k_forward, k_reverse, dead_zone.
pub const VR_THRUSTER_MODEL: u32 = 64;
pub const VR_THRUSTER_ALPHA: u32 = 65;
pub const VR_THRUSTER_K_FORWARD: u32 = 66;
pub const VR_THRUSTER_K_REVERSE: u32 = 67;
pub const VR_THRUSTER_DEAD_ZONE: u32 = 68;
/// The seabed (docs/ocean.md): Integer `seabed_model` (0 none, 1 a flat seabed), its depth,
/// friction and restitution; outputs: Boolean `contact` and `contact_force[1..3]`.
pub const VR_SEABED_MODEL: u32 = 69;
pub const VR_SEABED_DEPTH: u32 = 70;
pub const VR_SEABED_FRICTION: u32 = 71;
pub const VR_SEABED_RESTITUTION: u32 = 72;
pub const VR_CONTACT: u32 = 73;
pub const VR_CONTACT_FORCE: u32 = 74;
/// The sensors (docs/ocean.md): Integer `sensors_model` (0 ideal, 1 noisy), Integer
/// `sensors_seed`, per group (position, depth, attitude, velocity, angular rate) `sensor_sigma`,
/// `sensor_bias_walk`, `sensor_rate`; outputs `eta_measured[6]`, `nu_measured[6]`.
pub const VR_SENSORS_MODEL: u32 = 77;
pub const VR_SENSORS_SEED: u32 = 78;
pub const VR_SENSOR_SIGMA: u32 = 79;
pub const VR_SENSOR_BIAS_WALK: u32 = 84;
pub const VR_SENSOR_RATE: u32 = 89;
pub const VR_ETA_MEASURED: u32 = 94;
pub const VR_NU_MEASURED: u32 = 100;
/// The waves (docs/ocean.md): Integers `wave_model` (0 flat, 1 JONSWAP), `wave_seed`,
/// `wave_components`, then Reals `wave_height`, `wave_period`, `wave_gamma`, `wave_direction`,
/// `wave_spreading`, `wave_surface_z`.
pub const VR_WAVE_MODEL: u32 = 106;
pub const VR_WAVE_SEED: u32 = 107;
pub const VR_WAVE_COMPONENTS: u32 = 108;
pub const VR_WAVE_HEIGHT: u32 = 109;
pub const VR_WAVE_SURFACE_Z: u32 = 114;
/// A fault the plant schedules itself (docs/cosim.md, "SSP"): Real `fault_time`, Reals
/// `fault_health[1..8]` (the health of each thruster from `fault_time` on), and outputs
/// `reported_health[1..8]` (what the schedule says now), for a controller's `thruster_health`.
pub const VR_FAULT_TIME: u32 = 115;
pub const VR_FAULT_HEALTH: u32 = 116;
pub const VR_REPORTED_HEALTH: u32 = 124;
/// Bessa's thruster (`thruster_model = 2`, docs/ocean.md): Reals `thruster_inertia` (J_msp),
/// `thruster_k_v1`, `thruster_k_v2` and the dead zone's edges `thruster_delta_forward` (δ_r ≥ 0),
/// `thruster_delta_reverse` (δ_l ≤ 0); its thrust coefficients are `thruster_k_forward` and
/// `thruster_k_reverse`.
pub const VR_THRUSTER_INERTIA: u32 = 132;
pub const VR_THRUSTER_K_V1: u32 = 133;
pub const VR_THRUSTER_K_V2: u32 = 134;
pub const VR_THRUSTER_DELTA_FORWARD: u32 = 135;
pub const VR_THRUSTER_DELTA_REVERSE: u32 = 136;
/// Static obstacles (docs/ocean.md), [`N_OBSTACLE_SLOTS`] slots: Integers `obstacle_shape[i]` (0
/// none, 1 a box, 2 a vertical cylinder), Reals `obstacle_center[3i-2..3i]` (m, NED),
/// `obstacle_size[3i-2..3i]` (a box's half extents; a cylinder's radius and half height, the third
/// unused), `obstacle_yaw[i]` (a box's yaw), and the material shared by all of them.
pub const VR_OBSTACLE_SHAPE: u32 = 137;
pub const VR_OBSTACLE_CENTER: u32 = 141;
pub const VR_OBSTACLE_SIZE: u32 = 153;
pub const VR_OBSTACLE_YAW: u32 = 165;
pub const VR_OBSTACLE_FRICTION: u32 = 169;
pub const VR_OBSTACLE_RESTITUTION: u32 = 170;
/// Integer outputs `sensor_count[1..5]`: how many readings each sensor group (position, depth,
/// attitude, velocity, angular rate) has delivered, so that a master can tell a new reading of
/// `eta_measured`, `nu_measured` from a held one.
pub const VR_SENSOR_COUNT: u32 = 171;
/// The IMU's accelerometers and the sensors' further options (docs/ocean.md), Reals from
/// `VR_ACCELEROMETER_SIGMA` on (the rows of the sensors' block); outputs `accelerometer[1..3]` (the
/// specific force, m/s², body frame) and the Integer `accelerometer_count`.
pub const VR_ACCELEROMETER_SIGMA: u32 = 176;
pub const VR_ACCELEROMETER_BIAS_WALK: u32 = 177;
pub const VR_ACCELEROMETER_RATE: u32 = 178;
pub const VR_USBL_LATENCY: u32 = 179;
pub const VR_USBL_OUTLIER_PROBABILITY: u32 = 180;
pub const VR_USBL_OUTLIER_SIGMA: u32 = 181;
pub const VR_DVL_NOISE_PER_SPEED: u32 = 182;
pub const VR_ACCELEROMETER: u32 = 183;
pub const VR_ACCELEROMETER_COUNT: u32 = 186;
/// How many obstacles the FMU can hold (convex hulls and more obstacles: scenario files and
/// the library).
pub const N_OBSTACLE_SLOTS: usize = 4;

pub(crate) static INFO: ModelInfo = ModelInfo {
    model_name: "OdinPlant",
    model_identifier: "OdinPlant",
    guid: "{5b0d7c2e-8f41-4a9e-b3d6-0d1e2a7f6c45}",
    description:
        "ODIN AUV (Ismail et al. 2014, appendix) as a rapier3d-f64 rigid body with Fossen's damping, restoring forces, added mass and 8 thrusters (saturation, lag, health)",
    version: "0.1.0",
    units: &[
        units::METRE,
        units::METRE_PER_SECOND,
        units::RADIAN,
        units::RADIAN_PER_SECOND,
        units::NEWTON,
        Unit { name: "s", kg: 0, m: 0, s: 1, rad: 0, display: None },
        Unit { name: "m-1", kg: 0, m: -1, s: 0, rad: 0, display: None },
        Unit { name: "rad-1", kg: 0, m: 0, s: 0, rad: -1, display: None },
        Unit { name: "N.s2/rad2", kg: 1, m: 1, s: 0, rad: -2, display: None },
        Unit { name: "Hz", kg: 0, m: 0, s: -1, rad: 0, display: None },
        Unit { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display: None },
        Unit { name: "N.m.s/rad", kg: 1, m: 2, s: -1, rad: -1, display: None },
        Unit { name: "N.m.s2/rad2", kg: 1, m: 2, s: 0, rad: -2, display: None },
        Unit { name: "rad2/s2", kg: 0, m: 0, s: -2, rad: 2, display: None },
        units::METRE_PER_SECOND2,
    ],
    fmi3_model_identifier: Some("OdinPlant3"),
    ..ModelInfo::WORKSPACE
};

const ETA_NAMES: [&str; 6] =
    ["x (north)", "y (east)", "z (down)", "roll phi", "pitch theta", "yaw psi"];
const NU_NAMES: [&str; 6] =
    ["surge u", "sway v", "heave w", "roll rate p", "pitch rate q", "yaw rate r"];

/// An Integer output that steps on each new reading of a sensor group (calculated, no unit).
fn reading_counter(name: String, value_reference: u32, description: &str) -> Variable {
    Variable {
        name,
        value_reference,
        causality: Causality::Output,
        variability: Variability::Discrete,
        initial: Some(fmi_shell::Initial::Calculated),
        start: fmi_shell::Start::Integer(None),
        unit: None,
        min: None,
        max: None,
        description: description.into(),
        feedthrough: false,
    }
}

/// The Reals `build` declares in a table of their own, moved to value references from `first` on.
fn placed(first: u32, build: impl FnOnce(&mut Table)) -> Vec<Variable> {
    // The outputs are the plant's states: they do not depend directly on its inputs.
    let mut t = Table::new(false);
    build(&mut t);
    t.into_vec()
        .into_iter()
        .map(|v| Variable { value_reference: first + v.value_reference, ..v })
        .collect()
}

fn el(start: Option<f64>, unit: Option<&'static str>, description: String) -> Element {
    Element { start, unit, description }
}

/// The model's own inputs and outputs and the Reals of its [`PlantConfig`] (the parameter
/// blocks are [`params`]' rows).
fn model_variables() -> Vec<Variable> {
    use Causality::*;
    use Variability::*;
    let d = PlantConfig::default();
    let ned = ["north", "east", "down"];
    let mut v = Vec::new();
    v.extend(placed(VR_F_TH, |t| {
        t.reals(
            "F_th",
            Input,
            Continuous,
            (1..=N_THRUSTERS).map(|i| {
                el(
                    Some(0.0),
                    Some("N"),
                    format!("commanded force of thruster {i} (E column {i}), held over a step"),
                )
            }),
        );
    }));
    v.extend(placed(VR_HEALTH, |t| {
        let words = |i| {
            format!(
                "health of thruster {i}: 1 healthy, 0 failed, between them the delivered fraction"
            )
        };
        t.reals(
            "thruster_health",
            Input,
            Continuous,
            (1..=N_THRUSTERS).map(|i| el(Some(1.0), None, words(i))),
        );
        t.bound(0, N_THRUSTERS, Some(0.0), Some(1.0));
    }));
    v.extend(placed(VR_CURRENT, |t| {
        t.reals(
            "current",
            Input,
            Continuous,
            ned.iter().map(|axis| {
                el(Some(0.0), Some("m/s"), format!("ocean current, earth frame ({axis})"))
            }),
        );
    }));
    v.extend(placed(VR_ETA, |t| {
        let words = |i: usize| {
            format!(
                "pose, NED, ZYX Euler: {} (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)",
                ETA_NAMES[i]
            )
        };
        t.reals("eta", Output, Continuous, (0..6).map(|i| el(None, Some(units::POSE[i]), words(i))));
        t.reals("nu", Output, Continuous, (0..6).map(|i| el(None, Some(units::VELOCITY[i]), format!("body-frame velocity of the body origin: {}", NU_NAMES[i]))));
        t.reals("eta_start", Parameter, Fixed, (0..6).map(|i| el(Some(d.eta0[i]), Some(units::POSE[i]), format!("initial pose: {}", ETA_NAMES[i]))));
        t.reals("nu_start", Parameter, Fixed, (0..6).map(|i| el(Some(d.nu0[i]), Some(units::VELOCITY[i]), format!("initial velocity: {}", NU_NAMES[i]))));
        t.reals("F_max", Parameter, Fixed, [el(Some(DEFAULT_F_MAX), Some("N"), "saturation of every thruster, |F| <= F_max (> 0)".into())]);
        t.reals("thruster_time_constant", Parameter, Fixed, [el(Some(d.time_constant), Some("s"), "first-order lag of the thrusters; 0 = none".into())]);
        t.bound(VR_F_MAX - VR_ETA, 2, Some(0.0), None);
    }));
    v.push(Variable {
        name: "contact".into(),
        value_reference: VR_CONTACT,
        causality: Output,
        variability: Discrete,
        initial: Some(fmi_shell::Initial::Calculated),
        start: fmi_shell::Start::Boolean(None),
        unit: None,
        min: None,
        max: None,
        description: "true while the hull touches the seabed (over the last rapier sub-step)"
            .into(),
        feedthrough: false,
    });
    v.extend(placed(VR_CONTACT_FORCE, |t| {
        let words = |axis| format!("force of the seabed on the hull, earth frame ({axis}), over the last rapier sub-step");
        t.reals("contact_force", Output, Continuous, ned.iter().map(|axis| el(None, Some("N"), words(axis))));
    }));
    v.extend(placed(VR_ETA_MEASURED, |t| {
        t.reals(
            "eta_measured",
            Output,
            Continuous,
            (0..6).map(|i| {
                el(
                    None,
                    Some(units::POSE[i]),
                    format!("measured pose: {} (the sensors' held reading)", ETA_NAMES[i]),
                )
            }),
        );
        t.reals(
            "nu_measured",
            Output,
            Continuous,
            (0..6).map(|i| {
                el(
                    None,
                    Some(units::VELOCITY[i]),
                    format!("measured velocity: {} (the sensors' held reading)", NU_NAMES[i]),
                )
            }),
        );
    }));
    v.extend(placed(VR_REPORTED_HEALTH, |t| {
        let words = |i| format!("health of thruster {i} by the fault schedule now: 1 before fault_time, fault_health[{i}] from then (for a controller's thruster_health[{i}])");
        t.reals("reported_health", Output, Discrete, (1..=N_THRUSTERS).map(|i| el(None, None, words(i))));
    }));
    for g in 0..plant_rapier::sensors::GROUPS.len() {
        // One description for all five: FMI 3.0 gives the array one.
        v.push(reading_counter(
            format!("sensor_count[{}]", g + 1),
            VR_SENSOR_COUNT + g as u32,
            "readings each sensor group has delivered (1 position, 2 depth, 3 attitude, 4 velocity, 5 angular_rate), the one at t = 0 included, modulo 2^31: a new value means a new reading in eta_measured, nu_measured; with sensors_model = 0, 1 + the rapier sub-steps taken",
        ));
    }
    v.extend(placed(VR_ACCELEROMETER, |t| {
        let words = |a| format!("measured specific force R^T (dv/dt - g), body frame {a}; with sensors_model = 0, the true one over the last rapier sub-step");
        t.reals("accelerometer", Output, Continuous, ["x (forward)", "y (starboard)", "z (down)"].map(|a| el(None, Some("m/s2"), words(a))));
    }));
    v.push(reading_counter(
        "accelerometer_count".into(),
        VR_ACCELEROMETER_COUNT,
        "readings the accelerometers have delivered, the one at t = 0 included, modulo 2^31: a new value means a new reading in accelerometer; with sensors_model = 0, 1 + the rapier sub-steps taken",
    ));
    v
}

/// The table, sorted by value reference: dense from 0, but for the FMI 3.0 face's `time`.
pub(crate) fn variables() -> Vec<Variable> {
    let mut v = model_variables();
    v.extend(params::rows().flat_map(params::Param::variables));
    v.sort_by_key(|v| v.value_reference);
    debug_assert!(
        v.iter()
            .map(|v| v.value_reference)
            .eq((0..=VR_ACCELEROMETER_COUNT).filter(|&vr| vr != VR_FMI3_TIME)),
        "value references not dense"
    );
    v
}
