"""Derive-time checks of the joint optima of designs of several variables
(``optimal_<key>`` of a ``variables(...)`` design), against references that share
nothing with the generated search or the emitted mean squares:

* ``lyapunov``: the returned ``mean_square`` against ``2 pi C P C^T`` of the derived
  state space at the returned variables, ``P`` solved in mpmath at 30 digits
  (:class:`derive.verify.Reference`); a variable at ``inf`` is taken on the search
  box's face, where the generated search evaluated it;
* ``stationarity``: at an interior optimum, the largest component of the gradient of
  ``ln J`` in ``ln x`` (central differences of the 30-digit index, step 1e-5); at an
  end, 1 if moving inward from it lowers the index (0 otherwise);
* ``hessian``: 1 if the Hessian of ``ln J`` in the interior variables (30-digit
  central differences, step 1e-3) is not positive definite;
* ``multistart``: how much the returned minimum exceeds, relatively, the best of an
  independent ``scipy.optimize.minimize`` (SLSQP in ``ln x`` from seeded random
  starts in the realistic box, within the same box as the search; SLSQP, not
  L-BFGS-B, whose Fortran core runs 16 times slower under a threaded OpenBLAS on a
  busy machine) on a float Lyapunov solve of the state space
  (``scipy.linalg.solve_continuous_lyapunov``), each search's end point below the
  optimum valued again by the 30-digit index (a float solve of a nearly undamped car
  can be far too small: SciPy 1.17 gives 610 where the index is infinite, at the face
  c -> 0, b -> 0 of the Smith & Wang strut's box); 0 where the generated optimum is as
  good or better.
"""
from __future__ import annotations

import random
import warnings

import mpmath as mp
import numpy as np
import sympy as sp

from . import optimize
from .indices import Derivation
from .verify import Reference, _record, _rel, random_points

#: Random cars (beside the nominal one) at which each joint optimum is checked.
JOINT_POINTS = 2

#: Starts of the independent multistart search.
MULTISTART_STARTS = 8

#: The search box of the generated functions (``_JOINT_REACH``): the reference
#: searches the same box.
REACH = 1e8


class _FloatIndex:
    """Mean squares from a float Lyapunov solve of the derived state space (SciPy)."""

    def __init__(self, der: Derivation):
        ss = der.state_space
        symbols = [p.symbol for p in der.model.parameters]
        self._A = sp.lambdify(symbols, ss.A, "numpy")
        self._B = sp.lambdify(symbols, ss.B, "numpy")
        self._C = {k: sp.lambdify(symbols, ss.C[k], "numpy") for k in der.model.responses}
        self.names = [p.name for p in der.model.parameters]

    def __call__(self, name: str, values: dict) -> float:
        from scipy.linalg import solve_continuous_lyapunov

        p = [values[n] for n in self.names]
        A, B = np.array(self._A(*p), dtype=float), np.array(self._B(*p), dtype=float)
        C = np.array(self._C[name](*p), dtype=float)
        # far out in the box the Gramian is ill-conditioned (SciPy warns and perturbs):
        # the search then only sees a worse value there, never a better one it keeps
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")
            P = solve_continuous_lyapunov(A, -B @ B.T)
        value = float(2 * np.pi * (C @ P @ C.T)[0, 0])
        return value if np.isfinite(value) and value > 0 else float("inf")


def _values(joint: optimize.Joint, point: dict, x) -> dict:
    values = dict(point)
    for v, xv in zip(joint.variables, x):
        for s in v.parameters:
            values[str(s)] = xv
    for s, value in joint.fixed.items():
        values[str(s)] = value
    return values


def check(module, der: Derivation, ref: Reference, errors: dict, seed: int = 47) -> None:
    """Record the four checks of every joint optimum at the nominal car and
    :data:`JOINT_POINTS` random ones."""
    joints = optimize.joint_designs(der)
    if not joints:
        return
    model = der.model
    floats = _FloatIndex(der)
    points = [{p.name: p.nominal for p in model.parameters}] + [p for _, p in random_points(model, JOINT_POINTS, seed=seed)]
    _check_joints(module, der, joints, points, ref.mean_square, floats, (), {}, MULTISTART_STARTS, errors, seed)


#: A vehicle's joint optima are checked at the nominal car and this many random cars,
#: each at one speed (m/s) of :data:`VEHICLE_SPEEDS`, on the first tracks model.
VEHICLE_POINTS = 1
VEHICLE_SPEEDS = (20.0, 11.0)

#: Starts of the multistart search of a vehicle's optimum.
VEHICLE_STARTS = 4


