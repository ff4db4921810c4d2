"""A model of one's own goes through the same engine end to end: a file of data in,
a verified module and its LaTeX out; a typo or a formula that fails its check is an
error that names the file and the element (apart from tests/test_generated_fresh.py,
whose full derive then runs on the other test worker)."""
import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent


# --- a model of one's own ----------------------------------------------------------

ONE_BODY = """
from derive.vocabulary import Model, acceleration, damper, damping, deflection, mass, passive, point_mass, spring, stiffness

m = mass("m", 100.0, 1000.0, 300.0, "body mass")
k = stiffness("k", 1e4, 1e5, 3e4, "spring")
c = damping("c", 10.0, 5000.0, 800.0, "damper")
model = Model(
    name="one_body",
    title="A body on a spring and a damper over the road",
    bodies={"body": point_mass(m)},
    roads=["road"],
    elements=[spring(k, "body", "road"), damper(c, "body", "road", name="damper")],
    responses={"acceleration": acceleration("body"), "travel": deflection("body", "road")},
)
"""


def test_a_formula_that_fails_its_check_is_not_written_and_derive_says_which(tmp_path, monkeypatch, capsys):
    """make derive refuses to write anything when a check fails (here: a tolerance no
    float evaluator can meet), exits non-zero and names the formulas."""
    import derive.__main__ as main
    from derive import verify

    model = tmp_path / "one_body.py"
    model.write_text(ONE_BODY)
    out = tmp_path / "out"
    monkeypatch.setitem(verify.TOLERANCE, "lyapunov", 0.0)
    status = main.main([str(model), "--out", str(out), "--jobs", "1"])
    assert status == 1
    assert not out.exists() or not any(out.iterdir()), "nothing may be written"
    err = capsys.readouterr().err
    assert "verification FAILED" in err and "one_body.mean_square.travel: lyapunov" in err


