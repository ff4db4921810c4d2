"""Numeric cross-check of every emitted formula before it is written.

The rendered module text is executed (NumPy only) and its float results are compared
with references that do not use the closed forms or the emitted evaluation schemes:

* ``lyapunov``: ``2 pi S0 C P C^T`` from the model's derived state space, with ``P``
  the controllability Gramian ``A P + P A^T + B B^T = 0`` solved in mpmath (weighted
  responses: through the eigendecomposition of the state space of the model in
  series with a realisation of the weighting filter); ``inf`` where ``D != 0``; at
  the precision the point needs (30 digits, 50, then 40 more at a time until two
  solves agree to 1e-20: :func:`converged`);
* ``quadrature``: ``mpmath.quad`` of ``|H(jw)|^2`` over the real line, ``H`` the
  derived transfer function's exact coefficients at the point, split at the modal
  frequencies, around each lightly damped mode within a few of its half-widths and
  once a decade between modes far apart, at the precision it needs;
* ``frequency``: the emitted transfer coefficients against ``C (jwI - A)^-1 B + D``;
* ``coefficients``: the emitted state-space entries against the derived ones;
* ``stationarity``: an emitted optimum is stationary and minimal for the Lyapunov
  index (or, at a domain end, the index rises inward);
* for :mod:`generated.h2`: quadrature and the numeric residue sum over the roots.

Everything here is deterministic (pure mpmath references, IEEE-exact NumPy
elementwise arithmetic, a seeded pure-Python generator), so the errors recorded in
``generated/manifest.json`` are byte-for-byte reproducible.
"""
from __future__ import annotations

import random
import types

import mpmath as mp
import numpy as np
import sympy as sp

from . import optimize
from . import vocabulary as V
from .indices import Derivation
from .transfer import numerator_label

#: A formula fails verification above these relative errors.
TOLERANCE = {
    "lyapunov": 1e-11,
    "quadrature": 1e-11,
    "frequency": 1e-11,
    "residues": 1e-11,
    "coefficients": 1e-13,
    "stationarity": 1e-6,
    # joint optima (derive/verify_joint.py): Hessian not positive definite (0 or 1),
    # the minimum above an independent scipy multistart's
    "hessian": 0.0,
    "multistart": 1e-9,
    "infinite": 0.0,
    # the same responses through a kernel alone and through the fused kernel
    "kernels": 1e-12,
    # verify_peaks: peak gain against a dense sweep, its frequency, and the mixed
    # optimum on the constraint boundary
    "sweep": 1e-12,
    "omega": 1e-8,
    "boundary": 1e-12,
}

#: Weighted responses integrate over the model's and the filter's poles at once; the
#: Routh recursion of degree 12-14 loses a few more digits.
WEIGHTED_TOLERANCE = 1e-10

#: Weighted responses are checked at the first this many verification points (the
#: nominal point, the model's named points first, then random ones).
WEIGHTED_POINTS = 5


def load(text: str, name: str) -> types.ModuleType:
    """Execute rendered module text in a fresh module."""
    module = types.ModuleType(name)
    exec(compile(text, f"<generated {name}>", "exec"), module.__dict__)  # noqa: S102 - our own output
    return module


def _rel(a, b) -> float:
    a, b = mp.mpf(a), mp.mpf(b)
    return float(abs(a - b) / abs(b)) if b != 0 else float(abs(a))


def _record(errors: dict, name: str, check: str, err: float) -> None:
    errors.setdefault(name, {}).setdefault(check, 0.0)
    errors[name][check] = max(errors[name][check], err)


def limits(name: str, checks: dict, tolerances: dict | None = None) -> dict:
    """The tolerance each of formula ``name``'s checks passed (the manifest's
    ``relative_error_below``): machine-independent, unlike the measured errors, which
    move by an ulp or two with the CPU's vector maths and go to the derive report."""
    return {check: (tolerances or {}).get((name, check), TOLERANCE[check]) for check in sorted(checks)}


def measured(checks: dict) -> dict:
    """Measured relative errors of one formula, two significant figures (the report)."""
    return {check: float(f"{err:.2g}") for check, err in sorted(checks.items())}


def failures(errors: dict, tolerances: dict | None = None) -> list[str]:
    """Human-readable list of checks above their tolerance (:data:`TOLERANCE`, or a
    per-formula override in ``tolerances``)."""
    bad = []
    for name, checks in sorted(errors.items()):
        for check, err in sorted(checks.items()):
            limit = (tolerances or {}).get((name, check), TOLERANCE[check])
            if not err <= limit:
                bad.append(f"{name}: {check} relative error {err:.3g} > {limit:g}")
    return bad