def check_vehicle(module, der: Derivation, tracks: str, sources: list, errors: dict, seed: int = 47) -> None:
    """The four checks of a vehicle's joint optima (the mean square at a speed, the
    wheelbase delay): the exact index from
    :func:`derive.numeric_mean_square.reference_mean_square` at 30 digits on the
    ``sources`` of ``tracks``; the multistart on the module's ``mean_square`` in floats
    (an independent search: the search, not the evaluator, is what it checks)."""
    from . import numeric_mean_square as nms

    joints = optimize.joint_designs(der)
    if not joints:
        return
    model = der.model
    points = [{p.name: p.nominal for p in model.parameters}] + [p for _, p in random_points(model, VEHICLE_POINTS, seed=seed)]
    cache: dict = {}
    for point, speed in zip(points, VEHICLE_SPEEDS):

        def exact(index, values, speed=speed):
            return nms.reference_mean_square(der, sources, index, values, speed, cache=cache)

        def floats(index, values, speed=speed):
            try:
                got = module.mean_square(*[values[p.name] for p in model.parameters], speed, tracks=tracks,
                                         responses=(index,))[index]
            except ValueError:  # far out in the box: a mode undamped in floats
                return float("inf")
            value = float(got)
            return value if np.isfinite(value) and value > 0 else float("inf")
        _check_joints(module, der, joints, [point], exact, floats, (speed,), {"tracks": tracks}, VEHICLE_STARTS,
                      errors, seed)


def _check_joints(module, der, joints, points, exact, floats, extra, keywords, starts, errors, seed) -> None:
    """The four checks at each car of ``points``: ``exact(index, values)`` the 30-digit
    index, ``floats`` the float one of the multistart; ``extra`` and ``keywords`` the
    optimum's arguments after the car's (a vehicle's speed and tracks)."""
    from scipy.optimize import minimize

    model = der.model
    rng = random.Random(seed)
    for key, joint in joints.items():
        function = getattr(module, f"optimal_{key}")
        lows = np.array([v.low for v in joint.variables])
        highs = np.array([v.high for v in joint.variables])
        box = list(zip(np.log(lows / REACH), np.log(highs * REACH)))
        for point in points:
            found = function(*[point[p.name] for p in joint.arguments], *extra, **keywords)
            for index, result in found.items():
                label = f"{model.name}.optimal_{key}.{index}"
                x = [float(result[v.name]) for v in joint.variables]
                # where the search evaluated each variable: an end at inf on the box's face
                at = [highs[k] * REACH if np.isinf(xv) else xv for k, xv in enumerate(x)]
                got = float(result["mean_square"])
                _record(errors, label, "lyapunov", _rel(got, exact(index, _values(joint, point, at))))
                _stationarity(exact, joint, point, index, x, at, highs, errors, label)

                def objective(u, index=index):
                    return floats(index, _values(joint, point, np.exp(u)))
                best = np.inf
                for _ in range(starts):
                    u0 = [rng.uniform(np.log(lo), np.log(hi)) for lo, hi in zip(lows, highs)]
                    with warnings.catch_warnings():
                        warnings.simplefilter("ignore")
                        r = minimize(objective, u0, method="SLSQP", bounds=box, options={"ftol": 1e-14, "maxiter": 400})
                    # a float value below the optimum's is valued again in 30 digits
                    value = float(r.fun) if r.fun >= got else _exact_or_inf(exact, index, _values(joint, point, np.exp(r.x)))
                    best = min(best, value)
                _record(errors, label, "multistart", max(0.0, (got - best) / best))


def _exact_or_inf(exact, index, values) -> float:
    """The 30-digit index at a multistart's end point, ``inf`` where it has none (a
    mode undamped there: the Lyapunov system is singular)."""
    try:
        value = float(exact(index, values))
    except (ArithmeticError, ValueError):
        return float("inf")
    return value if np.isfinite(value) and value > 0 else float("inf")


def _stationarity(exact, joint, point, index, x, at, highs, errors, label) -> None:
    """The gradient and Hessian of ``ln J`` in ``ln x`` at the interior variables of
    an optimum, and the inward slope at its ends, all from the 30-digit index
    ``exact(index, values)``."""
    def J(values_x):
        return exact(index, _values(joint, point, values_x))

    interior = [k for k, xv in enumerate(x) if 0 < xv < np.inf]
    with mp.workdps(30):
        centre = J(at)
        for k, xv in enumerate(x):
            if k in interior:
                continue
            inward = list(at)
            inward[k] = highs[k] * 1e-6 if xv == 0 else at[k] / 100.0
            _record(errors, label, "stationarity", 0.0 if J(inward) >= centre else 1.0)
        if not interior:
            return

        def lnJ(shift):
            moved = list(at)
            for k, s in shift.items():
                moved[k] = float(mp.mpf(at[k]) * mp.exp(s))
            return mp.log(J(moved))
        h = mp.mpf("1e-5")
        gradient = [(lnJ({k: h}) - lnJ({k: -h})) / (2 * h) for k in interior]
        _record(errors, label, "stationarity", float(max(abs(g) for g in gradient)))
        h = mp.mpf("1e-3")
        f0 = lnJ({})
        n = len(interior)
        H = mp.zeros(n, n)
        for i, k in enumerate(interior):
            H[i, i] = (lnJ({k: h}) - 2 * f0 + lnJ({k: -h})) / h**2
        for i, k in enumerate(interior):
            for j in range(i + 1, n):
                m = interior[j]
                H[i, j] = H[j, i] = (lnJ({k: h, m: h}) - lnJ({k: h, m: -h}) - lnJ({k: -h, m: h})
                                     + lnJ({k: -h, m: -h})) / (4 * h**2)
        eigenvalues = mp.eigsy(H)[0]
        _record(errors, label, "hessian", 0.0 if min(eigenvalues) > 0 else 1.0)
