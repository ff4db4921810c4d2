"""studies.full_car: the periodic and chuck-hole studies of thesis chapter 4, each
claim checked against an independent computation (SciPy ODE solvers, the test's own
road geometry and output combinations, quasi-static force balances)."""
import math

import matplotlib.image
import numpy as np
import pytest
import scipy.integrate

from generated import full_car as fc
from generated import quarter_car as qc
from studies import full_car as study
from studies import figure_style

CONFIGS = ("passive", "groundhook", "hybrid", "skyhook")
TABLE = fc.TABLE_4_1

# The test's own reading of the thesis: Table 4.3 signs, section 4.3 geometry.
SIGNS = {"heave": [1, 1, 1, 1], "pitch": [1, -1, -1, 1], "roll": [1, 1, -1, -1]}
SPEED = 40.0 / 3.6  # m/s
WHEELBASE = TABLE["lf"] + TABLE["lr"]  # m
DEPTH, LEG = 0.05, 0.76  # m
BREAKS = sorted([k * LEG / SPEED for k in range(4)]
                + [(k * LEG + WHEELBASE) / SPEED for k in range(4)])
CORNERS = ("front_left", "rear_left", "rear_right", "front_right")
T_END = 2.0


def _thesis_quantity(rows, motion, kind):
    """Table 4.3's lists, written out: e.g. pitch suspension (x4 + x7) - (x5 + x6)."""
    if kind == "acceleration":
        return rows[f"{motion}_acceleration"]
    fl, rl, rr, fr = (rows[f"{c}_{kind}"] for c in CORNERS)
    combine = {"heave": lambda a, b, c, d: a + b + c + d,
               "pitch": lambda a, b, c, d: (a + d) - (b + c),
               "roll": lambda a, b, c, d: (a + b) - (c + d)}[motion]
    return (combine(fl[0], rl[0], rr[0], fr[0]), combine(fl[1], rl[1], rr[1], fr[1]))


# --------------------------------------------------------------------------------------
# Periodic inputs
# --------------------------------------------------------------------------------------


def _shooting_phasors(config, input_name, omega, samples=64):
    """Steady state by a time simulation: DOP853 integrates the state and its
    sensitivity to the initial state over one period, the periodic initial state solves
    ``x0 = Phi x0 + forced``, one more period is sampled and the fundamental Fourier
    coefficient of each output gives its phasor (``y = Im(H exp(j w t))``)."""
    A, L = fc.state_matrices(config)
    n = A.shape[0]
    s = np.array(SIGNS[input_name], dtype=float)

    def road(t):
        t = np.asarray(t, dtype=float)[..., None]
        return np.concatenate([-(s / omega) * np.cos(omega * t), s * np.sin(omega * t)], axis=-1)

    period = 2 * math.pi / omega

    def monodromy_rhs(t, y):
        X = y.reshape(n, n + 1)
        dX = A @ X
        dX[:, 0] += L @ road(t)
        return dX.ravel()

    start = np.hstack([np.zeros((n, 1)), np.eye(n)]).ravel()
    end = scipy.integrate.solve_ivp(monodromy_rhs, (0, period), start, method="DOP853",
                                    rtol=1e-12, atol=1e-14).y[:, -1].reshape(n, n + 1)
    x0 = np.linalg.solve(np.eye(n) - end[:, 1:], end[:, 0])
    t = np.arange(samples) * period / samples
    run = scipy.integrate.solve_ivp(lambda t, x: A @ x + L @ road(t), (0, period), x0,
                                    method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t)
    x, xi = run.y.T, road(t)
    rows = fc.output_matrices(config)
    out = {}
    for motion in SIGNS:
        for kind in ("acceleration", "suspension", "tire"):
            C, D = _thesis_quantity(rows, motion, kind)
            y = x @ C + xi @ D
            out[f"{motion}_{kind}"] = 1j * 2 / samples * np.sum(y * np.exp(-1j * omega * t))
    return out


