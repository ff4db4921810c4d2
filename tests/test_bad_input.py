"""Bad input raises ValueError naming the parameter or condition (DESIGN.md)."""
import numpy as np
import pytest

from generated import quarter_car as qc

GOOD = dict(ms=240.0, mu=36.0, ks=16000.0, ku=160000.0, coff=196.0, con=2156.0, alpha=0.5)


def call(**changes):
    return qc.mean_square(**{**GOOD, **changes})


@pytest.mark.parametrize("name", ["ms", "mu", "ks", "ku"])
@pytest.mark.parametrize("value", [0.0, -1.0])
def test_non_positive_mass_or_stiffness_is_rejected(name, value):
    with pytest.raises(ValueError, match=f"^{name} must be positive"):
        call(**{name: value})


@pytest.mark.parametrize("name", ["coff", "con"])
def test_negative_damping_is_rejected(name):
    changes = {"coff": -1.0} if name == "coff" else {"coff": 0.0, "con": -1.0}
    with pytest.raises(ValueError, match=f"^{name} must not be negative"):
        call(**changes)


@pytest.mark.parametrize("value", [-0.01, 1.01])
def test_alpha_outside_unit_interval_is_rejected(value):
    with pytest.raises(ValueError, match="^alpha must lie in"):
        call(alpha=value)


def test_con_below_coff_is_rejected():
    with pytest.raises(ValueError, match="con < coff"):
        call(coff=500.0, con=400.0)


@pytest.mark.parametrize("name", sorted(GOOD))
def test_nan_is_rejected_with_the_parameter_named(name):
    with pytest.raises(ValueError, match=f"^{name} is NaN"):
        call(**{name: float("nan")})


def test_infinity_is_rejected():
    with pytest.raises(ValueError, match="^ku is infinite"):
        call(ku=np.inf)


def test_zero_damping_is_not_hurwitz():
    with pytest.raises(ValueError, match="Hurwitz.*diverges"):
        call(coff=0.0, con=0.0)


def test_only_one_bad_element_in_an_array_is_found_and_located():
    ms = np.full(30000, 240.0)
    ms[23456] = -5.0
    with pytest.raises(ValueError, match="ms must be positive; got -5.0 at flat index 23456"):
        call(ms=ms)


def test_one_undamped_car_in_an_array_is_located():
    coff = np.full(5, 196.0)
    con = np.full(5, 2156.0)
    coff[3] = con[3] = 0.0
    with pytest.raises(ValueError, match="Hurwitz.*at flat index 3"):
        call(coff=coff, con=con)


def test_one_car_with_con_below_coff_in_an_array_is_located():
    coff = np.full(20000, 196.0)
    coff[17000] = 3000.0
    with pytest.raises(ValueError, match=r"^con must not be below coff \(con < coff\); got 2156.0 at flat index 17000"):
        call(coff=coff)


def test_empty_arrays_give_empty_results():
    out = call(ms=np.empty(0))
    assert all(v.shape == (0,) for v in out.values())


def test_non_positive_spectral_density_is_rejected():
    with pytest.raises(ValueError, match="^S0 must be positive"):
        qc.mean_square(**GOOD, S0=0.0)


def test_shapes_that_do_not_broadcast_are_rejected():
    with pytest.raises(ValueError, match="do not broadcast"):
        call(ms=np.ones(3) * 240, mu=np.ones(4) * 36)


@pytest.mark.parametrize(
    "args, message",
    [
        ((0.0, 10, 0.05, 0.55, 0.5), "^rm must be positive"),
        ((0.15, -1, 0.05, 0.55, 0.5), "^rk must be positive"),
        ((0.15, 10, -0.05, 0.55, 0.5), "^zeta_off must not be negative"),
        ((0.15, 10, 0.05, 0.02, 0.5), "^zeta_on must not be below zeta_off"),
        ((0.15, 10, 0.05, 0.55, 2.0), "^alpha must lie in"),
        ((0.15, 10, 0.0, 0.0, 0.5), "Hurwitz"),
        ((0.15, float("nan"), 0.05, 0.55, 0.5), "^rk is NaN"),
    ],
)
def test_dimensionless_rms_rejects_bad_input(args, message):
    with pytest.raises(ValueError, match=message):
        qc.dimensionless_rms(*args)


def test_transfer_coefficients_reject_bad_input_but_need_no_damping():
    with pytest.raises(ValueError, match="^mu must be positive"):
        qc.transfer_coefficients(240.0, 0.0, 16000.0, 160000.0, 0.0, 0.0, 0.5)
    # an undamped car still has transfer functions
    c = qc.transfer_coefficients(240.0, 36.0, 16000.0, 160000.0, 0.0, 0.0, 0.5)
    assert float(c["denominator"][3]) == 0.0


def test_frequency_response_rejects_unknown_response():
    with pytest.raises(ValueError, match="unknown response"):
        qc.frequency_response("pitch", 1.0, *GOOD.values())


def test_mean_squares_are_never_negative_or_nan_for_valid_input():
    rng = np.random.default_rng(0)
    n = 5000
    ms = rng.uniform(50, 2000, n)
    ks = ms * rng.uniform(1, 30, n) ** 2
    coff = rng.uniform(0, 1, n) * 2 * np.sqrt(ks * ms) * 3
    out = qc.mean_square(ms, ms * rng.uniform(0.05, 0.5, n), ks, ks * rng.uniform(2, 40, n),
                         coff, coff * rng.uniform(1, 20, n) + 1.0, rng.uniform(0, 1, n))
    for value in out.values():
        assert np.all(np.isfinite(value)) and np.all(value > 0)
