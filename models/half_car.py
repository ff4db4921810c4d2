"""A half car (pitch plane, 4 DOF): one side of the thesis full car of chapter 4.

A rigid body that heaves and pitches by small angles, a front and a rear wheel, the
thesis's semiactive damper front and rear in its passive representation (section 2.4),
on one road: the rear wheel meets the front wheel's profile a wheelbase ``lf + lr``
later.

Values (Table 4.1 per axle).  The half car is the left (or right) side of the full
car: every corner value of Table 4.1 is kept as printed (front ``mu = 40 kg``,
``ks = 19960 N/m``, ``coff = 258``, ``con = 2838 N s/m``; rear ``35.5 kg``,
``17500 N/m``, ``324``, ``3564 N s/m``; tires ``175500 N/m``; passive
``cs = 1290`` front and ``1620 N s/m`` rear, section 4.1), and the body's mass and pitch
inertia are halved (``Ms / 2 = 730 kg``, ``Iyy / 2 = 1230 kg m^2``), with the axle
distances ``lf = 1.011 m``, ``lr = 1.803 m`` and the driver ``xd = -0.32 m`` forward
of the c.g.  The full car is symmetric left to right in all of these, so on identical
left and right tracks (no roll) its heave, pitch and each side's deflections are
exactly this model's; the anti-roll bars, the roll inertia and the track widths only
act in roll.  (An axle-lumped model, both wheels of an axle in one, with ``Ms``,
``Iyy`` and every corner value doubled, has the same transfer functions.)

Design (issue 24, item 5): ``passive_damping``, the front and rear passive damping
``csf`` (``cofff = conf``) and ``csr`` (``coffr = conr``), N s/m, as a design of two
variables: ``optimal_passive_damping(<the other parameters>, speed, tracks="identical")``
minimises jointly, at the forward speed and with the wheelbase delay, the comfort index
(the driver seat's Wk-weighted acceleration) and each road-holding index (the front and
the rear tire deflection); ``pareto_passive_damping`` trades two of them.  With
``coff = con`` the skyhook share ``alpha`` has no effect (it is held at its nominal 0.5).

Sign conventions as the full car's (Appendix 3): heave up; a body point ``x`` forward of
the c.g. moves up by ``z - x theta`` (positive pitch lowers the front).
"""
from derive.vocabulary import (
    ISO_2631_WK, Model, acceleration, damping, deflection, fraction, inertia, length, mass, offset, passive,
    point_mass, road, rigid_body, semiactive, spring, stiffness, variables, weighted,
)

BODY = "body"
AXLES = ("front", "rear")
PASSIVE = {"front": 1290.0, "rear": 1620.0}  # section 4.1, N s/m

ms = mass("ms", 400.0, 1000.0, 730.0, "sprung mass of one side (Ms / 2)", r"M_{s}")
Iyy = inertia("Iyy", 700.0, 1800.0, 1230.0, "pitch moment of inertia of one side (Iyy / 2)", r"I_{yy}")
mu = {"front": mass("muf", 25.0, 60.0, 40.0, "front unsprung mass", r"M_{u\mathrm{f}}"),
      "rear": mass("mur", 25.0, 60.0, 35.5, "rear unsprung mass", r"M_{u\mathrm{r}}")}
ks = {"front": stiffness("ksf", 1e4, 4e4, 19960.0, "front suspension stiffness", r"K_{s\mathrm{f}}"),
      "rear": stiffness("ksr", 1e4, 4e4, 17500.0, "rear suspension stiffness", r"K_{s\mathrm{r}}")}
ku = {"front": stiffness("kuf", 1e5, 3e5, 175500.0, "front tire stiffness", r"K_{u\mathrm{f}}"),
      "rear": stiffness("kur", 1e5, 3e5, 175500.0, "rear tire stiffness", r"K_{u\mathrm{r}}")}
coff = {a: damping(f"coff{a[0]}", 0.0, 9000.0, round(0.2 * PASSIVE[a], 10), f"{a} off-state damping",
                   rf"C_{{\mathrm{{off}}{a[0]}}}") for a in AXLES}
