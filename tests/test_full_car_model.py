"""Claims about the full-car model of thesis chapter 4 (Table 4.2 states, (4.1)-(4.5),
Appendices 2 and 3), each checked against an independent computation.

The independent formulation is written here, numerically, in ABSOLUTE coordinates
``q = [z, theta, phi, z_u1..z_u4]``: mass, damping and stiffness matrices assembled from
the stretch vector of every element (energy form ``k (g.q)^2 / 2``), with the corner
kinematics ``z - x theta + y phi`` (x forward, y right).  It shares no code with the
engine or ``models/full_car.py`` beyond the Table 4.1 numbers.
"""
from __future__ import annotations

import functools

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import linear_sum_assignment

import thesis
from derive import network
from generated import full_car as generated_full_car
from models.printed import full_car

CORNER_NAMES = {1: "front_left", 2: "rear_left", 3: "rear_right", 4: "front_right"}


@functools.cache
def net():
    """The full car's network, built once per worker that runs this file."""
    return network.build(thesis.FULL_CAR)


@functools.cache
def ss():
    return network.state_space(net())


CONFIGS = {"passive": None, "skyhook": 1.0, "groundhook": 0.0, "hybrid": 0.5}
FREQUENCIES = (0.5, 2.0, 7.0, 25.0, 60.0, 150.0)  # rad/s, across body and wheel-hop modes

# An asymmetric car with every parameter distinct, tire damping and a rear bar, so that a
# swapped corner, a wrong track or a missing cu cannot hide behind the symmetry of
# Table 4.1.
GENERIC = {
    "ms": 1380.0, "Ixx": 495.0, "Iyy": 2310.0, "kf": 17300.0, "kr": 6400.0,
    "tf": 1.55, "tr": 1.33, "lf": 1.10, "lr": 1.70, "xd": -0.32, "yd": -0.38,
    "mu1": 41.0, "mu2": 36.5, "mu3": 33.0, "mu4": 44.0,
    "ks1": 20500.0, "ks2": 16800.0, "ks3": 18100.0, "ks4": 19300.0,
    "ku1": 171000.0, "ku2": 182000.0, "ku3": 176500.0, "ku4": 168000.0,
    "cu1": 120.0, "cu2": 150.0, "cu3": 90.0, "cu4": 210.0,
    "coff1": 260.0, "coff2": 330.0, "coff3": 300.0, "coff4": 240.0,
    "con1": 2800.0, "con2": 3600.0, "con3": 3300.0, "con4": 2500.0,
    "alpha": 0.37,
}


# --------------------------------------------------------------------------------------
# Independent formulation: absolute coordinates
# --------------------------------------------------------------------------------------


def absolute_model(p):
    """``M q'' + C q' + K q = K_road x_xi + C_road v_xi`` from element stretch vectors."""
    x = np.array([p["lf"], -p["lr"], -p["lr"], p["lf"]])  # corners, forward of the c.g.
    y = np.array([-p["tf"], -p["tr"], p["tr"], p["tf"]]) / 2  # corners, right of the c.g.
    body = np.hstack([np.column_stack([np.ones(4), -x, y]), np.zeros((4, 4))])
    wheel = np.hstack([np.zeros((4, 3)), np.eye(4)])
    suspension = body - wheel  # deflection = corner height - wheel height

    def corner(name):
        return np.diag([p[f"{name}{i}"] for i in (1, 2, 3, 4)])

    hooked = corner("con") - corner("coff")
    K = suspension.T @ corner("ks") @ suspension + wheel.T @ corner("ku") @ wheel
    for left, right, track, bar in ((0, 3, p["tf"], p["kf"]), (1, 2, p["tr"], p["kr"])):
        twist = (suspension[left] - suspension[right]) / track
        K += bar * np.outer(twist, twist)
    C = (suspension.T @ corner("coff") @ suspension
         + p["alpha"] * body.T @ hooked @ body
         + (1 - p["alpha"]) * wheel.T @ hooked @ wheel
         + wheel.T @ corner("cu") @ wheel)
    M = np.diag([p["ms"], p["Iyy"], p["Ixx"]] + [p[f"mu{i}"] for i in (1, 2, 3, 4)])
    return M, C, K, wheel.T @ corner("ku"), wheel.T @ corner("cu"), suspension


