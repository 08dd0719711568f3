//! Linear (Airy) deep-water waves from a JONSWAP spectrum (docs/ocean.md): the orbital velocity
//! and acceleration of the water at the vehicle, which enter the relative-velocity damping and
//! the Froude–Krylov and added-mass force (ρ∇ + X_u̇) a_w.
//!
//! N components of frequency ωᵢ (one in each of N equal bins of [0.5 ωₚ, 3 ωₚ], at a seeded
//! random place in its bin, so the sea does not repeat), amplitude aᵢ = √(2 S(ωᵢ) Δω) scaled so
//! that Σ aᵢ²/2 = Hs²/16, seeded phase φᵢ and direction β + sᵢ (sᵢ ~ N(0, spreading²)). Deep
//! water: kᵢ = ωᵢ²/g. With d the depth below the mean surface and θᵢ = kᵢ (x cos βᵢ + y sin βᵢ) −
//! ωᵢ t + φᵢ, the elevation is ζ = Σ aᵢ cos θᵢ (up) and the water's velocity (NED)
//!
//!   u_h = Σ aᵢ ωᵢ e^{−kᵢ d} cos θᵢ [cos βᵢ, sin βᵢ],   w = −Σ aᵢ ωᵢ e^{−kᵢ d} sin θᵢ (down),
//!
//! its acceleration the material derivative Dv/Dt = ∂v/∂t + (v·∇)v: the acceleration of the water
//! itself, which is what the pressure gradient and the added mass of a small body follow (the
//! inviscid force on a sphere in a non-uniform unsteady flow, Auton, Hunt & Prud'homme 1988). A
//! body that moves with the water and is pushed by ∂v/∂t at its moving position instead feels a
//! spurious mean force −ρ∇(1 + C_a)⟨(v·∇)v⟩, downwards, of about 0.6 N in the harbour's sea: the
//! second-order term is small beside ∂v/∂t, but it does not average out. The sign of w is the one that makes
//! the flow incompressible and irrotational (it is ∇ of the potential Σ (aᵢ g/ωᵢ) e^{−kᵢ d} sin θᵢ)
//! and the surface move with the water: at d = 0, w = −∂ζ/∂t. Under a crest the water moves
//! forward, a quarter period later down (+z): the velocity turns from the heading towards +z.
//! The components are drawn once from the seed: the wave field has no state of its own beyond
//! time. The plant sums the components once per step and reads its sub-steps from an expansion
//! about the step's start ([`LocalWaves`], [`Waves::kinematics_in_step`]); [`Waves::kinematics`]
//! sums them at any point.

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal, Uniform};
use std::f64::consts::PI;
use vehicle::Vec3;

use crate::error::PlantError;

/// As a scenario file's `[waves]`: `height` and `period` given, every other key defaulted
/// ([`DEFAULT_GAMMA`], [`DEFAULT_COMPONENTS`], [`DEFAULT_SURFACE_Z`], else 0).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct WaveConfig {
    /// Significant wave height Hs (m, > 0).
    #[cfg_attr(feature = "serde", serde(rename = "height"))]
    pub significant_height: f64,
    /// Peak period Tp (s, > 0).
    #[cfg_attr(feature = "serde", serde(rename = "period"))]
    pub peak_period: f64,
    /// JONSWAP peak enhancement γ (≥ 1; 3.3 the North Sea's, 1 Pierson–Moskowitz).
    #[cfg_attr(feature = "serde", serde(default = "default_gamma"))]
    pub gamma: f64,
    /// Direction the waves travel to (rad, from north towards east).
    #[cfg_attr(feature = "serde", serde(default))]
    pub direction: f64,
    /// Standard deviation of the components' directions about it (rad; 0: long-crested).
    #[cfg_attr(feature = "serde", serde(default))]
    pub spreading: f64,
    /// Number of components (1..=1000).
    #[cfg_attr(feature = "serde", serde(default = "default_components"))]
    pub components: usize,
    /// NED z of the mean free surface (m): the depth below it is z − surface_z.
    #[cfg_attr(feature = "serde", serde(default = "default_surface_z"))]
    pub surface_z: f64,
    #[cfg_attr(feature = "serde", serde(default))]
    pub seed: u64,
}

