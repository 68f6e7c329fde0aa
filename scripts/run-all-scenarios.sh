#!/usr/bin/env bash
# Runs every shipped scenario (the default and the paper's study cases 1-7):
# CSV, SVG and summary per file into OUT (default out/scenarios).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out=${1:-out/scenarios}
cargo build --release --bin wheeltrack
for f in scenarios/*.toml; do
  ./target/release/wheeltrack simulate "$f" --out "$out"
  echo
done
