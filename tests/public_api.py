"""The public functions of the generated modules, with arguments to call them with:
one list for the tests that call every one of them (input rules, result types)."""
from __future__ import annotations

import inspect
import math

from generated import quarter_car as qc

#: Arguments of public functions that are not model parameters.
EXTRA = {"omega": 10.0, "S0": 1.0, "speed": 20.0, "beta": 0.5, "peak_limit": 20.0, "rm": 0.15, "rk": 10.0,
         "zeta_off": 0.05, "zeta_on": 0.55, "first": "acceleration", "second": "tire"}


def public_calls(module):
    """(name, function, keyword arguments) of every public function taking arrays."""
    nominal = dict(getattr(module, "NOMINAL", qc.NOMINAL))  # peaks: the quarter car
    nominal.setdefault("alpha", 0.5)
    for name in module.__all__:
        function = getattr(module, name)
        if not inspect.isfunction(function) or name in ("control_system", "integral", "parameters",
                                                        "state_matrices", "output_matrices"):
            continue
        kwargs = {}
        for p in inspect.signature(function).parameters.values():
            if p.name == "response":
                kwargs[p.name] = module.RESPONSES[0]
            elif p.name in nominal:
                kwargs[p.name] = nominal[p.name]
            elif p.name in ("first", "second") and name.startswith("pareto_"):
                # two of the design's indices: the quarter cars' acceleration and tire,
                # else its first two (a vehicle's seat acceleration and front tire)
                indices = getattr(module, f"_INDICES_{name[len('pareto_'):].upper()}")
                pair = ("acceleration", "tire") if {"acceleration", "tire"} <= set(indices) else indices[:2]
                kwargs[p.name] = pair[p.name == "second"]
            elif p.name in EXTRA:
                kwargs[p.name] = EXTRA[p.name]
            elif p.name.startswith(("a_", "b_")) and p.name[2:].isdigit():  # h2.integral_n: N = 1, D = (s + 1)^n
                n = sum(q.startswith("b_") for q in inspect.signature(function).parameters) - 1
                kwargs[p.name] = float(math.comb(n, int(p.name[2:]))) if p.name[0] == "b" else 1.0
            elif p.default is inspect.Parameter.empty:
                raise AssertionError(f"{module.__name__}.{name}: no test value for {p.name}")
        yield name, function, kwargs
