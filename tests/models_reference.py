"""Independent numeric reference for the quarter-car model family.

Written from the physics only, without looking at or importing ``derive/`` or
``models/`` (``generated/*.py`` was read only for function signatures and the
response names).  It serves ``tests/test_models_against_references.py``.

Models (SI units)
-----------------
Every model is a set of point masses moving vertically, with absolute positions
``q`` [m], driven by the road displacement ``xr`` [m] whose velocity
``vr = dxr/dt`` [m/s] is the input.  The elements are:

``quarter_car``
    sprung mass ``ms`` and unsprung mass ``mu``; suspension spring ``ks`` and
    damper ``coff`` between them; "sky" dampers ``alpha*(con - coff)`` from the
    sprung and ``(1 - alpha)*(con - coff)`` from the unsprung mass to the
    inertial frame (the thesis's passive representation of the semiactive
    damper); tire spring ``ku`` between the unsprung mass and the road.
``quarter_car_tire_damping``
    as ``quarter_car`` plus a tire damper ``ct`` between the unsprung mass and
    the road (parallel to ``ku``).
``quarter_car_inerter``
    as ``quarter_car`` plus an inerter ``b`` [kg] between the masses (force
    ``b*(xs'' - xu'')`` on the unsprung mass, its negative on the sprung mass).
``quarter_car_seat``
    as ``quarter_car`` plus a seat-and-driver mass ``mp`` on a spring ``kp``
    and a damper ``cp`` above the sprung mass.

Equations of motion, written by hand per model in :func:`matrices`::

    M q'' + C q' + K q = Kr xr + Cr vr

with ``Kr`` (``Cr``) the stiffness (damping) of the elements tied to the road.
All springs join two bodies or a body and the road, so a rigid translation of
bodies and road together strains no spring: ``K @ 1 == Kr`` (checked).  Hence
``K q - Kr xr = K e`` with ``e = q - xr*1``, the positions measured from the
road, and the state ``z = (e, v)`` (``v = q'`` absolute velocities) is
stationary under a white-noise road velocity::

    e' = v - 1 vr
    v' = -M^-1 K e - M^-1 C v + M^-1 Cr vr

so ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` and ``B = (-1, ..., -1, M^-1 Cr)``.
A body's acceleration is the row ``(-M^-1 K, -M^-1 C)`` of ``z`` plus the
direct feed-through ``(M^-1 Cr) vr``: nonzero for the unsprung acceleration
with a tire damper (its mean square is then infinite).

Mean squares (DESIGN.md convention)
-----------------------------------
``E[y^2] = S0 * integral_{-inf}^{inf} |H_y(j w)|^2 dw = 2 pi S0 C P C^T`` with
``A P + P A^T + B B^T = 0``, for a strictly proper ``H_y`` (``D = 0``), and
infinite otherwise.  Computed three ways:

* :func:`mean_square_lyapunov`: SciPy's ``solve_continuous_lyapunov`` (float),
* :func:`mean_square_mpmath`: the Lyapunov equation solved in mpmath at 30
  digits (block by block, see :func:`_lyapunov_mp`),
* :func:`mean_square_quad`: ``scipy.integrate.quad`` of ``|H_y(j w)|^2``.

Weighted responses (ISO 2631-1 ``Wk``) cascade the realization
:func:`wk_state_space` after the body acceleration; the quadrature instead
multiplies by ``|Wk(j w)|^2`` from the standard's formula, :func:`wk`.
"""

import functools
import math
import warnings

import mpmath
import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.optimize

# ----------------------------------------------------------------------------
# Models: parameters, responses, random realistic points
# ----------------------------------------------------------------------------
_CAR = ("ms", "mu", "ks", "ku", "coff", "con", "alpha")

#: Model name -> parameter names in the order of the generated functions.
PARAMETERS = {
    "quarter_car": _CAR,
    "quarter_car_tire_damping": _CAR + ("ct",),
    "quarter_car_inerter": _CAR + ("b",),
    "quarter_car_seat": _CAR + ("mp", "kp", "cp"),
}

#: Model name -> bodies, in the order of ``q``.
BODIES = {
    "quarter_car": ("sprung", "unsprung"),
    "quarter_car_tire_damping": ("sprung", "unsprung"),
    "quarter_car_inerter": ("sprung", "unsprung"),
    "quarter_car_seat": ("sprung", "unsprung", "seat"),
}

_CAR_RESPONSES = {
    "acceleration": ("acceleration", "sprung"),
    "suspension": ("deflection", "sprung", "unsprung"),
    "tire": ("deflection", "unsprung", "road"),
    "sprung_velocity": ("velocity", "sprung"),
    "unsprung_velocity": ("velocity", "unsprung"),
    "unsprung_acceleration": ("acceleration", "unsprung"),
}

