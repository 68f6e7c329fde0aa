#!/usr/bin/env bash
# Builds the release library for glibc 2.17 and later (the manylinux2014
# baseline: RHEL/CentOS 7+, Debian 8+, Ubuntu 14.04+) into
#
#   target/x86_64-unknown-linux-gnu/release/libwheeltrack.so
#
# the FMU's binaries/linux64/WheelTrack.so (scripts/run-default.sh,
# scripts/test.sh, scripts/build_fmu.sh and the pytest fixtures pass it to
# `wheeltrack fmu --library`) and the library scripts/install-c.sh installs.
# The native `cargo build --release` binds the build machine's newest glibc
# symbol versions (on Debian 12: hypot@GLIBC_2.35, dlopen@GLIBC_2.34, ...),
# which older systems refuse to load.
#
# cargo-zigbuild links with Zig against glibc 2.17's symbol versions. Both are
# prebuilt binaries from PyPI, pinned below and installed on first use into
# their own small virtual environment .tools/zig (not .venv, so that the C
# install needs none of the test tools). Only the library is built this way:
# the CLI, the tests and the examples stay native, and the zig build writes
# only target/x86_64-unknown-linux-gnu/ (its build scripts are the native
# build's, unchanged), so neither build makes the other stale.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
pins="cargo-zigbuild==0.24.1 ziglang==0.15.2"
tools="$root/.tools/zig"
stamp="$tools/.pins"
if [ ! -x "$tools/bin/cargo-zigbuild" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$pins" ]; then
  echo "== setting up $tools ($pins)"
  rm -rf "$tools"
  python3 -m venv "$tools"
  # shellcheck disable=SC2086 # the pins are separate words
  "$tools/bin/python" -m pip install --quiet --disable-pip-version-check $pins
  echo "$pins" > "$stamp"
fi
cd "$root"
# cargo-zigbuild finds cargo-zigbuild on PATH and Zig as `python -m ziglang`.
PATH="$tools/bin:$PATH" CARGO_ZIGBUILD_PYTHON_PATH="$tools/bin/python" \
  cargo zigbuild --release --lib --target x86_64-unknown-linux-gnu.2.17
