"""The generated quarter-car family against an independent numeric reference.

``tests/models_reference.py`` builds each model's mass-matrix equations by hand
from its elements (never importing ``derive/`` or ``models/``) and computes mean
squares by a float Lyapunov solve (SciPy), a 30-digit mpmath Lyapunov solve and
quadrature of ``|H(jw)|^2``; its ISO 2631-1 Wk is the standard's formula.  Every
number asserted here is one of those independent computations (or, for the
limit checks, another generated model); nothing is compared with earlier output
of the module under test.
"""
import math

import mpmath
import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

import models_reference as R
from generated import quarter_car, quarter_car_inerter, quarter_car_seat, quarter_car_tire_damping

MODULES = {
    "quarter_car": quarter_car,
    "quarter_car_tire_damping": quarter_car_tire_damping,
    "quarter_car_inerter": quarter_car_inerter,
    "quarter_car_seat": quarter_car_seat,
}
MODELS = list(MODULES)
SEEDS = {"quarter_car": 2101, "quarter_car_tire_damping": 2102, "quarter_car_inerter": 2103,
         "quarter_car_seat": 2104}
CAR_RESPONSES = ("acceleration", "suspension", "tire", "sprung_velocity", "unsprung_velocity",
                 "unsprung_acceleration")


def args(model, p):
    return tuple(p[k] for k in R.PARAMETERS[model])


def random_points(model, count, offset=0):
    rng = np.random.default_rng(SEEDS[model] + 1000 * offset)
    return [R.random_point(model, rng) for _ in range(count)]


def edge_points(model):
    """Three points at the edges of the box: pure skyhook without a passive part
    (coff = 0, alpha = 1) with the extra elements at their upper limits; pure
    groundhook (alpha = 0) with the extras at their lower limits; a passive car
    (coff = con)."""
    a, b, c = random_points(model, 3, offset=7)
    upper = dict(ct=1000.0, b=300.0, mp=130.0, kp=2e5, cp=4000.0)
    lower = dict(ct=0.0, b=0.0, mp=50.0, kp=2e4, cp=50.0)
    extras = [k for k in R.PARAMETERS[model] if k not in R.PARAMETERS["quarter_car"]]
    a.update(coff=0.0, alpha=1.0, **{k: upper[k] for k in extras})
    b.update(alpha=0.0, **{k: lower[k] for k in extras})
    c.update(coff=c["con"])
    return [a, b, c]


def relative_error(got, want):
    got, want = complex(got), complex(want)
    return abs(got - want) / abs(want)


def is_weighted(model, name):
    return R.RESPONSES[model][name][0] == "weighted"


# --- ISO 2631-1 Wk ------------------------------------------------------------

#: ISO 2631-1:1997 Table 3, |Wk| x 1000 at the one-third-octave band frequencies [Hz].
TABLE_3_WK = {
    0.1: 31.2, 0.125: 48.6, 0.16: 79.0, 0.2: 121, 0.25: 182, 0.315: 263, 0.4: 352, 0.5: 418,
    0.63: 459, 0.8: 477, 1: 482, 1.25: 484, 1.6: 494, 2: 531, 2.5: 631, 3.15: 804, 4: 967,
    5: 1039, 6.3: 1054, 8: 1036, 10: 988, 12.5: 902, 16: 768, 20: 636, 25: 513, 31.5: 405,
    40: 314, 50: 246, 63: 186, 80: 132,
}
#: Bands where the printed Table 3 value is not the Annex A formula rounded: the
#: formula gives 484.55 at 1.25 Hz and 768.70 at 16 Hz (Annex A parameters exact,
#: band limiting included, nominal band frequency; the exact frequencies
#: 10^(n/10) Hz are farther off).
TABLE_3_NOT_THE_FORMULA_ROUNDED = (1.25, 16)


def _printed_unit(value):
    """One unit of the last printed digit of a Table 3 entry (x 1000)."""
    return 0.1 if value < 100 else 1.0


