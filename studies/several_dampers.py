"""Real semiactive dampers in a model with several of them: the full car's four corners
(issue 23, item 4).

:mod:`studies.model_dampers` reads *one* ``semiactive`` element off a generated state
space.  The generated full car (``generated.full_car``) has four, one per corner, with
the parameters ``coff1 .. coff4``, ``con1 .. con4`` and one skyhook share ``alpha``.
Here every damper ``i`` is read off the state space the same way
(:func:`studies.model_dampers.element_rows`, the three differences of its passive
representation with every other damper at zero), which gives its tension column
``beta_i = b2_i - b1_i`` (the state derivative per newton of tension) and its terminals'
velocity rows ``r2_i``, ``r1_i``.  A real damper of coefficient ``c_i(t)`` at every
corner is then

    dx/dt = A_0 x - sum_i c_i beta_i (r2_i - r1_i) x + B_v v(t)

with ``A_0`` the car with no damper at all; the linear policy is the model's own ``A``
(the passive representation, hooks to the sky).  Each damper's policy is decided from
its *own* relative velocity and its own sky and ground references (``v2_i = r2_i x``,
the body point above the corner; ``v1_i = r1_i x``, the wheel), by
:func:`studies.damper_policies.damper_forces`.

Integration
-----------
The decision is held over a step ``h`` (as in :mod:`studies.simulator`).  ``on-off``:
the ``2^n`` combinations of the ``n`` dampers' states are the modes, each stepped exactly
(``expm``; ``n`` at most :data:`MAX_ENUMERATED`).  ``continuous``: the coefficient of
each damper is assembled without enumerating: the car with every damper at the middle of
its range ``(coff_i + con_i) / 2`` is stepped exactly, and the rest of each damper's
force, ``(c_i - c_mid,i) (v2_i - v1_i)``, is a held input over the step (first order in
``h``, like the decision hold).  Every run is made at ``h`` and at ``h / 2`` on the same
road and extrapolated to a zero step (``2 m_{h/2} - m_h`` per chain); the residual
``rms_{h/2} / rms_h - 1`` is reported.

The road
--------
The road model is the generated one (``generated.full_car._sources``): under ``tracks
= "identical"`` one white-noise road velocity of two-sided density ``S0`` feeds the front
wheels at once and the rear wheels ``(lf + lr) / speed`` later (the wheelbase delay).
The velocity is averaged over each step and held (variance ``2 pi S0 / h``; the step of
``h / 2`` sees the two halves of the same road), and the delay is rounded to whole steps
of ``h``: the reference mean squares are taken at the speed that makes the rounded delay
exact (``settings["speed"]``).  The model's road *heights* enter its state space only
through the road warp (``h1 - h2 + h3 - h4``), which vanishes on identical tracks
(checked).  ``"independent"`` tracks (one profile per side) have a warp that is the
integral of white noise, a random walk: the suspension and tire deflections then have no
stationary variance (``generated.full_car.INFINITE_TRACKS``) and are refused by name.

What is simulated: the thesis's ``linear``, ``on-off`` and ``continuous`` policies
(skyhook, groundhook, hybrid by ``alpha``) and the literature's ADD, SH-ADD and clipped
LQR with their laws written from the state space (:func:`literature_laws`; stepped like
``continuous``); the thesis's real policies also with a force lag (each damper's delivered
force follows the demand, ``tau dF/dt = F_demand - F``: the car without dampers is stepped
exactly and the delivered force, averaged over the step, is held) or a coefficient lag
(``tau dc/dt = c_cmd - c``, the mean coefficient over the step held as for
``continuous``), as :mod:`studies.damper_policies` and :mod:`studies.damper_coefficient`
model them for one damper.  With a lag the literature's ADD and SH-ADD are their papers'
two-state laws decided from the true acceleration of each upper point (``a = R2 A_0 x + G
F_s`` with the delivered forces ``F_s``; as the thesis car's lagged ADD), the clipped LQR
commands its clipped tension through the lag.  A force lag on ``linear`` is refused by
name.
"""
from __future__ import annotations

import itertools
import math
import re

import numpy as np
import scipy.linalg

from . import checks, comfort, damper_coefficient
from .damper_policies import LQR_WEIGHTS, SH_ADD_CROSSOVER, _check_lag, _check_weights, damper_forces
from .model_dampers import _module, _name, element_rows

__all__ = ["MAX_ENUMERATED", "RESPONSES", "POLICIES", "LITERATURE", "semiactive_dampers", "damper_modes",
           "literature_laws", "free_response",
           "several_road_rms", "full_car_comparison", "RESULTS"]

#: Most dampers whose on-off combinations are enumerated as modes.
MAX_ENUMERATED = 8

#: Default responses of :func:`several_road_rms` (names of ``generated.full_car``).
RESPONSES = ("heave_acceleration", "driver_seat_acceleration", "driver_seat_weighted_acceleration",
             "front_left_suspension", "rear_left_suspension", "front_left_tire", "rear_left_tire")

#: The literature's policies (their laws from the state space, :func:`literature_laws`).
LITERATURE = ("add", "sh-add", "clipped-lqr")

#: Policies simulated here.
POLICIES = ("linear", "on-off", "continuous") + LITERATURE


