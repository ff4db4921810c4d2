"""Real switching semiactive dampers on random roads, against the linear model (issues 6, 14).

The thesis analyses the *passive representation* of the semiactive damper (section
2.4, Fig 3.1), the linear model that the closed forms of :mod:`generated.quarter_car`
evaluate.  A real semiactive damper is one element between the masses whose
coefficient is switched by the sign conditions (2.11)-(2.13), and whose force follows
its command with a lag.  This module is the front door of the real-damper studies and
names everything they offer; each job has its own room:

* :mod:`studies.damper_policies`: the policies (forces, mode tables, the decision rule;
  conventions, the policies' laws and the force lag in its docstring);
* :mod:`studies.real_damper`: one point on a random road (:func:`random_road_rms`,
  :func:`simulate`, the simulation's approximation and statistics);
* :mod:`studies.switching_study`: the section 3.3 grid against the closed forms
  (:func:`study_table`, :func:`accuracy_summary`, :func:`step_convergence`);
* :mod:`studies.switching_figures`: its figures (:func:`figures`);
* :mod:`studies.semiactive_bound`: the best any damper with ``c(t)`` in ``[coff, con]``
  can do on a known road (:func:`semiactive_bound`), and
  :mod:`studies.policy_comparison`: the policies side by side at configuration B;
* :mod:`studies.damper_coefficient`: the damper whose coefficient lags its command, and
  the force limit (``coefficient_lag=``, ``force_limit=`` of :func:`random_road_rms`);
* :mod:`studies.model_dampers`: real dampers in any generated model with a
  ``semiactive`` element, its modes from the generated state space
  (:func:`model_road_rms`: the seat model's seat acceleration, the inerter car);
* :mod:`studies.several_dampers`: several semiactive dampers in one model, the full
  car's four corners (:func:`several_road_rms`);
* :mod:`studies.simulator`: the batch simulator underneath, and
  :mod:`studies.switching_maps`: the damping plane of Figs 5.5-5.7.

``python -m studies.switching`` prints the study's table and summary.
"""
from __future__ import annotations

from generated.quarter_car import mean_square

from . import checks, comfort, figure_style, roads, simulator  # as before the split, for callers that reach them here
from .damper_policies import (_KINDS, _MODES, _OFF, _ON, ALL_POLICIES, CONFIGURATIONS, LITERATURE_POLICIES,
                              LQR_WEIGHTS, POLICIES, SH_ADD_CROSSOVER, _check_lag, _check_policy, _damping_rows,
                              _modes_of_states, clipped_lqr_gain, damper_forces, decision, decision_law,
                              mode_matrices)
from .real_damper import (_WK_DECAY, MAX_CHAIN_STEPS, MAX_CHAINS, MAX_HALVINGS, MAX_SAMPLES, MAX_STEPS, RESPONSES,
                          STEP_TOLERANCE,
                          _check_simulation, _slowest_decay_time, closed_forms, make_point, random_road_rms,
                          relative_rms, simulate, verdict)
from .model_dampers import model_modes, model_road_rms, semiactive_element
from .several_dampers import several_road_rms
from .semiactive_bound import semiactive_bound
from .simulator import exact_discretisation
from .switching_figures import figures
from .switching_study import (_UNITS, SEMIACTIVE_SPLIT, STORED_DIGITS, STUDY_CAP, STUDY_CAR, STUDY_DURATION,
                              STUDY_FINE, STUDY_ROAD, STUDY_ZETA, _study, _study_dampers, accuracy_summary,
                              format_table, linear_model_accuracy, main, needed_by, point_records,
                              step_convergence, stored_table, study_table, verdict_counts)

__all__ = [
    "POLICIES",
    "LITERATURE_POLICIES",
    "ALL_POLICIES",
    "SH_ADD_CROSSOVER",
    "LQR_WEIGHTS",
    "clipped_lqr_gain",
    "decision_law",
    "CONFIGURATIONS",
    "RESPONSES",
    "STUDY_CAR",
    "STUDY_ZETA",
    "STUDY_ROAD",
    "STUDY_DURATION",
    "STUDY_FINE",
    "STUDY_CAP",
    "SEMIACTIVE_SPLIT",
    "MAX_STEPS",
    "MAX_CHAINS",
    "MAX_CHAIN_STEPS",
    "MAX_SAMPLES",
    "STEP_TOLERANCE",
    "MAX_HALVINGS",
    "damper_forces",
    "mode_matrices",
    "decision",
    "exact_discretisation",
    "closed_forms",
    "make_point",
    "relative_rms",
    "verdict",
    "point_records",
    "needed_by",
    "verdict_counts",
    "simulate",
    "random_road_rms",
    "model_road_rms",
    "several_road_rms",
    "model_modes",
    "semiactive_element",
    "semiactive_bound",
    "step_convergence",
    "study_table",
    "STORED_DIGITS",
    "stored_table",
    "linear_model_accuracy",
    "accuracy_summary",
    "format_table",
    "figures",
]


if __name__ == "__main__":
    main()
