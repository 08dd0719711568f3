//! The adaptive region tracking law, (12), (13), (21), (22), derived in docs/controller.md so that
//! V of (26) satisfies V̇ = −rᵀ(D + K_v)r − α²‖ẽ_B‖² ≤ 0 along the exact model.
//!
//! With a = η̇_d − ½ B⁻¹Ḃ δη − α B⁻¹ ẽ_B:
//!   ν_r = J⁻¹ a,  ν̇_r = (d/dt J⁻¹) a + J⁻¹ ȧ,  r = ν − ν_r,
//!   τ  = −α Jᵀ B ẽ_B − K_v r + Y(η, ν, ν_r, ν̇_r) θ̂,
//!   θ̂̇ = −L_d Yᵀ r.
//! The ½ in front of B⁻¹Ḃ δη is because f of (32) is linear in s; (12) prints B⁻¹Ḃ δη_B.

use crate::reference::Reference;
use crate::region::{region_error, RegionError};
use crate::regressor::{regressor, Regressor};
pub use crate::robust::{LawKind, RobustGains};
use vehicle::kinematics::{jacobian, jacobian_inv, jacobian_inv_dot};
use vehicle::{OdinParams, Theta, Vec6};

/// Gains of the law. Defaults are scenario.md's (eq. 34, θ̂(0) = 0.85 θ, L_d = diag(θ̂(0))²).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Region half-size κ_r (0.25 region control, 0.001 conventional tracking).
    pub kappa_r: f64,
    pub k_p: f64,
    pub alpha: f64,
    /// Diagonal of K_v.
    pub k_v: Vec6,
    /// Diagonal of L_d.
    pub l_d: Theta,
    /// Which law runs: the paper's (the default) or law 1.
    pub law: LawKind,
    /// Law 1's parameters (unused by the paper's law).
    pub robust: RobustGains,
}

impl Gains {
    /// scenario.md's defaults for a given κ_r.
    pub fn scenario(kappa_r: f64) -> Self {
        let theta_hat_0 = default_theta_hat_start();
        Self {
            kappa_r,
            k_p: 28.0,
            alpha: 1.0,
            k_v: Vec6::new(1.08, 1.08, 1.08, 1.1, 1.1, 1.1),
            l_d: theta_hat_0.component_mul(&theta_hat_0),
            law: LawKind::Paper,
            robust: RobustGains::default(),
        }
    }

    /// Why the gains cannot be used, if they cannot.
    pub fn validate(&self) -> Result<(), String> {
        let finite_positive = |x: f64| x.is_finite() && x > 0.0;
        if !(self.kappa_r.is_finite() && self.kappa_r >= 0.0) {
            return Err(format!("kappa_r must be finite and >= 0, got {}", self.kappa_r));
        }
        if !finite_positive(self.k_p) {
            return Err(format!("k_p must be finite and > 0, got {}", self.k_p));
        }
        if !finite_positive(self.alpha) {
            return Err(format!("alpha must be finite and > 0, got {}", self.alpha));
        }
        if let Some(i) = self.k_v.iter().position(|&k| !finite_positive(k)) {
            return Err(format!("K_v[{}] must be finite and > 0, got {}", i + 1, self.k_v[i]));
        }
        if let Some(i) = self.l_d.iter().position(|&l| !finite_positive(l)) {
            return Err(format!("L_d[{}] must be finite and > 0, got {}", i + 1, self.l_d[i]));
        }
        Ok(())
    }
}

impl Default for Gains {
    fn default() -> Self {
        Self::scenario(0.25)
    }
}

/// θ̂(0) = 0.85 θ of ODIN (scenario.md; the paper says 80–90 %).
pub fn default_theta_hat_start() -> Theta {
    OdinParams::paper().theta() * 0.85
}

/// Everything the law computes at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct LawOutput {
    pub region: RegionError,
    pub nu_r: Vec6,
    pub nu_r_dot: Vec6,
    /// Filtered tracking error r = ν − ν_r (13).
    pub r: Vec6,
    pub y: Regressor,
    /// Generalized force demanded by (21), before allocation.
    pub tau: Vec6,
    /// θ̂̇ of (22).
    pub theta_hat_dot: Theta,
}

