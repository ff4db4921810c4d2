"""The quarter-car claims of the thesis (chapters 1-3, 5, 6 and Appendix 1), decided by
the engine.

Every function returns a list of :class:`studies.claims.Claim`; the numbers come from
:mod:`generated.quarter_car` and :mod:`generated.peaks` (closed forms, exact peak
gains) and from :mod:`studies.quarter_car` (the thesis's cars and damping levels),
never from :mod:`derive`.  SI units: masses kg, stiffnesses N/m, damping N s/m,
frequencies rad/s unless a record says Hz; indices ``E[y^2]`` per unit ``S0``.

Grids are stated in each record's ``quantity``; the shared ones are:

* chapter 2 (Table 2.1 car, Figs 2.3-2.12): damping ratios :data:`ZETAS_CH2` (the
  figures' ratios are not printed, so the set of ``studies.quarter_car`` is used),
  frequencies :data:`HZ_CH2` refined at every resonance; the ideal dampers of
  Figs 2.4, 2.8, 2.10 have nothing between the masses (``coff = 0``);
* chapter 3 (Table 3.1 car, levels A, B, C): frequencies :data:`OMEGA` rad/s; the
  trade-off grid of Figs 3.5-3.7 is ``rm = 0.15``, ``rk`` in
  :data:`studies.quarter_car.STIFFNESS_RATIOS`, ``zeta_s`` in :data:`ZETA_S` with the
  0.2/2.2 rule;
* chapter 5 (Table 5.1 = Table 3.1): the contour grid of Figs 5.5-5.7 is
  :data:`CONTOUR_N` x :data:`CONTOUR_N` uniform points, ``zeta_off`` in [0.01, 0.1],
  ``zeta_on - zeta_off`` in [0.1, 0.6].

"Near ws" and "near wu" mean the band from ``w/sqrt(2)`` to ``sqrt(2) w``
(:func:`band_peak`).
"""
from __future__ import annotations

import functools
import math

import numpy as np
from scipy.optimize import minimize, minimize_scalar

from generated.peaks import peak_gain
from generated.quarter_car import (
    dimensionless_rms,
    frequency_response,
    mean_square,
    optimal_alpha,
    optimal_passive_damping,
    optimal_passive_damping_weighted,
    transfer_coefficients,
)

from . import printed
from . import quarter_car as qc
from .claims import Claim
from .rounding import MINIMISER_DIGITS

