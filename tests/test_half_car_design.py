"""The half car's joint passive damping design (``optimal_passive_damping``: front and
rear ``coff = con`` per axle, at a speed, the wheelbase delay exact) against an
independent optimum: ``scipy.optimize.minimize`` on mean squares from the equations of
motion written by hand (``tests/half_car_reference.py``'s ``M, C, K``), a SciPy
Lyapunov solve per wheel, a Sylvester solve for the cross term and ``expm`` of the
delay, the ISO 2631-1 Wk filter realised from its factors in series."""
import math

import numpy as np
import pytest
import scipy.linalg
import scipy.optimize
import scipy.signal

import half_car_reference as physics
from generated import half_car

SPEED = 20.0  # m/s
CAR = [name for name in half_car.PARAMETERS if name[:3] not in ("cof", "con") and name != "alpha"]


def _wk_factors():
    """The four factors of ``half_car_reference.wk`` as ``(numerator, denominator)``
    in s (highest power first): high pass, low pass, transition, step."""
    w = {k: 2 * math.pi * f for k, f in dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, f5=2.37, f6=3.35).items()}
    q4, q5, q6 = 0.63, 0.91, 0.91
    return [([1.0, 0.0, 0.0], [1.0, math.sqrt(2) * w["f1"], w["f1"] ** 2]),
            ([w["f2"] ** 2], [1.0, math.sqrt(2) * w["f2"], w["f2"] ** 2]),
            ([1 / w["f3"], 1.0], [1 / w["f4"] ** 2, 1 / (q4 * w["f4"]), 1.0]),
            (list(np.array([1 / w["f5"] ** 2, 1 / (q5 * w["f5"]), 1.0]) * (w["f5"] / w["f6"]) ** 2),
             [1 / w["f6"] ** 2, 1 / (q6 * w["f6"]), 1.0])]


def _system(p, name):
    """``A, b_front, b_rear, c`` of response ``name`` per m/s of road velocity: states
    ``e = q - q_rigid(r)`` (the coordinates less the spring-free pose on the road
    heights) and ``q'``, so that ``A`` is Hurwitz and no road height is a state."""
    M, C, K, _, _ = physics.matrices(p)
    L = p["lf"] + p["lr"]
    R = np.array([[1 - p["lf"] / L, p["lf"] / L], [-1 / L, 1 / L], [1.0, 0.0], [0.0, 1.0]])
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((4, 4)), np.eye(4)], [-Minv @ K, -Minv @ C]])
    B = np.vstack([-R, np.zeros((4, 2))])
    acc = np.hstack([-Minv @ K, -Minv @ C])  # q'' in the states
    rows = {"front_tire": np.eye(8)[2], "rear_tire": np.eye(8)[3],
            "seat_weighted_acceleration": acc[0] - p["xd"] * acc[1]}
    c = rows[name]
    if name == "seat_weighted_acceleration":  # each factor of Wk in series, in turn
        for numerator, denominator in _wk_factors():
            Aw, Bw, Cw, Dw = scipy.signal.tf2ss(numerator, denominator)
            n, m = Aw.shape[0], A.shape[0]
            A = np.block([[A, np.zeros((m, n))], [Bw @ c[None, :], Aw]])
            B = np.vstack([B, np.zeros((n, 2))])
            c = np.concatenate([Dw[0, 0] * c, Cw[0]])
    return A, B[:, 0], B[:, 1], c


def reference(p, name, speed):
    """``E[y^2]`` at ``S0 = 1``: ``2 pi c (P_ff + P_rr + e^(A tau) X + (e^(A tau) X)^T) c^T``."""
    A, bf, br, c = _system(p, name)
    tau = (p["lf"] + p["lr"]) / speed
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(bf, bf) - np.outer(br, br))
    X = scipy.linalg.solve_sylvester(A, A.T, -np.outer(bf, br))
    cross = scipy.linalg.expm(A * tau) @ X
    return 2 * np.pi * float(c @ (P + cross + cross.T) @ c)


def _point(csf, csr):
    """The nominal car with passive dampers ``csf`` front and ``csr`` rear, N s/m."""
    return dict(half_car.parameters(), cofff=csf, conf=csf, coffr=csr, conr=csr)


