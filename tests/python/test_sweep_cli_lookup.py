"""Where the Dask driver looks for the wheeltrack CLI (python/wheeltrack_sweep
find_wheeltrack): a package installed with `pip install ./python` lives in
site-packages, so the checkout's build beside it does not exist and the CLI is
found from the working directory (./target/release/wheeltrack), PATH or
$WHEELTRACK_CLI; the error names every place looked at. The lookup is called
with a fake package location and working directory (no install needed), and
the driver is run from a temporary directory with $WHEELTRACK_CLI."""

import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT, RELEASE

from wheeltrack_sweep import SweepError
from wheeltrack_sweep.driver import find_wheeltrack


def fake_cli(folder):
    exe = folder / "target" / "release" / "wheeltrack"
    exe.parent.mkdir(parents=True)
    exe.write_text("#!/bin/sh\n")
    exe.chmod(0o755)
    return exe


@pytest.fixture
def no_cli_around(monkeypatch, tmp_path):
    """No variable set and an empty PATH: only the two build folders remain."""
    monkeypatch.delenv("WHEELTRACK_CLI", raising=False)
    monkeypatch.delenv("WHEELTRACK", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path / "empty-path"))


def test_an_installed_package_finds_the_build_in_the_working_directory(no_cli_around, tmp_path):
    site_packages = tmp_path / "site-packages"  # no target/ beside an installed package
    site_packages.mkdir()
    repo = tmp_path / "repo"
    exe = fake_cli(repo)
    assert find_wheeltrack(cwd=repo, package_root=site_packages) == str(exe)


def test_the_working_directory_comes_before_the_packages_checkout(no_cli_around, tmp_path):
    here, checkout = fake_cli(tmp_path / "here"), fake_cli(tmp_path / "checkout")
    assert find_wheeltrack(cwd=tmp_path / "here", package_root=tmp_path / "checkout") == str(here)
    assert find_wheeltrack(cwd=tmp_path / "nowhere", package_root=tmp_path / "checkout") == str(checkout)


def test_not_found_names_every_place_looked_at(no_cli_around, tmp_path):
    with pytest.raises(SweepError) as e:
        find_wheeltrack(cwd=tmp_path / "cwd", package_root=tmp_path / "pkg")
    message = str(e.value)
    assert "cannot find the wheeltrack CLI" in message
    for place in ("$WHEELTRACK_CLI", "PATH", str(tmp_path / "cwd" / "target" / "release" / "wheeltrack"),
                  str(tmp_path / "pkg" / "target" / "release" / "wheeltrack")):
        assert place in message, (place, message)


def test_the_variable_and_path_come_before_the_build_folders(no_cli_around, monkeypatch, tmp_path):
    fake_cli(tmp_path / "cwd")
    on_path = tmp_path / "bin" / "wheeltrack"
    on_path.parent.mkdir()
    on_path.write_text("#!/bin/sh\n")
    on_path.chmod(0o755)
    monkeypatch.setenv("PATH", str(on_path.parent))
    assert find_wheeltrack(cwd=tmp_path / "cwd", package_root=tmp_path) == str(on_path)
    chosen = fake_cli(tmp_path / "chosen")
    monkeypatch.setenv("WHEELTRACK_CLI", str(chosen))
    assert find_wheeltrack(cwd=tmp_path / "cwd", package_root=tmp_path) == str(chosen)
    # A path given but wrong is an error, not passed over for another CLI.
    monkeypatch.setenv("WHEELTRACK_CLI", str(tmp_path / "missing"))
    with pytest.raises(SweepError, match="WHEELTRACK_CLI = .*missing: not a file"):
        find_wheeltrack(cwd=tmp_path / "cwd", package_root=tmp_path)


def test_the_driver_run_elsewhere_uses_wheeltrack_cli(tmp_path):
    """python -m wheeltrack_sweep, the package copied out of the checkout (as
    an install puts it) and run from a directory without a build: with
    $WHEELTRACK_CLI it resolves the points (and fails only for the missing
    FMU); without it, the error lists where it looked."""
    exe = RELEASE / "wheeltrack"
    if not exe.is_file():
        pytest.skip("no release build of the CLI (cargo build --release)")
    site = tmp_path / "site"
    shutil.copytree(ROOT / "python" / "wheeltrack_sweep", site / "wheeltrack_sweep")
    work = tmp_path / "work"
    work.mkdir()
    sweep = work / "s.toml"
    sweep.write_text('[base]\nduration = 0.01\n[[axes]]\nname = "speed_kmh"\nvalues = [60, 120]\n')
    env = {k: v for k, v in os.environ.items() if k not in ("WHEELTRACK", "WHEELTRACK_CLI")}
    env["PATH"] = os.path.dirname(sys.executable)
    env["PYTHONPATH"] = str(site)
    args = [sys.executable, "-m", "wheeltrack_sweep", str(sweep), "--out", str(work / "out"), "--fmu", str(work / "none.fmu")]
    found = subprocess.run(args, cwd=work, env={**env, "WHEELTRACK_CLI": str(exe)}, capture_output=True, text=True)
    assert found.returncode == 1 and "cannot find the wheeltrack CLI" not in found.stderr, found.stderr
    assert "none.fmu" in found.stderr, found.stderr
    lost = subprocess.run(args, cwd=work, env=env, capture_output=True, text=True)
    assert lost.returncode == 1 and "cannot find the wheeltrack CLI" in lost.stderr, lost.stderr
    assert str(work / "target" / "release" / "wheeltrack") in lost.stderr, lost.stderr
