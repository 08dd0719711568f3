//! The value-reference constants of `vr` stated a second time by hand, against the table.

use navigation_fmu::fmu::variables::{vr, INFO, VARIABLES};

#[test]
fn value_reference_constants_name_the_right_variables() {
    let named = [
        ("eta_measured[1]", vr::ETA_MEASURED),
        ("nu_measured[1]", vr::NU_MEASURED),
        ("F_th[1]", vr::F_TH),
        ("thruster_health[1]", vr::THRUSTER_HEALTH),
        ("sensor_sigma[1]", vr::SENSOR_SIGMA),
        ("gyro_rate", vr::GYRO_RATE),
        ("gyro_bias_walk", vr::GYRO_BIAS_WALK),
        ("q_velocity", vr::Q_VELOCITY),
        ("q_current", vr::Q_CURRENT),
        ("q_bias", vr::Q_BIAS),
        ("output_gain", vr::OUTPUT_GAIN),
        ("wave_omega0", vr::WAVE_OMEGA0),
        ("wave_zeta", vr::WAVE_ZETA),
        ("wave_sigma[1]", vr::WAVE_SIGMA),
        ("eta_hat[1]", vr::ETA_HAT),
        ("nu_hat[1]", vr::NU_HAT),
        ("current_hat[1]", vr::CURRENT_HAT),
        ("wave_position[1]", vr::WAVE_POSITION),
        ("wave_velocity[1]", vr::WAVE_VELOCITY),
        ("sd_position[1]", vr::SD_POSITION),
        ("sd_velocity[1]", vr::SD_VELOCITY),
        ("sd_attitude[3]", vr::SD_ATTITUDE + 2),
        ("sensor_count[1]", vr::SENSOR_COUNT),
        ("sensor_count[5]", vr::SENSOR_COUNT + 4),
        ("observer", vr::OBSERVER),
    ];
    fmi_shell::table::assert_agrees(&VARIABLES, INFO.units, &named, vr::N_VR, &[]);
}
