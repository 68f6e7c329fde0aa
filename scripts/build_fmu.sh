#!/usr/bin/env bash
# Builds the release library and CLI and the library for glibc 2.17 and later
# (scripts/build-lib-glibc217.sh), then packages fmu/WheelTrack.fmu
# (modelDescription.xml, binaries/linux64/WheelTrack.so, documentation/).
# Usage: scripts/build_fmu.sh [--out PATH] [--resource FILE]...
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
./scripts/build-lib-glibc217.sh
target/release/wheeltrack fmu --library target/x86_64-unknown-linux-gnu/release/libwheeltrack.so "$@"
