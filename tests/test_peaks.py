"""Peak transmissibility and mixed H2/H-infinity damping (thesis 5.3.3, 6.2): every claim
of generated/peaks.py and studies/peaks.py against an independent computation.

Independent references: dense frequency sweeps of the absolute-coordinate model of
``tests/reference.py`` refined by golden section to full double precision,
python-control's H-infinity norm, the thesis's printed transfer functions (3.8)-(3.10)
and (2.16), and brute force over fine damping grids.
"""
import doctest
import math
import re
import shutil
import subprocess
import warnings
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from sympy.parsing.latex import parse_latex

import reference
from latex_reading import explicit_products, formula_lines
from generated import peaks as gp

ROOT = Path(__file__).resolve().parent.parent
LATEX = ROOT / "generated" / "latex"
FRAGMENT = LATEX / "quarter_car_peaks.tex"
TABLE_5_1 = tuple(reference.table_3_1().values())
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0


# ----------------------------------------------------------------------------
# Independent peak: dense sweep of the reference state space, golden-section refinement
# ----------------------------------------------------------------------------
class Sweep:
    """|H_y(jw)| of one car from ``reference.state_space``, one resolvent per frequency."""

    def __init__(self, car):
        self.A, self.B, self.outputs = reference.state_space(*car)

    def gain(self, name, omega):
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        x = np.linalg.solve(1j * w[:, None, None] * np.eye(4) - self.A, np.broadcast_to(self.B.astype(complex), (w.size, 4))[:, :, None])
        row, d = self.outputs[name]
        return np.abs(x[:, :, 0] @ row + d)

    def grid(self):
        """4000 log-spaced frequencies, w = 0, and points across every resonance."""
        poles = np.linalg.eigvals(self.A)
        extra = [abs(p.imag) + abs(p.real) * np.linspace(-4, 4, 17) for p in poles]
        grid = np.concatenate([[0.0], np.geomspace(1e-2, 1e4, 4000), *extra, np.abs(poles)])
        return np.unique(grid[grid >= 0])

    def peak(self, name):
        """(max |H|, its w): every local maximum of the grid refined by golden section
        until the bracket is a few ulps wide."""
        w = self.grid()
        h = self.gain(name, w)
        best = (h[0], 0.0)
        for i in np.flatnonzero((h[1:-1] >= h[:-2]) & (h[1:-1] >= h[2:])) + 1:
            a, b = w[i - 1], w[i + 1]
            c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
            fc, fd = self.gain(name, c)[0], self.gain(name, d)[0]
            while b - a > 4e-16 * b:
                if fc > fd:
                    b, d, fd = d, c, fc
                    c = b - GOLDEN * (b - a)
                    fc = self.gain(name, c)[0]
                else:
                    a, c, fc = c, d, fd
                    d = a + GOLDEN * (b - a)
                    fd = self.gain(name, d)[0]
            value, where = max((fc, c), (fd, d))
            best = max(best, (value, where))
        return best


def configurations():
    """Section 3.3's cars, sharp skyhook wheel hop, no damper between the masses,
    a locked passive car, and random cars."""
    cars = {k: tuple(v.values()) for k, v in reference.configurations().items()}
    cars.update({
        "skyhook-sharp": TABLE_5_1 + (5.0, 2156.0, 1.0),
        "skyhook-sharpest": TABLE_5_1 + (0.5, 3000.0, 1.0),
        "hybrid-coff-0": TABLE_5_1 + (0.0, 2156.0, 0.5),
        "groundhook-coff-0": TABLE_5_1 + (0.0, 1000.0, 0.0),
        "passive-comfort": TABLE_5_1 + (664.53, 664.53, 0.5),
        "passive-stiff": TABLE_5_1 + (30000.0, 30000.0, 0.5),
    })
    rng = np.random.default_rng(2026)
    for k in range(6):
        cars[f"random-{k}"] = tuple(reference.random_car(rng).values())
    return cars


CONFIGURATIONS = configurations()


