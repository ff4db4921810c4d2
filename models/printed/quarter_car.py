"""The thesis quarter car's formulas as printed, for comparison only.

Nothing here feeds the derivation: the engine (``derive/``) derives every expression
from the model file ``models/quarter_car.py``.  This module holds the thesis's printed
versions so that tests and benchmarks can prove the derived forms equal to them (or
record an erratum), in the model's own symbols.

Short formulas are transcribed by hand, symbol for symbol, with the equation number.
The long Appendix 1 expressions are not retyped: ``printed/appendix1.txt`` is a
verbatim copy of the thesis text (an OCR of the typeset thesis) and
:func:`appendix1` parses it.
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

import sympy as sp

from derive import loader
from derive.evaluation import S0
from derive.optimize import beta
from derive.transfer import s

#: The thesis quarter car as the engine reads it: its parameters are the symbols here.
MODEL = loader.load(Path(__file__).resolve().parent.parent / "quarter_car.py")
ms, mu, ks, ku, coff, con, alpha = (p.symbol for p in MODEL.parameters)
rm, rk, zeta_off, zeta_on = (a.symbol for a in MODEL.reparametrisations[0].arguments[:4])
cs = sp.Symbol("cs", positive=True)  #: passive damping C_s, N*s/m
PASSIVE = {coff: cs, con: cs}

_conoff = con - coff


def state_space_3_6() -> tuple[sp.Matrix, sp.Matrix]:
    """(3.6): ``A`` and ``B`` of the quarter car, states (x1, x2, x3, x4) =
    (suspension deflection, sprung velocity, tire deflection, unsprung velocity)."""
    A = sp.Matrix(
        [
            [0, 1, 0, -1],
            [-ks / ms, -(coff + alpha * _conoff) / ms, 0, coff / ms],
            [0, 0, 0, 1],
            [ks / mu, coff / mu, -ku / mu, -((1 - alpha) * _conoff + coff) / mu],
        ]
    )
    B = sp.Matrix([0, 0, -1, 0])
    return A, B


def d_sa() -> list[sp.Expr]:
    """Coefficients ``d_sa0 .. d_sa4`` of ``D_SA(s)``, below (3.8), ascending."""
    return [
        ks * ku,
        ks * _conoff + ku * (coff + alpha * _conoff),
        ks * (ms + mu) + ku * ms + coff * _conoff + alpha * (1 - alpha) * _conoff**2,
        ms * (coff + (1 - alpha) * _conoff) + mu * (coff + alpha * _conoff),
        ms * mu,
    ]


def transfer_functions_3_8_to_3_10() -> dict[str, sp.Expr]:
    """(3.8) sprung acceleration, (3.9) suspension deflection, (3.10) tire
    deflection, each over the road velocity, as printed."""
    D = sum(c * s**k for k, c in enumerate(d_sa()))
    h_x3 = ms * mu
    h_x2 = ms * (1 - alpha) * _conoff + mu * alpha * _conoff + coff * (ms + mu)
    h_x1 = ks * (ms + mu) + coff * _conoff + alpha * (1 - alpha) * _conoff**2
    h_x0 = _conoff * ks
    return {
        "acceleration": s * ku * (ks + coff * s) / D,
        "suspension": -ku * (ms * s + alpha * _conoff) / D,
        "tire": (-h_x3 * s**3 - h_x2 * s**2 - h_x1 * s - h_x0) / D,
    }


def quartic_integral_3_11() -> sp.Expr:
    """(3.11): the integral of ``|(a3 s^3+..+a0)/(b4 s^4+..+b0)|^2`` over the real
    frequency axis, in the generic symbols ``a_k``, ``b_k`` (coefficient of s^k)."""
    a0, a1, a2, a3 = sp.symbols("a_0:4", real=True)
    b0, b1, b2, b3, b4 = sp.symbols("b_0:5", positive=True)
    den = b0 * b4 * (-b1 * b2 * b3 + b0 * b3**2 + b1**2 * b4)
    return sp.pi * (a3**2 * b0 * (-b1 * b2 + b0 * b3) + 2 * a1 * a3 * b0 * b1 * b4) / den + sp.pi * (
        b4 * (-(a2**2) * b0 * b1 - a1**2 * b0 * b3 + 2 * a0 * a2 * b0 * b3 - a0**2 * b2 * b3 + a0**2 * b1 * b4)
    ) / den


def spectral_integral_5_16() -> sp.Expr:
    """(5.16): the integral of ``T(w) = (a1 w^6 + a2 w^4 + a3 w^2 + a4) /
    ((w^4 - b2 w^2 + b4)^2 + (b1 w^3 - b3 w)^2)``, in the thesis's own symbols.

    Returned in the symbols of :func:`derive.h2.spectral_form_integral`:
    ``c_m`` is the coefficient of ``w^(2m)`` (so a1 = c_3, ..., a4 = c_0) and
    ``beta_k`` is the thesis's ``b_k``.
    """
    c0, c1, c2, c3 = sp.symbols("c_0:4", real=True)
    b1, b2, b3, b4 = sp.symbols("beta_1:5", positive=True)
    a1, a2, a3, a4 = c3, c2, c1, c0
    return sp.pi * (a1 * b4 * (b2 * b3 - b1 * b4) + a2 * (b3 * b4) + a3 * (b1 * b4) + a4 * (b1 * b2 - b3)) / (
        b4 * (-(b1**2) * b4 - b3**2 + b1 * b2 * b3)
    )


def passive_acceleration_2_16() -> sp.Expr:
    """(2.16): passive comfort index ``integral |x2''/x_in'|^2 dw`` (no ``S0``)."""
    return sp.pi * (cs**2 * ku + ks**2 * (ms + mu)) / (cs * ms**2)