def test_a_one_body_model_of_ones_own_derives_and_matches_the_textbook(tmp_path):
    """A body on k and c over a white-noise road velocity: the damper feeds the road
    velocity straight into the acceleration (c/m), whose mean square is therefore
    infinite; the travel x - r has H = -m s / (m s^2 + c s + k) and E = pi S0 m / c."""
    model = tmp_path / "one_body.py"
    model.write_text(ONE_BODY)
    out = tmp_path / "out"
    result = subprocess.run([sys.executable, "-m", "derive", str(model), "--out", str(out)], cwd=tmp_path,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert (out / "one_body.py").is_file() and (out / "latex" / "one_body_transfer.tex").is_file()
    manifest = json.loads((out / "manifest.json").read_text())
    assert "one_body" in manifest["models"]
    sys.path.insert(0, str(out))
    try:
        import importlib

        one_body = importlib.import_module("one_body")
        m, k, c = 300.0, 3e4, 800.0
        got = one_body.mean_square(m, k, c, S0=0.5)
        assert np.isinf(got["acceleration"]) and "acceleration" in one_body.INFINITE
        assert float(got["travel"]) == pytest.approx(np.pi * 0.5 * m / c, rel=1e-13)
    finally:
        sys.path.remove(str(out))
        sys.modules.pop("one_body", None)


def test_fewer_random_verification_points_write_the_same_files_and_a_negative_count_is_refused(tmp_path):
    """``--random-points`` changes what is checked, not what is written: the module, its
    LaTeX and the manifest are byte for byte those of the default count."""
    model = tmp_path / "one_body.py"
    model.write_text(ONE_BODY)
    written = {}
    for count in ("0", "8"):
        out = tmp_path / f"out{count}"
        result = subprocess.run([sys.executable, "-m", "derive", str(model), "--out", str(out), "--random-points", count],
                                cwd=tmp_path, capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
        written[count] = {str(p.relative_to(out)): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    assert written["0"] == written["8"] and "one_body.py" in written["0"]
    refused = subprocess.run([sys.executable, "-m", "derive", str(model), "--out", str(tmp_path / "x"), "--random-points", "-1"],
                             cwd=tmp_path, capture_output=True, text=True)
    assert refused.returncode == 2 and "--random-points must be 0 or more" in refused.stderr


@pytest.mark.slow
def test_adding_a_tire_damper_to_a_copy_of_the_quarter_car_file_gives_a_working_module(tmp_path):
    """The issue's acceptance test, as a user would do it: copy models/quarter_car.py,
    add one parameter and one element, run python -m derive.  Nothing in derive/ or
    templates/ changes."""
    text = (ROOT / "models" / "quarter_car.py").read_text()
    text = text.replace('alpha = fraction("alpha"', 'ct = damping("ct", 0.0, 1000.0, 150.0, "tire damping")\nalpha = fraction("alpha"', 1)
    text = text.replace('        spring(ku, UNSPRUNG, ROAD, name="tire spring"),\n',
                        '        spring(ku, UNSPRUNG, ROAD, name="tire spring"),\n        damper(ct, UNSPRUNG, ROAD, name="tire damper"),\n', 1)
    text = text.replace("    parameters=[ms, mu, ks, ku, coff, con, alpha],", "    parameters=[ms, mu, ks, ku, coff, con, alpha, ct],", 1)
    text = text.replace('name="quarter_car",', 'name="my_car",', 1)
    text = text.replace("from derive.vocabulary import (", "from derive.vocabulary import damper\nfrom derive.vocabulary import (", 1)
    # a car of one's own: no reparametrisation, no peaks module, no printed references
    text = text.replace("    reparametrisations=[DIMENSIONLESS],\n", "", 1)
    text = text.replace('        "peaks": PEAKS,\n', "", 1)
    # and the one design of DESIGN.md's tire-damper example (the thesis car's combined,
    # ISO and alpha designs are derived and verified for the shipped models; with a tire
    # damper they would make this one test a tenth of the suite's time)
    start, end = text.index("    design={\n"), text.index("    points=configuration_points(),")
    text = text[:start] + '    design={"cs": passive(coff, con, indices=tuple(RESPONSES))},\n' + text[end:]
    model = tmp_path / "my_car.py"
    model.write_text(text)
    out = tmp_path / "out"
    result = subprocess.run([sys.executable, "-m", "derive", str(model), "--out", str(out)], cwd=tmp_path,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr + result.stdout
    sys.path.insert(0, str(out))
    try:
        import importlib

        my_car = importlib.import_module("my_car")
        from generated import quarter_car_tire_damping as shipped

        car = (240.0, 36.0, 16000.0, 160000.0, 196.0, 2156.0, 0.5, 150.0)
        mine, theirs = my_car.mean_square(*car), shipped.mean_square(*car)
        for name in theirs:
            assert float(mine[name]) == pytest.approx(float(theirs[name]), rel=1e-13), name
        assert np.isinf(mine["unsprung_acceleration"]) and np.isfinite(mine["weighted_acceleration"])
        assert "unsprung_acceleration" in my_car.INFINITE
        best, shipped_best = my_car.optimal_cs(*car[:4], car[7]), shipped.optimal_passive_damping(*car[:4], car[7])
        for name in shipped_best:
            assert float(best[name]) == pytest.approx(float(shipped_best[name]), rel=1e-12), name
    finally:
        sys.path.remove(str(out))
        sys.modules.pop("my_car", None)
    # a second run finds nothing to do
    again = subprocess.run([sys.executable, "-m", "derive", str(model), "--out", str(out)], cwd=tmp_path,
                           capture_output=True, text=True)
    assert again.returncode == 0 and "my_car: unchanged, kept" in again.stdout


# --- a typo fails loudly -------------------------------------------------------------

BAD = {
    "an unknown element kind": ("elements=[spring(k, 'body', 'road'), ('damper', c, 'body', 'road')]", "unknown kind"),
    "a point that does not exist": ("elements=[spring(k, 'body', 'raod'), damper(c, 'body', 'road')]", "'raod', which is not a point"),
    "an undeclared symbol": ("elements=[spring(k, 'body', 'road'), damper(c * sympy.Symbol('z'), 'body', 'road')]",
                             "not declared parameters"),
    "a parameter not in the list": ("elements=[spring(k, 'body', 'road'), damper(c, 'body', 'road')], parameters=[m, k]",
                                    "used but not listed"),
    "an unknown response kind": ("elements=[spring(k, 'body', 'road'), damper(c, 'body', 'road')], "
                                 "responses={'a': 'acceleration'}", "unknown kind"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_typo_in_a_model_file_is_an_error_naming_the_file_and_the_element(tmp_path, case):
    from derive import loader, vocabulary

    replacement, message = BAD[case]
    text = textwrap.dedent(ONE_BODY).replace(
        'elements=[spring(k, "body", "road"), damper(c, "body", "road", name="damper")],', replacement + ",")
    if "responses=" in replacement:
        text = text.replace('    responses={"acceleration": acceleration("body"), "travel": deflection("body", "road")},\n', "")
    text = "import sympy\n" + text
    path = tmp_path / "typo.py"
    path.write_text(text)
    with pytest.raises(vocabulary.ModelError, match=message) as info:
        loader.load(path)
    assert str(path) in str(info.value)


def test_a_parameter_no_response_depends_on_is_an_error(tmp_path):
    from derive import indices, loader, vocabulary

    text = ONE_BODY.replace('c = damping("c", 10.0, 5000.0, 800.0, "damper")',
                            'c = damping("c", 10.0, 5000.0, 800.0, "damper")\nunused = mass("unused", 1.0, 2.0)')
    text = text.replace('bodies={"body": point_mass(m)},', 'bodies={"body": point_mass(m)}, parameters=[m, k, c, unused],')
    path = tmp_path / "unused.py"
    path.write_text(text)
    with pytest.raises(vocabulary.ModelError, match=r"\['unused'\] are declared but no response depends on them"):
        indices.derive(loader.load(path))


def test_the_readme_model_of_ones_own_derives_and_matches_a_hand_written_state_space(tmp_path):
    """The model file the README shows, pasted as it is: a damper in series with a
    spring.  Against a 5-state model written here by hand (the series element's
    spring deflection as the fifth state) and SciPy's Lyapunov solver."""
    import re

    import scipy.linalg

    block = re.search(r"```python\n# my_car.py\n(.*?)```", (ROOT / "README.md").read_text(), re.S).group(1)
    (tmp_path / "my_car.py").write_text(block)
    out = tmp_path / "mine"
    result = subprocess.run([sys.executable, "-m", "derive", "my_car.py", "--out", str(out)], cwd=tmp_path,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    sys.path.insert(0, str(out))
    try:
        import importlib

        my_car = importlib.import_module("my_car")
        ms, mu, ks, ku, cs, kd = 240.0, 36.0, 16000.0, 160000.0, 980.0, 1e5
        got = my_car.mean_square(ms, mu, ks, ku, cs, kd, S0=2.0)
    finally:
        sys.path.remove(str(out))
        sys.modules.pop("my_car", None)
    # x = (xs - xu, xu - xr, vs, vu, e): e the mount spring's deflection, its force kd e
    # = cs (v_node - vu) with v_node = vs - e'; so e' = vs - vu - kd e / cs
    A = np.array([
        [0, 0, 1, -1, 0],
        [0, 0, 0, 1, 0],
        [-ks / ms, 0, 0, 0, -kd / ms],
        [ks / mu, -ku / mu, 0, 0, kd / mu],
        [0, 0, 1, -1, -kd / cs],
    ])
    B = np.array([[0.0], [-1.0], [0.0], [0.0], [0.0]])
    P = scipy.linalg.solve_continuous_lyapunov(A, -B @ B.T)
    acceleration = A[2:3]
    tire = np.array([[0.0, 1.0, 0.0, 0.0, 0.0]])
    for name, row in (("acceleration", acceleration), ("tire", tire)):
        assert float(got[name]) == pytest.approx(2 * np.pi * 2.0 * (row @ P @ row.T)[0, 0], rel=1e-9), name