HZ = 1.0 / (2.0 * math.pi)
SQRT2 = math.sqrt(2.0)
INDICES = ("acceleration", "suspension", "tire")
POLICIES = ("passive", "groundhook", "hybrid", "skyhook")
SEMIACTIVE = {"groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}

#: Chapter 2 damping ratios (the figures of studies.quarter_car) and frequencies, Hz.
ZETAS_CH2 = (0.1, 0.3, 0.5, 1.0)
HZ_CH2 = np.geomspace(0.01, 100.0, 20001)
#: Chapter 3 and 5 frequency grid, rad/s.
OMEGA = np.geomspace(0.1, 1e4, 40001)
#: Passive damping ratios of the trade-off curves (Figs 3.5-3.8), 0.05 to 1.
ZETA_S = np.geomspace(0.05, 1.0, 200)
#: Points per axis of the contour grid of Figs 5.5-5.7.
CONTOUR_N = 200

CAR = qc.TABLE_3_1
CRITICAL = 2.0 * math.sqrt(CAR["ks"] * CAR["ms"])  # 2 sqrt(ks ms), N s/m
WS = math.sqrt(CAR["ks"] / CAR["ms"])  # rad/s
WU = math.sqrt(CAR["ku"] / CAR["mu"])  # rad/s
#: Tire resonance of the locked car, sqrt(Ku/(Ms+Mu)), rad/s, and the suspension
#: deflection every passive damper gives there, w_L (Ms+Mu)^2/(Ku Ms), s.
WL = math.sqrt(CAR["ku"] / (CAR["ms"] + CAR["mu"]))
HL = WL * (CAR["ms"] + CAR["mu"]) ** 2 / (CAR["ku"] * CAR["ms"])

#: Cars on which printed formulas are compared with the engine: every combination of
#: ms (kg), mu/ms, sqrt(ks/ms) (rad/s), ku/ks, and (zeta_off, zeta_on, alpha).
FORMULA_CARS = [
    dict(ms=ms, mu=rm * ms, ks=ms * wb**2, ku=rk * ms * wb**2,
         coff=zo * 2 * math.sqrt(ms * wb**2 * ms), con=zn * 2 * math.sqrt(ms * wb**2 * ms), alpha=a)
    for ms in (200.0, 600.0) for rm in (0.1, 0.25) for wb in (5.0, 12.0) for rk in (5.0, 20.0)
    for zo, zn, a in ((0.05, 0.55, 0.5), (0.3, 0.3, 0.0), (0.02, 1.5, 0.8))
]


def band_peak(omega, h, center, factor=SQRT2):
    """Largest ``|h|`` for ``center/factor <= omega <= center*factor``."""
    inside = (omega >= center / factor) & (omega <= center * factor)
    return float(np.max(np.abs(h[inside])))


def largest_relative_rise(values, axis=-1):
    """Largest ``v[k+1]/v[k] - 1`` along ``axis``: <= 0 means non-increasing."""
    v = np.asarray(values, dtype=float)
    return float(np.max(np.diff(v, axis=axis) / np.take(v, range(v.shape[axis] - 1), axis=axis)))


def _index(name, cs=None, car=CAR, **dampers):
    if cs is not None:
        dampers = dict(coff=cs, con=cs, alpha=0.5)
    return float(mean_square(**car, **dampers)[name])


# ---------------------------------------------------------------------------------
# Chapter 1 (motivation) and the passive trade-off of Table 5.2
# ---------------------------------------------------------------------------------

def chapter_1() -> list[Claim]:
    optima = {k: float(v) for k, v in optimal_passive_damping(**CAR).items()}
    ratio = optima["acceleration"] / optima["tire"]
    quantity = ("zeta_s minimising the comfort index over zeta_s minimising the road-holding index, "
                "Table 3.1 passive car (Table 5.2)")
    return [
        Claim("1.1-low-damping-isolates", "1.1", "section 1.1, first paragraph",
              "A low suspension damping provides good isolation of the sprung mass at the cost of large tire "
              "displacements, while a high suspension damping provides poor isolation ... but reduced tire "
              "displacements", quantity, ratio, kind="criterion", criterion=("<", 1.0),
              note=f"the comfort optimum (zeta_s 0.170) lies below the road-holding optimum (0.497): ratio {ratio:.3f}"),
        Claim("1.1-low-damping-road-holding", "1.1", "section 1.1, first paragraph",
              "Therefore, a low damping provides good road holding and stability at the cost of little comfort, "
              "while a high damping results in good comfort at the cost of poor road holding quality",
              quantity, ratio, kind="criterion", criterion=(">", 1.0),
              note=(f"the sentence swaps the two ends of the trade-off it concludes from (and of section 2.1 and "
                    f"Table 5.2): comfort is best at the low damping ratio 0.170, road holding at the higher 0.497 "
                    f"(ratio {ratio:.3f} < 1); recomputed in the tests by bounded minimisation of Lyapunov indices")),
    ]


# ---------------------------------------------------------------------------------
# Chapter 2: Table 2.1 car, transmissibilities of Figs 2.3-2.12
# ---------------------------------------------------------------------------------

def _ch2_damper(policy, zeta, alpha=None, representation="ideal"):
    car = qc.TABLE_2_1
    if representation == "ideal":
        return qc.ideal_damper(policy, zeta, alpha=alpha, car=car)
    c = float(qc.damping_coefficient(zeta, car["ms"], car["ks"]))  # section 2.4: coff = 0.2 c, con = 2.2 c
    return {"coff": 0.2 * c, "con": 2.2 * c, "alpha": {"skyhook": 1.0, "groundhook": 0.0}.get(policy, 0.5)}


@functools.lru_cache(maxsize=None)
def ch2_transmissibility(policy, zeta, alpha=None, representation="ideal"):
    """``(omega, |x2/x_in|, |x1/x_in|)`` of the Table 2.1 car on :data:`HZ_CH2` refined
    at every resonance (omega in rad/s)."""
    car = qc.TABLE_2_1
    damper = _ch2_damper(policy, zeta, alpha, representation)
    omega = qc._resolved(2 * math.pi * HZ_CH2, **car, **damper)
    t = qc.transmissibility(omega, **car, **damper)
    return omega, np.abs(t["sprung"]), np.abs(t["unsprung"])


def ch2_modes():
    """Undamped body and wheel modes of (2.1) for Table 2.1, rad/s."""
    w = qc.natural_frequencies(**qc.TABLE_2_1)
    return w["body"], w["wheel"]


def _ch2_band(policy, zeta, which, center, alpha=None, representation="ideal"):
    omega, sprung, unsprung = ch2_transmissibility(policy, zeta, alpha, representation)
    return band_peak(omega, sprung if which == "sprung" else unsprung, center)


def _ch2_ratio_range(policy, zeta_hi, zeta_lo, lo, hi, which="sprung"):
    """``|T(zeta_hi)| / |T(zeta_lo)|`` over ``lo <= omega <= hi`` on a common grid."""
    car = qc.TABLE_2_1
    omega = np.geomspace(lo, hi, 4001)
    key = which
    a = np.abs(qc.transmissibility(omega, **car, **_ch2_damper(policy, zeta_hi))[key])
    b = np.abs(qc.transmissibility(omega, **car, **_ch2_damper(policy, zeta_lo))[key])
    return a / b


def modal_damping_ratios(ms, mu, ks, ku, cs):
    """Damping ratios ``-Re(p)/|p|`` of the body and wheel modes of (2.1) (passive)."""
    M = np.diag([ms, mu])
    C = np.array([[cs, -cs], [-cs, cs]])
    K = np.array([[ks, -ks], [-ks, ks + ku]])
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    poles = sorted((p for p in np.linalg.eigvals(A) if p.imag > 0), key=abs)
    return [float(-p.real / abs(p)) for p in poles]


def isolation_onset(policy, zeta, representation="ideal"):
    """Lowest frequency (rad/s) above which ``|x2/x_in| < 1`` for good, Table 2.1 car."""
    omega, sprung, _ = ch2_transmissibility(policy, zeta, None, representation)
    above = np.nonzero(sprung >= 1.0)[0]
    return float(omega[above[-1] + 1]) if above.size else float(omega[0])


def chapter_2() -> list[Claim]:
    car = qc.TABLE_2_1
    w1, w2 = ch2_modes()
    w = qc.natural_frequencies(**car)
    top = 2 * math.pi * HZ_CH2[-1]
    grid = "zeta in (0.1, 0.3, 0.5, 1), Table 2.1 car in SI"
    peaks_p = [_ch2_band("passive", z, "sprung", w1) for z in ZETAS_CH2]
    wheel_p = [_ch2_band("passive", z, "unsprung", w2) for z in ZETAS_CH2]
    hf = [float(np.min(_ch2_ratio_range("passive", b, a, 2 * w2, top))) for a, b in zip(ZETAS_CH2, ZETAS_CH2[1:])]
    between = [float(np.min(_ch2_ratio_range("passive", b, a, 2 * w1, w2 / 2))) for a, b in zip(ZETAS_CH2, ZETAS_CH2[1:])]
    tire = {z: _index("tire", cs=float(qc.damping_coefficient(z, car["ms"], car["ks"])), car=car) for z in (0.1, 1.0)}
    comfort = {z: _index("acceleration", cs=float(qc.damping_coefficient(z, car["ms"], car["ks"])), car=car)
               for z in (0.1, 1.0)}
    cs005 = float(qc.damping_coefficient(0.05, car["ms"], car["ks"]))
    body, wheel = modal_damping_ratios(**car, cs=cs005)
    zeta_u = cs005 / (2 * math.sqrt((car["ks"] + car["ku"]) * car["mu"]))
    sky_peaks = [_ch2_band("skyhook", z, "sprung", w1) for z in ZETAS_CH2]
    sky_wheel = [_ch2_band("skyhook", z, "unsprung", w2) for z in ZETAS_CH2]
    sky_wheel_repr = [_ch2_band("skyhook", z, "unsprung", w2, representation="section 2.4") for z in ZETAS_CH2]
    sky_all = max(float(np.max(_ch2_ratio_range("skyhook", b, a, 2 * math.pi * HZ_CH2[0], top)))
                  for a, b in zip(ZETAS_CH2, ZETAS_CH2[1:]))
    sky_hf = float(np.max(_ch2_ratio_range("skyhook", 1.0, 0.1, 2 * w2, top)))
    sky_between = max(float(np.max(_ch2_ratio_range("skyhook", b, a, 2 * w1, w2 / 2)))
                      for a, b in zip(ZETAS_CH2, ZETAS_CH2[1:]))
    sky_vs_passive = min(s / p for s, p in zip(sky_wheel, wheel_p))
    gh_wheel = [_ch2_band("groundhook", z, "unsprung", w2) for z in ZETAS_CH2]
    gh_vs_passive = min(_ch2_band("groundhook", z, "sprung", w1) / p for z, p in zip(ZETAS_CH2, peaks_p))
    # Fig 2.11 / 2.12 at zeta = 0.3
    def worst(policy, alpha=None):
        _, s, u = ch2_transmissibility(policy, 0.3, alpha)
        return max(float(np.max(s)), float(np.max(u)))
    hybrid_worst = worst("hybrid", 0.5)
    others_worst = min(worst("skyhook"), worst("groundhook"))
    hyb_hf = float(np.max(_ch2_ratio_range("hybrid", 1.0, 0.1, 2 * w2, top)))
    onsets = [isolation_onset("passive", z) for z in np.geomspace(0.05, 2.0, 40)]
    ws1 = w["sprung"]
    sup_repr = {z: float(np.max(ch2_transmissibility("skyhook", z, None, "section 2.4")[1])) for z in (0.3, 1.0)}
    sup_ideal = float(np.max(ch2_transmissibility("skyhook", 1.0)[1]))
    return [
        Claim("2.1-high-damping-resonance", "2.1", "section 2.1 (and Fig 2.3)",
              "a high damping coefficient results in good resonance control",
              f"sprung transmissibility |x2/x_in| peak near the body mode ({w1 * HZ:.2f} Hz), passive, zeta 1 over zeta 0.1",
              peaks_p[-1] / peaks_p[0], kind="criterion", criterion=("<", 1.0)),
        Claim("2.1-high-damping-isolation", "2.1", "section 2.1 (and Fig 2.3)",
              "at the expense of high frequency isolation",
              f"smallest ratio |x2/x_in| (zeta 1) / |x2/x_in| (zeta 0.1) above 2 x the wheel mode ({2 * w2 * HZ:.1f} "
              "to 100 Hz), passive", float(np.min(_ch2_ratio_range("passive", 1.0, 0.1, 2 * w2, top))),
              kind="criterion", criterion=(">", 1.0)),
        Claim("2.1-light-damping-road-holding", "2.1", "section 2.1",
              "A vehicle with a lightly damped suspension will not be able to hold the road as well as one with a "
              "highly damped suspension",
              "road-holding index E[(x1 - x_in)^2]/S0 at zeta 0.1 over that at zeta 1, Table 2.1 passive car",
              tire[0.1] / tire[1.0], kind="criterion", criterion=(">", 1.0)),
        Claim("2.1-high-damping-comfort", "2.1", "section 2.1",
              "A low damping coefficient will result in a more comfortable ride ... A high damping coefficient ... "
              "transfers more energy into the vehicle body",
              "comfort index E[x2''^2]/S0 at zeta 1 over that at zeta 0.1, Table 2.1 passive car",
              comfort[1.0] / comfort[0.1], kind="criterion", criterion=(">", 1.0)),
        Claim("2.2-fn1", "2.2", "section 2.2, text on Fig 2.3", "near omega = omega_n1 or 1.5 Hz",
              "first natural frequency of the Table 2.1 car (undamped body mode of (2.1))", w["body"] * HZ, "Hz",
              kind="about", printed="1.5",
              note=(f"the undamped body mode of (2.1) with Table 2.1 in SI is {w['body'] * HZ:.3f} Hz (uncoupled "
                    f"sqrt(Ks/Ms): {w['sprung'] * HZ:.3f} Hz); the thesis read 1.5 Hz off Fig 2.3")),
        Claim("2.2-fn2", "2.2", "section 2.2, text on Fig 2.3", "and omega = omega_n2 or 10.5Hz",
              "second natural frequency of the Table 2.1 car (undamped wheel mode of (2.1))", w["wheel"] * HZ, "Hz",
              kind="about", printed="10.5",
              note=f"undamped wheel mode of (2.1); uncoupled sqrt(Kt/Mu) = {w['unsprung'] * HZ:.2f} Hz"),
        Claim("2.2-resonant-peaks-attenuated", "2.2", "section 2.2, text on Fig 2.3",
              "As the damping is increased, the resonant peaks are attenuated",
              f"largest ratio of successive peaks (sprung near the body mode, unsprung near the wheel mode), passive, {grid}",
              max(max(b / a for a, b in zip(peaks_p, peaks_p[1:])), max(b / a for a, b in zip(wheel_p, wheel_p[1:]))),
              kind="criterion", criterion=("<", 1.0)),
        Claim("2.2-isolation-lost-high-frequency", "2.2", "section 2.2, text on Fig 2.3",
              "but isolation is lost both at high frequency",
              f"smallest ratio |x2/x_in| (next zeta) / |x2/x_in| (zeta) above {2 * w2 * HZ:.1f} Hz, passive, {grid}",
              min(hf), kind="criterion", criterion=(">", 1.0)),
        Claim("2.2-isolation-lost-between", "2.2", "section 2.2, text on Fig 2.3",
              "and at frequencies between the two natural frequencies of the system",
              f"smallest ratio |x2/x_in| (next zeta) / |x2/x_in| (zeta) from {2 * w1 * HZ:.2f} to {w2 / 2 * HZ:.2f} Hz "
              f"(2 x body mode to wheel mode / 2), passive, {grid}", min(between), kind="criterion", criterion=(">", 1.0)),
        Claim("2.2-zeta-s-estimate", "2.2", "(2.2)",
              "zeta_s = Cs / (2 sqrt(Ks Ms)) ... this method of calculating the damping ratio is only valid at low damping",
              "relative error of the (2.2) estimate 0.05 against the damping ratio -Re(p)/|p| of the body mode of "
              "(2.1) at that Cs (Table 2.1 car)", abs(0.05 / body - 1), kind="criterion", criterion=("<=", 0.15),
              hedged=True,
              note=(f"the body mode's damping ratio is {body:.4f}, not 0.05: the estimate is {0.05 / body - 1:+.0%} off "
                    f"and stays so as damping goes to 0 (the ratio tends to {body / 0.05:.3f}, the share of the body "
                    "mode's motion that stretches the damper), so (2.2) is not 'valid at low damping' in the sense of "
                    "becoming exact; recomputed in the tests from the eigenvalues of an independent model")),
        Claim("2.2-zeta-u-estimate", "2.2", "(2.3)",
              "zeta_u = Cs / (2 sqrt((Ks + Kt) Mu)) ... only valid at low damping",
              "relative error of the (2.3) estimate against the damping ratio of the wheel mode of (2.1), at the Cs "
              "where (2.2) gives 0.05 (Table 2.1 car)", abs(zeta_u / wheel - 1), kind="criterion", criterion=("<=", 0.15),
              hedged=True, note=f"(2.3) gives {zeta_u:.4f}, the wheel mode has {wheel:.4f}"),
        Claim("2.3.1-skyhook-sprung-motion-decreases", "2.3.1", "section 2.3.1 (Fig 2.4, Fig 2.5a)",
              "as C_sky increases, the sprung mass motion decreases",
              f"largest ratio |x2/x_in| (next zeta) / |x2/x_in| (zeta) over 0.01-100 Hz, ideal skyhook, {grid}",
              sky_all, kind="criterion", criterion=("<=", 1.0)),
        Claim("2.3.1-skyhook-tradeoff-eliminated", "2.3.1", "section 2.3.1",
              "the tradeoff between resonance control and high-frequency isolation, common in passive suspensions, "
              "is eliminated",
              f"largest ratio |x2/x_in| (zeta 1) / |x2/x_in| (zeta 0.1) above {2 * w2 * HZ:.1f} Hz, ideal skyhook "
              f"(its body-mode peak falls {sky_peaks[-1] / sky_peaks[0]:.2f}x)", sky_hf,
              kind="criterion", criterion=("<=", 1.0)),
        Claim("2.3.1-skyhook-isolation-near-wn1", "2.3.1", "section 2.3.1, Fig 2.5",
              "as the skyhook damping ratio increases, the resonant transmissibility near omega_n1 decreases, even "
              "to the point of isolation", "largest |x2/x_in| within a factor sqrt(2) of the body mode, ideal skyhook, "
              "zeta 1", sky_peaks[-1], kind="criterion", criterion=("<", 1.0)),
        Claim("2.3.1-skyhook-wn2-increases", "2.3.1", "section 2.3.1, Fig 2.5",
              "but the transmissibility near omega_n2 increases",
              f"unsprung |x1/x_in| peak near the wheel mode, ideal skyhook, zeta 1 over zeta 0.1 ({grid})",
              sky_wheel[-1] / sky_wheel[0], kind="criterion", criterion=(">", 1.0),
              note=(f"the wheel-hop peak falls as the skyhook damping grows ({', '.join(f'{v:.4g}' for v in sky_wheel)} "
                    f"at zeta {ZETAS_CH2}): with nothing between the masses the wheel mode is undamped at C_sky = 0 "
                    "and gains damping through the body; with the section 2.4 representation (coff = 0.2 c) it falls "
                    f"too ({', '.join(f'{v:.3g}' for v in sky_wheel_repr)}). What holds is the comparison with the "
                    f"passive damper at the same zeta (record 2.3.1-skyhook-unsprung-expense); checked in the tests "
                    "with an independent quarter-car model"),
              ),
        Claim("2.3.1-skyhook-between-improves", "2.3.1", "section 2.3.1, Fig 2.5",
              "With the skyhook configuration, isolation in this region [between the two natural frequencies] "
              "actually increases with increasing C_sky",
              f"largest ratio |x2/x_in| (next zeta) / |x2/x_in| (zeta) from {2 * w1 * HZ:.2f} to {w2 / 2 * HZ:.2f} Hz, "
              f"ideal skyhook, {grid}", sky_between, kind="criterion", criterion=("<", 1.0)),
        Claim("2.3.1-skyhook-unsprung-expense", "2.3.1", "section 2.3.1",
              "The skyhook configuration excels at isolating the sprung mass ... at the expense of increased "
              "unsprung mass motion",
              f"smallest ratio of the unsprung wheel-hop peak, ideal skyhook over passive at the same zeta ({grid})",
              sky_vs_passive, kind="criterion", criterion=(">", 1.0)),
        Claim("2.3.2-groundhook-unsprung-damped", "2.3.2", "section 2.3.2, Fig 2.9",
              "The groundhook configuration effectively adds damping to the unsprung mass",
              f"largest ratio of successive unsprung wheel-hop peaks, ideal groundhook, {grid}",
              max(b / a for a, b in zip(gh_wheel, gh_wheel[1:])), kind="criterion", criterion=("<", 1.0)),
        Claim("2.3.2-groundhook-sprung-excess", "2.3.2", "section 2.3.2, Fig 2.9",
              "this performance comes at the cost of excessive sprung mass motion ... and removes it [damping] from "
              "the sprung mass", f"smallest ratio of the sprung body-mode peak, ideal groundhook over passive ({grid})",
              gh_vs_passive, kind="criterion", criterion=(">", 1.0)),
        Claim("2.3.3-hybrid-benefits-both", "2.3.3", "section 2.3.3, Fig 2.11 (zeta 0.3)",
              "hybrid control has been shown to take advantage of the benefits of both skyhook and groundhook control",
              "largest peak of the ideal hybrid (alpha 0.5) over both transmissibilities, over the smaller such "
              "peak of ideal skyhook and groundhook, zeta 0.3", hybrid_worst / others_worst,
              kind="criterion", criterion=("<", 1.0)),
        Claim("2.3.3-hybrid-no-compromise", "2.3.3", "section 2.3.3",
              "hybrid control can divert the damping energy to the bodies in a manner that eliminates the "
              "compromise that is inherent in passive dampers",
              f"largest ratio |x2/x_in| (zeta 1) / |x2/x_in| (zeta 0.1) above {2 * w2 * HZ:.1f} Hz, ideal hybrid "
              "alpha 0.5 (resonance control without losing high-frequency isolation)", hyb_hf,
              kind="criterion", criterion=("<=", 1.0)),
        Claim("2.6-passive-isolation-sqrt2", "2.6", "section 2.6 (Ahmadian [8])",
              "a passive damper can only isolate at frequencies larger than sqrt(2) times the natural frequency of "
              "the suspension, regardless of the magnitude of damping",
              "smallest frequency above which |x2/x_in| < 1, over the undamped body mode of (2.1), passive Table 2.1 "
              "car, zeta_s 0.05 to 2 (40 values)", min(onsets) / w1, kind="criterion", criterion=(">=", SQRT2),
              note=(f"measured against sqrt(Ks/Ms) instead of the coupled body mode the smallest ratio is "
                    f"{min(onsets) / ws1:.3f}; the onset rises with damping, to {max(onsets) / w1:.2f} x the body mode "
                    "at zeta_s 2"),
              alternatives={"against sqrt(Ks/Ms) instead of the body mode": min(onsets) / ws1}),
        Claim("2.6-semiactive-isolation-all-frequencies", "2.6", "section 2.6 (Ahmadian [8])",
              "for a sufficiently large damping ratio, a semiactive damper can provide isolation at all frequencies",
              "largest |x2/x_in| over 0.01-100 Hz, skyhook in the section 2.4 representation (coff 0.2 c, con 2.2 c), "
              "zeta_s 1, Table 2.1 car", sup_repr[1.0], kind="criterion", criterion=("<=", 1.0),
              note=(f"at zeta_s 0.3 the largest value is {sup_repr[0.3]:.4f}; the ideal skyhook (coff = 0) does not "
                    f"isolate at the wheel hop ({sup_ideal:.1f} at zeta 1)")),
        *chapter_2_5(),
    ]


def chapter_2_5() -> list[Claim]:
    rel = 0.0
    rel_cs = 0.0
    for car in FORMULA_CARS:
        m = {k: car[k] for k in ("ms", "mu", "ks", "ku")}
        for cs in (car["coff"], car["con"]):
            rel = max(rel, abs(_index("acceleration", cs=cs, car=m) / printed.comfort_index_2_16(**m, cs=cs) - 1))
        rel_cs = max(rel_cs, abs(float(optimal_passive_damping(**m)["acceleration"]) / printed.comfort_cs_2_5(**m) - 1))
    cs = 980.0
    h = 1e-4
    elastic = min(
        math.log(_index("acceleration", cs=cs, car={**CAR, "ks": CAR["ks"] * (1 + h)}) /
                 _index("acceleration", cs=cs, car={**CAR, "ks": CAR["ks"] * (1 - h)})) / (2 * h),
        math.log(_index("acceleration", cs=cs, car={**CAR, "ku": CAR["ku"] * (1 + h)}) /
                 _index("acceleration", cs=cs, car={**CAR, "ku": CAR["ku"] * (1 - h)})) / (2 * h))
    soft = {**CAR, "ks": CAR["ks"] / 1000}
    best_soft = _index("acceleration", cs=float(optimal_passive_damping(**soft)["acceleration"]), car=soft)
    best = _index("acceleration", cs=float(optimal_passive_damping(**CAR)["acceleration"]))
    cars = f"{len(FORMULA_CARS)} cars (studies.claims_quarter_car.FORMULA_CARS)"
    return [
        Claim("2.5-comfort-index-formula", "2.5", "(2.16)",
              "int |x2''/x_in'|^2 dw = pi (Cs^2 Kt + Ks^2 (Ms + MU)) / (Cs Ms^2)",
              f"largest relative difference between (2.16) as printed and the engine's passive comfort index, {cars}, "
              "Cs = their coff and con", rel, kind="criterion", criterion=("<=", 1e-10)),
        Claim("2.5-comfort-cs-formula", "2.5", "section 2.5 below (2.16) (and Table 5.2, first row)",
              "minimizing the expression shown in (2.16) yields a non trivial solution: Cs = Ks sqrt((Ms + MU)/Kt)",
              f"largest relative difference between the printed Cs and the engine's comfort optimum, {cars}",
              rel_cs, kind="criterion", criterion=("<=", 1e-10)),
        Claim("2.5-comfort-small-springs", "2.5", "section 2.5 below (2.16)",
              "Taking both Ks and Kt as small as possible would therefore minimize the performance index associated "
              "with comfort",
              "smaller of d ln J / d ln Ks and d ln J / d ln Kt of the comfort index J, Table 3.1 car, Cs = 980 N s/m "
              "(central differences)", elastic, kind="criterion", criterion=(">", 0.0)),
        Claim("2.5-comfort-trivial-optimum", "2.5", "section 2.5 below (2.16)",
              "(2.16) shows that minimizing the performance index associated with comfort yields Ks = 0 and Cs = 0",
              "comfort index at its optimal Cs with Ks / 1000, over that with the Table 3.1 Ks (Ms, Mu, Kt fixed)",
              best_soft / best, kind="criterion", criterion=("<", 0.01),
              note="the optimal Cs = Ks sqrt((Ms+Mu)/Kt) falls with Ks, so the infimum is at Ks = Cs = 0"),
    ]


# ---------------------------------------------------------------------------------
# Chapter 3: Table 3.1 car, Figs 3.2-3.8
# ---------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def ch3_response(response, policy, level):
    """``|H(j OMEGA)|`` of the Table 3.1 car at level A, B or C of section 3.3."""
    damper = qc._section_3_3_damper(policy, level)
    return np.abs(frequency_response(response, OMEGA, **CAR, **damper))


def ch3_index(response, policy, level):
    return float(mean_square(**CAR, **qc._section_3_3_damper(policy, level))[response])


@functools.lru_cache(maxsize=None)
def tradeoff():
    """Dimensionless rms (3.20)-(3.22) on the Figs 3.5-3.7 grid, per policy."""
    return {p: qc.tradeoff_curves(p, zeta_s=ZETA_S) for p in POLICIES}


def _interior_minima(values):
    """Number of rows whose minimum is strictly inside the grid."""
    i = np.argmin(values, axis=-1)
    return int(np.sum((i > 0) & (i < values.shape[-1] - 1)))


_FIGURE = {"acceleration": "3.2", "suspension": "3.3", "tire": "3.4"}
_WORDS = {"acceleration": "the vertical acceleration", "suspension": "the suspension displacement",
          "tire": "the tire displacement"}
_SYMBOL = {"acceleration": "E[x2''^2]", "suspension": "E[x1^2]", "tire": "E[x3^2]"}


def _frequency_figure_claims(response) -> list[Claim]:
    fig = _FIGURE[response]
    loc = f"section 3.3, Fig {fig}"
    words = _WORDS[response]
    pairs, fails, local = 0, [], True
    band_ws = (OMEGA >= WS / SQRT2) & (OMEGA <= WS * SQRT2)
    for policy in POLICIES:
        for level in "AB":
            h = ch3_response(response, policy, level)
            w_peak = float(OMEGA[np.argmax(h)])
            if WS / SQRT2 <= w_peak <= WS * SQRT2:
                pairs += 1
            else:
                fails.append(f"{policy} {level} peaks at {w_peak:.1f} rad/s")
                inner = np.nonzero(band_ws[1:-1] & (h[1:-1] > h[:-2]) & (h[1:-1] >= h[2:]))[0]
                local &= inner.size > 0
    near = {(p, lvl): band_peak(OMEGA, ch3_response(response, p, lvl), WS) for p in POLICIES for lvl in "ABC"}
    near_u = {(p, lvl): band_peak(OMEGA, ch3_response(response, p, lvl), WU) for p in POLICIES for lvl in "ABC"}
    steps = [(p, a, b) for p in POLICIES for a, b in (("A", "B"), ("B", "C"))]
    rise_s = max(near[p, b] / near[p, a] for p, a, b in steps)
    rise_u = max(near_u[p, b] / near_u[p, a] for p, a, b in steps)
    sky_lowest = sum(near["skyhook", lvl] <= min(near[p, lvl] for p in POLICIES) for lvl in "ABC")
    considered = ("skyhook", "hybrid") if response == "suspension" else POLICIES
    counter = [(p, a, b) for p, a, b in steps if p in considered
               and near[p, b] < near[p, a] and ch3_index(response, p, b) > ch3_index(response, p, a)]
    not_best = sum(any(ch3_index(response, p, lvl) < ch3_index(response, "skyhook", lvl) for p in POLICIES)
                   for lvl in "ABC")
    tag = f"3.3-fig{fig}"
    band = "within a factor sqrt(2) of ws = 8.165 rad/s"
    rise_note = ", ".join(f"{p} {a}->{b}: {near[p, b] / near[p, a]:.3f}" for p, a, b in steps if near[p, b] >= near[p, a])
    rise_u_note = ", ".join(f"{p} {a}->{b}: {near_u[p, b] / near_u[p, a]:.4f}" for p, a, b in steps
                            if near_u[p, b] >= near_u[p, a])
    lowest_note = ", ".join(f"{lvl}: " + min(POLICIES, key=lambda p: near[p, lvl]) for lvl in "ABC")
    return [
        Claim(f"{tag}-peak-at-ws", "3.3", loc,
              f"the value of {words} at the sprung mass natural frequency omega_s, which is the peak value for every "
              "configuration ... unless the damping is too high",
              "number of (configuration, level A or B) pairs, of 8, whose largest |H| over 0.1-1e4 rad/s lies "
              f"{band}", pairs, kind="criterion", criterion=("==", 8),
              note=(("the global peak is elsewhere for " + "; ".join(fails) + " (the wheel hop near wu = 66.7 "
                     "rad/s); " + ("each of them has a lower local peak near ws" if local else
                                   "not all of them have even a local peak near ws")
                     + "; checked in the tests with an independent model") if fails else "")),
        Claim(f"{tag}-damping-lowers-ws", "3.3", loc,
              f"Figure {fig} shows that increasing the damping reduces the value of {words} at the sprung mass "
              "natural frequency omega_s",
              f"largest ratio of successive levels (A to B, B to C) of the largest |H| {band}, over the four "
              "configurations", rise_s, kind="criterion", criterion=("<", 1.0),
              note=(f"it rises for {rise_note}; checked in the tests with an independent quarter-car model"
                    if rise_note else "")),
        Claim(f"{tag}-damping-lowers-wu", "3.3", loc,
              f"It also reduces the value of {words} at the unsprung mass natural frequency omega_u",
              "largest ratio of successive levels of the largest |H| within a factor sqrt(2) of wu = 66.67 rad/s, "
              "over the four configurations", rise_u, kind="criterion", criterion=("<", 1.0),
              note=(f"it does not fall for {rise_u_note}" + (
                  "; at exactly w = wu the passive acceleration is |H| = wu Mu/Ms = 10.0 1/s whatever the damping"
                  if response == "acceleration" else "") + "; checked in the tests with an independent model")
              if rise_u_note else ""),
        Claim(f"{tag}-skyhook-lowest-at-ws", "3.3", loc,
              f"the skyhook configuration is the one that needs to be chosen in order to minimize {words} at the "
              "sprung mass natural frequency",
              f"number of levels (A, B, C) at which skyhook has the lowest largest |H| {band}", sky_lowest,
              kind="criterion", criterion=("==", 3),
              note=(f"lowest near ws: {lowest_note}; checked in the tests with an independent model"
                    if sky_lowest != 3 else "")),
        Claim(f"{tag}-area-not-peak", "3.3", loc,
              f"the area under the curve does not necessarily decrease with a reduced peak value of {words}"
              + (" for the skyhook and the hybrid configuration" if response == "suspension" else ""),
              "number of damping steps (A to B, B to C" + (", skyhook and hybrid" if response == "suspension" else
                                                           ", four configurations")
              + f") where the peak {band} falls but the index {_SYMBOL[response]} rises", len(counter),
              kind="criterion", criterion=(">=", 1),
              note="; ".join(f"{p} {a}->{b}" for p, a, b in counter)),
        Claim(f"{tag}-skyhook-not-best-index", "3.3", loc,
              f"However, the skyhook control policy may not be the best one for minimizing {_SYMBOL[response]}",
              f"number of levels (A, B, C) at which another configuration has a lower {_SYMBOL[response]} than skyhook",
              not_best, kind="criterion", criterion=(">=", 1)),
    ]


def chapter_3_numbers() -> list[Claim]:
    w = qc.natural_frequencies(**CAR)
    loc = "section 3.3 below Table 3.1"
    claims = [
        Claim("3.3-ws", "3.3", loc, "omega_s = sqrt(Ks/Ms) = 8.165 rad/s", "sprung-mass natural frequency sqrt(Ks/Ms)",
              w["sprung"], "rad/s", printed="8.165"),
        Claim("3.3-ws-hz", "3.3", loc, "(or 1.3 Hz)", "sprung-mass natural frequency", w["sprung"] * HZ, "Hz",
              printed="1.3"),
        Claim("3.3-wu", "3.3", loc, "omega_u = sqrt(Ku/Mu) = 66.666 rad/s",
              "unsprung-mass natural frequency sqrt(Ku/Mu)", w["unsprung"], "rad/s", printed="66.666",
              note="sqrt(160000/36) = 66.6667 rad/s: the printed digits are truncated, not rounded"),
        Claim("3.3-wu-hz", "3.3", loc, "(or 10.6 Hz)", "unsprung-mass natural frequency", w["unsprung"] * HZ, "Hz",
              printed="10.6"),
        Claim("3.3-rm", "3.3", "section 3.3, text on Fig 3.5",
              "The mass ratio is chosen to be rm = 0.15 so that it matches the model parameters of Table 3.1",
              "mass ratio Mu/Ms of Table 3.1", CAR["mu"] / CAR["ms"], printed="0.15"),
        Claim("3.3-rk", "3.3", "section 3.3, text on Fig 3.5", "The figures of section 5.4 will plot results ... "
              "for rk = 10", "stiffness ratio Ku/Ks of Table 3.1", CAR["ku"] / CAR["ks"], printed="10"),
        Claim("3.3-con-minus-coff", "3.3", "section 3.3",
              "These relationships also yield (Con - Coff) = 2 Cs", "(Con - Coff)/Cs with Con = 2.2 Cs, Coff = 0.2 Cs "
              "at configuration B (2156, 196, 980 N s/m)", (2156.0 - 196.0) / 980.0, printed="2"),
    ]
    for name, level in qc.CONFIGURATIONS.items():
        claims.append(Claim(f"3.3-{name}-zeta-s", "3.3", "section 3.3, damping levels",
                            f"Cs = {level['cs']:g} N.s/m: the corresponding damping ratio is zeta_s = {level['zeta_s']:.3f}",
                            f"configuration {name}: zeta_s of Cs = {level['cs']:g} N s/m", level["cs"] / CRITICAL,
                            printed=f"{level['zeta_s']:.3f}"))
        claims.append(Claim(f"3.3-{name}-zeta-on", "3.3", "section 3.3, damping levels (and (5.25))",
                            f"Con = {level['con']:g} N.s/m ... (i.e., zeta_on = {2.2 * level['zeta_s']:.3f}",
                            f"configuration {name}: zeta_on of Con = {level['con']:g} N s/m", level["con"] / CRITICAL,
                            printed=f"{2.2 * level['zeta_s']:.3f}"))
        claims.append(Claim(f"3.3-{name}-zeta-off", "3.3", "section 3.3, damping levels (and (5.26))",
                            f"Coff = {level['coff']:g} N.s/m (i.e., ... zeta_off = {0.2 * level['zeta_s']:.3f})",
                            f"configuration {name}: zeta_off of Coff = {level['coff']:g} N s/m",
                            level["coff"] / CRITICAL, printed=f"{0.2 * level['zeta_s']:.3f}"))
    ks5, ks20 = CAR["ku"] / 5.0, CAR["ku"] / 20.0
    claims.append(Claim(
        "3.3-rk-5-softly-sprung", "3.3", "section 3.3, text on Fig 3.5",
        "A stiffness ratio of 5 corresponds to a softly sprung car ... A stiffness ratio of 20 corresponds to a "
        "stiffly sprung sports car", "suspension stiffness Ks = Ku/rk at rk = 5 over that at rk = 20 (same tire)",
        ks5 / ks20, kind="criterion", criterion=("<", 1.0),
        note=(f"with rk = Ku/Ks (3.16), rk = 5 is the stiffer suspension (Ks = {ks5:.0f} N/m, sqrt(Ks/Ms) = "
              f"{math.sqrt(ks5 / CAR['ms']) * HZ:.2f} Hz with the Table 3.1 tire) and rk = 20 the softer ({ks20:.0f} N/m, "
              f"{math.sqrt(ks20 / CAR['ms']) * HZ:.2f} Hz); the labels are swapped (the chapter's statements about "
              "'lightly' and 'stiffly sprung' cars use them, see 3.3-fig3.5-skyhook-*)")))
    return claims


def chapter_3_passive_extras() -> list[Claim]:
    ratios = qc.section_3_4_ratios()["ratios"]
    zs = np.geomspace(0.05, 1.0, 40)
    worst = 0.0
    omega = np.sort(np.append(OMEGA, WL))
    for a, b in zip(zs, zs[1:]):
        ha = np.abs(frequency_response("suspension", omega, **CAR, coff=a * CRITICAL, con=a * CRITICAL, alpha=0.5))
        hb = np.abs(frequency_response("suspension", omega, **CAR, coff=b * CRITICAL, con=b * CRITICAL, alpha=0.5))
        worst = max(worst, float(np.max(hb / ha)))
    pas = qc.tradeoff_curves("passive", rk=[10.0], zeta_s=[0.05, 0.25, 1.0])
    acc, sus = pas["acceleration"][0], pas["suspension"][0]
    t = tradeoff()
    return [
        Claim("3.3-fig3.5-passive-A-to-B", "3.3", "section 3.3, Fig 3.5",
              "for the passive suspension, increasing the damping from a low value (A for rk = 10) to a midrange "
              "value (B for rk = 10) results in both a lower rms suspension deflection and in a lower rms vertical "
              "acceleration", "larger of the ratios B/A of the rms acceleration (3.20) and rms travel (3.21), "
              "passive, rm 0.15, rk 10", max(acc[1] / acc[0], sus[1] / sus[0]), kind="criterion", criterion=("<", 1.0)),
        Claim("3.3-fig3.5-passive-B-to-C-travel", "3.3", "section 3.3, Fig 3.5",
              "Increasing the damping even more until a high value is reached (C for rk = 10) results in a lower "
              "rms suspension deflection", "ratio C/B of the rms travel (3.21), passive, rk 10", sus[2] / sus[1],
              kind="criterion", criterion=("<", 1.0)),
        Claim("3.3-fig3.5-passive-B-to-C-acceleration", "3.3", "section 3.3, Fig 3.5",
              "but in a higher rms vertical acceleration", "ratio C/B of the rms acceleration (3.20), passive, rk 10",
              acc[2] / acc[1], kind="criterion", criterion=(">", 1.0)),
        Claim("3.3-passive-travel-every-frequency", "3.3", "section 3.3 on Figs 3.2-3.3",
              "For the passive configuration, increasing the damping reduces the suspension displacement at "
              "frequencies close to omega_s and omega_u, and does not increase it at any frequency",
              "largest ratio |H_susp| (next Cs) / |H_susp| (Cs) over 0.1-1e4 rad/s and at sqrt(Ku/(Ms+Mu)), passive "
              "Table 3.1 car, zeta_s 0.05 to 1 (40 values); 1 + 1e-9 allows round-off", worst, kind="criterion",
              criterion=("<=", 1.0 + 1e-9),
              note=(f"the ratio is exactly 1 at w_L = sqrt(Ku/(Ms+Mu)) = {WL:.2f} rad/s, where every passive damper "
                    f"gives |H_susp| = w_L (Ms+Mu)^2/(Ku Ms) = {HL:.4f} s (record 5.3.3-suspension-always-reducible)")),
        Claim("3.3-passive-travel-always-reduced", "3.3", "section 3.3, Fig 3.5",
              "The rms suspension travel is therefore always reduced when damping increases",
              "largest relative rise of the passive rms travel (3.21) between successive zeta_s on the Fig 3.5 grid",
              largest_relative_rise(t["passive"]["suspension"]), plot_margin=0.01, kind="criterion", criterion=("<=", 0.0)),
        Claim("3.3-passive-acceleration-optimum", "3.3", "section 3.3, Fig 3.5",
              "An optimal damping ratio minimizing the rms acceleration can therefore be associated with any given "
              "suspension stiffness", "number of the 7 stiffness ratios whose passive rms acceleration has its "
              "minimum strictly inside zeta_s 0.05-1", _interior_minima(t["passive"]["acceleration"]),
              kind="criterion", criterion=("==", 7)),
        Claim("3.4-acceleration", "3.4", "section 3.4, Fig 3.8",
              "the hybrid configuration (alpha = 0.5) reduces the rms acceleration of the sprung mass by half",
              "rms acceleration, hybrid / passive at configuration B (rm 0.15, rk 10)", ratios["acceleration"],
              kind="about", printed="0.5"),
        Claim("3.4-suspension-reduced", "3.4", "section 3.4, Fig 3.8",
              "and also reduces the rms suspension travel ... in smaller proportions",
              "rms suspension travel, hybrid / passive at configuration B", ratios["suspension"],
              kind="criterion", criterion=("<", 1.0), note=f"a reduction of {1 - ratios['suspension']:.1%}"),
        Claim("3.4-tire-reduced", "3.4", "section 3.4, Fig 3.8",
              "and the rms tire displacements in smaller proportions",
              "rms tire deflection, hybrid / passive at configuration B", ratios["tire"],
              kind="criterion", criterion=("<", 1.0), note=f"a reduction of {1 - ratios['tire']:.1%}"),
    ]


def _fraction_lower(p, keys, others, t):
    ok = np.ones_like(t[p]["acceleration"], dtype=bool)
    for o in others:
        for k in keys:
            ok &= t[p][k] < t[o][k]
    return float(np.mean(ok))


def _product_rank(keys, t):
    product = np.array([np.prod([t[p][k] for k in keys], axis=0) for p in POLICIES])
    return np.argsort(np.argsort(product, axis=0), axis=0)  # 0 = best


def _curve_spread(x, y):
    """Largest factor between the rk curves of ``y`` at equal ``x`` (log interpolation)."""
    lx, ly = np.log(x), np.log(y)
    lo, hi = np.max(lx.min(axis=1)), np.min(lx.max(axis=1))
    grid = np.linspace(lo, hi, 200)
    curves = np.array([np.interp(grid, lx[i][np.argsort(lx[i])], ly[i][np.argsort(lx[i])]) for i in range(len(lx))])
    return float(np.exp(np.max(curves.max(axis=0) - curves.min(axis=0))))


def chapter_3_tradeoffs() -> list[Claim]:
    t = tradeoff()
    grid = "rm 0.15, rk 5-20 (7 values), zeta_s 0.05-1 (200 log-spaced), 0.2/2.2 rule"
    rise = {p: {k: largest_relative_rise(t[p][k]) for k in INDICES} for p in POLICIES}
    rows = {p: {k: np.max(np.diff(t[p][k], axis=1) / t[p][k][:, :-1], axis=1) for k in INDICES} for p in POLICIES}
    argmin = {p: {k: ZETA_S[np.argmin(t[p][k], axis=1)] for k in INDICES} for p in POLICIES}
    both = [p for p in POLICIES if rise[p]["acceleration"] <= 0 and rise[p]["suspension"] <= 0]
    hyb20 = t["hybrid"]["acceleration"][-1]
    high = ZETA_S >= 0.5
    acc_max = np.max([t[p]["acceleration"] for p in POLICIES], axis=0)
    tire_max = np.max([t[p]["tire"] for p in POLICIES], axis=0)
    gh_high = float(np.mean((t["groundhook"]["acceleration"] >= acc_max)[:, high]))
    sky_high = float(np.mean((t["skyhook"]["tire"] >= tire_max)[:, high]))
    spreads = {p: _curve_spread(t[p]["suspension"], t[p]["tire"]) for p in POLICIES}
    spreads_35 = {p: _curve_spread(t[p]["suspension"], t[p]["acceleration"]) for p in POLICIES}
    rank_as = _product_rank(("acceleration", "suspension"), t)
    semi = ("groundhook", "skyhook")
    all3 = _fraction_lower("hybrid", INDICES, semi, t)
    product3 = np.array([np.prod([t[p][k] for k in INDICES], axis=0) for p in ("groundhook", "hybrid", "skyhook")])
    all3_product = float(np.mean(np.argmin(product3, axis=0) == 1))
    passenger = float(np.mean((t["hybrid"]["acceleration"] < t["passive"]["acceleration"])
                              & (t["hybrid"]["tire"] <= t["passive"]["tire"])
                              & (t["hybrid"]["suspension"] <= t["passive"]["suspension"])))
    w_low, w_mid = 1.0, math.sqrt(WS * WU)
    low_ratio = min(abs(frequency_response("tire", w_low, **CAR, **qc._section_3_3_damper(p, "C")))
                    / abs(frequency_response("tire", w_low, **CAR, **qc._section_3_3_damper(p, "B")))
                    for p in ("groundhook", "hybrid"))
    mid_ratio = (abs(frequency_response("tire", w_mid, **CAR, **qc._section_3_3_damper("passive", "C")))
                 / abs(frequency_response("tire", w_mid, **CAR, **qc._section_3_3_damper("passive", "B"))))
    loc5, loc6, loc7 = "section 3.3, Fig 3.5", "section 3.3, Fig 3.6", "section 3.3, Fig 3.7"
    return [
        Claim("3.3-fig3.5-groundhook-acceleration-falls", "3.3", f"{loc5} (and Fig 3.6)",
              "increasing the damping always results in a lower rms vertical acceleration for the groundhook ... "
              "configurations", f"largest relative rise of the groundhook rms acceleration between successive zeta_s, {grid}",
              rise["groundhook"]["acceleration"], plot_margin=0.01, kind="criterion", criterion=("<=", 0.0)),
        Claim("3.3-fig3.5-hybrid-acceleration-falls", "3.3", f"{loc5} (and Fig 3.6)",
              "increasing the damping always results in a lower rms vertical acceleration for the ... hybrid "
              "configurations", f"largest relative rise of the hybrid rms acceleration between successive zeta_s, {grid}",
              rise["hybrid"]["acceleration"], plot_margin=0.01, kind="criterion", criterion=("<=", 0.0),
              note=(f"it falls everywhere except on the rk = 20 curve above zeta_s = {ZETA_S[np.argmin(hyb20)]:.3f}, "
                    f"where it rises by {hyb20[-1] / hyb20.min() - 1:.2%} up to zeta_s = 1: too little to see on "
                    "Fig 3.5, so the reading of the figure holds, but 'always' is not exact")),
        Claim("3.3-fig3.5-skyhook-acceleration-rk5", "3.3", f"{loc5} (and Fig 3.6)",
              "For the skyhook configuration, increasing the damping always results in a lower rms vertical "
              "acceleration for lightly sprung suspensions",
              "largest relative rise of the skyhook rms acceleration along the rk = 5 curve (the thesis's 'softly "
              "sprung' end, record 3.3-rk-5-softly-sprung)", float(rows["skyhook"]["acceleration"][0]),
              plot_margin=0.01, kind="criterion", criterion=("<=", 0.0),
              note="in the thesis's labels; physically rk = 5 is the stiffest suspension of the figure"),
        Claim("3.3-fig3.5-skyhook-acceleration-rk20", "3.3", f"{loc5} (and Fig 3.6)",
              "but for stiffly sprung suspensions, increasing the damping when the damping ratio is already high "
              "results in a higher rms vertical acceleration",
              "largest relative rise of the skyhook rms acceleration along the rk = 20 curve (the thesis's "
              "'stiffly sprung' end)", float(rows["skyhook"]["acceleration"][-1]), plot_margin=0.01, kind="criterion", criterion=(">", 0.0),
              note=(f"the skyhook optimum falls from zeta_s {argmin['skyhook']['acceleration'][1]:.3f} at rk 7.5 to "
                    f"{argmin['skyhook']['acceleration'][-1]:.3f} at rk 20; in the thesis's labels")),
        Claim("3.3-fig3.5-groundhook-travel-falls", "3.3", loc5,
              "increasing the damping always results in a lower rms suspension deflection for the groundhook "
              "configuration", f"largest relative rise of the groundhook rms travel, {grid}",
              rise["groundhook"]["suspension"], plot_margin=0.01, kind="criterion", criterion=("<=", 0.0)),
        Claim("3.3-fig3.5-travel-reversal-order", "3.3", loc5,
              "As damping values gets high, this trend is reversed for the for the skyhook configuration, and then "
              "for the hybrid configuration as the damping gets even higher",
              "smallest over rk of zeta_s minimising the hybrid rms travel over that minimising the skyhook's",
              float(np.min(argmin["hybrid"]["suspension"] / argmin["skyhook"]["suspension"])),
              kind="criterion", criterion=(">", 1.0)),
        Claim("3.3-fig3.5-travel-optimum", "3.3", loc5,
              "An optimal damping ratio minimizing the rms suspension travel can therefore be associated with any "
              "given suspension stiffness for the hybrid configuration and the skyhook configuration",
              "number of the 14 (rk, configuration) curves, hybrid and skyhook, whose rms travel has its minimum "
              "strictly inside zeta_s 0.05-1",
              _interior_minima(t["hybrid"]["suspension"]) + _interior_minima(t["skyhook"]["suspension"]),
              kind="criterion", criterion=("==", 14)),
        Claim("3.3-fig3.5-groundhook-only-both-fall", "3.3", loc5,
              "the groundhook configuration is the one that always results in both a lower rms vertical "
              "acceleration of the sprung mass and a lower rms suspension displacement when the damping is increased",
              "number of the four configurations whose rms acceleration and rms travel both fall at every step of "
              f"the grid ({grid})", len(both), kind="criterion", criterion=("==", 1),
              note=f"the one: {', '.join(both)}"),
        Claim("3.3-fig3.5-hybrid-best", "3.3", loc5,
              "The hybrid configuration is the one that yields the best results for most of the stiffness and damping "
              "ratios when the objective is to minimize the rms vertical acceleration and the rms suspension "
              "displacement at the same time",
              f"share of the grid ({grid}) where hybrid is below both skyhook and groundhook in rms acceleration and "
              "rms travel at the same zeta_s", _fraction_lower("hybrid", ("acceleration", "suspension"), semi, t),
              kind="criterion", criterion=(">", 0.5),
              note=f"below the passive car too on {_fraction_lower('hybrid', ('acceleration', 'suspension'), semi + ('passive',), t):.0%}"),
        Claim("3.3-fig3.5-skyhook-second", "3.3", loc5,
              "In this regard, skyhook control can be ranked as the second best, among our control policies",
              f"share of the grid ({grid}) where skyhook ranks second of the four by the product rms acceleration x "
              "rms travel (closeness to the bottom left corner)", float(np.mean(rank_as[3] == 1)),
              kind="criterion", criterion=(">", 0.5),
              note=f"hybrid ranks first on {np.mean(rank_as[2] == 0):.0%}"),
        Claim("3.3-fig3.6-skyhook-tire-falls", "3.3", loc6,
              "The influence of damping on the rms tire deflection for the skyhook configuration is simple: "
              "increasing the damping decreases the rms tire deflection",
              f"largest relative rise of the skyhook rms tire deflection (3.22), {grid}", rise["skyhook"]["tire"],
              plot_margin=0.01, kind="criterion", criterion=("<=", 0.0)),
        Claim("3.3-fig3.6-tire-optimum", "3.3", loc6,
              "[passive, groundhook and hybrid] Increasing damping results in a lower rms tire deflection until a "
              "certain value is reached; then the rms tire deflection increases with the damping",
              "number of the 21 (rk, configuration) curves, passive, groundhook and hybrid, whose rms tire deflection "
              "has its minimum strictly inside zeta_s 0.05-1",
              sum(_interior_minima(t[p]["tire"]) for p in ("passive", "groundhook", "hybrid")),
              kind="criterion", criterion=("==", 21)),
        Claim("3.3-fig3.4-tire-low-frequency", "3.3", "section 3.3 on Figs 3.4 and 3.6",
              "when damping is increased too much, it is more than compensated by the increase in tire deflection at "
              "low frequencies for the groundhook and hybrid configuration",
              "smaller of |H_tire(1 rad/s)| at C over that at B, groundhook and hybrid", low_ratio,
              kind="criterion", criterion=(">", 1.0)),
        Claim("3.3-fig3.4-tire-between-passive", "3.3", "section 3.3 on Figs 3.4 and 3.6",
              "and by the increase in tire deflection between omega_s and omega_u for the passive case",
              f"|H_tire| at sqrt(ws wu) = {w_mid:.1f} rad/s at C over that at B, passive", mid_ratio,
              kind="criterion", criterion=(">", 1.0)),
        Claim("3.3-fig3.6-hybrid-best", "3.3", loc6,
              "Figure 3.6 shows that the hybrid configuration is the one that yields the best results for most of the "
              "stiffness and damping ratios when the objective is to minimize both the rms acceleration and rms tire "
              "deflection at the same time",
              f"share of the grid ({grid}) where hybrid is below both skyhook and groundhook in rms acceleration and "
              "rms tire deflection", _fraction_lower("hybrid", ("acceleration", "tire"), semi, t),
              kind="criterion", criterion=(">", 0.5)),
        Claim("3.3-fig3.6-groundhook-high-damping", "3.3", loc6,
              "The groundhook and the skyhook policies would not be used for high damping ratios: the groundhook "
              "configuration yields very high accelerations",
              "share of the grid with zeta_s >= 0.5 where groundhook has the highest rms acceleration of the four",
              gh_high, kind="criterion", criterion=(">", 0.5),
              note=(f"at high damping the groundhook acceleration is below the passive and skyhook ones (it falls "
                    f"with damping, record 3.3-fig3.5-groundhook-acceleration-falls; it is highest of the four on "
                    f"{np.mean((t['groundhook']['acceleration'] >= acc_max)[:, ZETA_S <= 0.1]):.0%} of zeta_s <= 0.1): "
                    f"its penalty is at low damping; at zeta_s = 1 it is "
                    f"{np.min(t['groundhook']['acceleration'][:, -1] / t['hybrid']['acceleration'][:, -1]):.2f}-"
                    f"{np.max(t['groundhook']['acceleration'][:, -1] / t['hybrid']['acceleration'][:, -1]):.2f} x the "
                    "hybrid's; checked in the tests with an independent model")),
        Claim("3.3-fig3.6-skyhook-high-damping", "3.3", loc6,
              "and the skyhook configuration yields very high tire deflections",
              "share of the grid with zeta_s >= 0.5 where skyhook has the highest rms tire deflection of the four",
              sky_high, kind="criterion", criterion=(">", 0.5)),
        Claim("3.3-fig3.7-rk-insensitive", "3.3", loc7,
              "relationship between rms tire deflection and rms suspension travel is not affected much by the "
              "stiffness ratio",
              "largest factor between the rk curves of rms tire deflection at equal rms travel, over the four "
              "configurations (log interpolation)", max(spreads.values()), kind="criterion", criterion=("<=", 1.15),
              hedged=True,
              note=("factor by configuration: " + ", ".join(f"{p} {v:.2f}" for p, v in spreads.items())
                    + "; for comparison the rk curves of Fig 3.5 (acceleration at equal travel) differ by "
                    + ", ".join(f"{v:.2f}" for v in spreads_35.values())
                    + ": only the passive curves collapse; checked in the tests with an independent model")),
        Claim("3.3-fig3.7-hybrid-best", "3.3", loc7,
              "the hybrid configuration is the one that yields the best results for most of the stiffness and damping "
              "ratios when the objective is to minimize both the rms tire deflection and rms suspension travel",
              f"share of the grid ({grid}) where hybrid is below both skyhook and groundhook in rms tire deflection "
              "and rms travel", _fraction_lower("hybrid", ("tire", "suspension"), semi, t),
              kind="criterion", criterion=(">", 0.5)),
        Claim("3.4-hybrid-better-all-three", "3.4", "section 3.4 (on Figs 3.5-3.7); section 6.1",
              "Figures 3.5-3.7 show that the hybrid configuration clearly yields better results than skyhook and "
              "groundhook configurations when the objective is to minimize the rms vertical acceleration ..., the rms "
              "tire deflection, and the rms suspension travel at the same time",
              f"share of the grid ({grid}) where hybrid has the smallest product of the three rms of the three "
              "semiactive configurations", all3_product, kind="criterion", criterion=("==", 1.0),
              note=f"hybrid is below both in all three rms at once on {all3:.0%} of the grid"),
        Claim("3.4-most-passenger-cars", "3.4", "section 3.4; section 6.1; abstract",
              "using semiactive suspensions with the hybrid configuration yields a much better comfort than a "
              "passive suspension, without reducing the road-holding quality or increasing the suspension "
              "displacement for most passenger cars",
              f"share of the grid ({grid}) where hybrid has a lower rms acceleration and no higher rms tire "
              "deflection and rms travel than the passive car at the same zeta_s", passenger,
              kind="criterion", criterion=(">", 0.5),
              note=(f"lower acceleration on {np.mean(t['hybrid']['acceleration'] < t['passive']['acceleration']):.0%}, "
                    f"tire no higher on {np.mean(t['hybrid']['tire'] <= t['passive']['tire']):.0%}, travel no higher on "
                    f"{np.mean(t['hybrid']['suspension'] <= t['passive']['suspension']):.0%}")),
    ]


def chapter_3() -> list[Claim]:
    samples = []
    for car in FORMULA_CARS:
        m = {k: car[k] for k in ("ms", "mu", "ks", "ku")}
        samples.append((m, car))
    limit = 0.0
    for m, car in samples:
        c = car["coff"]
        ref = {k: float(v) for k, v in mean_square(**m, coff=c, con=c, alpha=0.0).items()}
        for a in (0.5, 1.0):
            other = mean_square(**m, coff=c, con=c, alpha=a)
            limit = max(limit, max(abs(float(other[k]) / ref[k] - 1) for k in ref))
        limit = max(limit, abs(ref["acceleration"] / printed.comfort_index_2_16(**m, cs=c) - 1))
    omega = np.geomspace(0.1, 1e4, 301)
    rel_h = 0.0
    rel_i = 0.0
    rel_d = 0.0
    for m, car in samples:
        for name in INDICES:
            h = frequency_response(name, omega, **car)
            p = printed.transfer_3_8_to_3_10(name, omega, **car)
            rel_h = max(rel_h, float(np.max(np.abs(h / p - 1))))
            num = printed.numerators_3_8_to_3_10(**car)[name]
            a = list(num) + [0.0] * (4 - len(num))
            rel_i = max(rel_i, abs(printed.quartic_integral_3_11(a, printed.d_sa(**car)) / float(mean_square(**car)[name]) - 1))
        ms_ = mean_square(**car)
        wu = math.sqrt(m["ku"] / m["mu"])
        crit = 2 * math.sqrt(m["ks"] * m["ms"])
        lhs = {"acceleration": math.sqrt(float(ms_["acceleration"]) / (math.pi * wu**3)),
               "suspension": math.sqrt(float(ms_["suspension"]) * wu / math.pi),
               "tire": math.sqrt(float(ms_["tire"]) * wu / math.pi)}
        d = dimensionless_rms(m["mu"] / m["ms"], m["ku"] / m["ks"], car["coff"] / crit, car["con"] / crit, car["alpha"])
        rel_d = max(rel_d, max(abs(lhs[k] / float(d[k]) - 1) for k in lhs))
    cars = f"{len(FORMULA_CARS)} cars (FORMULA_CARS)"
    return [
        Claim("3.1-passive-limit", "3.1", "section 3.1",
              "All the results obtained in [1] for the quarter-car model can be re-derived by taking the results "
              "obtained for the semiactive model and replacing Coff by Cs and Con by Cs",
              f"largest relative spread over alpha (0, 0.5, 1) of the six mean squares with coff = con = Cs, and "
              f"relative difference of the comfort index from (2.16), {cars}", limit,
              kind="criterion", criterion=("<=", 1e-10)),
        Claim("3.2-transfer-functions", "3.2", "(3.8)-(3.10)",
              "H_x2'(s) = s KU (KS + Coff s) / D_SA(s) ... (3.9) ... (3.10)",
              f"largest relative difference between (3.8)-(3.10) as printed and the engine's frequency responses, "
              f"{cars}, 301 frequencies 0.1-1e4 rad/s", rel_h, kind="criterion", criterion=("<=", 1e-10)),
        Claim("3.2-quartic-integral", "3.2", "(3.11)",
              "int |(a3 s^3 + a2 s^2 + a1 s + a0)/(b4 s^4 + ... + b0)|^2 = pi (a3^2 b0 (-b1 b2 + b0 b3) + ...) / ...",
              f"largest relative difference between (3.11) applied to (3.8)-(3.10) and the engine's mean squares, {cars}",
              rel_i, kind="criterion", criterion=("<=", 1e-10)),
        Claim("3.2-dimensionless", "3.2", "(3.20)-(3.22)",
              "(E[x2'^2]/(pi S0 wu^3))^(1/2) = f20(rm, rk, zeta_off, zeta_on, alpha) ... f21 ... f22",
              f"largest relative difference between the left-hand sides of (3.20)-(3.22) computed from the dimensional "
              f"mean squares and the engine's function of (rm, rk, zeta_off, zeta_on, alpha), {cars}", rel_d,
              kind="criterion", criterion=("<=", 1e-10)),
        *chapter_3_numbers(),
        *[c for r in INDICES for c in _frequency_figure_claims(r)],
        *chapter_3_passive_extras(),
        *chapter_3_tradeoffs(),
    ]


# ---------------------------------------------------------------------------------
# Chapter 5: H2 optimisation
# ---------------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def contour(spacing="uniform"):
    """The three indices (S0 = 1) on the Figs 5.5-5.7 grid, ``[alpha 0/0.5/1, zeta_difference, zeta_off]``."""
    if spacing == "uniform":
        zo, zd = np.linspace(0.01, 0.1, CONTOUR_N), np.linspace(0.1, 0.6, CONTOUR_N)
    else:
        zo, zd = np.geomspace(0.01, 0.1, CONTOUR_N), np.geomspace(0.1, 0.6, CONTOUR_N)
    coff = CRITICAL * zo[None, None, :]
    con = coff + CRITICAL * zd[None, :, None]
    alphas = np.array([0.0, 0.5, 1.0])[:, None, None]
    values = mean_square(**CAR, coff=coff, con=con, alpha=alphas)
    return {"zeta_off": zo, "zeta_difference": zd, **{k: np.asarray(values[k]) for k in INDICES}}


def hybrid_best_fraction(name, spacing="uniform"):
    """Share of the Figs 5.5-5.7 grid where alpha = 0.5 beats both alpha = 0 and 1."""
    v = contour(spacing)[name]
    return float(np.mean((v[1] < v[0]) & (v[1] < v[2])))


def road_holding_optimum(alpha, car=CAR):
    """``(zeta_off, zeta_on, index)`` minimising the road-holding index for one alpha
    (Nelder-Mead on ``log coff``, ``log(con - coff)`` from several starts)."""
    crit = 2.0 * math.sqrt(car["ks"] * car["ms"])

    def index(p):
        coff, dc = math.exp(p[0]), math.exp(p[1])
        return float(mean_square(**car, coff=coff, con=coff + dc, alpha=alpha)["tire"])

    best = None
    for start in ((500.0, 1000.0), (100.0, 3000.0), (2000.0, 2000.0)):
        res = minimize(index, np.log(start), method="Nelder-Mead",
                       options={"xatol": 1e-10, "fatol": 1e-16, "maxiter": 20000})
        if best is None or res.fun < best.fun:
            best = res
    coff, dc = np.exp(best.x)
    return {"zeta_off": coff / crit, "zeta_on": (coff + dc) / crit, "index": float(best.fun),
            "coff": float(coff), "dc": float(dc)}


def _peak(response, car=CAR, **dampers):
    return float(peak_gain(response, **car, **dampers)[0])


def chapter_5_passive() -> list[Claim]:
    car = CAR
    optima = {k: float(v) for k, v in optimal_passive_damping(**car).items()}
    claims = [
        Claim("5.3.2-cs-980-zeta", "5.3.2", "section 5.3.2",
              "taking Cs = 980 N.s/m yields zeta_s = 0.250, which is between 0.170 and 0.497",
              "zeta_s of Cs = 980 N s/m", 980.0 / CRITICAL, printed="0.250"),
    ]
    printed_52 = {"acceleration": ("664.53", "0.170"), "tire": ("1948.14", "0.497"),
                  "sprung_velocity": ("1944.41", "0.496"), "unsprung_velocity": ("5430.66", "1.386"),
                  "unsprung_acceleration": ("15772.2", "4.024")}
    symbols = {"acceleration": "|x2''/x_in'|^2", "tire": "|(x1 - x_in)/x_in'|^2", "sprung_velocity": "|x2'/x_in'|^2",
               "unsprung_velocity": "|x1'/x_in'|^2", "unsprung_acceleration": "|x1''/x_in'|^2"}
    for name, (cs_text, zeta_text) in printed_52.items():
        claims.append(Claim(f"5.2-cs-{name}", "5.3.2", "Table 5.2", f"T = {symbols[name]}: Cs = {cs_text} N.s/m",
                            f"Cs minimising the {name} index, Table 5.1", optima[name], "N s/m", printed=cs_text))
        claims.append(Claim(f"5.2-zeta-{name}", "5.3.2", "Table 5.2", f"T = {symbols[name]}: i.e., zeta_s = {zeta_text}",
                            f"zeta_s minimising the {name} index, Table 5.1", optima[name] / CRITICAL,
                            printed=zeta_text))
    rel = {name: 0.0 for name in printed_52}
    rel_w = {"tire_suspension": 0.0, "unsprung_sprung_acceleration": 0.0, "unsprung_sprung_velocity": 0.0}
    for car_ in FORMULA_CARS:
        m = {k: car_[k] for k in ("ms", "mu", "ks", "ku")}
        engine = optimal_passive_damping(**m)
        typed = printed.table_5_2(**m)
        for name in rel:
            rel[name] = max(rel[name], abs(float(engine[name]) / typed[name] - 1))
        for beta in (0.1, 0.5, 0.9):
            w = optimal_passive_damping_weighted(**m, beta=beta)
            typed_w = printed.weighted_5_3_2(**m, beta=beta)
            for name in rel_w:
                rel_w[name] = max(rel_w[name], abs(float(w[name]) / typed_w[name] - 1))
    cars = f"{len(FORMULA_CARS)} cars (FORMULA_CARS)"
    for name in printed_52:
        claims.append(Claim(f"5.2-formula-{name}", "5.3.2", "Table 5.2",
                            f"T = {symbols[name]}: the closed form of Cs", f"largest relative difference between the "
                            f"printed closed form and the engine's {name} optimum, {cars}", rel[name],
                            kind="criterion", criterion=("<=", 1e-10)))
    weighted_words = {
        "tire_suspension": "Minimizing (1 - beta)|(x1 - x_in)/x_in'|^2 + beta|(x2 - x1)/x_in'|^2 yields: Cs = ...",
        "unsprung_sprung_acceleration": "Minimizing (1 - beta)|x1''/x_in'|^2 + beta|x2''/x_in'|^2 yields: Cs = ...",
        "unsprung_sprung_velocity": "Minimizing int ((1 - beta)|x1'/x_in'|^2 + beta|x2'/x_in'|^2) dw yields: Cs = ...",
    }
    for name, words in weighted_words.items():
        claims.append(Claim(f"5.3.2-weighted-{name.replace('_', '-')}", "5.3.2", "section 5.3.2, weighted optima",
                            words, f"largest relative difference between the printed Cs and the engine's minimiser of "
                            f"the weighted index, beta 0.1, 0.5, 0.9, {cars}", rel_w[name],
                            kind="criterion", criterion=("<=", 1e-10)))
    cs_grid = np.geomspace(10.0, 1e7, 61)
    susp = np.array([_index("suspension", cs=c) for c in cs_grid])
    claims.append(Claim("5.2-cs-suspension", "5.3.2", "Table 5.2 (and section 5.3.3)",
                        "T = |(x2 - x1)/x_in'|^2: Cs = infinity",
                        "largest ratio of the suspension index between successive Cs, 10 to 1e7 N s/m (61 log-spaced)",
                        float(np.max(susp[1:] / susp[:-1])), kind="criterion", criterion=("<", 1.0),
                        note=f"the index falls to {susp[-1]:.2e} s at 1e7 N s/m; the engine's optimum is inf"))
    ws, wu = WS, WU
    claims += [
        Claim("5.3.3-ws", "5.3.3", "section 5.3.3 on Fig 5.4", "omega_s = 8.165 rad/s", "sqrt(Ks/Ms), Table 5.1", ws,
              "rad/s", printed="8.165"),
        Claim("5.3.3-ws-hz", "5.3.3", "section 5.3.3 on Fig 5.4", "i.e., 1.30 Hz", "sqrt(Ks/Ms), Table 5.1", ws * HZ,
              "Hz", printed="1.30"),
        Claim("5.3.3-wu", "5.3.3", "section 5.3.3 on Fig 5.4", "omega_u = 66.666 rad/s", "sqrt(Ku/Mu), Table 5.1", wu,
              "rad/s", printed="66.666", note="66.6667 rad/s: the printed digits are truncated, not rounded"),
        Claim("5.3.3-wu-hz", "5.3.3", "section 5.3.3 on Fig 5.4", "i.e., 10.61 Hz", "sqrt(Ku/Mu), Table 5.1", wu * HZ,
              "Hz", printed="10.61"),
    ]
    # Fig 5.4: tire responses at the four Cs of section 5.3.3
    cs_values = {"0.170": optima["acceleration"], "0.497": optima["tire"], "0.250": 980.0, "inf": qc.CS_RIGID}
    tire = {k: np.abs(frequency_response("tire", OMEGA, **car, coff=c, con=c, alpha=0.5)) for k, c in cs_values.items()}
    lowest = max(band_peak(OMEGA, tire["0.497"], w0) / band_peak(OMEGA, tire[k], w0)
                 for k in ("0.170", "0.250", "inf") for w0 in (ws, wu))
    higher = OMEGA[tire["0.497"] > tire["0.170"]]
    extent = max(ws / higher.min(), higher.max() / wu)
    inside = tire["0.497"][(OMEGA >= higher.min()) & (OMEGA <= higher.max())]
    below = float(np.max(inside)) / min(band_peak(OMEGA, tire["0.170"], ws), band_peak(OMEGA, tire["0.170"], wu))
    below_own = float(np.max(inside)) / min(band_peak(OMEGA, tire["0.497"], ws), band_peak(OMEGA, tire["0.497"], wu))
    acc_peak = {k: _peak("acceleration", coff=c, con=c, alpha=0.5) for k, c in cs_values.items() if k != "inf"}
    zs = np.linspace(optima["acceleration"] / CRITICAL, 1.0, 200)[1:]
    peaks_above = np.array([_peak("acceleration", coff=z * CRITICAL, con=z * CRITICAL, alpha=0.5) for z in zs])
    tire_above = np.array([_index("tire", cs=z * CRITICAL) for z in zs])
    tire_170 = _index("tire", cs=optima["acceleration"])
    cs_fine = np.sort(np.concatenate([np.geomspace(10.0, 1e5, 2001), [optima["acceleration"], optima["tire"]]]))
    comfort = np.array([_index("acceleration", cs=c) for c in cs_fine])
    road = np.array([_index("tire", cs=c) for c in cs_fine])
    pareto = np.array([not np.any((comfort <= comfort[i]) & (road <= road[i]) & ((comfort < comfort[i]) | (road < road[i])))
                       for i in range(cs_fine.size)])
    inside_range = (cs_fine >= optima["acceleration"] * (1 - 1e-9)) & (cs_fine <= optima["tire"] * (1 + 1e-9))
    omega_l = np.sort(np.append(OMEGA, WL))
    h_rigid = np.abs(frequency_response("suspension", omega_l, **car, coff=qc.CS_RIGID, con=qc.CS_RIGID, alpha=0.5))
    h_980 = np.abs(frequency_response("suspension", omega_l, **car, coff=980.0, con=980.0, alpha=0.5))
    at_wl = [abs(complex(frequency_response("suspension", WL, **car, coff=c, con=c, alpha=0.5)))
             for c in np.geomspace(100.0, 1e9, 8)]
    peak_h2 = _peak("acceleration", coff=optima["acceleration"], con=optima["acceleration"], alpha=0.5)
    peak_min = min_peak("acceleration")
    tire_h2 = _peak("tire", coff=optima["tire"], con=optima["tire"], alpha=0.5)
    tire_min = min_peak("tire")
    claims += [
        Claim("5.3.3-fig5.4-lowest-peaks", "5.3.3", "section 5.3.3, Fig 5.4",
              "minimizing int |(x1 - x_in)/x_in'|^2 (i.e., taking zeta_s = 0.497) yields a lower peak tire "
              "displacement than the other damping ratios, near both ... omega_s ... and ... omega_u",
              "largest ratio of the zeta 0.497 tire peak to those of zeta 0.170, 0.250 and infinity (Cs = 1e9), "
              "within a factor sqrt(2) of ws and of wu", lowest, kind="criterion", criterion=("<", 1.0)),
        Claim("5.3.3-fig5.4-higher-between", "5.3.3", "section 5.3.3, Fig 5.4",
              "taking zeta_s = 0.497 yields higher values than the ones obtained with zeta_s = 0.170 only for a range "
              "of frequencies comprised between omega_s and omega_u",
              "max(ws / lowest, highest / wu) of the frequencies where |H_tire| at zeta 0.497 exceeds that at 0.170",
              extent, kind="criterion", criterion=("<=", 1.0),
              note=f"the range is {higher.min():.2f} to {higher.max():.2f} rad/s"),
        Claim("5.3.3-fig5.4-below-peaks", "5.3.3", "section 5.3.3, Fig 5.4",
              "but these values are lower than the peak values obtained near omega_s and omega_u",
              "largest |H_tire| at zeta 0.497 in that range over the smaller of the zeta 0.170 peaks near ws and wu "
              "(the peaks the 0.497 damping removes)", below, kind="criterion", criterion=("<", 1.0),
              note=(f"against the 0.497 curve's own peaks the ratio is {below_own:.3f}: the range ends at "
                    f"{higher.max():.1f} rad/s on the flank of its wheel-hop peak")),
        Claim("5.3.3-peak-ratio", "5.3.3", "section 5.3.3, Fig 5.2",
              "The maximum acceleration of the sprung mass is twice the maximum acceleration obtained with "
              "zeta_s = 0.497", "peak |H_acc| at zeta 0.170 over that at zeta 0.497 (exact peak gains)",
              acc_peak["0.170"] / acc_peak["0.497"], kind="about", printed="2"),
        Claim("5.3.3-above-0.170-peak", "5.3.3", "section 5.3.3",
              "Taking a damping ratio higher than 0.170 ... guarantees that the maximum acceleration will not reach "
              "values as great as the peak acceleration that can be reached when minimizing [the comfort index]",
              "largest peak |H_acc| for zeta_s in (0.170, 1] (200 values) over that at zeta_s = 0.170",
              float(np.max(peaks_above)) / acc_peak["0.170"], kind="criterion", criterion=("<", 1.0)),
        Claim("5.3.3-above-0.170-road-holding", "5.3.3", "section 5.3.3",
              "Taking a damping ratio higher than 0.170 not only improves the road-holding quality",
              "largest road-holding index for zeta_s in (0.170, 1] over that at zeta_s = 0.170",
              float(np.max(tire_above)) / tire_170, kind="criterion", criterion=("<", 1.0)),
        Claim("5.3.3-suspension-zero-at-infinity", "5.3.3", "section 5.3.3, Fig 5.3",
              "taking zeta_s = infinity reduces the suspension displacement to zero at every frequency",
              "largest |H_susp| over 0.1-1e4 rad/s and at w_L = sqrt(Ku/(Ms+Mu)), Cs = 1e9 N s/m, over that at "
              "Cs = 980 N s/m", float(np.max(h_rigid) / np.max(h_980)), kind="criterion", criterion=("<", 1e-4),
              note=(f"at w_L = sqrt(Ku/(Ms+Mu)) = {WL:.2f} rad/s, the tire resonance of the locked car, every passive "
                    f"damper gives |H_susp| = w_L (Ms+Mu)^2/(Ku Ms) = {HL:.4f} s per m/s whatever Cs (D(j w_L) "
                    "loses its Cs terms): the peak narrows like 1/Cs but keeps its height, so the suspension "
                    "displacement tends to zero at every other frequency, and its mean square to zero, but not its "
                    "peak; checked in the tests with an independent model at several Cs")),
        Claim("5.3.3-suspension-always-reducible", "5.3.3", "section 5.3.3, Fig 5.3",
              "For every frequency, the suspension displacement can always be reduced by increasing damping",
              f"smallest ratio |H_susp(j w_L)| (next Cs) / |H_susp(j w_L)| (Cs) at w_L = {WL:.2f} rad/s, "
              "Cs = 100 to 1e9 N s/m (8 log-spaced); reduced means below 1 - 1e-9 (round-off)",
              min(b / a for a, b in zip(at_wl, at_wl[1:])), kind="criterion", criterion=("<", 1.0 - 1e-9),
              note=(f"|H_susp(j w_L)| = {HL:.4f} s for every Cs: at that one frequency more damping does not reduce "
                    "the suspension displacement (at every other frequency it does)")),
        Claim("5.3.3-infinite-damping-unsafe", "5.3.3", "section 5.3.3, Figs 5.3-5.4",
              "taking a high damping ratio ... even yields a very poor stability when the damping gets very high, as "
              "shown for zeta_s = infinity in Figure 5.4. An extremely high damping results in a very unsafe vehicle",
              "road-holding index at Cs = 1e7 N s/m over its minimum (Cs = 1948.14 N s/m)",
              _index("tire", cs=1e7) / _index("tire", cs=optima["tire"]), kind="criterion", criterion=(">", 1.0),
              note="locked, the car is an undamped mass on the tire: the index grows without bound with Cs"),
        Claim("5.3.3-compromise-range", "5.3.3", "section 5.3.3",
              "Achieving a good compromise between comfort and stability ... usually yields a damping ratio bigger "
              "than the value minimizing the comfort index but smaller than the value for minimizing the "
              "road-holding stability index",
              "share of the Pareto-optimal Cs (comfort vs road holding, 2001 log-spaced Cs from 10 to 1e5 N s/m and the "
              "two optima) "
              "inside [664.53, 1948.14] N s/m", float(np.mean(inside_range[pareto])),
              kind="criterion", criterion=("==", 1.0)),
        Claim("6.2-h2-peak-cost", "6.2", "section 6.2 (and section 5.3.3)",
              "Minimizing the H2 norm is sometimes done at the cost of a higher peak, especially for the comfort index",
              "peak |H_acc| at the comfort optimum Cs = 664.53 N s/m over the smallest peak over all Cs", peak_h2 / peak_min,
              kind="criterion", criterion=(">", 1.0)),
        Claim("6.2-h2-peak-cost-comfort-most", "6.2", "section 6.2",
              "especially for the comfort index",
              "peak excess of the comfort optimum (above) over that of the road-holding optimum (peak |H_tire| at "
              "Cs = 1948.14 over its smallest peak)", (peak_h2 / peak_min) / (tire_h2 / tire_min),
              kind="criterion", criterion=(">", 1.0)),
    ]
    return claims


@functools.lru_cache(maxsize=None)
def min_peak(response, car_key="table_5_1"):
    """Smallest peak gain over passive Cs (an H-infinity optimum), bounded minimisation."""
    f = lambda lc: _peak(response, coff=math.exp(lc), con=math.exp(lc), alpha=0.5)  # noqa: E731
    grid = np.linspace(math.log(50.0), math.log(2e5), 200)
    i = int(np.argmin([f(g) for g in grid]))
    res = minimize_scalar(f, bounds=(grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]), method="bounded",
                          options={"xatol": 1e-10})
    return float(res.fun)


