"""Draws the series of one figure and remembers exactly what was plotted.

Every figure is saved as PNG and PDF together with a sidecar JSON (``figNN_slug.json``) that
lists each series: its label, kind ("data", "theory" or "fit"), the plotted x / y / yerr arrays,
and for data the references into the run directories the arrays were taken from (see
``loader.ref``): a results.h5 dataset (optionally one element or a slice) or a summary.json key.
tests/figures/test_figures.py re-reads those sources and compares them with the plotted arrays.
"""
import json
import logging
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

# fontTools (PDF font subsetting) warns about the timestamps of the bundled DejaVu fonts.
logging.getLogger("fontTools").setLevel(logging.ERROR)

plt.rcParams.update({
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 11,
    "axes.labelsize": 12,
    "legend.fontsize": 9,
    "legend.frameon": False,
    "pdf.fonttype": 42,
    "errorbar.capsize": 2,
})

# One colour per series, in the order of the runs (e or density).
COLORS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


class CannotDraw(Exception):
    """The runs cannot feed this figure; the message says why."""


def _plain(values):
    """numpy array -> list with NaN as None (valid JSON)."""
    if values is None:
        return None
    out = []
    for v in np.asarray(values, dtype=float).ravel():
        out.append(None if not math.isfinite(v) else float(v))
    return out


def _masked(values, transform):
    values = np.asarray(values, dtype=float)
    if transform == "positive":
        return np.where(values > 0, values, np.nan)
    return values


class Recorder:
    """Collects the series of one figure; `save` writes PNG, PDF and the sidecar JSON."""

    def __init__(self, number, slug, title):
        self.number, self.slug, self.title = number, slug, title
        self.series = []
        self.notes = []
        self.fig = None

    @property
    def stem(self):
        return f"fig{self.number:02d}_{self.slug}"

    def figure(self, nrows=1, ncols=1, size=(6.4, 4.8), sharey=False, sharex=False):
        """A new figure; returns (fig, ax) for one panel or (fig, [ax, ...]) row by row."""
        self.fig, axes = plt.subplots(nrows, ncols, figsize=size, sharey=sharey, sharex=sharex,
                                      squeeze=False)
        axes = list(axes.ravel())
        return self.fig, (axes if len(axes) > 1 else axes[0])

    def data(self, ax, x, y, yerr=None, *, label, x_from, y_from, yerr_from=None,
             transform=None, x_scale=1.0, x_offset=0.0, panel=0, **style):
        """Measured points from runs. x_from / y_from / yerr_from: lists of references whose
        concatenated values are x / y / yerr; the plotted x is x_from times x_scale (e.g.
        nu / nu_0) plus x_offset (to separate overlapping error bars). transform="positive"
        hides y <= 0 (log axes)."""
        x = np.asarray(x, dtype=float) * x_scale + x_offset
        y_plot = _masked(y, transform)
        err = None if yerr is None else np.where(np.isfinite(y_plot), yerr, np.nan)
        style.setdefault("marker", "o")
        style.setdefault("markerfacecolor", "none")
        style.setdefault("linestyle", "none")
        if err is not None:
            ax.errorbar(x, y_plot, yerr=err, label=label, **style)
        else:
            ax.plot(x, y_plot, label=label, **style)
        self.series.append({
            "label": label, "kind": "data", "panel": panel, "transform": transform,
            "x_scale": x_scale, "x_offset": x_offset,
            "x": _plain(x), "y": _plain(y_plot), "yerr": _plain(err),
            "x_from": x_from, "y_from": y_from, "yerr_from": yerr_from,
        })

    def curve(self, ax, x, y, *, label, kind="theory", formula="", panel=0, **style):
        """A theory or fitted curve (computed here, not read from a run)."""
        ax.plot(x, y, label=label, **style)
        self.series.append({"label": label, "kind": kind, "formula": formula, "panel": panel,
                            "x": _plain(x), "y": _plain(y)})

    def note(self, text):
        """A remark shown in the report under the figure (selection, fallbacks)."""
        self.notes.append(text)

    def save(self, out_dir, formats=("png", "pdf")):
        """Writes the figure files and the sidecar; returns {format: filename}."""
        files = {}
        self.fig.tight_layout()
        for fmt in formats:
            name = f"{self.stem}.{fmt}"
            metadata = {"CreationDate": None} if fmt == "pdf" else {"Software": None}
            self.fig.savefig(out_dir / name, metadata=metadata)
            files[fmt] = name
        plt.close(self.fig)
        side = {"figure": self.number, "slug": self.slug, "title": self.title,
                "notes": self.notes, "series": self.series}
        (out_dir / f"{self.stem}.json").write_text(json.dumps(side, indent=1) + "\n")
        files["json"] = f"{self.stem}.json"
        return files
