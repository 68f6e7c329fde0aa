#!/usr/bin/env bash
# The sweep benchmark (issue 13): `wheeltrack sweep sweeps/speed_depth.toml`
# (153 points) with --jobs 1 and with --jobs N (default 2), R runs each
# (default 9), alternating so that a change in the machine's load falls on
# all of them. Printed per --jobs, as a Markdown table: the fastest and the
# median wall time, and the CPU time (user + sys) of the fastest run; then
# the ratio of the fastest wall times (the issue asks <= 0.6 on 2 cores) and
# of the median ones. The tables of both must be identical byte for byte
# (checked here too).
#
# What the machine itself gives: N independent `--jobs 1` sweeps started
# at once (N processes that share nothing), in the same rotation. Their wall
# time over N times one sweep's is the ratio of perfectly independent work:
# 1/N on N idle cores of their own, more where the cores share a physical
# core, caches or the host's time (seen here: 0.47-0.70 on 2 vCPUs, varying
# with the host's load). The sweep's ratio over it is printed too: 1.00
# means the sweep loses nothing to its own coordination (below 1: the
# independent processes pay twice for start-up and memory).
# Usage: scripts/bench_sweep.sh [N [R]]; called by scripts/bench.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${1:-2}
repeats=${2:-9}
bin=./target/release/wheeltrack
[ -x "$bin" ] || cargo build --release --bin wheeltrack
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
TIMEFORMAT='%R %U %S'
one() {
  # "wall user sys" of one run with --jobs $1.
  { time "$bin" sweep sweeps/speed_depth.toml --out "$dir/j$1" --jobs "$1" >/dev/null; } 2>&1
}
independent() {
  # "wall user sys" of $1 independent --jobs 1 sweeps run at once.
  { time (for i in $(seq "$1"); do "$bin" sweep sweeps/speed_depth.toml --out "$dir/p$i" --jobs 1 >/dev/null & done; wait); } 2>&1
}
for _ in $(seq "$repeats"); do
  one 1 >>"$dir/t1"
  one "$jobs" >>"$dir/tn"
  independent "$jobs" >>"$dir/tp"
done
cmp -s "$dir/j1/speed_depth.csv" "$dir/j$jobs/speed_depth.csv" || { echo "bench_sweep.sh: --jobs 1 and --jobs $jobs tables differ" >&2; exit 1; }
# fastest wall, its user + sys, median wall
stats() { sort -n "$1" | awk '{w[NR] = $1; c[NR] = $2 + $3} END {m = (NR % 2) ? w[(NR + 1) / 2] : (w[NR / 2] + w[NR / 2 + 1]) / 2; printf "%.3f %.3f %.3f\n", w[1], c[1], m}'; }
read -r f1 c1 m1 < <(stats "$dir/t1")
read -r fn cn mn < <(stats "$dir/tn")
read -r fp cp mp < <(stats "$dir/tp")
echo "| sweep | points | --jobs | fastest wall (s) | its CPU, user + sys (s) | median wall (s) |"
echo "|---|---:|---:|---:|---:|---:|"
printf '| sweeps/speed_depth.toml | 153 | 1 | %s | %s | %s |\n' "$f1" "$c1" "$m1"
printf '| sweeps/speed_depth.toml | 153 | %s | %s | %s | %s |\n' "$jobs" "$fn" "$cn" "$mn"
printf '| %s independent --jobs 1 sweeps at once | %s | %s x 1 | %s | %s | %s |\n' "$jobs" "$((153 * jobs))" "$jobs" "$fp" "$cp" "$mp"
echo
printf 'Ratio --jobs %s / --jobs 1: %.2f (fastest wall times), %.2f (median). ' "$jobs" "$(echo "$fn / $f1" | bc -l)" "$(echo "$mn / $m1" | bc -l)"
echo "$repeats runs each, alternating, on $(nproc) cores (load average before: $(cut -d' ' -f1-3 /proc/loadavg)); the two tables are identical byte for byte."
bound_fast=$(echo "$fp / ($jobs * $f1)" | bc -l)
bound_median=$(echo "$mp / ($jobs * $m1)" | bc -l)
printf 'What the machine gives independent work, %s sweeps at once / %s x one: %.2f (fastest), %.2f (median); the sweep'"'"'s ratio over it: %.2f (fastest), %.2f (median).\n' \
  "$jobs" "$jobs" "$bound_fast" "$bound_median" "$(echo "($fn / $f1) / $bound_fast" | bc -l)" "$(echo "($mn / $m1) / $bound_median" | bc -l)"
