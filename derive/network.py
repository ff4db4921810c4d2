"""Elements -> mass-matrix equations of motion -> states chosen from the network ->
state space (A, B) -> output maps (C, D).

Knows mechanics, never a particular car.  For a :class:`derive.vocabulary.Model`:

1. **Coordinates.**  One per point mass (its height, m) and per rigid-body degree of
   freedom (heave m; pitch and roll rad, small angles).  A rigid body's point at
   ``(x, y)`` (forward, right of the centre of mass) moves up by
   ``z - x theta + y phi``.
2. **Equations of motion** in mass-matrix form ``M q'' = F(q, q', r, r', e)``: each
   element contributes through its stretch ``sigma`` (a linear form in the heights
   of its points): a spring ``k`` the force ``-k sigma d(sigma)/dq``, a damper the
   same with ``c d(sigma)/dt``, an inerter ``b`` the mass ``b (d sigma/dq)^T (d sigma/dq)``
   (so it needs no special case), a spring-damper series element its internal force
   ``k e`` with ``e' = sigma' - (k/c) e``.  The semiactive damper expands into its
   three dampers (section 2.4).  ``r`` are the road heights.
   A massless node (:func:`derive.vocabulary.node`, or a strut's junction) is a
   coordinate of no mass.  :func:`reduced` solves for the nodes held by springs alone
   (statics) or by inerters alone (their balance of accelerations); a node with an
   inerter keeps a row of the mass matrix; a node held by dampers (and springs) has a
   zero row, and its rate follows from its force balance ``C_dd h' = ...``.  The
   impedance form keeps every node a coordinate: ``det Z`` is then the characteristic
   polynomial times what the solved nodes add (a constant for springs alone, ``s^2``
   per node for inerters alone), which every numerator shares and
   :mod:`derive.transfer` cancels (the roots at ``s = 0``, the common content).
3. **States**, chosen from the network unless the model declares a basis: the
   deflections across the springs (a basis of their dependence on the coordinates;
   the remaining springs are combinations of these and, where the bodies cannot
   follow every road, of road heights), the rates of the coordinates with inertia,
   and one internal state per series element.
4. **State space** ``x' = A x + B v + L r`` with ``v`` the road velocities (the
   white-noise inputs) and ``r`` the road heights (present only where a stretch
   depends on the roads beyond the states); outputs ``y = C x + D v + E r``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import vocabulary as V

__all__ = ["Network", "StateSpace", "build", "reduced", "state_space"]


@dataclass(frozen=True)
class Stretch:
    """An element's stretch as a linear form: ``sum q_coeffs * q + sum r_coeffs * r``."""

    element: str
    kind: str  # "spring", "damper", "inerter", "series"
    coefficient: sp.Expr  # k, c or b
    form: sp.Expr  # in the coordinate and road height symbols
    damping: sp.Expr = sp.Integer(0)  # series: c
    ends: tuple = ()  # series: the heights of its two points


@dataclass(frozen=True, eq=False)
class Network:
    """Coordinates, point kinematics and element stretches of one model."""

    model: V.Model
    coordinates: tuple[str, ...]
    q: tuple[sp.Symbol, ...]
    qdot: tuple[sp.Symbol, ...]
    inertia: tuple[sp.Expr, ...]
    roads: tuple[str, ...]
    r: tuple[sp.Symbol, ...]
    rdot: tuple[sp.Symbol, ...]
    heights: dict  # point or dof -> linear form in q and r
    stretches: tuple[Stretch, ...]
    nodes: tuple[str, ...] = ()  # the massless nodes among the coordinates
    eliminated: tuple[str, ...] = ()  # nodes held by springs alone, solved for (state space only)

    def rate(self, form: sp.Expr) -> sp.Expr:
        """d/dt of a linear form in q and r: the same form in q' and r'."""
        return form.xreplace({**dict(zip(self.q, self.qdot)), **dict(zip(self.r, self.rdot))})

    def jacobian_q(self, form: sp.Expr) -> list[sp.Expr]:
        return [sp.diff(form, x) for x in self.q]

    def jacobian_r(self, form: sp.Expr) -> list[sp.Expr]:
        return [sp.diff(form, x) for x in self.r]


def _sym(expr) -> sp.Expr:
    return sp.sympify(expr)


