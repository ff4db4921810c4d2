"""Throughput and accuracy of ``generated.quarter_car.mean_square`` against the
alternatives, measured in one run on this machine (``make bench``).

Alternatives, all computing the same six (or, for the printed forms, three) mean
squares at the same random realistic cars:

* one ``scipy.linalg.solve_continuous_lyapunov`` per point (state space built per
  point, all six outputs read from one Gramian);
* ``scipy.integrate.quad`` of ``|H(jw)|^2`` per point and response;
* python-control's ``system_norm(sys, p=2)`` per point and response;
* ``sympy.lambdify(..., cse=True)`` of the Appendix 1 expressions as printed
  (acceleration, suspension, tire), vectorised like the generated code.

Every method is timed by :func:`best_time`: the shortest of at least three passes
and of as many as fit in one second.  Accuracy is the worst relative error against
a 30-digit mpmath Lyapunov solve on a subset of the points.  Ratios are throughput of the generated evaluator over each
alternative's.  Nothing here is asserted; the numbers are printed.
"""
from __future__ import annotations

import argparse
import math
import time
import warnings

import mpmath as mp
import numpy as np
import scipy.integrate
import scipy.linalg
import sympy as sp

from derive import verify
from derive.evaluation import S0
from models.printed import quarter_car as printed

CAR = [p.symbol for p in printed.MODEL.parameters]
from generated import quarter_car as qc

#: The six responses of DESIGN.md (the ISO-weighted one has its own kernel and its
#: own row in benchmarks/models.py).
RESPONSES = ("acceleration", "suspension", "tire", "sprung_velocity", "unsprung_velocity", "unsprung_acceleration")


def random_cars(n: int, seed: int = 0) -> list[np.ndarray]:
    """Columns ms, mu, ks, ku, coff, con, alpha from the section 3.3 box."""
    rng = np.random.default_rng(seed)
    ms = rng.uniform(200, 600, n)
    ks = ms * rng.uniform(5, 12, n) ** 2
    mu = ms * rng.uniform(0.1, 0.25, n)
    ku = ks * rng.uniform(5, 20, n)
    c = 2 * np.sqrt(ks * ms)
    z = np.sort(10 ** rng.uniform(-2, math.log10(2.2), (2, n)), axis=0)
    return [ms, mu, ks, ku, z[0] * c, z[1] * c, rng.uniform(0, 1, n)]


def state_space(ms, mu, ks, ku, coff, con, alpha):
    """Numeric (3.6) and the six output rows, built per point as a user would."""
    dc = con - coff
    A = np.array(
        [
            [0.0, 1.0, 0.0, -1.0],
            [-ks / ms, -(coff + alpha * dc) / ms, 0.0, coff / ms],
            [0.0, 0.0, 0.0, 1.0],
            [ks / mu, coff / mu, -ku / mu, -((1 - alpha) * dc + coff) / mu],
        ]
    )
    B = np.array([[0.0], [0.0], [-1.0], [0.0]])
    C = np.array([A[1], [1.0, 0, 0, 0], [0, 0, 1.0, 0], [0, 1.0, 0, 0], [0, 0, 0, 1.0], A[3]])
    return A, B, C


def lyapunov_point(*car):
    A, B, C = state_space(*car)
    P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return 2 * np.pi * np.einsum("ij,jk,ik->i", C, P, C)


def quad_point(*car):
    A, B, C = state_space(*car)
    lam = np.linalg.eigvals(A)
    marks = sorted({abs(x.imag) for x in lam if abs(x.imag) > 0} | {abs(x) for x in lam})
    edges = [0.0] + [m * f for m in marks for f in (0.5, 1.0, 2.0)]
    edges = sorted(set(edges))
    out = []
    eye = np.eye(4)
    for row in C:
        def f(w):
            return abs(row @ np.linalg.solve(1j * w * eye - A, B[:, 0])) ** 2
        total = sum(scipy.integrate.quad(f, a, b, limit=200)[0] for a, b in zip(edges, edges[1:]))
        total += scipy.integrate.quad(f, edges[-1], np.inf, limit=200)[0]
        out.append(2 * total)
    return np.array(out)


def control_point(*car):
    import control

    A, B, C = state_space(*car)
    out = []
    for row in C:
        sys = control.ss(A, B, row[None, :], np.zeros((1, 1)))
        out.append(2 * np.pi * control.system_norm(sys, p=2) ** 2)
    return np.array(out)


def mpmath_reference(car) -> dict[str, mp.mpf]:
    """30-digit Lyapunov reference (derive.verify's solver) of the six mean squares."""
    A, B, C = state_space(*car)
    with mp.workdps(40):
        Am, Bm = mp.matrix(A.tolist()), mp.matrix(B.tolist())
        P = verify.lyapunov(Am, Bm)
        n = Am.rows
        return {name: 2 * mp.pi * sum(row[i] * P[i, j] * row[j] for i in range(n) for j in range(n))
                for name, row in zip(RESPONSES, C)}


