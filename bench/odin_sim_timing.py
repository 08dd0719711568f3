"""Times the whole default experiment, `odin-sim --no-images --quiet` (4 runs x 300 s through the FMU,
in parallel with rayon), three ways, each with hyperfine (or a plain loop when it is missing):

  parallel    the default: rayon's pool, one thread per core;
  sequential  RAYON_NUM_THREADS=1: the four runs one after another, each with a core to itself;
  short       --duration 30 (faults 1 and 5 at 10 s, inside the run), parallel: the part of the wall time that does not scale with duration.

For each it reports the process wall time and CPU time, the per-run `wall_time_s` that odin-sim puts
in summary.json (the simulation loop alone: FMU instance, plant, recorder; not the CSV writing), the
real-time factor of each run (300 s / wall_time_s) and of the whole (4 x 300 s / process wall), and
the parallel speedup (sequential / parallel process wall). The load average is printed before and
after: other processes on the same two cores make the parallel numbers worse, never better.

Usage: python bench/odin_sim_timing.py [--runs 3] [--json OUT.json]   (after `cargo build --release --workspace --bins`
and `cargo xtask fmu`)
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
SIM = ROOT / "target" / "release" / "odin-sim"
FMU = ROOT / "target" / "fmu" / "OdinRegionController.fmu"


def loop_time(cmd, env, runs):
    """hyperfine's numbers by hand: wall and CPU seconds per run, after one warm-up."""
    walls, cpus = [], []
    for i in range(runs + 1):
        before = os.times()
        start = time.perf_counter()
        subprocess.run(cmd, env=env, check=True, stdout=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        after = os.times()
        if i > 0:
            walls.append(wall)
            cpus.append((after.children_user - before.children_user) + (after.children_system - before.children_system))
    return {"mean_s": sum(walls) / runs, "min_s": min(walls), "max_s": max(walls), "cpu_s": sum(cpus) / runs, "tool": "loop"}


def hyperfine_time(cmd, env, runs):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        shell_cmd = " ".join(cmd)
        subprocess.run(["hyperfine", "--warmup", "1", "--runs", str(runs), "--style", "none", "--export-json", out.name, shell_cmd],
                       env=env, check=True, stdout=subprocess.DEVNULL)
        r = json.loads(pathlib.Path(out.name).read_text())["results"][0]
    return {"mean_s": r["mean"], "min_s": r["min"], "max_s": r["max"], "cpu_s": r["user"] + r["system"], "tool": "hyperfine"}


def measure(label, extra_args, env_extra, runs, work):
    out = work / label
    cmd = [str(SIM), "--no-images", "--quiet", "--out", str(out), *extra_args]
    env = os.environ | env_extra
    timing = (hyperfine_time if shutil.which("hyperfine") else loop_time)(cmd, env, runs)
    summary = json.loads((out / "summary.json").read_text())
    duration = float(extra_args[extra_args.index("--duration") + 1]) if "--duration" in extra_args else 300.0
    per_run = {f"{r['case']}_{r['controller']}": {"wall_time_s": r["wall_time_s"], "real_time_factor": duration / r["wall_time_s"]} for r in summary}
    timing |= {"per_run": per_run, "simulated_s": duration * len(summary), "whole_real_time_factor": duration * len(summary) / timing["mean_s"]}
    return timing


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--json", type=pathlib.Path)
    args = ap.parse_args()
    for path, how in ((SIM, "cargo build --release --workspace --bins"), (FMU, "cargo xtask fmu")):
        if not path.exists():
            sys.exit(f"{path} is missing: run `{how}` first")

    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="odin-sim-timing-") as tmp:
        work = pathlib.Path(tmp)
        results = {
            "parallel": measure("parallel", [], {}, args.runs, work),
            "sequential": measure("sequential", [], {"RAYON_NUM_THREADS": "1"}, args.runs, work),
            "short": measure("short", ["--duration", "30", "--fault", "1@10", "--fault", "5@10"], {}, args.runs, work),
        }
    load_after = os.getloadavg()
    results["parallel_speedup"] = results["sequential"]["mean_s"] / results["parallel"]["mean_s"]
    results["loadavg_before"], results["loadavg_after"] = load_before, load_after
    results["nproc"] = os.cpu_count()

    print(f"nproc {os.cpu_count()}, load average before {load_before[0]:.2f}, after {load_after[0]:.2f}")
    for label in ("parallel", "sequential", "short"):
        r = results[label]
        print(f"{label:10s} wall mean {r['mean_s']:.3f} s (min {r['min_s']:.3f}, max {r['max_s']:.3f}), CPU {r['cpu_s']:.3f} s, "
              f"{r['simulated_s']:.0f} simulated s: {r['whole_real_time_factor']:.0f}x real time [{r['tool']}]")
        for name, p in r["per_run"].items():
            print(f"    {name:24s} loop {p['wall_time_s']:.3f} s  {p['real_time_factor']:6.0f}x real time")
    print(f"parallel speedup (sequential / parallel wall): {results['parallel_speedup']:.2f}")
    par = results["parallel"]
    print(f"target four runs < 5 s wall: {'met' if par['mean_s'] < 5 else 'NOT met'}; "
          f"each run >= 200x real time: {'met' if all(p['real_time_factor'] >= 200 for p in par['per_run'].values()) else 'NOT met'}")
    if args.json:
        args.json.write_text(json.dumps(results, indent=2))


if __name__ == "__main__":
    main()
