"""The thesis's short printed formulas, typed as NumPy functions, for comparison only.

The reproduction table compares the engine with what the thesis printed.  The
numbers are quoted in :mod:`studies.claims_quarter_car`; the formulas are here,
typed symbol for symbol from the thesis (a transcription of its own, independent of
``derive/printed.py``, which studies may not import).  Nothing here is used to
compute an engine value: each function is what the thesis *says*, and the
reproduction records measure how far the engine is from it.

SI units: masses kg, stiffnesses N/m, damping N s/m, ``omega`` rad/s.  ``ku`` is the
thesis's ``Kt`` / ``KU`` (tire stiffness).
"""
from __future__ import annotations

import math

import numpy as np


def comfort_index_2_16(ms, mu, ks, ku, cs):
    """(2.16): ``integral |x2''/x_in'|^2 dw = pi (Cs^2 Kt + Ks^2 (Ms + Mu)) / (Cs Ms^2)``, 1/s^3."""
    return math.pi * (cs**2 * ku + ks**2 * (ms + mu)) / (cs * ms**2)


def comfort_cs_2_5(ms, mu, ks, ku):
    """Section 2.5 below (2.16): ``Cs = Ks sqrt((Ms + Mu) / Kt)``, N s/m."""
    return ks * np.sqrt((ms + mu) / ku)


def d_sa(ms, mu, ks, ku, coff, con, alpha):
    """Coefficients ``d_sa0 .. d_sa4`` of ``D_SA(s)`` below (3.8), ascending powers."""
    dc = con - coff
    return [
        ks * ku,
        ks * dc + ku * (coff + alpha * dc),
        ks * (ms + mu) + ku * ms + coff * dc + alpha * (1 - alpha) * dc**2,
        ms * (coff + (1 - alpha) * dc) + mu * (coff + alpha * dc),
        ms * mu,
    ]


def numerators_3_8_to_3_10(ms, mu, ks, ku, coff, con, alpha):
    """Numerators of (3.8) acceleration, (3.9) suspension, (3.10) tire, ascending powers
    of ``s`` (per m/s of road velocity)."""
    dc = con - coff
    return {
        "acceleration": [0.0 * ms, ku * ks, ku * coff],
        "suspension": [-ku * alpha * dc, -ku * ms],
        "tire": [
            -(dc * ks),
            -(ks * (ms + mu) + coff * dc + alpha * (1 - alpha) * dc**2),
            -(ms * (1 - alpha) * dc + mu * alpha * dc + coff * (ms + mu)),
            -(ms * mu),
        ],
    }


def transfer_3_8_to_3_10(response, omega, ms, mu, ks, ku, coff, con, alpha):
    """(3.8)-(3.10) at ``s = j omega``: ``H(j omega)`` for ``acceleration`` (1/s),
    ``suspension`` and ``tire`` (s)."""
    s = 1j * np.asarray(omega, dtype=float)
    num = numerators_3_8_to_3_10(ms, mu, ks, ku, coff, con, alpha)[response]
    den = d_sa(ms, mu, ks, ku, coff, con, alpha)
    return np.polyval(num[::-1], s) / np.polyval(den[::-1], s)


def quartic_integral_3_11(a, b):
    """(3.11): integral over the real line of ``|(a3 s^3+..+a0)/(b4 s^4+..+b0)|^2``.

    ``a = (a0, a1, a2, a3)`` and ``b = (b0, ..., b4)``, ascending.
    """
    a0, a1, a2, a3 = a
    b0, b1, b2, b3, b4 = b
    den = b0 * b4 * (-b1 * b2 * b3 + b0 * b3**2 + b1**2 * b4)
    first = a3**2 * b0 * (-b1 * b2 + b0 * b3) + 2 * a1 * a3 * b0 * b1 * b4
    second = b4 * (-a2**2 * b0 * b1 - a1**2 * b0 * b3 + 2 * a0 * a2 * b0 * b3 - a0**2 * b2 * b3 + a0**2 * b1 * b4)
    return math.pi * (first + second) / den


def spectral_integral_5_16(a, b):
    """(5.16): integral of ``T(w) = (a1 w^6 + a2 w^4 + a3 w^2 + a4) /
    ((w^4 - b2 w^2 + b4)^2 + (b1 w^3 - b3 w)^2)``; ``a = (a1..a4)``, ``b = (b1..b4)``."""
    a1, a2, a3, a4 = a
    b1, b2, b3, b4 = b
    return math.pi * (a1 * b4 * (b2 * b3 - b1 * b4) + a2 * (b3 * b4) + a3 * (b1 * b4) + a4 * (b1 * b2 - b3)) / (
        b4 * (-b1**2 * b4 - b3**2 + b1 * b2 * b3))


