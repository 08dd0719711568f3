#!/usr/bin/env bash
# Whether the working tree still produces what BASE produced: the paper's four default CSVs and
# Table 1 (the main job's printed text), every FMU's model description (without its
# generationDateAndTime stamp) and every generated C header (without the crate name in its opening
# comment), byte for byte.
#
#   scripts/same-outputs.sh BASE      e.g. scripts/same-outputs.sh HEAD~3, or origin/main
#
# For refactorings, which must change none of them (docs/architecture.md). BASE is checked out as
# a detached worktree under target/same-outputs/ and built in release there with its own target
# directory (a full build: ~10 minutes and ~4 GB the first time, incremental after that); the
# working tree is built as `scripts/paper.sh` builds it. Exit status 0: all identical; 1: a
# difference (each one listed); 2: a build or run failed.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 1 ]; then
  echo "usage: scripts/same-outputs.sh BASE (a git revision)" >&2
  exit 2
fi
base_rev=$(git rev-parse --verify "$1^{commit}") || { echo "same-outputs: not a revision: $1" >&2; exit 2; }
work=$PWD/target/same-outputs
mkdir -p "$work"
if [ -e "$work/base" ]; then
  git worktree remove --force "$work/base" 2>/dev/null || rm -rf "$work/base"
  git worktree prune
fi
git worktree add --detach --quiet "$work/base" "$base_rev"
trap 'git worktree remove --force "$work/base" 2>/dev/null || true' EXIT

# One tree's outputs into $2: the CSVs, Table 1, descriptions, headers.
outputs() {
  local tree=$1 dest=$2 target=$3
  rm -rf "$dest"
  mkdir -p "$dest/fmu"
  (cd "$tree" && CARGO_TARGET_DIR=$target cargo xtask fmu >/dev/null &&
    CARGO_TARGET_DIR=$target cargo build --release --quiet --workspace --bins) || { echo "same-outputs: the build of $tree failed" >&2; exit 2; }
  # Table 1 is what odin-sim prints; the last line names the output folder, which differs.
  (cd "$tree" && ODIN_CONTROLLER_FMU=$target/fmu/OdinRegionController.fmu "$target/release/odin-sim" --out "$dest/out" --no-images) \
    >"$dest/stdout.txt" || { echo "same-outputs: odin-sim failed in $tree" >&2; exit 2; }
  grep -v '^wrote ' "$dest/stdout.txt" >"$dest/table1.txt"
  for fmu in "$target"/fmu/*.fmu; do
    unzip -p "$fmu" modelDescription.xml | sed 's/ generationDateAndTime="[^"]*"//' >"$dest/fmu/$(basename "$fmu" .fmu).xml"
  done
  # The headers' opening comment names the crate they were expanded from, which a refactoring may
  # move (plant-rapier -> plant-fmu); the declarations below it are compared byte for byte.
  for dir in include include3; do
    [ -d "$target/fmu/$dir" ] || continue
    mkdir -p "$dest/fmu/$dir"
    for h in "$target/fmu/$dir"/*.h; do
      sed 's/expanded crate [A-Za-z0-9_-]*\./expanded crate CRATE./' "$h" >"$dest/fmu/$dir/$(basename "$h")"
    done
  done
  return 0
}

echo "building and running $base_rev (BASE) ..."
outputs "$work/base" "$work/base-out" "$work/target-base"
echo "building and running the working tree ..."
outputs "$PWD" "$work/head-out" "$PWD/target"

status=0
compare() {
  if ! cmp -s "$1" "$2"; then
    echo "DIFFERS: ${1#"$work/base-out/"}"
    status=1
  fi
}
for csv in no_fault_region no_fault_conventional fault_region fault_conventional; do
  compare "$work/base-out/out/$csv.csv" "$work/head-out/out/$csv.csv"
done
compare "$work/base-out/table1.txt" "$work/head-out/table1.txt"
for f in $(cd "$work/base-out/fmu" && find . -type f | sort); do
  if [ -e "$work/head-out/fmu/$f" ]; then
    compare "$work/base-out/fmu/$f" "$work/head-out/fmu/$f"
  else
    echo "MISSING in the working tree: fmu/${f#./}"
    status=1
  fi
done
for f in $(cd "$work/head-out/fmu" && find . -type f | sort); do
  [ -e "$work/base-out/fmu/$f" ] || echo "new in the working tree: fmu/${f#./} (not compared)"
done
[ $status -eq 0 ] && echo "same outputs as $base_rev: the four CSVs, Table 1, every model description and header"
exit $status
