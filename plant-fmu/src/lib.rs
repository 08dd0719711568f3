//! The plant's FMU face: `OdinPlant.fmu` (FMI 2.0) and `OdinPlant3.fmu` (FMI 3.0), a
//! [`PlantModel`] over `plant_rapier`'s [`RapierPlant`], with its variable table built in
//! [`variables`] and nowhere else. The physics (rapier, Fossen's forces, the ocean models) is
//! `plant-rapier`, which knows nothing of FMI; this crate maps FMI variables onto its
//! [`PlantConfig`] and exports the C ABI (`fmi_shell::export_fmi2!`, `export_fmi3!`).

use fmi_shell::{Causality, DisplayUnit, Element, Model, ModelError, ModelInfo, ModelResult, Table, Unit, Variability, Variable, DEGREES};
use plant_rapier::config::{PlantConfig, DEFAULT_F_MAX};
use plant_rapier::ocean::{check_current_speed, CurrentProcessConfig, GaussMarkov};
use plant_rapier::plant::{RapierPlant, MAX_SUBSTEPS_PER_CALL};
use plant_rapier::thrusters::{Bessa, ThrusterDynamics, Yoerger};
use plant_rapier::waves::WaveConfig;
use std::sync::OnceLock;
use vehicle::{Thrust, Vec3, Vec6, N_THRUSTERS};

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
/// The IMU's accelerometers and the sensors' further options (docs/ocean.md), Reals in the order
/// of [`SENSOR_OPTIONS`] from `VR_ACCELEROMETER_SIGMA` on; outputs `accelerometer[1..3]` (the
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
/// A Real parameter of the table: name, unit, min, max, description.
pub type RealParameter = (&'static str, Option<&'static str>, Option<f64>, Option<f64>, &'static str);
/// The Real sensor options from `VR_ACCELEROMETER_SIGMA` on.
pub const SENSOR_OPTIONS: [RealParameter; 7] = [
    ("accelerometer_sigma", Some("m/s2"), Some(0.0), None, "white noise sigma (>= 0) of the accelerometers' specific force"),
    ("accelerometer_bias_walk", None, Some(0.0), None, "bias random walk (>= 0; m/s2 per sqrt(s)) of the accelerometers"),
    (
        "accelerometer_rate",
        Some("Hz"),
        Some(plant_rapier::sensors::MIN_SENSOR_RATE),
        Some(plant_rapier::sensors::MAX_SENSOR_RATE),
        "readings per second (in [0.001, 10000]) of the accelerometers",
    ),
    ("usbl_latency", Some("s"), Some(0.0), None, "a position fix (x, y) is held from this long after the instant it measures on; in [0, 1 / sensor_rate[1]); 0: none"),
    ("usbl_outlier_probability", None, Some(0.0), Some(1.0), "probability (in [0, 1]) that a position fix is an outlier; 0: none"),
    ("usbl_outlier_sigma", Some("m"), Some(0.0), None, "standard deviation (>= 0) of an outlier's extra error on x and y"),
    ("dvl_noise_per_speed", None, Some(0.0), None, "the DVL's sigma grows by this times the speed |(u, v, w)| (>= 0; 0.003 is 0.3 %); 0: constant"),
];
/// How many obstacles the FMU can hold (convex hulls and more obstacles: scenario files and
/// the library).
pub const N_OBSTACLE_SLOTS: usize = 4;

static INFO: ModelInfo = ModelInfo {
    model_name: "OdinPlant",
    model_identifier: "OdinPlant",
    guid: "{5b0d7c2e-8f41-4a9e-b3d6-0d1e2a7f6c45}",
    description:
        "ODIN AUV (Ismail et al. 2014, appendix) as a rapier3d-f64 rigid body with Fossen's damping, restoring forces, added mass and 8 thrusters (saturation, lag, health)",
    author: "odin-region",
    version: "0.1.0",
    generation_tool: fmi_shell::GENERATION_TOOL,
    units: &[
        Unit { name: "m", kg: 0, m: 1, s: 0, rad: 0, display: None },
        Unit { name: "m/s", kg: 0, m: 1, s: -1, rad: 0, display: None },
        Unit { name: "rad", kg: 0, m: 0, s: 0, rad: 1, display: Some(DisplayUnit { name: "deg", factor: DEGREES }) },
        Unit { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1, display: Some(DisplayUnit { name: "deg/s", factor: DEGREES }) },
        Unit { name: "N", kg: 1, m: 1, s: -2, rad: 0, display: None },
        Unit { name: "s", kg: 0, m: 0, s: 1, rad: 0, display: None },
        Unit { name: "m-1", kg: 0, m: -1, s: 0, rad: 0, display: None },
        Unit { name: "rad-1", kg: 0, m: 0, s: 0, rad: -1, display: None },
        Unit { name: "N.s2/rad2", kg: 1, m: 1, s: 0, rad: -2, display: None },
        Unit { name: "Hz", kg: 0, m: 0, s: -1, rad: 0, display: None },
        Unit { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display: None },
        Unit { name: "N.m.s/rad", kg: 1, m: 2, s: -1, rad: -1, display: None },
        Unit { name: "N.m.s2/rad2", kg: 1, m: 2, s: 0, rad: -2, display: None },
        Unit { name: "rad2/s2", kg: 0, m: 0, s: -2, rad: 2, display: None },
        Unit { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0, display: None },
    ],
    default_experiment: (0.0, 300.0, 0.01),
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    fmi3_model_identifier: Some("OdinPlant3"),
};

const ETA_UNITS: [&str; 6] = ["m", "m", "m", "rad", "rad", "rad"];
const NU_UNITS: [&str; 6] = ["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"];
const ETA_NAMES: [&str; 6] = ["x (north)", "y (east)", "z (down)", "roll phi", "pitch theta", "yaw psi"];
const NU_NAMES: [&str; 6] = ["surge u", "sway v", "heave w", "roll rate p", "pitch rate q", "yaw rate r"];

/// The table, sorted by value reference; the `VR_…` constants are checked against it.
/// An Integer output that steps on each new reading of a sensor group (calculated, no unit).
fn reading_counter(name: String, description: &str) -> Variable {
    Variable {
        name,
        value_reference: 0,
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

fn variables() -> Vec<Variable> {
    use Causality::*;
    use Variability::*;
    let d = PlantConfig::default();
    let el = |start: Option<f64>, unit: Option<&'static str>, description: String| Element { start, unit, description };
    // The outputs are the plant's states: they do not depend directly on its inputs.
    let mut t = Table::new(false);
    let vr = t.reals("F_th", Input, Continuous, (1..=N_THRUSTERS).map(|i| el(Some(0.0), Some("N"), format!("commanded force of thruster {i} (E column {i}), held over a step"))));
    debug_assert_eq!(vr, VR_F_TH);
    let vr = t.reals(
        "thruster_health",
        Input,
        Continuous,
        (1..=N_THRUSTERS).map(|i| el(Some(1.0), None, format!("health of thruster {i}: 1 healthy, 0 failed, between them the delivered fraction"))),
    );
    debug_assert_eq!(vr, VR_HEALTH);
    t.bound(VR_HEALTH, N_THRUSTERS, Some(0.0), Some(1.0));
    let vr = t.reals("current", Input, Continuous, ["north", "east", "down"].iter().map(|axis| el(Some(0.0), Some("m/s"), format!("ocean current, earth frame ({axis})"))));
    debug_assert_eq!(vr, VR_CURRENT);
    let vr = t.reals(
        "eta",
        Output,
        Continuous,
        (0..6).map(|i| {
            el(
                None,
                Some(ETA_UNITS[i]),
                format!(
                    "pose, NED, ZYX Euler: {} (angles continued without jumps: phi, psi unwrapped past +-pi, theta goes on past +-pi/2 where the vehicle pitches over)",
                    ETA_NAMES[i]
                ),
            )
        }),
    );
    debug_assert_eq!(vr, VR_ETA);
    let vr = t.reals("nu", Output, Continuous, (0..6).map(|i| el(None, Some(NU_UNITS[i]), format!("body-frame velocity of the body origin: {}", NU_NAMES[i]))));
    debug_assert_eq!(vr, VR_NU);
    let vr = t.reals("eta_start", Parameter, Fixed, (0..6).map(|i| el(Some(d.eta0[i]), Some(ETA_UNITS[i]), format!("initial pose: {}", ETA_NAMES[i]))));
    debug_assert_eq!(vr, VR_ETA_START);
    let vr = t.reals("nu_start", Parameter, Fixed, (0..6).map(|i| el(Some(d.nu0[i]), Some(NU_UNITS[i]), format!("initial velocity: {}", NU_NAMES[i]))));
    debug_assert_eq!(vr, VR_NU_START);
    let vr = t.reals("F_max", Parameter, Fixed, [el(Some(DEFAULT_F_MAX), Some("N"), "saturation of every thruster, |F| <= F_max (> 0)".into())]);
    debug_assert_eq!(vr, VR_F_MAX);
    t.bound(VR_F_MAX, 1, Some(0.0), None);
    let vr = t.reals("thruster_time_constant", Parameter, Fixed, [el(Some(d.time_constant), Some("s"), "first-order lag of the thrusters; 0 = none".into())]);
    debug_assert_eq!(vr, VR_TIME_CONSTANT);
    t.bound(VR_TIME_CONSTANT, 1, Some(0.0), None);
    // The FMI 3.0 face's time: a variable added later goes after it.
    assert_eq!(t.reserve(), VR_FMI3_TIME);
    let g = CurrentParams::default();
    let integer = |name: &str, start: i32, min: f64, max: f64, description: &str| Variable {
        name: name.into(),
        value_reference: 0,
        causality: Parameter,
        variability: Fixed,
        initial: Some(fmi_shell::Initial::Exact),
        start: fmi_shell::Start::Integer(Some(start)),
        unit: None,
        min: Some(min),
        max: Some(max),
        description: description.into(),
        feedthrough: false,
    };
    let vr = t.push(integer(
        "current_model",
        g.model,
        0.0,
        1.0,
        "0: the current is the `current` input alone; 1: plus a Gauss-Markov process on its speed and directions (docs/ocean.md)",
    ));
    debug_assert_eq!(vr, VR_CURRENT_MODEL);
    // Any Integer is a seed: no range to declare.
    let vr = t.push(Variable {
        min: None,
        max: None,
        ..integer("current_seed", g.seed, 0.0, 0.0, "seed of the current's noise (the same seed replays the same current bit for bit)")
    });
    debug_assert_eq!(vr, VR_CURRENT_SEED);
    const WHAT: [&str; 3] = ["speed", "horizontal direction (towards, from north to east)", "vertical direction (positive down)"];
    const UNITS: [&str; 3] = ["m/s", "rad", "rad"];
    for (first, name, values, units, words) in [
        (VR_CURRENT_MEAN, "current_mean", g.mean, UNITS, "mean of the Gauss-Markov process of the current's"),
        (VR_CURRENT_SIGMA, "current_sigma", g.sigma, UNITS, "stationary standard deviation (>= 0) of the current's"),
        (VR_CURRENT_TIME_CONSTANT, "current_time_constant", g.time_constant, ["s"; 3], "time constant (> 0) of the current's"),
        (VR_CURRENT_MIN, "current_min", g.min, UNITS, "lower limit of the current's"),
        (VR_CURRENT_MAX, "current_max", g.max, UNITS, "upper limit of the current's"),
    ] {
        let vr = t.reals(name, Parameter, Fixed, (0..3).map(|i| el(Some(values[i]), Some(units[i]), format!("{words} {}", WHAT[i]))));
        debug_assert_eq!(vr, first);
    }
    t.bound(VR_CURRENT_SIGMA, 3, Some(0.0), None);
    t.bound(VR_CURRENT_TIME_CONSTANT, 3, Some(0.0), None);
    t.bound(VR_CURRENT_MIN, 1, Some(0.0), None);
    let vr = t.reals(
        "current_depth_gradient",
        Parameter,
        Fixed,
        [el(Some(g.depth_gradient), Some("m-1"), "the varying current's speed is scaled by max(0, 1 - current_depth_gradient z), z the depth (m, down)".into())],
    );
    debug_assert_eq!(vr, VR_CURRENT_DEPTH_GRADIENT);
    let th = ThrusterParams::default();
    let vr = t.push(integer(
        "thruster_model",
        th.model,
        0.0,
        2.0,
        "0: the force follows the command through the first-order lag thruster_time_constant; 1: Yoerger's rotor; 2: Bessa's motor and propeller (docs/ocean.md)",
    ));
    debug_assert_eq!(vr, VR_THRUSTER_MODEL);
    for (first, name, value, unit, words) in [
        (VR_THRUSTER_ALPHA, "thruster_alpha", th.alpha, "rad-1", "Yoerger's rotor: d(Omega)/dt = alpha (F/k - Omega |Omega|); > 0"),
        (VR_THRUSTER_K_FORWARD, "thruster_k_forward", th.k_forward, "N.s2/rad2", "thrust k Omega |Omega| for Omega >= 0; > 0"),
        (VR_THRUSTER_K_REVERSE, "thruster_k_reverse", th.k_reverse, "N.s2/rad2", "thrust k Omega |Omega| for Omega < 0; > 0"),
        (VR_THRUSTER_DEAD_ZONE, "thruster_dead_zone", th.dead_zone, "rad/s", "no thrust while |Omega| is below this; >= 0"),
    ] {
        let vr = t.reals(name, Parameter, Fixed, [el(Some(value), Some(unit), words.into())]);
        debug_assert_eq!(vr, first);
        t.bound(first, 1, Some(0.0), None);
    }
    let sb = SeabedParams::default();
    let vr =
        t.push(integer("seabed_model", sb.model, 0.0, 1.0, "0: open water; 1: a flat seabed at seabed_depth, the hull a ball collider of the vehicle's radius (docs/ocean.md)"));
    debug_assert_eq!(vr, VR_SEABED_MODEL);
    let vr = t.reals("seabed_depth", Parameter, Fixed, [el(Some(sb.depth), Some("m"), "depth of the seabed (NED z, positive down); the hull must start above it".into())]);
    debug_assert_eq!(vr, VR_SEABED_DEPTH);
    let vr = t.reals("seabed_friction", Parameter, Fixed, [el(Some(sb.friction), None, "Coulomb friction coefficient of the hull on the seabed; >= 0".into())]);
    debug_assert_eq!(vr, VR_SEABED_FRICTION);
    t.bound(VR_SEABED_FRICTION, 1, Some(0.0), None);
    let vr = t.reals("seabed_restitution", Parameter, Fixed, [el(Some(sb.restitution), None, "restitution of the hull on the seabed, in [0, 1]".into())]);
    debug_assert_eq!(vr, VR_SEABED_RESTITUTION);
    t.bound(VR_SEABED_RESTITUTION, 1, Some(0.0), Some(1.0));
    let vr = t.push(Variable {
        name: "contact".into(),
        value_reference: 0,
        causality: Output,
        variability: Variability::Discrete,
        initial: Some(fmi_shell::Initial::Calculated),
        start: fmi_shell::Start::Boolean(None),
        unit: None,
        min: None,
        max: None,
        description: "true while the hull touches the seabed (over the last rapier sub-step)".into(),
        feedthrough: false,
    });
    debug_assert_eq!(vr, VR_CONTACT);
    let vr = t.reals(
        "contact_force",
        Output,
        Continuous,
        ["north", "east", "down"]
            .iter()
            .map(|axis| el(None, Some("N"), format!("force of the seabed on the hull, earth frame ({axis}), over the last rapier sub-step"))),
    );
    debug_assert_eq!(vr, VR_CONTACT_FORCE);
    let sp = SensorParams::default();
    let vr = t.push(integer("sensors_model", sp.model, 0.0, 1.0, "0: eta_measured, nu_measured are the true state; 1: noisy sensors (docs/ocean.md)"));
    debug_assert_eq!(vr, VR_SENSORS_MODEL);
    let vr = t.push(Variable { min: None, max: None, ..integer("sensors_seed", sp.seed, 0.0, 0.0, "seed of the sensors' noise") });
    debug_assert_eq!(vr, VR_SENSORS_SEED);
    // The bias walk's unit (the reading's per square root of a second) has a half exponent,
    // which a unit definition cannot say: it is given in the description.
    const GROUP_UNITS: [Option<&str>; 5] = [Some("m"), Some("m"), Some("rad"), Some("m/s"), Some("rad/s")];
    for (first, name, values, units, words) in [
        (VR_SENSOR_SIGMA, "sensor_sigma", sp.sigma, GROUP_UNITS, "white noise sigma (>= 0) of the"),
        (VR_SENSOR_BIAS_WALK, "sensor_bias_walk", sp.bias_walk, [None; 5], "bias random walk (>= 0; the reading's unit per sqrt(s)) of the"),
        (VR_SENSOR_RATE, "sensor_rate", sp.rate, [Some("Hz"); 5], "readings per second (in [0.001, 10000]) of the"),
    ] {
        let vr = t.reals(name, Parameter, Fixed, (0..5).map(|i| el(Some(values[i]), units[i], format!("{words} {} sensor", plant_rapier::sensors::GROUPS[i].0))));
        debug_assert_eq!(vr, first);
        t.bound(first, 5, Some(0.0), None);
    }
    let vr = t.reals("eta_measured", Output, Continuous, (0..6).map(|i| el(None, Some(ETA_UNITS[i]), format!("measured pose: {} (the sensors' held reading)", ETA_NAMES[i]))));
    debug_assert_eq!(vr, VR_ETA_MEASURED);
    let vr = t.reals("nu_measured", Output, Continuous, (0..6).map(|i| el(None, Some(NU_UNITS[i]), format!("measured velocity: {} (the sensors' held reading)", NU_NAMES[i]))));
    debug_assert_eq!(vr, VR_NU_MEASURED);
    let wp = WaveParams::default();
    let vr = t.push(integer("wave_model", wp.model, 0.0, 1.0, "0: a flat sea; 1: linear waves from a JONSWAP spectrum (docs/ocean.md)"));
    debug_assert_eq!(vr, VR_WAVE_MODEL);
    let vr = t.push(Variable {
        min: None,
        max: None,
        ..integer("wave_seed", wp.seed, 0.0, 0.0, "seed of the wave components' phases, frequencies and directions")
    });
    debug_assert_eq!(vr, VR_WAVE_SEED);
    let vr = t.push(integer("wave_components", wp.components, 1.0, 1000.0, "number of wave components"));
    debug_assert_eq!(vr, VR_WAVE_COMPONENTS);
    for (name, value, unit, words, min) in [
        ("wave_height", wp.reals[0], Some("m"), "significant wave height Hs; > 0", Some(0.0)),
        ("wave_period", wp.reals[1], Some("s"), "peak period Tp; > 0", Some(0.0)),
        ("wave_gamma", wp.reals[2], None, "JONSWAP peak enhancement (3.3 North Sea, 1 Pierson-Moskowitz); >= 1", Some(1.0)),
        ("wave_direction", wp.reals[3], Some("rad"), "direction the waves travel to, from north towards east", None),
        ("wave_spreading", wp.reals[4], Some("rad"), "standard deviation of the components' directions (0: long-crested); >= 0", Some(0.0)),
        ("wave_surface_z", wp.reals[5], Some("m"), "NED z of the mean free surface (the depth below it is z - wave_surface_z)", None),
    ] {
        let vr = t.reals(name, Parameter, Fixed, [el(Some(value), unit, words.into())]);
        t.bound(vr, 1, min, None);
    }
    debug_assert_eq!(t.next_vr(), VR_WAVE_SURFACE_Z + 1);
    // A system structure (SSP) has no time events: the fault of the paper's case 2 is a parameter
    // of the plant, and the plant reports it to the controller through a connection.
    let vr = t.reals(
        "fault_time",
        Parameter,
        Fixed,
        [el(Some(0.0), Some("s"), "time from which the thrusters have the health fault_health (reached when t >= fault_time - 1e-9 max(1, |fault_time|))".into())],
    );
    debug_assert_eq!(vr, VR_FAULT_TIME);
    let vr = t.reals(
        "fault_health",
        Parameter,
        Fixed,
        (1..=N_THRUSTERS).map(|i| el(Some(1.0), None, format!("health of thruster {i} from fault_time on (1: no fault); the thruster delivers min(thruster_health[{i}], this)"))),
    );
    debug_assert_eq!(vr, VR_FAULT_HEALTH);
    t.bound(VR_FAULT_HEALTH, N_THRUSTERS, Some(0.0), Some(1.0));
    let vr = t.reals(
        "reported_health",
        Output,
        Discrete,
        (1..=N_THRUSTERS).map(|i| {
            el(None, None, format!("health of thruster {i} by the fault schedule now: 1 before fault_time, fault_health[{i}] from then (for a controller's thruster_health[{i}])"))
        }),
    );
    debug_assert_eq!(vr, VR_REPORTED_HEALTH);
    for (first, name, value, unit, words, min, max) in [
        (
            VR_THRUSTER_INERTIA,
            "thruster_inertia",
            th.inertia,
            "kg.m2",
            "Bessa's thruster (thruster_model = 2): J_msp, the motor, shaft and propeller's inertia in J dOmega/dt = (K_t/R_m) V - K_v1 Omega - K_v2 Omega |Omega|; > 0",
            Some(0.0),
            None,
        ),
        (VR_THRUSTER_K_V1, "thruster_k_v1", th.k_v1, "N.m.s/rad", "Bessa's thruster: K_v1, the motor's linear friction; >= 0 (thruster_k_v1 + thruster_k_v2 > 0)", Some(0.0), None),
        (VR_THRUSTER_K_V2, "thruster_k_v2", th.k_v2, "N.m.s2/rad2", "Bessa's thruster: K_v2, the propeller's quadratic drag; >= 0", Some(0.0), None),
        (
            VR_THRUSTER_DELTA_FORWARD,
            "thruster_delta_forward",
            th.delta_forward,
            "rad2/s2",
            "Bessa's thruster: delta_r, the dead zone's forward edge: thrust thruster_k_forward (Omega |Omega| - delta_r) above it; >= 0",
            Some(0.0),
            None,
        ),
        (
            VR_THRUSTER_DELTA_REVERSE,
            "thruster_delta_reverse",
            th.delta_reverse,
            "rad2/s2",
            "Bessa's thruster: delta_l, the dead zone's reverse edge: thrust thruster_k_reverse (Omega |Omega| - delta_l) below it, 0 between the edges; <= 0",
            None,
            Some(0.0),
        ),
    ] {
        let vr = t.reals(name, Parameter, Fixed, [el(Some(value), Some(unit), words.into())]);
        debug_assert_eq!(vr, first);
        t.bound(first, 1, min, max);
    }
    let ob = ObstacleParams::default();
    for i in 1..=N_OBSTACLE_SLOTS {
        let vr = t.push(Variable {
            name: format!("obstacle_shape[{i}]"),
            ..integer("", 0, 0.0, 2.0, &format!("obstacle {i}: 0 none; 1 a box; 2 a cylinder with a vertical axis (docs/ocean.md; convex hulls: scenario files)"))
        });
        debug_assert_eq!(vr, VR_OBSTACLE_SHAPE + i as u32 - 1);
    }
    const AXES: [&str; 3] = ["north", "east", "down"];
    let slots = || (0..3 * N_OBSTACLE_SLOTS).map(|k| (k / 3 + 1, k % 3));
    let vr = t.reals("obstacle_center", Parameter, Fixed, slots().map(|(i, a)| el(Some(ob.center[i - 1][a]), Some("m"), format!("centre of obstacle {i}, NED ({})", AXES[a]))));
    debug_assert_eq!(vr, VR_OBSTACLE_CENTER);
    const SIZE_WORDS: [&str; 3] = [
        "a box's half extent along x (north before yaw); a cylinder's radius",
        "a box's half extent along y; a cylinder's half height",
        "a box's half extent along z (down); unused for a cylinder",
    ];
    let vr = t.reals("obstacle_size", Parameter, Fixed, slots().map(|(i, a)| el(Some(ob.size[i - 1][a]), Some("m"), format!("obstacle {i}: {}; > 0 where used", SIZE_WORDS[a]))));
    debug_assert_eq!(vr, VR_OBSTACLE_SIZE);
    t.bound(VR_OBSTACLE_SIZE, 3 * N_OBSTACLE_SLOTS, Some(0.0), None);
    let vr = t.reals(
        "obstacle_yaw",
        Parameter,
        Fixed,
        (1..=N_OBSTACLE_SLOTS).map(|i| el(Some(ob.yaw[i - 1]), Some("rad"), format!("obstacle {i}: a box's turn about the NED z axis (from north towards east)"))),
    );
    debug_assert_eq!(vr, VR_OBSTACLE_YAW);
    let vr = t.reals("obstacle_friction", Parameter, Fixed, [el(Some(ob.friction), None, "Coulomb friction coefficient of the hull on every obstacle; >= 0".into())]);
    debug_assert_eq!(vr, VR_OBSTACLE_FRICTION);
    t.bound(VR_OBSTACLE_FRICTION, 1, Some(0.0), None);
    let vr = t.reals("obstacle_restitution", Parameter, Fixed, [el(Some(ob.restitution), None, "restitution of the hull on every obstacle, in [0, 1]".into())]);
    debug_assert_eq!(vr, VR_OBSTACLE_RESTITUTION);
    t.bound(VR_OBSTACLE_RESTITUTION, 1, Some(0.0), Some(1.0));
    for g in 0..plant_rapier::sensors::GROUPS.len() {
        // One description for all five: FMI 3.0 gives the array one.
        let vr = t.push(reading_counter(
            format!("sensor_count[{}]", g + 1),
            "readings each sensor group has delivered (1 position, 2 depth, 3 attitude, 4 velocity, 5 angular_rate), the one at t = 0 included, modulo 2^31: a new value means a new reading in eta_measured, nu_measured; with sensors_model = 0, 1 + the rapier sub-steps taken",
        ));
        debug_assert_eq!(vr, VR_SENSOR_COUNT + g as u32);
    }
    for (i, (name, unit, min, max, words)) in SENSOR_OPTIONS.into_iter().enumerate() {
        let vr = t.reals(name, Parameter, Fixed, [el(Some(sp.options[i]), unit, words.into())]);
        t.bound(vr, 1, min, max);
        debug_assert_eq!(vr, VR_ACCELEROMETER_SIGMA + i as u32);
    }
    let axes = ["x (forward)", "y (starboard)", "z (down)"];
    let vr = t.reals(
        "accelerometer",
        Output,
        Continuous,
        axes.map(|a| {
            el(None, Some("m/s2"), format!("measured specific force R^T (dv/dt - g), body frame {a}; with sensors_model = 0, the true one over the last rapier sub-step"))
        }),
    );
    debug_assert_eq!(vr, VR_ACCELEROMETER);
    let vr = t.push(reading_counter(
        "accelerometer_count".into(),
        "readings the accelerometers have delivered, the one at t = 0 included, modulo 2^31: a new value means a new reading in accelerometer; with sensors_model = 0, 1 + the rapier sub-steps taken",
    ));
    debug_assert_eq!(vr, VR_ACCELEROMETER_COUNT);
    t.into_vec()
}

/// The varying current's parameters as the FMU holds them (one array per process property, in
/// the order speed, direction, vertical direction).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentParams {
    pub model: i32,
    pub seed: i32,
    pub mean: [f64; 3],
    pub sigma: [f64; 3],
    pub time_constant: [f64; 3],
    pub min: [f64; 3],
    pub max: [f64; 3],
    pub depth_gradient: f64,
}

impl Default for CurrentParams {
    fn default() -> Self {
        let half_pi = std::f64::consts::FRAC_PI_2;
        Self {
            model: 0,
            seed: 0,
            mean: [0.0; 3],
            sigma: [0.0; 3],
            time_constant: [60.0; 3],
            min: [0.0, -4.0 * half_pi, -half_pi],
            max: [2.0, 4.0 * half_pi, half_pi],
            depth_gradient: 0.0,
        }
    }
}

impl CurrentParams {
    const NUMBERS: usize = 2 + 15 + 1;

    fn numbers(&self) -> Vec<f64> {
        let mut v = vec![f64::from(self.model), f64::from(self.seed)];
        for a in [self.mean, self.sigma, self.time_constant, self.min, self.max] {
            v.extend(a);
        }
        v.push(self.depth_gradient);
        v
    }

    fn from_numbers(n: &[f64]) -> Self {
        let a = |i: usize| [n[i], n[i + 1], n[i + 2]];
        Self {
            model: n[0] as i32,
            seed: n[1] as i32,
            mean: a(2),
            sigma: a(5),
            time_constant: a(8),
            min: a(11),
            max: a(14),
            depth_gradient: n[17],
        }
    }

    /// The process of `current_model = 1`, checked with the FMU's names; None for 0.
    fn process(&self) -> ModelResult<Option<CurrentProcessConfig>> {
        if self.model == 0 {
            return Ok(None);
        }
        const NAMES: [&str; 3] = ["speed", "direction", "vertical direction"];
        let mut g = [GaussMarkov::constant(0.0); 3];
        for i in 0..3 {
            let (mean, lo, hi) = (self.mean[i], self.min[i], self.max[i]);
            if !(lo <= mean && mean <= hi) {
                return Err(ModelError::error(format!("current_min[{0}] <= current_mean[{0}] <= current_max[{0}] must hold ({1}), got {lo}, {mean}, {hi}", i + 1, NAMES[i])));
            }
            g[i] = GaussMarkov { mean, sigma: self.sigma[i], time_constant: self.time_constant[i], min: lo, max: hi };
        }
        // The seed is an Integer of the FMU: its 32 bits, as the process's 64-bit seed.
        let config = CurrentProcessConfig {
            speed: g[0],
            direction: g[1],
            vertical_direction: g[2],
            depth_gradient: self.depth_gradient,
            seed: u64::from(self.seed as u32),
        };
        config.validate().map_err(plant_error)?;
        Ok(Some(config))
    }
}

/// The thrusters' dynamics as the FMU holds them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterParams {
    pub model: i32,
    pub alpha: f64,
    pub k_forward: f64,
    pub k_reverse: f64,
    pub dead_zone: f64,
    /// Bessa's (model 2): J_msp, K_v1, K_v2, δ_r, δ_l; k_forward, k_reverse are its k_r, k_l.
    pub inertia: f64,
    pub k_v1: f64,
    pub k_v2: f64,
    pub delta_forward: f64,
    pub delta_reverse: f64,
}

impl Default for ThrusterParams {
    /// Illustrative numbers (ODIN's rotors are not published): 100 N at Ω = 316 rad/s forward,
    /// half the thrust per Ω² in reverse, a 0.1 s time constant at 10 N. Bessa's: the same
    /// thrust coefficients behind a dead zone of |Ω| < 10 rad/s, and 0.12 s about 5 N.
    fn default() -> Self {
        Self {
            model: 0,
            alpha: 0.05,
            k_forward: 1e-3,
            k_reverse: 5e-4,
            dead_zone: 0.0,
            inertia: 0.01,
            k_v1: 0.01,
            k_v2: 5e-4,
            delta_forward: 100.0,
            delta_reverse: -100.0,
        }
    }
}

impl ThrusterParams {
    /// The numbers of the first serialized layout; Bessa's are in [`Extension`].
    const NUMBERS: usize = 5;
    const BESSA_NUMBERS: usize = 5;

    fn numbers(&self) -> [f64; 5] {
        [f64::from(self.model), self.alpha, self.k_forward, self.k_reverse, self.dead_zone]
    }

    fn bessa_numbers(&self) -> [f64; 5] {
        [self.inertia, self.k_v1, self.k_v2, self.delta_forward, self.delta_reverse]
    }

    /// Bessa's parameters from the defaults until [`Self::set_bessa_numbers`].
    fn from_numbers(n: &[f64]) -> Self {
        Self { model: n[0] as i32, alpha: n[1], k_forward: n[2], k_reverse: n[3], dead_zone: n[4], ..Self::default() }
    }

    fn set_bessa_numbers(&mut self, n: &[f64]) {
        [self.inertia, self.k_v1, self.k_v2, self.delta_forward, self.delta_reverse] = [n[0], n[1], n[2], n[3], n[4]];
    }

    /// The dynamics of `thruster_model`, Bessa's checked with the FMU's names.
    fn dynamics(&self) -> ModelResult<ThrusterDynamics> {
        Ok(match self.model {
            0 => ThrusterDynamics::Lag,
            1 => ThrusterDynamics::Yoerger(Yoerger { alpha: self.alpha, k_forward: self.k_forward, k_reverse: self.k_reverse, dead_zone: self.dead_zone }),
            _ => {
                for (vr, x) in [
                    (VR_THRUSTER_K_FORWARD, self.k_forward),
                    (VR_THRUSTER_K_REVERSE, self.k_reverse),
                    (VR_THRUSTER_INERTIA, self.inertia),
                    (VR_THRUSTER_K_V1, self.k_v1),
                    (VR_THRUSTER_K_V2, self.k_v2),
                    (VR_THRUSTER_DELTA_FORWARD, self.delta_forward),
                    (VR_THRUSTER_DELTA_REVERSE, self.delta_reverse),
                ] {
                    check_thruster_real(vr, x)?;
                }
                if self.k_v1 + self.k_v2 <= 0.0 {
                    return Err(ModelError::error(format!(
                        "thruster_k_v1 + thruster_k_v2 must be > 0 for Bessa's thruster (without drag its rotor never settles), got {} + {}",
                        self.k_v1, self.k_v2
                    )));
                }
                let b = Bessa {
                    inertia: self.inertia,
                    k_v1: self.k_v1,
                    k_v2: self.k_v2,
                    k_forward: self.k_forward,
                    k_reverse: self.k_reverse,
                    delta_forward: self.delta_forward,
                    delta_reverse: self.delta_reverse,
                };
                b.validate().map_err(plant_error)?;
                ThrusterDynamics::Bessa(b)
            }
        })
    }

    fn value_mut(&mut self, vr: u32) -> Option<&mut f64> {
        match vr {
            VR_THRUSTER_ALPHA => Some(&mut self.alpha),
            VR_THRUSTER_K_FORWARD => Some(&mut self.k_forward),
            VR_THRUSTER_K_REVERSE => Some(&mut self.k_reverse),
            VR_THRUSTER_DEAD_ZONE => Some(&mut self.dead_zone),
            VR_THRUSTER_INERTIA => Some(&mut self.inertia),
            VR_THRUSTER_K_V1 => Some(&mut self.k_v1),
            VR_THRUSTER_K_V2 => Some(&mut self.k_v2),
            VR_THRUSTER_DELTA_FORWARD => Some(&mut self.delta_forward),
            VR_THRUSTER_DELTA_REVERSE => Some(&mut self.delta_reverse),
            _ => None,
        }
    }
}

/// The checks of the thruster parameters when set (and again when Bessa's model is built from
/// a serialized state), naming the variable.
fn check_thruster_real(vr: u32, value: f64) -> ModelResult<()> {
    // Printed with at most 17 significant digits (5e-324, not its 324-digit decimal).
    let shown = plant_rapier::config::Num(value);
    let rule = match vr {
        VR_THRUSTER_ALPHA => Some(("thruster_alpha", value > 0.0, "> 0")),
        VR_THRUSTER_K_FORWARD => Some(("thruster_k_forward", value > 0.0, "> 0")),
        VR_THRUSTER_K_REVERSE => Some(("thruster_k_reverse", value > 0.0, "> 0")),
        VR_THRUSTER_DEAD_ZONE => Some(("thruster_dead_zone", value >= 0.0, ">= 0")),
        VR_THRUSTER_INERTIA => Some(("thruster_inertia", value > 0.0, "> 0")),
        VR_THRUSTER_K_V1 => Some(("thruster_k_v1", value >= 0.0, ">= 0")),
        VR_THRUSTER_K_V2 => Some(("thruster_k_v2", value >= 0.0, ">= 0")),
        VR_THRUSTER_DELTA_FORWARD => Some(("thruster_delta_forward", value >= 0.0, ">= 0")),
        VR_THRUSTER_DELTA_REVERSE => Some(("thruster_delta_reverse", value <= 0.0, "<= 0")),
        _ => None,
    };
    match rule {
        Some((name, false, expected)) => Err(ModelError::error(format!("{name} must be {expected}, got {shown}"))),
        _ => Ok(()),
    }
}

/// The obstacle slots as the FMU holds them (slot i: `obstacle_shape[i]` and its three centre,
/// three size entries and yaw), and the material they share.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleParams {
    pub shape: [i32; N_OBSTACLE_SLOTS],
    pub center: [[f64; 3]; N_OBSTACLE_SLOTS],
    pub size: [[f64; 3]; N_OBSTACLE_SLOTS],
    pub yaw: [f64; N_OBSTACLE_SLOTS],
    pub friction: f64,
    pub restitution: f64,
}