# --- Appendix 1 ---------------------------------------------------------------

#: Appendix 1 block label (as printed) -> (response, form).  The thesis labels the
#: comfort expression ``E[x_2^2]``; in chapter 3's state names x2 is the sprung
#: velocity, and the expression is the mean square of its derivative, the
#: acceleration (its passive limit is (2.16)).  That mislabel is an erratum.
APPENDIX1_BLOCKS = (
    ("suspension", "dimensional"),
    ("acceleration", "dimensional"),
    ("tire", "dimensional"),
    ("suspension", "dimensionless"),
    ("acceleration", "dimensionless"),
    ("tire", "dimensionless"),
)

# Identifiers of the OCR text, longest first so that "conoff" wins over "coff".
# OCR interpretations (each checked by the shared denominators, which repeat):
#   "\mu" and "mu" are the unsprung mass M_U; "SO"/"S_0" is S0;
#   in the dimensionless tire block a lone "m" is "rm" (its 'r' was lost: the same
#   denominator is printed with "rm" in the other two blocks).
_TOKENS = {
    "conoff": _conoff,
    "Zonoff": zeta_on - zeta_off,
    "coff": coff,
    "Zoff": zeta_off,
    "alpha": alpha,
    "sqrt": None,
    "ks": ks,
    "ku": ku,
    "ms": ms,
    "mu": mu,
    "rk": rk,
    "rm": rm,
    "pi": sp.pi,
    "S0": S0,
    "m": rm,
}
_TOKEN_RE = re.compile(
    r"\s*(?:(?P<num>\d+)|(?P<name>" + "|".join(sorted(_TOKENS, key=len, reverse=True)) + r")|(?P<op>[-+*/^()]))"
)


def _clean(tex: str) -> str:
    """Strip the typesetting from one OCR block, leaving names, numbers, operators."""
    tex = re.sub(r"\\(?:begin|end)\{aligned\}", " ", tex)
    tex = re.sub(r"\\(?:text|mathbf|mathbb)\{([^{}]*)\}", r" \1 ", tex)
    tex = re.sub(r"\\(?:text|mathbf|mathbb)\{([^{}]*)\}", r" \1 ", tex)
    tex = tex.replace(r"\Big/", "/").replace(r"\mu", " mu ").replace(r"\alpha", " alpha ")
    tex = tex.replace(r"\pi", " pi ").replace("S_0", " S0 ").replace("SO", " S0 ")
    tex = re.sub(r"\\left[.(]|\\right[.)]", lambda m: m.group(0)[-1] if m.group(0)[-1] in "()" else " ", tex)
    tex = re.sub(r"\\sqrt\{([^{}]*)\}", r" sqrt ( \1 ) ", tex)
    tex = tex.replace(r"\quad", " ").replace("\\\\", " ").replace("&", " ").replace("$", " ")
    tex = re.sub(r"\^\{?(\d+)\}?", r" ^ \1 ", tex)
    tex = tex.replace("{", "(").replace("}", ")")
    return tex


def _parse(text: str) -> sp.Expr:
    """Parse cleaned OCR math with implicit multiplication into SymPy."""
    out: list[str] = []
    env: dict[str, object] = {"sqrt": sp.sqrt}
    prev_operand = False
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN_RE.match(text, pos)
        if not m or m.end() == pos:
            raise ValueError(f"cannot read printed formula at: {text[pos:pos + 40]!r}")
        pos = m.end()
        if m.group("num") or m.group("name"):
            tok = m.group("num") or m.group("name")
            starts_operand = True
            if m.group("name"):
                key = f"_{tok}"
                env[key] = _TOKENS[tok] if tok != "sqrt" else sp.sqrt
                tok = key
            if prev_operand:
                out.append("*")
            out.append(tok)
            prev_operand = tok != "_sqrt"
            if tok == "_sqrt":
                prev_operand = False
        else:
            op = m.group("op")
            if op == "(" and prev_operand:
                out.append("*")
            out.append("**" if op == "^" else op)
            prev_operand = op == ")"
    env["_sqrt"] = sp.sqrt
    # The dimensionless tire block opens one parenthesis more than it closes (its
    # first "\left(" lost its "\right)" across the typeset lines); close it at the
    # end, where the printed block ends.  Any other imbalance is an error.
    missing = out.count("(") - out.count(")")
    if missing not in (0, 1):
        raise ValueError(f"printed formula has {missing} unbalanced parentheses")
    out.extend(")" * missing)
    return sp.sympify(eval(" ".join(out), {"__builtins__": {}}, env))  # noqa: S307 - own tokens only


