"""Real switching semiactive dampers on random roads, against the linear model (issues 6, 14).

The thesis analyses the *passive representation* of the semiactive damper (section
2.4, Fig 3.1): ``coff`` between the masses, ``alpha (con - coff)`` from the body to the
sky and ``(1 - alpha)(con - coff)`` from the wheel to the sky.  That linear model is
what the closed forms of :mod:`generated.quarter_car` evaluate.  A real semiactive
damper is one element between the masses whose coefficient is switched by the sign
conditions (2.11)-(2.13), and whose force follows its command with a lag.  This module
defines the real policies, simulates them on a white-noise road (or an ISO 8608 road,
:mod:`studies.roads`) with the batch simulator of :mod:`studies.simulator`, and
compares their mean squares with the closed forms over the section 3.3 grid;
:mod:`studies.switching_maps` does so over the damping plane of Figs 5.5-5.7.

Conventions (DESIGN.md)
-----------------------
* SI units.  State ``x = [x1, x2, x3, x4]`` of (3.2)-(3.5): suspension deflection
  ``x2_pos - x1_pos`` (m), sprung velocity ``v2`` (m/s), tire deflection
  ``x1_pos - x_in`` (m), unsprung velocity ``v1`` (m/s); ``v21 = v2 - v1`` is the
  relative velocity of (2.4)-(2.13), positive when the masses separate.  With a force
  lag two states follow: the damping forces ``F_s`` on the sprung and ``F_u`` on the
  unsprung mass (N).
* Road input: the road *velocity* ``v_in``, white noise of two-sided spectral density
  ``S0`` (m^2/s per rad/s): ``E[v_in(t) v_in(t')] = 2 pi S0 delta(t - t')``, so that
  ``E[y^2] = S0 * integral |H_y(w)|^2 dw`` (thesis (3.1)) for a linear car.
* Responses: ``acceleration`` (sprung mass, m/s^2), ``weighted_acceleration`` (the
  same through the ISO 2631-1 ``Wk`` weighting of :mod:`studies.comfort`, m/s^2),
  ``suspension`` (``x1``, m), ``tire`` (``x3``, m), as in
  :func:`generated.quarter_car.mean_square`.

The policies
------------
All act on the car through damping forces ``F_s`` on the sprung mass and ``F_u`` on the
unsprung mass (:func:`damper_forces`); ``dc = con - coff``.

``linear``, the passive representation (section 2.4, (3.3), (3.5)), the model of the
closed forms::

    F_s = -coff v21 - alpha dc v2,        F_u = +coff v21 - (1 - alpha) dc v1

``on-off``, one real damper between the masses, ``F_s = -c v21``, ``F_u = +c v21``,
``c`` in ``{coff, con}``::

    c = con   if (alpha v2 - (1 - alpha) v1) v21 >= 0,   else coff

  Skyhook (``alpha = 1``) is (2.11): on when ``v2 v21 >= 0``; groundhook
  (``alpha = 0``) is (2.12): on when ``-v1 v21 >= 0``.  The hybrid decision is the sign
  condition of the hybrid force demand of (2.13) *before* its per-component gating:
  the damper tension that would reproduce the passive representation's hooked forces,
  ``alpha dc v2`` on the body and ``-(1 - alpha) dc v1`` on the wheel, is
  ``dc (alpha v2 - (1 - alpha) v1)``, and the damper is switched on exactly when that
  tension has the sign of ``v21``, i.e. when a passive element can deliver it.  Where
  (2.11) and (2.12) agree the hybrid follows them; where they disagree the larger of
  ``alpha |v2|`` and ``(1 - alpha) |v1|`` decides.  Equivalently, for ``alpha > 1/2``
  it is skyhook with its threshold moved from 0 to ``-kappa``, on when
  ``v2 / v21 >= -kappa`` with ``kappa = (1 - alpha) / (2 alpha - 1)`` (groundhook
  likewise for ``alpha < 1/2``), so it is continuous in ``alpha``.

  At ``alpha = 1/2`` the rule is *always on*, the passive damper ``con``
  (``alpha v2 - (1 - alpha) v1 = v21 / 2``).  That is not an artefact of this rule: for
  ``v21 > 0`` either ``v2 >= 0`` (2.11 holds) or ``v1 < v2 < 0`` (2.12 holds), and
  likewise for ``v21 < 0``, so one of the two sign conditions of (2.13) holds in every
  state.  Switching on when *either* holds (the literal "demand of (2.13) is not
  zero") is therefore always on for every ``0 < alpha < 1``, and a vote weighted by
  ``alpha`` reduces to pure skyhook or pure groundhook.  A two-state damper driven only
  by the sign conditions cannot realise the hybrid at ``alpha = 1/2``; it takes a
  continuously variable damper.

``continuous``, the demanded force of (2.13) realised by a damper whose coefficient is
clipped to ``[coff, con]``::

    sigma_sky = v2   if v2 v21 >= 0   else 0                      (2.11), (2.13)
    sigma_gnd = v1   if -v1 v21 >= 0  else 0                      (2.12), (2.13)
    F_demand  = coff v21 + dc (alpha sigma_sky - (1 - alpha) sigma_gnd)
    c = clip(F_demand / v21, coff, con),   F_s = -c v21,   F_u = +c v21

  The gain ``G`` of (2.13) is ``dc``, so the demand is the passive representation's
  force: ``coff v21`` plus the skyhook force on the body and the groundhook force on
  the wheel, each gated by its own sign condition as (2.13) prints it (the thesis adds
  ``sigma_gnd`` as a force on the wheel; as a damper tension, which acts ``-F`` on the
  body and ``+F`` on the wheel, it enters with a minus sign).  Both gated terms have
  the sign of ``v21``, so ``c >= coff`` always and only the upper clip is active.

With ``con == coff`` every policy is the passive damper ``cs = coff``.  The real
policies are dissipative (``F_u v21 = c v21^2 >= 0``); the linear model is not: its
hooked dampers push against the sky.  All three are positively homogeneous (the
decisions depend on signs and ratios of velocities only), so every mean square is

The damper's force lag
----------------------
A real semiactive damper changes its force through a valve and the oil's and mounts'
compliance, in 10-20 ms.  With ``lag = tau > 0`` the forces the policy demands,
``[F_s, F_u]_demand = -D_m [v2, v1]`` in mode ``m``, are delivered through a first-order
lag, ``tau dF/dt = F_demand - F``: two more states, and each mode is still linear.  For
a fixed coefficient ``c`` this is a Maxwell element (the damper in series with a spring
``c / tau``).  The policy decides from the velocities as before.  The delivered force
of a lagged damper keeps its sign for a while after the relative velocity changes its
own (the series spring giving back what it stored): on the plane of Figs 5.5-5.7 it
opposes the relative velocity 18-25 % of the time at 10 ms and 29-39 % at 20 ms
(``active_fraction``).  A lag on the damping *coefficient* instead (``F = c(t) v21``,
always dissipative) is a different, gentler model, not simulated here.

Simulation
----------
:mod:`studies.simulator` integrates each linear mode exactly (Van Loan), the ``Wk``
cascade along with the car, many points and chains at once.  The mode is decided at
the start of each step and held over it, the one approximation, of first order in the
step ``h`` where the force jumps (the on-off damper without lag).  That error is not
small everywhere: on-off groundhook *chatters* (slides along a switching surface,
switching on and off every few steps), and its switching rate grows like ``1 / h``.
:func:`step_convergence`, which steps 1, 0.5 and 0.25 ms on the same road, measures
its rms suspension travel at ``zeta_s = 1`` (480 s of road) as +2.35 +- 0.11 % from 1
to 0.5 ms and +1.35 +- 0.07 % from 0.5 to 0.25 ms, first order, with 125, 210 and 372
switches per second (an earlier estimate from two independent roads, +5.4 +- 1.4 %,
was within its noise of this; the statement that 2 kHz changed the rms by at most about
2 % was wrong there).  The studies (:func:`study_table`, :mod:`studies.switching_maps`)
therefore step ``h`` and ``h / 2`` on the same road over a window of every point, report
the Richardson extrapolation ``2 E_{h/2} - E_h`` and quote the residual
``rms_{h/2} / rms_h - 1``: at most 3.3 % for ideal on-off dampers over the plane of
Figs 5.5-5.7, 0.7 % with a lag, 0.08 % for the continuous policy (whose force is
continuous in the state).  :func:`random_road_rms` and :func:`simulate` step ``h``
alone.

Statistics.  Every point has its own road (independent seeds), ``chains`` independent
chains started from the stationary law of the linear model and a burn-in of twice the
slowest decay time ``tau`` of the car with the damper held at ``coff`` (zero where the
start is exact: ``linear``, or ``con == coff``).  Second moments forget the start like
``exp(-2 t / tau)``, so what is left biases the mean square of a chain of length ``L``
by at most ``exp(-4) tau / (2 L)`` of the start's discrepancy: 1.1 % of it at the
slowest point of the maps (``zeta_off = 0.01``, ``tau = 14.9`` s, ``L = 12`` s), half a
percent of an rms that starts 90 % off in mean square.  The linear model with the same lag is stepped
on the same road and used as a control variate (its mean squares are known exactly);
the uncertainty of each mean square is the replicate spread of the chains (regression
estimator).  The studies lengthen each point until its 5 % verdict is decided at two
standard errors or a cap is reached.

>>> from generated.quarter_car import mean_square
>>> r = random_road_rms("linear", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5, duration=60.0)
>>> exact = float(mean_square(240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)["acceleration"])
>>> abs(r["acceleration"] - exact) < 4 * r["uncertainty"]["acceleration"]
True

The study
---------
:func:`study_table` runs the three policies for skyhook, hybrid and groundhook over
the section 3.3 grid (Table 3.1 car: ``rm = 0.15``, ``rk = 10``; ``coff = 0.2 cs``,
``con = 2.2 cs``, ``cs = 2 zeta_s sqrt(ks ms)``, ``zeta_s`` from 0.05 to 1) on an ISO
8608 class C road at 72 km/h and compares each rms with the closed form;
:func:`linear_model_accuracy` and :func:`accuracy_summary` say where the linear model
is within 5 % of the real policy.  Figures ``switching-acceleration``,
``switching-weighted-acceleration``, ``switching-suspension``, ``switching-tire``
(:func:`figures`); ``python -m studies.switching`` prints the table and the summary.
"""
from __future__ import annotations

