"""The studies' public helpers refuse bad input by name, as the generated modules do (issue 15).

Each refusal is asserted with its exception type and the parameter its message names;
the valid calls beside them are checked against an independent computation (the
closed forms of generated.quarter_car, NumPy's eigenvalues, the Lyapunov identity of
an exact discretisation), not against earlier output.
"""
import math

import numpy as np
import pytest
import scipy.linalg

import studies.full_car as full_car
import studies.peaks as peaks
import studies.quarter_car as quarter_car
import studies.simulator as simulator
import studies.switching as sw
from generated.quarter_car import mean_square
from studies import comfort

CAR = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)
NAN = float("nan")


def refused(error, match, function, *args, **kwargs):
    with pytest.raises(error, match=match):
        function(*args, **kwargs)


# --- switching: the damper, the modes, the simulation ------------------------------------

@pytest.mark.parametrize("args, error, match", [
    (("on-off", 0.3, 0.1, -1.0, 2000.0, 1.0), ValueError, r"^coff must not be negative; got -1.0"),
    (("on-off", 0.3, 0.1, 200.0, -5.0, 1.0), ValueError, r"^con must not be negative"),
    (("on-off", 0.3, 0.1, 200.0, 100.0, 1.0), ValueError, r"^con must not be below coff \(con < coff\); got 100.0"),
    (("on-off", 0.3, 0.1, 200.0, 2000.0, 1.5), ValueError, r"^alpha must lie in \[0, 1\]; got 1.5"),
    (("on-off", 0.3, 0.1, 200.0, 2000.0, NAN), ValueError, r"^alpha is NaN"),
    (("on-off", NAN, 0.1, 200.0, 2000.0, 1.0), ValueError, r"^v2 is NaN"),
    (("continuous", 0.3, [0.1, np.inf], 200.0, 2000.0, 1.0), ValueError, r"^v1 is infinite; got inf at flat index 1"),
    (("on-off", "0.3", 0.1, 200.0, 2000.0, 1.0), TypeError, r"^v2 must be a real number"),
    (("on-off", 0.3, 0.1, 200.0, 2000.0 + 1j, 1.0), TypeError, r"^con must be a real number"),
    (("on-off", 0.3, 0.1, None, 2000.0, 1.0), TypeError, r"^coff must be a real number"),
    (("sky", 0.3, 0.1, 200.0, 2000.0, 1.0), ValueError, r"unknown policy 'sky'"),
])
def test_damper_forces_refuses_bad_dampers_by_name(args, error, match):
    refused(error, match, sw.damper_forces, *args)


def test_damper_forces_still_give_the_formulas_of_the_module_docstring():
    v2, v1, coff, con, alpha = 0.3, 0.1, 200.0, 2000.0, 0.25
    fs, fu = sw.damper_forces("linear", v2, v1, coff, con, alpha)
    assert float(fs) == pytest.approx(-coff * (v2 - v1) - alpha * (con - coff) * v2, rel=1e-15)
    assert float(fu) == pytest.approx(coff * (v2 - v1) - (1 - alpha) * (con - coff) * v1, rel=1e-15)
    fs, fu = sw.damper_forces("on-off", v2, v1, coff, con, 1.0)  # (2.11): v2 v21 >= 0, on
    assert (float(fs), float(fu)) == pytest.approx((-con * 0.2, con * 0.2), rel=1e-15)


@pytest.mark.parametrize("index, value, error, match", [
    (0, 0.0, ValueError, r"^ms must be positive; got 0.0"),
    (1, -36.0, ValueError, r"^mu must be positive"),
    (2, NAN, ValueError, r"^ks is NaN"),
    (3, np.inf, ValueError, r"^ku is infinite"),
    (4, -1.0, ValueError, r"^coff must not be negative"),
    (5, 100.0, ValueError, r"^con must not be below coff"),
    (6, 2.0, ValueError, r"^alpha must lie in \[0, 1\]"),
    (6, NAN, ValueError, r"^alpha is NaN"),
    (0, "240", TypeError, r"^ms must be a real number"),
    (0, [240.0, 250.0], TypeError, r"^ms must be one real number"),
])
def test_mode_matrices_refuse_a_bad_car_by_name(index, value, error, match):
    args = list(CAR)
    args[index] = value
    refused(error, match, sw.mode_matrices, "linear", *args)


