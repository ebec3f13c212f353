"""Options by name: keyword arguments <-> (TFT_OPT_* key, double value)."""

from __future__ import annotations

from typing import Any, Dict, Iterable, List, Tuple, Union

from . import _capi as cap
from ._errors import InvalidArgument

OptionValue = Union[int, float, str]

CAMERA_METHODS = {"recompute": cap.TFT_CAMERAS_RECOMPUTE,
                  "closed_form": cap.TFT_CAMERAS_CLOSED_FORM,
                  "direct": cap.TFT_CAMERAS_DIRECT}
LOSSES = {"none": cap.TFT_LOSS_NONE, "huber": cap.TFT_LOSS_HUBER,
          "cauchy": cap.TFT_LOSS_CAUCHY}
SAMPLERS = {"linear": cap.TFT_SAMPLER_LINEAR,
            "six_point": cap.TFT_SAMPLER_SIX_POINT,
            "auto": cap.TFT_SAMPLER_AUTO}
EPIPOLE_METHODS = {"paper": cap.TFT_EPIPOLES_PAPER,
                   "algebraic": cap.TFT_EPIPOLES_ALGEBRAIC}

# name -> (key, kind); kind: "int", "float" or an enum table
OPTIONS: Dict[str, Tuple[int, Any]] = {
    "equations_per_point": (cap.TFT_OPT_EQUATIONS_PER_POINT, "int"),
    "camera_method": (cap.TFT_OPT_CAMERA_METHOD, CAMERA_METHODS),
    "line_reweight": (cap.TFT_OPT_LINE_REWEIGHT, "int"),
    "triangulation_iterations": (cap.TFT_OPT_TRIANGULATION_ITERATIONS, "int"),
    "max_iterations": (cap.TFT_OPT_MAX_ITERATIONS, "int"),
    "function_tolerance": (cap.TFT_OPT_FUNCTION_TOLERANCE, "float"),
    "parameter_tolerance": (cap.TFT_OPT_PARAMETER_TOLERANCE, "float"),
    "gradient_tolerance": (cap.TFT_OPT_GRADIENT_TOLERANCE, "float"),
    "initial_damping": (cap.TFT_OPT_INITIAL_DAMPING, "float"),
    "loss": (cap.TFT_OPT_LOSS, LOSSES),
    "loss_scale": (cap.TFT_OPT_LOSS_SCALE, "float"),
    "ransac_max_samples": (cap.TFT_OPT_RANSAC_MAX_SAMPLES, "int"),
    "ransac_sampler": (cap.TFT_OPT_RANSAC_SAMPLER, SAMPLERS),
    "ransac_local_rounds": (cap.TFT_OPT_RANSAC_LOCAL_ROUNDS, "int"),
    "epipoles": (cap.TFT_OPT_EPIPOLES, EPIPOLE_METHODS),
    "point_reweight": (cap.TFT_OPT_POINT_REWEIGHT, "int"),
}
_BY_KEY = {key: name for name, (key, _) in OPTIONS.items()}


def encode(name: Union[str, int], value: Any, where: str = "") -> Tuple[int, float]:
    """(key, value as double) for an option name (or a raw int key, passed
    through for the library to judge). Unknown names raise TypeError (as
    an unexpected keyword argument does); a string that is not one of an
    enum option's names raises InvalidArgument; a non-number TypeError."""
    if isinstance(name, int) and not isinstance(name, bool):
        key, kind = name, "float"
        if name in _BY_KEY:
            kind = OPTIONS[_BY_KEY[name]][1]
    elif isinstance(name, str) and name in OPTIONS:
        key, kind = OPTIONS[name]
    else:
        raise TypeError("%sunknown option %r; options are: %s" % (
            where, name, ", ".join(sorted(OPTIONS))))
    if isinstance(kind, dict) and isinstance(value, str):
        v = kind.get(value.lower().replace("-", "_"))
        if v is None:
            raise InvalidArgument(
                "invalid argument: option %s must be one of %s, got %r"
                % (name, ", ".join(kind), value), cap.TFT_ERR_INVALID_ARGUMENT)
        return key, float(v)
    if isinstance(value, (str, bytes)) or value is None:
        raise TypeError("option %s needs a number, got %r" % (name, value))
    return key, float(value)


def encode_all(options: Dict[str, Any], where: str = "") -> List[Tuple[int, float]]:
    return [encode(k, v, where) for k, v in options.items()]


def apply(handle: int, pairs: Iterable[Tuple[int, float]]) -> None:
    for key, value in pairs:
        cap.tft_set_option(handle, key, value)


def decode(name: Union[str, int], value: float) -> OptionValue:
    """The Python value of an option read back as a double."""
    if isinstance(name, int):
        name = _BY_KEY.get(name, "")
    kind = OPTIONS[name][1] if name in OPTIONS else "float"
    if kind == "int":
        return int(value)
    if isinstance(kind, dict):
        for label, v in kind.items():
            if v == value:
                return str(label)
        return int(value)
    return float(value)
