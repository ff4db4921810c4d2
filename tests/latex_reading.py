r"""Reading pasted LaTeX back: what a reader does implicitly, made explicit for SymPy's
lark parser (SymPy 1.14), which cannot read a product written as juxtaposition after
a power, a fraction or a command (``K_{s}^{2} M_{u}``, ``\pi S_{0}``)."""
from __future__ import annotations

import re

#: a factor ends in a closing brace or bracket, a letter or a digit ...
_FACTOR_END = re.compile(r"[}\)\]A-Za-z0-9]$")
#: ... and the next one starts with a letter, a digit, an opening bracket or a command
#: that is not an operator or layout
_NOT_A_FACTOR = (r"\right", r"\cdot", r"\\", r"\quad", r"\qquad", r"\end")


def explicit_products(tex: str) -> str:
    r"""``tex`` with ``\cdot`` written at every juxtaposition of two factors."""
    words = tex.split()
    out: list[str] = []
    for word in words:
        if out and _FACTOR_END.search(out[-1]) and not out[-1].startswith(_NOT_A_FACTOR) and _starts_factor(word):
            out.append(r"\cdot")
        out.append(word)
    return " ".join(out)


def _starts_factor(word: str) -> bool:
    if word.startswith(_NOT_A_FACTOR):
        return False
    return bool(re.match(r"[A-Za-z0-9(\\]", word))


def formula_lines(body: str) -> list[str]:
    """The lines of one emitted formula as typeset (a display's right-hand side or a
    table row's expression), alignment and indentation removed."""
    if r"\begin{aligned}[t]" in body:
        math = body.split(r"\begin{aligned}[t]", 1)[1].split(r"\end{aligned}", 1)[0]
    else:
        math = body.split("&=", 1)[1].split(r"\end{align*}", 1)[0]
    lines = [line.replace("&", "").replace(r"\qquad", "").replace(r"\quad", "").strip() for line in math.split(r"\\")]
    return [line for line in lines if line]
