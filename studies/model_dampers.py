"""Real semiactive dampers in any generated model with a ``semiactive`` element (issue 23, item 4).

:func:`studies.real_damper.random_road_rms` simulates the thesis quarter car, whose mode
tables :func:`studies.damper_policies.mode_matrices` writes out by hand.  Here the modes
come from the generated state space of any model (``generated.<model>.state_space``),
so the seat model, the inerter car and the tire-damping car are simulated like the
thesis car (:func:`model_road_rms`).

The semiactive element, read off the state space
------------------------------------------------
A generated model evaluates the semiactive damper in its passive representation
(section 2.4): ``coff`` between its two terminals, ``alpha (con - coff)`` from the
first terminal to the sky and ``(1 - alpha)(con - coff)`` from the second.  Its
``A(coff, con, alpha)`` is therefore affine in those three damping values, and three
differences of the state space give the element exactly (no derivation needed):

    A(u, u, .) - A(0, 0, .)   = -u (b2 - b1)(r2 - r1)     one damper u between the terminals
    A(0, u, 1) - A(0, 0, .)   = -u b2 r2                  u from terminal 2 to the sky
    A(0, u, 0) - A(0, 0, .)   = -u b1 r1                  u from terminal 1 to the sky

(``u`` = 1000 N s/m), ``r2``, ``r1`` the rows of the terminals' velocities ``v2``, ``v1``
and ``b2``, ``b1`` the state derivatives per newton on each terminal (through the mass
matrix: an inerter enters here).  The last two are rank one and give ``r2``, ``r1`` up to
a scale each (SVD), the first fixes their ratio (``r2 - r1`` spans its row space); a
common scale is left, which no policy sees (their decisions are homogeneous of degree 0
in the velocities).  Every mode of a policy is then ``A_m = A(0, 0, .) - [b2 b1] D_m
[r2; r1]`` with the damping rows ``D_m`` of :mod:`studies.damper_policies`, and with a
force lag the two delivered forces are states as there.  What is checked before a model
is simulated (``ValueError`` naming the model otherwise): the three differences are rank
one to 1e-9, the factors reproduce them and the model's own ``A`` at the given damping
(the linear policy) to 1e-9, the measured acceleration is the derivative of a velocity
row (``C_y = w A`` at two damper settings, no feedthrough).  For the thesis car the modes
equal :func:`~studies.damper_policies.mode_matrices`'s for every policy to rounding
(``tests/test_model_dampers.py``).

What is simulated
-----------------
The thesis's policies (``linear``, ``on-off``, ``continuous``) on any such model, with the
force lag, the coefficient lag and the force limit of :mod:`studies.damper_coefficient`.
The literature's policies (``add``, ``sh-add``, ``clipped-lqr``) with an ideal damper,
their laws written from the model's state space (:func:`literature_law`: the damper's
upper body's acceleration, the ADD's sliding mode, the LQ gain with the damper's tension
as the actuator), which on the thesis car are the thesis car's laws; with a lag they are
the thesis car's only (refused by name for other models).  Measured: one acceleration
response of the model (``acceleration=``, e.g. ``seat_acceleration``), raw and through
``Wk``, and two displacement responses (``suspension`` and ``tire`` by default).
"""
from __future__ import annotations

import importlib
import math
import types

import numpy as np

from . import checks, comfort, damper_coefficient, simulator
import scipy.linalg

from .damper_policies import (_KINDS, _OFF, LQR_WEIGHTS, POLICIES, SH_ADD_CROSSOVER, _check_lag, _check_policy,
                              _check_weights, _damping_rows, _tension)
from .real_damper import MAX_HALVINGS, STEP_TOLERANCE, _burn_in, _check_simulation, _run_point, random_road_rms

__all__ = ["DAMPER_PARAMETERS", "semiactive_element", "element_rows", "literature_law", "model_modes", "model_point", "model_road_rms",
           "seat_comparison"]

#: The parameters of the semiactive element, as every model with one names them.
DAMPER_PARAMETERS = ("coff", "con", "alpha")

#: Damping of the differences that read the element off the state space, N s/m.
_UNIT = 1000.0

#: Relative tolerance of the checks of the element's structure.
_TOLERANCE = 1e-9


def _module(model):
    if isinstance(model, types.ModuleType):
        return model
    if isinstance(model, str):
        name = model if model.startswith("generated.") else f"generated.{model}"
        try:
            return importlib.import_module(name)
        except ImportError as error:
            raise ValueError(f"no generated model {model!r} (looked for {name})") from error
    raise TypeError(f"model must be a generated module or its name; got {model!r}")


