"""Issue 15, accuracy where the closed form cancels: the Hurwitz minor and the weight
numerators of (5.16) are differences of products of the denominator coefficients,
which cancel at extreme cars (``coff = 0`` with ``alpha`` in {0, 1}, mass and stiffness
ratios far from the box).  A guarded fast kernel hands such blocks to an exact twin
built from cancellation-free forms in the element values (positive terms and squares
of differences, :func:`derive.evaluation.cancellation_free`).  Numbers are checked
against the 50-digit mpmath Lyapunov solves of tests/reference.py and
tests/models_reference.py."""
import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import models_reference as MR
import reference
import thesis
from derive import evaluation, h2, kernels
from generated import quarter_car as qc
from generated import quarter_car_inerter, quarter_car_seat, quarter_car_tire_damping
from test_evaluation_schemes import run_steps

#: Unweighted responses over the wide box: the worst error measured is 5.6e-13 (what
#: is left comes from the signed spectrum coefficients, not the weights).
WIDE_TOLERANCE = 2e-12
#: Models whose Hurwitz minor has a cancellation-free form (the others keep the fast
#: form alone: the inerter's minor has negative terms that two-term squares do not
#: absorb; the seat model's degree-6 denominator goes by the Routh recursion).
EXACT_MODELS = {"quarter_car": qc, "quarter_car_tire_damping": quarter_car_tire_damping}


def relative_error(got, want):
    with mp.workdps(50):
        return float(abs(mp.mpf(float(got)) - want) / abs(want))


def test_the_ideal_skyhook_with_a_light_wheel_and_a_stiff_tire_is_exact():
    # coff = 0, alpha = 1: the old Hurwitz minor subtracted two products that agree to
    # ku/ks, and the tire's mean square was 3.8602e13 against 3.8468e13
    args = (240.0, 2.4e-2, 16000.0, 1.6e9, 0.0, 1960.0, 1.0)
    got = qc.mean_square(*args)
    assert float(got["tire"]) == pytest.approx(3.8468481434e13, rel=1e-10)
    with mp.workdps(50):
        for name in reference.RESPONSES:
            want = reference.mean_square_mpmath(name, *args, dps=50)
            assert relative_error(got[name], want) < 1e-14, name
    for name in ("acceleration", "suspension", "tire"):  # alone, without the fused kernel
        alone = qc.mean_square(*args, responses=(name,))[name]
        assert alone == got[name], name


@pytest.mark.parametrize("rk", [1e3, 1e4, 1e5])
def test_dimensionless_rms_of_the_ideal_skyhook_at_extreme_stiffness_ratios_is_exact(rk):
    rm, zeta_on = 1e-4, 0.5
    got = qc.dimensionless_rms(rm, rk, 0.0, zeta_on, 1.0)
    c = 2 * math.sqrt(rm / rk)
    with mp.workdps(50):
        for name in ("acceleration", "suspension", "tire"):
            ms = reference.mean_square_mpmath(name, 1.0, rm, rm / rk, rm, 0.0, c * zeta_on, 1.0, dps=50)
            assert relative_error(got[name], mp.sqrt(ms / mp.pi)) < 1e-14, name


def wide_point(model, rng, k):
    """A point of ``model`` with ``mu/ms`` and ``ku/ks`` log-uniform over six decades
    (1e-3 to 1e3), ``coff = 0`` at every other point, ``alpha`` cycling through 0, 1
    and a random share, and ``con`` from 1e-2 to 10 times the critical damping."""
    p = MR.random_point(model, rng)
    rm, rk = 10 ** rng.uniform(-3, 3), 10 ** rng.uniform(-3, 3)
    p["mu"], p["ku"] = p["ms"] * rm, p["ks"] * rk
    c = 2 * math.sqrt(p["ks"] * p["ms"])
    zeta_off = 0.0 if k % 2 == 0 else 10 ** rng.uniform(-3, 0)
    p["coff"], p["con"] = c * zeta_off, c * (zeta_off + 10 ** rng.uniform(-2, 1))
    p["alpha"] = (0.0, 1.0, float(rng.uniform()))[k % 3]
    return p


