//! What each of rapier's settings buys the plant, for docs/performance.md ("Rapier settings"):
//! the cost of one 0.01 s step (calm default plant and every ocean model on) at each setting of
//! `rapier_settings` (tests/it/common), interleaved round by round with the default as the
//! baseline of each round; rapier's own share (one bare free body stepped as the plant steps it);
//! and each setting's agreement with the RK4 reference on the profiles of agreement.rs.
//!
//! `cargo bench -p plant-rapier --bench settings` (environment: ROUNDS, default 5; STEPS per
//! timed block, default 20000; AGREEMENT=0 skips the 60 s reference runs).

use plant_rapier::{PlantConfig, RapierPlant, Thrust};
use rapier3d_f64::prelude::{PhysicsWorld, RigidBodyBuilder, Vector};
use std::hint::black_box;
use std::time::Instant;

#[path = "../tests/it/common/mod.rs"]
mod agreement;
mod common;
use agreement::{agreement_profiles, compare_tuned, rapier_settings, RapierSetting};

fn env_usize(key: &str, default: usize) -> usize {
    std::env::var(key).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// µs per 0.01 s step of a plant of `config` with `setting`, over `steps` steps after a warm-up;
/// the plant's error where the configuration refuses the sub-step.
fn step_cost(setting: &RapierSetting, config: &PlantConfig, steps: usize) -> Result<f64, String> {
    let mut plant = RapierPlant::new(setting.config(config)).map_err(|e| e.to_string())?;
    setting.apply(&mut plant);
    plant.set_thrust_command(&Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]));
    for _ in 0..steps / 10 {
        plant.step(0.01);
    }
    let start = Instant::now();
    for _ in 0..steps {
        plant.step(black_box(0.01));
        black_box(plant.eta());
    }
    Ok(start.elapsed().as_secs_f64() * 1e6 / steps as f64)
}

