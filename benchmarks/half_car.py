"""``make bench``: the half car's ``mean_square`` with the wheelbase delay (8 states, one
road, ``tracks="identical"``) against what a user would otherwise run per car, in one
run:

* ``generated.half_car.mean_square`` (every response, the delay exact), vectorised;
* one ``scipy.linalg.solve_continuous_lyapunov`` per car on the model's own
  ``state_space`` (the undelayed Gramian alone: the floor of any state-space method;
  issue 24's bar is 100x this);
* the exact delayed alternative per car: ``scipy.linalg.solve_continuous_lyapunov``
  per wheel, ``scipy.linalg.solve_sylvester`` for the cross term ``X`` and
  ``scipy.linalg.expm`` of ``A tau``: ``P = P_f + P_r + e^(A tau) X + (e^(A tau) X)^T``
  (unweighted responses), the accuracy column's reference;
* the frequency-domain quadrature a user would write: ``scipy.integrate.quad`` of
  ``|H_f(jw) + H_r(jw) e^(-jw tau)|^2`` for one response (the seat acceleration).

Cars: Table 4.1 per side with every mass, inertia, stiffness and damping scaled by a
factor in [0.7, 1.4] (``con >= coff`` kept), speeds 8-35 m/s.  Nothing is asserted
(``tests/test_half_car_benchmark.py`` runs ``--quick`` and checks the accuracy).
"""
from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.integrate
import scipy.linalg

from benchmarks.quarter_car import best_time
from generated import half_car

UNWEIGHTED = [r for r in half_car.RESPONSES if r not in half_car.WEIGHTED]


def random_cars(n: int, seed: int = 11):
    """``n`` cars around Table 4.1 per side (see above) and their speeds, m/s."""
    rng = np.random.default_rng(seed)
    base = half_car.parameters()
    cols = {name: base[name] * rng.uniform(0.7, 1.4, n) if name[:2] in ("ms", "Iy", "mu", "ks", "ku", "co")
            else np.full(n, base[name]) for name in half_car.PARAMETERS}
    for axle in "fr":
        on, off = cols[f"con{axle}"], cols[f"coff{axle}"]
        cols[f"con{axle}"], cols[f"coff{axle}"] = np.maximum(on, off), np.minimum(on, off)
    return [cols[name] for name in half_car.PARAMETERS], rng.uniform(8.0, 35.0, n)


def lyapunov_per_car(point):
    """One undelayed Lyapunov solve (both road columns as independent inputs)."""
    A, B, C, D = half_car.state_space(*point)
    P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    return {r: 2 * np.pi * float(C[r][0] @ P @ C[r][0]) for r in UNWEIGHTED}


def delayed_per_car(point, speed):
    """The exact delayed mean squares of the unweighted responses, the SciPy way."""
    values = dict(zip(half_car.PARAMETERS, point))
    A, B, C, D = half_car.state_space(*point)
    tau = (values["lf"] + values["lr"]) / speed
    front, rear = B[:, 0], B[:, 1]
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(front, front) - np.outer(rear, rear))
    X = scipy.linalg.solve_sylvester(A, A.T, -np.outer(front, rear))  # the front leads by tau
    cross = scipy.linalg.expm(A * tau) @ X
    P = P + cross + cross.T
    return {r: 2 * np.pi * float(C[r][0] @ P @ C[r][0]) for r in UNWEIGHTED}


def quadrature_per_car(point, speed, name="seat_acceleration"):
    """``2 integral_0^inf |H_f + H_r e^(-jw tau)|^2 dw`` by ``scipy.integrate.quad``."""
    values = dict(zip(half_car.PARAMETERS, point))
    A, B, C, D = half_car.state_space(*point)
    tau = (values["lf"] + values["lr"]) / speed
    n, row = A.shape[0], C[name][0]

    def f(w):
        H = row @ np.linalg.solve(1j * w * np.eye(n) - A, B)
        return abs(H[0] + H[1] * np.exp(-1j * w * tau)) ** 2

    lam = np.linalg.eigvals(A)
    top = 40 * np.abs(lam).max()
    points = sorted({abs(x.imag) for x in lam})
    value = scipy.integrate.quad(f, 0.0, top, points=points, limit=4000, epsabs=0, epsrel=1e-11)[0]
    value += scipy.integrate.quad(f, top, np.inf, limit=2000, epsabs=0, epsrel=1e-10)[0]
    return 2 * value


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.half_car", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a smoke run: few cars, one repetition")
    args = parser.parse_args(argv)
    cars = 400 if args.quick else 20000
    per_car = 20 if args.quick else 200
    quad_cars = 1 if args.quick else 3
    cols, speeds = random_cars(cars)
    points = [[c[k] for c in cols] for k in range(per_car)]
    ours = best_time(lambda: half_car.mean_square(*cols, speeds), 1 if args.quick else 3) / cars
    result = half_car.mean_square(*cols, speeds)
    t0 = time.perf_counter()
    for p in points:
        lyapunov_per_car(p)
    lyapunov = (time.perf_counter() - t0) / per_car
    t0 = time.perf_counter()
    exact = [delayed_per_car(p, s) for p, s in zip(points, speeds)]
    delayed = (time.perf_counter() - t0) / per_car
    t0 = time.perf_counter()
    quad = [quadrature_per_car(points[k], speeds[k]) for k in range(quad_cars)]
    quad_time = (time.perf_counter() - t0) / quad_cars
    worst = max(abs(result[r][k] - e[r]) / e[r] for k, e in enumerate(exact) for r in UNWEIGHTED)
    worst_quad = max(abs(result["seat_acceleration"][k] - q) / q for k, q in enumerate(quad))
    print(f"Half car on one road with the wheelbase delay: {len(half_car.RESPONSES)} responses per car, "
          f"{cars} cars (speeds 8-35 m/s)")
    print(f"{'method':58s} {'s/car':>10s} {'ratio':>8s} {'rel err':>9s}")
    print(f"{'generated.half_car.mean_square (all responses)':58s} {ours:10.2e} {'1x':>8s} {0.0:9.1e}")
    print(f"{'SciPy Lyapunov per car (undelayed, one solve)':58s} {lyapunov:10.2e} {lyapunov / ours:7.1f}x")
    print(f"{'SciPy Lyapunov + Sylvester + expm per car (unweighted)':58s} {delayed:10.2e} {delayed / ours:7.1f}x "
          f"{worst:9.1e}")
    print(f"{'SciPy quad of |H_f + H_r e^(-jw tau)|^2 (one response)':58s} {quad_time:10.2e} "
          f"{quad_time / ours:7.0f}x {worst_quad:9.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
