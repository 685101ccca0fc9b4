"""The equations' aerodynamic loads on a blade whose chord varies along the span.

Hover, uniform inflow, one elastic flap mode eta (the flap-only model ``flap``), no elastic
coupling (R_C = 0) and a vanishing section inertia (I_m2 = 1e-12), so the only terms of
the k = 0 equation are the mode's own stiffness and the aerodynamic damping of the
perturbed U_P = lambda + eta g' (seed Eqs. 4, 12; quasi-steady strip theory):

    M (g'' + nu^2 g) = -(gamma I_b / 2) int (c(x) / c_ref) eta^2 x dx g',

with c_ref the thrust-weighted chord int c x^2 / int x^2 that defines the Lock number, so
the exponent is -C/2 + i sqrt(nu^2 - C^2/4), C = (gamma I_b / 2M) int (c/c_ref) eta^2 x dx.
The mode, M and nu are the independent paper blade's (tests/reference/paper_blade.py; the
stiffnesses do not vary, so the tabulated blade's modes are the uniform blade's).  Measured
3.3e-13; the taper (0.07 -> 0.04) moves the exponent by 1.6e-2.  A mutation ignoring the
chord's variation in the loads (chord ratio 1) passed tests/aero, test_trim, test_closed_form
and tests/blade (366 tests).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rotorlab.blade import TabulatedBlade
from rotorlab.cases import get_case
from rotorlab.models import OperatingPoint, floquet_stability, get_model
from rotorlab.periodic import get_solver
from tests.reference.paper_blade import PAPER, paper_blade

CASE = get_case("soft-inplane", reverse_flow=1).with_overrides(coupling=0.0, I_m2=1e-12)
C0, C1 = 0.07, -0.03


def _tapered():
    s = CASE.blade.sections(np.array([0.0]))
    names = ("mass", "flap_stiffness", "lag_stiffness", "torsion_stiffness", "I_m2", "I_m3")
    values = {k: float(getattr(s, k)[0]) for k in (*names, "k_A")}
    blade = TabulatedBlade.nondimensional([0.0, 1.0], chord=[C0, C0 + C1], **values)
    return CASE.with_parts(blade=blade)


def _exponent(case) -> complex:
    op = OperatingPoint.prescribed(theta_0=0.1432, lambda_0=0.05)
    model = get_model("flap", case=case, trim=op, modes=(1,))
    st = floquet_stability(
        model, model.linear_system(), get_solver("harmonic-balance", harmonics=1)
    )
    (e,) = [e for e in st.exponents if e.imag > 0]
    return complex(e.real, e.imag)


def _closed_form(chord_ratio) -> complex:
    flap = paper_blade("soft-inplane").rotating_modes(flap=1, lag=1, torsion=1, basis=5).flap
    t, w = np.polynomial.legendre.leggauss(40)
    x, w = (t + 1) / 2, w / 2
    eta = flap.shape(x)[0]
    M, nu = np.sum(w * eta * eta), flap.frequencies[0]
    C = PAPER["lock_number"] / 3 / (2 * M) * np.sum(w * chord_ratio(x) * eta * eta * x)
    return complex(-C / 2, math.sqrt(nu * nu - C * C / 4))


@pytest.mark.parametrize("tapered", [False, True])
def test_hover_flap_exponent_with_the_local_chord(tapered):
    case = _tapered() if tapered else CASE
    c_ref = 3 * (C0 / 3 + C1 / 4)  # int c x^2 / int x^2 of the linear taper

    def ratio(x):
        return (C0 + C1 * x) / c_ref if tapered else np.ones_like(x)

    want = _closed_form(ratio)
    assert abs(_exponent(case) - want) < 1e-11
    if tapered:
        assert abs(want - _closed_form(np.ones_like)) > 1e-2
