"""The artifacts of a model with no closed forms (``closed_forms=False``, or more
states than the engine derives symbolically): its state matrices and output rows as
a NumPy module with configurations and validated parameters, every non-zero entry as
LaTeX, and their check against the derivation.
"""
from __future__ import annotations

import math
import random

import mpmath as mp
import sympy as sp

from . import codegen, joint_artifacts, optimize
from . import vocabulary as V
from .artifacts import _unit
from .artifacts import (
    Artifact, Formula, _examples, _inputs, _relative, _weighting_rows, latex_names, parameter_rows, readable,
    refs_source, response_rows, semiactive_pairs, weighted_rows,
)
from . import numeric_mean_square as nms
from .roads import is_vehicle
from .indices import Derivation
from .forms import over_denominator
from .verify import _record, _rel


def _configuration_rows(der: Derivation) -> list[dict]:
    if not der.model.configurations:  # the nominal values as they are
        return [{"name": "nominal", "description": "the nominal values", "alpha": "None", "fixed": "{}", "tie": "{}"}]
    rows = []
    for c in der.model.configurations:
        alpha = c.values.get("alpha")
        rows.append({
            "name": c.name, "description": c.description or c.name,
            "alpha": "None" if c.tie else repr(float(alpha)) if alpha is not None else "None",
            "fixed": repr({k: float(v) for k, v in c.values.items()}),
            "tie": repr(dict(c.tie)),
        })
    return rows


def module(der: Derivation) -> Artifact:
    """``generated/<model>.py`` for a state-space model."""
    model, ss = der.model, der.state_space
    entries, a, b, outputs = [], [], [], []
    Bfull = ss.L.row_join(ss.B) if ss.displacement_inputs else ss.B
    for i in range(ss.A.rows):
        for j in range(ss.A.cols):
            if ss.A[i, j] != 0:
                entries.append((f"a{i}_{j}", readable(model, ss.A[i, j])))
                a.append((i, j, f"a{i}_{j}"))
        for j in range(Bfull.cols):
            if Bfull[i, j] != 0:
                entries.append((f"b{i}_{j}", readable(model, Bfull[i, j])))
                b.append((i, j, f"b{i}_{j}"))
    for name in model.responses:
        C = ss.C[name]
        D = ss.E[name].row_join(ss.D[name]) if ss.displacement_inputs else ss.D[name]
        ce, de = [], []
        for j in range(C.cols):
            if C[0, j] != 0:
                entries.append((f"c_{name}_{j}", readable(model, C[0, j])))
                ce.append((j, f"c_{name}_{j}"))
        for j in range(D.cols):
            if D[0, j] != 0:
                entries.append((f"d_{name}_{j}", readable(model, D[0, j])))
                de.append((j, f"d_{name}_{j}"))
        outputs.append((name, ce, de))
    block, _ = codegen.cse_block(entries)
    refs = model.references
    config_params = list(refs.get("configuration_parameters", []))
    configurations = _configuration_rows(der)
    alpha = next((p.nominal for p in model.parameters if p.name == "alpha"), 0.5)
    description = [p.strip() for p in model.description.split("\n\n") if p.strip()]
    context = dict(
        title=model.title, model_file=_relative(model.file), description=description,
        why=der.why_no_closed_forms, parameters=[dict(r, domain=p.domain) for r, p in zip(parameter_rows(model.parameters), model.parameters)],
        configuration_parameters=[dict(r, domain=p.domain) for r, p in zip(parameter_rows(config_params), config_params)],
        nominal_name=refs.get("nominal_name", "NOMINAL"), nominal_source=refs.get("nominal_source", ""),
        configurations=configurations, default_configuration=configurations[-1]["name"] if configurations else "nominal",
        nominal_alpha=repr(float(alpha)),
        states=list(ss.states), inputs=_inputs(der), outputs=[n for n in model.responses if n not in der.weighted],
        weighted_names=[n for n in model.responses if n in der.weighted],
        responses=[r for r in response_rows(der) if r["name"] not in der.weighted],
        orders=[{"larger": str(on), "smaller": str(off)} for on, off in semiactive_pairs(model)],
        args=", ".join(p.name for p in model.parameters), block=block, n_states=ss.A.rows,
        a=a, b=b, outputs_entries=outputs, state_space_source=refs.get("state_space_source", ""),
        weightings=_weighting_rows(der), weighted=weighted_rows(der),
        examples=_examples(model), sympy_version=sp.__version__, roads=list(ss.roads),
        numeric=numeric_context(der) if numeric_evaluator(der) else None,
        joint_designs=_joint_rows(der), joint_grid=repr(joint_artifacts.JOINT_GRID),
        joint_starts=joint_artifacts.JOINT_STARTS,
    )
    text = codegen.render("state_space_model.py.j2", **context)
    info = {}
    if numeric_evaluator(der):
        # the modal guard's limits measured with the module itself, then rendered in
        from . import modal_calibration
        from .verify import load

        measured = modal_calibration.calibrate(der, load(text, f"generated.{model.name}"), tracks_options(der),
                                               is_vehicle(model))
        context["numeric"]["guards"] = _guard_rows(measured)
        text = codegen.render("state_space_model.py.j2", **context)
        info = {"modal_guard": {str(g): m for g, m in measured.items()}}
    formulas = [
        Formula(f"{model.name}.A", refs_source(model, "state_space_source"), sp.ImmutableMatrix(ss.A)),
        Formula(f"{model.name}.L", refs_source(model, "state_space_source"), sp.ImmutableMatrix(Bfull)),
        Formula(f"{model.name}.outputs", "the model's responses",
                sp.Tuple(*[sp.Tuple(ss.C[n], ss.E[n], ss.D[n]) for n in model.responses])),
    ]
    if numeric_evaluator(der):
        formulas += [Formula(f"{model.name}.{name}", "the state space, numerically (modal Lyapunov form)",
                             sp.Tuple(ss.C[name], ss.D[name], sp.Symbol(der.weighted[name].name if name in der.weighted else "")))
                     for name in model.responses]
        formulas += joint_artifacts.joint_formulas(der)
    return Artifact(f"{model.name}.py", text, formulas, info)


