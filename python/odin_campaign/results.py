"""results.csv, as `campaign/src/results.rs` writes it: the same columns, one flushed row per
run, keyed by run id; a folder holds one plan (its fingerprint is checked on resume)."""
import csv
import json
import math
import os
import pathlib

RESULTS, PLAN = "results.csv", "plan.json"
DESCRIPTION = ("id", "faults", "fault_time", "kappa_r", "theta_hat_fraction", "current_speed",
               "current_direction_deg", "f_max", "allocator", "law", "start_offset", "lost_rank")


def header(plan):
    return list(DESCRIPTION) + list(plan["metrics"]) + ["status", "wall_time_s"]


def _num(x):
    """Rust's Display of an f64 for the description columns (90.0 -> "90")."""
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def _metric(x):
    """A metric as text that reads back to the same double; NaN spelled as Rust spells it."""
    return "NaN" if math.isnan(x) else repr(x)


def row(run, metrics, values, wall, error=None):
    faults = "+".join(str(n) for n in run["fault_set"]) or "none"
    r = [run["id"], faults, "" if run["fault_time"] is None else _num(run["fault_time"]), _num(run["kappa_r"]),
         _num(run["theta_hat_fraction"]), _num(run["current_speed"]), _num(run["current_direction_deg"]),
         _num(run["f_max"]), str(run["allocator"]), str(run["law"]), run["start_offset"], "true" if run["lost_rank"] else "false"]
    if error is None:
        r += [_metric(values[m]) for m in metrics] + ["ok"]
    else:
        r += [""] * len(metrics) + ["error: " + " ".join(str(error).split())]
    return r + [f"{wall:.3f}"]


class Writer:
    """Appends rows; refuses to mix two plans or to start over a folder without `resume`."""

    def __init__(self, out, plan, resume):
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        path, plan_path = out / RESULTS, out / PLAN
        exists = path.exists()
        if exists and not resume:
            raise FileExistsError(f"{path} exists: pass --resume to continue that campaign, or choose another --out")
        if exists:
            old = json.loads(plan_path.read_text())
            if old.get("fingerprint") != plan["fingerprint"]:
                raise ValueError(f"{out} holds the results of another campaign")
        else:
            plan_path.write_text(json.dumps(plan, indent=2) + "\n")
        self.done = set()
        if exists:
            _cut_torn_line(path)
            with open(path, newline="") as f:
                rows = csv.reader(f)
                if next(rows, None) != header(plan):
                    raise ValueError(f"{path} has other columns than this campaign records")
                self.done = {r[0] for r in rows if r}
        self.file = open(path, "a", newline="")
        self.csv = csv.writer(self.file, lineterminator="\n")
        if not exists:
            self.write(header(plan))

    def write(self, r):
        self.csv.writerow(r)
        self.file.flush()
        os.fsync(self.file.fileno())

    def close(self):
        self.file.close()


def _cut_torn_line(path):
    data = path.read_bytes()
    last = data.rfind(b"\n")
    if last + 1 < len(data):
        with open(path, "r+b") as f:
            f.truncate(last + 1)
