"""A vehicle small enough for closed forms (a rigid bar on two spring-damper wheels,
the rear one a wheelbase behind on the same track) gets the exact numeric evaluator
with ``speed`` and ``tracks`` (the engine's closed forms would treat its two roads as
independent and drop the delay silently), checked against SciPy's Lyapunov, Sylvester
and ``expm`` solvers on its own state space, written independently of the modal form."""
import numpy as np
import pytest
import scipy.linalg

from derive import indices, state_space_artifacts, verify
from derive import vocabulary as V


@pytest.fixture(scope="module")
def bar():
    m, iy = V.mass("m", 100, 1000, 500.0), V.inertia("Iy", 100, 1000, 400.0)
    k1, k2 = V.stiffness("k1", 1e4, 1e5, 3e4), V.stiffness("k2", 1e4, 1e5, 2.5e4)
    c1, c2 = V.damping("c1", 100, 3000, 900.0), V.damping("c2", 100, 3000, 1100.0)
    wheelbase = V.length("L", 1.0, 4.0, 2.8, "wheelbase")
    model = V.Model(
        name="bar", title="a bar on two wheels",
        bodies={"b": V.rigid_body(m, pitch_inertia=iy, points={"f": (wheelbase / 2, 0), "r": (-wheelbase / 2, 0)})},
        roads=[V.road("front", "t"), V.road("rear", "t", behind=wheelbase)],
        elements=[V.spring(k1, "b.f", "front"), V.damper(c1, "b.f", "front"),
                  V.spring(k2, "b.r", "rear"), V.damper(c2, "b.r", "rear")],
        responses={"heave_velocity": V.velocity("b.heave"), "pitch_velocity": V.velocity("b.pitch")},
        parameters=[m, iy, k1, k2, c1, c2, wheelbase])
    der = indices.derive(model)
    return der, verify.load(state_space_artifacts.module(der).text, "generated.bar")


def test_a_vehicle_within_the_symbolic_limits_gets_the_numeric_evaluator(bar):
    der, module = bar
    assert der.transfer is None and "geometry" in der.why_no_closed_forms
    assert indices.symbolic_size(der.state_space) <= indices.SYMBOLIC_SIZE
    assert "speed" in module.mean_square.__code__.co_varnames


@pytest.mark.parametrize("speed", [3.0, 25.0])
def test_its_delayed_mean_squares_match_scipy_sylvester_and_expm(bar, speed):
    _, module = bar
    point = (500.0, 400.0, 3e4, 2.5e4, 900.0, 1100.0, 2.8)
    A, B, C, D = module.state_space(*point)
    assert B.shape[1] == 2  # the road velocities, front then rear
    front, rear = B[:, 0], B[:, 1]
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(front, front) - np.outer(rear, rear))
    X = scipy.linalg.solve_sylvester(A, A.T, -np.outer(front, rear))
    cross = scipy.linalg.expm(A * 2.8 / speed) @ X
    P = P + cross + cross.T
    got = module.mean_square(*point, speed)
    for name in ("heave_velocity", "pitch_velocity"):
        assert got[name] == pytest.approx(2 * np.pi * C[name][0] @ P @ C[name][0], rel=1e-10), name