def build(model: V.Model) -> Network:
    """Coordinates, point heights and element stretches of ``model``."""
    coordinates, inertia, heights = [], [], {}
    for name, body in model.bodies.items():
        if isinstance(body, V.Node):
            coordinates.append(name)
            inertia.append(sp.Integer(0))
        elif isinstance(body, V.PointMass):
            coordinates.append(name)
            inertia.append(_sym(body.mass))
        else:
            coordinates.append(f"{name}.heave")
            inertia.append(_sym(body.mass))
            if body.pitch_inertia is not None:
                coordinates.append(f"{name}.pitch")
                inertia.append(_sym(body.pitch_inertia))
            if body.roll_inertia is not None:
                coordinates.append(f"{name}.roll")
                inertia.append(_sym(body.roll_inertia))
    q = tuple(V.height(c) for c in coordinates)
    qdot = tuple(V.rate(c) for c in coordinates)
    index = dict(zip(coordinates, q))
    for name, body in model.bodies.items():
        if isinstance(body, (V.PointMass, V.Node)):
            heights[name] = index[name]
            continue
        z = index[f"{name}.heave"]
        theta = index.get(f"{name}.pitch", sp.Integer(0))
        phi = index.get(f"{name}.roll", sp.Integer(0))
        heights[name] = z
        for dof in ("heave", "pitch", "roll"):
            if f"{name}.{dof}" in index:
                heights[f"{name}.{dof}"] = index[f"{name}.{dof}"]
        for point, (x, y) in body.points.items():
            x, y = _sym(x), _sym(y)
            if (x != 0 and f"{name}.pitch" not in index) or (y != 0 and f"{name}.roll" not in index):
                raise V.ModelError(
                    f"{model.where}: point {name}.{point} is off the centre of mass in a direction the body "
                    "cannot rotate (give pitch_inertia / roll_inertia)"
                )
            heights[f"{name}.{point}"] = sp.expand(z - x * theta + y * phi)
    r = tuple(V.height(road) for road in model.roads)
    rdot = tuple(V.rate(road) for road in model.roads)
    heights.update(dict(zip(model.roads, r)))
    heights[V.SKY] = sp.Integer(0)
    stretches = []
    for e in model.elements:
        stretches += _stretches(model, e, heights)
    nodes = tuple(name for name, body in model.bodies.items() if isinstance(body, V.Node))
    net = Network(model, tuple(coordinates), q, qdot, tuple(inertia), tuple(model.roads), r, rdot, heights,
                  tuple(stretches), nodes)
    if nodes:
        _check_nodes(net)
    return net


def _stretches(model: V.Model, e: V.Element, h: dict) -> list[Stretch]:
    """The elementary stretches of one element (a semiactive damper is three)."""
    if isinstance(e, V.Spring):
        return [Stretch(e.name, "spring", _sym(e.k), sp.expand(h[e.a] - h[e.b]))]
    if isinstance(e, V.Damper):
        return [Stretch(e.name, "damper", _sym(e.c), sp.expand(h[e.a] - h[e.b]))]
    if isinstance(e, V.Inerter):
        return [Stretch(e.name, "inerter", _sym(e.b), sp.expand(h[e.a] - h[e.bpoint]))]
    if isinstance(e, V.Semiactive):
        coff, con, alpha = _sym(e.coff), _sym(e.con), _sym(e.alpha)
        return [
            Stretch(e.name, "damper", coff, sp.expand(h[e.a] - h[e.b])),
            Stretch(f"{e.name}:skyhook", "damper", alpha * (con - coff), sp.expand(h[e.a])),
            Stretch(f"{e.name}:groundhook", "damper", (1 - alpha) * (con - coff), sp.expand(h[e.b])),
        ]
    if isinstance(e, V.Series):
        c = _sym(e.c)
        if not c.is_positive:
            raise V.ModelError(
                f"{model.where}: series element {e.name!r}: its damper {c} must be declared positive "
                "(damping(..., positive=True)); a zero damper would remove the element's state"
            )
        return [Stretch(e.name, "series", _sym(e.k), sp.expand(h[e.a] - h[e.b]), c, (h[e.a], h[e.b]))]
    if isinstance(e, V.AntiRollBar):
        (la, lb), (ra, rb) = e.left, e.right
        form = ((h[la] - h[lb]) - (h[ra] - h[rb])) / _sym(e.track)
        return [Stretch(e.name, "spring", _sym(e.k), sp.expand(form))]
    raise V.ModelError(f"{model.where}: unknown element kind {type(e).__name__}")


# --- massless nodes ------------------------------------------------------------------

def _held_by(net: Network, index: int) -> list[Stretch]:
    x = net.q[index]
    return [st for st in net.stretches if sp.diff(st.form, x) != 0]


def _node_kinds(net: Network) -> dict:
    """Per massless node, the kinds of the elements that attach to it."""
    out = {}
    for name in net.nodes:
        i = net.coordinates.index(name)
        out[name] = {st.kind for st in _held_by(net, i)}
    return out


