"""Options by name, from the library's own option table (tft_option_*).

The names, types, ranges, defaults and enum value names are read from the
loaded library once, at import: nothing about an option is written here,
so an option added to the C table is a keyword argument of
:func:`trifocal.solve` and :class:`trifocal.Problem` without a change to
this package. The library also judges every value (integral, in range) and
words the message; this module only turns Python values into the double
that ``tft_set_option`` takes, and refuses, naming the option, what cannot
become one.
"""

from __future__ import annotations

import numbers
from ctypes import byref, c_char_p, c_double, c_int
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Mapping, Tuple, Union

from . import _capi as cap
from ._errors import InvalidArgument

OptionValue = Union[int, float, str]

#: tft_option_type values -> the words OptionInfo.type uses
_TYPES = {cap.TFT_OPTION_INT: "int", cap.TFT_OPTION_REAL: "real",
          cap.TFT_OPTION_ENUM: "enum"}


@dataclass(frozen=True)
class OptionInfo:
    """One row of the library's option table (tft_option_info).

    Attributes:
        key: the ``TFT_OPT_*`` key.
        name: the keyword, the lower-case suffix of its ``TFT_OPT_*``
            constant (``"max_iterations"``).
        type: ``"int"``, ``"real"`` or ``"enum"``.
        min, max: the range (``max`` is ``inf`` without an upper bound).
        min_excluded: the range is (min, max] rather than [min, max].
        min_or_max: min and max are the only values (not the range
            between them): ``equations_per_point`` takes 4 or 9.
        default: the default value, decoded like :meth:`decode`.
        values: for an enum option, its value names in value order (the
            library's spelling, e.g. ``("recompute", "closed-form",
            "direct")``); empty otherwise.
        help: the library's one line of help.
    """

    key: int
    name: str
    type: str
    min: float
    max: float
    min_excluded: bool
    min_or_max: bool
    default: OptionValue
    values: Tuple[str, ...]
    help: str

    def decode(self, value: float) -> OptionValue:
        """The Python value of this option read back as a double: int,
        float, or the name of an enum value."""
        if self.type == "real":
            return float(value)
        v = int(value)
        if self.type == "enum" and 0 <= v - int(self.min) < len(self.values):
            return self.values[v - int(self.min)]
        return v

    def encode(self, value: Any) -> float:
        """The double for tft_set_option. An enum option also takes one of
        its value names ('-' and '_' alike, any case). Raises TypeError for
        a value that is no real number (naming the option),
        InvalidArgument for an unknown enum name or a number too large for
        a double; the library judges the rest."""
        if isinstance(value, str) and self.type == "enum":
            return self._enum_value(value)
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError("option %s: %r is not a number%s" % (
                self.name, value, self._names_hint()))
        try:
            return float(value)
        except OverflowError:
            raise InvalidArgument(
                "%s: option %s: %s is out of range: it does not fit a "
                "double" % (cap.message(cap.TFT_ERR_INVALID_ARGUMENT),
                            self.name, value),
                cap.TFT_ERR_INVALID_ARGUMENT) from None

    def _enum_value(self, name: str) -> float:
        v = c_double()
        rc = cap.unchecked.tft_option_value(
            self.key, name.lower().encode("utf-8", "replace"), byref(v))
        if rc:
            raise InvalidArgument(
                "%s: option %s: %r is not one of the names %s" % (
                    cap.message(rc), self.name, name,
                    ", ".join(self.values)), rc)
        return float(v.value)

    def _names_hint(self) -> str:
        if self.type != "enum":
            return ""
        return " nor one of the names " + ", ".join(self.values)


def _info(key: int) -> OptionInfo:
    """Row `key` of the library's table."""
    name, typ, flags = c_char_p(), c_int(), c_int()
    lo, hi, default = c_double(), c_double(), c_double()
    cap.tft_option_info(key, byref(name), byref(typ), byref(flags),
                        byref(lo), byref(hi), byref(default))
    kind = _TYPES[typ.value]
    values: Tuple[str, ...] = ()
    if kind == "enum":
        values = tuple(
            cap.tft_option_value_name(key, v).decode()
            for v in range(int(lo.value), int(hi.value) + 1))
    info = OptionInfo(
        key=key, name=(name.value or b"").decode(), type=kind,
        min=lo.value, max=hi.value,
        min_excluded=bool(flags.value & cap.TFT_OPTION_MIN_EXCLUDED),
        min_or_max=bool(flags.value & cap.TFT_OPTION_MIN_OR_MAX),
        default=0, values=values,
        help=(cap.tft_option_help(key) or b"").decode())
    object.__setattr__(info, "default", info.decode(default.value))
    return info


def _read_table() -> Dict[str, OptionInfo]:
    """Every option of the loaded library, by name, in key order."""
    rows = [_info(k) for k in range(1, cap.tft_option_count() + 1)]
    return {r.name: r for r in rows}


#: the library's option table by keyword name, in key order
OPTIONS: Mapping[str, OptionInfo] = _read_table()
_BY_KEY = {info.key: info for info in OPTIONS.values()}


def lookup(name: Union[str, int], where: str = "") -> OptionInfo:
    """The table row of an option name ('-' and '_' alike) or raw key.
    An unknown name raises TypeError (as an unexpected keyword argument
    does), listing the options; an unknown key InvalidArgument."""
    if isinstance(name, str):
        info = OPTIONS.get(name.replace("-", "_"))
        if info is None:
            raise TypeError("%sunknown option %r; options are: %s" % (
                where, name, ", ".join(OPTIONS)))
        return info
    if isinstance(name, bool) or not isinstance(name, int):
        raise TypeError("%san option is named by a str or a TFT_OPT_* int, "
                        "got %r" % (where, name))
    found = _BY_KEY.get(name)
    if found is None:
        raise InvalidArgument("%s: unknown option key %d" % (
            cap.message(cap.TFT_ERR_INVALID_ARGUMENT), name),
            cap.TFT_ERR_INVALID_ARGUMENT)
    return found


def encode(name: Union[str, int], value: Any,
           where: str = "") -> Tuple[int, float]:
    """(key, value as double) of one option setting."""
    info = lookup(name, where)
    return info.key, info.encode(value)


def encode_all(options: Mapping[str, Any],
               where: str = "") -> List[Tuple[int, float]]:
    """encode() of every keyword, in order."""
    return [encode(k, v, where) for k, v in options.items()]


def apply(handle: int, pairs: Iterable[Tuple[int, float]]) -> None:
    """tft_set_option of every pair; the first the library refuses raises
    InvalidArgument (or NonFinite) with its message naming the option."""
    for key, value in pairs:
        cap.tft_set_option(handle, key, value)


def names_with_prefix(prefix: str) -> List[str]:
    """The option names that start with prefix (e.g. "ransac_")."""
    return [n for n in OPTIONS if n.startswith(prefix)]
