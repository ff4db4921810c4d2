"""Full-car (7 DOF) studies of thesis chapter 4: periodic and chuck-hole responses.

Built on :mod:`generated.full_car` (the model ``dx/dt = A x + L xi`` of (4.5), Table 4.2
states, output rows ``y = C x + D xi``) and :mod:`generated.quarter_car`; never on
``derive/``.  SI units throughout: s, m, rad, m/s, rad/s, m/s^2, rad/s^2.

Periodic road inputs (section 4.2, Table 4.3)
---------------------------------------------
Each corner ``i`` (1 front-left, 2 rear-left, 3 rear-right, 4 front-right) gets the
road velocity ``v_xi_i = s_i sin(w t)`` (m/s) and the consistent displacement
``x_xi_i = -(s_i / w) cos(w t)`` (m), with the signs ``s_i`` of Table 4.3
(:data:`INPUT_SIGNS`).  In phasor form (``u(t) = Im(U exp(j w t))``) that is
``V = s`` and ``X = V / (j w)``, so the steady state is exactly
``x_hat = (j w I - A)^-1 L xi_hat`` and ``y_hat = C x_hat + D xi_hat`` with
``xi_hat = [s / (j w), s]``.  The steady-state amplitude of ``y`` is ``|y_hat|`` (per
1 m/s of road-velocity amplitude at each wheel).  The nine quantities listed under
Table 4.3 are :data:`QUANTITIES`; tire deflections are the unshifted ``x'12..x'15``
(the output rows ``*_tire``, which rebuild ``x'15`` by (4.1)).

Chuck hole (section 4.3)
------------------------
The road drops linearly by 5 cm over 0.76 m, stays down for 0.76 m and rises back over
0.76 m (:func:`chuck_hole_profile`).  Only the right side meets it: the front-right
wheel (corner 4) enters at ``t = 0``, the rear-right wheel (corner 3) ``(lf + lr) /
speed`` later.  Each wheel gets the displacement (piecewise linear) and the consistent
velocity (piecewise constant, right-continuous: at a breakpoint the velocity of the leg
that starts there).  Sign conventions are those of :mod:`generated.full_car`: heave up,
positive pitch nose down, positive roll lifts the right side; suspension deflection is
body corner minus wheel height (rebound/extension positive, jounce negative), tire
deflection wheel minus road height (extension positive, compression negative).

Seat.  Section 4.3 reports the "right front seat, i.e., the passenger seat".  Table 4.1
puts the driver at ``xd = -0.32 m``, ``yd = -0.38 m``; in the generated model's frame
(``x`` forward, ``y`` right) that is 0.32 m behind the c.g. and 0.38 m to the left, the
driver's side of a left-hand-drive car, so the right seat is the mirror point
``(xd, -yd) = (-0.32 m, +0.38 m)``: the ``passenger_seat_acceleration`` row,
``a = dx1/dt - xd dx2/dt - yd dx3/dt``.  Both readings the thesis allows ("right" and
"passenger") name this same seat in that frame, which is why it is taken; "front" is
the front row (the seat is 0.32 m behind the c.g., 1.33 m behind the front axle).

Integration.  The chuck-hole response is computed by the exact discretisation of the
linear system for a piecewise-linear input: the state is augmented with the input
``xi`` and its slope, ``d/dt [x, xi, xi'] = [[A, L, 0], [0, 0, I], [0, 0, 0]] [x, xi,
xi']``, and each step is one matrix exponential (``scipy.linalg.expm``) of that
augmented matrix.  The time grid contains every breakpoint of the input, so within a
step the input is exactly linear and the discretisation has no truncation error; what
remains is rounding.  ``expm`` (scaling and squaring with Pade, Al-Mohy and Higham) has
a backward error of the order of the unit round-off ``eps``; each step then adds about
``eps`` times the state, propagated by the powers of the step matrix, so the error is
at most ``n_steps * eps * max_k ||exp(A h)^k||`` of the largest state, about
``4000 * 1.1e-16 * 160 = 7e-11`` for the default grid (the transient growth
``max_k ||exp(A h)^k||`` is 94-162 for the four configurations, in the mixed units of
Table 4.2).  Measured: a 4x coarser grid agrees at the breakpoints to 2e-13 of the peak,
and ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10, restarted at every breakpoint)
to 7e-10 of the peak, its own tolerance (``tests/test_full_car_studies.py``).

Notes
-----
* Table 4.3's roll input drives all four wheels at the same speed, so with
  ``tf != tr`` (1.522 m, 1.51 m) it also twists the road (the warp of (4.1) is not
  zero); the warp displacement grows like ``1/w``, and so does the roll suspension
  deflection of Fig 4.5(b) at low frequency.  With ``tr = tf`` it vanishes like ``w``.
* Section 4.2's passive damping ratios 0.169 (front) and 0.227 (rear) are
  ``cs / (2 sqrt(ks ms / 2))``, half the sprung mass per corner; the static corner
  loads give 0.211 and 0.378 (the reproduction table, :mod:`studies.reproduction`,
  records this and the section 4.3 claims).

Public API
----------
Periodic: :func:`quantity_rows`, :func:`complex_response`, :func:`periodic_response`,
:func:`quarter_car_response`, :func:`roll_cross_coupling`.  Chuck hole:
:func:`chuck_hole_profile`, :func:`chuck_hole_timings`, :func:`chuck_hole_inputs`,
:func:`chuck_hole_response`, :func:`peak_table`, :func:`seat_acceleration_peak`.  Figures:
:func:`figures` (``fig-4.2`` ... ``fig-4.13``).
"""
from __future__ import annotations

