#!/usr/bin/env python3
"""Runs osp/OspSystemStructure.xml (or another system structure: osp/noisy-sensors/, osp/observer/)
with libcosim (libcosimpy) and returns or writes the samples.

libcosim's fixed-step algorithm, as observed on these FMUs (logEvents trace, see docs/cosim.md):
setupExperiment + enterInitializationMode on every FMU; N = 2 rounds of (set connected inputs,
get outputs) in initialization mode with a transfer after each, so the plant's eta(0), nu(0) reach
the controller before it leaves initialization; exitInitializationMode; outputs read and
transferred (the controller's F_th computed from eta(0) reaches the plant); then every step:
scenario/override manipulators -> set inputs -> doStep(t_k, h_k) on every FMU -> get outputs ->
transfer. The observers' sample of step 0 is the state after exitInitializationMode.
"""
import argparse
import ctypes
import pathlib
import sys
import time

import numpy as np
from libcosimpy._internal import libcosimc, wrap_function
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver

HERE = pathlib.Path(__file__).resolve().parent
STRUCTURE = HERE / "OspSystemStructure.xml"
FAULT_SCENARIO = HERE / "fault_1_5_at_120s.json"
STEP_NS = 10_000_000

# What is recorded, per simulator: (prefix of the CSV column, variable base name, count).
PLANT_SERIES = [("eta", 6), ("nu", 6), ("thruster_health", 8)]
CONTROLLER_SERIES = [("F_th", 8), ("tau", 6), ("theta_hat", 8), ("region_f", 0), ("thruster_health", 8)]
# With a simulator "navigation" (osp/observer/): the estimate it hands the controller.
NAVIGATION_SERIES = [("eta_hat", 6), ("nu_hat", 6)]


def _names(base, n):
    return [base] if n == 0 else [f"{base}[{i}]" for i in range(1, n + 1)]


def _real_samples(observer, slave, vr, count):
    """All `count` samples of one variable from step 0. libcosimpy 0.0.6's wrapper drops as many
    trailing samples as there are zero step numbers, and step 0 is one: call the C API directly."""
    get = wrap_function(
        lib=libcosimc(), funcname="cosim_observer_slave_get_real_samples",
        argtypes=[ctypes.c_void_p, ctypes.c_int, ctypes.c_uint32, ctypes.c_int64, ctypes.c_size_t,
                  ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_int64), ctypes.POINTER(ctypes.c_int64)],
        restype=ctypes.c_int64)
    values = (ctypes.c_double * count)()
    steps = (ctypes.c_int64 * count)()
    times = (ctypes.c_int64 * count)()
    ptr = ctypes.cast(observer.ptr(), ctypes.c_void_p)
    n = get(ptr, slave, vr, 0, count, values, steps, times)
    if n != count:
        raise RuntimeError(f"libcosim returned {n} samples of value reference {vr}, expected {count}")
    if list(steps) != list(range(count)):
        raise RuntimeError("libcosim samples are not the consecutive steps 0..n")
    return np.array(times, dtype=np.int64), np.array(values)


