"""Real dampers in every generated model (studies/model_dampers.py, issue 23) against
independent computations: the thesis car's hand-written mode tables (mode_matrices), the
seat car's equations of motion written out here from its physics, and the generated
closed forms (mean_square) of the seat and inerter cars."""
from __future__ import annotations

import math

import numpy as np
import pytest

import generated.quarter_car as quarter_car
import generated.quarter_car_inerter as inerter
import generated.quarter_car_seat as seat
import studies.damper_policies as policies
from studies import model_dampers

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
SEAT = {"mp": 80.0, "kp": 5e4, "cp": 1000.0}
MEASURED = ("seat_acceleration", "seat_weighted_acceleration", "suspension", "tire")


@pytest.mark.parametrize("lag", [0.0, 0.01])
@pytest.mark.parametrize("policy", policies.ALL_POLICIES)
def test_modes_built_from_the_generated_state_space_are_the_thesis_cars_mode_matrices(policy, lag):
    for alpha in (0.0, 0.3, 1.0):
        built = model_dampers.model_modes(quarter_car, policy, {**CAR, **B_DAMPERS, "alpha": alpha}, lag=lag)
        written = policies.mode_matrices(policy, **CAR, **B_DAMPERS, alpha=alpha, lag=lag)
        assert built.shape == written.shape
        assert np.max(np.abs(built - written)) <= 1e-14 * np.max(np.abs(written))


def seat_car(c_between, sky_2=0.0, sky_1=0.0, ms=240.0, mu=36.0, ks=16000.0, ku=160000.0, mp=80.0, kp=5e4,
             cp=1000.0):
    """The seat car's state matrix from its free bodies, state [x1, v2, x3, v1, x5, v6]: travel,
    body velocity, tire deflection, wheel velocity, seat minus body, seat velocity; a damper
    c_between between body and wheel, sky dampers on body and wheel."""
    a = np.zeros((6, 6))
    a[0, 1], a[0, 3] = 1.0, -1.0
    a[2, 3] = 1.0
    a[4, 5], a[4, 1] = 1.0, -1.0
    # body: -ks x1 - c (v2 - v1) - sky_2 v2 + kp x5 + cp (v6 - v2)
    a[1] = np.array([-ks, -c_between - sky_2 - cp, 0.0, c_between, kp, cp]) / ms
    # wheel: ks x1 + c (v2 - v1) - ku x3 - sky_1 v1
    a[3] = np.array([ks, c_between, -ku, -c_between - sky_1, 0.0, 0.0]) / mu
    # seat: -kp x5 - cp (v6 - v2)
    a[5] = np.array([0.0, cp, 0.0, 0.0, -kp, -cp]) / mp
    return a


def test_the_seat_cars_modes_are_its_equations_of_motion():
    """on-off: coff or con between body and wheel; continuous: the (2.13) slots (coff plus the
    sky term on the body, the ground term on the wheel, both: as tensions of one damper);
    linear: the passive representation."""
    parameters = {**CAR, **B_DAMPERS, "alpha": 0.7, **SEAT}
    coff, con, alpha = 196.0, 2156.0, 0.7
    dc = con - coff
    onoff = model_dampers.model_modes(seat, "on-off", parameters)
    assert np.allclose(onoff[0], seat_car(coff), rtol=1e-13, atol=1e-12)
    assert np.allclose(onoff[4], seat_car(con), rtol=1e-13, atol=1e-12)
    linear = model_dampers.model_modes(seat, "linear", parameters)
    assert np.allclose(linear[0], seat_car(coff, alpha * dc, (1 - alpha) * dc), rtol=1e-13, atol=1e-12)
    assert np.allclose(linear[0], seat.state_space(**parameters)[0], rtol=1e-13, atol=1e-12)
    continuous = model_dampers.model_modes(seat, "continuous", parameters)
    both = seat_car(coff)
    both[1, 1] -= alpha * dc / 240.0   # the tension gains alpha dc v2 (sky term) ...
    both[3, 1] += alpha * dc / 36.0
    both[1, 3] += (1 - alpha) * dc / 240.0  # ... and -(1 - alpha) dc v1 (ground term)
    both[3, 3] -= (1 - alpha) * dc / 36.0
    assert np.allclose(continuous[3], both, rtol=1e-13, atol=1e-12)


