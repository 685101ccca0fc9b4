"""Rotor-level parameters, modal damping, flight condition and the :class:`RotorCase`.

Where each physical parameter lives (one place each; every analysis reads it from there):

=============================  ===============================================================
owner                          parameters
=============================  ===============================================================
the blade (``case.blade``)     mass, EI_2, EI_3, GJ, I_m2, I_m3, k_A, X_I, X_A, X_II, pretwist,
                               chord (so the semichord b and the solidity), hub offset e1,
                               precone beta_p (:mod:`rotorlab.blade.sections`)
the aerodynamics               lift slope a, c_d0, tip loss B, reversed-flow factor F
(``case.aerodynamics``)        (and any option of a plugin model)
:class:`RotorParameters`       n_b, Lock number gamma, C_DP, elastic coupling R_C, the Fig. 3
                               offsets (hub height, centre-of-mass offset)
:class:`ModalDamping`          viscous structural damping per rotating mode (eta_S)
:class:`FlightCondition`       mu, C_W, flight-path angle, theta_0 and alpha_R of moment trim
=============================  ===============================================================

:meth:`RotorCase.with_overrides` changes any of them by a flat name (what ``rotorlab ...
--set NAME=VALUE`` uses), routing the name to its owner; ``semichord`` is accepted as the
blade's ``chord / 2``.

The paper's named cases (:func:`rotorlab.cases.get_case`) are built from these classes; the
trim and the equations of motion depend on this module only.
"""

from __future__ import annotations

import difflib
import os
from typing import Any

import attrs

from rotorlab._fields import evolve_options, option, option_fields, spec_of
from rotorlab.errors import InputError
from rotorlab.registry import carry_part, get_registry

__all__ = [
    "FlightCondition",
    "ModalDamping",
    "RotorCase",
    "RotorParameters",
    "override_names",
]


@attrs.frozen(kw_only=True)
class RotorParameters:
    """Rotor-level parameters that belong to neither the blade nor the aerodynamics.

    Attributes
    ----------
    n_blades : int
        Number of blades n_b (paper: 4).
    lock_number : float
        gamma = rho_A a c R^4 / I_b, with c the blade's reference chord and
        I_b = int m r^2 dr (paper: 5.5).  It fixes the air density; gamma = 0 is vacuum.
    parasite_drag : float
        C_DP = f / (pi R^2), equivalent flat-plate area over disk area (paper: 0.01; the
        paper does not define C_DP, this reading is documented in docs/theory.md).
    coupling : float
        Elastic coupling constant R_C in [0, 1]: the principal bending axes of the blade
        turn through R_C theta_G with the pitch (paper: 1, full coupling).  Used by the
        equations of motion; the trim's flap-only model does not depend on it.
    hub_height : float
        Height of the hub above the fuselage centre of mass, / R (Fig. 3 offsets; paper: 0).
    cg_offset : float
        Longitudinal offset of the centre of mass ahead of the shaft, / R (paper: 0).
    """

    n_blades: int = option(4, kind="integer", low=1, high=100, doc="number of blades n_b")
    lock_number: float = option(5.5, low=0.0, high=1000.0, doc="Lock number gamma")
    parasite_drag: float = option(
        0.01, low=0.0, high=10.0, doc="C_DP = f / (pi R^2), flat-plate area over disk area"
    )
    coupling: float = option(1.0, low=0.0, high=1.0, doc="elastic coupling constant R_C")
    hub_height: float = option(
        0.0, kind="length", low=-10.0, high=10.0, doc="hub height above the centre of mass"
    )
    cg_offset: float = option(
        0.0, kind="length", low=-10.0, high=10.0, doc="centre of mass ahead of the shaft"
    )


def _naming_the_keywords(exc: InputError, keys: list[str], overrides: dict) -> InputError:
    """``exc`` as it stands when its message names one of the keywords ``keys`` the caller
    gave, else with them in front (``semichord=0.0: UniformBlade.chord ... must be > 0``),
    so that the message names what the caller typed."""
    if any(k in str(exc) for k in keys):
        return exc
    given = ", ".join(f"{k}={overrides[k]!r}" for k in keys)
    return InputError(f"{given}: {exc}", **{**exc.diagnostics, "parameter": keys[0]})


