"""Faults an adversarial review found in the FMUs, through the real binaries with fmpy: nothing
hangs, nothing says OK when it is not, a refused call changes nothing.

- a serialized controller state with a NaN, inf or out-of-range input (one flipped bit is
  enough) is refused by fmi2/fmi3DeSerializeFMUState with the variable's name, and no
  bit-flipped state makes a later call hang (run in a subprocess with a deadline);
- an FMU-state pointer of the FMI 3.0 interface given to fmi2SetFMUstate (and the reverse) is
  refused, the instance unchanged;
- a SetReal / SetFloat64 / SetInteger call with one bad element changes nothing;
- a communication step longer than the FMU's longest is refused at once (controller 1e4 s,
  plant 1e5 sub-steps = 250 s) and leaves the instance usable;
- the plant's state is checked after every sub-step: a velocity beyond its physical bound or
  a non-finite one is fmi2Error naming the variable, never a frozen state with fmi2OK;
- near-zero health is a failed thruster for every allocator (one threshold);
- the "not finite" message names the real cause.
"""
import math
import struct
import subprocess
import sys
import textwrap
import time
import zlib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from fmi_logging import collecting_callbacks, collecting_log_message

H = 0.01


class C2:
    """An FMI 2.0 instance (controller or plant), variables by name, log collected."""

    def __init__(self, path, name="c2", unzipped=None):
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipped or extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(callbacks=collecting_callbacks(self.messages), loggingOn=False)
        self.t = 0.0

    def initialize(self, reals=None, integers=None):
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for k, v in (integers or {}).items():
            self.fmu.setInteger([self.vr[k]], [v])
        for k, v in (reals or {}).items():
            self.fmu.setReal([self.vr[k]], [v])
        self.fmu.exitInitializationMode()
        return self

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h=H):
        status = self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h
        return status

    def errors(self):
        return [m for s, _, m in self.messages if s >= 3]


class C3:
    """An FMI 3.0 controller instance."""

    def __init__(self, path, name="c3"):
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(logMessage=collecting_log_message(self.messages))
        self.t = 0.0

    def initialize(self):
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()
        return self

    def step(self, h=H):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def errors(self):
        return [m for s, _, m in self.messages if s >= 3]


@pytest.fixture(scope="module")
def controller3_fmu(fmu_dir):
    path = fmu_dir / "OdinRegionController3.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first", pytrace=False)
    return path


def model_offset(blob: bytes) -> int:
    """Where the model's own bytes start in a serialized fmi-shell state (docs/fmi.md)."""
    at = 8 + 4
    for _ in range(2):  # model identifier, GUID
        (n,) = struct.unpack_from("<I", blob, at)
        at += 4 + n
    at += 8 + 8 + 1 + 8 + 1  # time, start time, stop flag + stop time, state
    (n,) = struct.unpack_from("<Q", blob, at)
    at += 8
    assert len(blob) - at == n + 4  # the model's bytes, then the CRC32
    return at


def resealed(blob) -> bytes:
    """`blob` with its CRC32 made right again: the model's checks behind the checksum are tested."""
    return bytes(blob[:-4]) + struct.pack("<I", zlib.crc32(bytes(blob[:-4])))


def with_real(blob: bytes, vr: int, value: float) -> bytes:
    """The controller's state with reals[vr] replaced (its model bytes start with the reals)."""
    at = model_offset(blob) + 8 * vr
    return resealed(blob[:at] + struct.pack("<d", value) + blob[at + 8:])


# -- 1. restored states pass the checks of fmi2SetReal --------------------------------------

@pytest.mark.parametrize("name, value", [
    ("thruster_health[1]", math.nan), ("thruster_health[3]", math.inf), ("thruster_health[2]", 1.5),
    ("region_scale[4]", 0.0), ("eta[2]", -math.inf), ("nu[5]", math.nan)])