import math
from functools import partial

import numpy as np
import scipy.linalg
import scipy.optimize

from generated import full_car as fc
from generated import quarter_car as qc

from . import checks, figure_style

__all__ = [
    "CONFIGURATIONS", "INPUT_SIGNS", "QUANTITIES", "UNITS", "OMEGA_RANGE",
    "QUARTER_CAR_B", "QUARTER_CAR_B_DAMPERS", "HOLE_DEPTH", "HOLE_LEG",
    "quantity_rows", "complex_response", "periodic_response", "quarter_car_response",
    "roll_cross_coupling",
    "chuck_hole_profile", "chuck_hole_timings", "chuck_hole_inputs", "chuck_hole_response",
    "MAX_CHUCK_HOLE_POINTS", "peak_table", "seat_acceleration_peak", "figures",
]

#: The four damper configurations, in the order of the thesis's legends.
CONFIGURATIONS = ("passive", "groundhook", "hybrid", "skyhook")

#: Table 4.3: sign of the road velocity at corners 1..4 (FL, RL, RR, FR) per input.
INPUT_SIGNS = {
    "heave": (1.0, 1.0, 1.0, 1.0),
    "pitch": (1.0, -1.0, -1.0, 1.0),
    "roll": (1.0, 1.0, -1.0, -1.0),
}

#: The quantities listed under Table 4.3: ``<motion>_<kind>``.  The corner weights of
#: the suspension and tire combinations are the signs of :data:`INPUT_SIGNS`, e.g.
#: pitch suspension ``(x4 + x7) - (x5 + x6)``.
QUANTITIES = tuple(f"{motion}_{kind}" for motion in INPUT_SIGNS
                   for kind in ("acceleration", "suspension", "tire"))

#: SI unit of each quantity (and of the chuck-hole responses).
UNITS = {
    "heave_acceleration": "m/s^2", "pitch_acceleration": "rad/s^2",
    "roll_acceleration": "rad/s^2",
    **{f"{m}_{k}": "m" for m in INPUT_SIGNS for k in ("suspension", "tire")},
    "time": "s", "pitch": "rad", "roll": "rad", "seat_acceleration": "m/s^2",
    "rear_right_suspension": "m", "rear_right_tire": "m",
}

#: Frequency range of section 4.2, rad/s.
OMEGA_RANGE = (0.1, 200.0)

#: Table 3.1 car (configuration B's masses and stiffnesses): kg, kg, N/m, N/m.
QUARTER_CAR_B = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Configuration B dampers ``(coff, con, alpha)`` in N s/m: passive cs = 980,
#: semiactive coff = 196, con = 2156.
QUARTER_CAR_B_DAMPERS = {
    "passive": (980.0, 980.0, 0.5),  # alpha is irrelevant when coff == con
    "groundhook": (196.0, 2156.0, 0.0),
    "hybrid": (196.0, 2156.0, 0.5),
    "skyhook": (196.0, 2156.0, 1.0),
}

#: Chuck hole of section 4.3: depth (m) and the length of each of its three legs (m).
HOLE_DEPTH = 0.05
HOLE_LEG = 0.76

_CORNERS = ("front_left", "rear_left", "rear_right", "front_right")
_FRONT_RIGHT, _REAR_RIGHT = 3, 2  # input indices of corners 4 and 3
_CHUCK_HOLE_KEYS = ("pitch", "roll", "seat_acceleration", "rear_right_suspension",
                    "rear_right_tire")
_CHUCK_HOLE_ROWS = {"pitch": "pitch", "roll": "roll",
                    "seat_acceleration": "passenger_seat_acceleration",
                    "rear_right_suspension": "rear_right_suspension",
                    "rear_right_tire": "rear_right_tire"}


# --------------------------------------------------------------------------------------
# Periodic inputs (section 4.2)
# --------------------------------------------------------------------------------------


def quantity_rows(config="hybrid", **overrides):
    """Output rows ``(C, D)`` of the nine quantities of Table 4.3.

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration of :func:`generated.full_car.state_matrices`.
    **overrides : float
        Parameters replacing Table 4.1's (see :func:`generated.full_car.parameters`).

    Returns
    -------
    dict of str to (ndarray, ndarray)
        :data:`QUANTITIES` -> ``(C, D)``, shapes (14,) and (8,), with
        ``y = C x + D xi`` in the unit of :data:`UNITS`.  Accelerations are the rows
        ``heave_acceleration`` (``dx1/dt``), ``pitch_acceleration`` (``dx2/dt``),
        ``roll_acceleration`` (``dx3/dt``); suspension and tire quantities are the
        signed sums of the corner rows.

    Examples
    --------
    The pitch suspension deflection is ``(x4 + x7) - (x5 + x6)``:

    >>> C, D = quantity_rows("passive")["pitch_suspension"]
    >>> C[3:7].tolist(), bool(np.all(D == 0))
    ([1.0, -1.0, -1.0, 1.0], True)
    """
    rows = fc.output_matrices(config, **overrides)
    out = {}
    for motion, weights in INPUT_SIGNS.items():
        out[f"{motion}_acceleration"] = rows[f"{motion}_acceleration"]
        for kind in ("suspension", "tire"):
            C = sum(w * rows[f"{c}_{kind}"][0] for w, c in zip(weights, _CORNERS))
            D = sum(w * rows[f"{c}_{kind}"][1] for w, c in zip(weights, _CORNERS))
            out[f"{motion}_{kind}"] = (C, D)
    return out


