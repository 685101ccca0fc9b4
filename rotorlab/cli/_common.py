"""Helpers shared by the sub-commands of :mod:`rotorlab.cli`: strict value parsing, the
``--set`` / ``--*-option`` readers, sweep sizes and output paths.

Every value on the command line is read strictly: a number is a plain decimal number
(``0.3``, ``-2``, ``1e-3``), a quantity is a number followed by one unit name (``8.2deg``,
``0.14 rad``), a list is
numbers separated by commas (per-mode values, ``0.005,0.0008``), a word is a name
(``rk4``, ``endpoint``); ``true``/``false`` are booleans.  Anything else -- a decimal comma
(``1,5``), an expression (``(1+2)deg``), ``nan`` or ``inf`` -- is refused with an
:class:`~rotorlab.errors.InputError` that says what was found and how to write it.
"""

from __future__ import annotations

import argparse
import math
import os
import re
from pathlib import Path
from typing import Any

import numpy as np

from rotorlab.errors import InputError

__all__ = [
    "DEFAULT_MAX_POINTS",
    "is_range",
    "mu_values",
    "parse_ints",
    "parse_spec",
    "check_output_path",
    "check_points",
    "finite_float",
    "parse_number",
    "parse_options",
    "parse_set",
    "parse_value",
]

#: Largest sweep (or demo table) a command runs unless ``--max-points`` raises it.
DEFAULT_MAX_POINTS = 201

_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_INTEGER = re.compile(r"[+-]?\d+")
_QUANTITY = re.compile(
    r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?\s*[A-Za-z\u00b0][A-Za-z_\u00b0]*"
)
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_\-.]*")
_NON_FINITE = {"nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"}


def _comma_hint(text: str) -> str:
    return (
        f"cannot read {text!r}: a decimal comma? Write a decimal point "
        f"({text.replace(',', '.')!r}); a list is numbers separated by commas "
        "(per-mode values, e.g. 0.005,0.0008)"
    )


def parse_number(text: str, name: str = "value") -> float:
    """A finite decimal number, strictly (``"0.3"``, ``"-2"``, ``"1e-3"``).

    Raises
    ------
    InputError
        For a decimal comma (with the corrected text), ``nan``/``inf``, an expression or
        anything else that is not a plain number, naming ``name`` and the text.
    """
    t = str(text).strip()
    if t.lower() in _NON_FINITE:
        raise InputError(f"{name} must be a finite number, got {text!r}", parameter=name)
    if "," in t:
        raise InputError(f"{name}: {_comma_hint(t)}", parameter=name)
    if not _NUMBER.fullmatch(t):
        raise InputError(
            f"{name}: cannot read {text!r} as a number (expected e.g. 0.3, -2 or 1e-3; "
            "expressions are not evaluated)",
            parameter=name,
        )
    x = float(t)
    if not math.isfinite(x):
        raise InputError(f"{name} must be a finite number, got {text!r} (= {x})", parameter=name)
    return x


def finite_float(text: str) -> float:
    """argparse ``type=`` of a finite number (errors become argparse's one-line usage
    error, exit status 2)."""
    try:
        return parse_number(text)
    except InputError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("value: ")) from None


def parse_value(text: str, name: str = "value") -> Any:
    """``"2"`` -> 2, ``"0.3"`` -> 0.3, ``"0.005,0.0008"`` -> (0.005, 0.0008),
    ``"8.2deg"`` -> ``"8.2deg"`` (for the unit edge), ``"rk4"`` -> ``"rk4"``,
    ``"true"`` -> True.

    Raises
    ------
    InputError
        For a decimal comma (``1,5deg``), an expression (``(1+2)``), ``nan``, ``inf`` or
        an empty value, naming ``name`` and what was found.
    """
    t = str(text).strip()
    if not t:
        raise InputError(f"{name}: empty value", parameter=name)
    if "," in t:
        parts = [p.strip() for p in t.split(",")]
        if all(_NUMBER.fullmatch(p) for p in parts):
            return tuple(_number(p, name) for p in parts)
        raise InputError(f"{name}: {_comma_hint(t)}", parameter=name)
    if t.lower() in _NON_FINITE:
        raise InputError(f"{name} must be finite, got {text!r}", parameter=name)
    if _NUMBER.fullmatch(t):
        return _number(t, name)
    if t.lower() in ("true", "false"):
        return t.lower() == "true"
    if _QUANTITY.fullmatch(t) or _WORD.fullmatch(t):
        return t
    raise InputError(
        f"{name}: cannot read {text!r}: expected a number, a number with a unit (e.g. 8.2deg), "
        "a comma-separated list of numbers or a name; expressions are not evaluated",
        parameter=name,
    )


