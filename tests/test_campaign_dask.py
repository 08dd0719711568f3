"""The Dask runner survives a worker killed mid-campaign: its runs are rerun on the other worker
(or on the nanny's replacement) and every run is written exactly once."""
import csv
import os
import pathlib
import signal

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu"

CAMPAIGN = """# 18 runs of 20 s: each takes a few tenths of a second through fmpy
duration = 20.0
[faults]
sets = ["none", "singles"]
times = [5.0]
[parameters]
kappa_r = [0.25, 0.1]
"""


def test_killed_worker_loses_no_run_and_counts_none_twice(tmp_path, debug_bins):
    from distributed import Client, LocalCluster
    from odin_campaign import cli, plan
    os.environ["ODIN_CAMPAIGN"] = str(debug_bins.odin_campaign)
    campaign = tmp_path / "c.toml"
    campaign.write_text(CAMPAIGN)
    p = plan.load(campaign)
    assert len(p["runs"]) == 18
    killed = []
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        def kill_one(done, total):
            if killed or done < 2:
                return
            # A worker that is processing a run right now: its run must be redone.
            busy = [w for w, tasks in client.processing().items() if tasks]
            assert busy, "no worker busy: the campaign is too short for this test"
            pid = client.run(os.getpid, workers=[busy[0]])[busy[0]]
            os.kill(pid, signal.SIGKILL)
            killed.append(pid)

        ran, skipped, failed, _ = cli.execute(p, tmp_path / "out", client, FMU / "OdinPlant.fmu",
                                              FMU / "OdinRegionController.fmu", on_row=kill_one)
        pids_after = set(client.run(os.getpid).values())
    assert killed and killed[0] not in pids_after, "a worker was killed"
    assert (ran, skipped, failed) == (18, 0, 0)
    with open(tmp_path / "out" / "results.csv", newline="") as f:
        ids = [r["id"] for r in csv.DictReader(f)]
    assert sorted(ids) == sorted(r["id"] for r in p["runs"]), "every run exactly once"
