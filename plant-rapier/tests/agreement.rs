//! The rapier plant against `vehicle::Rk4Integrator` on open-loop thrust profiles: within 1 cm
//! in position and 0.5° in attitude over 60 s (the required bound), at the default sub-step.

mod common;
use common::*;
use plant_rapier::PlantConfig;

const POS_TOL: f64 = 0.01;
const ATT_TOL: f64 = 0.5 * std::f64::consts::PI / 180.0;

fn check(name: &str, config: PlantConfig, profile: Profile) {
    let (a, plant, rk) = compare(config, profile, 60.0);
    println!(
        "{name}: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad ({:.4}°), max |Δν| = {:.3e}; moved {:.3} m",
        a.max_position,
        a.max_attitude,
        a.max_attitude.to_degrees(),
        a.max_velocity,
        (rk.eta - config.eta0).fixed_rows::<3>(0).norm(),
    );
    assert!((plant.time() - 60.0).abs() < 1e-9);
    assert!(a.max_position < POS_TOL, "{name}: position differs by {} m", a.max_position);
    assert!(a.max_attitude < ATT_TOL, "{name}: attitude differs by {} rad", a.max_attitude);
}

#[test]
fn constant_thrust_agrees_with_rk4() {
    check("constant", PlantConfig::default(), constant);
}

#[test]
fn step_thrust_agrees_with_rk4() {
    check("steps", PlantConfig::default(), steps);
}

#[test]
fn controller_like_thrust_with_a_fault_agrees_with_rk4() {
    check("controller-like + fault at 30 s", PlantConfig::default(), controller_like);
}

#[test]
fn moving_start_agrees_with_rk4() {
    // ν(0) ≠ 0 exercises the conversion from ν to rapier's centre-of-mass velocity.
    check("moving start", PlantConfig { nu0: moving_start(), ..PlantConfig::default() }, steps);
}

#[test]
fn fast_spin_through_plus_minus_pi_agrees_with_rk4() {
    let (a, plant, rk) = compare(PlantConfig::default(), spin, 60.0);
    println!("spin: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad, ψ = {:.2} rad", a.max_position, a.max_attitude, rk.eta[5]);
    // It must actually have turned several times, or the test proves nothing about ±π.
    assert!(plant.eta()[5].abs() > 4.0 * std::f64::consts::PI, "ψ = {}", plant.eta()[5]);
    assert!(a.max_attitude < ATT_TOL, "attitude differs by {} rad", a.max_attitude);
    assert!(a.max_position < POS_TOL, "position differs by {} m", a.max_position);
}

#[test]
fn current_agrees_with_rk4() {
    let config = PlantConfig { current_ned: current(), ..PlantConfig::default() };
    let (a, plant, rk) = compare(config, constant, 60.0);
    println!("current: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad", a.max_position, a.max_attitude);
    assert!(a.max_position < POS_TOL && a.max_attitude < ATT_TOL, "{a:?}");
    // The current must matter: the same run without it ends far away.
    let (_, still, _) = compare(PlantConfig::default(), constant, 60.0);
    let drift = (plant.eta() - still.eta()).fixed_rows::<3>(0).norm();
    assert!(drift > 1.0, "current moved the vehicle only {drift} m");
    let _ = rk;
}