def _damper_suffixes(module):
    """The suffixes ``k`` of the model's dampers ``coff<k>``/``con<k>``, in order."""
    suffixes = [m.group(1) for p in module.PARAMETERS if (m := re.fullmatch(r"coff(\w*)", p))]
    suffixes = [k for k in suffixes if f"con{k}" in module.PARAMETERS]
    if not suffixes or "alpha" not in module.PARAMETERS:
        raise ValueError(f"model {_name(module)} has no semiactive dampers coff<k>, con<k> with a skyhook share alpha")
    return suffixes


def _values(module, parameters):
    values = {k: v for k, v in module.NOMINAL.items() if k in module.PARAMETERS}
    values.setdefault("alpha", 0.5)
    for key, value in (parameters or {}).items():
        if key not in module.PARAMETERS:
            raise ValueError(f"model {_name(module)} has no parameter {key!r}; its parameters are {module.PARAMETERS}")
        values[key] = float(checks.scalar(key, value))
    missing = [p for p in module.PARAMETERS if p not in values]
    if missing:
        raise ValueError(f"model {_name(module)}: no value for {missing}")
    module.state_space(**values)  # the model's own checks, by name
    return values


def semiactive_dampers(model, parameters=None):
    """Every semiactive damper of a generated model, read off its state space.

    Parameters
    ----------
    model : module or str
        A generated model with dampers ``coff<k>``, ``con<k>`` and ``alpha``
        (``generated.full_car``).
    parameters : dict, optional
        Values (SI) over the model's ``NOMINAL`` (``alpha`` 0.5 if it has none).

    Returns
    -------
    dict
        ``undamped`` (n, n) the car without dampers; ``tension`` (n, k), column ``i`` the
        state derivative per newton of damper ``i``'s tension; ``velocities`` (k, 2, n),
        damper ``i``'s rows ``[r2_i, r1_i]`` (m/s, up to a scale per damper, which no
        policy sees); ``names`` (the suffixes ``k``); ``coff``, ``con`` (k,) N s/m;
        ``alpha``; ``parameters``; ``model``.

    Raises
    ------
    ValueError
        No such model or parameter, a value out of its domain (the model's own check), a
        damper that is not one element of the passive representation, or a model whose
        dampers do not superpose (the rebuilt ``A`` differs from the model's).
    """
    module = _module(model)
    name = _name(module)
    suffixes = _damper_suffixes(module)
    values = _values(module, parameters)
    zero = {**values, **{f"coff{k}": 0.0 for k in suffixes}, **{f"con{k}": 0.0 for k in suffixes}}
    forces, velocities = [], []
    undamped = None
    for k in suffixes:
        def a_of(coff, con, alpha, k=k):
            return np.asarray(module.state_space(**{**zero, f"coff{k}": coff, f"con{k}": con, "alpha": alpha})[0],
                              dtype=float)

        undamped, columns, rows = element_rows(a_of, f"{name} (damper {k})")
        forces.append(columns.T)
        velocities.append(rows)
    forces = np.stack(forces)                                         # (k, 2, n): [b2_i, b1_i]
    out = {"undamped": undamped, "forces": forces, "tension": (forces[:, 0] - forces[:, 1]).T,
           "velocities": np.stack(velocities), "names": tuple(suffixes),
           "coff": np.array([values[f"coff{k}"] for k in suffixes]),
           "con": np.array([values[f"con{k}"] for k in suffixes]), "alpha": values["alpha"], "parameters": values,
           "model": name}
    own = np.asarray(module.state_space(**values)[0], dtype=float)
    if np.max(np.abs(damper_modes(out, "linear")[0] - own)) > 1e-9 * np.max(np.abs(own)):
        raise ValueError(f"model {name}: its dampers read one at a time do not rebuild its state space")
    return out


def _between(dampers, c):
    """``-sum_i c_i beta_i (r2_i - r1_i)`` (n, n): dampers of coefficients ``c`` (k,) between
    the terminals."""
    rel = dampers["velocities"][:, 0] - dampers["velocities"][:, 1]   # (k, n)
    return -(dampers["tension"] * np.asarray(c, dtype=float)) @ rel


def damper_modes(dampers, policy):
    """The modes of a policy on the dampers of :func:`semiactive_dampers`.

    Returns
    -------
    ndarray
        ``linear``: ``(1, n, n)``, the passive representation (``coff_i`` between the
        terminals, ``alpha (con_i - coff_i)`` from terminal 2 to the sky, ``(1 - alpha)
        (con_i - coff_i)`` from terminal 1); ``on-off``: ``(2^k, n, n)``, mode ``m`` with
        damper ``i`` at ``con_i`` where bit ``i`` of ``m`` is set, else at ``coff_i``;
        ``continuous`` and the literature's: ``(1, n, n)``, every damper at the middle of
        its range (the held rest of each force is an input, module docstring).
    """
    if policy not in POLICIES:
        raise ValueError(f"policy must be one of {POLICIES} on a model with several dampers; got {policy!r}")
    coff, con, a0 = dampers["coff"], dampers["con"], dampers["undamped"]
    if policy == "linear":
        alpha, dc = dampers["alpha"], con - coff
        b2, b1 = dampers["forces"][:, 0].T, dampers["forces"][:, 1].T   # (n, k)
        v2, v1 = dampers["velocities"][:, 0], dampers["velocities"][:, 1]
        return (a0 + _between(dampers, coff) - (b2 * (alpha * dc)) @ v2 - (b1 * ((1.0 - alpha) * dc)) @ v1)[None]
    if policy == "continuous" or policy in LITERATURE:
        return (a0 + _between(dampers, 0.5 * (coff + con)))[None]
    k = len(coff)
    if k > MAX_ENUMERATED:
        raise ValueError(f"model {dampers['model']}: {k} dampers give 2^{k} on-off modes; at most "
                         f"{MAX_ENUMERATED} dampers are enumerated")
    bits = (np.arange(2 ** k)[:, None] >> np.arange(k)) & 1
    return np.array([a0 + _between(dampers, np.where(b, con, coff)) for b in bits])


