"""Search methods over a design space (SYNTHESIS.md 3): a regular grid, and NSGA-II (pymoo).

* ``grid``: every point of a regular grid, evaluated in one vectorised pass; the front is then
  found exactly (:func:`rollplane.synthesis.pareto.pareto_mask`). A variable given with
  ``levels`` has that many points; the others share the budget ``n`` equally
  (``floor((n / prod(levels given)) ** (1 / d))`` each, at least 2).
* ``nsga2``: pymoo's NSGA-II (Deb et al. 2002) with its default operators (SBX crossover,
  polynomial mutation, binary tournament, rank-and-crowding survival), a population of
  ``pop_size`` and about ``n`` evaluations (whole generations: ``n_eval`` termination).
  Seeded (``numpy.random.default_rng(seed)`` inside pymoo), it proposes the same designs for the
  same seed and the same objective values, so a rerun or a resumed run repeats the same
  sequence and takes every design it has already evaluated from the store. Constraints go to
  pymoo as inequality constraints ``g <= 0``; a failed design gets ``g = 1`` and the worst
  objectives of its generation (+1), so selection moves away from it without NaN.
"""
from __future__ import annotations

import itertools
import math

import numpy as np

METHODS = ("grid", "nsga2")
DEFAULT_POP_SIZE = 40


def grid_levels(space, n):
    """Points per searched variable of a grid of about ``n`` designs."""
    given = [v.levels for v in space.variables if v.levels is not None]
    free = [v for v in space.variables if v.levels is None]
    fixed_count = math.prod(given) if given else 1
    per = 2
    if free:
        per = max(2, int(math.floor((max(n, 1) / fixed_count) ** (1.0 / len(free)) + 1e-9)))
    return [v.levels if v.levels is not None else per for v in space.variables]


def grid_designs(space, n):
    """The designs of a regular grid over the space's bounds, in a fixed order.

    Parameters
    ----------
    space : DesignSpace
    n : int
        Budget: about this many designs (see :func:`grid_levels`).

    Returns
    -------
    list of dict
        ``{variable: value}``, the last variable varying fastest.
    """
    axes = [np.linspace(v.lower, v.upper, count).tolist()
            for v, count in zip(space.variables, grid_levels(space, n))]
    return [dict(zip(space.names, point)) for point in itertools.product(*axes)]


def nsga2_search(space, evaluate_batch, n_objectives, n, seed, pop_size=DEFAULT_POP_SIZE,
                 n_constraints=0):
    """Run pymoo's NSGA-II over the space.

    Parameters
    ----------
    space : DesignSpace
    evaluate_batch : callable
        ``evaluate_batch(designs) -> (F, G)``: objectives (n, m) and constraint values (n, k)
        (``k = n_constraints``; None if 0) of a list of designs.
    n_objectives : int
    n : int
        Evaluation budget (about; whole generations).
    seed : int
        Random seed.
    pop_size : int
        Population size.
    n_constraints : int
        Number of inequality constraints.

    Returns
    -------
    list of dict
        Every design pymoo asked for, in order (repeats included).
    """
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem
    from pymoo.optimize import minimize

    lower, upper = space.bounds
    names = space.names
    asked = []

    class SynthesisProblem(Problem):
        def __init__(self):
            super().__init__(n_var=len(names), n_obj=n_objectives, n_ieq_constr=n_constraints,
                             xl=lower, xu=upper)

        def _evaluate(self, x, out, *args, **kwargs):
            designs = [dict(zip(names, (float(v) for v in row))) for row in np.atleast_2d(x)]
            asked.extend(designs)
            f, g = evaluate_batch(designs)
            out["F"] = f
            if n_constraints:
                out["G"] = g

    if not (isinstance(pop_size, int) and pop_size >= 4):
        raise ValueError(f"pop_size must be an integer >= 4, got {pop_size!r}")
    if not (isinstance(n, int) and n >= pop_size):
        raise ValueError(f"n (evaluations) must be an integer >= pop_size ({pop_size}), got {n!r}")
    minimize(SynthesisProblem(), NSGA2(pop_size=pop_size), ("n_eval", n), seed=int(seed),
             verbose=False)
    return asked