def table_5_2(ms, mu, ks, ku):
    """Table 5.2's closed forms: the passive ``Cs`` (N s/m) minimising each index
    (``inf`` for the suspension index)."""
    M, U, K, T = ms, mu, ks, ku
    return {
        "acceleration": K * math.sqrt((M + U) / T),
        "suspension": math.inf,
        "tire": math.sqrt((T**2 * M**2 * U - 2 * K * T * M * U * (M + U) + K**2 * (M + U) ** 3) / (T * (M + U) ** 2)),
        "sprung_velocity": math.sqrt(K * (T * M**2 + K * (M + U) ** 2) / (T * (M + U))),
        "unsprung_velocity": math.sqrt((K**2 * (M + U) ** 2 + T * M * (T * M - K * (M + 2 * U))) / (T * (M + U))),
        "unsprung_acceleration": math.sqrt((K**2 * U * (M + U) + T**2 * M**2 - 2 * K * T * M * U) / (T * U)),
    }


def weighted_5_3_2(ms, mu, ks, ku, beta):
    """Section 5.3.2's weighted optima (N s/m): ``beta`` weights the second index of each
    pair, ``(1 - beta)`` the first.

    ``tire_suspension``: ``(1-beta)|tire|^2 + beta|suspension|^2``;
    ``unsprung_sprung_acceleration``: ``(1-beta)|x1''|^2 + beta|x2''|^2``;
    ``unsprung_sprung_velocity``: ``(1-beta)|x1'|^2 + beta|x2'|^2``.
    """
    M, U, K, T, b = ms, mu, ks, ku, beta
    return {
        "tire_suspension": math.sqrt(
            (T**2 * M**2 * (U + M * b) + K**2 * (M + U) ** 3 * (1 - b) - 2 * K * T * M * U * (M + U) * (1 - b))
            / (T * (M + U) ** 2 * (1 - b))),
        "unsprung_sprung_acceleration": math.sqrt(
            (K**2 * U * (M + U) + T**2 * M**2 * (1 - b) - 2 * K * T * M * U * (1 - b)) / (T * U)),
        "unsprung_sprung_velocity": math.sqrt(
            b * K * (T * M**2 + K * (M + U) ** 2) / (T * (M + U))
            + (1 - b) * (K**2 * (M + U) ** 2 + T * M * (T * M - K * (M + 2 * U))) / (T * (M + U))),
    }


def appendix1_acceleration(ms, mu, ks, ku, coff, con, alpha, S0=1.0):
    """Appendix 1, the second expression (the sprung-mass acceleration, labelled
    ``E[x_2^2]`` in the transcription), as printed; ``conoff = con - coff``."""
    conoff, a = con - coff, alpha
    numerator = ku**2 * math.pi * S0 * (
        coff**2 * conoff * ks + coff**3 * ku + coff * ks**2 * ms + conoff * ks**2 * ms + coff * ks**2 * mu
        + coff**2 * conoff * ku * a - conoff * ks**2 * ms * a + conoff * ks**2 * mu * a)
    denominator = (
        coff**2 * conoff**2 * ks * ms + coff * conoff**3 * ks * ms + coff**3 * conoff * ku * ms
        + coff**2 * conoff**2 * ku * ms + coff * conoff * ks**2 * ms**2 + conoff**2 * ks**2 * ms**2
        + coff**2 * ku**2 * ms**2 + coff * conoff * ku**2 * ms**2
        + coff**2 * conoff**2 * ks * mu + coff**3 * conoff * ku * mu + 2 * coff * conoff * ks**2 * ms * mu
        - 2 * coff * conoff * ks * ku * ms * mu
        + coff * conoff * ks**2 * mu**2 + conoff**4 * ks * ms * a + coff**2 * conoff**2 * ku * ms * a
        + 2 * coff * conoff**3 * ku * ms * a
        - conoff**2 * ks**2 * ms**2 * a + 2 * coff * conoff * ks * ku * ms**2 * a + 2 * conoff**2 * ks * ku * ms**2 * a
        + conoff**2 * ku**2 * ms**2 * a
        + 2 * coff * conoff**3 * ks * mu * a + 3 * coff**2 * conoff**2 * ku * mu * a + 2 * coff * conoff * ks * ku * ms * mu * a
        - 2 * conoff**2 * ks * ku * ms * mu * a + conoff**2 * ks**2 * mu**2 * a - coff * conoff**3 * ks * ms * a**2
        - 2 * conoff**4 * ks * ms * a**2
        - coff**2 * conoff**2 * ku * ms * a**2 - 2 * coff * conoff**3 * ku * ms * a**2 + conoff**4 * ku * ms * a**2
        - 2 * conoff**2 * ks * ku * ms**2 * a**2
        - conoff**2 * ku**2 * ms**2 * a**2 - coff * conoff**3 * ks * mu * a**2 + conoff**4 * ks * mu * a**2
        - coff**2 * conoff**2 * ku * mu * a**2
        + 3 * coff * conoff**3 * ku * mu * a**2 + 2 * conoff**2 * ks * ku * ms * mu * a**2 + conoff**4 * ks * ms * a**3
        - 2 * conoff**4 * ku * ms * a**3
        - conoff**4 * ks * mu * a**3 - 2 * coff * conoff**3 * ku * mu * a**3 + conoff**4 * ku * mu * a**3
        + conoff**4 * ku * ms * a**4 - conoff**4 * ku * mu * a**4)
    return numerator / denominator
