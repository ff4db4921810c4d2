"""The full-car claims of the thesis (chapter 4, Appendices 2 and 3), decided by the engine.

Numbers come from :mod:`generated.full_car` (the matrices of (4.5)) through
:mod:`studies.full_car` (periodic responses, the chuck hole) and from
:mod:`generated.quarter_car` for the chapter 3 comparison.  SI units: s, m, rad,
m/s^2, rad/s^2; frequency responses per 1 m/s of road-velocity amplitude at each
wheel (Table 4.3); mean squares per unit two-sided spectral density of a white-noise
road velocity common to the wheels with the Table 4.3 signs.

Shared grids and measures:

* periodic responses on :data:`OMEGA_FULL` (0.1-200 rad/s, section 4.2's range);
  "near ws" / "near wu" are the bands within a factor sqrt(2) of the chapter 3 car's
  ``ws = 8.165`` and ``wu = 66.67`` rad/s;
* the chuck hole at 40 km/h over :data:`WINDOW` s; a response's *settling time* is
  the last time ``|y|`` exceeds :data:`SETTLE` of its peak, its *energy* the integral
  of ``y^2`` over the window, its *oscillation rate* the zero crossings per second
  after :data:`AFTER` s.
"""
from __future__ import annotations

import functools
import math

import numpy as np
import scipy.linalg

from generated import full_car as fc
from generated.quarter_car import mean_square

from . import full_car as fs
from .claims import Claim
from .claims_quarter_car import WS, WU, band_peak

CONFIGS = fs.CONFIGURATIONS  # passive, groundhook, hybrid, skyhook
OMEGA_FULL = np.geomspace(0.1, 200.0, 4001)
WINDOW = 4.0  # s
SETTLE = 0.05
AFTER = 0.6  # s
KINDS = ("acceleration", "suspension", "tire")


@functools.lru_cache(maxsize=None)
def periodic(config, input_name):
    """Phasors of the nine Table 4.3 quantities on :data:`OMEGA_FULL`."""
    return fs.complex_response(config, input_name, OMEGA_FULL)


@functools.lru_cache(maxsize=None)
def quarter(config):
    return fs.quarter_car_response(config, OMEGA_FULL)


@functools.lru_cache(maxsize=None)
def h2(config, input_name):
    """Mean squares of the nine quantities for a white-noise road velocity with the
    Table 4.3 signs (heave and pitch inputs, where the road twist of (4.1) is zero)."""
    A, L = fc.state_matrices(config)
    B = L[:, 4:] @ np.array(fs.INPUT_SIGNS[input_name])
    P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(B, B))
    return {q: float(2 * math.pi * C @ P @ C) for q, (C, _) in fs.quantity_rows(config).items()
            if not q.startswith("roll")}


@functools.lru_cache(maxsize=None)
def chuck(config):
    return fs.chuck_hole_response(config, t_end=WINDOW)


@functools.lru_cache(maxsize=None)
def peaks():
    return fs.peak_table(40.0)


def settling_time(t, y, fraction=SETTLE):
    """Last time ``|y|`` exceeds ``fraction`` of its peak, s."""
    big = np.nonzero(np.abs(y) > fraction * np.max(np.abs(y)))[0]
    return float(t[big[-1]])


def energy(t, y):
    """Integral of ``y^2`` over the window (trapezoid)."""
    return float(np.trapezoid(y**2, t))


def oscillation_rate(t, y, after=AFTER):
    """Sign changes of ``y`` per second after ``after`` s."""
    keep = t > after
    s = np.sign(y[keep])
    s = s[s != 0]
    return float(np.sum(s[1:] != s[:-1]) / (t[keep][-1] - t[keep][0]))


def first_local_maximum(t, y):
    """Time of the first local maximum of ``y`` (s)."""
    i = np.nonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]))[0]
    return float(t[i[0] + 1])


