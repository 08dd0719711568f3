#!/usr/bin/env bash
# What `cargo xtask fmu --platforms ...` needs beyond the host toolchain: the Rust standard
# libraries of the targets, and zig with cargo-zigbuild in .venv (macOS without an SDK, a glibc
# floor for Linux). The Windows linker (mingw-w64) is a Debian package: scripts/system-packages.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
rustup target add x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin
if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check ziglang==0.17.1 cargo-zigbuild==0.24.1
