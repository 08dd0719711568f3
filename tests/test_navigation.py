"""The navigation observer (navigation/, docs/navigation.md) against an independent numpy
implementation written from docs/navigation.md, step by step on a recorded sensor stream.

The numpy filter discretises differently from the Rust one: Φ = expm(A h) and Q_d by Van Loan's
matrix exponential (scipy) for every block, where the Rust filter uses the closed-form
exponential of the low-frequency block and a third-order series for its Q_d; it updates each
axis with all of its new readings at once (a batch update), where the Rust filter updates one
scalar reading at a time. In exact arithmetic both give the same estimate.

The same stream drives the packaged observer FMUs (OdinNavigation.fmu, FMI 2.0, and
OdinNavigation3.fmu, FMI 3.0) through fmpy: the `fresh` flags become `sensor_count`
increments, the observer starts on the readings set in initialization mode, and every doStep's
outputs agree with the numpy filter as the replay's do.
"""
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu
from scipy.linalg import expm

import odin_numpy as odin

H = 0.01
SIGMA = np.array([0.1, 0.01, 0.005, 0.026, 0.0012])   # position, depth, attitude, velocity, angular rate
GYRO_RATE, GYRO_WALK = 200.0, 1e-4
RATES = np.array([1.0, 10.0, 100.0, 20.0, 100.0])        # readings per second, per group
WAVE = dict(omega0=1.56, zeta=0.1, sigma=np.array([0.06, 0.03, 0.065]))
M = odin.MASS + odin.X_UDOT
K_DRAG = -odin.D_T1 / M
G_DOWN = (odin.WEIGHT - odin.BUOYANCY) / M
Q_V, Q_C = 1e-6, 3e-6
Q_B = 1e-8
SD_C, SD_B = 0.1, 0.01
K_O = 0.3
FLOOR = 1e-3


def rotation(phi, th, psi):
    return odin.jacobian(np.array([0, 0, 0, phi, th, psi]))[:3, :3]


def euler_rates(phi, th):
    return odin.jacobian(np.array([0, 0, 0, phi, th, 0.0]))[3:, 3:]


def van_loan(a, qc, h):
    n = a.shape[0]
    m = np.zeros((2 * n, 2 * n))
    m[:n, :n], m[:n, n:], m[n:, n:] = -a * h, qc * h, a.T * h
    e = expm(m)
    phi = e[n:, n:].T
    return phi, phi @ e[:n, n:]


