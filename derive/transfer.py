"""Transfer functions ``H(s) = C (sI - A)^-1 B + D`` as coefficient lists in ``s``.

All responses of one model share one denominator: the characteristic polynomial
``det(sI - A)`` with its coefficients' common denominator cleared (for the quarter car
that is the thesis's ``D_SA(s)`` of (3.8), leading coefficient ``ms mu``).
Coefficient lists are ascending in ``s``: ``[c_0, c_1, ...]``.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .models import StateSpace
from .symbols import s


@dataclass(frozen=True)
class TransferFunctions:
    """Numerators per response over one shared denominator."""

    numerators: dict[str, list[sp.Expr]]
    denominator: list[sp.Expr]

    def rational(self, name: str) -> sp.Expr:
        """``H_name(s)`` as one rational expression."""
        num = sum(c * s**k for k, c in enumerate(self.numerators[name]))
        den = sum(c * s**k for k, c in enumerate(self.denominator))
        return num / den


def _ascending(poly_expr: sp.Expr) -> list[sp.Expr]:
    poly = sp.Poly(sp.expand(poly_expr), s)
    return [sp.factor(c) for c in reversed(poly.all_coeffs())]


def transfer_functions(ss: StateSpace) -> TransferFunctions:
    """Derive every output's transfer function from the state space."""
    n = ss.A.shape[0]
    resolvent = s * sp.eye(n) - ss.A
    char = sp.expand(resolvent.det(method="berkowitz"))
    adj = resolvent.adjugate(method="berkowitz")
    # Clear the parameters' denominators once, for all outputs alike.
    char_num, scale = sp.fraction(sp.together(char))
    den = _ascending(char_num)
    nums = {}
    for name, C in ss.C.items():
        expr = (C * adj * ss.B)[0, 0] + ss.D[name] * char
        numer = sp.cancel(sp.expand(expr * scale))
        coeffs = _ascending(numer)
        # strip leading zeros so the degree is honest
        while len(coeffs) > 1 and coeffs[-1] == 0:
            coeffs.pop()
        nums[name] = coeffs
    return TransferFunctions(numerators=nums, denominator=den)


def denominator_names(n: int) -> list[str]:
    """Names of the denominator coefficients in generated code: ``d0 .. dn``."""
    return [f"d{k}" for k in range(n + 1)]


def numerator_names(tf) -> list[tuple[str, list[str]]]:
    """Per response, the names of its numerator coefficients: ``<response>_n<k>``."""
    return [(name, [f"{name}_n{k}" for k in range(len(c))]) for name, c in tf.numerators.items()]
