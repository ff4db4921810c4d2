"""Chapter 4 of the thesis (the full car): its claims decided by the engine (the words:
:mod:`studies.quotes.chapter_4`; Appendices 2 and 3 are in :mod:`studies.claims_appendices`).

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
from .claims import Claim, claim
from .claims_grids import WS, WU, band_peak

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
    claims = []
    for corner, where in (("1", "front"), ("2", "rear")):
        cs = p["cs" + corner]
        claims.append(claim(f"4.1-coff-{where}",
                            f"the rule Coff = 0.2 Cs applied to the {where} passive damping Cs = {cs:g} N s/m of section "
                            "4.1 (the model's passive value), against the off-state damping Table 4.1 prints",
                            0.2 * cs, "N s/m"))
        claims.append(claim(f"4.1-con-{where}",
                            f"the rule Con = 2.2 Cs applied to the {where} passive damping Cs = {cs:g} N s/m of section "
                            "4.1, against the on-state damping Table 4.1 prints", 2.2 * cs, "N s/m"))
    A, L = fc.state_matrices("passive")
    claims.append(claim("4.1-fourteen-states",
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
    claims.append(claim("4.1-front-right-tire-relation",
                        "largest difference between (4.1) applied to the engine's states and the integral of "
                        "x11 - v_xi4, relative to its largest value, 3 periodic inputs, 4 configurations, 201 "
                        "frequencies 0.1-200 rad/s", worst, kind="criterion", criterion=("<=", 1e-10)))
    load = {"1": p["lr"] / (p["lf"] + p["lr"]) / 2 * p["ms"], "2": p["lf"] / (p["lf"] + p["lr"]) / 2 * p["ms"]}
    for corner, where, text in (("1", "front", "0.169"), ("2", "rear", "0.227")):
        cs, ks = p[f"cs{corner}"], p[f"ks{corner}"]
        engine = cs / (2 * math.sqrt(ks * load[corner]))
        half = cs / (2 * math.sqrt(ks * p["ms"] / 2))
        quarter_ = cs / (2 * math.sqrt(ks * p["ms"] / 4))
        claims.append(claim(
            f"4.2-zeta-{where}", f"passive damping ratio cs/(2 sqrt(ks m)) of a {where} corner with m its static "
            "load (from lf, lr)", engine,
            note=(f"reading taken: the mass of a corner is its static load. A {where} corner carries "
                  f"{load[corner]:.0f} kg of the sprung mass (static load from lf, lr), giving "
                  f"{engine:.3f}; the printed {text} is the other reading, cs/(2 sqrt(ks ms/2)) = {half:.3f}, half the whole sprung mass "
                  f"on one corner (the four corners would carry twice the car); a quarter of it per corner gives "
                  f"{quarter_:.3f}; recomputed in the tests from the axle loads"),
            alternatives={"half the sprung mass per corner (the thesis)": half,
                          "a quarter of the sprung mass per corner": quarter_}))
    return claims


def chapter_4_periodic() -> list[Claim]:
    claims = []
    decoupled = max(fs.roll_cross_coupling(c, OMEGA_FULL[::10]) for c in CONFIGS)
    claims.append(claim("4.2-roll-decoupled",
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
    same_best = sum(a[0] == b[0] for a, b in rank.values())
    claims.append(claim(
        "4.2-fig4.2-4.3-same-conclusions", "number of the three responses (acceleration, suspension, tire deflection) for which the "
        "quarter car B and the full car (heave input) rank the four configurations alike by mean square", same,
        kind="criterion", criterion=("==", 3),
        note=("reading taken: the same conclusions as the same ranking of the four configurations. "
              + "; ".join(f"{k}: quarter car {' < '.join(a)}, full car {' < '.join(b)}" for k, (a, b) in rank.items())
              + f". Read as the same best configuration, it holds for {same_best} of 3 (hybrid); checked in the tests "
                "with an independent absolute-coordinate full-car model"),
        alternatives={"responses with the same best configuration (the other reading)": same_best}))
    p = fc.parameters("passive")
    loads = {"1": p["lr"] / (p["lf"] + p["lr"]) / 2 * p["ms"], "2": p["lf"] / (p["lf"] + p["lr"]) / 2 * p["ms"]}
    body = {c: math.sqrt(p[f"ks{c}"] / loads[c]) for c in loads}
    hop = {c: math.sqrt((p[f"ks{c}"] + p[f"ku{c}"]) / p[f"mu{c}"]) for c in loads}
    claims.append(claim(
        "4.2-corners-differ",
        "smaller of the rear-to-front ratios of the corners' body frequency sqrt(Ks/m) (m the static corner load) "
        "and wheel-hop frequency sqrt((Ks + Ku)/Mu), Table 4.1: above 1, the four quarter cars do not share a "
        "frequency", min(body["2"] / body["1"], hop["2"] / hop["1"]), kind="criterion", criterion=(">", 1.0),
        note=(f"body {body['1']:.2f} rad/s front, {body['2']:.2f} rear; wheel hop {hop['1']:.2f} front, "
              f"{hop['2']:.2f} rear; that this 'creates an averaging effect' is an explanation, not checked "
              "(record 4.2-averaging-effect)")))
    for kind in KINDS:
        lower, fails = 0, []
        for c in CONFIGS:
            f, q = periodic(c, "heave")[f"heave_{kind}"], quarter(c)[f"heave_{kind}"]
            for label, w0 in (("ws", WS), ("wu", WU)):
                ratio = band_peak(OMEGA_FULL, f, w0) / band_peak(OMEGA_FULL, q, w0)
                if ratio < 1:
                    lower += 1
                else:
                    fails.append(f"{c} near {label}: {ratio:.3f}")
        claims.append(claim(
            f"4.2-peaks-lower-full-{kind}",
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
        claim("4.2-hybrid-best-acceleration",
              "rms heave acceleration of the hybrid full car over the lowest of the other three (heave input)",
              rms["hybrid"]["acceleration"] / min(rms[c]["acceleration"] for c in CONFIGS if c != "hybrid"),
              kind="criterion", criterion=("<", 1.0),
              note=(f"'by far': {1 - rms['hybrid']['acceleration'] / rms['skyhook']['acceleration']:.0%} below skyhook, "
                    f"{1 - rms['hybrid']['acceleration'] / rms['passive']['acceleration']:.0%} below the passive car")),
        claim("4.2-hybrid-compromise-deflections",
              "larger of the hybrid's rms heave suspension and tire deflection over the lowest of the four (within "
              "15 %: a good compromise)",
              max(rms["hybrid"][k] / min(rms[c][k] for c in CONFIGS) for k in ("suspension", "tire")),
              kind="criterion", criterion=("<=", 1.15), hedged=True),
        claim("4.2-skyhook-low-near-ws",
              "number of the three heave quantities whose peak near ws is lowest with skyhook",
              sum(band["skyhook"][k][0] <= min(band[c][k][0] for c in CONFIGS) for k in KINDS),
              kind="criterion", criterion=("==", 3)),
        claim("4.2-skyhook-high-near-wu",
              "number of the three heave quantities whose peak near wu is higher with skyhook than with the passive car",
              sum(band["skyhook"][k][1] > band["passive"][k][1] for k in KINDS), kind="criterion", criterion=("==", 3)),
        claim("4.2-groundhook-low-near-wu",
              "number of the three heave quantities whose peak near wu is lowest with groundhook",
              sum(band["groundhook"][k][1] <= min(band[c][k][1] for c in CONFIGS) for k in KINDS),
              kind="criterion", criterion=("==", 3)),
        claim("4.2-groundhook-high-near-ws",
              "smallest ratio, over the three heave quantities, of the groundhook peak near ws to the passive one",
              min(band["groundhook"][k][0] / band["passive"][k][0] for k in KINDS), kind="criterion", criterion=(">", 1.0)),
        claim("4.2-groundhook-low-frequency-suspension",
              "largest ratio of the groundhook heave suspension deflection to the smaller of skyhook's and hybrid's, "
              "0.1-1 rad/s", float(np.max(heave_low["groundhook"]["suspension"] /
                                          np.minimum(heave_low["skyhook"]["suspension"], heave_low["hybrid"]["suspension"]))),
              kind="criterion", criterion=("<", 1.0)),
        claim("4.2-passive-low-frequency",
              "largest ratio passive / hybrid of the heave suspension and tire deflections, 0.1-1 rad/s",
              max(float(np.max(heave_low["passive"][k] / heave_low["hybrid"][k])) for k in ("suspension", "tire")),
              kind="criterion", criterion=("<", 1.0)),
        claim("4.2-hybrid-best-rms", "number of the three rms (heave input) for which the hybrid full car is lowest",
              sum(best[k] == "hybrid" for k in KINDS), kind="criterion", criterion=("==", 3)),
    ]
    for input_name in ("pitch", "roll"):
        agree = []
        for k in KINDS:
            ref = np.argsort(np.array([np.abs(periodic(c, "heave")[f"heave_{k}"]) for c in CONFIGS]), axis=0)
            other = np.argsort(np.array([np.abs(periodic(c, input_name)[f"{input_name}_{k}"]) for c in CONFIGS]), axis=0)
            agree.append(float(np.mean(np.all(ref == other, axis=0))))
        claims.append(claim(
            f"4.2-{input_name}-similar-to-heave",
            f"smallest share, over acceleration, suspension and tire deflection, of the 0.1-200 rad/s grid where the "
            f"four configurations are in the same order for the {input_name} input as for the heave input "
            "(similar: at most frequencies)", min(agree), kind="criterion", criterion=(">", 0.5), hedged=True,
            note="by quantity: " + ", ".join(f"{k} {a:.0%}" for k, a in zip(KINDS, agree))))
    cross = {c: [h2(c, "heave")[f"pitch_{k}"] for k in KINDS] + [h2(c, "pitch")[f"heave_{k}"] for k in KINDS]
             for c in CONFIGS}
    claims.append(claim(
        "4.2-hybrid-least-coupling", "number of the six cross mean squares (pitch quantities under the heave input, "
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
    window = f"chuck hole at 40 km/h, {WINDOW:g} s window"
    roll_changes = {}
    for c in CONFIGS:
        keep = r[c]["time"] > AFTER
        s = np.sign(r[c]["roll"][keep])
        s = s[s != 0]
        roll_changes[c] = int(np.sum(s[1:] != s[:-1]))
    claims = [
        claim("4.3-speed-mph",
              "40 km/h in mph", 40.0 / 1.609344, "mph", kind="about"),
        claim("4.3-front-leaves",
              "time the right front wheel leaves the hole (3 x 0.76 m at 40 km/h)", timings["front_leaves"], "s"),
        claim("4.3-rear-enters",
              "time the right rear wheel enters the hole ((lf + lr) at 40 km/h)", timings["rear_enters"], "s"),
        claim("4.3-pitch-forward-roll-right",
              "number of the four configurations with nose-down pitch (> 0) and right-side-down roll "
              "(< 0) at t = 0.1 s", signs, kind="criterion", criterion=("==", 4),
              note="sign conventions of generated.full_car: positive pitch nose down, positive roll lifts the right side"),
        claim("4.3-pitch-turns",
              "number of the four configurations whose first pitch maximum lies between the front wheel leaving "
              "(0.205 s) and 0.1 s after the rear wheel enters (0.353 s)", turned, kind="criterion", criterion=("==", 4),
              note="first maxima: " + ", ".join(f"{c} {first_max[c]:.3f} s" for c in CONFIGS)),
        claim("4.3-roll-oscillates",
              "number of the three configurations other than skyhook whose roll angle changes sign at least twice "
              f"after {AFTER} s, {window}", sum(roll_changes[c] >= 2 for c in CONFIGS if c != "skyhook"),
              kind="criterion", criterion=("==", 3),
              note=("sign changes after " + f"{AFTER} s: " + ", ".join(f"{c} {roll_changes[c]}" for c in CONFIGS)
                    + "; whether the roll 'starts to increase' depends on a sign convention the thesis does not state "
                    "(record 4.3-roll-increases)")),
        claim("4.3-skyhook-fastest",
              f"larger, over pitch and roll, of the skyhook settling time (last time above 5 % of the peak) over the "
              f"fastest other configuration's, {window}",
              max(settle[k]["skyhook"] / min(settle[k][c] for c in CONFIGS if c != "skyhook") for k in ("pitch", "roll")),
              kind="criterion", criterion=("<", 1.0)),
        claim("4.3-pitch-peak-ranking",
              "number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the peak pitch angles",
              in_order(pitch_peak), kind="criterion", criterion=("==", 3)),
        claim("4.3-roll-peak-ranking",
              "number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the peak "
              "roll angles", in_order(roll_peak), kind="criterion", criterion=("==", 3)),
        claim("4.3-pitch-settling-ranking",
              f"number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the pitch settling "
              f"times, {window}", in_order(settle["pitch"]), kind="criterion", criterion=("==", 3),
              note="settling times: " + ", ".join(f"{c} {v:.2f} s" for c, v in settle["pitch"].items())),
        claim("4.3-roll-settling-ranking",
              f"number of the three orderings skyhook < hybrid < passive < groundhook satisfied by the roll settling "
              f"times, {window}", in_order(settle["roll"]), kind="criterion", criterion=("==", 3),
              note="settling times: " + ", ".join(f"{c} {v:.2f} s" for c, v in settle["roll"].items())),
        claim("4.3-groundhook-poor",
              "smaller of the groundhook peak pitch and peak roll over the passive ones", min(ratio["groundhook"]["pitch"],
                                                                                             ratio["groundhook"]["roll"]),
              kind="criterion", criterion=(">", 1.0),
              note=f"and it settles last: pitch {settle['pitch']['groundhook']:.2f} s, roll {settle['roll']['groundhook']:.2f} s"),
    ]
    for ident, config, key in (("4.3-pitch-skyhook", "skyhook", "pitch"), ("4.3-pitch-hybrid", "hybrid", "pitch"),
                               ("4.3-roll-skyhook", "skyhook", "roll"), ("4.3-roll-hybrid", "hybrid", "roll")):
        claims.append(claim(ident,
                            f"peak {key} reduction, {config} vs passive (1 - ratio of peak |{key}|)",
                            1.0 - ratio[config][key], kind="about"))
    claims += [
        claim("4.3-seat-semiactive-smaller",
              "number of the three semiactive configurations whose peak right-front-seat acceleration is below the "
              "passive one", sum(seat[c] < seat["passive"] for c in semi), kind="criterion", criterion=("==", 3)),
        claim("4.3-seat-groundhook-slow",
              f"groundhook seat-acceleration settling time over the slowest of the other three, {window}",
              settle["seat_acceleration"]["groundhook"] / max(settle["seat_acceleration"][c] for c in CONFIGS
                                                               if c != "groundhook"),
              kind="criterion", criterion=(">", 1.0)),
        claim("4.3-seat-skyhook-fast-oscillations",
              f"skyhook seat-acceleration sign changes per second after {AFTER} s over the highest of the other three",
              rate["skyhook"] / max(rate[c] for c in CONFIGS if c != "skyhook"), kind="criterion", criterion=(">", 1.0),
              note="rates: " + ", ".join(f"{c} {v:.1f}/s" for c, v in rate.items())),
        claim("4.3-seat-hybrid-smallest",
              "hybrid peak seat acceleration over the smallest of the other three", seat["hybrid"] /
              min(seat[c] for c in CONFIGS if c != "hybrid"), kind="criterion", criterion=("<", 1.0)),
        claim("4.3-seat-hybrid",
              "peak right-front-seat acceleration reduction, hybrid vs passive, seat at (-0.32, +0.38) m (x forward, "
              "y right of the c.g.)", 1.0 - ratio["hybrid"]["seat_acceleration"], kind="about",
              note=("the seat is Table 4.1's (xd, yd) = (-0.32, -0.38) m mirrored to the right side; the thesis does "
                    "not say which seat its 'right front seat, i.e., the passenger seat' is in Table 4.1's frame. The "
                    "other readings give: " + "; ".join(f"{k}: {v:.1%}" for k, v in reductions.items())
                    + ". Every reading is within the thesis's 'approximately' (15 %) except the front-left seat"),
              alternatives=reductions),
        claim("4.3-rear-suspension-only-groundhook",
              "exceptions to the statement: semiactive configurations other than groundhook whose peak |right-rear "
              "suspension deflection| is below the passive one, plus groundhook if its peak is not",
              sum(susp[c] < susp["passive"] for c in ("hybrid", "skyhook")) + (susp["groundhook"] >= susp["passive"]),
              kind="criterion", criterion=("==", 0),
              note="peaks relative to passive: " + ", ".join(f"{c} {susp[c] / susp['passive']:.3f}" for c in semi)),
        claim("4.3-rear-suspension-groundhook-slow",
              f"groundhook settling time of the right-rear suspension deflection over the slowest "
              f"other's, {window}", settle["rear_right_suspension"]["groundhook"] /
              max(settle["rear_right_suspension"][c] for c in CONFIGS if c != "groundhook"),
              kind="criterion", criterion=(">", 1.0)),
        claim("4.3-rear-suspension-skyhook-high",
              "skyhook peak |right-rear suspension deflection| over the highest of the other three",
              susp["skyhook"] / max(susp[c] for c in CONFIGS if c != "skyhook"), kind="criterion", criterion=(">", 1.0)),
        claim("4.3-rear-suspension-hybrid-best-semiactive",
              f"integral of the squared right-rear suspension deflection, hybrid over the smaller of groundhook and "
              f"skyhook, {window}", en["rear_right_suspension"]["hybrid"] /
              min(en["rear_right_suspension"][c] for c in ("groundhook", "skyhook")), kind="criterion", criterion=("<", 1.0)),
        claim("4.3-rear-suspension-hybrid-rebound", "peak right-rear suspension extension, hybrid over passive",
              ratio["hybrid"]["rear_right_suspension_rebound"], kind="criterion", criterion=(">", 1.0)),
        claim("4.3-rear-suspension-hybrid-jounce", "peak right-rear suspension compression, hybrid "
              "over passive", ratio["hybrid"]["rear_right_suspension_jounce"], kind="criterion", criterion=("<", 1.0)),
        claim("4.3-rear-tire-hybrid-better",
              f"integral of the squared right-rear tire deflection, hybrid over the smaller of groundhook and skyhook, "
              f"{window}", en["rear_right_tire"]["hybrid"] / min(en["rear_right_tire"][c] for c in ("groundhook", "skyhook")),
              kind="criterion", criterion=("<", 1.0),
              note="peak |tire deflection| relative to passive: " + ", ".join(f"{c} {tire[c] / tire['passive']:.3f}"
                                                                               for c in semi)),
        claim("4.3-rear-tire-extension-same",
              "peak right-rear tire extension, hybrid over passive", ratio["hybrid"]["rear_right_tire_extension"],
              kind="about"),
        claim("4.3-rear-tire-compression-smaller", "peak right-rear tire compression, hybrid over passive",
              ratio["hybrid"]["rear_right_tire_compression"], kind="criterion", criterion=("<", 1.0)),
    ]
    return claims


#: Speeds of the random-road records, km/h (isotropic tracks, the wheelbase delay).
ROAD_SPEEDS_KMH = (40.0, 60.0, 80.0, 100.0, 120.0)

#: The corners of ``generated.full_car`` in its output names.
CORNER_NAMES = ("front_left", "rear_left", "rear_right", "front_right")


@functools.lru_cache(maxsize=None)
def random_road(config):
    """Rms at ``S0 = 1`` (any ISO 8608 class: the ratios do not depend on it) of ``config``
    on isotropic tracks at :data:`ROAD_SPEEDS_KMH`: heave acceleration, pitch, roll and the
    worst corner's suspension and tire deflection (``generated.full_car.mean_square``)."""
    from .full_car_random_road import car

    names = ["heave_acceleration", "pitch", "roll", *(f"{c}_suspension" for c in CORNER_NAMES),
             *(f"{c}_tire" for c in CORNER_NAMES)]
    ms = fc.mean_square(**car(config), speed=np.array(ROAD_SPEEDS_KMH) / 3.6, tracks="isotropic", responses=names)
    return {"heave_acceleration": np.sqrt(ms["heave_acceleration"]), "pitch": np.sqrt(ms["pitch"]),
            "roll": np.sqrt(ms["roll"]),
            "suspension": np.sqrt(np.max([ms[f"{c}_suspension"] for c in CORNER_NAMES], axis=0)),
            "tire": np.sqrt(np.max([ms[f"{c}_tire"] for c in CORNER_NAMES], axis=0))}


