"""The thesis quarter car with a tire damper ``ct`` in parallel with the tire spring
(beyond the thesis, which neglects tire damping, section 3.1).

With ``ct > 0`` the unsprung mass feels the road velocity directly: its acceleration
has a direct feed-through of the white-noise road velocity and an infinite mean
square (finite at ``ct = 0``), which the engine finds from the model.
"""
from derive.vocabulary import Model, damper, damping, passive, point_mass, semiactive, spring

from quarter_car import (
    ROAD, SPRUNG, STATES, TABLE_3_1, UNSPRUNG, alpha, coff, con, configuration_points, ks, ku, ms, mu,
    quarter_car_responses,
)

ct = damping("ct", 0.0, 1000.0, 150.0, "tire damping", r"C_{t}")

model = Model(
    name="quarter_car_tire_damping",
    title="Quarter car with tire damping: transfer functions and mean-square responses",
    bodies={SPRUNG: point_mass(ms, "sprung mass"), UNSPRUNG: point_mass(mu, "unsprung mass")},
    roads=[ROAD],
    elements=[
        spring(ks, SPRUNG, UNSPRUNG, name="suspension spring"),
        semiactive(coff, con, alpha, SPRUNG, UNSPRUNG, name="semiactive damper"),
        spring(ku, UNSPRUNG, ROAD, name="tire spring"),
        damper(ct, UNSPRUNG, ROAD, name="tire damper"),
    ],
    responses=quarter_car_responses(),
    parameters=[ms, mu, ks, ku, coff, con, alpha, ct],
    states=STATES,
    design={"passive_damping": passive(coff, con, source="Table 5.2's indices for this car")},
    points={label: {**values, "ct": 150.0} for label, values in configuration_points().items()}
    | {"no-tire-damping": {**TABLE_3_1, "coff": 196.0, "con": 2156.0, "alpha": 0.5, "ct": 0.0}},
    references={"denominator": "D", "nominal_source": "Table 3.1, configuration B hybrid, ct = 150 N s/m"},
    description=(
        "The thesis quarter car (Fig 3.1, the semiactive damper in its passive representation of section "
        "2.4) with a linear tire damper ``ct`` between the unsprung mass and the road, in parallel with the "
        "tire spring ``ku``."
    ),
    source="thesis chapter 3 with a tire damper",
)