def test_fmi2_deserialize_refuses_a_state_that_set_real_would_refuse(controller_fmu, name, value):
    c = C2(controller_fmu).initialize(integers={"reference": 1})
    for _ in range(3):
        c.step()
    blob = bytes(c.fmu.serializeFMUstate(c.fmu.getFMUstate()))
    c.fmu.deSerializeFMUstate(blob)  # the untouched bytes are accepted
    with pytest.raises(FMICallException):
        c.fmu.deSerializeFMUstate(with_real(blob, c.vr[name], value))
    assert any(name in m and "serialized controller state refused" in m for m in c.errors()), c.errors()


def test_fmi3_deserialize_refuses_nan_health(controller3_fmu):
    c = C3(controller3_fmu).initialize()
    c.step()
    blob = bytes(c.fmu.serializeFMUState(c.fmu.getFMUState()))
    with pytest.raises(FMICallException):
        c.fmu.deserializeFMUState(with_real(blob, c.vr["thruster_health"], math.nan))
    assert any("thruster_health[1]" in m for m in c.errors()), c.errors()


BIT_FLIP_FUZZ = textwrap.dedent("""
    import random, struct, sys
    sys.path.insert(0, sys.argv[1])
    from fmpy.fmi1 import FMICallException
    from test_fmu_robustness import C2, resealed
    c = C2(sys.argv[2]).initialize(integers={"reference": 1, "allocator": int(sys.argv[3])})
    for _ in range(5):
        c.step()
    blob = bytes(c.fmu.serializeFMUstate(c.fmu.getFMUstate()))
    outputs = [v.valueReference for v in c.md.modelVariables if v.causality == "output" and v.type == "Real"]
    rng = random.Random(14)
    accepted = refused = 0
    for k in range(400):
        b = bytearray(blob)
        if k % 4 == 3:   # a whole random f64 somewhere in the model's reals
            at = rng.randrange(len(b) - 8)
            b[at:at + 8] = struct.pack("<d", rng.choice([float("nan"), float("inf"), -1e308, 5e-324, 2.0]))
        else:            # one flipped bit
            bit = rng.randrange(8 * len(b))
            b[bit // 8] ^= 1 << (bit % 8)
        try:
            # Resealed: the CRC32 would refuse every one; what is tested is the model behind it.
            state = c.fmu.deSerializeFMUstate(resealed(b))
        except FMICallException:
            refused += 1
            continue
        accepted += 1
        try:
            c.fmu.setFMUstate(state)
            c.fmu.getReal(outputs)
            c.fmu.doStep(currentCommunicationPoint=c.t, communicationStepSize=0.01)
        except FMICallException:
            pass
        c.fmu.freeFMUstate(state)
        c.fmu.reset()
        c.initialize(integers={"reference": 1})
        c.t = 0.0
    print(accepted, refused)
""")


