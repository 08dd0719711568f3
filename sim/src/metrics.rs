//! Table 1 and the tracking figures, computed from the recorded samples only.

use crate::record::Sample;
use serde::Serialize;
use vehicle::thrusters::{HORIZONTAL, VERTICAL};

/// scenario.md's "total input": Σₖ ‖F_h(tₖ)‖₂ Δt (horizontal), the same for the vertical
/// thrusters, their sum; and the same sums without Δt (the paper's unit "N" suggests those).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TotalInput {
    pub horizontal_ns: f64,
    pub vertical_ns: f64,
    pub total_ns: f64,
    pub horizontal_sum_n: f64,
    pub vertical_sum_n: f64,
    pub total_sum_n: f64,
    pub sample_interval_s: f64,
    pub samples: usize,
}

fn group_norm(f: &[f64; 8], group: &[usize; 4]) -> f64 {
    group.iter().map(|&i| f[i] * f[i]).sum::<f64>().sqrt()
}

pub fn total_input(samples: &[Sample], dt: f64) -> TotalInput {
    let h: f64 = samples.iter().map(|s| group_norm(&s.f_th, &HORIZONTAL)).sum();
    let v: f64 = samples.iter().map(|s| group_norm(&s.f_th, &VERTICAL)).sum();
    TotalInput {
        horizontal_ns: h * dt,
        vertical_ns: v * dt,
        total_ns: (h + v) * dt,
        horizontal_sum_n: h,
        vertical_sum_n: v,
        total_sum_n: h + v,
        sample_interval_s: dt,
        samples: samples.len(),
    }
}

/// Tracking after the transient: samples with t ≥ `after`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Tracking {
    pub rms_error: f64,
    pub max_error: f64,
    pub fraction_outside: f64,
    pub max_abs_force_n: f64,
}

/// With no sample at or after `after` (a run shorter than the transient) the tracking figures are
/// NaN (`null` in summary.json), not a misleading 0.
pub fn tracking(samples: &[Sample], after: f64) -> Tracking {
    let late: Vec<&Sample> = samples.iter().filter(|s| s.t >= after).collect();
    let n = if late.is_empty() { f64::NAN } else { late.len() as f64 };
    Tracking {
        rms_error: (late.iter().map(|s| s.error().powi(2)).sum::<f64>() / n).sqrt(),
        max_error: late.iter().map(|s| s.error()).fold(if late.is_empty() { f64::NAN } else { 0.0 }, f64::max),
        fraction_outside: late.iter().filter(|s| !s.inside).count() as f64 / n,
        max_abs_force_n: samples.iter().flat_map(|s| s.f_th.iter()).map(|f| f.abs()).fold(0.0, f64::max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, f_th: [f64; 8], err: f64, inside: bool) -> Sample {
        Sample {
            t,
            eta: [err, 0.0, 0.0, 0.0, 0.0, 0.0],
            nu: [0.0; 6],
            eta_d: [0.0; 6],
            f_th,
            tau: [0.0; 6],
            region_f: 0.0,
            inside,
            theta_hat: [0.0; 8],
            health: [1.0; 8],
            disturbance_hat: [0.0; 3],
        }
    }

    #[test]
    fn table1_on_a_hand_computed_example() {
        // Sample 1: horizontal (3, 4, 0, 0) → 5, vertical (0, 0, 0, 2) → 2.
        // Sample 2: horizontal (1, 1, 1, 1) → 2, vertical (6, 0, 8, 0) → 10.
        let samples = [sample(0.0, [3.0, 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0], 0.0, true), sample(0.5, [1.0, 1.0, 1.0, 1.0, 6.0, 0.0, 8.0, 0.0], 0.0, true)];
        let t = total_input(&samples, 0.5);
        assert_eq!((t.horizontal_sum_n, t.vertical_sum_n, t.total_sum_n), (7.0, 12.0, 19.0));
        assert_eq!((t.horizontal_ns, t.vertical_ns, t.total_ns), (3.5, 6.0, 9.5));
        assert_eq!(t.samples, 2);
    }

    #[test]
    fn tracking_counts_only_after_the_transient() {
        let samples = [sample(10.0, [9.0; 8], 5.0, false), sample(60.0, [1.0; 8], 3.0, false), sample(61.0, [-2.0; 8], 4.0, true)];
        let tr = tracking(&samples, 60.0);
        assert_eq!(tr.max_error, 4.0);
        assert!((tr.rms_error - (12.5f64).sqrt()).abs() < 1e-12);
        assert_eq!(tr.fraction_outside, 0.5);
        assert_eq!(tr.max_abs_force_n, 9.0);
        let short = tracking(&samples[..1], 60.0);
        assert!(short.rms_error.is_nan() && short.max_error.is_nan() && short.fraction_outside.is_nan());
    }
}
