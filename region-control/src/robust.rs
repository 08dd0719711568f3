//! Law 1, the robust region law (docs/controller.md, "Law 1"): the paper's structure (12), (13),
//! (21), (22) with seven changes, each chosen so that the Lyapunov argument of (26)–(28) survives:
//!
//! 1. the path feed-forward η̇_d (and its derivative) is faded by σ(f) ∈ [0, 1] inside the region,
//!    σ = 1 on and outside the boundary, so the cross term ẽ_Bᵀ B (σ − 1) η̇_d is identically zero
//!    (the band is in units of f, not relative to κ_r², so that a tiny region, conventional
//!    tracking, is not faded at all and σ̇ stays moderate);
//! 2. the region error is the gradient of a potential Ψ(ρ), ρ = √(f + κ_r²), whose slope saturates
//!    at `region_error_max` (ẽ_B = Ψ'(ρ)/ρ · δη, ‖ẽ_B‖ ≤ region_error_max for B = I);
//! 3. θ̂ is kept in the box [θ_min, θ_max] by the projection operator;
//! 4. (in [`crate::controller::Controller`]) while the allocation does not deliver τ only the
//!    components of θ̂ and ŵ whose rate shrinks the undelivered demand move (conditional
//!    integration), and thrust commands are scaled into |F_i| ≤ F_max;
//! 5. a steady earth-frame force ŵ (the current's drag, a buoyancy error) is estimated with its own
//!    gain and bound, and adapted only near or beyond the region's boundary;
//! 6. the law works with a boundary a little inside the user's region, κ_law = κ_r (1 − margin),
//!    so that riding the law's boundary keeps the vehicle strictly inside the region it was given
//!    (the output f stays the user's region's);
//! 7. the region term's demanded approach speed is capped by a braking curve √(2 a d), so that the
//!    vehicle can stop at the boundary instead of overshooting into the region.

use crate::reference::Reference;
use crate::region::RegionError;
use crate::regressor::regressor;
use vehicle::kinematics::{jacobian, jacobian_inv, jacobian_inv_dot, rotation};
use vehicle::{OdinParams, Theta, Vec3, Vec6};

/// Which law the controller runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum LawKind {
    /// The paper's law (21)–(22), the default.
    #[default]
    Paper,
    /// Law 1 of this module.
    Robust,
}

impl LawKind {
    pub fn from_i32(v: i32) -> Result<Self, String> {
        match v {
            0 => Ok(Self::Paper),
            1 => Ok(Self::Robust),
            other => Err(format!("law must be 0 (the paper's law) or 1 (the robust region law), got {other}")),
        }
    }

    pub fn as_i32(self) -> i32 {
        match self {
            Self::Paper => 0,
            Self::Robust => 1,
        }
    }
}

/// The parameters of law 1 (unused by the paper's law).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobustGains {
    /// Width of the feed-forward fade in units of f (m² for the position entries): σ falls from 1
    /// at f = 0 to 0 at f = −fade_band (never reached when fade_band > κ_r²).
    pub fade_band: f64,
    /// Bound of the region error ‖ẽ_B‖ (m/s for B = I; the velocity the region term may demand).
    pub region_error_max: f64,
    /// Projection box of θ̂.
    pub theta_min: Theta,
    pub theta_max: Theta,
    /// Adaptation gain Γ_w (diagonal) of the earth-frame disturbance estimate ŵ (N² s⁻¹ per m/s).
    pub disturbance_gain: Vec3,
    /// |ŵ_k| ≤ disturbance_max (N).
    pub disturbance_max: f64,
    /// ŵ adapts where f ≥ −disturbance_band·κ_r² (0: only outside the region, 1: everywhere).
    pub disturbance_band: f64,
    /// The law's own boundary lies this fraction of κ_r inside the region: κ_law = κ_r (1 − margin).
    /// A region controller rides its boundary, and the C¹ region error is weak within the smoothing
    /// band just outside it (of the order of a millimetre), so without a margin the vehicle spends a
    /// few per cent of its time that far outside the region the user set.
    pub region_margin: f64,
    /// The deceleration (m/s², for region_scale = 1) from which the region term's demanded approach
    /// speed, √(2 a d) at a distance d outside the law's boundary, would stop the vehicle at the
    /// boundary. Without it the demand falls from e_max to 0 within a few centimetres, a braking
    /// that weak thrusters cannot do: the vehicle overshoots into the region and the estimates ring.
    pub approach_deceleration: f64,
}

impl Default for RobustGains {
    fn default() -> Self {
        let theta = OdinParams::paper().theta();
        Self {
            // About a third of κ_r² of region control (0.25 m): chosen on the paper's path with
            // Γ_w below (docs/controller.md, "Choosing the defaults").
            fade_band: 0.02,
            region_error_max: 0.2,
            theta_min: theta * 0.5,
            theta_max: theta * 1.5,
            disturbance_gain: Vec3::repeat(300.0),
            disturbance_max: 60.0,
            disturbance_band: 1.0,
            region_margin: REGION_MARGIN_DEFAULT,
            approach_deceleration: APPROACH_DECELERATION_DEFAULT,
        }
    }
}

