"""The metrics of `campaign/src/metrics.rs`, accumulated step by step (no samples kept), with the
same operations in the same order as the Rust code so that both give the same doubles."""
import math

METRICS = ("total_input_Ns", "total_input_horizontal_Ns", "total_input_vertical_Ns", "max_region_f",
           "max_error_m", "rms_error_m", "final_error_m", "fraction_outside", "max_abs_force_N",
           "max_region_f_after_fault", "fraction_outside_after_fault")


class Accumulator:
    def __init__(self, step, fault_time=None):
        self.step = step
        self.fault_time = fault_time
        self.max_f_after = -math.inf
        self.outside_after = self.n_after = 0
        self.h = self.v = 0.0
        self.max_f = -math.inf
        self.max_e = self.sum_e2 = self.force = 0.0
        self.last_e = math.nan
        self.outside = self.n = 0

    def add(self, t, eta, eta_d, f_th, region_f, inside):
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
        }
