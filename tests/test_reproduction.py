"""Every record of the reproduction table, recomputed by an independent path.

Nothing here reads results/reproduction.json for the engine values: each record's
``engine`` is recomputed from the physics (tests/reference.py for the quarter car,
an absolute-coordinate eigenproblem, SciPy minimisation, solve_ivp for the chuck
hole) and compared with what studies.reproduction produces; the checked-in JSON must
then equal a fresh run.
"""
import functools
import json
import math
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg
from scipy.integrate import solve_ivp
from scipy.optimize import minimize, minimize_scalar

import reference
from generated import full_car as fc
from studies import reproduction

ROOT = Path(__file__).resolve().parent.parent
RECORDS = {r["id"]: r for r in reproduction.records()}
TABLE_3_1 = reference.table_3_1()
CAR = tuple(TABLE_3_1[k] for k in ("ms", "mu", "ks", "ku"))
CRITICAL = 2 * math.sqrt(TABLE_3_1["ks"] * TABLE_3_1["ms"])
HZ = 1 / (2 * math.pi)


def lyap(name, *car):
    return reference.mean_square_lyapunov(name, *car)


def modes(ms, mu, ks, ku):
    """Undamped natural frequencies (rad/s) from the eigenvalues of M^-1 K, (2.1)."""
    M = np.diag([ms, mu])
    K = np.array([[ks, -ks], [-ks, ks + ku]])
    return np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(M, K)).real))


TABLE_2_1_SI = (950 * 0.45359237, 100 * 0.45359237, 200 * 4.4482216152605 / 0.0254, 1085 * 4.4482216152605 / 0.0254)


def passive_optimum(name, weights=None):
    res = minimize_scalar(lambda lc: lyap(name, *CAR, math.exp(lc), math.exp(lc), 0.5),
                          bounds=(math.log(10), math.log(1e6)), method="bounded", options={"xatol": 1e-11})
    return math.exp(res.x)


def best_alpha(name):
    car = CAR + (0.05 * CRITICAL, 0.55 * CRITICAL)
    res = minimize_scalar(lambda a: lyap(name, *car, a), bounds=(0, 1), method="bounded", options={"xatol": 1e-11})
    return res.x


def peak_gain(cs):
    def neg(w):
        return -abs(reference.frequency_response("acceleration", np.array([w]), *CAR, cs, cs, 0.5)[0])
    omega = np.geomspace(0.1, 1e3, 4001)
    h = np.abs(reference.frequency_response("acceleration", omega, *CAR, cs, cs, 0.5))
    i = int(np.argmax(h))
    return -minimize_scalar(neg, bounds=(omega[i - 1], omega[i + 1]), method="bounded", options={"xatol": 1e-12}).fun


@functools.lru_cache(maxsize=None)
def hybrid_best_fractions():
    """Share of the Figs 5.5-5.7 grid where alpha = 0.5 beats 0 and 1, one Lyapunov
    solve (all outputs) per grid point and alpha."""
    names = ("acceleration", "suspension", "tire")
    wins = dict.fromkeys(names, 0)
    for zd in np.linspace(0.1, 0.6, 200):
        for zo in np.linspace(0.01, 0.1, 200):
            coff, con = zo * CRITICAL, (zo + zd) * CRITICAL
            values = []
            for a in (0.0, 0.5, 1.0):
                A, B, outputs = reference.state_space(*CAR, coff, con, a)
                P = scipy.linalg.solve_continuous_lyapunov(A, -np.outer(B, B))
                values.append({n: outputs[n][0] @ P @ outputs[n][0] for n in names})
            for n in names:
                wins[n] += values[1][n] < values[0][n] and values[1][n] < values[2][n]
    return {n: w / 200**2 for n, w in wins.items()}


def road_holding_zeta_on():
    def J(p):
        coff, dc = math.exp(p[0]), math.exp(p[1])
        return lyap("tire", *CAR, coff, coff + dc, 0.5)
    res = minimize(J, (math.log(800.0), math.log(2000.0)), method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-16, "maxiter": 5000})
    coff, dc = np.exp(res.x)
    return (coff + dc) / CRITICAL


# --- the chuck hole with a second integrator ----------------------------------------

SPEED = 40 / 3.6
LEG, DEPTH = 0.76, 0.05