def _joint_rows(der: Derivation) -> list[dict]:
    """The joint designs (``variables(...)``) on the numeric mean square; refused by
    name where the module has none, or for a design of one variable (whose optimum
    is sought in closed form)."""
    model = der.model
    for key, d in model.design.items():
        if not isinstance(d, V.Variables):
            raise V.ModelError(f"{model.where}: design {key!r}: a state-space model (no closed forms) takes only "
                               "variables(...) designs, optimised numerically on its mean_square; write "
                               f"variables(...) around the one variable")
        if not numeric_evaluator(der):
            raise V.ModelError(f"{model.where}: design {key!r}: the model has no mean_square (closed_forms=False), "
                               "so there is no index to optimise")
    if not model.design:
        return []
    tracks = tracks_options(der)
    return joint_artifacts.joint_rows(der, _examples(model), is_vehicle(model), next(iter(tracks)))


def _guard_rows(measured: dict) -> list[dict]:
    """The template rows of ``_GUARD``: per filter its limit and how it was measured."""
    from .modal_calibration import MARGIN, TARGET

    rows = []
    for g, m in measured.items():
        rows.append({"key": "None" if g is None else repr(g), "value": repr(m["guard"]),
                     "words": (f"{'unweighted' if g is None else g}: {m['guard']:.1e} = min({MARGIN} x the largest "
                               f"estimate {m['largest']:.1e}, 2^{math.log2(TARGET):.0f} / ratio {m['ratio']:.1e}); worst error "
                               f"{m['worst_error']:.1e} of the {m['measured']} largest estimates among {m['points']} points, "
                               "against 30 digits")})
    return rows


def numeric_evaluator(der: Derivation) -> bool:
    """Whether the module gets a numeric :func:`mean_square`: every model that asks for
    closed forms but is beyond the symbolic limit."""
    return der.model.closed_forms


def tracks_options(der: Derivation) -> dict:
    """``tracks name -> sources``: the tracks models of :mod:`derive.roads` for a
    vehicle, the independent roads otherwise."""
    if not is_vehicle(der.model):
        return {"independent": nms.independent_sources(der)}
    from . import roads

    return {t: nms.from_feeds(der, roads.sources(der.model, t)) for t in roads.TRACKS}


