"""The plan of a campaign, from the Rust expander: validation (with line and key) and the seeded
draw exist once, in `campaign/src/file.rs` and `campaign/src/plan.rs`."""
import json
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


# The most runs a campaign may have (campaign/src/file.rs, MAX_RUNS): the Rust expander refuses
# a larger cross product from the axes' lengths, before building it, with the file and key.
MAX_RUNS = 1_000_000


class PlanError(Exception):
    pass


def expander():
    """The odin-sim binary (whose `campaign` subcommand expands plans and runs runs): $ODIN_SIM,
    else the workspace's debug or release build."""
    env = os.environ.get("ODIN_SIM")
    if env:
        return pathlib.Path(env)
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "odin-sim"
        if p.is_file():
            return p
    raise PlanError("odin-sim not found: build it with `cargo build --release --workspace --bins` or set ODIN_SIM")


def load(campaign_file, shard=None):
    """The plan of `campaign_file` (with `shard` = (I, N): its I-th of N slices, 1-based, as
    `odin-sim campaign FILE --shard I/N` runs it). Each run's `ocean`, an index of the plan's
    `oceans` in the JSON, is that ocean's object here (one object shared by its runs), as
    `--run-json` reads a run; `to_json` writes the indexes back."""
    flags = ["--shard", f"{shard[0]}/{shard[1]}"] if shard else []
    r = subprocess.run([str(expander()), "campaign", str(campaign_file), "--plan", *flags], capture_output=True, text=True)
    if r.returncode != 0:
        raise PlanError(r.stderr.strip() or f"odin-sim campaign exited with {r.returncode}")
    plan = json.loads(r.stdout)
    if len(plan["runs"]) > MAX_RUNS:
        raise PlanError(f"{campaign_file}: {len(plan['runs'])} runs, more than the {MAX_RUNS} a campaign may have")
    oceans = plan.get("oceans", [])
    for run in plan["runs"]:
        if "ocean" in run:
            run["ocean"] = oceans[run["ocean"]]
    return plan


def to_json(plan):
    """plan.json's text of a plan from `load`: each run's ocean as its index in `oceans` again."""
    index = {id(o): i for i, o in enumerate(plan.get("oceans", []))}
    runs = [dict(r, ocean=index[id(r["ocean"])]) if "ocean" in r else r for r in plan["runs"]]
    return json.dumps(dict(plan, runs=runs), indent=2) + "\n"


def shard_folder(out, shard):
    """The folder of shard (I, N) in `out`, as `odin-sim campaign --shard I/N` names it."""
    return pathlib.Path(out) / f"shard-{shard[0]}-of-{shard[1]}"


def parse_shard(text):
    """"I/N" with 1 <= I <= N (campaign/src/shard.rs's rule)."""
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        raise PlanError(f"'{text}' is not a shard (I/N, I from 1 to N)") from None
    if not 1 <= i <= n:
        raise PlanError(f"'{text}' is not a shard: I must be from 1 to N")
    return i, n
