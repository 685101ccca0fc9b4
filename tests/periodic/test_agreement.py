"""Every built-in solver agrees with a tight-tolerance scipy integration and with the others.

Reference: ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-12) of the monodromy equation
Phi' = A Phi (``tests/periodic/_scipy_reference.py``).  Tolerances ``TOL`` follow from each
method's order at its ``ACCURATE`` setting (``tests/periodic/conftest_solvers.py``).
Errors are measured as max |mu - mu_ref| / (T max |mu_ref|) after matching the multipliers
(``scaled_multiplier_error``: the exponent error of the dominant multiplier; exponents of
multipliers far below the spectral radius are ill-conditioned for every method, scipy's
included).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings

from rotorlab.periodic import examples as ex
from rotorlab.periodic import get_solver, match_multipliers
from tests.periodic._scipy_reference import (
    exponent_error,
    scaled_multiplier_error,
    scipy_floquet,
    scipy_multipliers,
)
from tests.periodic.conftest_solvers import ACCURATE, BUILTIN, TOL
from tests.strategies.periodic import (
    damped_mathieu_systems,
    periodic_systems,
    rigid_flap_systems,
)

HSET = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _check_all(system):
    mu_ref, kappa = scipy_floquet(system)
    for name in BUILTIN:
        fl = get_solver(name, **ACCURATE[name]).floquet(system)
        err = scaled_multiplier_error(fl.multipliers, mu_ref, system.period, kappa)
        assert err < TOL[name], (name, system, err)


@HSET
@given(periodic_systems(max_n=4, max_harmonics=3, forced=False))
# found by a random seed: multiplier 3.1e-10, below the reference's former absolute
# tolerance (tests/periodic/_scipy_reference.py now scales it)
@example(ex.random_periodic(1, 0, 291974, damping=0.5, forced=False))
def test_random_periodic_systems_agree_with_scipy(system):
    _check_all(system)


@HSET
@given(damped_mathieu_systems())
# found by the CI seed of bb42284: two multipliers about to collide at -1 (-0.9933,
# -1.0067; condition number 835): the transition matrix's 9.2e-6 in each of them is its
# 6e-8 error in their mean (the monodromy's 3.9e-7) amplified; compared by the mean
@example(ex.damped_mathieu(0.0, 0.4540257597339802, 0.0))
def test_damped_mathieu_agrees_with_scipy(system):
    _check_all(system)


@HSET
@given(rigid_flap_systems())
def test_rigid_flap_forward_flight_agrees_with_scipy(system):
    """beta'' + (g/8)(1 + 4/3 mu sin psi) beta' + [nu^2 + (g/8)(4/3 mu cos psi +
    mu^2 sin 2 psi)] beta = 0 (Johnson 2013, ch. 16), gamma 2..12, mu 0..0.5."""
    _check_all(system)


@pytest.mark.parametrize(
    "system",
    [
        ex.rigid_flap(5.5, 1.125, 0.4),
        ex.damped_mathieu(0.6, 0.8, 0.1),
        ex.random_periodic(12, 3, 8),
    ],
    ids=["flap", "mathieu", "random12"],
)
def test_paper_default_settings_accuracy(system):
    """At the paper's 252 steps (the class defaults, except magnus4's 64, given 252 here)
    and 10 harmonics the second-order methods are good to ~1e-4 (C h^2, h = 2 pi / 252),
    magnus4 to ~1e-7 and harmonic balance to ~1e-10."""
    mu_ref = scipy_multipliers(system)
    bound = {
        "magnus6": 1e-7,
        "transition-matrix": 2e-4,
        "hsu-cheng": 2e-4,
        "magnus4": 1e-7,
        "harmonic-balance": 1e-10,
    }
    for name in BUILTIN:
        fl = get_solver(name, **({"steps": 252} if name == "magnus4" else {})).floquet(system)
        assert exponent_error(fl.multipliers, mu_ref, system.period) < bound[name], name


@pytest.mark.parametrize(
    "args",
    [(5.59e-122, 5.59e-122, 0.25), (0.0, 5.59e-122, 0.1), (5.59e-122, 5.59e-122, 1.0)],
)
def test_roundoff_level_coefficients(args):
    """Hypothesis-found: a stiffness of 1e-122 next to O(1) entries made LAPACK's balancing
    corrupt Hill's eigenvectors, and harmonic balance returned the damped multiplier twice
    instead of ``[1, exp(-2 pi c)]`` (analytic: the system is ``x'' + c x' = 0`` to
    round-off)."""
    s = ex.damped_mathieu(*args)
    c = args[2]
    exact = np.array([1.0, np.exp(-2.0 * np.pi * c)])
    for name in BUILTIN:
        fl = get_solver(name, **ACCURATE[name]).floquet(s)
        assert scaled_multiplier_error(fl.multipliers, exact, s.period) < TOL[name], name


def test_solvers_agree_with_each_other():
    """Magnus-4 (time stepping) against Hill's method (frequency domain) on a 12-state
    system: two methods sharing no numerics."""
    s = ex.random_periodic(12, 3, 21)
    a = get_solver("magnus4", steps=1024).floquet(s)
    b = get_solver("harmonic-balance", harmonics=12).floquet(s)
    p = match_multipliers(a.multipliers, b.multipliers)
    np.testing.assert_allclose(b.multipliers[p], a.multipliers, atol=1e-9)
    # eigenvectors agree up to a complex scale (same normalisation: unit norm, max real)
    for k in range(s.n):
        va, vb = a.eigenvectors[:, k], b.eigenvectors[:, p[k]]
        assert abs(abs(np.vdot(va, vb)) - 1.0) < 1e-6


@pytest.mark.parametrize("name", BUILTIN)
def test_multipliers_invariant_under_time_shift(name):
    """Phi(psi0 + T, psi0) is similar to Phi(T, 0): the multipliers do not depend on the
    starting azimuth (Floquet theory); the eigenvectors do."""
    s = ex.random_periodic(4, 3, 13, amplitude=0.6)
    base = get_solver(name, **ACCURATE[name]).floquet(s)
    for offset in (0.3, 1.7, 4.0):
        fl = get_solver(name, **ACCURATE[name]).floquet(s.shifted(offset))
        assert exponent_error(fl.multipliers, base.multipliers, s.period) < 2 * TOL[name]


@pytest.mark.parametrize("name", BUILTIN)
def test_callable_and_fourier_forms_agree(name):
    """The same system as per-azimuth Python callables and as Fourier coefficients."""
    a = get_solver(name).floquet(ex.rigid_flap(8.0, 1.1, 0.3))
    b = get_solver(name).floquet(ex.rigid_flap(8.0, 1.1, 0.3, form="callable"))
    np.testing.assert_allclose(b.multipliers, a.multipliers, atol=1e-12)
