"""OdinClosedLoop.fmu (FMI 2.0) and OdinClosedLoop3.fmu (FMI 3.0), the whole experiment in one FMU,
against odin-sim's own run of the same settings: `fmpy.simulate_fmu` over 300 s at the 0.01 s
step gives odin-sim's pose sample for sample (its CSV, written with round-trip decimals) and, at
the end, its Table 1 total input (summary.json's total_input_Ns), with no fault and with the
paper's case 2. The FMU steps the libraries in process where odin-sim drives the controller FMU
through its C ABI and computes Table 1 from the recorded samples: two programs, one answer.

The harbour (`scenario` 1, scenarios/harbour.toml built in) is checked the same way against
`odin-sim --scenario scenarios/harbour.toml --law 1`: over its 300 s with the wave filter
(`observer` 2) without the fault (FMI 2.0) and with it (FMI 3.0), and on the raw noisy readings
(`observer` 0) over 100 s.

Also: fmpy's validator and fmutool's check find nothing, and a refused parameter value fails the
simulation with a message that names the parameter.
"""
import csv
import json
import shutil
import subprocess
import sys
import pathlib

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

DURATION = 300.0
STEP = 0.01
SAMPLES = 30001
FAILS = {"thruster_fails[1]": True, "thruster_fails[5]": True}  # odin-sim's case 2, at 120 s