class NumpyObserver:
    def __init__(self, kind, eta, nu):
        self.wave = kind == "wave_filter"
        sig = np.maximum(SIGMA, FLOOR)
        self.sig = sig
        v0 = rotation(*eta[3:]) @ nu[:3]
        # Per axis [p_L, v_L, c, b, p_W, v_W].
        self.x = np.zeros((3, 6))
        self.p = np.zeros((3, 6, 6))
        for i in range(3):
            self.x[i, :2] = eta[i], v0[i]
            sd_p = sig[1] if i == 2 else sig[0]
            d = [sd_p**2, sig[3]**2, SD_C**2, SD_B**2, 0, 0]
            if self.wave:
                s = WAVE["sigma"][i]
                d[4:] = (s / WAVE["omega0"])**2, s**2
            self.p[i] = np.diag(d)
        self.ang = np.array([[eta[3 + i], 0.0] for i in range(3)])
        self.pa = np.array([np.diag([sig[2]**2, 0.01**2]) for _ in range(3)])
        q_angle, q_bias = sig[4]**2 / GYRO_RATE, max(GYRO_WALK**2, 1e-12)
        self.phi_a, self.q_a = van_loan(np.array([[0, -1.0], [0, 0]]), np.diag([q_angle, q_bias]), H)
        self.rates = np.array(nu[3:], float)
        self.p_out = self.x[:, 0].copy()
        self.v_out = self.x[:, 1].copy()

    def a_matrix(self, i, beta):
        a = np.zeros((6, 6))
        a[0, 1] = 1
        a[1, 1], a[1, 2], a[1, 3] = -beta, beta, 1
        if self.wave:
            w0, z = WAVE["omega0"], WAVE["zeta"]
            a[4, 5] = 1
            a[5, 4], a[5, 5] = -w0**2, -2 * z * w0
        qc = np.diag([0, Q_V, Q_C, Q_B, 0, 4 * WAVE["zeta"] * WAVE["omega0"] * WAVE["sigma"][i]**2 if self.wave else 0])
        return a, qc

    def predict(self, f, health):
        att = self.ang[:, 0].copy()
        tau = odin.E @ (np.asarray(f) * np.asarray(health))
        acc = rotation(*att) @ tau[:3] / M
        for i in range(3):
            p, v, c, b = self.x[i, :4]
            g = G_DOWN if i == 2 else 0.0
            rate = lambda v: acc[i] + g + b - K_DRAG * abs(v - c) * (v - c)
            v1 = v + H * rate(v)
            a, qc = self.a_matrix(i, 2 * K_DRAG * abs(v - c))
            phi, q = van_loan(a, qc, H)
            xw = phi[4:, 4:] @ self.x[i, 4:]
            self.x[i, 0] = p + 0.5 * H * (v + v1)
            self.x[i, 1] = v + 0.5 * H * (rate(v) + rate(v1))
            self.x[i, 4:] = xw
            self.p[i] = phi @ self.p[i] @ phi.T + q
        w = self.rates - self.ang[:, 1]
        d_angle = H * (euler_rates(att[0], att[1]) @ w)
        for i in range(3):
            self.ang[i, 0] += d_angle[i]
            self.pa[i] = self.phi_a @ self.pa[i] @ self.phi_a.T + self.q_a
        self.p_out += 0.5 * H * self.v_out

    @staticmethod
    def batch(x, p, rows, ys, variances):
        hm = np.array(rows, float)
        s = hm @ p @ hm.T + np.diag(variances)
        k = p @ hm.T @ np.linalg.inv(s)
        return x + k @ (np.array(ys) - hm @ x), (np.eye(len(x)) - k @ hm) @ p

    def correct(self, eta, nu, fresh):
        if fresh[4]:
            self.rates = np.array(nu[3:], float)
        if fresh[2]:
            for i in range(3):
                self.ang[i], self.pa[i] = self.batch(self.ang[i], self.pa[i], [[1, 0]], [eta[3 + i]], [self.sig[2]**2])
        v_earth = rotation(*eta[3:]) @ np.asarray(nu[:3])
        wave = 1.0 if self.wave else 0.0
        for i in range(3):
            rows, ys, var = [], [], []
            if (fresh[0] and i < 2) or (fresh[1] and i == 2):
                rows.append([1, 0, 0, 0, wave, 0]); ys.append(eta[i]); var.append(self.sig[1 if i == 2 else 0]**2)
            if fresh[3]:
                rows.append([0, 1, 0, 0, 0, wave]); ys.append(v_earth[i]); var.append(self.sig[3]**2)
            if rows:
                self.x[i], self.p[i] = self.batch(self.x[i], self.p[i], rows, ys, var)
            if self.wave:
                # The trapezoid's second half, implicit in v_out: solved for p_out in closed form.
                self.p_out[i] = (self.p_out[i] + 0.5 * H * (self.x[i, 1] + K_O * self.x[i, 0])) / (1 + 0.5 * H * K_O)
                self.v_out[i] = self.x[i, 1] + K_O * (self.x[i, 0] - self.p_out[i])
            else:
                self.p_out[i], self.v_out[i] = self.x[i, 0], self.x[i, 1]

    def estimate(self):
        att = self.ang[:, 0]
        nu = np.concatenate([rotation(*att).T @ self.v_out, self.rates - self.ang[:, 1]])
        return np.concatenate([self.p_out, att, nu, self.x[:, 0], self.x[:, 1], self.x[:, 2], self.x[:, 4], self.x[:, 5],
                               self.ang[:, 1], np.sqrt(self.p[:, 0, 0])])


