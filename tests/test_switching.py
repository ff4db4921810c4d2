"""Switching semiactive dampers (studies/switching.py) against independent computations.

The closed forms of generated.quarter_car (the linear model), the policy formulas of
the module docstring written out again here, SciPy's matrix exponential and
quadrature for the exact discretisation, and solve_ivp on the same force laws for the
switching dynamics.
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

import studies.quarter_car as quarter_car_study
import studies.switching as sw
from generated.quarter_car import mean_square

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

velocity = st.floats(-2.0, 2.0, allow_nan=False)
alphas = st.sampled_from([0.0, 0.25, 0.5, 0.75, 1.0])


def rms_errors(result):
    """rms relative to the closed form's rms, minus one (the 5 % criterion of the study)."""
    return {k: math.sqrt(result[k] / result["closed_form"][k]) - 1.0 for k in sw.RESPONSES}


# ----------------------------------------------------------------------------
# The linear model and the passive limit reproduce the closed forms
# ----------------------------------------------------------------------------
@pytest.mark.parametrize("alpha", [1.0, 0.5, 0.0])
def test_linear_policy_reproduces_the_closed_forms_within_its_reported_uncertainty(alpha):
    result = sw.random_road_rms("linear", **CAR, **B_DAMPERS, alpha=alpha, duration=600.0, seed=1)
    expected = mean_square(**CAR, **B_DAMPERS, alpha=alpha)
    for key in sw.RESPONSES:
        assert result["closed_form"][key] == float(expected[key])
        assert abs(result[key] - float(expected[key])) < 3.0 * result["uncertainty"][key], key


@pytest.mark.parametrize("alpha", [1.0, 0.5])
def test_linear_policy_rms_is_within_5_percent_of_the_closed_forms_in_600_s(alpha):
    # groundhook is left out: its body mode has only coff (zeta 0.05) and decorrelates in ~2.5 s,
    # so 600 s leave a 3.3 % standard error on its rms (reported, see the previous test)
    result = sw.random_road_rms("linear", **CAR, **B_DAMPERS, alpha=alpha, duration=600.0, seed=2)
    for key, error in rms_errors(result).items():
        assert abs(error) < 0.05, key
        assert 0.5 * result["uncertainty"][key] / result[key] < 0.0125


@pytest.mark.parametrize("policy", ["on-off", "continuous"])
def test_real_damper_with_con_equal_coff_reproduces_the_passive_closed_form(policy):
    cs = 980.0
    result = sw.random_road_rms(policy, **CAR, coff=cs, con=cs, alpha=0.5, duration=600.0, seed=3)
    passive = mean_square(**CAR, coff=cs, con=cs, alpha=0.5)  # (2.16) limit
    assert result["settings"]["burn_in"] == 0.0  # the start is the passive car's stationary law
    for key in sw.RESPONSES:
        assert abs(result[key] - float(passive[key])) < 3.0 * result["uncertainty"][key], key
        assert abs(math.sqrt(result[key] / float(passive[key])) - 1.0) < 0.05, key  # rms


def test_mean_squares_are_proportional_to_s0_for_every_policy():
    """The policies decide on signs and velocity ratios only: doubling S0 doubles every mean square."""
    for policy in sw.POLICIES:
        one = sw.random_road_rms(policy, **CAR, **B_DAMPERS, alpha=0.5, S0=1.0, duration=40.0)
        two = sw.random_road_rms(policy, **CAR, **B_DAMPERS, alpha=0.5, S0=2.0, duration=40.0)
        for key in sw.RESPONSES:
            assert two[key] == pytest.approx(2.0 * one[key], rel=1e-9), (policy, key)


