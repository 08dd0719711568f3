#!/usr/bin/env bash
# Whole-process cost of the recording: the default experiment (4 runs x 300 s,
# `odin-sim --no-images --quiet`) writing CSVs with --record-every 1 (the default, the baseline),
# 10 and 100, and Parquet files (--format parquet) with --record-every 1 and 10, interleaved
# round by round so that all see the same load, timed by /usr/bin/time (wall, user+sys CPU, max
# RSS). Prints each round, the means, the ratios to the baseline and the CPU cost per closed-loop
# step (CPU s / (4 runs x 30,001 samples)).
#
# Usage: bench/record_every.sh [ROUNDS=3]   (after `cargo build --release -p odin-sim` and
# `cargo xtask fmu`; set ODIN_SIM / ODIN_CONTROLLER_FMU to time other builds)
# shellcheck source=bench/whole_process.sh
source "$(dirname "$0")/whole_process.sh"
variants="csv:1 csv:10 csv:100 parquet:1 parquet:10"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "round format N wall_s cpu_s max_rss_MB files_MB"
for r in $(seq "$rounds"); do
  for v in $variants; do
    format=${v%:*} n=${v#*:}
    out="$work/$format$n"
    /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$sim" --no-images --quiet --format "$format" --record-every "$n" --fmu "$fmu" --out "$out" >/dev/null
    read -r wall user sys rss <"$work/time"
    size=$(du -cm "$out"/*."$format" | tail -1 | cut -f1)
    echo "$r $format $n $wall $(echo "$user + $sys" | bc) $((rss / 1024)) $size" | tee -a "$work/rows"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v steps="$steps" -v variants="$variants" '
  { key = $2 ":" $3; wall[key] += $4; cpu[key] += $5; k[key]++ }
  END {
    printf "format N mean_wall_s mean_cpu_s wall/csv1 cpu/csv1 cpu_us_per_step\n"
    w1 = wall["csv:1"] / k["csv:1"]; c1 = cpu["csv:1"] / k["csv:1"]
    n = split(variants, v, " ")
    for (i = 1; i <= n; i++) {
      key = v[i]; split(key, f, ":")
      w = wall[key] / k[key]; c = cpu[key] / k[key]
      printf "%s %d %.3f %.3f %.3f %.3f %.2f\n", f[1], f[2], w, c, w / w1, c / c1, 1e6 * c / steps
    }
  }' "$work/rows"
