//! The navigation FMU's variables: this table is the single source of truth for value
//! references, causality, units and start values, from which `modelDescription.xml` is generated.

use fmi_shell::table::integer;
use fmi_shell::units;
use fmi_shell::{Causality, ModelInfo, Table, Unit, Variable};
use navigation::observer::{OUTPUT_GAIN, Q_BIAS, Q_CURRENT, Q_VELOCITY, WAVE_ZETA};
use std::sync::LazyLock;

/// Value references. Reals are numbered 0.. in table order; each block is a structured array.
pub mod vr {
    pub const ETA_MEASURED: u32 = 0;
    pub const NU_MEASURED: u32 = 6;
    pub const F_TH: u32 = 12;
    pub const THRUSTER_HEALTH: u32 = 20;
    pub const SENSOR_SIGMA: u32 = 28;
    pub const GYRO_RATE: u32 = 33;
    pub const GYRO_BIAS_WALK: u32 = 34;
    pub const Q_VELOCITY: u32 = 35;
    pub const Q_CURRENT: u32 = 36;
    pub const Q_BIAS: u32 = 37;
    pub const OUTPUT_GAIN: u32 = 38;
    pub const WAVE_OMEGA0: u32 = 39;
    pub const WAVE_ZETA: u32 = 40;
    pub const WAVE_SIGMA: u32 = 41;
    pub const ETA_HAT: u32 = 44;
    pub const NU_HAT: u32 = 50;
    pub const CURRENT_HAT: u32 = 56;
    pub const WAVE_POSITION: u32 = 59;
    pub const WAVE_VELOCITY: u32 = 62;
    pub const SD_POSITION: u32 = 65;
    pub const SD_VELOCITY: u32 = 68;
    pub const SD_ATTITUDE: u32 = 71;
    /// Number of Real variables (value references 0..N_REAL).
    pub const N_REAL: usize = 74;
    /// Integer inputs: the plant's `sensor_count[1..5]`.
    pub const SENSOR_COUNT: u32 = 74;
    /// Integer parameter: 1 kf, 2 wave_filter.
    pub const OBSERVER: u32 = 79;
    /// One past the largest value reference (the FMI 3.0 face's `time` takes it).
    pub const N_VR: usize = 80;

    /// Whether a Real value reference is a parameter (fixed after initialization).
    pub fn is_real_parameter(vr: u32) -> bool {
        (SENSOR_SIGMA..ETA_HAT).contains(&vr)
    }
}

pub const GUID: &str = "{f8b3f7c2-47e5-4271-9d38-aaad9d95af3f}";

/// The plant's noisy sensors (scenarios/harbour.toml): position, depth, attitude, velocity,
/// angular rate, in the readings' units.
pub const SENSOR_SIGMA: [f64; 5] = [0.1, 0.01, 0.005, 0.026, 0.0012];
pub const GYRO_RATE: f64 = 200.0;
pub const GYRO_BIAS_WALK: f64 = 1e-4;
/// The harbour's wave model: `navigation::WaveModel::from_sea` of its JONSWAP sea (Hs 0.3 m,
/// Tp 4 s) at the path's mean depth of 1.45 m, as `sim` computes it for `odin-sim`. The numbers
/// are written out because this crate must not depend on the plant that owns the spectrum.
pub const WAVE_OMEGA0: f64 = 1.5758;
pub const WAVE_SIGMA: [f64; 3] = [0.0684, 0.0395, 0.0790];

const SIGMA_UNITS: [&str; 5] = ["m", "m", "rad", "m/s", "rad/s"];

static UNITS: [Unit; 9] = units::concat(&[
    &units::POSE_AND_VELOCITY,
    &[
        units::NEWTON,
        Unit::si("Hz", 0, 0, -1, 0),
        Unit::si("s-1", 0, 0, -1, 0),
        Unit::si("m2/s3", 0, 2, -3, 0),
        Unit::si("m2/s5", 0, 2, -5, 0),
    ],
]);

pub static INFO: ModelInfo = ModelInfo {
    model_name: "OdinNavigation",
    model_identifier: "OdinNavigation",
    guid: GUID,
    description: "DP-style navigation observer for the ODIN AUV (Fossen 2021, ch. 13): per-axis EKF with drag, current, a slow force \
                  and a wave model (wave filtering), attitude with gyro bias, multi-rate sensor updates; NED / SNAME conventions",
    version: env!("CARGO_PKG_VERSION"),
    units: &UNITS,
    fmi3_model_identifier: Some("OdinNavigation3"),
    ..ModelInfo::WORKSPACE
};

