"""Peak transmissibility (the H-infinity norm) of the quarter car, exactly, and the
mixed H2/H-infinity passive damper that thesis section 6.2 recommends.

Section 5.3.3 shows that the cs minimising the comfort index raises the resonance
peak of the sprung acceleration; section 6.2 proposes minimising the H2 index
subject to a maximum acceptable peak.  This module derives what that needs.

Peak by derivation.  With ``x = w^2``, ``|H_y(jw)|^2 = P_y(x) / Q(x)`` where
``P_y = |N_y(jw)|^2`` and ``Q = |D_SA(jw)|^2`` are polynomials in ``x``
(:func:`derive.h2.spectrum_coefficients`).  Since ``d/dx (P/Q) = (P' Q - P Q') / Q^2``
and ``Q > 0`` on the real axis of a Hurwitz ``D_SA``, the stationary points of
``|H_y|`` over ``w > 0`` are the positive real roots of

    R_y(x) = P_y'(x) Q(x) - P_y(x) Q'(x),

of degree ``deg N_y + 3``: its leading coefficient is ``(deg N_y - 4) p_top q_4``,
non-zero because every response is strictly proper (``deg N_y < 4``, proved in
:func:`derivation`).  The supremum over ``w >= 0`` is the largest of ``|H_y|`` at
those roots, at ``w = 0`` and in the limit ``w -> inf`` (zero, strictly proper).

The emitted evaluator is staged like ``generated/quarter_car.py``: transfer
coefficients (3.8)-(3.10), then the spectra ``p_k, q_k``, then the ``r_k``; the
closed forms of ``r_k`` in the car parameters are their composition
(:attr:`PeakDerivation.closed_forms`), recorded in the manifest and checked against
the emitted code by :func:`verify_peaks`.

Mixed H2/H-infinity, passive.  The comfort index is (2.16),
``J(cs) = pi (cs^2 ku + ks^2 (ms + mu)) / (cs ms^2)``, which decreases up to
``cs* = ks sqrt((ms + mu)/ku)`` (Table 5.2) and increases after it
(:func:`derive.optimize.passive_structure`), so under a peak constraint the optimum
is ``cs*`` if it satisfies the constraint and otherwise the feasible damper nearest
to it, a root of ``peak(cs) = peak_limit``.

Nothing here plots or times; :mod:`studies.peaks` uses the generated module.
"""
from __future__ import annotations

import types
from dataclasses import dataclass
from functools import lru_cache

import mpmath as mp
import sympy as sp

from . import codegen, h2, indices, models, optimize, verify
from .artifacts import Artifact, Formula, denominator_names, numerator_names
from .forms import thesis_form
from .symbols import CAR, PASSIVE, S0, cs, ks, ku, ms, mu

#: x = w^2, rad^2/s^2.
x = sp.Symbol("x", nonnegative=True)

#: Thesis source of each response's transfer function (as in derive/artifacts.py).
SOURCES = {
    "acceleration": "(3.8); sections 5.3.3, 6.2",
    "suspension": "(3.9); sections 5.3.3, 6.2",
    "tire": "(3.10); sections 5.3.3, 6.2",
    "sprung_velocity": "(3.6)-(3.7); section 6.2",
    "unsprung_velocity": "(3.6)-(3.7); section 6.2",
    "unsprung_acceleration": "(3.6)-(3.7); section 6.2",
}

#: Unit of a transmissibility |H_y| (response unit per m/s of road velocity).
TRANSMISSIBILITY_UNITS = {"m/s^2": "1/s", "m": "s", "m/s": "-"}


#: Errors of checks that go through companion-matrix eigenvalues (LAPACK) are
#: recorded as at least this: their last bits depend on the LAPACK build, and
#: ``generated/manifest.json`` must be reproducible byte for byte.
ROUNDING = 1e-13

#: Peak limits of the LaTeX table, as multiples of the peak sprung-acceleration
#: transmissibility of the road-holding-optimal passive damper (Table 5.2).
TABLE_LIMIT_FACTORS = (1.05, 1.1, 1.2, 1.5, 2.0, 2.5)

#: The Table 5.1 car (Table 3.1).
TABLE_5_1 = (240.0, 36.0, 16000.0, 160000.0)


# --- derivation ------------------------------------------------------------------

