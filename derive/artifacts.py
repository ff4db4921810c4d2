"""What ``make derive`` writes: data for each template, rendered into text.

Each ``*_artifact`` function takes derived expressions, prepares the data its
template needs (code lines, LaTeX lines, op counts) and returns an
:class:`Artifact`: the rendered text plus the formulas it contains, for the
manifest and for :mod:`derive.verify`.
"""
from __future__ import annotations

import types
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import codegen, h2, indices, models, optimize, peaks, schemes, verify
from .forms import over_denominator, ratio_display, thesis_form
from .symbols import PASSIVE, S0, coff, con, cs, ks, ku, ms, mu, zeta_off, zeta_on
from .transfer import denominator_names, numerator_names

#: Thesis source of each quarter-car response's mean square.
MEAN_SQUARE_SOURCES = {
    "acceleration": "(3.12), Appendix 1; passive (2.16)",
    "suspension": "(3.13), Appendix 1",
    "tire": "(3.14), Appendix 1",
    "sprung_velocity": "section 5.2 (no printed form)",
    "unsprung_velocity": "section 5.2 (no printed form)",
    "unsprung_acceleration": "Table 5.2 (no printed form)",
}

TRANSFER_SOURCES = {
    "acceleration": "(3.8)",
    "suspension": "(3.9)",
    "tire": "(3.10)",
    "sprung_velocity": "(3.6)-(3.7) (no printed form)",
    "unsprung_velocity": "(3.6)-(3.7) (no printed form)",
    "unsprung_acceleration": "(3.6)-(3.7) (no printed form)",
}

DIMENSIONLESS_SOURCES = {"acceleration": "(3.20), Appendix 1", "suspension": "(3.21), Appendix 1", "tire": "(3.22), Appendix 1"}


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


def numerator_signs(tf) -> dict[str, int]:
    """Per response, the sign that makes every term of its numerator positive in the
    element values (:func:`derive.models.in_elements`), or +1 if there is none.

    The evaluators compute sign-normalised numerators: the integrals depend on
    ``|N|^2`` only, and a negation is a pass over the data."""
    signs = {}
    for name, coeffs in tf.numerators.items():
        polys = [sp.Poly(models.in_elements(c), *models.ELEMENT_PARAMETERS) for c in coeffs if c != 0]
        negative = all(all(x < 0 for x in p.coeffs()) for p in polys)
        signs[name] = -1 if negative else 1
    return signs


def _positive_element_form(name, expr: sp.Expr) -> sp.Poly:
    """``expr`` as a polynomial in the element values, which must have no negative
    term (what lets the schemes evaluate it without subtracting)."""
    poly = sp.Poly(models.in_elements(expr), *models.ELEMENT_PARAMETERS)
    if any(c < 0 for c in poly.coeffs()):
        raise RuntimeError(f"{name} has a negative term in the element values")
    return poly


def evaluator_coefficients(tf) -> list[tuple[sp.Symbol, sp.Expr]]:
    """The transfer-function coefficients as the evaluators compute them.

    First the element values of :data:`derive.models.ELEMENT_DAMPING`, then each
    coefficient (numerators times :func:`numerator_signs`) by a
    :class:`derive.schemes.Scheme` over its element form, smallest first so that the
    larger ones reuse them (``d_2`` is the tire's ``n_1`` plus ``ku ms``).  Every
    coefficient has nonnegative terms, so the scheme never subtracts."""
    signs = numerator_signs(tf)
    outputs = list(zip(denominator_names(len(tf.denominator) - 1), tf.denominator))
    for name, coeff_names in numerator_names(tf):
        outputs += [(cn, signs[name] * c) for cn, c in zip(coeff_names, tf.numerators[name])]
    scheme = schemes.Scheme(models.ELEMENT_PARAMETERS)
    elements = models.ELEMENT_DAMPING
    scheme.name(elements[0][0], sum(symbol for symbol, _ in elements[1:]))
    forms = [(sp.Symbol(name), _positive_element_form(name, expr).as_expr()) for name, expr in outputs]
    for target, form in sorted(forms, key=lambda item: len(sp.Add.make_args(item[1]))):
        scheme.assign(target, form)
    return list(elements) + scheme.lines


def _temporaries(steps) -> int:
    """How many ``_tmp<k>`` the steps define, so that a next stage numbers on."""
    return sum(1 for target, _ in steps if str(target).startswith("_tmp"))


