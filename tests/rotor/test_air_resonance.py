"""Air resonance: rigid flap-lag blades on a body in pitch and roll, against the independent
reference R3 (``tests/reference/rotor_body_air.py``: its own exact Lagrangian of N
centrally hinged spring-restrained blades on a pitch-outer gimbal body, exact aerodynamic
kinematics, its own hover equilibrium, forward-flight trim, coupled periodic orbit and
DOP853 Floquet analysis; written without reading rotorlab).

rotorlab's blade equations are second order in the deflections (the seed's moderate
deflection ordering), the reference's are exact: about a coned, lagged equilibrium the two
agree to O(beta_0^2) -- so the comparison is made at two thrust levels and the difference
must fall at that rate; in vacuum (no equilibrium deflection) they agree to round-off.  The
matching choices (reference sec. 3.9): lag-flap hinge sequence, quasi-steady loads without
pitch-rate terms and without reversed-flow treatment (F = 1), springs that do not pitch
(R_C = 0), the body held in yaw by a body-fixed anti-torque, the shaft angle prescribed.
"""

from __future__ import annotations

import math

import attrs
import numpy as np
import pytest

from rotorlab.aero import QuasiSteadyAerodynamics
from rotorlab.analysis import quasilinearize
from rotorlab.analysis.rotor import _linearisation_point
from rotorlab.blade.rigid import RigidBlade
from rotorlab.body import get_body
from rotorlab.inflow.dynamic import PittPeters
from rotorlab.models import OperatingPoint, get_model
from rotorlab.parameters import ModalDamping
from rotorlab.periodic import get_solver, match_multipliers
from rotorlab.rotor import Rotor, rotor_stability
from tests.reference import rotor_body_air as ref
from tests.reference import rotor_body_common as common

SPRUNG = dict(K_theta=2.0, K_phi=1.0, C_theta=0.1, C_phi=0.05)
AIRRES = dict(K_theta=2.0, K_phi=0.3, eta_zeta=0.0)
FOUR = dict(SPRUNG, n_blades=4, nu_zeta=1.4, h=0.25)


@attrs.frozen
class _NoPitchRate(QuasiSteadyAerodynamics):
    """Quasi-steady loads without the pitch-rate terms (the reference's choice)."""

    def loads(self, flow, *args, **kwargs):
        return super().loads(attrs.evolve(flow, theta_dot=0 * flow.theta_dot), *args, **kwargs)


def _rotor(r, controls, lam, alpha=0.0):
    """rotorlab's rigid blade, pitch-roll body and inflow states for the reference's
    AirRotor ``r`` (its inertias by I_b = m0 R^3 / 3 of the uniform blade)."""
    c = tuple(controls) + (0.0,) * (3 - len(controls))
    blade = RigidBlade(
        flap_frequency=r.nu_beta,
        lag_frequency=r.nu_zeta,
        chord=math.pi * r.sigma / r.n_blades,
        I_m2=1e-12,
    )
    op = OperatingPoint.prescribed(
        mu=r.mu, theta_0=c[0], theta_1c=c[1], theta_1s=c[2], lambda_0=lam, alpha_R=alpha
    )
    model = get_model(
        "flap-lag",
        blade=blade,
        aerodynamics=_NoPitchRate(lift_slope=r.a, cd0=r.cd0, reverse_flow=1),
        lock_number=r.gamma,
        coupling=0.0,
        trim=op,
        modes=(1, 1),
        basis=1,
        damping=ModalDamping(flap=(r.eta_beta,), lag=(r.eta_zeta,)),
        quadrature=16,
    )
    body = get_body(
        "pitch-roll",
        inertia_x=r.I_x / 3,
        inertia_y=r.I_y / 3,
        height=r.h,
        frequency_x=math.sqrt(r.K_phi / r.I_x),
        frequency_y=math.sqrt(r.K_theta / r.I_y),
        damping_rate_x=r.C_phi / r.I_x,
        damping_rate_y=r.C_theta / r.I_y,
    )
    inflow = PittPeters(apparent_mass=r.m11) if r.inflow == "dynamic" else None
    return model, Rotor(model, n_blades=r.n_blades, body=body, inflow=inflow)