@pytest.mark.parametrize("f", [f for f in TABLE_3_WK if f not in TABLE_3_NOT_THE_FORMULA_ROUNDED])
def test_wk_formula_reproduces_iso_2631_1_table_3_to_its_printed_digits(f):
    value = 1000 * abs(R.wk(2 * math.pi * f))
    assert abs(value - TABLE_3_WK[f]) <= 0.5 * _printed_unit(TABLE_3_WK[f]), (f, value)


@pytest.mark.parametrize("f", TABLE_3_NOT_THE_FORMULA_ROUNDED)
def test_table_3_is_within_one_printed_unit_of_the_wk_formula_where_it_is_not_its_rounding(f):
    value = 1000 * abs(R.wk(2 * math.pi * f))
    off = abs(value - TABLE_3_WK[f]) / _printed_unit(TABLE_3_WK[f])
    assert 0.5 < off < 1.0, (f, value)


def test_wk_design_md_spot_values():
    for f, value in ((0.5, 0.418), (1.0, 0.482), (6.3, 1.054)):
        assert abs(abs(R.wk(2 * math.pi * f)) - value) <= 0.0005, f


def test_reference_wk_realization_is_the_wk_formula_in_float_and_at_30_digits():
    omega = np.geomspace(1e-2, 1e5, 61)
    A, B, C, D = (np.array(x, dtype=float) for x in R.wk_state_space())
    h = np.array([C @ np.linalg.solve(1j * w * np.eye(8) - A, B) + D for w in omega])
    np.testing.assert_allclose(h, R.wk(omega), rtol=1e-13)
    with mpmath.workdps(30):
        A, B, C, D = R.wk_state_space(mpmath.mpf)
        for w in (0.7, 13.0, 90.0, 900.0):
            x = mpmath.lu_solve(mpmath.mpc(0, w) * mpmath.eye(8) - mpmath.matrix(A), mpmath.matrix(B))
            h = mpmath.fsum(C[i] * x[i] for i in range(8)) + D
            assert relative_error(complex(h), R.wk(w)) < 1e-14


@pytest.mark.parametrize("module", [quarter_car, quarter_car_seat], ids=lambda m: m.__name__)
def test_generated_wk_coefficients_have_the_frequency_response_of_the_iso_formula(module):
    num, den = module.WEIGHTINGS["ISO_2631_WK"]
    omega = np.geomspace(1e-2, 1e5, 301)
    s = 1j * omega
    h = np.polyval(np.array(num)[::-1], s) / np.polyval(np.array(den)[::-1], s)
    np.testing.assert_allclose(h, R.wk(omega), rtol=1e-13)


# --- what the modules declare -------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_generated_modules_have_the_reference_parameters_and_responses(model):
    module = MODULES[model]
    assert tuple(module.PARAMETERS) == R.PARAMETERS[model]
    assert set(module.RESPONSES) == set(R.RESPONSES[model])


# --- mean squares ---------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_mean_squares_match_lyapunov_and_quadrature_at_random_and_edge_cars(model):
    points = random_points(model, 7) + edge_points(model)
    S0 = 1.7
    columns = [np.array(c) for c in zip(*[args(model, p) for p in points])]
    got = MODULES[model].mean_square(*columns, S0=S0)  # one vectorised call
    bad = []
    for i, p in enumerate(points):
        for name in R.RESPONSES[model]:
            lyap = R.mean_square_lyapunov(model, name, p, S0=S0)
            quad = R.mean_square_quad(model, name, p, S0=S0)
            g = float(got[name][i])
            if math.isinf(lyap) or math.isinf(quad):
                if not (math.isinf(lyap) and math.isinf(quad) and g == math.inf):
                    bad.append((i, name, g, lyap, quad))
                continue
            if not (relative_error(g, lyap) < 1e-9 and relative_error(g, quad) < 1e-9):
                bad.append((i, name, g, lyap, quad))
    assert not bad, bad


