"""The Dask driver of a wheeltrack sweep: points from the CLI, runs through the
FMU with fmpy on the workers, the table written in point order.

See the package docstring for what is computed and why the points come from
``wheeltrack sweep FILE --print-points``.
"""

import ctypes
import hashlib
import json
import os
import pathlib
import shutil
import subprocess
import tempfile
import threading
import time
import tomllib
import zipfile
from decimal import Decimal

# The impact columns and the FMU outputs `wheel[i].<output>` they come from,
# read once at the end of a point's run (docs/model.md §8.1: then they are
# the run's figures, the passages still in progress included).
IMPACT_OUTPUTS = {"impacts": "impact_count", "impact_min": "impact_min", "impact_mean": "impact_mean", "impact_max": "impact_max"}

REPO = pathlib.Path(__file__).resolve().parents[2]


class SweepError(Exception):
    """A sweep that cannot run: bad file or axis, missing FMU, unreachable scheduler."""


def format_number(x):
    """The shortest round-trip text of a float as the native table writes it
    (src/report/csv.rs write_number): Rust's positional `{}` unless its `{:e}`
    form is shorter; both with the fewest digits that read back exactly."""
    x = float(x)
    d = Decimal(repr(x))
    positional = format(d, "f")
    if "." in positional:
        positional = positional.rstrip("0").rstrip(".")
    if positional in ("", "-"):
        positional += "0"
    sign, digits, exponent = d.as_tuple()
    digits = list(digits)
    while len(digits) > 1 and digits[-1] == 0:
        digits.pop()
        exponent += 1
    if digits == [0]:
        scientific = ("-" if sign else "") + "0e0"
    else:
        e = len(digits) + exponent - 1
        mantissa = str(digits[0]) + ("." + "".join(map(str, digits[1:])) if len(digits) > 1 else "")
        scientific = f"{'-' if sign else ''}{mantissa}e{e}"
    return scientific if len(scientific) < len(positional) else positional


def csv_cell(text):
    """A CSV cell, quoted when it holds a comma, a quote or a line break."""
    if any(c in text for c in ',"\n\r'):
        return '"' + text.replace('"', '""') + '"'
    return text


def find_wheeltrack(explicit=None, cwd=None, package_root=None):
    """The wheeltrack CLI, first found of: `explicit` (--wheeltrack), $WHEELTRACK_CLI
    (or the older $WHEELTRACK), `wheeltrack` on PATH, ./target/release/wheeltrack from
    the working directory `cwd`, and the release build of the checkout the package
    sits in (`package_root`: two folders up, true only of an editable install: one
    installed with `pip install ./python` lives in site-packages, hence the working
    directory). A path given explicitly or by a variable that is not a file is an
    error (not passed over for another CLI); the error when none is found lists
    every place looked at."""
    for what, given in (("--wheeltrack", explicit), ("$WHEELTRACK_CLI", os.environ.get("WHEELTRACK_CLI")), ("$WHEELTRACK", os.environ.get("WHEELTRACK"))):
        if given:
            if pathlib.Path(given).is_file():
                return str(given)
            raise SweepError(f"{what} = {given}: not a file (the wheeltrack CLI, which resolves the sweep's points)")
    found = shutil.which("wheeltrack")
    if found:
        return found
    looked = ["--wheeltrack, $WHEELTRACK_CLI, $WHEELTRACK: not given", "wheeltrack on PATH: not found"]
    cwd = pathlib.Path.cwd() if cwd is None else pathlib.Path(cwd)
    package_root = REPO if package_root is None else pathlib.Path(package_root)
    for candidate in (cwd / "target" / "release" / "wheeltrack", package_root / "target" / "release" / "wheeltrack"):
        if candidate.is_file():
            return str(candidate)
        looked.append(f"{candidate}: no such file")
    raise SweepError(
        "cannot find the wheeltrack CLI (it resolves the sweep's points): build it (cargo build --release) and run from "
        "the repository's root, set $WHEELTRACK_CLI or pass --wheeltrack PATH; looked at: " + "; ".join(looked)
    )