def _equilibrium(model, solver="transition-matrix", steps=64, samples=None):
    eq = quasilinearize(model, get_solver(solver, steps=steps), tol=1e-12, samples=samples)
    return _linearisation_point(eq, 10)


@pytest.mark.parametrize("extra", [SPRUNG, AIRRES, FOUR], ids=["sprung", "airres", "four"])
def test_vacuum_hover_is_the_reference_to_round_off(extra):
    """No aerodynamics: the undeflected blades on the body (inertial and gyroscopic
    coupling, the hub above the centre of mass) -- constant-coefficient eigenvalues equal the
    reference's multiblade system (its exact Lagrangian linearised at rest)."""
    r = ref.AirRotor(gamma=0.0, **extra)
    a = ref.rotating_jacobian(r, (0.0,), np.zeros(2 * r.n_q), 0.0)
    want = np.linalg.eigvals(common.mbc_first_order(a, r.n_blades, 2, 2, 0, 0.0))
    _model, rotor = _rotor(r, (0.0,), 0.05)
    got = np.linalg.eigvals(rotor.constant_matrix())
    np.testing.assert_allclose(got[match_multipliers(want, got)], want, atol=1e-10)


@pytest.mark.parametrize("inflow", ["uniform", "dynamic"])
def test_hover_converges_to_the_reference_as_the_coning_vanishes(inflow):
    """A sprung body in hover, with uniform inflow or the Pitt-Peters states: the exponents
    about the coned, lagged equilibrium differ from the reference's (exact kinematics) by
    O(beta_0^2): ~1e-3 at C_T = 0.005, ten times less at a quarter of the thrust."""
    errs = []
    for C_T in (0.005, 0.00125):
        r = ref.AirRotor(C_T=C_T, inflow=inflow, **SPRUNG)
        A, _labels, eq = ref.hover_system(r)
        want = np.linalg.eigvals(A)
        model, rotor = _rotor(r, (eq[2],), eq[3])
        got = np.linalg.eigvals(rotor.constant_matrix([_equilibrium(model)]))
        errs.append(np.max(np.abs(got[match_multipliers(want, got)] - want)))
    assert errs[0] < 2e-3
    assert errs[1] < errs[0] / 6.0
    assert errs[1] < 2e-4


def test_air_resonance_without_a_lag_damper():
    """The reference's AIRRES body (roll tuned to the regressing lag, 0.30/rev): unstable
    without a lag damper (reference +0.00309/rev), stable with 1 % (-0.00363): rotorlab's
    regressing lag within the O(beta_0^2) difference."""
    for eta, want in ((0.0, 0.003094), (0.01, -0.003631)):
        r = ref.AirRotor(**dict(AIRRES, eta_zeta=eta))
        A, _labels, eq = ref.hover_system(r)
        lam = np.linalg.eigvals(A)
        model, rotor = _rotor(r, (eq[2],), eq[3])
        res = rotor_stability(rotor, rotor.constant_matrix([_equilibrium(model)]))
        lag = res.least_damped("regressing lag 1")
        ref_lag = lam[np.argmin(np.abs(lam - (lag.real + 1j * lag.imag)))]
        assert ref_lag.real == pytest.approx(want, abs=1e-5)
        assert lag.real == pytest.approx(ref_lag.real, abs=1e-4)
        assert (lag.real > 0) == (eta == 0.0)