def _road(module, values, speed, tracks, step):
    """The road channels of ``tracks`` (``generated.<model>._sources``): per channel its white
    source, its delay in whole steps and its velocity column ``B_v g`` (n,); the delay
    rounded to the step and the speed that makes it exact."""
    name = _name(module)
    _, b, _, d = module.state_space(**values)
    b = np.asarray(b, dtype=float)
    h_cols = [i for i, label in enumerate(module.INPUTS) if label.startswith("h[")]
    v_cols = [i for i, label in enumerate(module.INPUTS) if label.startswith("v[")]
    if not hasattr(module, "_sources"):
        if len(v_cols) != 1 or h_cols or tracks != "identical":
            raise ValueError(f"model {name} has no road model of several tracks (inputs {module.INPUTS}); "
                             "one road velocity and tracks='identical' are supported")
        return [(0, 0.0, b[:, v_cols[0]], np.ones(1))], [0], 1, speed
    if tracks not in getattr(module, "TRACKS", ()):
        raise ValueError(f"tracks must be one of {getattr(module, 'TRACKS', ())}; got {tracks!r}")
    sources = module._sources(values, speed, tracks)
    channels = []
    for s, (shape, chans) in enumerate(sources):
        if shape is not None:
            raise ValueError(f"tracks {tracks!r} of model {name} have a shaped (coloured) source; only white-noise "
                             "road velocities are simulated here (use 'identical')")
        for delay, gains in chans:
            g = np.zeros(len(v_cols))
            for road, gain in gains:
                g[road] += gain
            heights = b[:, h_cols] @ g if h_cols else np.zeros(b.shape[0])
            # a relative rounding of the model's entries: the warp's columns cancel to it
            scale = np.max(np.abs(b[:, h_cols])) if h_cols else 0.0
            if np.max(np.abs(heights)) > 1e-12 * scale:
                raise ValueError(f"tracks {tracks!r} of model {name}: the road heights enter (a road warp, the "
                                 "integral of white noise: no stationary variance of the deflections, see "
                                 f"generated.{name}.INFINITE_TRACKS); simulate tracks='identical'")
            channels.append((s, float(delay), b[:, v_cols] @ g, g))
    delays = [c[1] for c in channels]
    steps = [int(round(t / step)) for t in delays]
    wheelbase_delay = max(delays)
    rounded = max(steps) * step
    effective = speed * wheelbase_delay / rounded if wheelbase_delay > 0 else speed
    return channels, steps, len(sources), effective


def _outputs(module, dampers, responses, channels, tracks):
    """Per response ``(kind, vector, weighted)``: ``("state", row)`` for a response that is a
    combination of states (a deflection), ``("rate", w)`` for an acceleration, ``w . dx/dt``
    with ``w`` the body velocity row (``w A = C`` at two damper settings, ``w B_v = 0``); a
    weighted response is its base acceleration through ``Wk``.  Responses that follow the
    road heights of the ``channels``, or have a feedthrough from the road, are refused."""
    name = _name(module)
    values = dampers["parameters"]
    a, b, c, d = module.state_space(**values)
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    undamped = {**values, **{f"coff{k}": 0.0 for k in dampers["names"]}, **{f"con{k}": 0.0 for k in dampers["names"]}}
    c0 = module.state_space(**undamped)[2]
    h_cols = [i for i, label in enumerate(module.INPUTS) if label.startswith("h[")]
    v_cols = [i for i, label in enumerate(module.INPUTS) if label.startswith("v[")]
    weighted = getattr(module, "WEIGHTED", {})
    out = []
    for r in responses:
        base = r
        if r in weighted:
            base, kind = weighted[r]
            if kind != "ISO_2631_WK":
                raise ValueError(f"model {name}: response {r!r} is weighted by {kind}; only ISO_2631_WK is simulated")
        if base not in c:
            raise ValueError(f"model {name} has no response {r!r}; its responses are {tuple(c)}"
                             + (f" and {tuple(weighted)}" if weighted else ""))
        feed = np.asarray(d[base], dtype=float).reshape(-1)
        if np.any(feed[v_cols] != 0):
            raise ValueError(f"model {name}: response {base!r} has a feedthrough from the road velocity")
        if h_cols and any(abs(feed[h_cols] @ ch[3]) > 1e-12 * np.max(np.abs(feed[h_cols])) for ch in channels):
            raise ValueError(f"model {name}: response {base!r} follows the road's height under tracks {tracks!r} "
                             "(a random walk under a white-noise velocity: no stationary variance)")
        row = np.asarray(c[base], dtype=float).reshape(-1)
        row0 = np.asarray(c0[base], dtype=float).reshape(-1)
        scale = np.max(np.abs(row))
        if np.max(np.abs(row - row0)) <= 1e-12 * scale:
            out.append(("state", row, r in weighted))
            continue
        w = np.linalg.solve(a.T, row)
        w = np.where(np.abs(w) < 1e-12 * np.max(np.abs(w)), 0.0, w)
        if (np.max(np.abs(w @ dampers["undamped"] - row0)) > 1e-9 * scale
                or np.max(np.abs(w @ b[:, v_cols])) > 1e-9 * np.max(np.abs(w))):
            raise ValueError(f"model {name}: response {base!r} depends on the damping but is not the acceleration "
                             "of a combination of velocity states")
        out.append(("rate", w, r in weighted))
    return out


