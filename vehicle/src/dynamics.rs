//! Fossen's model (A.1): M ν̇ + C(ν) ν + D(ν) ν + g(η) = τ.

use crate::kinematics::{rotation, skew};
use crate::{thrusters, ConfigMatrix, Mat3, Mat6, OdinParams, Vec3, Vec6};

/// ODIN's model with the matrices that do not depend on the state computed once.
#[derive(Clone, Debug)]
pub struct Odin {
    pub params: OdinParams,
    /// M = M_RB + M_A.
    pub mass: Mat6,
    pub mass_inv: Mat6,
    /// E of (A.4).
    pub config: ConfigMatrix,
}

impl Odin {
    pub fn new(params: OdinParams) -> Self {
        let mass = mass_matrix(&params);
        let mass_inv = mass.try_inverse().expect("M is symmetric positive definite");
        Self { params, mass, mass_inv, config: thrusters::configuration_matrix(&params) }
    }

    /// C(ν) in the skew-symmetric form of Fossen (his Theorem 3.2) built from M:
    /// C = [0, −S(M₁₁ν₁ + M₁₂ν₂); −S(M₁₁ν₁ + M₁₂ν₂), −S(M₂₁ν₁ + M₂₂ν₂)]. It covers C_RB + C_A.
    pub fn coriolis(&self, nu: &Vec6) -> Mat6 {
        let m = &self.mass;
        let nu1 = nu.fixed_rows::<3>(0);
        let nu2 = nu.fixed_rows::<3>(3);
        let a1: Vec3 = m.fixed_view::<3, 3>(0, 0) * nu1 + m.fixed_view::<3, 3>(0, 3) * nu2;
        let a2: Vec3 = m.fixed_view::<3, 3>(3, 0) * nu1 + m.fixed_view::<3, 3>(3, 3) * nu2;
        let mut c = Mat6::zeros();
        let s1 = -skew(&a1);
        c.fixed_view_mut::<3, 3>(0, 3).copy_from(&s1);
        c.fixed_view_mut::<3, 3>(3, 0).copy_from(&s1);
        c.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-skew(&a2)));
        c
    }

    /// D(ν) = −diag(d_t1|u|, d_t1|v|, d_t1|w|, d_r1|p| + d_r2, d_r1|q| + d_r2, d_r1|r| + d_r2),
    /// positive definite for the paper's negative coefficients.
    pub fn damping(&self, nu: &Vec6) -> Mat6 {
        Mat6::from_diagonal(&self.damping_diagonal(nu))
    }

    pub fn damping_diagonal(&self, nu: &Vec6) -> Vec6 {
        let p = &self.params;
        Vec6::new(
            -p.d_t1 * nu[0].abs(),
            -p.d_t1 * nu[1].abs(),
            -p.d_t1 * nu[2].abs(),
            -(p.d_r1 * nu[3].abs() + p.d_r2),
            -(p.d_r1 * nu[4].abs() + p.d_r2),
            -(p.d_r1 * nu[5].abs() + p.d_r2),
        )
    }

    /// g(η) for weight W at r_G = (0, 0, z_G) and buoyancy B at the origin (Fossen's eq. 4.6).
    pub fn restoring(&self, eta: &Vec6) -> Vec6 {
        let p = &self.params;
        let (w, b) = (p.weight(), p.buoyancy());
        let (sf, cf) = eta[3].sin_cos();
        let (st, ct) = eta[4].sin_cos();
        let zw = p.z_g * w;
        Vec6::new((w - b) * st, -(w - b) * ct * sf, -(w - b) * ct * cf, zw * ct * sf, zw * st, 0.0)
    }

    /// ν̇ = M⁻¹(τ − C(ν)ν − D(ν_rel)ν_rel − g(η)) with the water-relative velocity ν_rel = ν − ν_c:
    /// the current is constant in the earth frame and only acts through D, as the plant models it.
    pub fn acceleration(&self, eta: &Vec6, nu: &Vec6, tau: &Vec6, current_ned: &Vec3) -> Vec6 {
        let nu_rel = relative_velocity(eta, nu, current_ned);
        let d = self.damping_diagonal(&nu_rel).component_mul(&nu_rel);
        self.mass_inv * (tau - self.coriolis(nu) * nu - d - self.restoring(eta))
    }
}

impl Default for Odin {
    fn default() -> Self {
        Self::new(OdinParams::paper())
    }
}

/// ν − [Rᵀ v_c; 0]: the body-frame velocity relative to a current v_c given in the earth frame.
pub fn relative_velocity(eta: &Vec6, nu: &Vec6, current_ned: &Vec3) -> Vec6 {
    if *current_ned == Vec3::zeros() {
        return *nu;
    }
    let vc: Vec3 = rotation(eta[3], eta[4], eta[5]).transpose() * current_ned;
    Vec6::new(nu[0] - vc.x, nu[1] - vc.y, nu[2] - vc.z, nu[3], nu[4], nu[5])
}

/// M = M_RB + M_A with r_G = (0, 0, z_G) and the sphere's isotropic translational added mass.
pub fn mass_matrix(p: &OdinParams) -> Mat6 {
    let m = p.mass;
    let mz = m * p.z_g;
    let mt = m + p.added_mass();
    let i = p.inertia();
    let mut mm = Mat6::zeros();
    mm.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Mat3::identity() * mt));
    // M_12 = −m S(r_G), M_21 = m S(r_G).
    let s_rg = skew(&Vec3::new(0.0, 0.0, p.z_g)) * m;
    mm.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-s_rg));
    mm.fixed_view_mut::<3, 3>(3, 0).copy_from(&s_rg);
    mm.fixed_view_mut::<3, 3>(3, 3).copy_from(&(Mat3::identity() * i));
    debug_assert!((mm[(0, 4)] - mz).abs() < 1e-12);
    mm
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_matrix_is_the_appendix_one() {
        let p = OdinParams::paper();
        let m = mass_matrix(&p);
        let mz = p.mass * p.z_g;
        // Entries as printed in M_RB of the appendix, plus X_u̇ on the translations.
        assert_eq!(m[(0, 4)], mz);
        assert_eq!(m[(1, 3)], -mz);
        assert_eq!(m[(3, 1)], -mz);
        assert_eq!(m[(4, 0)], mz);
        assert_eq!(m[(2, 2)], p.mass + p.added_mass());
        assert!((m - m.transpose()).norm() == 0.0);
        assert!(m.symmetric_eigenvalues().min() > 0.0);
    }

    #[test]
    fn coriolis_is_skew_and_does_no_work() {
        let odin = Odin::default();
        let nu = Vec6::new(0.3, -0.2, 0.1, 0.05, -0.4, 0.2);
        let c = odin.coriolis(&nu);
        assert!((c + c.transpose()).norm() < 1e-12);
        assert!((nu.transpose() * c * nu)[0].abs() < 1e-12);
    }

    #[test]
    fn restoring_forces_at_rest_and_tilted() {
        let odin = Odin::default();
        let p = odin.params;
        let g0 = odin.restoring(&Vec6::zeros());
        // Level: net weight pushes down (+z in NED appears as −(W−B) on the left-hand side).
        assert!((g0[2] + (p.weight() - p.buoyancy())).abs() < 1e-12);
        assert_eq!(g0[3], 0.0);
        // Rolled by φ: the righting moment z_G W sin φ opposes the roll.
        let phi = 0.2;
        let g = odin.restoring(&Vec6::new(0.0, 0.0, 0.0, phi, 0.0, 0.0));
        assert!((g[3] - p.z_g * p.weight() * phi.sin()).abs() < 1e-12);
    }
}