def load_points(sweep_file, wheeltrack=None):
    """The sweep's points as the CLI resolves them (a dict: name, wheels, header, points)."""
    path = pathlib.Path(sweep_file)
    try:
        with open(path, "rb") as f:
            tomllib.load(f)
    except OSError as e:
        raise SweepError(f"{path}: cannot read: {e}") from None
    except tomllib.TOMLDecodeError as e:
        raise SweepError(f"{path}: not a valid TOML file: {e}") from None
    exe = find_wheeltrack(wheeltrack)
    proc = subprocess.run([exe, "sweep", str(path), "--print-points"], capture_output=True, text=True)
    if proc.returncode != 0:
        raise SweepError(proc.stderr.strip().removeprefix("error: ") or f"{exe} sweep --print-points failed ({proc.returncode})")
    return json.loads(proc.stdout)


# ----- On a worker. -----

_local = threading.local()


_unpacked = {}
_unpack_lock = threading.Lock()


def _unpack(digest, fmu_bytes):
    """The FMU unpacked once per worker process: (directory, model description)."""
    from fmpy import read_model_description

    with _unpack_lock:
        if digest not in _unpacked:
            directory = tempfile.mkdtemp(prefix="wheeltrack-fmu-")
            archive = os.path.join(directory, "WheelTrack.fmu")
            with open(archive, "wb") as f:
                f.write(fmu_bytes)
            unzipped = os.path.join(directory, "unzipped")
            with zipfile.ZipFile(archive) as z:
                z.extractall(unzipped)
            _unpacked[digest] = (unzipped, read_model_description(unzipped))
        return _unpacked[digest]


class _Fmu:
    """One worker thread's FMU: unpacked once per process, its library
    loaded once, a fresh instance per point."""

    def __init__(self, digest, fmu_bytes):
        from fmpy.fmi2 import FMU2Slave

        self.unzipped, md = _unpack(digest, fmu_bytes)
        self.variables = {v.name: v for v in md.modelVariables}
        self.messages = []
        self.slave = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="wheeltrack_sweep",
        )
        self.callbacks = self._callbacks()

    def _callbacks(self):
        from fmpy import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy.logging import addLoggerProxy

        def log(env, instance, status, category, message):
            self.messages.append(message.decode(errors="replace"))

        self._logger = fmi2CallbackLoggerTYPE(log)
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = self._logger
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        return callbacks

    def vr(self, name):
        return self.variables[name].valueReference


def _fmu(digest, fmu_bytes):
    cache = getattr(_local, "fmus", None)
    if cache is None:
        cache = _local.fmus = {}
    if digest not in cache:
        cache[digest] = _Fmu(digest, fmu_bytes)
    return cache[digest]


class _Impacts:
    """A wheel's impact statistics as the FMU gives them at the end of a run.
    FMI outputs cannot be NaN, so the FMU gives 0 for the ratios of a wheel
    without impacts; the native table leaves those cells empty, and so does
    this driver (a count of 0 is written as 0)."""

    def __init__(self, count, smallest, mean, largest):
        self.count = int(count)
        self.ratios = (smallest, mean, largest) if self.count > 0 else (None, None, None)

    def cells(self):
        return {"impacts": str(self.count), **{c: ("" if x is None else format_number(x)) for c, x in zip(("impact_min", "impact_mean", "impact_max"), self.ratios)}}


class _Tracker:
    """report::summary::WheelTracker, operation for operation."""

    def __init__(self):
        self.peak = float("-inf")
        self.peak_time = 0.0
        self.peak_position = 0.0
        self.losses = 0
        self.lost = 0.0
        self.rail = float("-inf")
        self.acceleration = 0.0
        self.previous = None
        self.loss_start = None

    def sample(self, t, ratio, peak_time, peak_position, rail, penetration, acceleration, contact):
        if ratio > self.peak:
            self.peak, self.peak_time, self.peak_position = ratio, peak_time, peak_position
        self.rail = max(self.rail, rail)
        self.acceleration = max(self.acceleration, abs(acceleration))
        if self.previous is None:
            if not contact:
                self.losses += 1
                self.loss_start = t
        else:
            t0, p0, was = self.previous
            if was != contact:
                crossing = _zero_crossing(t0, p0, t, penetration)
                if was:
                    self.losses += 1
                    self.loss_start = crossing
                elif self.loss_start is not None:
                    self.lost += crossing - self.loss_start
                    self.loss_start = None
        self.previous = (t, penetration, contact)

    def finish(self):
        if self.loss_start is not None and self.previous is not None:
            self.lost += self.previous[0] - self.loss_start
            self.loss_start = None
        return self