def stationarity(p: list, q: list) -> list:
    """Coefficients (ascending in ``x``) of ``P'(x) Q(x) - P(x) Q'(x)``."""
    P = sum(c * x**k for k, c in enumerate(p))
    Q = sum(c * x**k for k, c in enumerate(q))
    poly = sp.Poly(sp.expand(sp.diff(P, x) * Q - P * sp.diff(Q, x)), x)
    return [poly.coeff_monomial(x**k) for k in range(poly.degree() + 1)]


@dataclass(frozen=True)
class PeakDerivation:
    """Spectra and stationarity polynomials, generic (staged) and in the car."""

    transfer: object
    #: ``q_k`` in the denominator coefficients ``d_k``
    denominator_spectrum: list
    #: response -> ``p_k`` in that response's numerator coefficients
    numerator_spectra: dict
    #: response -> ``r_k`` in the symbols ``p_k`` (response's) and ``q_k``
    stationarity: dict
    #: response -> ``r_k`` as closed forms in ``ms, mu, ks, ku, coff, con, alpha``
    closed_forms: dict
    #: response -> degree of ``R_y`` in ``x``
    degrees: dict
    #: generic symbols: ``d_k``, response -> ``n_k``, ``q_k``, response -> ``p_k``
    d: tuple
    n: dict
    q: tuple
    p: dict


@lru_cache(maxsize=None)
def derivation() -> PeakDerivation:
    """Derive the stationarity polynomial of every response's ``|H_y(jw)|^2``."""
    tf = indices.quarter_car().transfer
    order = len(tf.denominator) - 1
    d = tuple(sp.symbols(denominator_names(order), positive=True))
    # structural zeros of the numerators stay zeros (as in generated/quarter_car.py)
    n = {
        name: tuple(0 if c == 0 else sp.Symbol(cn, real=True) for c, cn in zip(tf.numerators[name], names))
        for name, names in numerator_names(tf)
    }
    q_expr = h2.spectrum_coefficients(list(d))
    q = tuple(sp.symbols([f"q{k}" for k in range(len(q_expr))], real=True))
    to_car = dict(zip(d, tf.denominator))
    p_expr, p, r_expr, closed, degrees = {}, {}, {}, {}, {}
    for name, coeffs in tf.numerators.items():
        if len(coeffs) > order:
            raise RuntimeError(f"{name}: H is not strictly proper; the peak formula assumes it is")
        p_expr[name] = h2.spectrum_coefficients(list(n[name]))
        p[name] = tuple(0 if e == 0 else sp.Symbol(f"{name}_p{k}", real=True) for k, e in enumerate(p_expr[name]))
        r_expr[name] = stationarity(list(p[name]), list(q))
        m = len(coeffs) - 1
        top = sp.expand(r_expr[name][-1] - (m - order) * p[name][-1] * q[-1])
        if len(r_expr[name]) != m + order or top != 0:
            raise RuntimeError(f"{name}: stationarity polynomial is not of degree deg N + 3")
        degrees[name] = len(r_expr[name]) - 1
        # the closed form in the car: compose r(p(n), q(d)) with the transfer coefficients
        car = {**to_car, **{nk: c for nk, c in zip(n[name], coeffs) if nk != 0}}
        spectra = {**{qk: e.xreplace(to_car) for qk, e in zip(q, q_expr)},
                   **{pk: e.xreplace(car) for pk, e in zip(p[name], p_expr[name]) if pk != 0}}
        closed[name] = tuple(r.xreplace(spectra) for r in r_expr[name])
    return PeakDerivation(tf, q_expr, p_expr, r_expr, closed, degrees, d, n, q, p)


def passive_comfort() -> tuple[sp.Expr, sp.Expr]:
    """``integral |H_acc|^2 dw`` of the passive car, (2.16), and its minimiser ``cs*``
    (Table 5.2), both derived."""
    J = sp.factor(indices.quarter_car().mean_squares["acceleration"].subs(PASSIVE) / S0)
    return J, optimize.passive_optima()["acceleration"].optimum


# --- rendering ---------------------------------------------------------------------

def _transfer_outputs(tf) -> list[tuple[str, sp.Expr]]:
    outs = list(zip(denominator_names(len(tf.denominator) - 1), tf.denominator))
    for name, names in numerator_names(tf):
        outs.extend(zip(names, tf.numerators[name]))
    return [(name, thesis_form(expr)) for name, expr in outs]


