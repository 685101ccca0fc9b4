"""The section's centre-of-mass offset X_I in the equations' mass matrix, by value and sign.

docs/theory/equations.md: the mass centre lies X_I ahead of the elastic axis (toward the
leading edge), so at zero pitch a nose-up twist phi lifts it by X_I phi and its vertical
displacement is w + X_I phi: the kinetic energy (1/2) m (w' + X_I phi')^2 couples the flap
and torsion accelerations by int m X_I eta_i phi_k dx (the classical inertial coupling of a
section whose centre of gravity is off its elastic axis, as in the typical-section
equations of Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955), and not the lag ones
(second order).  Here with the independent paper blade's modes (tests/reference/
paper_blade.py), in vacuum at zero pitch; measured to rounding.

Why: in vacuum the frequencies cannot see the sign of X_I (flipping it is the similarity
phi -> -phi) and the independent aeroelastic references refuse X_I != 0, so a mutation
X_I -> -X_I in the equations' section parameters passed the 98 tests of tests/aero and the
equations' physics, reference, rigid-limit, walk and derivation tests.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorlab.cases import get_case
from tests.equations.test_physics import second_order, vacuum_model
from tests.reference.paper_blade import paper_blade


@pytest.mark.parametrize("x_i", [0.01, -0.005])
def test_mass_centre_ahead_of_the_elastic_axis_couples_flap_and_torsion(x_i):
    blade = get_case("soft-inplane").with_overrides(X_I=x_i).blade
    model = vacuum_model(blade, theta_0=0.0)
    assert model.labels == ("flap 1", "flap 2", "lag 1", "lag 2", "torsion 1", "torsion 2")
    M, _C, _K = second_order(model)
    modes = paper_blade("soft-inplane").rotating_modes(2, 2, 2, basis=5)
    t, w = np.polynomial.legendre.leggauss(64)
    x, w = (t + 1) / 2, w / 2
    eta, phi = modes.flap.shape(x), modes.torsion.shape(x)
    coupling = x_i * (eta * w) @ phi.T  # m = 1
    np.testing.assert_allclose(M[0:2, 4:6], coupling, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(M[4:6, 0:2], coupling.T, rtol=1e-10, atol=1e-14)
    np.testing.assert_allclose(M[2:4, 4:6], 0.0, atol=1e-14)
    np.testing.assert_allclose(np.diag(M)[:2], np.diag(modes.flap.integrals.mass), rtol=1e-10)
