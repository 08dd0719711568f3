"""The Python wheel (scripts/wheel.sh, wheel/pyproject.toml), built now and installed with its
`pandas` extra into a fresh venv (no system site-packages): its console `odin-sim`, the packaged
FMUs in an fmpy loop against the repository's FMUs and against odin-sim's own run, and
`odin_region.run` against the repository's `odin-sim` CSVs, bit for bit.

The wheel is built by every session (the test must see the sources of now), from the test profile
(`scripts/wheel.sh --profile dev --strip`: maturin's `cargo rustc` of odin-sim reuses what
`cargo test --workspace` built, so a fresh machine pays no release build). Measured on 2 cores:
scripts/wheel.sh 15.6 s, the venv and pip (fmpy, pandas, pyarrow from PyPI) 23.6 s, 8 tests in 49 s.
"""
import importlib.util
import json
import os
import pathlib
import re
import subprocess
import sys
import time
import tomllib
import zipfile
from types import SimpleNamespace

import numpy as np
import pytest

from test_law1 import _readme_loop, _run_readme

ROOT = pathlib.Path(__file__).resolve().parents[1]
# The wheel is built from the test profile (scripts/wheel.sh --profile dev): the odin-sim that
# `cargo test --workspace` and conftest's build leave, so the suite pays no release build.
ODIN_SIM = ROOT / "target" / "debug" / "odin-sim"
WHEEL_ARGS = ["--profile", "dev", "--strip"]
FMUS = {("controller", 2): "OdinRegionController.fmu", ("controller", 3): "OdinRegionController3.fmu",
        ("plant", 2): "OdinPlant.fmu", ("plant", 3): "OdinPlant3.fmu",
        ("navigation", 2): "OdinNavigation.fmu", ("navigation", 3): "OdinNavigation3.fmu",
        ("closed_loop", 2): "OdinClosedLoop.fmu", ("closed_loop", 3): "OdinClosedLoop3.fmu"}
LOOP_DURATION = 60.0
# odin-sim refuses case 2's default faults (at 120 s) in a shorter run: they are given.
RUN_FLAGS = ["--duration", "4", "--fault", "1@2", "--fault", "5@2", "--no-images", "--quiet"]


