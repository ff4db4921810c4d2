"""Batch simulator of piecewise-linear quarter cars on white-noise roads.

Many points (a car, a damper policy and its damping pair, a road, a damper lag), with
many independent chains each, are stepped together as NumPy arrays: one array
operation per step for all of them.  Which mode a state is in comes from the caller
(:func:`studies.switching.decision`); this module knows linear algebra and statistics.

The model of one point
----------------------
Within a region of the state space (a *mode* ``m``) the car is linear,
``dx/dt = A_m x + B v_in``, with the road velocity ``v_in`` white of two-sided density
``S0`` (``E[v_in(t) v_in(t')] = 2 pi S0 delta(t - t')``) and ``B = [0, 0, -1, 0, ...]``.
The ISO 2631-1 ``Wk`` cascade of :mod:`studies.comfort` is driven by the sprung
acceleration ``a = c_m x`` (``c_m`` the second row of ``A_m``; no feedthrough from
``v_in``), so car and filter together are linear in each mode too:
``d/dt [x, z] = [[A_m, 0], [Bw c_m, Aw]] [x, z] + [B, 0] v_in``.  Each mode is
discretised exactly for the step (Van Loan, :func:`exact_discretisation`):
``[x, z]_{k+1} = Phi_m [x, z]_k + L_m xi_k`` with ``xi_k`` standard normal and
``L_m L_m^T = Q_m`` the exact covariance of the road's integrated effect over the step.
``L_m`` is the eigen-factor of ``Q_m`` in coordinates scaled by the stationary standard
deviations of the point's linear reference, truncated to its ``k`` leading eigenpairs,
``k`` the largest number of eigenvalues above :data:`NOISE_TOLERANCE` (a fraction of the
stationary variance per step: the dropped part changes a stationary variance by less
than that times the slowest decay time over the step, below 2e-6 here) of any mode or
the reference at that step, so that all of them have the same width.  The reference's
factor has each column's sign fixed by the Krylov direction ``(h A)^j B`` its
eigenvector approximates (LAPACK's eigenvector signs are arbitrary, and one ulp on the
car flipped one), and every mode's factor is rotated (an exact factor still) to be the
closest to the reference's (Procrustes).  So the factors, and the road a draw makes,
are continuous in the car (one ulp on it moves mean squares by 1e-12 relative without a
lag, 7e-10 with one, whose step matrices carry more round-off), and modes with nearly equal
covariances turn a draw into nearly the same road.  The mode is decided from the state
at the start of each step and held over it: the only approximation, first order in the
step where the force jumps at a switch (the on-off damper).

Two step sizes on one road
--------------------------
In the first stage of a run (``levels=2``) every chain is stepped at ``h`` (the coarse
row) and at ``h / 2`` (the fine row, two steps with draws ``xi_1``, ``xi_2``) on the
*same road*: the coarse row's noise is ``Phi_m(h/2) L_m(h/2) xi_1 + L_m(h/2) xi_2``,
exactly of covariance ``Q_m(h)``.  The two rows then differ only by the step (the
switched cars are contracting: a perturbed start is forgotten within seconds), so the
per-chain difference ``d`` of their mean squares measures each point's step error with a
small variance.  Later stages step the coarse row alone (with its own exact factor).
The estimate reported is the Richardson extrapolation ``E_h + 2 (E_{h/2} - E_h)``
(the switching error is first order in ``h``: checked at ``h / 4`` by
:func:`studies.switching.step_convergence`), per chain ``m_h + 2 d``; the *residual*
``rms_{h/2} / rms_h - 1`` of the first stage is reported beside it.

The linear reference as a control variate
-----------------------------------------
Every chain also steps the point's linear reference (the passive representation of
section 2.4 with the same lag, whose mean squares the Lyapunov equation gives exactly)
on the same road.  A mean square is then estimated by the regression (control-variate)
estimator ``y_bar - beta (x_bar - mu)`` over the chains (``y`` the policy's chain values,
``x`` the reference's, ``mu`` its exact value): unbiased for any ``beta``, and with the
variance divided by ``1 / (1 - rho^2)`` where the real damper follows the linear model.
Common random numbers are used only within a point, deliberately; every point has its
own road (its own seed).

Statistics
----------
Each point runs ``chains`` independent chains started from the stationary law of its
linear reference (exact for the linear model) and discards a burn-in.  The uncertainty
of every value is the spread of the chain values (independent replicates), through the
regression formula ``s^2 (1 / C + (x_bar - mu)^2 / S_xx)``, ``s^2`` the residual
variance on ``C - 2`` degrees of freedom.  :func:`run` doubles each point's length
until the caller's verdict is decided or a cap is reached.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from . import comfort

__all__ = [
    "RESPONSES",
    "NOISE_TOLERANCE",
    "CHUNK",
    "STEP_LIMIT",
    "Point",
    "exact_discretisation",
    "Batch",
    "run",
]

#: Mean squares estimated, in the column order of the sample arrays.
RESPONSES = ("acceleration", "weighted_acceleration", "suspension", "tire")

#: Noise directions kept: as many leading eigenpairs of each step covariance of a point
#: as any of its modes (or its reference) has normalised eigenvalues above this (a
#: fraction of a stationary variance per step; over the slowest decay time of the study
#: cars, 14.9 s = 14900 steps, the dropped part is below 2e-6 of any variance).
NOISE_TOLERANCE = 1e-10

#: Largest ``step * rho`` accepted, ``rho`` the largest ``|eigenvalue|`` (1/s) of any
#: mode of a point (and of its reference) with the ``Wk`` cascade appended: the matrices
#: this module discretises.  Van Loan's block exponential holds ``exp(-A h)``, whose
#: entries grow like ``exp(h max|Re lambda|)``, and the step covariance is recovered as
#: ``exp(A h)`` times such a block: the cancellation amplifies round-off.  On the Table
#: 3.1 car (``rho = 628`` 1/s, the 100 Hz pole of ``Wk``) the covariance is right to
#: 1e-12 (to 5e-9 with a 10 ms lag) up to ``step * rho = 20``, off by 2e-7 at 31, by 3e-4
#: at 63 and NaN from overflow beyond about 1000 (``step = 2`` s gave a tire mean square
#: 50 times the closed form).  10 keeps a factor 2 from where it starts to degrade; the
#: studies step at ``step * rho = 0.63``.  (A fine step is the other requirement of
#: the switching policies, whose decision is held over a step: that error is measured,
#: not bounded, by the studies' two step sizes.)
STEP_LIMIT = 10.0

#: Coarse steps per block of pre-drawn noise.
CHUNK = 128

#: Mode slot of "on" (``c = con``), counted for the on fraction.
ON_SLOT = 4


def exact_discretisation(A, B, step, intensity):
    """Exact discretisation of ``dx/dt = A x + B v`` with white noise ``v``.

    ``E[v(t) v(t')] = intensity * delta(t - t')`` (``intensity = 2 pi S0`` for the road
    velocity).  Van Loan (1978): with ``F = expm([[-A, intensity B B^T], [0, A^T]] h)``,
    ``Phi = F22^T`` and ``Q = Phi F12 = intensity integral_0^h exp(A s) B B^T
    exp(A^T s) ds``.

    Parameters
    ----------
    A : (n, n) array_like
    B : (n,) array_like
    step : float
        ``h``, s.
    intensity : float
        White-noise intensity of ``v``.

    Returns
    -------
    (ndarray, ndarray)
        ``Phi = exp(A h)`` and the step covariance ``Q`` (symmetrised).

    Examples
    --------
    A scalar Ornstein-Uhlenbeck process, ``Q = intensity (1 - exp(2 a h)) / (-2 a)``:

    >>> phi, q = exact_discretisation([[-2.0]], [1.0], 0.1, 3.0)
    >>> bool(np.isclose(q[0, 0], 3.0 * (1 - np.exp(-0.4)) / 4.0, rtol=1e-13))
    True
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(-1)
    n = A.shape[0]
    van_loan = np.zeros((2 * n, 2 * n))
    van_loan[:n, :n] = -A
    van_loan[:n, n:] = intensity * np.outer(B, B)
    van_loan[n:, n:] = A.T
    f = scipy.linalg.expm(van_loan * step)
    phi = f[n:, n:].T
    q = phi @ f[:n, n:]
    return phi, 0.5 * (q + q.T)


def _scaled_eigen(q, scale):
    """Eigenvalues (descending) and eigenvectors of ``Q / (scale scale^T)``."""
    qn = q / np.outer(scale, scale)
    w, v = np.linalg.eigh(0.5 * (qn + qn.T))
    return w[::-1], v[:, ::-1]


def _kept(w, tolerance=None):
    """How many of the eigenvalues ``w`` (descending) lie above ``tolerance`` (default
    :data:`NOISE_TOLERANCE`) times ``max(1, w_max)``."""
    tolerance = NOISE_TOLERANCE if tolerance is None else tolerance
    if w.size == 0:
        return 0
    return int(np.count_nonzero(w > tolerance * max(1.0, float(w[0]))))


def _eigen_factor(eigen, k):
    """``(n, k)`` scaled factor from the ``k`` leading eigenpairs (negative round-off
    clipped): ``f f^T`` is ``Q`` in scaled coordinates but for the dropped eigenvalues."""
    w, v = eigen
    return v[:, :k] * np.sqrt(np.clip(w[:k], 0.0, None))


def _krylov_basis(a, b, scale, step, k):
    """Orthonormal ``(n, k)`` basis of the first ``k`` Krylov directions ``(h A)^j B`` in
    scaled coordinates, Gram-Schmidt's (``R`` with a positive diagonal): a continuous
    function of the car.  For a short step the leading eigenvectors of the step
    covariance are these directions up to sign (``Q = h B B^T + h^2 (A B B^T + B B^T
    A^T) / 2 + ...``, each order ``h^2`` smaller)."""
    a_s = a * (scale[None, :] / scale[:, None]) * step
    columns = [b / scale]
    for _ in range(1, k):
        columns.append(a_s @ columns[-1])
    basis, r = np.linalg.qr(np.stack(columns, axis=1))
    return (basis * np.where(np.diag(r) < 0.0, -1.0, 1.0))[:, :k]  # k = 0: no noise (S0 = 0)


def _oriented(eigen, k, basis):
    """:func:`_eigen_factor` with each column's sign fixed by ``basis`` (its column ``j``
    and eigenvector ``j`` point the same way).  LAPACK returns an eigenvector with
    either sign, and which one can change with the last bit of the matrix.  The
    eigenvectors are close to the Krylov directions (``|v_j . q_j|`` is at least 0.49
    on the points of the studies, steps 0.125 to 1 ms), so this sign is far from
    ambiguous, and a continuous function of the car."""
    f = _eigen_factor(eigen, k)
    return f * np.where(np.einsum("ij,ij->j", eigen[1][:, :k], basis) < 0.0, -1.0, 1.0)


def _procrustes(f, g):
    """``f R`` with ``R`` orthogonal, closest to ``g`` (both ``(n, k)``, in scaled
    coordinates).  Any ``L R`` is an equally exact factor of ``L L^T``.  Aligned to the
    reference's factor, a mode's factor turns a draw into nearly the same noise where
    the covariances are nearly equal, which keeps the rows of two step sizes, and the
    reference, on the same road when their modes differ.  ``f^T g`` is nonsingular
    here (same width, nearly the same directions), so ``R`` is unique and continuous in
    both: no column sign is left to chance."""
    if f.shape[1] == 0:
        return f
    u, _, vt = np.linalg.svd(f.T @ g)
    return f @ (u @ vt)


def _full_factor(p):
    try:
        return np.linalg.cholesky(p)
    except np.linalg.LinAlgError:
        w, v = np.linalg.eigh(0.5 * (p + p.T))
        return v * np.sqrt(np.clip(w, 0.0, None))


@dataclass
class Point:
    """One simulated point: a car with a damper policy on a road.

    Attributes
    ----------
    modes : ndarray
        ``(5, n, n)``: ``A_m`` of each mode slot (SI units), ``n = 4``, or 6 with the two
        lagged forces; the decision rule picks the slot (slots with equal matrices are
        stepped as one).
    kind : int
        Decision rule code understood by the batch's ``decision`` (0: the linear model,
        always slot 0).
    alpha : float
        Skyhook share handed to the decision rule.
    reference : ndarray
        ``(n, n)``: the linear reference (stable), started stationary, the control variate.
    S0 : float
        Two-sided road-velocity density, m^2/s.
    burn_in : float
        Discarded time at the start of every chain, s.
    seed : int or sequence of int
        Entropy of the point's own random stream (its road and initial states).
    control : bool
        Use the reference as a control variate (``False`` for the linear model itself).
    """

    modes: np.ndarray
    kind: int
    alpha: float
    reference: np.ndarray
    S0: float
    burn_in: float
    seed: object
    control: bool = True


class _Rows:
    """One kind of row of a batch (fine, coarse or reference): states, the samples of
    the current block and running sums; arrays ``(points, ..., chains)``."""

    def __init__(self, tables, slots, x, z, phi_zz, burn, lagged, columns, block):
        self.tables = tables            # {phase: (P, M * n_out, n_in)}
        self.slots = slots              # (P, 5): mode slot -> table index, or None
        self.x, self.z = x, z           # (P, nx, C), (P, nz, C)
        self.phi_zz = phi_zz            # {phase: (nz, nz)}
        self.burn = burn                # (P,) steps to discard
        self.lagged = lagged
        points, _, chains = x.shape
        # per step: a, x1, x3 (, F_u, v21 with a lag), a_w
        self.samples = np.zeros((block, points, columns, chains))
        self.slot_buffer = np.zeros((block, points, chains), dtype=np.intp)
        self.pos = 0
        self.sums = np.zeros((points, len(RESPONSES), chains))
        self.count = np.zeros(points)
        self.changes = np.zeros((points, chains))
        self.on = np.zeros((points, chains))
        self.active = np.zeros((points, chains))
        self.mode = np.zeros((points, chains), dtype=np.intp)
        self.steps = 0
        self.snapshot = None

    def fold(self, switching):
        """Add the block's samples to the running sums (burn-in steps left out)."""
        n = self.pos
        if n == 0:
            return
        index = self.steps - n + np.arange(n)
        counted = index[:, None] >= self.burn[None, :]           # (n, P)
        weight = counted.astype(float)
        samples = self.samples[:n]
        squares = samples * samples
        # responses: acceleration, weighted (last column), suspension, tire
        order = [0, squares.shape[2] - 1, 1, 2]
        self.sums += np.einsum("kp,kpqc->pqc", weight, squares[:, :, order])
        self.count += weight.sum(axis=0)
        if switching:
            slots = self.slot_buffer[:n]
            previous = np.concatenate([self.mode[None], slots[:-1]])
            mask = counted[:, :, None]
            self.changes += np.sum((slots != previous) & mask, axis=0)
            self.on += np.sum((slots == ON_SLOT) & mask, axis=0)
            self.mode = slots[-1].copy()
        if self.lagged:
            self.active += np.sum((samples[:, :, 3] * samples[:, :, 4] < 0.0) & counted[:, :, None], axis=0)
        self.pos = 0


class Batch:
    """Points stepped together; see the module docstring.

    Parameters
    ----------
    points : list of Point
    decision : callable
        ``decision(kinds, alphas) -> decide`` with ``kinds``, ``alphas`` of shape
        ``(P, 1)`` and ``decide(v2, v1) -> mode slots``, all ``(P, C)``
        (:func:`studies.switching.decision`).
    step : float
        ``h``, s (the coarse step).
    chains : int
        Independent chains per point: at least 3 for :meth:`estimates` (the regression
        spends two degrees of freedom), 1 for a :meth:`trajectory`.
    levels : int
        2: fine rows at ``h / 2`` on the same road, stepped between :meth:`start_fine`
        and :meth:`end_fine`; 1: ``h`` only.
    weighting : bool
        Integrate the ``Wk`` cascade along (``weighted_acceleration``; else NaN).
    start : array_like, optional
        ``(P, C, k)`` initial car states (first ``k`` state entries) replacing the
        stationary draws; the other entries and the filter start at zero.
    """

    def __init__(self, points, decision, step=1e-3, chains=16, levels=2, weighting=True, start=None):
        if levels not in (1, 2):
            raise ValueError(f"levels must be 1 or 2; got {levels!r}")
        if not (isinstance(chains, (int, np.integer)) and chains >= 1):
            raise ValueError(f"chains must be a positive integer; got {chains!r}")
        if isinstance(step, (bool, np.bool_)) or not isinstance(step, (int, float, np.integer, np.floating)):
            raise TypeError(f"step must be a real number (s); got {step!r}")
        if not (step > 0 and math.isfinite(step)):
            raise ValueError(f"step must be positive and finite; got {step!r}")
        self.points = list(points)
        sizes = {p.modes.shape[1] for p in self.points}
        if len(sizes) != 1:
            raise ValueError("all points of a batch must have the same state size (all lagged or none)")
        self.nx = sizes.pop()
        self.step, self.chains, self.levels, self.weighting = float(step), int(chains), levels, weighting
        self.nz = 8 if weighting else 0
        self.lagged = self.nx > 4
        self.decision = decision
        self.fine_phase = False
        self._build(start)

    # --- tables ---------------------------------------------------------------------
    def _augment(self, a):
        b = np.zeros(self.nx)
        b[2] = -1.0
        if not self.weighting:
            return a, b
        big, bb, _ = comfort.augmented_with_wk(a, b, a[1])
        return big, bb

    def _point_tables(self, point):
        """The exact step matrices of a point's distinct modes and its reference."""
        intensity = 2.0 * math.pi * point.S0
        big_ref, b_ref = self._augment(point.reference)
        gram = scipy.linalg.solve_continuous_lyapunov(big_ref, -intensity * np.outer(b_ref, b_ref))
        gram = 0.5 * (gram + gram.T)
        scale = np.sqrt(np.clip(np.diag(gram), 1e-300, None))
        distinct, slots = [], []
        for a in point.modes:
            for k, d in enumerate(distinct):
                if np.array_equal(a, d):
                    slots.append(k)
                    break
            else:
                slots.append(len(distinct))
                distinct.append(a)
        self._check_resolved([point.reference] + distinct)
        out = {"gram": gram, "slots": slots, "rank": 0, "modes": [], "reference": None}
        systems = [self._augment(a) for a in [point.reference] + distinct]
        entries = [{"c": a[1]} for a in [point.reference] + distinct]
        for name, h in (("half", self.step / 2), ("full", self.step)):
            if name == "half" and self.levels == 1:
                continue
            steps = [exact_discretisation(big, b, h, intensity) for big, b in systems]
            eigen = [_scaled_eigen(q, scale) for _, q in steps]
            # one width for every factor of the step: the reference and each mode keep the
            # same number of leading directions, so that the alignment below is unique
            k = max(_kept(e[0]) for e in eigen)
            anchor = _oriented(eigen[0], k, _krylov_basis(big_ref, b_ref, scale, h, k))
            for entry, (phi, _), e in zip(entries, steps, eigen):
                factor = _procrustes(_eigen_factor(e, k), anchor) if entry is not entries[0] else anchor
                entry[name] = (phi, factor * scale[:, None])
            out["rank"] = max(out["rank"], k)
        out["reference"], out["modes"] = entries[0], entries[1:]
        return out

    def _table(self, phi, factors, c, r):
        """``T`` mapping ``[x_k, xi_k]`` to ``[x_{k+1}, (Wk input part of z_{k+1}), a_k]``: the
        next state and the sprung acceleration of this step.  The filter's own
        ``Phi_zz z_k`` is added apart (the same for every mode and point)."""
        nx, nz = self.nx, self.nz
        t = np.zeros((self.n_out, nx + r * len(factors)))
        t[: nx + nz, :nx] = phi[:, :nx]
        for i, f in enumerate(factors):
            t[: nx + nz, nx + i * r: nx + i * r + f.shape[1]] = f
        t[nx + nz, :nx] = c
        return t

    def _check_resolved(self, matrices):
        """Refuse a step too coarse for the exact discretisation (:data:`STEP_LIMIT`)."""
        rho = max(float(np.max(np.abs(np.linalg.eigvals(self._augment(a)[0])))) for a in matrices)
        if self.step * rho > STEP_LIMIT:
            raise ValueError(
                f"step {self.step!r} s is too coarse for the exact integration: step * rho = {self.step * rho:.3g} "
                f"exceeds {STEP_LIMIT:g}, rho = {rho:.4g} 1/s being the fastest rate of the car"
                f"{' with the Wk filter' if self.weighting else ''} (studies.simulator.STEP_LIMIT); "
                f"use step <= {STEP_LIMIT / rho:.3g} s")

    def _tables_of(self, entry, r):
        """Per phase, the table of one mode: ``fine`` (h/2, one draw), ``coupled`` (h from
        the two half-step draws), ``single`` (h, its own draw)."""
        out = {"single": self._table(entry["full"][0], (entry["full"][1],), entry["c"], r)}
        if "half" in entry:
            phi_half, l_half = entry["half"]
            out["fine"] = self._table(phi_half, (l_half,), entry["c"], r)
            out["coupled"] = self._table(entry["full"][0], (phi_half @ l_half, l_half), entry["c"], r)
        return out

    def _build(self, start):
        nx, nz, chains = self.nx, self.nz, self.chains
        self.n_sampled = 5 if self.lagged else 3  # a, x1, x3 (, F_u, v21)
        self.n_out = nx + nz + 1
        built = [self._point_tables(p) for p in self.points]
        self.ranks = [b["rank"] for b in built]
        r = self.r = max(self.ranks)
        n_pts = len(self.points)
        M = self.n_modes = max(len(b["modes"]) for b in built)
        per_mode = {"fine": [], "coupled": [], "single": []}
        reference = {"coupled": [], "single": []}
        for b in built:
            tables = [self._tables_of(e, r) for e in b["modes"]]
            tables += [tables[-1]] * (M - len(tables))  # unused slots repeat the last
            for phase in per_mode:
                if phase in tables[0]:
                    per_mode[phase].append(np.concatenate([t[phase] for t in tables]))
            ref = self._tables_of(b["reference"], r)
            for phase in reference:
                if phase in ref:
                    reference[phase].append(ref[phase])
        per_mode = {k: np.stack(v) for k, v in per_mode.items() if v}
        reference = {k: np.stack(v) for k, v in reference.items() if v}
        phi_zz = {"fine": None, "coupled": None, "single": None}
        self.cw = None
        if self.weighting:
            aw, _, self.cw, _ = comfort.wk_state_space()
            phi_zz["single"] = phi_zz["coupled"] = scipy.linalg.expm(aw * self.step)
            phi_zz["fine"] = scipy.linalg.expm(aw * self.step / 2)
        self.generators = [np.random.Generator(np.random.SFC64(np.random.SeedSequence(p.seed))) for p in self.points]
        y0 = np.zeros((n_pts, nx + nz, chains))
        for i, (b, rng) in enumerate(zip(built, self.generators)):
            y0[i] = _full_factor(b["gram"]) @ rng.standard_normal((nx + nz, chains))
        if start is not None:
            start = np.asarray(start, dtype=float).reshape(n_pts, chains, -1)
            y0[:] = 0.0
            y0[:, :start.shape[2], :] = start.transpose(0, 2, 1)
        slots = np.array([b["slots"] for b in built], dtype=np.intp)
        burn = np.array([int(math.ceil(p.burn_in / self.step)) for p in self.points])
        self.switching = any(p.kind != 0 for p in self.points)
        self.rows = {}
        phases = {"fine": {"fine": per_mode.get("fine")},
                  "coarse": {"coupled": per_mode.get("coupled"), "single": per_mode["single"]},
                  "reference": reference}
        for name, tables in phases.items():
            tables = {k: v for k, v in tables.items() if v is not None}
            if not tables:
                continue
            substeps = 2 if name == "fine" else 1
            self.rows[name] = _Rows(tables, slots if name != "reference" else None, y0[:, :nx].copy(),
                                    y0[:, nx:].copy(), phi_zz, burn * substeps, self.lagged,
                                    self.n_sampled + 1, CHUNK * substeps)
        self.reference_means = np.array([_exact_means(p, b["gram"], self.weighting, nx)
                                         for p, b in zip(self.points, built)])
        self._index()
        self.steps = 0

    def _index(self):
        """Per-batch arrays that depend on the points kept."""
        kinds = np.array([[p.kind] for p in self.points])
        alphas = np.array([[p.alpha] for p in self.points], dtype=float)
        self.decide = self.decision(kinds, alphas)
        P, C, M, n_out = len(self.points), self.chains, self.n_modes, self.n_out
        self._flat = (np.arange(P)[:, None, None] * (M * n_out * C) + np.arange(n_out)[None, :, None] * C
                      + np.arange(C)[None, None, :])
        self._point_index = np.arange(P)[:, None]
        self._stride = n_out * C
        self.control = any(p.control for p in self.points)

    # --- stepping ---------------------------------------------------------------------
    def _draw(self, k, halves):
        """``(k, P, halves * r, C)`` standard normals, each point from its own stream."""
        r, chains = self.r, self.chains
        noise = np.empty((len(self.points), k, halves * r, chains))
        for i, (rng, rank) in enumerate(zip(self.generators, self.ranks)):
            if rank == r:
                rng.standard_normal(out=noise[i])
            else:
                noise[i] = 0.0
                block = rng.standard_normal((k, halves, rank, chains))
                for h in range(halves):
                    noise[i, :, h * r:h * r + rank] = block[:, h]
        return noise.transpose(1, 0, 2, 3)

    def _advance_rows(self, rows, xi, phase, switching):
        """One step of one kind of row: its samples go to the block buffer."""
        x, nx, nz = rows.x, self.nx, self.nz
        everything = np.matmul(rows.tables[phase], np.concatenate([x, xi], axis=1))  # every mode at once
        k = rows.pos
        if switching:
            slot = self.decide(x[:, 1], x[:, 3])
            rows.slot_buffer[k] = slot
            out = np.take(everything, self._flat + (rows.slots[self._point_index, slot] * self._stride)[:, None, :])
        else:
            out = everything if everything.shape[1] == self.n_out else everything[:, :self.n_out]
        sample = rows.samples[k]
        sample[:, 0] = out[:, nx + nz]
        sample[:, 1] = x[:, 0]
        sample[:, 2] = x[:, 2]
        if self.lagged:
            sample[:, 3] = x[:, 5]
            np.subtract(x[:, 1], x[:, 3], out=sample[:, 4])
        if nz:
            sample[:, -1] = np.matmul(self.cw, rows.z)
            rows.z = np.matmul(rows.phi_zz[phase], rows.z) + out[:, nx:nx + nz]
        else:
            sample[:, -1] = np.nan
        rows.x = out[:, :nx]
        rows.pos += 1
        rows.steps += 1

    def advance(self, chunks):
        """Step every chain ``chunks * CHUNK`` coarse steps further (with the fine rows
        between :meth:`start_fine` and :meth:`end_fine`)."""
        r = self.r
        coarse, reference = self.rows["coarse"], self.rows["reference"]
        fine = self.rows.get("fine") if self.fine_phase else None
        phase = "coupled" if fine is not None else "single"
        for _ in range(chunks):
            noise = self._draw(CHUNK, 2 if fine is not None else 1)
            for j in range(CHUNK):
                xi = noise[j]
                if fine is not None:
                    self._advance_rows(fine, xi[:, :r], "fine", self.switching)
                    self._advance_rows(fine, xi[:, r:], "fine", self.switching)
                self._advance_rows(coarse, xi, phase, self.switching)
                if self.control:
                    self._advance_rows(reference, xi, phase, False)
            self.steps += CHUNK
            for rows in ((fine, coarse, reference) if fine is not None else (coarse, reference)):
                rows.fold(self.switching and rows is not reference)

    def start_fine(self):
        """Start the window of two step sizes: the fine rows take the coarse rows' states
        (every point must be past its burn-in)."""
        if self.levels != 2:
            raise ValueError("this batch has one step size (levels=1)")
        coarse = self.rows["coarse"]
        if np.any(coarse.steps < coarse.burn):
            raise ValueError("start_fine before the end of a point's burn-in")
        fine = self.rows["fine"]
        fine.x, fine.z = coarse.x.copy(), coarse.z.copy()
        fine.mode = coarse.mode.copy()
        fine.burn = np.zeros_like(fine.burn)
        fine.steps = 0
        for name in ("sums", "count", "changes", "on", "active"):
            getattr(fine, name)[...] = 0.0
        coarse.snapshot = (coarse.sums.copy(), coarse.count.copy())
        self.fine_phase = True

    def end_fine(self):
        """End the window of two step sizes; later steps draw one noise per step."""
        if self.fine_phase:
            coarse = self.rows["coarse"]
            start_sums, start_count = coarse.snapshot
            coarse.snapshot = (coarse.sums - start_sums, coarse.count - start_count)
            self.fine_phase = False

    def trajectory(self, steps):
        """Time history of the first chain of the first point, at step ``h``.

        Returns
        -------
        dict
            ``x`` (steps, n): the state at the start of each step; ``acceleration`` and
            ``weighted_acceleration`` (steps,) sampled there; ``mode`` (steps,): the
            slot held over each step.
        """
        rows = self.rows["coarse"]
        xs = np.empty((steps, self.nx))
        acc, weighted, modes = np.empty(steps), np.empty(steps), np.zeros(steps, dtype=np.int8)
        done = 0
        while done < steps:
            noise = self._draw(CHUNK, 1)
            for j in range(min(CHUNK, steps - done)):
                xs[done] = rows.x[0, :, 0]
                self._advance_rows(rows, noise[j], "single", self.switching)
                sample = rows.samples[rows.pos - 1, 0, :, 0]
                acc[done], weighted[done] = sample[0], sample[-1]
                modes[done] = rows.slot_buffer[rows.pos - 1, 0, 0] if self.switching else 0
                done += 1
            rows.fold(self.switching)
        return {"x": xs, "acceleration": acc, "weighted_acceleration": weighted, "mode": modes}

    # --- statistics ------------------------------------------------------------------
    def chain_data(self):
        """Per point, its chain-level results (what :func:`estimate` needs).

        Returns
        -------
        list of dict
            ``coarse``, ``reference``: ``(C, 4)`` chain means of the mean squares of
            :data:`RESPONSES` at ``h`` and of the linear reference over the whole run
            after burn-in; with a window at two steps, ``fine`` and ``window`` (the
            coarse row over the window); ``reference_exact`` (4,); ``steps``: counted
            steps per chain; ``window_steps``; ``changes``, ``fine_changes``, ``on``,
            ``active``: totals over the chains; ``burn_in`` (s).
        """
        rc = self.rows["coarse"]
        def means(sums, count):
            with np.errstate(invalid="ignore", divide="ignore"):
                return (sums / count[:, None, None]).transpose(0, 2, 1)
        coarse = means(rc.sums, rc.count)
        reference = means(self.rows["reference"].sums, self.rows["reference"].count)
        fine = window = None
        if "fine" in self.rows and rc.snapshot is not None and not self.fine_phase:
            rf = self.rows["fine"]
            fine = means(rf.sums, rf.count)
            window = means(*rc.snapshot)
        out = []
        for i, point in enumerate(self.points):
            data = {
                "coarse": coarse[i], "reference": reference[i], "reference_exact": self.reference_means[i],
                "steps": float(rc.count[i]), "step": self.step, "changes": float(rc.changes[i].sum()),
                "on": float(rc.on[i].sum()) if self.switching else None,
                "active": float(rc.active[i].sum()) if self.lagged else None,
                "burn_in": math.ceil(point.burn_in / self.step) * self.step,
                "control": point.control,
            }
            if fine is not None:
                data.update(fine=fine[i], window=window[i], window_steps=float(rc.snapshot[1][i]),
                            fine_changes=float(self.rows["fine"].changes[i].sum()))
            out.append(data)
        return out

    def estimates(self):
        """:func:`estimate` of every point (needs at least 3 chains)."""
        return [estimate(d) for d in self.chain_data()]


def merge(first, second):
    """Chain data of the same point from two independent runs of equal length per chain."""
    if not math.isclose(first["steps"], second["steps"]):
        raise ValueError("runs of different lengths per chain cannot be merged as replicates")
    out = dict(first)
    for key in ("coarse", "reference", "fine", "window"):
        if key in first:
            out[key] = np.concatenate([first[key], second[key]])
    for key in ("changes", "fine_changes", "on", "active"):
        if first.get(key) is not None:
            out[key] = first[key] + second[key]
    out["chains_merged"] = first.get("chains_merged", 1) + second.get("chains_merged", 1)
    return out


def estimate(data):
    """Estimates, standard errors, step residual and damper statistics of one point.

    Parameters
    ----------
    data : dict
        :meth:`Batch.chain_data` of the point (or :func:`merge` of several runs).

    Returns
    -------
    dict
        ``mean``, ``se`` (over :data:`RESPONSES`; mean squares in SI units): the
        estimate (Richardson-extrapolated when the run had a window at ``h / 2``,
        control-variate corrected where the point has ``control``) and its standard
        error from the replicate spread of the chains; ``coarse``, ``coarse_se``: the
        plain means at ``h``; ``fine``, ``fine_se`` and ``residual``, ``residual_se``
        (``rms_{h/2} / rms_h - 1`` over the window, error from the paired chains);
        ``reference_exact``, ``reference``, ``reference_se``: the linear reference,
        exact and simulated; ``variance_reduction``: plain over control-variate
        variance; ``switching_rate`` (mode changes per second at each step),
        ``on_fraction``, ``active_fraction`` (time a lagged force opposes the relative
        velocity, which a valve alone could not give), ``chains``, ``duration`` (s after
        burn-in, summed over chains) and ``burn_in`` (s per chain).
    """
    coarse, ref = data["coarse"], data["reference"]
    C = coarse.shape[0]
    if C < 3:
        raise ValueError(f"an estimate needs at least 3 chains (the regression spends two degrees of freedom); got {C}")
    fine = data.get("fine")
    primary = coarse + 2.0 * (fine - data["window"]) if fine is not None else coarse
    mean, se, gain = {}, {}, {}
    for q, key in enumerate(RESPONSES):
        y = primary[:, q]
        if not np.all(np.isfinite(y)):
            mean[key] = se[key] = gain[key] = math.nan
            continue
        plain_var = float(np.var(y, ddof=1) / C)
        var = plain_var
        mean[key] = float(y.mean())
        if data["control"]:
            x, mu = ref[:, q], float(data["reference_exact"][q])
            dx, dy = x - x.mean(), y - y.mean()
            sxx = float(dx @ dx)
            if sxx > 0:
                beta = float(dx @ dy) / sxx
                residual = dy - beta * dx
                mean[key] = float(y.mean() - beta * (x.mean() - mu))
                var = float(residual @ residual) / (C - 2) * (1.0 / C + (x.mean() - mu) ** 2 / sxx)
        se[key] = math.sqrt(var)
        gain[key] = plain_var / var if var > 0 else math.inf
    counted = data["steps"] * C
    step = data["step"]
    record = {
        "mean": mean,
        "se": se,
        "variance_reduction": gain,
        "reference_exact": dict(zip(RESPONSES, map(float, data["reference_exact"]))),
        "reference": _means(ref),
        "reference_se": _ses(ref),
        "coarse": _means(coarse),
        "coarse_se": _ses(coarse),
        "chains": C,
        "duration": counted * step,
        "burn_in": data["burn_in"],
        "switching_rate": {"coarse": data["changes"] / (counted * step)},
        "on_fraction": data["on"] / counted if data["on"] is not None else None,
        "active_fraction": data["active"] / counted if data["active"] is not None else None,
    }
    if fine is not None:
        window = data["window"]
        record["fine"] = _means(fine)
        record["fine_se"] = _ses(fine)
        record["fine_duration"] = data["window_steps"] * C * step
        record["switching_rate"]["fine"] = data["fine_changes"] / (data["window_steps"] * C * step)
        record["residual"], record["residual_se"] = {}, {}
        for q, key in enumerate(RESPONSES):
            f, c = fine[:, q], window[:, q]
            if not (np.all(np.isfinite(f)) and np.all(np.isfinite(c))):
                record["residual"][key] = record["residual_se"][key] = math.nan
                continue
            # paired chains: the ratio of the means, its error by the delta method
            ratio = f.mean() / c.mean()
            d = (f - ratio * c) / c.mean()
            record["residual"][key] = math.sqrt(ratio) - 1.0
            record["residual_se"][key] = float(0.5 / math.sqrt(ratio) * np.std(d, ddof=1) / math.sqrt(C))
    return record


def _means(chains):
    return {key: float(chains[:, q].mean()) for q, key in enumerate(RESPONSES)}


def _ses(chains):
    c = chains.shape[0]
    return {key: float(chains[:, q].std(ddof=1) / math.sqrt(c)) for q, key in enumerate(RESPONSES)}


def _exact_means(point, gram, weighting, nx):
    """Exact stationary mean squares of the reference, from its augmented Gramian."""
    c = np.zeros(gram.shape[0])
    c[:nx] = point.reference[1]
    values = [float(c @ gram @ c), math.nan, float(gram[0, 0]), float(gram[2, 2])]
    if weighting:
        _, _, cw, _ = comfort.wk_state_space()
        w = np.zeros(gram.shape[0])
        w[nx:] = cw
        values[1] = float(w @ gram @ w)
    return values


def _distinct_modes(point):
    count = []
    for a in point.modes:
        if not any(np.array_equal(a, b) for b in count):
            count.append(a)
    return len(count)


def _schedule(batch, burn_chunks, window_chunks, total_chunks):
    """Burn-in (coarse and reference only), the window at two steps, the rest."""
    batch.advance(burn_chunks)
    if window_chunks:
        batch.start_fine()
        batch.advance(window_chunks)
        batch.end_fine()
    batch.advance(max(0, total_chunks - burn_chunks - window_chunks))
def _batches(indices, points, counts, max_rows):
    """The batches of a stage, a deterministic function of the points: one state size,
    one number of new chains and burn-ins within a factor 2 per batch (sorted by mode
    count within), at most ``max_rows`` chains each."""
    def burn_bin(t):
        return -1 if t <= 1.0 else math.ceil(math.log2(t))
    groups = {}
    for i in sorted(indices, key=lambda i: (_distinct_modes(points[i]), points[i].burn_in, i)):
        groups.setdefault((points[i].modes.shape[1], counts[i], burn_bin(points[i].burn_in)), []).append(i)
    out = []
    for key in sorted(groups):
        members, per_batch = groups[key], max(1, max_rows // key[1])
        out += [(key[1], members[k:k + per_batch]) for k in range(0, len(members), per_batch)]
    return out


def _cost(task, block):
    """Rough work of a batch: steps times (rows plus a per-point overhead)."""
    staged, _, _, chains, levels, _, length, window = task
    steps = math.ceil(max(p.burn_in for p in staged) / block) + length + window
    return steps * len(staged) * (chains + 32)


def _run_batch(task):
    """One batch of one stage: every chain burns in as long as the batch's longest
    burn-in, then counts exactly ``length`` blocks (picklable, for worker processes)."""
    staged, decision, step, chains, levels, weighting, length, window = task
    block = step * CHUNK
    burn = math.ceil(max(p.burn_in for p in staged) / block)
    staged = [Point(modes=p.modes, kind=p.kind, alpha=p.alpha, reference=p.reference, S0=p.S0,
                    burn_in=burn * block, seed=p.seed, control=p.control) for p in staged]
    batch = Batch(staged, decision, step=step, chains=chains, levels=levels, weighting=weighting)
    _schedule(batch, burn, window, burn + length)
    return batch.chain_data()


def run(points, decision, step=1e-3, chains=16, levels=2, weighting=True, first=320.0, fine=64.0, cap=10240.0,
        needed=None, max_rows=4096, workers=1, progress=None):
    """Simulate ``points``, each until its verdict is decided or would take more than ``cap``.

    Points are stepped together in batches of up to ``max_rows`` chains of one state
    size and similar burn-in.  Stage 1 runs ``chains`` chains per point: the burn-in
    (coarse and reference rows only; the batch's longest), with ``levels=2`` a window
    of ``fine / chains`` per chain at ``h`` and ``h / 2`` on the same road, and
    ``first / chains`` per chain after the burn-in in all.  ``needed`` then says how long
    a point must run to be decided (its standard errors shrink like one over the square
    root of the length).  A point that needs more than ``cap`` stops at once,
    undecided; one that needs less gets, in the next stage, new independent chains
    (fresh roads, the same schedule) so that its chain count becomes the power of two
    times ``chains`` that covers the need: the chains stay equal replicates, and growing
    by chains rather than by length keeps the arrays wide when few points are left.
    The batches depend on the points only, so the results do not depend on ``workers``.

    Parameters
    ----------
    points : list of Point
    decision : callable
        As :class:`Batch` (a module-level function when ``workers > 1``).
    step, chains, levels, weighting
        As :class:`Batch`.
    first : float
        Simulated time per point after burn-in of the first stage, summed over its
        chains, s (rounded up to whole blocks of :data:`CHUNK` steps per chain).
    fine : float
        Simulated time per point of the window at two steps, summed over chains, s
        (at most ``first``).
    cap : float
        Longest simulated time per point after burn-in, summed over its chains, s.
    needed : callable, optional
        ``needed(index, record) -> float``: the simulated time (s, summed over chains)
        point ``index`` needs for its verdict, given its :func:`estimate` record; at
        most ``record["duration"]`` when decided.  ``None``: one stage for every point.
    max_rows : int
        Largest number of chains stepped together (memory).
    workers : int
        Processes stepping the batches of a stage (1: this process).
    progress : callable, optional
        Called with a line of text after each stage.

    Returns
    -------
    list of dict
        One :func:`estimate` record per point, in order, with ``stages``, ``needed``
        (s; 0 without ``needed``) and ``capped`` (stopped undecided because it needs
        more than ``cap``).
    """
    if not (0 < first <= cap and (levels == 1 or 0 < fine <= first)):
        raise ValueError(f"need 0 < fine <= first <= cap; got fine={fine!r}, first={first!r}, cap={cap!r}")
    if not (isinstance(workers, (int, np.integer)) and workers >= 1):
        raise ValueError(f"workers must be a positive integer; got {workers!r}")
    block = step * CHUNK
    length = math.ceil(first / (chains * block))          # blocks per chain after burn-in
    window = min(math.ceil(fine / (chains * block)), length) if levels == 2 else 0
    per_chain = length * block                             # s after burn-in per chain
    data = [None] * len(points)
    results = [None] * len(points)
    counts = {i: chains for i in range(len(points))}       # new chains of the next stage
    pending = list(range(len(points)))
    stage = 1
    pool = None
    try:
        if workers > 1:
            import multiprocessing

            pool = multiprocessing.get_context("fork").Pool(workers)
        while pending:
            batches = _batches(pending, points, counts, max_rows)
            tasks = [([_staged(points[i], stage) for i in index], decision, step, count, levels, weighting,
                      length, window) for count, index in batches]
            if pool is not None:
                # longest first, so that no process is left alone with a long batch at the end
                order = sorted(range(len(tasks)), key=lambda k: -_cost(tasks[k], block))
                done = pool.map(_run_batch, [tasks[k] for k in order], chunksize=1)
                outputs = [None] * len(tasks)
                for k, out in zip(order, done):
                    outputs[k] = out
            else:
                outputs = map(_run_batch, tasks)
            for (_, index), chain_data in zip(batches, outputs):
                for i, d in zip(index, chain_data):
                    data[i] = d if data[i] is None else merge(data[i], d)
            still = []
            for i in pending:
                record = estimate(data[i])
                record["stages"] = stage
                need = 0.0 if needed is None else float(needed(i, record))
                record["needed"] = need
                undecided = need > record["duration"] * (1.0 + 1e-12)
                record["capped"] = undecided and need > cap * (1.0 + 1e-12)
                results[i] = record
                if undecided and not record["capped"]:
                    have = record["chains"]
                    total = chains * 2 ** math.ceil(math.log2(max(need / per_chain, have + 1) / chains))
                    counts[i] = min(total, max(have, int(cap / per_chain + 1e-9))) - have
                    if counts[i] > 0:
                        still.append(i)
                    else:
                        record["capped"] = True
            if progress is not None:
                progress(f"stage {stage}: {len(pending)} points in {len(batches)} batches, {len(still)} continue")
            pending = still
            stage += 1
    finally:
        if pool is not None:
            pool.close()
            pool.join()
    return results


def _staged(point, stage):
    """The point as run in a stage: after the first, a fresh road (its seed extended)."""
    seed = point.seed if stage == 1 else (*np.atleast_1d(point.seed).tolist(), 1_000_003, stage)
    return Point(modes=point.modes, kind=point.kind, alpha=point.alpha, reference=point.reference, S0=point.S0,
                 burn_in=point.burn_in, seed=seed, control=point.control)
