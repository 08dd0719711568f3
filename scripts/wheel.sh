#!/usr/bin/env bash
# The Python wheel target/wheels/odin_region-<version>-<platform>.whl (wheel/pyproject.toml):
# `odin-sim` as its console program, the FMUs and the SSP of target/fmu as package data of
# `odin_region`, and the Dask campaign runner `odin_campaign`. Builds the FMUs first if they are
# missing; maturin builds odin-sim in the release profile, as scripts/paper.sh does.
# maturin packs only Python packages under its pyproject.toml's folder, so the wheel's tree is
# assembled in target/wheel-build and built there. Extra arguments go to `maturin build`; with a
# `--profile NAME` among them it builds that cargo profile instead of --release (the tests use
# `--profile dev --strip`: the build `cargo test` has made already, so a fresh machine does not
# pay a second, release build of the workspace).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
fmus=(OdinRegionController OdinRegionController3 OdinPlant OdinPlant3 OdinNavigation OdinNavigation3
  OdinClosedLoop OdinClosedLoop3)
build=target/wheel-build
stage=$build/python/odin_region/fmu

echo "wheel: [1/4] maturin"
if [ ! -x .venv/bin/python ]; then python3 -m venv .venv; fi
if ! .venv/bin/maturin --version >/dev/null 2>&1; then
  .venv/bin/python -m pip install -q --disable-pip-version-check "maturin>=1.16,<2"
fi

# The HTML report's plotly.js (pinned by digest), so that the wheel's odin-sim can write
# report.html: the report crate embeds it when odin-sim is built.
scripts/vendor-js.py

echo "wheel: [2/4] FMUs"
for f in "${fmus[@]/%/.fmu}" OdinClosedLoop.ssp; do
  if [ ! -f "target/fmu/$f" ]; then
    echo "wheel: target/fmu/$f is missing: cargo xtask fmu"
    cargo xtask fmu
    break
  fi
done

echo "wheel: [3/4] the wheel's tree in $build"
rm -rf "$build"
mkdir -p "$build/python"
cp wheel/pyproject.toml "$build/"
cp -r python/odin_region python/odin_campaign "$build/python/"
find "$build/python" -name __pycache__ -prune -exec rm -rf {} +
mkdir -p "$stage"
for f in "${fmus[@]/%/.fmu}" OdinClosedLoop.ssp; do cp "target/fmu/$f" "$stage/"; done
# The platforms are whatever the FMUs hold (binaries/<platform>/): the host's after `cargo xtask
# fmu`, every platform's after scripts/release.sh.
.venv/bin/python - "$stage" <<'PY'
import pathlib, sys, zipfile
carried = {}
for fmu in sorted(pathlib.Path(sys.argv[1]).glob("*.fmu")):
    names = zipfile.ZipFile(fmu).namelist()
    carried[fmu.name] = sorted({n.split("/")[1] for n in names if n.startswith("binaries/") and n.count("/") >= 2})
for name, platforms in carried.items():
    print(f"wheel:   {name}: {', '.join(platforms)}")
if max(len(p) for p in carried.values()) == 1:
    print("wheel:   the host's platform only (scripts/release.sh builds the FMUs for every platform)")
PY

profile=(--release)
for arg in "$@"; do
  if [ "$arg" = "--profile" ]; then profile=(); fi
done
echo "wheel: [4/4] maturin build ${profile[*]:-$*} (odin-sim)"
rm -f target/wheels/odin_region-*.whl
(cd "$build" && "$root/.venv/bin/maturin" build "${profile[@]}" --quiet --out "$root/target/wheels" "$@")
ls target/wheels/odin_region-*.whl