def _name(module):
    return module.__name__.rsplit(".", 1)[-1]


def _parameters(module, parameters):
    """The model's parameters: its ``NOMINAL`` updated by ``parameters`` (names checked)."""
    missing = [p for p in DAMPER_PARAMETERS if p not in module.PARAMETERS]
    if missing:
        several = [p for p in module.PARAMETERS if p.startswith("coff")]
        raise ValueError(f"model {_name(module)} has no single semiactive element with the parameters coff, con, "
                         f"alpha (missing {', '.join(missing)})"
                         + (f"; several semiactive dampers ({', '.join(several)}): use "
                            "studies.several_dampers.several_road_rms" if several else ""))
    values = dict(module.NOMINAL)
    for key, value in (parameters or {}).items():
        if key not in module.PARAMETERS:
            raise ValueError(f"model {_name(module)} has no parameter {key!r}; its parameters are {module.PARAMETERS}")
        values[key] = checks.scalar(key, value)
    module.state_space(**values)  # the model's own checks, by name
    return values


def _rank_one(matrix, what, model):
    """``(column, row)`` with ``matrix = column row``, ``row`` scaled to a largest entry +1."""
    u, s, vt = np.linalg.svd(matrix)
    if s[0] == 0 or s[1] > _TOLERANCE * s[0]:
        raise ValueError(f"model {model}: the damping of {what} is not one damper on one terminal velocity "
                         f"(singular values {s[0]:.3g}, {s[1]:.3g}); one semiactive element is supported")
    row = vt[0] / vt[0][np.argmax(np.abs(vt[0]))]
    row = np.where(np.abs(row) < 1e-13, 0.0, row)
    column = matrix @ row / (row @ row)
    return column, row


def semiactive_element(model, parameters=None):
    """The semiactive element of a generated model, read off its state space (module docstring).

    Parameters
    ----------
    model : module or str
        A generated model (``generated.quarter_car_seat`` or ``"quarter_car_seat"``)
        with the parameters ``coff``, ``con``, ``alpha``.
    parameters : dict, optional
        Parameter values (SI), over the model's ``NOMINAL``.

    Returns
    -------
    dict
        ``undamped`` ``A(0, 0, .)`` (n, n); ``forces`` ``[b2, b1]`` (n, 2), the state
        derivative per newton on each terminal (N^-1 times the state's units per s);
        ``velocities`` ``[r2, r1]`` (2, n), the terminals' velocity rows (m/s, up to one
        common scale); ``road`` (n,), the road velocity's column; ``parameters``, the
        values used; ``model``, its name.

    Raises
    ------
    ValueError
        No such model or parameter, a parameter out of its domain (the model's own
        check), or damping that is not one element of the passive representation.
    """
    module = _module(model)
    name = _name(module)
    values = _parameters(module, parameters)

    def a_of(coff, con, alpha):
        return np.asarray(module.state_space(**{**values, "coff": coff, "con": con, "alpha": alpha})[0], dtype=float)

    undamped, forces, velocities = element_rows(a_of, name)
    roads = [i for i, label in enumerate(module.INPUTS) if label.startswith("v[")]
    if len(roads) != 1:
        raise ValueError(f"model {name} has {len(roads)} road-velocity inputs {module.INPUTS}; one road is supported")
    road = np.asarray(module.state_space(**values)[1], dtype=float)[:, roads[0]]
    return {"undamped": undamped, "forces": forces, "velocities": velocities, "road": road, "parameters": values,
            "model": name}


