"""The elastic pitch-bending coupling R_C of the equations against an independent
Rayleigh-Ritz solution of the rotating beam with rotated principal axes.

With the pitch theta and the coupling R_C the section's principal bending axes stand at
phi = R_C theta to the rotor plane (R_C = 1: all the pitch outboard of the flexibility,
0: all inboard; seed sec. 2, the structural axes of Hodges & Dowell 1974), so the flapwise
and chordwise stiffnesses and their product are

    EI_ww = EI_3 cos^2 phi + EI_2 sin^2 phi,   EI_vv = EI_3 sin^2 phi + EI_2 cos^2 phi,
    EI_wv = (EI_3 - EI_2) sin phi cos phi

(the rotation of the second-moment tensor of the section's bending stiffness).  In vacuum
(Lock number 0), in hover and with a vanishing section inertia (I_m2 = 1e-12: no rotary
inertia, no propeller moment; with 1e-8 the bending rotary inertia, ~I_m2 beta^2, is
still 1.7e-7 of the second lag frequency) the k = 0 flap-lag frequencies are then those of
K c = omega^2 M c on the blade's uncoupled rotating modes (here the independent paper
blade's, tests/reference/paper_blade.py, the same basis rotorlab's equations use):
K = diag(omega_i^2 M_ii) + the stiffness change int (EI_ww - EI_3) eta'' eta'', int
(EI_vv - EI_2) gamma'' gamma'', int EI_wv eta'' gamma''; the centrifugal terms act in the
rotor plane and do not depend on the pitch.  (The sign of the coupling block does not
change the eigenvalues.)  Measured agreement <= 1.7e-11 of the frequencies (the paper
blade and rotorlab's differ by ~1e-11 in their fitted stiffnesses); asserted 1e-9.

The parameter walk only asserts that ``coupling`` changes the exponents; a mutation making
the time functions cos(R_C theta) into cos(theta) passed test_rigid_limit and
test_physics (whose coupled cases have R_C = 1 or a rigid blade).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from scipy.linalg import eigh

from rotorlab.aero import QuasiSteadyAerodynamics
from rotorlab.cases import get_case
from rotorlab.models import OperatingPoint, floquet_stability, get_model
from rotorlab.periodic import get_solver
from tests.reference.paper_blade import paper_blade

I_M2 = 1e-12
MODES = (2, 2, 1)


def _reference(theta: float, R: float) -> np.ndarray:
    blade = dataclasses.replace(paper_blade("soft-inplane"), I_m2=I_M2, _modes={})
    modes = blade.rotating_modes(flap=MODES[0], lag=MODES[1], torsion=MODES[2], basis=5)
    F, L = modes.flap, modes.lag
    t, w = np.polynomial.legendre.leggauss(64)
    x, w = (t + 1) / 2, w / 2
    e2, g2 = F.shape(x, 2), L.shape(x, 2)
    phi = R * theta
    c, s = math.cos(phi), math.sin(phi)
    EI3, EI2 = blade.EI3, blade.EI2
    ww, vv, wv = EI3 * c * c + EI2 * s * s, EI3 * s * s + EI2 * c * c, (EI3 - EI2) * s * c
    Kf = np.diag(F.frequencies**2 * np.diag(F.integrals.mass)) + (ww - EI3) * (e2 * w) @ e2.T
    Kl = np.diag(L.frequencies**2 * np.diag(L.integrals.mass)) + (vv - EI2) * (g2 * w) @ g2.T
    Kfl = wv * (e2 * w) @ g2.T
    K = np.block([[Kf, Kfl], [Kfl.T, Kl]])
    M = np.block(
        [
            [F.integrals.mass, np.zeros((len(F), len(L)))],
            [np.zeros((len(L), len(F))), L.integrals.mass],
        ]
    )
    return np.sqrt(eigh(K, M, eigvals_only=True))


def _rotorlab(theta: float, R: float) -> np.ndarray:
    blade = get_case("soft-inplane").with_overrides(I_m2=I_M2).blade
    model = get_model(
        "cflt",
        blade=blade,
        aerodynamics=QuasiSteadyAerodynamics(),
        lock_number=0.0,
        coupling=R,
        trim=OperatingPoint.prescribed(theta_0=theta),
        modes=MODES,
    )
    st = floquet_stability(
        model, model.linear_system(), get_solver("harmonic-balance", harmonics=1)
    )
    bending = [e.imag for e in st.exponents if e.imag > 0 and e.imag < 50.0]
    return np.sort(bending)


def test_no_pitch_is_the_uncoupled_modes():
    ref = _reference(0.0, 1.0)
    m = paper_blade("soft-inplane").rotating_modes(flap=2, lag=2, torsion=1, basis=5)
    np.testing.assert_allclose(ref, np.sort(np.r_[m.flap.frequencies, m.lag.frequencies]))


@pytest.mark.parametrize("R", [0.0, 0.5, 1.0])
@pytest.mark.parametrize("theta", [0.3, 0.8])
def test_pitch_rotates_the_bending_axes_by_R_C_theta(theta, R):
    ours, ref = _rotorlab(theta, R), _reference(theta, R)
    assert ours.size == 4
    np.testing.assert_allclose(ours, ref, rtol=1e-9)
    if R > 0:  # the coupling moves the frequencies far beyond the tolerance
        assert np.max(np.abs(ref / _reference(0.0, 1.0) - 1)) > 1e-3