def evaluator_integrals(tf, start: int = 0) -> tuple[list[tuple[sp.Symbol, sp.Expr]], list[str]]:
    """``S0 * I_n`` of every response over the shared denominator, and the
    Lienard-Chipart conditions that make the closed form valid.

    Three stages: the conditions and the numerators of the weights
    :func:`derive.h2.spectral_weights` (each is ``pi`` times a polynomial over a
    monomial, over the last Hurwitz minor ``Delta_{n-1}``), by one scheme so that the
    minor reuses them; the weights, with ``pi S0 / Delta_{n-1}`` formed once; then per
    response the spectrum coefficients of its sign-normalised numerator (one scheme,
    so that squares are shared) dotted with the weights.  Coefficients named alike in
    several numerators (the acceleration's are the sprung velocity's, shifted) are
    one symbol.  Temporaries are numbered from ``start``.  Returns the
    ``(target, expression)`` steps and the labels of the
    conditions they compute, in the order of the names ``stable_<k>``."""
    n = len(tf.denominator) - 1
    d = sp.symbols(denominator_names(n), positive=True)
    _, b = h2.coefficient_symbols(n)
    to_d = dict(zip(b, d))
    delta = sp.expand(h2.hurwitz_conditions(list(d))[n - 1])
    # the conditions the evaluator must test.  Every coefficient is a polynomial with
    # nonnegative terms in the element values (so d_k >= 0 for valid input); drop
    # the coefficients that are positive monomials (products of masses or
    # stiffnesses: the input checks cover them), and those that Delta_{n-1} > 0
    # implies because each of its positive terms has the coefficient as a factor
    # (Delta_3 = d1 d2 d3 - d0 d3^2 - d1^2 d4 > 0 forces d1 d2 d3 > 0).
    in_elements = {dk: _positive_element_form(dk, c) for dk, c in zip(d, tf.denominator)}
    positive_terms = [t for t in sp.Add.make_args(delta) if not t.could_extract_minus_sign()]

    def needed(expr: sp.Expr) -> bool:
        if expr not in in_elements:
            return True
        implied = all(t.has(expr) for t in positive_terms)
        return not (in_elements[expr].is_monomial or implied)

    conditions = [(label, expr) for label, expr in h2.lienard_chipart_conditions(list(d)) if needed(expr)]
    weights = []
    for m, expr in enumerate(h2.spectral_weights(n)):
        scaled = sp.cancel(expr.xreplace(to_d) * delta / sp.pi)
        numer, monomial = sp.fraction(scaled)
        if not sp.Poly(monomial, *d).is_monomial:
            raise RuntimeError(f"weight {m} is not a polynomial over a monomial, over Delta")
        weights.append((sp.expand(numer), monomial))
    # one symbol per distinct value: a numerator coefficient equal to a denominator
    # coefficient (the tire's n_3 is d_4) or to another numerator's is not recomputed
    signs = numerator_signs(tf)
    first_name: dict[sp.Expr, sp.Symbol] = {sp.expand(c): dk for c, dk in zip(tf.denominator, d)}
    for name, coeff_names in numerator_names(tf):
        for c, cn in zip(tf.numerators[name], coeff_names):
            if c != 0:
                first_name.setdefault(sp.expand(signs[name] * c), sp.Symbol(cn))
    gens = tuple(d) + tuple(sorted(set(first_name.values()) - set(d), key=str))
    scheme = schemes.Scheme(gens, start=start)
    for target, poly in sorted(
        [(sp.Symbol(f"stable_{k}"), expr) for k, (_, expr) in enumerate(conditions)]
        + [(sp.Symbol(f"weight_numerator_{m}"), numer) for m, (numer, _) in enumerate(weights)]
        + [(sp.Symbol(f"hurwitz_{n - 1}"), delta)],
        key=lambda item: len(sp.Add.make_args(item[1])),
    ):
        scheme.assign(target, poly)
    scale = sp.Symbol("scale")
    W = sp.symbols([f"w{m}" for m in range(n)])
    weight_lines = [(scale, sp.pi * S0 / scheme.known[scheme.poly(delta)])]
    for m, (numer, monomial) in enumerate(weights):
        weight_lines.append((W[m], scale * scheme.known[scheme.poly(numer)] / monomial))
    lines = list(scheme.lines) + weight_lines
    scheme.lines = []  # the same scheme (it knows d's products) for the responses, after the weights
    responses = []
    for name, _ in numerator_names(tf):
        coeffs = [0 if c == 0 else first_name[sp.expand(signs[name] * c)] for c in tf.numerators[name]]
        spectrum = h2.spectrum_coefficients(coeffs + [0] * (n - len(coeffs)))
        terms = [scheme.build(scheme.poly(c)) * W[m] for m, c in enumerate(spectrum) if c != 0]
        responses.append((sp.Symbol(name), sp.Add(*terms)))
    lines += scheme.lines + responses
    return lines, [label for label, _ in conditions]


