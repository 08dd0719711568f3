//! The observer: three [`AxisFilter`]s in the earth frame, three [`AngleFilter`]s, and the
//! consistent output handed to the controller (docs/navigation.md).
//!
//! One communication step is [`Observer::predict`] with the thrust applied over it (after
//! allocation and health, as the plant applies it), then [`Observer::correct`] with the
//! readings at its end, each group used only when it is new; [`Observer::estimate`] is what
//! the controller gets.

use crate::attitude::AngleFilter;
use crate::axis::{AxisFilter, AxisModel, CURRENT, P_L, P_W, V_L, V_W};
use crate::sea::WaveModel;
use crate::{NavError, ObserverKind};
use vehicle::kinematics::{euler_rate_matrix, rotation};
use vehicle::thrusters::configuration_matrix;
use vehicle::{ConfigMatrix, OdinParams, Vec3};

/// The sensor groups, in the plant's order: which reading each is.
pub const GROUPS: [&str; 5] = ["position", "depth", "attitude", "velocity", "angular_rate"];

/// The standard deviation of each group's white noise (the readings' units), and the gyro's
/// rate and bias walk, which set the attitude filter's process noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorNoise {
    /// In the order of [`GROUPS`].
    pub sigma: [f64; 5],
    /// Gyro readings per second (Hz).
    pub gyro_rate: f64,
    /// The gyro bias's random walk (rad/s per √s).
    pub gyro_bias_walk: f64,
}

/// Everything the observer is told (docs/navigation.md, "Tuning").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverConfig {
    /// `Kf` or `WaveFilter` (`None` builds no observer).
    pub kind: ObserverKind,
    /// The step between two calls of predict (s).
    pub step: f64,
    pub vehicle: OdinParams,
    pub noise: SensorNoise,
    /// Intensity of the unmodelled acceleration (m²/s³).
    pub q_velocity: f64,
    /// Intensity of the current's random walk (m²/s³).
    pub q_current: f64,
    /// Intensity of the slow force's random walk (m²/s⁵).
    pub q_bias: f64,
    /// The wave model, used by `WaveFilter` only (without one it filters noise only).
    pub wave: Option<WaveModel>,
    /// k_o (1/s): how fast the pose handed over is pulled to the low-frequency estimate.
    pub output_gain: f64,
}

/// The default intensities (docs/navigation.md, "Tuning"): 1e-6 m²/s³ for the unmodelled
/// acceleration; 3e-6 m²/s³ for the current's walk, which lets the estimate follow the harbour's
/// Gauss–Markov current (σ 0.03 m/s over 60 s): at 1e-6 the north LF error was 3.8 cm, the current
/// lagging; at 1e-5 the east one grew to 3.0 cm, the fixes' noise let through.
pub const Q_VELOCITY: f64 = 1e-6;
pub const Q_CURRENT: f64 = 3e-6;
/// The slowly varying force per unit mass (second-order wave drift, the current's unmodelled
/// part) walks by about 1 mm/s² in 100 s (1e-7 followed it faster and cost 2 % more thrust in the
/// harbour).
pub const Q_BIAS: f64 = 1e-8;
/// The initial standard deviation of the current (m/s) and of the slow force (m/s²).
pub const SD_CURRENT: f64 = 0.1;
pub const SD_BIAS: f64 = 0.01;
/// k_o (1/s): the pose handed over lags the estimate's corrections by about 1/k_o, and each
/// correction reaches the controller as a velocity of k_o times its size. In the harbour
/// (docs/results.md's sweep) 0.3 holds the true pose inside 97 % of the time at a controller
/// region of 0.16 m for 6 % less thrust than 1, and 3 costs 15 % more.
pub const OUTPUT_GAIN: f64 = 0.3;
/// The relative damping of the wave model: 0.1 keeps the oscillator's band as narrow as the
/// harbour's velocity spectrum at depth, so less of the slow motion is taken for waves (north LF
/// error 3.1 → 2.8 cm; 0.3 gave 4.1).
pub const WAVE_ZETA: f64 = 0.1;
/// The smallest noise σ a reading is weighted with (an ideal sensor is trusted to 1 mm).
pub const SIGMA_FLOOR: f64 = 1e-3;

impl ObserverConfig {
    /// The defaults for a vehicle, step and sensors; no wave model.
    pub fn new(kind: ObserverKind, step: f64, vehicle: OdinParams, noise: SensorNoise) -> Self {
        Self {
            kind,
            step,
            vehicle,
            noise,
            q_velocity: Q_VELOCITY,
            q_current: Q_CURRENT,
            q_bias: Q_BIAS,
            wave: None,
            output_gain: OUTPUT_GAIN,
        }
    }

