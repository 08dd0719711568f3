"""python -m odin_campaign FILE --out DIR [--scheduler tcp://host:port] [--workers N] [--resume [--skip-failed]]
    [--engine native|fmpy] [--runs-per-task N] [--shard I/N]

Each task runs a few runs of the plan (native engine) or one (fmpy), keyed by its first run's id.
A worker that dies takes its tasks with it; the scheduler reruns them elsewhere (distributed's
allowed-failures), and results are written once per id, so nothing is lost or counted twice.

Engines: `native` (default) runs a task's runs through `odin-sim campaign --run-json` (the local
runner's code: the same rows, at the local runner's speed); `fmpy` drives OdinPlant.fmu and
OdinRegionController.fmu from a Python lockstep loop (loop.py), an independent implementation the
tests compare with the native runner bit for bit. Workers of a remote scheduler must see the FMUs
and the odin-sim binary at the same paths (a shared file system). Exit status: 0 every run
of the plan ok; 2 some run failed, or --resume on a folder without its plan.json; 1 another error
(a bad file, a missing FMU, a folder another campaign process holds)."""
import argparse
import math
import pathlib
import sys
import time

from . import native
from . import plan as plans
from .results import FolderError, PlanMissing, Writer, row

ROOT = plans.ROOT
ENGINES = ("native", "fmpy")

# Native tasks are sized by simulated steps: up to about TASK_STEPS per task (four runs of 300 s at
# 0.01 s: 1.3-1.6 s of a release build at ~11 us a step; the tests' debug build takes ~3x longer),
# which makes the cost of a task's process (start, the FMU unpacked and loaded, the answers read:
# 15-30 ms, docs/campaigns.md) 2 % of it, while a killed worker loses at most that much work. The
# tasks get smaller towards the end of a campaign (guided_chunks), so that when the last tasks
# leave a worker idle, they are short, but not below about TAIL_STEPS (one run of 300 s, five of
# 60 s), where the process's cost would grow to 7 % and more.
TASK_STEPS = 120_000
TAIL_STEPS = 30_000
TASKS_PER_THREAD = 4

# The LocalCluster's housekeeping, lighter than distributed's defaults: where every core runs a
# campaign task, the workers' statistical profiler (a stack sample every 10 ms), the event-loop
# tick (every 20 ms) and the resource monitors took about 3 s of CPU from a 19 s campaign on 2
# cores (about 1 s with these; an idle cluster 1.6 s of CPU in 10 s, 0.2 s with these:
# docs/campaigns.md), time the runs lost. They change nothing a task computes, only the
# dashboard's profile and how soon a blocked event loop or a worker over its memory limit is
# noticed. And a worker holds one task, the one it runs (not one more queued behind it, which
# could wait there at the end while another worker idles). A remote scheduler's cluster keeps its
# own configuration.
QUIET_CLUSTER = {
    "distributed.worker.profile.enabled": False,
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.worker.memory.monitor-interval": "1s",
    "distributed.scheduler.worker-saturation": 1.0,
}


def task(run, metrics, plant, controller):
    """fmpy engine: one run; returns (id, row, ok)."""
    # Here, not at the top: fmpy takes 0.2 s to import, which a native worker need not pay.
    from .loop import simulate

    if (run.get("ocean") or {}).get("tables"):
        # loop.py sets the plant FMU's constant current only; the ocean models run in the native
        # engine (the plant odin-sim builds from the run's tables).
        error = "the fmpy engine does not model the ocean (currents, waves, seabed, sensors): use --engine native"
        return run["id"], row(run, metrics, None, 0.0, error=error), False
    try:
        values, wall = simulate(run, plant, controller)
        return run["id"], row(run, metrics, values, wall), True
    except Exception as e:  # an FMU error ends this run only, as in the Rust runner
        return run["id"], row(run, metrics, None, 0.0, error=f"{type(e).__name__}: {e}"), False


def runs_per_task(runs, steps_per_task=None):
    """How many runs make about `steps_per_task` (default TASK_STEPS) simulated steps; at least
    one."""
    if not runs:
        return 1
    steps = max(round(r["duration"] / r["step"]) + 1 for r in runs)
    return max(1, round((steps_per_task or TASK_STEPS) / steps))


