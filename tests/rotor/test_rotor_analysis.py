"""The rotor analysis (trim -> each blade's equilibrium -> fixed-frame stability) against the
isolated blade's own analysis, the fan diagram, and itself by another route.

Independent sources: the blade's :class:`~rotorlab.analysis.Analysis` (its own Floquet
analysis of the blade system; in hover every solver with a matrix exponential is exact for
the constant system), and the blade's rotating modes at a speed ratio (the fan diagram of
``Blade.rotating_modes(speed_ratio=...)``, a different code path from the rescaled
stiffnesses of ``at_rotor_speed``).
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorlab.analysis import Analysis, RotorAnalysis
from rotorlab.cases import get_case
from rotorlab.rotor import at_rotor_speed

CASE = get_case("soft-inplane")


def _images(lam):
    """Fixed-frame images of blade eigenvalues for N = 4 (collective and differential at
    the blade's, cyclic at +-1/rev)."""
    return np.concatenate([lam, lam + 1j, lam - 1j])


@pytest.mark.parametrize("k", [0, 1, 2])
def test_hover_fixed_hub_reproduces_the_isolated_blade_at_every_k(k):
    """k = 0, 1, 2 in hover: every exponent of the four-bladed rotor on a fixed hub is an
    eigenvalue of the isolated blade's own (constant) perturbation system at its frequency
    or shifted by +-1/rev, to 1e-10."""
    blade = Analysis(CASE, k=(0, 1, 2)).run(mu=0.0)
    system = blade.model.linear_system(64) if k == 0 else blade.equilibrium.system(k)
    lam_blade = np.linalg.eigvals(system.A(0.0))
    rotor = RotorAnalysis(CASE, k=(0, 1, 2)).run(mu=0.0)
    st = rotor.stability[k]
    assert st.method == "constant coefficients"
    want = _images(lam_blade)
    for e in st.exponents:
        z = e.real + 1j * e.imag
        assert np.min(np.abs(want - z)) < 1e-10, e


def test_forward_flight_fixed_hub_reproduces_the_isolated_blade():
    """mu = 0.3, k = 2: the blade-passage Floquet exponents of the rotor on a fixed hub have
    the isolated blade's real parts (each four times) and its frequencies modulo 1/rev."""
    opts = dict(solver="magnus6", solver_options={"steps": 128}, k=(2,))
    blade = Analysis(CASE, **opts).run(mu=0.3)
    rotor = RotorAnalysis(CASE, **opts).run(mu=0.3)
    st = rotor.stability[2]
    assert st.method == "Floquet, blade passage"
    lam_b = np.array([e.real + 1j * e.imag for e in blade.stability[2].exponents])
    got = np.sort([e.real for e in st.exponents])
    np.testing.assert_allclose(got, np.sort(np.repeat(lam_b.real, 4)), atol=1e-7)
    for e in st.exponents:
        d = np.abs(((lam_b.imag - e.imag) + 0.5) % 1.0 - 0.5) + np.abs(lam_b.real - e.real)
        assert np.min(d) < 1e-6, e
    # the labels follow the fixed frame: the regressing lag mode near 1 - 0.73 per rev
    reg = st.least_damped("regressing lag 1")
    assert 0.2 < reg.imag < 0.35


def test_identical_blade_changes_are_the_identical_rotor():
    """blade_changes of empty dicts is the identical rotor (one model, constant
    coefficients); a changed lag damper on one blade makes the system periodic."""
    a = RotorAnalysis(CASE, k=(0,)).run(mu=0.0).stability[0]
    b = RotorAnalysis(CASE, k=(0,), blade_changes=[{}, {}, {}, {}]).run(mu=0.0).stability[0]
    np.testing.assert_array_equal(np.sort_complex(a.eigenvalues), np.sort_complex(b.eigenvalues))
    c = RotorAnalysis(
        CASE,
        k=(0,),
        solver="magnus4",
        solver_options={"steps": 128},
        blade_changes=[{"damping_lag": (0.02, 0.0)}, {}, {}, {}],
    ).run(mu=0.0)
    st = c.stability[0]
    assert st.method == "Floquet, revolution"
    assert not c.rotor.identical


@pytest.mark.parametrize("s", [0.7, 1.3])
def test_rotor_speed_follows_the_fan_diagram(s):
    """The blade rescaled to rotor speed s has, per rev of the new speed, the rotating
    frequencies the fan diagram gives at speed ratio s divided by s."""
    case_s, _body = at_rotor_speed(CASE, None, s)
    got = case_s.blade.rotating_modes(2, 2, 2, basis=5)
    fan = CASE.blade.rotating_modes(2, 2, 2, basis=5, speed_ratio=s)
    for fam in ("flap", "lag", "torsion"):
        np.testing.assert_allclose(got[fam].frequencies, fan[fam].frequencies / s, rtol=1e-10)


def test_a_sweep_of_rotor_points_is_a_stability_sweep():
    """RotorAnalysis.sweep gives the blade's StabilitySweep (tidy rows, curves by mode)."""
    sw = RotorAnalysis(CASE, k=(0,), body="hub-springs").sweep("mu", [0.0, 0.05])
    assert not sw.failures
    rows = sw.rows()
    assert {"mu", "mode", "real", "imag", "k", "method"} <= set(rows[0])
    x, y = sw.curve("regressing lag 1", 0)
    assert x.tolist() == [0.0, 0.05] and np.all(np.isfinite(y))


def _ground_analysis(C_lag=1850.0, omega_case=20.0, ground=None, **options):
    """The independent reference's ground-resonance rotor (R2: N = 4 rigid central-hinge
    blades, lag spring nu_zeta = 0.7/rev and viscous damper, orthotropic damped hub) as a
    case through the full RotorAnalysis path: a RigidBlade case at omega_case, vacuum by a
    Lock number of 1e-9 (a moment trim at flat pitch needs some aerodynamics), the
    hub-springs body, the lag damper as its fraction of critical."""
    import math

    from rotorlab.blade.rigid import RigidBlade
    from tests.reference import rotor_body_ground as ref

    R, m_b = 5.0, 50.0
    S, inertia = m_b * R / 2.0, m_b * R**2 / 3.0
    K_lag = inertia * (0.7 * omega_case) ** 2
    g = ref.GroundRotor(
        e=0.0, m_b=m_b, S_b=S, I_b=inertia, K_lag=K_lag, C_lag=C_lag, **(ground or {})
    )
    nu = math.sqrt(K_lag / (inertia * omega_case**2))
    m0 = m_b / R
    blade = RigidBlade(flap_frequency=1.15, lag_frequency=nu, I_m2=1e-12)
    case = CASE.with_parts(blade=blade)
    wx, wy = math.sqrt(g.K_x / g.M_x) / omega_case, math.sqrt(g.K_y / g.M_y) / omega_case
    body = dict(
        mass_x=g.M_x / (m0 * R),
        mass_y=g.M_y / (m0 * R),
        frequency_x=wx,
        frequency_y=wy,
        damping_x=g.C_x / (2 * g.M_x * wx * omega_case),
        damping_y=g.C_y / (2 * g.M_y * wy * omega_case),
    )
    Cn = np.atleast_1d(np.asarray(C_lag, dtype=float))
    zeta = (Cn[-1] / omega_case) / (m0 * R**3) / (2.0 * nu / 3.0)
    ra = RotorAnalysis(
        case,
        model="flap-lag",
        modes=(1, 1),
        basis=1,
        body="hub-springs",
        body_options=body,
        procedure="moment",
        theta_0=0.0,
        alpha_R=0.0,
        lock_number=1e-9,
        damping_flap=(0.05,),
        damping_lag=(zeta,),
        model_options={"quadrature": 16},
        **options,
    )
    return g, ra


@pytest.mark.parametrize("omega", [12.0, 20.0, 30.0])
def test_ground_resonance_run_up_matches_the_independent_reference(omega):
    """The classic ground-resonance rotor through the whole analysis (case -> trim -> model
    -> hub coupling -> fixed-frame matrix -> labels) at rotor_speed = omega / 20 rad/s: the
    exponents per rev are the reference R2's constant-coefficient eigenvalues at omega (its
    own Lagrangian), to 1e-10 -- the rescaling of the lag spring, the hub springs and both
    dampers with rotor speed (rotor/speed.py) included."""
    from tests.reference import rotor_body_ground as ref

    g, ra = _ground_analysis(k=(0,))
    st = ra.run(mu=0.0, rotor_speed=omega / 20.0).stability[0]
    assert st.method == "constant coefficients"
    got = np.array([e.real + 1j * e.imag for e in st.exponents])
    want = ref.eigenvalues(g, omega)
    for w in want:
        assert np.min(np.abs(got - w)) < 1e-10, w
    # the undamped-band speed 20 rad/s is stable with the dampers; its least damped
    # lag-hub mode is the regressing lag or a hub mode
    top = max(w.real for w in want)
    lag_hub = [e for e in st.exponents if np.min(np.abs(want - (e.real + 1j * e.imag))) < 1e-9]
    assert max(e.real for e in lag_hub) == pytest.approx(top, abs=1e-10)


def test_one_damper_out_through_the_rotor_analysis_needs_floquet():
    """One lag damper inoperative (the others 700 N m s/rad) at 27 rad/s through
    RotorAnalysis(blade_changes=...): Floquet over the revolution, the exponents of the lag
    and hub motion against the reference R2's DOP853 monodromy (1e-8), unstable
    (reference: +3.1e-4 per rev) where the constant-coefficient answer of the nominal
    rotor is stable."""
    from rotorlab.periodic import match_multipliers
    from tests.reference import rotor_body_ground as ref

    C = (0.0, 700.0, 700.0, 700.0)
    g, ra = _ground_analysis(
        C_lag=C,
        blade_changes=[{"damping_lag": (0.0,)}, {}, {}, {}],
        solver="magnus6",
        solver_options={"steps": 256},
        k=(0,),
    )
    st = ra.run(mu=0.0, rotor_speed=27.0 / 20.0).stability[0]
    assert st.method == "Floquet, revolution"
    lam = np.asarray(st.floquet.exponents)
    want = ref.floquet(g, 27.0)
    got = lam[match_multipliers(want, lam)]
    np.testing.assert_allclose(got.real, want.real, atol=1e-8)
    assert max(e.real for e in st.exponents) == pytest.approx(max(want.real), abs=1e-8)
    assert max(want.real) > 0.0
    _g, nominal = _ground_analysis(C_lag=700.0, k=(0,))
    st0 = nominal.run(mu=0.0, rotor_speed=27.0 / 20.0).stability[0]
    assert st0.method == "constant coefficients"
    assert max(e.real for e in st0.exponents) < 0.0


def test_a_heavy_body_leaves_the_isolated_blade():
    """The validation study's configuration (soft in-plane cflt 2-2-2, k = 2, mu = 0.2, a
    free pitch-roll body with the hub 0.3 R above its centre of mass): as the body's
    inertias grow (x 1e3, x 1e4 of the BO-105 body) the regressing lag exponent tends to
    the isolated blade's lag 1 (its own Floquet analysis) at the fixed-frame frequency
    1 - omega, the difference falling as 1 / I (the body's motion under the rotor's hub
    moments)."""
    blade = Analysis(CASE, k=(2,)).run(mu=0.2).stability[2].least_damped("lag 1")
    diffs = []
    for scale in (1e3, 1e4):
        body = {"inertia_x": 1.81 * scale, "inertia_y": 7.19 * scale, "height": 0.30}
        ra = RotorAnalysis(CASE, body="pitch-roll", body_options=body, k=(2,))
        e = ra.run(mu=0.2).stability[2].least_damped("regressing lag 1")
        assert abs(e.imag - (1.0 - blade.imag)) < 1e-3 / scale * 10
        diffs.append(abs(e.real - blade.real))
    assert diffs[1] < 1e-7
    assert 8.0 < diffs[0] / diffs[1] < 12.5  # first order in 1 / I


def test_root_locus_against_rotor_speed_is_the_coleman_picture(tmp_path):
    """The undamped classic rotor (no lag or hub dampers) swept in rotor speed through
    RotorAnalysis.sweep("rotor_speed", ...): the largest real part is positive at the
    middle of each of the reference R2's two Coleman instability regions (the x and the y
    hub resonance; its ``instability_regions``) and zero to round-off outside them, the
    unstable mode is the regressing lag or a hub mode, and the sweep draws as a root locus
    on the complex plane."""
    from rotorlab.plotting.complex_plane import plot_complex_plane
    from tests.reference import rotor_body_ground as ref

    g, ra = _ground_analysis(C_lag=0.0, ground={"C_x": 0.0, "C_y": 0.0}, k=(0,))
    regions = ref.instability_regions(g, np.linspace(10.0, 80.0, 141))
    assert len(regions) == 2
    inside = [0.5 * (lo + hi) for lo, hi in regions]
    outside = [0.8 * regions[0][0], 0.5 * (regions[0][1] + regions[1][0]), 1.2 * regions[1][1]]
    omegas = sorted(inside + outside)
    sw = ra.sweep("rotor_speed", [om / 20.0 for om in omegas])
    assert not sw.failures
    for om, point in zip(omegas, sw.results, strict=True):
        st = point.stability[0]
        top = st.least_damped()
        if om in inside:
            assert top.real > 1e-3 and top.mode in ("regressing lag 1", "hub x", "hub y")
        else:
            assert top.real < 1e-8
    fig = plot_complex_plane(sw)
    fig.savefig(tmp_path / "locus.png")
    assert (tmp_path / "locus.png").stat().st_size > 0
