"""Full-car (7 DOF) ride model of thesis chapter 4: element forces -> equations of
motion -> the 14-state model ``dx/dt = A x + L xi`` of (4.5), compared with what the
thesis printed in Appendix 2 (force balances) and Appendix 3 (A and L).

The physics, written once
-------------------------
One rigid sprung body (mass ``ms``, pitch inertia ``Iyy``, roll inertia ``Ixx``) free to
heave ``z`` (m), pitch ``theta`` (rad) and roll ``phi`` (rad), all small; four unsprung
masses ``mu_i`` moving vertically (``z_u_i``, m); four road points (``x_xi_i``, m).
Corners ``i``: 1 front-left, 2 rear-left, 3 rear-right, 4 front-right (Table 4.2).  At
each corner (section 4.1, Figure 4.1, the passive representation of section 2.4):

* suspension spring ``ks_i`` and off-state damper ``coff_i``: body corner <-> wheel;
* skyhook damper ``alpha (con_i - coff_i)``: body corner <-> inertial frame;
* groundhook damper ``(1 - alpha)(con_i - coff_i)``: wheel <-> inertial frame;
* tire spring ``ku_i`` and tire damper ``cu_i``: wheel <-> road (``cu_i = 0`` in
  Table 4.1; Appendix 3 carries it, so it is kept as a symbol).

The front and rear anti-roll bars are torsional springs ``kf``, ``kr`` (N m/rad) twisted
by the difference of the left and right suspension deflections of their axle divided by
the track, ``(x_left - x_right) / t``: their torque ``k (x_left - x_right) / t`` acts on
the body as a roll moment and on the wheels as the couple ``+-k (x_left - x_right)/t^2``
(Appendix 2, (A2.3) and (A2.8)-(A2.11)).  Displacements are measured from static
equilibrium, so gravity and the static spring forces cancel.

Special cases are substitutions into this one model (:func:`configuration`): passive
``coff_i = con_i = cs_i``; skyhook ``alpha = 1``; groundhook ``alpha = 0``; hybrid keeps
``alpha`` (``alpha = 0.5`` in section 4.2).

Sign conventions (those of Appendix 3)
--------------------------------------
Heave ``z`` is positive up.  A body-fixed point ``(x, y)`` -- ``x`` forward, ``y`` to
the right of the c.g., metres -- moves up by ``z - x theta + y phi``.  So positive
pitch lowers the front (nose down) and positive roll raises the right side.  Corner
coordinates: ``(lf, -tf/2)``, ``(-lr, -tr/2)``, ``(-lr, tr/2)``, ``(lf, tf/2)``.  This is
what Appendix 3 rows 4-7 print (``a0402 = -lf``, ``a0403 = -tf/2``, ``a0502 = lr`` ...),
and rows 1-3 and 8-11 of Appendix 3 are the transposes that virtual work demands of that
kinematics, so Appendix 3 fixes one convention consistently.  (It is the SAE J670 frame,
x forward, y right, z down, with heave, pitch and roll all three reversed; equivalently
ISO 8855 with roll reversed.)  Pitch moments are about the lateral axis through the c.g.,
``M_theta = sum(-x_i F_i)``; roll moments about the longitudinal axis,
``M_phi = sum(y_i F_i)``, for upward forces ``F_i`` on the body at ``(x_i, y_i)``.

Suspension deflection ``x4..x7`` = body corner height minus wheel height (extension
positive); tire deflection ``x'12..x'15`` = wheel height minus road height
(``dx'12/dt = x8 - v_xi1``, text after (A2.14)).

Driver seat: Table 4.1 gives ``xd = -0.32 m``, ``yd = -0.38 m`` with no axes stated.  In
the coordinates above they put the driver 0.32 m behind the c.g., 1.33 m behind the front
axle (reading x as rearward would seat the driver only 0.69 m behind the front axle), and
on the left, the driver's side of a left-hand-drive car, which section 4.3 implies by
calling the right front seat the passenger seat.  The seat moves up by
``z - xd theta + yd phi``; the passenger seat is the mirror point ``(xd, -yd)``.

What (4.1) assumes
------------------
With the tire deflections as states, a 15-state model follows from the force balances
(:func:`state_matrices_15`).  Its corner heights are ``road + tire + suspension`` at each
corner, four numbers for a body with three coordinates.  A rigid body fixes the
combination (the "warp" of the four corners)

    W = (z_c1 - z_c4) / tf - (z_c2 - z_c3) / tr = 0,

because both front and rear cross-slopes equal ``-phi`` (:func:`corner_warp`).  Solving
``W = 0`` for ``x'15`` and writing ``x'12..x'14`` through the shifts (4.2)-(4.4) gives
(4.1) exactly (:func:`front_right_tire_deflection` derives it).  So (4.1) is not an
approximation.  It holds exactly when (i) the sprung mass is rigid (no torsional
compliance of the body between the axles), (ii) the two corners of each axle share one
longitudinal position and one height on the body and are ``tf`` (``tr``) apart, (iii) the
spring, wheel and tire of each corner act along one vertical line, so that corner height
= road + tire + suspension deflection, and (iv) all displacements and deflections are
measured from one static reference in which ``W = 0``.  The road itself may warp
freely, and the c.g. need not lie midway between the corners.  (4.1) needs no small-angle
approximation of its own -- heights of body-fixed points are affine in their body
coordinates for any rotation -- the small angles enter the equations of motion.  In the
15-state model ``W`` is a conserved quantity (a zero eigenvalue the road cannot excite);
(4.1) selects ``W = 0`` and the 14 states remain.  The eliminated model also relies on the displacement inputs
being the integrals of the velocity inputs, ``v_xi_i = d x_xi_i / dt`` (section 4.1),
because ``x12..x14`` are shifted by road displacements while their rates use velocities.

Public API
----------
``symbols()``, ``table_4_1()``, ``configuration()``, ``equations_of_motion()``,
``state_matrices_15()``, ``corner_warp()``, ``road_twist()``,
``front_right_tire_deflection()``, ``state_matrices()``, ``state_equations()``,
``state_matrices_from_equations()``, ``output_maps()``, ``body_point_acceleration()``,
``numeric_state_matrices()``, ``printed_appendix3()``, ``printed_appendix2()``,
``discrepancies()``.
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import sympy as sp

PRINTED = Path(__file__).parent / "printed"

CORNERS = (1, 2, 3, 4)
#: Table 4.2 corner names.
CORNER_NAMES = {1: "front_left", 2: "rear_left", 3: "rear_right", 4: "front_right"}

# --------------------------------------------------------------------------------------
# Symbols (Table 4.1, Table 4.2), SI units
# --------------------------------------------------------------------------------------


def _corner_symbols(prefix: str, **assumptions) -> dict[int, sp.Symbol]:
    return {i: sp.Symbol(f"{prefix}{i}", **assumptions) for i in CORNERS}


ms = sp.Symbol("ms", positive=True)  # sprung mass, kg
Ixx = sp.Symbol("Ixx", positive=True)  # roll moment of inertia, kg m^2
Iyy = sp.Symbol("Iyy", positive=True)  # pitch moment of inertia, kg m^2
mu = _corner_symbols("mu", positive=True)  # unsprung masses, kg
ks = _corner_symbols("ks", positive=True)  # suspension stiffnesses, N/m
ku = _corner_symbols("ku", positive=True)  # tire stiffnesses, N/m
cu = _corner_symbols("cu", nonnegative=True)  # tire damping, N s/m (0 in the thesis)
coff = _corner_symbols("coff", positive=True)  # off-state damping, N s/m
con = _corner_symbols("con", positive=True)  # on-state damping, N s/m
cs = _corner_symbols("cs", positive=True)  # passive damping, N s/m
# Anti-roll stiffnesses are nonnegative, not positive: Table 4.1 has KR = 0.
kf = sp.Symbol("kf", nonnegative=True)  # front auxiliary roll stiffness, N m/rad
kr = sp.Symbol("kr", nonnegative=True)  # rear auxiliary roll stiffness, N m/rad
tf = sp.Symbol("tf", positive=True)  # front track, m
tr = sp.Symbol("tr", positive=True)  # rear track, m
lf = sp.Symbol("lf", positive=True)  # c.g. to front axle, m
lr = sp.Symbol("lr", positive=True)  # rear axle to c.g., m
xd = sp.Symbol("xd", real=True)  # driver seat, forward of the c.g., m (signed)
yd = sp.Symbol("yd", real=True)  # driver seat, right of the c.g., m (signed)
alpha = sp.Symbol("alpha", nonnegative=True)  # skyhook share of the hooked damping

#: Every parameter of A and L, in a fixed order (used by the numeric evaluator).
PARAMETERS = (
    (ms, Ixx, Iyy)
    + tuple(mu.values()) + tuple(ks.values()) + tuple(ku.values()) + tuple(cu.values())
    + tuple(coff.values()) + tuple(con.values())
    + (kf, kr, tf, tr, lf, lr, alpha)
)

# Table 4.2 states x1..x14 (x12..x14 shifted by (4.2)-(4.4)) and x'12..x'15 (unshifted).
STATES = sp.symbols("x1:15", real=True)
TIRE_DEFLECTION = {i: sp.Symbol(f"xp{11 + i}", real=True) for i in CORNERS}  # x'12..x'15
#: States of the 15-state model: x1..x11, x'12..x'15.
STATES_15 = STATES[:11] + tuple(TIRE_DEFLECTION.values())
#: Rates dx1/dt..dx14/dt, as they appear in the force balances of Appendix 2.
XDOT = sp.symbols("xdot1:15", real=True)
SUSPENSION_DEFLECTION = {i: STATES[2 + i] for i in CORNERS}  # x4..x7, m
WHEEL_VELOCITY = {i: STATES[6 + i] for i in CORNERS}  # x8..x11, m/s

# (4.5): xi = [x_xi1..x_xi4, v_xi1..v_xi4], road displacements (m) then velocities (m/s).
ROAD_DISPLACEMENT = _corner_symbols("x_xi", real=True)
ROAD_VELOCITY = _corner_symbols("v_xi", real=True)
INPUTS = tuple(ROAD_DISPLACEMENT.values()) + tuple(ROAD_VELOCITY.values())

# Absolute coordinates of the 7 DOF and their rates.
z, theta, phi = sp.symbols("z theta phi", real=True)
v_z, omega_theta, omega_phi = sp.symbols("v_z omega_theta omega_phi", real=True)
WHEEL_HEIGHT = _corner_symbols("z_u", real=True)
WHEEL_RATE = _corner_symbols("v_u", real=True)
COORDINATES = (z, theta, phi) + tuple(WHEEL_HEIGHT.values())
VELOCITIES = (v_z, omega_theta, omega_phi) + tuple(WHEEL_RATE.values())

#: Table 4.2 descriptions of x1..x14 (x12..x14 after the shifts (4.2)-(4.4)).
STATE_DESCRIPTIONS = (
    "velocity of the sprung mass, m/s",
    "pitch angular velocity, rad/s",
    "roll angular velocity, rad/s",
    "suspension deflection, front-left, m",
    "suspension deflection, rear-left, m",
    "suspension deflection, rear-right, m",
    "suspension deflection, front-right, m",
    "vertical velocity of the front-left unsprung mass, m/s",
    "vertical velocity of the rear-left unsprung mass, m/s",
    "vertical velocity of the rear-right unsprung mass, m/s",
    "vertical velocity of the front-right unsprung mass, m/s",
    "front-left tire deflection shifted by (4.2), m",
    "rear-left tire deflection shifted by (4.3), m",
    "rear-right tire deflection shifted by (4.4), m",
)


def symbols() -> SimpleNamespace:
    """All symbols of the full-car model.

    Returns
    -------
    types.SimpleNamespace
        Scalars ``ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr, xd, yd, alpha`` and per corner
        ``mu1..mu4, ks1..ks4, ku1..ku4, cu1..cu4, coff1..coff4, con1..con4, cs1..cs4``
        (also as dicts ``mu, ks, ...`` keyed by corner 1..4); ``states`` (x1..x14),
        ``states_15`` (x1..x11, x'12..x'15 named ``xp12..xp15``), ``inputs``
        (``x_xi1..x_xi4, v_xi1..v_xi4``), ``coordinates`` (``z, theta, phi,
        z_u1..z_u4``), ``velocities`` and ``parameters`` (the symbols of A and L).

    Examples
    --------
    >>> sym = symbols()
    >>> sym.ks1.is_positive, sym.cu1.is_nonnegative, sym.states[11]
    (True, True, x12)
    """
    ns = SimpleNamespace(
        ms=ms, Ixx=Ixx, Iyy=Iyy, kf=kf, kr=kr, tf=tf, tr=tr, lf=lf, lr=lr, xd=xd, yd=yd,
        alpha=alpha, mu=mu, ks=ks, ku=ku, cu=cu, coff=coff, con=con, cs=cs,
        z=z, theta=theta, phi=phi, states=STATES, states_15=STATES_15, inputs=INPUTS,
        coordinates=COORDINATES, velocities=VELOCITIES, parameters=PARAMETERS,
        road_displacement=ROAD_DISPLACEMENT, road_velocity=ROAD_VELOCITY,
        tire_deflection=TIRE_DEFLECTION,
    )
    for group in (mu, ks, ku, cu, coff, con, cs):
        for symbol in group.values():
            setattr(ns, symbol.name, symbol)
    for symbol in STATES + INPUTS + tuple(TIRE_DEFLECTION.values()):
        setattr(ns, symbol.name, symbol)
    return ns


def table_4_1() -> dict[str, float]:
    """Numerical values of Table 4.1 and section 4.1, SI units, keyed by symbol name.

    Passive damping ``cs`` is 1290 N s/m front and 1620 N s/m rear (section 4.1); the
    semiactive dampers are ``coff = 0.2 cs`` and ``con = 2.2 cs`` (258/324 and
    2838/3564 N s/m as Table 4.1 prints).  Tire damping is 0 (section 4.1).  ``alpha``
    is not a Table 4.1 parameter: see :func:`configuration`.

    Examples
    --------
    >>> table_4_1()["con2"]
    3564.0
    """
    front, rear = (1, 4), (2, 3)
    values = {"ms": 1460.0, "Ixx": 460.0, "Iyy": 2460.0, "kf": 19200.0, "kr": 0.0,
              "tf": 1.522, "tr": 1.51, "lf": 1.011, "lr": 1.803, "xd": -0.32, "yd": -0.38}
    for corners, unsprung, spring, passive in ((front, 40.0, 19960.0, 1290.0),
                                               (rear, 35.5, 17500.0, 1620.0)):
        for i in corners:
            values[f"mu{i}"] = unsprung
            values[f"ks{i}"] = spring
            values[f"ku{i}"] = 175500.0
            values[f"cu{i}"] = 0.0
            values[f"cs{i}"] = passive
            values[f"coff{i}"] = round(0.2 * passive, 10)
            values[f"con{i}"] = round(2.2 * passive, 10)
    return values


#: The four damper configurations of chapter 4 and the alpha each fixes.
CONFIGURATIONS = ("passive", "skyhook", "groundhook", "hybrid")
HYBRID_ALPHA = 0.5  # section 4.2


def configuration(name: str) -> dict[sp.Symbol, sp.Expr]:
    """Substitution that turns the general (hybrid) model into configuration ``name``.

    Parameters
    ----------
    name : {"passive", "skyhook", "groundhook", "hybrid"}
        passive: ``coff_i = con_i = cs_i`` (the hooked dampers vanish, Appendix 3
        preamble); skyhook: ``alpha = 1``; groundhook: ``alpha = 0``; hybrid: nothing
        (``alpha`` stays a symbol).

    Returns
    -------
    dict
        SymPy substitution.
    """
    if name == "passive":
        return {**{coff[i]: cs[i] for i in CORNERS}, **{con[i]: cs[i] for i in CORNERS}}
    if name == "skyhook":
        return {alpha: sp.Integer(1)}
    if name == "groundhook":
        return {alpha: sp.Integer(0)}
    if name == "hybrid":
        return {}
    raise ValueError(f"unknown configuration {name!r}; expected one of {CONFIGURATIONS}")


# --------------------------------------------------------------------------------------
# Geometry and elements
# --------------------------------------------------------------------------------------

#: Corner coordinates relative to the c.g.: x forward, y right (m), Table 4.1.
CORNER_X = {1: lf, 2: -lr, 3: -lr, 4: lf}
CORNER_Y = {1: -tf / 2, 2: -tr / 2, 3: tr / 2, 4: tf / 2}
#: Axles: (left corner, right corner, track, anti-roll stiffness).
AXLES = {"front": (1, 4, tf, kf), "rear": (2, 3, tr, kr)}


def body_point_height(x: sp.Expr, y: sp.Expr) -> sp.Expr:
    """Upward displacement (m) of the body point ``x`` forward, ``y`` right of the c.g.:
    ``z - x theta + y phi`` (small angles; the convention of Appendix 3 rows 4-7)."""
    return z - x * theta + y * phi


def body_point_velocity(x: sp.Expr, y: sp.Expr) -> sp.Expr:
    """Upward velocity (m/s) of the body point ``(x, y)``, rate of
    :func:`body_point_height`."""
    return v_z - x * omega_theta + y * omega_phi


INERTIAL = "inertial"


def body_corner(i: int) -> str:
    """Body point above corner ``i``, at ``(CORNER_X[i], CORNER_Y[i])``."""
    return f"body corner {i}"


def wheel(i: int) -> str:
    """Unsprung mass ``i``."""
    return f"wheel {i}"


def road(i: int) -> str:
    """Road point under tire ``i``, height ``x_xi_i``."""
    return f"road {i}"


POINTS = tuple(p(i) for p in (body_corner, wheel, road) for i in CORNERS) + (INERTIAL,)
# Heights and upward velocities of the points, to be mapped onto coordinates or states.
_height = {p: sp.Symbol(f"h[{p}]", real=True) for p in POINTS}
_rate = {p: sp.Symbol(f"hdot[{p}]", real=True) for p in POINTS}


@dataclass(frozen=True)
class Element:
    """A linear spring (``kind="spring"``) or damper (``kind="damper"``) whose stretch is
    ``sum(weight * height(point))`` (its rate, for a damper).  It stores
    ``coefficient * stretch^2 / 2`` (potential or Rayleigh dissipation), so the upward
    force on a point is ``-coefficient * stretch * weight``."""

    name: str
    kind: str
    coefficient: sp.Expr
    weights: tuple[tuple[str, sp.Expr], ...]

    def stretch(self) -> sp.Expr:
        coordinate = _height if self.kind == "spring" else _rate
        return sum((w * coordinate[p] for p, w in self.weights), sp.Integer(0))

    def force_on(self, point: str) -> sp.Expr:
        """Upward force (N) this element exerts on ``point``."""
        weight = dict(self.weights).get(point, sp.Integer(0))
        return -self.coefficient * self.stretch() * weight


def _link(name: str, kind: str, coefficient: sp.Expr, a: str, b: str) -> Element:
    """Two-point element; stretch = height(a) - height(b)."""
    return Element(name, kind, coefficient, ((a, sp.Integer(1)), (b, sp.Integer(-1))))


def _anti_roll_bar(axle: str) -> Element:
    """Torsional spring twisted by ``(x_left - x_right) / track`` (rad), the suspension
    deflections of the axle's corners (section 4.1, (A2.3), (A2.8)-(A2.11))."""
    left, right, track, stiffness = AXLES[axle]
    weights = ((body_corner(left), 1 / track), (wheel(left), -1 / track),
               (body_corner(right), -1 / track), (wheel(right), 1 / track))
    return Element(f"{axle} anti-roll bar", "spring", stiffness, weights)


