"""The peak-transmissibility module of a model that declares one
(``references["peaks"]``): rendering, LaTeX and verification.

:func:`module` renders ``generated/<name>.py`` (peak gains from the stationarity
polynomials of :mod:`derive.peaks`, and the mixed H2/H-infinity passive damper);
:func:`check` compares it with a dense mpmath sweep of ``|H(jw)|`` that does not use
the stationarity polynomial; :func:`latex` writes the spectra and the mixed optima.
"""
from __future__ import annotations

import types

import mpmath as mp
import numpy as np
import sympy as sp

from . import codegen, documents, evaluation, h2, optimize, peaks
from .artifacts import (
    Artifact, Formula, _examples, _relative, latex_names, parameter_rows, response_rows, semiactive_pairs,
)
from .indices import Derivation
from .transfer import denominator_names, numerator_label
from .verify import Reference, _record, _rel, random_points, verification_points

#: Errors of checks of the peak evaluators are recorded as at least this: their
#: stationarity polynomials are evaluated on the root-bracketing grid by a BLAS matrix
#: product, whose last bits (and so those of Newton's starting points) depend on the
#: BLAS build, and ``generated/manifest.json`` must be reproducible byte for byte.
PEAK_ROUNDING = 1e-13

#: Unit of a transmissibility |H_y| (response unit per m/s of road velocity).
TRANSMISSIBILITY_UNITS = {"m/s^2": "1/s", "m": "s", "m/s": "-", "rad/s^2": "rad/m", "rad/s": "rad*s/m", "N": "N*s/m"}


def spec(der: Derivation) -> dict | None:
    return der.model.references.get("peaks")


def _mixed(der: Derivation, spec_: dict) -> dict | None:
    mixed = spec_.get("mixed")
    if not mixed:
        return None
    model = der.model
    design = optimize.designs(der)[mixed["design"]]
    opt = design.optima[mixed["index"]]
    if opt.method != "closed":
        raise RuntimeError(f"{model.where}: the mixed H2/H-infinity damper needs the closed-form optimum of "
                           f"{mixed['index']!r} (an index of the form (a + b x^2)/(c x))")
    J = sp.factor(der.mean_squares[mixed["index"]].xreplace(design.substitution) / evaluation.S0)
    index_block, _ = codegen.cse_block([("index", J)])
    optimum_block, _ = codegen.cse_block([("optimum", opt.closed)])
    from .artifacts import _full_parameters

    unit = response_rows(der)
    peak_unit = TRANSMISSIBILITY_UNITS[next(r["unit"] for r in unit if r["name"] == mixed["peak"])]
    return {
        "args": ", ".join(p.name for p in design.arguments), "parameters": parameter_rows(design.arguments),
        "variable": str(design.variable), "index": mixed["index"], "peak": mixed["peak"],
        "index_block": index_block, "optimum_block": optimum_block, "full_parameters": _full_parameters(model, design),
        "peak_unit": peak_unit, "peak_words": mixed.get("peak_words", mixed["peak"]),
        "source": mixed.get("source", ""), "index_source": mixed.get("index_source", ""),
        "optimum_source": mixed.get("optimum_source", ""), "motivation": mixed.get("motivation", ""),
        "design": design, "J": J, "optimum": opt.closed,
    }


