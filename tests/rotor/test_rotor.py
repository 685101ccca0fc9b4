"""N blades on a hub: the rotor's perturbation system against independent sources.

* Identical blades on a fixed hub: the isolated blade's own exponents (a separate
  analysis), each appearing as collective and differential modes at its frequency and a
  cyclic pair shifted by +-1/rev in the fixed frame (Johnson, *Helicopter Theory*, 1980,
  sec. 12.4).
* Hover with a body and inflow states: the constant-coefficient eigenvalues against the
  Floquet exponents of the periodic fixed-frame system over a blade passage and of the
  rotating-frame system over a revolution (three computations of the same physics).
* Classic ground resonance (Coleman & Feingold, NACA Report 1351, 1958): rotorlab's rigid
  blade on hub springs against the independent reference ``tests/reference/
  rotor_body_ground.py`` (its own Lagrangian, constant-coefficient and DOP853 Floquet).
* Dissimilar blades: Floquet against the reference's DOP853 monodromy and against a time
  integration (scipy DOP853) of rotorlab's own rotating-frame system; the
  constant-coefficient (averaged) answer is not it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rotorlab.aero import QuasiSteadyAerodynamics
from rotorlab.blade.rigid import RigidBlade
from rotorlab.body import get_body
from rotorlab.cases import get_case
from rotorlab.inflow.dynamic import PittPeters
from rotorlab.models import OperatingPoint, get_model
from rotorlab.parameters import ModalDamping
from rotorlab.periodic import get_solver, match_multipliers
from rotorlab.rotor.rotor import Rotor
from rotorlab.rotor.stability import rotor_stability
from rotorlab.trim import trim
from tests.reference import rotor_body_ground as ref_ground

CASE = get_case("soft-inplane")


@pytest.fixture(scope="module")
def hover_model():
    return get_model("cflt", case=CASE, trim=trim(CASE, "propulsive", mu=0.0))


@pytest.fixture(scope="module")
def forward_model():
    return get_model("cflt", case=CASE, trim=trim(CASE, "propulsive", mu=0.3))


def _shifted(lam):
    """The fixed-frame images of a blade's exponents for N = 4: collective, cyclic +-1,
    differential."""
    return np.concatenate([lam, lam + 1j, lam - 1j, lam])


def test_identical_blades_on_a_fixed_hub_in_hover(hover_model):
    """The constant fixed-frame matrix has the isolated blade's eigenvalues at 0 and
    +-1/rev, to round-off; the labels follow (collective and differential at the blade's
    frequency, regressing and advancing at |omega -+ 1|)."""
    lam_blade = np.linalg.eigvals(hover_model.linear_system().A(0.0))
    rotor = Rotor(hover_model, n_blades=4)
    F = rotor.constant_matrix()
    lam = np.linalg.eigvals(F)
    want = _shifted(lam_blade)
    np.testing.assert_allclose(lam[match_multipliers(want, lam)], want, atol=1e-12)
    res = rotor_stability(rotor, F)
    lag = [e for e in lam_blade if abs(e.imag - 0.7273) < 0.01][0]
    reg = res.least_damped("regressing lag 1")
    adv = res.least_damped("advancing lag 1")
    col = res.least_damped("collective lag 1")
    assert reg.real == pytest.approx(lag.real, abs=1e-12)
    assert reg.imag == pytest.approx(1.0 - lag.imag, abs=1e-12)
    assert adv.imag == pytest.approx(1.0 + lag.imag, abs=1e-12)
    assert col.imag == pytest.approx(lag.imag, abs=1e-12)
    assert reg.whirl > 0  # a soft in-plane regressing lag mode whirls with the rotor


def test_identical_blades_on_a_fixed_hub_in_forward_flight(forward_model):
    """Floquet over one blade passage in the fixed frame: every isolated-blade exponent
    appears N times (real parts equal, frequencies modulo 1/rev) -- the isolated blade's
    own analysis is the reference."""
    solver = get_solver("magnus4", steps=256)
    blade = solver.floquet(forward_model.linear_system(64))
    rotor = Rotor(forward_model, n_blades=4)
    fixed = rotor.fixed_frame_system(samples=64)
    res = rotor_stability(rotor, fixed, solver=get_solver("magnus4", steps=64))
    assert res.method == "Floquet, blade passage"
    got = np.sort(res.eigenvalues.real)
    want = np.sort(np.repeat(blade.exponents.real, 4))
    np.testing.assert_allclose(got, want, atol=2e-9)
    for e in res.exponents:
        d = np.abs(((blade.exponents.imag - e.imag) + 0.5) % 1.0 - 0.5)
        assert np.min(d + np.abs(blade.exponents.real - e.real)) < 1e-8


def test_hover_constant_coefficients_agree_with_both_floquet_analyses(hover_model):
    """A soft in-plane rotor on a pitch-roll body with Pitt-Peters inflow in hover: the
    eigenvalues of the constant fixed-frame matrix, the Floquet exponents of the fixed-frame
    system over 2 pi / N and of the rotating-frame system over 2 pi agree."""
    body = get_body("pitch-roll", inertia_x=40.0, inertia_y=120.0, height=0.25, damping_rate_x=0.02)
    rotor = Rotor(hover_model, n_blades=4, body=body, inflow=PittPeters())
    F = rotor.constant_matrix()
    lam = np.linalg.eigvals(F)
    solver = get_solver("magnus6", steps=64)
    fixed = rotor.multiblade.fixed_frame_floquet(rotor.fixed_frame_system(samples=32), solver)
    # over a blade passage of an even rotor the exponents are defined modulo N/2 per rev
    _same_modulo(fixed.exponents, lam, 2.0)
    rot = get_solver("magnus6", steps=256).floquet(rotor.system(samples=32))
    _same_modulo(rot.exponents, lam, 1.0)


def _same_modulo(got, want, period, atol=1e-9):
    """Every exponent of ``want`` has one in ``got`` with the same real part and the same
    frequency modulo ``period`` (and the real parts agree as sets)."""
    np.testing.assert_allclose(np.sort(got.real), np.sort(want.real), atol=atol)
    for w in want:
        d = np.abs(((got.imag - w.imag) / period + 0.5) % 1.0 - 0.5) * period
        assert np.min(d + np.abs(got.real - w.real)) < 10 * atol


#: the lag spring of the comparisons: nu_zeta = 0.7/rev at 20 rad/s (R = 5 m, 50 kg blade)
K_LAG = 50.0 * 5.0**2 / 3.0 * (0.7 * 20.0) ** 2


def _ground(omega=20.0, K_lag=K_LAG, C_lag=1850.0, R=5.0, m_b=50.0, **kw):
    """The reference's ground-resonance rotor with a central hinge (e = 0) and a lag spring,
    and rotorlab's rigid blade on hub springs in the same configuration (SI -> per rev)."""
    S, I = m_b * R / 2.0, m_b * R**2 / 3.0
    C = C_lag if np.ndim(C_lag) == 0 else tuple(C_lag)
    g = ref_ground.GroundRotor(e=0.0, m_b=m_b, S_b=S, I_b=I, K_lag=K_lag, C_lag=C, **kw)
    nu = math.sqrt(K_lag / (I * omega**2))
    m0 = m_b / R
    blade = RigidBlade(flap_frequency=1.15, lag_frequency=nu, I_m2=1e-12)
    op = OperatingPoint.prescribed(mu=0.0, theta_0=0.0)

    def model(c):
        zeta = (c / omega) / (m0 * R**3) / (2.0 * nu / 3.0)
        return get_model(
            "flap-lag",
            blade=blade,
            aerodynamics=QuasiSteadyAerodynamics(),
            lock_number=0.0,
            trim=op,
            modes=(1, 1),
            basis=1,
            # flap damped (it is decoupled from the hub here: vacuum, zero pitch) so that
            # the largest real part is the lag-hub system's; the rigid shapes' integrands
            # are low polynomials, exact with the quadrature's 16 points
            damping=ModalDamping(flap=(0.05,), lag=(zeta,)),
            quadrature=16,
        )

    wx, wy = math.sqrt(g.K_x / g.M_x) / omega, math.sqrt(g.K_y / g.M_y) / omega
    body = get_body(
        "hub-springs",
        mass_x=g.M_x / (m0 * R),
        mass_y=g.M_y / (m0 * R),
        frequency_x=wx,
        frequency_y=wy,
        damping_x=g.C_x / (2 * g.M_x * wx * omega),
        damping_y=g.C_y / (2 * g.M_y * wy * omega),
    )
    if np.ndim(C_lag) == 0:
        blades = model(C_lag)
        rotor = Rotor(blades, n_blades=4, body=body)
    else:
        rotor = Rotor([model(c) for c in C_lag], body=body)
    return g, rotor


