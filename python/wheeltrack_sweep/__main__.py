"""python -m wheeltrack_sweep FILE --out DIR [--scheduler ADDRESS] [--fmu PATH]

Runs every point of the sweep file FILE through the FMU on Dask workers and
writes DIR/<name>.csv, the table of ``wheeltrack sweep`` (byte for byte,
impact columns included). Without --scheduler a LocalCluster of
--workers processes is started and stopped. Exit status: 0 every point ran;
100 + the number of failed points (at most 200) when some failed; 1 when the
sweep could not run (bad file, unreachable scheduler): no table is written.
"""

import argparse
import os
import sys

from .driver import SweepError, run_sweep


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m wheeltrack_sweep", description=__doc__.split("\n\n")[1])
    parser.add_argument("sweep", help="the sweep file (TOML), e.g. sweeps/speed_depth.toml")
    parser.add_argument("--out", required=True, help="output directory (created if missing)")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://10.0.0.5:8786 (default: a LocalCluster)")
    parser.add_argument("--fmu", default="fmu/WheelTrack.fmu", help="the FMU (default fmu/WheelTrack.fmu)")
    parser.add_argument("--wheeltrack", default=None, help="the wheeltrack CLI that resolves the points (default: $WHEELTRACK_CLI (or $WHEELTRACK), wheeltrack on PATH, ./target/release/wheeltrack, or the build of the checkout an editable install sits in)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="LocalCluster worker processes (default: every core)")
    parser.add_argument("--timeout", type=float, default=10.0, help="seconds to wait for the scheduler (default 10)")
    args = parser.parse_args(argv)
    try:
        report = run_sweep(
            args.sweep,
            args.out,
            fmu=args.fmu,
            scheduler=args.scheduler,
            workers=args.workers,
            wheeltrack=args.wheeltrack,
            timeout=args.timeout,
            log=print,
        )
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    if report["failed"]:
        print(f"error: {report['failed']} of {report['points']} points failed (rows with status \"failed\" in {report['table']})", file=sys.stderr)
        for point, message in report["first_failures"]:
            print(f"  point {point}: {message}", file=sys.stderr)
        return 100 + min(report["failed"], 100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