def _block(net: Network, names, kind: str) -> sp.Matrix:
    """``sum v g g^T`` over the ``kind`` stretches, ``g`` their gradients in the
    heights of the nodes ``names`` (v: k, c or b)."""
    xs = [net.q[net.coordinates.index(n)] for n in names]
    out = sp.zeros(len(xs), len(xs))
    for st in net.stretches:
        if st.kind == kind:
            g = sp.Matrix([sp.diff(st.form, x) for x in xs])
            out += st.coefficient * g * g.T
    return out.applyfunc(sp.expand)


def _loose(names, matrix: sp.Matrix) -> list[str]:
    """The nodes a singular ``matrix`` leaves free (nonzero in a null vector)."""
    free = set()
    for v in matrix.nullspace(simplify=True):
        free |= {n for n, x in zip(names, v) if sp.simplify(x) != 0}
    return sorted(free) or list(names)


def _require_regular(net: Network, names, matrix: sp.Matrix, held: str, declare: str) -> None:
    """``matrix`` (a node block of stiffness, damping or inertance) must be positive
    definite by the parameters' assumptions, else a ModelError naming the nodes."""
    where = net.model.where
    if not names:
        return
    det = sp.factor(matrix.det(method="berkowitz"))
    if det == 0:
        free = _loose(names, matrix)
        raise V.ModelError(
            f"{where}: massless node(s) {free} held {held} only among massless nodes: nothing fixes "
            "where they are (a floating or looping group of massless nodes); connect them to a body, a road or the sky"
        )
    if not det.is_positive:
        kind = {"springs": "spring", "dampers": "damper", "inerters": "inerter"}[declare]
        xs = [net.q[net.coordinates.index(n)] for n in names]
        weak = sorted({str(st.coefficient) for st in net.stretches if st.kind == kind
                       and any(sp.diff(st.form, x) != 0 for x in xs) and not st.coefficient.is_positive})
        raise V.ModelError(
            f"{where}: massless node(s) {sorted(names)}: the {declare} that hold them may vanish ({', '.join(weak)}); "
            f"declare them positive ({'damping' if declare == 'dampers' else 'inertance' if declare == 'inerters' else 'stiffness'}"
            "(..., positive=True)): a zero would leave a node that nothing holds"
        )


def _check_nodes(net: Network) -> None:
    """Every massless node is held: by an inerter (then it has a mass-matrix row), by
    a damper (a first-order node) or by springs or inerters alone (solved for)."""
    where = net.model.where
    kinds = _node_kinds(net)
    for name, k in kinds.items():
        if not k:
            raise V.ModelError(f"{where}: massless node {name!r}: nothing holds it (no element attaches to it)")
        if "series" in k:
            raise V.ModelError(
                f"{where}: massless node {name!r}: a series(k, c, a, b) element attaches to it; write "
                "strut(series(spring(k), damper(c)), a, b) instead (its node is then a node like any other)"
            )
    springs_only = [n for n, k in kinds.items() if k == {"spring"}]
    inerters_only = [n for n, k in kinds.items() if k == {"inerter"}]
    dampers = [n for n, k in kinds.items() if "damper" in k and "inerter" not in k]
    _require_regular(net, springs_only, _block(net, springs_only, "spring"), "by springs", "springs")
    _require_regular(net, inerters_only, _block(net, inerters_only, "inerter"), "by inerters", "inerters")
    _require_regular(net, dampers, _block(net, dampers, "damper"), "by dampers", "dampers")
    inertial = [n for n, k in kinds.items() if "inerter" in k and k != {"inerter"}]
    if inertial:
        # the mass matrix over the bodies and these nodes (inerter-only nodes solved first)
        eom = equations_of_motion(reduced(net))
        red = reduced(net)
        idx = [i for i, c in enumerate(red.coordinates) if c in inertial]
        rows = [i for i in range(len(red.q)) if any(eom.M[i, j] != 0 for j in range(len(red.q)))]
        M = eom.M.extract(rows, rows)
        det = sp.factor(M.det(method="berkowitz"))
        names = [red.coordinates[i] for i in rows]
        if det == 0:
            free = [n for n in _loose(names, M) if n in inertial]
            raise V.ModelError(
                f"{where}: massless node(s) {free or inertial}: an inerter joins massless nodes that no chain of "
                "inerters ties to a body or the sky (a loop of inerters, or an inerter between two springs), so the "
                "mass matrix is singular and their accelerations are not determined; a strut orders its series "
                "connections to avoid this (write the network as strut(...))"
            )
        if not det.is_positive and idx:
            weak = sorted({str(st.coefficient) for st in red.stretches if st.kind == "inerter" and not st.coefficient.is_positive})
            raise V.ModelError(
                f"{where}: massless node(s) {sorted(inertial)}: the inerters that give them inertia may vanish "
                f"({', '.join(weak)}); "
                "declare them positive (inertance(..., positive=True)): a zero would leave a node without inertia"
            )


