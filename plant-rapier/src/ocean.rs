//! A current that varies: Fossen's (2011, §8.3) first-order Gauss–Markov processes for the
//! current's speed and its horizontal and vertical direction, seeded and reproducible bit for
//! bit, with an optional linear depth profile. Off by default: the plant's current is then the
//! constant `current_ned` alone, as before (docs/ocean.md).
//!
//! Each process x follows ẋ = −(x − μ)/T + w with white w, sampled exactly at every plant
//! sub-step h (the discretisation of the continuous process, not an Euler step):
//!
//!   x_{k+1} = μ + φ (x_k − μ) + σ √(1 − φ²) n_k,   φ = e^{−h/T},   n_k ~ N(0, 1),
//!
//! so that x is stationary with mean μ and standard deviation σ and its autocorrelation is
//! e^{−|τ|/T}, whatever h is; then x is clamped to [min, max]. The three noises come from one
//! ChaCha8 stream seeded by `seed`; its word position is part of the state, so a snapshot
//! continues the same sequence.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use vehicle::Vec3;

use crate::error::PlantError;

#[cfg(feature = "serde")]
mod file_form;

/// The fastest water the plant accepts (m/s): a constant current's speed, and a varying one's
/// mean speed and its σ. It is the state's own bound on |u|, |v|, |w|
/// ([`crate::limits::MAX_SPEED`]): water faster than that drags the vehicle past it, so no run
/// in it can finish, and below it the drag d |ν_r|² stays far from overflow (a current of 1e100
/// m/s used to reach rapier as a force whose integration is not finite, and rapier froze the
/// body while the step said OK).
pub const MAX_CURRENT_SPEED: f64 = crate::limits::MAX_SPEED;

/// `speed` (m/s) at most [`MAX_CURRENT_SPEED`] in magnitude, else an error naming `what`.
// `!(x <= bound)` on purpose: NaN fails the check too.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
pub fn check_current_speed(what: &'static str, speed: f64) -> Result<(), PlantError> {
    if !(speed.abs() <= MAX_CURRENT_SPEED) {
        return Err(PlantError::OutOfRange { what, value: speed, expected: "finite and at most 1000 m/s (MAX_CURRENT_SPEED, the state's speed bound) in magnitude" });
    }
    Ok(())
}

/// One Gauss–Markov process: mean, stationary σ, time constant T (s) and its limits. In a
/// scenario file `{ mean, sigma, time_constant, min, max }`, each optional: 0, 0,
/// [`DEFAULT_TIME_CONSTANT`] and no limit (an absent key, JSON `null`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct GaussMarkov {
    #[cfg_attr(feature = "serde", serde(default))]
    pub mean: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    pub sigma: f64,
    #[cfg_attr(feature = "serde", serde(default = "file_form::time_constant"))]
    pub time_constant: f64,
    #[cfg_attr(
        feature = "serde",
        serde(default = "crate::serde_forms::lower::default", with = "crate::serde_forms::lower")
    )]
    pub min: f64,
    #[cfg_attr(
        feature = "serde",
        serde(default = "crate::serde_forms::upper::default", with = "crate::serde_forms::upper")
    )]
    pub max: f64,
}

/// T of a scenario file's process that gives none (s).
pub const DEFAULT_TIME_CONSTANT: f64 = 60.0;

impl GaussMarkov {
    /// A process that stays at `value`.
    pub const fn constant(value: f64) -> Self {
        Self {
            mean: value,
            sigma: 0.0,
            time_constant: 1.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        }
    }

    fn validate(&self, name: &'static str) -> Result<(), PlantError> {
        let out = |what: &'static str, value: f64, expected: &'static str| {
            Err(PlantError::OutOfRange { what, value, expected })
        };
        if !self.mean.is_finite() {
            return Err(PlantError::NotFinite(name));
        }
        if !(self.sigma.is_finite() && self.sigma >= 0.0) {
            return out(name, self.sigma, "sigma finite and >= 0");
        }
        if !(self.time_constant.is_finite() && self.time_constant > 0.0) {
            return out(name, self.time_constant, "time constant finite and > 0");
        }
        if self.min.is_nan()
            || self.max.is_nan()
            || !(self.min <= self.mean && self.mean <= self.max)
        {
            return out(name, self.mean, "min <= mean <= max");
        }
        Ok(())
    }