@pytest.mark.parametrize("omega", [12.0, 20.0, 30.0])
@pytest.mark.parametrize("C_lag", [0.0, 1850.0])
def test_ground_resonance_matches_the_independent_reference(omega, C_lag):
    """Rigid central-hinge blades with lag springs and dampers on an orthotropic damped hub:
    the constant-coefficient fixed-frame eigenvalues against the reference's (its own
    Lagrangian); the undamped rotor at 20 rad/s is in the Coleman instability band."""
    g, rotor = _ground(omega=omega, C_lag=C_lag)
    want = ref_ground.eigenvalues(g, omega)
    lam = np.linalg.eigvals(rotor.constant_matrix())
    got = lam[match_multipliers(want, lam)]
    np.testing.assert_allclose(got, want, atol=1e-10)
    # the flap modes (vacuum, zero pitch) stay the isolated blade's, uncoupled from the hub
    assert lam.size == want.size + 2 * 4


def _growth(omega, **kw):
    _g, rotor = _ground(omega=omega, **kw)
    return max(np.linalg.eigvals(rotor.constant_matrix()).real)


def test_undamped_instability_regions_match_the_reference():
    """The Coleman-Feingold instability regions of the undamped rotor (no lag dampers, no
    hub dampers): their edges by rotorlab's eigenvalues against the reference's
    (its ``instability_regions``), and the unstable mode is the regressing lag mode."""
    undamped = dict(C_lag=0.0, C_x=0.0, C_y=0.0)
    g, _rotor = _ground(**undamped)
    regions = ref_ground.instability_regions(g, np.linspace(10.0, 80.0, 141))
    assert len(regions) == 2  # the x and the y hub resonance (orthotropic hub)
    tol = 1e-10
    for lo, hi in regions:
        # rotorlab's largest real part changes sign within 1e-6 (relative) of each edge
        for edge, inside in ((lo, 1.0), (hi, -1.0)):
            assert _growth(edge * (1 + inside * 1e-6), **undamped) > tol
            assert _growth(edge * (1 - inside * 1e-6), **undamped) < tol
        _g, rotor = _ground(omega=0.5 * (lo + hi), **undamped)
        res = rotor_stability(rotor, rotor.constant_matrix())
        top = res.least_damped()
        assert top.real > 0 and top.mode in ("regressing lag 1", "hub x", "hub y")


