//! The navigation FMU's model: the observer starts on the readings set in initialization mode,
//! each step is the library's predict and correct with the groups whose count moved, the step
//! length is fixed by the first step, bad values are refused by name, and a serialized state
//! continues bit for bit.

use fmi_shell::Model;
use navigation::axis::AxisWave;
use navigation::{
    Estimate, Observer, ObserverConfig, ObserverKind, Reading, SensorNoise, WaveModel,
};
use navigation_fmu::fmu::variables::{
    vr, GYRO_BIAS_WALK, GYRO_RATE, SENSOR_SIGMA, WAVE_OMEGA0, WAVE_SIGMA,
};
use navigation_fmu::fmu::NavigationModel;
use vehicle::OdinParams;

const H: f64 = 0.01;

/// The readings at step k, with the counts of a USBL at 1 Hz, depth at 10 Hz, DVL at 20 Hz and
/// attitude and gyro at every step.
fn reading(k: usize) -> ([f64; 6], [f64; 6], [i32; 5]) {
    let t = k as f64 * H;
    let eta = [
        1.5 * (0.06 * t).cos() + 0.05 * (1.5 * t).sin(),
        1.5 * (0.06 * t).sin(),
        -1.2 + 0.04 * (1.6 * t).sin(),
        0.02 * (0.5 * t).sin(),
        -0.01,
        0.1 * t,
    ];
    let nu = [
        0.09 * (0.3 * t).cos(),
        0.05 * (0.7 * t).sin(),
        0.06 * (1.6 * t).cos(),
        0.01,
        0.004 * (0.4 * t).sin(),
        0.1,
    ];
    let k = k as i32;
    (eta, nu, [1 + k / 100, 1 + k / 10, 1 + k, 1 + k / 5, 1 + k])
}

fn thrust(k: usize) -> [f64; 8] {
    std::array::from_fn(|i| 20.0 * (0.2 * k as f64 * H + i as f64).sin())
}

fn set_inputs(m: &mut NavigationModel, k: usize) {
    let (eta, nu, counts) = reading(k);
    for i in 0..6 {
        m.set_real(vr::ETA_MEASURED + i as u32, eta[i]).unwrap();
        m.set_real(vr::NU_MEASURED + i as u32, nu[i]).unwrap();
    }
    for (g, c) in counts.iter().enumerate() {
        m.set_integer(vr::SENSOR_COUNT + g as u32, *c).unwrap();
    }
    for (i, f) in thrust(k).iter().enumerate() {
        m.set_real(vr::F_TH + i as u32, *f).unwrap();
    }
}

fn started(kind: i32) -> NavigationModel {
    let mut m = NavigationModel::new();
    m.set_integer(vr::OBSERVER, kind).unwrap();
    set_inputs(&mut m, 0);
    m.exit_initialization(0.0).unwrap();
    m
}

fn outputs(m: &mut NavigationModel) -> Vec<f64> {
    (vr::ETA_HAT..vr::N_REAL as u32).map(|r| m.get_real(r).unwrap()).collect()
}

fn library_outputs(e: &Estimate) -> Vec<f64> {
    [
        &e.eta[..],
        &e.nu,
        &e.current,
        &e.wave_position,
        &e.wave_velocity,
        &e.sd_position,
        &e.sd_velocity,
        &e.sd_attitude,
    ]
    .concat()
}

/// The library observer as the FMU's defaults configure it, written out here.
fn library_observer(kind: ObserverKind) -> Observer {
    let noise =
        SensorNoise { sigma: SENSOR_SIGMA, gyro_rate: GYRO_RATE, gyro_bias_walk: GYRO_BIAS_WALK };
    let mut config = ObserverConfig::new(kind, H, OdinParams::paper(), noise);
    config.wave = Some(WaveModel {
        axes: WAVE_SIGMA.map(|sigma| AxisWave { omega0: WAVE_OMEGA0, zeta: 0.1, sigma }),
    });
    let (eta, nu, _) = reading(0);
    Observer::new(config, &Reading { eta, nu, fresh: [true; 5] }).unwrap()
}

#[test]
fn the_observer_starts_on_the_readings_of_initialization() {
    let mut m = started(2);
    let out = outputs(&mut m);
    let (eta, nu, _) = reading(0);
    // The pose as read, the velocity as read (through R and back), no current, no waves, and
    // the position's spread that of the USBL (north, east) and the depth sensor.
    for i in 0..6 {
        assert_eq!(out[i], eta[i], "eta_hat[{}]", i + 1);
        assert!((out[6 + i] - nu[i]).abs() < 1e-15, "nu_hat[{}]", i + 1);
    }
    assert!(
        out[12..21].iter().all(|v| *v == 0.0),
        "current and wave states start at 0: {:?}",
        &out[12..21]
    );
    assert_eq!(&out[21..24], &[0.1, 0.1, 0.01]);
    assert_eq!(&out[27..30], &[0.005; 3]);
}