@pytest.mark.parametrize("label", sorted(CONFIGURATIONS))
def test_peak_gain_matches_dense_sweep_with_local_refinement(label):
    car = CONFIGURATIONS[label]
    sweep = Sweep(car)
    for name in gp.RESPONSES:
        peak, omega = gp.peak_gain(name, *car)
        expected, where = sweep.peak(name)
        assert float(peak) == pytest.approx(expected, rel=1e-9), name
        # the returned frequency is where the peak is attained
        assert sweep.gain(name, float(omega))[0] == pytest.approx(float(peak), rel=1e-12), name
        assert float(omega) == pytest.approx(where, rel=1e-5, abs=1e-9), name


def test_sharp_skyhook_wheel_hop_peak_is_resolved():
    """Skyhook with 0.5 N*s/m between the masses: a wheel-hop damping ratio near 1e-4,
    a peak about 2000 1/s wide 0.01 rad/s; a 4000-point sweep alone misses most of it."""
    car = CONFIGURATIONS["skyhook-sharpest"]
    peak, omega = gp.peak_gain("acceleration", *car)
    plain = Sweep(car).gain("acceleration", np.geomspace(1e-2, 1e4, 4000)).max()
    assert float(peak) > 1.5 * plain
    assert float(peak) == pytest.approx(Sweep(car).peak("acceleration")[0], rel=1e-9)


def control_norm(car, name):
    import control

    A, B, outputs = reference.state_space(*car)
    row, d = outputs[name]
    system = control.ss(A, B[:, None], row[None, :], np.atleast_2d(d))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return control.system_norm(system, p="inf", tol=1e-11, print_warning=False)


@pytest.mark.parametrize("label", ["passive-B", "hybrid-A", "skyhook-C", "groundhook-B", "random-0", "random-3"])
def test_peak_gain_matches_python_control_hinf_norm(label):
    car = CONFIGURATIONS[label]
    for name in ("acceleration", "suspension", "tire"):
        assert float(gp.peak_gain(name, *car)[0]) == pytest.approx(control_norm(car, name), rel=1e-9), name


def test_peak_gain_broadcasts_like_numpy():
    rng = np.random.default_rng(7)
    cars = [reference.random_car(rng) for _ in range(12)]
    cols = {k: np.array([c[k] for c in cars]).reshape(3, 4) for k in cars[0]}
    peak, omega = gp.peak_gain("tire", **cols)
    assert peak.shape == omega.shape == (3, 4)
    for i, car in enumerate(cars):
        p, w = gp.peak_gain("tire", **car)
        assert peak.ravel()[i] == p and omega.ravel()[i] == w
    # scalars and a frequency-free sweep over damping broadcast together
    cs = np.linspace(500.0, 3000.0, 7)
    assert gp.peak_gain("acceleration", *TABLE_5_1, cs, cs, 0.5)[0].shape == (7,)


def random_cars(count, seed):
    """``count`` realistic cars of ``reference.random_car`` as parameter columns."""
    rng = np.random.default_rng(seed)
    cars = [reference.random_car(rng) for _ in range(count)]
    return {k: np.array([c[k] for c in cars]) for k in cars[0]}


def test_peak_gains_returns_for_each_response_exactly_what_peak_gain_returns():
    cols = random_cars(600, 11)
    every = gp.peak_gains(**cols)
    assert tuple(every) == gp.RESPONSES
    for name in gp.RESPONSES:
        peak, omega = gp.peak_gain(name, **cols)
        assert np.array_equal(every[name][0], peak) and np.array_equal(every[name][1], omega), name
    # a chosen subset, in the order asked, a repeated name once; shapes broadcast
    some = gp.peak_gains(**{k: v.reshape(3, 200) for k, v in cols.items()}, responses=("tire", "acceleration", "tire"))
    assert tuple(some) == ("tire", "acceleration")
    assert some["tire"][0].shape == (3, 200) and np.array_equal(some["tire"][0].ravel(), every["tire"][0])
    assert gp.peak_gains(**cols, responses=()) == {}