def _base_output(der: Derivation, name: str) -> str:
    """The unweighted output with the weighted response's own rows (its base), or the
    response's own name where no output has them."""
    ss = der.state_space
    for other in der.model.responses:
        if other not in der.weighted and ss.C[other] == ss.C[name] and ss.D[other] == ss.D[name] \
                and ss.E[other] == ss.E[name]:
            return other
    return name


def _code(expr) -> str:
    expr = sp.sympify(expr)
    return repr(float(expr)) if expr.is_number else codegen.numpy_code(expr)


def numeric_context(der: Derivation) -> dict:
    """The template data of the numeric mean-square evaluator."""
    model, ss = der.model, der.state_space
    options = tracks_options(der)
    tracks = []
    for name, sources in options.items():
        infinite_sources = nms.infinite_sources(der, sources)
        static_reasons, step_checks = nms.static_where(der, sources)
        where = {**static_reasons, **nms.feedthrough_where(der, sources)}
        infinite = []
        for response in model.responses:
            reasons = sorted(set(infinite_sources.get(response, {}).values()))
            if reasons:
                infinite.append((response, "; ".join(reasons)))
            elif response in where:
                infinite.append((response, where[response]))
        tracks.append({
            "name": name, "infinite": infinite,
            "infinite_sources": [(r, sorted(v)) for r, v in infinite_sources.items()],
            "step_checks": [(r, sorted(v)) for r, v in step_checks.items()],
            "sources": [{"shaping": (f"(({', '.join(_code(c) for c in s.numerator)},), "
                                     f"({', '.join(_code(c) for c in s.denominator)},))") if s.shaped else "None",
                         "channels": [{"delay": _code(ch.delay), "inputs": [(i, _code(g)) for i, g in ch.inputs]}
                                      for ch in s.channels]}
                        for s in sources],
        })
    filters = {}
    for w in der.weighted.values():
        filters.setdefault(w.name, nms.modal_filter(w))
    roads = len(ss.roads)
    heights = f"slice(0, {roads})" if ss.displacement_inputs else "slice(0, 0)"
    velocities = f"slice({roads}, {2 * roads})" if ss.displacement_inputs else f"slice(0, {roads})"
    return {
        "vehicle": is_vehicle(model), "default_tracks": tracks[0]["name"], "tracks": tracks,
        "weightings": _weighting_rows(der),
        "filters": [{"name": f["name"], "poles": [repr(z) for z in f["poles"]], "residues": [repr(z) for z in f["residues"]],
                     "direct": repr(f["direct"]), "at_zero": repr(f["at_zero"])} for f in filters.values()],
        "response_filter": [(name, w.name) for name, w in der.weighted.items()],
        "weighted": [(name, _base_output(der, name), w.name) for name, w in der.weighted.items()],
        "heights": heights, "velocities": velocities,
        "guards": [{"key": "None", "value": repr(GUARD), "words": "uncalibrated"}]
        + [{"key": repr(f), "value": repr(GUARD), "words": "uncalibrated"} for f in filters],
        "step_cancellation": repr(nms.STEP_CANCELLATION),
    }


#: The modal evaluation's rounding-error estimate above which a car is evaluated again
#: from the state space, before :mod:`derive.modal_calibration` measures the model's own.
GUARD = 2.0 ** -36


