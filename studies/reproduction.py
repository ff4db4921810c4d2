"""The reproduction table: every numeric claim of the thesis beside the engine's value.

``python -m studies.reproduction`` (``make reproduce``) writes
``results/reproduction.json`` (a list of records, DESIGN.md) and
``results/reproduction.md`` (the same for people, errata first).

Each record is ``{"id", "section", "quantity", "thesis", "engine", "rel_diff",
"status", "unit", "note"}``.  ``thesis`` is the number as printed (``printed`` keeps
the printed text, which fixes its rounding); ``engine`` is computed here from
``generated/`` and the other studies, never adjusted toward the thesis.  Status:

* ``agrees``: within the printed rounding (half a unit of the last printed digit);
* ``approximate``: the thesis says "about", "near" or read the value off a figure,
  and the engine is within 15 % of it;
* ``differs``: an erratum; ``note`` says why the engine is right and how that was
  checked independently (every ``differs`` record must carry a note).

The tests recompute every record's ``engine`` by an independent path (quadrature or
Lyapunov for indices, numeric minimisation for optima, a second integrator for the
chuck hole), keyed by ``id``.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.optimize import minimize, minimize_scalar

from generated import full_car as fc
from generated.quarter_car import frequency_response, mean_square, optimal_alpha, optimal_passive_damping

from . import full_car as full_car_study
from . import quarter_car as qc_study

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "results"

#: An "about" claim more than this far from the engine is an erratum, not an estimate.
APPROXIMATE_LIMIT = 0.15

HZ = 1.0 / (2.0 * math.pi)


@dataclass
class Claim:
    """One numeric claim: where it is, what it is, the printed text, and the engine."""

    id: str
    section: str
    quantity: str
    printed: str | None  # the number exactly as printed, or None for a claim in words
    engine: float
    unit: str
    kind: str = "printed"  # "printed": to its rounding; "exact": a claim in words ("always"); "about"
    note: str = ""
    thesis_words: str = ""  # for claims in words: what the thesis says

    def record(self) -> dict:
        thesis = float(self.printed) if self.printed is not None else None
        if thesis is None:
            status, rel = "differs", None
        else:
            rel = (self.engine - thesis) / thesis if thesis != 0 else None
            if self.kind in ("printed", "exact"):
                decimals = len(self.printed.split(".")[1]) if "." in self.printed else 0
                tolerance = 0.5 * 10.0 ** (-decimals) * (1 + 1e-9) if self.kind == "printed" else 0.0
                status = "agrees" if abs(self.engine - thesis) <= tolerance else "differs"
            else:
                status = "approximate" if abs(rel) <= APPROXIMATE_LIMIT else "differs"
        if status == "differs" and not self.note:
            raise ValueError(f"{self.id}: a differing record needs a note saying why the engine is right")
        return {
            "id": self.id,
            "section": self.section,
            "quantity": self.quantity,
            "thesis": thesis if thesis is not None else self.thesis_words,
            "printed": self.printed,
            "engine": float(self.engine),
            "unit": self.unit,
            "rel_diff": rel,
            "status": status,
            "note": self.note,
        }


# --- chapter 2 -------------------------------------------------------------------

def chapter_2() -> list[Claim]:
    w = qc_study.natural_frequencies(**qc_study.TABLE_2_1)
    return [
        Claim("2.2-fn1", "2.2", "first natural frequency of the Table 2.1 car", "1.5", w["body"] * HZ, "Hz", "about",
              note=(f"the undamped body mode of (2.1) with Table 2.1 in SI is {w['body'] * HZ:.3f} Hz "
                    f"(uncoupled sqrt(Ks/Ms): {w['sprung'] * HZ:.3f} Hz); checked in the tests by the "
                    "eigenvalues of M^-1 K; the thesis read 1.5 Hz off Fig 2.3")),
        Claim("2.2-fn2", "2.2", "second natural frequency of the Table 2.1 car", "10.5", w["wheel"] * HZ, "Hz", "about",
              note=f"undamped wheel mode of (2.1); uncoupled sqrt(Kt/Mu) = {w['unsprung'] * HZ:.2f} Hz"),
    ]


# --- chapter 3 -------------------------------------------------------------------

def chapter_3() -> list[Claim]:
    car = qc_study.TABLE_3_1
    w = qc_study.natural_frequencies(**car)
    critical = 2.0 * math.sqrt(car["ks"] * car["ms"])
    claims = [
        Claim("3.3-ws", "3.3", "sprung-mass natural frequency sqrt(Ks/Ms)", "8.165", w["sprung"], "rad/s"),
        Claim("3.3-ws-hz", "3.3", "sprung-mass natural frequency", "1.3", w["sprung"] * HZ, "Hz"),
        Claim("3.3-wu", "3.3", "unsprung-mass natural frequency sqrt(Ku/Mu)", "66.666", w["unsprung"], "rad/s",
              note="sqrt(160000/36) = 66.6667 rad/s: the thesis truncated the last digit instead of rounding "
                   "(exact arithmetic, checked in the tests)"),
        Claim("3.3-wu-hz", "3.3", "unsprung-mass natural frequency", "10.6", w["unsprung"] * HZ, "Hz"),
        Claim("3.3-rm", "3.3", "mass ratio Mu/Ms of Table 3.1", "0.15", car["mu"] / car["ms"], "1"),
        Claim("3.3-rk", "3.3", "stiffness ratio Ku/Ks of Table 3.1", "10", car["ku"] / car["ks"], "1"),
    ]
    for name, level in qc_study.CONFIGURATIONS.items():
        zeta_text = f"{level['zeta_s']:.3f}"
        claims.append(Claim(f"3.3-{name}-zeta-s", "3.3", f"configuration {name}: zeta_s of Cs = {level['cs']:g} N s/m",
                            zeta_text, level["cs"] / critical, "1"))
        claims.append(Claim(f"3.3-{name}-zeta-on", "3.3", f"configuration {name}: zeta_on of Con = {level['con']:g} N s/m",
                            f"{2.2 * level['zeta_s']:.3f}", level["con"] / critical, "1"))
        claims.append(Claim(f"3.3-{name}-zeta-off", "3.3", f"configuration {name}: zeta_off of Coff = {level['coff']:g} N s/m",
                            f"{0.2 * level['zeta_s']:.3f}", level["coff"] / critical, "1"))
    ratios = qc_study.section_3_4_ratios()["table_3_1"]["ratios"]
    claims.append(Claim("3.4-acceleration", "3.4", "rms acceleration, hybrid / passive at B (\"by half\")", "0.5",
                        ratios["acceleration"], "1", "about"))
    return claims


# --- chapter 4 -------------------------------------------------------------------

def chapter_4(table: dict | None = None) -> list[Claim]:
    p = fc.parameters("passive")
    claims = []
    for corner, where in (("1", "front"), ("2", "rear")):
        claims.append(Claim(f"4.1-coff-{where}", "4.1", f"{where} off-state damping 0.2 Cs", f"{round(0.2 * p['cs' + corner])}",
                            fc.parameters("hybrid")[f"coff{corner}"], "N s/m"))
        claims.append(Claim(f"4.1-con-{where}", "4.1", f"{where} on-state damping 2.2 Cs", f"{round(2.2 * p['cs' + corner])}",
                            fc.parameters("hybrid")[f"con{corner}"], "N s/m"))
    # the static load a corner carries, from the c.g. position of Table 4.1
    share = {"1": p["lr"] / (p["lf"] + p["lr"]) / 2, "2": p["lf"] / (p["lf"] + p["lr"]) / 2}
    for corner, where, printed in (("1", "front", "0.169"), ("2", "rear", "0.227")):
        load = share[corner] * p["ms"]
        engine = p[f"cs{corner}"] / (2 * math.sqrt(p[f"ks{corner}"] * load))
        half = p[f"cs{corner}"] / (2 * math.sqrt(p[f"ks{corner}"] * p["ms"] / 2))
        claims.append(Claim(
            f"4.2-zeta-{where}", "4.2", f"passive damping ratio, {where} corner", printed, engine, "1",
            note=(f"a {where} corner carries {load:.0f} kg of the sprung mass (static load from lf, lr), giving "
                  f"{engine:.3f}; the printed {printed} is cs/(2 sqrt(ks ms/2)) = {half:.3f}, i.e. half the whole "
                  "sprung mass on one corner; recomputed in the tests from the axle loads")))
    timings = full_car_study.chuck_hole_timings(40.0)
    claims.append(Claim("4.3-speed-mph", "4.3", "40 km/h in mph (\"approximately 25 mph\")", "25",
                        40.0 / 1.609344, "mph", "about"))
    claims.append(Claim("4.3-front-leaves", "4.3", "right front wheel leaves the hole", "0.21", timings["front_leaves"], "s"))
    claims.append(Claim("4.3-rear-enters", "4.3", "right rear wheel enters the hole", "0.25", timings["rear_enters"], "s"))
    table = full_car_study.peak_table(40.0) if table is None else table
    for ident, quantity, printed, config, key in (
        ("4.3-pitch-skyhook", "peak pitch reduction, skyhook vs passive", "0.35", "skyhook", "pitch"),
        ("4.3-pitch-hybrid", "peak pitch reduction, hybrid vs passive", "0.20", "hybrid", "pitch"),
        ("4.3-roll-skyhook", "peak roll reduction, skyhook vs passive", "0.40", "skyhook", "roll"),
        ("4.3-roll-hybrid", "peak roll reduction, hybrid vs passive", "0.20", "hybrid", "roll"),
        ("4.3-seat-hybrid", "peak right-front-seat acceleration reduction, hybrid vs passive", "0.50", "hybrid",
         "seat_acceleration"),
    ):
        claims.append(Claim(ident, "4.3", quantity, printed, 1.0 - table["ratios"][config][key], "1", "about"))
    return claims


# --- chapter 5 -------------------------------------------------------------------

def _peak(response: str, cs: float, car: dict) -> float:
    """Largest |H(jw)| over w > 0 by a dense sweep refined with Brent's method."""
    omega = np.geomspace(0.1, 1e4, 20001)
    h = np.abs(frequency_response(response, omega, **car, coff=cs, con=cs, alpha=0.5))
    i = int(np.argmax(h))
    lo, hi = omega[max(i - 1, 0)], omega[min(i + 1, omega.size - 1)]
    res = minimize_scalar(lambda x: -abs(complex(frequency_response(response, x, **car, coff=cs, con=cs, alpha=0.5))),
                          bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
    return float(-res.fun)


def road_holding_optimum(alpha: float = 0.5, car: dict | None = None) -> dict:
    """The (coff, con) minimising the road-holding index for one alpha (section 5.4.1)."""
    car = qc_study.TABLE_5_1 if car is None else car
    critical = 2.0 * math.sqrt(car["ks"] * car["ms"])

    def index(p):
        coff, dc = math.exp(p[0]), math.exp(p[1])
        return float(mean_square(**car, coff=coff, con=coff + dc, alpha=alpha)["tire"])

    res = minimize(index, (math.log(500.0), math.log(1000.0)), method="Nelder-Mead",
                   options={"xatol": 1e-10, "fatol": 1e-16, "maxiter": 5000})
    coff, dc = np.exp(res.x)
    return {"zeta_off": coff / critical, "zeta_on": (coff + dc) / critical, "index": float(res.fun)}


def hybrid_best_fraction(name: str) -> float:
    """Share of the Figs 5.5-5.7 grid where alpha = 0.5 beats both alpha = 0 and 1."""
    data = qc_study.contour_data(n=200)
    values = data[name]
    ground, hybrid, sky = values[0], values[1], values[2]
    return float(np.mean((hybrid < ground) & (hybrid < sky)))


def chapter_5() -> list[Claim]:
    from . import quarter_car as q

    car = q.TABLE_5_1
    critical = 2.0 * math.sqrt(car["ks"] * car["ms"])
    optima = {k: float(v) for k, v in optimal_passive_damping(**car).items()}
    claims = [
        Claim("2.5-comfort-cs", "2.5", "Cs minimising (2.16), Ks sqrt((Ms+Mu)/Kt), at Table 5.1", "664.53",
              optima["acceleration"], "N s/m"),
        Claim("5.3.2-cs-980-zeta", "5.3.2", "zeta_s of Cs = 980 N s/m", "0.250", 980.0 / critical, "1"),
    ]
    printed = {  # Table 5.2 as printed
        "acceleration": ("664.53", "0.170"),
        "tire": ("1948.14", "0.497"),
        "sprung_velocity": ("1944.41", "0.496"),
        "unsprung_velocity": ("5430.66", "1.386"),
        "unsprung_acceleration": ("15772.2", "4.024"),
    }
    for name, (cs_text, zeta_text) in printed.items():
        claims.append(Claim(f"5.2-cs-{name}", "Table 5.2", f"Cs minimising the {name} index", cs_text, optima[name], "N s/m"))
        claims.append(Claim(f"5.2-zeta-{name}", "Table 5.2", f"zeta_s minimising the {name} index", zeta_text,
                            optima[name] / critical, "1"))
    ratio = _peak("acceleration", optima["acceleration"], car) / _peak("acceleration", optima["tire"], car)
    claims.append(Claim("5.3.3-peak-ratio", "5.3.3",
                        "peak sprung acceleration with zeta 0.170 over that with zeta 0.497 (\"twice\")", "2",
                        ratio, "1", "about"))
    c = 2.0 * math.sqrt(car["ks"] * car["ms"])
    alphas = {k: float(v) for k, v in optimal_alpha(**car, coff=0.05 * c, con=0.55 * c).items()}
    notes = {"suspension": ("the emitted stationarity polynomial and an independent bounded minimisation of a "
                            "Lyapunov index both give {:.4f}; the printed 0.655 gives an index {:.2e} higher "
                            "(relative), so it is not the minimum")}
    for name, text in (("acceleration", "0.698"), ("suspension", "0.655"), ("tire", "0.255")):
        note = ""
        if name in notes:
            best = float(mean_square(**car, coff=0.05 * c, con=0.55 * c, alpha=alphas[name])[name])
            at_thesis = float(mean_square(**car, coff=0.05 * c, con=0.55 * c, alpha=float(text))[name])
            note = notes[name].format(alphas[name], at_thesis / best - 1)
        claims.append(Claim(f"5.4.2-alpha-{name}", "5.4.2", f"alpha minimising the {name} index, zeta_on 0.55, zeta_off 0.05",
                            text, alphas[name], "1", note=note))
    for name, figure in (("acceleration", "5.5"), ("suspension", "5.6"), ("tire", "5.7")):
        fraction = hybrid_best_fraction(name)
        claims.append(Claim(
            f"5.4.1-hybrid-best-{name}", "5.4.1", f"share of the Fig {figure} grid where hybrid beats groundhook and skyhook",
            "1", fraction, "1", "exact",
            note=(f"'always better' holds on {100 * fraction:.1f} % of the grid only (the grid minimum is still "
                  "hybrid's); each grid value is an index checked against Lyapunov solves in the tests")))
    optimum = road_holding_optimum(0.5, car)
    claims.append(Claim(
        "5.4.1-road-holding-optimum", "5.4.1", "zeta_on minimising the road-holding index (hybrid)", None,
        optimum["zeta_on"], "1",
        thesis_words="'probably yields either very high or infinite damping values'",
        note=(f"the index diverges as con - coff grows and stays finite as coff grows (limits derived in "
              f"derive/optimize.py); its minimum is interior, zeta_off = {optimum['zeta_off']:.3f}, "
              f"zeta_on = {optimum['zeta_on']:.3f}; confirmed in the tests by a Nelder-Mead search on a "
              "Lyapunov index")))
    return claims


def claims(table: dict | None = None) -> list[Claim]:
    """Every claim, in thesis order."""
    return chapter_2() + chapter_3() + chapter_4(table) + chapter_5()


def records(table: dict | None = None) -> list[dict]:
    """The reproduction table (DESIGN.md format)."""
    return [c.record() for c in claims(table)]


#: Errata that are not numbers: equations, labels, references.  Each was checked by
#: the test named after it.
TEXT_ERRATA = [
    ("Appendix 1", "The comfort expression is labelled E[x_2^2]; in chapter 3's notation x2 is the sprung-mass "
     "velocity, and the expression is the mean square of its derivative, the acceleration (its passive limit is "
     "(2.16)); tests/test_printed_mean_squares.py."),
    ("Appendix 1", "The dimensionless expressions are the squares of the left-hand sides of (3.20)-(3.22) (printed "
     "without the power 1/2); tests/test_printed_mean_squares.py."),
    ("5.3.1", "'w1..w4 are positive numbers because the coefficients b1..b4 are positive' does not hold: for lightly "
     "damped cars the poles are complex.  The residue result (5.16) is right regardless (an identity in the "
     "roots); tests/test_h2.py."),
    ("(3.11)", "The first integral is written with ds where the variable of integration is w."),
    ("Appendix 2", "(A2.2) uses the rear arm l_r for the front springs' pitch moment; it must be l_f (as a0204, "
     "a0207 of Appendix 3); tests/test_full_car_model.py, against an absolute-coordinate model."),
    ("Appendix 2", "(A2.4) and (A2.7), front corners, use l_r and t_r/2; they must be l_f and t_f/2 (as a0402, "
     "a0403, a0702, a0703)."),
    ("Appendix 2", "(A2.8) shifts x12 by t_r/4 of the road twist; (4.2) and L0801-L0804 have t_f/4."),
    ("Appendix 2", "(A2.13) and (A2.14) weight (v_xi1 - v_xi4) by t_f/t_r; L1305, L1308, L1405, L1408 have t_r/t_f."),
    ("Appendix 3", "The matrices agree entry by entry with the derivation (four OCR readings documented in "
     "derive/full_car.py); the preamble says 'matrices A and for' with L missing."),
    ("3.3", "Points A and B are defined as zeta_s = 0.050 and 0.250, but the description of Fig 3.5 lists them "
     "'respectively' as 0.250, 0.050; the figures use the definition."),
    ("3.3", "'A stiffness ratio of 5 corresponds to a softly sprung car ... 20 to a stiffly sprung sports car': "
     "with rk = Ku/Ks, rk = 5 is the stiffer suspension."),
    ("3.3", "Two figure references point at the acceleration response (Fig 3.2) where the suspension (Fig 3.3) and "
     "tire (Fig 3.4) responses are meant; section 5.3.2 cites Table 4.2 for Table 5.2."),
    ("5.4.1", "'the road-holding index ... probably yields either very high or infinite damping values': its "
     "minimum is finite and interior (record 5.4.1-road-holding-optimum)."),
]


def markdown(rows: list[dict]) -> str:
    """``results/reproduction.md``: errata first, then every record by chapter."""
    counts = {s: sum(r["status"] == s for r in rows) for s in ("agrees", "approximate", "differs")}
    lines = [
        "# Reproduction of the thesis's numbers",
        "",
        "Written by `make reproduce` (`python -m studies.reproduction`); every engine value is recomputed "
        "independently by the tests.  "
        f"{len(rows)} records: {counts['agrees']} agree, {counts['approximate']} approximate, "
        f"{counts['differs']} differ.",
        "",
        "## Errata",
        "",
        "Numbers where the engine and the thesis differ (the note says why the engine is right):",
        "",
        "| id | section | quantity | thesis | engine | note |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        if r["status"] == "differs":
            lines.append(f"| {r['id']} | {r['section']} | {r['quantity']} | {_show(r['thesis'])} | "
                         f"{_show(r['engine'])} {r['unit']} | {r['note']} |")
    lines += ["", "Equations, labels and references:", ""]
    lines += [f"- **{where}**: {text}" for where, text in TEXT_ERRATA]
    chapters = {}
    for r in rows:
        chapters.setdefault(r["section"].replace("Table ", "").split(".")[0], []).append(r)
    for chapter, items in sorted(chapters.items(), key=lambda kv: int(kv[0])):
        lines += ["", f"## Chapter {chapter}", "", "| id | section | quantity | thesis | engine | rel. diff | status |",
                  "|---|---|---|---|---|---|---|"]
        for r in items:
            rel = "" if r["rel_diff"] is None else f"{r['rel_diff']:+.2%}"
            lines.append(f"| {r['id']} | {r['section']} | {r['quantity']} | {_show(r['thesis'])} | "
                         f"{_show(r['engine'])} {r['unit']} | {rel} | {r['status']} |")
    return "\n".join(lines) + "\n"


def _show(value) -> str:
    if isinstance(value, str):
        return value
    return f"{value:.6g}"


def main(argv: list[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m studies.reproduction", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=RESULTS, help="output folder (default: results/)")
    parser.add_argument("--no-switching", action="store_true", help="skip the switching-policy study (24 s)")
    args = parser.parse_args(argv)
    rows = records()
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "reproduction.json").write_text(json.dumps(rows, indent=2) + "\n")
    text = markdown(rows)
    if not args.no_switching:
        from . import switching

        table = switching.study_table()
        (args.out / "switching.json").write_text(json.dumps(table, indent=2) + "\n")
        text += ("\n## Beyond the thesis: real switching dampers against the linear model\n\n"
                 + switching.accuracy_summary(table) + "\n\n" + switching.format_table(table) + "\n")
    (args.out / "reproduction.md").write_text(text)
    counts = {s: sum(r["status"] == s for r in rows) for s in ("agrees", "approximate", "differs")}
    print(f"reproduction: {len(rows)} records ({counts}) -> {args.out / 'reproduction.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