def module_artifact() -> Artifact:
    """``generated/peaks.py``: peak gains from the stationarity polynomials, and the
    mixed H2/H-infinity passive damper."""
    der = derivation()
    tf = der.transfer
    coefficients, _ = codegen.cse_block(_transfer_outputs(tf))
    minors = h2.hurwitz_conditions(list(der.d))
    hurwitz_names = [f"hurwitz_{k}" for k in range(len(minors))]
    hurwitz, _ = codegen.cse_block(list(zip(hurwitz_names, minors)))
    spectrum_outputs = [(str(qk), e) for qk, e in zip(der.q, der.denominator_spectrum)]
    p_names = [(name, [f"{name}_p{k}" for k in range(len(der.p[name]))]) for name in tf.numerators]
    for name, names in p_names:
        spectrum_outputs += list(zip(names, der.numerator_spectra[name]))
    spectra, start = codegen.cse_block(spectrum_outputs)
    stationarity_outputs, stationarity_names = [], []
    for name in tf.numerators:
        names = [f"{name}_r{k}" for k in range(len(der.stationarity[name]))]
        stationarity_outputs += list(zip(names, der.stationarity[name]))
        stationarity_names.append((name, names))
    stationarity_block, _ = codegen.cse_block(stationarity_outputs, start=start)
    J, c_star = passive_comfort()
    comfort, _ = codegen.cse_block([("comfort", J)])
    comfort_optimum, _ = codegen.cse_block([("cs_comfort", c_star)])
    text = codegen.render(
        "peaks.py.j2",
        responses=[(name, info[0], TRANSMISSIBILITY_UNITS[info[1]]) for name, info in models.RESPONSES.items()],
        degrees=der.degrees,
        numerator_degrees={name: len(c) - 1 for name, c in tf.numerators.items()},
        denominator_names=denominator_names(len(tf.denominator) - 1),
        numerator_names=numerator_names(tf),
        coefficients=coefficients,
        hurwitz=hurwitz,
        hurwitz_names=hurwitz_names,
        spectra=spectra,
        q_names=[str(qk) for qk in der.q],
        p_names=p_names,
        stationarity=stationarity_block,
        stationarity_names=stationarity_names,
        comfort=comfort,
        comfort_optimum=comfort_optimum,
        sympy_version=sp.__version__,
    )
    return Artifact("peaks.py", text, formulas())


def formulas() -> list[Formula]:
    """The formulas of ``generated/peaks.py``, for the manifest."""
    der = derivation()
    J, c_star = passive_comfort()
    out = [Formula(f"peaks.stationarity.{name}", SOURCES[name], sp.Tuple(*r)) for name, r in der.closed_forms.items()]
    out += [
        Formula(f"peaks.peak_gain.{name}", SOURCES[name], sp.Tuple(*der.closed_forms[name], der.transfer.rational(name)))
        for name in der.closed_forms
    ]
    out.append(Formula("peaks.mixed_h2_hinf_damping", "(2.16), Table 5.2, sections 5.3.3, 6.2", sp.Tuple(J, c_star)))
    return out


def table_rows(module: types.ModuleType, factors=TABLE_LIMIT_FACTORS, car=TABLE_5_1) -> tuple[list[dict], dict]:
    """The mixed optima of the LaTeX table (rows) and the reference dampers of its
    preamble (head), evaluated by the emitted code."""
    import numpy as np

    cs_tire = float(sp.N(optimize.passive_optima()["tire"].optimum.subs(dict(zip((ms, mu, ks, ku), car)))))
    reference_peak = float(module.peak_gain("acceleration", *car, cs_tire, cs_tire, 0.5)[0])
    limits = np.array(factors) * reference_peak
    best = module.mixed_h2_hinf_damping(*car, limits)
    J, c_star = passive_comfort()
    values = dict(zip((ms, mu, ks, ku), car))
    j_star = float(sp.N(J.subs(values).subs(cs, c_star.subs(values))))
    critical = 2.0 * (car[2] * car[0]) ** 0.5
    rows = []
    for k, factor in enumerate(factors):
        rows.append({
            "factor": f"{factor:.2f}",
            "limit": f"{limits[k]:.3f}",
            "cs": f"{best['cs'][k]:.2f}",
            "zeta": f"{best['cs'][k] / critical:.3f}",
            "comfort": f"{best['comfort'][k]:.1f}",
            "increase": f"{100.0 * (best['comfort'][k] / j_star - 1.0):.1f}",
            "omega": f"{best['omega'][k]:.2f}",
            "active": "yes" if best["active"][k] else "no",
        })
    head = {
        "cs_tire": f"{cs_tire:.2f}",
        "reference_peak": f"{reference_peak:.4f}",
        "cs_comfort": f"{float(best['cs_comfort'][0]):.2f}",
        "comfort_peak": f"{float(module.peak_gain('acceleration', *car, best['cs_comfort'][0], best['cs_comfort'][0], 0.5)[0]):.4f}",
        "cs_peak": f"{float(best['cs_peak'][0]):.2f}",
        "min_peak": f"{float(best['min_peak'][0]):.4f}",
        "comfort_star": f"{j_star:.1f}",
    }
    return rows, head