def stream(steps, seed):
    """A vehicle on a smooth path with a wave oscillation and noisy, multi-rate, held readings."""
    rng = np.random.default_rng(seed)
    t = np.arange(steps + 1) * H
    eta = np.stack([1.5 * np.cos(0.06 * t) + 0.05 * np.sin(1.5 * t), 1.5 * np.sin(0.06 * t) + 0.03 * np.cos(1.4 * t),
                    -1.2 + 0.04 * np.sin(1.6 * t), 0.02 * np.sin(0.5 * t), -0.01 * np.cos(0.4 * t), 0.1 * t], axis=1)
    nu = np.stack([0.09 * np.cos(0.3 * t), 0.05 * np.sin(0.7 * t), 0.06 * np.cos(1.6 * t),
                   0.01 * np.cos(0.5 * t), 0.004 * np.sin(0.4 * t), 0.1 + 0 * t], axis=1)
    truth = np.concatenate([eta, nu], axis=1)
    groups = [[0, 1], [2], [3, 4, 5], [6, 7, 8], [9, 10, 11]]
    held = truth[0].copy()
    rows = []
    last = np.full(5, -1)
    for k in range(steps + 1):
        fresh = np.zeros(5, bool)
        for g, entries in enumerate(groups):
            n = int(np.floor(t[k] * RATES[g] + 1e-9))
            if n != last[g]:
                last[g] = n
                fresh[g] = True
                held[entries] = truth[k, entries] + SIGMA[g] * rng.standard_normal(len(entries))
        f = 20 * np.sin(0.2 * t[k] + np.arange(8))
        health = np.ones(8)
        if t[k] > 15:
            health[[0, 4]] = 0.0
        rows.append(np.concatenate([held, fresh.astype(float), f, health]))
    return np.array(rows)


@pytest.mark.parametrize("kind", ["kf", "wave_filter"])
def test_the_observer_matches_an_independent_numpy_filter_step_by_step(debug_bins, kind):
    data = stream(3000, seed=4)
    args = [kind, H, *SIGMA, GYRO_RATE, GYRO_WALK]
    if kind == "wave_filter":
        args += [WAVE["omega0"], WAVE["zeta"], *WAVE["sigma"]]
    text = "\n".join(",".join(repr(float(x)) for x in row) for row in data) + "\n"
    r = subprocess.run([str(debug_bins.replay), *map(str, args)], input=text, capture_output=True, text=True, check=True)
    rust = np.array([[float(x) for x in line.split(",")] for line in r.stdout.splitlines()])
    assert rust.shape == (len(data), 33)
    ref = np.zeros_like(rust)
    obs = NumpyObserver(kind, data[0, :6], data[0, 6:12])
    ref[0] = obs.estimate()
    for k in range(1, len(data)):
        row = data[k]
        obs.predict(row[17:25], row[25:33])
        obs.correct(row[:6], row[6:12], row[12:17] != 0)
        ref[k] = obs.estimate()
    # Step by step over 30 s with the USBL at 1 Hz and a fault at 15 s: every column agrees to
    # the rounding of two different discretisations.
    err = np.abs(rust - ref)
    scale = 1e-9 * (1 + np.abs(ref))
    worst = np.unravel_index(np.argmax(err / scale), err.shape)
    assert np.all(err <= scale), f"step {worst[0]}, column {worst[1]}: rust {rust[worst]} numpy {ref[worst]}"


# The observer FMUs' outputs, in their description's order, and the same from the numpy filter.
NAV_OUTPUTS = [("eta_hat", 6), ("nu_hat", 6), ("current_hat", 3), ("wave_position", 3), ("wave_velocity", 3),
               ("sd_position", 3), ("sd_velocity", 3), ("sd_attitude", 3)]


def numpy_outputs(obs):
    e = obs.estimate()
    return np.concatenate([e[:12], obs.x[:, 2], obs.x[:, 4], obs.x[:, 5], np.sqrt(obs.p[:, 0, 0]),
                           np.sqrt(obs.p[:, 1, 1]), np.sqrt(obs.pa[:, 0, 0])])