def absolute_eigenvalues(p):
    M, C, K, *_ = absolute_model(p)
    Minv = np.linalg.inv(M)
    first_order = np.block([[np.zeros((7, 7)), np.eye(7)], [-Minv @ K, -Minv @ C]])
    return np.linalg.eigvals(first_order)


def absolute_responses(p, w):
    """Responses at ``w`` rad/s per unit road velocity at each corner (columns)."""
    M, C, K, K_road, C_road, suspension = absolute_model(p)
    jw = 1j * w
    # x_xi = v_xi / (j w): displacement and velocity inputs consistent, as in Table 4.3
    q = np.linalg.solve(-w**2 * M + jw * C + K, K_road / jw + C_road)
    accel = -w**2 * q[:3]
    return {
        "body": q[:3],
        "body_acceleration": accel,
        "suspension": suspension @ q,
        "tire": q[3:] - np.eye(4) / jw,
        "driver_seat_acceleration": accel[0] - p["xd"] * accel[1] + p["yd"] * accel[2],
    }


# --------------------------------------------------------------------------------------
# The derived model, evaluated
# --------------------------------------------------------------------------------------


def values(config, **overrides):
    """Table 4.1 values of a configuration (the generated module's validated values)."""
    return generated_full_car.parameters(config, **overrides)


def evaluate(matrix, p):
    subs = {s: p[s.name] for s in matrix.free_symbols}
    return np.array(matrix.subs(subs).evalf(), dtype=float)


PARAMETERS = [p.symbol for p in thesis.FULL_CAR.parameters]


@functools.lru_cache(maxsize=None)
def _matrices_function():
    return sp.lambdify(PARAMETERS, full_car.state_matrices(), "numpy")


def derived_matrices(p):
    """The engine's symbolic A, L evaluated at the values ``p`` (by name)."""
    A, L = _matrices_function()(*[p[s.name] for s in PARAMETERS])
    return np.array(A, dtype=float), np.array(L, dtype=float)


@functools.lru_cache(maxsize=None)
def _output_functions():
    return {name: sp.lambdify(PARAMETERS, [ss().C[name], ss().E[name].row_join(ss().D[name])], "numpy")
            for name in thesis.FULL_CAR.responses}


def output_rows(p):
    args = [p[s.name] for s in PARAMETERS]
    return {name: tuple(np.array(m, dtype=float).ravel() for m in f(*args))
            for name, f in _output_functions().items()}


def state_response(A, L, w):
    """States per unit road velocity at each corner, x_xi = v_xi / (j w)."""
    jw = 1j * w
    inputs = np.vstack([np.eye(4) / jw, np.eye(4)])  # xi = [x_xi; v_xi]
    return np.linalg.solve(jw * np.eye(A.shape[0]) - A, L @ inputs), inputs


def thesis_tire_deflections(X, inputs, p):
    """x'12..x'15 from the states by (4.2)-(4.4) and (4.1), typed from section 4.1."""
    tf, tr = p["tf"], p["tr"]
    x = inputs[:4]
    twist = (x[0] - x[3]) / tf - (x[1] - x[2]) / tr
    x12, x13, x14 = X[11] - tf / 4 * twist, X[12] + tr / 4 * twist, X[13] - tr / 4 * twist
    x15 = (X[3] + X[11] - X[6]) - ((X[4] + X[12]) - (X[5] + X[13])) * tf / tr + tf / 4 * twist
    return np.array([x12, x13, x14, x15])


def derived_responses(A, L, p, w):
    X, inputs = state_response(A, L, w)
    rate = A @ X + L @ inputs
    rows = output_rows(p)
    seat_C, seat_D = rows["driver_seat_acceleration"]
    return {
        "body": np.array([rows[n][0] @ X + rows[n][1] @ inputs
                          for n in ("heave", "pitch", "roll")]),
        "body_acceleration": rate[:3],
        "suspension": X[3:7],
        "tire": thesis_tire_deflections(X, inputs, p),
        "tire_output_maps": np.array([rows[f"{c}_tire"][0] @ X + rows[f"{c}_tire"][1] @ inputs
                                      for c in CORNER_NAMES.values()]),
        "driver_seat_acceleration": seat_C @ X + seat_D @ inputs,
    }


def worst_response_error(A, L, p):
    """Largest difference from the absolute model over outputs, inputs and frequencies,
    relative to the size of that output at that frequency."""
    worst = 0.0
    for w in FREQUENCIES:
        ref, got = absolute_responses(p, w), derived_responses(A, L, p, w)
        for name, r in ref.items():
            scale = np.max(np.abs(r))
            worst = max(worst, np.max(np.abs(got[name] - r)) / scale)
    return worst


