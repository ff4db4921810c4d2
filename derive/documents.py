"""The LaTeX fragments of a model: transfer-function coefficient tables, how each mean
square is formed, passive closed forms, optima with the printed values beside the
engine's, and the coefficients of reparametrised evaluators.

Every formula sits between ``% formula: <id>`` and ``% end formula`` lines (the tests
parse each back and evaluate it against the generated module).  Nothing here names a
particular car: titles, labels and sources come from the model.
"""
from __future__ import annotations

import sympy as sp

from . import codegen, evaluation, h2, optimize
from . import vocabulary as V
from .artifacts import Artifact, latex_names, readable
from .evaluation import S0
from .forms import grouped_differences, positive_differences, ratio_display
from .indices import CLOSED_FORM_DEGREE, Derivation
from .transfer import denominator_names


#: The standalone document's text width (11 pt, A4, 2.2 cm margins), pt.
TEXT_WIDTH = 470.0
#: A coefficient table's expression column (the text width less the coefficient's name).
COLUMN_WIDTH = 400.0


def _display(fid: str, lhs: str, expr: sp.Expr, names: dict, width: float | None = None) -> dict:
    """One formula, on one line if it fits ``width`` (pt; by default the text width less
    the left-hand side, the ``=`` and the continuation indent), else broken between
    terms; where the given form has a term too long to break (a product of long sums),
    its expanded form, which breaks at every term."""
    width = width or TEXT_WIDTH - codegen.display_width(lhs) - 40.0
    lines = codegen.latex_lines(expr, width=width, names=names)
    if _widest(lines) > width:
        expanded = sp.expand(expr)
        alternative = codegen.latex_lines(expanded, width=width, names=names)
        if _widest(alternative) < _widest(lines):
            lines = alternative
    return {"id": fid, "lhs": lhs, "lines": lines, "width": width}


def _widest(lines: list[str]) -> float:
    return max(codegen.display_width(line) for line in lines)


def fits(formula: dict, max_lines: int = 30) -> bool:
    """Whether a displayed formula fits a page: few enough lines, none too long."""
    return len(formula["lines"]) <= max_lines and _widest(formula["lines"]) <= formula["width"]


def _decimal(c) -> sp.Expr:
    """A filter coefficient to 12 significant digits; an integer as an integer (``s^{8}``,
    not ``1.0 s^{8}``)."""
    value = sp.Float(sp.N(c, 17), 12)
    return sp.Integer(int(value)) if value == int(value) else value


def _label(r) -> str:
    if r.label:
        return r.label
    return r"y"


def _tex(text: str) -> str:
    return text.replace("_", r"\_")


def _heading(name: str, r) -> str:
    source = f", {r.source}" if r.source else ""
    return rf"${_label(r)}$ (\texttt{{{_tex(name)}}}){source}"


def _title(model: V.Model) -> str:
    return model.title


def _polynomial(model: V.Model) -> str:
    """The characteristic polynomial's name in LaTeX (``D_SA`` -> ``D_{\\mathrm{SA}}``)."""
    name = model.references.get("denominator", "D")
    head, _, sub = name.partition("_")
    if len(sub) > 1 and sub.isalpha():  # a word or an abbreviation, set upright
        sub = rf"\mathrm{{{sub}}}"
    return f"{head}_{{{sub}}}" if sub else head


def transfer_latex(der: Derivation) -> Artifact:
    """``latex/<model>_transfer.tex``: the shared denominator and every numerator."""
    model, tf = der.model, der.transfer
    names = latex_names(model)
    polynomial = _polynomial(model)
    source = model.references.get("denominator_source", "")
    rows = [{"heading": rf"denominator ${polynomial}(s) = \sum_{{k}} d_{{k}} s^{{k}}$" + (f" {source}" if source else "")}]
    for k, c in enumerate(tf.denominator):
        rows.append(_display(f"{model.name}.transfer.denominator.d{k}", f"d_{{{k}}}", readable(model, c), names, COLUMN_WIDTH))
    for name, r in model.responses.items():
        if name in der.weighted:
            continue
        for road in tf.roads:
            if (name, road) not in tf.numerators:
                continue
            suffix = "" if len(tf.roads) == 1 else f"__{road}"
            rows.append({"heading": _heading(name, r) + ("" if len(tf.roads) == 1 else f", from {_tex(road)}")})
            for k, c in enumerate(tf.numerators[name, road]):
                rows.append(_display(f"{model.name}.transfer.{name}{suffix}.n{k}", f"n_{{{k}}}", readable(model, c), names, COLUMN_WIDTH))
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title=f"{_title(model)}: transfer functions H_y(s) = N_y(s) / {polynomial}(s), road velocity input.",
        preamble=(
            r"Transfer functions from the road velocity to each response, "
            rf"$H_{{y}}(s) = \sum_{{k}} n_{{k}} s^{{k}} / {polynomial}(s)$, derived from the model's elements "
            r"through its state space (" + _tex(model.references.get("state_space_source", "mass-matrix form")) + ")."
        ),
        caption=rf"Transfer-function coefficients: {_tex(model.name)}.",
        label=f"tab:{model.name.replace('_', '-')}-transfer",
        rows=rows,
    )
    return Artifact(f"latex/{model.name}_transfer.tex", text)


