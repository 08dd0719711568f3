"""The plant FMU's sensor options and accelerometers through fmpy, on both faces (OdinPlant.fmu,
FMI 2.0, and OdinPlant3.fmu, FMI 3.0), each against a computation made here from the FMU's own
true outputs: the USBL latency delays the measured x by the latency on a moving vehicle, outliers
widen the x residual as their probability says, and the accelerometers read gravity turned into
the body frame at rest and the true specific force plus their sigma's noise when noisy.
"""
import math

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

DT = 0.01
G = 9.81


class Plant:
    """OdinPlant(3).fmu through fmpy: parameters by name, stepped at DT from t = 0."""

    def __init__(self, path, reals=None, integers=None):
        md = read_model_description(str(path))
        self.fmi3 = md.fmiVersion.startswith("3")
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        cls = FMU3Slave if self.fmi3 else FMU2Slave
        self.fmu = cls(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="plant")
        if self.fmi3:
            self.fmu.instantiate()
        else:
            self.fmu.instantiate(loggingOn=False)
            self.fmu.setupExperiment(startTime=0.0)
        for name, value in (integers or {}).items():
            (self.fmu.setInt32 if self.fmi3 else self.fmu.setInteger)(self.refs(name, 1), [int(value)])
        for name, values in (reals or {}).items():
            values = [float(v) for v in np.atleast_1d(values)]
            (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(self.refs(name, len(values)), values)
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.initial = {"accelerometer": self.real("accelerometer", 3)}
        self.fmu.exitInitializationMode()
        self.t = 0.0
        self.k = 0

    def refs(self, name, n):
        """An FMI 3.0 array is one variable; FMI 2.0 has one per element, `name[i]`."""
        if self.fmi3 or name in self.vr:
            return [self.vr[name]]
        return [self.vr[f"{name}[{i + 1}]"] for i in range(n)]

    def real(self, name, n):
        if self.fmi3:
            return np.array(self.fmu.getFloat64(self.refs(name, n), nValues=n))
        return np.array(self.fmu.getReal(self.refs(name, n)))

    def integer(self, name, n=1):
        if self.fmi3:
            return np.array(self.fmu.getInt32(self.refs(name, n), nValues=n))
        return np.array(self.fmu.getInteger(self.refs(name, n)))

    def step(self):
        self.fmu.doStep(currentCommunicationPoint=self.k * DT, communicationStepSize=DT)
        self.k += 1
        self.t = self.k * DT

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.fixture(scope="module", params=["OdinPlant", "OdinPlant3"])
def plant_path(request, fmu_dir):
    path = fmu_dir / f"{request.param}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first", pytrace=False)
    return path


# A surge of 0.5 m/s at the start and 4 N on the horizontal thrusters: x changes by centimetres
# a second, far more than the 1e-9 m the checks allow.
MOVING = {"nu_start": [0.5, 0.0, 0.0, 0.0, 0.0, 0.0], "F_th": [4.0, 4.0, -4.0, -4.0, 0.0, 0.0, 0.0, 0.0]}
# Noise-free position fixes at 1 Hz, so that the measured x is a true x.
EXACT_USBL = {"sensor_sigma": [0.0, 0.01, 0.005, 0.026, 0.0012], "sensor_rate": [1.0, 10.0, 100.0, 20.0, 200.0]}


def x_history(path, latency):
    """The true x after every step and the measured x, over 10 s."""
    p = Plant(path, reals={**MOVING, **EXACT_USBL, "usbl_latency": latency}, integers={"sensors_model": 1, "sensors_seed": 3})
    true, measured = [p.real("eta", 6)[0]], [p.real("eta_measured", 6)[0]]
    while p.k < 1000:
        p.step()
        true.append(p.real("eta", 6)[0])
        measured.append(p.real("eta_measured", 6)[0])
    p.close()
    return np.array(true), np.array(measured)


def test_the_usbl_latency_delays_the_measured_x_by_the_latency(plant_path):
    true, plain = x_history(plant_path, 0.0)
    _, late = x_history(plant_path, 0.4)
    assert abs(true[-1] - true[0]) > 0.2, "the vehicle moves"
    for k in range(1, 1001):
        t = k * DT
        # Without latency the fix of second n = floor(t) is held from t = n on; with 0.4 s, from
        # n + 0.4 on, so at t the latest fix is that of floor(t - 0.4) (the first, t = 0, from
        # the start). Fix n measures x at t = n, a step end here: true[100 n].
        n_plain = math.floor(t + 1e-9)
        n_late = max(0, math.floor(t - 0.4 + 1e-9))
        assert abs(plain[k] - true[100 * n_plain]) < 1e-9, t
        assert abs(late[k] - true[100 * n_late]) < 1e-9, t