def _augment(modes, outputs, tension):
    """The modes with one ``Wk`` cascade per weighted response appended (driven by that
    acceleration), per mode the output rows, and the held-force columns and feeds.

    Returns
    -------
    (ndarray, ndarray, ndarray, ndarray)
        ``big`` (modes, N, N); ``rows`` (modes, R, N), the responses ``rows x (+ feeds u)``;
        ``columns`` (N, k), the state derivative per unit of each damper's held force ``u``;
        ``feeds`` (R, k).
    """
    aw, bw, cw, _ = comfort.wk_state_space()
    n, m = modes.shape[-1], aw.shape[0]
    count, k = len(modes), tension.shape[1]
    size = n + sum(o[2] for o in outputs) * m
    big = np.zeros((count, size, size))
    big[:, :n, :n] = modes
    rows = np.zeros((count, len(outputs), size))
    columns = np.zeros((size, k))
    columns[:n] = tension
    feeds = np.zeros((len(outputs), k))
    at = n
    for j, (kind, vector, weighted) in enumerate(outputs):
        raw = np.broadcast_to(vector, (count, n)) if kind == "state" else vector @ modes   # (modes, n)
        feed = np.zeros(k) if kind == "state" else vector @ tension
        if not weighted:
            rows[:, j, :n] = raw
            feeds[j] = feed
            continue
        big[:, at:at + m, :n] = bw[None, :, None] * raw[:, None, :]
        big[:, at:at + m, at:at + m] = aw
        columns[at:at + m] = np.outer(bw, feed)
        rows[:, j, at:at + m] = cw
        at += m
    return big, rows, columns, feeds


def _discrete(modes, step):
    """Per mode the step map ``expm(A h)`` and ``integral_0^h expm(A s) ds``."""
    n = modes.shape[-1]
    phi, gamma = np.empty_like(modes), np.empty_like(modes)
    for i, a in enumerate(modes):
        big = np.zeros((2 * n, 2 * n))
        big[:n, :n], big[:n, n:] = a * step, np.eye(n) * step
        e = scipy.linalg.expm(big)
        phi[i], gamma[i] = e[:n, :n], e[:n, n:]
    return phi, gamma


def literature_laws(dampers, policy, weights=None):
    """The literature's laws on several dampers, written from the state space (issue 23.3).

    With ``A_0`` the car without dampers, ``beta`` (n, k) the tension columns (``dx/dt =
    A_0 x - beta T``) and ``R2`` (k, n) the upper terminals' velocity rows, the upper body
    point of damper ``i`` accelerates by ``a = R2 A_0 x - G T``, ``G = R2 beta`` (k, k): the
    one-damper laws of :func:`studies.model_dampers.literature_law` for ``k = 1``.

    * ``add``, ``sh-add``: the ideal ADD's sliding mode of all dampers together, ``a = 0``:
      ``T = G^+ R2 A_0 x`` (the pseudo-inverse: where the upper points are those of one
      rigid body with fewer degrees of freedom than dampers, as the full car's four corners
      of a body that heaves, pitches and rolls, ``G`` is singular and ``T`` is the least-norm
      tension of least corner accelerations), each clipped into its ``[coff_i, con_i]``
      (where one clips, the others do not re-solve: a decentralised approximation of the
      joint sliding mode);
      SH-ADD's selector reads each corner's acceleration with every damper at ``coff`` and
      its crossover is :data:`~studies.damper_policies.SH_ADD_CROSSOVER` times
      ``sqrt(sigma_s,i)``;
    * ``clipped-lqr``: the tensions minimising ``E[sum_i a_i^2 + q_s (sigma_s,i s_i)^2 +
      q_t (sigma_t,i t_i)^2 + r (G_ii T_i)^2]``, ``s_i`` the damper's travel (the state
      combination whose rate is ``v2_i - v1_i``), ``t_i`` its tire deflection (rate
      ``v1_i``, the road aside), ``sigma_s,i = |r2_i A_0 p_s|`` and ``sigma_t,i = |r1_i A_0
      p_t| |G_ii| / |r1_i beta_i|`` as for one damper (``ks/ms``, ``ku/ms`` on the thesis
      car), by the Riccati equation with cross weight; each ``c_i = clip(T_i / v21_i)``.

    Returns
    -------
    dict
        ``tension`` (k, n): ``T = tension x``, N; ``acceleration`` (k, n), each upper point's
        acceleration with every damper at ``coff``; ``crossover`` (k,), rad/s;
        ``sigma_s``, ``sigma_t`` (k,), 1/s^2.

    Raises
    ------
    ValueError
        Not a literature policy; a damper that does not move its own upper point (a zero
        diagonal of ``G``); an LQ problem without a stabilising solution.
    """
    if policy not in LITERATURE:
        raise ValueError(f"literature_laws is for {LITERATURE}; got {policy!r}")
    a0, beta = dampers["undamped"], dampers["tension"]
    r2, r1 = dampers["velocities"][:, 0], dampers["velocities"][:, 1]
    g = r2 @ beta
    if np.any(np.abs(np.diag(g)) <= 1e-12 * np.max(np.abs(g))):
        raise ValueError(f"model {dampers['model']}: a damper's tension does not move its own upper point "
                         "(a zero diagonal of G = R2 beta)")
    travel = np.linalg.solve(a0.T, (r2 - r1).T).T          # rows s_i: s_i A_0 = r2_i - r1_i
    tire = np.linalg.solve(a0.T, r1.T).T                    # rows t_i: t_i A_0 = r1_i
    k = len(dampers["coff"])
    sigma_s = np.array([abs(r2[i] @ a0 @ travel[i]) / (travel[i] @ travel[i]) for i in range(k)])
    sigma_t = np.array([abs(r1[i] @ a0 @ tire[i]) / (tire[i] @ tire[i]) * abs(g[i, i]) / abs(r1[i] @ beta[:, i])
                        for i in range(k)])
    acc = r2 @ a0
    out = {"acceleration": r2 @ (a0 + _between(dampers, dampers["coff"])), "crossover": SH_ADD_CROSSOVER *
           np.sqrt(sigma_s), "sigma_s": sigma_s, "sigma_t": sigma_t}
    if policy in ("add", "sh-add"):
        # least squares, least norm: a rigid body carried by more dampers than it has degrees
        # of freedom (the full car's four corners, three body motions) has a singular G
        out["tension"] = np.linalg.pinv(g, rcond=1e-10) @ acc
        return out
    q_s, q_t, r = _check_weights(LQR_WEIGHTS if weights is None else weights)
    q = acc.T @ acc + q_s * (travel.T * sigma_s ** 2) @ travel + q_t * (tire.T * sigma_t ** 2) @ tire
    n = -acc.T @ g
    rr = g.T @ g + r * np.diag(np.diag(g) ** 2)
    try:
        p = scipy.linalg.solve_continuous_are(a0, -beta, q, rr, s=n)
    except (np.linalg.LinAlgError, ValueError) as error:
        raise ValueError(f"model {dampers['model']}: the LQ problem of clipped-lqr has no stabilising solution "
                         f"({error})") from None
    out["tension"] = -np.linalg.solve(rr, -beta.T @ p + n.T)
    return out