/// Evaluate the law at measured (η, ν) with estimate θ̂.
pub fn evaluate(eta: &Vec6, nu: &Vec6, reference: &Reference, theta_hat: &Theta, gains: &Gains) -> LawOutput {
    let j = jacobian(eta);
    let j_inv = jacobian_inv(eta);
    let eta_dot = j * nu;
    let region = region_error(eta, &eta_dot, reference, gains.kappa_r, gains.k_p);
    let (s, s_dot, s_ddot) = (&reference.scale, &reference.scale_dot, &reference.scale_ddot);
    let alpha = gains.alpha;

    // a = η̇_d − ½ B⁻¹Ḃ δη − α B⁻¹ ẽ_B and its time derivative, entry by entry (B is diagonal).
    let mut a = Vec6::zeros();
    let mut a_dot = Vec6::zeros();
    for i in 0..6 {
        let ratio = s_dot[i] / s[i];
        let ratio_dot = s_ddot[i] / s[i] - ratio * ratio;
        let (d, dd) = (region.delta[i], region.delta_dot[i]);
        let (e, ed) = (region.e[i], region.e_dot[i]);
        a[i] = reference.eta_d_dot[i] - 0.5 * ratio * d - alpha * e / s[i];
        a_dot[i] = reference.eta_d_ddot[i] - 0.5 * (ratio_dot * d + ratio * dd) - alpha * (ed / s[i] - e * ratio / s[i]);
    }
    let nu_r = j_inv * a;
    let nu_r_dot = jacobian_inv_dot(eta, &eta_dot) * a + j_inv * a_dot;
    let r = nu - nu_r;
    let y = regressor(eta, nu, &nu_r, &nu_r_dot);
    let tau = -(j.transpose() * s.component_mul(&region.e)) * alpha - gains.k_v.component_mul(&r) + y * theta_hat;
    let theta_hat_dot = -gains.l_d.component_mul(&(y.transpose() * r));
    LawOutput { region, nu_r, nu_r_dot, r, y, tau, theta_hat_dot }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_gains_are_scenario_values() {
        let g = Gains::default();
        let theta = OdinParams::paper().theta();
        assert_eq!(g.k_p, 28.0);
        // L_d = diag(θ̂(0))² with θ̂(0) = 0.85 θ, computed here from θ independently.
        for i in 0..8 {
            assert!((g.l_d[i] - (0.85 * theta[i]).powi(2)).abs() <= 1e-12 * g.l_d[i]);
        }
        assert!(g.validate().is_ok());
        assert!(Gains { k_p: f64::NAN, ..g }.validate().is_err());
        assert!(Gains { kappa_r: -1.0, ..g }.validate().is_err());
    }

    #[test]
    fn nu_r_dot_is_the_time_derivative_of_nu_r() {
        // Along a smooth motion with moving reference and scale, outside the region.
        let gains = Gains::scenario(0.05);
        let motion = |t: f64| {
            let eta = Vec6::new(1.0 + 0.3 * t, 0.2 * t * t, -1.0 + 0.1 * t, 0.1 * t, -0.05 * t, 0.2 * t);
            let eta_dot = Vec6::new(0.3, 0.4 * t, 0.1, 0.1, -0.05, 0.2);
            let nu = jacobian_inv(&eta) * eta_dot;
            let reference = Reference {
                eta_d: Vec6::new(t.cos(), t.sin(), -1.0, 0.0, 0.0, 0.0),
                eta_d_dot: Vec6::new(-t.sin(), t.cos(), 0.0, 0.0, 0.0, 0.0),
                eta_d_ddot: Vec6::new(-t.cos(), -t.sin(), 0.0, 0.0, 0.0, 0.0),
                scale: Vec6::repeat(1.0 + 0.2 * t * t),
                scale_dot: Vec6::repeat(0.4 * t),
                scale_ddot: Vec6::repeat(0.4),
            };
            evaluate(&eta, &nu, &reference, &default_theta_hat_start(), &gains)
        };
        let (t, h) = (0.8, 1e-6);
        assert!(motion(t).region.f > 0.0);
        let fd = (motion(t + h).nu_r - motion(t - h).nu_r) / (2.0 * h);
        let err = (fd - motion(t).nu_r_dot).norm();
        assert!(err < 1e-5 * fd.norm().max(1.0), "{err}");
    }
}
