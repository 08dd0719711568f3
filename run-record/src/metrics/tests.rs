use super::*;

/// A sample at `t` whose true pose is `ex` m off in x, and the controller's claim about the
/// region (`f`, `inside`) set apart from it, so that a figure scoring the wrong one shows.
/// The controller was given the true pose (ideal sensors) unless a test changes it.
fn s(t: f64, ex: f64, f: f64, inside: bool, f1: f64) -> Sample {
    let mut f_th = [0.0; 8];
    f_th[0] = f1;
    f_th[4] = 2.0 * f1;
    let eta = [ex, 0.0, 0.0, 0.0, 0.0, 0.0];
    Sample {
        t,
        eta,
        nu: [0.0; 6],
        eta_measured: eta,
        nu_measured: [0.0; 6],
        eta_d: [0.0; 6],
        f_th,
        tau: [0.0; 6],
        region_f: f,
        inside,
        theta_hat: [1.0; 8],
        health: [1.0; 8],
        disturbance_hat: [0.0; 3],
    }
}

const LO: [f64; 8] = [0.0; 8];
const HI: [f64; 8] = [2.0; 8];
/// κ_r² = 12.25: the true f of a pose `ex` off is ex² − 12.25 (inside for |ex| ≤ 3.5).
const KAPPA: f64 = 3.5;

fn compute(samples: &[Sample], step: f64, fault_time: Option<f64>) -> Metrics {
    Metrics::compute(samples, step, fault_time, KAPPA, &LO, &HI)
}

#[test]
fn table1_sums_on_a_hand_computed_example() {
    // Sample 1: horizontal (3, 4, 0, 0) → 5, vertical (0, 0, 0, 2) → 2.
    // Sample 2: horizontal (1, 1, 1, 1) → 2, vertical (6, 0, 8, 0) → 10.
    let mut a = s(0.0, 0.0, 0.0, true, 0.0);
    a.f_th = [3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0];
    let mut b = s(0.5, 0.0, 0.0, true, 0.0);
    b.f_th = [1.0, 1.0, 1.0, 1.0, 6.0, 0.0, 8.0, 0.0];
    let m = compute(&[a, b], 0.5, None);
    assert_eq!(
        (m.total_input_horizontal_sum_n, m.total_input_vertical_sum_n, m.total_input_sum_n),
        (7.0, 12.0, 19.0)
    );
    assert_eq!(
        (m.total_input_horizontal_ns, m.total_input_vertical_ns, m.total_input_ns),
        (3.5, 6.0, 9.5)
    );
}

#[test]
fn settled_figures_count_only_from_60_s() {
    // True poses 5, 3, 4 m off: outside, inside, outside a 3.5 m region; the controller
    // claims outside, outside, inside.
    let mut v = [
        s(10.0, 5.0, 0.0, false, 9.0),
        s(60.0, 3.0, 0.0, false, 1.0),
        s(61.0, 4.0, 0.0, true, -2.0),
    ];
    v[0].f_th = [9.0; 8];
    // The controller was given poses 1 and 2 m off after 60 s.
    v[1].eta_measured[1] = 1.0;
    v[2].eta_measured = [0.0, 0.0, 2.0, 0.0, 0.0, 0.0];
    let m = compute(&v, 1.0, None);
    assert_eq!(m.max_error_after_60s, 4.0);
    assert!((m.rms_error_after_60s - 12.5f64.sqrt()).abs() < 1e-12);
    // 3 m and 1 m → √10; 2 m: rms of √10 and 2 is √7, the max √10.
    assert_eq!(m.max_error_after_60s_measured, 10f64.sqrt());
    assert!((m.rms_error_after_60s_measured - 7f64.sqrt()).abs() < 1e-12);
    assert_eq!((m.fraction_outside_after_60s, m.fraction_inside_after_60s), (0.5, 0.5));
    assert_eq!(
        (m.fraction_outside_after_60s_measured, m.fraction_inside_after_60s_measured),
        (0.5, 0.5)
    );
    assert_eq!(m.max_abs_force_n, 9.0);
    let short = compute(&v[..1], 1.0, None);
    for x in [
        short.rms_error_after_60s,
        short.max_error_after_60s,
        short.fraction_outside_after_60s,
        short.fraction_inside_after_60s,
    ] {
        assert!(x.is_nan(), "{short:?}");
    }
    for x in [
        short.rms_error_after_60s_measured,
        short.max_error_after_60s_measured,
        short.fraction_outside_after_60s_measured,
        short.fraction_inside_after_60s_measured,
    ] {
        assert!(x.is_nan(), "{short:?}");
    }
}

