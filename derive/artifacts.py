"""What ``make derive`` writes: data for each template, rendered into text.

Each function takes a model's derivation, prepares the data its template needs (code
lines, LaTeX lines, op counts, prose from the model) and returns an
:class:`Artifact`: the rendered text plus the formulas it contains, for the manifest
and for :mod:`derive.verify`.  Nothing here names a particular car: signatures,
responses, states, docstring prose and sources come from the model.
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import sympy as sp

from . import codegen, evaluation, h2, joint_artifacts, kernels, optimize, roads
from . import vocabulary as V
from .evaluation import S0
from .forms import grouped_differences
from .indices import Derivation
from .transfer import denominator_names, numerator_label, numerator_names


@dataclass
class Formula:
    """One emitted formula: what the manifest says of it and what verify checks."""

    name: str
    source: str
    expr: sp.Expr


@dataclass
class Artifact:
    path: str
    text: str
    formulas: list[Formula] = field(default_factory=list)
    info: dict = field(default_factory=dict)


_CHECK = {"positive": "_check_positive", "nonnegative": "_check_nonnegative", "unit": "_check_unit_interval", "real": "_check_real"}


def _number(x: float) -> str:
    return repr(float(x))


def parameter_rows(params) -> list[dict]:
    return [
        {
            "name": p.name, "unit": p.unit, "words": V.DOMAIN_WORDS[p.domain], "description": p.description or p.name,
            "low": _number(p.low), "high": _number(p.high), "nominal": _number(p.nominal), "check": _CHECK[p.domain],
        }
        for p in params
    ]


def _unit(model: V.Model, r) -> str:
    base = r.base if isinstance(r, V.Weighted) else r
    angular = getattr(base, "point", "").endswith((".pitch", ".roll"))
    if isinstance(base, V.Acceleration):
        return "rad/s^2" if angular else "m/s^2"
    if isinstance(base, V.Velocity):
        return "rad/s" if angular else "m/s"
    if isinstance(base, (V.Deflection,)):
        return "m"
    if isinstance(base, V.Displacement):
        return "rad" if angular else "m"
    if isinstance(base, V.Force):
        return "N"
    raise V.ModelError(f"{model.where}: no unit for {r!r}")


#: SI base-unit exponents ``(kg, m, s)`` of the units the vocabulary uses.
_BASE_UNITS = {"kg": (1, 0, 0), "m": (0, 1, 0), "s": (0, 0, 1), "N": (1, 1, -2), "rad": (0, 0, 0), "1": (0, 0, 0)}


def unit_exponents(unit: str) -> tuple[int, int, int]:
    """``"N*s/m"`` -> ``(1, 0, -1)``: the exponents of kg, m and s of a unit written
    as products (``*``, ``^n``) over at most one ``/``-separated list of divisors."""
    total = [0, 0, 0]
    for k, part in enumerate(unit.split("/")):
        for factor in part.split("*"):
            name, _, power = factor.strip().partition("^")
            if name not in _BASE_UNITS:
                raise V.ModelError(f"unknown unit {name!r} in {unit!r}")
            sign = 1 if k == 0 else -1
            for i, e in enumerate(_BASE_UNITS[name]):
                total[i] += sign * e * int(power or 1)
    return tuple(total)


def _mass_time(unit: str) -> tuple[int, int]:
    kg, _, s = unit_exponents(unit)
    return kg, s


#: Exponents ``(kg, s)`` of the value each slot of an element or a body takes.
_SLOT_DIMENSIONS = {"spring": (1, -2), "damping": (1, -1), "inertance": (1, 0), "mass": (1, 0), "length": (0, 0),
                    "fraction": (0, 0)}


def _slots(model: V.Model):
    """``(where, value, slot kind)`` of every value a model file writes."""
    for e in model.elements:
        kinds = {V.Spring: ("spring",), V.Damper: ("damping",), V.Inerter: ("inertance",),
                 V.Semiactive: ("damping", "damping", "fraction"), V.Series: ("spring", "damping"),
                 V.AntiRollBar: ("spring", "length")}.get(type(e))
        if kinds is None:
            yield f"element {e.name!r}", None, type(e).__name__
            continue
        for value, kind in zip(V.element_values(e), kinds):
            yield f"element {e.name!r}", value, kind
    for name, body in model.bodies.items():
        if not isinstance(body, (V.PointMass, V.RigidBody)):
            continue  # a massless node carries no value
        yield f"body {name!r}", body.mass, "mass"
        if isinstance(body, V.RigidBody):
            yield from ((f"body {name!r}", x, "mass") for x in (body.pitch_inertia, body.roll_inertia) if x is not None)
            yield from ((f"body {name!r}", c, "length") for xy in body.points.values() for c in xy)


def inhomogeneous(model: V.Model) -> str:
    """Why the model's values do not scale with their parameters' units ("" if they
    do): a plain number standing for a mass, a stiffness or a damping (``point_mass(240)``,
    ``damper(cs - 300)``) or a parameter of one kind in another kind's place.  The
    evaluators' rescue then runs in the given units (exact, or refused by name), since
    rescaling the parameters' units would leave those numbers behind."""
    units = {p.symbol: sp.Matrix(_mass_time(p.unit)) for p in model.parameters}
    for where, value, kind in _slots(model):
        if kind not in _SLOT_DIMENSIONS:
            return f"{where}: the units of a {kind} are not followed"
        want = sp.Matrix(_SLOT_DIMENSIONS[kind])
        for term in sp.Add.make_args(sp.expand(sp.sympify(value))):
            have = sp.Matrix([0, 0])
            for factor in sp.Mul.make_args(term):
                base, exp = factor.as_base_exp()
                if base in units and exp.is_Rational:
                    have += exp * units[base]
                elif factor.free_symbols:
                    return f"{where}: {sp.sstr(factor)} has no unit the engine can follow"
            if have != want:
                what = "the plain number" if not term.free_symbols else "the term"
                return (f"{where}: {what} {sp.sstr(term)} does not carry the unit of a {kind} "
                        f"(kg^{want[0]} s^{want[1]}); it stays as written when the parameters' units are rescaled")
    return ""


