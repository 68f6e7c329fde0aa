"""WheelTrack.fmu in libcosim (OSP's co-simulation master, through libcosimpy), which skips every
FMI Enumeration variable (its issue #246): every option is still settable through the Integer
twins `<name>_code` (issue 28). Two set-ups, each made only through variables libcosim sees, run
alone in libcosim and compared step by step with fmpy's run of the same set-up made through the
Enumeration variables themselves: the same binary, so the same numbers.

(a) a 1 mm completely rounded flat (CRF) alone on wheel 1 of the half car (the default scenario's
    three 3 mm flats on wheel 1 replaced: flat 1 a CRF, length from the depth; flats 2-6 none);
(b) the full car (vehicle.model_code = 2) on the moving track (track.kind_code = 1)."""

import numpy as np
import pytest
from fmpy import simulate_fmu

libcosim = pytest.importorskip("libcosimpy")
from libcosimpy.CosimEnums import CosimVariableType  # noqa: E402
from libcosimpy.CosimExecution import CosimExecution  # noqa: E402
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level  # noqa: E402
from libcosimpy.CosimObserver import CosimObserver  # noqa: E402
from libcosimpy.CosimSlave import CosimLocalSlave  # noqa: E402

H = 1e-4  # communication step, s
NANOS = 1_000_000_000

# (a) wheel 1's flats: flat 1 a 1 mm CRF at the default scenario's 90 degrees, reaching the rail
# after R*pi/2 = 0.72 m (21.7 ms at 120 km/h); the other slots unused.
CRF_REALS = {"wheel[1].flat[1].depth": 1e-3, "wheel[1].flat[1].length": 0.0}
CRF_CODES = {"wheel[1].flat[1].type": 3, **{f"wheel[1].flat[{k}].type": 0 for k in range(2, 7)}}
CRF_STOP = 0.03

# (b) the full car on the moving track.
CAR_CODES = {"vehicle.model": 2, "track.kind": 1}
CAR_STOP = 0.02

FORCES = [f"wheel[{w}].contact_force" for w in range(1, 5)]


def libcosim_run(fmu_path, reals, codes, stop, outputs):
    """Runs the FMU alone in libcosim with the Real initial values `reals` and the Integer twins
    `<name>_code` of the Enumeration values `codes`; returns {output: samples at 0, H, 2H, ...}
    and the twins' values as libcosim reads them back after the run."""
    log_output_level(CosimLogLevel.ERROR)  # not the 210 "Enumeration not supported" warnings
    execution = CosimExecution.from_step_size(step_size=round(H * NANOS))
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="wheeltrack")
    index = execution.add_local_slave(local_slave=slave)
    variables = {v.name.decode(): v for v in execution.slave_variables(index)}
    assert "vehicle.model" not in variables and "wheel[1].flat[1].type" not in variables, \
        "libcosim does not see Enumeration variables"
    for name, value in reals.items():
        assert variables[name].type == CosimVariableType.REAL.value, name
        assert execution.real_initial_value(index, variables[name].reference, value), name
    for name, value in codes.items():
        twin = variables[name + "_code"]
        assert twin.type == CosimVariableType.INTEGER.value, twin
        assert execution.integer_initial_value(index, twin.reference, value), name
    series = CosimObserver.create_time_series()
    last = CosimObserver.create_last_value()
    execution.add_observer(observer=series)
    execution.add_observer(observer=last)
    for name in outputs:
        assert series.start_time_series(index, variables[name].reference, CosimVariableType.REAL), name
    steps = round(stop / H)
    assert execution.simulate_until(target_time=steps * round(H * NANOS))
    result = {}
    for name in outputs:
        times, numbers, samples = series.time_series_real_samples(
            index, variables[name].reference, from_step=0, sample_count=steps + 1)
        # libcosimpy trims the buffer by counting step numbers 0, so step 0 costs it the last sample.
        assert len(samples) >= steps, (name, len(samples))
        assert list(numbers) == list(range(len(numbers)))
        assert np.allclose(np.array(times) / NANOS, H * np.arange(len(times)), rtol=0, atol=1e-12)
        result[name] = np.array(samples)
    read_back = dict(zip(codes, last.last_integer_values(index, [variables[n + "_code"].reference for n in codes])))
    return result, read_back


def fmpy_run(fmu_path, reals, codes, stop, outputs):
    """The same set-up in fmpy, the options set through the Enumeration variables themselves."""
    result = simulate_fmu(str(fmu_path), validate=False, stop_time=stop, step_size=H, output_interval=H,
                          start_values={**reals, **codes}, output=outputs)
    assert np.allclose(result["time"], H * np.arange(len(result)), rtol=0, atol=1e-12)
    return {name: result[name] for name in outputs}


def largest_relative_difference(a, b):
    n = min(len(a), len(b))
    scale = np.max(np.abs(b[:n]))
    return float(np.max(np.abs(a[:n] - b[:n])) / scale)


def test_a_crf_alone_on_wheel_1_in_libcosim_is_fmpys_run(fmu_path):
    outputs = FORCES[:2]
    cosim, read_back = libcosim_run(fmu_path, CRF_REALS, CRF_CODES, CRF_STOP, outputs)
    assert read_back == CRF_CODES, "libcosim set the flat types through their twins"
    reference = fmpy_run(fmu_path, CRF_REALS, CRF_CODES, CRF_STOP, outputs)
    for name in outputs:
        difference = largest_relative_difference(cosim[name], reference[name])
        print(f"CRF {name}: {len(cosim[name])} steps, largest libcosim-fmpy difference {difference:.3e} of the peak")
        assert difference <= 1e-12, name
    # The CRF struck (its impact raises the force) and it is not the default scenario's flats.
    default = fmpy_run(fmu_path, {}, {}, CRF_STOP, outputs[:1])["wheel[1].contact_force"]
    force = cosim["wheel[1].contact_force"]
    n = len(force)
    print(f"CRF peak {force.max():.6g} N; default scenario's flats peak {default[:n].max():.6g} N")
    assert largest_relative_difference(force, default[:n]) > 0.01, "the set-up changed the run"
    assert force.max() > 1.05 * force[0], "the CRF's impact"


def test_the_full_car_on_the_moving_track_in_libcosim_is_fmpys_run(fmu_path):
    cosim, read_back = libcosim_run(fmu_path, {}, CAR_CODES, CAR_STOP, FORCES)
    assert read_back == CAR_CODES, "libcosim set vehicle.model and track.kind through their twins"
    reference = fmpy_run(fmu_path, {}, CAR_CODES, CAR_STOP, FORCES)
    for name in FORCES:
        difference = largest_relative_difference(cosim[name], reference[name])
        print(f"full car {name}: {len(cosim[name])} steps, largest libcosim-fmpy difference {difference:.3e} of the peak")
        assert difference <= 1e-12, name
        # four wheels on the rail: the full car ran, not the default half car (wheels 3, 4 at 0)
        assert np.all(cosim[name] > 1e4), name
