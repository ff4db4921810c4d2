"""The words a model is written in: parameters, bodies, roads, elements, responses,
weightings and design variables.

A model file (``models/<name>.py``) builds one :class:`Model` from these and nothing
else; the engine (:mod:`derive.network` onwards) derives everything from it and never
names a particular car.  Everything here is data with checks: an unknown element kind,
a point that does not exist, a symbol that is not a declared parameter or a parameter
that no response depends on is an error that names the model and the element.

Conventions (DESIGN.md)
-----------------------
* SI units.  Every body moves vertically, heights upward, measured from static
  equilibrium (gravity and the static spring forces cancel).
* A rigid body may also pitch and roll by small angles: a body-fixed point ``x``
  forward and ``y`` to the right of its centre of mass moves up by
  ``z - x theta + y phi`` (positive pitch lowers the front, positive roll raises the
  right side).
* Points are named ``"<body>"`` (a point mass, a massless :func:`node`, or a rigid
  body's centre of mass; a :func:`strut` adds its nodes ``"<strut>:node<k>"``),
  ``"<body>.<point>"`` (an attachment point of a rigid body), ``"<road>"`` (a road
  input) and ``"sky"`` (the fixed inertial reference).  Degrees of freedom of a rigid
  body are ``"<body>.heave"``, ``"<body>.pitch"`` and ``"<body>.roll"``.
* Each road input is a white-noise *velocity* of two-sided spectral density ``S0``
  (m^2/s per rad/s).  A road given by its name alone (``roads=["road"]``) runs on a
  track of its own at the vehicle's first axle, so roads named that way are
  independent: ``E[y^2] = sum_roads S0 * integral |H_y(w)|^2 dw`` with ``w`` in rad/s
  (thesis (3.1), (3.11)).  :func:`road` places an input on a named track ``behind``
  metres behind the first axle: at a speed ``V`` it meets the track's profile
  ``behind / V`` seconds later than a wheel at the first axle; how the tracks relate
  (identical, independent, partially coherent) is :mod:`derive.roads`.
* An element's stretch is ``height(a) - height(b)`` for its points ``a``, ``b``; a
  spring ``k`` pulls ``a`` down with ``k * stretch``, a damper ``c`` with
  ``c * d(stretch)/dt`` and an inerter ``b`` with ``b * d^2(stretch)/dt^2``.
* A strut is a series-parallel network of such elements between two points:
  ``strut(parallel(spring(k), series(damper(c), inerter(b))), a, b)``; the model
  expands it into plain elements joined by massless nodes.
* Every element slot takes a quantity of its unit (N/m, N s/m, kg, ...), from the
  kinds of the parameters in its expression.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass, field

import sympy as sp
from sympy import Rational, sqrt  # noqa: F401 - for model files

SKY = "sky"

#: Parameter kinds: unit and the domain a value must lie in.
KINDS = {
    "mass": ("kg", "positive"),
    "inertia": ("kg*m^2", "positive"),
    "stiffness": ("N/m", "positive"),
    "rotational_stiffness": ("N*m/rad", "nonnegative"),
    "damping": ("N*s/m", "nonnegative"),
    "inertance": ("kg", "nonnegative"),
    "length": ("m", "positive"),
    "offset": ("m", "real"),
    "fraction": ("1", "unit"),
    "ratio": ("1", "positive"),
}

#: What a domain means, in words (for docstrings and error messages).
DOMAIN_WORDS = {
    "positive": "positive",
    "nonnegative": "nonnegative",
    "unit": "in [0, 1]",
    "real": "any real number",
}

_ASSUMPTIONS = {
    "positive": {"positive": True},
    "nonnegative": {"nonnegative": True},
    "unit": {"nonnegative": True},
    "real": {"real": True},
}

_creation = itertools.count()

#: The latest declared parameter of each symbol, so that a parameter a model uses only
#: inside an expression (``spring(2 * ks)``, ``damper(2 * zeta * sqrt(ks * ms))``) is
#: found by its symbol.
_DECLARED: dict = {}
_IDENTIFIER = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class ModelError(ValueError):
    """A model description that the engine cannot derive: names what is wrong."""


def _latex_default(name: str) -> str:
    """``ms`` -> ``M_{\\mathrm{s}}``-like default: first letter, the rest as an
    upright subscript (``k`` -> ``K``, ``c`` -> ``C``, ``m`` -> ``M``)."""
    head, rest = name[0], name[1:]
    if head in "kcm" and rest:
        head = head.upper()
    if not rest:
        return head
    return f"{head}_{{{rest}}}"


@dataclass(frozen=True, eq=False)
class Parameter:
    """A model parameter: a SymPy symbol with a kind (unit, domain), a realistic range
    and a nominal value.  Arithmetic on parameters gives SymPy expressions."""

    name: str
    kind: str
    low: float
    high: float
    nominal: float
    description: str
    latex: str
    domain: str
    order: int = field(default_factory=lambda: next(_creation))

    @property
    def unit(self) -> str:
        return KINDS[self.kind][0]

    @property
    def symbol(self) -> sp.Symbol:
        return sp.Symbol(self.name, **_ASSUMPTIONS[self.domain])

    def _sympy_(self):
        return self.symbol

    # arithmetic: the symbol's
    def __add__(self, other):
        return self.symbol + sp.sympify(other)

    __radd__ = __add__

    def __sub__(self, other):
        return self.symbol - sp.sympify(other)

    def __rsub__(self, other):
        return sp.sympify(other) - self.symbol

    def __mul__(self, other):
        return self.symbol * sp.sympify(other)

    __rmul__ = __mul__

    def __truediv__(self, other):
        return self.symbol / sp.sympify(other)

    def __rtruediv__(self, other):
        return sp.sympify(other) / self.symbol

    def __neg__(self):
        return -self.symbol

    def __pow__(self, other):
        return self.symbol ** sp.sympify(other)

    def __repr__(self):
        return f"{self.kind}({self.name!r})"


def parameter(name, kind, low=None, high=None, nominal=None, description="", latex=None, domain=None) -> Parameter:
    """Declare a parameter of ``kind`` (:data:`KINDS`) with a realistic range
    ``[low, high]`` (in its unit) and a nominal value (default: the geometric mean of
    the range, or its midpoint when the range includes 0)."""
    from .checks import check_parameter_values, reserved_parameter_name

    if kind not in KINDS:
        raise ModelError(f"parameter {name!r}: unknown kind {kind!r}; expected one of {sorted(KINDS)}")
    if not isinstance(name, str) or not _IDENTIFIER.match(name):
        raise ModelError(f"parameter name {name!r} must be an identifier (a letter, then letters, digits or _)")
    if name == "S0" or reserved_parameter_name(name):
        raise ModelError(f"parameter name {name!r} is reserved ({reserved_parameter_name(name) or 'the road density'}); "
                         "rename the parameter")
    domain = domain or KINDS[kind][1]
    if domain not in DOMAIN_WORDS:
        raise ModelError(f"parameter {name!r}: unknown domain {domain!r}")
    defaults = {"damping": (0.0, 5000.0), "fraction": (0.0, 1.0), "inertance": (0.0, 100.0),
                "rotational_stiffness": (0.0, 5e4)}
    if low is None or high is None:
        if kind not in defaults:
            raise ModelError(f"parameter {name!r}: a {kind} needs its realistic range (low, high)")
        low, high = defaults[kind] if low is None and high is None else (low, high)
    low, high, nominal = check_parameter_values(name, kind, low, high, nominal, domain)
    if not low < high:
        raise ModelError(f"parameter {name!r}: range [{low}, {high}] is empty")
    lowest = {"positive": 0.0, "nonnegative": 0.0, "unit": 0.0, "real": -float("inf")}[domain]
    if low < lowest or (domain == "positive" and low <= 0) or (domain == "unit" and high > 1):
        raise ModelError(f"parameter {name!r}: range [{low}, {high}] leaves its domain ({DOMAIN_WORDS[domain]})")
    if nominal is None:
        nominal = (low * high) ** 0.5 if low > 0 else 0.5 * (low + high)
    p = Parameter(name, kind, low, high, float(nominal), description, latex or _latex_default(name), domain)
    _DECLARED[p.symbol] = p
    return p


def mass(name, low=None, high=None, nominal=None, description="", latex=None):
    """A mass, kg (positive)."""
    return parameter(name, "mass", low, high, nominal, description, latex)


def inertia(name, low=None, high=None, nominal=None, description="", latex=None):
    """A moment of inertia, kg m^2 (positive)."""
    return parameter(name, "inertia", low, high, nominal, description, latex)


def stiffness(name, low=None, high=None, nominal=None, description="", latex=None):
    """A translational stiffness, N/m (positive)."""
    return parameter(name, "stiffness", low, high, nominal, description, latex)


def rotational_stiffness(name, low=None, high=None, nominal=None, description="", latex=None):
    """A torsional stiffness, N m/rad (nonnegative: a roll bar may be absent)."""
    return parameter(name, "rotational_stiffness", low, high, nominal, description, latex)


def damping(name, low=None, high=None, nominal=None, description="", latex=None, positive=False):
    """A damping coefficient, N s/m (nonnegative; ``positive=True`` where a zero would
    remove a state, e.g. the damper of a :func:`series` element)."""
    return parameter(name, "damping", low, high, nominal, description, latex, "positive" if positive else None)


def inertance(name, low=None, high=None, nominal=None, description="", latex=None, positive=False):
    """An inerter's inertance, kg (nonnegative; ``positive=True`` where a zero would
    remove a state, e.g. an inerter that alone gives a massless :func:`node` its
    inertia)."""
    return parameter(name, "inertance", low, high, nominal, description, latex, "positive" if positive else None)


def length(name, low=None, high=None, nominal=None, description="", latex=None):
    """A length, m (positive)."""
    return parameter(name, "length", low, high, nominal, description, latex)


def offset(name, low=None, high=None, nominal=None, description="", latex=None):
    """A signed coordinate, m (any real number)."""
    return parameter(name, "offset", low, high, nominal, description, latex)


def fraction(name, low=0.0, high=1.0, nominal=None, description="", latex=None):
    """A dimensionless share in [0, 1]."""
    return parameter(name, "fraction", low, high, nominal, description, latex)


def ratio(name, low=None, high=None, nominal=None, description="", latex=None):
    """A positive dimensionless number."""
    return parameter(name, "ratio", low, high, nominal, description, latex)


# --- bodies -------------------------------------------------------------------

@dataclass(frozen=True)
class PointMass:
    """A mass moving vertically, ``mass`` in kg."""

    mass: object
    description: str = ""


@dataclass(frozen=True)
class RigidBody:
    """A rigid body that heaves (``mass``, kg) and, if an inertia is given, pitches
    (``pitch_inertia``, about the lateral axis through the centre of mass, kg m^2) and
    rolls (``roll_inertia``, about the longitudinal axis, kg m^2), by small angles.

    ``points`` maps attachment-point names to ``(x, y)``: metres forward and to the
    right of the centre of mass (numbers or expressions in parameters)."""

    mass: object
    pitch_inertia: object = None
    roll_inertia: object = None
    points: dict = field(default_factory=dict)
    description: str = ""


@dataclass(frozen=True)
class Node:
    """A massless point moving vertically: a junction of the elements of a strut
    (a damper in series with an inerter, a spring in series with a damper).  Its
    height is a coordinate only if an inerter attaches to it (it then has a row of
    the mass matrix); held by springs and dampers it is a first-order state, held
    by springs alone it follows the other points (eliminated algebraically)."""

    description: str = ""


def point_mass(m, description="") -> PointMass:
    """A body that moves vertically only (a sprung mass, a wheel, a seat).  Its mass
    must not be zero: a massless point is a :func:`node`."""
    return PointMass(m, description)


def node(description="") -> Node:
    """A massless point (in ``bodies``): ``bodies={"sprung": point_mass(ms),
    "strut_middle": node()}``.  Elements attach to it by its name like to any point;
    :func:`strut` creates the nodes of its series connections itself."""
    return Node(description)


def rigid_body(m, pitch_inertia=None, roll_inertia=None, points=None, description="") -> RigidBody:
    """A body with heave and, given their inertias, pitch and roll (small angles)."""
    return RigidBody(m, pitch_inertia, roll_inertia, dict(points or {}), description)


# --- roads ----------------------------------------------------------------------

@dataclass(frozen=True)
class Road:
    """A road input: the white-noise road velocity a tire (or any element) attached
    to the point ``name`` meets.

    ``track`` names the line of the road the wheel runs in (default: its own name, a
    track of its own); ``behind`` is how far behind the vehicle's first axle the
    wheel sits, m (a number or an expression in length parameters, >= 0).  At a
    speed ``V`` (m/s) the wheel meets its track's profile ``behind / V`` seconds after
    a wheel at the first axle."""

    name: str
    track: str | None = None
    behind: object = 0

    @property
    def track_name(self) -> str:
        return self.track if self.track is not None else self.name


def road(name, track=None, behind=0) -> Road:
    """A road input ``name`` on ``track`` (default: a track of its own), ``behind``
    metres behind the vehicle's first axle (default 0).  ``roads=["r"]`` is short for
    ``roads=[road("r")]``."""
    return Road(name, track, behind)


# --- elements -----------------------------------------------------------------

@dataclass(frozen=True)
class Element:
    """Base of every element kind; ``name`` is unique in a model (defaulted by the
    model from the kind and the points)."""

    name: str | None


@dataclass(frozen=True)
class Spring(Element):
    """Linear spring ``k`` (N/m) between points ``a`` and ``b``."""

    k: object
    a: str
    b: str


@dataclass(frozen=True)
class Damper(Element):
    """Linear viscous damper ``c`` (N s/m) between points ``a`` and ``b``."""

    c: object
    a: str
    b: str


@dataclass(frozen=True)
class Inerter(Element):
    """Inerter ``b`` (kg): force ``b`` times the relative acceleration of ``a`` and
    ``b``.  It adds to the mass matrix, so the equations are ``M a = F``."""

    b: object
    a: str
    bpoint: str


@dataclass(frozen=True)
class Semiactive(Element):
    """The thesis's passive representation of a semiactive damper (section 2.4, Fig 3.1)
    between ``a`` (the sprung side) and ``b`` (the unsprung side): ``coff`` between the
    points, ``alpha (con - coff)`` from ``a`` to the sky (skyhook) and
    ``(1 - alpha)(con - coff)`` from ``b`` to the sky (groundhook).  Requires
    ``con >= coff``.  Passive is ``coff = con = cs``; skyhook ``alpha = 1``, groundhook
    ``alpha = 0``."""

    coff: object
    con: object
    alpha: object
    a: str
    b: str


@dataclass(frozen=True)
class Series(Element):
    """A spring ``k`` (N/m) in series with a damper ``c`` (N s/m) between ``a`` and
    ``b``: a damper whose force responds with the time constant ``c/k`` (s), through
    a massless internal node.  ``c`` must be declared positive."""

    k: object
    c: object
    a: str
    b: str


@dataclass(frozen=True)
class AntiRollBar(Element):
    """A torsional spring ``k`` (N m/rad) twisted by the difference of two suspension
    deflections over the track: ``((h(la) - h(lb)) - (h(ra) - h(rb))) / track`` rad,
    for ``left = (la, lb)`` and ``right = (ra, rb)`` (body point, wheel)."""

    k: object
    left: tuple
    right: tuple
    track: object


ELEMENT_KINDS = {
    "spring": Spring,
    "damper": Damper,
    "inerter": Inerter,
    "semiactive": Semiactive,
    "series": Series,
    "anti_roll_bar": AntiRollBar,
}


def spring(k, a=None, b=None, name=None):
    """A linear spring ``k`` (N/m) between points ``a`` and ``b``; without points, a
    branch of a :func:`strut` (admittance ``k / s``)."""
    if a is None and b is None:
        return _leaf("spring", k, name)
    return Spring(name, k, a, b)


def damper(c, a=None, b=None, name=None):
    """A linear damper ``c`` (N s/m) between points ``a`` and ``b``; without points, a
    branch of a :func:`strut` (admittance ``c``)."""
    if a is None and b is None:
        return _leaf("damper", c, name)
    return Damper(name, c, a, b)


def inerter(b, a=None, bpoint=None, name=None):
    """An inerter ``b`` (kg) between points ``a`` and ``bpoint``; without points, a
    branch of a :func:`strut` (admittance ``b s``)."""
    if a is None and bpoint is None:
        return _leaf("inerter", b, name)
    return Inerter(name, b, a, bpoint)


def semiactive(coff, con, alpha, a, b, name=None) -> Semiactive:
    """The semiactive damper in the thesis's passive representation (section 2.4)."""
    return Semiactive(name, coff, con, alpha, a, b)


