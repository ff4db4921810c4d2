"""Numbers as ``results/*.json`` store them: rounded to stated significant digits (issue 12).

A rerun of ``make reproduce`` on another machine (another libm, BLAS, SIMD width)
changes computed values in their last bits.  Every writer of ``results/*.json``
(:mod:`studies.reproduction`, :mod:`studies.switching`, :mod:`studies.switching_maps`,
the ``fig-3.8`` caption of :mod:`studies.quarter_car`) therefore rounds each number to a
stated number of significant digits, far coarser than that noise, with
:func:`rounded`, and writes it with :func:`dumps`:

* :data:`EXACT_DIGITS` (9) for closed forms and what is computed from them
  deterministically (optima by root finding, ratios, coefficients).  They are accurate
  to about 1e-14 (a few ulps through a few dozen operations); 9 digits leave five
  decades above that noise.
* :data:`MINIMISER_DIGITS` (4) for a value found by a numerical minimiser (Nelder-Mead,
  a golden-section search): a smooth minimum fixes its position only to about
  ``sqrt(eps) = 1.5e-8`` relative, and one ulp on the car's parameters moves such a
  value by up to 6e-8 (measured on the reproduction table).
* :data:`SIMULATED_DIGITS` (6) for Monte Carlo estimates (mean squares, rms, fractions,
  rates).  Their statistical uncertainty is 1e-3 to 1e-1 relative, so the later digits
  say nothing about the car; six are kept so that the studies' comparisons of two
  estimates (is the hybrid below both hooks?) do not tie where the run's values do not
  (the maps hold two estimates 2e-5 apart; five digits made them equal).  Their
  platform noise, measured by moving the car one ulp, is 1e-12 relative without a
  damper lag, 7e-10 with one (1e-13 and 7e-11 absolute for a step residual).
* :data:`UNCERTAINTY_DIGITS` (2) for a standard error (the usual rule).
* Dimensionless values (relative differences, residuals, ratios) are also rounded to
  the absolute decimal place :data:`DIMENSIONLESS_DECIMALS` (10): an O(1) ratio carries
  an absolute error of a few 1e-16, and a residual of an identity (a printed formula
  against the derived one: 2e-16, the full car's 7e-12) is that noise itself; 1e-10 is
  the resolution of the reproduction table's own criteria (``engine <= 1e-10``).

Caveat: rounding moves the noise, it does not remove it.  A value within its noise of
a rounding boundary (the half-way point between two stated values) rounds either way,
so with relative noise ``n`` and ``d`` digits a value changes its stored form with a
probability of ``2 n 10^(d - 1)`` to ``2 n 10^d``: about 1e-5 for a closed form at 9
digits (``n = 1e-14``), 1e-4 to 1e-3 for a minimiser's value at 4, 1e-7 to 1e-6 for
a simulated one at 6 (1e-4 to 1e-3 with a damper lag).  A file of thousands of values
is the same on most reruns, not on all, and no finite rounding can do better.  The tests check that a few ulps on the
inputs leave the serialised records unchanged; the unrounded ``switching_maps.json``
of an earlier run, rounded, was identical to a rerun's (checked with estimates at 5
digits).  The simulations with a damper lag are the noisiest values stored (their
step matrices carry more round-off: 7e-10 relative in the mean squares, 2e-9 in their
errors).  The dampers without lag used to be worse: until the simulator fixed the signs
of its noise factors' eigenvectors (LAPACK's choice, which one ulp could flip), one ulp
on the car gave them another road in one direction, 3e-5 to 1e-4 relative in their mean
squares, up to 3e-3 in their errors and 20 % in a step residual; now 1e-12.

Decimal conversion is Python's correctly rounded ``format`` / ``round`` (the same on
every platform), and :func:`json.dumps` writes the shortest decimal that reads back to
the rounded float, so the text has at most the stated digits.
"""
from __future__ import annotations

import json
import math

import numpy as np

__all__ = [
    "EXACT_DIGITS",
    "MINIMISER_DIGITS",
    "SIMULATED_DIGITS",
    "UNCERTAINTY_DIGITS",
    "DIMENSIONLESS_DECIMALS",
    "significant",
    "rounded",
    "dumps",
    "stated_digits",
]

