//! What a campaign records of a run, computed from its samples (which are dropped afterwards).
//! `python/odin_campaign/metrics.py` computes the same figures in the same order of operations.

use sim::metrics::total_input;
use sim::record::Sample;

/// Every metric a campaign file may name, in CSV column order.
pub const METRICS: [&str; 16] = [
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
    "fraction_inside_after_60s",
    "first_inside_s",
    "theta_hat_rel_min",
    "theta_hat_rel_max",
    "max_abs_disturbance_hat_N",
];

/// The time after which `fraction_inside_after_60s` counts (the 60 s of Table 1 and of the robustness targets, docs/results.md).
pub const SETTLED_AFTER_S: f64 = 60.0;

/// All metrics of one run, in [`METRICS`] order. The `_after_fault` ones cover the samples at and
/// after `fault_time` (the start-up transient, which every run has, is left out); they are NaN
/// for a fault-free run. `theta_min`, `theta_max` are the bounds θ̂ is measured against:
/// `theta_hat_rel_*` is (θ̂ᵢ − θ_min,i)/(θ_max,i − θ_min,i), in [0, 1] while θ̂ is inside them.
pub fn compute(samples: &[Sample], step: f64, fault_time: Option<f64>, theta_min: &[f64; 8], theta_max: &[f64; 8]) -> [f64; 16] {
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
    let late: Vec<&Sample> = samples.iter().filter(|s| s.t >= SETTLED_AFTER_S).collect();
    let inside_late = if late.is_empty() { f64::NAN } else { late.iter().filter(|s| s.inside).count() as f64 / late.len() as f64 };
    let first_inside = samples.iter().find(|s| s.inside).map_or(f64::NAN, |s| s.t);
    let width: Vec<f64> = (0..8).map(|i| theta_max[i] - theta_min[i]).collect();
    let rel = samples.iter().flat_map(|s| (0..8).map(|i| (s.theta_hat[i] - theta_min[i]) / width[i]).collect::<Vec<_>>());
    let (rel_min, rel_max) = rel.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| (lo.min(r), hi.max(r)));
    let d_hat = samples.iter().flat_map(|s| s.disturbance_hat.iter()).map(|d| d.abs()).fold(0.0, f64::max);
    [t.total_ns, t.horizontal_ns, t.vertical_ns, max_f, max_e, rms, last, outside, force, max_f_after, outside_after, inside_late, first_inside, rel_min, rel_max, d_hat]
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
        Sample {
            t,
            eta: [ex, 0.0, 0.0, 0.0, 0.0, 0.0],
            nu: [0.0; 6],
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

    fn compute(samples: &[Sample], step: f64, fault_time: Option<f64>) -> [f64; 16] {
        super::compute(samples, step, fault_time, &LO, &HI)
    }

    #[test]
    fn settling_estimate_and_disturbance_metrics_on_a_hand_example() {
        // Outside at 0 and 30 s, inside from 59.5 s, out again at 61 s: after 60 s (60, 61, 62)
        // two of three samples are inside.
        let mut v: Vec<Sample> = [(0.0, false), (30.0, false), (59.5, true), (60.0, true), (61.0, false), (62.0, true)]
            .iter()
            .map(|&(t, inside)| s(t, 0.0, 0.0, inside, 0.0))
            .collect();
        v[1].theta_hat[3] = 3.0; // (3 - 0) / 2 = 1.5: above its bound
        v[4].theta_hat[7] = -1.0; // -0.5: below
        v[2].disturbance_hat = [0.5, -4.0, 1.0];
        let m = compute(&v, 0.5, None);
        assert_eq!(m[11], 2.0 / 3.0);
        assert_eq!(m[12], 59.5);
        assert_eq!((m[13], m[14]), (-0.5, 1.5));
        assert_eq!(m[15], 4.0);
        // Never inside, never past 60 s: NaN for both; estimates at 1 of 2 give 0.5.
        let short = [s(0.0, 1.0, 1.0, false, 0.0)];
        let m = compute(&short, 0.5, None);
        assert!(m[11].is_nan() && m[12].is_nan(), "{m:?}");
        assert_eq!((m[13], m[14], m[15]), (0.5, 0.5, 0.0));
        assert_eq!(METRICS[11..], ["fraction_inside_after_60s", "first_inside_s", "theta_hat_rel_min", "theta_hat_rel_max", "max_abs_disturbance_hat_N"]);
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