def test_mode_matrices_refuse_a_bad_lag_by_name():
    refused(ValueError, r"^lag must be a non-negative finite time constant", sw.mode_matrices, "linear", *CAR, lag=-1.0)
    refused(ValueError, r"^lag must be a non-negative", sw.mode_matrices, "linear", *CAR, lag=NAN)
    refused(TypeError, r"^lag must be a real number", sw.mode_matrices, "linear", *CAR, lag="0.01")


def test_mode_matrices_still_are_3_6():
    ms, mu, ks, ku, coff, con, alpha = CAR
    a = sw.mode_matrices("linear", *CAR)[0]
    expected = np.array([
        [0.0, 1.0, 0.0, -1.0],
        [-ks / ms, -(coff + alpha * (con - coff)) / ms, 0.0, coff / ms],
        [0.0, 0.0, 0.0, 1.0],
        [ks / mu, coff / mu, -ku / mu, -(coff + (1 - alpha) * (con - coff)) / mu],
    ])
    assert np.allclose(a, expected, rtol=1e-15, atol=0.0)


@pytest.mark.parametrize("kwargs, error, match", [
    ({"step": 2.0}, ValueError, r"^step 2.0 s is too coarse for the exact integration"),
    ({"step": 5.0}, ValueError, r"^step 5.0 s is too coarse"),
    ({"step": 1e-9}, ValueError, r"^steps per chain is too large"),
    ({"step": 0.0}, ValueError, r"^step must be positive"),
    ({"step": NAN}, ValueError, r"^step is NaN"),
    ({"step": "1e-3"}, TypeError, r"^step must be a real number"),
    ({"duration": 1e9}, ValueError, r"^steps per chain is too large"),
    ({"duration": -1.0}, ValueError, r"^duration must be positive"),
    ({"duration": np.inf}, ValueError, r"^duration is infinite"),
    ({"chains": 2}, ValueError, r"^chains must lie in \[3, 4096\]"),
    ({"chains": 10 ** 6}, ValueError, r"^chains must lie in \[3, 4096\]"),
    ({"chains": 8.0}, TypeError, r"^chains must be an integer"),
    ({"chains": 4096, "duration": 2.5e5}, ValueError, r"^steps over all chains is too large"),
    ({"S0": -1.0}, ValueError, r"^S0 must not be negative"),
    ({"S0": "1"}, TypeError, r"^S0 must be a real number"),
    ({"burn_in": -1.0}, ValueError, r"^burn_in must not be negative"),
    ({"burn_in": 1e5}, ValueError, r"^steps per chain is too large"),
    ({"lag": -0.01}, ValueError, r"^lag must be a non-negative"),
])
def test_random_road_rms_refuses_what_would_run_forever_or_answer_wrongly(kwargs, error, match):
    refused(error, match, sw.random_road_rms, "linear", *CAR, **{"duration": 8000.0, "chains": 8, **kwargs})


def test_random_road_rms_refuses_a_bad_car_by_name():
    refused(ValueError, r"^ms must be positive", sw.random_road_rms, "linear", -240.0, *CAR[1:], duration=60.0)


def test_simulate_bounds_its_history():
    refused(ValueError, r"^time points is too large", sw.simulate, "linear", *CAR, duration=1e4, step=1e-3)
    refused(ValueError, r"^step 1.0 s is too coarse", sw.simulate, "linear", *CAR, duration=100.0, step=1.0)
    refused(TypeError, r"^duration must be a real number", sw.simulate, "linear", *CAR, duration=None)


def test_a_coarse_step_within_the_limit_still_gives_the_closed_form():
    """The issue's call (duration 8000 s, 8 chains) at 10 ms instead of 2 s: the linear
    model is exact at any step the limit admits, so the simulated mean squares agree
    with the closed forms within their uncertainty (the tire's closed form is 0.111
    where 2 s gave 5.94)."""
    r = sw.random_road_rms("linear", *CAR, duration=8000.0, step=1e-2, chains=8)
    closed = mean_square(*CAR)
    exact = {k: float(closed[k]) for k in ("acceleration", "suspension", "tire")}
    exact["weighted_acceleration"] = float(comfort.linear_weighted_acceleration(*CAR))
    for key, value in exact.items():
        assert abs(r[key] - value) < 4 * r["uncertainty"][key], key
        assert r["uncertainty"][key] < 0.05 * value, key