def _stepper(policy, modes, step, dampers, vel, columns, road_cols, rows=None, feeds=None, weights=None, lag=0.0,
             coefficient_lag=0.0):
    """``advance(x, v) -> (x_next, on, y)``: one step of ``step`` s of the states ``x``
    (chains, N) with the road velocities ``v`` (chains, channels) held, the policy decided
    at the step's start (module docstring); ``on`` (chains, k) the on-off dampers' states
    (else None), ``y`` (chains, R) the responses at the step's start (``rows``, ``feeds`` of
    :func:`_augment`; None without them).  With a force ``lag`` or a ``coefficient_lag``
    (s) the stepper keeps each damper's delivered force or coefficient between calls
    (from 0 N, or ``coff``: the damper at rest), ``modes`` is the mid-range car (with a
    force lag the car without dampers: :func:`_reference_modes`) and every policy goes
    through the held force."""
    phi, gamma = _discrete(modes, step)
    g_road = gamma @ road_cols                                       # (modes, N, channels)
    g_force = gamma[0] @ columns                                     # (N, k)
    coff, con, alpha = dampers["coff"], dampers["con"], dampers["alpha"]
    # the exactly stepped car's dampers: mid-range, or none with a force lag (the force is a state)
    mid = 0.5 * (coff + con) if not lag > 0 else np.zeros_like(coff)
    bits = 1 << np.arange(len(coff))
    size = modes.shape[-1]
    tau = float(lag) if lag > 0 else float(coefficient_lag)
    lagged = tau > 0
    if lagged:
        decay, mean = math.exp(-step / tau), tau / step * (1.0 - math.exp(-step / tau))
    memory = {}
    if policy in LITERATURE:
        law = literature_laws(dampers, policy, weights)
        n = law["tension"].shape[1]
        tension_rows, acceleration_rows = np.zeros((len(coff), size)), np.zeros((len(coff), size))
        tension_rows[:, :n], acceleration_rows[:, :n] = law["tension"], law["acceleration"]
        crossover = law["crossover"]
        # with a lag the two-state laws read the true acceleration of each upper point:
        # a = R2 A_0 x + G F_s, F_s the delivered forces (N), G = R2 beta
        body_rows = np.zeros((len(coff), size))
        body_rows[:, :n] = dampers["velocities"][:, 0] @ dampers["undamped"]
        coupling = dampers["velocities"][:, 0] @ dampers["tension"]

    def advance(x, v):
        v2, v1 = x @ vel[:, 0].T, x @ vel[:, 1].T                   # (chains, k)
        v21 = v2 - v1
        if policy == "linear":
            y = None if rows is None else x @ rows[0].T
            return x @ phi[0].T + v @ g_road[0].T, None, y
        state = None
        if policy == "on-off":
            state = (alpha * v2 - (1.0 - alpha) * v1) * v21 >= 0.0
            if not lagged:
                index = state @ bits
                y = None if rows is None else np.einsum("crj,cj->cr", rows[index], x)
                return (np.einsum("cij,cj->ci", phi[index], x) + np.einsum("cij,cj->ci", g_road[index], v), state, y)
            fs = -np.where(state, con, coff) * v21
        elif policy == "continuous":
            fs, _ = damper_forces("continuous", v2, v1, coff, con, alpha)
        elif policy == "clipped-lqr":
            fs, _ = damper_forces("clipped-lqr", v2, v1, coff, con, alpha, tension=x @ tension_rows.T)
        elif not lagged:     # the ideal ADD's sliding mode
            fs, _ = damper_forces(policy, v2, v1, coff, con, alpha, acceleration=x @ acceleration_rows.T,
                                  crossover=crossover, spring=-(x @ tension_rows.T))
        else:                # the two-state laws, decided from the true acceleration
            if lag > 0:
                delivered = memory.get("force", np.zeros_like(v21))
            else:
                delivered = -memory.get("coefficient", np.broadcast_to(coff, v21.shape)) * v21
            acc = x @ body_rows.T + delivered @ coupling.T
            fs, _ = damper_forces(policy, v2, v1, coff, con, alpha, acceleration=acc, crossover=crossover)
        if lag > 0:          # the delivered force follows the demanded one, tau dF/dt = F_demand - F
            held = memory.setdefault("force", np.zeros_like(fs))
            fs, memory["force"] = fs + (held - fs) * mean, fs + (held - fs) * decay
        elif lagged:         # the coefficient follows the command, tau dc/dt = c_cmd - c
            command = np.where(v21 != 0.0, -fs / np.where(v21 != 0.0, v21, 1.0), con)
            held = memory.setdefault("coefficient", np.broadcast_to(coff, fs.shape).copy())
            fs, memory["coefficient"] = -(command + (held - command) * mean) * v21, command + (held - command) * decay
        u = fs + mid * v21     # the held rest of each damper's force over the middle one, N
        y = None if rows is None else x @ rows[0].T + u @ feeds.T
        return x @ phi[0].T + v @ g_road[0].T + u @ g_force.T, state, y

    return advance