def test_peak_gains_refuses_a_bare_name_and_names_an_unknown_response():
    car = dict(zip(["ms", "mu", "ks", "ku", "coff", "con", "alpha"], TABLE_5_1 + (664.53, 664.53, 0.5)))
    with pytest.raises(TypeError, match="^responses must be a sequence of response names"):
        gp.peak_gains(**car, responses="tire")
    with pytest.raises(ValueError, match="unknown response 'heave'"):
        gp.peak_gains(**car, responses=("tire", "heave"))


def companion_peak(name, car):
    """max |H| over w = 0 and every positive root of the stationarity polynomial, the
    roots from its companion-matrix eigenvalues (numpy.roots) and |H| from the reference
    state space: a different root finder and a different |H| from peak_gain's."""
    r = [float(c) for c in gp.stationarity_coefficients(name, *car)]
    roots = np.roots(r[::-1])
    x = roots.real[(np.abs(roots.imag) <= 1e-6 * np.abs(roots)) & (roots.real > 0)]
    w = np.concatenate([[0.0], np.sqrt(x)])
    return float(np.max(np.abs(reference.frequency_response(name, w, *car))))


def test_peaks_of_random_cars_match_the_companion_eigenvalues_of_the_stationarity_polynomial():
    # 400 cars: about a fifth of them have more sign changes in their coefficients than on
    # the grid, so that Descartes's rule on the grid's intervals decides them (and about
    # one in a hundred the exact path)
    cols = random_cars(400, 2027)
    names = ("acceleration", "suspension", "tire")
    peaks = gp.peak_gains(**cols, responses=names)
    for i in range(400):
        car = tuple(float(v[i]) for v in cols.values())
        for name in names:
            assert float(peaks[name][0][i]) == pytest.approx(companion_peak(name, car), rel=1e-12), (name, car)


def test_descartes_on_the_grid_intervals_proves_only_cars_whose_roots_the_grid_brackets():
    """Every car the interval certificate proves has, by exact Rolle isolation, exactly
    one positive root in each cell where the grid changes sign and none elsewhere; and
    the certificate decides most of the cars that Descartes's rule on the whole axis
    leaves in doubt (it is what keeps them off the exact path)."""
    cols = random_cars(3000, 99)
    doubtful = proven = 0
    for name in ("acceleration", "suspension", "tire"):
        r = gp.stationarity_coefficients(name, *cols.values())
        d, _ = gp._coefficients(*cols.values())
        x0 = (d[0] / d[-1]) ** (2.0 / (len(d) - 1))
        c = gp._scaled(r, x0)
        values = gp._POWERS[:, : c.shape[0]] @ c
        negative = values < 0
        change = negative[1:] != negative[:-1]
        doubt = np.flatnonzero(np.count_nonzero(change, axis=0) != gp._descartes(c))
        certified = doubt[gp._certified(c[:, doubt], change[:, doubt], negative[:, doubt])]
        doubtful, proven = doubtful + doubt.size, proven + certified.size
        roots = gp._positive_roots(c[:, certified].T)
        for k, car in enumerate(certified):
            t = np.sort(roots[k][~np.isnan(roots[k])])
            cells = np.searchsorted(gp._GRID, t) - 1
            assert np.array_equal(cells, np.flatnonzero(change[:, car])), (name, car, t)
    assert doubtful > 300 and proven > 0.8 * doubtful


# ----------------------------------------------------------------------------
# The stationarity polynomial
# ----------------------------------------------------------------------------
def test_stationarity_degrees_are_numerator_degree_plus_three():
    # numerator degrees in s of (3.8)-(3.10) as printed: 2, 1, 3
    assert gp.STATIONARITY_DEGREES == {
        "acceleration": 5, "suspension": 4, "tire": 6,
        "sprung_velocity": 4, "unsprung_velocity": 5, "unsprung_acceleration": 6,
    }


