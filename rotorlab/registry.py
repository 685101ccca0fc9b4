"""Plugin registry: one entry-point group per interface, loaded lazily.

Built-in models register through the same entry points as third-party packages (see
``pyproject.toml`` and ``docs/plugins.md``).  A :class:`Registry` maps names to classes; it

* reads its entry-point group on first use only (lazy loading),
* checks that each loaded object is a subclass of the interface's ABC,
* refuses two plugins with the same name: a clash between two installed distributions
  makes only that name fail (naming both distributions), the rest of the group works and
  ``rotorlab plugins`` reports it (:meth:`Registry.clashes`),
* answers an unknown name with the close matches ("did you mean 'glauert'?"),
* accepts a name, a class or an instance wherever a model is asked for (:meth:`resolve`),
* refuses a class that does not meet its interface's contract (:func:`contract_problems`:
  an attrs class whose fields are its options, every abstract hook, every attribute the
  interface ``requires``), naming what is missing, at registration and at first use,
* holds the one rule by which a named part replaces the part a case already has
  (:func:`carry_part`).

Examples
--------
>>> from rotorlab.registry import registries
>>> sorted(registries())  # doctest: +NORMALIZE_WHITESPACE
['rotorlab.aerodynamics', 'rotorlab.blades', 'rotorlab.bodies', 'rotorlab.inflow',
 'rotorlab.inflow_dynamics', 'rotorlab.models', 'rotorlab.periodic_solvers', 'rotorlab.trim']
"""

from __future__ import annotations

import difflib
import functools
import importlib
import importlib.metadata
import sys
import warnings
from collections.abc import Callable
from importlib.metadata import EntryPoint, EntryPoints
from typing import Any, Generic, TypeVar

import attrs

from rotorlab._fields import (
    evolve_options,
    option_defaults,
    option_fields,
    option_values,
    unknown_options,
)
from rotorlab.errors import (
    InputError,
    OptionsNotCarried,
    PartOptionsError,
    PluginError,
    UnknownModelError,
)

T = TypeVar("T")

__all__ = ["Registry", "carry_part", "contract_problems", "get_registry", "registries"]


@functools.cache
def _installed_entry_points() -> EntryPoints:
    """Every installed distribution's entry points, read once per process (each
    ``importlib.metadata.entry_points(group=...)`` call reads them all again; the command
    line's parsers list eight groups)."""
    return importlib.metadata.entry_points()


def entry_points(*, group: str) -> EntryPoints:
    """The installed entry points of ``group`` (from the one shared scan)."""
    return _installed_entry_points().select(group=group)


