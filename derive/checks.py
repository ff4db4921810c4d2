"""Checks of a model description: its own structure, and what would break the generated
code or make a silent nonsense of the results, all found before anything is derived.

:func:`check_description` (run by :func:`derive.vocabulary.check` when a ``Model`` is
made) checks the structure: names, points, bodies, roads and tracks, parameters and
their use, design variables and responses; it expands struts into their branches.
Each further check is its own function raising :class:`derive.vocabulary.ModelError`
with one message naming the model file, the element, body, road, response or parameter
and the cause in the user's terms; :func:`check_model` runs them all (from
:func:`check_description`), :func:`check_derived` the ones that need the state space
(from :func:`derive.indices.derive`).

* names: a parameter name that is a Python keyword or builtin, or a name the generated
  code uses itself (:func:`reserved_parameter_name`); a model name that would shadow
  the standard library or an installed package when its module is imported; a title
  or a name with a character that ends a docstring or a string literal;
* values: a nominal value (or a range end) that is not a finite number, or lies
  outside the parameter's range or domain;
* topology: two roads of one name; an element whose two ends are one point, or are
  both fixed (roads, the sky); a road no element touches; a body with no chain of
  elements to a road or the sky (a free rigid-body mode); a model with no damper
  (every mode undamped, every mean square infinite);
* responses: a deflection of a point from itself; the displacement of a point where
  it is not stationary (under white-noise road velocities a height follows the
  road's, a random walk); the force of a semiactive damper (three forces in its
  passive representation, section 2.4); a response that is identically zero;
* kinds: every element slot and body value holds a quantity of its unit
  (:func:`check_element_kinds`, units from :mod:`derive.units`).
"""
from __future__ import annotations

import builtins
import keyword
import math
import re
import sys
from dataclasses import dataclass

import sympy as sp

from . import units as U
from . import vocabulary as V

#: Names the generated modules bind themselves, at module level or inside the
#: functions that take the model's parameters as arguments (their other arguments,
#: locals assigned before the parameters are read, the modules and helpers they call):
#: read off templates/ and derive/codegen.py, and checked against every shipped module
#: by tests/test_bad_models.py.
GENERATED_NAMES = frozenset("""
A B C D Aw Bw Cw PARAMETERS RESPONSES WEIGHTINGS NOMINAL RANGES UNITS INFINITE STATES INPUTS OUTPUTS
CONFIGURATIONS OPTIMA DESIGNS __all__
S0 args beta buffers control flat form keys name np scipy offset omega ordered out part poly polys
response responses rows shape unknown values value needed kernel block config overrides
mean_square state_space transfer_coefficients frequency_response control_system dimensionless_rms
state_matrices output_matrices first second n index which numbers TRACKS tracks speed arrays weighted
Fraction isqrt
""".split())

#: Patterns of the names the generated code makes from its own counters and the
#: response and weighting names: denominator and numerator coefficients (``d3``,
#: ``tire_n2``), the semiactive dampers' element values, the temporaries of the
#: integral recursions (``alpha3``, ``inv2``, ``a4_1``, ...) and of the exact twins
#: (``dd_*``).
GENERATED_PATTERNS = tuple(re.compile(p) for p in (
    r"^(d|w|q|r|t|inv|alpha|amplification|cancellation_|stable_|weight_numerator_|beta)\d+$",
    r"^[ab]\d+_\d+$",
    r"^(dd|out|c|d)_",
    r"_(n|wn|q|r|beta)\d+$",
    r"_b\d+_\d+$",
    r"_optimum$",
    r"__",
    r"^(switched|csky|cgnd)(_\d+)?$",
    r"_(cancellation|amplification|stable|weight_numerator)_?\d+$",
    r"_(own_)?(a\d+_\d+|alpha\d+|inv\d+|d\d+|w\d+|scale)$",
    r"^(optimal|pareto|stable)_",
))


def reserved_parameter_name(name: str) -> str:
    """Why ``name`` cannot name a parameter ("" if it can)."""
    if keyword.iskeyword(name) or keyword.issoftkeyword(name):
        return "a Python keyword"
    if name in dir(builtins):
        return "a Python builtin the generated code calls"
    if name in ("s", "pi", "sqrt", "I", "E", "oo", "nan", "inf", "zoo"):
        return "a symbol of the engine's algebra (s is the Laplace variable)"
    if name in GENERATED_NAMES or any(p.search(name) for p in GENERATED_PATTERNS):
        return "a name the generated code uses itself"
    return ""


