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

#: The thesis's responses (DESIGN.md names), with the sources of their formulas.
RESPONSES = {
    "acceleration": acceleration(SPRUNG, "sprung-mass acceleration", r"\ddot{x}_{2}",
                                 "(3.8), (3.12), Appendix 1; passive (2.16)"),
    "suspension": deflection(SPRUNG, UNSPRUNG, "suspension deflection x2 - x1", r"x_{2} - x_{1}",
                             "(3.9), (3.13), Appendix 1"),
    "tire": deflection(UNSPRUNG, ROAD, "tire deflection x1 - x_in", r"x_{1} - x_{\mathrm{in}}",
                       "(3.10), (3.14), Appendix 1"),
    "sprung_velocity": velocity(SPRUNG, "sprung-mass velocity", r"\dot{x}_{2}", "section 5.2 (no printed form)"),
    "unsprung_velocity": velocity(UNSPRUNG, "unsprung-mass velocity", r"\dot{x}_{1}", "section 5.2 (no printed form)"),
    "unsprung_acceleration": acceleration(UNSPRUNG, "unsprung-mass acceleration", r"\ddot{x}_{1}",
                                          "Table 5.2 (no printed form)"),
}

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


def _points():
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
    points=_points(),
    reparametrisations=[DIMENSIONLESS],
    references={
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
