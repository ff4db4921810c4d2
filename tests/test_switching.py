"""Switching semiactive dampers (studies/switching.py) against independent computations.

The closed forms of generated.quarter_car (the linear model), the policy formulas of
the module docstring written out again here, Lyapunov solutions of lagged dampers built
here from their physics, SciPy's matrix exponential and quadrature for the exact
discretisation, and solve_ivp on the same force laws for the switching dynamics.
"""
import doctest
import math
import struct

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
from hypothesis import given, settings
from hypothesis import strategies as st

import studies.comfort as comfort
import studies.quarter_car as quarter_car_study
import studies.switching as sw
from studies import figure_style
from generated.quarter_car import mean_square

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

velocity = st.floats(-2.0, 2.0, allow_nan=False)
alphas = st.sampled_from([0.0, 0.25, 0.5, 0.75, 1.0])


def closed(alpha, coff=196.0, con=2156.0, S0=1.0):
    """The linear model's four mean squares, from the generated closed forms and the Wk Lyapunov."""
    values = mean_square(**CAR, coff=coff, con=con, alpha=alpha, S0=S0)
    out = {k: float(values[k]) for k in ("acceleration", "suspension", "tire")}
    out["weighted_acceleration"] = comfort.linear_weighted_acceleration(**CAR, coff=coff, con=con, alpha=alpha, S0=S0)
    return out


def lyapunov_mean_squares(a, b, acceleration_row, S0=1.0):
    """Acceleration (raw and Wk-weighted), suspension (x[0]) and tire (x[2]) of a linear system."""
    gram = scipy.linalg.solve_continuous_lyapunov(a, -2 * np.pi * S0 * np.outer(b, b))
    return {"acceleration": float(acceleration_row @ gram @ acceleration_row),
            "weighted_acceleration": comfort.weighted_mean_square(a, b, acceleration_row, S0),
            "suspension": float(gram[0, 0]), "tire": float(gram[2, 2])}


def maxwell_car(cs, lag):
    """A passive damper cs whose force lags by ``lag``: cs in series with a spring cs / lag (a Maxwell
    element).  States: x2 - x1, v2, x1 - x_in, v1, and the element's force f (tension, N)."""
    ms, mu, ks, ku = CAR.values()
    k = cs / lag
    a = np.array([
        [0.0, 1.0, 0.0, -1.0, 0.0],
        [-ks / ms, 0.0, 0.0, 0.0, -1.0 / ms],   # the tension pulls the body down
        [0.0, 0.0, 0.0, 1.0, 0.0],
        [ks / mu, 0.0, -ku / mu, 0.0, 1.0 / mu],
        [0.0, k, 0.0, -k, -k / cs],              # df/dt = k (v21 - f / cs)
    ])
    return a, np.array([0.0, 0.0, -1.0, 0.0, 0.0]), a[1].copy()


def lagged_passive_representation(coff, con, alpha, lag):
    """The thesis's linear model whose two damping forces (on body and wheel) each lag by ``lag``."""
    ms, mu, ks, ku = CAR.values()
    sky, ground = alpha * (con - coff), (1 - alpha) * (con - coff)
    # demanded: F_s = -coff (v2 - v1) - sky v2, F_u = coff (v2 - v1) - ground v1
    a = np.zeros((6, 6))
    a[0, 1], a[0, 3] = 1.0, -1.0
    a[1, 0], a[1, 4] = -ks / ms, 1.0 / ms
    a[2, 3] = 1.0
    a[3, 0], a[3, 2], a[3, 5] = ks / mu, -ku / mu, 1.0 / mu
    a[4, 1], a[4, 3], a[4, 4] = (-coff - sky) / lag, coff / lag, -1.0 / lag
    a[5, 1], a[5, 3], a[5, 5] = coff / lag, (-coff - ground) / lag, -1.0 / lag
    return a, np.array([0.0, 0.0, -1.0, 0.0, 0.0, 0.0]), a[1].copy()