def element_rows(a_of, name):
    """``(undamped, forces, velocities)`` of one semiactive element (:func:`semiactive_element`)
    from ``a_of(coff, con, alpha)``, the model's ``A`` with that element's damping values
    (every other damper held fixed), by the three differences of the module docstring.

    Raises
    ------
    ValueError
        Naming the model ``name``, where the differences are not one element of the passive
        representation.
    """
    undamped = a_of(0.0, 0.0, 0.5)
    between = (a_of(_UNIT, _UNIT, 0.5) - undamped) / _UNIT
    sky_2 = (a_of(0.0, _UNIT, 1.0) - undamped) / _UNIT
    sky_1 = (a_of(0.0, _UNIT, 0.0) - undamped) / _UNIT
    b2, r2 = _rank_one(-sky_2, "its sky damper on the first terminal", name)
    b1, r1 = _rank_one(-sky_1, "its sky damper on the second terminal", name)
    vt = np.linalg.svd(between)[2]
    (p, q), *_ = np.linalg.lstsq(np.stack([r2, -r1], axis=1), vt[0], rcond=None)
    if p == 0:
        raise ValueError(f"model {name}: the damper between the terminals does not act on the first terminal")
    ratio = q / p
    r1, b1 = ratio * r1, b1 / ratio
    forces = np.stack([b2, b1], axis=1)
    velocities = np.stack([r2, r1])
    scale = np.max(np.abs(between))
    rebuilt = -np.outer(b2 - b1, r2 - r1)
    if np.max(np.abs(rebuilt - between)) > _TOLERANCE * scale:
        raise ValueError(f"model {name}: its damping is not coff between the terminals of the sky dampers "
                         "(the passive representation of one semiactive element)")
    return undamped, forces, velocities


def model_modes(model, policy, parameters=None, lag=0.0, weights=None):
    """The mode tables of a policy on a generated model, built from its state space.

    The counterpart of :func:`studies.damper_policies.mode_matrices` for any model
    (module docstring): slot ``m`` is ``A(0, 0, .) - [b2 b1] D_m [r2; r1]``, with a force
    lag the delivered forces ``F_s``, ``F_u`` on the two terminals as two more states.

    Parameters
    ----------
    model, parameters
        As :func:`semiactive_element`.
    policy : str
        One of :data:`studies.damper_policies.POLICIES`; the literature's
        (:data:`~studies.damper_policies.LITERATURE_POLICIES`) on a model with the thesis
        car's parameters only (their laws are the thesis car's), with its ``weights``.
    lag : float, optional
        Force time constant, s.

    Returns
    -------
    ndarray
        ``(5, n, n)`` or ``(5, n + 2, n + 2)`` with a lag.
    """
    _check_policy(policy)
    lag = _check_lag(lag)
    element = semiactive_element(model, parameters)
    return _modes(element, policy, lag, weights)


def _is_thesis_car(element):
    return tuple(element["parameters"]) == ("ms", "mu", "ks", "ku", "coff", "con", "alpha")


def literature_law(model, policy, parameters=None, weights=None, displacements=("suspension", "tire")):
    """The literature's laws written from a model's state space (ideal damper), issue 23.3.

    The thesis car's laws (:mod:`studies.damper_policies`) read the body's acceleration,
    its spring and its LQ cost; here each is written from the element
    (:func:`semiactive_element`) so that it applies to any model with one damper, and on
    the thesis car it *is* the thesis car's law (``tests/test_model_dampers.py``).  With
    ``A_0`` the model without the damper, ``beta = b2 - b1`` its tension column (``dx/dt =
    A_0 x - beta T``) and ``r2``, ``r1`` the terminals' velocity rows, the damper's upper
    body accelerates by ``a = r2 A_0 x - g T``, ``g = r2 beta`` (``1/ms`` on the thesis car):

    * ``add``, ``sh-add``: the ideal ADD's sliding mode ``a = 0``, ``T = (r2 A_0 / g) x``
      (``-ks x1`` on the thesis car), clipped into ``[coff, con]``; SH-ADD's crossover
      defaults to :data:`~studies.damper_policies.SH_ADD_CROSSOVER` times
      ``sqrt(sigma_s)``;
    * ``clipped-lqr``: the tension minimising ``E[a^2 + q_s (sigma_s s)^2 + q_t (sigma_t
      t)^2 + r (g T)^2]`` for the model's two ``displacements`` ``s``, ``t`` (the Riccati
      equation with cross weight, as :func:`~studies.damper_policies.clipped_lqr_gain`),
      with ``sigma_s = |r2 A_0 p_s|`` (the spring force per metre of ``s`` over the body's
      mass, ``ks/ms``) and ``sigma_t = |r1 A_0 p_t| g / |r1 beta|`` (the tire force per
      metre of ``t`` over the body's mass, ``ku/ms``), ``p`` the least-norm state of unit
      response.

    Parameters
    ----------
    model, parameters
        As :func:`semiactive_element`.
    policy : str
        ``"add"``, ``"sh-add"`` or ``"clipped-lqr"``.
    weights : (float, float, float), optional
        ``(q_s, q_t, r)`` of ``clipped-lqr``, default
        :data:`~studies.damper_policies.LQR_WEIGHTS`.
    displacements : (str, str)
        The model's responses ``s`` and ``t`` of the LQ cost.

    Returns
    -------
    dict
        ``tension`` (n,), the row ``T = tension . x`` (N per state unit; the terminals'
        common scale included, which the clipped coefficient ``T / v21`` does not see);
        ``acceleration`` (n,), the upper body's acceleration with the damper at ``coff``
        (what SH-ADD's selector reads); ``crossover`` (rad/s); ``sigma_s``, ``sigma_t`` (1/s^2).

    Raises
    ------
    ValueError
        A policy that is not the literature's, a response the model lacks, a damper that
        does not act on its upper body (``g = 0``), or an LQ problem with no stabilising
        solution (named with the model).
    """
    if policy not in ("add", "sh-add", "clipped-lqr"):
        raise ValueError(f"literature_law is for 'add', 'sh-add' and 'clipped-lqr'; got {policy!r}")
    element = semiactive_element(model, parameters)
    return _literature_law(_module(model), element, policy, weights, displacements)


