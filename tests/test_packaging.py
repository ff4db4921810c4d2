"""The package as a user installs it: a wheel in a fresh venv, used from outside the repo.

One module-scoped venv: first the lean install (NumPy alone) runs the README tour and
is shown to lack the engine; then the ``[derive]`` extra is added and ``python -m
derive`` derives a model of one's own from the installed package.
"""
from __future__ import annotations

import doctest
import re
import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent


def run(*cmd, cwd, check=True):
    result = subprocess.run([str(c) for c in cmd], cwd=cwd, capture_output=True, text=True, timeout=900)
    if check and result.returncode != 0:
        raise AssertionError(f"{cmd} failed ({result.returncode}):\n{result.stdout}\n{result.stderr}")
    return result


def tour_blocks(exclude: tuple[str, ...]) -> str:
    """The README's ``python`` blocks with doctest prompts, minus those naming `exclude`."""
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    kept = [b for b in blocks if ">>>" in b and not any(word in b for word in exclude)]
    assert len(kept) >= 5, "the README tour has lost its examples"
    return "\n".join(kept)


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    base = tmp_path_factory.mktemp("install")
    wheels = base / "wheels"
    built = run(sys.executable, "-m", "pip", "wheel", "--verbose", "--no-deps", "-w", wheels, ROOT, cwd=base)
    (wheel,) = wheels.glob("semiactive_h2-*.whl")
    run(sys.executable, "-m", "venv", base / "venv", cwd=base)
    python = base / "venv" / "bin" / "python"
    installed = run(python, "-m", "pip", "install", wheel, cwd=base)
    return {"python": python, "wheel": wheel, "work": base,
            "logs": built.stdout + built.stderr + installed.stdout + installed.stderr}


#: notes about this machine, not about the project: pip's on the package-index
#: configuration, setuptools's where PYTHONDONTWRITEBYTECODE is set
MACHINE_NOTE = re.compile(r"WARNING: Location '.*' is ignored|warning: \w+: byte-compiling is disabled")


def test_wheel_carries_templates_models_and_latex_but_not_benchmarks(venv):
    names = zipfile.ZipFile(venv["wheel"]).namelist()
    assert "derive/templates/model.py.j2" in names
    assert "derive/models/quarter_car.py" in names
    assert any(n.startswith("derive/models/printed/") and n.endswith(".txt") for n in names)
    assert "generated/manifest.json" in names and "generated/latex/document.tex" in names
    assert "LICENSE" in " ".join(names)
    assert not any(n.startswith("benchmarks/") or n.startswith("tests/") for n in names)


def test_lean_install_brings_numpy_alone_and_building_and_installing_warn_of_nothing(venv):
    listed = run(venv["python"], "-m", "pip", "list", "--format=freeze", cwd=venv["work"]).stdout
    names = {line.split("==")[0].lower() for line in listed.split()}
    assert names - {"pip", "setuptools", "wheel"} == {"numpy", "semiactive-h2"}
    warnings = [line for line in venv["logs"].splitlines()
                if "warning" in line.lower() and not MACHINE_NOTE.search(line)]
    assert not warnings, warnings


def test_readme_tour_runs_from_outside_the_repo(venv):
    outside = venv["work"] / "elsewhere"
    outside.mkdir(exist_ok=True)
    # python-control, SciPy and the studies are extras: the tour's NumPy-only part runs here
    (outside / "tour.txt").write_text(tour_blocks(exclude=("import control", "import scipy", "studies")))
    script = textwrap.dedent("""
        import doctest, sys, generated
        assert "site-packages" in generated.__file__, generated.__file__
        failed, tried = doctest.testfile("tour.txt", module_relative=False,
                                         optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
        print(tried, "examples")
        sys.exit(1 if failed or not tried else 0)
    """)
    result = run(venv["python"], "-c", script, cwd=outside, check=False)
    assert result.returncode == 0, result.stdout + result.stderr


def test_lean_install_says_which_extra_the_engine_needs(venv):
    result = run(venv["python"], "-m", "derive", "--list", cwd=venv["work"], check=False)
    assert result.returncode != 0
    assert "semiactive-h2[derive]" in result.stderr


def test_derive_extra_derives_a_model_of_ones_own_outside_site_packages(venv):
    wheel, python, work = venv["wheel"], venv["python"], venv["work"]
    # the extra's packages (SymPy, SciPy) unbytecompiled: ours were compiled, warning-free,
    # by the lean install, and compiling SymPy is most of pip's time
    run(python, "-m", "pip", "install", "--quiet", "--no-compile", f"{wheel}[derive]", cwd=work)
    listed = run(python, "-m", "derive", "--list", cwd=work).stdout.split()
    assert any(p.endswith("quarter_car.py") and "site-packages" in p for p in listed), listed
    refused = run(python, "-m", "derive", cwd=work, check=False)
    assert refused.returncode == 2 and "--out" in refused.stderr
    readme = (ROOT / "README.md").read_text()
    (model,) = re.findall(r"```python\n# my_car.py\n(.*?)```", readme, flags=re.S)
    (work / "my_car.py").write_text(model)
    run(python, "-m", "derive", "my_car.py", "--out", "mine", cwd=work)
    check = textwrap.dedent("""
        import numpy as np, scipy.linalg as la, sys
        sys.path.insert(0, "mine")
        import my_car
        ms, mu, ks, ku, cs, kd = 240.0, 36.0, 16000.0, 160000.0, 980.0, 1e5
        value = my_car.mean_square(ms, mu, ks, ku, cs, kd)["acceleration"]
        # independent: states x_s - x_u, x_u - x_r, v_s, v_u, damper-mount stretch y
        # (the damper force cs (v_s - v_u - y') equals kd y)
        A = np.array([[0, 0, 1, -1, 0], [0, 0, 0, 1, 0],
                      [-ks / ms, 0, 0, 0, -kd / ms], [ks / mu, -ku / mu, 0, 0, kd / mu],
                      [0, 0, 1, -1, -kd / cs]])
        B = np.array([[0], [-1], [0], [0], [0]])
        C = A[2:3]
        X = la.solve_continuous_lyapunov(A, -2 * np.pi * B @ B.T)
        reference = (C @ X @ C.T).item()
        print(value, reference)
        sys.exit(0 if abs(value / reference - 1) < 1e-9 else 1)
    """)
    result = run(python, "-c", check, cwd=work, check=False)
    assert result.returncode == 0, result.stdout + result.stderr
    assert not list(Path(python).parent.parent.glob("lib/*/site-packages/generated/my_car.py"))


def test_studies_import_without_matplotlib_and_ask_for_it_to_plot(venv):
    # the studies need SciPy, which the [derive] extra brings; matplotlib stays out
    run(venv["python"], "-m", "pip", "install", "--quiet", "--no-compile", f"{venv['wheel']}[derive]", cwd=venv["work"])
    script = textwrap.dedent("""
        import importlib.util
        assert importlib.util.find_spec("matplotlib") is None
        import studies.full_car, studies.quarter_car, studies.switching, studies.figure_style
        try:
            studies.figure_style.figure()
        except ImportError as exc:
            assert "semiactive-h2[studies]" in str(exc), exc
        else:
            raise AssertionError("a figure without matplotlib")
    """)
    result = run(venv["python"], "-c", script, cwd=venv["work"], check=False)
    assert result.returncode == 0, result.stdout + result.stderr