#[test]
fn settling_estimate_and_disturbance_metrics_on_a_hand_example() {
    // The true pose is on the path throughout (inside from t = 0); the controller judges
    // outside at 0 and 30 s, inside from 59.5 s, out again at 61 s: after 60 s (60, 61, 62)
    // it judged two of three samples inside.
    let mut v: Vec<Sample> =
        [(0.0, false), (30.0, false), (59.5, true), (60.0, true), (61.0, false), (62.0, true)]
            .iter()
            .map(|&(t, inside)| s(t, 0.0, 0.0, inside, 0.0))
            .collect();
    v[1].theta_hat[3] = 3.0; // (3 - 0) / 2 = 1.5: above its bound
    v[4].theta_hat[7] = -1.0; // -0.5: below
    v[2].disturbance_hat = [0.5, -4.0, 1.0];
    let m = compute(&v, 0.5, None);
    assert_eq!(
        (m.fraction_inside_after_60s_measured, m.first_inside_s_measured),
        (2.0 / 3.0, 59.5)
    );
    assert_eq!((m.fraction_inside_after_60s, m.first_inside_s), (1.0, 0.0));
    assert_eq!((m.fraction_outside, m.fraction_outside_measured), (0.0, 0.5));
    assert_eq!((m.theta_hat_rel_min, m.theta_hat_rel_max), (-0.5, 1.5));
    assert_eq!(m.max_abs_disturbance_hat_n, 4.0);
    // Never past 60 s: NaN; 4 m off, never truly inside, nor by the controller: NaN too.
    let m = compute(&[s(0.0, 4.0, 1.0, false, 0.0)], 0.5, None);
    assert!(m.fraction_inside_after_60s.is_nan() && m.first_inside_s.is_nan(), "{m:?}");
    assert!(
        m.fraction_inside_after_60s_measured.is_nan() && m.first_inside_s_measured.is_nan(),
        "{m:?}"
    );
    assert_eq!(
        (m.theta_hat_rel_min, m.theta_hat_rel_max, m.max_abs_disturbance_hat_n),
        (0.5, 0.5, 0.0)
    );
}

#[test]
fn metrics_on_a_hand_computed_example() {
    // True f: 9 − 12.25 = −3.25 (inside), 16 − 12.25 = 3.75 (outside); the controller
    // claimed −1 and 0.5.
    let samples = [s(0.0, 3.0, -1.0, true, 1.0), s(0.5, -4.0, 0.5, false, -3.0)];
    let m = compute(&samples, 0.5, None);
    // Horizontal |F| = 1, 3; vertical 2, 6: (4 + 8) * 0.5.
    assert_eq!(
        (m.total_input_ns, m.total_input_horizontal_ns, m.total_input_vertical_ns),
        (6.0, 2.0, 4.0)
    );
    assert_eq!((m.max_region_f, m.max_region_f_measured, m.max_error_m), (3.75, 0.5, 4.0));
    assert!((m.rms_error_m - 12.5f64.sqrt()).abs() < 1e-15);
    assert_eq!(
        (m.final_error_m, m.fraction_outside, m.fraction_outside_measured, m.max_abs_force_n),
        (4.0, 0.5, 0.5, 6.0)
    );
    assert!(
        m.max_region_f_after_fault.is_nan() && m.fraction_outside_after_fault.is_nan(),
        "no fault: nothing after it"
    );
    assert!(
        m.max_region_f_after_fault_measured.is_nan()
            && m.fraction_outside_after_fault_measured.is_nan()
    );
    assert!(left_region(&samples));
    // Fault at 0.5 s: only the second sample counts.
    let m = compute(&samples, 0.5, Some(0.5));
    assert_eq!((m.max_region_f_after_fault, m.fraction_outside_after_fault), (3.75, 1.0));
    assert_eq!(
        (m.max_region_f_after_fault_measured, m.fraction_outside_after_fault_measured),
        (0.5, 1.0)
    );
    let three = [
        s(0.0, 3.0, -1.0, true, 1.0),
        s(0.5, -4.0, 0.5, false, -3.0),
        s(1.0, 0.0, -0.2, true, 0.0),
    ];
    // Three samples, fault between the first two, then at the last one (true f −12.25).
    let m = compute(&three, 0.5, Some(0.25));
    assert_eq!((m.max_region_f_after_fault, m.fraction_outside_after_fault), (3.75, 0.5));
    let m = compute(&three, 0.5, Some(1.0));
    assert_eq!((m.max_region_f_after_fault, m.fraction_outside_after_fault), (-12.25, 0.0));
    assert_eq!(
        (m.max_region_f_after_fault_measured, m.fraction_outside_after_fault_measured),
        (-0.2, 0.0)
    );
}

