"""The rotor on its body: N blades (identical or dissimilar) in multiblade coordinates, a
body the hub sits on, inflow states; stability in the fixed frame.

>>> from rotorlab.cases import get_case
>>> from rotorlab.models import get_model
>>> from rotorlab.trim import trim
>>> case = get_case("soft-inplane")
>>> model = get_model("cflt", case=case, trim=trim(case, "propulsive", mu=0.0))
>>> rotor = Rotor(model, n_blades=4)
>>> result = rotor_stability(rotor, rotor.constant_matrix())
>>> e = result.least_damped("regressing lag 1")
>>> round(e.imag, 3)  # 1 - 0.727: the regressing lag mode in the fixed frame
0.273

* :class:`Multiblade` -- the Coleman transformation of states, equations and Floquet results;
* :class:`Rotor` -- the perturbation system of N blades, a body and inflow states;
* :func:`rotor_stability` -- labelled fixed-frame exponents (constant coefficients in hover,
  Floquet over the blade passage or the revolution otherwise).

``docs/theory/rotor.md`` derives every term.
"""

from rotorlab.rotor.multiblade import Multiblade
from rotorlab.rotor.rotor import Rotor, hub_rotation
from rotorlab.rotor.speed import at_rotor_speed
from rotorlab.rotor.stability import (
    RotorExponent,
    RotorStabilityResult,
    label_rotor_modes,
    mode_names,
    rotor_stability,
)

__all__ = [
    "Multiblade",
    "Rotor",
    "RotorExponent",
    "RotorStabilityResult",
    "at_rotor_speed",
    "hub_rotation",
    "label_rotor_modes",
    "mode_names",
    "rotor_stability",
]
