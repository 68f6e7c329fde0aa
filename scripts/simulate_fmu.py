#!/usr/bin/env python3
"""Simulates WheelTrack.fmu's default experiment with fmpy, writes every output
to a CSV, and, given the native CLI's CSV of the same scenario, reports the
largest difference between the two.

usage: simulate_fmu.py FMU OUT_CSV [NATIVE_CSV]
"""
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu


def main(fmu, out_csv, native_csv=None):
    md = read_model_description(fmu)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    step = float(md.defaultExperiment.stepSize)
    result = simulate_fmu(fmu, output_interval=step, output=outputs)
    names = ["time"] + outputs
    table = np.column_stack([result[n].astype(float) for n in names])
    np.savetxt(out_csv, table, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    print(f"wrote {out_csv}: {len(table)} rows, stop time {result['time'][-1]:.4f} s")
    for wheel in (1, 2):
        # The FMU's own peak, located inside the integration steps (the
        # largest output sample can miss an impact between samples).
        w = f"wheel[{wheel}]"
        print(
            f"  {w}: peak force ratio {result[w + '.peak_force_ratio'][-1]:.4f} at t = {result[w + '.peak_time'][-1]:.5f} s, "
            f"x = {result[w + '.peak_position'][-1]:.4f} m (largest output sample {np.max(result[w + '.force_ratio']):.4f})"
        )
    if native_csv:
        native = np.genfromtxt(native_csv, delimiter=",", names=True, deletechars="")
        if not np.array_equal(result["time"], native["time"]):
            sys.exit("FMU and native runs have different communication points")
        worst, where = 0.0, ""
        # The native CSV has the columns of the scenario (no unused sensor slots).
        compared = [n for n in outputs if n in native.dtype.names]
        for n in compared:
            a = result[n].astype(float)
            b = native[n].astype(float)
            scale = max(np.max(np.abs(b)), 1e-300)
            d = float(np.max(np.abs(a - b)) / scale)
            if d > worst:
                worst, where = d, n
        print(f"  FMU vs native CLI, {len(compared)} outputs at the same {len(result['time'])} times: largest difference {worst:.3e} of the output's peak" + (f" ({where})" if where else " (identical)"))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