/// γ of a scenario's `[waves]` that gives none: the North Sea's.
pub const DEFAULT_GAMMA: f64 = 3.3;
/// Components of a scenario's `[waves]` that gives none.
pub const DEFAULT_COMPONENTS: usize = 100;
/// The mean surface of a scenario's `[waves]` that gives none (m, NED z): the paper's path
/// (z = -1.2 m) 1.2 m below it.
pub const DEFAULT_SURFACE_Z: f64 = -2.4;

/// The lowest JONSWAP peak enhancement γ (1: the Pierson-Moskowitz spectrum); the FMU's
/// `wave_gamma` minimum is this.
pub const MIN_GAMMA: f64 = 1.0;

/// The lowest directional spreading (rad; 0: long-crested); the FMU's `wave_spreading` minimum.
pub const MIN_SPREADING: f64 = 0.0;

#[cfg(feature = "serde")]
fn default_gamma() -> f64 {
    DEFAULT_GAMMA
}

#[cfg(feature = "serde")]
fn default_components() -> usize {
    DEFAULT_COMPONENTS
}

#[cfg(feature = "serde")]
fn default_surface_z() -> f64 {
    DEFAULT_SURFACE_Z
}

/// The highest sea the plant accepts, Hs (m): five times the largest significant height measured
/// (19 m, North Atlantic). Beyond about 1e154 m, Hs² overflows and the whole field is not finite.
pub const MAX_SIGNIFICANT_HEIGHT: f64 = 100.0;

/// The peak periods the plant accepts, Tp (s): from 0.1 s (a 1.6 cm wave, where capillary waves,
/// not gravity waves, begin) to 100 s (over three times the longest swell). Outside, the field is
/// not even finite: 2π / 5e-324 is infinite, and at Tp = 1e300 the JONSWAP shape's ω⁻⁵ overflows.
pub const PEAK_PERIOD_RANGE: (f64, f64) = (0.1, 100.0);

impl WaveConfig {
    /// Hs in (0, [`MAX_SIGNIFICANT_HEIGHT`]], else an error naming it (also what the plant FMU
    /// checks when `wave_height` is set).
    pub fn check_significant_height(hs: f64) -> Result<(), PlantError> {
        if !(hs > 0.0 && hs <= MAX_SIGNIFICANT_HEIGHT) {
            return Err(PlantError::OutOfRange {
                what: "wave significant height",
                value: hs,
                expected: "> 0 and at most 100 m (MAX_SIGNIFICANT_HEIGHT)",
            });
        }
        Ok(())
    }

    /// Tp in [`PEAK_PERIOD_RANGE`], else an error naming it (also the plant FMU's `wave_period` check).
    pub fn check_peak_period(tp: f64) -> Result<(), PlantError> {
        let (lo, hi) = PEAK_PERIOD_RANGE;
        if !(tp >= lo && tp <= hi) {
            return Err(PlantError::OutOfRange {
                what: "wave peak period",
                value: tp,
                expected: "in [0.1, 100] s (PEAK_PERIOD_RANGE)",
            });
        }
        Ok(())
    }

    pub fn validate(&self) -> Result<(), PlantError> {
        let out = |what: &'static str, value: f64, expected: &'static str| {
            Err(PlantError::OutOfRange { what, value, expected })
        };
        Self::check_significant_height(self.significant_height)?;
        Self::check_peak_period(self.peak_period)?;
        if !(self.gamma.is_finite() && self.gamma >= MIN_GAMMA) {
            return out("wave gamma", self.gamma, "finite and >= 1");
        }
        if !(self.direction.is_finite()
            && self.spreading.is_finite()
            && self.spreading >= MIN_SPREADING
            && self.surface_z.is_finite())
        {
            return out(
                "wave direction, spreading or surface_z",
                self.spreading,
                "finite (spreading >= 0)",
            );
        }
        if !(1..=1000).contains(&self.components) {
            return out("wave components", self.components as f64, "1..=1000");
        }
        Ok(())
    }
}

impl WaveConfig {
    /// The band the components are drawn from, [0.5 ωₚ, 3 ωₚ] (rad/s).
    pub fn band(&self) -> (f64, f64) {
        let omega_p = 2.0 * PI / self.peak_period;
        (0.5 * omega_p, 3.0 * omega_p)
    }

