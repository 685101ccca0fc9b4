"""Writing a case file: objects -> case data -> TOML text (the way back of
:mod:`rotorlab.cases._reading`).

:func:`case_to_dict` and :func:`settings_to_dict` describe a
:class:`~rotorlab.parameters.RotorCase` and an :class:`~rotorlab.analysis.AnalysisSettings`
built in Python as case data, so that ``parse`` of it gives the same objects (the same
numbers, bit for bit): a sweep of a Python-built analysis runs the same case its folder's
``case.toml`` holds.
"""

from __future__ import annotations

import math
from typing import Any

from rotorlab._fields import option_fields, option_values
from rotorlab.cases._schema import TRIM_NUMERICS
from rotorlab.cases._values import FORMAT, CaseFileError, _plain, _show, _toml_key, _toml_str
from rotorlab.registry import get_registry

__all__ = ["case_to_dict", "dumps", "settings_to_dict"]


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        text = repr(v)
        return text if any(c in text for c in ".en") else text + ".0"
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    raise CaseFileError(f"cannot write {_show(v)} to TOML")


def dumps(data: dict) -> str:
    """TOML text of case data: each top-level table a ``[section]``, tables inside it
    inline (``mu = {start = 0.0, stop = 0.4, step = 0.05}``), so every key keeps its
    order -- the order of the sweep parameters is the order of the grid.

    ``loads(dumps(cf.data)).data == cf.data`` for every valid case.
    """
    lines: list[str] = []
    scalars = {k: v for k, v in data.items() if not isinstance(v, dict)}
    for k, v in scalars.items():
        lines.append(f"{_toml_key(k)} = {_toml_value(v)}")
    for name, table in data.items():
        if not isinstance(table, dict):
            continue
        if lines:
            lines.append("")
        lines.append(f"[{_toml_key(name)}]")
        for k, v in table.items():
            lines.append(f"{_toml_key(k)} = {_toml_value(v)}")
    return "\n".join(lines) + "\n"


def _registered_name(group: str, part: Any, key: str) -> str:
    name = get_registry(group).name_of(part)
    if name is None:
        raise CaseFileError(
            f"{key}: {type(part).__name__} is not registered; a case file names its parts",
            key=key,
        )
    return name


def _options(part: Any, key: str) -> dict[str, Any]:
    """Every option of ``part`` as plain data (None, "not given", is left out: TOML has no
    null; a value TOML cannot hold is an error)."""
    fields = option_fields(part)
    out = {}
    for k, v in option_values(part).items():
        if v is None:
            continue
        v = _by_name(fields[k], v)
        v = _plain(v)
        if not _writable(v):
            raise CaseFileError(
                f"{key}.{k}: {_show(v)} cannot be written to a case file", key=f"{key}.{k}"
            )
        out[k] = v
    return out


def _by_name(field: Any, value: Any) -> Any:
    """An option held as an object that its field reads from a name (an indicial
    function's ``"jones"``): the name, when reading it back gives the same object."""
    name = getattr(value, "name", None)
    if _writable(value) or not isinstance(name, str) or field.converter is None:
        return value
    convert = field.converter
    try:
        again = convert.converter(name, field) if hasattr(convert, "converter") else convert(name)
    except Exception:  # noqa: BLE001 - the name does not read back: the value is written as is
        return value
    return name if again == value else value


def _writable(v: Any) -> bool:
    if isinstance(v, bool | int | float | str):
        return True
    if isinstance(v, list):
        return all(_writable(x) for x in v)
    if isinstance(v, dict):
        return all(isinstance(k, str) and _writable(x) for k, x in v.items())
    return False