def latex(der: Derivation) -> list[tuple[str, Artifact]]:
    """``latex/<model>_matrices.tex``: every non-zero entry of A and L."""
    model, ss = der.model, der.state_space
    names = latex_names(model)
    Bfull = ss.L.row_join(ss.B) if ss.displacement_inputs else ss.B
    rows = []
    n, m = ss.A.rows, Bfull.cols
    for matrix, letter, title in ((ss.A, "a", rf"system matrix $A$ (${n} \times {n}$)"),
                                  (Bfull, "L", rf"input matrix $L$ (${n} \times {m}$)")):
        rows.append({"heading": title + ", non-zero entries"})
        for i in range(matrix.rows):
            for j in range(matrix.cols):
                if matrix[i, j] != 0:
                    rows.append({
                        "id": f"{model.name}.{letter.upper()}.{i + 1}.{j + 1}",
                        "lhs": f"{letter}_{{{i + 1},{j + 1}}}",
                        "lines": codegen.latex_lines(over_denominator(readable(model, matrix[i, j])), width=400.0, names=names),
                    })
    states = ", ".join(rf"$x_{{{k + 1}}}$ {text.split(',')[0]}" for k, (_, text) in enumerate(ss.states[:3]))
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title=f"{model.title}: non-zero entries of A and L.",
        preamble=(rf"The {n}-state model $\dot{{x}} = A x + L \xi$"
                  + (f" ({refs_source(model, 'state_space_source')})" if model.references.get("state_space_source") else "")
                  + rf", inputs $\xi$ the road heights then the road velocities; states in the order of the generated "
                  rf"module's \texttt{{STATES}} ({states}, ...).  Derived from the model's elements.  Entries not listed are zero."),
        caption=rf"System and input matrices: \texttt{{{model.name.replace('_', chr(92) + '_')}}}.",
        label=f"tab:{model.name.replace('_', '-')}-matrices",
        rows=rows,
    )
    return [(f"{model.name.replace('_', ' ')}: state matrices", Artifact(f"latex/{model.name}_matrices.tex", text))]


def _row_error(got: list, ref: list) -> float:
    scale = max((abs(r) for r in ref), default=0)
    if scale == 0:
        return float(max((abs(g) for g in got), default=0.0))
    return float(max(abs(mp.mpf(float(g)) - r) for g, r in zip(got, ref)) / scale)


def check(module_, der: Derivation, n_random: int = 4, seed: int = 44) -> dict:
    """Emitted A, L and output rows against the derived matrices in mpmath, at the
    nominal values of every configuration and at perturbed parameters."""
    model, ss = der.model, der.state_space
    Bfull = ss.L.row_join(ss.B) if ss.displacement_inputs else ss.B
    symbols = [p.symbol for p in model.parameters]
    f_AL = sp.lambdify(symbols, (ss.A, Bfull), "mpmath")
    f_out = sp.lambdify(symbols, [sp.Tuple(*ss.C[n], *(ss.E[n].row_join(ss.D[n]) if ss.displacement_inputs else ss.D[n]))
                                  for n in model.responses if n not in der.weighted], "mpmath")
    rng = random.Random(seed)
    cases = [(c.name, {}) for c in model.configurations] or [("nominal", {})]
    scalable = [p for p in model.parameters if p.domain == "positive"]
    for _ in range(n_random):
        overrides = {p.name: p.nominal * rng.uniform(0.7, 1.4) for p in scalable}
        for p in model.parameters:
            if p.domain in ("nonnegative",) and p.kind != "damping":
                overrides[p.name] = rng.uniform(0, p.high * 0.5)
            if p.domain == "unit":
                overrides[p.name] = rng.uniform(0, 1)
        for p in model.parameters:
            if p.kind == "damping" and p.nominal == 0:
                overrides[p.name] = rng.uniform(0, p.high * 0.05)
        cases.append((model.configurations[-1].name if model.configurations else "nominal", overrides))
    errors: dict = {}
    for config, overrides in cases:
        values = module_.parameters(config, **overrides)
        got_A, got_L = module_.state_matrices(config, **overrides)
        got_out = module_.output_matrices(config, **overrides)
        with mp.workdps(30):
            args = [mp.mpf(values[p.name]) for p in model.parameters]
            ref_A, ref_L = f_AL(*args)
            ref_out = f_out(*args)
        # errors relative to the largest entry of each row: an entry that cancels to
        # (nearly) zero for a symmetric car is exact to the row's rounding, not its own
        for name, got, ref in ((f"{model.name}.A", got_A, ref_A), (f"{model.name}.L", got_L, ref_L)):
            for i in range(got.shape[0]):
                row = [ref[i, j] for j in range(got.shape[1])]
                _record(errors, name, "coefficients", _row_error([got[i, j] for j in range(got.shape[1])], row))
        for (oname, (C, D)), r in zip(got_out.items(), ref_out):
            _record(errors, f"{model.name}.outputs", "coefficients", _row_error(list(C) + list(D), list(r)))
    if numeric_evaluator(der):
        check_mean_squares(module_, der, errors)
        check_joint_optima(module_, der, errors)
    return errors


