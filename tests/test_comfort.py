"""ISO 2631-1 Wk weighting (studies/comfort.py) against the standard's numbers, its formulas
written out again here, and quadrature of the weighted spectrum of the closed-form car."""
import doctest
import math

import numpy as np
import pytest
import scipy.integrate

import studies.comfort as comfort
from generated.quarter_car import transfer_coefficients

CAR = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}


def iso_wk(f):
    """ISO 2631-1:1997 Annex A, Wk with band limiting, from the DESIGN.md parameters."""
    s = 2j * np.pi * np.asarray(f, dtype=float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * x for x in (0.4, 100.0, 12.5, 12.5, 2.37, 3.35))
    q4, q5, q6 = 0.63, 0.91, 0.91
    hh = 1.0 / (1 + math.sqrt(2) * w1 / s + (w1 / s) ** 2)
    hl = 1.0 / (1 + math.sqrt(2) * s / w2 + (s / w2) ** 2)
    ht = (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2)
    hs = (1 + s / (q5 * w5) + (s / w5) ** 2) / (1 + s / (q6 * w6) + (s / w6) ** 2) * (2.37 / 3.35) ** 2
    return hh * hl * ht * hs


@pytest.mark.parametrize("f, printed", [(0.5, 0.418), (1.0, 0.482), (6.3, 1.054)])
def test_wk_factor_is_the_iso_2631_value(f, printed):
    assert abs(abs(comfort.wk_response(f)) - printed) < 5e-4
    assert abs(abs(iso_wk(f)) - printed) < 5e-4


def test_state_space_cascade_has_the_iso_frequency_response():
    aw, bw, cw, dw = comfort.wk_state_space()
    f = np.geomspace(0.02, 1000.0, 300)
    cascade = np.array([cw @ np.linalg.solve(2j * np.pi * x * np.eye(8) - aw, bw) + dw for x in f])
    assert np.max(np.abs(cascade / iso_wk(f) - 1)) < 1e-11


def test_cascade_is_strictly_proper_stable_and_of_order_eight():
    aw, bw, cw, dw = comfort.wk_state_space()
    assert aw.shape == (8, 8) and dw == 0.0
    assert np.max(np.linalg.eigvals(aw).real) < -1.0  # the slowest pole: the 0.4 Hz high-pass, 1.78 1/s


@pytest.mark.parametrize("coff, con, alpha", [(196.0, 2156.0, 0.5), (39.2, 431.2, 1.0), (980.0, 980.0, 0.5),
                                              (784.0, 8624.0, 0.0)])
def test_weighted_mean_square_of_the_linear_model_equals_quadrature_of_its_weighted_spectrum(coff, con, alpha):
    """E[a_w^2] = S0 * integral |Wk(jw)|^2 |H_a(jw)|^2 dw, with H_a the generated closed-form transfer function."""
    s0 = 1.7
    c = transfer_coefficients(**CAR, coff=coff, con=con, alpha=alpha)
    numerator = np.array(c["acceleration"], dtype=float)[::-1]
    denominator = np.array(c["denominator"], dtype=float)[::-1]

    def integrand(w):
        h = np.polyval(numerator, 1j * w) / np.polyval(denominator, 1j * w)
        return float(abs(h) ** 2 * abs(iso_wk(w / (2 * np.pi))) ** 2)

    edges = np.concatenate([[0.0], np.geomspace(0.5, 5000.0, 40)])
    total = sum(scipy.integrate.quad(integrand, a, b, limit=200, epsrel=1e-12)[0] for a, b in zip(edges, edges[1:]))
    total += scipy.integrate.quad(integrand, edges[-1], np.inf, limit=200)[0]
    quadrature = 2.0 * s0 * total
    lyapunov = comfort.cascade_weighted_acceleration(**CAR, coff=coff, con=con, alpha=alpha, S0=s0)
    closed_form = comfort.linear_weighted_acceleration(**CAR, coff=coff, con=con, alpha=alpha, S0=s0)
    assert lyapunov == pytest.approx(quadrature, rel=1e-7)
    # the generated closed form (Routh recursion of the emitted coefficients) and the
    # study's own cascade of Wk sections solved by Lyapunov: two derivations
    assert closed_form == pytest.approx(lyapunov, rel=1e-10)


def test_linear_weighted_acceleration_broadcasts_like_mean_square():
    cs = np.array([500.0, 1000.0, 2000.0])
    values = comfort.linear_weighted_acceleration(**CAR, coff=cs, con=cs, alpha=0.5)
    assert values.shape == (3,)
    for c, v in zip(cs, values):
        assert v == comfort.linear_weighted_acceleration(**CAR, coff=c, con=c, alpha=0.5)


@pytest.mark.parametrize("kwargs, name", [({"ms": -1.0}, "ms"), ({"alpha": 1.5}, "alpha"), ({"con": 100.0}, "con"),
                                          ({"coff": 0.0, "con": 0.0}, "Hurwitz")])
def test_bad_input_is_refused_by_name(kwargs, name):
    args = {**CAR, "coff": 196.0, "con": 2156.0, "alpha": 0.5, **kwargs}
    with pytest.raises(ValueError, match=name):
        comfort.linear_weighted_acceleration(**args)


def test_weighted_mean_square_refuses_an_unstable_car():
    a = np.array([[0.0, 1.0], [-1.0, 0.0]])  # undamped
    with pytest.raises(ValueError, match="Hurwitz"):
        comfort.weighted_mean_square(a, [0.0, 1.0], [1.0, 0.0])


def test_docstring_examples_hold():
    result = doctest.testmod(comfort)
    assert result.attempted >= 5 and result.failed == 0
