"""The fold of the propulsive trim branch (docs/trim.md, "The propulsive fold").

Independent sources:

* the closed-form integrals (F1)-(F4) of the derivation against a numerical quadrature of
  the same blade-element loads (Gauss in x, many azimuths), for drawn controls;
* the derived fold (:func:`rotorlab.trim.propulsive.propulsive_fold`, the reduced model)
  against rotorlab's *full* trim equations (elastic first flap mode, numerical load
  integrals, Eq. 12 solved by the periodic solver) continued in the disk tilt alpha_R at
  fixed mu: the other four equations are solved by Newton for each alpha and the
  horizontal-force residual h(alpha) tabulated; a trim exists where h = 0, i.e. iff
  max_alpha h >= 0, and the fold is where that maximum touches zero.  The claim: the full
  model still trims at the estimate and no longer 0.007 beyond it, and the tilt of the
  maximum agrees to 0.3 deg.

The larger grid (C_W 0.003-0.008, C_DP 0.005-0.02, twist, blades, c_d0) is
``ROTORLAB_FOLD_CASES=all python -m pytest tests/trim/test_fold.py`` (~3 min); the
table of docs/trim.md is printed by ``ROTORLAB_FOLD_CASES=all python -m tests.trim.test_fold``.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rotorlab.aero import PitchSchedule, SpanGeometry
from rotorlab.cases import get_case
from rotorlab.errors import TrimError
from rotorlab.inflow import get_inflow
from rotorlab.periodic import get_solver
from rotorlab.trim import trim
from rotorlab.trim.base import TrimContext
from rotorlab.trim.model import TrimModel
from rotorlab.trim.modes import flap_mode_of
from rotorlab.trim.propulsive import (
    PropulsiveTrim,
    _fold_coefficients,
    fold_parasite_drag,
    propulsive_fold,
)

SIGMA = 4 * 0.055 / math.pi
CASES = [  # (C_W, C_DP, case overrides)
    (0.003, 0.005, {}),  # the hypothesis example of test_propulsive_converges_and_supports_weight
    (0.005, 0.01, {}),  # the paper's drag
]
if os.environ.get("ROTORLAB_FOLD_CASES") == "all":
    CASES = [(cw, cdp, {}) for cw in (0.003, 0.005, 0.008) for cdp in (0.005, 0.01, 0.02)] + [
        (0.005, 0.01, {"pretwist": -math.radians(8.0)}),
        (0.005, 0.01, {"n_blades": 2}),
        (0.005, 0.01, {"cd0": 0.02}),
    ]


# --------------------------------------------------------------------------------------
# the closed-form integrals of the derivation
# --------------------------------------------------------------------------------------
def _quadrature(mu, th0, tw, th1c, th1s, lam, delta):
    """C_T/sigma a, C_H/sigma a and the flap-moment harmonics of the strip loads
    l = (theta U_T^2 - lambda U_T)/2, d = (delta U_T^2 + theta lambda U_T - lambda^2)/2 by
    Gauss-Legendre in x (20 points: exact for these polynomials) and 64 azimuths."""
    x, w = np.polynomial.legendre.leggauss(20)
    x, w = 0.5 * (x + 1.0), 0.5 * w
    psi = 2 * np.pi * np.arange(64) / 64
    X, PSI = np.meshgrid(x, psi, indexing="ij")
    ut = X + mu * np.sin(PSI)
    th = th0 + tw * X + th1c * np.cos(PSI) + th1s * np.sin(PSI)
    lift = 0.5 * (th * ut**2 - lam * ut)
    drag = 0.5 * (delta * ut**2 + th * lam * ut - lam**2)

    def avg(f):
        return float(w @ f.mean(axis=1))

    return (
        avg(lift),
        avg(drag * np.sin(PSI)),
        avg(X * lift * np.sin(PSI)),
        avg(X * lift * np.cos(PSI)),
    )


@settings(max_examples=40, deadline=None)
@given(
    mu=st.floats(0.0, 0.8),
    th0=st.floats(-0.3, 0.5),
    tw=st.floats(-0.3, 0.1),
    th1s=st.floats(-0.3, 0.3),
    lam=st.floats(-0.1, 0.4),
)
def test_closed_form_integrals_of_the_derivation(mu, th0, tw, th1s, lam):
    """(F1), (F3) and the flap-moment harmonics of docs/trim.md equal the quadrature of the
    strip loads, and eliminating theta_1s and theta_0 gives (F4) -- the algebra of the
    fold's derivation, checked numerically."""
    delta = 0.01 / (2 * math.pi)
    T, H, Ms, Mc = _quadrature(mu, th0, tw, 0.0, th1s, lam, delta)
    D, P, Q, R, E, G = _fold_coefficients(np.float64(mu))
    assert 2 * T == pytest.approx(
        th0 * (1 / 3 + mu**2 / 2) + tw * (1 / 4 + mu**2 / 4) + th1s * mu / 2 - lam / 2, abs=1e-13
    )
    assert 2 * H == pytest.approx(
        mu * delta / 2 + lam * (mu * th0 / 2 + mu * tw / 4 + th1s / 4), abs=1e-13
    )
    # 2 M_s: the sin psi flap moment, zero in trim (F2), and no cos psi moment
    assert 2 * Ms == pytest.approx(th0 * mu / 3 + tw * mu / 4 + th1s * D - lam * mu / 4, abs=1e-13)
    assert Mc == pytest.approx(0.0, abs=1e-13)
    # the trimmed cyclic and collective, and (F4)
    th1s_t = -mu * (th0 / 3 + tw / 4 - lam / 4) / D
    T_t = _quadrature(mu, th0, tw, 0.0, th1s_t, lam, delta)
    assert T_t[2] == pytest.approx(0.0, abs=1e-13)
    assert th0 == pytest.approx((2 * T_t[0] - tw * Q + lam * R) / P, abs=1e-11)
    assert 2 * T_t[1] == pytest.approx(
        mu * delta / 2 + mu * lam * (E * th0 + G * tw + lam / (16 * D)), abs=1e-13
    )


