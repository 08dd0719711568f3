//! Linear (Airy) deep-water waves from a JONSWAP spectrum (docs/ocean.md): the orbital velocity
//! and acceleration of the water at the vehicle, which enter the relative-velocity damping and
//! the Froude–Krylov and added-mass force (ρ∇ + X_u̇) a_w.
//!
//! N components of frequency ωᵢ (one in each of N equal bins of [0.5 ωₚ, 3 ωₚ], at a seeded
//! random place in its bin, so the sea does not repeat), amplitude aᵢ = √(2 S(ωᵢ) Δω) scaled so
//! that Σ aᵢ²/2 = Hs²/16, seeded phase φᵢ and direction β + sᵢ (sᵢ ~ N(0, spreading²)). Deep
//! water: kᵢ = ωᵢ²/g. With d the depth below the mean surface and θᵢ = kᵢ (x cos βᵢ + y sin βᵢ) −
//! ωᵢ t + φᵢ, the elevation is ζ = Σ aᵢ cos θᵢ and the water's velocity (NED)
//!
//!   u_h = Σ aᵢ ωᵢ e^{−kᵢ d} cos θᵢ [cos βᵢ, sin βᵢ],   w = Σ aᵢ ωᵢ e^{−kᵢ d} sin θᵢ (down),
//!
//! its acceleration the time derivative at the fixed point. The components are drawn once from
//! the seed: the wave field has no state of its own beyond time.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal, Uniform};
use std::f64::consts::PI;
use vehicle::Vec3;

use crate::PlantError;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WaveConfig {
    /// Significant wave height Hs (m, > 0).
    pub significant_height: f64,
    /// Peak period Tp (s, > 0).
    pub peak_period: f64,
    /// JONSWAP peak enhancement γ (≥ 1; 3.3 the North Sea's, 1 Pierson–Moskowitz).
    pub gamma: f64,
    /// Direction the waves travel to (rad, from north towards east).
    pub direction: f64,
    /// Standard deviation of the components' directions about it (rad; 0: long-crested).
    pub spreading: f64,
    /// Number of components (1..=1000).
    pub components: usize,
    /// NED z of the mean free surface (m): the depth below it is z − surface_z.
    pub surface_z: f64,
    pub seed: u64,
}

impl WaveConfig {
    pub fn validate(&self) -> Result<(), PlantError> {
        let out = |what: &'static str, value: f64, expected: &'static str| Err(PlantError::OutOfRange { what, value, expected });
        if !(self.significant_height.is_finite() && self.significant_height > 0.0) {
            return out("wave significant height", self.significant_height, "finite and > 0");
        }
        if !(self.peak_period.is_finite() && self.peak_period > 0.0) {
            return out("wave peak period", self.peak_period, "finite and > 0");
        }
        if !(self.gamma.is_finite() && self.gamma >= 1.0) {
            return out("wave gamma", self.gamma, "finite and >= 1");
        }
        if !(self.direction.is_finite() && self.spreading.is_finite() && self.spreading >= 0.0 && self.surface_z.is_finite()) {
            return out("wave direction, spreading or surface_z", self.spreading, "finite (spreading >= 0)");
        }
        if !(1..=1000).contains(&self.components) {
            return out("wave components", self.components as f64, "1..=1000");
        }
        Ok(())
    }
}

/// The JONSWAP shape (unnormalised): ω⁻⁵ exp(−5/4 (ωₚ/ω)⁴) γ^r.
pub fn jonswap_shape(omega: f64, omega_p: f64, gamma: f64) -> f64 {
    let sigma = if omega <= omega_p { 0.07 } else { 0.09 };
    let r = (-(omega - omega_p).powi(2) / (2.0 * sigma * sigma * omega_p * omega_p)).exp();
    omega.powi(-5) * (-1.25 * (omega_p / omega).powi(4)).exp() * gamma.powf(r)
}

#[derive(Clone, Debug, PartialEq)]
struct Component {
    amplitude: f64,
    omega: f64,
    k: f64,
    phase: f64,
    /// [cos β, sin β].
    heading: [f64; 2],
}

#[derive(Clone, Debug, PartialEq)]
pub struct Waves {
    config: WaveConfig,
    components: Vec<Component>,
}

const GRAVITY: f64 = 9.81;

impl Waves {
    pub fn new(config: WaveConfig) -> Result<Self, PlantError> {
        config.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let omega_p = 2.0 * PI / config.peak_period;
        let (lo, hi) = (0.5 * omega_p, 3.0 * omega_p);
        let n = config.components;
        let d_omega = (hi - lo) / n as f64;
        let unit = Uniform::new(0.0, 1.0).expect("0 < 1");
        let mut components: Vec<Component> = (0..n)
            .map(|i| {
                let omega = lo + (i as f64 + unit.sample(&mut rng)) * d_omega;
                let phase = 2.0 * PI * unit.sample(&mut rng);
                let spread: f64 = StandardNormal.sample(&mut rng);
                let beta = config.direction + config.spreading * spread;
                Component {
                    amplitude: (2.0 * jonswap_shape(omega, omega_p, config.gamma) * d_omega).sqrt(),
                    omega,
                    k: omega * omega / GRAVITY,
                    phase,
                    heading: [beta.cos(), beta.sin()],
                }
            })
            .collect();
        // Σ a²/2 = Hs²/16: the variance of ζ is the spectrum's.
        let variance: f64 = components.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
        let scale = (config.significant_height * config.significant_height / 16.0 / variance).sqrt();
        for c in &mut components {
            c.amplitude *= scale;
        }
        Ok(Self { config, components })
    }

