"""Law 1, the robust region law, through the real FMUs with fmpy (a second importer: the Rust
master is not involved): the README's closed loop, the open-loop call that used to wind up, and
the five properties of docs/controller.md ("Law 1") on the paper's scenario and outside it.

Total input is the paper's Table 1 measure (docs/scenario.md): the sum over the samples of
‖F_horizontal‖₂ Δt plus the same for the vertical thrusters.
"""
import contextlib
import io
import math
import os
import re

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

from fmi_logging import collecting_callbacks

H = 0.01


def _names(base, n):
    return [f"{base}[{i}]" for i in range(1, n + 1)]


class Fmu:
    def __init__(self, path, name):
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.start = {v.name: v.start for v in md.modelVariables}
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()

    def refs(self, *groups):
        return [self.vr[n] for g in groups for n in g]

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


def _path(t):
    """docs/scenario.md's path (the controller's built-in one is used in the loop; this is for checks)."""
    w, wz = 2.0 * math.pi / 100.0, 2.0 * math.pi / 150.0
    return np.array([1.5 * math.cos(w * t), 1.5 * math.sin(w * t), -1.2 + 0.25 * (1.0 - math.cos(wz * t))])


def closed_loop(plant_fmu, controller_fmu, law, kappa_r, duration=300.0, fault=False, eta0=None, current=(0.0, 0.0, 0.0), f_max=None, allocator=0, controller_reals=None):
    """Plant and controller in lockstep (the master's sequential order), the controller's built-in
    path; returns per-sample arrays. `controller_reals`: further Real parameters of the controller
    by name."""
    plant, ctrl = Fmu(plant_fmu, "plant"), Fmu(controller_fmu, "controller")
    try:
        for name, value in (controller_reals or {}).items():
            ctrl.slave.setReal([ctrl.vr[name]], [value])
        if eta0 is not None:
            plant.slave.setReal(plant.refs(_names("eta_start", 6)), list(eta0))
        if f_max is not None:
            plant.slave.setReal([plant.vr["F_max"]], [f_max])
            ctrl.slave.setReal([ctrl.vr["F_max"]], [f_max])
        ctrl.slave.setReal([ctrl.vr["kappa_r"]], [kappa_r])
        ctrl.slave.setInteger([ctrl.vr["reference"], ctrl.vr["law"], ctrl.vr["allocator"]], [1, law, allocator])
        plant.slave.setReal(plant.refs(_names("current", 3)), list(current))
        measured = plant.refs(_names("eta", 6), _names("nu", 6))
        c_in = ctrl.refs(_names("eta", 6), _names("nu", 6), _names("thruster_health", 8))
        c_out = ctrl.refs(_names("F_th", 8), ["region_f"], _names("theta_hat", 8), _names("disturbance_hat", 3))
        p_in = plant.refs(_names("thruster_health", 8), _names("F_th", 8))
        plant.slave.exitInitializationMode()
        health = [1.0] * 8
        ctrl.slave.setReal(c_in, plant.slave.getReal(measured) + health)
        ctrl.slave.exitInitializationMode()
        n = int(round(duration / H))
        rows, poses = [], []
        for k in range(n + 1):
            t = k * H
            if fault and t >= 120.0:
                health = [0.0, 1, 1, 1, 0.0, 1, 1, 1]
            state = plant.slave.getReal(measured)
            ctrl.slave.setReal(c_in, state + health)
            out = ctrl.slave.getReal(c_out)
            rows.append(out)
            poses.append(state[:6])
            if k == n:
                break
            plant.slave.setReal(p_in, health + out[:8])
            plant.slave.doStep(t, H)
            ctrl.slave.doStep(t, H)
        out = np.array(rows)
        return {"t": np.arange(n + 1) * H, "F": out[:, :8], "f": out[:, 8], "theta_hat": out[:, 9:17], "w_hat": out[:, 17:20], "eta": np.array(poses),
                "theta_min": np.array([ctrl.start[n] for n in _names("theta_min", 8)], dtype=float),
                "theta_max": np.array([ctrl.start[n] for n in _names("theta_max", 8)], dtype=float)}
    finally:
        plant.close()
        ctrl.close()


def total_input(run):
    f = run["F"]
    return float((np.linalg.norm(f[:, :4], axis=1).sum() + np.linalg.norm(f[:, 4:], axis=1).sum()) * H)


def inside_after(run, t0=60.0):
    after = run["t"] >= t0
    return float(np.mean(run["f"][after] <= 0.0))


# ---------------------------------------------------------------------------------------------


