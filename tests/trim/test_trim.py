"""Trim: hover blade-element momentum theory, balances at the solution, an independent exact
solution of the rigid-blade model, solver agreement, reversed flow, properties, bad input."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from rotorlab.aero import SpanGeometry
from rotorlab.cases import get_case
from rotorlab.errors import InputError, PluginError, TrimError
from rotorlab.periodic import LinearPeriodicSystem, get_solver
from rotorlab.trim import RigidFlapMode, TrimResult, UnknownModelError, sweep, trim
from tests.reference.closed_form_rotor import exact_moment_trim, exact_propulsive_trim

# These tests pin the attached-flow model (reversed-flow factor F = 1, the formulas applied
# everywhere), which is what the rigid-blade references assume; the paper's cases use the
# exact F = -1 (see test_paper_case_trims_to_mu_half_with_exact_reversed_flow).
CASE = get_case("soft-inplane", reverse_flow=1)
PAPER = get_case("soft-inplane")
SIGMA_A = 2 * 4 * 0.0275 / math.pi * 2 * math.pi  # sigma a


def bemt_hover_theta0(C_T, sigma_a):
    """Hover, uniform inflow, B = 1: C_T = (sigma a / 2)(theta_0/3 - lambda/2), lambda =
    sqrt(C_T/2) (blade-element momentum theory, Johnson 1980 sec. 2.x)."""
    return 3 * (2 * C_T / sigma_a + math.sqrt(C_T / 2) / 2)


def test_hover_propulsive_trim_is_bemt():
    res = trim(CASE, "propulsive", "uniform", mu=0.0)
    assert isinstance(res, TrimResult) and res.converged
    assert res.theta_0 == pytest.approx(bemt_hover_theta0(0.005, SIGMA_A), rel=1e-10)
    # the hover consistency fact of docs/theory/reading.md sec. 3
    assert math.degrees(res.theta_0) == pytest.approx(8.2, abs=0.01)
    assert res.lambda_0 == pytest.approx(math.sqrt(0.005 / 2), rel=1e-12)
    for v in (res.theta_1c, res.theta_1s, res.alpha_R, res.beta_1c, res.beta_1s):
        assert abs(v) < 1e-12
    # axisymmetric: g_1T is constant
    g = res.g(np.linspace(0, 2 * np.pi, 17))
    assert np.ptp(g) < 1e-12


@pytest.mark.parametrize("n_blades", [2, 3, 4, 6, 8])
def test_hover_moment_trim_is_bemt(n_blades):
    """theta_0 given: 2 lambda^2 = (sigma a/2)(theta_0/3 - lambda/2) (BEMT + momentum)."""
    b = 0.0275 * 4 / n_blades  # same solidity
    res = trim(CASE, "moment", mu=0.0, theta_0="8.2deg", n_blades=n_blades, semichord=b)
    sa, th = SIGMA_A, math.radians(8.2)
    lam = (-sa / 4 + math.sqrt((sa / 4) ** 2 + 8 * sa * th / 6)) / 4
    assert res.lambda_0 == pytest.approx(lam, rel=1e-11)
    assert res.C_T == pytest.approx(2 * lam**2, rel=1e-11)


@pytest.mark.parametrize("solver", [None, "harmonic-balance"])
def test_hover_trim_of_a_tapered_blade_is_bemt(solver):
    """A linearly tapered chord c(x) = c_0 + c_1 x (TabulatedBlade), hover, uniform inflow:
    blade-element momentum theory with the local solidity N c(x) / pi (Johnson 1980,
    ch. 2), C_T = (a N / 2 pi) int c (theta_0 x^2 - lambda x) dx = 2 lambda^2, so moment trim
    gives lambda from 2 lambda^2 + K I_1 lambda - K theta_0 I_2 = 0 and propulsive trim
    theta_0 = (C_W / K + lambda I_1) / I_2 with lambda = sqrt(C_W / 2) (K = a N / 2 pi,
    I_1 = int c x, I_2 = int c x^2).  To rounding (measured 4e-16); the reference chord
    that defines the Lock number and solidity cancels out, the chord's variation does not
    (the lambda term weights c by x, the pitch term by x^2)."""
    from rotorlab.blade import TabulatedBlade

    s = CASE.blade.sections(np.array([0.0]))
    names = ("mass", "flap_stiffness", "lag_stiffness", "torsion_stiffness", "I_m2", "I_m3")
    values = {k: float(getattr(s, k)[0]) for k in (*names, "k_A")}
    c0, c1 = 0.07, -0.03
    tapered = CASE.with_parts(
        blade=TabulatedBlade.nondimensional([0.0, 1.0], chord=[c0, c0 + c1], **values)
    )
    kw = {"solver": solver, "tol": 1e-14} if solver else {}
    K, I1, I2 = 2 * math.pi * 4 / (2 * math.pi), c0 / 2 + c1 / 3, c0 / 3 + c1 / 4
    r = trim(tapered, "moment", mu=0.0, theta_0=0.1432, **kw)
    lam = (-K * I1 + math.sqrt((K * I1) ** 2 + 8 * K * 0.1432 * I2)) / 4
    assert r.lambda_0 == pytest.approx(lam, rel=1e-12)
    assert r.C_T == pytest.approx(2 * lam * lam, rel=1e-12)
    p = trim(tapered, "propulsive", mu=0.0, **kw)
    assert p.theta_0 == pytest.approx((0.005 / K + math.sqrt(0.0025) * I1) / I2, rel=1e-12)


@pytest.mark.parametrize("procedure", ["propulsive", "moment"])
@pytest.mark.parametrize("mu", [0.15, 0.3])
def test_balances_close_at_the_solution(procedure, mu):
    """Recompute the equilibrium from the result's own fields (force balance perpendicular
    and along the path, zero hub moments, Eq. 32): all below 1e-10."""
    r = trim(CASE, procedure, "drees", mu=mu)
    assert r.converged and max(abs(v) for v in r.residuals.values()) < 1e-10
    ca, sa = math.cos(r.alpha_R), math.sin(r.alpha_R)
    assert abs(r.C_Mp) < 1e-10 and abs(r.C_Mr) < 1e-10
    assert (
        abs(r.lambda_0 - mu * math.tan(r.alpha_R) - r.C_T / (2 * math.hypot(mu, r.lambda_0))) < 1e-9
    )
    if procedure == "propulsive":
        drag = 0.5 * (mu / ca) ** 2 * 0.01
        assert abs(r.C_T * ca + r.C_H * sa - 0.005) < 1e-10
        assert abs(r.C_T * sa - r.C_H * ca - drag) < 1e-10
    else:
        assert r.theta_0 == pytest.approx(0.1432) and r.alpha_R == 0.0


@pytest.mark.parametrize("mu", [0.1, 0.25, 0.4])
def test_propulsive_matches_exact_rigid_model(mu):
    """Rigid flap mode nu = 1.15, uniform inflow, F = 1: the independent reference
    (tests/reference/closed_form_rotor.py: Hill's harmonic balance with 40 harmonics, checked
    there against solve_ivp) solves beta_1c = beta_1s = 0 with the force balance."""
    b = 0.0275
    ref = exact_propulsive_trim(
        mu, 0.005, 0.01, 1.15, 5.5, 2 * 4 * b / math.pi, cd0=0.01, kappa=1.5 * b
    )
    r = trim(CASE, "propulsive", mu=mu, flap_mode=RigidFlapMode(1.15))
    for name in ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0", "C_H"):
        assert getattr(r, name) == pytest.approx(getattr(ref, name), rel=2e-7, abs=1e-10), name
    assert abs(r.beta_1c) < 1e-8 and abs(r.beta_1s) < 1e-8


@pytest.mark.parametrize("mu", [0.2, 0.4])
def test_moment_matches_exact_rigid_model(mu):
    b = 0.0275
    ref = exact_moment_trim(0.1432, 0.0, mu, 1.1, 5.5, 2 * 4 * b / math.pi, kappa=1.5 * b)
    r = trim(CASE, "moment", mu=mu, flap_mode=RigidFlapMode(1.1), cd0=0.0)
    for name in ("C_T", "theta_1c", "theta_1s", "lambda_0"):
        assert getattr(r, name) == pytest.approx(getattr(ref, name), rel=2e-7, abs=1e-10), name


def test_solvers_agree_and_superposition_is_exact():
    """Transition matrix (252 steps, default) vs harmonic balance (20 harmonics) trims, and
    the superposed flap response vs a direct 2-state periodic solve of Eq. 12."""
    a = trim(CASE, "propulsive", mu=0.35, reverse_flow=-1)
    b = trim(
        CASE,
        "propulsive",
        mu=0.35,
        reverse_flow=-1,
        solver=get_solver("harmonic-balance", harmonics=20),
    )
    for name in ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), rel=1e-6), name
    for n in range(4):
        assert a.flap_harmonics.cos[n] == pytest.approx(b.flap_harmonics.cos[n], abs=1e-8)
        assert a.flap_harmonics.sin[n] == pytest.approx(b.flap_harmonics.sin[n], abs=1e-8)


def test_flap_response_is_periodic_solution_of_eq12():
    """g_1T solves M g'' + nu^2 M g = c int eta p_z dx: check the direct 2-state solve of the
    trim's own system and the ODE residual by finite differences of the response."""
    from rotorlab.inflow import get_inflow
    from rotorlab.trim import TrimModel
    from rotorlab.trim.modes import flap_mode_of

    r = trim(CASE, "moment", mu=0.3)
    model = TrimModel(
        aero=CASE.aerodynamics,
        geometry=SpanGeometry(CASE.blade),
        inflow=get_inflow("uniform"),
        mode=flap_mode_of(CASE),
        solver=get_solver("harmonic-balance", harmonics=24),
        mu=0.3,
        n_blades=4,
        lock_number=5.5,
    )
    state = get_inflow("uniform").state(0.3, 0.0, r.lambda_0)
    u = model.controls_vector(r.theta_0, r.theta_1c, r.theta_1s, state)
    direct = model.flap_response(u)
    psi = np.linspace(0, 2 * np.pi, 50, endpoint=False)
    np.testing.assert_allclose(r.g(psi), direct(psi)[:, 0], atol=2e-8)
    system: LinearPeriodicSystem = model.flap_system(u)
    h = 1e-4
    q = direct(psi)
    dq = (direct(psi + h) - direct(psi - h)) / (2 * h)
    rhs = np.einsum("kij,kj->ki", system.A_grid(psi), q) + system.f_grid(psi)
    np.testing.assert_allclose(dq, rhs, atol=1e-7)
    # harmonics reproduce the response
    np.testing.assert_allclose(r.flap_harmonics(psi), r.g(psi), atol=1e-7)


