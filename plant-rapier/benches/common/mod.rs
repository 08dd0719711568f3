//! What the plant benches share: the plant with every ocean model on.

use plant_rapier::config::Seabed;
use plant_rapier::ocean::{CurrentProcessConfig, GaussMarkov};
use plant_rapier::sensors::SensorsConfig;
use plant_rapier::thrusters::{ThrusterDynamics, Yoerger};
use plant_rapier::waves::WaveConfig;
use plant_rapier::PlantConfig;

/// scenarios/harbour.toml's ocean (with the scenario file's defaults for what it leaves out) and
/// Yoerger's rotors: every model the plant has, on at once.
pub fn every_model() -> PlantConfig {
    let process = |mean: f64, sigma: f64, time_constant: f64, min: f64, max: f64| GaussMarkov {
        mean,
        sigma,
        time_constant,
        min,
        max,
    };
    PlantConfig {
        current_process: Some(CurrentProcessConfig {
            speed: process(0.1, 0.03, 60.0, 0.0, 0.25),
            direction: process(0.8, 0.3, 120.0, f64::NEG_INFINITY, f64::INFINITY),
            vertical_direction: GaussMarkov::constant(0.0),
            depth_gradient: 0.0,
            seed: 2,
        }),
        thruster_dynamics: ThrusterDynamics::Yoerger(Yoerger {
            alpha: 0.05,
            k_forward: 1e-3,
            k_reverse: 5e-4,
            dead_zone: 0.0,
        }),
        seabed: Some(Seabed { depth: -0.2, friction: 0.5, restitution: 0.0, heights: None }),
        sensors: Some(SensorsConfig { seed: 1, ..SensorsConfig::default() }),
        waves: Some(WaveConfig {
            significant_height: 0.3,
            peak_period: 4.0,
            gamma: 3.3,
            direction: 0.5,
            spreading: 0.2,
            components: 100,
            surface_z: -2.4,
            seed: 3,
        }),
        ..PlantConfig::default()
    }
}
