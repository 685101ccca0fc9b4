"""The rotor at another rotor speed: the nondimensional parameters of Omega = s Omega_case.

Everything in rotorlab is nondimensional by the case's rotor speed Omega_case (time by
1/Omega, stiffnesses by Omega^2, frequencies per rev).  At Omega = s Omega_case the same
physical rotor and body have

* blade stiffnesses EI / (m0 Omega^2 R^4), GJ / ... divided by s^2 (a rigid blade's spring
  frequencies: nu_beta^2 = 1 + (nu_beta,case^2 - 1) / s^2, nu_zeta = nu_zeta,case / s, the
  pitch spring likewise), so the rotating frequencies per rev change as the fan diagram;
* the body's stiffness divided by s^2 and its damping by s (a physical spring and damper:
  its frequency per rev is omega_b / (s Omega_case), its fraction of critical unchanged);
* the same masses, Lock number and aerodynamics (the blades' modal damping stays the same
  fraction of critical: structural damping);

and the trim is the case's (its procedure at the same C_W, or the same collective for a
moment trim: a run-up on the ground is a moment trim at flat pitch).

References
----------
W. Johnson, *Helicopter Theory*, Princeton, 1980, sec. 12.4 (ground resonance against rotor
speed: the body's frequencies fixed in 1/s, the regressing lag frequency (1 - nu_zeta) Omega).
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_positive
from rotorlab.blade import RigidBlade, TabulatedBlade, UniformBlade
from rotorlab.body.base import BodyModel
from rotorlab.errors import InputError

__all__ = ["at_rotor_speed"]


def at_rotor_speed(case: Any, body: Any, speed: float) -> tuple[Any, Any]:
    """(case, body) at the rotor speed ``speed`` times the case's (module docstring)."""
    s = check_positive("rotor_speed", speed)
    if s == 1.0:
        return case, body
    blade = case.blade
    s2 = s * s
    if isinstance(blade, UniformBlade):
        new = attrs.evolve(
            blade,
            flap_stiffness=blade.flap_stiffness / s2,
            lag_stiffness=blade.lag_stiffness / s2,
            torsion_stiffness=blade.torsion_stiffness / s2,
        )
    elif isinstance(blade, RigidBlade):
        Ip, prop = blade.I_m2 + blade.I_m3, blade.I_m2 - blade.I_m3
        pitch2 = (blade.pitch_spring / s2 + prop) / Ip
        new = attrs.evolve(
            blade,
            flap_frequency=float(np.sqrt(1.0 + (blade.flap_frequency**2 - 1.0) / s2)),
            lag_frequency=blade.lag_frequency / s,
            pitch_frequency=float(np.sqrt(max(pitch2, 1e-12))),
        )
    elif isinstance(blade, TabulatedBlade):
        values = dict(blade.values)
        for key in ("flap_stiffness", "lag_stiffness", "torsion_stiffness"):
            if key in values:
                values[key] = np.asarray(values[key], dtype=float) / s2
        new = attrs.evolve(blade, values=values)
    else:
        raise InputError(
            f"rotor_speed: rotorlab rescales the uniform, tabulated and rigid blades; the "
            f"case's blade is {type(blade).__name__}",
            parameter="rotor_speed",
        )
    return attrs.evolve(case, blade=new), (None if body is None else _AtSpeed(body, s))


@attrs.frozen
class _AtSpeed(BodyModel):
    """A body at ``speed`` times the case's rotor speed: K / s^2, C / s."""

    body: Any = attrs.field()
    speed: float = attrs.field(converter=float)

    @property
    def name(self) -> str:  # type: ignore[override]
        return self.body.name

    @property
    def labels(self) -> tuple[str, ...]:
        return self.body.labels

    def matrices(self):
        M, C, K = self.body.matrices()
        return M, np.asarray(C) / self.speed, np.asarray(K) / self.speed**2

    def hub_motion(self) -> np.ndarray:
        return self.body.hub_motion()
