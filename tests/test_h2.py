"""The H2 integral closed forms: two derivations agree, and both match numerics."""
import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from derive import h2
from models.printed import quarter_car as printed
from generated import h2 as generated_h2


def hurwitz_polynomial(rng, n):
    """Random real polynomial with all roots in the open left half-plane (ascending)."""
    roots = []
    while len(roots) < n:
        if n - len(roots) >= 2 and rng.random() < 0.6:
            sigma, omega = 10 ** rng.uniform(-1.5, 1), 10 ** rng.uniform(-1, 1.5)
            roots += [complex(-sigma, omega), complex(-sigma, -omega)]
        else:
            roots.append(complex(-(10 ** rng.uniform(-1, 1.5))))
    return list(np.real(np.poly(roots)[::-1]) * 10 ** rng.uniform(-1, 1))


def quad_integral(num, den, dps=25):
    """mpmath quadrature of |N(jw)/D(jw)|^2 over the real line, split at the poles."""
    with mp.workdps(dps):
        roots = np.roots(den[::-1])
        marks = sorted({abs(r.imag) for r in roots} | {abs(r) for r in roots} - {0.0})
        points = [0] + [p * f for p in marks for f in (0.5, 1, 2)] + [mp.inf]

        def f(w):
            s = mp.mpc(0, w)
            return abs(mp.polyval(num[::-1], s)) ** 2 / abs(mp.polyval(den[::-1], s)) ** 2

        return 2 * mp.quad(f, sorted(points))


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_residue_form_equals_hurwitz_determinant_form_symbolically(n):
    a, b = h2.coefficient_symbols(n)
    residue = h2.residue_integral(n)
    general = h2.polynomial_integral(list(a), list(b))
    assert sp.cancel(residue - general) == 0


@pytest.mark.parametrize("n", range(1, 9))
def test_general_form_matches_quadrature_up_to_degree_8(n):
    rng = np.random.default_rng(100 + n)
    a, b = h2.coefficient_symbols(n)
    formula = sp.lambdify(a + b, h2.polynomial_integral(list(a), list(b)), "mpmath")
    for _ in range(3):
        den = hurwitz_polynomial(rng, n)
        num = list(rng.uniform(-2, 2, n))
        with mp.workdps(30):
            value = formula(*[mp.mpf(x) for x in num + den])
            reference = quad_integral(num, den)
            assert abs(value - reference) <= 1e-12 * abs(reference)


def test_thesis_3_11_as_printed_equals_the_residue_form():
    assert sp.cancel(printed.quartic_integral_3_11() - h2.residue_integral(4)) == 0


def test_thesis_5_16_as_printed_equals_the_residue_sum_of_5_15():
    derived, _, _ = h2.spectral_form_integral(4)
    assert sp.cancel(printed.spectral_integral_5_16() - derived) == 0


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_generated_integral_matches_quadrature(n):
    rng = np.random.default_rng(7 * n)
    for _ in range(5):
        den = hurwitz_polynomial(rng, n)
        num = list(rng.uniform(-2, 2, n))
        got = generated_h2.integral(num, den)
        assert float(got) == pytest.approx(float(quad_integral(num, den)), rel=1e-12)


def test_generated_integral_broadcasts_over_arrays():
    # integral |1/(s + b0)|^2 dw = pi / b0
    b0 = np.array([0.5, 1.0, 4.0])
    np.testing.assert_allclose(generated_h2.integral([1.0], [b0, 1.0]), np.pi / b0, rtol=1e-15)


def test_hurwitz_conditions_agree_with_the_roots():
    rng = np.random.default_rng(3)
    x = sp.symbols("b_0:5")
    conditions = sp.lambdify(x, h2.hurwitz_conditions(list(x)))
    for _ in range(300):
        den = list(rng.normal(size=5))
        den[4] = abs(den[4])
        stable = bool(np.all(np.roots(den[::-1]).real < 0))
        assert stable == all(c > 0 for c in conditions(*den))


def test_non_hurwitz_denominator_is_rejected():
    with pytest.raises(ValueError, match="not Hurwitz"):
        generated_h2.integral([1.0], [1.0, 0.0, 1.0])  # s^2 + 1: undamped


def test_lienard_chipart_conditions_agree_with_the_roots():
    rng = np.random.default_rng(4)
    for n in (2, 3, 4, 5, 6):
        x = sp.symbols(f"b_0:{n + 1}")
        labelled = h2.lienard_chipart_conditions(list(x))
        conditions = sp.lambdify(x, [c for _, c in labelled])
        for _ in range(200):
            # positive coefficients most of the time, so that the minors decide
            den = list(np.abs(rng.normal(size=n + 1)) * np.where(rng.uniform(size=n + 1) < 0.05, -1, 1))
            den[n] = abs(den[n])
            stable = bool(np.all(np.roots(den[::-1]).real < 0))
            assert stable == all(c > 0 for c in conditions(*den)), (n, den)


def test_a_positive_last_minor_and_nonnegative_coefficients_make_a_quartic_hurwitz():
    """Why the quarter-car evaluator tests Delta_3 alone (its coefficients are
    nonnegative, d0 and d4 positive): sampled with zeros and tiny values allowed."""
    rng = np.random.default_rng(8)
    x = sp.symbols("b_0:5")
    minor = sp.lambdify(x, h2.hurwitz_conditions(list(x))[3])
    for _ in range(3000):
        den = list(rng.uniform(0, 2, 5) * (rng.uniform(size=5) > 0.2))
        den[0], den[4] = den[0] + 0.1, den[4] + 0.1
        if minor(*den) > 1e-9:
            assert np.all(np.roots(den[::-1]).real < 0), den


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_routh_recursion_equals_the_residue_form_symbolically(n):
    a, b = h2.coefficient_symbols(n)
    reference = h2.residue_integral(n)
    assert sp.cancel(h2.routh_integral(list(a), list(b)) - reference) == 0


@pytest.mark.parametrize("n", [6, 8, 10, 12, 14])
def test_routh_recursion_matches_quadrature_at_high_degree(n):
    rng = np.random.default_rng(100 + n)
    den = hurwitz_polynomial(rng, n)
    num = list(rng.uniform(-2, 2, n))
    with mp.workdps(30):
        got = h2.routh_integral([mp.mpf(x) for x in num], [mp.mpf(x) for x in den], mp.pi)
    assert float(abs(got / quad_integral(num, den) - 1)) < 1e-15


def test_routh_first_column_is_positive_exactly_for_hurwitz_polynomials():
    rng = np.random.default_rng(7)
    for n in range(2, 9):
        for _ in range(20):
            den = list(rng.uniform(0.1, 3.0, n + 1))
            hurwitz = bool(np.all(np.roots(den[::-1]).real < 0))
            assert all(x > 0 for x in h2.routh_first_column(den)) == hurwitz


def test_substitute_refuses_a_numerator_that_is_not_strictly_proper():
    """A biproper N/D has an infinite integral: it must not be truncated to a finite one."""
    a, b = h2.coefficient_symbols(2)
    with pytest.raises(ValueError, match="not strictly proper"):
        h2.substitute(h2.residue_integral(2), 2, [1, 2, 3], [1, 2, 1])
    with pytest.raises(ValueError, match="below the denominator degree"):
        h2.routh_integral([1.0, 2.0, 3.0], [1.0, 2.0, 1.0])