def _number(t: str, name: str) -> int | float:
    if _INTEGER.fullmatch(t):
        return int(t)
    return parse_number(t, name)


def _pairs(items: list[str] | None, option: str) -> list[tuple[str, str]]:
    out = []
    for item in items or []:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise InputError(f"{option} expects NAME=VALUE, got {item!r}", parameter=option)
        out.append((key, value))
    return out


def parse_set(items: list[str] | None, *, numeric: bool = False) -> dict[str, Any]:
    """Read repeated ``--set NAME=VALUE`` options (values by :func:`parse_value`).

    ``["C_W=0.006", "n_blades=2", "theta_0=8deg", "damping_lag=0.005,0.0008"]`` ->
    ``{"C_W": 0.006, "n_blades": 2, "theta_0": "8deg", "damping_lag": (0.005, 0.0008)}``.
    Only the per-mode parameters (``damping_flap``, ``damping_lag``, ``damping_torsion``)
    take lists; with ``numeric=True`` a value that is not a number is refused.

    Raises
    ------
    InputError
        For an item without ``=`` or an empty name, a value :func:`parse_value` refuses, a
        list for a one-value parameter (a decimal comma?), a non-number with ``numeric``.
    """
    out: dict[str, Any] = {}
    for name, value in _pairs(items, "--set"):
        parsed = parse_value(value, f"--set {name}")
        if isinstance(parsed, tuple) and not name.startswith("damping_"):
            raise InputError(
                f"--set {name}: {name} takes one value, got the list {value.strip()!r}: "
                f"{_comma_hint(value.strip())}",
                parameter=name,
            )
        if numeric and (isinstance(parsed, str | bool)):
            raise InputError(f"--set {name}: cannot read {value!r} as a number", parameter=name)
        out[name] = parsed
    return out


def parse_options(items: list[str] | None, option: str) -> dict[str, Any]:
    """Read repeated ``--solver-option KEY=VALUE`` style options (values by
    :func:`parse_value`; lists allowed, a model's option may be a sequence)."""
    return {key: parse_value(value, f"{option} {key}") for key, value in _pairs(items, option)}


def check_points(n: float, what: str, max_points: int) -> int:
    """Refuse a sweep (or table) of more than ``max_points`` points before any work.

    Raises
    ------
    InputError
        Naming the size found, the cap and ``--max-points``.
    """
    if not math.isfinite(n) or n > max_points:
        size = "an unbounded number of" if not math.isfinite(n) else f"{int(n)}"
        raise InputError(
            f"{what} asks for {size} points, more than the cap of {max_points}; use a coarser "
            f"step or raise the cap with --max-points N",
            points=n,
            max_points=max_points,
        )
    return int(n)


def check_output_path(path: str | None, option: str) -> Path | None:
    """Check, before any work, that a figure can be written to ``path``: its folder exists
    and is writable and matplotlib knows its format (the suffix; none means png).

    Raises
    ------
    InputError
        Naming the option, the path and what is wrong with it.
    """
    if path is None or path == "":
        return None
    p = Path(path)
    folder = p.parent if str(p.parent) else Path(".")
    if p.is_dir():
        raise InputError(f"{option} {path!r} is a folder; give a file name", parameter=option)
    if not folder.is_dir():
        raise InputError(
            f"{option} {path!r}: the folder {str(folder)!r} does not exist", parameter=option
        )
    if not os.access(folder, os.W_OK):
        raise InputError(
            f"{option} {path!r}: the folder {str(folder)!r} is not writable", parameter=option
        )
    suffix = p.suffix.lower().lstrip(".")
    if suffix:
        from matplotlib.backend_bases import FigureCanvasBase  # start-up: matplotlib

        formats = FigureCanvasBase.get_supported_filetypes()
        if suffix not in formats:
            raise InputError(
                f"{option} {path!r}: matplotlib cannot write .{suffix} files; use one of "
                f"{', '.join('.' + f for f in sorted(formats))}",
                parameter=option,
            )
    return p