impl Default for ObstacleParams {
    /// No obstacle; a slot switched on without sizes is a 2 m cube (or a cylinder of radius 1 m,
    /// 2 m tall) at the origin, with the seabed's material.
    fn default() -> Self {
        Self {
            shape: [0; N_OBSTACLE_SLOTS],
            center: [[0.0; 3]; N_OBSTACLE_SLOTS],
            size: [[1.0; 3]; N_OBSTACLE_SLOTS],
            yaw: [0.0; N_OBSTACLE_SLOTS],
            friction: 0.5,
            restitution: 0.0,
        }
    }
}

impl ObstacleParams {
    const NUMBERS: usize = 2 + 8 * N_OBSTACLE_SLOTS;

    fn numbers(&self) -> Vec<f64> {
        let mut v = vec![self.friction, self.restitution];
        for i in 0..N_OBSTACLE_SLOTS {
            v.push(f64::from(self.shape[i]));
            v.extend(self.center[i]);
            v.extend(self.size[i]);
            v.push(self.yaw[i]);
        }
        v
    }

    fn from_numbers(n: &[f64]) -> Self {
        let mut o = Self { friction: n[0], restitution: n[1], ..Self::default() };
        for i in 0..N_OBSTACLE_SLOTS {
            let s = &n[2 + 8 * i..2 + 8 * (i + 1)];
            o.shape[i] = s[0] as i32;
            o.center[i] = [s[1], s[2], s[3]];
            o.size[i] = [s[4], s[5], s[6]];
            o.yaw[i] = s[7];
        }
        o
    }

