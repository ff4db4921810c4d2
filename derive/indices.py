"""Mean-square responses to a white-noise road velocity, and their dimensionless forms.

``E[y^2] = S0 * integral |H_y(jw)|^2 dw`` (thesis (3.1)), with ``S0`` the two-sided
spectral density of the road velocity (m^2/s per rad/s) and ``H_y`` from
:mod:`derive.transfer`; the integral is the closed form of :mod:`derive.h2`.

Dimensionless forms (3.20)-(3.22) use ``rm = mu/ms``, ``rk = ku/ks``,
``zeta = c / (2 sqrt(ks ms))`` and ``omega_u = sqrt(ku/mu)``: the comfort index is
scaled by ``pi S0 omega_u^3`` and the deflections by ``pi S0 / omega_u``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import h2, models, transfer
from .symbols import S0, coff, con, ks, ku, ms, mu, omega_u, rk, rm, zeta_off, zeta_on

#: Responses with a dimensionless form in the thesis, and the power of omega_u that
#: scales ``E[y^2] / (pi S0)`` to a pure number ((3.20)-(3.22)).
DIMENSIONLESS_SCALE = {"acceleration": -3, "suspension": 1, "tire": 1}

#: The car in dimensionless units: ms = 1 and omega_u = 1 (so mu = ku = rm,
#: ks = rm/rk, and c = 2 zeta sqrt(ks ms)).  The mean squares of this car, over pi,
#: are the left-hand sides of (3.20)-(3.22) squared; :func:`dimensionless_forms`
#: proves it by substitution into the general closed forms.
UNIT_CAR = {
    ms: sp.Integer(1),
    mu: rm,
    ku: rm,
    ks: rm / rk,
    coff: 2 * zeta_off * sp.sqrt(rm / rk),
    con: 2 * zeta_on * sp.sqrt(rm / rk),
}


@dataclass(frozen=True)
class QuarterCarDerivation:
    """Everything derived for the quarter car, in one place."""

    state_space: models.StateSpace
    transfer: transfer.TransferFunctions
    mean_squares: dict[str, sp.Expr]  #: E[y^2], with S0, as numerator/denominator


@lru_cache(maxsize=None)
def quarter_car() -> QuarterCarDerivation:
    """Derive the six mean squares from the force balances."""
    ss = models.state_space()
    tf = transfer.transfer_functions(ss)
    n = len(tf.denominator) - 1
    formula = h2.residue_integral(n)
    mean_squares = {}
    for name, num in tf.numerators.items():
        integral = h2.substitute(formula, n, num, tf.denominator)
        mean_squares[name] = S0 * sp.factor(sp.cancel(integral))
    return QuarterCarDerivation(state_space=ss, transfer=tf, mean_squares=mean_squares)


def dimensionless(name: str, expr: sp.Expr) -> sp.Expr:
    """``E[y^2] omega_u^k / (pi S0)`` in ``rm, rk, zeta_off, zeta_on, alpha``.

    Substitutes ``mu = rm ms``, ``ku = rk ks``, ``c = 2 zeta sqrt(ks ms)`` into the
    dimensional closed form; the result must not depend on ``ms`` or ``ks``.
    """
    k = DIMENSIONLESS_SCALE[name]
    scale = sp.sqrt(ku / mu) ** k / (sp.pi * S0)
    sub = {
        mu: rm * ms,
        ku: rk * ks,
        coff: 2 * zeta_off * sp.sqrt(ks * ms),
        con: 2 * zeta_on * sp.sqrt(ks * ms),
    }
    out = sp.factor(sp.cancel(sp.powsimp((expr * scale).subs(sub), force=True)))
    leftover = out.free_symbols & {ms, ks, S0, omega_u}
    if leftover:
        raise RuntimeError(f"{name}: dimensionless form still depends on {leftover}")
    return out


@lru_cache(maxsize=None)
def dimensionless_forms() -> dict[str, sp.Expr]:
    """Left-hand sides of (3.20)-(3.22), squared, for the three thesis responses."""
    derivation = quarter_car()
    return {name: dimensionless(name, derivation.mean_squares[name]) for name in DIMENSIONLESS_SCALE}


@lru_cache(maxsize=None)
def unit_car_transfer() -> transfer.TransferFunctions:
    """Transfer-function coefficients of the unit car (:data:`UNIT_CAR`)."""
    tf = quarter_car().transfer
    return transfer.TransferFunctions(
        numerators={k: [sp.factor(c.subs(UNIT_CAR)) for c in v] for k, v in tf.numerators.items()},
        denominator=[sp.factor(c.subs(UNIT_CAR)) for c in tf.denominator],
    )