def test_step_limit_is_where_the_exact_discretisation_stays_exact():
    """At ``step * rho = STEP_LIMIT`` Van Loan's step covariance still satisfies the
    Lyapunov identity ``Q = P - Phi P Phi^T`` (P the stationary covariance) to 1e-8 for
    the Table 3.1 car with a 10 ms lag (the worst case measured); six times further it
    is off by more than 1e-6, which is why coarser steps are refused."""
    a = sw.mode_matrices("linear", *CAR, lag=0.01)[0]
    b = np.zeros(a.shape[0])
    b[2] = -1.0
    big, bb, _ = comfort.augmented_with_wk(a, b, a[1])
    rho = float(np.max(np.abs(np.linalg.eigvals(big))))
    p = scipy.linalg.solve_continuous_lyapunov(big, -2 * math.pi * np.outer(bb, bb))
    scale = np.sqrt(np.outer(np.diag(p), np.diag(p)))

    def error(step):
        phi, q = simulator.exact_discretisation(big, bb, step, 2 * math.pi)
        return float(np.max(np.abs(q - (p - phi @ p @ phi.T)) / scale))

    limit = simulator.STEP_LIMIT / rho
    assert error(limit) < 1e-8
    assert error(6 * limit) > 1e-6
    sw.make_point("linear", *CAR, lag=0.01)  # and the simulator takes the limit, refuses beyond
    batch = simulator.Batch([sw.make_point("linear", *CAR, lag=0.01)], sw.decision, step=0.99 * limit, chains=3,
                            levels=1)
    assert batch.step == pytest.approx(0.99 * limit)
    with pytest.raises(ValueError, match="too coarse for the exact integration"):
        simulator.Batch([sw.make_point("linear", *CAR, lag=0.01)], sw.decision, step=1.01 * limit, chains=3)


# --- quarter_car: damping, frequencies, the ideal dampers ------------------------------------

@pytest.mark.parametrize("args, error, match", [
    ((-0.1, 240.0, 16000.0), ValueError, r"^zeta must not be negative; got -0.1"),
    (([0.1, NAN], 240.0, 16000.0), ValueError, r"^zeta is NaN; got nan at flat index 1"),
    ((0.1, 0.0, 16000.0), ValueError, r"^ms must be positive; got 0.0"),
    ((0.1, 240.0, -1.0), ValueError, r"^ks must be positive"),
    ((0.1, 240.0, NAN), ValueError, r"^ks is NaN"),
    (("0.1", 240.0, 16000.0), TypeError, r"^zeta must be a real number"),
    ((0.1, 240.0 + 5j, 16000.0), TypeError, r"^ms must be a real number"),
])
def test_damping_coefficient_refuses_by_name(args, error, match):
    refused(error, match, quarter_car.damping_coefficient, *args)


def test_damping_coefficient_is_still_2_zeta_sqrt_ks_ms():
    assert float(quarter_car.damping_coefficient(0.25, 240.0, 16000.0)) == pytest.approx(
        2 * 0.25 * math.sqrt(240.0 * 16000.0), rel=1e-15)
    assert quarter_car.damping_coefficient([0.0, 0.5], 240.0, 16000.0).tolist() == pytest.approx(
        [0.0, math.sqrt(240.0 * 16000.0)], rel=1e-15)


@pytest.mark.parametrize("index, value, error, match", [
    (0, 0.0, ValueError, r"^ms must be positive; got 0.0"),
    (1, -36.0, ValueError, r"^mu must be positive"),
    (2, NAN, ValueError, r"^ks is NaN"),
    (3, -1.0, ValueError, r"^ku must be positive"),
    (3, "160000", TypeError, r"^ku must be a real number"),
])
def test_natural_frequencies_refuse_by_name(index, value, error, match):
    args = list(CAR[:4])
    args[index] = value
    refused(error, match, quarter_car.natural_frequencies, *args)


@pytest.mark.parametrize("car", [CAR[:4], (240.0, 36.0, 16000.0, 1.6e9), (1e3, 1e-3, 1.0, 1e6)])
def test_natural_frequencies_are_the_undamped_eigenvalues(car):
    ms, mu, ks, ku = car
    m = np.diag([ms, mu])
    k = np.array([[ks, -ks], [-ks, ks + ku]])
    w2 = np.sort(scipy.linalg.eigh(k, m, eigvals_only=True))
    w = quarter_car.natural_frequencies(*car)
    assert (w["body"], w["wheel"]) == pytest.approx(tuple(np.sqrt(w2)), rel=1e-12)
    assert w["sprung"] == pytest.approx(math.sqrt(ks / ms), rel=1e-15)


