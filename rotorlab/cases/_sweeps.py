"""Flat parameter names and the ``[sweep]`` section.

A case's parameters have flat names (``mu``, ``cd0``, ``lag_frequency``, ``semichord``:
:func:`sweep_parameter_names`, :func:`flat_path`); a ``[sweep]`` section is a grid of
them (:class:`SweepSpec`, :func:`parse_sweep`).  Changing case data by these names is
:mod:`rotorlab.cases._changes`.
"""

from __future__ import annotations

import difflib
import itertools
import math
from typing import Any

import attrs
import numpy as np

from rotorlab.cases._schema import (
    BLADE_FORMS,
    FIXED_SECTIONS,
    PART_SECTIONS,
    SCALE_KEYS,
    SECTIONS,
    STIFFNESSES,
    _scales,
    blade_keys,
    keys_of_class,
    unknown_key,
)
from rotorlab.cases._values import (
    _NO_SCALES,
    CaseFileError,
    _check_range,
    _fail,
    _Key,
    _plain_number,
    _q,
    _show,
    _value,
    copy_data,
)
from rotorlab.errors import PluginError
from rotorlab.registry import get_registry

__all__ = [
    "FREQUENCY_PARAMETERS",
    "MAX_SWEEP_POINTS",
    "SWEEP_KINDS",
    "SweepSpec",
    "flat_path",
    "parse_sweep",
    "sweep_parameter_names",
]

#: What a sweep point computes.
SWEEP_KINDS = ("stability", "response", "trim", "modes")
#: Named sweep parameters that rebuild the blade from target first rotating frequencies
#: (:meth:`rotorlab.blade.Blade.with_rotating_frequencies`) -> the blade key.
FREQUENCY_PARAMETERS = {
    "flap_frequency": "flap",
    "lag_frequency": "lag",
    "torsion_frequency": "torsion",
}
#: Largest number of points a ``[sweep]`` section may describe.
MAX_SWEEP_POINTS = 100_000


@attrs.frozen(kw_only=True)
class SweepSpec:
    """The ``[sweep]`` section: what each point computes and the grid of parameter values.

    Attributes
    ----------
    kind : str
        ``"stability"``, ``"response"``, ``"trim"`` or ``"modes"``.
    parameters : dict
        Parameter name -> tuple of plain values (nondimensional, angles in rad), in the
        order of the file; the grid is their Cartesian product, the last varying fastest.
    """

    kind: str = "stability"
    parameters: dict[str, tuple[float, ...]] = attrs.field(factory=dict)

    def points(self) -> list[dict[str, float]]:
        """The grid: one ``{name: value}`` per point."""
        names = list(self.parameters)
        if not names:
            return []
        return [
            dict(zip(names, combo, strict=True))
            for combo in itertools.product(*(self.parameters[n] for n in names))
        ]

    @property
    def size(self) -> int:
        return math.prod(len(v) for v in self.parameters.values()) if self.parameters else 0


# --------------------------------------------------------------------------------------
# flat names
# --------------------------------------------------------------------------------------
def _section(data: dict, name: str) -> dict:
    sec = data.get(name, {})
    return sec if isinstance(sec, dict) else {}


def _aero_class(data: dict) -> Any:
    group, key, default = PART_SECTIONS["aerodynamics"]
    try:
        return get_registry(group).get(_section(data, "aerodynamics").get(key, default))
    except PluginError:
        return None