    /// The obstacle of slot `i` (0-based), checked with the FMU's names; None for an empty slot.
    fn obstacle(&self, i: usize) -> ModelResult<Option<plant_rapier::config::Obstacle>> {
        use plant_rapier::config::{Obstacle, ObstacleShape};
        let slot = i + 1;
        let size = |a: usize| -> ModelResult<f64> {
            let x = self.size[i][a];
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(ModelError::error(format!("obstacle_size[{}] (obstacle {slot}, a {}) must be > 0, got {x}", 3 * i + a + 1, ["box", "cylinder"][(self.shape[i] - 1) as usize])))
            }
        };
        let shape = match self.shape[i] {
            0 => return Ok(None),
            1 => ObstacleShape::Cuboid { half_extents: Vec3::new(size(0)?, size(1)?, size(2)?), yaw: self.yaw[i] },
            2 => ObstacleShape::Cylinder { radius: size(0)?, half_height: size(1)? },
            other => return Err(ModelError::error(format!("obstacle_shape[{slot}] must be 0 (none), 1 (a box) or 2 (a vertical cylinder), got {other}"))),
        };
        if let Some(a) = (0..3).find(|&a| !self.center[i][a].is_finite()) {
            return Err(ModelError::error(format!("obstacle_center[{}] (obstacle {slot}) is not finite", 3 * i + a + 1)));
        }
        if !self.yaw[i].is_finite() {
            return Err(ModelError::error(format!("obstacle_yaw[{slot}] is not finite")));
        }
        Ok(Some(Obstacle { shape, center: Vec3::from(self.center[i]), friction: self.friction, restitution: self.restitution }))
    }

    /// Every obstacle of the slots, in slot order. Each is also checked alone against `config`
    /// (the start pose, the other parameters), so that PlantConfig's refusal names the slot.
    fn obstacles(&self, config: &PlantConfig) -> ModelResult<Vec<plant_rapier::config::Obstacle>> {
        let mut out = Vec::new();
        for i in 0..N_OBSTACLE_SLOTS {
            if let Some(o) = self.obstacle(i)? {
                let alone = PlantConfig { obstacles: vec![o.clone()], ..config.clone() };
                // Alone it is the plant's obstacles[0]: say which slot that is.
                if let Err(e) = alone.validate() {
                    let e = e.to_string().replacen("obstacles[0]", &format!("obstacle {} (obstacle_shape[{}])", i + 1, i + 1), 1);
                    return Err(ModelError::error(format!("OdinPlant: {e}")));
                }
                out.push(o);
            }
        }
        Ok(out)
    }

    fn value_mut(&mut self, vr: u32) -> Option<&mut f64> {
        if let Some(k) = index(vr, VR_OBSTACLE_CENTER, 3 * N_OBSTACLE_SLOTS) {
            return Some(&mut self.center[k / 3][k % 3]);
        }
        if let Some(k) = index(vr, VR_OBSTACLE_SIZE, 3 * N_OBSTACLE_SLOTS) {
            return Some(&mut self.size[k / 3][k % 3]);
        }
        if let Some(i) = index(vr, VR_OBSTACLE_YAW, N_OBSTACLE_SLOTS) {
            return Some(&mut self.yaw[i]);
        }
        match vr {
            VR_OBSTACLE_FRICTION => Some(&mut self.friction),
            VR_OBSTACLE_RESTITUTION => Some(&mut self.restitution),
            _ => None,
        }
    }
}

