//! The observer as an FMI model: reads its inputs and parameters from the variable table's
//! slots, starts the observer on the readings set in initialization mode, and over each
//! communication step predicts with the thrust applied over it and corrects with the readings
//! whose `sensor_count` moved. The outputs are the estimate after the last step.
//!
//! The observer's discretisation is built for one step length, which only the first doStep
//! tells: until then the observer runs on a provisional step (its estimate at the start does
//! not depend on the step), and the first step rebuilds it for its own length from the same
//! state; a later step of another length is refused.

use super::variables::{vr, INFO, VARIABLES};
use fmi_shell::{Model, ModelError, ModelResult};
use navigation::axis::AxisWave;
use navigation::observer::SNAPSHOT_LEN;
use navigation::{
    Estimate, NavError, Observer, ObserverConfig, ObserverKind, Reading, SensorNoise, WaveModel,
};
use vehicle::OdinParams;

/// The step the observer is built with before the first doStep: small enough that no bound that
/// depends on the step (output_gain, wave_omega0 below 1/step) refuses a value a real step may
/// accept; those bounds are checked for the real step at the first doStep.
const PROVISIONAL_STEP: f64 = 1e-9;

/// How far a step may differ from the first one (relative) and still count as the same length:
/// a master that steps by t_{k+1} − t_k rounds it in the last bits.
const STEP_TOLERANCE: f64 = 1e-9;

#[derive(Clone, Debug)]
pub struct NavigationModel {
    /// Indexed by value reference (Reals only).
    reals: Vec<f64>,
    /// The `sensor_count` inputs, and their values when the observer last took readings.
    counts: [i32; 5],
    used: [i32; 5],
    /// The `observer` parameter: 1 kf, 2 wave_filter.
    kind: i32,
    /// The communication step, once the first doStep has given it.
    step: Option<f64>,
    /// Built at exit_initialization.
    observer: Option<Observer>,
}

fn block<const N: usize>(reals: &[f64], start: u32) -> [f64; N] {
    std::array::from_fn(|i| reals[start as usize + i])
}

/// The variable a configuration error of the library is about.
fn variable_name(what: &str) -> String {
    let groups = ["position", "depth", "attitude", "velocity", "angular_rate"];
    if let Some(g) = groups.iter().position(|g| *g == what) {
        return format!("sensor_sigma[{}]", g + 1);
    }
    match what {
        "step" => "step (the communication step)".into(),
        // The library's names of the wave model's numbers are the parameters' with a space.
        wave if wave.starts_with("wave ") => wave.replace(' ', "_"),
        other => other.into(),
    }
}

fn nav_error(e: NavError) -> ModelError {
    ModelError::error(format!("{} = {} is not {}", variable_name(e.what), e.value, e.expected))
}

impl NavigationModel {
    fn kind(&self) -> ObserverKind {
        // set_integer lets in 1 and 2 only.
        if self.kind == 1 {
            ObserverKind::Kf
        } else {
            ObserverKind::WaveFilter
        }
    }

    fn config(&self, step: f64) -> ModelResult<ObserverConfig> {
        let r = |v: u32| self.reals[v as usize];
        let noise = SensorNoise {
            sigma: block(&self.reals, vr::SENSOR_SIGMA),
            gyro_rate: r(vr::GYRO_RATE),
            gyro_bias_walk: r(vr::GYRO_BIAS_WALK),
        };
        let mut c = ObserverConfig::new(self.kind(), step, OdinParams::paper(), noise);
        c.q_velocity = r(vr::Q_VELOCITY);
        c.q_current = r(vr::Q_CURRENT);
        c.q_bias = r(vr::Q_BIAS);
        c.output_gain = r(vr::OUTPUT_GAIN);
        let sigma: [f64; 3] = block(&self.reals, vr::WAVE_SIGMA);
        if sigma.iter().any(|s| *s != 0.0) {
            let (omega0, zeta) = (r(vr::WAVE_OMEGA0), r(vr::WAVE_ZETA));
            c.wave = Some(WaveModel { axes: sigma.map(|sigma| AxisWave { omega0, zeta, sigma }) });
        }
        c.validate().map_err(nav_error)?;
        Ok(c)
    }

    /// The readings the inputs hold; a group is new where its count moved since `used`.
    fn reading(&self) -> Reading {
        Reading {
            eta: block(&self.reals, vr::ETA_MEASURED),
            nu: block(&self.reals, vr::NU_MEASURED),
            fresh: std::array::from_fn(|g| self.counts[g] != self.used[g]),
        }
    }

    fn start(&self) -> ModelResult<Observer> {
        let mut first = self.reading();
        first.fresh = [true; 5];
        Observer::new(self.config(PROVISIONAL_STEP)?, &first).map_err(nav_error)
    }

