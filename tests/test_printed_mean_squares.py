"""The derived mean squares equal Appendix 1 and (2.16) as printed (symbolic proofs)."""
import pytest
import sympy as sp

from derive import indices, printed
from derive.symbols import PASSIVE, S0, ms, mu, ks, ku, rk, rm, zeta_off, zeta_on
from derive.symbols import alpha, coff, con


def same(a, b) -> bool:
    """Rational functions equal: cross-multiplied numerators agree as polynomials."""
    na, da = sp.fraction(sp.together(a))
    nb, db = sp.fraction(sp.together(b))
    return sp.expand(na * db - nb * da) == 0


@pytest.mark.parametrize("name", ["acceleration", "suspension", "tire"])
def test_appendix_1_dimensional_forms_as_printed(name):
    assert same(indices.quarter_car().mean_squares[name], printed.appendix1()[(name, "dimensional")])


@pytest.mark.parametrize("name", ["acceleration", "suspension", "tire"])
def test_appendix_1_dimensionless_forms_as_printed(name):
    assert same(indices.dimensionless_forms()[name], printed.appendix1()[(name, "dimensionless")])


def test_passive_comfort_index_is_2_16():
    derived = indices.quarter_car().mean_squares["acceleration"].subs(PASSIVE) / S0
    assert sp.cancel(derived - printed.passive_acceleration_2_16()) == 0


@pytest.mark.parametrize("name", ["acceleration", "suspension", "tire"])
def test_unit_car_gives_the_dimensionless_forms(name):
    """The evaluator's unit car (ms = 1, omega_u = 1) reproduces (3.20)-(3.22)."""
    from derive import h2

    tf = indices.unit_car_transfer()
    unit = h2.substitute(h2.residue_integral(4), 4, tf.numerators[name], tf.denominator) / sp.pi
    point = {rm: sp.Rational(3, 20), rk: 10, zeta_off: sp.Rational(1, 20), zeta_on: sp.Rational(11, 20)}
    for alpha_value in (0, sp.Rational(1, 3), 1):
        p = {**point, alpha: alpha_value}
        assert sp.nsimplify(unit.subs(p) - indices.dimensionless_forms()[name].subs(p)) == 0


def test_dimensionless_forms_do_not_depend_on_the_scale():
    for expr in indices.dimensionless_forms().values():
        assert expr.free_symbols <= {rm, rk, zeta_off, zeta_on, alpha}
        assert not expr.free_symbols & {ms, mu, ks, ku, coff, con}