def mean_square_latex(der: Derivation) -> Artifact:
    """``latex/<model>_mean_square.tex``: how each mean square is formed from the
    coefficient table and the generic integral, and when it holds."""
    model, tf = der.model, der.transfer
    n = tf.degree
    polynomial = _polynomial(model)
    label = f"tab:{model.name.replace('_', '-')}-transfer"
    d = sp.symbols(denominator_names(n), positive=True)
    dnames = {x: f"d_{{{i}}}" for i, x in enumerate(d)}
    formulas = []
    if n <= CLOSED_FORM_DEGREE:
        formulas = [_display(f"{model.name}.hurwitz.{k}", rf"\Delta_{{{k}}}", c, dnames)
                    for k, c in enumerate(h2.hurwitz_conditions(list(d)))]
        how = (rf"For each response $y$, $E[y^{{2}}] = S_{{0}}\, I_{{{n}}}(a_{{k}} = n_{{k}}, b_{{k}} = d_{{k}})$ with the "
               rf"coefficients of Table~\ref{{{label}}} and the closed form $I_{{{n}}}$ of the H2 integrals section "
               rf"(thesis (3.11) for $n = 4$).  It holds when ${polynomial}$ is Hurwitz, that is when all of the "
               r"following are positive:")
    else:
        how = (rf"For each response $y$, $E[y^{{2}}] = S_{{0}}\, I_{{{n}}}(N_{{y}}, D)$ with the coefficients of "
               rf"Table~\ref{{{label}}}: an expanded closed form would not fit a page, so the evaluator applies the "
               r"Routh-array recursion to the coefficients, $I_{n} = \pi \sum_{k} (b^{k}_{0})^{2} / (a^{k}_{0} a^{k}_{1})$, "
               r"which holds when every first-column entry $a^{k}_{1}$ of the Routh array of the denominator is positive.")
    groups = []
    for name, w in der.weighted.items():
        r = model.responses[name]
        text = (rf"\texttt{{{_tex(name)}}} is {_tex(r.description or name)}: the weighting "
                rf"$W(s) = N_{{W}}(s)/D_{{W}}(s)$ of {_tex(w.source)} in series with the base response, so "
                rf"$E[y^{{2}}] = S_{{0}}\, I_{{{n + len(w.denominator) - 1}}}(N_{{W}} N_{{y}},\ D_{{W}} {polynomial})$ "
                r"by the Routh-array recursion, with")
        s_ = sp.Symbol("s")
        fs = [_display(f"{model.name}.weighting.{name}.numerator", "N_{W}(s)",
                       sum(_decimal(c) * s_**k for k, c in enumerate(w.numerator)), {s_: "s"}),
              _display(f"{model.name}.weighting.{name}.denominator", "D_{W}(s)",
                       sum(_decimal(c) * s_**k for k, c in enumerate(w.denominator)), {s_: "s"})]
        groups.append({"text": text, "formulas": fs})
    for name, info in der.infinite.items():
        groups.append({"text": rf"\texttt{{{_tex(name)}}}: infinite mean square ({_tex(info.reason)}).", "formulas": []})
    text = codegen.render(
        "latex/formula_list.tex.j2",
        title=f"{_title(model)}: mean squares from the coefficient table and I_{n}.",
        preamble=how, formulas=formulas, groups=groups,
    )
    return Artifact(f"latex/{model.name}_mean_square.tex", text)