def fused_mean_square(coefficient_steps, integral_steps, stability_labels) -> codegen.BufferedBlock:
    """Both stages as one buffered block (:func:`derive.codegen.buffered_block`):
    results straight into the caller's arrays ``out_<response>``, each stability
    condition checked as soon as it is computed, and ``con >= coff`` checked on the
    switched damping that the first step computes anyway."""
    switched = str(models.ELEMENT_DAMPING[0][0])
    after = {
        switched: [
            f"if not _least({switched}, axis=None) >= 0:",
            '    _check_ordered("con", "coff (con < coff)", con, coff, offset)',
        ]
    }
    for k in range(len(stability_labels)):
        after[f"stable_{k}"] = [
            f"if not _least(stable_{k}, axis=None) > 0:",
            f"    _check_stable(_STABILITY[{k}:{k + 1}], (stable_{k},), offset)",
        ]
    results = {name: f"out_{name}" for name in models.RESPONSES}
    return codegen.buffered_block(coefficient_steps + integral_steps, results, after, scalars=(str(S0),))


def _coefficient_outputs(tf, on: sp.Symbol = con, off: sp.Symbol = coff, signs=None) -> list[tuple[str, sp.Expr]]:
    outs = list(zip(denominator_names(len(tf.denominator) - 1), tf.denominator))
    for name, coeff_names in numerator_names(tf):
        sign = signs[name] if signs else 1
        outs.extend((cn, sign * c) for cn, c in zip(coeff_names, tf.numerators[name]))
    return [(name, thesis_form(expr, on, off)) for name, expr in outs]



# --- artifacts ----------------------------------------------------------------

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


def expanded_block(derivation: indices.QuarterCarDerivation) -> codegen.CodeBlock:
    """CSE of the six mean squares expanded in the car parameters."""
    block, _ = codegen.cse_block([(k, v) for k, v in derivation.mean_squares.items()])
    return block


def expanded_module(derivation: indices.QuarterCarDerivation) -> str:
    """Source of the expanded closed forms, for :mod:`derive.verify` to measure only."""
    return codegen.render(
        "expanded_check.py.j2", block=expanded_block(derivation), names=list(derivation.mean_squares)
    )


def quarter_car_module(derivation: indices.QuarterCarDerivation) -> Artifact:
    """``generated/quarter_car.py``: staged evaluators (coefficients, then I_4)."""
    tf = derivation.transfer
    n = len(tf.denominator) - 1
    coefficient_steps = evaluator_coefficients(tf)
    integral_steps, stability_labels = evaluator_integrals(tf, start=_temporaries(coefficient_steps))
    coefficients = codegen.scheme_block(coefficient_steps)
    integrals = codegen.scheme_block(integral_steps)
    fused = fused_mean_square(coefficient_steps, integral_steps, stability_labels)
    signs = numerator_signs(tf)
    unit, _ = codegen.cse_block(_coefficient_outputs(indices.unit_car_transfer(), zeta_on, zeta_off, signs))
    expanded = expanded_block(derivation)
    passive = optimize.passive_optima()
    finite = [(name, st.optimum) for name, st in passive.items() if st.optimum is not sp.oo]
    passive_block, _ = codegen.cse_block(finite)
    weighted = optimize.weighted_passive_optima()
    weighted_block, _ = codegen.cse_block([(name, st.optimum) for name, st in weighted.items()])
    stationarity_outputs, stationarity_names, degrees = [], [], []
    for name in optimize.ALPHA_INDICES:
        coeffs = optimize.alpha_stationarity(name).coefficients
        names = [f"{name}_s{k}" for k in range(len(coeffs))]
        stationarity_outputs += list(zip(names, coeffs))
        stationarity_names.append((name, names))
        degrees.append(len(coeffs) - 1)
    stationarity_block, _ = codegen.cse_block(stationarity_outputs)
    text = codegen.render(
        "quarter_car.py.j2",
        passive_optima=passive_block,
        passive_infinite=[name for name, st in passive.items() if st.optimum is sp.oo],
        responses_all=list(passive),
        weighted_optima=weighted_block,
        weighted_names=list(weighted),
        stationarity=stationarity_block,
        stationarity_names=stationarity_names,
        stationarity_degrees=degrees,
        alpha_indices=list(optimize.ALPHA_INDICES),
        responses=list(models.RESPONSES.items()),
        denominator_names=denominator_names(n),
        numerator_names=numerator_names(tf),
        coefficients=coefficients,
        stability_labels=stability_labels,
        fused=fused,
        output_names=[f"out_{name}" for name in models.RESPONSES],
        buffer_names=[f"_b{k}" for k in range(fused.buffers)],
        numerator_signs=signs,
        integrals=integrals,
        unit_coefficients=unit,
        expanded_ops=expanded.ops,
        dimensionless=list(indices.DIMENSIONLESS_SCALE),
        sympy_version=sp.__version__,
    )
    formulas = [
        Formula(f"quarter_car.mean_square.{k}", MEAN_SQUARE_SOURCES[k], v) for k, v in derivation.mean_squares.items()
    ]
    formulas += [
        Formula(f"quarter_car.transfer.{k}", TRANSFER_SOURCES[k], tf.rational(k)) for k in tf.numerators
    ]
    formulas += [
        Formula(f"quarter_car.optimal_cs.{k}", "Table 5.2, (5.18)", st.optimum) for k, st in passive.items()
    ]
    formulas += [
        Formula(f"quarter_car.optimal_cs_weighted.{k}", "section 5.3.2", st.optimum) for k, st in weighted.items()
    ]
    formulas += [
        Formula(f"quarter_car.optimal_alpha.{name}", "section 5.4.2", sp.Tuple(*optimize.alpha_stationarity(name).coefficients))
        for name in optimize.ALPHA_INDICES
    ]
    unit_tf = indices.unit_car_transfer()
    formulas += [
        # emitted as I_4 of the unit car's coefficients; tests prove it equals the
        # substituted closed form and Appendix 1
        Formula(
            f"quarter_car.dimensionless.{k}",
            DIMENSIONLESS_SOURCES[k],
            sp.Tuple(*unit_tf.numerators[k], *unit_tf.denominator),
        )
        for k in indices.DIMENSIONLESS_SCALE
    ]
    art = Artifact("quarter_car.py", text, formulas)
    art.ops = {"staged": coefficients.ops + integrals.ops, "expanded": expanded.ops}
    return art


