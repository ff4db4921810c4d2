"""Every full-car record of the reproduction table (chapter 4, Appendices 2-3), recomputed
with an independent full-car model.

The model is written here from Table 4.1 and the physics, in other coordinates than the
engine's: absolute body heave ``z``, pitch ``theta`` (nose down positive), roll ``phi``
(right side up positive) and the four wheel heights, ``M q'' + C q' + K q = G_w^T Ku r``
with the matrices assembled from each element's stretch (springs, tires, anti-roll
bars; the passive damper on the suspension stretch, the skyhook dampers on the body
corners, the groundhook dampers on the wheels).  It uses no generated matrix: the
frequency responses solve ``(K - w^2 M + j w C) q = F``, the mean squares a Lyapunov
equation of its own first-order form, and the chuck hole is integrated with
``scipy.integrate.solve_ivp`` (DOP853, restarted at every kink of the road).  The
measures (bands, settling, energies) are those each record's ``quantity`` states.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp
from scipy.optimize import minimize_scalar

import reference
from record_checks import assert_record_agrees, engine_records


# --- Table 4.1, typed from the thesis ------------------------------------------------
MS, IXX, IYY = 1460.0, 460.0, 2460.0
MU = (40.0, 35.5, 35.5, 40.0)  # corners 1 FL, 2 RL, 3 RR, 4 FR
KS = (19960.0, 17500.0, 17500.0, 19960.0)
KU = (175500.0,) * 4
CS = (1290.0, 1620.0, 1620.0, 1290.0)  # passive; coff = 0.2 cs, con = 2.2 cs
KF, KR = 19200.0, 0.0
TF, TR, LF, LR = 1.522, 1.51, 1.011, 1.803
XD, YD = -0.32, -0.38
CONFIGS = ("passive", "groundhook", "hybrid", "skyhook")
ALPHA = {"groundhook": 0.0, "hybrid": 0.5, "skyhook": 1.0}
SIGNS = {"heave": (1, 1, 1, 1), "pitch": (1, -1, -1, 1), "roll": (1, 1, -1, -1)}
KINDS = ("acceleration", "suspension", "tire")
OMEGA = np.geomspace(0.1, 200.0, 4001)
WS, WU = math.sqrt(16000 / 240), math.sqrt(160000 / 36)  # the chapter 3 car's
SPEED, LEG, DEPTH = 40 / 3.6, 0.76, 0.05
DELAY = (LF + LR) / SPEED


# --- the independent model -------------------------------------------------------------

X = np.array([LF, -LR, -LR, LF])  # corner positions forward of the c.g.
Y = np.array([-TF, -TR, TR, TF]) / 2  # and to the right
G_BODY = np.hstack([np.column_stack([np.ones(4), -X, Y]), np.zeros((4, 4))])  # corner heights
G_WHEEL = np.hstack([np.zeros((4, 3)), np.eye(4)])
G_DEFL = G_BODY - G_WHEEL  # suspension deflection = body corner - wheel


@functools.lru_cache(maxsize=None)
def model(config):
    """``(M, C, K, F)`` with ``F`` the force per unit road displacement at each wheel."""
    if config == "passive":
        coff, dc, alpha = np.array(CS), np.zeros(4), 0.5
    else:
        coff, dc, alpha = 0.2 * np.array(CS), 2.0 * np.array(CS), ALPHA[config]
    K = G_DEFL.T @ np.diag(KS) @ G_DEFL + G_WHEEL.T @ np.diag(KU) @ G_WHEEL
    for left, right, track, bar in ((0, 3, TF, KF), (1, 2, TR, KR)):
        twist = (G_DEFL[left] - G_DEFL[right]) / track
        K = K + bar * np.outer(twist, twist)
    C = (G_DEFL.T @ np.diag(coff) @ G_DEFL + alpha * G_BODY.T @ np.diag(dc) @ G_BODY
         + (1 - alpha) * G_WHEEL.T @ np.diag(dc) @ G_WHEEL)
    M = np.diag([MS, IYY, IXX, *MU])
    return M, C, K, G_WHEEL.T @ np.diag(KU)


def first_order(config):
    M, C, K, _ = model(config)
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((7, 7)), np.eye(7)], [-Minv @ K, -Minv @ C]])


@functools.lru_cache(maxsize=None)
def phasors(config, input_name, omega=None):
    """The nine Table 4.3 quantities for road velocity ``s_i sin(w t)`` at corner i."""
    omega = OMEGA if omega is None else np.asarray(omega)
    M, C, K, F = model(config)
    s = np.array(SIGNS[input_name], dtype=float)
    jw = 1j * omega[:, None, None]
    road = s[None, :] / (1j * omega[:, None])  # displacement phasor
    q = np.linalg.solve(K - omega[:, None, None] ** 2 * M + jw * C, (road @ F.T)[..., None])[..., 0]
    acc = -(omega[:, None] ** 2) * q[:, :3]
    d = q @ G_DEFL.T
    t = q @ G_WHEEL.T - road
    out = {}
    for motion, w in SIGNS.items():
        w = np.array(w, dtype=float)
        out[f"{motion}_acceleration"] = acc[:, {"heave": 0, "pitch": 1, "roll": 2}[motion]]
        out[f"{motion}_suspension"] = d @ w
        out[f"{motion}_tire"] = t @ w
    out["_d"], out["_t"], out["_q"], out["_road"] = d, t, q, road
    return out


@functools.lru_cache(maxsize=None)
def mean_squares(config, input_name):
    """Mean squares per unit spectral density of a white-noise road velocity common to
    the wheels with the Table 4.3 signs: relative to the rigid motion ``e`` that follows
    the road (heave and pitch inputs), so the displacement input is absorbed."""
    M, C, K, _ = model(config)
    s = np.array(SIGNS[input_name], dtype=float)
    if input_name == "heave":
        e = np.array([1.0, 0, 0, 1, 1, 1, 1])
    else:  # the body pitches so that its corners follow the road: z - x theta = s
        theta = -(s[0] - s[1]) / (LF + LR)
        e = np.array([s[0] + LF * theta, theta, 0.0, *s])
    assert np.allclose(G_DEFL @ e, 0) and np.allclose(G_WHEEL @ e, s)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((7, 7)), np.eye(7)], [-Minv @ K, -Minv @ C]])  # state (q_rel, q')
    B = np.concatenate([-e, np.zeros(7)])
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(B, B))
    acc = A[7:10]  # rows of z'', theta'', phi'' acting on the state
    defl = np.hstack([G_DEFL, np.zeros((4, 7))])
    tire = np.hstack([G_WHEEL, np.zeros((4, 7))])
    out = {}
    for motion, w in SIGNS.items():
        if motion == "roll":
            continue
        w = np.array(w, dtype=float)
        rows = {"acceleration": acc[{"heave": 0, "pitch": 1}[motion]], "suspension": w @ defl, "tire": w @ tire}
        for kind, c in rows.items():
            out[f"{motion}_{kind}"] = float(2 * np.pi * c @ P @ c)
    return out


def test_independent_model_is_stable_and_has_seven_modes():
    for config in CONFIGS:
        ev = np.linalg.eigvals(first_order(config))
        assert np.all(ev.real < 0)


def test_independent_mean_squares_equal_the_integral_of_its_frequency_response():
    omega = np.geomspace(1e-3, 1e4, 200001)
    h = np.abs(phasors("hybrid", "heave", tuple(omega))["heave_acceleration"]) ** 2
    assert 2 * np.trapezoid(h, omega) == pytest.approx(mean_squares("hybrid", "heave")["heave_acceleration"], rel=1e-4)


def band_peak(h, center):
    inside = (OMEGA >= center / math.sqrt(2)) & (OMEGA <= center * math.sqrt(2))
    return float(np.max(np.abs(h[inside])))


def quarter_car(config, kind):
    d = {"passive": (980.0, 980.0, 0.5), "groundhook": (196.0, 2156.0, 0.0), "hybrid": (196.0, 2156.0, 0.5),
         "skyhook": (196.0, 2156.0, 1.0)}[config]
    h = reference.frequency_response(kind, OMEGA, 240.0, 36.0, 16000.0, 160000.0, *d)
    return h if kind == "acceleration" else 4 * h


def quarter_car_index(config, kind):
    d = {"passive": (980.0, 980.0, 0.5), "groundhook": (196.0, 2156.0, 0.0), "hybrid": (196.0, 2156.0, 0.5),
         "skyhook": (196.0, 2156.0, 1.0)}[config]
    return reference.mean_square_lyapunov(kind, 240.0, 36.0, 16000.0, 160000.0, *d)


# --- chapter 4.1-4.2 ---------------------------------------------------------------------

def x15_relation():
    worst = 0.0
    for config in CONFIGS:
        for name in SIGNS:
            p = phasors(config, name, tuple(OMEGA[::20]))
            d, t, road = p["_d"], p["_t"], p["_road"]
            twist = (road[:, 0] - road[:, 3]) / TF - (road[:, 1] - road[:, 2]) / TR
            x12, x13, x14 = t[:, 0] + TF / 4 * twist, t[:, 1] - TR / 4 * twist, t[:, 2] + TR / 4 * twist  # (4.2)-(4.4)
            x15 = (d[:, 0] + x12 - d[:, 3]) - ((d[:, 1] + x13) - (d[:, 2] + x14)) * TF / TR + TF / 4 * twist
            worst = max(worst, float(np.max(np.abs(x15 - t[:, 3])) / np.max(np.abs(t[:, 3]))))
    return worst


def roll_coupling():
    worst = 0.0
    for config in CONFIGS:
        r = {n: phasors(config, n, tuple(OMEGA[::10])) for n in SIGNS}
        for q in [f"{m}_{k}" for m in SIGNS for k in KINDS]:
            motion = q.split("_")[0]
            scale = np.max(np.abs(r[motion][q]))
            for name in (("heave", "pitch") if motion == "roll" else ("roll",)):
                worst = max(worst, float(np.max(np.abs(r[name][q])) / scale))
    return worst


def same_rankings():
    same = 0
    for k in KINDS:
        a = sorted(CONFIGS, key=lambda c: quarter_car_index(c, k))
        b = sorted(CONFIGS, key=lambda c: mean_squares(c, "heave")[f"heave_{k}"])
        same += a == b
    return same


def same_best():
    return sum(min(CONFIGS, key=lambda c: quarter_car_index(c, k)) == min(CONFIGS, key=lambda c: mean_squares(c, "heave")[f"heave_{k}"])
               for k in KINDS)


def corner_frequencies_differ():
    """Rear over front corner frequencies from Table 4.1: the body on its static corner load,
    the wheel on suspension and tire springs; the smaller of the two ratios."""
    load_front, load_rear = MS / 2 * LR / (LF + LR), MS / 2 * LF / (LF + LR)
    body = math.sqrt(KS[1] / load_rear) / math.sqrt(KS[0] / load_front)
    hop = math.sqrt((KS[1] + KU[1]) / MU[1]) / math.sqrt((KS[0] + KU[0]) / MU[0])
    return min(body, hop)


def lower_peaks(kind):
    return sum(band_peak(phasors(c, "heave")[f"heave_{kind}"], w) < band_peak(quarter_car(c, kind), w)
               for c in CONFIGS for w in (WS, WU))


def rms(c, k):
    return math.sqrt(mean_squares(c, "heave")[f"heave_{k}"])


def band(c, k, w):
    return band_peak(phasors(c, "heave")[f"heave_{k}"], w)


LOW = OMEGA <= 1.0


def low(c, k):
    return np.abs(phasors(c, "heave")[f"heave_{k}"][LOW])


def order_agreement(input_name):
    agree = []
    for k in KINDS:
        ref = np.argsort(np.array([np.abs(phasors(c, "heave")[f"heave_{k}"]) for c in CONFIGS]), axis=0)
        other = np.argsort(np.array([np.abs(phasors(c, input_name)[f"{input_name}_{k}"]) for c in CONFIGS]), axis=0)
        agree.append(float(np.mean(np.all(ref == other, axis=0))))
    return min(agree)


def least_coupling():
    cross = {c: [mean_squares(c, "heave")[f"pitch_{k}"] for k in KINDS] + [mean_squares(c, "pitch")[f"heave_{k}"] for k in KINDS]
             for c in CONFIGS}
    return sum(cross["hybrid"][i] <= min(cross[c][i] for c in CONFIGS) for i in range(6))


def corner_zeta(corner):
    front_axle = LR / (LF + LR) * MS  # static load on the front axle
    load = (front_axle if corner in (0, 3) else MS - front_axle) / 2
    return CS[corner] / (2 * math.sqrt(KS[corner] * load))


CH4 = {
    "4.1-coff-front": lambda: 0.2 * CS[0], "4.1-con-front": lambda: 2.2 * CS[0],
    "4.1-coff-rear": lambda: 0.2 * CS[1], "4.1-con-rear": lambda: 2.2 * CS[1],
    "4.1-fourteen-states": lambda: np.linalg.matrix_rank(first_order("passive")),
    "4.1-front-right-tire-relation": x15_relation,
    "4.2-zeta-front": lambda: corner_zeta(0),
    "4.2-zeta-rear": lambda: corner_zeta(1),
    "4.2-roll-decoupled": roll_coupling,
    "4.2-fig4.2-4.3-same-conclusions": same_rankings,
    "4.2-corners-differ": corner_frequencies_differ,
    **{f"4.2-peaks-lower-full-{k}": (lambda k=k: lower_peaks(k)) for k in KINDS},
    "4.2-hybrid-best-acceleration": lambda: rms("hybrid", "acceleration") / min(rms(c, "acceleration") for c in CONFIGS if c != "hybrid"),
    "4.2-hybrid-compromise-deflections": lambda: max(rms("hybrid", k) / min(rms(c, k) for c in CONFIGS) for k in ("suspension", "tire")),
    "4.2-skyhook-low-near-ws": lambda: sum(band("skyhook", k, WS) <= min(band(c, k, WS) for c in CONFIGS) for k in KINDS),
    "4.2-skyhook-high-near-wu": lambda: sum(band("skyhook", k, WU) > band("passive", k, WU) for k in KINDS),
    "4.2-groundhook-low-near-wu": lambda: sum(band("groundhook", k, WU) <= min(band(c, k, WU) for c in CONFIGS) for k in KINDS),
    "4.2-groundhook-high-near-ws": lambda: min(band("groundhook", k, WS) / band("passive", k, WS) for k in KINDS),
    "4.2-groundhook-low-frequency-suspension": lambda: float(np.max(
        low("groundhook", "suspension") / np.minimum(low("skyhook", "suspension"), low("hybrid", "suspension")))),
    "4.2-passive-low-frequency": lambda: max(float(np.max(low("passive", k) / low("hybrid", k))) for k in ("suspension", "tire")),
    "4.2-hybrid-best-rms": lambda: sum(min(CONFIGS, key=lambda c: rms(c, k)) == "hybrid" for k in KINDS),
    "4.2-pitch-similar-to-heave": lambda: order_agreement("pitch"),
    "4.2-roll-similar-to-heave": lambda: order_agreement("roll"),
    "4.2-hybrid-least-coupling": least_coupling,
}


# --- chapter 4.3: the chuck hole, integrated with solve_ivp --------------------------------

def road(distance):
    """Chuck-hole height (m) at ``distance`` m past its leading edge."""
    return np.interp(distance, [0, LEG, 2 * LEG, 3 * LEG], [0, -DEPTH, -DEPTH, 0], left=0.0, right=0.0)


def road_inputs(t):
    """Road heights under the four wheels (right side only: 3 rear, 4 front)."""
    return np.array([0.0, 0.0, road(SPEED * (t - DELAY)), road(SPEED * t)])


T_END = 4.0
KINKS = sorted({0.0, T_END} | {k * LEG / SPEED + d for k in range(4) for d in (0.0, DELAY)})


@functools.lru_cache(maxsize=None)
def chuck_hole(config):
    """Dense solution of M q'' + C q' + K q = F r(t): one DOP853 solve per smooth piece."""
    M, C, K, F = model(config)
    Minv = np.linalg.inv(M)

    def rhs(t, y):
        q, v = y[:7], y[7:]
        return np.concatenate([v, Minv @ (F @ road_inputs(t) - C @ v - K @ q)])

    pieces, y = [], np.zeros(14)
    for a, b in zip(KINKS, KINKS[1:]):
        sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-11, atol=1e-13, dense_output=True)
        pieces.append((a, b, sol.sol))
        y = sol.y[:, -1]
    return pieces, Minv, C, K, F


