"""Peak transmissibility (the H-infinity norm) of any model, exactly, and the mixed
H2/H-infinity passive damper that thesis section 6.2 recommends.

Peak by derivation.  With ``x = w^2``, ``|H_y(jw)|^2 = P_y(x) / Q(x)`` where
``P_y = |N_y(jw)|^2`` and ``Q = |D(jw)|^2`` are polynomials in ``x``
(:func:`derive.h2.spectrum_coefficients`).  Since ``d/dx (P/Q) = (P' Q - P Q') / Q^2``
and ``Q > 0`` on the real axis of a Hurwitz ``D``, the stationary points of ``|H_y|``
over ``w > 0`` are the positive real roots of

    R_y(x) = P_y'(x) Q(x) - P_y(x) Q'(x),

of degree ``deg N_y + n - 1``: its leading coefficient is ``(deg N_y - n) p_top q_n``,
non-zero for a strictly proper response.  The supremum over ``w >= 0`` is the largest
of ``|H_y|`` at those roots, at ``w = 0`` and in the limit ``w -> inf`` (zero).

Mixed H2/H-infinity, passive.  Where the model declares it (``references["peaks"]``),
an index whose passive optimum has the closed form of Table 5.2 falls up to its
optimum ``cs*`` and rises after it, so under a peak constraint the optimum is ``cs*``
if it satisfies the constraint and otherwise the feasible damper nearest to it, a
root of ``peak(cs) = peak_limit``.

This module only derives; nothing here renders, verifies, plots or times.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import evaluation, h2
from .indices import Derivation
from .transfer import denominator_names, numerator_label

#: x = w^2, rad^2/s^2.
x = sp.Symbol("x", nonnegative=True)


def stationarity(p: list, q: list) -> list:
    """Coefficients (ascending in ``x``) of ``P'(x) Q(x) - P(x) Q'(x)``."""
    P = sum(c * x**k for k, c in enumerate(p))
    Q = sum(c * x**k for k, c in enumerate(q))
    poly = sp.Poly(sp.expand(sp.diff(P, x) * Q - P * sp.diff(Q, x)), x)
    return [poly.coeff_monomial(x**k) for k in range(poly.degree() + 1)]


@dataclass(frozen=True, eq=False)
class PeakDerivation:
    """Spectra and stationarity polynomials, generic (staged) and in the model."""

    responses: tuple  # responses with a peak (unweighted, strictly proper)
    labels: dict  # response -> numerator label
    denominator_spectrum: list  # q_k in the d_k
    numerator_spectra: dict  # response -> p_k in its n_k
    stationarity: dict  # response -> r_k in the p_k and q_k
    closed_forms: dict  # response -> r_k in the model's parameters
    degrees: dict  # response -> degree of R_y in x
    numerator_degrees: dict
    d: tuple
    q: tuple
    p: dict


@lru_cache(maxsize=None)
def derivation(der: Derivation) -> PeakDerivation:
    """The stationarity polynomial of every response with a finite peak."""
    tf = der.transfer
    order = tf.degree
    road = tf.roads[0]
    signs = evaluation.numerator_signs(tf, der.element_values)
    d = tuple(sp.symbols(denominator_names(order), positive=True))
    responses = tuple(name for name in der.model.responses
                      if name not in der.weighted and name not in der.infinite and len(tf.roads) == 1
                      and len(tf.numerators[name, road]) <= order)
    q_expr = h2.spectrum_coefficients(list(d))
    q = tuple(sp.symbols([f"q{k}" for k in range(len(q_expr))], real=True))
    to_model = dict(zip(d, tf.denominator))
    labels, p_expr, p, r_expr, closed, degrees, ndeg = {}, {}, {}, {}, {}, {}, {}
    for name in responses:
        label = numerator_label(name, road, tf.roads)
        labels[name] = label
        coeffs = [signs[name, road] * c for c in tf.numerators[name, road]]
        n = tuple(0 if c == 0 else sp.Symbol(f"{label}_n{k}", real=True) for k, c in enumerate(coeffs))
        p_expr[name] = h2.spectrum_coefficients(list(n))
        p[name] = tuple(0 if e == 0 else sp.Symbol(f"{name}_p{k}", real=True) for k, e in enumerate(p_expr[name]))
        r_expr[name] = stationarity(list(p[name]), list(q))
        m = len(coeffs) - 1
        top = sp.expand(r_expr[name][-1] - (m - order) * p[name][-1] * q[-1])
        if len(r_expr[name]) != m + order or top != 0:
            raise RuntimeError(f"{name}: stationarity polynomial is not of degree deg N + n - 1")
        degrees[name] = len(r_expr[name]) - 1
        ndeg[name] = m
        values = {**to_model, **{nk: c for nk, c in zip(n, coeffs) if nk != 0}}
        spectra = {**{qk: e.xreplace(to_model) for qk, e in zip(q, q_expr)},
                   **{pk: e.xreplace(values) for pk, e in zip(p[name], p_expr[name]) if pk != 0}}
        closed[name] = tuple(r.xreplace(spectra) for r in r_expr[name])
    return PeakDerivation(responses, labels, q_expr, p_expr, r_expr, closed, degrees, ndeg, d, q, p)
