"""The FMU half of the main job (`./scripts/run-default.sh`): the default
scenario through the FMU with `scripts/simulate_fmu.py` against the native
CLI's CSV of it. It broke once without a test when the FMU gained output
slots the native CSV does not have (the unused sensors)."""
import subprocess
import sys

from conftest import RELEASE, ROOT, run


def test_simulate_fmu_matches_the_native_default_run(fmu_path, tmp_path):
    run(RELEASE / "wheeltrack", "simulate", ROOT / "scenarios" / "default.toml", "--out", tmp_path, capture_output=True)
    printed = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "simulate_fmu.py"), str(fmu_path), str(tmp_path / "fmu.csv"), str(tmp_path / "default.csv")],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    assert "wheel[1]: peak force ratio 6.1698" in printed, printed
    assert "largest difference 0.000e+00" in printed and "(identical)" in printed, printed
