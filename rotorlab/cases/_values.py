"""Values of a case file: the kinds of value, quantities with units, the reference scales.

Every value is a plain number in the nondimensional form of ``docs/theory.md`` (lengths
/ R, frequencies per rev, angles in rad, mass / m0, stiffness / (m0 Omega^2 R^4)) or a
string with a unit (``"8.2 deg"``, ``"0.27 m"``, ``"425 rpm"``), converted once here (pint,
:mod:`rotorlab.units`: this is the case file's unit edge).  A dimensional blade value needs
the blade's reference scales ``radius``, ``rotor_speed`` and ``mass_per_length``.  The kind
and range of each key come from its field's declaration (:mod:`rotorlab._fields`, read by
:mod:`rotorlab.cases.schema`).
"""

from __future__ import annotations

import copy
import difflib
import functools
import math
import re
from typing import Any

import attrs
import numpy as np

from rotorlab.errors import InputError

__all__ = ["FORMAT", "CaseFileError"]

#: Version of the case-file format this package reads and writes.
FORMAT = 1


class CaseFileError(InputError):
    """A case file is not valid: the message starts with the key path (``flight.mu``) and
    says what was found and what is expected; ``diagnostics["key"]`` holds the path."""


def _fail(path: str, message: str, source: str | None = None) -> CaseFileError:
    where = f" (in {source})" if source and source != "<string>" else ""
    text = f"{path}: " + " ".join(f"{message}{where}".split())
    return CaseFileError(text, key=path)


def _q(key: Any) -> str:
    """A key as it appears in a key path (quoted TOML-style unless it is a bare key)."""
    return _toml_key(str(key))


# --------------------------------------------------------------------------------------
# value kinds
# --------------------------------------------------------------------------------------
_MISSING = object()


@attrs.frozen
class _Key:
    """One key of a section: kind of value, default, range and a description."""

    kind: str
    default: Any = _MISSING
    low: float | None = None
    high: float | None = None
    strict_low: bool = False
    strict_high: bool = False
    choices: tuple[Any, ...] | None = None
    doc: str = ""


#: kind -> (SI unit of the quantity, the reference scale that makes it nondimensional)
_QUANTITIES = {
    "length": ("m", "radius"),
    "angle": ("rad", None),
    "frequency": ("rad/s", "rotor_speed"),
    "stiffness": ("N*m**2", "stiffness"),
    "inertia": ("kg*m", "inertia"),
    "mass": ("kg/m", "mass_per_length"),
    "per_angle": ("1/rad", None),
}
_EXAMPLES = {
    "length": "'0.27 m'",
    "angle": "'8.2 deg'",
    "frequency": "'7.5 Hz' or '45 rad/s'",
    "stiffness": "'2.0e5 N*m**2'",
    "inertia": "'0.04 kg*m'",
    "mass": "'6.5 kg/m'",
    "per_angle": "'0.1 1/deg'",
}
_NONDIM = {
    "length": "a number (/ R)",
    "angle": "a number (rad)",
    "frequency": "a number (per rev)",
    "stiffness": "a number (/ (m0 Omega^2 R^4))",
    "inertia": "a number (/ (m0 R^2))",
    "mass": "a number (/ m0)",
    "per_angle": "a number (per rad)",
    "number": "a number",
}
_ANGULAR_UNITS = ("radian", "revolution", "degree", "turn", "cycle", "arcminute", "arcsecond")


#: the expected form of a value of each non-quantity kind, for error messages
_FORMS = {
    "number": "a number",
    "integer": "an integer",
    "name": "a name (a string)",
    "text": "a string",
    "path": "a file path (a string)",
    "integers": "a list of integers, e.g. [2, 2, 2]",
    "numbers": "a number or a list of numbers, e.g. [0.005, 0.0008]",
    "options": "a table of options, e.g. {steps = 504}",
    "bool": "true or false",
    "option": "a number, a string, a boolean or a list",
    "quantity_si": "a quantity string with its unit",
}

