"""The responses a model asks for and the weightings that filter them: the response
kinds (acceleration, velocity, deflection, displacement, force of an element, and a
response through a rational weighting) and ISO 2631-1's ``Wk``.

Part of the model-file vocabulary: model files import these names from
:mod:`derive.vocabulary`, which re-exports them; units and conventions are that
module's.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp


# --- responses ----------------------------------------------------------------

@dataclass(frozen=True)
class Response:
    """Base of every response kind.  ``description`` and ``label`` (LaTeX) default
    from the kind; ``source`` names where a formula for it is printed."""

    description: str = ""
    label: str = ""
    source: str = ""


@dataclass(frozen=True)
class Acceleration(Response):
    """Vertical acceleration of a point (m/s^2) or angular acceleration of a rigid
    body's pitch or roll (rad/s^2)."""

    point: str = ""


@dataclass(frozen=True)
class Velocity(Response):
    """Vertical velocity of a point (m/s) or angular velocity of a pitch or roll
    (rad/s)."""

    point: str = ""


@dataclass(frozen=True)
class Deflection(Response):
    """Relative displacement ``height(a) - height(b)`` (m)."""

    a: str = ""
    b: str = ""


@dataclass(frozen=True)
class Displacement(Response):
    """Absolute height of a point (m) or angle of a pitch or roll (rad), from static
    equilibrium.  Only meaningful where the states carry absolute positions (a basis
    with road displacements as inputs); under random-walk roads it is not
    stationary."""

    point: str = ""


@dataclass(frozen=True)
class Force(Response):
    """Force (N) of an element, tension positive (the force that pulls its first
    point down): ``k stretch`` for a spring, ``c d(stretch)/dt`` for a damper."""

    element: str = ""


@dataclass(frozen=True)
class Weighted(Response):
    """A response filtered by a rational weighting in series (e.g. ISO 2631-1 Wk)."""

    base: Response | None = None
    weighting: object = None


RESPONSE_KINDS = {
    "acceleration": Acceleration,
    "velocity": Velocity,
    "deflection": Deflection,
    "displacement": Displacement,
    "force": Force,
    "weighted": Weighted,
}


def acceleration(point, description="", label="", source="") -> Acceleration:
    """Acceleration of ``point`` (or of a rigid body's ``.pitch`` / ``.roll``)."""
    return Acceleration(description, label, source, point)


def velocity(point, description="", label="", source="") -> Velocity:
    """Velocity of ``point`` (or of a rigid body's ``.pitch`` / ``.roll``)."""
    return Velocity(description, label, source, point)


def deflection(a, b, description="", label="", source="") -> Deflection:
    """``height(a) - height(b)``, m."""
    return Deflection(description, label, source, a, b)


def displacement(point, description="", label="", source="") -> Displacement:
    """Absolute height (or angle) of ``point`` from static equilibrium."""
    return Displacement(description, label, source, point)


def force(element, description="", label="", source="") -> Force:
    """Force of the element named ``element`` (N, tension positive)."""
    return Force(description, label, source, element)


def weighted(base, weighting, description="", label="", source="") -> Weighted:
    """``base`` filtered by ``weighting`` (a :class:`Weighting`)."""
    return Weighted(description, label, source, base, weighting)


# --- weightings ---------------------------------------------------------------

@dataclass(frozen=True)
class Weighting:
    """A rational filter ``W(s) = N(s) / D(s)`` with exact coefficients (ascending in
    ``s``, ``s`` in rad/s), strictly proper or proper, with a Hurwitz ``D``."""

    name: str
    numerator: tuple
    denominator: tuple
    description: str
    source: str

    def rational(self, s: sp.Symbol) -> sp.Expr:
        num = sum(c * s**k for k, c in enumerate(self.numerator))
        den = sum(c * s**k for k, c in enumerate(self.denominator))
        return num / den


def _ascending(expr: sp.Expr, s: sp.Symbol) -> tuple:
    poly = sp.Poly(sp.expand(expr), s)
    return tuple(sp.nsimplify(c) if c.is_Rational else c for c in reversed(poly.all_coeffs()))


def iso_2631_wk() -> Weighting:
    """ISO 2631-1:1997 frequency weighting ``Wk`` (vertical whole-body vibration),
    band limiting included (Annex A): the product of

    * high-pass, 2nd-order Butterworth at f1 = 0.4 Hz: ``s^2 / (s^2 + sqrt2 w1 s + w1^2)``;
    * low-pass, 2nd-order Butterworth at f2 = 100 Hz: ``w2^2 / (s^2 + sqrt2 w2 s + w2^2)``;
    * acceleration-velocity transition, f3 = f4 = 12.5 Hz, Q4 = 0.63:
      ``(1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)``;
    * upward step, f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91, with gain
      ``(f5/f6)^2``: ``(1 + s/(Q5 w5) + s^2/w5^2) / (1 + s/(Q6 w6) + s^2/w6^2) (w5/w6)^2``;

    with ``w_i = 2 pi f_i``.  Its magnitude is 0.418 at 0.5 Hz, 0.482 at 1 Hz and
    1.054 at 6.3 Hz (the standard's Table 3, checked by the tests)."""
    s = sp.Symbol("s")
    f1, f2, f3, f4, f5, f6 = (sp.Rational(x) for x in ("0.4", "100", "12.5", "12.5", "2.37", "3.35"))
    q4, q5, q6 = sp.Rational("0.63"), sp.Rational("0.91"), sp.Rational("0.91")
    w1, w2, w3, w4, w5, w6 = (2 * sp.pi * f for f in (f1, f2, f3, f4, f5, f6))
    high = s**2 / (s**2 + sp.sqrt(2) * w1 * s + w1**2)
    low = w2**2 / (s**2 + sp.sqrt(2) * w2 * s + w2**2)
    transition = (1 + s / w3) / (1 + s / (q4 * w4) + s**2 / w4**2)
    step = (1 + s / (q5 * w5) + s**2 / w5**2) / (1 + s / (q6 * w6) + s**2 / w6**2) * (w5 / w6) ** 2
    num, den = sp.fraction(sp.cancel(sp.together(high * low * transition * step)))
    lead = sp.Poly(den, s).LC()
    return Weighting(
        "ISO_2631_WK",
        _ascending(sp.expand(num / lead), s),
        _ascending(sp.expand(den / lead), s),
        "ISO 2631-1:1997 Wk, vertical whole-body vibration, band-limited 0.4-100 Hz",
        "ISO 2631-1:1997, Annex A",
    )


ISO_2631_WK = iso_2631_wk()