def sweep_parameter_names(data: dict) -> dict[str, tuple[str, str]]:
    """Every flat parameter name of a case (its data) -> (section, key) it sets.

    The fields of ``[rotor]`` and ``[flight]`` (``mu``, ``C_W``, ``lock_number`` ...),
    ``damping_flap``, ``damping_lag``, ``damping_torsion``, the options of the
    aerodynamics (``cd0``, ``lift_slope`` ...), the blade's keys (``chord``, ``I_m2``, the
    stiffnesses of a uniform blade ...), ``semichord`` (sets ``blade.chord = 2 b``) and the
    target frequencies ``flap_frequency``, ``lag_frequency``, ``torsion_frequency`` (the
    blade rebuilt by :meth:`~rotorlab.blade.Blade.with_rotating_frequencies`).
    """
    names: dict[str, tuple[str, str]] = {}
    names.update({k: ("rotor", k) for k in FIXED_SECTIONS["rotor"]()})
    names.update({k: ("flight", k) for k in FIXED_SECTIONS["flight"]()})
    names.update({f"damping_{k}": ("damping", k) for k in FIXED_SECTIONS["damping"]()})
    aero = _aero_class(data)
    if aero is not None:
        names.update({k: ("aerodynamics", k) for k in keys_of_class(aero)})
    kind = _section(data, "blade").get("kind")
    if kind in ("frequencies", "uniform"):
        for k in blade_keys(kind):
            if k not in ("kind", "basis", *SCALE_KEYS, *STIFFNESSES):
                names[k] = ("blade", k)
        names["semichord"] = ("blade", "chord")
        names.update({p: ("blade", fam) for p, fam in FREQUENCY_PARAMETERS.items()})
    elif kind == "tabulated":
        names["precone"] = ("blade", "precone")
    elif isinstance(kind, str) and kind not in BLADE_FORMS:
        try:
            keys = blade_keys(kind)
        except Exception:  # an unknown blade: its keys are reported by parse()
            keys = {}
        names.update({k: ("blade", k) for k in keys if k != "kind"})
    return names


def flat_path(data: dict, name: str) -> tuple[str, str]:
    """(section, key) of a flat parameter name (see :func:`sweep_parameter_names`) or a
    dotted key path (``trim.procedure``, ``solver.options.steps``: the key is the rest).

    Raises
    ------
    CaseFileError
        For a name that is no parameter of the case, with the close matches.
    """
    if "." in name:
        section, _, key = name.partition(".")
        if section not in SECTIONS or not key:
            raise CaseFileError(
                f"{name}: unknown section {section!r}; expected one of {', '.join(SECTIONS)}",
                key=name,
            )
        return section, key
    names = sweep_parameter_names(data)
    if name not in names:
        close = difflib.get_close_matches(name, sorted(names), n=3)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise CaseFileError(
            f"unknown case parameter {name!r}{hint} Known: {', '.join(sorted(names))}",
            key=name,
        )
    return names[name]


# --------------------------------------------------------------------------------------
# the [sweep] section
# --------------------------------------------------------------------------------------
def _sweep_values(path: str, spec: Any, source: str) -> list[Any]:
    if isinstance(spec, str) and spec.count(":") == 2:
        parts = spec.split(":")
        try:
            start, stop, step = (float(p) for p in parts)
        except ValueError:
            raise _fail(
                path, f"cannot read {spec!r}; expected START:STOP:STEP numbers", source
            ) from None
        return _grid(path, start, stop, step, None, source)
    if isinstance(spec, dict):
        for k in spec:
            if k not in ("start", "stop", "step", "num"):
                raise unknown_key(f"{path}.{_q(k)}", k, ["start", "stop", "step", "num"], source)
        if "start" not in spec or "stop" not in spec or ("step" in spec) == ("num" in spec):
            raise _fail(
                path,
                f"got {_show(spec)}; expected {{start = ..., stop = ..., step = ...}} or "
                "{start = ..., stop = ..., num = ...}",
                source,
            )
        nums = {}
        for k, v in spec.items():
            if k == "num":
                if isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= MAX_SWEEP_POINTS:
                    raise _fail(
                        f"{path}.num",
                        f"got {_show(v)}; expected an integer in [1, {MAX_SWEEP_POINTS}]",
                        source,
                    )
                nums[k] = v
            else:
                nums[k] = _plain_number(f"{path}.{k}", v, _Key("number"))
        return _grid(path, nums["start"], nums["stop"], nums.get("step"), nums.get("num"), source)
    items = spec if isinstance(spec, list) else [spec]
    if not items:
        raise _fail(path, "an empty list; expected at least one value", source)
    if len(items) > MAX_SWEEP_POINTS:
        raise _fail(path, f"{len(items)} values; expected at most {MAX_SWEEP_POINTS}", source)
    return items


