"""Reading a case file: TOML data -> validated objects (the fields of a
:class:`~rotorlab.cases.CaseFile`, which :mod:`rotorlab.cases._casefile` makes of them).

Every problem is a :class:`~rotorlab.cases.CaseFileError` whose message starts with the key
path (``flight.mu``), says what was found and what is expected; unknown keys get the close
matches.  The keys, their kinds, ranges and defaults are the fields of the classes each
section builds (:mod:`rotorlab.cases._schema`).
"""

from __future__ import annotations

import difflib
import functools
import re
import tomllib
from pathlib import Path
from typing import Any

import attr
import attrs

from rotorlab.cases._named import available, named_text
from rotorlab.cases._schema import (
    BLADE_FORMS,
    FIXED_SECTIONS,
    PART_SECTIONS,
    ROTOR_SECTIONS,
    SCALE_KEYS,
    SECTIONS,
    TOP_KEYS,
    TRIM_NUMERICS,
    _scales,
    blade_keys,
    keys_of_class,
    model_keys,
    unknown_key,
)
from rotorlab.cases._sweeps import parse_sweep
from rotorlab.cases._values import (
    _MISSING,
    _NO_SCALES,
    FORMAT,
    CaseFileError,
    _expected,
    _fail,
    _Key,
    _q,
    _Scales,
    _show,
    _value,
    copy_data,
)
from rotorlab.errors import InputError, PluginError
from rotorlab.parameters import FlightCondition, ModalDamping, RotorCase, RotorParameters
from rotorlab.periodic import DEFAULT_SOLVER
from rotorlab.registry import get_registry

__all__ = ["read", "read_named", "toml_data"]

#: Errors a constructor raises for a bad value of the file (named by its key path).
_BUILD_ERRORS = (InputError, PluginError, TypeError, ValueError, ArithmeticError)


# --------------------------------------------------------------------------------------
# the whole file
# --------------------------------------------------------------------------------------
def read(data: Any, *, source: str = "<string>", base_dir: str | None = None) -> dict[str, Any]:
    """Validate TOML data (a dict, e.g. from :func:`tomllib.loads`) and build the case,
    its settings and its sweep: the fields of the :class:`~rotorlab.cases.CaseFile`
    (``name``, ``description``, ``case``, ``settings``, ``sweep``, ``data``, ``source``,
    ``body``, ``inflow_dynamics``) that :func:`rotorlab.cases.parse` makes of them.

    Raises
    ------
    CaseFileError
        With the key path of the first problem found.
    """
    if not isinstance(data, dict):
        raise CaseFileError(f"{source}: a case file is a TOML table, got {_show(data)}")
    data = _resolve_base(data, source)
    for key, value in data.items():
        if key in SECTIONS:
            if not isinstance(value, dict):
                raise _fail(key, f"expected a [{key}] table, got {_show(value)}", source)
        elif key not in TOP_KEYS:
            raise unknown_key(_q(key), key, sorted(TOP_KEYS) + [f"[{s}]" for s in SECTIONS], source)
    top = {key: _value(key, data[key], spec) for key, spec in TOP_KEYS.items() if key in data}
    name = top.get("name") or (Path(source).stem if source.endswith(".toml") else source)
    out: dict[str, Any] = {"format": FORMAT, "name": name}
    if top.get("description"):
        out["description"] = top["description"]
    basis = _read("model", _only(data.get("model", {}), "basis"), model_keys(), source)["basis"]
    blade, out["blade"] = _parse_blade(data.get("blade"), source, base_dir, basis)
    aero, out["aerodynamics"] = _parse_aero(data.get("aerodynamics", {}), source)
    values = {}
    for section in ("rotor", "damping", "flight"):
        given = data.get(section, {})
        values[section] = _read(section, given, FIXED_SECTIONS[section](), source)
        # the data keeps what the file gave (units and all), so a dump is the same file
        out[section] = copy_data(given)
    case = _build_case(name, blade, aero, values, source)
    rotor_parts = {}
    for section in ROTOR_SECTIONS:
        if section in data:
            rotor_parts[section], out[section] = _parse_rotor_part(section, data[section], source)
    settings, settings_data = _parse_settings(data, source)
    out.update(settings_data)
    sweep, out["sweep"] = parse_sweep(data.get("sweep", {}), out, source)
    return {
        "name": name,
        "description": top.get("description", ""),
        "case": case,
        "settings": settings,
        "sweep": sweep,
        "data": out,
        "source": source,
        "body": rotor_parts.get("body"),
        "inflow_dynamics": rotor_parts.get("inflow_dynamics"),
    }


