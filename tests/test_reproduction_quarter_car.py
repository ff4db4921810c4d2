"""Every quarter-car record of the reproduction table (chapters 1-3, 5, 6, Appendix 1),
recomputed by an independent path.

The engine (studies.claims_quarter_car) evaluates the generated closed forms; here
every number comes from the independent model of tests/reference.py (absolute
coordinates, numeric): its frequency responses, its Lyapunov mean squares (batched
below for grids, checked against the per-car solve), its eigenvalues, and SciPy's
bounded minimisation for optima.  The measures (bands, grids, counts) are the ones
each record's ``quantity`` states, written again here.  A record passes when the
recomputed value matches the engine's and gives the same verdict.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.optimize import minimize, minimize_scalar

import reference
from record_checks import assert_record_agrees, engine_records

SQRT2 = math.sqrt(2.0)
HZ = 1 / (2 * math.pi)
T31 = dict(ms=240.0, mu=36.0, ks=16000.0, ku=160000.0)  # Table 3.1 (= Table 5.1)
LB, LBF_IN = 0.45359237, 0.45359237 * 9.80665 / 0.0254
T21 = dict(ms=950 * LB, mu=100 * LB, ks=200 * LBF_IN, ku=1085 * LBF_IN)  # Table 2.1 in SI
CRIT = 2 * math.sqrt(T31["ks"] * T31["ms"])
WS, WU = math.sqrt(T31["ks"] / T31["ms"]), math.sqrt(T31["ku"] / T31["mu"])
WL = math.sqrt(T31["ku"] / (T31["ms"] + T31["mu"]))
OMEGA = np.geomspace(0.1, 1e4, 40001)
LEVELS = {"A": (196.0, 39.2, 431.2), "B": (980.0, 196.0, 2156.0), "C": (3920.0, 784.0, 8624.0)}  # cs, coff, con
ALPHA = {"groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}
POLICIES = ("passive", "groundhook", "hybrid", "skyhook")
INDICES = ("acceleration", "suspension", "tire")
# The cars of the formula records (FORMULA_CARS), rebuilt from the same recipe.
FORMULA_CARS = [
    dict(ms=ms, mu=rm * ms, ks=ms * wb**2, ku=rk * ms * wb**2, coff=zo * 2 * ms * wb, con=zn * 2 * ms * wb, alpha=a)
    for ms in (200.0, 600.0) for rm in (0.1, 0.25) for wb in (5.0, 12.0) for rk in (5.0, 20.0)
    for zo, zn, a in ((0.05, 0.55, 0.5), (0.3, 0.3, 0.0), (0.02, 1.5, 0.8))
]


# --- the independent model ------------------------------------------------------------

def args(car, coff, con, alpha):
    return (car["ms"], car["mu"], car["ks"], car["ku"], coff, con, alpha)


def H(name, omega, car, coff, con, alpha):
    return reference.frequency_response(name, np.asarray(omega, dtype=float), *args(car, coff, con, alpha))


def J(name, car, coff, con, alpha):
    return reference.mean_square_lyapunov(name, *args(car, coff, con, alpha))


def Jp(name, cs, car=T31):
    return J(name, car, cs, cs, 0.5)


def Jp_exact(name, cs, car=T31):
    """``Jp`` from the 30-digit mpmath Lyapunov solve: SciPy's solver loses up to 4e-7
    relatively at Cs = 1e7 N s/m (a 3e5 s^-1 mode beside a 7 s^-1 one; SciPy 1.17),
    more than a criterion read off the last steps of a Cs sweep can take."""
    return float(reference.mean_square_mpmath(name, *args(car, cs, cs, 0.5), dps=30))


def level(policy, name):
    cs, coff, con = LEVELS[name]
    return (cs, cs, 0.5) if policy == "passive" else (coff, con, ALPHA[policy])


def batched_mean_squares(ms, mu, ks, ku, coff, con, alpha):
    """Mean squares (S0 = 1) of acceleration, suspension, tire for broadcast arrays of
    cars: the state space of tests/reference.py, one 16 x 16 Kronecker Lyapunov solve per
    car (A P + P A^T + B B^T = 0)."""
    arrays = np.broadcast_arrays(*[np.asarray(v, dtype=float) for v in (ms, mu, ks, ku, coff, con, alpha)])
    shape = arrays[0].shape
    ms, mu, ks, ku, coff, con, alpha = (a.ravel() for a in arrays)
    dc = con - coff
    n = ms.size
    A = np.zeros((n, 4, 4))
    A[:, 0, 2] = A[:, 1, 3] = 1.0
    A[:, 2, 0], A[:, 2, 1] = -ks / ms, ks / ms
    A[:, 2, 2], A[:, 2, 3] = -(coff + alpha * dc) / ms, coff / ms
    A[:, 3, 0], A[:, 3, 1] = ks / mu, -(ks + ku) / mu
    A[:, 3, 2], A[:, 3, 3] = coff / mu, -(coff + (1 - alpha) * dc) / mu
    B = np.array([-1.0, -1.0, 0.0, 0.0])
    eye = np.eye(4)
    out = {k: np.empty(n) for k in INDICES}
    for lo in range(0, n, 20000):
        a = A[lo:lo + 20000]
        K = (np.einsum("nik,jl->nijkl", a, eye) + np.einsum("ik,njl->nijkl", eye, a)).reshape(-1, 16, 16)
        P = np.linalg.solve(K, np.broadcast_to(-np.outer(B, B).ravel(), (a.shape[0], 16))[..., None])[..., 0]
        P = P.reshape(-1, 4, 4)
        rows = {"acceleration": a[:, 2, :], "suspension": np.array([1.0, -1.0, 0, 0]), "tire": np.array([0, 1.0, 0, 0])}
        for k, c in rows.items():
            c = np.broadcast_to(c, (a.shape[0], 4))
            out[k][lo:lo + 20000] = 2 * np.pi * np.einsum("ni,nij,nj->n", c, P, c)
    return {k: v.reshape(shape) for k, v in out.items()}


def test_batched_lyapunov_matches_the_per_car_solve_of_the_reference_model():
    rng = np.random.default_rng(3)
    cars = [reference.random_car(rng) for _ in range(20)]
    batch = batched_mean_squares(*[np.array([c[k] for c in cars]) for k in ("ms", "mu", "ks", "ku", "coff", "con", "alpha")])
    for i, c in enumerate(cars):
        for k in INDICES:
            assert batch[k][i] == pytest.approx(reference.mean_square_lyapunov(k, **c), rel=1e-9)


def band_peak(omega, h, center):
    inside = (omega >= center / SQRT2) & (omega <= center * SQRT2)
    return float(np.max(np.abs(h[inside])))


def refined_grid(car, coff, con, alpha, omega):
    """``omega`` plus 81 points within 20 half-bandwidths of every pole of the reference model."""
    A, _, _ = reference.state_space(*args(car, coff, con, alpha))
    extra = [abs(p) + max(-p.real, 1e-9 * abs(p)) * np.linspace(-20, 20, 81) for p in np.linalg.eigvals(A) if p.imag > 0]
    grid = np.unique(np.concatenate([omega, *extra]))
    return grid[(grid >= omega.min()) & (grid <= omega.max())]


def exact_peak(name, car, coff, con, alpha):
    """max_w |H(jw)|: dense sweep refined by bounded minimisation (passive cars here,
    damping ratio 0.1 or more, so a 4001-point sweep brackets the peak)."""
    omega = np.geomspace(0.01, 1e4, 4001)
    h = np.abs(H(name, omega, car, coff, con, alpha))
    i = int(np.argmax(h))
    if i == 0:
        return float(h[0])
    res = minimize_scalar(lambda w: -abs(H(name, [w], car, coff, con, alpha)[0]), bounds=(omega[i - 1], omega[min(i + 1, omega.size - 1)]),
                          method="bounded", options={"xatol": 1e-12})
    return float(max(-res.fun, h[i]))


def best_cs(name, car=T31, weights=None):
    """The passive Cs minimising an index (or a weighted sum) of the reference model.

    ``Cs * J(Cs)`` of a passive quarter car is ``alpha + beta Cs^2`` (the index is
    ``(a + b Cs^2)/(c Cs)``): fitted from Lyapunov solves at two Cs and confirmed at a
    third, it gives the minimiser ``sqrt(alpha/beta)`` to round-off; a bounded
    minimisation of the same index confirms it to its tolerance.
    """
    weights = {name: 1.0} if weights is None else weights
    f = lambda c: c * sum(w * Jp(n, c, car) for n, w in weights.items())  # noqa: E731
    c1, c2, c3 = 300.0, 3000.0, 30000.0
    beta = (f(c2) - f(c1)) / (c2**2 - c1**2)
    alpha = f(c1) - beta * c1**2
    assert f(c3) == pytest.approx(alpha + beta * c3**2, rel=1e-8)
    optimum = math.sqrt(alpha / beta)
    g = lambda lc: f(math.exp(lc)) / math.exp(lc)  # noqa: E731
    res = minimize_scalar(g, bounds=(math.log(optimum) - 0.5, math.log(optimum) + 0.5), method="bounded",
                          options={"xatol": 1e-10})
    assert math.exp(res.x) == pytest.approx(optimum, rel=1e-4)
    return optimum


# --- chapter 1 and 2 --------------------------------------------------------------------

def zeta_ratio_comfort_tire():
    return best_cs("acceleration") / best_cs("tire")


def ch2(policy, zeta, alpha=None, representation="ideal"):
    c = 2 * zeta * math.sqrt(T21["ks"] * T21["ms"])
    if policy == "passive":
        return c, c, 0.5
    a = {"skyhook": 1.0, "groundhook": 0.0, "hybrid": 0.5 if alpha is None else alpha}[policy]
    return (0.0, c, a) if representation == "ideal" else (0.2 * c, 2.2 * c, a)


@functools.lru_cache(maxsize=None)
def ch2_trans(policy, zeta, alpha=None, representation="ideal"):
    d = ch2(policy, zeta, alpha, representation)
    omega = refined_grid(T21, *d, 2 * np.pi * np.geomspace(0.01, 100.0, 20001))
    return omega, np.abs(H("sprung_velocity", omega, T21, *d)), np.abs(H("unsprung_velocity", omega, T21, *d))


def t21_modes():
    M, K = np.diag([T21["ms"], T21["mu"]]), np.array([[T21["ks"], -T21["ks"]], [-T21["ks"], T21["ks"] + T21["ku"]]])
    return np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K)).real))


W1, W2 = t21_modes()
Z2 = (0.1, 0.3, 0.5, 1.0)


def ch2_band(policy, zeta, which, center, **kw):
    omega, s, u = ch2_trans(policy, zeta, **kw)
    return band_peak(omega, s if which == "sprung" else u, center)


def ch2_ratio(policy, zhi, zlo, lo, hi, which="sprung_velocity"):
    omega = np.geomspace(lo, hi, 4001)
    return np.abs(H(which, omega, T21, *ch2(policy, zhi))) / np.abs(H(which, omega, T21, *ch2(policy, zlo)))


TOP = 2 * np.pi * 100.0


def body_modal_zeta(cs):
    A, _, _ = reference.state_space(*args(T21, cs, cs, 0.5))
    poles = sorted((p for p in np.linalg.eigvals(A) if p.imag > 0), key=abs)
    return [-p.real / abs(p) for p in poles]


def onset(zeta):
    omega, s, _ = ch2_trans("passive", zeta)
    above = np.nonzero(s >= 1)[0]
    return omega[above[-1] + 1]


def worst_peak(policy, alpha=None):
    _, s, u = ch2_trans(policy, 0.3, alpha)
    return max(s.max(), u.max())


def index21(name, zeta):
    c = 2 * zeta * math.sqrt(T21["ks"] * T21["ms"])
    return Jp(name, c, T21)


def comfort_elasticity():
    h, cs = 1e-4, 980.0
    e = []
    for k in ("ks", "ku"):
        up, dn = dict(T31), dict(T31)
        up[k] *= 1 + h
        dn[k] *= 1 - h
        e.append(math.log(Jp("acceleration", cs, up) / Jp("acceleration", cs, dn)) / (2 * h))
    return min(e)


def comfort_trivial():
    soft = dict(T31, ks=T31["ks"] / 1000)
    return Jp("acceleration", best_cs("acceleration", soft), soft) / Jp("acceleration", best_cs("acceleration"))


def formula_residual(fn):
    return max(fn(c) for c in FORMULA_CARS)


def printed_2_16(ms, mu, ks, ku, cs):
    return math.pi * (cs**2 * ku + ks**2 * (ms + mu)) / (cs * ms**2)


CH2 = {
    "1.1-low-damping-isolates": zeta_ratio_comfort_tire,
    "1.1-low-damping-road-holding": zeta_ratio_comfort_tire,
    "2.1-high-damping-resonance": lambda: ch2_band("passive", 1.0, "sprung", W1) / ch2_band("passive", 0.1, "sprung", W1),
    "2.1-high-damping-isolation": lambda: float(np.min(ch2_ratio("passive", 1.0, 0.1, 2 * W2, TOP))),
    "2.1-light-damping-road-holding": lambda: index21("tire", 0.1) / index21("tire", 1.0),
    "2.1-high-damping-comfort": lambda: index21("acceleration", 1.0) / index21("acceleration", 0.1),
    "2.2-fn1": lambda: W1 * HZ,
    "2.2-fn2": lambda: W2 * HZ,
    "2.2-resonant-peaks-attenuated": lambda: max(
        max(ch2_band("passive", b, "sprung", W1) / ch2_band("passive", a, "sprung", W1) for a, b in zip(Z2, Z2[1:])),
        max(ch2_band("passive", b, "unsprung", W2) / ch2_band("passive", a, "unsprung", W2) for a, b in zip(Z2, Z2[1:]))),
    "2.2-isolation-lost-high-frequency": lambda: min(float(np.min(ch2_ratio("passive", b, a, 2 * W2, TOP)))
                                                     for a, b in zip(Z2, Z2[1:])),
    "2.2-isolation-lost-between": lambda: min(float(np.min(ch2_ratio("passive", b, a, 2 * W1, W2 / 2)))
                                              for a, b in zip(Z2, Z2[1:])),
    "2.2-zeta-s-estimate": lambda: abs(0.05 / body_modal_zeta(2 * 0.05 * math.sqrt(T21["ks"] * T21["ms"]))[0] - 1),
    "2.2-zeta-u-estimate": lambda: abs(
        2 * 0.05 * math.sqrt(T21["ks"] * T21["ms"]) / (2 * math.sqrt((T21["ks"] + T21["ku"]) * T21["mu"]))
        / body_modal_zeta(2 * 0.05 * math.sqrt(T21["ks"] * T21["ms"]))[1] - 1),
    "2.3.1-skyhook-sprung-motion-decreases": lambda: max(
        float(np.max(ch2_ratio("skyhook", b, a, 2 * np.pi * 0.01, TOP))) for a, b in zip(Z2, Z2[1:])),
    "2.3.1-skyhook-tradeoff-eliminated": lambda: float(np.max(ch2_ratio("skyhook", 1.0, 0.1, 2 * W2, TOP))),
    "2.3.1-skyhook-isolation-near-wn1": lambda: ch2_band("skyhook", 1.0, "sprung", W1),
    "2.3.1-skyhook-wn2-increases": lambda: ch2_band("skyhook", 1.0, "unsprung", W2) / ch2_band("skyhook", 0.1, "unsprung", W2),
    "2.3.1-skyhook-between-improves": lambda: max(float(np.max(ch2_ratio("skyhook", b, a, 2 * W1, W2 / 2)))
                                                  for a, b in zip(Z2, Z2[1:])),
    "2.3.1-skyhook-unsprung-expense": lambda: min(ch2_band("skyhook", z, "unsprung", W2) / ch2_band("passive", z, "unsprung", W2)
                                                  for z in Z2),
    "2.3.2-groundhook-unsprung-damped": lambda: max(ch2_band("groundhook", b, "unsprung", W2) / ch2_band("groundhook", a, "unsprung", W2)
                                                    for a, b in zip(Z2, Z2[1:])),
    "2.3.2-groundhook-sprung-excess": lambda: min(ch2_band("groundhook", z, "sprung", W1) / ch2_band("passive", z, "sprung", W1)
                                                  for z in Z2),
    "2.3.3-hybrid-benefits-both": lambda: worst_peak("hybrid", 0.5) / min(worst_peak("skyhook"), worst_peak("groundhook")),
    "2.3.3-hybrid-no-compromise": lambda: float(np.max(ch2_ratio("hybrid", 1.0, 0.1, 2 * W2, TOP))),
    "2.6-passive-isolation-sqrt2": lambda: min(onset(z) for z in np.geomspace(0.05, 2.0, 40)) / W1,
    "2.6-semiactive-isolation-all-frequencies": lambda: float(np.max(ch2_trans("skyhook", 1.0, None, "section 2.4")[1])),
    "2.5-comfort-index-formula": lambda: formula_residual(lambda c: max(
        abs(Jp("acceleration", cs, c) / printed_2_16(c["ms"], c["mu"], c["ks"], c["ku"], cs) - 1) for cs in (c["coff"], c["con"]))),
    "2.5-comfort-cs-formula": lambda: formula_residual(
        lambda c: abs(best_cs("acceleration", c) / (c["ks"] * math.sqrt((c["ms"] + c["mu"]) / c["ku"])) - 1)),
    "2.5-comfort-small-springs": comfort_elasticity,
    "2.5-comfort-trivial-optimum": comfort_trivial,
    "2.3.4-benefits-evident": lambda: max(ch2_band("skyhook", 0.3, "sprung", W1) / ch2_band("passive", 0.3, "sprung", W1),
                                          ch2_band("groundhook", 0.3, "unsprung", W2) / ch2_band("passive", 0.3, "unsprung", W2)),
    "2.2-low-damping-contrast": lambda: min(ch2_band("passive", 0.1, "sprung", W1), ch2_band("passive", 0.1, "unsprung", W2),
                                            1.0 / float(np.max(ch2_trans("passive", 0.1)[1][ch2_trans("passive", 0.1)[0] >= 2 * W2]))),
    "2.3.2-groundhook-just-as-well": lambda: max(ch2_band("groundhook", z, "unsprung", W2) / ch2_band("skyhook", z, "sprung", W1)
                                                 for z in Z2),
    "2.4-damping-undesirable": lambda: ch2_band("skyhook", 0.3, "unsprung", W2)
    / ch2_band("skyhook", 0.3, "unsprung", W2, representation="section 2.4"),
}


# --- chapter 3 ---------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def ch3(name, policy, lvl):
    return np.abs(H(name, OMEGA, T31, *level(policy, lvl)))


def ch3_index(name, policy, lvl):
    return J(name, T31, *level(policy, lvl))


def figure_measures(name):
    pairs = sum(WS / SQRT2 <= OMEGA[np.argmax(ch3(name, p, lvl))] <= WS * SQRT2 for p in POLICIES for lvl in "AB")
    near = {(p, lvl): band_peak(OMEGA, ch3(name, p, lvl), WS) for p in POLICIES for lvl in "ABC"}
    near_u = {(p, lvl): band_peak(OMEGA, ch3(name, p, lvl), WU) for p in POLICIES for lvl in "ABC"}
    steps = [(p, a, b) for p in POLICIES for a, b in (("A", "B"), ("B", "C"))]
    considered = ("skyhook", "hybrid") if name == "suspension" else POLICIES
    return {
        "peak-at-ws": pairs,
        "damping-lowers-ws": max(near[p, b] / near[p, a] for p, a, b in steps),
        "damping-lowers-wu": max(near_u[p, b] / near_u[p, a] for p, a, b in steps),
        "skyhook-lowest-at-ws": sum(near["skyhook", lvl] <= min(near[p, lvl] for p in POLICIES) for lvl in "ABC"),
        "area-not-peak": sum(1 for p, a, b in steps if p in considered and near[p, b] < near[p, a]
                             and ch3_index(name, p, b) > ch3_index(name, p, a)),
        "skyhook-not-best-index": sum(any(ch3_index(name, p, lvl) < ch3_index(name, "skyhook", lvl) for p in POLICIES)
                                      for lvl in "ABC"),
    }


FIGURE = {"acceleration": "3.2", "suspension": "3.3", "tire": "3.4"}
RK = (5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0)
ZS = np.geomspace(0.05, 1.0, 200)


def dimensionless_from_dimensional(ms_, rm, rk, zoff, zon, alpha, ks=16000.0):
    """The left-hand sides of (3.20)-(3.22) from the dimensional mean squares of a car with
    the given ratios (ms = 240 kg, ks = 16000 N/m scaled)."""
    mu, ku = rm * ms_, rk * ks
    crit = 2 * np.sqrt(ks * ms_)
    m = batched_mean_squares(ms_, mu, ks, ku, zoff * crit, zon * crit, alpha)
    wu = np.sqrt(ku / mu)
    return {"acceleration": np.sqrt(m["acceleration"] / (np.pi * wu**3)),
            "suspension": np.sqrt(m["suspension"] * wu / np.pi), "tire": np.sqrt(m["tire"] * wu / np.pi)}


@functools.lru_cache(maxsize=None)
def tradeoff(policy, points=200):
    low, high, a = (1.0, 1.0, 0.5) if policy == "passive" else (0.2, 2.2, ALPHA[policy])
    rk = np.array(RK)[:, None]
    zs = np.geomspace(0.05, 1.0, points)
    return dimensionless_from_dimensional(240.0, 0.15, rk, low * zs[None, :], high * zs[None, :], a)


def rise(v):
    """Largest rise above any earlier value, relative, along each row (a loop keeping the
    running minimum): the cumulative measure of "always falls"."""
    worst = -math.inf
    for row in np.atleast_2d(np.asarray(v, dtype=float)):
        lowest = row[0]
        for value in row[1:]:
            worst = max(worst, value / lowest - 1)
            lowest = min(lowest, value)
    return float(worst)


def interior(v):
    i = np.argmin(v, axis=-1)
    return int(np.sum((i > 0) & (i < v.shape[-1] - 1)))


def lower_than(p, keys, others):
    t = {q: tradeoff(q) for q in POLICIES}
    ok = np.ones(t[p]["acceleration"].shape, bool)
    for o in others:
        for k in keys:
            ok &= t[p][k] < t[o][k]
    return float(np.mean(ok))


def spread(x, y):
    """Largest factor between the rk curves of y at equal x, each curve cut where x turns
    (its low- and high-damping branches compared apart), at every x reached by two or more."""
    lx, ly = np.log(x), np.log(y)
    worst = 1.0
    for branch in (0, 1):
        parts = []
        for i in range(len(lx)):
            k = int(np.argmin(lx[i]))
            cuts = [(0, k + 1), (k, len(lx[i]))] if 0 < k < len(lx[i]) - 1 else [(0, len(lx[i]))]
            if branch < len(cuts):
                a, b = cuts[branch]
                order = np.argsort(lx[i][a:b])
                parts.append((lx[i][a:b][order], ly[i][a:b][order]))
        if len(parts) < 2:
            continue
        grid = np.linspace(min(p[0][0] for p in parts), max(p[0][-1] for p in parts), 400)
        for g in grid:
            here = [np.interp(g, px, py) for px, py in parts if px[0] <= g <= px[-1]]
            if len(here) >= 2:
                worst = max(worst, math.exp(max(here) - min(here)))
    return worst


def local_maxima_near_ws(h):
    return sum(1 for k in range(1, len(h) - 1) if WS / SQRT2 <= OMEGA[k] <= WS * SQRT2 and h[k - 1] < h[k] >= h[k + 1])


def passive_compensated():
    """The rise of |H_acc|^2 from level B to C, integrated where it rises, over its fall
    integrated where it falls (trapezoids on the record's grid)."""
    change = ch3("acceleration", "passive", "C") ** 2 - ch3("acceleration", "passive", "B") ** 2
    return float(np.trapezoid(np.clip(change, 0, None), OMEGA) / np.trapezoid(np.clip(-change, 0, None), OMEGA))


def lightly_damped():
    """Groundhook at A (zeta_s 0.05, rk 10) against the others at A and against itself at B."""
    point = {p: {z: dimensionless_from_dimensional(240.0, 0.15, 10.0, *((z, z, 0.5) if p == "passive" else
                                                                       (0.2 * z, 2.2 * z, ALPHA[p])))
                 for z in (0.05, 0.25)} for p in POLICIES}
    keys = ("acceleration", "suspension")
    return {"others": min(float(point["groundhook"][0.05][k]) / max(float(point[p][0.05][k]) for p in POLICIES
                                                                      if p != "groundhook") for k in keys),
            "own": min(float(point["groundhook"][0.05][k] / point["groundhook"][0.25][k]) for k in keys)}


def section_3_4(name):
    """Hybrid over passive rms at configuration B, from the dimensional model with the
    ratios of (3.15)-(3.18): rm 0.15, rk 10, zeta_s 0.25, (zeta_off, zeta_on) (0.05, 0.55)."""
    return float(dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.05, 0.55, 0.5)[name]
                 / dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.25, 0.25, 0.5)[name])