def _grid(path, start, stop, step, num, source) -> list[float]:
    for k, v in (("start", start), ("stop", stop), ("step", step)):
        if v is not None and not math.isfinite(v):
            raise _fail(f"{path}.{k}", f"got {v!r}; expected a finite number", source)
    if stop < start:
        raise _fail(path, f"stop = {stop:g} < start = {start:g}; expected stop >= start", source)
    if num is not None:
        return [float(x) for x in np.round(np.linspace(start, stop, num), 12)]
    if not step > 0:
        raise _fail(f"{path}.step", f"got {step!r}; expected a step > 0", source)
    count = (stop - start) / step
    if not math.isfinite(count) or count + 1 > MAX_SWEEP_POINTS:
        raise _fail(path, f"more than {MAX_SWEEP_POINTS} points; use a coarser step", source)
    n = math.floor(count + 1e-9) + 1
    return [float(x) for x in np.round(start + step * np.arange(n), 12)]


def _key_spec(data: dict, section: str, key: str) -> _Key | None:
    """The key spec of a flat parameter's section key, for converting sweep values."""
    if section == "blade":
        kind = _section(data, "blade").get("kind")
        try:
            return blade_keys(kind).get(key) if isinstance(kind, str) else None
        except Exception:  # an unknown blade: reported by parse()
            return None
    if section == "aerodynamics":
        aero = _aero_class(data)
        return keys_of_class(aero).get(key) if aero is not None else None
    keys = FIXED_SECTIONS.get(section)
    return keys().get(key) if keys is not None else None


def parse_sweep(given: dict, data: dict, source: str) -> tuple[SweepSpec, dict]:
    """The :class:`SweepSpec` of a ``[sweep]`` section of the case ``data``."""
    kind = given.get("kind", "stability")
    if kind not in SWEEP_KINDS:
        close = difflib.get_close_matches(str(kind), SWEEP_KINDS, n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise _fail(
            "sweep.kind",
            f"got {_show(kind)}{hint} Expected one of {', '.join(SWEEP_KINDS)}",
            source,
        )
    names = sweep_parameter_names(data)
    blade = data.get("blade", {})
    scales = _scales(blade, source) if isinstance(blade, dict) else _NO_SCALES
    params: dict[str, tuple[float, ...]] = {}
    total = 1
    for name, spec in given.items():
        if name == "kind":
            continue
        path = f"sweep.{_q(name)}"
        if name not in names:
            close = difflib.get_close_matches(name, sorted(names), n=3)
            hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
            raise _fail(
                path,
                f"unknown sweep parameter{hint} Known: kind, {', '.join(sorted(names))}",
                source,
            )
        section, key = names[name]
        kspec = _key_spec(data, section, key)
        if name in FREQUENCY_PARAMETERS:
            kspec = blade_keys("frequencies")[key]
        # the key of one value (a list key's element is a number): made once per parameter
        one = None
        if kspec is not None:
            one = attrs.evolve(kspec, kind="number" if kspec.kind == "numbers" else kspec.kind)
        values = []
        for i, v in enumerate(_sweep_values(path, spec, source)):
            p = f"{path}[{i}]"
            if name == "semichord":
                half = _Key("number", low=0.0, high=0.25, strict_low=True)
                values.append(_check_range(p, _plain_number(p, v, half), half))
                continue
            if one is None:
                values.append(_plain_number(p, v, _Key("number")))
                continue
            values.append(_value(p, v, one, scales if one.kind != "integer" else _NO_SCALES))
        total *= len(values)
        if total > MAX_SWEEP_POINTS:
            raise _fail("sweep", f"the grid has more than {MAX_SWEEP_POINTS} points", source)
        params[name] = tuple(values)
    return SweepSpec(kind=kind, parameters=params), copy_data(given)