@pytest.mark.parametrize("config, input_name, omega", [
    ("passive", "heave", 0.7), ("groundhook", "pitch", 6.5), ("hybrid", "roll", 11.0),
    ("skyhook", "heave", 72.0), ("hybrid", "pitch", 30.0),
])
def test_steady_state_phasors_equal_a_time_simulation_run_to_its_periodic_state(
        config, input_name, omega):
    reference = _shooting_phasors(config, input_name, omega)
    computed = study.complex_response(config, input_name, omega)
    # Roll decouples (tested below); compare the quantities the input excites.
    motions = ("roll",) if input_name == "roll" else ("heave", "pitch")
    for name in reference:
        if name.split("_")[0] in motions:
            assert abs(computed[name] - reference[name]) <= 1e-8 * abs(reference[name]), name


def test_amplitude_is_the_modulus_of_the_phasor_with_the_thesis_combinations():
    omega = np.array([0.5, 8.0, 65.0])
    rows = fc.output_matrices("hybrid")
    A, L = fc.state_matrices("hybrid")
    s = np.array(SIGNS["pitch"], dtype=float)
    for k, w in enumerate(omega):
        xi = np.concatenate([s / (1j * w), s])
        x = np.linalg.solve(1j * w * np.eye(14) - A, L @ xi)
        C, D = _thesis_quantity(rows, "pitch", "suspension")
        amplitude = study.periodic_response("hybrid", "pitch", "pitch_suspension", omega)[k]
        assert amplitude == pytest.approx(abs(C @ x + D @ xi), rel=1e-12)


@pytest.mark.parametrize("config", CONFIGS)
def test_roll_decouples_from_heave_and_pitch_for_the_symmetric_car(config):
    assert study.roll_cross_coupling(config) < 1e-12


def test_roll_couples_once_the_left_right_symmetry_is_broken():
    """The decoupling test is not vacuous: a 5 % stiffer front-left spring couples."""
    assert study.roll_cross_coupling("passive", ks1=1.05 * TABLE["ks1"]) > 1e-3


@pytest.mark.parametrize("config", CONFIGS)
def test_low_frequency_heave_input_moves_the_car_as_a_rigid_body(config):
    """Quasi-statically every corner follows the road at 1 m/s: the body accelerates
    with amplitude w; the hooked dampers' forces (sky: alpha (con - coff) v on the body,
    ground: (1 - alpha)(con - coff) v on the wheel) are carried by the springs, so per
    corner the suspension deflects by -alpha (con - coff) v / ks and the tire by
    -(con - coff) v / ku (both 0 for the passive car, where con = coff)."""
    p = fc.parameters(config)
    hooked = [p[f"con{i}"] - p[f"coff{i}"] for i in "1234"]
    alpha = 0.0 if config == "passive" else p["alpha"]
    suspension = -alpha * sum(c / p[f"ks{i}"] for c, i in zip(hooked, "1234"))
    tire = -sum(c / p[f"ku{i}"] for c, i in zip(hooked, "1234"))
    w = 1e-5
    r = study.complex_response(config, "heave", w)
    assert abs(r["heave_acceleration"]) / w == pytest.approx(1.0, abs=1e-9)
    assert r["heave_suspension"] == pytest.approx(suspension, abs=1e-6)
    assert r["heave_tire"] == pytest.approx(tire, abs=1e-6)


def test_low_frequency_heave_deflections_of_the_passive_car_vanish_like_omega():
    low, lower = (study.complex_response("passive", "heave", w) for w in (1e-4, 1e-5))
    for name in ("heave_suspension", "heave_tire"):
        assert abs(lower[name]) / abs(low[name]) == pytest.approx(0.1, rel=1e-6)


