"""Small input checks shared by the public constructors (plain numbers and arrays only).

Each raises :class:`rotorlab.errors.InputError` with a message that names the parameter,
the value and what was expected.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from rotorlab.errors import InputError


def check_finite(name: str, value: Any) -> np.ndarray:
    """Return ``value`` as a float array, refusing NaN, infinities and text (numpy would
    read ``"1_000"`` as 1000.0, but a validator that does not convert would then keep the
    text)."""
    if isinstance(value, str | bytes):
        raise InputError(f"{name} must be a number, got the text {value!r}", parameter=name)
    try:
        arr = np.asarray(value, dtype=float)
    except OverflowError:
        shown = _show_int(value) if isinstance(value, int) else "a value"
        raise InputError(
            f"{name} must be a finite number, got {shown} (beyond floating point)",
            parameter=name,
        ) from None
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be a real number or array, got {value!r}") from exc
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite, got {value!r}")
    return arr


def check_scalar(name: str, value: Any) -> float:
    """Return ``value`` as a finite float."""
    if type(value) is float and math.isfinite(value):  # the common case, without numpy
        return value
    arr = check_finite(name, value)
    if arr.ndim != 0:
        raise InputError(f"{name} must be a scalar, got an array of shape {arr.shape}")
    return float(arr)


def check_positive(name: str, value: Any, *, allow_zero: bool = False) -> float:
    """Return ``value`` as a float that is > 0 (or >= 0 with ``allow_zero``)."""
    x = check_scalar(name, value)
    if x < 0 or (x == 0 and not allow_zero):
        expected = ">= 0" if allow_zero else "> 0"
        raise InputError(f"{name} must be {expected}, got {x!r}")
    return x


def check_range(name: str, value: Any, low: float, high: float) -> float:
    """Return ``value`` as a float in the closed interval [low, high]."""
    x = check_scalar(name, value)
    if not (low <= x <= high):
        raise InputError(f"{name} must lie in [{low}, {high}], got {x!r}")
    return x


def _show_int(value: Any) -> str:
    """An integer for a message: a long one as its size (a message must not be 5000
    digits long)."""
    text = str(int(value)) if abs(int(value)).bit_length() < 200 else ""
    return (
        text
        if text
        else f"an integer of about {int(abs(int(value)).bit_length() * 0.30103) + 1} digits"
    )


def check_int(name: str, value: Any, *, minimum: int = 0, maximum: int | None = None) -> int:
    """Return ``value`` as an int in ``[minimum, maximum]`` (bools refused); ``maximum``
    bounds a size before anything of that size is allocated."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise InputError(f"{name} must be an integer, got {value!r}", parameter=name)
    if value < minimum:
        raise InputError(f"{name} must be >= {minimum}, got {_show_int(value)}", parameter=name)
    if maximum is not None and value > maximum:
        raise InputError(
            f"{name} must be <= {maximum}, got {_show_int(value)}", parameter=name, maximum=maximum
        )
    return int(value)


def check_options(name: str, value: Any) -> dict[str, Any]:
    """Return ``value`` (a mapping of option name -> value, or None for none) as a new
    dict; anything else is an :class:`InputError` naming ``name`` (``dict(3)`` and
    ``dict("x")`` were a raw ``TypeError`` / ``ValueError``)."""
    if value is None:
        return {}
    if not isinstance(value, Mapping) or not all(isinstance(k, str) for k in value):
        raise InputError(
            f"{name} must be a mapping of option names to values (e.g. {{'steps': 64}}), "
            f"got {value!r}",
            parameter=name,
        )
    return dict(value)


def check_known(what: str, given: Iterable[str], known: Sequence[str]) -> None:
    """Refuse the names in ``given`` that are not in ``known``: an :class:`InputError`
    naming the first of them (sorted), the whole list and what is accepted, e.g.
    ``unknown trim setting(s) 'n_psy'; known: ...`` for ``what = "trim setting"``."""
    unknown = sorted(set(given) - set(known))
    if unknown:
        raise InputError(
            f"unknown {what}(s) {', '.join(map(repr, unknown))}; known: {', '.join(known)}",
            parameter=unknown[0],
        )


