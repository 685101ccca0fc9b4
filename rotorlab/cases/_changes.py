"""Changes to case data by flat parameter names or dotted key paths: :func:`with_values`.

``mu``, ``cd0``, ``lag_frequency``, ``semichord`` (:func:`~rotorlab.cases.flat_path`) or
``trim.procedure``, ``solver.options.steps``.  Naming another part by its key
(``aerodynamics.model``, ``trim.inflow``, ``model.name`` ...) carries the options by the
one rule of :func:`rotorlab.registry.carry_part`, so a changed case file gives what the
same change made in Python gives.  The objects a change needs (the blade whose frequencies
are retargeted, the part whose options are carried) are read from the data by
:func:`rotorlab.cases._reading.read`.
"""

from __future__ import annotations

from typing import Any

import attrs

from rotorlab._fields import option_defaults, option_values
from rotorlab.cases._reading import _part, _registered, read
from rotorlab.cases._schema import FIXED_SECTIONS, PART_SECTIONS, SCALE_KEYS, STIFFNESSES
from rotorlab.cases._sweeps import FREQUENCY_PARAMETERS, _section, flat_path
from rotorlab.cases._values import CaseFileError, _plain, _show, copy_data
from rotorlab.cases._writing import blade_data
from rotorlab.periodic import DEFAULT_SOLVER
from rotorlab.registry import carry_part, get_registry

__all__ = ["PART_KEYS", "with_values"]

#: The keys that name a part, with the part's entry-point group and its options' place:
#: (section, key) -> (group, options: ``None`` for the section's own other keys, else the
#: key of the options table).
PART_KEYS: dict[tuple[str, str], tuple[str, str | None]] = {
    ("aerodynamics", "model"): ("rotorlab.aerodynamics", None),
    ("trim", "procedure"): ("rotorlab.trim", "procedure_options"),
    ("trim", "inflow"): ("rotorlab.inflow", "inflow_options"),
    ("trim", "solver"): ("rotorlab.periodic_solvers", "solver_options"),
    ("solver", "name"): ("rotorlab.periodic_solvers", "options"),
    ("body", "name"): ("rotorlab.bodies", None),
    ("inflow_dynamics", "name"): ("rotorlab.inflow_dynamics", None),
}


def with_values(data: dict, values: dict[str, Any]) -> dict:
    """A copy of case data with flat parameters or dotted key paths set.

    ``{"mu": 0.3, "lag_frequency": 0.7, "trim.procedure": "moment", "semichord": 0.03,
    "solver.options.steps": 504}``.  A target frequency of a ``uniform`` blade turns it
    into a ``frequencies`` blade with its current first rotating frequencies (on the
    analysis's basis, ``model.basis``) and the new target.  A key that names a part
    (``aerodynamics.model``, ``trim.procedure``, ``trim.inflow``, ``trim.solver``,
    ``solver.name``, ``model.name``) replaces the part by the carry-options rule.
    """
    out = copy_data(data)
    for name, value in values.items():
        section, key = flat_path(out, name)
        sec = out.setdefault(section, {})
        if not isinstance(sec, dict):
            raise CaseFileError(f"{section}: expected a table, got {_show(sec)}", key=section)
        if name == "semichord":
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise CaseFileError(
                    f"semichord: got {_show(value)}; expected a number (/ R)", key="semichord"
                )
            value = 2.0 * float(value)
        if name in FREQUENCY_PARAMETERS:
            _retarget(out, FREQUENCY_PARAMETERS[name], value)
            continue
        if section == "blade" and sec.get("kind") == "frequencies" and key not in _TARGET_KEYS:
            # a sectional value changes the blade, its stiffnesses kept (what
            # RotorCase.with_overrides does): the blade in its stiffness form first
            sec = _as_stiffnesses(out)
        if (section, key) == ("blade", "kind"):
            _carry_blade(out, value)
        elif (section, key) in PART_KEYS:
            _carry_part(out, section, key, value)
        elif (section, key) == ("model", "name"):
            _carry_model(out, value)
        elif "." in key:  # an option inside a table: solver.options.steps
            table, _, option = key.partition(".")
            sub = sec.setdefault(table, {})
            if not isinstance(sub, dict):
                raise CaseFileError(f"{section}.{table}: expected a table", key=name)
            sub[option] = _plain(value)
        else:
            sec[key] = _plain(value)
    return out


def _part_data(part: Any, options_key: str | None) -> dict[str, Any]:
    """The options a part sets (those not at its class's default), as case data."""
    defaults = option_defaults(type(part))
    # a default is compared as the field holds it (its converter applied: the indicial
    # function "leishman-beddoes" is held as an IndicialFunction)
    converters = {f.name: f.converter for f in attrs.fields(type(part)) if f.converter}
    out = {}
    for k, v in option_values(part).items():
        if v is None:
            continue  # not given: the part's own choice (TOML has no null)
        if k in defaults:
            try:
                default = defaults[k]
                if k in converters:
                    default = converters[k](default)
                if bool(default == v):
                    continue
            except Exception:  # noqa: BLE001 - arrays: written
                pass
        out[k] = _plain(v)
    return out