def _index_mass_time(unit: str) -> tuple[int, int]:
    """Exponents ``(kg, s)`` of ``E[y^2] / S0 = integral |H_y|^2 dw`` for a response in
    ``unit``: ``H_y`` is per m/s of road velocity, and ``dw`` is per second."""
    kg, _, s = unit_exponents(unit)
    return 2 * kg, 2 * (s + 1) - 1


def _description(r) -> str:
    if r.description:
        return r.description
    base = r.base if isinstance(r, V.Weighted) else r
    if isinstance(base, V.Acceleration):
        text = f"acceleration of {base.point}"
    elif isinstance(base, V.Velocity):
        text = f"velocity of {base.point}"
    elif isinstance(base, V.Deflection):
        text = f"deflection {base.a} - {base.b}"
    elif isinstance(base, V.Displacement):
        text = f"displacement of {base.point}"
    else:
        text = f"force of {base.element}"
    return text + (f", weighted by {r.weighting.name}" if isinstance(r, V.Weighted) else "")


def response_rows(der: Derivation) -> list[dict]:
    rows = []
    for name, r in der.model.responses.items():
        rows.append({"name": name, "unit": _unit(der.model, r), "description": _description(r), "source": r.source,
                     "weighted": der.weighted[name].name if name in der.weighted else ""})
    return rows


def latex_names(model: V.Model, extra=()) -> dict:
    """Symbol -> LaTeX of every parameter (and ``S0``)."""
    names = {p.symbol: p.latex for p in list(model.parameters) + list(extra)}
    names[S0] = "S_{0}"
    return names


def semiactive_pairs(model: V.Model) -> list[tuple[sp.Symbol, sp.Symbol]]:
    """``(con, coff)`` of every semiactive damper, for :func:`grouped_differences`."""
    return [(sp.sympify(e.con), sp.sympify(e.coff)) for e in model.elements if isinstance(e, V.Semiactive)]