def _readme_loop(repo_root):
    text = (repo_root / "README.md").read_text()
    section = text[text.index("## Using the controller FMU from fmpy"):]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def _run_readme(repo_root, code):
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(repo_root)
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    lines = out.getvalue().splitlines()
    return lines[0], [line.split() for line in lines[1:]]


def test_readme_closed_loop_converges_from_3_m_with_law_1_and_not_with_law_0(repo_root, plant_fmu, controller_fmu):
    code = _readme_loop(repo_root)
    assert '"law"]], [1, 1])' in code, "the README's loop selects law 1"
    header, rows = _run_readme(repo_root, code)
    assert header.split()[:3] == ["t", "[s]", "x"] and len(rows) == 7, (header, rows)
    peak = max(float(r[4]) for r in rows)
    assert peak <= 100.0, f"law 1 commanded {peak} N (F_max = 100 N)"
    assert rows[-1][5] == "True", f"law 1 is not inside its region after 60 s: {rows[-1]}"
    start = np.array([float(v) for v in rows[0][1:4]])
    assert abs(start[0] - 4.5) < 1e-9, "the loop starts 3 m off the path"
    # The same loop with the paper's law, as the README says: huge commands, not converged.
    _, rows0 = _run_readme(repo_root, code.replace('"law"]], [1, 1])', '"law"]], [1, 0])'))
    peak0 = max(float(r[4]) for r in rows0)
    assert peak0 > 1000.0 and rows0[-1][5] == "False", rows0


def test_open_loop_call_winds_up_with_law_0_and_stays_bounded_with_law_1(controller_fmu):
    """The old README call: the controller alone, pose held 0.1 m off the path, thruster 1 failed."""
    common = {"reference": 1, "kappa_r": 0.25, "eta[1]": 1.6, "eta[3]": -1.2, "thruster_health[1]": 0.0}
    outputs = _names("F_th", 8) + _names("theta_hat", 8) + _names("disturbance_hat", 3)
    md = read_model_description(str(controller_fmu))
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    lo = np.array([start[n] for n in _names("theta_min", 8)])
    hi = np.array([start[n] for n in _names("theta_max", 8)])
    res1 = simulate_fmu(str(controller_fmu), stop_time=10.0, start_values={**common, "law": 1}, output=outputs)
    f1 = np.array([[r[n] for n in _names("F_th", 8)] for r in res1])
    th1 = np.array([[r[n] for n in _names("theta_hat", 8)] for r in res1])
    w1 = np.array([[r[n] for n in _names("disturbance_hat", 3)] for r in res1])
    assert np.abs(f1).max() <= 100.0 + 1e-9
    assert np.all(th1 >= lo - 1e-12) and np.all(th1 <= hi + 1e-12)
    assert np.abs(w1).max() <= 60.0 + 1e-9
    assert np.all(f1[:, 0] == 0.0), "the failed thruster gets exactly 0 N"
    res0 = simulate_fmu(str(controller_fmu), stop_time=10.0, start_values=common, output=outputs)
    f0 = np.array([[r[n] for n in _names("F_th", 8)] for r in res0])
    assert np.abs(f0).max() > 1e6, "the paper's law winds up in this open loop (why law 1 bounds it)"


