"""generated.full_car: the emitted evaluator reproduces the derived model, with the
DESIGN.md defaults and clear errors."""
import numpy as np
import pytest

import sympy as sp

from generated import full_car as fc
from models.printed import full_car


@pytest.mark.parametrize("config", ["passive", "skyhook", "groundhook", "hybrid"])
def test_state_matrices_equal_the_derivation_lambdified(config):
    A, L = fc.state_matrices(config)
    values = fc.parameters(config)
    symbols = [p.symbol for p in full_car.MODEL.parameters]
    A_ref, L_ref = (np.array(m, dtype=float) for m in sp.lambdify(symbols, full_car.state_matrices(), "numpy")(
        *[values[s.name] for s in symbols]))
    np.testing.assert_allclose(A, A_ref, rtol=1e-13, atol=1e-12)
    np.testing.assert_allclose(L, L_ref, rtol=1e-13, atol=1e-12)


def test_defaults_are_table_4_1_with_the_0_2_and_2_2_rule():
    p = fc.parameters("hybrid")
    assert (p["cs1"], p["cs2"], p["cs3"], p["cs4"]) == (1290.0, 1620.0, 1620.0, 1290.0)
    assert p["coff1"] == pytest.approx(0.2 * 1290) and p["con2"] == pytest.approx(2.2 * 1620)
    assert p["alpha"] == 0.5 and fc.parameters("skyhook")["alpha"] == 1.0
    passive = fc.parameters("passive")
    assert passive["coff3"] == passive["con3"] == 1620.0


def test_alpha_override_replaces_the_configuration_alpha():
    A_override, _ = fc.state_matrices("skyhook", alpha=0.0)
    A_ground, _ = fc.state_matrices("groundhook")
    np.testing.assert_array_equal(A_override, A_ground)


def test_passive_matrices_do_not_depend_on_alpha():
    A0, L0 = fc.state_matrices("passive", alpha=0.0)
    A1, L1 = fc.state_matrices("passive", alpha=1.0)
    np.testing.assert_array_equal(A0, A1)
    np.testing.assert_array_equal(L0, L1)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(config="sport"), "unknown configuration"),
        (dict(mass=1.0), "unknown parameter"),
        (dict(ms=-1.0), "ms must be positive"),
        (dict(kf=-5.0), "kf must not be negative"),
        (dict(alpha=1.5), "alpha must lie in"),
        (dict(coff1=3000.0), "con1 must not be below coff1"),
        (dict(Ixx=float("nan")), "Ixx must be finite"),
        (dict(config="passive", coff1=100.0), "passive configuration sets"),
        (dict(config="hybrid", cs1=5000.0), "used by another configuration"),
    ],
)
def test_bad_parameters_are_rejected(kwargs, message):
    with pytest.raises(ValueError, match=message):
        fc.state_matrices(**kwargs)


def test_output_rows_reconstruct_the_tire_deflection_of_the_eliminated_state():
    """x'15 is not a state: its output row comes from (4.1), which carries the road
    warp through the displacement inputs."""
    outputs = fc.output_matrices()
    assert set(fc.OUTPUTS) == set(outputs)
    C, D = outputs["front_right_tire"]
    assert D.shape == (8,) and C.shape == (14,)
    # a pure road twist (corners 1 and 3 up, 2 and 4 down) cannot be followed by a
    # rigid body: it shows up in the reconstructed front-right tire deflection
    twist = np.array([1.0, -1.0, 1.0, -1.0, 0, 0, 0, 0])
    assert float(D @ twist) != 0.0


def test_seat_acceleration_rows_combine_heave_pitch_and_roll():
    p = fc.parameters()
    out = fc.output_matrices()
    C_h, D_h = out["heave_acceleration"]
    C_p, D_p = out["pitch_acceleration"]
    C_r, D_r = out["roll_acceleration"]
    C_s, D_s = out["passenger_seat_acceleration"]
    # a point x forward, y right of the c.g. moves up by z - x theta + y phi
    np.testing.assert_allclose(C_s, C_h - p["xd"] * C_p - p["yd"] * C_r, rtol=1e-14)
    np.testing.assert_allclose(D_s, D_h - p["xd"] * D_p - p["yd"] * D_r, rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("value", ["240", None, [240.0, 250.0], 240 + 5j])
def test_a_parameter_that_is_not_a_real_number_is_refused_by_name(value):
    with pytest.raises(TypeError, match="ms must be a real number"):
        fc.state_matrices(ms=value)
