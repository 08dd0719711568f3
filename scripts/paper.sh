#!/usr/bin/env bash
# The main job: the paper's experiment end to end with scenario.md's defaults. Builds the FMUs
# (release), runs both cases x region and conventional control through the controller FMU,
# writes out/*.csv, out/summary.json, out/*.png and prints Table 1; then the same with law 1 into
# out/law1/. Extra arguments go to odin-sim (see `odin-sim --help`) and skip the law 1 run.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only what the job needs at run time (not the other platforms' toolchains and emulators, which
# the tests and scripts/release.sh install). The 3D scenes need a Vulkan driver (Mesa's lavapipe
# without a GPU); without one odin-sim still writes the CSVs and plots and exits 3 with a
# one-line message.
scripts/system-packages.sh runtime || echo "continuing without them: 3D scenes need mesa-vulkan-drivers" >&2
cargo xtask fmu
# The one binary, odin-sim (run, render, campaign), in target/release. The same selection as
# `cargo build --release --workspace --bins`, so that a later build of it finds everything fresh.
cargo build --release --quiet --workspace --bins
target/release/odin-sim "$@"
# With no arguments, the same experiment with law 1 (the robust region law, docs/controller.md)
# into out/law1/, so its Table 1 and figures sit beside the paper's law's.
if [ $# -eq 0 ]; then
  echo
  echo "Law 1 (the robust region law), the same two cases, into out/law1/:"
  target/release/odin-sim --law 1 --out out/law1 --quiet
fi
