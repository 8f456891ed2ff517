"""One figure style for the whole report, and the one way figures are saved.

Every figure is written as PDF (print) and PNG (report) with the data it plots as CSV
next to it, so tests compare data, never pixels.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from mamp.repro import paths  # noqa: E402

STYLE = {
    "figure.figsize": (6.4, 4.0),
    "figure.dpi": 110,
    "savefig.dpi": 160,
    "font.size": 10,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "lines.linewidth": 1.6,
}
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf")


def new_figure(ncols: int = 1, nrows: int = 1, **kwargs) -> tuple[Figure, object]:
    """A figure in the project's style (``plt.subplots`` under the style context)."""
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(nrows, ncols, constrained_layout=True, **kwargs)
    return fig, axes


def save_figure(fig: Figure, data: pd.DataFrame, name: str, root: Path | None = None) -> list[Path]:
    """Write ``figures/<name>.{pdf,png,csv}`` and close the figure."""
    written = []
    with plt.rc_context(STYLE):
        for suffix in ("pdf", "png"):
            path = paths.figure_file(name, suffix, root)
            path.parent.mkdir(parents=True, exist_ok=True)
            fig.savefig(path)
            written.append(path)
    csv_path = paths.figure_file(name, "csv", root)
    data.to_csv(csv_path, index=False, float_format="%.8g")
    written.append(csv_path)
    plt.close(fig)
    return written