@pytest.mark.parametrize("model", sorted(EXACT_MODELS))
def test_mean_squares_over_six_decades_of_mass_and_stiffness_ratios_are_exact(model):
    module = EXACT_MODELS[model]
    rng = np.random.default_rng(7)
    points = [wide_point(model, rng, k) for k in range(120)]
    got = module.mean_square(*[np.array([p[n] for p in points]) for n in module.PARAMETERS])
    for i, p in enumerate(points):
        want = MR.mean_squares_mpmath(model, p, dps=40)
        for name, value in want.items():
            if "weighted" in name:
                continue  # the Routh recursion of a weighted response is not cancellation-free
            if value == mp.inf:
                assert got[name][i] == math.inf, (name, p)
            else:
                assert relative_error(got[name][i], value) < WIDE_TOLERANCE, (name, p)


@pytest.mark.parametrize("model", sorted(EXACT_MODELS))
@pytest.mark.parametrize("alpha", [0.0, 1.0])
def test_each_point_alone_matches_the_block_it_was_evaluated_in(model, alpha):
    # the exact twin re-evaluates whole blocks: a point gets the same answer alone
    module = EXACT_MODELS[model]
    rng = np.random.default_rng(11)
    points = [dict(wide_point(model, rng, 0), alpha=alpha) for _ in range(5)] + [MR.random_point(model, rng)]
    block = module.mean_square(*[np.array([p[n] for p in points]) for n in module.PARAMETERS])
    for i, p in enumerate(points):
        alone = module.mean_square(*[p[n] for n in module.PARAMETERS])
        for name, value in alone.items():
            if math.isfinite(value) and "weighted" not in name:
                assert value == pytest.approx(block[name][i], rel=2e-12, abs=0), (name, p)


def test_the_ideal_skyhook_thesis_car_is_evaluated_exactly():
    # Table 3.1 with coff = 0, alpha = 1: the minor is 1.2e-3 of its positive part
    args = (240.0, 36.0, 16000.0, 160000.0, 0.0, 2156.0, 1.0)
    got = qc.mean_square(*args)
    with mp.workdps(50):
        for name in reference.RESPONSES:
            assert relative_error(got[name], reference.mean_square_mpmath(name, *args, dps=50)) < 1e-15, name


def test_a_car_that_is_not_hurwitz_is_still_refused_by_name_through_the_exact_twin():
    coff = np.array([196.0, 0.0, 196.0])
    con = np.array([2156.0, 0.0, 2156.0])
    with pytest.raises(ValueError, match=r"Hurwitz minor Delta_3 of D_SA\(s\) must be positive.*at flat index 1"):
        qc.mean_square(240.0, 36.0, 16000.0, 160000.0, coff, con, 0.5)


def test_the_quarter_car_minor_is_positive_terms_plus_squares_of_differences():
    """Expanded in the element values, Delta_3 = d1 (d2 d3 - d1 d4) - d0 d3^2 has 49
    terms, two negative (-2 ks ku ms mu coff cgnd and -2 ks ku ms mu csky cgnd); each
    completes a square (ku ms - ks mu)^2 with two positive terms."""
    der = thesis.derivation()
    ev = der.element_values
    d = sp.symbols("d0:5", positive=True)
    delta = sp.expand(h2.hurwitz_conditions(list(d))[3])
    form = sp.expand(delta.xreplace({dk: ev.form(v) for dk, v in zip(d, der.transfer.denominator)}))
    positive, squares = evaluation.cancellation_free(form, ev.parameters)
    assert all(c > 0 for c in sp.Poly(positive, *ev.parameters).coeffs())
    ms, mu, ks, ku = (sp.Symbol(n, positive=True) for n in ("ms", "mu", "ks", "ku"))
    assert {(str(g), sp.expand((p - q) ** 2)) for _, g, p, q in squares} == {
        ("cgnd*coff", sp.expand((ku * ms - ks * mu) ** 2)), ("cgnd*csky", sp.expand((ku * ms - ks * mu) ** 2))}
    assert sp.expand(positive + sum(c * g * (p - q) ** 2 for c, g, p, q in squares) - form) == 0


def test_a_negative_term_without_two_positive_partners_has_no_cancellation_free_form():
    x, y = sp.symbols("x y", positive=True)
    assert evaluation.cancellation_free(x**2 - x * y, (x, y)) is None
    assert evaluation.cancellation_free(x**2 - 3 * x * y + y**2, (x, y)) is None  # 2 sqrt(1 * 1) < 3
    positive, squares = evaluation.cancellation_free(2 * x**2 - 2 * x * y + y**2, (x, y))
    assert sp.expand(positive + sum(c * g * (p - q) ** 2 for c, g, p, q in squares)) == 2 * x**2 - 2 * x * y + y**2


