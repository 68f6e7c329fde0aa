"""WheelTrack.fmu seen from fmpy: validation, the default experiment against the native run,
stepping with inputs, rollback through FMU states, serialized states in a fresh instance,
errors reported through the logger."""

import ctypes
import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import read_csv, run
from fmpy.validation import validate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
    fmi2LastSuccessfulTime,
)

H = 1e-4


def outputs_of(model_description):
    return [v for v in model_description.modelVariables if v.causality == "output"]


def index_of(name, group):
    """The 1-based index of `group[i].` in an output's name, or None."""
    if not name.startswith(group + "["):
        return None
    return int(name[len(group) + 1:name.index("]")])


IMPACT_STATISTICS = (".impact_count", ".impact_min", ".impact_mean", ".impact_max")


def csv_outputs_of(model_description):
    """The outputs a default-scenario CSV has: all but the 16 wayside sensor slots `sensor[k].*`,
    which a CSV has only for the sensors its scenario defines, but the wheels, bogies and
    bodies the half car does not have (the FMU declares 32 wheels, 16 bogies, 8 bodies), and
    but the impact statistics `wheel[i].impact_*` (the native run reports its impacts in their
    own file and the summary, not in the time history)."""
    outputs = [v for v in outputs_of(model_description) if not v.name.endswith(IMPACT_STATISTICS)]
    sensors = [v for v in outputs if v.name.startswith("sensor[")]
    # rail displacement, acceleration, pad force, covered and (issue 32) gap_closed
    assert len(sensors) == 16 * 5
    limits = {"wheel": 2, "bogie": 1, "body": 1}

    def of_the_half_car(name):
        return all((index_of(name, g) or 0) <= n for g, n in limits.items())

    return [v for v in outputs if not v.name.startswith("sensor[") and of_the_half_car(v.name)]


def vr_of(model_description):
    return {v.name: v.valueReference for v in model_description.modelVariables}


class Slave:
    """An FMU2Slave with a logger that keeps every formatted message."""

    def __init__(self, model_description, unzipped, name):
        self.messages = []
        self.vr = vr_of(model_description)
        self.outputs = outputs_of(model_description)
        self.fmu = FMU2Slave(
            guid=model_description.guid,
            unzipDirectory=unzipped,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        from fmpy import calloc, free
        from fmpy.logging import addLoggerProxy

        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu.instantiate(callbacks=self.callbacks)

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def init(self, stop=None, **start):
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()
        for name, value in start.items():
            self.fmu.setReal([self.vr[name]], [value])
        self.fmu.exitInitializationMode()
        return self

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def read(self):
        """Every output, Booleans as 0/1, Integers as floats, in the order of modelDescription.xml."""
        reals = [v.valueReference for v in self.outputs if v.type == "Real"]
        bools = [v.valueReference for v in self.outputs if v.type == "Boolean"]
        ints = [v.valueReference for v in self.outputs if v.type == "Integer"]
        values = {
            "Real": iter(self.fmu.getReal(reals)),
            "Boolean": iter(float(x) for x in self.fmu.getBoolean(bools)),
            "Integer": iter(float(x) for x in self.fmu.getInteger(ints)),
        }
        return np.array([next(values[v.type]) for v in self.outputs])

    def steps(self, first, last):
        rows = []
        for k in range(first, last):
            self.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            rows.append(self.read())
        return np.array(rows)

    def free(self):
        self.fmu.freeInstance()


@pytest.fixture
def slave(model_description, unzipped):
    made = []

    def make(name="slave"):
        s = Slave(model_description, unzipped, name)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


def test_validate_fmu_reports_no_problems(fmu_path):
    problems = validate_fmu(str(fmu_path))
    print(f"validate_fmu: {len(problems)} problems {problems}")
    assert problems == []


def test_default_experiment_matches_the_native_run(fmu_path, model_description, native):
    experiment = model_description.defaultExperiment
    names = [v.name for v in csv_outputs_of(model_description)]
    assert names == list(native)[1:], "CSV header: time, then the outputs in output_variables() order"
    # fmpy would double the interval above 1000 steps; give it the experiment's step size.
    result = simulate_fmu(str(fmu_path), output_interval=float(experiment.stepSize), output=names)
    steps = round(float(experiment.stopTime) / float(experiment.stepSize))
    assert len(result) == len(native["time"]) == steps + 1
    assert np.array_equal(result["time"], native["time"])
    worst = 0.0
    for name in names:
        fmu = result[name].astype(float)
        ref = native[name]
        scale = max(np.max(np.abs(ref)), 1e-300)
        rel = np.max(np.abs(fmu - ref)) / scale
        worst = max(worst, rel)
        assert rel <= 1e-9, f"{name}: max relative difference {rel:.3e}"
    print(f"max relative difference FMU vs native over {len(names)} outputs: {worst:.3e}")
    assert result["wheel[1].force_ratio"].max() > 4.0, "the flats strike: the run is not trivial"


def test_fmpy_default_communication_points_match_a_native_run_at_the_same_times(fmu_path, model_description, built,
                                                                              tmp_path_factory):
    """Left alone, fmpy doubles the 0.1 ms step until at most 1000 steps remain (0.2 ms here) and
    computes the points as start + n*interval; the native run uses the same times."""
    from conftest import native_csv

    names = [v.name for v in csv_outputs_of(model_description)]
    result = simulate_fmu(str(fmu_path), output=names)
    interval = result["time"][1] - result["time"][0]
    assert interval == pytest.approx(2e-4, rel=1e-12)
    native = native_csv(built, tmp_path_factory, interval=2e-4)
    assert np.array_equal(result["time"], native["time"])
    for name in names:
        assert np.array_equal(result[name].astype(float), native[name]), name


def test_step_through_with_a_speed_change(slave):
    s = slave("speed").init(stop=0.02)
    x = [s.real("wheel[1].position")]
    for k in range(200):
        if k == 100:
            s.fmu.setReal([s.vr["speed"]], [20.0])
        s.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        x.append(s.real("wheel[1].position"))
        values = s.read()
        assert values.shape == (len(s.outputs),) and np.isfinite(values).all()
    dx = np.diff(x)
    assert np.allclose(dx[:100], 120 / 3.6 * H, rtol=1e-9, atol=0)
    assert np.allclose(dx[100:], 20.0 * H, rtol=1e-9, atol=0)
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.02, rel=1e-12)


