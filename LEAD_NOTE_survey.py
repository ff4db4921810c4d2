import sys, importlib, math, numpy as np, mpmath as mp
sys.path.insert(0, "tests")
import models_reference as MR
DAMP = {"coff", "con", "ct", "cp"}
def wide(module, rng):
    p = {}
    for n in module.PARAMETERS:
        nom = module.NOMINAL[n] if n != "b" else 100.0
        if n == "alpha":
            p[n] = float((0.0, 1.0, rng.uniform())[rng.integers(3)])
        elif n in DAMP and rng.uniform() < 0.3 and n != "con":
            p[n] = 0.0
        else:
            p[n] = float(nom * 10 ** rng.uniform(-3, 3))
    p["con"] = p["coff"] + p["con"]
    return p
model = sys.argv[1]; N = int(sys.argv[2])
m = importlib.import_module("generated." + model)
rng = np.random.default_rng(int(sys.argv[3]) if len(sys.argv) > 3 else 0)
pts = [wide(m, rng) for _ in range(N)]
worst = {}
refused = 0
for p in pts:
    try:
        got = m.mean_square(*[p[n] for n in m.PARAMETERS])
    except ValueError as e:
        refused += 1
        try:
            MR.mean_squares_mpmath(model, p, dps=40); print("REFUSED but reference fine:", e, p)
        except Exception: pass
        continue
    want = MR.mean_squares_mpmath(model, p, dps=40)
    for k, v in want.items():
        if v == mp.inf:
            err = 0.0 if got[k] == math.inf else 1.0
        else:
            err = float(abs(mp.mpf(float(got[k])) - v) / v)
        if err > worst.get(k, (0,))[0]:
            worst[k] = (err, p)
print(model, "refused", refused, "of", N)
for k, (e, p) in worst.items():
    print(f"  {k:28s} {e:.2e}  {p if e > 1e-12 else ''}")
