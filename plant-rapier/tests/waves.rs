//! ODIN in waves (docs/ocean.md): nearly neutrally buoyant (ρ∇ = 124.8 kg against m = 125 kg),
//! a sphere in a wave field moves with the water, since the Froude–Krylov and added-mass force
//! (ρ∇ + X_u̇) a_w accelerates its mass and added mass (m + X_u̇) nearly as the water, and the drag
//! pulls it the rest of the way. Without that force it would lag the orbital motion.

use plant_rapier::waves::{WaveConfig, Waves};
use plant_rapier::{PlantConfig, RapierPlant, Vec3, Vec6};

fn sea() -> WaveConfig {
    WaveConfig {
        significant_height: 1.0,
        peak_period: 6.0,
        gamma: 3.3,
        direction: 0.5,
        spreading: 0.0,
        components: 100,
        surface_z: -2.4,
        seed: 9,
    }
}

#[test]
fn a_nearly_neutral_sphere_moves_with_the_water_in_waves() {
    let config = PlantConfig { eta0: Vec6::new(0.0, 0.0, -1.2, 0.0, 0.0, 0.0), waves: Some(sea()), ..PlantConfig::default() };
    let mut plant = RapierPlant::new(config).unwrap();
    let waves = Waves::new(sea()).unwrap();
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for k in 0..6000 {
        plant.step(0.01);
        if k < 1000 {
            continue; // the start from rest
        }
        let eta = plant.eta();
        let (v_water, _) = waves.kinematics(&Vec3::new(eta[0], eta[1], eta[2]), plant.time());
        // The vehicle's horizontal velocity in the earth frame (level attitude: ν's u, v rotated by ψ).
        let (s, c) = eta[5].sin_cos();
        let nu = plant.nu();
        let v = Vec3::new(c * nu[0] - s * nu[1], s * nu[0] + c * nu[1], 0.0);
        let w = Vec3::new(v_water.x, v_water.y, 0.0);
        worst = worst.max((v - w).norm());
        largest = largest.max(w.norm());
    }
    println!("orbital speed up to {largest:.3} m/s, the vehicle off it by at most {worst:.4} m/s");
    assert!(largest > 0.2, "the sea moves the water: {largest}");
    assert!(worst < 0.1 * largest, "the vehicle should move with the water: {worst} vs {largest}");
}

#[test]
fn waves_with_the_same_seed_repeat_and_the_default_sea_is_flat() {
    let run = |waves: Option<WaveConfig>| {
        let mut p = RapierPlant::new(PlantConfig { waves, ..PlantConfig::default() }).unwrap();
        for _ in 0..500 {
            p.step(0.01);
        }
        p.eta()
    };
    assert_eq!(run(Some(sea())), run(Some(sea())));
    assert_ne!(run(Some(sea())), run(Some(WaveConfig { seed: 10, ..sea() })));
    // A flat sea, no thrust, no current: nothing moves ODIN sideways (it only sinks by its 2 N).
    let still = run(None);
    assert_eq!((still[0], still[1]), (1.5, 0.0));
    let wavy = run(Some(sea()));
    assert!((wavy[0] - 1.5).hypot(wavy[1]) > 0.05, "the waves move it: {wavy}");
}