def chapter_4_random_road() -> list[Claim]:
    """Section 4.2's rms ranking and section 4.3's pitch/roll ranking on an ISO 8608 road
    (issue 24): the thesis decided them on a heave input and a chuck hole."""
    rms = {c: random_road(c) for c in CONFIGS}
    speeds = ", ".join(f"{v:g}" for v in ROAD_SPEEDS_KMH)
    where = (f"isotropic tracks (Dodds and Robson 1973, generated.full_car.mean_square), the rear wheels a wheelbase "
             f"behind, at {speeds} km/h (any ISO 8608 class)")
    kinds = {"heave_acceleration": "sprung-mass heave acceleration", "suspension": "worst-corner suspension travel",
             "tire": "worst-corner tire deflection"}
    lowest = {k: [min(CONFIGS, key=lambda c: rms[c][k][i]) for i in range(len(ROAD_SPEEDS_KMH))] for k in kinds}
    best = sum(all(c == "hybrid" for c in lowest[k]) for k in kinds)

    def ratios(config, k):
        return "/".join(f"{x:.3f}" for x in rms[config][k] / rms["passive"][k])

    note = ("on the random road the hybrid is lowest in "
            + "; ".join(f"{kinds[k]} at {sum(c == 'hybrid' for c in lowest[k])} of {len(ROAD_SPEEDS_KMH)} speeds "
                        f"(lowest: {', '.join(lowest[k])})" for k in kinds)
            + f". Over passive, hybrid: heave acceleration {ratios('hybrid', 'heave_acceleration')}, suspension "
              f"{ratios('hybrid', 'suspension')}, tire {ratios('hybrid', 'tire')}; skyhook heave acceleration "
              f"{ratios('skyhook', 'heave_acceleration')}. On the thesis's heave input (record 4.2-hybrid-best-rms, "
              "no wheelbase delay, no roll) the hybrid is lowest in all three; on the random road the skyhook's heave "
              "acceleration is below the hybrid's at most speeds, the hybrid still far below passive "
              "(studies/full_car_random_road.py)")
    order = ("skyhook", "hybrid", "passive", "groundhook")
    ranked = {k: all(all(rms[a][k][i] < rms[b][k][i] for a, b in zip(order, order[1:]))
                     for i in range(len(ROAD_SPEEDS_KMH))) for k in ("pitch", "roll")}
    return [
        claim("4.2-hybrid-best-rms-random-road",
              f"number of the three rms ({', '.join(kinds.values())}) for which the hybrid full car is the lowest of "
              f"the four configurations at every speed, {where}", best, kind="criterion", criterion=("==", 3),
              note=note),
        claim("4.3-pitch-roll-ranking-random-road",
              f"number of the two rms angles (pitch, roll) ordered skyhook < hybrid < passive < groundhook at every "
              f"speed, {where}", sum(ranked.values()), kind="criterion", criterion=("==", 2),
              note=("the chuck-hole ranking holds for the rms on the random road; over passive, pitch: skyhook "
                    f"{ratios('skyhook', 'pitch')}, hybrid {ratios('hybrid', 'pitch')}, groundhook "
                    f"{ratios('groundhook', 'pitch')}; roll: skyhook {ratios('skyhook', 'roll')}, hybrid "
                    f"{ratios('hybrid', 'roll')}, groundhook {ratios('groundhook', 'roll')}")),
    ]