def chunks(runs, size):
    """`runs` in consecutive slices of `size` or fewer, as even as possible (sizes differ by at
    most one), so that no short slice is left for the end (`--runs-per-task`)."""
    if not runs:
        return []
    n = math.ceil(len(runs) / max(1, size))
    q, extra = divmod(len(runs), n)
    out, i = [], 0
    for k in range(n):
        j = i + q + (k < extra)
        out.append(runs[i:j])
        i = j
    return out


def guided_chunks(runs, size, threads, least=1):
    """`runs` in consecutive slices of at most `size` runs, smaller towards the end (guided
    self-scheduling): each is a TASKS_PER_THREAD x `threads`-th of the runs left, or `size`
    if that is less, but at least `least` runs (the last slice: what is left); the scheduler hands
    them out in this order, so that the last ones, run while the other workers have nothing left,
    are short."""
    out, i = [], 0
    least = max(1, min(least, size))
    while i < len(runs):
        left = len(runs) - i
        n = max(least, min(size, math.ceil(left / (TASKS_PER_THREAD * max(1, threads)))))
        out.append(runs[i:i + n])
        i += n
    return out


class Outcome(tuple):
    """(ran, skipped, failed, wall s), with `kept_failed` (failed rows of an earlier process kept,
    --skip-failed) and `retried` (failed rows run again, part of ran)."""

    def __new__(cls, ran, skipped, failed, wall, kept_failed=0, retried=0):
        t = super().__new__(cls, (ran, skipped, failed, wall))
        t.kept_failed, t.retried = kept_failed, retried
        return t


