"""What people paste is what was verified: every emitted LaTeX formula parses back
(SymPy's LaTeX parser, lark backend) to the value of the generated evaluator, and the
standalone document compiles with a real TeX engine."""
import functools
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.parsing.latex import parse_latex

import reference
from latex_reading import explicit_products, formula_lines
from generated import h2 as generated_h2
from generated import full_car as fc
from generated import quarter_car as qc

ROOT = Path(__file__).resolve().parent.parent
LATEX = ROOT / "generated" / "latex"
MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text())
FORMULA = re.compile(r"^% formula: (\S+)\n(.*?)^% end formula$", re.S | re.M)


def formulas() -> dict[str, str]:
    found = {}
    for path in sorted(LATEX.glob("*.tex")):
        for fid, body in FORMULA.findall(path.read_text()):
            found[fid] = body
    return found


def right_hand_side(body: str) -> str:
    """The pasted math of one formula, layout removed (line breaks, alignment)."""
    return explicit_products(" ".join(formula_lines(body)))


CORNER_SUBSCRIPT = re.compile(r"_\{([A-Za-z]+)([1-4])\}")


def alias(tex: str) -> str:
    r"""Rename identifiers the lark grammar cannot read, reversibly: SymPy 1.14 has no
    \pi token (read as the symbol "pi"), no upright subscripts (C_{\mathrm{off}} -> C_{off})
    and no subscripts mixing letters and digits (the full car's corner symbols,
    M_{u1} -> M_{ua})."""
    tex = re.sub(r"\\mathrm\{(\w+)\}", r"\1", tex)
    tex = tex.replace(r"\pi", r"\mathit{pi}")
    return CORNER_SUBSCRIPT.sub(lambda m: "_{" + m.group(1) + "abcd"[int(m.group(2)) - 1] + "}", tex)


@functools.lru_cache(maxsize=None)
def parse(body: str) -> sp.Expr:
    expr = parse_latex(alias(right_hand_side(body)), backend="lark")
    mapping = {sp.Symbol("pi"): sp.pi}
    for sym in expr.free_symbols - set(mapping):
        # project symbols by the manifest's table; generic ones (a_{k}, b_{k}, d_{k}) as a_k
        mapping[sym] = symbols().get(sym, sp.Symbol(str(sym).replace("{", "").replace("}", "")))
    return expr.xreplace(mapping)


@functools.cache
def symbols() -> dict:
    """Parsed symbol -> project symbol, read from the manifest's LaTeX table (on first
    use: parsing it takes 8 s, which collection would cost every xdist worker)."""
    return {parse_latex(alias(tex), backend="lark"): sp.Symbol(name) for tex, name in MANIFEST["latex_symbols"].items()}
import importlib  # noqa: E402

MODELS = {name: importlib.import_module(f"generated.{name}") for name in MANIFEST["models"]}


FORMULAS = formulas()


def test_every_formula_in_the_manifest_has_latex_and_back():
    assert len(FORMULAS) >= 40
    assert {f"h2.I{n}" for n in range(1, 5)} <= set(FORMULAS)
    for model in MANIFEST["models"]:
        assert any(f.startswith(f"{model}.") for f in FORMULAS), model


@pytest.mark.parametrize("fid", sorted(f for f in FORMULAS if ".weighting." in f))
def test_pasted_weighting_polynomials_reproduce_the_evaluators_filter(fid):
    model, _, response, part = fid.split(".")
    num, den = MODELS[model].WEIGHTINGS["ISO_2631_WK"]
    coefficients = num if part == "numerator" else den
    expr = parse(FORMULAS[fid])
    for s_value in (0.3, 2.0, 70.0):
        expected = sum(c * s_value**k for k, c in enumerate(coefficients))
        assert evaluate(expr, {"s": s_value}) == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("fid", sorted(FORMULAS))
def test_formula_parses_back(fid):
    expr = parse(FORMULAS[fid])
    assert isinstance(expr, sp.Expr), f"{fid}: parser returned {type(expr)}"