def passive_latex(der: Derivation) -> Artifact | None:
    """``latex/<model>_passive.tex``: the passive mean squares in closed form, where the
    model declares passive damping and the closed forms exist."""
    model = der.model
    passive = [d for d in optimize.designs(der).values() if d.kind == "passive"]
    if not passive or all(v is None for v in der.mean_squares.values()):
        return None
    design = passive[0]
    names = latex_names(model)
    names[design.variable] = design.latex
    shares = tuple(p.symbol for p in model.parameters if p.domain == "unit")
    stiff = [p.symbol for p in model.parameters if p.kind == "stiffness"]
    formulas, omitted = [], []
    for name, expr in der.mean_squares.items():
        if expr is None:
            continue
        shown = ratio_display(positive_differences(expr.xreplace(design.substitution), shares), design.variable,
                              front=sp.pi * S0, collect_in=stiff)
        f = _display(f"{model.name}.passive.{name}", rf"E[({_label(model.responses[name])})^{{2}}]", shown, names)
        (formulas if fits(f) else omitted).append(f if fits(f) else name)
    if not formulas:
        return None
    pairs = ", ".join(f"${names[k]}$" for k in design.substitution)
    text = codegen.render(
        "latex/formula_list.tex.j2",
        title=f"{_title(model)}: passive mean-square responses in closed form.",
        preamble=(rf"Passive suspension ({pairs} $= {design.latex}$), white-noise road velocity of spectral density "
                  r"$S_{0}$" + (f"; {_tex(model.references['passive_note'])}" if "passive_note" in model.references else "") + "."
                  + (" The expanded forms of " + ", ".join(rf"\texttt{{{_tex(n)}}}" for n in omitted)
                     + " would not fit a page: they are the coefficient table and the integral of the mean-square section"
                     r" with the substitution." if omitted else "")),
        formulas=formulas,
    )
    return Artifact(f"latex/{model.name}_passive.tex", text)


def _squared(opt, shares, collect_in) -> sp.Expr:
    """The square of a closed-form optimum, numerator collected in ``collect_in`` (the
    stiffnesses), as Table 5.2 prints it under the root."""
    value = sp.factor(opt.closed**2)
    num, den = sp.fraction(sp.factor(positive_differences(value, shares)))
    den = positive_differences(den, shares)
    if den.could_extract_minus_sign():
        num, den = -num, -den
    num = sp.collect(sp.expand(num), list(collect_in), lambda c: positive_differences(sp.factor(c), shares))
    return sp.Mul(1 / den, num, evaluate=False)


def optima_latex(der: Derivation, module) -> Artifact | None:
    """``latex/<model>_optima.tex``: closed-form optima, the optima at the model's
    reference point (evaluated by the emitted code) beside the printed values."""
    model = der.model
    designs = optimize.designs(der)
    if not designs:
        return None
    names = latex_names(model)
    shares = tuple(p.symbol for p in model.parameters if p.domain == "unit") + (optimize.beta,)
    names[optimize.beta] = r"\beta"
    sections = []
    for key, design in designs.items():
        names[design.variable] = design.latex
        formulas = []
        for index, opt in list(design.optima.items()) + list(design.combined.items()):
            combined = index in design.combined
            fid = f"{model.name}.optimal_{key}{'_weighted' if combined else ''}.{index}"
            if opt.method == "closed":
                if combined:
                    (_, first), (_, second) = opt.members
                    lhs = (rf"({design.latex}^{{*}})^{{2}}\ [(1-\beta)\,({_label(model.responses[first])})"
                           rf" + \beta\,({_label(model.responses[second])})]")
                else:
                    lhs = rf"({design.latex}^{{*}})^{{2}}\ ({_label(model.responses[index])})"
                stiff = [p.symbol for p in model.parameters if p.kind == "stiffness"]
                formulas.append(_display(fid, lhs, _squared(opt, shares, stiff), names))
        reference = model.references.get(key, {})
        at = dict(reference.get("at", {}))
        point = {p.name: at.get(p.name, p.nominal) for p in design.arguments}
        values = getattr(module, f"optimal_{key}")(*[point[p.name] for p in design.arguments])
        printed = reference.get("values", {})
        rows = []
        for index in design.optima:
            value = float(values[index])
            opt = design.optima[index]
            rows.append({
                "label": _label(model.responses[index]), "name": _tex(index), "method": opt.method,
                "value": r"$\infty$" if value == float("inf") else f"{value:.6g}",
                "printed": (r"$\infty$" if printed.get(index) == float("inf") else f"{printed[index]:g}") if index in printed else "",
            })
        for index, why in design.excluded.items():
            label = _label(model.responses[index]) if index in model.responses else r"\text{combined}"
            rows.append({"label": label, "name": _tex(index), "method": "not optimised", "value": "--", "printed": ""})
        at_words = ", ".join(rf"${names[p.symbol]} = {point[p.name]:g}$" for p in design.arguments)
        sections.append({
            "title": f"optimal\\_{_tex(key)}", "variable": design.latex, "formulas": formulas, "rows": rows,
            "at": at_words, "source": _tex(reference.get("source", "")), "has_printed": bool(printed),
            "label": f"tab:{model.name.replace('_', '-')}-optimal-{key.replace('_', '-')}",
            "unit": "N\\,s/m" if design.kind == "passive" else "",
        })
    text = codegen.render("latex/optima.tex.j2", title=_title(model), sections=sections)
    return Artifact(f"latex/{model.name}_optima.tex", text)