def assert_same_spectrum(found, expected, rtol):
    cost = np.abs(found[:, None] - expected[None, :])
    rows, cols = linear_sum_assignment(cost)
    rel = np.abs(found[rows] - expected[cols]) / np.abs(expected[cols])
    assert rel.max() < rtol, f"eigenvalues differ by {rel.max():.2e} relative"


CASES = [(config, config) for config in CONFIGS] + [("generic", "hybrid")]


def case_values(case, config):
    return {**GENERIC, "xd": -0.32, "yd": -0.38} if case == "generic" else values(config)


# --------------------------------------------------------------------------------------
# (a) the derived A, L against absolute coordinates
# --------------------------------------------------------------------------------------


@pytest.mark.parametrize("case, config", CASES)
def test_eigenvalues_match_absolute_coordinates(case, config):
    p = case_values(case, config)
    A, _ = derived_matrices(p)
    assert_same_spectrum(np.linalg.eigvals(A), absolute_eigenvalues(p), rtol=1e-9)


@pytest.mark.parametrize("case, config", CASES)
def test_frequency_responses_match_absolute_coordinates(case, config):
    """Body heave/pitch/roll and their accelerations, the four suspension and tire
    deflections and the driver-seat acceleration, per unit road velocity at each corner."""
    p = case_values(case, config)
    A, L = derived_matrices(p)
    assert worst_response_error(A, L, p) < 1e-9


def test_tire_deflection_output_maps_match_equations_4_1_to_4_4():
    p = case_values("generic", "hybrid")
    A, L = derived_matrices(p)
    for w in FREQUENCIES:
        got = derived_responses(A, L, p, w)
        np.testing.assert_allclose(got["tire_output_maps"], got["tire"], rtol=1e-12,
                                   atol=1e-12 * np.abs(got["tire"]).max())


def test_equations_of_motion_equal_the_energy_assembly():
    """The module's Newton-Euler balances (element forces on the corners, moments about
    the c.g.) against the stretch-vector assembly above, matrix by matrix."""
    p = GENERIC
    eom = network.equations_of_motion(net())
    F = sp.Matrix(eom.F)
    derived = (eom.M, -F.jacobian(list(net().qdot)), -F.jacobian(list(net().q)), F.jacobian(list(net().r)), F.jacobian(list(net().rdot)))
    for got, expected in zip(derived, absolute_model(p)[:5]):
        np.testing.assert_allclose(evaluate(got, p), expected, rtol=1e-12, atol=1e-9)


# --------------------------------------------------------------------------------------
# (b) passive is a substitution
# --------------------------------------------------------------------------------------


def test_passive_substitution_removes_alpha_and_equals_the_hooks_free_car():
    A, L = full_car.state_matrices()
    cs = {i: sp.Symbol(f"cs{i}", nonnegative=True) for i in (1, 2, 3, 4)}
    passive = {**{full_car.coff[i]: cs[i] for i in cs}, **{full_car.con[i]: cs[i] for i in cs}}
    A_p, L_p = A.subs(passive), L.subs(passive)
    free = A_p.free_symbols | L_p.free_symbols
    assert not free & ({full_car.alpha} | set(full_car.coff.values()) | set(full_car.con.values()))
    # and numerically it is the absolute-coordinate car with dampers cs only
    p = values("passive")
    p_abs = {**p, "alpha": 0.0}
    A_num, L_num = evaluate(A_p, p), evaluate(L_p, p)
    assert_same_spectrum(np.linalg.eigvals(A_num), absolute_eigenvalues(p_abs), 1e-9)
    assert worst_response_error(A_num, L_num, p_abs) < 1e-9


# --------------------------------------------------------------------------------------
# (c) symmetric car: roll decouples (section 4.2)
# --------------------------------------------------------------------------------------

# Table 4.3 velocity patterns at corners 1..4
HEAVE = np.array([1.0, 1.0, 1.0, 1.0])
PITCH = np.array([1.0, -1.0, -1.0, 1.0])
ROLL = np.array([1.0, 1.0, -1.0, -1.0])