def _solved_nodes(net: Network, names, kind: str) -> dict:
    """Heights of the nodes ``names`` that only ``kind`` elements hold: their force
    balance ``sum v sigma d(sigma)/dh = 0`` solved (springs: statics; inerters: the
    balance of accelerations, integrated twice from rest)."""
    xs = [net.q[net.coordinates.index(n)] for n in names]
    balance = []
    for x in xs:
        total = sp.Integer(0)
        for st in net.stretches:
            if st.kind == kind:
                total += st.coefficient * st.form * sp.diff(st.form, x)
        balance.append(sp.expand(total))
    A, b = sp.linear_eq_to_matrix(balance, xs)
    solution = A.LUsolve(b)
    out = {}
    for x, value in zip(xs, solution):
        value = sp.expand(value)
        others = sorted(value.free_symbols & (set(net.q) | set(net.r)), key=str)
        out[x] = sp.Add(*[sp.factor(sp.cancel(value.coeff(v))) * v for v in others])
    return out


@lru_cache(maxsize=None)
def reduced(net: Network) -> Network:
    """``net`` with the massless nodes held by springs alone or by inerters alone
    solved for (their heights become forms in the other coordinates and the roads):
    the coordinates of the state space.  The other nodes stay coordinates (an
    inerter's node has a mass-matrix row, a damper's node a zero one)."""
    if not net.nodes:
        return net
    kinds = _node_kinds(net)
    solved = {}
    for kind in ("spring", "inerter"):
        names = [n for n, k in kinds.items() if k == {kind}]
        if names:
            solved.update(_solved_nodes(net, names, kind))
    if not solved:
        return net
    keep = [i for i, x in enumerate(net.q) if x not in solved]
    heights = {p: sp.expand(f.xreplace(solved)) for p, f in net.heights.items()}
    model = net.model
    stretches = []
    for e in model.elements:
        stretches += _stretches(model, e, heights)
    eliminated = tuple(c for c, x in zip(net.coordinates, net.q) if x in solved)
    return Network(model, tuple(net.coordinates[i] for i in keep), tuple(net.q[i] for i in keep),
                   tuple(net.qdot[i] for i in keep), tuple(net.inertia[i] for i in keep), net.roads, net.r, net.rdot,
                   heights, tuple(stretches), tuple(n for n in net.nodes if n not in eliminated), eliminated)


# --- equations of motion ---------------------------------------------------------

@dataclass(frozen=True, eq=False)
class EquationsOfMotion:
    """``M q'' = F`` with ``F`` linear in q, q', r, r' and the series states ``e``;
    ``e' = series_rates``."""

    M: sp.Matrix
    F: sp.Matrix
    e: tuple[sp.Symbol, ...]
    series_rates: tuple[sp.Expr, ...]


@lru_cache(maxsize=None)
def equations_of_motion(net: Network) -> EquationsOfMotion:
    """Newton-Euler balances of every coordinate from the element stretches
    (virtual work: a force ``f`` along a stretch acts on coordinate ``q_i`` with
    ``-f d(sigma)/dq_i``)."""
    n = len(net.q)
    M = sp.diag(*net.inertia) if n else sp.zeros(0, 0)
    M = sp.Matrix(M)
    F = sp.zeros(n, 1)
    e_symbols, e_rates = [], []
    for st in net.stretches:
        g = sp.Matrix(net.jacobian_q(st.form))
        if st.kind == "spring":
            F -= st.coefficient * st.form * g
        elif st.kind == "damper":
            F -= st.coefficient * net.rate(st.form) * g
        elif st.kind == "inerter":
            if any(c != 0 for c in net.jacobian_r(st.form)):
                raise V.ModelError(
                    f"{net.model.where}: inerter {st.element!r} is attached to a road: its force would follow "
                    "the road's acceleration, the derivative of the white-noise velocity (not supported)"
                )
            M += st.coefficient * g * g.T
        elif st.kind == "series":
            e = sp.Symbol(f"e[{st.element}]", real=True)
            e_symbols.append(e)
            F -= st.coefficient * e * g
            e_rates.append(sp.expand(net.rate(st.form) - st.coefficient / st.damping * e))
    return EquationsOfMotion(sp.ImmutableMatrix(M), sp.ImmutableMatrix(F.applyfunc(sp.expand)), tuple(e_symbols), tuple(e_rates))


# --- states and the state space ----------------------------------------------------

