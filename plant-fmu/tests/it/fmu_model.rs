//! `PlantModel` through the `fmi_shell::Model` trait, as the FMI adapter drives it, compared
//! with the `RapierPlant` it wraps.

use fmi_shell::{Causality, Initial, Model, Start, Variability};
use plant_fmu::*;
use plant_rapier::thrusters::{Bessa, ThrusterDynamics};
use plant_rapier::{PlantConfig, RapierPlant, Thrust, Vec6};

fn by_name(name: &str) -> u32 {
    PlantModel::variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no {name}"))
        .value_reference
}

#[test]
fn variable_table_is_the_specified_one() {
    let vars = PlantModel::variables();
    assert!(vars.windows(2).all(|w| w[0].value_reference < w[1].value_reference));
    let count = |c: Causality| vars.iter().filter(|v| v.causality == c).count();
    assert_eq!(count(Causality::Input), 8 + 8 + 3);
    // η, ν, the seabed's contact flag and force, the measured η and ν, the reported health, the
    // sensors' reading counts, the accelerometers' reading and count.
    assert_eq!(count(Causality::Output), 12 + 1 + 3 + 12 + 8 + 5 + 3 + 1);
    // 14 of the plant, 16 Reals and 2 Integers of the varying current, 4 Reals and an Integer of
    // the thrusters' dynamics, 3 Reals and an Integer of the seabed.
    // ... and 15 Reals and 2 Integers of the sensors.
    // ... and 6 Reals and 3 Integers of the waves, and the fault's time and 8 healths.
    // ... and 5 Reals of Bessa's thruster, and 4 obstacle slots (an Integer shape, 3 + 3 + 1
    // Reals each) with 2 shared Reals.
    // ... and 7 Reals of the accelerometers and the sensors' options.
    assert_eq!(
        count(Causality::Parameter),
        14 + 16 + 2 + 4 + 1 + 3 + 1 + 15 + 2 + 6 + 3 + 1 + 8 + 5 + 4 * 8 + 2 + 7
    );
    // The variables added after reported_health come after it, in one run to the end.
    assert_eq!(VR_THRUSTER_INERTIA, VR_REPORTED_HEALTH + 8);
    assert_eq!(VR_SENSOR_COUNT, VR_OBSTACLE_RESTITUTION + 1);
    assert_eq!(VR_ACCELEROMETER_SIGMA, VR_SENSOR_COUNT + 5);
    assert_eq!(vars.last().unwrap().value_reference, VR_ACCELEROMETER_COUNT);
    for v in vars {
        let not_real = [
            "current_model",
            "current_seed",
            "thruster_model",
            "seabed_model",
            "contact",
            "sensors_model",
            "sensors_seed",
            "wave_model",
            "wave_seed",
            "wave_components",
        ]
        .contains(&v.name.as_str())
            || v.name.starts_with("obstacle_shape[")
            || v.name.starts_with("sensor_count[")
            || v.name == "accelerometer_count";
        assert!(matches!(v.start, Start::Real(_)) != not_real, "{}", v.name);
        match v.causality {
            Causality::Output if v.name == "contact" => {
                assert!(
                    !v.feedthrough
                        && v.initial == Some(Initial::Calculated)
                        && v.start == Start::Boolean(None)
                );
                assert_eq!(v.variability, Variability::Discrete);
            }
            Causality::Output
                if v.name.starts_with("sensor_count[") || v.name == "accelerometer_count" =>
            {
                assert!(
                    !v.feedthrough
                        && v.initial == Some(Initial::Calculated)
                        && v.start == Start::Integer(None),
                    "{}",
                    v.name
                );
                assert_eq!(v.variability, Variability::Discrete);
            }
            Causality::Output => {
                assert!(
                    !v.feedthrough
                        && v.initial == Some(Initial::Calculated)
                        && v.start == Start::Real(None),
                    "{}",
                    v.name
                );
                // The fault schedule's health changes only at fault_time.
                let discrete = v.name.starts_with("reported_health[");
                assert_eq!(
                    v.variability,
                    if discrete { Variability::Discrete } else { Variability::Continuous },
                    "{}",
                    v.name
                );
            }
            Causality::Parameter => assert_eq!(v.variability, Variability::Fixed, "{}", v.name),
            _ => {}
        }
        if let Some(u) = v.unit {
            assert!(
                PlantModel::info().units.iter().any(|d| d.name == u),
                "{} has undeclared unit {u}",
                v.name
            );
        }
    }
    for i in 1..=8 {
        let h = &vars[by_name(&format!("thruster_health[{i}]")) as usize];
        assert_eq!(h.start, Start::Real(Some(1.0)));
        assert_eq!(vars[by_name(&format!("F_th[{i}]")) as usize].unit, Some("N"));
    }
    let d = PlantConfig::default();
    for i in 0..6 {
        assert_eq!(
            vars[by_name(&format!("eta_start[{}]", i + 1)) as usize].start,
            Start::Real(Some(d.eta0[i]))
        );
    }
    assert_eq!(vars[by_name("eta[4]") as usize].unit, Some("rad"));
    assert_eq!(vars[by_name("nu[6]") as usize].unit, Some("rad/s"));
    assert_eq!(vars[by_name("thruster_time_constant") as usize].unit, Some("s"));
    let info = PlantModel::info();
    assert_eq!((info.model_identifier, info.model_name), ("OdinPlant", "OdinPlant"));
    assert_eq!(info.default_experiment, (0.0, 300.0, 0.01));
    // SI exponents: N = kg m s⁻².
    let n = info.units.iter().find(|u| u.name == "N").unwrap();
    assert_eq!((n.kg, n.m, n.s, n.rad), (1, 1, -2, 0));
}

#[test]
fn model_steps_exactly_like_the_plant() {
    let mut m = PlantModel::new();
    let eta0 = Vec6::new(0.5, -0.3, 2.0, 0.05, -0.02, 1.0);
    for i in 0..6 {
        m.set_real(VR_ETA_START + i, eta0[i as usize]).unwrap();
    }
    m.set_real(VR_TIME_CONSTANT, 0.2).unwrap();
    // Before initialization the outputs read as the start values.
    assert_eq!(m.get_real(VR_ETA + 5).unwrap(), 1.0);
    m.exit_initialization(0.0).unwrap();
    let mut plant =
        RapierPlant::new(PlantConfig { eta0, time_constant: 0.2, ..Default::default() }).unwrap();
    let f = Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]);
    let mut h = Thrust::repeat(1.0);
    for k in 0..500 {
        if k == 200 {
            h[2] = 0.0;
            m.set_real(VR_HEALTH + 2, 0.0).unwrap();
            m.set_real(VR_CURRENT, 0.1).unwrap();
            plant.try_set_current(&plant_rapier::Vec3::new(0.1, 0.0, 0.0)).unwrap();
        }
        for i in 0..8 {
            m.set_real(VR_F_TH + i, f[i as usize] * (k as f64 * 0.01).cos()).unwrap();
        }
        plant.set_thrust_command(&(f * (k as f64 * 0.01).cos()));
        plant.set_health(&h);
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        plant.step(0.01);
    }
    for i in 0..6 {
        assert_eq!(m.get_real(VR_ETA + i).unwrap(), plant.eta()[i as usize]);
        assert_eq!(m.get_real(VR_NU + i).unwrap(), plant.nu()[i as usize]);
    }
}

