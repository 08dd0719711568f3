#!/usr/bin/env bash
# Whether the working tree still produces what BASE produced: the paper's four default CSVs and
# Table 1 (the main job's printed text), every FMU's model description (without its
# generationDateAndTime stamp) and every generated C header (without the crate name in its opening
# comment), byte for byte.
#
#   scripts/same-outputs.sh BASE      e.g. scripts/same-outputs.sh HEAD~3, or origin/main
#   scripts/same-outputs.sh --tolerance[=REL] BASE
#                                     for a deliberate change of the defaults: prints, per CSV and
#                                     for Table 1's figures, the largest relative difference
#                                     |a − b| / max(|a|, |b|) and where it is; with REL, a
#                                     difference above REL counts as one (descriptions and
#                                     headers are still compared byte for byte)
#
# For refactorings, which must change none of them (docs/architecture.md). BASE is checked out as
# a detached worktree under target/same-outputs/ and built in release there with its own target
# directory (a full build: ~10 minutes and ~4 GB the first time, incremental after that); the
# working tree is built as `scripts/paper.sh` builds it. Exit status 0: all identical; 1: a
# difference (each one listed); 2: a build or run failed.
set -euo pipefail
cd "$(dirname "$0")/.."
tolerance=""
case "${1:-}" in
  --tolerance) tolerance=report; shift ;;
  --tolerance=*) tolerance=${1#--tolerance=}; shift ;;
esac
if [ $# -ne 1 ]; then
  echo "usage: scripts/same-outputs.sh [--tolerance[=REL]] BASE (a git revision)" >&2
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
# The largest relative difference between two files' numbers, token by token (CSV fields, or
# Table 1's words): "FILE: largest relative difference X at WHERE (a -> b)"; exit 1 when REL is
# given and X exceeds it, or when the files differ in shape or in a word that is not a number.
relative() {
  python3 - "$1" "$2" "$3" "$tolerance" <<'PY'
import re, sys
name, a_path, b_path, rel = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
def tokens(path):
    out = []
    for i, line in enumerate(open(path, encoding="utf-8")):
        for j, tok in enumerate(re.split(r"[,\s]+", line.strip())):
            if tok:
                out.append(((i + 1, j + 1), tok.rstrip("%")))
    return out
a, b = tokens(a_path), tokens(b_path)
if len(a) != len(b):
    print(f"DIFFERS: {name}: {len(a)} against {len(b)} fields")
    sys.exit(1)
worst, where = 0.0, None
for (pos, x), (_, y) in zip(a, b):
    try:
        fx, fy = float(x), float(y)
    except ValueError:
        if x != y:
            print(f"DIFFERS: {name}: line {pos[0]} field {pos[1]}: {x!r} against {y!r}")
            sys.exit(1)
        continue
    scale = max(abs(fx), abs(fy))
    d = abs(fx - fy) / scale if scale > 0 else 0.0
    if d > worst or (d != d):
        worst, where = d, (pos, x, y)
if where is None:
    print(f"{name}: identical numbers")
    sys.exit(0)
(line, field), x, y = where
print(f"{name}: largest relative difference {worst:.3e} at line {line} field {field} ({x} -> {y})")
sys.exit(1 if rel not in ("", "report") and not worst <= float(rel) else 0)
PY
}
for csv in no_fault_region no_fault_conventional fault_region fault_conventional; do
  if [ -n "$tolerance" ]; then
    relative "$csv.csv" "$work/base-out/out/$csv.csv" "$work/head-out/out/$csv.csv" || status=1
  else
    compare "$work/base-out/out/$csv.csv" "$work/head-out/out/$csv.csv"
  fi
done
if [ -n "$tolerance" ]; then
  relative "Table 1" "$work/base-out/table1.txt" "$work/head-out/table1.txt" || status=1
else
  compare "$work/base-out/table1.txt" "$work/head-out/table1.txt"
fi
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
if [ $status -eq 0 ] && [ -n "$tolerance" ]; then
  echo "within the tolerance of $base_rev (${tolerance}): the four CSVs and Table 1; every model description and header byte for byte"
elif [ $status -eq 0 ]; then
  echo "same outputs as $base_rev: the four CSVs, Table 1, every model description and header"
fi
exit $status
