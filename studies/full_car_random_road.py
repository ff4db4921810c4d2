"""The thesis full car on an ISO 8608 random road: its four damper configurations
(section 4.2: passive, skyhook, groundhook, hybrid; coff = 0.2 cs, con = 2.2 cs) at 40 to
120 km/h, with the wheelbase delay (issue 24, item 6).

The question: does the hybrid damper's quarter-car gain survive on the full car on a
random road?  Every number comes from :func:`generated.full_car.mean_square` (exact mean
squares with the rear wheels meeting the front wheels' profile ``(lf + lr) / V`` later,
no Pade approximation), one call per configuration and tracks model over the whole speed
grid.  Two tracks models:

* ``"isotropic"``: the left and right tracks are two partially coherent profiles of an
  isotropic road surface of waviness 2 (Dodds and Robson, J. Sound Vib. 31 (1973)
  175-183, "The description of road surface roughness": coherence ``x K_1(x)``, ``x =
  2 pi n B``), in the rational approximation ``1 / (1 + (x / 1.2)^2)`` of
  ``generated.full_car`` (``B`` the front track ``tf``);
* ``"identical"``: both tracks carry the same profile (no roll input; the car is
  left-right symmetric, so its roll is not excited: rms below 1e-14 rad, rounding, and
  no roll ratio is given).

The road: an ISO 8608 class (A to D here) as the white road-velocity density ``S0 = pi
n0^2 V Gd(n0)`` (:func:`generated.roads.iso_8608_s0`).  Every mean square is ``S0``
times its value at ``S0 = 1``, so each rms scales with ``sqrt(Gd(n0))`` (a factor 2 per
class letter) and **the ratios to passive do not depend on the class**.

Indices (rms): the driver seat's vertical acceleration (m/s^2) raw and ISO 2631-1
Wk-weighted (the passenger seat, its mirror image, has the same values on both tracks
models), the pitch and roll angles (rad), and the dynamic tire load ``ku x`` tire
deflection (N) at each corner and the worst corner.  The quarter-car comparison is
:func:`generated.quarter_car.mean_square` at a corner's values (its static share of the
sprung mass, ``ms lr / (2 (lf + lr))`` front, ``ms lf / (2 (lf + lr))`` rear, its
unsprung mass, spring, tire and dampers).

Wheelbase filtering: a rear wheel repeats the front wheel's input ``tau = (lf + lr) / V``
later, so a response that depends on the pitch-type (front minus rear) input loses the
frequencies ``f = k / tau`` (the wheelbase a whole number ``k`` of wavelengths) and one on
the heave-type (front plus rear) input loses ``f = (k + 1/2) / tau``.  A mode of
frequency ``f`` (the damped frequency ``Im(lambda) / 2 pi`` of the passive car's
``state_matrices``) is filtered at ``V = (lf + lr) f / k`` (:func:`dip_speeds`).  For
the body modes (about 1.0, 1.2 and 1.7 Hz) even ``k = 1`` gives 10 to 17 km/h, below the
range; the dips between 40 and 120 km/h are those of the wheel-hop modes (10.7-11.2 Hz:
``k = 1`` near 110 km/h, ``k = 2`` near 55 km/h, and the heave-type ``k + 1/2 = 1.5``
near 73 km/h).  Imports ``generated/`` only.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from generated import full_car, quarter_car
from generated.roads import ISO_8608_CLASSES, iso_8608_s0

from .rounding import dumps, rounded, significant

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "results" / "full_car_random_road.json"

#: The configurations, in the thesis's order of section 4.2.
CONFIGURATIONS = ("passive", "skyhook", "groundhook", "hybrid")

#: The tracks models of the study.
TRACKS = ("isotropic", "identical")

#: Road classes of the study (ISO 8608, geometric means of their bands).
CLASSES = ("A", "B", "C", "D")

#: Speeds of the study, km/h (a 1 km/h grid).
SPEEDS_KMH = np.linspace(40.0, 120.0, 81)

#: Speeds of the summary table, km/h.
TABLE_SPEEDS_KMH = (40.0, 72.0, 120.0)

#: The corners of ``generated.full_car``: name -> (tire stiffness parameter, output).
CORNERS = {"front_left": "ku1", "rear_left": "ku2", "rear_right": "ku3", "front_right": "ku4"}

#: Index -> (label, unit).
INDICES = {
    "seat_acceleration": ("driver seat acceleration", "m/s^2"),
    "seat_weighted_acceleration": ("driver seat acceleration, ISO 2631-1 Wk", "m/s^2"),
    "pitch": ("pitch angle", "rad"),
    "roll": ("roll angle", "rad"),
    **{f"{c}_tire_load": (f"dynamic tire load, {c.replace('_', ' ')}", "N") for c in CORNERS},
    "worst_tire_load": ("dynamic tire load, worst corner", "N"),
}

#: Responses of ``full_car.mean_square`` the study asks for.
_RESPONSES = ("driver_seat_acceleration", "driver_seat_weighted_acceleration", "passenger_seat_acceleration",
              "passenger_seat_weighted_acceleration", "pitch", "roll", "heave_acceleration",
              *(f"{c}_tire" for c in CORNERS))

#: Below this rms (rad, at S0 = 1) the roll counts as not excited (identical tracks).
ROLL_NOT_EXCITED = 1e-12


def car(configuration: str) -> dict:
    """The parameters of ``configuration`` by name (:func:`generated.full_car.parameters`)."""
    values = full_car.parameters(configuration)
    return {name: values[name] for name in full_car.PARAMETERS}


def unit_rms(configuration: str, tracks: str, speeds_kmh=SPEEDS_KMH) -> dict:
    """Rms of every index of :data:`INDICES` at ``S0 = 1`` m^2/s, per speed.

    One ``full_car.mean_square`` call over the whole speed grid.  Multiply by
    ``sqrt(S0)`` (:func:`generated.roads.iso_8608_s0`) for a road class.

    Returns
    -------
    dict of str to ndarray
        Index -> rms per ``sqrt(S0)``, shaped like ``speeds_kmh``; also
        ``heave_acceleration`` (m/s^2) and the passenger seat's two accelerations.
    """
    p = car(configuration)
    speed = np.asarray(speeds_kmh, dtype=float) / 3.6
    ms = full_car.mean_square(**p, speed=speed, tracks=tracks, responses=_RESPONSES)
    out = {
        "seat_acceleration": np.sqrt(ms["driver_seat_acceleration"]),
        "seat_weighted_acceleration": np.sqrt(ms["driver_seat_weighted_acceleration"]),
        "passenger_seat_acceleration": np.sqrt(ms["passenger_seat_acceleration"]),
        "passenger_seat_weighted_acceleration": np.sqrt(ms["passenger_seat_weighted_acceleration"]),
        "pitch": np.sqrt(ms["pitch"]),
        "roll": np.sqrt(ms["roll"]),
        "heave_acceleration": np.sqrt(ms["heave_acceleration"]),
    }
    for corner, ku in CORNERS.items():
        out[f"{corner}_tire_load"] = p[ku] * np.sqrt(ms[f"{corner}_tire"])
    out["worst_tire_load"] = np.max([out[f"{c}_tire_load"] for c in CORNERS], axis=0)
    return out


def class_rms(unit: dict, road_class: str, speeds_kmh=SPEEDS_KMH) -> dict:
    """``unit`` (rms at ``S0 = 1``) on an ISO 8608 ``road_class``: times ``sqrt(S0(V))``."""
    scale = np.sqrt(iso_8608_s0(road_class, np.asarray(speeds_kmh, dtype=float) / 3.6))
    return {k: v * scale for k, v in unit.items()}


def ratios(units: dict, tracks: str) -> dict:
    """Per configuration, rms over passive of every index (any class); ``None`` for the
    roll on identical tracks, where it is not excited."""
    passive = units["passive", tracks]
    out = {}
    for c in CONFIGURATIONS:
        row = {}
        for k in INDICES:
            if k == "roll" and np.all(passive["roll"] < ROLL_NOT_EXCITED):
                row[k] = None
            else:
                row[k] = units[c, tracks][k] / passive[k]
        out[c] = row
    return out


def corner_quarter_cars() -> dict:
    """The quarter car at a front and a rear corner's values: hybrid, skyhook and
    groundhook rms over passive (``generated.quarter_car.mean_square``, any ``S0``)."""
    nominal = full_car.NOMINAL
    wheelbase = nominal["lf"] + nominal["lr"]
    corners = {"front": (nominal["lr"], "1"), "rear": (nominal["lf"], "2")}
    out = {}
    for axle, (arm, i) in corners.items():
        ms = nominal["ms"] * arm / (2.0 * wheelbase)
        args = (ms, nominal[f"mu{i}"], nominal[f"ks{i}"], nominal[f"ku{i}"])
        cs = nominal[f"cs{i}"]
        passive = quarter_car.mean_square(*args, cs, cs, 0.5)
        row = {"sprung_mass_kg": ms}
        for c, alpha in (("skyhook", 1.0), ("groundhook", 0.0), ("hybrid", 0.5)):
            e = quarter_car.mean_square(*args, nominal[f"coff{i}"], nominal[f"con{i}"], alpha)
            row[c] = {k: math.sqrt(e[k] / passive[k]) for k in ("acceleration", "weighted_acceleration", "tire",
                                                                  "suspension")}
        out[axle] = row
    return out


def body_modes(configuration: str = "passive") -> list[dict]:
    """The modes of ``configuration``'s ``state_matrices``: damped frequency
    ``Im(lambda) / 2 pi`` (Hz) and damping ratio, lowest first (one per pair)."""
    A, _ = full_car.state_matrices(configuration)
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    lam = lam[np.argsort(lam.imag)]
    return [{"frequency_hz": float(l.imag / (2 * math.pi)), "damping_ratio": float(-l.real / abs(l))} for l in lam]


def dip_speeds(frequencies_hz, low_kmh=SPEEDS_KMH[0], high_kmh=SPEEDS_KMH[-1], wheelbase=None) -> list[dict]:
    """Speeds ``V = (lf + lr) f / k`` (km/h) in ``[low_kmh, high_kmh]`` for each
    frequency, ``k = 1/2, 1, 3/2, ...``: whole ``k`` filters the pitch-type input
    (front minus rear), half-integer ``k`` the heave-type one (front plus rear)."""
    wheelbase = full_car.NOMINAL["lf"] + full_car.NOMINAL["lr"] if wheelbase is None else wheelbase
    out = []
    for f in frequencies_hz:
        for twice_k in range(1, 400):
            v = 3.6 * wheelbase * f / (twice_k / 2.0)
            if v < low_kmh:
                break
            if v <= high_kmh:
                out.append({"frequency_hz": float(f), "k": twice_k / 2.0, "speed_kmh": float(v),
                            "input": "pitch-type" if twice_k % 2 == 0 else "heave-type"})
    return sorted(out, key=lambda d: d["speed_kmh"])


def study(speeds_kmh=SPEEDS_KMH, progress=None) -> dict:
    """Rms at ``S0 = 1`` of every configuration and tracks model: ``(configuration,
    tracks) -> unit_rms``."""
    units = {}
    for tracks in TRACKS:
        for c in CONFIGURATIONS:
            t0 = time.perf_counter()
            units[c, tracks] = unit_rms(c, tracks, speeds_kmh)
            if progress:
                progress(f"{c}, {tracks} tracks: {len(np.ravel(speeds_kmh))} speeds in {time.perf_counter() - t0:.1f} s")
    return units


#: Significant digits of the stored numbers (exact evaluations; far above their noise).
DIGITS = 6


def _round(x, digits=DIGITS):
    return None if x is None else significant(x, digits)


def summary(units: dict, speeds_kmh=SPEEDS_KMH) -> dict:
    """The numbers of ``results/full_car_random_road.json``."""
    speeds_kmh = np.asarray(speeds_kmh, dtype=float)
    modes = body_modes()
    out = {
        "about": __doc__.split("\n\n")[0].replace("\n", " "),
        "units": {k: unit for k, (_, unit) in INDICES.items()},
        "speeds_kmh": speeds_kmh.tolist(),
        "classes": {c: {"Gd_n0_m3": ISO_8608_CLASSES[c]} for c in CLASSES},
        "class_scaling": "rms on class X = rms on class C * sqrt(Gd_X / Gd_C) (2 per letter); ratios to passive "
                         "do not depend on the class",
        "modes_passive": modes,
        "dip_speeds_kmh": dip_speeds([m["frequency_hz"] for m in modes], speeds_kmh[0], speeds_kmh[-1]),
        "quarter_car_corner_over_passive": corner_quarter_cars(),
    }
    for tracks in TRACKS:
        table = ratios(units, tracks)
        block = {"ratio_to_passive": {}, "ratio_range": {}, "rms_class_C": {}, "rms_table": {}}
        for c in CONFIGURATIONS:
            block["ratio_to_passive"][c] = {k: None if v is None else [_round(x) for x in v]
                                            for k, v in table[c].items()}
            block["ratio_range"][c] = {k: None if v is None else [_round(np.min(v), 4), _round(np.max(v), 4)]
                                       for k, v in table[c].items()}
            rms = class_rms(units[c, tracks], "C", speeds_kmh)
            block["rms_class_C"][c] = {k: [_round(x) for x in rms[k]] for k in INDICES}
            block["rms_table"][c] = {}
            for road_class in CLASSES:
                at = {}
                for v in TABLE_SPEEDS_KMH:
                    if not np.any(np.isclose(speeds_kmh, v)):
                        continue
                    i = int(np.argmin(np.abs(speeds_kmh - v)))
                    s = math.sqrt(iso_8608_s0(road_class, v / 3.6))
                    at[f"{v:g}"] = {k: _round(units[c, tracks][k][i] * s, 4) for k in INDICES}
                block["rms_table"][c][road_class] = at
        out[tracks] = block
    return out


def answer(data: dict) -> str:
    """The answer to "does the hybrid's quarter-car gain survive on the full car on a
    random road?" in words and numbers (README, report)."""
    q = data["quarter_car_corner_over_passive"]
    lines = []
    for tracks in TRACKS:
        r = data[tracks]["ratio_range"]
        parts = []
        for c in ("hybrid", "skyhook", "groundhook"):
            roll = "roll not excited" if r[c]["roll"] is None else f"roll {_span(r[c]['roll'])}"
            parts.append(f"{c}: Wk seat {_span(r[c]['seat_weighted_acceleration'])}, seat "
                         f"{_span(r[c]['seat_acceleration'])}, pitch {_span(r[c]['pitch'])}, {roll}, worst tire load "
                         f"{_span(r[c]['worst_tire_load'])}")
        lines.append(f"- {tracks} tracks, rms over passive at 40-120 km/h (any class): " + "; ".join(parts) + ".")
    lines.append("- The quarter car at a corner's values (generated.quarter_car), hybrid over passive: front "
                 f"acceleration {q['front']['hybrid']['acceleration']:.3f}, Wk {q['front']['hybrid']['weighted_acceleration']:.3f}, "
                 f"tire {q['front']['hybrid']['tire']:.3f}; rear {q['rear']['hybrid']['acceleration']:.3f}, "
                 f"{q['rear']['hybrid']['weighted_acceleration']:.3f}, {q['rear']['hybrid']['tire']:.3f}.")
    iso = data["isotropic"]["ratio_range"]
    survives = iso["hybrid"]["seat_weighted_acceleration"][1] < 1 and iso["hybrid"]["worst_tire_load"][1] < 1
    lines.append(f"- {'Yes' if survives else 'No'}: the hybrid's comfort gain survives on the full car (Wk seat "
                 f"{_span(iso['hybrid']['seat_weighted_acceleration'])} of passive on isotropic tracks, between the front "
                 f"and rear quarter cars' {q['front']['hybrid']['weighted_acceleration']:.3f} and "
                 f"{q['rear']['hybrid']['weighted_acceleration']:.3f}) with the tire load below passive "
                 f"({_span(iso['hybrid']['worst_tire_load'])}); the rotations gain less (pitch "
                 f"{_span(iso['hybrid']['pitch'])}, roll {_span(iso['hybrid']['roll'])}), and there the skyhook is better "
                 f"(pitch {_span(iso['skyhook']['pitch'])}, roll {_span(iso['skyhook']['roll'])}) at "
                 f"{_span(iso['skyhook']['worst_tire_load'])} times the passive tire load.")
    return "\n".join(lines)