def series(*args, name=None):
    """Two meanings, told apart by the arguments:

    * ``series(k, c, a, b)``: the element of a spring ``k`` in series with a damper
      ``c`` between points ``a`` and ``b`` (a damper of finite bandwidth, its own
      internal state; ``c`` declared positive);
    * ``series(branch, branch, ...)``: strut branches (``spring(k)``, ``damper(c)``,
      ``inerter(b)``, :func:`parallel` or ``series`` of them) one after the other,
      for :func:`strut` (admittance ``1 / sum 1/Y``)."""
    if args and all(isinstance(x, Branch) for x in args):
        if len(args) < 2:
            raise ModelError(f"series{args!r}: a series connection needs at least two branches")
        return SeriesBranch(tuple(args), name)
    if len(args) == 4 and not any(isinstance(x, Branch) for x in args):
        k, c, a, b = args
        return Series(name, k, c, a, b)
    raise ModelError(
        f"series{args!r}: expected series(k, c, a, b) (a spring-damper element) or series(branch, branch, ...) "
        "of strut branches such as spring(k), damper(c), inerter(b)"
    )


def anti_roll_bar(k, left, right, track, name=None) -> AntiRollBar:
    """An anti-roll bar ``k`` (N m/rad) between the deflections ``left`` and ``right``
    (each a ``(body point, wheel)`` pair) of an axle of width ``track`` (m)."""
    return AntiRollBar(name, k, tuple(left), tuple(right), track)


