"""The plan of a campaign, from the Rust expander: validation (with line and key) and the seeded
draw exist once, in `campaign/src/file.rs` and `campaign/src/plan.rs`."""
import json
import os
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


class PlanError(Exception):
    pass


def expander():
    """The odin-campaign binary: $ODIN_CAMPAIGN, else the workspace's debug or release build."""
    env = os.environ.get("ODIN_CAMPAIGN")
    if env:
        return pathlib.Path(env)
    for profile in ("debug", "release"):
        p = ROOT / "target" / profile / "odin-campaign"
        if p.is_file():
            return p
    raise PlanError("odin-campaign not found: build it with `cargo build -p campaign` or set ODIN_CAMPAIGN")


def load(campaign_file):
    r = subprocess.run([str(expander()), str(campaign_file), "--plan"], capture_output=True, text=True)
    if r.returncode != 0:
        raise PlanError(r.stderr.strip() or f"odin-campaign exited with {r.returncode}")
    return json.loads(r.stdout)