def _damping_tuple(family: str) -> Any:
    """The converter of ModalDamping's field ``family`` (its errors name ``damping.family``)."""

    def convert(value: Any) -> tuple[float, ...]:
        if isinstance(value, str | bytes):
            raise InputError(
                f"damping.{family} must be a sequence of fractions of critical damping, one "
                f"per mode (e.g. (0.005, 0.0008)), got the text {value!r}",
                parameter=family,
            )
        try:
            items = list(value)
        except TypeError:
            items = [value]  # a single number: the first mode
        out = []
        for i, v in enumerate(items):
            if isinstance(v, bool):
                raise InputError(
                    f"damping.{family}[{i}] must be a number, got {v!r}", parameter=family
                )
            try:
                out.append(float(v))
            except (TypeError, ValueError) as exc:
                raise InputError(
                    f"damping.{family}[{i}] must be a number, got {v!r}", parameter=family
                ) from exc
        return tuple(out)

    return convert


def _damping_field(family: str) -> Any:
    return option(
        (),
        kind="numbers",
        low=0.0,
        high=1.0,
        converter=_damping_tuple(family),
        doc=f"viscous damping of each {family} mode, fraction of critical",
    )


@attrs.frozen(kw_only=True)
class ModalDamping:
    """Viscous structural damping per rotating mode, fraction of critical (eta_S).

    Each field is a tuple over the modes of the family (a single number is the first
    mode's); missing modes are undamped.  In the equations of motion mode i of a family
    gets the generalised damping force 2 eta_i omega_i M_i q_i' (omega_i its rotating
    frequency, M_i its generalised mass).  Paper: zero unless stated; Figs. 12-13 also 0.005
    in the first lag mode and 0.0008 in the second.
    """

    flap: tuple[float, ...] = _damping_field("flap")
    lag: tuple[float, ...] = _damping_field("lag")
    torsion: tuple[float, ...] = _damping_field("torsion")

    def of(self, family: str, n: int) -> tuple[float, ...]:
        """Damping of the first ``n`` modes of ``family`` ('flap', 'lag', 'torsion')."""
        values = getattr(self, family)
        return tuple(values[i] if i < len(values) else 0.0 for i in range(n))

    @classmethod
    def paper(cls) -> ModalDamping:
        """The seed's Figs. 12-13 damping: 0.005 in lag 1, 0.0008 in lag 2."""
        return cls(lag=(0.005, 0.0008))


@attrs.frozen(kw_only=True)
class FlightCondition:
    """Flight condition and trim targets, nondimensional.

    Attributes
    ----------
    mu : float
        Advance ratio V cos(alpha_R) / (Omega R), 0 <= mu <= 1.
    C_W : float
        Weight coefficient W / (rho_A pi R^2 (Omega R)^2) for propulsive trim (paper: 0.005).
    flight_path_angle : float
        gamma_F, rad, climb positive (paper: 0).
    theta_0 : float
        Collective pitch for moment trim, rad (paper: 8.2 deg = 0.1432 rad).
    alpha_R : float
        Rotor angle of attack for moment trim, rad (paper: 0).
    """

    mu: float = option(0.0, low=0.0, high=1.0, doc="advance ratio")
    C_W: float = option(0.005, low=0.0, high=1.0, low_open=True, doc="weight coefficient C_W")
    flight_path_angle: float = option(
        0.0, kind="angle", low=-1.6, high=1.6, doc="flight-path angle gamma_F, climb positive"
    )
    theta_0: float = option(
        0.1432, kind="angle", low=-1.0, high=1.0, doc="collective pitch of moment trim"
    )
    alpha_R: float = option(
        0.0, kind="angle", low=-1.6, high=1.6, doc="rotor angle of attack of moment trim"
    )


def _default_aerodynamics() -> Any:
    return get_registry("rotorlab.aerodynamics").resolve("quasi-steady")


def _check_part(group: str, what: str):
    def check(_inst: Any, _att: Any, value: Any) -> None:
        reg = get_registry(group)
        base = reg.interface
        if not isinstance(value, base):
            raise InputError(
                f"case.{what} must be a {base.__module__}.{base.__qualname__} instance, "
                f"got {value!r}",
                parameter=what,
            )
        reg.check_instance(value)

    return check


