"""The Dask runner's native engine: `odin-sim campaign --run-json` (campaign/src/run_json.rs) and its
Python side (python/odin_campaign/native.py). Its answers carry the local runner's rows and
metrics that read back to the same doubles (NaN included); a bad input line is refused with its
line and key before anything runs; a failed run, or a crashed process, fails that run only; the
process dies with its parent; tasks are cut into even slices."""
import csv
import json
import math
import pathlib
import signal
import subprocess
import sys
import time

import psutil
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "target" / "fmu"
CONTROLLER = FMU / "OdinRegionController.fmu"

# 3 runs of 20 s with a current; the metrics a subset, in an order of their own. The fault-free
# run's after-fault metric is NaN.
SMALL = """duration = 20.0
metrics = ["max_region_f_after_fault", "total_input_Ns", "fraction_inside_after_60s", "first_inside_s"]
[faults]
sets = ["none", "1", "1+5"]
times = [5.0]
[parameters]
current_speed = [0.05]
current_direction_deg = [90.0]
"""

# The first run fails (a 200 m/s current blows the plant up), the second does not.
ONE_FAILS = """duration = 5.0
[faults]
sets = ["none"]
[parameters]
current_speed = [200.0, 0.0]
"""


@pytest.fixture(scope="module")
def binary(debug_bins):
    """The odin-sim binary (native.run starts `BINARY campaign --run-json ...`)."""
    return debug_bins.odin_sim


def plan_of(binary, tmp_path, text):
    f = tmp_path / "c.toml"
    f.write_text(text)
    return f, json.loads(subprocess.run([str(binary), "campaign", str(f), "--plan"], capture_output=True, text=True,
                                        check=True).stdout)


def run_json(binary, lines, *flags, fmu=CONTROLLER):
    return subprocess.run([str(binary), "campaign", "--run-json", "--fmu", str(fmu), *flags], input="".join(l + "\n" for l in lines),
                          capture_output=True, text=True, timeout=300)


def test_answers_carry_the_local_runners_rows_and_metrics_that_read_back_exactly(binary, tmp_path):
    from odin_campaign import native, results
    f, plan = plan_of(binary, tmp_path, SMALL)
    metrics = plan["metrics"]
    subprocess.run([str(binary), "campaign", str(f), "--out", str(tmp_path / "local"), "--quiet", "--fmu", str(CONTROLLER)],
                   check=True)
    with open(tmp_path / "local" / "results.csv", newline="") as fh:
        local = {r[0]: r for r in list(csv.reader(fh))[1:]}
    r = run_json(binary, [json.dumps(x) for x in plan["runs"]], "--metrics", ",".join(metrics))
    assert r.returncode == 0, r.stderr
    answers = [json.loads(line) for line in r.stdout.splitlines()]
    assert [a["id"] for a in answers] == [x["id"] for x in plan["runs"]], "one answer per run, in order"
    nan_seen = False
    for run, a in zip(plan["runs"], answers):
        assert a["ok"] and a["error"] is None, a
        assert a["row"][:-1] == local[run["id"]][:-1], "the local runner's row, but its wall time"
        values = {m: native.decode(a["metrics"][m]) for m in metrics}
        assert set(a["metrics"]) == set(metrics), "every chosen metric, none other"
        # The doubles of the JSON numbers are the doubles of the row's text, NaN as NaN.
        for m, cell in zip(metrics, a["row"][12:12 + len(metrics)]):
            x = float(cell)
            assert (math.isnan(x) and math.isnan(values[m])) or x == values[m], (m, cell, a["metrics"][m])
            nan_seen |= math.isnan(x)
        # And Python's formatting of them (the fmpy engine's) gives the same row.
        assert results.row(run, metrics, values, a["wall_time_s"])[:-1] == a["row"][:-1]
    assert nan_seen and len({a["row"][13] for a in answers}) == 3, "runs that differ, a NaN among them"