def chapter_4_model() -> list[Claim]:
    p = fc.parameters("passive")
    hybrid = fc.parameters("hybrid")
    claims = []
    for corner, where in (("1", "front"), ("2", "rear")):
        cs = p["cs" + corner]
        claims.append(Claim(f"4.1-coff-{where}", "4.1", "section 4.1, Table 4.1",
                            f"Typical values ... Coff = 0.2 Cs (Table 4.1: {round(0.2 * cs)} N.s/m)",
                            f"{where} off-state damping 0.2 x {cs:g} N s/m", hybrid[f"coff{corner}"], "N s/m",
                            printed=f"{round(0.2 * cs)}"))
        claims.append(Claim(f"4.1-con-{where}", "4.1", "section 4.1, Table 4.1",
                            f"Typical values ... Con = 2.2 Cs (Table 4.1: {round(2.2 * cs)} N.s/m)",
                            f"{where} on-state damping 2.2 x {cs:g} N s/m", hybrid[f"con{corner}"], "N s/m",
                            printed=f"{round(2.2 * cs)}"))
    A, L = fc.state_matrices("passive")
    claims.append(Claim("4.1-fourteen-states", "4.1", "section 4.1, (4.1)-(4.5)",
                        "only 14 equations are needed in order to describe our seven-degree-of-freedom system",
                        "rank of the 14 x 14 system matrix A (passive): 14 means no state is redundant",
                        float(np.linalg.matrix_rank(A)), kind="criterion", criterion=("==", 14)))
    tf, tr = p["tf"], p["tr"]
    worst = 0.0
    for config in CONFIGS:
        A, L = fc.state_matrices(config)
        for signs in fs.INPUT_SIGNS.values():
            s = np.array(signs)
            jw = 1j * OMEGA_FULL[::20, None]
            xi = np.concatenate([s / jw, np.broadcast_to(s + 0j, jw.shape[:1] + (4,))], axis=1)
            X = np.linalg.solve(jw[:, :, None] * np.eye(14) - A, (xi @ L.T)[:, :, None])[:, :, 0]
            x = xi[:, :4]
            twist = (x[:, 0] - x[:, 3]) / tf - (x[:, 1] - x[:, 2]) / tr
            x15 = (X[:, 3] + X[:, 11] - X[:, 6]) - ((X[:, 4] + X[:, 12]) - (X[:, 5] + X[:, 13])) * tf / tr + tf / 4 * twist
            direct = (X[:, 10] - xi[:, 7]) / jw[:, 0]  # d x'15/dt = x11 - v_xi4
            worst = max(worst, float(np.max(np.abs(x15 - direct)) / np.max(np.abs(direct))))
    claims.append(Claim("4.1-front-right-tire-relation", "4.1", "(4.1)-(4.4)",
                        "x'15 = (x4 + x12 - x7) - ((x5 + x13) - (x6 + x14)) tf/tr + tf/4 ((x_xi1 - x_xi4)/tf - "
                        "(x_xi2 - x_xi3)/tr)",
                        "largest difference between (4.1) applied to the engine's states and the integral of "
                        "x11 - v_xi4, relative to its largest value, 3 periodic inputs, 4 configurations, 201 "
                        "frequencies 0.1-200 rad/s", worst, kind="criterion", criterion=("<=", 1e-10)))
    load = {"1": p["lr"] / (p["lf"] + p["lr"]) / 2 * p["ms"], "2": p["lf"] / (p["lf"] + p["lr"]) / 2 * p["ms"]}
    for corner, where, text in (("1", "front", "0.169"), ("2", "rear", "0.227")):
        cs, ks = p[f"cs{corner}"], p[f"ks{corner}"]
        engine = cs / (2 * math.sqrt(ks * load[corner]))
        half = cs / (2 * math.sqrt(ks * p["ms"] / 2))
        quarter_ = cs / (2 * math.sqrt(ks * p["ms"] / 4))
        claims.append(Claim(
            f"4.2-zeta-{where}", "4.2", "section 4.2",
            f"The damping ratios are in the medium range (for the passive case: zeta_front = 0.169 and "
            f"zeta_rear = 0.227)", f"passive damping ratio cs/(2 sqrt(ks m)) of a {where} corner with m its static "
            "load (from lf, lr)", engine, printed=text,
            note=(f"a {where} corner carries {load[corner]:.0f} kg of the sprung mass (static load from lf, lr), giving "
                  f"{engine:.3f}; the printed {text} is cs/(2 sqrt(ks ms/2)) = {half:.3f}, half the whole sprung mass "
                  f"on one corner (the four corners would carry twice the car); a quarter of it per corner gives "
                  f"{quarter_:.3f}; recomputed in the tests from the axle loads"),
            alternatives={"half the sprung mass per corner (the thesis)": half,
                          "a quarter of the sprung mass per corner": quarter_}))
    return claims