def test_ideal_damper_refuses_by_name():
    refused(ValueError, r"^zeta must not be negative", quarter_car.ideal_damper, "skyhook", -0.3)
    refused(ValueError, r"^zeta is NaN", quarter_car.ideal_damper, "passive", NAN)
    refused(ValueError, r"^alpha must lie in \[0, 1\]; got 1.5", quarter_car.ideal_damper, "hybrid", 0.3, alpha=1.5)
    refused(ValueError, r"^alpha is NaN", quarter_car.ideal_damper, "hybrid", 0.3, alpha=NAN)
    refused(ValueError, r"unknown policy 'sky'", quarter_car.ideal_damper, "sky", 0.3)
    refused(ValueError, r"^ms must be positive", quarter_car.ideal_damper, "hybrid", 0.3,
            car={"ms": -240.0, "ks": 16000.0})
    refused(ValueError, r"car must give ms and ks", quarter_car.ideal_damper, "hybrid", 0.3, car={"ms": 240.0})
    refused(TypeError, r"^zeta must be", quarter_car.ideal_damper, "hybrid", [0.3, 0.4])


def test_ideal_damper_still_gives_2_2():
    c = 2 * 0.3 * math.sqrt(240.0 * 16000.0)
    assert quarter_car.ideal_damper("hybrid", 0.3, alpha=0.25, car=quarter_car.TABLE_3_1) == pytest.approx(
        {"coff": 0.0, "con": c, "alpha": 0.25}, rel=1e-15)
    assert quarter_car.ideal_damper("passive", 0.3, car=quarter_car.TABLE_3_1) == pytest.approx(
        {"coff": c, "con": c, "alpha": 0.5}, rel=1e-15)


# --- full_car: the chuck hole ---------------------------------------------------------------

def test_chuck_hole_response_bounds_its_grid():
    refused(ValueError, r"^t_end / max_step is too large", full_car.chuck_hole_response, "passive", max_step=1e-9)
    refused(ValueError, r"^t_end / max_step is too large", full_car.chuck_hole_response, "passive", t_end=1e4)
    refused(ValueError, r"^max_step must be positive", full_car.chuck_hole_response, "passive", max_step=-1e-3)
    refused(ValueError, r"^t_end is NaN", full_car.chuck_hole_response, "passive", t_end=NAN)
    refused(TypeError, r"^max_step must be a real number", full_car.chuck_hole_response, "passive", max_step="1e-3")


def test_chuck_hole_grid_is_sampling_only():
    """The integration is exact at any grid: a grid 40 times coarser gives the same
    values at the times the two share, the breakpoints (round-off apart)."""
    fine = full_car.chuck_hole_response("hybrid", t_end=0.4, max_step=5e-4)
    coarse = full_car.chuck_hole_response("hybrid", t_end=0.4, max_step=2e-2)
    common, i_fine, i_coarse = np.intersect1d(np.round(fine["time"], 12), np.round(coarse["time"], 12),
                                              return_indices=True)
    assert len(common) >= 6  # the breakpoints of the hole and the ends
    for key in ("pitch", "roll", "seat_acceleration", "rear_right_suspension"):
        scale = np.max(np.abs(fine[key]))
        assert np.max(np.abs(fine[key][i_fine] - coarse[key][i_coarse])) < 1e-9 * scale, key


# --- peaks: the mixed semiactive optimum --------------------------------------------------------

@pytest.mark.parametrize("kwargs, error, match", [
    ({"grid": 1}, ValueError, r"^grid must lie in \[2, 101\]; got 1"),
    ({"grid": 1000}, ValueError, r"^grid must lie in \[2, 101\]"),
    ({"grid": 21.0}, TypeError, r"^grid must be an integer"),
    ({"reference_cs": -1.0}, ValueError, r"^reference_cs must be positive; got -1.0"),
    ({"reference_cs": NAN}, ValueError, r"^reference_cs is NaN"),
    ({"reference_cs": "980"}, TypeError, r"^reference_cs must be a real number"),
    ({"peak_limit": 0.0}, ValueError, r"^peak_limit must be positive"),
    ({"ms": -240.0}, ValueError, r"^ms must be positive"),
    ({"ku": NAN}, ValueError, r"^ku is NaN"),
])
def test_mixed_semiactive_damping_refuses_by_name(kwargs, error, match):
    args = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0, "peak_limit": 30.0, **kwargs}
    refused(error, match, peaks.mixed_semiactive_damping, **args)