def road(x):
    """Road height (m) at distance x (m) past the hole's start: down, flat, up."""
    return np.interp(x, [0, LEG, 2 * LEG, 3 * LEG], [0, -DEPTH, -DEPTH, 0], left=0.0, right=0.0)


def road_rate(x):
    return np.select([(x >= 0) & (x < LEG), (x >= 2 * LEG) & (x < 3 * LEG)], [-DEPTH * SPEED / LEG, DEPTH * SPEED / LEG], 0.0)


def chuck_hole_peaks(config, t_end=2.0):
    p = fc.parameters(config)
    delay = (p["lf"] + p["lr"]) / SPEED
    A, L = fc.state_matrices(config)
    out = fc.output_matrices(config)

    def inputs(t):
        # right side only: corners 3 (rear right, delayed) and 4 (front right)
        x = np.array([0.0, 0.0, road(SPEED * (t - delay)), road(SPEED * t)])
        v = np.array([0.0, 0.0, road_rate(SPEED * (t - delay)), road_rate(SPEED * t)])
        return np.concatenate([x, v])

    breaks = sorted({0.0, t_end} | {k * LEG / SPEED + d for k in range(4) for d in (0.0, delay)})
    breaks = [b for b in breaks if 0 <= b <= t_end]
    ts, xs = [], []
    state = np.zeros(14)
    for a, b in zip(breaks, breaks[1:]):
        sol = solve_ivp(lambda t, x: A @ x + L @ inputs(t), (a, b), state, method="DOP853", rtol=1e-11, atol=1e-14,
                        dense_output=True)
        grid = np.linspace(a, b, 400)
        ts.append(grid)
        xs.append(sol.sol(grid))
        state = sol.y[:, -1]
    t = np.concatenate(ts)
    x = np.concatenate(xs, axis=1)
    xi = np.array([inputs(ti) for ti in t]).T
    peaks = {}
    for key, row in (("pitch", "pitch"), ("roll", "roll"), ("seat_acceleration", "passenger_seat_acceleration")):
        C, D = out[row]
        peaks[key] = float(np.max(np.abs(C @ x + D @ xi)))
    return peaks


@pytest.fixture(scope="module")
def chuck_hole():
    return {config: chuck_hole_peaks(config) for config in ("passive", "hybrid", "skyhook")}


def reduction(chuck_hole, config, key):
    return 1 - chuck_hole[config][key] / chuck_hole["passive"][key]


INDEPENDENT = {
    "2.2-fn1": lambda: modes(*TABLE_2_1_SI)[0] * HZ,
    "2.2-fn2": lambda: modes(*TABLE_2_1_SI)[1] * HZ,
    "3.3-ws": lambda: math.sqrt(16000 / 240),
    "3.3-ws-hz": lambda: math.sqrt(16000 / 240) * HZ,
    "3.3-wu": lambda: math.sqrt(160000 / 36),
    "3.3-wu-hz": lambda: math.sqrt(160000 / 36) * HZ,
    "3.3-rm": lambda: 36 / 240,
    "3.3-rk": lambda: 160000 / 16000,
    **{f"3.3-{n}-zeta-s": (lambda c=c: c / CRITICAL) for n, c in (("A", 196), ("B", 980), ("C", 3920))},
    **{f"3.3-{n}-zeta-on": (lambda c=c: c / CRITICAL) for n, c in (("A", 431.2), ("B", 2156), ("C", 8624))},
    **{f"3.3-{n}-zeta-off": (lambda c=c: c / CRITICAL) for n, c in (("A", 39.2), ("B", 196), ("C", 784))},
    "3.4-acceleration": lambda: math.sqrt(lyap("acceleration", *CAR, 196, 2156, 0.5) / lyap("acceleration", *CAR, 980, 980, 0.5)),
    "4.1-coff-front": lambda: 0.2 * 1290,
    "4.1-con-front": lambda: 2.2 * 1290,
    "4.1-coff-rear": lambda: 0.2 * 1620,
    "4.1-con-rear": lambda: 2.2 * 1620,
    # static axle loads: front axle carries lr/(lf+lr) of the sprung mass
    "4.2-zeta-front": lambda: 1290 / (2 * math.sqrt(19960 * 1460 * 1.803 / 2.814 / 2)),
    "4.2-zeta-rear": lambda: 1620 / (2 * math.sqrt(17500 * 1460 * 1.011 / 2.814 / 2)),
    "4.3-speed-mph": lambda: 40 / 1.609344,
    "4.3-front-leaves": lambda: 3 * 0.76 / SPEED,
    "4.3-rear-enters": lambda: (1.011 + 1.803) / SPEED,
    "2.5-comfort-cs": lambda: passive_optimum("acceleration"),
    "5.3.2-cs-980-zeta": lambda: 980 / CRITICAL,
    **{f"5.2-cs-{n}": (lambda n=n: passive_optimum(n)) for n in
       ("acceleration", "tire", "sprung_velocity", "unsprung_velocity", "unsprung_acceleration")},
    **{f"5.2-zeta-{n}": (lambda n=n: passive_optimum(n) / CRITICAL) for n in
       ("acceleration", "tire", "sprung_velocity", "unsprung_velocity", "unsprung_acceleration")},
    "5.3.3-peak-ratio": lambda: peak_gain(passive_optimum("acceleration")) / peak_gain(passive_optimum("tire")),
    **{f"5.4.2-alpha-{n}": (lambda n=n: best_alpha(n)) for n in ("acceleration", "suspension", "tire")},
    **{f"5.4.1-hybrid-best-{n}": (lambda n=n: hybrid_best_fractions()[n]) for n in ("acceleration", "suspension", "tire")},
    "5.4.1-road-holding-optimum": road_holding_zeta_on,
}