def test_reversed_flow_effect_vanishes_as_mu_squared():
    """Moment trim, C_T(F = 0) - C_T(F = 1): the reversed-flow region has area ~ mu^2 and the
    leading term is the inflow one, -(sigma a/2) lambda mu^2 / 8 (tests/aero closed form), so
    the difference vanishes at hover and its log-slope tends to 2."""

    def d(mu):
        return (
            trim(CASE, "moment", mu=mu, reverse_flow=0).C_T
            - trim(CASE, "moment", mu=mu, reverse_flow=1).C_T
        )

    assert d(0.0) == 0.0
    d1, d2 = d(0.02), d(0.04)
    assert d1 < 0 and d2 < 0
    assert math.log(d2 / d1) / math.log(2) == pytest.approx(2.0, abs=0.1)
    assert abs(d(0.4)) > 20 * abs(d2)


def _elastic_reference(procedure, mu, n_blades, b, C_DP=0.002):
    """The independent elastic-mode trim (tests/reference/elastic_trim.py, Hill's method,
    F = 1) of the soft in-plane blade with n_blades blades of semichord b: the paper's
    numbers and the independent blade's flap mode (tests/reference/paper_blade.py), nothing
    of rotorlab's case."""
    from tests.reference import elastic_trim as et
    from tests.reference.paper_blade import PAPER as P
    from tests.reference.paper_blade import paper_blade

    mode = et.FlapModeData.from_blade(paper_blade("soft-inplane"))
    gamma, a, cd0 = P["lock_number"], P["lift_slope"], P["cd0"]
    sol = et.flap_solution(mode, mu, gamma, 1.5 * b, 1, "hill")
    args = (gamma, n_blades * 2 * b / math.pi, a, cd0, 1.5 * b, 1)
    if procedure == "moment":
        return et.moment_trim(mode, 0.1432, 0.0, mu, *args, sol=sol)
    return et.propulsive_trim(mode, mu, 0.005, C_DP, *args, sol=sol)


