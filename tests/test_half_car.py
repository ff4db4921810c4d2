"""generated.half_car (issue 24 item 5): the pitch-plane car on one road, the rear wheel
a wheelbase behind, against the physics written out independently
(tests/half_car_reference.py: equations of motion by hand, the ISO 2631 Wk filter
from its constants, composite Gauss-Legendre quadrature of |H_f + H_r e^(-jw tau)|^2
with QAWF tails), and against SciPy's Lyapunov solver in the limit speed -> inf."""
import numpy as np
import pytest
import scipy.linalg

import half_car_reference as physics
from generated import half_car

NOMINAL = {name: half_car.parameters()[name] for name in half_car.PARAMETERS}
PASSIVE = {**NOMINAL, "cofff": 1290.0, "conf": 1290.0, "coffr": 1620.0, "conr": 1620.0}


@pytest.fixture(scope="module")
def quadrature():
    cache = {}

    def get(point, speed):
        key = (tuple(sorted(point.items())), speed)
        if key not in cache:
            cache[key] = physics.mean_squares(point, speed)
        return cache[key]
    return get


def test_every_response_is_returned_and_finite_on_one_road():
    got = half_car.mean_square(**NOMINAL, speed=20.0)
    assert set(got) == set(physics.RESPONSES) == set(half_car.RESPONSES)
    assert all(np.isfinite(v) and v > 0 for v in got.values())
    assert "symbolic size" in half_car.__doc__


@pytest.mark.parametrize("point", [NOMINAL, PASSIVE], ids=["hybrid", "passive"])
@pytest.mark.parametrize("speed", [8.0, 33.3])
def test_delayed_mean_squares_match_the_quadrature_of_the_physics(point, speed, quadrature):
    got = half_car.mean_square(**point, speed=speed)
    want = quadrature(point, speed)
    for name in physics.RESPONSES:
        assert got[name] == pytest.approx(want[name], rel=1e-9), name


def test_high_speed_is_the_undelayed_single_input(quadrature):
    """speed -> inf: both wheels meet the profile at once; the quadrature with one
    summed input, and one SciPy Lyapunov solve with the road columns summed."""
    got = half_car.mean_square(**NOMINAL, speed=1e12)
    want = quadrature(NOMINAL, np.inf)
    A, B, C, D = half_car.state_space(**NOMINAL)
    b = B.sum(axis=1)
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(b, b))
    for name in physics.RESPONSES:
        assert got[name] == pytest.approx(want[name], rel=1e-9), name
        if name in C:
            assert got[name] == pytest.approx(2 * np.pi * C[name][0] @ P @ C[name][0], rel=1e-9), name


def test_vanishing_speed_gives_the_independent_roads(quadrature):
    """speed -> 0: the delay grows without bound and the cross term decays: the two
    wheels see independent roads."""
    want = quadrature(NOMINAL, None)
    got = half_car.mean_square(**NOMINAL, speed=1e-6)
    for name in physics.RESPONSES:
        assert got[name] == pytest.approx(want[name], rel=1e-9), name


def test_mean_squares_scale_with_s0_and_broadcast_over_speeds():
    speeds = np.array([10.0, 20.0, 30.0])
    got = half_car.mean_square(**NOMINAL, speed=speeds, S0=2.5e-4)
    for k, v in enumerate(speeds):
        one = half_car.mean_square(**NOMINAL, speed=float(v))
        for name in half_car.RESPONSES:
            assert got[name].shape == (3,)
            assert got[name][k] == pytest.approx(2.5e-4 * one[name], rel=1e-13)


@pytest.mark.parametrize("bad", [0.0, -3.0, float("nan"), float("inf")])
def test_a_speed_not_positive_and_finite_is_refused_by_name(bad):
    with pytest.raises(ValueError, match="speed"):
        half_car.mean_square(**NOMINAL, speed=bad)


def test_an_unknown_tracks_model_is_refused_by_name():
    with pytest.raises(ValueError, match="tracks"):
        half_car.mean_square(**NOMINAL, speed=20.0, tracks="coherent")