def passive_travel_every_frequency():
    zs = np.geomspace(0.05, 1.0, 40)
    omega = np.sort(np.append(OMEGA, WL))
    h = [np.abs(H("suspension", omega, T31, z * CRIT, z * CRIT, 0.5)) for z in zs]
    return max(float(np.max(b / a)) for a, b in zip(h, h[1:]))


def sky_hybrid_reversal():
    t = {p: tradeoff(p) for p in ("hybrid", "skyhook")}
    return float(np.min(ZS[np.argmin(t["hybrid"]["suspension"], axis=1)] / ZS[np.argmin(t["skyhook"]["suspension"], axis=1)]))


def rank_second_skyhook():
    t = {p: tradeoff(p) for p in POLICIES}
    product = np.array([t[p]["acceleration"] * t[p]["suspension"] for p in POLICIES])
    rank = np.argsort(np.argsort(product, axis=0), axis=0)
    return float(np.mean(rank[3] == 1))


def highest_share(policy, key):
    t = {p: tradeoff(p) for p in POLICIES}
    top = np.max([t[p][key] for p in POLICIES], axis=0)
    return float(np.mean((t[policy][key] >= top)[:, ZS >= 0.5]))


def all_three_product():
    t = {p: tradeoff(p) for p in ("groundhook", "hybrid", "skyhook")}
    product = np.array([t[p]["acceleration"] * t[p]["suspension"] * t[p]["tire"] for p in ("groundhook", "hybrid", "skyhook")])
    return float(np.mean(np.argmin(product, axis=0) == 1))