    /// The one-sided elevation spectrum S_ζ(ω) the components are drawn from (m² s/rad): the
    /// JONSWAP shape on [`Self::band`] scaled so that its integral is Hs²/16, 0 outside. The
    /// scale is integrated once, here (midpoint rule on 4000 bins).
    pub fn spectrum(&self) -> impl Fn(f64) -> f64 + '_ {
        let (lo, hi) = self.band();
        let omega_p = 2.0 * PI / self.peak_period;
        const BINS: usize = 4000;
        let dw = (hi - lo) / BINS as f64;
        let area: f64 = (0..BINS)
            .map(|i| jonswap_shape(lo + (i as f64 + 0.5) * dw, omega_p, self.gamma) * dw)
            .sum();
        let scale = self.significant_height * self.significant_height / 16.0 / area;
        move |omega| {
            if (lo..=hi).contains(&omega) {
                scale * jonswap_shape(omega, omega_p, self.gamma)
            } else {
                0.0
            }
        }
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
    /// ω, ω², ω³, ω² cos β / g, ω² sin β / g, ω³ cos β / g, ω³ sin β / g: the weights of
    /// [`Waves::local`]'s sums.
    weights: [f64; 7],
}

impl Component {
    /// θ at (x, y, t).
    fn theta(&self, x: f64, y: f64, t: f64) -> f64 {
        self.k * (x * self.heading[0] + y * self.heading[1]) - self.omega * t + self.phase
    }