@pytest.mark.parametrize("name", ["acceleration", "suspension", "tire"])
def test_stationarity_polynomial_is_the_derivative_of_the_printed_transmissibility(name):
    """Exact rational arithmetic at a semiactive car: with P, Q the squared magnitudes of
    the numerator and of D_SA as printed in (3.8)-(3.10), P' Q - P Q' (which is
    Q^2 d|H|^2/dx) is the derived closed form R(x), coefficient by coefficient."""
    import thesis
    from derive import peaks as derived
    from derive.transfer import s
    from models.printed import quarter_car as printed

    CAR = [p.symbol for p in printed.MODEL.parameters]

    x, w = sp.Symbol("x", positive=True), sp.Symbol("w", positive=True)
    values = dict(zip(CAR, [sp.Integer(v) for v in (240, 36, 16000, 160000, 213, 1987)] + [sp.Rational(3, 7)]))
    num, den = sp.fraction(sp.together(printed.transfer_functions_3_8_to_3_10()[name].subs(values)))

    def squared(poly):
        return sp.expand(sp.expand(poly.subs(s, sp.I * w) * poly.subs(s, -sp.I * w)).subs(w, sp.sqrt(x)))

    P, Q = squared(num), squared(den)
    printed_R = sp.Poly(sp.diff(P, x) * Q - P * sp.diff(Q, x), x)
    derived_R = sp.Poly(sum(c.subs(values) * x**k for k, c in enumerate(derived.derivation(thesis.derivation()).closed_forms[name])), x)
    # sp.together may scale the printed numerator and denominator by one constant c,
    # which scales P' Q - P Q' by c^4
    ratio = sp.cancel(printed_R.as_expr() / derived_R.as_expr())
    assert ratio.is_Rational and ratio > 0 and sp.root(ratio, 4).is_Rational, ratio


def test_stationarity_polynomial_has_the_sign_of_the_slope():
    rng = np.random.default_rng(11)
    for _ in range(4):
        car = tuple(reference.random_car(rng).values())
        sweep = Sweep(car)
        for name in gp.RESPONSES:
            r = [float(c) for c in gp.stationarity_coefficients(name, *car)]
            for w in (2.0, 7.0, 15.0, 40.0, 90.0, 300.0):
                h = 1e-6 * w
                slope = sweep.gain(name, w + h)[0] ** 2 - sweep.gain(name, w - h)[0] ** 2
                value = sum(c * (w * w) ** k for k, c in enumerate(r))
                if abs(slope) > 1e-9 * sweep.gain(name, w)[0] ** 2:
                    assert np.sign(value) == np.sign(slope), (name, w)


# ----------------------------------------------------------------------------
# Bad input
# ----------------------------------------------------------------------------
GOOD = dict(ms=240.0, mu=36.0, ks=16000.0, ku=160000.0, coff=196.0, con=2156.0, alpha=0.5)


@pytest.mark.parametrize("changes, message", [
    ({"ms": 0.0}, "^ms must be positive"),
    ({"ku": -1.0}, "^ku must be positive"),
    ({"coff": -1.0}, "^coff must not be negative"),
    ({"alpha": 1.5}, "^alpha must lie in"),
    ({"coff": 500.0, "con": 400.0}, "con < coff"),
    ({"mu": float("nan")}, "^mu is NaN"),
    ({"ks": np.inf}, "^ks is infinite"),
    ({"coff": 0.0, "con": 0.0}, "Hurwitz.*peak transmissibility is infinite"),
])
def test_bad_input_is_refused_by_name(changes, message):
    with pytest.raises(ValueError, match=message):
        gp.peak_gain("acceleration", **{**GOOD, **changes})


def test_unknown_response_is_refused():
    with pytest.raises(ValueError, match="unknown response 'heave'"):
        gp.peak_gain("heave", **GOOD)
    with pytest.raises(ValueError, match="unknown response"):
        gp.stationarity_coefficients("heave", **GOOD)


