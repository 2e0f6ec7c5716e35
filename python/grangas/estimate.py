"""grangas.Estimate: a summary.json number with its error bar, shown as ``0.0383 ± 0.0021``.

summary.json reports every measured number as the blocking analysis of its per-data-set values
(measure/blocking.cpp): ``{"mean", "std", "se", "se_err", "tau_int", "correlated",
"converged", ...}``. ``Run.summary`` gives each such entry as an Estimate: still that dict
(``a2["std"]``, ``json.dumps``, equality with a dict), and also a number.
"""
import math
import numbers
from collections.abc import Mapping

__all__ = ["Estimate"]


def _num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


class Estimate(dict):
    """A mean with its standard error, read from one summary.json entry.

    The entry is kept as the dict it is, so ``e["std"]`` and ``e["tau_int"]`` work as before;
    as a number it is its mean: ``float(e)``, ``e < 0.05``, ``round(e, 3)``,
    ``math.isfinite(e)``. It prints as mean ± error with the error to two significant digits
    (``0.0383 ± 0.0021``); a format spec applies to both (``f"{e:.3f}"`` gives
    ``0.038 ± 0.002``). The error is ``se``, the standard error of the mean from the
    Flyvbjerg-Petersen blocking (it allows for correlated data sets); ``std`` is the spread
    over data sets, the paper's error bars (Sec. II).

    Examples
    --------
    >>> a2 = grangas.Estimate({"mean": 0.03831, "std": 0.0094, "se": 0.00213})
    >>> print(a2)
    0.0383 ± 0.0021
    >>> float(a2), a2 > 0, a2["std"]
    (0.03831, True, 0.0094)
    """

    __hash__ = None  # a dict: mutable, not hashable

    @classmethod
    def is_entry(cls, value) -> bool:
        """True for a summary.json entry that carries a mean and its error."""
        return isinstance(value, Mapping) and "mean" in value and ("se" in value or
                                                                   "std" in value)

    @property
    def mean(self) -> float:
        """The mean over data sets (NaN where it is null)."""
        return _num(self.get("mean"))

    @property
    def std(self) -> float:
        """The sample standard deviation over data sets (the paper's error bars)."""
        return _num(self.get("std"))

    @property
    def error(self) -> float:
        """The standard error of the mean, ``se`` (``std`` for an entry without it)."""
        return _num(self["se"]) if "se" in self else self.std

    def __float__(self):
        return self.mean

    def __round__(self, ndigits=None):
        return round(self.mean, ndigits)

    def _cmp(self, other, op):
        if isinstance(other, numbers.Real) or hasattr(other, "__float__") and \
                not isinstance(other, Mapping):
            return op(self.mean, float(other))
        return NotImplemented

    def __lt__(self, other):
        return self._cmp(other, float.__lt__)

    def __le__(self, other):
        return self._cmp(other, float.__le__)

    def __gt__(self, other):
        return self._cmp(other, float.__gt__)

    def __ge__(self, other):
        return self._cmp(other, float.__ge__)

    def __eq__(self, other):
        if isinstance(other, Mapping):
            return dict.__eq__(self, other)
        return self._cmp(other, float.__eq__)

    def __ne__(self, other):
        eq = self.__eq__(other)
        return eq if eq is NotImplemented else not eq

    def __format__(self, spec):
        if not spec:
            return str(self)
        return f"{format(self.mean, spec)} ± {format(self.error, spec)}"

    def __str__(self):
        mean, err = self.mean, self.error
        if not math.isfinite(mean) or not math.isfinite(err) or err <= 0:
            return f"{mean:.4g} ± {err:.2g}"
        top = math.floor(math.log10(max(abs(mean), err)))
        scale = 10.0 ** top if (top < -4 or top >= 5) else 1.0
        m, s = mean / scale, err / scale
        decimals = max(0, 1 - math.floor(math.log10(s)))  # two significant digits of s
        text = f"{m:.{decimals}f} ± {s:.{decimals}f}"
        return f"({text})e{top}" if scale != 1.0 else text

    __repr__ = __str__


def _with_estimates(value):
    """`value` (parsed JSON) with every entry that has a mean and an error as an Estimate."""
    if isinstance(value, Mapping):
        inner = {k: _with_estimates(v) for k, v in value.items()}
        return Estimate(inner) if Estimate.is_entry(value) else inner
    if isinstance(value, list):
        return [_with_estimates(v) for v in value]
    return value


def __dir__():
    return __all__