/// The default of [`RobustGains::region_margin`] (docs/controller.md, "Boundary margin").
pub const REGION_MARGIN_DEFAULT: f64 = 0.02;
/// The default of [`RobustGains::approach_deceleration`] (docs/controller.md, "Approach").
pub const APPROACH_DECELERATION_DEFAULT: f64 = 0.05;

/// The values a scalar parameter of law 1 admits: one definition for [`RobustGains::validate`],
/// the FMU's check when a parameter is set and the model description's min and max.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Admissible {
    Positive,
    NonNegative,
    Within(f64, f64),
}

impl Admissible {
    /// Ok, or the error naming `name` (the FMU variable) and what it admits.
    pub fn check(self, name: &str, value: f64) -> Result<(), String> {
        let ok = value.is_finite()
            && match self {
                Self::Positive => value > 0.0,
                Self::NonNegative => value >= 0.0,
                Self::Within(lo, hi) => (lo..=hi).contains(&value),
            };
        if ok {
            Ok(())
        } else {
            Err(format!("{name} must be {}, got {value}", self.describe()))
        }
    }

    pub fn describe(self) -> String {
        match self {
            Self::Positive => "finite and > 0".into(),
            Self::NonNegative => "finite and >= 0".into(),
            Self::Within(lo, hi) => format!("in [{lo}, {hi}]"),
        }
    }

    /// (min, max) of the model description.
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Self::Positive | Self::NonNegative => (Some(0.0), None),
            Self::Within(lo, hi) => (Some(lo), Some(hi)),
        }
    }
}

/// What each scalar parameter of law 1 admits (the FMU's names).
pub const FADE_BAND: Admissible = Admissible::Positive;
pub const REGION_ERROR_MAX: Admissible = Admissible::Positive;
pub const DISTURBANCE_GAIN: Admissible = Admissible::NonNegative;
pub const DISTURBANCE_MAX: Admissible = Admissible::NonNegative;
pub const DISTURBANCE_BAND: Admissible = Admissible::Within(0.0, 1.0);
/// A margin of half the region leaves the law a region of half the size; more is not a margin.
pub const REGION_MARGIN: Admissible = Admissible::Within(0.0, 0.5);
pub const APPROACH_DECELERATION: Admissible = Admissible::Positive;

impl RobustGains {
    /// Why the parameters cannot be used, naming the FMU variable, if they cannot.
    pub fn validate(&self, theta_hat_start: &Theta) -> Result<(), String> {
        FADE_BAND.check("fade_band", self.fade_band)?;
        REGION_ERROR_MAX.check("region_error_max", self.region_error_max)?;
        for i in 0..theta_hat_start.len() {
            let (lo, hi, t0) = (self.theta_min[i], self.theta_max[i], theta_hat_start[i]);
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(format!("theta_min[{0}] < theta_max[{0}] must hold (both finite), got {lo} and {hi}", i + 1));
            }
            if !(lo..=hi).contains(&t0) {
                return Err(format!("theta_hat_start[{}] = {t0} is outside [theta_min, theta_max] = [{lo}, {hi}]", i + 1));
            }
        }
        for (k, g) in self.disturbance_gain.iter().enumerate() {
            DISTURBANCE_GAIN.check(&format!("disturbance_gain[{}]", k + 1), *g)?;
        }
        DISTURBANCE_MAX.check("disturbance_max", self.disturbance_max)?;
        DISTURBANCE_BAND.check("disturbance_band", self.disturbance_band)?;
        REGION_MARGIN.check("region_margin", self.region_margin)?;
        APPROACH_DECELERATION.check("approach_deceleration", self.approach_deceleration)?;
        Ok(())
    }

    /// The potential of the region term, at the law's boundary.
    pub fn shape(&self, kappa_r: f64, k_p: f64) -> RegionShape {
        RegionShape { kappa: self.law_kappa(kappa_r), k_p, e_max: self.region_error_max, approach_deceleration: self.approach_deceleration }
    }

    /// κ_law = κ_r (1 − region_margin), the boundary the law works with.
    pub fn law_kappa(&self, kappa_r: f64) -> f64 {
        kappa_r * (1.0 - self.region_margin)
    }

    /// θ̂ moved into the box (the projection of a sub-step's result: for a diagonal L_d this never
    /// moves θ̂ away from a θ inside the box).
    pub fn project_theta(&self, theta_hat: &Theta) -> Theta {
        Theta::from_fn(|i, _| theta_hat[i].clamp(self.theta_min[i], self.theta_max[i]))
    }

    /// ŵ moved into |ŵ_k| ≤ disturbance_max.
    pub fn project_disturbance(&self, w_hat: &Vec3) -> Vec3 {
        w_hat.map(|w| w.clamp(-self.disturbance_max, self.disturbance_max))
    }
}

