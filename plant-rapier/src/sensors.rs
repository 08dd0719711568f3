//! What the vehicle's sensors report, beside the true state (docs/ocean.md): a USBL-like
//! position fix (x, y), a depth sensor (z), an IMU (attitude φ, θ, ψ and rates p, q, r) and a DVL
//! (body velocity u, v, w). Each group has white noise σ, a bias that walks (σ_b per √s) and its
//! own sample rate; between samples the last reading is held (sample and hold). The noise comes
//! from one ChaCha8 stream seeded by `seed`, whose position is part of the state, so a snapshot
//! continues the same readings.
//!
//! The measured pose and velocity are η_m = [x, y, z, φ, θ, ψ] and ν_m = [u, v, w, p, q, r],
//! in the units and frames of η and ν.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use vehicle::Vec6;

use crate::PlantError;

/// One sensor group: white noise, bias random walk and sample rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensor {
    /// Standard deviation of each reading's white noise (the state's unit).
    pub sigma: f64,
    /// The bias walks by σ_b √Δt per sample (unit per √s).
    pub bias_walk: f64,
    /// Readings per second (Hz, > 0).
    pub rate: f64,
}

/// The five groups: which entries of [η, ν] (0..12) each measures.
pub const GROUPS: [(&str, &[usize]); 5] = [("position", &[0, 1]), ("depth", &[2]), ("attitude", &[3, 4, 5]), ("velocity", &[6, 7, 8]), ("angular_rate", &[9, 10, 11])];

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorsConfig {
    /// In the order of [`GROUPS`]: position, depth, attitude, velocity (DVL), angular rate.
    pub groups: [Sensor; 5],
    pub seed: u64,
}

impl Default for SensorsConfig {
    /// Figures of the kind marine simulators use (HoloOcean's DVL σ ≈ 0.026 m/s at 20 Hz and IMU
    /// σ ≈ 0.0012 rad/s at 200 Hz with a bias random walk): a USBL fix of 0.1 m at 1 Hz, a
    /// depth sensor of 0.01 m at 10 Hz, attitude to 0.005 rad at 100 Hz.
    fn default() -> Self {
        Self {
            groups: [
                Sensor { sigma: 0.1, bias_walk: 0.0, rate: 1.0 },
                Sensor { sigma: 0.01, bias_walk: 0.0, rate: 10.0 },
                Sensor { sigma: 0.005, bias_walk: 1e-4, rate: 100.0 },
                Sensor { sigma: 0.026, bias_walk: 0.0, rate: 20.0 },
                Sensor { sigma: 0.0012, bias_walk: 1e-4, rate: 200.0 },
            ],
            seed: 0,
        }
    }
}

/// [η, ν] as the sensors' truth: the 12 values in the order of [`GROUPS`]' entries.
pub fn truth(eta: &Vec6, nu: &Vec6) -> [f64; 12] {
    std::array::from_fn(|i| if i < 6 { eta[i] } else { nu[i - 6] })
}

impl SensorsConfig {
    pub fn validate(&self) -> Result<(), PlantError> {
        for (s, (name, _)) in self.groups.iter().zip(GROUPS) {
            let bad = |value: f64, expected: &'static str| Err(PlantError::OutOfRange { what: name, value, expected });
            if !(s.sigma.is_finite() && s.sigma >= 0.0) {
                return bad(s.sigma, "sensor sigma finite and >= 0");
            }
            if !(s.bias_walk.is_finite() && s.bias_walk >= 0.0) {
                return bad(s.bias_walk, "sensor bias walk finite and >= 0");
            }
            if !(s.rate.is_finite() && s.rate > 0.0) {
                return bad(s.rate, "sensor rate finite and > 0");
            }
        }
        Ok(())
    }
}

/// The sensors' state: the held readings, the biases, when each group reads next, the stream.
#[derive(Clone, Debug)]
pub struct Sensors {
    config: SensorsConfig,
    reading: [f64; 12],
    bias: [f64; 12],
    next: [f64; 5],
    rng: ChaCha8Rng,
}

/// Numbers in a snapshot: readings, biases, next sample times, the stream's word position.
pub const SENSORS_SNAPSHOT_LEN: usize = 12 + 12 + 5 + 1;

impl Sensors {
    /// The first readings are taken at t = 0 from `truth`.
    pub fn new(config: SensorsConfig, truth: &[f64; 12]) -> Result<Self, PlantError> {
        config.validate()?;
        let mut s = Self { config, reading: *truth, bias: [0.0; 12], next: [0.0; 5], rng: ChaCha8Rng::seed_from_u64(config.seed) };
        s.update(0.0, truth);
        Ok(s)
    }

