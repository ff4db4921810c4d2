"""Figures for print: the one place the studies get matplotlib from.

The studies compute without matplotlib (it comes with the ``[studies]`` extra); only
drawing needs it, and asks for it by name.  Every figure is drawn here to one print
style: :data:`COLUMN_WIDTH` wide (:data:`TEXT_WIDTH` when several panels sit side by
side), text of at least :data:`MIN_FONT_SIZE` pt at that printed size, curves told apart
by line style and marker as well as colour (:func:`curve_styles`), magnitudes and
shares on the sequential colormap :data:`SEQUENTIAL`, and written by :func:`save` as
vector PDF plus a :data:`PNG_DPI` PNG.

A builder draws inside :func:`printed` (or is wrapped by :func:`builders`), because
matplotlib reads its defaults when an artist is made, not when it is saved.
"""
from __future__ import annotations

import contextlib
import contextvars
import functools
import math
from pathlib import Path

#: Width of one journal column (in): the size of a figure with one panel.
COLUMN_WIDTH = 3.5
#: Full text width (in), for figures whose panels need to sit side by side.
TEXT_WIDTH = 7.2
#: Smallest text at the printed size (pt).
MIN_FONT_SIZE = 7.0
#: Resolution of the PNG copy (dots per inch at the printed size).
PNG_DPI = 300
#: Colormap for magnitudes and for quantities in [0, 1] such as alpha: its lightness
#: rises monotonically, so the order survives greyscale printing and colour blindness.
SEQUENTIAL = "viridis"

#: Line styles and markers cycled together, so that curves differ in greyscale.
LINESTYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (8, 2)), (0, (1, 1)))
MARKERS = ("", "o", "s", "^", "v", "D", "x")
#: Colours of the same cycle (the Okabe-Ito palette, distinct for colour-blind readers).
COLORS = ("#000000", "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9")

#: The matplotlib defaults of the print style.  Sizes are in points at the printed size;
#: Type 42 fonts keep the PDF text as text (journals reject Type 3 fonts).
STYLE = {
    "font.size": 8.0,
    "axes.titlesize": 8.0,
    "axes.labelsize": 8.0,
    "xtick.labelsize": MIN_FONT_SIZE,
    "ytick.labelsize": MIN_FONT_SIZE,
    "legend.fontsize": MIN_FONT_SIZE,
    "legend.title_fontsize": MIN_FONT_SIZE,
    "figure.titlesize": 8.0,
    "figure.labelsize": 8.0,
    "lines.linewidth": 1.0,
    "lines.markersize": 3.5,
    "axes.linewidth": 0.6,
    "grid.linewidth": 0.4,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "legend.handlelength": 2.8,  # long enough to show a dash-dot pattern
    "legend.borderaxespad": 0.3,
    "legend.labelspacing": 0.3,
    "pdf.fonttype": 42,
    "savefig.dpi": PNG_DPI,
}


def require_matplotlib():
    """The matplotlib module, or an ImportError that says which extra brings it."""
    try:
        import matplotlib
    except ImportError as exc:
        raise ImportError("plotting needs matplotlib: pip install 'semiactive-h2[studies]'") from exc
    return matplotlib


def ticker():
    """``matplotlib.ticker`` (locators and formatters), asked for like matplotlib itself."""
    require_matplotlib()
    import matplotlib.ticker

    return matplotlib.ticker


def legend_entry(**style):
    """A legend handle drawn with ``style`` (``matplotlib.lines.Line2D`` keywords) that
    stands for no curve of the axes: a marker or line style explained once."""
    require_matplotlib()
    from matplotlib.lines import Line2D

    return Line2D([], [], **style)


@contextlib.contextmanager
def printed():
    """Draw inside this block to get the print style (:data:`STYLE`)."""
    matplotlib = require_matplotlib()
    with matplotlib.rc_context(STYLE):
        yield


def builders(table: dict) -> dict:
    """``table`` (figure name -> builder) with every builder drawing in the print style."""
    def styled(builder):
        @functools.wraps(builder)
        def build(path):
            with printed():
                return builder(path)
        return build
    return {name: styled(builder) for name, builder in table.items()}


