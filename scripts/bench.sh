#!/usr/bin/env bash
# Regenerates the measured part of BENCHMARKS.md: builds, packages the FMU
# (the shipped one: its library built for glibc 2.17, scripts/build-lib-glibc217.sh),
# runs `wheeltrack bench` (R1-R4, in one process) and scripts/bench_fmu.py
# (R5, the FMU under fmpy) and scripts/bench_sweep.sh (a sweep on 1 and 2
# threads), and writes the figures with the machine they ran
# on between the markers in BENCHMARKS.md.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
cargo build --release
./scripts/build-lib-glibc217.sh
./target/release/wheeltrack fmu --library target/x86_64-unknown-linux-gnu/release/libwheeltrack.so --out fmu/WheelTrack.fmu >/dev/null
./scripts/setup-python.sh
table=$(./target/release/wheeltrack bench)
r1_wall=$(printf '%s\n' "$table" | awk -F'|' '$2 ~ /^ R1 $/ {gsub(/ /, "", $5); print $5}')
r5=$(.venv/bin/python scripts/bench_fmu.py fmu/WheelTrack.fmu "$r1_wall")
sweep=$(./scripts/bench_sweep.sh 2)
cpu=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
block=$(cat <<MD
Measured $(date -u +%Y-%m-%d) on: ${cpu:-unknown CPU}, $(nproc) cores, $(rustc --version), one core per case.
Regenerate with \`./scripts/bench.sh\`.

$table

$r5

$sweep
MD
)
python3 - "$block" <<'PY'
import sys
path = "BENCHMARKS.md"
text = open(path).read()
begin, end = "<!-- bench:begin -->\n", "<!-- bench:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
open(path, "w").write(text[:i] + sys.argv[1] + "\n" + text[j:])
PY
echo "BENCHMARKS.md updated"
