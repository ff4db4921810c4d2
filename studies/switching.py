"""Real switching semiactive dampers on random roads, against the linear model (issue 6).

The thesis analyses the *passive representation* of the semiactive damper (section
2.4, Fig 3.1): ``coff`` between the masses, ``alpha (con - coff)`` from the body to the
sky and ``(1 - alpha)(con - coff)`` from the wheel to the sky.  That linear model is
what the closed forms of :mod:`generated.quarter_car` evaluate.  A real semiactive
damper is one element between the masses whose coefficient is switched by the sign
conditions (2.11)-(2.13).  This module simulates the real policies on a white-noise
road (or an ISO 8608 road, :mod:`studies.roads`) and compares their mean squares with
the closed forms over the section 3.3 grid.

Conventions (DESIGN.md)
-----------------------
* SI units.  State ``x = [x1, x2, x3, x4]`` of (3.2)-(3.5): suspension deflection
  ``x2_pos - x1_pos`` (m), sprung velocity ``v2`` (m/s), tire deflection
  ``x1_pos - x_in`` (m), unsprung velocity ``v1`` (m/s); ``v21 = v2 - v1`` is the
  relative velocity of (2.4)-(2.13), positive when the masses separate.
* Road input: the road *velocity* ``v_in``, white noise of two-sided spectral density
  ``S0`` (m^2/s per rad/s): ``E[v_in(t) v_in(t')] = 2 pi S0 delta(t - t')``, so that
  ``E[y^2] = S0 * integral |H_y(w)|^2 dw`` (thesis (3.1)) for a linear car.
* Responses: ``acceleration`` (sprung mass, m/s^2), ``suspension`` (``x1``, m),
  ``tire`` (``x3``, m), as in :func:`generated.quarter_car.mean_square`.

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
proportional to ``S0``: relative differences do not depend on the road class or speed.

Piecewise-linear modes and exact integration
--------------------------------------------
Within a region of the state space each policy is linear, ``dx/dt = A_m x + B v_in``
with ``B = [0, 0, -1, 0]``: ``linear`` has one mode, ``on-off`` two (``c = coff``,
``c = con``) and ``continuous`` five (off; sky term only; ground term only; both; both
clipped at ``con``).  For a step ``h`` each mode is discretised exactly (Van Loan's
method, :func:`exact_discretisation`): ``x_{k+1} = Phi_m x_k + w_k`` with
``Phi_m = exp(A_m h)`` and ``w_k ~ N(0, Q_m)``, ``Q_m = 2 pi S0 integral_0^h
exp(A_m s) B B^T exp(A_m^T s) ds``.  The mode is decided at the start of each step from
the current state and held for the step: a first-order-in-``h`` switching approximation
(the switching instant is known to within one step); :func:`step_convergence` compares
1 kHz with 2 kHz.  Measured: a free on-off skyhook decay is off ``solve_ivp`` by 1.2 %
at 1 kHz, 0.6 % at 2 kHz (first order), the continuous policy (whose force is
continuous in the state) by 1e-4; on the road at configuration B, 1 kHz is within 2 %
of a 50 kHz Euler-Maruyama reference for on-off skyhook (the worst case) and within
0.5 % for the continuous policy, and 2 kHz changes the rms by at most about 2 % on
the study grid.  The white-noise input is never held constant over a step: its
exact integrated effect is the Gaussian ``w_k``.  The acceleration is sampled as
``a_k = (A_m x_k)[1]`` with the mode of that step (it has no feedthrough from
``v_in``).

Statistics.  :func:`random_road_rms` runs ``chains`` independent chains (vectorised,
one NumPy step for all) of ``duration / chains`` each, started from the stationary
distribution of the linear model (exact for ``linear``, and for any policy with
``con == coff``; otherwise a burn-in of twice the slowest decay time of the car with
the damper held at ``coff`` is simulated and discarded).  The mean square is the mean
over all samples; its uncertainty is the standard error of the chain means (batch
means with each independent chain as one batch).  Mean squares and uncertainties are
reproducible for a seed, and the same seed gives every car the same noise sequence
(common random numbers), which makes the comparison between policies sharper.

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
``switching-suspension``, ``switching-tire`` (:func:`figures`); ``python -m
studies.switching`` prints the table and the summary.
"""
from __future__ import annotations

import functools
import math
import time

import numpy as np
import scipy.linalg

from generated.quarter_car import mean_square

from . import roads