def _current_name(sec: dict, section: str, key: str) -> str:
    """The name of the part a section holds (its default when the key is not given)."""
    if key in sec and sec[key] is not None:
        return sec[key]
    if section in PART_SECTIONS:
        return PART_SECTIONS[section][2]
    default = FIXED_SECTIONS[section]()[key].default
    return DEFAULT_SOLVER if default is None else default


def _carry_part(out: dict, section: str, key: str, spec: Any) -> None:
    """``section.key = spec`` (a part's name) with the options carried over from the
    current part (:func:`rotorlab.registry.carry_part`)."""
    group, options_key = PART_KEYS[(section, key)]
    _registered(f"{section}.{key}", group, spec, "<change>")
    sec = out[section]
    if key not in sec and options_key is None and not any(sec):
        out[section] = {key: spec}  # a new optional part section ([body]): nothing to carry
        return
    given = sec.get(options_key, {}) if options_key else {k: v for k, v in sec.items() if k != key}
    path = f"{section}.{options_key}" if options_key else section
    current = _part(path, group, _current_name(sec, section, key), given, "<change>", path)
    new = carry_part(get_registry(group), current, spec)
    written = _part_data(new, options_key)
    if options_key:
        sec[key] = spec
        sec[options_key] = written
    else:
        out[section] = {key: spec, **written}


def _carry_blade(out: dict, kind: Any) -> None:
    """``blade.kind = kind``: a registered blade by the carry-options rule (the case's own
    class keeps the case's blade as it is written); ``tabulated`` starts a table section
    (its ``file`` is the next change) keeping the reference scales."""
    old = _section(out, "blade")
    if kind == "tabulated":
        out["blade"] = {"kind": kind, **{k: v for k, v in old.items() if k in SCALE_KEYS}}
        return
    reg = get_registry("rotorlab.blades")
    cls = _registered("blade.kind", "rotorlab.blades", kind, "<change>")
    current = read({k: v for k, v in out.items() if k != "sweep"})["case"].blade
    if type(current) is cls:
        return
    new = carry_part(reg, current, kind)
    out["blade"] = {"kind": kind, **_part_data(new, None)}


def _carry_model(out: dict, name: Any) -> None:
    """``model.name = name`` with the model's options and mode counts carried over by the
    rule of :meth:`rotorlab.analysis.AnalysisSettings.with_model`."""
    _registered("model.name", "rotorlab.models", name, "<change>")
    settings = read({k: v for k, v in out.items() if k != "sweep"})["settings"]
    new = settings.with_model(name)
    sec = out.setdefault("model", {})
    sec["name"] = name
    sec["options"] = {k: _plain(v) for k, v in new.model_options.items()}
    if new.modes is None:
        sec.pop("modes", None)
    else:
        sec["modes"] = list(new.modes)


#: the keys of a ``frequencies`` blade that are not sectional values
_TARGET_KEYS = ("kind", "basis", *STIFFNESSES, *SCALE_KEYS)


def _as_stiffnesses(out: dict) -> dict:
    """The ``frequencies`` blade of ``out`` rewritten in the ``uniform`` form (the same
    blade: its stiffnesses as found), its reference scales kept; returns the section."""
    blade = read({k: v for k, v in out.items() if k != "sweep"})["case"].blade
    old = _section(out, "blade")
    out["blade"] = {**blade_data(blade), **{k: v for k, v in old.items() if k in SCALE_KEYS}}
    return out["blade"]


def _retarget(out: dict, family: str, target: Any) -> None:
    """The blade of ``out`` rebuilt by :meth:`~rotorlab.blade.Blade.with_rotating_frequencies`
    so that its first rotating ``family`` frequency on the analysis's basis
    (``model.basis``) is ``target``, the other families' stiffness kept: the blade is
    written with its stiffnesses (a ``uniform`` blade), so it is the blade the Python
    ``Analysis.case_for`` builds, to the last bit."""
    if isinstance(target, bool) or not isinstance(target, int | float):
        raise CaseFileError(
            f"{family}_frequency: got {_show(target)}; expected a number (per rev)",
            key=f"{family}_frequency",
        )
    cf = read({k: v for k, v in out.items() if k != "sweep"})
    blade = cf["case"].blade.with_rotating_frequencies(
        basis=cf["settings"].basis, **{family: float(target)}
    )
    old = _section(out, "blade")
    out["blade"] = {**blade_data(blade), **{k: v for k, v in old.items() if k in SCALE_KEYS}}
