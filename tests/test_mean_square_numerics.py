"""Generated evaluators against independent numerics (tests/reference.py builds the
car in absolute coordinates and never touches derive/ or the closed forms)."""
import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference
from generated import quarter_car as qc

CONFIGS = reference.configurations()


def car_args(p):
    return tuple(p[k] for k in ("ms", "mu", "ks", "ku", "coff", "con", "alpha"))


@pytest.mark.parametrize("config", sorted(CONFIGS))
def test_mean_squares_match_lyapunov_and_quadrature_at_section_3_3_configurations(config):
    args = car_args(CONFIGS[config])
    got = qc.mean_square(*args, S0=2.5)
    for name in reference.RESPONSES:
        lyap = reference.mean_square_lyapunov(name, *args, S0=2.5)
        quad = reference.mean_square_quad(name, *args, S0=2.5)
        assert float(got[name]) == pytest.approx(lyap, rel=1e-9), name
        assert float(got[name]) == pytest.approx(quad, rel=1e-9), name


@st.composite
def cars(draw):
    seed = draw(st.integers(0, 2**32 - 1))
    return reference.random_car(np.random.default_rng(seed))


@settings(max_examples=40, deadline=None)
@given(cars())
def test_mean_squares_match_lyapunov_at_random_realistic_cars(p):
    args = car_args(p)
    got = qc.mean_square(*args)
    for name in reference.RESPONSES:
        assert float(got[name]) == pytest.approx(reference.mean_square_lyapunov(name, *args), rel=1e-9), name


def test_vectorised_call_equals_pointwise_calls():
    rng = np.random.default_rng(11)
    cars_ = [reference.random_car(rng) for _ in range(40)]
    columns = [np.array([c[k] for c in cars_]) for k in ("ms", "mu", "ks", "ku", "coff", "con", "alpha")]
    together = qc.mean_square(*columns)
    for i, c in enumerate(cars_):
        alone = qc.mean_square(*car_args(c))
        for name in reference.RESPONSES:
            assert together[name][i] == float(alone[name])


def test_blocks_do_not_change_results():
    """More points than one evaluation block (the kernel runs blockwise)."""
    rng = np.random.default_rng(12)
    n = 40000
    ms = rng.uniform(200, 600, n)
    alpha = rng.uniform(0, 1, n)
    out = qc.mean_square(ms, 0.15 * ms, 60 * ms, 600 * ms, 0.1 * ms, 2 * ms, alpha)
    # both sides of a block boundary, and the last, partial block
    for i in (0, qc._BLOCK - 1, qc._BLOCK, 33333, n - 1):
        single = qc.mean_square(ms[i], 0.15 * ms[i], 60 * ms[i], 600 * ms[i], 0.1 * ms[i], 2 * ms[i], alpha[i])
        for name in reference.RESPONSES:
            assert out[name][i] == float(single[name]), (i, name)


def test_frequency_response_matches_the_state_space_resolvent():
    omega = np.geomspace(0.1, 500, 40)
    for config in ("passive-B", "hybrid-A", "skyhook-C", "groundhook-B"):
        args = car_args(CONFIGS[config])
        for name in reference.RESPONSES:
            np.testing.assert_allclose(
                qc.frequency_response(name, omega, *args),
                reference.frequency_response(name, omega, *args),
                rtol=1e-11,
            )


@pytest.mark.parametrize("config", ["passive-A", "passive-B", "hybrid-B", "skyhook-C", "groundhook-A"])
def test_dimensionless_rms_is_3_20_to_3_22_of_the_dimensional_car(config):
    p = CONFIGS[config]
    args = car_args(p)
    wu = math.sqrt(p["ku"] / p["mu"])
    c = 2 * math.sqrt(p["ks"] * p["ms"])
    got = qc.dimensionless_rms(p["mu"] / p["ms"], p["ku"] / p["ks"], p["coff"] / c, p["con"] / c, p["alpha"])
    for name, power in (("acceleration", -3), ("suspension", 1), ("tire", 1)):
        exact = math.sqrt(reference.mean_square_lyapunov(name, *args) * wu**power / math.pi)
        assert float(got[name]) == pytest.approx(exact, rel=1e-10), name


# --- high precision -----------------------------------------------------------