def _omega(omega):
    omega = np.asarray(omega, dtype=float)
    if not (np.all(np.isfinite(omega)) and np.all(omega > 0)):
        raise ValueError("omega must be positive and finite (rad/s)")
    return omega


def _input_phasor(input_name, omega):
    """``xi_hat = [s/(j w), s]`` for every frequency, shape ``omega.shape + (8,)``."""
    if input_name not in INPUT_SIGNS:
        raise ValueError(f"unknown input {input_name!r}; expected one of {tuple(INPUT_SIGNS)}")
    signs = np.array(INPUT_SIGNS[input_name])
    jw = 1j * omega[..., None]
    return np.concatenate([signs / jw, np.broadcast_to(signs + 0j, jw.shape[:-1] + (4,))],
                          axis=-1)


def complex_response(config, input_name, omega, **overrides):
    """Steady-state phasors of all nine quantities for one periodic input of Table 4.3.

    Solves ``(j w I - A) x_hat = L xi_hat`` for all frequencies at once (one batched
    ``numpy.linalg.solve``) and returns ``y_hat = C x_hat + D xi_hat``; the response
    is ``y(t) = Im(y_hat exp(j w t)) = |y_hat| sin(w t + arg y_hat)``.

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration.
    input_name : {"heave", "pitch", "roll"}
        Table 4.3 input: road velocity ``s_i sin(w t)`` m/s at corner ``i``,
        displacement ``-(s_i / w) cos(w t)`` m.
    omega : array_like
        Angular frequencies, rad/s (positive).
    **overrides : float
        Parameters replacing Table 4.1's.

    Returns
    -------
    dict of str to ndarray of complex
        :data:`QUANTITIES` -> phasors shaped like ``omega``, in the unit of
        :data:`UNITS` per 1 m/s of road-velocity amplitude.

    Examples
    --------
    >>> r = complex_response("hybrid", "heave", [1.0, 10.0])
    >>> r["heave_acceleration"].shape
    (2,)
    """
    omega = _omega(omega)
    A, L = fc.state_matrices(config, **overrides)
    xi = _input_phasor(input_name, omega)
    system = 1j * omega[..., None, None] * np.eye(A.shape[0]) - A
    state = np.linalg.solve(system, (xi @ L.T)[..., None])[..., 0]
    return {name: state @ C + xi @ D for name, (C, D) in quantity_rows(config, **overrides).items()}


def periodic_response(config, input_name, quantity, omega, **overrides):
    """Steady-state amplitude of ``quantity`` for the periodic ``input_name`` of Table 4.3.

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration.
    input_name : {"heave", "pitch", "roll"}
        Table 4.3 input, 1 m/s velocity amplitude at each wheel.
    quantity : str
        One of :data:`QUANTITIES`, e.g. ``"pitch_acceleration"`` for Fig 4.6(a).
    omega : array_like
        Angular frequencies, rad/s.
    **overrides : float
        Parameters replacing Table 4.1's.

    Returns
    -------
    ndarray
        Amplitude ``|y_hat|`` in the unit of :data:`UNITS` (m/s^2, rad/s^2 or m).

    Examples
    --------
    At low frequency the car follows a heave input rigidly, so the vertical
    acceleration amplitude is ``w`` times the 1 m/s velocity amplitude:

    >>> a = periodic_response("passive", "heave", "heave_acceleration", 1e-3)
    >>> bool(abs(a / 1e-3 - 1) < 1e-4)
    True
    """
    if quantity not in QUANTITIES:
        raise ValueError(f"unknown quantity {quantity!r}; expected one of {QUANTITIES}")
    return np.abs(complex_response(config, input_name, omega, **overrides)[quantity])


def quarter_car_response(config, omega):
    """Heave response of the configuration-B quarter car to a 1 m/s road velocity (Fig 4.2).

    Uses :func:`generated.quarter_car.frequency_response` with :data:`QUARTER_CAR_B`
    and :data:`QUARTER_CAR_B_DAMPERS`.  As section 4.2 says, suspension and tire
    deflection are multiplied by four to match the full car's heave sums
    ``x4 + x5 + x6 + x7`` and ``x'12 + ... + x'15``.

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration.
    omega : array_like
        Angular frequencies, rad/s.

    Returns
    -------
    dict of str to ndarray of complex
        ``heave_acceleration`` (m/s^2), ``heave_suspension`` and ``heave_tire`` (m,
        times four), per 1 m/s of road-velocity amplitude.

    Examples
    --------
    >>> r = quarter_car_response("passive", [1.0])
    >>> sorted(r)
    ['heave_acceleration', 'heave_suspension', 'heave_tire']
    """
    omega = _omega(omega)
    coff, con, alpha = QUARTER_CAR_B_DAMPERS[config]
    car = dict(**QUARTER_CAR_B, coff=coff, con=con, alpha=alpha)
    return {
        "heave_acceleration": qc.frequency_response("acceleration", omega, **car),
        "heave_suspension": 4 * qc.frequency_response("suspension", omega, **car),
        "heave_tire": 4 * qc.frequency_response("tire", omega, **car),
    }