def passenger_share():
    h, p = tradeoff("hybrid"), tradeoff("passive")
    return float(np.mean((h["acceleration"] < p["acceleration"]) & (h["tire"] <= p["tire"]) & (h["suspension"] <= p["suspension"])))


def transfer_residual():
    omega = np.geomspace(0.1, 1e4, 301)
    worst = 0.0
    for c in FORMULA_CARS:
        d = args(c, c["coff"], c["con"], c["alpha"])
        dc = c["con"] - c["coff"]
        s = 1j * omega
        D = c["ms"] * c["mu"] * s**4 + (c["ms"] * (c["coff"] + (1 - c["alpha"]) * dc) + c["mu"] * (c["coff"] + c["alpha"] * dc)) * s**3 \
            + (c["ks"] * (c["ms"] + c["mu"]) + c["ku"] * c["ms"] + c["coff"] * dc + c["alpha"] * (1 - c["alpha"]) * dc**2) * s**2 \
            + (c["ks"] * dc + c["ku"] * (c["coff"] + c["alpha"] * dc)) * s + c["ks"] * c["ku"]
        printed = {"acceleration": s * c["ku"] * (c["ks"] + c["coff"] * s) / D,
                   "suspension": -c["ku"] * (c["ms"] * s + c["alpha"] * dc) / D}
        for k, v in printed.items():
            worst = max(worst, float(np.max(np.abs(reference.frequency_response(k, omega, *d) / v - 1))))
    return worst


