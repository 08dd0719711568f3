//! The rapier plant against `vehicle::Rk4Integrator` on open-loop thrust profiles: within 1 cm
//! in position and 0.5° in attitude over 60 s (the required bound), at the default sub-step and
//! at the coarsest one a scenario may ask for (0.01 s).

use crate::common::*;
use plant_rapier::PlantConfig;

const POS_TOL: f64 = 0.01;
const ATT_TOL: f64 = 0.5 * std::f64::consts::PI / 180.0;

fn check(name: &str, config: PlantConfig, profile: Profile) {
    let (a, plant, rk) = compare(config.clone(), profile, 60.0);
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
    println!(
        "spin: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad, ψ = {:.2} rad",
        a.max_position, a.max_attitude, rk.eta[5]
    );
    // It must actually have turned several times, or the test proves nothing about ±π.
    assert!(plant.eta()[5].abs() > 4.0 * std::f64::consts::PI, "ψ = {}", plant.eta()[5]);
    assert!(a.max_attitude < ATT_TOL, "attitude differs by {} rad", a.max_attitude);
    assert!(a.max_position < POS_TOL, "position differs by {} m", a.max_position);
}

#[test]
fn current_agrees_with_rk4() {
    let config = PlantConfig { current_ned: current(), ..PlantConfig::default() };
    let (a, plant, rk) = compare(config, constant, 60.0);
    println!(
        "current: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad",
        a.max_position, a.max_attitude
    );
    assert!(a.max_position < POS_TOL && a.max_attitude < ATT_TOL, "{a:?}");
    // The current must matter: the same run without it ends far away.
    let (_, still, _) = compare(PlantConfig::default(), constant, 60.0);
    let drift = (plant.eta() - still.eta()).fixed_rows::<3>(0).norm();
    assert!(drift > 1.0, "current moved the vehicle only {drift} m");
    let _ = rk;
}

/// The coarsest sub-step a scenario may ask for (`max_substep = 0.01`, one rapier step per
/// 0.01 s communication step: sim's `MAX_SUBSTEP_LIMIT`) still meets the bound on every profile,
/// with errors about four times the default's (the plant is first order in the sub-step).
#[test]
fn the_coarsest_sub_step_a_scenario_may_ask_for_agrees_with_rk4() {
    for (name, config, profile) in agreement_profiles() {
        let config = PlantConfig { max_substep: 0.01, ..config };
        check(&format!("{name} at 0.01 s"), config.clone(), profile);
        // Coarser than the default, so further from RK4: the sub-step is what is checked.
        let (fine, _, _) = compare(
            PlantConfig { max_substep: plant_rapier::DEFAULT_MAX_SUBSTEP, ..config.clone() },
            profile,
            60.0,
        );
        let (a, _, _) = compare(config, profile, 60.0);
        assert!(
            a.max_position > 2.0 * fine.max_position,
            "{name}: {} m at 0.01 s, {} m at the default",
            a.max_position,
            fine.max_position
        );
    }
}

/// A Gauss–Markov current of 0.15 ± 0.05 m/s turning around 60° ± 30°, weaker with depth.
fn varying_current() -> plant_rapier::ocean::CurrentProcessConfig {
    use plant_rapier::ocean::{CurrentProcessConfig, GaussMarkov};
    CurrentProcessConfig {
        speed: GaussMarkov { mean: 0.15, sigma: 0.05, time_constant: 10.0, min: 0.0, max: 0.4 },
        direction: GaussMarkov {
            mean: 1.05,
            sigma: 0.5,
            time_constant: 15.0,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        },
        vertical_direction: GaussMarkov {
            mean: 0.0,
            sigma: 0.05,
            time_constant: 5.0,
            min: -0.2,
            max: 0.2,
        },
        depth_gradient: 0.2,
        seed: 42,
    }
}

