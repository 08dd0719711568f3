//! One 0.01 s communication step of the plant (rapier + hydrodynamics) at the default
//! sub-stepping, and at a few others for the trade-off in docs/plant.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use plant_rapier::{PlantConfig, RapierPlant, Thrust};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("plant_step_0.01s");
    for max_substep in [0.01, 0.005, 0.0025, 0.001] {
        let mut plant = RapierPlant::new(PlantConfig { max_substep, ..PlantConfig::default() }).expect("valid");
        plant.set_thrust_command(&Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]));
        group.bench_function(format!("max_substep={max_substep}"), |b| {
            b.iter(|| {
                plant.step(black_box(0.01));
                black_box(plant.eta())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