def chapter_4_periodic() -> list[Claim]:
    claims = []
    decoupled = max(fs.roll_cross_coupling(c, OMEGA_FULL[::10]) for c in CONFIGS)
    claims.append(Claim("4.2-roll-decoupled", "4.2", "section 4.2",
                        "The roll motion is completely decoupled from the heave and pitch motions ... A heave or pitch "
                        "input yields no roll response, and similarly, a roll input yields no heave or pitch response",
                        "largest cross gain between roll and heave/pitch relative to the direct gains, 4 configurations, "
                        "0.1-200 rad/s", decoupled, kind="criterion", criterion=("<=", 1e-10)))
    # quarter car B vs full car: H2 rankings and peaks
    car = dict(fs.QUARTER_CAR_B)
    qc_index = {c: {k: float(mean_square(**car, coff=d[0], con=d[1], alpha=d[2])[k]) for k in KINDS}
                for c, d in fs.QUARTER_CAR_B_DAMPERS.items()}
    full_index = {c: {k: h2(c, "heave")[f"heave_{k}"] for k in KINDS} for c in CONFIGS}
    rank = {k: (sorted(CONFIGS, key=lambda c: qc_index[c][k]), sorted(CONFIGS, key=lambda c: full_index[c][k]))
            for k in KINDS}
    same = sum(a == b for a, b in rank.values())
    claims.append(Claim(
        "4.2-fig4.2-4.3-same-conclusions", "4.2", "section 4.2, Figs 4.2-4.3",
        "Figures 4.2 and 4.3 show that the exact same conclusions can be drawn for the full-vehicle model as for the "
        "quarter-car model", "number of the three responses (acceleration, suspension, tire deflection) for which the "
        "quarter car B and the full car (heave input) rank the four configurations alike by mean square", same,
        kind="criterion", criterion=("==", 3),
        note=("; ".join(f"{k}: quarter car {' < '.join(a)}, full car {' < '.join(b)}" for k, (a, b) in rank.items())
              + ". The best (hybrid) is the same for all three; checked in the tests with an independent "
                "absolute-coordinate full-car model")))
    for kind, panel in zip(KINDS, "abc"):
        lower, fails = 0, []
        for c in CONFIGS:
            f, q = periodic(c, "heave")[f"heave_{kind}"], quarter(c)[f"heave_{kind}"]
            for label, w0 in (("ws", WS), ("wu", WU)):
                ratio = band_peak(OMEGA_FULL, f, w0) / band_peak(OMEGA_FULL, q, w0)
                if ratio < 1:
                    lower += 1
                else:
                    fails.append(f"{c} near {label}: {ratio:.3f}")
        claims.append(Claim(
            f"4.2-peaks-lower-full-{kind}", "4.2", f"section 4.2, Figs 4.2({panel})-4.3({panel})",
            "The main difference is that the peaks obtained near the sprung mass natural frequency and the unsprung "
            "mass natural frequency are lower for the full vehicle model",
            f"number of the 8 peaks (4 configurations, near ws and near wu) of the heave {kind} that are lower for "
            "the full car than for the quarter car B (deflections x 4)", lower, kind="criterion", criterion=("==", 8),
            note=(("higher for the full car: " + "; ".join(fails) + "; checked in the tests with an independent "
                   "full-car model") if fails else "")))
    heave = {c: h2(c, "heave") for c in CONFIGS}
    rms = {c: {k: math.sqrt(heave[c][f"heave_{k}"]) for k in KINDS} for c in CONFIGS}
    best = {k: min(CONFIGS, key=lambda c: rms[c][k]) for k in KINDS}
    band = {c: {k: (band_peak(OMEGA_FULL, periodic(c, "heave")[f"heave_{k}"], WS),
                    band_peak(OMEGA_FULL, periodic(c, "heave")[f"heave_{k}"], WU)) for k in KINDS} for c in CONFIGS}
    low = OMEGA_FULL <= 1.0
    heave_low = {c: {k: np.abs(periodic(c, "heave")[f"heave_{k}"][low]) for k in ("suspension", "tire")} for c in CONFIGS}
    claims += [
        Claim("4.2-hybrid-best-acceleration", "4.2", "section 4.2, Fig 4.3(a)",
              "The hybrid configuration is clearly the best one in order to minimize the vertical acceleration of the "
              "sprung mass for overall frequencies ... It yields by far the lowest rms vertical acceleration",
              "rms heave acceleration of the hybrid full car over the lowest of the other three (heave input)",
              rms["hybrid"]["acceleration"] / min(rms[c]["acceleration"] for c in CONFIGS if c != "hybrid"),
              kind="criterion", criterion=("<", 1.0),
              note=(f"'by far': {1 - rms['hybrid']['acceleration'] / rms['skyhook']['acceleration']:.0%} below skyhook, "
                    f"{1 - rms['hybrid']['acceleration'] / rms['passive']['acceleration']:.0%} below the passive car")),
        Claim("4.2-hybrid-compromise-deflections", "4.2", "section 4.2, Fig 4.3(b)-(c)",
              "It is also a good compromise for minimizing the suspension deflection and the tire displacement",
              "larger of the hybrid's rms heave suspension and tire deflection over the lowest of the four (within "
              "15 %: a good compromise)",
              max(rms["hybrid"][k] / min(rms[c][k] for c in CONFIGS) for k in ("suspension", "tire")),
              kind="criterion", criterion=("<=", 1.15), hedged=True),
        Claim("4.2-skyhook-low-near-ws", "4.2", "section 4.2, Fig 4.3",
              "The skyhook configuration yields low transmissibilities near the sprung mass natural frequency",
              "number of the three heave quantities whose peak near ws is lowest with skyhook",
              sum(band["skyhook"][k][0] <= min(band[c][k][0] for c in CONFIGS) for k in KINDS),
              kind="criterion", criterion=("==", 3)),
        Claim("4.2-skyhook-high-near-wu", "4.2", "section 4.2, Fig 4.3",
              "at the cost of higher transmissibilities near the unsprung mass natural frequency",
              "number of the three heave quantities whose peak near wu is higher with skyhook than with the passive car",
              sum(band["skyhook"][k][1] > band["passive"][k][1] for k in KINDS), kind="criterion", criterion=("==", 3)),
        Claim("4.2-groundhook-low-near-wu", "4.2", "section 4.2, Fig 4.3",
              "The groundhook configuration yields low transmissibilities near the unsprung mass natural frequency",
              "number of the three heave quantities whose peak near wu is lowest with groundhook",
              sum(band["groundhook"][k][1] <= min(band[c][k][1] for c in CONFIGS) for k in KINDS),
              kind="criterion", criterion=("==", 3)),
        Claim("4.2-groundhook-high-near-ws", "4.2", "section 4.2, Fig 4.3",
              "at the cost of much higher transmissibilities near the sprung mass natural frequency",
              "smallest ratio, over the three heave quantities, of the groundhook peak near ws to the passive one",
              min(band["groundhook"][k][0] / band["passive"][k][0] for k in KINDS), kind="criterion", criterion=(">", 1.0)),
        Claim("4.2-groundhook-low-frequency-suspension", "4.2", "section 4.2, Fig 4.3(b)",
              "the groundhook configuration yields much lower suspension deflections at low frequencies than both the "
              "skyhook and hybrid configurations",
              "largest ratio of the groundhook heave suspension deflection to the smaller of skyhook's and hybrid's, "
              "0.1-1 rad/s", float(np.max(heave_low["groundhook"]["suspension"] /
                                          np.minimum(heave_low["skyhook"]["suspension"], heave_low["hybrid"]["suspension"]))),
              kind="criterion", criterion=("<", 1.0)),
        Claim("4.2-passive-low-frequency", "4.2", "section 4.2, Fig 4.3(b)-(c)",
              "The passive suspension has one advantage over the hybrid semiactive suspension: it yields lower "
              "suspension deflections and tire deflections at low frequencies",
              "largest ratio passive / hybrid of the heave suspension and tire deflections, 0.1-1 rad/s",
              max(float(np.max(heave_low["passive"][k] / heave_low["hybrid"][k])) for k in ("suspension", "tire")),
              kind="criterion", criterion=("<", 1.0)),
        Claim("4.2-hybrid-best-rms", "4.2", "section 4.2",
              "the hybrid semiactive suspension is the configuration that yields the best results when the objective "
              "is to minimize the rms vertical acceleration of the sprung mass, the rms tire deflection and the rms "
              "suspension travel", "number of the three rms (heave input) for which the hybrid full car is lowest",
              sum(best[k] == "hybrid" for k in KINDS), kind="criterion", criterion=("==", 3)),
    ]
    for input_name in ("pitch", "roll"):
        agree = []
        for k in KINDS:
            ref = np.argsort(np.array([np.abs(periodic(c, "heave")[f"heave_{k}"]) for c in CONFIGS]), axis=0)
            other = np.argsort(np.array([np.abs(periodic(c, input_name)[f"{input_name}_{k}"]) for c in CONFIGS]), axis=0)
            agree.append(float(np.mean(np.all(ref == other, axis=0))))
        claims.append(Claim(
            f"4.2-{input_name}-similar-to-heave", "4.2", f"section 4.2, Fig {'4.4' if input_name == 'pitch' else '4.5'}; "
            "section 6.1; abstract",
            f"Figure 4.4 and Figure 4.5 show that the pitch response to a pitch input and the roll response to a roll "
            "input are both similar to the heave response to a heave input, for each configuration",
            f"smallest share, over acceleration, suspension and tire deflection, of the 0.1-200 rad/s grid where the "
            f"four configurations are in the same order for the {input_name} input as for the heave input "
            "(similar: at most frequencies)", min(agree), kind="criterion", criterion=(">", 0.5), hedged=True,
            note="by quantity: " + ", ".join(f"{k} {a:.0%}" for k, a in zip(KINDS, agree))))
    cross = {c: [h2(c, "heave")[f"pitch_{k}"] for k in KINDS] + [h2(c, "pitch")[f"heave_{k}"] for k in KINDS]
             for c in CONFIGS}
    claims.append(Claim(
        "4.2-hybrid-least-coupling", "4.2", "section 4.2, Figs 4.6-4.7",
        "Once again, the hybrid configuration yields better overall results, i.e., less coupling between heave and "
        "pitch motions in this case", "number of the six cross mean squares (pitch quantities under the heave input, "
        "heave quantities under the pitch input) that are lowest with hybrid",
        sum(cross["hybrid"][i] <= min(cross[c][i] for c in CONFIGS) for i in range(6)),
        kind="criterion", criterion=("==", 6)))
    return claims