import functools
import math
import time

import numpy as np

from generated.quarter_car import mean_square

from . import checks, comfort, figure_style, roads, simulator
from .rounding import DIMENSIONLESS_DECIMALS, SIMULATED_DIGITS, UNCERTAINTY_DIGITS, rounded
from .simulator import exact_discretisation

__all__ = [
    "POLICIES",
    "CONFIGURATIONS",
    "RESPONSES",
    "STUDY_CAR",
    "STUDY_ZETA",
    "STUDY_ROAD",
    "STUDY_DURATION",
    "STUDY_FINE",
    "STUDY_CAP",
    "SEMIACTIVE_SPLIT",
    "MAX_STEPS",
    "MAX_CHAINS",
    "MAX_CHAIN_STEPS",
    "MAX_SAMPLES",
    "damper_forces",
    "mode_matrices",
    "decision",
    "exact_discretisation",
    "closed_forms",
    "make_point",
    "relative_rms",
    "verdict",
    "point_records",
    "needed_by",
    "verdict_counts",
    "simulate",
    "random_road_rms",
    "step_convergence",
    "study_table",
    "STORED_DIGITS",
    "stored_table",
    "linear_model_accuracy",
    "accuracy_summary",
    "format_table",
    "figures",
]

#: Damper policies, in the order of the figures.
POLICIES = ("linear", "on-off", "continuous")

#: Decision-rule codes of :func:`decision`.
_KINDS = {"linear": 0, "on-off": 1, "continuous": 2}

#: Semiactive configuration -> alpha (skyhook share).
CONFIGURATIONS = {"skyhook": 1.0, "hybrid": 0.5, "groundhook": 0.0}

#: Responses compared (keys of :func:`random_road_rms`, as in ``mean_square``).
RESPONSES = simulator.RESPONSES

_UNITS = {"acceleration": "m/s^2", "weighted_acceleration": "m/s^2", "suspension": "m", "tire": "m"}

#: Table 3.1 car (= ``studies.quarter_car.TABLE_3_1``): rm = 0.15, rk = 10.
STUDY_CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Passive damping ratios of the study, section 3.3's range 0.05 to 1 (A, B, C included).
STUDY_ZETA = (0.05, 0.1, 0.175, 0.25, 0.4, 0.6, 0.8, 1.0)

#: Road of the study: ISO 8608 class and speed (m/s); 20 m/s = 72 km/h.
STUDY_ROAD = ("C", 20.0)

#: ``(coff, con) = (0.2 cs, 2.2 cs)``, section 3.3.
SEMIACTIVE_SPLIT = (0.2, 2.2)

#: First stage of every study point: simulated time after burn-in, summed over chains (s).
STUDY_DURATION = 320.0

#: Window of every study point stepped at both ``h`` and ``h / 2``, summed over chains (s).
STUDY_FINE = 64.0

#: Longest run of a study point (s, summed over chains): a point that would need more to
#: decide its verdicts stops and is reported undecided.
STUDY_CAP = 10240.0

#: Mode slots of the mode tables: off (c = coff), sky term, ground term, both, on (c = con).
_MODES = 5
_OFF, _ON = 0, simulator.ON_SLOT

#: Slowest decay time of the ``Wk`` cascade (s): part of every burn-in.
_WK_DECAY = 1.0 / float(-np.max(np.linalg.eigvals(comfort.wk_state_space()[0]).real))


# --- the policies -------------------------------------------------------------------


def _check_policy(policy):
    if policy not in POLICIES:
        raise ValueError(f"unknown policy {policy!r}; expected one of {POLICIES}")


def damper_forces(policy, v2, v1, coff, con, alpha):
    """Damping forces of a policy on the sprung and the unsprung mass.

    The formulas are those of the module docstring (``linear``: the passive
    representation; ``on-off``: (2.11)-(2.13) switching; ``continuous``: the (2.13)
    demand clipped to ``[coff, con]``).  Written directly from them, independently of
    the mode tables of :func:`mode_matrices`.

    Parameters
    ----------
    policy : str
        ``"linear"``, ``"on-off"`` or ``"continuous"``.
    v2, v1 : array_like
        Sprung and unsprung velocity, m/s.
    coff, con : float
        Off- and on-state damping, N*s/m.
    alpha : float
        Skyhook share in [0, 1].

    Returns
    -------
    (ndarray, ndarray)
        ``(F_s, F_u)`` in N, positive upward.

    Raises
    ------
    ValueError
        Unknown policy; ``coff`` or ``con`` negative, ``con < coff``, ``alpha`` outside
        ``[0, 1]``, a velocity not finite (named, as :mod:`generated.quarter_car` names
        them).
    TypeError
        An argument that is not a real number or an array of them.

    Examples
    --------
    Skyhook on-off is (2.11): the body moves up (``v2 > 0``) and the masses separate
    (``v21 > 0``), so the damper is on and pulls the body down with ``con v21``:

    >>> fs, fu = damper_forces("on-off", 0.3, 0.1, 200.0, 2000.0, 1.0)
    >>> print(f"{float(fs):.1f} {float(fu):.1f}")
    -400.0 400.0
    """
    _check_policy(policy)
    v2, v1 = checks.finite("v2", v2), checks.finite("v1", v1)
    coff, con = checks.nonnegative("coff", coff), checks.nonnegative("con", con)
    checks.ordered("con", "coff", con, coff)
    alpha = checks.unit_interval("alpha", alpha)
    dc = con - coff
    v21 = v2 - v1
    if policy == "linear":
        return -coff * v21 - alpha * dc * v2, coff * v21 - (1.0 - alpha) * dc * v1
    if policy == "on-off":
        c = np.where((alpha * v2 - (1.0 - alpha) * v1) * v21 >= 0.0, con, coff)
    else:
        sigma_sky = np.where(v2 * v21 >= 0.0, v2, 0.0)
        sigma_gnd = np.where(-v1 * v21 >= 0.0, v1, 0.0)
        demand = coff * v21 + dc * (alpha * sigma_sky - (1.0 - alpha) * sigma_gnd)
        with np.errstate(divide="ignore", invalid="ignore"):
            c = np.clip(demand / v21, coff, con)
        c = np.where(v21 == 0.0, con, c)  # F = c * 0 = 0 whichever c
    return -c * v21, c * v21


