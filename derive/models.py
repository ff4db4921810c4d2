"""Quarter-car model: force balances -> state space (A, B) -> output maps (C, D).

The model is written once, as physics: two bodies (sprung mass ``ms`` at ``x_s``,
unsprung mass ``mu`` at ``x_u``), a road point ``x_r`` and the inertial reference,
joined by linear springs and dampers.  The semiactive damper uses the thesis's
passive representation (section 2.4, Fig 3.1, (5.19)-(5.20)):

* ``coff`` between the masses,
* ``alpha (con - coff)`` from the sprung mass to the inertial reference (skyhook),
* ``(1 - alpha)(con - coff)`` from the unsprung mass to the inertial reference
  (groundhook).

Passive is the substitution ``coff = con = cs`` (the hooked dampers vanish).

States (thesis (3.2)-(3.5)): ``z1 = x_s - x_u`` (suspension deflection, m),
``z2 = v_s`` (m/s), ``z3 = x_u - x_r`` (tire deflection, m), ``z4 = v_u`` (m/s).
Input: road velocity ``v_r`` (m/s).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .symbols import alpha, cgnd, coff, con, csky, ks, ku, ms, mu, switched

#: Points of the model.  "inertial" is the fixed reference in the sky.
SPRUNG, UNSPRUNG, ROAD, INERTIAL = "sprung", "unsprung", "road", "inertial"

_position = {
    SPRUNG: sp.Symbol("x_s", real=True),
    UNSPRUNG: sp.Symbol("x_u", real=True),
    ROAD: sp.Symbol("x_r", real=True),
    INERTIAL: sp.Integer(0),
}
_velocity = {
    SPRUNG: sp.Symbol("v_s", real=True),
    UNSPRUNG: sp.Symbol("v_u", real=True),
    ROAD: sp.Symbol("v_r", real=True),
    INERTIAL: sp.Integer(0),
}


@dataclass(frozen=True)
class Element:
    """A linear spring (``kind="spring"``, force ``k * stretch``) or damper
    (``kind="damper"``, force ``c * stretch rate``) between points ``a`` and ``b``."""

    name: str
    kind: str
    coefficient: sp.Expr
    a: str
    b: str

    def force_on(self, point: str) -> sp.Expr:
        """Force this element exerts on ``point`` (upward positive), N."""
        if point not in (self.a, self.b):
            return sp.Integer(0)
        other = self.b if point == self.a else self.a
        table = _position if self.kind == "spring" else _velocity
        return -self.coefficient * (table[point] - table[other])


#: Fig 3.1(b) / (5.19)-(5.20): the quarter car with the passive representation.
ELEMENTS = (
    Element("suspension spring", "spring", ks, SPRUNG, UNSPRUNG),
    Element("off-state damper", "damper", coff, SPRUNG, UNSPRUNG),
    Element("skyhook damper", "damper", alpha * (con - coff), SPRUNG, INERTIAL),
    Element("groundhook damper", "damper", (1 - alpha) * (con - coff), UNSPRUNG, INERTIAL),
    Element("tire spring", "spring", ku, UNSPRUNG, ROAD),
)

MASSES = {SPRUNG: ms, UNSPRUNG: mu}

#: The element values of the passive representation, in the order an evaluator
#: computes them: the switched damping, its skyhooked share, and the rest (which is
#: the groundhooked share ``(1 - alpha)(con - coff)``).
ELEMENT_DAMPING = ((switched, con - coff), (csky, alpha * switched), (cgnd, switched - csky))

#: The quantities the transfer-function coefficients are polynomials in, once the
#: dampers are written as element values (:func:`in_elements`).
ELEMENT_PARAMETERS = (ms, mu, ks, ku, coff, csky, cgnd)


def in_elements(expr: sp.Expr) -> sp.Expr:
    """``expr``, a polynomial in the car parameters, as a polynomial in
    :data:`ELEMENT_PARAMETERS` (the dampers' element values instead of ``con`` and
    ``alpha``).

    Every coefficient of the quarter car comes out with nonnegative coefficients this
    way: the force balances add the elements' forces, so products of element values
    never cancel.  The result is checked by substituting the element values back.
    """
    total = csky + cgnd
    out = sp.expand(sp.cancel(sp.together(expr.subs({con: coff + total, alpha: csky / total}))))
    if not out.is_polynomial(*ELEMENT_PARAMETERS) or out.free_symbols - set(ELEMENT_PARAMETERS):
        raise RuntimeError(f"{expr} is not a polynomial in the element values")
    back = out.xreplace({csky: alpha * (con - coff), cgnd: (1 - alpha) * (con - coff)})
    if sp.expand(back - expr) != 0:
        raise RuntimeError(f"{expr}: the element form does not substitute back")
    return out

#: Response name -> (description, SI unit of the response, thesis label).
RESPONSES = {
    "acceleration": ("sprung-mass acceleration", "m/s^2", r"\ddot{x}_2"),
    "suspension": ("suspension deflection x2 - x1", "m", r"x_2 - x_1"),
    "tire": ("tire deflection x1 - x_in", "m", r"x_1 - x_{in}"),
    "sprung_velocity": ("sprung-mass velocity", "m/s", r"\dot{x}_2"),
    "unsprung_velocity": ("unsprung-mass velocity", "m/s", r"\dot{x}_1"),
    "unsprung_acceleration": ("unsprung-mass acceleration", "m/s^2", r"\ddot{x}_1"),
}


def force_balances() -> dict[str, sp.Expr]:
    """Newton's second law per body: ``m a = sum of element forces`` (thesis (5.19),
    (5.20)); returns the acceleration of each body as an expression in the point
    positions and velocities."""
    return {
        body: sp.expand(sum(e.force_on(body) for e in ELEMENTS) / mass)
        for body, mass in MASSES.items()
    }


@dataclass(frozen=True)
class StateSpace:
    """``dz/dt = A z + B v_r``, ``y = C z + D v_r`` for each response."""

    A: sp.Matrix
    B: sp.Matrix
    C: dict[str, sp.Matrix]
    D: dict[str, sp.Expr]
    states: tuple[sp.Symbol, ...]


def state_space() -> StateSpace:
    """Derive (3.6) and the six output maps from :func:`force_balances`."""
    z = sp.symbols("z1:5", real=True)
    x_s, x_u, x_r = (_position[p] for p in (SPRUNG, UNSPRUNG, ROAD))
    v_s, v_u, v_r = (_velocity[p] for p in (SPRUNG, UNSPRUNG, ROAD))
    to_states = {x_s: z[0] + z[2] + x_r, x_u: z[2] + x_r, v_s: z[1], v_u: z[3]}
    acc = {body: sp.expand(expr.subs(to_states)) for body, expr in force_balances().items()}
    for body, expr in acc.items():
        # the forces depend on relative displacements only, so x_r must drop out
        if expr.has(x_r):
            raise RuntimeError(f"road displacement left in the {body} force balance")
    zdot = [z[1] - z[3], acc[SPRUNG], z[3] - v_r, acc[UNSPRUNG]]
    A = sp.Matrix(4, 4, lambda i, j: sp.expand(sp.diff(zdot[i], z[j])))
    B = sp.Matrix(4, 1, lambda i, _: sp.diff(zdot[i], v_r))
    residual = sp.expand(sp.Matrix(zdot) - A * sp.Matrix(z) - B * v_r)
    if residual != sp.zeros(4, 1):
        raise RuntimeError("state equations are not linear in the states and input")

    def row(expr: sp.Expr) -> tuple[sp.Matrix, sp.Expr]:
        return sp.Matrix([[sp.diff(expr, zj) for zj in z]]), sp.diff(expr, v_r)

    outputs = {
        "acceleration": acc[SPRUNG],
        "suspension": z[0],
        "tire": z[2],
        "sprung_velocity": z[1],
        "unsprung_velocity": z[3],
        "unsprung_acceleration": acc[UNSPRUNG],
    }
    C, D = {}, {}
    for name, expr in outputs.items():
        C[name], D[name] = row(expr)
    return StateSpace(A=A, B=B, C=C, D=D, states=tuple(z))
