"""The one declaration of a part's options: :func:`option` fields and what is read from them.

Every part of rotorlab (each blade, aerodynamics, inflow model, trim procedure, periodic
solver and aeroelastic model, built-in or plugin) is an attrs class whose *init fields are
its options*.  A field declared with :func:`option` carries, besides its default, a
:class:`Spec`: the kind of value (``number``, ``integer``, ``angle``, ``length``,
``frequency`` ...), its range with open or closed ends, its allowed values, a line of
documentation, and whether ``None`` is allowed.  From that one declaration come

* the validation (an :class:`~rotorlab.errors.InputError` naming the option, the value and
  what was expected, raised by the field's converter before anything is computed),
* the repr, ``attrs.evolve`` and equality (attrs),
* the option list of a part and its values (:func:`option_fields`, :func:`option_values`),
  which the registry, the carry-options rule (:func:`rotorlab.registry.carry_part`), the
  case-file schema (:mod:`rotorlab.cases`) and the command line read,
* the case-file form of each value: a ``length`` may be written ``"0.27 m"``, an ``angle``
  ``"8.2 deg"`` (:mod:`rotorlab.cases` converts with the kind's unit).

A size a user can give (a step count, a basis, a number of samples) is declared with an
upper bound, which is checked before any allocation.

>>> import attrs
>>> @attrs.frozen
... class Example:
...     steps: int = option(252, kind="integer", low=1, high=100_000, doc="steps per period")
...     gain: float = option(0.5, low=0.0, high=1.0, low_open=True)
>>> Example(steps=10)
Example(steps=10, gain=0.5)
>>> Example(gain=0.0)
Traceback (most recent call last):
...
rotorlab.errors.InputError: gain must lie in (0, 1], got 0.0
>>> sorted(option_fields(Example))
['gain', 'steps']

Plain attrs fields (``attrs.field`` without :func:`option`) are options too: their kind is
``any`` (no check beyond the class's own validators), which is how a plugin can start.
This module is ground level: it imports attrs, numpy, :mod:`rotorlab.errors` and
:mod:`rotorlab._checks` only.
"""

from __future__ import annotations

import difflib
import math
import weakref
from collections.abc import Callable
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import _show_int
from rotorlab.errors import InputError, UnknownOptionError

__all__ = [
    "KINDS",
    "NUMERIC_KINDS",
    "Spec",
    "evolve_options",
    "option",
    "option_defaults",
    "option_fields",
    "option_values",
    "spec_of",
]

#: Metadata key of the :class:`Spec` on an attrs field.
META = "rotorlab"

#: Kinds of real numbers, with the nondimensional form a plain number is read in.  The case
#: file also accepts a quantity string of the kind's dimension (:mod:`rotorlab.cases`).
NUMERIC_KINDS: dict[str, str] = {
    "number": "a number",
    "angle": "an angle (rad)",
    "length": "a length (/ R)",
    "frequency": "a frequency (per rev)",
    "stiffness": "a stiffness (/ (m0 Omega^2 R^4))",
    "inertia": "a mass moment of inertia per length (/ (m0 R^2))",
    "mass": "a mass per length (/ m0)",
    "per_angle": "a number per angle (per rad)",
}

#: Every kind and the form of its value, for messages and docs.
KINDS: dict[str, str] = {
    **NUMERIC_KINDS,
    "integer": "an integer",
    "bool": "true or false",
    "name": "a name (a string)",
    "text": "a string",
    "path": "a file path (a string)",
    "integers": "a list of integers, e.g. [2, 2, 2]",
    "numbers": "a list of numbers, e.g. [0.005, 0.0008]",
    "part": "a part given by name, class or instance",
    "any": "a value",
}


def _g(x: float) -> str:
    return f"{x:g}" if isinstance(x, float) else str(x)