# --------------------------------------------------------------------------------------
# the derived fold against continuation of the full trim
# --------------------------------------------------------------------------------------
_TRIM = PropulsiveTrim()
_KEEP = [0, 2, 3, 4]  # vertical force, pitching and rolling moment, inflow
_FREE = [0, 1, 2, 4]  # theta_0, theta_1c, theta_1s, lambda_0 (alpha_R fixed)


def _context(case, mu):
    return TrimContext(
        model=TrimModel(
            aero=case.aerodynamics,
            geometry=SpanGeometry(case.blade),
            inflow=get_inflow("uniform"),
            mode=flap_mode_of(case, None),
            solver=get_solver("transition-matrix", steps=252, response_steps=126),
            mu=mu,
            n_blades=case.rotor.n_blades,
            lock_number=case.rotor.lock_number,
            pitch_fixed=PitchSchedule(),
            n_psi=40,
            span_points=(8, 16, 6),
        ),
        rotor=case.rotor,
        flight=case.flight,
    )


def _four(ctx, alpha, z):
    """The full trim's vertical, moment and inflow equations solved at tilt ``alpha``;
    returns the unknowns and the horizontal-force residual."""
    z = z.copy()
    z[3] = alpha
    for _ in range(40):
        r = _TRIM.evaluate(ctx, z)[0][_KEEP]
        if np.max(np.abs(r)) < 1e-15:
            break
        J = np.empty((4, 4))
        for j, i in enumerate(_FREE):
            zp, zm = z.copy(), z.copy()
            zp[i] += 1e-7
            zm[i] -= 1e-7
            J[:, j] = (_TRIM.evaluate(ctx, zp)[0][_KEEP] - _TRIM.evaluate(ctx, zm)[0][_KEEP]) / 2e-7
        z[_FREE] -= np.linalg.solve(J, r)
    else:  # pragma: no cover - the test fails with the residual
        raise AssertionError(f"the four equations did not close at alpha = {alpha}: {r}")
    return z, float(_TRIM.evaluate(ctx, z)[0][1])


def _max_h(case, mu, start, alphas):
    """max over alpha of the horizontal-force residual of the full trim at ``mu``,
    continued from ``start`` through ``alphas`` (the vertex of the parabola through the
    largest three); and the tilt of the maximum."""
    ctx = _context(case, mu)
    z, hs = start.copy(), []
    for a in alphas:
        z, h = _four(ctx, a, z)
        hs.append(h)
    i = min(max(int(np.argmax(hs)), 1), len(hs) - 2)
    y0, y1, y2 = hs[i - 1 : i + 2]
    step = alphas[1] - alphas[0]
    shift = 0.5 * step * (y0 - y2) / (y0 - 2 * y1 + y2)
    return y1 - 0.25 * (y0 - y2) * shift / step, alphas[i] + shift