/// The paper's max(0, f), made C¹ at the boundary: m(f) = 2f²/ε − f³/ε² on [0, ε], f beyond,
/// ε = 0.01 κ_r² (a millimetre or so outside a 0.25 m region). With max(0, f) the region error's
/// derivative, and so ν̇_r and the commanded force, jump every time the vehicle crosses the
/// boundary, which a region controller riding its boundary does all the time. Returns (m, m').
pub fn smoothed_excess(f: f64, kappa_r: f64) -> (f64, f64) {
    let eps = 0.01 * kappa_r * kappa_r;
    if f <= 0.0 {
        (0.0, 0.0)
    } else if f >= eps {
        (f, 1.0)
    } else {
        let x = f / eps;
        (f * x * (2.0 - x), x * (4.0 - 3.0 * x))
    }
}

/// Law 1's potential Ψ(ρ) of the region term (docs/controller.md, items 1 and 7): its boundary
/// (the law's κ), the paper's gain k_p, the slope bound e_max and the approach deceleration a.
/// Ψ'(ρ) = c(d) tanh(2 k_p m(f) ρ / c(d)) with d = ρ − κ and the cap
/// c(d) = e_max tanh(√(2 a d) / e_max) ≤ min(e_max, √(2 a d)): far away the region term demands
/// e_max, and near the boundary no more than the speed from which a deceleration of about a stops
/// the approach at the boundary (a = ∞: c = e_max).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegionShape {
    pub kappa: f64,
    pub k_p: f64,
    pub e_max: f64,
    pub approach_deceleration: f64,
}

impl RegionShape {
    /// The cap c(d) and dc/dd.
    fn cap(&self, d: f64) -> (f64, f64) {
        let (e_max, a) = (self.e_max, self.approach_deceleration);
        if a == f64::INFINITY {
            return (e_max, 0.0);
        }
        let g = (2.0 * a * d).sqrt();
        if g == 0.0 {
            return (0.0, 0.0);
        }
        let q = (g / e_max).tanh();
        (e_max * q, (1.0 - q * q) * a / g)
    }

    /// Ψ'(ρ) and Ψ''(ρ) (both 0 inside the boundary).
    pub fn slope_and_curvature(&self, rho: f64) -> (f64, f64) {
        let d = rho - self.kappa;
        if d <= 0.0 {
            return (0.0, 0.0);
        }
        let (m, m_prime) = smoothed_excess(rho * rho - self.kappa * self.kappa, self.kappa);
        let (c, c_prime) = self.cap(d);
        if c == 0.0 || m == 0.0 {
            return (0.0, 0.0);
        }
        // X = 2 k_p m ρ and dX/dρ, with dm/dρ = m'(f) 2ρ.
        let x = 2.0 * self.k_p * m * rho;
        let x_prime = 2.0 * self.k_p * (2.0 * m_prime * rho * rho + m);
        let u = x / c;
        let th = u.tanh();
        let sech2 = 1.0 - th * th;
        // tanh u − u sech² u, by its series where the difference cancels.
        let bend = if u < 1e-3 { u * u * u * (2.0 / 3.0 - 8.0 / 15.0 * u * u) } else { th - u * sech2 };
        (c * th, c_prime * bend + x_prime * sech2)
    }

    /// Ψ'(ρ), the slope of the bounded potential (0 inside the region).
    pub fn slope(&self, rho: f64) -> f64 {
        self.slope_and_curvature(rho).0
    }

    /// Ψ(ρ_b) − Ψ(ρ_a) = ∫ Ψ'(x) dx, by 16-point Gauss–Legendre on panels of at most κ/4 (exact
    /// to rounding for the smooth integrand; for the Lyapunov checks, which take differences over a
    /// step).
    pub fn potential_change(&self, rho_a: f64, rho_b: f64) -> f64 {
        let kappa = self.kappa;
        let (a, b) = (rho_a.max(kappa), rho_b.max(kappa));
        if a == b {
            return 0.0;
        }
        let panels = (((b - a).abs() / (0.25 * kappa.max(1e-3))).ceil() as usize).clamp(1, 100_000);
        let h = (b - a) / panels as f64;
        let mut sum = 0.0;
        for p in 0..panels {
            let mid = a + (p as f64 + 0.5) * h;
            for (x, w) in GAUSS_16 {
                sum += w * self.slope(mid + 0.5 * h * x);
            }
        }
        0.5 * h * sum
    }

