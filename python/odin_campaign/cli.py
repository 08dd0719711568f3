"""python -m odin_campaign FILE --out DIR [--scheduler tcp://host:port] [--workers N] [--resume]

Each run is one task keyed by its run id. A worker that dies takes its tasks with it; the
scheduler reruns them elsewhere (distributed's allowed-failures), and results are written once
per id, so nothing is lost or counted twice. Workers of a remote scheduler must see the FMUs at
the same paths (a shared file system)."""
import argparse
import pathlib
import sys
import time

from . import plan as plans
from .loop import simulate
from .results import Writer, row

ROOT = plans.ROOT


def task(run, metrics, plant, controller):
    try:
        values, wall = simulate(run, plant, controller)
        return run["id"], row(run, metrics, values, wall), True
    except Exception as e:  # an FMU error ends this run only, as in the Rust runner
        return run["id"], row(run, metrics, None, 0.0, error=f"{type(e).__name__}: {e}"), False


def execute(plan, out, client, plant, controller, resume=False, on_row=None):
    """Runs the plan's missing runs on a dask client; returns (ran, skipped, failed, wall s)."""
    from distributed import as_completed

    started = time.perf_counter()
    writer = Writer(out, plan, resume)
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
    return len(todo), len(plan["runs"]) - len(todo), failed, time.perf_counter() - started


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m odin_campaign", description=__doc__.split("\n\n")[0])
    ap.add_argument("file", type=pathlib.Path, help="campaign file (TOML, docs/campaigns.md)")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/campaign-dask"))
    ap.add_argument("--scheduler", help="address of a running scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=None, help="LocalCluster workers (default: one per core)")
    ap.add_argument("--resume", action="store_true", help="skip the runs already in --out")
    ap.add_argument("--plant", type=pathlib.Path, default=ROOT / "target/fmu/OdinPlant.fmu")
    ap.add_argument("--controller", type=pathlib.Path, default=ROOT / "target/fmu/OdinRegionController.fmu")
    ap.add_argument("--quiet", action="store_true")
    a = ap.parse_args(argv)
    try:
        plan = plans.load(a.file)
    except plans.PlanError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    for p in (a.plant, a.controller):
        if not p.is_file():
            print(f"error: {p} not found: run `cargo xtask fmu` first", file=sys.stderr)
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
        ran, skipped, failed, wall = execute(plan, a.out, client, a.plant.resolve(), a.controller.resolve(),
                                             a.resume, progress)
    except (FileExistsError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    finally:
        client.close()
        if cluster:
            cluster.close()
    rate = ran / wall if wall > 0 else 0.0
    print(f"\n{ran + skipped} runs: {ran} ran ({failed} failed), {skipped} already done; {wall:.1f} s, "
          f"{rate:.2f} runs/s; wrote {a.out / 'results.csv'}")
    return 2 if failed else 0
