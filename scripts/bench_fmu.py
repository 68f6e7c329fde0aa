#!/usr/bin/env python3
"""R5 of the benchmark: the default scenario (R1) driven through WheelTrack.fmu
by fmpy's FMU2Slave, stepping with a 1e-4 s communication step; once with
doStep alone and once also reading every output after each step through
fmpy's getReal/getBoolean (which then dominate: each Python call costs several
microseconds). Reports the best of three runs (instantiation and
initialization not timed, as in the native cases) and, given the native R1
wall time, the ratios.

usage: bench_fmu.py FMU [NATIVE_R1_WALL_SECONDS]
"""
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H = 1e-4


def run_once(md, unzipped, read_outputs):
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="bench",
    )
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    reals = [v.valueReference for v in outputs if v.type == "Real"]
    booleans = [v.valueReference for v in outputs if v.type == "Boolean"]
    integers = [v.valueReference for v in outputs if v.type == "Integer"]
    steps = round(float(md.defaultExperiment.stopTime) / H)
    start = time.perf_counter()
    for k in range(steps):
        slave.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        if read_outputs:
            slave.getReal(reals)
            slave.getBoolean(booleans)
            slave.getInteger(integers)
    wall = time.perf_counter() - start
    slave.terminate()
    slave.freeInstance()
    return steps, wall


def main(fmu, native_wall=None):
    md = read_model_description(fmu)
    unzipped = extract(fmu)
    run_once(md, unzipped, False)  # warm-up
    for read_outputs, what in ((False, "doStep only"), (True, "doStep + every output read after each step")):
        steps, wall = min((run_once(md, unzipped, read_outputs) for _ in range(3)), key=lambda r: r[1])
        line = (
            f"R5 ({what}): default scenario through the FMU, fmpy FMU2Slave, {steps} steps of {H:g} s: "
            f"wall {wall:.3f} s, real-time factor {steps * H / wall:.2f}"
        )
        if native_wall is not None:
            line += f", {wall / float(native_wall):.2f} x native R1 ({float(native_wall):.3f} s)"
        print(line)

if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
