//! fmi2Reset of the packaged plant FMU restores a new instance: every parameter's and input's
//! start value, and a new rapier world (the body back at η(0) = eta_start, the sensors' noise
//! back at its seed), so that the steps after the reset are a new instance's bit for bit.
//! Needs `cargo xtask fmu`.

use fmi_shell::fmi2::types::{fmi2Component, fmi2Status};
use fmi_shell::Model;
use fmi_testkit::fmi2::Api;
use fmi_testkit::fmu::fmu_path;
use fmi_testkit::reset::ResetCase;
use plant_fmu::*;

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

/// A run unlike the defaults in what keeps state: another start pose and velocity, noisy
/// sensors of another seed, a current, a lower thrust limit, a failed thruster and a command.
fn perturb(api: &Api, c: fmi2Component) {
    set_real(api, c, VR_ETA_START, &[1.0, -2.0, 3.0, 0.05, -0.05, 0.5]);
    set_real(api, c, VR_NU_START, &[0.2, 0.0, 0.1, 0.0, 0.0, 0.01]);
    set_integer(api, c, VR_SENSORS_MODEL, 1);
    set_integer(api, c, VR_SENSORS_SEED, 7);
    set_real(api, c, VR_CURRENT, &[0.1, -0.05, 0.0]);
    set_real(api, c, VR_F_MAX, &[40.0]);
    set_real(api, c, VR_HEALTH, &[0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.5]);
    set_real(api, c, VR_F_TH, &[20.0, -10.0, 5.0, 30.0, 10.0, 10.0, -10.0, 40.0]);
}

/// The defaults and a command that moves the body on every axis.
fn drive(api: &Api, c: fmi2Component) {
    set_real(api, c, VR_F_TH, &[5.0, -5.0, 5.0, -5.0, 2.0, 3.0, 2.0, 1.0]);
}

#[test]
fn reset_restores_a_new_instance_its_rapier_world_included() {
    let path = fmu_path("OdinPlant.fmu");
    assert!(path.exists(), "{} is missing: run `cargo xtask fmu` first", path.display());
    let api = Api::load(path);
    ResetCase {
        api: &api,
        variables: PlantModel::variables(),
        perturb: &perturb,
        drive: &drive,
        moved: &["eta[1]", "eta[6]", "nu[1]", "eta_measured[1]"],
        steps: 100,
        h: 0.01,
    }
    .check();
}
