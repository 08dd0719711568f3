# Sourced by the whole-process benchmark scripts (bench/record_every.sh, bench/max_substep.sh):
# the binaries they time (ODIN_SIM, ODIN_CONTROLLER_FMU override the release build and the FMU of
# `cargo xtask fmu`), the number of rounds (the script's first argument, default 3), a scratch
# folder removed at exit, and the closed-loop steps of the default experiment (4 runs x 30,001
# samples) that CPU time is divided by.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sim="${ODIN_SIM:-$root/target/release/odin-sim}"
fmu="${ODIN_CONTROLLER_FMU:-$root/target/fmu/OdinRegionController.fmu}"
rounds="${1:-3}"
for f in "$sim" "$fmu"; do [[ -e "$f" ]] || { echo "$f is missing: cargo build --release -p odin-sim; cargo xtask fmu" >&2; exit 1; }; done
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
steps=$((4 * 30001))
