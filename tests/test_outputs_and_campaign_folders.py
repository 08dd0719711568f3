"""Outputs that cannot contradict each other, and campaign folders used by one process at a time.

odin-sim writes every output under a temporary name and renames it into place, between a
manifest.json that says `complete: false` (written first, with the old summary.json removed) and
the complete one listing every file and its size (written last); an I/O error names the file; the
unpacked-FMU folders a killed process leaves in $TMPDIR are removed by the next load. A kill in the
middle of a write is made exact with RLIMIT_FSIZE: the kernel sends SIGXFSZ (default action: kill)
at the write that crosses the limit, and with SIGXFSZ ignored the write fails with EFBIG instead,
as a full disk fails it with ENOSPC.

Campaigns: one process per --out (flock), failed runs run again on --resume unless --skip-failed,
exit status 2 while any run of the plan failed, plan.json missing on resume is a clear error in the
Dask runner, and a huge cross product is refused before it is built, by both runners."""
import csv
import json
import os
import pathlib
import resource
import signal
import subprocess
import sys
import time
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
BIN = ROOT / "target" / "debug"
FMU = ROOT / "target" / "fmu"
CONTROLLER = FMU / "OdinRegionController.fmu"
PAPER_FILES = ["no_fault_region.csv", "no_fault_conventional.csv", "fault_region.csv", "fault_conventional.csv",
               "summary.json"]


@pytest.fixture(scope="module")
def bins(debug_bins):
    return debug_bins.odin_sim, debug_bins.campaign


def env(tmp_path):
    """The environment of a child: its own $TMPDIR (to see what it leaves there), the Python package."""
    tmp = tmp_path / "tmpdir"
    tmp.mkdir(exist_ok=True)
    return dict(os.environ, TMPDIR=str(tmp), ODIN_SIM=str(BIN / "odin-sim"),
                PYTHONPATH=os.pathsep.join(filter(None, [str(ROOT / "python"), os.environ.get("PYTHONPATH")])))


def odin_sim(bins, tmp_path, out, *args, limit=None, ignore_xfsz=False):
    def pre():
        if limit is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
        if ignore_xfsz:
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    return subprocess.run([str(bins[0]), "--out", str(out), "--no-images", "--quiet", "--fmu", str(CONTROLLER), *args],
                          capture_output=True, text=True, cwd=ROOT, env=env(tmp_path), timeout=300, preexec_fn=pre)


def manifest(out):
    return json.loads((out / "manifest.json").read_text())


def assert_complete(out):
    m = manifest(out)
    assert m["complete"] is True, m
    assert sorted(f["name"] for f in m["files"]) == sorted(PAPER_FILES)
    for f in m["files"]:
        assert (out / f["name"]).stat().st_size == f["bytes"], f
    assert not [p.name for p in out.iterdir() if ".tmp-" in p.name], "no temporary file left"
    return m


def fmu_folders(tmp_path):
    return sorted(p.name for p in (tmp_path / "tmpdir").iterdir() if p.name.startswith("odin-sim-fmu-"))


def between_so_and_csv():
    """An RLIMIT_FSIZE above the unpacked controller library (so the FMU loads) and below a 300 s
    run's CSV (23 MB): the first write to cross it is one of the CSVs."""
    with zipfile.ZipFile(CONTROLLER) as z:
        so = max(i.file_size for i in z.infolist())
    limit = so + 2_000_000
    assert limit < 20_000_000, f"the controller library ({so} bytes) is too large for this test"
    return limit