#[test]
fn a_varying_current_agrees_with_rk4_and_replays_from_its_snapshot() {
    use plant_rapier::ocean::CurrentProcess;
    use vehicle::{Odin, Rk4Integrator, State, Vec3};
    // The varying current of `varying_current` on top of a constant one. The reference: RK4 at the
    // plant's sub-step with the same current, from a twin process (same seed), held over each
    // sub-step as the plant holds it.
    let process = varying_current();
    let config = PlantConfig {
        current_ned: Vec3::new(0.05, 0.0, 0.0),
        current_process: Some(process),
        ..PlantConfig::default()
    };
    let mut plant = plant_rapier::RapierPlant::new(config.clone()).unwrap();
    let mut twin = CurrentProcess::new(process).unwrap();
    let mut rk = Rk4Integrator::new(Odin::new(config.params));
    let mut s = State { eta: config.eta0, nu: config.nu0 };
    let h = config.max_substep;
    let per_step = (0.01 / h).round() as usize;
    let (mut max_p, mut max_a) = (0.0f64, 0.0f64);
    let mut replay = None;
    for k in 0..6000 {
        if k == 3000 {
            replay = Some((plant.snapshot(), k));
        }
        let (f, health) = constant(k as f64 * 0.01);
        plant.set_thrust_command(&f);
        plant.set_health(&health);
        plant.step(0.01);
        let tau = rk.model.config * delivered_by_hand(&f, &health, config.f_max);
        for _ in 0..per_step {
            rk.current_ned = config.current_ned + twin.velocity_at(s.eta[2]);
            twin.step(h);
            s = rk.step(&s, &tau, h);
        }
        let d = plant.eta() - s.eta;
        max_p = max_p.max(d.fixed_rows::<3>(0).norm());
        max_a = max_a.max(d.fixed_rows::<3>(3).amax());
    }
    println!("varying current: max |Δp| = {max_p:.3e} m, max |Δangle| = {max_a:.3e} rad");
    assert!(max_p < POS_TOL && max_a < ATT_TOL, "{max_p} m, {max_a} rad");
    // It must matter: the constant current alone ends elsewhere.
    let mut still =
        plant_rapier::RapierPlant::new(PlantConfig { current_process: None, ..config.clone() })
            .unwrap();
    for k in 0..6000 {
        let (f, health) = constant(k as f64 * 0.01);
        still.set_thrust_command(&f);
        still.set_health(&health);
        still.step(0.01);
    }
    let drift = (plant.eta() - still.eta()).fixed_rows::<3>(0).norm();
    assert!(drift > 0.5, "the varying current moved the vehicle only {drift} m");
    // From the snapshot at 30 s the second half repeats bit for bit (the noise stream included).
    let (snap, k0) = replay.unwrap();
    let mut again = plant_rapier::RapierPlant::from_snapshot(config, &snap).unwrap();
    for k in k0..6000 {
        let (f, health) = constant(k as f64 * 0.01);
        again.set_thrust_command(&f);
        again.set_health(&health);
        again.step(0.01);
    }
    assert_eq!(again.eta(), plant.eta());
    assert_eq!(again.nu(), plant.nu());
}

/// The varying current is one current whatever the plant integrates with: the processes draw on
/// their own grid (`CURRENT_SAMPLE_INTERVAL`), so plants that differ only in `max_substep`
/// (finer, coarser, or not dividing the grid) or that step with libcosim's 0.010000000000000002 s
/// hold the same process state, bit for bit, at every step; and it does vary.
#[test]
fn the_varying_current_is_the_same_at_every_sub_step() {
    use plant_rapier::ocean::CURRENT_SNAPSHOT_LEN;
    let run = |max_substep: f64, dt: f64| -> Vec<Vec<f64>> {
        let config = PlantConfig {
            current_process: Some(varying_current()),
            max_substep,
            ..PlantConfig::default()
        };
        let mut plant = plant_rapier::RapierPlant::new(config).unwrap();
        (0..3000)
            .map(|k| {
                let (f, health) = controller_like(k as f64 * 0.01);
                plant.set_thrust_command(&f);
                plant.set_health(&health);
                plant.step(dt);
                let at = plant_rapier::SNAPSHOT_LEN;
                plant.snapshot()[at..at + CURRENT_SNAPSHOT_LEN].to_vec()
            })
            .collect()
    };
    let reference = run(plant_rapier::DEFAULT_MAX_SUBSTEP, 0.01);
    for max_substep in [0.00125, 0.004, 0.005, 0.01] {
        assert!(run(max_substep, 0.01) == reference, "max_substep {max_substep}: another current");
    }
    assert!(
        run(plant_rapier::DEFAULT_MAX_SUBSTEP, 0.010000000000000002) == reference,
        "libcosim's step: another current"
    );
    let speeds: Vec<f64> = reference.iter().map(|s| s[0]).collect();
    let spread = speeds.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - speeds.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(spread > 0.01, "the current's speed moved only {spread} m/s in 30 s");
}