def shares(model: V.Model) -> tuple:
    return tuple(p.symbol for p in model.parameters if p.domain == "unit")


def readable(model: V.Model, expr: sp.Expr) -> sp.Expr:
    """``expr`` with each semiactive pair grouped as ``(con - coff)``."""
    pairs = [(on, off) for on, off in semiactive_pairs(model) if sp.sympify(expr).has(on)]
    return grouped_differences(sp.sympify(expr), pairs, shares(model))


# --- the evaluator module -------------------------------------------------------

def _state_space_context(der: Derivation):
    ss, model = der.state_space, der.model
    entries = []
    a_entries, b_entries, outputs = [], [], []
    inputs_velocity = ss.B
    use_displacement = ss.displacement_inputs
    Bfull = ss.L.row_join(ss.B) if use_displacement else ss.B
    for i in range(ss.A.rows):
        for j in range(ss.A.cols):
            if ss.A[i, j] != 0:
                name = f"a{i}_{j}"
                entries.append((name, readable(model, ss.A[i, j])))
                a_entries.append((i, j, name))
        for j in range(Bfull.cols):
            if Bfull[i, j] != 0:
                name = f"b{i}_{j}"
                entries.append((name, readable(model, Bfull[i, j])))
                b_entries.append((i, j, name))
    for rname in model.responses:
        C = ss.C[rname]
        D = ss.E[rname].row_join(ss.D[rname]) if use_displacement else ss.D[rname]
        c_e, d_e = [], []
        for j in range(C.cols):
            if C[0, j] != 0:
                var = f"c_{rname}_{j}"
                entries.append((var, readable(model, C[0, j])))
                c_e.append((j, var))
        for j in range(D.cols):
            if D[0, j] != 0:
                var = f"d_{rname}_{j}"
                entries.append((var, readable(model, D[0, j])))
                d_e.append((j, var))
        outputs.append((rname, c_e, d_e))
    codegen.check_arguments(f"{model.name}.state_space", entries, [p.symbol for p in model.parameters])
    block, _ = codegen.cse_block(entries)
    del inputs_velocity
    return {"block": block, "a": a_entries, "b": b_entries, "outputs": outputs}


def _inputs(der: Derivation) -> list[str]:
    ss = der.state_space
    names = [f"v[{r}]" for r in ss.roads]
    if ss.displacement_inputs:
        names = [f"h[{r}]" for r in ss.roads] + names
    return names


def _weighting_rows(der: Derivation) -> list[dict]:
    seen = {}
    for w in der.weighted.values():
        seen.setdefault(w.name, w)
    return [
        {"name": w.name, "numerator": [repr(float(sp.N(c, 30))) for c in w.numerator],
         "denominator": [repr(float(sp.N(c, 30))) for c in w.denominator], "description": w.description}
        for w in seen.values()
    ]


def _same_response(a: V.Response, b: V.Response) -> bool:
    """Whether two responses measure the same quantity (their words aside)."""
    def bare(r):
        return replace(r, description="", label="", source="")
    return type(a) is type(b) and bare(a) == bare(b)


def weighted_rows(der: Derivation) -> list[dict]:
    """Per weighted response: its name, its base's name among the model's unweighted
    responses (None where the base is not one of them), its
    filter and the filter's order."""
    rows = []
    for name, w in der.weighted.items():
        base = der.model.responses[name].base
        named = [other for other, r in der.model.responses.items()
                 if other not in der.weighted and _same_response(base, r)]
        rows.append({"name": name, "base": named[0] if named else None, "weighting": w.name,
                     "order": len(w.denominator) - 1})
    return rows


def _full_parameters(model: V.Model, design: optimize.Design) -> list[str]:
    out = []
    for p in model.parameters:
        if p.symbol in design.substitution:
            out.append(codegen.numpy_code(design.substitution[p.symbol]))
        elif p.symbol in design.fixed:
            out.append(_number(design.fixed[p.symbol]))
        elif p.symbol == design.variable:
            out.append(str(design.variable))
        else:
            out.append(p.name)
    return out