# --- LaTeX ----------------------------------------------------------------------

def _display(fid: str, lhs: str, expr: sp.Expr, width: int = 72, names: dict | None = None) -> dict:
    return {"id": fid, "lhs": lhs, "lines": codegen.latex_lines(expr, width=width, names=names)}


def _heading(name: str, source: str) -> str:
    """Table heading of one response: thesis symbol, API name, source equation."""
    tex_name = name.replace("_", r"\_")
    return rf"${models.RESPONSES[name][2]}$ (\texttt{{{tex_name}}}), {source}"


def h2_latex() -> Artifact:
    """``latex/h2_integrals.tex``: I_1 .. I_4 in the generic coefficients."""
    formulas = []
    for n in range(1, 5):
        expr = h2.residue_integral(n)
        num, den = sp.fraction(expr)
        # pi over the (short) denominator in front, the long numerator broken
        shown = sp.Mul(sp.pi / den, sp.expand(num / sp.pi), evaluate=False)
        formulas.append(_display(f"h2.I{n}", f"I_{{{n}}}", shown))
    text = codegen.render("latex/h2_integrals.tex.j2", formulas=formulas)
    return Artifact("latex/h2_integrals.tex", text)


def _coefficient_rows(prefix: str, tf, names, sources: dict, form, denominator_heading: str) -> list[dict]:
    """Table rows of a transfer function's coefficients: the shared denominator, then
    each response's numerator, formula ids ``<prefix>.denominator.d<k>`` and
    ``<prefix>.<response>.n<k>``."""
    rows = [{"heading": denominator_heading}]
    for k, c in enumerate(tf.denominator):
        rows.append(_display(f"{prefix}.denominator.d{k}", f"d_{{{k}}}", form(c), width=60))
    for name in names:
        rows.append({"heading": _heading(name, sources[name])})
        for k, c in enumerate(tf.numerators[name]):
            rows.append(_display(f"{prefix}.{name}.n{k}", f"n_{{{k}}}", form(c), width=60))
    return rows


def transfer_latex(tf) -> Artifact:
    """``latex/quarter_car_transfer.tex``: D_SA and every numerator, thesis notation."""
    rows = _coefficient_rows(
        "quarter_car.transfer", tf, tf.numerators, TRANSFER_SOURCES, thesis_form,
        r"denominator $D_{SA}(s) = \sum_{k} d_{k} s^{k}$ (3.8)",
    )
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title="Quarter-car transfer functions H_y(s) = N_y(s) / D_SA(s), road velocity input.",
        preamble=(
            r"Transfer functions from the road velocity to each response, "
            r"$H_{y}(s) = \sum_{k} n_{k} s^{k} / D_{SA}(s)$, derived from the force balances "
            r"(5.19)--(5.20) through the state space (3.6)."
        ),
        caption=r"Transfer-function coefficients of the semiactive quarter car (passive: $C_{off} = C_{on} = C_{s}$).",
        label="tab:quarter-car-transfer",
        rows=rows,
    )
    return Artifact("latex/quarter_car_transfer.tex", text)


