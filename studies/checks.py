"""Argument checks of the studies' public helpers, worded as the generated modules word theirs.

The domain checks are :mod:`generated.quarter_car`'s own (``_check_positive`` and its
siblings, which the evaluators run): a bad value is a ``ValueError`` naming the
parameter and the value (``"ms must be positive; got -1.0"``, ``"alpha must lie in
[0, 1]; got nan"`` is ``"alpha is NaN; got nan"``), with the flat index for arrays.  In
front of them :func:`real` converts, and refuses what is not a real number or an array
of them (strings, complex numbers, ``None``, booleans, ragged lists) with a
``TypeError`` naming the parameter.  :func:`count` and :func:`at_most` bound the
parameters that set how long a study runs.
"""
from __future__ import annotations

import math

import numpy as np

from generated.quarter_car import (  # the generated modules' own checks: one wording everywhere
    _check_nonnegative,
    _check_ordered,
    _check_parameters,
    _check_positive,
    _check_real,
    _check_unit_interval,
    _real,
)

__all__ = ["real", "scalar", "positive", "nonnegative", "finite", "unit_interval", "ordered", "car", "count", "at_most"]


def real(name, value):
    """``value`` as a float array (0-d for a scalar): the generated modules' own
    conversion (:func:`generated.quarter_car._real`), so studies and evaluators accept
    and refuse the same values.

    Raises
    ------
    TypeError
        Naming ``name``, unless ``value`` is a real number or a (rectangular) array of
        real numbers; booleans, strings, complex numbers, ``None`` and dates are not.
    """
    return _real(name, value)


def scalar(name, value) -> float:
    """``value`` as a Python float; a ``TypeError`` naming ``name`` for anything but one
    real number."""
    array = real(name, value)
    if array.ndim != 0:
        raise TypeError(f"{name} must be one real number, not an array of shape {array.shape}")
    return float(array)


def _index(array):
    return 0 if array.ndim else None  # arrays: the message gives the flat index


def positive(name, value):
    """:func:`real`, then positive and finite (``ValueError`` naming ``name``)."""
    array = real(name, value)
    _check_positive(name, array, _index(array))
    return array


def nonnegative(name, value):
    """:func:`real`, then non-negative and finite."""
    array = real(name, value)
    _check_nonnegative(name, array, _index(array))
    return array


def finite(name, value):
    """:func:`real`, then finite (not NaN, not infinite)."""
    array = real(name, value)
    _check_real(name, array, _index(array))
    return array


def unit_interval(name, value):
    """:func:`real`, then in ``[0, 1]``."""
    array = real(name, value)
    _check_unit_interval(name, array, _index(array))
    return array


def ordered(name, low_name, value, low):
    """``value >= low`` elementwise (both already :func:`real`), else a ``ValueError``
    naming ``name`` (``"con must not be below coff (con < coff); got 100.0"``)."""
    value, low = np.broadcast_arrays(value, low)
    _check_ordered(name, f"{low_name} ({name} < {low_name})", value, low, _index(value))


def car(ms, mu, ks, ku, coff, con, alpha):
    """The quarter car and its damper, each :func:`real`, checked as
    :func:`generated.quarter_car.mean_square` checks them: masses and stiffnesses
    positive, ``coff`` and ``con`` non-negative with ``con >= coff``, ``alpha`` in
    ``[0, 1]``, all finite.  Returns the seven float arrays."""
    names = ("ms", "mu", "ks", "ku", "coff", "con", "alpha")
    arrays = [real(n, v) for n, v in zip(names, (ms, mu, ks, ku, coff, con, alpha))]
    index = 0 if any(a.ndim for a in arrays) else None
    _check_parameters(*arrays, offset=index)  # con >= coff included
    return arrays


def count(name, value, low, high):
    """An integer in ``[low, high]``: ``TypeError`` naming ``name`` for a non-integer,
    ``ValueError`` outside the range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(f"{name} must be an integer; got {value!r}")
    if not low <= value <= high:
        raise ValueError(f"{name} must lie in [{low}, {high}]; got {value!r}")
    return int(value)


def at_most(name, value, limit, why):
    """``value`` (a number already checked) at most ``limit``, else a ``ValueError``
    naming ``name`` and saying ``why`` the limit is there."""
    if not value <= limit:
        shown = f"{value:.4g}" if isinstance(value, float) and math.isfinite(value) else repr(value)
        raise ValueError(f"{name} is too large: {shown} exceeds {limit:.4g} ({why})")
    return value