def _shadowed_modules() -> set:
    """Top-level modules a generated module must not be named after: the standard
    library and every installed top-level package."""
    names = set(sys.builtin_module_names) | set(getattr(sys, "stdlib_module_names", ()))
    try:
        from importlib import metadata

        names |= set(metadata.packages_distributions())
    except Exception:  # pragma: no cover - a broken environment: the stdlib list stays
        pass
    return names | {"generated", "derive", "models", "studies", "benchmarks", "tests", "h2", "peaks"}


def check_names(model: V.Model) -> None:
    """Model, parameter and element names the generated code can carry."""
    where = model.where
    if model.name in _shadowed_modules():
        raise V.ModelError(f"{where}: model name {model.name!r} is the name of a module of the standard library, "
                           "an installed package or this project: its generated module would shadow it on import")
    for p in model.parameters:
        why = reserved_parameter_name(p.name)
        if why:
            raise V.ModelError(f"{where}: parameter name {p.name!r} is reserved ({why}); rename the parameter")
    texts = [("title", model.title), ("description", model.description)]
    texts += [(f"element name {e.name!r}", e.name) for e in model.elements]
    texts += [(f"body name {b!r}", b) for b in model.bodies]
    texts += [(f"description of parameter {p.name!r}", p.description) for p in model.parameters]
    texts += [(f"description of response {n!r}", r.description) for n, r in model.responses.items()]
    for what, text in texts:
        if isinstance(text, str) and ('"' in text or "\\" in text):
            raise V.ModelError(f"{where}: the {what} contains a double quote or a backslash, which would end or "
                               "garble the generated docstrings and string literals; use single quotes")


def _number(value, what: str, where: str) -> float:
    if isinstance(value, (bool, str)) or value is None:
        raise V.ModelError(f"{where}: {what} is {value!r}, not a number")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise V.ModelError(f"{where}: {what} is {value!r}, not a number") from None
    if not math.isfinite(x):
        raise V.ModelError(f"{where}: {what} is {x}, not a finite number")
    return x


def check_parameter_values(name, kind, low, high, nominal, domain) -> tuple:
    """``(low, high, nominal)`` as finite floats, the nominal inside the range (run by
    :func:`derive.vocabulary.parameter` as a parameter is declared)."""
    where = f"parameter {name!r}"
    unit = V.KINDS[kind][0]
    low = _number(low, "the low end of its range", where)
    high = _number(high, "the high end of its range", where)
    if nominal is None:
        return low, high, None
    x = _number(nominal, "its nominal value", where)
    if not low <= x <= high:
        raise V.ModelError(f"{name}: nominal {x:g} {unit} is outside its range [{low:g}, {high:g}] {unit}")
    return low, high, x


def _road_names(model: V.Model) -> list[str]:
    """The roads by name (a road may be a name or an object with a ``name``)."""
    return [r if isinstance(r, str) else getattr(r, "name", r) for r in model.roads]


def check_roads(model: V.Model) -> None:
    """No two roads of one name, and every road touched by an element."""
    names = _road_names(model)
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise V.ModelError(f"{model.where}: road names {twice} are given twice; each road is one independent input")
    touched = {p for e in model.elements for p in V.element_points(e)}
    for road in names:
        if road not in touched:
            raise V.ModelError(f"{model.where}: road {road!r} is attached to no element: nothing feels it (every "
                               "mean square would be independent of it); remove it or attach the wheel to it")


def _fixed(model: V.Model) -> set:
    return set(_road_names(model)) | {V.SKY}


def _body_of(point: str) -> str:
    return point.split(".", 1)[0]


def check_elements(model: V.Model) -> None:
    """Every element can act on a body: its ends are two different points, not both
    fixed (a road or the sky)."""
    fixed = _fixed(model)
    for e in model.elements:
        if isinstance(e, V.AntiRollBar):
            continue
        a, b = V.element_points(e)
        if a == b:
            raise V.ModelError(f"{model.where}: element {e.name!r} connects {a!r} to itself: its stretch is always "
                               "zero, so it exerts no force")
        if a in fixed and b in fixed:
            raise V.ModelError(f"{model.where}: element {e.name!r} connects {a!r} to {b!r}, both fixed inputs: it "
                               "acts on no body")


