#!/usr/bin/env bash
# The whole test suite: Rust unit and integration tests, then the Python end-to-end tests that
# load the FMUs with fmpy, libcosim and Ecos. Builds the FMUs and sets up .venv itself.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step's time in the log, to keep the suite inside its budget (30 minutes on 2 cores).
timed() {
  local start=$SECONDS
  "$@"
  echo "[test.sh] $((SECONDS - start)) s: $*" >&2
}

timed scripts/system-packages.sh
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r tests/requirements.txt
# The Dask campaign runner (python/pyproject.toml), editable: the tests import odin_campaign and run
# `python -m odin_campaign` without PYTHONPATH.
.venv/bin/python -m pip install -q --disable-pip-version-check -e python

# The HTML report's plotly.js, pinned by digest, into report/vendor/ before anything is built: the
# report crate embeds it at build time (a second run finds it there and needs no network).
scripts/vendor-js.py

# Formatting (rustfmt.toml) and lints, before anything is built for the tests (rustup's default
# profile has both; a minimal one gets them here).
for tool in rustfmt clippy; do
  if ! cargo "${tool/rustfmt/fmt}" --version >/dev/null 2>&1; then rustup component add "$tool"; fi
done
timed cargo fmt --all --check
timed cargo clippy --workspace --all-targets --quiet -- -D warnings

# The FMUs the Python tests and the closed-loop Rust tests load. Built with the test profile, so
# their dependencies are the ones `cargo test` compiles anyway (optimised: Cargo.toml's profiles).
timed cargo xtask fmu --debug

# The FMUs for every platform (release libraries, what scripts/release.sh ships), apart in
# target/fmu-platforms: tests/test_platforms.py runs them under wine and qemu-user and checks the
# macOS ones statically. Only the packages it checks: the closed-loop and navigation FMUs would
# add 3 minutes of the suite's time on 2 cores to the 8 these take (docs/fmi.md, "Cost").
timed scripts/cross-toolchains.sh
timed cargo xtask fmu --debug --platforms all --out target/fmu-platforms \
  --packages controller-fmu,plant-fmu,dahlquist-fmu
export ODIN_REQUIRE_PLATFORMS=1

timed cargo test --workspace
# --durations: the slowest tests in every log, to keep the suite inside its time budget.
timed .venv/bin/python -m pytest -q -rs --durations=25 tests
echo "[test.sh] the whole suite: $SECONDS s" >&2
