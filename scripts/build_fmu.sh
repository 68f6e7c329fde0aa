#!/usr/bin/env bash
# Builds the release library and CLI, then packages fmu/WheelTrack.fmu
# (modelDescription.xml, binaries/linux64/WheelTrack.so, documentation/).
# Usage: scripts/build_fmu.sh [--out PATH]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
target/release/wheeltrack fmu "$@"
