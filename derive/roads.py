"""How a road drives a vehicle's road inputs: white-noise sources, shaping filters and
the wheelbase delays, for each tracks model.

Interface (what the delayed-input evaluators consume)
-----------------------------------------------------
``sources(model, tracks)`` returns a tuple of :class:`Source` for ``tracks`` in
:data:`TRACKS`.  Each source is one white noise ``w_k`` of two-sided spectral density
``S0`` (m^2/s per rad/s), mutually independent, shaped by the rational filter
``F_k(s) = sum numerator[i] s^i / sum denominator[i] s^i`` (coefficients *ascending*
in ``s``, exact SymPy expressions in the model's parameters and :data:`SPEED`;
``(1,), (1,)`` for no filter) and fed to road inputs: the road velocity of input
``r`` is ``v_r(t) = sum_k sum_{f in k.feeds, f.road == r} f.gain (F_k w_k)(t - f.delay)``
with ``f.delay = behind / speed`` (s, an expression in length parameters and
:data:`SPEED`; ``behind`` from :func:`derive.vocabulary.road`).  Hence for a response
``y`` with transfer functions ``H_{y,r}`` from the road velocities::

    E[y^2] = S0 sum_k integral |F_k(jw)|^2 |sum_{f in k.feeds} f.gain H_{y,f.road}(jw) e^{-jw f.delay}|^2 dw

Every road input's own velocity spectrum is ``S0`` (white) under every tracks model;
the models differ in how the tracks are related.  A mean square is finite when each
source's ``F_k(s) sum_f gain_f H_{y,f.road}(s)`` is strictly proper and has no pole
on the imaginary axis (a rigid mode the road can excite at ``w = 0`` is cancelled by
a filter that vanishes there, as the ``isotropic`` difference source does).

Tracks models
-------------
``"identical"``
    Every track is the same profile (fully coherent): one source feeding every road,
    gain 1, no filter.
``"independent"``
    One source per track, feeding the roads on that track (gain 1, no filter).
    For a model whose roads are plain names (each on a track of its own, 0 m
    behind) this is exactly the engine's independent inputs.
``"isotropic"``
    Two parallel tracks ``left``/``right`` of an isotropic road surface with waviness
    2 (ISO 8608), lateral distance ``B`` apart (from the model's declared track
    positions).  Dodds and Robson (J. Sound Vib. 31 (1973) 175-183, "The description
    of road surface roughness") show that for an isotropic surface the coherence of
    parallel tracks depends on ``n B`` alone; for the spectrum ``Gd(n) ~ n^-2`` their
    integral gives the real coherence ``gamma(n) = x K_1(x)``, ``x = 2 pi n B`` (the
    cross-spectrum over the auto-spectrum, ``K_1`` the modified Bessel function).  It
    is not rational in ``n``; this model uses the rational approximation
    ``gamma_r(x) = 1 / (1 + (x / XC)^2)`` with :data:`XC` fitted in the max norm
    (:data:`XC_ERROR`: its largest deviation from ``x K_1(x)``).  At speed ``V``,
    ``x = w B / V``, so with ``wc = XC V / B``: the common source
    ``c = (v_left + v_right) / 2`` and the difference ``d = (v_left - v_right) / 2``
    are independent, ``|F_c|^2 = (1 + gamma_r) / 2`` and ``|F_d|^2 = (1 - gamma_r)/2``,
    i.e. ``F_c(s) = (s + sqrt2 wc) / (sqrt2 (s + wc))``, ``F_d(s) = s / (sqrt2 (s +
    wc))``: the common source feeds both tracks with gain 1, the difference source the
    left with +1 and the right with -1.  ``F_d(0) = 0``: the road has no twist at
    very long wavelengths, so the full car's deflections are finite.  A model with
    a single track gets the ``identical`` sources.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .vocabulary import Model, ModelError

#: The vehicle's speed, m/s (positive).
SPEED = sp.Symbol("speed", positive=True)

#: The tracks models, by name.
TRACKS = ("identical", "independent", "isotropic")

#: ``gamma_r(x) = 1 / (1 + (x / XC)^2)`` approximates the isotropic coherence
#: ``x K_1(x)`` (x = 2 pi n B) best in the max norm over ``x >= 0`` among rationals of
#: two digits.
XC = sp.Rational(6, 5)

#: ``max_x |gamma_r(x) - x K_1(x)|`` for :data:`XC` (checked by the tests).
XC_ERROR = 0.035


@dataclass(frozen=True)
class Feed:
    """One road input a source drives: ``gain`` (1) times the source's filtered
    noise, ``delay`` (s) later than at the first axle."""

    road: str
    gain: sp.Expr
    delay: sp.Expr


@dataclass(frozen=True)
class Source:
    """One white noise of density ``S0``, shaped by ``numerator / denominator``
    (ascending coefficients in ``s``) and fed to the road inputs of ``feeds``."""

    name: str
    feeds: tuple
    numerator: tuple = (sp.Integer(1),)
    denominator: tuple = (sp.Integer(1),)

    def filter(self, s: sp.Symbol) -> sp.Expr:
        """``F(s)`` as a SymPy expression in ``s``."""
        num = sum(c * s**k for k, c in enumerate(self.numerator))
        den = sum(c * s**k for k, c in enumerate(self.denominator))
        return num / den


def check_tracks(tracks) -> str:
    """``tracks`` if it names a tracks model; a ValueError naming the choices if not."""
    if not isinstance(tracks, str) or tracks not in TRACKS:
        raise ValueError(f"tracks must be one of {list(TRACKS)}; got {tracks!r}")
    return tracks


def _feeds(model: Model, track_gains: dict) -> tuple:
    return tuple(Feed(r.name, sp.Integer(track_gains[r.track_name]), sp.sympify(r.behind) / SPEED)
                 for r in model.road_inputs() if r.track_name in track_gains)


def sources(model: Model, tracks: str) -> tuple:
    """The independent white-noise sources that drive ``model``'s road inputs under
    the tracks model ``tracks`` (see the module docstring)."""
    check_tracks(tracks)
    names = model.track_names()
    used = [t for t in names if any(r.track_name == t for r in model.road_inputs())]
    if tracks == "identical" or (tracks == "isotropic" and len(used) == 1):
        return (Source("road", _feeds(model, {t: 1 for t in used})),)
    if tracks == "independent":
        return tuple(Source(t, _feeds(model, {t: 1})) for t in used)
    if len(used) != 2:
        raise ModelError(f"{model.where}: tracks='isotropic' is defined for one or two tracks; the roads run on {used}")
    left, right = used
    y_left, y_right = model.track_position(left), model.track_position(right)
    if y_left is None or y_right is None:
        raise ModelError(f"{model.where}: tracks='isotropic' needs the tracks' lateral positions: declare "
                         f"tracks={{{left!r}: y, {right!r}: y}} (m, to the right)")
    separation = sp.sympify(y_right) - sp.sympify(y_left)
    if separation.is_positive is not True and (-separation).is_positive is True:
        separation = -separation
    if separation.is_positive is not True:
        raise ModelError(f"{model.where}: tracks {left!r} and {right!r} must be a positive distance apart; "
                         f"got {separation}")
    wc = XC * SPEED / separation
    root2 = sp.sqrt(2)
    return (
        Source("common", _feeds(model, {left: 1, right: 1}), (root2 * wc, sp.Integer(1)), (root2 * wc, root2)),
        Source("difference", _feeds(model, {left: 1, right: -1}), (sp.Integer(0), sp.Integer(1)), (root2 * wc, root2)),
    )


def isotropic_coherence(x):
    """The rational coherence ``1 / (1 + (x / XC)^2)`` of two tracks, ``x = 2 pi n B``
    (n in cycle/m, B the tracks' distance in m); float or NumPy array."""
    return 1.0 / (1.0 + (x / float(XC)) ** 2)


# --- ISO 8608 road classes (data for generated/roads.py) --------------------------

#: ISO 8608 reference spatial frequency ``n0``, cycle/m.
ISO_8608_N0 = sp.Rational(1, 10)

#: ISO 8608 (1995, 2016) Table 1: class -> (lower limit, geometric mean, upper limit)
#: of ``Gd(n0)``, 1e-6 m^3 (``None``: no limit; A has no lower, H no upper one).
ISO_8608_TABLE = {
    letter: (None if k == 0 else 8 * 4**k, 16 * 4**k, None if k == 7 else 32 * 4**k)
    for k, letter in enumerate("ABCDEFGH")
}

#: The lowest spatial frequency of the band over which ISO 8608 fits its spectra,
#: cycle/m: the default cut-off of the rational low-frequency variant.
ISO_8608_LOWEST = sp.Rational(11, 1000)


def is_vehicle(model: Model) -> bool:
    """A model whose roads have a geometry: declared tracks, or a wheel on another
    road's track or behind the first axle (its mean squares depend on the speed)."""
    inputs = model.road_inputs() if hasattr(model, "road_inputs") else []
    return getattr(model, "tracks", None) is not None or any(
        sp.sympify(r.behind) != 0 or r.track_name != r.name for r in inputs)