/// What the serialized state holds after the plant's snapshot: the parameters added after its
/// first layout (Bessa's thruster, the obstacles). A state without it (serialized by an FMU of
/// that first layout) ends at the snapshot and gets their defaults: nothing it held changes.
struct Extension;

impl Extension {
    /// Its first number, the extension's layout.
    const VERSION: f64 = 1.0;
    const NUMBERS: usize = 1 + ThrusterParams::BESSA_NUMBERS + ObstacleParams::NUMBERS;
}

/// The seabed as the FMU holds it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeabedParams {
    pub model: i32,
    pub depth: f64,
    pub friction: f64,
    pub restitution: f64,
}

impl Default for SeabedParams {
    fn default() -> Self {
        Self { model: 0, depth: 10.0, friction: 0.5, restitution: 0.0 }
    }
}

impl SeabedParams {
    const NUMBERS: usize = 4;

    fn numbers(&self) -> [f64; 4] {
        [f64::from(self.model), self.depth, self.friction, self.restitution]
    }

    fn from_numbers(n: &[f64]) -> Self {
        Self { model: n[0] as i32, depth: n[1], friction: n[2], restitution: n[3] }
    }

    fn seabed(&self) -> Option<plant_rapier::config::Seabed> {
        (self.model == 1).then_some(plant_rapier::config::Seabed { depth: self.depth, friction: self.friction, restitution: self.restitution, heights: None })
    }