# ----------------------------------------------------------------------------
# The linear model, the passive limit and the lag against independent solutions
# ----------------------------------------------------------------------------
def test_linear_policy_reproduces_the_closed_forms_within_its_reported_uncertainty():
    result = sw.random_road_rms("linear", **CAR, **B_DAMPERS, alpha=0.5, duration=480.0, seed=1)
    expected = closed(0.5)
    for key in sw.RESPONSES:
        assert result["closed_form"][key] == pytest.approx(expected[key], rel=1e-12)
        assert abs(result[key] - expected[key]) < 3.5 * result["uncertainty"][key], key
        assert 0.5 * result["uncertainty"][key] / result[key] < 0.03  # rms to 3 %


@pytest.mark.parametrize("policy", ["on-off", "continuous"])
def test_real_damper_with_con_equal_coff_is_its_linear_reference_step_for_step(policy):
    """With con == coff every mode is the passive car, the linear reference on the same road:
    the control variate then returns the closed form (2.16 limit) to rounding."""
    cs = 980.0
    result = sw.random_road_rms(policy, **CAR, coff=cs, con=cs, alpha=0.5, duration=64.0, seed=3)
    assert result["settings"]["burn_in"] == 0.0  # the start is the passive car's stationary law
    for key, value in closed(0.5, cs, cs).items():
        assert result[key] == pytest.approx(value, rel=1e-9), key


def test_lagged_passive_damper_is_the_maxwell_element():
    """On-off with con == coff and a 10 ms lag: the Lyapunov solution of a damper in series with a
    spring cs / lag, built here from its physics, is what the simulator returns (see above)."""
    cs, lag = 980.0, 0.01
    result = sw.random_road_rms("on-off", **CAR, coff=cs, con=cs, alpha=0.5, duration=64.0, seed=4, lag=lag)
    for key, value in lyapunov_mean_squares(*maxwell_car(cs, lag)).items():
        assert result[key] == pytest.approx(value, rel=1e-8), key
    # the lag costs comfort: the series spring stiffens the damper at high frequency
    assert result["acceleration"] > 1.02 * closed(0.5, cs, cs)["acceleration"]


def test_simulated_lagged_linear_model_agrees_with_its_augmented_state_lyapunov_solution():
    """The linear policy simulates without a control variate: the lagged passive representation,
    stepped by the simulator, against the Lyapunov solution of the six-state system built here."""
    lag = 0.02
    result = sw.random_road_rms("linear", **CAR, **B_DAMPERS, alpha=1.0, duration=480.0, seed=5, lag=lag)
    exact = lyapunov_mean_squares(*lagged_passive_representation(196.0, 2156.0, 1.0, lag))
    for key, value in exact.items():
        assert abs(result[key] - value) < 3.5 * result["uncertainty"][key], key
    assert exact["acceleration"] > 1.05 * closed(1.0)["acceleration"]  # a 20 ms lag matters


def test_mean_squares_are_proportional_to_s0_for_every_policy():
    """The policies decide on signs and velocity ratios only: doubling S0 doubles every mean square."""
    for policy in sw.POLICIES:
        one = sw.random_road_rms(policy, **CAR, **B_DAMPERS, alpha=0.5, S0=1.0, duration=16.0, lag=0.01)
        two = sw.random_road_rms(policy, **CAR, **B_DAMPERS, alpha=0.5, S0=2.0, duration=16.0, lag=0.01)
        for key in sw.RESPONSES:
            assert two[key] == pytest.approx(2.0 * one[key], rel=1e-9), (policy, key)


def test_results_are_reproducible_for_a_seed_and_differ_between_seeds():
    args = ("on-off", *CAR.values(), *B_DAMPERS.values(), 1.0)
    first = sw.random_road_rms(*args, duration=16.0, seed=7)
    again = sw.random_road_rms(*args, duration=16.0, seed=7)
    other = sw.random_road_rms(*args, duration=16.0, seed=8)
    assert first == again
    assert first["acceleration"] != other["acceleration"]


def test_random_road_rms_reports_every_key_with_its_uncertainty():
    r = sw.random_road_rms("on-off", **CAR, **B_DAMPERS, alpha=1.0, duration=32.0, lag=0.01)
    assert set(sw.RESPONSES) <= set(r) and set(r["uncertainty"]) == set(sw.RESPONSES)
    assert all(r["uncertainty"][k] > 0 for k in sw.RESPONSES)
    assert 0 < r["on_fraction"] < 1 and r["switching_rate"] > 1 and 0 < r["active_fraction"] < 0.5
    assert r["settings"]["lag"] == 0.01 and r["settings"]["duration"] >= 32.0