    pub fn config(&self) -> &WaveConfig {
        &self.config
    }

    /// Surface elevation ζ (m, up) at the horizontal position (x, y) at time t.
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude * (c.k * (x * c.heading[0] + y * c.heading[1]) - c.omega * t + c.phase).cos()).sum()
    }

    /// The water's velocity and acceleration (NED, m/s and m/s²) at (x, y, z) at time t; zero
    /// above the mean surface's level is not modelled (the decay is taken at depth max(0, d)).
    pub fn kinematics(&self, position: &Vec3, t: f64) -> (Vec3, Vec3) {
        let d = (position.z - self.config.surface_z).max(0.0);
        let (mut v, mut a) = (Vec3::zeros(), Vec3::zeros());
        for c in &self.components {
            let theta = c.k * (position.x * c.heading[0] + position.y * c.heading[1]) - c.omega * t + c.phase;
            let (s, co) = theta.sin_cos();
            let amp = c.amplitude * c.omega * (-c.k * d).exp();
            // d/dt at a fixed point: dθ/dt = −ω.
            v += Vec3::new(amp * co * c.heading[0], amp * co * c.heading[1], amp * s);
            a += Vec3::new(amp * c.omega * s * c.heading[0], amp * c.omega * s * c.heading[1], -amp * c.omega * co);
        }
        (v, a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sea(seed: u64) -> WaveConfig {
        WaveConfig {
            significant_height: 0.5,
            peak_period: 5.0,
            gamma: 3.3,
            direction: 0.3,
            spreading: 0.0,
            components: 200,
            surface_z: -2.4,
            seed,
        }
    }

    #[test]
    fn the_elevation_has_the_spectrums_variance_and_peak() {
        // 2 hours of ζ at one point, sampled at 0.1 s: variance Hs²/16 and the periodogram's
        // peak at ωₚ = 2π/Tp.
        let w = Waves::new(sea(1)).unwrap();
        let dt = 0.1;
        let z: Vec<f64> = (0..72_000).map(|k| w.elevation(0.0, 0.0, k as f64 * dt)).collect();
        let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
        assert!((var / (0.5f64 * 0.5 / 16.0) - 1.0).abs() < 0.1, "variance {var}");
        let omega_p = 2.0 * PI / 5.0;
        let power = |omega: f64| {
            let (mut re, mut im) = (0.0, 0.0);
            for (k, x) in z.iter().enumerate() {
                let (s, c) = (omega * k as f64 * dt).sin_cos();
                re += x * c;
                im += x * s;
            }
            re * re + im * im
        };
        // Smoothed over ±0.05 rad/s bands: the peak band beats bands well off the peak.
        let band = |omega: f64| (-5..=5).map(|j| power(omega + 0.01 * j as f64)).sum::<f64>();
        let peak = band(omega_p);
        assert!(peak > 2.0 * band(0.7 * omega_p) && peak > 2.0 * band(1.6 * omega_p), "the spectrum peaks at ωₚ");
    }

    #[test]
    fn one_component_decays_with_depth_as_the_closed_form_and_the_acceleration_is_the_rate() {
        let c = WaveConfig { components: 1, surface_z: 0.0, ..sea(2) };
        let w = Waves::new(c).unwrap();
        let comp = &w.components[0];
        // Orbital speed amplitude a ω e^{−k d}: circles, |v| constant in time.
        for d in [0.0, 1.0, 3.0] {
            let p = Vec3::new(0.3, -0.2, d);
            let expected = comp.amplitude * comp.omega * (-comp.k * d).exp();
            for t in [0.0, 1.3, 7.7] {
                let (v, a) = w.kinematics(&p, t);
                assert!((v.norm() - expected).abs() < 1e-12 * expected.max(1e-12), "d = {d}: |v| {} vs {expected}", v.norm());
                let h = 1e-6;
                let fd = (w.kinematics(&p, t + h).0 - w.kinematics(&p, t - h).0) / (2.0 * h);
                assert!((fd - a).norm() < 1e-6 * a.norm().max(1e-9), "acceleration vs d/dt of the velocity");
            }
        }
        // The amplitude is Hs/(2√2)·... for one component: a²/2 = Hs²/16.
        assert!((comp.amplitude - 0.5 / 8f64.sqrt()).abs() < 1e-12);
        assert!(Waves::new(WaveConfig { peak_period: 0.0, ..sea(2) }).unwrap_err().to_string().contains("peak period"));
    }
}
