//! The paper's closed loop through the real controller FMU (built by `cargo xtask fmu`) and the
//! rapier plant: the properties the paper claims for its two cases.

use scenario::cases::health_at;
use scenario::{Case, ControllerKind};
use sim::experiment::{quiet, run_all, ScenarioFile};
use sim::master::RunResult;
use std::path::PathBuf;

fn fmu() -> PathBuf {
    let p = std::env::var_os("ODIN_CONTROLLER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu/OdinRegionController.fmu")));
    assert!(p.exists(), "{} is missing: run `cargo xtask fmu` first", p.display());
    p
}

fn runs() -> Vec<RunResult> {
    let specs = ScenarioFile::default().runs().unwrap();
    run_all(&fmu(), &specs, quiet).unwrap()
}

#[test]
fn paper_cases_hold_through_the_fmu() {
    let results = runs();
    assert_eq!(results.len(), 4);
    for r in &results {
        let late = r.samples.iter().filter(|s| s.t >= 60.0);
        let name = format!("{}_{}", r.spec.case, r.spec.controller);
        assert_eq!(r.samples.len(), 30_001, "{name}: one sample per 0.01 s over 300 s");
        match r.spec.controller {
            ControllerKind::Region => {
                for s in late {
                    // Inside the region (f ≤ 0), recomputed from the recorded pose and path.
                    let f: f64 = s.eta.iter().zip(&s.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>() - 0.25f64.powi(2);
                    assert!(f <= 1e-12, "{name}: outside the region at t = {} (f = {f})", s.t);
                    assert!(s.inside);
                }
            }
            ControllerKind::Conventional => {
                for s in late {
                    assert!(s.error() < 0.06, "{name}: ||eta - eta_d|| = {} at t = {}", s.error(), s.t);
                }
            }
        }
        for s in &r.samples {
            let h = health_at(&r.spec.faults, s.t);
            for i in 0..8 {
                if h[i] == 0.0 {
                    assert_eq!(s.f_th[i], 0.0, "{name}: failed thruster {} commanded at t = {}", i + 1, s.t);
                }
            }
        }
        if r.spec.case == Case::Fault {
            let after = r.samples.iter().filter(|s| s.t >= 120.0).count();
            assert!(after > 18_000 && r.samples.iter().filter(|s| s.t >= 120.0).all(|s| s.f_th[0] == 0.0 && s.f_th[4] == 0.0));
            assert!(r.samples.iter().any(|s| s.t < 120.0 && s.f_th[0] != 0.0), "thruster 1 works before the fault");
        }
    }
}

#[test]
fn a_scenario_with_a_varying_current_replays_from_its_seed_through_the_fmu() {
    use sim::experiment::{CurrentProcessFile, ProcessFile};
    let with = |seed: u64| ScenarioFile {
        duration: 30.0,
        faults: vec!["1@10".into()],
        current_process: Some(CurrentProcessFile {
            speed: ProcessFile { mean: 0.15, sigma: 0.05, time_constant: 10.0, ..ProcessFile::default() },
            direction: ProcessFile { mean: 0.5, sigma: 0.5, time_constant: 10.0, ..ProcessFile::default() },
            seed,
            ..CurrentProcessFile::default()
        }),
        ..ScenarioFile::default()
    };
    let end = |s: &ScenarioFile| -> Vec<[f64; 6]> { run_all(&fmu(), &s.runs().unwrap(), quiet).unwrap().iter().map(|r| r.samples.last().unwrap().eta).collect() };
    let (a, b, other) = (end(&with(3)), end(&with(3)), end(&with(4)));
    assert_eq!(a, b, "one seed, one current, the same four runs bit for bit");
    assert_ne!(a, other, "another seed, another current");
    let steady = end(&ScenarioFile { current_process: None, ..with(3) });
    assert_ne!(a, steady, "the varying current changes the runs");
}

#[test]
fn noisy_sensors_reach_the_controller_and_replay_from_their_seed() {
    let with = |sensors: &str, seed: u64| ScenarioFile { duration: 20.0, faults: vec!["1@10".into()], sensors: sensors.into(), sensor_seed: seed, ..ScenarioFile::default() };
    let thrust = |s: &ScenarioFile| -> Vec<[f64; 8]> { run_all(&fmu(), &s.runs().unwrap(), quiet).unwrap().iter().map(|r| r.samples.last().unwrap().f_th).collect() };
    let (a, b, c) = (thrust(&with("noisy", 2)), thrust(&with("noisy", 2)), thrust(&with("noisy", 3)));
    assert_eq!(a, b, "one seed, the same readings, the same commands");
    assert_ne!(a, c, "another seed, other readings");
    assert_ne!(a, thrust(&with("ideal", 2)), "the controller sees the noisy readings, not the truth");
}

#[test]
fn the_harbour_scenario_runs_end_to_end_with_every_ocean_model_on() {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/harbour.toml"));
    let s = ScenarioFile { duration: 20.0, faults: vec!["1@10".into()], ..ScenarioFile::load(&path).unwrap() };
    let runs = s.runs().unwrap();
    let p = &runs[0].plant;
    assert!(p.seabed.is_some() && !p.obstacles.is_empty() && p.current_process.is_some() && p.waves.is_some() && p.sensors.is_some(), "{p:?}");
    for r in run_all(&fmu(), &runs, quiet).unwrap() {
        assert_eq!(r.samples.len(), 2001);
        for smp in &r.samples {
            assert!(smp.eta.iter().chain(&smp.f_th).all(|x| x.is_finite()));
            // The hull never goes into the seabed beyond rapier's tolerance.
            assert!(smp.eta[2] + 0.31 <= -0.2 + 5e-3, "hull bottom at {} m", smp.eta[2] + 0.31);
        }
    }
}

/// `max_substep` (a scenario key) reaches the plant: the closed loop at one 0.01 s rapier step per
/// communication step stays within the plant's RK4 bound (1 cm, 0.5°) of the default four, yet
/// is not the same run; a sub-step outside (0, 0.01] s, or longer than a noisy sensor's sample
/// period, is refused naming the key.
#[test]
fn a_coarser_max_substep_runs_the_closed_loop_within_the_plants_bound() {
    let with = |h: f64| ScenarioFile { duration: 60.0, faults: vec!["1@30".into(), "5@30".into()], max_substep: h, ..ScenarioFile::default() };
    let specs = with(0.01).runs().unwrap();
    assert_eq!(specs[0].plant.max_substep, 0.01);
    let (fine, coarse) = (run_all(&fmu(), &with(plant_rapier::DEFAULT_MAX_SUBSTEP).runs().unwrap(), quiet).unwrap(), run_all(&fmu(), &specs, quiet).unwrap());
    for (f, c) in fine.iter().zip(&coarse) {
        let (mut position, mut attitude) = (0.0f64, 0.0f64);
        for (a, b) in f.samples.iter().zip(&c.samples) {
            position = position.max((0..3).map(|i| (a.eta[i] - b.eta[i]).powi(2)).sum::<f64>().sqrt());
            attitude = attitude.max((3..6).map(|i| (a.eta[i] - b.eta[i]).abs()).fold(0.0, f64::max));
        }
        let name = &f.spec.label;
        assert!(position < 0.01 && attitude < 0.5f64.to_radians(), "{name}: {position} m, {attitude} rad apart");
        assert!(position > 1e-6, "{name}: the sub-step made no difference ({position} m)");
    }
    for bad in [0.0, -0.001, 0.02, f64::NAN, f64::INFINITY] {
        let e = with(bad).runs().unwrap_err().to_string();
        assert!(e.starts_with("key `max_substep`"), "{bad}: {e}");
    }
    // Noisy sensors sample at the sub-steps: no sub-step longer than the 200 Hz rate sensor's.
    let noisy = |h: f64| ScenarioFile { sensors: "noisy".into(), ..with(h) };
    let e = noisy(0.01).runs().unwrap_err().to_string();
    assert!(e.starts_with("key `max_substep`") && e.contains("angular_rate") && e.contains("0.005"), "{e}");
    assert_eq!(noisy(0.005).runs().unwrap()[0].plant.max_substep, 0.005);
}