#: Closed forms and deterministic functions of them (accurate to about 1e-14).
EXACT_DIGITS = 9

#: Values found by a numerical minimiser (position known to about sqrt(eps)).
MINIMISER_DIGITS = 4

#: Monte Carlo / simulation estimates.
SIMULATED_DIGITS = 6

#: Standard errors of Monte Carlo estimates.
UNCERTAINTY_DIGITS = 2

#: Dimensionless values are stated to this many decimal places at most (1e-10).
DIMENSIONLESS_DECIMALS = 10


def significant(value, digits, decimals=None):
    """``value`` rounded to ``digits`` significant digits, and to ``decimals`` decimal
    places if that is coarser (``None``: no absolute limit).

    Non-finite values are returned unchanged; ``-0.0`` becomes ``0.0``.

    Examples
    --------
    >>> significant(0.05500000000000001, 9), significant(2.0981973089115624, 4)
    (0.055, 2.098)
    >>> significant(2.220446049250313e-16, 9, decimals=10), significant(-1.3688855884923795e-07, 9, decimals=10)
    (0.0, -1.369e-07)
    """
    x = float(value)
    if not math.isfinite(x) or x == 0.0:
        return x + 0.0 if x == 0.0 else x
    if not (isinstance(digits, (int, np.integer)) and digits >= 1):
        raise ValueError(f"digits must be a positive integer; got {digits!r}")
    text = f"{x:.{int(digits) - 1}e}"
    last = int(text.split("e")[1]) - (int(digits) - 1)  # decimal exponent of the last digit kept
    if decimals is not None and last < -decimals:
        return round(x, decimals) + 0.0
    return float(text) + 0.0


def rounded(value, digits=EXACT_DIGITS, fields=None, decimals=None):
    """A JSON-like structure with every float rounded by :func:`significant`.

    Parameters
    ----------
    value : dict, list, tuple, float, ...
        Nested dicts, lists and tuples (tuples become lists); NumPy scalars become
        Python numbers; ints, bools, strings and ``None`` pass unchanged.
    digits : int
        Significant digits of floats not covered by ``fields``.
    fields : dict, optional
        Key -> ``digits`` or ``(digits, decimals)`` for the value under that key, at any
        depth (a dict or list under the key is rounded entirely by that rule).
    decimals : int, optional
        Decimal places at most, for floats not covered by ``fields``.

    Examples
    --------
    >>> rounded({"rms": 1.6597050928417463, "rms_uncertainty": 0.041981161235789884, "zeta": 0.05},
    ...         fields={"rms": 6, "rms_uncertainty": 2})
    {'rms': 1.65971, 'rms_uncertainty': 0.042, 'zeta': 0.05}
    """
    fields = fields or {}
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            rule = fields.get(key)
            if rule is None:
                out[key] = rounded(item, digits, fields, decimals)
            else:
                d, dec = (rule, None) if isinstance(rule, (int, np.integer)) else rule
                out[key] = rounded(item, d, fields, dec)
        return out
    if isinstance(value, (list, tuple)):
        return [rounded(item, digits, fields, decimals) for item in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return significant(value, digits, decimals)
    return value


def dumps(value, indent=2) -> str:
    """The JSON text of ``value`` as ``results/`` stores it (``indent`` spaces, a final
    newline); round first with :func:`rounded`."""
    return json.dumps(value, indent=indent) + "\n"


def stated_digits(value) -> int:
    """Significant digits of a stored float as JSON writes it (``0.055`` -> 2,
    ``1.6597e-05`` -> 5, ``2570.0`` -> 3, ``0.0`` -> 0).

    Examples
    --------
    >>> stated_digits(0.055), stated_digits(1.6597e-05), stated_digits(2570.0), stated_digits(0.0)
    (2, 5, 3, 0)
    """
    text = repr(float(value)).lower().lstrip("-")
    mantissa = text.split("e")[0].replace(".", "").lstrip("0")
    if text.split("e")[0].endswith(".0"):  # 2570.0: the trailing zeros say nothing
        mantissa = text.split("e")[0][:-2].lstrip("0")
    return len(mantissa.rstrip("0"))