def module(der: Derivation) -> Artifact:
    """``generated/<name>.py``: peak gains and the mixed passive damper."""
    model, tf = der.model, der.transfer
    spec_ = spec(der)
    pd = peaks.derivation(der)
    signs = evaluation.numerator_signs(tf, der.element_values)
    keep = {pd.labels[name] for name in pd.responses}
    steps = evaluation.coefficient_steps(tf, der.element_values, signs, keep=keep)
    coefficients = codegen.scheme_block(steps)
    minors = h2.hurwitz_conditions(list(pd.d))
    hurwitz_names = [f"hurwitz_{k}" for k in range(len(minors))]
    hurwitz, _ = codegen.cse_block(list(zip(hurwitz_names, minors)))
    spectrum_outputs = [(str(qk), e) for qk, e in zip(pd.q, pd.denominator_spectrum)]
    p_names = []
    for name in pd.responses:
        names = [f"{name}_p{k}" for k in range(len(pd.p[name]))]
        p_names.append((name, names))
        spectrum_outputs += list(zip(names, pd.numerator_spectra[name]))
    spectra, start = codegen.cse_block(spectrum_outputs)
    # one function per response, so that a call asking for some responses computes
    # only their stationarity polynomials
    stationarity = []
    for name in pd.responses:
        names = [f"{name}_r{k}" for k in range(len(pd.stationarity[name]))]
        block, _ = codegen.cse_block(list(zip(names, pd.stationarity[name])), start=start)
        stationarity.append({"name": name, "p": dict(p_names)[name], "names": names, "block": block})
    rows = [dict(r, unit=TRANSMISSIBILITY_UNITS[r["unit"]]) for r in response_rows(der) if r["name"] in pd.responses]
    numerator_items = [(pd.labels[name], [f"{pd.labels[name]}_n{k}" for k in range(len(tf.numerators[name, tf.roads[0]]))])
                       for name in pd.responses]
    mixed = _mixed(der, spec_)
    text = codegen.render(
        "peaks.py.j2",
        subject=spec_.get("subject", model.name), source=spec_.get("source", ""), model_file=_relative(model.file),
        model_name=model.name, polynomial=f"{model.references.get('denominator', 'D')}(s)",
        responses=rows, degrees=pd.degrees, numerator_degrees=pd.numerator_degrees,
        parameters=parameter_rows(model.parameters), args=", ".join(p.name for p in model.parameters),
        orders=[{"larger": str(on), "smaller": str(off)} for on, off in semiactive_pairs(model)],
        coefficient_source=model.references.get("coefficient_source", ""),
        coefficients=coefficients, denominator_names=denominator_names(tf.degree), numerator_items=numerator_items,
        labels=pd.labels, hurwitz=hurwitz, hurwitz_names=hurwitz_names, spectra=spectra,
        q_names=[str(qk) for qk in pd.q], p_names=p_names, stationarity=stationarity,
        stationarity_ops=sum(s["block"].ops for s in stationarity), mixed=mixed, examples=_examples(model, "peak_examples"),
        sympy_version=sp.__version__,
    )
    formulas = [Formula(f"{spec_['module']}.stationarity.{name}", spec_.get("source", ""), sp.Tuple(*pd.closed_forms[name]))
                for name in pd.responses]
    formulas += [Formula(f"{spec_['module']}.peak_gain.{name}", spec_.get("source", ""),
                         sp.Tuple(*pd.closed_forms[name], tf.rational(name))) for name in pd.responses]
    if mixed:
        formulas.append(Formula(f"{spec_['module']}.mixed_h2_hinf_damping", mixed["source"], sp.Tuple(mixed["J"], mixed["optimum"])))
    return Artifact(f"{spec_['module']}.py", text, formulas)


def sweep_peak(num: list, den: list, points: int = 300) -> tuple[mp.mpf, mp.mpf]:
    """``max_w |N(jw)/D(jw)|`` and its ``w`` by a dense sweep and golden-section
    refinement of every local maximum in mpmath; independent of the stationarity
    polynomial.

    The log grid (evaluated in double precision, only to bracket the maxima) spans
    four decades either side of the modal frequencies and adds, for every pole
    ``sigma + j w_d``, the points ``w_d + k sigma`` (k = -3..3), so that a sharp
    resonance is always bracketed; each bracket is then refined at 25 digits.
    """
    with mp.workdps(25):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]

        def gain(w):
            s = mp.mpc(0, w)
            return abs(mp.polyval(num[::-1], s) / mp.polyval(den[::-1], s))

        poles = mp.polyroots(den[::-1], maxsteps=200, extraprec=60)
        scales = [float(abs(r)) for r in poles]
        lo, hi = min(scales) / 10**4, max(scales) * 10**4
        grid = {0.0} | {lo * (hi / lo) ** (k / points) for k in range(points + 1)}
        for r in poles:
            for k in range(-3, 4):
                w = float(abs(mp.im(r)) + k * abs(mp.re(r)))
                if w > 0:
                    grid.add(w)
            grid.add(float(abs(r)))
        grid = sorted(grid)
        num_f, den_f = [float(c) for c in num[::-1]], [float(c) for c in den[::-1]]

        def gain_float(w):
            n = d = 0j
            for c in num_f:
                n = n * 1j * w + c
            for c in den_f:
                d = d * 1j * w + c
            return abs(n / d)

        values = [gain_float(w) for w in grid]
        best_value, best_w = gain(mp.mpf(0)), mp.mpf(0)
        golden = (mp.sqrt(5) - 1) / 2
        for i in range(1, len(grid) - 1):
            if values[i] >= values[i - 1] and values[i] >= values[i + 1]:
                a, b = mp.mpf(grid[i - 1]), mp.mpf(grid[i + 1])
                c, d = b - golden * (b - a), a + golden * (b - a)
                fc, fd = gain(c), gain(d)
                while b - a > mp.mpf(10) ** -18 * b:
                    if fc > fd:
                        b, d, fd = d, c, fc
                        c = b - golden * (b - a)
                        fc = gain(c)
                    else:
                        a, c, fc = c, d, fd
                        d = a + golden * (b - a)
                        fd = gain(d)
                w = (a + b) / 2
                value = gain(w)
                if value > best_value:
                    best_value, best_w = value, w
        return best_value, best_w