def free_response(model, policy, x0, duration, step=1e-3, parameters=None, lag=0.0, coefficient_lag=0.0):
    """The state after ``duration`` s of a free response (no road) from ``x0`` (n,), by the
    integrator of :func:`several_road_rms` at ``step`` s (the dampers start at rest: zero
    lagged force, coefficient ``coff``); for tests against an ODE solver."""
    dampers = semiactive_dampers(model, parameters)
    lag, coefficient_lag = _check_lags(policy, lag, coefficient_lag)
    modes = _reference_modes(dampers, policy, lag, coefficient_lag)
    n = modes.shape[-1]
    advance = _stepper(policy, modes, float(step), dampers, dampers["velocities"], dampers["tension"],
                       np.zeros((n, 1)), lag=lag, coefficient_lag=coefficient_lag)
    x = np.asarray(x0, dtype=float).reshape(1, n)
    for _ in range(int(round(duration / step))):
        x = advance(x, np.zeros((1, 1)))[0]
    return x[0]


def _reference_modes(dampers, policy, lag, coefficient_lag):
    """The modes stepped exactly: :func:`damper_modes`, or with a lag the mid-range car (a
    coefficient lag) or the car without dampers (a force lag: the delivered force is held)."""
    if policy == "linear" or not (lag or coefficient_lag):
        return damper_modes(dampers, policy)
    return dampers["undamped"][None] if lag else damper_modes(dampers, "continuous")


def _check_lags(policy, lag, coefficient_lag):
    """``(lag, coefficient_lag)`` checked: non-negative, finite, not both; no force lag for
    ``linear``."""
    lag = float(_check_lag(lag))
    coefficient_lag = damper_coefficient.check_coefficient_lag(coefficient_lag)
    if lag and coefficient_lag:
        raise ValueError("give a force lag or a coefficient lag, not both")
    if lag and policy == "linear":
        raise ValueError("a force lag on the linear policy (the passive representation) is not simulated on several "
                         "dampers; a coefficient lag does not change its constant coefficients")
    return lag, coefficient_lag


