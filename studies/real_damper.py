"""One real damper on a random road: its mean squares and time histories (issues 6, 14).

The policies are those of :mod:`studies.damper_policies`; the batch simulator is
:mod:`studies.simulator`.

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
continuous in the state).  :func:`random_road_rms` does the same by default since issue
23 (and halves ``h`` while the residual exceeds :data:`STEP_TOLERANCE`).  :func:`simulate`,
a time history, is converged too: it runs ``h`` and ``h / 2`` on one road (drawn at the
finest step it may take) and halves ``h`` while the normalised rms difference of the two
histories at the requested times, its ``step_residual``, exceeds :data:`STEP_TOLERANCE`;
for the ideal on-off damper the acceleration, which jumps at every switch, stays above
it down to 0.125 ms (``converged`` is ``False``), the states converge at first order.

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
"""
from __future__ import annotations

import math

import numpy as np

from generated.quarter_car import mean_square

from . import checks, comfort, damper_coefficient, simulator
from .damper_policies import (_KINDS, _OFF, SH_ADD_CROSSOVER, _check_lag, _check_policy, _tension, decision,
                              decision_law, mode_matrices)

__all__ = ["RESPONSES", "STEP_TOLERANCE", "MAX_HALVINGS", "MAX_STEPS", "MAX_CHAINS", "MAX_CHAIN_STEPS", "MAX_SAMPLES", "closed_forms", "make_point",
           "relative_rms", "verdict", "random_road_rms", "simulate"]

#: Responses compared (keys of :func:`random_road_rms`, as in ``mean_square``).
RESPONSES = simulator.RESPONSES

#: Slowest decay time of the ``Wk`` cascade (s): part of every burn-in.
_WK_DECAY = 1.0 / float(-np.max(np.linalg.eigvals(comfort.wk_state_space()[0]).real))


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


def make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0=1.0, lag=0.0, seed=0, burn_in=None, crossover=None,
               weights=None, coefficient_lag=0.0, force_limit=None):
    """A :class:`studies.simulator.Point`: the policy's modes, its linear reference
    (the passive representation with the same lag), the burn-in and the seed.

    The default burn-in is zero where the start is exactly stationary (``linear``, or
    ``con == coff`` without a force limit), else twice the slowest decay time of the car
    with the damper held at ``coff`` (or of the ``Wk`` cascade, or ``coefficient_lag``,
    whichever is slowest), s.  ``crossover`` (rad/s; default
    :data:`studies.damper_policies.SH_ADD_CROSSOVER` times ``sqrt(ks / ms)``) is
    ``sh-add``'s, ``weights`` ``clipped-lqr``'s
    (:func:`studies.damper_policies.clipped_lqr_gain`).  With ``coefficient_lag > 0``
    (s) or a ``force_limit`` (N) the point is a graded damper
    (:mod:`studies.damper_coefficient`); the linear policy ignores ``coefficient_lag``
    (its coefficients are constant).

    Raises
    ------
    ValueError
        Bad car (named as :func:`generated.quarter_car.mean_square` names it), unknown
        policy, negative ``lag``, ``coefficient_lag``, ``burn_in`` or ``crossover``, a
        ``force_limit`` not positive or given for ``linear``, ``S0`` negative or not
        finite, an LQR weight out of range.
    """
    _check_policy(policy)
    lag = _check_lag(lag)
    coefficient_lag = damper_coefficient.check_coefficient_lag(coefficient_lag)
    limit = damper_coefficient.check_force_limit(force_limit)
    if policy == "linear" and math.isfinite(limit):
        raise ValueError("force_limit applies to a real damper; the linear policy is the passive representation "
                         "(hooked dampers that push against the sky), which has none")
    S0 = float(checks.nonnegative("S0", checks.scalar("S0", S0)))
    mean_square(ms, mu, ks, ku, coff, con, alpha, 1.0)  # validates the car, by name
    modes = mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha, lag, weights)
    reference = mode_matrices("linear", ms, mu, ks, ku, coff, con, alpha, lag)[0]
    if crossover is None:
        crossover = SH_ADD_CROSSOVER * math.sqrt(float(ks) / float(ms))
    crossover = float(checks.nonnegative("crossover", checks.scalar("crossover", crossover)))
    law, limits = decision_law(policy, ms, mu, ks, ku, coff, con, lag, crossover, weights)
    graded = policy != "linear" and (coefficient_lag > 0 or math.isfinite(limit))
    burn_in = _burn_in(burn_in, policy == "linear" or (con == coff and not graded), modes[_OFF], reference,
                       coefficient_lag)
    grade = None
    if graded:
        modes, grade = _graded(policy, ms, mu, ks, ku, coff, con, alpha, lag, crossover, weights, coefficient_lag,
                               limit)
        law = limits = None
    return simulator.Point(modes=modes, kind=_KINDS[policy], alpha=float(alpha), reference=reference, S0=float(S0),
                           burn_in=float(burn_in), seed=seed, control=policy != "linear", law=law, limits=limits,
                           grade=grade)