def chapter_4_chuck_hole() -> list[Claim]:
    timings = fs.chuck_hole_timings(40.0)
    table = peaks()
    ratio = table["ratios"]
    r = {c: chuck(c) for c in CONFIGS}
    t = r["passive"]["time"]
    settle = {key: {c: settling_time(r[c]["time"], r[c][key]) for c in CONFIGS}
              for key in ("pitch", "roll", "seat_acceleration", "rear_right_suspension")}
    en = {key: {c: energy(r[c]["time"], r[c][key]) for c in CONFIGS} for key in ("rear_right_suspension", "rear_right_tire")}
    i01 = int(np.searchsorted(t, 0.1))
    signs = sum(r[c]["pitch"][i01] > 0 and r[c]["roll"][i01] < 0 for c in CONFIGS)
    first_max = {c: first_local_maximum(r[c]["time"], r[c]["pitch"]) for c in CONFIGS}
    turned = sum(timings["front_leaves"] <= first_max[c] <= timings["rear_enters"] + 0.1 for c in CONFIGS)
    order = ("skyhook", "hybrid", "passive", "groundhook")

    def in_order(values):
        return sum(values[a] < values[b] for a, b in zip(order, order[1:]))

    pk = table["peaks"]
    pitch_peak = {c: pk[c]["pitch"] for c in CONFIGS}
    roll_peak = {c: pk[c]["roll"] for c in CONFIGS}
    seat = {c: pk[c]["seat_acceleration"] for c in CONFIGS}
    rate = {c: oscillation_rate(r[c]["time"], r[c]["seat_acceleration"]) for c in CONFIGS}
    susp = {c: max(pk[c]["rear_right_suspension_rebound"], pk[c]["rear_right_suspension_jounce"]) for c in CONFIGS}
    tire = {c: max(pk[c]["rear_right_tire_extension"], pk[c]["rear_right_tire_compression"]) for c in CONFIGS}
    semi = ("groundhook", "hybrid", "skyhook")
    seats = {"(-0.32, +0.38) right, behind the c.g. (the one used)": (-0.32, 0.38),
             "(-0.32, -0.38) Table 4.1's driver (xd, yd)": (-0.32, -0.38),
             "(+0.32, +0.38) right, ahead of the c.g.": (0.32, 0.38),
             "(+0.32, -0.38) left, ahead of the c.g.": (0.32, -0.38)}
    reductions = {name: 1 - fs.seat_acceleration_peak("hybrid", x, y) / fs.seat_acceleration_peak("passive", x, y)
                  for name, (x, y) in seats.items()}
    loc9, loc10, loc11 = "section 4.3, Fig 4.9", "section 4.3, Fig 4.10", "section 4.3, Fig 4.11"
    loc12, loc13 = "section 4.3, Fig 4.12", "section 4.3, Fig 4.13"
    window = f"chuck hole at 40 km/h, {WINDOW:g} s window"
    claims = [
        Claim("4.3-speed-mph", "4.3", "section 4.3", "a vehicle speed of 40 km/h (i.e., approximately 25 mph)",
              "40 km/h in mph", 40.0 / 1.609344, "mph", kind="about", printed="25"),
        Claim("4.3-front-leaves", "4.3", "section 4.3 on Figs 4.9-4.10",
              "at t = 0.21 s, the right front wheel emerges from the chuck hole",
              "time the right front wheel leaves the hole (3 x 0.76 m at 40 km/h)", timings["front_leaves"], "s",
              printed="0.21"),
        Claim("4.3-rear-enters", "4.3", "section 4.3 on Figs 4.9-4.10",
              "right after, at t = 0.25 s, the rear right wheel enters the chuck hole",
              "time the right rear wheel enters the hole ((lf + lr) at 40 km/h)", timings["rear_enters"], "s",
              printed="0.25"),
        Claim("4.3-pitch-forward-roll-right", "4.3", "section 4.3 on Figs 4.9-4.10",
              "At t = 0, the right front wheel enters the chuck hole. The vehicle therefore pitches forward and rolls "
              "to the right", "number of the four configurations with nose-down pitch (> 0) and right-side-down roll "
              "(< 0) at t = 0.1 s", signs, kind="criterion", criterion=("==", 4),
              note="sign conventions of generated.full_car: positive pitch nose down, positive roll lifts the right side"),
        Claim("4.3-pitch-turns", "4.3", "section 4.3, Fig 4.9",
              "at t = 0.25 s, the rear right wheel enters the chuck hole. The pitch angle therefore starts to decrease",
              "number of the four configurations whose first pitch maximum lies between the front wheel leaving "
              "(0.205 s) and 0.1 s after the rear wheel enters (0.353 s)", turned, kind="criterion", criterion=("==", 4),
              note="first maxima: " + ", ".join(f"{c} {first_max[c]:.3f} s" for c in CONFIGS)),
        Claim("4.3-skyhook-fastest", "4.3", f"{loc9}; {loc10}",
              "except for the skyhook configuration, which results in a fast attenuation of the pitch and roll motions "
              "... and the fastest time to eliminate both the pitch and roll motions",
              f"larger, over pitch and roll, of the skyhook settling time (last time above 5 % of the peak) over the "
              f"fastest other configuration's, {window}",
              max(settle[k]["skyhook"] / min(settle[k][c] for c in CONFIGS if c != "skyhook") for k in ("pitch", "roll")),
              kind="criterion", criterion=("<", 1.0)),
        Claim("4.3-pitch-peak-ranking", "4.3", loc9,
              "it yields the smaller peak pitch angle ... For those criteria, the hybrid configuration comes second, "
              "and the passive configuration third",
              "number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the peak pitch angles",
              in_order(pitch_peak), kind="criterion", criterion=("==", 3)),
        Claim("4.3-roll-peak-ranking", "4.3", loc10,
              "the smaller roll peak angle ... the hybrid configuration comes second, and the passive configuration "
              "third", "number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the peak "
              "roll angles", in_order(roll_peak), kind="criterion", criterion=("==", 3)),
        Claim("4.3-pitch-settling-ranking", "4.3", loc9,
              "and the fastest time to eliminate both the pitch and roll motions. For those criteria, the hybrid "
              "configuration comes second, and the passive configuration third",
              f"number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the pitch settling "
              f"times, {window}", in_order(settle["pitch"]), kind="criterion", criterion=("==", 3),
              note="settling times: " + ", ".join(f"{c} {v:.2f} s" for c, v in settle["pitch"].items())),
        Claim("4.3-roll-settling-ranking", "4.3", loc10,
              "For those criteria, the hybrid configuration comes second, and the passive configuration third",
              f"number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the roll settling "
              f"times, {window}", in_order(settle["roll"]), kind="criterion", criterion=("==", 3),
              note="settling times: " + ", ".join(f"{c} {v:.2f} s" for c, v in settle["roll"].items())),
        Claim("4.3-groundhook-poor", "4.3", f"{loc9}; {loc10}",
              "Clearly, the groundhook configuration yields very poor results for both the pitch and roll angles",
              "smaller of the groundhook peak pitch and peak roll over the passive ones", min(ratio["groundhook"]["pitch"],
                                                                                             ratio["groundhook"]["roll"]),
              kind="criterion", criterion=(">", 1.0),
              note=f"and it settles last: pitch {settle['pitch']['groundhook']:.2f} s, roll {settle['roll']['groundhook']:.2f} s"),
    ]
    for ident, words, printed, config, key in (
        ("4.3-pitch-skyhook", "The skyhook configuration yields a peak pitch angle approximately 35% smaller than the "
         "peak pitch angle obtained with the passive configuration", "0.35", "skyhook", "pitch"),
        ("4.3-pitch-hybrid", "while the hybrid configuration yields a reduction in peak pitch angle of approximately "
         "20%", "0.20", "hybrid", "pitch"),
        ("4.3-roll-skyhook", "The skyhook configuration yields a peak roll angle approximately 40% smaller than the "
         "peak roll angle obtained with the passive configuration", "0.40", "skyhook", "roll"),
        ("4.3-roll-hybrid", "while the hybrid configuration yields a reduction in peak roll angle of approximately 20%",
         "0.20", "hybrid", "roll"),
    ):
        claims.append(Claim(ident, "4.3", loc9 if key == "pitch" else loc10, words,
                            f"peak {key} reduction, {config} vs passive (1 - ratio of peak |{key}|)",
                            1.0 - ratio[config][key], kind="about", printed=printed))
    claims += [
        Claim("4.3-seat-semiactive-smaller", "4.3", loc11,
              "The three semiactive configurations all yield smaller peak accelerations",
              "number of the three semiactive configurations whose peak right-front-seat acceleration is below the "
              "passive one", sum(seat[c] < seat["passive"] for c in semi), kind="criterion", criterion=("==", 3)),
        Claim("4.3-seat-groundhook-slow", "4.3", loc11,
              "However, the vertical acceleration does not die out quickly with the groundhook configuration",
              f"groundhook seat-acceleration settling time over the slowest of the other three, {window}",
              settle["seat_acceleration"]["groundhook"] / max(settle["seat_acceleration"][c] for c in CONFIGS
                                                               if c != "groundhook"),
              kind="criterion", criterion=(">", 1.0)),
        Claim("4.3-seat-skyhook-fast-oscillations", "4.3", loc11,
              "Also, the skyhook configuration yields fast oscillations of the vertical acceleration",
              f"skyhook seat-acceleration sign changes per second after {AFTER} s over the highest of the other three",
              rate["skyhook"] / max(rate[c] for c in CONFIGS if c != "skyhook"), kind="criterion", criterion=(">", 1.0),
              note="rates: " + ", ".join(f"{c} {v:.1f}/s" for c, v in rate.items())),
        Claim("4.3-seat-hybrid-smallest", "4.3", loc11,
              "The hybrid configuration clearly yields the best results. It yields the smallest peak acceleration",
              "hybrid peak seat acceleration over the smallest of the other three", seat["hybrid"] /
              min(seat[c] for c in CONFIGS if c != "hybrid"), kind="criterion", criterion=("<", 1.0)),
        Claim("4.3-seat-hybrid", "4.3", loc11,
              "the reduction of peak acceleration is approximately 50% compared with the passive case",
              "peak right-front-seat acceleration reduction, hybrid vs passive, seat at (-0.32, +0.38) m (x forward, "
              "y right of the c.g.)", 1.0 - ratio["hybrid"]["seat_acceleration"], kind="about", printed="0.50",
              note=("the seat is Table 4.1's (xd, yd) = (-0.32, -0.38) m mirrored to the right side; the thesis does "
                    "not say which seat its 'right front seat, i.e., the passenger seat' is in Table 4.1's frame. The "
                    "other readings give: " + "; ".join(f"{k}: {v:.1%}" for k, v in reductions.items())
                    + ". Every reading is within the thesis's 'approximately' (15 %) except the front-left seat"),
              alternatives=reductions),
        Claim("4.3-rear-suspension-only-groundhook", "4.3", loc12,
              "The only semiactive configuration that yields a smaller peak deflection than the passive suspension is "
              "the groundhook configuration",
              "exceptions to the statement: semiactive configurations other than groundhook whose peak |right-rear "
              "suspension deflection| is below the passive one, plus groundhook if its peak is not",
              sum(susp[c] < susp["passive"] for c in ("hybrid", "skyhook")) + (susp["groundhook"] >= susp["passive"]),
              kind="criterion", criterion=("==", 0),
              note="peaks relative to passive: " + ", ".join(f"{c} {susp[c] / susp['passive']:.3f}" for c in semi)),
        Claim("4.3-rear-suspension-groundhook-slow", "4.3", loc12,
              "However, the deflection of the right rear suspension does not die out quickly with the groundhook "
              "configuration", f"groundhook settling time of the right-rear suspension deflection over the slowest "
              f"other's, {window}", settle["rear_right_suspension"]["groundhook"] /
              max(settle["rear_right_suspension"][c] for c in CONFIGS if c != "groundhook"),
              kind="criterion", criterion=(">", 1.0)),
        Claim("4.3-rear-suspension-skyhook-high", "4.3", loc12,
              "The skyhook configuration yields a high deflection peak",
              "skyhook peak |right-rear suspension deflection| over the highest of the other three",
              susp["skyhook"] / max(susp[c] for c in CONFIGS if c != "skyhook"), kind="criterion", criterion=(">", 1.0)),
        Claim("4.3-rear-suspension-hybrid-best-semiactive", "4.3", loc12,
              "Among the semiactive configurations, the hybrid configuration yields the best results",
              f"integral of the squared right-rear suspension deflection, hybrid over the smaller of groundhook and "
              f"skyhook, {window}", en["rear_right_suspension"]["hybrid"] /
              min(en["rear_right_suspension"][c] for c in ("groundhook", "skyhook")), kind="criterion", criterion=("<", 1.0)),
        Claim("4.3-rear-suspension-hybrid-rebound", "4.3", loc12,
              "Compared to the passive suspension, it yields a slightly higher peak deflection in rebound (extension) "
              "than for a passive suspension", "peak right-rear suspension extension, hybrid over passive",
              ratio["hybrid"]["rear_right_suspension_rebound"], kind="criterion", criterion=(">", 1.0)),
        Claim("4.3-rear-suspension-hybrid-jounce", "4.3", loc12,
              "and a smaller peak deflection in jounce (compression)", "peak right-rear suspension compression, hybrid "
              "over passive", ratio["hybrid"]["rear_right_suspension_jounce"], kind="criterion", criterion=("<", 1.0)),
        Claim("4.3-rear-tire-hybrid-better", "4.3", loc13,
              "The hybrid configuration yields better results than the skyhook and the groundhook configurations",
              f"integral of the squared right-rear tire deflection, hybrid over the smaller of groundhook and skyhook, "
              f"{window}", en["rear_right_tire"]["hybrid"] / min(en["rear_right_tire"][c] for c in ("groundhook", "skyhook")),
              kind="criterion", criterion=("<", 1.0),
              note="peak |tire deflection| relative to passive: " + ", ".join(f"{c} {tire[c] / tire['passive']:.3f}"
                                                                               for c in semi)),
        Claim("4.3-rear-tire-extension-same", "4.3", loc13,
              "It yields approximately the same peak deflection in extension than a passive suspension",
              "peak right-rear tire extension, hybrid over passive", ratio["hybrid"]["rear_right_tire_extension"],
              kind="about", printed="1"),
        Claim("4.3-rear-tire-compression-smaller", "4.3", loc13,
              "but a slightly smaller peak in compression", "peak right-rear tire compression, hybrid over passive",
              ratio["hybrid"]["rear_right_tire_compression"], kind="criterion", criterion=("<", 1.0)),
    ]
    return claims