def _literature_law(module, element, policy, weights=None, displacements=("suspension", "tire")):
    name = element["model"]
    values = element["parameters"]
    a0 = element["undamped"]
    b2, b1 = element["forces"].T
    r2, r1 = element["velocities"]
    beta = b2 - b1
    g = float(r2 @ beta)
    if g == 0:
        raise ValueError(f"model {name}: the damper's tension does not accelerate its upper body; the literature's "
                         "laws read that acceleration")
    _, _, c, _ = module.state_space(**values)
    for key in displacements:
        if key not in c:
            raise ValueError(f"model {name} has no response {key!r}; its responses are {tuple(c)}")
    rows = [np.asarray(c[key], dtype=float).reshape(-1) for key in displacements]
    least = [row / (row @ row) for row in rows]
    sigma_s = abs(float(r2 @ a0 @ least[0]))
    sigma_t = abs(float(r1 @ a0 @ least[1])) * abs(g) / abs(float(r1 @ beta))
    coff = float(values["coff"])
    off = a0 - coff * np.outer(beta, r2 - r1)
    out = {"acceleration": r2 @ off, "crossover": SH_ADD_CROSSOVER * math.sqrt(sigma_s), "sigma_s": sigma_s,
           "sigma_t": sigma_t}
    if policy in ("add", "sh-add"):
        out["tension"] = (r2 @ a0) / g
        return out
    q_s, q_t, r = _check_weights(LQR_WEIGHTS if weights is None else weights)
    acc = r2 @ a0
    q = np.outer(acc, acc) + q_s * sigma_s ** 2 * np.outer(rows[0], rows[0]) + q_t * sigma_t ** 2 * np.outer(rows[1],
                                                                                                            rows[1])
    b = -beta[:, None]
    n = -g * acc[:, None]
    rr = np.array([[g * g * (1.0 + r)]])
    try:
        p = scipy.linalg.solve_continuous_are(a0, b, q, rr, s=n)
    except (np.linalg.LinAlgError, ValueError) as error:
        raise ValueError(f"model {name}: the LQ problem of clipped-lqr has no stabilising solution ({error})") from None
    out["tension"] = -np.linalg.solve(rr, b.T @ p + n.T)[0]
    return out


def _literature_modes(element, tension):
    """The five slots of a literature policy (as :func:`studies.damper_policies._damping_rows`):
    off, the tension row itself, off, off, on; an ideal damper."""
    values = element["parameters"]
    a0, beta = element["undamped"], element["forces"][:, 0] - element["forces"][:, 1]
    rel = element["velocities"][0] - element["velocities"][1]
    off = a0 - float(values["coff"]) * np.outer(beta, rel)
    return np.array([off, a0 - np.outer(beta, tension), off, off, a0 - float(values["con"]) * np.outer(beta, rel)])


