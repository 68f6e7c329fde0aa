"""The Dask driver of sweeps (python/wheeltrack_sweep) against the native
`wheeltrack sweep`: sweeps/speed_depth.toml (153 points) on a LocalCluster of
2 workers that the test starts and stops gives the native table byte for
byte, every cell the same text (so the same float bits), the impact columns
included (from the FMU outputs wheel[i].impact_*; points with and without
impacts both occur); a failing point is a row and the exit status counts it;
an unreachable scheduler and a bad axis are one clear error and no table."""

import subprocess
import sys

import pandas as pd
import pytest

from conftest import ROOT

from wheeltrack_sweep import SweepError, format_number, run_sweep
from wheeltrack_sweep.driver import IMPACT_OUTPUTS

FAILING = """
name = "failing"
[base]
duration = 0.03
speed_kmh = 40
[base.contact]
bedding_half_length = 0.04  # explicit: too short for the 3 mm point (the automatic bedding would grow)
[[base.wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
position_deg = 10
[[axes]]
name = "wheel1.flats[1].depth"
values = [1e-3, 3e-3]
"""


def read(path):
    return pd.read_csv(path, dtype=str, keep_default_na=False)


def test_numbers_are_written_as_the_native_table_writes_them():
    cases = {1e-4: "1e-4", 0.0004625: "4.625e-4", 40.0: "40", 0.0: "0", 120.5: "120.5", 6.470133559479591e-4: "6.470133559479591e-4",
             0.049100000000000005: "0.049100000000000005", 1.5e20: "1.5e20", -2.5: "-2.5", 0.001: "1e-3", 316227766.017: "316227766.017"}
    for x, text in cases.items():
        assert format_number(x) == text, x


def test_the_dask_table_is_the_native_table(built, fmu_path, tmp_path):
    from dask.distributed import LocalCluster

    sweep = ROOT / "sweeps" / "speed_depth.toml"
    native_out = tmp_path / "native"
    subprocess.run([built / "wheeltrack", "sweep", sweep, "--out", native_out, "--jobs", "2"], check=True, stdout=subprocess.DEVNULL)
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    try:
        report = run_sweep(sweep, tmp_path / "dask", fmu=fmu_path, scheduler=cluster.scheduler_address, wheeltrack=built / "wheeltrack")
    finally:
        cluster.close()
    assert report["points"] == 153 and report["failed"] == 0
    native_text = (native_out / "speed_depth.csv").read_text()
    dask_text = (tmp_path / "dask" / "speed_depth.csv").read_text()
    native = read(native_out / "speed_depth.csv")
    dask = read(tmp_path / "dask" / "speed_depth.csv")
    assert list(dask.columns) == list(native.columns)
    assert len(dask) == len(native) == 153
    for column in native.columns:
        different = (dask[column] != native[column]).sum()
        assert different == 0, f"{column}: {different} rows differ, e.g. {[(d, n) for d, n in zip(dask[column], native[column]) if d != n][:3]}"
    assert dask_text == native_text, "byte for byte"
    assert (native["status"] == "ok").all()
    # The impact columns are compared where they hold something: a 3 mm CRF
    # at 200 km/h hits hard, a 0.1 mm one at 40 km/h does not hit at all.
    impact_columns = [c for c in native.columns if c.split(".")[-1] in IMPACT_OUTPUTS]
    assert len(impact_columns) == 8
    counts = native["wheel[1].impacts"].astype(int)
    assert counts.iloc[-1] >= 1 and counts.iloc[0] == 0
    assert (native["wheel[1].impact_max"] != "").sum() >= 20, "many points with impacts"
    assert (native.loc[counts == 0, "wheel[1].impact_mean"] == "").all(), "no impacts: empty ratio cells"
    assert (native.loc[counts > 0, "wheel[1].impact_mean"] != "").all()


def test_a_failing_point_is_a_row_and_counted_in_the_exit_status(built, fmu_path, tmp_path):
    sweep = tmp_path / "failing.toml"
    sweep.write_text(FAILING)
    out = tmp_path / "out"
    run = subprocess.run(
        [sys.executable, "-m", "wheeltrack_sweep", sweep, "--out", out, "--fmu", fmu_path, "--workers", "1", "--wheeltrack", built / "wheeltrack"],
        capture_output=True, text=True, cwd=ROOT,
    )
    assert run.returncode == 101, run.stderr
    assert "1 of 2 points failed" in run.stderr
    table = read(out / "failing.csv")
    assert list(table["status"]) == ["ok", "failed"]
    assert "bedding_half_length" in table["error"][1]


def test_an_unreachable_scheduler_is_a_clear_error_and_no_table(built, fmu_path, tmp_path):
    with pytest.raises(SweepError, match=r"cannot reach the Dask scheduler at tcp://127\.0\.0\.1:9 within 2"):
        run_sweep(ROOT / "sweeps" / "speed_depth.toml", tmp_path, fmu=fmu_path, scheduler="tcp://127.0.0.1:9", wheeltrack=built / "wheeltrack", timeout=2)
    assert not (tmp_path / "speed_depth.csv").exists()


def test_a_bad_axis_is_the_native_error(built, fmu_path, tmp_path):
    sweep = tmp_path / "bad.toml"
    sweep.write_text(FAILING.replace("wheel1.flats[1].depth", "wheel1.flats[1].deep"))
    with pytest.raises(SweepError, match=r"axis wheel1\.flats\[1\]\.deep"):
        run_sweep(sweep, tmp_path / "out", fmu=fmu_path, wheeltrack=built / "wheeltrack")
    assert not (tmp_path / "out").exists()