def passive_latex(derivation) -> Artifact:
    """``latex/quarter_car_passive.tex``: the six passive mean squares in closed form."""
    formulas = []
    for name, expr in derivation.mean_squares.items():
        shown = ratio_display(expr.subs(PASSIVE), cs, front=sp.pi * S0)
        label = models.RESPONSES[name][2]
        formulas.append(_display(f"quarter_car.passive.{name}", rf"E[({label})^{{2}}]", shown))
    text = codegen.render(
        "latex/formula_list.tex.j2",
        title="Passive quarter car: mean-square responses in closed form.",
        preamble=(
            r"Passive suspension ($C_{off} = C_{on} = C_{s}$), white-noise road velocity of "
            r"spectral density $S_{0}$; the comfort index reproduces (2.16)."
        ),
        formulas=formulas,
    )
    return Artifact("latex/quarter_car_passive.tex", text)


def unit_car_latex() -> Artifact:
    """``latex/quarter_car_dimensionless.tex``: the unit-car coefficients (3.20)-(3.22)."""
    rows = _coefficient_rows(
        "quarter_car.unit", indices.unit_car_transfer(), indices.DIMENSIONLESS_SCALE, DIMENSIONLESS_SOURCES,
        lambda c: thesis_form(c, zeta_on, zeta_off), r"denominator $\sum_{k} d_{k} s^{k}$",
    )
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title="Dimensionless quarter car: coefficients of the unit car (ms = 1, omega_u = 1).",
        preamble=(
            r"With $M_{s} = 1$ and $\omega_{u} = 1$ (so $M_{u} = K_{u} = r_{m}$, $K_{s} = r_{m}/r_{k}$, "
            r"$C = 2 \zeta \sqrt{r_{m}/r_{k}}$), the left-hand sides of (3.20)--(3.22) are "
            r"$\sqrt{I_{4}(N_{y}, D)/\pi}$ with the coefficients below."
        ),
        caption=r"Unit-car transfer-function coefficients in $r_{m}, r_{k}, \zeta_{off}, \zeta_{on}, \alpha$.",
        label="tab:quarter-car-unit",
        rows=rows,
    )
    return Artifact("latex/quarter_car_dimensionless.tex", text)


def mean_square_latex(tf) -> Artifact:
    """``latex/quarter_car_mean_square.tex``: how the semiactive mean squares are formed."""
    n = len(tf.denominator) - 1
    d = sp.symbols(denominator_names(n), positive=True)
    formulas = [
        _display(f"quarter_car.hurwitz.{k}", rf"\Delta_{{{k}}}", c, names={x: f"d_{{{i}}}" for i, x in enumerate(d)})
        for k, c in enumerate(h2.hurwitz_conditions(list(d)))
    ]
    text = codegen.render(
        "latex/formula_list.tex.j2",
        title="Semiactive quarter car: mean squares from the coefficient tables and I_4.",
        preamble=(
            r"For each response $y$, $E[y^{2}] = S_{0}\, I_{4}(a_{k} = n_{k}, b_{k} = d_{k})$ with the "
            r"coefficients of Table~\ref{tab:quarter-car-transfer} and $I_{4}$ of (3.11); the closed "
            r"forms expanded in the car parameters are those of Appendix 1 (verified identical). "
            r"They hold when $D_{SA}$ is Hurwitz, that is when all of the following are positive:"
        ),
        formulas=formulas,
    )
    return Artifact("latex/quarter_car_mean_square.tex", text)


def document_latex(sections: list[tuple[str, str]]) -> Artifact:
    """``latex/document.tex``: the standalone document that inputs every fragment."""
    text = codegen.render(
        "latex/document.tex.j2",
        sections=[{"title": t, "file": f} for t, f in sections],
        sympy_version=sp.__version__,
    )
    return Artifact("latex/document.tex", text)


# --- full car -------------------------------------------------------------------

def full_car_module() -> Artifact:
    """``generated/full_car.py``: A, L of (4.5) and the output rows, from derive/full_car."""
    from . import full_car

    A, L = full_car.state_matrices()
    names = [p.name for p in full_car.PARAMETERS]
    entries, a_entries, l_entries = [], [], []
    for matrix, target, label in ((A, a_entries, "a"), (L, l_entries, "l")):
        for i in range(matrix.rows):
            for j in range(matrix.cols):
                if matrix[i, j] != 0:
                    name = f"{label}{i + 1:02d}{j + 1:02d}"
                    entries.append((name, thesis_form_corners(matrix[i, j], full_car)))
                    target.append((i, j, name))
    matrices, _ = codegen.cse_block(entries)
    outputs = full_car.output_maps()
    flat, output_entries = [], []
    for oname, (C, D) in outputs.items():
        c_entries, d_entries = [], []
        for row, target, label in ((C, c_entries, "c"), (D, d_entries, "d")):
            for j in range(row.cols):
                if row[0, j] != 0:
                    var = f"{oname}_{label}{j}"
                    flat.append((var, row[0, j]))
                    target.append((j, var))
        output_entries.append((oname, c_entries, d_entries))
    outputs_block, _ = codegen.cse_block(flat)
    table = full_car.table_4_1()
    positive = [p.name for p in full_car.PARAMETERS if p.is_positive] + [
        f"cs{i}" for i in full_car.CORNERS
    ]
    text = codegen.render(
        "full_car.py.j2",
        parameters=names,
        table=[(k, repr(float(v))) for k, v in table.items()],
        states=list(full_car.STATE_DESCRIPTIONS),
        inputs=[s.name for s in full_car.INPUTS],
        outputs=list(outputs),
        positive=positive,
        matrices=matrices,
        a_entries=a_entries,
        l_entries=l_entries,
        outputs_block=outputs_block,
        output_entries=output_entries,
        sympy_version=sp.__version__,
    )
    formulas = [
        Formula("full_car.A", "Appendix 3 (A), (4.5)", sp.ImmutableMatrix(A)),
        Formula("full_car.L", "Appendix 3 (L), (4.5)", sp.ImmutableMatrix(L)),
        Formula("full_car.outputs", "Table 4.3 responses, section 4.3", sp.Tuple(*[sp.Tuple(*c) for c in outputs.values()])),
    ]
    return Artifact("full_car.py", text, formulas)