def check_connected(model: V.Model) -> None:
    """Every body has a chain of elements to a road or the sky."""
    fixed = _fixed(model)
    links: dict = {}
    for e in model.elements:
        ends = {(p if p in fixed else _body_of(p)) for p in V.element_points(e)}
        for x in ends:
            links.setdefault(x, set()).update(ends - {x})
    grounded, todo = set(), [x for x in fixed if x in links]
    while todo:
        x = todo.pop()
        if x in grounded:
            continue
        grounded.add(x)
        todo += list(links.get(x, ()))
    for body, kind in model.bodies.items():
        if not isinstance(kind, (V.PointMass, V.RigidBody)):
            continue  # a massless node: derive.network names what holds it (or not)
        if body not in grounded:
            raise V.ModelError(f"{model.where}: body {body!r} has no path to a road or the sky: a free rigid-body "
                               "mode (its position drifts without bound); connect it by a spring")


def check_damped(model: V.Model) -> None:
    """At least one element dissipates energy."""
    dissipative = (V.Damper, V.Semiactive, V.Series)
    if not any(isinstance(e, dissipative) for e in model.elements):
        raise V.ModelError(f"{model.where}: the model has no damper: every mode is undamped, so every mean square "
                           "under a white-noise road is infinite; add a damper (or a semiactive damper)")


def check_responses(model: V.Model) -> None:
    """Responses that can be evaluated and mean something."""
    where = model.where
    fixed = _fixed(model)
    kinds = {e.name: e for e in model.elements}
    for name, r in model.responses.items():
        base = r.base if isinstance(r, V.Weighted) else r
        if isinstance(base, V.Deflection):
            if base.a == base.b or (base.a in fixed and base.b in fixed):
                raise V.ModelError(f"{where}: response {name!r} is the deflection of {base.a!r} from {base.b!r}: "
                                   "identically zero")
        if isinstance(base, V.Force) and isinstance(kinds.get(base.element), V.Semiactive):
            raise V.ModelError(f"{where}: response {name!r}: the force of the semiactive damper {base.element!r} is "
                               "three forces in its passive representation (coff between its points, the hooks to "
                               "the sky; section 2.4), not one; write its parts as damper elements to ask for theirs")
        if isinstance(base, V.Displacement) and not _absolute_states(model):
            raise V.ModelError(f"{where}: response {name!r} is the displacement of {base.point!r}: under white-noise "
                               "road velocities a height follows the road's, a random walk, so it has no stationary "
                               "mean square; ask for a deflection from the road instead")
        if isinstance(base, (V.Acceleration, V.Velocity)) and base.point in fixed:
            raise V.ModelError(f"{where}: response {name!r} is the motion of the input {base.point!r}, not of a body")


def _absolute_states(model: V.Model) -> bool:
    """The model declares a basis whose inputs are the road heights (then absolute
    positions are states)."""
    heights = {V.height(r) for r in _road_names(model)}
    return bool(model.states) and any(st.expression.free_symbols & heights for st in model.states)


def _extremes(model: V.Model, expr) -> list[dict]:
    """The nominal point and the corners of the ranges of the parameters in ``expr``."""
    import itertools

    symbols = {p.symbol: p for p in model.parameters}
    used = [symbols[s] for s in sp.sympify(expr).free_symbols if s in symbols]
    nominal = {p.symbol: p.nominal for p in model.parameters}
    points = [nominal]
    if len(used) <= 8:
        for ends in itertools.product(*[(p.low, p.high) for p in used]):
            points.append({**nominal, **{p.symbol: x for p, x in zip(used, ends)}})
    return points