#: Model name -> response name -> definition: ``("acceleration", body)``,
#: ``("velocity", body)``, ``("deflection", body, body_or_road)`` (first minus
#: second), or ``("weighted", base_response)`` (ISO 2631-1 Wk after the base).
RESPONSES = {
    "quarter_car": dict(_CAR_RESPONSES, weighted_acceleration=("weighted", "acceleration")),
    "quarter_car_tire_damping": dict(_CAR_RESPONSES),
    "quarter_car_inerter": dict(_CAR_RESPONSES),
    "quarter_car_seat": dict(
        _CAR_RESPONSES,
        seat_acceleration=("acceleration", "seat"),
        seat_deflection=("deflection", "seat", "sprung"),
        seat_weighted_acceleration=("weighted", "seat_acceleration"),
    ),
}


def random_point(model, rng):
    """A random parameter set of ``model`` in the realistic box (dict of floats).

    ``ms`` 150-600 kg, ``mu`` 15-90 kg, ``ks`` 8e3-6e4 N/m, ``ku`` 8e4-6e5 N/m
    (uniform); ``coff <= con`` log-uniform in 20-9000 N*s/m (sorted pair);
    ``alpha`` uniform in [0, 1]; ``ct`` 0-1000 N*s/m, ``b`` 0-300 kg,
    ``mp`` 50-130 kg, ``kp`` 2e4-2e5 N/m (uniform), ``cp`` log-uniform in
    50-4000 N*s/m.
    """
    coff, con = sorted(np.exp(rng.uniform(np.log(20.0), np.log(9000.0), size=2)))
    p = dict(
        ms=rng.uniform(150.0, 600.0),
        mu=rng.uniform(15.0, 90.0),
        ks=rng.uniform(8e3, 6e4),
        ku=rng.uniform(8e4, 6e5),
        coff=coff,
        con=con,
        alpha=rng.uniform(0.0, 1.0),
    )
    if model == "quarter_car_tire_damping":
        p["ct"] = rng.uniform(0.0, 1000.0)
    elif model == "quarter_car_inerter":
        p["b"] = rng.uniform(0.0, 300.0)
    elif model == "quarter_car_seat":
        p["mp"] = rng.uniform(50.0, 130.0)
        p["kp"] = rng.uniform(2e4, 2e5)
        p["cp"] = float(np.exp(rng.uniform(np.log(50.0), np.log(4000.0))))
    return {k: float(v) for k, v in p.items()}


# ----------------------------------------------------------------------------
# Equations of motion, by hand
# ----------------------------------------------------------------------------
def matrices(model, p):
    """``M, C, K, Kr, Cr`` of ``M q'' + C q' + K q = Kr xr + Cr vr``.

    ``p`` maps parameter names to numbers (floats or ``mpmath.mpf``); the
    result is nested lists of the same type, bodies ordered as in `BODIES`.
    """
    ms, mu, ks, ku = p["ms"], p["mu"], p["ks"], p["ku"]
    coff, con, alpha = p["coff"], p["con"], p["alpha"]
    zero = ms * 0
    dc = con - coff
    sky = alpha * dc  # sprung mass to the inertial frame
    ground = (1 - alpha) * dc  # unsprung mass to the inertial frame
    if model in ("quarter_car", "quarter_car_tire_damping", "quarter_car_inerter"):
        ct = p["ct"] if model == "quarter_car_tire_damping" else zero
        b = p["b"] if model == "quarter_car_inerter" else zero
        # sprung:   ms xs'' = -ks (xs - xu) - coff (vs - vu) - sky vs - b (xs'' - xu'')
        # unsprung: mu xu'' = +ks (xs - xu) + coff (vs - vu) - ground vu + b (xs'' - xu'')
        #                     - ku (xu - xr) - ct (vu - vr)
        M = [[ms + b, -b], [-b, mu + b]]
        C = [[coff + sky, -coff], [-coff, coff + ground + ct]]
        K = [[ks, -ks], [-ks, ks + ku]]
        Kr = [zero, ku]
        Cr = [zero, ct]
    elif model == "quarter_car_seat":
        mp, kp, cp = p["mp"], p["kp"], p["cp"]
        # sprung: ms xs'' = -ks (xs - xu) - coff (vs - vu) - sky vs + kp (xp - xs) + cp (vp - vs)
        # unsprung: as in the quarter car;  seat: mp xp'' = -kp (xp - xs) - cp (vp - vs)
        M = [[ms, zero, zero], [zero, mu, zero], [zero, zero, mp]]
        C = [[coff + sky + cp, -coff, -cp], [-coff, coff + ground, zero], [-cp, zero, cp]]
        K = [[ks + kp, -ks, -kp], [-ks, ks + ku, zero], [-kp, zero, kp]]
        Kr = [zero, ku, zero]
        Cr = [zero, zero, zero]
    else:
        raise ValueError(f"unknown model {model!r}")
    return M, C, K, Kr, Cr