def elements() -> tuple[Element, ...]:
    """The springs and dampers of Figure 4.1 with the passive representation of the
    semiactive dampers (section 4.1)."""
    out = []
    for i in CORNERS:
        body, wheel_i, road_i = body_corner(i), wheel(i), road(i)
        hooked = con[i] - coff[i]
        out += [
            _link(f"suspension spring {i}", "spring", ks[i], body, wheel_i),
            _link(f"off-state damper {i}", "damper", coff[i], body, wheel_i),
            _link(f"skyhook damper {i}", "damper", alpha * hooked, body, INERTIAL),
            _link(f"groundhook damper {i}", "damper", (1 - alpha) * hooked, wheel_i,
                  INERTIAL),
            _link(f"tire spring {i}", "spring", ku[i], wheel_i, road_i),
            _link(f"tire damper {i}", "damper", cu[i], wheel_i, road_i),
        ]
    out += [_anti_roll_bar("front"), _anti_roll_bar("rear")]
    return tuple(out)


def point_forces() -> dict[str, sp.Expr]:
    """Sum of element forces (N, upward) on each body corner and wheel, in terms of the
    point heights and rates."""
    all_elements = elements()
    return {p: sp.expand(sum(e.force_on(p) for e in all_elements))
            for p in POINTS if not p.startswith("road") and p != INERTIAL}


