"""The thesis full car's printed matrices and equations, for comparison only:
Appendix 3 (A and L) and Appendix 2 (the 14 state equations), parsed from verbatim
copies of the thesis text, and the discrepancies between them and the engine's
derivation of ``models/full_car.py``.

Nothing here feeds the derivation.  Each OCR reading of the stored text is commented
where it is undone.
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

from derive import loader, network

PRINTED = Path(__file__).resolve().parent

#: The thesis full car as the engine reads it.
MODEL = loader.load(PRINTED.parent / "full_car.py")
CORNERS = (1, 2, 3, 4)
_P = {p.name: p.symbol for p in MODEL.parameters}
ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr, alpha = (_P[n] for n in ("ms", "Ixx", "Iyy", "kf", "kr", "tf", "tr", "lf", "lr", "alpha"))
mu, ks, ku, cu, coff, con = ({i: _P[f"{g}{i}"] for i in CORNERS} for g in ("mu", "ks", "ku", "cu", "coff", "con"))

#: Table 4.2 states x1..x14 and their rates, and the inputs of (4.5): road
#: displacements x_xi1..x_xi4 (m), then road velocities v_xi1..v_xi4 (m/s).
STATES = sp.symbols("x1:15", real=True)
XDOT = sp.symbols("xdot1:15", real=True)
ROAD_DISPLACEMENT = {i: sp.Symbol(f"x_xi{i}", real=True) for i in CORNERS}
ROAD_VELOCITY = {i: sp.Symbol(f"v_xi{i}", real=True) for i in CORNERS}
INPUTS = tuple(ROAD_DISPLACEMENT.values()) + tuple(ROAD_VELOCITY.values())


@functools.lru_cache(maxsize=None)
def state_matrices() -> tuple[sp.Matrix, sp.Matrix]:
    """The engine's A (14x14) and L (14x8, road heights then velocities) of the model."""
    ss = network.state_space(network.build(MODEL))
    return ss.A, sp.ImmutableMatrix(ss.L.row_join(ss.B))


def state_equations() -> dict[str, sp.Eq]:
    """The 14 derived state equations, labelled like their Appendix 2 counterparts:
    ``"A2.k"`` is ``Eq(xdot_k, (A x + L xi)_k)``."""
    A, L = state_matrices()
    rhs = A * sp.Matrix(STATES) + L * sp.Matrix(INPUTS)
    return {f"A2.{k + 1}": sp.Eq(XDOT[k], sp.expand(rhs[k])) for k in range(14)}


def state_matrices_from_equations(equations) -> tuple[sp.Matrix, sp.Matrix]:
    """A and L implied by 14 equations linear in the rates ``xdot1..xdot14``, the
    states and the inputs (for instance the Appendix 2 equations as printed)."""
    residuals = [e.lhs - e.rhs if isinstance(e, sp.Eq) else e for e in equations]
    M, b = sp.linear_eq_to_matrix([sp.expand(r) for r in residuals], list(XDOT))
    rates = M.LUsolve(b)
    A = rates.jacobian(list(STATES)).applyfunc(sp.cancel)
    L = rates.jacobian(list(INPUTS)).applyfunc(sp.cancel)
    return A, L


# --------------------------------------------------------------------------------------
# What the thesis printed: Appendix 3 (A, L) and Appendix 2 (the 14 equations)
# --------------------------------------------------------------------------------------

_APPENDIX3_NAMES = {
    **{s.name: s for s in (ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr)},
    **{g[i].name: g[i] for g in (mu, ks, ku, cu, coff) for i in CORNERS},
    # "conoff1..4 represent (Con1 - Coff1) .. (Con4 - Coff4)" (Appendix 3 preamble)
    **{f"conoff{i}": con[i] - coff[i] for i in CORNERS},
    "Alpha": alpha,  # the MATLAB variable name of alpha
}