def several_road_rms(model, policy, parameters=None, responses=RESPONSES, speed=20.0, tracks="identical", S0=1.0,
                     duration=240.0, step=1e-3, chains=16, seed=0, burn_in=None, lag=0.0, coefficient_lag=0.0,
                     weights=None):
    """Mean squares of a model with several real semiactive dampers on a random road.

    Parameters
    ----------
    model : module or str
        A generated model with dampers ``coff<k>``, ``con<k>`` and ``alpha``
        (``generated.full_car``).
    policy : str
        ``"linear"`` (the passive representation), ``"on-off"`` or ``"continuous"``, every
        damper deciding from its own velocities; or the literature's ``"add"``,
        ``"sh-add"``, ``"clipped-lqr"`` (:func:`literature_laws`, from the whole state).
    parameters : dict, optional
        Values (SI) over the model's ``NOMINAL``.
    responses : sequence of str
        The model's responses measured (weighted ones through the ``Wk`` cascade).
    speed : float
        Vehicle speed, m/s (the rear wheels' delay; rounded to the step, module docstring).
    tracks : str
        ``"identical"`` (one profile under every track); others refused where the road
        heights enter.
    S0 : float
        Two-sided density of the road velocity, m^2/s.
    duration : float
        Road after burn-in summed over the chains, s.
    step : float
        Step ``h``, s (the run is repeated at ``h / 2`` on the same road and extrapolated).
    chains : int
        Independent chains (the standard error is their spread; at least 4).
    seed : int
        Seed of the roads.
    burn_in : float, optional
        Per chain, s; default twice the slowest decay time of the reference car (the
        passive representation), of the car with every damper at ``coff`` or of the ``Wk``
        cascade, and of the lag, plus the wheelbase delay.
    lag, coefficient_lag : float
        A force lag or a coefficient lag of every damper, s (module docstring; not both).
    weights : (float, float, float), optional
        ``clipped-lqr``'s ``(q_s, q_t, r)`` (:func:`literature_laws`).

    Returns
    -------
    dict
        Per response the mean square extrapolated to a zero step (``S0`` units: m^2/s^4 or
        m^2); ``uncertainty`` (one standard error), ``step_residual`` (``rms_{h/2} / rms_h -
        1``), ``closed_form`` (the linear model's ``mean_square`` at the effective speed),
        ``on_fraction`` (per damper, at ``h / 2``), ``settings`` (``speed``: the effective
        one, ``delay_steps``, ``duration``, ``step``, ``chains``, ``burn_in``, ``tracks``,
        ``lag``, ``coefficient_lag``),
        ``dampers`` (their suffixes), ``model``.

    Raises
    ------
    ValueError
        Bad model, parameter, response, policy, tracks, lag; ``S0`` negative; ``duration``,
        ``step``, ``chains`` out of range.
    """
    module = _module(model)
    name = _name(module)
    lag, coefficient_lag = _check_lags(policy, lag, coefficient_lag)
    dampers = semiactive_dampers(module, parameters)
    modes = _reference_modes(dampers, policy, lag, coefficient_lag)
    values = dampers["parameters"]
    S0 = float(checks.nonnegative("S0", checks.scalar("S0", S0)))
    speed = float(checks.positive("speed", checks.scalar("speed", speed)))
    duration = float(checks.positive("duration", checks.scalar("duration", duration)))
    step = float(checks.positive("step", checks.scalar("step", step)))
    chains = checks.count("chains", chains, 4, 4096)
    responses = tuple(responses)
    channels, delay_steps, sources, effective = _road(module, values, speed, tracks, step)
    outputs = _outputs(module, dampers, responses, channels, tracks)
    big, out_rows, columns, feeds = _augment(modes, outputs, dampers["tension"])
    n, size = modes.shape[-1], big.shape[-1]
    reference = _augment(damper_modes(dampers, "linear"), outputs, dampers["tension"])[0][0]
    if burn_in is None:
        # the slowest of the reference (with the Wk cascade) and of the car with every damper off
        off = dampers["undamped"] + _between(dampers, dampers["coff"])
        decay = 1.0 / float(-max(np.max(np.linalg.eigvals(reference).real), np.max(np.linalg.eigvals(off).real)))
        burn_in = 2.0 * (decay + lag + coefficient_lag) + max(delay_steps) * step
    burn_in = float(checks.nonnegative("burn_in", checks.scalar("burn_in", burn_in)))
    per_chain = duration / chains
    burn = int(math.ceil(burn_in / step))
    total = burn + int(math.ceil(per_chain / step))
    pad = lambda v: np.concatenate([v, np.zeros(size - n)])  # noqa: E731
    road_cols = np.stack([pad(c[2]) for c in channels], axis=1)        # (N, channels)
    vel = np.array([[pad(r) for r in pair] for pair in dampers["velocities"]])  # (k, 2, N)
    coff = dampers["coff"]
    rng = np.random.Generator(np.random.SFC64(np.random.SeedSequence([23, 4, int(seed)])))
    lead = 2 * max(delay_steps)
    # the road at h / 2, averaged over each step and held; its pairs average to the road at h
    fine_road = rng.standard_normal((2 * total + lead, chains, sources)) * math.sqrt(2.0 * math.pi * S0 / (0.5 * step))
    coarse_road = 0.5 * (fine_road[lead % 2::2][:total + lead // 2] + fine_road[lead % 2 + 1::2][:total + lead // 2])
    sums, on = {}, {}
    channel_source = [c[0] for c in channels]
    for level, h in ((0, step), (1, 0.5 * step)):
        advance = _stepper(policy, big, h, dampers, vel, columns, road_cols, out_rows, feeds, weights, lag,
                           coefficient_lag)
        road, shift = (coarse_road, lead // 2) if level == 0 else (fine_road, lead)
        factor = 1 if level == 0 else 2
        x = np.zeros((chains, size))
        acc = np.zeros((chains, len(responses)))
        on_count = np.zeros(len(coff))
        for j in range(total * factor):
            v = np.stack([road[shift + j - factor * d_, :, s_] for s_, d_ in zip(channel_source, delay_steps)],
                         axis=1)                                     # (chains, channels)
            x, state, y = advance(x, v)
            if j >= burn * factor:
                acc += y * y
                if state is not None:
                    on_count += state.sum(axis=0)
        samples = (total - burn) * factor
        sums[level] = acc / samples
        on[level] = on_count / (samples * chains)
    coarse, fine = sums[0], sums[1]
    extrapolated = 2.0 * fine - coarse
    mean = extrapolated.mean(axis=0)
    se = extrapolated.std(axis=0, ddof=1) / math.sqrt(chains)
    residual = np.sqrt(fine.mean(axis=0) / coarse.mean(axis=0)) - 1.0
    linear_values = dict(values)
    road = {"speed": effective, "tracks": tracks} if hasattr(module, "_sources") else {}
    closed = module.mean_square(**linear_values, S0=S0, responses=list(responses), **road)
    return {
        **{r: float(m) for r, m in zip(responses, mean)},
        "uncertainty": {r: float(e) for r, e in zip(responses, se)},
        "step_residual": {r: float(e) for r, e in zip(responses, residual)},
        "closed_form": {r: float(closed[r]) for r in responses},
        "on_fraction": [float(f) for f in on[1]] if policy == "on-off" else None,
        "settings": {"speed": effective, "delay_steps": max(delay_steps), "duration": duration, "step": step,
                     "chains": chains, "burn_in": burn * step, "tracks": tracks, "lag": lag,
                     "coefficient_lag": coefficient_lag},
        "dampers": dampers["names"],
        "model": name,
    }


#: Where ``python -m studies.several_dampers`` writes :func:`full_car_comparison` (make reproduce).
RESULTS = __import__("pathlib").Path(__file__).resolve().parent.parent / "results" / "full_car_real_dampers.json"

#: Road of every row of :func:`full_car_comparison`, s (summed over 16 chains).
FULL_CAR_DURATION = 960.0

#: Responses of :func:`full_car_comparison`.
FULL_CAR_RESPONSES = ("heave_acceleration", "driver_seat_acceleration", "driver_seat_weighted_acceleration",
                      "front_left_suspension", "front_left_tire", "rear_left_tire")


def full_car_comparison(duration=FULL_CAR_DURATION, speed=20.0, seed=0, progress=print):
    """The full car's four real dampers against its passive car (issue 23, item 4).

    The thesis full car (``generated.full_car.NOMINAL``; dampers ``coff_i = 0.2 cs_i``,
    ``con_i = 2.2 cs_i``) on identical tracks with the wheelbase delay at ``speed`` m/s:
    skyhook, hybrid (``alpha = 0.5``) and groundhook, on-off and continuous at every corner,
    the literature's ADD, SH-ADD and clipped LQR (:func:`literature_laws`), skyhook on-off
    and continuous with a 10 ms force lag and with a 10 ms coefficient lag, and the linear
    model (the passive representation), each rms over that of the passive car with ``cs_i``
    at every corner (its closed form).

    Returns
    -------
    dict
        ``passive``: per response its rms (``S0 = 1``); ``rows``: per row ``policy``,
        ``alpha``, ``lag``, ``coefficient_lag`` (s), per response ``ratio``, ``se``,
        ``step_residual``; ``speed`` (the
        effective one), ``duration``.
    """
    module = _module("full_car")
    values = {k: v for k, v in module.NOMINAL.items() if k in module.PARAMETERS}
    cs = {k: module.NOMINAL[f"cs{k}"] for k in ("1", "2", "3", "4")}
    rows = []
    effective = None
    passive = None
    ideal = {"lag": 0.0, "coefficient_lag": 0.0}
    force, coefficient = {**ideal, "lag": 0.01}, {**ideal, "coefficient_lag": 0.01}
    for policy, alpha, lags in (("on-off", 1.0, ideal), ("on-off", 0.5, ideal), ("on-off", 0.0, ideal),
                                ("continuous", 1.0, ideal), ("continuous", 0.5, ideal), ("continuous", 0.0, ideal),
                                ("add", 1.0, ideal), ("sh-add", 1.0, ideal), ("clipped-lqr", 1.0, ideal),
                                ("on-off", 1.0, force), ("continuous", 1.0, force), ("on-off", 1.0, coefficient),
                                ("continuous", 1.0, coefficient), ("linear", 1.0, ideal), ("linear", 0.5, ideal)):
        r = several_road_rms(module, policy, {**values, "alpha": alpha}, responses=FULL_CAR_RESPONSES, speed=speed,
                             duration=duration, seed=seed, **lags)
        if passive is None:
            effective = r["settings"]["speed"]
            exact = module.mean_square(**{**values, "alpha": 0.5, **{f"coff{k}": c for k, c in cs.items()},
                                          **{f"con{k}": c for k, c in cs.items()}}, speed=effective,
                                       tracks="identical", responses=list(FULL_CAR_RESPONSES))
            passive = {key: math.sqrt(float(exact[key])) for key in FULL_CAR_RESPONSES}
        row = {"policy": policy, "alpha": alpha, **lags}
        for key in FULL_CAR_RESPONSES:
            rms = math.sqrt(max(r[key], 0.0))
            row[key] = {"ratio": rms / passive[key], "se": 0.5 * r["uncertainty"][key] / rms / passive[key],
                        "step_residual": r["step_residual"][key]}
        rows.append(row)
        if progress is not None:
            progress(f"several_dampers: full car, {policy} alpha {alpha:g}, lags {lags}: " + ", ".join(
                f"{key} {row[key]['ratio']:.3f} +- {row[key]['se']:.3f}" for key in FULL_CAR_RESPONSES[:3]))
    return {"passive": passive, "rows": rows, "speed": effective, "duration": duration}


def main(argv=None):
    """``python -m studies.several_dampers``: :func:`full_car_comparison`, written to :data:`RESULTS`."""
    import time

    from .rounding import SIMULATED_DIGITS, UNCERTAINTY_DIGITS, dumps, rounded

    start = time.perf_counter()
    out = full_car_comparison()
    fields = {"ratio": SIMULATED_DIGITS, "se": UNCERTAINTY_DIGITS, "step_residual": UNCERTAINTY_DIGITS,
              "speed": SIMULATED_DIGITS}
    stored = rounded(out, fields=fields)
    RESULTS.write_text(dumps(stored))
    print(f"several_dampers: wrote {RESULTS} ({time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