def pole_numbers(cs, car=CAR):
    """The omega_k of (5.9): ``omega_k = -p_k`` for the poles ``p_k`` of H(s) (T has
    poles at ``omega = +-j omega_k``)."""
    d = transfer_coefficients(**car, coff=cs, con=cs, alpha=0.5)["denominator"]
    return -np.roots([float(c) for c in d[::-1]])


def spectral_coefficients(name, car):
    """(5.7) coefficients ``a1..a4``, ``b1..b4`` of ``|H_name(jw)|^2`` from the engine's
    transfer coefficients (ascending ``n``, ``d``)."""
    tc = transfer_coefficients(**car)
    n = [float(c) for c in tc[name]] + [0.0] * 4
    d = [float(c) for c in tc["denominator"]]
    d4 = d[4]
    a = (n[3]**2 / d4**2, (n[2]**2 - 2 * n[1] * n[3]) / d4**2, (n[1]**2 - 2 * n[0] * n[2]) / d4**2, n[0]**2 / d4**2)
    b = (d[3] / d4, d[2] / d4, d[1] / d4, d[0] / d4)
    return a, b


def chapter_5_procedure() -> list[Claim]:
    car = CAR
    rel = 0.0
    for c in FORMULA_CARS:
        passive = {**c, "con": c["coff"], "alpha": 0.5}
        for name in ("acceleration", "tire", "sprung_velocity"):
            a, b = spectral_coefficients(name, passive)
            rel = max(rel, abs(printed.spectral_integral_5_16(a, b) / float(mean_square(**passive)[name]) - 1))
    omegas = pole_numbers(980.0)
    positive = int(np.sum((np.abs(omegas.imag) <= 1e-9 * np.abs(omegas)) & (omegas.real > 0)))
    tiny = 1e-3
    blowup = tiny * _index("acceleration", cs=tiny)
    low = 1e-4
    slope = min(low * abs(complex(frequency_response(r, low, **car, coff=980.0, con=980.0, alpha=0.5)))
                / low for r in ("sprung_velocity", "unsprung_velocity"))
    return [
        Claim("5.3.1-residue-formula", "5.3.1", "(5.16)",
              "int T(w) dw = pi (a1 b4 (b2 b3 - b1 b4) + a2 (b3 b4) + a3 (b1 b4) + a4 (b1 b2 - b3)) / "
              "(b4 (-b1^2 b4 - b3^2 + b1 b2 b3))",
              f"largest relative difference between (5.16) with the (5.7) coefficients of the passive acceleration, "
              f"tire and sprung-velocity spectra and the engine's mean squares, {len(FORMULA_CARS)} cars", rel,
              kind="criterion", criterion=("<=", 1e-10)),
        Claim("5.3.1-poles-positive", "5.3.1", "section 5.3.1, (5.9)-(5.15)",
              "omega_1, omega_2, omega_3, and omega_4 are positive numbers because the coefficients b1, b2, b3 and b4 "
              "... are always positive",
              "number of the four omega_k of (5.9) (minus the poles of H(s)) that are real and positive, passive "
              "Table 5.1 car, Cs = 980 N s/m", positive, kind="criterion", criterion=("==", 4),
              note=("the omega_k are " + ", ".join(f"{w.real:.3f}{w.imag:+.3f}j" for w in sorted(omegas, key=lambda z: (z.real, z.imag)))
                    + ": complex whenever a mode is underdamped, although all b_k are positive. (5.16) is right "
                    "regardless (an identity in the roots, record 5.3.1-residue-formula); checked in the tests from "
                    "the eigenvalues of an independent model")),
        Claim("5.3.1-integral-defined", "5.3.1", "section 5.3.1, (5.7)",
              "int T(w) dw is always defined when T(w) has the form shown in (5.7) and b4 != 0",
              "Cs times the comfort index at Cs = 1e-3 N s/m (b4 = Ks Ku/(Ms Mu) != 0 for every Cs): not zero means "
              "the integral grows like 1/Cs and is infinite at Cs = 0", blowup, unit="kg/s^4",  # N s/m x 1/s^3
              kind="criterion", criterion=("<=", 0.0),
              note=(f"Cs x index -> pi Ks^2 (Ms + Mu)/Ms^2 = {math.pi * car['ks']**2 * (car['ms'] + car['mu']) / car['ms']**2:.4g} "
                    "as Cs -> 0 ((2.16)): at Cs = 0, T has the form (5.7) with b1 = b3 = 0 and b4 != 0, its denominator "
                    "vanishes at the undamped frequencies and the integral diverges; the integral needs the Hurwitz "
                    "condition (b1 b2 b3 > b3^2 + b1^2 b4), not only b4 != 0; checked in the tests by Lyapunov solves "
                    "of an independent model")),
        Claim("5.3.1-undefined-integrals", "5.3.1", "section 5.3.1",
              "int |x1/x_in'|^2 dw and int |x2/x_in'|^2 dw are not defined",
              "smaller of w |x1/x_in'| and w |x2/x_in'| at w = 1e-4 rad/s (a nonzero limit makes the integrand "
              "~ 1/w^2 at 0, so the integral diverges), Table 5.1, Cs = 980 N s/m", slope,
              kind="criterion", criterion=(">", 0.0)),
    ]