def latex_artifact(module: types.ModuleType) -> Artifact:
    """``latex/quarter_car_mixed_optima.tex``: the spectrum coefficients behind the peak
    polynomial and the mixed H2/H-infinity optima of the Table 5.1 car."""
    der = derivation()
    names = {dk: f"d_{{{k}}}" for k, dk in enumerate(der.d)}
    formulas_tex = [
        {"id": f"peaks.spectrum.q{k}", "lhs": f"q_{{{k}}}", "lines": codegen.latex_lines(e, names=names)}
        for k, e in enumerate(der.denominator_spectrum)
    ]
    rows, head = table_rows(module)
    text = codegen.render(
        "latex/mixed_optima.tex.j2",
        formulas=formulas_tex,
        degrees=[(models.RESPONSES[name][2], name.replace("_", r"\_"), len(der.transfer.numerators[name]) - 1, deg)
                 for name, deg in der.degrees.items()],
        rows=rows,
        head=head,
    )
    return Artifact("latex/quarter_car_mixed_optima.tex", text)


def peaks_artifacts() -> list[Artifact]:
    """``generated/peaks.py`` and ``generated/latex/quarter_car_mixed_optima.tex``."""
    module = module_artifact()
    return [module, latex_artifact(verify.load(module.text, "generated.peaks"))]


# --- verification ------------------------------------------------------------------

def verification_points() -> list[tuple[str, tuple[float, ...]]]:
    """The cars of :mod:`derive.verify` plus sharp wheel-hop peaks (skyhook with
    almost nothing between the masses) and a passive car near the rigid limit."""
    t = verify.TABLE_3_1
    base = (t["ms"], t["mu"], t["ks"], t["ku"])
    extra = [
        ("skyhook-sharp", base + (5.0, 2156.0, 1.0)),
        ("hybrid-sharp", base + (2.0, 1500.0, 0.9)),
        ("passive-stiff", base + (30000.0, 30000.0, 0.5)),
        ("passive-comfort", base + (664.53, 664.53, 0.5)),
    ]
    return verify.thesis_points() + verify.random_points(6) + extra


class _Reference:
    """mpmath evaluation of the derived transfer functions and closed forms."""

    def __init__(self):
        der = derivation()
        tf = der.transfer
        self._num = {k: sp.lambdify(CAR, v, "mpmath") for k, v in tf.numerators.items()}
        self._den = sp.lambdify(CAR, tf.denominator, "mpmath")
        self._closed = {k: sp.lambdify(CAR, v, "mpmath") for k, v in der.closed_forms.items()}

    def closed(self, name, point):
        with mp.workdps(30):
            return list(self._closed[name](*[mp.mpf(v) for v in point]))

    def coefficients(self, name, point):
        with mp.workdps(30):
            p = [mp.mpf(v) for v in point]
            return list(self._num[name](*p)), list(self._den(*p))


