"""Aeroelastic models of the blade: the coupled flap-lag-torsion (``cflt``) and flap-lag
(``flap-lag``) equations, composed from a blade, an aerodynamics, an inflow and a trim.

>>> from rotorlab.cases import get_case
>>> from rotorlab.trim import trim
>>> case = get_case("soft-inplane")
>>> model = get_model("cflt", case=case, trim=trim(case, "propulsive", mu=0.3))
>>> model.labels
('flap 1', 'flap 2', 'lag 1', 'lag 2', 'torsion 1', 'torsion 2')

Every part is replaceable by name, class or instance (``aerodynamics="quasi-steady"``,
``inflow="drees"``, a Blade instance), and the registry group is ``rotorlab.models``.
"""

from __future__ import annotations

from typing import Any

import attrs

from rotorlab._fields import option_fields, unknown_options
from rotorlab._threads import with_limited_blas
from rotorlab.errors import InputError
from rotorlab.models.base import AeroelasticModel
from rotorlab.models.galerkin import CoupledFlapLagTorsion, FlapLag, GalerkinBladeModel
from rotorlab.models.operating import OperatingPoint
from rotorlab.models.stability import (
    ModalExponent,
    StabilityResult,
    floquet_stability,
    label_exponents,
)
from rotorlab.registry import carry_part, get_registry

__all__ = [
    "AeroelasticModel",
    "CoupledFlapLagTorsion",
    "FlapLag",
    "GalerkinBladeModel",
    "ModalExponent",
    "OperatingPoint",
    "StabilityResult",
    "floquet_stability",
    "get_model",
    "label_exponents",
]


@with_limited_blas
def get_model(
    spec: Any = "cflt",
    *,
    case: Any = None,
    trim: Any = None,
    blade: Any = None,
    blade_options: dict | None = None,
    aerodynamics: Any = None,
    aerodynamics_options: dict | None = None,
    inflow: Any = None,
    **options: Any,
) -> AeroelasticModel:
    """An aeroelastic model by name (``"cflt"``, ``"flap-lag"``), class or instance.

    Parameters
    ----------
    spec : str, class or AeroelasticModel
        The model (entry-point group ``rotorlab.models``).
    case : RotorCase, optional
        Supplies the blade, aerodynamics, Lock number, coupling R_C and modal damping.
    trim : TrimResult
        The trim state (required): ``rotorlab.trim.trim(case, ...)``.
    blade : Blade or str, optional
        Replaces the case's blade (by the carry-options rule of
        :func:`rotorlab.registry.carry_part`; ``blade_options`` on top).
    aerodynamics : Aerodynamics, class or str, optional
        Replaces the case's aerodynamics (likewise, ``aerodynamics_options``).
    inflow : InflowModel or str, optional
        Replaces the trim's inflow distribution.
    **options
        The model's options (its attrs fields): ``modes=(2, 2, 2)``, ``basis=5``,
        ``quadrature``, ``aero_points`` ...; and the inputs ``lock_number``, ``coupling``,
        ``damping`` in place of the case's.

    Raises
    ------
    PluginError
        An unknown name (with close matches) or a class that does not meet the contract.
    UnknownOptionError
        An option the model does not declare.
    """
    reg = get_registry("rotorlab.models")
    if isinstance(spec, AeroelasticModel):
        if options or case is not None or trim is not None:
            raise InputError("options cannot be applied to an existing model instance")
        return reg.check_instance(spec)
    cls = reg.class_of(spec)
    kw: dict[str, Any] = {}
    if case is not None:
        if isinstance(case, str):
            raise InputError(
                f"case must be a RotorCase, got the name {case!r}: resolve it first with "
                f"rotorlab.cases.get_case({case!r})",
                parameter="case",
            )
        kw.update(
            blade=case.blade,
            aerodynamics=case.aerodynamics,
            lock_number=case.rotor.lock_number,
            coupling=case.rotor.coupling,
            damping=case.damping,
        )
    if blade is not None or blade_options:
        kw["blade"] = carry_part(
            get_registry("rotorlab.blades"), kw.get("blade"), blade, blade_options
        )
    if aerodynamics is not None or aerodynamics_options:
        kw["aerodynamics"] = carry_part(
            get_registry("rotorlab.aerodynamics"),
            kw.get("aerodynamics"),
            aerodynamics,
            aerodynamics_options,
        )
    if inflow is not None:
        kw["inflow"] = inflow
    kw["trim"] = trim
    accepted = [f.alias or f.name for f in attrs.fields(cls) if f.init]
    unknown = [k for k in options if k not in accepted]
    if unknown:
        raise unknown_options(unknown, list(option_fields(cls)), f"the model {cls.name!r}")
    kw.update(options)
    missing = [k for k in ("blade", "aerodynamics", "lock_number") if k not in kw]
    if missing:
        raise InputError(
            f"get_model needs a case or explicit {', '.join(missing)}", parameter=missing[0]
        )
    return reg.check_instance(cls(**kw))