    /// The step's coefficients for a step of h: φ = e^{−h/T} and σ √(1 − φ²).
    fn coefficients(&self, h: f64) -> [f64; 2] {
        let phi = (-h / self.time_constant).exp();
        [phi, self.sigma * (1.0 - phi * phi).sqrt()]
    }

    /// x after a step from x with the standard normal draw n, with the step's [`Self::coefficients`].
    fn advance(&self, x: f64, [phi, spread]: [f64; 2], n: f64) -> f64 {
        (self.mean + phi * (x - self.mean) + spread * n).clamp(self.min, self.max)
    }
}

/// The varying current: speed V (m/s), horizontal direction β (rad, from north towards east: the
/// direction the water moves to) and vertical direction α (rad, positive down), each a
/// Gauss–Markov process, and V's change with depth.
/// In a scenario file, `[current_process]`: every key optional, a process absent stays at 0;
/// the speed's lower limit is 0 where it gives none.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct CurrentProcessConfig {
    #[cfg_attr(
        feature = "serde",
        serde(default = "file_form::speed::default", with = "file_form::speed")
    )]
    pub speed: GaussMarkov,
    #[cfg_attr(feature = "serde", serde(default = "file_form::process"))]
    pub direction: GaussMarkov,
    #[cfg_attr(feature = "serde", serde(default = "file_form::process"))]
    pub vertical_direction: GaussMarkov,
    /// V(z) = V · max(0, 1 − depth_gradient · z), z the depth (m, NED down) of the vehicle: a
    /// current that weakens below the surface (1/m; 0 = the same at every depth).
    #[cfg_attr(feature = "serde", serde(default))]
    pub depth_gradient: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    pub seed: u64,
}

impl CurrentProcessConfig {
    pub fn validate(&self) -> Result<(), PlantError> {
        self.speed.validate("current speed")?;
        check_current_speed("current speed mean", self.speed.mean)?;
        check_current_speed("current speed sigma", self.speed.sigma)?;
        if self.speed.min < 0.0 {
            return Err(PlantError::OutOfRange {
                what: "current speed min",
                value: self.speed.min,
                expected: ">= 0",
            });
        }
        self.direction.validate("current direction")?;
        self.vertical_direction.validate("current vertical direction")?;
        if !self.depth_gradient.is_finite() {
            return Err(PlantError::NotFinite("current depth gradient"));
        }
        Ok(())
    }
}

/// The process's state: the three values and the noise stream.
#[derive(Clone, Debug)]
pub struct CurrentProcess {
    config: CurrentProcessConfig,
    /// [V, β, α].
    x: [f64; 3],
    rng: ChaCha8Rng,
    /// The last step length and the three processes' coefficients for it: the plant steps with
    /// one h for a whole run, so the exponentials and roots are computed once, not every sub-step.
    coefficients: (f64, [[f64; 2]; 3]),
}

/// Numbers in a snapshot: V, β, α and the noise stream's word position.
pub const CURRENT_SNAPSHOT_LEN: usize = 4;

/// The processes' own sampling interval (s): they draw at the instants k·Δ of this grid, whatever
/// sub-step the plant integrates with, so a scenario's current is the same current at every
/// `max_substep` (and at libcosim's clock, whose 0.010000000000000002 s steps would otherwise
/// change every exponential). 2.5 ms, the default sub-step when the grid came in (so a default
/// plant draws once a sub-step, as it did, and its bits did not change); it is deliberately not
/// `DEFAULT_MAX_SUBSTEP`, so that a new default sub-step would leave every current as it is.
pub const CURRENT_SAMPLE_INTERVAL: f64 = 0.0025;

/// The number of sample instants k·Δ (k ≥ 1) at or before t, a time a rounding error short of
/// an instant counting it, as the sensors count their readings ([`crate::sensors::due_by`]): sub-step
/// ends are computed as t0 + k·h and step ends as t0 + dt, which may differ by ulps.
fn samples_by(t: f64) -> u64 {
    (crate::sensors::due_by(t) / CURRENT_SAMPLE_INTERVAL).floor().max(0.0) as u64
}

