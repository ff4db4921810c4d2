"""One model from its file to verified text: derive, render, verify.

:func:`build` runs in a worker process of ``python -m derive`` and returns only
plain data (file texts, manifest entries, timings), so models build in parallel.
Nothing is written here.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import sympy as sp

from . import artifacts, codegen, documents, indices, loader, peak_artifacts, verify
from . import vocabulary as V


@dataclass
class Built:
    """What one model contributes to ``generated/``."""

    name: str
    file: str
    input_hash: str
    files: dict  # relative path -> text
    formulas: list  # manifest entries
    entry: dict  # the model's manifest entry
    sections: list  # (title, latex file stem)
    failures: list = field(default_factory=list)
    timings: dict = field(default_factory=dict)
    summary: str = ""


def _entry(model: V.Model, der, module_art, files: dict) -> dict:
    names = artifacts.latex_names(model, [a for r in model.reparametrisations for a in r.arguments])
    if der.transfer is not None:
        from . import optimize

        for design in optimize.designs(der).values():
            names[design.variable] = design.latex
            if design.combined:
                names[optimize.beta] = r"\beta"
    return {
        "file": artifacts._relative(model.file),
        "title": model.title,
        "input_hash": "",
        "outputs": {path: codegen.text_hash(text) for path, text in sorted(files.items())},
        "parameters": [p.name for p in model.parameters],
        "responses": list(model.responses),
        "infinite": {name: info.reason for name, info in der.infinite.items()},
        "latex_symbols": {tex: str(sym) for sym, tex in names.items()},
        "evaluators": module_art.info.get("kernels", {}),
        **({"modal_guard": module_art.info["modal_guard"]} if "modal_guard" in module_art.info else {}),
        "closed_forms": der.why_no_closed_forms or "derived",
    }


#: Random verification points per model, beside its nominal and named points.
RANDOM_POINTS = 8


def build(path: str, n_random: int = RANDOM_POINTS) -> Built:
    """Derive, render and verify the model of ``path`` (the numeric checks at its nominal
    and named points and ``n_random`` random ones)."""
    timings = {}
    t0 = time.perf_counter()
    model = loader.load(path)
    digest = loader.input_hash(model)
    der = indices.derive(model)
    timings["derive"] = time.perf_counter() - t0
    t1 = time.perf_counter()
    if der.transfer is None:
        from . import state_space_artifacts

        module_art = state_space_artifacts.module(der)
        latex = state_space_artifacts.latex(der)
    else:
        module_art = artifacts.model_module(der)
        module = verify.load(module_art.text, f"generated.{model.name}")
        latex = documents.model_latex(der, module)
    timings["render"] = time.perf_counter() - t1
    t2 = time.perf_counter()
    module = verify.load(module_art.text, f"generated.{model.name}")
    if der.transfer is None:
        from . import state_space_artifacts

        errors, tolerances = state_space_artifacts.check(module, der), {}
    else:
        errors, tolerances = verify.check_model(module, der, n_random=n_random)
    timings["verify"] = time.perf_counter() - t2
    if der.transfer is not None and peak_artifacts.spec(der):
        t3 = time.perf_counter()
        peak_art = peak_artifacts.module(der)
        peak_module = verify.load(peak_art.text, f"generated.{peak_art.path[:-3]}")
        peak_errors = peak_artifacts.check(peak_module, der)
        errors.update(peak_errors)
        latex.append((f"{model.name.replace('_', ' ')}: peak transmissibility, mixed H2 and H-infinity damping",
                      peak_artifacts.latex(der, peak_module)))
        module_art.formulas += peak_art.formulas
        extra_files = {peak_art.path: peak_art.text}
        timings["peaks"] = time.perf_counter() - t3
    else:
        extra_files = {}
    bad = verify.failures(errors, tolerances)
    missing = [f.name for f in module_art.formulas if f.name not in errors]
    bad += [f"{name}: no numeric check ran" for name in missing]
    files = {module_art.path: module_art.text, **extra_files}
    files.update({art.path: art.text for _, art in latex})
    formulas = [
        {
            "name": f.name,
            "source": f.source,
            "hash": codegen.expression_hash(f.expr),
            "relative_error_below": verify.limits(f.name, errors.get(f.name, {}), tolerances),
            "max_relative_error": verify.measured(errors.get(f.name, {})),
            "sympy": sp.__version__,
        }
        for f in module_art.formulas
    ]
    entry = _entry(model, der, module_art, files)
    entry["input_hash"] = digest
    entry["formulas"] = [f["name"] for f in formulas]
    sections = [(title, art.path.split("/")[-1][:-4]) for title, art in latex]
    worst = max((v for checks in errors.values() for k, v in checks.items() if k in ("lyapunov",)), default=0.0)
    summary = f"{len(module_art.formulas)} formulas, worst Lyapunov error {worst:.2g}"
    return Built(model.name, entry["file"], digest, files, formulas, entry, sections, bad, timings, summary)