def _burn_in(burn_in, stationary, off, reference, coefficient_lag):
    """The given burn-in (checked), or the default rule of :func:`make_point`: zero where the
    start is ``stationary``, else twice the slowest decay time of the mode ``off`` (the
    damper at ``coff``; of the ``reference`` if that does not decay), of the ``Wk`` cascade
    or ``coefficient_lag``, s."""
    if burn_in is not None:
        return float(checks.nonnegative("burn_in", checks.scalar("burn_in", burn_in)))
    if stationary:
        return 0.0
    tau = _slowest_decay_time(off)
    tau = tau if math.isfinite(tau) else _slowest_decay_time(reference)
    return 2.0 * max(tau, _WK_DECAY, coefficient_lag)


def _graded(policy, ms, mu, ks, ku, coff, con, alpha, lag, crossover, weights, coefficient_lag, limit):
    """The modes (the passive damper at each grid coefficient, with the force lag) and the
    :class:`studies.damper_coefficient.Grade` of a graded damper."""
    grid = damper_coefficient.coefficient_grid(coff, con, limit)
    modes = np.array([mode_matrices("on-off", ms, mu, ks, ku, c, c, alpha, lag)[_OFF] for c in grid])
    n = modes.shape[-1]
    law = np.zeros((3, n))
    law[0] = modes[0, 1]  # with a force lag the true acceleration, whichever mode
    if lag == 0 and grid[-1] > grid[0]:
        law[2] = (modes[-1, 1] - modes[0, 1]) / (grid[-1] - grid[0])
    two_state = policy in ("add", "sh-add") and coefficient_lag > 0  # the ADD decided from the true acceleration
    tension = None if two_state else _tension(policy, ms, mu, ks, ku, lag, weights)
    if tension is not None:
        law[1, :4] = tension
    grade = damper_coefficient.Grade(coefficients=grid, lag=coefficient_lag, force_limit=limit, coff=float(coff),
                                     con=float(con), alpha=float(alpha), crossover=float(crossover), law=law,
                                     sliding=tension is not None)
    return modes, grade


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

#: Default step tolerance of :func:`random_road_rms` (the largest ``|rms_{h/2} / rms_h - 1|``
#: accepted) and of :func:`simulate` (the largest ``rms(y_{h/2} - y_h) / rms(y_{h/2})``).  The values reported are extrapolated to a zero step, whose remaining error is
#: a fraction of this (ideal on-off groundhook at ``zeta_s = 1``: residuals 2.35 % and 1.35 %
#: at 1 and 0.5 ms, so the extrapolation from 1 and 0.5 ms is within about 0.4 % of the next).
STEP_TOLERANCE = 0.02

