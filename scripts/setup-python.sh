#!/usr/bin/env bash
# Creates .venv with the pinned Python test and FMU tools (fmpy, pytest, libcosimpy) if it
# is missing or stale, and the sweep driver python/ (wheeltrack_sweep, editable:
# its dependencies are the pinned ones). Sourced by the main-job and test scripts.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
req="$root/tests/python/requirements.txt"
venv="$root/.venv"
stamp="$venv/.requirements.sha256"
want=$(cat "$req" "$root/python/pyproject.toml" | sha256sum | cut -d' ' -f1)
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "== setting up $venv (pinned tools from $req)"
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --upgrade pip
  "$venv/bin/python" -m pip install --quiet -r "$req"
  "$venv/bin/python" -m pip install --quiet --no-deps -e "$root/python"
  echo "$want" > "$stamp"
fi
