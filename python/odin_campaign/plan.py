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


def load(campaign_file):
    r = subprocess.run([str(expander()), "campaign", str(campaign_file), "--plan"], capture_output=True, text=True)
    if r.returncode != 0:
        raise PlanError(r.stderr.strip() or f"odin-sim campaign exited with {r.returncode}")
    plan = json.loads(r.stdout)
    if len(plan["runs"]) > MAX_RUNS:
        raise PlanError(f"{campaign_file}: {len(plan['runs'])} runs, more than the {MAX_RUNS} a campaign may have")
    return plan
