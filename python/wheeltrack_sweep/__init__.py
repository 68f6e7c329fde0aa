"""Run a wheeltrack parameter sweep (``sweeps/*.toml``) through ``WheelTrack.fmu``
with fmpy on a Dask cluster, writing the same table as ``wheeltrack sweep``.

The points (each one's FMI start values, stop time and output step) come
from the native CLI, ``wheeltrack sweep FILE --print-points``: the sweep's
axes name scenario keys (``speed_kmh``, ``wheel1.flats[1].position_deg``,
``contact.model``) that only the scenario loader turns into FMI values, and
random points come from the CLI's seeded generator, so both drivers run the
same points bit for bit. The FMU is sent to the workers once (scattered to
every worker), unpacked once per worker process, and every point is a fresh
FMU instance stepped every ``output_step`` as the native sweep steps its
simulation; the metrics are computed exactly as ``report::summary::WheelTracker``
does (same operations in the same order, so the same bits).

The impact columns (``wheel[i].impacts``, ``impact_min``, ``impact_mean``,
``impact_max``) are the FMU outputs ``wheel[i].impact_count``,
``impact_min``, ``impact_mean`` and ``impact_max`` read at the end of each
point's run, where they are the run's figures (the passages still in
progress included, docs/model.md §8.1), computed by the same code as the
native table's. The FMU gives 0 for the ratios of a wheel without impacts
(FMI outputs cannot be NaN); the table leaves those cells empty, as the
native one does. So the whole table is the native table, byte for byte.
"""

from .driver import (  # noqa: F401
    SweepError,
    format_number,
    load_points,
    read_table,
    run_point,
    run_sweep,
)

__all__ = ["SweepError", "format_number", "load_points", "read_table", "run_point", "run_sweep"]