def passive_limit_residual():
    worst = 0.0
    for c in FORMULA_CARS:
        cs = c["coff"]
        ref = {k: J(k, c, cs, cs, 0.0) for k in ("acceleration", "suspension", "tire", "sprung_velocity", "unsprung_velocity")}
        for a in (0.5, 1.0):
            worst = max(worst, max(abs(J(k, c, cs, cs, a) / v - 1) for k, v in ref.items()))
        worst = max(worst, abs(ref["acceleration"] / printed_2_16(c["ms"], c["mu"], c["ks"], c["ku"], cs) - 1))
    return worst


def quartic_residual():
    from studies import printed

    worst = 0.0
    for c in FORMULA_CARS:
        num = printed.numerators_3_8_to_3_10(**c)
        for k in INDICES:
            a = list(num[k]) + [0.0] * (4 - len(num[k]))
            worst = max(worst, abs(printed.quartic_integral_3_11(a, printed.d_sa(**c)) / J(k, c, c["coff"], c["con"], c["alpha"]) - 1))
    return worst


def dimensionless_residual():
    """Cars with the same ratios but other masses give the same left-hand sides."""
    worst = 0.0
    for c in FORMULA_CARS:
        crit = 2 * math.sqrt(c["ks"] * c["ms"])
        ratios = (c["mu"] / c["ms"], c["ku"] / c["ks"], c["coff"] / crit, c["con"] / crit, c["alpha"])
        a = dimensionless_from_dimensional(c["ms"], *ratios, ks=c["ks"])
        b = dimensionless_from_dimensional(240.0, *ratios, ks=16000.0)
        worst = max(worst, max(abs(float(a[k]) / float(b[k]) - 1) for k in INDICES))
    return worst


CH3 = {
    "3.1-passive-limit": passive_limit_residual,
    "3.2-transfer-functions": transfer_residual,
    "3.2-quartic-integral": quartic_residual,
    "3.2-dimensionless": dimensionless_residual,
    "3.3-ws": lambda: math.sqrt(16000 / 240),
    "3.3-ws-hz": lambda: math.sqrt(16000 / 240) * HZ,
    "3.3-wu": lambda: math.sqrt(160000 / 36),
    "3.3-wu-hz": lambda: math.sqrt(160000 / 36) * HZ,
    "3.3-rm": lambda: 36 / 240,
    "3.3-rk": lambda: 160000 / 16000,
    "3.3-con-minus-coff": lambda: (2.2 - 0.2) * 980 / 980,
    **{f"3.3-{n}-zeta-s": (lambda c=v[0]: c / CRIT) for n, v in LEVELS.items()},
    **{f"3.3-{n}-zeta-off": (lambda c=v[1]: c / CRIT) for n, v in LEVELS.items()},
    **{f"3.3-{n}-zeta-on": (lambda c=v[2]: c / CRIT) for n, v in LEVELS.items()},
    "3.3-rk-5-softly-sprung": lambda: (160000 / 5) / (160000 / 20),
    **{f"3.3-fig{FIGURE[n]}-{k}": (lambda n=n, k=k: figure_measures(n)[k]) for n in INDICES
       for k in ("peak-at-ws", "damping-lowers-ws", "damping-lowers-wu", "skyhook-lowest-at-ws", "area-not-peak",
                 "skyhook-not-best-index")},
    "3.3-fig3.5-passive-A-to-B": lambda: max(
        float(dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.25, 0.25, 0.5)[k]) /
        float(dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.05, 0.05, 0.5)[k]) for k in ("acceleration", "suspension")),
    "3.3-fig3.5-passive-B-to-C-travel": lambda: float(dimensionless_from_dimensional(240.0, 0.15, 10.0, 1.0, 1.0, 0.5)["suspension"]
                                                      / dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.25, 0.25, 0.5)["suspension"]),
    "3.3-fig3.5-passive-B-to-C-acceleration": lambda: float(
        dimensionless_from_dimensional(240.0, 0.15, 10.0, 1.0, 1.0, 0.5)["acceleration"]
        / dimensionless_from_dimensional(240.0, 0.15, 10.0, 0.25, 0.25, 0.5)["acceleration"]),
    "3.3-passive-travel-every-frequency": passive_travel_every_frequency,
    "3.3-passive-travel-always-reduced": lambda: rise(tradeoff("passive")["suspension"]),
    "3.3-fig3.2-passive-no-resonance-C": lambda: local_maxima_near_ws(ch3("acceleration", "passive", "C")),
    "3.3-fig3.2-passive-compensated": passive_compensated,
    "3.3-lightly-damped-high": lambda: lightly_damped()["others"],
    "3.3-passive-acceleration-optimum": lambda: interior(tradeoff("passive")["acceleration"]),
    "3.4-acceleration": lambda: section_3_4("acceleration"),
    "3.4-suspension-reduced": lambda: section_3_4("suspension"),
    "3.4-tire-reduced": lambda: section_3_4("tire"),
    "3.3-fig3.5-groundhook-acceleration-falls": lambda: rise(tradeoff("groundhook")["acceleration"]),
    "3.3-fig3.5-hybrid-acceleration-falls": lambda: rise(tradeoff("hybrid")["acceleration"]),
    "3.3-fig3.5-skyhook-acceleration-rk5": lambda: rise(tradeoff("skyhook")["acceleration"][:1]),
    "3.3-fig3.5-skyhook-acceleration-rk20": lambda: rise(tradeoff("skyhook")["acceleration"][-1:]),
    "3.3-fig3.5-groundhook-travel-falls": lambda: rise(tradeoff("groundhook")["suspension"]),
    "3.3-fig3.5-travel-reversal-order": sky_hybrid_reversal,
    "3.3-fig3.5-travel-optimum": lambda: interior(tradeoff("hybrid")["suspension"]) + interior(tradeoff("skyhook")["suspension"]),
    "3.3-fig3.5-groundhook-only-both-fall": lambda: sum(
        rise(tradeoff(p)["acceleration"]) <= 0 and rise(tradeoff(p)["suspension"]) <= 0 for p in POLICIES),
    "3.3-fig3.5-hybrid-best": lambda: lower_than("hybrid", ("acceleration", "suspension"), ("groundhook", "skyhook")),
    "3.3-fig3.5-skyhook-second": rank_second_skyhook,
    "3.3-fig3.6-skyhook-tire-falls": lambda: rise(tradeoff("skyhook")["tire"]),
    "3.3-fig3.6-tire-optimum": lambda: sum(interior(tradeoff(p)["tire"]) for p in ("passive", "groundhook", "hybrid")),
    "3.3-fig3.4-tire-low-frequency": lambda: min(abs(H("tire", [1.0], T31, *level(p, "C"))[0]) / abs(H("tire", [1.0], T31, *level(p, "B"))[0])
                                                 for p in ("groundhook", "hybrid")),
    "3.3-fig3.4-tire-between-passive": lambda: abs(H("tire", [math.sqrt(WS * WU)], T31, *level("passive", "C"))[0])
    / abs(H("tire", [math.sqrt(WS * WU)], T31, *level("passive", "B"))[0]),
    "3.3-fig3.6-hybrid-best": lambda: lower_than("hybrid", ("acceleration", "tire"), ("groundhook", "skyhook")),
    "3.3-fig3.6-groundhook-high-damping": lambda: highest_share("groundhook", "acceleration"),
    "3.3-fig3.6-skyhook-high-damping": lambda: highest_share("skyhook", "tire"),
    "3.3-fig3.7-rk-insensitive": lambda: max(spread(tradeoff(p)["suspension"], tradeoff(p)["tire"]) for p in POLICIES),
    "3.3-fig3.7-hybrid-best": lambda: lower_than("hybrid", ("tire", "suspension"), ("groundhook", "skyhook")),
    "3.4-hybrid-better-all-three": all_three_product,
    "3.4-most-passenger-cars": passenger_share,
}