def _appendix3_expression(text: str) -> sp.Expr:
    """One right-hand side of Appendix 3 as SymPy, after undoing the OCR/markdown noise
    of the stored text (each reading is commented)."""
    t = text.replace("$", "")  # math-mode delimiters around the later pages' entries
    t = re.sub(r"\\text\{([^{}]*)\}", r"\1", t)  # \text{coff1} -> coff1
    t = t.replace(r"\*", "*")  # markdown-escaped multiplication signs (a0201-a0314)
    t = re.sub(r"\\mu_(\d)", r"mu\1", t)  # the page typesets mu2 as Greek \mu_2
    # L1108 reads "cu^4/mu^4": OCR lifted the corner index 4 into a superscript.  Every
    # sibling entry is cu_i/mu_i (L0805 = cu1/mu1, L0906, L1007), so this is cu4/mu4.
    t = re.sub(r"cu\s*\^\s*4\s*/\s*mu\s*\^\s*4", "cu4/mu4", t)
    t = t.replace("^", "**")  # MATLAB power
    t = " ".join(t.split())
    unknown = set(re.findall(r"[A-Za-z_]\w*", t)) - set(_APPENDIX3_NAMES)
    if unknown:
        raise ValueError(f"unparsed names {sorted(unknown)} in Appendix 3 entry {text!r}")
    return sp.parse_expr(t, local_dict=dict(_APPENDIX3_NAMES))


@functools.lru_cache(maxsize=None)
def printed_appendix3() -> tuple[sp.Matrix, sp.Matrix]:
    """A (14x14) and L (14x8) as printed in Appendix 3, parsed from the verbatim copy
    ``derive/printed/appendix3.txt``.

    The layouts ``A = [a0101 a0102 ...; ...]`` and ``L = [...]`` are parsed too and
    must place entry ``aRRCC`` at row RR, column CC; every entry must be defined once.
    """
    text = (PRINTED / "appendix3.txt").read_text()
    shapes = {"A": (14, 14), "L": (14, 8)}
    placed = {}
    for match in re.finditer(r"\b([AL]) = \[(.*?)\];", text, re.S):
        rows = [r.replace("...", "").split() for r in match.group(2).split(";")]
        if (len(rows), len(rows[0])) != shapes[match.group(1)]:
            raise ValueError(f"layout of {match.group(1)} is not {shapes[match.group(1)]}")
        for r, row in enumerate(rows):
            for c, name in enumerate(row):
                if name.lower() != f"{match.group(1).lower()}{r + 1:02d}{c + 1:02d}":
                    raise ValueError(f"layout puts {name} at ({r + 1}, {c + 1})")
                placed[name.lower()] = (match.group(1), r, c)
    body = re.sub(r"\b([AL]) = \[(.*?)\];", "", text, flags=re.S).replace("```", "")
    matrices = {"A": sp.zeros(14, 14), "L": sp.zeros(14, 8)}
    seen = set()
    for statement in body.split(";"):
        # entry names are "a0101", "L0801" or, on the OCR'd pages, "a_{0902}"
        m = re.search(r"\b([aL])(?:_\{)?(\d{4})\}?\s*=(.*)$", statement, re.S)
        if not m:
            continue
        name = f"{m.group(1).lower()}{m.group(2)}"
        if name in seen:
            raise ValueError(f"Appendix 3 defines {name} twice")
        seen.add(name)
        which, r, c = placed[name]
        matrices[which][r, c] = _appendix3_expression(m.group(3))
    if seen != set(placed):
        raise ValueError(f"Appendix 3 leaves {sorted(set(placed) - seen)} undefined")
    return sp.ImmutableMatrix(matrices["A"]), sp.ImmutableMatrix(matrices["L"])


def _latex_name(base: str, sub: str) -> str:
    """Symbol name of the Appendix 2 notation ``base_{sub}``: M_S -> ms,
    K_{U1} -> ku1, c_{on1} -> con1, I_{YY} -> Iyy, x_{\\xi 1} -> x_xi1, x_{12} -> x12."""
    sub = sub.replace("\\xi", "xi").replace(" ", "")
    if base in "xv" and sub.startswith("xi"):
        return f"{base}_{sub}"
    if base == "I":
        return "I" + sub.lower()
    return base.lower() + sub.lower()