def _damping_rows(policy, coff, con, alpha):
    """Per mode slot, ``D`` with ``[F_s, F_u] = -D [v2, v1]``, shape (5, 2, 2)."""
    dc = con - coff
    if policy == "linear":
        d = np.array([[coff + alpha * dc, -coff], [-coff, coff + (1.0 - alpha) * dc]])
        return np.repeat(d[None], _MODES, axis=0)

    def damper(f2, f1):  # one element with tension F = f2 v2 + f1 v1
        return np.array([[f2, f1], [-f2, -f1]])

    off, on = damper(coff, -coff), damper(con, -con)
    if policy == "on-off":
        return np.array([off, off, off, off, on])
    return np.array([
        off,
        damper(coff + alpha * dc, -coff),
        damper(coff, -coff - (1.0 - alpha) * dc),
        damper(coff + alpha * dc, -coff - (1.0 - alpha) * dc),
        on,
    ])




def _check_lag(lag):
    lag = checks.scalar("lag", lag)
    if not (lag >= 0 and math.isfinite(lag)):
        raise ValueError(f"lag must be a non-negative finite time constant in s; got {lag!r}")
    return lag


def mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha, lag=0.0):
    """System matrices ``A_m`` of (3.6) for the five mode slots of a policy.

    Slots: 0 off (``c = coff``), 1 the (2.13) sky term only, 2 the ground term only,
    3 both, 4 on (``c = con``); ``on-off`` uses slots 0 and 4, ``continuous`` all five,
    ``linear`` has the passive representation (3.6) in every slot.  With ``lag > 0``
    the state gains the delivered forces ``F_s``, ``F_u``, which follow the demanded
    ``-D_m [v2, v1]`` with the time constant ``lag``.

    Parameters
    ----------
    policy : str
        ``"linear"``, ``"on-off"`` or ``"continuous"``.
    ms, mu, ks, ku, coff, con, alpha : float
        Car and damper (SI units).
    lag : float, optional
        Force time constant of the damper, s (0: the force follows at once).

    Returns
    -------
    ndarray
        Shape (5, 4, 4), or (5, 6, 6) with a lag; 1/s and the mixed units of the state.

    Raises
    ------
    ValueError
        Unknown policy, negative or non-finite ``lag``, a bad car (named as
        :func:`generated.quarter_car.mean_square` names it: masses and stiffnesses
        positive, ``0 <= coff <= con``, ``alpha`` in ``[0, 1]``, all finite).
    TypeError
        An argument that is not one real number.

    Examples
    --------
    The linear model is (3.6):

    >>> A = mode_matrices("linear", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)[0]
    >>> print(f"{A[1, 1]:.4f} {A[3, 3]:.4f}")
    -4.9000 -32.6667

    With a 10 ms lag the delivered sprung force relaxes at 100 1/s towards the demand:

    >>> A = mode_matrices("on-off", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 1.0, lag=0.01)[4]
    >>> print(f"{A[4, 4]:.1f} {A[4, 1]:.0f} {A[1, 4]:.6f}")
    -100.0 -215600 0.004167
    """
    _check_policy(policy)
    lag = _check_lag(lag)
    ms, mu, ks, ku, coff, con, alpha = (checks.scalar(n, v) for n, v in zip(
        ("ms", "mu", "ks", "ku", "coff", "con", "alpha"), (ms, mu, ks, ku, coff, con, alpha)))
    checks.car(ms, mu, ks, ku, coff, con, alpha)
    d = _damping_rows(policy, coff, con, alpha)
    n = 4 if lag == 0 else 6
    a = np.zeros((_MODES, n, n))
    a[:, 0, 1], a[:, 0, 3] = 1.0, -1.0
    a[:, 1, 0] = -ks / ms
    a[:, 2, 3] = 1.0
    a[:, 3, 0], a[:, 3, 2] = ks / mu, -ku / mu
    if lag == 0:
        a[:, 1, 1], a[:, 1, 3] = -d[:, 0, 0] / ms, -d[:, 0, 1] / ms
        a[:, 3, 1], a[:, 3, 3] = -d[:, 1, 0] / mu, -d[:, 1, 1] / mu
    else:
        a[:, 1, 4], a[:, 3, 5] = 1.0 / ms, 1.0 / mu
        a[:, 4, 1], a[:, 4, 3], a[:, 4, 4] = -d[:, 0, 0] / lag, -d[:, 0, 1] / lag, -1.0 / lag
        a[:, 5, 1], a[:, 5, 3], a[:, 5, 5] = -d[:, 1, 0] / lag, -d[:, 1, 1] / lag, -1.0 / lag
    return a


def _modes_of_states(v2, v1, onoff, continuous, a, b):
    """Mode slot of each row from its state (vectorised form of :func:`damper_forces`)."""
    v21 = v2 - v1
    p2, p1 = v2 * v21, v1 * v21
    if continuous is not None:
        # alpha v2 v21 [sky] - (1 - alpha) v1 v21 [gnd] >= v21^2  <=>  coff + dc * that / v21^2 >= con
        saturated = a * np.maximum(p2, 0.0) - b * np.minimum(p1, 0.0) >= v21 * v21
        mode = np.where(saturated, _ON, (p2 >= 0.0) + 2 * (p1 <= 0.0))
    if onoff is not None:
        on = (a * p2 - b * p1 >= 0.0) * _ON
        mode = on if continuous is None else np.where(onoff, on, mode)
    return mode if (onoff is not None or continuous is not None) else np.zeros(v2.shape, dtype=np.intp)



def decision(kinds, alphas):
    """The vectorised decision rule of the simulator: per row, the mode slot of its state.

    Parameters
    ----------
    kinds : array_like of int
        0 ``linear``, 1 ``on-off``, 2 ``continuous`` per row (any shape broadcasting
        against the states, e.g. ``(points, 1)``).
    alphas : array_like of float
        Skyhook share per row.

    Returns
    -------
    callable
        ``decide(v2, v1) -> ndarray of int``, the slot of :func:`mode_matrices` that
        :func:`damper_forces` gives at the velocities ``v2``, ``v1`` (m/s).
    """
    kinds = np.asarray(kinds)
    a = np.asarray(alphas, dtype=float)
    b = 1.0 - a
    onoff = kinds == _KINDS["on-off"]
    continuous = kinds == _KINDS["continuous"]
    linear = kinds == _KINDS["linear"]
    onoff_mask = onoff if onoff.any() else None
    continuous_mask = continuous if continuous.any() else None
    mixed_linear = bool(linear.any()) and not bool(linear.all())

    def decide(v2, v1):
        slot = _modes_of_states(v2, v1, onoff_mask, continuous_mask, a, b)
        return np.where(linear, 0, slot) if mixed_linear else slot

    return decide


