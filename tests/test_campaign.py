"""Fault campaigns (campaign/ and python/odin_campaign): bad files refused before any run, the
Rust and the Dask runner agree run for run, and an interrupted local campaign resumes with every
run exactly once. Runs are short (20-30 s simulated) so that each test takes seconds on 2 cores."""
import csv
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = ROOT / "target" / "debug"
FMU = ROOT / "target" / "fmu"
ENV = dict(os.environ, ODIN_SIM=str(BIN / "odin-sim"))


@pytest.fixture(scope="module")
def built(debug_bins):
    return debug_bins.campaign


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def plan_ids(built, campaign):
    import json
    out = subprocess.run([*built, str(campaign), "--plan"], capture_output=True, text=True, check=True).stdout
    return [r["id"] for r in json.loads(out)["runs"]]


BAD = {
    "unknown_key": ("duration = 20\n[faults]\nsets = [\"none\"]\n\n[parameters]\nkapa_r = [0.2]\n", 6, "kapa_r"),
    "thruster_9": ("duration = 20\n[faults]\nsets = [\"1+5\",\n        \"2+9\"]\ntimes = [5]\n", 4, "faults.sets"),
    "negative_time": ("duration = 20\n[faults]\nsets = [\"3\"]\ntimes = [\n  5,\n  -1.5]\n", 6, "faults.times"),
}


@pytest.mark.parametrize("case", sorted(BAD))
@pytest.mark.parametrize("runner", ["rust", "dask"])
def test_bad_campaign_files_are_rejected_with_line_and_key_before_any_run(built, tmp_path, case, runner):
    text, line, key = BAD[case]
    f = tmp_path / "bad.toml"
    f.write_text(text)
    out = tmp_path / "out"
    cmd = ([*built, str(f), "--out", str(out)] if runner == "rust"
           else [sys.executable, "-m", "odin_campaign", str(f), "--out", str(out)])
    r = subprocess.run(cmd, capture_output=True, text=True, env=ENV, cwd=ROOT)
    assert r.returncode != 0
    assert f"bad.toml:{line}: key `{key}`" in r.stderr, r.stderr
    assert not out.exists(), "nothing may be written before the file is valid"


SMALL = """# (1 fault-free + 3 faulted) x 2 allocators, 20 s with a current and a 40 N thruster limit
duration = 20.0
[faults]
sets = ["none", "1", "1+5", "1+2"]
times = [5.0]
[parameters]
theta_hat_fraction = [0.7]
current_speed = [0.05]
current_direction_deg = [90.0]
f_max = [40.0]
allocator = [0, 2]
"""


# The fault-pairs campaign: every fault set (none, 8 singles, 28 doubles) x 2 controllers, 60 s each.
FAULT_PAIRS = (ROOT / "campaigns" / "fault-pairs.toml").read_text()


def compare_runners(built, tmp_path, text, n_runs, engine="fmpy"):
    """Runs `text` with the Rust runner and with Dask on a LocalCluster of 2 workers and checks
    that every run has the same metrics in both (to 1e-9; NaN exactly where both have NaN). The
    Dask runner's engine is fmpy unless told: its lockstep loop is the independent cross-check."""
    from distributed import Client, LocalCluster
    from odin_campaign import cli, plan
    campaign = tmp_path / "campaign.toml"
    campaign.write_text(text)
    subprocess.run([*built, str(campaign), "--out", str(tmp_path / "rust"), "--quiet", "--fmu",
                    str(FMU / "OdinRegionController.fmu")], check=True, cwd=ROOT)
    p = plan.load(campaign)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        ran, skipped, failed, _ = cli.execute(p, tmp_path / "dask", client, FMU / "OdinPlant.fmu",
                                              FMU / "OdinRegionController.fmu", engine=engine)
    assert (ran, skipped, failed) == (n_runs, 0, 0)
    rust = {r["id"]: r for r in rows(tmp_path / "rust" / "results.csv")}
    dask = {r["id"]: r for r in rows(tmp_path / "dask" / "results.csv")}
    assert len(rust) == len(dask) == n_runs and set(rust) == set(dask)
    worst = 0.0
    for rid, a in rust.items():
        b = dask[rid]
        assert a["status"] == b["status"] == "ok"
        for m in p["metrics"]:
            x, y = float(a[m]), float(b[m])
            if m.endswith("_after_fault"):
                # Defined after a fault only: NaN for the fault-free runs, a number otherwise.
                assert math.isnan(x) == (a["faults"] == "none"), (rid, m, x)
            if math.isnan(x) or math.isnan(y):
                assert a[m] == b[m] == "NaN", (rid, m, a[m], b[m])
                continue
            worst = max(worst, abs(x - y) / max(1.0, abs(x)))
            assert math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-9), (rid, m, x, y)
        for col in ("faults", "fault_time", "kappa_r", "theta_hat_fraction", "f_max", "allocator", "law", "start_offset",
                    "lost_rank"):
            assert a[col] == b[col]
    # The faults change the runs: a comparison of identical rows would prove nothing.
    assert len({r["total_input_Ns"] for r in rust.values()}) == n_runs
    print(f"largest relative difference Rust vs Dask over {n_runs} runs: {worst:.1e}")
    return rust