class Registry(Generic[T]):
    """Name -> class mapping for one interface, backed by an entry-point group.

    Parameters
    ----------
    group
        Entry-point group, e.g. ``"rotorlab.periodic_solvers"``.
    interface
        Dotted path ``"module:Class"`` of the abstract base class every plugin must
        subclass; imported lazily so that creating a registry imports nothing.
    kind
        Human name of the interface used in messages ("periodic solver").
    """

    def __init__(self, group: str, interface: str, kind: str) -> None:
        self.group = group
        self._interface_path = interface
        self.kind = kind
        self._entry_points: dict[str, EntryPoint] | None = None
        self._clashes: dict[str, list[EntryPoint]] = {}
        self._loaded: dict[str, type[T]] = {}
        self._extra: dict[str, type[T]] = {}

    # -- discovery ---------------------------------------------------------------------
    @property
    def interface(self) -> type[T]:
        """The abstract base class plugins must subclass."""
        module, _, name = self._interface_path.partition(":")
        # speed: every check of a part asks for its interface (a parsed case file ~80
        # times); once imported, the module is read from sys.modules (import_module's
        # lookup costs ~1 us more). A module still being imported goes through the import.
        mod = sys.modules.get(module)
        if mod is None or getattr(getattr(mod, "__spec__", None), "_initializing", False):
            mod = importlib.import_module(module)
        return getattr(mod, name)

    def _discover(self) -> dict[str, EntryPoint]:
        if self._entry_points is None:
            found: dict[str, EntryPoint] = {}
            clashes: dict[str, list[EntryPoint]] = {}
            for ep in entry_points(group=self.group):
                if ep.name in clashes:
                    clashes[ep.name].append(ep)
                elif ep.name in found and found[ep.name].value != ep.value:
                    clashes[ep.name] = [found.pop(ep.name), ep]
                else:
                    found[ep.name] = ep
            self._entry_points = found
            self._clashes = clashes
        return self._entry_points

    def clashes(self) -> dict[str, list[str]]:
        """Names registered by more than one installed distribution with different objects:
        name -> ``["<distribution> (<module:Class>)", ...]``.  Only these names fail."""
        self._discover()
        return {name: [_origin(ep) for ep in eps] for name, eps in self._clashes.items()}

    def names(self) -> list[str]:
        """Sorted names of every installed plugin (nothing is imported; clashing names
        are listed by :meth:`clashes` instead)."""
        return sorted(set(self._discover()) | set(self._extra))

    def describe(self) -> dict[str, str]:
        """Mapping name -> import path (``module:Class``) of every installed plugin."""
        out = {name: ep.value for name, ep in self._discover().items()}
        for name, cls in self._extra.items():
            out[name] = f"{cls.__module__}:{cls.__qualname__}"
        return dict(sorted(out.items()))

    def _clash_error(self, name: str) -> PluginError:
        origins = self.clashes()[name]
        return PluginError(
            f"{self.kind} name {name!r} is registered twice in entry-point group "
            f"{self.group!r}, by {' and by '.join(origins)}: rotorlab cannot tell which one "
            "you mean. Uninstall one of the distributions, or have one renamed; the other "
            f"{self.kind} names are unaffected",
            name=name,
            origins=origins,
        )

    # -- registration at run time ------------------------------------------------------
    def register(self, name: str, cls: type[T] | None = None) -> Any:
        """Register ``cls`` under ``name`` at run time (also usable as a decorator).

        Entry points are the normal way; this is for notebooks and tests.
        """

        def deco(c: type[T]) -> type[T]:
            self._check_class(name, c)
            if name in self._discover() or name in self._extra or name in self._clashes:
                raise PluginError(
                    f"a {self.kind} named {name!r} is already registered; choose another name",
                    name=name,
                )
            self._extra[name] = c
            return c

        return deco(cls) if cls is not None else deco

    def unregister(self, name: str) -> None:
        """Remove a plugin registered with :meth:`register`."""
        self._extra.pop(name, None)

    # -- lookup ------------------------------------------------------------------------
    def _check_class(self, name: str, obj: Any) -> None:
        base = self.interface
        if not (isinstance(obj, type) and issubclass(obj, base)):
            raise PluginError(
                f"{self.kind} plugin {name!r} must be a subclass of "
                f"{base.__module__}.{base.__qualname__}, got {obj!r}",
                name=name,
            )
        problems = contract_problems(base, obj)
        if problems:
            raise PluginError(
                f"{self.kind} plugin {name!r} ({obj.__module__}.{obj.__qualname__}) does not "
                f"meet the {base.__qualname__} contract: {'; '.join(problems)} (see "
                "docs/plugins.md)",
                name=name,
                problems=problems,
            )

    def get(self, name: str) -> type[T]:
        """The class registered as ``name``.

        Raises
        ------
        PluginError
            For an unknown name (:class:`~rotorlab.errors.UnknownModelError`, with close
            matches), an object of the wrong type or a class that does not meet the
            interface's contract (naming what is missing).
        """
        if not isinstance(name, str):
            raise PluginError(f"{self.kind} name must be a string, got {name!r}")
        if name in self._extra:
            return self._extra[name]
        if name in self._loaded:
            return self._loaded[name]
        eps = self._discover()
        if name in self._clashes:
            raise self._clash_error(name)
        if name not in eps:
            known = self.names()
            close = difflib.get_close_matches(name, known, n=3, cutoff=0.5)
            hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
            raise UnknownModelError(
                f"unknown {self.kind} {name!r}{hint} Installed: {', '.join(known) or 'none'}",
                name=name,
                known=known,
            )
        try:
            obj = eps[name].load()
        except Exception as exc:
            raise PluginError(
                f"{self.kind} plugin {name!r} ({_origin(eps[name])}) could not be imported: "
                f"{type(exc).__name__}: {exc}",
                name=name,
            ) from exc
        self._check_class(name, obj)
        self._loaded[name] = obj
        return obj

    def name_of(self, part: Any) -> str | None:
        """The registered name of a part's class (an instance or a class), or None.

        A name registered at run time or already imported, or one whose entry point names
        the class's own ``module:Class``, is found without importing any other plugin;
        only a class registered under another import path (a re-export) has every plugin
        of the group imported to compare."""
        cls = part if isinstance(part, type) else type(part)
        path = f"{cls.__module__}:{cls.__qualname__}"
        eps = self._discover()
        for name in self.names():
            known = self._extra.get(name) or self._loaded.get(name)
            if known is cls:
                return name
            if known is None and name in eps and eps[name].value == path:
                try:
                    if self.get(name) is cls:
                        return name
                except PluginError:
                    continue
        for name in self.names():
            try:
                if self.get(name) is cls:
                    return name
            except PluginError:
                continue
        return None

    def class_of(self, spec: Any) -> type[T]:
        """The class of ``spec`` (a registered name or a class), checked."""
        if isinstance(spec, type):
            self._check_class(getattr(spec, "__name__", repr(spec)), spec)
            return spec
        if isinstance(spec, str):
            return self.get(spec)
        raise PluginError(
            f"a {self.kind} must be given as a name, a class or an instance, got {spec!r}"
        )

    def check_instance(self, part: Any) -> Any:
        """``part`` if it is an instance of the interface that meets its contract (the
        attributes the rest of rotorlab reads); a :class:`~rotorlab.errors.PluginError`
        naming what is missing otherwise."""
        self._check_class(type(part).__name__, type(part))
        missing = [a for a in getattr(self.interface, "requires", {}) if not hasattr(part, a)]
        if missing:
            raise PluginError(
                f"{self.kind} {part!r} lacks {', '.join(missing)} (required by "
                f"{self.interface.__qualname__}: see docs/plugins.md)",
                missing=missing,
            )
        return part

    def resolve(self, spec: Any, **options: Any) -> T:
        """An instance from a name, a class or an instance.

        Parameters
        ----------
        spec
            Registered name, subclass of the interface, or an instance of it.
        **options
            The options (attrs fields) of the class (not allowed with an instance).

        Raises
        ------
        PluginError
            Unknown names (:class:`~rotorlab.errors.UnknownModelError`), classes that do
            not meet the contract, options given with an instance.
        UnknownOptionError
            An option the class does not declare, listing those it does.
        """
        base = self.interface
        if isinstance(spec, base):
            if options:
                raise PartOptionsError(
                    f"options {sorted(options)} cannot be applied to the {self.kind} "
                    f"instance {spec!r}; pass its name or class instead",
                    options=sorted(options),
                )
            return self.check_instance(spec)
        cls = self.class_of(spec)
        accepted = self.options_of(cls)
        unknown = [k for k in options if k not in accepted]
        if unknown:
            raise unknown_options(
                unknown, accepted, f"{self.kind} {getattr(cls, 'name', cls.__name__)!r}"
            )
        return self.check_instance(cls(**options))

    @staticmethod
    def options_of(cls: type) -> list[str]:
        """The options of a part class: its attrs option fields (:mod:`rotorlab._fields`)."""
        return list(option_fields(cls))