def chapter_5_semiactive() -> list[Claim]:
    car = CAR
    claims = []
    b = qc.CONFIGURATIONS["B"]
    comfort_inf = max(_index("acceleration", coff=b["coff"], con=1e8, alpha=a) /
                      _index("acceleration", coff=b["coff"], con=b["con"], alpha=a) for a in SEMIACTIVE.values())
    susp_inf = max(_index("suspension", coff=1e8, con=1e8 + 1960.0, alpha=a) /
                   _index("suspension", coff=b["coff"], con=b["con"], alpha=a) for a in SEMIACTIVE.values())
    claims += [
        Claim("5.4.1-con-infinite-comfort", "5.4.1", "section 5.4.1 (and section 6.1)",
              "taking Con = infinity yields int |x2''/x_in'|^2 dw = 0 for every configuration (i.e., skyhook, "
              "groundhook, and hybrid), which minimizes the comfort index",
              "largest over alpha (0, 0.5, 1) of the comfort index at Con = 1e8 N s/m over that at Con = 2156 "
              "(Coff = 196 N s/m)", comfort_inf, kind="criterion", criterion=("<", 1e-3)),
        Claim("5.4.1-coff-infinite-rattlespace", "5.4.1", "section 5.4.1 (and section 6.1)",
              "taking Coff = infinity yields int |(x2 - x1)/x_in'|^2 dw = 0 for every configuration, which minimizes "
              "the rattlespace requirement index",
              "largest over alpha of the suspension index at Coff = 1e8 N s/m (Con - Coff = 1960) over that at B",
              susp_inf, kind="criterion", criterion=("<", 1e-3)),
    ]
    for config, alpha in SEMIACTIVE.items():
        opt = road_holding_optimum(alpha, car)
        beyond = max(opt["zeta_off"] / 0.1, (opt["zeta_on"] - opt["zeta_off"]) / 0.6)
        at_coff_inf = _index("tire", coff=1e7, con=1e7 + opt["dc"], alpha=alpha)
        at_dc_inf = _index("tire", coff=opt["coff"], con=opt["coff"] + 1e7, alpha=alpha)
        excess = min(at_coff_inf, at_dc_inf) / opt["index"]
        where = (f"zeta_off = {opt['zeta_off']:.3f}, zeta_on = {opt['zeta_on']:.3f} (zeta_on - zeta_off = "
                 f"{opt['zeta_on'] - opt['zeta_off']:.3f})")
        claims.append(Claim(
            f"5.4.1-road-holding-optimum-{config}", "5.4.1", "section 5.4.1 (contour plots, Fig 5.7)",
            "For the road-holding quality index ... contour plots tend to show that it probably yields either very "
            "high or infinite, damping values",
            f"largest of zeta_off/0.1 and (zeta_on - zeta_off)/0.6 at the minimum of the {config} road-holding index "
            "(above 1: outside the 'realistic' region the contour plots show)", beyond,
            kind="criterion", criterion=(">", 1.0), hedged=True, significant_digits=MINIMISER_DIGITS,
            note=(f"'very high' holds: the minimum is at {where}, outside the plotted region; 'infinite' does not: "
                  "the minimum is finite and interior (record 6.1-infinite-damping-" + config + ")")))
        claims.append(Claim(
            f"6.1-infinite-damping-{config}", "6.1", "section 6.1 (on section 5.4.1)",
            "For the semi-active configuration, the optimizations yield infinite damping ratios",
            f"smaller of the {config} road-holding index with Coff -> infinity (1e7 N s/m, Con - Coff at the optimum) "
            "and with Con - Coff -> infinity (1e7 N s/m, Coff at the optimum), over its minimum: 1 or less would make "
            "infinite damping optimal", excess, kind="criterion", criterion=("<=", 1.0),
            significant_digits=MINIMISER_DIGITS,  # the position of a Nelder-Mead minimum
            note=(f"holds for the comfort and rattlespace indices (records 5.4.1-con-infinite-comfort, "
                  f"5.4.1-coff-infinite-rattlespace) but not for road holding: its minimum is finite at {where}; "
                  f"with Coff -> infinity the index tends to {at_coff_inf:.3f} s ({at_coff_inf / opt['index']:.1f} x the "
                  f"minimum {opt['index']:.4f} s) and with Con - Coff -> infinity it grows without bound "
                  f"({at_dc_inf:.1f} s at 1e7 N s/m); confirmed in the tests by Nelder-Mead on an independent "
                  "Lyapunov index")))
    uni = contour("uniform")
    figs = {"acceleration": "5.5", "suspension": "5.6", "tire": "5.7"}
    words = {"acceleration": "comfort index", "suspension": "suspension displacement index",
             "tire": "road-holding quality index"}
    grid = (f"{CONTOUR_N} x {CONTOUR_N} uniform grid, zeta_off 0.01-0.1, zeta_on - zeta_off 0.1-0.6, "
            "Table 5.1 car")
    for name, fig in figs.items():
        v = uni[name]
        best = float(v[1].min() / min(v[0].min(), v[2].min()))
        claims.append(Claim(
            f"5.4.1-fig{fig}-hybrid-best", "5.4.1", f"section 5.4.1, Fig {fig}",
            f"Figure {fig} shows that the hybrid configuration is the best one when the objective is to minimize the "
            f"{words[name]}", f"smallest hybrid value on the grid over the smallest of groundhook and skyhook ({grid})",
            best, kind="criterion", criterion=("<", 1.0)))
    for name in ("acceleration", "suspension"):
        v = uni[name][1]
        _, j = np.unravel_index(np.argmin(v), v.shape)
        fig = figs[name]
        claims.append(Claim(
            f"5.4.1-fig{fig}-zeta-off-small", "5.4.1", f"section 5.4.1, Fig {fig}",
            "The damping ratio zeta_off is desired to be small",
            f"position of the smallest hybrid {words[name]} in the zeta_off range, (zeta_off - 0.01)/(0.1 - 0.01) "
            f"(small: in the lower half), {grid}",
            float((uni["zeta_off"][j] - 0.01) / 0.09), kind="criterion", criterion=("<=", 0.5),
            note=(f"the index falls as zeta_off grows at every grid point (share where it rises: "
                  f"{np.mean(np.diff(v, axis=1) > 0):.0%}): Coff between the masses reduces the suspension "
                  "deflection, as the thesis itself says of Coff = infinity; checked in the tests with an "
                  "independent model") if name == "suspension" else
                 f"the minimum is at zeta_off = {uni['zeta_off'][j]:.4f}; the index rises with zeta_off on "
                 f"{np.mean(np.diff(v, axis=1) > 0):.0%} of the grid"))
        claims.append(Claim(
            f"5.4.1-fig{fig}-difference-reduces", "5.4.1", f"section 5.4.1, Fig {fig}",
            "increasing zeta_on - zeta_off for small values of zeta_off quickly reduces the "
            + ("comfort performance index" if name == "acceleration" else "suspension displacement index"),
            f"hybrid {words[name]} at zeta_off 0.01 and zeta_on - zeta_off 0.6 over that at 0.1", float(v[-1, 0] / v[0, 0]),
            kind="criterion", criterion=("<", 1.0)))
    for name in ("acceleration", "suspension"):
        v = uni[name]
        fig = figs[name]
        claims.append(Claim(
            f"5.4.1-fig{fig}-groundhook-worst", "5.4.1", f"section 5.4.1, Fig {fig}",
            "The groundhook configuration is clearly the worst for minimizing the comfort performance index: it yields "
            "high values even when both zeta_on - zeta_off and zeta_off are taken as high as possible"
            if name == "acceleration" else
            "The groundhook configuration is the worst for minimizing the suspension displacement index",
            f"share of the grid where groundhook has the largest {words[name]} of the three ({grid})",
            float(np.mean((v[0] > v[1]) & (v[0] > v[2]))), kind="criterion", criterion=("==", 1.0),
            note=(f"at the corner (0.1, 0.6) groundhook gives {v[0][-1, -1]:.4g}, "
                  f"{v[0][-1, -1] / v[1].min():.1f} x the hybrid's grid minimum") if name == "acceleration" else ""))
    ratios = []
    zeta_offs = np.geomspace(0.1, 1000.0, 81)
    for zo in zeta_offs:
        coff = zo * CRITICAL
        con = coff + 0.35 * CRITICAL
        ratios.append(_index("suspension", coff=coff, con=con, alpha=0.0) / _index("suspension", coff=coff, con=con, alpha=1.0))
    ratios = np.array(ratios)
    claims.append(Claim(
        "5.4.1-fig5.6-groundhook-eventually-better", "5.4.1", "section 5.4.1, Fig 5.6",
        "even though it would eventually be a better one than skyhook if zeta_off could take extremely high values",
        "smallest ratio of the groundhook to the skyhook suspension index for zeta_off 0.1 to 1000 (81 log-spaced), "
        "zeta_on - zeta_off = 0.35", float(ratios.min()), kind="criterion", criterion=("<", 1.0),
        note=(f"groundhook is below skyhook from zeta_off = {zeta_offs[np.argmax(ratios < 1)]:.2f}" if np.any(ratios < 1)
              else "groundhook stays above skyhook up to zeta_off = 1000")))
    v = uni["tire"]
    claims.append(Claim(
        "5.4.1-fig5.7-groundhook-better-than-skyhook", "5.4.1", "section 5.4.1, Fig 5.7",
        "Not surprisingly, the groundhook configuration is better than the skyhook configuration",
        f"share of the grid where the groundhook road-holding index is below the skyhook's ({grid})",
        float(np.mean(v[0] < v[2])), kind="criterion", criterion=("==", 1.0)))
    for name in INDICES:
        fraction = hybrid_best_fraction(name)
        claims.append(Claim(
            f"5.4.1-hybrid-always-better-{name}", "5.4.1", "section 5.4.1 on Figs 5.5-5.7; section 5.4.2",
            "Figures 5.5 - 5.7 show that the hybrid configuration with alpha = 0.5 is always better than both "
            "groundhook and skyhook configurations when the objective is to minimize any of the three performance "
            "indices with the use of realistic damping ratios",
            f"share of the grid where hybrid is below both groundhook and skyhook, {words[name]} ({grid})", fraction,
            kind="criterion", criterion=("==", 1.0),
            note=(f"'always' holds on {fraction:.1%} of the uniform grid ({hybrid_best_fraction(name, 'log'):.1%} of a "
                  f"{CONTOUR_N} x {CONTOUR_N} log-spaced grid over the same ranges; the thesis does not state its "
                  "grid); the hybrid does reach the lowest value of the three (record "
                  f"5.4.1-fig{figs[name]}-hybrid-best); every grid value is checked against an independent "
                  "Lyapunov solve in the tests" + _real_damper_words(name)),
            alternatives={f"{CONTOUR_N} x {CONTOUR_N} log-spaced grid": hybrid_best_fraction(name, "log")}))
    for name in INDICES:
        v = uni[name]
        coff = CRITICAL * uni["zeta_off"][None, :]
        con = coff + CRITICAL * uni["zeta_difference"][:, None]
        a = np.asarray(optimal_alpha(**car, coff=coff, con=con)[name])
        agree = float(np.mean(np.sign(v[0] - v[2]) == np.sign(a - 0.5)))
        claims.append(Claim(
            f"5.4.2-alpha-side-{name}", "5.4.2", "section 5.4.2",
            "When the groundhook configuration yields better results than the skyhook configuration, an optimal value "
            "of alpha would seem to be smaller than 0.5. When the skyhook configuration yields better results than "
            "the groundhook configuration, an optimal value of alpha would seem to be bigger than 0.5",
            f"share of the grid where the optimal alpha of the {words[name]} is on the side of 0.5 of the better of "
            f"groundhook and skyhook ({grid})", agree, kind="criterion", criterion=("==", 1.0), hedged=True))
    return claims