@pytest.mark.slow
@pytest.mark.parametrize("n_blades", [2, 3, 4, 5, 8])
@pytest.mark.parametrize("F", [1, -1])
def test_converges_2_to_8_blades_mu_0_to_05(n_blades, F):
    """Both procedures converge for 2-8 blades (solidity fixed, so the semichord and with it
    the pitch-rate lift kappa = 1.5 b change) over mu = 0 ... 0.5, and the values are right:
    in hover the blade-element momentum closed forms (test_hover_moment_trim_is_bemt,
    bemt_hover_theta0), and with F = 1 at mu = 0.25 and 0.5 the independent elastic-mode
    reference (tests/reference/elastic_trim.py) to the default solver's RK-Gill truncation
    (2e-8 rad, C_T 1e-7 relative: test_default_solver_matches_reference; measured <= 9e-9
    and 6.5e-8 at mu = 0.5).  F = -1 values: test_reversed_flow_default_matches_reference."""
    b = 0.0275 * 4 / n_blades
    for mu in (0.0, 0.1, 0.25, 0.4, 0.5):
        r = trim(CASE, "moment", mu=mu, n_blades=n_blades, semichord=b, reverse_flow=F)
        assert r.converged
        # propulsive at mu = 0.5 needs less parasite drag than the paper's C_DP = 0.01
        # (see test_propulsive_fold_is_reported)
        p = trim(
            CASE,
            "propulsive",
            mu=mu,
            n_blades=n_blades,
            semichord=b,
            reverse_flow=F,
            parasite_drag=0.002,
        )
        assert p.converged and max(abs(v) for v in p.residuals.values()) < 1e-10
        if mu == 0.0:
            sa, th = SIGMA_A, 0.1432
            lam = (-sa / 4 + math.sqrt((sa / 4) ** 2 + 8 * sa * th / 6)) / 4
            assert r.lambda_0 == pytest.approx(lam, rel=1e-11)
            assert p.theta_0 == pytest.approx(bemt_hover_theta0(0.005, SIGMA_A), rel=1e-10)
        elif F == 1 and mu in (0.25, 0.5):
            for res, procedure, names in (
                (r, "moment", ("theta_1c", "theta_1s", "lambda_0")),
                (p, "propulsive", ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0")),
            ):
                ref = _elastic_reference(procedure, mu, n_blades, b)
                for name in names:
                    assert abs(getattr(res, name) - getattr(ref, name)) < 2e-8, (procedure, name)
                assert res.C_T == pytest.approx(ref.C_T, rel=1e-7), procedure


def test_propulsive_fold_is_reported():
    """With C_DP = 0.01 the propulsive trim branch folds near mu = 0.42 (the tilt, inflow and
    induced H-force feed back); beyond it Newton reports a TrimError with diagnostics."""
    with pytest.raises(TrimError) as info:
        trim(CASE, "propulsive", mu=0.5, max_iter=15)
    d = info.value.diagnostics
    assert set(d["residuals"]) == {
        "vertical force",
        "horizontal force",
        "pitching moment",
        "rolling moment",
        "inflow",
    }
    assert d["worst_equation"] in d["residuals"] and "theta_0" in d["last_iterate"]
    assert d["iterations"] == 15
    assert "folds" in str(info.value)


def test_sweep_records_failures_and_goes_on():
    """mu = 0.5 is beyond the fold (a recorded TrimError); the points either side are the
    independent elastic-mode reference's trims (F = 1, C_DP = 0.01) to the default solver's
    RK-Gill truncation (2e-8 rad, C_T 1e-7: test_default_solver_matches_reference)."""
    s = sweep(CASE, "propulsive", "uniform", [0.3, 0.5, 0.35], max_iter=15)
    assert [r.mu for r in s.results] == [0.3, 0.35] and list(s.failures) == [0.5]
    assert "TrimError" in s.failures[0.5]
    assert s.column("theta_0").shape == (2,)
    for r, theta_0 in zip(s.results, s.column("theta_0"), strict=True):
        ref = _elastic_reference("propulsive", r.mu, 4, 0.0275, C_DP=0.01)
        assert abs(theta_0 - ref.theta_0) < 2e-8
        for name in ("theta_1c", "theta_1s", "alpha_R", "lambda_0"):
            assert abs(getattr(r, name) - getattr(ref, name)) < 2e-8, (r.mu, name)
        assert r.C_T == pytest.approx(ref.C_T, rel=1e-7)


def test_degenerate_one_per_rev_rigid_mode():
    for proc in ("moment", "propulsive"):
        with pytest.raises(TrimError, match="degenerate"):
            trim(CASE, proc, mu=0.2, flap_mode=RigidFlapMode(1.0))


@settings(max_examples=12, deadline=None)
@given(mu=st.floats(0.0, 0.45), th=st.floats(0.02, 0.2), dth=st.floats(0.005, 0.05))
def test_thrust_increases_with_collective(mu, th, dth):
    lo = trim(CASE, "moment", mu=mu, theta_0=th)
    hi = trim(CASE, "moment", mu=mu, theta_0=th + dth)
    assert hi.C_T > lo.C_T


@settings(max_examples=10, deadline=None)
@given(cw=st.floats(0.002, 0.009), nb=st.integers(2, 8))
def test_hover_symmetry_and_blade_number_invariance(cw, nb):
    """Hover: axisymmetric (zero cyclic, tilt, first-harmonic flapping) and, at fixed
    solidity and Lock number, independent of the number of blades (BEMT)."""
    r = trim(CASE, "propulsive", mu=0.0, C_W=cw, n_blades=nb, semichord=0.0275 * 4 / nb)
    assert r.theta_0 == pytest.approx(bemt_hover_theta0(cw, SIGMA_A), rel=1e-9)
    assert max(abs(r.theta_1c), abs(r.theta_1s), abs(r.alpha_R), abs(r.beta_1c)) < 1e-11


SIGMA = 4 * 0.055 / math.pi


@settings(max_examples=10, deadline=None)
@given(mu=st.floats(0.05, 0.4), cw=st.floats(0.003, 0.008))
# found by a random seed (12 of 300 seeds drew such points): beyond the fold, no trim
@example(mu=0.3984, cw=0.003)
def test_propulsive_converges_and_supports_weight(mu, cw):
    """With C_DP = 0.005 the propulsive branch folds at mu_fold(C_W) (docs/trim.md, "The
    propulsive fold": rotorlab.trim.propulsive.propulsive_fold, 0.0015-0.0065 early against
    the full trim): below mu_fold - 0.005 the trim converges, balances the weight (vertical
    force balance to 1e-10) and tilts forward; beyond mu_fold + 0.0065 + 0.005 it is a
    TrimError saying that no propulsive trim exists there; between, the derivation does not
    decide and the draw is skipped."""
    from rotorlab.trim.propulsive import propulsive_fold

    fold = propulsive_fold(cw, 0.005, sigma=SIGMA, cd0=0.01).mu
    if mu > fold + 0.0115:
        with pytest.raises(TrimError, match="No propulsive trim exists here"):
            trim(CASE, "propulsive", mu=mu, C_W=cw, parasite_drag=0.005)
        return
    assume(mu < fold - 0.005)
    r = trim(CASE, "propulsive", mu=mu, C_W=cw, parasite_drag=0.005)
    assert r.converged
    ca, sa = math.cos(r.alpha_R), math.sin(r.alpha_R)
    assert abs(r.C_T * ca + r.C_H * sa - cw) < 1e-10
    assert r.alpha_R > 0  # forward tilt to overcome drag


def test_glauert_cosine_inflow_needs_more_lateral_cyclic():
    """Glauert's k_x x cos psi inflow (more inflow aft) must be offset by theta_1c: at
    mu = 0.3 the uniform and Glauert trims differ mostly in theta_1c (seed sec. 3.2)."""
    u = trim(CASE, "propulsive", "uniform", mu=0.3)
    g = trim(CASE, "propulsive", "glauert", mu=0.3)
    d = {
        k: abs(getattr(g, k) - getattr(u, k))
        for k in ("theta_0", "theta_1c", "theta_1s", "alpha_R")
    }
    assert max(d, key=d.get) == "theta_1c"


def test_sanity_facts_of_theory_notes():
    """docs/theory/reading.md sec. 3: mu = 0.3 propulsive trim needs theta_0 close to 8.2 deg.  (The
    'forward tilt near 10 deg at mu = 0.4' estimate ignores the induced H-force; the model
    gives 13.2 deg, see docs/validation/trim.md.)"""
    r = trim(CASE, "propulsive", mu=0.3)
    assert math.degrees(r.theta_0) == pytest.approx(8.2, abs=0.3)
    r4 = trim(CASE, "propulsive", mu=0.4)
    est = math.degrees(math.atan((0.5 * 0.16 * 0.01 + 0.07 * 0.01 * 0.4 / 4) / 0.005))
    assert est == pytest.approx(10.0, abs=0.5) and math.degrees(r4.alpha_R) > est


@functools.lru_cache(maxsize=2)
def _paper_flap_solution(mu):
    """The independent reference's reversed-flow (F = -1) unit flap responses of the paper
    rotor (tests/reference/elastic_trim.py, DOP853) with the independent paper blade."""
    from tests.reference import elastic_trim as et
    from tests.reference.paper_blade import PAPER as P
    from tests.reference.paper_blade import paper_blade

    mode = et.FlapModeData.from_blade(paper_blade("soft-inplane"))
    kappa = 1.5 * P["semichord"]
    return mode, et.flap_solution(mode, mu, P["lock_number"], kappa, -1, "ivp")


def _paper_reference(procedure, mu, theta_0=0.1432, alpha_R=0.0):
    from tests.reference import elastic_trim as et
    from tests.reference.paper_blade import PAPER as P

    mode, sol = _paper_flap_solution(mu)
    b = P["semichord"]
    args = (P["lock_number"], P["n_blades"] * 2 * b / math.pi, P["lift_slope"], P["cd0"])
    args = (*args, 1.5 * b, -1)
    if procedure == "moment":
        return et.moment_trim(mode, theta_0, alpha_R, mu, *args, sol=sol)
    return et.propulsive_trim(mode, mu, P["C_W"], P["C_DP"], *args, sol=sol)


#: Default-settings bounds at mu = 0.5, F = -1 (angles and lambda_0 in rad; C_T relative):
#: the 40-azimuth trapezoidal load quadrature across the reversed-flow kinks (N^-4; at
#: n_psi = 80 alpha_R's difference falls from 2.0e-7 to 1.7e-8).  Measured: moment 8.6e-9
#: rad (theta_1c), C_T 5.8e-7; propulsive 2.0e-7 (alpha_R, = dC_H / C_T), C_T 2.3e-8.
#: Harmonic balance with n_psi = 160 (second pair; measured moment 3.5e-11 rad, C_T 3.3e-9
#: (C_T takes the 10 harmonics' error in g' across the kinks); propulsive 1.1e-9, 1.2e-10).
_MU_HALF_BOUNDS = {"moment": ((3e-8, 2e-6), (1e-10, 1e-8)),
                   "propulsive": ((5e-7, 1e-7), (5e-9, 1e-9))}  # fmt: skip


@pytest.mark.parametrize("procedure", ["propulsive", "moment"])
def test_paper_case_trims_to_mu_half_with_exact_reversed_flow(procedure):
    """The paper's case (F = -1): propulsive and moment trim converge over mu = 0 ... 0.5 (the
    F = 1 propulsive branch folds near 0.42, test_propulsive_fold_is_reported), the force
    and moment balances close to 1e-8 or better, and the values are right at both ends of
    the range: in hover the blade-element momentum closed forms (reversed flow needs
    mu > 0), at mu = 0.5 (beyond the points of test_elastic_reference.py) the independent
    elastic-mode reference with the paper's inputs and blade (_paper_reference): default
    settings and harmonic balance with n_psi = 160 within _MU_HALF_BOUNDS (the second
    falls 200-fold in the angles: the difference is the azimuth quadrature)."""
    assert PAPER.aerodynamics.reverse_flow == -1
    names = ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0")
    for mu in np.linspace(0.0, 0.5, 6):
        r = trim(PAPER, procedure, mu=float(mu))
        assert r.converged and max(abs(v) for v in r.residuals.values()) < 1e-8
        if mu == 0.0 and procedure == "moment":
            sa, th = SIGMA_A, 0.1432
            lam = (-sa / 4 + math.sqrt((sa / 4) ** 2 + 8 * sa * th / 6)) / 4
            assert r.lambda_0 == pytest.approx(lam, rel=1e-11)
        elif mu == 0.0:
            assert r.theta_0 == pytest.approx(bemt_hover_theta0(0.005, SIGMA_A), rel=1e-10)
    if procedure == "moment":  # the default inputs the reference is given
        assert (r.theta_0, r.alpha_R) == (0.1432, 0.0)
    ref = _paper_reference(procedure, 0.5)
    fine = trim(PAPER, procedure, mu=0.5, solver="harmonic-balance", n_psi=160)
    for res, (a_tol, c_tol) in zip((r, fine), _MU_HALF_BOUNDS[procedure], strict=True):
        for name in names:
            assert abs(getattr(res, name) - getattr(ref, name)) < a_tol, (name, res.solver)
        assert res.C_T == pytest.approx(ref.C_T, rel=c_tol)


def test_bad_inputs():
    with pytest.raises(InputError, match="C_W"):
        trim(CASE, mu=0.2, C_W=0.0)
    with pytest.raises(InputError, match="C_W"):
        trim(CASE, mu=0.2, C_W=-0.005)
    with pytest.raises(InputError, match="mu"):
        trim(CASE, mu=-0.1)
    with pytest.raises(InputError, match="did you mean 'glauert'"):
        trim(CASE, inflow="glauret", mu=0.2)
    with pytest.raises(PluginError):
        trim(CASE, inflow="nonsense", mu=0.2)
    with pytest.raises(UnknownModelError, match="trim procedure"):
        trim(CASE, procedure="moments", mu=0.2)
    with pytest.raises(InputError, match="unknown case parameter"):
        trim(CASE, mu=0.2, C_w=0.005)
    with pytest.raises(InputError, match="case"):
        trim("soft-in-plane", mu=0.2)
    with pytest.raises(InputError, match="theta_0"):
        trim(CASE, "moment", mu=0.2, theta_0="8.2 kg")
    with pytest.raises(InputError, match="flap_mode"):
        trim(CASE, mu=0.2, flap_mode="rigid")


def test_to_dict_is_json_and_in_radians():
    import json

    r = trim(CASE, "moment", mu=0.2, theta_0="8.2deg")
    d = json.loads(json.dumps(r.to_dict()))
    assert d["theta_0"] == pytest.approx(math.radians(8.2))
    for key in (
        "theta_0",
        "theta_1c",
        "theta_1s",
        "alpha_R",
        "lambda_0",
        "C_T",
        "converged",
        "residuals",
        "flap_harmonics",
    ):
        assert key in d
    assert r.flap_harmonics["beta_1c"] == r.beta_1c == r.flap_harmonics.beta_1c
    assert r.quantities()["theta_0"].to("degree").magnitude == pytest.approx(8.2)


def test_first_harmonic_textbook_limit_to_the_order_it_neglects():
    """Rigid blade nu = 1.15/1.1, uniform inflow, F = 1, c_d0 = 0: the first-harmonic closed
    form (tests/reference/closed_form_rotor.py, Johnson 1980 ch. 5 extended to nu != 1) drops
    the 2/rev and higher flapping, which enter the cyclic at O(mu^3) and the thrust at
    O(mu^4): the differences must vanish at those rates as mu -> 0."""
    from tests.reference.closed_form_rotor import textbook_moment_trim, textbook_propulsive_trim

    sigma, b = 2 * 4 * 0.0275 / math.pi, 0.0275

    def diffs(mu):
        tb = textbook_propulsive_trim(mu, 0.005, 0.01, 1.15, 5.5, sigma, kappa=1.5 * b)
        r = trim(CASE, "propulsive", mu=mu, flap_mode=RigidFlapMode(1.15), cd0=0.0)
        tm = textbook_moment_trim(0.1432, 0.0, mu, 1.1, 5.5, sigma, kappa=1.5 * b)
        rm = trim(CASE, "moment", mu=mu, flap_mode=RigidFlapMode(1.1), cd0=0.0)
        return abs(r.theta_1c - tb.theta_1c), abs(rm.C_T / tm.C_T - 1)

    (c1, t1), (c2, t2) = diffs(0.05), diffs(0.1)
    assert math.log(c2 / c1) / math.log(2) == pytest.approx(3.0, abs=0.3)
    assert math.log(t2 / t1) / math.log(2) == pytest.approx(4.0, abs=0.3)
    assert c2 < 1e-4 and t2 < 1e-4


@pytest.mark.parametrize("nu", [1.05, 1.15, 1.3])
def test_rigid_hub_moment_is_proportional_to_tilt(nu):
    """Rigid uniform blade: int x p_z dx = (2/gamma)(g'' + nu^2 g), so at *any* controls
    C_Mp = (sigma a / (2 gamma))(nu^2 - 1) beta_1c and C_Mr likewise with beta_1s
    (docs/theory/inflow_aero_trim.md sec. 5)."""
    from rotorlab.aero import QuasiSteadyAerodynamics
    from rotorlab.inflow import get_inflow
    from rotorlab.trim import FlapHarmonics, TrimModel

    # harmonic balance: the identity holds to the accuracy of the periodic solution, and
    # (nu^2 - 1) beta_1 is a small difference for nu near 1
    m = TrimModel(
        aero=QuasiSteadyAerodynamics(reverse_flow=-1),
        geometry=SpanGeometry(CASE.blade),
        inflow=get_inflow("drees"),
        mode=RigidFlapMode(nu),
        solver=get_solver("harmonic-balance", harmonics=30),
        mu=0.35,
        n_blades=4,
        lock_number=5.5,
    )
    L = m.loads(0.15, 0.03, -0.08, 0.05, 0.03)
    h = FlapHarmonics.from_samples(L.g, 3)  # g on the uniform load grid
    k = m.sigma * m.aero.lift_slope / (2 * 5.5) * (nu**2 - 1)
    assert L.C_Mp == pytest.approx(k * h.beta_1c, rel=1e-6, abs=1e-12)
    assert L.C_Mr == pytest.approx(k * h.beta_1s, rel=1e-6, abs=1e-12)


def test_twist_and_higher_harmonic_pitch_enter_the_trim():
    """The blade's linear pretwist in hover: C_T = (sigma a/2)(theta_0/3 + theta_tw/4 -
    lambda/2) (BEMT with theta = theta_0 + theta_tw x); a 3/rev theta_H input at mu = 0.2:
    the first-harmonic balance still closes."""
    from rotorlab.aero import PitchSchedule

    tw = math.radians(-8.0)
    r = trim(CASE, "moment", mu=0.0, pretwist=tw)
    ct = SIGMA_A / 2 * (0.1432 / 3 + tw / 4 - r.lambda_0 / 2)
    assert r.C_T == pytest.approx(ct, rel=1e-11)
    assert r.C_T == pytest.approx(2 * r.lambda_0**2, rel=1e-11)
    hh = trim(CASE, "moment", mu=0.2, pitch=PitchSchedule(higher_harmonic={3: (0.0, 0.01)}))
    assert hh.converged and abs(hh.C_Mp) < 1e-10 and abs(hh.C_Mr) < 1e-10


@pytest.mark.parametrize(("n", "amplitudes"), [(3, (0.0, 0.01)), (2, (0.004, -0.003))])
def test_higher_harmonic_pitch_in_hover_is_the_forced_flap_oscillators(n, amplitudes):
    """Hover, theta_H = c_n cos n psi + s_n sin n psi: the coefficients are constant, so the
    n/rev flapping is the forced response of the Galerkin flap equation (seed Eq. 12 on the
    first mode eta, U_T = x, U_P = lambda + eta g', the (3/2) b theta' lift)

        g'' + c0 A g' + nu^2 g = c0 (B theta_H + kappa C theta_H'),   c0 = gamma I_b / 2M,

    A = int eta^2 x, B = int eta x^2, C = int eta x, M = int eta^2 (40-point Gauss of the
    independent paper blade's mode, tests/reference/paper_blade.py): G = c0 (B + i n kappa C)
    th / (nu^2 - n^2 + i n c0 A) with th = c_n - i s_n; the mean thrust and the (zero) cyclic
    do not change.  Harmonic balance to 1e-14 (measured 1e-17 of amplitudes ~1e-3), the
    default RK-Gill to its truncation at n/rev, 3e-9 (measured 6.3e-10)."""
    from rotorlab.aero import PitchSchedule
    from tests.reference.paper_blade import PAPER as P
    from tests.reference.paper_blade import paper_blade

    flap = paper_blade("soft-inplane").rotating_modes(flap=1, lag=1, torsion=1, basis=5).flap
    t, w = np.polynomial.legendre.leggauss(40)
    x, w = (t + 1) / 2, w / 2
    eta = flap.shape(x, 0)[0]
    M, A, B, C = (np.sum(w * eta * f) for f in (eta, eta * x, x * x, x))
    c0, kappa, nu = P["lock_number"] / 3 / (2 * M), 1.5 * P["semichord"], flap.frequencies[0]
    cn, sn = amplitudes
    G = c0 * (B + 1j * n * kappa * C) * (cn - 1j * sn) / (nu**2 - n * n + 1j * n * c0 * A)
    pitch = PitchSchedule(higher_harmonic={n: amplitudes})
    for kw, tol in (({}, 3e-9), ({"solver": "harmonic-balance", "tol": 1e-14}, 1e-14)):
        base = trim(CASE, "moment", mu=0.0, **kw)
        hh = trim(CASE, "moment", mu=0.0, pitch=pitch, **kw)
        h, h0 = hh.flap_harmonics, base.flap_harmonics
        assert abs(h.cos[n] - h0.cos[n] - G.real) < tol, kw
        assert abs(h.sin[n] - h0.sin[n] + G.imag) < tol, kw
        assert hh.C_T == pytest.approx(base.C_T, rel=1e-13)
        assert max(abs(hh.theta_1c), abs(hh.theta_1s)) < 1e-13


def test_climb_and_offsets_balance():
    """gamma_F != 0 and Fig. 3 offsets: recompute the balances of docs/theory sec. 5 from the
    result fields."""
    h, xcg, gam = 0.25, 0.02, 0.05
    r = trim(CASE, "propulsive", mu=0.25, flight_path_angle=gam, hub_height=h, cg_offset=xcg)
    ca, sa = math.cos(r.alpha_R), math.sin(r.alpha_R)
    assert abs(r.C_T * ca + r.C_H * sa - 0.005 * math.cos(gam)) < 1e-11
    assert abs(r.C_T * sa - r.C_H * ca - r.C_D - 0.005 * math.sin(gam)) < 1e-11
    assert abs(-r.C_Mp + h * r.C_H - xcg * r.C_T) < 1e-11 and abs(r.C_Mr) < 1e-11
    assert r.C_D == pytest.approx(0.5 * (0.25 / ca) ** 2 * 0.01, rel=1e-14)
    level = trim(CASE, "propulsive", mu=0.25)
    assert r.alpha_R > level.alpha_R  # climbing needs more forward tilt (thrust component)


@settings(max_examples=10, deadline=None)
@given(mu=st.floats(0.05, 0.45), a=st.floats(-0.1, 0.1), da=st.floats(0.005, 0.05))
def test_thrust_falls_with_forward_tilt_at_fixed_collective(mu, a, da):
    """Moment trim: a forward disk tilt adds mu tan alpha_R of inflow, so C_T decreases."""
    assert (
        trim(CASE, "moment", mu=mu, alpha_R=a + da).C_T < trim(CASE, "moment", mu=mu, alpha_R=a).C_T
    )


class _LinearInflow:
    """A test-local linear inflow model with constant (k_x, k_y)."""

    @staticmethod
    def make(kx: float, ky: float):
        import attrs

        from rotorlab.inflow import InflowModel

        @attrs.frozen
        class Linear(InflowModel):
            name = "test-linear"

            def coefficients(self, mu, lambda_0):
                return kx, ky

        return Linear()


@settings(max_examples=8, deadline=None)
@given(k=st.floats(0.3, 2.0), th=st.floats(0.06, 0.2))
def test_hover_rotation_and_mirror_symmetry(k, th):
    """Hover is axisymmetric: an inflow k x sin psi is the k x cos psi inflow turned by
    90 deg, so the trim cyclic turns with it, (theta_1c, theta_1s) -> (-theta_1s, theta_1c);
    reversing the inflow gradient reverses the cyclic; the thrust is unchanged in both.
    The azimuth grids (48 load azimuths, 256/128 solver steps) are multiples of 4, so the
    90 deg turn maps each grid onto itself and the symmetry holds to round-off, not only to
    the discretisation error.  Newton closes to 1e-14 (the default 1e-12 in force coefficients
    is 2e-10 of C_T, above the 1e-10 asserted)."""
    kw = {
        "mu": 0.0,
        "theta_0": th,
        "tol": 1e-14,
        "n_psi": 48,
        "solver": get_solver("transition-matrix", steps=256, response_steps=128),
    }
    cos_ = trim(CASE, "moment", _LinearInflow.make(k, 0.0), **kw)
    sin_ = trim(CASE, "moment", _LinearInflow.make(0.0, k), **kw)
    neg = trim(CASE, "moment", _LinearInflow.make(-k, 0.0), **kw)
    assert sin_.theta_1c == pytest.approx(-cos_.theta_1s, rel=1e-8, abs=1e-12)
    assert sin_.theta_1s == pytest.approx(cos_.theta_1c, rel=1e-8, abs=1e-12)
    assert neg.theta_1c == pytest.approx(-cos_.theta_1c, rel=1e-8, abs=1e-12)
    assert neg.theta_1s == pytest.approx(-cos_.theta_1s, rel=1e-8, abs=1e-12)
    assert sin_.C_T == pytest.approx(cos_.C_T, rel=1e-10)
    assert neg.C_T == pytest.approx(cos_.C_T, rel=1e-10)


def test_result_exposes_pitch_and_inflow_for_the_equations_of_motion():
    r = trim(CASE, "propulsive", "drees", mu=0.3, pretwist=-0.1)
    x, psi = np.array([0.3, 0.8]), np.array([0.5, 4.0])
    lam = r.lambda_0 + x * (r.lambda_c * np.cos(psi) + r.lambda_s * np.sin(psi))
    np.testing.assert_allclose(r.inflow_ratio(x, psi), lam, rtol=1e-15)
    np.testing.assert_allclose(r.inflow_state(x, psi), lam, rtol=1e-15)
    th = r.theta_0 - 0.1 * x + r.theta_1c * np.cos(psi) + r.theta_1s * np.sin(psi)
    np.testing.assert_allclose(r.theta(x, psi), th, rtol=1e-15)


def test_precone_and_hub_offset_are_refused():
    """The trim's flap equation is the paper's e_1 = 0, beta_p = 0 form."""
    import attrs

    from rotorlab.blade import UniformBlade

    for kw in ({"precone": 0.05}, {"hub_offset": 0.05}):
        blade = UniformBlade.from_rotating_frequencies(1.125, 0.732, 3.176, **kw)
        with pytest.raises(InputError, match=next(iter(kw))):
            trim(attrs.evolve(CASE, blade=blade), mu=0.2)


def test_tight_tolerance_integrator_agrees():
    """The example third-party solver (plugins/rotorlab-ivp: scipy solve_ivp, adaptive) as a
    third, independent periodic solver of Eq. 12, with reversed flow."""
    pytest.importorskip("rotorlab_ivp")
    a = trim(CASE, "propulsive", mu=0.3, reverse_flow=-1)
    b = trim(CASE, "propulsive", mu=0.3, reverse_flow=-1, solver="scipy-ivp")
    for name in ("theta_0", "theta_1c", "theta_1s", "alpha_R"):
        assert getattr(a, name) == pytest.approx(getattr(b, name), abs=1e-7), name


def test_quasi_newton_converges_superlinearly_on_few_evaluations():
    """Broyden-updated Newton (rotorlab.trim.base): one forward-difference Jacobian, then
    superlinear convergence: once the scaled residual is below 1e-5 every step gains more
    than two decades until round-off (measured from the zero-hub-moment start since
    3c7f133: 3.1e-6 -> 4.2e-8 -> 6.1e-11 -> 1.4e-15; from a zero cyclic 1.9e-6 -> 2.6e-9 ->
    2.4e-12 -> 1.1e-14), on 12 evaluations of the residuals (14 from a zero cyclic) where
    Newton with a central-difference Jacobian at every iteration took 34 (1 + 3 x (10 + 1))."""
    r = trim(CASE, "propulsive", mu=0.3, tol=1e-16)
    h = [x / 0.005 for x in r.diagnostics["history"]]
    tail = [v for v in h if 1e-13 < v < 1e-5]
    assert len(tail) >= 3
    assert all(b < 1e-2 * a for a, b in zip(tail[:-1], tail[1:], strict=False))
    assert r.diagnostics["jacobians"] == 1
    assert r.diagnostics["evaluations"] <= 16


def _published_inflow_gradients(name, mu, lam):
    """(k_x, k_y) of seed Eq. 2 as published: Glauert (1926) 1.2, 0; Drees (1949)
    (4/3)(1 - cos chi - 1.8 mu^2) / sin chi and -2 mu, wake skew tan chi = mu / lambda."""
    if name == "uniform":
        return 0.0, 0.0
    if name == "glauert":
        return 1.2, 0.0
    chi = math.atan2(mu, lam)
    return (4 / 3) * (1 - math.cos(chi) - 1.8 * mu**2) / math.sin(chi), -2 * mu


@pytest.mark.parametrize("inflow", ["uniform", "glauert", "drees"])
def test_elastic_mode_loads_match_an_independent_blade_element_solution(inflow):
    """Elastic first flap mode of the paper's blade (nu = 1.125): for fixed controls, the
    flap response and the rotor coefficients from TrimModel equal a direct, test-local
    solution: the projected flap ODE written out by hand (no reversed flow, F = 1),
    M g'' + nu^2 M g = (gamma I_b/2) int eta [U_T^2 theta - U_T U_P + kappa theta' U_T] dx,
    U_P = lambda(x, psi) + eta g' + mu cos psi eta' g, solved by solve_ivp (monodromy for the
    periodic start) and Gauss/trapezoid blade-element sums for C_T, C_H, C_Mp, C_Mr.  The
    inflow is seed Eq. 2, lambda (1 + k_x x cos psi + k_y x sin psi) (alpha_R = 0, so
    lambda_i = lambda), with the published k_x, k_y of each model
    (_published_inflow_gradients)."""
    from scipy.integrate import solve_ivp

    from rotorlab.inflow import get_inflow
    from rotorlab.trim import TrimModel
    from rotorlab.trim.modes import flap_mode_of

    mode = flap_mode_of(CASE)
    eta = mode._exact(0)  # the blade package's own shapes (not the Chebyshev copy)
    deta = mode._exact(1)
    mu, th0, th1c, th1s, lam, b, cd0 = 0.3, 0.14, 0.02, -0.07, 0.035, 0.0275, 0.01
    kappa, gamma, nu = 1.5 * b, 5.5, mode.frequency
    kx, ky = _published_inflow_gradients(inflow, mu, lam)
    xg, wg = np.polynomial.legendre.leggauss(40)
    x, w = 0.5 * (xg + 1), 0.5 * wg
    e, ex, m = eta(x), deta(x), mode.mass(x)
    M, Ib = np.sum(w * m * e * e), np.sum(w * m * x * x)

    def theta(p):
        return th0 + th1c * np.cos(p) + th1s * np.sin(p), -th1c * np.sin(p) + th1s * np.cos(p)

    def rhs(p, y):
        th, thd = theta(p)
        uT = x + mu * np.sin(p)
        uP = (
            lam * (1 + x * (kx * np.cos(p) + ky * np.sin(p)))
            + e * y[1]
            + mu * np.cos(p) * ex * y[0]
        )
        Fz = np.sum(w * e * (uT**2 * th - uT * uP + kappa * thd * uT))
        return [y[1], -(nu**2) * y[0] + gamma * Ib / (2 * M) * Fz]

    opts = dict(rtol=1e-12, atol=1e-14, method="DOP853")
    cols = [solve_ivp(rhs, (0, 2 * np.pi), y0, **opts).y[:, -1] for y0 in ([0, 0], [1, 0], [0, 1])]
    q0 = np.linalg.solve(
        np.eye(2) - np.column_stack([cols[1] - cols[0], cols[2] - cols[0]]), cols[0]
    )
    psi = 2 * np.pi * np.arange(64) / 64
    sol = solve_ivp(rhs, (0, 2 * np.pi), q0, t_eval=psi, **opts)
    g, gd = sol.y
    s, c = np.sin(psi)[:, None], np.cos(psi)[:, None]
    th, thd = theta(psi[:, None])
    uT = x + mu * s
    uP = lam * (1 + x * (kx * c + ky * s)) + e * gd[:, None] + mu * c * ex * g[:, None]
    Lz = uT**2 * th - uT * uP + kappa * thd * uT
    Fx = uP * uT * th - uP**2 + kappa * uP * thd + (cd0 / (2 * np.pi)) * uT**2
    k = 2 * 4 * b / math.pi * 2 * math.pi / 2
    ref = dict(
        C_T=k * np.mean(Lz @ w),
        C_H=k * np.mean((Fx * s - ex * g[:, None] * Lz * c) @ w),
        C_Mp=k * np.mean((Lz * x * c) @ w),
        C_Mr=k * np.mean((Lz * x * s) @ w),
    )
    model = TrimModel(
        aero=CASE.aerodynamics,
        geometry=SpanGeometry(CASE.blade),
        inflow=get_inflow(inflow),
        mode=mode,
        solver=get_solver("harmonic-balance", harmonics=20),
        mu=mu,
        n_blades=4,
        lock_number=gamma,
    )
    L = model.loads(th0, th1c, th1s, 0.0, lam)  # alpha_R = 0: lambda_0 = lam
    for name, value in ref.items():
        assert getattr(L, name) == pytest.approx(value, rel=1e-8, abs=1e-13), name
    np.testing.assert_allclose(model.psi, psi, atol=1e-14)  # harmonic balance: 64 nodes
    np.testing.assert_allclose(L.g, g, rtol=1e-8, atol=1e-12)


@pytest.mark.parametrize("procedure", ["propulsive", "moment"])
def test_prescribed_motion_reproduces_the_trim(procedure):
    """'Perfect matching' hook: prescribing the trim's own flap motion w = eta(x) g_1T(psi)
    as an external response gives back the same controls (Eq. 12 not solved)."""
    from rotorlab.aero import BladeMotion
    from rotorlab.trim.modes import flap_mode_of

    r = trim(CASE, procedure, "drees", mu=0.3, reverse_flow=-1)
    mode = flap_mode_of(CASE)

    def motion(x, psi):
        q = r.flap_response(np.ravel(psi))  # (m, 2): g, g'
        g, gd = q[:, :1], q[:, 1:]
        return BladeMotion(w=mode.shape(x) * g, w_x=mode.shape(x, 1) * g, w_dot=mode.shape(x) * gd)

    p = trim(CASE, procedure, "drees", mu=0.3, reverse_flow=-1, motion=motion)
    for name in ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0", "C_T"):
        assert getattr(p, name) == pytest.approx(getattr(r, name), rel=1e-5, abs=1e-7), name
    assert p.solver == "none"
    assert p.beta_1c == pytest.approx(r.beta_1c, abs=1e-7)


@settings(max_examples=10, deadline=None)
@given(
    mu=st.floats(0.0, 0.35),
    gamma=st.floats(2.0, 12.0),
    cd0=st.floats(0.0, 0.02),
    B=st.floats(0.95, 1.0),
    F=st.sampled_from([-1, 0, 1]),
    inflow=st.sampled_from(["uniform", "glauert", "drees"]),
)
def test_propulsive_converges_over_rotor_parameters(mu, gamma, cd0, B, F, inflow):
    r = trim(
        CASE, "propulsive", inflow, mu=mu, lock_number=gamma, cd0=cd0, tip_loss=B, reverse_flow=F
    )
    assert r.converged and max(abs(v) for v in r.residuals.values()) < 1e-10


@settings(max_examples=6, deadline=None)
@given(mu=st.floats(0.0, 0.35), gamma=st.floats(2.0, 12.0), cd0=st.floats(0.0, 0.02))
def test_propulsive_over_rotor_parameters_is_the_reference(mu, gamma, cd0):
    """The property above by value where the independent elastic-mode reference applies
    (uniform inflow, B = 1, F = 1; tests/reference/elastic_trim.py with the paper blade's
    mode, Hill's method): harmonic balance (spectral, Newton tol 1e-14) equals it to
    rounding for any Lock number and profile drag -- 1e-11 rad, C_T 1e-10 relative (measured
    <= 1e-14 at the paper's gamma, test_harmonic_balance_matches_reference_to_rounding)."""
    from tests.reference import elastic_trim as et
    from tests.reference.paper_blade import PAPER as P
    from tests.reference.paper_blade import paper_blade

    r = trim(CASE, "propulsive", "uniform", mu=mu, lock_number=gamma, cd0=cd0, tip_loss=1.0,
             reverse_flow=1, solver="harmonic-balance", tol=1e-14)  # fmt: skip
    mode = et.FlapModeData.from_blade(paper_blade("soft-inplane"))
    b = P["semichord"]
    sol = et.flap_solution(mode, mu, gamma, 1.5 * b, 1, "hill")
    sigma = P["n_blades"] * 2 * b / math.pi
    ref = et.propulsive_trim(mode, mu, P["C_W"], P["C_DP"], gamma, sigma, P["lift_slope"], cd0,
                             1.5 * b, 1, sol=sol)  # fmt: skip
    for name in ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0"):
        assert abs(getattr(r, name) - getattr(ref, name)) < 1e-11, name
    assert r.C_T == pytest.approx(ref.C_T, rel=1e-10)


@pytest.mark.parametrize("solver", ["transition-matrix", "magnus4"])
def test_unit_responses_as_columns_are_the_block_system(solver):
    """The trim solves its seven unit forcings as one 2-state flap system with seven
    forcing columns (the solver's ``periodic_response_columns``); the 14-state block
    system of :meth:`TrimModel.flap_system` (seven copies side by side, solved as one
    system) gives the same responses to round-off, at mu = 0.4 with reversed flow."""
    from rotorlab.aero.geometry import SpanGeometry
    from rotorlab.inflow import get_inflow
    from rotorlab.trim import TrimModel
    from rotorlab.trim.modes import flap_mode_of

    model = TrimModel(
        aero=CASE.aerodynamics,
        geometry=SpanGeometry(CASE.blade),
        inflow=get_inflow("uniform"),
        mode=flap_mode_of(CASE),
        solver=get_solver(solver),
        mu=0.4,
        n_blades=4,
        lock_number=5.5,
    )
    assert model.unit_response.diagnostics["forcing_columns"] == 7
    block = model.solver.periodic_response(model.flap_system())
    scale = np.abs(block.q).max()
    assert np.abs(model.unit_response.q - block.q).max() <= 1e-13 * scale
    psi = np.linspace(0.0, 2 * np.pi, 37)
    assert np.abs(model.unit_response(psi) - block(psi)).max() <= 1e-13 * scale