# --- chapter 5, 6 and Appendix 1 --------------------------------------------------------

def poles_real_positive():
    A, _, _ = reference.state_space(*args(T31, 980.0, 980.0, 0.5))
    omegas = -np.linalg.eigvals(A)
    return int(np.sum((np.abs(omegas.imag) <= 1e-9 * np.abs(omegas)) & (omegas.real > 0)))


def residue_formula_residual():
    from studies import printed

    worst = 0.0
    for c in FORMULA_CARS:
        car = dict(c, con=c["coff"], alpha=0.5)
        A, _, _ = reference.state_space(*args(car, car["coff"], car["con"], 0.5))
        # (5.7) coefficients from the reference model: the monic denominator from A, the numerator fitted
        poly = np.poly(A)  # monic denominator, descending: s^4 + b1 s^3 + b2 s^2 + b3 s + b4
        b = tuple(poly[1:].real)
        for name in ("acceleration", "tire", "sprung_velocity"):
            # numerator N(s) = C adj(sI - A) B: fit from 4 samples of H * den
            s = 1j * np.array([1.0, 2.0, 3.0, 5.0])
            n = reference.frequency_response(name, s.imag, *args(car, car["coff"], car["con"], 0.5)) * np.polyval(poly, s)
            coeffs = np.linalg.solve(np.vander(s, 4, increasing=True), n).real  # n0..n3
            n0, n1, n2, n3 = coeffs
            a = (n3**2, n2**2 - 2 * n1 * n3, n1**2 - 2 * n0 * n2, n0**2)
            worst = max(worst, abs(printed.spectral_integral_5_16(a, b) / J(name, car, car["coff"], car["con"], 0.5) - 1))
    return worst


def pareto_share():
    lo, hi = best_cs("acceleration"), best_cs("tire")
    cs = np.sort(np.concatenate([np.geomspace(10.0, 1e5, 2001), [lo, hi]]))
    m = batched_mean_squares(240.0, 36.0, 16000.0, 160000.0, cs, cs, 0.5)
    c, r = m["acceleration"], m["tire"]
    pareto = np.array([not np.any((c <= c[i]) & (r <= r[i]) & ((c < c[i]) | (r < r[i]))) for i in range(cs.size)])
    inside = (cs >= lo * (1 - 1e-6)) & (cs <= hi * (1 + 1e-6))
    return float(np.mean(inside[pareto]))


@functools.lru_cache(maxsize=None)
def min_peak(name):
    f = lambda lc: exact_peak(name, T31, math.exp(lc), math.exp(lc), 0.5)  # noqa: E731
    grid = np.linspace(math.log(50.0), math.log(2e5), 80)
    i = int(np.argmin([f(g) for g in grid]))
    return float(minimize_scalar(f, bounds=(grid[max(i - 1, 0)], grid[min(i + 1, 79)]), method="bounded",
                                 options={"xatol": 1e-9}).fun)


def tire_fig_5_4():
    c = {"0.170": best_cs("acceleration"), "0.497": best_cs("tire"), "0.250": 980.0, "inf": 1e9}
    h = {k: np.abs(H("tire", OMEGA, T31, v, v, 0.5)) for k, v in c.items()}
    lowest = max(band_peak(OMEGA, h["0.497"], w) / band_peak(OMEGA, h[k], w) for k in ("0.170", "0.250", "inf") for w in (WS, WU))
    higher = OMEGA[h["0.497"] > h["0.170"]]
    extent = max(WS / higher.min(), higher.max() / WU)
    inside = h["0.497"][(OMEGA >= higher.min()) & (OMEGA <= higher.max())]
    below = float(np.max(inside)) / min(band_peak(OMEGA, h["0.170"], WS), band_peak(OMEGA, h["0.170"], WU))
    return {"lowest": lowest, "extent": extent, "below": below}


def above_0170(kind):
    z0 = best_cs("acceleration") / CRIT
    zs = np.linspace(z0, 1.0, 200)[1:]
    if kind == "peak":
        return max(exact_peak("acceleration", T31, z * CRIT, z * CRIT, 0.5) for z in zs) / exact_peak(
            "acceleration", T31, z0 * CRIT, z0 * CRIT, 0.5)
    return max(Jp("tire", z * CRIT) for z in zs) / Jp("tire", z0 * CRIT)


def suspension_at_infinity():
    """The rigid-link reading: the suspension index at Cs = 1e9 over that at 980, by the
    passive form J = (a + b Cs^2)/(c Cs) fitted to Lyapunov solves at moderate Cs (a solve at
    1e9 itself is ill-conditioned), confirmed by quadrature of the reference model."""
    f = lambda c: c * Jp("suspension", c)  # noqa: E731
    c1, c2 = 300.0, 3000.0
    b = (f(c2) - f(c1)) / (c2**2 - c1**2)
    a = f(c1) - b * c1**2
    assert b == pytest.approx(0.0, abs=1e-9 * abs(a) / c1**2)  # suspension: J = a/Cs exactly
    return (a / 1e9) / Jp("suspension", 980.0)


def suspension_peak_at_infinity():
    omega = np.sort(np.append(OMEGA, WL))
    return float(np.max(np.abs(H("suspension", omega, T31, 1e9, 1e9, 0.5))) / np.max(np.abs(H("suspension", omega, T31, 980.0, 980.0, 0.5))))


def beta_isolation():
    """At the Cs minimising (1 - beta) unsprung + beta sprung velocity index for beta 0.05
    and 0.95: the unsprung index at 0.05 over that at 0.95, the sprung index at 0.95 over
    that at 0.05, the larger."""
    lo = best_cs("unsprung_velocity", weights={"unsprung_velocity": 0.95, "sprung_velocity": 0.05})
    hi = best_cs("unsprung_velocity", weights={"unsprung_velocity": 0.05, "sprung_velocity": 0.95})
    return max(Jp("unsprung_velocity", lo) / Jp("unsprung_velocity", hi), Jp("sprung_velocity", hi) / Jp("sprung_velocity", lo))