/// rapier alone: one free body with the plant's flags and no collider, a constant force and
/// torque set before each of the `setting`'s rapier steps per 0.01 s (µs per 0.01 s).
fn bare_rapier_cost(setting: &RapierSetting, steps: usize) -> f64 {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    (setting.tune)(&mut world.integration_parameters);
    let n = (0.01 / setting.max_substep).round() as usize;
    world.integration_parameters.dt = 0.01 / n as f64;
    let body = world.insert_body(
        RigidBodyBuilder::dynamic().gravity_scale(0.0).can_sleep(false).allow_fast_rotation(true),
    );
    let start = Instant::now();
    for _ in 0..steps * n {
        let rb = &mut world.bodies[body];
        rb.reset_forces(false);
        rb.reset_torques(false);
        rb.add_force(Vector::new(0.5, -0.2, 0.1), true);
        rb.add_torque(Vector::new(0.01, 0.02, -0.03), true);
        world.step();
    }
    black_box(world.bodies[body].translation());
    start.elapsed().as_secs_f64() * 1e6 / steps as f64
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Per setting, the median over the rounds of its cost and of its ratio to the default's cost in
/// the same round (the first setting is the default); `cost` is one timed block.
fn timed(
    label: &str, settings: &[RapierSetting], rounds: usize,
    cost: impl Fn(&RapierSetting) -> Result<f64, String>,
) {
    let mut rows: Vec<Vec<(f64, f64)>> = vec![Vec::new(); settings.len()];
    let mut refused: Vec<Option<String>> = vec![None; settings.len()];
    for _ in 0..rounds {
        let mut base = f64::NAN;
        for (i, s) in settings.iter().enumerate() {
            match cost(s) {
                Ok(us) => {
                    if i == 0 {
                        base = us;
                    }
                    rows[i].push((us, us / base));
                }
                Err(e) => refused[i] = Some(e),
            }
        }
    }
    println!("\n{label}: median over {rounds} rounds (min–max of the ratio)");
    println!("| setting | µs per 0.01 s step | / default, same round |");
    println!("|---|---:|---:|");
    for ((s, r), why) in settings.iter().zip(rows).zip(refused) {
        if let Some(e) = why {
            println!("| {} | refused: {e} | |", s.name);
            continue;
        }
        let ratios: Vec<f64> = r.iter().map(|x| x.1).collect();
        let (lo, hi) = ratios.iter().fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let us = median(r.iter().map(|x| x.0).collect());
        println!("| {} | {us:.2} | {:.3} ({lo:.3}–{hi:.3}) |", s.name, median(ratios));
    }
}

/// Each setting on the profiles of agreement.rs against RK4 (60 s): the largest |Δp| and |Δangle|
/// over the profiles, whether every one is within 1 cm / 0.5°, and how far the setting's plant
/// ends from the default plant's (0 where it repeats it bit for bit).
fn agreement_sweep(settings: &[RapierSetting]) {
    let profiles = agreement_profiles();
    let finals = |s: &RapierSetting| -> Vec<(f64, f64, RapierPlant)> {
        profiles
            .iter()
            .map(|(_, config, profile)| {
                let (a, plant, _) = compare_tuned(s.config(config), *profile, 60.0, |p| s.apply(p));
                (a.max_position, a.max_attitude, plant)
            })
            .collect()
    };
    let default = finals(&settings[0]);
    println!(
        "\nagreement with RK4 over 60 s on {} profiles (bound 1 cm, 8.73e-3 rad)",
        profiles.len()
    );
    println!("| setting | worst max |Δp| (m) | worst max |Δangle| (rad) | within the bound | |p − p_default| at 60 s, worst (m) | bit for bit the default |");
    println!("|---|---:|---:|---|---:|---|");
    for s in settings {
        let rows = finals(s);
        let worst_p = rows.iter().map(|r| r.0).fold(0.0, f64::max);
        let worst_a = rows.iter().map(|r| r.1).fold(0.0, f64::max);
        let mut off = 0.0f64;
        let mut same = true;
        for (r, d) in rows.iter().zip(&default) {
            off = off.max((r.2.eta() - d.2.eta()).fixed_rows::<3>(0).norm());
            same &= r.2.eta() == d.2.eta() && r.2.nu() == d.2.nu();
        }
        let ok = worst_p < 0.01 && worst_a < 0.5f64.to_radians();
        println!(
            "| {} | {worst_p:.3e} | {worst_a:.3e} | {} | {off:.2e} | {} |",
            s.name,
            if ok { "yes" } else { "NO" },
            if same { "yes" } else { "no" }
        );
        for ((name, _, _), r) in profiles.iter().zip(&rows) {
            println!("|   {name} | {:.3e} | {:.3e} | | | |", r.0, r.1);
        }
    }
}

/// How far the hull is into the seabed (m, > 0 inside) after 10 s pressed onto it by 100 N of
/// vertical thrust, every model on, with `setting`: the contact solve, which the free body never needs.
fn seabed_penetration(setting: &RapierSetting) -> Result<f64, String> {
    let c = common::every_model();
    let depth = c.eta0[2] + c.params.radius + 0.01;
    let seabed =
        plant_rapier::config::Seabed { depth, friction: 0.5, restitution: 0.0, heights: None };
    let config = PlantConfig { seabed: Some(seabed), ..c };
    let mut plant = RapierPlant::new(setting.config(&config)).map_err(|e| e.to_string())?;
    setting.apply(&mut plant);
    plant.set_thrust_command(&Thrust::from([0.0, 0.0, 0.0, 0.0, -25.0, -25.0, -25.0, -25.0]));
    plant.try_step(10.0).map_err(|e| e.to_string())?;
    Ok(plant.eta()[2] + config.params.radius - depth)
}

fn main() {
    // `cargo bench` passes --bench; `cargo test --benches` runs this with no such flag: then one
    // quick round, so that the check stays a check.
    let quick = !std::env::args().any(|a| a == "--bench");
    let rounds = if quick { 1 } else { env_usize("ROUNDS", 5) };
    let steps = if quick { 200 } else { env_usize("STEPS", 20000) };
    let settings = rapier_settings();
    timed("calm default plant", &settings, rounds, |s| {
        step_cost(s, &PlantConfig::default(), steps)
    });
    let every = common::every_model();
    timed("every ocean model on", &settings, rounds, |s| step_cost(s, &every, steps));
    timed("bare rapier, one free body, no collider", &settings, rounds, |s| {
        Ok(bare_rapier_cost(s, steps))
    });
    println!(
        "\nresting on the seabed, pressed down by 100 N for 10 s: penetration (m, > 0 inside)"
    );
    for s in &settings {
        match seabed_penetration(s) {
            Ok(d) => println!("| {} | {d:.3e} |", s.name),
            Err(e) => println!("| {} | failed: {e} |", s.name),
        }
    }
    if !quick && env_usize("AGREEMENT", 1) != 0 {
        agreement_sweep(&settings);
    }
}