@dataclass(frozen=True, eq=False)
class StateSpace:
    """``x' = A x + B v + L r``, ``y = C[y] x + D[y] v + E[y] r`` for every response.

    ``v``: road velocities (m/s, one column per road); ``r``: road heights (m), only
    where needed (``L`` and ``E`` are then not all zero, and ``displacement_inputs``
    is True).  ``states``: ``(name, description)`` per state; ``expressions``: each
    state in the heights and rates of :mod:`derive.vocabulary`."""

    A: sp.ImmutableMatrix
    B: sp.ImmutableMatrix
    L: sp.ImmutableMatrix
    C: dict
    D: dict
    E: dict
    states: tuple
    expressions: tuple
    roads: tuple
    declared: bool

    @property
    def displacement_inputs(self) -> bool:
        return any(x != 0 for x in self.L) or any(x != 0 for m in self.E.values() for x in m)


def _coefficients(form: sp.Expr, symbols) -> sp.Matrix:
    return sp.Matrix([[sp.diff(form, x) for x in symbols]])


def _solve_in_span(where: str, what: str, target: sp.Matrix, basis: sp.Matrix) -> sp.Matrix:
    """Row ``t`` with ``target = t * basis`` (exact), or an error naming ``what``."""
    if basis.rows == 0:
        if any(x != 0 for x in target):
            raise V.ModelError(f"{where}: {what} is not determined by the states")
        return sp.zeros(1, 0)
    t = sp.Matrix(sp.symbols(f"t0:{basis.rows}"))
    eqs = list(sp.expand(t.T * basis - target))
    solution = sp.solve(eqs, list(t), dict=True)
    if not solution:
        raise V.ModelError(f"{where}: {what} is not a combination of the position states")
    values = solution[0]
    return sp.Matrix([[sp.factor(values.get(x, 0)) for x in t]])


def _independent_rows(rows: list[sp.Matrix]) -> list[int]:
    """Indices of a maximal linearly independent subset, greedily in order."""
    chosen, current = [], None
    for k, row in enumerate(rows):
        trial = row if current is None else current.col_join(row)
        if trial.rank(simplify=True) > (0 if current is None else current.rows):
            chosen.append(k)
            current = trial
    return chosen


def _auto_states(net: Network, inertial) -> list[V.State]:
    """The engine's basis: spring deflections whose coordinate parts are independent
    (in element order), then the rates of the coordinates with inertia (``inertial``:
    their indices; a massless node held by dampers has no rate state)."""
    springs = [st for st in net.stretches if st.kind == "spring"]
    rows = [_coefficients(st.form, net.q) for st in springs]
    chosen = _independent_rows(rows)
    out = []
    seen_forms = set()
    for k in chosen:
        st = springs[k]
        if st.form in seen_forms:
            continue
        seen_forms.add(st.form)
        out.append(V.State(f"deflection[{st.element}]", st.form, f"deflection of {st.element}, m"))
    for c, qd in [(net.coordinates[i], net.qdot[i]) for i in inertial]:
        unit = "rad/s" if c.endswith((".pitch", ".roll")) else "m/s"
        out.append(V.State(f"rate[{c}]", qd, f"rate of {c}, {unit}"))
    return out


#: Stands for the acceleration of a massless node without inerter (not a response).
_MASSLESS_ACCELERATION = sp.Symbol("acceleration[massless node]")


def _point_form(net: Network, point: str) -> sp.Expr:
    if point not in net.heights:
        raise V.ModelError(f"{net.model.where}: no point or degree of freedom {point!r}")
    return net.heights[point]


