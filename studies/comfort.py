"""Ride comfort by ISO 2631-1:1997: the ``Wk`` frequency weighting as a state-space cascade.

ISO 2631-1 judges whole-body vertical vibration by the rms of the acceleration
filtered by ``Wk`` (Annex A, Table A.2), band limiting included.  With ``s`` in rad/s
and ``w_i = 2 pi f_i`` (DESIGN.md):

* high-pass, 2nd-order Butterworth at ``f1 = 0.4`` Hz: ``s^2 / (s^2 + sqrt(2) w1 s + w1^2)``;
* low-pass, 2nd-order Butterworth at ``f2 = 100`` Hz: ``w2^2 / (s^2 + sqrt(2) w2 s + w2^2)``;
* acceleration-velocity transition, ``f3 = f4 = 12.5`` Hz, ``Q4 = 0.63``:
  ``(1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2)``;
* upward step, ``f5 = 2.37`` Hz, ``Q5 = 0.91``, ``f6 = 3.35`` Hz, ``Q6 = 0.91``:
  ``(f5 / f6)^2 (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2)``.

``Wk`` is their product, of degree 5 over 8: strictly proper, so a white-noise road,
whose velocity reaches the sprung acceleration only through the springs and dampers,
gives a finite weighted mean square.  :func:`wk_state_space` realises the product as
a cascade of the four sections (8 states, no feedthrough); a simulator integrates it
along the car (:mod:`studies.simulator`), and :func:`weighted_mean_square` gives the
weighted mean square of any linear car from the Lyapunov equation of the car and the
cascade together.  :func:`linear_weighted_acceleration` is that number for the
thesis's linear model (the passive representation of section 2.4): the one place that
will read the closed form ``weighted_acceleration`` of
:func:`generated.quarter_car.mean_square` once it is generated.

>>> print(" ".join(f"{abs(wk_response(f)):.3f}" for f in (0.5, 1.0, 6.3)))
0.418 0.482 1.054
"""
from __future__ import annotations

import math

import numpy as np
import scipy.linalg

from generated.quarter_car import mean_square

__all__ = [
    "WK",
    "wk_sections",
    "wk_response",
    "wk_state_space",
    "augmented_with_wk",
    "weighted_mean_square",
    "linear_state_space",
    "linear_weighted_acceleration",
]