    fn value_mut(&mut self, vr: u32) -> Option<&mut f64> {
        match vr {
            VR_SEABED_DEPTH => Some(&mut self.depth),
            VR_SEABED_FRICTION => Some(&mut self.friction),
            VR_SEABED_RESTITUTION => Some(&mut self.restitution),
            _ => None,
        }
    }
}

/// The sensors as the FMU holds them (per group: position, depth, attitude, velocity, rate).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorParams {
    pub model: i32,
    pub seed: i32,
    pub sigma: [f64; 5],
    pub bias_walk: [f64; 5],
    pub rate: [f64; 5],
    /// In the order of [`SENSOR_OPTIONS`]: the accelerometers' sigma, bias walk and rate, the
    /// USBL's latency, outlier probability and outlier sigma, the DVL's noise per speed.
    pub options: [f64; 7],
}

impl Default for SensorParams {
    fn default() -> Self {
        let d = plant_rapier::sensors::SensorsConfig::default();
        let a = d.accelerometer;
        Self {
            model: 0,
            seed: 0,
            sigma: d.groups.map(|g| g.sigma),
            bias_walk: d.groups.map(|g| g.bias_walk),
            rate: d.groups.map(|g| g.rate),
            options: [a.sigma, a.bias_walk, a.rate, d.position_latency, d.position_outlier_probability, d.position_outlier_sigma, d.velocity_noise_per_speed],
        }
    }
}

impl SensorParams {
    const NUMBERS: usize = 2 + 15 + 7;

    fn numbers(&self) -> Vec<f64> {
        let mut v = vec![f64::from(self.model), f64::from(self.seed)];
        v.extend(self.sigma);
        v.extend(self.bias_walk);
        v.extend(self.rate);
        v.extend(self.options);
        v
    }

    fn from_numbers(n: &[f64]) -> Self {
        let a = |i: usize| -> [f64; 5] { std::array::from_fn(|k| n[i + k]) };
        Self {
            model: n[0] as i32,
            seed: n[1] as i32,
            sigma: a(2),
            bias_walk: a(7),
            rate: a(12),
            options: std::array::from_fn(|k| n[17 + k]),
        }
    }

    fn sensor(&self, g: usize) -> plant_rapier::sensors::Sensor {
        plant_rapier::sensors::Sensor { sigma: self.sigma[g], bias_walk: self.bias_walk[g], rate: self.rate[g] }
    }

    /// The plant's sensors from these parameters, whatever `model`.
    fn config(&self) -> plant_rapier::sensors::SensorsConfig {
        let o = &self.options;
        plant_rapier::sensors::SensorsConfig {
            groups: std::array::from_fn(|g| self.sensor(g)),
            seed: u64::from(self.seed as u32),
            accelerometer: plant_rapier::sensors::Sensor { sigma: o[0], bias_walk: o[1], rate: o[2] },
            position_latency: o[3],
            position_outlier_probability: o[4],
            position_outlier_sigma: o[5],
            velocity_noise_per_speed: o[6],
        }
    }

    fn sensors(&self) -> Option<plant_rapier::sensors::SensorsConfig> {
        (self.model == 1).then(|| self.config())
    }

    /// Whether `value` may be set at `vr` (a sensor Real or not): the group with it in its place
    /// goes through the plant's own check ([`plant_rapier::sensors::Sensor::validate`]), which
    /// names the group, the value and the range, behind the FMU variable's name.
    fn check(&self, vr: u32, value: f64) -> ModelResult<()> {
        // Printed with at most 17 significant digits (5e-324, not its 324-digit decimal).
        let shown = plant_rapier::config::Num(value);
        let mut p = *self;
        let Some(x) = p.value_mut(vr) else { return Ok(()) };
        *x = value;
        for (first, name) in [(VR_SENSOR_SIGMA, "sensor_sigma"), (VR_SENSOR_BIAS_WALK, "sensor_bias_walk"), (VR_SENSOR_RATE, "sensor_rate")] {
            if let Some(g) = index(vr, first, 5) {
                let group = plant_rapier::sensors::GROUPS[g].0;
                return p.sensor(g).validate(group).map_err(|e| ModelError::error(format!("{name}[{}] = {shown} refused: {e}", g + 1)));
            }
        }
        // An option goes through the whole configuration's check (the latency's range is the
        // position sensor's period); the accelerometers' numbers through their group's.
        let Some(i) = index(vr, VR_ACCELEROMETER_SIGMA, SENSOR_OPTIONS.len()) else { return Ok(()) };
        let config = p.config();
        let checked = if i < 3 { config.accelerometer.validate(plant_rapier::sensors::ACCELEROMETER) } else { config.validate() };
        checked.map_err(|e| ModelError::error(format!("{} = {shown} refused: {e}", SENSOR_OPTIONS[i].0)))
    }

    fn value_mut(&mut self, vr: u32) -> Option<&mut f64> {
        for (first, a) in [(VR_SENSOR_SIGMA, &mut self.sigma), (VR_SENSOR_BIAS_WALK, &mut self.bias_walk), (VR_SENSOR_RATE, &mut self.rate)] {
            if let Some(i) = index(vr, first, 5) {
                return Some(&mut a[i]);
            }
        }
        index(vr, VR_ACCELEROMETER_SIGMA, SENSOR_OPTIONS.len()).map(|i| &mut self.options[i])
    }
}

/// The waves as the FMU holds them: model, seed, components, then [Hs, Tp, γ, β, spreading,
/// surface z].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveParams {
    pub model: i32,
    pub seed: i32,
    pub components: i32,
    pub reals: [f64; 6],
}

impl Default for WaveParams {
    /// A moderate sea (Hs 0.5 m, Tp 5 s, γ 3.3) towards north, long-crested, 100 components, the
    /// mean surface 2.4 m above the NED origin (the paper's path at z = −1.2 m is then 1.2 m deep).
    fn default() -> Self {
        Self { model: 0, seed: 0, components: 100, reals: [0.5, 5.0, 3.3, 0.0, 0.0, -2.4] }
    }
}

impl WaveParams {
    const NUMBERS: usize = 3 + 6;

    fn numbers(&self) -> Vec<f64> {
        let mut v = vec![f64::from(self.model), f64::from(self.seed), f64::from(self.components)];
        v.extend(self.reals);
        v
    }

    fn from_numbers(n: &[f64]) -> Self {
        Self { model: n[0] as i32, seed: n[1] as i32, components: n[2] as i32, reals: std::array::from_fn(|i| n[3 + i]) }
    }

    fn waves(&self) -> Option<plant_rapier::waves::WaveConfig> {
        (self.model == 1).then(|| plant_rapier::waves::WaveConfig {
            significant_height: self.reals[0],
            peak_period: self.reals[1],
            gamma: self.reals[2],
            direction: self.reals[3],
            spreading: self.reals[4],
            components: self.components.max(0) as usize,
            surface_z: self.reals[5],
            seed: u64::from(self.seed as u32),
        })
    }

    fn value_mut(&mut self, vr: u32) -> Option<&mut f64> {
        index(vr, VR_WAVE_HEIGHT, 6).map(|i| &mut self.reals[i])
    }
}

/// The fault the plant schedules itself: from `time` on, thruster i delivers at most `health[i]`.
/// Off by default (every health 1), so that the plant is the one without it bit for bit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultParams {
    pub time: f64,
    pub health: Thrust,
}

impl Default for FaultParams {
    fn default() -> Self {
        Self { time: 0.0, health: Thrust::repeat(1.0) }
    }
}

impl FaultParams {
    const NUMBERS: usize = 1 + N_THRUSTERS;
    /// Relative slack of the fault time: an importer's clock a rounding error short of it (libcosim
    /// keeps integer nanoseconds, fmpy adds h up) still reaches it on the step that starts there.
    pub const TIME_SLACK: f64 = 1e-9;

    pub fn active(&self, t: f64) -> bool {
        t >= self.time - Self::TIME_SLACK * self.time.abs().max(1.0)
    }

    /// The health the schedule gives every thruster at `t`.
    pub fn reported(&self, t: f64) -> Thrust {
        if self.active(t) {
            self.health
        } else {
            Thrust::repeat(1.0)
        }
    }

    fn numbers(&self) -> Vec<f64> {
        let mut v = vec![self.time];
        v.extend(self.health.iter());
        v
    }

    fn from_numbers(n: &[f64]) -> Self {
        Self { time: n[0], health: Thrust::from_column_slice(&n[1..1 + N_THRUSTERS]) }
    }
}

/// The plant FMU's model: parameters and inputs as set, and the plant once initialized.
#[derive(Clone, Debug)]
pub struct PlantModel {
    config: PlantConfig,
    command: Thrust,
    health: Thrust,
    current: Vec3,
    current_params: CurrentParams,
    thruster_params: ThrusterParams,
    seabed_params: SeabedParams,
    sensor_params: SensorParams,
    wave_params: WaveParams,
    fault: FaultParams,
    obstacle_params: ObstacleParams,
    /// The FMU's time: the start time from exit_initialization on (0 before), then t + h of the
    /// last step; the fault schedule is read at it.
    time: f64,
    /// Built by `exit_initialization` from the parameters.
    plant: Option<RapierPlant>,
}