# --- verification points -----------------------------------------------------------

def _sample(p: V.Parameter, rng: random.Random) -> float:
    if p.domain == "unit":
        return rng.uniform(p.low, p.high)
    if p.domain == "real":
        return rng.uniform(p.low, p.high)
    low = p.low if p.low > 0 else p.high * 1e-3
    return float(np.exp(rng.uniform(np.log(low), np.log(p.high))))


def random_points(model: V.Model, count: int, seed: int = 20261214) -> list[tuple[str, dict]]:
    """Points drawn from the model's realistic ranges (log-uniform for positive
    quantities), each semiactive pair ordered ``con >= coff``."""
    rng = random.Random(seed)
    pairs = [(str(sp.sympify(e.con)), str(sp.sympify(e.coff))) for e in model.elements if isinstance(e, V.Semiactive)]
    out = []
    for i in range(count):
        point = {p.name: _sample(p, rng) for p in model.parameters}
        for on, off in pairs:
            low, high = sorted((point[on], point[off]))
            point[off], point[on] = low, high
        out.append((f"random-{i}", point))
    return out


def verification_points(model: V.Model, count: int = 8) -> list[tuple[str, dict]]:
    """The model's named points (missing parameters at their nominal values), the
    nominal point and ``count`` random points."""
    nominal = {p.name: p.nominal for p in model.parameters}
    named = [(label, {**nominal, **values}) for label, values in model.points.items()]
    return [("nominal", nominal)] + named + random_points(model, count)


def columns(model: V.Model, points) -> list[np.ndarray]:
    return [np.array([values[p.name] for _, values in points], dtype=float) for p in model.parameters]


# --- references --------------------------------------------------------------------

def _weighting_realisation(w: V.Weighting):
    """Controllable canonical form of ``W(s) = N(s)/D(s)`` (monic ``D``)."""
    den = [sp.N(c, 40) for c in w.denominator]
    num = [sp.N(c, 40) for c in w.numerator]
    lead = den[-1]
    den = [c / lead for c in den]
    num = [c / lead for c in num] + [0] * (len(den) - 1 - len(num))
    m = len(den) - 1
    direct = num[m] if len(num) > m else 0
    num = [num[k] - direct * den[k] for k in range(m)]
    A = mp.zeros(m, m)
    for i in range(m - 1):
        A[i, i + 1] = 1
    for j in range(m):
        A[m - 1, j] = -mp.mpf(str(den[j]))
    B = mp.zeros(m, 1)
    B[m - 1] = 1
    C = mp.matrix([[mp.mpf(str(c)) for c in num]])
    return A, B, C, mp.mpf(str(direct))