    /// The region error ẽ_B = Ψ'(ρ)/ρ · δη of law 1 and its time derivative. Near the boundary
    /// (small argument) Ψ'/ρ = 2 k_p m(f): the paper's 2 k_p f beyond the smoothing band.
    pub fn region_error(&self, eta: &Vec6, eta_dot: &Vec6, reference: &Reference) -> RegionError {
        let kappa_r = self.kappa;
        let delta = eta - reference.eta_d;
        let delta_dot = eta_dot - reference.eta_d_dot;
        let s = &reference.scale;
        let f = s.component_mul(&delta).dot(&delta) - kappa_r * kappa_r;
        if f <= 0.0 {
            return RegionError { delta, delta_dot, f, e: Vec6::zeros(), e_dot: Vec6::zeros() };
        }
        let f_dot = reference.scale_dot.component_mul(&delta).dot(&delta) + 2.0 * s.component_mul(&delta).dot(&delta_dot);
        let rho = (f + kappa_r * kappa_r).sqrt();
        let (slope, curvature) = self.slope_and_curvature(rho);
        let c = slope / rho;
        // dc/df = (Ψ''/ρ − Ψ'/ρ²) dρ/df with dρ/df = 1/(2ρ).
        let dc_df = (curvature / rho - slope / (rho * rho)) / (2.0 * rho);
        let e = delta * c;
        let e_dot = delta * (dc_df * f_dot) + delta_dot * c;
        RegionError { delta, delta_dot, f, e, e_dot }
    }
}

/// Nodes and weights of 16-point Gauss–Legendre quadrature on [−1, 1].
const GAUSS_16: [(f64, f64); 16] = [
    (-0.989_400_934_991_649_9, 0.027_152_459_411_754_1),
    (-0.944_575_023_073_232_6, 0.062_253_523_938_647_9),
    (-0.865_631_202_387_831_7, 0.095_158_511_682_492_8),
    (-0.755_404_408_355_003, 0.124_628_971_255_533_9),
    (-0.617_876_244_402_643_7, 0.149_595_988_816_576_7),
    (-0.458_016_777_657_227_4, 0.169_156_519_395_002_5),
    (-0.281_603_550_779_258_9, 0.182_603_415_044_923_6),
    (-0.095_012_509_837_637_4, 0.189_450_610_455_068_5),
    (0.095_012_509_837_637_4, 0.189_450_610_455_068_5),
    (0.281_603_550_779_258_9, 0.182_603_415_044_923_6),
    (0.458_016_777_657_227_4, 0.169_156_519_395_002_5),
    (0.617_876_244_402_643_7, 0.149_595_988_816_576_7),
    (0.755_404_408_355_003, 0.124_628_971_255_533_9),
    (0.865_631_202_387_831_7, 0.095_158_511_682_492_8),
    (0.944_575_023_073_232_6, 0.062_253_523_938_647_9),
    (0.989_400_934_991_649_9, 0.027_152_459_411_754_1),
];

/// σ(f) and dσ/df: 1 for f ≥ 0, 1 − (3x² − 2x³) with x = −f/band inside, 0 for x ≥ 1. C¹.
pub fn fade(f: f64, band: f64) -> (f64, f64) {
    if f >= 0.0 || band <= 0.0 {
        return (1.0, 0.0);
    }
    let x = -f / band;
    if x >= 1.0 {
        return (0.0, 0.0);
    }
    (1.0 - x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x) / band)
}

/// What law 1 computes beyond the paper's law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobustTerms {
    /// σ(f), the share of the path feed-forward in force.
    pub feedforward: f64,
    /// ŵ̇ (earth frame, N/s), before the conditional integration under saturation.
    pub w_hat_dot: Vec3,
}

