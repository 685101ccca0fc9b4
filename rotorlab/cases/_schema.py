"""The schema of a case file, derived from the fields of the classes its sections build.

Each section's keys are the option fields of a class (:func:`rotorlab.option` declares kind,
range, default and documentation once; nothing here restates them):

==================  =====================================================================
section             keys
==================  =====================================================================
``[blade]``         ``kind`` and the options of the blade: ``uniform`` (the fields of
                    :class:`~rotorlab.blade.UniformBlade`), ``frequencies`` (target first
                    rotating frequencies ``flap``, ``lag``, ``torsion`` and ``basis``
                    instead of the stiffnesses), ``tabulated`` (a CSV ``file``), or a
                    registered blade's fields; the reference scales ``radius``,
                    ``rotor_speed``, ``mass_per_length`` for dimensional values
``[aerodynamics]``  ``model`` and the fields of that registered aerodynamics
``[rotor]``         the fields of :class:`~rotorlab.parameters.RotorParameters`
``[body]``          ``name`` and the fields of that registered body (group
                    ``rotorlab.bodies``); optional: the rotor on its body
``[inflow_dynamics]`` ``name`` and the fields of that registered inflow-state model (group
                    ``rotorlab.inflow_dynamics``, e.g. ``pitt-peters``); optional
``[damping]``       the fields of :class:`~rotorlab.parameters.ModalDamping`
``[flight]``        the fields of :class:`~rotorlab.parameters.FlightCondition`
``[trim]``          ``procedure``, ``inflow``, ``solver`` (registered names), each with its
                    ``*_options`` table (the fields of that part), ``rigid_flap``
``[model]``         ``name``, ``modes``, ``basis`` and an ``options`` table (the model's fields)
``[analysis]``      ``k``, ``tol``, ``max_iter`` (:class:`~rotorlab.analysis.AnalysisSettings`)
``[solver]``        ``name``, ``samples`` (0: exact) and an ``options`` table (the solver's)
``[sweep]``         ``kind`` and the swept parameters (:mod:`rotorlab.cases._sweeps`)
==================  =====================================================================

A new section of a part (a ``[body]`` of a rotor model, say) is one entry of
:data:`PART_SECTIONS`: its registry group and the key that names the part.
"""

from __future__ import annotations

import difflib
import functools
import weakref
from typing import Any

import attrs

from rotorlab._fields import option_fields, spec_of
from rotorlab.cases._values import (
    _MISSING,
    FORMAT,
    CaseFileError,
    _fail,
    _Key,
    _Scales,
    _value,
    key_from_spec,
)
from rotorlab.parameters import FlightCondition, ModalDamping, RotorParameters
from rotorlab.periodic import DEFAULT_SOLVER
from rotorlab.registry import get_registry

__all__ = ["PART_SECTIONS", "ROTOR_SECTIONS", "SECTIONS", "keys_of_class", "unknown_key"]

#: Sections that describe one registered part: section -> (entry-point group, key of its
#: name, its default name).  Their other keys are the part's option fields.
PART_SECTIONS: dict[str, tuple[str, str, str | None]] = {
    "aerodynamics": ("rotorlab.aerodynamics", "model", "quasi-steady"),
    "blade": ("rotorlab.blades", "kind", None),
    # the rotor on its body (issue 16): optional sections; either makes the case a rotor
    # analysis (rotorlab.analysis.RotorAnalysis)
    "body": ("rotorlab.bodies", "name", None),
    "inflow_dynamics": ("rotorlab.inflow_dynamics", "name", None),
}

#: The optional part sections of the rotor on its body.
ROTOR_SECTIONS = ("body", "inflow_dynamics")

#: The blade kinds a case file describes with its own keys (any other kind is a
#: registered blade with its fields).
BLADE_FORMS = ("frequencies", "uniform", "tabulated")
#: The stiffnesses a ``frequencies`` blade finds from its target frequencies.
STIFFNESSES = {"flap": "flap_stiffness", "lag": "lag_stiffness", "torsion": "torsion_stiffness"}
#: The reference scales of a dimensional blade (SI quantities with their unit).
SCALE_KEYS = {
    "radius": _Key("quantity_si", None, doc="e.g. '4.91 m'"),
    "rotor_speed": _Key("quantity_si", None, doc="e.g. '425 rpm'"),
    "mass_per_length": _Key("quantity_si", None, doc="e.g. '6.46 kg/m'"),
}

