"""Shards of a campaign (campaign/src/shard.rs, docs/campaigns.md "Shards and job arrays"):
`odin-sim campaign FILE --shard I/N` runs slice I of N into OUT/shard-I-of-N, and
`odin-sim campaign merge DIR... --out DIR` joins the N folders into the unsharded campaign's
results.csv (the same rows in the same order, wall times aside) and plan.json; mixed plans,
missing, repeated or incomplete shards are refused naming the folder, and nothing is merged."""
import json
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
CONTROLLER = ROOT / "target" / "fmu" / "OdinRegionController.fmu"

# 2 fault cases x 3 oceans (calm, the harbour with two sensor seeds) = 6 runs of 10 s; in 3 shards
# of 2 the second holds oceans 2 and 0 of the plan (its own 0 and 1): the merge re-indexes them.
CAMPAIGN = """duration = {duration}
metrics = ["total_input_Ns", "rms_error_m", "max_abs_force_N"]
[faults]
sets = ["none", "1"]
times = [5.0]
[parameters]
ocean = ["calm", "{harbour}"]
sensor_seed = [1, 2]
"""


@pytest.fixture(scope="module")
def odin(debug_bins):
    def run(*args, check=True):
        r = subprocess.run([str(debug_bins.odin_sim), "campaign", *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        if check:
            assert r.returncode == 0, r.stderr
        return r
    return run


def write(path, duration):
    path.write_text(CAMPAIGN.format(duration=duration, harbour=ROOT / "scenarios" / "harbour.toml"))
    return path


def without_wall_time(path):
    # wall_time_s, the last column, is how long each run took: it differs between any two runs.
    return [line.rsplit(",", 1)[0] for line in path.read_text().splitlines()]


@pytest.fixture(scope="module")
def shards(odin, tmp_path_factory):
    d = tmp_path_factory.mktemp("shards")
    f = write(d / "c.toml", 10.0)
    # One thread: the rows of the unsharded run are in plan order.
    odin(f, "--out", d / "whole", "--threads", "1", "--quiet", "--fmu", CONTROLLER)
    for i in (1, 2, 3):
        odin(f, "--out", d / "out", "--shard", f"{i}/3", "--quiet", "--fmu", CONTROLLER)
    return d, f, [d / "out" / f"shard-{i}-of-3" for i in (1, 2, 3)]


def test_three_shards_merged_are_the_unsharded_campaign(odin, shards):
    d, f, dirs = shards
    for i, s in enumerate(dirs, 1):
        shard = json.loads((s / "plan.json").read_text())["shard"]
        assert (shard["index"], shard["count"], shard["plan_runs"], shard["first_run"]) == (i, 3, 6, 2 * (i - 1))
    second = json.loads((dirs[1] / "plan.json").read_text())
    assert len(second["oceans"]) == 2 and [r["ocean"] for r in second["runs"]] == [0, 1]
    # Given in any order.
    r = odin("merge", dirs[2], dirs[0], dirs[1], "--out", d / "merged")
    assert "merged 3 shards, 6 runs" in r.stdout and "every run ok" in r.stdout, r.stdout
    whole, merged = d / "whole" / "results.csv", d / "merged" / "results.csv"
    assert without_wall_time(merged) == without_wall_time(whole)
    assert len(without_wall_time(merged)) == 7
    # Byte for byte: the merge copies each shard's rows as they were written.
    shard_rows = {line.split(",", 1)[0]: line for s in dirs for line in (s / "results.csv").read_text().splitlines()[1:]}
    assert [shard_rows[line.split(",", 1)[0]] for line in merged.read_text().splitlines()[1:]] == merged.read_text().splitlines()[1:]
    # The whole plan: the unsharded plan.json's content (the oceans once, the runs' indexes).
    assert json.loads((d / "merged" / "plan.json").read_text()) == json.loads((d / "whole" / "plan.json").read_text())
    # A merged folder is the campaign's folder: --resume finds every run done.
    r = odin(f, "--out", d / "merged", "--resume", "--quiet", "--fmu", CONTROLLER)
    assert "6 runs: 0 ran" in r.stdout, r.stdout


def refused(odin, out, *dirs):
    r = odin("merge", *dirs, "--out", out, check=False)
    assert r.returncode == 1, r.stdout + r.stderr
    assert not (out / "results.csv").exists(), "a refused merge writes nothing"
    return r.stderr


def test_mixed_plans_are_refused_naming_the_folder(odin, shards, tmp_path):
    d, _, dirs = shards
    other = write(tmp_path / "other.toml", 5.0)
    odin(other, "--out", tmp_path / "o", "--shard", "2/3", "--quiet", "--fmu", CONTROLLER)
    foreign = tmp_path / "o" / "shard-2-of-3"
    e = refused(odin, tmp_path / "m", dirs[0], foreign, dirs[2])
    assert str(foreign) in e and "not shards of one campaign" in e, e


def test_missing_repeated_and_incomplete_shards_are_refused(odin, shards, tmp_path):
    d, _, dirs = shards
    e = refused(odin, tmp_path / "m", dirs[0], dirs[2])
    assert "shard 2/3 of plan" in e and "is missing" in e, e
    copy = tmp_path / "copy"
    shutil.copytree(dirs[0], copy)
    e = refused(odin, tmp_path / "m", dirs[0], copy, dirs[1], dirs[2])
    assert "shard 1/3 is given twice" in e and str(copy) in e, e
    # A shard killed after its first run: one row missing, then a torn last row.
    cut = tmp_path / "cut"
    shutil.copytree(dirs[2], cut)
    lines = (cut / "results.csv").read_text().splitlines(keepends=True)
    (cut / "results.csv").write_text("".join(lines[:-1]))
    e = refused(odin, tmp_path / "m", dirs[0], dirs[1], cut)
    assert f"{cut} is incomplete: 1 of its 2 runs have no row" in e and "--resume" in e, e
    (cut / "results.csv").write_text("".join(lines[:-1]) + lines[-1][:20])
    e = refused(odin, tmp_path / "m", dirs[0], dirs[1], cut)
    assert f"{cut} is incomplete" in e and "torn" in e, e
    # The whole plan's folder is no shard.
    e = refused(odin, tmp_path / "m", d / "whole")
    assert f"{d / 'whole'} is not a shard folder" in e, e


def test_the_dask_runner_plans_the_same_shard_and_writes_its_oceans_once(odin, shards):
    from odin_campaign import plan as plans
    d, f, dirs = shards
    p = plans.load(f, (2, 3))
    rust = json.loads((dirs[1] / "plan.json").read_text())
    assert [r["id"] for r in p["runs"]] == [r["id"] for r in rust["runs"]] and p["shard"] == rust["shard"]
    # Each run holds its ocean (as --run-json reads a run); plan.json holds the indexes again.
    assert p["runs"][0]["ocean"] is p["oceans"][0]
    assert json.loads(plans.to_json(p)) == rust
    assert plans.shard_folder("out", (2, 3)) == pathlib.Path("out/shard-2-of-3")
    with pytest.raises(plans.PlanError, match="from 1 to N"):
        plans.parse_shard("0/3")
