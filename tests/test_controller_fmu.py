"""The controller FMU through fmpy, against the independent numpy law of odin_numpy.py."""
import math
import pathlib

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

import odin_numpy as ref

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "OdinRegionController.fmu"


@pytest.fixture(scope="module")
def fmu_path():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask fmu` first"
    return str(FMU)


def names(prefix, n):
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


OUTPUTS = names("F_th", 8) + names("tau", 6) + names("tau_alloc", 6) + ["region_f", "inside_region"] + names("theta_hat", 8) + ["allocation_status"]
INPUTS = names("eta", 6) + names("nu", 6)


def motion(t):
    """A smooth motion near the scenario path, leaving and re-entering the region."""
    pos, _, _ = ref.scenario_path(t)
    eta = pos + np.array([0.3 * np.sin(0.9 * t), 0.2 * np.cos(0.7 * t), 0.1 * np.sin(1.3 * t), 0.02 * np.sin(t), -0.03 * np.cos(0.5 * t), 0.05 * np.sin(0.4 * t)])
    nu = np.array([0.2 * np.cos(0.9 * t), -0.1 * np.sin(0.7 * t), 0.05, 0.01 * np.cos(t), 0.02, -0.01 * np.sin(t)])
    return eta, nu


class Slave:
    """A thin wrapper over fmpy's FMU2Slave addressing variables by name."""

    def __init__(self, path, start=None, name="controller", guid=None):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.unzipped = extract(path)
        self.fmu = FMU2Slave(guid=guid or md.guid, unzipDirectory=self.unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=False)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (start or {}).items():
            self.set(k, v)
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        if isinstance(value, bool):
            self.fmu.setBoolean([self.vr[name]], [value])
        elif isinstance(value, int):
            self.fmu.setInteger([self.vr[name]], [value])
        else:
            self.fmu.setReal([self.vr[name]], [float(value)])

    def set_reals(self, prefix, values):
        self.fmu.setReal([self.vr[f"{prefix}[{i + 1}]"] for i in range(len(values))], [float(v) for v in values])

    def reals(self, prefix, n):
        return np.array(self.fmu.getReal([self.vr[f"{prefix}[{i}]"] for i in range(1, n + 1)]))

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def path_reference(t):
    pos, vel, acc = ref.scenario_path(t)
    return (pos, vel, acc, np.ones(6), np.zeros(6), np.zeros(6))


def test_validate_fmu_finds_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_simulation_with_input_table_matches_numpy_law(fmu_path):
    t = np.arange(0.0, 20.0 + 1e-9, 0.01)
    rows = [(ti, *np.concatenate(motion(ti))) for ti in t]
    signals = np.array(rows, dtype=[("time", float)] + [(n, float) for n in INPUTS])
    res = simulate_fmu(fmu_path, stop_time=20.0, output_interval=0.01, input=signals,
                       start_values={"reference": 1}, output=OUTPUTS + INPUTS)
    checked = 0
    outside = 0
    for row in res[::7]:
        eta = np.array([row[n] for n in names("eta", 6)])
        nu = np.array([row[n] for n in names("nu", 6)])
        theta_hat = np.array([row[n] for n in names("theta_hat", 8)])
        out = ref.law(eta, nu, path_reference(row["time"]), theta_hat, **ref.DEFAULTS)
        forces, tau_alloc = ref.allocate(out["tau"], np.ones(8))
        f_fmu = np.array([row[n] for n in names("F_th", 8)])
        tau_fmu = np.array([row[n] for n in names("tau", 6)])
        scale = max(np.linalg.norm(forces), 1e-3)
        assert np.linalg.norm(f_fmu - forces) <= 1e-9 * scale, (row["time"], f_fmu, forces)
        assert np.linalg.norm(tau_fmu - out["tau"]) <= 1e-9 * max(np.linalg.norm(out["tau"]), 1e-3)
        assert np.allclose([row[n] for n in names("tau_alloc", 6)], tau_alloc, rtol=1e-9, atol=1e-9 * scale)
        assert math.isclose(row["region_f"], out["f"], rel_tol=1e-12, abs_tol=1e-12)
        assert bool(row["inside_region"]) == (out["f"] <= 0)
        outside += out["f"] > 0
        checked += 1
    assert checked > 200 and 10 < outside < checked, "the motion must exercise both sides of the region"


def test_theta_hat_integration_matches_numpy(fmu_path):
    """Low-level loop: numpy integrates θ̂ over held inputs with its own RK4 (Simpson) rule."""
    s = Slave(fmu_path, {"reference": 1})
    theta_hat = ref.THETA_HAT_0.copy()
    h = 0.05
    for k in range(200):
        t = k * h
        eta, nu = motion(t)
        s.set_reals("eta", eta)
        s.set_reals("nu", nu)
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        # numpy: 5 sub-steps of 0.01 with the inputs held and the path moving.
        n = 5
        dt = h / n
        for j in range(n):
            t0 = t + j * dt
            k1, k2, k4 = (ref.law(eta, nu, path_reference(tt), theta_hat, **ref.DEFAULTS)["theta_hat_dot"] for tt in (t0, t0 + dt / 2, t0 + dt))
            theta_hat = theta_hat + dt / 6 * (k1 + 4 * k2 + k4)
    got = s.reals("theta_hat", 8)
    s.close()
    assert np.allclose(got, theta_hat, rtol=1e-9, atol=0), (got, theta_hat)
    assert np.linalg.norm(theta_hat - ref.THETA_HAT_0) > 1e-3 * np.linalg.norm(ref.THETA_HAT_0), "θ̂ must have moved"


@pytest.mark.parametrize("big_step", [1.0, 0.5])
def test_step_size_independence(fmu_path, big_step):
    eta, nu = motion(3.0)
    results = []
    for step in (0.01, big_step):
        s = Slave(fmu_path, {"reference": 1})
        s.set_reals("eta", eta)
        s.set_reals("nu", nu)
        t = 0.0
        while t < 10.0 - 1e-9:
            s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            t = round(t + step, 12)
        results.append(np.concatenate([s.reals("theta_hat", 8), s.reals("F_th", 8)]))
        s.close()
    small, big = results
    assert np.all(np.abs(big - small) <= 1e-6 * np.maximum(np.abs(small), 1e-6)), (small, big)


def test_failed_thrusters_get_exactly_zero(fmu_path):
    s = Slave(fmu_path, {"reference": 1})
    eta, nu = motion(5.0)
    s.set_reals("eta", eta)
    s.set_reals("nu", nu)
    healthy = s.reals("F_th", 8)
    s.set("thruster_health[1]", 0.0)
    s.set("thruster_health[5]", 0.0)
    faulty = s.reals("F_th", 8)
    tau = s.reals("tau", 6)
    tau_alloc = s.reals("tau_alloc", 6)
    assert faulty[0] == 0.0 and faulty[4] == 0.0
    assert healthy[0] != 0.0 and healthy[4] != 0.0
    assert np.allclose(tau_alloc, tau, rtol=1e-9, atol=1e-9), "one fault per group keeps rank 6"
    forces, _ = ref.allocate(tau, [0, 1, 1, 1, 0, 1, 1, 1])
    assert np.allclose(faulty, forces, rtol=1e-9, atol=1e-9 * np.linalg.norm(forces))
    assert s.fmu.getInteger([s.vr["allocation_status"]])[0] == 0
    s.close()


def test_partial_health_scales_the_column(fmu_path):
    s = Slave(fmu_path, {"reference": 1})
    eta, nu = motion(2.0)
    s.set_reals("eta", eta)
    s.set_reals("nu", nu)
    health = [1, 0.5, 1, 0.8, 1, 1, 0.3, 1]
    s.set_reals("thruster_health", health)
    tau = s.reals("tau", 6)
    forces, tau_alloc = ref.allocate(tau, health)
    assert np.allclose(s.reals("F_th", 8), forces, rtol=1e-9, atol=1e-9 * np.linalg.norm(forces))
    assert np.allclose(s.reals("tau_alloc", 6), tau, rtol=1e-9, atol=1e-9)
    s.close()


def test_rank_loss_and_no_thruster_are_reported(fmu_path):
    messages = []
    s = Slave(fmu_path, {"reference": 1})
    eta, nu = motion(1.0)
    s.set_reals("eta", eta)
    s.set_reals("nu", nu)
    s.set_reals("thruster_health", [0, 0, 1, 1, 1, 1, 1, 1])
    forces = s.reals("F_th", 8)
    assert s.fmu.getInteger([s.vr["allocation_status"]])[0] == 2
    assert forces[0] == 0.0 and forces[1] == 0.0
    tau = s.reals("tau", 6)
    expected, _ = ref.allocate(tau, [0, 0, 1, 1, 1, 1, 1, 1])
    assert np.allclose(forces, expected, rtol=1e-8, atol=1e-9 * np.linalg.norm(expected))
    s.set_reals("thruster_health", [0] * 8)
    assert s.fmu.getInteger([s.vr["allocation_status"]])[0] == 3
    assert np.all(s.reals("F_th", 8) == 0.0)
    s.close()


def test_bad_controller_inputs_are_refused_and_change_nothing(fmu_path):
    s = Slave(fmu_path, {"reference": 1})
    eta, nu = motion(1.0)
    s.set_reals("eta", eta)
    s.set_reals("nu", nu)
    before = s.reals("F_th", 8)
    for name, value in [("region_scale[2]", 0.0), ("region_scale[1]", -1.0), ("thruster_health[3]", 1.5),
                        ("thruster_health[3]", -0.1), ("eta[1]", float("nan")), ("nu[4]", float("inf"))]:
        with pytest.raises(FMICallException):
            s.set(name, value)
    with pytest.raises(FMICallException):
        s.set("kappa_r", 0.5)  # a fixed parameter after initialization
    assert np.array_equal(s.reals("F_th", 8), before)
    s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)  # still usable
    s.close()


@pytest.mark.parametrize("name,value", [("k_p", -1.0), ("K_v[3]", 0.0), ("L_d[2]", -5.0), ("kappa_r", -0.1), ("reference", 2)])
def test_bad_parameters_are_refused(fmu_path, name, value):
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu_path), modelIdentifier="OdinRegionController", instanceName="bad")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        if isinstance(value, int):
            fmu.setInteger([vr[name]], [value])
        else:
            fmu.setReal([vr[name]], [value])
            fmu.exitInitializationMode()
    fmu.freeInstance()