def closed_forms(ms, mu, ks, ku, coff, con, alpha, S0=1.0):
    """The linear model's mean squares of :data:`RESPONSES`: the closed forms of
    :func:`generated.quarter_car.mean_square`, and :func:`studies.comfort.linear_weighted_acceleration`
    for the weighted one (SI units: m^2/s^4, m^2)."""
    closed = mean_square(ms, mu, ks, ku, coff, con, alpha, S0)  # validates the car, by name
    out = {key: float(closed[key]) for key in ("acceleration", "suspension", "tire")}
    out["weighted_acceleration"] = float(comfort.linear_weighted_acceleration(ms, mu, ks, ku, coff, con, alpha, S0))
    return {key: out[key] for key in RESPONSES}


def _slowest_decay_time(a):
    rate = -np.max(np.linalg.eigvals(a).real)
    return math.inf if rate <= 0 else 1.0 / rate


def make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0=1.0, lag=0.0, seed=0, burn_in=None):
    """A :class:`studies.simulator.Point`: the policy's modes, its linear reference
    (the passive representation with the same lag), the burn-in and the seed.

    The default burn-in is zero where the start is exactly stationary (``linear``, or
    ``con == coff``), else twice the slowest decay time of the car with the damper held
    at ``coff`` (or of the ``Wk`` cascade, whichever is slower), s.

    Raises
    ------
    ValueError
        Bad car (named as :func:`generated.quarter_car.mean_square` names it), unknown
        policy, negative ``lag`` or ``burn_in``, ``S0`` negative or not finite.
    """
    _check_policy(policy)
    lag = _check_lag(lag)
    S0 = float(checks.nonnegative("S0", checks.scalar("S0", S0)))
    mean_square(ms, mu, ks, ku, coff, con, alpha, 1.0)  # validates the car, by name
    modes = mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha, lag)
    reference = mode_matrices("linear", ms, mu, ks, ku, coff, con, alpha, lag)[0]
    if burn_in is None:
        if policy == "linear" or con == coff:
            burn_in = 0.0
        else:
            tau = _slowest_decay_time(modes[_OFF])
            tau = tau if math.isfinite(tau) else _slowest_decay_time(reference)
            burn_in = 2.0 * max(tau, _WK_DECAY)
    else:
        burn_in = float(checks.nonnegative("burn_in", checks.scalar("burn_in", burn_in)))
    return simulator.Point(modes=modes, kind=_KINDS[policy], alpha=float(alpha), reference=reference, S0=float(S0),
                           burn_in=float(burn_in), seed=seed, control=policy != "linear")


def relative_rms(mean, se, closed):
    """rms, its standard error, and both relative to the closed form's rms.

    Parameters
    ----------
    mean, se : float
        Estimated mean square and its standard error.
    closed : float
        The closed form's mean square.

    Returns
    -------
    dict
        ``rms``, ``rms_uncertainty`` (``se / (2 rms)``), ``rel_diff``
        (``rms / sqrt(closed) - 1``) and ``rel_uncertainty``.
    """
    rms = math.sqrt(max(mean, 0.0))
    closed_rms = math.sqrt(closed)
    error = 0.5 * se / rms if rms > 0 else math.inf
    return {"rms": rms, "rms_uncertainty": error, "rel_diff": rms / closed_rms - 1.0,
            "rel_uncertainty": error / closed_rms}


def verdict(rel_diff, rel_uncertainty, tolerance=0.05):
    """``within`` when ``|rel_diff|`` plus two standard errors is at most ``tolerance``,
    ``outside`` when ``|rel_diff|`` minus two standard errors exceeds it, else
    ``undecided``."""
    if abs(rel_diff) + 2.0 * rel_uncertainty <= tolerance:
        return "within"
    if abs(rel_diff) - 2.0 * rel_uncertainty > tolerance:
        return "outside"
    return "undecided"


# --- single points ------------------------------------------------------------------

#: Most steps one chain may take in :func:`random_road_rms` or :func:`simulate`
#: (burn-in included): 10^4 s of road at the default 1 ms, 15 times the longest chain
#: of :func:`study_table`.
MAX_STEPS = 10 ** 7

#: Most chains of one call (the noise of a block of steps is drawn at once: 128 steps x
#: 24 draws x chains x 8 bytes, 100 MB at this limit).
MAX_CHAINS = 4096

#: Most time points of :func:`simulate` (its history is returned: about 15 arrays of
#: this length, 240 MB).
MAX_SAMPLES = 2 * 10 ** 6

#: Most steps of one call over all its chains (``duration / step`` plus the burn-in of
#: every chain): a few minutes on one core.
MAX_CHAIN_STEPS = 2 * 10 ** 8


def _check_simulation(duration, step, chains, burn_in=0.0):
    """Positive finite ``duration`` and ``step`` (s), an integer ``chains`` in ``[3,
    MAX_CHAINS]``, and a run of at most :data:`MAX_STEPS` steps per chain and
    :data:`MAX_CHAIN_STEPS` in all.  (Whether ``step`` is fine enough for the car is the
    simulator's check: :data:`studies.simulator.STEP_LIMIT`.)"""
    duration = float(checks.positive("duration", checks.scalar("duration", duration)))
    step = float(checks.positive("step", checks.scalar("step", step)))
    chains = checks.count("chains", chains, 3, MAX_CHAINS)  # 3: the uncertainty is their spread
    per_chain = (duration / chains + burn_in) / step
    checks.at_most("steps per chain", per_chain, MAX_STEPS,
                   f"the road of a chain and its burn-in over the step: duration = {duration:g} s over {chains} "
                   f"chains, burn-in {burn_in:g} s, step = {step:g} s; take a longer step or a shorter duration")
    checks.at_most("steps over all chains", per_chain * chains, MAX_CHAIN_STEPS,
                   f"duration = {duration:g} s and {chains} burn-ins of {burn_in:g} s over step = {step:g} s; "
                   "take a longer step, a shorter duration or fewer chains")
    return duration, step, chains