CHUCK_HOLE = {
    "4.3-pitch-skyhook": ("skyhook", "pitch"),
    "4.3-pitch-hybrid": ("hybrid", "pitch"),
    "4.3-roll-skyhook": ("skyhook", "roll"),
    "4.3-roll-hybrid": ("hybrid", "roll"),
    "4.3-seat-hybrid": ("hybrid", "seat_acceleration"),
}

#: How closely each independent path can agree (minimisation and quadrature tolerances).
TOLERANCE = {"5.2": 1e-6, "2.5": 1e-6, "5.4.2": 1e-6, "5.4.1-road": 1e-4, "5.3.3": 1e-6, "4.3-p": 1e-6,
             "4.3-r": 1e-6, "4.3-s": 1e-6}


def tolerance(ident):
    for prefix, tol in TOLERANCE.items():
        if ident.startswith(prefix):
            return tol
    return 1e-12


def test_there_are_at_least_40_records_and_each_has_an_independent_check():
    assert len(RECORDS) >= 40
    assert set(RECORDS) == set(INDEPENDENT) | set(CHUCK_HOLE)


@pytest.mark.parametrize("ident", sorted(INDEPENDENT))
def test_record_engine_value_is_recomputed_independently(ident):
    expected = INDEPENDENT[ident]()
    assert RECORDS[ident]["engine"] == pytest.approx(expected, rel=tolerance(ident), abs=1e-12)


@pytest.mark.parametrize("ident", sorted(CHUCK_HOLE))
def test_chuck_hole_record_is_recomputed_with_a_second_integrator(ident, chuck_hole):
    config, key = CHUCK_HOLE[ident]
    assert RECORDS[ident]["engine"] == pytest.approx(reduction(chuck_hole, config, key), rel=1e-5)


def test_records_follow_the_schema():
    for r in RECORDS.values():
        assert set(r) >= {"id", "section", "quantity", "thesis", "engine", "rel_diff", "status"}
        assert r["status"] in ("agrees", "approximate", "differs")
        assert isinstance(r["engine"], float) and math.isfinite(r["engine"])
        assert isinstance(r["thesis"], (float, str))
        if r["status"] == "differs":
            assert len(r["note"]) > 20, r["id"]
        if isinstance(r["thesis"], float):
            assert r["rel_diff"] == pytest.approx((r["engine"] - r["thesis"]) / r["thesis"])


def test_checked_in_table_is_a_fresh_run():
    checked_in = json.loads((ROOT / "results" / "reproduction.json").read_text())
    assert [r["id"] for r in checked_in] == list(RECORDS)
    for old in checked_in:
        new = RECORDS[old["id"]]
        assert old["status"] == new["status"], old["id"]
        # optimiser-derived values move in the last digits when the evaluators are re-emitted
        assert old["engine"] == pytest.approx(new["engine"], rel=1e-7), old["id"]