@lru_cache(maxsize=None)
def state_space(net: Network) -> StateSpace:
    """Derive ``A, B, L`` and every response's ``C, D, E`` (see :class:`StateSpace`)."""
    net = reduced(net)
    model = net.model
    where = model.where
    eom = equations_of_motion(net)
    n_q = len(net.q)
    # coordinates with inertia (bodies, nodes with inerters) and massless nodes held by dampers
    inertial = [i for i in range(n_q) if any(eom.M[i, j] != 0 for j in range(n_q))]
    massless = [i for i in range(n_q) if i not in inertial]
    qdot_i = [net.qdot[i] for i in inertial]
    qdot_d = [net.qdot[i] for i in massless]
    declared = model.states is not None
    states = list(model.states) if declared else _auto_states(net, inertial)
    # the declared expressions are in h[point] / v[point]: map them to coordinates
    to_q = {V.height(p): f for p, f in net.heights.items() if p != V.SKY}
    to_q.update({V.rate(p): net.rate(f) for p, f in net.heights.items() if p != V.SKY})
    e_names = {sp.Symbol(f"e[{st.element}]", real=True) for st in net.stretches if st.kind == "series"}
    exprs = [sp.expand(st.expression.xreplace(to_q)) for st in states]
    allowed = set(net.q) | set(net.qdot) | set(net.r) | set(net.rdot) | {p.symbol for p in model.parameters}
    stray = [st.name for st, x in zip(states, exprs) if x.free_symbols - allowed]
    if stray:
        raise V.ModelError(f"{where}: states {stray} use symbols that are not heights or rates of points")
    position, velocity = [], []
    for st, x in zip(states, exprs):
        in_q = any(sp.diff(x, v) != 0 for v in net.q)
        in_v = any(sp.diff(x, v) != 0 for v in net.qdot + net.rdot)
        if in_q and in_v:
            raise V.ModelError(f"{where}: state {st.name!r} mixes positions and rates")
        if any(sp.diff(x, v) != 0 for v in net.rdot):
            raise V.ModelError(f"{where}: state {st.name!r} depends on a road velocity, which is an input")
        (velocity if in_v else position).append((st, x))
    # internal states of series elements come last, always
    series = [st for st in net.stretches if st.kind == "series"]
    series_states = [V.State(f"force[{st.element}]", sp.Symbol(f"e[{st.element}]", real=True),
                             f"deflection of the spring of {st.element}, m") for st in series]
    P_q = sp.Matrix.vstack(*[_coefficients(x, net.q) for _, x in position]) if position else sp.zeros(0, len(net.q))
    P_r = sp.Matrix.vstack(*[_coefficients(x, net.r) for _, x in position]) if position else sp.zeros(0, len(net.r))
    if P_q.rows and P_q.rank(simplify=True) < P_q.rows:
        raise V.ModelError(f"{where}: the position states are not independent")
    for st, x in velocity:
        if any(sp.diff(x, v) != 0 for v in qdot_d):
            raise V.ModelError(f"{where}: state {st.name!r} uses the rate of a massless node without inerter "
                               "(a first-order node: its rate follows from the others)")
    V_q = sp.Matrix.vstack(*[_coefficients(x, qdot_i) for _, x in velocity]) if velocity else sp.zeros(0, len(qdot_i))
    if V_q.shape != (len(qdot_i), len(qdot_i)) or V_q.rank(simplify=True) < len(qdot_i):
        raise V.ModelError(f"{where}: the velocity states must determine every coordinate rate "
                           f"({len(qdot_i)} coordinates with inertia, {V_q.rows} velocity states)")
    V_inv = V_q.inv()
    xs = sp.symbols(f"x0:{len(states) + len(series)}", real=True)
    kind = {id(st): ("position" if any(st is p for p, _ in position) else "velocity") for st in states}
    order = list(states) + series_states
    x_pos = sp.Matrix([x for st, x in zip(states, xs) if kind[id(st)] == "position"])
    x_vel = sp.Matrix([x for st, x in zip(states, xs) if kind[id(st)] == "velocity"])
    x_ser = sp.Matrix(xs[len(states):])
    qdot_of_x = dict(zip(qdot_i, V_inv * x_vel))

    def position_form(form: sp.Expr, what: str) -> sp.Expr:
        """A linear form in q and r in terms of the position states and r."""
        t = _solve_in_span(where, what, _coefficients(form, net.q), P_q)
        if P_q.rows:
            road = _coefficients(form, net.r) - t * P_r
        else:
            road = _coefficients(form, net.r)
        road = road.applyfunc(lambda z: sp.factor(sp.cancel(z)))
        return sp.expand((t * x_pos)[0, 0] if P_q.rows else 0) + sum(c * r for c, r in zip(road, net.r))

    def rates(expr: sp.Expr) -> sp.Expr:
        return sp.expand(expr.xreplace(qdot_of_x))

    if massless:
        # the force balance of the massless nodes held by dampers: C_dd qdot_d = the rest
        balance = sp.zeros(len(massless), 1)
        for st in net.stretches:
            g = sp.Matrix([sp.diff(st.form, net.q[i]) for i in massless])
            if st.kind == "spring":
                balance -= st.coefficient * position_form(st.form, f"the deflection of {st.element}") * g
            elif st.kind == "damper":
                balance -= st.coefficient * rates(net.rate(st.form)) * g
        C_dd, rest = sp.linear_eq_to_matrix(list(balance.applyfunc(sp.expand)), qdot_d)
        solved = C_dd.LUsolve(rest)
        qdot_of_x.update({v: sp.expand(x) for v, x in zip(qdot_d, solved)})

    # forces in states: substitute every stretch
    subs_forms = {}
    # the forces of eom.F, written through the states: each stretch in position states
    F_states = sp.zeros(len(net.q), 1)
    for st in net.stretches:
        g = sp.Matrix(net.jacobian_q(st.form))
        if st.kind == "spring":
            key = st.form
            if key not in subs_forms:
                subs_forms[key] = position_form(st.form, f"the deflection of {st.element}")
            F_states -= st.coefficient * subs_forms[key] * g
        elif st.kind == "damper":
            F_states -= st.coefficient * rates(net.rate(st.form)) * g
        elif st.kind == "series":
            e = sp.Symbol(f"e[{st.element}]", real=True)
            F_states -= st.coefficient * e * g
    e_to_x = dict(zip([sp.Symbol(f"e[{st.element}]", real=True) for st in series], list(x_ser)))
    Minv = eom.M.extract(inertial, inertial).inv()
    accel_i = (Minv * F_states.extract(inertial, [0])).applyfunc(lambda z: sp.expand(z.xreplace(e_to_x)))
    accel = sp.Matrix([_MASSLESS_ACCELERATION] * n_q)
    for k, i in enumerate(inertial):
        accel[i] = accel_i[k]
    rhs = []
    for st, x in zip(states, exprs):
        if kind[id(st)] == "position":
            rhs.append(rates(net.rate(x)))
        else:
            rhs.append(sp.expand((_coefficients(x, net.qdot) * accel)[0, 0]))
    for st in series:
        rhs.append(sp.expand(rates(net.rate(st.form)) - st.coefficient / st.damping * e_to_x[sp.Symbol(f"e[{st.element}]", real=True)]))
    rhs = sp.Matrix(rhs)
    A = rhs.jacobian(list(xs))
    B = rhs.jacobian(list(net.rdot))
    L = rhs.jacobian(list(net.r))
    rest = sp.expand(rhs - A * sp.Matrix(xs) - B * sp.Matrix(net.rdot) - L * sp.Matrix(net.r))
    if any(z != 0 for z in rest):
        raise RuntimeError(f"{where}: state equations are not linear in the states and inputs")
    C, D, E = {}, {}, {}
    for name, resp in model.responses.items():
        base = resp.base if isinstance(resp, V.Weighted) else resp
        y = _output(net, base, name, position_form, rates, accel, e_to_x, eom)
        c = sp.Matrix([y]).jacobian(list(xs))
        d = sp.Matrix([y]).jacobian(list(net.rdot))
        ee = sp.Matrix([y]).jacobian(list(net.r))
        leftover = sp.expand(y - (c * sp.Matrix(xs))[0, 0] - (d * sp.Matrix(net.rdot))[0, 0] - (ee * sp.Matrix(net.r))[0, 0])
        if leftover != 0:
            raise RuntimeError(f"{where}: response {name!r} is not linear in the states and inputs")
        C[name], D[name], E[name] = (sp.ImmutableMatrix(m.applyfunc(_factor)) for m in (c, d, ee))
    def tidy(m):
        return sp.ImmutableMatrix(m.applyfunc(sp.factor_terms))
    return StateSpace(
        tidy(A), tidy(B), tidy(L), C, D, E,
        tuple((st.name, st.description) for st in order),
        tuple(exprs) + tuple(st.expression for st in series_states),
        tuple(net.roads), declared,
    )


