"""Peak transmissibility (the H-infinity norm) of the quarter car, exactly, and the
mixed H2/H-infinity passive damper that thesis section 6.2 recommends.

Section 5.3.3 shows that the cs minimising the comfort index raises the resonance
peak of the sprung acceleration; section 6.2 proposes minimising the H2 index
subject to a maximum acceptable peak.  This module derives what that needs.

Peak by derivation.  With ``x = w^2``, ``|H_y(jw)|^2 = P_y(x) / Q(x)`` where
``P_y = |N_y(jw)|^2`` and ``Q = |D_SA(jw)|^2`` are polynomials in ``x``
(:func:`derive.h2.spectrum_coefficients`).  Since ``d/dx (P/Q) = (P' Q - P Q') / Q^2``
and ``Q > 0`` on the real axis of a Hurwitz ``D_SA``, the stationary points of
``|H_y|`` over ``w > 0`` are the positive real roots of

    R_y(x) = P_y'(x) Q(x) - P_y(x) Q'(x),

of degree ``deg N_y + 3``: its leading coefficient is ``(deg N_y - 4) p_top q_4``,
non-zero because every response is strictly proper (``deg N_y < 4``, proved in
:func:`derivation`).  The supremum over ``w >= 0`` is the largest of ``|H_y|`` at
those roots, at ``w = 0`` and in the limit ``w -> inf`` (zero, strictly proper).

The emitted evaluator (rendered by :func:`derive.artifacts.peaks_module`) is staged
like ``generated/quarter_car.py``: transfer coefficients (3.8)-(3.10), then the
spectra ``p_k, q_k``, then the ``r_k``; the closed forms of ``r_k`` in the car
parameters are their composition (:attr:`PeakDerivation.closed_forms`), recorded in
the manifest and checked against the emitted code by
:func:`derive.verify.verify_peaks`.

Mixed H2/H-infinity, passive.  The comfort index is (2.16),
``J(cs) = pi (cs^2 ku + ks^2 (ms + mu)) / (cs ms^2)``, which decreases up to
``cs* = ks sqrt((ms + mu)/ku)`` (Table 5.2) and increases after it
(:func:`derive.optimize.passive_structure`), so under a peak constraint the optimum
is ``cs*`` if it satisfies the constraint and otherwise the feasible damper nearest
to it, a root of ``peak(cs) = peak_limit``.

This module only derives; nothing here renders, verifies, plots or times.
:mod:`studies.peaks` uses the generated module.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import h2, indices, optimize
from .symbols import PASSIVE, S0
from .transfer import denominator_names, numerator_names

#: x = w^2, rad^2/s^2.
x = sp.Symbol("x", nonnegative=True)

#: Thesis source of each response's transfer function (as in derive/artifacts.py).
SOURCES = {
    "acceleration": "(3.8); sections 5.3.3, 6.2",
    "suspension": "(3.9); sections 5.3.3, 6.2",
    "tire": "(3.10); sections 5.3.3, 6.2",
    "sprung_velocity": "(3.6)-(3.7); section 6.2",
    "unsprung_velocity": "(3.6)-(3.7); section 6.2",
    "unsprung_acceleration": "(3.6)-(3.7); section 6.2",
}

#: Unit of a transmissibility |H_y| (response unit per m/s of road velocity).
TRANSMISSIBILITY_UNITS = {"m/s^2": "1/s", "m": "s", "m/s": "-"}


#: Peak limits of the LaTeX table, as multiples of the peak sprung-acceleration
#: transmissibility of the road-holding-optimal passive damper (Table 5.2).
TABLE_LIMIT_FACTORS = (1.05, 1.1, 1.2, 1.5, 2.0, 2.5)

#: The Table 5.1 car (Table 3.1).
TABLE_5_1 = (240.0, 36.0, 16000.0, 160000.0)


def stationarity(p: list, q: list) -> list:
    """Coefficients (ascending in ``x``) of ``P'(x) Q(x) - P(x) Q'(x)``."""
    P = sum(c * x**k for k, c in enumerate(p))
    Q = sum(c * x**k for k, c in enumerate(q))
    poly = sp.Poly(sp.expand(sp.diff(P, x) * Q - P * sp.diff(Q, x)), x)
    return [poly.coeff_monomial(x**k) for k in range(poly.degree() + 1)]


@dataclass(frozen=True)
class PeakDerivation:
    """Spectra and stationarity polynomials, generic (staged) and in the car."""

    transfer: object
    #: ``q_k`` in the denominator coefficients ``d_k``
    denominator_spectrum: list
    #: response -> ``p_k`` in that response's numerator coefficients
    numerator_spectra: dict
    #: response -> ``r_k`` in the symbols ``p_k`` (response's) and ``q_k``
    stationarity: dict
    #: response -> ``r_k`` as closed forms in ``ms, mu, ks, ku, coff, con, alpha``
    closed_forms: dict
    #: response -> degree of ``R_y`` in ``x``
    degrees: dict
    #: generic symbols: ``d_k``, response -> ``n_k``, ``q_k``, response -> ``p_k``
    d: tuple
    n: dict
    q: tuple
    p: dict


@lru_cache(maxsize=None)
def derivation() -> PeakDerivation:
    """Derive the stationarity polynomial of every response's ``|H_y(jw)|^2``."""
    tf = indices.quarter_car().transfer
    order = len(tf.denominator) - 1
    d = tuple(sp.symbols(denominator_names(order), positive=True))
    # structural zeros of the numerators stay zeros (as in generated/quarter_car.py)
    n = {
        name: tuple(0 if c == 0 else sp.Symbol(cn, real=True) for c, cn in zip(tf.numerators[name], names))
        for name, names in numerator_names(tf)
    }
    q_expr = h2.spectrum_coefficients(list(d))
    q = tuple(sp.symbols([f"q{k}" for k in range(len(q_expr))], real=True))
    to_car = dict(zip(d, tf.denominator))
    p_expr, p, r_expr, closed, degrees = {}, {}, {}, {}, {}
    for name, coeffs in tf.numerators.items():
        if len(coeffs) > order:
            raise RuntimeError(f"{name}: H is not strictly proper; the peak formula assumes it is")
        p_expr[name] = h2.spectrum_coefficients(list(n[name]))
        p[name] = tuple(0 if e == 0 else sp.Symbol(f"{name}_p{k}", real=True) for k, e in enumerate(p_expr[name]))
        r_expr[name] = stationarity(list(p[name]), list(q))
        m = len(coeffs) - 1
        top = sp.expand(r_expr[name][-1] - (m - order) * p[name][-1] * q[-1])
        if len(r_expr[name]) != m + order or top != 0:
            raise RuntimeError(f"{name}: stationarity polynomial is not of degree deg N + 3")
        degrees[name] = len(r_expr[name]) - 1
        # the closed form in the car: compose r(p(n), q(d)) with the transfer coefficients
        car = {**to_car, **{nk: c for nk, c in zip(n[name], coeffs) if nk != 0}}
        spectra = {**{qk: e.xreplace(to_car) for qk, e in zip(q, q_expr)},
                   **{pk: e.xreplace(car) for pk, e in zip(p[name], p_expr[name]) if pk != 0}}
        closed[name] = tuple(r.xreplace(spectra) for r in r_expr[name])
    return PeakDerivation(tf, q_expr, p_expr, r_expr, closed, degrees, d, n, q, p)


def passive_comfort() -> tuple[sp.Expr, sp.Expr]:
    """``integral |H_acc|^2 dw`` of the passive car, (2.16), and its minimiser ``cs*``
    (Table 5.2), both derived."""
    J = sp.factor(indices.quarter_car().mean_squares["acceleration"].subs(PASSIVE) / S0)
    return J, optimize.passive_optima()["acceleration"].optimum