def test_rust_and_dask_runners_give_the_same_metrics(built, tmp_path):
    rust = compare_runners(built, tmp_path, SMALL, 8)
    assert {r["allocator"] for r in rust.values()} == {"0", "2"}


def test_rust_and_dask_agree_on_every_fault_pair_with_both_controllers(built, tmp_path):
    rust = compare_runners(built, tmp_path, FAULT_PAIRS, 74)
    assert {r["kappa_r"] for r in rust.values()} == {"0.25", "0.001"}
    assert sum(r["lost_rank"] == "true" for r in rust.values()) == 2 * 12


def csv_lines(path):
    """{id: the row's text as results.csv holds it, without its wall time}, and the header."""
    lines = pathlib.Path(path).read_text().splitlines()
    body = {line.split(",", 1)[0]: line.rsplit(",", 1)[0] for line in lines[1:]}
    assert len(body) == len(lines) - 1, "one row per id"
    return lines[0], body


def test_native_and_fmpy_dask_rows_are_the_local_runners_rows_as_text(built, tmp_path):
    """The local runner, then Dask with each engine on the same 8-run campaign: every row (but its
    wall time) is the same text in all three files, NaN cells included."""
    from distributed import Client, LocalCluster
    from odin_campaign import cli, plan
    campaign = tmp_path / "campaign.toml"
    campaign.write_text(SMALL)
    subprocess.run([*built, str(campaign), "--out", str(tmp_path / "local"), "--quiet", "--fmu",
                    str(FMU / "OdinRegionController.fmu")], check=True, cwd=ROOT)
    p = plan.load(campaign)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        for engine in cli.ENGINES:
            # Two runs per native task: several tasks, so that rows arrive from both workers.
            outcome = cli.execute(p, tmp_path / engine, client, FMU / "OdinPlant.fmu", FMU / "OdinRegionController.fmu",
                                  engine=engine, per_task=2 if engine == "native" else None)
            assert tuple(outcome)[:3] == (8, 0, 0), engine
    head, local = csv_lines(tmp_path / "local" / "results.csv")
    assert len(local) == 8
    for engine in cli.ENGINES:
        h, rows_ = csv_lines(tmp_path / engine / "results.csv")
        assert h == head, engine
        assert set(rows_) == set(local), engine
        for rid, line in local.items():
            assert rows_[rid] == line, (engine, rid, line, rows_[rid])
    # Rows that differ, with NaN cells (the fault-free run's after-fault metrics; nothing after 60 s).
    assert len({line.split(",")[12] for line in local.values()}) == 8
    assert all(",NaN," in line for line in local.values())


def _every_metric():
    """The campaign-file line naming every metric of the schema (the Table 1 sums, the true and
    the `_measured` region figures too), so that the runners are compared on all of them."""
    import json
    from odin_campaign.schema import ALL_METRICS
    return f"metrics = {json.dumps(list(ALL_METRICS))}"


# Both laws x three start offsets x (no fault, 1+5 at 40 s), 65 s (the after-60 s metrics are
# numbers), a 0.1 m/s current and 40 N thrusters with the box-constrained allocator: 12 runs,
# every metric recorded.
LAW_OFFSET = f"""duration = 65.0
{_every_metric()}
[faults]
sets = ["none", "1+5"]
times = [40.0]
[parameters]
law = [0, 1]
start_offset = ["0", "3m", "yaw90"]
current_speed = [0.1]
current_direction_deg = [120.0]
f_max = [40.0]
allocator = [3]
"""