@pytest.mark.parametrize("model", MODELS)
def test_mean_squares_match_30_digit_mpmath_lyapunov(model):
    points = random_points(model, 2, offset=1) + edge_points(model)[:1]
    bad = []
    for p in points:
        got = MODULES[model].mean_square(*args(model, p), S0=0.3)
        exact = R.mean_squares_mpmath(model, p, S0=0.3, dps=30)
        for name in R.RESPONSES[model]:
            g = float(got[name])
            if exact[name] == mpmath.inf:
                if g != math.inf:
                    bad.append((p, name, g, "inf"))
                continue
            with mpmath.workdps(30):
                err = float(abs(mpmath.mpf(g) - exact[name]) / exact[name])
            if err >= (1e-10 if is_weighted(model, name) else 1e-12):
                bad.append((p, name, g, err))
    assert not bad, bad


# --- limits between the models ----------------------------------------------------

def test_tire_damping_unsprung_acceleration_is_infinite_for_positive_ct_and_the_quarter_cars_at_zero():
    for p in random_points("quarter_car", 3, offset=2):
        car = args("quarter_car", p)
        for ct in (1e-300, 1e-6, 1.0, 150.0, 1000.0):
            got = quarter_car_tire_damping.mean_square(*car, ct, responses=("unsprung_acceleration",))
            assert got["unsprung_acceleration"] == math.inf, ct
            assert not R.is_finite("quarter_car_tire_damping", "unsprung_acceleration", dict(p, ct=ct))
        at_zero = quarter_car_tire_damping.mean_square(*car, 0.0)["unsprung_acceleration"]
        assert math.isfinite(at_zero)
        assert at_zero == pytest.approx(float(quarter_car.mean_square(*car)["unsprung_acceleration"]), rel=1e-12)


def test_tire_damping_model_at_zero_ct_is_the_quarter_car():
    for p in random_points("quarter_car", 4, offset=3):
        car = args("quarter_car", p)
        want = quarter_car.mean_square(*car)
        got = quarter_car_tire_damping.mean_square(*car, 0.0)
        for name in CAR_RESPONSES:
            assert float(got[name]) == pytest.approx(float(want[name]), rel=1e-12), name


def test_inerter_model_at_zero_inertance_is_the_quarter_car():
    for p in random_points("quarter_car", 4, offset=4):
        car = args("quarter_car", p)
        want = quarter_car.mean_square(*car)
        got = quarter_car_inerter.mean_square(*car, 0.0)
        for name in CAR_RESPONSES:
            assert float(got[name]) == pytest.approx(float(want[name]), rel=1e-12), name


def _first_order(d_coarse, d_fine, factor):
    """``d_fine`` is ``d_coarse / factor`` within 25 % (first-order convergence),
    or both are at rounding level."""
    if abs(d_coarse) < 1e-11 and abs(d_fine) < 1e-11:
        return True
    return 0.8 <= d_coarse / (factor * d_fine) <= 1.25 if d_fine != 0 else False


def _seat_against_quarter_car(p, body_mass):
    """Relative differences: the seat model's car responses against the quarter
    car with sprung mass ``body_mass``; its seat acceleration (weighted or not)
    against that car's sprung acceleration (weighted or not)."""
    seat = quarter_car_seat.mean_square(*args("quarter_car_seat", p))
    car = quarter_car.mean_square(*args("quarter_car", dict(p, ms=body_mass)))
    pairs = [(n, n) for n in CAR_RESPONSES]
    pairs += [("seat_acceleration", "acceleration"), ("seat_weighted_acceleration", "weighted_acceleration")]
    return {a: float(seat[a]) / float(car[b]) - 1 for a, b in pairs}, seat


