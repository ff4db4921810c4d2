"""The numeric evaluator's modal guard as calibrated at derive time
(``derive/modal_calibration.py``) and its cheaper state-space fallback (a real
Kronecker solve per car), against SciPy's Lyapunov, Sylvester and ``expm`` solvers
(``benchmarks.full_car.scipy_per_car``, the exact state-space form written
independently)."""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

from benchmarks.full_car import random_cars, scipy_per_car
from derive import codegen
from generated import full_car as fc

#: The limit before calibration (derive.state_space_artifacts.GUARD).
UNCALIBRATED = 2.0 ** -36


@pytest.fixture(scope="module")
def helpers():
    text = codegen.environment().get_template("_delayed_mean_square.py.j2").render()
    namespace = {"np": np}
    exec(compile(text, "<_delayed_mean_square>", "exec"), namespace)  # noqa: S102 - our own template
    return namespace


def test_the_calibrated_limits_are_recorded_per_filter_and_in_range():
    assert set(fc._GUARD) == {None} | set(fc._FILTERS)
    for limit in fc._GUARD.values():
        assert UNCALIBRATED <= limit <= 2.0 ** -20
        assert math.log2(limit) == int(math.log2(limit))


def test_cars_beyond_the_uncalibrated_limit_agree_with_scipy_in_modal_form():
    """The cars the calibration lets through (estimate above 2^-36, below the
    calibrated limit) are evaluated in modal form and still agree with SciPy."""
    cols, speeds = random_cars(fc, 256, seed=11)
    part = dict(zip(fc.PARAMETERS, cols))
    estimates = {}
    with np.errstate(all="ignore"):
        modal = fc._mean_square_block(part, fc.RESPONSES, 0, speeds, "identical", guard=math.inf,
                                      estimates=estimates)
    beyond = [(estimates[name][k], name, k) for name in fc.RESPONSES for k in range(256)
              if UNCALIBRATED < estimates[name][k] <= fc._GUARD[fc._RESPONSE_FILTER.get(name)]]
    assert len(beyond) >= 3
    default = fc.mean_square(*cols, speeds)
    for _, name, k in sorted(beyond)[-4:]:
        ref = scipy_per_car(fc, [c[k] for c in cols], speeds[k])[name]
        assert default[name][k] == modal[name][k]
        assert modal[name][k] == pytest.approx(ref, rel=1e-10), name


def test_the_fallback_everywhere_agrees_with_the_modal_form_and_scipy():
    """guard 0: every car's every response from the state space (one Kronecker solve
    per car for the unweighted responses, one per weighted response)."""
    cols, speeds = random_cars(fc, 3, seed=5)
    part = dict(zip(fc.PARAMETERS, cols))
    with np.errstate(all="ignore"):
        fallback = fc._mean_square_block(part, fc.RESPONSES, 0, speeds, "identical", guard=0.0)
    modal = fc.mean_square(*cols, speeds)
    for k in range(3):
        ref = scipy_per_car(fc, [c[k] for c in cols], speeds[k])
        for name, value in ref.items():
            if np.isinf(value):
                assert np.isinf(fallback[name][k])
                continue
            assert fallback[name][k] == pytest.approx(value, rel=1e-9), name
            assert fallback[name][k] == pytest.approx(modal[name][k], rel=1e-9), name


def test_several_outputs_share_one_kronecker_solve(helpers):
    rng = np.random.default_rng(4)
    n, m = 7, 2
    A = rng.normal(size=(n, n)) - 4.0 * np.eye(n)
    assert np.max(np.linalg.eigvals(A).real) < 0
    Bv, C = rng.normal(size=(n, m)), rng.normal(size=(3, n))
    tau = np.array([0.0, 0.3])
    got = helpers["_state_space_integrals"](A, C, np.zeros((3, m)), np.zeros((3, m)), Bv, np.zeros_like(Bv), tau)
    X = scipy.linalg.solve_sylvester(A, A.T, -np.outer(Bv[:, 0], Bv[:, 1]))
    P = sum(scipy.linalg.solve_continuous_lyapunov(A, -np.outer(Bv[:, j], Bv[:, j])) for j in range(m))
    cross = scipy.linalg.expm(A * tau[1]) @ X
    P = P + cross + cross.T
    assert got == pytest.approx(np.einsum("ri,ij,rj->r", C, P, C), rel=1e-11)


def test_a_filter_with_conjugate_poles_is_realised_in_real_arithmetic(helpers):
    poles, residues, direct = np.asarray(fc._FILTERS["ISO_2631_WK"][0]), np.asarray(fc._FILTERS["ISO_2631_WK"][1]), 0.0
    Aw, bw, cw, dw = helpers["_realisation"](poles, residues, direct)
    assert Aw.dtype == float and bw.dtype == float and cw.dtype == float
    for s in (0.3j, 5.0j, 2.0 + 40.0j):
        modal = direct + np.sum(residues / (s - poles))
        real = dw + cw @ np.linalg.solve(s * np.eye(Aw.shape[0]) - Aw, bw)
        assert real == pytest.approx(modal, rel=1e-12)