def box_points(count, seed=2026):
    """The realistic box of section 3.3: rm 0.1-0.25, rk 5-20, zeta 0.01-2.2, alpha 0-1,
    including its corners."""
    rng = np.random.default_rng(seed)
    points = []
    corners = [(rm, rk, z1, z2, a) for rm in (0.1, 0.25) for rk in (5, 20)
               for z1, z2 in ((0.01, 0.01), (0.01, 2.2), (2.2, 2.2)) for a in (0, 1)]
    for rm, rk, z1, z2, a in corners:
        points.append((300.0, rm, rk, z1, z2, a))
    for _ in range(count):
        z = np.sort(rng.uniform(0.01, 2.2, 2))
        points.append((rng.uniform(150, 700), rng.uniform(0.1, 0.25), rng.uniform(5, 20), z[0], z[1], rng.uniform(0, 1)))
    cars_ = []
    for ms, rm, rk, z1, z2, a in points:
        ks = ms * 8.0**2
        c = 2 * math.sqrt(ks * ms)
        cars_.append((ms, rm * ms, ks, rk * ks, z1 * c, z2 * c, a))
    return cars_


def test_float_evaluators_stay_within_1e_12_of_40_digit_references_across_the_box(record_property):
    cars_ = box_points(40)
    columns = [np.array(c) for c in zip(*cars_)]
    got = qc.mean_square(*columns)
    worst, where = 0.0, None
    for i, car in enumerate(cars_):
        for name in reference.RESPONSES:
            with mp.workdps(40):
                exact = reference.mean_square_mpmath(name, *car, dps=40)
                err = float(abs(mp.mpf(float(got[name][i])) - exact) / exact)
            if err > worst:
                worst, where = err, (name, car)
    record_property("worst_relative_error", worst)
    print(f"\nworst mpmath relative error of mean_square over the box: {worst:.3g} ({where[0]})")
    assert worst < 1e-12


def test_dimensionless_rms_within_1e_12_of_40_digit_references():
    cars_ = box_points(15, seed=7)
    worst = 0.0
    for car in cars_:
        ms, mu, ks, ku, coff, con, a = car
        c = 2 * math.sqrt(ks * ms)
        got = qc.dimensionless_rms(mu / ms, ku / ks, coff / c, con / c, a)
        with mp.workdps(40):
            wu = mp.sqrt(mp.mpf(ku) / mp.mpf(mu))
            for name, power in (("acceleration", -3), ("suspension", 1), ("tire", 1)):
                exact = mp.sqrt(reference.mean_square_mpmath(name, *car, dps=40) * wu**power / mp.pi)
                worst = max(worst, float(abs(mp.mpf(float(got[name])) - exact) / exact))
    print(f"\nworst mpmath relative error of dimensionless_rms: {worst:.3g}")
    assert worst < 1e-12


def test_transfer_coefficients_are_within_1e_14_of_exact_rational_arithmetic():
    """The emitted coefficients against (3.8)-(3.10) as printed, evaluated exactly in
    rationals at random cars (floats are exact binary rationals)."""
    import sympy as sp

    from derive.transfer import s
    from models.printed import quarter_car as printed
    from models.printed.quarter_car import alpha, coff, con, ks, ku, ms, mu

    exact_tf = printed.transfer_functions_3_8_to_3_10()
    rng = np.random.default_rng(21)
    worst = 0.0
    for _ in range(10):
        p = reference.random_car(rng)
        values = {sym: sp.Rational(p[name]) for sym, name in
                  ((ms, "ms"), (mu, "mu"), (ks, "ks"), (ku, "ku"), (coff, "coff"), (con, "con"), (alpha, "alpha"))}
        got = qc.transfer_coefficients(*car_args(p))
        den = [sp.Rational(float(c)) for c in got["denominator"]]
        for name, expr in exact_tf.items():
            num_exact, den_exact = sp.fraction(sp.together(expr.subs(values)))
            scale = sp.Poly(den_exact, s).LC() / den[-1]  # printed and emitted share d4 = ms mu
            for k, c in enumerate(sp.Poly(num_exact, s).all_coeffs()[::-1]):
                emitted = float(got[name][k])
                exact = float(c / scale)
                if exact != 0:
                    worst = max(worst, abs(emitted - exact) / abs(exact))
            for k, c in enumerate(sp.Poly(den_exact, s).all_coeffs()[::-1]):
                worst = max(worst, abs(float(den[k]) - float(c / scale)) / abs(float(c / scale)))
    assert worst < 1e-14