def x_residuals_at_fixes(path, probability):
    """x_measured - x at each new position fix (10 Hz, the USBL's default sigma 0.1 m), 60 s."""
    p = Plant(path, reals={**MOVING, "sensor_rate": [10.0, 10.0, 100.0, 20.0, 200.0], "usbl_outlier_probability": probability, "usbl_outlier_sigma": 5.0},
              integers={"sensors_model": 1, "sensors_seed": 8})
    out, count = [], p.integer("sensor_count", 5)[0]
    while p.k < 6000:
        p.step()
        c = p.integer("sensor_count", 5)[0]
        if c != count:
            # A fix every 0.1 s, at a step end: it measures the state now.
            out.append(p.real("eta_measured", 6)[0] - p.real("eta", 6)[0])
            count = c
    p.close()
    return np.array(out)


def test_outliers_widen_the_x_residual_as_their_probability_says(plant_path):
    clean = x_residuals_at_fixes(plant_path, 0.0)
    wild = x_residuals_at_fixes(plant_path, 0.5)
    assert len(clean) == len(wild) == 600
    # No outliers: the USBL's sigma (0.1 m), nothing beyond 1 m (10 sigma).
    assert abs(np.std(clean) / 0.1 - 1) < 0.12 and np.max(np.abs(clean)) < 1.0
    # Half the fixes carry an extra N(0, 5^2): beyond 1 m with probability
    # 0.5 P(|N(0, 5^2 + 0.1^2)| > 1) = 0.5 * 0.8415 (binomial sd over 600 fixes: 0.02), and a
    # variance of 0.1^2 + 0.5 * 25.
    far = np.mean(np.abs(wild) > 1.0)
    assert abs(far - 0.5 * 0.8415) < 0.07, far
    assert abs(np.var(wild) / (0.01 + 0.5 * 25.0) - 1) < 0.25, np.var(wild)


def test_the_accelerometers_read_gravity_turned_into_the_body_frame_at_rest(plant_path):
    phi, theta = 0.3, -0.2
    p = Plant(plant_path, reals={"eta_start": [1.5, 0.0, -1.2, phi, theta, 0.8]})
    want = G * np.array([math.sin(theta), -math.cos(theta) * math.sin(phi), -math.cos(theta) * math.cos(phi)])
    np.testing.assert_allclose(p.initial["accelerometer"], want, atol=1e-12)
    np.testing.assert_allclose(p.real("accelerometer", 3), want, atol=1e-12)
    assert p.integer("accelerometer_count")[0] == 1
    p.step()
    assert p.integer("accelerometer_count")[0] == 5, "ideal: 1 + the four sub-steps of 2.5 ms"
    p.close()


def accelerometer_history(path, sensors_model):
    p = Plant(path, reals={**MOVING, "accelerometer_sigma": 0.02, "accelerometer_bias_walk": 0.0, "accelerometer_rate": 200.0},
              integers={"sensors_model": sensors_model, "sensors_seed": 5})
    rows = []
    while p.k < 3000:
        p.step()
        rows.append(p.real("accelerometer", 3))
    count = p.integer("accelerometer_count")[0]
    p.close()
    return np.array(rows), count


def test_noisy_accelerometers_read_the_true_specific_force_plus_their_sigma(plant_path):
    ideal, _ = accelerometer_history(plant_path, 0)
    noisy, count = accelerometer_history(plant_path, 1)
    # 200 Hz for 30 s: 6001 readings, the latest at each step end, from the same sub-step's
    # specific force as the ideal output there.
    assert count == 6001
    r = noisy - ideal
    assert np.all(np.abs(r.mean(axis=0)) < 4 * 0.02 / math.sqrt(len(r))), r.mean(axis=0)
    np.testing.assert_allclose(r.std(axis=0), 0.02, rtol=0.05)
    # The vehicle accelerates: the ideal reading is not the resting one.
    assert np.max(np.abs(ideal[:, 0])) > 0.02


def test_the_new_variables_are_declared_and_a_bad_option_is_refused(plant_path):
    md = read_model_description(str(plant_path))
    v = {x.name: x for x in md.modelVariables}
    first = "accelerometer" if md.fmiVersion.startswith("3") else "accelerometer[1]"
    assert v[first].causality == "output" and v["accelerometer_count"].causality == "output"
    assert v["usbl_latency"].causality == "parameter" and v["usbl_latency"].unit == "s"
    # 1.5 s is past the 1 Hz fix's period: the FMU refuses the value when it is set.
    with pytest.raises(Exception):
        Plant(plant_path, reals={"usbl_latency": 1.5}, integers={"sensors_model": 1})
