"""The campaign summary on a hand-written results.csv: the heat map cells are the worst values
over the other axes except kappa_r (one pair of maps per kappa_r), symmetric, singles on the
diagonal; flagged runs are those outside the region or with lost rank."""
import csv
import math
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]

COLS = ["id", "faults", "fault_time", "kappa_r", "theta_hat_fraction", "current_speed", "current_direction_deg",
        "f_max", "lost_rank", "total_input_Ns", "max_region_f", "fraction_outside", "status", "wall_time_s"]


def test_summary_takes_the_worst_per_pair(tmp_path):
    from odin_campaign import summary
    rows = [
        ["a", "none", "", "0.25", "0.85", "0", "0", "100", "false", "50", "-0.1", "0", "ok", "0.1"],
        ["b", "1+5", "5", "0.25", "0.85", "0", "0", "100", "false", "70", "0.2", "0.1", "ok", "0.1"],
        ["c", "1+5", "5", "0.1", "0.85", "0", "0", "100", "false", "60", "0.3", "0", "ok", "0.1"],
        ["d", "2", "5", "0.25", "0.85", "0", "0", "100", "false", "55", "-0.2", "0", "ok", "0.1"],
        ["e", "1+2", "5", "0.25", "0.85", "0", "0", "100", "true", "80", "-0.05", "0", "ok", "0.1"],
        ["f", "3+4", "5", "0.25", "0.85", "0", "0", "100", "true", "", "", "", "error: x", "0.1"],
    ]
    with open(tmp_path / "results.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(COLS)
        w.writerows(rows)
    matrices, bad = summary.write(tmp_path)
    assert sorted(matrices) == ["0.1", "0.25"], "one pair of heat maps per kappa_r"
    f, u = matrices["0.25"]
    assert (f[0, 4], f[4, 0], u[0, 4], u[4, 0]) == (0.2, 0.2, 70.0, 70.0)
    assert (matrices["0.1"][0][0, 4], matrices["0.1"][1][0, 4]) == (0.3, 60.0)
    assert (f[1, 1], u[1, 1]) == (-0.2, 55.0)
    assert (f[0, 1], u[0, 1]) == (-0.05, 80.0)
    assert math.isnan(f[2, 3]) and math.isnan(f[6, 7])
    assert sorted(r["id"] for r in bad) == ["b", "e", "f"]
    assert (tmp_path / "summary.png").stat().st_size > 10_000
    text = (tmp_path / "summary.md").read_text()
    assert "| 1+5 | 0.2 | 70.00 |" in text and "| 1+5 | 0.3 | 60.00 |" in text


def test_after_fault_metrics_are_preferred(tmp_path):
    """With the `_after_fault` columns present, the start-up transient (whole-run max_region_f and
    fraction_outside, > 0 in every run) neither fills the heat map nor flags a run."""
    from odin_campaign import summary
    cols = COLS[:9] + ["allocator", "total_input_Ns", "max_region_f", "fraction_outside",
                       "max_region_f_after_fault", "fraction_outside_after_fault", "status", "wall_time_s"]
    rows = [
        ["a", "none", "", "0.25", "0.85", "0", "0", "100", "false", "0", "50", "0.4", "0.01", "NaN", "NaN", "ok", "0.1"],
        ["b", "1+5", "5", "0.25", "0.85", "0", "0", "100", "false", "0", "70", "0.4", "0.02", "-0.01", "0.0", "ok", "0.1"],
        ["c", "1+5", "5", "0.25", "0.85", "0", "0", "5", "false", "2", "60", "0.4", "0.03", "0.02", "0.1", "ok", "0.1"],
        ["d", "3", "5", "0.25", "0.85", "0", "0", "100", "false", "0", "55", "0.4", "0.01", "-0.03", "0.0", "ok", "0.1"],
    ]
    with open(tmp_path / "results.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        w.writerows(rows)
    matrices, bad = summary.write(tmp_path)
    f, u = matrices["0.25"]
    assert (f[0, 4], f[2, 2], u[0, 4]) == (0.02, -0.03, 70.0)
    assert [r["id"] for r in bad] == ["c"]
    text = (tmp_path / "summary.md").read_text()
    assert "worst max_region_f_after_fault" in text and "| c | 1+5 | 5 | 0.25 | 2 | 5 |" in text


def test_odin_campaign_is_installed_not_found_through_the_path():
    """`pip install -e python` (scripts/test.sh) makes the package importable from anywhere:
    from another directory and without PYTHONPATH, this interpreter finds the repository's copy."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    r = subprocess.run([sys.executable, "-c", "import odin_campaign; print(odin_campaign.__file__)"],
                       cwd="/", env=env, capture_output=True, text=True)
    assert r.returncode == 0, f"odin_campaign is not installed (pip install -e python): {r.stderr}"
    assert pathlib.Path(r.stdout.strip()).resolve() == ROOT / "python" / "odin_campaign" / "__init__.py"


def test_ten_thousand_rows_in_seconds_with_the_worst_of_each_pair(tmp_path):
    """A Monte Carlo campaign's size (10,000 rows, every single and pair fault, two kappa_r): the
    summary takes seconds, and each cell is the worst of its runs as a plain loop over the rows
    finds it."""
    import random
    import time
    from odin_campaign import summary
    rng = random.Random(1)
    faults = [str(i) for i in range(1, 9)] + [f"{i}+{j}" for i in range(1, 9) for j in range(i + 1, 9)]
    cols = COLS[:9] + ["total_input_Ns", "max_region_f", "fraction_outside", "max_region_f_after_fault",
                       "fraction_outside_after_fault", "status", "wall_time_s"]
    rows = []
    for n in range(10_000):
        f = rng.choice(faults + ["none"])
        rows.append([f"r{n}", f, "" if f == "none" else "120", rng.choice(["0.25", "0.001"]), "0.85",
                     str(rng.choice([0.0, 0.1, 0.2])), "0", "100", "false", repr(rng.uniform(700, 2000)),
                     repr(rng.uniform(-0.3, 0.3)), repr(rng.random() * 0.5),
                     "NaN" if f == "none" else repr(rng.uniform(-0.3, 0.3)),
                     "NaN" if f == "none" else repr(rng.random() * 0.3), "ok", "0.4"])
    with open(tmp_path / "results.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        w.writerows(rows)
    start = time.perf_counter()
    matrices, bad = summary.write(tmp_path)
    seconds = time.perf_counter() - start
    assert seconds < 20, f"the summary of 10,000 rows took {seconds:.1f} s"
    worst = {}
    for r in rows:
        if r[1] == "none":
            continue
        ts = sorted(int(t) - 1 for t in r[1].split("+"))
        cell = (r[3], ts[0], ts[-1])
        e, u = float(r[12]), float(r[9])
        old = worst.get(cell, (-math.inf, -math.inf))
        worst[cell] = (max(old[0], e), max(old[1], u))
    assert len(worst) == 2 * 36
    for (kappa, i, j), (e, u) in worst.items():
        f_m, u_m = matrices[kappa]
        assert (f_m[i, j], f_m[j, i], u_m[i, j], u_m[j, i]) == (e, e, u, u), (kappa, i, j)
    assert len(bad) == sum(1 for r in rows if r[1] != "none" and float(r[13]) > 0)
    print(f"summary of 10,000 rows: {seconds:.2f} s")