fn index(vr: u32, first: u32, n: usize) -> Option<usize> {
    (vr >= first && vr < first + n as u32).then(|| (vr - first) as usize)
}

impl PlantModel {
    /// What the sensors report: the built plant's held readings, and before it is built
    /// (initialization mode) the readings the sensors take at the start, from the parameters set so
    /// far. A master that reads eta_measured in initialization mode (libcosim does, and so hands the
    /// controller its first input) then sees what the plant reports at t = 0, not the true state.
    fn measured(&self) -> (Vec6, Vec6) {
        match &self.plant {
            Some(p) => p.measured(),
            None => self.first_readings().map_or((self.config.eta0, self.config.nu0), |s| s.measured()),
        }
    }

    /// `accelerometer[1..3]`: as [`Self::measured`], the built plant's held reading, and before
    /// it is built the first (t = 0, of the unaccelerated vehicle at eta_start).
    fn accelerometer(&self) -> Vec3 {
        match &self.plant {
            Some(p) => p.measured_specific_force(),
            None => self.first_readings().map_or_else(|| self.unaccelerated().into(), |s| s.accelerometer().into()),
        }
    }

    fn unaccelerated(&self) -> [f64; 3] {
        plant_rapier::sensors::unaccelerated_specific_force(&self.config.eta0, self.config.params.gravity)
    }

    /// The sensors as the plant would start them from the parameters set so far: None with ideal
    /// sensors, and with parameters that the plant would refuse (the outputs are then the truth;
    /// leaving initialization mode reports them).
    fn first_readings(&self) -> Option<plant_rapier::sensors::Sensors> {
        let truth = plant_rapier::sensors::truth(&self.config.eta0, &self.config.nu0);
        self.sensor_params.sensors().and_then(|c| plant_rapier::sensors::Sensors::new(c, &truth, &self.unaccelerated()).ok())
    }

    /// `sensor_count[g + 1]`: the built plant's count of group g, modulo 2^31 (an FMI Integer
    /// has 32 bits; 2^31 readings are 2.5 days at the fastest rate, 10 kHz), and 1 before the
    /// plant is built (the readings at t = 0 are the only ones then).
    fn sensor_count(&self, g: usize) -> i32 {
        let c = self.plant.as_ref().map_or(1, |p| p.sensor_counts()[g]);
        (c % (1 << 31)) as i32
    }

    /// `accelerometer_count`, as [`Self::sensor_count`].
    fn accelerometer_count(&self) -> i32 {
        let c = self.plant.as_ref().map_or(1, RapierPlant::accelerometer_count);
        (c % (1 << 31)) as i32
    }

    pub fn plant(&self) -> Option<&RapierPlant> {
        self.plant.as_ref()
    }

    fn current_real_mut(&mut self, vr: u32) -> Option<&mut f64> {
        let g = &mut self.current_params;
        for (first, a) in [
            (VR_CURRENT_MEAN, &mut g.mean),
            (VR_CURRENT_SIGMA, &mut g.sigma),
            (VR_CURRENT_TIME_CONSTANT, &mut g.time_constant),
            (VR_CURRENT_MIN, &mut g.min),
            (VR_CURRENT_MAX, &mut g.max),
        ] {
            if let Some(i) = index(vr, first, 3) {
                return Some(&mut a[i]);
            }
        }
        (vr == VR_CURRENT_DEPTH_GRADIENT).then_some(&mut g.depth_gradient)
    }

    fn current_real(&self, vr: u32) -> Option<&f64> {
        let g = &self.current_params;
        for (first, a) in
            [(VR_CURRENT_MEAN, &g.mean), (VR_CURRENT_SIGMA, &g.sigma), (VR_CURRENT_TIME_CONSTANT, &g.time_constant), (VR_CURRENT_MIN, &g.min), (VR_CURRENT_MAX, &g.max)]
        {
            if let Some(i) = index(vr, first, 3) {
                return Some(&a[i]);
            }
        }
        (vr == VR_CURRENT_DEPTH_GRADIENT).then_some(&g.depth_gradient)
    }

    /// What the thrusters deliver at `t`: the input health, or less where the scheduled fault says so.
    fn effective_health(&self, t: f64) -> Thrust {
        self.health.zip_map(&self.fault.reported(t), f64::min)
    }

    fn eta(&self) -> Vec6 {
        self.plant.as_ref().map_or(self.config.eta0, |p| p.eta())
    }

    fn nu(&self) -> Vec6 {
        self.plant.as_ref().map_or(self.config.nu0, |p| p.nu())
    }
}

fn plant_error(e: plant_rapier::PlantError) -> ModelError {
    ModelError::error(format!("OdinPlant: {e}"))
}

impl PlantModel {
    /// The checks of the Reals whose bound the plant states (so that it is stated once): the
    /// current's speed (the input with this element set), the varying current's mean speed and
    /// σ, the sea's height and period. Refused when set, naming the variable, with the plant's
    /// reason and bound.
    fn check_bounded_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        // Printed with at most 17 significant digits (5e-324, not its 324-digit decimal).
        let shown = plant_rapier::config::Num(value);
        let refuse = |name: String| move |e: plant_rapier::PlantError| ModelError::error(format!("{name} = {shown} refused: {e}"));
        if let Some(i) = index(vr, VR_CURRENT, 3) {
            let mut current = self.current;
            current[i] = value;
            check_current_speed("|current| (the current's speed)", current.norm()).map_err(refuse(format!("current[{}]", i + 1)))?;
        }
        if vr == VR_CURRENT_MEAN {
            check_current_speed("current speed mean", value).map_err(refuse("current_mean[1]".into()))?;
        }
        if vr == VR_CURRENT_SIGMA {
            check_current_speed("current speed sigma", value).map_err(refuse("current_sigma[1]".into()))?;
        }
        if vr == VR_WAVE_HEIGHT {
            WaveConfig::check_significant_height(value).map_err(refuse("wave_height".into()))?;
        }
        if vr == VR_WAVE_HEIGHT + 1 {
            WaveConfig::check_peak_period(value).map_err(refuse("wave_period".into()))?;
        }
        Ok(())
    }
}