def _span(pair) -> str:
    lo, hi = pair
    return f"{lo:.3f}" if f"{lo:.3f}" == f"{hi:.3f}" else f"{lo:.3f}-{hi:.3f}"


def figures() -> dict:
    """``full-car-random-road``: rms against speed on a class C road, each configuration
    a curve, the wheelbase-filtering speeds marked."""
    from .figure_style import builders

    return builders({"full-car-random-road": figure_builder(SPEEDS_KMH)})


#: The figure's panels: (index, title).
PANELS = (("seat_weighted_acceleration", "Wk seat acceleration, m/s$^2$"), ("pitch", "pitch, mrad"),
          ("roll", "roll, mrad"), ("worst_tire_load", "worst dynamic tire load, N"))


def figure_builder(speeds_kmh):
    """A builder drawing the figure from the speed grid ``speeds_kmh`` (km/h)."""
    def build(path):
        from .figure_style import TEXT_WIDTH, curve_styles, figure, save

        speeds = np.asarray(speeds_kmh, dtype=float)
        units = {c: unit_rms(c, "isotropic", speeds) for c in CONFIGURATIONS}
        marks = dip_speeds([m["frequency_hz"] for m in body_modes()], speeds[0], speeds[-1])
        fig, axes = figure(2, 2, width=TEXT_WIDTH, height=4.4, sharex=True)
        styles = curve_styles(len(CONFIGURATIONS))
        for ax, (key, title) in zip(axes.flat, PANELS):
            scale = 1e3 if key in ("pitch", "roll") else 1.0
            for style, c in zip(styles, CONFIGURATIONS):
                ax.plot(speeds, scale * class_rms(units[c], "C", speeds)[key], label=c, **style)
            for m in marks:
                ax.axvline(m["speed_kmh"], color="0.6", linewidth=0.6,
                           linestyle="-" if m["input"] == "pitch-type" else ":", zorder=0)
            ax.set_title(title)
            ax.grid(True, alpha=0.3)
        for ax in axes[-1]:
            ax.set_xlabel("speed, km/h")
        axes[0, 0].legend(loc="upper left")
        save(fig, path)
        return fig
    return build


def main(argv=None) -> int:
    start = time.perf_counter()
    units = study(progress=lambda line: print(f"full_car_random_road: {time.perf_counter() - start:6.1f} s {line}",
                                              flush=True))
    data = summary(units)
    RESULTS.write_text(dumps(rounded(data, DIGITS), indent=1))
    print(answer(data))
    print(f"full_car_random_road: wrote {RESULTS} ({time.perf_counter() - start:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
