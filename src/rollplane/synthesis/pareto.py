"""Pareto dominance, non-dominated ranks and the knee of a front (all objectives minimised).

Design ``a`` dominates ``b`` when it is no worse in every objective and better in at least one.
The front (rank 1) is the set of designs no other design dominates; rank ``k + 1`` is the front
of what remains after removing ranks 1..k. Designs with identical objectives do not dominate each
other, so duplicates share a rank.

The knee (SYNTHESIS.md 5) is the front design closest (Euclidean) to the utopia point after each
objective is normalised to [0, 1] over the front: ``(f - min) / (max - min)`` (an objective that
is constant over the front contributes 0). Ties go to the first design in order.
"""
from __future__ import annotations

import numpy as np


def _as_matrix(objectives):
    f = np.asarray(objectives, dtype=float)
    if f.ndim != 2:
        raise ValueError(f"objectives must be a 2-D array (designs x objectives), got {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError("objectives must be finite (filter failed designs out first)")
    return f


def dominates(a, b):
    """True if objective vector ``a`` dominates ``b`` (minimisation)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return bool(np.all(a <= b) and np.any(a < b))


def pareto_mask(objectives, block=512):
    """Boolean mask of the non-dominated rows of ``objectives`` (exact, O(n^2 m) in blocks).

    Parameters
    ----------
    objectives : array_like (n_designs, n_objectives)
        Finite values, all minimised.
    block : int
        Rows compared at once (memory ``block * n * m``).
    """
    f = _as_matrix(objectives)
    n = f.shape[0]
    mask = np.ones(n, dtype=bool)
    for start in range(0, n, block):
        chunk = f[start:start + block]                      # (b, m): is row i dominated?
        no_worse = np.all(f[None, :, :] <= chunk[:, None, :], axis=2)   # (b, n): j <= i
        better = np.any(f[None, :, :] < chunk[:, None, :], axis=2)      # (b, n): j < i somewhere
        mask[start:start + block] = ~np.any(no_worse & better, axis=1)
    return mask


def pareto_ranks(objectives):
    """Non-dominated rank of every row (1 = the front), by peeling fronts."""
    f = _as_matrix(objectives)
    ranks = np.zeros(f.shape[0], dtype=int)
    remaining = np.arange(f.shape[0])
    rank = 1
    while remaining.size:
        front = pareto_mask(f[remaining])
        ranks[remaining[front]] = rank
        remaining = remaining[~front]
        rank += 1
    return ranks


def normalise(objectives):
    """Each column scaled to [0, 1] over the rows (a constant column becomes 0)."""
    f = _as_matrix(objectives)
    low = f.min(axis=0)
    span = f.max(axis=0) - low
    return np.where(span > 0, (f - low) / np.where(span > 0, span, 1.0), 0.0)


def knee_index(front_objectives):
    """Index (into the rows given) of the knee of a front (module docstring)."""
    f = _as_matrix(front_objectives)
    if f.shape[0] == 0:
        raise ValueError("the front is empty: no feasible design")
    distance = np.sqrt(np.sum(normalise(f) ** 2, axis=1))
    return int(np.argmin(distance))
