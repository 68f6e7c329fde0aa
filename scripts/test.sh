#!/usr/bin/env bash
# Runs every test of wheeltrack on a fresh machine: lint, the Rust suite in
# release mode (physics, FMI exports, header, C examples under sanitizers)
# and the FMU and C install tests (fmpy, cmake, pkgconf) in a virtual
# environment it sets up itself.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

echo "== Python tools (.venv)"
./scripts/setup-python.sh

echo "== build (release): the library, the CLI and the FMU (its library built for glibc 2.17)"
cargo build --release --all-targets
./scripts/build-lib-glibc217.sh
./target/release/wheeltrack fmu --library target/x86_64-unknown-linux-gnu/release/libwheeltrack.so --out fmu/WheelTrack.fmu

echo "== clippy"
cargo clippy --release --all-targets -- -D warnings

echo "== Rust tests (release)"
cargo test --release

echo "== FMU tests (fmpy)"
.venv/bin/python -m pytest -q tests/python