def toml_data(text: Any, source: str) -> dict:
    """The TOML data of a case file's text."""
    if not isinstance(text, str):
        raise CaseFileError(f"a case file is text, got {_show(text)}", key="case")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise CaseFileError(
            f"{source}: not valid TOML: {' '.join(str(exc).split())}", key="case"
        ) from None


@functools.lru_cache(maxsize=8)
def read_named(name: str) -> dict[str, Any]:
    """:func:`read` of a shipped case (cached: its blade instance, and so its modes, is
    shared; the base of a file that says ``base = NAME``)."""
    return read(toml_data(named_text(name), name), source=name)


def _resolve_base(data: dict, source: str) -> dict:
    base = data.get("base")
    if base is None:
        return data
    if not isinstance(base, str):
        raise _fail("base", f"got {_show(base)}; expected the name of a shipped case", source)
    if base not in available():
        close = difflib.get_close_matches(base, available(), n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise _fail(
            "base", f"unknown shipped case {base!r}{hint} Shipped: {', '.join(available())}"
        )
    merged = copy_data(read_named(base)["data"])
    for key, value in data.items():
        if key == "base":
            continue
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            if (key == "blade" and "kind" in value) or (
                key == "sweep" and any(k != "kind" for k in value)
            ):
                # another kind of blade, another grid: replace the section whole
                merged[key] = copy_data(value)
            else:
                merged[key].update(copy_data(value))
        else:
            merged[key] = copy_data(value)
    merged.setdefault("description", f"based on {base}")
    return merged


def _only(section: Any, *keys: str) -> dict:
    return {k: section[k] for k in keys if isinstance(section, dict) and k in section}


def _numeric(value: Any) -> Any:
    """A ``[trim]`` numerical value as TrimSettings holds it (a list as a tuple)."""
    return tuple(value) if isinstance(value, list) else value


def _read(
    section: str,
    given: dict,
    keys: dict[str, _Key],
    source: str,
    scales: _Scales = _NO_SCALES,
    *,
    defaults: bool = True,
) -> dict[str, Any]:
    """The keys ``given`` (validated, converted) and, with ``defaults``, every other key's
    default; a missing required key is an error."""
    for key in given:
        if key not in keys:
            raise unknown_key(f"{section}.{_q(key)}", key, list(keys), source)
    vals: dict[str, Any] = {}
    for key, spec in keys.items():
        path = f"{section}.{_q(key)}"
        if key in given:
            try:
                vals[key] = _value(path, given[key], spec, scales)
            except CaseFileError as exc:
                inner = exc.diagnostics.get("key", path)
                raise _fail(inner, str(exc).removeprefix(f"{inner}: "), source) from None
        elif spec.default is _MISSING:
            raise _fail(path, f"missing; expected {_expected(spec)}", source)
        elif defaults:
            vals[key] = copy_data(spec.default)
    return vals


def _locate(section: str, exc: Exception, keys: Any) -> str:
    """The key path an error of a constructor is about (its ``parameter``, or the first
    key its message names)."""
    diag = getattr(exc, "diagnostics", {}) or {}
    param = diag.get("parameter")
    keys = list(keys)
    if isinstance(param, str) and param in keys:
        return f"{section}.{_q(param)}"
    msg = str(exc)
    for key in sorted(keys, key=len, reverse=True):
        if re.search(rf"(?<![A-Za-z0-9_]){re.escape(key)}(?![A-Za-z0-9_])", msg):
            return f"{section}.{key}"
    return section


def _registered(path: str, group: str, name: Any, source: str) -> Any:
    """The class registered as ``name`` in ``group`` (errors at ``path``)."""
    reg = get_registry(group)
    if not isinstance(name, str) or name not in reg.names():
        close = difflib.get_close_matches(str(name), reg.names(), n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise _fail(
            path, f"got {_show(name)}{hint} Expected one of {', '.join(reg.names())}", source
        )
    try:
        return reg.get(name)
    except PluginError as exc:
        raise _fail(path, str(exc), source) from None


def _part(
    path: str, group: str, name: Any, given: Any, source: str, name_path: str | None = None
) -> Any:
    """The part ``name`` of ``group`` built from the options table ``given`` (read with the
    kinds of the part's fields; errors at ``path``, an unknown name at ``name_path``)."""
    cls = _registered(name_path or path, group, name, source)
    if not isinstance(given, dict):
        raise _fail(path, f"got {_show(given)}; expected a table of options", source)
    opts = _read(path, given, keys_of_class(cls), source, defaults=False)
    reg = get_registry(group)
    key = _part_key(group, cls, opts)
    try:
        known = _PARTS.get(key) if key is not None else None
        if known is not None:
            return reg.check_instance(known)  # what resolve checks of a built part
        part = reg.resolve(cls, **opts)
    except _BUILD_ERRORS as exc:
        raise _fail(_locate(path, exc, opts), str(exc), source) from None
    if key is not None and _hashable(part):
        if len(_PARTS) >= _MAX_PARTS:
            _PARTS.clear()
        _PARTS[key] = part
    return part


#: The parts :func:`_part` built, by (group, class, options), shared by the case files
#: that give the same options (as their blade is, :func:`_cached_blade`): the points of a
#: sweep then share one aerodynamics, solver, inflow ... and what is kept per instance --
#: the aerodynamics' probes (``rotorlab.aero.base.ProbeCache``: 1.6 ms a point when each
#: point built its own).  Only instances of frozen attrs classes, which cannot change.
_PARTS: dict[tuple, Any] = {}
_MAX_PARTS = 64


def _part_key(group: str, cls: type, opts: dict[str, Any]) -> tuple | None:
    """The key of a part in :data:`_PARTS` (None: not shared -- a class that is not a
    frozen attrs class itself, an option value that is not a number, string or list)."""
    if not _frozen_attrs_class(cls):
        return None
    try:
        return (group, cls, tuple((k, _typed(v)) for k, v in sorted(opts.items())))
    except TypeError:
        return None


def _frozen_attrs_class(cls: type) -> bool:
    """Whether ``cls`` itself (not only a base) is decorated by attrs as frozen, on every
    attrs the project allows (``attrs>=24.1``): attrs >= 25.4 records it in the class's
    ``__attrs_props__``; before, a frozen class has attrs' frozen ``__setattr__`` of its
    own (the test attrs itself makes of a base class, ``attr._make._has_frozen_base_class``)."""
    own = cls.__dict__
    if "__attrs_attrs__" not in own:
        return False
    props = own.get("__attrs_props__")
    if props is not None:
        return bool(getattr(props, "is_frozen", False))
    frozen = getattr(attr._make, "_frozen_setattrs", None)
    return frozen is not None and own.get("__setattr__") is frozen


def _typed(value: Any) -> Any:
    """An option value as a key: with its type (1, 1.0 and True are equal keys otherwise)
    and a float by its repr (-0.0 and 0.0 too)."""
    kind = type(value)
    if kind is float:
        return (kind, repr(value))
    if kind in (str, int, bool) or value is None:
        return (kind, value)
    if kind is list or kind is tuple:
        return (kind, tuple(_typed(v) for v in value))
    raise TypeError(kind)


def _hashable(part: Any) -> bool:
    """Whether ``part`` hashes (a frozen attrs instance whose fields are all immutable)."""
    try:
        hash(part)
    except TypeError:
        return False
    return True


# --------------------------------------------------------------------------------------
# the rotor
# --------------------------------------------------------------------------------------
def _parse_blade(given: Any, source: str, base_dir: str | None, basis: int) -> tuple[Any, dict]:
    if given is None:
        raise _fail(
            "blade",
            "missing [blade] section; expected kind = 'frequencies', 'uniform', 'tabulated' "
            "or a registered blade name with its keys (or base = 'soft-inplane')",
            source,
        )
    reg = get_registry("rotorlab.blades")
    kind = given.get("kind", _MISSING)
    known = list(BLADE_FORMS) + [n for n in reg.names() if n not in BLADE_FORMS]
    if kind is _MISSING:
        raise _fail(
            "blade.kind",
            "missing; expected 'frequencies' (flap/lag/torsion per rev), 'uniform' "
            "(stiffnesses), 'tabulated' (a CSV file) or a registered blade name",
            source,
        )
    if not isinstance(kind, str) or kind not in known:
        close = difflib.get_close_matches(str(kind), known, n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise _fail(
            "blade.kind", f"got {_show(kind)}{hint} Expected one of {', '.join(known)}", source
        )
    data = copy_data(given)
    rest = {k: v for k, v in given.items() if k != "kind"}
    if kind not in BLADE_FORMS:
        return _part("blade", "rotorlab.blades", kind, rest, source, "blade.kind"), data
    keys = blade_keys(kind)
    scales = _scales(given, source)
    vals = _read("blade", given, keys, source, scales)
    if kind == "tabulated":
        p = Path(vals["file"])
        if not p.is_absolute():
            p = Path(base_dir or ".") / p
        p = p.resolve()
        data["file"] = str(p)
        if not p.is_file():
            raise _fail("blade.file", f"no such file {str(p)!r}; expected a CSV table", source)
        vals["file"] = str(p)
    if kind == "frequencies" and vals.get("basis") is None:
        vals["basis"] = basis
    sectional = {k: v for k, v in vals.items() if k not in ("kind", *SCALE_KEYS)}
    try:
        blade = _cached_blade(kind, _freeze(sectional), _freeze(attrs.asdict(scales)))
    except _BUILD_ERRORS as exc:
        raise _fail(_locate("blade", exc, keys), str(exc), source) from None
    return blade, data


def _freeze(d: dict) -> tuple:
    return tuple(sorted((k, tuple(v) if isinstance(v, list) else v) for k, v in d.items()))


@functools.lru_cache(maxsize=256)
def _cached_blade(kind: str, frozen: tuple, frozen_scales: tuple) -> Any:
    """The blade of a case file (cached by its values: blades are immutable, and sharing
    one instance shares its cache of rotating modes)."""
    # start-up: the blade package (scipy) comes with the first case built, not with
    # `import rotorlab.cases` (see rotorlab.cases._schema.blade_keys)
    from rotorlab.blade import TabulatedBlade, UniformBlade
    from rotorlab.blade.base import ReferenceScales

    vals = dict(frozen)
    scales = dict(frozen_scales)
    ref = None
    if all(scales.get(k) is not None for k in ("radius", "rotor_speed", "mass_per_length")):
        ref = ReferenceScales(**scales)
    if kind == "frequencies":
        targets = {f: vals.pop(f) for f in ("flap", "lag", "torsion")}
        blade = UniformBlade.from_rotating_frequencies(**targets, **vals)
        return attrs.evolve(blade, reference=ref) if ref is not None else blade
    if kind == "uniform":
        return UniformBlade(reference=ref, **vals)
    from rotorlab.units import Q_  # start-up: pint (~0.7 s) only for a tabulated blade

    kw: dict[str, Any] = {"interpolation": vals["interpolation"], "precone": vals["precone"]}
    if scales.get("radius") is not None:
        kw["radius"] = Q_(scales["radius"], "m")
    if scales.get("rotor_speed") is not None:
        kw["rotor_speed"] = Q_(scales["rotor_speed"], "rad/s")
    if scales.get("mass_per_length") is not None:
        kw["reference_mass"] = Q_(scales["mass_per_length"], "kg/m")
    return TabulatedBlade.from_csv(vals["file"], **kw)


def _parse_aero(given: dict, source: str) -> tuple[Any, dict]:
    group, key, default = PART_SECTIONS["aerodynamics"]
    model = given.get(key, default)
    rest = {k: v for k, v in given.items() if k != key}
    aero = _part("aerodynamics", group, model, rest, source, f"aerodynamics.{key}")
    return aero, copy_data(given)


def _parse_rotor_part(section: str, given: dict, source: str) -> tuple[Any, dict]:
    """A ``[body]`` or ``[inflow_dynamics]`` section: the registered part its ``name``
    names, built from the section's other keys (that part's option fields)."""
    group, key, _default = PART_SECTIONS[section]
    if key not in given:
        raise _fail(
            f"{section}.{key}",
            f"missing; expected one of {', '.join(get_registry(group).names())}",
            source,
        )
    rest = {k: v for k, v in given.items() if k != key}
    part = _part(section, group, given[key], rest, source, f"{section}.{key}")
    return part, copy_data(given)


def _build_case(name: str, blade: Any, aero: Any, values: dict, source: str) -> Any:
    built = {}
    for section, cls in (
        ("rotor", RotorParameters),
        ("damping", ModalDamping),
        ("flight", FlightCondition),
    ):
        try:
            built[section] = cls(**values[section])
        except _BUILD_ERRORS as exc:
            raise _fail(_locate(section, exc, values[section]), str(exc), source) from None
    try:
        return RotorCase(name=name, blade=blade, aerodynamics=aero, **built)
    except _BUILD_ERRORS as exc:  # pragma: no cover - the parts are checked above
        raise _fail("case", str(exc), source) from None


# --------------------------------------------------------------------------------------
# the settings
# --------------------------------------------------------------------------------------
def _parse_settings(data: dict, source: str) -> tuple[Any, dict]:
    """The :class:`~rotorlab.analysis.AnalysisSettings` of the ``[trim]``, ``[model]``,
    ``[analysis]`` and ``[solver]`` sections."""
    # start-up: the analysis and trim packages (scipy) come with the first case built
    from rotorlab.analysis.settings import AnalysisSettings
    from rotorlab.trim.settings import TrimSettings

    sec = {s: _read(s, data.get(s, {}), FIXED_SECTIONS[s](), source) for s in FIXED_SECTIONS}
    trim, model, analysis, solver = sec["trim"], sec["model"], sec["analysis"], sec["solver"]
    given = {s: data.get(s, {}) for s in FIXED_SECTIONS}
    procedure = _part(
        "trim.procedure_options",
        "rotorlab.trim",
        trim["procedure"],
        given["trim"].get("procedure_options", {}),
        source,
        "trim.procedure",
    )
    inflow = _part(
        "trim.inflow_options",
        "rotorlab.inflow",
        trim["inflow"],
        given["trim"].get("inflow_options", {}),
        source,
        "trim.inflow",
    )
    trim_solver = _part(
        "trim.solver_options",
        "rotorlab.periodic_solvers",
        trim["solver"] if trim["solver"] is not None else DEFAULT_SOLVER,
        given["trim"].get("solver_options", {}),
        source,
        "trim.solver",
    )
    try:
        trim_settings = TrimSettings.build(
            procedure=procedure,
            inflow=inflow,
            solver=trim_solver,
            rigid_flap=trim["rigid_flap"],
            **{name: _numeric(trim[name]) for name in TRIM_NUMERICS},
        )
    except _BUILD_ERRORS as exc:  # a value the key's range admits, the settings do not
        raise _fail(_locate("trim", exc, trim), str(exc), source) from None
    cls = _registered("model.name", "rotorlab.models", model["name"], source)
    model_options = _read(
        "model.options",
        given["model"].get("options", {}),
        keys_of_class(cls, skip=("modes", "basis")),
        source,
        defaults=False,
    )
    stability_solver = _part(
        "solver.options",
        "rotorlab.periodic_solvers",
        solver["name"],
        given["solver"].get("options", {}),
        source,
        "solver.name",
    )
    if 0 < solver["samples"] < 8:
        raise _fail(
            "solver.samples", f"got {solver['samples']}; expected 0 (exact) or >= 8", source
        )
    try:
        cls.mode_counts(cls.default_modes if model["modes"] is None else model["modes"])
    except _BUILD_ERRORS as exc:
        raise _fail("model.modes", str(exc), source) from None
    try:
        settings = AnalysisSettings(
            trim=trim_settings,
            model=cls,
            model_options=model_options,
            modes=None if model["modes"] is None else tuple(model["modes"]),
            basis=model["basis"],
            solver=stability_solver,
            k=tuple(analysis["k"]),
            tol=analysis["tol"],
            max_iter=analysis["max_iter"],
            samples=solver["samples"] or None,
        )
    except _BUILD_ERRORS as exc:
        paths = {"modes": "model.modes", "basis": "model.basis", "samples": "solver.samples"}
        param = (getattr(exc, "diagnostics", {}) or {}).get("parameter")
        if param in paths:
            path = paths[param]
        elif param in ("k", "tol", "max_iter"):
            path = f"analysis.{param}"
        else:
            path = _locate("model.options", exc, model_options)
        raise _fail(path, str(exc), source) from None
    out = {s: copy_data(data[s]) for s in FIXED_SECTIONS if s in data}
    return settings, out