def check_element_signs(model: V.Model) -> None:
    """A damping, an inertance and a mass written as an expression stay nonnegative
    (a mass positive) over the declared ranges (checked at the nominal point and at
    the corners of the ranges of the parameters it uses).  A spring may be negative
    (a negative-stiffness device)."""
    units = {"damping": "N*s/m", "inertance": "kg", "mass": "kg", "inertia": "kg*m^2"}
    items = []
    for e in model.elements:
        if isinstance(e, V.Damper):
            items.append((f"element {e.name!r}", e.c, "damping"))
        elif isinstance(e, V.Inerter):
            items.append((f"element {e.name!r}", e.b, "inertance"))
        elif isinstance(e, V.Series):
            items.append((f"element {e.name!r}", e.c, "damping"))
        elif isinstance(e, V.Semiactive):
            items += [(f"element {e.name!r}", e.coff, "damping"), (f"element {e.name!r}", e.con, "damping")]
    for name, body in model.bodies.items():
        if not isinstance(body, (V.PointMass, V.RigidBody)):
            continue  # a massless node
        items.append((f"body {name!r}", body.mass, "mass"))
        if isinstance(body, V.RigidBody):
            items += [(f"body {name!r}", x, "inertia") for x in (body.pitch_inertia, body.roll_inertia) if x is not None]
    for what, value, kind in items:
        expr = sp.sympify(value)
        if isinstance(value, V.Parameter) or not (expr.free_symbols or expr.is_number):
            continue
        for point in _extremes(model, expr):
            x = expr.xreplace({s: sp.Float(v, 30) for s, v in point.items()})
            if not x.is_number or not x.is_real:
                continue
            x = float(x)
            if x < 0 or (kind in ("mass", "inertia") and x <= 0):
                at = ", ".join(f"{s} = {point[s]:g}" for s in sorted(expr.free_symbols, key=str))
                must = "positive" if kind in ("mass", "inertia") else "nonnegative"
                raise V.ModelError(f"{model.where}: {what}: its value {sp.sstr(expr)} is {x:g} {units[kind]}"
                                   f"{' at ' + at if at else ''}; a {kind} must be {must} over the declared ranges")


def check_design_names(model: V.Model) -> None:
    """A passive design's variable (``cs``) becomes an argument beside the other
    parameters: it needs a name of its own."""
    names = {p.name for p in model.parameters}
    for key, d in model.design.items():
        variable = getattr(d, "symbol_name", None)
        if variable is None:
            continue
        if variable in names:
            raise V.ModelError(f"{model.where}: design {key!r}: its variable name {variable!r} is a parameter's name; "
                               "give passive(..., name=...) a name of its own")
        why = reserved_parameter_name(variable)
        if why or not V._IDENTIFIER.match(variable):
            raise V.ModelError(f"{model.where}: design {key!r}: its variable name {variable!r} is reserved ({why or 'not an identifier'})")


def check_model(model: V.Model) -> None:
    """Every check that needs the description only."""
    check_names(model)
    check_design_names(model)
    check_element_signs(model)
    check_roads(model)
    check_elements(model)
    check_connected(model)
    check_damped(model)
    check_responses(model)


def check_derived(model: V.Model, ss) -> None:
    """Checks that need the state space: no response is identically zero."""
    for name in model.responses:
        if ss.C[name].is_zero_matrix and ss.D[name].is_zero_matrix and ss.E[name].is_zero_matrix:
            raise V.ModelError(f"{model.where}: response {name!r} is identically zero: nothing in the model moves it")


def check_transfer(model: V.Model, tf) -> None:
    """No response whose transfer function from every road is zero (it would be
    reported as a mean square of exactly 0)."""
    for name in model.responses:
        keys = [(name, road) for road in tf.roads]
        if all(k in tf.numerators and all(c == 0 for c in tf.numerators[k]) for k in keys):
            raise V.ModelError(f"{model.where}: response {name!r} is identically zero: no road moves it")


# --- kinds: each element slot takes a quantity of its unit ------------------------

def element_slots(e: V.Element) -> list[tuple[str, object, str]]:
    """``(slot, value, unit)`` of every value an element carries."""
    if isinstance(e, V.Spring):
        return [("stiffness", e.k, "N/m")]
    if isinstance(e, V.Damper):
        return [("damping", e.c, "N*s/m")]
    if isinstance(e, V.Inerter):
        return [("inertance", e.b, "kg")]
    if isinstance(e, V.Semiactive):
        return [("coff", e.coff, "N*s/m"), ("con", e.con, "N*s/m"), ("alpha", e.alpha, "1")]
    if isinstance(e, V.Series):
        return [("stiffness", e.k, "N/m"), ("damping", e.c, "N*s/m")]
    if isinstance(e, V.AntiRollBar):
        return [("torsional stiffness", e.k, "N*m/rad"), ("track", e.track, "m")]
    raise V.ModelError(f"unknown element kind {type(e).__name__}")