#[test]
fn bad_parameters_and_inputs_are_errors() {
    let mut m = PlantModel::new();
    m.set_real(VR_F_MAX, 0.0).unwrap();
    assert!(m.exit_initialization(0.0).is_err());
    let mut m = PlantModel::new();
    assert!(m.set_real(VR_HEALTH, 1.5).is_err());
    assert!(m.set_real(VR_HEALTH, -0.1).is_err());
    assert!(m.set_real(VR_ETA, 1.0).is_err(), "outputs are not settable");
    assert!(m.get_real(999).is_err());
    assert!(m.do_step(0.0, 0.01).is_err(), "no plant before initialization");
    m.exit_initialization(0.0).unwrap();
    assert!(m.do_step(0.0, -1.0).is_err());
}

#[test]
fn serialized_state_continues_identically() {
    let mut m = PlantModel::new();
    m.exit_initialization(0.0).unwrap();
    m.set_real(VR_F_TH, 5.0).unwrap();
    m.do_step(0.0, 0.37).unwrap();
    let bytes = m.serialize().unwrap();
    let mut copy = PlantModel::deserialize(&bytes).unwrap();
    for k in 0..50 {
        m.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
    }
    for vr in (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6) {
        assert_eq!(m.get_real(vr).unwrap(), copy.get_real(vr).unwrap());
    }
    assert!(PlantModel::deserialize(&bytes[..bytes.len() - 8]).is_err());
    assert!(PlantModel::deserialize(&[1, 2, 3]).is_err());
    // Before initialization too.
    let fresh = PlantModel::new();
    assert!(PlantModel::deserialize(&fresh.serialize().unwrap()).unwrap().plant().is_none());
}

/// As the controller's check: the published plant description (tests/landed/) keeps every
/// variable's value reference, type, causality, variability, unit, start and bounds.
#[test]
fn the_published_variables_keep_their_value_references_and_types() {
    let landed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/landed/OdinPlant-fmi2.xml"
    ))
    .expect("landed plant description");
    let kept =
        fmi_shell::compat::keeps_promises(&landed, &fmi_shell::model_description::<PlantModel>());
    assert!(kept.is_ok(), "FMI 2.0 plant:\n{}", kept.unwrap_err());
    let landed3 = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/landed/OdinPlant-fmi3.xml"
    ))
    .expect("landed FMI 3.0 plant description");
    let kept3 =
        fmi_shell::compat::keeps_promises(&landed3, &fmi_shell::model_description3::<PlantModel>());
    assert!(kept3.is_ok(), "FMI 3.0 plant:\n{}", kept3.unwrap_err());
}

/// The plant with `current_model = 1` (a Gauss–Markov current) for 40 s of 0.01 s steps:
/// (η, ν) at the end.
fn varying_current_run(seed: i32, sigma: f64) -> (PlantModel, Vec<f64>) {
    let mut m = PlantModel::new();
    m.set_integer(VR_CURRENT_MODEL, 1).unwrap();
    m.set_integer(VR_CURRENT_SEED, seed).unwrap();
    for (i, (mean, s)) in [(0.2, sigma), (0.8, 3.0 * sigma), (0.0, 0.0)].into_iter().enumerate() {
        m.set_real(VR_CURRENT_MEAN + i as u32, mean).unwrap();
        m.set_real(VR_CURRENT_SIGMA + i as u32, s).unwrap();
        m.set_real(VR_CURRENT_TIME_CONSTANT + i as u32, 5.0).unwrap();
    }
    m.exit_initialization(0.0).unwrap();
    for k in 0..4000 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    let out =
        (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6).map(|vr| m.get_real(vr).unwrap()).collect();
    (m, out)
}

#[test]
fn a_varying_current_is_reproducible_from_its_seed_and_continues_from_a_serialized_state() {
    let (_, a) = varying_current_run(5, 0.05);
    let (_, b) = varying_current_run(5, 0.05);
    let (_, c) = varying_current_run(6, 0.05);
    let (_, steady) = varying_current_run(5, 0.0);
    assert_eq!(a, b, "the same seed, the same current, bit for bit");
    assert_ne!(a, c, "another seed, another current");
    // The current moves the vehicle (0.2 m/s for 40 s), and its noise moves it elsewhere than
    // the steady current does.
    assert!(a[0].hypot(a[1]) > 2.0, "{a:?}");
    assert!((a[0] - steady[0]).hypot(a[1] - steady[1]) > 0.05, "{a:?} vs {steady:?}");
    // Serialized mid-run, the copy continues the noise stream exactly.
    let (mut m, _) = varying_current_run(9, 0.05);
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    for k in 4000..4500 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    for vr in (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6) {
        assert_eq!(m.get_real(vr).unwrap(), copy.get_real(vr).unwrap());
    }
    assert_eq!(copy.get_integer(VR_CURRENT_SEED).unwrap(), 9);
}

#[test]
fn bad_current_parameters_are_refused_by_name() {
    let mut m = PlantModel::new();
    let e = m.check_real(VR_CURRENT_SIGMA + 1, -0.1).unwrap_err();
    assert!(e.message.contains("current_sigma[2]"), "{}", e.message);
    assert!(m
        .check_real(VR_CURRENT_TIME_CONSTANT, 0.0)
        .unwrap_err()
        .message
        .contains("current_time_constant[1]"));
    assert!(m.check_integer(VR_CURRENT_MODEL, 2).unwrap_err().message.contains("current_model"));
    // min <= mean <= max is checked when the plant is built, naming the three.
    m.set_integer(VR_CURRENT_MODEL, 1).unwrap();
    m.set_real(VR_CURRENT_MEAN, 3.0).unwrap();
    let e = m.exit_initialization(0.0).unwrap_err();
    assert!(
        e.message.contains("current_min[1] <= current_mean[1] <= current_max[1]"),
        "{}",
        e.message
    );
    // With current_model = 0 the same numbers are not used, and the plant is built.
    m.set_integer(VR_CURRENT_MODEL, 0).unwrap();
    m.exit_initialization(0.0).unwrap();
}