def roll_cross_coupling(config="hybrid", omega=None, **overrides):
    """Largest cross gain between roll and heave/pitch, relative to the direct gains.

    Section 4.2 states that roll decouples from heave and pitch because the left and
    right sides are identical.  This returns the largest of: the roll quantities'
    amplitudes under the heave and pitch inputs, and the heave and pitch quantities'
    amplitudes under the roll input, each divided by the peak over ``omega`` of the
    same quantity under its own input (roll quantities by the roll input, heave
    quantities by the heave input, pitch quantities by the pitch input).

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration.
    omega : array_like, optional
        Angular frequencies, rad/s (default 400 points over :data:`OMEGA_RANGE`).
    **overrides : float
        Parameters replacing Table 4.1's (an asymmetric car couples).

    Returns
    -------
    float
        Dimensionless; 0 for an exactly decoupled car (round-off for Table 4.1).

    Examples
    --------
    >>> bool(roll_cross_coupling("passive") < 1e-12)
    True
    """
    if omega is None:
        omega = np.geomspace(*OMEGA_RANGE, 400)
    response = {name: complex_response(config, name, omega, **overrides) for name in INPUT_SIGNS}
    worst = 0.0
    for quantity in QUANTITIES:
        motion = quantity.split("_")[0]
        scale = np.max(np.abs(response[motion][quantity]))
        crossing = ("heave", "pitch") if motion == "roll" else ("roll",)
        for name in crossing:
            worst = max(worst, float(np.max(np.abs(response[name][quantity])) / scale))
    return worst


# --------------------------------------------------------------------------------------
# Chuck hole (section 4.3)
# --------------------------------------------------------------------------------------


def _speed(speed_kmh):
    speed_kmh = float(speed_kmh)
    if not (math.isfinite(speed_kmh) and speed_kmh > 0):
        raise ValueError(f"speed_kmh must be positive and finite; got {speed_kmh!r}")
    return speed_kmh / 3.6


def _wheelbase(**overrides):
    """``lf + lr``, m (validated like every parameter; the hybrid set accepts all names)."""
    p = fc.parameters("hybrid", **overrides)
    return p["lf"] + p["lr"]


_KNOTS = HOLE_LEG * np.arange(4.0)  # m from the leading edge of the hole
_HEIGHTS = np.array([0.0, -HOLE_DEPTH, -HOLE_DEPTH, 0.0])
_SLOPES = np.diff(_HEIGHTS) / np.diff(_KNOTS)  # dimensionless, one per leg


def chuck_hole_profile(distance):
    """Road height of the chuck hole, m, at ``distance`` m past its leading edge.

    Drops linearly by :data:`HOLE_DEPTH` (5 cm) over :data:`HOLE_LEG` (0.76 m), stays
    down over 0.76 m and rises back over 0.76 m (section 4.3, Fig 4.8); 0 elsewhere.

    Examples
    --------
    >>> chuck_hole_profile([-1.0, 0.38, 1.0, 1.9, 3.0]).round(6).tolist()
    [0.0, -0.025, -0.05, -0.025, 0.0]
    """
    return np.interp(np.asarray(distance, dtype=float), _KNOTS, _HEIGHTS, left=0.0, right=0.0)


def _road_slope(distance):
    """Right-continuous slope of the profile (dimensionless)."""
    # A picometre of slack: a breakpoint time times the speed may land just short of
    # its knot by round-off and must still get the new leg's slope.
    leg = np.searchsorted(_KNOTS, np.asarray(distance) + 1e-12, side="right") - 1
    inside = (leg >= 0) & (leg < len(_SLOPES))
    return np.where(inside, _SLOPES[np.clip(leg, 0, len(_SLOPES) - 1)], 0.0)


def chuck_hole_timings(speed_kmh=40.0, **overrides):
    """When the right wheels enter and leave the chuck hole, s (section 4.3).

    The front-right wheel enters at ``t = 0``; it crosses the three 0.76 m legs at
    ``speed``; the rear-right wheel follows ``(lf + lr) / speed`` later (wheelbase of
    Table 4.1, 2.814 m).

    Parameters
    ----------
    speed_kmh : float
        Vehicle speed, km/h.
    **overrides : float
        Parameters replacing Table 4.1's (``lf``, ``lr``).

    Returns
    -------
    dict of str to float
        ``front_enters``, ``front_bottom``, ``front_climbs``, ``front_leaves``,
        ``rear_enters``, ``rear_bottom``, ``rear_climbs``, ``rear_leaves`` in s.

    Examples
    --------
    The thesis's "t = 0.21 s" and "t = 0.25 s":

    >>> t = chuck_hole_timings(40.0)
    >>> round(t["front_leaves"], 2), round(t["rear_enters"], 2)
    (0.21, 0.25)
    """
    speed = _speed(speed_kmh)
    delay = _wheelbase(**overrides) / speed
    names = ("enters", "bottom", "climbs", "leaves")
    out = {f"front_{n}": float(k / speed) for n, k in zip(names, _KNOTS)}
    out.update({f"rear_{n}": float(k / speed + delay) for n, k in zip(names, _KNOTS)})
    return out