def _resolve_part(group: str, current: Any, spec: Any, options: dict[str, Any]) -> Any:
    """``spec`` (name, class, instance, or None: the current part) with ``options``, by the
    carry-options rule (:func:`rotorlab.registry.carry_part`)."""
    return carry_part(get_registry(group), current, spec, options)


def _resolve_blade(current: Any, spec: Any, options: dict[str, Any]) -> Any:
    if isinstance(spec, str | os.PathLike) and str(spec).lower().endswith(".csv"):
        return get_registry("rotorlab.blades").get("tabulated").from_csv(spec, **options)
    return _resolve_part("rotorlab.blades", current, spec, options)


#: the unit a quantity of each convertible kind is converted to
_UNITS = {"angle": "rad", "per_angle": "1/rad"}


def _with_unit(owner: Any, key: str, value: Any) -> Any:
    """``value`` of the flat parameter ``key`` with a unit (``"8.2deg"``, a pint quantity)
    converted once, when its field is an angle or a number per angle; plain numbers and
    every other value pass unchanged (the field checks them)."""
    name = key[len("damping_") :] if key.startswith("damping_") else key
    field = option_fields(owner).get(name)
    if field is None:
        return value
    unit = _UNITS.get(spec_of(field).kind)
    quantity = isinstance(value, str) or (hasattr(value, "to") and hasattr(value, "units"))
    if unit is None or not quantity:
        return value
    # start-up: pint (~0.7 s) is imported with rotorlab.units only when a value has a unit
    from rotorlab.units import magnitude

    return magnitude(value, key, unit)


#: flat override names that are aliases: name -> (owner, field, transform)
_ALIASES = {"semichord": ("blade", "chord", lambda b: 2.0 * float(b))}


def override_names(case: RotorCase) -> dict[str, str]:
    """Every flat parameter name :meth:`RotorCase.with_overrides` accepts -> its owner
    (``"rotor"``, ``"flight"``, ``"damping"``, ``"aerodynamics"`` or ``"blade"``)."""
    names: dict[str, str] = {}
    names.update({a.name: "rotor" for a in attrs.fields(RotorParameters)})
    names.update({a.name: "flight" for a in attrs.fields(FlightCondition)})
    names.update({f"damping_{a.name}": "damping" for a in attrs.fields(ModalDamping)})
    names.update({k: "aerodynamics" for k in option_fields(case.aerodynamics)})
    names.update({k: "blade" for k in option_fields(case.blade)})
    for alias, (owner, field, _t) in _ALIASES.items():
        if field in names and names[field] == owner:
            names[alias] = owner
    return names


