use super::*;
use std::f64::consts::PI;

/// A fast truth: entry i is a sine of 1.3 + 0.37 i Hz (a few Hz: over a 9.3 ms sub-step
/// it moves by up to 0.4 of its amplitude), amplitude 1 + 0.1 i, phase i.
fn truth(t: f64) -> [f64; 12] {
    std::array::from_fn(|i| {
        (1.0 + 0.1 * i as f64) * (2.0 * PI * (1.3 + 0.37 * i as f64) * t + i as f64).sin()
    })
}

/// What the sensors should see at t: `truth` linearly interpolated between the ends of the
/// sub-step of `h` that holds t (found here from t, not from the sensors).
fn interpolated(t: f64, h: f64) -> [f64; 12] {
    let k = (t / h).floor();
    let (a, b, s) = (truth(k * h), truth((k + 1.0) * h), t / h - k);
    std::array::from_fn(|i| a[i] + s * (b[i] - a[i]))
}

/// Rates that share no grid with each other or with the sub-step of 9.3 ms (107.5 Hz): two
/// above the sub-step rate, so read several times in a sub-step.
const RATES: [f64; 5] = [3.0, 7.0, 200.0, 13.0, 331.0];
const H: f64 = 0.0093;

fn config(sigma: [f64; 5], seed: u64) -> SensorsConfig {
    SensorsConfig {
        groups: std::array::from_fn(|g| Sensor { sigma: sigma[g], bias_walk: 0.0, rate: RATES[g] }),
        seed,
        ..SensorsConfig::default()
    }
}

/// Runs `s` over `steps` sub-steps of `h` from t = 0, as the plant does, calling `seen(t1, s)`
/// after each.
fn drive(s: &mut Sensors, h: f64, steps: usize, mut seen: impl FnMut(f64, &Sensors)) {
    for k in 0..steps {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        s.update(t0, &truth(t0), t1, &truth(t1));
        seen(t1, s);
    }
}

fn reading(s: &Sensors, i: usize) -> f64 {
    let (eta, nu) = s.measured();
    if i < 6 {
        eta[i]
    } else {
        nu[i - 6]
    }
}

#[test]
fn every_reading_is_taken_at_its_own_instant_from_the_interpolated_truth() {
    // No noise: the held reading is the truth at the latest instant n / rate, exactly.
    let mut s = Sensors::new(config([0.0; 5], 1), &truth(0.0), &[0.0; 3]).unwrap();
    let mut most_in_a_substep = [0; 5];
    let mut before = s.counts();
    drive(&mut s, H, 2150, |t1, s| {
        for (g, (name, entries)) in GROUPS.iter().enumerate() {
            let (c, rate) = (s.counts()[g], RATES[g]);
            // The latest reading n = c - 1 is the last instant of the grid up to t1.
            let n = c - 1;
            assert!(
                n as f64 / rate <= t1 * (1.0 + 1e-9) && (n + 1) as f64 / rate > t1 * (1.0 - 1e-9),
                "{name}: {c} readings at t = {t1}"
            );
            let want = interpolated(n as f64 / rate, H);
            for &i in entries.iter() {
                assert!(
                    (reading(s, i) - want[i]).abs() < 1e-9,
                    "{name} entry {i} at t = {t1}: {} vs {}",
                    reading(s, i),
                    want[i]
                );
            }
            most_in_a_substep[g] = most_in_a_substep[g].max(c - before[g]);
        }
        before = s.counts();
    });
    // 2150 sub-steps of 9.3 ms end at 19.995 s: floor(19.995 rate) + 1 readings.
    assert_eq!(s.counts(), RATES.map(|r| (19.995 * r).floor() as u64 + 1));
    // 200 Hz and 331 Hz are read twice and four times in some sub-steps, the others once.
    assert_eq!(most_in_a_substep, [1, 1, 2, 1, 4]);
}

