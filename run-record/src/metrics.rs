//! The figures of one run, computed from its samples only: one struct, [`Metrics`], whose serde
//! names are the names everywhere (summary.json's keys, the campaign results' columns, a campaign
//! file's `metrics`, `python/odin_campaign/schema.json`). `python/odin_campaign/metrics.py`
//! computes the same figures step by step with the same operations in the same order.

use crate::Sample;
use serde::{Deserialize, Serialize};

/// The time after which the "settled" figures count (`*_after_60s`): the 60 s of Table 1 and of
/// the robustness targets (docs/results.md).
pub const SETTLED_AFTER_S: f64 = 60.0;

/// Defines [`Metrics`] and its name list from one list, so that a field, its serde name and its
/// place in [`Metrics::NAMES`] / [`Metrics::values`] cannot drift apart.
macro_rules! metrics {
    ($( $(#[doc = $doc:literal])+ $field:ident => $name:literal, )+) => {
        /// Every metric of a run, in CSV column order (the field order). NaN where a figure has
        /// no sample to come from (`null` in JSON).
        #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct Metrics {
            $( $(#[doc = $doc])+ #[serde(rename = $name)] pub $field: f64, )+
        }

        impl Metrics {
            /// The names, in field order.
            pub const NAMES: [&'static str; [$($name),+].len()] = [$($name),+];
            /// One line per metric, what it is (from the field docs), in field order.
            pub const DESCRIPTIONS: [&'static str; [$($name),+].len()] = [$(concat!($($doc),+)),+];

            /// The values, in [`Metrics::NAMES`] order.
            pub fn values(&self) -> [f64; Self::NAMES.len()] {
                [$(self.$field),+]
            }
        }
    };
}

metrics! {
    /// Σₖ (‖F_h(tₖ)‖₂ + ‖F_v(tₖ)‖₂) Δt over all samples (N·s), Table 1's "total input".
    total_input_ns => "total_input_Ns",
    /// Σₖ ‖F_h(tₖ)‖₂ Δt, the horizontal thrusters 1-4 (N·s).
    total_input_horizontal_ns => "total_input_horizontal_Ns",
    /// Σₖ ‖F_v(tₖ)‖₂ Δt, the vertical thrusters 5-8 (N·s).
    total_input_vertical_ns => "total_input_vertical_Ns",
    /// The largest region function f of the true pose over all samples (≤ 0: never outside).
    max_region_f => "max_region_f",
    /// max ‖η − η_d‖ of the true pose over all samples (m and rad together).
    max_error_m => "max_error_m",
    /// rms ‖η − η_d‖ of the true pose over all samples, the start-up transient included.
    rms_error_m => "rms_error_m",
    /// ‖η − η_d‖ of the true pose at the last sample.
    final_error_m => "final_error_m",
    /// The fraction of all samples whose true pose is outside the region.
    fraction_outside => "fraction_outside",
    /// max |F_i| over all samples and thrusters (N).
    max_abs_force_n => "max_abs_force_N",
    /// The largest f of the true pose at and after the fault time (NaN without a fault).
    max_region_f_after_fault => "max_region_f_after_fault",
    /// The fraction of the samples at and after the fault time whose true pose is outside the region (NaN without a fault).
    fraction_outside_after_fault => "fraction_outside_after_fault",
    /// The fraction of the samples at and after 60 s whose true pose is inside the region (NaN for a shorter run).
    fraction_inside_after_60s => "fraction_inside_after_60s",
    /// The time of the first sample whose true pose is inside the region (NaN if never inside).
    first_inside_s => "first_inside_s",
    /// The smallest (θ̂ᵢ − θ_min,i)/(θ_max,i − θ_min,i) over all samples and parameters.
    theta_hat_rel_min => "theta_hat_rel_min",
    /// The largest (θ̂ᵢ − θ_min,i)/(θ_max,i − θ_min,i).
    theta_hat_rel_max => "theta_hat_rel_max",
    /// max |disturbance_hat_i| over all samples (N; 0 with law 0).
    max_abs_disturbance_hat_n => "max_abs_disturbance_hat_N",
    /// Σₖ ‖F_h(tₖ)‖₂ without Δt (N): Table 1's "sum N" (what the paper's unit suggests).
    total_input_horizontal_sum_n => "total_input_horizontal_sum_N",
    /// Σₖ ‖F_v(tₖ)‖₂ without Δt (N).
    total_input_vertical_sum_n => "total_input_vertical_sum_N",
    /// Σₖ (‖F_h(tₖ)‖₂ + ‖F_v(tₖ)‖₂) without Δt (N).
    total_input_sum_n => "total_input_sum_N",
    /// rms ‖η − η_d‖ of the true pose over the samples at and after 60 s (Table 1's "rms error after 60 s"; NaN for a shorter run).
    rms_error_after_60s => "rms_error_after_60s",
    /// max ‖η − η_d‖ of the true pose over the samples at and after 60 s (NaN for a shorter run).
    max_error_after_60s => "max_error_after_60s",
    /// The fraction of the samples at and after 60 s whose true pose is outside the region (NaN for a shorter run).
    fraction_outside_after_60s => "fraction_outside_after_60s",
    /// The largest region_f the controller output (f of the pose it was given) over all samples.
    max_region_f_measured => "max_region_f_measured",
    /// max ‖η_measured − η_d‖ over all samples: the pose the controller was given.
    max_error_m_measured => "max_error_m_measured",
    /// rms ‖η_measured − η_d‖ over all samples (the pose the controller was given).
    rms_error_m_measured => "rms_error_m_measured",
    /// ‖η_measured − η_d‖ at the last sample (the pose the controller was given).
    final_error_m_measured => "final_error_m_measured",
    /// The fraction of all samples the controller judged outside (its inside_region, from the pose it was given).
    fraction_outside_measured => "fraction_outside_measured",
    /// The largest region_f the controller output at and after the fault time (NaN without a fault).
    max_region_f_after_fault_measured => "max_region_f_after_fault_measured",
    /// The fraction of the samples at and after the fault time the controller judged outside (NaN without a fault).
    fraction_outside_after_fault_measured => "fraction_outside_after_fault_measured",
    /// The fraction of the samples at and after 60 s the controller judged inside (NaN for a shorter run).
    fraction_inside_after_60s_measured => "fraction_inside_after_60s_measured",
    /// The time of the first sample the controller judged inside (NaN if never).
    first_inside_s_measured => "first_inside_s_measured",
    /// rms ‖η_measured − η_d‖ over the samples at and after 60 s (the pose the controller was given; NaN for a shorter run).
    rms_error_after_60s_measured => "rms_error_after_60s_measured",
    /// max ‖η_measured − η_d‖ over the samples at and after 60 s (the pose the controller was given; NaN for a shorter run).
    max_error_after_60s_measured => "max_error_after_60s_measured",
    /// The fraction of the samples at and after 60 s the controller judged outside (NaN for a shorter run).
    fraction_outside_after_60s_measured => "fraction_outside_after_60s_measured",
}

/// How many of [`Metrics::NAMES`] a campaign records when its file names none: the first 16, the
/// results.csv columns campaigns have always had. The Table 1 sums and the `*_after_60s` figures
/// after them are recorded when a campaign file names them.
pub const CAMPAIGN_DEFAULT: usize = 16;

const HORIZONTAL: [usize; 4] = [0, 1, 2, 3];
const VERTICAL: [usize; 4] = [4, 5, 6, 7];

fn group_norm(f: &[f64; 8], group: &[usize; 4]) -> f64 {
    group.iter().map(|&i| f[i] * f[i]).sum::<f64>().sqrt()
}

/// The Euclidean norms of the horizontal (1–4) and the vertical (5–8) thrusters' commands: one
/// sample's term of Table 1's two sums (the closed-loop FMU's `total_input` adds the same terms).
pub fn thruster_group_norms(f: &[f64; 8]) -> [f64; 2] {
    [group_norm(f, &HORIZONTAL), group_norm(f, &VERTICAL)]
}

/// The region scaling s (the controller FMU's `region_scale`) the true region is scored with: its
/// default, 1 on every axis, which no master (sim, the Python loop, the system structures) sets.
pub const REGION_SCALE: [f64; 6] = [1.0; 6];

/// The figures that depend on which pose is scored (the true one, or the one the controller was
/// given), accumulated one sample at a time. Each figure folds its samples in their order with
/// the operations a collect-then-compute would use, so that the result does not depend on
/// whether the run kept its samples.
#[derive(Clone, Debug)]
struct Tracking {
    n: usize,
    max_f: f64,
    max_error: f64,
    sum_sq_error: f64,
    final_error: f64,
    outside: usize,
    n_after_fault: usize,
    max_f_after_fault: f64,
    outside_after_fault: usize,
    first_inside: f64,
    n_late: usize,
    inside_late: usize,
    outside_late: usize,
    sum_sq_error_late: f64,
    max_error_late: f64,
}

/// The figures of one [`Tracking`], in the order of their fields in [`Metrics`].
struct Tracked {
    max_f: f64,
    max_error: f64,
    rms_error: f64,
    final_error: f64,
    outside: f64,
    max_f_after_fault: f64,
    outside_after_fault: f64,
    inside_after_60s: f64,
    first_inside: f64,
    rms_error_after_60s: f64,
    max_error_after_60s: f64,
    outside_after_60s: f64,
}

/// The neutral element of `Iterator::sum` for f64 (−0.0, so that a sum of no terms is −0.0):
/// the running sums start from it, as a sum over a collected time series would.
const SUM_START: f64 = -0.0;

impl Tracking {
    fn new() -> Tracking {
        Tracking {
            n: 0,
            max_f: f64::NEG_INFINITY,
            max_error: 0.0,
            sum_sq_error: SUM_START,
            final_error: f64::NAN,
            outside: 0,
            n_after_fault: 0,
            max_f_after_fault: f64::NEG_INFINITY,
            outside_after_fault: 0,
            first_inside: f64::NAN,
            n_late: 0,
            inside_late: 0,
            outside_late: 0,
            sum_sq_error_late: SUM_START,
            max_error_late: 0.0,
        }
    }

    /// One sample at `t`: region function `f`, judged `inside` or not, error `error`.
    fn push(&mut self, t: f64, f: f64, inside: bool, error: f64, fault_time: Option<f64>) {
        self.n += 1;
        self.max_f = self.max_f.max(f);
        self.max_error = self.max_error.max(error);
        self.sum_sq_error += error.powi(2);
        self.final_error = error;
        self.outside += !inside as usize;
        if fault_time.is_some_and(|tf| t >= tf) {
            self.n_after_fault += 1;
            self.max_f_after_fault = self.max_f_after_fault.max(f);
            self.outside_after_fault += !inside as usize;
        }
        if inside && self.first_inside.is_nan() {
            self.first_inside = t;
        }
        if t >= SETTLED_AFTER_S {
            self.n_late += 1;
            self.inside_late += inside as usize;
            self.outside_late += !inside as usize;
            self.sum_sq_error_late += error.powi(2);
            self.max_error_late = self.max_error_late.max(error);
        }
    }

    fn finish(&self, fault_time: Option<f64>) -> Tracked {
        let n = self.n.max(1) as f64;
        let (max_f_after_fault, outside_after_fault) = match fault_time {
            None => (f64::NAN, f64::NAN),
            Some(_) => (
                self.max_f_after_fault,
                self.outside_after_fault as f64 / self.n_after_fault.max(1) as f64,
            ),
        };
        // With no sample after 60 s (a run shorter than the transient) the settled figures are
        // NaN, not a misleading 0.
        let n_late = if self.n_late == 0 { f64::NAN } else { self.n_late as f64 };
        Tracked {
            max_f: self.max_f,
            max_error: self.max_error,
            rms_error: (self.sum_sq_error / n).sqrt(),
            final_error: self.final_error,
            outside: self.outside as f64 / n,
            max_f_after_fault,
            outside_after_fault,
            inside_after_60s: self.inside_late as f64 / n_late,
            first_inside: self.first_inside,
            rms_error_after_60s: (self.sum_sq_error_late / n_late).sqrt(),
            max_error_after_60s: if self.n_late == 0 { f64::NAN } else { self.max_error_late },
            outside_after_60s: self.outside_late as f64 / n_late,
        }
    }
}

/// [`Metrics`] computed as a run goes: [`MetricsAccumulator::push`] each sample in time order,
/// then [`MetricsAccumulator::finish`]. Its memory does not grow with the run, so a campaign run
/// keeps no time series. [`Metrics::compute`] is this over a recorded run, so the two cannot
/// disagree.
#[derive(Clone, Debug)]
pub struct MetricsAccumulator {
    step: f64,
    fault_time: Option<f64>,
    kappa_r: f64,
    theta_min: [f64; 8],
    width: [f64; 8],
    horizontal: f64,
    vertical: f64,
    max_abs_force: f64,
    max_abs_disturbance_hat: f64,
    rel_min: f64,
    rel_max: f64,
    truth: Tracking,
    seen: Tracking,
}

impl MetricsAccumulator {
    /// An accumulator for the arguments of [`Metrics::compute`] (which says what they mean).
    pub fn new(
        step: f64, fault_time: Option<f64>, kappa_r: f64, theta_min: &[f64; 8],
        theta_max: &[f64; 8],
    ) -> MetricsAccumulator {
        MetricsAccumulator {
            step,
            fault_time,
            kappa_r,
            theta_min: *theta_min,
            width: std::array::from_fn(|i| theta_max[i] - theta_min[i]),
            horizontal: SUM_START,
            vertical: SUM_START,
            max_abs_force: 0.0,
            max_abs_disturbance_hat: 0.0,
            rel_min: f64::INFINITY,
            rel_max: f64::NEG_INFINITY,
            truth: Tracking::new(),
            seen: Tracking::new(),
        }
    }

    /// The next sample of the run.
    pub fn push(&mut self, s: &Sample) {
        let [h, v] = thruster_group_norms(&s.f_th);
        self.horizontal += h;
        self.vertical += v;
        let f = s.region_f_true(self.kappa_r, &REGION_SCALE);
        self.truth.push(s.t, f, f <= 0.0, s.error(), self.fault_time);
        self.seen.push(s.t, s.region_f, s.inside, s.error_measured(), self.fault_time);
        for (i, th) in s.theta_hat.iter().enumerate() {
            let r = (th - self.theta_min[i]) / self.width[i];
            (self.rel_min, self.rel_max) = (self.rel_min.min(r), self.rel_max.max(r));
        }
        self.max_abs_force = s.f_th.iter().fold(self.max_abs_force, |m, f| m.max(f.abs()));
        self.max_abs_disturbance_hat =
            s.disturbance_hat.iter().fold(self.max_abs_disturbance_hat, |m, d| m.max(d.abs()));
    }

    /// The metrics of the samples pushed so far.
    pub fn finish(&self) -> Metrics {
        let (h, v, step) = (self.horizontal, self.vertical, self.step);
        let truth = self.truth.finish(self.fault_time);
        let seen = self.seen.finish(self.fault_time);
        Metrics {
            total_input_ns: (h + v) * step,
            total_input_horizontal_ns: h * step,
            total_input_vertical_ns: v * step,
            max_region_f: truth.max_f,
            max_error_m: truth.max_error,
            rms_error_m: truth.rms_error,
            final_error_m: truth.final_error,
            fraction_outside: truth.outside,
            max_abs_force_n: self.max_abs_force,
            max_region_f_after_fault: truth.max_f_after_fault,
            fraction_outside_after_fault: truth.outside_after_fault,
            fraction_inside_after_60s: truth.inside_after_60s,
            first_inside_s: truth.first_inside,
            theta_hat_rel_min: self.rel_min,
            theta_hat_rel_max: self.rel_max,
            max_abs_disturbance_hat_n: self.max_abs_disturbance_hat,
            total_input_horizontal_sum_n: h,
            total_input_vertical_sum_n: v,
            total_input_sum_n: h + v,
            rms_error_after_60s: truth.rms_error_after_60s,
            max_error_after_60s: truth.max_error_after_60s,
            fraction_outside_after_60s: truth.outside_after_60s,
            max_region_f_measured: seen.max_f,
            max_error_m_measured: seen.max_error,
            rms_error_m_measured: seen.rms_error,
            final_error_m_measured: seen.final_error,
            fraction_outside_measured: seen.outside,
            max_region_f_after_fault_measured: seen.max_f_after_fault,
            fraction_outside_after_fault_measured: seen.outside_after_fault,
            fraction_inside_after_60s_measured: seen.inside_after_60s,
            first_inside_s_measured: seen.first_inside,
            rms_error_after_60s_measured: seen.rms_error_after_60s,
            max_error_after_60s_measured: seen.max_error_after_60s,
            fraction_outside_after_60s_measured: seen.outside_after_60s,
        }
    }
}

impl Metrics {
    /// The value of the metric called `name`, if there is one.
    pub fn get(&self, name: &str) -> Option<f64> {
        Self::NAMES.iter().position(|n| *n == name).map(|i| self.values()[i])
    }

    /// All metrics of a run sampled every `step` s, for a region of half-size `kappa_r` (scaled
    /// by [`REGION_SCALE`]). The region and error figures score the true pose (`Sample::eta`,
    /// the region f of [`Sample::region_f_true`]); their `*_measured` twins score what the
    /// controller was given (its own `region_f` / `inside_region` outputs and
    /// `Sample::eta_measured`). The `_after_fault` ones cover the samples at and after
    /// `fault_time` (the start-up transient, which every run has, is left out); they are NaN for
    /// a fault-free run. `theta_min`, `theta_max` are the bounds θ̂ is measured against:
    /// `theta_hat_rel_*` is (θ̂ᵢ − θ_min,i)/(θ_max,i − θ_min,i), in [0, 1] while θ̂ is inside them.
    /// Every sample fed to a [`MetricsAccumulator`] in order.
    pub fn compute(
        samples: &[Sample], step: f64, fault_time: Option<f64>, kappa_r: f64, theta_min: &[f64; 8],
        theta_max: &[f64; 8],
    ) -> Metrics {
        let mut acc = MetricsAccumulator::new(step, fault_time, kappa_r, theta_min, theta_max);
        for s in samples {
            acc.push(s);
        }
        acc.finish()
    }
}

/// Law 1's default projection bounds of θ̂, [0.5 θ, 1.5 θ] (the controller FMU's `theta_min`,
/// `theta_max` defaults), against which `theta_hat_rel_*` measures both laws' θ̂ (campaigns and
/// summary.json alike).
pub fn theta_bounds(theta: &[f64; 8]) -> ([f64; 8], [f64; 8]) {
    (theta.map(|t| t * 0.5), theta.map(|t| t * 1.5))
}

/// Whether the region was ever left (a sample outside it).
pub fn left_region(samples: &[Sample]) -> bool {
    samples.iter().any(|s| !s.inside)
}

#[cfg(test)]
mod tests;
