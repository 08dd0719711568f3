"""The same campaign with the local runner (`odin-sim campaign FILE --threads 2`) and with the Dask
runner (`python -m odin_campaign FILE --workers 2`, a LocalCluster of 2 workers x 1 thread, the
native engine unless `--engine fmpy`), interleaved (local first in odd rounds, Dask first in even
ones, so that a drift of the machine's speed hits both) and repeated; prints for each round the
runs/s each runner reports (runs / the campaign's wall time; Dask's leaves out the cluster's
start, which the end-to-end wall time includes) and the ratio Dask / local, then the totals over
every round. Every Dask results.csv is compared with the local one of its round: the same text in
every row but the wall time.

It also measures the native engine's cost per task: an `odin-sim campaign --run-json` call with no
run (process start, FMU unpacked and loaded, exit), and a one-run call against that run's own
`wall_time_s`.

Usage: python bench/dask_vs_local.py [FILE (campaigns/full.toml)] [--rounds 2] [--binary B] [--controller FMU]
    [--engine native|fmpy] [--runs-per-task N]
(after `cargo build --release --workspace --bins` and `cargo xtask fmu`; B is the odin-sim binary)."""
import argparse
import json
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def rows(path):
    lines = pathlib.Path(path).read_text().splitlines()
    return {line.split(",", 1)[0]: line.rsplit(",", 1)[0] for line in lines[1:]}


def rate(stdout, what):
    m = re.search(r"(\d+) runs: (\d+) ran .*?; ([\d.]+) s, ([\d.]+) runs/s", stdout)
    if not m:
        sys.exit(f"{what}: no summary line in its output:\n{stdout[-2000:]}")
    return int(m.group(2)), float(m.group(3)), float(m.group(4))


def run(cmd, env, what):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"{what} exited with {p.returncode}:\n{p.stderr[-3000:]}")
    ran, _, per_s = rate(p.stdout, what)
    # The runner prints its seconds to 0.1 s, its runs/s to 0.01: the campaign's time from the latter.
    return {"ran": ran, "seconds": ran / per_s, "runs_per_s": per_s, "end_to_end_s": wall}


def overhead(binary, controller, plan_runs, metrics, n=20):
    empty = []
    for _ in range(n):
        t0 = time.perf_counter()
        subprocess.run([str(binary), "campaign", "--run-json", "--fmu", str(controller)], input="", capture_output=True, check=True)
        empty.append(time.perf_counter() - t0)
    extra = []
    for r in plan_runs[:5]:
        t0 = time.perf_counter()
        p = subprocess.run([str(binary), "campaign", "--run-json", "--fmu", str(controller), "--metrics", ",".join(metrics)],
                           input=json.dumps(r) + "\n", capture_output=True, text=True, check=True)
        total = time.perf_counter() - t0
        extra.append(total - json.loads(p.stdout)["wall_time_s"])
    return statistics.median(empty), statistics.median(extra)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("file", nargs="?", type=pathlib.Path, default=ROOT / "campaigns" / "full.toml")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--binary", type=pathlib.Path, default=ROOT / "target" / "release" / "odin-sim")
    ap.add_argument("--controller", type=pathlib.Path, default=ROOT / "target" / "fmu" / "OdinRegionController.fmu")
    ap.add_argument("--plant", type=pathlib.Path, default=ROOT / "target" / "fmu" / "OdinPlant.fmu")
    ap.add_argument("--engine", choices=("native", "fmpy"), default="native")
    ap.add_argument("--runs-per-task", type=int, default=None)
    a = ap.parse_args()
    if a.rounds < 1:
        ap.error("--rounds must be at least 1")
    for p in (a.binary, a.controller):
        if not p.is_file():
            sys.exit(f"{p} not found (cargo build --release --workspace --bins; cargo xtask fmu)")
    env = dict(os.environ, ODIN_SIM=str(a.binary.resolve()))
    plan = json.loads(subprocess.run([str(a.binary), "campaign", str(a.file), "--plan"], capture_output=True, text=True,
                                     check=True).stdout)
    n = len(plan["runs"])
    print(f"{a.file}: {n} runs x {plan['runs'][0]['duration']:g} s; binary {a.binary}; controller {a.controller}; "
          f"engine {a.engine}; {os.cpu_count()} CPUs; load average {load()}")
    empty, extra = overhead(a.binary, a.controller, plan["runs"], plan["metrics"])
    print(f"--run-json per call: {empty * 1e3:.1f} ms with no run (start, FMU unpacked and loaded, exit); "
          f"{extra * 1e3:.1f} ms beyond the run's own wall time with one run (median of 5)")
    dask_flags = ["--engine", a.engine] + (["--runs-per-task", str(a.runs_per_task)] if a.runs_per_task else [])
    results = {"local": [], "dask": []}
    with tempfile.TemporaryDirectory(prefix="dask-vs-local-") as tmp:
        tmp = pathlib.Path(tmp)
        for k in range(1, a.rounds + 1):
            local_out, dask_out = tmp / f"local-{k}", tmp / f"dask-{k}"
            steps = {
                "local": lambda: run([str(a.binary), "campaign", str(a.file), "--out", str(local_out), "--threads", "2", "--quiet",
                                      "--fmu", str(a.controller)], env, "local runner"),
                "dask": lambda: run([sys.executable, "-m", "odin_campaign", str(a.file), "--out", str(dask_out),
                                     "--workers", "2", "--quiet", "--controller", str(a.controller), "--plant",
                                     str(a.plant)] + dask_flags, env, "Dask runner"),
            }
            order = ["local", "dask"] if k % 2 else ["dask", "local"]
            got = {}
            for name in order:
                before = load()
                got[name] = steps[name]()
                got[name]["load"] = f"{before} -> {load()}"
                results[name].append(got[name])
            same = rows(local_out / "results.csv") == rows(dask_out / "results.csv")
            if not same:
                sys.exit(f"round {k}: the Dask results.csv differs from the local one")
            print(f"round {k} ({' then '.join(order)}): local {got['local']['runs_per_s']:.2f} runs/s "
                  f"({got['local']['seconds']:.1f} s, end to end {got['local']['end_to_end_s']:.1f} s, load "
                  f"{got['local']['load']}); Dask {got['dask']['runs_per_s']:.2f} runs/s ({got['dask']['seconds']:.1f} s, "
                  f"end to end {got['dask']['end_to_end_s']:.1f} s, load {got['dask']['load']}); ratio "
                  f"{got['dask']['runs_per_s'] / got['local']['runs_per_s']:.1%}; rows identical: {same}")
    tot = {k: (sum(r["ran"] for r in v), sum(r["seconds"] for r in v), sum(r["end_to_end_s"] for r in v))
           for k, v in results.items()}
    lr, dr = tot["local"][0] / tot["local"][1], tot["dask"][0] / tot["dask"][1]
    le, de = tot["local"][0] / tot["local"][2], tot["dask"][0] / tot["dask"][2]
    print(f"all {a.rounds} rounds: local {lr:.2f} runs/s, Dask {dr:.2f} runs/s, ratio {dr / lr:.1%} "
          f"(end to end, process and cluster start included: {le:.2f} and {de:.2f} runs/s, {de / le:.1%})")


if __name__ == "__main__":
    main()
