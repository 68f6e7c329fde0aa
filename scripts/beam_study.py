#!/usr/bin/env python3
"""What the Timoshenko rail changes (issue 31, item 4): runs the paper's study
cases 3, 4 and 6 and the detector site with `track.rail_beam =
"euler_bernoulli"` (as shipped) and `"timoshenko"`, and prints as Markdown

- per variant and wheel, the peak contact force ratio F/P_w (the summary's
  `peak F/Pw`) and, for wheel 1, the mean of its impacts' peaks (the
  summary's `mean F/Pw`, model.md §8.1), both beams and the change;
- the detector site's sensor: peak rail displacement, peak downward and
  upward rail acceleration, peak pad force of the nearest sleeper;
- the wall time of each `wheeltrack simulate` (one process, all variants).

A measurement, not a test: nothing here is asserted but that the runs
succeed. The Timoshenko copy of each scenario is the shipped file with
`rail_beam = "timoshenko"` added to its `[track]` table (checked: the copy
parses to the shipped file's keys plus that one). With `--step H` both
beams run with `solver.step = output_step = H` (a step check); with
`--output-step H` only the output step changes (the shipped files output
every 1e-4 s, so the sensor's peaks are those of 10 kHz samples).

Usage: python3 scripts/beam_study.py [--step H | --output-step H] [--out DIR]
(builds the CLI with `cargo build --release --bin wheeltrack` first; python3
3.11 or later, standard library only)."""
import argparse
import csv
import pathlib
import re
import subprocess
import sys
import tempfile
import time
import tomllib

root = pathlib.Path(__file__).resolve().parent.parent
cli = root / "target" / "release" / "wheeltrack"
CASES = ["case3_flat_sequences", "case4_flat_speeds", "case6_combined_flats", "detector_site"]
BEAMS = ["euler_bernoulli", "timoshenko"]
RUN_LINE = re.compile(r"^  (.+?)\s{2,}[\d.]+ km/h, [\d.e+-]+ s, \d+ rows -> (.+\.csv)$")


def with_keys(text, table, keys):
    """`text` (a scenario file) with `keys` set in `[table]` (top level when
    `table` is None): added after the table's header, or in a new table
    before the first table when it has none; a top-level key is replaced
    where it stands. Checked by parsing both."""
    lines = text.splitlines()
    first_table = next((i for i, l in enumerate(lines) if l.startswith("[")), len(lines))
    new = [f"{k} = {v!r}".replace("'", '"') for k, v in keys.items()]
    if table is None:
        for k, line in zip(keys, new):
            at = [i for i, l in enumerate(lines[:first_table]) if re.match(rf"{k}\s*=", l)]
            if at:
                lines[at[0]] = line
            else:
                lines.insert(first_table, line)
                first_table += 1
    else:
        header = f"[{table}]"
        at = [i for i, l in enumerate(lines) if l.strip() == header]
        if at:
            lines[at[0] + 1 : at[0] + 1] = new
        else:
            lines[first_table:first_table] = [header, *new, ""]
    out = "\n".join(lines) + "\n"
    expected = tomllib.loads(text)
    (expected.setdefault(table, {}) if table else expected).update(keys)
    assert tomllib.loads(out) == expected, f"setting {table}.{keys} did not give the expected file"
    return out


