"""The ocean axes of campaign files (campaign/src/ocean.rs, docs/campaigns.md "The ocean") in
the Dask runner: its tasks carry each run's ocean in the plan, so the native engine's rows are
the local runner's rows as text, ocean columns included; the Python row formatting gives the same
ocean cells; the fmpy engine, which sets no ocean on the plant FMU, fails an ocean run naming the
engine to use instead of running it in a calm sea."""
import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu"

# calm (ideal sensors: one run whatever the seed) and the harbour with two sensor seeds, 10 s.
OCEAN = """duration = 10.0
metrics = ["total_input_Ns", "rms_error_m", "max_abs_force_N"]
[faults]
sets = ["none"]
[parameters]
law = [1]
ocean = ["calm", "{harbour}"]
sensor_seed = [1, 2]
"""


@pytest.fixture(scope="module")
def built(debug_bins):
    return debug_bins.campaign


def csv_lines(path):
    lines = pathlib.Path(path).read_text().splitlines()
    return lines[0], {line.split(",", 1)[0]: line.rsplit(",", 1)[0] for line in lines[1:]}


def test_dask_native_rows_are_the_local_rows_with_the_ocean_and_fmpy_refuses_an_ocean(built, tmp_path):
    from distributed import Client, LocalCluster
    from odin_campaign import cli, plan, results
    campaign = tmp_path / "ocean.toml"
    campaign.write_text(OCEAN.format(harbour=ROOT / "scenarios" / "harbour.toml"))
    subprocess.run([*built, str(campaign), "--out", str(tmp_path / "local"), "--quiet", "--fmu",
                    str(FMU / "OdinRegionController.fmu")], check=True, cwd=ROOT)
    p = plan.load(campaign)
    assert p["ocean"] is True and len(p["runs"]) == 3
    # The plan carries the tables: a worker needs no file.
    seeds = sorted(r["ocean"]["tables"].get("sensor_seed", 0) for r in p["runs"])
    assert seeds == [0, 1, 2]
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        for engine in cli.ENGINES:
            cli.execute(p, tmp_path / engine, client, FMU / "OdinPlant.fmu", FMU / "OdinRegionController.fmu",
                        engine=engine, per_task=1 if engine == "native" else None)
    head, local = csv_lines(tmp_path / "local" / "results.csv")
    assert head.split(",")[12:21] == ["ocean", "sensors", "sensor_seed", "wave_height_m", "wave_period_s",
                                      "wave_seed", "current_sigma_mps", "current_seed", "observer"]
    assert head.split(",") == results.header(p)
    h, native = csv_lines(tmp_path / "native" / "results.csv")
    assert h == head and native == local
    # The rows say which ocean each run had; the two seeds give two different runs.
    with open(tmp_path / "local" / "results.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    harbour = [r for r in rows if r["ocean"] != "calm"]
    assert sorted(r["sensor_seed"] for r in harbour) == ["1", "2"]
    assert {(r["sensors"], r["wave_height_m"], r["wave_period_s"], r["wave_seed"], r["current_sigma_mps"],
             r["current_seed"]) for r in harbour} == {("noisy", "0.3", "4", "3", "0.03", "2")}
    assert harbour[0]["total_input_Ns"] != harbour[1]["total_input_Ns"]
    calm = [r for r in rows if r["ocean"] == "calm"]
    assert [(r["sensors"], r["sensor_seed"], r["wave_height_m"], r["wave_seed"]) for r in calm] == [("ideal", "", "0", "")]
    # Python's own row formatting (a failed row's, native.py) makes the same cells.
    by_id = {r["id"]: r for r in p["runs"]}
    for rid, line in local.items():
        cells = next(csv.reader([line]))
        assert results.row(by_id[rid], p["metrics"], None, 0.0, error="x")[:20] == cells[:20]
    # fmpy: the calm run runs (the same row), the harbour runs fail saying why.
    _, fmpy = csv_lines(tmp_path / "fmpy" / "results.csv")
    calm_id = calm[0]["id"]
    assert fmpy[calm_id] == local[calm_id]
    for r in harbour:
        assert "the fmpy engine does not model the ocean" in fmpy[r["id"]] and "use --engine native" in fmpy[r["id"]]


def test_a_bad_ocean_is_refused_by_both_runners_with_line_and_key(built, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text('duration = 10\n[faults]\nsets = ["none"]\n[parameters]\nocean = ["calm",\n  "nowhere.toml"]\n')
    for cmd in ([*built, str(f), "--out", str(tmp_path / "a")],
                [sys.executable, "-m", "odin_campaign", str(f), "--out", str(tmp_path / "b")]):
        r = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT,
                           env=dict(os.environ, ODIN_SIM=built[0]))
        assert r.returncode != 0
        assert "bad.toml:6: key `parameters.ocean`" in r.stderr and "nowhere.toml not found" in r.stderr, r.stderr
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()
    # The plan of a campaign without ocean axes has no "ocean" key (its plan.json is unchanged).
    out = subprocess.run([*built, str(ROOT / "campaigns" / "smoke.toml"), "--plan"], capture_output=True, text=True,
                         check=True).stdout
    p = json.loads(out)
    assert "ocean" not in p and all("ocean" not in r for r in p["runs"])