@lru_cache(maxsize=None)
def _factor(expr: sp.Expr) -> sp.Expr:
    """``sp.factor``, once per distinct entry: the responses of a vehicle share most of
    their output rows' entries."""
    return sp.factor(expr)


def _output(net, r, name, position_form, rates, accel, e_to_x, eom) -> sp.Expr:
    """A response as an expression in the states ``x``, ``r`` and ``r'``."""
    where = net.model.where
    if isinstance(r, V.Acceleration):
        g = _coefficients(_point_form(net, r.point), net.q)
        if any(sp.diff(_point_form(net, r.point), v) != 0 for v in net.r):
            raise V.ModelError(f"{where}: response {name!r}: the acceleration of a road is not a response")
        y = sp.expand((g * accel)[0, 0])
        if y.has(_MASSLESS_ACCELERATION):
            raise V.ModelError(f"{where}: response {name!r}: {r.point!r} moves with a massless node that no inerter "
                               "holds (a first-order node): its acceleration is not a combination of the states and "
                               "road velocities, so it is not a response")
        return y
    if isinstance(r, V.Force) and r.element in net.model.struts:
        _, first = net.model.struts[r.element]
        return sp.expand(sum((_output(net, V.Force(element=e), name, position_form, rates, accel, e_to_x, eom)
                              for e in first), sp.Integer(0)))
    if isinstance(r, V.Velocity):
        return rates(net.rate(_point_form(net, r.point)))
    if isinstance(r, V.Deflection):
        return position_form(sp.expand(_point_form(net, r.a) - _point_form(net, r.b)), f"response {name!r} (deflection {r.a} - {r.b})")
    if isinstance(r, V.Displacement):
        return position_form(_point_form(net, r.point), f"response {name!r} (displacement of {r.point})")
    if isinstance(r, V.Force):
        parts = [st for st in net.stretches if st.element == r.element]
        st = parts[0]
        if st.kind == "spring":
            return sp.expand(st.coefficient * position_form(st.form, f"response {name!r}"))
        if st.kind == "damper":
            if len(parts) > 1:
                raise V.ModelError(f"{where}: response {name!r}: the force of a semiactive damper is three forces; "
                                   "name one of its dampers")
            return sp.expand(st.coefficient * rates(net.rate(st.form)))
        if st.kind == "series":
            return sp.expand(st.coefficient * e_to_x[sp.Symbol(f"e[{st.element}]", real=True)])
        if st.kind == "inerter":
            g = _coefficients(st.form, net.q)
            return sp.expand(st.coefficient * (g * accel)[0, 0])
    raise V.ModelError(f"{where}: response {name!r} of unknown kind {type(r).__name__}")