    /// Takes the readings that are due at time t (s) from the true [η, ν].
    pub fn update(&mut self, t: f64, truth: &[f64; 12]) {
        for (g, (_, entries)) in GROUPS.iter().enumerate() {
            let sensor = self.config.groups[g];
            // A hair of slack so that rounding of t does not skip a sample.
            if t + 1e-12 < self.next[g] {
                continue;
            }
            let period = 1.0 / sensor.rate;
            for &i in entries.iter() {
                let walk: f64 = StandardNormal.sample(&mut self.rng);
                let noise: f64 = StandardNormal.sample(&mut self.rng);
                self.bias[i] += sensor.bias_walk * period.sqrt() * walk;
                self.reading[i] = truth[i] + self.bias[i] + sensor.sigma * noise;
            }
            // On the sample grid k / rate, whatever the step.
            self.next[g] = ((t * sensor.rate + 1e-9).floor() + 1.0) * period;
        }
    }

    /// The held readings as (η_m, ν_m).
    pub fn measured(&self) -> (Vec6, Vec6) {
        (Vec6::from_column_slice(&self.reading[..6]), Vec6::from_column_slice(&self.reading[6..]))
    }

    pub fn snapshot(&self) -> Vec<f64> {
        let mut v = Vec::with_capacity(SENSORS_SNAPSHOT_LEN);
        v.extend(self.reading);
        v.extend(self.bias);
        v.extend(self.next);
        // Word positions stay far below 2^53: an f64 holds them exactly.
        v.push(self.rng.get_word_pos() as f64);
        v
    }

    pub fn from_snapshot(config: SensorsConfig, s: &[f64]) -> Result<Self, PlantError> {
        config.validate()?;
        if s.len() != SENSORS_SNAPSHOT_LEN || s.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::OutOfRange { what: "sensors snapshot", value: s.len() as f64, expected: "SENSORS_SNAPSHOT_LEN finite numbers" });
        }
        let pos = s[29];
        if !((0.0..=9_007_199_254_740_992.0).contains(&pos) && pos.fract() == 0.0) {
            return Err(PlantError::OutOfRange { what: "sensors snapshot word position", value: pos, expected: "an integer in [0, 2^53]" });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        rng.set_word_pos(pos as u128);
        let arr = |a: usize| -> [f64; 12] { std::array::from_fn(|i| s[a + i]) };
        Ok(Self { config, reading: arr(0), bias: arr(12), next: std::array::from_fn(|i| s[24 + i]), rng })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truth(t: f64) -> [f64; 12] {
        std::array::from_fn(|i| (0.1 * t + i as f64).sin())
    }

    #[test]
    fn readings_are_held_between_samples_and_noisy_with_the_configured_sigma() {
        let config = SensorsConfig { groups: [Sensor { sigma: 0.2, bias_walk: 0.0, rate: 5.0 }; 5], seed: 3 };
        let mut s = Sensors::new(config, &truth(0.0)).unwrap();
        let (mut changes, mut residuals) = (0, Vec::new());
        let mut last = s.measured().0[0];
        for k in 1..=100_000 {
            let t = k as f64 * 0.01;
            s.update(t, &truth(t));
            let now = s.measured().0[0];
            if now != last {
                changes += 1;
                residuals.push(now - truth(t)[0]);
            }
            last = now;
        }
        // 5 Hz for 1000 s: a new reading every 0.2 s, held in between.
        assert_eq!(changes, 5000);
        let n = residuals.len() as f64;
        let mean = residuals.iter().sum::<f64>() / n;
        let sd = (residuals.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / n).sqrt();
        assert!(mean.abs() < 0.02 && (sd / 0.2 - 1.0).abs() < 0.05, "mean {mean}, sd {sd}");
    }

    #[test]
    fn the_bias_walks_as_a_random_walk() {
        // No white noise, a 1 Hz sensor, σ_b = 0.01 per √s: after 400 s the bias has variance
        // σ_b² · 400 = 0.04; across the 12 entries of 50 seeds its spread is that.
        let mut finals = Vec::new();
        for seed in 0..50 {
            let config = SensorsConfig { groups: [Sensor { sigma: 0.0, bias_walk: 0.01, rate: 1.0 }; 5], seed };
            let mut s = Sensors::new(config, &[0.0; 12]).unwrap();
            for k in 1..=400 {
                s.update(k as f64, &[0.0; 12]);
            }
            let (eta, nu) = s.measured();
            finals.extend(eta.iter().chain(nu.iter()).copied());
        }
        let var = finals.iter().map(|b| b * b).sum::<f64>() / finals.len() as f64;
        assert!((var / 0.04 - 1.0).abs() < 0.2, "bias variance {var} vs 0.04");
    }

    #[test]
    fn a_snapshot_continues_the_same_readings_and_bad_numbers_are_refused() {
        let config = SensorsConfig::default();
        let mut a = Sensors::new(config, &truth(0.0)).unwrap();
        for k in 1..500 {
            a.update(k as f64 * 0.0025, &truth(k as f64 * 0.0025));
        }
        let mut b = Sensors::from_snapshot(config, &a.snapshot()).unwrap();
        for k in 500..3000 {
            let t = k as f64 * 0.0025;
            a.update(t, &truth(t));
            b.update(t, &truth(t));
            assert_eq!(a.measured(), b.measured());
        }
        let mut bad = config;
        bad.groups[3].rate = 0.0;
        assert!(Sensors::new(bad, &[0.0; 12]).unwrap_err().to_string().contains("velocity"));
    }
}