#: ISO 2631-1:1997 Table A.2, ``Wk``: corner frequencies (Hz) and quality factors.
WK = {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "Q4": 0.63, "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91}


def wk_sections(wk=WK):
    """The four sections of ``Wk`` as ``(numerator, denominator)`` coefficient lists in
    descending powers of ``s`` (rad/s), denominators monic: high-pass, upward step,
    acceleration-velocity transition, low-pass (the order of the cascade).

    Returns
    -------
    list of (ndarray, ndarray)
        Each numerator of length 3 (zeros padded in front), each denominator
        ``[1, a1, a0]``.
    """
    w = {k: 2.0 * math.pi * v for k, v in wk.items() if k.startswith("f")}
    root2 = math.sqrt(2.0)
    high = ([1.0, 0.0, 0.0], [1.0, root2 * w["f1"], w["f1"] ** 2])
    low = ([0.0, 0.0, w["f2"] ** 2], [1.0, root2 * w["f2"], w["f2"] ** 2])
    # (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2), scaled to a monic denominator
    transition = ([0.0, w["f4"] ** 2 / w["f3"], w["f4"] ** 2], [1.0, w["f4"] / wk["Q4"], w["f4"] ** 2])
    # (f5/f6)^2 (w6/w5)^2 = 1: the step is the ratio of the two monic quadratics
    step = ([1.0, w["f5"] / wk["Q5"], w["f5"] ** 2], [1.0, w["f6"] / wk["Q6"], w["f6"] ** 2])
    return [tuple(np.array(c, dtype=float) for c in section) for section in (high, step, transition, low)]


def wk_response(f_hz, wk=WK):
    """``Wk(j 2 pi f)``, complex, written from the ISO formulas term by term.

    Parameters
    ----------
    f_hz : array_like
        Frequency, Hz.

    Returns
    -------
    ndarray
        The complex weighting (dimensionless); ``abs()`` is the weighting factor of
        ISO 2631-1 Table 3.

    Examples
    --------
    >>> print(f"{abs(wk_response(4.0)):.3f}")
    0.967
    """
    s = 2j * math.pi * np.asarray(f_hz, dtype=float)
    w = {k: 2.0 * math.pi * v for k, v in wk.items() if k.startswith("f")}
    high = s**2 / (s**2 + math.sqrt(2.0) * w["f1"] * s + w["f1"] ** 2)
    low = w["f2"] ** 2 / (s**2 + math.sqrt(2.0) * w["f2"] * s + w["f2"] ** 2)
    transition = (1.0 + s / w["f3"]) / (1.0 + s / (wk["Q4"] * w["f4"]) + s**2 / w["f4"] ** 2)
    step = ((wk["f5"] / wk["f6"]) ** 2 * (1.0 + s / (wk["Q5"] * w["f5"]) + s**2 / w["f5"] ** 2)
            / (1.0 + s / (wk["Q6"] * w["f6"]) + s**2 / w["f6"] ** 2))
    return high * low * transition * step


def _biquad(numerator, denominator):
    """``(b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0)`` with states ``[w0 q, dq/dt]``
    (``a0 = w0^2``), so that every entry is of the order of ``w0``."""
    b2, b1, b0 = numerator
    _, a1, a0 = denominator
    w0 = math.sqrt(a0)
    a = np.array([[0.0, w0], [-w0, -a1]])
    b = np.array([0.0, 1.0])
    c = np.array([(b0 - b2 * a0) / w0, b1 - b2 * a1])
    return a, b, c, float(b2)


def wk_state_space(wk=WK):
    """``Wk`` as one state-space system ``dz/dt = Aw z + Bw u``, ``y = Cw z + Dw u``.

    The series connection of the four :func:`wk_sections`: section ``k`` feeds
    ``C_k z_k + D_k u_k`` into section ``k + 1``.

    Returns
    -------
    (ndarray, ndarray, ndarray, float)
        ``Aw`` (8, 8) in 1/s, ``Bw`` (8,), ``Cw`` (8,), ``Dw`` (0: the low-pass
        section has no feedthrough).

    Examples
    --------
    >>> Aw, Bw, Cw, Dw = wk_state_space()
    >>> s = 2j * np.pi * 6.3
    >>> h = Cw @ np.linalg.solve(s * np.eye(8) - Aw, Bw) + Dw
    >>> print(f"{abs(h):.3f} {Dw}")
    1.054 0.0
    """
    a = np.zeros((0, 0))
    b = np.zeros(0)
    c = np.zeros(0)
    d = 1.0
    for numerator, denominator in wk_sections(wk):
        ak, bk, ck, dk = _biquad(numerator, denominator)
        n = a.shape[0]
        grown = np.zeros((n + 2, n + 2))
        grown[:n, :n] = a
        grown[n:, :n] = np.outer(bk, c)
        grown[n:, n:] = ak
        a, b = grown, np.concatenate([b, bk * d])
        c, d = np.concatenate([dk * c, ck]), dk * d
    return a, b, c, d


def augmented_with_wk(A, B, c, wk=WK):
    """A linear car with the ``Wk`` cascade driven by its output ``c x``.

    ``d/dt [x, z] = [[A, 0], [Bw c, Aw]] [x, z] + [B, 0] v``; the weighted output is
    ``[0, Cw] [x, z]`` (``c`` must have no feedthrough from ``v``, as the sprung
    acceleration has none).

    Returns
    -------
    (ndarray, ndarray, ndarray)
        The augmented ``A`` (n + 8, n + 8), ``B`` (n + 8,) and the weighted-output row.
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(-1)
    c = np.asarray(c, dtype=float).reshape(-1)
    aw, bw, cw, _ = wk_state_space(wk)
    n, m = A.shape[0], aw.shape[0]
    big = np.zeros((n + m, n + m))
    big[:n, :n] = A
    big[n:, :n] = np.outer(bw, c)
    big[n:, n:] = aw
    return big, np.concatenate([B, np.zeros(m)]), np.concatenate([np.zeros(n), cw])


def weighted_mean_square(A, B, c, S0=1.0, wk=WK):
    """``E[(Wk c x)^2]`` of ``dx/dt = A x + B v``, ``v`` white of two-sided density ``S0``.

    The Lyapunov equation of the car augmented by the cascade
    (:func:`augmented_with_wk`): ``A P + P A^T + 2 pi S0 B B^T = 0``, then
    ``E[y^2] = C_w P C_w^T``.

    Raises
    ------
    ValueError
        If the car is not asymptotically stable (an undamped mode: the integral diverges).
    """
    big, b, cw = augmented_with_wk(A, B, c, wk)
    if np.max(np.linalg.eigvals(np.atleast_2d(np.asarray(A, dtype=float))).real) >= 0.0:
        raise ValueError("the car is not asymptotically stable (A is not Hurwitz): the weighted mean square diverges")
    gram = scipy.linalg.solve_continuous_lyapunov(big, -2.0 * math.pi * S0 * np.outer(b, b))
    return float(cw @ gram @ cw)


def linear_state_space(ms, mu, ks, ku, coff, con, alpha):
    """The passive representation (3.6): ``A`` with state ``[x2 - x1, v2, x1 - x_in, v1]``,
    the road-velocity input ``B`` and the sprung-acceleration row ``c`` (``a = c x``).

    Returns
    -------
    (ndarray, ndarray, ndarray)
        ``A`` (4, 4) in SI units, ``B = [0, 0, -1, 0]``, ``c = A[1]``.
    """
    dc = con - coff
    A = np.array([
        [0.0, 1.0, 0.0, -1.0],
        [-ks / ms, -(coff + alpha * dc) / ms, 0.0, coff / ms],
        [0.0, 0.0, 0.0, 1.0],
        [ks / mu, coff / mu, -ku / mu, -((1.0 - alpha) * dc + coff) / mu],
    ])
    return A, np.array([0.0, 0.0, -1.0, 0.0]), A[1].copy()


def linear_weighted_acceleration(ms, mu, ks, ku, coff, con, alpha, S0=1.0):
    """ISO 2631-1 ``Wk``-weighted mean-square sprung acceleration of the linear model.

    The closed form of :func:`generated.quarter_car.mean_square` (its
    ``weighted_acceleration``: the passive representation of section 2.4 in series
    with Wk, integrated by the Routh recursion of the emitted coefficients).  The
    state-space cascade of this module, solved by :func:`weighted_mean_square`, is the
    independent check (:func:`cascade_weighted_acceleration`, and the tests).

    Parameters
    ----------
    ms, mu, ks, ku, coff, con, alpha : array_like
        As :func:`generated.quarter_car.mean_square` (SI units); broadcast together.
    S0 : float, optional
        Two-sided road-velocity density, m^2/s.

    Returns
    -------
    ndarray or float
        ``E[a_w^2]`` in m^2/s^4 (float for scalar input).

    Raises
    ------
    ValueError
        Bad input, named as :func:`generated.quarter_car.mean_square` names it.

    Examples
    --------
    Configuration B with the hybrid damper; weighting removes about half of the
    mean square (the body mode near 1.3 Hz is weighted about 0.49):

    >>> raw = float(mean_square(240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)["acceleration"])
    >>> weighted = linear_weighted_acceleration(240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)
    >>> 0.2 < weighted / raw < 0.8
    True
    """
    out = np.asarray(mean_square(ms, mu, ks, ku, coff, con, alpha, S0, responses=("weighted_acceleration",))
                     ["weighted_acceleration"], dtype=float)
    return float(out) if out.ndim == 0 else out


def cascade_weighted_acceleration(ms, mu, ks, ku, coff, con, alpha, S0=1.0):
    """The same as :func:`linear_weighted_acceleration`, by the Lyapunov equation of the
    car in series with this module's Wk cascade (one solve per point): the numeric
    cross-check of the closed form."""
    mean_square(ms, mu, ks, ku, coff, con, alpha, S0)  # validates every argument, by name
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (ms, mu, ks, ku, coff, con, alpha)))
    out = np.empty(arrays[0].shape)
    for index in np.ndindex(out.shape):
        A, B, c = linear_state_space(*(float(a[index]) for a in arrays))
        out[index] = weighted_mean_square(A, B, c, S0)
    return float(out) if out.ndim == 0 else out