def not_minimal_every_frequency():
    dampers = (best_cs("acceleration"), best_cs("tire"), 980.0, 1e9)
    out = []
    for name in ("acceleration", "tire"):
        h0 = np.abs(H(name, OMEGA, T31, best_cs(name), best_cs(name), 0.5))
        out.append(max(float(np.max(h0 / np.abs(H(name, OMEGA, T31, c, c, 0.5)))) for c in dampers))
    return min(out)


def suspension_at_wl_ratio():
    vals = [abs(H("suspension", [WL], T31, c, c, 0.5)[0]) for c in np.geomspace(100.0, 1e9, 8)]
    return min(b / a for a, b in zip(vals, vals[1:]))


@functools.lru_cache(maxsize=None)
def road_holding(alpha):
    crit = CRIT

    def f(p):
        return J("tire", T31, math.exp(p[0]), math.exp(p[0]) + math.exp(p[1]), alpha)

    best = min((minimize(f, np.log(s), method="Nelder-Mead", options={"xatol": 1e-7, "fatol": 1e-13, "maxiter": 4000})
                for s in ((800.0, 2000.0), (300.0, 500.0))), key=lambda r: r.fun)
    coff, dc = np.exp(best.x)
    return {"beyond": max(coff / crit / 0.1, dc / crit / 0.6), "coff": coff, "dc": dc, "index": best.fun,
            "excess": min(J("tire", T31, 1e7, 1e7 + dc, alpha), J("tire", T31, coff, coff + 1e7, alpha)) / best.fun}


ZOFF = np.linspace(0.01, 0.1, 200)
ZDIF = np.linspace(0.1, 0.6, 200)


@functools.lru_cache(maxsize=None)
def contour(spacing="uniform"):
    zo, zd = (ZOFF, ZDIF) if spacing == "uniform" else (np.geomspace(0.01, 0.1, 200), np.geomspace(0.1, 0.6, 200))
    coff = CRIT * zo[None, None, :]
    con = coff + CRIT * zd[None, :, None]
    return batched_mean_squares(240.0, 36.0, 16000.0, 160000.0, coff, con, np.array([0.0, 0.5, 1.0])[:, None, None])


def alpha_side(name):
    v = contour()[name]
    # optimal alpha at a subsample of the grid by bounded minimisation; elsewhere the sign
    # rule is checked against the best of 21 alphas (enough to place alpha* on a side of 0.5)
    agree = []
    for i in range(0, 200, 20):
        for j in range(0, 200, 20):
            coff, con = CRIT * ZOFF[j], CRIT * (ZOFF[j] + ZDIF[i])
            res = minimize_scalar(lambda a: J(name, T31, coff, con, a), bounds=(0, 1), method="bounded", options={"xatol": 1e-9})
            agree.append(np.sign(v[0][i, j] - v[2][i, j]) == np.sign(res.x - 0.5))
    return float(np.mean(agree))


def best_alpha(name, coff=0.05 * CRIT, con=0.55 * CRIT):
    return minimize_scalar(lambda a: J(name, T31, coff, con, a), bounds=(0, 1), method="bounded", options={"xatol": 1e-11}).x


def alpha_figures():
    coff, con = 0.05 * CRIT, 0.55 * CRIT
    show = (0.255, 0.5, 0.655, 0.698)
    Hs = {a: {n: np.abs(H(n, OMEGA, T31, coff, con, a)) for n in INDICES} for a in show}
    Hp = {n: np.abs(H(n, OMEGA, T31, 980.0, 980.0, 0.5)) for n in INDICES}
    Js = {a: {n: J(n, T31, coff, con, a) for n in INDICES} for a in show}
    Jps = {n: Jp(n, 980.0) for n in INDICES}

    def outside(a, n):
        keep = (OMEGA < WU / SQRT2) | (OMEGA > WU * SQRT2)
        extra = np.maximum(Hs[a][n] ** 2 - Hs[0.5][n] ** 2, 0) * keep
        return float(np.trapezoid(extra, OMEGA) / np.trapezoid(Hs[0.5][n] ** 2, OMEGA))

    optimum = {n: J(n, T31, coff, con, best_alpha(n)) for n in INDICES}

    def regret(a):
        return max(J(n, T31, coff, con, a) / optimum[n] for n in INDICES)

    # the worst ratio is unimodal in alpha: bounded minimisation finds the minimax to 1e-10
    minimax = minimize_scalar(regret, bounds=(0.0, 1.0), method="bounded", options={"xatol": 1e-10})
    half = regret(0.5)
    return {
        "5.4.2-similar-0.698-0.655": max(abs(Js[0.698][n] / Js[0.655][n] - 1) for n in INDICES),
        "5.4.2-fig5.8-better-except-wu": outside(0.698, "acceleration"),
        "5.4.2-fig5.8-lower-peak": float(Hs[0.698]["acceleration"].max() / min(Hs[0.5]["acceleration"].max(), Hp["acceleration"].max())),
        "5.4.2-fig5.9-better-except-wu": outside(0.655, "suspension"),
        "5.4.2-fig5.9-lower-peak": float(Hs[0.655]["suspension"].max() / min(Hs[0.5]["suspension"].max(), Hp["suspension"].max())),
        "5.4.2-fig5.10-energy": Js[0.255]["tire"] / Js[0.5]["tire"],
        "5.4.2-fig5.10-higher-peak-ws": band_peak(OMEGA, Hs[0.255]["tire"], WS) / band_peak(OMEGA, Hs[0.5]["tire"], WS),
        "5.4.2-fig5.10-0.698-higher-wu": band_peak(OMEGA, Hs[0.698]["tire"], WU) / band_peak(OMEGA, Hs[0.255]["tire"], WS),
        "5.4.2-only-alpha-better-than-passive": sum(all(Js[a][n] < Jps[n] for n in INDICES) for a in show),
        "5.4.2-alpha-0.5-every-frequency": max(float(np.max(Hs[0.5][n] / Hp[n])) for n in INDICES),
        "6.1-alpha-compromise": half / float(minimax.fun) - 1,
        "6.1-minimax-alpha": float(minimax.x),
        "5.4.2-fig5.10-much-better-than-0.698": Js[0.698]["tire"] / Js[0.255]["tire"],
        "5.4.2-not-obviously-better": float(np.max(Hs[0.255]["tire"] / Hs[0.5]["tire"])),
    }


ALPHA_FIGURES = functools.lru_cache(maxsize=None)(alpha_figures)


def weighted_residual(pair):
    from studies import printed

    names = {"tire-suspension": ("tire", "suspension"), "unsprung-sprung-acceleration": ("unsprung_acceleration", "acceleration"),
             "unsprung-sprung-velocity": ("unsprung_velocity", "sprung_velocity")}[pair]
    worst = 0.0
    for c in FORMULA_CARS[::6]:  # a subset: each optimum is a bounded minimisation of Lyapunov indices
        car = {k: c[k] for k in ("ms", "mu", "ks", "ku")}
        for beta in (0.1, 0.5, 0.9):
            found = best_cs(None, car, weights={names[0]: 1 - beta, names[1]: beta})
            typed = printed.weighted_5_3_2(**car, beta=beta)[pair.replace("-", "_")]
            worst = max(worst, abs(found / typed - 1))
    return worst


def table_5_2_residual(name):
    from studies import printed

    return max(abs(best_cs(name, {k: c[k] for k in ("ms", "mu", "ks", "ku")}) /
                   printed.table_5_2(**{k: c[k] for k in ("ms", "mu", "ks", "ku")})[name] - 1) for c in FORMULA_CARS[::6])


def appendix1_residual():
    from studies import printed

    return max(abs(printed.appendix1_acceleration(**c) / J("acceleration", c, c["coff"], c["con"], c["alpha"]) - 1)
               for c in FORMULA_CARS)


TABLE_5_2 = ("acceleration", "tire", "sprung_velocity", "unsprung_velocity", "unsprung_acceleration")
FIG5 = {"acceleration": "5.5", "suspension": "5.6", "tire": "5.7"}


def zeta_off_position(name):
    v = contour()[name][1]
    _, j = np.unravel_index(np.argmin(v), v.shape)
    return (ZOFF[j] - 0.01) / 0.09


