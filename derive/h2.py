"""Closed forms of the H2 integral of a rational spectrum.

For a Hurwitz polynomial ``D(s) = b_n s^n + ... + b_1 s + b_0`` and a numerator
``N(s) = a_{n-1} s^{n-1} + ... + a_0`` (strictly proper ``N/D``), this module gives
the closed form of

    I_n = integral_{-inf}^{inf} |N(j w) / D(j w)|^2 dw,

the quantity that Scilab's residue-method ``h2norm`` evaluates numerically
(``I_n = 2 pi ||N/D||_2^2``).  It knows nothing about suspensions.

Two independent derivations are provided:

* :func:`residue_integral` follows thesis section 5.3.1, (5.7)-(5.16): write the
  integrand as an even polynomial in ``w`` over ``prod_k (w^2 + w_k^2)``, sum the
  residues at the upper-half-plane poles ``j w_k`` (5.14)-(5.15), and turn the
  symmetric result back into coefficients with Vieta's relations (5.10)-(5.13).
  Practical for ``n <= 4``, as in the thesis.
* :func:`polynomial_integral` works for any ``n``: find ``P`` of degree ``n-1`` with
  ``N(s) N(-s) = P(s) D(-s) + P(-s) D(s)``; then ``I_n = 2 pi p_{n-1} / b_n``.  The
  linear system for ``P`` is the Hurwitz matrix of ``D``, so Cramer's rule gives the
  classical Hurwitz-determinant formula.

Coefficient lists are always in ascending powers of ``s``: ``[c_0, c_1, ...]``.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.polys.polyfuncs import symmetrize

__all__ = [
    "coefficient_symbols",
    "hurwitz_conditions",
    "polynomial_integral",
    "residue_integral",
    "spectrum_coefficients",
    "spectral_form_integral",
    "spectral_weights",
    "lienard_chipart_conditions",
    "routh_integral",
    "substitute",
]

_s = sp.Symbol("s")
_w = sp.Symbol("omega", real=True)


def coefficient_symbols(n: int) -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """Generic numerator ``a_0..a_{n-1}`` and denominator ``b_0..b_n`` symbols.

    Denominator symbols are positive: a Hurwitz polynomial has coefficients of one
    sign, and we normalise that sign to +.
    """
    if n < 1:
        raise ValueError(f"degree n must be >= 1, got {n}")
    a = tuple(sp.Symbol(f"a_{k}", real=True) for k in range(n))
    b = tuple(sp.Symbol(f"b_{k}", positive=True) for k in range(n + 1))
    return a, b


def spectrum_coefficients(num: list) -> list:
    """Coefficients ``c_m`` of ``|N(j w)|^2 = sum_m c_m w^(2m)``, ascending in ``w^2``.

    ``N(jw) N(-jw)`` is even in ``w``; the thesis's (5.7) writes it with these
    coefficients (its ``a_1 w^6 + a_2 w^4 + a_3 w^2 + a_4``, in descending order).
    """
    n_poly = sp.Poly(sum(c * _s**k for k, c in enumerate(num)), _s)
    product = sp.Poly(
        sp.expand(n_poly.as_expr() * n_poly.as_expr().subs(_s, -_s)), _s
    )
    # N(s) N(-s) at s = j w: s^(2m) -> (-1)^m w^(2m)
    out = []
    for m in range(len(num)):
        out.append(sp.expand((-1) ** m * product.coeff_monomial(_s ** (2 * m))))
    return out


@lru_cache(maxsize=None)
def _residue_basis(n: int) -> tuple[sp.Expr, ...]:
    """``integral w^(2m) / prod_k (w^2 + w_k^2) dw`` for m = 0..n-1, in the monic
    coefficients ``beta_1..beta_n`` of ``prod_k (s + w_k)`` (thesis (5.10)-(5.13)).

    Residue theorem (5.14)-(5.15): the upper-half-plane poles are ``w = j w_k``, with
    residue ``(j w_k)^(2m) / (2 j w_k prod_{i != k} (w_i^2 - w_k^2))``.
    """
    roots = sp.symbols(f"w_1:{n + 1}", positive=True)
    beta = sp.symbols(f"beta_1:{n + 1}", positive=True)
    results = []
    for m in range(n):
        total = 0
        for k, wk in enumerate(roots):
            others = sp.Mul(*[(wi**2 - wk**2) for i, wi in enumerate(roots) if i != k])
            residue = (sp.I * wk) ** (2 * m) / (2 * sp.I * wk * others)
            total += 2 * sp.pi * sp.I * residue
        total = sp.cancel(sp.together(total))
        numer, denom = sp.fraction(total)
        parts = []
        for poly in (numer, denom):
            sym, rem, defs = symmetrize(sp.expand(poly), *roots, formal=True)
            if rem != 0:
                raise RuntimeError("residue sum is not symmetric in the poles")
            # defs: elementary symmetric s_k -> beta_k (Vieta, (5.10)-(5.13))
            parts.append(sym.subs({d[0]: beta[i] for i, d in enumerate(defs)}))
        results.append(sp.factor(parts[0] / parts[1]))
    return tuple(results)


def spectral_form_integral(n: int) -> tuple[sp.Expr, tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """The residue result in the thesis's own form (5.7)/(5.16).

    Returns ``(expr, c, beta)`` where ``expr`` is the integral of
    ``(sum_m c_m w^(2m)) / |D(jw)|^2`` for monic ``D(s) = s^n + beta_1 s^(n-1) + ...
    + beta_n``; ``c = (c_0..c_{n-1})`` ascending in ``w^2``.
    """
    basis = _residue_basis(n)
    c = sp.symbols(f"c_0:{n}", real=True)
    beta = sp.symbols(f"beta_1:{n + 1}", positive=True)
    return sp.Add(*[cm * term for cm, term in zip(c, basis)]), c, beta


@lru_cache(maxsize=None)
def spectral_weights(n: int) -> tuple[sp.Expr, ...]:
    """Weights ``W_m(b)`` with ``I_n = sum_m c_m W_m``, ``c_m`` from
    :func:`spectrum_coefficients`: the integral is linear in the spectrum's
    coefficients, and the weights depend on the denominator alone (thesis (5.16)).

    Many numerators over one denominator therefore share the weights, which is what
    makes the staged evaluators cheap.
    """
    _, b = coefficient_symbols(n)
    beta = sp.symbols(f"beta_1:{n + 1}", positive=True)
    subs = {beta[k - 1]: b[n - k] / b[n] for k in range(1, n + 1)}
    return tuple(sp.factor(sp.cancel(term.subs(subs) / b[n] ** 2)) for term in _residue_basis(n))


@lru_cache(maxsize=None)
def residue_integral(n: int) -> sp.Expr:
    """Closed form of ``I_n`` in the generic symbols of :func:`coefficient_symbols`,
    derived by residues (thesis (5.8)-(5.15)).  Intended for ``n <= 4``."""
    a, b = coefficient_symbols(n)
    expr, c, beta = spectral_form_integral(n)
    spectrum = spectrum_coefficients(list(a))
    # D(s)/b_n is monic with beta_k = b_{n-k}/b_n; |D|^2 = b_n^2 |D/b_n|^2.
    subs = {cm: val / b[n] ** 2 for cm, val in zip(c, spectrum)}
    subs.update({beta[k - 1]: b[n - k] / b[n] for k in range(1, n + 1)})
    return sp.factor(sp.cancel(expr.subs(subs)))


def _even_part_system(n: int, num: list, den: list) -> tuple[sp.Matrix, sp.Matrix]:
    """Linear system ``M p = r`` for ``P`` in ``N(s)N(-s) = P(s)D(-s) + P(-s)D(s)``."""
    p = sp.symbols(f"p_0:{n}")
    P = sum(pk * _s**k for k, pk in enumerate(p))
    D = sum(dk * _s**k for k, dk in enumerate(den))
    N = sum(ck * _s**k for k, ck in enumerate(num))
    lhs = sp.Poly(sp.expand(N * N.subs(_s, -_s)), _s)
    rhs = sp.Poly(sp.expand(P * D.subs(_s, -_s) + P.subs(_s, -_s) * D), _s)
    rows, r = [], []
    for k in range(n):  # only even powers s^0 .. s^(2n-2) carry equations
        mono = _s ** (2 * k)
        eq = rhs.coeff_monomial(mono)
        rows.append([sp.expand(eq).coeff(pk) for pk in p])
        r.append(lhs.coeff_monomial(mono))
    return sp.Matrix(rows), sp.Matrix(r)


def polynomial_integral(num: list, den: list) -> sp.Expr:
    """``I_n`` for ``N = sum num[k] s^k``, ``D = sum den[k] s^k`` (ascending), any degree.

    ``num`` may be shorter than ``len(den) - 1``; it must not be longer.
    The result is ``2 pi p_{n-1} / b_n`` with ``p_{n-1}`` from Cramer's rule on the
    Hurwitz-matrix system; valid only when ``D`` is Hurwitz (see
    :func:`hurwitz_conditions`).
    """
    n = len(den) - 1
    if n < 1:
        raise ValueError("denominator must have degree >= 1")
    if len(num) > n:
        raise ValueError("numerator degree must be below the denominator degree")
    num = list(num) + [0] * (n - len(num))
    M, r = _even_part_system(n, num, den)
    M_last = M.copy()
    M_last[:, n - 1] = r
    p_last = M_last.det(method="berkowitz") / M.det(method="berkowitz")
    return 2 * sp.pi * p_last / den[n]


def hurwitz_conditions(den: list) -> list[sp.Expr]:
    """Expressions that are all positive exactly when ``D`` (ascending coefficients,
    leading coefficient positive) is Hurwitz: the leading principal minors of the
    Hurwitz matrix (Routh-Hurwitz criterion), plus the constant coefficient."""
    n = len(den) - 1
    a = list(reversed(den))  # a[0] = leading coefficient

    def coef(i: int):
        return a[i] if 0 <= i <= n else 0

    H = sp.Matrix(n, n, lambda i, j: coef(2 * j - i + 1))
    minors = [sp.expand(H[:k, :k].det(method="berkowitz")) for k in range(1, n)]
    # the last column of H is (0, ..., 0, b_0), so the full determinant factors
    minors.append(den[0] * minors[-1] if minors else den[0])
    return [a[0]] + minors


def lienard_chipart_conditions(den: list) -> list[tuple[str, sp.Expr]]:
    """A shorter test than :func:`hurwitz_conditions`, as ``(label, expression)``
    pairs that are all positive exactly when ``D`` is Hurwitz: every coefficient,
    and every other Hurwitz minor counted down from the last nontrivial one,
    ``Delta_{n-1}, Delta_{n-3}, ...`` (the Lienard-Chipart criterion).

    A minor that is also a coefficient (``Delta_1`` is ``b_{n-1}``) is listed once.
    Evaluators drop the coefficients they know to be positive (for the quarter car,
    ``d_0 = ks ku`` and ``d_4 = ms mu``), which leaves a fraction of the work of the
    full list.
    """
    n = len(den) - 1
    minors = hurwitz_conditions(den)  # [b_n, Delta_1, ..., Delta_n]
    out = [(f"coefficient d_{k}", sp.expand(c)) for k, c in enumerate(den)]
    for k in range(n - 1, 0, -2):
        minor = sp.expand(minors[k])
        if all(sp.expand(minor - c) != 0 for _, c in out):
            out.append((f"Hurwitz minor Delta_{k}", minor))
    return out


def substitute(formula: sp.Expr, n: int, num: list, den: list) -> sp.Expr:
    """Put concrete coefficient lists into a generic ``I_n`` formula.

    Refuses a numerator of degree ``n`` or more: ``N/D`` is then not strictly proper
    and the integral diverges (a truncated numerator would give a finite, wrong
    number)."""
    a, b = coefficient_symbols(n)
    num = list(num)
    while len(num) > n and num[-1] == 0:
        num.pop()
    if len(num) > n:
        raise ValueError(
            f"numerator of degree {len(num) - 1} over a denominator of degree {n}: N/D is not strictly "
            "proper and the integral diverges"
        )
    if len(den) != n + 1:
        raise ValueError(f"denominator must have {n + 1} coefficients, got {len(den)}")
    num = num + [0] * (n - len(num))
    mapping = dict(zip(a, num))
    mapping.update(dict(zip(b, den)))
    return formula.xreplace(mapping)


def routh_integral(num: list, den: list, pi=sp.pi):
    """``I_n`` by the Routh-array recursion (Astrom's algorithm), any degree.

    Descending coefficients ``a^k`` of ``D`` (degree ``k``) and ``b^k`` of ``N``
    (degree below ``k``) are reduced one degree per step, as in the Routh array:
    with ``alpha_k = a^k_0 / a^k_1`` and ``beta_k = b^k_0 / a^k_1``,

        a^{k-1}_i = a^k_{i+1} - alpha_k a^k_{i+2}  (i odd),   a^k_{i+1}  (i even)
        b^{k-1}_i = b^k_{i+1} - beta_k  a^k_{i+2}  (i odd),   b^k_{i+1}  (i even)

    and ``I_n = pi sum_k beta_k^2 / alpha_k = pi sum_k (b^k_0)^2 / (a^k_0 a^k_1)``.
    ``D`` is Hurwitz exactly when every ``a^k_1`` has the sign of ``a^n_0`` (Routh).
    Works on any field (SymPy, mpmath, floats): ``num``, ``den`` ascending.
    Checked against the residue and Hurwitz-determinant forms in the tests.
    """
    n = len(den) - 1
    if n < 1:
        raise ValueError("denominator must have degree >= 1")
    num = list(num)
    while len(num) > n and num[-1] == 0:
        num.pop()
    if len(num) > n:
        raise ValueError("numerator degree must be below the denominator degree")
    a = list(den)[::-1]
    b = ([0] * (n - len(num)) + list(num)[::-1])
    total = 0
    for k in range(n, 0, -1):
        alpha = a[0] / a[1]
        beta = b[0] / a[1]
        total += b[0] * b[0] / (a[0] * a[1])
        a, b = (
            [a[i + 1] - (alpha * a[i + 2] if i + 2 <= k else 0) if i % 2 else a[i + 1] for i in range(k)],
            [b[i + 1] - (beta * a[i + 2] if i + 2 <= k else 0) if i % 2 else b[i + 1] for i in range(k - 1)],
        )
    return pi * total


def routh_first_column(den: list) -> list:
    """``a^k_1`` for ``k = n .. 1`` of :func:`routh_integral`'s array: with a positive
    leading coefficient, ``D`` is Hurwitz exactly when all are positive."""
    n = len(den) - 1
    a = list(den)[::-1]
    out = []
    for k in range(n, 0, -1):
        out.append(a[1])
        alpha = a[0] / a[1]
        a = [a[i + 1] - (alpha * a[i + 2] if i + 2 <= k else 0) if i % 2 else a[i + 1] for i in range(k)]
    return out
