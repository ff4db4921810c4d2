"""``python -m studies.figures``: build every figure into ``results/figures/``.

Each study module exposes ``figures() -> dict[str, callable]`` mapping a figure name
(``fig-3.5``, named after the thesis figure, or a new name for figures the thesis does
not have) to a function that takes the output path (a ``.png``), writes it and the
vector ``.pdf`` beside it in the print style of :mod:`studies.figure_style`, and
returns the Figure.
"""
from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "results" / "figures"

#: Study modules that contribute figures, in build order.
MODULES = ("studies.quarter_car", "studies.full_car", "studies.peaks", "studies.switching", "studies.switching_maps",
           "studies.inerter_layouts", "studies.policy_comparison", "studies.full_car_random_road")


def registry() -> dict[str, object]:
    """All figures of all study modules, name -> builder."""
    found: dict[str, object] = {}
    for name in MODULES:
        module = importlib.import_module(name)
        for fig, builder in module.figures().items():
            if fig in found:
                raise RuntimeError(f"figure {fig} defined twice")
            found[fig] = builder
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m studies.figures", description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help="only these figures (default: all)")
    parser.add_argument("--out", type=Path, default=OUT, help="output folder (default: results/figures/)")
    args = parser.parse_args(argv)
    figures = registry()
    unknown = sorted(set(args.names) - set(figures))
    if unknown:
        print(f"unknown figure(s) {unknown}; known: {sorted(figures)}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    for name in args.names or figures:
        t0 = time.perf_counter()
        figures[name](args.out / f"{name}.png")
        print(f"figures: {name}.pdf, {name}.png {time.perf_counter() - t0:.1f} s", flush=True)
    print(f"figures: {len(args.names or figures)} written to {args.out} in {time.perf_counter() - start:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
