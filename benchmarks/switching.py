"""Throughput of the batch simulator of ``studies.simulator`` against the loop it
replaced (one point at a time), measured in one run on this machine (``make bench``).

The baseline, :func:`one_at_a_time`, is the simulator of ``studies/switching.py`` before
issue 14, kept here verbatim: one point at a time with its 16 chains stepped together,
the four-state car only (no ``Wk`` cascade), one step size, the plain replicate mean.
The batch simulator runs

* the *same work*: four-state car, one step size, no control variate, all points at once;
* the *full work* of the maps (:mod:`studies.switching_maps`): the ``Wk`` cascade
  integrated along (12 states), a window at ``h / 2`` on the same road as ``h``, the
  linear reference stepped as a control variate.

Throughput is points x simulated seconds (summed over chains) per wall second, every
method on the same random points of the Figs 5.5-5.7 plane (on-off and continuous,
skyhook, hybrid, groundhook).  Each method's rate is the best of ``--repeat`` passes.
The batch's and the loop's mean squares are compared too (independent roads): the
largest difference in their combined standard errors is printed.  Nothing is asserted.
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np
import scipy.linalg

from generated.quarter_car import mean_square
from studies import simulator
from studies import switching as sw

_MODES = 5
_OFF, _ON = 0, 4
_CHUNK = 1024
_B = np.array([0.0, 0.0, -1.0, 0.0])
RESPONSES = ("acceleration", "suspension", "tire")


# --- the loop before issue 14 (studies/switching.py at eda587f), verbatim but for names ---

def _noise_factor(q):
    """``L`` with ``L L^T = Q`` (Cholesky, or eigen-factor if Q is numerically singular)."""
    try:
        return np.linalg.cholesky(q)
    except np.linalg.LinAlgError:
        w, v = np.linalg.eigh(q)
        return v * np.sqrt(np.clip(w, 0.0, None))


def _slowest_decay_time(a):
    rate = -np.max(np.linalg.eigvals(a).real)
    return math.inf if rate <= 0 else 1.0 / rate


def _prepare(policy, ms, mu, ks, ku, coff, con, alpha, S0, step, burn_in):
    closed = mean_square(ms, mu, ks, ku, coff, con, alpha, S0)
    intensity = 2.0 * math.pi * S0
    modes = sw.mode_matrices(policy, ms, mu, ks, ku, coff, con, alpha)
    table = np.zeros((_MODES, 9, 8))
    for m in range(_MODES):
        phi, q = simulator.exact_discretisation(modes[m], _B, step, intensity)
        table[m, :4, :4] = phi
        table[m, :4, 4:] = _noise_factor(q)
        table[m, 4, :4] = modes[m, 1]
        table[m, 5:, :4] = np.eye(4)
    linear = sw.mode_matrices("linear", ms, mu, ks, ku, coff, con, alpha)[0]
    stationary = scipy.linalg.solve_continuous_lyapunov(linear, -intensity * np.outer(_B, _B))
    if burn_in is None:
        if policy == "linear" or con == coff:
            burn_in = 0.0
        else:
            tau = _slowest_decay_time(modes[_OFF])
            burn_in = 2.0 * (tau if math.isfinite(tau) else _slowest_decay_time(linear))
    return {
        "policy": policy,
        "alpha": float(alpha),
        "table": table,
        "start": _noise_factor(0.5 * (stationary + stationary.T)),
        "burn_in_steps": int(math.ceil(burn_in / step)),
        "closed_form": {key: float(closed[key]) for key in RESPONSES},
    }


def _march(cars, seeds, steps, chains):
    n_cars = len(cars)
    rows = n_cars * chains
    flat = np.concatenate([car["table"] for car in cars])
    base = np.repeat(np.arange(n_cars) * _MODES, chains)
    groups = sorted(set(seeds))
    group_of_car = np.array([groups.index(s) for s in seeds])
    streams = []
    y = np.zeros((rows, 8))
    for g, seed in enumerate(groups):
        start_stream, noise_stream = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
        streams.append(noise_stream)
        xi0 = start_stream.standard_normal((chains, 4))
        for i in np.flatnonzero(group_of_car == g):
            y[i * chains:(i + 1) * chains, :4] = xi0 @ cars[i]["start"].T
    policies = np.repeat([car["policy"] for car in cars], chains)
    a = np.repeat([car["alpha"] for car in cars], chains)
    b = 1.0 - a
    onoff = policies == "on-off"
    continuous = policies == "continuous"
    switching = bool(onoff.any() or continuous.any())
    onoff = onoff if onoff.any() else None
    continuous = continuous if continuous.any() else None
    fixed = None if switching else np.take(flat, base, axis=0)
    out = np.empty((rows, 9))
    y_cars = y.reshape(n_cars, chains, 8)
    total = int(max(steps))
    for first in range(0, total, _CHUNK):
        k = min(_CHUNK, total - first)
        noise = np.stack([s.standard_normal((_CHUNK, chains, 4)) for s in streams])
        samples = np.empty((k, rows, 5))
        modes = np.zeros((k, rows), dtype=np.int8)
        for j in range(k):
            if switching:
                mode = sw._modes_of_states(y[:, 1], y[:, 3], onoff, continuous, a, b)
                matrices = np.take(flat, base + mode, axis=0)
                modes[j] = mode
            else:
                matrices = fixed
            if len(groups) == 1:
                y_cars[:, :, 4:] = noise[0, j]
            else:
                y_cars[:, :, 4:] = noise[group_of_car, j]
            np.einsum("rij,rj->ri", matrices, y, out=out)
            samples[j] = out[:, 4:]
            y[:, :4] = out[:, :4]
        yield first, samples, modes


def _run(cars, seeds, durations, step, chains):
    per_chain = [int(math.ceil(d / (chains * step))) for d in durations]
    burn = [car["burn_in_steps"] for car in cars]
    steps = [p + q for p, q in zip(per_chain, burn)]
    rows = len(cars) * chains
    lo = np.repeat(burn, chains)
    hi = np.repeat(steps, chains)
    sums = np.zeros((rows, 3))
    for first, samples, modes in _march(cars, seeds, steps, chains):
        index = first + np.arange(samples.shape[0])
        window = (index[:, None] >= lo[None, :]) & (index[:, None] < hi[None, :])
        squares = samples[:, :, (0, 1, 3)] ** 2
        sums += np.einsum("kr,krq->rq", window, squares)
    results = []
    for i, car in enumerate(cars):
        chain_means = sums[i * chains:(i + 1) * chains] / per_chain[i]
        results.append({
            "mean": dict(zip(RESPONSES, chain_means.mean(axis=0))),
            "se": dict(zip(RESPONSES, chain_means.std(axis=0, ddof=1) / math.sqrt(chains))),
            "duration": per_chain[i] * chains * step,
        })
    return results


def one_at_a_time(specs, duration, step=1e-3, chains=16, seed=0):
    """The pre-issue-14 loop: each ``(policy, car, coff, con, alpha)`` spec alone, its
    ``chains`` chains stepped together for ``duration`` s after burn-in (summed over
    chains).  Returns per spec ``mean``, ``se`` (acceleration, suspension, tire) and
    ``duration``."""
    out = []
    for k, (policy, car, coff, con, alpha) in enumerate(specs):
        prepared = _prepare(policy, **car, coff=coff, con=con, alpha=alpha, S0=1.0, step=step, burn_in=None)
        out.extend(_run([prepared], [seed + k], [duration], step, chains))
    return out


# --- the benchmark ------------------------------------------------------------------

def plane_specs(n, seed=0, car=sw.STUDY_CAR, zeta_off_range=(0.01, 0.1)):
    """``n`` random points of the Figs 5.5-5.7 plane, policies and configurations in turn."""
    rng = np.random.default_rng(seed)
    scale = 2.0 * math.sqrt(car["ks"] * car["ms"])
    specs = []
    for i in range(n):
        zeta_off, zeta_difference = rng.uniform(*zeta_off_range), rng.uniform(0.1, 0.6)
        policy = ("on-off", "continuous")[i % 2]
        alpha = (1.0, 0.5, 0.0)[(i // 2) % 3]
        specs.append((policy, car, zeta_off * scale, (zeta_off + zeta_difference) * scale, alpha))
    return specs


def batch_run(specs, duration, full, step=1e-3, chains=16, seed=0):
    """The batch simulator on ``specs``: ``full`` with the maps' settings, else the loop's work."""
    points = []
    for k, (policy, car, coff, con, alpha) in enumerate(specs):
        point = sw.make_point(policy, **car, coff=coff, con=con, alpha=alpha, S0=1.0, seed=(seed, k))
        point.control = point.control and full
        points.append(point)
    return simulator.run(points, sw.decision, step=step, chains=chains, levels=2 if full else 1,
                         weighting=full, first=duration, fine=min(duration, 64.0), cap=duration,
                         max_rows=chains * len(points))


def _best(fn, repeat):
    best, result = math.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
    return best, result


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=64, help="points of the batch runs")
    parser.add_argument("--loop-points", type=int, default=4, help="points of the one-at-a-time loop")
    parser.add_argument("--duration", type=float, default=192.0, help="simulated s per point after burn-in")
    parser.add_argument("--repeat", type=int, default=2, help="passes per method (best taken)")
    parser.add_argument("--quick", action="store_true", help="a smoke run: few points, short roads")
    args = parser.parse_args(argv)
    if args.quick:
        args.points, args.loop_points, args.duration, args.repeat = 6, 2, 32.0, 1
    # a smoke run keeps to the well-damped part of the plane: short burn-ins
    specs = plane_specs(args.points, zeta_off_range=(0.06, 0.1) if args.quick else (0.01, 0.1))
    loop_specs = specs[:args.loop_points]
    print(f"make bench: switching dampers on the Figs 5.5-5.7 plane, {args.duration:g} s per point after burn-in "
          f"(16 chains, 1 ms)", flush=True)
    rows = {}
    elapsed, loop = _best(lambda: one_at_a_time(loop_specs, args.duration), args.repeat)
    rows["one point at a time (the loop before issue 14)"] = len(loop_specs) * args.duration / elapsed
    elapsed, same = _best(lambda: batch_run(specs, args.duration, full=False), args.repeat)
    rows["batch, the same work"] = len(specs) * args.duration / elapsed
    elapsed, _ = _best(lambda: batch_run(specs, args.duration, full=True), args.repeat)
    rows["batch, full work (Wk, h and h/2, control variate)"] = len(specs) * args.duration / elapsed
    worst = max(abs(same[i]["mean"][key] - loop[i]["mean"][key]) / math.hypot(same[i]["se"][key], loop[i]["se"][key])
                for i in range(len(loop_specs)) for key in RESPONSES)
    base = rows["one point at a time (the loop before issue 14)"]
    print()
    print(f"{'method':52s} {'points x s / s':>15s} {'vs loop':>9s} {'':>3s}")
    for label, rate in rows.items():
        print(f"{label:52s} {rate:15.4g} {rate / base:8.3g}x {'':>3s}")
    print(f"\n(batch and loop on independent roads, same points: largest difference {worst:.2f} combined "
          f"standard errors over {len(loop_specs)} points x 3 mean squares)")


if __name__ == "__main__":
    main()