__all__ = [
    "POLICIES",
    "CONFIGURATIONS",
    "RESPONSES",
    "STUDY_CAR",
    "STUDY_ZETA",
    "STUDY_ROAD",
    "STUDY_DURATION",
    "SEMIACTIVE_SPLIT",
    "damper_forces",
    "mode_matrices",
    "exact_discretisation",
    "simulate",
    "random_road_rms",
    "step_convergence",
    "study_table",
    "linear_model_accuracy",
    "accuracy_summary",
    "format_table",
    "figures",
]

#: Damper policies, in the order of the figures.
POLICIES = ("linear", "on-off", "continuous")

#: Semiactive configuration -> alpha (skyhook share).
CONFIGURATIONS = {"skyhook": 1.0, "hybrid": 0.5, "groundhook": 0.0}

#: Responses compared (keys of :func:`random_road_rms`, as in ``mean_square``).
RESPONSES = ("acceleration", "suspension", "tire")

_UNITS = {"acceleration": "m/s^2", "suspension": "m", "tire": "m"}

#: Table 3.1 car (= ``studies.quarter_car.TABLE_3_1``): rm = 0.15, rk = 10.
STUDY_CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Passive damping ratios of the study, section 3.3's range 0.05 to 1 (A, B, C included).
STUDY_ZETA = (0.05, 0.1, 0.175, 0.25, 0.4, 0.6, 0.8, 1.0)

#: Road of the study: ISO 8608 class and speed (m/s); 20 m/s = 72 km/h.
STUDY_ROAD = ("C", 20.0)

#: ``(coff, con) = (0.2 cs, 2.2 cs)``, section 3.3.
SEMIACTIVE_SPLIT = (0.2, 2.2)

#: Simulated time per study point at ``zeta_s >= 0.25`` (s); lighter damping decorrelates
#: more slowly (correlation time ~ 1 / (zeta omega_s)) and gets ``0.25 / zeta_s`` times more.
STUDY_DURATION = 600.0

#: Mode slots of the mode tables: off (c = coff), sky term, ground term, both, on (c = con).
_MODES = 5
_OFF, _ON = 0, 4

#: Steps per chunk of pre-drawn noise (fixed: it fixes the order of the random draws).
_CHUNK = 1024