def test_damping_for_stability_matches_the_reference():
    """The damping both dampers need (the exact counterpart of Deutsch's criterion, the
    reference's ``critical_damping_scale`` of (C_lag, C_x, C_y)): 2 % below it rotorlab's
    rotor is unstable at the reference's worst speed, 2 % above it stable over the band."""
    g, _rotor = _ground()
    omegas = np.linspace(20.0, 60.0, 81)
    f = ref_ground.critical_damping_scale(g, omegas)
    worst = omegas[
        int(
            np.argmax(
                [
                    max(ref_ground.eigenvalues(ref_ground._scaled(g, f * 0.98), o).real)
                    for o in omegas
                ]
            )
        )
    ]

    def scaled(k, om):
        return _growth(om, C_lag=k * 1850.0, C_x=k * g.C_x, C_y=k * g.C_y)

    assert scaled(0.98 * f, worst) > 0
    assert all(scaled(1.02 * f, om) < 0 for om in omegas[::8])


def _time_integration_exponents(system, n):
    """Floquet exponents from the monodromy by scipy's DOP853 (rtol 1e-12)."""

    def rhs(psi, y):
        return (system.A(psi) @ y.reshape(n, n)).ravel()

    sol = solve_ivp(
        rhs, (0.0, 2 * np.pi), np.eye(n).ravel(), method="DOP853", rtol=1e-12, atol=1e-13
    )
    mono = sol.y[:, -1].reshape(n, n)
    return np.log(np.linalg.eigvals(mono).astype(complex)) / (2 * np.pi)