def best_time(fn, repeat: int = 3, budget: float = 1.0, most: int = 50) -> float:
    """Shortest of at least ``repeat`` passes of ``fn``, continuing until ``budget``
    seconds have been spent (at most ``most`` passes).

    The same rule for every method: on a shared machine a busy moment lasts long
    enough to spoil all of a few 50 ms passes, so a fast method gets as many
    passes as fit in the budget, like a slow one gets a few long ones."""
    best, spent, passes = math.inf, 0.0, 0
    while passes < repeat or (spent < budget and passes < most):
        t0 = time.perf_counter()
        fn()
        elapsed = time.perf_counter() - t0
        best, spent, passes = min(best, elapsed), spent + elapsed, passes + 1
    return best


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10**6, help="points for the vectorised evaluators")
    parser.add_argument("--quick", action="store_true", help="fewer points per method, for a smoke run")
    args = parser.parse_args(argv)
    n = args.points if not args.quick else 20000
    per_point = {"lyapunov": 3000, "quad": 20, "control": 300} if not args.quick else {"lyapunov": 200, "quad": 5, "control": 20}

    cars = random_cars(n)
    print(f"make bench: {n} random realistic cars (section 3.3 box), all six mean squares")

    t_gen = best_time(lambda: qc.mean_square(*cars, responses=RESPONSES), 3)
    rates = {"generated.quarter_car.mean_square (6 responses)": n / t_gen}

    print("  lambdify(cse=True) of Appendix 1 as printed ...", flush=True)
    t0 = time.perf_counter()
    printed_exprs = [printed.appendix1()[(name, "dimensional")].subs(S0, 1) for name in ("acceleration", "suspension", "tire")]
    lambdified = sp.lambdify(CAR, printed_exprs, "numpy", cse=True)
    setup = time.perf_counter() - t0
    t_lam = best_time(lambda: lambdified(*cars), 3)
    rates["lambdify of Appendix 1 as printed (3 responses)"] = n / t_lam

    subsets = {name: [c[:m] for c in cars] for name, m in per_point.items()}
    point_fns = {"lyapunov": lyapunov_point, "quad": quad_point, "control": control_point}
    labels = {
        "lyapunov": "scipy solve_continuous_lyapunov per point (6 responses)",
        "quad": "scipy.integrate.quad per point (6 responses)",
        "control": "python-control system_norm per point (6 responses)",
    }
    values = {}
    for key, fn in point_fns.items():
        print(f"  {labels[key]} ...", flush=True)
        cols = subsets[key]
        points = [[c[i] for c in cols] for i in range(len(cols[0]))]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            # timed like the vectorised evaluators (best_time): a busy moment on a
            # shared machine must not flatter either side of a ratio
            elapsed = best_time(lambda: values.__setitem__(key, np.array([fn(*p) for p in points])), 3)
            rates[labels[key]] = len(points) / elapsed

    # accuracy on the first points, against 30-digit references
    m = 12
    ref = [mpmath_reference([c[i] for c in cars]) for i in range(m)]
    gen = qc.mean_square(*[c[:m] for c in cars], responses=RESPONSES)
    lam = lambdified(*[c[:m] for c in cars])

    def worst(get):
        return max(float(abs(mp.mpf(float(get(i, name))) - ref[i][name]) / ref[i][name])
                   for i in range(m) for name in RESPONSES if get(i, name) is not None)

    errors = {
        "generated.quarter_car.mean_square (6 responses)": worst(lambda i, nm: gen[nm][i]),
        "lambdify of Appendix 1 as printed (3 responses)": worst(
            lambda i, nm: lam[("acceleration", "suspension", "tire").index(nm)][i] if nm in ("acceleration", "suspension", "tire") else None),
        labels["lyapunov"]: worst(lambda i, nm: values["lyapunov"][i][RESPONSES.index(nm)]),
        labels["quad"]: worst(lambda i, nm: values["quad"][i][RESPONSES.index(nm)] if i < len(values["quad"]) else None),
        labels["control"]: worst(lambda i, nm: values["control"][i][RESPONSES.index(nm)]),
    }

    ours = rates["generated.quarter_car.mean_square (6 responses)"]
    print()
    print(f"{'method':58s} {'points/s':>12s} {'generated is':>14s} {'worst rel. error':>17s}")
    for label, rate in rates.items():
        ratio = ours / rate
        print(f"{label:58s} {rate:12.4g} {ratio:13.4g}x {errors[label]:17.2g}")
    print(f"\n(lambdify setup, once: {setup:.1f} s; errors against a 30-digit mpmath Lyapunov solve, {m} points)")


if __name__ == "__main__":
    main()