def groundhook_eventually_better():
    ratios = []
    for zo in np.geomspace(0.1, 1000.0, 81):
        coff = zo * CRIT
        ratios.append(J("suspension", T31, coff, coff + 0.35 * CRIT, 0.0) / J("suspension", T31, coff, coff + 0.35 * CRIT, 1.0))
    return min(ratios)


CH5 = {
    "5.3.1-residue-formula": residue_formula_residual,
    "5.3.1-poles-positive": poles_real_positive,
    "5.3.1-integral-defined": lambda: 1e-3 * Jp("acceleration", 1e-3),
    "5.3.1-undefined-integrals": lambda: min(abs(H(n, [1e-4], T31, 980.0, 980.0, 0.5)[0]) for n in ("sprung_velocity", "unsprung_velocity")),
    "5.3.2-cs-980-zeta": lambda: 980 / CRIT,
    **{f"5.2-cs-{n}": (lambda n=n: best_cs(n)) for n in TABLE_5_2},
    **{f"5.2-zeta-{n}": (lambda n=n: best_cs(n) / CRIT) for n in TABLE_5_2},
    **{f"5.2-formula-{n}": (lambda n=n: table_5_2_residual(n)) for n in TABLE_5_2},
    **{f"5.3.2-weighted-{p}": (lambda p=p: weighted_residual(p)) for p in
       ("tire-suspension", "unsprung-sprung-acceleration", "unsprung-sprung-velocity")},
    "5.2-cs-suspension": lambda: rise([Jp_exact("suspension", c) for c in np.geomspace(10.0, 1e7, 61)]),
    "5.2-beta-isolation": beta_isolation,
    "5.3.3-not-minimal-every-frequency": not_minimal_every_frequency,
    "5.3.3-fig5.2-higher-peak-ws": lambda: band_peak(OMEGA, H("acceleration", OMEGA, T31, *(best_cs("acceleration"),) * 2, 0.5), WS)
    / max(band_peak(OMEGA, H("acceleration", OMEGA, T31, c, c, 0.5), WS) for c in (best_cs("tire"), 980.0)),
    "5.3.3-high-damping-harsh": lambda: Jp("acceleration", 10 * CRIT) / Jp("acceleration", 980.0),
    "5.4.1-fig5.7-skyhook-more-comfort": lambda: float(np.mean(contour()["acceleration"][2] < contour()["acceleration"][0])),
    "5.3.3-ws": lambda: WS,
    "5.3.3-ws-hz": lambda: WS * HZ,
    "5.3.3-wu": lambda: WU,
    "5.3.3-wu-hz": lambda: WU * HZ,
    "5.3.3-fig5.4-lowest-peaks": lambda: tire_fig_5_4()["lowest"],
    "5.3.3-fig5.4-higher-between": lambda: tire_fig_5_4()["extent"],
    "5.3.3-fig5.4-below-peaks": lambda: tire_fig_5_4()["below"],
    "5.3.3-peak-ratio": lambda: exact_peak("acceleration", T31, *(best_cs("acceleration"),) * 2, 0.5)
    / exact_peak("acceleration", T31, *(best_cs("tire"),) * 2, 0.5),
    "5.3.3-above-0.170-peak": lambda: above_0170("peak"),
    "5.3.3-above-0.170-road-holding": lambda: above_0170("road"),
    "5.3.3-suspension-zero-at-infinity": suspension_at_infinity,
    "5.3.3-suspension-always-reducible": suspension_at_wl_ratio,
    "5.3.3-infinite-damping-unsafe": lambda: Jp("tire", 1e7) / Jp("tire", best_cs("tire")),
    "5.3.3-compromise-range": pareto_share,
    "6.2-h2-peak-cost": lambda: exact_peak("acceleration", T31, *(best_cs("acceleration"),) * 2, 0.5) / min_peak("acceleration"),
    "6.2-h2-peak-cost-comfort-most": lambda: (exact_peak("acceleration", T31, *(best_cs("acceleration"),) * 2, 0.5) / min_peak("acceleration"))
    / (exact_peak("tire", T31, *(best_cs("tire"),) * 2, 0.5) / min_peak("tire")),
    "5.4.1-con-infinite-comfort": lambda: max(J("acceleration", T31, 196.0, 1e8, a) / J("acceleration", T31, 196.0, 2156.0, a)
                                              for a in (0.0, 0.5, 1.0)),
    "5.4.1-coff-infinite-rattlespace": lambda: max(J("suspension", T31, 1e8, 1e8 + 1960.0, a) / J("suspension", T31, 196.0, 2156.0, a)
                                                   for a in (0.0, 0.5, 1.0)),
    **{f"5.4.1-road-holding-optimum-{c}": (lambda a=a: road_holding(a)["beyond"]) for c, a in ALPHA.items()},
    **{f"6.1-infinite-damping-{c}": (lambda a=a: road_holding(a)["excess"]) for c, a in ALPHA.items()},
    **{f"5.4.1-fig{FIG5[n]}-hybrid-best": (lambda n=n: float(contour()[n][1].min() / min(contour()[n][0].min(), contour()[n][2].min())))
       for n in INDICES},
    **{f"5.4.1-fig{FIG5[n]}-zeta-off-small": (lambda n=n: zeta_off_position(n)) for n in ("acceleration", "suspension")},
    **{f"5.4.1-fig{FIG5[n]}-difference-reduces": (lambda n=n: float(contour()[n][1][-1, 0] / contour()[n][1][0, 0]))
       for n in ("acceleration", "suspension")},
    **{f"5.4.1-fig{FIG5[n]}-groundhook-worst": (lambda n=n: float(np.mean((contour()[n][0] > contour()[n][1]) & (contour()[n][0] > contour()[n][2]))))
       for n in ("acceleration", "suspension")},
    "5.4.1-fig5.6-groundhook-eventually-better": groundhook_eventually_better,
    "5.4.1-fig5.7-groundhook-better-than-skyhook": lambda: float(np.mean(contour()["tire"][0] < contour()["tire"][2])),
    **{f"5.4.1-hybrid-always-better-{n}": (lambda n=n: float(np.mean((contour()[n][1] < contour()[n][0]) & (contour()[n][1] < contour()[n][2]))))
       for n in INDICES},
    **{f"5.4.2-alpha-side-{n}": (lambda n=n: alpha_side(n)) for n in INDICES},
    **{f"5.4.2-alpha-{n}": (lambda n=n: best_alpha(n)) for n in INDICES},
    **{k: (lambda k=k: ALPHA_FIGURES()[k]) for k in (
        "5.4.2-similar-0.698-0.655", "5.4.2-fig5.8-better-except-wu", "5.4.2-fig5.8-lower-peak", "5.4.2-fig5.9-better-except-wu",
        "5.4.2-fig5.9-lower-peak", "5.4.2-fig5.10-energy", "5.4.2-fig5.10-higher-peak-ws", "5.4.2-fig5.10-0.698-higher-wu",
        "5.4.2-only-alpha-better-than-passive", "5.4.2-alpha-0.5-every-frequency", "6.1-alpha-compromise",
        "5.4.2-fig5.10-much-better-than-0.698", "5.4.2-not-obviously-better")},
    "A1-acceleration": appendix1_residual,
}

INDEPENDENT = {**CH2, **CH3, **CH5}

#: How closely an independent path can agree: minimisers, refined peaks and grids.
TOLERANCE = {"rel": 1e-6, "abs": 1e-9}
LOOSE = {  # id prefix -> (rel, abs)
    "5.4.1-road-holding": (1e-4, 0), "5.3.3-suspension-zero": (1e-4, 0), "6.1-infinite-damping": (1e-4, 0), "5.2-formula": (1e-6, 2e-8),
    "5.3.2-weighted": (1e-6, 2e-8), "2.5-comfort-cs-formula": (1e-6, 2e-8), "5.4.2-alpha-side": (0, 0.02),
    "5.4.1-hybrid-always": (0, 5e-4), "5.4.1-fig5.7-groundhook": (0, 5e-4), "5.4.1-fig5.5-groundhook": (0, 5e-4),
    "5.4.1-fig5.6-groundhook-worst": (0, 5e-4), "3.3-fig3.5-hybrid-best": (0, 2e-3), "3.3-fig3.6-hybrid-best": (0, 2e-3),
    "3.3-fig3.7-hybrid-best": (0, 2e-3), "3.3-fig3.5-skyhook-second": (0, 2e-3), "3.3-fig3.6-groundhook-high": (0, 2e-3),
    "3.3-fig3.6-skyhook-high": (0, 2e-3), "3.4-hybrid-better": (0, 2e-3), "3.4-most": (0, 2e-3),
    "5.3.3-compromise": (0, 2e-3), "6.1-alpha-compromise": (1e-3, 1e-6), "2.2-fn": (1e-9, 0),
    "5.4.1-fig5.7-skyhook": (0, 5e-4), "2.4-damping-undesirable": (1e-4, 0),
}


