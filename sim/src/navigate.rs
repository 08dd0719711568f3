//! The observer between the plant's sensors and the controller (docs/navigation.md): what the
//! master tells it of the vehicle, the sensors and the sea, and the step it takes.

use anyhow::{Context, Result};
use navigation::{
    Estimate, Observer, ObserverConfig, ObserverKind, Reading, SeaState, SensorNoise, WaveModel,
};
use plant_rapier::{PlantConfig, RapierPlant};
use scenario::{Law, ScenarioPath};

/// The observer's configuration for a plant: the sensors' σ (ideal sensors are trusted to
/// [`navigation::observer::SIGMA_FLOOR`]), and with the wave filter the wave model of the sea
/// the scenario gives, at the path's mean depth. Without waves the wave filter has no sea to
/// model and filters noise only, with its consistent output.
pub fn observer_config(
    kind: ObserverKind, step: f64, plant: &PlantConfig,
) -> Option<ObserverConfig> {
    if kind == ObserverKind::None {
        return None;
    }
    let noise = match &plant.sensors {
        Some(s) => SensorNoise {
            sigma: s.groups.map(|g| g.sigma),
            gyro_rate: s.groups[4].rate,
            gyro_bias_walk: s.groups[4].bias_walk,
        },
        None => SensorNoise { sigma: [0.0; 5], gyro_rate: 1.0 / step, gyro_bias_walk: 0.0 },
    };
    let mut config = ObserverConfig::new(kind, step, plant.params, noise);
    if kind == ObserverKind::WaveFilter {
        config.wave = plant.waves.as_ref().map(|w| wave_model(w, plant.params.gravity));
    }
    Some(config)
}

/// The wave model of a sea state: the plant's JONSWAP spectrum (the sea as given, not the
/// components drawn from it) seen at the depth of the path's mean (docs/scenario.md).
fn wave_model(w: &plant_rapier::waves::WaveConfig, gravity: f64) -> WaveModel {
    let mean_z = ScenarioPath::default().mean_depth();
    let spectrum = w.spectrum();
    let sea = SeaState {
        spectrum: &spectrum,
        band: w.band(),
        depth: (mean_z - w.surface_z).max(0.0),
        direction: w.direction,
        spreading: w.spreading,
        gravity,
    };
    WaveModel::from_sea(&sea, navigation::observer::WAVE_ZETA)
}

/// How many rms radii of the wave motion (‖σ_pW‖, [`WaveModel::displacement_sd`]) the region
/// the controller aims for is shrunk by, with the wave filter in a sea: the vehicle rides the
/// boundary of the region it is given while the waves move it about that point, so the region
/// it is scored against must hold both (docs/navigation.md, "Staying inside"; the harbour's
/// sweep in docs/results.md chose it).
pub const REGION_MARGIN_RADII: f64 = 1.25;

/// The κ_r the controller is given for a scored region κ_r: shrunk by the margin with the wave
/// filter in a sea, never below conventional tracking's point-sized region (which is left as it is).
pub fn controller_kappa(kappa_r: f64, config: Option<&ObserverConfig>) -> f64 {
    let floor = scenario::cases::KAPPA_CONVENTIONAL;
    match config.and_then(|c| c.wave.as_ref()) {
        Some(w) if kappa_r > floor => {
            (kappa_r - REGION_MARGIN_RADII * w.displacement_radius()).max(floor)
        }
        _ => kappa_r,
    }
}

/// Law 1's tuning for a sea, given to the controller with the wave filter in waves (before a
/// scenario's own `[controller]` table, which overrides it). Acting on the low-frequency motion,
/// law 1 can afford what it could not on raw readings: the path feed-forward fades over 10 cm
/// of f rather than 2 (its steep fade amplified velocity error by up to ≈ 600 N per m/s), the
/// velocity gain on the translations is 185 times the paper's (damping the drift the current
/// gives it instead of letting ŵ's 300 N/m spring ring at 1.27 rad/s, inside the wave band) and ŵ
/// adapts at half the rate (docs/navigation.md, "Law 1 in a sea"). Of the harbour's K_v sweep
/// (54 to 300), 200 is where region control spends less than tracking with the same tuning in both
/// cases (54: equal without the fault, 1 % more with it).
pub const SEA_TUNING_LAW1: [(&str, &[f64]); 3] = [
    ("fade_band", &[0.1]),
    ("K_v", &[200.0, 200.0, 200.0, 1.1, 1.1, 1.1]),
    ("disturbance_gain", &[150.0, 150.0, 150.0]),
];

