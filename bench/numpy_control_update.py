"""Times one control update (law (21)+(22) and allocation (20)) three ways on the same state:

1. numpy: tests/odin_numpy.py's law() + allocate(), the independent implementation the tests use;
2. fmpy's low-level API on the real OdinRegionController.fmu: fmi2SetReal of the 38 inputs a master
   sets (eta, nu, thruster_health, eta_d and its two derivatives), then fmi2GetReal of F_th, which
   makes the FMU evaluate the law and the allocation (direct feedthrough);
3. the same with fmi2DoStep(0.01 s) added, i.e. one full master step from Python.

Before timing it checks that the FMU's F_th equals numpy's forces on this state, so both time the
same computation. If the Rust criterion benchmark has run (cargo bench -p region-control --bench
control_update), its estimate of `Controller::outputs` is read from target/criterion and the ratios
against it are printed.

Usage: python bench/numpy_control_update.py [--json OUT.json] [--repeat 7]
"""
import argparse
import json
import os
import pathlib
import sys
import timeit

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
import odin_numpy as ref  # noqa: E402

FMU = ROOT / "target" / "fmu" / "OdinRegionController.fmu"
CRITERION = ROOT / "target" / "criterion"
T = 12.3
H = 0.01


def bench_state():
    """The state of region-control/benches/control_update.rs: off the path, moving, f > 0."""
    pos, vel, acc = ref.scenario_path(T)
    eta = pos + np.array([0.3, -0.2, 0.1, 0.02, -0.03, 0.05])
    nu = np.array([0.2, -0.1, 0.05, 0.01, 0.02, -0.01])
    reference = (pos, vel, acc, np.ones(6), np.zeros(6), np.zeros(6))
    return eta, nu, reference


def per_call(fn, repeat):
    """Seconds per call: the median and the minimum over `repeat` rounds of about 0.3 s each."""
    timer = timeit.Timer(fn)
    number, _ = timer.autorange()
    number = max(1, int(number * 1.5))
    rounds = np.array(timer.repeat(repeat=repeat, number=number)) / number
    return {"median_s": float(np.median(rounds)), "min_s": float(rounds.min()), "calls_per_round": number}


def numpy_update(eta, nu, reference, health):
    out = ref.law(eta, nu, reference, ref.THETA_HAT_0, **ref.DEFAULTS)
    forces, _ = ref.allocate(out["tau"], health)
    return forces


class Controller:
    """fmpy's FMU2Slave with the value references the master uses."""

    def __init__(self, path):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        md = read_model_description(str(path))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        names = lambda p, n: [vr[f"{p}[{i}]"] for i in range(1, n + 1)]  # noqa: E731
        self.inputs = names("eta", 6) + names("nu", 6) + names("thruster_health", 8) + names("eta_d", 6) + names("eta_d_dot", 6) + names("eta_d_ddot", 6)
        self.f_th = names("F_th", 8)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
        self.fmu.instantiate(loggingOn=False)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.t = 0.0

    def update(self, values):
        self.fmu.setReal(self.inputs, values)
        return self.fmu.getReal(self.f_th)

    def step(self, values):
        forces = self.update(values)
        self.fmu.doStep(self.t, H)
        self.t += H
        return forces

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def rust_estimate(group, name):
    """Criterion's estimate (s) for a benchmark id (the slope it prints, else the mean), or None if
    that bench has not run."""
    for bench_json in CRITERION.glob(f"{group}/*/new/benchmark.json"):
        if json.loads(bench_json.read_text()).get("function_id") == name:
            est = json.loads((bench_json.parent / "estimates.json").read_text())
            return est["slope" if est.get("slope") else "mean"]["point_estimate"] * 1e-9
    return None


def blas_info():
    info = {k: os.environ.get(k) for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    try:
        from threadpoolctl import threadpool_info

        info["threadpools"] = [{k: p.get(k) for k in ("internal_api", "version", "architecture", "num_threads")} for p in threadpool_info()]
    except ImportError:
        info["threadpools"] = "threadpoolctl not installed"
    return info


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", type=pathlib.Path, help="also write the results here")
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    if not FMU.exists():
        sys.exit(f"{FMU} is missing: run `cargo xtask fmu` first")

    eta, nu, reference = bench_state()
    health = np.ones(8)
    values = [float(v) for v in np.concatenate([eta, nu, health, *reference[:3]])]

    expected = numpy_update(eta, nu, reference, health)
    ctrl = Controller(FMU)
    got = np.array(ctrl.update(values))
    if not np.allclose(got, expected, rtol=1e-9, atol=1e-9):
        sys.exit(f"the FMU and numpy disagree on this state, so timing them together means nothing:\n  FMU   {got}\n  numpy {expected}")

    results = {
        "numpy law + allocate": per_call(lambda: numpy_update(eta, nu, reference, health), args.repeat),
        "fmpy setReal(38) + getReal(F_th)": per_call(lambda: ctrl.update(values), args.repeat),
        "fmpy setReal(38) + getReal(F_th) + doStep": per_call(lambda: ctrl.step(values), args.repeat),
    }
    ctrl.close()
    rust = rust_estimate("control_update", "outputs (law + allocation)")

    print(f"numpy {np.__version__}, BLAS: {blas_info()}")
    for name, r in results.items():
        print(f"{name:44s} median {r['median_s'] * 1e6:9.2f} us   min {r['min_s'] * 1e6:9.2f} us")
    numpy_s = results["numpy law + allocate"]["median_s"]
    fmpy_s = results["fmpy setReal(38) + getReal(F_th)"]["median_s"]
    print(f"numpy / fmpy-through-FMU: {numpy_s / fmpy_s:.1f}x")
    ratios = {"numpy_over_fmpy": numpy_s / fmpy_s}
    if rust is None:
        print("no criterion estimate for control_update/outputs: run `cargo bench -p region-control --bench control_update` for the Rust ratio")
    else:
        ratios |= {"numpy_over_rust": numpy_s / rust, "fmpy_over_rust": fmpy_s / rust}
        print(f"Rust Controller::outputs (criterion estimate): {rust * 1e9:.0f} ns")
        print(f"numpy / Rust: {numpy_s / rust:.0f}x (target >= 50x: {'met' if numpy_s / rust >= 50 else 'NOT met'})")
        print(f"fmpy-through-FMU / Rust: {fmpy_s / rust:.0f}x")
    if args.json:
        args.json.write_text(json.dumps({"results": results, "rust_outputs_s": rust, "ratios": ratios, "blas": blas_info()}, indent=2))


if __name__ == "__main__":
    main()
