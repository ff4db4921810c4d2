"""The literature's policies (issue 23): ADD, SH-ADD and the clipped LQR, against
independent computations (their laws written from the papers, solve_ivp, a numeric
minimisation of the LQ cost through Lyapunov solves)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg
import scipy.optimize
from hypothesis import given, settings
from hypothesis import strategies as st

import studies.damper_policies as policies
import studies.switching as sw
from generated.quarter_car import mean_square

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
LITERATURE = ("add", "sh-add", "clipped-lqr")
state = st.floats(-0.5, 0.5, allow_nan=False)


def passive_matrix(c):
    """The car with one passive damper c, (3.6) written out."""
    ms, mu, ks, ku = CAR.values()
    return np.array([[0.0, 1.0, 0.0, -1.0], [-ks / ms, -c / ms, 0.0, c / ms], [0.0, 0.0, 0.0, 1.0],
                     [ks / mu, c / mu, -ku / mu, -c / mu]])


@settings(max_examples=200, deadline=None)
@given(st.tuples(state, state, state, state), st.sampled_from(LITERATURE), st.sampled_from([0.0, 0.01]))
def test_mode_tables_give_the_force_balance_of_the_papers_laws(x, policy, lag):
    """The slot the simulator decides has the sprung-mass balance of damper_forces, written
    from the papers' laws: without lag the ADD's sliding mode and SH-ADD's selector on the
    acceleration at coff; with a 10 ms lag the demanded force of the two-state laws, decided
    from the true acceleration (the lagged force state set to an arbitrary value)."""
    ms, mu, ks, ku = CAR.values()
    coff, con = B_DAMPERS.values()
    x = np.array(x) * np.array([0.05, 1.0, 0.01, 1.0])
    f_s = 300.0 * x[1]  # some delivered force
    full = x if lag == 0 else np.array([*x, f_s, -f_s])
    point = sw.make_point(policy, **CAR, **B_DAMPERS, alpha=1.0, lag=lag)
    decide = sw.decision(np.array([[sw._KINDS[policy]]]), np.array([[1.0]]), point.law[None], [point.limits])
    slot = int(decide(np.array([[x[1]]]), np.array([[x[3]]]), full[None, :, None])[0, 0])
    v21 = x[1] - x[3]
    acceleration = (-ks * x[0] - coff * v21) / ms if lag == 0 else (-ks * x[0] + f_s) / ms
    tension = float(sw.clipped_lqr_gain(**CAR) @ x)
    fs, _ = sw.damper_forces(policy, x[1], x[3], coff, con, alpha=1.0, acceleration=acceleration,
                             crossover=point.limits[2], tension=tension, spring=ks * x[0] if lag == 0 else None)
    a = point.modes[slot]
    if lag == 0:
        assert a[1] @ x == pytest.approx((-ks * x[0] + float(fs)) / ms, rel=1e-9, abs=1e-9)
    else:  # the lagged force relaxes towards the demand: d F_s / dt = (demand - F_s) / lag
        assert a[4] @ full == pytest.approx((float(fs) - f_s) / lag, rel=1e-9, abs=1e-6)


def lq_cost(tau, weights):
    """Stationary cost of the active law T = tau x by a Lyapunov solve (white road velocity,
    intensity 1): E[a^2 + q_s (ks/ms)^2 x1^2 + q_t (ku/ms)^2 x3^2 + r (T/ms)^2]; inf if unstable."""
    ms, mu, ks, ku = CAR.values()
    q_s, q_t, r = weights
    a = passive_matrix(0.0) + np.outer([0.0, -1.0 / ms, 0.0, 1.0 / mu], tau)
    if np.max(np.linalg.eigvals(a).real) >= 0:
        return math.inf
    gram = scipy.linalg.solve_continuous_lyapunov(a, -np.outer([0, 0, -1.0, 0], [0, 0, -1.0, 0]))
    acc = np.array([-ks / ms, 0, 0, 0]) - np.asarray(tau) / ms
    return float(acc @ gram @ acc + q_s * (ks / ms) ** 2 * gram[0, 0] + q_t * (ku / ms) ** 2 * gram[2, 2]
                 + r * (np.asarray(tau) / ms) @ gram @ (np.asarray(tau) / ms))


@pytest.mark.parametrize("weights", [policies.LQR_WEIGHTS, (0.1, 0.3, 1.0)])
def test_clipped_lqr_gain_is_the_numeric_minimum_of_the_stationary_cost(weights):
    """The Riccati gain against a direct minimisation of the Lyapunov cost over the four
    gains, started from a passive damper (an independent route to the same optimum)."""
    tau = sw.clipped_lqr_gain(**CAR, weights=weights)
    scale = np.array([CAR["ks"], 1000.0, CAR["ks"], 1000.0])
    start = np.array([0.0, 1000.0, 0.0, -1000.0]) / scale
    found = scipy.optimize.minimize(lambda z: lq_cost(z * scale, weights), start, method="Nelder-Mead",
                                    options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 40000, "maxfev": 40000})
    assert lq_cost(tau, weights) <= found.fun * (1 + 1e-9)
    assert lq_cost(tau, weights) == pytest.approx(found.fun, rel=1e-6)


def filippov_add_rhs(coff=196.0, con=2156.0):
    """The ideal ADD's sliding-mode (Filippov) solution: c = clip(-ks x1 / v21, coff, con),
    the coefficient that makes the sprung acceleration zero where no two-state choice is
    consistent."""
    ms, mu, ks, ku = CAR.values()

    def rhs(_, y):
        s, v2, t, v1 = y
        v21 = v2 - v1
        force = float(np.clip(-ks * s * v21, coff * v21 * v21, con * v21 * v21) / v21) if v21 != 0 else 0.0
        return [v21, (-ks * s - force) / ms, v1, (ks * s - ku * t + force) / mu]

    return rhs


def test_ideal_add_is_its_sliding_mode_integrated_by_solve_ivp():
    """The ideal ADD is simulated as its Filippov solution (a = 0 where the two-state law
    has no consistent choice); its force is continuous in the state, so the held mode costs
    little against solve_ivp of the law written out."""
    x0, t_end = [-0.05, 0.0, 0.0, 0.3], 1.0
    exact = scipy.integrate.solve_ivp(filippov_add_rhs(), (0.0, t_end), x0, method="DOP853", rtol=1e-11,
                                      atol=1e-13, max_step=1e-3, dense_output=True).sol
    out = sw.simulate("add", **CAR, **B_DAMPERS, S0=0.0, duration=t_end, step=1e-3, x0=x0)
    ref = exact(out["time"])
    assert np.max(np.abs(out["suspension"] - ref[0])) < 2e-3 * np.max(np.abs(ref[0]))
    assert np.max(np.abs(out["sprung_velocity"] - ref[1])) < 2e-3 * np.max(np.abs(ref[1]))


def test_clipped_lqr_free_response_matches_solve_ivp():
    """The clipped LQR's force clip(T, coff v21, con v21) is continuous in the state, so the
    held mode costs little (solve_ivp of the law written out)."""
    ms, mu, ks, ku = CAR.values()
    tau = sw.clipped_lqr_gain(**CAR)
    coff, con = B_DAMPERS["coff"], B_DAMPERS["con"]

    def rhs(_, y):
        s, v2, t, v1 = y
        v21 = v2 - v1
        _, fu = sw.damper_forces("clipped-lqr", v2, v1, coff, con, 0.5, tension=float(tau @ y))
        return [v21, (-ks * s - float(fu)) / ms, v1, (ks * s - ku * t + float(fu)) / mu]

    x0, t_end = [-0.05, 0.0, 0.0, 0.3], 1.0
    exact = scipy.integrate.solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", rtol=1e-11, atol=1e-13,
                                      max_step=1e-3, dense_output=True).sol
    out = sw.simulate("clipped-lqr", **CAR, **B_DAMPERS, S0=0.0, duration=t_end, step=1e-3, x0=x0)
    ref = exact(out["time"])
    assert np.max(np.abs(out["suspension"] - ref[0])) < 2e-3 * np.max(np.abs(ref[0]))


@pytest.mark.parametrize("policy", LITERATURE)
def test_with_con_equal_coff_every_literature_policy_is_the_passive_damper(policy):
    r = sw.random_road_rms(policy, **CAR, coff=980.0, con=980.0, duration=16.0)
    passive = mean_square(**CAR, coff=980.0, con=980.0, alpha=0.5)
    for key in ("acceleration", "suspension", "tire"):
        assert r[key] == pytest.approx(float(passive[key]), rel=1e-10)


@pytest.mark.parametrize("policy", LITERATURE)
def test_literature_policies_with_a_lag_run_and_report_their_active_fraction(policy):
    r = sw.random_road_rms(policy, **CAR, **B_DAMPERS, duration=16.0, lag=0.01)
    assert all(r[k] > 0 and 0 < r["uncertainty"][k] < r[k] for k in sw.RESPONSES)
    assert 0 < r["active_fraction"] < 1


def test_lagged_add_reads_the_true_acceleration_the_same_in_every_slot():
    """With a force lag the acceleration is a function of the state, the same in every slot:
    the two-state ADD is well posed there and decides from it."""
    point = sw.make_point("add", **CAR, **B_DAMPERS, alpha=1.0, lag=0.01)
    assert all(np.array_equal(point.law[0], m[1]) for m in point.modes)
    assert not np.any(point.law[1])  # no sliding mode with a lag


@pytest.mark.parametrize("kwargs, name", [
    ({"policy": "clipped-lqr", "weights": (0.0, 0.01, 0.0)}, "q_s"),
    ({"policy": "clipped-lqr", "weights": (0.01, 0.01, -1.0)}, "r"),
    ({"policy": "sh-add", "crossover": -1.0}, "crossover"),
    ({"policy": "skyhook"}, "policy"),
])
def test_bad_settings_of_the_literature_policies_are_refused_by_name(kwargs, name):
    with pytest.raises(ValueError, match=name):
        sw.random_road_rms(**{"policy": "add", **CAR, **B_DAMPERS, "duration": 8.0, **kwargs})


def test_damper_forces_refuses_a_literature_policy_without_its_input():
    with pytest.raises(ValueError, match="acceleration"):
        sw.damper_forces("add", 0.1, 0.0, 100.0, 1000.0, 0.5)


def test_policy_table_ratios_are_over_the_best_passive_damper_of_each_index():
    """The passive references are minima of their index (closed forms at 0.98 and 1.02 times
    cs are not lower), and a table row agrees with an independent run on another road."""
    from studies import policy_comparison as pc

    passive = pc.best_passive()
    for index, p in passive.items():
        for factor in (0.98, 1.02):
            cs = factor * p["cs"]
            assert math.sqrt(sw.closed_forms(**CAR, coff=cs, con=cs, alpha=0.5)[index]) >= p["rms"] * (1 - 1e-12)
    table = pc.policy_table(run=dict(pc.RUN, first=64.0, fine=32.0), controllers={"ADD": ("add", 1.0)}, lags=(0.0,),
                           coefficient_lags=())
    assert [r["controller"] for r in table] == ["passive", "ADD"]
    row = table[1]
    other = sw.random_road_rms("add", **CAR, **B_DAMPERS, alpha=1.0, duration=64.0, seed=7)
    for index in pc.INDICES:
        rms = math.sqrt(other[index])
        se = 0.5 * other["uncertainty"][index] / rms
        assert abs(row[index]["rms"] - rms) < 4 * math.hypot(row[index]["ratio_se"] * passive[index]["rms"], se)
    assert "| ADD | 0 ms |" in pc.format_table(table)


def test_checked_in_policy_table_is_stored_rounded_and_complete():
    import json

    from studies import policy_comparison as pc

    table = json.loads(pc.RESULTS.read_text())
    assert table == pc.stored(table)
    assert len(table) == 1 + len(pc.CONTROLLERS) * (len(pc.LAGS) + len(pc.COEFFICIENT_LAGS))
    assert all(table[0][index]["ratio"] == 1.0 for index in pc.INDICES)