#: Road-velocity input vector ``B`` of (3.6).
_B = np.array([0.0, 0.0, -1.0, 0.0])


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

    Examples
    --------
    Skyhook on-off is (2.11): the body moves up (``v2 > 0``) and the masses separate
    (``v21 > 0``), so the damper is on and pulls the body down with ``con v21``:

    >>> fs, fu = damper_forces("on-off", 0.3, 0.1, 200.0, 2000.0, 1.0)
    >>> print(f"{float(fs):.1f} {float(fu):.1f}")
    -400.0 400.0
    """
    _check_policy(policy)
    v2, v1 = np.asarray(v2, dtype=float), np.asarray(v1, dtype=float)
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


def mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha):
    """System matrices ``A_m`` of (3.6) for the five mode slots of a policy.

    Slots: 0 off (``c = coff``), 1 the (2.13) sky term only, 2 the ground term only,
    3 both, 4 on (``c = con``); ``on-off`` uses slots 0 and 4, ``continuous`` all five,
    ``linear`` has the passive representation (3.6) in every slot.

    Returns
    -------
    ndarray
        Shape (5, 4, 4), 1/s and the mixed units of the state.

    Examples
    --------
    The linear model is (3.6):

    >>> A = mode_matrices("linear", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)[0]
    >>> print(f"{A[1, 1]:.4f} {A[3, 3]:.4f}")
    -4.9000 -32.6667
    """
    _check_policy(policy)
    d = _damping_rows(policy, coff, con, alpha)
    a = np.zeros((_MODES, 4, 4))
    a[:, 0, 1], a[:, 0, 3] = 1.0, -1.0
    a[:, 1, 0] = -ks / ms
    a[:, 1, 1], a[:, 1, 3] = -d[:, 0, 0] / ms, -d[:, 0, 1] / ms
    a[:, 2, 3] = 1.0
    a[:, 3, 0], a[:, 3, 2] = ks / mu, -ku / mu
    a[:, 3, 1], a[:, 3, 3] = -d[:, 1, 0] / mu, -d[:, 1, 1] / mu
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


# --- exact discretisation -------------------------------------------------------------

def exact_discretisation(A, B, step, intensity):
    """Exact discretisation of ``dx/dt = A x + B v`` with white noise ``v``.

    ``E[v(t) v(t')] = intensity * delta(t - t')`` (``intensity = 2 pi S0`` for the road
    velocity).  Van Loan (1978): with ``F = expm([[-A, intensity B B^T], [0, A^T]] h)``,
    ``Phi = F22^T`` and ``Q = Phi F12 = intensity integral_0^h exp(A s) B B^T
    exp(A^T s) ds``.

    Parameters
    ----------
    A : (n, n) array_like
    B : (n,) array_like
    step : float
        ``h``, s.
    intensity : float
        White-noise intensity of ``v``.

    Returns
    -------
    (ndarray, ndarray)
        ``Phi = exp(A h)`` and the step covariance ``Q`` (symmetrised).

    Examples
    --------
    A scalar Ornstein-Uhlenbeck process, ``Q = intensity (1 - exp(2 a h)) / (-2 a)``:

    >>> phi, q = exact_discretisation([[-2.0]], [1.0], 0.1, 3.0)
    >>> bool(np.isclose(q[0, 0], 3.0 * (1 - np.exp(-0.4)) / 4.0, rtol=1e-13))
    True
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(-1)
    n = A.shape[0]
    van_loan = np.zeros((2 * n, 2 * n))
    van_loan[:n, :n] = -A
    van_loan[:n, n:] = intensity * np.outer(B, B)
    van_loan[n:, n:] = A.T
    f = scipy.linalg.expm(van_loan * step)
    phi = f[n:, n:].T
    q = phi @ f[:n, n:]
    return phi, 0.5 * (q + q.T)


def _noise_factor(q):
    """``L`` with ``L L^T = Q`` (Cholesky, or eigen-factor if Q is numerically singular)."""
    try:
        return np.linalg.cholesky(q)
    except np.linalg.LinAlgError:
        w, v = np.linalg.eigh(q)
        return v * np.sqrt(np.clip(w, 0.0, None))


def _slowest_decay_time(a):
    rate = -np.max(np.linalg.eigvals(a).real)
    return math.inf if rate <= 0 else 1.0 / rate


# --- simulation core -------------------------------------------------------------------

def _check_simulation(duration, step, chains, burn_in):
    for name, value in (("duration", duration), ("step", step)):
        if not (isinstance(value, (int, float, np.floating)) and value > 0 and math.isfinite(value)):
            raise ValueError(f"{name} must be positive and finite; got {value!r}")
    if not (isinstance(chains, (int, np.integer)) and chains >= 2):
        raise ValueError(f"chains must be an integer >= 2 (the uncertainty is their spread); got {chains!r}")
    if burn_in is not None and not (burn_in >= 0 and math.isfinite(burn_in)):
        raise ValueError(f"burn_in must be non-negative and finite; got {burn_in!r}")


def _prepare(policy, ms, mu, ks, ku, coff, con, alpha, S0, step, burn_in):
    """Step tables of one car: ``M`` (5, 9, 8) maps ``[x_k, xi_k]`` to
    ``[x_{k+1}, a_k, x_k]`` per mode (``xi_k`` standard normal), the stationary factor
    of the linear model, the burn-in and the closed form."""
    _check_policy(policy)
    closed = mean_square(ms, mu, ks, ku, coff, con, alpha, S0)  # validates the car, by name
    intensity = 2.0 * math.pi * S0
    modes = mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha)
    table = np.zeros((_MODES, 9, 8))
    for m in range(_MODES):
        phi, q = exact_discretisation(modes[m], _B, step, intensity)
        table[m, :4, :4] = phi
        table[m, :4, 4:] = _noise_factor(q)
        table[m, 4, :4] = modes[m, 1]
        table[m, 5:, :4] = np.eye(4)
    linear = mode_matrices("linear", ms, mu, ks, ku, coff, con, alpha)[0]
    stationary = scipy.linalg.solve_continuous_lyapunov(linear, -intensity * np.outer(_B, _B))
    if burn_in is None:
        if policy == "linear" or con == coff:
            burn_in = 0.0  # the start is exactly stationary
        else:
            tau = _slowest_decay_time(modes[_OFF])
            burn_in = 2.0 * (tau if math.isfinite(tau) else _slowest_decay_time(linear))
    return {
        "policy": policy,
        "alpha": float(alpha),
        "table": table,
        "start": _noise_factor(0.5 * (stationary + stationary.T)),
        "burn_in_steps": int(math.ceil(burn_in / step)),
        "closed_form": {key: float(closed[key]) for key in RESPONSES},
    }