#: the quantity a reference scale is, with an example
_SCALE_FORMS = {
    "radius": ("m", "a length with its unit, e.g. '4.91 m'"),
    "rotor_speed": ("rad/s", "an angular velocity with its unit, e.g. '425 rpm'"),
    "mass_per_length": ("kg/m", "a mass per length with its unit, e.g. '6.46 kg/m'"),
}


def key_from_spec(spec: Any, default: Any = _MISSING) -> _Key:
    """The case-file form of an option declared with :func:`rotorlab.option` (its
    :class:`~rotorlab._fields.Spec`): the same kind (``part`` and ``any`` are read as
    generic options), range, choices and documentation."""
    kind = {"part": "option", "any": "option"}.get(spec.kind, spec.kind)
    return _Key(
        kind,
        default,
        spec.low,
        spec.high,
        strict_low=spec.low_open,
        strict_high=spec.high_open,
        choices=spec.choices,
        doc=spec.doc,
    )


def _expected(spec: _Key) -> str:
    if spec.kind in _QUANTITIES:
        form = f"{_NONDIM[spec.kind]} or a quantity string such as {_EXAMPLES[spec.kind]}"
    elif spec.kind == "quantity_si" and spec.doc:
        form = spec.doc
    else:
        form = _FORMS.get(spec.kind, spec.kind)
    return form + _range_text(spec)


def _range_text(spec: _Key) -> str:
    if spec.choices is not None:
        return f" (one of {', '.join(map(repr, spec.choices))})"
    if spec.low is not None and spec.high is not None:
        lo = "(" if spec.strict_low else "["
        hi = ")" if spec.strict_high else "]"
        return f" in {lo}{spec.low:g}, {spec.high:g}{hi}"
    if spec.low is not None:
        return f" {'>' if spec.strict_low else '>='} {spec.low:g}"
    if spec.high is not None:
        return f" {'<' if spec.strict_high else '<='} {spec.high:g}"
    return ""