# --- struts: series-parallel networks between two points ------------------------

@dataclass(frozen=True)
class Branch:
    """Base of a strut's branches: :class:`Leaf`, :class:`SeriesBranch`,
    :class:`ParallelBranch`."""


@dataclass(frozen=True)
class Leaf(Branch):
    """One spring, damper or inerter of a strut (``kind``), its value ``value``."""

    kind: str
    value: object
    name: str | None = None


@dataclass(frozen=True)
class SeriesBranch(Branch):
    """Branches one after the other, joined by massless nodes."""

    branches: tuple
    name: str | None = None


@dataclass(frozen=True)
class ParallelBranch(Branch):
    """Branches side by side between the same two points."""

    branches: tuple
    name: str | None = None


@dataclass(frozen=True)
class Strut(Element):
    """A series-parallel network ``network`` of springs, dampers and inerters between
    points ``a`` and ``b``.  The model expands it into plain elements and one massless
    :class:`Node` per junction of a series connection (``"<strut>:node<k>"``), so the
    engine sees ordinary elements; its branch elements are named
    ``"<strut>:<kind>[<value>]"`` unless a branch is named."""

    network: Branch
    a: str
    b: str


def _leaf(kind, value, name):
    if isinstance(value, (Branch, Element)) or isinstance(value, str):
        raise ModelError(f"{kind}({value!r}): a {kind}'s value must be a parameter or an expression in parameters")
    return Leaf(kind, value, name)