class NavigationFmu:
    """OdinNavigation(3).fmu through fmpy, with its inputs and outputs by name."""

    def __init__(self, path, kind):
        md = read_model_description(str(path))
        self.fmi3 = md.fmiVersion.startswith("3")
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        cls = FMU3Slave if self.fmi3 else FMU2Slave
        self.fmu = cls(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="nav")
        if self.fmi3:
            self.fmu.instantiate()
        else:
            self.fmu.instantiate(loggingOn=False)
            self.fmu.setupExperiment(startTime=0.0)
        self.set_int("observer", [{"kf": 1, "wave_filter": 2}[kind]])
        self.set_real("sensor_sigma", SIGMA)
        self.set_real("gyro_rate", [GYRO_RATE])
        self.set_real("gyro_bias_walk", [GYRO_WALK])
        self.set_real("wave_omega0", [WAVE["omega0"]])
        self.set_real("wave_zeta", [WAVE["zeta"]])
        self.set_real("wave_sigma", WAVE["sigma"])
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()

    def refs(self, name, n):
        if self.fmi3:
            return [self.vr[name]]
        return [self.vr[name]] if n == 1 else [self.vr[f"{name}[{i + 1}]"] for i in range(n)]

    def set_real(self, name, values):
        values = [float(v) for v in values]
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(self.refs(name, len(values)), values)

    def set_int(self, name, values):
        values = [int(v) for v in values]
        (self.fmu.setInt32 if self.fmi3 else self.fmu.setInteger)(self.refs(name, len(values)), values)

    def inputs(self, row, counts):
        self.set_real("eta_measured", row[:6])
        self.set_real("nu_measured", row[6:12])
        self.set_real("F_th", row[17:25])
        self.set_real("thruster_health", row[25:33])
        self.set_int("sensor_count", counts)

    def outputs(self):
        if self.fmi3:
            return np.concatenate([self.fmu.getFloat64(self.refs(name, n), nValues=n) for name, n in NAV_OUTPUTS])
        return np.concatenate([self.fmu.getReal(self.refs(name, n)) for name, n in NAV_OUTPUTS])


@pytest.fixture(scope="module")
def navigation_fmus(fmu_dir):
    paths = {n: fmu_dir / f"{n}.fmu" for n in ("OdinNavigation", "OdinNavigation3")}
    missing = [str(p) for p in paths.values() if not p.exists()]
    if missing:
        pytest.fail(f"missing {missing}: run `cargo xtask fmu` first", pytrace=False)
    return paths


@pytest.mark.parametrize("name", ["OdinNavigation", "OdinNavigation3"])
def test_the_navigation_fmus_pass_fmpys_validation(navigation_fmus, name):
    assert validate_fmu(str(navigation_fmus[name])) == []


@pytest.mark.parametrize("name", ["OdinNavigation", "OdinNavigation3"])
@pytest.mark.parametrize("kind", ["kf", "wave_filter"])
def test_the_observer_fmu_matches_the_numpy_filter_step_by_step(navigation_fmus, name, kind):
    data = stream(3000, seed=4)
    # A reading is new where its group's count moved: the plant's sensor_count, from the flags.
    counts = np.cumsum(data[:, 12:17] != 0, axis=0).astype(int)
    nav = NavigationFmu(navigation_fmus[name], kind)
    nav.inputs(data[0], counts[0])
    nav.fmu.exitInitializationMode()
    obs = NumpyObserver(kind, data[0, :6], data[0, 6:12])
    fmu_out, ref = [nav.outputs()], [numpy_outputs(obs)]
    for k in range(1, len(data)):
        row = data[k]
        # Stepped after the plant: the readings at the step's end, the thrust applied over it.
        nav.inputs(row, counts[k])
        nav.fmu.doStep(currentCommunicationPoint=(k - 1) * H, communicationStepSize=H)
        fmu_out.append(nav.outputs())
        obs.predict(row[17:25], row[25:33])
        obs.correct(row[:6], row[6:12], row[12:17] != 0)
        ref.append(numpy_outputs(obs))
    nav.fmu.terminate()
    nav.fmu.freeInstance()
    fmu_out, ref = np.array(fmu_out), np.array(ref)
    # The wave states are 0 throughout without a wave model: a comparison that cannot fail there,
    # but it can everywhere else (the filter moves every other column).
    assert np.ptp(fmu_out[:, :12], axis=0).min() > 0
    err = np.abs(fmu_out - ref)
    scale = 1e-9 * (1 + np.abs(ref))
    worst = np.unravel_index(np.argmax(err / scale), err.shape)
    assert np.all(err <= scale), f"step {worst[0]}, column {worst[1]}: fmu {fmu_out[worst]} numpy {ref[worst]}"