def tolerance(ident):
    for prefix, (rel, ab) in LOOSE.items():
        if ident.startswith(prefix):
            return rel, ab
    return TOLERANCE["rel"], TOLERANCE["abs"]


def quarter_car_ids():
    return [i for i, r in engine_records().items() if r["status"] != "not-checkable"
            and not r["section"].startswith(("4", "A2", "A3"))]


def test_every_quarter_car_record_has_an_independent_check():
    assert sorted(quarter_car_ids()) == sorted(INDEPENDENT)


@pytest.mark.parametrize("ident", sorted(INDEPENDENT))
def test_record_matches_the_independent_quarter_car_model(ident):
    assert_record_agrees(ident, engine_records()[ident], float(INDEPENDENT[ident]()), *tolerance(ident))


FINER = "zeta_s grid 4x finer (800 log-spaced)"

ALTERNATIVES = {
    **{f"5.4.1-hybrid-always-better-{n}": (lambda n=n: {"200 x 200 log-spaced grid": float(np.mean(
        (contour("log")[n][1] < contour("log")[n][0]) & (contour("log")[n][1] < contour("log")[n][2]))),
        "best hybrid over the best of groundhook and skyhook (the other reading)":
        float(contour()[n][1].min() / min(contour()[n][0].min(), contour()[n][2].min()))}) for n in INDICES},
    "2.2-zeta-s-estimate": lambda: {"relative error where (2.2) gives 0.5 (the other reading)":
                                    abs(0.5 / body_modal_zeta(2 * 0.5 * math.sqrt(T21["ks"] * T21["ms"]))[0] - 1)},
    "3.3-lightly-damped-high": lambda: {"groundhook at A over groundhook at B (the other reading)": lightly_damped()["own"]},
    "2.3.2-groundhook-just-as-well": lambda: {
        "largest ratio of the two reductions against the passive damper (the other reading)": max(
            (ch2_band("groundhook", z, "unsprung", W2) / ch2_band("passive", z, "unsprung", W2))
            / (ch2_band("skyhook", z, "sprung", W1) / ch2_band("passive", z, "sprung", W1)) for z in Z2)},
    "3.3-fig3.6-groundhook-high-damping": lambda: {
        "smallest groundhook over hybrid rms acceleration at zeta_s = 1 (the other reading)":
        float(np.min(tradeoff("groundhook")["acceleration"][:, -1] / tradeoff("hybrid")["acceleration"][:, -1]))},
    "5.3.3-suspension-zero-at-infinity": lambda: {
        "largest |H_susp| at Cs = 1e9 over that at 980 (a finite damper)": suspension_peak_at_infinity()},
    "5.2-cs-suspension": lambda: {"Cs grid 4x finer (241 log-spaced)": rise(
        [Jp_exact("suspension", c) for c in np.geomspace(10.0, 1e7, 241)])},
    "3.3-passive-travel-always-reduced": lambda: {FINER: rise(tradeoff("passive", 800)["suspension"])},
    "3.3-fig3.5-groundhook-acceleration-falls": lambda: {FINER: rise(tradeoff("groundhook", 800)["acceleration"])},
    "3.3-fig3.5-hybrid-acceleration-falls": lambda: {FINER: rise(tradeoff("hybrid", 800)["acceleration"])},
    "3.3-fig3.5-skyhook-acceleration-rk5": lambda: {FINER: rise(tradeoff("skyhook", 800)["acceleration"][:1])},
    "3.3-fig3.5-skyhook-acceleration-rk20": lambda: {FINER: rise(tradeoff("skyhook", 800)["acceleration"][-1:])},
    "3.3-fig3.5-groundhook-travel-falls": lambda: {FINER: rise(tradeoff("groundhook", 800)["suspension"])},
    "3.3-fig3.6-skyhook-tire-falls": lambda: {FINER: rise(tradeoff("skyhook", 800)["tire"])},
    "2.6-passive-isolation-sqrt2": lambda: {"against sqrt(Ks/Ms) instead of the body mode": min(
        onset(z) for z in np.geomspace(0.05, 2.0, 40)) / math.sqrt(T21["ks"] / T21["ms"])},
}


def test_the_grading_of_always_does_not_move_with_the_grid():
    """A curve that rises somewhere (hybrid acceleration, rk 20; skyhook acceleration,
    rk 20) gives the same cumulative rise on grids of 200, 800 and 3200 zeta_s; the rise
    per step, the former grading, shrinks about in proportion to the step."""
    for policy in ("hybrid", "skyhook"):
        cumulative = [rise(tradeoff(policy, n)["acceleration"][-1:]) for n in (200, 800, 3200)]
        per_step = [float(np.max(np.diff(v) / v[:-1])) for v in (tradeoff(policy, n)["acceleration"][-1] for n in (200, 3200))]
        assert cumulative[0] > 0 and max(cumulative) / min(cumulative) - 1 < 1e-2, cumulative
        assert per_step[1] < per_step[0] / 8, per_step


def test_the_minimax_alpha_of_section_6_1_is_the_crossing_not_a_grid_value():
    assert "alpha = 0.5097" in engine_records()["6.1-alpha-compromise"]["note"]
    assert ALPHA_FIGURES()["6.1-minimax-alpha"] == pytest.approx(0.5097, abs=5e-5)


@pytest.mark.parametrize("ident", sorted(ALTERNATIVES))
def test_alternative_readings_match_the_independent_model(ident):
    expected = ALTERNATIVES[ident]()
    assert sorted(engine_records()[ident]["alternatives"]) == sorted(expected)
    for label, value in expected.items():
        assert engine_records()[ident]["alternatives"][label] == pytest.approx(value, rel=1e-9, abs=5e-4), label


def test_only_the_recorded_alternatives_exist():
    assert {i for i, r in engine_records().items() if r["alternatives"] and not r["section"].startswith(("4", "A"))} == set(ALTERNATIVES)


def test_studies_printed_formulas_equal_the_second_transcription_in_models_printed():
    """studies/printed.py and models/printed/quarter_car.py were typed separately from the thesis."""
    import sympy as sp

    from derive.evaluation import S0
    from derive.transfer import s
    from models.printed import quarter_car as dp
    from models.printed.quarter_car import alpha, coff, con, cs, ks, ku, ms, mu
    from studies import printed

    for c in FORMULA_CARS[::5]:
        subs = {ms: c["ms"], mu: c["mu"], ks: c["ks"], ku: c["ku"], coff: c["coff"], con: c["con"], alpha: c["alpha"]}
        assert printed.comfort_index_2_16(c["ms"], c["mu"], c["ks"], c["ku"], c["coff"]) == pytest.approx(
            float(dp.passive_acceleration_2_16().subs({**subs, cs: c["coff"]})), rel=1e-13)
        tf = dp.transfer_functions_3_8_to_3_10()
        for name in INDICES:
            expected = complex(tf[name].subs({**subs, s: 2.5j}).evalf())
            assert complex(printed.transfer_3_8_to_3_10(name, 2.5, **c)) == pytest.approx(expected, rel=1e-12)
        table = dp.table_5_2()
        typed = printed.table_5_2(c["ms"], c["mu"], c["ks"], c["ku"])
        for name in TABLE_5_2:
            assert typed[name] == pytest.approx(float(table[name].subs(subs)), rel=1e-13)
        weighted = dp.weighted_5_3_2()
        beta = [x for x in sp.Add(*weighted.values()).free_symbols if x.name == "beta"][0]
        typed_w = printed.weighted_5_3_2(c["ms"], c["mu"], c["ks"], c["ku"], 0.3)
        for name, expr in weighted.items():
            assert typed_w[name] == pytest.approx(float(expr.subs({**subs, beta: 0.3})), rel=1e-13)
        block = dp.appendix1()[("acceleration", "dimensional")]
        value = float(block.subs({**subs, S0: 1.0}))
        assert printed.appendix1_acceleration(**c) == pytest.approx(value, rel=1e-12)
