"""``rollplane synthesize``: the Pareto trade-off of damper designs (SYNTHESIS.md).

A thin layer over :func:`rollplane.synthesis.synthesize`; see docs/synthesis.md.
"""
from __future__ import annotations

from . import CommandError, add_vehicle_option


def add_parser(subparsers):
    from ..synthesis import DEFAULT_OBJECTIVES, DEFAULT_VARIABLES, METHODS, OBJECTIVES

    parser = subparsers.add_parser(
        "synthesize", help="Pareto fronts of damper designs over ride, roll, camber, tire load",
        description="Evaluate damper (and vehicle) designs on a set of load cases, find the "
                    "non-dominated ones and write DIR/all.csv, DIR/pareto.csv, "
                    "DIR/summary.json, DIR/figures/ and DIR/report.html. Evaluation runs on "
                    "Dask: a local cluster (one worker process per core) unless --scheduler "
                    "names one. Every design is stored in DIR/store.sqlite; --resume continues "
                    "an interrupted run without evaluating anything twice.")
    add_vehicle_option(parser)
    parser.add_argument("--vars", default=DEFAULT_VARIABLES, metavar="SPEC",
                        help="design variables: name=lower:upper[:levels] (searched) or "
                             "name=value (fixed), comma-separated; zeta_c, rho (bilinear), "
                             "compression_low, compression_knee, compression_high_ratio, "
                             "rebound_low, rebound_knee, rebound_high_ratio (multi-stage), or a "
                             "vehicle-file path such as anti_roll_bar.stiffness; SI units; a "
                             "full vehicle also takes them per axle (front.zeta_c, rear.rho, "
                             "...; without an axle: both) and paths such as "
                             "axles.rear.corners.right.spring_rate "
                             f"(default: {DEFAULT_VARIABLES})")
    parser.add_argument("--objectives", default=",".join(DEFAULT_OBJECTIVES), metavar="LIST",
                        help=f"two or more of {', '.join(OBJECTIVES)} "
                             f"(default: {','.join(DEFAULT_OBJECTIVES)})")
    parser.add_argument("--method", choices=METHODS, default="grid",
                        help="regular grid or pymoo's NSGA-II (default: grid)")
    parser.add_argument("--n", type=int, default=2000, metavar="N",
                        help="designs: grid points (about) or NSGA-II evaluations (default 2000)")
    parser.add_argument("--seed", type=int, default=1, help="NSGA-II random seed (default 1)")
    parser.add_argument("--pop-size", type=int, default=40, metavar="P",
                        help="NSGA-II population size (default 40)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="Dask scheduler address (tcp://host:8786); default: a new local "
                             "cluster; 'inprocess' to evaluate in this process without Dask")
    parser.add_argument("--workers", type=int, default=None, metavar="W",
                        help="worker processes of the local cluster (default: one per core)")
    parser.add_argument("--numba-threads", type=int, default=None, metavar="T",
                        help="threads of the compiled kernel in each task (default 1 on Dask)")
    parser.add_argument("--chunk-size", type=int, default=None, metavar="C",
                        help="designs per Dask task (default: ~4 tasks per worker, at most 16)")
    parser.add_argument("--resume", action="store_true",
                        help="continue with the results store already in DIR")
    parser.add_argument("--cases", default=None, metavar="FILE",
                        help="load cases (TOML; see docs/synthesis.md); default: bump and "
                             "pothole at 3..15 m/s, 6 m/s^2 lateral step, ISO class C road "
                             "(full vehicle: and a -6 m/s^2 braking step, the ISO 7401 "
                             "step steer, the FMVSS 126 sine with dwell and the NHTSA "
                             "fishhook, run only when an objective needs them)")
    parser.add_argument("--constraints", default=None, metavar="SPEC",
                        help="e.g. min_liftoff_speed=6,max_travel=0.08,max_damper_force=4000 "
                             "[m/s, m, N]")
    parser.add_argument("--travel-limit", type=float, default=None, metavar="M",
                        help="strut travel available from the static position [m] "
                             "(needed by the travel objective)")
    parser.add_argument("--preset", choices=("exact", "paper"), default=None,
                        help="model preset (default: the case file's, else exact)")
    parser.add_argument("--no-figures", action="store_true",
                        help="write the tables and summary only (no figures, no report)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder")
    parser.set_defaults(handler=run)


def run(args):
    from ..synthesis import synthesize

    for name in ("n", "pop_size", "workers", "numba_threads", "chunk_size"):
        value = getattr(args, name)
        if value is not None and value < 1:
            raise CommandError(f"--{name.replace('_', '-')}: must be >= 1, got {value}")
    result = synthesize(args.out, vehicle=args.vehicle, variables=args.vars,
                        objectives=args.objectives, method=args.method, n=args.n,
                        seed=args.seed, scheduler=args.scheduler, resume=args.resume,
                        cases=args.cases, constraints=args.constraints, preset=args.preset,
                        travel_limit=args.travel_limit, pop_size=args.pop_size,
                        chunk_size=args.chunk_size, n_workers=args.workers,
                        numba_threads=args.numba_threads, progress=not args.quiet,
                        figures=not args.no_figures, model=args.model)
    summary = result.summary
    print(f"{summary['n_evaluated']} designs ({summary['n_new_evaluations']} evaluated now, "
          f"{summary['n_from_store']} from the store), {summary['n_pareto']} on the front, "
          f"{summary['n_failed']} failed, {summary['n_infeasible']} infeasible "
          f"-> {args.out}")
    knee = summary["knee"]
    if knee is not None:
        units = {n: m["unit"] for n, m in summary["objectives"].items()}
        variables = ", ".join(f"{k} = {v:.4g}" for k, v in knee["variables"].items())
        objectives = ", ".join(f"{k} {v:.4g}" + ("" if units[k] == "-" else f" {units[k]}")
                               for k, v in knee["objectives"].items())
        print(f"knee: {variables}: {objectives}")
    return 0