fn build() -> Vec<Variable> {
    // The outputs are the observer's state after each step: no direct feedthrough (the master
    // steps the observer after the plant, with the readings at the step's end).
    let mut t = Table::new(false);
    t.inputs("eta_measured", &[0.0; 6], &units::POSE, "The plant's measured pose [x, y, z, phi, theta, psi] (NED, ZYX Euler angles): OdinPlant's eta_measured");
    t.inputs(
        "nu_measured",
        &[0.0; 6],
        &units::VELOCITY,
        "The plant's measured body velocity [u, v, w, p, q, r]: OdinPlant's nu_measured",
    );
    t.inputs(
        "F_th",
        &[0.0; 8],
        &["N"; 8],
        "Thrust over the step that ends at the readings, as the plant is given it (the controller's F_th); the observer does not model the thrusters' saturation or lag",
    );
    t.inputs(
        "thruster_health",
        &[1.0; 8],
        &[],
        "Thruster efficiency in [0, 1] over the step, as given to the plant",
    );
    t.parameters(
        "sensor_sigma",
        &SENSOR_SIGMA,
        &SIGMA_UNITS,
        "Standard deviation of each sensor group's white noise (1 position, 2 depth, 3 attitude, 4 velocity, 5 angular_rate), >= 0; readings are trusted to 1 mm at most",
    );
    t.parameters("gyro_rate", &[GYRO_RATE], &["Hz"], "Gyro readings per second (with sensor_sigma[5], the attitude filter's angle random walk); > 0");
    t.parameters(
        "gyro_bias_walk",
        &[GYRO_BIAS_WALK],
        &[],
        "Random walk of the gyro bias (rad/s per sqrt(s)); >= 0",
    );
    t.parameters(
        "q_velocity",
        &[Q_VELOCITY],
        &["m2/s3"],
        "Intensity of the unmodelled acceleration; >= 0",
    );
    t.parameters(
        "q_current",
        &[Q_CURRENT],
        &["m2/s3"],
        "Intensity of the current's random walk; >= 0",
    );
    t.parameters("q_bias", &[Q_BIAS], &["m2/s5"], "Intensity of the slow force's random walk (wave drift, the current's unmodelled part); >= 0");
    t.parameters("output_gain", &[OUTPUT_GAIN], &["s-1"], "k_o: how fast the pose handed over (wave_filter) is pulled to the low-frequency estimate; >= 0 and below 1/step");
    t.parameters(
        "wave_omega0",
        &[WAVE_OMEGA0],
        &["rad/s"],
        "Wave model (observer = 2): frequency of the oscillator; > 0 and below 1/step. The default is the harbour's: JONSWAP sea Hs 0.3 m, Tp 4 s, seen at 1.45 m depth",
    );
    t.parameters(
        "wave_zeta",
        &[WAVE_ZETA],
        &[],
        "Wave model: relative damping of the oscillator, in (0, 1)",
    );
    t.parameters(
        "wave_sigma",
        &WAVE_SIGMA,
        &["m/s"; 3],
        "Wave model: standard deviation of the wave-induced velocity (north, east, down), >= 0; all three 0: no wave model (noise filtering only). The default is the harbour's sea (see wave_omega0)",
    );
    t.outputs("eta_hat", 6, &units::POSE, "The pose to give the controller: the low-frequency position (consistent with nu_hat), the estimated angles");
    t.outputs("nu_hat", 6, &units::VELOCITY, "The body velocity to give the controller: the low-frequency velocity, the bias-corrected rates");
    t.outputs("current_hat", 3, &["m/s"; 3], "Estimated current (earth frame: north, east, down)");
    t.outputs(
        "wave_position",
        3,
        &["m"; 3],
        "Estimated first-order wave displacement (earth frame)",
    );
    t.outputs("wave_velocity", 3, &["m/s"; 3], "Estimated first-order wave velocity (earth frame)");
    t.outputs(
        "sd_position",
        3,
        &["m"; 3],
        "Standard deviation of the low-frequency position estimate",
    );
    t.outputs(
        "sd_velocity",
        3,
        &["m/s"; 3],
        "Standard deviation of the low-frequency velocity estimate",
    );
    t.outputs(
        "sd_attitude",
        3,
        &["rad"; 3],
        "Standard deviation of the roll, pitch and yaw estimates",
    );
    debug_assert_eq!(t.next_vr() as usize, vr::N_REAL);
    for (first, n, min, max) in [
        (vr::THRUSTER_HEALTH, 8, 0.0, Some(1.0)),
        (vr::SENSOR_SIGMA, 5, 0.0, None),
        (vr::GYRO_RATE, 1, 0.0, None),
        // gyro_bias_walk, the three intensities and output_gain.
        (vr::GYRO_BIAS_WALK, 5, 0.0, None),
        (vr::WAVE_OMEGA0, 1, 0.0, None),
        (vr::WAVE_ZETA, 1, 0.0, Some(1.0)),
        (vr::WAVE_SIGMA, 3, 0.0, None),
    ] {
        t.bound(first, n, Some(min), max);
    }
    for g in 0..5 {
        // One description for all five: FMI 3.0 gives the array one.
        t.push(integer(
            format!("sensor_count[{}]", g + 1),
            Causality::Input,
            0,
            None,
            None,
            "The plant's sensor_count (1 position, 2 depth, 3 attitude, 4 velocity, 5 angular_rate): a value that moved since the last step means a new reading of that group",
        ));
    }
    t.push(integer(
        "observer",
        Causality::Parameter,
        2,
        Some(1.0),
        Some(2.0),
        "Observer: 1 = kf (noise filtering), 2 = wave_filter (the controller gets the low-frequency motion)",
    ));
    debug_assert_eq!(t.next_vr() as usize, vr::N_VR);
    t.into_vec()
}

pub static VARIABLES: LazyLock<Vec<Variable>> = LazyLock::new(build);