def chuck_hole_inputs(time, speed_kmh=40.0, **overrides):
    """Road inputs ``xi = [x_xi1..x_xi4, v_xi1..v_xi4]`` of the chuck hole, right side only.

    Parameters
    ----------
    time : array_like
        Times, s (``t = 0``: the front-right wheel reaches the hole).
    speed_kmh : float
        Vehicle speed, km/h.
    **overrides : float
        Parameters replacing Table 4.1's (the wheelbase ``lf + lr``).

    Returns
    -------
    ndarray
        Shape ``time.shape + (8,)``: displacements (m) then velocities (m/s) at
        corners 1..4.  Corners 1 and 2 (left) are zero; corner 4 (front right) sees
        the profile at ``speed * t``, corner 3 (rear right) at ``speed * t - (lf +
        lr)``.  Velocities are ``speed`` times the profile slope, right-continuous.

    Examples
    --------
    >>> xi = chuck_hole_inputs([0.0, 0.1], 40.0)
    >>> xi[:, 3].round(4).tolist(), xi[:, 7].round(4).tolist()
    ([0.0, -0.05], [-0.731, 0.0])
    """
    time = np.asarray(time, dtype=float)
    speed = _speed(speed_kmh)
    wheelbase = _wheelbase(**overrides)
    xi = np.zeros(time.shape + (8,))
    for index, lag in ((_FRONT_RIGHT, 0.0), (_REAR_RIGHT, wheelbase)):
        distance = speed * time - lag
        xi[..., index] = chuck_hole_profile(distance)
        xi[..., 4 + index] = speed * _road_slope(distance)
    return xi


def _augmented(A, L):
    """``[[A, L, 0], [0, 0, I], [0, 0, 0]]``: state, input, input slope."""
    n, m = L.shape
    M = np.zeros((n + 2 * m, n + 2 * m))
    M[:n, :n], M[:n, n:n + m], M[n:n + m, n + m:] = A, L, np.eye(m)
    return M