@pytest.mark.parametrize("name", ["quarter_car", "quarter_car_tire_damping"])
def test_the_exact_twin_computes_s0_times_the_integral(name):
    """The twin's steps, evaluated one by one at 50 digits at an extreme point, equal the
    fast kernel's (both are S0 I_n; tests/test_evaluation_schemes.py checks the fast one
    against the residue sum)."""
    der = thesis.derivation(thesis.model(name))
    point = wide_point(name, np.random.default_rng(3), 0)
    with mp.workdps(50):
        inputs = {k: mp.mpf(float(v)) for k, v in point.items()} | {"S0": mp.mpf("1.5")}
        for kernel in kernels.kernels(der, "D(s)"):
            assert kernel.exact is not None, kernel.name
            fast, exact = run_steps(kernel.steps, inputs, "mpmath"), run_steps(kernel.exact.steps, inputs, "mpmath")
            for rname in kernel.keys:
                if rname in fast and not (rname in der.infinite and der.infinite[rname].always):
                    assert abs(exact[rname] / fast[rname] - 1) < 1e-30, rname


def test_models_without_a_cancellation_free_minor_keep_one_kernel():
    for module in (quarter_car_inerter, quarter_car_seat):
        assert all(entry[5] is entry[0] for entry in module._KERNELS), module.__name__
    for module in EXACT_MODELS.values():
        assert all(entry[5] is not entry[0] for entry in module._KERNELS), module.__name__


# --- optimal_alpha near alpha = 1 -----------------------------------------------------


def lyapunov_minimiser(name, car, start):
    """The alpha minimising the 50-digit Lyapunov index near ``start``: the vertex of a
    parabola through three points, twice (steps 1e-6, then 1e-9; the index is smooth, so
    the second vertex is exact to far below a float's resolution)."""
    x = mp.mpf(start)
    with mp.workdps(50):
        for h in (1e-6, 1e-9):
            xs = [float(x) - h, float(x), float(x) + h]
            f0, f1, f2 = (reference.mean_square_mpmath(name, *car, a, dps=50) for a in xs)
            x0, x1, x2 = (mp.mpf(a) for a in xs)
            num = (x1 - x0) ** 2 * (f1 - f2) - (x1 - x2) ** 2 * (f1 - f0)
            den = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0)
            x = x1 - num / (2 * den)
    return x


#: Cars whose tire optimum lies just below alpha = 1, where the stationarity polynomial
#: in alpha loses digits (the first: a root at 0.99996706 moved by 1.8e-7 with
#: coefficients exact to 4e-16); heavy and light wheels, soft and stiff tires, coff = 0.
NEAR_ONE = [
    (445.4867753610349, 0.868894338035683, 26523.68067013435, 3190.7533012337276, 10.397789011107898, 60282.81205684323),
]


def near_one_cars():
    rng = np.random.default_rng(2)
    n = 3000
    ms = rng.uniform(200, 600, n)
    mu, ks = ms * 10 ** rng.uniform(-3, 3, n), ms * rng.uniform(5, 12, n) ** 2
    ku = ks * 10 ** rng.uniform(-3, 3, n)
    c = 2 * np.sqrt(ks * ms)
    zeta_off = np.where(rng.uniform(size=n) < 0.5, 0.0, 10 ** rng.uniform(-3, 0, n))
    zeta_on = zeta_off + 10 ** rng.uniform(-2, 1, n)
    cars = np.array([ms, mu, ks, ku, zeta_off * c, zeta_on * c]).T
    got = qc.optimal_alpha(*cars.T)["tire"]
    chosen = cars[(got > 0.999) & (got < 1)]
    return [tuple(map(float, car)) for car in chosen[:: max(1, len(chosen) // 6)]]


def test_the_tire_optimum_just_below_alpha_one_is_exact():
    cars = NEAR_ONE + near_one_cars()
    assert len(cars) >= 5
    got = qc.optimal_alpha(*np.array(cars).T)["tire"]
    for car, alpha in zip(cars, got):
        want = lyapunov_minimiser("tire", car, alpha)
        assert abs(float(alpha) - want) < 1e-12, (car, float(alpha), float(want))