#: Most halvings of the step in :func:`random_road_rms` (1 ms becomes at most 0.25 ms) and
#: :func:`simulate` (its finest pair from 1 ms: 0.25 and 0.125 ms).
MAX_HALVINGS = 2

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
                    step=1e-3, chains=16, burn_in=None, lag=0.0, crossover=None, weights=None,
                    step_tolerance=STEP_TOLERANCE, max_halvings=MAX_HALVINGS, coefficient_lag=0.0, force_limit=None):
    """Mean squares of a quarter car with a (switching) semiactive damper on a random road.

    Simulates the policy (module docstring) at the step ``step``, each linear mode
    integrated exactly, on a white-noise road velocity of two-sided density ``S0``, and
    returns the mean squares of the sprung acceleration (raw and ISO 2631-1
    ``Wk``-weighted), the suspension deflection and the tire deflection with their
    standard errors (independent chains; the linear model on the same road as a control
    variate for the real policies).

    Converged in the step by default (issue 23): every chain is also stepped at ``h / 2``
    on the same road over a window (a quarter of ``duration``), the values are the
    Richardson extrapolation ``2 E_{h/2} - E_h`` (the decision-hold error is first order,
    :func:`studies.switching.step_convergence`) and ``step_residual`` is ``rms_{h/2} /
    rms_h - 1``; while some response's ``|step_residual|`` exceeds ``step_tolerance``
    the run is repeated at half the step, at most ``max_halvings`` times (``converged``
    says whether the last run met it).  A point with one linear mode (``linear``, or
    ``con == coff``) is exact at any step and runs at ``h`` alone, its residual zero.

    Parameters
    ----------
    policy : str
        ``"linear"`` (the passive representation: the closed forms' model),
        ``"on-off"``, ``"continuous"``, or one of the literature's ``"add"``,
        ``"sh-add"``, ``"clipped-lqr"`` (:mod:`studies.damper_policies`).
    ms, mu, ks, ku, coff, con, alpha : float
        Car and damper as in :func:`generated.quarter_car.mean_square` (SI units;
        ``alpha`` is the thesis's policies' skyhook share, the others ignore it but for
        the control variate, the passive representation at ``alpha``).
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
    crossover : float, optional
        ``sh-add``'s crossover frequency, rad/s (default
        :data:`studies.damper_policies.SH_ADD_CROSSOVER` times ``sqrt(ks / ms)``).
    weights : (float, float, float), optional
        ``clipped-lqr``'s weights ``(q_s, q_t, r)``
        (:func:`studies.damper_policies.clipped_lqr_gain`).
    step_tolerance : float or None, optional
        Largest accepted ``|rms_{h/2} / rms_h - 1|`` (default :data:`STEP_TOLERANCE`);
        ``None``: step ``h`` alone, not extrapolated (the behaviour before issue 23).
    max_halvings : int, optional
        Most halvings of the step (default :data:`MAX_HALVINGS`).
    coefficient_lag : float, optional
        The damper's first-order *coefficient* time constant ``tau_c``, s: the delivered
        coefficient follows the policy's command, ``tau_c dc/dt = c_cmd - c``, and stays
        in ``[coff, con]`` (the model of a valve or of an MR damper's current,
        :mod:`studies.damper_coefficient`).  0 (default): the coefficient follows at
        once.  Combines with ``lag`` (which then delays the force ``c v21``); ignored by
        ``linear``, whose coefficients are constant.
    force_limit : float or None, optional
        Largest force the damper delivers, N: ``|F| = min(c |v21|, force_limit)``.
        ``None`` (default): the coefficient range ``[coff, con]`` is the only limit.
        Refused for ``linear``.  An absolute force: with it the mean squares are not
        proportional to ``S0``.

    Returns
    -------
    dict
        ``acceleration``, ``weighted_acceleration`` (m^2/s^4), ``suspension``, ``tire``
        (m^2): mean squares; ``uncertainty``: the same keys, one standard error each;
        ``closed_form``: the linear model's (:func:`closed_forms`; no lag); ``on_fraction``:
        fraction of time at ``con`` (``None`` for ``linear``); ``switching_rate``: mode
        changes per second; ``active_fraction``: time the lagged force opposes the
        relative velocity (``None`` without lag); ``step_residual`` and
        ``step_residual_uncertainty`` (per response; ``None`` with ``step_tolerance=None``),
        ``converged``; ``settings``: ``duration``, ``step`` (the last run's ``h``), ``chains``,
        ``burn_in``, ``lag``, ``step_tolerance``, ``coefficient_lag``, ``force_limit`` (``None``: none).
        With a coefficient lag or a force limit, ``on_fraction`` is the fraction of time
        the *command* is ``con``, and ``switching_rate`` counts its changes.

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
    point = make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0, lag, seed, burn_in, crossover, weights,
                       coefficient_lag, force_limit)
    _check_simulation(duration, step, chains, point.burn_in)
    closed = closed_forms(ms, mu, ks, ku, coff, con, alpha, S0)
    # one linear mode: no step error at all
    exact = policy == "linear" or (float(coff) == float(con) and point.grade is None)
    est, residual, residual_se, converged, step, step_tolerance = _run_point(
        point, duration, step, chains, step_tolerance, max_halvings, exact)
    return {
        **est["mean"],
        "step_residual": residual,
        "step_residual_uncertainty": residual_se,
        "converged": converged,
        "uncertainty": est["se"],
        "closed_form": closed,
        "on_fraction": est["on_fraction"] if policy != "linear" else None,
        "switching_rate": est["switching_rate"]["coarse"],
        "active_fraction": est["active_fraction"],
        "settings": {"duration": est["duration"], "step": step, "chains": chains, "burn_in": est["burn_in"],
                     "lag": float(lag), "step_tolerance": step_tolerance,
                     "coefficient_lag": float(coefficient_lag), "force_limit": force_limit},
    }


def _run_point(point, duration, step, chains, step_tolerance, max_halvings, exact):
    """One point at ``step`` (``exact``, or ``step_tolerance=None``), else at ``h`` and ``h / 2``
    on one road, halving ``h`` while the residual exceeds ``step_tolerance`` (the rule of
    :func:`random_road_rms`).  Returns ``(estimate, residual, residual_se, converged, step,
    step_tolerance)``, the residuals keyed by :data:`RESPONSES`."""
    if step_tolerance is not None:
        step_tolerance = float(checks.positive("step_tolerance", checks.scalar("step_tolerance", step_tolerance)))
        max_halvings = checks.count("max_halvings", max_halvings, 0, 10)
    residual = residual_se = None
    converged = True
    if step_tolerance is None or exact:
        batch = simulator.Batch([point], decision, step=step, chains=chains, levels=1)
        block = simulator.CHUNK * step
        burn = math.ceil(point.burn_in / block)
        batch.advance(burn + math.ceil(duration / (chains * block)))
        est = batch.estimates()[0]
        if step_tolerance is not None:
            residual = residual_se = {key: 0.0 for key in RESPONSES}
    else:
        for halving in range(max_halvings + 1):
            _check_simulation(duration, step, chains, point.burn_in)
            est = simulator.run([point], decision, step=step, chains=chains, levels=2, first=duration,
                                fine=duration / 4, cap=duration)[0]
            residual, residual_se = est["residual"], est["residual_se"]
            converged = max(abs(v) for v in residual.values()) <= step_tolerance
            if converged or halving == max_halvings:
                break
            step /= 2
    return est, residual, residual_se, converged, step, step_tolerance


def simulate(policy, ms, mu, ks, ku, coff, con, alpha=0.5, S0=1.0, duration=1.0, step=1e-3, seed=0, x0=None,
             lag=0.0, crossover=None, weights=None, coefficient_lag=0.0, force_limit=None,
             step_tolerance=STEP_TOLERANCE, max_halvings=MAX_HALVINGS):
    """Time history of one chain (the integrator of :func:`random_road_rms`), converged in
    the step by default.

    Converged in the step (issue 23): the road is drawn at the finest step ``delta = step
    / 2^(max_halvings + 1)`` and every coarser step ``h_l = step / 2^l`` takes the exact
    effect of the same draws (over a step ``h_l`` in mode ``m``, ``sum_i Phi_m(delta)^(N -
    1 - i) L_m(delta) xi_i``, the coupling of :class:`studies.batch_simulator.Batch`'s two
    levels carried to ``N = h_l / delta`` draws), so every step size drives the car with
    one road; the road is the one of ``simulate(..., step=delta, step_tolerance=None)``
    with the same seed.  Starting at ``l = 0``, ``h_l`` and ``h_{l+1}`` are run and
    ``step_residual`` is, per signal ``y`` of the result, the normalised rms difference
    of the two histories at the times ``time`` (the requested step's)::

        step_residual[y] = rms_t(y_{h_{l+1}}(t) - y_{h_l}(t)) / rms_t(y_{h_{l+1}}(t))

    (dimensionless; 0 where a signal is zero in both).  It estimates the error of the
    history at ``h_l`` and, the decision held over a step being a first-order error, about
    that of the returned history at ``h_{l+1}`` too.  While its
    largest value exceeds ``step_tolerance`` the step is halved again, at most
    ``max_halvings`` times; the history returned is the finer run's, sampled every
    ``2^(l+1)``-th step (at ``time``, as without convergence), and ``step`` says which
    step that was.  The residual is an estimate, not a bound: on a free decay it is the
    returned history's error against solve_ivp within 10 %; on a road, against the
    one-step run (``step_tolerance=None``) at the road's finest step, the returned history
    differed by 0.6-0.7 of it with a 10 ms force lag, 0.25-0.5 for the continuous policy,
    0.3-1.3 with a 10 ms coefficient lag (tests/test_simulate_step_convergence.py).  A
    pathwise residual is stricter than :func:`random_road_rms`'s (which compares mean
    squares): where a chattering on-off damper's switching instants
    move with the step it converges slowly and ``converged`` may be ``False``.  A point
    with one linear mode (``linear``, or ``con == coff`` without a coefficient lag or a
    force limit) is exact at any step and runs at ``step`` alone, its residuals zero.

    Parameters
    ----------
    policy, ms, mu, ks, ku, coff, con, alpha, lag, crossover, weights, coefficient_lag, force_limit
        As in :func:`random_road_rms`.
    S0 : float, optional
        Road-velocity density, m^2/s; ``0`` gives the free response from ``x0``.
    duration, step : float, optional
        s; at most :data:`MAX_SAMPLES` steps (of ``step``; the runs at the finer steps
        take at most :data:`MAX_CHAIN_STEPS` in all).
    seed : int, optional
        Seed of the road noise (and of ``x0`` if not given).
    x0 : array_like, optional
        Initial state ``[x1, v2, x3, v1]`` (with a lag, optionally followed by
        ``F_s, F_u``; they start at zero otherwise), the ``Wk`` filter at rest; default
        a draw from the stationary distribution of the linear model.
    step_tolerance : float or None, optional
        Largest accepted ``step_residual`` (default :data:`STEP_TOLERANCE`, 2 %);
        ``None``: step ``step`` alone on its own road, not converged (the behaviour and
        the output before issue 23, the fastest).
    max_halvings : int, optional
        Most halvings (default :data:`MAX_HALVINGS`: from 1 ms the finest pair is 0.25 and
        0.125 ms); also fixes the road's finest step ``delta``.

    Returns
    -------
    dict
        ``time`` (s); ``suspension``, ``sprung_velocity``, ``tire``,
        ``unsprung_velocity``, ``acceleration``, ``weighted_acceleration`` (SI);
        ``mode`` (the mode slot of :func:`mode_matrices` held over the step starting at
        each time); ``damper_force`` (the delivered force on the unsprung mass, N; with a
        lag only), ``coefficient`` (the delivered coefficient before the force limit, N
        s/m; with a coefficient lag or a force limit only, starting at ``coff``), all at
        ``time``; ``step`` (s, the step of the history returned), ``step_residual`` (a
        dict, per signal above but ``mode``) and ``converged`` (``None`` both with
        ``step_tolerance=None``).

    Raises
    ------
    ValueError
        As :func:`random_road_rms`; more than :data:`MAX_SAMPLES` time points; a
        ``step_tolerance`` not positive, ``max_halvings`` outside ``[0, 10]``.

    Examples
    --------
    A free skyhook decay after the body is pushed 5 cm down on its spring:

    >>> out = simulate("on-off", 240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 1.0,
    ...                S0=0.0, duration=3.0, x0=[-0.05, 0.0, 0.0, 0.0])
    >>> bool(np.max(np.abs(out["suspension"][-500:])) < 0.01 * 0.05)
    True
    >>> bool(out["converged"]) and out["step_residual"]["suspension"] < STEP_TOLERANCE
    True
    """
    duration = float(checks.positive("duration", checks.scalar("duration", duration)))
    step = float(checks.positive("step", checks.scalar("step", step)))
    checks.at_most("time points", duration / step, MAX_SAMPLES,
                   f"duration / step with duration = {duration:g} s, step = {step:g} s; the history is kept in "
                   "memory, about 15 arrays of that length")
    if step_tolerance is not None:
        step_tolerance = float(checks.positive("step_tolerance", checks.scalar("step_tolerance", step_tolerance)))
        max_halvings = checks.count("max_halvings", max_halvings, 0, 10)
    point = make_point(policy, ms, mu, ks, ku, coff, con, alpha, S0, lag, seed, burn_in=0.0, crossover=crossover,
                       weights=weights, coefficient_lag=coefficient_lag, force_limit=force_limit)
    start = None if x0 is None else np.asarray(x0, dtype=float).reshape(1, 1, -1)
    n = int(round(duration / step)) + 1
    exact = policy == "linear" or (float(coff) == float(con) and point.grade is None)
    if step_tolerance is None or exact:
        batch = simulator.Batch([point], decision, step=step, chains=1, levels=1, start=start)
        result = _history(batch.trajectory(n), n, step, lag)
        residual = None if step_tolerance is None else {key: 0.0 for key in _signals(result)}
        result.update(step=step, step_residual=residual, converged=None if step_tolerance is None else True)
        return result
    levels = max_halvings + 1
    # every level l < levels runs n steps of h / 2^l (at most 2 n 2^levels in all, the finest included)
    checks.at_most("steps of the step-converged history", n * (2 ** (levels + 1) - 1), MAX_CHAIN_STEPS,
                   f"(duration / step + 1) (2^(max_halvings + 2) - 1) with duration = {duration:g} s, step = "
                   f"{step:g} s, max_halvings = {max_halvings}; take fewer halvings, a shorter duration or "
                   "step_tolerance=None")
    road = _SharedRoad(point, step, levels, start)
    coarse = road.history(0, n, lag)
    for halving in range(max_halvings + 1):
        fine = road.history(halving + 1, n, lag)
        residual = {key: _path_residual(fine[key], coarse[key]) for key in _signals(fine)}
        converged = max(residual.values()) <= step_tolerance
        if converged or halving == max_halvings:
            break
        coarse = fine
    fine.update(step=step / 2 ** (halving + 1), step_residual=residual, converged=bool(converged))
    return fine


def _signals(result):
    """The keys of a history that :func:`simulate`'s ``step_residual`` compares."""
    return [key for key in ("suspension", "sprung_velocity", "tire", "unsprung_velocity", "acceleration",
                            "weighted_acceleration", "damper_force", "coefficient") if key in result]