@pytest.mark.parametrize("key, value, message", [
    ("kappa_r", "fast", "is not valid here"),
    ("kapa_r", 0.2, "unknown key"),
    ("eta0", [0.0] * 6, "not what the plan gives"),
    ("fault_set", [1, 9], "outside 1..=8"),
    ("current_speed", None, "missing"),
])
def test_a_bad_line_is_refused_with_its_line_and_key_and_nothing_runs(binary, tmp_path, key, value, message):
    _, plan = plan_of(binary, tmp_path, SMALL)
    runs = [dict(x) for x in plan["runs"]]
    if value is None:
        del runs[1][key]
    else:
        runs[1][key] = value
    t0 = time.time()
    r = run_json(binary, [json.dumps(x) for x in runs])
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert f"stdin line 2: key `{key}`: " in r.stderr and message in r.stderr, r.stderr
    assert "nothing was run" in r.stderr and r.stdout == "", "the good first line did not run either"
    assert time.time() - t0 < 10


def test_unknown_metric_and_conflicting_flags_are_refused(binary, tmp_path):
    _, plan = plan_of(binary, tmp_path, SMALL)
    r = run_json(binary, [json.dumps(plan["runs"][0])], "--metrics", "total_input_Ns,fun")
    assert r.returncode == 2 and "--metrics" in r.stderr and "'fun'" in r.stderr, r.stderr
    assert r.stdout == ""
    r = subprocess.run([str(binary), "campaign", "--run-json", "--resume"], capture_output=True, text=True, input="")
    assert r.returncode == 2 and "--resume" in r.stderr, r.stderr


def test_a_failed_run_is_an_answer_and_the_next_run_still_runs(binary, tmp_path):
    _, plan = plan_of(binary, tmp_path, ONE_FAILS)
    assert [x["current_speed"] for x in plan["runs"]] == [200.0, 0.0]
    r = run_json(binary, [json.dumps(x) for x in plan["runs"]])
    assert r.returncode == 0, r.stderr
    bad, good = [json.loads(line) for line in r.stdout.splitlines()]
    assert not bad["ok"] and bad["metrics"] is None and bad["error"], bad
    assert bad["row"][-2] == "error: " + bad["error"].replace("\n", " ")
    assert good["ok"] and good["error"] is None and good["row"][-2] == "ok", good


def test_run_json_dies_with_its_parent(binary, tmp_path):
    """The process that started `--run-json` is SIGKILLed: the kernel kills the runner at once
    (PR_SET_PDEATHSIG). Its output is a file, not a pipe, so it would otherwise go on with all
    its runs (about 5 s of them)."""
    _, plan = plan_of(binary, tmp_path, "duration = 300.0\n[faults]\nsets = [\"none\", \"singles\"]\ntimes = [100.0]\n")
    runs = tmp_path / "runs.jsonl"
    runs.write_text("".join(json.dumps(x) + "\n" for x in plan["runs"][:6]))
    answers = tmp_path / "answers.jsonl"
    parent = subprocess.Popen([sys.executable, "-c", (
        "import subprocess, sys, time\n"
        f"p = subprocess.Popen([{str(binary)!r}, 'campaign', '--run-json', '--fmu', {str(CONTROLLER)!r}],"
        f" stdin=open({str(runs)!r}), stdout=open({str(answers)!r}, 'w'))\n"
        "print(p.pid, flush=True)\n"
        "time.sleep(600)\n")], stdout=subprocess.PIPE, text=True)
    try:
        child = psutil.Process(int(parent.stdout.readline()))
        time.sleep(0.3)
        assert child.status() != psutil.STATUS_ZOMBIE and child.is_running(), "the runner is running"
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=10)
        deadline = time.time() + 2.0
        while time.time() < deadline and child.is_running() and child.status() != psutil.STATUS_ZOMBIE:
            time.sleep(0.01)
        alive = child.is_running() and child.status() != psutil.STATUS_ZOMBIE
        if alive:
            child.kill()
        assert not alive, "the runner outlived its parent"
    finally:
        parent.kill()
        parent.wait()
        parent.stdout.close()
    assert len(answers.read_text().splitlines()) < 6, "it was stopped before it finished its runs"