def test_a_dip_under_a_wheel_reduces_its_contact_force_momentarily(slave):
    ref, dip = slave("ref").init(), slave("dip").init()
    ref.steps(0, 20)
    dip.steps(0, 20)
    dip.fmu.setReal([dip.vr["wheel[2].rail_irregularity"]], [2e-5])
    i = [v.name for v in ref.outputs].index("wheel[2].contact_force")
    a, b = ref.steps(20, 30)[:, i], dip.steps(20, 30)[:, i]
    ratio = b / a
    assert ratio[0] < 0.8, ratio
    assert abs(ratio[5] - 1) < 0.05, "it recovers within 0.5 ms"


def test_rollback_gives_identical_outputs(slave):
    s = slave("rollback").init()
    s.steps(0, 100)
    state = s.fmu.getFMUstate()
    first = s.steps(100, 200)
    s.fmu.setFMUstate(state)
    second = s.steps(100, 200)
    s.fmu.freeFMUstate(state)
    assert np.array_equal(first, second)


def test_a_serialized_state_continues_in_a_fresh_instance(slave):
    a = slave("a").init(**{"speed": 25.0})
    a.steps(0, 100)
    state = a.fmu.getFMUstate()
    blob = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    tail_a = a.steps(100, 200)
    b = slave("b")
    restored = b.fmu.deSerializeFMUstate(blob)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    assert b.real("speed") == 25.0
    assert np.array_equal(b.steps(100, 200), tail_a)
    corrupted = bytearray(blob)
    corrupted[len(blob) // 2] ^= 0xFF
    c = slave("c")
    with pytest.raises(FMICallException) as e:
        c.fmu.deSerializeFMUstate(bytes(corrupted))
    assert e.value.status == fmi2Error
    assert any("checksum mismatch" in m for _, _, m in c.messages), c.messages


def test_errors_are_reported_through_the_logger(slave):
    s = slave("errors").init()
    with pytest.raises(FMICallException) as e:
        s.fmu.doStep(currentCommunicationPoint=1.0, communicationStepSize=H)
    assert e.value.status == fmi2Error
    status, category, message = s.messages[-1]
    assert (status, category) == (fmi2Error, "logStatusError")
    assert message.startswith("fmi2DoStep: currentCommunicationPoint = 1 s does not match the FMU time 0 s")
    t = slave("fixed").init()
    with pytest.raises(FMICallException):
        t.fmu.setReal([t.vr["track.railpad_stiffness"]], [1e8])
    assert "is a fixed parameter" in t.messages[-1][2]
    u = slave("range")
    u.fmu.enterInitializationMode()
    u.fmu.setReal([u.vr["contact.bedding_half_length"]], [0.6])
    with pytest.raises(FMICallException):
        u.fmu.exitInitializationMode()
    assert "invalid parameter contact.bedding_half_length = 0.6: allowed in (0, R = 0.46 m)" in u.messages[-1][2]


def test_moving_force_runs_the_exact_propagator_like_the_native_library(slave):
    """vehicle.model = 0 with the default solver.method (auto) runs the exact propagation in
    the FMU too; explicitly selecting it (2) gives the same bits, and RK4 (0) at a small step
    agrees to 1e-4 of the peak rail deflection under the force."""
    def run(**start):
        s = slave(f"mf{len(start)}{start.get('solver.step', '')}")
        s.fmu.setupExperiment(startTime=0.0, stopTime=0.05)
        s.fmu.enterInitializationMode()
        s.fmu.setInteger([s.vr["vehicle.model"]], [0])
        # The start values carry the default scenario's flats; the moving force refuses them.
        s.fmu.setInteger([s.vr[f"wheel[1].flat[{k}].type"] for k in range(1, 7)], [0] * 6)
        s.fmu.setReal([s.vr["speed"]], [30 / 3.6])
        for name, value in start.items():
            if name == "solver.method":
                s.fmu.setInteger([s.vr[name]], [value])
            else:
                s.fmu.setReal([s.vr[name]], [value])
        s.fmu.exitInitializationMode()
        rows = []
        for k in range(50):
            s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            rows.append(s.real("wheel[1].rail_displacement"))
        return np.array(rows)

    auto = run()
    exact = run(**{"solver.method": 2})
    rk4 = run(**{"solver.method": 0, "solver.step": 5e-6})
    assert np.array_equal(auto, exact)
    peak = np.max(np.abs(rk4))
    assert peak > 1e-3
    worst = np.max(np.abs(auto - rk4)) / peak
    print(f"exact (auto) vs RK4 at 5e-6 s through the FMU: {worst:.3e} of the {peak * 1e3:.4f} mm peak")
    assert worst < 1e-4


def test_a_wayside_sensor_sees_the_pad_force_rise_as_the_wheels_pass(slave):
    """sensors.count = 1, sensor[1].position = 4.8 m (sleeper 8): its pad force, about 6 kN at rest with the
    front wheel 1.1 m away (3.7 m at t = 0, 120 km/h), rises above 0.4 P_w (a pad right under a rolling wheel
    carries about 26 kN = 0.39 P_w) as the front wheel passes it within the 60 ms (measured: peak 119.6 kN, a
    flat striking beside it); an unused slot reports 0
    and not covered."""
    s = slave("sensor")
    s.fmu.setupExperiment(startTime=0.0, stopTime=0.06)
    s.fmu.enterInitializationMode()
    s.fmu.setInteger([s.vr["sensors.count"]], [1])
    s.fmu.setReal([s.vr["sensor[1].position"]], [4.8])
    s.fmu.exitInitializationMode()
    at_rest = s.real("sensor[1].railpad_force")
    forces = []
    for k in range(600):
        s.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        forces.append(s.real("sensor[1].railpad_force"))
        assert s.fmu.getBoolean([s.vr["sensor[1].covered"]]) == [True]
        assert s.fmu.getBoolean([s.vr["sensor[2].covered"]]) == [False]
        assert s.real("sensor[2].railpad_force") == 0.0
    peak = max(forces)
    print(f"sensor[1].railpad_force: {at_rest:.0f} N at rest, peak {peak:.0f} N")
    assert 0.0 < at_rest < 0.2 * 66842.8875
    assert peak > 0.4 * 66842.8875, "more than the pad's static share of the wheel load under the wheel"
    assert peak > 3 * at_rest


# The moving track through the FMU (issue "Long runs", item 5): 10 s at 120 km/h (333 m) with
# solver.step = 1e-4 s and a 1e-3 s communication step, a 1 mm CRF on the front wheel and two wayside
# sensors, gives the same outputs as the native CLI run of the same scenario, bit for bit.
LONG_RUN_SCENARIO = """
name = "long_fmu"
duration = 10.0
output_step = 1e-3
speed_kmh = 120
[track]
kind = "moving"
[vehicle]
model = "half_car"
[contact]
model = "winkler"
[[wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
length = 0.095
position_deg = 30
[[sensors]]
position = 150.0
[[sensors]]
position = 300.0
[output]
variables = ["wheel[*].contact_force", "wheel[*].peak_contact_force", "sensor[*].railpad_force", "sensor[*].rail_displacement", "sensor[*].covered"]
"""


def test_a_ten_second_run_on_the_moving_track_matches_the_native_run(slave, built, tmp_path):
    scenario = tmp_path / "long_fmu.toml"
    scenario.write_text(LONG_RUN_SCENARIO)
    run(built / "wheeltrack", "simulate", scenario, "--out", tmp_path / "out")
    native = read_csv(tmp_path / "out" / "long_fmu.csv")

    s = slave("long")
    s.fmu.setupExperiment(startTime=0.0, stopTime=10.0)
    s.fmu.enterInitializationMode()
    s.fmu.setInteger([s.vr["track.kind"]], [1])
    # The start values carry the default scenario's three flats: keep one, a 1 mm CRF at 30°.
    s.fmu.setInteger([s.vr[f"wheel[1].flat[{k}].type"] for k in range(1, 7)], [3, 0, 0, 0, 0, 0])
    s.fmu.setReal([s.vr["wheel[1].flat[1].depth"], s.vr["wheel[1].flat[1].length"], s.vr["wheel[1].flat[1].position"]],
                  [1e-3, 0.095, math.radians(30)])
    s.fmu.setInteger([s.vr["sensors.count"]], [2])
    s.fmu.setReal([s.vr["sensor[1].position"], s.vr["sensor[2].position"]], [150.0, 300.0])
    s.fmu.setReal([s.vr["solver.step"]], [1e-4])
    s.fmu.exitInitializationMode()
    names = [n for n in native if n != "time"]
    reals = [n for n in names if not n.endswith(".covered")]
    rows = []
    covered = []
    saved = None
    for k in range(10_000):
        s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        rows.append(s.fmu.getReal([s.vr[n] for n in reals]))
        covered.append(s.fmu.getBoolean([s.vr["sensor[1].covered"], s.vr["sensor[2].covered"]]))
        if k == 3_500:
            # On the passage of the sensor at 150 m (model.md 2.1): a state to come back to.
            saved = (k, s.fmu.getFMUstate())
    fmu = np.array(rows)
    covered = np.array(covered)
    # Each sensor is read on its passage: from about 37 m before it (the passage begins 38.4 m before; its
    # sensors are read two spacings on) to 38.4 m past the car's centre (1.25 m behind its front wheel, which
    # starts at 3.7 m), at 120 km/h.
    for j, x in enumerate([150.0, 300.0]):
        on = np.flatnonzero(covered[:, j])
        start, end = (on[0] + 1) * 1e-3, (on[-1] + 1) * 1e-3
        print(f"sensor[{j + 1}] at {x} m covered from {start:.3f} s to {end:.3f} s")
        assert on[-1] - on[0] + 1 == len(on), "one passage, without a gap"
        assert abs((x - 37.2) - (2.45 + start * 120 / 3.6)) < 1.0
        # The second passage is still on at the end of the run (333 m).
        assert abs((x + 38.4) - (2.45 + end * 120 / 3.6)) < 1.0 or on[-1] == len(covered) - 1
    # Back to the state on the passage: the same 200 steps again.
    k0, state = saved
    s.fmu.setFMUstate(state)
    for k in range(k0 + 1, k0 + 201):
        s.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        assert s.fmu.getReal([s.vr[n] for n in reals]) == list(rows[k]), f"step {k} after the rollback"
    s.fmu.freeFMUstate(state)
    for j, n in enumerate(reals):
        assert np.array_equal(fmu[:, j], native[n][1:]), f"{n} differs from the native run"
    peak = fmu[:, reals.index("wheel[1].peak_contact_force")][-1]
    passing = fmu[:, reals.index("sensor[1].railpad_force")]
    print(f"10 s on the moving track through the FMU: front wheel peak {peak / 1e3:.1f} kN, "
          f"sensor[1] pad force peak {passing.max() / 1e3:.1f} kN; identical to the native CSV")
    assert peak > 3 * 66842.8875
    assert passing.max() > 0.4 * 66842.8875, "the sensor at 150 m sees the wheels pass"