def _modes(element, policy, lag, weights=None):
    """:func:`model_modes` of an element already read (:func:`semiactive_element`)."""
    values = element["parameters"]
    coff, con, alpha = (values[k] for k in DAMPER_PARAMETERS)
    tension = None
    full_rows = None
    if policy not in POLICIES and not _is_thesis_car(element):
        if lag != 0:
            raise ValueError(f"policy {policy!r} with a force lag is a law of the thesis quarter car's lagged state; "
                             f"on model {element['model']} the literature's laws are written for an ideal damper")
        return _literature_modes(element, _literature_law(_module(element["model"]), element, policy,
                                                          weights)["tension"])
    if policy not in POLICIES:
        tension = _tension(policy, values["ms"], values["mu"], values["ks"], values["ku"], lag, weights)
        module = _module(element["model"])
        _, _, c, _ = module.state_space(**values)
        # the thesis state's x1 and x3 (travel, tire deflection) in the model's state
        full_rows = np.stack([np.asarray(c[key], dtype=float).reshape(-1) for key in ("suspension", "tire")])
    d = _damping_rows(policy, coff, con, alpha, tension)  # (5, 2, 4) on the thesis state [x1, v2, x3, v1]
    rows = d[..., [1, 3]] @ element["velocities"]         # (5, 2, n): [F_s, F_u] = -rows x
    if full_rows is not None:
        rows = rows + d[..., [0, 2]] @ full_rows
    a0, forces = element["undamped"], element["forces"]
    n = a0.shape[0]
    if lag == 0:
        return a0[None] - forces[None] @ rows
    out = np.zeros((5, n + 2, n + 2))
    out[:, :n, :n] = a0
    out[:, :n, n:] = forces
    out[:, n:, :n] = -rows / lag
    out[:, n, n] = out[:, n + 1, n + 1] = -1.0 / lag
    return out


def _weighted_name(module, acceleration):
    for name, (base, weighting) in getattr(module, "WEIGHTED", {}).items():
        if base == acceleration and weighting == "ISO_2631_WK":
            return name
    return f"weighted_{acceleration}"


def _layout(module, element, acceleration, displacements, lag):
    """The :class:`studies.batch_simulator.Layout` of the model's measured rows."""
    name = element["model"]
    values = element["parameters"]
    a, b, c, d = (np.asarray(m, dtype=float) if not isinstance(m, dict) else m for m in module.state_space(**values))
    for key in (acceleration, *displacements):
        if key not in c:
            raise ValueError(f"model {name} has no response {key!r}; its responses are {tuple(c)}")
        if np.any(np.asarray(d[key]) != 0):
            raise ValueError(f"model {name}: response {key!r} has a feedthrough from the road; it cannot be sampled")
    row = np.asarray(c[acceleration], dtype=float).reshape(-1)
    w = np.linalg.solve(a.T, row)
    w = np.where(np.abs(w) < 1e-12 * np.max(np.abs(w)), 0.0, w)
    undamped_row = np.asarray(module.state_space(**{**values, "coff": 0.0, "con": 0.0})[2][acceleration],
                              dtype=float).reshape(-1)
    scale = np.max(np.abs(row))
    if (np.max(np.abs(w @ a - row)) > _TOLERANCE * scale
            or np.max(np.abs(w @ element["undamped"] - undamped_row)) > _TOLERANCE * scale
            or abs(w @ element["road"]) > _TOLERANCE * np.max(np.abs(w))):
        raise ValueError(f"model {name}: response {acceleration!r} is not the acceleration of a body whose velocity "
                         "is a combination of states")
    n = a.shape[0]
    size = n + (2 if lag > 0 else 0)

    def padded(v):
        out = np.zeros(np.shape(v)[:-1] + (size,))
        out[..., :n] = v
        return out

    force = np.zeros(size)
    if lag > 0:
        force[n + 1] = 1.0
    return simulator.Layout(
        name=name, road=padded(element["road"]), acceleration=padded(w),
        displacements=padded(np.stack([np.asarray(c[k], dtype=float).reshape(-1) for k in displacements])),
        velocities=padded(element["velocities"]), force=force)


def _closed_forms(module, values, acceleration, weighted, displacements, S0):
    """The linear model's mean squares: the generated closed forms where the model has
    them, the Lyapunov solution of its state space with the Wk cascade otherwise."""
    available = set(module.RESPONSES)
    wanted = [k for k in (acceleration, weighted, *displacements) if k in available]
    closed = module.mean_square(**values, S0=S0, responses=wanted) if wanted else {}
    out = {k: float(closed[k]) for k in wanted}
    if weighted not in out:
        a, b, c, _ = module.state_space(**values)
        v = [i for i, label in enumerate(module.INPUTS) if label.startswith("v[")]
        out[weighted] = float(comfort.weighted_mean_square(np.asarray(a), np.asarray(b)[:, v[0]],
                                                           np.asarray(c[acceleration]).reshape(-1), S0))
    return out