def check_element_kinds(model: V.Model) -> None:
    """Every element slot and body value holds a quantity of its unit (from the
    parameters' kinds: ``2 * ks`` is a stiffness, ``alpha * (con - coff)`` a damping);
    a :class:`ModelError` names the element, the slot and the parameters otherwise."""
    where = model.where
    units = {p.symbol: U.UNIT_EXPONENTS[p.unit] for p in model.parameters}
    kinds = {p.symbol: p for p in model.parameters}

    def check(what, slot, value, unit):
        if value is None:
            return
        expr = sp.sympify(value)
        if expr.is_Number:
            return  # a plain number is the slot's quantity in SI units (point_mass(240.0): 240 kg)
        try:
            got = U.expression_unit(expr, units)
        except U.UnitClash as clash:
            raise V.ModelError(f"{where}: {what}: its {slot} ({unit}) is {expr}, which is not a quantity: {clash}") from None
        if got is not None and tuple(got) != U.UNIT_EXPONENTS[unit]:
            params = ", ".join(f"{s} ({kinds[s].kind}, {kinds[s].unit})" for s in sorted(expr.free_symbols, key=str) if s in kinds)
            raise V.ModelError(f"{where}: {what}: its {slot} must be in {unit}, but {expr} is in {U.unit_words(tuple(got))}"
                             + (f" ({params})" if params else ""))

    for e in model.elements:
        for slot, value, unit in element_slots(e):
            check(f"element {e.name!r}", slot, value, unit)
    for name, body in model.bodies.items():
        if isinstance(body, V.PointMass):
            check(f"body {name!r}", "mass", body.mass, "kg")
        elif isinstance(body, V.RigidBody):
            check(f"body {name!r}", "mass", body.mass, "kg")
            check(f"body {name!r}", "pitch inertia", body.pitch_inertia, "kg*m^2")
            check(f"body {name!r}", "roll inertia", body.roll_inertia, "kg*m^2")
            for point, xy in body.points.items():
                for value in xy:
                    check(f"body {name!r} point {point!r}", "coordinate", value, "m")


# --- the description's own structure (names, points, roads, parameters, designs, responses) ---

def _symbols_of(expr) -> set:
    return set(sp.sympify(expr).free_symbols)


@dataclass(frozen=True)
class _FromExpression:
    """A parameter met only as a symbol inside an expression: resolved through the
    registry of declared parameters, after the parameters the model holds itself (the
    registry keeps the last declaration of a name, which may be another model's)."""

    parameter: object


def _collect(obj, found: list):
    """Every Parameter reachable in ``obj`` (elements, bodies, responses)."""
    if isinstance(obj, V.Parameter):
        found.append(obj)
    elif isinstance(obj, sp.Basic):
        found.extend(_FromExpression(V._DECLARED[s]) for s in obj.free_symbols if s in V._DECLARED)
    elif isinstance(obj, (list, tuple)):
        for x in obj:
            _collect(x, found)
    elif isinstance(obj, dict):
        for k, x in obj.items():
            _collect(k, found)
            _collect(x, found)
    elif hasattr(obj, "__dataclass_fields__") and not isinstance(obj, (V.Model, V.Weighting)):
        for f in obj.__dataclass_fields__:
            _collect(getattr(obj, f), found)


def _default_name(e: V.Element) -> str:
    kind = next(k for k, cls in V.ELEMENT_KINDS.items() if type(e) is cls)
    if isinstance(e, V.AntiRollBar):
        return f"{kind}({e.left[0]},{e.right[0]})"
    b = e.bpoint if isinstance(e, V.Inerter) else e.b
    return f"{kind}({e.a},{b})"


