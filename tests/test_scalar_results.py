"""Scalars in, NumPy scalars out; arrays in, arrays out (issue 12).

Every public function of every generated module (the list of tests/public_api.py) is
called twice: with scalars (each 0-d result must be ``np.float64``, ``np.complex128``
or ``np.bool_``, never a 0-d ``ndarray``) and with its first numeric argument a
length-3 array (every per-point result keeps that axis).  The arguments come from
each module's own ``NOMINAL`` and signature, so a new model is covered without
editing this file.
"""
from __future__ import annotations

import importlib
import json
from pathlib import Path

import numpy as np
import pytest

from public_api import public_calls

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text())
MODULES = [importlib.import_module(f"generated.{name}") for name in ["h2", "peaks", *MANIFEST["models"]]]
CASES = [pytest.param(function, kwargs, id=f"{m.__name__}.{name}")
         for m in MODULES for name, function, kwargs in public_calls(m)]

SCALAR_TYPES = (np.float64, np.complex128, np.bool_)


def leaves(result):
    if isinstance(result, dict):
        for value in result.values():
            yield from leaves(value)
    elif isinstance(result, (tuple, list)):
        for value in result:
            yield from leaves(value)
    else:
        yield result


@pytest.mark.parametrize("function, kwargs", CASES)
def test_scalar_arguments_give_numpy_scalars(function, kwargs):
    found = list(leaves(function(**kwargs)))
    assert found
    for value in found:
        if isinstance(value, np.ndarray):
            # matrices (state_space) are arrays by nature; a 0-d array is the defect
            assert value.ndim > 0, f"{function.__name__} returned a 0-d array"
        else:
            assert isinstance(value, SCALAR_TYPES), f"{function.__name__} returned {type(value).__name__}"


@pytest.mark.parametrize("function, kwargs", CASES)
def test_array_arguments_give_arrays(function, kwargs):
    first = next(k for k, v in kwargs.items() if not isinstance(v, str) and k != "S0")
    found = list(leaves(function(**{**kwargs, first: np.array([0.9, 1.0, 1.1]) * kwargs[first]})))
    assert found
    for value in found:
        assert isinstance(value, np.ndarray) and value.shape[:1] == (3,), (
            f"{function.__name__} lost the broadcast axis: {type(value).__name__} {np.shape(value)}")