#[test]
fn yoergers_rotor_in_the_fmu_slows_small_commands_and_its_state_survives_serialization() {
    // 5 N on thruster 1 for 0.5 s: the lag of 0.1 s is nearly there; Yoerger's rotor at 5 N
    // (time constant 1 / (2 alpha Omega) = 0.14 s, but starting from rest far slower) is not.
    let surge_after = |model: i32| {
        let mut m = PlantModel::new();
        m.set_real(VR_TIME_CONSTANT, 0.1).unwrap();
        m.set_integer(VR_THRUSTER_MODEL, model).unwrap();
        m.exit_initialization(0.0).unwrap();
        m.set_real(VR_F_TH, 5.0).unwrap();
        for k in 0..50 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        (m.get_real(VR_NU).unwrap(), m)
    };
    let (lag, _) = surge_after(0);
    let (rotor, mut m) = surge_after(1);
    assert!(rotor.abs() < 0.8 * lag.abs(), "rotor {rotor} vs lag {lag}");
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    assert_eq!(copy.get_integer(VR_THRUSTER_MODEL).unwrap(), 1);
    for k in 50..150 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    for vr in (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6) {
        assert_eq!(m.get_real(vr).unwrap(), copy.get_real(vr).unwrap());
    }
    // Bad numbers are refused by name.
    let m = PlantModel::new();
    assert!(m.check_real(VR_THRUSTER_ALPHA, 0.0).unwrap_err().message.contains("thruster_alpha"));
    assert!(m
        .check_real(VR_THRUSTER_DEAD_ZONE, -1.0)
        .unwrap_err()
        .message
        .contains("thruster_dead_zone"));
    assert!(m.check_integer(VR_THRUSTER_MODEL, 3).unwrap_err().message.contains("thruster_model"));
}

