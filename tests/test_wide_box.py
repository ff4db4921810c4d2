"""Issue 15, the property-based suite: every public evaluator of every generated model,
at points drawn by hypothesis from a box six decades wide in every parameter, is exact
to a stated tolerance against an independent 40-digit mpmath computation, or refuses
the point by name.

The box (:func:`wide_points`): every mass, stiffness, inertance and damping is its
model's nominal value times ``10**u``, ``u`` uniform in [-3, 3], independently (so
mass and stiffness ratios span twelve decades, and damping ratios go from about 1e-6
to 1e6); each damping other than ``con`` is 0 at one draw in three; ``con`` is
``coff`` plus such a value; ``alpha`` is 0, 1 or uniform in [0, 1].  The references
are tests/models_reference.py's mpmath Lyapunov solves and resolvents of hand-written
mass-matrix state spaces (nothing from derive/), and tests/reference.py's for the
thesis car.  The tolerances, stated once here and in the README:
"""
from __future__ import annotations

import importlib
import math
import re

import mpmath as mp
import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import models_reference as MR
from derive import h2
import reference

MODELS = ("quarter_car", "quarter_car_tire_damping", "quarter_car_inerter", "quarter_car_seat")
MODULES = {name: importlib.import_module(f"generated.{name}") for name in MODELS}

#: ``mean_square`` against the 40-digit Lyapunov solves, by how the response's integral
#: is evaluated: the residue closed form (5.16) (a denominator of degree <= 4; worst
#: measured 1.3e-13), the Routh recursion of a higher degree (the seat model) and of a
#: Wk-weighted response (the car's denominator times the filter's, degree 12 or 14).  A
#: Routh kernel hands a point to the exact twin where its rounding errors may compound
#: beyond what they do anywhere in the model's realistic box (the amplification limit
#: of derive.calibration), so its tolerance is the model's: the recursion's error,
#: measured below 250 * 2^-53 times the amplification over 2^levels, at that limit
#: (2^15 for the thesis car's weighted kernel, 2^22 for the seat model's, 2^14 for the
#: seat model's own degree 6), rounded up.
MEAN_SQUARE_TOLERANCE = {"closed form": 5e-13, "Routh": 5e-10,
                         "weighted": {"quarter_car": 1e-9, "quarter_car_seat": 2e-7}}

#: ``frequency_response`` against the mpmath resolvent: relative to ``|H|``, times the
#: condition number of evaluating ``N / D`` from the transfer coefficients (the sum of
#: the magnitudes of the terms of ``N(jw)`` over ``|N(jw)|``, plus that of ``D``).
FREQUENCY_TOLERANCE = 1e-14
#: ``optimal_passive_damping``: the relative distance of the returned ``cs`` from the
#: minimiser of the 40-digit index (the vertex of a parabola through the index at
#: ``cs e^(-h)``, ``cs``, ``cs e^h``), where the optimum is a root of a stationarity
#: polynomial; where it is found by numeric minimisation (the seat model), whose values
#: pin the minimiser only to the square root of their rounding, and less where the index
#: is nearly flat (the worst measured: 3.6e-5, a tire optimum at ``cs = 4.5e17``).
OPTIMUM_TOLERANCE = 1e-9
NUMERIC_OPTIMUM_TOLERANCE = 1e-4
#: ``optimal_alpha``: as :data:`OPTIMUM_TOLERANCE`, the distance in ``alpha``.
ALPHA_TOLERANCE = 1e-9
#: ``peak_gains``: the peak returned is ``|H|`` at the frequency returned (the 40-digit
#: resolvent) and never below a dense scan; a resonance too sharp for double precision
#: (a mode damped by about 1e-8 or less) is refused by name.
PEAK_TOLERANCE = 1e-9
#: ``dimensionless_rms`` against the 40-digit mean squares of the unit car.
DIMENSIONLESS_TOLERANCE = 1e-13

#: Hypothesis runs the same examples on every machine (a CI failure reproduces).
#: No shrinking: a failing example is reported as drawn (shrinking a 40-digit check can
#: take minutes).
WIDE = settings(max_examples=25, deadline=None, derandomize=True, database=None,
                phases=[Phase.explicit, Phase.generate], suppress_health_check=[HealthCheck.too_slow])


def kind(module, name):
    """``mass``, ``stiffness``, ``damping`` or ``fraction``, from the parameter's unit."""
    return {"kg": "mass", "N/m": "stiffness", "N*s/m": "damping", "1": "fraction"}[module.UNITS[name]]