def parallel(*branches, name=None) -> ParallelBranch:
    """Strut branches side by side (admittance ``sum Y``):
    ``parallel(spring(ks), damper(cs), inerter(b))``."""
    if len(branches) < 2 or not all(isinstance(x, Branch) for x in branches):
        raise ModelError(f"parallel{branches!r}: needs at least two strut branches "
                         "(spring(k), damper(c), inerter(b), series(...), parallel(...))")
    return ParallelBranch(tuple(branches), name)


def strut(network, a, b, name=None) -> Strut:
    """A series-parallel network of springs, dampers and inerters between points ``a``
    and ``b``, for example the damper in series with an inerter beside a spring::

        strut(parallel(spring(ks), series(damper(c), inerter(b))), "sprung", "unsprung",
              name="suspension")

    Its tension (the force of :func:`force` on ``name``) pulls ``a`` down.  A
    damper's or inerter's value at a junction that nothing else gives inertia or
    damping must be declared positive (``damping(..., positive=True)``,
    ``inertance(..., positive=True)``): a zero would remove a state."""
    if not isinstance(network, Branch):
        raise ModelError(f"strut({network!r}, ...): the network must be spring(k), damper(c), inerter(b) or a "
                         "series(...) / parallel(...) of them (without points)")
    return Strut(name, network, a, b)