# ----------------------------------------------------------------------------
# The policies: formulas of (2.11)-(2.13)
# ----------------------------------------------------------------------------
def coefficient(policy, v2, v1, coff, con, alpha):
    fs, fu = sw.damper_forces(policy, v2, v1, coff, con, alpha)
    return float(fu / (v2 - v1))


@settings(max_examples=200, deadline=None)
@given(v2=velocity, v1=velocity)
def test_on_off_is_2_11_for_skyhook_and_2_12_for_groundhook(v2, v1):
    v21 = v2 - v1
    if abs(v21) < 1e-9:
        return
    sky = coefficient("on-off", v2, v1, 200.0, 2000.0, 1.0)
    ground = coefficient("on-off", v2, v1, 200.0, 2000.0, 0.0)
    assert sky == pytest.approx(2000.0 if v2 * v21 >= 0 else 200.0, rel=1e-12)
    assert ground == pytest.approx(2000.0 if -v1 * v21 >= 0 else 200.0, rel=1e-12)


@settings(max_examples=200, deadline=None)
@given(v2=velocity, v1=velocity)
def test_one_sign_condition_of_2_13_always_holds_so_the_half_hybrid_on_off_is_always_on(v2, v1):
    v21 = v2 - v1
    if abs(v21) < 1e-9:
        return
    assert v2 * v21 >= 0 or -v1 * v21 >= 0
    assert coefficient("on-off", v2, v1, 200.0, 2000.0, 0.5) == pytest.approx(2000.0, rel=1e-12)


@settings(max_examples=300, deadline=None)
@given(v2=velocity, v1=velocity, alpha=alphas)
def test_continuous_policy_is_the_2_13_demand_clipped_to_coff_con(v2, v1, alpha):
    coff, con = 200.0, 2000.0
    v21 = v2 - v1
    if abs(v21) < 1e-9:
        return
    sky = v2 if v2 * v21 >= 0 else 0.0
    ground = v1 if -v1 * v21 >= 0 else 0.0
    demand = coff * v21 + (con - coff) * (alpha * sky - (1 - alpha) * ground)
    expected = min(max(demand / v21, coff), con)
    assert coefficient("continuous", v2, v1, coff, con, alpha) == pytest.approx(expected, rel=1e-12)


@settings(max_examples=300, deadline=None)
@given(v2=velocity, v1=velocity, alpha=alphas, policy=st.sampled_from(["on-off", "continuous"]))
def test_real_dampers_are_one_passive_element_between_the_masses(v2, v1, alpha, policy):
    coff, con = 150.0, 1800.0
    fs, fu = sw.damper_forces(policy, v2, v1, coff, con, alpha)
    assert float(fs) == -float(fu)  # action and reaction
    v21 = v2 - v1
    assert float(fu) * v21 >= 0.0  # dissipative
    if abs(v21) > 1e-9:
        assert coff - 1e-9 <= float(fu) / v21 <= con + 1e-9


@settings(max_examples=200, deadline=None)
@given(v2=velocity, v1=velocity, alpha=alphas, dv2=st.floats(-1e-4, 1e-4), dv1=st.floats(-1e-4, 1e-4))
def test_continuous_damper_force_is_continuous_in_the_velocities(v2, v1, alpha, dv2, dv1):
    coff, con = 150.0, 1800.0
    f0 = sw.damper_forces("continuous", v2, v1, coff, con, alpha)[1]
    f1 = sw.damper_forces("continuous", v2 + dv2, v1 + dv1, coff, con, alpha)[1]
    # |dF| <= con |d v21| + dc (|d v2| + |d v1|) on every branch
    bound = con * abs(dv2 - dv1) + (con - coff) * (abs(dv2) + abs(dv1)) + 1e-9
    assert abs(float(f1 - f0)) <= bound


@settings(max_examples=200, deadline=None)
@given(x=st.lists(st.floats(-1.0, 1.0), min_size=4, max_size=4), alpha=alphas,
       policy=st.sampled_from(sw.POLICIES))