@st.composite
def wide_points(draw, model):
    """A parameter set of ``model`` in the wide box of the module docstring."""
    module = MODULES[model]
    decades = st.floats(-3.0, 3.0, allow_nan=False)
    p = {}
    for name in module.PARAMETERS:
        nominal = module.NOMINAL[name] or module.RANGES[name][1] / 3
        k = kind(module, name)
        if k == "fraction":
            p[name] = draw(st.sampled_from([0.0, 1.0]) | st.floats(0.0, 1.0))
        elif k == "damping" and name != "con" and draw(st.integers(0, 2)) == 0:
            p[name] = 0.0
        else:
            p[name] = float(nominal * 10 ** draw(decades))
    p["con"] = p["coff"] + p["con"]
    return p


def hurwitz(model, p):
    """Whether the car's 40-digit state matrix is Hurwitz (every mode damped)."""
    return bool(np.all(MR.poles(model, p, dps=40).real < 0))


def relative(got, want):
    with mp.workdps(40):
        return float(abs(mp.mpf(float(got)) - want) / abs(want))


# --- mean squares -------------------------------------------------------------------


def integral_kind(model, name, degree):
    if MR.RESPONSES[model][name][0] == "weighted":
        return "weighted"
    return "closed form" if degree <= 4 else "Routh"


@pytest.mark.parametrize("model", MODELS)
def test_mean_squares_over_the_wide_box_are_exact_or_refused_by_name(model):
    module = MODULES[model]
    degree = len(module.transfer_coefficients(*[module.NOMINAL[n] for n in module.PARAMETERS])["denominator"]) - 1

    @settings(WIDE, max_examples=60 if degree <= 4 else 20)
    @given(wide_points(model))
    def check(p):
        args = [p[n] for n in module.PARAMETERS]
        try:
            got = module.mean_square(*args)
        except ValueError as error:
            # only a car with an undamped mode may be refused, and it is named so
            assert not hurwitz(model, p) and "Hurwitz" in str(error), (p, str(error))
            return
        want = MR.mean_squares_mpmath(model, p, dps=40)
        for name, value in want.items():
            if value == mp.inf:
                assert got[name] == math.inf, (name, p)
            else:
                tolerance = MEAN_SQUARE_TOLERANCE[integral_kind(model, name, degree)]
                tolerance = tolerance[model] if isinstance(tolerance, dict) else tolerance
                assert relative(got[name], value) < tolerance, (name, p)

    check()


# --- frequency response ------------------------------------------------------------


def evaluation_condition(coefficients, omega):
    """``sum |c_k w^k| / |sum c_k (j w)^k|``: how much rounding of the terms a sum of
    the polynomial at ``s = j w`` can amplify."""
    with mp.workdps(40):
        s = mp.mpc(0, omega)
        terms = [mp.mpf(float(c)) * s**k for k, c in enumerate(coefficients)]
        return float(mp.fsum(abs(t) for t in terms) / abs(mp.fsum(terms)))


@pytest.mark.parametrize("model", MODELS)
def test_frequency_responses_over_the_wide_box_are_exact_to_their_condition(model):
    module = MODULES[model]

    @WIDE
    @given(wide_points(model), st.floats(-3.0, 3.0))
    def check(p, decade):
        args = [p[n] for n in module.PARAMETERS]
        omega = math.sqrt(p["ku"] / p["mu"]) * 10**decade
        coefficients = module.transfer_coefficients(*args)
        for name in module.RESPONSES:
            if name not in coefficients:
                continue  # a weighted response: the filter's own factor is tests/test_comfort.py's
            got = complex(module.frequency_response(name, omega, *args))
            want = complex(MR.frequency_response(model, name, np.array([omega]), p, dps=40)[0])
            condition = (evaluation_condition(coefficients[name], omega)
                         + evaluation_condition(coefficients["denominator"], omega))
            assert abs(got - want) <= FREQUENCY_TOLERANCE * condition * abs(want), (name, p, omega)

    check()


# --- optimal passive damping -------------------------------------------------------


def passive_index(model, name, p, cs):
    """``E[y^2] / S0`` of the passive car ``coff = con = cs``, 40 digits."""
    return MR.mean_square_mpmath(model, name, dict(p, coff=cs, con=cs, alpha=0.5), dps=40)


