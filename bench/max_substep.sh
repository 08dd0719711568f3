#!/usr/bin/env bash
# What the plant's sub-step buys in the whole process: the default experiment (4 runs x 300 s,
# `odin-sim --no-images --quiet --record-every 100`, so that writing the CSVs costs little) with
# the plant's default max_substep 0.0025 s (the baseline), 0.005 s and 0.01 s (a scenario file
# with the key `max_substep`), interleaved round by round so that all see the same load, timed by
# /usr/bin/time. Prints each round, the means, the ratios to the baseline and the CPU per
# closed-loop step (CPU s / (4 runs x 30,001 samples)).
#
# Usage: bench/max_substep.sh [ROUNDS=3]   (after `cargo build --release -p odin-sim` and
# `cargo xtask fmu`; set ODIN_SIM / ODIN_CONTROLLER_FMU to time other builds)
# shellcheck source=bench/whole_process.sh
source "$(dirname "$0")/whole_process.sh"
substeps="0.0025 0.005 0.01"
for h in $substeps; do echo "max_substep = $h" >"$work/h$h.toml"; done
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "round max_substep wall_s cpu_s"
for r in $(seq "$rounds"); do
  for h in $substeps; do
    /usr/bin/time -f "%e %U %S" -o "$work/time" "$sim" --no-images --quiet --record-every 100 --scenario "$work/h$h.toml" --fmu "$fmu" --out "$work/out$h" >/dev/null 2>&1
    read -r wall user sys <"$work/time"
    echo "$r $h $wall $(echo "$user + $sys" | bc)" | tee -a "$work/rows"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v steps="$steps" -v substeps="$substeps" '
  { wall[$2] += $3; cpu[$2] += $4; k[$2]++ }
  END {
    printf "max_substep mean_wall_s mean_cpu_s wall/default cpu/default cpu_us_per_step\n"
    n = split(substeps, h, " ")
    w1 = wall[h[1]] / k[h[1]]; c1 = cpu[h[1]] / k[h[1]]
    for (i = 1; i <= n; i++) {
      w = wall[h[i]] / k[h[i]]; c = cpu[h[i]] / k[h[i]]
      printf "%s %.3f %.3f %.3f %.3f %.2f\n", h[i], w, c, w / w1, c / c1, 1e6 * c / steps
    }
  }' "$work/rows"