def modal_responses(A, L, v):
    """(heave, pitch, roll) accelerations and the Table 4.3 suspension combinations for
    the road velocity pattern ``v`` (Table 4.3), at every test frequency."""
    out = []
    for w in FREQUENCIES:
        X, inputs = state_response(A, L, w)
        rate = (A @ X + L @ inputs) @ v
        s = X[3:7] @ v
        out.append([rate[0], rate[1], rate[2],
                    s.sum(), (s[0] + s[3]) - (s[1] + s[2]), (s[0] + s[1]) - (s[2] + s[3])])
    return np.abs(np.array(out))  # rows: frequency; columns as listed


@pytest.mark.parametrize("config", CONFIGS)
def test_symmetric_car_roll_is_decoupled_from_heave_and_pitch(config):
    A, L = derived_matrices(values(config))
    # exact zeros in exact arithmetic; 1e-10 of the excited responses leaves room for
    # rounding in the 14x14 solves (observed ~1e-12)
    for pattern in (HEAVE, PITCH):
        r = modal_responses(A, L, pattern)
        assert np.all(r[:, [2, 5]] < 1e-10 * r[:, [0, 1, 3, 4]].max(axis=1, keepdims=True))
    r = modal_responses(A, L, ROLL)
    assert np.all(r[:, [0, 1, 3, 4]] < 1e-10 * r[:, [2, 5]].max(axis=1, keepdims=True))


def test_asymmetric_car_couples_roll_so_the_decoupling_test_can_fail():
    A, L = derived_matrices(values("hybrid", mu4=48.0))
    r = modal_responses(A, L, HEAVE)
    assert np.all(r[:, 2] > 1e-6 * r[:, 0])


# --------------------------------------------------------------------------------------
# (4.1): what the elimination of x'15 assumes
# --------------------------------------------------------------------------------------


def test_equation_4_1_is_the_engines_front_right_tire_deflection():
    """The engine writes the unshifted front-right tire deflection, which is not a
    state, through the 14 states and the road heights: that is (4.1) as printed."""
    x = full_car.STATES
    xi = full_car.INPUTS
    tf, tr = full_car.tf, full_car.tr
    twist = (xi[0] - xi[3]) / tf - (xi[1] - xi[2]) / tr
    printed_4_1 = (x[3] + x[11] - x[6]) - ((x[4] + x[12]) - (x[5] + x[13])) * tf / tr + tf / 4 * twist
    C, E = ss().C["front_right_tire"], ss().E["front_right_tire"]
    derived = (C * sp.Matrix(x))[0, 0] + (E * sp.Matrix(xi[:4]))[0, 0]
    assert sp.simplify(derived - printed_4_1) == 0
    assert all(d == 0 for d in ss().D["front_right_tire"])


def test_a_rigid_body_has_no_corner_warp_so_one_tire_deflection_is_not_a_state():
    """(4.1) is exact: the corner heights z - x theta + y phi of a rigid body have zero
    warp (z_c1 - z_c4)/tf - (z_c2 - z_c3)/tr, so road + tire + suspension deflection at
    the four corners satisfy one relation, and the eight spring deflections hold only
    seven independent positions."""
    h = net().heights
    warp = (h["body.corner1"] - h["body.corner4"]) / full_car.tf - (h["body.corner2"] - h["body.corner3"]) / full_car.tr
    assert sp.simplify(warp) == 0
    springs = [st.form for st in net().stretches if st.kind == "spring" and "anti-roll" not in st.element]
    rows = sp.Matrix([[sp.diff(f, q) for q in net().q] for f in springs])
    assert len(springs) == 8 and rows.rank() == 7


def test_the_engines_own_basis_has_the_eigenvalues_of_table_4_2s():
    """Without the declared Table 4.2 states the engine picks its own minimal basis;
    the dynamics are the same."""
    import dataclasses

    # without the declared basis the road heights are no inputs, so heights (heave,
    # pitch, roll) have no stationary mean square and are refused: keep the rest
    from derive.vocabulary import Displacement

    responses = {k: r for k, r in thesis.FULL_CAR.responses.items() if not isinstance(r, Displacement)}
    auto = dataclasses.replace(thesis.FULL_CAR, states=None, roads=list(thesis.FULL_CAR.road_inputs()), responses=responses)
    ss = network.state_space(network.build(auto))
    p = case_values("generic", "hybrid")
    A_auto = evaluate(ss.A, p)
    A14, _ = derived_matrices(p)
    assert A_auto.shape == (14, 14)
    assert_same_spectrum(np.linalg.eigvals(A_auto), np.linalg.eigvals(A14), 1e-9)