class Reference:
    """mpmath evaluations of a model's derived state space and transfer functions."""

    def __init__(self, der: Derivation):
        self.der = der
        model, ss = der.model, der.state_space
        self.symbols = [p.symbol for p in model.parameters]
        self._A = sp.lambdify(self.symbols, ss.A, "mpmath")
        self._B = sp.lambdify(self.symbols, ss.B, "mpmath")
        self._C = {k: sp.lambdify(self.symbols, ss.C[k], "mpmath") for k in model.responses}
        self._D = {k: sp.lambdify(self.symbols, ss.D[k], "mpmath") for k in model.responses}
        self._weights = {name: _weighting_realisation(w) for name, w in der.weighted.items()}
        self._cache: dict = {}
        tf = der.transfer
        if tf is not None:
            self._numerators = {key: sp.lambdify(self.symbols, list(c), "mpmath") for key, c in tf.numerators.items()}
            self._denominator = sp.lambdify(self.symbols, list(tf.denominator), "mpmath")

    def transfer(self, name: str, road: str, values: dict, dps: int = 40) -> tuple[list, list]:
        """The derived transfer function's exact coefficients at a point (mpmath,
        ascending): the quadrature integrates these, not the module's rounded floats
        (at an ill-conditioned point their rounding alone moves the integral)."""
        with mp.workdps(dps):
            p = self._point(values)
            return [mp.mpf(c) for c in self._numerators[name, road](*p)], [mp.mpf(c) for c in self._denominator(*p)]

    def _point(self, values: dict):
        return [mp.mpf(values[str(s)]) for s in self.symbols]

    def matrices(self, values: dict, dps: int = 30):
        with mp.workdps(dps):
            p = self._point(values)
            return mp.matrix(self._A(*p)), mp.matrix(self._B(*p))

    def output(self, name: str, values: dict, dps: int = 30):
        with mp.workdps(dps):
            p = self._point(values)
            return mp.matrix(self._C[name](*p)), mp.matrix(self._D[name](*p))

    def mean_square(self, name: str, values: dict, S0: float = 1.0) -> mp.mpf:
        """``2 pi S0 sum_roads C P C^T`` (``inf`` where a road feeds through), at the
        precision the point needs: solved at 30 and at 50 digits, and again with 40
        more digits each time until two solves agree to :data:`REFERENCE_AGREEMENT`
        (an ill-conditioned point, e.g. masses twelve decades apart, needs more)."""
        key = (name, tuple(sorted(values.items())))
        if key not in self._cache:
            self._cache[key] = converged(lambda dps: self._mean_square(name, values, dps))
        return self._cache[key] * S0

    def _mean_square(self, name: str, values: dict, dps: int = 30) -> mp.mpf:
        with mp.workdps(dps):
            A, B = self.matrices(values, dps)
            C, D = self.output(name, values, dps)
            if name not in self._weights:
                if any(D[0, j] != 0 for j in range(D.cols)):
                    return mp.inf
                pkey = ("gramian", dps, tuple(sorted(values.items())))
                if pkey not in self._cache:
                    self._cache[pkey] = lyapunov(A, B)
                P = self._cache[pkey]
                return 2 * mp.pi * sum(C[0, i] * P[i, j] * C[0, j] for i in range(A.rows) for j in range(A.rows))
            filter_ = self._weights[name]
            if any(filter_[3] * D[0, j] != 0 for j in range(B.cols)):
                return mp.inf
            mkey = ("filter modes", name, dps)
            if mkey not in self._cache:
                self._cache[mkey] = mp.eig(filter_[0])
            return filtered_gramian_output(A, B, C, D, filter_, self._cache[mkey])

    def frequency(self, name: str, values: dict, w, road: int = 0) -> mp.mpc:
        """``C (jwI - A)^-1 B + D`` from the velocity of road number ``road`` (unweighted
        responses)."""
        with mp.workdps(30):
            A, B = self.matrices(values)
            C, D = self.output(name, values)
            s = mp.mpc(0, w)
            x = mp.lu_solve(s * mp.eye(A.rows) - A, B[:, road])
            return sum(C[0, i] * x[i] for i in range(A.rows)) + D[0, road]


#: Two reference solves at different precisions agree to this relative difference
#: before the reference is used (far below every :data:`TOLERANCE`).
REFERENCE_AGREEMENT = mp.mpf("1e-20")


def converged(solve, start: int = 30, step: int = 40, limit: int = 400) -> mp.mpf:
    """``solve(dps)`` at rising precision until two results agree to
    :data:`REFERENCE_AGREEMENT` (``inf`` is a result too)."""
    previous = solve(start)
    dps = start + 20
    while True:
        value = solve(dps)
        if value == previous or (mp.isfinite(value) and mp.isfinite(previous)
                                 and abs(value - previous) <= REFERENCE_AGREEMENT * abs(value)):
            return value
        if dps >= limit:
            raise ArithmeticError(f"the reference does not settle by {limit} digits: {previous} vs {value}")
        previous, dps = value, dps + step


def lyapunov(A: mp.matrix, B: mp.matrix) -> mp.matrix:
    """``P`` with ``A P + P A^T + B B^T = 0``, as a linear system in the ``n(n+1)/2``
    entries of the symmetric ``P`` (mpmath, working precision of the caller)."""
    n = A.rows
    index = {}
    for i in range(n):
        for j in range(i, n):
            index[i, j] = len(index)
    K = mp.zeros(len(index), len(index))
    rhs = mp.zeros(len(index), 1)
    for (i, j), row in index.items():
        rhs[row] = -sum(B[i, c] * B[j, c] for c in range(B.cols))
        for k in range(n):
            K[row, index[min(k, j), max(k, j)]] += A[i, k]
            K[row, index[min(i, k), max(i, k)]] += A[j, k]
    vec = mp.lu_solve(K, rhs)
    P = mp.zeros(n, n)
    for (i, j), row in index.items():
        P[i, j] = P[j, i] = vec[row]
    return P