def run(case="no_fault", kappa_r=0.25, duration=300.0, structure=STRUCTURE, log_level=CosimLogLevel.WARNING):
    """One closed-loop run. Returns a dict: 't_ns', 't', one array per recorded variable (names as in
    the modelDescription, prefixed with the simulator), 'real_time_factor', 'wall_time_s'
    (simulate_until only). kappa_r None keeps the structure's value."""
    if case not in ("no_fault", "fault"):
        raise ValueError(f"case must be no_fault or fault, got {case!r}")
    steps = round(duration / (STEP_NS / 1e9))
    if steps < 1:
        raise ValueError(f"duration must be at least one step, got {duration}")
    if not pathlib.Path(structure).is_file():
        raise FileNotFoundError(f"{structure} not found")
    log_output_level(log_level)
    execution = CosimExecution.from_osp_config_file(str(structure))
    plant = execution.slave_index_from_instance_name("plant")
    ctrl = execution.slave_index_from_instance_name("controller")
    if plant is None or ctrl is None:
        raise RuntimeError(f"{structure} must define simulators 'plant' and 'controller'")
    nav = execution.slave_index_from_instance_name("navigation")
    if nav is not None and case == "fault":
        # The scenario file overrides the plant's and the controller's thruster_health only.
        raise ValueError(f"{structure}: with a navigation simulator the fault is the plant's fault_time and "
                         "fault_health (reported to the controller and the observer); set them as initial values")
    refs = {}
    for index in (plant, ctrl, nav):
        if index is not None:
            refs[index] = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    # Set after the structure's initial values, so this one wins (checked by the conventional runs).
    if kappa_r is not None and not execution.real_initial_value(ctrl, refs[ctrl]["kappa_r"], float(kappa_r)):
        raise RuntimeError("libcosim refused the initial value of kappa_r")

    series = [(plant, n) for base, k in PLANT_SERIES for n in _names(base, k)]
    series += [(ctrl, n) for base, k in CONTROLLER_SERIES for n in _names(base, k)]
    if nav is not None:
        series += [(nav, n) for base, k in NAVIGATION_SERIES for n in _names(base, k)]
    # The unbuffered time-series observer keeps only the last 10 000 samples.
    observer = CosimObserver.create_time_series(buffer_size=steps + 1)
    execution.add_observer(observer)
    for index, name in series:
        if not observer.start_time_series(index, refs[index][name], CosimVariableType.REAL):
            raise RuntimeError(f"cannot observe {name}")
    # A local that outlives simulate_until: libcosim holds only a pointer to it.
    manager = CosimManipulator.create_scenario_manager()
    execution.add_manipulator(manager)
    if case == "fault" and not execution.load_scenario(manager, str(FAULT_SCENARIO)):
        raise RuntimeError(f"libcosim could not load {FAULT_SCENARIO}")

    started = time.perf_counter()
    if not execution.simulate_until(steps * STEP_NS):
        raise RuntimeError("libcosim simulate_until failed")
    wall = time.perf_counter() - started
    status = execution.status()
    out = {"real_time_factor": status.real_time_factor, "wall_time_s": wall}
    prefixes = {plant: "plant.", ctrl: "controller.", nav: "navigation."}
    for index, name in series:
        t_ns, out[prefixes[index] + name] = _real_samples(observer, index, refs[index][name], steps + 1)
    out["t_ns"] = t_ns
    out["t"] = t_ns / 1e9
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description="Run the ODIN system structure with libcosim")
    ap.add_argument("--case", choices=["no_fault", "fault"], default="no_fault")
    ap.add_argument("--kappa-r", type=float, default=0.25)
    ap.add_argument("--structure-kappa-r", action="store_true",
                    help="keep the structure's kappa_r (osp/observer/ gives the controller its own)")
    ap.add_argument("--duration", type=float, default=300.0)
    ap.add_argument("--structure", type=pathlib.Path, default=STRUCTURE,
                    help="the OspSystemStructure.xml to run (osp/noisy-sensors/, osp/observer/)")
    ap.add_argument("--out", type=pathlib.Path, help="write the samples to this CSV file")
    a = ap.parse_args(argv)
    try:
        r = run(a.case, None if a.structure_kappa_r else a.kappa_r, a.duration, a.structure)
    # libcosimpy reports a structure it cannot load with an AssertionError.
    except (FileNotFoundError, ValueError, RuntimeError, AssertionError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"{a.duration:g} s simulated in {r['wall_time_s']:.3f} s, libcosim real-time factor "
          f"{r['real_time_factor']:.1f}")
    if a.out:
        keys = ["t"] + [k for k in r if "." in k]
        a.out.parent.mkdir(parents=True, exist_ok=True)
        np.savetxt(a.out, np.column_stack([r[k] for k in keys]), delimiter=",", header=",".join(keys),
                   comments="", fmt="%.17g")
        print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
