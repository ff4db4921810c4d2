"""The thesis quarter car (chapter 3, Fig 3.1, Table 3.1) with the semiactive damper in
its passive representation (section 2.4), and the ride-comfort response of ISO 2631-1.

Everything that is true of this car only lives here: its parameters and ranges, the
states in the order of (3.2)-(3.5), the thesis's sources of each formula, its
verification points (section 3.3), its dimensionless forms (3.20)-(3.22), its design
variables (Table 5.2, section 5.3.2, section 5.4.2) and the printed values the LaTeX
tables show beside the engine's.
"""
from derive.vocabulary import (
    ISO_2631_WK, Model, acceleration, damping, deflection, fraction, height, mass, parameter, passive,
    point_mass, rate, reparametrised, semiactive, spring, sqrt, state, stiffness, variable, velocity, weighted,
)

ms = mass("ms", 150.0, 600.0, 240.0, "sprung mass", r"M_{s}")
mu = mass("mu", 15.0, 90.0, 36.0, "unsprung mass", r"M_{u}")
ks = stiffness("ks", 8e3, 6e4, 16000.0, "suspension stiffness", r"K_{s}")
ku = stiffness("ku", 8e4, 6e5, 160000.0, "tire stiffness", r"K_{u}")
coff = damping("coff", 0.0, 9000.0, 196.0, "off-state damping", r"C_{\mathrm{off}}")
con = damping("con", 0.0, 9000.0, 2156.0, "on-state damping", r"C_{\mathrm{on}}")
alpha = fraction("alpha", 0.0, 1.0, 0.5, "skyhook share of the switched damping (1 skyhook, 0 groundhook)", r"\alpha")

SPRUNG, UNSPRUNG, ROAD = "sprung", "unsprung", "road"

#: Where the thesis prints a formula for each response of this car.
SOURCES = {
    "acceleration": "(3.8), (3.12), Appendix 1; passive (2.16)",
    "suspension": "(3.9), (3.13), Appendix 1",
    "tire": "(3.10), (3.14), Appendix 1",
    "sprung_velocity": "section 5.2 (no printed form)",
    "unsprung_velocity": "section 5.2 (no printed form)",
    "unsprung_acceleration": "Table 5.2 (no printed form)",
}


def quarter_car_responses(sources=None):
    """The six responses of DESIGN.md (``sources``: response -> where a formula for
    it is printed; models that extend this car pass their own)."""
    sources = sources or {}
    return {
        "acceleration": acceleration(SPRUNG, "sprung-mass acceleration", r"\ddot{x}_{2}", sources.get("acceleration", "")),
        "suspension": deflection(SPRUNG, UNSPRUNG, "suspension deflection x2 - x1", r"x_{2} - x_{1}",
                                 sources.get("suspension", "")),
        "tire": deflection(UNSPRUNG, ROAD, "tire deflection x1 - x_in", r"x_{1} - x_{\mathrm{in}}", sources.get("tire", "")),
        "sprung_velocity": velocity(SPRUNG, "sprung-mass velocity", r"\dot{x}_{2}", sources.get("sprung_velocity", "")),
        "unsprung_velocity": velocity(UNSPRUNG, "unsprung-mass velocity", r"\dot{x}_{1}", sources.get("unsprung_velocity", "")),
        "unsprung_acceleration": acceleration(UNSPRUNG, "unsprung-mass acceleration", r"\ddot{x}_{1}",
                                              sources.get("unsprung_acceleration", "")),
    }


RESPONSES = quarter_car_responses(SOURCES)

ISO_COMFORT = weighted(acceleration(SPRUNG), ISO_2631_WK, "sprung-mass acceleration weighted by ISO 2631-1 Wk",
                       r"W_{k} \ddot{x}_{2}", "ISO 2631-1:1997 (beyond the thesis)")

#: (3.2)-(3.5): suspension deflection, sprung velocity, tire deflection, unsprung velocity.
STATES = [
    state("x1", height(SPRUNG) - height(UNSPRUNG), "suspension deflection x2 - x1, m"),
    state("x2", rate(SPRUNG), "sprung-mass velocity, m/s"),
    state("x3", height(UNSPRUNG) - height(ROAD), "tire deflection x1 - x_in, m"),
    state("x4", rate(UNSPRUNG), "unsprung-mass velocity, m/s"),
]

TABLE_3_1 = {"ms": 240.0, "mu": 36.0, "ks": 16000.0, "ku": 160000.0}

#: Section 3.3: passive cs and semiactive (coff, con) = (0.2 cs, 2.2 cs) at A, B, C.
CONFIGURATIONS = {"A": (196.0, 39.2, 431.2), "B": (980.0, 196.0, 2156.0), "C": (3920.0, 784.0, 8624.0)}


