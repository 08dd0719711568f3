#!/usr/bin/env python3
"""Runs OdinPlant.fmu and OdinRegionController.fmu in lockstep with fmpy's low-level FMI 2.0 API and
writes the Rust master's CSV columns, so that any run of `odin-sim` can be redone call for call by a
second importer.

Default order (the Rust master's `sequential` coupling, `sim/src/master.rs`), per step k, t = k*h:
  read plant eta, nu -> set controller eta, nu, health and eta_d* (this script evaluates the
  scenario path, as scenario/src/reference.rs) -> read controller outputs (direct feedthrough)
  -> record -> set plant health, F_th -> plant doStep(t, h) -> controller doStep(t, h).
`--coupling jacobi` is the master's libcosim-like order (the thrust applied over [t, t+h] is the
controller's output after its previous step); `--clock ns` hands doStep the times a nanosecond
engine such as libcosim does (t_k = k*10^7 ns / 10^9, h = t_{k+1} - t_k, not exactly 0.01).

Example: python examples/fmpy_lockstep.py --case fault --kappa-r 0.25 --duration 300 --out out/fmpy
"""
import argparse
import csv
import json
import math
import pathlib
import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The scenario path (as scenario/src/reference.rs, operation for operation, so that the eta_d inputs
# are the same doubles the Rust master sets) is the campaign loop's: imported from the clone's
# python/ folder, so that this script runs without installing the wheel.
sys.path.insert(0, str(ROOT / "python"))
from odin_campaign.loop import path_at  # noqa: E402

STEP = 0.01
STEP_NS = 10_000_000
FAULT_TIME = 120.0
FAULTY = (1, 5)  # scenario.md, case 2: thrusters 1 (horizontal) and 5 (vertical)


def names(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


def health_at(case, t):
    h = [1.0] * 8
    if case == "fault" and t >= FAULT_TIME:
        for i in FAULTY:
            h[i - 1] = 0.0
    return h


class Fmu:
    """One instantiated co-simulation slave and its value references by name."""

    def __init__(self, path, instance):
        if not pathlib.Path(path).is_file():
            raise FileNotFoundError(f"{path} not found: run `cargo xtask fmu` first")
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.dir = extract(str(path))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=self.dir,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=instance)
        self.slave.instantiate()

    def refs(self, *groups):
        return [self.vr[n] for g in groups for n in g]

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


# The Rust master's columns, from the one list both sides read (campaign::schema checks it).
HEADER = json.loads((ROOT / "python" / "odin_campaign" / "schema.json").read_text())["columns"]


def run(plant_fmu, controller_fmu, case="no_fault", kappa_r=0.25, duration=300.0,
        coupling="sequential", reference="inputs", clock="float"):
    """Returns (rows, wall time in s); each row holds HEADER's columns."""
    if case not in ("no_fault", "fault"):
        raise ValueError(f"case must be no_fault or fault, got {case!r}")
    if not (duration > 0 and math.isfinite(duration)):
        raise ValueError(f"duration must be positive, got {duration}")
    if not (kappa_r > 0 and math.isfinite(kappa_r)):
        raise ValueError(f"kappa_r must be positive, got {kappa_r}")
    steps = round(duration / STEP)
    if clock == "float":
        # The Rust master: t = `k as f64 * step`, and h = step exactly.
        time_of = lambda k: k * STEP  # noqa: E731
        step_of = lambda k: STEP  # noqa: E731
    elif clock == "ns":
        # libcosim: time in integer nanoseconds, h = to_double(t_k+1) - to_double(t_k), which is
        # 0.01 only up to an ulp or so.
        time_of = lambda k: k * STEP_NS / 1e9  # noqa: E731
        step_of = lambda k: time_of(k + 1) - time_of(k)  # noqa: E731
    elif clock == "ns-times":
        # Diagnosis: libcosim's t_k with the master's exact h, to tell the two effects apart.
        time_of = lambda k: k * STEP_NS / 1e9  # noqa: E731
        step_of = lambda k: STEP  # noqa: E731
    else:
        raise ValueError(f"clock must be float, ns or ns-times, got {clock!r}")
    started = time.perf_counter()
    plant = Fmu(plant_fmu, "plant")
    ctrl = Fmu(controller_fmu, "controller")
    try:
        p_state = plant.refs(names("eta", 6), names("nu", 6))
        p_in = plant.refs(names("thruster_health", 8), names("F_th", 8))
        c_state = ctrl.refs(names("eta", 6), names("nu", 6), names("thruster_health", 8))
        c_ref = ctrl.refs(names("eta_d", 6), names("eta_d_dot", 6), names("eta_d_ddot", 6))
        c_out = ctrl.refs(names("F_th", 8), names("tau", 6), ["region_f"], names("theta_hat", 8))
        c_inside = [ctrl.vr["inside_region"]]
        use_inputs = reference == "inputs"
        if reference not in ("inputs", "built-in"):
            raise ValueError(f"reference must be inputs or built-in, got {reference!r}")

        def set_controller(t, state, health):
            eta_d, eta_d_dot, eta_d_ddot = path_at(t)
            ctrl.slave.setReal(c_state, state + health)
            if use_inputs:
                ctrl.slave.setReal(c_ref, eta_d + eta_d_dot + eta_d_ddot)
            return eta_d

        def read_controller():
            out = ctrl.slave.getReal(c_out)
            return out, int(ctrl.slave.getBoolean(c_inside)[0])

        for fmu in (plant, ctrl):
            fmu.slave.setupExperiment(startTime=0.0, stopTime=duration)
            fmu.slave.enterInitializationMode()
        ctrl.slave.setReal([ctrl.vr["kappa_r"]], [kappa_r])
        ctrl.slave.setInteger([ctrl.vr["reference"]], [0 if use_inputs else 1])
        # The plant starts at its eta_start/nu_start defaults (scenario.md's eta(0), at rest); the
        # controller is initialised on the plant's state, as the master does.
        plant.slave.exitInitializationMode()
        set_controller(0.0, list(plant.slave.getReal(p_state)), health_at(case, 0.0))
        ctrl.slave.exitInitializationMode()

        applied = read_controller()  # jacobi: the command exchanged after initialization
        rows = []
        for k in range(steps + 1):
            t = time_of(k)
            health = health_at(case, t)
            state = list(plant.slave.getReal(p_state))
            eta_d = set_controller(t, state, health)
            out, inside = read_controller() if coupling == "sequential" else applied
            f_th = list(out[:8])
            rows.append([t] + state + eta_d + f_th + list(out[8:15]) + [inside] + list(out[15:]) + health)
            if k == steps:
                break
            h = step_of(k)
            plant.slave.setReal(p_in, health + f_th)
            plant.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            ctrl.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if coupling == "jacobi":
                applied = read_controller()
            elif coupling != "sequential":
                raise ValueError(f"coupling must be sequential or jacobi, got {coupling!r}")
    finally:
        ctrl.close()
        plant.close()
    return rows, time.perf_counter() - started


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/fmpy"), help="output folder")
    ap.add_argument("--duration", type=float, default=300.0, help="simulated time (s)")
    ap.add_argument("--case", choices=["no_fault", "fault"], default="no_fault",
                    help="fault: thrusters 1 and 5 fail at 120 s in plant and controller")
    ap.add_argument("--kappa-r", type=float, default=0.25, help="region size (0.001 = conventional tracking)")
    ap.add_argument("--coupling", choices=["sequential", "jacobi"], default="sequential")
    ap.add_argument("--reference", choices=["inputs", "built-in"], default="inputs")
    ap.add_argument("--clock", choices=["float", "ns", "ns-times"], default="float",
                    help="times handed to doStep: k*0.01 and h = 0.01 (the Rust master), from integer "
                         "nanoseconds (libcosim), or nanosecond times with h = 0.01 (diagnosis)")
    ap.add_argument("--plant", type=pathlib.Path, default=ROOT / "target/fmu/OdinPlant.fmu")
    ap.add_argument("--controller", type=pathlib.Path, default=ROOT / "target/fmu/OdinRegionController.fmu")
    ap.add_argument("--name", help="CSV file name (default: <case>_kappa<kappa_r>.csv)")
    a = ap.parse_args(argv)
    try:
        rows, wall = run(a.plant, a.controller, a.case, a.kappa_r, a.duration, a.coupling, a.reference, a.clock)
    except (FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    a.out.mkdir(parents=True, exist_ok=True)
    target = a.out / (a.name or f"{a.case}_kappa{a.kappa_r:g}.csv")
    with open(target, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(HEADER)
        w.writerows([repr(x) if isinstance(x, float) else x for x in r] for r in rows)
    print(f"wrote {target}: {len(rows)} samples, {a.duration:g} s simulated in {wall:.2f} s "
          f"(real-time factor {a.duration / wall:.0f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