def check(module_: types.ModuleType, der: Derivation) -> dict:
    """Max relative errors of the emitted peak evaluators, per formula and check.

    ``coefficients``: the emitted ``r_k`` against the closed forms at 30 digits;
    ``sweep`` and ``omega``: :func:`peak_gain` against :func:`sweep_peak`;
    ``boundary``: the mixed optimum at the reference limits, and at two random points,
    against the sweep (the peak at the returned damper equals the limit, and a damper
    1e-7 nearer the index optimum violates it).  Deterministic."""
    model, tf = der.model, der.transfer
    spec_ = spec(der)
    name = spec_["module"]
    pd = peaks.derivation(der)
    symbols = [p.symbol for p in model.parameters]
    closed = {r: sp.lambdify(symbols, pd.closed_forms[r], "mpmath") for r in pd.responses}
    num = {r: sp.lambdify(symbols, tf.numerators[r, tf.roads[0]], "mpmath") for r in pd.responses}
    den = sp.lambdify(symbols, tf.denominator, "mpmath")
    nominal = {p.name: p.nominal for p in model.parameters}
    points = verification_points(model, 6) + [(k, {**nominal, **v}) for k, v in spec_.get("points", {}).items()]
    cols = [np.array([v[p.name] for _, v in points]) for p in model.parameters]
    errors: dict = {}
    for r in pd.responses:
        coefficients = module_.stationarity_coefficients(r, *cols)
        gains, omegas = module_.peak_gain(r, *cols)
        for index, (_, point) in enumerate(points):
            with mp.workdps(30):
                args = [mp.mpf(point[p.name]) for p in model.parameters]
                exact = list(closed[r](*args))
                n_, d_ = list(num[r](*args)), list(den(*args))
            scale = max(abs(c) for c in exact)
            for k, c in enumerate(exact):
                _record(errors, f"{name}.stationarity.{r}", "coefficients",
                        float(abs(mp.mpf(float(coefficients[k][index])) - c) / scale))
            value, w = sweep_peak(n_, d_)
            _record(errors, f"{name}.peak_gain.{r}", "sweep", max(_rel(float(gains[index]), value), PEAK_ROUNDING))
            err = _rel(float(omegas[index]), w) if w != 0 else float(omegas[index])
            _record(errors, f"{name}.peak_gain.{r}", "omega", max(err, PEAK_ROUNDING))
    mixed = spec_.get("mixed")
    if mixed:
        key = f"{name}.mixed_h2_hinf_damping"
        _record(errors, key, "boundary", PEAK_ROUNDING)
        design = optimize.designs(der)[mixed["design"]]
        reference_opt = design.optima[mixed["reference"]].closed
        at = {p.name: p.nominal for p in design.arguments}
        cases = [(at, tuple(mixed.get("factors", (1.1, 1.5))))]
        cases += [({p.name: v[p.name] for p in design.arguments}, (1.1, 1.5)) for _, v in random_points(model, 2, seed=77)]
        full = _full(model, design)
        for args, factors in cases:
            x_ref = float(sp.N(reference_opt.xreplace({p.symbol: v for p, v in zip(design.arguments, args.values())})))
            for factor in factors:
                n_, d_ = _coefficients_at(num[mixed["peak"]], den, full(args, x_ref))
                limit = float(sweep_peak(n_, d_)[0]) * factor
                best = module_.mixed_h2_hinf_damping(*args.values(), limit)
                c, c_star = float(best["cs"]), float(best["cs_comfort"])
                n_, d_ = _coefficients_at(num[mixed["peak"]], den, full(args, c))
                peak = sweep_peak(n_, d_)[0]
                if bool(best["active"]):
                    nearer = c + 1e-7 * (c_star - c)
                    n2, d2 = _coefficients_at(num[mixed["peak"]], den, full(args, nearer))
                    err = _rel(peak, limit) if sweep_peak(n2, d2)[0] > limit else 1.0
                else:
                    err = 0.0 if (peak <= limit and c == c_star) else 1.0
                _record(errors, key, "boundary", err)
    return errors


def _full(model, design):
    def values(args: dict, x: float) -> list:
        out = []
        for p in model.parameters:
            if p.symbol in design.substitution:
                out.append(x)
            elif p.symbol in design.fixed:
                out.append(design.fixed[p.symbol])
            else:
                out.append(args[p.name])
        return out
    return values


