"""Captions of the thesis figures, verbatim (OCR text of the thesis), for the
figure index ``results/figures/README.md`` that pairs each regenerated figure with
the figure it reproduces."""

#: Thesis figure number -> caption as printed.
THESIS = {
    '2.1': 'Passive, Active, and Semiactive Suspensions',
    '2.2': '2DOF Quarter-Car Model',
    '2.3': 'Passive Suspension Transmissibility: (a) Sprung Mass Transmissibility; (b) Unsprung Mass Transmissibility',
    '2.4': 'Skyhook Damper Configuration',
    '2.5': 'Skyhook Configuration Transmissibility: (a) Sprung Mass Transmissibility; (b) Unsprung Mass Transmissibility',
    '2.6': 'Semiactive Equivalent Model',
    '2.7': 'Skyhook Control Illustration',
    '2.8': 'Groundhook Damper Configuration',
    '2.9': 'Groundhook Configuration Transmissibility: (a) Sprung Mass Transmissibility; (b) Unsprung Mass Transmissibility',
    '2.10': 'Hybrid Configuration',
    '2.11': 'Hybrid Configuration Transmissibility: (a) Sprung Mass Transmissibility; (b) Unsprung Mass Transmissibility',
    '2.12': 'Transmissibility Comparison of Passive and Semiactive Dampers: (a) Sprung Mass Transmissibility; (b) Unsprung Mass Transmissibility',
    '2.13': 'Actual Passive Representation of Semiactive Suspension – Hybrid Configuration',
    '3.1': 'Quarter-Car Suspension System: (a) Passive Configuration; (b) Semiactive Configuration',
    '3.2': 'Effect of Damping on the Vertical Acceleration Response: (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.3': 'Effect of Damping on Suspension Deflection Response: (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.4': 'Effect of Damping on Tire Deflection Response: (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.5': 'Relationship Between RMS Acceleration and RMS Suspension Travel (Mass Ratio 0.15): (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.6': 'Relationship Between RMS Acceleration and RMS Tire Deflection (Mass Ratio 0.15): (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.7': 'Relationship Between RMS Tire Deflection and RMS Suspension Travel (Mass Ratio 0.15): (a) Passive; (b) Groundhook; (c) Hybrid; (d) Skyhook',
    '3.8': 'Comparison Between the Performances of a Passive Suspension and a Hybrid Semiactive Suspension (Mass Ratio: 0.15; Stiffness Ratio: 10)',
    '4.1': 'Full-Vehicle Diagram (adapted from [2])',
    '4.2': 'Heave Response to Heave Input of 1 m/s Amplitude Using Quarter Car Approximation: (a) Vertical Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.3': 'Heave Response to Heave Input of 1 m/s Amplitude at Each Corner: (a) Vertical Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.4': 'Pitch Response to Pitch Input of 1 m/s Amplitude at Each Corner: (a) Angular Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.5': 'Roll Response to Roll Input of 1 m/s Amplitude at Each Corner: (a) Angular Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.6': 'Pitch Response to Heave Input of 1 m/s Amplitude at Each Corner: (a) Angular Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.7': 'Heave Response to Pitch Input of 1 m/s Amplitude at Each Corner: (a) Vertical Acceleration; (b) Suspension Deflection; (c) Tire Deflection',
    '4.8': 'Road Profile Used to Compute the Response of the Vehicle',
    '4.9': 'Pitch Response of the Vehicle When Subjected to the “Chuck Hole” Road Disturbance',
    '4.10': 'Roll Response of the Vehicle When Subjected to the “Chuck Hole” Road Disturbance',
    '4.11': 'Vertical Acceleration at the Right Front Seat Due to the “Chuck Hole” Road Disturbance',
    '4.12': 'Deflection of the Right Rear Suspension Due to the “Chuck Hole” Road Disturbance',
    '4.13': 'Deflection of the Right Rear Tire Due to the “Chuck Hole” Road Disturbance',
    '5.1': 'Quarter - Car Model: (a) Passive Suspension; (b) Semiactive Suspension',
    '5.2': 'Effect of Damping on the Vertical Acceleration of the Sprung Mass',
    '5.3': 'Effect of Damping on Suspension Displacement',
    '5.4': 'Effect of Damping on Tire Displacement',
    '5.5': 'Effect of Damping on the Comfort Performance Index for the Semiactive Suspension: (a) Groundhook; (b) Hybrid with $\\alpha = 0.5$ ; (c) Skyhook',
    '5.6': 'Effect of Damping on the Suspension Displacement Index for the Semiactive Suspension: (a) Groundhook; (b) Hybrid with $\\alpha = 0.5$ ; (c) Skyhook',
    '5.7': 'Effect of Damping on the Road Holding Quality Index for the Semiactive Suspension: (a) Groundhook; (b) Hybrid with $\\alpha = 0.5$ ; (c) Skyhook',
    '5.8': 'Effect of Alpha on the Vertical Acceleration of the Sprung Mass',
    '5.9': 'Effect of Alpha on Suspension Displacement',
    '5.10': 'Effect of Alpha on Tire Displacement',
}

#: Figures the thesis does not have -> what they show.
NEW = {
    "optimal-alpha-map": "Optimal skyhook share alpha of each index over the damping plane of Figs 5.5-5.7 (section 5.4.2 generalised).",
    "pareto-comfort-road-holding": "Pareto fronts of comfort against road holding for the passive and the hybrid car (section 6.2).",
    "switching-": "Real switching semiactive dampers (on-off and continuous, (2.11)-(2.13)) on a white-noise road, simulated, against the closed forms of the linear passive representation (section 2.4).",
    "pareto-comfort-peak": "Comfort index against the peak sprung-acceleration transmissibility: the mixed H2/H-infinity trade-off (section 6.2).",
}
