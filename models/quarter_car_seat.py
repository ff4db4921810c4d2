"""The thesis quarter car with a seat-and-driver mass ``mp`` on a spring ``kp`` and a
damper ``cp`` above the sprung mass (beyond the thesis; the full car of chapter 4
takes the seat as a point of the rigid body).

Ride comfort where the driver sits: the seat's acceleration, raw and weighted by
ISO 2631-1 ``Wk``, and the seat's travel relative to the body.
"""
from derive.vocabulary import (
    ISO_2631_WK, Model, acceleration, damper, damping, deflection, height, mass, passive, point_mass, rate,
    semiactive, spring, state, stiffness, weighted,
)

from quarter_car import (
    ROAD, SPRUNG, STATES, UNSPRUNG, alpha, coff, con, configuration_points, ks, ku, ms, mu, quarter_car_responses,
)

SEAT = "seat"
mp = mass("mp", 50.0, 130.0, 80.0, "seat and driver mass", r"M_{p}")
kp = stiffness("kp", 2e4, 2e5, 5e4, "seat stiffness", r"K_{p}")
cp = damping("cp", 0.0, 4000.0, 1000.0, "seat damping", r"C_{p}")

model = Model(
    name="quarter_car_seat",
    title="Quarter car with a seat and driver: transfer functions and mean-square responses",
    bodies={SPRUNG: point_mass(ms, "sprung mass"), UNSPRUNG: point_mass(mu, "unsprung mass"),
            SEAT: point_mass(mp, "seat and driver")},
    roads=[ROAD],
    elements=[
        spring(ks, SPRUNG, UNSPRUNG, name="suspension spring"),
        semiactive(coff, con, alpha, SPRUNG, UNSPRUNG, name="semiactive damper"),
        spring(ku, UNSPRUNG, ROAD, name="tire spring"),
        spring(kp, SEAT, SPRUNG, name="seat spring"),
        damper(cp, SEAT, SPRUNG, name="seat damper"),
    ],
    responses={
        **quarter_car_responses(),
        "seat_acceleration": acceleration(SEAT, "seat acceleration", r"\ddot{x}_{p}"),
        "seat_deflection": deflection(SEAT, SPRUNG, "seat deflection, seat minus sprung mass", r"x_{p} - x_{2}"),
        "seat_weighted_acceleration": weighted(acceleration(SEAT), ISO_2631_WK,
                                               "seat acceleration weighted by ISO 2631-1 Wk", r"W_{k} \ddot{x}_{p}"),
    },
    parameters=[ms, mu, ks, ku, coff, con, alpha, mp, kp, cp],
    states=STATES + [
        state("x5", height(SEAT) - height(SPRUNG), "seat deflection, seat minus sprung mass, m"),
        state("x6", rate(SEAT), "seat velocity, m/s"),
    ],
    design={"passive_damping": passive(coff, con, indices=("seat_acceleration", "seat_weighted_acceleration",
                                                            "acceleration", "tire"),
                                       source="comfort and road-holding indices of this car")},
    points={label: {**values, "mp": 80.0, "kp": 5e4, "cp": 1000.0} for label, values in configuration_points().items()},
    references={"denominator": "D", "nominal_source": "Table 3.1, configuration B hybrid; seat 80 kg at 4 Hz"},
    description=(
        "The thesis quarter car (Fig 3.1, the semiactive damper in its passive representation of section "
        "2.4) with a seat-and-driver mass ``mp`` above the sprung mass, on a spring ``kp`` and a damper "
        "``cp`` in parallel."
    ),
    source="thesis chapter 3 with a seat",
)
