"""The loop through the navigation observer (plant -> OdinNavigation -> controller) stepped from
Python with fmpy, in either of two orders of calls, as a second implementation to hold libcosim and
odin-sim to:

- "jacobi": what libcosim's fixed-step algorithm does (docs/cosim.md, "Call orders"): every FMU
  steps on the values exchanged after the previous step, on libcosim's nanosecond clock. The
  observer's doStep(t, h) therefore gets the readings at t, not at t + h;
- "master": what `odin-sim --coupling jacobi --observer wave_filter` does (sim/src/master.rs): the
  controller steps on the estimate after the previous step and the plant on the controller's output
  after its previous step, but the observer steps after the plant, on the readings at t + h and
  the thrust over [t, t + h] (the order OdinNavigation's documentation asks for), on the master's
  float clock.

The parameters are given per component as (name, 'Real' | 'Integer', value), read by the caller
from a system structure's files; the controller follows its built-in path.
"""
import pathlib
import sys
import tomllib
import xml.etree.ElementTree as ET

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))
from fmpy_lockstep import STEP, STEP_NS, Fmu, names  # noqa: E402

FMUS = {"plant": "OdinPlant", "controller": "OdinRegionController", "navigation": "OdinNavigation"}
# The first set of ssp/SystemStructureObserver.ssd, and osp/observer/'s initial values.
FIRST_SET = "observer_no_fault_region_law1"
SSV = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
# libcosim cannot step the observer after the plant: in its fixed-step algorithm every FMU steps
# on the values exchanged after the previous step, so OdinNavigation's doStep(t, h) gets the readings
# at t where odin-sim's Navigator gets those at t + h (the thrust over [t, t + h] is the same in
# both). That one step of lag in the readings, alone (tests/test_system_cosim.py and test_ssp.py
# show each order call for call), moves the loop by at most 3.07e-3 m over 30 s (measured; the
# thrust by up to 30 N at single steps: law 1's K_v = 54 N s/m in a sea acts on the estimate's
# velocity). It was 1.35e-3 m while the consistent output integrated forward: its trapezoid takes
# the estimate of the same step, so the lagged reading now reaches the pose one step sooner.
# The bound is that, with margin.
ORDER_TOLERANCE = 6e-3


def harbour_waves():
    """scenarios/harbour.toml's [waves] table."""
    return tomllib.loads((ROOT / "scenarios" / "harbour.toml").read_text())["waves"]


def scenario():
    """The scenario file odin-sim runs the observer's system with: the noisy sensors of the
    noisy-sensor systems (seed 1), the harbour's sea, no fault (a 30 s run ends before 120 s)."""
    waves = "".join(f"{k} = {v!r}\n" for k, v in harbour_waves().items())
    return f'faults = []\nsensors = "noisy"\nsensor_seed = 1\n\n[waves]\n{waves}'


def ssv_parameters(folder, set_name=FIRST_SET):
    """{component: [(name, 'Real' | 'Integer', value)]} of a parameter set's .ssv files in folder."""
    out = {}
    for c in FMUS:
        root = ET.parse(pathlib.Path(folder) / f"{set_name}.{c}.ssv").getroot()
        assert root.get("name") == set_name
        out[c] = []
        for p in root.iterfind("ssv:Parameters/ssv:Parameter", SSV):
            (typed,) = list(p)
            kind = typed.tag.split("}")[1]
            out[c].append((p.get("name"), kind, float(typed.get("value")) if kind == "Real" else int(typed.get("value"))))
    return out


def _clock(order):
    if order == "jacobi":
        return (lambda k: k * STEP_NS / 1e9), (lambda k: (k + 1) * STEP_NS / 1e9 - k * STEP_NS / 1e9)
    if order == "master":
        return (lambda k: k * STEP), (lambda k: STEP)
    raise ValueError(f"order must be jacobi or master, got {order!r}")


def run(parameters, steps, order):
    """Returns arrays with one row per sample (sample 0: after initialization, sample k + 1: after
    step k): 'eta' (the plant's true pose), 'F_th' (the controller's output) and 'eta_hat' (the
    observer's output, which the controller is given for its next step)."""
    time_of, step_of = _clock(order)
    fmu = {n: Fmu(ROOT / "target" / "fmu" / f"{m}.fmu", n) for n, m in FMUS.items()}
    try:
        p, c, nav = fmu["plant"], fmu["controller"], fmu["navigation"]
        readings = p.refs(names("eta_measured", 6), names("nu_measured", 6))
        counts, health, eta = p.refs(names("sensor_count", 5)), p.refs(names("reported_health", 8)), p.refs(names("eta", 6))
        nav_in, nav_counts = nav.refs(names("eta_measured", 6), names("nu_measured", 6)), nav.refs(names("sensor_count", 5))
        nav_drive, estimate = nav.refs(names("F_th", 8), names("thruster_health", 8)), nav.refs(names("eta_hat", 6), names("nu_hat", 6))
        c_in, c_out, p_thrust = c.refs(names("eta", 6), names("nu", 6), names("thruster_health", 8)), c.refs(names("F_th", 8)), p.refs(names("F_th", 8))
        for name, f in fmu.items():
            f.slave.setupExperiment(startTime=0.0, stopTime=time_of(steps))
            f.slave.enterInitializationMode()
            for var, kind, value in parameters[name]:
                (f.slave.setReal if kind == "Real" else f.slave.setInteger)([f.vr[var]], [value])

        def observe():
            """The plant's readings, counts and reported health into the observer."""
            nav.slave.setReal(nav_in, p.slave.getReal(readings))
            nav.slave.setInteger(nav_counts, p.slave.getInteger(counts))

        # Initialization: the observer starts on the plant's first readings, the controller on
        # the observer's start estimate (libcosim passes them along in its initialization rounds).
        observe()
        given = list(nav.slave.getReal(estimate))
        c.slave.setReal(c_in, given + list(p.slave.getReal(health)))
        for f in fmu.values():
            f.slave.exitInitializationMode()
        u = list(c.slave.getReal(c_out))
        rows = {"eta": [p.slave.getReal(eta)], "F_th": [u], "eta_hat": [given[:6]]}
        for k in range(steps):
            t, h = time_of(k), step_of(k)
            rep = list(p.slave.getReal(health))
            c.slave.setReal(c_in, given + rep)
            p.slave.setReal(p_thrust, u)
            if order == "jacobi":
                observe()
            nav.slave.setReal(nav_drive, u + rep)
            p.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if order == "master":
                observe()
            nav.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            u, given = list(c.slave.getReal(c_out)), list(nav.slave.getReal(estimate))
            rows["eta"].append(p.slave.getReal(eta))
            rows["F_th"].append(u)
            rows["eta_hat"].append(given[:6])
    finally:
        for f in fmu.values():
            f.close()
    return {k: np.array(v, dtype=float) for k, v in rows.items()}