def _real_damper_words(name: str) -> str:
    """Section 6.2's comparison on the same plane, for real dampers (the stored maps of
    studies/switching_maps.py, simulated; not part of the check of this record)."""
    from . import switching_maps

    study = switching_maps.load()
    if study is None:
        return ""
    shares = [c for c in switching_maps.claims(study) if c["claim"] == "hybrid_best" and c["response"] == name]
    words = ", ".join(f"{c['damper']} {c['fraction']:.0%}" for c in shares)
    return (f".  For real dampers simulated on a 5 x 5 grid of the same plane (section 6.2's comparison, "
            f"results/switching_maps.json) the hybrid is below both at: {words}")


def chapter_5_alpha() -> list[Claim]:
    car = CAR
    coff, con = 0.05 * CRITICAL, 0.55 * CRITICAL
    alphas = {k: float(v) for k, v in optimal_alpha(**car, coff=coff, con=con).items()}
    claims = []
    for name, text in (("acceleration", "0.698"), ("suspension", "0.655"), ("tire", "0.255")):
        note = ""
        if name == "suspension":
            best = _index(name, coff=coff, con=con, alpha=alphas[name])
            at_thesis = _index(name, coff=coff, con=con, alpha=float(text))
            note = (f"the emitted stationarity polynomial and an independent bounded minimisation of a Lyapunov "
                    f"index (tests) both give {alphas[name]:.4f}; the printed 0.655 gives an index "
                    f"{at_thesis / best - 1:.2e} higher (relative), so it is not the minimum")
        words = {"acceleration": "Minimizing int |X2''/X_in'|^2 dw yields alpha = 0.698",
                 "suspension": "Minimizing int |(X2 - X1)/X_in'|^2 dw yields alpha = 0.655",
                 "tire": "Minimizing int |(X1 - X_in)/X_in'|^2 dw yields alpha = 0.255"}[name]
        claims.append(Claim(f"5.4.2-alpha-{name}", "5.4.2", "section 5.4.2, after (5.26)", words,
                            f"alpha minimising the {name} index, zeta_on 0.55, zeta_off 0.05, Table 5.1",
                            alphas[name], printed=text, note=note))
    show = (0.255, 0.5, 0.655, 0.698)
    J = {a: {n: _index(n, coff=coff, con=con, alpha=a) for n in INDICES} for a in show}
    Jp = {n: _index(n, cs=980.0) for n in INDICES}
    H = {a: {n: np.abs(frequency_response(n, OMEGA, **car, coff=coff, con=con, alpha=a)) for n in INDICES} for a in show}
    Hp = {n: np.abs(frequency_response(n, OMEGA, **car, coff=980.0, con=980.0, alpha=0.5)) for n in INDICES}
    similar = max(abs(J[0.698][n] / J[0.655][n] - 1) for n in INDICES)

    def excess_outside(a, n):
        """Share of the alpha-0.5 integral that alpha a adds outside the band around wu."""
        outside = (OMEGA < WU / SQRT2) | (OMEGA > WU * SQRT2)
        extra = np.maximum(H[a][n] ** 2 - H[0.5][n] ** 2, 0.0) * outside
        return float(np.trapezoid(extra, OMEGA) / np.trapezoid(H[0.5][n] ** 2, OMEGA))

    worse = {n: OMEGA[H[a][n] > H[0.5][n]] for a, n in ((0.698, "acceleration"), (0.655, "suspension"))}
    better_all = [a for a in show if all(J[a][n] < Jp[n] for n in INDICES)]
    every_freq = max(float(np.max(H[0.5][n] / Hp[n])) for n in INDICES)
    regret_grid = np.linspace(0.0, 1.0, 2001)
    Jg = {n: np.asarray(mean_square(**car, coff=coff, con=con, alpha=regret_grid)[n]) for n in INDICES}
    regret = np.max([Jg[n] / Jg[n].min() for n in INDICES], axis=0)
    half = float(np.max([_index(n, coff=coff, con=con, alpha=0.5) / Jg[n].min() for n in INDICES]))
    ws, wu = WS, WU
    claims += [
        Claim("5.4.2-similar-0.698-0.655", "5.4.2", "section 5.4.2 on Figs 5.8-5.10",
              "Since alpha = 0.698 and alpha = 0.655 yield very similar results",
              "largest relative difference of the three indices between alpha 0.698 and 0.655 (zeta_on 0.55, "
              "zeta_off 0.05)", similar, kind="criterion", criterion=("<=", 0.15), hedged=True,
              note=", ".join(f"{n} {J[0.698][n] / J[0.655][n] - 1:+.1%}" for n in INDICES)),
        Claim("5.4.2-fig5.8-better-except-wu", "5.4.2", "section 5.4.2, Fig 5.8",
              "taking the optimal value of alpha for the comfort index, i.e., alpha = 0.698 results in a better "
              "comfort except for frequencies near the unsprung mass natural frequency omega_u",
              "what alpha 0.698 adds to |H_acc|^2 over alpha 0.5 outside the band wu/sqrt(2)-sqrt(2) wu, as a share of "
              "the alpha-0.5 integral (0.1-1e4 rad/s)", excess_outside(0.698, "acceleration"),
              kind="criterion", criterion=("<=", 0.01), hedged=True,
              note=(f"alpha 0.698 is above alpha 0.5 from {worse['acceleration'].min():.1f} rad/s "
                    f"({worse['acceleration'].min() / wu:.2f} wu) upward, visibly only around wu; it is below the "
                    "passive car at every frequency")),
        Claim("5.4.2-fig5.8-lower-peak", "5.4.2", "section 5.4.2, Fig 5.8",
              "Not only it is optimal for overall frequencies, it also reduces the peak value",
              "peak |H_acc| at alpha 0.698 over the smaller of those at alpha 0.5 and of the passive car (zeta 0.25)",
              float(H[0.698]["acceleration"].max() / min(H[0.5]["acceleration"].max(), Hp["acceleration"].max())),
              kind="criterion", criterion=("<", 1.0)),
        Claim("5.4.2-fig5.9-better-except-wu", "5.4.2", "section 5.4.2, Fig 5.9",
              "taking the optimal value of alpha for the suspension displacement index, i.e., alpha = 0.655, results "
              "in less suspension displacement except for frequencies near the unsprung mass natural frequency",
              "what alpha 0.655 adds to |H_susp|^2 over alpha 0.5 outside the band wu/sqrt(2)-sqrt(2) wu, as a share "
              "of the alpha-0.5 integral", excess_outside(0.655, "suspension"),
              kind="criterion", criterion=("<=", 0.01), hedged=True,
              note=(f"alpha 0.655 is above alpha 0.5 also below {worse['suspension'][worse['suspension'] < ws].max():.2f} "
                    f"rad/s (the low-frequency deflection alpha (Con - Coff)/Ks grows with alpha, "
                    f"{0.655 / 0.5 - 1:.0%} higher at w -> 0), not only near wu; checked in the tests with an "
                    "independent model") if np.any(worse["suspension"] < ws) else ""),
        Claim("5.4.2-fig5.9-lower-peak", "5.4.2", "section 5.4.2, Fig 5.9",
              "This optimal value alpha = 0.655 yields a lower suspension displacement peak",
              "peak |H_susp| at alpha 0.655 over the smaller of those at alpha 0.5 and of the passive car",
              float(H[0.655]["suspension"].max() / min(H[0.5]["suspension"].max(), Hp["suspension"].max())),
              kind="criterion", criterion=("<", 1.0)),
        Claim("5.4.2-fig5.10-energy", "5.4.2", "section 5.4.2, Fig 5.10",
              "the optimal value of alpha for the tire displacement (i.e., alpha = 0.255) reduces the vibration "
              "energy in the tire for overall frequencies",
              "road-holding index at alpha 0.255 over that at alpha 0.5", J[0.255]["tire"] / J[0.5]["tire"],
              kind="criterion", criterion=("<", 1.0)),
        Claim("5.4.2-fig5.10-higher-peak-ws", "5.4.2", "section 5.4.2, Fig 5.10",
              "but at the cost of a higher peak value near the sprung mass natural frequency omega_s",
              "peak |H_tire| within a factor sqrt(2) of ws, alpha 0.255 over alpha 0.5",
              band_peak(OMEGA, H[0.255]["tire"], ws) / band_peak(OMEGA, H[0.5]["tire"], ws),
              kind="criterion", criterion=(">", 1.0)),
        Claim("5.4.2-fig5.10-0.698-higher-wu", "5.4.2", "section 5.4.2, Fig 5.10",
              "It is still a much better value than alpha = 0.698 for instance, which yields an even higher "
              "transmissibility peak obtained near omega_u",
              "peak |H_tire| near wu at alpha 0.698 over the peak near ws at alpha 0.255",
              band_peak(OMEGA, H[0.698]["tire"], wu) / band_peak(OMEGA, H[0.255]["tire"], ws),
              kind="criterion", criterion=(">", 1.0),
              note=f"and the index is {J[0.698]['tire'] / J[0.255]['tire'] - 1:.0%} higher at alpha 0.698"),
        Claim("5.4.2-only-alpha-better-than-passive", "5.4.2", "section 5.4.2, conclusion on Figs 5.8-5.10",
              "it [alpha = 0.5] is the only value displayed in the figures that clearly yields better results than the "
              "passive case for each of the three performance indices",
              "number of the displayed alphas (0.255, 0.5, 0.655, 0.698) with all three indices below the passive "
              "car's (zeta_s 0.25)", len(better_all), kind="criterion", criterion=("==", 1),
              note=f"the one: alpha = {', '.join(f'{a:g}' for a in better_all)}"),
        Claim("5.4.2-alpha-0.5-every-frequency", "5.4.2", "section 5.4.2, conclusion on Figs 5.8-5.10",
              "It is also the only value that yields lower transmissibilities than the passive case at any frequency, "
              "for each of the three transmissibilities used for computing our indices",
              "largest ratio |H(alpha 0.5)| / |H(passive, zeta 0.25)| over 0.1-1e4 rad/s and the three responses",
              every_freq, kind="criterion", criterion=("<=", 1.0),
              note=(f"the acceleration is lower at every frequency, but the suspension and tire deflections are higher "
                    f"than the passive car's below "
                    f"{OMEGA[H[0.5]['suspension'] > Hp['suspension']].max():.1f} and "
                    f"{OMEGA[H[0.5]['tire'] > Hp['tire']].max():.1f} rad/s: the hooked dampers push the car off the "
                    "road's slow motion (deflections alpha (Con - Coff)/Ks and (Con - Coff)/Ku per m/s at w -> 0, where "
                    "the passive ones vanish), as section 4.2 says for the full car; checked in the tests with an "
                    "independent model")),
        Claim("6.1-alpha-compromise", "6.1", "section 6.1 (on section 5.4.2)",
              "the relative ratio between the skyhook and groundhook control that was used for the hybrid "
              "configuration all along this study, i.e., alpha = 0.5, results in a very good compromise between "
              "comfort, road-holding and suspension travel requirements, compared to other values of alpha",
              "worst ratio of the three indices to their optima over alpha at alpha 0.5, relative to the smallest "
              "such worst ratio over alpha in [0, 1] (zeta_on 0.55, zeta_off 0.05), minus 1",
              half / float(regret.min()) - 1, kind="criterion", criterion=("<=", 0.15), hedged=True,
              note=f"the best compromise in this sense is alpha = {regret_grid[np.argmin(regret)]:.3f}"),
    ]
    return claims