def sweep_peak(num: list, den: list, points: int = 300) -> tuple[mp.mpf, mp.mpf]:
    """``max_w |N(jw)/D(jw)|`` and its ``w`` by a dense sweep and golden-section
    refinement of every local maximum in mpmath; independent of the stationarity
    polynomial.

    The log grid (evaluated in double precision, only to bracket the maxima) spans
    four decades either side of the modal frequencies and adds, for every pole
    ``sigma + j w_d``, the points ``w_d + k sigma`` (k = -3..3), so that a sharp
    resonance is always bracketed; each bracket is then refined at 25 digits.
    """
    with mp.workdps(25):
        num = [mp.mpf(c) for c in num]
        den = [mp.mpf(c) for c in den]

        def gain(w):
            s = mp.mpc(0, w)
            return abs(mp.polyval(num[::-1], s) / mp.polyval(den[::-1], s))

        poles = mp.polyroots(den[::-1], maxsteps=200, extraprec=60)
        scales = [float(abs(r)) for r in poles]
        lo, hi = min(scales) / 10**4, max(scales) * 10**4
        grid = {0.0} | {lo * (hi / lo) ** (k / points) for k in range(points + 1)}
        for r in poles:
            for k in range(-3, 4):
                w = float(abs(mp.im(r)) + k * abs(mp.re(r)))
                if w > 0:
                    grid.add(w)
            grid.add(float(abs(r)))
        grid = sorted(grid)
        num_f, den_f = [float(c) for c in num[::-1]], [float(c) for c in den[::-1]]

        def gain_float(w):
            n = d = 0j
            for c in num_f:
                n = n * 1j * w + c
            for c in den_f:
                d = d * 1j * w + c
            return abs(n / d)

        values = [gain_float(w) for w in grid]
        best_value, best_w = gain(mp.mpf(0)), mp.mpf(0)
        golden = (mp.sqrt(5) - 1) / 2
        for i in range(1, len(grid) - 1):
            if values[i] >= values[i - 1] and values[i] >= values[i + 1]:
                a, b = mp.mpf(grid[i - 1]), mp.mpf(grid[i + 1])
                c, d = b - golden * (b - a), a + golden * (b - a)
                fc, fd = gain(c), gain(d)
                while b - a > mp.mpf(10) ** -18 * b:
                    if fc > fd:
                        b, d, fd = d, c, fc
                        c = b - golden * (b - a)
                        fc = gain(c)
                    else:
                        a, c, fc = c, d, fd
                        d = a + golden * (b - a)
                        fd = gain(d)
                w = (a + b) / 2
                value = gain(w)
                if value > best_value:
                    best_value, best_w = value, w
        return best_value, best_w


def verify_peaks(module: types.ModuleType) -> dict:
    """Max relative errors of the emitted peak evaluators, per formula and check.

    ``coefficients``: the emitted ``r_k`` against the closed forms at 30 digits;
    ``sweep`` and ``omega``: :func:`peak_gain` against :func:`sweep_peak`;
    ``boundary``: the mixed optimum of the Table 5.1 car at the peak limits of the
    LaTeX table, and at two random cars, against the sweep (the peak at the returned
    cs equals the limit, and a damper 1e-7 nearer the comfort optimum violates it).
    Deterministic: mpmath references, a seeded pure-Python generator.
    """
    ref = _Reference()
    points = verification_points()
    columns = list(zip(*[p for _, p in points]))
    errors: dict = {}
    for name in module.RESPONSES:
        coefficients = module.stationarity_coefficients(name, *columns)
        peaks, omegas = module.peak_gain(name, *columns)
        for index, (_, point) in enumerate(points):
            exact = ref.closed(name, point)
            scale = max(abs(c) for c in exact)
            for k, c in enumerate(exact):
                # relative to the largest coefficient: zeros of the derived form stay zero
                verify._record(errors, f"peaks.stationarity.{name}", "coefficients",
                        float(abs(mp.mpf(float(coefficients[k][index])) - c) / scale))
            num, den = ref.coefficients(name, point)
            value, w = sweep_peak(num, den)
            verify._record(errors, f"peaks.peak_gain.{name}", "sweep", max(verify._rel(float(peaks[index]), value), ROUNDING))
            err = verify._rel(float(omegas[index]), w) if w != 0 else float(omegas[index])
            verify._record(errors, f"peaks.peak_gain.{name}", "omega", max(err, ROUNDING))
    verify._record(errors, "peaks.mixed_h2_hinf_damping", "boundary", ROUNDING)
    cases = [(TABLE_5_1, TABLE_LIMIT_FACTORS)] + [(p[:4], (1.1, 1.5)) for _, p in verify.random_points(2, seed=77)]
    for car, factors in cases:
        cs_tire = float(sp.N(optimize.passive_optima()["tire"].optimum.subs(dict(zip((ms, mu, ks, ku), car)))))
        for factor in factors:
            num, den = ref.coefficients("acceleration", car + (cs_tire, cs_tire, 0.5))
            limit = float(sweep_peak(num, den)[0]) * factor
            best = module.mixed_h2_hinf_damping(*car, limit)
            c, c_star = float(best["cs"]), float(best["cs_comfort"])
            num, den = ref.coefficients("acceleration", car + (c, c, 0.5))
            peak = sweep_peak(num, den)[0]
            if bool(best["active"]):
                nearer = c + 1e-7 * (c_star - c)
                num, den = ref.coefficients("acceleration", car + (nearer, nearer, 0.5))
                err = verify._rel(peak, limit) if sweep_peak(num, den)[0] > limit else 1.0
            else:
                err = 0.0 if (peak <= limit and c == c_star) else 1.0
            verify._record(errors, "peaks.mixed_h2_hinf_damping", "boundary", err)
    return errors
