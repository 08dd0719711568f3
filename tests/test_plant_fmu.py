"""The OdinPlant FMU through fmpy: validation, and an open-loop run compared with
(1) the Rust plant run directly (the `open_loop` example), and
(2) an independent numpy RK4 of Fossen's model (A.1) written here from the paper's appendix.

Tolerances:
- FMU vs Rust plant: 1e-9. Both are the same RapierPlant stepped at the same times with the same
  held inputs; only the rounding of the step sizes can differ (fmpy computes t_{k+1} - t_k).
- FMU vs numpy RK4: 1 cm and 0.5 deg over 60 s, the plant's specified accuracy against an
  independent integrator (docs/plant.md measures about 2e-4 m and 2e-5 rad on this kind of profile).
"""
import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

import odin_numpy as ref

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu" / "OdinPlant.fmu"

# ODIN's model (A.1), written from the paper's appendix independently of the Rust code.
E = ref.E
rates = ref.rates
ETA0 = np.array([1.5, 0.0, -1.2, 0.0, 0.0, 0.0])
DT = 0.01
DURATION = 60.0


def rk4(eta, nu, tau, h):
    k1 = rates(eta, nu, tau)
    k2 = rates(eta + h / 2 * k1[0], nu + h / 2 * k1[1], tau)
    k3 = rates(eta + h / 2 * k2[0], nu + h / 2 * k2[1], tau)
    k4 = rates(eta + h * k3[0], nu + h * k3[1], tau)
    return (eta + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
            nu + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))


def profile():
    """Controller-like: sinusoids of a few N, period 100 s; thrusters 1 and 5 fail at 30 s."""
    t = np.arange(int(round(DURATION / DT)) + 1) * DT
    w = 2 * np.pi / 100
    f = np.array([(3.0 if i < 4 else 1.5) * np.sin(w * t + i * np.pi / 4) + (0.5 if i >= 4 else 0.0) for i in range(8)]).T
    h = np.ones_like(f)
    h[t >= 30.0 - 1e-9, 0] = 0.0
    h[t >= 30.0 - 1e-9, 4] = 0.0
    return t, f, h


@pytest.fixture(scope="module")
def fmu_path():
    assert FMU.exists(), f"{FMU} is missing: run `cargo xtask fmu` first"
    return str(FMU)


@pytest.fixture(scope="module")
def fmu_run(fmu_path):
    t, f, h = profile()
    names = (["time"] + [f"F_th[{i}]" for i in range(1, 9)] + [f"thruster_health[{i}]" for i in range(1, 9)]
             + [f"current[{i}]" for i in range(1, 4)])
    signals = np.zeros(len(t), dtype=[(n, np.float64) for n in names])
    signals["time"] = t
    for i in range(8):
        signals[f"F_th[{i + 1}]"] = f[:, i]
        signals[f"thruster_health[{i + 1}]"] = h[:, i]
    out = [f"eta[{i}]" for i in range(1, 7)]
    res = simulate_fmu(fmu_path, stop_time=DURATION, output_interval=DT, input=signals, output=out)
    return res, t, f, h


def test_validates_clean(fmu_path):
    assert validate_fmu(fmu_path) == []
    md = read_model_description(fmu_path)
    assert md.coSimulation.modelIdentifier == "OdinPlant" and md.modelName == "OdinPlant"
    v = {x.name: x for x in md.modelVariables}
    assert v["eta[1]"].causality == "output" and v["eta[1]"].initial == "calculated"
    assert v["thruster_health[3]"].start == "1.0" and v["F_max"].variability == "fixed"
    # Outputs depend on no input directly (the plant is not feedthrough).
    for u in md.outputs:
        assert u.dependencies == [], u.variable.name


def test_starts_at_the_scenario_pose(fmu_path):
    res = simulate_fmu(fmu_path, stop_time=DT, output=[f"eta[{i}]" for i in range(1, 7)])
    assert np.allclose([res[0][f"eta[{i}]"] for i in range(1, 7)], ETA0, atol=0, rtol=0)


def test_same_eta_as_the_rust_plant(fmu_run, tmp_path, debug_bins):
    res, t, f, h = fmu_run
    table = tmp_path / "inputs.csv"
    header = "t," + ",".join(f"F{i}" for i in range(1, 9)) + "," + ",".join(f"h{i}" for i in range(1, 9))
    np.savetxt(table, np.column_stack([t, f, h]), delimiter=",", header=header, comments="", fmt="%.17g")
    out = subprocess.run(
        [str(debug_bins.open_loop), str(table)],
        cwd=ROOT, check=True, capture_output=True, text=True, timeout=1800,
    ).stdout
    rust = np.loadtxt(out.splitlines()[1:], delimiter=",")
    assert rust.shape == (len(t), 7)
    assert len(res) == len(t)
    assert np.allclose(res["time"], rust[:, 0], rtol=0, atol=1e-9)
    for i in range(6):
        diff = np.max(np.abs(res[f"eta[{i + 1}]"] - rust[:, i + 1]))
        print(f"eta[{i + 1}]: FMU vs Rust {diff:.1e}")
        assert diff < 1e-9, f"eta[{i + 1}] differs by {diff}"


def test_agrees_with_an_independent_numpy_rk4(fmu_run):
    res, t, f, h = fmu_run
    eta, nu = ETA0.copy(), np.zeros(6)
    ref = [eta]
    for k in range(len(t) - 1):
        tau = E @ (np.clip(f[k], -100.0, 100.0) * h[k])
        for _ in range(2):
            eta, nu = rk4(eta, nu, tau, DT / 2)
        ref.append(eta)
    ref = np.array(ref)
    fmu = np.column_stack([res[f"eta[{i}]"] for i in range(1, 7)])
    pos = np.max(np.linalg.norm(fmu[:, :3] - ref[:, :3], axis=1))
    att = np.max(np.abs(fmu[:, 3:] - ref[:, 3:]))
    print(f"FMU vs numpy RK4: max position {pos:.3e} m, max attitude {att:.3e} rad")
    assert np.linalg.norm(ref[-1, :3] - ETA0[:3]) > 1.0, "the profile must move the vehicle"
    assert pos < 0.01, f"position differs by {pos} m"
    assert att < np.radians(0.5), f"attitude differs by {att} rad"
