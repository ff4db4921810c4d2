"""Transfer functions ``H(s) = C (sI - A)^-1 B + D`` as primitive coefficient lists in
``s``, from each road velocity to each response.

All responses of one model share one denominator: the characteristic polynomial
``det(sI - A)`` with its coefficients' common denominator cleared and its content
(the factor common to every coefficient of every transfer function) divided out, so
no spurious factor survives (for the thesis quarter car this is ``D_SA(s)`` of (3.8),
leading coefficient ``ms mu``).  Coefficient lists are ascending in ``s``:
``[c_0, c_1, ...]``.

The road velocity ``v`` enters as the road height ``r = v / s``; the ``s`` cancels
exactly when the response does not follow the road's displacement.  Where it does
not cancel, or where the characteristic polynomial has a root at ``s = 0`` that the
numerator does not share, the response has a pole on the imaginary axis: its mean
square under a white-noise road velocity is infinite (:attr:`TransferFunctions.unbounded`).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .network import Network, impedance

#: Laplace variable (rad/s)
s = sp.Symbol("s")


@dataclass(frozen=True, eq=False)
class TransferFunctions:
    """Numerators per ``(response, road)`` over one shared denominator.

    ``unbounded`` maps ``(response, road)`` to the reason its transfer function has a
    pole on the imaginary axis (its numerator is then not in ``numerators``)."""

    numerators: dict
    denominator: list
    roads: tuple
    unbounded: dict = field(default_factory=dict)

    def rational(self, name: str, road: str | None = None) -> sp.Expr:
        """``H(s)`` from ``road`` (default: the only road) to response ``name``."""
        road = road or self.roads[0]
        num = sum(c * s**k for k, c in enumerate(self.numerators[name, road]))
        den = sum(c * s**k for k, c in enumerate(self.denominator))
        return num / den

    def numerator(self, name: str, road: str | None = None) -> list:
        return self.numerators[name, road or self.roads[0]]

    @property
    def degree(self) -> int:
        return len(self.denominator) - 1


def _ascending(poly_expr: sp.Expr) -> list[sp.Expr]:
    expr = sp.expand(poly_expr)
    if expr == 0:
        return [sp.Integer(0)]
    poly = sp.Poly(expr, s)
    return [sp.factor(c) for c in reversed(poly.all_coeffs())]


def _strip(coeffs: list) -> list:
    coeffs = list(coeffs)
    while len(coeffs) > 1 and coeffs[-1] == 0:
        coeffs.pop()
    return coeffs


def transfer_functions(net: Network, responses) -> TransferFunctions:
    """Every response's transfer function from every road velocity, from the impedance
    form ``Z(s) q = F(s) r`` (:func:`derive.network.impedance`): with ``r = v / s``,

        H_y(s) = [Y_q(s) adj Z(s) F(s) + Y_r(s) det Z(s)] / (s det Z(s)),

    polynomial throughout (``det Z`` is the characteristic polynomial: ``M`` and the
    element impedances carry no denominators).  ``responses`` names which (weighted
    responses use their base's).  The state space of :mod:`derive.network` describes the
    same system; :mod:`derive.verify` checks the two against each other."""
    imp = impedance(net, s)
    Z, F = imp.Z, imp.F
    char = sp.expand(Z.det(method="berkowitz"))
    adj = Z.adjugate(method="berkowitz").applyfunc(sp.expand)
    den = _ascending(char)
    raw = {}
    for name in responses:
        Yq, Yr = imp.outputs[name]
        row = (Yq * adj).applyfunc(sp.expand)
        for j, road in enumerate(net.roads):
            expr = sp.expand((row * F[:, j])[0, 0] + Yr[0, j] * char)
            raw[name, road] = (_strip(_ascending(expr)), 1)  # over s det Z
    # the 1/s of r = v/s, and a root of det Z at s = 0 (a mode the springs do not
    # restore): cancel against the numerator where it shares the root
    zeros_den = next(k for k, c in enumerate(den) if c != 0)
    den = den[zeros_den:]
    numerators, unbounded = {}, {}
    for key, (coeffs, shift) in raw.items():
        need = zeros_den + shift
        have = next((k for k, c in enumerate(coeffs) if c != 0), len(coeffs))
        if have < need:
            unbounded[key] = (
                "it follows the road's displacement, a random walk under a white-noise road velocity"
                if have < shift else
                "the characteristic polynomial has a root at s = 0 (a mode the springs do not restore) that the response sees"
            )
            continue
        numerators[key] = coeffs[need:] if any(c != 0 for c in coeffs) else [sp.Integer(0)]
    # primitive part over the whole family: divide the common content out
    everything = [c for c in den if c != 0] + [c for v in numerators.values() for c in v if c != 0]
    content = sp.factor(sp.gcd_list([sp.expand(c) for c in everything])) if everything else sp.Integer(1)
    if content.could_extract_minus_sign():
        content = -content
    if content != 1:
        den = [sp.factor(sp.cancel(c / content)) for c in den]
        numerators = {k: [sp.factor(sp.cancel(c / content)) for c in v] for k, v in numerators.items()}
    if den[-1].could_extract_minus_sign():
        den = [-c for c in den]
        numerators = {k: [-c for c in v] for k, v in numerators.items()}
    return TransferFunctions(numerators=numerators, denominator=den, roads=tuple(net.roads), unbounded=unbounded)


def denominator_names(n: int) -> list[str]:
    """Names of the denominator coefficients in generated code: ``d0 .. dn``."""
    return [f"d{k}" for k in range(n + 1)]


def numerator_label(name: str, road: str, roads: tuple) -> str:
    """Code name of a response's numerator from one road: the response name alone for
    a one-road model, ``<response>__<road>`` otherwise."""
    return name if len(roads) == 1 else f"{name}__{road}"


def numerator_names(tf: TransferFunctions) -> list[tuple[tuple[str, str], list[str]]]:
    """Per ``(response, road)``, the names of its numerator coefficients:
    ``<label>_n<k>``."""
    return [
        (key, [f"{numerator_label(*key, tf.roads)}_n{k}" for k in range(len(c))])
        for key, c in tf.numerators.items()
    ]