#[test]
fn true_figures_score_the_true_pose_and_measured_ones_the_given_pose() {
    // Truly 3 m off (inside the 3.5 m region), the sensors put it 4 m off; and the reverse.
    let mut a = s(0.0, 3.0, 3.75, false, 0.0);
    a.eta_measured = [4.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let mut b = s(1.0, 4.0, -3.25, true, 0.0);
    b.eta_measured = [0.0, -3.0, 0.0, 0.0, 0.0, 0.0];
    let m = compute(&[a, b], 1.0, None);
    assert_eq!((m.first_inside_s, m.first_inside_s_measured), (0.0, 1.0));
    assert_eq!((m.max_error_m, m.final_error_m), (4.0, 4.0));
    assert_eq!((m.max_error_m_measured, m.final_error_m_measured), (4.0, 3.0));
    assert_eq!((m.rms_error_m, m.rms_error_m_measured), (12.5f64.sqrt(), 12.5f64.sqrt()));
    assert_eq!((m.max_region_f, m.max_region_f_measured), (3.75, 3.75));
}

#[test]
fn the_true_region_function_is_the_scaled_squared_offset_less_kappa_squared() {
    // Every axis counts, the angles unwrapped (a yaw 2π off is far outside, as in the controller).
    let mut x = s(0.0, 0.0, 0.0, true, 0.0);
    x.eta = [1.0, -2.0, 0.5, 0.25, 0.0, 3.0];
    x.eta_d = [0.5, -1.0, 0.0, 0.0, 0.5, 1.0];
    // Offsets 0.5, −1, 0.5, 0.25, −0.5, 2: with s = (4, 1, 2, 16, 1, 0.25),
    // 1 + 1 + 0.5 + 1 + 0.25 + 1 = 4.75, less κ² = 0.25.
    assert_eq!(x.region_f_true(0.5, &[4.0, 1.0, 2.0, 16.0, 1.0, 0.25]), 4.5);
    assert_eq!(x.region_f_true(0.5, &REGION_SCALE), 0.25 + 1.0 + 0.25 + 0.0625 + 0.25 + 4.0 - 0.25);
    x.eta = [0.0, 0.0, 0.0, 0.0, 0.0, 2.0 * std::f64::consts::PI];
    x.eta_d = [0.0; 6];
    assert!(x.region_f_true(0.25, &REGION_SCALE) > 39.0);
}

#[test]
fn names_values_and_serde_agree_field_by_field() {
    // Distinct values per field: a name paired with the wrong field shows.
    let m =
        compute(&[s(0.0, 3.0, -1.0, true, 1.0), s(70.0, -4.0, 0.5, false, -3.0)], 0.5, Some(0.0));
    // The serde names in field order are NAMES (the CSV column order is the field order).
    assert_eq!(serde_names(&m), Metrics::NAMES);
    for (name, value) in Metrics::NAMES.iter().zip(m.values()) {
        assert_eq!(m.get(name).map(f64::to_bits), Some(value.to_bits()), "{name}");
    }
    assert_eq!(Metrics::NAMES.len(), 34);
    assert_eq!(
        &Metrics::NAMES[..3],
        &["total_input_Ns", "total_input_horizontal_Ns", "total_input_vertical_Ns"]
    );
    assert_eq!(Metrics::NAMES[CAMPAIGN_DEFAULT - 1], "max_abs_disturbance_hat_N");
    assert_eq!(Metrics::NAMES[21], "fraction_outside_after_60s");
    // Each true region or error figure has its measured twin after the first 22.
    for twin in &Metrics::NAMES[22..] {
        let base = twin.strip_suffix("_measured").unwrap();
        assert!(Metrics::NAMES[..22].contains(&base), "{twin}");
    }
    assert!(m.get("rms_error").is_none());
}

/// The serde names, through a serializer that needs no extra crate: csv writes a struct's
/// field names as its header.
fn serde_names(m: &Metrics) -> Vec<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.serialize(m).unwrap();
    let text = String::from_utf8(w.into_inner().unwrap()).unwrap();
    text.lines().next().unwrap().split(',').map(String::from).collect()
}

#[test]
fn thruster_group_norms_are_the_two_groups_euclidean_norms() {
    // 3-4-5 horizontally, 1-2-2-4 (√25) vertically.
    let [h, v] = thruster_group_norms(&[3.0, 0.0, -4.0, 0.0, 1.0, 2.0, 2.0, -4.0]);
    assert_eq!((h, v), (5.0, 5.0));
}
