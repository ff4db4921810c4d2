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
        assert f"({name}.png)" in index and f"`{name}.pdf`" in index
        assert (FIGURES / f"{name}.png").stat().st_size > 10_000, name
        assert (FIGURES / f"{name}.pdf").read_bytes()[:5] == b"%PDF-", name
    assert r"\includegraphics[width=\columnwidth]" in index  # how to put one in a paper


def test_index_captions_are_the_thesis_captions():
    assert report.caption("fig-4.9").startswith("Figure 4.9: Pitch Response of the Vehicle")
    assert report.caption("optimal-alpha-map").startswith("New:")


def test_latex_escaping_of_plain_text():
    assert report.tex("zeta_on 50% & #1") == r"zeta\_on 50\% \& \#1"


def test_math_in_captions_passes_through_and_the_text_around_it_is_escaped():
    assert report.tex_with_math(r"Hybrid with $\alpha = 0.5$ ; 50% & x_1") == r"Hybrid with $\alpha = 0.5$ ; 50\% \& x\_1"
    with pytest.raises(ValueError):
        report.tex_with_math("a lone $ sign")


@pytest.fixture(scope="module")
def source():
    """The report's LaTeX as ``make reproduce`` renders it from the stored records."""
    records = json.loads((ROOT / "results" / "reproduction.json").read_text())
    return records, report.render_report(records, list(registry()), FIGURES.resolve(), TEXT_SLIPS,
                                         PROVED_SYMBOLICALLY)


def _figure_blocks(tex):
    return re.findall(r"\\begin\{figure\}\[p\](.*?)\\end\{figure\}", tex, flags=re.DOTALL)


def test_report_captions_render_their_math(source):
    _, tex = source
    with_math = [b for b in _figure_blocks(tex) if "alpha" in b and "Hybrid with" in b]
    assert len(with_math) == 3  # Figs 5.5-5.7
    for block in with_math:
        assert r"Hybrid with $\alpha = 0.5$" in block
    assert r"\$\textbackslash{}alpha" not in tex and r"\$" not in "".join(_figure_blocks(tex))


def test_report_numbers_each_figure_once_with_the_thesis_number(source):
    _, tex = source
    blocks = _figure_blocks(tex)
    names = list(registry())
    assert len(blocks) == len(names)
    labels = report.figure_labels(names)
    for name, block in zip(names, blocks):
        number = re.search(r"\\renewcommand\{\\thefigure\}\{([^}]*)\}", block).group(1)
        assert number == labels[name]
        caption = re.search(r"\\caption\{(.*)\}\\label", block, flags=re.DOTALL).group(1)
        # LaTeX prints "Figure <number>:"; the caption must not say it again
        assert not re.match(r"\s*(Figure|Fig\.?|New)\b", caption), caption
        assert rf"\includegraphics{{{name}.pdf}}" in block  # the vector figure
    assert labels["fig-5.5"] == "5.5" and labels["optimal-alpha-map"].startswith("N")
    assert len(set(labels.values())) == len(labels)


def test_reproduction_table_has_a_unit_column(source):
    records, tex = source
    assert tex.count("& engine & unit & status") == tex.count(r"\begin{longtable}") > 0
    shown = [r for r in records if r["status"] != "not-checkable"]
    for r in shown:
        row = next(line for line in tex.splitlines() if line.startswith(rf"\textbf{{{report.breakable(r['id'])}}}"))
        assert row.endswith(rf"& {report.tex_unit(r['unit'])} & {r['status']} \\"), r["id"]
    units = {r["unit"] for r in shown}
    assert {"N s/m", "Hz", "rad/s", "1"} <= units
    assert report.tex_unit("N s/m") == "N s/m" and report.tex_unit("kg/s^4") == "kg/s$^{4}$"
    assert report.tex_unit("1") == "--"  # a pure number, said in the text above the table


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
    # the number LaTeX gave each figure is the thesis's (the .aux records it per label)
    aux = (tmp_path / "report.aux").read_text(errors="replace")
    assert r"\newlabel{fig:fig-5.5}{{5.5}" in aux and r"\newlabel{fig:fig-4.9}{{4.9}" in aux