def gramian_output(A: mp.matrix, B: mp.matrix, C: mp.matrix) -> mp.mpf:
    """``2 pi C P C^T`` with ``A P + P A^T + B B^T = 0``, through ``A = V L V^-1``:
    ``P = V X V^H`` with ``X_ij = -b_i conj(b_j) / (l_i + conj(l_j))``, ``b = V^-1 B``
    (each input column summed)."""
    with mp.workdps(mp.mp.dps):
        E, V = mp.eig(A)
        return _modal_output(E, V, B, C)


def _modal_output(E: list, V: mp.matrix, B: mp.matrix, C: mp.matrix) -> mp.mpf:
    """:func:`gramian_output` from the eigenvalues ``E`` and eigenvectors ``V`` of ``A``."""
    Vi = mp.inverse(V)
    n = V.rows
    total = mp.mpf(0)
    cv = [sum(C[0, k] * V[k, i] for k in range(n)) for i in range(n)]
    for col in range(B.cols):
        b = [sum(Vi[i, k] * B[k, col] for k in range(n)) for i in range(n)]
        for i in range(n):
            for j in range(n):
                total += cv[i] * (-b[i] * mp.conj(b[j]) / (E[i] + mp.conj(E[j]))) * mp.conj(cv[j])
    return 2 * mp.pi * mp.re(total)


def filtered_gramian_output(A: mp.matrix, B: mp.matrix, C: mp.matrix, D: mp.matrix, filter_: tuple,
                            filter_modes: tuple) -> mp.mpf:
    """:func:`gramian_output` of a response ``y = C x + D u`` passed through a filter
    ``(Aw, Bw, Cw, Dw)``: the cascade ``[[A, 0], [Bw C, Aw]]``, input ``[B; Bw D]``,
    output ``[Dw C, Cw]``, whose eigenvectors come from the two blocks': ``[v; (l I -
    Aw)^-1 Bw C v]`` for each mode ``(l, v)`` of ``A`` and ``[0; u]`` for each mode of the
    filter (``filter_modes = mp.eig(Aw)``, the same at every point). Where a mode of the
    car meets one of the filter (the cascade is then nearly defective and no modal
    formula holds) the Lyapunov equation is solved as a linear system instead."""
    Aw, Bw, Cw, Dw = filter_
    n, m = A.rows, Aw.rows
    Aa, Ba, Ca = mp.zeros(n + m, n + m), mp.zeros(n + m, B.cols), mp.zeros(1, n + m)
    for i in range(n):
        for j in range(n):
            Aa[i, j] = A[i, j]
        for j in range(B.cols):
            Ba[i, j] = B[i, j]
        Ca[0, i] = Dw * C[0, i]
    for i in range(m):
        for j in range(n):
            Aa[n + i, j] = Bw[i] * C[0, j]
        for j in range(m):
            Aa[n + i, n + j] = Aw[i, j]
        for j in range(B.cols):
            Ba[n + i, j] = Bw[i] * D[0, j]
        Ca[0, n + i] = Cw[0, i]
    modes = cascade_modes(mp.eig(A), C, filter_, filter_modes)
    if modes is None:
        P = lyapunov(Aa, Ba)
        return 2 * mp.pi * sum(Ca[0, i] * P[i, j] * Ca[0, j] for i in range(n + m) for j in range(n + m))
    values, V = modes
    return _modal_output(values, V, Ba, Ca)