def execute(plan, out, client, plant, controller, resume=False, on_row=None, skip_failed=False, writer=None,
            engine="native", per_task=None, binary=None):
    """Runs the plan's missing runs (and, on resume, its failed ones unless `skip_failed`) on a
    dask client; returns an Outcome (ran, skipped, failed, wall s). `writer`: a Writer already
    open on `out` (closed here), else one is opened. `engine`: "native" (`binary`, default the
    odin-sim of `plan.expander()`; `per_task` runs per task, default `guided_chunks`) or
    "fmpy" (one run per task; `plant` is used by it only)."""
    from distributed import as_completed

    if engine not in ENGINES:
        raise ValueError(f"engine {engine!r} is not one of {', '.join(ENGINES)}")
    if per_task is not None and per_task < 1:
        raise ValueError(f"runs per task must be at least 1, not {per_task}")
    started = time.perf_counter()
    if writer is None:
        writer = Writer(out, plan, resume, retry_failed=not skip_failed)
    try:
        todo = [r for r in plan["runs"] if r["id"] not in writer.done]
        metrics = plan["metrics"]
        if engine == "fmpy":
            futures = [client.submit(task, r, metrics, str(plant), str(controller), key=f"run-{r['id']}",
                                     pure=False) for r in todo]
        else:
            binary = str(binary or plans.expander())
            threads = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
            slices = (chunks(todo, per_task) if per_task else
                      guided_chunks(todo, runs_per_task(todo), threads, runs_per_task(todo, TAIL_STEPS)))
            # Submitted in order, with priorities to keep it: the big slices first, the small last.
            # native.task, not a function of this module: a worker then imports no fmpy.
            futures = [client.submit(native.task, c, metrics, str(controller), binary, key=f"runs-{c[0]['id']}-{len(c)}",
                                     pure=False, priority=len(slices) - k) for k, c in enumerate(slices)]
        failed = 0
        seen = set(writer.done)
        for fut in as_completed(futures):
            result = fut.result()
            for rid, r, ok in ([result] if engine == "fmpy" else result):
                if rid in seen:
                    continue
                seen.add(rid)
                writer.write(r)
                failed += not ok
                if on_row:
                    on_row(len(seen) - len(writer.done), len(todo))
    finally:
        writer.close()
    return Outcome(len(todo), len(plan["runs"]) - len(todo), failed, time.perf_counter() - started,
                   writer.kept_failed, writer.retried)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m odin_campaign", description=__doc__.split("\n\n")[0])
    ap.add_argument("file", type=pathlib.Path, help="campaign file (TOML, docs/campaigns.md)")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/campaign-dask"))
    ap.add_argument("--scheduler", help="address of a running scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: one per core)")
    ap.add_argument("--resume", action="store_true",
                    help="skip the runs finished in --out and run the failed ones again")
    ap.add_argument("--skip-failed", action="store_true",
                    help="with --resume: keep the failed runs as they are instead of running them again")
    ap.add_argument("--plant", type=pathlib.Path, default=ROOT / "target/fmu/OdinPlant.fmu")
    ap.add_argument("--controller", type=pathlib.Path, default=ROOT / "target/fmu/OdinRegionController.fmu")
    ap.add_argument("--engine", choices=ENGINES, default="native",
                    help="native: each task runs its runs through `odin-sim campaign --run-json` (the local runner's "
                         "code); fmpy: the Python lockstep loop through both FMUs (default: native)")
    ap.add_argument("--runs-per-task", type=int, default=None, metavar="N",
                    help="native engine: N runs per task (default: up to about %d simulated steps per task, "
                         "fewer towards the end of the campaign, down to about %d)" % (TASK_STEPS, TAIL_STEPS))
    ap.add_argument("--shard", metavar="I/N",
                    help="run only the I-th of N slices of the plan (I from 1 to N) into OUT/shard-I-of-N, as "
                         "`odin-sim campaign FILE --shard I/N` does; `odin-sim campaign merge` joins the folders")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    if a.skip_failed and not a.resume:
        ap.error("--skip-failed needs --resume")
    if a.runs_per_task is not None and a.runs_per_task < 1:
        ap.error(f"--runs-per-task must be at least 1, not {a.runs_per_task}")
    if a.runs_per_task is not None and a.engine != "native":
        ap.error("--runs-per-task is for --engine native (fmpy runs one run per task)")
    try:
        shard = plans.parse_shard(a.shard) if a.shard else None
        plan = plans.load(a.file, shard)
    except plans.PlanError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    if shard:
        a.out = plans.shard_folder(a.out, shard)
    # The native engine steps the rapier plant in process (the one OdinPlant.fmu holds): it needs
    # the controller FMU only.
    for p in (a.plant, a.controller) if a.engine == "fmpy" else (a.controller,):
        if not p.is_file():
            print(f"error: {p} not found: run `cargo xtask fmu` first", file=sys.stderr)
            return 1
    # The folder is opened (and locked) before a cluster is started: a refused folder costs nothing.
    try:
        writer = Writer(a.out, plan, a.resume, retry_failed=not a.skip_failed)
    except PlanMissing as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except (FolderError, FileExistsError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    import dask
    from distributed import Client, LocalCluster

    def progress(done, total):
        if not a.quiet:
            print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)

    # For the cluster's whole life: a nanny restarting a killed worker gives it the configuration
    # in force then.
    with dask.config.set({} if a.scheduler else QUIET_CLUSTER):
        if a.scheduler:
            client, cluster = Client(a.scheduler), None
        else:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        try:
            r = execute(plan, a.out, client, a.plant.resolve(), a.controller.resolve(), a.resume, progress,
                        skip_failed=a.skip_failed, writer=writer, engine=a.engine, per_task=a.runs_per_task,
                        binary=plans.expander().resolve())
        finally:
            client.close()
            if cluster:
                cluster.close()
    ran, skipped, failed, wall = r
    rate = ran / wall if wall > 0 else 0.0
    retried = f", {r.retried} of them failed before" if r.retried else ""
    kept = f" ({r.kept_failed} failed, kept by --skip-failed)" if r.kept_failed else ""
    total_failed = failed + r.kept_failed
    verdict = f"{total_failed} of {ran + skipped} runs failed: exit status 2" if total_failed else "every run ok"
    print(f"\n{ran + skipped} runs: {ran} ran ({failed} failed{retried}), {skipped} already done{kept}; {wall:.1f} s, "
          f"{rate:.2f} runs/s; wrote {a.out / 'results.csv'}; {verdict}")
    return 2 if total_failed else 0

