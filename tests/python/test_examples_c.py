"""The C examples build warning-free (-std=c99 -Wall -Wextra -Werror) and run clean under
AddressSanitizer (with leak checking) and UndefinedBehaviorSanitizer, and what they compute
agrees with the native run."""

import os
import subprocess

import numpy as np

from conftest import ROOT, read_csv


def make(build, fmu_path, fmi_include, *targets, sanitize):
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = "detect_leaks=1:abort_on_error=1:halt_on_error=1"
    env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1"
    return subprocess.run(
        ["make", "-C", str(ROOT / "examples_c"), f"BUILD={build}", f"FMU={fmu_path}", f"FMI_INCLUDE={fmi_include}",
         f"SANITIZE={1 if sanitize else 0}", *targets],
        capture_output=True, text=True, env=env,
    )


def test_c_examples_build_warning_free_and_run_clean_under_sanitizers(built, fmu_path, fmi_include, native, tmp_path,
                                                                     model_description):
    experiment = model_description.defaultExperiment
    h = float(experiment.stepSize)
    steps = round(float(experiment.stopTime) / h)
    half = steps // 2
    plain = make(tmp_path / "plain", fmu_path, fmi_include, "all", sanitize=False)
    assert plain.returncode == 0, plain.stdout + plain.stderr
    assert plain.stdout.count("-std=c99 -Wall -Wextra -Werror") == 2
    assert "fmi2Functions.h" not in os.listdir(ROOT / "examples_c"), "the official headers are not copied"

    build = tmp_path / "sanitized"
    run = make(build, fmu_path, fmi_include, "run", sanitize=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "-fsanitize=address,undefined" in run.stdout
    for bad in ("AddressSanitizer", "LeakSanitizer", "runtime error"):
        assert bad not in output, output
    assert f"speed_change: {steps} steps" in run.stdout
    assert f"replay from t = {half * h:g} s identical" in run.stdout

    speed = read_csv(build / "speed_change.csv")
    assert len(speed["time"]) == steps + 1
    v = speed["speed"]
    assert np.all(v[:half] == 120 / 3.6) and np.all(v[half:] == 25.0)
    dx = np.diff(speed["wheel[1].position"])
    assert np.allclose(dx[:half], 120 / 3.6 * h, rtol=1e-9) and np.allclose(dx[half:], 25.0 * h, rtol=1e-9)
    # Until the change the header-only client is the native run.
    n = half + 1
    assert np.array_equal(speed["wheel[1].contact_force"][:n], native["wheel[1].contact_force"][:n])

    imported = read_csv(build / "fmu_import.csv")
    for name in ("wheel[1].contact_force", "wheel[2].contact_force", "wheel[1].force_ratio", "rail.observed_displacement",
                 "wheel[1].in_contact"):
        assert np.array_equal(imported[name], native[name]), name


def asan_linked(binary):
    """Whether `binary` was linked with AddressSanitizer: it calls __asan_init."""
    symbols = subprocess.run(["nm", str(binary)], capture_output=True, text=True, check=True).stdout
    return "__asan_init" in symbols


def test_a_change_of_flags_rebuilds_the_c_examples(built, fmi_include, tmp_path):
    """make does not track CFLAGS: the flags stamp (BUILD/.flags) makes
    SANITIZE=1 after a plain build (in the same folder) rebuild with the
    sanitizers, and back; the same flags twice rebuild nothing."""
    build = tmp_path / "build"
    binaries = [build / "speed_change", build / "fmu_import"]
    fmu = tmp_path / "unused.fmu"  # `all` builds only
    plain = make(build, fmu, fmi_include, "all", sanitize=False)
    assert plain.returncode == 0, plain.stdout + plain.stderr
    assert not any(asan_linked(b) for b in binaries)
    again = make(build, fmu, fmi_include, "all", sanitize=False)
    assert again.returncode == 0 and "-std=c99" not in again.stdout, again.stdout
    sanitized = make(build, fmu, fmi_include, "all", sanitize=True)
    assert sanitized.returncode == 0, sanitized.stdout + sanitized.stderr
    assert sanitized.stdout.count("-fsanitize=address,undefined") >= 2
    assert all(asan_linked(b) for b in binaries)
    assert "-fsanitize=address" in (build / ".flags").read_text()
    back = make(build, fmu, fmi_include, "all", sanitize=False)
    assert back.returncode == 0, back.stdout + back.stderr
    assert not any(asan_linked(b) for b in binaries)
