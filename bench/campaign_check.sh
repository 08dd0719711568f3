#!/usr/bin/env bash
# Cost of a campaign's plan expansion against its number of runs: `odin-sim campaign FILE --check`
# (parse, check every ocean, expand, dedup) at 10 k, 100 k and 1e6 runs, in two shapes: calm
# (kappa_r x f_max lists) and the harbour as an ocean file with one distinct ocean per tenth of
# the runs (sensor_seed x 10 kappa_r: the shape that was quadratic). Sizes are interleaved round
# by round so that all see the same load; timed by /usr/bin/time (wall, user+sys CPU, max RSS).
# Prints each round, the means, the CPU per run and the growth of the CPU against the 10 k
# baseline of its shape (linear: 10 and 100).
#
# Usage: bench/campaign_check.sh [ROUNDS=3]   (after `cargo build --release -p odin-sim`; set
# ODIN_SIM to time another build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
sim="${ODIN_SIM:-$root/target/release/odin-sim}"
rounds="${1:-3}"
[[ -x "$sim" ]] || { echo "$sim is missing: cargo build --release -p odin-sim" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
list() { seq -s, 1 "$1"; }
head='duration = 10
[faults]
sets = ["none"]
[parameters]'
sizes="10000 100000 1000000"
for n in $sizes; do
  printf '%s\nkappa_r = [%s]\nf_max = [%s]\n' "$head" "$(list $((n / 100)))" "$(list 100)" >"$work/calm$n.toml"
  printf '%s\nocean = ["%s"]\nsensor_seed = [%s]\nkappa_r = [%s]\n' "$head" "$root/scenarios/harbour.toml" "$(list $((n / 10)))" "$(list 10)" >"$work/harbour$n.toml"
done
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "round shape runs wall_s cpu_s max_rss_MB"
for r in $(seq "$rounds"); do
  for shape in calm harbour; do
    for n in $sizes; do
      /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$sim" campaign "$work/$shape$n.toml" --check >"$work/out"
      grep -q ": $n runs" "$work/out" || { echo "$shape$n: $(cat "$work/out")" >&2; exit 1; }
      read -r wall user sys rss <"$work/time"
      echo "$r $shape $n $wall $(echo "$user + $sys" | bc) $((rss / 1024))" | tee -a "$work/rows"
    done
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk '
  { key = $2 " " $3; wall[key] += $4; cpu[key] += $5; rss[key] = $6 > rss[key] ? $6 : rss[key]; k[key]++ }
  END {
    printf "shape runs mean_wall_s mean_cpu_s cpu_us_per_run max_rss_MB cpu/10k\n"
    split("calm harbour", shapes, " "); split("10000 100000 1000000", sizes, " ")
    for (s = 1; s <= 2; s++) {
      base = cpu[shapes[s] " 10000"] / k[shapes[s] " 10000"]
      for (i = 1; i <= 3; i++) {
        key = shapes[s] " " sizes[i]; w = wall[key] / k[key]; c = cpu[key] / k[key]
        printf "%s %d %.3f %.3f %.2f %d %.1f\n", shapes[s], sizes[i], w, c, 1e6 * c / sizes[i], rss[key], c / base
      }
    }
  }' "$work/rows"
