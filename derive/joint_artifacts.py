"""Template data for the joint optima of a design of several variables
(``optimal_<key>`` and ``pareto_<key>`` in ``generated/<model>.py``).

The optimum is found at run time by the multistart trust-region Newton search of
``templates/_joint_optimum_helpers.py.j2`` on the emitted mean square; this module
only prepares the signature, the variables' ranges and the docstring's prose from
the model.
"""
from __future__ import annotations

import sympy as sp

from . import optimize
from . import vocabulary as V
from .indices import Derivation


#: Grid points per variable of the search's starting grid, by the number of variables
#: (more variables: fewer points each; 9 per variable of three: at 7, one car of the
#: benchmark's sample had no grid local minimum in the basin of its tire optimum, b
#: 18 kg beside a basin towards b = 0, and the search returned a minimum 2.7 % higher).
JOINT_GRID = {1: 25, 2: 13, 3: 9, 4: 6}

#: Local searches per car at most: from the grid's best discrete local minima.
JOINT_STARTS = 3


def _number(x: float) -> str:
    return repr(float(x))


def _full_parameters(model: V.Model, joint: optimize.Joint) -> list[str]:
    """The arguments of ``mean_square`` for the points ``rows`` of the cars at the
    variables' values ``x`` (points by variables)."""
    out = []
    position = {v.name: k for k, v in enumerate(joint.variables)}
    for p in model.parameters:
        v = joint.value_of(p.symbol)
        if v is not None:
            out.append(f"x[:, {position[v.name]}]")
        elif p.symbol in joint.fixed:
            out.append(_number(joint.fixed[p.symbol]))
        else:
            out.append(f"{p.name}[rows]")
    return out


def joint_context(der: Derivation, joint: optimize.Joint, examples: dict, vehicle: bool = False,
                  default_tracks: str = "") -> dict:
    """Data for one joint design's functions in ``templates/_joint_designs.py.j2``;
    ``vehicle``: the mean square takes a speed (m/s) and ``tracks`` (default
    ``default_tracks``), and so do the functions."""
    from .artifacts import parameter_rows  # artifacts imports this module

    model = der.model
    args = [p.name for p in joint.arguments]
    if not args:
        raise V.ModelError(f"{model.where}: design {joint.key!r} leaves no parameter to the car: "
                           "optimal_<design> would have no arguments")
    names = [v.name for v in joint.variables]
    variables = [{
        "name": v.name, "unit": v.unit, "description": v.description, "low": _number(v.low),
        "high": _number(v.high), "zero": v.domain == "nonnegative",
        "parameters": ", ".join(str(s) for s in v.parameters),
    } for v in joint.variables]
    notes = [f"* ``{name}`` is not optimised: {why}." for name, why in joint.excluded.items()]
    fixed = ", ".join(f"``{s} = {_number(x)}``" for s, x in joint.fixed.items())
    return {
        "key": joint.key, "function": f"optimal_{joint.key}", "pareto": f"pareto_{joint.key}",
        "args": ", ".join(args), "first_arg": args[0], "parameters": parameter_rows(joint.arguments),
        "variables": variables, "names": names, "count": len(names),
        "full_parameters": _full_parameters(model, joint), "indices": list(joint.indices),
        "notes": notes, "fixed": fixed, "source": joint.source,
        "examples": examples.get(f"optimal_{joint.key}", []),
        "pareto_examples": examples.get(f"pareto_{joint.key}", []),
        "grid": JOINT_GRID.get(len(names), 4), "starts": JOINT_STARTS,
        "quoted_names": ", ".join(f'"{n}"' for n in names),
        "vehicle": vehicle, "default_tracks": default_tracks,
    }


def joint_rows(der: Derivation, examples: dict, vehicle: bool = False, default_tracks: str = "") -> list[dict]:
    """Template data for every joint design of the model."""
    return [joint_context(der, j, examples, vehicle, default_tracks) for j in optimize.joint_designs(der).values()]


def joint_formulas(der: Derivation) -> list:
    """The manifest's formulas of the joint optima (one per design and index): the
    search itself is the formula, its variables, their ranges and the index."""
    from .artifacts import Formula  # artifacts imports this module

    out = []
    for key, joint in optimize.joint_designs(der).items():
        for name in joint.indices:
            expr = sp.Tuple(sp.Symbol("joint_search"), sp.Symbol(name),
                            *[sp.Tuple(v.symbol, sp.Float(v.low), sp.Float(v.high)) for v in joint.variables])
            out.append(Formula(f"{der.model.name}.optimal_{key}.{name}", joint.source or "derived", expr))
    return out