def test_dissimilar_blades_need_floquet():
    """One lag damper inoperative (the others 700 N m s/rad, at 27 rad/s): the rotor's
    Floquet exponents agree with the reference's DOP853 monodromy and with a DOP853 time
    integration of rotorlab's own rotating-frame system, and say unstable; the averaged
    (constant-coefficient) fixed-frame system says stable."""
    omega = 27.0
    C = (0.0, 700.0, 700.0, 700.0)
    g, rotor = _ground(omega=omega, C_lag=C)
    assert not rotor.identical
    system = rotor.system(samples=64)
    fl = get_solver("magnus6", steps=256).floquet(system)
    # the reference's exponents (lag and hub only)
    want = ref_ground.floquet(g, omega)
    got = fl.exponents[match_multipliers(want, fl.exponents)]
    np.testing.assert_allclose(got.real, want.real, atol=1e-8)
    # a time integration of rotorlab's own system
    ti = _time_integration_exponents(system, rotor.n_states)
    np.testing.assert_allclose(np.sort(ti.real), np.sort(fl.exponents.real), atol=1e-8)
    top = max(want.real)
    assert top > 0.0  # unstable (reference: +3.1e-4 per rev)
    # constant coefficients: the fixed-frame system averaged over the revolution
    fixed = rotor.fixed_frame_system(samples=64)
    psi = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    averaged = np.linalg.eigvals(np.mean(fixed.A_grid(psi), axis=0))
    assert max(averaged.real) < -1e-3
    res = rotor_stability(rotor, fixed, solver=get_solver("magnus6", steps=256))
    assert res.method == "Floquet, revolution"
    assert max(e.real for e in res.exponents) == pytest.approx(top, abs=1e-8)


@pytest.mark.parametrize("height", [0.0, 0.25])
def test_a_static_tilt_of_a_free_body_in_hover_changes_nothing(hover_model, height):
    """Rigid-body invariance: in hover (no free stream) tilting the whole helicopter is an
    equilibrium, so the attitude columns of the free body's equations vanish -- which needs
    the thrust's work on the hub's drop (hub above the centre of mass) and the body-fixed
    anti-torque against the rotor's torque reaction; without them they do not."""
    body = get_body("pitch-roll", inertia_x=40.0, inertia_y=120.0, height=height)
    rotor = Rotor(hover_model, n_blades=4, body=body, inflow=PittPeters())
    F = rotor.constant_matrix()
    tilt = [4 * rotor.n_dof, 4 * rotor.n_dof + 1]
    assert np.max(np.abs(F[:, tilt])) < 1e-14 * np.max(np.abs(F))
    loads = rotor.mean_hub_loads()
    assert loads[2] > 0 and loads[5] < 0  # thrust up, a drag torque
    bare = Rotor(hover_model, n_blades=4, body=body, inflow=PittPeters())
    bare._prestress = lambda states, body, Tb, F0=None: np.zeros((2, 2))
    assert np.max(np.abs(bare.constant_matrix()[:, tilt])) > 1e-5


@pytest.mark.parametrize("mu", [0.0, 0.3])
def test_a_conjugate_pair_carries_one_label(mu):
    """Both members of every conjugate pair (eigenvectors conjugate up to a phase: equal
    energy fractions in every group) carry the same name, in hover (constant coefficients)
    and in forward flight (blade-passage Floquet, where the frequencies are known only
    modulo the branch spacing), with a body and inflow states."""
    from rotorlab.analysis import RotorAnalysis
    from rotorlab.rotor.stability import _pairs

    body = {"inertia_x": 1.81, "inertia_y": 7.19, "height": 0.30}
    ra = RotorAnalysis(
        CASE, body="pitch-roll", body_options=body, inflow_dynamics="pitt-peters", k=(0,)
    )
    st = ra.run(mu=mu).stability[0]
    name = {e.index: e.mode for e in st.exponents}
    pairs = [p for p in _pairs(st.vectors) if len(p) == 2]
    assert len(pairs) >= 20
    for i, j in pairs:
        assert name[i] == name[j], (st.eigenvalues[i], name[i], name[j])
        # a pair is a pair: the same decay rate
        assert abs(st.eigenvalues[i].real - st.eigenvalues[j].real) < 1e-9
    # at mu = 0.3 the free body's pitch owns three exponents (its divergence, a mode shared
    # with the regressing flap, its attitude) and the roll one: the body's coordinates
    # share their count, so the divergence (87 % of its energy in pitch) is "body pitch"
    top = max(st.exponents, key=lambda e: e.real)
    if mu == 0.3:
        assert top.real > 0 and top.mode == "body pitch" and top.energy_fraction > 0.8