con = {a: damping(f"con{a[0]}", 0.0, 9000.0, round(2.2 * PASSIVE[a], 10), f"{a} on-state damping",
                  rf"C_{{\mathrm{{on}}{a[0]}}}") for a in AXLES}
alpha = fraction("alpha", 0.0, 1.0, 0.5, "skyhook share of the switched damping", r"\alpha")
lf = length("lf", 0.8, 1.8, 1.011, "c.g. to front axle", r"l_{f}")
lr = length("lr", 0.8, 2.0, 1.803, "rear axle to c.g.", r"l_{r}")
xd = offset("xd", -1.0, 1.0, -0.32, "driver seat, forward of the c.g.", r"x_{d}")

POINTS = {"front": (lf, 0), "rear": (-lr, 0), "driver": (xd, 0)}
ROADS = [road("front_road", track="road"), road("rear_road", track="road", behind=lf + lr)]


def wheel(axle):
    return f"{axle}_wheel"


elements = []
for axle, r in zip(AXLES, ("front_road", "rear_road")):
    elements += [
        spring(ks[axle], f"{BODY}.{axle}", wheel(axle), name=f"{axle} suspension spring"),
        semiactive(coff[axle], con[axle], alpha, f"{BODY}.{axle}", wheel(axle), name=f"{axle} semiactive damper"),
        spring(ku[axle], wheel(axle), r, name=f"{axle} tire spring"),
    ]

responses = {
    "heave_acceleration": acceleration(f"{BODY}.heave", "heave acceleration", r"\ddot{z}"),
    "pitch_acceleration": acceleration(f"{BODY}.pitch", "pitch angular acceleration", r"\ddot{\theta}"),
    "seat_acceleration": acceleration(f"{BODY}.driver", "driver seat acceleration (xd)", r"\ddot{z}_{d}"),
    "seat_weighted_acceleration": weighted(acceleration(f"{BODY}.driver"), ISO_2631_WK,
                                           "driver seat acceleration weighted by ISO 2631-1 Wk", r"W_{k} \ddot{z}_{d}"),
    "front_suspension": deflection(f"{BODY}.front", wheel("front"), "front suspension deflection", r"x_{sf}"),
    "rear_suspension": deflection(f"{BODY}.rear", wheel("rear"), "rear suspension deflection", r"x_{sr}"),
    "front_tire": deflection(wheel("front"), "front_road", "front tire deflection", r"x_{uf}"),
    "rear_tire": deflection(wheel("rear"), "rear_road", "rear tire deflection", r"x_{ur}"),
}

model = Model(
    name="half_car",
    title="Half car (pitch plane): mean-square responses on one road, the rear wheel a wheelbase behind",
    bodies={BODY: rigid_body(ms, pitch_inertia=Iyy, points=POINTS, description="sprung body, one side"),
            **{wheel(a): point_mass(mu[a], f"{a} unsprung mass") for a in AXLES}},
    roads=ROADS,
    elements=elements,
    responses=responses,
    parameters=[ms, Iyy, mu["front"], mu["rear"], ks["front"], ks["rear"], ku["front"], ku["rear"],
                coff["front"], con["front"], coff["rear"], con["rear"], alpha, lf, lr, xd],
    references={"nominal_name": "TABLE_4_1_SIDE",
                "nominal_source": "Table 4.1 per side (Ms / 2, Iyy / 2; corner values as printed), hybrid alpha = 0.5"},
    description=(
        "One side of the thesis full car (chapter 4, Table 4.1): body heave and pitch, a front and a rear wheel, "
        "the semiactive dampers in their passive representation (section 2.4), both wheels on one road track, "
        "the rear one ``lf + lr`` behind the front one."
    ),
    design={"passive_damping": variables(passive(coff["front"], con["front"], name="csf", latex=r"C_{s\mathrm{f}}"),
                                         passive(coff["rear"], con["rear"], name="csr", latex=r"C_{s\mathrm{r}}"),
                                         indices=("seat_weighted_acceleration", "front_tire", "rear_tire"))},
    source="thesis chapter 4, Fig 4.1, Table 4.1 (pitch plane)",
)
