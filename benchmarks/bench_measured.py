"""Measured-data benchmarks (issue 19): called by ``benchmarks/run.py`` (``run(quick, line)``).

1. ``measured_mdf_read_s``: a 10-minute, 100-channel, 1 kHz ASAM MDF4 file (one channel group,
   float32 samples, written by asammdf into a temporary folder; not timed) read by
   :func:`rollplane.measured.read_measured` through a channel map of its 4 posts and 4 body
   channels: open, select, convert the units, check (the 92 other channels ignored and listed);
   target < 5 s;
2. ``calibrate_fullcar_s``: a three-parameter full-vehicle calibration (``front.zeta_c``,
   ``axles.rear.dampers.linear.coefficient``, ``sprung.pitch_inertia``) on a 3.5-s four-post-rig
   run at 200 Hz with 2 % noise, warm kernel; target < 60 s.

The quick run uses a 1-minute file (``measured_mdf_read_s`` is then not the figure of record).
"""
from __future__ import annotations

import math
import tempfile
import time
from pathlib import Path

import numpy as np

MAP = """
[inputs]
z_0FL = "Post_FL_Disp"
z_0FR = "Post_FR_Disp"
z_0RL = "Post_RL_Disp"
z_0RR = "Post_RR_Disp"
[outputs]
pitch_deg = {channel = "Body_Pitch", unit = "rad"}
roll_deg = {channel = "Body_Roll", unit = "rad"}
z_s_ddot = {channel = "AccZ_CG", unit = "g"}
F_tRR = "WFT_RR_Fz"
"""
PARAMS = ("front.zeta_c=0.1:0.6,axles.rear.dampers.linear.coefficient=1000:8000,"
          "sprung.pitch_inertia=1500:4500")


def _write_big_mdf(path, minutes, channels=100, rate=1000.0):
    from asammdf import MDF, Signal

    n = int(minutes * 60 * rate)
    t = np.arange(n) / rate
    rng = np.random.default_rng(1)
    names = ["Post_FL_Disp", "Post_FR_Disp", "Post_RL_Disp", "Post_RR_Disp", "Body_Pitch",
             "Body_Roll", "AccZ_CG", "WFT_RR_Fz"]
    units = ["mm"] * 4 + ["", "", "", "kN"]
    names += [f"Logger_Ch{k:03d}" for k in range(channels - len(names))]
    units += ["V"] * (channels - len(units))
    mdf = MDF(version="4.10")
    signals = []
    for k, (name, unit) in enumerate(zip(names, units)):
        base = np.sin(2 * math.pi * (0.5 + 0.1 * k) * t) + 0.01 * rng.standard_normal(n)
        if name == "WFT_RR_Fz":
            base = 4.0 + 0.3 * base
        signals.append(Signal(base.astype(np.float32), t, name=name, unit=unit))
    mdf.append(signals, comment="logger")
    mdf.save(path, overwrite=True)
    mdf.close()
    return path


def bench_mdf_read(quick, line=print):
    from rollplane.measured import read_measured

    minutes = 1.0 if quick else 10.0
    with tempfile.TemporaryDirectory() as folder:
        path = _write_big_mdf(Path(folder) / "logger.mf4", minutes)
        cmap = Path(folder) / "map.toml"
        cmap.write_text(MAP)
        best = math.inf
        for _ in range(3):
            start = time.perf_counter()
            run = read_measured(path, channels=cmap, model="full")
            best = min(best, time.perf_counter() - start)
        size = path.stat().st_size / 1e6
    line(f"measured: read {minutes:g}-min, 100-channel, 1 kHz MDF4 ({size:.0f} MB), 8 mapped "
         f"channels of {len(run.info['ignored_channels']) + 8}: {best:.3f} s")
    return {"measured_mdf_read_s": best, "measured_mdf_minutes": minutes}


def bench_calibrate_fullcar(line=print):
    import rollplane
    from rollplane.calibrate import calibrate, fitted_vehicle_data, load_vehicle_data
    from rollplane.inputs import WheelProfiles
    from rollplane.measured import measured_run
    from rollplane.vehicle import any_vehicle_from_dict

    truth = {"front.zeta_c": 0.22, "front.rho": 1.0,
             "axles.rear.dampers.linear.coefficient": 3000.0, "sprung.pitch_inertia": 3000.0}
    data, _ = load_vehicle_data(model="full")
    vehicle = any_vehicle_from_dict(fitted_vehicle_data(data, truth), "truth")
    t = np.arange(701) / 200.0

    def pulse(t0, amplitude):
        tau = np.clip(t - t0, 0.0, None) * 15.0
        return amplitude * math.e ** 2 / 4 * tau ** 2 * np.exp(-tau)

    posts = {"z_0FL": pulse(0.2, 0.02) + pulse(1.6, -0.01), "z_0FR": pulse(0.2, 0.02),
             "z_0RL": pulse(0.9, 0.015), "z_0RR": pulse(0.9, 0.015) + pulse(2.6, -0.01)}
    result = rollplane.simulate(vehicle, input="road", road=WheelProfiles(t, *posts.values()),
                                duration=3.51, rtol=1e-10)
    rng = np.random.default_rng(2)
    channels = {}
    for name in ("pitch_deg", "z_s_ddot", "F_tRR"):
        values = np.interp(t, result.time, result[name])
        channels[name] = values + 0.02 * np.ptp(values) * rng.standard_normal(t.size)
    run = measured_run(t, posts, channels, model="full", kind="rig")
    calibrate(run, "sprung.pitch_inertia=1500:4500", max_nfev=2)   # warm the kernel
    start = time.perf_counter()
    fit = calibrate(run, PARAMS)
    seconds = time.perf_counter() - start
    line(f"measured: full-vehicle calibration, 3 parameters, 3.5-s rig run: {seconds:.2f} s "
         f"({fit.nfev} evaluations, converged {fit.converged})")
    return {"calibrate_fullcar_s": seconds, "calibrate_fullcar_nfev": fit.nfev}


def run(quick, line=print):
    """The figures of this benchmark (module docstring)."""
    out = bench_mdf_read(quick, line)
    out.update(bench_calibrate_fullcar(line))
    return out


if __name__ == "__main__":
    import sys

    print(run("--quick" in sys.argv))
