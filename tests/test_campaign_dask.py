"""The Dask runner survives a worker killed mid-campaign, with either engine: its runs are rerun on
the other worker (or on the nanny's replacement) and every run is written exactly once. With the
native engine the killed worker's `odin-sim campaign --run-json` process dies with it."""
import csv
import os
import pathlib
import signal
import time

import psutil
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu"

# fmpy: 18 runs of 20 s, a few tenths of a second each. Native (debug build, ~35 us a step): 18
# runs of 120 s, ~0.4 s each, three per task, so that a worker is in the middle of a task when
# the first rows arrive.
CAMPAIGN = """duration = {duration}
[faults]
sets = ["none", "singles"]
times = [5.0]
[parameters]
kappa_r = [0.25, 0.1]
"""
DURATION = {"fmpy": 20.0, "native": 120.0}


def runners_of(pid):
    """The odin-sim processes below `pid` (a worker's native tasks)."""
    try:
        return [c for c in psutil.Process(pid).children(recursive=True) if c.name().startswith("odin-sim")]
    except psutil.NoSuchProcess:
        return []


def gone(proc):
    try:
        return proc.status() == psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return True


@pytest.mark.parametrize("engine", ["native", "fmpy"])
def test_killed_worker_loses_no_run_and_counts_none_twice(tmp_path, debug_bins, engine):
    from distributed import Client, LocalCluster
    from odin_campaign import cli, plan
    os.environ["ODIN_SIM"] = str(debug_bins.odin_sim)
    campaign = tmp_path / "c.toml"
    campaign.write_text(CAMPAIGN.format(duration=DURATION[engine]))
    p = plan.load(campaign)
    assert len(p["runs"]) == 18
    killed, children = [], []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        def kill_one(done, total):
            if killed or done < 2:
                return
            # A worker that is processing a task right now: its runs must be redone.
            busy = [w for w, tasks in client.processing().items() if tasks]
            assert busy, "no worker busy: the campaign is too short for this test"
            pids = client.run(os.getpid, workers=busy)
            if engine == "native":
                # One whose odin-sim process is running (between two tasks there is none).
                busy = [w for w in busy if runners_of(pids[w])]
                if not busy:
                    assert done < total - 3, "no native task running: the campaign is too short for this test"
                    return
                children.extend(runners_of(pids[busy[0]]))
            os.kill(pids[busy[0]], signal.SIGKILL)
            killed.append(pids[busy[0]])
            if children:
                # The kernel kills the worker's odin-sim with it (PR_SET_PDEATHSIG): it does not
                # go on with its runs, which the scheduler gives to another worker.
                deadline = time.time() + 2.0
                while time.time() < deadline and not all(gone(c) for c in children):
                    time.sleep(0.01)
                assert all(gone(c) for c in children), [c.pid for c in children if not gone(c)]

        per_task = 3 if engine == "native" else None
        ran, skipped, failed, _ = cli.execute(p, tmp_path / "out", client, FMU / "OdinPlant.fmu",
                                              FMU / "OdinRegionController.fmu", on_row=kill_one, engine=engine,
                                              per_task=per_task)
        pids_after = set(client.run(os.getpid).values())
    assert killed and killed[0] not in pids_after, "a worker was killed"
    assert children or engine == "fmpy", "the killed worker was running an odin-sim process"
    assert (ran, skipped, failed) == (18, 0, 0)
    with open(tmp_path / "out" / "results.csv", newline="") as f:
        ids = [r["id"] for r in csv.DictReader(f)]
    assert sorted(ids) == sorted(r["id"] for r in p["runs"]), "every run exactly once"
