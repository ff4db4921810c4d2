"""Mixed H2/H-infinity damping of the quarter car (thesis section 6.2): the semiactive
optimum under a peak limit, and the Pareto fronts of passive and hybrid dampers.

Numeric use of :mod:`generated.peaks` and :mod:`generated.quarter_car` (never
:mod:`derive`).  Section 5.3.3 shows that minimising the comfort index raises the
resonance peak of the sprung acceleration; section 6.2 recommends minimising the H2
index without exceeding a specified peak.  :func:`generated.peaks.mixed_h2_hinf_damping`
does that for the passive damper, exactly; this module does it for the semiactive
damper of section 5.4, numerically:

* :func:`mixed_semiactive_damping`: ``coff``, ``con``, ``alpha`` within bounds
  (default the realistic box of section 5.4.1, ``0.01 <= zeta_off <= 0.1``,
  ``0.1 <= zeta_on - zeta_off <= 0.6``, ``0 <= alpha <= 1``) minimising the comfort
  index subject to the peak limit and to suspension-travel and road-holding indices
  no worse than those of a given passive car (by default the passive mixed optimum
  at the same limit);
* :func:`pareto_fronts`: comfort against road holding, and comfort against the peak,
  for the passive damper (a curve in ``cs``) and the hybrid damper over the box
  (``alpha = 0.5`` as in chapter 3, and ``alpha`` free), under the peak limit;
* :func:`figures`: ``pareto-comfort-road-holding`` and ``pareto-comfort-peak``.

Conventions (DESIGN.md)
-----------------------
* SI units; road input the road velocity, white noise of two-sided spectral density
  ``S0``; the *indices* are the integrals ``integral |H_y(jw)|^2 dw`` (mean squares
  for ``S0 = 1``): comfort (``acceleration``, 1/s^3), suspension travel
  (``suspension``, s) and road holding (``tire``, s).
* The *peak* is ``max_w |H_acc(jw)|``, sprung acceleration per road velocity (1/s).
* Damping ratios ``zeta = c / (2 sqrt(ks ms))`` ((3.17)-(3.18)); the semiactive damper
  is the passive representation of section 2.4 (``coff`` between the masses,
  ``alpha (con - coff)`` skyhook, ``(1 - alpha)(con - coff)`` groundhook).

``python -m studies.peaks`` prints the mixed optima of the Table 5.1 car at a peak
limit 20% above the peak of its road-holding-optimal passive damper.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import scipy.optimize

from generated.peaks import mixed_h2_hinf_damping, peak_gain
from generated.quarter_car import mean_square, optimal_passive_damping

from . import checks, figure_style

__all__ = [
    "TABLE_5_1",
    "REALISTIC_BOX",
    "LIMIT_FACTOR",
    "MAX_GRID",
    "road_holding_peak",
    "semiactive_indices",
    "mixed_semiactive_damping",
    "pareto_fronts",
    "figures",
]

#: Table 5.1 car (Table 3.1): masses kg, stiffnesses N/m.
TABLE_5_1 = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Section 5.4.1's realistic damping: ``zeta_off`` and ``zeta_on - zeta_off`` as the
#: contour maps of Figs 5.5-5.7 span them, and any skyhook share.
REALISTIC_BOX = {"zeta_off": (0.01, 0.1), "zeta_difference": (0.1, 0.6), "alpha": (0.0, 1.0)}

#: Largest ``grid`` of :func:`mixed_semiactive_damping`: 101^3 = 1.03e6 dampers, a scan of
#: about 40 s (21^3, the default, takes 0.4 s).
MAX_GRID = 101

#: The peak limit of the figures and of ``python -m studies.peaks``: this multiple of
#: the peak sprung-acceleration transmissibility of the road-holding optimum.
LIMIT_FACTOR = 1.2

_INDICES = ("acceleration", "suspension", "tire")


def _car(car):
    return tuple(float(car[k]) for k in ("ms", "mu", "ks", "ku"))


def road_holding_peak(ms, mu, ks, ku):
    """The road-holding-optimal passive damper (Table 5.2) and its peak.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass, kg.
    ks, ku : float
        Suspension and tire stiffness, N/m.

    Returns
    -------
    dict
        ``cs`` (N*s/m), minimising the road-holding index, and ``peak`` (1/s), its
        peak sprung-acceleration transmissibility.

    Examples
    --------
    >>> r = road_holding_peak(**TABLE_5_1)
    >>> print(f"{r['cs']:.2f} {r['peak']:.4f}")
    1948.14 13.3656
    """
    cs = float(optimal_passive_damping(ms, mu, ks, ku)["tire"])
    return {"cs": cs, "peak": float(peak_gain("acceleration", ms, mu, ks, ku, cs, cs, 0.5)[0])}


def semiactive_indices(ms, mu, ks, ku, coff, con, alpha):
    """Comfort, travel and road-holding indices and the peak, broadcast like NumPy.

    Parameters
    ----------
    ms, mu, ks, ku : float
        Car (kg, N/m).
    coff, con : array_like
        Off- and on-state damping, N*s/m.
    alpha : array_like
        Skyhook share in [0, 1].

    Returns
    -------
    dict of str to ndarray
        ``acceleration`` (1/s^3), ``suspension`` and ``tire`` (s): the integrals
        ``integral |H_y|^2 dw``; ``peak`` (1/s) and ``omega`` (rad/s): the peak
        sprung-acceleration transmissibility and its frequency.
    """
    squares = mean_square(ms, mu, ks, ku, coff, con, alpha)
    peak, omega = peak_gain("acceleration", ms, mu, ks, ku, coff, con, alpha)
    return {**{k: squares[k] for k in _INDICES}, "peak": peak, "omega": omega}


def _box(bounds):
    box = dict(REALISTIC_BOX)
    for key, value in (bounds or {}).items():
        if key not in box:
            raise ValueError(f"unknown bound {key!r}; expected keys {tuple(box)}")
        box[key] = (float(value[0]), float(value[1]))
    for key, (lo, hi) in box.items():
        if not (math.isfinite(lo) and math.isfinite(hi) and 0 <= lo <= hi):
            raise ValueError(f"bounds[{key!r}] must be finite with 0 <= low <= high; got {(lo, hi)}")
    if box["alpha"][1] > 1:
        raise ValueError(f"bounds['alpha'] must lie in [0, 1]; got {box['alpha']}")
    return box


def _dampers(v, box, critical):
    """Unit-cube coordinates ``v`` (..., 3) -> ``coff, con, alpha``."""
    lo = np.array([box[k][0] for k in ("zeta_off", "zeta_difference", "alpha")])
    hi = np.array([box[k][1] for k in ("zeta_off", "zeta_difference", "alpha")])
    z = lo + (hi - lo) * np.clip(v, 0.0, 1.0)
    coff = z[..., 0] * critical
    return coff, coff + z[..., 1] * critical, z[..., 2]


def mixed_semiactive_damping(ms, mu, ks, ku, peak_limit, reference_cs=None, bounds=None, grid=21):
    """Semiactive damper minimising the comfort index under the section 6.2 peak limit,
    with travel and road holding no worse than a passive car's.

    Minimises ``integral |H_acc|^2 dw`` over ``coff, con, alpha`` with
    ``zeta_off = coff / (2 sqrt(ks ms))``, ``zeta_on - zeta_off`` and ``alpha`` in
    ``bounds``, subject to ``max_w |H_acc(jw)| <= peak_limit`` and to the suspension
    and road-holding indices not exceeding those of the passive car ``reference_cs``.
    A ``grid``-cubed scan of the box finds the best feasible points; SLSQP refines
    the three best (constraints as log ratios, so each is relative; a result a hair
    outside an active constraint is walked back to the feasible side), and the best
    feasible result is kept.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass, kg.
    ks, ku : float
        Suspension and tire stiffness, N/m.
    peak_limit : float
        Largest acceptable peak sprung-acceleration transmissibility, 1/s.
    reference_cs : float, optional
        Passive damping (N*s/m) whose travel and road-holding indices bound the
        semiactive car's; default the passive mixed optimum at ``peak_limit``
        (:func:`generated.peaks.mixed_h2_hinf_damping`).
    bounds : dict, optional
        Overrides of :data:`REALISTIC_BOX`: ``zeta_off``, ``zeta_difference``,
        ``alpha`` -> ``(low, high)``.
    grid : int, optional
        Scan points per coordinate, 2 to :data:`MAX_GRID` (default 21: 9261 dampers).

    Returns
    -------
    dict
        ``coff``, ``con`` (N*s/m), ``alpha``, ``zeta_off``, ``zeta_on``; the indices
        ``acceleration`` (1/s^3), ``suspension``, ``tire`` (s), ``peak`` (1/s) and
        ``omega`` (rad/s) of the optimum; ``reference``: the same indices of the
        passive car ``reference_cs`` (and ``cs``); ``binding``: the constraints within
        1e-6 of their limit (``"peak"``, ``"suspension"``, ``"tire"``) and the bounds
        the optimum lies on.

    Raises
    ------
    ValueError
        If no scanned damper meets the constraints (the message gives the smallest
        violation), or for bad bounds; or, when ``reference_cs`` is omitted, if no
        passive damper meets the limit; a mass, stiffness, ``peak_limit`` or
        ``reference_cs`` that is not positive and finite, ``grid`` outside ``[2,
        MAX_GRID]`` (all by name).
    TypeError
        An argument that is not one real number (``grid``: not an integer).
    """
    car = tuple(float(checks.positive(n, checks.scalar(n, v)))
                for n, v in (("ms", ms), ("mu", mu), ("ks", ks), ("ku", ku)))
    limit = float(checks.positive("peak_limit", checks.scalar("peak_limit", peak_limit)))
    grid = checks.count("grid", grid, 2, MAX_GRID)  # 2: both ends of every bound
    box = _box(bounds)
    if reference_cs is None:
        try:
            reference_cs = float(mixed_h2_hinf_damping(*car, limit)["cs"])
        except ValueError as exc:
            raise ValueError(f"{exc}; pass reference_cs to compare with another passive car") from None
    reference_cs = float(checks.positive("reference_cs", checks.scalar("reference_cs", reference_cs)))
    ref = {k: float(v) for k, v in semiactive_indices(*car, reference_cs, reference_cs, 0.5).items()}
    bound = np.array([limit, ref["suspension"], ref["tire"]])
    critical = 2.0 * math.sqrt(car[2] * car[0])

    def evaluate(v):
        values = semiactive_indices(*car, *_dampers(v, box, critical))
        # constraints as log ratios: >= 0 when met
        margins = np.log(bound) - np.log(np.stack([values["peak"], values["suspension"], values["tire"]], axis=-1))
        return values, margins

    axis = np.linspace(0.0, 1.0, int(grid))
    cube = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), axis=-1).reshape(-1, 3)
    values, margins = evaluate(cube)
    feasible = np.all(margins >= 0, axis=-1)
    if not np.any(feasible):
        least = float(np.min(np.max(-margins, axis=-1)))
        raise ValueError(
            f"no damper in the box {box} meets the peak limit and the travel and road-holding "
            f"indices of the passive car cs = {reference_cs:.6g} N*s/m (on a {grid}^3 scan, the "
            f"closest exceeds its tightest bound by a factor {math.exp(least):.6g})"
        )
    order = np.argsort(np.where(feasible, values["acceleration"], np.inf))[:3]
    best_v, best_j = cube[order[0]], float(values["acceleration"][order[0]])

    def objective(v):
        return float(np.log(evaluate(v)[0]["acceleration"]))

    def constraints(v):
        return evaluate(v)[1]

    for start in cube[order]:
        result = scipy.optimize.minimize(
            objective, start, method="SLSQP", bounds=[(0.0, 1.0)] * 3,
            constraints=[{"type": "ineq", "fun": constraints}],
            options={"ftol": 1e-14, "maxiter": 300},
        )
        v = np.clip(result.x, 0.0, 1.0)
        found, margin = evaluate(v)
        if not np.all(margin >= 0):
            # SLSQP may stop a hair outside an active constraint: walk back toward the
            # feasible start to the last feasible point (bisection on the segment)
            low, high = 0.0, 1.0
            for _ in range(50):
                mid = 0.5 * (low + high)
                if np.all(evaluate(start + mid * (v - start))[1] >= 0):
                    low = mid
                else:
                    high = mid
            v = start + low * (v - start)
            found, margin = evaluate(v)
        if np.all(margin >= 0) and float(found["acceleration"]) < best_j:
            best_v, best_j = v, float(found["acceleration"])
    coff, con, alpha = (float(x) for x in _dampers(best_v, box, critical))
    found, margin = evaluate(best_v)
    binding = [name for name, m in zip(("peak", "suspension", "tire"), margin) if m < 1e-6]
    for k, key in enumerate(("zeta_off", "zeta_difference", "alpha")):
        if best_v[k] <= 1e-9:
            binding.append(f"{key} = {box[key][0]:g} (lower bound)")
        elif best_v[k] >= 1 - 1e-9:
            binding.append(f"{key} = {box[key][1]:g} (upper bound)")
    return {
        "coff": coff,
        "con": con,
        "alpha": alpha,
        "zeta_off": coff / critical,
        "zeta_on": con / critical,
        **{k: float(v) for k, v in found.items()},
        "reference": {"cs": reference_cs, **ref},
        "binding": binding,
    }


@lru_cache(maxsize=4)
def pareto_fronts(ms=240.0, mu=36.0, ks=16000.0, ku=160000.0, limit_factor=LIMIT_FACTOR, n=41):
    """Comfort against road holding and against the peak, passive and hybrid.

    Passive: the curve of ``cs`` from a quarter of the comfort optimum to three times
    the road-holding optimum (the front is its part between the two optima; under
    the peak limit, the part with ``peak <= limit``).  Hybrid: the non-dominated points
    of an ``n``-cubed grid of the realistic box (section 5.4.1) with
    ``peak <= limit``, once with ``alpha = 0.5`` (chapter 3's hybrid, an ``n``-squared
    grid) and once with ``alpha`` free; a point is non-dominated when no other grid
    point is at least as good in both indices.

    Parameters
    ----------
    ms, mu, ks, ku : float
        Car (kg, N/m); default Table 5.1.
    limit_factor : float
        The peak limit as a multiple of the road-holding optimum's peak.
    n : int
        Grid points per coordinate of the box.

    Returns
    -------
    dict
        ``limit`` (1/s); ``passive``: arrays ``cs``, ``acceleration``, ``tire``,
        ``peak``; ``hybrid_0.5`` and ``hybrid``: for each of ``tire`` and ``peak``
        (the second index of the front), arrays ``acceleration``, the second index,
        ``coff``, ``con``, ``alpha`` along the front; ``optima``: the passive and
        semiactive mixed optima at the limit.
    """
    car = (ms, mu, ks, ku)
    limit = limit_factor * road_holding_peak(*car)["peak"]
    critical = 2.0 * math.sqrt(ks * ms)
    optima = optimal_passive_damping(*car)
    cs = np.geomspace(0.25 * float(optima["acceleration"]), 3.0 * float(optima["tire"]), 400)
    passive = semiactive_indices(*car, cs, cs, 0.5)
    out = {"limit": limit, "passive": {"cs": cs, **{k: passive[k] for k in ("acceleration", "tire", "peak")}}}
    box = REALISTIC_BOX
    zo = np.linspace(*box["zeta_off"], n)
    zd = np.linspace(*box["zeta_difference"], n)
    for label, alphas in (("hybrid_0.5", np.array([0.5])), ("hybrid", np.linspace(0.0, 1.0, n))):
        Z, D, A = np.meshgrid(zo, zd, alphas, indexing="ij")
        coff, con = Z.ravel() * critical, (Z + D).ravel() * critical
        values = semiactive_indices(*car, coff, con, A.ravel())
        ok = values["peak"] <= limit
        fronts = {}
        for second in ("tire", "peak"):
            x, y = values[second][ok], values["acceleration"][ok]
            order = np.lexsort((y, x))
            keep = y[order] < np.minimum.accumulate(np.concatenate([[np.inf], y[order][:-1]]))
            pick = np.flatnonzero(ok)[order[keep]]
            fronts[second] = {
                "acceleration": values["acceleration"][pick], second: values[second][pick],
                "coff": coff[pick], "con": con[pick], "alpha": A.ravel()[pick],
            }
        out[label] = fronts
    out["optima"] = {
        "passive": {k: float(v) for k, v in mixed_h2_hinf_damping(*car, limit).items()},
        "semiactive": mixed_semiactive_damping(*car, limit),
    }
    return out


# --- figures ------------------------------------------------------------------------

def _passive_curve(ax, data, second):
    p = data["passive"]
    ok = p["peak"] <= data["limit"]
    ax.plot(p[second], p["acceleration"], color="0.6", ls=":", lw=1, label="passive, peak above the limit")
    shown = np.where(ok, p["acceleration"], np.nan)
    ax.plot(p[second], shown, color="k", lw=2, label=r"passive, $c_s$ swept")
    optima = data["optima"]["passive"]
    car = tuple(TABLE_5_1.values())
    marks = (
        (optima["cs_comfort"], "o", r"comfort optimum (Table 5.2)"),
        (float(optimal_passive_damping(*car)["tire"]), "s", r"road-holding optimum (Table 5.2)"),
        (optima["cs"], "D", r"passive mixed $H_2/H_\infty$ optimum"),
    )
    for c, marker, label in marks:
        v = semiactive_indices(*car, c, c, 0.5)
        ax.plot(float(v[second]), float(v["acceleration"]), marker, color="k", ms=5, mfc="w", label=label)


def _hybrid_fronts(ax, data, second):
    # alpha free first: the alpha = 0.5 front lies on or above it, dashed on top
    free, half = figure_style.COLORS[2], figure_style.COLORS[1]
    for label, name, style in (("hybrid", r"hybrid, $\alpha$ free (section 5.4.1 box)", dict(color=free, lw=1.4, ls="-.")),
                               ("hybrid_0.5", r"hybrid, $\alpha = 0.5$ (section 5.4.1 box)",
                                dict(color=half, lw=1.2, ls="--"))):
        front = data[label][second]
        ax.step(front[second], front["acceleration"], where="post", label=name, **style)
    s = data["optima"]["semiactive"]
    ax.plot(s[second], s["acceleration"], "*", color=free, ms=9, mec="k", mew=0.5,
            label="semiactive mixed optimum (travel, road holding $\\leq$ passive)")


def _fig_pareto_road_holding(path):
    data = pareto_fronts()
    fig, axes = figure_style.figure(1, 1, figure_style.COLUMN_WIDTH, 4.3)
    ax = axes[0, 0]
    _passive_curve(ax, data, "tire")
    _hybrid_fronts(ax, data, "tire")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"road-holding index $\int |(x_1 - x_{in})/\dot{x}_{in}|^2 d\omega$ (s)")
    ax.set_ylabel(r"comfort index $\int |\ddot{x}_2/\dot{x}_{in}|^2 d\omega$ (1/s$^3$)")
    ax.grid(True, which="both", alpha=0.3)
    figure_style.plain_log_labels(ax)
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncols=1)
    ax.set_title("Comfort against road holding (Table 5.1 car) under\n"
                 f"the peak limit max|$\\ddot{{x}}_2/\\dot{{x}}_{{in}}$| $\\leq$ {data['limit']:.2f} 1/s "
                 f"({LIMIT_FACTOR:g} x the\nroad-holding optimum's peak)")
    figure_style.save(fig, path)
    return fig


def _fig_pareto_peak(path):
    data = pareto_fronts()
    fig, axes = figure_style.figure(1, 1, figure_style.COLUMN_WIDTH, 4.3)
    ax = axes[0, 0]
    p = data["passive"]
    ax.plot(p["peak"], p["acceleration"], color="k", lw=2, label=r"passive, $c_s$ swept")
    car = tuple(TABLE_5_1.values())
    optima = data["optima"]["passive"]
    for c, marker, label in ((optima["cs_comfort"], "o", "comfort optimum (Table 5.2)"),
                             (float(optimal_passive_damping(*car)["tire"]), "s", "road-holding optimum (Table 5.2)"),
                             (optima["cs_peak"], "v", r"smallest passive peak ($H_\infty$ optimum)"),
                             (optima["cs"], "D", r"passive mixed $H_2/H_\infty$ optimum")):
        v = semiactive_indices(*car, c, c, 0.5)
        ax.plot(float(v["peak"]), float(v["acceleration"]), marker, color="k", ms=5, mfc="w", label=label)
    _hybrid_fronts(ax, data, "peak")
    ax.axvline(data["limit"], color="0.4", ls=":", label="peak limit")
    ax.set_yscale("log")
    ax.set_xlim(0.0, 1.15 * float(semiactive_indices(*car, optima["cs_comfort"], optima["cs_comfort"], 0.5)["peak"]))
    ax.set_xlabel(r"peak transmissibility $\max_\omega |\ddot{x}_2/\dot{x}_{in}|$ (1/s)")
    ax.set_ylabel(r"comfort index $\int |\ddot{x}_2/\dot{x}_{in}|^2 d\omega$ (1/s$^3$)")
    ax.grid(True, which="both", alpha=0.3)
    figure_style.plain_log_labels(ax)
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncols=1)
    ax.set_title(r"Comfort ($H_2$) against peak ($H_\infty$) of the" "\n"
                 "sprung acceleration (Table 5.1 car; hybrid: the\n"
                 "best points of the section 5.4.1 box under the limit)")
    figure_style.save(fig, path)
    return fig


def figures() -> dict:
    """Figure name -> builder taking the output path (a ``.png``, the ``.pdf`` beside it)
    and returning the Figure."""
    return figure_style.builders({
        "pareto-comfort-road-holding": _fig_pareto_road_holding,
        "pareto-comfort-peak": _fig_pareto_peak,
    })


def main() -> None:
    """Print the passive and semiactive mixed optima of the Table 5.1 car."""
    car = _car(TABLE_5_1)
    rh = road_holding_peak(*car)
    limit = LIMIT_FACTOR * rh["peak"]
    passive = mixed_h2_hinf_damping(*car, limit)
    critical = 2.0 * math.sqrt(car[2] * car[0])
    print(f"Table 5.1 car; road-holding optimum cs = {rh['cs']:.2f} N*s/m has peak {rh['peak']:.6f} 1/s;")
    print(f"peak limit {LIMIT_FACTOR:g} x that = {limit:.6f} 1/s")
    print(f"passive mixed optimum: cs = {float(passive['cs']):.4f} N*s/m (zeta_s = {float(passive['cs']) / critical:.4f}), "
          f"comfort {float(passive['comfort']):.2f} 1/s^3, peak {float(passive['peak']):.6f} 1/s at "
          f"{float(passive['omega']):.3f} rad/s (comfort optimum {float(passive['cs_comfort']):.2f} N*s/m)")
    s = mixed_semiactive_damping(*car, limit)
    print(f"semiactive mixed optimum: coff = {s['coff']:.2f}, con = {s['con']:.2f} N*s/m "
          f"(zeta_off = {s['zeta_off']:.4f}, zeta_on = {s['zeta_on']:.4f}), alpha = {s['alpha']:.4f}")
    ref = s["reference"]
    print(f"  comfort {s['acceleration']:.2f} 1/s^3 ({s['acceleration'] / ref['acceleration']:.4f} x passive), "
          f"travel {s['suspension'] / ref['suspension']:.4f} x, road holding {s['tire'] / ref['tire']:.4f} x, "
          f"peak {s['peak']:.4f} 1/s at {s['omega']:.3f} rad/s; binding: {', '.join(s['binding'])}")


if __name__ == "__main__":
    main()