def test_odin_sim_killed_mid_write_leaves_a_visibly_incomplete_folder_and_the_next_run_cleans_up(bins, tmp_path):
    out = tmp_path / "out"
    r = odin_sim(bins, tmp_path, out)
    assert r.returncode == 0, r.stderr[-2000:]
    assert_complete(out)
    first = {n: (out / n).read_bytes() for n in PAPER_FILES[:4]}
    # Killed by the kernel in the middle of writing a CSV into the folder of a finished run.
    r = odin_sim(bins, tmp_path, out, limit=between_so_and_csv())
    assert r.returncode == -signal.SIGXFSZ, (r.returncode, r.stderr[-2000:])
    m = manifest(out)
    assert m["complete"] is False and m["files"] == [], m
    assert not (out / "summary.json").exists(), "the old summary must not stand beside new or torn CSVs"
    for n in PAPER_FILES[:4]:
        # Under its real name a CSV is the old one or a complete new one, never torn.
        assert (out / n).read_bytes() == first[n], n
    assert [p.name for p in out.iterdir() if ".tmp-" in p.name], "the kill left its temporaries"
    # The next run removes the dead process's temporaries and completes the folder.
    r = odin_sim(bins, tmp_path, out)
    assert r.returncode == 0, r.stderr[-2000:]
    assert_complete(out)
    assert fmu_folders(tmp_path) == []
    assert {n: (out / n).read_bytes() for n in PAPER_FILES[:4]} == first


def test_odin_sim_write_error_names_the_file_and_marks_the_folder_incomplete(bins, tmp_path):
    out = tmp_path / "out"
    # SIGXFSZ ignored: the write past the limit fails with EFBIG, as one on a full disk with ENOSPC.
    r = odin_sim(bins, tmp_path, out, limit=between_so_and_csv(), ignore_xfsz=True)
    assert r.returncode == 1, (r.returncode, r.stderr[-2000:])
    assert "File too large" in r.stderr, r.stderr[-2000:]
    named = [n for n in PAPER_FILES[:4] if f"cannot write {out / n}" in r.stderr]
    assert named, r.stderr[-2000:]
    assert manifest(out)["complete"] is False
    assert not (out / "summary.json").exists()
    assert not [p.name for p in out.iterdir() if ".tmp-" in p.name], "temporaries removed on error"
    assert fmu_folders(tmp_path) == []


def test_unpacked_fmu_folders_of_dead_processes_are_removed_and_others_kept(bins, tmp_path):
    tmp = tmp_path / "tmpdir"
    tmp.mkdir()
    dead = subprocess.Popen(["true"])
    dead.wait()
    stale = tmp / f"odin-sim-fmu-{dead.pid}-AbC123"
    (stale / "binaries").mkdir(parents=True)
    (stale / "binaries" / "x.so").write_bytes(b"\0" * 1000)
    alive = tmp / f"odin-sim-fmu-{os.getpid()}-XyZ789"
    alive.mkdir()
    unknown = tmp / "odin-sim-fmu-Gp6F6A"  # no pid in the name: whose it is cannot be known
    unknown.mkdir()
    r = odin_sim(bins, tmp_path, tmp_path / "out", "--duration", "3", "--step", "0.1", "--fault", "1@1")
    assert r.returncode == 0, r.stderr[-2000:]
    assert not stale.exists()
    assert alive.exists() and unknown.exists()


# --- campaign folders ---------------------------------------------------------------------------

LONG = """# 37 runs of 30 s with one thread: seconds of work, long enough to start a second process
duration = 30.0
[faults]
sets = ["none", "singles", "doubles"]
times = [10.0]
"""

SHORT = """duration = 5.0
[faults]
sets = ["none", "1", "2", "1+5"]
times = [2.0]
"""


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def campaign(bins, tmp_path, text, out, *args, runner="rust", timeout=300):
    f = tmp_path / "c.toml"
    f.write_text(text)
    cmd = ([*bins[1], str(f), "--out", str(out), "--quiet", "--fmu", str(CONTROLLER)] if runner == "rust" else
           [sys.executable, "-m", "odin_campaign", str(f), "--out", str(out), "--quiet", "--workers", "1",
            "--controller", str(CONTROLLER), "--plant", str(FMU / "OdinPlant.fmu")])
    return subprocess.run(cmd + list(args), capture_output=True, text=True, cwd=ROOT, env=env(tmp_path), timeout=timeout)