@attrs.frozen
class Spec:
    """What one option is: its kind, range, allowed values and documentation.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    low, high : float or None
        Range of a numeric value (of every item of a list kind); None: unbounded.
    low_open, high_open : bool
        Whether the range's end is excluded.
    choices : tuple or None
        The allowed values (names, or numbers such as F in {-1, 0, 1}).
    doc : str
        One line: what the option is, with its unit.
    optional : bool
        ``None`` is allowed (meaning "not given": the part's own choice).
    option : bool
        False for an init field that is not a user option (the inputs a model is built
        from, a blade's dimensional reference scales).
    """

    kind: str = "any"
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    choices: tuple[Any, ...] | None = None
    doc: str = ""
    optional: bool = False
    option: bool = True

    def __attrs_post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown option kind {self.kind!r}; one of {', '.join(KINDS)}")

    # -- text ------------------------------------------------------------------------------
    def range_text(self) -> str:
        """`` in [0.1, 20]``, `` > 0``, `` (one of -1, 0, 1)`` or ``""``."""
        if self.choices is not None:
            return f" (one of {', '.join(map(repr, self.choices))})"
        lo, hi = self.low, self.high
        if lo is not None and hi is not None:
            a = "(" if self.low_open else "["
            b = ")" if self.high_open else "]"
            return f" in {a}{_g(lo)}, {_g(hi)}{b}"
        if lo is not None:
            return f" {'>' if self.low_open else '>='} {_g(lo)}"
        if hi is not None:
            return f" {'<' if self.high_open else '<='} {_g(hi)}"
        return ""

    def expected(self) -> str:
        """What a value must be, e.g. ``"a number in [0.1, 20]"``."""
        text = KINDS[self.kind] + self.range_text()
        return text + (" or None" if self.optional else "")

    # -- checking --------------------------------------------------------------------------
    def _out_of_range(self, x: float) -> bool:
        lo, hi = self.low, self.high
        return bool(
            (lo is not None and (x < lo or (self.low_open and x == lo)))
            or (hi is not None and (x > hi or (self.high_open and x == hi)))
        )

    def _range_error(self, name: str, x: Any) -> InputError:
        if self.choices is not None:
            return InputError(
                f"{name} must be one of {', '.join(map(repr, self.choices))}, got {x!r}",
                parameter=name,
                value=x,
            )
        lo, hi = self.low, self.high
        if lo is not None and hi is not None:
            text = f"must lie{self.range_text()}"
        else:
            text = f"must be{self.range_text()}"
        shown = _show_int(x) if isinstance(x, int) else repr(x)  # not 5000 digits
        return InputError(f"{name} {text}, got {shown}", parameter=name, value=x)

    def _number(self, name: str, value: Any) -> float:
        if isinstance(value, str | bytes):
            raise InputError(
                f"{name} must be {KINDS[self.kind]}, got the text {value!r}", parameter=name
            )
        if isinstance(value, bool | np.bool_):
            raise InputError(f"{name} must be {KINDS[self.kind]}, got {value!r}", parameter=name)
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError, OverflowError):
            raise InputError(
                f"{name} must be {KINDS[self.kind]}, got {value!r}", parameter=name
            ) from None
        if arr.ndim != 0:
            raise InputError(
                f"{name} must be one number, got an array of shape {arr.shape}", parameter=name
            )
        x = float(arr)
        if not math.isfinite(x):
            raise InputError(f"{name} must be finite, got {value!r}", parameter=name)
        return x

    def _integer(self, name: str, value: Any) -> int:
        if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer):
            raise InputError(f"{name} must be an integer, got {value!r}", parameter=name)
        return int(value)

    def _scalar(self, name: str, value: Any) -> Any:
        kind = self.kind
        if kind in NUMERIC_KINDS:
            x: Any = self._number(name, value)
        elif kind == "integer":
            x = self._integer(name, value)
        elif kind == "bool":
            if not isinstance(value, bool | np.bool_):
                raise InputError(f"{name} must be true or false, got {value!r}", parameter=name)
            return bool(value)
        elif kind in ("name", "text", "path"):
            if not isinstance(value, str):
                raise InputError(f"{name} must be {KINDS[kind]}, got {value!r}", parameter=name)
            if kind == "name" and not value.strip():
                raise InputError(f"{name} must be a name, got an empty string", parameter=name)
            if self.choices is not None and value not in self.choices:
                close = difflib.get_close_matches(value, [str(c) for c in self.choices], n=2)
                hint = f" (did you mean {' or '.join(map(repr, close))}?)" if close else ""
                raise InputError(
                    f"{name} must be one of {', '.join(map(repr, self.choices))}, got "
                    f"{value!r}{hint}",
                    parameter=name,
                    value=value,
                )
            return value
        else:
            return value
        if self.choices is not None:
            if x not in self.choices:
                raise self._range_error(name, value)
        elif self._out_of_range(x):
            raise self._range_error(name, x)
        return x

    def convert(self, name: str, value: Any) -> Any:
        """``value`` checked and converted (floats, ints, tuples of them); an
        :class:`~rotorlab.errors.InputError` naming ``name``, the value and what was
        expected otherwise."""
        if value is None and self.optional:
            return None
        if self.kind in ("integers", "numbers"):
            if isinstance(value, str | bytes):
                raise InputError(
                    f"{name} must be {KINDS[self.kind]}, got the text {value!r}", parameter=name
                )
            try:
                items = list(value)
            except TypeError:
                items = [value]
            item = attrs.evolve(self, kind="integer" if self.kind == "integers" else "number")
            return tuple(item._scalar(f"{name}[{i}]", v) for i, v in enumerate(items))
        return self._scalar(name, value)


