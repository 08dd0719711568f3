//! The plant as the FMI 2.0 co-simulation FMU `OdinPlant`: a [`PlantModel`] over
//! [`RapierPlant`], with its variable table built in [`variables`] and nowhere else.

use crate::config::{PlantConfig, DEFAULT_F_MAX};
use crate::plant::{RapierPlant, MAX_SUBSTEPS_PER_CALL, SNAPSHOT_LEN};
use fmi_shell::{Causality, DisplayUnit, Element, Model, ModelError, ModelInfo, ModelResult, Table, Unit, Variability, Variable, DEGREES};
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
    t.into_vec()
}

/// The plant FMU's model: parameters and inputs as set, and the plant once initialized.
#[derive(Clone, Debug)]
pub struct PlantModel {
    config: PlantConfig,
    command: Thrust,
    health: Thrust,
    current: Vec3,
    /// Built by `exit_initialization` from the parameters.
    plant: Option<RapierPlant>,
}

fn index(vr: u32, first: u32, n: usize) -> Option<usize> {
    (vr >= first && vr < first + n as u32).then(|| (vr - first) as usize)
}

impl PlantModel {
    pub fn plant(&self) -> Option<&RapierPlant> {
        self.plant.as_ref()
    }

    fn eta(&self) -> Vec6 {
        self.plant.as_ref().map_or(self.config.eta0, |p| p.eta())
    }

    fn nu(&self) -> Vec6 {
        self.plant.as_ref().map_or(self.config.nu0, |p| p.nu())
    }
}

fn plant_error(e: crate::PlantError) -> ModelError {
    ModelError::error(format!("OdinPlant: {e}"))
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
                return Err(ModelError::error(format!("thruster_health[{}] = {value} is outside [0, 1]", i + 1)));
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
        } else {
            return Err(ModelError::error(format!("Real value reference {vr} cannot be set")));
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _start_time: f64) -> ModelResult<()> {
        let config = PlantConfig { current_ned: self.current, ..self.config };
        let mut plant = RapierPlant::new(config).map_err(plant_error)?;
        plant.try_set_thrust_command(&self.command).map_err(plant_error)?;
        plant.try_set_health(&self.health).map_err(plant_error)?;
        self.plant = Some(plant);
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> ModelResult<()> {
        match &mut self.plant {
            Some(p) => p.try_step(h).map_err(plant_error),
            None => Err(ModelError::error("OdinPlant: do_step before initialization")),
        }
    }

    /// The longest step the plant takes in one call: MAX_SUBSTEPS_PER_CALL sub-steps.
    fn max_step_size(&self) -> f64 {
        self.config.max_substep * MAX_SUBSTEPS_PER_CALL
    }

    fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        match index(vr, VR_HEALTH, N_THRUSTERS) {
            Some(i) if !(0.0..=1.0).contains(&value) => Err(ModelError::error(format!("thruster_health[{}] = {value} is outside [0, 1]", i + 1))),
            _ => Ok(()),
        }
    }

    fn serialize(&self) -> ModelResult<Vec<u8>> {
        let mut numbers = config_numbers(&self.config);
        numbers.extend(self.command.iter());
        numbers.extend(self.health.iter());
        numbers.extend(self.current.iter());
        match &self.plant {
            Some(p) => {
                numbers.push(1.0);
                numbers.extend(p.snapshot());
            }
            None => numbers.push(0.0),
        }
        Ok(numbers.iter().flat_map(|x| x.to_le_bytes()).collect())
    }

    fn deserialize(bytes: &[u8]) -> ModelResult<Self> {
        let bad = || ModelError::error("OdinPlant: serialized state has the wrong length");
        #[allow(clippy::manual_is_multiple_of)] // is_multiple_of is newer than rust-version 1.80
        if bytes.len() % 8 != 0 {
            return Err(bad());
        }
        let n: Vec<f64> = bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
        let head = CONFIG_NUMBERS + 2 * N_THRUSTERS + 3 + 1;
        if n.len() != head && n.len() != head + SNAPSHOT_LEN {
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
        // The other parameters are checked where the plant is built (from_snapshot below, or
        // exit_initialization), as they are when set.
        let has_plant = n.len() == head + SNAPSHOT_LEN;
        let plant = if n[k] == 0.0 && !has_plant {
            None
        } else if n[k] == 1.0 && has_plant {
            Some(RapierPlant::from_snapshot(config, &n[k + 1..]).map_err(plant_error)?)
        } else {
            return Err(bad());
        };
        Ok(Self { config, command, health, current, plant })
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
    }
}

#[cfg(feature = "fmi-export")]
fmi_shell::export_fmi2!(PlantModel);
// The same library as OdinPlant3.so in the FMI 3.0 FMU (arrays of the same table).
#[cfg(feature = "fmi-export")]
fmi_shell::export_fmi3!(PlantModel);
