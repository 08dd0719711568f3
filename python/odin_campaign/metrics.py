"""The metrics of `run-record/src/metrics.rs`, accumulated step by step (no samples kept), with the
same operations in the same order as the Rust code so that both give the same doubles.

The region and error figures score the true pose (the region f of `region_f_true`); their
`*_measured` twins score what the controller was given (its own `region_f` / `inside_region`
outputs and the pose it was fed)."""
import math

from .schema import ALL_METRICS, DEFAULT_METRICS as METRICS, SETTLED_AFTER_S  # noqa: F401  (re-exported)

#: The controller FMU's default `region_scale`, which no master sets.
REGION_SCALE = (1.0,) * 6


def region_f_true(eta, eta_d, kappa_r, scale=REGION_SCALE):
    """f = sum_i s_i (eta_i - eta_d_i)^2 - kappa_r^2, in the controller's order of operations."""
    total = 0.0
    for i in range(6):
        d = eta[i] - eta_d[i]
        total += scale[i] * d * d
    return total - kappa_r * kappa_r


def error(eta, eta_d):
    e2 = 0.0
    for a, b in zip(eta, eta_d):
        d = a - b
        e2 += d * d
    return math.sqrt(e2)


class _Tracking:
    """The region and error figures of one pose (true or given), `suffix` appended to their names."""

    def __init__(self, fault_time, suffix):
        self.fault_time = fault_time
        self.suffix = suffix
        self.max_f = -math.inf
        self.max_e = self.sum_e2 = 0.0
        self.last_e = math.nan
        self.outside = self.n = 0
        self.max_f_after = -math.inf
        self.outside_after = self.n_after = 0
        self.inside_late = self.outside_late = self.n_late = 0
        self.max_e_late = self.sum_e2_late = 0.0
        self.first_inside = math.nan

    def add(self, t, f, inside, e):
        self.max_f = max(self.max_f, f)
        self.max_e = max(self.max_e, e)
        self.sum_e2 += e * e
        self.last_e = e
        self.outside += not inside
        self.n += 1
        if self.fault_time is not None and t >= self.fault_time:
            self.max_f_after = max(self.max_f_after, f)
            self.outside_after += not inside
            self.n_after += 1
        if t >= SETTLED_AFTER_S:
            self.inside_late += inside
            self.outside_late += not inside
            self.n_late += 1
            self.max_e_late = max(self.max_e_late, e)
            self.sum_e2_late += e * e
        if inside and math.isnan(self.first_inside):
            self.first_inside = t

    def values(self):
        n, late = max(self.n, 1), self.n_late
        no_fault = self.fault_time is None
        figures = {
            "max_region_f": self.max_f,
            "max_error_m": self.max_e,
            "rms_error_m": math.sqrt(self.sum_e2 / n),
            "final_error_m": self.last_e,
            "fraction_outside": self.outside / n,
            "max_region_f_after_fault": math.nan if no_fault else self.max_f_after,
            "fraction_outside_after_fault": math.nan if no_fault else self.outside_after / max(self.n_after, 1),
            "fraction_inside_after_60s": self.inside_late / late if late else math.nan,
            "first_inside_s": self.first_inside,
            "rms_error_after_60s": math.sqrt(self.sum_e2_late / late) if late else math.nan,
            "max_error_after_60s": self.max_e_late if late else math.nan,
            "fraction_outside_after_60s": self.outside_late / late if late else math.nan,
        }
        return {k + self.suffix: v for k, v in figures.items()}


class Accumulator:
    def __init__(self, step, fault_time=None, theta_min=(0.0,) * 8, theta_max=(1.0,) * 8, *, kappa_r):
        self.step = step
        self.kappa_r = kappa_r
        self.theta_min = list(theta_min)
        self.width = [hi - lo for lo, hi in zip(theta_min, theta_max)]
        self.rel_min, self.rel_max = math.inf, -math.inf
        self.d_hat = 0.0
        self.h = self.v = 0.0
        self.force = 0.0
        self.truth = _Tracking(fault_time, "")
        self.given = _Tracking(fault_time, "_measured")

    def add(self, t, eta, eta_d, f_th, region_f, inside, theta_hat=(0.0,) * 8, d_hat=(0.0,) * 3, eta_measured=None):
        """One sample: the true pose `eta`, and the controller's `region_f`, `inside` from the pose
        it was given, `eta_measured` (the true pose when None: ideal sensors)."""
        h = 0.0
        for i in (0, 1, 2, 3):
            h += f_th[i] * f_th[i]
        v = 0.0
        for i in (4, 5, 6, 7):
            v += f_th[i] * f_th[i]
        self.h += math.sqrt(h)
        self.v += math.sqrt(v)
        f = region_f_true(eta, eta_d, self.kappa_r)
        self.truth.add(t, f, f <= 0.0, error(eta, eta_d))
        self.given.add(t, region_f, inside, error(eta if eta_measured is None else eta_measured, eta_d))
        for x in f_th:
            self.force = max(self.force, abs(x))
        for i in range(8):
            r = (theta_hat[i] - self.theta_min[i]) / self.width[i]
            self.rel_min = min(self.rel_min, r)
            self.rel_max = max(self.rel_max, r)
        for d in d_hat:
            self.d_hat = max(self.d_hat, abs(d))

    def values(self):
        """Every metric of the schema, by name."""
        out = {
            "total_input_Ns": (self.h + self.v) * self.step,
            "total_input_horizontal_Ns": self.h * self.step,
            "total_input_vertical_Ns": self.v * self.step,
            "max_abs_force_N": self.force,
            "theta_hat_rel_min": self.rel_min,
            "theta_hat_rel_max": self.rel_max,
            "max_abs_disturbance_hat_N": self.d_hat,
            "total_input_horizontal_sum_N": self.h,
            "total_input_vertical_sum_N": self.v,
            "total_input_sum_N": self.h + self.v,
        }
        out.update(self.truth.values())
        out.update(self.given.values())
        return {name: out[name] for name in ALL_METRICS}