def configuration_points():
    """Section 3.3's cars: passive, groundhook, hybrid and skyhook at A, B and C."""
    points = {}
    for label, (cs, off, on) in CONFIGURATIONS.items():
        points[f"passive-{label}"] = {**TABLE_3_1, "coff": cs, "con": cs, "alpha": 0.5}
        for policy, a in (("groundhook", 0.0), ("hybrid", 0.5), ("skyhook", 1.0)):
            points[f"{policy}-{label}"] = {**TABLE_3_1, "coff": off, "con": on, "alpha": a}
    return points


# (3.15)-(3.18): the dimensionless parameters.  The unit car has ms = 1 and
# omega_u = sqrt(ku/mu) = 1, so mu = ku = rm, ks = rm/rk and c = 2 zeta sqrt(rm/rk);
# its mean squares over pi are the left-hand sides of (3.20)-(3.22) squared.
rm = parameter("rm", "ratio", 0.05, 0.5, 0.15, "mass ratio mu/ms (3.15)", r"r_{m}")
rk = parameter("rk", "ratio", 2.0, 40.0, 10.0, "stiffness ratio ku/ks (3.16)", r"r_{k}")
zeta_off = parameter("zeta_off", "ratio", 0.0, 2.2, 0.05, "coff / (2 sqrt(ks ms)) (3.17)", r"\zeta_{\mathrm{off}}", "nonnegative")
zeta_on = parameter("zeta_on", "ratio", 0.0, 2.2, 0.55, "con / (2 sqrt(ks ms)) (3.18)", r"\zeta_{\mathrm{on}}", "nonnegative")

DIMENSIONLESS = reparametrised(
    "dimensionless_rms",
    [rm, rk, zeta_off, zeta_on, alpha],
    {ms: 1, mu: rm, ku: rm, ks: rm / rk, coff: 2 * zeta_off * sqrt(rm / rk), con: 2 * zeta_on * sqrt(rm / rk)},
    {"acceleration": "(3.20), Appendix 1", "suspension": "(3.21), Appendix 1", "tire": "(3.22), Appendix 1"},
    requires=[(zeta_on, zeta_off, "zeta_on must not be below zeta_off (con < coff)")],
    description=(
        "Dimensionless rms responses, the left-hand sides of (3.20)-(3.22): "
        "``acceleration`` is ``(E[x2''^2] / (pi S0 omega_u^3))^(1/2)``, ``suspension`` and ``tire`` are "
        "``(E[y^2] omega_u / (pi S0))^(1/2)``, with ``omega_u = sqrt(ku/mu)`` (3.19).  Appendix 1 prints "
        "their squares.  Evaluated on the unit car ``ms = 1``, ``omega_u = 1`` (``mu = ku = rm``, "
        "``ks = rm/rk``, ``c = 2 zeta sqrt(rm/rk)``), whose mean squares over ``pi`` are exactly these."
    ),
    source="(3.15)-(3.22)",
)

#: Doctest examples for the generated docstrings (each is run by the test suite).
EXAMPLES = {
    "transfer_coefficients": """
Tire deflection follows a constant road velocity ``v`` with ``-v (con-coff)/ku``
(the hooked dampers' force is carried by the tire), so ``n_0/d_0 = -(con-coff)/ku``:

>>> c = transfer_coefficients(240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)
>>> float(c["tire"][0] / c["denominator"][0]) == -(2156.0 - 196.0) / 160000.0
True
""",
    "frequency_response": """
The sprung acceleration is ``j omega`` times the sprung velocity:

>>> car = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5)
>>> a = frequency_response("acceleration", 8.0, *car)
>>> v = frequency_response("sprung_velocity", 8.0, *car)
>>> bool(np.isclose(a, 8.0j * v, rtol=1e-13))
True
""",
    "mean_square": """
The passive limit reproduces (2.16), ``pi S0 (cs^2 ku + ks^2 (ms + mu)) / (cs ms^2)``:

>>> ms, mu, ks, ku, cs = 240.0, 36.0, 16000.0, 160000.0, 980.0
>>> r = mean_square(ms, mu, ks, ku, cs, cs, 0.5)
>>> exact = np.pi * (cs**2 * ku + ks**2 * (ms + mu)) / (cs * ms**2)
>>> bool(np.isclose(r["acceleration"], exact, rtol=1e-13))
True

ISO 2631-1 comfort weighs the body's 1-10 Hz motion; at configuration B the hybrid
damper's weighted rms acceleration is below the raw one:

>>> r = mean_square(ms, mu, ks, ku, 196.0, 2156.0, 0.5)
>>> bool(r["weighted_acceleration"] < r["acceleration"])
True
""",
    "optimal_passive_damping": """
The comfort optimum is ``ks sqrt((ms + mu)/ku)`` ((2.16), section 2.5):

>>> c = optimal_passive_damping(240.0, 36.0, 16000.0, 160000.0)
>>> bool(np.isclose(c["acceleration"], 16000.0 * np.sqrt(276.0 / 160000.0), rtol=1e-14))
True
>>> float(c["suspension"])
inf
""",
    "optimal_passive_damping_weighted": """
At ``beta = 0`` the weighted optima are the single-index optima of Table 5.2:

>>> w = optimal_passive_damping_weighted(240.0, 36.0, 16000.0, 160000.0, 0.0)
>>> c = optimal_passive_damping(240.0, 36.0, 16000.0, 160000.0)
>>> bool(np.isclose(w["tire_suspension"], c["tire"], rtol=1e-14))
True
""",
    "optimal_alpha": """
The optimum is no worse than either end point:

>>> car = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0)
>>> a = float(optimal_alpha(*car)["tire"])
>>> best = float(mean_square(*car, a)["tire"])
>>> bool(best <= min(float(mean_square(*car, x)["tire"]) for x in (0.0, 1.0)))
True
""",
    "dimensionless_rms": """
A dimensionless result is the same for every car with the same ratios:

>>> import math
>>> ms, ks = 240.0, 16000.0
>>> mu, ku = 0.15 * ms, 10 * ks
>>> c = 2 * math.sqrt(ks * ms)
>>> e = mean_square(ms, mu, ks, ku, 0.05 * c, 0.55 * c, 0.5)["tire"]
>>> wu = math.sqrt(ku / mu)
>>> r = dimensionless_rms(0.15, 10.0, 0.05, 0.55, 0.5)["tire"]
>>> bool(np.isclose(r, math.sqrt(e * wu / math.pi), rtol=1e-12))
True
""",
}

