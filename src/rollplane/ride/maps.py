"""Ride maps over speed and road class for several dampers (ROADS.md 4-6, STUDIES.md).

:func:`ride_map`: one road realisation per class serves every speed and damper; the time-domain
runs of a class go through :func:`rollplane.simulate_many` in batches that bound the memory of
the kept series, the frequency-domain ones through the linear model.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ._common import (DEFAULT_DX_M, DEFAULT_LENGTH_M, DEFAULT_SEED, STUDY_DAMPERS, _method,
                      _positive, _statics, _vehicle)
from .frequency_domain import _frequency_domain
from .road_input import random_road_input, road_spec
from .time_domain import time_domain_measures

# memory budget of one parallel batch of series [bytes]
_BATCH_BYTES = 160 * 2 ** 20


def _batches(cases, durations, output_rate, n_outputs):
    """Split cases (sorted by duration) into batches whose series fit the memory budget."""
    order = np.argsort(durations)[::-1]
    batch, batch_max = [], 0.0
    for i in order:
        longest = max(batch_max, durations[i])
        size = (len(batch) + 1) * (longest * output_rate + 1) * n_outputs * 8
        if batch and size > _BATCH_BYTES:
            yield batch
            batch, longest = [], durations[i]
        batch.append(int(i))
        batch_max = longest
    if batch:
        yield batch


def ride_map(vehicle=None, *, speeds, classes, dampers=STUDY_DAMPERS, method="time",
             length_m=DEFAULT_LENGTH_M, seed=DEFAULT_SEED, coherence="class",
             track_width_m=None, preset="exact", seat_offset=None, travel_limit_m=None,
             dx=DEFAULT_DX_M, output_rate=1000.0, progress=True, **solver_options):
    """Ride measures over speed and road class for several dampers (ROADS.md 4-6, STUDIES.md).

    One road realisation per class (same seed), sampled in distance, serves every speed and
    damper: the time-domain runs of one class go through :func:`rollplane.simulate_many` (over
    all cores) in batches that bound the memory of the kept series; each run is reduced to its
    measures at once.

    Parameters
    ----------
    vehicle : Vehicle or FullVehicle, optional
        Default: the built-in vehicle.
    speeds : sequence of float
        Forward speeds [m/s], > 0.
    classes : sequence of str
        ISO 8608 classes (``'A'``..``'H'``).
    dampers : sequence of str
        Damper names of the vehicle (default: the three of STUDIES.md).
    method : {"time", "frequency", "both"}
        ROADS.md 6.
    length_m, seed, coherence, track_width_m
        The road (see :func:`road_spec`).
    preset : {"exact", "paper"}
        Model preset.
    seat_offset : tuple of float
        ``(dy, dz)`` [m] (half-car) or ``(dx, dy, dz)`` [m] (full vehicle) of the seat from
        the default seat, the centreline at G's height at the CG station (default none).
    travel_limit_m : float, optional
        Available strut travel from static (bump-stop clearance) [m].
    dx : float
        Road table spacing [m].
    output_rate : float
        Output samples per second of the runs [Hz].
    progress : bool
        Show a progress bar.
    **solver_options
        ``rtol``, ``atol``, ``max_step`` [s].

    Returns
    -------
    pandas.DataFrame
        One row per (class, speed, damper, method): ``road_class``, ``speed_m_s``, ``damper``,
        ``method``, ``status`` (``ok``/``failed``), ``message`` and the measures (empty for a
        failed run).
    """
    from tqdm.auto import tqdm

    from ..models import model_of
    from ..solve import simulate_many

    vehicle = _vehicle(vehicle)
    method = _method(method)
    speeds = [_positive("speeds", s) for s in speeds]
    classes = [str(c).strip().upper() for c in classes]
    dampers = list(dampers)
    if not speeds or not classes or not dampers:
        raise ValueError("speeds, classes and dampers must each hold at least one value")
    for name in dampers:
        vehicle.with_damper(name)  # validates the name
    statics = {name: _statics(vehicle.with_damper(name)) for name in dampers}
    rows = []
    n_time = len(classes) * len(speeds) * len(dampers) if method != "frequency" else 0
    bar = tqdm(total=n_time, disable=not progress or n_time == 0, unit="run",
               desc="ride map (time domain)")
    try:
        for road_class in classes:
            spec = road_spec(road_class, vehicle=vehicle, length_m=length_m, seed=seed,
                             coherence=coherence, track_width_m=track_width_m)
            road = random_road_input(spec, dx)
            if method in ("time", "both"):
                combos = [(v, d) for v in speeds for d in dampers]
                cases = [dict(input="road", road=road.profile, speed=v,
                              duration=road.duration(v), damper=d, preset=preset)
                         for v, d in combos]
                durations = np.array([c["duration"] for c in cases])
                for batch in _batches(cases, durations, output_rate,
                                      model_of(vehicle).N_OUTPUTS):
                    results = simulate_many([cases[i] for i in batch], vehicle, series=True,
                                            output_rate=output_rate, progress=False,
                                            **solver_options)
                    for i, result in zip(batch, results):
                        v, d = combos[i]
                        row = {"road_class": road_class, "speed_m_s": v, "damper": d,
                               "method": "time", "status": result.status,
                               "message": result.message}
                        if result.ok:
                            run_vehicle = vehicle.with_damper(d)
                            row.update(time_domain_measures(
                                result, run_vehicle, road, v, seat_offset=seat_offset,
                                travel_limit_m=travel_limit_m, statics=statics[d]))
                        rows.append(row)
                    del results
                    bar.update(len(batch))
            if method in ("frequency", "both"):
                for v in speeds:
                    for d in dampers:
                        run_vehicle = vehicle.with_damper(d)
                        row = {"road_class": road_class, "speed_m_s": v, "damper": d,
                               "method": "frequency", "status": "ok", "message": "ok"}
                        row.update(_frequency_domain(
                            run_vehicle, road, v, preset=preset, seat_offset=seat_offset,
                            travel_limit_m=travel_limit_m, statics=statics[d])["measures"])
                        rows.append(row)
    finally:
        bar.close()
    frame = pd.DataFrame.from_records(rows)
    key = ["road_class", "method", "damper", "speed_m_s"]
    order = {name: i for i, name in enumerate(dampers)}
    frame = frame.sort_values(key, key=lambda col: col.map(order) if col.name == "damper"
                              else col, kind="stable").reset_index(drop=True)
    return frame