def _load(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


lockstep = _load("fmpy_lockstep", ROOT / "examples" / "fmpy_lockstep.py")


@pytest.fixture(scope="module")
def wheel():
    started_wall, started = time.time(), time.perf_counter()
    r = subprocess.run(["scripts/wheel.sh", *WHEEL_ARGS], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    print(f"\nscripts/wheel.sh: {time.perf_counter() - started:.1f} s")
    wheels = sorted((ROOT / "target" / "wheels").glob("odin_region-*.whl"))
    assert len(wheels) == 1, wheels
    assert wheels[0].stat().st_mtime >= started_wall - 1, "the wheel was not written by this build"
    return SimpleNamespace(path=wheels[0], log=r.stdout)


@pytest.fixture(scope="module")
def venv(tmp_path_factory, wheel):
    folder = tmp_path_factory.mktemp("wheel-venv")
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "venv", str(folder / "venv")], check=True)
    python = folder / "venv" / "bin" / "python"
    r = subprocess.run([str(python), "-m", "pip", "install", "-q", "--disable-pip-version-check", f"{wheel.path}[pandas]"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    print(f"\nvenv + pip install of the wheel with [pandas]: {time.perf_counter() - started:.1f} s")
    return SimpleNamespace(python=python, bin=python.parent, work=folder)


def in_venv(venv, code):
    """`code` in the venv's Python, outside the repository (so nothing of it is importable) and
    without ODIN_CONTROLLER_FMU (so odin_region.run uses the packaged FMU); returns its stdout."""
    env = {k: v for k, v in os.environ.items() if k not in ("ODIN_CONTROLLER_FMU", "PYTHONPATH", "VIRTUAL_ENV")}
    r = subprocess.run([str(venv.python), "-c", code], cwd=venv.work, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def repo_odin_sim(out, *flags):
    if not ODIN_SIM.exists():
        pytest.fail(f"{ODIN_SIM} is missing: `cargo build --workspace --bins` builds it", pytrace=False)
    subprocess.run([str(ODIN_SIM), "--out", str(out), *flags], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def fmu_platforms(path):
    names = zipfile.ZipFile(path).namelist()
    return sorted({n.split("/")[1] for n in names if n.startswith("binaries/") and n.count("/") >= 2})


def test_the_wheel_holds_odin_sim_the_fmus_the_ssp_and_both_packages(wheel):
    version = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]
    assert wheel.path.name.startswith(f"odin_region-{version}-"), wheel.path.name
    with zipfile.ZipFile(wheel.path) as z:
        names = set(z.namelist())
        assert f"odin_region-{version}.data/scripts/odin-sim" in names
        assert {"odin_region/__init__.py", "odin_campaign/__init__.py", "odin_campaign/schema.json"} <= names
        assert not any("__pycache__" in n for n in names)
        for file in [*FMUS.values(), "OdinClosedLoop.ssp"]:
            assert z.read(f"odin_region/fmu/{file}") == (ROOT / "target" / "fmu" / file).read_bytes(), file
    # The script names the platforms each FMU carries, as their binaries/ folders say.
    for file in FMUS.values():
        assert f"wheel:   {file}: {', '.join(fmu_platforms(ROOT / 'target' / 'fmu' / file))}\n" in wheel.log, wheel.log


def test_the_console_odin_sim_runs_from_the_venv(venv):
    r = subprocess.run([str(venv.bin / "odin-sim"), "--help"], capture_output=True, text=True, cwd=venv.work)
    assert r.returncode == 0, r.stderr
    assert "--format" in r.stdout and "--duration" in r.stdout


def test_the_console_odin_sim_finds_its_packaged_controller_fmu_from_any_folder(venv, tmp_path):
    # No target/fmu here and no ODIN_CONTROLLER_FMU: the installed odin-sim loads the FMU the wheel
    # put in its environment, and its run is the repository's odin-sim's run.
    env = {k: v for k, v in os.environ.items() if k not in ("ODIN_CONTROLLER_FMU", "PYTHONPATH", "VIRTUAL_ENV")}
    flags = ["--duration", "5", "--fault", "1@2", "--no-images", "--quiet"]
    r = subprocess.run([str(venv.bin / "odin-sim"), *flags, "--out", str(tmp_path / "w")],
                       capture_output=True, text=True, cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    repo_odin_sim(tmp_path / "r", *flags)
    for run in ("no_fault_region", "fault_conventional"):
        assert (tmp_path / "w" / f"{run}.csv").read_bytes() == (tmp_path / "r" / f"{run}.csv").read_bytes(), run


def test_fmu_path_and_ssp_path_are_the_packaged_files_and_bad_arguments_are_named(venv):
    paths = json.loads(in_venv(venv, f"""
import json, odin_region
print(json.dumps({{"fmus": {{f"{{n}} {{v}}": odin_region.fmu_path(n, v) for n, v in {list(FMUS)!r}}}, "ssp": odin_region.ssp_path()}}))
"""))
    site = str(venv.work / "venv")
    for (name, fmi), file in FMUS.items():
        path = pathlib.Path(paths["fmus"][f"{name} {fmi}"])
        assert str(path).startswith(site) and path.name == file
        assert path.read_bytes() == (ROOT / "target" / "fmu" / file).read_bytes()
    assert pathlib.Path(paths["ssp"]).read_bytes() == (ROOT / "target" / "fmu" / "OdinClosedLoop.ssp").read_bytes()
    errors = in_venv(venv, """
import odin_region
for args in (("thruster",), ("plant", 4), ("plant", True), ("plant", 2.0)):
    try:
        odin_region.fmu_path(*args)
        print("accepted", args)
    except ValueError as e:
        print(e)
""").splitlines()
    assert errors[0] == "name must be one of 'controller', 'plant', 'navigation', 'closed_loop', got 'thruster'", errors
    assert errors[1:] == ["fmi must be one of 2, 3, got 4", "fmi must be one of 2, 3, got True", "fmi must be one of 2, 3, got 2.0"], errors


def _wheel_rows(venv, out):
    """examples/fmpy_lockstep.py with the packaged FMUs, in the venv: every column of every sample."""
    in_venv(venv, f"""
import importlib.util, json, odin_region
spec = importlib.util.spec_from_file_location("lockstep", {str(ROOT / "examples" / "fmpy_lockstep.py")!r})
lockstep = importlib.util.module_from_spec(spec); spec.loader.exec_module(lockstep)
rows, _ = lockstep.run(odin_region.fmu_path("plant"), odin_region.fmu_path("controller"), "no_fault", 0.25, {LOOP_DURATION})
open({str(out)!r}, "w").write(json.dumps(rows))
""")
    return np.array(json.loads(out.read_text()), dtype=float)  # repr round trip: the same doubles


def test_the_lockstep_loop_with_the_packaged_fmus_is_the_repos_and_odin_sims_no_fault_region_run(venv, tmp_path):
    wheel_rows = _wheel_rows(venv, tmp_path / "rows.json")
    repo_rows, _ = lockstep.run(ROOT / "target" / "fmu" / "OdinPlant.fmu", ROOT / "target" / "fmu" / "OdinRegionController.fmu",
                                "no_fault", 0.25, LOOP_DURATION)
    assert wheel_rows.shape == (round(LOOP_DURATION / 0.01) + 1, len(lockstep.HEADER))
    assert np.array_equal(wheel_rows, np.array(repo_rows, dtype=float)), "the same FMU files, the same bits"
    # And odin-sim's own run (its Rust master and in-process plant), as test_system_cosim shows for 300 s.
    repo_odin_sim(tmp_path / "sim", "--duration", str(LOOP_DURATION), "--fault", "1@30", "--no-images", "--quiet")
    sim = read_csv(tmp_path / "sim" / "no_fault_region.csv")
    assert list(sim) == lockstep.HEADER
    for i, name in enumerate(lockstep.HEADER):
        assert np.array_equal(wheel_rows[:, i], sim[name]), f"{name}: max diff {np.abs(wheel_rows[:, i] - sim[name]).max():.3g}"


def test_the_readmes_fmpy_loop_with_fmu_path_prints_what_it_prints_with_target_fmu(venv, repo_root, plant_fmu, controller_fmu):
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## From Python"):text.index("## The two commands")]
    snippet = [b for b in re.findall(r"```python\n(.*?)```", section, re.S) if "fmu_path(" in b][0]
    loop = _readme_loop(repo_root)
    line = re.search(r'^plant, ctrl = load\("target/fmu/[^\n]*$', loop, re.M).group(0)
    # Run outside the repository: a target/fmu path left in the code would not be found.
    printed = in_venv(venv, loop.replace(line, snippet)).splitlines()
    header, rows = _run_readme(repo_root, loop)
    assert printed[0] == header and [p.split() for p in printed[1:]] == rows and len(rows) == 7, (printed, rows)


def test_run_returns_summary_and_runs_equal_to_the_repos_odin_sim_csvs(venv, tmp_path):
    out = in_venv(venv, f"""
import json, pathlib, odin_region
summary, runs = odin_region.run({str(tmp_path / "wheel")!r}, *{RUN_FLAGS!r})
print(json.dumps({{"summary": summary[["case", "controller", "total_input_Ns"]].values.tolist(),
                  "runs": {{name: {{c: df[c].tolist() for c in df.columns}} for name, df in runs.items()}},
                  "files": sorted(p.name for p in pathlib.Path({str(tmp_path / "wheel")!r}).iterdir())}}))
""")
    got = json.loads(out)
    repo_odin_sim(tmp_path / "repo", *RUN_FLAGS)
    summary = json.loads((tmp_path / "repo" / "summary.json").read_text())
    names = [f"{s['case']}_{s['controller']}" for s in summary]
    assert got["summary"] == [[s["case"], s["controller"], s["total_input_Ns"]] for s in summary]
    assert sorted(got["runs"]) == sorted(names) and len(names) == 4
    assert not any(f.endswith(".csv") for f in got["files"]), got["files"]
    for name in names:
        csv = read_csv(tmp_path / "repo" / f"{name}.csv")
        assert list(got["runs"][name]) == list(csv), name
        assert np.array_equal(np.array(got["runs"][name]["eta_1"]), csv["eta_1"]), name
        for column, values in csv.items():
            assert np.array_equal(np.array(got["runs"][name][column]), values), (name, column)


def test_run_names_the_missing_extra_and_the_flags_it_owns(venv, tmp_path):
    printed = in_venv(venv, f"""
import sys
sys.modules["pandas"] = None   # as if installed without the [pandas] extra
import odin_region
try:
    odin_region.run({str(tmp_path)!r}, "--duration", "4")
except ImportError as e:
    print(e)
del sys.modules["pandas"]
for flag in (["--format", "csv"], ["--out=elsewhere"]):
    try:
        odin_region.run({str(tmp_path)!r}, *flag)
    except ValueError as e:
        print(e)
""").splitlines()
    assert "pip install 'odin_region[pandas]'" in printed[0] and "extra 'pandas'" in printed[0], printed
    assert printed[1:] == ["args must not contain --format: run() sets --format parquet and --out itself",
                           "args must not contain --out: run() sets --format parquet and --out itself"], printed
    assert not list(tmp_path.iterdir()), "nothing ran"


def test_the_campaign_runner_is_importable_under_its_own_name(venv):
    where = in_venv(venv, "import odin_campaign, odin_campaign.schema; print(odin_campaign.__file__)").strip()
    assert where.startswith(str(venv.work / "venv")), where
    r = subprocess.run([str(venv.python), "-m", "odin_campaign", "--help"], capture_output=True, text=True, cwd=venv.work)
    assert r.returncode == 0 and "--engine" in r.stdout, r.stderr