def _march(cars, seeds, steps, chains, x0=None):
    """Step all ``cars`` x ``chains`` together for ``max(steps)`` steps.

    Yields per chunk ``(first_step, samples, modes)``: ``samples`` (k, rows, 5) holds
    ``[a, x1, x2, x3, x4]`` at each step, ``modes`` (k, rows) the mode slot; rows are
    car-major (``car * chains + chain``).  Each distinct seed drives its own noise
    streams; cars with the same seed share them (common random numbers).  ``x0``
    (rows, 4), if given, replaces the stationary draws as the initial states.
    """
    n_cars = len(cars)
    rows = n_cars * chains
    flat = np.concatenate([car["table"] for car in cars])  # (n_cars * 5, 9, 8)
    base = np.repeat(np.arange(n_cars) * _MODES, chains)
    groups = sorted(set(seeds))
    group_of_car = np.array([groups.index(s) for s in seeds])
    streams = []
    y = np.zeros((rows, 8))
    for g, seed in enumerate(groups):
        start_stream, noise_stream = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
        streams.append(noise_stream)
        xi0 = start_stream.standard_normal((chains, 4))
        for i in np.flatnonzero(group_of_car == g):
            y[i * chains:(i + 1) * chains, :4] = xi0 @ cars[i]["start"].T
    if x0 is not None:
        y[:, :4] = x0
    policies = np.repeat([car["policy"] for car in cars], chains)
    a = np.repeat([car["alpha"] for car in cars], chains)
    b = 1.0 - a
    onoff = policies == "on-off"
    continuous = policies == "continuous"
    switching = bool(onoff.any() or continuous.any())
    onoff = onoff if onoff.any() else None
    continuous = continuous if continuous.any() else None
    fixed = None if switching else np.take(flat, base, axis=0)
    out = np.empty((rows, 9))
    y_cars = y.reshape(n_cars, chains, 8)
    total = int(max(steps))
    for first in range(0, total, _CHUNK):
        k = min(_CHUNK, total - first)
        noise = np.stack([s.standard_normal((_CHUNK, chains, 4)) for s in streams])
        samples = np.empty((k, rows, 5))  # step-major: each step writes one contiguous block
        modes = np.zeros((k, rows), dtype=np.int8)
        for j in range(k):
            if switching:
                mode = _modes_of_states(y[:, 1], y[:, 3], onoff, continuous, a, b)
                matrices = np.take(flat, base + mode, axis=0)
                modes[j] = mode
            else:
                matrices = fixed
            if len(groups) == 1:
                y_cars[:, :, 4:] = noise[0, j]
            else:
                y_cars[:, :, 4:] = noise[group_of_car, j]
            np.einsum("rij,rj->ri", matrices, y, out=out)
            samples[j] = out[:, 4:]
            y[:, :4] = out[:, :4]
        yield first, samples, modes


def _run(cars, seeds, durations, step, chains):
    """Mean squares, their standard errors and the time fraction at ``con`` per car."""
    per_chain = [int(math.ceil(d / (chains * step))) for d in durations]
    burn = [car["burn_in_steps"] for car in cars]
    steps = [p + q for p, q in zip(per_chain, burn)]
    rows = len(cars) * chains
    lo = np.repeat(burn, chains)
    hi = np.repeat(steps, chains)
    sums = np.zeros((rows, 3))
    on = np.zeros(rows)
    for first, samples, modes in _march(cars, seeds, steps, chains):
        index = first + np.arange(samples.shape[0])
        window = (index[:, None] >= lo[None, :]) & (index[:, None] < hi[None, :])
        squares = samples[:, :, (0, 1, 3)] ** 2  # acceleration, suspension x1, tire x3
        sums += np.einsum("kr,krq->rq", window, squares)
        on += np.sum(window & (modes == _ON), axis=0)
    results = []
    for i, car in enumerate(cars):
        rows_i = slice(i * chains, (i + 1) * chains)
        chain_means = sums[rows_i] / per_chain[i]
        mean = chain_means.mean(axis=0)
        error = chain_means.std(axis=0, ddof=1) / math.sqrt(chains)
        switching = car["policy"] != "linear"
        results.append({
            **{key: float(mean[q]) for q, key in enumerate(RESPONSES)},
            "uncertainty": {key: float(error[q]) for q, key in enumerate(RESPONSES)},
            "on_fraction": float(on[rows_i].sum() / (per_chain[i] * chains)) if switching else None,
            "closed_form": car["closed_form"],
            "settings": {
                "duration": per_chain[i] * chains * step,
                "step": step,
                "chains": chains,
                "burn_in": burn[i] * step,
            },
        })
    return results