# ----------------------------------------------------------------------------
# Small dense linear algebra on nested lists (floats or mpf alike)
# ----------------------------------------------------------------------------
def _inverse(M):
    """Gauss-Jordan inverse with partial pivoting, in the entries' own type."""
    n = len(M)
    one = M[0][0] * 0 + 1
    a = [list(row) + [one if i == j else one * 0 for j in range(n)] for i, row in enumerate(M)]
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(a[r][col]))
        a[col], a[pivot] = a[pivot], a[col]
        lead = a[col][col]
        a[col] = [x / lead for x in a[col]]
        for r in range(n):
            if r != col:
                f = a[r][col]
                if f != 0:
                    a[r] = [x - f * y for x, y in zip(a[r], a[col])]
    return [row[n:] for row in a]


def _matmul(X, Y):
    return [[sum((X[i][k] * Y[k][j] for k in range(len(Y))), X[0][0] * 0) for j in range(len(Y[0]))]
            for i in range(len(X))]


def _matvec(X, y):
    return [sum((X[i][k] * y[k] for k in range(len(y))), X[0][0] * 0) for i in range(len(X))]


# ----------------------------------------------------------------------------
# State space of a model, and of the ISO 2631-1 Wk filter
# ----------------------------------------------------------------------------
def _car_system(model, p):
    """``(A, B, rows)`` as nested lists; ``rows[name] = (C_row, D)`` for every
    unweighted response; see the module docstring for the formulation."""
    M, C, K, Kr, Cr = matrices(model, p)
    n = len(M)
    zero = M[0][0] * 0
    one = zero + 1
    for i in range(n):  # a rigid translation of bodies and road strains no spring
        row_sum = sum(K[i], zero)
        scale = sum((abs(k) for k in K[i]), zero)
        assert abs(row_sum - Kr[i]) <= 1e-12 * scale, "K @ 1 != Kr"
    Minv = _inverse(M)
    MK = _matmul(Minv, K)
    MC = _matmul(Minv, C)
    MCr = _matvec(Minv, Cr)
    accel = [[-x for x in MK[i]] + [-x for x in MC[i]] for i in range(n)]
    A = [[zero] * (2 * n) for _ in range(2 * n)]
    for i in range(n):
        A[i][n + i] = one
        A[n + i] = list(accel[i])
    B = [-one] * n + list(MCr)
    index = {body: i for i, body in enumerate(BODIES[model])}

    def unit(k):
        return [one if j == k else zero for j in range(2 * n)]

    rows = {}
    for name, spec in RESPONSES[model].items():
        kind = spec[0]
        if kind == "acceleration":
            i = index[spec[1]]
            rows[name] = (accel[i], MCr[i])
        elif kind == "velocity":
            rows[name] = (unit(n + index[spec[1]]), zero)
        elif kind == "deflection":
            first = unit(index[spec[1]])
            second = unit(index[spec[2]]) if spec[2] != "road" else [zero] * (2 * n)
            rows[name] = ([x - y for x, y in zip(first, second)], zero)
    return A, B, rows


#: ISO 2631-1:1997 Wk parameters (Annex A): band limits f1, f2 [Hz] (Butterworth,
#: Q = 1/sqrt(2)); a-v transition f3, f4 [Hz], Q4; upward step f5, f6 [Hz], Q5, Q6.
WK_PARAMETERS = dict(f1="0.4", f2="100", f3="12.5", f4="12.5", q4="0.63",
                     f5="2.37", q5="0.91", f6="3.35", q6="0.91")


def _wk_numbers(num):
    """Parameters as numbers of type ``num`` (``float`` or ``mpmath.mpf``)."""
    pi = mpmath.pi if num is mpmath.mpf else math.pi
    w = {k: 2 * pi * num(v) for k, v in WK_PARAMETERS.items() if k.startswith("f")}
    q = {k: num(v) for k, v in WK_PARAMETERS.items() if k.startswith("q")}
    return w["f1"], w["f2"], w["f3"], w["f4"], q["q4"], w["f5"], q["q5"], w["f6"], q["q6"]


