"""The half car from its physics, independent of the engine: equations of motion written
by hand, transfer functions by a complex solve per frequency, mean squares by
adaptive quadrature of |H_front(jw) + H_rear(jw) e^(-jw tau)|^2 (the rear wheel meets
the front wheel's road tau = (lf + lr) / V later).

Coordinates: body heave z (up), pitch theta (a body point x forward of the c.g. moves
up by z - x theta), front and rear wheel heights.  Each semiactive damper in its
passive representation (thesis section 2.4): coff between body corner and wheel,
alpha (con - coff) from the body corner to the sky, (1 - alpha)(con - coff) from the
wheel to the sky.
"""
import math

import numpy as np
from scipy.integrate import quad

RESPONSES = ("heave_acceleration", "pitch_acceleration", "seat_acceleration", "seat_weighted_acceleration",
             "front_suspension", "rear_suspension", "front_tire", "rear_tire")


def matrices(p):
    """``M, C, K`` (4x4) and the road-height input columns ``Kf, Kr`` of the half car."""
    lf, lr = p["lf"], p["lr"]
    # body point heights in (z, theta): front (1, -lf), rear (1, lr)
    corners = {"front": np.array([1.0, -lf, 0.0, 0.0]) - np.array([0, 0, 1.0, 0]),
               "rear": np.array([1.0, lr, 0.0, 0.0]) - np.array([0, 0, 0, 1.0])}
    body = {"front": np.array([1.0, -lf, 0.0, 0.0]), "rear": np.array([1.0, lr, 0.0, 0.0])}
    wheel = {"front": np.array([0, 0, 1.0, 0]), "rear": np.array([0, 0, 0, 1.0])}
    M = np.diag([p["ms"], p["Iyy"], p["muf"], p["mur"]])
    K = np.zeros((4, 4))
    C = np.zeros((4, 4))
    for axle, a in (("front", "f"), ("rear", "r")):
        stretch = corners[axle]
        K += p[f"ks{a}"] * np.outer(stretch, stretch) + p[f"ku{a}"] * np.outer(wheel[axle], wheel[axle])
        C += p[f"coff{a}"] * np.outer(stretch, stretch)
        switched = p[f"con{a}"] - p[f"coff{a}"]
        C += p["alpha"] * switched * np.outer(body[axle], body[axle])
        C += (1 - p["alpha"]) * switched * np.outer(wheel[axle], wheel[axle])
    return M, C, K, p["kuf"] * wheel["front"], p["kur"] * wheel["rear"]


def wk(s):
    """ISO 2631-1 Wk with band limiting (DESIGN.md's constants), written out."""
    w = {k: 2 * math.pi * f for k, f in dict(f1=0.4, f2=100.0, f3=12.5, f4=12.5, f5=2.37, f6=3.35).items()}
    q4, q5, q6 = 0.63, 0.91, 0.91
    high = s**2 / (s**2 + math.sqrt(2) * w["f1"] * s + w["f1"] ** 2)
    low = w["f2"] ** 2 / (s**2 + math.sqrt(2) * w["f2"] * s + w["f2"] ** 2)
    transition = (1 + s / w["f3"]) / (1 + s / (q4 * w["f4"]) + s**2 / w["f4"] ** 2)
    step = (1 + s / (q5 * w["f5"]) + s**2 / w["f5"] ** 2) / (1 + s / (q6 * w["f6"]) + s**2 / w["f6"] ** 2) \
        * (w["f5"] / w["f6"]) ** 2
    return high * low * transition * step


def responses_to_each_road(p, w):
    """Per response, ``(H_front(jw), H_rear(jw))`` per m/s of road velocity at each
    road (undelayed), for an array of ``w`` > 0."""
    M, C, K, kf, kr = matrices(p)
    s = 1j * np.asarray(w, dtype=float)
    out = {name: [None, None] for name in RESPONSES}
    for k, column in enumerate((kf, kr)):
        dyn = K[None] + s[:, None, None] * C[None] + (s**2)[:, None, None] * M[None]
        q = np.linalg.solve(dyn, np.broadcast_to(column / s[:, None], (s.size, 4))[..., None])[..., 0]
        road = 1.0 / s  # road height per unit road velocity
        z, theta, uf, ur = q.T
        acc = s**2 * q.T
        out["heave_acceleration"][k] = acc[0]
        out["pitch_acceleration"][k] = acc[1]
        out["seat_acceleration"][k] = acc[0] - p["xd"] * acc[1]
        out["seat_weighted_acceleration"][k] = (acc[0] - p["xd"] * acc[1]) * wk(s)
        out["front_suspension"][k] = z - p["lf"] * theta - uf
        out["rear_suspension"][k] = z + p["lr"] * theta - ur
        out["front_tire"][k] = uf - (road if k == 0 else 0.0)
        out["rear_tire"][k] = ur - (road if k == 1 else 0.0)
    return out


def mean_squares(p, speed, names=RESPONSES, tol=1e-12, cut=2000.0, panel=0.5, nodes=16):
    """``E[y^2]`` at ``S0 = 1``: ``2 int_0^inf |H_f + H_r e^(-jw tau)|^2 dw`` (``tau = (lf +
    lr) / speed``; ``speed=inf``: one input, ``tau = 0``; ``speed=None``: the roads
    independent, no cross term).  Composite Gauss-Legendre on ``[0, cut]`` (``nodes``
    per panel of ``panel`` rad/s), the tail by adaptive quadrature, its oscillating
    cross term by QAWF (cos and sin weights)."""
    tau = None if speed is None else (p["lf"] + p["lr"]) / speed
    x, wts = np.polynomial.legendre.leggauss(nodes)
    edges = np.arange(0.0, cut + panel / 2, panel)
    mid, half = (edges[1:] + edges[:-1]) / 2, (edges[1:] - edges[:-1]) / 2
    w = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    weight = (half[:, None] * wts[None, :]).ravel()
    body = responses_to_each_road(p, w)
    out = {}
    for name in names:
        hf, hr = body[name]
        integrand = np.abs(hf) ** 2 + np.abs(hr) ** 2
        if tau is not None:
            integrand = integrand + 2 * (hf * np.conj(hr) * np.exp(1j * w * tau)).real
        total = float(np.sum(weight * integrand))

        def part(v, kind):
            a, b = (h[0] for h in responses_to_each_road(p, np.array([v]))[name])
            if kind == "auto":
                return abs(a) ** 2 + abs(b) ** 2 + (2 * (a * np.conj(b)).real if tau == 0 else 0.0)
            cross = a * np.conj(b)
            return 2 * (cross.real if kind == "cos" else -cross.imag)

        total += quad(part, cut, np.inf, args=("auto",), epsabs=0, epsrel=tol, limit=400)[0]
        if tau is not None and tau > 0:
            total += quad(part, cut, np.inf, args=("cos",), weight="cos", wvar=tau, limlst=200)[0]
            total += quad(part, cut, np.inf, args=("sin",), weight="sin", wvar=tau, limlst=200)[0]
        out[name] = 2 * total
    return out