def test_native_engine_fails_only_the_run_a_crashed_process_was_on(binary, tmp_path):
    """A stand-in binary that answers its first run with the real one and then dies by SIGSEGV:
    the run it died on is a failed row naming the signal; the runs after it run in a new process."""
    from odin_campaign import native
    _, plan = plan_of(binary, tmp_path, SMALL)
    fake = tmp_path / "crashing-odin-sim"
    fake.write_text(f"#!/bin/bash\nread -r first\necho \"$first\" | {binary} \"$@\"\nkill -SEGV $$\n")
    fake.chmod(0o755)
    answers = native.run(plan["runs"], plan["metrics"], CONTROLLER, fake)
    assert [a.id for a in answers] == [x["id"] for x in plan["runs"]]
    assert [a.ok for a in answers] == [True, False, True]
    assert "ended by signal 11" in answers[1].error and answers[1].row[-2].startswith("error: "), answers[1].error
    real = native.run(plan["runs"], plan["metrics"], CONTROLLER, binary)
    assert [a.row[:-1] for a in real if a.id != answers[1].id] == [answers[0].row[:-1], answers[2].row[:-1]]


def test_native_engine_without_its_fmu_fails_every_run_naming_it(binary, tmp_path):
    from odin_campaign import native
    _, plan = plan_of(binary, tmp_path, SMALL)
    missing = tmp_path / "no.fmu"
    answers = native.run(plan["runs"], plan["metrics"], missing, binary)
    assert len(answers) == 3 and not any(a.ok for a in answers)
    assert all(str(missing) in a.error and "exited with status 1" in a.error for a in answers), answers[0].error


def test_tasks_are_slices_sized_by_steps_that_shrink_towards_the_end():
    from odin_campaign import cli
    runs = [{"id": str(i), "duration": 300.0, "step": 0.01} for i in range(74)]
    # 30 001 steps a run: about TASK_STEPS per task.
    size = cli.runs_per_task(runs)
    assert size == round(cli.TASK_STEPS / 30001) >= 2
    assert cli.runs_per_task([dict(r, duration=1e4) for r in runs]) == 1
    assert cli.runs_per_task([]) == 1
    for threads in (1, 2, 3, 64):
        parts = cli.guided_chunks(runs, size, threads)
        sizes = [len(c) for c in parts]
        assert [r for c in parts for r in c] == runs, threads
        assert max(sizes) <= size and sizes == sorted(sizes, reverse=True), (threads, sizes)
        # A task that starts with at most TASKS_PER_THREAD x threads runs left has one run.
        left = len(runs)
        for n in sizes:
            assert n == 1 or left > cli.TASKS_PER_THREAD * threads, (threads, sizes)
            left -= n
        assert sizes[-1] == 1
    assert cli.guided_chunks([], 3, 2) == []
    # Short runs: no task below about TAIL_STEPS but the last (what is left).
    short = [dict(r, duration=60.0) for r in runs]
    least = cli.runs_per_task(short, cli.TAIL_STEPS)
    assert 1 < least < cli.runs_per_task(short)
    sizes = [len(c) for c in cli.guided_chunks(short, cli.runs_per_task(short), 2, least)]
    assert sum(sizes) == len(short) and min(sizes[:-1]) == least and sizes[-1] <= least, sizes
    # --runs-per-task: even slices (sizes differ by at most one) of at most N.
    for n in (1, 2, 3, 7, 74, 100):
        parts = cli.chunks(runs, n)
        assert [r for c in parts for r in c] == runs, n
        assert max(len(c) for c in parts) <= n
        assert max(len(c) for c in parts) - min(len(c) for c in parts) <= 1, n
    assert cli.chunks([], 3) == []