def random_road_rms(policy, ms, mu, ks, ku, coff, con, alpha=0.5, S0=1.0, duration=600.0, seed=0,
                    step=1e-3, chains=16, burn_in=None):
    """Mean squares of a quarter car with a (switching) semiactive damper on a random road.

    Simulates the policy (module docstring) with exact per-mode integration on a
    white-noise road velocity of two-sided density ``S0``, and returns the mean squares
    of the sprung acceleration, the suspension deflection and the tire deflection with
    their statistical uncertainty (batch means over independent chains).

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
        Simulated time after burn-in, s, summed over the chains.
    seed : int, optional
        Seed of the road noise and of the initial states.
    step : float, optional
        Integration step ``h``, s (1 kHz by default).
    chains : int, optional
        Independent chains; each is one batch of the uncertainty estimate.
    burn_in : float, optional
        Discarded time per chain, s.  Default: 0 when the start is exactly stationary
        (``linear``, or ``con == coff``), else twice the slowest decay time of the car
        with the damper at ``coff``.

    Returns
    -------
    dict
        ``acceleration`` (m^2/s^4), ``suspension``, ``tire`` (m^2): mean squares;
        ``uncertainty``: the same keys, one standard error of each mean square;
        ``closed_form``: :func:`generated.quarter_car.mean_square` of the linear model
        for the same keys; ``on_fraction``: fraction of time at ``con`` (``None`` for
        ``linear``); ``settings``: ``duration``, ``step``, ``chains``, ``burn_in``.

    Raises
    ------
    ValueError
        Bad car (as ``mean_square``), unknown policy, non-positive ``duration`` or
        ``step``, fewer than two chains.

    Examples
    --------
    With ``con == coff`` the on-off damper is the passive damper ``cs``:

    >>> r = random_road_rms("on-off", 240.0, 36.0, 16000.0, 160000.0, 980.0, 980.0, duration=60.0)
    >>> passive = float(mean_square(240.0, 36.0, 16000.0, 160000.0, 980.0, 980.0, 0.5)["tire"])
    >>> abs(r["tire"] - passive) < 4 * r["uncertainty"]["tire"]
    True
    """
    _check_simulation(duration, step, chains, burn_in)
    car = _prepare(policy, ms, mu, ks, ku, coff, con, alpha, S0, step, burn_in)
    return _run([car], [seed], [duration], step, chains)[0]


def simulate(policy, ms, mu, ks, ku, coff, con, alpha=0.5, S0=1.0, duration=1.0, step=1e-3, seed=0, x0=None):
    """Time history of one chain (the integrator of :func:`random_road_rms`).

    Parameters
    ----------
    policy, ms, mu, ks, ku, coff, con, alpha : as in :func:`random_road_rms`.
    S0 : float, optional
        Road-velocity density, m^2/s; ``0`` gives the free response from ``x0``.
    duration, step : float, optional
        s.
    seed : int, optional
        Seed of the road noise (and of ``x0`` if not given).
    x0 : (4,) array_like, optional
        Initial state ``[x1, v2, x3, v1]``; default a draw from the stationary
        distribution of the linear model.

    Returns
    -------
    dict
        ``time`` (s); ``suspension``, ``sprung_velocity``, ``tire``,
        ``unsprung_velocity``, ``acceleration`` (SI); ``mode`` (the mode slot of
        :func:`mode_matrices` held over each step), all at ``time``.

    Examples
    --------
    A free skyhook decay after the body is pushed 5 cm down on its spring:

    >>> out = simulate("on-off", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 1.0,
    ...                S0=0.0, duration=3.0, x0=[-0.05, 0.0, 0.0, 0.0])
    >>> bool(np.max(np.abs(out["suspension"][-500:])) < 0.01 * 0.05)
    True
    """
    _check_simulation(duration, step, 2, None)
    if not (S0 >= 0 and math.isfinite(S0)):
        raise ValueError(f"S0 must be non-negative and finite; got {S0!r}")
    car = _prepare(policy, ms, mu, ks, ku, coff, con, alpha, S0 if S0 > 0 else 1.0, step, 0.0)
    if S0 == 0:
        car["table"][:, :4, 4:] = 0.0  # no road: the free response
    if x0 is not None:
        x0 = np.asarray(x0, dtype=float).reshape(1, 4)
    n = int(round(duration / step)) + 1
    samples, modes = [], []
    for _, s, m in _march([car], [seed], [n], 1, x0=x0):
        samples.append(s[:, 0])
        modes.append(m[:, 0])
    s = np.concatenate(samples)
    return {
        "time": np.arange(n) * step,
        "acceleration": s[:, 0],
        "suspension": s[:, 1],
        "sprung_velocity": s[:, 2],
        "tire": s[:, 3],
        "unsprung_velocity": s[:, 4],
        "mode": np.concatenate(modes),
    }