impl CurrentProcess {
    /// Starts at the means.
    pub fn new(config: CurrentProcessConfig) -> Result<Self, PlantError> {
        config.validate()?;
        Ok(Self {
            config,
            x: [config.speed.mean, config.direction.mean, config.vertical_direction.mean],
            rng: ChaCha8Rng::seed_from_u64(config.seed),
            coefficients: (f64::NAN, [[0.0; 2]; 3]),
        })
    }

    pub fn config(&self) -> &CurrentProcessConfig {
        &self.config
    }

    /// [V, β, α] now.
    pub fn values(&self) -> [f64; 3] {
        self.x
    }

    /// Advances over the plant's sub-step (t0, t1] (s): one draw of [`CURRENT_SAMPLE_INTERVAL`]
    /// for every instant of the sample grid in it (none in a sub-step shorter than the interval
    /// that passes none; several in a longer one).
    pub fn advance_over(&mut self, t0: f64, t1: f64) {
        for _ in samples_by(t0)..samples_by(t1) {
            self.step(CURRENT_SAMPLE_INTERVAL);
        }
    }

    /// Advances by h (s): one exact draw (the stationary statistics hold for any h).
    pub fn step(&mut self, h: f64) {
        let c = &self.config;
        // NaN, the first cache, equals no h.
        if self.coefficients.0 != h {
            self.coefficients = (
                h,
                [
                    c.speed.coefficients(h),
                    c.direction.coefficients(h),
                    c.vertical_direction.coefficients(h),
                ],
            );
        }
        let k = self.coefficients.1;
        let n: [f64; 3] = std::array::from_fn(|_| StandardNormal.sample(&mut self.rng));
        self.x = [
            c.speed.advance(self.x[0], k[0], n[0]),
            c.direction.advance(self.x[1], k[1], n[1]),
            c.vertical_direction.advance(self.x[2], k[2], n[2]),
        ];
    }

    /// The current's velocity in the earth frame (NED) at depth z (m).
    pub fn velocity_at(&self, z: f64) -> Vec3 {
        let [v, beta, alpha] = self.x;
        let v = v * (1.0 - self.config.depth_gradient * z).max(0.0);
        Vec3::new(v * alpha.cos() * beta.cos(), v * alpha.cos() * beta.sin(), v * alpha.sin())
    }

    pub fn snapshot(&self) -> [f64; CURRENT_SNAPSHOT_LEN] {
        // Word positions stay far below 2^53 (three draws a sample), so an f64 holds them exactly.
        let pos = self.rng.get_word_pos();
        [self.x[0], self.x[1], self.x[2], pos as f64]
    }