    pub fn validate(&self) -> Result<(), NavError> {
        let bad = |what: &'static str, value: f64, expected: &'static str| {
            Err(NavError { what, value, expected })
        };
        if self.kind == ObserverKind::None {
            return bad("observer", 0.0, "kf or wave_filter for an observer to be built");
        }
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= 1.0) {
            return bad("step", self.step, "in (0, 1] s");
        }
        for (s, name) in self.noise.sigma.iter().zip(GROUPS) {
            if !(s.is_finite() && *s >= 0.0) {
                return bad(name, *s, "a sensor sigma finite and >= 0");
            }
        }
        if !(self.noise.gyro_rate.is_finite() && self.noise.gyro_rate > 0.0) {
            return bad("gyro_rate", self.noise.gyro_rate, "finite and > 0 Hz");
        }
        if !(self.noise.gyro_bias_walk.is_finite() && self.noise.gyro_bias_walk >= 0.0) {
            return bad("gyro_bias_walk", self.noise.gyro_bias_walk, "finite and >= 0");
        }
        for (q, name) in [
            (self.q_velocity, "q_velocity"),
            (self.q_current, "q_current"),
            (self.q_bias, "q_bias"),
        ] {
            if !(q.is_finite() && q >= 0.0) {
                return bad(name, q, "finite and >= 0");
            }
        }
        if !(self.output_gain.is_finite()
            && self.output_gain >= 0.0
            && self.output_gain * self.step < 1.0)
        {
            return bad("output_gain", self.output_gain, "finite, >= 0 and below 1/step");
        }
        for w in self.wave.iter().flat_map(|w| w.axes.iter()) {
            if !(w.omega0.is_finite() && w.omega0 > 0.0 && w.omega0 * self.step < 1.0) {
                return bad("wave omega0", w.omega0, "finite, > 0 and below 1/step rad/s");
            }
            if !(w.zeta > 0.0 && w.zeta < 1.0) {
                return bad("wave zeta", w.zeta, "in (0, 1)");
            }
            if !(w.sigma.is_finite() && w.sigma >= 0.0) {
                return bad("wave sigma", w.sigma, "finite and >= 0");
            }
        }
        let p = &self.vehicle;
        if !(p.mass > 0.0 && p.d_t1.is_finite() && p.gravity.is_finite()) {
            return bad("vehicle mass", p.mass, "a vehicle with positive mass and finite damping");
        }
        Ok(())
    }

    fn sigma(&self, group: usize) -> f64 {
        self.noise.sigma[group].max(SIGMA_FLOOR)
    }
}

/// The readings at one instant: η_m, ν_m as the plant's sensors hold them, and which groups
/// (in the order of [`GROUPS`]) took a new reading since the last call.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    pub eta: [f64; 6],
    pub nu: [f64; 6],
    pub fresh: [bool; 5],
}

/// What the observer hands over, and what it believes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Estimate {
    /// The pose handed to the controller: the consistent low-frequency position, the angles.
    pub eta: [f64; 6],
    /// The velocity handed to the controller (body frame): the consistent velocity, the
    /// bias-corrected rates.
    pub nu: [f64; 6],
    /// The low-frequency position and velocity estimates (earth frame).
    pub position_lf: [f64; 3],
    pub velocity_lf: [f64; 3],
    /// The estimated current (earth frame, m/s).
    pub current: [f64; 3],
    /// The first-order wave motion (earth frame).
    pub wave_position: [f64; 3],
    pub wave_velocity: [f64; 3],
    /// The estimated gyro biases (rad/s).
    pub gyro_bias: [f64; 3],
    /// Standard deviations of the low-frequency position, velocity, current and the angles.
    pub sd_position: [f64; 3],
    pub sd_velocity: [f64; 3],
    pub sd_current: [f64; 3],
    pub sd_attitude: [f64; 3],
}

/// The numbers of [`Observer::snapshot`]: 3 axes × (6 + 36), 3 angles × (2 + 4), the rates,
/// the output pose and velocity (3 each).
pub const SNAPSHOT_LEN: usize = 3 * (6 + 36) + 3 * (2 + 4) + 9;
const SNAPSHOT_LEN_TEXT: &str = "153 numbers (Observer::snapshot)";