def cascade_modes(car_modes: tuple, C: mp.matrix, filter_: tuple, filter_modes: tuple) -> tuple | None:
    """The modes ``(values, vectors)`` of the cascade ``[[A, 0], [Bw C, Aw]]`` of a
    system (``car_modes = mp.eig(A)``) whose output row ``C`` drives a filter ``(Aw, Bw,
    Cw, Dw)`` (``filter_modes = mp.eig(Aw)``): ``[v; (l I - Aw)^-1 Bw C v]`` for each
    mode ``(l, v)`` of ``A``, then ``[0; u]`` for each mode of the filter.  ``None``
    where a mode of the system meets one of the filter (the cascade is then nearly
    defective and no modal formula holds)."""
    Aw, Bw = filter_[0], filter_[1]
    car_values, car_vectors = car_modes
    filter_values, filter_vectors = filter_modes
    n, m = car_vectors.rows, Aw.rows
    scale = max(abs(x) for x in list(car_values) + list(filter_values))
    if any(abs(a - b) <= mp.mpf(10) ** (-mp.mp.dps // 2) * scale for a in car_values for b in filter_values):
        return None
    V = mp.zeros(n + m, n + m)
    # (l I - Aw)^-1 Bw = U diag(1 / (l - mu)) U^-1 Bw in the filter's modes (U, mu):
    # one solve per filter instead of one per mode of the system
    inward = mp.lu_solve(filter_vectors, Bw)
    for k, lam in enumerate(car_values):
        drive = sum(C[0, i] * car_vectors[i, k] for i in range(n))
        scaled = [inward[r] * drive / (lam - filter_values[r]) for r in range(m)]
        for i in range(n):
            V[i, k] = car_vectors[i, k]
        for i in range(m):
            V[n + i, k] = mp.fsum(filter_vectors[i, r] * scaled[r] for r in range(m))
    for k in range(m):
        for i in range(m):
            V[n + i, n + k] = filter_vectors[i, k]
    return list(car_values) + list(filter_values), V


def _even_poly(coeffs: list) -> list:
    """Coefficients in x = w^2 of |sum c_k (jw)^k|^2, ascending."""
    re = [c * (-1) ** (k // 2) if k % 2 == 0 else 0 for k, c in enumerate(coeffs)]
    im = [c * (-1) ** (k // 2) if k % 2 == 1 else 0 for k, c in enumerate(coeffs)]
    out = [mp.mpf(0)] * len(coeffs)
    for i in range(len(coeffs)):
        for j in range(len(coeffs)):
            if (i + j) % 2 == 0 and (i + j) // 2 < len(out):
                out[(i + j) // 2] += re[i] * re[j] + im[i] * im[j]
    return out


def quadrature(num: list, den: list) -> mp.mpf:
    """``integral |N(jw)/D(jw)|^2 dw`` by mpmath.quad at the precision it needs
    (:func:`converged`), split at the modal frequencies and, around a lightly damped
    mode ``-sigma +- j omega``, at ``omega +- sigma k`` for k = 1, 4, 16, 64 (its
    peak is ``2 sigma`` wide).  One pass is enough, at 25 digits plus those the
    integrand's evaluation can lose (:func:`_digits_lost`), where mpmath's own error
    estimate (the last two levels of every interval's tanh-sinh rule) is below
    :data:`REFERENCE_AGREEMENT` of the result; otherwise the precision rises until two
    passes agree."""
    value, error = _quadrature(num, den, 25 + _digits_lost(den), estimate=True)
    if mp.isfinite(value) and value != 0 and error <= REFERENCE_AGREEMENT * abs(value):
        return value
    return converged(lambda dps: _quadrature(num, den, dps), start=25, step=25, limit=150)


def _digits_lost(den: list) -> int:
    """Digits the integrand's evaluation can lose to rounding: ``|D(jw)|^2`` near a
    lightly damped mode is ``(sigma / |r|)^2`` of its terms, and modes decades apart
    add their spread."""
    with mp.workdps(20):
        roots = mp.polyroots([mp.mpf(c) for c in den][::-1], maxsteps=200, extraprec=60)
        sizes = [abs(r) for r in roots if r != 0]
        if not sizes:
            return 0
        peak = max(abs(r) / max(abs(mp.re(r)), mp.mpf(10) ** -300) for r in roots if r != 0)
        spread = max(sizes) / min(sizes)
        return int(mp.ceil(2 * mp.log10(peak) + mp.log10(spread))) + 5


def _quadrature(num: list, den: list, dps: int, estimate: bool = False):
    with mp.workdps(dps):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]
        p, q = _even_poly(num), _even_poly(den)
        roots = mp.polyroots(den[::-1], maxsteps=400, extraprec=2 * dps + 60)
        points = {mp.mpf(0)}
        for r in roots:
            omega, sigma, size = abs(mp.im(r)), abs(mp.re(r)), abs(r)
            points |= {size / 2, size, 2 * size}
            if omega > 0:
                points.add(omega)
                for k in (1, 4, 16, 64):
                    points |= {x for x in (omega - k * sigma, omega + k * sigma) if x > 0}
        points = sorted(points)
        # one more split per decade between modes far apart (masses decades apart)
        dense = [points[0]]
        for a, b in zip(points, points[1:]):
            if a > 0 and b / a > 10:
                dense += [a * mp.mpf(10) ** k for k in range(1, int(mp.log10(b / a)) + 1) if a * mp.mpf(10) ** k < b]
            dense.append(b)
        points = dense + [mp.inf]

        def f(w):
            x = w * w
            return mp.polyval(p[::-1], x) / mp.polyval(q[::-1], x)

        if estimate:
            value, error = mp.quad(f, points, error=True)
            return 2 * value, 2 * error
        return 2 * mp.quad(f, points)


def residue_sum(num: list, den: list) -> mp.mpf:
    """``2 pi sum_k N(r_k) N(-r_k) / (D'(r_k) D(-r_k))`` over the numeric roots r_k."""
    with mp.workdps(30):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]
        roots = mp.polyroots(den[::-1], maxsteps=200, extraprec=60)
        dprime = [k * c for k, c in enumerate(den)][1:]
        total = mp.mpc(0)
        for r in roots:
            total += (
                mp.polyval(num[::-1], r) * mp.polyval(num[::-1], -r)
                / (mp.polyval(dprime[::-1], r) * mp.polyval(den[::-1], -r))
            )
        return mp.re(2 * mp.pi * total)


def _hurwitz_polynomial(rng: random.Random, n: int) -> list[float]:
    """Real polynomial with roots in the open left half-plane, ascending coefficients."""
    roots = []
    while len(roots) < n:
        if n - len(roots) >= 2 and rng.random() < 0.6:
            sigma, omega = 10 ** rng.uniform(-1.5, 1), 10 ** rng.uniform(-1, 1.5)
            roots += [complex(-sigma, omega), complex(-sigma, -omega)]
        else:
            roots.append(complex(-(10 ** rng.uniform(-1, 1.5)), 0))
    coeffs = [1 + 0j]
    for r in roots:
        coeffs = [0j] + coeffs
        for k in range(len(coeffs) - 1):
            coeffs[k] -= r * coeffs[k + 1]
    lead = 10 ** rng.uniform(-1, 1)
    return [lead * c.real for c in coeffs]


def check_h2(module: types.ModuleType, n_cases: int = 6, seed: int = 5) -> dict:
    """Max relative errors of ``generated.h2.integral_n`` against quadrature and residues."""
    rng = random.Random(seed)
    errors: dict = {}
    for n in range(1, 5):
        for _ in range(n_cases):
            den = _hurwitz_polynomial(rng, n)
            num = [rng.uniform(-2, 2) for _ in range(n)]
            got = float(getattr(module, f"integral_{n}")(*num, *den))
            key = f"h2.integral_{n}"
            _record(errors, key, "quadrature", _rel(got, quadrature(num, den)))
            _record(errors, key, "residues", _rel(got, residue_sum(num, den)))
    return errors


# --- the model checks ----------------------------------------------------------------

def check_model(module: types.ModuleType, der: Derivation, n_random: int = 8, quadrature_points: int = 3) -> tuple[dict, dict]:
    """Max relative errors of one model's emitted evaluators, per formula and check;
    and the per-formula tolerances that differ from :data:`TOLERANCE`."""
    model = der.model
    ref = Reference(der)
    points = verification_points(model, n_random)
    cols = columns(model, points)
    values = module.mean_square(*cols)
    coefficients = module.transfer_coefficients(*cols)
    A_all, B_all, C_all, D_all = module.state_space(*cols)
    errors: dict = {}
    tolerances = {}
    name = model.name
    ss = der.state_space
    f_ss = sp.lambdify(ref.symbols, (ss.L.row_join(ss.B) if ss.displacement_inputs else ss.B), "mpmath")
    for index, (label, point) in enumerate(points):
        A, B = ref.matrices(point)
        for i in range(A.rows):
            for j in range(A.cols):
                _record(errors, f"{name}.state_space", "coefficients", _rel(A_all[index, i, j], A[i, j]) if A[i, j] != 0 else abs(float(A_all[index, i, j])))
        with mp.workdps(30):
            Bfull = mp.matrix(f_ss(*ref._point(point)))
        for i in range(Bfull.rows):
            for j in range(Bfull.cols):
                _record(errors, f"{name}.state_space", "coefficients", _rel(B_all[index, i, j], Bfull[i, j]) if Bfull[i, j] != 0 else abs(float(B_all[index, i, j])))
        for rname in model.responses:
            key = f"{name}.mean_square.{rname}"
            got = float(values[rname][index])
            if rname in der.weighted:
                tolerances[(key, "lyapunov")] = WEIGHTED_TOLERANCE
                tolerances[(key, "quadrature")] = WEIGHTED_TOLERANCE
                if index >= WEIGHTED_POINTS:
                    continue  # the augmented Gramian is costly: a subset of the points
            exact = ref.mean_square(rname, point)
            if exact == mp.inf or np.isinf(got):
                _record(errors, key, "infinite", 0.0 if (exact == mp.inf) == bool(np.isinf(got)) else 1.0)
            else:
                _record(errors, key, "lyapunov", _rel(got, exact))
            C, D = ref.output(rname, point)
            for j in range(C.cols):
                v = C[0, j]
                _record(errors, f"{name}.state_space", "coefficients",
                        _rel(C_all[rname][index, 0, j], v) if v != 0 else abs(float(C_all[rname][index, 0, j])))
            roads = der.transfer.roads
            if rname in der.weighted:
                if index < quadrature_points and np.isfinite(got):
                    w = der.weighted[rname]
                    total = mp.mpf(0)
                    for road in roads:  # independent roads: the integrals add
                        num, den = ref.transfer(rname, road, point)
                        with mp.workdps(40):
                            pn = _convolve([mp.mpf(str(sp.N(c, 40))) for c in w.numerator], num)
                            pd = _convolve([mp.mpf(str(sp.N(c, 40))) for c in w.denominator], den)
                        total += quadrature(pn, pd)
                    _record(errors, key, "quadrature", _rel(got, total))
                continue
            tkey = f"{name}.transfer.{rname}"
            den = [x[index] for x in coefficients["denominator"]]
            per_road = coefficients[rname] if len(roads) > 1 else {roads[0]: coefficients[rname]}
            if sorted(per_road) != sorted(roads):
                _record(errors, tkey, "frequency", 1.0)  # a road's transfer function is missing
                continue
            total, proper = mp.mpf(0), True
            for j, road in enumerate(roads):
                num = [x[index] for x in per_road[road]]
                with mp.workdps(30):
                    for w in (mp.mpf("0.7"), mp.mpf(8), mp.mpf(60), mp.mpf(400)):
                        s = mp.mpc(0, w)
                        h = mp.polyval([mp.mpf(float(c)) for c in num][::-1], s) / mp.polyval([mp.mpf(float(c)) for c in den][::-1], s)
                        h_ss = ref.frequency(rname, point, w, j)
                        _record(errors, tkey, "frequency", float(abs(h - h_ss) / abs(h_ss)) if h_ss != 0 else float(abs(h)))
                if index < quadrature_points and len(num) < len(den) and np.isfinite(got):
                    total += quadrature(*ref.transfer(rname, road, point))
                else:
                    proper = False
            if index < quadrature_points and proper and np.isfinite(got):
                _record(errors, key, "quadrature", _rel(got, total))
    # each response alone runs through its own kernel, all of them through the fused one
    for rname in model.responses:
        alone = module.mean_square(*cols, responses=(rname,))[rname]
        for index in range(len(points)):
            a, b = float(alone[index]), float(values[rname][index])
            err = 0.0 if (a == b or (np.isinf(a) and np.isinf(b))) else abs(a - b) / abs(b)
            _record(errors, f"{name}.mean_square.{rname}", "kernels", err)
    for r in model.reparametrisations:
        _check_reparametrisation(module, der, r, ref, errors)
    _check_optima(module, der, ref, errors)
    from . import verify_joint  # it imports this module's references

    verify_joint.check(module, der, ref, errors)
    return errors, tolerances


def _convolve(p, q):
    out = [mp.mpf(0)] * (len(p) + len(q) - 1)
    for i, x in enumerate(p):
        for j, y in enumerate(q):
            out[i + j] += x * y
    return out


def _check_reparametrisation(module, der: Derivation, r: V.Reparametrised, ref: Reference, errors: dict) -> None:
    model = der.model
    rng = random.Random(11)
    sub = {sp.sympify(k): sp.sympify(v) for k, v in r.substitution.items()}
    samples = []
    nominal = {a.name: a.nominal for a in r.arguments}
    samples.append(nominal)
    for _ in range(8):
        point = {a.name: _sample(a, rng) for a in r.arguments}
        for larger, smaller, _why in r.requires:
            lo, hi = sorted((point[str(sp.sympify(larger))], point[str(sp.sympify(smaller))]))
            point[str(sp.sympify(smaller))], point[str(sp.sympify(larger))] = lo, hi
        samples.append(point)
    cols = [np.array([s[a.name] for s in samples]) for a in r.arguments]
    got = getattr(module, r.name)(*cols)
    arg_symbols = {a.symbol: a.name for a in r.arguments}
    for k, point in enumerate(samples):
        with mp.workdps(30):
            env = {sym: mp.mpf(point[nm]) for sym, nm in arg_symbols.items()}
            values = {}
            for p in model.parameters:
                expr = sub.get(p.symbol, p.symbol)
                values[p.name] = sp.N(expr.xreplace({s: sp.Float(str(v), 40) for s, v in env.items()}), 35)
            values = {kk: mp.mpf(str(v)) for kk, v in values.items()}
            for name in r.outputs:
                exact = mp.sqrt(ref.mean_square(name, {kk: v for kk, v in values.items()}) / mp.pi)
                _record(errors, f"{model.name}.{r.name}.{name}", "lyapunov", _rel(float(got[name][k]), exact))


def _log_slope(f, x: float, h: float = 1e-4) -> float:
    with mp.workdps(30):
        up, down = f(x * (1 + h)), f(x * (1 - h))
        mid = f(x)
        return float((up - down) / (2 * h * mid))


def _check_optima(module, der: Derivation, ref: Reference, errors: dict, n_random: int = 3) -> None:
    """Emitted optima are stationary and minimal for the Lyapunov reference index."""
    model = der.model
    designs = optimize.designs(der)
    points = [("nominal", {p.name: p.nominal for p in model.parameters})] + random_points(model, n_random, seed=31)
    for key, design in designs.items():
        function = getattr(module, f"optimal_{key}")
        args = [p.name for p in design.arguments]
        numeric_only = all(o.method == "numeric" for o in design.optima.values())
        for _, point in points[: 1 if numeric_only else None]:
            if any(point[a] <= point[b] for a, b in [(str(x), str(y)) for x, y, _ in design.requires]):
                continue
            best = function(*[point[a] for a in args])
            for index, value in best.items():
                if design.optima[index].method == "numeric" and point is not points[0][1]:
                    continue
                _record(errors, f"{model.name}.optimal_{key}.{index}", "stationarity",
                        _judge(lambda x, index=index: _design_index(ref, design, point, index, x), float(value), design))
            if design.combined:
                for b in (0.0, 0.3, 0.7):
                    weighted = getattr(module, f"optimal_{key}_weighted")(*[point[a] for a in args], b)
                    for cname, opt in design.combined.items():
                        (_, first), (_, second) = opt.members

                        def f(x, first=first, second=second, b=b):
                            return ((1 - b) * _design_index(ref, design, point, first, x)
                                    + b * _design_index(ref, design, point, second, x))
                        _record(errors, f"{model.name}.optimal_{key}_weighted.{cname}", "stationarity",
                                _judge(f, float(weighted[cname]), design))


def _design_index(ref: Reference, design, point: dict, index: str, x) -> mp.mpf:
    values = dict(point)
    for sym, expr in design.substitution.items():
        values[str(sym)] = float(expr.subs(design.variable, x)) if expr != design.variable else float(x)
    for sym, v in design.fixed.items():
        values[str(sym)] = v
    if design.kind == "variable":
        values[str(design.variable)] = float(x)
    return ref.mean_square(index, values)


def _judge(f, x: float, design) -> float:
    """0 at an interior minimum (up to the finite difference); 1 if a step either
    way does not raise the index, or, for ``inf``, if the index does not decrease."""
    low, high = design.domain
    if x == float("inf"):
        return 0.0 if f(1e3) > f(1e4) > f(1e5) else 1.0
    if high == 1 and (x <= 0 or x >= 1):
        h = 1e-6
        inward = h if x <= 0 else -h
        return 0.0 if f(x + inward) >= f(x) and f(x) <= f(1.0 - x) else 1.0
    if high == 1:
        with mp.workdps(30):
            h = 1e-6
            slope = abs(float((f(x + h) - f(x - h)) / (2 * h * f(x))))
            ok = f(x) <= min(f(0.0), f(1.0)) and f(x) < f(min(x + 0.01, 1.0)) and f(x) < f(max(x - 0.01, 0.0))
        return slope if ok else 1.0
    slope = abs(_log_slope(f, x))
    minimal = f(x) < f(x * 1.01) and f(x) < f(x / 1.01)
    return slope if minimal else 1.0
