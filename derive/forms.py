"""Equivalent forms of an expression, chosen for reading or for evaluating.

Every function here returns an expression mathematically identical to its input:
grouping ``(on - off)`` differences the way the thesis prints them, signs of
``(1 - x)`` for shares in [0, 1], or an unevaluated product that lets a long numerator
break across lines.  The symbols to act on are always arguments: nothing here knows a
particular model.
"""
from __future__ import annotations

import sympy as sp


def grouped_differences(expr: sp.Expr, pairs, shares=()) -> sp.Expr:
    """Group each ``on`` of ``pairs = [(on, off), ...]`` as ``(on - off)``, the way
    the thesis prints coefficients (``conoff`` in Appendix 1).  Also the better form
    to evaluate: shorter, and ``(on - off)^2`` is formed from one difference instead
    of cancelling squares.  ``shares``: symbols in [0, 1] whose ``(x - 1)`` factors
    are written ``-(1 - x)``."""
    pairs = list(pairs)
    if not pairs:
        return positive_differences(expr, shares)
    diffs = [sp.Dummy(f"d{k}", positive=True) for k in range(len(pairs))]
    e = sp.expand(expr.subs({o: f + d for (o, f), d in zip(pairs, diffs)}))
    e = sp.collect(e, diffs, sp.factor)
    return positive_differences(e.xreplace({d: o - f for (o, f), d in zip(pairs, diffs)}), shares)


def positive_differences(expr: sp.Expr, symbols=()) -> sp.Expr:
    """Write factors ``(x - 1)`` as ``-(1 - x)`` for each of ``symbols``, as the
    thesis does: ``alpha (1 - alpha)``, and ``1 - beta`` that is ``+0.0`` at
    ``beta = 1``."""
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


def ratio_display(expr: sp.Expr, main: sp.Symbol, front: sp.Expr = 1, collect_in=()) -> sp.Expr:
    """``front / denominator`` times the numerator collected in powers of ``main``
    (and then in ``collect_in``), as an unevaluated product so that a long numerator
    can be broken across lines."""
    num, den = sp.fraction(sp.factor(expr / front))
    inner = sorted(num.free_symbols & set(collect_in), key=str)
    num = sp.collect(sp.expand(num), main, lambda c: sp.collect(sp.expand(c), inner, sp.factor))
    return sp.Mul(front / sp.factor(den), num, evaluate=False)


def over_denominator(expr: sp.Expr) -> sp.Expr:
    """``(1/den) * num`` unevaluated, so that a long numerator breaks across lines."""
    num, den = sp.fraction(sp.together(expr))
    if den == 1 or not num.is_Add:
        return expr
    return sp.Mul(1 / den, num, evaluate=False)