def scanned(module, name, p, scan):
    """The index of the passive car at every ``cs`` of ``scan``, from the generated
    evaluator (fast, and checked against mpmath over this box above); a scan point that
    seems to beat the optimum is then judged by mpmath."""
    q = dict(p, coff=scan, con=scan, alpha=0.5)
    return module.mean_square(*[q[n] for n in module.PARAMETERS], responses=(name,))[name]


def vertex(model, name, p, cs, h=1e-7):
    """The minimiser of the 40-digit index near ``cs``, as ``ln(minimiser / cs)``, and
    the index's curvature there (positive at a minimum)."""
    with mp.workdps(40):
        lo, mid, hi = (passive_index(model, name, p, float(cs * mp.exp(t))) for t in (-h, 0, h))
        return float(h * (lo - hi) / (2 * (lo - 2 * mid + hi))), float((lo - 2 * mid + hi) / mid)


@pytest.mark.parametrize("model", MODELS)
def test_optimal_passive_damping_over_the_wide_box_is_the_minimiser_of_the_40_digit_index(model):
    module = MODULES[model]
    passive = [n for n in module.PARAMETERS if n not in ("coff", "con", "alpha")]
    numeric = set(re.findall(r"``(\w+)``: numeric minimisation", module.optimal_passive_damping.__doc__))

    @settings(WIDE, max_examples=8)
    @given(wide_points(model))
    def check(p):
        optima = module.optimal_passive_damping(*[p[n] for n in passive])
        # where else the minimum could be: a scan over eight decades about the
        # critical damping (a float Lyapunov solve each, so compared with slack)
        scan = 2 * math.sqrt(p["ks"] * p["ms"]) * np.geomspace(1e-4, 1e4, 81)
        for name, cs in optima.items():
            values = scanned(module, name, p, scan)
            if cs == math.inf:
                # the infimum is not attained: the 40-digit index still falls at the scan's top
                assert passive_index(model, name, p, scan[-1]) < passive_index(model, name, p, scan[-2]), (name, p)
                continue
            shift, curvature = vertex(model, name, p, float(cs))
            tolerance = NUMERIC_OPTIMUM_TOLERANCE if name in numeric else OPTIMUM_TOLERANCE
            assert abs(shift) < tolerance and curvature > 0, (name, p, cs, shift)
            best = passive_index(model, name, p, float(cs))
            for c in scan[np.argsort(values)[:2]]:  # no other minimum is lower
                assert best <= passive_index(model, name, p, float(c)) * (1 + 1e-12), (name, p, cs, c)

    check()


# --- optimal alpha ------------------------------------------------------------------


def alpha_index(name, p, alpha):
    return reference.mean_square_mpmath(name, *[p[n] for n in ("ms", "mu", "ks", "ku", "coff", "con")], alpha, dps=40)


@settings(WIDE, max_examples=15)
@given(wide_points("quarter_car"))
def test_optimal_alpha_over_the_wide_box_is_the_minimiser_of_the_40_digit_index(p):
    qc = MODULES["quarter_car"]
    p = dict(p, con=max(p["con"], 1.5 * p["coff"] + 1e-3))  # a switched share to choose
    optima = qc.optimal_alpha(*[p[n] for n in ("ms", "mu", "ks", "ku", "coff", "con")])
    grid = np.linspace(0.0, 1.0, 11)
    for name, alpha in optima.items():
        alpha = float(alpha)
        if not hurwitz("quarter_car", dict(p, alpha=alpha)):
            continue  # coff = 0 at an end: no damper on one body, the index is infinite there
        with mp.workdps(40):
            best = alpha_index(name, p, alpha)
            scan = [alpha_index(name, p, a) for a in grid if hurwitz("quarter_car", dict(p, alpha=a))]
            assert best <= min(scan) * (1 + 1e-12), (name, p, alpha)
            # a parabola's vertex, on a scale well inside the index's own near an end
            h = 1e-3 * min(alpha, 1 - alpha, 1e-3)
            if h > 0:
                lo, hi = alpha_index(name, p, alpha - h), alpha_index(name, p, alpha + h)
                shift = float(h * (lo - hi) / (2 * (lo - 2 * best + hi)))
                assert abs(shift) < ALPHA_TOLERANCE, (name, p, alpha, shift)
            else:  # an end: the index rises into the interval
                inside = 1e-9 if alpha < 0.5 else 1 - 1e-9
                assert alpha_index(name, p, inside) >= best, (name, p, alpha)