/// Law 1 at measured (η, ν) with estimates θ̂, ŵ: the same outputs as [`crate::law::evaluate`],
/// θ̂̇ already projected onto the box.
pub fn evaluate_robust(eta: &Vec6, nu: &Vec6, reference: &Reference, theta_hat: &Theta, w_hat: &Vec3, gains: &crate::law::Gains) -> (crate::law::LawOutput, RobustTerms) {
    let rg = &gains.robust;
    let j = jacobian(eta);
    let j_inv = jacobian_inv(eta);
    let eta_dot = j * nu;
    let kappa = rg.law_kappa(gains.kappa_r);
    let mut region = rg.shape(gains.kappa_r, gains.k_p).region_error(eta, &eta_dot, reference);
    let (sigma, dsigma_df) = fade(region.f, rg.fade_band);
    let (s, s_dot, s_ddot) = (&reference.scale, &reference.scale_dot, &reference.scale_ddot);
    // ḟ, needed only where σ moves (inside the band, where ẽ_B = 0).
    let sigma_dot = if dsigma_df == 0.0 {
        0.0
    } else {
        let f_dot = s_dot.component_mul(&region.delta).dot(&region.delta) + 2.0 * s.component_mul(&region.delta).dot(&region.delta_dot);
        dsigma_df * f_dot
    };
    let alpha = gains.alpha;
    let mut a = Vec6::zeros();
    let mut a_dot = Vec6::zeros();
    for i in 0..6 {
        let ratio = s_dot[i] / s[i];
        let ratio_dot = s_ddot[i] / s[i] - ratio * ratio;
        let (d, dd) = (region.delta[i], region.delta_dot[i]);
        let (e, ed) = (region.e[i], region.e_dot[i]);
        a[i] = sigma * reference.eta_d_dot[i] - 0.5 * ratio * d - alpha * e / s[i];
        a_dot[i] = sigma_dot * reference.eta_d_dot[i] + sigma * reference.eta_d_ddot[i] - 0.5 * (ratio_dot * d + ratio * dd) - alpha * (ed / s[i] - e * ratio / s[i]);
    }
    let nu_r = j_inv * a;
    let nu_r_dot = jacobian_inv_dot(eta, &eta_dot) * a + j_inv * a_dot;
    let r = nu - nu_r;
    let y = regressor(eta, nu, &nu_r, &nu_r_dot);
    // The earth-frame force ŵ in the body frame: τ cancels it, [Rᵀ ŵ; 0].
    let rot = rotation(eta[3], eta[4], eta[5]);
    let w_body = rot.transpose() * w_hat;
    let mut tau = -(j.transpose() * s.component_mul(&region.e)) * alpha - gains.k_v.component_mul(&r) + y * theta_hat;
    for k in 0..3 {
        tau[k] -= w_body[k];
    }
    // θ̂̇ = Proj(−L_d Yᵀ r): a component at a bound that would leave the box is stopped.
    let raw = -gains.l_d.component_mul(&(y.transpose() * r));
    let theta_hat_dot = Theta::from_fn(|i, _| {
        let leaving = (theta_hat[i] >= rg.theta_max[i] && raw[i] > 0.0) || (theta_hat[i] <= rg.theta_min[i] && raw[i] < 0.0);
        if leaving {
            0.0
        } else {
            raw[i]
        }
    });
    // ŵ̇ = Γ_w R r_v where the gate is open, projected likewise.
    let gate_open = region.f >= -rg.disturbance_band * kappa * kappa;
    let w_hat_dot = if gate_open {
        let rv = rot * Vec3::new(r[0], r[1], r[2]);
        Vec3::from_fn(|k, _| {
            let raw = rg.disturbance_gain[k] * rv[k];
            let leaving = (w_hat[k] >= rg.disturbance_max && raw > 0.0) || (w_hat[k] <= -rg.disturbance_max && raw < 0.0);
            if leaving {
                0.0
            } else {
                raw
            }
        })
    } else {
        Vec3::zeros()
    };
    // The output f is the user's region's, f = ‖δη‖²_B − κ_r² (≤ 0 inside it), not the law's.
    region.f -= gains.kappa_r * gains.kappa_r - kappa * kappa;
    (crate::law::LawOutput { region, nu_r, nu_r_dot, r, y, tau, theta_hat_dot }, RobustTerms { feedforward: sigma, w_hat_dot })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_parameter_admits_its_interval_and_the_error_names_it() {
        let above = |x: f64| f64::from_bits(x.to_bits() + 1);
        assert!(REGION_MARGIN.check("region_margin", 0.0).is_ok() && REGION_MARGIN.check("region_margin", 0.5).is_ok());
        let e = REGION_MARGIN.check("region_margin", above(0.5)).unwrap_err();
        assert!(e.starts_with("region_margin must be in [0, 0.5], got 0.5000000000000001"), "{e}");
        assert!(DISTURBANCE_BAND.check("disturbance_band", 1.0).is_ok() && DISTURBANCE_BAND.check("disturbance_band", above(1.0)).is_err());
        assert!(FADE_BAND.check("fade_band", 0.0).unwrap_err().contains("fade_band must be finite and > 0"));
        assert!(FADE_BAND.check("fade_band", f64::MIN_POSITIVE).is_ok());
        assert!(DISTURBANCE_MAX.check("disturbance_max", 0.0).is_ok() && DISTURBANCE_MAX.check("disturbance_max", -0.0).is_ok());
        assert!(DISTURBANCE_GAIN.check("disturbance_gain[2]", -1e-300).unwrap_err().starts_with("disturbance_gain[2] must be"));
        for a in [FADE_BAND, REGION_ERROR_MAX, DISTURBANCE_GAIN, DISTURBANCE_MAX, DISTURBANCE_BAND, REGION_MARGIN] {
            assert!(a.check("x", f64::NAN).is_err() && a.check("x", f64::INFINITY).is_err(), "{a:?} admits a non-finite value");
            // The model description's bounds are the interval the check applies.
            let (min, max) = a.bounds();
            assert!(a.check("x", min.unwrap()).is_ok() != (a == FADE_BAND || a == REGION_ERROR_MAX));
            if let Some(max) = max {
                assert!(a.check("x", max).is_ok() && a.check("x", above(max)).is_err());
            }
        }
        // validate() applies the same checks to RobustGains.
        let theta0 = crate::law::default_theta_hat_start();
        let bad = RobustGains { region_margin: above(0.5), ..RobustGains::default() };
        assert!(bad.validate(&theta0).unwrap_err().starts_with("region_margin must be in [0, 0.5]"));
        assert!(RobustGains::default().validate(&theta0).is_ok());
    }
    use crate::law::Gains;

    /// The potential without the approach cap (a = ∞).
    fn sh(kappa: f64, k_p: f64, e_max: f64) -> RegionShape {
        RegionShape { kappa, k_p, e_max, approach_deceleration: f64::INFINITY }
    }

    fn robust_gains(kappa_r: f64) -> Gains {
        Gains { law: LawKind::Robust, ..Gains::scenario(kappa_r) }
    }

    #[test]
    fn bounded_error_is_the_scaled_gradient_of_its_potential() {
        // ∇_η Ψ(ρ) by central differences of the quadrature, then B⁻¹: equals ẽ_B.
        let (k_p, kappa, e_max) = (28.0, 0.25, 0.2);
        let reference = Reference { eta_d: Vec6::new(1.0, -0.5, 0.3, 0.0, 0.1, 0.2), scale: Vec6::new(1.5, 0.7, 2.0, 1.0, 1.2, 0.9), ..Reference::default() };
        for eta in [Vec6::new(1.3, -0.2, 0.5, 0.1, 0.05, 0.0), Vec6::new(4.0, 2.0, -3.0, 0.5, 0.1, 1.5)] {
            let re = sh(kappa, k_p, e_max).region_error(&eta, &Vec6::zeros(), &reference);
            let rho = |e: &Vec6| (reference.scale.component_mul(&(e - reference.eta_d)).dot(&(e - reference.eta_d))).sqrt();
            assert!(re.f > 0.0);
            let h = 1e-6;
            for i in 0..6 {
                let (mut ep, mut em) = (eta, eta);
                ep[i] += h;
                em[i] -= h;
                let grad = sh(kappa, k_p, e_max).potential_change(rho(&em), rho(&ep)) / (2.0 * h);
                assert!((grad / reference.scale[i] - re.e[i]).abs() < 1e-6 * re.e.norm().max(1e-3), "axis {i}: {} vs {}", grad / reference.scale[i], re.e[i]);
            }
        }
    }

    #[test]
    fn bounded_error_never_exceeds_its_bound_and_matches_the_paper_near_the_boundary() {
        let reference = Reference::default();
        let (k_p, kappa, e_max) = (28.0, 0.25, 0.2);
        let mut largest: f64 = 0.0;
        for k in 1..2000 {
            let d = 0.0005 * k as f64 * (1.0 + k as f64 * 0.01);
            let eta = Vec6::new(d, 0.3 * d, -0.2 * d, 0.1 * d, 0.0, 0.05 * d);
            let e = sh(kappa, k_p, e_max).region_error(&eta, &Vec6::zeros(), &reference).e.norm();
            largest = largest.max(e);
            assert!(e <= e_max * (1.0 + 1e-12), "d = {d}: {e}");
        }
        assert!(largest > 0.999 * e_max, "the bound is reached far away: {largest}");
        // Beyond the smoothing band (f > 0.01 κ_r²) and far below the bound it is the paper's
        // ẽ_B = 2 k_p f δη (relative difference u²/3, u = 2 k_p f ρ / e_max ≈ 2e-4 with e_max = 100).
        let eta = Vec6::new(0.2525, 0.0, 0.0, 0.0, 0.0, 0.0);
        let paper = crate::region::region_error(&eta, &Vec6::zeros(), &reference, kappa, k_p).e;
        let ours = sh(kappa, k_p, 100.0).region_error(&eta, &Vec6::zeros(), &reference).e;
        assert!((paper - ours).norm() < 1e-6 * paper.norm(), "{paper} vs {ours}");
        // Inside the band the error and its slope in f start from 0 (C¹ at the boundary).
        let (m, m1) = smoothed_excess(1e-9, kappa);
        assert!(m < 1e-12 && m1 < 1e-4);
        let eps = 0.01 * kappa * kappa;
        let (lo, hi) = (smoothed_excess(eps * (1.0 - 1e-9), kappa), smoothed_excess(eps * (1.0 + 1e-9), kappa));
        assert!((lo.0 - hi.0).abs() < 3e-9 * eps && (lo.1 - hi.1).abs() < 1e-6);
    }

    #[test]
    fn bounded_error_time_derivative_matches_finite_differences() {
        let at = |t: f64| {
            let reference = Reference {
                eta_d: Vec6::new(t.cos(), t.sin(), 0.2 * t, 0.0, 0.0, 0.0),
                eta_d_dot: Vec6::new(-t.sin(), t.cos(), 0.2, 0.0, 0.0, 0.0),
                scale: Vec6::repeat(1.0 + 0.3 * t),
                scale_dot: Vec6::repeat(0.3),
                ..Reference::default()
            };
            let eta = Vec6::new(1.5 * t.cos(), 0.4 * t, 0.1, 0.2 * t, 0.0, -0.1 * t);
            let eta_dot = Vec6::new(-1.5 * t.sin(), 0.4, 0.0, 0.2, 0.0, -0.1);
            sh(0.25, 28.0, 0.2).region_error(&eta, &eta_dot, &reference)
        };
        for t in [0.3, 0.7, 2.0] {
            let h = 1e-6;
            let fd = (at(t + h).e - at(t - h).e) / (2.0 * h);
            assert!(at(t).f > 0.0);
            assert!((fd - at(t).e_dot).norm() < 1e-5 * fd.norm().max(1e-3), "t = {t}");
        }
    }

    #[test]
    fn the_approach_cap_bounds_the_demanded_speed_by_a_braking_curve_and_keeps_the_derivatives_exact() {
        let (k_p, kappa, e_max, a) = (28.0, 0.245, 0.2, 0.05);
        let capped = RegionShape { kappa, k_p, e_max, approach_deceleration: a };
        // The demanded speed Ψ' against √(2 a d) and e_max, and the deceleration a vehicle that
        // follows it at that speed needs, Ψ' dΨ'/dρ (for B = I, α = 1), against a. Ψ'' checked
        // against central differences of Ψ' along the way.
        let (mut worst_speed, mut worst_decel): (f64, f64) = (0.0, 0.0);
        for k in 1..4000 {
            let d = 1e-5 * 1.003f64.powi(k);
            let (slope, curvature) = capped.slope_and_curvature(kappa + d);
            worst_speed = worst_speed.max(slope / (2.0 * a * d).sqrt().min(e_max));
            worst_decel = worst_decel.max(slope * curvature / a);
            let h = 1e-4 * d;
            let fd = (capped.slope(kappa + d + h) - capped.slope(kappa + d - h)) / (2.0 * h);
            assert!((fd - curvature).abs() <= 1e-5 * curvature.abs().max(1e-6), "d = {d}: {fd} vs {curvature}");
        }
        assert!(worst_speed <= 1.0 + 1e-12, "the demand leaves the braking curve: {worst_speed}");
        eprintln!("largest demanded speed / braking curve {worst_speed}, deceleration / a {worst_decel}");
        assert!(worst_decel < 1.5, "following the demand needs {worst_decel} a");
        // Far out it is the uncapped potential's e_max; without the cap the same approach needs
        // decelerations ten times larger (the demand falls from e_max within centimetres).
        let free = sh(kappa, k_p, e_max);
        assert!((capped.slope(kappa + 10.0) - e_max).abs() < 1e-3 * e_max);
        let free_decel = (1..4000).map(|k| 1e-5 * 1.003f64.powi(k)).map(|d| free.slope(kappa + d) * free.slope_and_curvature(kappa + d).1).fold(0.0, f64::max);
        eprintln!("uncapped: deceleration / a {}", free_decel / a);
        assert!(free_decel > 10.0 * a, "{free_decel}");
        // The region error is still the gradient of the capped potential, and its time
        // derivative still exact, where the cap acts (a few centimetres out, moving region).
        let reference = Reference { eta_d: Vec6::new(1.0, -0.5, 0.3, 0.0, 0.1, 0.2), scale: Vec6::new(1.5, 0.7, 2.0, 1.0, 1.2, 0.9), ..Reference::default() };
        let rho = |e: &Vec6| (reference.scale.component_mul(&(e - reference.eta_d)).dot(&(e - reference.eta_d))).sqrt();
        let eta = reference.eta_d + Vec6::new(0.2, 0.05, 0.01, 0.02, 0.0, 0.01);
        let re = capped.region_error(&eta, &Vec6::zeros(), &reference);
        assert!(re.f > 0.0 && rho(&eta) - kappa < 0.1);
        for i in 0..6 {
            let (mut ep, mut em) = (eta, eta);
            ep[i] += 1e-7;
            em[i] -= 1e-7;
            let grad = capped.potential_change(rho(&em), rho(&ep)) / 2e-7 / reference.scale[i];
            assert!((grad - re.e[i]).abs() < 1e-6 * re.e.norm(), "axis {i}: {grad} vs {}", re.e[i]);
        }
        let at = |t: f64| {
            let moving = Reference {
                eta_d: Vec6::new(0.3 * t, 0.1 * t, 0.0, 0.0, 0.0, 0.0),
                eta_d_dot: Vec6::new(0.3, 0.1, 0.0, 0.0, 0.0, 0.0),
                ..Reference::default()
            };
            let eta = Vec6::new(0.28 + 0.2 * t, 0.05, 0.0, 0.0, 0.0, 0.0);
            capped.region_error(&eta, &Vec6::new(0.2, 0.0, 0.0, 0.0, 0.0, 0.0), &moving)
        };
        for t in [0.0, 0.1, 0.2] {
            assert!(at(t).f > 0.0);
            let fd = (at(t + 1e-6).e - at(t - 1e-6).e) / 2e-6;
            assert!((fd - at(t).e_dot).norm() < 1e-5 * fd.norm().max(1e-3), "t = {t}: {fd} vs {}", at(t).e_dot);
        }
    }

    #[test]
    fn fade_is_one_outside_zero_deep_inside_and_its_slope_is_its_derivative() {
        assert_eq!(fade(0.01, 0.03), (1.0, 0.0));
        assert_eq!(fade(-0.04, 0.03), (0.0, 0.0));
        for f in [-0.03, -0.01, -0.002] {
            let h = 1e-8;
            let fd = (fade(f + h, 0.04).0 - fade(f - h, 0.04).0) / (2.0 * h);
            assert!((fd - fade(f, 0.04).1).abs() < 1e-5 * fd.abs().max(1.0));
        }
        // Conventional tracking (κ_r = 0.001, f ≥ −1e-6) is not faded by the default band.
        assert!(fade(-1e-6, RobustGains::default().fade_band).0 > 1.0 - 1e-7);
    }

    #[test]
    fn nu_r_dot_is_the_time_derivative_of_nu_r_inside_the_fade_and_outside() {
        let gains = robust_gains(0.25);
        for offset in [0.05, 0.6] {
            let motion = |t: f64| {
                let eta = Vec6::new(1.5 * t.cos() + offset, 1.5 * t.sin() + 0.1 * t, -1.0 + 0.02 * t, 0.01 * t, -0.02 * t, 0.03 * t);
                let eta_dot = Vec6::new(-1.5 * t.sin(), 1.5 * t.cos() + 0.1, 0.02, 0.01, -0.02, 0.03);
                let nu = jacobian_inv(&eta) * eta_dot;
                let reference = Reference {
                    eta_d: Vec6::new(1.5 * t.cos(), 1.5 * t.sin(), -1.0, 0.0, 0.0, 0.0),
                    eta_d_dot: Vec6::new(-1.5 * t.sin(), 1.5 * t.cos(), 0.0, 0.0, 0.0, 0.0),
                    eta_d_ddot: Vec6::new(-1.5 * t.cos(), -1.5 * t.sin(), 0.0, 0.0, 0.0, 0.0),
                    ..Reference::default()
                };
                evaluate_robust(&eta, &nu, &reference, &crate::law::default_theta_hat_start(), &Vec3::zeros(), &gains).0
            };
            let (t, h) = (0.8, 1e-6);
            let fd = (motion(t + h).nu_r - motion(t - h).nu_r) / (2.0 * h);
            let err = (fd - motion(t).nu_r_dot).norm();
            assert!(err < 1e-5 * fd.norm().max(1.0), "offset {offset}: {err}");
        }
    }

    #[test]
    fn the_law_acts_from_its_margin_inward_while_f_stays_the_users_region() {
        // 3 mm inside a 0.25 m region: inside by the user's f, outside the law's boundary (5 mm in).
        let gains = robust_gains(0.25);
        assert_eq!(gains.robust.region_margin, REGION_MARGIN_DEFAULT);
        let reference = Reference::default();
        let eta = Vec6::new(0.247, 0.0, 0.0, 0.0, 0.0, 0.0);
        let theta = crate::law::default_theta_hat_start();
        let out = evaluate_robust(&eta, &Vec6::zeros(), &reference, &theta, &Vec3::zeros(), &gains).0;
        assert!((out.region.f - (0.247f64.powi(2) - 0.0625)).abs() < 1e-15, "f = {}", out.region.f);
        assert!(out.region.inside() && out.region.e.norm() > 0.0, "the law pushes back inside its margin: {:?}", out.region.e);
        // Without the margin the law leaves the same pose alone.
        let mut bare = gains;
        bare.robust.region_margin = 0.0;
        let out0 = evaluate_robust(&eta, &Vec6::zeros(), &reference, &theta, &Vec3::zeros(), &bare).0;
        assert_eq!((out0.region.f, out0.region.e), (out.region.f, Vec6::zeros()));
    }

    #[test]
    fn projection_stops_theta_hat_at_its_bounds() {
        let gains = robust_gains(0.25);
        let rg = gains.robust;
        let eta = Vec6::new(3.0, 1.0, -1.2, 0.1, 0.0, 0.2);
        let nu = Vec6::new(0.5, -0.3, 0.1, 0.05, -0.02, 0.1);
        let reference = Reference::default();
        let inside = crate::law::default_theta_hat_start();
        let free = evaluate_robust(&eta, &nu, &reference, &inside, &Vec3::zeros(), &gains).0.theta_hat_dot;
        // At each bound, the component that would leave is zero, the others untouched.
        let at_max = rg.theta_max;
        let at_min = rg.theta_min;
        let d_max = evaluate_robust(&eta, &nu, &reference, &at_max, &Vec3::zeros(), &gains).0.theta_hat_dot;
        let d_min = evaluate_robust(&eta, &nu, &reference, &at_min, &Vec3::zeros(), &gains).0.theta_hat_dot;
        let mut stopped = 0;
        for i in 0..8 {
            assert!(d_max[i] <= 0.0 && d_min[i] >= 0.0, "θ̂[{i}] leaves its box");
            stopped += (free[i] != 0.0 && (d_max[i] == 0.0 || d_min[i] == 0.0)) as usize;
        }
        assert!(stopped >= 4, "the case exercises the projection ({stopped})");
    }
}