def thesis_form_corners(expr: sp.Expr, full_car) -> sp.Expr:
    """Group ``con_i`` as ``(con_i - coff_i)`` at each corner (Appendix 3's conoff_i)."""
    pairs = [(full_car.con[i], full_car.coff[i]) for i in full_car.CORNERS if expr.has(full_car.con[i])]
    return thesis_form(expr, pairs=pairs) if pairs else expr


def full_car_latex_names(full_car) -> dict:
    """Thesis notation for the full-car symbols (Table 4.1), corner index last."""
    names = {full_car.ms: "M_{s}", full_car.Ixx: "I_{xx}", full_car.Iyy: "I_{yy}",
             full_car.kf: "K_{F}", full_car.kr: "K_{R}", full_car.tf: "t_{f}", full_car.tr: "t_{r}",
             full_car.lf: "l_{f}", full_car.lr: "l_{r}", full_car.xd: "x_{d}", full_car.yd: "y_{d}"}
    for i in full_car.CORNERS:
        names.update({full_car.mu[i]: f"M_{{u{i}}}", full_car.ks[i]: f"K_{{s{i}}}", full_car.ku[i]: f"K_{{u{i}}}",
                      full_car.cu[i]: f"C_{{u{i}}}", full_car.coff[i]: f"C_{{off{i}}}", full_car.con[i]: f"C_{{on{i}}}",
                      full_car.cs[i]: f"C_{{s{i}}}"})
    return names


def full_car_latex() -> Artifact:
    """``latex/full_car_matrices.tex``: every non-zero entry of A and L (Appendix 3)."""
    from . import full_car

    names = full_car_latex_names(full_car)
    A, L = full_car.state_matrices()
    rows = []
    for matrix, letter, title in ((A, "a", r"system matrix $A$ ($14 \times 14$)"),
                                  (L, "L", r"disturbance matrix $L$ ($14 \times 8$)")):
        rows.append({"heading": title + ", non-zero entries"})
        for i in range(matrix.rows):
            for j in range(matrix.cols):
                if matrix[i, j] != 0:
                    rows.append({
                        "id": f"full_car.{letter.upper()}.{i + 1}.{j + 1}",
                        "lhs": f"{letter}_{{{i + 1},{j + 1}}}",
                        "lines": codegen.latex_lines(
                            over_denominator(thesis_form_corners(matrix[i, j], full_car)), width=64, names=names
                        ),
                    })
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title="Full car: non-zero entries of A and L, (4.5), Table 4.2 state order.",
        preamble=(
            r"The 14-state full-car model $\dot{x} = A x + L \xi$ of (4.5): states of Table 4.2, inputs "
            r"$\xi$ the four road displacements $x_{\xi i}$, then the four road velocities $v_{\xi i}$; "
            r"corners 1 front-left, "
            r"2 rear-left, 3 rear-right, 4 front-right.  Derived from the element forces; every entry "
            r"agrees with Appendix 3.  Entries not listed are zero."
        ),
        caption=r"Full-car system and disturbance matrices (hybrid configuration; passive: "
                r"$C_{off i} = C_{on i} = C_{s i}$, skyhook $\alpha = 1$, groundhook $\alpha = 0$).",
        label="tab:full-car-matrices",
        rows=rows,
    )
    return Artifact("latex/full_car_matrices.tex", text)


def full_car_latex_names_by_tex() -> dict[str, str]:
    """LaTeX name -> symbol name of the full-car symbols, for the manifest."""
    from . import full_car

    return {tex: str(sym) for sym, tex in full_car_latex_names(full_car).items()}


