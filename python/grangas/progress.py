"""Progress of grangas.run / resume: a callback, a tqdm bar (tqdm.auto: a widget in notebooks),
or nothing. The C++ side calls back at every equilibration stage and data set."""
import sys

__all__ = ["make_reporter"]


def make_reporter(progress) -> tuple:
    """(report, close) for `progress`: True (a tqdm bar, or plain lines on stderr without
    tqdm), False/None, or a callable(done, total, status). `total` is the number of replicas
    and `done` the sum of their finished fractions (0 <= done <= total, ending at total), so
    done/total is the fraction of the run's work (docs/python.md)."""
    if progress is None or progress is False:
        return None, lambda: None
    if callable(progress):
        return progress, lambda: None
    try:
        from tqdm.auto import tqdm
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
