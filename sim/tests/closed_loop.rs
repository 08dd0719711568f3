//! The paper's closed loop through the real controller FMU (built by `cargo xtask fmu`) and the
//! rapier plant: the properties the paper claims for its two cases.

use run_record::metrics::{theta_bounds, Metrics, REGION_SCALE};
use run_record::Sample;
use scenario::cases::health_at;
use scenario::{Case, ControllerKind};
use sim::experiment::{quiet, run_all, ScenarioFile};
use sim::master::RunResult;
use std::path::PathBuf;

fn fmu() -> PathBuf {
    let p = std::env::var_os("ODIN_CONTROLLER_FMU").map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../target/fmu/OdinRegionController.fmu"
        ))
    });
    assert!(p.exists(), "{} is missing: run `cargo xtask fmu` first", p.display());
    p
}

fn runs() -> Vec<RunResult> {
    let specs = ScenarioFile::default().runs().unwrap();
    run_all(&fmu(), &specs, quiet).unwrap()
}

/// A run's metrics as summary.json computes them (θ̂ against law 1's default bounds).
fn metrics(r: &RunResult) -> Metrics {
    let (lo, hi) = theta_bounds(&vehicle::OdinParams::paper().theta().into());
    let fault_time = r.spec.faults.iter().map(|f| f.time).reduce(f64::min);
    Metrics::compute(&r.samples, r.spec.step, fault_time, r.spec.kappa_r, &lo, &hi)
}

/// With ideal sensors the controller is given the true state, so the region it judged is the
/// true one: its own region_f (in its arithmetic) equals the true f bit for bit at every sample,
/// and every true figure equals its `_measured` twin.
fn truth_is_what_the_controller_saw(r: &RunResult) {
    let name = &r.spec.label;
    for s in &r.samples {
        assert_eq!(
            (s.eta_measured, s.nu_measured),
            (s.eta, s.nu),
            "{name}: ideal sensors at t = {}",
            s.t
        );
        let f = s.region_f_true(r.spec.kappa_r, &REGION_SCALE);
        assert_eq!(
            f.to_bits(),
            s.region_f.to_bits(),
            "{name}: true f {f}, the controller's {} at t = {}",
            s.region_f,
            s.t
        );
        assert_eq!(f <= 0.0, s.inside, "{name} at t = {}", s.t);
    }
    let m = metrics(r);
    let twins: Vec<&str> =
        Metrics::NAMES.iter().filter_map(|n| n.strip_suffix("_measured")).collect();
    assert_eq!(twins.len(), 12);
    for base in twins {
        let (a, b) = (m.get(base).unwrap(), m.get(&format!("{base}_measured")).unwrap());
        assert!(a == b || (a.is_nan() && b.is_nan()), "{name}: {base} {a} against {b} measured");
    }
}