def test_seat_model_tends_to_the_quarter_car_carrying_the_seat_mass_as_the_seat_stiffens():
    """kp -> inf: the seat rides with the body, so the car responses become those of
    the quarter car with sprung mass ms + mp and the seat acceleration becomes the
    body's; the differences fall as 1/kp, and the seat deflection tends to its
    quasi-static value (mp/kp) x seat acceleration."""
    for p in random_points("quarter_car_seat", 3, offset=5):
        diffs = {}
        for kp in (1e8, 1e9, 1e10):
            diffs[kp], seat = _seat_against_quarter_car(dict(p, kp=kp), p["ms"] + p["mp"])
        for name in diffs[1e10]:
            assert abs(diffs[1e10][name]) < 1e-3, (name, diffs)
            assert _first_order(diffs[1e9][name], diffs[1e10][name], 10.0), (name, diffs)
        quasi_static = (p["mp"] / 1e10) ** 2 * float(seat["seat_acceleration"])
        assert float(seat["seat_deflection"]) == pytest.approx(quasi_static, rel=1e-3)


def test_seat_model_tends_to_the_quarter_car_as_the_seat_mass_vanishes():
    """mp -> 0: a massless seat on kp, cp follows the body and loads it with nothing,
    so the car responses become the quarter car's and the seat acceleration the
    body's; the differences fall as mp."""
    for p in random_points("quarter_car_seat", 3, offset=6):
        diffs = {mp_: _seat_against_quarter_car(dict(p, mp=mp_), p["ms"])[0] for mp_ in (1e-3, 1e-4)}
        for name in diffs[1e-4]:
            assert abs(diffs[1e-4][name]) < 1e-5, (name, diffs)
            assert _first_order(diffs[1e-3][name], diffs[1e-4][name], 10.0), (name, diffs)


# --- state space, frequency response ---------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_state_space_poles_are_the_reference_model_poles(model):
    for p in random_points(model, 2, offset=8) + edge_points(model)[:1]:
        A = MODULES[model].state_space(*args(model, p))[0]
        got = np.linalg.eigvals(A)
        want = R.poles(model, p)
        assert got.shape == want.shape
        distance = np.abs(got[:, None] - want[None, :])
        rows, cols = linear_sum_assignment(distance)
        assert np.max(distance[rows, cols] / np.abs(want[cols])) < 1e-9, (got, want)


def _resolvent(A, b, c, d, w):
    """``c (j w I - A)^-1 b + d`` of float matrices, in 30-digit arithmetic (the
    float entries exactly), so that only the matrices' own rounding counts."""
    with mpmath.workdps(30):
        n = len(b)
        x = mpmath.lu_solve(mpmath.mpc(0, w) * mpmath.eye(n) - mpmath.matrix(A.tolist()),
                            mpmath.matrix(b.tolist()))
        return complex(mpmath.fsum(mpmath.mpf(float(c[i])) * x[i] for i in range(n)) + float(d))


@pytest.mark.parametrize("model", MODELS)
def test_state_space_realizes_the_reference_transfer_functions(model):
    """C (jw I - A)^-1 B + D of the generated matrices is the reference H at a few
    frequencies (weighted responses: the generated C, D are their base response's)."""
    omega = (0.4, 3.0, 9.0, 40.0, 250.0, 3000.0)
    for p in random_points(model, 2, offset=9) + edge_points(model)[:1]:
        A, B, C, D = MODULES[model].state_space(*args(model, p))
        for name, spec in R.RESPONSES[model].items():
            base = spec[1] if spec[0] == "weighted" else name
            want = R.frequency_response(model, base, np.array(omega), p)
            for w, h in zip(omega, want):
                assert relative_error(_resolvent(A, B[:, 0], C[name][0], D[name][0, 0], w), h) < 1e-10, (name, w)
        _, _, rows = R.car_state_space(model, p)
        for name, (_, d) in rows.items():  # the direct feed-throughs themselves
            assert float(D[name][0, 0]) == pytest.approx(d, rel=1e-14, abs=0.0), name