class _ExactSolution:
    """Exact discretisation of ``dx/dt = A x + L xi`` for the chuck-hole input.

    ``starts`` are the segment start times (0 and every breakpoint before ``t_end``)
    and ``z_starts`` the augmented states ``[x, xi, xi']`` just after each start
    (right limits); ``time``/``z`` is the output grid (every breakpoint, steps of at
    most ``max_step`` in between; the last point is the left limit at ``t_end``).
    """

    def __init__(self, config, speed_kmh, t_end, max_step, overrides):
        t_end = float(checks.positive("t_end", checks.scalar("t_end", t_end)))
        max_step = float(checks.positive("max_step", checks.scalar("max_step", max_step)))
        checks.at_most("t_end / max_step", t_end / max_step, MAX_CHUCK_HOLE_POINTS,
                       f"grid points of the chuck-hole response with t_end = {t_end:g} s, max_step = {max_step:g} s; "
                       "max_step sets the output sampling only, the integration is exact at any step")
        A, L = fc.state_matrices(config, **overrides)
        self.rows = fc.output_matrices(config, **overrides)
        self.M = _augmented(A, L)
        self.n, self.m = L.shape
        timings = chuck_hole_timings(speed_kmh, **overrides)
        edges = [0.0]
        for t in sorted(timings.values()):
            if edges[-1] + 1e-12 < t < t_end - 1e-12:  # coinciding breakpoints: one edge
                edges.append(t)
        edges.append(float(t_end))
        self.starts, self.z_starts, times, states = [], [], [], []
        x = np.zeros(self.n)  # at rest on a flat road before the hole
        for a, b in zip(edges[:-1], edges[1:]):
            steps = max(1, math.ceil((b - a) / max_step - 1e-9))
            h = (b - a) / steps
            # displacement at the edge (continuous), velocity of the leg inside
            xi = chuck_hole_inputs(a, speed_kmh, **overrides)
            velocity = chuck_hole_inputs(0.5 * (a + b), speed_kmh, **overrides)[self.m // 2:]
            xi[self.m // 2:] = velocity
            z = np.concatenate([x, xi, velocity, np.zeros(self.m // 2)])
            self.starts.append(a)
            self.z_starts.append(z)
            step = scipy.linalg.expm(self.M * h)
            for k in range(steps):
                times.append(a + k * h)
                states.append(z)
                z = step @ z
            x = z[:self.n]
        times.append(float(t_end))
        states.append(z)  # left limit at t_end
        self.starts = np.array(self.starts)
        self.time, self.z = np.array(times), np.array(states)

    def output(self, row):
        C, D = self.rows[row]
        return self.z[:, :self.n] @ C + self.z[:, self.n:self.n + self.m] @ D

    def output_at(self, row, t):
        """``row`` at one time ``t``, exactly (right-continuous), by one expm."""
        C, D = self.rows[row]
        k = int(np.searchsorted(self.starts, t, side="right")) - 1
        z = scipy.linalg.expm(self.M * (t - self.starts[k])) @ self.z_starts[k]
        return float(z[:self.n] @ C + z[self.n:self.n + self.m] @ D)


#: Most grid points of :func:`chuck_hole_response` (``t_end / max_step``): each is a
#: 30 x 30 product in a Python loop and a stored state, so 5e5 take a few seconds and
#: 120 MB; the default grid has 4000.
MAX_CHUCK_HOLE_POINTS = 5 * 10 ** 5


def chuck_hole_response(config, speed_kmh=40.0, t_end=2.0, *, max_step=5e-4, **overrides):
    """Response of the full car to the right-side chuck hole of section 4.3.

    Exact discretisation (see the module docstring): the grid contains every time a
    wheel enters, bottoms, climbs or leaves the hole, with at most ``max_step``
    between points; within a step the input is exactly linear, so the only error is
    round-off.

    Parameters
    ----------
    config : {"passive", "groundhook", "hybrid", "skyhook"}
        Damper configuration.
    speed_kmh : float
        Vehicle speed, km/h (thesis: 40).
    t_end : float
        End time, s; ``t = 0`` is when the front-right wheel reaches the hole.
    max_step : float, optional
        Largest grid spacing, s (the output sampling, not an accuracy parameter); at
        most :data:`MAX_CHUCK_HOLE_POINTS` steps to ``t_end``.
    **overrides : float
        Parameters replacing Table 4.1's.

    Returns
    -------
    dict of str to ndarray
        ``time`` (s), ``pitch`` (rad, positive nose down), ``roll`` (rad, positive
        lifts the right side), ``seat_acceleration`` (m/s^2, vertical, right front
        seat at ``(xd, -yd)``: the ``passenger_seat_acceleration`` row),
        ``rear_right_suspension`` (m, extension positive) and ``rear_right_tire`` (m,
        unshifted ``x'14``, extension positive).  Values at a breakpoint are right
        limits, the last one (``t_end``) a left limit.

    Examples
    --------
    Entering the hole, the front right drops: the car pitches nose down and rolls to
    the right (negative roll):

    >>> r = chuck_hole_response("passive", t_end=0.1)
    >>> sorted(r)
    ['pitch', 'rear_right_suspension', 'rear_right_tire', 'roll', 'seat_acceleration', 'time']
    >>> bool(r["pitch"][-1] > 0 and r["roll"][-1] < 0)
    True
    """
    solution = _ExactSolution(config, speed_kmh, t_end, max_step, overrides)
    out = {"time": solution.time}
    for key in _CHUCK_HOLE_KEYS:
        out[key] = solution.output(_CHUCK_HOLE_ROWS[key])
    return out


#: peak_table quantities: (chuck-hole key, sign of the extremum; 0 for |.|).
_PEAKS = {
    "pitch": ("pitch", 0),
    "roll": ("roll", 0),
    "seat_acceleration": ("seat_acceleration", 0),
    "rear_right_suspension_rebound": ("rear_right_suspension", 1),
    "rear_right_suspension_jounce": ("rear_right_suspension", -1),
    "rear_right_tire_extension": ("rear_right_tire", 1),
    "rear_right_tire_compression": ("rear_right_tire", -1),
}


def _extremum(solution, row, sign):
    """Largest ``sign * y`` (``|y|`` for sign 0): grid maximum refined by Brent's method
    on the exact solution between the neighbouring grid points."""
    y = solution.output(row)
    signs = (1, -1) if sign == 0 else (sign,)
    best = (-np.inf, 0.0)
    for s in signs:
        i = int(np.argmax(s * y))
        lo, hi = solution.time[max(i - 1, 0)], solution.time[min(i + 1, len(y) - 1)]
        value, when = s * y[i], solution.time[i]
        if hi > lo:
            found = scipy.optimize.minimize_scalar(
                lambda t: -s * solution.output_at(row, t), bounds=(lo, hi), method="bounded",
                options={"xatol": 1e-10})
            if -found.fun > value:
                value, when = -found.fun, float(found.x)
        best = max(best, (float(value), float(when)))
    return best


def peak_table(speed_kmh=40.0, t_end=2.0, configurations=CONFIGURATIONS):
    """Peak chuck-hole responses and their ratios to the passive car (section 4.3).

    Parameters
    ----------
    speed_kmh : float
        Vehicle speed, km/h.
    t_end : float
        End of the simulated interval, s.
    configurations : sequence of str
        Configurations to tabulate; ``"passive"`` is always computed (the reference).

    Returns
    -------
    dict
        ``{"peaks": {config: {quantity: value}}, "ratios": {...}, "times": {...}}``,
        plain floats.  Quantities: ``pitch`` (rad), ``roll`` (rad),
        ``seat_acceleration`` (m/s^2) -- largest absolute values;
        ``rear_right_suspension_rebound`` (largest extension, m) and
        ``rear_right_suspension_jounce`` (largest compression, m, as a positive
        magnitude); ``rear_right_tire_extension`` and ``rear_right_tire_compression``
        likewise.  ``ratios`` divide by the passive value; ``times`` (s) say when each
        peak occurs.  Peaks are refined between grid points on the exact solution.

    Examples
    --------
    >>> table = peak_table(t_end=0.5, configurations=("passive",))
    >>> table["ratios"]["passive"]["pitch"]
    1.0
    """
    configs = list(dict.fromkeys(("passive",) + tuple(configurations)))
    peaks, times = {}, {}
    for config in configs:
        solution = _ExactSolution(config, speed_kmh, t_end, 5e-4, {})
        peaks[config], times[config] = {}, {}
        for quantity, (key, sign) in _PEAKS.items():
            value, when = _extremum(solution, _CHUCK_HOLE_ROWS[key], sign)
            peaks[config][quantity], times[config][quantity] = value, when
    ratios = {c: {q: peaks[c][q] / peaks["passive"][q] for q in _PEAKS} for c in configs}
    keep = [c for c in configs if c in configurations]
    return {part: {c: table[c] for c in keep} for part, table in
            (("peaks", peaks), ("ratios", ratios), ("times", times))}


def seat_acceleration_peak(config, x, y, speed_kmh=40.0, t_end=2.0):
    """Peak |vertical acceleration| (m/s^2) at the body point ``(x, y)`` in the chuck hole.

    The point is ``x`` m forward and ``y`` m to the right of the sprung-mass c.g.
    (the frame of :mod:`generated.full_car`), so its acceleration is
    ``dx1/dt - x dx2/dt + y dx3/dt``; the passenger seat of :func:`chuck_hole_response`
    is ``(xd, -yd) = (-0.32, 0.38)``.  Section 4.3 does not say which seat its
    "right front seat" is in Table 4.1's frame, so the reproduction table gives the
    other readings too.  Refined like :func:`peak_table`.

    Examples
    --------
    >>> a = seat_acceleration_peak("passive", -0.32, 0.38, t_end=1.0)
    >>> b = peak_table(t_end=1.0, configurations=("passive",))["peaks"]["passive"]["seat_acceleration"]
    >>> bool(abs(a / b - 1) < 1e-12)
    True
    """
    solution = _ExactSolution(config, speed_kmh, t_end, 5e-4, {})
    rows = solution.rows
    C = rows["heave_acceleration"][0] - x * rows["pitch_acceleration"][0] + y * rows["roll_acceleration"][0]
    D = rows["heave_acceleration"][1] - x * rows["pitch_acceleration"][1] + y * rows["roll_acceleration"][1]
    solution.rows = {**rows, "seat_at_point": (C, D)}
    return _extremum(solution, "seat_at_point", 0)[0]


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

# One line style, marker and colour per configuration, the same in every figure.
_STYLE = dict(zip(CONFIGURATIONS, figure_style.curve_styles(len(CONFIGURATIONS))))
# Short enough for a 2 in tall panel at 8 pt; the titles say they are amplitudes.
_LABELS = {
    "heave_acceleration": "vertical acceleration (m/s$^2$)",
    "heave_suspension": "heave suspension deflection (m)",
    "heave_tire": "heave tire deflection (m)",
    "pitch_acceleration": "pitch acceleration (rad/s$^2$)",
    "pitch_suspension": "pitch suspension deflection (m)",
    "pitch_tire": "pitch tire deflection (m)",
    "roll_acceleration": "roll acceleration (rad/s$^2$)",
    "roll_suspension": "roll suspension deflection (m)",
    "roll_tire": "roll tire deflection (m)",
}
_PANELS = {motion: tuple(f"{motion}_{kind}" for kind in ("acceleration", "suspension", "tire"))
           for motion in INPUT_SIGNS}


def _frequency_figure(path, title, responses, quantities, labels=None):
    """Three log-log panels (a)-(c): amplitude vs frequency, one line per configuration."""
    omega = np.geomspace(*OMEGA_RANGE, 1000)
    figure, axes = figure_style.figure(1, 3, figure_style.TEXT_WIDTH, 2.7)
    curves = {config: responses(config, omega) for config in CONFIGURATIONS}
    for letter, ax, quantity in zip("abc", axes[0], quantities):
        for config in CONFIGURATIONS:
            ax.loglog(omega, np.abs(curves[config][quantity]), label=config, **_STYLE[config])
        ax.set_xlabel("frequency (rad/s)")
        ax.set_ylabel((labels or _LABELS)[quantity])
        ax.set_title(f"({letter})")
        ax.set_xlim(*OMEGA_RANGE)
        ax.grid(True, which="both", alpha=0.3)
    figure.legend(*axes[0, 0].get_legend_handles_labels(), loc="outside lower center", ncols=4)
    figure.suptitle(f"{title[:1].upper()}{title[1:]}: amplitudes")
    figure_style.save(figure, path)
    return figure


def _fig_4_2(path):
    def responses(config, omega):
        return quarter_car_response(config, omega)
    labels = {"heave_acceleration": "sprung-mass acceleration (m/s$^2$)",
              "heave_suspension": "4 x suspension deflection (m)",
              "heave_tire": "4 x tire deflection (m)"}
    return _frequency_figure(path, "heave response to a 1 m/s heave input, quarter-car "
                      "approximation (configuration B)", responses, _PANELS["heave"], labels)


def _full_car_frequency(path, title, input_name, motion):
    def responses(config, omega):
        return complex_response(config, input_name, omega)
    return _frequency_figure(path, title, responses, _PANELS[motion])


def _fig_4_8(path):
    figure, axes = figure_style.figure(1, 2, figure_style.TEXT_WIDTH, 2.6)
    profile_ax, wheels_ax = axes[0]
    distance = np.linspace(-0.5, 2.8, 661)
    profile_ax.plot(distance, chuck_hole_profile(distance), color="black")
    profile_ax.set_xlabel("distance from the leading edge of the hole (m)")
    profile_ax.set_ylabel("road height (m)")
    profile_ax.set_title("(a) chuck-hole profile")
    profile_ax.set_ylim(-0.07, 0.02)
    profile_ax.grid(True, alpha=0.3)
    t = np.linspace(0.0, 0.6, 1201)
    xi = chuck_hole_inputs(t)
    front, rear = figure_style.curve_styles(2)
    wheels_ax.plot(t, xi[:, _FRONT_RIGHT], label="front-right wheel (corner 4)", **{**front, "marker": ""})
    wheels_ax.plot(t, xi[:, _REAR_RIGHT], label="rear-right wheel (corner 3)", **{**rear, "marker": ""})
    timings = chuck_hole_timings()
    for key, side in (("front_leaves", "right"), ("rear_enters", "left")):
        wheels_ax.axvline(timings[key], color="gray", linewidth=0.6)
        pad = -0.005 if side == "right" else 0.005
        wheels_ax.annotate(f"{key.replace('_', ' ')}\n{timings[key]:.3f} s",
                           (timings[key] + pad, 0.005), ha=side)
    wheels_ax.set_xlabel("time (s)")
    wheels_ax.set_ylabel("road displacement input (m)")
    wheels_ax.set_title("(b) inputs at 40 km/h")
    wheels_ax.set_ylim(-0.07, 0.02)
    wheels_ax.grid(True, alpha=0.3)
    wheels_ax.legend(loc="lower right")
    figure.suptitle("Road profile of the chuck hole (right side only)")
    figure_style.save(figure, path)
    return figure


def _time_figure(path, title, key, ylabel, responses):
    figure, axes = figure_style.figure(1, 1, figure_style.COLUMN_WIDTH, 2.7)
    ax = axes[0, 0]
    for config in CONFIGURATIONS:
        r = responses[config]
        # markers would hide the oscillations of a time history: line styles and colours only
        ax.plot(r["time"], r[key], label=config, **{**_STYLE[config], "marker": ""})
    ax.axhline(0.0, color="gray", linewidth=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0.0, r["time"][-1])
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title(f"{title[:1].upper()}{title[1:]}")
    figure_style.save(figure, path)
    return figure


_TIME_FIGURES = {
    "fig-4.9": ("pitch response to the chuck hole (40 km/h)", "pitch",
                "pitch angle (rad, nose down positive)"),
    "fig-4.10": ("roll response to the chuck hole (40 km/h)", "roll",
                 "roll angle (rad, right side up positive)"),
    "fig-4.11": ("vertical acceleration at the right front (passenger) seat",
                 "seat_acceleration", "vertical acceleration (m/s$^2$)"),
    "fig-4.12": ("deflection of the right rear suspension", "rear_right_suspension",
                 "suspension deflection (m, extension positive)"),
    "fig-4.13": ("deflection of the right rear tire", "rear_right_tire",
                 "tire deflection (m, extension positive)"),
}


def _chuck_hole_figure(name, path):
    title, key, ylabel = _TIME_FIGURES[name]
    responses = {config: chuck_hole_response(config) for config in CONFIGURATIONS}
    return _time_figure(path, title, key, ylabel, responses)


def figures():
    """Figure name -> builder taking the output path (a ``.png``, the ``.pdf`` beside it)
    and returning the Figure, Figs 4.2-4.13.

    Frequency figures (4.2-4.7) are log-log amplitude vs frequency in rad/s over
    0.1-200 rad/s, three panels (acceleration, suspension, tire deflection); 4.8 is
    the road profile; 4.9-4.13 are the chuck-hole time histories.  One line per
    configuration.

    Examples
    --------
    >>> list(figures())[:3], len(figures())
    (['fig-4.2', 'fig-4.3', 'fig-4.4'], 12)
    """
    builders = {
        "fig-4.2": _fig_4_2,
        "fig-4.3": partial(_full_car_frequency, title="heave response to a 1 m/s "
                           "heave input at each corner", input_name="heave", motion="heave"),
        "fig-4.4": partial(_full_car_frequency, title="pitch response to a 1 m/s "
                           "pitch input at each corner", input_name="pitch", motion="pitch"),
        "fig-4.5": partial(_full_car_frequency, title="roll response to a 1 m/s "
                           "roll input at each corner", input_name="roll", motion="roll"),
        "fig-4.6": partial(_full_car_frequency, title="pitch response to a 1 m/s "
                           "heave input at each corner", input_name="heave", motion="pitch"),
        "fig-4.7": partial(_full_car_frequency, title="heave response to a 1 m/s "
                           "pitch input at each corner", input_name="pitch", motion="heave"),
        "fig-4.8": _fig_4_8,
    }
    for name in _TIME_FIGURES:
        builders[name] = partial(_chuck_hole_figure, name)
    return figure_style.builders(builders)
