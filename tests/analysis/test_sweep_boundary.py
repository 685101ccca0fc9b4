"""Sweeps, MAC mode tracking and stability boundaries.

The tracking and the root finder are checked on analytic data (eigenvectors rotating
continuously between two coordinates; a real part with a known zero), then on the paper's
soft in-plane rotor, whose second lag mode at k = 2 crosses from (barely) unstable in hover
to stable as the advance ratio grows.
"""

from __future__ import annotations

import math

import attrs
import numpy as np
import pytest

from rotorlab.analysis import Analysis, mac, stability_boundary, track_modes
from rotorlab.cases import get_case
from rotorlab.models.stability import ModalExponent, StabilityResult


class _FakeFloquet:
    def __init__(self, V):
        self.eigenvectors = V


def _result(p):
    """Two modes whose eigenvectors rotate by p: coordinate labels flip at p = pi/4."""
    c, s = math.cos(p), math.sin(p)
    V = np.array([[c, -s], [s, c]], dtype=complex)
    lab = ["a", "b"] if p < math.pi / 4 else ["b", "a"]
    ex = tuple(
        ModalExponent(
            mode=lab[j],
            k=0,
            real=-0.1 * (j + 1),
            imag=1.0 + j,
            damping_ratio=0.1,
            energy_fraction=0.9,
            index=j,
        )
        for j in range(2)
    )
    return StabilityResult(exponents=ex, floquet=_FakeFloquet(V), k=0)


def test_mac_of_orthonormal_columns_is_the_identity():
    V = np.linalg.qr(np.random.default_rng(0).standard_normal((5, 5)))[0]
    np.testing.assert_allclose(mac(V, V), np.eye(5), atol=1e-14)


def test_tracking_follows_the_eigenvector_through_a_label_swap():
    """The dominant coordinate of each column swaps at p = pi/4, so the per-point labels swap;
    the eigenvectors change continuously, so tracking keeps each column's first label."""
    ps = np.linspace(0.0, math.pi / 2, 11)
    results = [_result(p) for p in ps]
    maps = track_modes(results)
    for res, m in zip(results, maps, strict=True):
        tracked = [m[e.mode] for e in res.exponents]
        assert tracked == ["a", "b"]


def test_boundary_root_of_an_analytic_real_part():
    """zeta(p) = p^2 - 0.3 crosses zero at sqrt(0.3), found by bracketing and Brent's method
    to the tolerance (a fake analysis: the root finder alone)."""

    @attrs.frozen
    class E:
        real: float
        imag: float = 1.0

    class R:
        def __init__(self, z):
            self.stability = {0: self}
            self._z = z

        def least_damped(self, mode):
            return E(self._z)

    class Fake:
        k = (0,)

        def run(self, p):
            return R(p * p - 0.3)

    out = stability_boundary(Fake(), "x", "p", (0.0, 1.0), k=0, xtol=1e-10)
    assert len(out) == 1
    assert out[0].value == pytest.approx(math.sqrt(0.3), abs=1e-9)
    assert out[0].direction == "destabilising"


#: The soft in-plane second lag mode's k = 2 real part (per rev) by the independent nonlinear
#: reference (tests/reference/cflt_nonlinear.py, ``solve_case`` by collocation and shooting,
#: 2-2-2 modes, propulsive trim inputs of rotorlab's default trim at the time, which agree
#: with the independent trim of tests/reference/paper_blade.py to 7e-9 rad), at mu = 0, 0.01
#: and 0.02.
REFERENCE_LAG2_K2 = {0.0: 5.304186620961322e-05, 0.01: 3.369108204446926e-05,
                     0.02: -2.2311699607429775e-05}  # fmt: skip


def _reference_root() -> tuple[float, float]:
    """The zero of the quadratic through the three reference points, and its uncertainty:
    the difference from the chord's zero between 0.01 and 0.02 (the quadratic term's share,
    a bound for the cubic one's)."""
    mus = sorted(REFERENCE_LAG2_K2)
    c2, c1, c0 = np.polyfit(mus, [REFERENCE_LAG2_K2[m] for m in mus], 2)
    roots = [r.real for r in np.roots([c2, c1, c0]) if abs(r.imag) < 1e-12 and 0 < r.real < 0.02]
    (root,) = roots
    f1, f2 = REFERENCE_LAG2_K2[0.01], REFERENCE_LAG2_K2[0.02]
    chord = 0.01 + 0.01 * f1 / (f1 - f2)
    return root, abs(root - chord)