def _design_context(der: Derivation, design: optimize.Design, examples: dict) -> dict:
    model = der.model
    args = [p.name for p in design.arguments]
    closed, monotone, polynomial, numeric, poly_outputs = [], [], [], [], []
    closed_exprs = []
    for name, opt in design.optima.items():
        if opt.method == "closed":
            closed_exprs.append((f"{name}_optimum", opt.closed))
            closed.append((name, f"{name}_optimum"))
        elif opt.method == "monotone":
            monotone.append((name, "np.inf" if opt.closed is sp.oo else _number(float(opt.closed))))
        elif opt.method == "polynomial":
            names = [f"{name}_r{k}" for k in range(len(opt.coefficients))]
            poly_outputs += list(zip(names, opt.coefficients))
            if design.domain[1] == 1:
                # the same polynomial in 1 - x, for the roots in [1/2, 1] (see optimize.reflected)
                mirror = [f"{name}_q{k}" for k in range(len(opt.coefficients))]
                poly_outputs += list(zip(mirror, optimize.reflected(opt.coefficients, design.variable)))
                polynomial.append((name, f"({', '.join(names)},), ({', '.join(mirror)},)"))
            else:
                polynomial.append((name, f"{', '.join(names)},"))
        else:
            numeric.append(name)
    own = [p.symbol for p in design.arguments]
    codegen.check_arguments(f"{model.name}.optimal_{design.key}", closed_exprs + poly_outputs, own)
    closed_block, _ = codegen.cse_block(closed_exprs)
    poly_block, _ = codegen.cse_block(poly_outputs)
    combined_rows, combined_closed, combined_numeric, combined_exprs = [], [], [], []
    for cname, opt in design.combined.items():
        (_, first), (_, second) = opt.members
        combined_rows.append((cname, first, second))
        if opt.method == "closed":
            combined_exprs.append((f"{cname}_optimum", opt.closed))
            combined_closed.append((cname, f"{cname}_optimum"))
        elif opt.method == "monotone" and opt.closed is sp.oo:
            combined_closed.append((cname, "np.inf"))
        else:
            combined_numeric.append((cname, first, second))
    codegen.check_arguments(f"{model.name}.optimal_{design.key}_weighted", combined_exprs, own + [optimize.beta])
    combined_block, _ = codegen.cse_block(combined_exprs)
    variable = str(design.variable)
    if design.kind == "passive":
        pairs = ", ".join(f"{str(c)} = {str(o)} = {variable}" for c, o in
                          [(k, v) for k, v in design.substitution.items()][::2])
        words = f"passive damping ({', '.join(sorted({str(k) for k in design.substitution}))} = {variable})"
        unit = "N*s/m"
        substitution_words = words
        scan_low, scan_high = None, None
        dampers = [model.parameter(str(k)) for k in design.substitution]
        high = max(p.high for p in dampers)
        scan_low, scan_high = _number(high * 1e-4), _number(high * 1e2)
        del pairs
    else:
        p = model.parameter(variable)
        words = f"the other parameters fixed"
        unit = p.unit
        substitution_words = f"{variable} as given"
        scan_low, scan_high = _number(max(p.low, p.high * 1e-4)), _number(p.high * 1e2)
    methods = {o.method for o in design.optima.values()}
    notes = []
    for name, opt in design.optima.items():
        if opt.method == "closed":
            notes.append(f"* ``{name}``: closed form ``{variable}* = sqrt(-r0/r2)`` of the stationarity polynomial ``r2 {variable}^2 + r0``.")
        elif opt.method == "monotone":
            notes.append(f"* ``{name}``: the index is monotone in ``{variable}``; its infimum is "
                         f"{'not attained (inf)' if opt.closed is sp.oo else 'at ' + str(opt.closed)}.")
        elif opt.method == "polynomial":
            notes.append(f"* ``{name}``: every real root of the stationarity polynomial (degree "
                         f"{len(opt.coefficients) - 1}, emitted closed-form coefficients) in the domain, isolated exactly, "
                         + (f"in ``{variable}`` on [0, 1/2] and in ``1 - {variable}`` on [1/2, 1], " if design.domain[1] == 1 else "")
                         + "and the ends, judged by the index itself.")
        else:
            notes.append(f"* ``{name}``: numeric minimisation of the emitted mean square (no closed form of the index "
                         f"in ``{variable}``): a scan of 12 points per decade over [{scan_low}, {scan_high}], then golden "
                         f"section in ``ln {variable}`` to about 1e-8 relative; where the minimum is at an end, the scan goes on "
                         "beyond it (up to 24 decades); ``inf`` if the index only tends to its limit at the top.")
    for name, why in design.excluded.items():
        notes.append(f"* ``{name}`` is not optimised: {why}.")
    method_words = "the stationary points of each index decide its optimum:"
    if design.requires:
        notes.append("")
    ordered_params = list(design.arguments)
    return {
        "key": design.key, "function": f"optimal_{design.key}", "variable": variable, "variable_unit": unit,
        "words": words, "source": design.source, "method_words": method_words, "notes": notes,
        "args": ", ".join(args), "first_arg": args[0],
        "column_args": ", ".join(f"{a}[:, None]" for a in args),
        "parameters": parameter_rows(ordered_params),
        "requires": [(str(a), str(b), why) for a, b, why in design.requires],
        "closed_block": closed_block, "closed": closed, "monotone": monotone,
        "polynomial": polynomial, "polynomial_block": poly_block, "numeric": numeric,
        "domain": "unit" if design.domain[1] == 1 else "positive",
        "indices": list(design.optima), "has_infinite": any(o.method in ("monotone", "numeric", "polynomial") for o in design.optima.values()),
        "full_parameters": _full_parameters(model, design), "substitution_words": substitution_words,
        "scan_low": scan_low, "scan_high": scan_high,
        "combined": combined_rows, "combined_block": combined_block, "combined_closed": combined_closed,
        "combined_numeric": combined_numeric, "combined_source": design.combined_source,
        "combined_words": "Same method as the single indices; ``inf`` where the second index alone is weighted and does not attain its infimum.",
        "combined_polynomial": False,
        "examples": examples.get(f"optimal_{design.key}", []),
        "combined_examples": examples.get(f"optimal_{design.key}_weighted", []),
        "methods": methods,
    }