@pytest.mark.parametrize("model", MODELS)
def test_gramian_of_the_generated_state_space_gives_mean_square(model):
    """2 pi S0 C P C^T, ``A P + P A^T + B B^T = 0`` solved for the generated float
    matrices in 30-digit arithmetic (a float solve of them is itself off by 2e-9 at
    the edge point with a 1e-6 wheel-hop damping ratio), equals mean_square for
    every unweighted response without feed-through; mean_square is inf where
    the generated D is not zero."""
    for p in random_points(model, 2, offset=10) + edge_points(model)[:1]:
        A, B, C, D = MODULES[model].state_space(*args(model, p))
        got = MODULES[model].mean_square(*args(model, p), S0=2.5)
        with mpmath.workdps(30):
            P = R._lyapunov_mp([[mpmath.mpf(float(x)) for x in row] for row in A],
                               [mpmath.mpf(float(x)) for x in B[:, 0]], [A.shape[-1]])
            for name in R.RESPONSES[model]:
                if is_weighted(model, name):
                    continue
                if D[name][0, 0] != 0:
                    assert float(got[name]) == math.inf, name
                    continue
                c = [mpmath.mpf(float(x)) for x in C[name][0]]
                gramian = 2 * mpmath.pi * mpmath.mpf(2.5) * mpmath.fsum(
                    c[i] * P[i][j] * c[j] for i in range(len(c)) for j in range(len(c)))
                assert float(got[name]) == pytest.approx(float(gramian), rel=1e-9), name


@pytest.mark.parametrize("model", MODELS)
def test_frequency_response_matches_the_reference_transfer_function(model):
    omega = np.array([0.3, 2.0, 7.0, 15.0, 60.0, 300.0, 3000.0])
    for p in random_points(model, 2, offset=11) + edge_points(model)[1:2]:
        for name in R.RESPONSES[model]:
            got = MODULES[model].frequency_response(name, omega, *args(model, p))
            want = R.frequency_response(model, name, omega, p)
            err = np.abs(got - want) / np.abs(want)
            assert np.max(err) < 1e-10, (name, err)


# --- optimal passive damping ---------------------------------------------------------

def _optimisers(model):
    module = MODULES[model]
    found = [module.optimal_passive_damping]
    if hasattr(module, "optimal_passive_damping_iso"):
        found.append(module.optimal_passive_damping_iso)
    return found


@pytest.mark.parametrize("model", MODELS)
def test_optimal_passive_damping_minimises_the_reference_indices(model):
    """Every index the module optimises (comfort ``acceleration`` and road-holding
    ``tire`` among them) against minimize_scalar of the reference index over
    cs = coff = con; ``inf`` where the reference index still falls at 1e6 N s/m."""
    design = [k for k in R.PARAMETERS[model] if k not in ("coff", "con", "alpha")]
    bad, seen = [], set()
    for p in random_points(model, 2, offset=12):
        for optimiser in _optimisers(model):
            got = optimiser(*(p[k] for k in design))
            for name, cs in got.items():
                seen.add(name)
                want = R.optimal_passive_damping(model, name, p)
                if math.isinf(want) or math.isinf(float(cs)):
                    if not (math.isinf(want) and float(cs) == math.inf):
                        bad.append((p, name, float(cs), want))
                elif relative_error(float(cs), want) >= 1e-6:
                    bad.append((p, name, float(cs), want))
    assert {"acceleration", "tire"} <= seen
    assert not bad, bad


# --- the reference itself -------------------------------------------------------------

def test_reference_reproduces_the_thesis_passive_acceleration_closed_form():
    """(2.16): integral of |xs''/vr|^2 = pi (cs^2 ku + ks^2 (ms + mu)) / (cs ms^2), a
    formula printed in the thesis, not derived here: a check of the reference's
    equations of motion and of its three mean-square methods."""
    for p in random_points("quarter_car", 3, offset=13):
        cs = p["con"]
        p = dict(p, coff=cs)
        printed = math.pi * (cs**2 * p["ku"] + p["ks"] ** 2 * (p["ms"] + p["mu"])) / (cs * p["ms"] ** 2)
        assert R.mean_square_lyapunov("quarter_car", "acceleration", p) == pytest.approx(printed, rel=1e-12)
        assert R.mean_square_quad("quarter_car", "acceleration", p) == pytest.approx(printed, rel=1e-12)
        assert float(R.mean_square_mpmath("quarter_car", "acceleration", p)) == pytest.approx(printed, rel=1e-14)