TOP_KEYS = {
    "format": _Key("integer", FORMAT, choices=(FORMAT,)),
    "name": _Key("text", None),
    "description": _Key("text", ""),
    "base": _Key("name", None),
}

#: The sections of a case file, in the order a complete file writes them.
SECTIONS = (
    "blade",
    "aerodynamics",
    "rotor",
    "body",
    "inflow_dynamics",
    "damping",
    "flight",
    "trim",
    "model",
    "analysis",
    "solver",
    "sweep",
)


def _scales(given: dict, source: str) -> _Scales:
    """The reference scales a ``[blade]`` section gives (:data:`SCALE_KEYS`)."""
    vals = {}
    for key, spec in SCALE_KEYS.items():
        if key in given:
            vals[key] = _value(f"blade.{key}", given[key], spec)
    return _Scales(**vals)


def _default(field: attrs.Attribute) -> Any:
    d = field.default
    if d is attrs.NOTHING:
        return _MISSING
    if isinstance(d, attrs.Factory):  # type: ignore[arg-type]
        return None if d.takes_self else d.factory()
    return d


def key_of(field: attrs.Attribute) -> _Key:
    """The case-file key of one option field (kind, default, range, doc from its spec)."""
    return key_from_spec(spec_of(field), _default(field))


#: keys_of_class's answers by class and ``skip``, with the attrs fields they were read from
_CLASS_KEYS: weakref.WeakKeyDictionary[type, dict[tuple, tuple[Any, dict[str, _Key]]]] = (
    weakref.WeakKeyDictionary()
)


def keys_of_class(cls: type, *, skip: tuple[str, ...] = ()) -> dict[str, _Key]:
    """The keys of the option fields of ``cls`` (less ``skip``)."""
    # speed: a parsed case file reads the keys of its parts ~8 times; they are kept per
    # class while it has the same attrs fields, unless a default is made by a factory
    # (each call then gets a new default, as key_of gives it)
    fields = attrs.fields(cls) if attrs.has(cls) else None
    try:
        known = _CLASS_KEYS.get(cls, {}).get(skip)
    except TypeError:  # a class not weakly referenceable, an unhashable skip
        known = None
    if known is not None and known[0] is fields:
        return dict(known[1])
    chosen = {n: f for n, f in option_fields(cls).items() if n not in skip}
    keys = {n: key_of(f) for n, f in chosen.items()}
    if not any(isinstance(f.default, attrs.Factory) for f in chosen.values()):  # type: ignore[arg-type]
        try:
            _CLASS_KEYS.setdefault(cls, {})[skip] = (fields, keys)
        except TypeError:
            pass
        return dict(keys)
    return keys


# -- the sections built from the library's own classes ---------------------------------------
@functools.cache
def rotor_keys() -> dict[str, _Key]:
    return keys_of_class(RotorParameters)


@functools.cache
def flight_keys() -> dict[str, _Key]:
    return keys_of_class(FlightCondition)


@functools.cache
def damping_keys() -> dict[str, _Key]:
    return keys_of_class(ModalDamping)


@functools.cache
def blade_keys(kind: str) -> dict[str, _Key]:
    """The keys of a ``[blade]`` of ``kind`` (``frequencies``, ``uniform``, ``tabulated``
    or a registered blade name), ``kind`` first and the reference scales last."""
    # start-up: rotorlab.cases is what every command imports first (and all that
    # `rotorlab case show NAME` needs); the physics packages (scipy: ~1 s) come with the
    # first case built, here and in _reading/_casefile's functions
    from rotorlab.analysis.settings import AnalysisSettings
    from rotorlab.blade import TabulatedBlade, UniformBlade
    from rotorlab.blade.base import TARGET_FREQUENCY

    if kind == "frequencies":
        keys = {fam: key_from_spec(TARGET_FREQUENCY) for fam in STIFFNESSES}
        basis = key_of(attrs.fields_dict(AnalysisSettings)["basis"])
        keys["basis"] = attrs.evolve(
            basis, default=None, doc="Galerkin basis of the inversion (default: model.basis)"
        )
        keys.update(keys_of_class(UniformBlade, skip=tuple(STIFFNESSES.values())))
    elif kind == "uniform":
        keys = keys_of_class(UniformBlade)
    elif kind == "tabulated":
        fields = option_fields(TabulatedBlade)
        keys = {
            "file": _Key("path", _MISSING, doc="CSV table (relative to the case file)"),
            "interpolation": key_of(fields["interpolation"]),
            "precone": key_of(fields["precone"]),
        }
    else:
        keys = keys_of_class(get_registry("rotorlab.blades").get(kind))
    if kind in BLADE_FORMS:
        keys.update(SCALE_KEYS)
    return {"kind": _Key("name", _MISSING), **keys}