def _reparametrisation_context(der: Derivation, r: V.Reparametrised, examples: dict) -> dict:
    model = der.model
    sub = {sp.sympify(k): sp.sympify(v) for k, v in r.substitution.items()}
    lines, model_args = [], []
    outputs = []
    for p in model.parameters:
        if p.symbol in sub:
            outputs.append((f"_{p.name}", sub[p.symbol]))
            model_args.append(f"_{p.name}")
        elif any(a.symbol == p.symbol for a in r.arguments):
            model_args.append(p.name)
        else:
            raise V.ModelError(f"{model.where}: reparametrisation {r.name!r} gives no value for {p.name!r}")
    codegen.check_arguments(f"{model.name}.{r.name}", outputs, [a.symbol for a in r.arguments])
    block, _ = codegen.cse_block(outputs)
    for name in r.outputs:
        if name not in model.responses:
            raise V.ModelError(f"{model.where}: reparametrisation {r.name!r} names unknown response {name!r}")
    del lines
    return {
        "name": r.name, "args": ", ".join(a.name for a in r.arguments), "parameters": parameter_rows(r.arguments),
        "description": r.description, "outputs": list(r.outputs), "transform": "sqrt(E / pi)",
        "block": block, "model_args": model_args,
        "requires": [(str(sp.sympify(a)), str(sp.sympify(b)), why) for a, b, why in r.requires],
        "examples": examples.get(r.name, []),
    }