/// Pearson's correlation of two equally long series.
fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let (ma, mb) = (mean(a), mean(b));
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let var = |x: &[f64], m: f64| x.iter().map(|v| (v - m).powi(2)).sum::<f64>();
    cov / (var(a, ma) * var(b, mb)).sqrt()
}

#[test]
fn the_noise_has_each_groups_sigma_and_is_white_and_independent_across_entries() {
    let sigma = [0.1, 0.01, 0.005, 0.026, 0.0012];
    let mut s = Sensors::new(config(sigma, 7), &truth(0.0), &[0.0; 3]).unwrap();
    // Per entry: the residual of every reading seen (the held one after each sub-step).
    let mut residuals: Vec<Vec<f64>> = vec![Vec::new(); 12];
    // Per entry, after each sub-step: the residual of the reading held then.
    let mut held: Vec<Vec<f64>> = vec![Vec::new(); 12];
    let mut before = s.counts();
    // 2000 s: 6000 readings of the slowest group.
    drive(&mut s, H, 215_054, |_, s| {
        for (g, (_, entries)) in GROUPS.iter().enumerate() {
            let c = s.counts()[g];
            let want = interpolated((c - 1) as f64 / RATES[g], H);
            for &i in entries.iter() {
                let r = reading(s, i) - want[i];
                if c != before[g] {
                    residuals[i].push(r);
                }
                held[i].push(r);
            }
        }
        before = s.counts();
    });
    for (g, (name, entries)) in GROUPS.iter().enumerate() {
        for &i in entries.iter() {
            let r = &residuals[i];
            let n = r.len() as f64;
            let mean = r.iter().sum::<f64>() / n;
            let sd = (r.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
            assert!(n >= 5900.0, "{name} entry {i}: {n} readings");
            assert!(
                mean.abs() < 4.0 * sigma[g] / n.sqrt() && (sd / sigma[g] - 1.0).abs() < 0.05,
                "{name} entry {i}: mean {mean}, sd {sd} vs {}",
                sigma[g]
            );
            // White: one reading's noise says nothing of the next (|r| ~ 1/sqrt(n) <= 0.013).
            let lag1 = correlation(&r[1..], &r[..r.len() - 1]);
            assert!(lag1.abs() < 0.06, "{name} entry {i}: lag-1 correlation {lag1}");
        }
    }
    // Independent: no entry's noise follows another's, within a group or across groups.
    for i in 0..12 {
        for j in i + 1..12 {
            let r = correlation(&held[i], &held[j]);
            assert!(r.abs() < 0.06, "entries {i} and {j}: correlation {r}");
        }
    }
}

#[test]
fn readings_are_held_between_samples() {
    let config = SensorsConfig {
        groups: [Sensor { sigma: 0.2, bias_walk: 0.0, rate: 5.0 }; 5],
        seed: 3,
        ..SensorsConfig::default()
    };
    let mut s = Sensors::new(config, &truth(0.0), &[0.0; 3]).unwrap();
    let (mut changes, mut last) = (0, s.measured());
    let mut last_count = s.counts();
    drive(&mut s, 0.01, 100_000, |_, s| {
        // The counts move exactly when the readings change.
        let moved = s.counts() != last_count;
        assert_eq!(s.measured() != last, moved);
        changes += usize::from(moved);
        (last, last_count) = (s.measured(), s.counts());
    });
    // 5 Hz for 1000 s: a new reading every 0.2 s, held in between.
    assert_eq!(changes, 5000);
    assert_eq!(s.counts(), [5001; 5]);
}

#[test]
fn the_bias_walks_as_a_random_walk() {
    // No white noise, a 1 Hz sensor, σ_b = 0.01 per √s: after 400 s the bias has variance
    // σ_b² · 400 = 0.04; across the 12 entries of 50 seeds its spread is that.
    let mut finals = Vec::new();
    for seed in 0..50 {
        let config = SensorsConfig {
            groups: [Sensor { sigma: 0.0, bias_walk: 0.01, rate: 1.0 }; 5],
            seed,
            ..SensorsConfig::default()
        };
        let mut s = Sensors::new(config, &[0.0; 12], &[0.0; 3]).unwrap();
        for k in 0..400 {
            s.update(k as f64, &[0.0; 12], (k + 1) as f64, &[0.0; 12]);
        }
        let (eta, nu) = s.measured();
        finals.extend(eta.iter().chain(nu.iter()).copied());
    }
    let var = finals.iter().map(|b| b * b).sum::<f64>() / finals.len() as f64;
    assert!((var / 0.04 - 1.0).abs() < 0.2, "bias variance {var} vs 0.04");
}

#[test]
fn a_snapshot_continues_the_same_readings_and_counts() {
    let latency = SensorsConfig {
        position_latency: 0.6,
        position_outlier_probability: 0.3,
        position_outlier_sigma: 1.0,
        velocity_noise_per_speed: 0.01,
        ..SensorsConfig::default()
    };
    for config in [SensorsConfig::default(), latency] {
        let mut a = Sensors::new(config, &truth(0.0), &[0.0; 3]).unwrap();
        let step = |s: &mut Sensors, k: usize| {
            let (t0, t1) = (k as f64 * 0.0025, (k + 1) as f64 * 0.0025);
            s.update(t0, &truth(t0), t1, &truth(t1));
            let f = truth(t1);
            s.update_accelerometer(t1, &[f[0], f[1], f[2]]);
        };
        // 1.25 s: a position fix on its way with the latency.
        for k in 0..500 {
            step(&mut a, k);
        }
        let mut b = Sensors::from_snapshot(config, &a.snapshot()).unwrap();
        assert_eq!(b.pending.is_some(), config.position_latency > 0.0);
        for k in 500..3000 {
            step(&mut a, k);
            step(&mut b, k);
            assert_eq!((a.measured(), a.counts()), (b.measured(), b.counts()));
            assert_eq!(
                (a.accelerometer(), a.accelerometer_count()),
                (b.accelerometer(), b.accelerometer_count())
            );
        }
        let mut bad = a.snapshot();
        bad[26] = 2.5;
        assert!(Sensors::from_snapshot(config, &bad).unwrap_err().to_string().contains("count"));
        let mut bad = a.snapshot();
        bad[39] = -1.0;
        assert!(Sensors::from_snapshot(config, &bad)
            .unwrap_err()
            .to_string()
            .contains("accelerometer count"));
        assert!(Sensors::from_snapshot(config, &bad[1..]).is_err());
    }
}

#[test]
fn rates_outside_the_range_are_refused_naming_the_group_value_and_range() {
    // The value as the message should print it: at most 17 significant digits, never the
    // 324-digit decimal of 5e-324.
    let cases = [
        (3, 0.0, "= 0 "),
        (4, 5e-324, "= 5e-324 "),
        (0, 1e300, "= 1e300 "),
        (1, f64::NAN, "= NaN "),
        (2, 9.99e-4, "= 0.000999 "),
        (2, 10_000.5, "= 10000.5 "),
        (0, f64::INFINITY, "= inf "),
    ];
    for (g, rate, shown) in cases {
        let mut bad = SensorsConfig::default();
        bad.groups[g].rate = rate;
        let e = Sensors::new(bad, &[0.0; 12], &[0.0; 3]).unwrap_err().to_string();
        assert!(
            e.contains(&format!("{} sensor rate", GROUPS[g].0))
                && e.contains(shown)
                && e.contains("[0.001, 10000] Hz"),
            "{e}"
        );
    }
    for rate in [MIN_SENSOR_RATE, MAX_SENSOR_RATE] {
        let mut ok = SensorsConfig::default();
        ok.groups[2].rate = rate;
        assert!(ok.validate().is_ok(), "{rate}");
    }
    let mut bad = SensorsConfig::default();
    bad.groups[1].sigma = -1.0;
    assert!(bad.validate().unwrap_err().to_string().contains("depth sensor sigma"));
    for (sigma, walk, rate, what) in
        [(-0.1, 0.0, 200.0, "sigma"), (0.0, f64::NAN, 200.0, "bias walk"), (0.0, 0.0, 2e4, "rate")]
    {
        let bad = SensorsConfig {
            accelerometer: Sensor { sigma, bias_walk: walk, rate },
            ..SensorsConfig::default()
        };
        let e = bad.validate().unwrap_err().to_string();
        assert!(e.contains(&format!("accelerometer sensor {what}")), "{e}");
    }
    for (config, key) in [
        (SensorsConfig { position_latency: 1.0, ..SensorsConfig::default() }, "position_latency"),
        (
            SensorsConfig { position_outlier_probability: 1.5, ..SensorsConfig::default() },
            "position_outlier_probability",
        ),
        (
            SensorsConfig { position_outlier_sigma: f64::NAN, ..SensorsConfig::default() },
            "position_outlier_sigma",
        ),
        (
            SensorsConfig { velocity_noise_per_speed: -0.1, ..SensorsConfig::default() },
            "velocity_noise_per_speed",
        ),
    ] {
        assert!(config.validate().unwrap_err().to_string().contains(key), "{key}");
    }
}

/// Sensors that read a constant truth (u, v, w) = (3, 0, 4) m/s, speed 5, every 0.05 s for
/// 500 s: the velocity residuals of every reading.
fn dvl_residuals(per_speed: f64) -> Vec<f64> {
    let config = SensorsConfig { velocity_noise_per_speed: per_speed, ..SensorsConfig::default() };
    let mut v = [0.0; 12];
    (v[6], v[8]) = (3.0, 4.0);
    let mut s = Sensors::new(config, &v, &[0.0; 3]).unwrap();
    let mut out = Vec::new();
    for k in 0..10_000 {
        s.update(k as f64 * 0.05, &v, (k + 1) as f64 * 0.05, &v);
        let nu = s.measured().1;
        out.extend([nu[0] - 3.0, nu[1], nu[2] - 4.0]);
    }
    out
}

#[test]
fn the_dvl_noise_grows_with_speed_when_asked() {
    let sd = |r: &[f64]| (r.iter().map(|x| x * x).sum::<f64>() / r.len() as f64).sqrt();
    // σ = 0.026 + 0.003 · 5 = 0.041 m/s at 5 m/s (Stonefish's 0.3 %), 0.026 without.
    for (per_speed, want) in [(0.003, 0.041), (0.0, 0.026)] {
        let got = sd(&dvl_residuals(per_speed));
        assert!((got / want - 1.0).abs() < 0.03, "{per_speed}: sd {got} vs {want}");
    }
}

#[test]
fn position_outliers_come_with_their_probability_and_off_they_draw_nothing() {
    let run = |p: f64, sigma: f64| {
        let config = SensorsConfig {
            position_outlier_probability: p,
            position_outlier_sigma: sigma,
            ..SensorsConfig::default()
        };
        let mut s = Sensors::new(config, &[0.0; 12], &[0.0; 3]).unwrap();
        let mut fixes = Vec::new();
        for k in 0..20_000 {
            s.update(k as f64, &[0.0; 12], (k + 1) as f64, &[0.0; 12]);
            fixes.push(s.measured());
        }
        fixes
    };
    // An error beyond 1 m (10 σ of a regular fix) is an outlier's: p P(|N(0, 5² + 0.1²)| > 1)
    // = 0.1 · 0.8415 of the entries.
    let far = run(0.1, 5.0)
        .iter()
        .flat_map(|(eta, _)| [eta[0], eta[1]])
        .filter(|x| x.abs() > 1.0)
        .count() as f64
        / 40_000.0;
    assert!((far / 0.08415 - 1.0).abs() < 0.1, "{far}");
    // Probability 0: the same readings as without the option, whatever its sigma.
    assert_eq!(run(0.0, 5.0), run(0.0, 0.0));
}

/// Which noise a reading gets does not depend on the sub-step. At rest (a constant truth, so
/// that interpolating it is exact) sub-steps of 10, 5, 3.33, 2.5 and 1.25 ms leave the same
/// readings, biases, counts, fix on its way and stream position after every 0.01 s step, bit for
/// bit, with rates that put several groups' readings at different instants into one sub-step
/// and with the latency, the outliers and the DVL's speed-dependent noise on.
#[test]
fn every_reading_gets_the_same_noise_at_every_sub_step() {
    let rest = truth(0.3);
    let config = SensorsConfig {
        groups: std::array::from_fn(|g| Sensor {
            sigma: 0.1 + 0.01 * g as f64,
            bias_walk: 1e-3,
            rate: RATES[g],
        }),
        seed: 7,
        position_latency: 0.2,
        position_outlier_probability: 0.3,
        position_outlier_sigma: 1.0,
        velocity_noise_per_speed: 0.01,
        ..SensorsConfig::default()
    };
    // The snapshot after each of 300 steps of 0.01 s cut into n sub-steps, as the plant cuts it.
    let run = |n: usize| -> Vec<Vec<f64>> {
        let mut s = Sensors::new(config, &rest, &[0.0; 3]).unwrap();
        let dt = 0.01 / n as f64;
        (0..300)
            .map(|step| {
                let start = step as f64 * 0.01;
                for k in 0..n {
                    let t1 = if k + 1 == n {
                        (step + 1) as f64 * 0.01
                    } else {
                        start + (k + 1) as f64 * dt
                    };
                    s.update(start + k as f64 * dt, &rest, t1, &rest);
                }
                s.snapshot()
            })
            .collect()
    };
    let reference = run(4);
    assert!(reference[299][24..29].iter().sum::<f64>() > 1000.0, "readings were taken");
    for n in [1, 2, 3, 8] {
        for (k, (a, b)) in reference.iter().zip(&run(n)).enumerate() {
            assert!(a == b, "{n} sub-steps a step: another sensor state after step {}", k + 1);
        }
    }
}

#[test]
fn a_position_fix_arrives_its_latency_after_the_instant_it_measures() {
    // 1 Hz, latency 0.4 s, no noise: fix n measures x at t = n and is held from n + 0.4 on.
    let groups = std::array::from_fn(|g| Sensor {
        sigma: 0.0,
        bias_walk: 0.0,
        rate: if g == 0 { 1.0 } else { 10.0 },
    });
    let config = SensorsConfig { groups, position_latency: 0.4, ..SensorsConfig::default() };
    let mut s = Sensors::new(config, &truth(0.0), &[0.0; 3]).unwrap();
    drive(&mut s, H, 1000, |t1, s| {
        // The latest fix to have arrived by t1.
        let n = if t1 < 0.4 { 0.0 } else { (t1 - 0.4).floor() };
        assert_eq!(s.counts()[0], n as u64 + 1, "t = {t1}");
        let want = interpolated(n, H);
        assert!(
            (reading(s, 0) - want[0]).abs() < 1e-9 && (reading(s, 1) - want[1]).abs() < 1e-9,
            "t = {t1}"
        );
        // The other groups have no latency.
        assert!(
            (reading(s, 2) - interpolated((t1 * 10.0 + 1e-9).floor() / 10.0, H)[2]).abs() < 1e-9,
            "t = {t1}"
        );
    });
}

/// Fossen's J₁(Θ) (body to NED, zyx), written out here apart from the plant's frames.
fn rotation(phi: f64, theta: f64, psi: f64) -> Mat3 {
    let (sf, cf, st, ct, sp, cp) =
        (phi.sin(), phi.cos(), theta.sin(), theta.cos(), psi.sin(), psi.cos());
    Mat3::new(
        cp * ct,
        -sp * cf + cp * st * sf,
        sp * sf + cp * cf * st,
        sp * ct,
        cp * cf + sf * st * sp,
        -cp * sf + st * sp * cf,
        -st,
        ct * sf,
        ct * cf,
    )
}

#[test]
fn at_rest_the_accelerometers_read_gravity_turned_into_the_body_frame() {
    let g = 9.81;
    assert_eq!(
        specific_force(
            &Mat3::identity(),
            &Vec3::zeros(),
            &Mat3::identity(),
            &Vec3::zeros(),
            0.0025,
            g
        ),
        [0.0, 0.0, -g]
    );
    // −Rᵀ [0, 0, g] = −g [−sin θ, cos θ sin φ, cos θ cos φ], whatever the heading.
    for (phi, theta, psi) in [(0.3, -0.2, 1.0), (-1.1, 0.7, -2.5), (2.9, 1.2, 0.4)] {
        let r = rotation(phi, theta, psi);
        let v = Vec3::new(0.4, -0.1, 0.2);
        let f = specific_force(&r, &v, &r, &v, 0.0025, g);
        let want = [g * theta.sin(), -g * theta.cos() * phi.sin(), -g * theta.cos() * phi.cos()];
        for i in 0..3 {
            assert!((f[i] - want[i]).abs() < 1e-12, "{phi} {theta} {psi}: {f:?} vs {want:?}");
        }
    }
}

#[test]
fn on_a_known_accelerating_motion_the_specific_force_is_the_derivative_less_gravity() {
    // vⁿ(t) = [sin 2t, t², cos t] m/s while the vehicle turns (φ, θ, ψ) = (0.3 sin t, 0.2 t,
    // 0.5 t): f_b(t) = R(t)ᵀ (dvⁿ/dt − gⁿ) with dvⁿ/dt = [2 cos 2t, 2t, −sin t] in closed
    // form. Over a sub-step of h the helper's mean is that at the midpoint to O(h²).
    let g = 9.81;
    let angles = |t: f64| (0.3 * t.sin(), 0.2 * t, 0.5 * t);
    let r = |t: f64| {
        let (a, b, c) = angles(t);
        rotation(a, b, c)
    };
    let v_n = |t: f64| Vec3::new((2.0 * t).sin(), t * t, t.cos());
    let a_n = |t: f64| Vec3::new(2.0 * (2.0 * t).cos(), 2.0 * t, -t.sin());
    for h in [0.01, 0.0025] {
        let mut worst: f64 = 0.0;
        for k in 0..200 {
            let (t0, t1) = (k as f64 * 0.013, k as f64 * 0.013 + h);
            // The body velocity each end: Rᵀ vⁿ.
            let (r0, r1) = (r(t0), r(t1));
            let f = specific_force(
                &r0,
                &(r0.transpose() * v_n(t0)),
                &r1,
                &(r1.transpose() * v_n(t1)),
                h,
                g,
            );
            let tm = 0.5 * (t0 + t1);
            let want = r(tm).transpose() * (a_n(tm) - Vec3::new(0.0, 0.0, g));
            worst = worst.max((Vec3::from(f) - want).norm());
        }
        // The second derivatives here are of order 10 m/s³ (with g turned at 0.5 rad/s):
        // h² · 10 is 1e-3 at h = 0.01, 6e-5 at the plant's 2.5 ms.
        assert!(worst < 10.0 * h * h, "h = {h}: worst {worst}");
    }
}

/// The accelerometers reading a constant specific force `f` every 2.5 ms for `seconds`:
/// every reading's error (reading − f), per axis.
fn accelerometer_errors(
    accelerometer: Sensor, seed: u64, seconds: f64, f: [f64; 3],
) -> (Sensors, Vec<[f64; 3]>) {
    let config = SensorsConfig { accelerometer, seed, ..SensorsConfig::default() };
    let mut s = Sensors::new(config, &[0.0; 12], &f).unwrap();
    let mut out = vec![std::array::from_fn(|i| s.accelerometer()[i] - f[i])];
    for k in 0..(seconds / 0.0025).round() as usize {
        let (t0, t1) = (k as f64 * 0.0025, (k + 1) as f64 * 0.0025);
        s.update(t0, &[0.0; 12], t1, &[0.0; 12]);
        let before = s.accelerometer_count();
        s.update_accelerometer(t1, &f);
        if s.accelerometer_count() != before {
            out.push(std::array::from_fn(|i| s.accelerometer()[i] - f[i]));
        }
    }
    (s, out)
}

#[test]
fn the_accelerometers_noise_has_its_sigma_is_white_and_reads_at_its_rate() {
    let f = [0.3, -0.2, -9.81];
    // 500 Hz against 2.5 ms sub-steps: one or two readings in each (the held one is seen).
    let (s, e) =
        accelerometer_errors(Sensor { sigma: 0.02, bias_walk: 0.0, rate: 500.0 }, 4, 100.0, f);
    // Reading n at n / rate: by 100 s, 50 001 of them; a new one after every sub-step.
    assert_eq!(s.accelerometer_count(), 50_001);
    assert_eq!(e.len(), 40_001);
    for axis in 0..3 {
        let x: Vec<f64> = e.iter().map(|r| r[axis]).collect();
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        assert!(
            mean.abs() < 4.0 * 0.02 / n.sqrt() && (sd / 0.02 - 1.0).abs() < 0.03,
            "axis {axis}: mean {mean}, sd {sd}"
        );
        let lag1 = correlation(&x[1..], &x[..x.len() - 1]);
        assert!(lag1.abs() < 0.03, "axis {axis}: lag-1 correlation {lag1}");
    }
    let column = |a: usize| e.iter().map(|r| r[a]).collect::<Vec<_>>();
    assert!(correlation(&column(0), &column(2)).abs() < 0.03);
}

#[test]
fn the_accelerometers_bias_walks_as_a_random_walk() {
    // No white noise, 1 Hz, σ_b = 0.01 m/s² per √s: after 400 s the bias has variance 0.04
    // (m/s²)², across the 3 axes of 60 seeds.
    let mut finals: Vec<f64> = Vec::new();
    for seed in 0..60 {
        let (_, e) = accelerometer_errors(
            Sensor { sigma: 0.0, bias_walk: 0.01, rate: 1.0 },
            seed,
            400.0,
            [0.0, 0.0, -9.81],
        );
        assert_eq!(e.len(), 401);
        finals.extend(e.last().unwrap());
    }
    let var = finals.iter().map(|b| b * b).sum::<f64>() / finals.len() as f64;
    assert!((var / 0.04 - 1.0).abs() < 0.2, "bias variance {var} vs 0.04");
}

#[test]
fn the_accelerometers_draw_nothing_from_the_other_groups_stream() {
    // Whatever the accelerometers' numbers, the five groups read the same, bit for bit.
    let run = |accelerometer: Sensor| {
        let config = SensorsConfig { accelerometer, seed: 9, ..SensorsConfig::default() };
        let mut s = Sensors::new(config, &truth(0.0), &[1.0, 2.0, 3.0]).unwrap();
        let mut seen = Vec::new();
        for k in 0..2000 {
            let (t0, t1) = (k as f64 * H, (k + 1) as f64 * H);
            s.update(t0, &truth(t0), t1, &truth(t1));
            s.update_accelerometer(t1, &[0.0, 0.0, -9.81]);
            seen.push((s.measured(), s.counts()));
        }
        seen
    };
    let a = run(Sensor { sigma: 0.02, bias_walk: 1e-3, rate: 200.0 });
    let b = run(Sensor { sigma: 3.0, bias_walk: 0.5, rate: 9000.0 });
    assert_eq!(a, b);
    // ... and their own readings come from a stream that is not the groups' (stream 0).
    let (_, e) =
        accelerometer_errors(Sensor { sigma: 1.0, bias_walk: 0.0, rate: 200.0 }, 9, 0.0, [0.0; 3]);
    let mut zero = ChaCha8Rng::seed_from_u64(9);
    let _walk: f64 = StandardNormal.sample(&mut zero);
    let first_noise: f64 = StandardNormal.sample(&mut zero);
    assert_ne!(e[0][0], first_noise);
}