def check_description(model: V.Model) -> None:
    """Validate a model description; raise :class:`ModelError` naming what is wrong."""
    where = model.where
    if not isinstance(model.name, str) or not V._IDENTIFIER.match(model.name):
        raise V.ModelError(f"{where}: the model name must be an identifier (it names the generated module)")
    if not model.bodies:
        raise V.ModelError(f"{where}: no bodies")
    for name, body in model.bodies.items():
        if not isinstance(body, (V.PointMass, V.RigidBody, V.Node)):
            raise V.ModelError(f"{where}: body {name!r} is a {type(body).__name__}, not point_mass(...), rigid_body(...) or node()")
        if not isinstance(name, str) or not V._IDENTIFIER.match(name) or name == V.SKY:
            raise V.ModelError(f"{where}: body name {name!r} must be an identifier other than 'sky'")
        if isinstance(body, V.PointMass) and _is_zero(body.mass):
            raise V.ModelError(f"{where}: body {name!r} has zero mass: a massless point is node() "
                             "(a point_mass needs a mass that is not zero)")
    if all(isinstance(body, V.Node) for body in model.bodies.values()):
        raise V.ModelError(f"{where}: every body is a massless node(); a model needs a body with mass")
    _check_roads(model)
    # elements: known kinds, names, points; struts become plain elements and nodes
    _expand_struts(model)
    named = []
    for k, e in enumerate(model.elements):
        if type(e) not in V.ELEMENT_KINDS.values():
            raise V.ModelError(
                f"{where}: element {k} ({e!r}) is of unknown kind {type(e).__name__}; "
                f"expected one of {sorted(V.ELEMENT_KINDS)}"
            )
        if e.name is None:
            e = type(e)(**{**e.__dict__, "name": _default_name(e)})
        named.append(e)
    model.elements = named
    names = [e.name for e in model.elements]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise V.ModelError(f"{where}: element names {duplicates} are used twice; give them name=...")
    points = set(model.point_names())
    dofs = set(model.dof_names())
    for e in model.elements:
        for p in V.element_points(e):
            if p not in points:
                raise V.ModelError(f"{where}: element {e.name!r} attaches to {p!r}, which is not a point; points are {sorted(points)}")
    # parameters
    found: list = []
    _collect([model.bodies, model.elements, model.responses, model.design, model.states or [],
              [r.behind for r in model._road_inputs], _track_positions(model)], found)
    direct = [p for p in found if isinstance(p, V.Parameter)]
    known = {p.name for p in direct} | {p.name for p in (model.parameters or []) if isinstance(p, V.Parameter)}
    found = direct + [f.parameter for f in found if isinstance(f, _FromExpression) and f.parameter.name not in known]
    unique = sorted({id(p): p for p in found}.values(), key=lambda p: p.order)
    if model.parameters is None:
        model.parameters = unique
    else:
        for p in model.parameters:
            if not isinstance(p, V.Parameter):
                raise V.ModelError(f"{where}: parameters lists {p!r}, which is not a declared parameter")
        declared = {p.name for p in model.parameters}
        missing = [p.name for p in unique if p.name not in declared]
        if missing:
            raise V.ModelError(f"{where}: parameters {missing} are used but not listed in parameters=[...]")
    seen = {}
    for p in model.parameters:
        if p.name in seen and seen[p.name] is not p:
            raise V.ModelError(f"{where}: two different parameters are named {p.name!r}")
        seen[p.name] = p
    declared_symbols = {p.symbol for p in model.parameters}
    # every expression may use declared parameters only
    for e in model.elements:
        for value in V.element_values(e):
            stray = _symbols_of(value) - declared_symbols
            if stray:
                raise V.ModelError(f"{where}: element {e.name!r} uses {sorted(map(str, stray))}, which are not declared parameters")

    check_element_kinds(model)
    for name, body in model.bodies.items():
        if isinstance(body, V.Node):
            continue
        values = [body.mass] + ([body.pitch_inertia, body.roll_inertia] if isinstance(body, V.RigidBody) else [])
        if isinstance(body, V.RigidBody):
            values += [c for xy in body.points.values() for c in xy]
        for value in values:
            if value is not None and _symbols_of(value) - declared_symbols:
                raise V.ModelError(f"{where}: body {name!r} uses undeclared symbols {sorted(map(str, _symbols_of(value) - declared_symbols))}")
    _check_road_geometry(model, declared_symbols)
    # responses
    if not model.responses:
        raise V.ModelError(f"{where}: no responses")
    for name, r in model.responses.items():
        if not isinstance(name, str) or not V._IDENTIFIER.match(name):
            raise V.ModelError(f"{where}: response name {name!r} must be an identifier")
        _check_response(model, name, r, points, dofs)
    # design
    for key, d in model.design.items():
        if not V._IDENTIFIER.match(key):
            raise V.ModelError(f"{where}: design name {key!r} must be an identifier (it names optimal_{key})")
        if not isinstance(d, (V.Passive, V.Variable, V.Variables)):
            raise V.ModelError(f"{where}: design {key!r} is {d!r}, not passive(...), variable(...) or variables(...)")
        if isinstance(d, V.Variables):
            _check_variables(model, key, d)
        indices = d.indices or tuple(model.responses)
        unknown = [i for i in indices if i not in model.responses]
        if isinstance(d, V.Passive):
            unknown += [i for pair in d.combined.values() for i in pair if i not in model.responses]
            for pair in d.pairs:
                if not all(isinstance(x, V.Parameter) for x in pair) or len(pair) != 2:
                    raise V.ModelError(f"{where}: design {key!r}: passive() takes (coff, con) parameter pairs")
        if unknown:
            raise V.ModelError(f"{where}: design {key!r} names unknown responses {unknown}")
    if model.density in seen:
        raise V.ModelError(f"{where}: the road density {model.density!r} clashes with a parameter name")

    check_model(model)


