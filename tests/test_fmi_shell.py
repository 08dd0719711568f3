"""fmi-shell end to end on the Dahlquist FMU (x' = -k x + u, y = x + u) through fmpy.

The expected values are the closed form x(t) = u/k + (x(t0) - u/k) exp(-k (t - t0)) with u
held, computed here with numpy; the FMU integrates the same equation with n_substeps exact
sub-steps, so agreement is to rounding (1e-12).
"""
import math
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2LastSuccessfulTime, fmi2Terminated
from fmpy.validation import validate_fmu

from fmi_logging import collecting_callbacks

TOL = 1e-12


def closed_form(x_start, k, u, dt):
    return u / k + (x_start - u / k) * np.exp(-k * dt)


@pytest.fixture(scope="module")
def md(dahlquist_fmu):
    return read_model_description(str(dahlquist_fmu))


@pytest.fixture(scope="module")
def vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


@pytest.fixture(scope="module")
def unzipped(dahlquist_fmu):
    d = extract(str(dahlquist_fmu))
    yield d
    shutil.rmtree(d, ignore_errors=True)


class Slave:
    """An FMU2Slave whose log messages are collected (fmpy's proxy formats the varargs)."""

    def __init__(self, md, unzipped, name, guid=None, logging_on=False, instantiate=True):
        self.messages = []
        self.callbacks = collecting_callbacks(self.messages)
        self.fmu = FMU2Slave(guid=guid or md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        if instantiate:
            self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)

    def initialize(self, t0=0.0):
        self.fmu.setupExperiment(startTime=t0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def last(self):
        return self.messages[-1][2] if self.messages else ""


@pytest.fixture
def slave(md, unzipped):
    s = Slave(md, unzipped, "a")
    yield s
    s.fmu.freeInstance()


def test_validate_fmu_reports_no_problems(dahlquist_fmu):
    assert validate_fmu(str(dahlquist_fmu)) == []


def test_model_description_declares_the_shell_capabilities(md):
    cs = md.coSimulation
    assert cs.modelIdentifier == "Dahlquist"
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert cs.canHandleVariableCommunicationStepSize and not cs.providesDirectionalDerivative
    outputs = {md.modelVariables.index(u.variable) + 1: u for u in md.outputs}
    names = {i: u.variable.name for i, u in outputs.items()}
    deps = {names[i]: [d.name for d in u.dependencies] for i, u in outputs.items()}
    assert deps == {"x": [], "y": ["u"], "positive": []}


@pytest.mark.parametrize("k,x0,u,step,n", [(1.0, 1.0, 0.0, 0.1, 10), (2.0, 1.5, 0.5, 0.37, 1), (0.3, -2.0, 1.0, 0.05, 100)])
def test_simulate_fmu_equals_closed_form(dahlquist_fmu, k, x0, u, step, n):
    r = simulate_fmu(str(dahlquist_fmu), stop_time=3.0, output_interval=step,
                     start_values={"k": k, "x0": x0, "u": u, "n_substeps": n})
    t = r["time"]
    assert t[0] == 0.0 and math.isclose(t[-1], 3.0)
    x = closed_form(x0, k, u, t)
    np.testing.assert_allclose(r["x"], x, rtol=0, atol=TOL)
    np.testing.assert_allclose(r["y"], x + u, rtol=0, atol=TOL)
    assert (r["positive"] == (x > 0)).all()


def test_simulate_fmu_with_a_step_input(dahlquist_fmu):
    """u = 0 before 0.55 s, 1 after: fmpy adds a communication point at the step."""
    signal = np.array([(0.0, 0.0), (0.55, 0.0), (0.55, 1.0), (2.0, 1.0)], dtype=[("time", float), ("u", float)])
    r = simulate_fmu(str(dahlquist_fmu), stop_time=2.0, output_interval=0.1, input=signal, start_values={"k": 1.5})
    t = r["time"]
    assert np.isclose(t, 0.55).any(), t
    x_switch = closed_form(1.0, 1.5, 0.0, 0.55)
    after = t > 0.55 + 1e-9
    x = np.where(after, closed_form(x_switch, 1.5, 1.0, t - 0.55), closed_form(1.0, 1.5, 0.0, t))
    np.testing.assert_allclose(r["x"], x, rtol=0, atol=TOL)


def test_nan_is_refused_and_not_applied(slave, vr):
    slave.initialize()
    slave.fmu.setReal([vr["u"]], [0.25])
    with pytest.raises(FMICallException) as e:
        slave.fmu.setReal([vr["u"]], [float("nan")])
    assert e.value.status == 3
    assert "not finite" in slave.last() and "u" in slave.last()
    assert slave.fmu.getReal([vr["u"]]) == [0.25]


def test_unknown_value_reference(slave, vr):
    slave.initialize()
    with pytest.raises(FMICallException):
        slave.fmu.getReal([vr["x"], 99])
    assert "99" in slave.last()
    with pytest.raises(FMICallException):
        slave.fmu.getInteger([vr["x"]])  # a Real asked for as Integer
    assert "Real" in slave.last()


def test_do_step_before_exit_initialization(slave):
    slave.fmu.setupExperiment(startTime=0.0)
    slave.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert "fmi2DoStep" in slave.last() and "initializationMode" in slave.last()
    slave.fmu.exitInitializationMode()
    slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)