# --- dimensionless rms ---------------------------------------------------------------


@WIDE
@given(st.floats(-4.0, 2.0), st.floats(-2.0, 4.0), st.sampled_from([0.0]) | st.floats(-3.0, 1.0),
       st.floats(-3.0, 1.0), st.sampled_from([0.0, 1.0]) | st.floats(0.0, 1.0))
def test_dimensionless_rms_over_the_wide_box_is_exact(rm_decade, rk_decade, off_decade, on_decade, alpha):
    qc = MODULES["quarter_car"]
    rm, rk = 10.0**rm_decade, 10.0**rk_decade
    zeta_off = 0.0 if off_decade == 0.0 else 10.0**off_decade
    zeta_on = zeta_off + 10.0**on_decade
    got = qc.dimensionless_rms(rm, rk, zeta_off, zeta_on, alpha)
    c = 2 * math.sqrt(rm / rk)
    with mp.workdps(40):
        for name in ("acceleration", "suspension", "tire"):
            ms = reference.mean_square_mpmath(name, 1.0, rm, rm / rk, rm, c * zeta_off, c * zeta_on, alpha, dps=40)
            assert relative(got[name], mp.sqrt(ms / mp.pi)) < DIMENSIONLESS_TOLERANCE, (name, rm, rk, alpha)


# --- regressions found by this suite --------------------------------------------------


def test_a_tire_damper_of_zero_gives_the_thesis_cars_optima():
    # ct = 0 left roots at cs = 0 in the stationarity polynomials: the root scale was
    # taken as 1, the tire optimum came out 2e-9 low and the suspension's (not attained)
    # as a spurious 2.2e8
    car = (240.0, 36.0, 16000.0, 1.6e6)
    with_zero = MODULES["quarter_car_tire_damping"].optimal_passive_damping(*car, 0.0)
    thesis_car = MODULES["quarter_car"].optimal_passive_damping(*car)
    assert with_zero["suspension"] == math.inf
    for name in ("acceleration", "tire", "sprung_velocity", "unsprung_velocity"):
        assert with_zero[name] == pytest.approx(thesis_car[name], rel=1e-14), name
        shift, _ = vertex("quarter_car", name, dict(zip(("ms", "mu", "ks", "ku"), car)), float(thesis_car[name]))
        assert abs(shift) < OPTIMUM_TOLERANCE, name


@pytest.mark.parametrize("car, where", [
    # a stiff suspension: the seat optimum is 4e6 N*s/m, above the realistic scan's top
    # (9e5), and was returned as inf ("not attained")
    ((796.1642457663115, 962.3415217460472, 8744269.046744054, 8115.718319997332,
      4.9373887720356295, 3827.2428161602375, 3243.2291840487273), 4.08e6),
    # a soft one: the optimum is 0.6 N*s/m, below the scan's bottom (0.9), returned as 0.9
    ((161.46159293721053, 1570.2346574350338, 24.333020871308747, 2791968.7730839015,
      4.9211718481629045, 1410944.9996310046, 20.52544338545858), 0.607),
])
def test_numeric_optima_outside_the_realistic_scan_are_found_not_clipped(car, where):
    seat = MODULES["quarter_car_seat"]
    p = dict(zip(("ms", "mu", "ks", "ku", "mp", "kp", "cp"), car))
    cs = float(seat.optimal_passive_damping(*car)["seat_acceleration"])
    assert cs == pytest.approx(where, rel=1e-2)
    shift, curvature = vertex("quarter_car_seat", "seat_acceleration", p, cs)
    assert abs(shift) < NUMERIC_OPTIMUM_TOLERANCE and curvature > 0


# --- peak transmissibility -------------------------------------------------------------


