"""grangas.Config: a run configuration checked by the CLI's own reader (io/config).

``Config(source, **tables)``: source is None (the defaults), a dict of tables
(``{"system": {"restitution": 0.3}}`` or ``{"system.restitution": 0.3}``), a path to a TOML
file, or another Config; keyword tables are applied on top. Every value becomes one
``table.key=value`` override, exactly what ``grangas run --set`` takes, so the checks and the
error messages (``grangas.InputError``) are those of the CLI.
"""
import json
import math
import os
from collections.abc import Mapping

from ._core import core

__all__ = ["Config"]


def _toml_value(v):
    """A Python value as TOML text (the value side of --set)."""
    if isinstance(v, bool) or type(v).__name__ == "bool_":
        return "true" if v else "false"
    if hasattr(v, "item") and not isinstance(v, (list, tuple, str)):  # numpy scalars
        v = v.item()
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)  # a TOML basic string: JSON's escapes are TOML's
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} {v!r} as a TOML value")


def _overrides(tables):
    """{"table": {"key": v}} or {"table.key": v} -> ["table.key=v", ...]; None means 'not given'."""
    out = []
    for name, value in tables.items():
        if isinstance(value, Mapping):
            for key, v in value.items():
                if v is not None:
                    out.append(f"{name}.{key}={_toml_value(v)}")
        elif value is not None:
            out.append(f"{name}={_toml_value(value)}")
    return out


class Config(Mapping):
    """A run configuration, resolved and checked by the CLI's own reader (io/config).

    A read-only mapping of table names to dicts of keys (every key of docs/config.md, with its
    default where not given).

    Parameters
    ----------
    source : None, dict, path or Config, optional
        None for the defaults; a dict of tables (``{"system": {"restitution": 0.3}}``) or of
        dotted keys (``{"system.restitution": 0.3}``); a path to a TOML file; or a Config to
        start from. A value of None means "not given".
    **tables : dict
        Tables applied on top, e.g. ``run={"seed": 3}``.

    Raises
    ------
    grangas.InputError
        For bad input, with the CLI's one-line message naming the key and its range.

    Examples
    --------
    >>> cfg = grangas.Config(system={"n_particles": 1000, "restitution": 0.3})
    >>> cfg["system.restitution"], cfg.plan()["collision_time"]  # doctest: +SKIP
    """

    def __init__(self, source: "Config | Mapping | str | os.PathLike | None" = None, /,
                 **tables: Mapping) -> None:
        if isinstance(source, Config):
            self._text, self._path = source._text, source._path
            self._overrides = source._overrides + _overrides(tables)
        elif source is None or isinstance(source, Mapping):
            self._text, self._path = "", None
            self._overrides = _overrides(source or {}) + _overrides(tables)
        elif isinstance(source, (str, os.PathLike)):
            self._text, self._path = None, os.fspath(source)
            self._overrides = _overrides(tables)
        else:
            raise TypeError(f"Config(source): a dict, a TOML path or a Config, not "
                            f"{type(source).__name__}")
        if self._path is not None:
            self._toml = core.resolve_config_file(self._path, self._overrides)
        else:
            self._toml = core.resolve_config(self._text, self._overrides)
        self._dict = json.loads(core.config_json(self._toml))

    @classmethod
    def from_toml(cls, text: str) -> "Config":
        """A Config from TOML text (what a config file holds)."""
        c = cls.__new__(cls)
        c._text, c._path, c._overrides = text, None, []
        c._toml = core.resolve_config(text, [])
        c._dict = json.loads(core.config_json(c._toml))
        return c

    def replace(self, source: "Mapping | None" = None, /, **tables: Mapping) -> "Config":
        """A new Config with these tables applied on top (same rules as the constructor)."""
        return Config(self, **(dict(source or {}) | tables))

    def to_toml(self) -> str:
        """The resolved TOML (what a run writes as config.toml)."""
        return self._toml

    def to_dict(self) -> dict:
        """{table: {key: value}} of the resolved configuration (a copy; strength None if unset)."""
        return json.loads(json.dumps(self._dict))

    def save(self, path: "str | os.PathLike") -> None:
        """Writes the resolved TOML to `path`."""
        with open(path, "w") as f:
            f.write(self._toml)

    def plan(self) -> dict:
        """The numbers of run/plan for this configuration.

        Returns
        -------
        dict
            ``collision_time`` (the Enskog mean collision time tau, the time unit of every
            interval in the config, in sigma sqrt(m/T0)), ``strength`` (F of Eq. 3 from the
            Enskog balance 2F = zeta T), ``kick_interval`` (dt = dtbar N_k / N, time),
            ``n_particles``, ``box_length``, ``temperature``, ``volume_fraction``, ...
        """
        return core.plan(self._toml)

    def __getitem__(self, key: str):
        """config["system"] -> dict; config["system.restitution"] -> 0.5."""
        table, _, name = key.partition(".")
        value = self._dict[table]
        return json.loads(json.dumps(value)) if not name else value[name]

    def __iter__(self):
        """The table names: system, forcing, run, engine, measure, output, ..."""
        return iter(self._dict)

    def __len__(self) -> int:
        """The number of tables."""
        return len(self._dict)

    def __eq__(self, other):
        return isinstance(other, Config) and self._toml == other._toml

    def __hash__(self):
        return hash(self._toml)

    def __repr__(self):
        s = self._dict["system"]
        return (f"grangas.Config(N={s['n_particles']}, nu={s['volume_fraction']:.4g}, "
                f"e={s['restitution']}, seed={self._dict['run']['seed']})")


def __dir__():
    return __all__