def test_results_are_reproducible_for_a_seed_and_differ_between_seeds():
    args = ("on-off", *CAR.values(), *B_DAMPERS.values(), 1.0)
    first = sw.random_road_rms(*args, duration=30.0, seed=7)
    again = sw.random_road_rms(*args, duration=30.0, seed=7)
    other = sw.random_road_rms(*args, duration=30.0, seed=8)
    assert first == again
    assert first["acceleration"] != other["acceleration"]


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
    the policy's forces.  The slot is found as the simulator finds it."""
    coff, con = 196.0, 2156.0
    s, v2, t, v1 = x
    fs, fu = sw.damper_forces(policy, v2, v1, coff, con, alpha)
    expected = [v2 - v1, (-CAR["ks"] * s + float(fs)) / CAR["ms"], v1,
                (CAR["ks"] * s - CAR["ku"] * t + float(fu)) / CAR["mu"]]
    modes = sw.mode_matrices(policy, **CAR, coff=coff, con=con, alpha=alpha)
    onoff = np.array([policy == "on-off"]) if policy == "on-off" else None
    continuous = np.array([policy == "continuous"]) if policy == "continuous" else None
    slot = int(sw._modes_of_states(np.array([v2]), np.array([v1]), onoff, continuous,
                                   np.array([alpha]), np.array([1 - alpha]))[0])
    assert np.allclose(modes[slot] @ np.array(x), expected, rtol=1e-12, atol=1e-9)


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
    out = sw.simulate(policy, **CAR, **B_DAMPERS, alpha=alpha, S0=0.0, duration=t_end, step=step, x0=x0)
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


def test_study_rows_are_the_single_simulations_with_the_section_3_3_dampers():
    table = sw.study_table(zeta_s=(0.25,), duration=20.0)
    assert len(table) == len(sw.CONFIGURATIONS) * len(sw.POLICIES) * len(sw.RESPONSES)
    s0 = sw.roads.equivalent_s0(*sw.STUDY_ROAD)
    for record in table[:: len(sw.RESPONSES)]:
        cs = 2 * 0.25 * math.sqrt(CAR["ks"] * CAR["ms"])
        assert record["coff"] == pytest.approx(0.2 * cs) and record["con"] == pytest.approx(2.2 * cs)
        single = sw.random_road_rms(record["policy"], **CAR, coff=record["coff"], con=record["con"],
                                    alpha=record["alpha"], S0=s0, duration=20.0, seed=0)
        rows = [r for r in table if (r["configuration"], r["policy"]) == (record["configuration"], record["policy"])]
        for r in rows:
            assert r["rms"] == pytest.approx(math.sqrt(single[r["response"]]), rel=1e-12)
            closed = mean_square(**CAR, coff=record["coff"], con=record["con"], alpha=record["alpha"], S0=s0)
            assert r["closed_form_rms"] == pytest.approx(math.sqrt(float(closed[r["response"]])), rel=1e-12)
            assert r["rel_diff"] == pytest.approx(r["rms"] / r["closed_form_rms"] - 1, rel=1e-12)
            passive = mean_square(**CAR, coff=cs, con=cs, alpha=0.5, S0=s0)
            assert r["passive_rms"] == pytest.approx(math.sqrt(float(passive[r["response"]])), rel=1e-12)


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


def test_figures_are_the_three_switching_comparisons_written_as_pngs(tmp_path, monkeypatch):
    monkeypatch.setattr(sw, "STUDY_DURATION", 16.0)  # a short study: this checks the drawing
    monkeypatch.setattr(sw, "STUDY_ZETA", (0.25, 1.0))
    builders = sw.figures()
    assert set(builders) == {"switching-acceleration", "switching-suspension", "switching-tire"}
    for name, build in builders.items():
        path = tmp_path / f"{name}.png"
        build(path)
        width, height = png_size(path)
        assert width > 800 and height > 500 and path.stat().st_size > 20_000


def test_summary_and_table_state_the_numbers_of_the_study():
    table = sw.study_table(zeta_s=(0.25,), duration=20.0)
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
    ({"chains": 1}, "chains"),
])
def test_bad_input_is_refused_by_name(kwargs, name):
    args = {"policy": "on-off", **CAR, **B_DAMPERS, "alpha": 0.5, "duration": 10.0, **kwargs}
    with pytest.raises(ValueError, match=name):
        sw.random_road_rms(**args)


def test_docstring_examples_hold():
    result = doctest.testmod(sw, optionflags=doctest.ELLIPSIS)
    assert result.attempted > 10 and result.failed == 0
