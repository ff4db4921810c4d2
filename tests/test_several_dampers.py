"""Several semiactive dampers (issue 23, item 4): the full car's four corners, against
independent references (the lever arms of its free bodies, the model's own state space
at other damper values, its generated mean squares, the one-damper simulator on the
thesis car, solve_ivp)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import generated.full_car as full_car
import generated.quarter_car as quarter_car
import studies.switching as sw
from studies import several_dampers as sd
from studies.damper_policies import LQR_WEIGHTS, damper_forces

VALUES = {**{k: v for k, v in full_car.NOMINAL.items() if k in full_car.PARAMETERS}, "alpha": 0.5}
CORNERS = ("1", "2", "3", "4")   # front-left, rear-left, rear-right, front-right (full_car.STATES)


@pytest.fixture(scope="module")
def dampers():
    return sd.semiactive_dampers(full_car, VALUES)


def test_dampers_read_off_have_the_free_bodies_lever_arms(dampers):
    """Damper i's body terminal moves with heave + (lever) pitch + (half track) roll, its wheel
    terminal with the wheel; its tension accelerates the body by 1/ms, l/Iyy, (t/2)/Ixx per
    newton and the wheel by 1/mu_i (Newton's law on the free bodies; reciprocity fixes the signs)."""
    assert dampers["names"] == CORNERS
    v = VALUES
    for i, (lever, track, mu) in enumerate(((v["lf"], v["tf"], v["mu1"]), (v["lr"], v["tr"], v["mu2"]),
                                            (v["lr"], v["tr"], v["mu3"]), (v["lf"], v["tf"], v["mu4"]))):
        r2, r1 = dampers["velocities"][i]
        b2, b1 = dampers["forces"][i]
        s2, s1 = r2[0], r1[7 + i]
        assert np.allclose(np.abs(r2[:3] / s2), [1.0, lever, track / 2], rtol=1e-12)
        assert np.count_nonzero(r2) == 3 and np.count_nonzero(r1) == 1
        assert np.allclose(np.abs(b2[:3] * s2), [1 / v["ms"], lever / v["Iyy"], track / 2 / v["Ixx"]], rtol=1e-12)
        assert np.all(b2[:3] * r2[:3] > 0) and b1[7 + i] * r1[7 + i] > 0
        assert abs(b1[7 + i] * s1) == pytest.approx(1 / mu, rel=1e-12)
        assert np.count_nonzero(b2) == 3 and np.count_nonzero(b1) == 1


def test_on_off_modes_are_the_models_own_cars_with_those_passive_dampers(dampers):
    """Each of the 16 on-off modes against generated.full_car.state_space with coff_i = con_i
    = the mode's coefficient at every corner (values the read-off never used)."""
    modes = sd.damper_modes(dampers, "on-off")
    assert modes.shape == (16, 14, 14)
    for m, mode in enumerate(modes):
        c = {k: (VALUES[f"con{k}"] if (m >> i) & 1 else VALUES[f"coff{k}"]) for i, k in enumerate(CORNERS)}
        own = np.asarray(full_car.state_space(**{**VALUES, **{f"coff{k}": c[k] for k in CORNERS},
                                                 **{f"con{k}": c[k] for k in CORNERS}})[0])
        assert np.max(np.abs(mode - own)) <= 1e-12 * np.max(np.abs(own))


@pytest.mark.parametrize("policy", ["linear", "on-off"])
def test_passive_full_car_against_its_generated_mean_squares(policy):
    """The linear policy (the passive representation) and on-off dampers with coff = con (a
    passive car, through the enumerated modes) on identical tracks with the wheelbase delay,
    within 4 standard errors of generated.full_car.mean_square at the rounded delay's speed."""
    values = dict(VALUES)
    if policy == "on-off":
        cs = {k: full_car.NOMINAL[f"cs{k}"] for k in CORNERS}
        values.update({f"coff{k}": cs[k] for k in CORNERS} | {f"con{k}": cs[k] for k in CORNERS})
    r = sd.several_road_rms(full_car, policy, values, duration=64.0, seed=1)
    assert r["settings"]["speed"] == pytest.approx(20.0, rel=0.01)
    exact = full_car.mean_square(**values, speed=r["settings"]["speed"], tracks="identical",
                                 responses=list(sd.RESPONSES))
    for key in sd.RESPONSES:
        assert abs(r[key] - float(exact[key])) < 4 * r["uncertainty"][key], key
        assert r["closed_form"][key] == pytest.approx(float(exact[key]), rel=1e-12)


@pytest.mark.parametrize(("policy", "alpha"), [("on-off", 1.0), ("continuous", 0.5)])
def test_real_dampers_on_the_thesis_car_agree_with_the_one_damper_simulator(policy, alpha):
    """The thesis car read as a model with one damper, against random_road_rms (hand-written
    mode tables, its own road and step extrapolation) on another road."""
    p = {**quarter_car.NOMINAL, "alpha": alpha}
    keys = ("acceleration", "weighted_acceleration", "suspension", "tire")
    r = sd.several_road_rms(quarter_car, policy, p, responses=keys, duration=48.0, seed=2)
    other = sw.random_road_rms(policy, **p, duration=48.0, seed=5)
    for key in keys:
        assert abs(r[key] - other[key]) < 4 * math.hypot(r["uncertainty"][key], other["uncertainty"][key]), key


def start_state(seed):
    """A free decay's start: the body heaving, pitching and rolling, the wheels moving."""
    x0 = np.zeros(14)
    x0[:3] = [0.3, 0.2, -0.25]
    x0[7:11] = np.random.default_rng(seed).normal(0, 0.5, 4)
    return x0


def test_continuous_free_decay_converges_to_solve_ivp(dampers):
    """A free decay of the full car with continuous hybrid dampers: the ODE with every
    corner's coefficient decided by damper_forces and the car's A taken from
    generated.full_car.state_space at those coefficients, against the integrator at 1 and
    0.5 ms (first order in the step)."""
    x0 = start_state(4)
    rows = dampers["velocities"]
    coff, con = dampers["coff"], dampers["con"]

    def rhs(_, x):
        v2, v1 = rows[:, 0] @ x, rows[:, 1] @ x
        fs, _ = damper_forces("continuous", v2, v1, coff, con, 0.5)
        v21 = v2 - v1
        c = np.where(np.abs(v21) > 1e-12, -fs / np.where(v21 == 0, 1.0, v21), coff)
        a = np.asarray(full_car.state_space(**{**VALUES, **{f"coff{k}": c[i] for i, k in enumerate(CORNERS)},
                                               **{f"con{k}": c[i] for i, k in enumerate(CORNERS)}})[0])
        return a @ x

    exact = scipy.integrate.solve_ivp(rhs, (0.0, 0.15), x0, rtol=1e-10, atol=1e-12, max_step=2e-3).y[:, -1]
    errors = [np.max(np.abs(sd.free_response(full_car, "continuous", x0, 0.15, step, VALUES) - exact))
              for step in (1e-3, 5e-4)]
    scale = np.max(np.abs(exact))
    assert errors[0] < 0.02 * scale
    assert 0.35 < errors[1] / errors[0] < 0.65


def test_refusals_name_the_cause():
    with pytest.raises(ValueError, match="warp"):
        sd.several_road_rms(full_car, "on-off", VALUES, tracks="independent", duration=8.0)
    with pytest.raises(ValueError, match="policy must be one of"):
        sd.several_road_rms(full_car, "hybrid", VALUES, duration=8.0)
    with pytest.raises(ValueError, match="not both"):
        sd.several_road_rms(full_car, "on-off", VALUES, lag=0.01, coefficient_lag=0.01, duration=8.0)
    with pytest.raises(ValueError, match="force lag on the linear policy"):
        sd.several_road_rms(full_car, "linear", VALUES, lag=0.01, duration=8.0)
    with pytest.raises(ValueError, match="follows the road's height"):
        sd.several_road_rms(full_car, "linear", VALUES, responses=("heave",), duration=8.0)


@pytest.mark.parametrize("policy", sd.LITERATURE)
def test_literature_laws_on_one_damper_are_the_thesis_cars(policy):
    """The thesis car read as a model with one damper: the tension row and the crossover of
    damper_policies' hand-written laws."""
    from studies.damper_policies import SH_ADD_CROSSOVER, _tension

    p = {**quarter_car.NOMINAL, "alpha": 1.0}
    law = sd.literature_laws(sd.semiactive_dampers(quarter_car, p), policy)
    written = _tension(policy, p["ms"], p["mu"], p["ks"], p["ku"], 0.0, None)
    assert np.allclose(law["tension"][0], written, rtol=1e-9, atol=1e-9 * np.max(np.abs(written)))
    assert law["crossover"][0] == pytest.approx(SH_ADD_CROSSOVER * math.sqrt(p["ks"] / p["ms"]), rel=1e-12)


def test_literature_policy_on_the_thesis_car_agrees_with_the_one_damper_simulator():
    p = {**quarter_car.NOMINAL, "alpha": 1.0}
    keys = ("acceleration", "weighted_acceleration", "suspension", "tire")
    r = sd.several_road_rms(quarter_car, "sh-add", p, responses=keys, duration=48.0, seed=2)
    other = sw.random_road_rms("sh-add", **p, duration=48.0, seed=5)
    for key in keys:
        assert abs(r[key] - other[key]) < 4 * math.hypot(r["uncertainty"][key], other["uncertainty"][key]), key


def test_the_full_cars_add_sliding_mode_holds_the_body_still(dampers):
    """With the sliding tensions the body's heave, pitch and roll accelerations (state rows
    of x1, x2, x3) vanish for every state: four dampers, three body motions."""
    law = sd.literature_laws(dampers, "add")
    closed = dampers["undamped"] - dampers["tension"] @ law["tension"]
    assert np.max(np.abs(closed[:3])) <= 1e-9 * np.max(np.abs(dampers["undamped"][:3]))


def test_the_full_cars_clipped_lqr_gain_minimises_its_lq_cost(dampers):
    """The stationary cost of the active law T = K x (Lyapunov solve of the closed loop with
    the four road velocities independent: the LQ gain does not depend on the noise) is not
    lowered by perturbing K in any of 30 random directions."""
    law = sd.literature_laws(dampers, "clipped-lqr")
    a0, beta = dampers["undamped"], dampers["tension"]
    r2, r1 = dampers["velocities"][:, 0], dampers["velocities"][:, 1]
    g = r2 @ beta
    travel = np.linalg.solve(a0.T, (r2 - r1).T).T
    tire = np.linalg.solve(a0.T, r1.T).T
    road = np.asarray(full_car.state_space(**VALUES)[1])[:, 4:]
    q_s, q_t, r = LQR_WEIGHTS

    def cost(k):
        x = scipy.linalg.solve_continuous_lyapunov(a0 - beta @ k, -road @ road.T)
        acc = r2 @ a0 - g @ k
        q = (acc.T @ acc + q_s * (travel.T * law["sigma_s"] ** 2) @ travel
             + q_t * (tire.T * law["sigma_t"] ** 2) @ tire + r * k.T @ np.diag(np.diag(g) ** 2) @ k)
        return float(np.trace(q @ x))

    best = cost(law["tension"])
    rng = np.random.default_rng(6)
    for _ in range(30):
        step = rng.standard_normal(law["tension"].shape) * np.abs(law["tension"]).max() * 1e-3
        assert cost(law["tension"] + step) >= best * (1 - 1e-12)


@pytest.mark.parametrize(("policy", "lags"), [("on-off", {"lag": 0.01}), ("add", {"coefficient_lag": 0.01})])
def test_lagged_dampers_on_the_thesis_car_agree_with_the_one_damper_simulator(policy, lags):
    """A 10 ms force lag (on-off) and a 10 ms coefficient lag (the two-state ADD, decided
    from the true acceleration: it slides) on the thesis car read as a model with one
    damper, against random_road_rms with the same lag (its own lagged modes and graded
    damper, another integrator) on another road."""
    p = {**quarter_car.NOMINAL, "alpha": 1.0}
    keys = ("acceleration", "weighted_acceleration", "suspension", "tire")
    r = sd.several_road_rms(quarter_car, policy, p, responses=keys, duration=32.0, seed=2, **lags)
    other = sw.random_road_rms(policy, **p, duration=32.0, seed=5, **lags)
    for key in keys:
        assert abs(r[key] - other[key]) < 4 * math.hypot(r["uncertainty"][key], other["uncertainty"][key]), key


@pytest.mark.parametrize("kind", ["lag", "coefficient_lag"])
def test_lagged_continuous_free_decay_converges_to_solve_ivp(dampers, kind):
    """The full car's free decay with continuous hybrid dampers and a 10 ms force or
    coefficient lag: the ODE with the four delivered forces (tau dF/dt = F_demand - F) or
    coefficients (tau dc/dt = c_cmd - c) as states, the car's A from
    generated.full_car.state_space, against the integrator at 1 and 0.5 ms."""
    tau = 0.01
    x0 = start_state(7)
    rows = dampers["velocities"]
    coff, con = dampers["coff"], dampers["con"]
    undamped = np.asarray(full_car.state_space(**{**VALUES, **{f"coff{k}": 0.0 for k in CORNERS},
                                                  **{f"con{k}": 0.0 for k in CORNERS}})[0])

    def car(c):
        return np.asarray(full_car.state_space(**{**VALUES, **{f"coff{k}": c[i] for i, k in enumerate(CORNERS)},
                                                  **{f"con{k}": c[i] for i, k in enumerate(CORNERS)}})[0])

    def rhs(_, z):
        x, m = z[:14], z[14:]
        v2, v1 = rows[:, 0] @ x, rows[:, 1] @ x
        v21 = v2 - v1
        fs, _ = damper_forces("continuous", v2, v1, coff, con, 0.5)
        if kind == "coefficient_lag":
            command = np.where(v21 != 0, -fs / np.where(v21 != 0, v21, 1.0), con)
            return np.concatenate([car(m) @ x, (command - m) / tau])
        # the delivered forces F (on the upper terminals, N) enter through each damper's
        # column, read from the model's A with a unit damper at that corner alone:
        # A(1) - A(0) = -beta_i (r2_i - r1_i), dx/dt = A(0) x + sum_i beta_i F_i
        return np.concatenate([undamped @ x + columns @ m, (fs - m) / tau])

    columns = np.zeros((14, 4))
    for i in range(4):
        rel = rows[i, 0] - rows[i, 1]
        columns[:, i] = -(car(np.where(np.arange(4) == i, 1.0, 0.0)) - undamped) @ rel / (rel @ rel)

    start = np.concatenate([x0, coff if kind == "coefficient_lag" else np.zeros(4)])
    exact = scipy.integrate.solve_ivp(rhs, (0.0, 0.15), start, rtol=1e-10, atol=1e-12, max_step=2e-3).y[:14, -1]
    errors = [np.max(np.abs(sd.free_response(full_car, "continuous", x0, 0.15, step, VALUES, **{kind: tau}) - exact))
              for step in (1e-3, 5e-4)]
    assert errors[0] < 0.02 * np.max(np.abs(x0))
    assert 0.35 < errors[1] / errors[0] < 0.65


def test_the_half_car_two_dampers_against_its_own_state_space_and_mean_squares():
    """generated.half_car (dampers f and r): its 4 on-off modes are its own A with those
    passive dampers, and the linear policy on identical tracks with the wheelbase delay is
    within 4 standard errors of its generated mean squares."""
    import generated.half_car as half_car

    values = {**half_car.NOMINAL, "alpha": 1.0}
    modes = sd.damper_modes(sd.semiactive_dampers(half_car, values), "on-off")
    assert modes.shape[0] == 4
    for m, mode in enumerate(modes):
        c = {k: values[f"con{k}"] if (m >> i) & 1 else values[f"coff{k}"] for i, k in enumerate(("f", "r"))}
        own = np.asarray(half_car.state_space(**{**values, **{f"coff{k}": v for k, v in c.items()},
                                                 **{f"con{k}": v for k, v in c.items()}})[0])
        assert np.max(np.abs(mode - own)) <= 1e-12 * np.max(np.abs(own))
    keys = ("heave_acceleration", "pitch_acceleration", "seat_weighted_acceleration", "front_suspension", "rear_tire")
    r = sd.several_road_rms(half_car, "linear", values, responses=keys, duration=64.0, seed=3)
    exact = half_car.mean_square(**values, speed=r["settings"]["speed"], tracks="identical", responses=list(keys))
    for key in keys:
        assert abs(r[key] - float(exact[key])) < 4 * r["uncertainty"][key], key