def _converter(
    spec: Spec, extra: Callable[[Any], Any] | None, check: Callable[..., Any] | None
) -> attrs.Converter:
    if check is not None:

        def convert_own(value: Any, self_: Any, field: attrs.Attribute) -> Any:
            if extra is not None:
                value = extra(value)
            if value is None and spec.optional:
                return None
            return check(type(self_).__name__, field.name, value)

        return attrs.Converter(convert_own, takes_self=True, takes_field=True)

    def convert(value: Any, field: attrs.Attribute) -> Any:
        if extra is not None:
            value = extra(value)
        return spec.convert(field.name, value)

    return attrs.Converter(convert, takes_field=True)


def option(
    default: Any = attrs.NOTHING,
    *,
    kind: str = "number",
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
    choices: tuple[Any, ...] | None = None,
    doc: str = "",
    optional: bool = False,
    factory: Callable[[], Any] | None = None,
    converter: Callable[[Any], Any] | None = None,
    check: Callable[[str, str, Any], Any] | None = None,
    validator: Any = None,
    is_option: bool = True,
    **field_kw: Any,
) -> Any:
    """An attrs field that is one option of a part (see the module docstring).

    Parameters
    ----------
    default
        The default value (omit for a required option); ``factory`` for a mutable one.
    kind, low, high, low_open, high_open, choices, doc, optional
        The :class:`Spec` (range ends are closed unless ``*_open``).
    converter
        Applied before the check (e.g. a tuple converter of a list kind's items).
    check
        ``check(owner, name, value) -> value`` in place of the :class:`Spec`'s own check,
        for a class whose values have a shared validator with its own messages (the
        blades' sectional values, :func:`rotorlab.blade.sections.validate_sections`, which
        reads the same specs).
    validator
        Further attrs validators (cross-field checks belong in ``__attrs_post_init__``).
    is_option
        False for an init field that is not a user option (:attr:`Spec.option`).
    **field_kw
        Passed to :func:`attrs.field` (``eq``, ``repr``, ``kw_only`` ...).
    """
    spec = Spec(
        kind=kind,
        low=low,
        high=high,
        low_open=low_open,
        high_open=high_open,
        choices=tuple(choices) if choices is not None else None,
        doc=doc,
        optional=optional,
        option=is_option,
    )
    metadata = dict(field_kw.pop("metadata", {}) or {})
    metadata[META] = spec
    kw: dict[str, Any] = dict(field_kw)
    if factory is not None:
        kw["factory"] = factory
    elif default is not attrs.NOTHING:
        kw["default"] = default
    if kind == "part":
        if converter is not None:
            kw["converter"] = converter
    else:
        kw["converter"] = _converter(spec, converter, check)
    if validator is not None:
        kw["validator"] = validator
    return attrs.field(metadata=metadata, **kw)


