//! An RK4 integrator of (A.1) with η̇ = J(η)ν: the independent check for the rapier plant.

use crate::kinematics::jacobian;
use crate::{Odin, Vec3, Vec6};

/// Pose and velocity of the vehicle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    pub eta: Vec6,
    pub nu: Vec6,
}

/// Classic fourth-order Runge–Kutta on (η, ν), with τ held over each step.
#[derive(Clone, Debug, Default)]
pub struct Rk4Integrator {
    pub model: Odin,
    /// Constant current in the earth frame (m/s).
    pub current_ned: Vec3,
}

impl Rk4Integrator {
    pub fn new(model: Odin) -> Self {
        Self { model, current_ned: Vec3::zeros() }
    }

    /// (η̇, ν̇) at a state.
    pub fn derivative(&self, s: &State, tau: &Vec6) -> State {
        State { eta: jacobian(&s.eta) * s.nu, nu: self.model.acceleration(&s.eta, &s.nu, tau, &self.current_ned) }
    }

    pub fn step(&self, s: &State, tau: &Vec6, dt: f64) -> State {
        let add = |a: &State, k: &State, h: f64| State { eta: a.eta + k.eta * h, nu: a.nu + k.nu * h };
        let k1 = self.derivative(s, tau);
        let k2 = self.derivative(&add(s, &k1, dt / 2.0), tau);
        let k3 = self.derivative(&add(s, &k2, dt / 2.0), tau);
        let k4 = self.derivative(&add(s, &k3, dt), tau);
        State {
            eta: s.eta + (k1.eta + k2.eta * 2.0 + k3.eta * 2.0 + k4.eta) * (dt / 6.0),
            nu: s.nu + (k1.nu + k2.nu * 2.0 + k3.nu * 2.0 + k4.nu) * (dt / 6.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heavy_vehicle_sinks_to_the_terminal_velocity() {
        // With τ = 0 the 2 N net weight is balanced by quadratic heave damping at
        // w = sqrt((W−B)/|d_t1|): an independent closed-form check of signs and units.
        let rk = Rk4Integrator::default();
        let p = rk.model.params;
        let mut s = State::default();
        for _ in 0..60_000 {
            s = rk.step(&s, &Vec6::zeros(), 0.01);
        }
        let w_term = ((p.weight() - p.buoyancy()) / p.d_t1.abs()).sqrt();
        assert!((s.nu[2] - w_term).abs() < 1e-6, "{} vs {}", s.nu[2], w_term);
        assert!(s.eta[2] > 0.0, "sinks: z grows downwards");
        assert!(s.eta[3].abs() < 1e-12 && s.eta[4].abs() < 1e-12);
    }

    #[test]
    fn fourth_order_convergence() {
        let rk = Rk4Integrator::default();
        let tau = Vec6::new(20.0, -10.0, 5.0, 3.0, -2.0, 4.0);
        let run = |dt: f64| {
            let mut s = State::default();
            for _ in 0..(2.0 / dt).round() as usize {
                s = rk.step(&s, &tau, dt);
            }
            s
        };
        let reference = run(0.0005);
        let e1 = (run(0.02).eta - reference.eta).norm();
        let e2 = (run(0.01).eta - reference.eta).norm();
        assert!(e1 / e2 > 10.0, "ratio {}", e1 / e2);
    }
}
