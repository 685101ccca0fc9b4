"""The hub offset e_1 in the equations of motion, by value.

In vacuum, hover, zero pitch and with a vanishing section inertia (I_m2 = I_m3 = 1e-12),
the k = 0 flap and lag equations are the blade's own uncoupled rotating-beam problems
(seed Eq. 12 with the tension of the offset blade, T(x0) = int m (e_1 + s) ds), so their
frequencies are the blade's rotating modes' (rotorlab.blade, validated with a hub offset
against the Frobenius series in tests/blade/test_published_frequencies.py::
test_rotorlab_hub_offset_matches_reference): measured 2.0e-11 (the conditioning of the
1e-12 torsion inertia), asserted 1e-9.  The offset moves them by 4.5 to 15 % (e_1 = 0.05),
so a fault in the equations' own e_1 terms -- the
centrifugal tension and the lag equation's -m v, which are assembled separately from the
blade's mode solution -- is seen.  A mutation dropping e_1 from the equations' section
parameters passed the equations' physics, reference, rigid-limit, derivation, convergence
and parameter-walk tests (75): the walk sees the offset through the modes.
"""

from __future__ import annotations

import attrs
import numpy as np
import pytest

from rotorlab.cases import get_case
from tests.equations.test_physics import first_order_eigs, vacuum_model

MODES = (2, 2, 1)


@pytest.mark.parametrize("e1", [0.0, 0.05])
def test_vacuum_hover_bending_frequencies_with_a_hub_offset_are_the_modes(e1):
    blade = attrs.evolve(get_case("soft-inplane").blade, I_m2=1e-12, I_m3=1e-12, hub_offset=e1)
    lam = first_order_eigs(vacuum_model(blade, modes=MODES))
    freqs = np.sort(np.abs(lam.imag))[::2]
    modes = blade.rotating_modes(*MODES, basis=5)
    bending = np.sort(np.r_[modes.flap.frequencies, modes.lag.frequencies])
    np.testing.assert_allclose(freqs[:4], bending, rtol=1e-9)
    if e1:
        plain = attrs.evolve(blade, hub_offset=0.0).rotating_modes(*MODES, basis=5)
        unset = np.sort(np.r_[plain.flap.frequencies, plain.lag.frequencies])
        assert np.max(np.abs(bending / unset - 1)) > 1e-2
