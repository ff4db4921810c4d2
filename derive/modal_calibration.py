"""The limits of the numeric mean-square evaluator's modal guard, calibrated on the
model's realistic box.

The modal form of ``templates/_delayed_mean_square.py.j2`` estimates each mean
square's rounding error as ``eps * kappa(V) * amplification`` (the eigenvector
basis's condition number times the pole-pair terms' cancellation).  The estimate is a
bound built from worst cases, so how far it overstates the actual error depends on
the model; a fixed limit on it sends realistic cars to the slow state-space
fallback for nothing (the full car's roll on identical tracks: 5 % of its cars at
the uncalibrated ``2^-36``).  So the limit is measured, per filter (the unweighted
responses, each weighting), as :mod:`derive.calibration` measures the Routh
kernels' limits:

1. the generated module's modal form (fallback off) at :data:`SAMPLE` points of the
   realistic box (drawn as :func:`derive.verify.random_points` draws them; speeds
   uniform in :data:`SPEEDS`, every tracks model) gives each response's estimate;
2. at the :data:`TOP` (point, response) pairs of the largest estimates per filter
   (the tail, where the limit sits) the response is evaluated again at 30 digits
   (:func:`derive.numeric_mean_square.reference_mean_square`) and the actual
   relative error is divided by the estimate: ``R`` the largest such ratio where the
   estimate exceeds :data:`PROPORTIONAL` (all of them if none does);
3. the limit is the smaller of :data:`MARGIN` times the largest estimate measured
   (no extrapolation beyond four times what was checked) and ``TARGET / R`` (the
   estimate at which a point's error would reach :data:`TARGET` if errors grow in
   proportion to the estimate), rounded down to a power of two.

For the full car (log-uniform dampings down to a thousandth of their range, the
box's nearly undamped corners included) the estimate overstates the error some
thousands of times in the tail (errors of 1e-12 to 1e-11 at estimates of 1e-8 to
1e-7); at cars within -30 %/+40 % of Table 4.1 errors stay near 1e-14 where the
estimate reaches 5e-11, above the uncalibrated limit.

The limits and their measurements are written into the generated module's
docstring of ``_GUARD`` and the manifest (``derive/state_space_artifacts.py``).
"""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np

from . import numeric_mean_square as nms
from .indices import Derivation

#: Points of the realistic box per tracks model.
SAMPLE = 1024
#: (Point, response) pairs of the largest estimates per filter whose mean squares are
#: computed at 30 digits (each tracks model and response offers its own largest).
TOP = 12
#: The limit is at most this many times the largest estimate measured.
MARGIN = 4
#: The largest relative error accepted from the modal form at the limit.
TARGET = 2.0 ** -40
#: The ratio of error to estimate is taken where the estimate exceeds this (the
#: uncalibrated limit, ``derive.state_space_artifacts.GUARD``): below it the error is
#: the floor of a few rounding errors, not in proportion to the estimate.
PROPORTIONAL = 2.0 ** -36
#: Speeds of the sample, m/s (a vehicle's).
SPEEDS = (5.0, 40.0)
#: Seed of the sample (fixed: ``make derive`` reproduces the limits byte for byte).
SEED = 20261222

VERBOSE = False


def _hurwitz(module, part) -> np.ndarray:
    A = module._matrices(part)[0]
    lam = np.linalg.eigvals(A)
    return np.max(lam.real, axis=-1) < -1e-6 * np.max(np.abs(lam), axis=-1)


def calibrate(der: Derivation, module, options: dict, vehicle: bool) -> dict:
    """``filter name (None: unweighted) -> {"guard", "ratio", "largest", "points",
    "measured", "worst_error"}`` for the module rendered from ``der`` (its fallback unused)."""
    from .verify import random_points

    model = der.model
    points = [p for _, p in random_points(model, SAMPLE, seed=SEED)]
    columns = {p.name: np.array([point[p.name] for point in points]) for p in model.parameters}
    keep = _hurwitz(module, columns)
    columns = {k: v[keep] for k, v in columns.items()}
    size = int(np.count_nonzero(keep))
    speeds = np.random.default_rng(SEED).uniform(*SPEEDS, size) if vehicle else None
    groups: dict = {}
    for name in module.RESPONSES:
        groups.setdefault(module._RESPONSE_FILTER.get(name), []).append(name)
    candidates = {g: [] for g in groups}  # (estimate, value, tracks, car, response)
    for tracks in options:
        values, estimates = {n: np.empty(size) for n in module.RESPONSES}, {n: np.zeros(size) for n in module.RESPONSES}
        block = module._MODAL_BLOCK
        with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
            for start in range(0, size, block):
                part = {k: v[start:start + block] for k, v in columns.items()}
                found: dict = {}
                got = module._mean_square_block(part, module.RESPONSES, start, None if speeds is None else
                                                speeds[start:start + block], tracks, guard=math.inf, estimates=found)
                for n in module.RESPONSES:
                    values[n][start:start + block] = got[n]
                    estimates[n][start:start + block] = found.get(n, 0.0)
        for g, names in groups.items():
            for n in names:
                usable = np.flatnonzero((estimates[n] > 0) & np.isfinite(values[n]))
                for k in usable[np.argsort(estimates[n][usable])[::-1][:TOP]]:
                    candidates[g].append((float(estimates[n][k]), float(values[n][k]), tracks, int(k), n))
    out = {}
    cache: dict = {}
    for g, found in candidates.items():
        found.sort(key=lambda c: -c[0])
        measured = []
        for estimate, value, tracks, k, name in found[:TOP]:
            point = {p: float(v[k]) for p, v in columns.items()}
            speed = None if speeds is None else float(speeds[k])
            exact = nms.reference_mean_square(der, options[tracks], name, point, speed, cache=cache)
            if mp.isinf(exact) or exact <= 0:
                continue
            error = float(abs(mp.mpf(value) - exact) / exact)
            if VERBOSE:
                print(f"calibration {g} {name} estimate {estimate:.2e} error {error:.2e}")
            measured.append((estimate, error))
        tail = [(e, x) for e, x in measured if e > PROPORTIONAL] or measured
        ratio = max((x / e for e, x in tail), default=0.0)
        worst = max((x for _, x in measured), default=0.0)
        largest = max((e for e, _ in measured), default=0.0)
        limit = min(MARGIN * largest, TARGET / ratio if ratio > 0 else math.inf)
        out[g] = {"guard": 2.0 ** math.floor(math.log2(limit)) if limit > 0 else 0.0, "ratio": ratio,
                  "largest": largest, "points": size * len(options), "measured": len(measured),
                  "worst_error": worst}
    return out