#[test]
fn the_fmu_reports_what_its_sensors_measure_and_replays_them() {
    let run = |model: i32, seed: i32| {
        let mut m = PlantModel::new();
        m.set_integer(VR_SENSORS_MODEL, model).unwrap();
        m.set_integer(VR_SENSORS_SEED, seed).unwrap();
        m.exit_initialization(0.0).unwrap();
        m.set_real(VR_F_TH, 5.0).unwrap();
        for k in 0..300 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        m
    };
    let measured = |m: &mut PlantModel| {
        (VR_ETA_MEASURED..VR_ETA_MEASURED + 12)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    let truth = |m: &mut PlantModel| {
        (VR_ETA..VR_ETA + 6)
            .chain(VR_NU..VR_NU + 6)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    // Ideal: the measured state is the true one.
    let mut ideal = run(0, 1);
    assert_eq!(measured(&mut ideal), truth(&mut ideal));
    // Noisy: off the truth by about the sensors' sigma, and the same for the same seed.
    let (mut a, mut b, mut c) = (run(1, 1), run(1, 1), run(1, 2));
    let (ma, ta) = (measured(&mut a), truth(&mut a));
    assert!((ma[0] - ta[0]).abs() < 0.5 && ma[0] != ta[0], "x: {} vs {}", ma[0], ta[0]);
    assert_eq!(ma, measured(&mut b));
    assert_ne!(ma, measured(&mut c));
    // The readings continue from a serialized state.
    let mut copy = PlantModel::deserialize(&a.serialize().unwrap()).unwrap();
    for k in 300..500 {
        a.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert_eq!(measured(&mut a), measured(&mut copy));
    assert!(PlantModel::new()
        .check_real(VR_SENSOR_RATE + 3, 0.0)
        .unwrap_err()
        .message
        .contains("sensor_rate[4]"));
}

/// The readings' counts of a model: sensor_count[1..5].
fn counts(m: &mut PlantModel) -> Vec<i32> {
    (VR_SENSOR_COUNT..VR_SENSOR_COUNT + 5).map(|vr| m.get_integer(vr).unwrap()).collect()
}

#[test]
fn sensor_count_steps_on_each_new_reading_and_continues_from_a_serialized_state() {
    // Rates that share no grid with the 0.01 s steps or the 2.5 ms sub-steps, two above them.
    let rates = [3.0, 7.0, 200.0, 13.0, 531.0];
    let mut m = PlantModel::new();
    m.set_integer(VR_SENSORS_MODEL, 1).unwrap();
    for (g, r) in rates.iter().enumerate() {
        m.check_real(VR_SENSOR_RATE + g as u32, *r).unwrap();
        m.set_real(VR_SENSOR_RATE + g as u32, *r).unwrap();
    }
    assert_eq!(counts(&mut m), [1; 5], "the readings at t = 0, before the plant is built");
    m.exit_initialization(0.0).unwrap();
    let measured = |m: &mut PlantModel| {
        (VR_ETA_MEASURED..VR_ETA_MEASURED + 12)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    // Reading n of a group is at n / rate: by t, floor(t rate) + 1 of them.
    let expected = |t: f64| rates.map(|r| (t * r + 1e-9).floor() as i32 + 1);
    let mut before = (counts(&mut m), measured(&mut m));
    for k in 0..300 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        let now = (counts(&mut m), measured(&mut m));
        assert_eq!(now.0, expected((k + 1) as f64 * 0.01), "t = {}", (k + 1) as f64 * 0.01);
        // The position fix (x, y) is new exactly when its count moved.
        assert_eq!(
            now.0[0] != before.0[0],
            now.1[0] != before.1[0] && now.1[1] != before.1[1],
            "step {k}"
        );
        before = now;
    }
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    for k in 300..500 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
        assert_eq!(counts(&mut copy), expected((k + 1) as f64 * 0.01));
        assert_eq!((counts(&mut m), measured(&mut m)), (counts(&mut copy), measured(&mut copy)));
    }
    assert!(m.set_integer(VR_SENSOR_COUNT, 3).is_err(), "an output");
    // Ideal sensors: the true state is new after every sub-step (four of 2.5 ms in each 0.01 s).
    let mut ideal = PlantModel::new();
    ideal.exit_initialization(0.0).unwrap();
    for k in 0..10 {
        ideal.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert_eq!(counts(&mut ideal), [41; 5]);
}

#[test]
fn a_sensor_rate_outside_its_range_is_refused_naming_the_variable_group_and_range() {
    // The plant library writes its numbers short (at most 17 significant digits: 5e-324, not 324
    // decimals): `short` is how the value reads in its message.
    for (vr, value, short, name, group) in [
        (VR_SENSOR_RATE + 4, 5e-324, "5e-324", "sensor_rate[5]", "angular_rate"),
        (VR_SENSOR_RATE, 1e300, "1e300", "sensor_rate[1]", "position"),
        (VR_SENSOR_RATE + 2, 0.0, "0", "sensor_rate[3]", "attitude"),
        (VR_SENSOR_SIGMA + 1, -0.5, "-0.5", "sensor_sigma[2]", "depth"),
    ] {
        let e = PlantModel::new().check_real(vr, value).unwrap_err().message;
        // The FMU's own check writes the value short as well.
        assert!(
            e.contains(name) && e.contains(group) && e.contains(&format!("= {short} refused")),
            "{e}"
        );
        if name.starts_with("sensor_rate") {
            assert!(e.contains("[0.001, 10000] Hz"), "{e}");
        }
        // A master that sets it anyway (set_real checks nothing itself) is stopped where the
        // plant is built, by the same check.
        let mut m = PlantModel::new();
        m.set_integer(VR_SENSORS_MODEL, 1).unwrap();
        m.set_real(vr, value).unwrap();
        let e = m.exit_initialization(0.0).unwrap_err().message;
        assert!(e.contains(group) && e.contains(&format!("= {short} is out of range")), "{e}");
    }
    for rate in [1e-3, 1e4] {
        PlantModel::new().check_real(VR_SENSOR_RATE, rate).unwrap();
    }
}

/// In initialization mode (before the plant is built) eta_measured / nu_measured are the readings
/// the sensors take at t = 0, the ones the built plant reports after exitInitializationMode: a
/// master that hands the controller its first input from initialization mode (libcosim) gives it
/// the same measurement as a master that reads after (odin-sim). With ideal sensors, the truth.
#[test]
fn the_measured_outputs_in_initialization_mode_are_the_first_readings() {
    let measured = |m: &mut PlantModel| {
        (VR_ETA_MEASURED..VR_ETA_MEASURED + 12)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    let truth = |m: &mut PlantModel| {
        (VR_ETA..VR_ETA + 6)
            .chain(VR_NU..VR_NU + 6)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    for (model, seed) in [(1, 1), (1, 7), (0, 1)] {
        let mut m = PlantModel::new();
        m.set_integer(VR_SENSORS_MODEL, model).unwrap();
        m.set_integer(VR_SENSORS_SEED, seed).unwrap();
        let before = measured(&mut m);
        let t0 = truth(&mut m);
        m.exit_initialization(0.0).unwrap();
        assert_eq!(before, measured(&mut m), "sensors_model {model}, seed {seed}");
        if model == 1 {
            assert_ne!(before, t0, "noisy sensors read the truth in initialization mode");
        } else {
            assert_eq!(before, t0);
        }
    }
}

#[test]
fn waves_in_the_fmu_move_the_vehicle_repeatably_and_continue_from_a_serialized_state() {
    let run = |seed: i32| {
        let mut m = PlantModel::new();
        m.set_integer(VR_WAVE_MODEL, 1).unwrap();
        m.set_integer(VR_WAVE_SEED, seed).unwrap();
        m.exit_initialization(0.0).unwrap();
        for k in 0..500 {
            m.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        m
    };
    let state = |m: &mut PlantModel| {
        (VR_ETA..VR_ETA + 6)
            .chain(VR_NU..VR_NU + 6)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    let (mut a, mut b, mut c) = (run(1), run(1), run(2));
    let sa = state(&mut a);
    assert_eq!(sa, state(&mut b));
    assert_ne!(sa, state(&mut c));
    assert!(sa[6].abs() > 0.01, "the waves move the water and the vehicle with it: u = {}", sa[6]);
    let mut copy = PlantModel::deserialize(&a.serialize().unwrap()).unwrap();
    for k in 500..800 {
        a.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert_eq!(state(&mut a), state(&mut copy));
    let m = PlantModel::new();
    assert!(m.check_real(VR_WAVE_HEIGHT, 0.0).unwrap_err().message.contains("wave_height"));
    assert!(m
        .check_integer(VR_WAVE_COMPONENTS, 0)
        .unwrap_err()
        .message
        .contains("wave_components"));
}

/// `fault_time` and `fault_health` (for a system structure, which has no time events) act as
/// the health input set from the step that starts at fault_time does, bit for bit, also on a
/// clock in integer nanoseconds (libcosim's) and across a serialized state; `reported_health`
/// says so from the end of the step before.
#[test]
fn a_scheduled_fault_is_the_health_input_set_at_fault_time() {
    let f = Thrust::from([3.0, -2.0, 1.0, 0.5, 2.0, 1.5, 2.5, 1.0]);
    let scheduled = || {
        let mut m = PlantModel::new();
        m.set_real(VR_FAULT_TIME, 1.2).unwrap();
        m.set_real(VR_FAULT_HEALTH, 0.0).unwrap();
        m.set_real(VR_FAULT_HEALTH + 4, 0.0).unwrap();
        m
    };
    let reported = |m: &mut PlantModel| {
        (0..8).map(|i| m.get_real(VR_REPORTED_HEALTH + i).unwrap()).collect::<Vec<_>>()
    };
    let state = |m: &mut PlantModel| {
        (VR_ETA..VR_ETA + 6)
            .chain(VR_NU..VR_NU + 6)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    let (mut a, mut b, mut ns) = (scheduled(), PlantModel::new(), scheduled());
    assert_eq!(reported(&mut a), vec![1.0; 8], "before initialization: read at t = 0");
    for m in [&mut a, &mut b, &mut ns] {
        m.exit_initialization(0.0).unwrap();
    }
    let mut copy = None;
    for k in 0..300u32 {
        let t = f64::from(k) * 0.01;
        if t >= 1.2 {
            b.set_real(VR_HEALTH, 0.0).unwrap();
            b.set_real(VR_HEALTH + 4, 0.0).unwrap();
        }
        let c = f * t.cos();
        for i in 0..8 {
            for m in [&mut a, &mut b, &mut ns] {
                m.set_real(VR_F_TH + i, c[i as usize]).unwrap();
            }
        }
        a.do_step(t, 0.01).unwrap();
        b.do_step(t, 0.01).unwrap();
        // libcosim: t_k = k 1e7 ns, h_k = t_{k+1} - t_k, off 0.01 by an ulp or a few.
        let (t0, t1) = (f64::from(k) * 1e7 / 1e9, f64::from(k + 1) * 1e7 / 1e9);
        ns.do_step(t0, t1 - t0).unwrap();
        assert_eq!(state(&mut a), state(&mut b), "step {k}");
        // The sub-steps are h_k / 4 there: the state moves by rounding errors only.
        let gap = state(&mut ns)
            .iter()
            .zip(state(&mut b))
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(gap < 1e-12, "step {k}, nanosecond clock: {gap}");
        let expected = if k + 1 >= 120 {
            [0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0].to_vec()
        } else {
            vec![1.0; 8]
        };
        assert_eq!(reported(&mut a), expected, "after the step from {t} s");
        assert_eq!(reported(&mut ns), expected, "after the step from {t0} s, nanosecond clock");
        if k == 100 {
            copy = Some((PlantModel::deserialize(&a.serialize().unwrap()).unwrap(), state(&mut a)));
        }
    }
    // Serialized before the fault, the copy fails the same thrusters at the same step.
    let (mut copy, at) = copy.unwrap();
    let mut fresh = scheduled();
    fresh.exit_initialization(0.0).unwrap();
    for k in 101..300u32 {
        let t = f64::from(k) * 0.01;
        let c = f * t.cos();
        for i in 0..8 {
            copy.set_real(VR_F_TH + i, c[i as usize]).unwrap();
        }
        copy.do_step(t, 0.01).unwrap();
    }
    assert_ne!(state(&mut copy), at);
    assert_eq!(state(&mut copy), state(&mut a));
    assert_eq!(copy.get_real(VR_FAULT_TIME).unwrap(), 1.2);
    // Refused by name, before and in a serialized state.
    let e = fresh.check_real(VR_FAULT_HEALTH + 2, 1.5).unwrap_err();
    assert!(e.message.contains("fault_health[3]"), "{}", e.message);
    assert!(PlantModel::new().set_real(VR_FAULT_HEALTH + 7, -0.5).is_err());
}

/// The seabed through the FMU (the physics is `plant-rapier/tests/it/seabed.rs`): rollback with
/// contact, the contact outputs, and the seabed parameters' checks.
#[test]
fn with_a_seabed_the_fmu_rolls_back_bit_for_bit_and_reports_the_contact() {
    let mut m = PlantModel::new();
    m.set_integer(VR_SEABED_MODEL, 1).unwrap();
    m.set_real(VR_SEABED_DEPTH, 2.0).unwrap();
    m.set_real(VR_ETA_START + 2, 1.2).unwrap();
    m.exit_initialization(0.0).unwrap();
    // Start at 1.2 m: the hull's bottom at 1.51 m; push it down onto the seabed at 2 m.
    for vr in VR_F_TH + 4..VR_F_TH + 8 {
        m.set_real(vr, -10.0).unwrap();
    }
    for k in 0..300 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    assert!(m.get_boolean(VR_CONTACT).unwrap(), "on the seabed after 3 s");
    assert!(m.get_real(VR_CONTACT_FORCE + 2).unwrap() < 0.0);
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    assert_eq!(
        copy.get_real(VR_CONTACT_FORCE + 2).unwrap(),
        m.get_real(VR_CONTACT_FORCE + 2).unwrap()
    );
    // Then drive sideways along the seabed: friction, contact, all repeated exactly.
    for mm in [&mut m, &mut copy] {
        mm.set_real(VR_F_TH, 15.0).unwrap();
    }
    for k in 300..600 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    for vr in
        (VR_ETA..VR_ETA + 6).chain(VR_NU..VR_NU + 6).chain(VR_CONTACT_FORCE..VR_CONTACT_FORCE + 3)
    {
        assert_eq!(m.get_real(vr).unwrap(), copy.get_real(vr).unwrap(), "vr {vr}");
    }
    // A hull that starts in the seabed is refused, naming why; bad materials when set.
    let mut bad = PlantModel::new();
    bad.set_integer(VR_SEABED_MODEL, 1).unwrap();
    bad.set_real(VR_SEABED_DEPTH, -1.0).unwrap();
    assert!(bad.exit_initialization(0.0).unwrap_err().message.contains("seabed depth"));
    assert!(bad
        .check_real(VR_SEABED_RESTITUTION, 1.5)
        .unwrap_err()
        .message
        .contains("seabed_restitution"));
    assert!(bad
        .check_real(VR_SEABED_FRICTION, -0.1)
        .unwrap_err()
        .message
        .contains("seabed_friction"));
}

/// The pose, velocity and contact outputs, for bit-for-bit comparisons.
fn outputs(m: &mut PlantModel) -> Vec<f64> {
    (VR_ETA..VR_ETA + 6)
        .chain(VR_NU..VR_NU + 6)
        .chain(VR_CONTACT_FORCE..VR_CONTACT_FORCE + 3)
        .map(|vr| m.get_real(vr).unwrap())
        .collect()
}

#[test]
fn bessas_thruster_in_the_fmu_is_the_librarys_and_refuses_bad_numbers_by_name() {
    let mut m = PlantModel::new();
    m.set_integer(VR_THRUSTER_MODEL, 2).unwrap();
    m.set_real(VR_THRUSTER_INERTIA, 0.02).unwrap();
    m.set_real(VR_THRUSTER_DELTA_REVERSE, -50.0).unwrap();
    m.exit_initialization(0.0).unwrap();
    // The FMU's defaults (docs/ocean.md) with the two set above, written out.
    let bessa = Bessa {
        inertia: 0.02,
        k_v1: 0.01,
        k_v2: 5e-4,
        k_forward: 1e-3,
        k_reverse: 5e-4,
        delta_forward: 100.0,
        delta_reverse: -50.0,
    };
    let mut plant = RapierPlant::new(PlantConfig {
        thruster_dynamics: ThrusterDynamics::Bessa(bessa),
        ..Default::default()
    })
    .unwrap();
    let f = Thrust::from([5.0, -3.0, 1.0, 0.5, 2.0, 1.5, -2.5, 1.0]);
    for k in 0..200 {
        let c = f * (k as f64 * 0.02).cos();
        for i in 0..8 {
            m.set_real(VR_F_TH + i, c[i as usize]).unwrap();
        }
        plant.set_thrust_command(&c);
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        plant.step(0.01);
    }
    for i in 0..6 {
        assert_eq!(m.get_real(VR_ETA + i).unwrap(), plant.eta()[i as usize]);
        assert_eq!(m.get_real(VR_NU + i).unwrap(), plant.nu()[i as usize]);
    }
    // Serialized mid-run (the rotors turning), the copy continues bit for bit through a reversal.
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    assert_eq!(copy.get_integer(VR_THRUSTER_MODEL).unwrap(), 2);
    assert_eq!(copy.get_real(VR_THRUSTER_DELTA_REVERSE).unwrap(), -50.0);
    for k in 200..400 {
        for mm in [&mut m, &mut copy] {
            for i in 0..8 {
                mm.set_real(VR_F_TH + i, -f[i as usize] * (k as f64 * 0.02).sin()).unwrap();
            }
            mm.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
    }
    assert_eq!(outputs(&mut copy), outputs(&mut m));
    // The rotors matter: the same commands through the lag arrive elsewhere.
    let mut lag = RapierPlant::new(PlantConfig::default()).unwrap();
    for k in 0..200 {
        lag.set_thrust_command(&(f * (k as f64 * 0.02).cos()));
        lag.step(0.01);
    }
    assert!((lag.eta()[0] - plant.eta()[0]).abs() > 1e-3, "{} vs {}", lag.eta()[0], plant.eta()[0]);
    // Refused by name when set; a refused value changes nothing.
    let fresh = PlantModel::new();
    for (vr, bad, name) in [
        (VR_THRUSTER_INERTIA, 0.0, "thruster_inertia"),
        (VR_THRUSTER_K_V1, -1.0, "thruster_k_v1"),
        (VR_THRUSTER_K_V2, -1e-4, "thruster_k_v2"),
        (VR_THRUSTER_DELTA_FORWARD, -1.0, "thruster_delta_forward"),
        (VR_THRUSTER_DELTA_REVERSE, 1.0, "thruster_delta_reverse"),
    ] {
        let e = fresh.check_real(vr, bad).unwrap_err();
        assert!(e.message.contains(name), "{name}: {}", e.message);
    }
    assert_eq!(fresh.clone().get_real(VR_THRUSTER_INERTIA).unwrap(), 0.01);
    assert!(fresh
        .check_integer(VR_THRUSTER_MODEL, 3)
        .unwrap_err()
        .message
        .contains("thruster_model"));
    // A rotor without drag never settles: refused when the plant is built, naming both.
    let mut m = PlantModel::new();
    m.set_integer(VR_THRUSTER_MODEL, 2).unwrap();
    m.set_real(VR_THRUSTER_K_V1, 0.0).unwrap();
    m.set_real(VR_THRUSTER_K_V2, 0.0).unwrap();
    let e = m.exit_initialization(0.0).unwrap_err();
    assert!(e.message.contains("thruster_k_v1 + thruster_k_v2"), "{}", e.message);
    assert!(m.plant().is_none());
}

/// A wall 1 m thick with its face at x = 3.5 m across the default start (x = 1.5 m, z = -1.2 m)
/// in slot 1, a piling far away in slot 3, and a 0.3 m/s current towards north; `bessa`: the
/// vertical thrusters' rotors reverse on and off meanwhile.
fn wall_run(with_wall: bool, bessa: bool, steps: usize) -> PlantModel {
    let mut m = PlantModel::new();
    m.set_real(VR_CURRENT, 0.3).unwrap();
    if with_wall {
        m.set_integer(VR_OBSTACLE_SHAPE, 1).unwrap();
        for (a, (c, h)) in [(4.0, 0.5), (0.0, 3.0), (-1.2, 3.0)].into_iter().enumerate() {
            m.set_real(VR_OBSTACLE_CENTER + a as u32, c).unwrap();
            m.set_real(VR_OBSTACLE_SIZE + a as u32, h).unwrap();
        }
        m.set_integer(VR_OBSTACLE_SHAPE + 2, 2).unwrap();
        for (a, c) in [-5.0, 5.0, 0.0].into_iter().enumerate() {
            m.set_real(VR_OBSTACLE_CENTER + 6 + a as u32, c).unwrap();
        }
        m.set_real(VR_OBSTACLE_SIZE + 6, 0.5).unwrap();
        m.set_real(VR_OBSTACLE_SIZE + 7, 3.0).unwrap();
    }
    if bessa {
        m.set_integer(VR_THRUSTER_MODEL, 2).unwrap();
    }
    m.exit_initialization(0.0).unwrap();
    for k in 0..steps {
        drive_heave(&mut m, k);
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
    }
    m
}

fn drive_heave(m: &mut PlantModel, k: usize) {
    for vr in VR_F_TH + 4..VR_F_TH + 8 {
        m.set_real(vr, 3.0 * (k as f64 * 0.05).cos()).unwrap();
    }
}

#[test]
fn through_the_fmu_a_run_into_a_box_stops_at_its_wall_and_reports_the_contact() {
    let mut free = wall_run(false, false, 2500);
    assert!(
        free.get_real(VR_ETA).unwrap() > 4.0,
        "without the wall the current carries it past: x = {}",
        free.get_real(VR_ETA).unwrap()
    );
    assert!(!free.get_boolean(VR_CONTACT).unwrap());
    let mut m = wall_run(true, false, 2500);
    let x = m.get_real(VR_ETA).unwrap();
    // The hull (radius 0.31 m) against the face at 3.5 m, at rest.
    assert!((x - (3.5 - 0.31)).abs() < 0.01, "x = {x}");
    assert!(m.get_real(VR_NU).unwrap().abs() < 1e-3, "u = {}", m.get_real(VR_NU).unwrap());
    assert!(m.get_boolean(VR_CONTACT).unwrap());
    // At rest in the current the wall carries the quadratic drag |d_t1| V^2 = 248 * 0.09 N.
    let fx = m.get_real(VR_CONTACT_FORCE).unwrap();
    assert!((fx + 248.0 * 0.09).abs() < 0.03 * 22.32, "contact force north {fx}");
}

#[test]
fn with_obstacles_and_bessas_rotors_a_serialized_state_repeats_the_run_bit_for_bit() {
    let mut m = wall_run(true, true, 1500);
    assert!(m.get_boolean(VR_CONTACT).unwrap(), "against the wall after 15 s");
    let bytes = m.serialize().unwrap();
    let mut copy = PlantModel::deserialize(&bytes).unwrap();
    assert_eq!(copy.get_integer(VR_OBSTACLE_SHAPE + 2).unwrap(), 2);
    assert_eq!(copy.get_real(VR_OBSTACLE_SIZE + 6).unwrap(), 0.5);
    assert_eq!(copy.get_real(VR_THRUSTER_INERTIA).unwrap(), 0.01);
    assert_eq!(outputs(&mut copy), outputs(&mut m));
    let mut contacts = 0;
    for k in 1500..2000 {
        for mm in [&mut m, &mut copy] {
            drive_heave(mm, k);
            mm.do_step(k as f64 * 0.01, 0.01).unwrap();
        }
        assert_eq!(outputs(&mut copy), outputs(&mut m), "step {k}");
        assert_eq!(copy.get_boolean(VR_CONTACT).unwrap(), m.get_boolean(VR_CONTACT).unwrap());
        contacts += usize::from(m.get_boolean(VR_CONTACT).unwrap());
    }
    assert_eq!(contacts, 500, "in contact at every step");
    // Cut short or with a bad obstacle shape, the state is refused.
    assert!(PlantModel::deserialize(&bytes[..bytes.len() - 8]).is_err());
    let mut n: Vec<f64> =
        bytes.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
    let shape1 = n.len() - (2 + 8 * N_OBSTACLE_SLOTS) + 2;
    assert_eq!(n[shape1], 1.0);
    n[shape1] = 7.0;
    let bad: Vec<u8> = n.iter().flat_map(|x| x.to_le_bytes()).collect();
    assert!(PlantModel::deserialize(&bad).unwrap_err().message.contains("obstacle_shape"));
}

/// A state serialized before Bessa's thruster and the obstacles existed ends at the plant's
/// snapshot: it still loads, with their defaults, and continues as a fresh state does.
#[test]
fn a_state_of_the_first_serialized_layout_still_loads() {
    let mut m = PlantModel::new();
    m.set_integer(VR_THRUSTER_MODEL, 1).unwrap();
    m.exit_initialization(0.0).unwrap();
    m.set_real(VR_F_TH, 5.0).unwrap();
    m.do_step(0.0, 0.37).unwrap();
    let bytes = m.serialize().unwrap();
    let extension = 8 * (1 + 5 + 2 + 8 * N_OBSTACLE_SLOTS);
    let mut old = PlantModel::deserialize(&bytes[..bytes.len() - extension]).unwrap();
    for k in 0..50 {
        m.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
        old.do_step(0.37 + k as f64 * 0.01, 0.01).unwrap();
    }
    assert_eq!(outputs(&mut old), outputs(&mut m));
    assert_eq!(old.get_integer(VR_THRUSTER_MODEL).unwrap(), 1);
    // Before initialization too.
    let fresh = PlantModel::new().serialize().unwrap();
    assert!(PlantModel::deserialize(&fresh[..fresh.len() - extension]).unwrap().plant().is_none());
}

#[test]
fn bad_obstacles_are_refused_naming_the_variable() {
    let fresh = PlantModel::new();
    assert!(fresh
        .check_real(VR_OBSTACLE_SIZE + 4, -1.0)
        .unwrap_err()
        .message
        .contains("obstacle_size[5]"));
    assert!(fresh
        .check_real(VR_OBSTACLE_FRICTION, -0.5)
        .unwrap_err()
        .message
        .contains("obstacle_friction"));
    assert!(fresh
        .check_real(VR_OBSTACLE_RESTITUTION, 2.0)
        .unwrap_err()
        .message
        .contains("obstacle_restitution"));
    assert!(fresh
        .check_integer(VR_OBSTACLE_SHAPE + 3, 3)
        .unwrap_err()
        .message
        .contains("obstacle_shape[4]"));
    assert_eq!(
        fresh.clone().get_integer(VR_OBSTACLE_SHAPE + 3).unwrap(),
        0,
        "a refused value changes nothing"
    );
    // A used size of 0 is refused when the plant is built: a cylinder's half height.
    let mut m = PlantModel::new();
    m.set_integer(VR_OBSTACLE_SHAPE + 1, 2).unwrap();
    m.set_real(VR_OBSTACLE_CENTER + 3, 20.0).unwrap();
    m.set_real(VR_OBSTACLE_SIZE + 4, 0.0).unwrap();
    let e = m.exit_initialization(0.0).unwrap_err();
    assert!(e.message.contains("obstacle_size[5]"), "{}", e.message);
    assert!(m.plant().is_none());
    // ... but not its unused third entry.
    m.set_real(VR_OBSTACLE_SIZE + 4, 1.0).unwrap();
    m.set_real(VR_OBSTACLE_SIZE + 5, 0.0).unwrap();
    m.exit_initialization(0.0).unwrap();
    // An obstacle around the start pose is refused by the plant's check, naming the slot.
    let mut m = PlantModel::new();
    m.set_integer(VR_OBSTACLE_SHAPE + 2, 1).unwrap();
    for (a, c) in [1.5, 0.0, -1.2].into_iter().enumerate() {
        m.set_real(VR_OBSTACLE_CENTER + 6 + a as u32, c).unwrap();
    }
    let e = m.exit_initialization(0.0).unwrap_err();
    assert!(
        e.message.contains("obstacle 3 (obstacle_shape[3])") && e.message.contains("start pose"),
        "{}",
        e.message
    );
    // A plate across the path, 0.2 m thick, 3.6 m wide, 1.9 m ahead of the start: clear. Turned
    // by 90 degrees it reaches back to x = 1.7 m, within the hull's 0.31 m of the start: refused.
    let mut m = PlantModel::new();
    m.set_integer(VR_OBSTACLE_SHAPE, 1).unwrap();
    m.set_real(VR_OBSTACLE_CENTER, 3.5).unwrap();
    m.set_real(VR_OBSTACLE_CENTER + 2, -1.2).unwrap();
    for (a, h) in [0.1, 1.8, 1.0].into_iter().enumerate() {
        m.set_real(VR_OBSTACLE_SIZE + a as u32, h).unwrap();
    }
    m.exit_initialization(0.0).unwrap();
    m.set_real(VR_OBSTACLE_YAW, std::f64::consts::FRAC_PI_2).unwrap();
    let e = m.exit_initialization(0.0).unwrap_err();
    assert!(e.message.contains("obstacle 1 (obstacle_shape[1])"), "{}", e.message);
}

/// The plant FMU with noisy sensors and the sensor options set, and the library plant with the
/// same configuration written out here: the FMU maps each option onto the library's field.
#[test]
fn the_sensor_options_and_accelerometers_of_the_fmu_are_the_librarys() {
    use plant_rapier::sensors::{Sensor, SensorsConfig};
    let options = [
        (VR_ACCELEROMETER_SIGMA, 0.05),
        (VR_ACCELEROMETER_BIAS_WALK, 0.002),
        (VR_ACCELEROMETER_RATE, 331.0),
        (VR_USBL_LATENCY, 0.3),
        (VR_USBL_OUTLIER_PROBABILITY, 0.4),
        (VR_USBL_OUTLIER_SIGMA, 2.0),
        (VR_DVL_NOISE_PER_SPEED, 0.01),
    ];
    let mut m = PlantModel::new();
    m.set_integer(VR_SENSORS_MODEL, 1).unwrap();
    m.set_integer(VR_SENSORS_SEED, 4).unwrap();
    for (vr, x) in options {
        m.check_real(vr, x).unwrap();
        m.set_real(vr, x).unwrap();
        assert_eq!(m.get_real(vr).unwrap(), x);
    }
    let sensors = SensorsConfig {
        seed: 4,
        accelerometer: Sensor { sigma: 0.05, bias_walk: 0.002, rate: 331.0 },
        position_latency: 0.3,
        position_outlier_probability: 0.4,
        position_outlier_sigma: 2.0,
        velocity_noise_per_speed: 0.01,
        ..SensorsConfig::default()
    };
    let mut plant =
        RapierPlant::new(PlantConfig { sensors: Some(sensors), ..Default::default() }).unwrap();
    let accelerometer = |m: &mut PlantModel| {
        (VR_ACCELEROMETER..VR_ACCELEROMETER + 3)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    let measured = |m: &mut PlantModel| {
        (VR_ETA_MEASURED..VR_ETA_MEASURED + 12)
            .map(|vr| m.get_real(vr).unwrap())
            .collect::<Vec<_>>()
    };
    // In initialization mode: the first readings, those of the built plant.
    assert_eq!(accelerometer(&mut m), plant.measured_specific_force().as_slice());
    m.exit_initialization(0.0).unwrap();
    let thrust = Thrust::from([6.0, -2.0, 4.0, 1.0, 3.0, -1.0, 2.0, 0.5]);
    plant.set_thrust_command(&thrust);
    for (i, f) in thrust.iter().enumerate() {
        m.set_real(VR_F_TH + i as u32, *f).unwrap();
    }
    for k in 0..300 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        plant.step(0.01);
        let (eta, nu) = plant.measured();
        assert_eq!(
            measured(&mut m),
            eta.iter().chain(nu.iter()).copied().collect::<Vec<_>>(),
            "step {k}"
        );
        assert_eq!(accelerometer(&mut m), plant.measured_specific_force().as_slice(), "step {k}");
        assert_eq!(
            m.get_integer(VR_ACCELEROMETER_COUNT).unwrap() as u64,
            plant.accelerometer_count()
        );
    }
    // 331 Hz for 3 s: floor(993) + 1 readings.
    assert_eq!(plant.accelerometer_count(), 994);
    // They continue from a serialized state, options included.
    let mut copy = PlantModel::deserialize(&m.serialize().unwrap()).unwrap();
    assert_eq!(copy.get_real(VR_USBL_OUTLIER_SIGMA).unwrap(), 2.0);
    for k in 300..400 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        copy.do_step(k as f64 * 0.01, 0.01).unwrap();
        assert_eq!(
            (accelerometer(&mut m), measured(&mut m)),
            (accelerometer(&mut copy), measured(&mut copy))
        );
    }
    assert!(m.set_real(VR_ACCELEROMETER, 1.0).is_err(), "an output");
}

#[test]
fn ideal_accelerometers_in_the_fmu_read_the_true_specific_force() {
    let mut m = PlantModel::new();
    let d = PlantConfig::default();
    assert_eq!((d.eta0[3], d.eta0[4]), (0.0, 0.0), "the default start is level");
    let g = d.params.gravity;
    // Level and unaccelerated at t = 0: [0, 0, -g].
    let a = (VR_ACCELEROMETER..VR_ACCELEROMETER + 3)
        .map(|vr| m.get_real(vr).unwrap())
        .collect::<Vec<_>>();
    assert!(a[0].abs() < 1e-12 && a[1].abs() < 1e-12 && (a[2] + g).abs() < 1e-12, "{a:?}");
    m.exit_initialization(0.0).unwrap();
    m.set_real(VR_F_TH, 5.0).unwrap();
    let mut plant = RapierPlant::new(d).unwrap();
    plant.set_thrust_command(&Thrust::from([5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]));
    for k in 0..100 {
        m.do_step(k as f64 * 0.01, 0.01).unwrap();
        plant.step(0.01);
        for i in 0..3 {
            assert_eq!(
                m.get_real(VR_ACCELEROMETER + i).unwrap(),
                plant.specific_force()[i as usize]
            );
        }
    }
    assert_eq!(m.get_integer(VR_ACCELEROMETER_COUNT).unwrap(), 401, "1 + the sub-steps taken");
}

#[test]
fn bad_sensor_options_are_refused_naming_the_variable() {
    let m = PlantModel::new();
    for (vr, value, name) in [
        (VR_USBL_LATENCY, 1.0, "usbl_latency"),
        (VR_USBL_LATENCY, -0.1, "usbl_latency"),
        (VR_USBL_OUTLIER_PROBABILITY, 1.5, "usbl_outlier_probability"),
        (VR_USBL_OUTLIER_SIGMA, f64::NAN, "usbl_outlier_sigma"),
        (VR_DVL_NOISE_PER_SPEED, -0.01, "dvl_noise_per_speed"),
        (VR_ACCELEROMETER_SIGMA, -1.0, "accelerometer_sigma"),
        (VR_ACCELEROMETER_BIAS_WALK, f64::INFINITY, "accelerometer_bias_walk"),
        (VR_ACCELEROMETER_RATE, 0.0, "accelerometer_rate"),
    ] {
        let e = m.check_real(vr, value).unwrap_err().message;
        assert!(e.contains(name) && e.contains(&value.to_string()), "{e}");
        // Set anyway, the plant refuses to be built.
        let mut bad = PlantModel::new();
        bad.set_integer(VR_SENSORS_MODEL, 1).unwrap();
        bad.set_real(vr, value).unwrap();
        assert!(bad.exit_initialization(0.0).is_err(), "{name} = {value}");
    }
    // The latency's bound is the position sensor's period: 0.3 s is fine at 1 Hz, not at 5 Hz.
    m.check_real(VR_USBL_LATENCY, 0.3).unwrap();
    let mut fast = PlantModel::new();
    fast.set_real(VR_SENSOR_RATE, 5.0).unwrap();
    assert!(fast.check_real(VR_USBL_LATENCY, 0.3).unwrap_err().message.contains("usbl_latency"));
}

/// Each rotor parameter's bound is the plant's, stated once (plant_rapier::thrusters): the FMU
/// refuses on set exactly what the plant's own validate refuses, at the bound and either side of
/// it, and its model description carries that bound.
#[test]
fn the_rotor_bounds_are_the_plants() {
    use plant_rapier::thrusters::{Bound, Yoerger, THRUST_COEFFICIENT};
    let yoerger = Yoerger { alpha: 0.05, k_forward: 1e-3, k_reverse: 5e-4, dead_zone: 0.0 };
    let bessa = Bessa {
        inertia: 0.01,
        k_v1: 0.01,
        k_v2: 5e-4,
        k_forward: 1e-3,
        k_reverse: 5e-4,
        delta_forward: 100.0,
        delta_reverse: -100.0,
    };
    let y = |f: fn(&mut Yoerger, f64)| {
        move |x| {
            let mut m = yoerger;
            f(&mut m, x);
            m.validate().is_ok()
        }
    };
    let b = |f: fn(&mut Bessa, f64)| {
        move |x| {
            let mut m = bessa;
            f(&mut m, x);
            m.validate().is_ok()
        }
    };
    // Whether the plant's validate accepts the parameter at x, the others at their defaults.
    type Accepts = Box<dyn Fn(f64) -> bool>;
    let rows: [(u32, &str, Bound, Accepts); 11] = [
        (VR_THRUSTER_ALPHA, "thruster_alpha", Yoerger::ALPHA, Box::new(y(|m, x| m.alpha = x))),
        (
            VR_THRUSTER_K_FORWARD,
            "thruster_k_forward",
            THRUST_COEFFICIENT,
            Box::new(y(|m, x| m.k_forward = x)),
        ),
        (
            VR_THRUSTER_K_REVERSE,
            "thruster_k_reverse",
            THRUST_COEFFICIENT,
            Box::new(y(|m, x| m.k_reverse = x)),
        ),
        (
            VR_THRUSTER_DEAD_ZONE,
            "thruster_dead_zone",
            Yoerger::DEAD_ZONE,
            Box::new(y(|m, x| m.dead_zone = x)),
        ),
        (
            VR_THRUSTER_INERTIA,
            "thruster_inertia",
            Bessa::INERTIA,
            Box::new(b(|m, x| m.inertia = x)),
        ),
        (VR_THRUSTER_K_V1, "thruster_k_v1", Bessa::FRICTION, Box::new(b(|m, x| m.k_v1 = x))),
        (VR_THRUSTER_K_V2, "thruster_k_v2", Bessa::FRICTION, Box::new(b(|m, x| m.k_v2 = x))),
        (
            VR_THRUSTER_K_FORWARD,
            "thruster_k_forward",
            THRUST_COEFFICIENT,
            Box::new(b(|m, x| m.k_forward = x)),
        ),
        (
            VR_THRUSTER_K_REVERSE,
            "thruster_k_reverse",
            THRUST_COEFFICIENT,
            Box::new(b(|m, x| m.k_reverse = x)),
        ),
        (
            VR_THRUSTER_DELTA_FORWARD,
            "thruster_delta_forward",
            Bessa::DELTA_FORWARD,
            Box::new(b(|m, x| m.delta_forward = x)),
        ),
        (
            VR_THRUSTER_DELTA_REVERSE,
            "thruster_delta_reverse",
            Bessa::DELTA_REVERSE,
            Box::new(b(|m, x| m.delta_reverse = x)),
        ),
    ];
    let fresh = PlantModel::new();
    let variables = PlantModel::variables();
    for (vr, name, bound, plant_accepts) in rows {
        for x in [bound.at - 1e-9, bound.at, bound.at + 1e-9] {
            let fmu = fresh.check_real(vr, x);
            assert_eq!(fmu.is_ok(), plant_accepts(x), "{name} = {x}: the FMU says {fmu:?}");
            if let Err(e) = fmu {
                assert!(e.message.contains(name), "{name}: {}", e.message);
            }
        }
        let v = variables.iter().find(|v| v.name == name).expect(name);
        assert!(
            v.min == Some(bound.at) || v.max == Some(bound.at),
            "{name}: {:?} {:?}",
            v.min,
            v.max
        );
    }
}