def contract_problems(interface: type, cls: type) -> list[str]:
    """What the part class ``cls`` lacks of the contract of ``interface`` (empty: none).

    A part class is an attrs class whose init fields are its options (a class that writes
    its own ``__init__`` is refused: its options could not be read, evolved or written to a
    case file), implements every abstract hook of the interface, and provides every
    attribute the interface lists in its ``requires`` (a field, a property or a class
    attribute).
    """
    problems = []
    if not attrs.has(cls):
        problems.append(
            "it is not an attrs class (decorate it with @attrs.define or @attrs.frozen and "
            "declare its options as fields, e.g. with rotorlab.option)"
        )
    elif "__init__" in cls.__dict__ and "__attrs_attrs__" not in cls.__dict__:
        problems.append(
            "it defines its own __init__ without being an attrs class itself (decorate it "
            "with @attrs.define and declare its options as fields)"
        )
    abstract = sorted(getattr(cls, "__abstractmethods__", ()))
    if abstract:
        problems.append(f"it does not implement {', '.join(abstract)}")
    fields = attrs.fields_dict(cls) if attrs.has(cls) else {}
    for attr, why in getattr(interface, "requires", {}).items():
        if attr in interface.__dict__:  # a placeholder on the interface: override it
            if getattr(cls, attr, None) is interface.__dict__[attr]:
                problems.append(f"it does not set {attr!r} ({why})")
            continue
        if attr in fields or hasattr(cls, attr):
            continue
        problems.append(f"it lacks {attr!r} ({why})")
    return problems