/// The name of the part of a snapshot that number `i` belongs to.
fn snapshot_part(i: usize) -> &'static str {
    const PARTS: [&str; 6] = [
        "snapshot: north axis",
        "snapshot: east axis",
        "snapshot: down axis",
        "snapshot: roll",
        "snapshot: pitch",
        "snapshot: yaw",
    ];
    match i {
        i if i < 3 * 42 => PARTS[i / 42],
        i if i < 3 * 42 + 18 => PARTS[3 + (i - 126) / 6],
        i if i < 3 * 42 + 21 => "snapshot: gyro rates",
        i if i < 3 * 42 + 24 => "snapshot: output position",
        _ => "snapshot: output velocity",
    }
}

#[derive(Clone, Debug)]
pub struct Observer {
    config: ObserverConfig,
    axes: [AxisFilter; 3],
    angles: [AngleFilter; 3],
    /// The latest gyro reading (body rates, rad/s).
    rates: [f64; 3],
    /// The consistent output: a pose that is the integral of the velocity handed over.
    p_out: [f64; 3],
    v_out: [f64; 3],
    e: ConfigMatrix,
    mass: f64,
}

fn vec3(a: &[f64]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

impl Observer {
    /// Starts at the first readings: position and attitude as read, velocity as the DVL
    /// reads it (rotated to earth), no current, no wave motion.
    pub fn new(config: ObserverConfig, first: &Reading) -> Result<Self, NavError> {
        config.validate()?;
        for (i, x) in first.eta.iter().chain(&first.nu).enumerate() {
            if !x.is_finite() {
                return Err(NavError {
                    what: if i < 6 { "eta reading" } else { "nu reading" },
                    value: *x,
                    expected: "finite",
                });
            }
        }
        let p = &config.vehicle;
        let mass = p.mass + p.added_mass();
        let wave = if config.kind == ObserverKind::WaveFilter { config.wave } else { None };
        let v0 = rotation(first.eta[3], first.eta[4], first.eta[5]) * vec3(&first.nu);
        let axes = std::array::from_fn(|i| {
            let model = AxisModel {
                drag: p.d_t1.abs() / mass,
                gravity: if i == 2 { (p.weight() - p.buoyancy()) / mass } else { 0.0 },
                q_velocity: config.q_velocity,
                q_current: config.q_current,
                q_bias: config.q_bias,
                wave: wave.map(|w| w.axes[i]),
            };
            let sd_p = config.sigma(if i == 2 { 1 } else { 0 });
            AxisFilter::new(
                model,
                config.step,
                first.eta[i],
                v0[i],
                [sd_p, config.sigma(3), SD_CURRENT, SD_BIAS],
            )
        });
        let n = &config.noise;
        let q_angle = config.sigma(4).powi(2) / n.gyro_rate;
        let angles = std::array::from_fn(|i| {
            AngleFilter::new(
                first.eta[3 + i],
                config.sigma(2),
                0.01,
                config.step,
                q_angle,
                n.gyro_bias_walk.powi(2).max(1e-12),
            )
        });
        let mut obs = Self {
            config,
            axes,
            angles,
            rates: [first.nu[3], first.nu[4], first.nu[5]],
            p_out: [0.0; 3],
            v_out: [0.0; 3],
            e: configuration_matrix(p),
            mass,
        };
        obs.p_out = std::array::from_fn(|i| obs.axes[i].x[P_L]);
        obs.v_out = std::array::from_fn(|i| obs.axes[i].x[V_L]);
        Ok(obs)
    }

    pub fn config(&self) -> &ObserverConfig {
        &self.config
    }

    /// Everything that evolves, as numbers in a fixed order ([`SNAPSHOT_LEN`] of them): per
    /// axis its state and covariance, per angle its state and covariance, the latest gyro
    /// reading and the consistent output. The rest follows from the configuration, which
    /// [`Observer::from_snapshot`] is given (an FMU's serialized state holds its parameters).
    pub fn snapshot(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(SNAPSHOT_LEN);
        for a in &self.axes {
            out.extend(a.x.iter().chain(a.p.iter()));
        }
        for f in &self.angles {
            out.extend(f.x.iter().chain(f.p.iter()));
        }
        out.extend(self.rates.iter().chain(&self.p_out).chain(&self.v_out));
        out
    }

    /// The observer [`Observer::snapshot`] was taken of, for `config` (which may have another
    /// step: the state is kept, the discretisation is rebuilt). Refuses a snapshot of the wrong
    /// length or with a number that is not finite, naming the part it belongs to.
    pub fn from_snapshot(config: ObserverConfig, snapshot: &[f64]) -> Result<Self, NavError> {
        if snapshot.len() != SNAPSHOT_LEN {
            return Err(NavError {
                what: "snapshot length",
                value: snapshot.len() as f64,
                expected: SNAPSHOT_LEN_TEXT,
            });
        }
        if let Some(i) = snapshot.iter().position(|v| !v.is_finite()) {
            return Err(NavError {
                what: snapshot_part(i),
                value: snapshot[i],
                expected: "finite",
            });
        }
        // Built at a neutral reading for the configuration's matrices, then given the state.
        let neutral = Reading { eta: [0.0; 6], nu: [0.0; 6], fresh: [false; 5] };
        let mut obs = Self::new(config, &neutral)?;
        let mut numbers = snapshot.iter().copied();
        let mut take = |dst: &mut [f64]| {
            dst.iter_mut().for_each(|d| *d = numbers.next().expect("length checked"))
        };
        for a in &mut obs.axes {
            take(a.x.as_mut_slice());
            take(a.p.as_mut_slice());
        }
        for f in &mut obs.angles {
            take(f.x.as_mut_slice());
            take(f.p.as_mut_slice());
        }
        take(&mut obs.rates);
        take(&mut obs.p_out);
        take(&mut obs.v_out);
        Ok(obs)
    }

    fn attitude(&self) -> [f64; 3] {
        std::array::from_fn(|i| self.angles[i].x[0])
    }

    fn rates_corrected(&self) -> Vec3 {
        Vec3::new(
            self.rates[0] - self.angles[0].x[1],
            self.rates[1] - self.angles[1].x[1],
            self.rates[2] - self.angles[2].x[1],
        )
    }

    /// Over one step with the thrust `f_th` (N, per thruster) and its `health` held: the
    /// acceleration R(Θ̂) E diag(health) F / (m + X_u̇) drives the low-frequency model.
    pub fn predict(&mut self, f_th: &[f64; 8], health: &[f64; 8]) {
        let h = self.config.step;
        let [phi, theta, psi] = self.attitude();
        let applied = nalgebra::SVector::<f64, 8>::from_fn(|i, _| f_th[i] * health[i]);
        let tau = self.e * applied;
        let a = rotation(phi, theta, psi) * Vec3::new(tau[0], tau[1], tau[2]) / self.mass;
        for (axis, a) in self.axes.iter_mut().zip(a.iter()) {
            axis.predict(*a);
        }
        let angle_rate = euler_rate_matrix(phi, theta) * self.rates_corrected();
        for (f, rate) in self.angles.iter_mut().zip(angle_rate.iter()) {
            f.predict(h * rate);
        }
        for i in 0..3 {
            // The first half of the trapezoid that integrates the handed-over velocity; `correct`
            // adds the second with the velocity it hands over (a forward-Euler pose lagged the
            // velocity by one step and moved law 1's calm cost by 1.5 %: docs/navigation.md).
            self.p_out[i] += 0.5 * h * self.v_out[i];
        }
    }

    /// The readings at the step's end; a group is used only when it is new.
    pub fn correct(&mut self, r: &Reading) {
        let sigma: [f64; 5] = std::array::from_fn(|g| self.config.sigma(g));
        if r.fresh[4] {
            self.rates = [r.nu[3], r.nu[4], r.nu[5]];
        }
        if r.fresh[2] {
            for (i, f) in self.angles.iter_mut().enumerate() {
                f.update(r.eta[3 + i], sigma[2]);
            }
        }
        if r.fresh[0] {
            self.axes[0].update_position(r.eta[0], sigma[0]);
            self.axes[1].update_position(r.eta[1], sigma[0]);
        }
        if r.fresh[1] {
            self.axes[2].update_position(r.eta[2], sigma[1]);
        }
        if r.fresh[3] {
            // The DVL reads body velocity; its earth components have the same σ (a rotation
            // keeps isotropic noise isotropic). Rotated by the attitude read with it.
            let v = rotation(r.eta[3], r.eta[4], r.eta[5]) * vec3(&r.nu);
            for (axis, y) in self.axes.iter_mut().zip(v.iter()) {
                axis.update_velocity(*y, sigma[3]);
            }
        }
        let k_o = self.config.output_gain;
        for i in 0..3 {
            let (p, v) = (self.axes[i].x[P_L], self.axes[i].x[V_L]);
            if self.config.kind == ObserverKind::WaveFilter {
                // p_out += h/2 v_out with v_out = v + k_o (p - p_out), solved for p_out.
                let h = self.config.step;
                self.p_out[i] = (self.p_out[i] + 0.5 * h * (v + k_o * p)) / (1.0 + 0.5 * h * k_o);
                self.v_out[i] = v + k_o * (p - self.p_out[i]);
            } else {
                // The noise-only filter hands over its estimate as it is.
                (self.p_out[i], self.v_out[i]) = (p, v);
            }
        }
    }

    pub fn estimate(&self) -> Estimate {
        let att = self.attitude();
        let r = rotation(att[0], att[1], att[2]);
        let v_body = r.transpose() * vec3(&self.v_out);
        let w = self.rates_corrected();
        let axis = |i: usize| -> [f64; 3] { std::array::from_fn(|a| self.axes[a].x[i]) };
        let sd = |i: usize| -> [f64; 3] { std::array::from_fn(|a| self.axes[a].sd(i)) };
        Estimate {
            eta: [self.p_out[0], self.p_out[1], self.p_out[2], att[0], att[1], att[2]],
            nu: [v_body[0], v_body[1], v_body[2], w[0], w[1], w[2]],
            position_lf: axis(P_L),
            velocity_lf: axis(V_L),
            current: axis(CURRENT),
            wave_position: axis(P_W),
            wave_velocity: axis(V_W),
            gyro_bias: std::array::from_fn(|i| self.angles[i].x[1]),
            sd_position: sd(P_L),
            sd_velocity: sd(V_L),
            sd_current: sd(CURRENT),
            sd_attitude: std::array::from_fn(|i| self.angles[i].sd_angle()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axis::AxisWave;

    fn config() -> ObserverConfig {
        let noise = SensorNoise {
            sigma: [0.1, 0.01, 0.005, 0.026, 0.0012],
            gyro_rate: 200.0,
            gyro_bias_walk: 1e-4,
        };
        let mut c = ObserverConfig::new(ObserverKind::WaveFilter, 0.01, OdinParams::paper(), noise);
        c.wave = Some(WaveModel {
            axes: [0.0684, 0.0395, 0.0790].map(|sigma| AxisWave {
                omega0: 1.5758,
                zeta: 0.2,
                sigma,
            }),
        });
        c
    }

    /// A reading at step k: a slow circle with a wiggle, each group new at its own rate.
    fn reading(k: usize) -> Reading {
        let t = k as f64 * 0.01;
        let eta = [
            1.5 * (0.06 * t).cos() + 0.05 * (1.5 * t).sin(),
            1.5 * (0.06 * t).sin(),
            -1.2 + 0.04 * (1.6 * t).sin(),
            0.02 * (0.5 * t).sin(),
            0.01,
            0.1 * t,
        ];
        let nu = [
            0.09 * (0.3 * t).cos(),
            0.05,
            0.06 * (1.6 * t).cos(),
            0.01,
            0.004 * (0.4 * t).sin(),
            0.1,
        ];
        Reading {
            eta,
            nu,
            fresh: [k.is_multiple_of(100), k.is_multiple_of(10), true, k.is_multiple_of(5), true],
        }
    }

    fn step(o: &mut Observer, k: usize) {
        let f: [f64; 8] = std::array::from_fn(|i| 20.0 * (0.2 * k as f64 * 0.01 + i as f64).sin());
        o.predict(&f, &[1.0; 8]);
        o.correct(&reading(k));
    }

    #[test]
    fn a_restored_observer_continues_bit_for_bit() {
        let mut a = Observer::new(config(), &reading(0)).unwrap();
        for k in 1..=250 {
            step(&mut a, k);
        }
        let snap = a.snapshot();
        assert_eq!(snap.len(), SNAPSHOT_LEN);
        let mut b = Observer::from_snapshot(config(), &snap).unwrap();
        for k in 251..=600 {
            step(&mut a, k);
            step(&mut b, k);
            assert_eq!(a.estimate(), b.estimate(), "step {k}");
        }
        // Bit for bit, not merely equal as numbers (a -0.0 against 0.0 would pass the above).
        let bits = |o: &Observer| o.snapshot().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
        // The snapshot is a state: a fresh observer differs from the one that ran.
        assert_ne!(Observer::new(config(), &reading(0)).unwrap().snapshot(), snap);
    }

    #[test]
    fn a_wrong_snapshot_is_refused_by_name() {
        let snap = Observer::new(config(), &reading(0)).unwrap().snapshot();
        let short = Observer::from_snapshot(config(), &snap[1..]).unwrap_err();
        assert_eq!((short.what, short.value), ("snapshot length", 152.0));
        for (i, part) in [
            (0, "snapshot: north axis"),
            (42 + 7, "snapshot: east axis"),
            (130, "snapshot: roll"),
            (143, "snapshot: yaw"),
            (145, "snapshot: gyro rates"),
            (152, "snapshot: output velocity"),
        ] {
            let mut bad = snap.clone();
            bad[i] = f64::NAN;
            let e = Observer::from_snapshot(config(), &bad).unwrap_err();
            assert_eq!(e.what, part, "number {i}");
        }
    }
}