def _check_roads(model) -> None:
    """Normalise ``model.roads`` to names (kept in ``model._road_inputs`` as
    :class:`Road` objects) and check names and tracks."""
    where = model.where
    if not model.roads:
        raise V.ModelError(f"{where}: no road input")
    # a re-check sees names only: keep the Road objects of the first check
    previous = {r.name: r for r in getattr(model, "_road_inputs", ())}
    inputs = []
    for entry in model.roads:
        if isinstance(entry, str):
            entry = previous.get(entry) or V.Road(entry)
        if not isinstance(entry, V.Road):
            raise V.ModelError(f"{where}: road {entry!r} is neither a name nor road(...)")
        name = entry.name
        if not isinstance(name, str) or not V._IDENTIFIER.match(name) or name in model.bodies or name == V.SKY:
            raise V.ModelError(f"{where}: road name {name!r} must be an identifier distinct from the bodies and 'sky'")
        if not isinstance(entry.track_name, str) or not V._IDENTIFIER.match(entry.track_name):
            raise V.ModelError(f"{where}: road {name!r}: track name {entry.track_name!r} must be an identifier")
        inputs.append(entry)
    names = [r.name for r in inputs]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise V.ModelError(f"{where}: road names {twice} are used twice")
    if model.tracks is not None:
        if isinstance(model.tracks, str) or not isinstance(model.tracks, (list, tuple, dict)):
            raise V.ModelError(f"{where}: tracks={model.tracks!r} must be a list of track names or a dict "
                             "of name -> lateral position (m)")
        declared = list(model.tracks)
        for t in declared:
            if not isinstance(t, str) or not V._IDENTIFIER.match(t):
                raise V.ModelError(f"{where}: track name {t!r} must be an identifier")
        twice = sorted({t for t in declared if declared.count(t) > 1})
        if twice:
            raise V.ModelError(f"{where}: track names {twice} are declared twice")
        for r in inputs:
            if r.track_name not in declared:
                raise V.ModelError(f"{where}: road {r.name!r} runs on track {r.track_name!r}, which is not "
                                 f"declared; tracks are {declared}")
    model._road_inputs = tuple(inputs)
    model.roads = names


def _track_positions(model) -> list:
    return list(model.tracks.values()) if isinstance(model.tracks, dict) else []


def _check_road_geometry(model, declared_symbols) -> None:
    """``behind`` >= 0 in length parameters; track positions in declared parameters."""
    where = model.where
    lengths = {p.symbol for p in model.parameters if p.kind == "length"}
    for r in model._road_inputs:
        try:
            behind = sp.sympify(r.behind)
        except (sp.SympifyError, TypeError):
            raise V.ModelError(f"{where}: road {r.name!r}: behind={r.behind!r} is not a number or an expression") from None
        stray = behind.free_symbols - lengths
        if stray:
            raise V.ModelError(f"{where}: road {r.name!r}: behind uses {sorted(map(str, stray))}, which are not "
                             "declared length parameters")
        if not behind.is_real or behind.is_nonnegative is not True:
            raise V.ModelError(f"{where}: road {r.name!r}: behind={behind} must be a distance >= 0 behind the first "
                             "axle for every value of its parameters")
    for t, y in zip(model.tracks or (), _track_positions(model)):
        try:
            stray = _symbols_of(y) - declared_symbols
        except (sp.SympifyError, TypeError):
            raise V.ModelError(f"{where}: track {t!r}: position {y!r} is not a number or an expression") from None
        if stray:
            raise V.ModelError(f"{where}: track {t!r}: position uses {sorted(map(str, stray))}, which are not "
                             "declared parameters")


def _is_zero(value) -> bool:
    try:
        return sp.sympify(value) == 0
    except (sp.SympifyError, TypeError):
        return False


