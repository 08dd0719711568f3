//! The thruster model between a command and the force on the hull: saturation, the motor's
//! dynamics (an optional first-order lag on the force, or Yoerger's rotor), and health as an
//! efficiency.
//!
//! Order: the motor follows the saturated command; health multiplies what the motor delivers. A
//! thruster failing (health → 0) therefore stops pushing at once, whatever it is commanded and
//! whatever its dynamics (scenario.md: "a failed thruster produces no force").

use vehicle::Thrust;

/// Yoerger, Cooke and Slotine (1990), "The influence of thruster dynamics on underwater vehicle
/// behavior and their incorporation into control system design", IEEE J. Oceanic Eng. 15(3)
/// (also UUV Simulator's `Yoerger` dynamics): the propeller speed Ω (rad/s) obeys
/// Ω̇ = β u − α Ω|Ω|, and the thrust is T = k Ω|Ω| with k = `k_forward` for Ω ≥ 0 and `k_reverse`
/// for Ω < 0, and T = 0 while |Ω| < `dead_zone` (a propeller too slow to push). The drive u is
/// chosen so that the steady state delivers the (saturated) command F outside the dead zone,
/// β u = α F / k(F), so Ω̇ = α (F / k(F) − Ω|Ω|). Small commands respond slowly, large ones fast
/// (the linearised time constant is 1 / (2 α |Ω|)), which a first-order lag cannot show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Yoerger {
    /// α (1/rad): the rotor's quadratic drag over its inertia.
    pub alpha: f64,
    /// k forward and reverse (N s²/rad²).
    pub k_forward: f64,
    pub k_reverse: f64,
    /// |Ω| below which the thrust is 0 (rad/s).
    pub dead_zone: f64,
}

impl Yoerger {
    fn k(&self, omega_or_force: f64) -> f64 {
        if omega_or_force >= 0.0 {
            self.k_forward
        } else {
            self.k_reverse
        }
    }

    /// Thrust at rotor speed Ω.
    pub fn thrust(&self, omega: f64) -> f64 {
        if omega.abs() < self.dead_zone {
            0.0
        } else {
            self.k(omega) * omega * omega.abs()
        }
    }

    /// Ω̇ for the command F.
    fn rate(&self, omega: f64, f: f64) -> f64 {
        self.alpha * (f / self.k(f) - omega * omega.abs())
    }

    /// Ω after h with F held: RK4 on steps short against the fastest time constant at this
    /// command (1 / (2 α |Ω|) at the larger of the two speeds), at most 1/10 of it.
    fn advance(&self, omega: f64, f: f64, h: f64) -> f64 {
        let fastest = 2.0 * self.alpha * omega.abs().max((f / self.k(f)).abs().sqrt());
        let n = ((h * fastest * 10.0).ceil() as usize).clamp(1, 10_000);
        let dt = h / n as f64;
        let mut w = omega;
        for _ in 0..n {
            let k1 = self.rate(w, f);
            let k2 = self.rate(w + 0.5 * dt * k1, f);
            let k3 = self.rate(w + 0.5 * dt * k2, f);
            let k4 = self.rate(w + dt * k3, f);
            w += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        w
    }
}

/// How a thruster's motor follows its command.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum ThrusterDynamics {
    /// The force follows through a first-order lag of `time_constant` (0: at once), the default.
    #[default]
    Lag,
    /// Yoerger's rotor.
    Yoerger(Yoerger),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ThrusterBank {
    f_max: f64,
    time_constant: f64,
    dynamics: ThrusterDynamics,
    command: Thrust,
    health: Thrust,
    /// The motor's state: with the lag, its output force (N, before health); with Yoerger's
    /// rotor, the propeller speeds Ω (rad/s).
    motor: Thrust,
}

impl ThrusterBank {
    /// `f_max > 0` and `time_constant >= 0` are checked by [`crate::PlantConfig::validate`].
    pub fn new(f_max: f64, time_constant: f64) -> Self {
        Self::with_dynamics(f_max, time_constant, ThrusterDynamics::Lag)
    }

    pub fn with_dynamics(f_max: f64, time_constant: f64, dynamics: ThrusterDynamics) -> Self {
        Self { f_max, time_constant, dynamics, command: Thrust::zeros(), health: Thrust::repeat(1.0), motor: Thrust::zeros() }
    }

    /// Stores the command; non-finite entries are taken as 0 (no force is the safe reading).
    pub fn set_command(&mut self, f: &Thrust) {
        self.command = f.map(|x| if x.is_finite() { x } else { 0.0 });
        if self.time_constant == 0.0 && self.dynamics == ThrusterDynamics::Lag {
            self.motor = self.saturated();
        }
    }