def appendices() -> list[Claim]:
    """Appendix 2's misprinted coefficients and the Appendix 3 entries that have them right."""
    p = fc.parameters("hybrid")
    A, L = fc.state_matrices("hybrid")
    lf, lr, tf, tr = p["lf"], p["lr"], p["tf"], p["tr"]
    rows = [
        # id, equation words, quantity, engine value, printed-in-A2 value, A3 entry name, A3 words
        ("A2.2-front-spring-arm", "(A2.2)", "I_YY x2' + l_r (K_S2 x5 + K_S3 x6) - l_r (K_S1 x4 + K_S4 x7) ...",
         "pitch-moment arm of the front springs, A[2,4] Iyy / Ks1 (m)", A[1, 3] * p["Iyy"] / p["ks1"], lr,
         "a0204", "a0204 = (ks1*lf)/Iyy", lf),
        ("A2.4-pitch-arm", "(A2.4)", "x4' = x1 - x2 l_r - x3 t_r/2 - x8",
         "coefficient of the pitch rate x2 in x4', A[4,2] (m)", A[3, 1], -lr, "a0402", "a0402 = -lf", -lf),
        ("A2.4-roll-arm", "(A2.4)", "x4' = x1 - x2 l_r - x3 t_r/2 - x8",
         "coefficient of the roll rate x3 in x4', A[4,3] (m)", A[3, 2], -tr / 2, "a0403", "a0403 = -tf/2", -tf / 2),
        ("A2.7-pitch-arm", "(A2.7)", "x7' = x1 - x2 l_r + x3 t_r/2 - x11",
         "coefficient of the pitch rate x2 in x7', A[7,2] (m)", A[6, 1], -lr, "a0702", "a0702 = -lf", -lf),
        ("A2.7-roll-arm", "(A2.7)", "x7' = x1 - x2 l_r + x3 t_r/2 - x11",
         "coefficient of the roll rate x3 in x7', A[7,3] (m)", A[6, 2], tr / 2, "a0703", "a0703 = tf/2", tf / 2),
        ("A2.8-tire-shift", "(A2.8)", "M_U1 x8' + K_U1 [x12 - (t_r/4) ((x_xi1 - x_xi4)/t_f - (x_xi2 - x_xi3)/t_r)] ...",
         "track in the road-twist shift of x12 in the front-left wheel equation, 4 Mu1 tf L[8,1] / Ku1 (m)",
         4 * p["mu1"] * tf * L[7, 0] / p["ku1"], tr, "L0801", "L0801 = ku1/(4*mu1)", tf),
        ("A2.13-velocity-weight", "(A2.13)", "x13' = x9 - 1/4 (3 v_xi2 + v_xi3 + (v_xi1 - v_xi4) t_f/t_r)",
         "weight of (v_xi1 - v_xi4) in x13', -4 L[13,5]", -4 * L[12, 4], tf / tr, "L1305", "L1305 = -tr/(4*tf)", tr / tf),
        ("A2.14-velocity-weight", "(A2.14)", "x14' = x10 - 1/4 (3 v_xi3 + v_xi2 - (v_xi1 - v_xi4) t_f/t_r)",
         "weight of (v_xi1 - v_xi4) in x14', 4 L[14,5]", 4 * L[13, 4], tf / tr, "L1405", "L1405 = tr/(4*tf)", tr / tf),
    ]
    claims = []
    for ident, eq, words, quantity, engine, printed_a2, entry, words_a3, printed_a3 in rows:
        claims.append(Claim(
            ident, "A2", f"Appendix 2, {eq}", words, f"relative difference between the engine's {quantity} = "
            f"{engine:.6g} and the printed symbol's value {printed_a2:.6g}", abs(engine / printed_a2 - 1),
            kind="criterion", criterion=("<=", 1e-12),
            note=(f"the engine's coefficient is {engine:.6g}, the printed one {printed_a2:.6g}; Appendix 3 has it "
                  f"right ({words_a3}, record A3-{entry}), as does the geometry of Table 4.1 (front corners at lf, "
                  "tf/2; x12 shifted by tf/4 in (4.2); x13, x14 by tr/4 in (4.3)-(4.4)); checked in the tests "
                  "against an independent absolute-coordinate model")))
        claims.append(Claim(
            f"A3-{entry}", "A3", f"Appendix 3, {entry}", words_a3,
            f"relative difference between the engine's {quantity} and the printed entry's value {printed_a3:.6g}",
            abs(engine / printed_a3 - 1), kind="criterion", criterion=("<=", 1e-12)))
    return claims


def claims() -> list[Claim]:
    """The chapter 4 claims in thesis order."""
    return chapter_4_model() + chapter_4_periodic() + chapter_4_chuck_hole()