    fn write_outputs(&mut self, e: &Estimate) {
        let blocks: [(u32, &[f64]); 8] = [
            (vr::ETA_HAT, &e.eta),
            (vr::NU_HAT, &e.nu),
            (vr::CURRENT_HAT, &e.current),
            (vr::WAVE_POSITION, &e.wave_position),
            (vr::WAVE_VELOCITY, &e.wave_velocity),
            (vr::SD_POSITION, &e.sd_position),
            (vr::SD_VELOCITY, &e.sd_velocity),
            (vr::SD_ATTITUDE, &e.sd_attitude),
        ];
        for (first, values) in blocks {
            self.reals[first as usize..first as usize + values.len()].copy_from_slice(values);
        }
    }

    /// The observer for a step of length `h`: the one built for the first step's length, or at
    /// the first step the provisional one rebuilt for `h` from its state.
    fn observer_for(&self, h: f64) -> ModelResult<Observer> {
        let observer = self
            .observer
            .as_ref()
            .ok_or_else(|| ModelError::error("doStep before the observer was initialized"))?;
        match self.step {
            Some(step) if (h - step).abs() <= STEP_TOLERANCE * step => Ok(observer.clone()),
            Some(step) => Err(ModelError::error(format!(
                "step (the communication step) = {h} s differs from the first step {step} s: the observer's discretisation is built for one step length"
            ))),
            None => Observer::from_snapshot(self.config(h)?, &observer.snapshot()).map_err(nav_error),
        }
    }

    fn check_input(vr: u32, value: f64) -> ModelResult<()> {
        let in_block = |start: u32, n: u32| (start..start + n).contains(&vr);
        let (name, ok, expected) = match vr {
            _ if in_block(vr::THRUSTER_HEALTH, 8) => (
                format!("thruster_health[{}]", vr - vr::THRUSTER_HEALTH + 1),
                (0.0..=1.0).contains(&value),
                "in [0, 1]",
            ),
            _ if in_block(vr::SENSOR_SIGMA, 5) => {
                (format!("sensor_sigma[{}]", vr - vr::SENSOR_SIGMA + 1), value >= 0.0, ">= 0")
            }
            _ if in_block(vr::WAVE_SIGMA, 3) => {
                (format!("wave_sigma[{}]", vr - vr::WAVE_SIGMA + 1), value >= 0.0, ">= 0")
            }
            vr::GYRO_RATE => ("gyro_rate".into(), value > 0.0, "> 0 Hz"),
            vr::WAVE_OMEGA0 => ("wave_omega0".into(), value > 0.0, "> 0 rad/s"),
            vr::WAVE_ZETA => ("wave_zeta".into(), value > 0.0 && value < 1.0, "in (0, 1)"),
            vr::GYRO_BIAS_WALK | vr::Q_VELOCITY | vr::Q_CURRENT | vr::Q_BIAS | vr::OUTPUT_GAIN => {
                (Self::variables()[vr as usize].name.clone(), value >= 0.0, ">= 0")
            }
            _ => return Ok(()),
        };
        if ok {
            Ok(())
        } else {
            Err(ModelError::error(format!("{name} must be {expected}, got {value}")))
        }
    }
}

/// The serialized state's fixed part: the Reals, the counts, the used counts, the kind, whether
/// a step is known and the step, whether the observer is built.
const FIXED_BYTES: usize = 8 * vr::N_REAL + 4 * 5 + 4 * 5 + 4 + 1 + 8 + 1;

impl Model for NavigationModel {
    fmi_shell::model_statics!(INFO, VARIABLES);

    fn new() -> Self {
        let reals = fmi_shell::table::real_starts(&VARIABLES, vr::N_REAL);
        Self { reals, counts: [0; 5], used: [0; 5], kind: 2, step: None, observer: None }
    }

    fn get_real(&mut self, vr: u32) -> ModelResult<f64> {
        if self.observer.is_none() && vr >= vr::ETA_HAT {
            // In initialization mode: the estimate the observer would start with.
            let e = self.start()?.estimate();
            let mut copy = self.clone();
            copy.write_outputs(&e);
            return Ok(copy.reals[vr as usize]);
        }
        Ok(self.reals[vr as usize])
    }

    fn set_real(&mut self, vr: u32, value: f64) -> ModelResult<()> {
        self.check_real(vr, value)?;
        self.reals[vr as usize] = value;
        Ok(())
    }

    fn check_real(&self, vr: u32, value: f64) -> ModelResult<()> {
        Self::check_input(vr, value)
    }

    fn check_integer(&self, vr: u32, value: i32) -> ModelResult<()> {
        fmi_shell::check_integer_on_copy(self, vr, value)
    }

    fn max_step_size(&self) -> f64 {
        // ObserverConfig::validate's bound on the step.
        1.0
    }

