"""Optimal damping: passive closed forms (section 5.3, Table 5.2) and the semiactive
alpha optimum (section 5.4.2).

Passive (``coff = con = cs``): every index of :mod:`derive.indices` has the form

    J(cs) = (a + b cs^2) / (c cs),   b >= 0, c > 0

(proved for each index by :func:`passive_structure`), so ``dJ/dcs = (b cs^2 - a) /
(c cs^2)``: with ``a, b > 0`` the only stationary point ``cs = sqrt(a/b)`` is the
minimum on ``cs > 0`` (``dJ/dcs`` changes sign from - to + there); with ``b = 0`` the
index decreases monotonically and its infimum is approached as ``cs -> inf``.

Semiactive, ``coff`` and ``con`` fixed: each index is a ratio of polynomials in
``alpha``, so ``dJ/dalpha = 0`` is a polynomial in ``alpha`` whose coefficients are
closed forms in the car parameters (:func:`alpha_stationarity`).  Its real roots in
[0, 1] and the end points are the candidates for the optimum.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import indices
from .forms import positive_differences
from .symbols import PASSIVE, S0, alpha, beta, coff, con, cs, ks, ku, ms, mu

#: Section 5.3.2's combined indices: name -> (index weighted by 1 - beta, index
#: weighted by beta).
WEIGHTED = {
    "tire_suspension": ("tire", "suspension"),
    "unsprung_sprung_acceleration": ("unsprung_acceleration", "acceleration"),
    "unsprung_sprung_velocity": ("unsprung_velocity", "sprung_velocity"),
}

#: Indices whose alpha optimum is emitted (section 5.4.2).
ALPHA_INDICES = ("acceleration", "suspension", "tire")


@dataclass(frozen=True)
class PassiveStructure:
    """``J(cs) = (a + b cs^2) / (c cs)`` with ``a, b, c`` free of ``cs``."""

    a: sp.Expr
    b: sp.Expr
    c: sp.Expr

    @property
    def optimum(self) -> sp.Expr:
        """``sqrt(a/b)``, or ``oo`` when ``b = 0`` (monotonically decreasing)."""
        # factors (beta - 1) written as (1 - beta), so that beta = 1 gives +inf, not nan
        return sp.oo if self.b == 0 else sp.sqrt(positive_differences(sp.factor(self.a / self.b)))


def passive_index(name: str) -> sp.Expr:
    """``integral |H_y|^2 dw`` of the passive car (``E[y^2] / S0``)."""
    return sp.factor(indices.quarter_car().mean_squares[name].subs(PASSIVE) / S0)


def passive_structure(expr: sp.Expr) -> PassiveStructure:
    """Write a passive index as ``(a + b cs^2) / (c cs)`` and check the signs that
    make ``sqrt(a/b)`` its minimum: raises if the index has another form."""
    num, den = sp.fraction(sp.factor(expr))
    poly = sp.Poly(sp.expand(num), cs)
    if poly.degree() > 2 or poly.coeff_monomial(cs) != 0:
        raise ValueError(f"numerator is not a + b cs^2: {num}")
    den_poly = sp.Poly(sp.expand(den), cs)
    if den_poly.degree() != 1 or den_poly.coeff_monomial(1) != 0:
        raise ValueError(f"denominator is not c cs: {den}")
    a, b = poly.coeff_monomial(1), poly.coeff_monomial(cs**2)
    c = den_poly.coeff_monomial(cs)
    if not (_positive(c) and (b == 0 or _nonnegative(b))):
        raise ValueError("could not prove b >= 0 and c > 0 from the symbols' assumptions")
    return PassiveStructure(a=sp.factor(a), b=sp.factor(b), c=sp.factor(c))


def _nonnegative(expr: sp.Expr) -> bool:
    """``expr >= 0`` from the assumptions, with ``beta`` in [0, 1]: an expression
    affine in ``beta`` is checked at both ends."""
    expr = sp.factor(expr)
    if not expr.has(beta):
        return bool(expr.is_nonnegative)
    poly = sp.Poly(sp.expand(expr), beta)
    if poly.degree() > 1:
        return False
    return all(bool(sp.factor(expr.subs(beta, end)).is_nonnegative) for end in (0, 1))


def _positive(expr: sp.Expr) -> bool:
    return not expr.has(beta) and bool(sp.factor(expr).is_positive)


@lru_cache(maxsize=None)
def passive_optima() -> dict[str, PassiveStructure]:
    """Table 5.2: the structure (and so the optimum) of every passive index."""
    return {name: passive_structure(passive_index(name)) for name in indices.quarter_car().mean_squares}


@lru_cache(maxsize=None)
def weighted_passive_optima() -> dict[str, PassiveStructure]:
    """Section 5.3.2: ``(1 - beta) J_1 + beta J_2`` for the three weighted pairs."""
    out = {}
    for name, (first, second) in WEIGHTED.items():
        out[name] = passive_structure((1 - beta) * passive_index(first) + beta * passive_index(second))
    return out


@dataclass(frozen=True)
class AlphaStationarity:
    """``dJ/dalpha`` is ``positive factor * sum_k coefficients[k] alpha^k``."""

    coefficients: tuple[sp.Expr, ...]
    positive_factor: sp.Expr


@lru_cache(maxsize=None)
def alpha_stationarity(name: str) -> AlphaStationarity:
    """The stationarity polynomial of index ``name`` in ``alpha``, coff and con fixed.

    ``J = N(alpha) / D(alpha)`` with ``N, D`` polynomials, so
    ``dJ/dalpha = (N' D - N D') / D^2``; the common factor of the numerator's
    coefficients (a positive monomial times ``con - coff``) is divided out.
    """
    dc = sp.Symbol("dc", positive=True)  # con - coff: keeps the coefficients short
    expr = (indices.quarter_car().mean_squares[name] / (S0 * sp.pi)).subs(con, coff + dc)
    num, den = sp.fraction(sp.factor(expr))
    stat = sp.Poly(sp.expand(sp.diff(num, alpha) * den - num * sp.diff(den, alpha)), alpha)
    coeffs = stat.all_coeffs()[::-1]
    common = sp.factor(sp.gcd_list(coeffs))
    if not common.is_positive:
        raise ValueError(f"{name}: common factor {common} not provably positive")
    reduced = tuple(sp.expand(sp.cancel(c / common)).xreplace({dc: con - coff}) for c in coeffs)
    return AlphaStationarity(coefficients=reduced, positive_factor=common.xreplace({dc: con - coff}))


def edge_limits(name: str, alpha_value) -> dict[str, sp.Expr]:
    """Limits of semiactive index ``name`` (``E/S0``) at the edges of the damping
    plane, for one ``alpha``: ``coff -> 0`` and ``coff -> oo`` with ``con - coff``
    fixed; ``con - coff -> 0`` and ``con - coff -> oo`` with ``coff`` fixed."""
    dc = sp.Symbol("dc", positive=True)
    J = (indices.quarter_car().mean_squares[name] / S0).subs(con, coff + dc).subs(alpha, alpha_value)
    J = sp.factor(J)
    return {
        "coff -> 0": sp.factor(sp.limit(J, coff, 0)),
        "coff -> oo": sp.factor(sp.limit(J, coff, sp.oo)),
        "con - coff -> 0": sp.factor(sp.limit(J, dc, 0)),
        "con - coff -> oo": sp.factor(sp.limit(J, dc, sp.oo)),
    }