PEAK_EXAMPLES = {
    "stationarity_coefficients": """
The comfort-optimal passive damper of Table 5.2 (664.53 N*s/m): the body resonance
is a root of ``R``, near ``sqrt(ks/ms) = 8.165`` rad/s:

>>> r = stationarity_coefficients("acceleration", 240.0, 36.0, 16000.0, 160000.0, 664.53, 664.53, 0.5)
>>> len(r) == STATIONARITY_DEGREES["acceleration"] + 1
True
>>> roots = np.roots([float(c) for c in r[::-1]])
>>> w = np.sqrt(np.sort(roots[(abs(roots.imag) < 1e-9 * abs(roots)) & (roots.real > 0)].real))
>>> print(f"{w[0]:.3f}")
7.836
""",
    "peak_gain": """
Section 5.3.3: with the comfort-optimal passive damper (Table 5.2, 664.53 N*s/m) the
peak sprung acceleration is about twice that of the road-holding optimum
(1948.14 N*s/m), as Fig 5.2 shows:

>>> car = (240.0, 36.0, 16000.0, 160000.0)
>>> peak, omega = peak_gain("acceleration", *car, [664.53, 1948.14], [664.53, 1948.14], 0.5)
>>> print(np.round(peak, 3), np.round(omega, 3))
[28.286 13.366] [7.836 9.177]
>>> print(f"{peak[0] / peak[1]:.2f}")
2.12
""",
    "peak_gains": """
Three peaks of the comfort-optimal passive car (Table 5.2, 664.53 N*s/m) in one call,
each what :func:`peak_gain` gives for it:

>>> car = (240.0, 36.0, 16000.0, 160000.0, 664.53, 664.53, 0.5)
>>> peaks = peak_gains(*car, responses=("acceleration", "suspension", "tire"))
>>> for name, (peak, omega) in peaks.items():
...     print(f"{name:12s} {peak:8.4f} {UNITS[name]:3s} at {omega:6.3f} rad/s")
acceleration  28.2860 1/s at  7.836 rad/s
suspension     0.4035 s   at  7.820 rad/s
tire           0.0505 s   at 69.755 rad/s
>>> peaks["tire"] == peak_gain("tire", *car)
True
""",
    "mixed_h2_hinf_damping": """
The Table 5.1 car with a limit 20% above the peak of the road-holding optimum
(1948.14 N*s/m, Table 5.2):

>>> car = (240.0, 36.0, 16000.0, 160000.0)
>>> limit = 1.2 * float(peak_gain("acceleration", *car, 1948.14, 1948.14, 0.5)[0])
>>> best = mixed_h2_hinf_damping(*car, limit)
>>> print(f"{float(best['cs']):.2f} {bool(best['active'])} {float(best['peak'] / limit):.12f}")
1351.29 True 1.000000000000
>>> mixed_h2_hinf_damping(*car, 12.0)
Traceback (most recent call last):
  ...
ValueError: peak_limit 12.0 is unattainable: no passive damper brings the peak sprung-acceleration transmissibility below 12.9996 1/s (reached at cs = 2301.64 N*s/m)
""",
}

