"""What the handling model's largest step costs in accuracy (issue 18; docs/performance.md).

Not a timing: for a step steer, a sine with dwell and a fishhook of the default full vehicle,
with its linear tire and with the packaged Magic Formula tire, each run at the default tolerance
with a largest step of 10 ms and of 20 ms is compared with a tight reference (``rtol`` 1e-10,
2-ms bound) on the 1-kHz output samples: the largest ``|x - x_ref|`` of each measure over the
run, over that measure's peak ``max |x_ref|``, and the worst of those over the measures
(``a_y``, yaw rate, sideslip, roll, and each tire's ``F_z``, ``F_y``, slip angle).

    python benchmarks/handling_step_bound.py [--more]

``--more`` adds a 12-s ramp steer and an ISO 3888-2 lane change (the path-following driver).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_handling import STEP_RUN, magic_formula_vehicle  # noqa: E402

CORNERS = ("FL", "FR", "RL", "RR")
MEASURES = (("a_y", "r_deg_s", "beta_deg", "roll_deg")
            + tuple(f"F_z{c}" for c in CORNERS) + tuple(f"F_y{c}" for c in CORNERS)
            + tuple(f"alpha_{c}_deg" for c in CORNERS))
REFERENCE = {"rtol": 1e-10, "max_step": 2e-3}
BOUNDS = (1e-2, 2e-2)     # [s]


def steer_at_0_3g(vehicle):
    """FMVSS 126's ``A`` [deg]: the steering-wheel angle of a 13.5 deg/s ramp at 0.3 g."""
    import rollplane

    ramp = rollplane.simulate(vehicle, input="ramp-steer", steer_rate=13.5, speed=80 / 3.6,
                              duration=12.0, max_step=1e-2)
    a_y, steer = np.abs(ramp["a_y"]), np.abs(ramp["delta_sw_deg"])
    i = int(np.flatnonzero(a_y >= 0.3 * 9.80665)[0])
    return float(np.interp(0.3 * 9.80665, a_y[i - 1:i + 1], steer[i - 1:i + 1]))


def deviation(run, reference):
    """``(worst, measure)``: the largest deviation of a measure over its peak, and which."""
    n = min(len(run["t"]), len(reference["t"]))
    worst = (0.0, None)
    for name in MEASURES:
        ref = np.asarray(reference[name])[:n]
        scale = np.max(np.abs(ref))
        if scale > 0:
            value = float(np.max(np.abs(np.asarray(run[name])[:n] - ref)) / scale)
            worst = max(worst, (value, name))
    return worst


def main():
    import rollplane
    from rollplane.vehicle import load_vehicle

    full = load_vehicle(model="full")
    for tire, vehicle in (("linear", full), ("Magic Formula", magic_formula_vehicle(full))):
        a_deg = steer_at_0_3g(vehicle)
        runs = {"step steer 30 deg": dict(STEP_RUN),
                f"sine with dwell 6.5 A ({6.5 * a_deg:.0f} deg)":
                    dict(input="sine-dwell", steer=min(6.5 * a_deg, 300.0), speed=80 / 3.6,
                         duration=5.0),
                "fishhook 6.5 A, 50 mph": dict(input="fishhook", steer=a_deg,
                                               speed=50 * 0.44704, duration=6.0)}
        if "--more" in sys.argv:
            runs.update({"ramp steer 13.5 deg/s, 12 s": dict(input="ramp-steer",
                                                              steer_rate=13.5, speed=80 / 3.6,
                                                              duration=12.0),
                         "lane change 60 km/h": dict(input="lane-change", speed=60 / 3.6,
                                                     duration=8.0)})
        print(f"{tire} tire (A = {a_deg:.2f} deg)")
        for label, case in runs.items():
            reference = rollplane.simulate(vehicle, **case, **REFERENCE)
            line = [f"  {label}: reference {reference.status}, "
                    f"{reference.stats['rhs_evaluations']} evaluations"]
            for bound in BOUNDS:
                result = rollplane.simulate(vehicle, **case, max_step=bound)
                worst, name = deviation(result, reference)
                line.append(f"{bound * 1e3:.0f} ms: {worst:.2e} ({name}), "
                            f"{result.stats['rhs_evaluations']} evaluations, {result.status}"
                            f"{'' if len(result['t']) == len(reference['t']) else ', length differs'}")
            print("; ".join(line), flush=True)


if __name__ == "__main__":
    main()
