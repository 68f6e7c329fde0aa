#!/usr/bin/env python3
"""Regenerates the README's generated blocks from the built CLI
(`cargo build --release --bin wheeltrack` first): the FMI variable list
(`wheeltrack describe --fmi-variables`) and the study summaries (every
scenario's heading and table as `./scripts/run-all-scenarios.sh` prints
them). tests/readme.rs fails while either block is stale."""
import pathlib
import subprocess
import tempfile

root = pathlib.Path(__file__).resolve().parent.parent
cli = root / "target" / "release" / "wheeltrack"
readme = root / "README.md"


def replace(text, begin, end, body):
    start = text.index(begin) + len(begin)
    stop = text.index(end, start)
    return text[:start] + body + text[stop:]


def study_summaries():
    lines = []
    with tempfile.TemporaryDirectory() as out:
        for scenario in sorted((root / "scenarios").glob("*.toml")):
            printed = subprocess.run([cli, "simulate", scenario, "--out", out], check=True, capture_output=True, text=True).stdout
            lines += [line for line in printed.splitlines() if line and not line.startswith("  ")]
    return "\n".join(lines) + "\n"


text = readme.read_text()
variables = subprocess.run([cli, "describe", "--fmi-variables"], check=True, capture_output=True, text=True).stdout
text = replace(text, "<!-- fmi-variables:begin -->\n", "<!-- fmi-variables:end -->", variables)
text = replace(text, "<!-- study-summaries:begin -->\n```\n", "```\n<!-- study-summaries:end -->", study_summaries())
readme.write_text(text)
print(f"updated {readme}")
