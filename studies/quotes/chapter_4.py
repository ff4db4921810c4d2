"""Chapter 4 (the full car):
the thesis's words of its checked claims, by record id (format: :mod:`studies.quotes`)."""
from ..claims import Quote

QUOTES = {
    "4.1-coff-front": Quote(
        "4.1", "section 4.1, Table 4.1",
        "Typical values ... Coff = 0.2 Cs (Table 4.1: 258 N.s/m)",
        printed="258"),
    "4.1-con-front": Quote(
        "4.1", "section 4.1, Table 4.1",
        "Typical values ... Con = 2.2 Cs (Table 4.1: 2838 N.s/m)",
        printed="2838"),
    "4.1-coff-rear": Quote(
        "4.1", "section 4.1, Table 4.1",
        "Typical values ... Coff = 0.2 Cs (Table 4.1: 324 N.s/m)",
        printed="324"),
    "4.1-con-rear": Quote(
        "4.1", "section 4.1, Table 4.1",
        "Typical values ... Con = 2.2 Cs (Table 4.1: 3564 N.s/m)",
        printed="3564"),
    "4.1-fourteen-states": Quote(
        "4.1", "section 4.1, (4.1)-(4.5)",
        "only 14 equations are needed in order to describe our seven-degree-of-freedom system"),
    "4.1-front-right-tire-relation": Quote(
        "4.1", "(4.1)-(4.4)",
        "x'15 = (x4 + x12 - x7) - ((x5 + x13) - (x6 + x14)) tf/tr + tf/4 ((x_xi1 - x_xi4)/tf - (x_xi2 - x_xi3)/tr)"),
    "4.2-zeta-front": Quote(
        "4.2", "section 4.2",
        "The damping ratios are in the medium range (for the passive case: zeta_front = 0.169 and zeta_rear = 0.227)",
        printed="0.169"),
    "4.2-zeta-rear": Quote(
        "4.2", "section 4.2",
        "The damping ratios are in the medium range (for the passive case: zeta_front = 0.169 and zeta_rear = 0.227)",
        printed="0.227"),
    "4.2-roll-decoupled": Quote(
        "4.2", "section 4.2",
        "The roll motion is completely decoupled from the heave and pitch motions ... A heave or pitch input yields "
        "no roll response, and similarly, a roll input yields no heave or pitch response"),
    "4.2-fig4.2-4.3-same-conclusions": Quote(
        "4.2", "section 4.2, Figs 4.2-4.3",
        "Figures 4.2 and 4.3 show that the exact same conclusions can be drawn for the full-vehicle model as for the "
        "quarter-car model"),
    "4.2-corners-differ": Quote(
        "4.2", "section 4.2, Figs 4.2-4.3",
        "The four 'quarter cars' of the full vehicle behave differently and do not vibrate at the exact same "
        "frequency"),
    "4.2-peaks-lower-full-acceleration": Quote(
        "4.2", "section 4.2, Figs 4.2(a)-4.3(a)",
        "The main difference is that the peaks obtained near the sprung mass natural frequency and the unsprung mass "
        "natural frequency are lower for the full vehicle model"),
    "4.2-peaks-lower-full-suspension": Quote(
        "4.2", "section 4.2, Figs 4.2(b)-4.3(b)",
        "The main difference is that the peaks obtained near the sprung mass natural frequency and the unsprung mass "
        "natural frequency are lower for the full vehicle model"),
    "4.2-peaks-lower-full-tire": Quote(
        "4.2", "section 4.2, Figs 4.2(c)-4.3(c)",
        "The main difference is that the peaks obtained near the sprung mass natural frequency and the unsprung mass "
        "natural frequency are lower for the full vehicle model"),
    "4.2-hybrid-best-acceleration": Quote(
        "4.2", "section 4.2, Fig 4.3(a)",
        "The hybrid configuration is clearly the best one in order to minimize the vertical acceleration of the "
        "sprung mass for overall frequencies ... It yields by far the lowest rms vertical acceleration"),
    "4.2-hybrid-compromise-deflections": Quote(
        "4.2", "section 4.2, Fig 4.3(b)-(c)",
        "It is also a good compromise for minimizing the suspension deflection and the tire displacement"),
    "4.2-skyhook-low-near-ws": Quote(
        "4.2", "section 4.2, Fig 4.3",
        "The skyhook configuration yields low transmissibilities near the sprung mass natural frequency"),
    "4.2-skyhook-high-near-wu": Quote(
        "4.2", "section 4.2, Fig 4.3",
        "at the cost of higher transmissibilities near the unsprung mass natural frequency"),
    "4.2-groundhook-low-near-wu": Quote(
        "4.2", "section 4.2, Fig 4.3",
        "The groundhook configuration yields low transmissibilities near the unsprung mass natural frequency"),
    "4.2-groundhook-high-near-ws": Quote(
        "4.2", "section 4.2, Fig 4.3",
        "at the cost of much higher transmissibilities near the sprung mass natural frequency"),
    "4.2-groundhook-low-frequency-suspension": Quote(
        "4.2", "section 4.2, Fig 4.3(b)",
        "the groundhook configuration yields much lower suspension deflections at low frequencies than both the "
        "skyhook and hybrid configurations"),
    "4.2-passive-low-frequency": Quote(
        "4.2", "section 4.2, Fig 4.3(b)-(c)",
        "The passive suspension has one advantage over the hybrid semiactive suspension: it yields lower suspension "
        "deflections and tire deflections at low frequencies"),
    "4.2-hybrid-best-rms": Quote(
        "4.2", "section 4.2",
        "the hybrid semiactive suspension is the configuration that yields the best results when the objective is to "
        "minimize the rms vertical acceleration of the sprung mass, the rms tire deflection and the rms suspension "
        "travel"),
    "4.2-pitch-similar-to-heave": Quote(
        "4.2", "section 4.2, Fig 4.4; section 6.1; abstract",
        "Figure 4.4 and Figure 4.5 show that the pitch response to a pitch input and the roll response to a roll "
        "input are both similar to the heave response to a heave input, for each configuration"),
    "4.2-roll-similar-to-heave": Quote(
        "4.2", "section 4.2, Fig 4.5; section 6.1; abstract",
        "Figure 4.4 and Figure 4.5 show that the pitch response to a pitch input and the roll response to a roll "
        "input are both similar to the heave response to a heave input, for each configuration"),
    "4.2-hybrid-least-coupling": Quote(
        "4.2", "section 4.2, Figs 4.6-4.7",
        "Once again, the hybrid configuration yields better overall results, i.e., less coupling between heave and "
        "pitch motions in this case"),
    "4.3-speed-mph": Quote(
        "4.3", "section 4.3",
        "a vehicle speed of 40 km/h (i.e., approximately 25 mph)",
        printed="25"),
    "4.3-front-leaves": Quote(
        "4.3", "section 4.3 on Figs 4.9-4.10",
        "at t = 0.21 s, the right front wheel emerges from the chuck hole",
        printed="0.21"),
    "4.3-rear-enters": Quote(
        "4.3", "section 4.3 on Figs 4.9-4.10",
        "right after, at t = 0.25 s, the rear right wheel enters the chuck hole",
        printed="0.25"),
    "4.3-pitch-forward-roll-right": Quote(
        "4.3", "section 4.3 on Figs 4.9-4.10",
        "At t = 0, the right front wheel enters the chuck hole. The vehicle therefore pitches forward and rolls to "
        "the right"),
    "4.3-pitch-turns": Quote(
        "4.3", "section 4.3, Fig 4.9",
        "at t = 0.25 s, the rear right wheel enters the chuck hole. The pitch angle therefore starts to decrease"),
    "4.3-roll-oscillates": Quote(
        "4.3", "section 4.3, Fig 4.10",
        "while the roll angle starts to increase and eventually oscillates, except for the skyhook configuration"),
    "4.3-skyhook-fastest": Quote(
        "4.3", "section 4.3, Fig 4.9; section 4.3, Fig 4.10",
        "except for the skyhook configuration, which results in a fast attenuation of the pitch and roll motions ... "
        "and the fastest time to eliminate both the pitch and roll motions"),
    "4.3-pitch-peak-ranking": Quote(
        "4.3", "section 4.3, Fig 4.9",
        "it yields the smaller peak pitch angle ... For those criteria, the hybrid configuration comes second, and "
        "the passive configuration third"),
    "4.3-roll-peak-ranking": Quote(
        "4.3", "section 4.3, Fig 4.10",
        "the smaller roll peak angle ... the hybrid configuration comes second, and the passive configuration third"),
    "4.3-pitch-settling-ranking": Quote(
        "4.3", "section 4.3, Fig 4.9",
        "and the fastest time to eliminate both the pitch and roll motions. For those criteria, the hybrid "
        "configuration comes second, and the passive configuration third"),
    "4.3-roll-settling-ranking": Quote(
        "4.3", "section 4.3, Fig 4.10",
        "For those criteria, the hybrid configuration comes second, and the passive configuration third"),
    "4.3-groundhook-poor": Quote(
        "4.3", "section 4.3, Fig 4.9; section 4.3, Fig 4.10",
        "Clearly, the groundhook configuration yields very poor results for both the pitch and roll angles"),
    "4.3-pitch-skyhook": Quote(
        "4.3", "section 4.3, Fig 4.9",
        "The skyhook configuration yields a peak pitch angle approximately 35% smaller than the peak pitch angle "
        "obtained with the passive configuration",
        printed="0.35"),
    "4.3-pitch-hybrid": Quote(
        "4.3", "section 4.3, Fig 4.9",
        "while the hybrid configuration yields a reduction in peak pitch angle of approximately 20%",
        printed="0.20"),
    "4.3-roll-skyhook": Quote(
        "4.3", "section 4.3, Fig 4.10",
        "The skyhook configuration yields a peak roll angle approximately 40% smaller than the peak roll angle "
        "obtained with the passive configuration",
        printed="0.40"),
    "4.3-roll-hybrid": Quote(
        "4.3", "section 4.3, Fig 4.10",
        "while the hybrid configuration yields a reduction in peak roll angle of approximately 20%",
        printed="0.20"),
    "4.3-seat-semiactive-smaller": Quote(
        "4.3", "section 4.3, Fig 4.11",
        "The three semiactive configurations all yield smaller peak accelerations"),
    "4.3-seat-groundhook-slow": Quote(
        "4.3", "section 4.3, Fig 4.11",
        "However, the vertical acceleration does not die out quickly with the groundhook configuration"),
    "4.3-seat-skyhook-fast-oscillations": Quote(
        "4.3", "section 4.3, Fig 4.11",
        "Also, the skyhook configuration yields fast oscillations of the vertical acceleration"),
    "4.3-seat-hybrid-smallest": Quote(
        "4.3", "section 4.3, Fig 4.11",
        "The hybrid configuration clearly yields the best results. It yields the smallest peak acceleration"),
    "4.3-seat-hybrid": Quote(
        "4.3", "section 4.3, Fig 4.11",
        "the reduction of peak acceleration is approximately 50% compared with the passive case",
        printed="0.50"),
    "4.3-rear-suspension-only-groundhook": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "The only semiactive configuration that yields a smaller peak deflection than the passive suspension is the "
        "groundhook configuration"),
    "4.3-rear-suspension-groundhook-slow": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "However, the deflection of the right rear suspension does not die out quickly with the groundhook "
        "configuration"),
    "4.3-rear-suspension-skyhook-high": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "The skyhook configuration yields a high deflection peak"),
    "4.3-rear-suspension-hybrid-best-semiactive": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "Among the semiactive configurations, the hybrid configuration yields the best results"),
    "4.3-rear-suspension-hybrid-rebound": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "Compared to the passive suspension, it yields a slightly higher peak deflection in rebound (extension) than "
        "for a passive suspension"),
    "4.3-rear-suspension-hybrid-jounce": Quote(
        "4.3", "section 4.3, Fig 4.12",
        "and a smaller peak deflection in jounce (compression)"),
    "4.3-rear-tire-hybrid-better": Quote(
        "4.3", "section 4.3, Fig 4.13",
        "The hybrid configuration yields better results than the skyhook and the groundhook configurations"),
    "4.3-rear-tire-extension-same": Quote(
        "4.3", "section 4.3, Fig 4.13",
        "It yields approximately the same peak deflection in extension than a passive suspension",
        printed="1"),
    "4.3-rear-tire-compression-smaller": Quote(
        "4.3", "section 4.3, Fig 4.13",
        "but a slightly smaller peak in compression"),
    "4.2-hybrid-best-rms-random-road": Quote(
        "4.2", "section 4.2 (tested on a random road with the wheelbase delay, issue 24)",
        "the hybrid semiactive suspension is the configuration that yields the best results when the objective is to "
        "minimize the rms vertical acceleration of the sprung mass, the rms tire deflection and the rms suspension "
        "travel"),
    "4.3-pitch-roll-ranking-random-road": Quote(
        "4.3", "section 4.3, Figs 4.9-4.10 (tested on a random road with the wheelbase delay, issue 24)",
        "The skyhook configuration yields the best results: it yields the smaller peak pitch angle, the smaller roll "
        "peak angle ... For those criteria, the hybrid configuration comes second, and the passive configuration "
        "third. Clearly, the groundhook configuration yields very poor results for both the pitch and roll angles"),
}