def _expand_struts(model: V.Model) -> None:
    """Replace every :class:`Strut` of ``model.elements`` by its plain elements and add
    its massless nodes to ``model.bodies``; ``model.struts`` maps each strut's name to
    ``(strut, names of its elements attached to its first point)`` (its tension is
    their sum)."""
    where = model.where
    if not any(isinstance(e, V.Strut) for e in model.elements):
        return
    out, bodies = [], dict(model.bodies)
    for k, e in enumerate(model.elements):
        if not isinstance(e, V.Strut):
            out.append(e)
            continue
        if e.name is None:
            e = V.Strut(f"strut({e.a},{e.b})", e.network, e.a, e.b)
        if e.name in model.struts or e.name in {x.name for x in model.elements if not isinstance(x, V.Strut)}:
            raise V.ModelError(f"{where}: strut name {e.name!r} is used twice; give them name=...")
        elements, nodes = V.expand_strut(e, model.roads)
        clash = sorted(set(nodes) & set(bodies))
        if clash:
            raise V.ModelError(f"{where}: strut {e.name!r}: its node names {clash} are body names")
        bodies.update(nodes)
        out += elements
        model.struts[e.name] = (e, tuple(x.name for x in elements if V.element_points(x)[0] == e.a))
    model.bodies = bodies
    model.elements = out


def _check_variables(model, key, d):
    """A joint design: each member a declared positive or nonnegative parameter or a
    passive pair, no parameter twice."""
    where = model.where
    if not d.members:
        raise V.ModelError(f"{where}: design {key!r}: variables() needs at least one parameter")
    used, names = [], []
    for m in d.members:
        if isinstance(m, V.Passive):
            if not all(len(p) == 2 and all(isinstance(x, V.Parameter) for x in p) for p in m.pairs):
                raise V.ModelError(f"{where}: design {key!r}: passive() takes (coff, con) parameter pairs")
            used += [x for pair in m.pairs for x in pair]
            names.append(m.symbol_name)
        elif isinstance(m, V.Parameter):
            if m.domain not in ("positive", "nonnegative"):
                raise V.ModelError(f"{where}: design {key!r}: variable {m.name!r} is {V.DOMAIN_WORDS[m.domain]}; "
                                 "variables() takes positive or nonnegative parameters (use variable() for a fraction)")
            used.append(m)
            names.append(m.name)
        else:
            raise V.ModelError(f"{where}: design {key!r}: variables() takes parameters or passive(coff, con) pairs, "
                             f"not {m!r}")
    declared = {p.name for p in model.parameters}
    for p in used:
        if not isinstance(p, V.Parameter) or p.name not in declared:
            raise V.ModelError(f"{where}: design {key!r}: {getattr(p, 'name', p)!r} is not a parameter of the model")
    twice = sorted({p.name for p in used if [q.name for q in used].count(p.name) > 1} | {n for n in names if names.count(n) > 1})
    if twice:
        raise V.ModelError(f"{where}: design {key!r} names {twice} more than once")


def _check_response(model, name, r, points, dofs):
    where = model.where
    if type(r) not in V.RESPONSE_KINDS.values():
        raise V.ModelError(f"{where}: response {name!r} is of unknown kind {type(r).__name__}; expected one of {sorted(V.RESPONSE_KINDS)}")
    if isinstance(r, (V.Acceleration, V.Velocity, V.Displacement)):
        if r.point not in points | dofs or r.point == V.SKY:
            raise V.ModelError(f"{where}: response {name!r} refers to {r.point!r}, which is not a body point or degree of freedom")
    elif isinstance(r, V.Deflection):
        for p in (r.a, r.b):
            if p not in points:
                raise V.ModelError(f"{where}: response {name!r} refers to {p!r}, which is not a point")
    elif isinstance(r, V.Force):
        if r.element not in [e.name for e in model.elements] and r.element not in model.struts:
            raise V.ModelError(f"{where}: response {name!r} refers to element {r.element!r}, which does not exist")
    elif isinstance(r, V.Weighted):
        if not isinstance(r.weighting, V.Weighting):
            raise V.ModelError(f"{where}: response {name!r}: weighted() needs a Weighting, got {r.weighting!r}")
        if r.base is None or isinstance(r.base, V.Weighted):
            raise V.ModelError(f"{where}: response {name!r}: weighted() needs one unweighted base response")
        _check_response(model, name, r.base, points, dofs)