def part_keys(section: str, name: str) -> dict[str, _Key]:
    """The keys of a part section (``[aerodynamics]``) naming the registered part ``name``."""
    group, key, _default_name = PART_SECTIONS[section]
    cls = get_registry(group).get(name)
    return {key: _Key("name", _MISSING), **keys_of_class(cls)}


@functools.cache
def trim_keys() -> dict[str, _Key]:
    # start-up: the trim package (scipy) comes with the first case built (see blade_keys)
    from rotorlab.trim.modes import RigidFlapMode
    from rotorlab.trim.settings import TrimSettings

    rigid = key_of(attrs.fields_dict(RigidFlapMode)["frequency"])
    fields = attrs.fields_dict(TrimSettings)
    return {
        "procedure": _Key("name", "propulsive"),
        "inflow": _Key("name", "uniform"),
        "procedure_options": _Key("options", {}),
        "inflow_options": _Key("options", {}),
        "solver": _Key("name", None),
        "solver_options": _Key("options", {}),
        "rigid_flap": attrs.evolve(rigid, default=None, doc="rigid flap mode frequency"),
        # the numerical settings of the trim: keys from TrimSettings' own fields
        **{name: key_of(fields[name]) for name in TRIM_NUMERICS},
    }


#: The numerical fields of :class:`~rotorlab.trim.TrimSettings` a ``[trim]`` section carries.
TRIM_NUMERICS = ("n_psi", "span_points", "n_harmonics", "aero_stations")


@functools.cache
def model_keys() -> dict[str, _Key]:
    from rotorlab.analysis.settings import AnalysisSettings  # start-up: see blade_keys

    fields = attrs.fields_dict(AnalysisSettings)
    return {
        "name": _Key("name", "cflt"),
        "modes": _Key("integers", None, 0.0, 40.0, doc="mode counts, one per family"),
        "basis": key_of(fields["basis"]),
        "options": _Key("options", {}),
    }


@functools.cache
def analysis_keys() -> dict[str, _Key]:
    from rotorlab.analysis.settings import MAX_K, AnalysisSettings  # start-up: see blade_keys

    fields = attrs.fields_dict(AnalysisSettings)
    return {
        "k": _Key("integers", [0, 1, 2], 0.0, float(MAX_K), doc="stability indices"),
        "tol": key_of(fields["tol"]),
        "max_iter": key_of(fields["max_iter"]),
    }


@functools.cache
def solver_keys() -> dict[str, _Key]:
    from rotorlab.analysis.settings import AnalysisSettings  # start-up: see blade_keys

    samples = key_of(attrs.fields_dict(AnalysisSettings)["samples"])
    return {
        "name": _Key("name", DEFAULT_SOLVER),
        "samples": attrs.evolve(
            samples, low=0.0, doc="Fourier samples of the periodic systems (0: exact)"
        ),
        "options": _Key("options", {}),
    }


#: section -> the function of its keys (the blade's depend on its kind, the
#: aerodynamics' on its model, the sweep's keys are parameter names)
FIXED_SECTIONS = {
    "rotor": rotor_keys,
    "damping": damping_keys,
    "flight": flight_keys,
    "trim": trim_keys,
    "model": model_keys,
    "analysis": analysis_keys,
    "solver": solver_keys,
}


def unknown_key(path: str, key: str, known: list[str], source: str | None) -> CaseFileError:
    """The error of an unknown key, with the close matches and the section that has it."""
    close = difflib.get_close_matches(key, known, n=3, cutoff=0.6)
    hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
    where = path.rsplit(".", 1)[0] if "." in path else ""
    owner = ""
    for sec, keys in FIXED_SECTIONS.items():
        if key in keys() and sec != where:
            owner = f" ({key!r} is a key of [{sec}])"
            break
    listed = ", ".join(known) if known else "none"
    return _fail(path, f"unknown key{hint}{owner} Known keys here: {listed}", source)
