"""A rail generated from a published spectrum inside the FMU, through fmpy (issue 14): the
parameters track.irregularity.spectrum, .seed, .max_wavelength give the run that the CLI gives
for the scenario with the same [track.irregularity] keys, equal at every output step."""

import subprocess

import numpy as np
from fmpy import simulate_fmu

from conftest import ROOT, read_csv, run

NAMES = ["wheel[1].contact_force", "wheel[2].contact_force", "rail.observed_displacement"]


def test_a_generated_rail_through_fmpy_is_the_clis(built, fmu_path, tmp_path):
    text = (ROOT / "scenarios" / "default.toml").read_text()
    assert "\nduration = 0.12\n" in text
    text = text.replace("\nduration = 0.12\n", "\nduration = 0.02\n")
    text += '\n[track.irregularity]\nspectrum = "iso3095"\nseed = 42\nmax_wavelength = 0.4\n'
    scenario = tmp_path / "rough.toml"
    scenario.write_text(text)
    run(built / "wheeltrack", "simulate", scenario, "--out", tmp_path / "out", stdout=subprocess.DEVNULL)
    native = read_csv(tmp_path / "out" / "default.csv")
    start = {"track.irregularity.spectrum": 4, "track.irregularity.seed": 42, "track.irregularity.max_wavelength": 0.4}
    rough = simulate_fmu(str(fmu_path), stop_time=0.02, output_interval=1e-4, output=NAMES, start_values=start)
    smooth = simulate_fmu(str(fmu_path), stop_time=0.02, output_interval=1e-4, output=NAMES)
    assert len(rough) == len(native["time"]) == 201
    assert np.array_equal(rough["time"], native["time"])
    for name in NAMES:
        assert np.array_equal(rough[name].astype(float), native[name]), name
    change = np.max(np.abs(rough["wheel[2].contact_force"] - smooth["wheel[2].contact_force"]))
    assert change > 10.0, change
