"""Scalars in, NumPy scalars out; arrays in, arrays out (issue 12).

Every public function of every generated module is called twice: with scalars (each
0-d result must be ``np.float64``, ``np.complex128`` or ``np.bool_``, never a 0-d
``ndarray``) and with its first parameter a length-3 array (every per-point result
keeps that axis).  The arguments come from each module's own ``NOMINAL`` and
signature, so a new model is covered without editing this file.
"""
from __future__ import annotations

import importlib
import inspect
import json
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text())

SCALAR_TYPES = (np.float64, np.complex128, np.bool_)

#: Arguments that are not model parameters, by name: the value each function expects.
EXTRA = {
    "omega": 12.0, "beta": 0.5, "peak_limit": 20.0, "alpha": 0.5,
    "rm": 0.15, "rk": 10.0, "zeta_off": 0.05, "zeta_on": 0.55,
}


def public_functions():
    cases = []
    for name in ["peaks", *MANIFEST["models"]]:
        module = importlib.import_module(f"generated.{name}")
        for attr in getattr(module, "__all__", []):
            function = getattr(module, attr)
            # control_system returns python-control objects; full_car's config API
            # returns matrices (checked in test_full_car_generated)
            if inspect.isfunction(function) and attr not in ("control_system", "state_matrices",
                                                             "output_matrices", "parameters"):
                cases.append(pytest.param(module, function, id=f"{name}.{attr}"))
    return cases


def arguments(module, function, first_as_array: bool):
    nominal = dict(getattr(module, "NOMINAL", {}))
    if not nominal:  # peaks: the thesis quarter car's parameters
        nominal = dict(importlib.import_module("generated.quarter_car").NOMINAL)
    args, array_name = [], None
    for parameter in inspect.signature(function).parameters.values():
        if parameter.default is not inspect.Parameter.empty:
            break
        if parameter.name == "response":
            args.append(module.RESPONSES[0] if hasattr(module, "RESPONSES") else "acceleration")
            continue
        value = nominal[parameter.name] if parameter.name in nominal else EXTRA[parameter.name]
        if first_as_array and array_name is None:
            array_name = parameter.name
            value = np.array([0.9, 1.0, 1.1]) * value
        args.append(value)
    return args


def leaves(result):
    if isinstance(result, dict):
        for value in result.values():
            yield from leaves(value)
    elif isinstance(result, (tuple, list)):
        for value in result:
            yield from leaves(value)
    else:
        yield result


@pytest.mark.parametrize("module, function", public_functions())
def test_scalar_arguments_give_numpy_scalars(module, function):
    found = list(leaves(function(*arguments(module, function, first_as_array=False))))
    assert found
    for value in found:
        if isinstance(value, np.ndarray):
            # matrices (state_space) are arrays by nature; a 0-d array is the defect
            assert value.ndim > 0, f"{function.__name__} returned a 0-d array"
        else:
            assert isinstance(value, SCALAR_TYPES), f"{function.__name__} returned {type(value).__name__}"


@pytest.mark.parametrize("module, function", public_functions())
def test_array_arguments_give_arrays(module, function):
    found = list(leaves(function(*arguments(module, function, first_as_array=True))))
    assert found
    for value in found:
        assert isinstance(value, np.ndarray) and value.shape[:1] == (3,), (
            f"{function.__name__} lost the broadcast axis: {type(value).__name__} {np.shape(value)}")
