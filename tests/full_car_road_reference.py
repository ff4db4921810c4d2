"""The full car on a road whose rear wheels meet the front wheels' profile a wheelbase
later, by frequency-domain quadrature written from ``state_matrices``/``output_matrices``
(independent of ``mean_square``'s modal sums and Lyapunov fallback): the two tracks'
spectra with the delay ``e^(-jw tau)`` and the partially coherent tracks' coherence
``gamma = 1 / (1 + (w tf / (1.2 V))^2)`` (the rational Dodds-Robson approximation) in
place of the engine's common and difference sources."""
from __future__ import annotations

import numpy as np

import half_car_reference
from generated import full_car

#: Front corners meet the road at the first axle, rear corners (indices 1, 2) later.
REAR = (1, 2)
LEFT, RIGHT = (0, 1), (3, 2)


def _road_responses(config, outputs, w):
    """Per output, the four ``G_r(jw)`` per m/s of road velocity at corner ``r``, undelayed:
    ``C (jw I - A)^-1 (L_h / jw + L_v) + D_h / jw + D_v`` (heights the velocities' integrals)."""
    A, L = full_car.state_matrices(config)
    rows = full_car.output_matrices(config)
    s = 1j * w
    n = A.shape[0]
    X = np.linalg.solve(s[:, None, None] * np.eye(n) - A, np.broadcast_to(L, (w.size,) + L.shape))
    out = {}
    for name in outputs:
        C, D = rows[name]
        y = np.einsum("i,kij->kj", C, X)
        out[name] = y[:, :4] / s[:, None] + y[:, 4:] + D[None, :4] / s[:, None] + D[None, 4:]
    return out


def quadrature(config, outputs, speed, tracks, weighted=False, nodes=16, panel=0.5, log_panels=2000):
    """``E[y^2]`` at ``S0 = 1``: ``2 int_0^inf`` of the two tracks' spectra, the left and
    right sums ``G_L = G_front + G_rear e^(-jw tau)``; identical tracks ``|G_L + G_R|^2``,
    isotropic ``|G_L|^2 + |G_R|^2 + 2 gamma Re(G_L conj(G_R))`` with the coherence
    ``gamma = 1 / (1 + (w tf / (1.2 V))^2)`` written as its sum and difference.  Composite
    Gauss-Legendre, 0.5 rad/s panels to 2000 rad/s, then log panels to 1e7 rad/s, then the
    ``1/w^2`` tail in closed form."""
    p = full_car.parameters(config)
    tau = (p["lf"] + p["lr"]) / speed
    x, wts = np.polynomial.legendre.leggauss(nodes)
    lin = np.arange(0.0, 2000.0 + panel / 2, panel)
    log = np.geomspace(2000.0, 1e7, log_panels + 1)
    edges = np.concatenate([lin, log[1:]])
    mid, half = (edges[1:] + edges[:-1]) / 2, (edges[1:] - edges[:-1]) / 2
    w = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weight = (half[:, None] * wts[None, :]).ravel()
    G = _road_responses(config, outputs, w)
    delay = np.ones((w.size, 4), dtype=complex)
    delay[:, REAR] = np.exp(-1j * w * tau)[:, None]
    gamma = 1.0 / (1.0 + (w * p["tf"] / (1.2 * speed)) ** 2)
    filt = half_car_reference.wk(1j * w) if weighted else 1.0
    out = {}
    for name, g in G.items():
        g = g * delay * (filt[:, None] if weighted else 1.0)
        left, right = g[:, LEFT].sum(axis=1), g[:, RIGHT].sum(axis=1)
        common, difference = np.abs(left + right) ** 2, np.abs(left - right) ** 2
        if tracks == "identical":
            integrand = common
        else:
            integrand = (1 + gamma) / 2 * common + (1 - gamma) / 2 * difference
        tail = integrand[-1] * w[-1]  # integrand ~ c / w^2 beyond the last node
        out[name] = 2 * (float(np.sum(weight * integrand)) + tail)
    return out


