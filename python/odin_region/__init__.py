"""The ODIN region controller for Python users: the FMUs, the SSP and `odin-sim` from the wheel
(scripts/wheel.sh builds it).

    from odin_region import fmu_path, ssp_path, run
    fmu_path("controller")         # OdinRegionController.fmu (fmi=3: OdinRegionController3.fmu)
    fmu_path("closed_loop")        # OdinClosedLoop.fmu: the whole experiment, no master loop needed
    summary, runs = run("out", "--duration", "60")   # odin-sim --format parquet, as DataFrames

`python -m odin_region.rerun OUT` writes a finished run folder as a Rerun recording, OUT/run.rrd
(the extra 'rerun'; odin_region/rerun.py).

The Dask campaign runner is the wheel's second top-level package, under its own name:
`import odin_campaign`, `python -m odin_campaign FILE`.
"""
import importlib
import importlib.metadata
import json
import os
import pathlib
import shutil
import subprocess
import sysconfig

__all__ = ["fmu_path", "ssp_path", "odin_sim_path", "run"]

_HERE = pathlib.Path(__file__).resolve().parent
_FMU_DIR = _HERE / "fmu"
# fmu_path's names and the FMUs' file stems (`cargo xtask fmu`): FMI 3.0 adds a 3.
_FMUS = {"controller": "OdinRegionController", "plant": "OdinPlant", "navigation": "OdinNavigation",
         "closed_loop": "OdinClosedLoop"}
_FMI_SUFFIX = {2: "", 3: "3"}
# run() owns these flags: it reads what they produce.
_RUN_OWNS = ("--format", "--out")
_EXTRAS_HINT = {extra: f"pip install 'odin_region[{extra}]'" for extra in ("pandas", "rerun")}
# summary.json's key for the run file of each format odin-sim writes.
_RUN_FORMATS = ("csv", "parquet")


def _packaged(path: pathlib.Path) -> str:
    """`path` as a str: fmpy's FMU2Slave takes the path as its instance name too, which must be a str."""
    if not path.is_file():
        raise FileNotFoundError(f"{path} is not in this installation of odin_region: install the wheel that "
                                "scripts/wheel.sh builds (it copies target/fmu into the package)")
    return str(path)


def fmu_path(name: str, fmi: int = 2) -> str:
    """The packaged FMU `name` ("controller", "plant", "navigation" or "closed_loop", the plant under
    the controller on the paper's path in one FMU) for FMI 2.0 (fmi=2) or 3.0 (fmi=3)."""
    if name not in _FMUS:
        raise ValueError(f"name must be one of {', '.join(map(repr, _FMUS))}, got {name!r}")
    # bool is an int (True == 1, and a 2.0 would match 2): only the ints 2 and 3 name a version.
    if type(fmi) is not int or fmi not in _FMI_SUFFIX:
        raise ValueError(f"fmi must be one of {', '.join(map(str, _FMI_SUFFIX))}, got {fmi!r}")
    return _packaged(_FMU_DIR / f"{_FMUS[name]}{_FMI_SUFFIX[fmi]}.fmu")


def ssp_path() -> str:
    """The packaged SSP 1.0 system of both FMI 2.0 FMUs (OdinClosedLoop.ssp, for libcosim or Ecos)."""
    return _packaged(_FMU_DIR / "OdinClosedLoop.ssp")


def odin_sim_path() -> pathlib.Path:
    """The wheel's `odin-sim` program: in the scripts folder of wherever the wheel was installed
    (the distribution's file list knows it, also for --user or --target installs)."""
    try:
        files = importlib.metadata.distribution("odin_region").files or []
    except importlib.metadata.PackageNotFoundError:
        files = []
    for f in files:
        if f.name in ("odin-sim", "odin-sim.exe"):
            return pathlib.Path(f.locate()).resolve()
    found = shutil.which("odin-sim", path=sysconfig.get_path("scripts"))
    if found is None:
        raise FileNotFoundError("odin-sim is not installed with odin_region: install the wheel that scripts/wheel.sh builds")
    return pathlib.Path(found)


def _extra(extra: str, user: str, provides: str, *modules: str):
    """The first of `modules`, imported with the others. They are imported only when `user` (the
    part of odin_region that needs them) runs, so that the package works without its extras; when
    one is missing, the ImportError says which extra to install."""
    try:
        imported = [importlib.import_module(m) for m in modules]
    except ImportError as e:
        hint = _EXTRAS_HINT[extra]
        raise ImportError(f"odin_region.{user} needs the extra '{extra}' ({provides}): {hint} ({e})") from e
    return imported[0]


def _records(out: pathlib.Path) -> list:
    """summary.json's run entries of the finished run folder `out`. Refused, naming the file: no
    summary.json, one that is not a JSON list, a manifest.json that does not say complete (odin-sim
    marks the folder incomplete while it writes it)."""
    summary = out / "summary.json"
    if not summary.is_file():
        raise FileNotFoundError(f"{summary} does not exist: {out} is not a finished odin-sim run folder")
    manifest = out / "manifest.json"
    if manifest.is_file() and json.loads(manifest.read_text()).get("complete") is not True:
        raise ValueError(f"{manifest} does not say complete: odin-sim has not finished writing {out}")
    records = json.loads(summary.read_text())
    if not isinstance(records, list):
        raise ValueError(f"{summary}: expected a JSON list of runs, got {type(records).__name__}")
    return records


def _run_file(out: pathlib.Path, record, k: int) -> str:
    """The run file entry `k` of summary.json names (its `csv` or `parquet`): a plain file name
    of the folder, since summary.json's names are data, not paths to follow."""
    names = [record[f] for f in _RUN_FORMATS if isinstance(record, dict) and isinstance(record.get(f), str)]
    if len(names) != 1 or pathlib.Path(names[0]).name != names[0] or names[0] in ("", ".", ".."):
        raise ValueError(f"{out / 'summary.json'}: entry [{k}] must name one run file of the folder "
                         f"(its {' or '.join(_RUN_FORMATS)}), got {names or record!r}")
    return names[0]


def run(out, *args):
    """Runs the packaged `odin-sim` with `--format parquet --out OUT` and `args` (its other flags,
    e.g. "--duration", "60"), with the packaged controller FMU unless `--fmu` or
    ODIN_CONTROLLER_FMU says otherwise. Returns (summary, runs): summary.json as a DataFrame, one
    row per run, and {run name: DataFrame of its Parquet file}, the names as summary.json's
    (`no_fault_region`, ...)."""
    # pyarrow is pandas.read_parquet's engine.
    pandas = _extra("pandas", "run", "pandas and pyarrow", "pandas", "pyarrow")
    args = [str(a) for a in args]
    for flag in _RUN_OWNS:
        if any(a == flag or a.startswith(flag + "=") for a in args):
            raise ValueError(f"args must not contain {flag}: run() sets --format parquet and --out itself")
    out = pathlib.Path(out)
    env = dict(os.environ)
    env.setdefault("ODIN_CONTROLLER_FMU", fmu_path("controller"))
    cmd = [str(odin_sim_path()), "--format", "parquet", "--out", str(out), *args]
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"odin-sim exited with status {p.returncode}: {p.stderr.strip()}")
    records = _records(out)
    files = [_run_file(out, r, k) for k, r in enumerate(records)]
    runs = {pathlib.Path(f).stem: pandas.read_parquet(out / f) for f in files}
    return pandas.DataFrame.from_records(records), runs