    pub fn from_snapshot(config: CurrentProcessConfig, s: &[f64]) -> Result<Self, PlantError> {
        let mut p = Self::new(config)?;
        if s.len() != CURRENT_SNAPSHOT_LEN || s.iter().any(|x| !x.is_finite()) {
            return Err(PlantError::OutOfRange {
                what: "current snapshot",
                value: s.len() as f64,
                expected: "CURRENT_SNAPSHOT_LEN finite numbers",
            });
        }
        let pos = s[3];
        if !((0.0..=9_007_199_254_740_992.0).contains(&pos) && pos.fract() == 0.0) {
            return Err(PlantError::OutOfRange {
                what: "current snapshot word position",
                value: pos,
                expected: "an integer in [0, 2^53]",
            });
        }
        p.x = [s[0], s[1], s[2]];
        p.rng.set_word_pos(pos as u128);
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(seed: u64) -> CurrentProcessConfig {
        CurrentProcessConfig {
            speed: GaussMarkov { mean: 0.2, sigma: 0.05, time_constant: 20.0, min: 0.0, max: 1.0 },
            direction: GaussMarkov {
                mean: 0.5,
                sigma: 0.3,
                time_constant: 60.0,
                min: f64::NEG_INFINITY,
                max: f64::INFINITY,
            },
            vertical_direction: GaussMarkov::constant(0.0),
            depth_gradient: 0.0,
            seed,
        }
    }

    #[test]
    fn mean_variance_and_autocorrelation_are_the_continuous_processs() {
        // The unbounded direction process over 20 000 s (1000 time constants of 20 s) at two
        // sub-steps: mean μ and standard deviation σ within a few sampling errors (the mean's is
        // σ √(2T / 20 000 s) ≈ 0.045 σ), and the correlation at one time constant e⁻¹.
        let mut c = config(7);
        c.direction = GaussMarkov {
            mean: 0.5,
            sigma: 0.3,
            time_constant: 20.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        };
        let g = c.direction;
        for h in [0.0025, 0.01] {
            let mut p = CurrentProcess::new(c).unwrap();
            let n = (20_000.0 / h) as usize;
            let lag = (g.time_constant / h) as usize;
            let xs: Vec<f64> = (0..n)
                .map(|_| {
                    p.step(h);
                    p.values()[1]
                })
                .collect();
            let mean = xs.iter().sum::<f64>() / n as f64;
            let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
            let cov = xs.windows(lag + 1).map(|w| (w[0] - mean) * (w[lag] - mean)).sum::<f64>()
                / (n - lag) as f64;
            assert!((mean - g.mean).abs() < 0.15 * g.sigma, "h = {h}: mean {mean}");
            assert!((var.sqrt() / g.sigma - 1.0).abs() < 0.08, "h = {h}: std {}", var.sqrt());
            assert!(
                (cov / var - (-1.0f64).exp()).abs() < 0.06,
                "h = {h}: correlation at T {}",
                cov / var
            );
            eprintln!(
                "h = {h}: mean {mean:.4}, std {:.4}, correlation at T {:.4} (e^-1 = 0.3679)",
                var.sqrt(),
                cov / var
            );
        }
    }

    #[test]
    fn a_seed_replays_bit_for_bit_and_a_snapshot_continues_the_sequence() {
        let run = |seed: u64| {
            let mut p = CurrentProcess::new(config(seed)).unwrap();
            (0..5000)
                .map(|_| {
                    p.step(0.0025);
                    p.velocity_at(1.2)
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
        let mut a = CurrentProcess::new(config(3)).unwrap();
        for _ in 0..1000 {
            a.step(0.0025);
        }
        let mut b = CurrentProcess::from_snapshot(config(3), &a.snapshot()).unwrap();
        for _ in 0..1000 {
            a.step(0.0025);
            b.step(0.0025);
            assert_eq!(a.velocity_at(1.2), b.velocity_at(1.2));
        }
    }

    #[test]
    fn limits_hold_and_the_depth_profile_and_direction_are_geometry() {
        let mut c = config(1);
        c.speed = GaussMarkov { mean: 0.2, sigma: 0.5, time_constant: 1.0, min: 0.1, max: 0.3 };
        c.depth_gradient = 0.5;
        let mut p = CurrentProcess::new(c).unwrap();
        for _ in 0..10_000 {
            p.step(0.01);
            let [v, beta, _] = p.values();
            assert!((0.1..=0.3).contains(&v));
            // At 1 m the speed is halved, at 2 m and below there is none; the direction is β's.
            let u = p.velocity_at(1.0);
            assert!(
                (u.norm() - 0.5 * v).abs() < 1e-15
                    && (u.y.atan2(u.x) - beta.sin().atan2(beta.cos())).abs() < 1e-12
            );
            assert_eq!(p.velocity_at(2.5), Vec3::zeros());
        }
        let bad = |f: fn(&mut CurrentProcessConfig)| {
            let mut c = config(1);
            f(&mut c);
            CurrentProcess::new(c).unwrap_err().to_string()
        };
        assert!(bad(|c| c.speed.sigma = -1.0).contains("current speed"));
        assert!(bad(|c| c.direction.time_constant = 0.0).contains("current direction"));
        assert!(bad(|c| c.speed.min = -0.1).contains("current speed min"));
        assert!(bad(|c| c.speed.mean = 2.0).contains("min <= mean <= max"));
    }
}