def simulate(scenario, out):
    """Runs `wheeltrack simulate`; returns ({label: csv path}, wall s)."""
    start = time.perf_counter()
    run = subprocess.run([str(cli), "simulate", str(scenario), "--out", str(out), "--quiet"], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if run.returncode != 0:
        sys.exit(f"wheeltrack simulate {scenario} failed ({run.returncode}):\n{run.stdout}{run.stderr}")
    runs = {m.group(1).strip(): pathlib.Path(m.group(2)) for m in map(RUN_LINE.match, run.stdout.splitlines()) if m}
    assert runs, f"no runs in the output of wheeltrack simulate {scenario}:\n{run.stdout}"
    return runs, wall


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def measure(path):
    """Peaks of one run's CSV and its impacts CSV."""
    c = columns(path)
    wheels = sorted({int(m.group(1)) for k in c if (m := re.match(r"wheel\[(\d+)\]\.peak_force_ratio$", k))})
    result = {"peak": {w: c[f"wheel[{w}].peak_force_ratio"][-1] for w in wheels}}
    impacts = path.with_name(path.stem + "-impacts.csv")
    result["impacts"] = {}
    if impacts.exists():
        with open(impacts, newline="") as f:
            for r in csv.DictReader(f):
                result["impacts"].setdefault(int(r["wheel"]), []).append(float(r["peak_force_ratio"]))
    if "sensor[1].rail_acceleration" in c:
        a = c["sensor[1].rail_acceleration"]
        result["sensor"] = {
            "rail displacement, max (mm)": 1e3 * max(c["sensor[1].rail_displacement"]),
            "rail acceleration, max downward (m/s²)": max(a),
            "rail acceleration, max upward (m/s²)": -min(a),
            "pad force, max (kN)": 1e-3 * max(c["sensor[1].railpad_force"]),
        }
    return result


def change(eb, ti):
    return f"{100.0 * (ti / eb - 1.0):+.1f} %"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--step", type=float, help="solver.step and output_step of every run, s (default: the files')")
    parser.add_argument("--output-step", type=float, help="output_step of every run, s (default: the files')")
    parser.add_argument("--out", type=pathlib.Path, help="keep the scenario copies and outputs here (default: a temporary directory)")
    parser.add_argument("--no-build", action="store_true", help="use target/release/wheeltrack as it is")
    args = parser.parse_args()
    if not args.no_build:
        subprocess.run(["cargo", "build", "--release", "--bin", "wheeltrack"], cwd=root, check=True)
    with tempfile.TemporaryDirectory() as tmp:
        work = args.out or pathlib.Path(tmp)
        results, walls = {}, {}
        for case in CASES:
            text = (root / "scenarios" / f"{case}.toml").read_text()
            if args.step:
                text = with_keys(text, "solver", {"step": args.step})
                text = with_keys(text, None, {"output_step": args.step})
            elif args.output_step:
                text = with_keys(text, None, {"output_step": args.output_step})
            for beam in BEAMS:
                variant = with_keys(text, "track", {"rail_beam": beam})
                (work / beam).mkdir(parents=True, exist_ok=True)
                scenario = work / beam / f"{case}.toml"
                scenario.write_text(variant)
                runs, walls[case, beam] = simulate(scenario, work / beam / "out")
                results[case, beam] = {label: measure(p) for label, p in runs.items()}
        options = f" --step {args.step:g}" if args.step else f" --output-step {args.output_step:g}" if args.output_step else ""
        report(results, walls, options)


def report(results, walls, options):
    eb_name, ti_name = "Euler–Bernoulli", "Timoshenko"
    print(f"Peak contact force ratio F/P_w per run (`python3 scripts/beam_study.py{options}`):\n")
    print(f"| case | run | wheel 1 peak F/P_w, {eb_name} | {ti_name} | change | wheel 1 mean of impacts, {eb_name} | {ti_name} | change | wheel 2 peak F/P_w, {eb_name} | {ti_name} | change |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for case in CASES:
        eb_runs, ti_runs = results[case, BEAMS[0]], results[case, BEAMS[1]]
        assert eb_runs.keys() == ti_runs.keys(), (case, eb_runs.keys(), ti_runs.keys())
        for label in eb_runs:
            eb, ti = eb_runs[label], ti_runs[label]
            cells = [case.split("_")[0], label]
            cells += [f"{eb['peak'][1]:.3f}", f"{ti['peak'][1]:.3f}", change(eb["peak"][1], ti["peak"][1])]
            mean = [sum(r["impacts"].get(1, [])) / max(len(r["impacts"].get(1, [])), 1) for r in (eb, ti)]
            counts = [len(r["impacts"].get(1, [])) for r in (eb, ti)]
            cells += [f"{mean[0]:.3f} ({counts[0]})", f"{mean[1]:.3f} ({counts[1]})", change(*mean)] if all(counts) else ["–", "–", "–"]
            cells += [f"{eb['peak'][2]:.3f}", f"{ti['peak'][2]:.3f}", change(eb["peak"][2], ti["peak"][2])]
            print("| " + " | ".join(cells) + " |")
    print("\n(in brackets: the number of impacts, passages of a defect reaching 1.5 P_w)\n")
    for case in CASES:
        for label, eb in results[case, BEAMS[0]].items():
            if "sensor" not in eb:
                continue
            ti = results[case, BEAMS[1]][label]
            print(f"{case}, sensor 1 ({label}):\n")
            print(f"| quantity | {eb_name} | {ti_name} | change |\n|---|---:|---:|---:|")
            for q, v in eb["sensor"].items():
                print(f"| {q} | {v:.4g} | {ti['sensor'][q]:.4g} | {change(v, ti['sensor'][q])} |")
            print()
    print("Wall time of `wheeltrack simulate` (all runs of the file, one process; short runs, noisy):\n")
    print(f"| case | {eb_name} s | {ti_name} s | ratio |\n|---|---:|---:|---:|")
    for case in CASES:
        eb, ti = walls[case, BEAMS[0]], walls[case, BEAMS[1]]
        print(f"| {case.split('_')[0]} | {eb:.3f} | {ti:.3f} | {ti / eb:.2f} |")


if __name__ == "__main__":
    main()