impl Model for PlantModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        static VARS: OnceLock<Vec<Variable>> = OnceLock::new();
        VARS.get_or_init(variables)
    }

    fn fmi3_time_value_reference() -> Option<u32> {
        Some(VR_FMI3_TIME)
    }

    fn new() -> Self {
        Self {
            config: PlantConfig::default(),
            command: Thrust::zeros(),
            health: Thrust::repeat(1.0),
            current: Vec3::zeros(),
            current_params: CurrentParams::default(),
            thruster_params: ThrusterParams::default(),
            seabed_params: SeabedParams::default(),
            sensor_params: SensorParams::default(),
            wave_params: WaveParams::default(),
            fault: FaultParams::default(),
            obstacle_params: ObstacleParams::default(),
            time: 0.0,
            plant: None,
        }
    }

    fn get_real(&mut self, vr: u32) -> ModelResult<f64> {
        let c = &self.config;
        if let Some(i) = index(vr, VR_F_TH, N_THRUSTERS) {
            Ok(self.command[i])
        } else if let Some(i) = index(vr, VR_HEALTH, N_THRUSTERS) {
            Ok(self.health[i])
        } else if let Some(i) = index(vr, VR_CURRENT, 3) {
            Ok(self.current[i])
        } else if let Some(i) = index(vr, VR_ETA, 6) {
            Ok(self.eta()[i])
        } else if let Some(i) = index(vr, VR_NU, 6) {
            Ok(self.nu()[i])
        } else if let Some(i) = index(vr, VR_ETA_START, 6) {
            Ok(c.eta0[i])
        } else if let Some(i) = index(vr, VR_NU_START, 6) {
            Ok(c.nu0[i])
        } else if vr == VR_F_MAX {
            Ok(c.f_max)
        } else if vr == VR_TIME_CONSTANT {
            Ok(c.time_constant)
        } else if let Some(x) = self.current_real(vr) {
            Ok(*x)
        } else if let Some(x) = self.thruster_params.clone().value_mut(vr) {
            Ok(*x)
        } else if let Some(x) = self.seabed_params.clone().value_mut(vr) {
            Ok(*x)
        } else if let Some(i) = index(vr, VR_CONTACT_FORCE, 3) {
            Ok(self.plant.as_ref().map_or(0.0, |p| p.contact().1[i]))
        } else if let Some(x) = self.sensor_params.clone().value_mut(vr) {
            Ok(*x)
        } else if let Some(x) = self.wave_params.clone().value_mut(vr) {
            Ok(*x)
        } else if let Some(i) = index(vr, VR_ETA_MEASURED, 6) {
            Ok(self.measured().0[i])
        } else if let Some(i) = index(vr, VR_NU_MEASURED, 6) {
            Ok(self.measured().1[i])
        } else if vr == VR_FAULT_TIME {
            Ok(self.fault.time)
        } else if let Some(i) = index(vr, VR_FAULT_HEALTH, N_THRUSTERS) {
            Ok(self.fault.health[i])
        } else if let Some(i) = index(vr, VR_REPORTED_HEALTH, N_THRUSTERS) {
            Ok(self.fault.reported(self.time)[i])
        } else if let Some(x) = self.obstacle_params.clone().value_mut(vr) {
            Ok(*x)
        } else if let Some(i) = index(vr, VR_ACCELEROMETER, 3) {
            Ok(self.accelerometer()[i])
        } else {
            Err(ModelError::error(format!("no Real variable with value reference {vr}")))
        }
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()> {
        if let Some(i) = index(vr, VR_F_TH, N_THRUSTERS) {
            self.command[i] = value;
            if let Some(p) = &mut self.plant {
                p.try_set_thrust_command(&self.command).map_err(plant_error)?;
            }
        } else if let Some(i) = index(vr, VR_HEALTH, N_THRUSTERS) {
            if !(0.0..=1.0).contains(&value) {
                return Err(ModelError::error(format!("thruster_health[{}] = {} is outside [0, 1]", i + 1, plant_rapier::config::Num(value))));
            }
            self.health[i] = value;
            if let Some(p) = &mut self.plant {
                p.try_set_health(&self.health).map_err(plant_error)?;
            }
        } else if let Some(i) = index(vr, VR_CURRENT, 3) {
            self.current[i] = value;
            if let Some(p) = &mut self.plant {
                p.try_set_current(&self.current).map_err(plant_error)?;
            }
        } else if let Some(i) = index(vr, VR_ETA_START, 6) {
            self.config.eta0[i] = value;
        } else if let Some(i) = index(vr, VR_NU_START, 6) {
            self.config.nu0[i] = value;
        } else if vr == VR_F_MAX {
            self.config.f_max = value;
        } else if vr == VR_TIME_CONSTANT {
            self.config.time_constant = value;
        } else if let Some(x) = self.current_real_mut(vr) {
            *x = value;
        } else if let Some(x) = self.thruster_params.value_mut(vr) {
            *x = value;
        } else if let Some(x) = self.seabed_params.value_mut(vr) {
            *x = value;
        } else if let Some(x) = self.sensor_params.value_mut(vr) {
            *x = value;
        } else if let Some(x) = self.wave_params.value_mut(vr) {
            *x = value;
        } else if vr == VR_FAULT_TIME {
            self.fault.time = value;
        } else if let Some(i) = index(vr, VR_FAULT_HEALTH, N_THRUSTERS) {
            self.check_real(vr, value)?;
            self.fault.health[i] = value;
        } else if let Some(x) = self.obstacle_params.value_mut(vr) {
            *x = value;
        } else {
            return Err(ModelError::error(format!("Real value reference {vr} cannot be set")));
        }
        Ok(())
    }

    fn exit_initialization(&mut self, start_time: f64) -> ModelResult<()> {
        let mut config = PlantConfig {
            current_ned: self.current,
            current_process: self.current_params.process()?,
            thruster_dynamics: self.thruster_params.dynamics()?,
            seabed: self.seabed_params.seabed(),
            sensors: self.sensor_params.sensors(),
            waves: self.wave_params.waves(),
            ..self.config.clone()
        };
        config.obstacles = self.obstacle_params.obstacles(&config)?;
        let mut plant = RapierPlant::new(config).map_err(plant_error)?;
        plant.try_set_thrust_command(&self.command).map_err(plant_error)?;
        plant.try_set_health(&self.effective_health(start_time)).map_err(plant_error)?;
        self.plant = Some(plant);
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        // The scheduled fault acts from the step that starts at fault_time, as a master's health
        // input set at that step would (sim's health_at).
        let health = self.effective_health(t);
        match &mut self.plant {
            Some(p) => {
                p.try_set_health(&health).map_err(plant_error)?;
                p.try_step(h).map_err(plant_error)?;
            }
            None => return Err(ModelError::error("OdinPlant: do_step before initialization")),
        }
        self.time = t + h;
        Ok(())
    }

    /// The longest step the plant takes in one call: MAX_SUBSTEPS_PER_CALL sub-steps.
    fn max_step_size(&self) -> f64 {
        self.config.max_substep * MAX_SUBSTEPS_PER_CALL
    }

    fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        // Printed with at most 17 significant digits (5e-324, not its 324-digit decimal).
        let shown = plant_rapier::config::Num(value);
        if let Some(i) = index(vr, VR_HEALTH, N_THRUSTERS) {
            if !(0.0..=1.0).contains(&value) {
                return Err(ModelError::error(format!("thruster_health[{}] = {shown} is outside [0, 1]", i + 1)));
            }
        }
        if let Some(i) = index(vr, VR_FAULT_HEALTH, N_THRUSTERS) {
            if !(0.0..=1.0).contains(&value) {
                return Err(ModelError::error(format!("fault_health[{}] = {shown} is outside [0, 1]", i + 1)));
            }
        }
        if let Some(i) = index(vr, VR_CURRENT_SIGMA, 3) {
            if value < 0.0 {
                return Err(ModelError::error(format!("current_sigma[{}] must be >= 0, got {shown}", i + 1)));
            }
        }
        if let Some(i) = index(vr, VR_CURRENT_TIME_CONSTANT, 3) {
            if value <= 0.0 {
                return Err(ModelError::error(format!("current_time_constant[{}] must be > 0, got {shown}", i + 1)));
            }
        }
        let positive = [(VR_THRUSTER_ALPHA, "thruster_alpha"), (VR_THRUSTER_K_FORWARD, "thruster_k_forward"), (VR_THRUSTER_K_REVERSE, "thruster_k_reverse")];
        if let Some((_, name)) = positive.iter().find(|(v, _)| *v == vr) {
            if value <= 0.0 {
                return Err(ModelError::error(format!("{name} must be > 0, got {shown}")));
            }
        }
        self.sensor_params.check(vr, value)?;
        self.check_bounded_real(vr, value)?;
        if vr == VR_WAVE_HEIGHT + 2 && value < 1.0 {
            return Err(ModelError::error(format!("wave_gamma must be >= 1, got {shown}")));
        }
        if vr == VR_WAVE_HEIGHT + 4 && value < 0.0 {
            return Err(ModelError::error(format!("wave_spreading must be >= 0, got {shown}")));
        }
        if vr == VR_SEABED_FRICTION && value < 0.0 {
            return Err(ModelError::error(format!("seabed_friction must be >= 0, got {shown}")));
        }
        if vr == VR_SEABED_RESTITUTION && !(0.0..=1.0).contains(&value) {
            return Err(ModelError::error(format!("seabed_restitution must be in [0, 1], got {shown}")));
        }
        if vr == VR_THRUSTER_DEAD_ZONE && value < 0.0 {
            return Err(ModelError::error(format!("thruster_dead_zone must be >= 0, got {shown}")));
        }
        if vr == VR_CURRENT_MIN && value < 0.0 {
            return Err(ModelError::error(format!("current_min[1] (the speed's) must be >= 0, got {shown}")));
        }
        check_thruster_real(vr, value)?;
        if let Some(k) = index(vr, VR_OBSTACLE_SIZE, 3 * N_OBSTACLE_SLOTS) {
            if value < 0.0 {
                return Err(ModelError::error(format!("obstacle_size[{}] must be >= 0 (> 0 where the shape uses it), got {shown}", k + 1)));
            }
        }
        if vr == VR_OBSTACLE_FRICTION && value < 0.0 {
            return Err(ModelError::error(format!("obstacle_friction must be >= 0, got {shown}")));
        }
        if vr == VR_OBSTACLE_RESTITUTION && !(0.0..=1.0).contains(&value) {
            return Err(ModelError::error(format!("obstacle_restitution must be in [0, 1], got {shown}")));
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        match vr {
            VR_CURRENT_MODEL => Ok(self.current_params.model),
            VR_THRUSTER_MODEL => Ok(self.thruster_params.model),
            VR_SEABED_MODEL => Ok(self.seabed_params.model),
            VR_SENSORS_MODEL => Ok(self.sensor_params.model),
            VR_SENSORS_SEED => Ok(self.sensor_params.seed),
            VR_WAVE_MODEL => Ok(self.wave_params.model),
            VR_WAVE_SEED => Ok(self.wave_params.seed),
            VR_WAVE_COMPONENTS => Ok(self.wave_params.components),
            VR_CURRENT_SEED => Ok(self.current_params.seed),
            VR_ACCELEROMETER_COUNT => Ok(self.accelerometer_count()),
            _ => match (index(vr, VR_OBSTACLE_SHAPE, N_OBSTACLE_SLOTS), index(vr, VR_SENSOR_COUNT, 5)) {
                (Some(i), _) => Ok(self.obstacle_params.shape[i]),
                (_, Some(g)) => Ok(self.sensor_count(g)),
                _ => Err(ModelError::error(format!("no Integer variable with value reference {vr}"))),
            },
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult<()> {
        match vr {
            VR_CURRENT_MODEL if (0..=1).contains(&value) => self.current_params.model = value,
            VR_CURRENT_MODEL => return Err(ModelError::error(format!("current_model must be 0 (constant) or 1 (Gauss-Markov), got {value}"))),
            VR_CURRENT_SEED => self.current_params.seed = value,
            VR_THRUSTER_MODEL if (0..=2).contains(&value) => self.thruster_params.model = value,
            VR_THRUSTER_MODEL => return Err(ModelError::error(format!("thruster_model must be 0 (lag), 1 (Yoerger's rotor) or 2 (Bessa's thruster), got {value}"))),
            VR_SEABED_MODEL if (0..=1).contains(&value) => self.seabed_params.model = value,
            VR_SEABED_MODEL => return Err(ModelError::error(format!("seabed_model must be 0 (open water) or 1 (a flat seabed), got {value}"))),
            VR_SENSORS_MODEL if (0..=1).contains(&value) => self.sensor_params.model = value,
            VR_SENSORS_MODEL => return Err(ModelError::error(format!("sensors_model must be 0 (ideal) or 1 (noisy), got {value}"))),
            VR_SENSORS_SEED => self.sensor_params.seed = value,
            VR_WAVE_MODEL if (0..=1).contains(&value) => self.wave_params.model = value,
            VR_WAVE_MODEL => return Err(ModelError::error(format!("wave_model must be 0 (flat) or 1 (JONSWAP), got {value}"))),
            VR_WAVE_SEED => self.wave_params.seed = value,
            VR_WAVE_COMPONENTS if (1..=1000).contains(&value) => self.wave_params.components = value,
            VR_WAVE_COMPONENTS => return Err(ModelError::error(format!("wave_components must be in 1..=1000, got {value}"))),
            _ => match index(vr, VR_OBSTACLE_SHAPE, N_OBSTACLE_SLOTS) {
                Some(i) if (0..=2).contains(&value) => self.obstacle_params.shape[i] = value,
                Some(i) => return Err(ModelError::error(format!("obstacle_shape[{}] must be 0 (none), 1 (a box) or 2 (a vertical cylinder), got {value}", i + 1))),
                None => return Err(ModelError::error(format!("Integer value reference {vr} cannot be set"))),
            },
        }
        Ok(())
    }

    fn check_integer(&self, vr: u32, value: i32) -> ModelResult<()> {
        self.clone().set_integer(vr, value)
    }

    fn get_boolean(&mut self, vr: u32) -> ModelResult<bool> {
        match vr {
            VR_CONTACT => Ok(self.plant.as_ref().is_some_and(|p| p.contact().0)),
            _ => Err(ModelError::error(format!("no Boolean variable with value reference {vr}"))),
        }
    }

    fn serialize(&self) -> ModelResult<Vec<u8>> {
        let mut numbers = config_numbers(&self.config);
        numbers.extend(self.command.iter());
        numbers.extend(self.health.iter());
        numbers.extend(self.current.iter());
        numbers.extend(self.current_params.numbers());
        numbers.extend(self.thruster_params.numbers());
        numbers.extend(self.seabed_params.numbers());
        numbers.extend(self.sensor_params.numbers());
        numbers.extend(self.wave_params.numbers());
        numbers.extend(self.fault.numbers());
        numbers.push(self.time);
        match &self.plant {
            Some(p) => {
                numbers.push(1.0);
                numbers.extend(p.snapshot());
            }
            None => numbers.push(0.0),
        }
        numbers.push(Extension::VERSION);
        numbers.extend(self.thruster_params.bessa_numbers());
        numbers.extend(self.obstacle_params.numbers());
        Ok(numbers.iter().flat_map(|x| x.to_le_bytes()).collect())
    }

    fn deserialize(bytes: &[u8]) -> ModelResult<Self> {
        let bad = || ModelError::error("OdinPlant: serialized state has the wrong length");
        #[allow(clippy::manual_is_multiple_of)] // is_multiple_of is newer than rust-version 1.80
        if bytes.len() % 8 != 0 {
            return Err(bad());
        }
        let n: Vec<f64> = bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        let head = CONFIG_NUMBERS
            + 2 * N_THRUSTERS
            + 3
            + CurrentParams::NUMBERS
            + ThrusterParams::NUMBERS
            + SeabedParams::NUMBERS
            + SensorParams::NUMBERS
            + WaveParams::NUMBERS
            + FaultParams::NUMBERS
            + 1
            + 1;
        if n.len() < head {
            return Err(bad());
        }
        let config = config_from_numbers(&n[..CONFIG_NUMBERS]);
        let mut k = CONFIG_NUMBERS;
        let command = Thrust::from_column_slice(&n[k..k + N_THRUSTERS]);
        k += N_THRUSTERS;
        let health = Thrust::from_column_slice(&n[k..k + N_THRUSTERS]);
        k += N_THRUSTERS;
        let current = Vec3::new(n[k], n[k + 1], n[k + 2]);
        k += 3;
        let current_params = CurrentParams::from_numbers(&n[k..k + CurrentParams::NUMBERS]);
        if current_params.numbers() != n[k..k + CurrentParams::NUMBERS] {
            return Err(ModelError::error("OdinPlant: serialized state refused: current_model or current_seed is not an integer, or a current parameter is NaN"));
        }
        k += CurrentParams::NUMBERS;
        let mut thruster_params = ThrusterParams::from_numbers(&n[k..k + ThrusterParams::NUMBERS]);
        if thruster_params.numbers()[..] != n[k..k + ThrusterParams::NUMBERS] || !(0..=2).contains(&thruster_params.model) {
            return Err(ModelError::error("OdinPlant: serialized state refused: thruster_model is not 0, 1 or 2, or a thruster parameter is NaN"));
        }
        k += ThrusterParams::NUMBERS;
        let seabed_params = SeabedParams::from_numbers(&n[k..k + SeabedParams::NUMBERS]);
        if seabed_params.numbers()[..] != n[k..k + SeabedParams::NUMBERS] || !(0..=1).contains(&seabed_params.model) {
            return Err(ModelError::error("OdinPlant: serialized state refused: seabed_model is not 0 or 1, or a seabed parameter is NaN"));
        }
        k += SeabedParams::NUMBERS;
        let sensor_params = SensorParams::from_numbers(&n[k..k + SensorParams::NUMBERS]);
        if sensor_params.numbers() != n[k..k + SensorParams::NUMBERS] || !(0..=1).contains(&sensor_params.model) {
            return Err(ModelError::error("OdinPlant: serialized state refused: sensors_model is not 0 or 1, sensors_seed not an integer, or a sensor parameter is NaN"));
        }
        k += SensorParams::NUMBERS;
        let wave_params = WaveParams::from_numbers(&n[k..k + WaveParams::NUMBERS]);
        if wave_params.numbers() != n[k..k + WaveParams::NUMBERS] || !(0..=1).contains(&wave_params.model) {
            return Err(ModelError::error("OdinPlant: serialized state refused: wave_model, wave_seed or wave_components is not an integer in range, or a wave parameter is NaN"));
        }
        k += WaveParams::NUMBERS;
        let fault = FaultParams::from_numbers(&n[k..k + FaultParams::NUMBERS]);
        k += FaultParams::NUMBERS;
        let time = n[k];
        k += 1;
        // The checks fmi2SetReal applies to these inputs, and the parameters' own.
        let refuse = |what: String| ModelError::error(format!("OdinPlant: serialized state refused: {what}"));
        for (name, values) in [
            ("F_th", command.as_slice()),
            ("thruster_health", health.as_slice()),
            ("current", current.as_slice()),
            ("eta_start", config.eta0.as_slice()),
            ("nu_start", config.nu0.as_slice()),
        ] {
            if let Some((i, x)) = values.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(refuse(format!("{name}[{}] = {x} is not finite", i + 1)));
            }
        }
        if let Some((i, x)) = health.iter().enumerate().find(|(_, x)| !(0.0..=1.0).contains(*x)) {
            return Err(refuse(format!("thruster_health[{}] = {x} is outside [0, 1]", i + 1)));
        }
        if let Some((i, x)) = fault.health.iter().enumerate().find(|(_, x)| !(0.0..=1.0).contains(*x)) {
            return Err(refuse(format!("fault_health[{}] = {x} is outside [0, 1]", i + 1)));
        }
        for (name, x) in [("fault_time", fault.time), ("the FMU's time", time)] {
            if !x.is_finite() {
                return Err(refuse(format!("{name} = {x} is not finite")));
            }
        }
        // The other parameters are checked where the plant is built (from_snapshot below, or
        // exit_initialization), as they are when set.
        let live = n[k] == 1.0;
        if !live && n[k] != 0.0 {
            return Err(bad());
        }
        let process = if live { current_params.process()? } else { None };
        let mut built = PlantConfig {
            current_process: process,
            thruster_dynamics: ThrusterDynamics::Lag,
            seabed: seabed_params.seabed(),
            sensors: if live { sensor_params.sensors() } else { None },
            waves: if live { wave_params.waves() } else { None },
            ..config
        };
        // The snapshot's length with and without obstacles (any obstacle gives the same).
        let snapshot_len = |with_obstacles: bool| {
            let any = plant_rapier::config::Obstacle {
                shape: plant_rapier::config::ObstacleShape::Cylinder { radius: 1.0, half_height: 1.0 },
                center: Vec3::zeros(),
                friction: 0.0,
                restitution: 0.0,
            };
            let c = PlantConfig { obstacles: if with_obstacles { vec![any] } else { Vec::new() }, ..built.clone() };
            if live {
                plant_rapier::plant::snapshot_len(&c)
            } else {
                0
            }
        };
        // The parameters added after the first layout (Extension) follow the snapshot; a state
        // of the first layout ends at the snapshot and keeps their defaults.
        let mut obstacle_params = ObstacleParams::default();
        let mut end = n.len();
        let at = n.len() - Extension::NUMBERS.min(n.len());
        if at >= head && n[at] == Extension::VERSION {
            let ext = &n[at + 1..];
            let op = ObstacleParams::from_numbers(&ext[ThrusterParams::BESSA_NUMBERS..]);
            if at == head + snapshot_len(op.shape.iter().any(|&s| s != 0)) {
                thruster_params.set_bessa_numbers(&ext[..ThrusterParams::BESSA_NUMBERS]);
                if thruster_params.bessa_numbers()[..] != ext[..ThrusterParams::BESSA_NUMBERS] {
                    return Err(ModelError::error("OdinPlant: serialized state refused: a parameter of Bessa's thruster is NaN"));
                }
                if op.numbers() != ext[ThrusterParams::BESSA_NUMBERS..] || op.shape.iter().any(|s| !(0..=2).contains(s)) {
                    return Err(ModelError::error("OdinPlant: serialized state refused: an obstacle_shape is not 0, 1 or 2, or an obstacle parameter is NaN"));
                }
                obstacle_params = op;
                end = at;
            }
        }
        if end == n.len() && thruster_params.model == 2 {
            return Err(ModelError::error("OdinPlant: serialized state refused: thruster_model = 2 without Bessa's parameters"));
        }
        if end != head + snapshot_len(obstacle_params.shape.iter().any(|&s| s != 0)) {
            return Err(bad());
        }
        let plant = if live {
            built.thruster_dynamics = thruster_params.dynamics()?;
            built.obstacles = obstacle_params.obstacles(&built)?;
            Some(RapierPlant::from_snapshot(built.clone(), &n[k + 1..end]).map_err(plant_error)?)
        } else {
            None
        };
        Ok(Self {
            config: built,
            command,
            health,
            current,
            current_params,
            thruster_params,
            seabed_params,
            sensor_params,
            wave_params,
            fault,
            obstacle_params,
            time,
            plant,
        })
    }
}

const CONFIG_NUMBERS: usize = 11 + 6 + 6 + 3 + 3;

fn config_numbers(c: &PlantConfig) -> Vec<f64> {
    let p = &c.params;
    let mut v = vec![p.radius, p.mass, p.z_g, p.rho_vehicle, p.rho_water, p.gravity, p.d_t1, p.d_r1, p.d_r2, p.thruster_r, p.thruster_rz];
    v.extend(c.eta0.iter());
    v.extend(c.nu0.iter());
    v.extend([c.f_max, c.time_constant, c.max_substep]);
    v.extend(c.current_ned.iter());
    debug_assert_eq!(v.len(), CONFIG_NUMBERS);
    v
}

fn config_from_numbers(n: &[f64]) -> PlantConfig {
    let params = vehicle::OdinParams {
        radius: n[0],
        mass: n[1],
        z_g: n[2],
        rho_vehicle: n[3],
        rho_water: n[4],
        gravity: n[5],
        d_t1: n[6],
        d_r1: n[7],
        d_r2: n[8],
        thruster_r: n[9],
        thruster_rz: n[10],
    };
    PlantConfig {
        params,
        eta0: Vec6::from_column_slice(&n[11..17]),
        nu0: Vec6::from_column_slice(&n[17..23]),
        f_max: n[23],
        time_constant: n[24],
        max_substep: n[25],
        current_ned: Vec3::new(n[26], n[27], n[28]),
        // Rebuilt from the FMU's own parameters (CurrentParams, ThrusterParams).
        current_process: None,
        thruster_dynamics: ThrusterDynamics::Lag,
        seabed: None,
        obstacles: Vec::new(),
        sensors: None,
        waves: None,
    }
}

fmi_shell::export_fmi2!(PlantModel);
// The same library as OdinPlant3.so in the FMI 3.0 FMU (arrays of the same table).
fmi_shell::export_fmi3!(PlantModel);

// The release binaries for other platforms define the C math functions themselves (portable-math):
// one FMU, the same bits on every platform.
#[cfg(feature = "portable-math")]
portable_math::define_c_math!();