def test_bad_element_of_an_array_is_located():
    ms = np.full(20000, 240.0)
    ms[17321] = -3.0
    with pytest.raises(ValueError, match="ms must be positive; got -3.0 at flat index 17321"):
        gp.peak_gain("tire", **{**GOOD, "ms": ms})


@pytest.mark.parametrize("limit", [0.0, -1.0, float("nan")])
def test_mixed_rejects_a_bad_peak_limit(limit):
    with pytest.raises(ValueError, match="^peak_limit"):
        gp.mixed_h2_hinf_damping(*TABLE_5_1, limit)


# ----------------------------------------------------------------------------
# Mixed H2/H-infinity passive damping
# ----------------------------------------------------------------------------
def passive_comfort(ms, mu, ks, ku, cs):
    """(2.16) as printed."""
    return np.pi * (cs**2 * ku + ks**2 * (ms + mu)) / (cs * ms**2)


def passive_peaks(car, cs, omega=np.geomspace(1.0, 300.0, 3000)):
    """Sampled max |H_acc| of the passive car, (3.8) as printed, for each cs."""
    ms, mu, ks, ku = car
    c = np.asarray(cs, dtype=float)[:, None]
    s = 1j * omega[None, :]
    D = ms * mu * s**4 + c * (ms + mu) * s**3 + (ks * (ms + mu) + ku * ms) * s**2 + ku * c * s + ks * ku
    return np.max(np.abs(s * ku * (ks + c * s) / D), axis=1)


def road_holding_cs(ms, mu, ks, ku):
    """Table 5.2 as printed."""
    return math.sqrt((ku**2 * ms**2 * mu - 2 * ks * ku * ms * mu * (ms + mu) + ks**2 * (ms + mu) ** 3) / (ku * (ms + mu) ** 2))


def limit_for(car, factor):
    c = road_holding_cs(*car)
    return factor * Sweep(car + (c, c, 0.5)).peak("acceleration")[0]


CARS = {"table-5.1": TABLE_5_1, "random": tuple(list(reference.random_car(np.random.default_rng(3)).values())[:4])}


@pytest.mark.parametrize("car_name, factor", [("table-5.1", 1.05), ("table-5.1", 1.2), ("table-5.1", 1.5), ("random", 1.1)])
def test_mixed_optimum_matches_brute_force_over_a_fine_cs_grid(car_name, factor):
    car = CARS[car_name]
    limit = limit_for(car, factor)
    c_star = car[2] * math.sqrt((car[0] + car[1]) / car[3])
    grid = c_star * np.geomspace(0.5, 10.0, 3001)  # 0.1% apart
    feasible = passive_peaks(car, grid) <= limit
    J = np.where(feasible, passive_comfort(*car, grid), np.inf)
    brute = grid[np.argmin(J)]
    best = gp.mixed_h2_hinf_damping(*car, limit)
    assert bool(best["active"])
    assert float(best["cs"]) == pytest.approx(brute, rel=2e-3)
    assert float(best["comfort"]) <= J.min() * (1 + 1e-12)
    assert float(best["comfort"]) == pytest.approx(passive_comfort(*car, float(best["cs"])), rel=1e-13)
    assert float(best["cs_comfort"]) == pytest.approx(c_star, rel=1e-14)


@pytest.mark.parametrize("factor", [1.05, 1.2, 2.0])
def test_mixed_optimum_is_exact_on_the_constraint_boundary(factor):
    limit = limit_for(TABLE_5_1, factor)
    best = gp.mixed_h2_hinf_damping(*TABLE_5_1, limit)
    cs = float(best["cs"])
    assert Sweep(TABLE_5_1 + (cs, cs, 0.5)).peak("acceleration")[0] == pytest.approx(limit, rel=1e-10)
    nearer = cs - 1e-6 * (cs - float(best["cs_comfort"]))
    assert Sweep(TABLE_5_1 + (nearer, nearer, 0.5)).peak("acceleration")[0] > limit
    assert float(best["peak"]) <= limit
    assert reference.mean_square_lyapunov("acceleration", *TABLE_5_1, cs, cs, 0.5) == pytest.approx(
        float(best["comfort"]), rel=1e-10)