def reparametrisation_latex(der: Derivation, r: V.Reparametrised) -> Artifact:
    """``latex/<model>_<name>.tex``: the transfer coefficients of the substituted
    parameters, which the reparametrised evaluator integrates."""
    model, tf = der.model, der.transfer
    sub = {sp.sympify(k): sp.sympify(v) for k, v in r.substitution.items()}
    names = latex_names(model, r.arguments)
    pairs = []
    for on, off in [(sp.sympify(e.con), sp.sympify(e.coff)) for e in model.elements if isinstance(e, V.Semiactive)]:
        a, b = sub.get(on, on), sub.get(off, off)
        ra, rb = [x for x in a.free_symbols if x in {p.symbol for p in r.arguments}], [x for x in b.free_symbols if x in {p.symbol for p in r.arguments}]
        pa = [x for x in ra if x not in b.free_symbols]
        pb = [x for x in rb if x not in a.free_symbols]
        if len(pa) == 1 and len(pb) == 1:
            pairs.append((pa[0], pb[0]))
    shares = tuple(p.symbol for p in r.arguments if p.domain == "unit")

    def form(c):
        return grouped_differences(sp.factor(sp.sympify(c).xreplace(sub)), pairs, shares)

    signs = evaluation.numerator_signs(tf, der.element_values)
    rows = [{"heading": r"denominator $\sum_{k} d_{k} s^{k}$"}]
    for k, c in enumerate(tf.denominator):
        rows.append(_display(f"{model.name}.{r.name}.denominator.d{k}", f"d_{{{k}}}", form(c), names, COLUMN_WIDTH))
    for name in r.outputs:
        key = (name, tf.roads[0])
        rows.append({"heading": _heading(name, model.responses[name]).split(",")[0] + f", {r.outputs[name]}"})
        for k, c in enumerate(tf.numerators[key]):
            rows.append(_display(f"{model.name}.{r.name}.{name}.n{k}", f"n_{{{k}}}", form(signs[key] * c), names, COLUMN_WIDTH))
    args = ", ".join(f"${names[p.symbol]}$" for p in r.arguments)
    text = codegen.render(
        "latex/coefficient_table.tex.j2",
        title=f"{_title(model)}: {r.name} ({r.source}), transfer coefficients in {', '.join(p.name for p in r.arguments)}.",
        preamble=(rf"\texttt{{{_tex(r.name)}}} ({_tex(r.source)}) evaluates the model at parameters given in {args}; "
                  rf"each of its outputs is $\sqrt{{E[y^{{2}}]/\pi}}$ at $S_{{0}} = 1$, that is "
                  rf"$\sqrt{{I_{{{tf.degree}}}(N_{{y}}, D)/\pi}}$ with the coefficients below."),
        caption=rf"Transfer-function coefficients of \texttt{{{_tex(r.name)}}} in {args}.",
        label=f"tab:{model.name.replace('_', '-')}-{r.name.replace('_', '-')}",
        rows=rows,
    )
    return Artifact(f"latex/{model.name}_{r.name}.tex", text)


def h2_latex() -> Artifact:
    """``latex/h2_integrals.tex``: I_1 .. I_4 in the generic coefficients."""
    formulas = []
    a4, b4 = h2.coefficient_symbols(4)
    names = {x: f"a_{{{k}}}" for k, x in enumerate(a4)} | {x: f"b_{{{k}}}" for k, x in enumerate(b4)}
    for n in range(1, 5):
        expr = h2.residue_integral(n)
        num, den = sp.fraction(expr)
        shown = sp.Mul(sp.pi / den, sp.expand(num / sp.pi), evaluate=False)
        formulas.append(_display(f"h2.I{n}", f"I_{{{n}}}", shown, names))
    text = codegen.render("latex/h2_integrals.tex.j2", formulas=formulas)
    return Artifact("latex/h2_integrals.tex", text)


def document_latex(sections: list[tuple[str, str]]) -> Artifact:
    """``latex/document.tex``: the standalone document that inputs every fragment."""
    text = codegen.render(
        "latex/document.tex.j2",
        sections=[{"title": t, "file": f} for t, f in sections],
        sympy_version=sp.__version__,
    )
    return Artifact("latex/document.tex", text)


def model_latex(der: Derivation, module) -> list[tuple[str, Artifact]]:
    """Every LaTeX fragment of one model, with its section title."""
    out = [("transfer functions", transfer_latex(der)), ("mean squares", mean_square_latex(der))]
    passive = passive_latex(der)
    if passive is not None:
        out.append(("passive closed forms", passive))
    optima = optima_latex(der, module)
    if optima is not None:
        out.append(("optimal design variables", optima))
    for r in der.model.reparametrisations:
        out.append((r.name.replace("_", " "), reparametrisation_latex(der, r)))
    return [(f"{der.model.name.replace('_', ' ')}: {title}", art) for title, art in out]