def spec_of(field: attrs.Attribute) -> Spec:
    """The :class:`Spec` of an attrs field (kind ``any`` for a plain ``attrs.field``)."""
    spec = field.metadata.get(META)
    return spec if isinstance(spec, Spec) else Spec()


def _class(obj: Any) -> type:
    return obj if isinstance(obj, type) else type(obj)


#: option_fields' answer by class, with the attrs fields (``cls.__attrs_attrs__``, an
#: immutable tuple) it was read from: the answer holds while the class has those fields
_OPTION_FIELDS: weakref.WeakKeyDictionary[type, tuple[Any, dict[str, attrs.Attribute]]] = (
    weakref.WeakKeyDictionary()
)


def option_fields(obj: Any) -> dict[str, attrs.Attribute]:
    """The option fields of an attrs part class or instance: name -> field (init fields,
    not private, not declared ``is_option=False``).  ``{}`` for a class that is not attrs."""
    cls = _class(obj)
    if not attrs.has(cls):
        return {}
    fields = attrs.fields(cls)
    # speed: a parsed case file asks ~17 times for the options of a few part classes;
    # the answer is kept per class and used again while the class has the same fields
    try:
        known = _OPTION_FIELDS.get(cls)
    except TypeError:  # not weakly referenceable
        known = None
    if known is not None and known[0] is fields:
        return dict(known[1])
    out = {}
    for f in fields:
        if not f.init or f.name.startswith("_") or not spec_of(f).option:
            continue
        out[f.alias or f.name] = f
    try:
        _OPTION_FIELDS[cls] = (fields, out)
    except TypeError:
        pass
    return dict(out)


def option_values(obj: Any) -> dict[str, Any]:
    """The options of a part instance and their current values."""
    return {name: getattr(obj, f.name) for name, f in option_fields(obj).items()}


def option_defaults(cls: type) -> dict[str, Any]:
    """The default of every option of a part class that has one (a default computed from
    the other options, ``attrs.Factory(..., takes_self=True)``, is left out)."""
    out = {}
    for name, f in option_fields(cls).items():
        if f.default is attrs.NOTHING:
            continue
        if isinstance(f.default, attrs.Factory):  # type: ignore[arg-type]
            if not f.default.takes_self:
                out[name] = f.default.factory()
        else:
            out[name] = f.default
    return out


def evolve_options(obj: Any, changes: dict[str, Any], *, what: str | None = None) -> Any:
    """A copy of the part ``obj`` with some options changed (``attrs.evolve``), after
    refusing names that are no option of it.

    Raises
    ------
    UnknownOptionError
        Listing the options the part takes (with close matches).
    """
    if not changes:
        return obj
    fields = option_fields(obj)
    unknown = [k for k in changes if k not in fields]
    if unknown:
        raise unknown_options(unknown, list(fields), what or type(obj).__name__)
    return attrs.evolve(obj, **changes)


def unknown_options(unknown: list[str], accepted: list[str], what: str) -> UnknownOptionError:
    """The :class:`~rotorlab.errors.UnknownOptionError` for ``unknown`` options of ``what``."""
    hints = []
    for u in unknown:
        close = difflib.get_close_matches(u, accepted, n=1)
        hints.append(repr(u) + (f" (did you mean {close[0]!r}?)" if close else ""))
    return UnknownOptionError(
        f"unknown option(s) {', '.join(hints)} for {what}; it accepts: "
        f"{', '.join(accepted) or 'no options'}",
        parameter=unknown[0],
        accepted=list(accepted),
    )