def wk(omega):
    """``Wk(j omega)`` (complex) straight from the ISO 2631-1 Annex A formula.

    ``Hh = 1/(1 + sqrt2 w1/s + (w1/s)^2)``, ``Hl = 1/(1 + sqrt2 s/w2 + (s/w2)^2)``,
    ``Ht = (1 + s/w3)/(1 + s/(Q4 w4) + (s/w4)^2)``,
    ``Hs = (1 + s/(Q5 w5) + (s/w5)^2)/(1 + s/(Q6 w6) + (s/w6)^2) (w5/w6)^2``,
    ``Wk = Hh Hl Ht Hs`` with ``s = j omega``, ``omega`` in rad/s.
    """
    w1, w2, w3, w4, q4, w5, q5, w6, q6 = _wk_numbers(float)
    s = 1j * np.asarray(omega, dtype=float)
    r2 = math.sqrt(2.0)
    hh = s**2 / (s**2 + r2 * w1 * s + w1**2)
    hl = 1.0 / (1.0 + r2 * s / w2 + (s / w2) ** 2)
    ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + (s / w4) ** 2)
    hs = (1.0 + s / (q5 * w5) + (s / w5) ** 2) / (1.0 + s / (q6 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
    return hh * hl * ht * hs


def _biquad(b2, b1, b0, w, zeta):
    """``(b2 s^2 + b1 s + b0) / (s^2 + 2 zeta w s + w^2)`` as ``(A, B, C, D)``,
    states scaled so every entry is of order ``w``: ``x1' = w x2``,
    ``x2' = -w x1 - 2 zeta w x2 + u`` (``x1 = w u/den``, ``x2 = s u/den``)."""
    zero = w * 0
    one = zero + 1
    a1, a0 = 2 * zeta * w, w * w
    A = [[zero, w], [-w, -a1]]
    B = [zero, one]
    C = [(b0 - b2 * a0) / w, b1 - b2 * a1]
    return A, B, C, b2


def _series(first, second):
    """``second`` after ``first``, each ``(A, B, C, D)`` single input single output:
    ``A = [[A1, 0], [B2 C1, A2]]``, ``B = (B1, B2 D1)``, ``C = (D2 C1, C2)``, ``D = D2 D1``."""
    A1, B1, C1, D1 = first
    A2, B2, C2, D2 = second
    n1, n2 = len(A1), len(A2)
    zero = A1[0][0] * 0
    A = [list(A1[i]) + [zero] * n2 for i in range(n1)]
    A += [[B2[i] * C1[j] for j in range(n1)] + list(A2[i]) for i in range(n2)]
    B = list(B1) + [b * D1 for b in B2]
    C = [D2 * c for c in C1] + list(C2)
    return A, B, C, D2 * D1


def wk_state_space(num=float):
    """A realization ``(A, B, C, D)`` (nested lists, 8 states) of ISO 2631-1 Wk:
    high pass, low pass, a-v transition and upward step (see :func:`wk`), each a
    :func:`_biquad`, in series.  ``num``: ``float`` or ``mpmath.mpf``."""
    w1, w2, w3, w4, q4, w5, q5, w6, q6 = _wk_numbers(num)
    one, zero = num(1), num(0)
    half_sqrt2 = mpmath.sqrt(2) / 2 if num is mpmath.mpf else math.sqrt(2.0) / 2
    sections = [
        _biquad(one, zero, zero, w1, half_sqrt2),  # s^2 / (s^2 + sqrt2 w1 s + w1^2)
        _biquad(zero, zero, w2 * w2, w2, half_sqrt2),  # w2^2 / (s^2 + sqrt2 w2 s + w2^2)
        _biquad(zero, w4 * w4 / w3, w4 * w4, w4, 1 / (2 * q4)),  # (1 + s/w3) w4^2 / den
        _biquad(one, w5 / q5, w5 * w5, w6, 1 / (2 * q6)),  # (s^2 + s w5/Q5 + w5^2) / den
    ]
    system = sections[0]
    for section in sections[1:]:
        system = _series(system, section)
    return system


def _blocks(model, p, name):
    """``(A, B, C, D, block_sizes)`` of response ``name`` as nested lists; a
    weighted response is the Wk realization after its base response."""
    A, B, rows = _car_system(model, p)
    spec = RESPONSES[model][name]
    num = mpmath.mpf if isinstance(p["ms"], mpmath.mpf) else float
    if spec[0] != "weighted":
        row, d = rows[name]
        return A, B, row, d, [len(A)]
    row, d = rows[spec[1]]
    filt = wk_state_space(num)
    A, B, C, D = _series((A, B, row, d), filt)
    return A, B, C, D, [len(A) - 8, 2, 2, 2, 2]


def _float_point(model, p):
    return {k: float(p[k]) for k in PARAMETERS[model]}


def state_space(model, p, name):
    """``(A, B, C, D)`` NumPy arrays of response ``name`` (weighted: augmented)."""
    A, B, C, D, _ = _blocks(model, _float_point(model, p), name)
    return (np.array(A, dtype=float), np.array(B, dtype=float),
            np.array(C, dtype=float), float(D))


def car_state_space(model, p):
    """``(A, B, rows)``: the car's state matrix and input (NumPy), and every
    unweighted response's ``(C_row, D)``."""
    A, B, rows = _car_system(model, _float_point(model, p))
    return (np.array(A, dtype=float), np.array(B, dtype=float),
            {k: (np.array(r, dtype=float), float(d)) for k, (r, d) in rows.items()})


def poles(model, p, dps=30):
    """Eigenvalues of the car's state matrix at ``dps`` digits (mpmath), as a
    complex NumPy array."""
    with mpmath.workdps(dps):
        q = {k: mpmath.mpf(float(p[k])) for k in PARAMETERS[model]}
        A, _, _ = _car_system(model, q)
        ev = mpmath.eig(mpmath.matrix(A), left=False, right=False)
        return np.array([complex(e) for e in ev])


def is_finite(model, name, p):
    """False where the response has a direct feed-through of the road velocity."""
    spec = RESPONSES[model][name]
    base = spec[1] if spec[0] == "weighted" else name
    _, _, rows = car_state_space(model, p)
    return rows[base][1] == 0


def _check_hurwitz(A):
    ev = np.linalg.eigvals(A)
    if not np.all(ev.real < 0):
        raise ValueError("state matrix is not Hurwitz: the mean-square integral diverges")
    return ev


def _check_hurwitz_exactly(model, p, dps):
    """As :func:`_check_hurwitz`, decided at ``dps`` digits where the float eigenvalues
    are too close to the imaginary axis to tell (an extreme car: a real part within
    1e-8 of the eigenvalue's size, where rounding alone can move it across)."""
    ev = np.linalg.eigvals(car_state_space(model, p)[0])
    if np.all(ev.real < -1e-8 * np.abs(ev)):
        return
    if not np.all(poles(model, p, dps).real < 0):
        raise ValueError("state matrix is not Hurwitz: the mean-square integral diverges")


# ----------------------------------------------------------------------------
# Frequency response
# ----------------------------------------------------------------------------
def frequency_response(model, name, omega, p, dps=30):
    """``H_y(j omega)`` of the car, the resolvent ``C (j w I - A)^-1 B + D``
    solved in mpmath at ``dps`` digits (a float solve loses up to ~1e-9 relative
    at 3000 rad/s, where the seat responses are small differences of large
    state terms), times ``Wk(j omega)`` from the standard's formula for a
    weighted response.  Returns a complex NumPy array shaped like ``omega``."""
    spec = RESPONSES[model][name]
    weighted = spec[0] == "weighted"
    w = np.asarray(omega, dtype=float).reshape(-1)
    out = np.empty(w.size, dtype=complex)
    with mpmath.workdps(dps):
        q = {k: mpmath.mpf(float(p[k])) for k in PARAMETERS[model]}
        A, B, rows = _car_system(model, q)
        row, d = rows[spec[1] if weighted else name]
        n = len(A)
        Am, Bm = mpmath.matrix(A), mpmath.matrix(B)
        for k, wk_ in enumerate(w):
            x = mpmath.lu_solve(mpmath.mpc(0, float(wk_)) * mpmath.eye(n) - Am, Bm)
            out[k] = complex(mpmath.fsum(row[i] * x[i] for i in range(n)) + d)
    if weighted:
        out = out * wk(w)
    return out.reshape(np.shape(omega))


# ----------------------------------------------------------------------------
# Mean squares
# ----------------------------------------------------------------------------
#: Extended precision for the iterative refinement of the Lyapunov solve (x87
#: 80-bit ``long double``: 64-bit mantissa); None where ``long double`` is double.
_EXTENDED = np.longdouble if np.finfo(np.longdouble).eps < 1e-18 else None


def mean_square_lyapunov(model, name, p, S0=1.0, refine=False):
    """``2 pi S0 C P C^T`` with ``scipy.linalg.solve_continuous_lyapunov``;
    ``inf`` for a response with a direct feed-through.

    ``refine=True``: the system is also built in extended precision and the
    float solution ``P`` is corrected twice by iterative refinement, the
    residual ``A P + P A^T + B B^T`` and the quadratic form taken in extended
    precision.  The plain float value carries rounding noise up to ~1e-11
    relative for the weighted seat acceleration (large cancelling terms in
    ``C P C^T``), too much to locate a flat minimum to 1e-6 in ``cs``; the
    refined value is smooth to ~1e-15.  Without extended precision on the
    platform the refined value is the 20-digit mpmath solve instead.
    """
    A, B, C, D = state_space(model, p, name)
    _check_hurwitz(A)
    if D != 0:
        return math.inf
    if refine:
        if _EXTENDED is None:
            return float(mean_square_mpmath(model, name, p, S0=S0, dps=20))
        q = {k: _EXTENDED(float(p[k])) for k in PARAMETERS[model]}
        Ae, Be, Ce, _, _ = _blocks(model, q, name)
        Ae, Be, Ce = (np.array(x, dtype=_EXTENDED) for x in (Ae, Be, Ce))
        Af = Ae.astype(float)
        P = scipy.linalg.solve_continuous_lyapunov(Af, -np.outer(Be, Be).astype(float)).astype(_EXTENDED)
        for _ in range(2):
            residual = Ae @ P + P @ Ae.T + np.outer(Be, Be)
            P = P + scipy.linalg.solve_continuous_lyapunov(Af, -residual.astype(float))
        return float(_EXTENDED(S0) * 2 * _EXTENDED(np.pi) * (Ce @ P @ Ce))
    # Diagonal similarity by powers of two (exact): a better-conditioned solve
    # whose rounding noise is smaller (matters for locating flat minima).
    _, (scale, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
    A = A * scale[None, :] / scale[:, None]
    B, C = B / scale, C * scale
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(B, B))
    return float(S0 * 2.0 * np.pi * (C @ P @ C))


def _breakpoints(A):
    """Positive frequencies around the resonances of ``A`` (for the quadrature):
    per complex pole ``-sigma +- j wd``, its modulus, ``wd`` and ``wd +- 5^k sigma``
    for ``k = 0, 1, ...`` while ``5^k sigma < wd`` (geometric refinement towards a
    sharp peak: a damping ratio of 1e-6 occurs at the box's edge)."""
    points = set()
    for lam in np.linalg.eigvals(A):
        sigma, wd, wn = -lam.real, abs(lam.imag), abs(lam)
        points.add(wn)
        if wd > 0:
            points.add(wd)
            width = sigma
            while width < wd:
                points.update((wd - width, wd + width))
                width *= 5.0
    points = sorted(x for x in points if x > 0)
    distinct = []
    for x in points:
        if not distinct or x > distinct[-1] * (1 + 1e-9):
            distinct.append(x)
    return distinct


@functools.lru_cache(maxsize=64)
def _partial_fractions_cached(model, values, dps):
    with mpmath.workdps(dps):
        q = {k: mpmath.mpf(v) for k, v in zip(PARAMETERS[model], values)}
        A, B, rows = _car_system(model, q)
        lam, V = mpmath.eig(mpmath.matrix(A))
        b = mpmath.lu_solve(V, mpmath.matrix(B))
        n = len(A)
        out = {}
        for name, (row, d) in rows.items():
            res = [mpmath.fsum(row[i] * V[i, k] for i in range(n)) * b[k] for k in range(n)]
            out[name] = ([complex(x) for x in lam], [complex(x) for x in res], float(d))
        return out


def _partial_fractions(model, name, p, dps=30):
    """Poles ``lambda_k`` and residues ``r_k`` of the car's (unweighted) transfer
    function ``H(s) = D + sum_k r_k / (s - lambda_k)``, from the eigenvectors of
    ``A`` at ``dps`` digits (mpmath), rounded to complex; and ``D``."""
    values = tuple(float(p[k]) for k in PARAMETERS[model])
    return _partial_fractions_cached(model, values, dps)[name]


def _wk_scalar():
    """``wk`` for one float ``omega`` in plain complex arithmetic (fast in quad)."""
    w1, w2, w3, w4, q4, w5, q5, w6, q6 = _wk_numbers(float)
    r2, gain = math.sqrt(2.0), (w5 / w6) ** 2

    def wk1(omega):
        s = 1j * omega
        return (s * s / (s * s + r2 * w1 * s + w1 * w1)
                / (1.0 + r2 * s / w2 + (s / w2) ** 2)
                * (1.0 + s / w3) / (1.0 + s / (q4 * w4) + (s / w4) ** 2)
                * (1.0 + s / (q5 * w5) + (s / w5) ** 2) / (1.0 + s / (q6 * w6) + (s / w6) ** 2) * gain)

    return wk1


def mean_square_quad(model, name, p, S0=1.0):
    """``S0 * 2 * integral_0^inf |H_y(j w)|^2 dw`` by ``scipy.integrate.quad``
    (``epsrel=1e-13``), the half line split at the resonances of the car and of
    the Wk filter; ``inf`` for a response with a direct feed-through.
    ``|H|^2`` is even in ``w`` (real system).

    ``H`` is evaluated from its partial fractions (:func:`_partial_fractions`,
    poles and residues at 30 digits), times ``Wk(j w)`` from the standard's
    formula for a weighted response.  quad's own error estimate is not relied
    on (its round-off warnings are silenced): the tests compare the result with
    the Lyapunov solves.
    """
    spec = RESPONSES[model][name]
    weighted = spec[0] == "weighted"
    base = spec[1] if weighted else name
    A, _, _ = car_state_space(model, p)
    _check_hurwitz(A)
    lam, res, d = _partial_fractions(model, base, p)
    if d != 0:
        return math.inf
    terms = list(zip(res, lam))
    wk1 = _wk_scalar()

    def integrand(w):
        s = 1j * w
        h = sum(r / (s - l) for r, l in terms)
        value = h.real**2 + h.imag**2
        if weighted:
            g = wk1(w)
            value *= g.real**2 + g.imag**2
        return value

    points = _breakpoints(A)
    if weighted:
        points = sorted(set(points) | set(_breakpoints(np.array(wk_state_space()[0]))))
    edges = [0.0] + points + [10.0 * points[-1]]
    total = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", scipy.integrate.IntegrationWarning)
        for lo, hi in zip(edges[:-1], edges[1:]):
            total += scipy.integrate.quad(integrand, lo, hi, epsabs=0.0, epsrel=1e-13, limit=200)[0]
        total += scipy.integrate.quad(integrand, edges[-1], np.inf, epsabs=0.0, epsrel=1e-13, limit=200)[0]
    return float(S0 * 2.0 * total)


def _sylvester_mp(A1, A2, R):
    """``X`` with ``A1 X + X A2^T + R = 0`` (mpmath; Kronecker form, LU solve)."""
    n1, n2 = len(A1), len(A2)
    size = n1 * n2
    M = mpmath.zeros(size, size)
    rhs = mpmath.zeros(size, 1)
    for a in range(n1):
        for b in range(n2):
            e = a * n2 + b
            for c in range(n1):
                if A1[a][c] != 0:
                    M[e, c * n2 + b] += A1[a][c]
            for c in range(n2):
                if A2[b][c] != 0:
                    M[e, a * n2 + c] += A2[b][c]
            rhs[e] = -R[a][b]
    x = mpmath.lu_solve(M, rhs)
    return [[x[a * n2 + b] for b in range(n2)] for a in range(n1)]


def _lyapunov_block_mp(A, R):
    """``X = X^T`` with ``A X + X A^T + R = 0`` for a symmetric ``R`` (mpmath): the
    ``n(n+1)/2`` distinct entries as one LU solve, a quarter of the Kronecker form's
    work."""
    n = len(A)
    index = {}
    for a in range(n):
        for b in range(a, n):
            index[a, b] = len(index)
    M = mpmath.zeros(len(index), len(index))
    rhs = mpmath.zeros(len(index), 1)
    for (a, b), e in index.items():
        rhs[e] = -R[a][b]
        for c in range(n):
            if A[a][c] != 0:
                M[e, index[min(c, b), max(c, b)]] += A[a][c]
            if A[b][c] != 0:
                M[e, index[min(a, c), max(a, c)]] += A[b][c]
    x = mpmath.lu_solve(M, rhs)
    return [[x[index[min(a, b), max(a, b)]] for b in range(n)] for a in range(n)]


def _lyapunov_mp(A, B, sizes, known=None):
    """``P`` with ``A P + P A^T + B B^T = 0`` for a block lower-triangular ``A``
    (diagonal blocks of the given ``sizes``), solved block by block in mpmath
    (``known``: blocks already solved, e.g. ``{(0, 0): P_car}``):
    block ``(i, j)``, ``i >= j``, solves
    ``A_ii P_ij + P_ij A_jj^T + [sum_{k<i} A_ik P_kj + sum_{k<j} P_ik A_jk^T + B_i B_j^T] = 0``."""
    starts = [sum(sizes[:k]) for k in range(len(sizes))]
    sl = [list(range(s, s + n)) for s, n in zip(starts, sizes)]
    blk = lambda i, j: [[A[r][c] for c in sl[j]] for r in sl[i]]  # noqa: E731
    for i in range(len(sizes)):  # block lower-triangular, as assumed
        for j in range(i + 1, len(sizes)):
            assert all(x == 0 for row in blk(i, j) for x in row)
    P = dict(known or {})

    def get(i, j):
        if i >= j:
            return P[(i, j)]
        return [list(col) for col in zip(*P[(j, i)])]

    for i in range(len(sizes)):
        for j in range(i + 1):
            if (i, j) in P:
                continue
            R = [[B[r] * B[c] for c in sl[j]] for r in sl[i]]
            for k in range(i):
                Aik, Pkj = blk(i, k), get(k, j)
                prod = _matmul(Aik, Pkj)
                R = [[x + y for x, y in zip(r1, r2)] for r1, r2 in zip(R, prod)]
            for k in range(j):
                Pik, Ajk = get(i, k), blk(j, k)
                prod = _matmul(Pik, [list(col) for col in zip(*Ajk)])
                R = [[x + y for x, y in zip(r1, r2)] for r1, r2 in zip(R, prod)]
            P[(i, j)] = _lyapunov_block_mp(blk(i, i), R) if i == j else _sylvester_mp(blk(i, i), blk(j, j), R)
    n = len(A)
    full = [[None] * n for _ in range(n)]
    for i in range(len(sizes)):
        for j in range(len(sizes)):
            block = get(i, j)
            for a, r in enumerate(sl[i]):
                for b, c in enumerate(sl[j]):
                    full[r][c] = block[a][b]
    return full


def mean_squares_mpmath(model, p, S0=1.0, dps=30):
    """Every response's ``2 pi S0 C P C^T`` (dict of ``mpmath.mpf``), the
    Lyapunov equation solved in mpmath at ``dps`` digits (inputs converted
    exactly from float); ``mpmath.inf`` for a response with a direct
    feed-through.  The car's Gramian is solved once; a weighted response
    extends it block by block with the four Wk sections (the diagonal blocks of
    the augmented ``A``)."""
    _check_hurwitz_exactly(model, p, dps)
    out = {}
    with mpmath.workdps(dps):
        q = {k: mpmath.mpf(float(p[k])) for k in PARAMETERS[model]}
        A, B, rows = _car_system(model, q)
        car = _lyapunov_mp(A, B, [len(A)])
        for name, spec in RESPONSES[model].items():
            if spec[0] == "weighted":
                Aw, Bw, C, D, sizes = _blocks(model, q, name)
                P = _lyapunov_mp(Aw, Bw, sizes, known={(0, 0): car}) if D == 0 else None
            else:
                C, D = rows[name]
                P = car
            if D != 0:
                out[name] = mpmath.inf
                continue
            n = len(C)
            quad_form = mpmath.fsum(C[i] * C[j] * P[i][j] for i in range(n) for j in range(n) if C[i] and C[j])
            out[name] = mpmath.mpf(float(S0)) * 2 * mpmath.pi * quad_form
    return out


@functools.lru_cache(maxsize=4096)
def _car_gramian(model, point, dps):
    """The car's Gramian at ``point`` (``(name, float)`` pairs), once per point and
    precision: every response of a car, weighted or not, shares it."""
    with mpmath.workdps(dps):
        A, B, _ = _car_system(model, {k: mpmath.mpf(v) for k, v in point})
        return _lyapunov_mp(A, B, [len(A)])


def mean_square_mpmath(model, name, p, S0=1.0, dps=30):
    """One response of :func:`mean_squares_mpmath`."""
    _check_hurwitz_exactly(model, p, dps)
    with mpmath.workdps(dps):
        q = {k: mpmath.mpf(float(p[k])) for k in PARAMETERS[model]}
        A, B, C, D, sizes = _blocks(model, q, name)
        if D != 0:
            return mpmath.inf
        car = _car_gramian(model, tuple((k, float(p[k])) for k in PARAMETERS[model]), dps)
        P = car if len(sizes) == 1 else _lyapunov_mp(A, B, sizes, known={(0, 0): car})
        n = len(A)
        quad_form = mpmath.fsum(C[i] * C[j] * P[i][j] for i in range(n) for j in range(n) if C[i] and C[j])
        return mpmath.mpf(float(S0)) * 2 * mpmath.pi * quad_form


# ----------------------------------------------------------------------------
# Optimal passive damping
# ----------------------------------------------------------------------------
def passive_index(model, name, p, cs):
    """``J = E[y^2] / S0`` of the passive car ``coff = con = cs`` (refined
    Lyapunov solve, see :func:`mean_square_lyapunov`)."""
    q = dict(p, coff=float(cs), con=float(cs), alpha=0.5)
    return mean_square_lyapunov(model, name, q, refine=True)


def optimal_passive_damping(model, name, p, low=1.0, high=1e6, per_decade=10):
    """The ``cs`` in ``[low, high]`` minimising :func:`passive_index`: a scan of
    ``per_decade`` points per decade, then ``scipy.optimize.minimize_scalar``
    (bounded, in ``t = ln(cs/c)`` about the best scan point ``c``, ``xatol``
    1e-10) between its neighbours; ``inf`` where the scan's minimum is the top
    end (the index still decreases there)."""
    grid = np.geomspace(low, high, int(round(per_decade * np.log10(high / low))) + 1)
    values = [passive_index(model, name, p, c) for c in grid]
    best = int(np.argmin(values))
    if best == len(grid) - 1:
        return math.inf
    step = float(np.log(grid[1] / grid[0]))
    centre = float(grid[best])
    result = scipy.optimize.minimize_scalar(
        lambda t: passive_index(model, name, p, centre * math.exp(t)),
        bounds=(-step, step), method="bounded", options=dict(xatol=1e-10))
    return centre * math.exp(result.x)