def mark_failed(results, n=1):
    """Makes the first `n` rows of results.csv failed rows (metrics empty, an error status), as a
    run whose FMU failed leaves them; returns their ids."""
    with open(results, newline="") as f:
        table = list(csv.reader(f))
    head = table[0]
    status = head.index("status")
    for r in table[1:1 + n]:
        for i in range(head.index("lost_rank") + 1, status):
            r[i] = ""
        r[status] = "error: the FMU failed (injected)"
    with open(results, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(table)
    return [r[0] for r in table[1:1 + n]]


@pytest.mark.parametrize("second", ["rust", "dask"])
def test_a_second_campaign_process_on_one_folder_fails_at_once_and_writes_nothing(bins, tmp_path, second):
    out = tmp_path / "out"
    (tmp_path / "c.toml").write_text(LONG)
    first = subprocess.Popen([*bins[1], str(tmp_path / "c.toml"), "--out", str(out), "--threads", "1", "--quiet",
                              "--fmu", str(CONTROLLER)], cwd=ROOT, env=env(tmp_path),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.time() + 120
        while time.time() < deadline and (not (out / "results.csv").exists() or len(rows(out / "results.csv")) < 1):
            time.sleep(0.02)
        before = set(p.name for p in out.iterdir())
        t0 = time.time()
        r = campaign(bins, tmp_path, LONG, out, "--resume", runner=second, timeout=60)
        took = time.time() - t0
        assert first.poll() is None, "the first campaign ended before the second started: make it longer"
        assert r.returncode == 1, (r.returncode, r.stdout[-1000:], r.stderr[-2000:])
        assert f"{out} is in use by another campaign process" in r.stderr, r.stderr[-2000:]
        assert took < 30, took
        assert set(p.name for p in out.iterdir()) == before
    finally:
        stdout, stderr = first.communicate(timeout=300)
    assert first.returncode == 0, stderr
    ids = [x["id"] for x in rows(out / "results.csv")]
    assert len(ids) == len(set(ids)) == 37, "every run once: the second process wrote nothing"


def test_rust_resume_runs_failed_runs_again_unless_skip_failed(bins, tmp_path):
    out = tmp_path / "out"
    r = campaign(bins, tmp_path, SHORT, out)
    assert r.returncode == 0, r.stderr
    good = {x["id"]: x for x in rows(out / "results.csv")}
    failed = mark_failed(out / "results.csv")
    # --skip-failed keeps the failed row as it is, and the campaign is not a success.
    r = campaign(bins, tmp_path, SHORT, out, "--resume", "--skip-failed")
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    assert "0 ran" in r.stdout and "1 of 4 runs failed: exit status 2" in r.stdout, r.stdout
    assert {x["id"]: x["status"] for x in rows(out / "results.csv")}[failed[0]].startswith("error:")
    # --resume runs it again: one row per id, the others as they were.
    r = campaign(bins, tmp_path, SHORT, out, "--resume")
    assert r.returncode == 0, (r.returncode, r.stdout, r.stderr)
    assert "1 ran (0 failed, 1 of them failed before), 3 already done" in r.stdout, r.stdout
    after = rows(out / "results.csv")
    assert sorted(x["id"] for x in after) == sorted(good)
    cols = [k for k in after[0] if k != "wall_time_s"]
    for x in after:
        assert [x[k] for k in cols] == [good[x["id"]][k] for k in cols], x["id"]


FAILING = """# every run fails: a 200 m/s current blows the plant up
duration = 5.0
[faults]
sets = ["none", "1"]
times = [1.0]
[parameters]
current_speed = [200.0]
"""


@pytest.mark.parametrize("runner", ["rust", "dask"])
def test_a_campaign_whose_runs_failed_exits_2_and_its_resume_runs_them_again(bins, tmp_path, runner):
    out = tmp_path / "out"
    r = campaign(bins, tmp_path, FAILING, out, runner=runner)
    assert r.returncode == 2, (r.returncode, r.stdout[-1000:], r.stderr[-2000:])
    assert "2 of 2 runs failed: exit status 2" in r.stdout, r.stdout
    assert all(x["status"].startswith("error:") for x in rows(out / "results.csv"))
    r = campaign(bins, tmp_path, FAILING, out, "--resume", runner=runner)
    assert r.returncode == 2, (r.returncode, r.stdout[-1000:], r.stderr[-2000:])
    assert "2 ran (2 failed, 2 of them failed before), 0 already done" in r.stdout, r.stdout
    assert len(rows(out / "results.csv")) == 2


def test_dask_resume_runs_failed_runs_again_and_matches_the_rust_row(bins, tmp_path):
    out = tmp_path / "out"
    r = campaign(bins, tmp_path, SHORT, out)
    assert r.returncode == 0, r.stderr
    good = {x["id"]: x for x in rows(out / "results.csv")}
    failed = mark_failed(out / "results.csv")
    r = campaign(bins, tmp_path, SHORT, out, "--resume", "--skip-failed", runner="dask")
    assert r.returncode == 2, (r.returncode, r.stdout[-1000:], r.stderr[-2000:])
    assert "1 of 4 runs failed: exit status 2" in r.stdout, r.stdout
    r = campaign(bins, tmp_path, SHORT, out, "--resume", runner="dask")
    assert r.returncode == 0, (r.returncode, r.stdout[-1000:], r.stderr[-2000:])
    assert "1 ran (0 failed, 1 of them failed before), 3 already done" in r.stdout, r.stdout
    after = {x["id"]: x for x in rows(out / "results.csv")}
    assert sorted(after) == sorted(good)
    cols = [k for k in good[failed[0]] if k != "wall_time_s"]
    assert [after[failed[0]][k] for k in cols] == [good[failed[0]][k] for k in cols], "Dask's row is Rust's row"


def test_dask_resume_without_plan_json_names_the_file_and_exits_2(bins, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.csv").write_text("id\n")
    r = campaign(bins, tmp_path, SHORT, out, "--resume", runner="dask", timeout=60)
    assert r.returncode == 2, (r.returncode, r.stderr[-2000:])
    assert f"{out / 'plan.json'} not found" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["campaign.lock", "results.csv"]


# (1 + 36 fault sets x 3 times) x 10 x 10 x 10 x 12 x 10 x 4: 5.2e7 runs (none runs once, not once per time).
HUGE = """duration = 10.0
[faults]
sets = ["none", "singles", "doubles"]
times = [1.0, 2.0, 3.0]
[parameters]
theta_hat_fraction = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4]
kappa_r = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
current_speed = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09]
current_direction_deg = [0, 30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330]
f_max = [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]
allocator = [0, 1, 2, 3]
"""


@pytest.mark.parametrize("runner", ["check", "rust", "dask"])
def test_a_huge_cross_product_is_refused_at_once_with_its_axes(bins, tmp_path, runner):
    out = tmp_path / "out"
    t0 = time.time()
    if runner == "check":
        (tmp_path / "c.toml").write_text(HUGE)
        r = subprocess.run([*bins[1], str(tmp_path / "c.toml"), "--check"], capture_output=True, text=True,
                           cwd=ROOT, timeout=60)
    else:
        r = campaign(bins, tmp_path, HUGE, out, runner=runner, timeout=60)
    assert time.time() - t0 < 30
    assert r.returncode == 1, (r.returncode, r.stderr[-2000:])
    # 1 + 36 x 3 = 109 fault runs is the longest axis, named with its line.
    assert "c.toml:3: key `faults.sets x faults.times`: the cross product is 52320000 runs" in r.stderr, r.stderr
    assert "parameters.current_direction_deg 12" in r.stderr and "more than the 1000000" in r.stderr, r.stderr
    assert not out.exists()
