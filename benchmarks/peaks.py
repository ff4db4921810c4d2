"""Speed and accuracy of ``generated.peaks`` against the alternatives, measured in one
run on this machine (``python -m benchmarks.peaks``).

All methods compute the peak transmissibility ``max_w |H_y(jw)|`` from road velocity
to the sprung acceleration, the suspension deflection and the tire deflection, at
the same random realistic cars (section 3.3 box, as ``benchmarks/quarter_car.py``):

* ``generated.peaks.peak_gains(..., responses=...)``, the fastest documented way to
  get the three peaks (one call: transfer coefficients, checks and spectra shared),
  and ``peak_gain`` once per response;
* python-control's ``system_norm(sys, p='inf')`` per car and response (no Slycot
  here: SciPy's Hamiltonian bisection), at its default ``tol = 1e-6`` and at
  ``tol = 1e-10``;
* a dense sweep: ``|H(jw)|`` at 4000 log-spaced frequencies from 0.1 to 1000 rad/s
  per car, vectorised over cars, maximum of the samples (no refinement, as one
  would plot it).

Accuracy is the worst relative error against an mpmath dense sweep with
golden-section refinement at 25 digits (:func:`derive.peak_artifacts.sweep_peak`), on the
first cars.  Every method is timed by :func:`benchmarks.quarter_car.best_time`.
Ratios are throughput of the generated evaluator over each alternative's.  Nothing
is asserted; the numbers are printed.
"""
from __future__ import annotations

import argparse
import math
import warnings

import numpy as np

from benchmarks.quarter_car import best_time, random_cars, state_space
import mpmath as mp
import sympy as sp

from derive import indices
from derive.peak_artifacts import sweep_peak
from models.printed import quarter_car as printed
from generated import peaks as gp
from generated import quarter_car as qc

RESPONSES = ("acceleration", "suspension", "tire")

#: Rows of ``benchmarks.quarter_car.state_space``'s output matrix, per response.
ROWS = {"acceleration": 0, "suspension": 1, "tire": 2}


def control_point(car, tol):
    import control

    A, B, C = state_space(*car)
    out = []
    for name in RESPONSES:
        sys = control.ss(A, B, C[ROWS[name]][None, :], np.zeros((1, 1)))
        out.append(control.system_norm(sys, p="inf", tol=tol, print_warning=False))
    return out


SWEEP = np.geomspace(0.1, 1000.0, 4000)


def sweep(cars):
    """Max of |H| over :data:`SWEEP`, vectorised over cars (from the transfer
    coefficients of ``generated.quarter_car``)."""
    c = qc.transfer_coefficients(*cars)
    s = 1j * SWEEP[None, :]

    def poly(coefficients):
        total = np.zeros((len(cars[0]), SWEEP.size), dtype=complex)
        for ck in reversed(coefficients):
            total = total * s + ck[:, None]
        return total

    den = np.abs(poly(c["denominator"]))
    return [np.max(np.abs(poly(c[name])) / den, axis=1) for name in RESPONSES]


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10**5, help="cars for the vectorised evaluators")
    parser.add_argument("--quick", action="store_true", help="fewer cars per method, for a smoke run")
    args = parser.parse_args(argv)
    n = args.points if not args.quick else 5000
    per_point = {"control-1e-6": 300, "control-1e-10": 300, "sweep": 5000} if not args.quick else \
        {"control-1e-6": 20, "control-1e-10": 20, "sweep": 500}
    cars = random_cars(n)
    print(f"make bench (peaks): {n} random realistic cars, peak of {', '.join(RESPONSES)}")

    def generated_all(cols):
        peaks = gp.peak_gains(*cols, responses=RESPONSES)
        return [peaks[name][0] for name in RESPONSES]

    def generated_each(cols):
        return [gp.peak_gain(name, *cols)[0] for name in RESPONSES]

    label_gen = "generated.peaks.peak_gains (3 responses)"
    label_each = "generated.peaks.peak_gain, once per response"
    t_gen = best_time(lambda: generated_all(cars), 3)
    rates = {label_gen: n / t_gen, label_each: n / best_time(lambda: generated_each(cars), 3)}
    labels = {
        "control-1e-6": "python-control system_norm(p='inf'), tol 1e-6",
        "control-1e-10": "python-control system_norm(p='inf'), tol 1e-10",
        "sweep": "dense sweep, 4000 frequencies, vectorised",
    }
    values = {}
    for key, m in per_point.items():
        print(f"  {labels[key]} ...", flush=True)
        cols = [c[:m] for c in cars]

        def run(key=key, cols=cols, m=m):
            if key == "sweep":
                values[key] = np.array(sweep(cols)).T
            else:
                tol = 1e-6 if key == "control-1e-6" else 1e-10
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    values[key] = np.array([control_point([c[i] for c in cols], tol) for i in range(m)])

        # timed like the generated evaluator (best_time), so that neither side of a
        # ratio is flattered by a quiet or a busy moment
        rates[labels[key]] = m / best_time(run)

    # accuracy on the first cars, against the mpmath sweep with refinement
    m = 12
    tf = indices.derive(printed.MODEL).transfer
    symbols = [p.symbol for p in printed.MODEL.parameters]
    num = {name: sp.lambdify(symbols, tf.numerators[name, "road"], "mpmath") for name in RESPONSES}
    den = sp.lambdify(symbols, tf.denominator, "mpmath")

    def coefficients(name, car):
        with mp.workdps(30):
            args = [mp.mpf(x) for x in car]
            return list(num[name](*args)), list(den(*args))

    exact = np.array([[float(sweep_peak(*coefficients(name, tuple(c[i] for c in cars)))[0])
                       for name in RESPONSES] for i in range(m)])
    generated = np.array(generated_all([c[:m] for c in cars])).T
    each = np.array(generated_each([c[:m] for c in cars])).T
    errors = {label_gen: float(np.max(np.abs(generated - exact) / exact)),
              label_each: float(np.max(np.abs(each - exact) / exact))}
    for key, label in labels.items():
        errors[label] = float(np.max(np.abs(values[key][:m] - exact) / exact))

    ours = rates[label_gen]
    print()
    print(f"{'method':52s} {'cars/s':>12s} {'generated is':>14s} {'worst rel. error':>17s}")
    for label, rate in rates.items():
        print(f"{label:52s} {rate:12.4g} {ours / rate:13.4g}x {errors[label]:17.2g}")
    print(f"\n(errors against an mpmath sweep with golden-section refinement at 25 digits, {m} cars x "
          f"{len(RESPONSES)} responses; {math.floor(n / 1000)}k cars timed for the generated evaluator, "
          f"whose reference row is peak_gains(..., responses={RESPONSES}), the fastest documented way to get the "
          "three peaks)")


if __name__ == "__main__":
    main()
