"""The limit of a Routh kernel's amplification guard, calibrated on the model's
realistic box.

A Routh kernel's rounding errors compound down the first column of the array
(:data:`derive.evaluation.ROUTH_FLOOR`); how far depends on the model, and is not a
property of the recursion alone: a degree-14 weighted seat model reaches amplifications
a degree-12 quarter car never does.  So the limit is measured: the largest
amplification over :data:`SAMPLE` points of the model's realistic box (drawn as
:func:`derive.verify.random_points` draws them), times :data:`MARGIN`, rounded up to a
power of two.  The largest amplifications sit in a thin tail, at the box's nearly
undamped corners (dampings log-uniform down to 1/1000 of their range): other samples
move the limit by up to a factor 4 for the shipped models, and a realistic point
beyond it is rare (none among tests/test_cancellation.py's 200,000) and evaluated
exactly anyway.  Everywhere else the fast kernel keeps only the points whose rounding
errors compound no more than they do somewhere inside the realistic box.
"""
from __future__ import annotations

import math

import numpy as np
import sympy as sp

from . import vocabulary as V
from .evaluation import needed_steps
from .verify import random_points

#: Points of the realistic box the largest amplification is taken over.
SAMPLE = 100_000
#: The limit is this many times the largest amplification measured (then a power of two).
MARGIN = 4
#: Seed of the sample (fixed: ``make derive`` reproduces the limits byte for byte).
SEED = 20261217

_cache: dict = {}
_samples: dict = {}


def product_limit(model: V.Model, denominator: list, steps: list, amplification: sp.Symbol) -> sp.Integer:
    """The power of two bounding :data:`MARGIN` times ``amplification`` over the
    realistic box.  ``denominator``: the model's denominator coefficients (ascending,
    in the parameters); ``steps``: ``(target, expression)`` from the coefficients
    ``d0 .. dn`` to ``amplification``."""
    key = (model.name, tuple(map(str, denominator)), tuple((str(t), str(e)) for t, e in steps), str(amplification))
    if key not in _cache:
        _cache[key] = _measure(model, denominator, steps, amplification)
    return _cache[key]


def _sample(model: V.Model) -> list:
    """The realistic points, one array per parameter (drawn once per model)."""
    key = (model.name, tuple((p.name, p.low, p.high, p.domain) for p in model.parameters))
    if key not in _samples:
        points = [p for _, p in random_points(model, SAMPLE, seed=SEED)]
        _samples[key] = [np.array([point[p.name] for point in points]) for p in model.parameters]
    return _samples[key]


def _measure(model: V.Model, denominator: list, steps: list, amplification: sp.Symbol) -> sp.Integer:
    params = [p.symbol for p in model.parameters]
    columns = _sample(model)
    values = {}
    for k, coefficient in enumerate(denominator):
        f = sp.lambdify(params, coefficient, "numpy")
        values[f"d{k}"] = np.broadcast_to(np.asarray(f(*columns), dtype=float), columns[0].shape)
    for target, expr in needed_steps(steps, {str(amplification)}):
        names = sorted({str(x) for x in expr.free_symbols})
        plain = expr.xreplace({x: sp.Symbol(str(x)) for x in expr.free_symbols})
        f = sp.lambdify([sp.Symbol(n) for n in names], plain, "numpy")
        values[str(target)] = f(*[values[n] for n in names])
    measured = np.asarray(values[str(amplification)], dtype=float)
    # (a point whose column reaches zero exactly is not Hurwitz: the twin decides it)
    measured = measured[np.isfinite(measured)]
    if measured.size == 0:
        raise RuntimeError(f"{model.name}: the Routh amplification {amplification} is not finite at any "
                           "point of the realistic box: is any realistic car Hurwitz?")
    return sp.Integer(2) ** math.ceil(math.log2(MARGIN * float(measured.max())))