@pytest.mark.slow
def test_soft_inplane_second_lag_boundary_at_k2():
    """The root is a sign change of the real part: zeta at root -+ 3 xtol has opposite
    signs, and the root lies inside the scan bracket -- and where the independent
    reference puts it (0.01674, see test_second_lag_boundary_matches_the_independent_
    reference) to its interpolation uncertainty plus this solver's: the paper's 252-step
    transition matrix is 6.1e-6 off in the soft blade's exponents (docs/validation/paper.md,
    "Convergence") against a slope of -6.2e-3 per unit mu there, so 1e-3 in mu."""
    a = Analysis(get_case("soft-inplane"), k=(2,))
    xtol = 1e-4
    out = stability_boundary(a, "lag 2", "mu", scan=[0.0, 0.025, 0.05], k=2, xtol=xtol)
    assert len(out) == 1
    b = out[0]
    lo = a.run(mu=b.value - 3 * xtol).stability[2].least_damped("lag 2").real
    hi = a.run(mu=b.value + 3 * xtol).stability[2].least_damped("lag 2").real
    assert lo * hi < 0
    assert b.bracket[0] <= b.value <= b.bracket[1]
    root, uncertainty = _reference_root()
    assert abs(b.value - root) < uncertainty + 1e-3 + xtol
    assert b.direction == "stabilising"


@pytest.mark.slow
def test_second_lag_boundary_matches_the_independent_reference():
    """With an accurate solver (Magnus-6, 300 steps, 504-step response, 128 samples: below
    1e-8 in the exponents, test_equilibrium_and_exponents_match_the_independent_reference)
    the k = 2 lag 2 real part equals the independent reference's at mu = 0, 0.01, 0.02 to
    1e-8 (measured 6e-14), and the boundary found by bracketing and Brent's method is the
    reference's root, 0.01674, within that root's interpolation uncertainty (7.2e-4)."""
    from rotorlab.periodic import get_solver

    solver = get_solver("magnus6", steps=300, response_steps=504)
    a = Analysis(get_case("soft-inplane"), k=(2,), solver=solver, samples=128)
    for mu, ref in REFERENCE_LAG2_K2.items():
        assert a.run(mu=mu).stability[2].least_damped("lag 2").real == pytest.approx(ref, abs=1e-8)
    root, uncertainty = _reference_root()
    assert root == pytest.approx(0.01674, abs=1e-5) and uncertainty < 1e-3
    (b,) = stability_boundary(a, "lag 2", "mu", scan=[0.0, 0.025], k=2, xtol=1e-6)
    assert abs(b.value - root) < uncertainty


def test_sweep_records_failures_and_goes_on():
    """A bad value (mu outside the range of the flight condition) is recorded as a failure
    with its error; the other points are computed."""
    sw = Analysis(get_case("soft-inplane"), k=(0,)).sweep("mu", [0.1, 1.5, 0.2])
    assert sw.results[1] is None and 1.5 in sw.failures
    assert "InputError" in sw.failures[1.5]
    assert sw.results[0] is not None and sw.results[2] is not None
    rows = sw.rows()
    assert any(r.get("error") for r in rows)
    assert {r["mu"] for r in rows if "mode" in r} == {0.1, 0.2}


def test_lag_frequency_sweep_rebuilds_the_blade():
    """A lag-frequency sweep of the soft in-plane case passes through the stiff in-plane
    blade at 1.417/rev (the paper's two cases differ only there, sec. 4.1): that point
    equals the stiff in-plane case built directly."""
    a = Analysis(get_case("soft-inplane"), k=(0,))
    sw = a.sweep("lag_frequency", [0.732, 1.417], mu=0.3)
    direct = Analysis(get_case("stiff-inplane"), k=(0,)).run(mu=0.3)
    got = sw.results[1].stability[0].least_damped("lag 1")
    ref = direct.stability[0].least_damped("lag 1")
    assert got.real == pytest.approx(ref.real, rel=1e-9)
    assert got.imag == pytest.approx(ref.imag, rel=1e-9)
    assert sw.results[0].model.modal_frequencies[2] == pytest.approx(0.732, rel=1e-9)


def test_tiny_real_parts_of_one_sign_are_no_crossing():
    """Two real parts of one sign whose product underflows (1e-200 * 1e-200 == 0.0) were
    taken for a zero crossing, whose linear estimate then divided by zero.  The brackets
    are decided by the signs: none here, and a true change of sign among tiny values, or
    an exact zero, is still found."""
    from rotorlab.analysis.boundary import sign_changes

    x = [0.0, 0.1, 0.2, 0.3]
    assert sign_changes(x, [1e-200, 2e-200, 3e-200, 1.0]) == []
    assert sign_changes(x, [-1e-200, -2e-200, -3e-200, -1.0]) == []
    assert sign_changes(x, [1e-200, -1e-200, -2e-200, -1.0]) == [
        (0.0, 0.1, 1e-200, -1e-200, "stabilising")
    ]
    assert sign_changes(x, [-1.0, 0.0, 1.0, 2.0]) == [(0.0, 0.1, -1.0, 0.0, "destabilising")]