def model_point(model, policy, parameters=None, acceleration="acceleration", displacements=("suspension", "tire"),
                S0=1.0, lag=0.0, seed=0, burn_in=None, coefficient_lag=0.0, force_limit=None, crossover=None,
                weights=None):
    """The :class:`studies.simulator.Point` of a policy on a generated model: its modes
    built from the state space (:func:`model_modes`; a graded damper's at the grid
    coefficients), the linear reference, its :class:`~studies.simulator.Layout`, the burn-in
    rule of :func:`studies.real_damper.make_point` (arguments as :func:`model_road_rms`).
    The literature's policies (ideal damper only) decide by :func:`literature_law`, written
    from the model's state space, also on the thesis car.

    Raises
    ------
    ValueError
        As :func:`model_road_rms`; also for the literature's policies with a force lag, a
        coefficient lag or a force limit (their laws here are an ideal damper's).
    """
    module = _module(model)
    name = _name(module)
    _check_policy(policy)
    lag = _check_lag(lag)
    literature = policy not in POLICIES
    if literature and (lag != 0 or float(coefficient_lag) != 0 or force_limit is not None):
        raise ValueError(f"policy {policy!r} on a generated model is written for an ideal damper (no lag, "
                         "coefficient lag or force limit); the lagged laws are the thesis quarter car's "
                         "(studies.real_damper.random_road_rms)")
    displacements = tuple(displacements)
    if len(displacements) != 2:
        raise ValueError(f"displacements must name two responses; got {displacements!r}")
    values = _parameters(module, parameters)
    S0 = float(checks.nonnegative("S0", checks.scalar("S0", S0)))
    coefficient_lag = damper_coefficient.check_coefficient_lag(coefficient_lag)
    limit = damper_coefficient.check_force_limit(force_limit)
    if policy == "linear" and math.isfinite(limit):
        raise ValueError("force_limit applies to a real damper; the linear policy is the passive representation, "
                         "which has none")
    element = semiactive_element(module, values)
    coff, con, alpha = (float(values[k]) for k in DAMPER_PARAMETERS)
    a_model = np.asarray(module.state_space(**values)[0], dtype=float)
    if np.max(np.abs(_modes(element, "linear", 0.0)[0] - a_model)) > _TOLERANCE * np.max(np.abs(a_model)):
        raise ValueError(f"model {name}: the element read off its state space does not rebuild it")
    law = limits = None
    if literature:
        rule = _literature_law(module, element, policy, weights, displacements)
        modes = _literature_modes(element, rule["tension"])
        law = np.stack([rule["acceleration"], rule["tension"]])
        crossover = rule["crossover"] if crossover is None else float(
            checks.nonnegative("crossover", checks.scalar("crossover", crossover)))
        limits = (coff, con, float(crossover), 1.0)
    else:
        modes = _modes(element, policy, lag)
    reference = _modes(element, "linear", lag)[0]
    layout = _layout(module, element, acceleration, displacements, lag)
    graded = policy != "linear" and (coefficient_lag > 0 or math.isfinite(limit))
    burn_in = _burn_in(burn_in, policy == "linear" or (con == coff and not graded), modes[_OFF], reference,
                       coefficient_lag)
    grade = None
    if graded:
        grid = damper_coefficient.coefficient_grid(coff, con, limit)
        modes = np.array([_modes({**element, "parameters": {**values, "coff": c, "con": c}}, "on-off", lag)[_OFF]
                          for c in grid])
        grade = damper_coefficient.Grade(coefficients=grid, lag=coefficient_lag, force_limit=limit, coff=coff,
                                         con=con, alpha=alpha, crossover=0.0, law=np.zeros((3, modes.shape[-1])),
                                         sliding=False)
    return simulator.Point(modes=modes, kind=_KINDS[policy], alpha=alpha, reference=reference, S0=S0,
                           burn_in=burn_in, seed=seed, control=policy != "linear", layout=layout, grade=grade,
                           law=law, limits=limits)