    /// Stores the health, clamped to [0, 1]; NaN reads as failed.
    pub fn set_health(&mut self, h: &Thrust) {
        self.health = h.map(|x| if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) });
    }

    pub fn command(&self) -> &Thrust {
        &self.command
    }

    pub fn health(&self) -> &Thrust {
        &self.health
    }

    /// The lag's state (N, before health), for snapshots.
    pub fn motor(&self) -> &Thrust {
        &self.motor
    }

    /// Restores what [`Self::command`], [`Self::health`] and [`Self::motor`] returned.
    pub fn restore(&mut self, command: Thrust, health: Thrust, motor: Thrust) {
        self.command = command;
        self.health = health;
        self.motor = motor;
    }

    fn saturated(&self) -> Thrust {
        self.command.map(|x| x.clamp(-self.f_max, self.f_max))
    }

    /// What reaches the hull now.
    pub fn delivered(&self) -> Thrust {
        match self.dynamics {
            ThrusterDynamics::Lag => self.motor.component_mul(&self.health),
            ThrusterDynamics::Yoerger(y) => self.motor.map(|w| y.thrust(w)).component_mul(&self.health),
        }
    }

    /// Advances the motor by `h` with the command held, and returns the force to apply over that
    /// interval: for the lag the exact mean of the exponential response, so that a coarse
    /// sub-step does not bias the impulse; for the rotor Simpson's mean of the thrust at the
    /// start, the middle and the end.
    pub fn advance(&mut self, h: f64) -> Thrust {
        let target = self.saturated();
        if let ThrusterDynamics::Yoerger(y) = self.dynamics {
            let mut mean = Thrust::zeros();
            for i in 0..self.motor.len() {
                let (w0, f) = (self.motor[i], target[i]);
                let half = y.advance(w0, f, 0.5 * h);
                let end = y.advance(half, f, 0.5 * h);
                mean[i] = (y.thrust(w0) + 4.0 * y.thrust(half) + y.thrust(end)) / 6.0;
                self.motor[i] = end;
            }
            return mean.component_mul(&self.health);
        }
        if self.time_constant == 0.0 {
            self.motor = target;
            return self.delivered();
        }
        let decay = (-h / self.time_constant).exp();
        // Mean over [0, h] of target + (motor − target) e^{−t/T}.
        let mean_factor = if h > 0.0 { self.time_constant / h * (1.0 - decay) } else { 1.0 };
        let mean = target + (self.motor - target) * mean_factor;
        self.motor = target + (self.motor - target) * decay;
        mean.component_mul(&self.health)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saturation_health_and_bad_numbers() {
        let mut b = ThrusterBank::new(10.0, 0.0);
        b.set_command(&Thrust::from([25.0, -25.0, 3.0, 3.0, f64::NAN, 1.0, 1.0, 1.0]));
        b.set_health(&Thrust::from([1.0, 1.0, 0.5, 0.0, 1.0, 2.0, -1.0, f64::NAN]));
        let d = b.advance(0.01);
        assert_eq!(d, Thrust::from([10.0, -10.0, 1.5, 0.0, 0.0, 1.0, 0.0, 0.0]));
        assert_eq!(b.delivered(), d);
    }

    #[test]
    fn yoergers_rotor_follows_its_closed_form_step_response() {
        // From rest with F > 0 and no dead zone: Ω̇ = α (s² − Ω²), s = √(F/k), so
        // Ω(t) = s tanh(α s t) and T(t) = F tanh²(α s t).
        let y = Yoerger { alpha: 0.05, k_forward: 1e-3, k_reverse: 5e-4, dead_zone: 0.0 };
        let mut b = ThrusterBank::with_dynamics(100.0, 0.0, ThrusterDynamics::Yoerger(y));
        b.set_command(&Thrust::from([10.0, 40.0, -10.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
        let h = 0.0025;
        let mut worst: f64 = 0.0;
        for k in 1..=400 {
            b.advance(h);
            let t = k as f64 * h;
            for (i, f) in [(0, 10.0), (1, 40.0)] {
                let s = (f / y.k_forward).sqrt();
                let exact = f * (y.alpha * s * t).tanh().powi(2);
                worst = worst.max((b.delivered()[i] - exact).abs() / f);
            }
        }
        assert!(worst < 1e-6, "relative error {worst}");
        // Larger commands respond faster: at 0.1 s the 40 N thruster is nearer its command.
        let mut fresh = ThrusterBank::with_dynamics(100.0, 0.0, ThrusterDynamics::Yoerger(y));
        fresh.set_command(&Thrust::from([10.0, 40.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
        for _ in 0..40 {
            fresh.advance(h);
        }
        assert!(fresh.delivered()[1] / 40.0 > fresh.delivered()[0] / 10.0 + 0.2);
        // Reverse: the steady state is the command with the reverse coefficient, at −√(|F|/k_r).
        assert!((b.delivered()[2] + 10.0).abs() < 1e-3, "{}", b.delivered()[2]);
        assert!((b.motor()[2] + (10.0 / y.k_reverse).sqrt()).abs() < 0.1);
    }

    #[test]
    fn the_dead_zone_swallows_small_commands_and_health_still_cuts_at_once() {
        let y = Yoerger { alpha: 0.05, k_forward: 1e-3, k_reverse: 1e-3, dead_zone: 50.0 };
        let mut b = ThrusterBank::with_dynamics(100.0, 0.0, ThrusterDynamics::Yoerger(y));
        // 2 N would need Ω = 44.7 rad/s < 50: no thrust ever; 10 N (Ω = 100) gets through.
        b.set_command(&Thrust::from([2.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
        for _ in 0..2000 {
            b.advance(0.0025);
        }
        assert_eq!(b.delivered()[0], 0.0);
        assert!((b.delivered()[1] - 10.0).abs() < 1e-6);
        b.set_health(&Thrust::from([1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]));
        assert_eq!(b.advance(0.0025)[1], 0.0, "a failed thruster pushes nothing, spinning or not");
        assert!(b.motor()[1] > 90.0, "its rotor still turns (the state is kept)");
    }

    #[test]
    fn lag_mean_is_the_integral_of_the_exponential() {
        let t = 0.3;
        let mut b = ThrusterBank::new(100.0, t);
        b.set_command(&Thrust::repeat(2.0));
        let h = 0.05;
        let mean = b.advance(h)[0];
        // ∫₀ʰ 2(1 − e^{−s/T}) ds / h, written out.
        let expected = 2.0 * (1.0 - t / h * (1.0 - (-h / t).exp()));
        assert!((mean - expected).abs() < 1e-14, "{mean} vs {expected}");
        assert!((b.delivered()[0] - 2.0 * (1.0 - (-h / t).exp())).abs() < 1e-14);
    }
}