def test_table_5_1_mixed_optimum_at_20_percent_above_the_road_holding_peak():
    """The figure of the closing note: cs = 1351.29 N*s/m, zeta_s = 0.345, 26% more
    comfort index than the unconstrained optimum (which peaks 2.1x higher)."""
    limit = limit_for(TABLE_5_1, 1.2)
    assert limit == pytest.approx(16.03876, rel=1e-6)
    best = gp.mixed_h2_hinf_damping(*TABLE_5_1, limit)
    assert float(best["cs"]) == pytest.approx(1351.294, rel=1e-6)
    assert float(best["cs"]) / (2 * math.sqrt(16000.0 * 240.0)) == pytest.approx(0.3448, abs=1e-4)
    j_star = passive_comfort(*TABLE_5_1, float(best["cs_comfort"]))
    assert float(best["comfort"]) / j_star == pytest.approx(1.2626, abs=1e-4)


def test_limit_above_the_comfort_optimum_peak_returns_the_comfort_optimum():
    c_star = 664.5299090334461  # Table 5.2: 664.53
    limit = 1.001 * Sweep(TABLE_5_1 + (c_star, c_star, 0.5)).peak("acceleration")[0]
    best = gp.mixed_h2_hinf_damping(*TABLE_5_1, [limit, 10 * limit])
    assert not np.any(best["active"])
    assert np.allclose(best["cs"], c_star, rtol=1e-14)


def test_unattainable_limit_raises_a_clear_error():
    grid = np.geomspace(1800.0, 2900.0, 1001)
    peaks = passive_peaks(TABLE_5_1, grid, np.geomspace(3.0, 100.0, 4000))
    lowest = peaks.min()
    best = gp.mixed_h2_hinf_damping(*TABLE_5_1, 1.001 * lowest)
    assert float(best["min_peak"]) == pytest.approx(lowest, rel=1e-5)
    assert float(best["cs_peak"]) == pytest.approx(grid[np.argmin(peaks)], rel=2e-3)
    assert float(best["peak"]) <= 1.001 * lowest
    with pytest.raises(ValueError, match=r"peak_limit 12\.9.* is unattainable: no passive damper brings the peak"):
        gp.mixed_h2_hinf_damping(*TABLE_5_1, 0.999 * lowest)
    with pytest.raises(ValueError, match="unattainable at flat index 1"):
        gp.mixed_h2_hinf_damping(*TABLE_5_1, [20.0, 5.0])


def test_passive_peak_is_unimodal_in_cs_at_random_cars():
    """The scan-and-bracket of mixed_h2_hinf_damping assumes one minimum of peak(cs)."""
    rng = np.random.default_rng(19)
    for _ in range(8):
        car = tuple(list(reference.random_car(rng).values())[:4])
        c_star = car[2] * math.sqrt((car[0] + car[1]) / car[3])
        cs = c_star * np.geomspace(0.1, 1000.0, 800)
        wu = math.sqrt(car[3] / car[1])
        p = passive_peaks(car, cs, np.geomspace(0.05 * wu, 3 * wu, 4000))
        assert np.count_nonzero(np.diff(np.sign(np.diff(p)))) == 1


# ----------------------------------------------------------------------------
# Semiactive mixed optimum and the Pareto fronts (studies/peaks.py)
# ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def semiactive():
    from studies import peaks as study

    limit = limit_for(TABLE_5_1, 1.2)
    return limit, study.mixed_semiactive_damping(*TABLE_5_1, limit)