@lru_cache(maxsize=None)
def appendix1() -> dict[tuple[str, str], sp.Expr]:
    """Appendix 1 as printed: ``(response, form) -> expression``.

    ``dimensional`` forms are ``E[y^2]`` in the car parameters and ``S0``;
    ``dimensionless`` forms are the printed left-hand sides
    ``E[x2'^2] / (pi S0 wu^3)`` and ``E[y^2] wu / (pi S0)`` - printed without the
    square root that (3.20)-(3.22) take.
    """
    lines = (Path(__file__).parent / "appendix1.txt").read_text().splitlines()
    heads = [i for i, line in enumerate(lines) if re.search(r"E\}?\[", line)]
    if len(heads) != len(APPENDIX1_BLOCKS):
        raise RuntimeError(f"expected {len(APPENDIX1_BLOCKS)} Appendix 1 blocks, found {len(heads)}")
    blocks = {}
    for key, head, nxt in zip(APPENDIX1_BLOCKS, heads, heads[1:] + [len(lines)]):
        # a block is the math between its left-hand side and the next one; prose
        # lines (they start with a letter) sit between the two groups
        body = [line for line in lines[head + 1 : nxt] if not re.match(r"\s*[A-Za-z]", line)]
        blocks[key] = _parse(_clean("\n".join(body)))
    return blocks


# --- Table 5.2 and section 5.3.2 ------------------------------------------------

def table_5_2() -> dict[str, sp.Expr]:
    """Table 5.2 as printed: the passive ``Cs`` minimising each index (``oo`` for the
    suspension index), and the printed numbers at Table 5.1 (Cs in N*s/m, zeta_s)."""
    M, U, K, T = ms, mu, ks, ku
    return {
        "acceleration": K * sp.sqrt((M + U) / T),
        "suspension": sp.oo,
        "tire": sp.sqrt((T**2 * M**2 * U - 2 * K * T * M * U * (M + U) + K**2 * (M + U) ** 3) / (T * (M + U) ** 2)),
        "sprung_velocity": sp.sqrt(K * (T * M**2 + K * (M + U) ** 2) / (T * (M + U))),
        "unsprung_velocity": sp.sqrt((K**2 * (M + U) ** 2 + T * M * (T * M - K * (M + 2 * U))) / (T * (M + U))),
        "unsprung_acceleration": sp.sqrt((K**2 * U * (M + U) + T**2 * M**2 - 2 * K * T * M * U) / (T * U)),
    }


#: Table 5.2's printed values at Table 5.1: (Cs in N*s/m, damping ratio zeta_s).
TABLE_5_2_VALUES = {
    "acceleration": (664.53, 0.170),
    "tire": (1948.14, 0.497),
    "sprung_velocity": (1944.41, 0.496),
    "unsprung_velocity": (5430.66, 1.386),
    "unsprung_acceleration": (15772.2, 4.024),
}


def weighted_5_3_2() -> dict[str, sp.Expr]:
    """The three weighted optima of section 5.3.2 as printed (``beta`` weights the
    second index of each pair)."""
    M, U, K, T, b = ms, mu, ks, ku, beta
    return {
        "tire_suspension": sp.sqrt(
            (T**2 * M**2 * (U + M * b) + K**2 * (M + U) ** 3 * (1 - b) - 2 * K * T * M * U * (M + U) * (1 - b))
            / (T * (M + U) ** 2 * (1 - b))
        ),
        "unsprung_sprung_acceleration": sp.sqrt(
            (K**2 * U * (M + U) + T**2 * M**2 * (1 - b) - 2 * K * T * M * U * (1 - b)) / (T * U)
        ),
        "unsprung_sprung_velocity": (
            b * K * (T * M**2 + K * (M + U) ** 2) / (T * (M + U))
            + (1 - b) * (K**2 * (M + U) ** 2 + T * M * (T * M - K * (M + 2 * U))) / (T * (M + U))
        )
        ** sp.Rational(1, 2),
    }


#: Section 5.4.2's printed optimal alphas at Table 5.1 with zeta_on = 0.55,
#: zeta_off = 0.05 (Cs = 980 N*s/m with the 0.2/2.2 rule).
ALPHA_5_4_2 = {"acceleration": 0.698, "suspension": 0.655, "tire": 0.255}
