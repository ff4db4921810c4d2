"""python-control as a peer: every generated model's state space, turned into a
``control`` system, has the H2 norm and the frequency response the generated
evaluators give, for every response (weighted ones in series with their filter)."""
import importlib
import json
import warnings
from pathlib import Path

import numpy as np
import pytest

control = pytest.importorskip("control")

ROOT = Path(__file__).resolve().parent.parent
MANIFEST = json.loads((ROOT / "generated" / "manifest.json").read_text())
MODELS = [name for name, entry in MANIFEST["models"].items() if entry["closed_forms"] == "derived"]


def points(module, count=3, seed=8):
    rng = np.random.default_rng(seed)
    out = [list(module.NOMINAL.values())]
    for _ in range(count - 1):
        p = {}
        for name, (low, high) in module.RANGES.items():
            low = low if low > 0 else high * 1e-2
            p[name] = float(rng.uniform(low, high)) if name == "alpha" else float(np.exp(rng.uniform(np.log(low), np.log(high))))
        if "con" in p:
            p["con"], p["coff"] = max(p["con"], p["coff"]), min(p["con"], p["coff"])
        out.append([p[name] for name in module.PARAMETERS])
    return out


@pytest.mark.parametrize("name", MODELS)
def test_two_pi_s0_times_the_squared_h2_norm_is_the_mean_square_for_every_response(name):
    module = importlib.import_module(f"generated.{name}")
    for p in points(module):
        got = module.mean_square(*p, S0=0.7)
        for response in module.RESPONSES:
            sys = module.control_system(response, *p)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # python-control warns about a feed-through
                norm = control.norm(sys, 2)
            expected = 2 * np.pi * 0.7 * norm**2
            if np.isinf(expected):
                assert np.isinf(got[response]), (name, response)
            else:
                assert float(got[response]) == pytest.approx(expected, rel=1e-9), (name, response)


@pytest.mark.parametrize("name", MODELS)
def test_python_controls_frequency_response_is_the_generated_one(name):
    module = importlib.import_module(f"generated.{name}")
    p = points(module, 1)[0]
    omega = np.array([0.3, 4.0, 9.0, 55.0, 300.0])
    for response in module.RESPONSES:
        sys = module.control_system(response, *p)
        ours = module.frequency_response(response, omega, *p)
        theirs = np.array([complex(np.squeeze(sys(1j * w))) for w in omega])
        np.testing.assert_allclose(ours, theirs, rtol=1e-9)
        tf = module.control_system(response, *p, form="tf")
        assert isinstance(tf, control.TransferFunction)
        np.testing.assert_allclose(np.array([complex(np.squeeze(tf(1j * w))) for w in omega]), ours, rtol=1e-7)


def test_control_system_refuses_an_unknown_response_and_form():
    from generated import quarter_car as qc

    with pytest.raises(ValueError, match="unknown response"):
        qc.control_system("comfort", *qc.NOMINAL.values())
    with pytest.raises(ValueError, match="form must be"):
        qc.control_system("tire", *qc.NOMINAL.values(), form="zpk")
