"""Damper models beyond the force lag (issue 23): a lag on the commanded coefficient and a
force limit (studies/damper_coefficient.py), against independent computations: the closed
forms of generated.quarter_car, the unlagged simulator (its own mode tables, another code
path), SciPy's matrix exponential, and solve_ivp of the damper's ODE written out here."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import studies.comfort as comfort
import studies.damper_coefficient as damper_coefficient
import studies.switching as sw
from generated.quarter_car import mean_square
from studies import simulator
from studies.real_damper import make_point

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
KEYS = ("acceleration", "suspension", "tire")


@pytest.mark.parametrize("policy, rel", [("on-off", 1e-4), ("clipped-lqr", 0.01)])
def test_a_vanishing_coefficient_lag_is_the_ideal_damper(policy, rel):
    """coefficient_lag -> 0 on the graded grid (17 passive dampers, interpolated) gives the
    ideal damper of the mode tables (another code path) on nearly the same road: on-off to
    1e-4 (coff and con are grid nodes), the clipped LQR (whose tension slot realises every
    coefficient between them exactly) to 1 % (0.08 % in raw acceleration), its standard
    errors 3-4 %."""
    common = dict(**CAR, **B_DAMPERS, alpha=1.0, duration=24.0, seed=3 if policy == "on-off" else 2)
    ideal = sw.random_road_rms(policy, **common)
    graded = sw.random_road_rms(policy, **common, coefficient_lag=1e-9)
    for key in sw.RESPONSES:
        assert graded[key] == pytest.approx(ideal[key], rel=rel), key
    assert graded["on_fraction"] == pytest.approx(ideal["on_fraction"], abs=10 * rel)


def test_the_linear_policy_is_unchanged_by_a_coefficient_lag_and_is_its_closed_form():
    common = dict(**CAR, **B_DAMPERS, alpha=0.5, duration=48.0, seed=1)
    lagged = sw.random_road_rms("linear", **common, coefficient_lag=0.02)
    plain = sw.random_road_rms("linear", **common)
    exact = mean_square(**CAR, **B_DAMPERS, alpha=0.5)
    for key in KEYS:
        assert lagged[key] == plain[key]
        assert abs(lagged[key] - float(exact[key])) < 3 * lagged["uncertainty"][key], key
    assert lagged["settings"]["coefficient_lag"] == 0.02


@pytest.mark.parametrize("force_limit", [None, 1e7])
def test_a_constant_coefficient_with_a_lag_or_a_far_limit_is_the_passive_damper(force_limit):
    """con == coff: whatever the lag, the coefficient stays cs (a far force limit puts cs at the
    top of a [0, cs] grid): the passive damper of the closed form (without the control variate's
    exactness: the graded path is not the reference's)."""
    cs = 980.0
    r = sw.random_road_rms("on-off", **CAR, coff=cs, con=cs, alpha=0.5, duration=48.0, seed=2,
                           coefficient_lag=0.015, force_limit=force_limit)
    exact = mean_square(**CAR, coff=cs, con=cs, alpha=0.5)
    for key in KEYS:
        assert abs(r[key] - float(exact[key])) <= 3 * r["uncertainty"][key] + 1e-9 * float(exact[key]), key


@pytest.mark.parametrize("policy, alpha", [("on-off", 1.0), ("continuous", 0.5)])
def test_a_force_limit_far_above_every_force_changes_nothing(policy, alpha):
    """A limit of 1e7 N never acts: the result is the unlimited damper's within two standard
    errors of the difference (the grid then spans [0, con], so the two runs' roads differ)."""
    common = dict(**CAR, **B_DAMPERS, alpha=alpha, duration=24.0, seed=5)
    limited = sw.random_road_rms(policy, **common, force_limit=1e7)
    free = sw.random_road_rms(policy, **common)
    for key in sw.RESPONSES:
        se = math.hypot(limited["uncertainty"][key], free["uncertainty"][key])
        assert abs(limited[key] - free[key]) < 2 * se, key


def test_graded_step_maps_at_a_grid_midpoint_are_the_exact_exponential_within_the_stated_error():
    """The simulator's tables at the grid coefficients, interpolated at a midpoint, against
    SciPy's expm of the car with the Wk cascade there (the module docstring's 6.7e-7)."""
    point = make_point("on-off", **CAR, **B_DAMPERS, alpha=1.0, coefficient_lag=0.01)
    grid = point.grade.coefficients
    assert np.allclose(grid, np.linspace(196.0, 2156.0, damper_coefficient.GRID + 1))
    batch = simulator.Batch([point], sw.decision, step=1e-3, chains=3, levels=1)
    rows = batch.rows["coarse"]
    tables = rows.tables["single"][0].reshape(batch.n_modes, batch.n_out, -1)
    n = batch.nx + batch.nz
    for j in (0, 7, 15):
        middle = 0.5 * (grid[j] + grid[j + 1])
        lower, upper = tables[rows.slots[0, j]], tables[rows.slots[0, j + 1]]
        interpolated = 0.5 * (lower[:n, :batch.nx] + upper[:n, :batch.nx])
        ms, mu, ks, ku = CAR.values()
        c = middle
        a = np.array([[0, 1, 0, -1], [-ks / ms, -c / ms, 0, c / ms], [0, 0, 0, 1], [ks / mu, c / mu, -ku / mu, -c / mu]])
        big, _, _ = comfort.augmented_with_wk(a, [0, 0, -1, 0], a[1])
        exact = scipy.linalg.expm(big * 1e-3)[:, :batch.nx]
        assert np.max(np.abs(interpolated - exact)) < 1e-6 * np.max(np.abs(exact))
        assert np.max(np.abs(interpolated - exact)) > 1e-9 * np.max(np.abs(exact))  # an interpolation, not a node


def ode_free_response(policy, alpha, x0, t_end, tau, force_limit=math.inf):
    """solve_ivp of the lagged-coefficient damper, written from its definition: the policy's
    command from damper_forces (F_u / v21; the ADD's from the acceleration with the present
    coefficient, the clipped LQR's from its tension), tau dc/dt = c_cmd - c,
    F = clip(c v21, +-F_max), c starting at coff."""
    coff, con = B_DAMPERS["coff"], B_DAMPERS["con"]
    ms, mu, ks, ku = CAR.values()

    gain = sw.clipped_lqr_gain(ms, mu, ks, ku)

    def rhs(_, y):
        s, v2, t, v1, c = y
        v21 = v2 - v1
        extra = {}
        if policy == "add":  # the two-state law on the true acceleration, the coefficient now c
            extra["acceleration"] = (-ks * s - c * v21) / ms
        if policy == "clipped-lqr":
            extra["tension"] = float(gain @ y[:4])
        _, f_u = sw.damper_forces(policy, v2, v1, coff, con, alpha, **extra)
        command = float(f_u) / v21 if v21 != 0 else con
        force = min(max(c * v21, -force_limit), force_limit)
        return [v21, (-ks * s - force) / ms, v1, (ks * s - ku * t + force) / mu, (command - c) / tau]

    return scipy.integrate.solve_ivp(rhs, (0.0, t_end), [*x0, coff], method="LSODA", rtol=1e-10, atol=1e-12,
                                     max_step=2e-4, dense_output=True).sol


@pytest.mark.parametrize("policy, alpha, force_limit", [("on-off", 1.0, None), ("continuous", 0.5, None),
                                                        ("on-off", 1.0, 300.0),
                                                        ("clipped-lqr", 0.5, None)])
def test_lagged_coefficient_free_response_converges_to_solve_ivp_at_first_order(policy, alpha, force_limit):
    """A free decay (S0 = 0: a flat road after a bump) with a 10 ms coefficient lag: travel,
    body velocity and coefficient against solve_ivp, errors halving with the step (the
    command is held over a step)."""
    x0, t_end, tau = [-0.05, 0.0, 0.0, 0.3], 0.6, 0.01
    limit = math.inf if force_limit is None else force_limit
    reference = ode_free_response(policy, alpha, x0, t_end, tau, limit)
    errors = []
    for h in (1e-3, 5e-4):
        out = sw.simulate(policy, **CAR, **B_DAMPERS, alpha=alpha, S0=0.0, duration=t_end, step=h, x0=x0,
                          coefficient_lag=tau, force_limit=force_limit, step_tolerance=None)
        exact = reference(out["time"])
        errors.append([np.max(np.abs(out[key] - exact[i])) / np.max(np.abs(exact[i]))
                       for key, i in (("suspension", 0), ("sprung_velocity", 1), ("coefficient", 4))])
        assert np.all(out["coefficient"] >= B_DAMPERS["coff"] - 1e-9)
        assert np.all(out["coefficient"] <= B_DAMPERS["con"] + 1e-9)
    assert max(errors[0][:2]) < 0.006 and errors[0][2] < 0.1
    if policy == "clipped-lqr":
        # the command T / v21 jumps from con to coff where v21 changes sign under a tension:
        # no clean order, the errors at 1, 0.5, 0.25 ms are 0.12 %, 0.020 %, 0.023 % in travel
        assert max(errors[1][:2]) < 0.001 and errors[1][2] < 0.05
        return
    for coarse, fine in zip(*errors):
        assert 1.6 < coarse / fine < 2.8  # first order
    if force_limit is not None:  # the limit acts: the unlimited ODE is farther off than the simulator
        free = ode_free_response(policy, alpha, x0, t_end, tau)(out["time"])
        assert np.max(np.abs(free[1] - exact[1])) > 5 * np.max(np.abs(out["sprung_velocity"] - exact[1]))


@pytest.mark.parametrize("kwargs, name", [({"coefficient_lag": -0.01}, "coefficient_lag"),
                                          ({"coefficient_lag": math.inf}, "coefficient_lag"),
                                          ({"force_limit": 0.0}, "force_limit"),
                                          ({"force_limit": -5.0}, "force_limit")])
def test_bad_damper_model_arguments_are_refused_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        sw.random_road_rms("on-off", **CAR, **B_DAMPERS, duration=10.0, **kwargs)


def test_a_force_limit_on_the_linear_model_is_refused():
    with pytest.raises(ValueError, match="force_limit"):
        sw.random_road_rms("linear", **CAR, **B_DAMPERS, duration=10.0, force_limit=1000.0)
