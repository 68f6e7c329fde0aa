#!/usr/bin/env bash
# The main job: builds the library and the CLI, packages fmu/WheelTrack.fmu,
# runs the shipped default scenario natively (CSV, SVG plot, summary table)
# and simulates the same scenario through the FMU with fmpy.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=${1:-out}

echo "== build (release)"
cargo build --release
./target/release/wheeltrack fmu --out fmu/WheelTrack.fmu

echo "== native run of scenarios/default.toml -> $out/"
./target/release/wheeltrack simulate scenarios/default.toml --out "$out"

echo "== the same scenario through the FMU (fmpy)"
./scripts/setup-python.sh
.venv/bin/python scripts/simulate_fmu.py fmu/WheelTrack.fmu "$out/default-fmu.csv" "$out/default.csv"
