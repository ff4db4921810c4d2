"""The literature's policies written from a model's state space (issue 23.3,
studies.model_dampers.literature_law): on the thesis car they are the thesis car's laws
(damper_policies' hand-written ones); on the seat car the ADD's sliding mode is its body's
free-body balance and the clipped LQR gain minimises its LQ cost (Lyapunov solves)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

import generated.quarter_car as quarter_car
import generated.quarter_car_seat as seat
import studies.damper_policies as policies
import studies.switching as sw
from studies import model_dampers, simulator

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}
SEAT = {"mp": 80.0, "kp": 5e4, "cp": 1000.0}


@pytest.mark.parametrize("weights", [None, (2.0, 0.5, 0.1)])
@pytest.mark.parametrize("policy", policies.LITERATURE_POLICIES)
def test_laws_from_the_state_space_are_the_thesis_cars(policy, weights):
    """Tension row, decision law (the acceleration read, the crossover) and mode tables
    against damper_policies (_tension, decision_law, mode_matrices)."""
    values = {**CAR, **B_DAMPERS, "alpha": 1.0}
    law = model_dampers.literature_law(quarter_car, policy, values, weights)
    written = policies._tension(policy, *CAR.values(), 0.0, weights)
    assert np.allclose(law["tension"], written, rtol=1e-9, atol=1e-9 * np.max(np.abs(written)))
    crossover = policies.SH_ADD_CROSSOVER * math.sqrt(CAR["ks"] / CAR["ms"])
    assert law["crossover"] == pytest.approx(crossover, rel=1e-12)
    rows, limits = policies.decision_law(policy, *CAR.values(), **B_DAMPERS, crossover=crossover, weights=weights)
    assert np.allclose(law["acceleration"], rows[0], rtol=1e-12, atol=1e-12 * np.max(np.abs(rows[0])))
    element = model_dampers.semiactive_element(quarter_car, values)
    modes = model_dampers._literature_modes(element, law["tension"])
    expected = policies.mode_matrices(policy, *CAR.values(), **B_DAMPERS, alpha=1.0, weights=weights)
    assert np.max(np.abs(modes - expected)) <= 1e-9 * np.max(np.abs(expected))


@pytest.mark.parametrize("policy", ["add", "clipped-lqr"])
def test_a_thesis_car_point_built_from_the_state_space_agrees_with_random_road_rms(policy):
    point = model_dampers.model_point(quarter_car, policy, {**CAR, **B_DAMPERS, "alpha": 1.0}, seed=(1, 2))
    r = simulator.run([point], policies.decision, step=1e-3, chains=16, levels=2, first=48.0, fine=12.0, cap=48.0)[0]
    other = sw.random_road_rms(policy, **CAR, **B_DAMPERS, alpha=1.0, duration=48.0, seed=9)
    for key in ("acceleration", "weighted_acceleration", "suspension", "tire"):
        assert abs(r["mean"][key] - other[key]) < 4 * math.hypot(r["se"][key], other["uncertainty"][key]), key


def test_the_seat_cars_add_is_its_body_balance():
    """The sliding mode a = 0 of the seat car's body: T = -ks x1 - cp v2 + kp x5 + cp v6
    (state [x1, v2, x3, v1, x5, v6]; the body's free-body forces), and the cost scales are
    ks/ms and ku/ms."""
    law = model_dampers.literature_law(seat, "add", {**CAR, **B_DAMPERS, "alpha": 1.0, **SEAT})
    assert np.allclose(law["tension"], [-CAR["ks"], -SEAT["cp"], 0.0, 0.0, SEAT["kp"], SEAT["cp"]], rtol=1e-12,
                       atol=1e-9)
    assert law["sigma_s"] == pytest.approx(CAR["ks"] / CAR["ms"], rel=1e-12)
    assert law["sigma_t"] == pytest.approx(CAR["ku"] / CAR["ms"], rel=1e-12)


def test_the_seat_cars_clipped_lqr_gain_minimises_its_lq_cost():
    """The stationary LQ cost of the active law T = K x on the seat car (Lyapunov solve of the
    closed loop) is not lowered by perturbing K in any of 40 random directions."""
    values = {**CAR, **B_DAMPERS, "alpha": 1.0, **SEAT}
    law = model_dampers.literature_law(seat, "clipped-lqr", values)
    element = model_dampers.semiactive_element(seat, values)
    a0, (b2, b1), (r2, _) = element["undamped"], element["forces"].T, element["velocities"]
    beta = b2 - b1
    _, _, c, _ = seat.state_space(**values)
    s_row, t_row = (np.asarray(c[k], dtype=float).reshape(-1) for k in ("suspension", "tire"))
    q_s, q_t, r = policies.LQR_WEIGHTS
    g = r2 @ beta
    road = element["road"]

    def cost(k):
        closed = a0 - np.outer(beta, k)
        x = scipy.linalg.solve_continuous_lyapunov(closed, -np.outer(road, road))
        acc = r2 @ a0 - g * k
        q = (np.outer(acc, acc) + q_s * law["sigma_s"] ** 2 * np.outer(s_row, s_row)
             + q_t * law["sigma_t"] ** 2 * np.outer(t_row, t_row) + r * g * g * np.outer(k, k))
        return float(np.trace(q @ x))

    best = cost(law["tension"])
    rng = np.random.default_rng(3)
    for _ in range(40):
        direction = rng.standard_normal(6) * np.abs(law["tension"]).max() * 1e-3
        assert cost(law["tension"] + direction) >= best * (1 - 1e-12)


def test_the_seat_cars_literature_policies_run_and_lagged_ones_are_refused():
    r = model_dampers.model_road_rms(seat, "sh-add", {**B_DAMPERS, "alpha": 1.0}, acceleration="seat_acceleration",
                                     duration=16.0)
    assert r["seat_acceleration"] > 0 and r["converged"]
    with pytest.raises(ValueError, match="ideal damper"):
        model_dampers.model_road_rms(seat, "clipped-lqr", coefficient_lag=0.01, duration=10.0)
