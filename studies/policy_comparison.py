"""Which controller, and how far from the best passive damper (issue 23.7).

Policy by policy on the Table 3.1 car at configuration B of section 3.3 (``zeta_s =
0.25``, ``(coff, con) = (0.2, 2.2) cs``), three dampers: ideal, one whose *force* lags by
10 ms (a Maxwell element, ``lag=``) and one whose *coefficient* lags by 10 ms (a valve's
or an MR damper's current, ``coefficient_lag=``, :mod:`studies.damper_coefficient`), on
a white-noise road (``S0 = 1``; every policy is positively homogeneous, so the ratios
hold on any such road): the rms sprung acceleration, raw and ISO 2631-1
``Wk``-weighted, and the rms tire deflection, each over the *best passive damper for that
index* (raw acceleration and tire deflection: :func:`generated.quarter_car.optimal_passive_damping`;
weighted: :func:`studies.switching_maps.passive_optimum`), with standard errors and the
step residual (1 and 0.5 ms on one road, extrapolated to a zero step; a road per point).

The policies: on-off skyhook (2.11), on-off groundhook (2.12), the continuously variable
skyhook and hybrid (``alpha = 0.5``, the (2.13) demand clipped), and the literature's ADD,
SH-ADD and clipped LQR (:mod:`studies.damper_policies`, their default settings).  Beside
them the bound of :mod:`studies.semiactive_bound` (the best any damper with ``c(t)`` in
``[coff, con]`` does on a known road, ``results/semiactive_bound.json``) and each
policy's share of the achievable gain, ``(1 - ratio) / (1 - bound)`` (:func:`shares`).

Cost: the coefficient-lagged rows (a graded damper, 17 modes interpolated) take about
3 times as much per second of road as the others, so they run :data:`RUN`
``["coefficient_first"]`` = 1024 s of road instead of 2048 s (standard errors about 1.4
times larger; each row records its ``road``).  The whole table took 197 s on this
machine's two shared cores.

``python -m studies.policy_comparison`` writes :data:`RESULTS` and prints the table.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

from generated.quarter_car import optimal_passive_damping

from . import simulator
from .damper_policies import decision
from .real_damper import closed_forms, make_point
from .rounding import SIMULATED_DIGITS, UNCERTAINTY_DIGITS, dumps, rounded
from .switching_study import SEMIACTIVE_SPLIT, STUDY_CAR

__all__ = ["CONTROLLERS", "LAGS", "COEFFICIENT_LAGS", "ZETA_S", "RUN", "RESULTS", "BOUND", "INDICES", "best_passive",
           "policy_table", "damper_name", "load_bound", "shares", "format_table", "summary", "figures"]

ROOT = Path(__file__).resolve().parent.parent

#: Controllers compared: name -> (policy, alpha).
CONTROLLERS = {
    "skyhook on-off": ("on-off", 1.0),
    "groundhook on-off": ("on-off", 0.0),
    "skyhook continuous": ("continuous", 1.0),
    "hybrid continuous": ("continuous", 0.5),
    "ADD": ("add", 1.0),
    "SH-ADD": ("sh-add", 1.0),
    "clipped LQR": ("clipped-lqr", 1.0),
}

#: Damper force lags, s (0: the ideal damper).
LAGS = (0.0, 0.01)

#: Damper coefficient lags, s (:mod:`studies.damper_coefficient`; no force lag with them).
COEFFICIENT_LAGS = (0.01,)

#: Configuration B.
ZETA_S = 0.25

#: Run of every point (:func:`studies.simulator.run`): road after burn-in summed over chains
#: (s), of its window at two steps, chains, step (s), seed; the coefficient-lagged points'
#: road (s; their window at two steps a quarter of it).
RUN = {"first": 2048.0, "fine": 512.0, "chains": 16, "step": 1e-3, "seed": 23, "coefficient_first": 1024.0}

#: Where ``python -m studies.policy_comparison`` writes the table.
RESULTS = ROOT / "results" / "policies.json"

#: The bound of :mod:`studies.semiactive_bound` (``python -m studies.semiactive_bound``).
BOUND = ROOT / "results" / "semiactive_bound.json"

#: The indices of the table, each over its own best passive damper.
INDICES = ("acceleration", "weighted_acceleration", "tire")

#: The indices the bound is computed for.
BOUND_INDICES = ("acceleration", "weighted_acceleration")


def best_passive(car=STUDY_CAR):
    """Per index of :data:`INDICES`: the best passive ``cs`` (N s/m) and its rms (``S0 = 1``)."""
    from .switching_maps import passive_optimum

    raw = optimal_passive_damping(**car)
    weighted = passive_optimum(tuple(car.items()))["weighted_acceleration"]["cs"]
    out = {}
    for index, cs in (("acceleration", float(raw["acceleration"])), ("weighted_acceleration", weighted),
                      ("tire", float(raw["tire"]))):
        out[index] = {"cs": cs, "rms": math.sqrt(closed_forms(**car, coff=cs, con=cs, alpha=0.5)[index])}
    return out


def policy_table(run=RUN, controllers=CONTROLLERS, lags=LAGS, coefficient_lags=COEFFICIENT_LAGS, progress=None):
    """The comparison: one record per controller and damper.

    Parameters
    ----------
    run : dict
        As :data:`RUN` (``coefficient_first`` defaults to ``first``).
    controllers : dict
        As :data:`CONTROLLERS`.
    lags, coefficient_lags : tuple of float
        Force lags and coefficient lags, s: a row per controller for each.
    progress : callable, optional
        Takes a line of progress.

    Returns
    -------
    list of dict
        ``controller``, ``policy``, ``alpha``, ``lag`` (force lag, s), ``coefficient_lag``
        (s), ``damper`` (:func:`damper_name`), ``road`` (s of road of the row), per index
        of :data:`INDICES` ``ratio`` and ``ratio_se`` (rms over the best passive damper's
        for that index, one standard error), ``step_residual`` (``rms_{h/2} / rms_h -
        1``), ``rms`` (``S0 = 1``), ``suspension_ratio`` (rms travel over that of the
        comfort-best passive damper), ``on_fraction``, ``switching_rate`` (per s at 1 ms);
        and a first record ``{"controller": "passive", ...}`` of the best passive dampers
        (ratio 1 by definition) with their ``cs``.
    """
    car = dict(STUDY_CAR)
    cs = 2.0 * ZETA_S * math.sqrt(car["ks"] * car["ms"])
    coff, con = SEMIACTIVE_SPLIT[0] * cs, SEMIACTIVE_SPLIT[1] * cs
    passive = best_passive(car)
    comfort_travel = math.sqrt(closed_forms(**car, coff=passive["acceleration"]["cs"],
                                            con=passive["acceleration"]["cs"], alpha=0.5)["suspension"])
    groups = {False: ([], []), True: ([], [])}  # graded (coefficient-lagged) or not: points, keys
    count = 0
    dampers = [(lag, 0.0) for lag in lags] + [(0.0, float(tau)) for tau in coefficient_lags]
    for lag, tau in dampers:
        for name, (policy, alpha) in controllers.items():
            point = make_point(policy, **car, coff=coff, con=con, alpha=alpha, lag=lag, coefficient_lag=tau,
                               seed=(run["seed"], count))
            count += 1
            points, keys = groups[tau > 0]
            points.append(point)
            keys.append((name, policy, alpha, lag, tau))
    start = time.perf_counter()
    results = {}
    for graded, (points, keys) in groups.items():
        if not points:
            continue
        first = run.get("coefficient_first", run["first"]) if graded else run["first"]
        fine = first * run["fine"] / run["first"]
        for key, r in zip(keys, simulator.run(points, decision, step=run["step"], chains=run["chains"], levels=2,
                                              first=first, fine=fine, cap=first, progress=progress)):
            results[key] = (r, first)
    seconds = time.perf_counter() - start
    records = [{"controller": "passive", "policy": "linear", "alpha": 0.5, "lag": 0.0, "coefficient_lag": 0.0,
                "damper": "passive", **{index: {"cs": p["cs"], "ratio": 1.0, "ratio_se": 0.0, "rms": p["rms"],
                                                 "step_residual": 0.0} for index, p in passive.items()}}]
    for lag, tau in dampers:
        for name, (policy, alpha) in controllers.items():
            r, first = results[(name, policy, alpha, lag, tau)]
            record = {"controller": name, "policy": policy, "alpha": alpha, "lag": lag, "coefficient_lag": tau,
                      "damper": damper_name(lag, tau), "road": first}
            for index in INDICES:
                rms = math.sqrt(max(r["mean"][index], 0.0))
                se = 0.5 * r["se"][index] / rms if rms > 0 else math.inf
                record[index] = {"ratio": rms / passive[index]["rms"], "ratio_se": se / passive[index]["rms"],
                                 "rms": rms, "step_residual": r["residual"][index]}
            record["suspension_ratio"] = math.sqrt(max(r["mean"]["suspension"], 0.0)) / comfort_travel
            record["on_fraction"] = r["on_fraction"]
            record["switching_rate"] = r["switching_rate"]["coarse"]
            records.append(record)
    records[0]["seconds"] = seconds
    return records


def damper_name(lag=0.0, coefficient_lag=0.0):
    """``"ideal"``, ``"10 ms force lag"`` or ``"10 ms coefficient lag"`` (lags in s)."""
    if coefficient_lag > 0:
        return f"{1000 * coefficient_lag:g} ms coefficient lag"
    return f"{1000 * lag:g} ms force lag" if lag > 0 else "ideal"


def load_bound(path=BOUND):
    """The stored bound (``results/semiactive_bound.json``): per index of
    :data:`BOUND_INDICES` ``{"ratio", "se"}``, or None where it is not stored."""
    import json

    path = Path(path)
    if not path.exists():
        return None
    data = json.loads(path.read_text())
    return {index: {"ratio": data[index]["ratio"], "se": data[index]["se"]} for index in BOUND_INDICES}


def shares(record, bound):
    """A record's share of the achievable gain per index of :data:`BOUND_INDICES`:
    ``(1 - ratio) / (1 - bound)`` and its standard error (the record's and the bound's
    errors independent, first order), ``{index: (share, se)}``."""
    out = {}
    for index in BOUND_INDICES:
        r, sr = record[index]["ratio"], record[index]["ratio_se"]
        b, sb = bound[index]["ratio"], bound[index]["se"]
        gap = 1.0 - b
        out[index] = ((1.0 - r) / gap, math.hypot(sr / gap, (1.0 - r) * sb / gap ** 2))
    return out


def stored(table):
    """The table as :data:`RESULTS` stores it: simulated values to 6 digits, standard errors
    to 2, no wall time."""
    fields = {"ratio": SIMULATED_DIGITS, "rms": SIMULATED_DIGITS, "step_residual": (SIMULATED_DIGITS, 6),
              "suspension_ratio": SIMULATED_DIGITS, "on_fraction": SIMULATED_DIGITS,
              "switching_rate": SIMULATED_DIGITS, "ratio_se": UNCERTAINTY_DIGITS}
    return rounded([{k: v for k, v in r.items() if k != "seconds"} for r in table], fields=fields)


def _lag_cell(record):
    if record["controller"] == "passive":
        return "-"
    if record.get("coefficient_lag", 0.0) > 0:
        return f"{1000 * record['coefficient_lag']:g} ms coefficient"
    return f"{1000 * record['lag']:g} ms" + (" force" if record["lag"] > 0 else "")


def format_table(table, bound=None):
    """The comparison as a Markdown table; with ``bound`` (:func:`load_bound`) a share of the
    achievable gain per bound index and a last row of the bound."""
    share_head = " share raw | share Wk |" if bound else ""
    head = ("| controller | lag | rms acceleration | Wk-weighted | tire deflection |" + share_head
            + " travel | step residual (max) |\n|---|---|---|---|---|" + ("---|---|" if bound else "") + "---|---|")
    rows = []
    for r in table:
        cells = [f"{r[i]['ratio']:.3f} +- {r[i]['ratio_se']:.3f}" for i in INDICES]
        if bound:
            cells += ["-" if r["controller"] == "passive" else f"{v:+.2f} +- {e:.2f}"
                      for v, e in shares(r, bound).values()]
        residual = max(abs(r[i]["step_residual"]) for i in INDICES)
        travel = f"{r['suspension_ratio']:.2f}" if "suspension_ratio" in r else "-"
        rows.append(f"| {r['controller']} | {_lag_cell(r)} | " + " | ".join(cells)
                    + f" | {travel} | {100 * residual:.2f} % |")
    if bound:
        cells = [f"{bound[i]['ratio']:.3f} +- {bound[i]['se']:.3f}" for i in BOUND_INDICES]
        rows.append("| bound (road known) | - | " + " | ".join(cells) + " | - | +1 | +1 | - | - |")
    return "\n".join([head, *rows])


def summary(table, bound):
    """Which controller, and how far from the best possible: per damper of the table and per
    bound index, the most comfortable controller, its ratio and its share of the achievable
    gain, as lines of text (the README's and the report's answer)."""
    names = {"acceleration": "raw acceleration", "weighted_acceleration": "Wk-weighted acceleration"}
    lines = [f"The best any damper with c(t) in [coff, con] can do on a known road: "
             f"{bound['acceleration']['ratio']:.3f} +- {bound['acceleration']['se']:.3f} of the best passive damper's "
             f"rms raw acceleration, {bound['weighted_acceleration']['ratio']:.3f} +- "
             f"{bound['weighted_acceleration']['se']:.3f} of its Wk-weighted rms."]
    rows = [r for r in table if r["controller"] != "passive"]
    for damper in dict.fromkeys(r["damper"] for r in rows):
        parts = []
        for index in BOUND_INDICES:
            best = min((r for r in rows if r["damper"] == damper), key=lambda r: r[index]["ratio"])
            share, se = shares(best, bound)[index]
            parts.append(f"{names[index]}: {best['controller']}, {best[index]['ratio']:.3f} +- "
                         f"{best[index]['ratio_se']:.3f} of passive, {100 * share:.0f} +- {100 * se:.0f} % of the "
                         f"achievable gain (tire deflection {best['tire']['ratio']:.2f} of its best passive)")
        label = "ideal damper" if damper == "ideal" else f"damper with a {damper}"
        lines.append(f"- {label}: " + "; ".join(parts) + ".")
    return "\n".join(lines)


#: Markers of the controllers in :func:`figures` (told apart without colour).
_MARKERS = {"skyhook on-off": "s", "groundhook on-off": "v", "skyhook continuous": "^", "hybrid continuous": "D",
            "ADD": "o", "SH-ADD": "P", "clipped LQR": "X"}


def _figure(path, table=None, bound=None):
    """Each controller's rms raw and Wk-weighted acceleration ratio against its tire
    deflection ratio, a colour and fill per damper, 2 standard errors, the bound's band."""
    import json

    from .figure_style import COLORS, figure, legend_entry, save

    if table is None:
        table = json.loads(RESULTS.read_text())
    if bound is None:
        bound = load_bound()
    rows = [r for r in table if r["controller"] != "passive"]
    dampers = list(dict.fromkeys(r["damper"] for r in rows))
    fills = ("full", "none", "left", "bottom")
    fig, axes = figure(1, 2, width=7.2, height=4.2, sharex=True)
    titles = {"acceleration": "(a) rms sprung acceleration", "weighted_acceleration": "(b) ISO 2631-1 $W_k$-weighted"}
    for ax, index in zip(axes[0], BOUND_INDICES):
        ax.axhline(1.0, color="0.5", lw=0.8, ls=":")
        ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
        if bound:
            b, se = bound[index]["ratio"], bound[index]["se"]
            ax.axhspan(b - 2 * se, b + 2 * se, color="0.85", lw=0)
            ax.axhline(b, color="k", lw=1.0, ls="--", label="bound (road known), $\\pm 2$ s.e.")
        for k, damper in enumerate(dampers):
            for r in (r for r in rows if r["damper"] == damper):
                ax.errorbar(r["tire"]["ratio"], r[index]["ratio"], xerr=2 * r["tire"]["ratio_se"],
                            yerr=2 * r[index]["ratio_se"], marker=_MARKERS.get(r["controller"], "o"),
                            color=COLORS[(k + 1) % len(COLORS)], fillstyle=fills[k % len(fills)], ms=5, ls="none",
                            capsize=1.5, elinewidth=0.6)
        ax.set_title(titles[index])
        ax.set_xlabel("rms tire deflection / best passive")
        ax.set_ylabel("rms acceleration / best passive")
        ax.grid(True, alpha=0.3)
    handles = [legend_entry(marker=m, color="k", ls="none", ms=5, label=name) for name, m in _MARKERS.items()
               if any(r["controller"] == name for r in rows)]
    handles += [legend_entry(marker="o", color=COLORS[(k + 1) % len(COLORS)], fillstyle=fills[k % len(fills)],
                       ls="none", ms=5, label=damper) for k, damper in enumerate(dampers)]
    if bound:
        handles.append(legend_entry(color="k", ls="--", label="bound, road known"))
    fig.legend(handles=handles, loc="outside lower center", ncols=3)
    fig.suptitle("Table 3.1 car, configuration B: each index over its best passive damper")
    save(fig, path)
    return fig


def figures() -> dict:
    """``policy-comparison``: every controller's acceleration ratios (raw, Wk) against its tire
    deflection ratio, for each damper, with the bound; from the stored :data:`RESULTS` and
    :data:`BOUND`."""
    from .figure_style import builders

    return builders({"policy-comparison": _figure})


def main(argv=None) -> int:
    import argparse

    parser = argparse.ArgumentParser(prog="python -m studies.policy_comparison", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    start = time.perf_counter()
    table = policy_table(progress=lambda line: print(f"policy_comparison: {time.perf_counter() - start:6.1f} s {line}",
                                                     flush=True))
    args.out.write_text(dumps(stored(table)))
    bound = load_bound()
    print(format_table(table, bound))
    if bound:
        print(summary(table, bound))
    print(f"policy_comparison: wrote {args.out} ({time.perf_counter() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
