#!/usr/bin/env bash
# What one campaign run costs, whole process, in two builds of odin-sim alternated round by round
# (the before build first in odd rounds, second in even ones, so that both see the same load):
#   calm:  4 runs x 300 s of the paper's scenario (fault-free and thrusters 1+5 at 120 s, both
#          region sizes), `odin-sim campaign FILE --out DIR --quiet`;
#   noisy: 4 runs drawn from campaigns/montecarlo.toml (noisy sensors, law 1, the box allocator).
# Prints CPU-s (user+sys) per run and max RSS per round, the means and after / before, then the
# max RSS of one calm run of 300 s and of 3000 s on one thread in each build (a run that keeps
# its time series grows with its duration; one that folds its metrics in as it goes does not).
# Each campaign is also timed with `--check` alone (the plan expanded, nothing run): the noisy
# one expands montecarlo.toml's 75,460 combinations to draw its 4, a cost shared by the runs of a
# campaign whatever its sample, so "net" per run is (campaign - plan) / runs.
# The results.csv of the two builds are compared but for wall_time_s (a difference is reported).
#
# Usage: bench/campaign_run_cost.sh BEFORE_ODIN_SIM [ROUNDS=3]   (or ODIN_SIM_BEFORE=...; after
# `cargo build --release -p odin-sim` and `cargo xtask fmu`; ODIN_SIM / ODIN_CONTROLLER_FMU time
# other builds as "after")
before="${1:-${ODIN_SIM_BEFORE:-}}"
[[ -x "$before" ]] || { echo "usage: $0 BEFORE_ODIN_SIM [ROUNDS]" >&2; exit 1; }
# shellcheck source=bench/whole_process.sh
source "$(dirname "$0")/whole_process.sh" "${2:-3}"
runs=4
cat >"$work/calm.toml" <<TOML
duration = 300.0
step = 0.01
[faults]
sets = ["none", "1+5"]
times = [120.0]
[parameters]
kappa_r = [0.25, 0.001]
TOML
sed "s/^sample = .*/sample = $runs/" "$root/campaigns/montecarlo.toml" >"$work/noisy.toml"
# One calm run of `duration` s (the fault at 120 s).
one_run() { sed "s/^duration = .*/duration = $1/; s/\"none\", //; s/, 0.001//" "$work/calm.toml"; }
one_run 300.0 >"$work/one300.toml"
one_run 3000.0 >"$work/one3000.toml"

# time_campaign BUILD_NAME BINARY FILE OUT [EXTRA...]: "wall cpu rss_MB" of one campaign process.
time_campaign() {
  local out="$work/$4"
  rm -rf "$out"
  /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$2" campaign "$3" --out "$out" --fmu "$fmu" --quiet "${@:5}" >/dev/null
  read -r wall user sys rss <"$work/time"
  echo "$wall $(echo "$user + $sys" | bc) $((rss / 1024))"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "round campaign build wall_s cpu_s cpu_s_per_run max_rss_MB plan_cpu_s"
for r in $(seq "$rounds"); do
  for c in calm noisy; do
    order="before after"
    (( r % 2 == 0 )) && order="after before"
    for b in $order; do
      bin="$sim"; [[ $b == before ]] && bin="$before"
      read -r wall cpu rss < <(time_campaign "$b" "$bin" "$work/$c.toml" "$c-$b")
      read -r _ plan _ < <(time_campaign "$b" "$bin" "$work/$c.toml" "$c-$b-check" --check)
      echo "$r $c $b $wall $cpu $(echo "scale=3; $cpu / $runs" | bc) $rss $plan" | tee -a "$work/rows"
    done
    # The same results but for the wall times (the last column).
    if ! cmp -s <(awk -F, '{NF--; print}' OFS=, "$work/$c-before/results.csv" | sort) \
                <(awk -F, '{NF--; print}' OFS=, "$work/$c-after/results.csv" | sort); then
      echo "round $r $c: the two builds' results.csv differ"
    fi
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v runs="$runs" '
  { key = $2 " " $3; cpu[key] += $5; plan[key] += $8; k[key]++ }
  END {
    printf "campaign per_run_before per_run_after after/before plan_before plan_after net_per_run_before net_per_run_after net_after/before\n"
    split("calm noisy", cs, " ")
    for (i = 1; i <= 2; i++) {
      kb = cs[i] " before"; ka = cs[i] " after"
      b = cpu[kb] / k[kb] / runs; a = cpu[ka] / k[ka] / runs
      pb = plan[kb] / k[kb]; pa = plan[ka] / k[ka]
      nb = b - pb / runs; na = a - pa / runs
      printf "%s %.3f %.3f %.3f %.3f %.3f %.3f %.3f %.3f\n", cs[i], b, a, a / b, pb, pa, nb, na, na / nb
    }
  }' "$work/rows"
echo "memory: build duration_s wall_s cpu_s max_rss_MB (one calm run, one thread)"
for b in before after; do
  bin="$sim"; [[ $b == before ]] && bin="$before"
  for d in 300 3000; do
    echo "$b $d $(time_campaign "$b" "$bin" "$work/one$d.toml" "one$d-$b" --threads 1)"
  done
done