def _coefficients_at(num, den, values):
    with mp.workdps(30):
        args = [mp.mpf(v) for v in values]
        return list(num(*args)), list(den(*args))


def table_rows(module_, der: Derivation) -> tuple[list[dict], dict]:
    """The mixed optima of the LaTeX table and the reference dampers of its
    preamble, evaluated by the emitted code."""
    spec_ = spec(der)
    mixed = spec_["mixed"]
    model = der.model
    design = optimize.designs(der)[mixed["design"]]
    args = [p.nominal for p in design.arguments]
    full = _full(model, design)
    ref_x = float(sp.N(design.optima[mixed["reference"]].closed.xreplace({p.symbol: v for p, v in zip(design.arguments, args)})))
    reference_peak = float(module_.peak_gain(mixed["peak"], *full(dict(zip([p.name for p in design.arguments], args)), ref_x))[0])
    factors = tuple(mixed.get("factors", (1.1, 1.5)))
    limits = np.array(factors) * reference_peak
    best = module_.mixed_h2_hinf_damping(*args, limits)
    J = sp.lambdify([p.symbol for p in design.arguments] + [design.variable], _mixed(der, spec_)["J"])
    x_star = float(best["cs_comfort"][0])
    j_star = float(J(*args, x_star))
    critical = mixed.get("critical")
    rows = []
    for k, factor in enumerate(factors):
        row = {
            "factor": f"{factor:.2f}", "limit": f"{limits[k]:.3f}", "cs": f"{best['cs'][k]:.2f}",
            "comfort": f"{best['comfort'][k]:.1f}", "increase": f"{100.0 * (best['comfort'][k] / j_star - 1.0):.1f}",
            "omega": f"{best['omega'][k]:.2f}", "active": "yes" if best["active"][k] else "no",
        }
        if critical:
            c = float(sp.N(sp.sympify(critical).xreplace({p.symbol: v for p, v in zip(design.arguments, args)})))
            row["zeta"] = f"{best['cs'][k] / c:.3f}"
        rows.append(row)
    names = dict(zip([p.name for p in design.arguments], args))
    head = {
        "cs_reference": f"{ref_x:.2f}", "reference_peak": f"{reference_peak:.4f}", "cs_comfort": f"{x_star:.2f}",
        "comfort_peak": f"{float(module_.peak_gain(mixed['peak'], *full(names, x_star))[0]):.4f}",
        "cs_peak": f"{float(best['cs_peak'][0]):.2f}", "min_peak": f"{float(best['min_peak'][0]):.4f}",
        "comfort_star": f"{j_star:.1f}",
    }
    return rows, head


def latex(der: Derivation, module_) -> Artifact:
    """``latex/<model>_peaks.tex``: the spectrum coefficients behind the peak polynomial
    and the mixed H2/H-infinity optima at the nominal point."""
    spec_ = spec(der)
    model = der.model
    pd = peaks.derivation(der)
    names = {dk: f"d_{{{k}}}" for k, dk in enumerate(pd.d)}
    formulas = [{"id": f"{spec_['module']}.spectrum.q{k}", "lhs": f"q_{{{k}}}", "lines": codegen.latex_lines(e, names=names)}
                for k, e in enumerate(pd.denominator_spectrum)]
    labels = {n: (model.responses[n].label or n) for n in pd.responses}
    degrees = [(labels[n], n.replace("_", r"\_"), pd.numerator_degrees[n], pd.degrees[n]) for n in pd.responses]
    mixed = spec_.get("mixed")
    rows, head = table_rows(module_, der) if mixed else ([], {})
    design = optimize.designs(der)[mixed["design"]] if mixed else None
    tex = latex_names(model)
    at = ", ".join(rf"${tex[p.symbol]} = {p.nominal:g}$" for p in design.arguments) if mixed else ""
    text = codegen.render(
        "latex/mixed_optima.tex.j2", formulas=formulas, degrees=degrees, rows=rows, head=head,
        polynomial=documents._polynomial(model), n=der.transfer.degree, mixed=mixed or {},
        index_label=labels.get(mixed["index"], "") if mixed else "", peak_label=labels.get(mixed["peak"], "") if mixed else "",
        reference_label=(model.responses[mixed["reference"]].label if mixed else ""), at=at,
        label=model.name.replace("_", "-"), has_zeta=bool(mixed and mixed.get("critical")),
        transfer_label=f"tab:{model.name.replace('_', '-')}-transfer",
    )
    return Artifact(f"latex/{model.name}_peaks.tex", text)