def _zero_crossing(t0, p0, t1, p1):
    denominator = p0 - p1
    if denominator != 0.0 and abs(denominator) != float("inf") and denominator == denominator:
        fraction = min(max(p0 / denominator, 0.0), 1.0)
    else:
        fraction = 0.5
    return t0 + fraction * (t1 - t0)


def run_point(point, fmu_bytes, digest):
    """Runs one point (a dict of --print-points) through the FMU; returns
    (point index, list of (wheel tracker, wheel impacts) or None, error message or None)."""
    fmu = _fmu(digest, fmu_bytes)
    s = fmu.slave
    fmu.messages.clear()
    wheels = point["wheels"]
    h = point["output_step"]
    reals = []
    for w in range(1, wheels + 1):
        reals += [fmu.vr(f"wheel[{w}].{n}") for n in ("peak_force_ratio", "peak_time", "peak_position", "rail_displacement", "penetration", "acceleration")]
    bools = [fmu.vr(f"wheel[{w}].in_contact") for w in range(1, wheels + 1)]
    impact_counts = [fmu.vr(f"wheel[{w}].impact_count") for w in range(1, wheels + 1)]
    impact_ratios = [fmu.vr(f"wheel[{w}].{n}") for w in range(1, wheels + 1) for n in ("impact_min", "impact_mean", "impact_max")]
    trackers = [_Tracker() for _ in range(wheels)]
    instantiated = False
    try:
        s.instantiate(callbacks=fmu.callbacks)
        instantiated = True
        s.setupExperiment(startTime=0.0, stopTime=point["stop_time"])
        s.enterInitializationMode()
        for name, value in point["start"].items():
            v = fmu.variables[name]
            if v.type == "Real":
                s.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                s.setBoolean([v.valueReference], [bool(value)])
            else:
                s.setInteger([v.valueReference], [int(value)])
        s.exitInitializationMode()
        for k in range(point["outputs"] + 1):
            t = k * h
            if k > 0:
                s.doStep(currentCommunicationPoint=(k - 1) * h, communicationStepSize=h)
            r = s.getReal(reals)
            b = s.getBoolean(bools)
            for w, tr in enumerate(trackers):
                tr.sample(t, *r[6 * w : 6 * w + 6], bool(b[w]))
        # At the end of the run: its impacts, open passages included.
        counts = s.getInteger(impact_counts)
        ratios = s.getReal(impact_ratios)
        impacts = [_Impacts(counts[w], *ratios[3 * w : 3 * w + 3]) for w in range(wheels)]
        s.terminate()
        return point["point"], [(tr.finish(), im) for tr, im in zip(trackers, impacts)], None
    except Exception as e:  # an FMI call that failed: the point's error, the sweep goes on
        errors = [m for m in fmu.messages if m]
        return point["point"], None, (errors[-1] if errors else str(e)) or type(e).__name__
    finally:
        if instantiated:
            try:
                s.freeInstance()
            except Exception:
                pass


# ----- On the client. -----


def wheel_columns(header):
    """The per-wheel columns of the native table's header (after `wheel[1].`,
    as src/sweep/run.rs names them), so that rows follow the CLI's header:
    the column list is written once, in Rust."""
    columns = [c.split(".", 1)[1] for c in header.split(",") if c.startswith("wheel[1].")]
    if not columns:
        raise SweepError(f"the CLI's table header has no wheel[1] columns: {header!r}")
    return columns