def test_mode_tables_give_the_force_balance_of_damper_forces(x, alpha, policy):
    """Each step uses A_m of the slot decided from the state; A_m x must be (3.2)-(3.5) with
    the policy's forces.  The slot is found as the simulator finds it (sw.decision)."""
    coff, con = 196.0, 2156.0
    s, v2, t, v1 = x
    fs, fu = sw.damper_forces(policy, v2, v1, coff, con, alpha)
    expected = [v2 - v1, (-CAR["ks"] * s + float(fs)) / CAR["ms"], v1,
                (CAR["ks"] * s - CAR["ku"] * t + float(fu)) / CAR["mu"]]
    modes = sw.mode_matrices(policy, **CAR, coff=coff, con=con, alpha=alpha)
    decide = sw.decision(np.array([[sw._KINDS[policy]]]), np.array([[alpha]]))
    slot = int(decide(np.array([[v2]]), np.array([[v1]]))[0, 0])
    assert np.allclose(modes[slot] @ np.array(x), expected, rtol=1e-12, atol=1e-9)


@settings(max_examples=200, deadline=None)
@given(x=st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6), alpha=alphas,
       policy=st.sampled_from(sw.POLICIES), lag=st.sampled_from([0.005, 0.01, 0.02]))
def test_lagged_mode_tables_deliver_the_demanded_force_through_a_first_order_lag(x, alpha, policy, lag):
    """With a lag the masses feel the delivered forces F_s, F_u (states 5, 6), which relax towards
    the forces of damper_forces at the time constant lag."""
    coff, con = 196.0, 2156.0
    s, v2, t, v1, f_s, f_u = x
    f_s, f_u = 1000.0 * f_s, 1000.0 * f_u  # N
    demand_s, demand_u = sw.damper_forces(policy, v2, v1, coff, con, alpha)
    expected = [v2 - v1, (-CAR["ks"] * s + f_s) / CAR["ms"], v1, (CAR["ks"] * s - CAR["ku"] * t + f_u) / CAR["mu"],
                (float(demand_s) - f_s) / lag, (float(demand_u) - f_u) / lag]
    modes = sw.mode_matrices(policy, **CAR, coff=coff, con=con, alpha=alpha, lag=lag)
    decide = sw.decision(np.array([[sw._KINDS[policy]]]), np.array([[alpha]]))
    slot = int(decide(np.array([[v2]]), np.array([[v1]]))[0, 0])
    state = np.array([s, v2, t, v1, f_s, f_u])
    assert np.allclose(modes[slot] @ state, expected, rtol=1e-12, atol=1e-7)


def test_linear_mode_matrix_is_3_6():
    coff, con, alpha = 196.0, 2156.0, 0.5
    ms, mu, ks, ku = CAR.values()
    dc = con - coff
    printed = np.array([
        [0, 1, 0, -1],
        [-ks / ms, -(coff + alpha * dc) / ms, 0, coff / ms],
        [0, 0, 0, 1],
        [ks / mu, coff / mu, -ku / mu, -((1 - alpha) * dc + coff) / mu],
    ])
    assert np.allclose(sw.mode_matrices("linear", **CAR, coff=coff, con=con, alpha=alpha), printed, rtol=1e-14)


# ----------------------------------------------------------------------------
# Exact discretisation and the switching integrator
# ----------------------------------------------------------------------------
def test_van_loan_covariance_equals_quadrature_and_preserves_the_stationary_law():
    a = sw.mode_matrices("on-off", **CAR, coff=196.0, con=2156.0, alpha=1.0)[4]
    b = np.array([0.0, 0.0, -1.0, 0.0])
    h, intensity = 1e-3, 2 * math.pi * 1.7
    phi, q = sw.exact_discretisation(a, b, h, intensity)
    assert np.allclose(phi, scipy.linalg.expm(a * h), rtol=1e-13, atol=1e-15)

    def integrand(s):
        e = scipy.linalg.expm(a * s) @ b
        return intensity * np.outer(e, e)

    quadrature, _ = scipy.integrate.quad_vec(integrand, 0.0, h, epsabs=1e-20, epsrel=1e-12)
    assert np.allclose(q, quadrature, rtol=1e-9, atol=1e-12 * np.abs(quadrature).max())
    stationary = scipy.linalg.solve_continuous_lyapunov(a, -intensity * np.outer(b, b))
    assert np.allclose(phi @ stationary @ phi.T + q, stationary, rtol=1e-12, atol=1e-15)