@settings(WIDE, max_examples=30)
@given(wide_points("quarter_car"))
def test_peak_gains_over_the_wide_box_are_attained_and_never_below_a_dense_scan(p):
    from generated import peaks

    car = [p[n] for n in ("ms", "mu", "ks", "ku", "coff", "con", "alpha")]
    if not hurwitz("quarter_car", p):
        with pytest.raises(ValueError, match="Hurwitz"):
            peaks.peak_gains(*car)
        return
    try:
        gains = peaks.peak_gains(*car)
    except ValueError as error:
        # only a resonance too sharp for double precision may be refused, and it is named
        poles = MR.poles("quarter_car", p, dps=40)
        assert np.min(-poles.real / np.abs(poles)) < 1e-6 and "too sharp" in str(error), (p, str(error))
        return
    body, wheel = math.sqrt(p["ks"] / p["ms"]), math.sqrt(p["ku"] / p["mu"])
    w = np.geomspace(1e-3 * min(body, wheel), 1e3 * max(body, wheel), 4001)
    for name, (peak, omega) in gains.items():
        # the peak is a value of |H| (at the frequency returned), from the 40-digit resolvent
        at = abs(complex(MR.frequency_response("quarter_car", name, np.array([float(omega)]), p, dps=40)[0]))
        assert float(peak) == pytest.approx(at, rel=PEAK_TOLERANCE), (name, p)
        scan = float(np.max(np.abs(reference.frequency_response(name, w, *car))))
        assert float(peak) >= scan * (1 - 1e-9), (name, p)


THESIS_CAR = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)


def test_a_resonance_sharper_than_double_precision_is_refused_by_name():
    # a wheel mode damped by a ratio of 1e-17: its peak (4.56e9 at 40 digits) came out
    # as 3.18e8, a value no float frequency attains (2.43e8 at the nearest)
    from generated import peaks

    car = (71856.17558496857, 2.112146138156799, 40.55409623484232, 100510017.59158881, 0.0, 2352.247003478015,
           0.9999999999999999)
    with pytest.raises(ValueError, match="flat index 1: the resonance at omega = 6898.31 rad/s is too sharp"):
        peaks.peak_gain("acceleration", *[[thesis, extreme] for thesis, extreme in zip(THESIS_CAR, car)])


# --- the Routh recursion's rounding, against its amplification ----------------------

#: derive.evaluation.ROUTH_FLOOR's claim: the recursion's relative error (in floats, on
#: float coefficients, against 50 digits on the same coefficients) stays below this many
#: units of 2^-53 times the first column's amplification over its floor 2^levels.
AMPLIFICATION_UNITS = 250


def amplification(denominator):
    """The product over the Routh array's first-column differences ``a - b c / d`` of
    ``max(2, a / (a - b c / d))``, and the number of differences; None where an entry
    is not positive (the recursion of derive.h2.routh_integral, written out again)."""
    a = [float(x) for x in denominator[::-1]]
    product, levels = 1.0, 0
    for k in range(len(a) - 1, 0, -1):
        if not a[1] > 0:
            return None
        alpha = a[0] / a[1]
        new = []
        for i in range(k):
            if i % 2 and i + 2 <= k:
                new.append(a[i + 1] - alpha * a[i + 2])
                if i == 1:
                    if not new[-1] > 0:
                        return None
                    product, levels = product * max(2.0, a[i + 1] / new[-1]), levels + 1
            else:
                new.append(a[i + 1])
        a = new
    return product, levels


def routh_cases(module, p):
    """``(denominator, numerator)`` of every integral the model's Routh kernels
    evaluate at ``p``: the weighted responses (the model's denominator times the
    filter's) and, above degree 4, the unweighted ones."""
    c = module.transfer_coefficients(*[p[n] for n in module.PARAMETERS])
    den = list(c["denominator"])
    for name in module.RESPONSES:
        weighting = MR.RESPONSES[module.__name__.split(".")[-1]][name]
        if weighting[0] == "weighted":
            wn, wd = module.WEIGHTINGS["ISO_2631_WK"]
            yield list(np.convolve(den, wd)), list(np.convolve(c[weighting[1]], wn))
        elif len(den) > 5 and name in c:
            yield den, list(c[name])


@pytest.mark.parametrize("model", ["quarter_car", "quarter_car_seat"])
def test_the_routh_recursions_rounding_stays_within_its_amplification(model):
    module = MODULES[model]

    @settings(WIDE, max_examples=60)
    @given(wide_points(model))
    def check(p):
        for den, num in routh_cases(module, p):
            measured = amplification(den)
            if measured is None:
                continue  # not Hurwitz in floats: the kernels' twin decides such a point
            product, levels = measured
            with mp.workdps(50):
                want = h2.routh_integral([mp.mpf(float(x)) for x in num], [mp.mpf(float(x)) for x in den], mp.pi)
                got = h2.routh_integral([float(x) for x in num], [float(x) for x in den], math.pi)
                error = abs(mp.mpf(got) - want) / want
            assert error <= AMPLIFICATION_UNITS * 2.0**-53 * product / 2**levels, (p, float(error), product, levels)

    check()