# --------------------------------------------------------------------------------------
# (d) printed versus derived: every reported discrepancy is real
# --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def records():
    return full_car.discrepancies()


def test_appendix3_as_printed_equals_the_derivation_entry_by_entry(records):
    assert [r.item for r in records if r.item.startswith("Appendix 3")] == []


@pytest.mark.parametrize("case, config", [("table", "hybrid"), ("generic", "hybrid")])
def test_appendix3_as_printed_passes_the_absolute_coordinate_check(case, config):
    p = case_values(case, config)
    pA, pL = full_car.printed_appendix3()
    A, L = evaluate(pA, p), evaluate(pL, p)
    assert_same_spectrum(np.linalg.eigvals(A), absolute_eigenvalues(p), 1e-9)
    assert worst_response_error(A, L, p) < 1e-9


def test_literal_reading_of_L1108_fails_where_the_ocr_reading_passes():
    """L1108 is OCR'd as "cu^4/mu^4"; read literally, the front-right tire damping would
    enter as cu4**4/mu4**4.  With tire damping on, only cu4/mu4 reproduces the absolute
    model."""
    pA, pL = full_car.printed_appendix3()
    literal = pL.as_mutable()
    literal[10, 7] = full_car.cu[4] ** 4 / full_car.mu[4] ** 4
    p = GENERIC
    assert worst_response_error(evaluate(pA, p), evaluate(pL, p), p) < 1e-9
    assert worst_response_error(evaluate(pA, p), evaluate(literal, p), p) > 1e-3


def test_reported_discrepancies_are_the_six_appendix2_errata(records):
    assert [r.item for r in records] == [
        "(A2.2)", "(A2.4)", "(A2.7)", "(A2.8)", "(A2.13)", "(A2.14)"]
    assert all("No explanation" not in r.explanation for r in records)


def numeric_matrices_from_equations(equations, p):
    """A and L from 14 equations linear in xdot1..xdot14, solved numerically at ``p``."""
    point = tuple(sorted(p.items()))
    rows = [_equation_rows(e, point) for e in equations]
    M, A_part, L_part = (np.array([r[k] for r in rows]) for k in range(3))
    # M xdot + A_part x + L_part xi = 0
    return -np.linalg.solve(M, A_part), -np.linalg.solve(M, L_part)


@functools.cache
def _equation_rows(equation, point):
    """One equation's coefficients of the rates, the states and the inputs at ``point``
    (once per equation: the erratum tests swap one of fourteen)."""
    p = dict(point)
    r = sp.expand((equation.lhs - equation.rhs).subs({s: p[s.name] for s in (equation.lhs - equation.rhs)
                                                      .free_symbols if s.name in p}))
    rest = r.subs({d: 0 for d in full_car.XDOT})
    return ([float(r.coeff(d)) for d in full_car.XDOT], [float(rest.coeff(s)) for s in full_car.STATES],
            [float(rest.coeff(s)) for s in full_car.INPUTS])


@pytest.mark.parametrize("item", ["A2.2", "A2.4", "A2.7", "A2.8", "A2.13", "A2.14"])
def test_each_appendix2_erratum_breaks_agreement_with_absolute_coordinates(item):
    """Put the printed equation in place of the derived one, keep the other 13 derived:
    the model no longer matches absolute coordinates, while the derived set does."""
    p = GENERIC
    derived = full_car.state_equations()
    A_ok, L_ok = numeric_matrices_from_equations(derived.values(), p)
    assert worst_response_error(A_ok, L_ok, p) < 1e-9
    swapped = {**derived, item: full_car.printed_appendix2()[item]}
    A_bad, L_bad = numeric_matrices_from_equations(swapped.values(), p)
    assert worst_response_error(A_bad, L_bad, p) > 1e-3


def test_appendix2_without_its_errata_is_the_derived_model():
    """The other eight printed equations, with the six errata replaced, reproduce the
    absolute model: nothing else in Appendix 2 is wrong."""
    p = GENERIC
    printed = full_car.printed_appendix2()
    derived = full_car.state_equations()
    mixed = {k: (derived[k] if k in ("A2.2", "A2.4", "A2.7", "A2.8", "A2.13", "A2.14")
                 else printed[k]) for k in printed}
    A, L = numeric_matrices_from_equations(mixed.values(), p)
    assert worst_response_error(A, L, p) < 1e-9
