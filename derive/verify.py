"""Numeric cross-check of every emitted formula before it is written.

The rendered module text is executed (NumPy only) and its float results are
compared with references that do not use the closed forms:

* ``lyapunov``: ``2 pi S0 C P C^T`` with ``A P + P A^T + B B^T = 0`` solved as a
  linear system in mpmath at 30 digits, from the derived state space (3.6);
* ``quadrature``: ``mpmath.quad`` of ``|H(jw)|^2`` over the real line at 20 digits,
  split at the modal frequencies;
* ``frequency``: the derived transfer functions against ``C (jwI - A)^-1 B`` solved
  in mpmath;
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

from . import optimize, peaks
from .symbols import CAR, ks, ku, ms, mu

#: A formula fails verification above these relative errors.
TOLERANCE = {
    "lyapunov": 1e-11,
    "quadrature": 1e-11,
    "frequency": 1e-11,
    "residues": 1e-11,
    "coefficients": 1e-13,
    "stationarity": 1e-6,
    # verify_peaks: peak gain against a dense sweep, its frequency, and the mixed
    # optimum on the constraint boundary
    "sweep": 1e-12,
    "omega": 1e-8,
    "boundary": 1e-12,
}

TABLE_3_1 = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Section 3.3: passive cs and semiactive (coff, con) for configurations A, B, C.
CONFIGURATIONS = {"A": (196.0, 39.2, 431.2), "B": (980.0, 196.0, 2156.0), "C": (3920.0, 784.0, 8624.0)}


#: Section 5.4.2's point: Table 5.1 car, coff = 196, con = 2156 N*s/m.
SECTION_5_4_2 = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0)


def thesis_points() -> list[tuple[str, tuple[float, ...]]]:
    """Table 3.1 car, passive and skyhook/hybrid/groundhook at A, B, C."""
    t = TABLE_3_1
    base = (t["ms"], t["mu"], t["ks"], t["ku"])
    points = []
    for label, (cs, coff, con) in CONFIGURATIONS.items():
        points.append((f"passive-{label}", base + (cs, cs, 0.5)))
        for policy, alpha in (("groundhook", 0.0), ("hybrid", 0.5), ("skyhook", 1.0)):
            points.append((f"{policy}-{label}", base + (coff, con, alpha)))
    return points


def random_points(count: int, seed: int = 20261214) -> list[tuple[str, tuple[float, ...]]]:
    """Realistic cars from the section 3.3 box (rm 0.1-0.25, rk 5-20, zeta 0.01-2.2)."""
    rng = random.Random(seed)
    points = []
    for i in range(count):
        ms = rng.uniform(200.0, 600.0)
        ks = ms * rng.uniform(5.0, 12.0) ** 2
        mu = ms * rng.uniform(0.1, 0.25)
        ku = ks * rng.uniform(5.0, 20.0)
        z1, z2 = sorted(10 ** rng.uniform(-2.0, 0.342) for _ in range(2))
        c = 2.0 * (ks * ms) ** 0.5
        points.append((f"random-{i}", (ms, mu, ks, ku, z1 * c, z2 * c, rng.uniform(0.0, 1.0))))
    return points


def load(text: str, name: str) -> types.ModuleType:
    """Execute rendered module text in a fresh module."""
    module = types.ModuleType(name)
    exec(compile(text, f"<generated {name}>", "exec"), module.__dict__)  # noqa: S102 - our own output
    return module


def _rel(a, b) -> float:
    a, b = mp.mpf(a), mp.mpf(b)
    return float(abs(a - b) / abs(b)) if b != 0 else float(abs(a))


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
    """``integral |N(jw)/D(jw)|^2 dw`` by mpmath.quad, split at the modal frequencies."""
    with mp.workdps(20):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]
        p, q = _even_poly(num), _even_poly(den)
        roots = mp.polyroots(den[::-1], maxsteps=200, extraprec=60)
        marks = sorted({abs(mp.im(r)) for r in roots if abs(mp.im(r)) > 0} | {abs(r) for r in roots})
        points = [mp.mpf(0)]
        for m in marks:
            points.extend([m / 2, m, 2 * m])
        points = sorted(set(points)) + [mp.inf]

        def f(w):
            x = w * w
            return mp.polyval(p[::-1], x) / mp.polyval(q[::-1], x)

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


def lyapunov(A: mp.matrix, B: mp.matrix, C: mp.matrix) -> mp.mpf:
    """``2 pi C P C^T`` with ``A P + P A^T = -B B^T`` (unit spectral density)."""
    n = A.rows
    with mp.workdps(30):
        K = mp.zeros(n * n, n * n)
        rhs = mp.zeros(n * n, 1)
        for i in range(n):
            for j in range(n):
                row = i * n + j
                rhs[row] = -B[i] * B[j]
                for k in range(n):
                    K[row, k * n + j] += A[i, k]
                    K[row, i * n + k] += A[j, k]
        vec = mp.lu_solve(K, rhs)
        total = mp.mpf(0)
        for i in range(n):
            for j in range(n):
                total += C[i] * vec[i * n + j] * C[j]
        return 2 * mp.pi * total


class QuarterCarReference:
    """mpmath evaluations of the derived state space and transfer functions."""

    def __init__(self, derivation):
        ss, tf = derivation.state_space, derivation.transfer
        self._A = sp.lambdify(CAR, ss.A, "mpmath")
        self._B = sp.lambdify(CAR, ss.B, "mpmath")
        self._C = {k: sp.lambdify(CAR, v, "mpmath") for k, v in ss.C.items()}
        self._num = {k: sp.lambdify(CAR, v, "mpmath") for k, v in tf.numerators.items()}
        self._den = sp.lambdify(CAR, tf.denominator, "mpmath")

    def matrices(self, point):
        with mp.workdps(30):
            p = [mp.mpf(x) for x in point]
            return mp.matrix(self._A(*p)), mp.matrix(self._B(*p)), {k: mp.matrix(f(*p)) for k, f in self._C.items()}

    def coefficients(self, name, point):
        with mp.workdps(30):
            p = [mp.mpf(x) for x in point]
            return list(self._num[name](*p)), list(self._den(*p))


_LYAPUNOV_CACHE: dict = {}


def reference_mean_square(ref: QuarterCarReference, point: tuple, name: str) -> mp.mpf:
    """The Lyapunov reference for one car and response, computed once per run."""
    key = (point, name)
    if key not in _LYAPUNOV_CACHE:
        A, B, Cs = ref.matrices(point)
        _LYAPUNOV_CACHE[key] = lyapunov(A, B, Cs[name])
    return _LYAPUNOV_CACHE[key]


def _record(errors: dict, name: str, check: str, err: float) -> None:
    errors.setdefault(name, {}).setdefault(check, 0.0)
    errors[name][check] = max(errors[name][check], err)


def check_quarter_car(module: types.ModuleType, derivation, n_random: int = 8) -> dict:
    """Max relative errors of the emitted quarter-car evaluators, per formula and check."""
    ref = QuarterCarReference(derivation)
    points = thesis_points() + random_points(n_random)
    columns = list(zip(*[p for _, p in points]))
    values = module.mean_square(*columns)
    coefficients = module.transfer_coefficients(*columns)
    errors: dict = {}
    quad_points = {"passive-B", "hybrid-A", "hybrid-B", "skyhook-C", "groundhook-A", "random-0", "random-1"}
    for index, (label, point) in enumerate(points):
        A, B, Cs = ref.matrices(point)
        for name in module.RESPONSES:
            key = f"quarter_car.mean_square.{name}"
            got = values[name][index]
            _record(errors, key, "lyapunov", _rel(got, reference_mean_square(ref, point, name)))
            num, den = ref.coefficients(name, point)
            if label in quad_points:
                _record(errors, key, "quadrature", _rel(got, quadrature(num, den)))
            # the transfer function: emitted coefficients, and the derived rational
            # function against the resolvent of the state space at a few frequencies
            tkey = f"quarter_car.transfer.{name}"
            for k, c in enumerate(num):
                _record(errors, tkey, "coefficients", _rel(coefficients[name][k][index], c) if c != 0 else 0.0)
            for k, c in enumerate(den):
                _record(errors, tkey, "coefficients", _rel(coefficients["denominator"][k][index], c))
            with mp.workdps(30):
                for w in (mp.mpf("0.7"), mp.mpf(8), mp.mpf(60), mp.mpf(400)):
                    s = mp.mpc(0, w)
                    h = mp.polyval(num[::-1], s) / mp.polyval(den[::-1], s)
                    x = mp.lu_solve(s * mp.eye(A.rows) - A, B)
                    h_ss = sum(Cs[name][i] * x[i] for i in range(A.rows))
                    _record(errors, tkey, "frequency", float(abs(h - h_ss) / abs(h_ss)))
    # dimensionless forms: the same Lyapunov reference on the dimensional car
    dims = list(module.dimensionless_rms(*_dimensionless_columns(points)).items())
    for index, (label, point) in enumerate(points):
        ms, mu, ks, ku = (mp.mpf(x) for x in point[:4])
        wu = mp.sqrt(ku / mu)
        for name, value in dims:
            power = -3 if name == "acceleration" else 1
            with mp.workdps(30):
                exact = mp.sqrt(reference_mean_square(ref, point, name) * wu**power / mp.pi)
            _record(errors, f"quarter_car.dimensionless.{name}", "lyapunov", _rel(value[index], exact))
    return errors


def _dimensionless_columns(points):
    rows = []
    for _, (ms, mu, ks, ku, coff, con, alpha) in points:
        c = 2.0 * (ks * ms) ** 0.5
        rows.append((mu / ms, ku / ks, coff / c, con / c, alpha))
    return list(zip(*rows))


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


def failures(errors: dict) -> list[str]:
    """Human-readable list of checks above :data:`TOLERANCE`."""
    bad = []
    for name, checks in sorted(errors.items()):
        for check, err in sorted(checks.items()):
            if not err <= TOLERANCE[check]:
                bad.append(f"{name}: {check} relative error {err:.3g} > {TOLERANCE[check]:g}")
    return bad


def mean_square_errors(mean_square, derivation, n_random: int = 8) -> dict[str, float]:
    """Max relative error of a ``mean_square(ms, ..., alpha)`` implementation per
    response, against the mpmath Lyapunov reference, over the verification points."""
    ref = QuarterCarReference(derivation)
    points = thesis_points() + random_points(n_random)
    columns = [np.asarray(c, dtype=float) for c in zip(*[p for _, p in points])]
    values = mean_square(*columns)
    worst: dict[str, float] = {}
    for index, (_, point) in enumerate(points):
        for name, column in values.items():
            err = _rel(column[index], reference_mean_square(ref, point, name))
            worst[name] = max(worst.get(name, 0.0), err)
    return worst




def check_full_car(module: types.ModuleType, n_random: int = 4, seed: int = 44) -> dict:
    """Emitted full-car A, L and output rows against the derived matrices in mpmath,
    at Table 4.1 for each configuration and at perturbed cars."""
    from . import full_car

    A, L = full_car.state_matrices()
    outputs = full_car.output_maps()
    params = full_car.PARAMETERS
    f_AL = sp.lambdify(params, (A, L), "mpmath")
    extra = (full_car.xd, full_car.yd)
    f_out = sp.lambdify(params + extra, [sp.Tuple(*C, *D) for C, D in outputs.values()], "mpmath")
    rng = random.Random(seed)
    cases = [(config, {}) for config in module.CONFIGURATIONS]
    for _ in range(n_random):
        scale = {p.name: rng.uniform(0.7, 1.4) for p in params if p.name not in ("alpha", "kr")}
        overrides = {k: module.TABLE_4_1[k] * v for k, v in scale.items() if k in module.TABLE_4_1}
        overrides.update(kr=rng.uniform(0, 20000), alpha=rng.uniform(0, 1))
        overrides.update({f"cu{i}": rng.uniform(0, 300) for i in range(1, 5)})
        cases.append(("hybrid", overrides))
    errors: dict = {}
    for config, overrides in cases:
        values = module.parameters(config, **overrides)
        got_A, got_L = module.state_matrices(config, **overrides)
        got_out = module.output_matrices(config, **overrides)
        with mp.workdps(30):
            args = [mp.mpf(values[p.name]) for p in params]
            ref_A, ref_L = f_AL(*args)
            ref_out = f_out(*args, mp.mpf(values["xd"]), mp.mpf(values["yd"]))
        for name, got, ref in (("full_car.A", got_A, ref_A), ("full_car.L", got_L, ref_L)):
            for i in range(got.shape[0]):
                for j in range(got.shape[1]):
                    r = ref[i, j]
                    err = _rel(got[i, j], r) if r != 0 else float(abs(got[i, j]))
                    _record(errors, name, "coefficients", err)
        for (oname, (C, D)), r in zip(got_out.items(), ref_out):
            for k, value in enumerate(list(C) + list(D)):
                err = _rel(value, r[k]) if r[k] != 0 else float(abs(value))
                _record(errors, "full_car.outputs", "coefficients", err)
    return errors


def _index(ref: QuarterCarReference, car: tuple, name: str) -> mp.mpf:
    """The Lyapunov reference of one index for a full parameter tuple."""
    return reference_mean_square(ref, tuple(float(x) for x in car), name)


def _log_slope(f, x: float, h: float = 1e-4) -> float:
    """``d ln f / d ln x`` by a central difference (relative stationarity)."""
    with mp.workdps(30):
        up, down = f(x * (1 + h)), f(x * (1 - h))
        mid = f(x)
        return float((up - down) / (2 * h * mid))


def check_optima(module: types.ModuleType, derivation, n_random: int = 3) -> dict:
    """Emitted optima are stationary and minimal for the Lyapunov reference index.

    ``stationarity``: ``|d ln J / d ln c|`` at the emitted optimum (0 at an interior
    minimum, up to the finite difference's 1e-8); the check also fails if a 1%
    step either way does not raise the index (or, for ``inf``, if the index does not
    decrease with damping).
    """
    ref = QuarterCarReference(derivation)
    cars = [(p[0], p[1], p[2], p[3]) for _, p in thesis_points()[:1]] + [p[:4] for _, p in random_points(n_random)]
    errors: dict = {}

    def passive_J(name, car, weights=None):
        def f(c):
            c = float(c)
            if weights is None:
                return _index(ref, car + (c, c, 0.5), name)
            (first, w1), (second, w2) = weights
            return w1 * _index(ref, car + (c, c, 0.5), first) + w2 * _index(ref, car + (c, c, 0.5), second)
        return f

    def judge(f, x):
        if x == float("inf"):
            decreasing = f(1e3) > f(1e4) > f(1e5)
            return 0.0 if decreasing else 1.0
        slope = abs(_log_slope(f, x))
        minimal = f(x) < f(x * 1.01) and f(x) < f(x / 1.01)
        return slope if minimal else 1.0

    for car in cars:
        optima = module.optimal_passive_damping(*car)
        for name, value in optima.items():
            _record(errors, f"quarter_car.optimal_cs.{name}", "stationarity", judge(passive_J(name, car), float(value)))
        from .optimize import WEIGHTED

        for b in (0.0, 0.3, 0.7):
            weighted = module.optimal_passive_damping_weighted(*car, b)
            for name, (first, second) in WEIGHTED.items():
                f = passive_J(None, car, ((first, 1 - b), (second, b)))
                _record(errors, f"quarter_car.optimal_cs_weighted.{name}", "stationarity", judge(f, float(weighted[name])))
    # alpha: thesis point (section 5.4.2) and random semiactive cars
    alpha_cars = [p[:6] for label, p in thesis_points() if label == "hybrid-B"] + [p[:6] for _, p in random_points(n_random)]
    for car in alpha_cars:
        best = module.optimal_alpha(*car)
        for name, value in best.items():
            a = float(value)

            def f(x, name=name):
                return _index(ref, car + (float(x),), name)

            with mp.workdps(30):
                h = 1e-6
                if 0 < a < 1:
                    slope = abs(float((f(a + h) - f(a - h)) / (2 * h * f(a))))
                    ok = f(a) <= min(f(0.0), f(1.0)) and f(a) < f(min(a + 0.01, 1.0)) and f(a) < f(max(a - 0.01, 0.0))
                else:
                    inward = h if a == 0 else -h
                    slope = 0.0 if f(a + inward) >= f(a) else 1.0
                    ok = f(a) <= f(1.0 - a)
            _record(errors, f"quarter_car.optimal_alpha.{name}", "stationarity", slope if ok else 1.0)
    return errors


# --- peak transmissibility (derive/peaks.py) ----------------------------------------

#: Errors of checks that go through companion-matrix eigenvalues (LAPACK) are
#: recorded as at least this: their last bits depend on the LAPACK build, and
#: ``generated/manifest.json`` must be reproducible byte for byte.
PEAK_ROUNDING = 1e-13


def peak_verification_points() -> list[tuple[str, tuple[float, ...]]]:
    """The cars of :func:`thesis_points` and :func:`random_points` plus sharp wheel-hop peaks (skyhook with
    almost nothing between the masses) and a passive car near the rigid limit."""
    t = TABLE_3_1
    base = (t["ms"], t["mu"], t["ks"], t["ku"])
    extra = [
        ("skyhook-sharp", base + (5.0, 2156.0, 1.0)),
        ("hybrid-sharp", base + (2.0, 1500.0, 0.9)),
        ("passive-stiff", base + (30000.0, 30000.0, 0.5)),
        ("passive-comfort", base + (664.53, 664.53, 0.5)),
    ]
    return thesis_points() + random_points(6) + extra


class PeakReference:
    """mpmath evaluation of the derived transfer functions and closed forms."""

    def __init__(self):
        der = peaks.derivation()
        tf = der.transfer
        self._num = {k: sp.lambdify(CAR, v, "mpmath") for k, v in tf.numerators.items()}
        self._den = sp.lambdify(CAR, tf.denominator, "mpmath")
        self._closed = {k: sp.lambdify(CAR, v, "mpmath") for k, v in der.closed_forms.items()}

    def closed(self, name, point):
        with mp.workdps(30):
            return list(self._closed[name](*[mp.mpf(v) for v in point]))

    def coefficients(self, name, point):
        with mp.workdps(30):
            p = [mp.mpf(v) for v in point]
            return list(self._num[name](*p)), list(self._den(*p))


def sweep_peak(num: list, den: list, points: int = 300) -> tuple[mp.mpf, mp.mpf]:
    """``max_w |N(jw)/D(jw)|`` and its ``w`` by a dense sweep and golden-section
    refinement of every local maximum in mpmath; independent of the stationarity
    polynomial.

    The log grid (evaluated in double precision, only to bracket the maxima) spans
    four decades either side of the modal frequencies and adds, for every pole
    ``sigma + j w_d``, the points ``w_d + k sigma`` (k = -3..3), so that a sharp
    resonance is always bracketed; each bracket is then refined at 25 digits.
    """
    with mp.workdps(25):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]

        def gain(w):
            s = mp.mpc(0, w)
            return abs(mp.polyval(num[::-1], s) / mp.polyval(den[::-1], s))

        poles = mp.polyroots(den[::-1], maxsteps=200, extraprec=60)
        scales = [float(abs(r)) for r in poles]
        lo, hi = min(scales) / 10**4, max(scales) * 10**4
        grid = {0.0} | {lo * (hi / lo) ** (k / points) for k in range(points + 1)}
        for r in poles:
            for k in range(-3, 4):
                w = float(abs(mp.im(r)) + k * abs(mp.re(r)))
                if w > 0:
                    grid.add(w)
            grid.add(float(abs(r)))
        grid = sorted(grid)
        num_f, den_f = [float(c) for c in num[::-1]], [float(c) for c in den[::-1]]

        def gain_float(w):
            n = d = 0j
            for c in num_f:
                n = n * 1j * w + c
            for c in den_f:
                d = d * 1j * w + c
            return abs(n / d)

        values = [gain_float(w) for w in grid]
        best_value, best_w = gain(mp.mpf(0)), mp.mpf(0)
        golden = (mp.sqrt(5) - 1) / 2
        for i in range(1, len(grid) - 1):
            if values[i] >= values[i - 1] and values[i] >= values[i + 1]:
                a, b = mp.mpf(grid[i - 1]), mp.mpf(grid[i + 1])
                c, d = b - golden * (b - a), a + golden * (b - a)
                fc, fd = gain(c), gain(d)
                while b - a > mp.mpf(10) ** -18 * b:
                    if fc > fd:
                        b, d, fd = d, c, fc
                        c = b - golden * (b - a)
                        fc = gain(c)
                    else:
                        a, c, fc = c, d, fd
                        d = a + golden * (b - a)
                        fd = gain(d)
                w = (a + b) / 2
                value = gain(w)
                if value > best_value:
                    best_value, best_w = value, w
        return best_value, best_w


def verify_peaks(module: types.ModuleType) -> dict:
    """Max relative errors of the emitted peak evaluators, per formula and check.

    ``coefficients``: the emitted ``r_k`` against the closed forms at 30 digits;
    ``sweep`` and ``omega``: :func:`peak_gain` against :func:`sweep_peak`;
    ``boundary``: the mixed optimum of the Table 5.1 car at the peak limits of the
    LaTeX table, and at two random cars, against the sweep (the peak at the returned
    cs equals the limit, and a damper 1e-7 nearer the comfort optimum violates it).
    Deterministic: mpmath references, a seeded pure-Python generator.
    """
    ref = PeakReference()
    points = peak_verification_points()
    columns = list(zip(*[p for _, p in points]))
    errors: dict = {}
    for name in module.RESPONSES:
        coefficients = module.stationarity_coefficients(name, *columns)
        gains, omegas = module.peak_gain(name, *columns)
        for index, (_, point) in enumerate(points):
            exact = ref.closed(name, point)
            scale = max(abs(c) for c in exact)
            for k, c in enumerate(exact):
                # relative to the largest coefficient: zeros of the derived form stay zero
                _record(errors, f"peaks.stationarity.{name}", "coefficients",
                        float(abs(mp.mpf(float(coefficients[k][index])) - c) / scale))
            num, den = ref.coefficients(name, point)
            value, w = sweep_peak(num, den)
            _record(errors, f"peaks.peak_gain.{name}", "sweep", max(_rel(float(gains[index]), value), PEAK_ROUNDING))
            err = _rel(float(omegas[index]), w) if w != 0 else float(omegas[index])
            _record(errors, f"peaks.peak_gain.{name}", "omega", max(err, PEAK_ROUNDING))
    _record(errors, "peaks.mixed_h2_hinf_damping", "boundary", PEAK_ROUNDING)
    cases = [(peaks.TABLE_5_1, peaks.TABLE_LIMIT_FACTORS)] + [(p[:4], (1.1, 1.5)) for _, p in random_points(2, seed=77)]
    for car, factors in cases:
        cs_tire = float(sp.N(optimize.passive_optima()["tire"].optimum.subs(dict(zip((ms, mu, ks, ku), car)))))
        for factor in factors:
            num, den = ref.coefficients("acceleration", car + (cs_tire, cs_tire, 0.5))
            limit = float(sweep_peak(num, den)[0]) * factor
            best = module.mixed_h2_hinf_damping(*car, limit)
            c, c_star = float(best["cs"]), float(best["cs_comfort"])
            num, den = ref.coefficients("acceleration", car + (c, c, 0.5))
            peak = sweep_peak(num, den)[0]
            if bool(best["active"]):
                nearer = c + 1e-7 * (c_star - c)
                num, den = ref.coefficients("acceleration", car + (nearer, nearer, 0.5))
                err = _rel(peak, limit) if sweep_peak(num, den)[0] > limit else 1.0
            else:
                err = 0.0 if (peak <= limit and c == c_star) else 1.0
            _record(errors, "peaks.mixed_h2_hinf_damping", "boundary", err)
    return errors