def test_semiactive_mixed_optimum_meets_its_constraints_by_independent_computation(semiactive):
    limit, best = semiactive
    car = TABLE_5_1 + (best["coff"], best["con"], best["alpha"])
    cs = best["reference"]["cs"]
    assert cs == pytest.approx(float(gp.mixed_h2_hinf_damping(*TABLE_5_1, limit)["cs"]), rel=1e-14)
    for name in ("suspension", "tire"):
        ours = reference.mean_square_lyapunov(name, *car)
        passive = reference.mean_square_lyapunov(name, *TABLE_5_1, cs, cs, 0.5)
        assert ours <= passive * (1 + 1e-9), name
    assert Sweep(car).peak("acceleration")[0] <= limit * (1 + 1e-9)
    critical = 2 * math.sqrt(16000.0 * 240.0)
    assert 0.01 - 1e-12 <= best["coff"] / critical <= 0.1 + 1e-12
    assert 0.1 - 1e-12 <= (best["con"] - best["coff"]) / critical <= 0.6 + 1e-12
    assert 0 <= best["alpha"] <= 1
    comfort = reference.mean_square_lyapunov("acceleration", *car)
    assert comfort == pytest.approx(best["acceleration"], rel=1e-9)
    assert comfort < 0.2 * reference.mean_square_lyapunov("acceleration", *TABLE_5_1, cs, cs, 0.5)


def test_semiactive_mixed_optimum_beats_brute_force_over_the_box(semiactive):
    from generated.quarter_car import mean_square

    limit, best = semiactive
    ref = best["reference"]
    critical = 2 * math.sqrt(16000.0 * 240.0)
    zo, zd, a = np.meshgrid(np.linspace(0.01, 0.1, 46), np.linspace(0.1, 0.6, 51), np.linspace(0, 1, 41), indexing="ij")
    coff, con = zo * critical, (zo + zd) * critical
    m = mean_square(*TABLE_5_1, coff, con, a)
    peak = gp.peak_gain("acceleration", *TABLE_5_1, coff, con, a)[0]
    ok = (peak <= limit) & (m["suspension"] <= ref["suspension"]) & (m["tire"] <= ref["tire"])
    assert best["acceleration"] <= np.min(np.where(ok, m["acceleration"], np.inf))
    assert "suspension" in best["binding"]


def test_semiactive_reports_an_infeasible_box():
    from studies import peaks as study

    with pytest.raises(ValueError, match="no damper in the box"):
        study.mixed_semiactive_damping(*TABLE_5_1, 30.0, reference_cs=20000.0)
    with pytest.raises(ValueError, match="unknown bound 'zeta'"):
        study.mixed_semiactive_damping(*TABLE_5_1, 30.0, bounds={"zeta": (0, 1)})


def test_pareto_fronts_are_non_dominated_and_meet_the_limit():
    from studies import peaks as study

    data = study.pareto_fronts()
    for label in ("hybrid_0.5", "hybrid"):
        for second in ("tire", "peak"):
            front = data[label][second]
            assert np.all(np.diff(front[second]) >= 0) and np.all(np.diff(front["acceleration"]) < 0)
            values = study.semiactive_indices(*TABLE_5_1, front["coff"], front["con"], front["alpha"])
            assert np.all(values["peak"] <= data["limit"])
            assert np.allclose(values[second], front[second], rtol=1e-14)
    assert np.all(data["hybrid_0.5"]["tire"]["alpha"] == 0.5)
    # alpha free is never worse than alpha = 0.5 at the same road holding
    free = data["hybrid"]["tire"]
    for t, j in zip(data["hybrid_0.5"]["tire"]["tire"], data["hybrid_0.5"]["tire"]["acceleration"]):
        assert np.min(free["acceleration"][free["tire"] <= t]) <= j