#[test]
fn waves_and_a_varying_current_agree_with_rk4() {
    use plant_rapier::ocean::CurrentProcess;
    use plant_rapier::waves::{WaveConfig, Waves};
    use vehicle::{Odin, Rk4Integrator, State, Vec3};
    // A moderate short-crested sea (Hs 0.5 m, Tp 5 s, the path 1.2 m below the mean surface) on
    // top of the varying current above. The reference: RK4 at the plant's sub-step, the current
    // from a twin process held over each sub-step as the plant holds it, and the waves summed
    // over their components afresh at each of the four RK4 stages (`Waves::kinematics`), where the
    // plant reads them from one expansion per step; the wave forces written out again on the RK4
    // side (`Rk4Integrator::step_in`).
    let process = varying_current();
    let sea = WaveConfig {
        significant_height: 0.5,
        peak_period: 5.0,
        gamma: 3.3,
        direction: 0.4,
        spreading: 0.3,
        components: 100,
        surface_z: -2.4,
        seed: 11,
    };
    let config = PlantConfig {
        current_ned: Vec3::new(0.05, 0.0, 0.0),
        current_process: Some(process),
        waves: Some(sea),
        ..PlantConfig::default()
    };
    let mut plant = plant_rapier::RapierPlant::new(config.clone()).unwrap();
    let mut calm =
        plant_rapier::RapierPlant::new(PlantConfig { waves: None, ..config.clone() }).unwrap();
    let mut twin = CurrentProcess::new(process).unwrap();
    let waves = Waves::new(sea).unwrap();
    let water = |p: &Vec3, t: f64| waves.kinematics(p, t);
    let mut rk = Rk4Integrator::new(Odin::new(config.params));
    let mut s = State { eta: config.eta0, nu: config.nu0 };
    let h = config.max_substep;
    let per_step = (0.01 / h).round() as usize;
    let (mut max_p, mut max_a, mut moved) = (0.0f64, 0.0f64, 0.0f64);
    for k in 0..6000 {
        let (f, health) = controller_like(k as f64 * 0.01);
        for p in [&mut plant, &mut calm] {
            p.set_thrust_command(&f);
            p.set_health(&health);
            p.step(0.01);
        }
        let tau = rk.model.config * delivered_by_hand(&f, &health, config.f_max);
        for j in 0..per_step {
            rk.current_ned = config.current_ned + twin.velocity_at(s.eta[2]);
            twin.step(h);
            s = rk.step_in(&s, &tau, k as f64 * 0.01 + j as f64 * h, h, &water);
        }
        let d = plant.eta() - s.eta;
        max_p = max_p.max(d.fixed_rows::<3>(0).norm());
        max_a = max_a.max(d.fixed_rows::<3>(3).amax());
        moved = moved.max((plant.eta() - calm.eta()).fixed_rows::<3>(0).norm());
    }
    println!("waves + varying current: max |Δp| = {max_p:.3e} m, max |Δangle| = {max_a:.3e} rad; the waves move it up to {moved:.3} m");
    assert!(max_p < POS_TOL && max_a < ATT_TOL, "{max_p} m, {max_a} rad");
    // It must matter: the same run in a calm sea is elsewhere by far more than the bound.
    assert!(moved > 0.1, "the waves moved the vehicle only {moved} m");
}

/// rapier's least iteration counts (`least_iterations`: one solver iteration, no internal PGS or
/// stabilization iteration, CCD off) keep the bound on the fault profile at every sub-step the
/// bench `settings` times. The default parameters set again through the accessor repeat the
/// default plant bit for bit, and one solver iteration does move the body (so what is checked
/// is rapier with the setting, not the default again), also after a clone.
#[test]
fn the_least_rapier_iterations_agree_with_rk4_on_the_fault_profile() {
    let run = |max_substep: f64, tune: fn(&mut rapier3d_f64::prelude::IntegrationParameters)| {
        let config = PlantConfig { max_substep, ..PlantConfig::default() };
        compare_tuned(config, controller_like, 60.0, |p| tune(p.integration_parameters_mut()))
    };
    let (_, default, _) = run(plant_rapier::DEFAULT_MAX_SUBSTEP, |_| {});
    let (_, same, _) = run(plant_rapier::DEFAULT_MAX_SUBSTEP, |p| {
        *p = rapier3d_f64::prelude::IntegrationParameters { dt: p.dt, ..*p }
    });
    assert_eq!(same.eta(), default.eta());
    for max_substep in [plant_rapier::DEFAULT_MAX_SUBSTEP, 0.005, 0.01] {
        let (a, plant, _) = run(max_substep, least_iterations);
        println!(
            "least iterations at {max_substep} s: max |Δp| = {:.3e} m, max |Δangle| = {:.3e} rad",
            a.max_position, a.max_attitude
        );
        assert!(a.max_position < POS_TOL, "{max_substep} s: {} m", a.max_position);
        assert!(a.max_attitude < ATT_TOL, "{max_substep} s: {} rad", a.max_attitude);
        if max_substep == plant_rapier::DEFAULT_MAX_SUBSTEP {
            assert_ne!(plant.eta(), default.eta(), "the setting changed nothing");
        }
    }
    // The setting survives a clone (which builds a fresh rapier world): the clone and the
    // original step on together bit for bit, where a default plant from the same state would not.
    let mut tuned = plant_rapier::RapierPlant::new(PlantConfig::default()).unwrap();
    least_iterations(tuned.integration_parameters_mut());
    let (f, h) = controller_like(0.0);
    tuned.set_thrust_command(&f);
    tuned.set_health(&h);
    tuned.step(1.0);
    let mut twin = tuned.clone();
    tuned.step(1.0);
    twin.step(1.0);
    assert_eq!(twin.eta(), tuned.eta());
}