def random_road_rms(policy, ms, mu, ks, ku, coff, con, alpha=0.5, S0=1.0, duration=600.0, seed=0,
                    step=1e-3, chains=16, burn_in=None, lag=0.0):
    """Mean squares of a quarter car with a (switching) semiactive damper on a random road.

    Simulates the policy (module docstring) at the step ``step``, each linear mode
    integrated exactly, on a white-noise road velocity of two-sided density ``S0``, and
    returns the mean squares of the sprung acceleration (raw and ISO 2631-1
    ``Wk``-weighted), the suspension deflection and the tire deflection with their
    standard errors (independent chains; the linear model on the same road as a control
    variate for the real policies).

    Parameters
    ----------
    policy : str
        ``"linear"`` (the passive representation: the closed forms' model),
        ``"on-off"`` or ``"continuous"``.
    ms, mu, ks, ku, coff, con, alpha : float
        Car and damper as in :func:`generated.quarter_car.mean_square` (SI units).
    S0 : float, optional
        Two-sided road-velocity density, m^2/s (:func:`studies.roads.equivalent_s0`
        for an ISO 8608 road).
    duration : float, optional
        Simulated time after burn-in, s, summed over the chains (rounded up to whole
        blocks of :data:`studies.simulator.CHUNK` steps per chain).
    seed : int, optional
        Seed of the road noise and of the initial states.
    step : float, optional
        Integration step ``h``, s (1 kHz by default).
    chains : int, optional
        Independent chains (at least 3); each is one replicate of the uncertainty.
    burn_in : float, optional
        Discarded time per chain, s (default: :func:`make_point`'s rule).
    lag : float, optional
        The damper's first-order force time constant, s (0: ideal).

    Returns
    -------
    dict
        ``acceleration``, ``weighted_acceleration`` (m^2/s^4), ``suspension``, ``tire``
        (m^2): mean squares; ``uncertainty``: the same keys, one standard error each;
        ``closed_form``: the linear model's (:func:`closed_forms`; no lag); ``on_fraction``:
        fraction of time at ``con`` (``None`` for ``linear``); ``switching_rate``: mode
        changes per second; ``active_fraction``: time the lagged force opposes the
        relative velocity (``None`` without lag); ``settings``: ``duration``, ``step``,
        ``chains``, ``burn_in``, ``lag``.

    Raises
    ------
    ValueError
        Bad car (as ``mean_square``), unknown policy, non-positive ``duration`` or
        ``step``, fewer than three or more than :data:`MAX_CHAINS` chains, negative
        ``lag``; a run longer than :data:`MAX_STEPS` steps per chain or
        :data:`MAX_CHAIN_STEPS` in all; a ``step`` too coarse for the exact
        integration of the car (``step`` times its fastest rate above
        :data:`studies.simulator.STEP_LIMIT`).
    TypeError
        A parameter that is not a number (``chains``: not an integer).

    Examples
    --------
    With ``con == coff`` the on-off damper is the passive damper ``cs``, which is also
    its linear reference: on the same road the two are the same car, and the control
    variate returns the closed form to rounding, with a zero uncertainty:

    >>> r = random_road_rms("on-off", 240.0, 36.0, 16000.0, 160000.0, 980.0, 980.0, duration=60.0)
    >>> passive = float(mean_square(240.0, 36.0, 16000.0, 160000.0, 980.0, 980.0, 0.5)["tire"])
    >>> abs(r["tire"] / passive - 1) < 1e-12 and r["uncertainty"]["tire"] < 1e-12 * passive
    True

    A real damper that differs from its reference keeps an uncertainty, here a
    continuously variable skyhook at configuration B:

    >>> r = random_road_rms("continuous", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 1.0, duration=60.0)
    >>> bool(0 < r["uncertainty"]["acceleration"] < 0.1 * r["acceleration"])
    True
    """
    duration, step, chains = _check_simulation(duration, step, chains)
    point = make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0, lag, seed, burn_in)
    _check_simulation(duration, step, chains, point.burn_in)
    closed = closed_forms(ms, mu, ks, ku, coff, con, alpha, S0)
    batch = simulator.Batch([point], decision, step=step, chains=chains, levels=1)
    block = simulator.CHUNK * step
    burn = math.ceil(point.burn_in / block)
    batch.advance(burn + math.ceil(duration / (chains * block)))
    est = batch.estimates()[0]
    return {
        **est["mean"],
        "uncertainty": est["se"],
        "closed_form": closed,
        "on_fraction": est["on_fraction"] if policy != "linear" else None,
        "switching_rate": est["switching_rate"]["coarse"],
        "active_fraction": est["active_fraction"],
        "settings": {"duration": est["duration"], "step": step, "chains": chains, "burn_in": est["burn_in"],
                     "lag": float(lag)},
    }


def simulate(policy, ms, mu, ks, ku, coff, con, alpha=0.5, S0=1.0, duration=1.0, step=1e-3, seed=0, x0=None,
             lag=0.0):
    """Time history of one chain (the integrator of :func:`random_road_rms`).

    Parameters
    ----------
    policy, ms, mu, ks, ku, coff, con, alpha, lag : as in :func:`random_road_rms`.
    S0 : float, optional
        Road-velocity density, m^2/s; ``0`` gives the free response from ``x0``.
    duration, step : float, optional
        s; at most :data:`MAX_SAMPLES` steps.
    seed : int, optional
        Seed of the road noise (and of ``x0`` if not given).
    x0 : array_like, optional
        Initial state ``[x1, v2, x3, v1]`` (with a lag, optionally followed by
        ``F_s, F_u``; they start at zero otherwise), the ``Wk`` filter at rest; default
        a draw from the stationary distribution of the linear model.

    Returns
    -------
    dict
        ``time`` (s); ``suspension``, ``sprung_velocity``, ``tire``,
        ``unsprung_velocity``, ``acceleration``, ``weighted_acceleration`` (SI);
        ``mode`` (the mode slot of :func:`mode_matrices` held over each step);
        ``damper_force`` (the delivered force on the unsprung mass, N; with a lag only),
        all at ``time``.

    Examples
    --------
    A free skyhook decay after the body is pushed 5 cm down on its spring:

    >>> out = simulate("on-off", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 1.0,
    ...                S0=0.0, duration=3.0, x0=[-0.05, 0.0, 0.0, 0.0])
    >>> bool(np.max(np.abs(out["suspension"][-500:])) < 0.01 * 0.05)
    True
    """
    duration = float(checks.positive("duration", checks.scalar("duration", duration)))
    step = float(checks.positive("step", checks.scalar("step", step)))
    checks.at_most("time points", duration / step, MAX_SAMPLES,
                   f"duration / step with duration = {duration:g} s, step = {step:g} s; the history is kept in "
                   "memory, about 15 arrays of that length")
    point = make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0, lag, seed, burn_in=0.0)
    start = None if x0 is None else np.asarray(x0, dtype=float).reshape(1, 1, -1)
    batch = simulator.Batch([point], decision, step=step, chains=1, levels=1, start=start)
    n = int(round(duration / step)) + 1
    out = batch.trajectory(n)
    x = out["x"]
    result = {
        "time": np.arange(n) * step,
        "acceleration": out["acceleration"],
        "weighted_acceleration": out["weighted_acceleration"],
        "suspension": x[:, 0],
        "sprung_velocity": x[:, 1],
        "tire": x[:, 2],
        "unsprung_velocity": x[:, 3],
        "mode": out["mode"],
    }
    if lag > 0:
        result["damper_force"] = x[:, 5]
    return result


def step_convergence(zeta_s=(0.25, 1.0), steps=(1e-3, 5e-4, 2.5e-4), duration=480.0, seed=0, chains=16,
                     car=None, road=STUDY_ROAD, lag=0.0, policies=("on-off", "continuous"), configurations=None):
    """Step-size error of the switching policies, each pair of steps on one road.

    For each consecutive pair ``(h, h / 2)`` of ``steps`` and each point, the car is
    stepped at both on the same road (:mod:`studies.simulator`), which resolves the
    difference with a small uncertainty.  ``linear`` is exact at any step and is left
    out.  A first-order error halves from one pair to the next.

    Parameters
    ----------
    zeta_s : sequence of float
        Passive damping ratios (the 0.2/2.2 rule).
    steps : sequence of float
        Steps, s, each half the previous one.
    duration : float
        Simulated time per point and pair after burn-in, summed over chains, s.
    lag : float
        Damper force time constant, s.
    policies, configurations : sequence of str, optional
        The real policies and configurations (default all of :data:`CONFIGURATIONS`).

    Returns
    -------
    list of dict
        Per configuration, policy, ``zeta_s``, response and pair: ``steps`` (h, h/2),
        ``ratio`` (rms at ``h / 2`` over rms at ``h``) and ``ratio_uncertainty`` (one
        standard error, paired chains), ``switching_rate`` (per second, at ``h`` and at
        ``h / 2``).
    """
    steps = tuple(float(h) for h in steps)
    if len(steps) < 2 or any(not math.isclose(b, a / 2, rel_tol=1e-9) for a, b in zip(steps, steps[1:])):
        raise ValueError(f"steps must halve from one to the next; got {steps!r}")
    car = dict(STUDY_CAR if car is None else car)
    s0 = roads.equivalent_s0(*road)
    records = []
    for pair, h in enumerate(steps[:-1]):
        points, keys = [], []
        for zeta in zeta_s:
            coff, con = _study_dampers(zeta, car)
            for name in (CONFIGURATIONS if configurations is None else configurations):
                alpha = CONFIGURATIONS[name]
                for policy in policies:
                    points.append(make_point(policy, **car, coff=coff, con=con, alpha=alpha, S0=s0, lag=lag,
                                             seed=(seed, pair, len(points))))
                    keys.append((name, policy, zeta))
        results = simulator.run(points, decision, step=h, chains=chains, levels=2, first=duration, fine=duration,
                                cap=duration)
        for (name, policy, zeta), result in zip(keys, results):
            for response in RESPONSES:
                records.append({"configuration": name, "policy": policy, "zeta_s": zeta, "response": response,
                                "lag": float(lag), "steps": (h, h / 2),
                                "ratio": 1.0 + result["residual"][response],
                                "ratio_uncertainty": result["residual_se"][response],
                                "switching_rate": (result["switching_rate"]["coarse"],
                                                   result["switching_rate"]["fine"])})
    return records


