"""Mean-square responses to white-noise road velocities, for any model.

``E[y^2] = S0 * sum_roads integral |H_y(jw)|^2 dw`` (thesis (3.1), summed over the
independent road inputs), ``S0`` the two-sided spectral density of each road velocity
(m^2/s per rad/s) and ``H_y`` from :mod:`derive.transfer`; a weighted response is
``W(s) H_y(s)`` for its weighting filter ``W``.

The closed form in the model's parameters is derived where the denominator has degree
``n <= 4`` (the residue forms of :mod:`derive.h2`); beyond that the evaluators apply
the generic Routh recursion to the emitted coefficients, and the manifest records the
coefficients and the integral they plug into.

A response whose transfer function is not strictly proper (a direct feed-through of
the white-noise road velocity) has an infinite mean square; so has one with a pole on
the imaginary axis (it follows the road's displacement).  :func:`derive` records why
for every such response (:class:`derive.evaluation.Infinite`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import checks, evaluation, h2, network, roads, transfer
from . import vocabulary as V
from .evaluation import S0, Infinite

#: Largest denominator degree for which expanded closed forms are derived.
CLOSED_FORM_DEGREE = 4

#: Largest state dimension for which transfer functions are derived symbolically.
SYMBOLIC_STATES = 8

#: Largest symbolic size, ``C(n + p, n)`` for ``n`` states and ``p`` parameters in the
#: state matrix, for which transfer functions are derived symbolically.  It bounds
#: the monomials of a characteristic-polynomial coefficient (a polynomial of degree
#: at most ``n`` in ``p`` parameters), on which SymPy's cost grows: models up to a
#: few thousand derive their closed forms in under a minute; a model of 8 states in
#: 15 parameters (490314) spends over 150 s in its transfer functions alone (a
#: factorisation in :func:`derive.transfer.transfer_functions`) and took 36 min to
#: render.  Beyond it the model gets the exact numeric evaluator, as beyond
#: :data:`SYMBOLIC_STATES` (its generated module's docstring says why).
SYMBOLIC_SIZE = 50_000


def symbolic_size(ss: network.StateSpace) -> int:
    """``C(n + p, n)``: see :data:`SYMBOLIC_SIZE`."""
    n, p = ss.A.shape[0], len(ss.A.free_symbols)
    return math.comb(n + p, n)


@dataclass(frozen=True, eq=False)
class Derivation:
    """Everything derived for one model."""

    model: V.Model
    network: network.Network
    state_space: network.StateSpace
    transfer: transfer.TransferFunctions | None
    element_values: evaluation.ElementValues
    weighted: dict  # response -> Weighting
    mean_squares: dict  # response -> closed form (with S0), or None
    infinite: dict  # response -> Infinite
    why_no_closed_forms: str = ""

    @property
    def responses(self) -> list[str]:
        return list(self.model.responses)

    def base(self, name: str) -> str:
        """The unweighted response whose transfer function ``name`` filters."""
        return name


def _top_classification(coeffs: list, degree: int, ev, names: list[str]) -> tuple[str, tuple]:
    """``("finite" | "always" | "where", top names)`` for a numerator (ascending
    coefficients) over a denominator of ``degree``."""
    top = [(nm, c) for nm, c in zip(names, coeffs) if names.index(nm) >= degree and c != 0]
    if not top:
        return "finite", ()
    if any(ev.sign(c) == "positive" for _, c in top):
        return "always", tuple(nm for nm, _ in top)
    return "where", tuple(nm for nm, _ in top)


def _vanishes(model: V.Model, coefficient: sp.Expr) -> str:
    """``coefficient != 0`` in words, its positive factors dropped (``ct*ms*mu`` ->
    ``ct > 0`` for a nonnegative ``ct``)."""
    positive = {p.symbol for p in model.parameters if p.domain == "positive"}
    nonnegative = {p.symbol for p in model.parameters if p.domain in ("nonnegative", "unit")}
    factors = [f for f in sp.Mul.make_args(sp.factor(coefficient)) if not (f.is_number or f.free_symbols <= positive and f.is_positive)]
    rest = sp.Mul(*factors)
    if rest.is_Symbol and rest in nonnegative:
        return f"{rest} > 0"
    return f"{sp.sstr(rest)} != 0"


def _check_every_parameter_used(model: V.Model, ss: network.StateSpace) -> None:
    used = set(ss.A.free_symbols) | set(ss.B.free_symbols) | set(ss.L.free_symbols)
    for m in list(ss.C.values()) + list(ss.D.values()) + list(ss.E.values()):
        used |= set(m.free_symbols)
    unused = [p.name for p in model.parameters if p.symbol not in used]
    if unused:
        raise V.ModelError(f"{model.where}: parameters {unused} are declared but no response depends on them")


@lru_cache(maxsize=None)
def derive(model: V.Model) -> Derivation:
    """State space, transfer functions, infinite responses and closed forms."""
    net = network.build(model)
    ss = network.state_space(net)
    _check_every_parameter_used(model, ss)
    checks.check_derived(model, ss)
    ev = evaluation.element_values(model)
    weighted = {name: r.weighting for name, r in model.responses.items() if isinstance(r, V.Weighted)}
    if not model.closed_forms:
        return Derivation(model, net, ss, None, ev, weighted, {}, {}, "the model asks for its state space only")
    if ss.A.shape[0] > SYMBOLIC_STATES:
        return Derivation(model, net, ss, None, ev, weighted, {}, {},
                          f"{ss.A.shape[0]} states exceed the engine's symbolic limit of {SYMBOLIC_STATES}")
    if symbolic_size(ss) > SYMBOLIC_SIZE:
        return Derivation(model, net, ss, None, ev, weighted, {}, {},
                          f"{ss.A.shape[0]} states in {len(ss.A.free_symbols)} parameters (symbolic size "
                          f"C(n + p, n) = {symbolic_size(ss)}) exceed the engine's symbolic size limit of {SYMBOLIC_SIZE}")
    if roads.is_vehicle(model):
        # the closed forms treat every road as an independent white noise: the
        # wheelbase delay and the tracks' coherence would be dropped silently
        return Derivation(model, net, ss, None, ev, weighted, {}, {},
                          "its roads have a geometry (tracks, wheels behind the first axle): the delayed inputs' "
                          "cross terms have no closed forms in the engine, the numeric evaluator is exact")
    tf = transfer.transfer_functions(net, list(model.responses))
    checks.check_transfer(model, tf)
    n = tf.degree
    if not ev.sign(tf.denominator[-1]) == "positive":
        raise V.ModelError(
            f"{model.where}: the leading coefficient {tf.denominator[-1]} of the characteristic polynomial can "
            "vanish for admissible parameters (declare the parameter that removes a state positive)"
        )
    infinite = {}
    for name in model.responses:
        for road in tf.roads:
            if (name, road) in tf.unbounded:
                infinite[name] = Infinite(f"its transfer function from {road} has a pole on the imaginary axis: "
                                          f"{tf.unbounded[name, road]}", True)
    for (name, road), coeffs in tf.numerators.items():
        if name in infinite and infinite[name].always:
            continue
        w = weighted.get(name)
        if w is not None:
            num = evaluation.convolution(list(w.numerator), coeffs)
            degree = n + len(w.denominator) - 1
            kind = "weighted by " + w.name
        else:
            num, degree, kind = coeffs, n, ""
        label = transfer.numerator_label(name, road, tf.roads)
        names = [f"{label}_{'w' if w is not None else ''}n{k}" for k in range(len(num))]
        cls, top = _top_classification(num, degree, ev, names)
        if cls == "finite":
            continue
        reason = (f"its transfer function from the road velocity{' (' + kind + ')' if kind else ''} is not strictly "
                  f"proper: a direct feed-through of the white-noise road velocity")
        if cls == "always":
            infinite[name] = Infinite(reason, True, top)
        else:
            previous = infinite.get(name)
            where = " or ".join(_vanishes(model, c) for nm, c in zip(names, num) if nm in top)
            infinite[name] = Infinite(reason + " wherever " + where, False, (previous.top if previous else ()) + top)
    mean_squares = {}
    for name in model.responses:
        if name in weighted or name in infinite or n > CLOSED_FORM_DEGREE:
            mean_squares[name] = None
            continue
        formula = h2.residue_integral(n)
        total = 0
        for road in tf.roads:
            total += h2.substitute(formula, n, tf.numerators[name, road], tf.denominator)
        mean_squares[name] = S0 * sp.cancel(total)
    return Derivation(model, net, ss, tf, ev, weighted, mean_squares, infinite)