def test_the_element_is_found_in_the_inerter_car_through_its_mass_matrix():
    """With an inerter b between the masses a force on the body also moves the wheel:
    [b2 b1] is the inverse of the mass matrix [[ms + b, -b], [-b, mu + b]] on the velocities."""
    element = model_dampers.semiactive_element(inerter, {"b": 60.0})
    m = np.array([[240.0 + 60.0, -60.0], [-60.0, 36.0 + 60.0]])
    forces = element["forces"][[1, 3]]  # rows of v2, v1
    assert np.allclose(forces, np.linalg.inv(m), rtol=1e-12)
    assert np.allclose(element["velocities"], [[0, 1, 0, 0], [0, 0, 0, 1]])


def test_the_seat_models_linear_policy_is_its_closed_form():
    r = model_dampers.model_road_rms(seat, "linear", {"alpha": 1.0}, acceleration="seat_acceleration",
                                     duration=64.0, seed=3)
    exact = seat.mean_square(**{**seat.NOMINAL, "alpha": 1.0})
    for key in MEASURED:
        assert abs(r[key] - float(exact[key])) < 3 * r["uncertainty"][key], key
        assert r["closed_form"][key] == pytest.approx(float(exact[key]), rel=1e-14)


@pytest.mark.parametrize("lag", [0.0, 0.01])
def test_a_real_damper_with_con_equal_coff_on_the_seat_model_is_the_passive_seat_car(lag):
    """con == coff: every mode is the passive damper, also the control variate, whose exact mean
    squares come back (the Lyapunov solution of the state-space-built modes and the layout's rows)
    and equal the generated closed form (without lag)."""
    cs = 980.0
    r = model_dampers.model_road_rms(seat, "on-off", {"coff": cs, "con": cs}, acceleration="seat_acceleration",
                                     duration=16.0, lag=lag)
    exact = seat.mean_square(**{**seat.NOMINAL, "coff": cs, "con": cs})
    for key in MEASURED:
        if lag == 0:
            assert r[key] == pytest.approx(float(exact[key]), rel=1e-9), key
        assert r["uncertainty"][key] <= 1e-9 * r[key]
    if lag:  # the series spring of the lagged damper stiffens the suspension: more seat acceleration
        assert r["seat_acceleration"] > 1.01 * float(exact["seat_acceleration"])


def test_the_inerter_car_with_con_equal_coff_is_its_passive_closed_form():
    """The inerter car's passive damper through the real-damper path: the exact mean squares of
    the state-space-built mode (and its layout) against the generated closed forms."""
    cs = 1500.0
    r = model_dampers.model_road_rms(inerter, "continuous", {"coff": cs, "con": cs, "b": 60.0}, duration=16.0)
    exact = inerter.mean_square(**{**inerter.NOMINAL, "coff": cs, "con": cs, "b": 60.0})
    for key in ("acceleration", "suspension", "tire"):
        assert r[key] == pytest.approx(float(exact[key]), rel=1e-9), key
    assert 0 < r["weighted_acceleration"] < r["acceleration"]