@pytest.mark.parametrize("config", CONFIGS)
def test_low_frequency_pitch_input_rotates_the_car_rigidly(config):
    """Front wheels up, rear down at 1 m/s: the body pitches at 2 v / (lf + lr) and its
    c.g. heaves at v (lr - lf) / (lf + lr) (Fig 4.7's cross-coupling at low w)."""
    w = 1e-5
    r = study.complex_response(config, "pitch", w)
    assert abs(r["pitch_acceleration"]) / w == pytest.approx(2 / WHEELBASE, rel=1e-9)
    heave = (TABLE["lr"] - TABLE["lf"]) / WHEELBASE
    assert abs(r["heave_acceleration"]) / w == pytest.approx(heave, rel=1e-9)


def test_low_frequency_roll_deflection_rise_is_the_road_warp_of_unequal_tracks():
    """Table 4.3's roll input drives all four wheels at 1 m/s, which twists the road
    when tf != tr, so the passive roll suspension deflection grows like 1/w; with equal
    tracks it vanishes like w."""
    w = np.array([1e-3, 1e-4])
    unequal = study.periodic_response("passive", "roll", "roll_suspension", w)
    equal = study.periodic_response("passive", "roll", "roll_suspension", w, tr=TABLE["tf"])
    assert unequal[1] / unequal[0] == pytest.approx(10.0, rel=1e-3)
    assert equal[1] / equal[0] == pytest.approx(0.1, rel=1e-3)


@pytest.mark.parametrize("config", CONFIGS)
def test_tire_cross_coupling_is_reciprocal_so_fig_4_6c_equals_fig_4_7c(config):
    """Maxwell-Betti: mass, damping (the hooked dampers included) and stiffness matrices
    are symmetric, so the wheel receptance G is; the road enters through equal tire
    springs ku, so the tire deflection is (ku G - I) road and, as the heave and pitch
    weights are orthogonal, h' (ku G - I) p = p' (ku G - I) h.  (The suspension
    combinations of Figs 4.6(b) and 4.7(b) have no such symmetry and differ by ~2 %.)"""
    w = np.geomspace(0.1, 200.0, 50)
    pitch_from_heave = study.complex_response(config, "heave", w)["pitch_tire"]
    heave_from_pitch = study.complex_response(config, "pitch", w)["heave_tire"]
    np.testing.assert_allclose(pitch_from_heave, heave_from_pitch, rtol=1e-10)


def test_quarter_car_comparison_multiplies_the_deflections_by_four():
    car = dict(ms=240.0, mu=36.0, ks=16000.0, ku=160000.0)
    w = np.array([2.0, 9.0])
    r = study.quarter_car_response("hybrid", w)
    # H(s) = N(s)/D(s) of the hybrid car, from the quarter car's own coefficients.
    c = qc.transfer_coefficients(**car, coff=196.0, con=2156.0, alpha=0.5)
    for name, key, factor in (("acceleration", "heave_acceleration", 1),
                              ("suspension", "heave_suspension", 4), ("tire", "heave_tire", 4)):
        H = (np.polynomial.polynomial.polyval(1j * w, c[name])
             / np.polynomial.polynomial.polyval(1j * w, c["denominator"]))
        np.testing.assert_allclose(r[key], factor * H, rtol=1e-12)


# --------------------------------------------------------------------------------------
# Chuck hole
# --------------------------------------------------------------------------------------


def _road(distance):
    d = np.asarray(distance, dtype=float)
    return np.select([(d > 0) & (d < LEG), (d >= LEG) & (d <= 2 * LEG), (d > 2 * LEG) & (d < 3 * LEG)],
                     [-DEPTH * d / LEG, -DEPTH + 0 * d, -DEPTH * (3 * LEG - d) / LEG], 0.0)


def _road_slope(distance):
    """Slope inside a leg (evaluate away from the knots)."""
    d = float(distance)
    return -DEPTH / LEG if 0 < d < LEG else DEPTH / LEG if 2 * LEG < d < 3 * LEG else 0.0