@pytest.mark.slow
@pytest.mark.parametrize("inflow", ["uniform", "dynamic"])
def test_forward_flight_converges_to_the_reference(inflow):
    """mu = 0.2, sprung body, the reference's trim (controls, inflow, shaft angle) given to
    rotorlab: rotorlab's blade-passage Floquet exponents about its own equilibrium (body at
    rest) against the reference's about its coupled periodic orbit (the body's N/rev motion
    included): ~1e-3 at C_T = 0.005, more than ten times less at a quarter of the thrust;
    with uniform inflow and with the Pitt-Peters states (the skewed-wake forward-flight
    gain matrix, periodic in the fixed frame through the blades' loads: 1.08e-3 -> 7.9e-5)."""
    errs = []
    for C_T in (0.005, 0.00125):
        r = ref.AirRotor(C_T=C_T, mu=0.2, alpha_s=math.atan(0.04), inflow=inflow, **SPRUNG)
        want = ref.forward_floquet(r)["exponents"]
        tr = ref.trim(r)
        model, rotor = _rotor(r, tr["controls"], tr["lam"], alpha=r.alpha_s)
        state = _equilibrium(model, "magnus6", 128, samples=64)
        res = rotor_stability(
            rotor, rotor.fixed_frame_system([state], 64), solver=get_solver("magnus6", steps=64)
        )
        got = np.array([e.real + 1j * e.imag for e in res.exponents])
        d = [
            np.min(np.abs(((got.imag - w.imag) + 0.5) % 1.0 - 0.5) + np.abs(got.real - w.real))
            for w in want
        ]
        errs.append(max(d))
    assert errs[0] < 2e-3
    assert errs[1] < errs[0] / 10.0


def test_bo105_air_resonance_mode_at_80_kt_against_the_flight_test():
    """The paper's soft in-plane rotor (the BO-105's Y-71 beam frequencies) on the BO-105's
    free body at 80 kt (mu = 0.19), with the measured lag frequency 0.66/rev (MBB, via NASA
    TM-103867 table 2) and 1.7 % lag structural damping (the fit to the isolated rotor's
    measured hover lag decay, NASA TM-85892 fig. 6), Pitt-Peters inflow, k = 2, against the
    regressing lag / air resonance mode identified in flight (Kaletka, Tischler, von
    Gruenhagen & Fletcher, 15th ERF 1989, paper 66: zeta = 0.021 at 14.98 rad/s; all via
    /work/coord/data/bo105.md).  Body: AR-280 table 6.2.1 inertias 1433 / 4973 kg m^2
    less the blades as point masses at the hub 1.48 m above the centre of mass (Padfield);
    blade m0 = 3 rho a c R / gamma with R = 4.91 m, c = 0.27 m, a = 2 pi, gamma = 5.5.
    Frequency within 1 % (measured 0.5 %); the damping ratio is over-predicted, 1.6 times the
    flight test's (no fuselage aerodynamics, no yaw, an isolated-rotor damping fit): the
    test bounds it between 1 and 2 times the measured value so that the disagreement stays
    on record."""
    from rotorlab.analysis import RotorAnalysis
    from rotorlab.cases import get_case

    R, omega, chord, rho, gamma = 4.91, 44.4, 0.27, 1.225, 5.5
    m0 = 3.0 * rho * 2.0 * math.pi * chord * R / gamma
    rotor_mass, h = 4 * m0 * R, 1.48
    body = {
        "inertia_x": (1433.0 - rotor_mass * h**2) / (m0 * R**3),
        "inertia_y": (4973.0 - rotor_mass * h**2) / (m0 * R**3),
        "height": h / R,
    }
    ra = RotorAnalysis(
        get_case("soft-inplane"),
        body="pitch-roll",
        body_options=body,
        inflow_dynamics="pitt-peters",
        k=(2,),
        damping_lag=(0.017, 0.0),
    )
    e = ra.run(mu=0.19, lag_frequency=0.66).stability[2].least_damped("regressing lag 1")
    assert abs(e.imag * omega - 14.98) / 14.98 < 0.01
    assert 1.0 < e.damping_ratio / 0.021 < 2.0
