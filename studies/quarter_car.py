"""Quarter-car studies: transmissibilities, frequency responses, trade-offs, contour maps.

Numeric use of :mod:`generated.quarter_car` (never :mod:`derive`) to rebuild the
quarter-car figures of the thesis that need only frequency responses and mean
squares:

* chapter 2, Figs 2.3, 2.5, 2.9, 2.11, 2.12: displacement transmissibilities
  ``x2/x_in`` (sprung mass) and ``x1/x_in`` (unsprung mass) of the Table 2.1 car
  with a passive damper and the *ideal* skyhook, groundhook and hybrid dampers
  (Figs 2.4, 2.8, 2.10: the damper between the masses fully off, ``coff = 0``);
  the text does not give the damping ratios of Figs 2.3, 2.5, 2.9, so they are drawn
  at ``zeta = 0.1, 0.3, 0.5, 1``; Figs 2.11 and 2.12 use the stated 0.3;
* chapter 3, Figs 3.2-3.4: frequency responses from road velocity to sprung
  acceleration, suspension deflection and tire deflection of the Table 3.1 car at
  the damping levels A, B, C of section 3.3;
* chapter 3, Figs 3.5-3.8: trade-off curves between the dimensionless rms
  responses (3.20)-(3.22), and the section 3.4 comparison of passive and hybrid;
* section 5.3.3, Figs 5.2-5.4: the passive responses with the Table 5.2 optima;
* section 5.4, Figs 5.5-5.7: contour maps of ``log10`` of the three performance
  indices over ``zeta_off`` and ``zeta_on - zeta_off``;
* section 5.4.2, Figs 5.8-5.10: the effect of alpha at ``zeta_on = 0.55``,
  ``zeta_off = 0.05``, with the optimal alphas of :func:`generated.quarter_car.optimal_alpha`;
  and a figure the thesis does not have, ``optimal-alpha-map``: the optimal alpha of
  each index over the damping plane of Figs 5.5-5.7.

Conventions (DESIGN.md)
-----------------------
* SI units.  The road input is the road *velocity* ``v_in``, white noise of two-sided
  spectral density ``S0`` [m^2/s per rad/s]; ``E[y^2] = S0 * integral |H_y(w)|^2 dw``
  with ``w`` in rad/s (thesis (3.1)).  The contour maps use ``S0 = 1``, so they show the
  integrals themselves.
* Quarter car ``ms, mu`` [kg], ``ks, ku`` [N/m], ``coff, con`` [N*s/m], ``alpha`` [-]:
  ``coff`` between the masses, ``alpha*(con - coff)`` from the sprung mass to the sky,
  ``(1 - alpha)*(con - coff)`` from the unsprung mass to the sky (section 2.4).
  Passive: ``coff == con == cs``.  Skyhook ``alpha = 1``, groundhook ``alpha = 0``,
  hybrid ``alpha = 0.5``.  The chapter 2 ideal dampers are ``coff = 0`` with the
  hooked damping ``con``.
* Damping ratio (2.2), (3.17), (3.18): ``zeta = c / (2 sqrt(ks ms))``.
* Because both are driven by the same road, ``x2/x_in = (v2/jw)/(v_in/jw) = v2/v_in``:
  the chapter 2 displacement transmissibilities are the ``sprung_velocity`` and
  ``unsprung_velocity`` frequency responses.

Table 2.1 gives pounds and pounds per inch.  The 950 lb and 100 lb "weights" are masses
(1 lb = 0.45359237 kg exactly) and the stiffnesses are pound-force per inch
(1 lbf/in = 4.4482216152605 N / 0.0254 m = 175.126835 N/m), so :data:`TABLE_2_1` is
``ms = 430.9127515 kg``, ``mu = 45.359237 kg``, ``ks = 35025.367 N/m``,
``ku = 190012.616 N/m``:

>>> for key, value in TABLE_2_1.items():
...     print(f"{key} = {value:.3f}")
ms = 430.913
mu = 45.359
ks = 35025.367
ku = 190012.616

The figure builders of :func:`figures` take the output path (a ``.png``) and write it;
``python -m studies.figures`` builds them all, ``python -m studies.quarter_car`` prints
the Table 2.1 conversion and the section 3.4 ratios.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from generated.quarter_car import (
    dimensionless_rms,
    frequency_response,
    mean_square,
    optimal_alpha,
    optimal_passive_damping,
    transfer_coefficients,
)

from . import checks, figure_style, rounding

__all__ = [
    "LB_TO_KG",
    "LBF_PER_IN_TO_N_PER_M",
    "TABLE_2_1",
    "TABLE_3_1",
    "TABLE_5_1",
    "POLICIES",
    "CONFIGURATIONS",
    "MASS_RATIO",
    "STIFFNESS_RATIOS",
    "SEMIACTIVE_SPLIT",
    "damping_coefficient",
    "natural_frequencies",
    "ideal_damper",
    "transmissibility",
    "frequency_responses",
    "tradeoff_curves",
    "section_3_4_ratios",
    "contour_data",
    "table_5_2_dampers",
    "alpha_study",
    "optimal_alpha_map",
    "figures",
]

#: Kilograms per pound (avoirdupois; exact by definition).
LB_TO_KG = 0.45359237

#: Newtons per metre per pound-force per inch, exact: 1 lbf = 1 lb * 9.80665 m/s^2 =
#: 4.4482216152605 N and 1 in = 0.0254 m, so 175.126835246... N/m.
LBF_PER_IN_TO_N_PER_M = LB_TO_KG * 9.80665 / 0.0254

#: Table 2.1 car in SI units: masses kg, stiffnesses N/m (``ku`` is the thesis's ``Kt``).
TABLE_2_1 = {
    "ms": 950.0 * LB_TO_KG,
    "mu": 100.0 * LB_TO_KG,
    "ks": 200.0 * LBF_PER_IN_TO_N_PER_M,
    "ku": 1085.0 * LBF_PER_IN_TO_N_PER_M,
}

#: Table 3.1 car: masses kg, stiffnesses N/m.
TABLE_3_1 = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Table 5.1 is Table 3.1 (section 5.1 says so).
TABLE_5_1 = TABLE_3_1

#: Semiactive policy -> alpha (skyhook share); ``None`` for the passive damper.
POLICIES = {"passive": None, "groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}

#: Damping levels of section 3.3: passive ``cs`` and semiactive ``(coff, con)`` in
#: N*s/m as the thesis prints them, and the passive damping ratio ``zeta_s`` they stand
#: for (the printed coefficients round ``2 sqrt(ks ms) = 3919.18 N*s/m`` to 3920).
CONFIGURATIONS = {
    "A": {"zeta_s": 0.05, "cs": 196.0, "coff": 39.2, "con": 431.2},
    "B": {"zeta_s": 0.25, "cs": 980.0, "coff": 196.0, "con": 2156.0},
    "C": {"zeta_s": 1.00, "cs": 3920.0, "coff": 784.0, "con": 8624.0},
}

#: Mass ratio ``rm = mu/ms`` of chapter 3 (matches Table 3.1).
MASS_RATIO = 0.15

#: Stiffness ratios ``rk = ku/ks`` of Figs 3.5-3.7, one curve each.
STIFFNESS_RATIOS = (5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0)

#: ``(zeta_off, zeta_on) = (0.2 zeta_s, 2.2 zeta_s)`` for the semiactive dampers (3.3).
SEMIACTIVE_SPLIT = (0.2, 2.2)

#: Response labels of chapter 3 (response name -> axis label of its transfer function).
_RESPONSE_LABELS = {
    "acceleration": (r"$|\ddot{x}_2 / \dot{x}_{in}|$ (1/s)", "sprung-mass acceleration"),
    "suspension": (r"$|(x_2 - x_1) / \dot{x}_{in}|$ (s)", "suspension deflection"),
    "tire": (r"$|(x_1 - x_{in}) / \dot{x}_{in}|$ (s)", "tire deflection"),
}

#: Dimensionless rms labels, left-hand sides of (3.20)-(3.22).
_RMS_LABELS = {
    "acceleration": r"rms acceleration $(E[\ddot{x}_2^2] / \pi S_0 \omega_u^3)^{1/2}$ (-)",
    "suspension": r"rms suspension travel $(E[(x_2-x_1)^2]\,\omega_u / \pi S_0)^{1/2}$ (-)",
    "tire": r"rms tire deflection $(E[(x_1-x_{in})^2]\,\omega_u / \pi S_0)^{1/2}$ (-)",
}

#: Performance indices of section 5.4 (response name -> colour-bar label, title).
_INDEX_LABELS = {
    "acceleration": (
        r"$\log_{10}\int|\ddot{x}_2/\dot{x}_{in}|^2 d\omega$  (integral in 1/s$^3$)",
        "comfort index",
    ),
    "suspension": (
        r"$\log_{10}\int|(x_2-x_1)/\dot{x}_{in}|^2 d\omega$  (integral in s)",
        "suspension displacement index",
    ),
    "tire": (
        r"$\log_{10}\int|(x_1-x_{in})/\dot{x}_{in}|^2 d\omega$  (integral in s)",
        "road-holding quality index",
    ),
}

_SEMIACTIVE = ("groundhook", "hybrid", "skyhook")
_PANELS = ("passive", "groundhook", "hybrid", "skyhook")


def damping_coefficient(zeta, ms, ks):
    """Damping coefficient of a damping ratio, inverse of (2.2) / (3.17).

    Parameters
    ----------
    zeta : array_like
        Damping ratio of the sprung mass, dimensionless.
    ms : float
        Sprung mass, kg.
    ks : float
        Suspension stiffness, N/m.

    Returns
    -------
    ndarray
        ``c = 2 zeta sqrt(ks ms)``, N*s/m.

    Raises
    ------
    ValueError
        ``zeta`` negative or not finite, ``ms`` or ``ks`` not positive and finite (by
        name, as :mod:`generated.quarter_car` words it).
    TypeError
        An argument that is not a real number (``zeta``: or an array of them).

    Examples
    --------
    >>> print(f"{damping_coefficient(0.25, 240.0, 16000.0):.2f}")
    979.80
    """
    zeta = checks.nonnegative("zeta", zeta)
    ms = float(checks.positive("ms", checks.scalar("ms", ms)))
    ks = float(checks.positive("ks", checks.scalar("ks", ks)))
    return 2.0 * zeta * (math.sqrt(ks) * math.sqrt(ms))  # not sqrt(ks ms): no overflow


def natural_frequencies(ms, mu, ks, ku):
    """Undamped natural frequencies of the quarter car, coupled and uncoupled.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass, kg.
    ks, ku : float
        Suspension and tire stiffness, N/m.

    Returns
    -------
    dict of str to float
        All in rad/s: ``"body"`` and ``"wheel"``, the two modes of the undamped equations
        of motion (2.1); ``"sprung"`` ``sqrt(ks/ms)`` and ``"unsprung"`` ``sqrt(ku/mu)``
        as section 3.3 defines them ((3.19)); ``"wheel_uncoupled"``
        ``sqrt((ks + ku)/mu)``, the wheel on both springs with the body held.

    Raises
    ------
    ValueError
        A mass or stiffness that is not positive and finite (by name).
    TypeError
        An argument that is not one real number.

    Examples
    --------
    Section 3.3 quotes 8.165 rad/s and 66.666 rad/s for Table 3.1:

    >>> w = natural_frequencies(**TABLE_3_1)
    >>> print(f"{w['sprung']:.3f} {w['unsprung']:.3f}")
    8.165 66.667
    """
    ms, mu, ks, ku = (float(checks.positive(n, checks.scalar(n, v)))
                      for n, v in (("ms", ms), ("mu", mu), ("ks", ks), ("ku", ku)))
    # (2.1) without damping: det(K - w^2 M) = 0, a quadratic in w^2, b^2 - 4c =
    # (ks/ms - (ks + ku)/mu)^2 + 4 ks^2/(ms mu) > 0 written without the cancellation.
    b = ks / ms + (ks + ku) / mu
    root = math.hypot(ks / ms - (ks + ku) / mu, 2.0 * ks / math.sqrt(ms * mu))
    body = 2.0 * (ks * ku / (ms * mu)) / (b + root)  # (b - root) / 2 without the cancellation
    return {
        "body": math.sqrt(body),
        "wheel": math.sqrt((b + root) / 2.0),
        "sprung": math.sqrt(ks / ms),
        "unsprung": math.sqrt(ku / mu),
        "wheel_uncoupled": math.sqrt((ks + ku) / mu),
    }


def ideal_damper(policy, zeta, alpha=None, car=TABLE_2_1):
    """Damper arguments of the chapter 2 configurations at damping ratio ``zeta``.

    Passive (Fig 2.2): ``coff = con = cs``.  Ideal skyhook, groundhook and hybrid
    (Figs 2.4, 2.8, 2.10): nothing between the masses, ``coff = 0``, and the hooked
    damping ``con = c_sky + c_gnd``, split by ``alpha``.  ``c`` follows from ``zeta`` by
    (2.2) for every policy.

    Parameters
    ----------
    policy : str
        ``"passive"``, ``"skyhook"``, ``"groundhook"`` or ``"hybrid"``.
    zeta : float
        Damping ratio (2.2), dimensionless.
    alpha : float, optional
        Skyhook share for ``"hybrid"`` (default 0.5); ignored otherwise.
    car : dict, optional
        ``ms``, ``mu``, ``ks``, ``ku`` in SI units (default :data:`TABLE_2_1`).

    Returns
    -------
    dict
        ``coff``, ``con`` [N*s/m] and ``alpha`` [-], ready for
        :func:`generated.quarter_car.frequency_response`.

    Raises
    ------
    ValueError
        Unknown policy; ``zeta`` negative or not finite; ``alpha`` outside ``[0, 1]``;
        a car without ``ms`` and ``ks`` or with a value that is not positive (by name).
    TypeError
        ``zeta``, ``alpha`` or a car value that is not one real number.

    Examples
    --------
    >>> d = ideal_damper("skyhook", 0.3, car=TABLE_3_1)
    >>> print(d["coff"], round(d["con"], 2), d["alpha"])
    0.0 1175.76 1.0
    """
    if policy != "passive" and policy not in POLICIES:
        raise ValueError(f"unknown policy {policy!r}; expected one of {tuple(POLICIES)}")
    missing = [k for k in ("ms", "ks") if k not in car]
    if missing:
        raise ValueError(f"car must give ms and ks; missing {missing}")
    c = float(damping_coefficient(checks.scalar("zeta", zeta), car["ms"], car["ks"]))
    if alpha is not None:
        alpha = float(checks.unit_interval("alpha", checks.scalar("alpha", alpha)))
    if policy == "passive":
        return {"coff": c, "con": c, "alpha": 0.5}
    if policy == "hybrid" and alpha is not None:
        share = alpha
    else:
        share = POLICIES[policy]
    return {"coff": 0.0, "con": c, "alpha": share}


def transmissibility(omega, ms, mu, ks, ku, coff, con, alpha):
    """Displacement transmissibilities of chapter 2, ``x2/x_in`` and ``x1/x_in``.

    Equal to ``v2/v_in`` and ``v1/v_in`` (divide numerator and denominator by ``jw``),
    so they are :func:`generated.quarter_car.frequency_response` of
    ``sprung_velocity`` and ``unsprung_velocity``.

    Parameters
    ----------
    omega : array_like
        Angular frequency, rad/s.
    ms, mu, ks, ku, coff, con, alpha : float or array_like
        Car parameters in SI units (module docstring).

    Returns
    -------
    dict of str to ndarray of complex
        ``"sprung"`` ``x2/x_in`` and ``"unsprung"`` ``x1/x_in``, dimensionless (m/m).

    Examples
    --------
    A road that moves slowly carries the car with it:

    >>> t = transmissibility(1e-6, **TABLE_2_1, **ideal_damper("passive", 0.3))
    >>> print(f"{abs(t['sprung']):.6f} {abs(t['unsprung']):.6f}")
    1.000000 1.000000
    """
    car = (ms, mu, ks, ku, coff, con, alpha)
    return {
        "sprung": frequency_response("sprung_velocity", omega, *car),
        "unsprung": frequency_response("unsprung_velocity", omega, *car),
    }


def frequency_responses(response, omega, policy, car=TABLE_3_1):
    """Frequency responses of Figs 3.2-3.4 at the damping levels A, B, C of section 3.3.

    Parameters
    ----------
    response : str
        ``"acceleration"`` (Fig 3.2), ``"suspension"`` (Fig 3.3) or ``"tire"`` (Fig 3.4),
        or any other name of :data:`generated.quarter_car.RESPONSES`.
    omega : array_like
        Angular frequency, rad/s.
    policy : str
        ``"passive"`` (``cs`` of :data:`CONFIGURATIONS`) or ``"groundhook"``,
        ``"hybrid"``, ``"skyhook"`` (its ``(coff, con)``).
    car : dict, optional
        ``ms``, ``mu``, ``ks``, ``ku`` in SI units (default :data:`TABLE_3_1`).

    Returns
    -------
    dict of str to ndarray of complex
        ``"A"``, ``"B"``, ``"C"`` -> ``H(j omega)`` from road velocity [m/s] to the
        response (1/s for acceleration, s for the deflections).

    Examples
    --------
    At low frequency the tire carries the hooked damper force:
    ``|tire/v_in| -> (con - coff)/ku``.

    >>> h = frequency_responses("tire", 1e-6, "hybrid")
    >>> print(f"{abs(h['B']):.6f}", (2156.0 - 196.0) / 160000.0)
    0.012250 0.01225
    """
    return {
        name: frequency_response(response, omega, **car, **_section_3_3_damper(policy, name))
        for name in CONFIGURATIONS
    }


def _section_3_3_damper(policy, name):
    """``coff, con, alpha`` of configuration ``name`` (A, B, C) under ``policy``."""
    level = CONFIGURATIONS[name]
    if policy == "passive":
        return {"coff": level["cs"], "con": level["cs"], "alpha": 0.5}
    if policy not in _SEMIACTIVE:
        raise ValueError(f"unknown policy {policy!r}; expected one of {tuple(POLICIES)}")
    return {"coff": level["coff"], "con": level["con"], "alpha": POLICIES[policy]}


def _damping_ratios(policy, zeta_s):
    """``(zeta_off, zeta_on, alpha)`` of a policy at passive damping ratio ``zeta_s``."""
    zeta_s = np.asarray(zeta_s, dtype=float)
    if policy == "passive":
        return zeta_s, zeta_s, 0.5
    if policy not in _SEMIACTIVE:
        raise ValueError(f"unknown policy {policy!r}; expected one of {tuple(POLICIES)}")
    low, high = SEMIACTIVE_SPLIT
    return low * zeta_s, high * zeta_s, POLICIES[policy]


def tradeoff_curves(policy, rm=MASS_RATIO, rk=STIFFNESS_RATIOS, zeta_s=None):
    """Dimensionless rms responses (3.20)-(3.22) behind Figs 3.5-3.8.

    Parameters
    ----------
    policy : str
        ``"passive"`` (``zeta_off = zeta_on = zeta_s``) or ``"groundhook"``,
        ``"hybrid"``, ``"skyhook"`` (``(zeta_off, zeta_on) = (0.2, 2.2) zeta_s``).
    rm : float, optional
        Mass ratio ``mu/ms`` (3.15), default 0.15.
    rk : sequence of float, optional
        Stiffness ratios ``ku/ks`` (3.16), one curve each; default
        :data:`STIFFNESS_RATIOS`.
    zeta_s : array_like, optional
        Passive damping ratios along each curve; default 200 points spaced
        geometrically from 0.05 to 1.

    Returns
    -------
    dict
        ``"rk"`` (n_rk,), ``"zeta_s"`` (n_zeta,), ``"zeta_off"``, ``"zeta_on"``
        (n_zeta,) and ``"alpha"``; ``"acceleration"``, ``"suspension"``, ``"tire"``,
        arrays (n_rk, n_zeta) of the pure numbers (3.20)-(3.22).

    Examples
    --------
    At point B (``rk = 10``, ``zeta_s = 0.25``) the hybrid damper halves the rms
    acceleration of the passive one (section 3.4):

    >>> passive = tradeoff_curves("passive", rk=[10.0], zeta_s=[0.25])
    >>> hybrid = tradeoff_curves("hybrid", rk=[10.0], zeta_s=[0.25])
    >>> print(f"{hybrid['acceleration'][0, 0] / passive['acceleration'][0, 0]:.2f}")
    0.49
    """
    if zeta_s is None:
        zeta_s = np.geomspace(0.05, 1.0, 200)
    zeta_s = np.atleast_1d(np.asarray(zeta_s, dtype=float))
    rk = np.atleast_1d(np.asarray(rk, dtype=float))
    zeta_off, zeta_on, alpha = _damping_ratios(policy, zeta_s)
    rms = dimensionless_rms(rm, rk[:, None], zeta_off[None, :], zeta_on[None, :], alpha)
    return {
        "rk": rk,
        "zeta_s": zeta_s,
        "zeta_off": zeta_off,
        "zeta_on": zeta_on,
        "alpha": alpha,
        **{name: rms[name] for name in ("acceleration", "suspension", "tire")},
    }


def section_3_4_ratios():
    """The numbers behind section 3.4: hybrid over passive rms at configuration B.

    Section 3.4 says that at B, the hybrid damper (``alpha = 0.5``) "reduces the rms
    acceleration of the sprung mass by half, and also reduces the rms suspension travel
    and the rms tire displacements in smaller proportions" (``rm = 0.15``, ``rk = 10``).
    Passive B is ``zeta_s = 0.25``; hybrid B is ``(zeta_off, zeta_on) = (0.05, 0.55)``.
    The ratios are of the dimensionless rms (3.20)-(3.22), so they hold for every car with
    these ratios; ``"table_3_1"`` repeats them for the Table 3.1 car with the printed
    coefficients ``cs = 980``, ``(coff, con) = (196, 2156)`` N*s/m.

    Returns
    -------
    dict
        ``"inputs"`` (the parameters), ``"passive"`` and ``"hybrid"`` (dimensionless rms
        per response), ``"ratios"`` (hybrid / passive per response, dimensionless) and
        ``"table_3_1"`` (``"inputs"`` and ``"ratios"`` from the dimensional mean squares).

    Examples
    --------
    >>> r = section_3_4_ratios()["ratios"]
    >>> print({k: round(v, 3) for k, v in r.items()})
    {'acceleration': 0.49, 'suspension': 0.929, 'tire': 0.938}
    """
    rm, rk, zeta_s = MASS_RATIO, 10.0, CONFIGURATIONS["B"]["zeta_s"]
    passive_off, passive_on, passive_alpha = _damping_ratios("passive", zeta_s)
    hybrid_off, hybrid_on, hybrid_alpha = _damping_ratios("hybrid", zeta_s)
    passive = dimensionless_rms(rm, rk, passive_off, passive_on, passive_alpha)
    hybrid = dimensionless_rms(rm, rk, hybrid_off, hybrid_on, hybrid_alpha)
    names = ("acceleration", "suspension", "tire")

    car = TABLE_3_1
    level = CONFIGURATIONS["B"]
    dimensional_passive = mean_square(**car, coff=level["cs"], con=level["cs"], alpha=0.5)
    dimensional_hybrid = mean_square(**car, coff=level["coff"], con=level["con"], alpha=0.5)
    return {
        "inputs": {
            "rm": rm,
            "rk": rk,
            "configuration": "B",
            "zeta_s": zeta_s,
            "passive": {"zeta_off": float(passive_off), "zeta_on": float(passive_on)},
            "hybrid": {"zeta_off": float(hybrid_off), "zeta_on": float(hybrid_on), "alpha": hybrid_alpha},
        },
        "passive": {name: float(passive[name]) for name in names},
        "hybrid": {name: float(hybrid[name]) for name in names},
        "ratios": {name: float(hybrid[name] / passive[name]) for name in names},
        "table_3_1": {
            "inputs": {
                **car,
                "passive": {"cs": level["cs"]},
                "hybrid": {"coff": level["coff"], "con": level["con"], "alpha": 0.5},
            },
            "ratios": {
                name: float(np.sqrt(dimensional_hybrid[name] / dimensional_passive[name]))
                for name in names
            },
        },
    }


def contour_data(alphas=(0.0, 0.5, 1.0), n=200, car=TABLE_5_1):
    """Performance indices of Figs 5.5-5.7 on a grid of damping ratios.

    One :func:`generated.quarter_car.mean_square` call (``S0 = 1``) over the whole grid
    ``alpha x (zeta_on - zeta_off) x zeta_off``, with ``zeta_off`` in [0.01, 0.1] and
    ``zeta_on - zeta_off`` in [0.1, 0.6] (section 5.4.1); damping ratios by (5.23),
    (5.24).

    Parameters
    ----------
    alphas : sequence of float, optional
        Skyhook shares, default groundhook 0, hybrid 0.5, skyhook 1.
    n : int, optional
        Grid points per damping axis (default 200).
    car : dict, optional
        ``ms``, ``mu``, ``ks``, ``ku`` in SI units (default :data:`TABLE_5_1`).

    Returns
    -------
    dict
        ``"alpha"`` (n_alpha,), ``"zeta_off"`` (n,), ``"zeta_difference"`` (n,, that is
        ``zeta_on - zeta_off``), and ``"acceleration"``, ``"suspension"``, ``"tire"``:
        ``log10`` of ``integral |H|^2 dw`` (integral in 1/s^3, s and s), arrays
        (n_alpha, n, n) indexed ``[alpha, zeta_difference, zeta_off]``.

    Examples
    --------
    >>> d = contour_data(n=3)
    >>> d["acceleration"].shape
    (3, 3, 3)
    """
    alphas = np.asarray(alphas, dtype=float)
    zeta_off = np.linspace(0.01, 0.1, n)
    zeta_difference = np.linspace(0.1, 0.6, n)
    scale = 2.0 * math.sqrt(car["ks"] * car["ms"])
    coff = scale * zeta_off[None, None, :]
    con = coff + scale * zeta_difference[None, :, None]
    integrals = mean_square(car["ms"], car["mu"], car["ks"], car["ku"], coff, con, alphas[:, None, None], S0=1.0)
    return {
        "alpha": alphas,
        "zeta_off": zeta_off,
        "zeta_difference": zeta_difference,
        **{name: np.log10(integrals[name]) for name in ("acceleration", "suspension", "tire")},
    }


# ----------------------------------------------------------------------------
# Figures
# ----------------------------------------------------------------------------
def _resolved(omega, ms, mu, ks, ku, coff, con, alpha):
    """``omega`` [rad/s] plus fine points across every resonance of the car.

    The ideal skyhook leaves the wheel mode with a damping ratio near 1e-4, whose peak a
    plain logarithmic grid steps over; 81 points within 20 half-bandwidths of each pole
    resolve it.
    """
    d = transfer_coefficients(ms, mu, ks, ku, coff, con, alpha)["denominator"]
    poles = np.roots([float(c) for c in d[::-1]])
    extra = [
        abs(p) + max(-p.real, 1e-9 * abs(p)) * np.linspace(-20.0, 20.0, 81) for p in poles if p.imag > 0
    ]
    grid = np.concatenate([omega, *extra])
    return np.unique(grid[(grid >= omega.min()) & (grid <= omega.max())])


# Chapter 2 ------------------------------------------------------------------
_HZ = np.geomspace(0.1, 100.0, 1500)  # Hz: the thesis quotes its modes in Hz
_CH2_ZETAS = (0.1, 0.3, 0.5, 1.0)
_CH2_ZETA_12 = 0.3  # Figs 2.11 and 2.12
_CH2_ALPHAS = (0.0, 0.25, 0.5, 0.75, 1.0)


def _transmissibility_figure(path, title, curves):
    """Two log-log panels, sprung (a) and unsprung (b), one line per ``(label, damper)``."""
    car = TABLE_2_1
    fig, axes = figure_style.figure(1, 2, figure_style.TEXT_WIDTH, 2.8)
    for (label, damper), style in zip(curves, figure_style.curve_styles(len(curves))):
        omega = _resolved(2.0 * np.pi * _HZ, **car, **damper)
        t = transmissibility(omega, **car, **damper)
        axes[0, 0].loglog(omega / (2.0 * np.pi), np.abs(t["sprung"]), label=label, **style)
        axes[0, 1].loglog(omega / (2.0 * np.pi), np.abs(t["unsprung"]), label=label, **style)
    modes = natural_frequencies(**car)
    for ax, panel, symbol in zip(axes[0], ("(a) sprung mass", "(b) unsprung mass"), ("x_2", "x_1")):
        for key in ("body", "wheel"):
            ax.axvline(modes[key] / (2 * np.pi), color="0.7", lw=0.6, ls=":")
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel(f"transmissibility $|{symbol} / x_{{in}}|$ (m/m)")
        ax.set_title(panel)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xlim(_HZ[0], _HZ[-1])
    axes[0, 0].legend(loc="lower left")
    fig.suptitle(
        f"{title[:1].upper()}{title[1:]}\nTable 2.1 car in SI: $m_s$ = {car['ms']:.1f} kg, $m_u$ = {car['mu']:.2f} kg, "
        f"$k_s$ = {car['ks']:.0f} N/m, $k_t$ = {car['ku']:.0f} N/m (dotted: the two modes)"
    )
    figure_style.save(fig, path)
    return fig


def _fig_2_3(path):
    curves = [(f"passive, $\\zeta$ = {z:g}", ideal_damper("passive", z)) for z in _CH2_ZETAS]
    return _transmissibility_figure(path, "passive suspension", curves)


def _fig_2_5(path):
    curves = [(f"ideal skyhook, $\\zeta_{{sky}}$ = {z:g}", ideal_damper("skyhook", z)) for z in _CH2_ZETAS]
    return _transmissibility_figure(path, "ideal skyhook", curves)


def _fig_2_9(path):
    curves = [(f"ideal groundhook, $\\zeta_{{gnd}}$ = {z:g}", ideal_damper("groundhook", z)) for z in _CH2_ZETAS]
    return _transmissibility_figure(path, "ideal groundhook", curves)


def _fig_2_11(path):
    curves = [
        (f"hybrid, $\\alpha$ = {a:g}", ideal_damper("hybrid", _CH2_ZETA_12, alpha=a)) for a in _CH2_ALPHAS
    ]
    return _transmissibility_figure(path, f"ideal hybrid, $\\zeta$ = {_CH2_ZETA_12:g}", curves)


def _fig_2_12(path):
    curves = [
        ("passive", ideal_damper("passive", _CH2_ZETA_12)),
        ("skyhook", ideal_damper("skyhook", _CH2_ZETA_12)),
        ("groundhook", ideal_damper("groundhook", _CH2_ZETA_12)),
        ("hybrid, $\\alpha$ = 0.5", ideal_damper("hybrid", _CH2_ZETA_12, alpha=0.5)),
    ]
    return _transmissibility_figure(path, f"passive vs ideal semiactive, $\\zeta$ = {_CH2_ZETA_12:g}", curves)


# Chapter 3 frequency responses ----------------------------------------------
_RAD_S = np.geomspace(1.0, 1000.0, 1500)


def _configuration_label(policy, name):
    level = CONFIGURATIONS[name]
    if policy == "passive":
        return f"{name}: $c_s$ = {level['cs']:g} N s/m ($\\zeta_s$ = {level['zeta_s']:g})"
    return f"{name}: $c_{{off}}, c_{{on}}$ = {level['coff']:g}, {level['con']:g} N s/m"


def _frequency_response_figure(path, response):
    ylabel, quantity = _RESPONSE_LABELS[response]
    fig, axes = figure_style.figure(2, 2, figure_style.TEXT_WIDTH, 5.0, sharex=True)
    modes = natural_frequencies(**TABLE_3_1)
    styles = figure_style.curve_styles(len(CONFIGURATIONS))
    for ax, letter, policy in zip(axes.ravel(), "abcd", _PANELS):
        for name, style in zip(CONFIGURATIONS, styles):
            damper = _section_3_3_damper(policy, name)
            omega = _resolved(_RAD_S, **TABLE_3_1, **damper)
            h = frequency_responses(response, omega, policy)[name]
            ax.loglog(omega, np.abs(h), label=_configuration_label(policy, name), **style)
        for key in ("sprung", "unsprung"):
            ax.axvline(modes[key], color="0.7", lw=0.6, ls=":")
        alpha = "" if policy == "passive" else f" ($\\alpha$ = {POLICIES[policy]:g})"
        ax.set_title(f"({letter}) {policy}{alpha}")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.set_xlim(_RAD_S[0], _RAD_S[-1])
        ax.legend(loc="lower left")
    for ax in axes[-1]:
        ax.set_xlabel(r"frequency $\omega$ (rad/s)")
    fig.suptitle(f"Effect of damping on the {quantity} response (Table 3.1 car; "
                 r"dotted: $\omega_s$, $\omega_u$)")
    figure_style.save(fig, path)
    return fig


def _fig_3_2(path):
    return _frequency_response_figure(path, "acceleration")


def _fig_3_3(path):
    return _frequency_response_figure(path, "suspension")


def _fig_3_4(path):
    return _frequency_response_figure(path, "tire")


# Chapter 3 trade-offs -------------------------------------------------------
_MARKED_RK = 10.0


def _mark_points(ax, policy, x, y, color="k"):
    """Points A, B, C on the ``rk = 10`` curve of ``(x, y)`` responses."""
    zetas = [level["zeta_s"] for level in CONFIGURATIONS.values()]
    points = tradeoff_curves(policy, rk=[_MARKED_RK], zeta_s=zetas)
    for i, name in enumerate(CONFIGURATIONS):
        px, py = points[x][0, i], points[y][0, i]
        ax.plot(px, py, "o", color=color, ms=3.5)
        ax.annotate(name, (px, py), textcoords="offset points", xytext=(3, 3), color=color)


def _tradeoff_figure(path, x, y, title):
    fig, axes = figure_style.figure(2, 2, figure_style.TEXT_WIDTH, 5.4)
    for ax, letter, policy in zip(axes.ravel(), "abcd", _PANELS):
        curves = tradeoff_curves(policy)
        for i, (rk, style) in enumerate(zip(curves["rk"], figure_style.curve_styles(len(curves["rk"])))):
            ax.plot(curves[x][i], curves[y][i], label=f"$r_k$ = {rk:g}", **style)
        _mark_points(ax, policy, x, y)
        alpha = "" if policy == "passive" else f" ($\\alpha$ = {POLICIES[policy]:g})"
        ax.set_title(f"({letter}) {policy}{alpha}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(_RMS_LABELS[x])
        ax.set_ylabel(_RMS_LABELS[y])
        ax.grid(True, which="both", alpha=0.3)
        figure_style.plain_log_labels(ax)
    # the same r_k curves in every panel: one legend for the figure, clear of the data
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncols=7)
    fig.suptitle(
        f"{title} ($r_m$ = {MASS_RATIO:g}; $\\zeta_s$ 0.05 to 1, semiactive "
        r"$(\zeta_{off}, \zeta_{on}) = (0.2, 2.2)\,\zeta_s$;" "\n"
        r"A, B, C at $r_k$ = 10: $\zeta_s$ = 0.05, 0.25, 1)"
    )
    figure_style.save(fig, path)
    return fig


def _fig_3_5(path):
    return _tradeoff_figure(path, "suspension", "acceleration", "rms acceleration vs rms suspension travel")


def _fig_3_6(path):
    return _tradeoff_figure(path, "tire", "acceleration", "rms acceleration vs rms tire deflection")


def _fig_3_7(path):
    return _tradeoff_figure(path, "suspension", "tire", "rms tire deflection vs rms suspension travel")


def _fig_3_8(path):
    path = Path(path)
    fig, axes = figure_style.figure(1, 3, figure_style.TEXT_WIDTH, 2.7)
    pairs = (("suspension", "acceleration"), ("tire", "acceleration"), ("suspension", "tire"))
    passive, hybrid = figure_style.curve_styles(2)
    for ax, (x, y) in zip(axes[0], pairs):
        for policy, style in (("passive", passive), ("hybrid", hybrid)):
            curves = tradeoff_curves(policy, rk=[_MARKED_RK])
            label = "passive" if policy == "passive" else "hybrid ($\\alpha$ = 0.5)"
            ax.plot(curves[x][0], curves[y][0], label=label, **{**style, "marker": ""})
            _mark_points(ax, policy, x, y, color=style["color"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(_RMS_LABELS[x])
        ax.set_ylabel(_RMS_LABELS[y])
        ax.grid(True, which="both", alpha=0.3)
        figure_style.plain_log_labels(ax)
    fig.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncols=2)
    ratios = section_3_4_ratios()
    r = ratios["ratios"]
    fig.suptitle(
        f"Passive vs hybrid ($r_m$ = {MASS_RATIO:g}, $r_k$ = 10).  At B, hybrid/passive rms: "
        f"acceleration {r['acceleration']:.3f}, suspension {r['suspension']:.3f}, tire {r['tire']:.3f}"
    )
    figure_style.save(fig, path)
    caption = {
        "figure": "fig-3.8",
        "section": "3.4",
        "claim": (
            "For the configuration B, the hybrid configuration (alpha = 0.5) reduces the rms "
            "acceleration of the sprung mass by half, and also reduces the rms suspension travel "
            "and the rms tire displacements in smaller proportions."
        ),
        "quantity": "hybrid rms / passive rms, dimensionless (3.20)-(3.22)",
        **ratios,
        "significant_digits": rounding.EXACT_DIGITS,
    }
    path.with_suffix(".json").write_text(rounding.dumps(rounding.rounded(caption)))  # 9 digits: byte-stable
    return fig


# Section 5.4 contour maps ---------------------------------------------------
def _contour_figure(path, response):
    data = contour_data()
    label, title = _INDEX_LABELS[response]
    values = data[response]
    levels = figure_style.ticker().MaxNLocator(nbins=20).tick_values(values.min(), values.max())  # round colour-bar ticks
    fig, axes = figure_style.figure(1, 3, figure_style.TEXT_WIDTH, 2.5, sharey=True)
    names = {0.0: "(a) groundhook", 0.5: "(b) hybrid", 1.0: "(c) skyhook"}
    for ax, alpha, grid in zip(axes[0], data["alpha"], values):
        filled = ax.contourf(data["zeta_off"], data["zeta_difference"], grid, levels=levels,
                             cmap=figure_style.SEQUENTIAL)
        ax.contour(data["zeta_off"], data["zeta_difference"], grid, levels=levels[::2], colors="k", linewidths=0.3)
        ax.set_title(f"{names.get(float(alpha), '')}, $\\alpha$ = {alpha:g}")
        ax.set_xlabel(r"off-state damping ratio $\zeta_{off}$ (-)")
    axes[0, 0].set_ylabel(r"$\zeta_{on} - \zeta_{off}$ (-)")
    fig.colorbar(filled, ax=axes[0].tolist(), label=label)
    fig.suptitle(f"{title} (Table 5.1 car, $S_0$ = 1; one colour scale for all panels)")
    figure_style.save(fig, path)
    return fig


def _fig_5_5(path):
    return _contour_figure(path, "acceleration")


def _fig_5_6(path):
    return _contour_figure(path, "suspension")


def _fig_5_7(path):
    return _contour_figure(path, "tire")


# Section 5.3.3 and 5.4.2 ---------------------------------------------------
#: A passive ``cs`` [N*s/m] standing in for the suspension index's infinite optimum:
#: the suspension deflection is then below 1e-5 of that with cs = 980 at every frequency.
CS_RIGID = 1e9


def table_5_2_dampers(car=TABLE_5_1):
    """The four passive dampers of section 5.3.3 [N*s/m]: the comfort, road-holding
    and suspension optima of Table 5.2 (the last infinite, see :data:`CS_RIGID`) and the
    compromise ``cs = 980``."""
    optima = optimal_passive_damping(**car)
    return {
        "comfort optimum": float(optima["acceleration"]),
        "road-holding optimum": float(optima["tire"]),
        "suspension optimum (infinite)": float(optima["suspension"]),
        "compromise": 980.0,
    }


def alpha_study(car=TABLE_5_1, zeta_off=0.05, zeta_on=0.55):
    """Section 5.4.2: optimal alphas at ``(zeta_off, zeta_on)`` and the dampers
    [N*s/m] they apply to."""
    c = 2.0 * math.sqrt(car["ks"] * car["ms"])
    coff, con = zeta_off * c, zeta_on * c
    best = optimal_alpha(car["ms"], car["mu"], car["ks"], car["ku"], coff, con)
    return {"coff": coff, "con": con, "optimal_alpha": {k: float(v) for k, v in best.items()}}


def optimal_alpha_map(n=200, car=TABLE_5_1):
    """Optimal alpha of each index over the damping plane of Figs 5.5-5.7:
    ``zeta_off`` in [0.01, 0.1] and ``zeta_on - zeta_off`` in [0.1, 0.6], ``n x n``."""
    zeta_off = np.linspace(0.01, 0.1, n)
    zeta_difference = np.linspace(0.1, 0.6, n)
    zo, zd = np.meshgrid(zeta_off, zeta_difference)
    c = 2.0 * math.sqrt(car["ks"] * car["ms"])
    best = optimal_alpha(car["ms"], car["mu"], car["ks"], car["ku"], zo * c, (zo + zd) * c)
    return {"zeta_off": zeta_off, "zeta_difference": zeta_difference, **best}


_FIG_5_TITLES = {"acceleration": "5.2", "suspension": "5.3", "tire": "5.4"}
_ALPHA_TITLES = {"acceleration": "5.8", "suspension": "5.9", "tire": "5.10"}


def _fig_5_passive(path, response):
    ylabel, quantity = _RESPONSE_LABELS[response]
    fig, axes = figure_style.figure(1, 1, figure_style.COLUMN_WIDTH, 2.8)
    ax = axes[0, 0]
    scale = 2.0 * math.sqrt(TABLE_5_1["ks"] * TABLE_5_1["ms"])
    dampers = table_5_2_dampers()
    for (label, cs), style in zip(dampers.items(), figure_style.curve_styles(len(dampers))):
        if response == "suspension" and math.isinf(cs):
            continue  # identically zero: nothing to draw on a log axis
        c = CS_RIGID if math.isinf(cs) else cs
        omega = _resolved(_RAD_S, **TABLE_5_1, coff=c, con=c, alpha=0.5)
        h = frequency_response(response, omega, **TABLE_5_1, coff=c, con=c, alpha=0.5)
        zeta = r"\infty" if math.isinf(cs) else f"{cs / scale:.3f}"
        ax.loglog(omega, np.abs(h), label=f"{label}: $\\zeta_s = {zeta}$", **style)
    ax.set_xlabel(r"frequency $\omega$ (rad/s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower left")
    ax.set_title(f"Effect of damping on the {quantity}\n(passive, Table 5.1 car)")
    figure_style.save(fig, path)
    return fig


def _fig_5_alpha(path, response):
    ylabel, quantity = _RESPONSE_LABELS[response]
    study = alpha_study()
    omega = np.linspace(0.5, 120.0, 2400)
    fig, axes = figure_style.figure(1, 1, figure_style.COLUMN_WIDTH, 2.8)
    ax = axes[0, 0]
    names = {"acceleration": "comfort", "suspension": "suspension", "tire": "road holding"}
    curves = [(f"optimal for {names[k]}: $\\alpha$ = {a:.3f}", a) for k, a in study["optimal_alpha"].items()]
    curves.append((r"chapter 3: $\alpha$ = 0.5", 0.5))
    styles = figure_style.curve_styles(len(curves) + 1)
    for (label, a), style in zip(curves, styles[1:]):
        h = frequency_response(response, omega, **TABLE_5_1, coff=study["coff"], con=study["con"], alpha=a)
        ax.plot(omega, np.abs(h), label=label, **style)
    h = frequency_response(response, omega, **TABLE_5_1, coff=980.0, con=980.0, alpha=0.5)
    ax.plot(omega, np.abs(h), label=r"passive $\zeta_s$ = 0.25", **styles[0])
    ax.set_xlabel(r"frequency $\omega$ (rad/s)")
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"Effect of alpha on the {quantity}\n"
                 r"($\zeta_{on}$ = 0.55, $\zeta_{off}$ = 0.05, Table 5.1 car)")
    figure_style.save(fig, path)
    return fig


def _fig_optimal_alpha_map(path):
    data = optimal_alpha_map()
    fig, axes = figure_style.figure(1, 3, figure_style.TEXT_WIDTH, 2.5, sharey=True)
    titles = {"acceleration": "comfort index", "suspension": "suspension index", "tire": "road-holding index"}
    for ax, name in zip(axes[0], ("acceleration", "suspension", "tire")):
        # alpha is a share in [0, 1]: a sequential map, so that its order reads in greyscale
        filled = ax.contourf(data["zeta_off"], data["zeta_difference"], data[name], levels=np.linspace(0, 1, 21),
                             cmap=figure_style.SEQUENTIAL)
        ax.contour(data["zeta_off"], data["zeta_difference"], data[name], levels=np.linspace(0, 1, 11),
                   colors="k", linewidths=0.3)
        ax.plot([0.05], [0.5], marker="*", color="w", mec="k", mew=0.6, ms=9, ls="none")
        ax.set_title(f"optimal $\\alpha$: {titles[name]}")
        ax.set_xlabel(r"off-state damping ratio $\zeta_{off}$ (-)")
    axes[0, 0].set_ylabel(r"$\zeta_{on} - \zeta_{off}$ (-)")
    fig.colorbar(filled, ax=axes[0].tolist(), label=r"optimal $\alpha$ (-)")
    fig.suptitle(r"Optimal skyhook share $\alpha$ over the damping plane of Figs 5.5-5.7 "
                 r"(Table 5.1 car; star: the point of section 5.4.2)")
    figure_style.save(fig, path)
    return fig


def figures() -> dict:
    """Figure name -> builder taking the output path (a ``.png``, the ``.pdf`` is
    written beside it) and returning the drawn Figure.

    ``fig-3.8`` also writes ``fig-3.8.json`` beside the PNG: the section 3.4 ratios
    (:func:`section_3_4_ratios`) and the inputs that produced them.
    """
    return figure_style.builders({
        "fig-2.3": _fig_2_3,
        "fig-2.5": _fig_2_5,
        "fig-2.9": _fig_2_9,
        "fig-2.11": _fig_2_11,
        "fig-2.12": _fig_2_12,
        "fig-3.2": _fig_3_2,
        "fig-3.3": _fig_3_3,
        "fig-3.4": _fig_3_4,
        "fig-3.5": _fig_3_5,
        "fig-3.6": _fig_3_6,
        "fig-3.7": _fig_3_7,
        "fig-3.8": _fig_3_8,
        "fig-5.2": lambda path: _fig_5_passive(path, "acceleration"),
        "fig-5.3": lambda path: _fig_5_passive(path, "suspension"),
        "fig-5.4": lambda path: _fig_5_passive(path, "tire"),
        "fig-5.5": _fig_5_5,
        "fig-5.6": _fig_5_6,
        "fig-5.7": _fig_5_7,
        "fig-5.8": lambda path: _fig_5_alpha(path, "acceleration"),
        "fig-5.9": lambda path: _fig_5_alpha(path, "suspension"),
        "fig-5.10": lambda path: _fig_5_alpha(path, "tire"),
        "optimal-alpha-map": _fig_optimal_alpha_map,
    })


def main() -> None:
    """Print the Table 2.1 conversion and the section 3.4 ratios."""
    print(f"Table 2.1 in SI units (1 lb = {LB_TO_KG} kg, 1 lbf/in = {LBF_PER_IN_TO_N_PER_M:.6f} N/m):")
    for key, unit in (("ms", "kg"), ("mu", "kg"), ("ks", "N/m"), ("ku", "N/m")):
        print(f"  {key} = {TABLE_2_1[key]:.6f} {unit}")
    ratios = section_3_4_ratios()
    print("Section 3.4, configuration B, hybrid / passive rms (rm = 0.15, rk = 10):")
    for key, value in ratios["ratios"].items():
        print(f"  {key}: {value:.4f} (Table 3.1 car, printed coefficients: {ratios['table_3_1']['ratios'][key]:.4f})")


if __name__ == "__main__":
    main()
