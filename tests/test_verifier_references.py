"""The derive-time verifier's own references are right: the Wk-weighted mean square
from the cascade's modes assembled block by block equals the cascade decomposed whole
and a float quadrature of ``|H(jw) W(jw)|^2`` (SciPy); and a car mode that meets a
filter mode, where no modal formula holds, is solved as a linear Lyapunov system."""
import mpmath as mp
import numpy as np
import pytest
import scipy.integrate

from derive import verify
from derive.vocabulary import ISO_2631_WK

FILTER = verify._weighting_realisation(ISO_2631_WK)


def _car(seed: int, n: int = 4):
    """A stable random state space (distinct eigenvalues in the body and wheel bands)."""
    rng = np.random.default_rng(seed)
    poles = -rng.uniform(0.5, 80.0, n) + 0j
    V = rng.normal(size=(n, n))
    A = (V @ np.diag(poles.real) @ np.linalg.inv(V)).real
    B = rng.normal(size=(n, 1))
    C = rng.normal(size=(1, n))
    D = np.zeros((1, 1))
    return A, B, C, D


def _quadrature(A, B, C, D):
    """``integral |W(jw) (C (jwI - A)^-1 B + D)|^2 dw`` over the real line, in floats,
    with ``W`` from ISO 2631-1's exact coefficients (not the verifier's realisation)."""
    num = [float(c) for c in ISO_2631_WK.numerator][::-1]
    den = [float(c) for c in ISO_2631_WK.denominator][::-1]

    def f(w):
        s = 1j * w
        h = (C @ np.linalg.solve(s * np.eye(len(A)) - A, B)).item() + D.item()
        return abs(h * np.polyval(num, s) / np.polyval(den, s)) ** 2

    edges = np.geomspace(1e-3, 1e5, 33)
    total = scipy.integrate.quad(f, 0.0, edges[0], epsrel=1e-11)[0]
    total += sum(scipy.integrate.quad(f, a, b, epsrel=1e-11, limit=200)[0] for a, b in zip(edges, edges[1:]))
    total += scipy.integrate.quad(f, edges[-1], np.inf, epsrel=1e-11)[0]
    return 2 * total


def _cascade(A, B, C, D, filter_):
    """The car followed by the filter, as mpmath matrices (the verifier's layout)."""
    Aw, Bw, Cw, Dw = filter_
    n, m = len(A), Aw.rows
    Aa, Ba, Ca = mp.zeros(n + m, n + m), mp.zeros(n + m, 1), mp.zeros(1, n + m)
    for i in range(n):
        for j in range(n):
            Aa[i, j] = A[i][j]
        Ba[i, 0] = B[i][0]
        Ca[0, i] = Dw * C[0][i]
    for i in range(m):
        for j in range(n):
            Aa[n + i, j] = Bw[i] * C[0][j]
        for j in range(m):
            Aa[n + i, n + j] = Aw[i, j]
        Ba[n + i, 0] = Bw[i] * D[0][0]
        Ca[0, n + i] = Cw[0, i]
    return Aa, Ba, Ca


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_weighted_reference_equals_the_cascade_decomposed_whole_and_scipy(seed):
    A, B, C, D = _car(seed)
    with mp.workdps(50):
        args = [mp.matrix(x.tolist()) for x in (A, B, C, D)]
        blocks = verify.filtered_gramian_output(*args, FILTER, mp.eig(FILTER[0]))
        Aa, Ba, Ca = _cascade(A.tolist(), B.tolist(), C.tolist(), D.tolist(), FILTER)
        whole = verify.gramian_output(Aa, Ba, Ca)
        # the filter's coefficients carry 40 digits (and its realisation amplifies them)
        assert abs(blocks - whole) <= mp.mpf("1e-25") * abs(whole)
    assert float(blocks) == pytest.approx(_quadrature(A, B, C, D), rel=1e-8)


def test_a_car_mode_on_a_filter_mode_is_solved_as_a_linear_lyapunov_system():
    with mp.workdps(30):
        values, _ = mp.eig(FILTER[0])
        pole = complex(next(v for v in values if mp.im(v) > 0))  # a filter mode, put into the car
        A = np.array([[pole.real, pole.imag, 0.0], [-pole.imag, pole.real, 0.0], [0.0, 0.0, -40.0]])
        B, C, D = np.ones((3, 1)), np.ones((1, 3)), np.zeros((1, 1))
        args = [mp.matrix(x.tolist()) for x in (A, B, C, D)]
        got = verify.filtered_gramian_output(*args, FILTER, mp.eig(FILTER[0]))
        Aa, Ba, Ca = _cascade(A.tolist(), B.tolist(), C.tolist(), D.tolist(), FILTER)
    assert float(got) == pytest.approx(_quadrature(A, B, C, D), rel=1e-8)


def test_modes_of_a_car_behind_two_filters_in_turn_are_eigenpairs_of_the_whole_cascade():
    """The vehicle reference's ``_cascade_modes`` (a weighting, then a road's shaping
    filter, each driven by the row before it): every assembled pair satisfies
    ``A_cascade v = l v`` and the set is the whole cascade's spectrum."""
    from derive import numeric_mean_square as nms

    A, B, C, D = _car(3)
    with mp.workdps(40):
        shaping = nms._realise([mp.mpf(3)], [mp.mpf(3), mp.mpf("1.5")])
        Am = mp.matrix(A.tolist())
        Cm = mp.matrix(C.tolist())
        filters, rows = [FILTER, shaping], []
        As, Bs, Hs, cs = Am, mp.matrix(B.tolist()), mp.zeros(len(A), 1), Cm
        d, e = [mp.mpf(0)], [mp.mpf(0)]
        for f in filters:
            rows.append(cs)
            As, Bs, Hs, cs, d, e = nms._series(As, Bs, Hs, cs, d, e, f)
        values, V, W = nms._cascade_modes(Am, filters, rows, {"point": 1}, {})
        residual = mp.norm(As * V - V * mp.diag(values)) / (mp.norm(As) * mp.norm(V))
        assert residual < mp.mpf("1e-30")
        assert mp.norm(W * V - mp.eye(V.rows)) < mp.mpf("1e-30") * mp.norm(W) * mp.norm(V)  # the block inverse
        whole = sorted(mp.eig(As)[0], key=lambda z: (float(mp.re(z)), float(mp.im(z))))
        mine = sorted(values, key=lambda z: (float(mp.re(z)), float(mp.im(z))))
        assert max(abs(a - b) / abs(b) for a, b in zip(mine, whole)) < mp.mpf("1e-22")


@pytest.mark.parametrize("damping", ["1e-3", "0.3", "30"])
def test_the_one_pass_quadrature_equals_the_residue_sum(damping):
    """The quadrature reference in one pass (25 digits plus those its lightly damped or
    far-apart modes cost), accepted on mpmath's error estimate, against
    the residue formula of the same rational spectrum (light to heavy damping)."""
    with mp.workdps(40):
        c = mp.mpf(damping)
        num, den = [mp.mpf(0), mp.mpf(2), c], [mp.mpf(400), 40 * c, mp.mpf(41) + c * c, 2 * c, mp.mpf(1)]
        got = verify.quadrature(num, den)
        exact = verify.residue_sum(num, den)
    assert abs(got - exact) <= mp.mpf("1e-20") * abs(exact)
