//! The controller as a stateful object: the law, the allocator and the estimate θ̂ integrated
//! over time. The FMU model, the benchmarks and the Rust checks all drive this one type.

use crate::allocation::{Allocation, Allocator, AllocatorKind, AnyAllocator, PseudoinverseAllocator};
use crate::law::{evaluate, Gains, LawOutput};
use crate::reference::{Reference, ScenarioPath};
use vehicle::{ConfigMatrix, Theta, Thrust, Vec6};

/// θ̂ is integrated with RK4 sub-steps no longer than this, whatever the communication step, so
/// a 1 s step integrates the same as a hundred 0.01 s steps.
pub const MAX_SUBSTEP: f64 = 0.01;

/// The longest communication step [`Controller::advance`] accepts (s): 10⁶ sub-steps, about a
/// second of computation. A longer one is refused rather than left to run for hours.
pub const MAX_STEP: f64 = 1.0e4;

/// Where η_d and its derivatives come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReferenceSource {
    /// The `eta_d*` inputs.
    Inputs,
    /// scenario.md's path, evaluated at the controller's own time (region scaling still from inputs).
    Path(ScenarioPath),
}

/// Measured state and commands, as held over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    pub eta: Vec6,
    pub nu: Vec6,
    /// The reference given as input (η_d part ignored with [`ReferenceSource::Path`]).
    pub reference: Reference,
    pub health: Thrust,
}

impl Default for Inputs {
    fn default() -> Self {
        Self { eta: Vec6::zeros(), nu: Vec6::zeros(), reference: Reference::default(), health: Thrust::repeat(1.0) }
    }
}

/// What the controller commands at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    pub law: LawOutput,
    pub allocation: Allocation,
}

#[derive(Clone, Debug)]
pub struct Controller {
    pub gains: Gains,
    pub theta_hat: Theta,
    pub source: ReferenceSource,
    allocator: AnyAllocator,
}

impl Controller {
    pub fn new(gains: Gains, theta_hat: Theta, source: ReferenceSource, config: ConfigMatrix) -> Self {
        Self { gains, theta_hat, source, allocator: AnyAllocator::Pseudoinverse(PseudoinverseAllocator::new(config)) }
    }

    /// Replace the paper's pseudoinverse by another allocator with thruster limit `f_max` (N).
    pub fn with_allocator(mut self, kind: AllocatorKind, f_max: f64) -> Result<Self, String> {
        let config = match &self.allocator {
            AnyAllocator::Pseudoinverse(p) => *p.config(),
            _ => return Err("with_allocator is called once, on a new controller".into()),
        };
        self.allocator = AnyAllocator::new(kind, config, f_max)?;
        Ok(self)
    }

    pub fn allocator(&self) -> &AnyAllocator {
        &self.allocator
    }

    pub fn allocator_mut(&mut self) -> &mut AnyAllocator {
        &mut self.allocator
    }

    /// The reference in force at time t.
    pub fn reference_at(&self, t: f64, inputs: &Inputs) -> Reference {
        match &self.source {
            ReferenceSource::Inputs => inputs.reference,
            ReferenceSource::Path(path) => path.reference(t, &inputs.reference),
        }
    }

    /// The law and the allocation at time t for the current θ̂.
    pub fn outputs(&mut self, t: f64, inputs: &Inputs) -> Outputs {
        self.allocator.set_health(&inputs.health);
        let law = evaluate(&inputs.eta, &inputs.nu, &self.reference_at(t, inputs), &self.theta_hat, &self.gains);
        let allocation = self.allocator.allocate(&law.tau);
        Outputs { law, allocation }
    }

    fn theta_hat_dot(&self, t: f64, inputs: &Inputs) -> Theta {
        evaluate(&inputs.eta, &inputs.nu, &self.reference_at(t, inputs), &self.theta_hat, &self.gains).theta_hat_dot
    }

    /// Integrate θ̂ from t to t + h with the inputs held (zero-order hold, as in co-simulation).
    /// θ̂̇ of (22) does not depend on θ̂, so RK4 here is Simpson's rule in time: exact for a fixed
    /// reference, fourth order for the moving path. An allocator with memory first remembers the
    /// forces commanded over this step (those at t).
    pub fn advance(&mut self, t: f64, h: f64, inputs: &Inputs) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0 && h <= MAX_STEP) {
            return Err(format!("communication step h = {h} s is outside (0, {MAX_STEP}] s"));
        }
        if self.allocator.is_stateful() {
            let commanded = self.outputs(t, inputs).allocation;
            self.allocator.commit(&commanded);
        }
        // Relative slack so that a step an ulp over 0.01 s (libcosim's nanosecond clock) is one
        // sub-step, not two.
        let ratio = h / MAX_SUBSTEP;
        let n = (ratio - 1e-9 * ratio.max(1.0)).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for k in 0..n {
            let t0 = t + k as f64 * dt;
            let k1 = self.theta_hat_dot(t0, inputs);
            let k23 = self.theta_hat_dot(t0 + 0.5 * dt, inputs);
            let k4 = self.theta_hat_dot(t0 + dt, inputs);
            self.theta_hat += (k1 + k23 * 4.0 + k4) * (dt / 6.0);
        }
        Ok(())
    }
}

#[cfg(test)]
mod step_limit_tests {
    use super::*;
    use crate::law::default_theta_hat_start;
    use std::time::Instant;
    use vehicle::Odin;

    #[test]
    fn absurd_steps_are_refused_at_once_and_change_nothing() {
        let mut c = Controller::new(Gains::default(), default_theta_hat_start(), ReferenceSource::Path(ScenarioPath::default()), Odin::default().config);
        let inputs = Inputs { eta: Vec6::new(1.6, 0.1, -1.1, 0.0, 0.0, 0.0), ..Inputs::default() };
        let before = c.theta_hat;
        let started = Instant::now();
        for h in [1e300, f64::INFINITY, f64::NAN, -0.01, 0.0, MAX_STEP * 1.5] {
            assert!(c.advance(0.0, h, &inputs).is_err(), "h = {h}");
        }
        assert!(started.elapsed().as_secs_f64() < 0.1);
        assert_eq!(c.theta_hat, before);
        assert!(c.advance(0.0, 0.01, &inputs).is_ok());
        assert_ne!(c.theta_hat, before);
    }
}
