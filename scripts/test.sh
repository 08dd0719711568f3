#!/usr/bin/env bash
# The whole test suite: Rust unit and integration tests, then the Python end-to-end tests that
# load the FMUs with fmpy, libcosim and Ecos. Builds the FMUs and sets up .venv itself.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/system-packages.sh
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt

# The FMUs the Python tests and the closed-loop Rust tests load. Built with the test profile, so
# their dependencies are the ones `cargo test` compiles anyway (opt-level 3 for dependencies).
cargo xtask fmu --debug

cargo test --workspace
.venv/bin/python -m pytest -q tests