def reference_free_response(policy, alpha, x0, t_end, coff=196.0, con=2156.0):
    def rhs(_, x):
        s, v2, t, v1 = x
        fs, fu = sw.damper_forces(policy, v2, v1, coff, con, alpha)
        return [v2 - v1, (-CAR["ks"] * s + float(fs)) / CAR["ms"], v1,
                (CAR["ks"] * s - CAR["ku"] * t + float(fu)) / CAR["mu"]]

    return scipy.integrate.solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", rtol=1e-11, atol=1e-13,
                                     max_step=1e-3, dense_output=True).sol


def free_response_error(policy, alpha, step, x0, reference, t_end):
    out = sw.simulate(policy, **CAR, **B_DAMPERS, alpha=alpha, S0=0.0, duration=t_end, step=step, x0=x0,
                      step_tolerance=None)  # the integrator at this step alone
    exact = reference(out["time"])
    return max(np.max(np.abs(out["suspension"] - exact[0])) / np.max(np.abs(exact[0])),
               np.max(np.abs(out["sprung_velocity"] - exact[1])) / np.max(np.abs(exact[1])))


def test_on_off_free_response_converges_to_solve_ivp_at_first_order_in_the_step():
    x0, t_end = [-0.05, 0.0, 0.0, 0.3], 1.0
    reference = reference_free_response("on-off", 1.0, x0, t_end)
    errors = [free_response_error("on-off", 1.0, h, x0, reference, t_end) for h in (1e-3, 5e-4, 2.5e-4)]
    assert errors[0] < 0.02  # switching instants known to one step at 1 kHz
    for coarse, fine in zip(errors, errors[1:]):
        assert 1.6 < coarse / fine < 2.5  # first order: halving h halves the error


def test_continuous_free_response_matches_solve_ivp():
    x0, t_end = [-0.05, 0.0, 0.0, 0.3], 1.0
    reference = reference_free_response("continuous", 0.5, x0, t_end)
    # the continuous force is continuous in the state, so holding the mode for a step costs little
    assert free_response_error("continuous", 0.5, 1e-3, x0, reference, t_end) < 5e-4


def reference_lagged_free_response(policy, alpha, x0, t_end, lag, coff=196.0, con=2156.0):
    """solve_ivp of the lagged damper: tau dF/dt = F_demand(v2, v1) - F, the policy deciding
    continuously (the simulator holds its decision over a step)."""
    def rhs(_, y):
        s, v2, t, v1, f_s, f_u = y
        demand_s, demand_u = sw.damper_forces(policy, v2, v1, coff, con, alpha)
        return [v2 - v1, (-CAR["ks"] * s + f_s) / CAR["ms"], v1, (CAR["ks"] * s - CAR["ku"] * t + f_u) / CAR["mu"],
                (float(demand_s) - f_s) / lag, (float(demand_u) - f_u) / lag]

    return scipy.integrate.solve_ivp(rhs, (0.0, t_end), [*x0, 0.0, 0.0], method="DOP853", rtol=1e-11, atol=1e-13,
                                     max_step=1e-3, dense_output=True).sol


def test_lagged_on_off_free_response_converges_to_solve_ivp_at_first_order():
    x0, t_end, lag = [-0.05, 0.0, 0.0, 0.3], 1.0, 0.01
    reference = reference_lagged_free_response("on-off", 1.0, x0, t_end, lag)
    travel, force = [], []
    for h in (1e-3, 5e-4, 2.5e-4):
        out = sw.simulate("on-off", **CAR, **B_DAMPERS, alpha=1.0, S0=0.0, duration=t_end, step=h, x0=x0, lag=lag,
                          step_tolerance=None)
        exact = reference(out["time"])
        travel.append(np.max(np.abs(out["suspension"] - exact[0])) / np.max(np.abs(exact[0])))
        force.append(np.max(np.abs(out["damper_force"] - exact[5])) / np.max(np.abs(exact[5])))
    # a decision held one step late leaves the demanded force's jump acting h / lag too long
    assert travel[0] < 0.01 and force[0] < 0.1
    for errors in (travel, force):
        for coarse, fine in zip(errors, errors[1:]):
            assert 1.7 < coarse / fine < 2.3  # first order