def test_rust_and_dask_agree_bit_for_bit_on_both_laws_and_start_offsets(built, tmp_path):
    rust = compare_runners(built, tmp_path, LAW_OFFSET, 12)
    dask = {r["id"]: r for r in rows(tmp_path / "dask" / "results.csv")}
    assert {(r["law"], r["start_offset"]) for r in rust.values()} == {(l, o) for l in "01" for o in ("0", "3m", "yaw90")}
    metrics = [k for k in next(iter(rust.values())) if k not in ("status", "wall_time_s")]
    for rid, a in rust.items():
        # The same text in every column: the same doubles (both print the shortest round trip).
        assert [a[k] for k in metrics] == [dask[rid][k] for k in metrics], rid
        assert not math.isnan(float(a["fraction_inside_after_60s"]))
        # Ideal sensors: the region the controller saw is the true one (its f in its own
        # arithmetic; law 1 subtracts kappa_r^2 in two steps, so its f may differ in the last bits).
        for m in ("fraction_outside", "fraction_inside_after_60s", "fraction_outside_after_60s", "first_inside_s",
                  "rms_error_m", "max_error_after_60s"):
            assert a[m] == a[m + "_measured"], (rid, m, a[m], a[m + "_measured"])
        if a["law"] == "0":
            assert a["max_region_f"] == a["max_region_f_measured"], rid
        law_1 = a["law"] == "1"
        # Law 1's estimate of the current is read from the FMU in both runners; law 0 has none.
        assert (float(a["max_abs_disturbance_hat_N"]) > 0) == law_1, (rid, a["max_abs_disturbance_hat_N"])
        if a["start_offset"] == "3m":
            # 3 m off, a run starts outside its region: first_inside_s is never 0. Law 1 gets in
            # (a finite time); the paper's law diverges from there and never does (nan).
            first = float(a["first_inside_s"])
            assert first != 0.0, (rid, "3 m off yet inside at t = 0")
            if law_1:
                assert 0.0 < first < 65.0, (rid, first)
            else:
                assert math.isnan(first) or first > 0.0, (rid, first)
    # theta_hat is measured against law 1's default bounds, the FMU's theta_min / theta_max starts.
    import json
    from fmpy import read_model_description
    start = {v.name: float(v.start) for v in read_model_description(str(FMU / "OdinRegionController.fmu")).modelVariables
             if v.name.startswith(("theta_min[", "theta_max["))}
    run = json.loads((tmp_path / "rust" / "plan.json").read_text())["runs"][0]
    assert run["theta_min"] == [start[f"theta_min[{i}]"] for i in range(1, 9)]
    assert run["theta_max"] == [start[f"theta_max[{i}]"] for i in range(1, 9)]


RESUME = """# 37 runs of 30 s: long enough to be killed in the middle with one thread
duration = 30.0
[faults]
sets = ["none", "singles", "doubles"]
times = [10.0]
"""


@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGINT])
def test_killed_local_campaign_resumes_with_every_run_once(built, tmp_path, sig):
    campaign = tmp_path / "resume.toml"
    campaign.write_text(RESUME)
    out = tmp_path / "out"
    results = out / "results.csv"
    cmd = [*built, str(campaign), "--out", str(out), "--threads", "1", "--quiet"]
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 60
    while time.time() < deadline and (not results.exists() or len(rows(results)) < 4):
        time.sleep(0.01)
    proc.send_signal(sig)
    proc.wait(timeout=30)
    assert proc.returncode != 0, "the campaign ended before it was killed: make it longer"
    before = rows(results)
    ids = plan_ids(built, campaign)
    assert 4 <= len(before) < len(ids)
    # Without --resume the folder is not overwritten.
    assert subprocess.run(cmd, cwd=ROOT, capture_output=True).returncode != 0
    r = subprocess.run(cmd + ["--resume"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert f"{len(before)} already done" in r.stdout
    after = rows(results)
    assert sorted(x["id"] for x in after) == sorted(ids), "every run exactly once"
    assert after[:len(before)] == before, "finished rows are kept as they were"
    assert all(x["status"] == "ok" for x in after)


def test_the_python_rows_write_numbers_as_the_rust_rows_do():
    """odin_campaign.results._num against the texts campaign/src/results.rs writes (its test
    `a_parameter_cell_has_at_most_17_significant_digits` and Rust's Display and `{:e}`)."""
    from odin_campaign.results import _num
    for x, text in [(90.0, "90"), (0.25, "0.25"), (5e-5, "0.00005"), (1e300, "1e300"), (1.5e-7, "1.5e-7"),
                    (1e16, "1e16"), (-2.5, "-2.5"), (0.0, "0"), (5e-324, "5e-324")]:
        assert _num(x) == text, (x, _num(x), text)