# --- the study ------------------------------------------------------------------------

def _study_dampers(zeta, car=STUDY_CAR):
    """``(coff, con) = (0.2, 2.2) * 2 zeta sqrt(ks ms)`` (section 3.3)."""
    cs = 2.0 * zeta * np.sqrt(car["ks"] * car["ms"])
    return SEMIACTIVE_SPLIT[0] * cs, SEMIACTIVE_SPLIT[1] * cs


def point_records(result, closed, tolerance=0.05):
    """Per response, the rms of a :func:`studies.simulator.run` result against the closed
    form: :func:`relative_rms`, the :func:`verdict`, the step residual and damper statistics."""
    out = {}
    for response in RESPONSES:
        rel = relative_rms(result["mean"][response], result["se"][response], closed[response])
        residual = result.get("residual", {}).get(response)
        out[response] = {
            **rel,
            "closed_form_rms": math.sqrt(closed[response]),
            "verdict": verdict(rel["rel_diff"], rel["rel_uncertainty"], tolerance),
            "step_residual": residual,
            "step_residual_uncertainty": result.get("residual_se", {}).get(response),
            "variance_reduction": result["variance_reduction"][response],
        }
    return out


def needed_by(closed, tolerance=0.05):
    """``needed(index, record)`` for :func:`studies.simulator.run`: the simulated time (s,
    summed over chains) point ``index`` needs until every response's verdict against
    ``closed[index]`` (dicts of mean squares) is decided, its standard errors shrinking
    like one over the square root of the length: ``duration (2 sigma / margin)^2`` for
    the undecided ones (``margin = | |rel_diff| - tolerance |``), and the current
    duration when all are decided."""
    def needed(index, result):
        duration = result["duration"]
        need = duration
        for response, r in point_records(result, closed[index], tolerance).items():
            if r["verdict"] == "undecided":
                margin = abs(abs(r["rel_diff"]) - tolerance)
                need = max(need, math.inf if margin == 0 else duration * (2 * r["rel_uncertainty"] / margin) ** 2)
        return need
    return needed


@functools.lru_cache(maxsize=8)
def _study(zeta_s, duration, step, seed, road, chains, fine, cap, tolerance):
    s0 = roads.equivalent_s0(*road)
    points, keys, closed = [], [], []
    for zeta in zeta_s:
        coff, con = _study_dampers(zeta)
        for name, alpha in CONFIGURATIONS.items():
            for policy in POLICIES:
                points.append(make_point(policy, **STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0,
                                         seed=(seed, len(points))))
                keys.append((zeta, name, alpha, policy, coff, con))
                closed.append(closed_forms(**STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0))
    real = needed_by(closed, tolerance)

    def needed(index, result):  # the linear model is a check of the simulator: one stage
        return 0.0 if keys[index][3] == "linear" else real(index, result)

    start = time.perf_counter()
    results = simulator.run(points, decision, step=step, chains=chains, levels=2, first=duration,
                            fine=min(fine, duration), cap=cap, needed=needed)
    elapsed = time.perf_counter() - start
    records = []
    for (zeta, name, alpha, policy, coff, con), result, target in zip(keys, results, closed):
        cs = coff / SEMIACTIVE_SPLIT[0]
        passive = closed_forms(**STUDY_CAR, coff=cs, con=cs, alpha=0.5, S0=s0)
        for response, r in point_records(result, target, tolerance).items():
            records.append({
                "configuration": name,
                "alpha": alpha,
                "policy": policy,
                "lag": 0.0,
                "zeta_s": zeta,
                "coff": coff,
                "con": con,
                "response": response,
                "unit": _UNITS[response],
                **r,
                "passive_rms": math.sqrt(passive[response]),
                "on_fraction": result["on_fraction"] if policy != "linear" else None,
                "switching_rate": (result["switching_rate"]["coarse"], result["switching_rate"].get("fine")),
                "duration": result["duration"],
                "capped": result["capped"],
                "needed": result["needed"],
                "cap": cap,
                "stages": result["stages"],
                "seconds": elapsed,
            })
    return tuple(records)


def study_table(zeta_s=STUDY_ZETA, duration=None, step=1e-3, seed=0, road=STUDY_ROAD, chains=16, fine=None,
                cap=None, tolerance=0.05):
    """Real policies against the closed forms over the section 3.3 grid.

    For each configuration (skyhook ``alpha = 1``, hybrid ``0.5``, groundhook ``0``),
    policy and ``zeta_s``: the Table 3.1 car (``rm = 0.15``, ``rk = 10``) with
    ``(coff, con) = (0.2, 2.2) * 2 zeta_s sqrt(ks ms)`` on the road ``road`` (ISO 8608
    class and speed in m/s, :func:`studies.roads.equivalent_s0`), every point on its own
    road, simulated by :func:`studies.simulator.run` at ``step`` and ``step / 2``
    (Richardson-extrapolated): a first stage of ``duration`` (default
    :data:`STUDY_DURATION`), then lengthened (by new chains) until every response's 5 %
    verdict is decided at two standard errors; a point whose projected length exceeds
    ``cap`` (default :data:`STUDY_CAP`) stops undecided.  The simulated linear model, a
    check of the simulator, runs the first stage only.

    Returns
    -------
    list of dict
        One record per configuration, policy, ``zeta_s`` and response with
        ``configuration``, ``alpha``, ``policy``, ``lag`` (0), ``zeta_s``, ``coff``, ``con``
        (N s/m), ``response``, ``unit``, ``rms`` and ``rms_uncertainty`` (simulation,
        one standard error), ``closed_form_rms`` (:func:`closed_forms`, the linear
        model), ``rel_diff`` (``rms / closed_form_rms - 1``), ``rel_uncertainty``,
        ``verdict`` (:func:`verdict`), ``step_residual`` (``rms_{h/2} / rms_h - 1``) and
        its uncertainty, ``variance_reduction`` (of the control variate),
        ``passive_rms`` (closed form of the passive damper ``cs = 2 zeta_s sqrt(ks
        ms)``), ``on_fraction`` (time at ``con``; ``None`` for ``linear``),
        ``switching_rate`` (per second at ``h`` and ``h / 2``), ``duration`` (s after
        burn-in, summed over chains), ``capped`` (stopped undecided: it would need more
        than ``cap``), ``needed`` (s, the projected length for a decision), ``cap``,
        ``stages`` and ``seconds`` (wall time of the whole study).  Relative
        differences do not depend on ``road`` (every mean square is proportional to
        ``S0``).
    """
    duration = STUDY_DURATION if duration is None else duration
    fine = STUDY_FINE if fine is None else fine
    cap = STUDY_CAP if cap is None else cap
    records = _study(tuple(float(z) for z in zeta_s), float(duration), float(step), int(seed), tuple(road),
                     int(chains), float(fine), float(max(cap, duration)), float(tolerance))
    return [dict(r) for r in records]