def outputs(config, t):
    """Chuck-hole responses at times ``t``: pitch, roll, the accelerations, rear-right
    suspension and tire deflection."""
    pieces, Minv, C, K, F = chuck_hole(config)
    t = np.atleast_1d(np.asarray(t, dtype=float))
    y = np.empty((14, t.size))
    for a, b, sol in pieces:
        inside = (t >= a) & (t <= b)
        if np.any(inside):
            y[:, inside] = sol(t[inside])
    q, v = y[:7], y[7:]
    r = np.array([road_inputs(ti) for ti in t]).T
    acc = Minv @ (F @ r - C @ v - K @ q)
    return {"pitch": q[1], "roll": q[2], "acc": acc[:3], "rear_right_suspension": (G_DEFL @ q)[2],
            "rear_right_tire": q[5] - r[2]}


def seat(acc, x, y):
    return acc[0] - x * acc[1] + y * acc[2]


GRID = np.unique(np.concatenate([np.linspace(0, T_END, 40001), KINKS]))


@functools.lru_cache(maxsize=None)
def sampled(config):
    return outputs(config, GRID)


def series(config, key, x=-0.32, y=0.38):
    out = sampled(config)
    return seat(out["acc"], x, y) if key == "seat" else out[key]


def peak(config, key, sign=0, x=-0.32, y=0.38, t_end=2.0):
    """Largest ``sign*y`` (|y| for 0) over [0, t_end], refined by bounded minimisation."""
    keep = GRID <= t_end
    best = -np.inf
    for s in ((1, -1) if sign == 0 else (sign,)):
        v = s * series(config, key, x, y)[keep]
        i = int(np.argmax(v))
        lo, hi = GRID[max(i - 1, 0)], GRID[min(i + 1, keep.sum() - 1)]

        def f(t):
            o = outputs(config, t)
            return -s * float((seat(o["acc"], x, y) if key == "seat" else o[key])[0])

        res = minimize_scalar(f, bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
        best = max(best, v[i], -res.fun)
    return float(best)


def settle(config, key):
    v = np.abs(series(config, key))
    return float(GRID[np.nonzero(v > 0.05 * v.max())[0][-1]])


def energy(config, key):
    return float(np.trapezoid(series(config, key) ** 2, GRID))


def roll_sign_changes(config, after=0.6, window=4.0):
    """Sign changes of the roll angle between ``after`` and ``window`` seconds."""
    v = series(config, "roll")[(GRID > after) & (GRID <= window)]
    signs = [s for s in np.sign(v) if s != 0]
    return sum(a != b for a, b in zip(signs, signs[1:]))


def rate(config):
    keep = GRID > 0.6
    s = np.sign(series(config, "seat")[keep])
    s = s[s != 0]
    return float(np.sum(s[1:] != s[:-1]) / (GRID[keep][-1] - GRID[keep][0]))


def first_max(config):
    v = series(config, "pitch")
    i = np.nonzero((v[1:-1] > v[:-2]) & (v[1:-1] >= v[2:]))[0]
    return float(GRID[i[0] + 1])


ORDER = ("skyhook", "hybrid", "passive", "groundhook")


def in_order(values):
    return sum(values[a] < values[b] for a, b in zip(ORDER, ORDER[1:]))


def ratio(config, key, sign=0):
    return peak(config, key, sign) / peak("passive", key, sign)


def defl_peak(config, key):
    return max(peak(config, key, 1), peak(config, key, -1))


CH43 = {
    "4.3-speed-mph": lambda: 40 / 1.609344,
    "4.3-front-leaves": lambda: 3 * LEG / SPEED,
    "4.3-rear-enters": lambda: DELAY,
    "4.3-pitch-forward-roll-right": lambda: sum(outputs(c, 0.1)["pitch"][0] > 0 and outputs(c, 0.1)["roll"][0] < 0 for c in CONFIGS),
    "4.3-pitch-turns": lambda: sum(3 * LEG / SPEED <= first_max(c) <= DELAY + 0.1 for c in CONFIGS),
    "4.3-roll-oscillates": lambda: sum(roll_sign_changes(c) >= 2 for c in CONFIGS if c != "skyhook"),
    "4.3-skyhook-fastest": lambda: max(settle("skyhook", k) / min(settle(c, k) for c in CONFIGS if c != "skyhook") for k in ("pitch", "roll")),
    "4.3-pitch-peak-ranking": lambda: in_order({c: peak(c, "pitch") for c in CONFIGS}),
    "4.3-roll-peak-ranking": lambda: in_order({c: peak(c, "roll") for c in CONFIGS}),
    "4.3-pitch-settling-ranking": lambda: in_order({c: settle(c, "pitch") for c in CONFIGS}),
    "4.3-roll-settling-ranking": lambda: in_order({c: settle(c, "roll") for c in CONFIGS}),
    "4.3-groundhook-poor": lambda: min(ratio("groundhook", "pitch"), ratio("groundhook", "roll")),
    "4.3-pitch-skyhook": lambda: 1 - ratio("skyhook", "pitch"),
    "4.3-pitch-hybrid": lambda: 1 - ratio("hybrid", "pitch"),
    "4.3-roll-skyhook": lambda: 1 - ratio("skyhook", "roll"),
    "4.3-roll-hybrid": lambda: 1 - ratio("hybrid", "roll"),
    "4.3-seat-semiactive-smaller": lambda: sum(peak(c, "seat") < peak("passive", "seat") for c in ("groundhook", "hybrid", "skyhook")),
    "4.3-seat-groundhook-slow": lambda: settle("groundhook", "seat") / max(settle(c, "seat") for c in CONFIGS if c != "groundhook"),
    "4.3-seat-skyhook-fast-oscillations": lambda: rate("skyhook") / max(rate(c) for c in CONFIGS if c != "skyhook"),
    "4.3-seat-hybrid-smallest": lambda: peak("hybrid", "seat") / min(peak(c, "seat") for c in CONFIGS if c != "hybrid"),
    "4.3-seat-hybrid": lambda: 1 - ratio("hybrid", "seat"),
    "4.3-rear-suspension-only-groundhook": lambda: sum(defl_peak(c, "rear_right_suspension") < defl_peak("passive", "rear_right_suspension")
                                                       for c in ("hybrid", "skyhook"))
    + (defl_peak("groundhook", "rear_right_suspension") >= defl_peak("passive", "rear_right_suspension")),
    "4.3-rear-suspension-groundhook-slow": lambda: settle("groundhook", "rear_right_suspension")
    / max(settle(c, "rear_right_suspension") for c in CONFIGS if c != "groundhook"),
    "4.3-rear-suspension-skyhook-high": lambda: defl_peak("skyhook", "rear_right_suspension")
    / max(defl_peak(c, "rear_right_suspension") for c in CONFIGS if c != "skyhook"),
    "4.3-rear-suspension-hybrid-best-semiactive": lambda: energy("hybrid", "rear_right_suspension")
    / min(energy(c, "rear_right_suspension") for c in ("groundhook", "skyhook")),
    "4.3-rear-suspension-hybrid-rebound": lambda: ratio("hybrid", "rear_right_suspension", 1),
    "4.3-rear-suspension-hybrid-jounce": lambda: ratio("hybrid", "rear_right_suspension", -1),
    "4.3-rear-tire-hybrid-better": lambda: energy("hybrid", "rear_right_tire") / min(energy(c, "rear_right_tire") for c in ("groundhook", "skyhook")),
    "4.3-rear-tire-extension-same": lambda: ratio("hybrid", "rear_right_tire", 1),
    "4.3-rear-tire-compression-smaller": lambda: ratio("hybrid", "rear_right_tire", -1),
}


# --- Appendices 2 and 3: the misprinted coefficients, from the geometry ------------------

def twist_weight(sign):
    """Weight of (v_xi1 - v_xi4) in d/dt x13 (sign -1) or d/dt x14 (sign +1), from (4.3)-(4.4):
    x13 = x'13 - (tr/4) twist and x14 = x'14 + (tr/4) twist with twist = (x_xi1 - x_xi4)/tf
    - (x_xi2 - x_xi3)/tr, so the coefficient of v_xi1 is sign tr/(4 tf); (A2.13) writes it
    as -w/4, (A2.14) as +w/4."""
    coefficient = sign * (TR / 4) * (1 / TF)
    return 4 * coefficient * sign


def tire_shift_track():
    """The track T in x'12 = x12 - (T/4) twist: from (4.2) and the tire force Ku (wheel - road)."""
    rng = np.random.default_rng(0)
    r = rng.normal(size=4)
    t1 = rng.normal()
    twist = (r[0] - r[3]) / TF - (r[1] - r[2]) / TR
    x12 = t1 + TF / 4 * twist  # (4.2)
    return 4 * (x12 - t1) / twist


APPENDIX = {
    "front-spring-arm": (lambda: -G_DEFL[0, 1], LR, LF, "a0204"),
    "A2.4-pitch-arm": (lambda: G_DEFL[0, 1], -LR, -LF, "a0402"),
    "A2.4-roll-arm": (lambda: G_DEFL[0, 2], -TR / 2, -TF / 2, "a0403"),
    "A2.7-pitch-arm": (lambda: G_DEFL[3, 1], -LR, -LF, "a0702"),
    "A2.7-roll-arm": (lambda: G_DEFL[3, 2], TR / 2, TF / 2, "a0703"),
    "A2.8-tire-shift": (tire_shift_track, TR, TF, "L0801"),
    "A2.13-velocity-weight": (lambda: twist_weight(-1), TF / TR, TR / TF, "L1305"),
    "A2.14-velocity-weight": (lambda: twist_weight(1), TF / TR, TR / TF, "L1405"),
}
APP = {}
for key, (value, printed_a2, printed_a3, entry) in APPENDIX.items():
    ident = "A2.2-front-spring-arm" if key == "front-spring-arm" else key
    APP[ident] = (lambda v=value, p=printed_a2: abs(v() / p - 1))
    APP[f"A3-{entry}"] = (lambda v=value, p=printed_a3: abs(v() / p - 1))


# --- the random road (issue 24): delayed rear wheels, partially coherent tracks -----------

ROAD_SPEEDS = (40.0, 60.0, 80.0, 100.0, 120.0)  # km/h, as the records state


@functools.lru_cache(maxsize=None)
def random_road_rms(config):
    """Rms at S0 = 1 on isotropic tracks with the wheelbase delay, from the independent
    model: ``E[y^2] = 2 int_0^inf (1 + g)/2 |Y_L + Y_R|^2 + (1 - g)/2 |Y_L - Y_R|^2 dw``
    with ``Y_side = sum over its wheels of H_r(jw) e^(-jw tau_r)`` (rear ``tau = (LF + LR) /
    V``), the Dodds-Robson coherence in its rational form ``g = 1 / (1 + (w TF / (1.2
    V))^2)``; Gauss-Legendre on 1 rad/s panels to 2000 rad/s, log panels to 1e7, the
    ``1/w^2`` tail in closed form.  Keys: heave_acceleration, pitch, roll, the worst
    corner's suspension and tire deflection; arrays over ROAD_SPEEDS."""
    M, C, K, F = model(config)
    x, wts = np.polynomial.legendre.leggauss(8)
    edges = np.concatenate([np.arange(0.0, 2000.5, 1.0), np.geomspace(2000.0, 1e7, 501)[1:]])
    mid, half = (edges[1:] + edges[:-1]) / 2, (edges[1:] - edges[:-1]) / 2
    w = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weight = (half[:, None] * wts[None, :]).ravel()
    road = np.eye(4)[None] / (1j * w[:, None, None])  # road heights per unit road velocity at each corner
    q = np.linalg.solve(K[None] - w[:, None, None] ** 2 * M[None] + 1j * w[:, None, None] * C[None],
                        np.einsum("ij,kjr->kir", F, road))  # (w, 7 coordinates, 4 corners)
    per_corner = {"heave_acceleration": -(w[:, None] ** 2) * q[:, 0], "pitch": q[:, 1], "roll": q[:, 2]}
    for i in range(4):
        per_corner[f"suspension{i}"] = np.einsum("j,kjr->kr", G_DEFL[i], q)
        per_corner[f"tire{i}"] = np.einsum("j,kjr->kr", G_WHEEL[i], q) - road[:, i, :]
    out = {k: [] for k in per_corner}
    for v in ROAD_SPEEDS:
        speed = v / 3.6
        delay = np.exp(-1j * w[:, None] * np.array([0.0, 1.0, 1.0, 0.0])[None] * (LF + LR) / speed)
        g = 1.0 / (1.0 + (w * TF / (1.2 * speed)) ** 2)
        for k, h in per_corner.items():
            h = h * delay
            left, right = h[:, 0] + h[:, 1], h[:, 3] + h[:, 2]
            f = (1 + g) / 2 * np.abs(left + right) ** 2 + (1 - g) / 2 * np.abs(left - right) ** 2
            out[k].append(2 * (float(np.sum(weight * f)) + f[-1] * w[-1]))
    rms = {k: np.sqrt(out[k]) for k in ("heave_acceleration", "pitch", "roll")}
    rms["suspension"] = np.sqrt(np.max([out[f"suspension{i}"] for i in range(4)], axis=0))
    rms["tire"] = np.sqrt(np.max([out[f"tire{i}"] for i in range(4)], axis=0))
    return rms


def hybrid_lowest_count():
    rms = {c: random_road_rms(c) for c in CONFIGS}
    return sum(all(min(CONFIGS, key=lambda c: rms[c][k][i]) == "hybrid" for i in range(len(ROAD_SPEEDS)))
               for k in ("heave_acceleration", "suspension", "tire"))


def pitch_roll_ranked_count():
    rms = {c: random_road_rms(c) for c in CONFIGS}
    order = ("skyhook", "hybrid", "passive", "groundhook")
    return sum(all(np.all(rms[a][k] < rms[b][k]) for a, b in zip(order, order[1:])) for k in ("pitch", "roll"))


ROAD = {"4.2-hybrid-best-rms-random-road": hybrid_lowest_count,
        "4.3-pitch-roll-ranking-random-road": pitch_roll_ranked_count}


def test_random_road_of_the_independent_model_equals_the_engine_rms():
    from studies import claims_chapter_4

    assert claims_chapter_4.ROAD_SPEEDS_KMH == ROAD_SPEEDS
    for config in ("hybrid", "skyhook"):
        ours, engine = random_road_rms(config), claims_chapter_4.random_road(config)
        for k in ours:
            np.testing.assert_allclose(ours[k], engine[k], rtol=1e-6, err_msg=f"{config} {k}")


def test_front_spring_pitch_arm_is_the_stiffness_coupling_of_the_independent_model():
    _, _, K, _ = model("passive")
    assert K[1, 3] / KS[0] == pytest.approx(-G_DEFL[0, 1]) == pytest.approx(LF)


INDEPENDENT = {**CH4, **CH43, **APP, **ROAD}

LOOSE = {  # id prefix -> (rel, abs): grid-based measures differ by the grid step
    "4.3-skyhook-fastest": (2e-3, 0), "4.3-seat-groundhook-slow": (2e-3, 0), "4.3-rear-suspension-groundhook-slow": (2e-3, 0),
    "4.3-seat-skyhook-fast": (0.05, 0), "4.3-rear-suspension-hybrid-best": (3e-4, 0), "4.3-rear-tire-hybrid-better": (3e-4, 0),
    "4.2-pitch-similar": (0, 2e-3), "4.2-roll-similar": (0, 2e-3), "4.1-front-right": (0, 1e-10), "4.2-roll-decoupled": (0, 1e-10),
    "A": (1e-9, 1e-12),
}


def tolerance(ident):
    for prefix, tol in LOOSE.items():
        if ident.startswith(prefix):
            return tol
    return 1e-6, 1e-12


def full_car_ids():
    return [i for i, r in engine_records().items() if r["status"] != "not-checkable" and r["section"].startswith(("4", "A2", "A3"))]


def test_every_full_car_record_has_an_independent_check():
    assert sorted(full_car_ids()) == sorted(INDEPENDENT)


@pytest.mark.parametrize("ident", sorted(INDEPENDENT))
def test_record_matches_the_independent_full_car_model(ident):
    assert_record_agrees(ident, engine_records()[ident], float(INDEPENDENT[ident]()), *tolerance(ident))


SEATS = {"(-0.32, +0.38) right, behind the c.g. (the one used)": (-0.32, 0.38),
         "(-0.32, -0.38) Table 4.1's driver (xd, yd)": (XD, YD),
         "(+0.32, +0.38) right, ahead of the c.g.": (0.32, 0.38),
         "(+0.32, -0.38) left, ahead of the c.g.": (0.32, -0.38)}

ALTERNATIVES = {
    "4.2-fig4.2-4.3-same-conclusions": lambda: {"responses with the same best configuration (the other reading)": same_best()},
    "4.3-seat-hybrid": lambda: {k: 1 - peak("hybrid", "seat", 0, x, y) / peak("passive", "seat", 0, x, y) for k, (x, y) in SEATS.items()},
    "4.2-zeta-front": lambda: {"half the sprung mass per corner (the thesis)": CS[0] / (2 * math.sqrt(KS[0] * MS / 2)),
                               "a quarter of the sprung mass per corner": CS[0] / (2 * math.sqrt(KS[0] * MS / 4))},
    "4.2-zeta-rear": lambda: {"half the sprung mass per corner (the thesis)": CS[1] / (2 * math.sqrt(KS[1] * MS / 2)),
                              "a quarter of the sprung mass per corner": CS[1] / (2 * math.sqrt(KS[1] * MS / 4))},
}


@pytest.mark.parametrize("ident", sorted(ALTERNATIVES))
def test_alternative_readings_match_the_independent_full_car_model(ident):
    expected = ALTERNATIVES[ident]()
    assert sorted(engine_records()[ident]["alternatives"]) == sorted(expected)
    for label, value in expected.items():
        assert engine_records()[ident]["alternatives"][label] == pytest.approx(value, rel=1e-6), label


def test_the_printed_damping_ratios_are_half_the_sprung_mass_per_corner():
    assert round(CS[0] / (2 * math.sqrt(KS[0] * MS / 2)), 3) == 0.169
    assert round(CS[1] / (2 * math.sqrt(KS[1] * MS / 2)), 3) == 0.227
