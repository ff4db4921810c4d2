"""Evaluation schemes for polynomials: few operations, no needless cancellation.

A scheme turns a list of polynomials into straight-line code, one assignment per
line, in dependency order.  Three rules, applied to each polynomial in turn:

1. A polynomial that was built before (an earlier output, or a piece of one) is
   reused by name.
2. Earlier polynomials that it contains, exactly or times a monomial, are added by
   name (``d1 = ku (coff + csky) + ks (csky + cgnd)`` reuses both halves; a Hurwitz
   minor ``d1 d2 d3 - d0 d3^2 - d1^2 d4`` is ``d3 q - d1^2 d4`` once
   ``q = d1 d2 - d0 d3`` is known).
3. What is left is factored by a greedy multivariate Horner rule: take out the
   variable that divides the most terms, recurse on both parts.

None of the rules subtracts anything that is not a difference of the polynomial's
own terms: a polynomial with nonnegative coefficients is evaluated with additions and
multiplications only, so its relative rounding error stays a few ulps whatever the
magnitudes (unlike, say, ``(coff + csky)(coff + cgnd) - coff^2``).

Knows nothing about cars; it is used for the quarter car's staged evaluators.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

__all__ = ["Scheme"]


def _terms(poly: sp.Poly) -> dict[tuple[int, ...], sp.Expr]:
    return dict(poly.terms())


def _contains(big: dict, small: dict, scale: sp.Expr, shift: tuple[int, ...]) -> bool:
    """Every term of ``scale * x^shift * small`` is a term of ``big`` (same coefficient)."""
    for mono, coeff in small.items():
        target = tuple(a + b for a, b in zip(mono, shift))
        if big.get(target) != scale * coeff:
            return False
    return True


@dataclass
class Scheme:
    """Straight-line code for polynomials in ``gens``, built up output by output.

    ``known`` maps polynomials (in ``gens``) to the symbol that holds their value;
    seed it with :meth:`name` for values computed elsewhere.  :meth:`build` returns
    an expression in ``gens`` and known symbols and appends the assignments it needs
    to :attr:`lines`.
    """

    gens: tuple[sp.Symbol, ...]
    prefix: str = "_tmp"
    start: int = 0
    lines: list[tuple[sp.Symbol, sp.Expr]] = field(default_factory=list)
    known: dict[sp.Poly, sp.Expr] = field(default_factory=dict)

    def poly(self, expr: sp.Expr) -> sp.Poly:
        return sp.Poly(sp.expand(expr), *self.gens)

    def name(self, symbol: sp.Symbol, expr: sp.Expr) -> None:
        """Declare that ``symbol`` holds ``expr`` (a polynomial in ``gens``)."""
        self.known[self.poly(expr)] = symbol

    def assign(self, target: sp.Symbol, expr: sp.Expr) -> None:
        """Emit ``target = <scheme of expr>`` and remember ``target``."""
        poly = self.poly(expr)
        before = len(self.lines)
        value = self.build(poly)
        if len(self.lines) > before and self.lines[-1][0] == value and str(value).startswith(self.prefix):
            # the temporary this call made for exactly this polynomial: give it the
            # target's name (one made earlier may be in a caller's hands)
            self.lines[-1] = (target, self.lines[-1][1])
            self.start -= 1
            self.known[poly] = target
        else:
            self.lines.append((target, value))
        # an alias keeps pointing at the first name, so that chains stay one step long
        self.known.setdefault(poly, target)

    def _temporary(self, poly: sp.Poly, value: sp.Expr) -> sp.Expr:
        if value.is_Symbol or value.is_Number:
            return value
        symbol = sp.Symbol(f"{self.prefix}{self.start}")
        self.start += 1
        self.lines.append((symbol, value))
        self.known[poly] = symbol
        return symbol

    def _monomial(self, mono: tuple[int, ...]) -> sp.Expr:
        return sp.Mul(*[g**e for g, e in zip(self.gens, mono)])

    def build(self, poly: sp.Poly) -> sp.Expr:
        """The value of ``poly``: a known symbol, a number, or a new temporary."""
        if poly.is_zero:
            return sp.Integer(0)
        if poly in self.known:
            return self.known[poly]
        if poly.is_monomial:
            (mono, coeff), = poly.terms()
            if coeff != 1 or sum(mono) < 2:
                return coeff * self._build_product(mono)
            return self._build_product(mono)
        if (-poly) in self.known:
            return -self.known[-poly]
        return self._temporary(poly, self._build_sum(poly))

    def _build_product(self, mono: tuple[int, ...]) -> sp.Expr:
        if sum(mono) < 2:
            return self._monomial(mono)
        poly = sp.Poly(self._monomial(mono), *self.gens)
        if poly in self.known:
            return self.known[poly]
        # a known product that divides this one: one multiplication for the rest
        divisors = [
            (sum(m), m, symbol)
            for p, symbol in self.known.items()
            if p.is_monomial and p.LC() == 1
            for m in [p.monoms()[0]]
            if 2 <= sum(m) < sum(mono) and all(a <= b for a, b in zip(m, mono))
        ]
        if divisors:
            _, m, symbol = max(divisors, key=lambda item: (item[0], str(item[2])))
            rest = tuple(b - a for a, b in zip(m, mono))
            return self._temporary(poly, symbol * self._build_product(rest))
        return self._temporary(poly, self._monomial(mono))

    def _reuse(self, terms: dict) -> tuple[list[sp.Expr], dict]:
        """Take out earlier polynomials contained in ``terms``: as they are first (free),
        then times a monomial (one multiplication each)."""
        parts = []
        candidates = sorted(
            ((p, s) for p, s in self.known.items() if len(p.terms()) >= 2),
            key=lambda item: (-len(item[0].terms()), str(item[1])),
        )
        for shifted in (False, True):
            for known_poly, symbol in candidates:
                small = _terms(known_poly)
                lead_mono, lead_coeff = next(iter(small.items()))
                for mono, coeff in list(terms.items()):
                    shift = tuple(a - b for a, b in zip(mono, lead_mono))
                    if min(shift) < 0 or (any(shift) and not shifted):
                        continue
                    scale = coeff / lead_coeff
                    if not scale.is_Integer or not _contains(terms, small, scale, shift):
                        continue
                    for m in small:
                        del terms[tuple(a + b for a, b in zip(m, shift))]
                    factor = scale * self._build_product(shift) if any(shift) else scale
                    parts.append(factor * symbol)
                    break
        return parts, terms

    def _build_sum(self, poly: sp.Poly) -> sp.Expr:
        parts, terms = self._reuse(_terms(poly))
        parts.append(self._horner(terms))
        return sp.Add(*parts)

    def _horner(self, terms: dict) -> sp.Expr:
        if not terms:
            return sp.Integer(0)
        if len(terms) == 1:
            (mono, coeff), = terms.items()
            return coeff * self._build_product(mono)
        counts = [sum(1 for m in terms if m[i] > 0) for i in range(len(self.gens))]
        best = max(range(len(self.gens)), key=lambda i: (counts[i], -i))
        if counts[best] < 2:
            return sp.Add(*[c * self._build_product(m) for m, c in terms.items()])
        unit = tuple(int(i == best) for i in range(len(self.gens)))
        inner = {tuple(a - b for a, b in zip(m, unit)): c for m, c in terms.items() if m[best] > 0}
        rest = {m: c for m, c in terms.items() if m[best] == 0}
        inner_poly = sp.Poly.from_dict(inner, *self.gens)
        factor = self.gens[best] * self.build(inner_poly)
        return factor + self._horner(rest)