def _branch_text(branch) -> str:
    if isinstance(branch, Leaf):
        return f"{branch.kind}({sp.sympify(branch.value)})"
    word = "series" if isinstance(branch, SeriesBranch) else "parallel"
    return f"{word}({', '.join(_branch_text(x) for x in branch.branches)})"


def _has_inerter(branch) -> bool:
    if isinstance(branch, Leaf):
        return branch.kind == "inerter"
    return any(_has_inerter(x) for x in branch.branches)


def expand_strut(e: Strut, roads=()) -> tuple[list, dict]:
    """The plain elements and the massless nodes of strut ``e`` (named): a parallel
    connection puts its branches between the same points, a series connection of
    ``n`` branches adds ``n - 1`` nodes, its branches that hold an inerter first
    (from ``e.a``, or from ``e.b`` when ``e.a`` is a road in ``roads``: a series
    connection's order does not change its force).  Every element's first point is
    on the side of ``e.a``."""
    elements, nodes, used = [], {}, set()

    def fresh(kind, value, name):
        base = name or f"{e.name}:{kind}[{sp.sympify(value)}]"
        label, k = base, 2
        while label in used:
            label, k = f"{base}#{k}", k + 1
        used.add(label)
        return label

    def walk(branch, a, b):
        if isinstance(branch, Leaf):
            cls = {"spring": Spring, "damper": Damper, "inerter": Inerter}[branch.kind]
            elements.append(cls(fresh(branch.kind, branch.value, branch.name), branch.value, a, b))
        elif isinstance(branch, ParallelBranch):
            for x in branch.branches:
                walk(x, a, b)
        else:
            # inerter branches first from a body's side, so that every inerter between two
            # nodes is tied to a body by inerters (the order of a series does not change it)
            branches = sorted(branch.branches, key=lambda x: not _has_inerter(x))
            if a in roads:
                branches = branches[::-1]
            points = [a]
            for _ in branch.branches[1:]:
                label = f"{e.name}:node{len(nodes) + 1}"
                nodes[label] = Node(f"massless node {len(nodes) + 1} of strut {e.name} ({_branch_text(e.network)})")
                points.append(label)
            points.append(b)
            for x, (p, q) in zip(branches, zip(points[:-1], points[1:])):
                walk(x, p, q)

    walk(e.network, e.a, e.b)
    return elements, nodes


