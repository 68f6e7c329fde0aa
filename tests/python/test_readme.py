"""The README's fmpy example, run as written (with the FMU the session built), prints exactly the
output the README shows under it: one 1 mm CRF on a round wheel at 80 km/h, the V7 peak
(210.1 kN / 66.8 kN = 3.14), not the 5.39 of the default scenario's three flats kept in slots 2-3."""

import subprocess
import sys

from conftest import ROOT


def fenced_block_after(text, marker, language):
    start = text.index(marker)
    fence = "```" + language + "\n"
    begin = text.index(fence, start) + len(fence)
    return text[begin : text.index("```", begin)]


def test_the_readme_fmpy_example_prints_what_the_readme_says(fmu_path, tmp_path):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    code = fenced_block_after(readme, "<!-- readme-fmpy-example -->", "python")
    expected = fenced_block_after(readme, "<!-- readme-fmpy-output -->", "text")
    assert '"fmu/WheelTrack.fmu"' in code
    script = tmp_path / "readme_example.py"
    script.write_text(code.replace('"fmu/WheelTrack.fmu"', repr(str(fmu_path))), encoding="utf-8")
    printed = subprocess.run([sys.executable, str(script)], check=True, capture_output=True, text=True).stdout
    assert printed == expected
    ratio = float(printed.split()[2].rstrip(","))
    assert 3.0 < ratio < 3.3, "a single 1 mm CRF at 80 km/h peaks near 3.14 P_w (V7)"