def _squared_display(st) -> sp.Expr:
    """``a / b`` of a passive optimum (its square), numerator collected in the
    stiffnesses and broken over lines, as Table 5.2 prints it under the root."""
    from .forms import positive_differences

    num, den = sp.fraction(sp.factor(positive_differences(sp.factor(st.a / st.b))))
    den = positive_differences(den)
    if den.could_extract_minus_sign():
        num, den = -num, -den
    num = sp.collect(sp.expand(num), [ks, ku], lambda c: positive_differences(sp.factor(c)))
    return sp.Mul(1 / den, num, evaluate=False)


def optima_latex(alphas: dict[str, float]) -> Artifact:
    """``latex/quarter_car_optima.tex``: Table 5.2 derived, its numbers, the weighted
    optima and the section 5.4.2 alphas (``alphas`` evaluated by the emitted code)."""
    from . import printed

    table = {ms: 240, mu: 36, ks: 16000, ku: 160000}
    scale = 2 * sp.sqrt(ks * ms)
    formulas, values = [], []
    for name, st in optimize.passive_optima().items():
        label = models.RESPONSES[name][2]
        if st.optimum is sp.oo:
            values.append({"label": label, "cs": r"$\infty$", "zeta": r"$\infty$", "thesis_cs": r"$\infty$", "thesis_zeta": r"$\infty$"})
            continue
        formulas.append(_display(f"quarter_car.optimal_cs.{name}", rf"(C_{{s}}^{{*}})^{{2}}\ ({label})", _squared_display(st)))
        value = sp.N(st.optimum.subs(table), 30)
        thesis_cs, thesis_zeta = printed.TABLE_5_2_VALUES[name]
        values.append({
            "label": label, "cs": f"{float(value):.2f}", "zeta": f"{float(value / scale.subs(table)):.3f}",
            "thesis_cs": f"{thesis_cs:g}", "thesis_zeta": f"{thesis_zeta:.3f}",
        })
    weighted = []
    for name, st in optimize.weighted_passive_optima().items():
        first, second = optimize.WEIGHTED[name]
        lhs = (
            rf"(C_{{s}}^{{*}})^{{2}}\ [(1-\beta)\,({models.RESPONSES[first][2]})"
            rf" + \beta\,({models.RESPONSES[second][2]})]"
        )
        weighted.append(_display(f"quarter_car.optimal_cs_weighted.{name}", lhs, _squared_display(st)))
    alpha_rows = [
        {"label": models.RESPONSES[name][2], "alpha": f"{alphas[name]:.3f}", "thesis": f"{printed.ALPHA_5_4_2[name]:.3f}"}
        for name in optimize.ALPHA_INDICES
    ]
    text = codegen.render("latex/optima.tex.j2", formulas=formulas, values=values, weighted=weighted, alphas=alpha_rows)
    return Artifact("latex/quarter_car_optima.tex", text)


# --- peak transmissibility (derive/peaks.py) ----------------------------------------

def peaks_module() -> Artifact:
    """``generated/peaks.py``: peak gains from the stationarity polynomials, and the
    mixed H2/H-infinity passive damper."""
    der = peaks.derivation()
    tf = der.transfer
    coefficients, _ = codegen.cse_block(_coefficient_outputs(tf))
    minors = h2.hurwitz_conditions(list(der.d))
    hurwitz_names = [f"hurwitz_{k}" for k in range(len(minors))]
    hurwitz, _ = codegen.cse_block(list(zip(hurwitz_names, minors)))
    spectrum_outputs = [(str(qk), e) for qk, e in zip(der.q, der.denominator_spectrum)]
    p_names = [(name, [f"{name}_p{k}" for k in range(len(der.p[name]))]) for name in tf.numerators]
    for name, names in p_names:
        spectrum_outputs += list(zip(names, der.numerator_spectra[name]))
    spectra, start = codegen.cse_block(spectrum_outputs)
    stationarity_outputs, stationarity_names = [], []
    for name in tf.numerators:
        names = [f"{name}_r{k}" for k in range(len(der.stationarity[name]))]
        stationarity_outputs += list(zip(names, der.stationarity[name]))
        stationarity_names.append((name, names))
    stationarity_block, _ = codegen.cse_block(stationarity_outputs, start=start)
    J, c_star = peaks.passive_comfort()
    comfort, _ = codegen.cse_block([("comfort", J)])
    comfort_optimum, _ = codegen.cse_block([("cs_comfort", c_star)])
    text = codegen.render(
        "peaks.py.j2",
        responses=[(name, info[0], peaks.TRANSMISSIBILITY_UNITS[info[1]]) for name, info in models.RESPONSES.items()],
        degrees=der.degrees,
        numerator_degrees={name: len(c) - 1 for name, c in tf.numerators.items()},
        denominator_names=denominator_names(len(tf.denominator) - 1),
        numerator_names=numerator_names(tf),
        coefficients=coefficients,
        hurwitz=hurwitz,
        hurwitz_names=hurwitz_names,
        spectra=spectra,
        q_names=[str(qk) for qk in der.q],
        p_names=p_names,
        stationarity=stationarity_block,
        stationarity_names=stationarity_names,
        comfort=comfort,
        comfort_optimum=comfort_optimum,
        sympy_version=sp.__version__,
    )
    return Artifact("peaks.py", text, peaks_formulas())