def _fold_pair(cw, cdp, over):
    """(derived fold, max h at it, max h 0.007 beyond, the full model's fold mu by linear
    interpolation, max h there, its tilt)."""
    case = get_case("soft-inplane", reverse_flow=1, C_W=cw, parasite_drag=cdp, **over)
    sigma = 2 * case.rotor.n_blades * SpanGeometry(case.blade).reference_semichord / math.pi
    fold = propulsive_fold(
        cw, cdp, sigma=sigma, cd0=case.aerodynamics.cd0, pretwist=case.blade.pretwist
    )
    below = trim(case, "propulsive", mu=fold.mu - 0.03)
    start = np.array([below.theta_0, below.theta_1c, below.theta_1s, 0.0, below.lambda_0])
    alphas = np.arange(below.alpha_R, fold.alpha_R + math.radians(8.0), math.radians(0.5))
    h_at, _ = _max_h(case, fold.mu, start, alphas)
    h_past, _ = _max_h(case, fold.mu + 0.007, start, alphas)
    mu_full = fold.mu + 0.007 * h_at / (h_at - h_past)
    h_full, a_full = _max_h(case, mu_full, start, alphas)
    return fold, h_at, h_past, mu_full, h_full, a_full


@pytest.mark.parametrize("cw, cdp, over", CASES, ids=lambda v: str(v))
def test_the_derived_fold_agrees_with_continuation_of_the_full_trim(cw, cdp, over):
    fold, h_at, h_past, mu_full, h_full, a_full = _fold_pair(cw, cdp, over)
    assert h_at > 0.0, "the full model has no trim at the derived fold"
    assert h_past < 0.0, "the full model still trims 0.007 beyond the derived fold"
    assert abs(h_full) < 0.05 * h_at  # the interpolated fold is the full model's
    assert abs(math.degrees(a_full - fold.alpha_R)) < 0.3, math.degrees(a_full - fold.alpha_R)


def test_fold_parasite_drag_inverts_the_fold():
    """C_DP_max(mu_fold(C_W, C_DP), C_W) = C_DP; C_DP_max falls with mu and with lighter
    loading; no trim at all (C_DP_max = 0) where the rotor's own H-force is too large."""
    f = propulsive_fold(0.004, 0.008, sigma=SIGMA)
    assert fold_parasite_drag(f.mu, 0.004, sigma=SIGMA)[0] == pytest.approx(0.008, rel=1e-6)
    cdp = [fold_parasite_drag(mu, 0.004, sigma=SIGMA)[0] for mu in (0.2, 0.3, 0.4, 0.5)]
    assert cdp == sorted(cdp, reverse=True)
    assert fold_parasite_drag(0.4, 0.003, sigma=SIGMA)[0] < cdp[2]
    assert fold_parasite_drag(1.2, 0.003, sigma=SIGMA) == (
        0.0,
        pytest.approx(float("nan"), nan_ok=True),
    )


@settings(max_examples=4, deadline=None)
@given(
    cw=st.floats(0.003, 0.008),
    cdp=st.floats(0.004, 0.02),
    past=st.floats(0.01, 0.08),
)
def test_beyond_the_fold_the_error_says_how_far(cw, cdp, past):
    """A point beyond the fold (by more than the estimate's error) is a TrimError that
    says no trim exists, where the branch folds and how far beyond it the point is."""
    case = get_case("soft-inplane", reverse_flow=1, C_W=cw, parasite_drag=cdp)
    fold = propulsive_fold(cw, cdp, sigma=SIGMA)
    mu = fold.mu + past
    with pytest.raises(TrimError) as info:
        trim(case, "propulsive", mu=mu)
    msg = str(info.value)
    assert "No propulsive trim exists here" in msg, msg
    assert f"folds at mu = {fold.mu:.4f}" in msg, msg
    assert f"{mu - fold.mu:.4f} beyond it in mu" in msg, msg


if __name__ == "__main__":  # the table of docs/trim.md, "The propulsive fold"
    print(
        "| C_W | C_DP | case | derived mu_fold | full model | difference "
        "| tilt derived / full (deg) |"
    )
    print("|---|---|---|---|---|---|---|")
    for cw, cdp, over in CASES:
        fold, _, _, mu_full, _, a_full = _fold_pair(cw, cdp, over)
        what = ", ".join(f"{k} = {v:.4g}" for k, v in over.items()) or "soft in-plane, F = 1"
        print(
            f"| {cw} | {cdp} | {what} | {fold.mu:.4f} | {mu_full:.4f} | "
            f"{mu_full - fold.mu:+.4f} | {math.degrees(fold.alpha_R):.2f} / "
            f"{math.degrees(a_full):.2f} |",
            flush=True,
        )