from .responses import (  # noqa: F401 - the responses are words of the vocabulary too
    ISO_2631_WK, RESPONSE_KINDS, Acceleration, Deflection, Displacement, Force, Response, Velocity, Weighted,
    Weighting, acceleration, deflection, displacement, force, iso_2631_wk, velocity, weighted,
)


# --- design variables ---------------------------------------------------------

@dataclass(frozen=True)
class Passive:
    """Passive damping: ``coff = con = <symbol>`` (N s/m) for every listed
    semiactive pair; the optimum over ``(0, inf)`` minimises each index.  ``combined``
    maps names to ``(first, second)`` response pairs optimised as
    ``(1 - beta) J_first + beta J_second`` (thesis section 5.3.2)."""

    pairs: tuple
    symbol_name: str = "cs"
    latex: str = r"C_{s}"
    indices: tuple | None = None
    combined: dict = field(default_factory=dict)
    source: str = ""
    combined_source: str = ""


@dataclass(frozen=True)
class Variable:
    """One parameter as the design variable, the others fixed; the optimum over its
    domain (``[0, 1]`` for a fraction, ``(0, inf)`` otherwise) minimises each index.
    ``requires`` lists ``(larger, smaller, reason)``: points where
    ``larger <= smaller`` are refused (the variable has no effect there)."""

    parameter: object
    indices: tuple | None = None
    requires: tuple = ()
    source: str = ""


def passive(*pairs, name="cs", latex=r"C_{s}", indices=None, combined=None, source="", combined_source=""):
    """Passive damping ``coff = con = cs`` as the design variable: ``passive(coff, con)``
    or, for several dampers sharing one coefficient, ``passive((coff1, con1), ...)``."""
    if len(pairs) == 2 and not isinstance(pairs[0], tuple):
        pairs = (tuple(pairs),)
    return Passive(tuple(tuple(p) for p in pairs), name, latex, tuple(indices) if indices else None,
                   dict(combined or {}), source, combined_source)


