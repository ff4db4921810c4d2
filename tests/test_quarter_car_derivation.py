"""The derived quarter-car model equals what the thesis printed, (3.6) to (3.10)."""
import sympy as sp

import thesis
from derive import network
from derive.transfer import s
from models.printed import quarter_car as printed
from models.printed.quarter_car import PASSIVE, alpha, coff, con, cs, ks, ku, ms, mu

RESPONSES = ("acceleration", "suspension", "tire", "sprung_velocity", "unsprung_velocity", "unsprung_acceleration")


def test_force_balances_are_5_19_and_5_20():
    net = network.build(thesis.QUARTER_CAR)
    eom = network.equations_of_motion(net)
    x2, x1 = net.q  # sprung, unsprung heights (thesis (5.19)-(5.20) names)
    v2, v1 = net.qdot
    (xin,) = net.r
    assert eom.M == sp.diag(ms, mu)
    # (5.19): Ms x2'' + alpha (Con - Coff) x2' + Coff (x2' - x1') + Ks (x2 - x1) = 0
    assert sp.expand(eom.F[0] + alpha * (con - coff) * v2 + coff * (v2 - v1) + ks * (x2 - x1)) == 0
    # (5.20): Mu x1'' + (1-alpha)(Con-Coff) x1' + Coff (x1' - x2') + Ks (x1 - x2) + Ku (x1 - xin) = 0
    assert sp.expand(eom.F[1] + (1 - alpha) * (con - coff) * v1 + coff * (v1 - v2) + ks * (x1 - x2) + ku * (x1 - xin)) == 0


def test_state_space_is_3_6_as_printed():
    ss = thesis.derivation().state_space
    A, B = printed.state_space_3_6()
    assert sp.simplify(ss.A - A) == sp.zeros(4, 4)
    assert ss.B == B
    assert ss.L == sp.zeros(4, 1)  # no road displacement enters (3.6)


def test_transfer_functions_are_3_8_to_3_10_as_printed():
    tf = thesis.derivation().transfer
    for name, expr in printed.transfer_functions_3_8_to_3_10().items():
        assert sp.cancel(tf.rational(name) - expr) == 0, name


def test_denominator_is_d_sa_coefficient_by_coefficient():
    tf = thesis.derivation().transfer
    assert [sp.expand(a - b) for a, b in zip(tf.denominator, printed.d_sa())] == [0] * 5


def test_transfer_functions_from_the_impedance_form_equal_the_resolvent_of_the_state_space():
    """Two derivations: the transfer functions come from Z(s) = M s^2 + C s + K, the
    state space from the force balances in the thesis's states."""
    der = thesis.derivation()
    ss, tf = der.state_space, der.transfer
    resolvent = (s * sp.eye(4) - ss.A).inv()
    for name in RESPONSES:
        direct = (ss.C[name] * resolvent * ss.B)[0, 0] + ss.D[name][0, 0]
        assert sp.cancel(direct - tf.rational(name)) == 0, name


def test_velocity_and_acceleration_transfer_functions_are_derivatives():
    tf = thesis.derivation().transfer
    assert sp.cancel(tf.rational("acceleration") - s * tf.rational("sprung_velocity")) == 0
    assert sp.cancel(tf.rational("unsprung_acceleration") - s * tf.rational("unsprung_velocity")) == 0
    # tire deflection x_u - x_r: its rate is v_u - v_r
    assert sp.cancel(s * tf.rational("tire") - (tf.rational("unsprung_velocity") - 1)) == 0


def test_passive_limit_removes_alpha():
    tf = thesis.derivation().transfer
    for name in RESPONSES:
        assert alpha not in tf.rational(name).subs(PASSIVE).free_symbols
    # and the passive denominator is the textbook 2DOF one, from (2.1)
    d = [sp.expand(c.subs(PASSIVE)) for c in tf.denominator]
    assert d == [sp.expand(x) for x in (ks * ku, cs * ku, ks * (ms + mu) + ku * ms, cs * (ms + mu), ms * mu)]


def test_weighted_acceleration_is_the_sprung_acceleration_through_iso_2631_wk():
    der = thesis.derivation()
    assert der.weighted["weighted_acceleration"].name == "ISO_2631_WK"
    assert der.transfer.numerators["weighted_acceleration", "road"] == der.transfer.numerators["acceleration", "road"]