def step_convergence(zeta_s=(0.25, 1.0), steps=(1e-3, 5e-4), duration=1200.0, seed=0, chains=16,
                     car=None, road=STUDY_ROAD):
    """Mean squares of the switching policies at two steps (1 kHz and 2 kHz by default).

    The switching decision is first order in ``h``; this measures what that costs at
    the study's points.  ``linear`` is exact at any step and is left out.

    Returns
    -------
    list of dict
        Per configuration, policy, ``zeta_s`` and response: ``ratio`` (rms at the finer
        step over rms at the coarser) and ``ratio_uncertainty`` (one standard error,
        the two runs being independent).
    """
    car = dict(STUDY_CAR if car is None else car)
    s0 = roads.equivalent_s0(*road)
    records = []
    for zeta in zeta_s:
        coff, con = _study_dampers(zeta, car)
        runs = {}
        for h in steps:
            cars, keys = [], []
            for name, alpha in CONFIGURATIONS.items():
                for policy in ("on-off", "continuous"):
                    cars.append(_prepare(policy, **car, coff=coff, con=con, alpha=alpha, S0=s0, step=h, burn_in=None))
                    keys.append((name, policy))
            runs[h] = dict(zip(keys, _run(cars, [seed] * len(cars), [duration] * len(cars), h, chains)))
        coarse, fine = runs[steps[0]], runs[steps[1]]
        for key in coarse:
            for response in RESPONSES:
                a, b = coarse[key], fine[key]
                ratio = math.sqrt(b[response] / a[response])
                error = 0.5 * ratio * math.hypot(a["uncertainty"][response] / a[response],
                                                 b["uncertainty"][response] / b[response])
                records.append({"configuration": key[0], "policy": key[1], "zeta_s": zeta, "response": response,
                                "steps": tuple(steps), "ratio": ratio, "ratio_uncertainty": error})
    return records


# --- the study ------------------------------------------------------------------------

def _study_dampers(zeta, car=STUDY_CAR):
    """``(coff, con) = (0.2, 2.2) * 2 zeta sqrt(ks ms)`` (section 3.3)."""
    cs = 2.0 * zeta * math.sqrt(car["ks"] * car["ms"])
    return SEMIACTIVE_SPLIT[0] * cs, SEMIACTIVE_SPLIT[1] * cs


def _study_duration(zeta, duration):
    return duration * max(1.0, 0.25 / zeta)


@functools.lru_cache(maxsize=8)
def _study(zeta_s, duration, step, seed, road, chains):
    s0 = roads.equivalent_s0(*road)
    records = []
    for zeta in zeta_s:
        coff, con = _study_dampers(zeta)
        cars, keys = [], []
        for name, alpha in CONFIGURATIONS.items():
            for policy in POLICIES:
                cars.append(_prepare(policy, **STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0, step=step,
                                     burn_in=None))
                keys.append((name, alpha, policy))
        span = _study_duration(zeta, duration)
        results = _run(cars, [seed] * len(cars), [span] * len(cars), step, chains)
        cs = coff / SEMIACTIVE_SPLIT[0]
        passive = mean_square(**STUDY_CAR, coff=cs, con=cs, alpha=0.5, S0=s0)
        for (name, alpha, policy), result in zip(keys, results):
            for response in RESPONSES:
                closed = math.sqrt(result["closed_form"][response])
                rms = math.sqrt(result[response])
                error = 0.5 * result["uncertainty"][response] / rms
                records.append({
                    "configuration": name,
                    "alpha": alpha,
                    "policy": policy,
                    "zeta_s": zeta,
                    "coff": coff,
                    "con": con,
                    "response": response,
                    "unit": _UNITS[response],
                    "rms": rms,
                    "rms_uncertainty": error,
                    "closed_form_rms": closed,
                    "rel_diff": rms / closed - 1.0,
                    "rel_uncertainty": error / closed,
                    "passive_rms": math.sqrt(float(passive[response])),
                    "on_fraction": result["on_fraction"],
                    "duration": result["settings"]["duration"],
                })
    return tuple(records)