def variable(p, indices=None, requires=(), source=""):
    """Parameter ``p`` as the design variable, the others fixed."""
    return Variable(p, tuple(indices) if indices else None, tuple(requires), source)


@dataclass(frozen=True)
class Variables:
    """Several design variables at once, the other parameters fixed: each member is a
    parameter (a positive or nonnegative one: a stiffness, a damping, an inertance) or
    a :func:`passive` pair ``coff = con = cs``.  ``optimal_<name>`` gives, per index,
    the joint minimiser over ``(0, inf)`` in every variable (ends included: ``0`` and
    ``inf`` are answers), ``pareto_<name>`` the trade-off of two indices."""

    members: tuple
    indices: tuple | None = None
    source: str = ""

    def names(self) -> tuple:
        return tuple(m.symbol_name if isinstance(m, Passive) else m.name for m in self.members)


def variables(*members, indices=None, source=""):
    """Several parameters (or ``passive(coff, con)`` pairs) as joint design variables:
    ``variables(c, b, k1)``."""
    return Variables(tuple(members), tuple(indices) if indices else None, source)


# --- reparametrisations --------------------------------------------------------

@dataclass(frozen=True)
class Reparametrised:
    """An evaluator in other arguments: ``substitution`` maps every model parameter
    to an expression in ``arguments`` (parameters of their own); the function
    returns, for each response in ``outputs``, ``transform`` applied to its mean
    square at ``S0 = 1``.  ``requires`` lists ``(larger, smaller, reason)``."""

    name: str
    arguments: tuple
    substitution: dict
    outputs: dict
    transform: str = "sqrt(E / pi)"
    requires: tuple = ()
    description: str = ""
    source: str = ""


def reparametrised(name, arguments, substitution, outputs, requires=(), description="", source=""):
    """An evaluator of ``sqrt(E[y^2] / pi)`` (``S0 = 1``) in new ``arguments``, e.g.
    the thesis's dimensionless forms (3.20)-(3.22): ``outputs`` maps each response to
    the source of its printed form."""
    return Reparametrised(name, tuple(arguments), dict(substitution), dict(outputs), "sqrt(E / pi)",
                          tuple(requires), description, source)


# --- states -------------------------------------------------------------------

@dataclass(frozen=True)
class State:
    """A state of a declared basis: ``expression`` in the heights ``h(point)`` and
    rates ``v(point)`` of points and degrees of freedom and in the road heights (see
    :func:`height` and :func:`rate`), with a description (unit included)."""

    name: str
    expression: sp.Expr
    description: str


def height(point: str) -> sp.Symbol:
    """The height of ``point`` (m) or angle of a degree of freedom (rad), as a symbol
    for :class:`State` expressions."""
    return sp.Symbol(f"h[{point}]", real=True)


def rate(point: str) -> sp.Symbol:
    """The rate of :func:`height` (m/s or rad/s), as a symbol for :class:`State`
    expressions."""
    return sp.Symbol(f"v[{point}]", real=True)


def state(name, expression, description) -> State:
    return State(name, sp.sympify(expression), description)


# --- the model ----------------------------------------------------------------

@dataclass(frozen=True)
class Configuration:
    """A named substitution into the model (e.g. the thesis's passive, skyhook,
    groundhook and hybrid dampers).  ``values`` maps parameter names to numbers;
    ``tie`` maps parameter names to the name of the parameter they equal."""

    name: str
    values: dict = field(default_factory=dict)
    tie: dict = field(default_factory=dict)
    description: str = ""


