//! The thruster model between a command and the force on the hull: saturation, an optional
//! first-order lag, and health as an efficiency.
//!
//! Order: the motor follows the saturated command through the lag; health multiplies what the
//! motor delivers. A thruster failing (health → 0) therefore stops pushing at once, whatever it
//! is commanded and whatever its lag (scenario.md: "a failed thruster produces no force").

use vehicle::Thrust;

#[derive(Clone, Debug, PartialEq)]
pub struct ThrusterBank {
    f_max: f64,
    time_constant: f64,
    command: Thrust,
    health: Thrust,
    /// Output of the lag (before health), N.
    motor: Thrust,
}

impl ThrusterBank {
    /// `f_max > 0` and `time_constant >= 0` are checked by [`crate::PlantConfig::validate`].
    pub fn new(f_max: f64, time_constant: f64) -> Self {
        Self { f_max, time_constant, command: Thrust::zeros(), health: Thrust::repeat(1.0), motor: Thrust::zeros() }
    }

    /// Stores the command; non-finite entries are taken as 0 (no force is the safe reading).
    pub fn set_command(&mut self, f: &Thrust) {
        self.command = f.map(|x| if x.is_finite() { x } else { 0.0 });
        if self.time_constant == 0.0 {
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
        self.motor.component_mul(&self.health)
    }

    /// Advances the lag by `h` with the command held, and returns the force to apply over that
    /// interval: the exact mean of the exponential response, so that a coarse sub-step does not
    /// bias the impulse.
    pub fn advance(&mut self, h: f64) -> Thrust {
        let target = self.saturated();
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