def _examples(model: V.Model, key: str = "examples") -> dict:
    """Doctest examples the model gives for its functions (``references[key]``)."""
    raw = model.references.get(key, {}) if isinstance(model.references, dict) else {}
    return {k: v.strip("\n").splitlines() for k, v in raw.items()}


def model_module(der: Derivation) -> Artifact:
    """``generated/<model>.py``: the evaluators of one model."""
    model, tf, ev = der.model, der.transfer, der.element_values
    refs = model.references
    polynomial = f"{refs.get('denominator', 'D')}(s)"
    ks = kernels.kernels(der, polynomial)
    fused_kernel = kernels.fused(ks)
    signs = evaluation.numerator_signs(tf, ev)
    coefficient_steps = evaluation.coefficient_steps(tf, ev, signs)
    params = [p.symbol for p in model.parameters]
    codegen.check_arguments(f"{model.name}._coefficients", coefficient_steps, params)
    for k in ks + ([fused_kernel] if fused_kernel else []):
        codegen.check_arguments(f"{model.name}.{k.function}", k.steps, params + [S0])
    coefficients = codegen.scheme_block(coefficient_steps)
    labels = [(numerator_label(*key, tf.roads), names) for key, names in numerator_names(tf)]
    # per response, (road, numerator label) for every road it has a finite transfer function from
    transfer = [(name, [(road, numerator_label(name, road, tf.roads)) for road in tf.roads if (name, road) in tf.numerators])
                for name in model.responses if name not in der.weighted and any((name, r) in tf.numerators for r in tf.roads)]
    frequency = []
    for name in model.responses:
        labs = [numerator_label(name, road, tf.roads) for road in tf.roads if (name, road) in tf.numerators]
        frequency.append((name, labs, repr(der.weighted[name].name) if name in der.weighted else "None"))
    infinite = [(name, info.reason) for name, info in der.infinite.items()]
    designs = optimize.designs(der)
    examples = _examples(model)
    design_rows = [_design_context(der, d, examples) for d in designs.values()]
    reparams = [_reparametrisation_context(der, r, examples) for r in model.reparametrisations]
    orders = [{"larger": str(con), "smaller": str(coff)} for con, coff in semiactive_pairs(model)]
    bad = ["a parameter outside its domain"]
    if orders:
        bad.append(", ".join(f"``{o['larger']} < {o['smaller']}``" for o in orders))
    generators = {g for _, g, _ in ev.roots}
    element_words = "; ".join(f"``{x} = {codegen.numpy_code(v)}``" for x, v in ev.steps if x not in generators)
    root_words = "; ".join(f"``{x} = {codegen.numpy_code(v)}``" for x, v in ev.steps if x in generators)
    root_values = [{"name": str(x), "value": codegen.numpy_code(v)} for x, v in ev.steps if x in generators]
    kernel_rows = []
    twins = [k.twin for k in ks if k.twin is not None]
    exacts = [t.exact for t in twins if t.exact is not None]
    for k in ks + ([fused_kernel] if fused_kernel else []) + twins + exacts:
        twin, exact = k in twins, k in exacts
        kernel_rows.append({
            "function": k.function, "names": k.keys, "block": k.block, "labels": k.labels, "labels_name": k.labels_name,
            "method": k.method, "coefficient_ops": k.coefficient_ops, "integral_ops": k.integral_ops,
            "outs": [f"out_{n}" for n in k.keys], "buffer_names": [f"_b{i}" for i in range(k.block.buffers)],
            "always_infinite": k.always_infinite, "block_size": k.block_size,
            "summary": ("The unweighted mean squares of one block" if k.name == "base"
                        else "Every mean square of one block, the coefficients once" if k.name == "all"
                        else f"The mean squares weighted by {k.name} of one block")
                       + (", again in double-double arithmetic (the points whose cancellation guard or stability "
                          "condition fails in the fast kernel)" if twin else
                          ", exactly (the points whose cancellation guard or stability condition fails in the "
                          "double-double twin)" if exact else ""),
            "fused": k.name == "all", "twin": twin, "exact": exact, "deferred": k.deferred,
            "exact_function": (k.twin or k).function, "exact_buffers": (k.twin or k).block.buffers,
            "rational_function": k.twin.exact.function if k.twin is not None and k.twin.exact is not None else None,
            # a weighting filter's corner frequencies are fixed in rad/s: only the mass unit may change
            "timed": k.name != "all" and not any(name in der.weighted for name in k.keys),
        })
    description = [p.strip() for p in model.description.split("\n\n") if p.strip()] if model.description else []
    fixed_units = inhomogeneous(model)
    text = codegen.render(
        "model.py.j2",
        title=model.title, description=description, model_file=_relative(model.file),
        parameters=parameter_rows(model.parameters), args=", ".join(p.name for p in model.parameters),
        roads=list(model.roads), density="S0",
        responses=response_rows(der), infinite=infinite,
        dimensions=[(0, 0) if fixed_units else _mass_time(p.unit) for p in model.parameters],
        index_dimensions=[(r["name"], (0, 0) if fixed_units else _index_mass_time(r["unit"])) for r in response_rows(der)],
        fixed_units=fixed_units,
        bad_input=", ".join(bad), polynomial=polynomial,
        states=list(der.state_space.states), inputs=_inputs(der), n_states=der.state_space.A.rows,
        nominal_source=refs.get("nominal_source", ""),
        weightings=_weighting_rows(der), orders=orders,
        weighted=weighted_rows(der), weighted_states=sum(w["order"] for w in weighted_rows(der)),
        numerator_signs=[(numerator_label(*key, tf.roads), s) for key, s in signs.items()],
        coefficients=coefficients, coefficient_source=refs.get("coefficient_source", ""),
        element_values=element_words, root_words=root_words, root_values=root_values, denominator_names=denominator_names(tf.degree), numerator_items=labels,
        leading=codegen.numpy_code(tf.denominator[-1]).replace("*", " "),
        state_space=_state_space_context(der), state_space_source=refs.get("state_space_source", ""),
        transfer=transfer, frequency=frequency, kernels=kernel_rows,
        mean_square_source=refs.get("mean_square_source", ""),
        designs=design_rows, joint_designs=joint_artifacts.joint_rows(der, examples),
        joint_grid=repr(joint_artifacts.JOINT_GRID), joint_starts=joint_artifacts.JOINT_STARTS,
        designs_polynomial_unit=any(d["polynomial"] and d["domain"] == "unit" for d in design_rows),
        designs_polynomial_positive=any(d["polynomial"] and d["domain"] == "positive" for d in design_rows),
        reparametrisations=reparams, examples=examples,
        sympy_version=sp.__version__,
    )
    art = Artifact(f"{model.name}.py", text, model_formulas(der))
    art.info = {"kernels": {k.name: {"operations": k.block.ops, "buffers": k.block.buffers, "method": k.method,
                                     "coefficient_operations": k.coefficient_ops, "integral_operations": k.integral_ops,
                                     **({"amplification_limit": k.amplification_limit}
                                        if k.amplification_limit is not None else {})}
                            for k in ks + ([fused_kernel] if fused_kernel else [])}}
    return art