def _appendix2_expression(latex: str) -> sp.Expr:
    """An Appendix 2 expression (LaTeX, as OCR'd) as SymPy."""
    t = latex
    for token in (r"\begin{aligned}", r"\end{aligned}", "&", r"\\", r"\dots",
                  r"\left.", r"\right.", r"\left", r"\right"):
        t = t.replace(token, " ")  # layout only; A2.11 wraps over lines with "+ \dots"
    while r"\mathbf{" in t:  # bold face carries no meaning (A2.8-A2.14)
        t = re.sub(r"\\mathbf\{([^{}]*)\}", r"\1", t)
    t = re.sub(r"\\text\{([^{}]*)\}", r"\1", t)  # c_{\text{on}1} -> c_{on1}
    t = re.sub(r"\\dot\{x\}_\{?(\d+)\}?", r"xdot\1", t)
    t = t.replace(r"\alpha", "alpha")
    t = re.sub(r"([A-Za-z])_\{([^{}]*)\}", lambda m: _latex_name(m.group(1), m.group(2)), t)
    # one-character subscripts (x_4, l_r); the lookahead leaves x_xi1 from above alone
    t = re.sub(r"([A-Za-z])_([A-Za-z0-9])(?!\w)",
               lambda m: _latex_name(m.group(1), m.group(2)), t)
    while r"\frac{" in t:
        t = re.sub(r"\\frac\{([^{}]*)\}\{([^{}]*)\}", r"((\1)/(\2))", t)
    t = re.sub(r"\^\{?(\d+)\}?", r"**\1", t)  # t_f^2 in (A2.8)-(A2.11)
    t = t.replace("[", "(").replace("]", ")")
    tokens = re.findall(r"[A-Za-z_]\w*|\d+|[-+*/()]|\S", t)
    unknown = {tok for tok in tokens if not re.fullmatch(r"[A-Za-z_]\w*|\d+|[-+*/()]", tok)}
    if unknown:
        raise ValueError(f"unparsed LaTeX {sorted(unknown)} in {latex!r}")
    # juxtaposition is multiplication: insert "*" between operands
    out = []
    for tok in tokens:
        if out and re.fullmatch(r"\w+|\)", out[-1]) and re.fullmatch(r"\w+|\(", tok):
            out.append("*")
        out.append(tok)
    names = _appendix2_names()
    unknown = {tok for tok in tokens if re.fullmatch(r"[A-Za-z_]\w*", tok)} - set(names)
    if unknown:
        raise ValueError(f"unknown names {sorted(unknown)} in {latex!r}")
    return sp.parse_expr("".join(out), local_dict=dict(names))


def _appendix2_names() -> dict[str, sp.Expr]:
    names = {s.name: s for s in (ms, Ixx, Iyy, kf, kr, tf, tr, lf, lr, alpha)}
    names.update({g[i].name: g[i] for g in (mu, ks, ku, cu, coff, con) for i in CORNERS})
    names.update({s.name: s for s in STATES + INPUTS + XDOT})
    return names


def printed_appendix2() -> dict[str, sp.Eq]:
    """The 14 equations (A2.1)-(A2.14) as printed, parsed from the verbatim copy
    ``derive/printed/appendix2.txt``; rates appear as ``xdot1..xdot14``.

    Returns
    -------
    dict
        ``"A2.k"`` -> ``sympy.Eq``.
    """
    return dict(_printed_appendix2())


@functools.lru_cache(maxsize=None)
def _printed_appendix2() -> dict[str, sp.Eq]:
    text = (PRINTED / "appendix2.txt").read_text()
    out = {}
    for block in re.findall(r"\$\$(.*?)\$\$", text, re.S):
        label = re.search(r"A2\.(\d+)", block)
        latex = re.sub(r"\\tag\{A2\.\d+\}|\\quad\s*\(\\text\{A2\.\d+\}\)", " ", block)
        lhs, rhs = latex.split("=")
        out[f"A2.{label.group(1)}"] = sp.Eq(_appendix2_expression(lhs),
                                           _appendix2_expression(rhs))
    if sorted(out, key=lambda k: int(k[3:])) != [f"A2.{k}" for k in range(1, 15)]:
        raise ValueError(f"Appendix 2 parsed as {sorted(out)}")
    return dict(sorted(out.items(), key=lambda kv: int(kv[0][3:])))


# --------------------------------------------------------------------------------------
# Printed versus derived
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Discrepancy:
    """One printed entry or equation that the derivation does not reproduce."""

    item: str  # "Appendix 3 a0204" or "(A2.2)"
    printed: str  # as printed (SymPy form, after the documented OCR readings)
    derived: str  # what the derivation gives
    explanation: str  # which side is right and why, and printed - derived


