"""Equivalent forms of an expression, chosen for reading or for evaluating.

Every function here returns an expression mathematically identical to its input:
grouping ``(con - coff)`` as the thesis prints it, signs of ``(1 - alpha)``, or an
unevaluated product that lets a long numerator break across lines.
"""
from __future__ import annotations

import sympy as sp

from .symbols import alpha, beta, coff, con, ks, ku


def thesis_form(expr: sp.Expr, on: sp.Symbol = con, off: sp.Symbol = coff, pairs=None) -> sp.Expr:
    """Group ``on`` as ``(on - off)``, the way the thesis prints coefficients
    (``conoff`` in Appendix 1).  Also the better form to evaluate: it is shorter, and
    ``(con - coff)^2`` is formed from one difference instead of cancelling squares.
    ``pairs`` groups several ``(on, off)`` at once (the full car's corners)."""
    pairs = list(pairs) if pairs is not None else [(on, off)]
    diffs = [sp.Dummy(f"d{k}", positive=True) for k in range(len(pairs))]
    e = sp.expand(expr.subs({o: f + d for (o, f), d in zip(pairs, diffs)}))
    e = sp.collect(e, diffs, sp.factor)
    return positive_differences(e.xreplace({d: o - f for (o, f), d in zip(pairs, diffs)}))


def positive_differences(expr: sp.Expr, symbols=(alpha, beta)) -> sp.Expr:
    """Write factors ``(alpha - 1)`` as ``-(1 - alpha)`` (likewise ``beta``), as the
    thesis does: ``alpha (1 - alpha)``, and ``1 - beta`` that is ``+0.0`` at ``beta = 1``."""
    for symbol in symbols:
        expr = _flip(expr, symbol - 1, 1 - symbol)
    return expr


def _flip(expr: sp.Expr, flip: sp.Expr, positive: sp.Expr) -> sp.Expr:
    """Replace the factor ``flip`` (= ``-positive``), at any integer power, in every
    product of ``expr``."""

    def has_flip(e):
        return e.is_Mul and any(a.as_base_exp()[0] == flip for a in e.args)

    def flipped(e):
        factors = []
        for a in e.args:
            base, exp = a.as_base_exp()
            factors += [sp.Integer(-1) ** exp, positive**exp] if base == flip else [a]
        return sp.Mul(*factors)

    return expr.replace(has_flip, flipped)


def ratio_display(expr: sp.Expr, main: sp.Symbol, front: sp.Expr = 1) -> sp.Expr:
    """``front / denominator`` times the numerator collected in powers of ``main``,
    as an unevaluated product so that a long numerator can be broken across lines."""
    num, den = sp.fraction(sp.factor(expr / front))
    stiffness = sorted(num.free_symbols & {ks, ku}, key=str)
    num = sp.collect(sp.expand(num), main, lambda c: sp.collect(sp.expand(c), stiffness, sp.factor))
    return sp.Mul(front / sp.factor(den), num, evaluate=False)


def over_denominator(expr: sp.Expr) -> sp.Expr:
    """``(1/den) * num`` unevaluated, so that a long numerator breaks across lines."""
    num, den = sp.fraction(sp.together(expr))
    if den == 1 or not num.is_Add:
        return expr
    return sp.Mul(1 / den, num, evaluate=False)


