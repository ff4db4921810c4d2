"""The derived quarter-car model equals what the thesis printed, (3.6) to (3.10)."""
import sympy as sp

from derive import indices, models, printed
from derive.symbols import PASSIVE, alpha, coff, con, cs, ks, ku, ms, mu, s


def test_force_balances_are_5_19_and_5_20():
    x1, x2, xin = sp.symbols("x_u x_s x_r", real=True)  # thesis (5.19)-(5.20) names
    v1, v2, vin = sp.symbols("v_u v_s v_r", real=True)
    acc = models.force_balances()
    # (5.19): Ms x2'' + alpha (Con - Coff) x2' + Coff (x2' - x1') + Ks (x2 - x1) = 0
    eq_5_19 = ms * acc["sprung"] + alpha * (con - coff) * v2 + coff * (v2 - v1) + ks * (x2 - x1)
    # (5.20): Mu x1'' + (1-alpha)(Con-Coff) x1' + Coff (x1' - x2') + Ks (x1 - x2) + Ku (x1 - xin) = 0
    eq_5_20 = (
        mu * acc["unsprung"] + (1 - alpha) * (con - coff) * v1 + coff * (v1 - v2) + ks * (x1 - x2) + ku * (x1 - xin)
    )
    assert sp.expand(eq_5_19) == 0
    assert sp.expand(eq_5_20) == 0


def test_state_space_is_3_6_as_printed():
    ss = models.state_space()
    A, B = printed.state_space_3_6()
    assert sp.simplify(ss.A - A) == sp.zeros(4, 4)
    assert ss.B == B


def test_transfer_functions_are_3_8_to_3_10_as_printed():
    tf = indices.quarter_car().transfer
    for name, expr in printed.transfer_functions_3_8_to_3_10().items():
        assert sp.cancel(tf.rational(name) - expr) == 0, name


def test_denominator_is_d_sa_coefficient_by_coefficient():
    tf = indices.quarter_car().transfer
    assert [sp.expand(a - b) for a, b in zip(tf.denominator, printed.d_sa())] == [0] * 5


def test_transfer_functions_equal_the_resolvent_of_the_state_space():
    ss = models.state_space()
    tf = indices.quarter_car().transfer
    resolvent = (s * sp.eye(4) - ss.A).inv()
    for name in models.RESPONSES:
        direct = (ss.C[name] * resolvent * ss.B)[0, 0] + ss.D[name]
        assert sp.cancel(direct - tf.rational(name)) == 0, name


def test_velocity_and_acceleration_transfer_functions_are_derivatives():
    tf = indices.quarter_car().transfer
    assert sp.cancel(tf.rational("acceleration") - s * tf.rational("sprung_velocity")) == 0
    assert sp.cancel(tf.rational("unsprung_acceleration") - s * tf.rational("unsprung_velocity")) == 0
    # tire deflection x_u - x_r: its rate is v_u - v_r
    assert sp.cancel(s * tf.rational("tire") - (tf.rational("unsprung_velocity") - 1)) == 0


def test_passive_limit_removes_alpha():
    tf = indices.quarter_car().transfer
    for name in models.RESPONSES:
        assert alpha not in tf.rational(name).subs(PASSIVE).free_symbols
    # and the passive denominator is the textbook 2DOF one, from (2.1)
    d = [sp.expand(c.subs(PASSIVE)) for c in tf.denominator]
    assert d == [sp.expand(x) for x in (ks * ku, cs * ku, ks * (ms + mu) + ku * ms, cs * (ms + mu), ms * mu)]