def test_on_off_skyhook_on_the_seat_model_against_the_best_passive_damper():
    """The seat model's real-damper result on a short road (the long one: ``python -m
    studies.model_dampers``): on-off skyhook at configuration B, the seat's rms acceleration
    under the best passive damper's (its closed form, from the generated optimum), and the
    dynamics independent of what is measured: the sprung-mass measurement gives the same travel
    and tire deflection within their errors."""
    common = dict(parameters={"alpha": 1.0}, duration=32.0, seed=1)
    r = model_dampers.model_road_rms(seat, "on-off", acceleration="seat_acceleration", **common)
    body = model_dampers.model_road_rms(seat, "on-off", acceleration="acceleration", **common)
    assert r["model"] == "quarter_car_seat" and r["converged"]
    for key in ("suspension", "tire"):  # (the Wk cascade's input shapes the noise factors: another road)
        assert abs(body[key] - r[key]) < 2 * math.hypot(body["uncertainty"][key], r["uncertainty"][key])
    assert body["acceleration"] != pytest.approx(r["seat_acceleration"], rel=0.05)
    for key in MEASURED:
        assert 0 < r["uncertainty"][key] < 0.15 * r[key]
    best = float(seat.optimal_passive_damping(*CAR.values(), *SEAT.values())["seat_acceleration"])
    passive = float(seat.mean_square(**{**seat.NOMINAL, "coff": best, "con": best})["seat_acceleration"])
    ratio = math.sqrt(r["seat_acceleration"] / passive)
    se = 0.5 * r["uncertainty"]["seat_acceleration"] / r["seat_acceleration"] * ratio
    assert ratio + 3 * se < 1.0  # skyhook beats every passive damper at the seat (0.68 +- 0.02 on 60 s)


def test_points_of_one_model_batched_together_are_their_separate_runs():
    """Two seat cars (other seat dampings: their own layouts) in one batch of the staged run,
    and each alone: the batch steps each point on its own road, so the records are equal."""
    from studies import simulation_runs, simulator
    from studies.damper_policies import decision

    points = [model_dampers.model_point(seat, "on-off", {"cp": cp, "alpha": 1.0}, "seat_acceleration", seed=k,
                                        burn_in=2.0) for k, cp in enumerate((1000.0, 1500.0))]
    assert len(simulation_runs._batches([0, 1], points, {0: 4, 1: 4}, 4096)) == 1
    together = simulator.run(points, decision, chains=4, first=4.0, fine=1.0, cap=4.0)
    for point, record in zip(points, together):
        alone = simulator.run([point], decision, chains=4, first=4.0, fine=1.0, cap=4.0)[0]
        assert alone["mean"] == record["mean"] and alone["residual"] == record["residual"]
    assert together[0]["mean"] != together[1]["mean"]


def test_literature_policies_and_unknown_names_are_refused_by_name():
    with pytest.raises(ValueError, match="thesis quarter car"):
        model_dampers.model_road_rms(seat, "add", lag=0.01, duration=10.0)
    with pytest.raises(ValueError, match="no response 'seat_jerk'"):
        model_dampers.model_road_rms(seat, "on-off", acceleration="seat_jerk", duration=10.0)
    with pytest.raises(ValueError, match="no parameter 'b'"):
        model_dampers.model_road_rms(seat, "on-off", {"b": 1.0}, duration=10.0)
    with pytest.raises(ValueError, match="no generated model"):
        model_dampers.model_road_rms("no_such_car", "on-off", duration=10.0)
    with pytest.raises(ValueError, match="several semiactive dampers"):
        model_dampers.model_road_rms("full_car", "on-off", duration=10.0)
    with pytest.raises(ValueError, match="cp must not be negative"):
        model_dampers.model_road_rms(seat, "on-off", {"cp": -1.0}, duration=10.0)


def test_the_thesis_car_through_the_model_front_door_is_random_road_rms():
    from studies.real_damper import random_road_rms

    r = model_dampers.model_road_rms(quarter_car, "on-off", {**CAR, **B_DAMPERS, "alpha": 1.0}, duration=8.0)
    direct = random_road_rms("on-off", **CAR, **B_DAMPERS, alpha=1.0, duration=8.0)
    assert all(r[k] == direct[k] for k in ("acceleration", "weighted_acceleration", "suspension", "tire"))
    assert math.isfinite(r["acceleration"])
