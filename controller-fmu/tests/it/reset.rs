//! fmi2Reset of the packaged controller FMU restores a new instance: every parameter's and
//! input's start value, θ̂ back at θ̂(0), and from then on the same outputs as a new instance at
//! every step (`odin-sim campaign` resets one instance per worker between its runs). Needs
//! `cargo xtask fmu`.

use controller_fmu::fmu::variables::vr;
use controller_fmu::fmu::ControllerModel;
use fmi_shell::fmi2::types::{fmi2Component, fmi2Status};
use fmi_shell::Model;
use fmi_testkit::fmi2::Api;
use fmi_testkit::fmu::fmu_path;
use fmi_testkit::reset::ResetCase;

fn set_real(api: &Api, c: fmi2Component, vr: u32, values: &[f64]) {
    let vrs: Vec<u32> = (vr..vr + values.len() as u32).collect();
    // SAFETY: as many value references as values, a live instance.
    let s = unsafe { (api.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
    assert_eq!(s, fmi2Status::fmi2OK, "fmi2SetReal from {vr}");
}

fn set_integer(api: &Api, c: fmi2Component, vr: u32, value: i32) {
    // SAFETY: one value reference, one value, a live instance.
    let s = unsafe { (api.set_integer)(c, &vr, 1, &value) };
    assert_eq!(s, fmi2Status::fmi2OK, "fmi2SetInteger {vr}");
}

/// The declared θ̂(0) (0.85 θ): scaled, it stays inside law 1's bounds [0.5 θ, 1.5 θ].
fn theta_hat_start() -> [f64; 8] {
    std::array::from_fn(|i| {
        let v = &ControllerModel::variables()[(vr::THETA_HAT_START as usize) + i];
        assert_eq!(v.value_reference, vr::THETA_HAT_START + i as u32);
        match v.start {
            fmi_shell::Start::Real(Some(x)) => x,
            _ => panic!("{} has no Real start", v.name),
        }
    })
}

/// A run unlike the defaults in every part that keeps state: law 1 (its disturbance estimate),
/// the box allocator, another region, gain and θ̂(0), a failed thruster, and a pose off the
/// path so that θ̂ adapts.
fn perturb(api: &Api, c: fmi2Component) {
    set_integer(api, c, vr::LAW, 1);
    set_integer(api, c, vr::ALLOCATOR, 3);
    set_real(api, c, vr::KAPPA_R, &[0.1]);
    set_real(api, c, vr::F_MAX, &[40.0]);
    set_real(api, c, vr::DISTURBANCE_GAIN, &[2.0; 3]);
    set_real(api, c, vr::L_D, &[3.0; 8]);
    set_real(api, c, vr::THETA_HAT_START, &theta_hat_start().map(|t| t * 1.3));
    set_real(api, c, vr::THRUSTER_HEALTH, &[0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0]);
    set_real(api, c, vr::ETA, &[2.0, -1.0, 0.5, 0.1, -0.1, 0.7]);
    set_real(api, c, vr::NU, &[0.2, 0.1, -0.1, 0.0, 0.02, 0.05]);
}

/// The paper's law and defaults, off the path: what a campaign's next run would do.
fn drive(api: &Api, c: fmi2Component) {
    set_real(api, c, vr::ETA, &[0.5, 0.3, -0.2, 0.0, 0.05, -0.3]);
}

#[test]
fn reset_restores_a_new_instance_theta_hat_included() {
    let path = fmu_path("OdinRegionController.fmu");
    assert!(path.exists(), "{} is missing: run `cargo xtask fmu` first", path.display());
    let api = Api::load(path);
    ResetCase {
        api: &api,
        variables: ControllerModel::variables(),
        perturb: &perturb,
        drive: &drive,
        moved: &["theta_hat[1]", "theta_hat[8]", "F_th[2]", "tau[1]"],
        steps: 200,
        h: 0.01,
    }
    .check();
}