def check_joint_optima(module_, der: Derivation, errors: dict) -> None:
    """The joint optima of ``variables(...)`` designs (:mod:`derive.verify_joint`): a
    vehicle's at a speed on its first tracks model, with the delays."""
    from . import verify, verify_joint

    if not optimize.joint_designs(der):
        return
    if is_vehicle(der.model):
        tracks, sources = next(iter(tracks_options(der).items()))
        verify_joint.check_vehicle(module_, der, tracks, sources, errors)
    else:
        verify_joint.check(module_, der, verify.Reference(der), errors)


def check_mean_squares(module_, der: Derivation, errors: dict, points: int = 3, weighted_points: int = 2) -> None:
    """The numeric mean squares against ``2 pi S0 C P C^T`` with ``P`` from 30-digit mpmath
    Lyapunov solves (:class:`derive.verify.Reference`; weighted responses: the state space
    in series with the filter), at the nominal point and random points of the box, all
    cars in one call."""
    from . import verify

    model = der.model
    if is_vehicle(model):
        return check_vehicle_mean_squares(module_, der, errors)
    cases = verify.verification_points(model, points)[: 1 + points]
    got = module_.mean_square(*verify.columns(model, cases))
    ref = verify.Reference(der)
    for name in model.responses:
        for k, (_, values) in enumerate(cases):
            if name in der.weighted and k >= weighted_points:
                continue
            exact = ref.mean_square(name, values)
            value = float(got[name][k])
            if mp.isinf(exact) or value == float("inf"):
                _record(errors, f"{model.name}.{name}", "infinite", 0.0 if (mp.isinf(exact) and value == float("inf")) else 1.0)
            else:
                _record(errors, f"{model.name}.{name}", "lyapunov", _rel(value, exact))


#: Speeds (m/s) of the derive-time check of a vehicle: the nominal car at the first
#: on every tracks model, a random car at the second on the first tracks model.
CHECK_SPEEDS = (20.0, 11.0)


def check_vehicle_mean_squares(module_, der: Derivation, errors: dict) -> None:
    """A vehicle's mean squares (every tracks model, the wheelbase delay) against
    :func:`derive.numeric_mean_square.reference_mean_square` at 30 digits, from the
    derived state space."""
    from . import verify

    model = der.model
    nominal, random_point = verify.verification_points(model, 1)[0][1], verify.random_points(model, 1)[0][1]
    options = tracks_options(der)
    cache: dict = {}
    cases = [(t, nominal, CHECK_SPEEDS[0]) for t in options] + [(next(iter(options)), random_point, CHECK_SPEEDS[1])]
    for tracks, values, speed in cases:
        got = module_.mean_square(*[values[p.name] for p in model.parameters], speed, tracks=tracks)
        exact = {name: nms.reference_mean_square(der, options[tracks], name, values, speed, cache=cache)
                 for name in model.responses}
        for name in model.responses:
            value = float(got[name])
            if mp.isinf(exact[name]) or value == float("inf"):
                _record(errors, f"{model.name}.{name}", "infinite",
                        0.0 if (mp.isinf(exact[name]) and value == float("inf")) else 1.0)
                continue
            # a response no source excites (roll of a symmetric car on identical tracks)
            # is zero up to rounding: its error is relative to the same unit's largest
            unit = [x for other, x in exact.items() if not mp.isinf(x) and _unit(model, model.responses[other])
                    == _unit(model, model.responses[name])]
            scale = max(unit)
            if abs(exact[name]) < ZERO * scale:
                _record(errors, f"{model.name}.{name}", "lyapunov", float(abs(mp.mpf(value) - exact[name]) / scale))
            else:
                _record(errors, f"{model.name}.{name}", "lyapunov", _rel(value, exact[name]))


#: A mean square below this fraction of the largest of its unit counts as zero.
ZERO = 1e-20