def _body_loads(forces: dict[str, sp.Expr]) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Heave force (N), pitch moment and roll moment about the c.g. (N m) of the corner
    forces: ``sum F``, ``sum -x F``, ``sum y F`` (virtual work of z - x theta + y phi)."""
    corner = [forces[body_corner(i)] for i in CORNERS]
    heave = sum(corner)
    pitch = sum(-CORNER_X[i] * f for i, f in zip(CORNERS, corner))
    roll = sum(CORNER_Y[i] * f for i, f in zip(CORNERS, corner))
    return heave, pitch, roll


# --------------------------------------------------------------------------------------
# Equations of motion in absolute coordinates
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EquationsOfMotion:
    """``inertia[k] * d(velocities[k])/dt = forces[k]`` for the 7 DOF, with
    ``d(coordinates[k])/dt = velocities[k]``.

    coordinates: ``z`` (m), ``theta``, ``phi`` (rad), ``z_u1..z_u4`` (m); forces: heave
    force (N), pitch and roll moments about the c.g. (N m), wheel forces (N), in the
    coordinates, velocities and road inputs ``x_xi_i``, ``v_xi_i``.
    """

    coordinates: tuple[sp.Symbol, ...]
    velocities: tuple[sp.Symbol, ...]
    inertia: tuple[sp.Expr, ...]
    forces: tuple[sp.Expr, ...]

    def equations(self) -> list[sp.Eq]:
        """The seven balances as ``Eq(inertia * acceleration, force)``; accelerations are
        ``Derivative(velocity, t)``."""
        t = sp.Symbol("t", real=True)
        return [sp.Eq(m * sp.Derivative(v, t), f)
                for m, v, f in zip(self.inertia, self.velocities, self.forces)]

    def second_order_form(self) -> tuple[sp.Matrix, ...]:
        """``M q'' + C q' + K q = K_xi x_xi + C_xi v_xi``: returns ``(M, C, K, K_xi,
        C_xi)``, 7x7 and 7x4."""
        f = sp.Matrix(self.forces)
        q, u = sp.Matrix(self.coordinates), sp.Matrix(self.velocities)
        x_xi = sp.Matrix(list(ROAD_DISPLACEMENT.values()))
        v_xi = sp.Matrix(list(ROAD_VELOCITY.values()))
        return (sp.diag(*self.inertia), -f.jacobian(u), -f.jacobian(q),
                f.jacobian(x_xi), f.jacobian(v_xi))


def _absolute_kinematics() -> dict[sp.Symbol, sp.Expr]:
    out = {}
    for i in CORNERS:
        out[_height[body_corner(i)]] = body_point_height(CORNER_X[i], CORNER_Y[i])
        out[_rate[body_corner(i)]] = body_point_velocity(CORNER_X[i], CORNER_Y[i])
        out[_height[wheel(i)]], out[_rate[wheel(i)]] = WHEEL_HEIGHT[i], WHEEL_RATE[i]
        out[_height[road(i)]], out[_rate[road(i)]] = ROAD_DISPLACEMENT[i], ROAD_VELOCITY[i]
    out[_height[INERTIAL]] = out[_rate[INERTIAL]] = sp.Integer(0)
    return out


@functools.lru_cache(maxsize=None)
def equations_of_motion() -> EquationsOfMotion:
    """Newton-Euler balances of the sprung body (heave, pitch, roll about the c.g.) and
    the four wheels, from the element forces (section 4.1; Appendix 2 (A2.1)-(A2.3) and
    (A2.8)-(A2.11) before the change to states).

    Returns
    -------
    EquationsOfMotion

    Examples
    --------
    >>> eom = equations_of_motion()
    >>> eom.forces[0].coeff(symbols().z)  # heave stiffness, N/m
    -ks1 - ks2 - ks3 - ks4
    """
    forces = {p: f.subs(_absolute_kinematics()) for p, f in point_forces().items()}
    heave, pitch, roll = _body_loads(forces)
    wheels = [forces[wheel(i)] for i in CORNERS]
    return EquationsOfMotion(
        coordinates=COORDINATES, velocities=VELOCITIES,
        inertia=(ms, Iyy, Ixx) + tuple(mu[i] for i in CORNERS),
        forces=tuple(sp.expand(f) for f in (heave, pitch, roll, *wheels)),
    )


# --------------------------------------------------------------------------------------
# State space: 15 states, then the elimination (4.1)-(4.4) to Table 4.2's 14
# --------------------------------------------------------------------------------------


def _linear_form(rhs: list[sp.Expr], states, inputs) -> tuple[sp.Matrix, sp.Matrix]:
    """Jacobians of ``rhs`` in ``states`` and ``inputs``, checking there is no rest."""
    rhs = sp.Matrix([sp.expand(r) for r in rhs])
    A = rhs.jacobian(list(states))
    L = rhs.jacobian(list(inputs))
    rest = sp.expand(rhs - A * sp.Matrix(states) - L * sp.Matrix(inputs))
    if rest != sp.zeros(*rest.shape):
        raise RuntimeError("state equations are not linear in the states and inputs")
    # immutable, because the results are cached and shared
    return (sp.ImmutableMatrix(A.applyfunc(sp.factor_terms)),
            sp.ImmutableMatrix(L.applyfunc(sp.factor_terms)))


@functools.lru_cache(maxsize=None)
def state_matrices_15() -> tuple[sp.Matrix, sp.Matrix]:
    """The 15-state model of section 4.1 before the elimination: states
    ``x1..x11, x'12..x'15`` (Table 4.2, tire deflections unshifted), inputs (4.5).

    Each corner height is written as road + tire + suspension deflection, independently
    of the other corners, so this model does not know the body is rigid; the warp
    :func:`corner_warp` is its conserved quantity.

    Returns
    -------
    (A15, L15) : sympy.Matrix, 15x15 and 15x8
    """
    heights, rates = {}, {}
    for i in CORNERS:
        tire_top = ROAD_DISPLACEMENT[i] + TIRE_DEFLECTION[i]
        heights[_height[wheel(i)]] = tire_top
        heights[_height[body_corner(i)]] = tire_top + SUSPENSION_DEFLECTION[i]
        heights[_height[road(i)]] = ROAD_DISPLACEMENT[i]
        rates[_rate[body_corner(i)]] = (STATES[0] - CORNER_X[i] * STATES[1]
                                        + CORNER_Y[i] * STATES[2])
        rates[_rate[wheel(i)]] = WHEEL_VELOCITY[i]
        rates[_rate[road(i)]] = ROAD_VELOCITY[i]
    heights[_height[INERTIAL]] = rates[_rate[INERTIAL]] = sp.Integer(0)
    forces = {p: sp.expand(f.subs(heights).subs(rates)) for p, f in point_forces().items()}
    heave, pitch, roll = _body_loads(forces)
    rhs = [heave / ms, pitch / Iyy, roll / Ixx]
    rhs += [rates[_rate[body_corner(i)]] - WHEEL_VELOCITY[i] for i in CORNERS]
    rhs += [forces[wheel(i)] / mu[i] for i in CORNERS]
    rhs += [WHEEL_VELOCITY[i] - ROAD_VELOCITY[i] for i in CORNERS]
    A15, L15 = _linear_form(rhs, STATES_15, INPUTS)
    # every force depends on stretches only, so road displacements must drop out
    if L15[:, :4] != sp.zeros(15, 4):
        raise RuntimeError("road displacement left in the 15-state force balances")
    return A15, L15


def corner_warp(rigid: bool = False) -> sp.Expr:
    """Warp of the four body-corner heights, ``(z_c1 - z_c4)/tf - (z_c2 - z_c3)/tr``
    (rad).

    Parameters
    ----------
    rigid : bool
        False: corner heights as the 15-state model sees them,
        ``z_ci = x_xi_i + x'_(11+i) + x_(3+i)``; True: as a rigid body moves them,
        ``z - x_i theta + y_i phi`` (then the warp is identically 0).
    """
    if rigid:
        h = {i: body_point_height(CORNER_X[i], CORNER_Y[i]) for i in CORNERS}
    else:
        h = {i: ROAD_DISPLACEMENT[i] + TIRE_DEFLECTION[i] + SUSPENSION_DEFLECTION[i]
             for i in CORNERS}
    return sp.simplify((h[1] - h[4]) / tf - (h[2] - h[3]) / tr)


def road_twist(velocity: bool = False) -> sp.Expr:
    """Road twist ``(x_xi1 - x_xi4)/tf - (x_xi2 - x_xi3)/tr`` (rad), front minus rear
    cross-slope, the bracket of (4.1)-(4.4); its rate (rad/s) with ``velocity=True``."""
    road_ = ROAD_VELOCITY if velocity else ROAD_DISPLACEMENT
    return (road_[1] - road_[4]) / tf - (road_[2] - road_[3]) / tr


def tire_deflection_shifts() -> dict[sp.Symbol, sp.Expr]:
    """The change of variables (4.2)-(4.4), solved for the unshifted deflections:
    ``x'12 = x12 - tf/4 D``, ``x'13 = x13 + tr/4 D``, ``x'14 = x14 - tr/4 D`` with
    ``D`` the :func:`road_twist` (m)."""
    twist = road_twist()
    return {TIRE_DEFLECTION[1]: STATES[11] - tf / 4 * twist,
            TIRE_DEFLECTION[2]: STATES[12] + tr / 4 * twist,
            TIRE_DEFLECTION[3]: STATES[13] - tr / 4 * twist}


@functools.lru_cache(maxsize=None)
def front_right_tire_deflection() -> sp.Expr:
    """``x'15`` (m) in the 14 states and the road displacements, derived from the rigid
    body: the four corner heights ``z - x_i theta + y_i phi`` must equal
    road + tire + suspension deflection; the three body coordinates are eliminated.
    The result is (4.1) (see the module docstring for what it assumes).

    Examples
    --------
    >>> sym = symbols()
    >>> sp.expand(front_right_tire_deflection()).coeff(sym.x13)
    -tf/tr
    """
    x_fr = TIRE_DEFLECTION[4]
    conditions = [body_point_height(CORNER_X[i], CORNER_Y[i])
                  - (ROAD_DISPLACEMENT[i] + TIRE_DEFLECTION[i] + SUSPENSION_DEFLECTION[i])
                  for i in CORNERS]
    (solution,) = sp.linsolve([c.subs(tire_deflection_shifts()) for c in conditions],
                              [z, theta, phi, x_fr])
    return sp.expand(solution[3])


@functools.lru_cache(maxsize=None)
def state_matrices() -> tuple[sp.Matrix, sp.Matrix]:
    """System matrix A (14x14) and disturbance matrix L (14x8) of (4.5), Table 4.2
    state order, hybrid configuration (Appendix 3).

    From :func:`state_matrices_15`: substitute ``x'12..x'14`` by the shifted states
    (4.2)-(4.4) and ``x'15`` by the rigid-body relation (4.1); the rates of the shifted
    states are ``dx'_k/dt`` plus the shift's rate, (A2.12)-(A2.14).

    Returns
    -------
    (A, L) : sympy.Matrix
        Inputs ``[x_xi1..x_xi4, v_xi1..v_xi4]``.

    Examples
    --------
    >>> A, L = state_matrices()
    >>> A.shape, L.shape, A[3, 1]
    ((14, 14), (14, 8), -lf)
    """
    A15, L15 = state_matrices_15()
    rhs15 = A15 * sp.Matrix(STATES_15) + L15 * sp.Matrix(INPUTS)
    to_14 = {**tire_deflection_shifts(), TIRE_DEFLECTION[4]: front_right_tire_deflection()}
    twist_rate = road_twist(velocity=True)
    shift_rate = (tf / 4 * twist_rate, -tr / 4 * twist_rate, tr / 4 * twist_rate)
    rhs = [rhs15[k].subs(to_14) for k in range(11)]
    rhs += [rhs15[11 + k] + shift_rate[k] for k in range(3)]
    A, L = _linear_form(rhs, STATES, INPUTS)
    # The dropped 15th equation dx'15/dt = x11 - v_xi4 must follow from the 14 kept ones.
    x15_rate = sp.Matrix([front_right_tire_deflection()]).jacobian(list(STATES))
    drift = x15_rate * (A * sp.Matrix(STATES) + L * sp.Matrix(INPUTS))
    drift += sp.Matrix([front_right_tire_deflection()]).jacobian(
        list(ROAD_DISPLACEMENT.values())) * sp.Matrix(list(ROAD_VELOCITY.values()))
    if sp.expand(drift[0] - rhs15[14]) != 0:
        raise RuntimeError("(4.1) is inconsistent with the 15th state equation")
    return A, L


def state_equations() -> dict[str, sp.Eq]:
    """The 14 state equations, labelled like their Appendix 2 counterparts:
    ``"A2.k"`` is ``Eq(xdot_k, (A x + L xi)_k)`` with ``xdot_k`` the symbol
    ``xdot{k}``."""
    A, L = state_matrices()
    rhs = A * sp.Matrix(STATES) + L * sp.Matrix(INPUTS)
    return {f"A2.{k + 1}": sp.Eq(XDOT[k], rhs[k]) for k in range(14)}


def state_matrices_from_equations(equations) -> tuple[sp.Matrix, sp.Matrix]:
    """A and L implied by 14 equations linear in the rates ``xdot1..xdot14``, the
    states and the inputs (for instance the Appendix 2 equations as printed).

    Parameters
    ----------
    equations : iterable of sympy.Eq or sympy.Expr (``= 0``)

    Returns
    -------
    (A, L) : sympy.Matrix
    """
    residuals = [e.lhs - e.rhs if isinstance(e, sp.Eq) else e for e in equations]
    M, b = sp.linear_eq_to_matrix([sp.expand(r) for r in residuals], list(XDOT))
    rates = M.LUsolve(b)
    A = rates.jacobian(list(STATES)).applyfunc(sp.cancel)
    L = rates.jacobian(list(INPUTS)).applyfunc(sp.cancel)
    return A, L


# --------------------------------------------------------------------------------------
# Outputs (section 4.2-4.3 responses)
# --------------------------------------------------------------------------------------


def body_point_acceleration(x: sp.Expr, y: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """Vertical acceleration (m/s^2) of the body point ``x`` forward, ``y`` right of the
    c.g.: ``dx1/dt - x dx2/dt + y dx3/dt``, as rows ``(C, D)`` with ``a = C x + D xi``.
    """
    A, L = state_matrices()
    return A[0, :] - x * A[1, :] + y * A[2, :], L[0, :] - x * L[1, :] + y * L[2, :]


def _row(expr: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    e = sp.Matrix([sp.expand(expr)])
    return (sp.ImmutableMatrix(e.jacobian(list(STATES))),
            sp.ImmutableMatrix(e.jacobian(list(INPUTS))))


def output_maps() -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    """Responses as rows ``(C, D)`` (1x14, 1x8) with ``y = C x + D xi``.

    Keys: ``heave`` (m), ``pitch``, ``roll`` (rad) -- the body coordinates, recovered
    from corners 1-3 -- ``heave_acceleration`` (m/s^2), ``pitch_acceleration``,
    ``roll_acceleration`` (rad/s^2), ``<corner>_suspension`` and ``<corner>_tire`` (m,
    corner names of :data:`CORNER_NAMES`; tire deflections are the unshifted ``x'12..x'15``,
    Table 4.2), ``driver_seat_acceleration`` at ``(xd, yd)`` and
    ``passenger_seat_acceleration`` at ``(xd, -yd)`` (m/s^2, section 4.3, Fig 4.11).

    Examples
    --------
    >>> C, D = output_maps()["front_right_tire"]
    >>> D[0], D[3]
    (1/4, -1/4)
    """
    return dict(_output_maps())


@functools.lru_cache(maxsize=None)
def _output_maps() -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    A, L = state_matrices()
    tire = {**tire_deflection_shifts(), TIRE_DEFLECTION[4]: front_right_tire_deflection()}
    corner_eqs = [body_point_height(CORNER_X[i], CORNER_Y[i]) - ROAD_DISPLACEMENT[i]
                  - tire[TIRE_DEFLECTION[i]] - SUSPENSION_DEFLECTION[i] for i in (1, 2, 3)]
    (body,) = sp.linsolve(corner_eqs, [z, theta, phi])
    out = {name: _row(expr) for name, expr in zip(("heave", "pitch", "roll"), body)}
    for k, name in enumerate(("heave_acceleration", "pitch_acceleration",
                              "roll_acceleration")):
        out[name] = (A[k, :], L[k, :])
    for i in CORNERS:
        out[f"{CORNER_NAMES[i]}_suspension"] = _row(SUSPENSION_DEFLECTION[i])
        out[f"{CORNER_NAMES[i]}_tire"] = _row(tire[TIRE_DEFLECTION[i]])
    out["driver_seat_acceleration"] = body_point_acceleration(xd, yd)
    out["passenger_seat_acceleration"] = body_point_acceleration(xd, -yd)
    return out


# --------------------------------------------------------------------------------------
# Numbers (for verification; the fast evaluators live in generated/)
# --------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=None)
def _evaluator():
    A, L = state_matrices()
    return sp.lambdify(PARAMETERS, (A, L), "numpy")


def numeric_values(config: str = "hybrid", **overrides: float) -> dict[str, float]:
    """Table 4.1 values for ``config`` (``alpha`` 1, 0, 0.5 for skyhook, groundhook,
    hybrid; passive sets ``coff_i = con_i = cs_i``), then ``overrides`` by symbol name.
    """
    values = table_4_1()
    if config == "passive":
        for i in CORNERS:
            values[f"coff{i}"] = values[f"con{i}"] = values[f"cs{i}"]
        values["alpha"] = HYBRID_ALPHA  # any value: con - coff = 0 removes the hooks
    else:
        configuration(config)  # validates the name
        values["alpha"] = {"skyhook": 1.0, "groundhook": 0.0}.get(config, HYBRID_ALPHA)
    unknown = set(overrides) - set(values)
    if unknown:
        raise ValueError(f"unknown parameter(s) {sorted(unknown)}")
    values.update(overrides)
    return values


def numeric_state_matrices(config: str = "hybrid", **overrides: float):
    """``(A, L)`` as float NumPy arrays at :func:`numeric_values`.

    Examples
    --------
    >>> A, L = numeric_state_matrices("skyhook")
    >>> A.shape, float(L[11, 4])
    ((14, 14), -0.75)
    """
    import numpy as np

    values = numeric_values(config, **overrides)
    A, L = _evaluator()(*(values[p.name] for p in PARAMETERS))
    return np.array(A, dtype=float), np.array(L, dtype=float)


# --------------------------------------------------------------------------------------
# What the thesis printed: Appendix 3 (A, L) and Appendix 2 (the 14 equations)
# --------------------------------------------------------------------------------------

_APPENDIX3_NAMES = {
    **{s.name: s for s in (ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr)},
    **{g[i].name: g[i] for g in (mu, ks, ku, cu, coff) for i in CORNERS},
    # "conoff1..4 represent (Con1 - Coff1) .. (Con4 - Coff4)" (Appendix 3 preamble)
    **{f"conoff{i}": con[i] - coff[i] for i in CORNERS},
    "Alpha": alpha,  # the MATLAB variable name of alpha
}


def _appendix3_expression(text: str) -> sp.Expr:
    """One right-hand side of Appendix 3 as SymPy, after undoing the OCR/markdown noise
    of the stored text (each reading is commented)."""
    t = text.replace("$", "")  # math-mode delimiters around the later pages' entries
    t = re.sub(r"\\text\{([^{}]*)\}", r"\1", t)  # \text{coff1} -> coff1
    t = t.replace(r"\*", "*")  # markdown-escaped multiplication signs (a0201-a0314)
    t = re.sub(r"\\mu_(\d)", r"mu\1", t)  # the page typesets mu2 as Greek \mu_2
    # L1108 reads "cu^4/mu^4": OCR lifted the corner index 4 into a superscript.  Every
    # sibling entry is cu_i/mu_i (L0805 = cu1/mu1, L0906, L1007), so this is cu4/mu4.
    t = re.sub(r"cu\s*\^\s*4\s*/\s*mu\s*\^\s*4", "cu4/mu4", t)
    t = t.replace("^", "**")  # MATLAB power
    t = " ".join(t.split())
    unknown = set(re.findall(r"[A-Za-z_]\w*", t)) - set(_APPENDIX3_NAMES)
    if unknown:
        raise ValueError(f"unparsed names {sorted(unknown)} in Appendix 3 entry {text!r}")
    return sp.parse_expr(t, local_dict=dict(_APPENDIX3_NAMES))


@functools.lru_cache(maxsize=None)
def printed_appendix3() -> tuple[sp.Matrix, sp.Matrix]:
    """A (14x14) and L (14x8) as printed in Appendix 3, parsed from the verbatim copy
    ``derive/printed/appendix3.txt``.

    The layouts ``A = [a0101 a0102 ...; ...]`` and ``L = [...]`` are parsed too and
    must place entry ``aRRCC`` at row RR, column CC; every entry must be defined once.
    """
    text = (PRINTED / "appendix3.txt").read_text()
    shapes = {"A": (14, 14), "L": (14, 8)}
    placed = {}
    for match in re.finditer(r"\b([AL]) = \[(.*?)\];", text, re.S):
        rows = [r.replace("...", "").split() for r in match.group(2).split(";")]
        if (len(rows), len(rows[0])) != shapes[match.group(1)]:
            raise ValueError(f"layout of {match.group(1)} is not {shapes[match.group(1)]}")
        for r, row in enumerate(rows):
            for c, name in enumerate(row):
                if name.lower() != f"{match.group(1).lower()}{r + 1:02d}{c + 1:02d}":
                    raise ValueError(f"layout puts {name} at ({r + 1}, {c + 1})")
                placed[name.lower()] = (match.group(1), r, c)
    body = re.sub(r"\b([AL]) = \[(.*?)\];", "", text, flags=re.S).replace("```", "")
    matrices = {"A": sp.zeros(14, 14), "L": sp.zeros(14, 8)}
    seen = set()
    for statement in body.split(";"):
        # entry names are "a0101", "L0801" or, on the OCR'd pages, "a_{0902}"
        m = re.search(r"\b([aL])(?:_\{)?(\d{4})\}?\s*=(.*)$", statement, re.S)
        if not m:
            continue
        name = f"{m.group(1).lower()}{m.group(2)}"
        if name in seen:
            raise ValueError(f"Appendix 3 defines {name} twice")
        seen.add(name)
        which, r, c = placed[name]
        matrices[which][r, c] = _appendix3_expression(m.group(3))
    if seen != set(placed):
        raise ValueError(f"Appendix 3 leaves {sorted(set(placed) - seen)} undefined")
    return sp.ImmutableMatrix(matrices["A"]), sp.ImmutableMatrix(matrices["L"])


def _latex_name(base: str, sub: str) -> str:
    """Symbol name of the Appendix 2 notation ``base_{sub}``: M_S -> ms,
    K_{U1} -> ku1, c_{on1} -> con1, I_{YY} -> Iyy, x_{\\xi 1} -> x_xi1, x_{12} -> x12."""
    sub = sub.replace("\\xi", "xi").replace(" ", "")
    if base in "xv" and sub.startswith("xi"):
        return f"{base}_{sub}"
    if base == "I":
        return "I" + sub.lower()
    return base.lower() + sub.lower()


def _appendix2_expression(latex: str) -> sp.Expr:
    """An Appendix 2 expression (LaTeX, as OCR'd) as SymPy."""
    t = latex
    for token in (r"\begin{aligned}", r"\end{aligned}", "&", r"\\", r"\dots",
                  r"\left.", r"\right.", r"\left", r"\right"):
        t = t.replace(token, " ")  # layout only; A2.11 wraps over lines with "+ \dots"
    while r"\mathbf{" in t:  # bold face carries no meaning (A2.8-A2.14)
        t = re.sub(r"\\mathbf\{([^{}]*)\}", r"\1", t)
    t = re.sub(r"\\text\{([^{}]*)\}", r"\1", t)  # c_{\text{on}1} -> c_{on1}
    t = re.sub(r"\\dot\{x\}_\{?(\d+)\}?", r"xdot\1", t)
    t = t.replace(r"\alpha", "alpha")
    t = re.sub(r"([A-Za-z])_\{([^{}]*)\}", lambda m: _latex_name(m.group(1), m.group(2)), t)
    # one-character subscripts (x_4, l_r); the lookahead leaves x_xi1 from above alone
    t = re.sub(r"([A-Za-z])_([A-Za-z0-9])(?!\w)",
               lambda m: _latex_name(m.group(1), m.group(2)), t)
    while r"\frac{" in t:
        t = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", r"((\1)/(\2))", t)
    t = re.sub(r"\^\{?(\d+)\}?", r"**\1", t)  # t_f^2 in (A2.8)-(A2.11)
    t = t.replace("[", "(").replace("]", ")")
    tokens = re.findall(r"[A-Za-z_]\w*|\d+|[-+*/()]|\S", t)
    unknown = {tok for tok in tokens if not re.fullmatch(r"[A-Za-z_]\w*|\d+|[-+*/()]", tok)}
    if unknown:
        raise ValueError(f"unparsed LaTeX {sorted(unknown)} in {latex!r}")
    # juxtaposition is multiplication: insert "*" between operands
    out = []
    for tok in tokens:
        if out and re.fullmatch(r"\w+|\)", out[-1]) and re.fullmatch(r"\w+|\(", tok):
            out.append("*")
        out.append(tok)
    names = _appendix2_names()
    unknown = {tok for tok in tokens if re.fullmatch(r"[A-Za-z_]\w*", tok)} - set(names)
    if unknown:
        raise ValueError(f"unknown names {sorted(unknown)} in {latex!r}")
    return sp.parse_expr("".join(out), local_dict=dict(names))


def _appendix2_names() -> dict[str, sp.Expr]:
    names = {s.name: s for s in (ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr, alpha)}
    names.update({g[i].name: g[i] for g in (mu, ks, ku, cu, coff, con) for i in CORNERS})
    names.update({s.name: s for s in STATES + INPUTS + XDOT})
    return names


def printed_appendix2() -> dict[str, sp.Eq]:
    """The 14 equations (A2.1)-(A2.14) as printed, parsed from the verbatim copy
    ``derive/printed/appendix2.txt``; rates appear as ``xdot1..xdot14``.

    Returns
    -------
    dict
        ``"A2.k"`` -> ``sympy.Eq``.
    """
    return dict(_printed_appendix2())


@functools.lru_cache(maxsize=None)
def _printed_appendix2() -> dict[str, sp.Eq]:
    text = (PRINTED / "appendix2.txt").read_text()
    out = {}
    for block in re.findall(r"\$\$(.*?)\$\$", text, re.S):
        label = re.search(r"A2\.(\d+)", block)
        latex = re.sub(r"\\tag\{A2\.\d+\}|\\quad\s*\(\\text\{A2\.\d+\}\)", " ", block)
        lhs, rhs = latex.split("=")
        out[f"A2.{label.group(1)}"] = sp.Eq(_appendix2_expression(lhs),
                                           _appendix2_expression(rhs))
    if sorted(out, key=lambda k: int(k[3:])) != [f"A2.{k}" for k in range(1, 15)]:
        raise ValueError(f"Appendix 2 parsed as {sorted(out)}")
    return dict(sorted(out.items(), key=lambda kv: int(kv[0][3:])))


# --------------------------------------------------------------------------------------
# Printed versus derived
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Discrepancy:
    """One printed entry or equation that the derivation does not reproduce."""

    item: str  # "Appendix 3 a0204" or "(A2.2)"
    printed: str  # as printed (SymPy form, after the documented OCR readings)
    derived: str  # what the derivation gives
    explanation: str  # which side is right and why, and printed - derived


#: Why each known erratum is an erratum (checked independently in the tests).
ERRATA = {
    "A2.2": "The front suspension springs act at the front axle: their pitch moment arm "
            "is lf, printed lr.  Appendix 3 a0204 = ks1*lf/Iyy and a0207 = ks4*lf/Iyy "
            "agree with the derivation.",
    "A2.4": "Front-left corner kinematics: the pitch arm of a front corner is lf and its "
            "half-track tf/2 (printed lr and tr/2, the rear values); Appendix 3 "
            "a0402 = -lf, a0403 = -tf/2 agree with the derivation.",
    "A2.7": "Front-right corner kinematics: pitch arm lf and half-track tf/2 (printed "
            "lr and tr/2); Appendix 3 a0702 = -lf, a0703 = tf/2 agree with the derivation.",
    "A2.8": "The front-left tire deflection is x'12 = x12 - tf/4*D by (4.2); A2.8 prints "
            "tr/4.  Appendix 3 L0801..L0804 (= +-ku1/(4 mu1), +-ku1 tf/(4 mu1 tr)) follow "
            "(4.2) and agree with the derivation.",
    "A2.13": "Differentiating (4.3) gives the road-velocity weight tr/(4 tf) on "
             "(v_xi1 - v_xi4); A2.13 prints tf/tr.  Appendix 3 L1305 = -tr/(4 tf), "
             "L1308 = tr/(4 tf) agree with the derivation.",
    "A2.14": "Differentiating (4.4) gives the weight tr/(4 tf) on (v_xi1 - v_xi4); A2.14 "
             "prints tf/tr.  Appendix 3 L1405 = tr/(4 tf), L1408 = -tr/(4 tf) agree with "
             "the derivation.",
}


def _is_zero(expr: sp.Expr) -> bool:
    return sp.cancel(sp.together(sp.expand(expr))) == 0


def _explain(item: str, difference: sp.Expr) -> str:
    note = ERRATA.get(item, "No explanation recorded.")
    return f"{note}  Printed minus derived: {sp.factor(difference)}."


def _printed_rate(item: str, printed: sp.Eq) -> sp.Expr:
    """Solve printed equation ``A2.k`` for ``xdot_k``, with the other rates (the corner
    kinematics inside the force balances) replaced by the derived ones, so that each
    equation is judged on its own."""
    k = int(item[3:]) - 1
    derived = state_equations()
    others = {XDOT[j]: derived[f"A2.{j + 1}"].rhs for j in range(14) if j != k}
    residual = sp.expand((printed.lhs - printed.rhs).subs(others))
    return sp.expand(-residual.subs(XDOT[k], 0) / residual.coeff(XDOT[k]))


def _by_variable(expr: sp.Expr) -> str:
    """``expr`` (linear in states and inputs) as a sum of factored coefficient * variable,
    to print printed and derived rates side by side."""
    expr = sp.expand(expr)
    terms = [sp.factor(expr.coeff(v)) * v for v in STATES + INPUTS]
    return " + ".join(sp.sstr(t) for t in terms if t != 0).replace("+ -", "- ")


def discrepancies() -> list[Discrepancy]:
    """Every Appendix 3 entry and every Appendix 2 equation that differs from the
    derivation (after the OCR readings documented in :func:`_appendix3_expression`).

    Appendix 3 entries are compared entry by entry with :func:`state_matrices`.  An
    Appendix 2 equation ``A2.k`` is solved for ``xdot_k`` (other rates from the
    derivation) and compared with row k of ``A x + L xi``.

    Returns
    -------
    list of Discrepancy
    """
    out = []
    A, L = state_matrices()
    pA, pL = printed_appendix3()
    for name, derived_m, printed_m in (("a", A, pA), ("L", L, pL)):
        for r in range(derived_m.rows):
            for c in range(derived_m.cols):
                diff = printed_m[r, c] - derived_m[r, c]
                if not _is_zero(diff):
                    item = f"Appendix 3 {name}{r + 1:02d}{c + 1:02d}"
                    out.append(Discrepancy(item, sp.sstr(printed_m[r, c]),
                                           sp.sstr(derived_m[r, c]), _explain(item, diff)))
    derived = state_equations()
    for item, equation in printed_appendix2().items():
        rate = _printed_rate(item, equation)
        diff = rate - derived[item].rhs
        if not _is_zero(diff):
            out.append(Discrepancy(f"({item})", f"xdot{item[3:]} = {_by_variable(rate)}",
                                   f"xdot{item[3:]} = {_by_variable(derived[item].rhs)}",
                                   _explain(item, diff)))
    return out