def peaks_formulas() -> list[Formula]:
    """The formulas of ``generated/peaks.py``, for the manifest."""
    der = peaks.derivation()
    J, c_star = peaks.passive_comfort()
    out = [Formula(f"peaks.stationarity.{name}", peaks.SOURCES[name], sp.Tuple(*r)) for name, r in der.closed_forms.items()]
    out += [
        Formula(f"peaks.peak_gain.{name}", peaks.SOURCES[name], sp.Tuple(*der.closed_forms[name], der.transfer.rational(name)))
        for name in der.closed_forms
    ]
    out.append(Formula("peaks.mixed_h2_hinf_damping", "(2.16), Table 5.2, sections 5.3.3, 6.2", sp.Tuple(J, c_star)))
    return out


def peaks_table_rows(module: types.ModuleType, factors=peaks.TABLE_LIMIT_FACTORS, car=peaks.TABLE_5_1) -> tuple[list[dict], dict]:
    """The mixed optima of the LaTeX table (rows) and the reference dampers of its
    preamble (head), evaluated by the emitted code."""
    cs_tire = float(sp.N(optimize.passive_optima()["tire"].optimum.subs(dict(zip((ms, mu, ks, ku), car)))))
    reference_peak = float(module.peak_gain("acceleration", *car, cs_tire, cs_tire, 0.5)[0])
    limits = np.array(factors) * reference_peak
    best = module.mixed_h2_hinf_damping(*car, limits)
    J, c_star = peaks.passive_comfort()
    values = dict(zip((ms, mu, ks, ku), car))
    j_star = float(sp.N(J.subs(values).subs(cs, c_star.subs(values))))
    critical = 2.0 * (car[2] * car[0]) ** 0.5
    rows = []
    for k, factor in enumerate(factors):
        rows.append({
            "factor": f"{factor:.2f}",
            "limit": f"{limits[k]:.3f}",
            "cs": f"{best['cs'][k]:.2f}",
            "zeta": f"{best['cs'][k] / critical:.3f}",
            "comfort": f"{best['comfort'][k]:.1f}",
            "increase": f"{100.0 * (best['comfort'][k] / j_star - 1.0):.1f}",
            "omega": f"{best['omega'][k]:.2f}",
            "active": "yes" if best["active"][k] else "no",
        })
    head = {
        "cs_tire": f"{cs_tire:.2f}",
        "reference_peak": f"{reference_peak:.4f}",
        "cs_comfort": f"{float(best['cs_comfort'][0]):.2f}",
        "comfort_peak": f"{float(module.peak_gain('acceleration', *car, best['cs_comfort'][0], best['cs_comfort'][0], 0.5)[0]):.4f}",
        "cs_peak": f"{float(best['cs_peak'][0]):.2f}",
        "min_peak": f"{float(best['min_peak'][0]):.4f}",
        "comfort_star": f"{j_star:.1f}",
    }
    return rows, head


def peaks_latex(module: types.ModuleType) -> Artifact:
    """``latex/quarter_car_mixed_optima.tex``: the spectrum coefficients behind the peak
    polynomial and the mixed H2/H-infinity optima of the Table 5.1 car."""
    der = peaks.derivation()
    names = {dk: f"d_{{{k}}}" for k, dk in enumerate(der.d)}
    formulas_tex = [
        {"id": f"peaks.spectrum.q{k}", "lhs": f"q_{{{k}}}", "lines": codegen.latex_lines(e, names=names)}
        for k, e in enumerate(der.denominator_spectrum)
    ]
    rows, head = peaks_table_rows(module)
    text = codegen.render(
        "latex/mixed_optima.tex.j2",
        formulas=formulas_tex,
        degrees=[(models.RESPONSES[name][2], name.replace("_", r"\_"), len(der.transfer.numerators[name]) - 1, deg)
                 for name, deg in der.degrees.items()],
        rows=rows,
        head=head,
    )
    return Artifact("latex/quarter_car_mixed_optima.tex", text)


def peaks_artifacts() -> list[Artifact]:
    """``generated/peaks.py`` and ``generated/latex/quarter_car_mixed_optima.tex``."""
    module = peaks_module()
    return [module, peaks_latex(verify.load(module.text, "generated.peaks"))]