def study_table(zeta_s=STUDY_ZETA, duration=STUDY_DURATION, step=1e-3, seed=0, road=STUDY_ROAD, chains=16):
    """Real policies against the closed forms over the section 3.3 grid.

    For each configuration (skyhook ``alpha = 1``, hybrid ``0.5``, groundhook ``0``),
    policy and ``zeta_s``: the Table 3.1 car (``rm = 0.15``, ``rk = 10``) with
    ``(coff, con) = (0.2, 2.2) * 2 zeta_s sqrt(ks ms)`` on the road ``road`` (ISO 8608
    class and speed in m/s, :func:`studies.roads.equivalent_s0`), simulated by
    :func:`random_road_rms` with the same ``seed`` for every point (common random
    numbers), ``duration * max(1, 0.25 / zeta_s)`` seconds each.

    Returns
    -------
    list of dict
        One record per configuration, policy, ``zeta_s`` and response with
        ``configuration``, ``alpha``, ``policy``, ``zeta_s``, ``coff``, ``con`` (N s/m),
        ``response``, ``unit``, ``rms`` and ``rms_uncertainty`` (simulation, one
        standard error), ``closed_form_rms`` (:func:`generated.quarter_car.mean_square`,
        the linear model), ``rel_diff`` (``rms / closed_form_rms - 1``),
        ``rel_uncertainty``, ``passive_rms`` (closed form of the passive damper
        ``cs = 2 zeta_s sqrt(ks ms)`` on the same road, for reference), ``on_fraction``
        (time at ``con``; ``None`` for ``linear``) and ``duration`` (s).  Relative differences do not depend on ``road`` (every
        mean square is proportional to ``S0``).
    """
    records = _study(tuple(float(z) for z in zeta_s), float(duration), float(step), int(seed), tuple(road),
                     int(chains))
    return [dict(r) for r in records]


def _verdict(record, tolerance):
    low = abs(record["rel_diff"]) - 2.0 * record["rel_uncertainty"]
    high = abs(record["rel_diff"]) + 2.0 * record["rel_uncertainty"]
    return "within" if high <= tolerance else "outside" if low > tolerance else "undecided"


