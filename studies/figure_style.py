"""Figures for print: the one place the studies get matplotlib from.

The studies compute without matplotlib (it comes with the ``[studies]`` extra); only
drawing needs it, and asks for it by name.
"""
from __future__ import annotations


def require_matplotlib():
    """The matplotlib module, or an ImportError that says which extra brings it."""
    try:
        import matplotlib
    except ImportError as exc:
        raise ImportError("plotting needs matplotlib: pip install 'semiactive-h2[studies]'") from exc
    return matplotlib


def figure(rows: int = 1, cols: int = 1, width: float = 3.5, height: float = 2.6):
    """A matplotlib Figure (``width`` x ``height`` inches) and its axes grid, without pyplot."""
    require_matplotlib()
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    return fig, fig.subplots(rows, cols, squeeze=False)
