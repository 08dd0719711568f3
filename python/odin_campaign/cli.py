"""python -m odin_campaign FILE --out DIR [--scheduler tcp://host:port] [--workers N] [--resume [--skip-failed]]

Each run is one task keyed by its run id. A worker that dies takes its tasks with it; the
scheduler reruns them elsewhere (distributed's allowed-failures), and results are written once
per id, so nothing is lost or counted twice. Workers of a remote scheduler must see the FMUs at
the same paths (a shared file system). Exit status: 0 every run of the plan ok; 2 some run failed, or
--resume on a folder without its plan.json; 1 another error (a bad file, a missing FMU, a folder
another campaign process holds)."""
import argparse
import pathlib
import sys
import time

from . import plan as plans
from .loop import simulate
from .results import FolderError, PlanMissing, Writer, row

ROOT = plans.ROOT


def task(run, metrics, plant, controller):
    try:
        values, wall = simulate(run, plant, controller)
        return run["id"], row(run, metrics, values, wall), True
    except Exception as e:  # an FMU error ends this run only, as in the Rust runner
        return run["id"], row(run, metrics, None, 0.0, error=f"{type(e).__name__}: {e}"), False


class Outcome(tuple):
    """(ran, skipped, failed, wall s), with `kept_failed` (failed rows of an earlier process kept,
    --skip-failed) and `retried` (failed rows run again, part of ran)."""

    def __new__(cls, ran, skipped, failed, wall, kept_failed=0, retried=0):
        t = super().__new__(cls, (ran, skipped, failed, wall))
        t.kept_failed, t.retried = kept_failed, retried
        return t


def execute(plan, out, client, plant, controller, resume=False, on_row=None, skip_failed=False, writer=None):
    """Runs the plan's missing runs (and, on resume, its failed ones unless `skip_failed`) on a
    dask client; returns an Outcome (ran, skipped, failed, wall s). `writer`: a Writer already
    open on `out` (closed here), else one is opened."""
    from distributed import as_completed

    started = time.perf_counter()
    if writer is None:
        writer = Writer(out, plan, resume, retry_failed=not skip_failed)
    try:
        todo = [r for r in plan["runs"] if r["id"] not in writer.done]
        futures = [client.submit(task, r, plan["metrics"], str(plant), str(controller), key=f"run-{r['id']}",
                                 pure=False) for r in todo]
        failed = 0
        seen = set(writer.done)
        for fut in as_completed(futures):
            rid, r, ok = fut.result()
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
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    if a.skip_failed and not a.resume:
        ap.error("--skip-failed needs --resume")
    try:
        plan = plans.load(a.file)
    except plans.PlanError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    for p in (a.plant, a.controller):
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
    from distributed import Client, LocalCluster

    if a.scheduler:
        client, cluster = Client(a.scheduler), None
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)

    def progress(done, total):
        if not a.quiet:
            print(f"\r{done}/{total} runs", end="", file=sys.stderr, flush=True)

    try:
        r = execute(plan, a.out, client, a.plant.resolve(), a.controller.resolve(), a.resume, progress,
                    skip_failed=a.skip_failed, writer=writer)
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