#: How the stored study records round their simulated fields (:mod:`studies.rounding`;
#: :func:`stored_table` and :func:`studies.switching_maps.save`): estimates to
#: ``SIMULATED_DIGITS`` (6), standard errors to ``UNCERTAINTY_DIGITS`` (2), relative
#: differences also to 1e-10 at most, the step residual to 1e-6.  Every other float (the damping pair, ``zeta_s``,
#: the closed forms, durations) is exact to rounding and keeps ``EXACT_DIGITS`` (9).
STORED_DIGITS = {
    "rms": SIMULATED_DIGITS,
    "mean": SIMULATED_DIGITS,
    "rel_diff": (SIMULATED_DIGITS, DIMENSIONLESS_DECIMALS),
    # a difference of two estimates on one road (1e-5 to 1e-2, its standard error at least 1e-5):
    # one ulp on the car moves it by 1e-10 absolute for on-off dampers, so 1e-6 absolute at most
    "step_residual": (SIMULATED_DIGITS, 6),
    "variance_reduction": SIMULATED_DIGITS,
    "on_fraction": SIMULATED_DIGITS,
    "active_fraction": SIMULATED_DIGITS,
    "switching_rate": SIMULATED_DIGITS,
    "needed": SIMULATED_DIGITS,
    "rms_uncertainty": UNCERTAINTY_DIGITS,
    "rel_uncertainty": UNCERTAINTY_DIGITS,
    "step_residual_uncertainty": UNCERTAINTY_DIGITS,
    "se": UNCERTAINTY_DIGITS,
}


def stored_table(table):
    """:func:`study_table` records as ``results/switching.json`` stores them: rounded by
    :data:`STORED_DIGITS`, without ``seconds`` (the wall time differs on every run and
    machine).  ``verdict`` stays the run's (from the unrounded values)."""
    return [rounded({k: v for k, v in r.items() if k != "seconds"}, fields=STORED_DIGITS) for r in table]


def linear_model_accuracy(table=None, tolerance=0.05):
    """Where the linear model (the closed forms) is within ``tolerance`` of each policy.

    A point is ``within`` when ``|rel_diff|`` plus two standard errors is at most
    ``tolerance``, ``outside`` when ``|rel_diff|`` minus two standard errors exceeds
    it, ``undecided`` otherwise (:func:`verdict`).

    Parameters
    ----------
    table : list of dict, optional
        :func:`study_table` records (default: the default study).
    tolerance : float, optional
        Relative tolerance on the rms (0.05: 5 %).

    Returns
    -------
    list of dict
        Per configuration, policy and response: ``within``, ``outside``,
        ``undecided`` (lists of ``zeta_s``), ``worst`` (``(zeta_s, rel_diff)`` of the
        largest ``|rel_diff|``) and ``range`` (smallest and largest ``rel_diff``).
    """
    table = study_table() if table is None else table
    groups = {}
    for record in table:
        groups.setdefault((record["configuration"], record["policy"], record["response"]), []).append(record)
    out = []
    for (name, policy, response), records in groups.items():
        verdicts = {"within": [], "outside": [], "undecided": []}
        for record in records:
            verdicts[verdict(record["rel_diff"], record["rel_uncertainty"], tolerance)].append(record["zeta_s"])
        worst = max(records, key=lambda r: abs(r["rel_diff"]))
        rel = [r["rel_diff"] for r in records]
        out.append({"configuration": name, "policy": policy, "response": response, **verdicts,
                    "worst": (worst["zeta_s"], worst["rel_diff"]), "range": (min(rel), max(rel))})
    return out


def _zeta_list(values):
    return ", ".join(f"{z:g}" for z in sorted(values)) if values else "none"


def verdict_counts(table, tolerance=0.05, responses=("acceleration", "suspension", "tire")):
    """Counts of the real policies' verdicts over ``responses``: ``within``, ``outside``,
    ``undecided`` and ``points``."""
    real = [r for r in table if r["policy"] != "linear" and r["response"] in responses]
    counts = {"within": 0, "outside": 0, "undecided": 0}
    for r in real:
        counts[verdict(r["rel_diff"], r["rel_uncertainty"], tolerance)] += 1
    return {**counts, "points": len(real)}