def figure(rows: int = 1, cols: int = 1, width: float = COLUMN_WIDTH, height: float = 2.6, **subplots):
    """A matplotlib Figure (``width`` x ``height`` inches) and its axes grid, without pyplot.

    ``subplots`` go to :meth:`matplotlib.figure.Figure.subplots` (``sharex``,
    ``gridspec_kw``, ...).  The axes come as a 2-d array.
    """
    require_matplotlib()
    from matplotlib.figure import Figure

    if width > TEXT_WIDTH:
        raise ValueError(f"a figure {width} in wide does not fit the text width of {TEXT_WIDTH} in")
    fig = Figure(figsize=(width, height), layout="constrained")
    return fig, fig.subplots(rows, cols, squeeze=False, **subplots)


def curve_styles(n: int) -> list[dict]:
    """Keyword arguments for ``n`` curves on one axes, each different in line style and
    marker as well as colour.  Markers are spaced along the drawn length of the curve,
    so dense frequency grids do not turn into a solid band of markers."""
    if n > len(LINESTYLES):
        raise ValueError(f"{n} curves on one axes: at most {len(LINESTYLES)} stay distinguishable")
    return [dict(color=COLORS[i], linestyle=LINESTYLES[i], marker=MARKERS[i], markevery=0.08,
                 markersize=3.0, markerfacecolor="none" if MARKERS[i] in "osD^v" else COLORS[i])
            for i in range(n)]


def plain_log_labels(ax) -> None:
    """Label the log axes of ``ax`` with plain numbers (0.2, 3, 40) instead of powers of
    ten: an axis spanning less than two decades then reads without ``2 x 10^-1``
    labels crowding each other."""
    class PlainLogFormatter(ticker().LogFormatter):
        def _num_to_string(self, x, vmin, vmax):
            if 1e-3 <= abs(x) < 1e4:
                return f"{float(f'{x:.3g}'):g}"
            exponent = math.floor(math.log10(abs(x)))
            mantissa = round(x / 10.0**exponent, 2)
            power = f"10^{{{exponent}}}"
            return f"${power}$" if mantissa == 1 else f"${mantissa:g}\\times{power}$"

    for axis in (ax.xaxis, ax.yaxis):
        if axis.get_scale() == "log":
            axis.set_major_formatter(PlainLogFormatter(labelOnlyBase=False))
            axis.set_minor_formatter(PlainLogFormatter(labelOnlyBase=False))


_FORMATS = contextvars.ContextVar("figure_formats", default=("png", "pdf"))


@contextlib.contextmanager
def formats(*names: str):
    """Within the block :func:`save` writes only the given formats (``"png"``,
    ``"pdf"``), for example ``with formats("png"):`` to check a drawing without paying
    for its vector copy; both otherwise."""
    unknown = sorted(set(names) - {"png", "pdf"})
    if unknown or not names:
        raise ValueError(f"figure formats must be among 'png', 'pdf', got {names!r}")
    token = _FORMATS.set(tuple(names))
    try:
        yield
    finally:
        _FORMATS.reset(token)


def save(fig, path) -> Path:
    """Write ``fig`` as vector PDF and as a :data:`PNG_DPI` PNG beside ``path`` (only
    those of :func:`formats` within its block).

    ``path`` names the PNG (``results/figures/fig-3.2.png``); the PDF takes the same
    name with ``.pdf``.  Returns the PDF's path.  No creation date is stored, so that an
    unchanged figure gives identical bytes.
    """
    path = Path(path)
    if path.suffix not in (".png", ".pdf"):  # "fig-3.8" has a dot of its own
        path = path.with_name(path.name + ".png")
    with printed():
        if "png" in _FORMATS.get():
            fig.savefig(path.with_suffix(".png"), dpi=PNG_DPI)
        if "pdf" in _FORMATS.get():
            fig.savefig(path.with_suffix(".pdf"), metadata={"CreationDate": None})
    return path.with_suffix(".pdf")