def _fmu(fmu_dir, name):
    path = fmu_dir / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo xtask fmu` first", pytrace=False)
    return str(path)


def _odin_sim(debug_bins, fmu_dir, out, *flags):
    """odin-sim's four runs (both cases, region and conventional control) with `flags`:
    {run name: (t, the CSV's eta and health columns, total_input_Ns)}."""
    r = subprocess.run([str(debug_bins.odin_sim), "--out", str(out), "--no-images", "--quiet", *flags,
                        "--fmu", str(fmu_dir / "OdinRegionController.fmu")],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    runs = {}
    for entry in json.loads((out / "summary.json").read_text()):
        name = pathlib.Path(entry["csv"]).stem
        with open(out / entry["csv"]) as f:
            rows = list(csv.DictReader(f))
        columns = lambda group, n: np.array([[float(row[f"{group}_{i}"]) for i in range(1, n + 1)] for row in rows])
        runs[name] = (np.array([float(row["t"]) for row in rows]), columns("eta", 6), columns("health", 8),
                      entry["total_input_Ns"])
    return runs


@pytest.fixture(scope="module")
def odin_sim_run(debug_bins, fmu_dir, tmp_path_factory):
    """odin-sim's four runs of 300 s with its defaults (the paper's experiment)."""
    out = tmp_path_factory.mktemp("odin_sim") / "out"
    return _odin_sim(debug_bins, fmu_dir, out, "--duration", str(DURATION))


SCENARIOS = pathlib.Path(__file__).resolve().parents[1] / "scenarios"
HARBOUR = ["--scenario", str(SCENARIOS / "harbour.toml"), "--law", "1"]
HARBOUR_DURATION = 300.0
RAW_DURATION = 100.0


@pytest.fixture(scope="module")
def odin_sim_harbour(debug_bins, fmu_dir, tmp_path_factory):
    """odin-sim's harbour under law 1 with the wave filter, its whole 300 s."""
    out = tmp_path_factory.mktemp("odin_sim_harbour") / "out"
    return _odin_sim(debug_bins, fmu_dir, out, *HARBOUR, "--observer", "wave_filter")


@pytest.fixture(scope="module")
def odin_sim_harbour_raw(debug_bins, fmu_dir, tmp_path_factory):
    """odin-sim's harbour under law 1 on the raw noisy readings (no observer), 100 s (its case 2
    given a fault within them, which odin-sim requires; only case 1 is compared)."""
    out = tmp_path_factory.mktemp("odin_sim_harbour_raw") / "out"
    return _odin_sim(debug_bins, fmu_dir, out, *HARBOUR, "--duration", str(RAW_DURATION), "--fault", "1@50")


def _simulate(path, start_values=None, stop_time=DURATION):
    names = [f"eta[{i}]" for i in range(1, 7)] + [f"thruster_health[{i}]" for i in range(1, 9)] + ["total_input"]
    three = path.endswith("3.fmu")
    output = ["eta", "thruster_health", "total_input"] if three else names
    r = simulate_fmu(path, stop_time=stop_time, output_interval=STEP, output=output,
                     start_values=start_values or {})
    if three:
        return r["time"], np.array(list(r["eta"])), np.array(list(r["thruster_health"])), r["total_input"]
    cols = lambda prefix, n: np.column_stack([r[f"{prefix}[{i}]"] for i in range(1, n + 1)])
    return r["time"], cols("eta", 6), cols("thruster_health", 8), r["total_input"]


def _fmi3_start_values(values):
    """The FMI 2.0 element names as FMI 3.0 arrays: {"thruster_fails": [8 values]}, the scalars as
    they are."""
    fails = [bool(values.get(f"thruster_fails[{i}]", False)) for i in range(1, 9)]
    scalars = {k: v for k, v in values.items() if not k.startswith("thruster_fails")}
    return {**scalars, "thruster_fails": fails} if any(fails) else scalars


def _assert_is_the_run(fmu_result, odin_sim_result, samples):
    """The FMU's pose at every sample is odin-sim's, the health exactly, the final total input
    summary.json's."""
    t, eta, health, total = fmu_result
    t_sim, eta_sim, health_sim, total_sim = odin_sim_result
    assert len(t) == len(t_sim) == samples
    np.testing.assert_allclose(t, t_sim, rtol=0, atol=1e-9)
    np.testing.assert_allclose(eta, eta_sim, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(health, health_sim)
    assert total[-1] == pytest.approx(total_sim, rel=1e-12)


@pytest.mark.parametrize("name", ["OdinClosedLoop", "OdinClosedLoop3"])
@pytest.mark.parametrize("case, start_values", [("no_fault", {}), ("fault", FAILS)])
def test_the_fmu_is_odin_sims_run(fmu_dir, odin_sim_run, name, case, start_values):
    path = _fmu(fmu_dir, name)
    if name.endswith("3"):
        start_values = _fmi3_start_values(start_values)
    t, eta, health, total = _simulate(path, start_values)
    t_sim, eta_sim, health_sim, total_sim = odin_sim_run[f"{case}_region"]
    assert len(t) == len(t_sim) == SAMPLES
    np.testing.assert_allclose(t, t_sim, rtol=0, atol=1e-9)
    np.testing.assert_allclose(eta, eta_sim, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(health, health_sim)
    assert total[-1] == pytest.approx(total_sim, rel=1e-6)
    # The running total grows with the samples: no sample is left out or counted twice.
    assert np.all(np.diff(total) > 0)
    if case == "fault":
        failed = t_sim >= 120.0
        assert failed.any() and np.all(health[failed][:, [0, 4]] == 0) and np.all(health[~failed] == 1)


@pytest.mark.parametrize("name, case, start_values", [("OdinClosedLoop", "no_fault", {}),
                                                     ("OdinClosedLoop3", "fault", FAILS)])
def test_the_harbour_with_the_wave_filter_is_odin_sims_run(fmu_dir, odin_sim_harbour, name, case, start_values):
    """scenario 1, observer 2, law 1: the harbour's seabed, piling, current, waves and noisy
    sensors, the controller given the observer's estimate, its region margin and law 1's sea
    tuning, as odin-sim couples them."""
    path = _fmu(fmu_dir, name)
    start_values = {"scenario": 1, "observer": 2, "law": 1, **start_values}
    if name.endswith("3"):
        start_values = _fmi3_start_values(start_values)
    result = _simulate(path, start_values, stop_time=HARBOUR_DURATION)
    _assert_is_the_run(result, odin_sim_harbour[f"{case}_region"], round(HARBOUR_DURATION / STEP) + 1)
    if case == "fault":
        t, _, health, _ = result
        assert np.all(health[t >= 120.0][:, [0, 4]] == 0) and np.all(health[t < 120.0] == 1)


def test_the_harbour_on_raw_readings_is_odin_sims_run(fmu_dir, odin_sim_harbour_raw):
    """scenario 1, observer 0: the controller acts on the noisy sensors' readings themselves."""
    result = _simulate(_fmu(fmu_dir, "OdinClosedLoop"), {"scenario": 1, "observer": 0, "law": 1},
                       stop_time=RAW_DURATION)
    _assert_is_the_run(result, odin_sim_harbour_raw["no_fault_region"], round(RAW_DURATION / STEP) + 1)


COARSE_DURATION = 30.0


@pytest.fixture(scope="module")
def odin_sim_coarse(debug_bins, fmu_dir, tmp_path_factory):
    """odin-sim's scenarios/coarse_plant.toml (a 0.005 s rapier sub-step), 30 s."""
    out = tmp_path_factory.mktemp("odin_sim_coarse") / "out"
    return _odin_sim(debug_bins, fmu_dir, out, "--scenario", str(SCENARIOS / "coarse_plant.toml"),
                     "--duration", str(COARSE_DURATION), "--fault", "1@10")


def test_the_coarse_plant_is_odin_sims_run(fmu_dir, odin_sim_coarse):
    """scenario 2: the plant steps at the file's 0.005 s, the pose is odin-sim's."""
    result = _simulate(_fmu(fmu_dir, "OdinClosedLoop"), {"scenario": 2}, stop_time=COARSE_DURATION)
    _assert_is_the_run(result, odin_sim_coarse["no_fault_region"], round(COARSE_DURATION / STEP) + 1)


def test_the_harbour_is_not_the_calm_default(fmu_dir, odin_sim_harbour):
    """The scenario switch changes the run: without it, the same law and observer in calm water
    give another pose (so the tests above cannot pass on the default scenario)."""
    _, eta, _, _ = _simulate(_fmu(fmu_dir, "OdinClosedLoop"), {"observer": 2, "law": 1}, stop_time=10.0)
    _, eta_sim, _, _ = odin_sim_harbour["no_fault_region"]
    assert np.abs(eta - eta_sim[: len(eta)]).max() > 1e-3


# fmpy's simulate_fmu raises on a refused start value without freeing the instance, and the
# logger it was given is collected while fmpy's logging proxy still holds it: a later FMU in the
# same process that logs then calls a dead callback (seen as a segfault in another test file's
# fmi2GetReal). So a refused run runs in a Python of its own, which the leak dies with.
_REFUSED_RUN = """
import json, sys
from fmpy import simulate_fmu
messages = []
logger = lambda *args: messages.append(" ".join(a.decode() if isinstance(a, bytes) else str(a) for a in args))
try:
    simulate_fmu(sys.argv[1], stop_time=1.0, output_interval=0.01, start_values=json.loads(sys.argv[2]),
                 logger=logger, debug_logging=True)
except Exception:
    print(json.dumps({"raised": True, "messages": messages}))
else:
    print(json.dumps({"raised": False, "messages": messages}))
"""


def _refused_run_messages(path, start_values):
    """The log of a simulate_fmu run with `start_values`, which must raise."""
    r = subprocess.run([sys.executable, "-c", _REFUSED_RUN, path, json.dumps(start_values)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["raised"], f"{start_values} was accepted: {out['messages']}"
    return out["messages"]


@pytest.mark.parametrize("name", ["OdinClosedLoop", "OdinClosedLoop3"])
@pytest.mark.parametrize("variable, value", [("scenario", 9), ("observer", 5)])
def test_a_refused_scenario_or_observer_names_it(fmu_dir, name, variable, value):
    messages = _refused_run_messages(_fmu(fmu_dir, name), {variable: value})
    refusals = [m for m in messages if "logStatusError" in m and f"({variable})" in m and str(value) in m]
    assert len(refusals) == 1, messages


def test_conventional_tracking_is_kappa_r_0_001(fmu_dir, odin_sim_run):
    t, eta, _, total = _simulate(_fmu(fmu_dir, "OdinClosedLoop"), {"kappa_r": 0.001})
    _, eta_sim, _, total_sim = odin_sim_run["no_fault_conventional"]
    np.testing.assert_allclose(eta, eta_sim, rtol=0, atol=1e-9)
    assert total[-1] == pytest.approx(total_sim, rel=1e-6)


@pytest.mark.parametrize("name", ["OdinClosedLoop", "OdinClosedLoop3"])
def test_a_refused_law_fails_the_simulation_naming_law(fmu_dir, name):
    messages = _refused_run_messages(_fmu(fmu_dir, name), {"law": 7})
    # The shell refuses it against the description's range before the model sees it.
    refusals = [m for m in messages if "logStatusError" in m and "(law)" in m and "7" in m]
    assert len(refusals) == 1, messages


@pytest.mark.parametrize("name", ["OdinClosedLoop", "OdinClosedLoop3"])
def test_validate_fmu_finds_nothing(fmu_dir, name):
    assert validate_fmu(_fmu(fmu_dir, name)) == []


@pytest.mark.parametrize("name", ["OdinClosedLoop", "OdinClosedLoop3"])
def test_fmutool_check_passes(fmu_dir, name, tmp_path):
    exe = shutil.which("fmutool", path=str(pathlib.Path(sys.executable).parent))
    if exe is None:
        pytest.fail("fmutool is missing: pip install -r tests/requirements.txt", pytrace=False)
    r = subprocess.run([exe, "-input", _fmu(fmu_dir, name), "-check"], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300)
    out = r.stdout + r.stderr
    assert r.returncode == 0 and "ERROR" not in out and "No semantic error" in out, out


def test_a_saved_state_goes_on_as_the_run_did(fmu_dir):
    """fmi2GetFMUstate / fmi2SetFMUstate: stepping on from a restored state repeats the steps taken
    from it the first time, bit for bit (the state is a clone of the loop)."""
    path = _fmu(fmu_dir, "OdinClosedLoop")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    watched = [vr[f"eta[{i}]"] for i in range(1, 7)] + [vr["total_input"]]
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="state")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setBoolean([vr["thruster_fails[2]"]], [True])
    fmu.setReal([vr["fault_time"]], [1.5])
    fmu.exitInitializationMode()

    def walk():
        """From t = 1 s to 2 s in four steps (the fault at 1.5 s among them): the pose and the total."""
        for k in range(4):
            fmu.doStep(1.0 + 0.25 * k, 0.25)
        return fmu.getReal(watched)

    fmu.doStep(0.0, 1.0)
    saved = fmu.getFMUstate()
    at_save = fmu.getReal(watched)
    first = walk()
    assert first != at_save
    fmu.setFMUstate(saved)
    assert fmu.getReal(watched) == at_save
    assert walk() == first
    fmu.freeFMUstate(saved)
    fmu.terminate()
    fmu.freeInstance()