def test_fixed_parameter_after_initialization(slave, vr):
    slave.initialize()
    with pytest.raises(FMICallException):
        slave.fmu.setReal([vr["k"]], [5.0])
    assert "fixed" in slave.last()
    assert slave.fmu.getReal([vr["k"]]) == [1.0]
    with pytest.raises(FMICallException):
        slave.fmu.setReal([vr["x"]], [5.0])  # an output


def test_guid_mismatch_fails_to_instantiate_and_says_why(md, unzipped):
    s = Slave(md, unzipped, "wrong", guid="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.fmu.instantiate(callbacks=s.callbacks)
    assert "GUID mismatch" in s.last() and md.guid in s.last(), s.messages
    assert s.messages[-1][0] == 3  # fmi2Error, visible although loggingOn is false


def test_instance_stays_usable_after_argument_errors(slave, vr):
    slave.initialize()
    for bad in (lambda: slave.fmu.setReal([vr["u"]], [float("inf")]),
                lambda: slave.fmu.getReal([1234]),
                lambda: slave.fmu.setReal([vr["x0"]], [2.0]),
                lambda: slave.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.1),
                lambda: slave.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.1)):
        with pytest.raises(FMICallException):
            bad()
    slave.fmu.setReal([vr["u"]], [2.0])
    t = 0.0
    for _ in range(7):
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.2)
        t += 0.2
    assert abs(slave.fmu.getReal([vr["x"]])[0] - closed_form(1.0, 1.0, 2.0, t)) < TOL
    assert math.isclose(slave.fmu.getRealStatus(fmi2LastSuccessfulTime), t, rel_tol=1e-12)
    assert not slave.fmu.getBooleanStatus(fmi2Terminated)


def test_two_instances_are_independent(md, unzipped, vr):
    a, b = Slave(md, unzipped, "a"), Slave(md, unzipped, "b")
    try:
        a.fmu.setReal([vr["k"]], [0.5])
        b.fmu.setReal([vr["k"], vr["x0"]], [3.0, -1.0])
        a.initialize()
        b.initialize(t0=10.0)
        for i in range(10):
            a.fmu.doStep(currentCommunicationPoint=0.1 * i, communicationStepSize=0.1)
        b.fmu.doStep(currentCommunicationPoint=10.0, communicationStepSize=0.4)
        assert abs(a.fmu.getReal([vr["x"]])[0] - closed_form(1.0, 0.5, 0.0, 1.0)) < TOL
        assert abs(b.fmu.getReal([vr["x"]])[0] - closed_form(-1.0, 3.0, 0.0, 0.4)) < TOL
        with pytest.raises(FMICallException):
            b.fmu.setReal([vr["u"]], [float("nan")])
        assert b.messages and not a.messages, (a.messages, b.messages)
    finally:
        a.fmu.freeInstance()
        b.fmu.freeInstance()


def test_fmu_state_serialization_round_trip(md, unzipped, vr):
    a, b = Slave(md, unzipped, "a"), Slave(md, unzipped, "b")
    try:
        a.initialize()
        a.fmu.setReal([vr["u"]], [1.0])
        a.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
        state = a.fmu.getFMUstate()
        saved = a.fmu.getReal([vr["x"], vr["u"]])
        data = a.fmu.serializeFMUstate(state)
        a.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
        a.fmu.setFMUstate(state)
        assert a.fmu.getReal([vr["x"], vr["u"]]) == saved
        a.fmu.freeFMUstate(state)
        b.initialize()
        b.fmu.setFMUstate(b.fmu.deSerializeFMUstate(data))
        assert b.fmu.getReal([vr["x"], vr["u"]]) == saved
        b.fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
        assert abs(b.fmu.getReal([vr["x"]])[0] - closed_form(saved[0], 1.0, 1.0, 0.5)) < TOL
        with pytest.raises(FMICallException):
            b.fmu.deSerializeFMUstate(data[:-1])
        assert "truncated" in b.last() or "bytes" in b.last()
    finally:
        a.fmu.freeInstance()
        b.fmu.freeInstance()


def test_percent_in_a_message_is_harmless(slave):
    """The shell logs through a "%s" format, so the message text is not a format string."""
    with pytest.raises(FMICallException):
        slave.fmu.setDebugLogging(True, ["log%s%n%s"])
    assert "log%s%n%s" in slave.last()