@attrs.frozen(kw_only=True)
class RotorCase:
    """A complete rotor configuration: blade, aerodynamics, rotor parameters, damping,
    flight condition.

    Attributes
    ----------
    name : str
        Label (the paper's case name for the named cases).
    blade : rotorlab.blade.Blade
        Sectional properties, hub offset and precone.
    aerodynamics : rotorlab.aero.Aerodynamics
        The sectional aerodynamics with its options (default quasi-steady, F = 1).
    rotor : RotorParameters
    damping : ModalDamping
    flight : FlightCondition
    """

    name: str
    blade: Any = attrs.field(validator=_check_part("rotorlab.blades", "blade"))
    aerodynamics: Any = attrs.field(
        factory=_default_aerodynamics,
        validator=_check_part("rotorlab.aerodynamics", "aerodynamics"),
    )
    rotor: RotorParameters = attrs.field(factory=RotorParameters)
    damping: ModalDamping = attrs.field(factory=ModalDamping)
    flight: FlightCondition = attrs.field(factory=FlightCondition)

    @property
    def solidity(self) -> float:
        """sigma = n_b c_ref / (pi R) with the blade's reference chord (paper: 0.07)."""
        return self.rotor.n_blades * self.blade.reference_chord / 3.141592653589793

    def with_parts(
        self,
        *,
        blade: Any = None,
        blade_options: dict[str, Any] | None = None,
        aerodynamics: Any = None,
        aerodynamics_options: dict[str, Any] | None = None,
    ) -> RotorCase:
        """A new case with the blade and/or the aerodynamics replaced.

        Parameters
        ----------
        blade : str, class, Blade or path, optional
            A registered blade name (entry-point group ``rotorlab.blades``: ``"uniform"``,
            ``"tabulated"``, a plugin's), a :class:`~rotorlab.blade.Blade` subclass or
            instance, or the path of a ``.csv`` table
            (:meth:`~rotorlab.blade.TabulatedBlade.from_csv`).
        blade_options : dict, optional
            Constructor options of a named or class blade (the ``from_csv`` options for
            a table).
        aerodynamics : str, class or Aerodynamics, optional
            A registered name (group ``rotorlab.aerodynamics``), a subclass or an instance.
        aerodynamics_options : dict, optional
            Constructor options of a named or class aerodynamics.

        The part replaces the case's by the carry-options rule
        (:func:`rotorlab.registry.carry_part`): the case's own part (no name, or its own
        name) keeps its options and takes these on top; another part starts from its
        defaults, takes every option of the case's part it also declares (where the case set
        it) and these on top, and says which it could not carry
        (:class:`~rotorlab.errors.OptionsNotCarried`).

        Raises
        ------
        InputError
            Unknown options (:class:`~rotorlab.errors.UnknownOptionError`, listing those
            the model takes), bad values.
        PluginError
            Unknown names, with close matches.
        """
        changes: dict[str, Any] = {}
        if blade is not None or blade_options:
            changes["blade"] = _resolve_blade(self.blade, blade, dict(blade_options or {}))
        if aerodynamics is not None or aerodynamics_options:
            changes["aerodynamics"] = _resolve_part(
                "rotorlab.aerodynamics",
                self.aerodynamics,
                aerodynamics,
                dict(aerodynamics_options or {}),
            )
        return attrs.evolve(self, **changes) if changes else self

    def _owner(self, owner: str) -> Any:
        return getattr(self, owner)

    def with_overrides(self, **overrides: Any) -> RotorCase:
        """A new case with parameters changed by their flat names.

        Names are the fields of :class:`RotorParameters` and :class:`FlightCondition`
        (``C_W=0.006``, ``n_blades=2``, ``mu=0.3``), ``damping_flap``, ``damping_lag``,
        ``damping_torsion`` (tuples), the constructor options of the case's aerodynamics
        (``cd0``, ``lift_slope``, ``tip_loss``, ``reverse_flow``, a plugin's own options) and
        the parameters of an attrs blade (``chord``, ``X_A``, ``pretwist``, ``I_m2`` ...;
        ``semichord`` sets ``chord = 2 semichord``).

        Raises
        ------
        InputError
            For an unknown name, with the close matches.
        """
        owners = override_names(self)
        groups: dict[str, dict[str, Any]] = {
            k: {} for k in ("rotor", "flight", "damping", "aerodynamics", "blade")
        }
        given: dict[str, list[str]] = {k: [] for k in groups}
        for key in overrides:
            if key in owners:
                given[owners[key]].append(key)
        for key, value in overrides.items():
            if key not in owners:
                known = sorted(owners)
                close = difflib.get_close_matches(key, known, n=3)
                hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
                raise InputError(
                    f"unknown case parameter {key!r}{hint} Known: {', '.join(known)}",
                    parameter=key,
                )
            owner = owners[key]
            value = _with_unit(self._owner(owner), key, value)
            if key in _ALIASES:
                _o, field, transform = _ALIASES[key]
                try:
                    groups[owner][field] = transform(value)
                except (TypeError, ValueError) as exc:
                    raise InputError(f"{key} must be a number, got {value!r}") from exc
            elif owner == "damping":
                groups[owner][key[len("damping_") :]] = value
            else:
                groups[owner][key] = value
        changes: dict[str, Any] = {}
        build = {
            "rotor": lambda g: attrs.evolve(self.rotor, **g),
            "flight": lambda g: attrs.evolve(self.flight, **g),
            "damping": lambda g: attrs.evolve(self.damping, **g),
            "aerodynamics": lambda g: evolve_options(self.aerodynamics, g),
            "blade": lambda g: evolve_options(self.blade, g),
        }
        for owner, make in build.items():
            if not groups[owner]:
                continue
            try:
                changes[owner] = make(groups[owner])
            except InputError as exc:
                raise _naming_the_keywords(exc, given[owner], overrides) from exc
        return attrs.evolve(self, **changes) if changes else self