/// The controller parameters for a run: the sea tuning where it applies, then the scenario's own.
pub fn controller_parameters(
    law: Law, config: Option<&ObserverConfig>, own: &[(String, Vec<f64>)],
) -> Vec<(String, Vec<f64>)> {
    let sea = law == Law::Robust && config.is_some_and(|c| c.wave.is_some());
    let tuning = SEA_TUNING_LAW1.iter().filter(|_| sea).map(|(k, v)| (k.to_string(), v.to_vec()));
    tuning.chain(own.iter().cloned()).collect()
}

/// The observer and which readings it has used. Cloned with the rest of a loop whose state an
/// FMU saves (closed-loop-fmu's fmi2GetFMUstate).
#[derive(Clone, Debug)]
pub struct Navigator {
    observer: Observer,
    counts: [u64; 5],
    /// The estimate after the last step (or the start): what the controller is given until the
    /// next step, computed once per step.
    last: Estimate,
}

fn reading(plant: &RapierPlant, last: &[u64; 5]) -> (Reading, [u64; 5]) {
    let (eta, nu) = plant.measured();
    let counts = plant.sensor_counts();
    let fresh = std::array::from_fn(|g| counts[g] != last[g]);
    (Reading { eta: eta.into(), nu: nu.into(), fresh }, counts)
}

impl Navigator {
    /// Starts on the plant's first readings.
    pub fn new(config: ObserverConfig, plant: &RapierPlant) -> Result<Self> {
        let (first, counts) = reading(plant, &[u64::MAX; 5]);
        let observer = Observer::new(config, &first).context("observer")?;
        let last = observer.estimate();
        Ok(Self { observer, counts, last })
    }

    /// After a plant step with the thrust `f_th` and `health` applied over it: the estimate at
    /// the step's end from the readings that are new.
    pub fn step(&mut self, plant: &RapierPlant, f_th: &[f64; 8], health: &[f64; 8]) -> Estimate {
        self.observer.predict(f_th, health);
        let (r, counts) = reading(plant, &self.counts);
        self.counts = counts;
        self.observer.correct(&r);
        self.last = self.observer.estimate();
        self.last
    }