def read_table(path):
    """A sweep table (native or Dask) as a pandas DataFrame."""
    import pandas as pd

    return pd.read_csv(path)


def _row(point, wheels, metrics, error, columns):
    cells = [str(point["point"])] + [csv_cell(a) for a in point["axes"]]
    if metrics is None:
        cells += ["failed"] + [""] * (len(columns) * wheels) + [csv_cell(error)]
        return ",".join(cells)
    cells.append("ok")
    for w in range(wheels):
        if w >= len(metrics):
            cells += [""] * len(columns)
            continue
        t, impacts = metrics[w]
        values = {
            "peak_force_ratio": format_number(t.peak),
            "peak_time": format_number(t.peak_time),
            "peak_position": format_number(t.peak_position),
            "contact_losses": str(t.losses),
            "loss_duration": format_number(t.lost),
            "max_rail_displacement": format_number(t.rail),
            "peak_acceleration": format_number(t.acceleration),
            **impacts.cells(),
        }
        unknown = [c for c in columns if c not in values]
        if unknown:
            raise SweepError(f"the native table has per-wheel columns this driver does not compute: {', '.join(unknown)} (update python/wheeltrack_sweep)")
        cells += [values[c] for c in columns]
    cells.append("")
    return ",".join(cells)


def _client(scheduler, workers, timeout):
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=timeout), None
        except (OSError, TimeoutError) as e:
            raise SweepError(f"cannot reach the Dask scheduler at {scheduler} within {timeout} s: {e}") from None
        except ValueError as e:
            raise SweepError(f"--scheduler {scheduler}: {e}") from None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
    return Client(cluster), cluster


def run_sweep(sweep_file, out, fmu="fmu/WheelTrack.fmu", scheduler=None, workers=2, wheeltrack=None, timeout=10.0, log=None):
    """Runs every point of `sweep_file` on Dask and writes OUT/<name>.csv;
    returns a dict: points, failed, first_failures, table, seconds."""
    log = log or (lambda *a: None)
    started = time.monotonic()
    sweep = load_points(sweep_file, wheeltrack)
    try:
        fmu_bytes = pathlib.Path(fmu).read_bytes()
    except OSError as e:
        raise SweepError(f"--fmu {fmu}: cannot read: {e} (build it: wheeltrack fmu --out {fmu})") from None
    digest = hashlib.sha256(fmu_bytes).hexdigest()
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = out / f"{sweep['name']}.csv"
    tmp = out / f".{sweep['name']}.csv.tmp{os.getpid()}"
    # A table of an earlier sweep must not pass for this one's if it stops.
    table.unlink(missing_ok=True)
    points = sweep["points"]
    client, cluster = _client(scheduler, workers, timeout)
    try:
        from dask.distributed import as_completed

        where = scheduler or f"a LocalCluster of {workers} workers"
        log(f"{sweep['name']}: {len(points)} points through {fmu} on {where}")
        # The FMU goes to every worker once; each task gets the worker's copy.
        fmu_future = client.scatter(fmu_bytes, broadcast=True, hash=False)
        futures = client.map(run_point, points, fmu_bytes=fmu_future, digest=digest, pure=False)
        results = {}
        for future in as_completed(futures):
            point, metrics, error = future.result()
            results[point] = (metrics, error)
            future.release()
        failed, first = 0, []
        columns = wheel_columns(sweep["header"])
        with open(tmp, "w", newline="") as f:
            f.write(sweep["header"] + "\n")
            for p in points:
                metrics, error = results.pop(p["point"])
                if metrics is None:
                    failed += 1
                    if len(first) < 5:
                        first.append((p["point"], error))
                f.write(_row(p, sweep["wheels"], metrics, error, columns) + "\n")
        os.replace(tmp, table)
    finally:
        tmp.unlink(missing_ok=True)
        client.close()
        if cluster is not None:
            cluster.close()
    seconds = time.monotonic() - started
    log(f"  {len(points)} points in {seconds:.2f} s -> {table}")
    return {"points": len(points), "failed": failed, "first_failures": first, "table": table, "seconds": seconds}