def test_pareto_figures_are_written(tmp_path):
    from studies import peaks as study

    names = study.figures()
    assert names and all(name.startswith("pareto-") for name in names)
    for name, build in names.items():
        build(tmp_path / f"{name}.png")
        assert (tmp_path / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_study_docstrings_run():
    from studies import peaks as study

    result = doctest.testmod(study)
    assert result.failed == 0 and result.attempted > 0


# ----------------------------------------------------------------------------
# Generated artifacts: fresh, NumPy alone, verified, LaTeX pasted and compiled
# ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def rendered():
    import thesis
    from derive import peak_artifacts

    return thesis.derivation(), peak_artifacts.module(thesis.derivation())


def test_verification_of_the_emitted_module_passes(rendered):
    from derive import peak_artifacts, verify

    der, art = rendered
    errors = peak_artifacts.check(verify.load(art.text, "generated.peaks"), der)
    assert {f.name for f in art.formulas} == set(errors)
    assert verify.failures(errors) == []


def fragment_formulas():
    found = re.findall(r"^% formula: (\S+)\n(.*?)^% end formula$", FRAGMENT.read_text(), re.S | re.M)
    return {fid: explicit_products(" ".join(formula_lines(body))) for fid, body in found}


def test_pasted_spectrum_coefficients_give_the_squared_magnitude_of_d_sa():
    formulas = fragment_formulas()
    assert set(formulas) == {f"peaks.spectrum.q{k}" for k in range(5)}
    q = [parse_latex(formulas[f"peaks.spectrum.q{k}"], backend="lark") for k in range(5)]
    rng = np.random.default_rng(4)
    for _ in range(4):
        d = [Fraction(int(v), 7) for v in rng.integers(1, 400, 5)]
        values = {sp.Symbol(f"d_{{{k}}}"): sp.Rational(v.numerator, v.denominator) for k, v in enumerate(d)}
        for w in (Fraction(1, 3), Fraction(5, 2), Fraction(9)):
            x = w * w
            Q = sum(sp.nsimplify(qk.xreplace(values)) * sp.Rational(x.numerator, x.denominator) ** k for k, qk in enumerate(q))
            re_part = d[0] - d[2] * x + d[4] * x * x
            im_part = w * (d[1] - d[3] * x)
            exact = re_part**2 + im_part**2
            assert Q == sp.Rational(exact.numerator, exact.denominator)


def test_latex_table_is_the_evaluator():
    rows = re.findall(r"^(\d\.\d\d) & ([\d.]+) & ([\d.]+) & ([\d.]+) & ([\d.]+) & ([\d.]+) & ([\d.]+) & (yes|no) \\\\$",
                      FRAGMENT.read_text(), re.M)
    assert len(rows) >= 5
    for factor, limit, cs, zeta, comfort, increase, omega, active in rows:
        best = gp.mixed_h2_hinf_damping(*TABLE_5_1, limit_for(TABLE_5_1, float(factor)))
        assert float(limit) == pytest.approx(limit_for(TABLE_5_1, float(factor)), abs=6e-4)
        assert float(cs) == pytest.approx(float(best["cs"]), abs=6e-3)
        assert float(comfort) == pytest.approx(passive_comfort(*TABLE_5_1, float(best["cs"])), abs=0.06)
        assert (active == "yes") == bool(best["active"])


@pytest.mark.slow
def test_standalone_document_with_the_mixed_optima_compiles(tmp_path):
    engine = shutil.which("pdflatex")
    if engine is None:
        pytest.skip("no TeX engine on this machine")
    from derive import documents

    for path in LATEX.glob("*.tex"):
        shutil.copy(path, tmp_path)
    text = (LATEX / "document.tex").read_text()
    sections = re.findall(r"\\section\{(.*?)\}\n\\input\{(\w+)\}", text)
    sections = [(t, f) for t, f in sections if f in ("h2_integrals", "quarter_car_transfer", "quarter_car_peaks")]
    (tmp_path / "document.tex").write_text(documents.document_latex(sections).text)
    for _ in range(2):
        result = subprocess.run([engine, "-interaction=nonstopmode", "-halt-on-error", "document.tex"],
                                cwd=tmp_path, capture_output=True, text=True)
        assert result.returncode == 0, result.stdout[-3000:]
    log = (tmp_path / "document.log").read_text(errors="replace")
    overfull = [float(x) for x in re.findall(r"Overfull \\hbox \(([\d.]+)pt too wide\)", log)]
    assert not [x for x in overfull if x > 10.0], overfull
    assert "Table~\\ref" not in log and "undefined" not in log.lower()