def _show(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def _check_range(path: str, x: float | int, spec: _Key) -> float | int:
    bad = (
        (spec.low is not None and (x < spec.low or (spec.strict_low and x == spec.low)))
        or (spec.high is not None and (x > spec.high or (spec.strict_high and x == spec.high)))
        or (spec.choices is not None and x not in spec.choices)
    )
    if bad:
        raise _fail(path, f"got {x!r}; expected {_expected(spec)}")
    return x


def _plain_number(path: str, value: Any, spec: _Key) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
    x = float(value)
    if not math.isfinite(x):
        raise _fail(path, f"got {value!r}; expected a finite value, {_expected(spec)}")
    return x


def _pint_quantity(path: str, text: str, spec: _Key) -> Any:
    # start-up: pint (~0.7 s to import) only for a value written with a unit
    from rotorlab.units import ureg

    t = text.strip()
    if not t:
        raise _fail(path, f"got an empty string; expected {_expected(spec)}")
    if "," in t:
        raise _fail(
            path,
            f"cannot read {text!r}: a decimal comma? write a decimal point "
            f"({t.replace(',', '.')!r})",
        )
    try:
        q = ureg.Quantity(t)
    except Exception as exc:  # pint's parser raises many kinds (tokenize, syntax, ...)
        raise _fail(
            path,
            f"cannot read {text!r} as a quantity ({type(exc).__name__}); expected "
            f"{_expected(spec)}",
        ) from None
    if not hasattr(q, "magnitude") or not hasattr(q, "units"):
        raise _fail(path, f"cannot read {text!r} as a quantity; expected {_expected(spec)}")
    try:
        mag = float(np.real_if_close(np.asarray(q.magnitude, dtype=complex)))
    except (TypeError, ValueError, OverflowError):
        raise _fail(path, f"cannot read {text!r} as one number with a unit") from None
    if not math.isfinite(mag):
        raise _fail(path, f"got {text!r}; expected a finite value, {_expected(spec)}")
    return q


def _to_si(path: str, q: Any, unit: str, text: str, spec: _Key) -> float:
    import pint  # start-up: see _pint_quantity (q is a pint quantity already here)

    try:
        if unit == "rad/s":
            # Hz and 1/s are cycles per time (pint reads them as rad/s: 2 pi too small);
            # rpm, rad/s and deg/s carry their angle
            angular = any(
                any(a in str(unit_name) for a in _ANGULAR_UNITS) for unit_name, _ in q.unit_items()
            )
            si = float(q.to("1/s").magnitude)
            value = si if angular else 2.0 * math.pi * si
        else:
            value = float(q.to(unit).magnitude)
    except pint.DimensionalityError:
        raise _fail(
            path,
            f"{text!r} has the dimension {q.dimensionality}; expected {_expected(spec)}",
        ) from None
    except (TypeError, ValueError, OverflowError, AttributeError):
        raise _fail(path, f"cannot convert {text!r}; expected {_expected(spec)}") from None
    if not math.isfinite(value):
        raise _fail(path, f"got {text!r}; expected a finite value, {_expected(spec)}")
    return value


@attrs.frozen
class _Scales:
    """The blade's reference scales (SI), for dimensional blade values."""

    radius: float | None = None
    rotor_speed: float | None = None
    mass_per_length: float | None = None

    def divisor(self, ref: str) -> float | None:
        r, om, m0 = self.radius, self.rotor_speed, self.mass_per_length
        if ref == "radius":
            return r
        if ref == "rotor_speed":
            return om
        if ref == "mass_per_length":
            return m0
        if ref == "stiffness":
            return None if None in (r, om, m0) else m0 * om**2 * r**4
        if ref == "inertia":
            return None if None in (r, m0) else m0 * r**2
        raise AssertionError(ref)  # pragma: no cover

    def needs(self, ref: str) -> str:
        return {
            "radius": "blade.radius",
            "rotor_speed": "blade.rotor_speed",
            "mass_per_length": "blade.mass_per_length",
            "stiffness": "blade.radius, blade.rotor_speed and blade.mass_per_length",
            "inertia": "blade.radius and blade.mass_per_length",
        }[ref]


_NO_SCALES = _Scales()


def _value(path: str, value: Any, spec: _Key, scales: _Scales = _NO_SCALES) -> Any:
    """Read one value of kind ``spec.kind``, checked, converted to plain numbers."""
    kind = spec.kind
    if kind in ("number",) or kind in _QUANTITIES:
        if isinstance(value, str) and kind in _QUANTITIES:
            unit, ref = _QUANTITIES[kind]
            q = _pint_quantity(path, value, spec)
            si = _to_si(path, q, unit, value, spec)
            if ref is not None:
                div = scales.divisor(ref)
                if div is None:
                    raise _fail(
                        path,
                        f"{value!r} is dimensional: give {scales.needs(ref)} to make it "
                        f"nondimensional, or write {_NONDIM[kind]}",
                    )
                si = si / div
            return _check_range(path, si, spec)
        return _check_range(path, _plain_number(path, value, spec), spec)
    if kind == "integer":
        if isinstance(value, bool) or not isinstance(value, int):
            raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
        _check_range(path, value, spec)  # the int itself: the message shows 2, not 2.0
        return int(value)
    if kind in ("name", "text", "path"):
        if not isinstance(value, str):
            raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
        if kind == "name":
            if not value.strip():
                raise _fail(path, f"got an empty name; expected {_expected(spec)}")
            if spec.choices is not None and value not in spec.choices:
                close = difflib.get_close_matches(value, [str(c) for c in spec.choices], n=2)
                hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
                raise _fail(path, f"got {value!r}{hint} Expected {_expected(spec)}")
        return value
    if kind == "integers":
        items = value if isinstance(value, list) else None
        if items is None or not items:
            raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
        out = []
        for i, v in enumerate(items):
            if isinstance(v, bool) or not isinstance(v, int):
                raise _fail(f"{path}[{i}]", f"got {_show(v)}; expected an integer")
            _check_range(f"{path}[{i}]", v, spec)
            out.append(int(v))
        return out
    if kind == "numbers":
        items = value if isinstance(value, list) else [value]
        out = []
        for i, v in enumerate(items):
            p = f"{path}[{i}]" if isinstance(value, list) else path
            out.append(_check_range(p, _plain_number(p, v, spec), spec))
        return out
    if kind == "options":
        if not isinstance(value, dict):
            raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
        out = {}
        for k, v in value.items():
            out[k] = _option_value(f"{path}.{_q(k)}", v)
        return out
    if kind == "bool":
        if not isinstance(value, bool):
            raise _fail(path, f"got {_show(value)}; expected {_expected(spec)}")
        return value
    if kind == "option":
        return _option_value(path, value)
    if kind == "quantity_si":
        unit, form = _SCALE_FORMS[path.split(".")[-1]]
        if not isinstance(value, str):
            raise _fail(path, f"got {_show(value)}; expected {form}")
        q = _pint_quantity(path, value, attrs.evolve(spec, doc=form))
        x = _to_si(path, q, unit, value, attrs.evolve(spec, doc=form))
        if not x > 0:
            raise _fail(path, f"got {value!r}; expected a value > 0")
        return x
    raise AssertionError(kind)  # pragma: no cover


def _option_value(path: str, v: Any) -> Any:
    """An option of a part (solver, inflow, model ...): numbers, names, booleans, lists."""
    if isinstance(v, bool | str):
        return v
    if isinstance(v, int | float):
        if not math.isfinite(float(v)):
            raise _fail(path, f"got {v!r}; expected a finite number")
        return v
    if isinstance(v, list):
        return [_option_value(f"{path}[{i}]", x) for i, x in enumerate(v)]
    raise _fail(path, f"got {_show(v)}; expected a number, a string, a boolean or a list")


_BARE = re.compile(r"[A-Za-z0-9_-]+")


@functools.lru_cache(maxsize=4096)
def _toml_key(k: str) -> str:
    # speed: a parsed case file writes ~100 key paths (a few dozen distinct keys)
    return k if _BARE.fullmatch(k) else _toml_str(k)


def _toml_str(s: str) -> str:
    out = ['"']
    for ch in s:
        o = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif o < 0x20 or o == 0x7F:
            out.append(f"\\u{o:04X}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _plain(v: Any) -> Any:
    """A value as plain case data (numpy scalars as numbers, tuples as lists)."""
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, tuple):
        return [_plain(x) for x in v]
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


#: the types :func:`copy_data` returns as they are (immutable: ``copy.deepcopy`` does too)
_ATOMS = frozenset({str, int, float, bool, type(None)})


def copy_data(data: Any, memo: dict[int, Any] | None = None) -> Any:
    """``copy.deepcopy(data)`` of case data, faster.

    Speed: case data is tables (dicts), arrays (lists) and numbers or strings, copied here
    without ``deepcopy``'s dispatch per object (a parsed point of a sweep copies its data
    ~330 objects at a time).  The same result: a table or array met twice is copied once
    (the ``memo``, as deepcopy's: the tables and arrays are those of ``data``, alive for
    the whole copy), and any other object is left to ``copy.deepcopy`` with that memo (a
    ``dict`` subclass, a datetime, a tuple, a numpy number)."""
    cls = type(data)
    if cls in _ATOMS:
        return data
    if memo is None:
        memo = {}
    if cls is dict or cls is list:
        done = memo.get(id(data), _MISSING)
        if done is not _MISSING:
            return done
        if cls is list:
            out_list: list[Any] = []
            memo[id(data)] = out_list
            out_list.extend([copy_data(v, memo) for v in data])
            return out_list
        out: dict[Any, Any] = {}
        memo[id(data)] = out
        for k, v in data.items():
            out[copy_data(k, memo)] = copy_data(v, memo)
        return out
    return copy.deepcopy(data, memo)
