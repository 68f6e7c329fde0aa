"""A front wheel set up from scratch through the FMU, stepped with fmpy's FMU2Slave.

The FMU's start values are the default scenario (three 3 mm flats in wheel 1's slots 1-3), so the
wheel is first made round by setting every flat slot's type to 0; then one 1 mm, 95 mm completely
rounded flat goes into slot 1. The run steps 0.12 s at 80 km/h every 1e-4 s, records the front
wheel's contact force and writes OUT/wheel_from_scratch.svg (drawn by hand: no plotting package
needed) and OUT/wheel_from_scratch.csv.

Usage: python examples/python/wheel_from_scratch.py [FMU] [OUT]
       (defaults: fmu/WheelTrack.fmu and out/)
"""

import pathlib
import shutil
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FLAT_SLOTS = 6
WHEELS = (1, 2)
STEP = 1e-4
STOP = 0.12
CRF = 3  # wheel[i].flat[k].type: 0 none, 1 NFF, 2 PRF, 3 CRF


def simulate(fmu_path):
    """(times, contact forces in N, peak force ratio) of the front wheel."""
    md = read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(fmu_path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="from_scratch")
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        fmu.enterInitializationMode()
        # A round wheel: no flat in any slot (harmonic amplitudes already start at 0).
        fmu.setInteger([vr[f"wheel[{i}].flat[{k}].type"] for i in WHEELS for k in range(1, FLAT_SLOTS + 1)],
                       [0] * (len(WHEELS) * FLAT_SLOTS))
        # One flat, every field set (length 0 would take it from the depth, eqs. 17-19).
        fmu.setInteger([vr["wheel[1].flat[1].type"]], [CRF])
        fmu.setReal([vr["wheel[1].flat[1].depth"], vr["wheel[1].flat[1].length"],
                     vr["wheel[1].flat[1].position"], vr["speed"]],
                    [1e-3, 0.095, 0.6, 80 / 3.6])
        fmu.exitInitializationMode()
        force = vr["wheel[1].contact_force"]
        times, forces = [0.0], [fmu.getReal([force])[0]]
        for n in range(round(STOP / STEP)):
            fmu.doStep(currentCommunicationPoint=n * STEP, communicationStepSize=STEP)
            times.append((n + 1) * STEP)
            forces.append(fmu.getReal([force])[0])
        peak_ratio = fmu.getReal([vr["wheel[1].peak_force_ratio"]])[0]
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
    return times, forces, peak_ratio


def svg_plot(times, forces, title):
    """A line plot of the contact force (kN) against time (s) as an SVG document."""
    width, height, left, right, top, bottom = 720, 360, 70, 20, 40, 50
    t_max = times[-1]
    f_max = max(forces) / 1e3 * 1.05
    f_min = min(0.0, min(forces) / 1e3)

    def x(t):
        return left + (width - left - right) * t / t_max

    def y(f_kn):
        return top + (height - top - bottom) * (f_max - f_kn) / (f_max - f_min)

    points = " ".join(f"{x(t):.2f},{y(f / 1e3):.2f}" for t, f in zip(times, forces))
    ticks = []
    for k in range(7):
        t = t_max * k / 6
        ticks.append(f'<text x="{x(t):.1f}" y="{height - bottom + 18}" text-anchor="middle">{t:.2f}</text>')
    step_kn = 50
    for f in range(0, int(f_max) + 1, step_kn):
        ticks.append(f'<line x1="{left}" x2="{width - right}" y1="{y(f):.1f}" y2="{y(f):.1f}" stroke="#ddd"/>')
        ticks.append(f'<text x="{left - 6}" y="{y(f) + 4:.1f}" text-anchor="end">{f}</text>')
    return "\n".join([
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
        '<rect width="100%" height="100%" fill="white"/>',
        f'<text x="{width / 2}" y="22" text-anchor="middle" font-size="14">{title}</text>',
        *ticks,
        f'<polyline fill="none" stroke="#1f77b4" stroke-width="1.2" points="{points}"/>',
        f'<text x="{width / 2}" y="{height - 12}" text-anchor="middle">time (s)</text>',
        f'<text x="16" y="{height / 2}" text-anchor="middle" transform="rotate(-90 16 {height / 2})">contact force (kN)</text>',
        "</svg>",
        "",
    ])


def main():
    fmu_path = sys.argv[1] if len(sys.argv) > 1 else "fmu/WheelTrack.fmu"
    out = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else "out")
    out.mkdir(parents=True, exist_ok=True)
    times, forces, peak_ratio = simulate(fmu_path)
    with open(out / "wheel_from_scratch.csv", "w") as f:
        f.write("time,wheel[1].contact_force\n")
        f.writelines(f"{t!r},{v!r}\n" for t, v in zip(times, forces))
    title = f"1 mm CRF on a round front wheel at 80 km/h: peak F/Pw {peak_ratio:.2f}"
    (out / "wheel_from_scratch.svg").write_text(svg_plot(times, forces, title), encoding="utf-8")
    print(f"peak contact force {max(forces) / 1e3:.1f} kN (sampled), peak F/Pw {peak_ratio:.2f}; "
          f"wrote {out / 'wheel_from_scratch.svg'}")


if __name__ == "__main__":
    main()
