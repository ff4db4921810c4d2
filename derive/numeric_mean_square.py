"""What the numeric mean-square evaluator of a state-space model needs from the
derivation: its white-noise sources, its filters in modal form and the responses each
source cannot give a finite mean square.

For models beyond the symbolic limit (:data:`derive.indices.SYMBOLIC_STATES`) the
generated module evaluates ``E[y^2] = S0 * integral |sum_j H_j(jw) e^(-jw tau_j)|^2 dw``
exactly from the emitted state space, in the modal form of
``templates/_delayed_mean_square.py.j2`` (one eigendecomposition per car, the delays
through ``e^(lam tau)``), with a state-space fallback where the modal amplitudes may
have lost digits.  This module decides, once, what does not depend on the car:

* the **sources**: each an independent white noise of density ``S0`` feeding road
  inputs (road, gain, delay), grouped into *channels* of equal delay; today every road
  is its own source (independent roads, no delay);
* the **filters**: each weighting ``W(s) = N(s)/D(s)`` by its poles and residues
  (30-digit roots), its value at infinity and at 0;
* the **infinite** responses per source: a velocity feed-through that no filter
  removes (white noise at the output), or a static response to the road heights that
  does not cancel over the source's inputs (the output follows the road's
  displacement, a pole at s = 0).  Both are decided exactly (rational arithmetic at
  random rational points for the static response, Schwartz-Zippel).
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import mpmath as mp
import sympy as sp

from . import vocabulary as V
from .indices import Derivation


@dataclass(frozen=True)
class Channel:
    """Road inputs that one source reaches at the same delay: ``(road index, gain)``
    pairs (gains exact expressions) and the delay (s, an expression)."""

    inputs: tuple
    delay: sp.Expr = sp.Integer(0)


@dataclass(frozen=True)
class Source:
    """One white noise of density ``S0``: its channels and its shaping filter
    ``numerator / denominator`` (ascending coefficients in ``s``, exact expressions;
    ``(1,), (1,)``: none)."""

    name: str
    channels: tuple
    numerator: tuple = (sp.Integer(1),)
    denominator: tuple = (sp.Integer(1),)

    @property
    def shaped(self) -> bool:
        return tuple(self.numerator) != tuple(self.denominator)


def independent_sources(der: Derivation) -> list[Source]:
    """Every road its own source, undelayed (the roads of today's vocabulary)."""
    return [Source(road, (Channel(((i, sp.Integer(1)),)),)) for i, road in enumerate(der.state_space.roads)]


def from_feeds(der: Derivation, sources) -> list[Source]:
    """Sources given as :mod:`derive.roads` gives them (``name``, ``feeds`` of
    ``(road, gain, delay)``, ``numerator``, ``denominator``), their feeds grouped into
    channels of equal delay."""
    roads = list(der.state_space.roads)
    out = []
    for source in sources:
        channels: dict = {}
        for feed in source.feeds:
            delay = sp.simplify(sp.sympify(feed.delay))
            key = next((d for d in channels if sp.simplify(d - delay) == 0), delay)
            channels.setdefault(key, []).append((roads.index(feed.road), sp.sympify(feed.gain)))
        out.append(Source(source.name, tuple(Channel(tuple(v), k) for k, v in channels.items()),
                          tuple(map(sp.sympify, source.numerator)), tuple(map(sp.sympify, source.denominator))))
    return out


def modal_filter(w: V.Weighting, digits: int = 30) -> dict:
    """``W(s) = direct + sum_r residues_r / (s - poles_r)``, ``W(0)``: the filter's
    poles and residues as Python complex numbers (roots at ``digits`` digits)."""
    with mp.workdps(digits):
        num = [mp.mpf(str(sp.N(c, digits + 10))) for c in w.numerator]
        den = [mp.mpf(str(sp.N(c, digits + 10))) for c in w.denominator]
        if len(num) > len(den):
            raise V.ModelError(f"weighting {w.name} is improper")
        roots = mp.polyroots(den[::-1], maxsteps=400, extraprec=4 * digits)
        derivative = [k * den[k] for k in range(1, len(den))]

        def value(c, z):
            return sum(ci * z**i for i, ci in enumerate(c))

        direct = num[len(den) - 1] / den[-1] if len(num) == len(den) else mp.mpf(0)
        residues = [(value(num, r) - direct * value(den, r)) / value(derivative, r) for r in roots]
        order = sorted(range(len(roots)), key=lambda k: (float(mp.re(roots[k])), float(mp.im(roots[k]))))
        return {
            "name": w.name,
            "poles": [complex(roots[k]) for k in order],
            "residues": [complex(residues[k]) for k in order],
            "direct": float(direct),
            "at_zero": float(num[0] / den[0]),
        }


def _rational_point(model: V.Model, rng: random.Random) -> dict:
    point = {}
    for p in model.parameters:
        low = p.low if p.low > 0 or p.domain in ("real",) else p.high * 1e-2
        x = rng.uniform(low, p.high) if p.domain != "unit" else rng.uniform(0.05, 0.95)
        point[p.symbol] = sp.Rational(round(x * 1000), 1000) if x != 0 else sp.Rational(1, 7)
    return point


def static_responses(der: Derivation, points: int = 2, seed: int = 25) -> dict:
    """Per response, the static response to each road height ``E_j - C A^-1 L_j`` at
    ``points`` random rational points (exact), as a list of lists (point, road)."""
    model, ss = der.model, der.state_space
    if not ss.displacement_inputs:
        return {}
    rng = random.Random(seed)
    out = {name: [] for name in model.responses}
    for _ in range(points):
        at = _rational_point(model, rng)
        A = ss.A.xreplace(at)
        L = ss.L.xreplace(at)
        X = A.LUsolve(L)
        for name in model.responses:
            row = ss.E[name].xreplace(at) - ss.C[name].xreplace(at) * X
            out[name].append([sp.nsimplify(x) for x in row])
    return out


def infinite_sources(der: Derivation, sources: list[Source]) -> dict:
    """``response -> (source index -> reason)`` for the sources whose mean square is
    infinite for that response whatever the car: a white-noise feed-through that no
    filter removes and that cannot vanish."""
    model, ss = der.model, der.state_space
    out = {}
    for name in model.responses:
        w = der.weighted.get(name)
        for k, source in enumerate(sources):
            filters = [f for f in (w, source if source.shaped else None) if f is not None]
            if any(len(f.numerator) < len(f.denominator) for f in filters):
                continue
            for ch in source.channels:
                feed = sp.expand(sum(ss.D[name][0, i] * g for i, g in ch.inputs))
                if feed != 0 and _nonzero_everywhere(model, feed):
                    out.setdefault(name, {})[k] = (
                        "its transfer function from the road velocity is not strictly proper: a direct "
                        "feed-through of the white-noise road velocity")
                    break
    return out


#: A source's steps (static responses to the road heights) cancel where their sum is
#: below this fraction of their magnitudes (rounding; beyond it the output follows
#: the road's displacement and its mean square is infinite).
STEP_CANCELLATION = 1e-10


def static_where(der: Derivation, sources: list[Source]) -> tuple[dict, dict]:
    """Where a response's static response to the road heights (its steps) may not
    cancel over a source: ``(reasons, checks)`` with ``reasons`` ``response -> why
    its mean square is infinite wherever they do not cancel`` and ``checks``
    ``response -> source indices`` whose steps the evaluator must test per car.  A
    source whose steps cancel exactly at random rational cars (an acceleration's:
    a car at rest has none) or whose filter vanishes at s = 0 needs no test."""
    static = static_responses(der)
    reasons, checks = {}, {}
    for name in der.model.responses:
        if not static.get(name):
            continue
        w = der.weighted.get(name)
        for k, source in enumerate(sources):
            filters = [f for f in (w, source if source.shaped else None) if f is not None]
            if any(sp.sympify(f.numerator[0]) == 0 for f in filters):
                continue
            sums = [sp.simplify(sum(values[i] * _rational_gain(g) for ch in source.channels for i, g in ch.inputs))
                    for values in static[name]]
            if all(x == 0 for x in sums):
                continue
            checks.setdefault(name, []).append(k)
            always = all(x != 0 for x in sums) and len(source.channels) == 1
            reasons.setdefault(name, "it follows the road's displacement" + (
                "" if always else f" wherever its static response to the road heights does not cancel over source "
                f"{source.name!r} (for example a road warp on an asymmetric car)")
                + " (a pole at s = 0: a white-noise velocity's displacement has an unbounded variance)")
    return reasons, checks


def feedthrough_where(der: Derivation, sources: list[Source]) -> dict:
    """``response -> reason`` for responses whose feed-through vanishes for some cars
    only (inf where it does not)."""
    out = {}
    for name in der.model.responses:
        w = der.weighted.get(name)
        for source in sources:
            filters = [f for f in (w, source if source.shaped else None) if f is not None]
            if any(len(f.numerator) < len(f.denominator) for f in filters):
                continue
            for ch in source.channels:
                feed = sp.expand(sum(der.state_space.D[name][0, i] * g for i, g in ch.inputs))
                if feed != 0 and not _nonzero_everywhere(der.model, feed):
                    out[name] = (f"where its feed-through {sp.sstr(sp.factor(feed))} of the white-noise road velocity "
                                 "does not vanish, its mean square is infinite")
    return out


def _rational_gain(g):
    return sp.nsimplify(g) if g.is_number else g


def _nonzero_everywhere(model: V.Model, expr: sp.Expr) -> bool:
    """True when ``expr`` (a feed-through) cannot vanish for admissible parameters: a
    product of positive parameters and numbers."""
    positive = {p.symbol for p in model.parameters if p.domain == "positive"}
    factors = sp.Mul.make_args(sp.factor(expr))
    return all(f.is_number and f != 0 or (f.free_symbols <= positive and (f.is_Symbol or f.is_Pow)) for f in factors)


# --- the 30-digit reference of the derive-time check ----------------------------------

def _realise(numerator, denominator):
    """``N/D`` (mpmath numbers, ascending) in controllable canonical form: A, b, c, d."""
    lead = denominator[-1]
    den = [x / lead for x in denominator]
    num = [x / lead for x in numerator] + [mp.mpf(0)] * (len(den) - len(numerator))
    m = len(den) - 1
    direct = num[m]
    num = [num[k] - direct * den[k] for k in range(m)]
    A = mp.zeros(m, m)
    for i in range(m - 1):
        A[i, i + 1] = 1
    for j in range(m):
        A[m - 1, j] = -den[j]
    b = mp.zeros(m, 1)
    b[m - 1] = 1
    return A, b, mp.matrix([num]), direct


def _series(A, Bv, Bh, c, d, e, filt):
    """The state space (A, velocity and height inputs, output row, feed-throughs) in
    series with the filter ``(Aw, bw, cw, dw)``."""
    Aw, bw, cw, dw = filt
    n, m, k = A.rows, Aw.rows, Bv.cols
    Aa = mp.zeros(n + m, n + m)
    Ba, Ha = mp.zeros(n + m, k), mp.zeros(n + m, k)
    ca = mp.zeros(1, n + m)
    for i in range(n):
        for j in range(n):
            Aa[i, j] = A[i, j]
        for j in range(k):
            Ba[i, j], Ha[i, j] = Bv[i, j], Bh[i, j]
        ca[0, i] = dw * c[0, i]
    for i in range(m):
        for j in range(n):
            Aa[n + i, j] = bw[i] * c[0, j]
        for j in range(m):
            Aa[n + i, n + j] = Aw[i, j]
        for j in range(k):
            Ba[n + i, j], Ha[n + i, j] = bw[i] * d[j], bw[i] * e[j]
        ca[0, n + i] = cw[0, i]
    return Aa, Ba, Ha, ca, [dw * x for x in d], [dw * x for x in e]


def _cascade_modes(A, filters, rows, values, cache) -> tuple | None:
    """The modes ``(values, V, V^-1)`` of the car in series with ``filters`` (each
    driven by its row of ``rows``), assembled from the car's modes and each filter's
    (:func:`derive.verify.cascade_modes`), both decomposed once per car and filter;
    ``V^-1`` of the block-triangular ``V = [[Vc, 0], [X, U]]`` as ``[[Vc^-1, 0], [-U^-1
    X Vc^-1, U^-1]]`` (no inverse of the whole cascade); ``None`` where a car mode
    meets a filter mode."""
    from .verify import cascade_modes

    key = ("car modes", tuple(sorted(values.items())))
    if key not in cache:
        lam, V = mp.eig(A)
        cache[key] = (lam, V, mp.inverse(V))
    lam, V, W = cache[key]
    for f, row in zip(filters, rows):
        fkey = ("filter modes", tuple(str(x) for x in f[0]))
        if fkey not in cache:
            mu, U = mp.eig(f[0])
            cache[fkey] = (mu, U, mp.inverse(U))
        mu, U, Uinv = cache[fkey]
        modes = cascade_modes((lam, V), row, f, (mu, U))
        if modes is None:
            return None
        lam, grown = modes
        n, m = V.rows, U.rows
        X = mp.matrix([[grown[n + i, j] for j in range(n)] for i in range(m)])
        Y = Uinv * (X * W)
        inverse = mp.zeros(n + m, n + m)
        for i in range(n):
            for j in range(n):
                inverse[i, j] = W[i, j]
        for i in range(m):
            for j in range(n):
                inverse[n + i, j] = -Y[i, j]
            for j in range(m):
                inverse[n + i, n + j] = Uinv[i, j]
        V, W = grown, inverse
    return lam, V, W


def reference_mean_square(der: Derivation, source_list: list, name: str, values: dict, speed=None,
                          digits: int = 30, cache: dict | None = None) -> mp.mpf:
    """``E[y^2] / S0`` of ``name`` at one point from the derived state space at ``digits``
    digits: per source its channels' delayed impulse responses ``c e^(A t) b_j + gamma_j``
    in the modes of the state space in series with the weighting and the source's
    shaping filter (``mp.eig``), integrated in closed form (see
    ``templates/_delayed_mean_square.py.j2``); ``inf`` for a white-noise feed-through or
    an uncancelled step.  Independent of the generated module's code and precision."""
    from .roads import SPEED

    model, ss = der.model, der.state_space
    with mp.workdps(digits):
        at = {p.symbol: sp.Float(values[p.name], digits + 5) for p in model.parameters}
        if speed is not None:
            at[SPEED] = sp.Float(speed, digits + 5)

        def num(x):
            return mp.mpf(str(sp.N(sp.sympify(x).xreplace(at), digits + 5)))

        def mat(M):
            return mp.matrix([[num(x) for x in M.row(i)] for i in range(M.rows)])

        def matrices(which, *ms):
            # the point's numeric matrices, once per point (and response) in the cache
            mkey = ("matrices", which, digits, tuple(sorted(values.items())), speed)
            if cache is None:
                return [mat(M) for M in ms]
            if mkey not in cache:
                cache[mkey] = [mat(M) for M in ms]
            return cache[mkey]

        A, Bv, L = matrices(None, ss.A, ss.B, ss.L)
        c, dv, ev = matrices(name, ss.C[name], ss.D[name], ss.E[name])
        w = der.weighted.get(name)
        total = mp.mpf(0)
        for source in source_list:
            k = len(source.channels)
            G = mp.zeros(Bv.cols, k)
            for j, ch in enumerate(source.channels):
                for i, g in ch.inputs:
                    G[i, j] += num(g)
            taus = [num(ch.delay) for ch in source.channels]
            Bs, Hs = Bv * G, L * G
            d = [sum(dv[0, i] * G[i, j] for i in range(G.rows)) for j in range(k)]
            e = [sum(ev[0, i] * G[i, j] for i in range(G.rows)) for j in range(k)]
            As, cs = A, c
            filters = []
            if w is not None:
                filters.append(_realise([num(x) for x in w.numerator], [num(x) for x in w.denominator]))
            if source.shaped:
                filters.append(_realise([num(x) for x in source.numerator], [num(x) for x in source.denominator]))
            rows = []  # the output row that drives each filter in turn
            for f in filters:
                rows.append(cs)
                As, Bs, Hs, cs, d, e = _series(As, Bs, Hs, cs, d, e, f)
            if any(x != 0 for x in d):
                return mp.inf
            hkey = ("heights", name if filters else None, source.shaped and source.name,
                    tuple(repr(G[i, j]) for i in range(G.rows) for j in range(G.cols)), digits,
                    tuple(sorted(values.items())), speed)
            if cache is None or hkey not in cache:
                # A_s^-1 H_s (the cascade's static states per height) and A^-1 L G (the
                # car's), shared by every unweighted response of the point
                heights = mp.zeros(As.rows, k)
                for j in range(k):
                    if any(Hs[i, j] != 0 for i in range(As.rows)):
                        column = mp.lu_solve(As, Hs.column(j))
                        for i in range(As.rows):
                            heights[i, j] = column[i]
                LG = L * G
                static = [mp.lu_solve(A, LG.column(j)) if any(LG[i, j] != 0 for i in range(LG.rows)) else None
                          for j in range(k)]
                if cache is not None:
                    cache[hkey] = (heights, static)
            heights, static = (heights, static) if cache is None else cache[hkey]
            gamma = [e[j] - sum(cs[0, i] * heights[i, j] for i in range(As.rows)) for j in range(k)]
            # the steps' scale before the filters (a filter vanishing at 0 leaves rounding)
            scale = mp.mpf(0)
            for j in range(k):
                scale += sum(abs(ev[0, i] * G[i, j]) for i in range(G.rows))
                if static[j] is not None:
                    scale += sum(abs(c[0, i] * static[j][i]) for i in range(A.rows))
            if abs(sum(gamma)) > STEP_CANCELLATION * scale:
                return mp.inf
            key = (name if filters else None, source.name if source.shaped else None,
                   tuple(sorted(values.items())), speed)
            if cache is None or key not in cache:
                found = _cascade_modes(A, filters, rows, values, {} if cache is None else cache)
                if found is None:
                    lam, V = mp.eig(As)
                    found = (lam, V, mp.inverse(V))
                if cache is not None:
                    cache[key] = found
            lam, V, W = found if cache is None else cache[key]
            n = As.rows
            cv = [sum(cs[0, i] * V[i, a] for i in range(n)) for a in range(n)]
            alpha = [[cv[a] * sum(W[a, i] * (Bs[i, j] + heights[i, j]) for i in range(n)) for a in range(n)]
                     for j in range(k)]
            pair = [[-1 / (lam[a] + lam[b]) for b in range(n)] for a in range(n)]
            for j in range(k):
                for l in range(k):
                    top = max(taus[j], taus[l])
                    left = [alpha[j][a] * mp.exp(lam[a] * (top - taus[j])) for a in range(n)]
                    right = [alpha[l][b] * mp.exp(lam[b] * (top - taus[l])) for b in range(n)]
                    total += mp.fsum(left[a] * mp.fsum(pair[a][b] * right[b] for b in range(n)) for a in range(n))
                    gap = max(mp.mpf(0), taus[l] - taus[j])
                    if gamma[l] != 0 and gap > 0:
                        total += -2 * gamma[l] * sum(alpha[j][a] * mp.expm1(lam[a] * gap) / lam[a] for a in range(n))
                    total += -gamma[j] * gamma[l] * max(taus[j], taus[l])
        return 2 * mp.pi * mp.re(total)
