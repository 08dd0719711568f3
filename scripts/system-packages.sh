#!/usr/bin/env bash
# Debian packages the FMUs' tests and the renderer need at run time, and the Windows linker. Installs what is missing when
# run as root (CI, containers); otherwise prints the apt-get line to run.
set -euo pipefail
packages=(
  mesa-vulkan-drivers   # Vulkan on llvmpipe (lavapipe): the offscreen renderer without a GPU
  libvulkan1
  libtbb12              # ecospy's runtime
  fonts-dejavu-core     # text in the plots
  libfontconfig-dev     # plotters' font lookup
  gcc                   # the FMI header check and the importer's logger shim
  binutils              # nm, readelf, objdump: the exported-symbol and platform checks
  # The FMUs for other platforms (scripts/release.sh, tests/test_platforms.py):
  gcc-mingw-w64-x86-64  # the Windows DLLs' linker
  wine                  # runs the Windows DLLs
  qemu-user             # runs the aarch64 Linux libraries
  libc6-arm64-cross     # the aarch64 C library qemu-user loads them with
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "missing Debian packages: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
