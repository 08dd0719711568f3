"""One campaign run through the two FMUs with fmpy's low-level API, call for call as
`sim::master::run` with `Coupling::Sequential` and `ReferenceMode::Inputs`:

  init:  plant F_max, current, eta_start (the run's eta0);
         controller setupExperiment, enterInitializationMode, kappa_r, theta_hat_start,
         reference = 0, allocator, F_max, law (when not 0), eta/nu/health/eta_d at t = 0,
         exitInitializationMode
  step k (t = k*h): health(t) -> controller eta, nu, health, eta_d*(t) -> read F_th, region_f,
         theta_hat, disturbance_hat, inside -> record -> plant health, F_th -> plant doStep(t, h) -> controller doStep(t, h)

The plant FMU holds the same rapier plant the Rust master steps directly (docs/plant.md)."""
import atexit
import math
import pathlib
import shutil
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from .metrics import Accumulator

# One extracted FMU and loaded library per worker process and path: instances are created per
# run, the library stays loaded (freeing and reloading a Rust cdylib per run gains nothing).
_LOADED = {}


def names(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


class _Fmu:
    def __init__(self, path):
        path = str(pathlib.Path(path).resolve())
        if not pathlib.Path(path).is_file():
            raise FileNotFoundError(f"{path} not found: run `cargo xtask fmu` first")
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        unzipped = extract(path)
        # Loaded once per process and kept (a Dask worker runs many runs); the unpacked FMU goes
        # when the process ends, not left in the temporary folder.
        atexit.register(shutil.rmtree, unzipped, True)
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName="campaign")

    def refs(self, *groups):
        return [self.vr[n] for g in groups for n in g]


def _fmu(path):
    key = str(path)
    if key not in _LOADED:
        _LOADED[key] = _Fmu(path)
    return _LOADED[key]


def path_at(t):
    """scenario/src/reference.rs's path, operation for operation (the same doubles)."""
    radius, omega, depth, a, omega_z = 1.5, 2.0 * math.pi / 100.0, -1.2, 0.25, 2.0 * math.pi / 150.0
    s, c = math.sin(omega * t), math.cos(omega * t)
    sz, cz = math.sin(omega_z * t), math.cos(omega_z * t)
    pos = [radius * c, radius * s, depth + a * (1.0 - cz), 0.0, 0.0, 0.0]
    vel = [-radius * omega * s, radius * omega * c, a * omega_z * sz, 0.0, 0.0, 0.0]
    acc = [-radius * omega * omega * c, -radius * omega * omega * s, a * omega_z * omega_z * cz, 0.0, 0.0, 0.0]
    return pos, vel, acc


def health_at(run, t):
    h = [1.0] * 8
    if run["fault_time"] is not None and t >= run["fault_time"]:
        for n in run["fault_set"]:
            h[n - 1] = 0.0
    return h


def simulate(run, plant_path, controller_path):
    """Returns (metrics dict, wall time in s). Raises on an FMU error."""
    started = time.perf_counter()
    plant, ctrl = _fmu(plant_path), _fmu(controller_path)
    p_state = plant.refs(names("eta", 6), names("nu", 6))
    p_in = plant.refs(names("thruster_health", 8), names("F_th", 8))
    c_state = ctrl.refs(names("eta", 6), names("nu", 6), names("thruster_health", 8))
    c_ref = ctrl.refs(names("eta_d", 6), names("eta_d_dot", 6), names("eta_d_ddot", 6))
    # One getReal: F_th, region_f, theta_hat, then disturbance_hat where the FMU has it (as the
    # Rust master reads it: zeros otherwise).
    d_names = names("disturbance_hat", 3)
    has_d = all(n in ctrl.vr for n in d_names)
    c_out = ctrl.refs(names("F_th", 8), ["region_f"], names("theta_hat", 8), d_names if has_d else [])
    c_inside = [ctrl.vr["inside_region"]]
    step, duration = run["step"], run["duration"]
    steps = round(duration / step)
    ps, cs = plant.slave, ctrl.slave
    ps.instantiate()
    try:
        cs.instantiate()
        try:
            ps.setupExperiment(startTime=0.0, stopTime=duration)
            ps.enterInitializationMode()
            ps.setReal([plant.vr["F_max"]], [run["f_max"]])
            ps.setReal(plant.refs(names("current", 3)), list(run["current_ned"]))
            ps.setReal(plant.refs(names("eta_start", 6)), list(run["eta0"]))
            ps.exitInitializationMode()

            def set_controller(t, health):
                eta_d, eta_d_dot, eta_d_ddot = path_at(t)
                state = list(ps.getReal(p_state))
                cs.setReal(c_state, state + health)
                cs.setReal(c_ref, eta_d + eta_d_dot + eta_d_ddot)
                return state[:6], eta_d

            cs.setupExperiment(startTime=0.0, stopTime=duration)
            cs.enterInitializationMode()
            cs.setReal([ctrl.vr["kappa_r"]], [run["kappa_r"]])
            cs.setReal(ctrl.refs(names("theta_hat_start", 8)), list(run["theta_hat_start"]))
            cs.setInteger([ctrl.vr["reference"]], [0])
            cs.setInteger([ctrl.vr["allocator"]], [run["allocator"]])
            cs.setReal([ctrl.vr["F_max"]], [run["f_max"]])
            if run["law"] != 0:
                cs.setInteger([ctrl.vr["law"]], [run["law"]])
            set_controller(0.0, health_at(run, 0.0))
            cs.exitInitializationMode()

            acc = Accumulator(step, run["fault_time"], run["theta_min"], run["theta_max"], kappa_r=run["kappa_r"])
            for k in range(steps + 1):
                t = k * step
                health = health_at(run, t)
                eta, eta_d = set_controller(t, health)
                out = cs.getReal(c_out)
                inside = bool(cs.getBoolean(c_inside)[0])
                f_th = list(out[:8])
                d_hat = list(out[17:20]) if has_d else [0.0, 0.0, 0.0]
                # The controller was given the plant's eta itself (no sensors here): measured = true.
                acc.add(t, eta, eta_d, f_th, out[8], inside, out[9:17], d_hat, eta_measured=eta)
                if k == steps:
                    break
                ps.setReal(p_in, health + f_th)
                ps.doStep(currentCommunicationPoint=t, communicationStepSize=step)
                cs.doStep(currentCommunicationPoint=t, communicationStepSize=step)
            cs.terminate()
            ps.terminate()
        finally:
            cs.fmi2FreeInstance(cs.component)
    finally:
        ps.fmi2FreeInstance(ps.component)
    return acc.values(), time.perf_counter() - started