#: Deepest nesting of tables and arrays read from a TOML file (a case file needs 3).
TOML_MAX_DEPTH = 32
#: Largest magnitude of an integer read from a TOML file (the int64 range).
TOML_MAX_INT = 2**63 - 1


def bounded_toml(text: str, source: str = "<string>") -> dict[str, Any]:
    """Parse TOML ``text`` with bounds on what it may hold: nesting at most
    :data:`TOML_MAX_DEPTH` deep and integers within :data:`TOML_MAX_INT` (both checked
    before any value is used; TOML nested thousands of levels deep or an integer of
    thousands of digits is an :class:`~rotorlab.errors.InputError` naming ``source`` and,
    where the parser gives one, the line -- not a ``RecursionError`` or ``ValueError``).

    Raises
    ------
    InputError
        Not valid TOML (with the parser's line and column), nested too deeply, an integer
        out of range (with its key path).
    """
    if not isinstance(text, str):
        raise InputError(f"{source}: expected TOML text, got {type(text).__name__}")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{source}: not valid TOML: {exc}", parameter="toml") from None
    except RecursionError:
        raise InputError(
            f"{source}: the TOML is nested too deeply (tables or arrays more than "
            f"{TOML_MAX_DEPTH} levels deep; a case file needs 3)",
            parameter="toml",
        ) from None
    except ValueError as exc:  # an integer beyond Python's digit limit (4300 digits)
        raise InputError(
            f"{source}: a value is out of range ({' '.join(str(exc).split())[:160]}); "
            f"integers must lie within +-{TOML_MAX_INT}",
            parameter="toml",
        ) from None
    _check_toml_value(data, source, "", 0)
    return data


def _check_toml_value(value: Any, source: str, path: str, depth: int) -> None:
    if depth > TOML_MAX_DEPTH:
        raise InputError(
            f"{source}: {path or 'the file'} is nested more than {TOML_MAX_DEPTH} levels deep "
            "(a case file needs 3)",
            parameter=path or "toml",
        )
    if isinstance(value, dict):
        for k, v in value.items():
            _check_toml_value(v, source, f"{path}.{k}" if path else str(k), depth + 1)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            _check_toml_value(v, source, f"{path}[{i}]", depth + 1)
    elif isinstance(value, int) and not isinstance(value, bool) and abs(value) > TOML_MAX_INT:
        raise InputError(
            f"{source}: {path} is {_show_int(value)}, beyond the integer range +-{TOML_MAX_INT}",
            parameter=path,
        )


def grid_count(start: float, stop: float, step: float, cap: int) -> int:
    """The number of points of the range START:STOP:STEP (``floor((stop - start) / step
    + 1e-9) + 1``), refused before the grid is built when it exceeds ``cap`` -- also for a
    step so small that the count overflows (``0:0.4:5e-324``)."""
    for name, v in (("start", start), ("stop", stop), ("step", step)):
        if not math.isfinite(v):
            raise InputError(f"the range's {name} must be finite, got {v!r}", parameter=name)
    if not step > 0:
        raise InputError(f"the range's step must be > 0, got {step!r}", parameter="step")
    if stop < start:
        raise InputError(
            f"the range's stop {stop:g} is below its start {start:g}", parameter="stop"
        )
    q = (stop - start) / step  # may be inf for a subnormal step
    if not q + 1.0 <= cap:
        size = "more than 10^308" if not math.isfinite(q) else f"{math.floor(q + 1e-9) + 1:.4g}"
        raise InputError(
            f"the range {start:g}:{stop:g}:{step:g} has {size} points, more than the "
            f"{cap} allowed; use a larger step",
            parameter="step",
            points_max=cap,
        )
    return math.floor(q + 1e-9) + 1