    fn get_integer(&mut self, vr: u32) -> ModelResult<i32> {
        match vr {
            vr::OBSERVER => Ok(self.kind),
            _ if (vr::SENSOR_COUNT..vr::SENSOR_COUNT + 5).contains(&vr) => {
                Ok(self.counts[(vr - vr::SENSOR_COUNT) as usize])
            }
            _ => Err(ModelError::error(format!("no Integer variable with value reference {vr}"))),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult<()> {
        match vr {
            vr::OBSERVER if (1..=2).contains(&value) => self.kind = value,
            vr::OBSERVER => {
                return Err(ModelError::error(format!(
                    "observer must be 1 (kf) or 2 (wave_filter), got {value}"
                )))
            }
            _ if (vr::SENSOR_COUNT..vr::SENSOR_COUNT + 5).contains(&vr) => {
                self.counts[(vr - vr::SENSOR_COUNT) as usize] = value
            }
            _ => return Err(ModelError::error(format!("Integer variable {vr} cannot be set"))),
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _start_time: f64) -> ModelResult<()> {
        let observer = self.start()?;
        self.write_outputs(&observer.estimate());
        self.observer = Some(observer);
        self.used = self.counts;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> ModelResult<()> {
        // On a copy: a refused step leaves the instance as it was.
        let mut observer = self.observer_for(h)?;
        let f_th: [f64; 8] = block(&self.reals, vr::F_TH);
        let health: [f64; 8] = block(&self.reals, vr::THRUSTER_HEALTH);
        observer.predict(&f_th, &health);
        observer.correct(&self.reading());
        let e = observer.estimate();
        let outputs = [
            &e.eta[..],
            &e.nu,
            &e.current,
            &e.wave_position,
            &e.wave_velocity,
            &e.sd_position,
            &e.sd_velocity,
            &e.sd_attitude,
        ];
        if outputs.iter().flat_map(|o| o.iter()).any(|v| !v.is_finite()) {
            return Err(ModelError::error(format!(
                "the estimate diverged in the step from t = {t} with h = {h}"
            )));
        }
        self.write_outputs(&e);
        self.step.get_or_insert(h);
        self.observer = Some(observer);
        self.used = self.counts;
        Ok(())
    }

    fn serialize(&self) -> ModelResult<Vec<u8>> {
        let mut out = Vec::with_capacity(FIXED_BYTES + 8 * SNAPSHOT_LEN);
        for v in &self.reals {
            out.extend_from_slice(&v.to_le_bytes());
        }
        for c in self.counts.iter().chain(&self.used).chain([&self.kind]) {
            out.extend_from_slice(&c.to_le_bytes());
        }
        out.push(self.step.is_some() as u8);
        out.extend_from_slice(&self.step.unwrap_or(0.0).to_le_bytes());
        out.push(self.observer.is_some() as u8);
        for v in self.observer.as_ref().map(Observer::snapshot).unwrap_or_default() {
            out.extend_from_slice(&v.to_le_bytes());
        }
        Ok(out)
    }

    fn deserialize(bytes: &[u8]) -> ModelResult<Self> {
        let built = bytes.len() == FIXED_BYTES + 8 * SNAPSHOT_LEN && bytes[FIXED_BYTES - 1] == 1;
        if !(built || bytes.len() == FIXED_BYTES && bytes[FIXED_BYTES - 1] == 0) {
            return Err(ModelError::error(format!(
                "serialized navigation state has {} bytes, expected {FIXED_BYTES} or {}",
                bytes.len(),
                FIXED_BYTES + 8 * SNAPSHOT_LEN
            )));
        }
        let f64_at = |i: usize| f64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
        let i32_at = |i: usize| i32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes"));
        let mut m = Self::new();
        for (k, slot) in m.reals.iter_mut().enumerate() {
            *slot = f64_at(8 * k);
            let name = &VARIABLES[k].name;
            if !slot.is_finite() {
                return Err(ModelError::error(format!(
                    "serialized navigation state: {name} = {slot} is not finite"
                )));
            }
            Self::check_input(k as u32, *slot).map_err(|e| {
                ModelError::error(format!("serialized navigation state: {}", e.message))
            })?;
        }
        let at = 8 * vr::N_REAL;
        m.counts = std::array::from_fn(|g| i32_at(at + 4 * g));
        m.used = std::array::from_fn(|g| i32_at(at + 20 + 4 * g));
        m.set_integer(vr::OBSERVER, i32_at(at + 40)).map_err(|e| {
            ModelError::error(format!("serialized navigation state: {}", e.message))
        })?;
        let step = f64_at(at + 45);
        if bytes[at + 44] == 1 {
            if !(step.is_finite() && step > 0.0) {
                return Err(ModelError::error(format!(
                    "serialized navigation state: step = {step} is not a finite step > 0"
                )));
            }
            m.step = Some(step);
        }
        if built {
            let snapshot: Vec<f64> =
                (0..SNAPSHOT_LEN).map(|k| f64_at(FIXED_BYTES + 8 * k)).collect();
            let config = m.config(m.step.unwrap_or(PROVISIONAL_STEP))?;
            m.observer = Some(Observer::from_snapshot(config, &snapshot).map_err(|e| {
                ModelError::error(format!("serialized navigation state: {}", nav_error(e).message))
            })?);
        }
        Ok(m)
    }
}