# --- impedance form -------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class Impedance:
    """``Z(s) q = F(s) r`` in the Laplace domain: ``Z = M s^2 + C s + K`` over the
    coordinates and one massless node per series element, ``F`` the forcing per unit
    road height; ``outputs[y] = (Y_q, Y_r)`` with ``y = Y_q q + Y_r r``."""

    Z: sp.Matrix
    F: sp.Matrix
    outputs: dict
    s: sp.Symbol


@lru_cache(maxsize=None)
def impedance(net: Network, s: sp.Symbol) -> Impedance:
    """The model in impedance form, for transfer functions without a state space."""
    model = net.model
    nodes = [sp.Symbol(f"h[node:{st.element}]", real=True) for st in net.stretches if st.kind == "series"]
    coords = list(net.q) + nodes
    N = len(coords)
    Z = sp.zeros(N, N)
    F = sp.zeros(N, len(net.r))
    for i, m in enumerate(net.inertia):
        Z[i, i] += m * s**2
    stretch_forms = []  # (impedance factor, stretch form in coords and roads, element name)
    k = 0
    for st in net.stretches:
        if st.kind == "series":
            node = nodes[k]
            k += 1
            h_a, h_b = st.ends
            # the spring from a to the massless node, the damper from the node to b
            stretch_forms.append((st.coefficient, sp.expand(h_a - node), st.element))
            stretch_forms.append((st.damping * s, sp.expand(node - h_b), st.element))
        else:
            factor = {"spring": st.coefficient, "damper": st.coefficient * s, "inerter": st.coefficient * s**2}[st.kind]
            stretch_forms.append((factor, st.form, st.element))
    for factor, form, _ in stretch_forms:
        g = sp.Matrix([sp.diff(form, x) for x in coords])
        rho = sp.Matrix([[sp.diff(form, x) for x in net.r]])
        Z += factor * g * g.T
        F -= factor * g * rho
    outputs = {}
    for name, r in model.responses.items():
        base = r.base if isinstance(r, V.Weighted) else r
        outputs[name] = _impedance_output(net, base, name, coords, stretch_forms, s)
    return Impedance(sp.ImmutableMatrix(Z.applyfunc(sp.expand)), sp.ImmutableMatrix(F.applyfunc(sp.expand)), outputs, s)


def _impedance_output(net, r, name, coords, stretch_forms, s):
    def rows(form):
        return (sp.Matrix([[sp.diff(form, x) for x in coords]]), sp.Matrix([[sp.diff(form, x) for x in net.r]]))

    where = net.model.where
    if isinstance(r, (V.Acceleration, V.Velocity, V.Displacement)):
        form = _point_form(net, r.point)
        power = {V.Acceleration: 2, V.Velocity: 1, V.Displacement: 0}[type(r)]
        if isinstance(r, V.Acceleration) and any(sp.diff(form, v) != 0 for v in net.r):
            raise V.ModelError(f"{where}: response {name!r}: the acceleration of a road is not a response")
        Yq, Yr = rows(form)
        return Yq * s**power, Yr * s**power
    if isinstance(r, V.Deflection):
        return rows(sp.expand(_point_form(net, r.a) - _point_form(net, r.b)))
    if isinstance(r, V.Force) and r.element in net.model.struts:
        _, first = net.model.struts[r.element]
        parts = [_impedance_output(net, V.Force(element=e), name, coords, stretch_forms, s) for e in first]
        return sum((p[0] for p in parts[1:]), parts[0][0]), sum((p[1] for p in parts[1:]), parts[0][1])
    if isinstance(r, V.Force):
        mine = [(f, form) for f, form, element in stretch_forms if element == r.element]
        if len(mine) > 1 and not any(st.kind == "series" for st in net.stretches if st.element == r.element):
            raise V.ModelError(f"{where}: response {name!r}: the force of a semiactive damper is three forces; "
                               "name one of its dampers")
        factor, form = mine[0]
        Yq, Yr = rows(form)
        return Yq * factor, Yr * factor
    raise V.ModelError(f"{where}: response {name!r} of unknown kind {type(r).__name__}")