def test_simulate_starts_from_the_given_state_and_records_the_modes():
    out = sw.simulate("on-off", **CAR, **B_DAMPERS, alpha=1.0, S0=1.0, duration=0.5, x0=[0.01, 0.2, 0.0, -0.1])
    assert out["suspension"][0] == 0.01 and out["sprung_velocity"][0] == 0.2
    assert set(np.unique(out["mode"])) <= {0, 4}
    v21 = out["sprung_velocity"] - out["unsprung_velocity"]
    on = out["sprung_velocity"] * v21 >= 0
    assert np.array_equal(out["mode"] == 4, on)  # (2.11) at every step


# ----------------------------------------------------------------------------
# The study
# ----------------------------------------------------------------------------
def test_study_car_is_table_3_1_with_the_section_3_3_ratios():
    assert sw.STUDY_CAR == quarter_car_study.TABLE_3_1
    assert sw.STUDY_CAR["mu"] / sw.STUDY_CAR["ms"] == pytest.approx(0.15)
    assert sw.STUDY_CAR["ku"] / sw.STUDY_CAR["ks"] == pytest.approx(10.0)
    assert min(sw.STUDY_ZETA) == 0.05 and max(sw.STUDY_ZETA) == 1.0 and 0.25 in sw.STUDY_ZETA


def test_study_rows_compare_the_section_3_3_dampers_with_the_closed_forms():
    table = sw.study_table(zeta_s=(0.25,), duration=32.0, fine=32.0, cap=32.0)
    assert len(table) == len(sw.CONFIGURATIONS) * len(sw.POLICIES) * len(sw.RESPONSES)
    s0 = sw.roads.equivalent_s0(*sw.STUDY_ROAD)
    cs = 2 * 0.25 * math.sqrt(CAR["ks"] * CAR["ms"])
    for r in table:
        assert r["coff"] == pytest.approx(0.2 * cs) and r["con"] == pytest.approx(2.2 * cs)
        exact = closed(r["alpha"], r["coff"], r["con"], S0=s0)
        assert r["closed_form_rms"] == pytest.approx(math.sqrt(exact[r["response"]]), rel=1e-12)
        assert r["rel_diff"] == pytest.approx(r["rms"] / r["closed_form_rms"] - 1, rel=1e-12)
        assert r["passive_rms"] == pytest.approx(math.sqrt(closed(0.5, cs, cs, S0=s0)[r["response"]]), rel=1e-12)
        assert r["verdict"] == sw.verdict(r["rel_diff"], r["rel_uncertainty"])
        assert abs(r["step_residual"]) < (2e-3 if r["policy"] == "linear" else 0.05)  # linear: midpoint samples only


def test_study_point_agrees_with_an_independent_single_simulation():
    """The table's skyhook on-off point at configuration B (its own road, 1 and 0.5 ms
    extrapolated) against random_road_rms at 0.5 ms on another road: the same car."""
    s0 = sw.roads.equivalent_s0(*sw.STUDY_ROAD)
    table = sw.study_table(zeta_s=(0.25,), duration=128.0, fine=64.0, cap=128.0)
    coff, con = sw._study_dampers(0.25)
    single = sw.random_road_rms("on-off", **CAR, coff=coff, con=con, alpha=1.0, S0=s0, duration=128.0, step=5e-4,
                                seed=99)
    for r in table:
        if (r["configuration"], r["policy"]) == ("skyhook", "on-off"):
            other = sw.relative_rms(single[r["response"]], single["uncertainty"][r["response"]],
                                    r["closed_form_rms"] ** 2)
            # at 0.5 ms about the residual (0.5 against 1 ms) of step error is left
            allowance = 4 * math.hypot(r["rms_uncertainty"], other["rms_uncertainty"]) + abs(r["step_residual"]) * r["rms"]
            assert abs(r["rms"] - other["rms"]) < allowance, r["response"]