def evaluate(expr: sp.Expr, values: dict) -> float:
    return float(expr.xreplace({sp.Symbol(k): sp.Float(v, 30) for k, v in values.items()}).evalf(30))


def random_cars(n=6, seed=1):
    rng = np.random.default_rng(seed)
    return [reference.random_car(rng) for _ in range(n)]


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_pasted_h2_integral_reproduces_the_evaluator(n):
    expr = parse(FORMULAS[f"h2.I{n}"])
    rng = np.random.default_rng(n)
    for _ in range(5):
        den = list(np.real(np.poly(-rng.uniform(0.2, 5, n))[::-1]))
        num = list(rng.uniform(-2, 2, n))
        values = {f"a_{k}": v for k, v in enumerate(num)} | {f"b_{k}": v for k, v in enumerate(den)}
        assert evaluate(expr, values) == pytest.approx(float(generated_h2.integral(num, den)), rel=1e-12)


def model_point(module, rng):
    """A point of a generated model's realistic box, semiactive pairs ordered."""
    point = {}
    for name, (low, high) in module.RANGES.items():
        low = low if low > 0 else high * 1e-3
        point[name] = float(np.exp(rng.uniform(np.log(low), np.log(high)))) if name != "alpha" else float(rng.uniform())
    for larger, smaller in (("con", "coff"),):
        if larger in point:
            point[larger], point[smaller] = max(point[larger], point[smaller]), min(point[larger], point[smaller])
    return point


@pytest.mark.parametrize("fid", sorted(f for f in FORMULAS if ".transfer." in f))
def test_pasted_transfer_coefficient_reproduces_the_evaluator(fid):
    model, _, owner, k = fid.split(".")
    module = MODELS[model]
    expr = parse(FORMULAS[fid])
    rng = np.random.default_rng(sum(map(ord, fid)))
    for _ in range(2):
        point = model_point(module, rng)
        coefficients = module.transfer_coefficients(**point)
        got = float(coefficients[owner][int(k[1:])])
        assert evaluate(expr, point) == pytest.approx(got, rel=1e-12, abs=1e-300)


@pytest.mark.parametrize("fid", sorted(f for f in FORMULAS if ".passive." in f))
def test_pasted_passive_mean_square_reproduces_the_evaluator(fid):
    model, _, name = fid.split(".")
    module = MODELS[model]
    expr = parse(FORMULAS[fid])
    rng = np.random.default_rng(7)
    for _ in range(4):
        point = model_point(module, rng)
        point["con"] = point["coff"]
        values = {k: v for k, v in point.items() if k not in ("coff", "con", "alpha")} | {"cs": point["coff"], "S0": 0.37}
        got = float(module.mean_square(**point, S0=0.37)[name])
        assert evaluate(expr, values) == pytest.approx(got, rel=1e-12)


@pytest.mark.parametrize("name", ["acceleration", "suspension", "tire"])
def test_pasted_unit_car_coefficients_reproduce_dimensionless_rms(name):
    den = [parse(FORMULAS[f"quarter_car.dimensionless_rms.denominator.d{k}"]) for k in range(5)]
    num = [parse(FORMULAS[f]) for f in sorted(f for f in FORMULAS if f.startswith(f"quarter_car.dimensionless_rms.{name}.n"))]
    rng = np.random.default_rng(5)
    for _ in range(5):
        z = np.sort(rng.uniform(0.01, 2.2, 2))
        p = {"rm": rng.uniform(0.1, 0.25), "rk": rng.uniform(5, 20), "zeta_off": z[0], "zeta_on": z[1], "alpha": rng.uniform(0, 1)}
        integral = generated_h2.integral([evaluate(e, p) for e in num], [evaluate(e, p) for e in den])
        expected = float(qc.dimensionless_rms(**p)[name])
        assert float(np.sqrt(integral / np.pi)) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("fid", sorted(f for f in FORMULAS if f.startswith("full_car.")))
