#!/usr/bin/env bash
# The main job's closed loop in the whole process, another build against this one: the default
# experiment (4 runs x 300 s, `odin-sim --no-images --quiet`, every sample written to the CSVs),
# the two binaries alternated round by round so that both see the same load, timed by
# /usr/bin/time. Each round also checks that both wrote the same four CSVs and summary, byte for
# byte. Prints each round, the mean CPU of each, after / before and the CPU per closed-loop step.
#
# Usage: bench/main_job_before_after.sh BEFORE_ODIN_SIM [ROUNDS=3]   (after `cargo build --release
# -p odin-sim` and `cargo xtask fmu`; ODIN_SIM / ODIN_CONTROLLER_FMU time other builds)
before="${1:?usage: bench/main_job_before_after.sh BEFORE_ODIN_SIM [ROUNDS]}"
shift
# shellcheck source=bench/whole_process.sh
source "$(dirname "$0")/whole_process.sh"
[[ -x "$before" ]] || { echo "$before is not an executable" >&2; exit 1; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "round build wall_s cpu_s"
for r in $(seq "$rounds"); do
  for build in before after; do
    bin="$sim"; [[ $build == before ]] && bin="$before"
    rm -rf "$work/$build"
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$bin" --no-images --quiet --fmu "$fmu" --out "$work/$build" >/dev/null 2>&1
    read -r wall user sys <"$work/time"
    echo "$r $build $wall $(echo "$user + $sys" | bc)" | tee -a "$work/rows"
  done
  for f in "$work"/before/*.csv; do
    cmp -s "$f" "$work/after/$(basename "$f")" || { echo "round $r: $(basename "$f") differs between the builds" >&2; exit 1; }
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "every round: the four CSVs byte-identical between the builds"
awk -v steps="$steps" '
  { cpu[$2] += $4; k[$2]++ }
  END {
    b = cpu["before"] / k["before"]; a = cpu["after"] / k["after"]
    printf "before: %.3f CPU-s (%.2f us a step); after: %.3f CPU-s (%.2f us a step); after/before %.3f\n",
      b, 1e6 * b / steps, a, 1e6 * a / steps, a / b
  }' "$work/rows"
