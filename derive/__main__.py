"""``python -m derive``: regenerate ``generated/`` from the force balances.

Stages (each printed with its wall time): derive the symbolic model and closed
forms, render every artifact through ``templates/``, verify every emitted formula
numerically, then write.  Nothing is written if any formula fails its check; the
exit status is then 1 and the failing formulas are listed.
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import mpmath
import sympy as sp

from . import artifacts, codegen, full_car, indices, optimize, verify

ROOT = Path(__file__).resolve().parent.parent


class Stages:
    """Print each stage with its duration, so a slow step is visible."""

    def __init__(self, stream=sys.stdout):
        self.stream = stream
        self.start = time.perf_counter()

    def __call__(self, label: str):
        stages = self

        class _Stage:
            def __enter__(self):
                self.t0 = time.perf_counter()
                print(f"derive: {label} ...", end="", flush=True, file=stages.stream)

            def __exit__(self, *exc):
                if exc[0] is None:
                    print(f" {time.perf_counter() - self.t0:.1f} s", file=stages.stream)
                return False

        return _Stage()

    def total(self) -> float:
        return time.perf_counter() - self.start


def build(stages: Stages) -> tuple[list[artifacts.Artifact], dict]:
    """Derive, render and verify; returns the artifacts and the manifest."""
    with stages("quarter car: force balances, state space, transfer functions, mean squares"):
        derivation = indices.quarter_car()
    with stages("optima: passive Table 5.2, weighted 5.3.2, alpha stationarity 5.4.2"):
        optimize.passive_optima()
        optimize.weighted_passive_optima()
        for name in optimize.ALPHA_INDICES:
            optimize.alpha_stationarity(name)
    with stages("full car: element forces, 15-state model, elimination (4.1) to A, L"):
        full_car.state_matrices()
        full_car.output_maps()
    with stages("render evaluators and LaTeX"):
        h2_module = artifacts.h2_module()
        qc_module = artifacts.quarter_car_module(derivation)
        fc_module = artifacts.full_car_module()
        peaks_module, peaks_latex = artifacts.peaks_artifacts()
        latex = [
            artifacts.h2_latex(),
            artifacts.transfer_latex(derivation.transfer),
            artifacts.mean_square_latex(derivation.transfer),
            artifacts.passive_latex(derivation),
            artifacts.unit_car_latex(),
            artifacts.full_car_latex(),
            peaks_latex,
        ]
        qc_trial = verify.load(qc_module.text, "generated.quarter_car")
        section_5_4_2 = qc_trial.optimal_alpha(*verify.SECTION_5_4_2)
        latex.append(artifacts.optima_latex({k: float(v) for k, v in section_5_4_2.items()}))
        sections = [
            ("H2 integrals of rational spectra", "h2_integrals"),
            ("Quarter-car transfer functions", "quarter_car_transfer"),
            ("Semiactive mean-square responses", "quarter_car_mean_square"),
            ("Passive mean-square responses", "quarter_car_passive"),
            ("Dimensionless forms", "quarter_car_dimensionless"),
            ("Optimal damping", "quarter_car_optima"),
            ("Peak transmissibility and mixed H2/H-infinity damping", "quarter_car_mixed_optima"),
            ("Full-car state matrices", "full_car_matrices"),
        ]
        document = artifacts.document_latex(sections)
        init = artifacts.Artifact(
            "__init__.py",
            codegen.render(
                "generated_init.py.j2",
                modules=[
                    ("h2", "closed forms of the integral of |N(jw)/D(jw)|^2, degrees 1-4"),
                    ("quarter_car", "transfer functions, mean squares and dimensionless rms of the quarter car"),
                    ("full_car", "state matrices A, L and output rows of the 7-DOF full car (chapter 4)"),
                    ("peaks", "peak transmissibility and the mixed H2/H-infinity passive damping (section 6.2)"),
                ],
            ),
        )
    with stages("verify against mpmath Lyapunov solves and quadrature"):
        errors = verify.check_h2(verify.load(h2_module.text, "generated.h2"))
        errors.update(verify.check_quarter_car(verify.load(qc_module.text, "generated.quarter_car"), derivation))
        errors.update(verify.check_full_car(verify.load(fc_module.text, "generated.full_car")))
        errors.update(verify.check_optima(verify.load(qc_module.text, "generated.quarter_car"), derivation))
        errors.update(verify.verify_peaks(verify.load(peaks_module.text, "generated.peaks")))
        staged = verify.mean_square_errors(verify.load(qc_module.text, "staged").mean_square, derivation)
        expanded = verify.mean_square_errors(
            verify.load(artifacts.expanded_module(derivation), "expanded").mean_square, derivation
        )
    bad = verify.failures(errors)
    # The staged form is emitted because it is cheaper and at least as accurate.
    worst_staged, worst_expanded = max(staged.values()), max(expanded.values())
    if qc_module.ops["staged"] > qc_module.ops["expanded"] or worst_staged > max(worst_expanded, 1e-15):
        bad.append(
            f"quarter_car.mean_square: the staged form ({qc_module.ops['staged']} operations, error "
            f"{worst_staged:.2g}) is not better than the expanded one ({qc_module.ops['expanded']}, "
            f"{worst_expanded:.2g}); the template emits only the staged form"
        )
    formulas = h2_module.formulas + qc_module.formulas + fc_module.formulas + peaks_module.formulas
    missing = [f.name for f in formulas if f.name not in errors]
    if missing:
        bad += [f"{name}: no numeric check ran" for name in missing]
    if bad:
        raise VerificationError(bad)
    manifest = {
        "generator": "make derive (python -m derive)",
        "sympy": sp.__version__,
        "mpmath": mpmath.__version__,
        "tolerances": verify.TOLERANCE,
        "latex_symbols": {
            **{tex: str(sym) for sym, tex in codegen.LATEX_NAMES.items()},
            **artifacts.full_car_latex_names_by_tex(),
        },
        "evaluators": {
            "quarter_car.mean_square": {
                "form": "staged",
                "operations": qc_module.ops,
                "max_relative_error": {
                    "staged": float(f"{worst_staged:.2g}"),
                    "expanded": float(f"{worst_expanded:.2g}"),
                },
                "why": "transfer-function coefficients, then the generic I_4: fewer operations "
                "than the expanded closed forms and at least as accurate",
            }
        },
        "formulas": [
            {
                "name": f.name,
                "source": f.source,
                "hash": codegen.expression_hash(f.expr),
                "max_relative_error": {k: float(f"{v:.2g}") for k, v in sorted(errors[f.name].items())},
                "sympy": sp.__version__,
            }
            for f in formulas
        ],
    }
    return [init, h2_module, qc_module, fc_module, peaks_module, *latex, document], manifest


class VerificationError(RuntimeError):
    def __init__(self, failures: list[str]):
        super().__init__("\n".join(failures))
        self.failures = failures


def write(out: Path, files: list[artifacts.Artifact], manifest: dict) -> None:
    for art in files:
        path = out / art.path
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(art.text)
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2, sort_keys=False) + "\n")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m derive", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "generated", help="output folder (default: generated/)")
    args = parser.parse_args(argv)
    stages = Stages()
    try:
        files, manifest = build(stages)
    except VerificationError as exc:
        print("\nderive: verification FAILED, nothing written:", file=sys.stderr)
        for line in exc.failures:
            print(f"  {line}", file=sys.stderr)
        return 1
    with stages(f"write {len(files) + 1} files to {args.out}"):
        write(args.out, files, manifest)
    print(f"derive: done in {stages.total():.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
