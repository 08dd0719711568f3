"""Prints the criterion estimates of the control and FMU benchmarks as a markdown table, each with
its ratio to the 6x6 matrix-vector baseline measured in the same `control_update` run, and the
FMI overhead ratio of `fmu_do_step`. Reads target/criterion/*/*/new/{benchmark,estimates}.json, so
run the benches first:

    cargo bench -p region-control --bench control_update -- --warm-up-time 1 --measurement-time 3
    cargo bench -p sim --bench fmu_do_step -- --warm-up-time 1 --measurement-time 3

Usage: python bench/criterion_summary.py [--json OUT.json]
"""
import argparse
import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
CRITERION = ROOT / "target" / "criterion"
GROUPS = ("control_update", "baseline", "fmu_step")
BASELINE = "baseline/mat6 * vec6"
FMI = "fmu_step/FMI: set inputs + get F_th + fmi2DoStep"
IN_PROCESS = "fmu_step/in process: outputs + advance (same work)"


def estimates():
    out = {}
    for group in GROUPS:
        for bench_json in sorted(CRITERION.glob(f"{group}/*/new/benchmark.json")):
            full_id = json.loads(bench_json.read_text())["full_id"]
            est = json.loads((bench_json.parent / "estimates.json").read_text())
            # The slope of time against iteration count is what criterion prints for its linear
            # sampling; the mean of per-sample averages when it sampled flat.
            kind = "slope" if est.get("slope") else "mean"
            ci = est[kind]["confidence_interval"]
            out[full_id] = {"estimate": kind, "ns": est[kind]["point_estimate"], "lo_ns": ci["lower_bound"], "hi_ns": ci["upper_bound"],
                            "median_ns": est["median"]["point_estimate"]}
    return out


def fmt(ns):
    return f"{ns / 1000:.2f} µs" if ns >= 1000 else f"{ns:.1f} ns"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", type=pathlib.Path)
    args = ap.parse_args()
    est = estimates()
    if not est:
        sys.exit(f"no criterion results under {CRITERION}: run the benches first (see --help)")
    base = est.get(BASELINE, {}).get("ns")
    print("| benchmark | estimate (95 % CI) | median | × mat6·vec6 |")
    print("| --- | --- | --- | --- |")
    for name, e in est.items():
        ratio = f"{e['ns'] / base:.0f}" if base else "n/a"
        print(f"| {name} | {fmt(e['ns'])} {e['estimate']} ({fmt(e['lo_ns'])} – {fmt(e['hi_ns'])}) | {fmt(e['median_ns'])} | {ratio} |")
    ratios = {}
    if FMI in est and IN_PROCESS in est:
        ratios["fmi_over_in_process"] = est[FMI]["ns"] / est[IN_PROCESS]["ns"]
        print(f"\nFMI step / in-process step: {ratios['fmi_over_in_process']:.2f}")
    if args.json:
        args.json.write_text(json.dumps({"estimates": est, "ratios": ratios}, indent=2))


if __name__ == "__main__":
    main()