def blade_data(blade: Any) -> dict[str, Any]:
    """The ``[blade]`` section of a blade built in Python (its registered name and every
    option; a uniform blade with its stiffnesses)."""
    # start-up: the blade package (scipy) is not imported with rotorlab.cases (see
    # rotorlab.cases._schema.blade_keys); a blade to write has imported it already
    from rotorlab.blade import TabulatedBlade

    if isinstance(blade, TabulatedBlade):
        raise CaseFileError(
            "blade: a TabulatedBlade cannot be written to a case file from its arrays; write "
            "its table to a CSV file and use kind = 'tabulated'",
            key="blade",
        )
    return {"kind": _registered_name("rotorlab.blades", blade, "blade"), **_options(blade, "blade")}


def case_to_dict(case: Any) -> dict:
    """Case data of a :class:`~rotorlab.parameters.RotorCase` built in Python: its blade
    (a uniform blade with its stiffnesses, any other registered blade with its options),
    its aerodynamics (the registered model with its options), rotor, damping and flight.

    Raises
    ------
    CaseFileError
        For a part that a case file cannot describe (a tabulated blade from arrays: write
        it to a CSV file and use ``kind = "tabulated"``; an unregistered part).
    """
    b = blade_data(case.blade)
    aero = {"model": _registered_name("rotorlab.aerodynamics", case.aerodynamics, "aerodynamics")}
    aero.update(_options(case.aerodynamics, "aerodynamics"))
    return {
        "format": FORMAT,
        "name": case.name,
        "blade": b,
        "aerodynamics": aero,
        "rotor": _options(case.rotor, "rotor"),
        "damping": _options(case.damping, "damping"),
        "flight": _options(case.flight, "flight"),
    }


def settings_to_dict(settings: Any) -> dict[str, dict[str, Any]]:
    """The ``[trim]``, ``[model]``, ``[analysis]`` and ``[solver]`` sections of an
    :class:`~rotorlab.analysis.AnalysisSettings` built in Python (every option written, so
    the file states its defaults); ``parse`` of them gives the same settings.

    Raises
    ------
    CaseFileError
        For a part that is not registered, a trim with a prescribed motion, a start or a
        flap mode other than a rigid one (no case-file form).
    """
    t = settings.trim
    for what in ("motion", "start", "pitch"):
        if getattr(t, what) is not None:
            raise CaseFileError(f"trim.{what}: a case file has no form for it", key="trim")
    if t.flap_mode is not None and t.rigid_flap is None:
        raise CaseFileError(
            "trim.flap_mode: only a rigid flap mode (rigid_flap = nu) has a case-file form",
            key="trim",
        )
    trim: dict[str, Any] = {
        "procedure": _registered_name("rotorlab.trim", t.procedure, "trim.procedure"),
        "procedure_options": _options(t.procedure, "trim.procedure_options"),
        "inflow": _registered_name("rotorlab.inflow", t.inflow, "trim.inflow"),
        "inflow_options": _options(t.inflow, "trim.inflow_options"),
        "solver": _registered_name("rotorlab.periodic_solvers", t.solver, "trim.solver"),
        "solver_options": _options(t.solver, "trim.solver_options"),
    }
    if t.rigid_flap is not None:
        trim["rigid_flap"] = t.rigid_flap
    for name in TRIM_NUMERICS:
        trim[name] = _plain(getattr(t, name))
    options = {k: _plain(v) for k, v in settings.model_options.items()}
    bad = [k for k, v in options.items() if not _writable(v)]
    if bad:
        raise CaseFileError(
            f"model.options.{bad[0]}: {_show(options[bad[0]])} cannot be written to a case file",
            key="model.options",
        )
    return {
        "trim": trim,
        "model": {
            "name": _registered_name("rotorlab.models", settings.model, "model.name"),
            "modes": list(settings.effective_modes),
            "basis": settings.basis,
            "options": options,
        },
        "analysis": {"k": list(settings.k), "tol": settings.tol, "max_iter": settings.max_iter},
        "solver": {
            "name": _registered_name("rotorlab.periodic_solvers", settings.solver, "solver.name"),
            "samples": settings.samples or 0,
            "options": _options(settings.solver, "solver.options"),
        },
    }