def _relative(path: str) -> str:
    from .loader import ROOT

    try:
        from pathlib import Path

        return str(Path(path).resolve().relative_to(ROOT))
    except ValueError:
        from pathlib import Path

        return Path(path).name


def model_formulas(der: Derivation) -> list[Formula]:
    """The formulas of one model's module, for the manifest and the checks."""
    model, tf = der.model, der.transfer
    out = []
    for name, r in model.responses.items():
        src = r.source or "derived (no printed form)"
        if name in der.infinite and der.infinite[name].always:
            out.append(Formula(f"{model.name}.mean_square.{name}", src, sp.oo))
            continue
        closed = der.mean_squares.get(name)
        if closed is not None:
            out.append(Formula(f"{model.name}.mean_square.{name}", src, closed))
        else:
            w = der.weighted.get(name)
            parts = [sp.Tuple(*tf.numerators[name, road]) for road in tf.roads if (name, road) in tf.numerators]
            extra = [sp.Tuple(*w.numerator), sp.Tuple(*w.denominator)] if w else []
            out.append(Formula(f"{model.name}.mean_square.{name}", src, sp.Tuple(*parts, sp.Tuple(*tf.denominator), *extra)))
        if name not in der.weighted:
            out.append(Formula(f"{model.name}.transfer.{name}", src,
                               sp.Tuple(*[tf.rational(name, road) for road in tf.roads if (name, road) in tf.numerators])))
    ss = der.state_space
    out.append(Formula(f"{model.name}.state_space", refs_source(model, "state_space_source"),
                       sp.Tuple(ss.A, ss.B, ss.L, *[sp.Tuple(ss.C[n], ss.D[n], ss.E[n]) for n in model.responses])))
    for key, design in optimize.designs(der).items():
        for name, opt in list(design.optima.items()) + list(design.combined.items()):
            fname = f"{model.name}.optimal_{key}{'_weighted' if name in design.combined else ''}.{name}"
            src = design.combined_source if name in design.combined else design.source
            if opt.method in ("closed", "monotone"):
                expr = opt.closed
            elif opt.method == "polynomial":
                expr = sp.Tuple(*opt.coefficients)
            else:
                expr = sp.Tuple(sp.Symbol("numeric"), sp.Symbol(name))
            out.append(Formula(fname, src or "derived", expr))
    out += joint_artifacts.joint_formulas(der)
    for r in model.reparametrisations:
        for name, src in r.outputs.items():
            out.append(Formula(f"{model.name}.{r.name}.{name}", src,
                               sp.Tuple(*[sp.sympify(v) for v in r.substitution.values()])))
    return out