    /// The estimate of the last step.
    pub fn estimate(&self) -> Estimate {
        self.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ScenarioFile;
    use vehicle::Thrust;

    /// The harbour's plant in open water (no seabed, no piling), with or without its sensors.
    fn harbour(sensors: bool) -> PlantConfig {
        let s = ScenarioFile::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/harbour.toml"
        )))
        .unwrap();
        let mut p = s.runs().unwrap()[0].plant.clone();
        p.seabed = None;
        p.obstacles.clear();
        if !sensors {
            p.sensors = None;
        }
        p
    }

    /// A thrust history the observer is told but does not drive: a PD toward the path on the
    /// true earth-frame position and velocity `slow` smoothed over 3 s (so that the thrust does
    /// not follow the waves), E's pseudoinverse of the body force.
    fn thrust(plant: &RapierPlant, slow: &mut [f64; 6], t: f64) -> [f64; 8] {
        let (eta_d, _, _) = ScenarioPath::default().at(t);
        let (eta, nu) = (plant.eta(), plant.nu());
        let r = vehicle::kinematics::rotation(eta[3], eta[4], eta[5]);
        let v = r * vehicle::Vec3::new(nu[0], nu[1], nu[2]);
        for i in 0..3 {
            slow[i] += 0.01 / 3.0 * (eta[i] - slow[i]);
            slow[3 + i] += 0.01 / 3.0 * (v[i] - slow[3 + i]);
        }
        let e = vehicle::Vec3::new(eta_d[0] - slow[0], eta_d[1] - slow[1], eta_d[2] - slow[2]);
        let f_earth = e * 20.0 - vehicle::Vec3::new(slow[3], slow[4], slow[5]) * 60.0
            + vehicle::Vec3::new(0.0, 0.0, -2.0);
        let f = r.transpose() * f_earth;
        let mut tau = vehicle::Vec6::zeros();
        tau.fixed_rows_mut::<3>(0).copy_from(&f);
        for i in 0..3 {
            tau[3 + i] = -5.0 * eta[3 + i] - 5.0 * nu[3 + i];
        }
        let ee =
            vehicle::thrusters::configuration_matrix(&plant_rapier::PlantConfig::default().params);
        let pinv = ee.transpose() * (ee * ee.transpose()).try_inverse().unwrap();
        (pinv * tau).into()
    }

    /// A zero-phase low-pass (a second-order Butterworth at `wc` rad/s, bilinear, run forward
    /// then backward): the low-frequency part of a recorded signal, independent of the observer.
    fn low_pass(x: &[f64], wc: f64, h: f64) -> Vec<f64> {
        let k = (wc * h / 2.0).tan();
        let norm = 1.0 + std::f64::consts::SQRT_2 * k + k * k;
        let b = [k * k / norm, 2.0 * k * k / norm, k * k / norm];
        let a = [2.0 * (k * k - 1.0) / norm, (1.0 - std::f64::consts::SQRT_2 * k + k * k) / norm];
        let pass = |x: &[f64]| -> Vec<f64> {
            let mut y = vec![x[0]; x.len()];
            for n in 2..x.len() {
                y[n] = b[0] * x[n] + b[1] * x[n - 1] + b[2] * x[n - 2]
                    - a[0] * y[n - 1]
                    - a[1] * y[n - 2];
            }
            y
        };
        let mut y = pass(x);
        y.reverse();
        let mut y = pass(&y);
        y.reverse();
        y
    }

    #[test]
    fn open_loop_the_estimate_separates_the_low_frequency_motion_from_the_waves() {
        // The harbour's sea, current and noisy sensors, ODIN driven by a known thrust history;
        // the truth's low-frequency part is a zero-phase low-pass of the true position at
        // 0.3 rad/s (the sea's lowest components are at 0.79 rad/s, the path's motion at 0.06).
        let sea = harbour(true);
        let mut plant = RapierPlant::new(sea.clone()).unwrap();
        let config = observer_config(ObserverKind::WaveFilter, 0.01, &sea).unwrap();
        let mut nav = Navigator::new(config, &plant).unwrap();
        let health = [1.0; 8];
        let (mut truth, mut lf, mut whole, mut out) = (
            [vec![], vec![], vec![]],
            [vec![], vec![], vec![]],
            [vec![], vec![], vec![]],
            [vec![], vec![], vec![]],
        );
        let mut slow = [plant.eta()[0], plant.eta()[1], plant.eta()[2], 0.0, 0.0, 0.0];
        for k in 0..30_000 {
            let f = thrust(&plant, &mut slow, k as f64 * 0.01);
            plant.set_thrust_command(&Thrust::from(f));
            plant.try_step(0.01).unwrap();
            let e = nav.step(&plant, &f, &health);
            for i in 0..3 {
                truth[i].push(plant.eta()[i]);
                lf[i].push(e.position_lf[i]);
                whole[i].push(e.position_lf[i] + e.wave_position[i]);
                out[i].push(e.eta[i]);
            }
        }
        // From 60 s to 280 s: past the filter's start and the low-pass's edges at both ends (its
        // backward pass starts at rest on the last sample: over the last 10 s that alone put
        // 19 cm between the east truth and its low-pass).
        let (from, to) = (6000, 28_000);
        let rms = |a: &[f64], b: &[f64]| {
            (a[from..to].iter().zip(&b[from..to]).map(|(x, y)| (x - y).powi(2)).sum::<f64>()
                / (to - from) as f64)
                .sqrt()
        };
        for i in 0..3 {
            let truth_lf = low_pass(&truth[i], 0.3, 0.01);
            let (e_lf, e_out, e_whole, waves) = (
                rms(&lf[i], &truth_lf),
                rms(&out[i], &truth_lf),
                rms(&whole[i], &truth[i]),
                rms(&truth[i], &truth_lf),
            );
            eprintln!("axis {i}: LF {e_lf:.4} m, handed over {e_out:.4} m, LF + wave vs truth {e_whole:.4} m; the waves move it {waves:.4} m rms");
            // The whole motion (LF + wave) is estimated to well under one USBL fix's 0.1 m.
            assert!(e_whole < 0.03, "axis {i}: LF + wave {e_whole} m from the truth");
            // The LF estimate is within 3 cm rms of the truth's LF part on every axis, the pose
            // handed over (which lags it by 1/k_o) within 4.5 cm: docs/navigation.md, "Accuracy".
            assert!(
                e_lf < 0.03 && e_out < 0.045,
                "axis {i}: LF error {e_lf} m, handed over {e_out} m"
            );
        }
    }
}
