"""The metrics of `campaign/src/metrics.rs`, accumulated step by step (no samples kept), with the
same operations in the same order as the Rust code so that both give the same doubles."""
import math

from .schema import DEFAULT_METRICS as METRICS, SETTLED_AFTER_S  # noqa: F401  (re-exported)


class Accumulator:
    def __init__(self, step, fault_time=None, theta_min=(0.0,) * 8, theta_max=(1.0,) * 8):
        self.step = step
        self.fault_time = fault_time
        self.theta_min = list(theta_min)
        self.width = [hi - lo for lo, hi in zip(theta_min, theta_max)]
        self.rel_min, self.rel_max = math.inf, -math.inf
        self.d_hat = 0.0
        self.first_inside = math.nan
        self.inside_late = self.n_late = 0
        self.max_f_after = -math.inf
        self.outside_after = self.n_after = 0
        self.h = self.v = 0.0
        self.max_f = -math.inf
        self.max_e = self.sum_e2 = self.force = 0.0
        self.last_e = math.nan
        self.outside = self.n = 0

    def add(self, t, eta, eta_d, f_th, region_f, inside, theta_hat=(0.0,) * 8, d_hat=(0.0,) * 3):
        h = 0.0
        for i in (0, 1, 2, 3):
            h += f_th[i] * f_th[i]
        v = 0.0
        for i in (4, 5, 6, 7):
            v += f_th[i] * f_th[i]
        self.h += math.sqrt(h)
        self.v += math.sqrt(v)
        self.max_f = max(self.max_f, region_f)
        e2 = 0.0
        for a, b in zip(eta, eta_d):
            d = a - b
            e2 += d * d
        e = math.sqrt(e2)
        self.max_e = max(self.max_e, e)
        self.sum_e2 += e * e
        self.last_e = e
        self.outside += not inside
        for f in f_th:
            self.force = max(self.force, abs(f))
        self.n += 1
        if self.fault_time is not None and t >= self.fault_time:
            self.max_f_after = max(self.max_f_after, region_f)
            self.outside_after += not inside
            self.n_after += 1
        if t >= SETTLED_AFTER_S:
            self.inside_late += inside
            self.n_late += 1
        if inside and math.isnan(self.first_inside):
            self.first_inside = t
        for i in range(8):
            r = (theta_hat[i] - self.theta_min[i]) / self.width[i]
            self.rel_min = min(self.rel_min, r)
            self.rel_max = max(self.rel_max, r)
        for d in d_hat:
            self.d_hat = max(self.d_hat, abs(d))

    def values(self):
        n = max(self.n, 1)
        return {
            "total_input_Ns": (self.h + self.v) * self.step,
            "total_input_horizontal_Ns": self.h * self.step,
            "total_input_vertical_Ns": self.v * self.step,
            "max_region_f": self.max_f,
            "max_error_m": self.max_e,
            "rms_error_m": math.sqrt(self.sum_e2 / n),
            "final_error_m": self.last_e,
            "fraction_outside": self.outside / n,
            "max_abs_force_N": self.force,
            "max_region_f_after_fault": math.nan if self.fault_time is None else self.max_f_after,
            "fraction_outside_after_fault":
                math.nan if self.fault_time is None else self.outside_after / max(self.n_after, 1),
            "fraction_inside_after_60s": self.inside_late / self.n_late if self.n_late else math.nan,
            "first_inside_s": self.first_inside,
            "theta_hat_rel_min": self.rel_min,
            "theta_hat_rel_max": self.rel_max,
            "max_abs_disturbance_hat_N": self.d_hat,
        }