def _road_inputs(t, leg_midpoint):
    """xi at times ``t`` with the velocities of the leg containing ``leg_midpoint``."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    xi = np.zeros(t.shape + (8,))
    for index, lag in ((3, 0.0), (2, WHEELBASE)):  # corner 4 front right, 3 rear right
        xi[:, index] = _road(SPEED * t - lag)
        xi[:, 4 + index] = SPEED * _road_slope(SPEED * leg_midpoint - lag)
    return xi


class _DOP853Reference:
    """solve_ivp (DOP853, rtol 1e-10), restarted at every breakpoint of the input."""

    def __init__(self, config, t_end=T_END):
        A, L = fc.state_matrices(config)
        self.rows = fc.output_matrices(config)
        self.edges = np.array([0.0] + [b for b in BREAKS if 0 < b < t_end] + [t_end])
        self.pieces, x = [], np.zeros(14)
        for a, b in zip(self.edges[:-1], self.edges[1:]):
            mid = 0.5 * (a + b)
            rhs = lambda t, x, mid=mid: A @ x + L @ _road_inputs(t, mid)[0]
            sol = scipy.integrate.solve_ivp(rhs, (a, b), x, method="DOP853", rtol=1e-10,
                                            atol=1e-13, dense_output=True)
            self.pieces.append((mid, sol.sol))
            x = sol.y[:, -1]

    def output(self, row, t):
        """Right limits at breakpoints, the left limit at the end."""
        C, D = self.rows[row]
        k = np.clip(np.searchsorted(self.edges, t, side="right") - 1, 0, len(self.pieces) - 1)
        y = np.empty(len(t))
        for j, (mid, sol) in enumerate(self.pieces):
            on = k == j
            if np.any(on):
                y[on] = sol(t[on]).T @ C + _road_inputs(t[on], mid) @ D
        return y


ROWS = {"pitch": "pitch", "roll": "roll", "seat_acceleration": "passenger_seat_acceleration",
        "rear_right_suspension": "rear_right_suspension", "rear_right_tire": "rear_right_tire"}


@pytest.fixture(scope="module")
def reference():
    return {config: _DOP853Reference(config) for config in CONFIGS}


@pytest.fixture(scope="module")
def exact():
    return {config: study.chuck_hole_response(config) for config in CONFIGS}


def test_chuck_hole_timings_follow_from_the_geometry_and_speed():
    t = study.chuck_hole_timings(40.0)
    assert t["front_leaves"] == pytest.approx(3 * LEG / SPEED, rel=1e-14)
    assert t["rear_enters"] == pytest.approx(WHEELBASE / SPEED, rel=1e-14)
    # The thesis's "t = 0.21 s" and "t = 0.25 s", to its two decimals.
    assert round(t["front_leaves"], 2) == 0.21 and round(t["rear_enters"], 2) == 0.25
    assert sorted(t.values()) == pytest.approx(BREAKS, rel=1e-14)


def test_chuck_hole_inputs_are_the_profile_on_the_right_side_only_with_consistent_velocity():
    t = np.linspace(0.0, 0.6, 60001)
    xi = study.chuck_hole_inputs(t)
    np.testing.assert_array_equal(xi[:, [0, 1, 4, 5]], 0.0)
    np.testing.assert_allclose(xi[:, 3], _road(SPEED * t), atol=1e-15)
    np.testing.assert_allclose(xi[:, 2], _road(SPEED * t - WHEELBASE), atol=1e-15)
    # displacement = integral of velocity (piecewise constant, integrated exactly)
    grid = np.unique(np.concatenate([t, BREAKS]))
    xi = study.chuck_hole_inputs(grid)
    steps = np.cumsum(np.diff(grid)[:, None] * xi[:-1, 4:], axis=0)
    integral = np.vstack([np.zeros((1, 4)), steps])
    np.testing.assert_allclose(integral, xi[:, :4], atol=1e-14)


def test_chuck_hole_time_grid_contains_every_breakpoint(exact):
    time = exact["passive"]["time"]
    assert time[0] == 0.0 and time[-1] == T_END and np.all(np.diff(time) > 0)
    for b in BREAKS[1:]:
        assert np.min(np.abs(time - b)) < 1e-14


@pytest.mark.parametrize("config", CONFIGS)
def test_exact_discretisation_matches_dop853_to_1e_minus_8_of_the_peak(config, exact, reference):
    r = exact[config]
    for key, row in ROWS.items():
        y = reference[config].output(row, r["time"])
        assert np.max(np.abs(r[key] - y)) < 1e-8 * np.max(np.abs(y)), key


def test_exact_discretisation_does_not_depend_on_the_step(exact):
    """No truncation error: a 4x coarser grid agrees at the shared breakpoints to
    round-off (a method with truncation error would differ by orders more)."""
    fine = exact["hybrid"]
    coarse = study.chuck_hole_response("hybrid", max_step=2e-3)
    shared = BREAKS[1:] + [T_END]
    i, j = ([np.flatnonzero(np.abs(r["time"] - b) < 1e-14)[0] for b in shared]
            for r in (fine, coarse))
    for key in ROWS:
        scale = np.max(np.abs(fine[key]))
        assert np.max(np.abs(fine[key][i] - coarse[key][j])) < 1e-11 * scale, key


def test_seat_is_the_right_front_passenger_seat_of_the_generated_frame():
    """Corner 4 (front right) sits at y = +tf/2 (dx7/dt has +tf/2 on the roll rate);
    the seat row puts +0.38 m on the roll acceleration, the same side, and +0.32 m on
    the pitch acceleration (0.32 m behind the c.g., pitch positive nose down)."""
    A, _ = fc.state_matrices("passive")
    assert A[6, 2] == pytest.approx(TABLE["tf"] / 2)
    rows = fc.output_matrices("passive")
    seat = (rows["heave_acceleration"][0] + 0.32 * rows["pitch_acceleration"][0]
            + 0.38 * rows["roll_acceleration"][0])
    np.testing.assert_allclose(rows["passenger_seat_acceleration"][0], seat, rtol=1e-12, atol=1e-12)


def test_chuck_hole_returns_exactly_the_documented_keys(exact):
    assert set(exact["passive"]) == {"time", "pitch", "roll", "seat_acceleration",
                                     "rear_right_suspension", "rear_right_tire"}


@pytest.fixture(scope="module")
def table():
    return study.peak_table()


def test_peak_table_matches_the_extrema_of_the_dense_dop853_solution(reference, table):
    t = np.unique(np.concatenate([np.linspace(0.0, T_END, 100001), BREAKS]))
    expected = {}
    for config in CONFIGS:
        outputs = {key: reference[config].output(row, t) for key, row in ROWS.items()}
        expected[config] = {
            "pitch": np.max(np.abs(outputs["pitch"])),
            "roll": np.max(np.abs(outputs["roll"])),
            "seat_acceleration": np.max(np.abs(outputs["seat_acceleration"])),
            "rear_right_suspension_rebound": np.max(outputs["rear_right_suspension"]),
            "rear_right_suspension_jounce": -np.min(outputs["rear_right_suspension"]),
            "rear_right_tire_extension": np.max(outputs["rear_right_tire"]),
            "rear_right_tire_compression": -np.min(outputs["rear_right_tire"]),
        }
    for config in CONFIGS:
        for quantity, value in expected[config].items():
            assert table["peaks"][config][quantity] == pytest.approx(value, rel=1e-6), (config, quantity)
            assert table["ratios"][config][quantity] == pytest.approx(
                value / expected["passive"][quantity], rel=2e-6), (config, quantity)


# --------------------------------------------------------------------------------------
# Figures
# --------------------------------------------------------------------------------------

FIGURES = [f"fig-4.{k}" for k in range(2, 14)]


def test_figures_are_registered_for_4_2_to_4_13():
    assert sorted(study.figures()) == sorted(FIGURES)


@pytest.mark.parametrize("name", FIGURES)
def test_figure_is_written_as_a_valid_png(name, tmp_path):
    path = tmp_path / f"{name}.png"
    with figure_style.formats("png"):
        study.figures()[name](path)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    image = matplotlib.image.imread(path)
    assert image.ndim == 3 and image.shape[0] > 300 and image.shape[1] > 600