#: Why each known erratum is an erratum (checked independently in the tests).
ERRATA = {
    "A2.2": "The front suspension springs act at the front axle: their pitch moment arm "
            "is lf, printed lr.  Appendix 3 a0204 = ks1*lf/Iyy and a0207 = ks4*lf/Iyy "
            "agree with the derivation.",
    "A2.4": "Front-left corner kinematics: the pitch arm of a front corner is lf and its "
            "half-track tf/2 (printed lr and tr/2, the rear values); Appendix 3 "
            "a0402 = -lf, a0403 = -tf/2 agree with the derivation.",
    "A2.7": "Front-right corner kinematics: pitch arm lf and half-track tf/2 (printed "
            "lr and tr/2); Appendix 3 a0702 = -lf, a0703 = tf/2 agree with the derivation.",
    "A2.8": "The front-left tire deflection is x'12 = x12 - tf/4*D by (4.2); A2.8 prints "
            "tr/4.  Appendix 3 L0801..L0804 (= +-ku1/(4 mu1), +-ku1 tf/(4 mu1 tr)) follow "
            "(4.2) and agree with the derivation.",
    "A2.13": "Differentiating (4.3) gives the road-velocity weight tr/(4 tf) on "
             "(v_xi1 - v_xi4); A2.13 prints tf/tr.  Appendix 3 L1305 = -tr/(4 tf), "
             "L1308 = tr/(4 tf) agree with the derivation.",
    "A2.14": "Differentiating (4.4) gives the weight tr/(4 tf) on (v_xi1 - v_xi4); A2.14 "
             "prints tf/tr.  Appendix 3 L1405 = tr/(4 tf), L1408 = -tr/(4 tf) agree with "
             "the derivation.",
}


def _is_zero(expr: sp.Expr) -> bool:
    return sp.cancel(sp.together(sp.expand(expr))) == 0


def _explain(item: str, difference: sp.Expr) -> str:
    note = ERRATA.get(item, "No explanation recorded.")
    return f"{note}  Printed minus derived: {sp.factor(difference)}."


def _printed_rate(item: str, printed: sp.Eq) -> sp.Expr:
    """Solve printed equation ``A2.k`` for ``xdot_k``, with the other rates (the corner
    kinematics inside the force balances) replaced by the derived ones, so that each
    equation is judged on its own."""
    k = int(item[3:]) - 1
    derived = state_equations()
    others = {XDOT[j]: derived[f"A2.{j + 1}"].rhs for j in range(14) if j != k}
    residual = sp.expand((printed.lhs - printed.rhs).subs(others))
    return sp.expand(-residual.subs(XDOT[k], 0) / residual.coeff(XDOT[k]))


def _by_variable(expr: sp.Expr) -> str:
    """``expr`` (linear in states and inputs) as a sum of factored coefficient * variable,
    to print printed and derived rates side by side."""
    expr = sp.expand(expr)
    terms = [sp.factor(expr.coeff(v)) * v for v in STATES + INPUTS]
    return " + ".join(sp.sstr(t) for t in terms if t != 0).replace("+ -", "- ")


def discrepancies() -> list[Discrepancy]:
    """Every Appendix 3 entry and every Appendix 2 equation that differs from the
    derivation (after the OCR readings documented in :func:`_appendix3_expression`).

    Appendix 3 entries are compared entry by entry with :func:`state_matrices`.  An
    Appendix 2 equation ``A2.k`` is solved for ``xdot_k`` (other rates from the
    derivation) and compared with row k of ``A x + L xi``.

    Returns
    -------
    list of Discrepancy
    """
    out = []
    A, L = state_matrices()
    pA, pL = printed_appendix3()
    for name, derived_m, printed_m in (("a", A, pA), ("L", L, pL)):
        for r in range(derived_m.rows):
            for c in range(derived_m.cols):
                diff = printed_m[r, c] - derived_m[r, c]
                if not _is_zero(diff):
                    item = f"Appendix 3 {name}{r + 1:02d}{c + 1:02d}"
                    out.append(Discrepancy(item, sp.sstr(printed_m[r, c]),
                                           sp.sstr(derived_m[r, c]), _explain(item, diff)))
    derived = state_equations()
    for item, equation in printed_appendix2().items():
        rate = _printed_rate(item, equation)
        diff = rate - derived[item].rhs
        if not _is_zero(diff):
            out.append(Discrepancy(f"({item})", f"xdot{item[3:]} = {_by_variable(rate)}",
                                   f"xdot{item[3:]} = {_by_variable(derived[item].rhs)}",
                                   _explain(item, diff)))
    return out
