"""``rollplane tire``: a tire's characteristic curves (CSV + figures) from a .tir file.

Thin layer over :func:`rollplane.tires.curves` and :mod:`rollplane.plots.tire`.
"""
from __future__ import annotations

from pathlib import Path


def add_parser(subparsers):
    from ..tires import DEFAULT_TIR

    parser = subparsers.add_parser(
        "tire", help="tire characteristic curves from a .tir file (Magic Formula)",
        description="Characteristic curves of a TNO/ADAMS tire property file (PAC2002 / MF 5.2, "
                    "MF 6.1/6.2): F_y and M_z against slip angle at 0.5, 1 and 1.5 x FNOMIN and "
                    "cambers 0, +-3 deg; F_x against longitudinal slip; combined-slip curves; "
                    "cornering and camber stiffness against load. In the file's TYDEX W-axis "
                    "signs. Writes DIR/<table>.csv beside DIR/<table>.png/.svg (lateral, "
                    "longitudinal, combined_lateral, combined_longitudinal, stiffness) and "
                    "DIR/tire_summary.json.")
    parser.add_argument("--file", default=str(DEFAULT_TIR), metavar="X.tir",
                        help=f"tire property file (default: the packaged {DEFAULT_TIR.stem})")
    parser.add_argument("--side", choices=("left", "right"), default=None,
                        help="mounting side (default: the file's TYRESIDE, no mirroring)")
    parser.add_argument("--pressure", type=float, default=None, metavar="PA",
                        help="inflation pressure [Pa] of an MF 6.1 file (default: its INFLPRES, "
                             "else NOMPRES)")
    parser.add_argument("--alpha-max", type=float, default=15.0, metavar="DEG",
                        help="largest slip angle [deg] (default 15)")
    parser.add_argument("--kappa-max", type=float, default=0.3, metavar="K",
                        help="largest longitudinal slip [-] (default 0.3)")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run_tire)


def run_tire(args):
    from ..tires import curves, read_tir
    from ..tires.study import write_tire_curves

    tire = read_tir(args.file, pressure=args.pressure)
    result = curves(tire, alpha_max_deg=args.alpha_max, kappa_max=args.kappa_max,
                    side=args.side)           # everything computed before anything is written
    out = write_tire_curves(result, Path(args.out))
    s = result.summary
    print(f"{tire.name} ({tire.format}, TYRESIDE {tire.tyreside}): FNOMIN {s['nominal_load_N']:.0f} N, "
          f"cornering stiffness {s['cornering_stiffness_at_nominal_N_per_rad']:.0f} N/rad "
          f"({s['cornering_stiffness_at_nominal_per_load_1_per_rad']:+.2f} FNOMIN/rad), "
          f"peak F_y {s['peak_fy_at_nominal_N']:.0f} N, peak F_x {s['peak_fx_at_nominal_N']:.0f} N")
    clipped = {k: v for k, v in s["clipped_points"].items() if v}
    if clipped:
        print("clipped to the file's ranges: "
              + ", ".join(f"{k} {v} points" for k, v in clipped.items()))
    print(f"-> {out}")