#[test]
fn paper_cases_hold_through_the_fmu() {
    let results = runs();
    assert_eq!(results.len(), 4);
    for r in &results {
        truth_is_what_the_controller_saw(r);
        let late = r.samples.iter().filter(|s| s.t >= 60.0);
        let name = format!("{}_{}", r.spec.case, r.spec.controller);
        assert_eq!(r.samples.len(), 30_001, "{name}: one sample per 0.01 s over 300 s");
        match r.spec.controller {
            ControllerKind::Region => {
                for s in late {
                    // Inside the region (f ≤ 0), recomputed from the recorded pose and path.
                    let f: f64 =
                        s.eta.iter().zip(&s.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
                            - 0.25f64.powi(2);
                    assert!(f <= 1e-12, "{name}: outside the region at t = {} (f = {f})", s.t);
                    assert!(s.inside);
                }
            }
            ControllerKind::Conventional => {
                for s in late {
                    assert!(
                        s.error() < 0.06,
                        "{name}: ||eta - eta_d|| = {} at t = {}",
                        s.error(),
                        s.t
                    );
                }
            }
        }
        for s in &r.samples {
            let h = health_at(&r.spec.faults, s.t);
            for i in 0..8 {
                if h[i] == 0.0 {
                    assert_eq!(
                        s.f_th[i],
                        0.0,
                        "{name}: failed thruster {} commanded at t = {}",
                        i + 1,
                        s.t
                    );
                }
            }
        }
        if r.spec.case == Case::Fault {
            let after = r.samples.iter().filter(|s| s.t >= 120.0).count();
            assert!(
                after > 18_000
                    && r.samples
                        .iter()
                        .filter(|s| s.t >= 120.0)
                        .all(|s| s.f_th[0] == 0.0 && s.f_th[4] == 0.0)
            );
            assert!(
                r.samples.iter().any(|s| s.t < 120.0 && s.f_th[0] != 0.0),
                "thruster 1 works before the fault"
            );
        }
    }
}

#[test]
fn a_scenario_with_a_varying_current_replays_from_its_seed_through_the_fmu() {
    let with = |seed: u64| {
        ScenarioFile {
        duration: 30.0,
        faults: vec!["1@10".into()],
        current_process: Some(
            toml::from_str(&format!(
                "seed = {seed}\nspeed = {{ mean = 0.15, sigma = 0.05, time_constant = 10.0 }}\ndirection = {{ mean = 0.5, sigma = 0.5, time_constant = 10.0 }}\n"
            ))
            .unwrap(),
        ),
        ..ScenarioFile::default()
    }
    };
    let end = |s: &ScenarioFile| -> Vec<[f64; 6]> {
        run_all(&fmu(), &s.runs().unwrap(), quiet)
            .unwrap()
            .iter()
            .map(|r| r.samples.last().unwrap().eta)
            .collect()
    };
    let (a, b, other) = (end(&with(3)), end(&with(3)), end(&with(4)));
    assert_eq!(a, b, "one seed, one current, the same four runs bit for bit");
    assert_ne!(a, other, "another seed, another current");
    let steady = end(&ScenarioFile { current_process: None, ..with(3) });
    assert_ne!(a, steady, "the varying current changes the runs");
}

#[test]
fn noisy_sensors_reach_the_controller_and_replay_from_their_seed() {
    let with = |sensors: &str, seed: u64| ScenarioFile {
        duration: 20.0,
        faults: vec!["1@10".into()],
        sensors: sensors.into(),
        sensor_seed: seed,
        ..ScenarioFile::default()
    };
    let thrust = |s: &ScenarioFile| -> Vec<[f64; 8]> {
        run_all(&fmu(), &s.runs().unwrap(), quiet)
            .unwrap()
            .iter()
            .map(|r| r.samples.last().unwrap().f_th)
            .collect()
    };
    let (a, b, c) =
        (thrust(&with("noisy", 2)), thrust(&with("noisy", 2)), thrust(&with("noisy", 3)));
    assert_eq!(a, b, "one seed, the same readings, the same commands");
    assert_ne!(a, c, "another seed, other readings");
    assert_ne!(
        a,
        thrust(&with("ideal", 2)),
        "the controller sees the noisy readings, not the truth"
    );
}

/// With noisy sensors the region figures score the true pose: the fraction inside after 60 s
/// recomputed here from the recorded true η and η_d is the metric, and the controller's own
/// judgement (from its readings) is the `_measured` one, another figure for the region runs.
#[test]
fn with_noisy_sensors_the_region_figures_score_the_true_pose_not_the_readings() {
    // Law 1, as the harbour runs it (the paper's law, fed the noisy readings, lets θ̂ run away).
    let s = ScenarioFile {
        duration: 90.0,
        faults: vec!["1@30".into()],
        sensors: "noisy".into(),
        law: scenario::Law::Robust,
        ..ScenarioFile::default()
    };
    for r in run_all(&fmu(), &s.runs().unwrap(), quiet).unwrap() {
        let (name, kappa) = (&r.spec.label, r.spec.kappa_r);
        let m = metrics(&r);
        let late: Vec<&Sample> = r.samples.iter().filter(|s| s.t >= 60.0).collect();
        let truly_inside = late
            .iter()
            .filter(|s| {
                s.eta.iter().zip(&s.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
                    <= kappa * kappa
            })
            .count();
        let judged_inside = late.iter().filter(|s| s.inside).count();
        let n = late.len() as f64;
        assert_eq!(late.len(), 3001, "{name}");
        assert_eq!(m.fraction_inside_after_60s, truly_inside as f64 / n, "{name}");
        assert_eq!(m.fraction_inside_after_60s_measured, judged_inside as f64 / n, "{name}");
        // The readings are not the truth, and the measured errors are those of the readings.
        assert!(
            late.iter().all(|s| s.eta_measured != s.eta),
            "{name}: a reading equal to the truth"
        );
        let seen = late
            .iter()
            .map(|s| {
                s.eta_measured
                    .iter()
                    .zip(&s.eta_d)
                    .map(|(a, b)| (a - b).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .fold(0.0, f64::max);
        assert_eq!(m.max_error_after_60s_measured, seen, "{name}");
        if r.spec.controller == ControllerKind::Region {
            assert_ne!(
                m.fraction_inside_after_60s, m.fraction_inside_after_60s_measured,
                "{name}: {m:?}"
            );
        }
    }
}

#[test]
fn the_harbour_scenario_runs_end_to_end_with_every_ocean_model_on() {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/harbour.toml"));
    let s = ScenarioFile {
        duration: 20.0,
        faults: vec!["1@10".into()],
        ..ScenarioFile::load(&path).unwrap()
    };
    let runs = s.runs().unwrap();
    let p = &runs[0].plant;
    assert!(
        p.seabed.is_some()
            && !p.obstacles.is_empty()
            && p.current_process.is_some()
            && p.waves.is_some()
            && p.sensors.is_some(),
        "{p:?}"
    );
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
    let with = |h: f64| ScenarioFile {
        duration: 60.0,
        faults: vec!["1@30".into(), "5@30".into()],
        max_substep: h,
        ..ScenarioFile::default()
    };
    let specs = with(0.01).runs().unwrap();
    assert_eq!(specs[0].plant.max_substep, 0.01);
    let (fine, coarse) = (
        run_all(&fmu(), &with(plant_rapier::DEFAULT_MAX_SUBSTEP).runs().unwrap(), quiet).unwrap(),
        run_all(&fmu(), &specs, quiet).unwrap(),
    );
    for (f, c) in fine.iter().zip(&coarse) {
        let (mut position, mut attitude) = (0.0f64, 0.0f64);
        for (a, b) in f.samples.iter().zip(&c.samples) {
            position =
                position.max((0..3).map(|i| (a.eta[i] - b.eta[i]).powi(2)).sum::<f64>().sqrt());
            attitude =
                attitude.max((3..6).map(|i| (a.eta[i] - b.eta[i]).abs()).fold(0.0, f64::max));
        }
        let name = &f.spec.label;
        assert!(
            position < 0.01 && attitude < 0.5f64.to_radians(),
            "{name}: {position} m, {attitude} rad apart"
        );
        assert!(position > 1e-6, "{name}: the sub-step made no difference ({position} m)");
    }
    for bad in [0.0, -0.001, 0.02, f64::NAN, f64::INFINITY] {
        let e = with(bad).runs().unwrap_err().to_string();
        assert!(e.starts_with("key `max_substep`"), "{bad}: {e}");
    }
    // Noisy sensors read at their own instants: any sub-step in range goes with them, even one
    // longer than the 200 Hz rate sensor's period.
    let noisy = |h: f64| ScenarioFile { sensors: "noisy".into(), ..with(h) };
    assert_eq!(noisy(0.01).runs().unwrap()[0].plant.max_substep, 0.01);
    assert!(noisy(0.02).runs().unwrap_err().to_string().starts_with("key `max_substep`"));
}

/// The true 6-DOF region membership after 60 s, recomputed from the recorded true η and η_d
/// against the scored κ_r (not from the controller's flag, which judges its own smaller region).
fn truly_inside_after_60s(r: &RunResult) -> f64 {
    let late: Vec<&Sample> = r.samples.iter().filter(|s| s.t >= 60.0).collect();
    let k = r.spec.kappa_r;
    late.iter()
        .filter(|s| s.eta.iter().zip(&s.eta_d).map(|(a, b)| (a - b).powi(2)).sum::<f64>() <= k * k)
        .count() as f64
        / late.len() as f64
}

fn total_input(r: &RunResult) -> f64 {
    metrics(r).total_input_ns
}

/// docs/navigation.md's targets in the harbour (law 1, the wave filter, 300 s), measured on the
/// true state: region control spends at most 1500 N·s without a fault and no more than tracking
/// on the same sea, tracking at most 2000 N·s, and the true pose is inside the 0.25 m region at
/// least 95 % of the time after 60 s; without the observer the same controller spends about ten
/// times as much and is inside far less often.
#[test]
fn in_the_harbour_the_wave_filter_lets_region_control_ride_the_sea() {
    let path = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/harbour.toml"));
    let base = ScenarioFile { law: scenario::Law::Robust, ..ScenarioFile::load(&path).unwrap() };
    let with = ScenarioFile { observer: navigation::ObserverKind::WaveFilter, ..base.clone() };
    let find = |rs: &[RunResult], case: Case, c: ControllerKind| {
        rs.iter().position(|r| r.spec.case == case && r.spec.controller == c).unwrap()
    };
    let filtered = run_all(&fmu(), &with.runs().unwrap(), quiet).unwrap();
    let raw = run_all(&fmu(), &base.runs().unwrap(), quiet).unwrap();
    let region = &filtered[find(&filtered, Case::NoFault, ControllerKind::Region)];
    let tracking = &filtered[find(&filtered, Case::NoFault, ControllerKind::Conventional)];
    let raw_region = &raw[find(&raw, Case::NoFault, ControllerKind::Region)];
    let (e_reg, e_trk, e_raw) =
        (total_input(region), total_input(tracking), total_input(raw_region));
    let (in_reg, in_raw) = (truly_inside_after_60s(region), truly_inside_after_60s(raw_region));
    eprintln!("harbour, no fault: region {e_reg:.1} N·s (inside {in_reg:.3}), tracking {e_trk:.1}; raw readings {e_raw:.1} (inside {in_raw:.3})");
    assert!(
        e_reg <= 1500.0 && e_trk <= 2000.0 && e_reg <= e_trk,
        "region {e_reg}, tracking {e_trk}"
    );
    assert!(in_reg >= 0.95, "true inside {in_reg}");
    assert!(e_raw > 5.0 * e_reg && in_raw < in_reg, "raw {e_raw} N·s inside {in_raw}");
    // With thrusters 1 and 5 failing at 120 s region control still spends no more than tracking.
    let (f_reg, f_trk) = (
        total_input(&filtered[find(&filtered, Case::Fault, ControllerKind::Region)]),
        total_input(&filtered[find(&filtered, Case::Fault, ControllerKind::Conventional)]),
    );
    eprintln!("harbour, fault: region {f_reg:.1} N·s, tracking {f_trk:.1}");
    assert!(f_reg <= f_trk, "fault: region {f_reg}, tracking {f_trk}");
    // The summary's figure is the same recomputation (it scores the truth); the controller's own
    // flag judged the smaller region it was given and says inside more often.
    let m = metrics(region);
    assert_eq!(m.fraction_inside_after_60s, in_reg);
    assert!(m.fraction_inside_after_60s_measured > in_reg, "{m:?}");
}

/// In calm water with ideal sensors the observer has no sea to filter: law 1's saving against
/// the paper's tracking (law 0, κ_r = 0.001) stays at least 10 % and moves by less than one
/// point (measured: 10.12 % without, 10.29 % with it: docs/navigation.md, "a consistent output").
#[test]
fn in_calm_water_the_observer_keeps_law_1s_saving() {
    let only = |s: ScenarioFile, c: ControllerKind| {
        let spec = s
            .runs()
            .unwrap()
            .into_iter()
            .find(|r| r.case == Case::NoFault && r.controller == c)
            .unwrap();
        total_input(&run_all(&fmu(), &[spec], quiet).unwrap()[0])
    };
    let paper_tracking = only(ScenarioFile::default(), ControllerKind::Conventional);
    let law1 = ScenarioFile { law: scenario::Law::Robust, ..ScenarioFile::default() };
    let plain = only(law1.clone(), ControllerKind::Region);
    let filtered = only(
        ScenarioFile { observer: navigation::ObserverKind::WaveFilter, ..law1 },
        ControllerKind::Region,
    );
    let (s_plain, s_filtered) = (1.0 - plain / paper_tracking, 1.0 - filtered / paper_tracking);
    eprintln!("calm: paper's tracking {paper_tracking:.2}, law 1 {plain:.2} ({:.2} %), with the wave filter {filtered:.2} ({:.2} %)", 100.0 * s_plain, 100.0 * s_filtered);
    assert!(
        s_filtered >= 0.10 && (s_plain - s_filtered).abs() < 0.01,
        "saving {s_plain} without, {s_filtered} with the observer"
    );
}