def linear_model_accuracy(table=None, tolerance=0.05):
    """Where the linear model (the closed forms) is within ``tolerance`` of each policy.

    A point is ``within`` when ``|rel_diff|`` plus two standard errors is at most
    ``tolerance``, ``outside`` when ``|rel_diff|`` minus two standard errors exceeds
    it, ``undecided`` otherwise.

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
            verdicts[_verdict(record, tolerance)].append(record["zeta_s"])
        worst = max(records, key=lambda r: abs(r["rel_diff"]))
        rel = [r["rel_diff"] for r in records]
        out.append({"configuration": name, "policy": policy, "response": response, **verdicts,
                    "worst": (worst["zeta_s"], worst["rel_diff"]), "range": (min(rel), max(rel))})
    return out


def _zeta_list(values):
    return ", ".join(f"{z:g}" for z in sorted(values)) if values else "none"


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
    points = sum(len(a["within"]) + len(a["outside"]) + len(a["undecided"]) for a in real)
    within = sum(len(a["within"]) for a in real)
    outside = sum(len(a["outside"]) for a in real)
    linear_rows = [r for r in table if r["policy"] == "linear"]
    linear_worst = max(abs(r["rel_diff"]) for r in linear_rows)
    linear_sigma = max(abs(r["rel_diff"]) / r["rel_uncertainty"] for r in linear_rows)
    zetas = sorted({r["zeta_s"] for r in table})
    by_key = {(r["configuration"], r["policy"], r["zeta_s"], r["response"]): r for r in table}
    pct = f"{tolerance:.0%}"
    lines = [
        f"Over the section 3.3 grid (Table 3.1 car, rm = 0.15, rk = 10, (coff, con) = (0.2, 2.2) cs, "
        f"zeta_s = {zetas[0]:g}-{zetas[-1]:g}) the closed forms, i.e. the linear passive representation, "
        f"are within {pct} of the real damper (two standard errors included) at {within} of {points} "
        f"policy/response/damping points and more than {pct} off at {outside} "
        f"(the rest are within two standard errors of {pct}).  The same simulation of the linear model "
        f"stays within {linear_worst:.1%} of the closed forms ({linear_sigma:.1f} standard errors at most), "
        f"so the differences are the policies', not the simulation's.",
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
    head = ("| configuration | policy | zeta_s | response | simulated rms | closed form | difference | passive |\n"
            "|---|---|---|---|---|---|---|---|")
    rows = []
    for r in table:
        scale, unit = (1.0, r["unit"]) if r["unit"] != "m" else (1000.0, "mm")
        rows.append(
            f"| {r['configuration']} | {r['policy']} | {r['zeta_s']:g} | {r['response']} | "
            f"{r['rms'] * scale:.4g} +- {r['rms_uncertainty'] * scale:.2g} {unit} | "
            f"{r['closed_form_rms'] * scale:.4g} {unit} | {r['rel_diff']:+.1%} +- {r['rel_uncertainty']:.1%} | "
            f"{r['passive_rms'] * scale:.4g} {unit} |")
    return "\n".join([head, *rows])


# --- figures ---------------------------------------------------------------------------

_STYLE = {
    "linear": {"marker": "o", "mfc": "none", "color": "k", "label": "linear model, simulated"},
    "on-off": {"marker": "s", "color": "C3", "label": "on-off damper"},
    "continuous": {"marker": "^", "color": "C0", "label": "continuous damper"},
}

_TITLES = {
    "acceleration": ("rms sprung acceleration", "m/s$^2$", 1.0),
    "suspension": ("rms suspension travel", "mm", 1000.0),
    "tire": ("rms tire deflection", "mm", 1000.0),
}


def _figure_table():
    # read at call time, so that a caller can shorten the study (the tests do)
    return study_table(zeta_s=STUDY_ZETA, duration=STUDY_DURATION)


def _comparison_figure(path, response, tolerance=0.05):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter

    table = [r for r in _figure_table() if r["response"] == response]
    title, unit, scale = _TITLES[response]
    road_class, speed = STUDY_ROAD
    s0 = roads.equivalent_s0(road_class, speed)
    fine = np.geomspace(min(STUDY_ZETA), max(STUDY_ZETA), 200)
    fig, axes = plt.subplots(2, 3, figsize=(13.0, 7.0), sharex=True, squeeze=False,
                             gridspec_kw={"height_ratios": [3, 2]})
    for column, (name, alpha) in enumerate(CONFIGURATIONS.items()):
        top, bottom = axes[0, column], axes[1, column]
        coff, con = _study_dampers(fine)
        closed = np.sqrt(mean_square(**STUDY_CAR, coff=coff, con=con, alpha=alpha, S0=s0)[response])
        top.plot(fine, closed * scale, "k-", lw=1.2, label="closed form (linear model)")
        cs = coff / SEMIACTIVE_SPLIT[0]
        passive = np.sqrt(mean_square(**STUDY_CAR, coff=cs, con=cs, alpha=0.5, S0=s0)[response])
        top.plot(fine, passive * scale, color="0.6", ls=":", lw=1.0, label="passive $c_s$ (closed form)")
        bottom.axhspan(-100 * tolerance, 100 * tolerance, color="0.9", label=f"$\\pm${tolerance:.0%}")
        bottom.axhline(0.0, color="k", lw=0.8)
        for k, policy in enumerate(POLICIES):
            rows = sorted((r for r in table if r["configuration"] == name and r["policy"] == policy),
                          key=lambda r: r["zeta_s"])
            z = np.array([r["zeta_s"] for r in rows]) * (1.0 + 0.025 * (k - 1))  # offset markers apart
            style = dict(_STYLE[policy])
            top.errorbar(z, [r["rms"] * scale for r in rows], yerr=[2 * r["rms_uncertainty"] * scale for r in rows],
                         ls="none", ms=5, capsize=2, **style)
            style.pop("label")
            bottom.errorbar(z, [100 * r["rel_diff"] for r in rows], yerr=[200 * r["rel_uncertainty"] for r in rows],
                            ls="-", lw=0.8, ms=5, capsize=2, **style)
        top.set_xscale("log")
        top.set_yscale("log")
        top.set_title(f"{name} ($\\alpha$ = {alpha:g})")
        top.set_ylabel(f"{title} ({unit})")
        top.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        top.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        top.tick_params(axis="y", which="minor", labelsize=7)
        top.grid(True, which="both", alpha=0.3)
        bottom.set_yscale("symlog", linthresh=10.0)
        bottom.set_ylabel("simulated / closed form - 1 (%)")
        bottom.set_xlabel(r"passive damping ratio $\zeta_s$; $(c_{off}, c_{on}) = (0.2, 2.2)\,c_s$")
        bottom.xaxis.set_major_formatter(FormatStrFormatter("%g"))
        bottom.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        bottom.grid(True, which="both", alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="best")
    axes[1, 0].legend(fontsize=7, loc="upper left")
    fig.suptitle(
        f"Real switching dampers against the linear model (the closed forms): {title}\n"
        f"Table 3.1 car on an ISO 8608 class {road_class} road at {speed * 3.6:g} km/h ($S_0$ = {s0:.3g} m$^2$/s); "
        f"error bars: 2 standard errors; the relative differences do not depend on the road", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def figures() -> dict:
    """Figure name -> builder taking the output path (a ``.png``).

    ``switching-acceleration``, ``switching-suspension``, ``switching-tire``: for
    skyhook, hybrid and groundhook, the rms of the three policies over ``zeta_s``
    against the closed form (top) and their relative difference (bottom, with the
    +-5 % band).  The three share one :func:`study_table` run (cached).
    """
    return {f"switching-{response}": functools.partial(_comparison_figure, response=response)
            for response in RESPONSES}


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