def model_road_rms(model, policy, parameters=None, acceleration="acceleration", displacements=("suspension", "tire"),
                   S0=1.0, duration=600.0, seed=0, step=1e-3, chains=16, burn_in=None, lag=0.0,
                   step_tolerance=STEP_TOLERANCE, max_halvings=MAX_HALVINGS, coefficient_lag=0.0, force_limit=None,
                   crossover=None, weights=None):
    """Mean squares of a generated model with a real semiactive damper on a random road.

    :func:`studies.real_damper.random_road_rms` for any model with a ``semiactive``
    element (module docstring): the same simulator, statistics, step convergence and
    damper models (``lag``, ``coefficient_lag``, ``force_limit``).  For
    ``generated.quarter_car`` with the default responses it *is* ``random_road_rms``
    (the thesis car's numbers, its hand-written mode tables).

    Parameters
    ----------
    model : module or str
        A generated model, e.g. ``generated.quarter_car_seat`` or ``"quarter_car_seat"``.
    policy : str
        ``"linear"``, ``"on-off"``, ``"continuous"``, or the literature's ``"add"``,
        ``"sh-add"``, ``"clipped-lqr"`` (on models other than the thesis car with an ideal
        damper, their laws by :func:`literature_law`).
    parameters : dict, optional
        The model's parameters (SI), over its ``NOMINAL``; ``alpha`` is the thesis
        policies' skyhook share.
    acceleration : str, optional
        The acceleration response measured, raw and ISO 2631-1 ``Wk``-weighted (m/s^2):
        ``"acceleration"`` (the sprung mass) or, on the seat model, ``"seat_acceleration"``.
    displacements : (str, str), optional
        Two displacement responses measured (m).
    S0, duration, seed, step, chains, burn_in, lag, step_tolerance, max_halvings, coefficient_lag, force_limit
        As :func:`studies.real_damper.random_road_rms`.
    crossover, weights : optional
        SH-ADD's crossover (rad/s) and clipped LQR's ``(q_s, q_t, r)``, as there (defaults:
        :func:`literature_law`'s).

    Returns
    -------
    dict
        The mean squares keyed by the model's response names: ``acceleration``, its
        weighted counterpart (the model's name for it, e.g.
        ``seat_weighted_acceleration``; ``weighted_<acceleration>`` where the model has
        none), the two ``displacements``; ``uncertainty``, ``closed_form`` (the linear
        model's: the generated ``mean_square``, or the Lyapunov solution with the ``Wk``
        cascade where the model has no weighted closed form), ``step_residual``,
        ``step_residual_uncertainty``, ``converged``, ``on_fraction``,
        ``switching_rate``, ``active_fraction``, ``settings`` as there, and ``model``.

    Raises
    ------
    ValueError
        No such model, parameter or response; a model without one semiactive element;
        a literature policy with a lag or a force limit on a model other than the thesis
        car; and everything ``random_road_rms`` refuses.

    Examples
    --------
    The seat model's linear policy (the passive representation) reproduces its closed form:

    >>> import generated.quarter_car_seat as seat
    >>> r = model_road_rms(seat, "linear", acceleration="seat_acceleration", duration=30.0)
    >>> exact = float(seat.mean_square(**seat.NOMINAL)["seat_acceleration"])
    >>> abs(r["seat_acceleration"] - exact) < 4 * r["uncertainty"]["seat_acceleration"]
    True
    """
    module = _module(model)
    name = _name(module)
    _check_policy(policy)
    lag = _check_lag(lag)
    displacements = tuple(displacements)
    if len(displacements) != 2:
        raise ValueError(f"displacements must name two responses; got {displacements!r}")
    values = _parameters(module, parameters)
    weighted = _weighted_name(module, acceleration)
    keys = (acceleration, weighted, *displacements)
    if name == "quarter_car" and keys == ("acceleration", "weighted_acceleration", "suspension", "tire"):
        car = {k: values[k] for k in module.PARAMETERS}
        out = random_road_rms(policy, **car, S0=S0, duration=duration, seed=seed, step=step, chains=chains,
                              burn_in=burn_in, lag=lag, step_tolerance=step_tolerance, max_halvings=max_halvings,
                              coefficient_lag=coefficient_lag, force_limit=force_limit, crossover=crossover,
                              weights=weights)
        out["model"] = name
        return out
    duration, step, chains = _check_simulation(duration, step, chains)
    point = model_point(module, policy, values, acceleration, displacements, S0, lag, seed, burn_in, coefficient_lag,
                        force_limit, crossover, weights)
    _check_simulation(duration, step, chains, point.burn_in)
    closed = _closed_forms(module, values, acceleration, weighted, displacements, point.S0)
    exact = policy == "linear" or (values["coff"] == values["con"] and point.grade is None)
    est, residual, residual_se, converged, step, step_tolerance = _run_point(
        point, duration, step, chains, step_tolerance, max_halvings, exact)
    rename = dict(zip(simulator.RESPONSES, keys))

    def named(values):
        return None if values is None else {rename[k]: v for k, v in values.items()}

    return {
        **named(est["mean"]),
        "step_residual": named(residual),
        "step_residual_uncertainty": named(residual_se),
        "converged": converged,
        "uncertainty": named(est["se"]),
        "closed_form": closed,
        "on_fraction": est["on_fraction"] if policy != "linear" else None,
        "switching_rate": est["switching_rate"]["coarse"],
        "active_fraction": est["active_fraction"],
        "settings": {"duration": est["duration"], "step": step, "chains": chains, "burn_in": est["burn_in"],
                     "lag": float(lag), "step_tolerance": step_tolerance, "coefficient_lag": coefficient_lag,
                     "force_limit": force_limit},
        "model": name,
    }


