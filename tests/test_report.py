"""make reproduce's figure index and report: complete, consistent, and it compiles."""
import json
import os
import re
import shutil
from pathlib import Path

import pytest

from studies import report
from studies.figures import registry
from studies.reproduction import PROVED_SYMBOLICALLY, TEXT_SLIPS

ROOT = Path(__file__).resolve().parent.parent
FIGURES = ROOT / "results" / "figures"


def test_at_least_30_thesis_figures_are_regenerated():
    thesis = [n for n in registry() if re.fullmatch(r"fig-\d+\.\d+", n)]
    assert len(thesis) >= 30


def test_every_figure_has_a_caption_and_the_index_lists_exactly_the_registry():
    names = list(registry())
    index = (FIGURES / "README.md").read_text()
    assert index == report.figure_index(names), "results/figures/README.md is stale: run `make reproduce`"
    for name in names:
        assert f"({name}.png)" in index
        assert (FIGURES / f"{name}.png").stat().st_size > 10_000, name


def test_index_captions_are_the_thesis_captions():
    assert report.caption("fig-4.9").startswith("Figure 4.9: Pitch Response of the Vehicle")
    assert report.caption("optimal-alpha-map").startswith("New:")


def test_latex_escaping_of_plain_text():
    assert report.tex("zeta_on 50% & #1") == r"zeta\_on 50\% \& \#1"


@pytest.mark.slow
def test_report_compiles_without_latex_errors(tmp_path):
    if shutil.which("pdflatex") is None:
        if os.environ.get("REQUIRE_TEX"):
            pytest.fail("REQUIRE_TEX is set (CI) but pdflatex is not installed")
        pytest.skip("no TeX engine on this machine (CI installs one and sets REQUIRE_TEX)")
    records = json.loads((ROOT / "results" / "reproduction.json").read_text())
    source = report.render_report(records, list(registry()), FIGURES.resolve(), TEXT_SLIPS, PROVED_SYMBOLICALLY)
    for r in records:  # every record shows its claim and location
        assert report.tex(r["location"]) in source and report.tex(r["claim"]) in source, r["id"]
    # the section 6.2 comparison, from the stored maps, answers in words and numbers
    from studies import switching_maps

    assert r"\section{Real dampers against the linear model}" in source
    assert report.tex(switching_maps.summary(switching_maps.load()).splitlines()[0]) in source
    pdf = report.build_pdf(source, tmp_path)
    assert pdf.stat().st_size > 100_000
    log = (tmp_path / "report.log").read_text(errors="replace")
    assert "LaTeX Error" not in log and "Missing character" not in log
    assert "LaTeX Warning: Reference" not in log
