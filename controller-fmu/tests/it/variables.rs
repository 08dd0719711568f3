//! The value-reference constants of `vr` stated a second time by hand, against the table.

use controller_fmu::fmu::variables::{vr, INFO, VARIABLES};

#[test]
fn value_reference_constants_name_the_right_variables() {
    let named = [
        ("eta[1]", vr::ETA),
        ("nu[1]", vr::NU),
        ("eta_d[1]", vr::ETA_D),
        ("eta_d_dot[1]", vr::ETA_D_DOT),
        ("eta_d_ddot[1]", vr::ETA_D_DDOT),
        ("region_scale[1]", vr::REGION_SCALE),
        ("region_scale_dot[1]", vr::REGION_SCALE_DOT),
        ("region_scale_ddot[1]", vr::REGION_SCALE_DDOT),
        ("thruster_health[1]", vr::THRUSTER_HEALTH),
        ("kappa_r", vr::KAPPA_R),
        ("k_p", vr::K_P),
        ("alpha", vr::ALPHA),
        ("K_v[1]", vr::K_V),
        ("L_d[1]", vr::L_D),
        ("theta_hat_start[1]", vr::THETA_HAT_START),
        ("F_max", vr::F_MAX),
        ("allocation_wrench_error", vr::ALLOCATION_WRENCH_ERROR),
        ("allocator", vr::ALLOCATOR),
        ("F_th[1]", vr::F_TH),
        ("tau[1]", vr::TAU),
        ("tau_alloc[1]", vr::TAU_ALLOC),
        ("region_f", vr::REGION_F),
        ("theta_hat[1]", vr::THETA_HAT),
        ("theta_hat[8]", vr::THETA_HAT + 7),
        ("reference", vr::REFERENCE),
        ("allocation_status", vr::ALLOCATION_STATUS),
        ("inside_region", vr::INSIDE_REGION),
        ("law", vr::LAW),
        ("fade_band", vr::FADE_BAND),
        ("region_error_max", vr::REGION_ERROR_MAX),
        ("theta_min[1]", vr::THETA_MIN),
        ("theta_max[1]", vr::THETA_MAX),
        ("disturbance_gain[1]", vr::DISTURBANCE_GAIN),
        ("disturbance_max", vr::DISTURBANCE_MAX),
        ("disturbance_band", vr::DISTURBANCE_BAND),
        ("disturbance_hat[1]", vr::DISTURBANCE_HAT),
        ("disturbance_hat[3]", vr::DISTURBANCE_HAT + 2),
        ("region_margin", vr::REGION_MARGIN),
        ("approach_deceleration", vr::APPROACH_DECELERATION),
    ];
    // Dense and sorted but for the FMI 3.0 face's time.
    fmi_shell::table::assert_agrees(&VARIABLES, INFO.units, &named, vr::N_VR, &[vr::FMI3_TIME]);
}