PEAKS = {
    "module": "peaks",
    "subject": "the quarter car",
    "source": "thesis sections 5.3.3 and 6.2",
    "points": {
        "skyhook-sharp": {**TABLE_3_1, "coff": 5.0, "con": 2156.0, "alpha": 1.0},
        "hybrid-sharp": {**TABLE_3_1, "coff": 2.0, "con": 1500.0, "alpha": 0.9},
        "passive-stiff": {**TABLE_3_1, "coff": 30000.0, "con": 30000.0, "alpha": 0.5},
        "passive-comfort": {**TABLE_3_1, "coff": 664.53, "con": 664.53, "alpha": 0.5},
    },
    "mixed": {
        "design": "passive_damping", "index": "acceleration", "peak": "acceleration", "reference": "tire",
        "factors": (1.05, 1.1, 1.2, 1.5, 2.0, 2.5), "critical": 2 * sqrt(ks * ms),
        "peak_words": "sprung-acceleration", "source": "thesis section 6.2, after section 5.3.3",
        "index_source": "(2.16)", "optimum_source": "Table 5.2",
        "motivation": (
            "Section 5.3.3 shows that the damper minimising the comfort index raises the resonance peak of "
            "the sprung acceleration; section 6.2 recommends minimising the H2 index subject to a maximum "
            "acceptable peak."
        ),
        "motivation_tex": "Section 5.3.3 observes this trade-off; section 6.2 proposes minimising the $H_{2}$ index under a peak limit $L$.",
    },
}


model = Model(
    name="quarter_car",
    title="Quarter-car transfer functions and mean-square responses (thesis chapter 3, Appendix 1)",
    bodies={SPRUNG: point_mass(ms, "sprung mass"), UNSPRUNG: point_mass(mu, "unsprung mass")},
    roads=[ROAD],
    elements=[
        spring(ks, SPRUNG, UNSPRUNG, name="suspension spring"),
        semiactive(coff, con, alpha, SPRUNG, UNSPRUNG, name="semiactive damper"),
        spring(ku, UNSPRUNG, ROAD, name="tire spring"),
    ],
    responses={**RESPONSES, "weighted_acceleration": ISO_COMFORT},
    parameters=[ms, mu, ks, ku, coff, con, alpha],
    states=STATES,
    design={
        "passive_damping": passive(
            coff, con, indices=tuple(RESPONSES),
            combined={
                "tire_suspension": ("tire", "suspension"),
                "unsprung_sprung_acceleration": ("unsprung_acceleration", "acceleration"),
                "unsprung_sprung_velocity": ("unsprung_velocity", "sprung_velocity"),
            },
            source="Table 5.2, (5.18)", combined_source="section 5.3.2",
        ),
        "passive_damping_iso": passive(coff, con, indices=("weighted_acceleration",), source="ISO 2631-1 (beyond the thesis)"),
        "alpha": variable(alpha, indices=("acceleration", "suspension", "tire"),
                          requires=[(con, coff, "with con == coff alpha has no effect")], source="section 5.4.2"),
    },
    points=configuration_points(),
    reparametrisations=[DIMENSIONLESS],
    references={
        "examples": EXAMPLES,
        "peak_examples": PEAK_EXAMPLES,
        "peaks": PEAKS,
        "coefficient_source": "thesis (3.8)-(3.10)",
        "mean_square_source": "Appendix 1 for acceleration, suspension and tire, (2.16) in the passive limit",
        "denominator": "D_SA",
        "denominator_source": "(3.8)",
        "state_space_source": "(3.6), (5.19)-(5.20)",
        "passive_damping": {"source": "Table 5.2", "at": TABLE_3_1,
                            "values": {"acceleration": 664.53, "tire": 1948.14, "sprung_velocity": 1944.41,
                                       "unsprung_velocity": 5430.66, "unsprung_acceleration": 15772.2}},
        "alpha": {"source": "section 5.4.2", "at": {**TABLE_3_1, "coff": 196.0, "con": 2156.0},
                  "values": {"acceleration": 0.698, "suspension": 0.655, "tire": 0.255}},
    },
    description=(
        "The semiactive damper is the thesis's passive representation (section 2.4, Fig 3.1): ``coff`` "
        "between the masses, ``alpha*(con - coff)`` from the sprung mass to the sky, "
        "``(1 - alpha)*(con - coff)`` from the unsprung mass to the sky.  A passive damper ``cs`` is "
        "``coff == con == cs``; skyhook is ``alpha = 1``, groundhook ``alpha = 0``.  ``suspension`` is "
        "sprung minus unsprung position (chapter 5's ``x2 - x1``, chapter 3's state ``x1``); ``tire`` is "
        "unsprung minus road position."
    ),
    source="thesis chapter 3, Fig 3.1, Table 3.1",
)