def test_step_convergence_of_chattering_on_off_groundhook_is_first_order():
    """On-off groundhook at zeta_s = 1 slides along a switching surface: its switching rate grows
    like 1 / h and the step error of its suspension travel halves with the step."""
    records = sw.step_convergence(zeta_s=(1.0,), steps=(1e-3, 5e-4, 2.5e-4), duration=64.0, policies=("on-off",),
                                  configurations=("groundhook",))
    pairs = {(r["steps"][0], r["response"]): r for r in records}
    travel = pairs[1e-3, "suspension"]
    assert travel["ratio"] - 1 - 2 * travel["ratio_uncertainty"] > 0.01  # about +2 % from 1 to 0.5 ms
    coarse, fine = pairs[1e-3, "acceleration"], pairs[5e-4, "acceleration"]
    assert 1.5 < (coarse["ratio"] - 1) / (fine["ratio"] - 1) < 2.5  # halves with the step: first order
    rate_1ms, rate_half = coarse["switching_rate"]
    assert rate_half / rate_1ms > 1.5 and fine["switching_rate"][1] / fine["switching_rate"][0] > 1.5


def test_accuracy_verdicts_follow_the_two_standard_error_rule():
    def record(zeta, rel, unc):
        return {"configuration": "skyhook", "policy": "on-off", "response": "tire", "zeta_s": zeta,
                "rel_diff": rel, "rel_uncertainty": unc}

    table = [record(0.1, 0.03, 0.005), record(0.2, -0.08, 0.01), record(0.3, 0.045, 0.01), record(0.4, -0.2, 0.02)]
    (verdict,) = sw.linear_model_accuracy(table, tolerance=0.05)
    assert verdict["within"] == [0.1] and verdict["outside"] == [0.2, 0.4] and verdict["undecided"] == [0.3]
    assert verdict["worst"] == (0.4, -0.2) and verdict["range"] == (-0.2, 0.045)


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def test_figures_are_the_four_switching_comparisons_written_as_pngs(tmp_path, monkeypatch):
    import studies.switching_study as study

    monkeypatch.setattr(study, "STUDY_DURATION", 16.0)  # a short study: this checks the drawing
    monkeypatch.setattr(study, "STUDY_FINE", 16.0)
    monkeypatch.setattr(study, "STUDY_CAP", 16.0)
    monkeypatch.setattr(study, "STUDY_ZETA", (1.0,))
    builders = sw.figures()
    assert set(builders) == {"switching-acceleration", "switching-weighted-acceleration", "switching-suspension",
                             "switching-tire"}
    for name, build in builders.items():
        path = tmp_path / f"{name}.png"
        with figure_style.formats("png"):
            build(path)
        width, height = png_size(path)
        assert width > 800 and height > 500 and path.stat().st_size > 20_000


def test_summary_and_table_state_the_numbers_of_the_study():
    table = sw.study_table(zeta_s=(0.25,), duration=32.0, fine=32.0, cap=32.0)
    summary = sw.accuracy_summary(table)
    hybrid = next(r for r in table if (r["configuration"], r["policy"], r["response"])
                  == ("hybrid", "continuous", "acceleration"))
    assert f"{hybrid['rel_diff']:+.0%}" in summary
    assert f"{hybrid['closed_form_rms'] / hybrid['passive_rms']:.2f} times the passive" in summary
    markdown = sw.format_table(table)
    assert markdown.count("\n") == len(table) + 1


# ----------------------------------------------------------------------------
# Bad input
# ----------------------------------------------------------------------------
@pytest.mark.parametrize("kwargs, name", [
    ({"policy": "semi"}, "policy"),
    ({"ms": -1.0}, "ms"),
    ({"alpha": 1.5}, "alpha"),
    ({"con": 100.0}, "con"),
    ({"duration": 0.0}, "duration"),
    ({"step": -1e-3}, "step"),
    ({"chains": 2}, "chains"),
    ({"lag": -0.01}, "lag"),
    ({"S0": float("nan")}, "S0"),
])
def test_bad_input_is_refused_by_name(kwargs, name):
    args = {"policy": "on-off", **CAR, **B_DAMPERS, "alpha": 0.5, "duration": 10.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        sw.random_road_rms(**args)


def test_docstring_examples_hold():
    import studies.damper_policies
    import studies.real_damper
    import studies.switching_study

    attempted = 0
    for module in (studies.damper_policies, studies.real_damper, studies.switching_study):
        result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
        assert result.failed == 0, module.__name__
        attempted += result.attempted
    assert attempted > 10