def _path_residual(fine, coarse):
    """``rms(fine - coarse) / rms(fine)`` (0 where both are zero; ``inf`` where only the coarse is not)."""
    difference = float(np.sqrt(np.mean((fine - coarse) ** 2)))
    size = float(np.sqrt(np.mean(fine ** 2)))
    if size > 0:
        return difference / size
    return 0.0 if difference == 0 else math.inf


def _history(out, n, step, lag):
    """:func:`simulate`'s dict from a trajectory's ``x``, accelerations, modes (and coefficient)."""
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
    if "coefficient" in out:
        result["coefficient"] = out["coefficient"]
    return result


class _SharedRoad:
    """One road for the steps ``h / 2^l``, ``l = 0 .. levels`` (:func:`simulate`).

    The road is the finest level's: a :class:`studies.simulator.Batch` at ``delta = h /
    2^levels`` draws its start and then ``r`` standard normals per step of ``delta`` from
    its own stream (as :meth:`studies.batch_simulator.Batch.trajectory` does).  Level
    ``l`` steps ``h / 2^l`` with ``N = 2^(levels - l)`` of those draws per step, through
    the exact composition of the finest factors in the mode held over the step; the
    stream is replayed from the state saved after the start's draw for each level.
    """

    def __init__(self, point, step, levels, start):
        self.point, self.step, self.levels, self.start = point, step, levels, start
        self.finest = simulator.Batch([point], decision, step=step / 2 ** levels, chains=1, levels=1, start=start)
        rows = self.finest.rows["coarse"]
        self.x, self.z = rows.x.copy(), rows.z.copy()
        self.generator = self.finest.generators[0]
        self.state = self.generator.bit_generator.state
        self.entries = self.finest._point_tables(point)
        self.r = self.finest.r

    def _table(self, draws):
        """The ``single`` table of a step of ``draws`` finest steps: per mode ``Phi^N`` and the
        factors ``Phi^(N - 1 - i) L`` of the finest ``(Phi, L)``."""
        tables = []
        for entry in self.entries["modes"]:
            phi, factor = entry["full"]
            powers = [np.eye(phi.shape[0])]
            for _ in range(draws):
                powers.append(phi @ powers[-1])
            factors = [powers[draws - 1 - i] @ factor for i in range(draws)]
            tables.append(self.finest._table(powers[draws], factors, entry["c"], self.r))
        tables += [tables[-1]] * (self.finest.n_modes - len(tables))
        return np.concatenate(tables)[None]

    def history(self, level, n, lag):
        """:func:`simulate`'s history at ``h / 2^level`` on the shared road, sampled every
        ``2^level`` steps (``n`` samples, the first at the start)."""
        substeps, draws = 2 ** level, 2 ** (self.levels - level)
        if level == self.levels:
            batch = self.finest
        else:
            batch = simulator.Batch([self.point], decision, step=self.step / substeps, chains=1, levels=1,
                                    start=self.start)
            batch.rows["coarse"].tables = {"single": self._table(draws)}
        rows = batch.rows["coarse"]
        rows.x, rows.z = self.x.copy(), self.z.copy()
        self.generator.bit_generator.state = self.state
        width = draws * self.r
        xs = np.empty((n, batch.nx))
        acc, weighted, modes = np.empty(n), np.empty(n), np.zeros(n, dtype=np.int8)
        coefficient = np.empty(n) if batch.graded else None
        done = 0
        while done < n:
            k = min(simulator.CHUNK, n - done)
            noise = self.generator.standard_normal((k, substeps, width))
            for j in range(k):
                xs[done] = rows.x[0, :, 0]
                if coefficient is not None:
                    coefficient[done] = rows.coefficient[0, 0]
                for s in range(substeps):
                    if rows.pos == simulator.CHUNK:
                        rows.fold(batch.switching)
                    batch._advance_rows(rows, noise[j, s].reshape(1, width, 1), "single", batch.switching)
                    if s == 0:
                        sample = rows.samples[rows.pos - 1, 0, :, 0]
                        acc[done], weighted[done] = sample[0], sample[-1]
                        modes[done] = rows.slot_buffer[rows.pos - 1, 0, 0] if batch.switching else 0
                done += 1
        out = {"x": xs, "acceleration": acc, "weighted_acceleration": weighted, "mode": modes}
        if coefficient is not None:
            out["coefficient"] = coefficient
        return _history(out, n, self.step, lag)
