"""Progress of grangas.run / resume: a callback, a bar, or nothing. The C++ side calls back at
every equilibration stage and data set (docs/python.md).

The bar is an ipywidgets progress bar in a Jupyter kernel and a tqdm text bar elsewhere. In a
kernel it is drawn here rather than by tqdm.notebook, because Debian 12's tqdm 4.64 needs
ipywidgets >= 7 (it sets ``style.bar_color``) while Debian 12 ships ipywidgets 6: tqdm.auto would
raise AttributeError there, or, without ipywidgets, print "IProgress not found" and a text bar
per update.
"""
import sys
import time

__all__ = ["make_reporter"]


def _in_kernel() -> bool:
    """True inside a Jupyter kernel (ipykernel's IPKernelApp), as tqdm.autonotebook decides."""
    ip = sys.modules.get("IPython")
    try:
        shell = ip.get_ipython() if ip is not None else None
        return shell is not None and "IPKernelApp" in shell.config
    except Exception:  # noqa: BLE001 -- any doubt: not a kernel, a text bar
        return False


def _widget():
    """(update, close) drawing an ipywidgets FloatProgress with a status line, or None when
    ipywidgets is missing (python3-ipywidgets, scripts/install-deps.sh)."""
    try:
        from IPython.display import display
        from ipywidgets import HTML, FloatProgress, HBox
    except ImportError:
        return None
    bar = FloatProgress(value=0.0, min=0.0, max=100.0, description="grangas")
    label = HTML(value="")
    display(HBox(children=[bar, label]))
    start = time.monotonic()

    def update(done, total, status):
        fraction = min(1.0, max(0.0, done / total)) if total > 0 else 0.0
        bar.value = 100.0 * fraction
        elapsed = time.monotonic() - start
        left = f"&lt;{elapsed * (1 - fraction) / fraction:.0f} s" if fraction > 0 else ""
        label.value = f"{100.0 * fraction:5.1f}% {elapsed:.0f} s{left} {status}"

    def close():
        bar.bar_style = "success" if bar.value >= 100.0 else "warning"

    return update, close


def make_reporter(progress) -> tuple:
    """(report, close) for `progress`: True (a widget in a Jupyter kernel, else a tqdm bar, or
    plain lines on stderr without tqdm), False/None, or a callable(done, total, status).
    `total` is the number of replicas and `done` the sum of their finished fractions
    (0 <= done <= total, ending at total), so done/total is the fraction of the run's work
    (docs/python.md)."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress):
        return progress, lambda: None
    if _in_kernel():
        widget = _widget()
        if widget is not None:
            return widget
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - python3-tqdm is a dependency
        def plain(done, total, status):
            print(f"grangas: {100.0 * done / total:5.1f}%  {status}", file=sys.stderr)
        return plain, lambda: None
    bar = tqdm(total=100, unit="%", desc="grangas", bar_format="{l_bar}{bar}| {elapsed}<{remaining}"
               " {postfix}")

    def update(done, total, status):
        bar.n = round(100.0 * done / total, 1)
        bar.set_postfix_str(status, refresh=False)
        bar.refresh()

    return update, bar.close


def __dir__():
    return __all__