def accuracy_summary(table=None, tolerance=0.05):
    """The answer to issue 6 in words and numbers: where the linear model is within
    ``tolerance`` of the real policies, and where it misleads (from
    :func:`linear_model_accuracy` and :func:`study_table`).

    Returns
    -------
    str
        A paragraph, then one line per configuration and real policy.
    """
    table = study_table() if table is None else table
    accuracy = linear_model_accuracy(table, tolerance)
    real = [a for a in accuracy if a["policy"] != "linear"]
    raw = verdict_counts(table, tolerance)
    weighted = verdict_counts(table, tolerance, ("weighted_acceleration",))
    linear_rows = [r for r in table if r["policy"] == "linear"]
    linear_worst = max(abs(r["rel_diff"]) for r in linear_rows)
    linear_sigma = max(abs(r["rel_diff"]) / r["rel_uncertainty"] for r in linear_rows)
    real_rows = [r for r in table if r["policy"] != "linear"]
    residual = max(abs(r["step_residual"]) for r in real_rows)
    worst_residual = max(real_rows, key=lambda r: abs(r["step_residual"]))
    capped = sorted({(r["configuration"], r["policy"], r["zeta_s"]) for r in real_rows if r["capped"]})
    zetas = sorted({r["zeta_s"] for r in table})
    by_key = {(r["configuration"], r["policy"], r["zeta_s"], r["response"]): r for r in table}
    pct = f"{tolerance:.0%}"
    lines = [
        f"Over the section 3.3 grid (Table 3.1 car, rm = 0.15, rk = 10, (coff, con) = (0.2, 2.2) cs, "
        f"zeta_s = {zetas[0]:g}-{zetas[-1]:g}) the closed forms, i.e. the linear passive representation, "
        f"are within {pct} of the real damper (two standard errors included) at {raw['within']} of "
        f"{raw['points']} policy/response/damping points and more than {pct} off at {raw['outside']}; "
        f"{raw['undecided']} stay undecided ({len(capped)} points would need more than the cap of "
        f"{real_rows[0]['cap']:.0f} s of road to decide; the longest run was "
        f"{max(r['duration'] for r in real_rows):.0f} s).  For the ISO 2631-1 weighted acceleration: within at "
        f"{weighted['within']} of {weighted['points']}, outside at {weighted['outside']}, undecided at "
        f"{weighted['undecided']}.  Every point has its own road; the values are extrapolated to a zero step "
        f"from 1 and 0.5 ms on the same road, the correction being at most {residual:.1%} "
        f"({worst_residual['configuration']} {worst_residual['policy']}, {worst_residual['response']}, "
        f"zeta_s = {worst_residual['zeta_s']:g}).  The same simulation of the linear model stays within "
        f"{linear_worst:.1%} of the closed forms ({linear_sigma:.1f} standard errors at most), so the "
        f"differences are the policies', not the simulation's.",
    ]
    b = 0.25 if 0.25 in zetas else zetas[len(zetas) // 2]
    hybrid = by_key.get(("hybrid", "continuous", b, "acceleration"))
    if hybrid is not None:
        linear_ratio = hybrid["closed_form_rms"] / hybrid["passive_rms"]
        real_ratio = hybrid["rms"] / hybrid["passive_rms"]
        lines.append(
            f"At zeta_s = {b:g} (configuration B) the linear model gives the hybrid (alpha = 0.5) "
            f"{linear_ratio:.2f} times the passive rms acceleration (section 3.4's 'by half'); a continuously "
            f"variable damper realising (2.13) gives {real_ratio:.2f} times ({hybrid['rel_diff']:+.0%} on the "
            f"closed form), because the ground-hook term's reaction, which the model sends to the ground, "
            f"goes into the body.")
    for name in CONFIGURATIONS:
        for policy in ("on-off", "continuous"):
            parts = []
            for response in RESPONSES:
                a = next(x for x in real if (x["configuration"], x["policy"], x["response"]) == (name, policy, response))
                low, high = a["range"]
                parts.append(f"{response} {low:+.0%} to {high:+.0%} (within {pct} at zeta_s {_zeta_list(a['within'])})")
            lines.append(f"- {name} {policy}: " + "; ".join(parts) + ".")
    return "\n".join(lines)


def format_table(table=None):
    """The study as a Markdown table (rms values in the road's physical units)."""
    table = study_table() if table is None else table
    head = ("| configuration | policy | zeta_s | response | simulated rms | closed form | difference | verdict "
            "| step residual | passive |\n|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for r in table:
        scale, unit = (1.0, r["unit"]) if r["unit"] != "m" else (1000.0, "mm")
        verdict_text = r["verdict"] + (" at the cap" if r["capped"] and r["verdict"] == "undecided" else "")
        rows.append(
            f"| {r['configuration']} | {r['policy']} | {r['zeta_s']:g} | {r['response']} | "
            f"{r['rms'] * scale:.4g} +- {r['rms_uncertainty'] * scale:.2g} {unit} | "
            f"{r['closed_form_rms'] * scale:.4g} {unit} | {r['rel_diff']:+.1%} +- {r['rel_uncertainty']:.1%} | "
            f"{verdict_text} | {r['step_residual']:+.2%} | {r['passive_rms'] * scale:.4g} {unit} |")
    return "\n".join([head, *rows])


# --- figures ---------------------------------------------------------------------------

# markers as well as colours tell the three policies apart, also in greyscale
_STYLE = {
    "linear": {"marker": "o", "mfc": "none", "color": figure_style.COLORS[0], "label": "linear model, simulated"},
    "on-off": {"marker": "s", "color": figure_style.COLORS[2], "label": "on-off damper"},
    "continuous": {"marker": "^", "color": figure_style.COLORS[1], "label": "continuous damper"},
}

_TITLES = {
    "acceleration": ("rms sprung acceleration", "m/s$^2$", 1.0),
    "weighted_acceleration": ("ISO 2631-1 $W_k$-weighted rms acceleration", "m/s$^2$", 1.0),
    "suspension": ("rms suspension travel", "mm", 1000.0),
    "tire": ("rms tire deflection", "mm", 1000.0),
}


def _figure_table():
    # read at call time, so that a caller can shorten the study (the tests do)
    return study_table(zeta_s=STUDY_ZETA, duration=STUDY_DURATION, fine=STUDY_FINE, cap=STUDY_CAP)


def _comparison_figure(path, response, tolerance=0.05):
    FormatStrFormatter = figure_style.ticker().FormatStrFormatter

    full = _figure_table()
    table = [r for r in full if r["response"] == response]
    title, unit, scale = _TITLES[response]
    road_class, speed = STUDY_ROAD
    s0 = roads.equivalent_s0(road_class, speed)
    fine = np.geomspace(min(STUDY_ZETA), max(STUDY_ZETA), 60)
    fig, axes = figure_style.figure(2, 3, figure_style.TEXT_WIDTH, 4.8, sharex=True,
                                    gridspec_kw={"height_ratios": [3, 2]})
    for column, (name, alpha) in enumerate(CONFIGURATIONS.items()):
        top, bottom = axes[0, column], axes[1, column]
        coff, con = _study_dampers(fine)
        cs = coff / SEMIACTIVE_SPLIT[0]
        if response == "weighted_acceleration":
            closed = np.sqrt(comfort.linear_weighted_acceleration(**STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0))
            passive = np.sqrt(comfort.linear_weighted_acceleration(**STUDY_CAR, coff=cs, con=cs, alpha=0.5, S0=s0))
        else:
            closed = np.sqrt(mean_square(**STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0)[response])
            passive = np.sqrt(mean_square(**STUDY_CAR, coff=cs, con=cs, alpha=0.5, S0=s0)[response])
        top.plot(fine, closed * scale, "k-", lw=1.2, label="closed form (linear model)")
        top.plot(fine, passive * scale, color="0.6", ls=":", lw=1.0, label="passive $c_s$ (closed form)")
        bottom.axhspan(-100 * tolerance, 100 * tolerance, color="0.9", label=f"$\\pm${tolerance:.0%}")
        bottom.axhline(0.0, color="k", lw=0.8)
        for k, policy in enumerate(POLICIES):
            rows = sorted((r for r in table if r["configuration"] == name and r["policy"] == policy),
                          key=lambda r: r["zeta_s"])
            z = np.array([r["zeta_s"] for r in rows]) * (1.0 + 0.025 * (k - 1))  # offset markers apart
            style = dict(_STYLE[policy])
            top.errorbar(z, [r["rms"] * scale for r in rows], yerr=[2 * r["rms_uncertainty"] * scale for r in rows],
                         ls="none", ms=3.5, capsize=1.5, elinewidth=0.6, **style)
            style.pop("label")
            bottom.errorbar(z, [100 * r["rel_diff"] for r in rows], yerr=[200 * r["rel_uncertainty"] for r in rows],
                            ls="-", lw=0.7, ms=3.5, capsize=1.5, elinewidth=0.6, **style)
            for r, zz in zip(rows, z):
                if r["verdict"] == "undecided":
                    bottom.annotate("?", (zz, 100 * r["rel_diff"]), ha="center", va="bottom")
        top.set_xscale("log")
        top.set_yscale("log")
        top.set_title(f"{name} ($\\alpha$ = {alpha:g})")
        top.set_ylabel(f"rms ({unit})")
        figure_style.plain_log_labels(top)
        top.grid(True, which="both", alpha=0.3)
        bottom.set_yscale("symlog", linthresh=10.0)
        bottom.set_ylabel("simulated / closed form - 1 (%)")
        bottom.set_xlabel(r"passive damping ratio $\zeta_s$")
        bottom.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        bottom.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        bottom.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    band = axes[1, 0].get_legend_handles_labels()
    fig.legend(handles + band[0], labels + band[1], loc="outside lower center", ncols=3)
    real = [r for r in table if r["policy"] != "linear"]
    residual = max(abs(r["step_residual"]) for r in real)
    fig.suptitle(
        f"Real switching dampers against the linear model (the closed forms): {title} ({unit})\n"
        f"Table 3.1 car, ISO 8608 class {road_class} road at {speed * 3.6:g} km/h ($S_0$ = {s0:.3g} m$^2$/s), "
        r"$(c_{off}, c_{on}) = (0.2, 2.2)\,c_s$, a road per point;" "\n"
        "error bars 2 standard errors, ? undecided at the cap;\n"
        f"values extrapolated to a zero step from 1 and 0.5 ms "
        f"(step residual at most {100 * residual:.1f} %)")
    figure_style.save(fig, path)
    return fig


def figures() -> dict:
    """Figure name -> builder taking the output path (a ``.png``, the ``.pdf`` beside it)
    and returning the Figure.

    ``switching-acceleration``, ``switching-weighted-acceleration``,
    ``switching-suspension``, ``switching-tire``: for skyhook, hybrid and groundhook,
    the rms of the three policies over ``zeta_s`` against the closed form (top) and
    their relative difference (bottom, with the +-5 % band).  The four share one
    :func:`study_table` run (cached).
    """
    return figure_style.builders({f"switching-{response.replace('_', '-')}":
                                  functools.partial(_comparison_figure, response=response) for response in RESPONSES})


def main() -> None:
    """Print the study table, the accuracy summary and the timings."""
    start = time.perf_counter()
    table = study_table()
    elapsed = time.perf_counter() - start
    print(format_table(table))
    print()
    print(accuracy_summary(table))
    print(f"\n(study: {elapsed:.1f} s)")


if __name__ == "__main__":
    main()