def seat_comparison(duration=600.0, seed=0, progress=print):
    """The seat model's real dampers against its best passive damper (issue 23): rms seat
    acceleration, raw and ``Wk``-weighted, of on-off and continuous skyhook at configuration
    B (``coff = 196``, ``con = 2156`` N s/m, ``alpha = 1``) and of the literature's ADD,
    SH-ADD and clipped LQR (ideal dampers, :func:`literature_law`), over the rms of the
    passive damper best for each index (its closed form,
    ``generated.quarter_car_seat.optimal_passive_damping``).

    Returns
    -------
    dict
        Per policy (``on-off``, ``continuous``, ``linear``, ``add``, ``sh-add``,
        ``clipped-lqr``), per index, ``rms`` (m/s^2, at
        ``S0 = 1`` m^2/s: scale by ``sqrt(S0)``), ``ratio`` to the best passive damper's and
        its standard error ``se``, ``step_residual``; and ``passive``: the best ``cs`` (N s/m)
        and its rms (m/s^2) per index.
    """
    module = _module("quarter_car_seat")
    values = {**module.NOMINAL, "coff": 196.0, "con": 2156.0, "alpha": 1.0}
    indices = ("seat_acceleration", "seat_weighted_acceleration")
    best = module.optimal_passive_damping(*(values[k] for k in ("ms", "mu", "ks", "ku", "mp", "kp", "cp")))
    passive = {}
    for key in indices:
        cs = float(best[key])
        rms = math.sqrt(float(module.mean_square(**{**values, "coff": cs, "con": cs}, responses=[key])[key]))
        passive[key] = {"cs": cs, "rms": rms}
    out = {"passive": passive}
    for policy in ("on-off", "continuous", "linear", "add", "sh-add", "clipped-lqr"):
        r = model_road_rms(module, policy, values, acceleration="seat_acceleration", duration=duration, seed=seed)
        out[policy] = {}
        for key in indices:
            rms = math.sqrt(r[key])
            out[policy][key] = {"rms": rms, "ratio": rms / passive[key]["rms"],
                                "se": 0.5 * r["uncertainty"][key] / rms / passive[key]["rms"],
                                "step_residual": r["step_residual"][key]}
        if progress is not None:
            label = f"{policy} skyhook" if policy in POLICIES else policy
            progress(f"seat model, {label} at configuration B ({duration:g} s of road): "
                     + ", ".join(f"{key} {out[policy][key]['ratio']:.3f} +- {out[policy][key]['se']:.3f}"
                                 for key in indices) + " of the best passive damper's rms")
    return out


#: Where :func:`main` writes :func:`seat_comparison` (part of ``make reproduce``).
RESULTS = __import__("pathlib").Path(__file__).resolve().parent.parent / "results" / "seat_real_damper.json"

#: Road of :func:`main`, s (summed over 16 chains).
SEAT_DURATION = 1200.0


def main(argv=None):
    """``python -m studies.model_dampers [duration]``: :func:`seat_comparison` (default
    :data:`SEAT_DURATION` s of road), written to :data:`RESULTS`."""
    import sys

    from .rounding import MINIMISER_DIGITS, SIMULATED_DIGITS, UNCERTAINTY_DIGITS, dumps, rounded

    args = sys.argv[1:] if argv is None else argv
    duration = float(args[0]) if args else SEAT_DURATION
    out = seat_comparison(duration)
    fields = {"ratio": SIMULATED_DIGITS, "cs": MINIMISER_DIGITS, "rms": SIMULATED_DIGITS,
              "se": UNCERTAINTY_DIGITS, "step_residual": UNCERTAINTY_DIGITS}
    RESULTS.write_text(dumps(rounded({"duration": duration, "coff": 196.0, "con": 2156.0, "alpha": 1.0, **out},
                                     fields=fields)))
    print(f"model_dampers: wrote {RESULTS}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