#[test]
fn each_step_is_the_librarys_predict_and_correct_with_the_groups_whose_count_moved() {
    for (kind, lib_kind) in [(1, ObserverKind::Kf), (2, ObserverKind::WaveFilter)] {
        let mut m = started(kind);
        let mut lib = library_observer(lib_kind);
        let mut last = reading(0).2;
        for k in 1..=400 {
            // The thrust over the step that ends at reading k.
            set_inputs(&mut m, k);
            m.do_step((k - 1) as f64 * H, H).unwrap();
            let (eta, nu, counts) = reading(k);
            lib.predict(&thrust(k), &[1.0; 8]);
            lib.correct(&Reading { eta, nu, fresh: std::array::from_fn(|g| counts[g] != last[g]) });
            last = counts;
            assert_eq!(
                outputs(&mut m),
                library_outputs(&lib.estimate()),
                "observer {kind}, step {k}"
            );
        }
    }
}

#[test]
fn the_first_step_fixes_the_step_length() {
    let mut m = started(2);
    set_inputs(&mut m, 1);
    m.do_step(0.0, H).unwrap();
    let before = outputs(&mut m);
    let e = m.do_step(H, 2.0 * H).unwrap_err();
    assert!(
        e.message.contains("step") && e.message.contains("differs from the first step"),
        "{}",
        e.message
    );
    assert_eq!(outputs(&mut m), before, "a refused step changes nothing");
    // The same length again, as a master's t_{k+1} - t_k rounds it, is taken.
    m.do_step(H, (2.0 * H + 1.0) - (H + 1.0)).unwrap();
    assert_ne!(outputs(&mut m), before);
}

#[test]
fn a_first_step_too_long_for_the_output_gain_is_refused_by_name() {
    let mut m = NavigationModel::new();
    m.set_real(vr::OUTPUT_GAIN, 5.0).unwrap();
    m.exit_initialization(0.0).unwrap();
    let e = m.do_step(0.0, 0.5).unwrap_err();
    assert!(e.message.starts_with("output_gain = 5"), "{}", e.message);
    // A step it allows still goes.
    m.do_step(0.0, 0.1).unwrap();
}

#[test]
fn bad_parameters_are_refused_naming_the_variable() {
    let mut m = NavigationModel::new();
    for (vr, value, name) in [
        (vr::SENSOR_SIGMA + 1, -0.1, "sensor_sigma[2]"),
        (vr::GYRO_RATE, 0.0, "gyro_rate"),
        (vr::Q_CURRENT, -1e-6, "q_current"),
        (vr::WAVE_ZETA, 1.0, "wave_zeta"),
        (vr::WAVE_OMEGA0, 0.0, "wave_omega0"),
        (vr::WAVE_SIGMA + 2, -0.01, "wave_sigma[3]"),
        (vr::THRUSTER_HEALTH + 4, 1.5, "thruster_health[5]"),
    ] {
        let e = m.set_real(vr, value).unwrap_err();
        assert!(e.message.starts_with(name), "{name}: {}", e.message);
        assert!(m.check_real(vr, value).is_err(), "{name}");
    }
    let e = m.set_integer(vr::OBSERVER, 3).unwrap_err();
    assert!(e.message.starts_with("observer"), "{}", e.message);
    assert_eq!(m.get_integer(vr::OBSERVER).unwrap(), 2, "the refused value changed nothing");
    // A wave frequency at the step's bound: refused at the first step, by name.
    m.set_real(vr::WAVE_OMEGA0, 150.0).unwrap();
    m.exit_initialization(0.0).unwrap();
    let e = m.do_step(0.0, H).unwrap_err();
    assert!(e.message.starts_with("wave_omega0 = 150"), "{}", e.message);
}

#[test]
fn a_serialized_state_continues_bit_for_bit_and_a_corrupt_one_is_refused() {
    let mut a = started(2);
    for k in 1..=150 {
        set_inputs(&mut a, k);
        a.do_step((k - 1) as f64 * H, H).unwrap();
    }
    let bytes = a.serialize().unwrap();
    let mut b = NavigationModel::deserialize(&bytes).unwrap();
    for k in 151..=300 {
        for m in [&mut a, &mut b] {
            set_inputs(m, k);
            m.do_step((k - 1) as f64 * H, H).unwrap();
        }
        let bits =
            |m: &mut NavigationModel| outputs(m).iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&mut a), bits(&mut b), "step {k}");
    }
    // The restored instance keeps the first step's length.
    assert!(b.do_step(3.0, 0.02).is_err());
    let short = NavigationModel::deserialize(&bytes[..bytes.len() - 8]).unwrap_err();
    assert!(short.message.contains("bytes"), "{}", short.message);
    let mut nan = bytes.clone();
    let last = nan.len() - 8;
    nan[last..].copy_from_slice(&f64::NAN.to_le_bytes());
    let e = NavigationModel::deserialize(&nan).unwrap_err();
    assert!(e.message.contains("snapshot: output velocity"), "{}", e.message);
    let mut sigma = bytes;
    let at = 8 * vr::SENSOR_SIGMA as usize;
    sigma[at..at + 8].copy_from_slice(&(-1.0f64).to_le_bytes());
    let e = NavigationModel::deserialize(&sigma).unwrap_err();
    assert!(e.message.contains("sensor_sigma[1]"), "{}", e.message);
}