def parse_ints(text: str, option: str) -> list[int]:
    """``"2,2,2"`` -> [2, 2, 2], strictly."""
    out = []
    for part in str(text).split(","):
        v = parse_value(part, option)
        if isinstance(v, bool) or not isinstance(v, int):
            raise InputError(
                f"{option} expects integers separated by commas (e.g. 0,1,2), got {text!r}",
                parameter=option,
            )
        out.append(v)
    return out


def parse_spec(text: str, option: str) -> Any:
    """A sweep's values: ``START:STOP:STEP`` -> a range table, ``a,b,c`` -> a list, one
    value -> a list of one (numbers, or quantities such as ``8deg``)."""
    t = str(text).strip()
    if t.count(":") == 2:
        parts = t.split(":")
        names = ("START", "STOP", "STEP")
        nums = []
        for p, n in zip(parts, names, strict=True):
            v = parse_value(p, f"{option} {n}")
            if isinstance(v, bool | str | tuple):
                raise InputError(
                    f"{option} {t!r}: {n} must be a number (START:STOP:STEP, e.g. 0:0.4:0.05)",
                    parameter=option,
                )
            nums.append(float(v))
        return {"start": nums[0], "stop": nums[1], "step": nums[2]}
    if ":" in t:
        raise InputError(
            f"{option} {t!r}: a range is START:STOP:STEP (e.g. 0:0.4:0.05)", parameter=option
        )
    items = []
    for part in t.split(","):
        v = parse_value(part, option)
        if isinstance(v, bool | tuple):
            raise InputError(f"{option}: cannot read {part!r} as a value", parameter=option)
        items.append(v)
    return items


def is_range(text: Any) -> bool:
    """True when a ``--mu`` value describes several points (``START:STOP:STEP`` or
    ``a,b,c``)."""
    return text is not None and (":" in str(text) or "," in str(text))


def mu_values(text: Any, max_points: int = DEFAULT_MAX_POINTS) -> list[float] | None:
    """The advance ratios of ``--mu``: one value, ``a,b,c`` or ``START:STOP:STEP`` (the
    stop included when on the grid); None when not given.

    Raises
    ------
    InputError
        For a malformed, non-finite or reversed range, a STEP <= 0, values outside the
        advance-ratio range [0, 1], or more than ``max_points`` points -- all before any
        work is done.
    """
    if text is None:
        return None
    t = str(text).strip()
    if t.count(":") == 2:
        parts = t.split(":")
        start, stop, step = (
            parse_number(v, f"--mu {label}")
            for v, label in zip(parts, ("START", "STOP", "STEP"), strict=True)
        )
        if step <= 0 or stop < start:
            raise InputError(f"--mu needs STEP > 0 and STOP >= START, got {t!r}", parameter="--mu")
        if start < 0 or stop > 1:
            raise InputError(
                f"--mu {t!r}: the advance ratio must lie in [0, 1], got START = {start:g}, "
                f"STOP = {stop:g}",
                parameter="--mu",
            )
        count = (stop - start) / step
        n = check_points(
            math.floor(count + 1e-9) + 1 if math.isfinite(count) else count,
            f"--mu {t}",
            max_points,
        )
        values = [float(v) for v in np.round(start + step * np.arange(n), 12)]
    elif ":" in t:
        raise InputError(
            f"--mu {t!r}: a range is START:STOP:STEP (e.g. 0:0.4:0.05)", parameter="--mu"
        )
    else:
        values = [parse_number(v, "--mu") for v in t.split(",")]
        check_points(len(values), f"--mu {t}", max_points)
    bad = [v for v in values if not 0.0 <= v <= 1.0]
    if bad:
        comma = f": {_comma_hint(t)}" if re.fullmatch(r"\d+,\d+", t) else ""
        raise InputError(
            f"--mu {t!r}: the advance ratio must lie in [0, 1], got {bad[0]:g}{comma}",
            parameter="--mu",
        )
    return values
