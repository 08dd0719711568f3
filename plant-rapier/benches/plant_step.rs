//! One 0.01 s communication step of the plant (rapier + hydrodynamics) at the default
//! sub-stepping, and at a few others for the trade-off in docs/plant.md; and the same step with
//! every ocean model on (`every_model`: the harbour's varying current, waves, seabed collider and
//! noisy sensors, with Yoerger's rotors), with every model but the waves and the waves alone beside
//! it, every model on resting on the seabed (in contact at every sub-step), and the wave field by
//! itself (summed at each sub-step, or expanded once per step), for docs/performance.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use plant_rapier::config::Seabed;
use plant_rapier::waves::Waves;
use plant_rapier::{PlantConfig, RapierPlant, Thrust, Vec3};

mod common;
use common::every_model;

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("plant_step_0.01s");
    for max_substep in [0.01, 0.005, 0.0025, 0.001] {
        let mut plant =
            RapierPlant::new(PlantConfig { max_substep, ..PlantConfig::default() }).expect("valid");
        plant.set_thrust_command(&Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]));
        group.bench_function(format!("max_substep={max_substep}"), |b| {
            b.iter(|| {
                plant.step(black_box(0.01));
                black_box(plant.eta())
            })
        });
    }
    group.finish();

    let mut group = c.benchmark_group("plant_step_0.01s_every_model");
    let mut plant = RapierPlant::new(every_model()).expect("the harbour's ocean is valid");
    plant.set_thrust_command(&Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]));
    group.bench_function("default max_substep", |b| {
        b.iter(|| {
            plant.step(black_box(0.01));
            black_box(plant.eta())
        })
    });
    // What the waves cost, and what the rest costs: every model but the waves, and the waves alone.
    for (name, config) in [
        ("without waves", PlantConfig { waves: None, ..every_model() }),
        ("waves only", PlantConfig { waves: every_model().waves, ..PlantConfig::default() }),
    ] {
        let mut plant = RapierPlant::new(config).expect("valid");
        plant.set_thrust_command(&Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]));
        group.bench_function(name, |b| {
            b.iter(|| {
                plant.step(black_box(0.01));
                black_box(plant.eta())
            })
        });
    }
    // The seabed's cost where it is in reach: every model on, started 1 cm above the seabed with the
    // vertical thrusters pressing the hull down onto it against the waves' lift, so that it is in
    // contact at every sub-step (the plant runs rapier's collision pipeline only within 5 cm of a
    // fixed collider; the runs above fly up away from the seabed, where it does not).
    let resting = {
        let c = every_model();
        let depth = c.eta0[2] + c.params.radius + 0.01;
        PlantConfig {
            seabed: Some(Seabed { depth, friction: 0.5, restitution: 0.0, heights: None }),
            ..c
        }
    };
    let mut plant = RapierPlant::new(resting).expect("valid");
    plant.set_thrust_command(&Thrust::from([0.0, 0.0, 0.0, 0.0, -25.0, -25.0, -25.0, -25.0]));
    plant.step(10.0);
    assert!(plant.contact().0, "resting on the seabed");
    group.bench_function("resting on the seabed", |b| {
        b.iter(|| {
            plant.step(black_box(0.01));
            black_box(plant.eta())
        })
    });
    group.finish();

    // The harbour's wave field alone, at the point and times of one 0.01 s step's four sub-steps:
    // the components summed at each (what the plant did first), and one expansion per step.
    let mut group = c.benchmark_group("wave_field_per_0.01s_step");
    let mut waves = Waves::new(every_model().waves.expect("the harbour has waves")).expect("valid");
    let p = Vec3::new(1.5, 0.2, -1.2);
    let mut t = 100.0;
    group.bench_function("summed at 4 sub-steps", |b| {
        b.iter(|| {
            t += 0.01;
            let mut sum = Vec3::zeros();
            for k in 0..4 {
                sum += waves.kinematics(black_box(&p), t + k as f64 * 0.0025).1;
            }
            black_box(sum)
        })
    });
    group.bench_function("one expansion per step", |b| {
        b.iter(|| {
            t += 0.01;
            waves.start_step();
            let mut sum = Vec3::zeros();
            for k in 0..4 {
                sum += waves.kinematics_in_step(black_box(&p), t + k as f64 * 0.0025).1;
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