    /// V and W at (p, t) with the depth d below the mean surface: with A = a ω e^{−k d},
    /// V = A [cos θ cos β, cos θ sin β, −sin θ] is the velocity (NED, so the third entry is minus
    /// the upward velocity, A sin θ) and W = A [sin θ cos β, sin θ sin β, cos θ] = −∂V/∂θ, whence
    /// ∂W/∂θ = V and, with ∂θ/∂t = −ω, the acceleration ωW. The only place the sign of w is set.
    fn terms(&self, position: &Vec3, d: f64, t: f64) -> ([f64; 3], [f64; 3]) {
        let [cb, sb] = self.heading;
        let (sin, cos) = self.theta(position.x, position.y, t).sin_cos();
        let amp = self.amplitude * self.omega * (-self.k * d).exp();
        let (cc, ss) = (amp * cos, amp * sin);
        ([cc * cb, cc * sb, -ss], [ss * cb, ss * sb, cc])
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Waves {
    config: WaveConfig,
    components: Vec<Component>,
    /// The largest ωᵢ and kᵢ: how fast the expansion of [`LocalWaves`] loses accuracy.
    omega_max: f64,
    k_max: f64,
    /// The field expanded about the start of the plant's current step (see
    /// [`Waves::kinematics_in_step`]); `None` before the first sub-step of a step.
    local: Option<LocalWaves>,
}

/// Reach of a [`LocalWaves`] expansion, in radians of the fastest component's phase: beyond
/// ω_max |t − t₀| = [`MAX_TIME_REACH`] or k_max (|Δp_h| + |Δd|) = [`MAX_SPACE_REACH`] the field is
/// expanded afresh about the point and time asked for. At the default sub-step (2.5 ms, offsets up
/// to 7.5 ms in a 0.01 s step) a sea of Tp ≥ 1.4 s stays within the time reach (ω_max = 3ωₚ), and
/// the vehicle would have to move faster than about 1 m/s (Tp = 4 s) for the space reach.
pub const MAX_TIME_REACH: f64 = 0.1;
pub const MAX_SPACE_REACH: f64 = 0.02;

/// The wave field near one point p₀ and time t₀, from one evaluation of every component: the
/// water's velocity and acceleration with their first derivatives in position and their
/// first and second derivatives in time, so that nearby
///
///   v(p, t) ≈ v₀ + a₀ s + ½ v̈₀ s² + ∇v₀ Δp,   a(p, t) ≈ a₀ + v̈₀ s + ½ ä₀ s² + ∇a₀ Δp
///
/// with a = ∂v/∂t, to which [`LocalWaves::kinematics`] adds (v·∇)v with ∇v ≈ ∇v₀ + ∇a₀ s
/// (s = t − t₀, Δp = p − p₀ with the depth clamped as in [`Waves::kinematics`]). Each
/// component's phase moves by δ = kᵢ (cos βᵢ Δx + sin βᵢ Δy) − ωᵢ s and its depth decay by
/// e^{−kᵢ Δd}; what the expansion leaves out is of order |δ|³/6 + kᵢ|Δp| ωᵢ|s| + (kᵢ |Δp|)²/2 of
/// the component's amplitude.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalWaves {
    position: Vec3,
    depth: f64,
    time: f64,
    v: Vec3,
    a: Vec3,
    /// ∂a/∂t = ∂²v/∂t² and ∂²a/∂t².
    a_t: Vec3,
    a_tt: Vec3,
    /// ∂v/∂x, ∂v/∂y, ∂a/∂x, ∂a/∂y (∂/∂z: −kᵢ times the component, i.e. a_t/g and a_tt/g).
    v_x: Vec3,
    v_y: Vec3,
    a_x: Vec3,
    a_y: Vec3,
}

impl LocalWaves {
    /// The expanded field's velocity and acceleration Dv/Dt (NED) at (p, t).
    pub fn kinematics(&self, position: &Vec3, t: f64, surface_z: f64) -> (Vec3, Vec3) {
        let s = t - self.time;
        let (dx, dy) = (position.x - self.position.x, position.y - self.position.y);
        let dd = (position.z - surface_z).max(0.0) - self.depth;
        let v = self.v
            + self.a * s
            + self.a_t * (0.5 * s * s)
            + self.v_x * dx
            + self.v_y * dy
            + self.a_t * (dd / GRAVITY);
        let a = self.a
            + self.a_t * s
            + self.a_tt * (0.5 * s * s)
            + self.a_x * dx
            + self.a_y * dy
            + self.a_tt * (dd / GRAVITY);
        // ∇v at (p, t) to first order in time; the convective term is second order in the
        // waves' amplitude, so its expansion's remainder is small beside a's own.
        let grad = [
            self.v_x + self.a_x * s,
            self.v_y + self.a_y * s,
            (self.a_t + self.a_tt * s) / GRAVITY,
        ];
        (v, a + convective(&v, &grad))
    }
}

const GRAVITY: f64 = 9.81;

/// (v·∇)v from v and the columns ∂v/∂x, ∂v/∂y, ∂v/∂z: what turns the field's ∂v/∂t into the
/// water's own acceleration Dv/Dt.
fn convective(v: &Vec3, grad: &[Vec3; 3]) -> Vec3 {
    grad[0] * v.x + grad[1] * v.y + grad[2] * v.z
}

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
                    weights: {
                        let (w2, w3) = (omega * omega, omega * omega * omega);
                        let (cb, sb) = (beta.cos(), beta.sin());
                        [
                            omega,
                            w2,
                            w3,
                            w2 * cb / GRAVITY,
                            w2 * sb / GRAVITY,
                            w3 * cb / GRAVITY,
                            w3 * sb / GRAVITY,
                        ]
                    },
                }
            })
            .collect();
        // Σ a²/2 = Hs²/16: the variance of ζ is the spectrum's.
        let variance: f64 = components.iter().map(|c| 0.5 * c.amplitude * c.amplitude).sum();
        let scale =
            (config.significant_height * config.significant_height / 16.0 / variance).sqrt();
        for c in &mut components {
            c.amplitude *= scale;
        }
        let omega_max = components.iter().map(|c| c.omega).fold(0.0, f64::max);
        let k_max = components.iter().map(|c| c.k).fold(0.0, f64::max);
        Ok(Self { config, components, omega_max, k_max, local: None })
    }

    pub fn config(&self) -> &WaveConfig {
        &self.config
    }

    /// The components' frequencies ωᵢ (rad/s), in the order drawn: what a check of the
    /// dispersion relation (kᵢ = ωᵢ²/g, phase speed g/ωᵢ) needs to know of the sea.
    pub fn frequencies(&self) -> impl Iterator<Item = f64> + '_ {
        self.components.iter().map(|c| c.omega)
    }

    /// Surface elevation ζ (m, up) at the horizontal position (x, y) at time t.
    pub fn elevation(&self, x: f64, y: f64, t: f64) -> f64 {
        self.components.iter().map(|c| c.amplitude * c.theta(x, y, t).cos()).sum()
    }

    /// The water's velocity and acceleration Dv/Dt (NED, m/s and m/s²) at (x, y, z) at time t;
    /// zero above the mean surface's level is not modelled (the decay is taken at depth max(0, d)).
    pub fn kinematics(&self, position: &Vec3, t: f64) -> (Vec3, Vec3) {
        let d = (position.z - self.config.surface_z).max(0.0);
        let (mut v, mut a) = (Vec3::zeros(), Vec3::zeros());
        // ∂v/∂x, ∂v/∂y, ∂v/∂z (as in `local`).
        let mut grad = [Vec3::zeros(); 3];
        for c in &self.components {
            let (vv, ww) = c.terms(position, d, t);
            let [_, _, _, w2cb, w2sb, _, _] = c.weights;
            let (vv, ww) = (Vec3::from(vv), Vec3::from(ww));
            v += vv;
            a += ww * c.omega;
            grad[0] -= ww * w2cb;
            grad[1] -= ww * w2sb;
            grad[2] -= vv * c.k;
        }
        (v, a + convective(&v, &grad))
    }

    /// The field about (p₀, t₀) for [`LocalWaves::kinematics`]: one pass over the components,
    /// as [`Self::kinematics`], summing the derivatives as well. With C = Aᵢ cos θᵢ, S = Aᵢ sin θᵢ
    /// (Aᵢ = aᵢ ωᵢ e^{−kᵢ d}), V = [C cos βᵢ, C sin βᵢ, −S] and W = [S cos βᵢ, S sin βᵢ, C]
    /// (`Component::terms`: ∂V/∂θ = −W, ∂W/∂θ = V), a component's velocity is V and, since
    /// ∂θ/∂t = −ω, ∂θ/∂x = k cos β, ∂/∂z of the decay is −k and k = ω²/g: a = ωW, ∂a/∂t = −ω²V,
    /// ∂²a/∂t² = −ω³W, ∂v/∂x = −(ω²/g) cos β W, ∂a/∂x = (ω³/g) cos β V (y with sin β),
    /// ∂v/∂z = −kV = (∂a/∂t)/g, ∂a/∂z = −k ωW = (∂²a/∂t²)/g.
    pub fn local(&self, position: &Vec3, t: f64) -> LocalWaves {
        let d = (position.z - self.config.surface_z).max(0.0);
        // Sums of weight × V or W, in the order v, a, a_t, a_tt, v_x, v_y, a_x, a_y; plain arrays
        // (the loop is the plant's hot path with waves on).
        let mut sums = [[0.0f64; 3]; 8];
        for c in &self.components {
            let (vv, ww) = c.terms(position, d, t);
            let [w1, w2, w3, w2cb, w2sb, w3cb, w3sb] = c.weights;
            for i in 0..3 {
                sums[0][i] += vv[i];
                sums[1][i] += w1 * ww[i];
                sums[2][i] -= w2 * vv[i];
                sums[3][i] -= w3 * ww[i];
                sums[4][i] -= w2cb * ww[i];
                sums[5][i] -= w2sb * ww[i];
                sums[6][i] += w3cb * vv[i];
                sums[7][i] += w3sb * vv[i];
            }
        }
        let v3 = |x: [f64; 3]| Vec3::new(x[0], x[1], x[2]);
        LocalWaves {
            position: *position,
            depth: d,
            time: t,
            v: v3(sums[0]),
            a: v3(sums[1]),
            a_t: v3(sums[2]),
            a_tt: v3(sums[3]),
            v_x: v3(sums[4]),
            v_y: v3(sums[5]),
            a_x: v3(sums[6]),
            a_y: v3(sums[7]),
        }
    }

    /// The water's velocity and acceleration for the plant's sub-steps: at the first sub-step
    /// after [`Self::start_step`] the field is expanded about that point and time
    /// ([`Self::local`]: one evaluation of the components), and the step's later sub-steps read
    /// the expansion, unless they have moved beyond its reach ([`MAX_TIME_REACH`],
    /// [`MAX_SPACE_REACH`]), where it is expanded afresh. So a step costs one evaluation of the
    /// components instead of one per sub-step, and what a step computes depends on its starting
    /// state alone: a step from a snapshot repeats bit for bit.
    pub fn kinematics_in_step(&mut self, position: &Vec3, t: f64) -> (Vec3, Vec3) {
        let surface_z = self.config.surface_z;
        let fresh = match &self.local {
            None => true,
            Some(l) => {
                let dd = (position.z - surface_z).max(0.0) - l.depth;
                let dh = (position.x - l.position.x).hypot(position.y - l.position.y);
                self.omega_max * (t - l.time).abs() > MAX_TIME_REACH
                    || self.k_max * (dh + dd.abs()) > MAX_SPACE_REACH
            }
        };
        if fresh {
            self.local = Some(self.local(position, t));
        }
        self.local.as_ref().expect("just set").kinematics(position, t, surface_z)
    }

    /// Forgets the expansion: the next [`Self::kinematics_in_step`] evaluates the components
    /// afresh. The plant calls it at the start of every step.
    pub fn start_step(&mut self) {
        self.local = None;
    }
}

#[cfg(test)]
mod tests;
