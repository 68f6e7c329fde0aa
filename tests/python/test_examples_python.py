"""examples/python/wheel_from_scratch.py, run as a user would: it writes its SVG plot and CSV, and
the single 1 mm CRF on the round wheel gives a physical peak (V7 at 80 km/h: 210.1 kN)."""

import subprocess
import sys

import numpy as np

from conftest import ROOT, read_csv


def test_wheel_from_scratch_writes_a_plot_with_the_single_flat_peak(fmu_path, tmp_path):
    script = ROOT / "examples" / "python" / "wheel_from_scratch.py"
    printed = subprocess.run([sys.executable, str(script), str(fmu_path), str(tmp_path)],
                             check=True, capture_output=True, text=True).stdout
    svg = (tmp_path / "wheel_from_scratch.svg").read_text(encoding="utf-8")
    assert svg.startswith("<svg") and "<polyline" in svg and svg.rstrip().endswith("</svg>")
    force = read_csv(tmp_path / "wheel_from_scratch.csv")["wheel[1].contact_force"]
    assert len(force) == 1201 and np.all(np.isfinite(force))
    assert abs(force[0] - 66842.8875) < 1.0, "starts on the static wheel load"
    assert 200e3 < force.max() < 220e3, f"sampled peak {force.max()} N, V7 says 210.1 kN"
    assert force.min() == 0.0, "the 1 mm CRF lifts the wheel off the rail"
    assert "peak F/Pw 3.14" in printed