def chapter_5() -> list[Claim]:
    return chapter_5_procedure() + chapter_5_passive() + chapter_5_semiactive() + chapter_5_alpha()


# ---------------------------------------------------------------------------------
# Appendix 1
# ---------------------------------------------------------------------------------

def appendix_1() -> list[Claim]:
    rel = 0.0
    for car in FORMULA_CARS:
        rel = max(rel, abs(printed.appendix1_acceleration(**car) / float(mean_square(**car)["acceleration"]) - 1))
    return [
        Claim("A1-acceleration", "A1", "Appendix 1, second expression",
              "E[x2^2] = (ku^2 pi S0 (coff^2 conoff ks + coff^3 ku + ...)) / (coff^2 conoff^2 ks ms + ...)",
              f"largest relative difference between the printed expression and the engine's sprung-mass acceleration "
              f"mean square, {len(FORMULA_CARS)} cars", rel, kind="criterion", criterion=("<=", 1e-10),
              note=("the transcription labels it E[x_2^2] without the dot of (3.12); it is the acceleration's mean "
                    "square (its passive limit is (2.16)); the other five Appendix 1 expressions are proved equal to "
                    "the derived ones symbolically (tests/test_printed_mean_squares.py)")),
    ]


def claims() -> list[Claim]:
    """The quarter-car claims in thesis order (chapter 4 is in studies.claims_full_car)."""
    return chapter_1() + chapter_2() + chapter_3()


def late_claims() -> list[Claim]:
    """Chapters 5-6 and Appendix 1 (after the full-car chapter in thesis order)."""
    return chapter_5() + appendix_1()