def carry_part(
    registry: Registry[Any], current: Any, spec: Any = None, options: dict[str, Any] | None = None
) -> Any:
    """The one rule by which a part named anywhere (a keyword, a case file, a command-line
    flag) replaces the part a case or a setting already has.

    * ``spec`` None: ``current`` with ``options`` applied (``attrs.evolve``);
    * ``spec`` an instance: it is used as given (no options allowed with it);
    * ``spec`` the class of ``current`` (by name or class): ``current`` itself without
      options, ``current`` evolved with them otherwise -- the case's options are kept;
    * a different class: its defaults, then every option of ``current`` that both classes
      declare and that ``current`` sets to a value other than its own class's default (a
      default is not a choice of the case), then ``options`` on top.  The options of
      ``current`` that the new class does not declare (or refuses) and that differ from
      their defaults are reported in one :class:`~rotorlab.errors.OptionsNotCarried`
      warning.

    Raises
    ------
    PluginError, UnknownOptionError
        As :meth:`Registry.resolve`.
    """
    options = dict(options or {})
    if spec is None:
        if current is None:
            raise PluginError(f"no {registry.kind} given and none to keep")
        return registry.check_instance(
            evolve_options(current, options, what=f"the {registry.kind} {current!r}")
        )
    if isinstance(spec, registry.interface):
        return registry.resolve(spec, **options)
    cls = registry.class_of(spec)
    if current is not None and type(current) is cls:
        if not options:
            return current
        return registry.check_instance(
            evolve_options(current, options, what=f"the {registry.kind} {current!r}")
        )
    if current is None:
        return registry.resolve(cls, **options)
    accepted = set(registry.options_of(cls))
    unknown = [k for k in options if k not in accepted]
    if unknown:
        registry.resolve(cls, **options)  # raises the UnknownOptionError
    old_defaults = option_defaults(type(current))
    set_by_case = {
        k: v
        for k, v in option_values(current).items()
        if not (k in old_defaults and _same(v, old_defaults[k]))
    }
    carried = {k: v for k, v in set_by_case.items() if k in accepted and k not in options}
    lost = {k: v for k, v in set_by_case.items() if k not in accepted}
    while True:
        try:
            part = registry.resolve(cls, **{**carried, **options})
            break
        except InputError as exc:
            bad = exc.diagnostics.get("parameter")
            if bad not in carried:
                raise
            lost[bad] = carried.pop(bad)
    if lost:
        listed = ", ".join(f"{k} = {v!r}" for k, v in lost.items())
        warnings.warn(
            OptionsNotCarried(
                f"the {registry.kind} {getattr(cls, 'name', cls.__name__)!r} replaces "
                f"{getattr(current, 'name', type(current).__name__)!r} and cannot take its "
                f"option(s) {listed}; they are dropped",
                lost,
            ),
            stacklevel=2,
        )
    return part


def _same(a: Any, b: Any) -> bool:
    try:
        return bool(a == b)
    except Exception:  # arrays and the like compare elementwise: not a default
        return False


def _origin(ep: EntryPoint) -> str:
    """``"<distribution> <version> (<module:Class>)"`` of an entry point."""
    dist = getattr(ep, "dist", None)
    name = getattr(dist, "name", None) or "an unknown distribution"
    version = getattr(dist, "version", None)
    label = f"{name} {version}" if version else name
    return f"{label} ({ep.value})"


_REGISTRIES: dict[str, Registry[Any]] = {
    "rotorlab.periodic_solvers": Registry(
        "rotorlab.periodic_solvers", "rotorlab.periodic.base:PeriodicSolver", "periodic solver"
    ),
    "rotorlab.blades": Registry("rotorlab.blades", "rotorlab.blade.base:Blade", "blade model"),
    "rotorlab.inflow": Registry(
        "rotorlab.inflow", "rotorlab.inflow.base:InflowModel", "inflow model"
    ),
    "rotorlab.aerodynamics": Registry(
        "rotorlab.aerodynamics", "rotorlab.aero.base:Aerodynamics", "aerodynamics model"
    ),
    "rotorlab.trim": Registry(
        "rotorlab.trim", "rotorlab.trim.base:TrimProcedure", "trim procedure"
    ),
    "rotorlab.models": Registry(
        "rotorlab.models", "rotorlab.models.base:AeroelasticModel", "aeroelastic model"
    ),
    "rotorlab.bodies": Registry("rotorlab.bodies", "rotorlab.body.base:BodyModel", "body model"),
    "rotorlab.inflow_dynamics": Registry(
        "rotorlab.inflow_dynamics", "rotorlab.inflow.dynamic:InflowDynamics", "inflow dynamics"
    ),
}


def registries() -> dict[str, Registry[Any]]:
    """All registries, keyed by entry-point group."""
    return dict(_REGISTRIES)


def get_registry(group: str) -> Registry[Any]:
    """The registry of one entry-point group (e.g. ``"rotorlab.inflow"``)."""
    try:
        return _REGISTRIES[group]
    except KeyError:
        close = difflib.get_close_matches(group, list(_REGISTRIES), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise PluginError(f"unknown plugin group {group!r}{hint}") from None


def plugin_getter(group: str) -> Callable[..., Any]:
    """A ``get_X(spec, **options)`` function for one group (used by each subpackage)."""
    reg = _REGISTRIES[group]

    def getter(spec: Any, **options: Any) -> Any:
        return reg.resolve(spec, **options)

    getter.__doc__ = (
        f"A {reg.kind} from a registered name, a class or an instance.\n\n"
        f"Names come from entry-point group ``{group}``; see ``rotorlab plugins``."
    )
    return getter
