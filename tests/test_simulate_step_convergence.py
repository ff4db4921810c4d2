"""``simulate`` converged in the step (issue 23.6): the residual it reports against
independent computations (solve_ivp of the switched ODE, two runs at one step each), its
first order, the converged history against a run at the finest step on the same road, and
``step_tolerance=None`` as the integrator was before."""
import numpy as np
import pytest
import scipy.integrate

import studies.simulator as simulator
import studies.switching as sw
from studies.real_damper import decision, make_point

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}
B_DAMPERS = {"coff": 196.0, "con": 2156.0}  # configuration B of section 3.3
X0 = [-0.05, 0.0, 0.0, 0.3]
STATES = [("suspension", 0), ("sprung_velocity", 1), ("tire", 2), ("unsprung_velocity", 3)]


def rms_difference(fine, coarse):
    """rms(fine - coarse) / rms(fine), written out again."""
    return float(np.linalg.norm(fine - coarse) / np.linalg.norm(fine))


def ode_free_response(policy, alpha, lag, t_end):
    """solve_ivp of the free decay, the policy deciding continuously (with a force lag
    ``tau dF/dt = F_demand - F``)."""
    ms, mu, ks, ku = CAR.values()

    def rhs(_, y):
        s, v2, t, v1 = y[:4]
        demand_s, demand_u = (float(f) for f in sw.damper_forces(policy, v2, v1, *B_DAMPERS.values(), alpha))
        f_s, f_u = (y[4], y[5]) if lag else (demand_s, demand_u)
        out = [v2 - v1, (-ks * s + f_s) / ms, v1, (ks * s - ku * t + f_u) / mu]
        return out + ([(demand_s - f_s) / lag, (demand_u - f_u) / lag] if lag else [])

    y0 = X0 + ([0.0, 0.0] if lag else [])
    return scipy.integrate.solve_ivp(rhs, (0.0, t_end), y0, method="DOP853", rtol=1e-11, atol=1e-13,
                                     max_step=1e-3, dense_output=True).sol


@pytest.mark.parametrize("alpha, lag", [(1.0, 0.0), (1.0, 0.01)])
def test_the_residual_is_the_error_of_the_history_returned_against_solve_ivp(alpha, lag):
    """A free on-off decay (S0 = 0: no road, so each level is the plain run at its step):
    the residual is rms(y_{h/2} - y_h) / rms(y_{h/2}) of two step_tolerance=None runs, it
    halves with the step (the decision held over a step is a first-order error), and it is
    the error of the history returned (the h/2 run) against solve_ivp within 10 %."""
    t_end = 1.0
    exact = ode_free_response("on-off", alpha, lag, t_end)
    residuals = []
    for h in (1e-3, 5e-4):
        kwargs = dict(alpha=alpha, S0=0.0, duration=t_end, x0=X0, lag=lag)
        out = sw.simulate("on-off", **CAR, **B_DAMPERS, step=h, step_tolerance=1e-9, max_halvings=0, **kwargs)
        assert out["step"] == h / 2 and out["converged"] is False
        plain_h = sw.simulate("on-off", **CAR, **B_DAMPERS, step=h, step_tolerance=None, **kwargs)
        plain_half = sw.simulate("on-off", **CAR, **B_DAMPERS, step=h / 2, step_tolerance=None, **kwargs)
        reference = exact(out["time"])
        keys = STATES + ([("damper_force", 5)] if lag else [])
        for key, row in keys:
            assert np.array_equal(out[key], plain_half[key][::2])
            assert out["step_residual"][key] == pytest.approx(rms_difference(plain_half[key][::2], plain_h[key]),
                                                              rel=1e-12)
            true_error = rms_difference(reference[row], out[key])
            assert 0.9 < out["step_residual"][key] / true_error < 1.1
        residuals.append(out["step_residual"])
    for key, _ in STATES:
        assert 1.8 < residuals[0][key] / residuals[1][key] < 2.2  # first order


def test_the_continuous_policy_converges_at_once_and_its_residual_bounds_its_error():
    """The continuous skyhook's force is continuous in the state: at 1 ms its residual is
    far below the tolerance, and above the history's true error (solve_ivp)."""
    exact = ode_free_response("continuous", 0.5, 0.0, 1.0)
    out = sw.simulate("continuous", **CAR, **B_DAMPERS, alpha=0.5, S0=0.0, duration=1.0, x0=X0)
    assert out["converged"] is True and out["step"] == 5e-4
    reference = exact(out["time"])
    for key, row in STATES:
        true_error = rms_difference(reference[row], out[key])
        assert true_error < out["step_residual"][key] < 1e-3


