"""Typed, unit-aware reading of one TOML table, with errors that name the dotted key path.

The cell file reader (`cell.cellfile`) asks a `TomlTable` for each key it knows; whatever
is left over is an unknown key. Keys carry their unit as a suffix (`width_mm`,
`speed_mm_s`, `rpy_deg`); the table converts to SI on the way out.
"""

from __future__ import annotations

import difflib
import math
import re

import numpy as np

from common.errors import UserError

_MISSING = object()

#: Key suffix -> (unit shown in messages, factor to SI). Longest suffixes first.
UNITS = (
    ("_deg_s2", "deg/s^2", math.pi / 180), ("_deg_s", "deg/s", math.pi / 180),
    ("_mm_s", "mm/s", 1e-3), ("_mm2", "mm^2", 1e-6), ("_mm", "mm", 1e-3),
    ("_deg", "deg", math.pi / 180), ("_kg", "kg", 1.0),
)


def unit_of(key: str) -> tuple[str, float]:
    """The unit a key's suffix declares and its factor to SI ("", 1.0 for plain numbers)."""
    for suffix, name, factor in UNITS:
        if key.endswith(suffix):
            return name, factor
    return "", 1.0


class CellFileError(UserError, ValueError):
    """A bad cell file: names the file, the dotted key path and what was expected."""

    def __init__(self, source: str, key: str | None, message: str):
        self.source = source
        self.key = key
        super().__init__(f"{source}: {key}: {message}" if key else f"{source}: {message}")


class TomlTable:
    """One table of the file: hands out checked values, converted to SI units."""

    def __init__(self, data: dict, path: str, source: str):
        self._data = data
        self.path = path
        self.source = source
        self._known: list[str] = []

    def key(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def error(self, key: str | None, message: str) -> CellFileError:
        """An error for `key` of this table (None: the table itself), to be raised."""
        return CellFileError(self.source, self.key(key) if key else (self.path or None), message)

    def has(self, key: str) -> bool:
        self._known.append(key)
        return key in self._data

    def raw(self, key: str, default=_MISSING):
        """The value as written; `default` when absent (no default: a missing-key error)."""
        if self.has(key):
            return self._data[key]
        if default is _MISSING:
            spelt = [k for k in self._data if k not in self._known and
                     difflib.SequenceMatcher(None, _stem(k), _stem(key)).ratio() >= 0.8]
            if spelt:  # report the misspelt key the user wrote, not the one it hides
                raise self.error(spelt[0], f"unknown key; did you mean {key!r}?" + _expect(key))
            raise self.error(key, "missing key" + _expect(key))
        return default

    def number(self, key: str, *, sign: str = "any", lo: float | None = None,
               hi: float | None = None, default=_MISSING) -> float:
        """A finite number in the key's unit, returned in SI.

        sign: "any", "+" (> 0) or "0+" (>= 0); lo, hi: bounds in the key's unit."""
        if not self.has(key) and default is not _MISSING:
            return default
        value = self.raw(key)
        unit, factor = unit_of(key)
        return _check_number(self, key, value, sign, lo, hi, unit) * factor

    def vector(self, key: str, n: int, *, sign: str = "any", default=_MISSING) -> np.ndarray:
        """`n` finite numbers in the key's unit, returned in SI."""
        if not self.has(key) and default is not _MISSING:
            return default
        value = self.raw(key)
        unit, factor = unit_of(key)
        if not isinstance(value, list) or len(value) != n:
            raise self.error(key, f"expected a list of {n} numbers{_in(unit)}, got {value!r}")
        return np.array([_check_number(self, key, v, sign, None, None, unit, f"[{i}]")
                         for i, v in enumerate(value)]) * factor

    def text(self, key: str, choices: tuple[str, ...] | None = None, default=_MISSING) -> str:
        if not self.has(key) and default is not _MISSING:
            return default
        value = self.raw(key)
        if not isinstance(value, str) or (choices and value not in choices):
            want = " or ".join(repr(c) for c in choices) if choices else "a string"
            raise self.error(key, f"expected {want}, got {value!r}")
        return value

    def table(self, key: str, optional: bool = False) -> TomlTable | None:
        value = self.raw(key, None if optional else _MISSING)
        if value is None:
            return None
        if not isinstance(value, dict):
            raise self.error(key, f"expected a table [{self.key(key)}], got {value!r}")
        return TomlTable(value, self.key(key), self.source)

    def tables(self, key: str) -> list[TomlTable]:
        """An array of tables (`[[key]]`); missing = empty."""
        value = self.raw(key, [])
        if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
            raise self.error(key, f"expected an array of tables [[{self.key(key)}]], got {value!r}")
        return [TomlTable(v, f"{self.key(key)}[{i}]", self.source) for i, v in enumerate(value)]

    def finish(self) -> None:
        """Raise on the first key that no reader asked for (a typo or a wrong unit)."""
        for key in self._data:
            if key not in self._known:
                hint = difflib.get_close_matches(key, self._known, n=1, cutoff=0.5)
                msg = "unknown key"
                if hint:
                    msg += f"; did you mean {hint[0]!r}?" + _expect(hint[0])
                else:
                    msg += f"; expected one of: {', '.join(dict.fromkeys(self._known))}"
                raise self.error(key, msg)


def _stem(key: str) -> str:
    """The key without its unit suffix: `speed_mm_s` -> `speed`, `width_cm` -> `width`."""
    return re.sub(r"(_(mm2?|cm|m2?|in|deg|rad|s2?|kg|g))+$", "", key)


def _in(unit: str) -> str:
    return f" in {unit}" if unit else ""


def _expect(key: str) -> str:
    unit = unit_of(key)[0]
    return f" (the unit is part of the key name: {key} is in {unit})" if unit else ""


def _check_number(table: TomlTable, key: str, value, sign: str, lo, hi, unit: str,
                  index: str = "") -> float:
    where = key + index
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise table.error(where, f"expected a number{_in(unit)}, got {value!r}")
    if not math.isfinite(value):
        raise table.error(where, f"expected a finite number{_in(unit)}, got {value!r}")
    if sign == "+" and value <= 0:
        raise table.error(where, f"expected a positive value{_in(unit)}, got {value!r}")
    if sign == "0+" and value < 0:
        raise table.error(where, f"expected a value >= 0{_in(unit)}, got {value!r}")
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise table.error(where, f"expected a value in [{lo}, {hi}]{_in(unit)}, got {value!r}")
    return float(value)
