//! What a campaign records of a run, computed from its samples (which are dropped afterwards).
//! `python/odin_campaign/metrics.py` computes the same figures in the same order of operations.

use sim::metrics::total_input;
use sim::record::Sample;

/// Every metric a campaign file may name, in CSV column order.
pub const METRICS: [&str; 11] = [
    "total_input_Ns",
    "total_input_horizontal_Ns",
    "total_input_vertical_Ns",
    "max_region_f",
    "max_error_m",
    "rms_error_m",
    "final_error_m",
    "fraction_outside",
    "max_abs_force_N",
    "max_region_f_after_fault",
    "fraction_outside_after_fault",
];

/// All metrics of one run, in [`METRICS`] order. The `_after_fault` ones cover the samples at and
/// after `fault_time` (the start-up transient, which every run has, is left out); they are NaN
/// for a fault-free run.
pub fn compute(samples: &[Sample], step: f64, fault_time: Option<f64>) -> [f64; 11] {
    let t = total_input(samples, step);
    let n = samples.len().max(1) as f64;
    let max_f = samples.iter().map(|s| s.region_f).fold(f64::NEG_INFINITY, f64::max);
    let max_e = samples.iter().map(|s| s.error()).fold(0.0, f64::max);
    let rms = (samples.iter().map(|s| s.error().powi(2)).sum::<f64>() / n).sqrt();
    let last = samples.last().map(|s| s.error()).unwrap_or(f64::NAN);
    let outside = samples.iter().filter(|s| !s.inside).count() as f64 / n;
    let force = samples.iter().flat_map(|s| s.f_th.iter()).map(|f| f.abs()).fold(0.0, f64::max);
    let (max_f_after, outside_after) = match fault_time {
        None => (f64::NAN, f64::NAN),
        Some(tf) => {
            let after: Vec<&Sample> = samples.iter().filter(|s| s.t >= tf).collect();
            let max_f = after.iter().map(|s| s.region_f).fold(f64::NEG_INFINITY, f64::max);
            let outside = after.iter().filter(|s| !s.inside).count() as f64 / after.len().max(1) as f64;
            (max_f, outside)
        }
    };
    [t.total_ns, t.horizontal_ns, t.vertical_ns, max_f, max_e, rms, last, outside, force, max_f_after, outside_after]
}

/// Whether the region was ever left (a sample outside it).
pub fn left_region(samples: &[Sample]) -> bool {
    samples.iter().any(|s| !s.inside)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(t: f64, ex: f64, f: f64, inside: bool, f1: f64) -> Sample {
        let mut f_th = [0.0; 8];
        f_th[0] = f1;
        f_th[4] = 2.0 * f1;
        Sample { t, eta: [ex, 0.0, 0.0, 0.0, 0.0, 0.0], nu: [0.0; 6], eta_d: [0.0; 6], f_th, tau: [0.0; 6], region_f: f, inside, theta_hat: [0.0; 8], health: [1.0; 8] }
    }

    #[test]
    fn metrics_on_a_hand_computed_example() {
        let samples = [s(0.0, 3.0, -1.0, true, 1.0), s(0.5, -4.0, 0.5, false, -3.0)];
        let m = compute(&samples, 0.5, None);
        // Horizontal |F| = 1, 3; vertical 2, 6: (4 + 8) * 0.5.
        assert_eq!(&m[..3], &[6.0, 2.0, 4.0]);
        assert_eq!(m[3], 0.5);
        assert_eq!(m[4], 4.0);
        assert!((m[5] - 12.5f64.sqrt()).abs() < 1e-15);
        assert_eq!((m[6], m[7], m[8]), (4.0, 0.5, 6.0));
        assert!(m[9].is_nan() && m[10].is_nan(), "no fault: nothing after it");
        assert!(left_region(&samples));
        // Fault at 0.5 s: only the second sample counts.
        let m = compute(&samples, 0.5, Some(0.5));
        assert_eq!((m[9], m[10]), (0.5, 1.0));
        let three = [s(0.0, 3.0, -1.0, true, 1.0), s(0.5, -4.0, 0.5, false, -3.0), s(1.0, 0.0, -0.2, true, 0.0)];
        // Three samples, fault between the first two, then at the last one.
        let m = compute(&three, 0.5, Some(0.25));
        assert_eq!((m[9], m[10]), (0.5, 0.5));
        let m = compute(&three, 0.5, Some(1.0));
        assert_eq!((m[9], m[10]), (-0.2, 0.0));
    }
}