@pytest.mark.parametrize("kwargs", [dict(policy="on-off", alpha=1.0, lag=0.01),
                                    dict(policy="continuous", alpha=0.5),
                                    dict(policy="on-off", alpha=1.0, coefficient_lag=0.01)])
def test_the_converged_history_is_the_finest_run_on_the_same_road(kwargs):
    """On a random road, the default run from 1 ms against today's integrator at 0.125 ms
    (the road's finest step) sampled at the same times: below the tolerance and within 1.5
    times the residual reported (an estimate, not a bound: first order makes the h/2
    run's distance to h/8 0.75 of it; measured 0.6-0.7 with the force lag, 0.25-0.5 for
    the continuous policy, 0.3-1.3 with the coefficient lag), and far closer than the
    road's own size (another seed differs by order one)."""
    common = dict(**CAR, **B_DAMPERS, S0=1.0, duration=1.0, seed=5)
    out = sw.simulate(**kwargs, **common, step=1e-3)
    fine = sw.simulate(**kwargs, **common, step=1.25e-4, step_tolerance=None)
    assert out["converged"] is True and out["step"] in (5e-4, 2.5e-4, 1.25e-4)
    assert np.array_equal(out["time"], fine["time"][::8])
    for key, value in out["step_residual"].items():
        difference = rms_difference(fine[key][::8], out[key])
        assert difference <= 1.5 * value and difference < sw.STEP_TOLERANCE
    other_road = sw.simulate(**kwargs, **{**common, "seed": 6}, step=1.25e-4, step_tolerance=None)
    assert rms_difference(fine["suspension"], other_road["suspension"]) > 0.3


def test_ideal_on_off_on_a_road_reports_that_it_did_not_converge():
    """The ideal on-off damper's acceleration jumps at every switch, and a switch moved by
    a step changes the sample there by the whole jump: the pathwise residual of the
    acceleration stays above 2 % down to 0.125 ms, which the run says; its history is then
    the 0.125 ms run's itself."""
    common = dict(**CAR, **B_DAMPERS, alpha=1.0, S0=1.0, duration=1.0, seed=2)
    out = sw.simulate("on-off", **common)
    fine = sw.simulate("on-off", **common, step=1.25e-4, step_tolerance=None)
    assert out["converged"] is False and out["step"] == 1.25e-4
    assert out["step_residual"]["acceleration"] > sw.STEP_TOLERANCE
    assert out["step_residual"]["suspension"] < sw.STEP_TOLERANCE
    for key in ("suspension", "acceleration", "weighted_acceleration", "mode"):
        assert np.array_equal(out[key], fine[key][::8])


@pytest.mark.parametrize("kwargs", [dict(policy="on-off", alpha=1.0), dict(policy="on-off", alpha=0.5, lag=0.01),
                                    dict(policy="clipped-lqr", coefficient_lag=0.01)])
def test_no_step_tolerance_is_the_plain_integrator(kwargs):
    """step_tolerance=None: the one-step run as before issue 23 (the batch's trajectory at
    h, the point built as simulate built it), to the bit."""
    out = sw.simulate(**kwargs, **CAR, **B_DAMPERS, S0=1.0, duration=0.3, seed=4, step_tolerance=None)
    point = make_point(kwargs["policy"], **CAR, **B_DAMPERS, alpha=kwargs.get("alpha", 0.5), S0=1.0,
                       lag=kwargs.get("lag", 0.0), seed=4, burn_in=0.0,
                       coefficient_lag=kwargs.get("coefficient_lag", 0.0))
    plain = simulator.Batch([point], decision, step=1e-3, chains=1, levels=1).trajectory(301)
    assert np.array_equal(out["suspension"], plain["x"][:, 0]) and np.array_equal(out["tire"], plain["x"][:, 2])
    assert np.array_equal(out["acceleration"], plain["acceleration"])
    assert np.array_equal(out["mode"], plain["mode"])
    assert out["step"] == 1e-3 and out["step_residual"] is None and out["converged"] is None


def test_one_linear_mode_is_exact_at_the_step_given():
    out = sw.simulate("linear", **CAR, **B_DAMPERS, S0=1.0, duration=0.2)
    plain = sw.simulate("linear", **CAR, **B_DAMPERS, S0=1.0, duration=0.2, step_tolerance=None)
    assert np.array_equal(out["suspension"], plain["suspension"])
    assert out["converged"] is True and set(out["step_residual"].values()) == {0.0}


@pytest.mark.parametrize("bad, message", [(dict(step_tolerance=0.0), "step_tolerance"),
                                          (dict(max_halvings=11), "max_halvings")])
def test_bad_convergence_settings_are_named(bad, message):
    with pytest.raises(ValueError, match=message):
        sw.simulate("on-off", **CAR, **B_DAMPERS, duration=0.1, **bad)