@pytest.mark.parametrize("allocator", [0, 2])
def test_no_bit_flipped_state_hangs(controller_fmu, repo_root, allocator, tmp_path):
    """400 corrupted states (single bit flips and planted NaN/inf/huge numbers): each is refused
    or, once restored, answers every output and a step. The old code hung in the SVD."""
    script = tmp_path / "fuzz.py"
    script.write_text(BIT_FLIP_FUZZ)
    started = time.monotonic()
    out = subprocess.run([sys.executable, str(script), str(repo_root / "tests"), str(controller_fmu), str(allocator)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    accepted, refused = map(int, out.stdout.split())
    assert accepted + refused == 400 and refused > 0
    assert time.monotonic() - started < 120


# -- 2. FMI 2.0 and 3.0 in-memory states are told apart ----------------------------------

def test_fmu_state_of_the_other_fmi_version_is_refused(controller_fmu, controller3_fmu):
    c2 = C2(controller_fmu).initialize(integers={"reference": 1})
    c3 = C3(controller3_fmu).initialize()
    c2.step()
    c3.step()
    s2 = c2.fmu.getFMUstate()
    s3 = c3.fmu.getFMUState()
    c3.fmu.terminate()
    s3_terminated = c3.fmu.getFMUState()
    with pytest.raises(FMICallException):
        c2.fmu.setFMUstate(s3_terminated)
    with pytest.raises(FMICallException):
        c2.fmu.setFMUstate(s3)
    assert any("other FMI version" in m for m in c2.errors()), c2.errors()
    with pytest.raises(FMICallException):
        c3.fmu.setFMUState(s2)
    assert any("other FMI version" in m for m in c3.errors()), c3.errors()
    with pytest.raises(FMICallException):
        c2.fmu.freeFMUstate(s3)
    # c2 is unchanged and usable: still stepping from t = 0.01.
    c2.step()
    assert c2.get("F_th[1]")[0] == c2.get("F_th[1]")[0]
    c2.fmu.setFMUstate(s2)
    c2.fmu.freeFMUstate(s2)
    c3.fmu.freeFMUState(s3)
    c3.fmu.freeFMUState(s3_terminated)


# -- 3. a refused Set call changes nothing ------------------------------------------------

def test_refused_set_real_changes_nothing(controller_fmu):
    c = C2(controller_fmu).initialize(integers={"reference": 1})
    h1, h2 = c.vr["thruster_health[1]"], c.vr["thruster_health[2]"]
    before = c.get("F_th[1]", "F_th[2]")
    with pytest.raises(FMICallException):
        c.fmu.setReal([h1, h2], [0.0, 1.5])
    assert c.fmu.getReal([h1, h2]) == [1.0, 1.0]
    assert c.get("F_th[1]", "F_th[2]") == before
    assert any("thruster_health[2]" in m for m in c.errors())
    with pytest.raises(FMICallException):
        c.fmu.setReal([c.vr["region_scale[1]"], c.vr["region_scale[2]"]], [2.0, -1.0])
    assert c.fmu.getReal([c.vr["region_scale[1]"]]) == [1.0]


def test_refused_set_integer_changes_nothing(controller_fmu):
    c = C2(controller_fmu)
    c.fmu.setupExperiment(startTime=0.0)
    c.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        c.fmu.setInteger([c.vr["reference"], c.vr["allocator"]], [1, 9])
    assert c.fmu.getInteger([c.vr["reference"], c.vr["allocator"]]) == [0, 0]


def test_refused_set_float64_array_changes_nothing(controller3_fmu):
    c = C3(controller3_fmu).initialize()
    vr = c.vr["thruster_health"]
    with pytest.raises(FMICallException):
        c.fmu.setFloat64([vr], [0.0, 1, 1, 1, 1, 1, 1, 1.5])
    assert list(c.fmu.getFloat64([vr], 8)) == [1.0] * 8


# -- 5. a too-long step is refused at once and leaves the instance usable ------------------

def test_controller_refuses_a_step_over_1e4_s_and_stays_usable(controller_fmu):
    c = C2(controller_fmu).initialize(integers={"reference": 1})
    c.step()
    with pytest.raises(FMICallException):
        c.fmu.doStep(currentCommunicationPoint=c.t, communicationStepSize=2e4)
    assert any("2e+04" in m or "20000" in m for m in c.errors()), c.errors()
    c.step()  # not in the Error state: the instance goes on
    assert np.isfinite(c.get("F_th[1]")[0])


def test_plant_refuses_a_long_step_quickly_and_stays_usable(plant_fmu):
    p = C2(plant_fmu).initialize()
    started = time.monotonic()
    with pytest.raises(FMICallException):
        p.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e4)
    assert time.monotonic() - started < 1.0
    assert any("longest step" in m for m in p.errors()), p.errors()
    p.step()
    p.step(250.0)  # the longest step is allowed
    assert np.isfinite(p.get("eta[1]")[0])


# -- 4. the plant's state is checked after every sub-step ----------------------------------

@pytest.mark.parametrize("reals, bad", [({"nu_start[1]": 100.0}, "nu["), ({"current[1]": 200.0}, "")])
def test_plant_that_blows_up_says_so_instead_of_freezing(plant_fmu, reals, bad):
    p = C2(plant_fmu).initialize(reals=reals)
    with pytest.raises(FMICallException):
        for _ in range(20000):
            p.step()
            eta_nu = p.get(*[f"eta[{i}]" for i in range(1, 7)], *[f"nu[{i}]" for i in range(1, 7)])
            assert all(abs(x) < 1e7 for x in eta_nu), eta_nu  # never an absurd state with fmi2OK
    assert any("diverged" in m and bad in m and "physical bound" in m for m in p.errors()), p.errors()


def test_plant_at_its_bounds_is_not_refused_in_the_paper_scenario(plant_fmu):
    """A 60 s run with full thrust on two thrusters stays far inside the bounds."""
    p = C2(plant_fmu).initialize()
    p.fmu.setReal([p.vr["F_th[1]"], p.vr["F_th[2]"]], [100.0, -100.0])
    for _ in range(6000):
        p.step()
    assert np.isfinite(p.get("eta[1]")[0])


# -- 6. near-zero health: one threshold for every allocator --------------------------------

@pytest.mark.parametrize("allocator", [0, 1, 2, 3])
def test_near_zero_health_is_a_failed_thruster_for_every_allocator(controller_fmu, allocator):
    c = C2(controller_fmu).initialize(integers={"reference": 1, "allocator": allocator})
    c.fmu.setReal([c.vr[f"thruster_health[{i}]"] for i in range(1, 9)], [1.0] + [1e-12] * 7)
    f = c.get(*[f"F_th[{i}]" for i in range(1, 9)])
    assert f[1:] == [0.0] * 7, f
    assert abs(f[0]) < 1e4, f
    assert np.isfinite(c.get("allocation_wrench_error")[0])
    assert c.fmu.getInteger([c.vr["allocation_status"]]) == [2]
    ranks = [m for _, _, m in c.messages if "span only" in m]
    assert ranks and all("only 1 of 6" in m for m in ranks), c.messages


# -- 7. the real cause of a non-finite control law -------------------------------------------

def test_overflow_is_not_blamed_on_the_euler_jacobian(controller_fmu):
    c = C2(controller_fmu).initialize(integers={"reference": 1})
    c.fmu.setReal([c.vr["eta[1]"]], [1e308])
    with pytest.raises(FMICallException):
        c.get("F_th[1]")
    errors = c.errors()
    assert any("overflows" in m and "eta[1] = 1e308" in m for m in errors), errors
    assert not any("singular" in m and "is at" in m for m in errors), errors


# -- 8. numbers whose forces cannot be integrated: refused by name, or a step that fails -------
#
# Each case is refused where it is set (SetReal or ExitInitializationMode), naming the variable
# and its bound, or the step fails (fmi2Error) with the state left as it was; an accepted stiff
# rotor delivers its command, checked against the instantaneous thruster (thruster_model 0, no
# lag), which delivers it exactly.

def _refused_or_failed_cleanly(plant_fmu, integers, reals, names):
    """'set', 'init' or 'step': where the plant said no; asserts one message holds all of `names`."""
    p = C2(plant_fmu)
    p.fmu.setupExperiment(startTime=0.0)
    p.fmu.enterInitializationMode()
    for k, v in integers.items():
        p.fmu.setInteger([p.vr[k]], [v])
    try:
        for k, v in reals.items():
            p.fmu.setReal([p.vr[k]], [v])
    except FMICallException:
        assert any(all(n in m for n in names) for m in p.errors()), p.errors()
        return "set"
    try:
        p.fmu.exitInitializationMode()
    except FMICallException:
        assert any(all(n in m for n in names) for m in p.errors()), p.errors()
        return "init"
    before = p.get(*[f"eta[{i}]" for i in range(1, 7)], *[f"nu[{i}]" for i in range(1, 7)])
    with pytest.raises(FMICallException):
        p.step()
    assert p.get(*[f"eta[{i}]" for i in range(1, 7)], *[f"nu[{i}]" for i in range(1, 7)]) == before
    assert any(all(n in m for n in names) and "left as it was" in m for m in p.errors()), p.errors()
    return "step"


# (Rust writes 1e300 out in full: the messages are matched on the name and the bound.)
@pytest.mark.parametrize("integers, reals, names, where", [
    ({}, {"current[1]": 1e100}, ["current[1] = 1", "refused", "1000 m/s"], "set"),
    ({}, {"current[2]": 1e50}, ["current[2] = 1", "refused", "1000 m/s"], "set"),
    ({"current_model": 1}, {"current_mean[1]": 1e300, "current_max[1]": 1e301}, ["current_mean[1] = 1", "refused", "1000 m/s"], "set"),
    ({"current_model": 1}, {"current_sigma[1]": 1e300}, ["current_sigma[1] = 1", "refused", "1000 m/s"], "set"),
    ({"wave_model": 1}, {"wave_height": 1e300}, ["wave_height = 1e300 refused", "at most 100 m"], "set"),
    ({"wave_model": 1}, {"wave_period": 1e300}, ["wave_period = 1e300 refused", "[0.1, 100] s"], "set"),
    ({"wave_model": 1}, {"wave_period": 5e-324}, ["wave_period = 5e-324 refused", "[0.1, 100] s"], "set"),
    # Yoerger's rotor at full thrust cannot be integrated with k_forward 5e-324: refused at once.
    ({"thruster_model": 1}, {"thruster_k_forward": 5e-324}, ["thruster alpha, k_forward", "+-f_max"], "init"),
    # nu_start is only checked finite: u = 1e200 makes the drag overflow in the first sub-step.
    ({}, {"nu_start[1]": 1e200}, ["the step failed at t = 0", "hydrodynamic force or torque is not finite"], "step"),
])
def test_numbers_whose_forces_overflow_are_refused_by_name_or_fail_the_step(plant_fmu, integers, reals, names, where):
    assert _refused_or_failed_cleanly(plant_fmu, integers, reals, names) == where


def test_a_step_that_fails_midway_leaves_the_state_as_it_was(plant_fmu):
    """1000 m/s of current is accepted (the bound) and blows the integration up within 10 s: the
    10 s step fails and eta, nu are those before it, not those of the sub-step that diverged."""
    p = C2(plant_fmu).initialize()
    p.step(1.0)
    names = [f"eta[{i}]" for i in range(1, 7)] + [f"nu[{i}]" for i in range(1, 7)]
    before = p.get(*names)
    p.fmu.setReal([p.vr["current[1]"]], [1000.0])
    with pytest.raises(FMICallException):
        p.step(10.0)
    assert p.get(*names) == before
    assert any("diverged" in m and "left as it was" in m for m in p.errors()), p.errors()


@pytest.mark.parametrize("integers, reals", [
    ({"thruster_model": 1}, {"thruster_alpha": 1e5}),
    ({"thruster_model": 1}, {"thruster_k_forward": 1e-20, "thruster_k_reverse": 1e-20}),
    ({"thruster_model": 2}, {"thruster_inertia": 1e-12}),
    ({"thruster_model": 2}, {"thruster_inertia": 1e-8}),
    ({"thruster_model": 2}, {"thruster_k_v1": 1e300}),
    ({"thruster_model": 2}, {"thruster_k_v2": 1e300}),
])
def test_stiff_rotors_push_like_the_instantaneous_thruster_in_bounded_time(plant_fmu, integers, reals):
    """Before, these gave no thrust (Bessa J 1e-12, K_v 1e300), a wrong one (J 1e-8), froze
    (alpha 1e5) or NaN (k_forward 1e-20) under fmi2OK, and a 1 s step took seconds."""
    command = [20.0, 20.0, -20.0, -20.0, 20.0, 20.0, 20.0, 20.0]
    runs = []
    for ints, rs in [(integers, reals), ({}, {})]:
        p = C2(plant_fmu).initialize(integers=ints, reals=rs)
        p.fmu.setReal([p.vr[f"F_th[{i}]"] for i in range(1, 9)], command)
        started = time.monotonic()
        p.step(1.0)  # fmpy raises on anything but fmi2OK / fmi2Warning
        took = time.monotonic() - started
        assert not p.errors(), p.errors()
        assert took < 0.5, (reals, took)
        runs.append(np.array(p.get(*[f"eta[{i}]" for i in range(1, 7)])))
    stiff, instantaneous = runs
    moved = np.abs(instantaneous[:3] - np.array([1.5, 0.0, -1.2])).max()
    assert moved > 0.05, moved
    # The rotor's first 2.5 ms sub-step pushes (0 + 5 F) / 6 (Simpson's mean from rest): an
    # impulse of F h / 6 less, 1e-4 of what 1 s gives, and nothing else differs.
    assert np.abs(stiff - instantaneous).max() < 1e-3 * moved, (stiff - instantaneous, moved)