@dataclass(eq=False)
class Model:
    """One suspension: bodies, road inputs, elements, responses, optional design
    variables.  Names and order of ``parameters`` fix the signature of every
    generated function (default: the order the parameters were declared in).

    Optional, per model: ``states`` (a declared basis, :class:`State`), ``points``
    (named verification points: ``{label: {parameter name: value}}``),
    ``reparametrisations``, ``configurations``, ``references`` (printed values shown
    beside the engine's in the LaTeX tables), ``description`` (module docstring
    prose), ``closed_forms`` (False: emit the state space only).

    ``roads`` lists road names (strings) or :func:`road` objects.  After
    construction ``roads`` holds the names, in order (the engine's inputs), and
    :meth:`road_inputs` the :class:`Road` objects.  ``tracks`` optionally declares
    the road's tracks: a list of names, or a dict of name -> lateral position (m, to
    the right; a number or an expression in parameters), which a partially coherent
    road model (:mod:`derive.roads`) needs; when declared, every road must run on a
    declared track.


    The check expands every :func:`strut` into plain elements and massless nodes (in
    ``elements`` and ``bodies``) and records it in ``struts``: ``{name: (strut,
    names of its elements at its first point)}``."""

    name: str
    title: str
    bodies: dict
    roads: list
    elements: list
    responses: dict
    parameters: list | None = None
    design: dict = field(default_factory=dict)
    states: list | None = None
    points: dict = field(default_factory=dict)
    reparametrisations: list = field(default_factory=list)
    configurations: list = field(default_factory=list)
    references: dict = field(default_factory=dict)
    description: str = ""
    source: str = ""
    closed_forms: bool = True
    density: str = "S0"
    file: str = ""
    dependencies: list = field(default_factory=list)
    struts: dict = field(default_factory=dict)
    tracks: object = None

    def __post_init__(self):
        check(self)

    # -- roads --
    def road_inputs(self) -> list[Road]:
        """The road inputs as :class:`Road` objects (names as strings in ``roads``
        normalised to ``road(name)``: a track of their own, 0 m behind)."""
        return list(self._road_inputs)

    def track_names(self) -> list[str]:
        """The declared tracks, or the tracks the roads run on, in order of first use."""
        if self.tracks is not None:
            return list(self.tracks)
        return list(dict.fromkeys(r.track_name for r in self._road_inputs))

    def track_position(self, track: str):
        """The declared lateral position of ``track`` (m, to the right), or None."""
        if isinstance(self.tracks, dict):
            return self.tracks[track]
        return None

    # -- lookups used by the engine --
    def parameter_list(self) -> list[Parameter]:
        return list(self.parameters)

    def parameter(self, name: str) -> Parameter:
        for p in self.parameters:
            if p.name == name:
                return p
        raise ModelError(f"{self.where}: no parameter named {name!r}")

    @property
    def where(self) -> str:
        return f"model {self.name!r}" + (f" ({self.file})" if self.file else "")

    def element(self, name: str) -> Element:
        for e in self.elements:
            if e.name == name:
                return e
        raise ModelError(f"{self.where}: no element named {name!r}; elements are {[e.name for e in self.elements]}")

    def point_names(self) -> list[str]:
        out = []
        for name, body in self.bodies.items():
            out.append(name)
            if isinstance(body, RigidBody):
                out += [f"{name}.{p}" for p in body.points]
        return out + list(self.roads) + [SKY]

    def dof_names(self) -> list[str]:
        out = []
        for name, body in self.bodies.items():
            if isinstance(body, RigidBody):
                out += [f"{name}.heave"]
                if body.pitch_inertia is not None:
                    out.append(f"{name}.pitch")
                if body.roll_inertia is not None:
                    out.append(f"{name}.roll")
        return out


def check(model: Model) -> None:
    """Validate a model description; raise :class:`ModelError` naming what is wrong
    (the checks themselves: :func:`derive.checks.check_description`)."""
    from .checks import check_description

    check_description(model)


def element_points(e: Element) -> list[str]:
    if isinstance(e, AntiRollBar):
        return [*e.left, *e.right]
    if isinstance(e, Inerter):
        return [e.a, e.bpoint]
    return [e.a, e.b]


def element_values(e: Element) -> list:
    """The parameter expressions an element carries."""
    if isinstance(e, Spring):
        return [e.k]
    if isinstance(e, Damper):
        return [e.c]
    if isinstance(e, Inerter):
        return [e.b]
    if isinstance(e, Semiactive):
        return [e.coff, e.con, e.alpha]
    if isinstance(e, Series):
        return [e.k, e.c]
    if isinstance(e, AntiRollBar):
        return [e.k, e.track]
    raise ModelError(f"unknown element kind {type(e).__name__}")