def test_pasted_full_car_entry_reproduces_state_matrices(fid):
    _, matrix, i, j = fid.split(".")
    expr = parse(FORMULAS[fid])
    rng = np.random.default_rng(int(i) * 100 + int(j))
    for config in ("hybrid", "passive"):
        overrides = {"alpha": rng.uniform(0, 1)} if config == "hybrid" else {}
        overrides.update({f"cu{k}": rng.uniform(0, 200) for k in range(1, 5)}, kr=rng.uniform(0, 1e4))
        values = fc.parameters(config, **overrides)
        A, L = fc.state_matrices(config, **overrides)
        got = (A if matrix == "A" else L)[int(i) - 1, int(j) - 1]
        assert evaluate(expr, values) == pytest.approx(got, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("fid", sorted(f for f in FORMULAS if ".optimal_" in f))
def test_pasted_optimal_damping_reproduces_the_evaluator(fid):
    """The pasted formulas give the optimum squared, as Table 5.2 prints it under the root."""
    model, kind, name = fid.split(".")
    module = MODELS[model]
    expr = parse(FORMULAS[fid])
    rng = np.random.default_rng(3)
    for _ in range(4):
        point = model_point(module, rng)
        values = {k: v for k, v in point.items() if k not in ("coff", "con", "alpha")}
        if kind.endswith("_weighted"):
            values["beta"] = 0.37
        got = float(getattr(module, kind)(**values)[name])
        assert evaluate(expr, values) == pytest.approx(got**2, rel=1e-12)


def hurwitz_minors(d):
    """Leading principal minors of the Hurwitz matrix (plus the leading coefficient)."""
    a = list(reversed(d))
    n = len(a) - 1
    H = np.array([[a[2 * j - i + 1] if 0 <= 2 * j - i + 1 <= n else 0.0 for j in range(n)] for i in range(n)])
    return [a[0]] + [np.linalg.det(H[:k, :k]) for k in range(1, n + 1)]


def test_pasted_hurwitz_conditions_are_the_hurwitz_minors():
    rng = np.random.default_rng(9)
    d = list(rng.uniform(0.5, 2.0, 5))
    for k, minor in enumerate(hurwitz_minors(d)):
        expr = parse(FORMULAS[f"quarter_car.hurwitz.{k}"])
        assert evaluate(expr, {f"d_{i}": v for i, v in enumerate(d)}) == pytest.approx(minor, rel=1e-12)


# --- reading like a paper -------------------------------------------------------

def test_products_are_juxtaposed_with_cdot_only_before_a_power_of_ten():
    for fid, body in FORMULAS.items():
        for line in formula_lines(body):
            assert not re.search(r"\\cdot(?! 10\^)", line), f"{fid}: {line}"


def test_no_line_ends_in_an_open_bracket_and_brackets_balance():
    for fid, body in FORMULAS.items():
        lines = formula_lines(body)
        for line in lines:
            assert not re.search(r"(\(|\\left\(|\\bigl\()$", line), f"{fid}: a line ends in '(': {line}"
        joined = " ".join(lines)
        assert joined.count("(") == joined.count(")"), fid


def test_word_subscripts_are_upright():
    """``C_{off}`` would read as C times o f f; index pairs such as ``I_{xx}`` stay italic."""
    for path in LATEX.glob("*.tex"):
        words = set(re.findall(r"_\{([A-Za-z]{2,})\}", path.read_text())) - {"xx", "yy", "zz", "xy"}
        assert not words, f"{path.name}: italic word subscripts {sorted(words)}"


def test_sums_are_in_the_declared_order_as_the_thesis_writes_them():
    """(2.16) writes ``M_s + M_U``; (3.9) ``\alpha (C_on - C_off)``: positive terms first."""
    text = "\n".join(FORMULAS.values())
    assert r"M_{s} + M_{u}" in text and r"M_{u} + M_{s}" not in text
    assert r"C_{\mathrm{on}} - C_{\mathrm{off}}" in text
    assert not re.search(r"- C_\{\\mathrm\{off\}\} \+ C_\{\\mathrm\{on\}\}", text)
    passive = FORMULAS["quarter_car.passive.acceleration"]
    assert r"C_{s}^{2} K_{u} + K_{s}^{2} \left(M_{s} + M_{u}\right)" in passive


# --- compiling ---------------------------------------------------------------

def tex_engine():
    engine = shutil.which("pdflatex")
    if engine is None and os.environ.get("REQUIRE_TEX"):
        pytest.fail("REQUIRE_TEX is set (CI) but pdflatex is not installed")
    if engine is None:
        pytest.skip("no TeX engine on this machine (CI installs one and sets REQUIRE_TEX)")
    return engine


@pytest.mark.slow
def test_standalone_document_compiles_without_errors_or_overfull_boxes(tmp_path):
    engine = tex_engine()
    for _ in range(2):  # second pass resolves references
        result = subprocess.run(
            [engine, "-interaction=nonstopmode", "-halt-on-error", f"-output-directory={tmp_path}", "document.tex"],
            cwd=LATEX, capture_output=True, text=True,
        )
        assert result.returncode == 0, result.stdout[-3000:]
    log = (tmp_path / "document.log").read_text(errors="replace")
    overfull = re.findall(r"Overfull \\hbox \(([\d.]+)pt too wide\)[^\n]*", log)
    assert not overfull, f"formulas run into the margin: {overfull}"
    assert (tmp_path / "document.pdf").stat().st_size > 10000
    inputs = set(re.findall(r"\\input\{(\w+)\}", (LATEX / "document.tex").read_text()))
    assert inputs == {p.stem for p in LATEX.glob("*.tex")} - {"document"}


@pytest.mark.slow
def test_a_formula_is_broken_only_where_one_line_would_overflow(tmp_path):
    """Typeset every broken formula on one line (pdflatex measures it): each would be
    wider than the room it has, the text width for a display, the expression column
    for a table row."""
    engine = tex_engine()
    preamble = (LATEX / "document.tex").read_text().split(r"\begin{document}")[0]
    broken = {fid: body for fid, body in FORMULAS.items() if len(formula_lines(body)) > 1}
    assert broken
    boxes = []
    for i, (fid, body) in enumerate(sorted(broken.items())):
        rhs = " ".join(formula_lines(body))
        if r"\begin{aligned}[t]" in body:  # a table row: its column alone
            boxes.append(rf"\setbox0\hbox{{$\displaystyle {rhs}$}}\typeout{{ROW {i} \the\wd0}}")
        else:
            lhs = body.split(r"\begin{align*}", 1)[1].split("&=", 1)[0]
            boxes.append(rf"\setbox0\hbox{{$\displaystyle {lhs} = {rhs}$}}\typeout{{DISPLAY {i} \the\wd0}}")
    boxes.append(r"\typeout{TEXTWIDTH \the\textwidth}")
    (tmp_path / "widths.tex").write_text(preamble + "\\begin{document}\n" + "\n".join(boxes) + "\n\\end{document}\n")
    result = subprocess.run([engine, "-interaction=nonstopmode", "widths.tex"], cwd=tmp_path, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[-3000:]
    text_width = float(re.search(r"TEXTWIDTH ([\d.]+)pt", result.stdout).group(1))
    widths = {(kind, int(i)): float(w) for kind, i, w in re.findall(r"(ROW|DISPLAY) (\d+) ([\d.]+)pt", result.stdout)}
    assert len(widths) == len(broken)
    names = sorted(broken)
    # a display shares the line with its left-hand side; a table row has the text
    # width less its coefficient's column (at most ~0.15 of it)
    narrow = {names[i]: round(w / text_width, 2) for (kind, i), w in widths.items()
              if w < (0.85 if kind == "DISPLAY" else 0.7) * text_width}
    assert not narrow, f"broken although one line would fit (width / text width): {narrow}"