def refs_source(model: V.Model, key: str) -> str:
    return model.references.get(key, "") or "derived from the model's elements"


# --- h2 module, init, manifest -------------------------------------------------------

def h2_module(max_n: int = 4) -> Artifact:
    """``generated/h2.py``: the residue closed forms I_1..I_4 as NumPy functions."""
    functions, formulas = [], []
    for n in range(1, max_n + 1):
        a, b = h2.coefficient_symbols(n)
        expr = h2.residue_integral(n)
        block, _ = codegen.cse_block([("value", expr)])
        hurwitz, _ = codegen.cse_block([(f"h{k}", c) for k, c in enumerate(h2.hurwitz_conditions(list(b)))])
        functions.append(
            {
                "n": n,
                "a": [str(x) for x in a],
                "b": [str(x) for x in b],
                "block": block,
                "hurwitz": hurwitz,
                "hurwitz_names": [f"h{k}" for k in range(n + 1)],
                "source": "(3.11)" if n == 4 else "(5.8)-(5.15) method",
            }
        )
        formulas.append(Formula(f"h2.integral_{n}", "(3.11), (5.16)" if n == 4 else "(5.14)-(5.15)", expr))
    text = codegen.render("h2.py.j2", functions=functions, sympy_version=sp.__version__)
    return Artifact("h2.py", text, formulas)


def roads_module() -> Artifact:
    """``generated/roads.py``: ISO 8608 classes and a speed as ``S0`` (derive/roads.py's table)."""
    def number(x):
        return repr(float(sp.Rational(x, 10**6))) if x is not None else None
    table = [(letter, {"mean": number(mean), "lower": number(lower) or "0.0", "upper": number(upper) or "math.inf"})
             for letter, (lower, mean, upper) in roads.ISO_8608_TABLE.items()]
    text = codegen.render("roads.py.j2", table=table, n0=repr(float(roads.ISO_8608_N0)),
                          lowest=repr(float(roads.ISO_8608_LOWEST)))
    return Artifact("roads.py", text, [])


def init_module(modules: list[tuple[str, str]]) -> Artifact:
    return Artifact("__init__.py", codegen.render("generated_init.py.j2", modules=modules))
