"""scripts/install-c.sh installs the C library under a prefix, and a C program builds and runs against
that installed copy, not the build tree: through pkg-config (`cc $(pkg-config --cflags --libs wheeltrack)`)
and through CMake (`find_package(wheeltrack CONFIG REQUIRED)`, examples_c/CMakeLists.txt).

cmake and pkg-config (pkgconf) come from the pinned pip wheels in tests/python/requirements.txt, which
scripts/setup-python.sh installs into .venv: the test runs on a fresh machine, never skips."""

import os
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np

from conftest import ROOT, read_csv

VERSION = re.search(r'^version = "([^"]+)"', (ROOT / "Cargo.toml").read_text(), re.M).group(1)
MAJOR = VERSION.split(".")[0]


def tool(name):
    """The build tool from this Python's environment (.venv/bin), else from PATH."""
    here = pathlib.Path(sys.executable).parent / name
    found = str(here) if here.exists() else shutil.which(name)
    assert found, f"{name} not found: run scripts/setup-python.sh (it installs cmake and pkgconf into .venv)"
    return found


def sh(args, **kwargs):
    result = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)
    assert result.returncode == 0, f"{' '.join(map(str, args))}\n{result.stdout}\n{result.stderr}"
    return result.stdout


def dynamic(binary):
    """(NEEDED libraries, RPATH and RUNPATH entries) of an ELF file, from readelf -d."""
    text = sh(["readelf", "-d", binary])
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", text)
    paths = [p for group in re.findall(r"\((?:RPATH|RUNPATH)\)\s+Library r(?:un)?path: \[(.*)\]", text)
             for p in group.split(":")]
    return needed, paths


def run_example(binary, prefix, out):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LD_")}
    env["LD_LIBRARY_PATH"] = str(prefix / "lib")
    loaded = sh(["ldd", binary], env=env)
    line = next(l for l in loaded.splitlines() if "libwheeltrack" in l)
    assert f"libwheeltrack.so.{MAJOR} => {prefix / 'lib'}/libwheeltrack.so.{MAJOR}" in line, loaded
    stdout = sh([binary, out], env=env)
    assert re.match(r"speed_change: \d+ steps to t = 0\.12 s, speed 33\.3333 -> 25 m/s", stdout), stdout
    return read_csv(out)


def test_installed_library_builds_and_runs_through_pkg_config_and_cmake(built, native, tmp_path):
    prefix = tmp_path / "prefix"
    sh([ROOT / "scripts" / "install-c.sh", "--prefix", prefix], cwd=tmp_path)

    lib = prefix / "lib"
    real = lib / f"libwheeltrack.so.{VERSION}"
    assert real.is_file() and not real.is_symlink()
    assert os.readlink(lib / f"libwheeltrack.so.{MAJOR}") == real.name
    assert os.readlink(lib / "libwheeltrack.so") == f"libwheeltrack.so.{MAJOR}"
    assert (prefix / "include" / "wheeltrack.h").read_bytes() == (ROOT / "include" / "wheeltrack.h").read_bytes()
    assert f"Library soname: [libwheeltrack.so.{MAJOR}]" in sh(["readelf", "-d", real])
    for name in ("wheeltrackConfig.cmake", "wheeltrackConfigVersion.cmake"):
        assert (lib / "cmake" / "wheeltrack" / name).is_file()

    # pkg-config
    env = dict(os.environ, PKG_CONFIG_PATH=str(lib / "pkgconfig"))
    pkg_config = tool("pkg-config")
    assert sh([pkg_config, "--modversion", "wheeltrack"], env=env).strip() == VERSION
    flags = sh([pkg_config, "--cflags", "--libs", "wheeltrack"], env=env).split()
    assert f"-I{prefix / 'include'}" in flags and f"-L{lib}" in flags and "-lwheeltrack" in flags, flags
    with_pc = tmp_path / "speed_change_pkgconfig"
    sh(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", ROOT / "examples_c" / "speed_change.c", "-o", with_pc, *flags])

    # CMake
    cmake = tool("cmake")
    build = tmp_path / "cmake"
    sh([cmake, "-S", ROOT / "examples_c", "-B", build, f"-DCMAKE_PREFIX_PATH={prefix}", "-DCMAKE_BUILD_TYPE=Release"])
    sh([cmake, "--build", build])
    with_cmake = build / "speed_change"

    results = []
    for binary in (with_pc, with_cmake):
        needed, paths = dynamic(binary)
        assert f"libwheeltrack.so.{MAJOR}" in needed, needed
        for p in paths:  # CMake may point into the prefix; never into the repository (its target/)
            assert not pathlib.Path(p).resolve().is_relative_to(ROOT), f"{binary.name} has a run path {p} into {ROOT}"
        results.append(run_example(binary, prefix, tmp_path / f"{binary.name}.csv"))
    assert dynamic(with_pc)[1] == [], "the pkg-config build has no RPATH or RUNPATH at all"

    a, b = results
    assert a.keys() == b.keys()
    for name in a:
        assert np.array_equal(a[name], b[name]), name
    # Until the speed changes halfway, the installed library computes the native run.
    half = len(a["time"]) // 2
    assert np.array_equal(a["wheel[1].contact_force"][:half], native["wheel[1].contact_force"][:half])