def test_law_1_parameters_are_checked_by_name(controller_fmu):
    """A bad value is refused when it is set (or, for a bound that θ̂(0) must respect, when
    initialization ends), with a message naming the variable."""
    md = read_model_description(str(controller_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    cases = [("integer", "law", 2, "law"), ("real", "fade_band", 0.0, "fade_band"), ("real", "disturbance_band", 1.5, "disturbance_band"),
             ("real", "disturbance_gain[2]", -1.0, "disturbance_gain"), ("real", "region_error_max", -0.2, "region_error_max"),
             ("real", "region_margin", 0.6, "region_margin"),
             ("init", "theta_min[1]", 200.0, "theta_hat_start[1]")]
    for kind, name, value, word in cases:
        messages = []
        slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(controller_fmu)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bad")
        slave.instantiate(callbacks=collecting_callbacks(messages))
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.setInteger([vr["law"]], [1])
        with pytest.raises(Exception):
            if kind == "integer":
                slave.setInteger([vr[name]], [value])
            else:
                slave.setReal([vr[name]], [value])
                slave.exitInitializationMode()
        assert any(word in m[2] for m in messages), (name, messages)
        slave.freeInstance()


@pytest.fixture(scope="module")
def paper_runs(plant_fmu, controller_fmu):
    """The paper's two cases: law 1 region control, and conventional tracking with the paper's law."""
    return {(case, name): closed_loop(plant_fmu, controller_fmu, law, kappa, fault=(case == "fault"))
            for case in ("no_fault", "fault") for name, law, kappa in (("law1", 1, 0.25), ("conventional", 0, 0.001))}


@pytest.mark.parametrize("case", ["no_fault", "fault"])
def test_law_1_saves_at_least_10_percent_and_stays_inside_on_the_paper_scenario(paper_runs, case):
    law1, conv = paper_runs[(case, "law1")], paper_runs[(case, "conventional")]
    saving = 1.0 - total_input(law1) / total_input(conv)
    assert saving >= 0.10, f"{case}: law 1 saves {100 * saving:.2f} % against conventional tracking"
    assert inside_after(law1) == 1.0, f"{case}: outside its region after 60 s in {100 * (1 - inside_after(law1)):.2f} % of the samples"
    assert np.all(law1["theta_hat"] >= law1["theta_min"]) and np.all(law1["theta_hat"] <= law1["theta_max"])
    if case == "fault":
        after = law1["t"] >= 120.0
        assert np.all(law1["F"][after][:, [0, 4]] == 0.0), "failed thrusters 1 and 5 get exactly 0 N"


@pytest.mark.parametrize("direction_deg", [0.0, 120.0, 240.0])
def test_law_1_holds_its_region_in_a_03_ms_current(plant_fmu, controller_fmu, direction_deg):
    a = math.radians(direction_deg)
    run = closed_loop(plant_fmu, controller_fmu, 1, 0.25, fault=True, current=(0.3 * math.cos(a), 0.3 * math.sin(a), 0.0))
    assert inside_after(run) >= 0.99, f"{direction_deg} deg: inside {100 * inside_after(run):.2f} % after 60 s"
    # The estimate explains the drag: it points into the current (the force that cancels it).
    w_end = run["w_hat"][-1]
    assert np.dot(w_end[:2], [math.cos(a), math.sin(a)]) > 5.0, w_end


def test_law_1_converges_from_far_and_never_exceeds_15_n_thrusters(plant_fmu, controller_fmu):
    for eta0 in ([11.5, 0.0, -1.2, 0.0, 0.0, 0.0], [1.5, 0.0, -1.2, 0.0, 0.0, math.pi / 2]):
        run = closed_loop(plant_fmu, controller_fmu, 1, 0.25, duration=120.0, eta0=eta0)
        entered = run["t"][np.argmax(run["f"] <= 0.0)] if np.any(run["f"] <= 0.0) else math.inf
        assert entered <= 60.0, f"from {eta0}: first inside at {entered} s"
        assert inside_after(run) >= 0.99
        assert np.abs(run["F"]).max() <= 100.0 + 1e-9
    # 15 N thrusters (allocator 3) with the fault: never above the limit, θ̂ in its box, the region held.
    run = closed_loop(plant_fmu, controller_fmu, 1, 0.25, f_max=15.0, allocator=3, fault=True)
    assert np.abs(run["F"]).max() <= 15.0 + 1e-9
    assert np.all(run["theta_hat"] >= run["theta_min"]) and np.all(run["theta_hat"] <= run["theta_max"])
    assert inside_after(run) >= 0.99, f"15 N: inside {100 * inside_after(run):.2f} % after 60 s"
    # The same from 3 m off: the approach saturates the thrusters and ends on the braking curve of
    # approach_deceleration; the vehicle then rides the law's boundary, which region_margin puts 2 %
    # of kappa_r (5 mm) inside the region.
    far = dict(f_max=15.0, allocator=3, fault=True, eta0=[4.5, 0.0, -1.2, 0.0, 0.0, 0.0])
    run = closed_loop(plant_fmu, controller_fmu, 1, 0.25, **far)
    assert np.abs(run["F"]).max() <= 15.0 + 1e-9
    assert np.all(run["theta_hat"] >= run["theta_min"]) and np.all(run["theta_hat"] <= run["theta_max"])
    assert inside_after(run) >= 0.99, f"15 N from 3 m: inside {100 * inside_after(run):.2f} % after 60 s"
    # What the margin does, from 3 m with 40 N thrusters: with it, inside in every sample after
    # 60 s; without it the vehicle rides the region's own boundary and spends a few per cent of the
    # time within the C1 smoothing band just outside it (measured 98.5 % inside, max f 6.2e-4).
    far["f_max"] = 40.0
    held = closed_loop(plant_fmu, controller_fmu, 1, 0.25, **far)
    assert inside_after(held) == 1.0, inside_after(held)
    bare = closed_loop(plant_fmu, controller_fmu, 1, 0.25, controller_reals={"region_margin": 0.0}, **far)
    after = bare["t"] >= 60.0
    assert inside_after(bare) < 0.99 and bare["f"][after].max() <= 0.0025, (inside_after(bare), bare["f"][after].max())
