"""The figures are print-ready: vector PDF and 300 dpi PNG, a journal column wide (the text
width at most), no text below 7 pt at that size, curves told apart without colour, and
shares in [0, 1] on a colormap whose lightness orders them."""
import re
import struct
from pathlib import Path

import matplotlib.colors
import matplotlib.text
import numpy as np
import pytest

from studies import figure_style
from studies.figures import registry

ROOT = Path(__file__).resolve().parent.parent

#: Small figures of each kind: several panels with several curves, one panel, a map of alpha.
SAMPLES = ("fig-2.12", "fig-5.8", "optimal-alpha-map")


@pytest.fixture(scope="module")
def drawn(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures")
    builders = registry()
    return {name: (builders[name](out / f"{name}.png"), out / name) for name in SAMPLES}


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def srgb_lightness(rgb):
    """CIE L* of sRGB colours (rows of r, g, b in [0, 1])."""
    linear = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    y = linear @ np.array([0.2126, 0.7152, 0.0722])
    return np.where(y > (6 / 29) ** 3, 116 * np.cbrt(y) - 16, y * (29 / 3) ** 3)


@pytest.mark.parametrize("name", SAMPLES)
def test_figure_is_written_as_vector_pdf_and_300_dpi_png(drawn, name):
    fig, stem = drawn[name]
    pdf, png = stem.with_name(f"{name}.pdf"), stem.with_name(f"{name}.png")
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 5_000
    width, height = fig.get_size_inches()
    assert png_size(png) == (round(300 * width), round(300 * height))


@pytest.mark.parametrize("name", SAMPLES)
def test_figure_fits_a_column_or_at_most_the_text_width(drawn, name):
    fig, _ = drawn[name]
    width, height = fig.get_size_inches()
    panels = len([ax for ax in fig.axes if ax.get_label() != "<colorbar>"])
    assert width == (figure_style.COLUMN_WIDTH if panels == 1 else figure_style.TEXT_WIDTH) and height <= 9.0


@pytest.mark.parametrize("name", SAMPLES)
def test_no_text_is_smaller_than_7_pt_at_the_printed_size(drawn, name):
    fig, _ = drawn[name]  # drawn by the save, so the tick labels exist
    texts = [t for t in fig.findobj(matplotlib.text.Text) if t.get_visible() and t.get_text().strip()]
    assert len(texts) > 20  # titles, labels, tick labels, legend entries
    small = {t.get_text(): t.get_fontsize() for t in texts if t.get_fontsize() < 7.0}
    assert not small


@pytest.mark.parametrize("name", ("fig-2.12", "fig-5.8"))
def test_curves_of_one_axes_differ_in_line_style_or_marker(drawn, name):
    fig, _ = drawn[name]
    checked = 0
    for ax in fig.axes:
        curves = [line for line in ax.get_lines() if not line.get_label().startswith("_")]
        if len(curves) < 2:
            continue
        looks = [(line.get_linestyle(), str(line.get_marker())) for line in curves]
        assert len(set(looks)) == len(curves), [line.get_label() for line in curves]
        checked += 1
    assert checked >= 1


def test_alpha_map_uses_a_colormap_whose_lightness_rises_monotonically(drawn):
    fig, _ = drawn["optimal-alpha-map"]
    filled = [c for ax in fig.axes for c in ax.collections if getattr(c, "filled", False)]
    assert len(filled) == 3
    for contours in filled:
        assert contours.norm.vmin == 0.0 and contours.norm.vmax == 1.0  # alpha's whole range
        lightness = srgb_lightness(contours.cmap(np.linspace(0.0, 1.0, 64))[:, :3])
        assert np.all(np.diff(lightness) > 0), contours.cmap.name
    # the check tells a diverging map apart: coolwarm is light in the middle
    diverging = srgb_lightness(matplotlib.colormaps["coolwarm"](np.linspace(0.0, 1.0, 64))[:, :3])
    assert not np.all(np.diff(diverging) > 0)


def test_curve_styles_differ_in_line_style_and_marker_for_every_count():
    for n in range(2, len(figure_style.LINESTYLES) + 1):
        styles = figure_style.curve_styles(n)
        assert len({str(s["linestyle"]) for s in styles}) == n and len({s["marker"] for s in styles}) == n


def test_a_figure_wider_than_the_text_is_refused():
    with pytest.raises(ValueError, match="text width"):
        figure_style.figure(1, 3, width=figure_style.TEXT_WIDTH + 0.1)


def test_no_study_imports_matplotlib_except_through_figure_style():
    for path in sorted((ROOT / "studies").glob("*.py")):
        if path.name == "figure_style.py":
            continue
        hits = re.findall(r"^\s*(?:import|from)\s+matplotlib\b.*$", path.read_text(), flags=re.MULTILINE)
        assert not hits, (path.name, hits)
        assert "pyplot" not in path.read_text(), path.name


def test_within_formats_png_a_figure_is_written_without_its_pdf_and_bad_formats_are_refused(tmp_path):
    with figure_style.formats("png"):
        registry()["fig-2.12"](tmp_path / "fig-2.12.png")
    assert (tmp_path / "fig-2.12.png").is_file() and not (tmp_path / "fig-2.12.pdf").exists()
    registry()["fig-2.12"](tmp_path / "again.png")  # outside the block both again
    assert (tmp_path / "again.pdf").is_file() and (tmp_path / "again.png").is_file()
    with pytest.raises(ValueError, match="figure formats"):
        with figure_style.formats("svg"):
            pass