def test_the_reference_is_the_generated_mean_square_at_the_nominal_car():
    """The hand-written reference and the module agree on the mean squares first."""
    p = _point(1290.0, 1620.0)
    got = half_car.mean_square(*[p[n] for n in half_car.PARAMETERS], SPEED)
    for name in ("front_tire", "rear_tire", "seat_weighted_acceleration"):
        assert got[name] == pytest.approx(reference(p, name, SPEED), rel=1e-9)


@pytest.mark.parametrize("name", ["seat_weighted_acceleration", "front_tire", "rear_tire"])
def test_the_joint_optimum_is_scipy_minimize_on_the_independent_mean_square(name):
    nominal = half_car.parameters()
    found = half_car.optimal_passive_damping(*[nominal[n] for n in CAR], SPEED)[name]
    x = np.array([float(found["csf"]), float(found["csr"])])
    assert np.all((x > 50.0) & (x < 9000.0))  # an interior optimum

    scale = reference(_point(1000.0, 1000.0), name, SPEED)

    def objective(u):  # in ln x, relative to the index at 1000 N s/m each
        return reference(_point(*np.exp(u)), name, SPEED) / scale
    best = None
    for start in ([np.log(500.0), np.log(500.0)], [np.log(2500.0), np.log(2500.0)]):
        r = scipy.optimize.minimize(objective, start, method="Nelder-Mead",
                                    options={"xatol": 1e-8, "fatol": 1e-11, "maxiter": 2000})
        if best is None or r.fun < best.fun:
            best = r
    assert best.success
    assert x == pytest.approx(np.exp(best.x), rel=1e-4)
    assert float(found["mean_square"]) == pytest.approx(best.fun * scale, rel=1e-8)


@pytest.mark.parametrize("speed", [0.0, -3.0, np.inf, np.nan])
def test_a_speed_not_positive_and_finite_is_refused_by_name(speed):
    nominal = half_car.parameters()
    with pytest.raises(ValueError, match="speed"):
        half_car.optimal_passive_damping(*[nominal[n] for n in CAR], speed)
    with pytest.raises(ValueError, match="speed"):
        half_car.pareto_passive_damping(*[nominal[n] for n in CAR], speed, "front_tire", "rear_tire", n=3)


def test_a_missing_speed_or_unknown_tracks_is_refused_by_name():
    nominal = half_car.parameters()
    with pytest.raises(TypeError, match="speed"):
        half_car.optimal_passive_damping(*[nominal[n] for n in CAR])
    with pytest.raises(ValueError, match="tracks"):
        half_car.optimal_passive_damping(*[nominal[n] for n in CAR], SPEED, tracks="parallel")


def test_the_pareto_front_runs_from_one_optimum_to_the_other():
    """The ends of the front are the two joint optima (a weight of 0 drops an index,
    which is inf far out in the search box), the indices trade monotonically."""
    nominal = half_car.parameters()
    args = [nominal[n] for n in CAR]
    optima = half_car.optimal_passive_damping(*args, SPEED)
    first, second = "seat_weighted_acceleration", "front_tire"
    front = half_car.pareto_passive_damping(*args, SPEED, first, second, n=3)
    assert float(front[first][0]) == pytest.approx(float(optima[first]["mean_square"]), rel=1e-9)
    assert float(front[second][-1]) == pytest.approx(float(optima[second]["mean_square"]), rel=1e-9)
    assert np.all(np.diff(front[first]) > 0) and np.all(np.diff(front[second]) < 0)


def test_a_single_variable_design_of_a_state_space_model_is_refused_by_name(tmp_path):
    """Only ``variables(...)`` designs are optimised on a numeric mean square; a
    ``passive(...)`` design of the half car names itself instead of vanishing."""
    from pathlib import Path

    from derive import build
    from derive.vocabulary import ModelError

    text = (Path(__file__).parent.parent / "models" / "half_car.py").read_text()
    start = text.index('    design={"passive_damping"')
    end = text.index("    source=", start)
    text = text[:start] + '    design={"front": passive(coff["front"], con["front"])},\n' + text[end:]
    path = tmp_path / "half_car.py"
    path.write_text(text)
    with pytest.raises(ModelError, match=r"design 'front': a state-space model .* takes only variables\(\.\.\.\)"):
        build.build(str(path), n_random=1)
