#!/usr/bin/env bash
# The release FMUs for every platform: target/fmu/*.fmu with binaries for x86-64 Linux (glibc
# 2.17 and later), Windows, macOS 11+ (x86-64 and Apple silicon) and, in the FMI 3.0 FMUs, aarch64
# Linux (docs/fmi.md, "Platforms"). Installs the cross toolchains first: the rustup targets, zig
# and cargo-zigbuild (pip, into .venv), Debian's mingw-w64 linker (scripts/system-packages.sh).
# Takes 12-20 minutes on 2 cores. Extra arguments go to `cargo xtask fmu` (e.g. --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/system-packages.sh
scripts/cross-toolchains.sh
cargo xtask fmu --platforms all "$@"
