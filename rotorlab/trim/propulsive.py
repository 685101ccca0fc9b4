"""Propulsive (free-flight) trim, seed section 3.2 (a) and Fig. 3.

Unknowns z = (theta_0, theta_1c, theta_1s, alpha_R, lambda_0); given mu, C_W, C_DP,
gamma_F and the Fig. 3 offsets (hub height h above the centre of mass, centre of mass x_cg
ahead of the shaft, both by R).  Equations (coefficients by rho pi R^2 (Omega R)^2):

* perpendicular to the flight path: C_T cos alpha_R + C_H sin alpha_R - C_W cos gamma_F = 0
* along the flight path:            C_T sin alpha_R - C_H cos alpha_R - C_D - C_W sin gamma_F = 0
  with C_D = D_P / (rho pi R^2 (Omega R)^2) = (1/2) (mu / cos alpha_R)^2 C_DP;
* pitching moment about the centre of mass (nose up): -C_Mp + h C_H - x_cg C_T = 0;
* rolling moment: C_Mr = 0;
* inflow (Eq. 32): 2 (lambda_0 - mu tan alpha_R) sqrt(mu^2 + lambda_0^2) - C_T = 0;

and the flap response g_1T from Eq. 12 (inside the loads).  alpha_R > 0 tilts the disk
forward relative to the flight path.
"""

from __future__ import annotations

import math
from typing import ClassVar

import attrs
import numpy as np

from rotorlab.errors import TrimError
from rotorlab.inflow.base import momentum_residual
from rotorlab.trim.base import TrimContext, TrimProcedure

__all__ = [
    "PropulsiveFold",
    "PropulsiveTrim",
    "fold_parasite_drag",
    "parasite_drag",
    "propulsive_fold",
    "rigid_one_per_rev",
]


def parasite_drag(mu: float, alpha_R: float, C_DP: float) -> float:
    """D_P / (rho pi R^2 (Omega R)^2) = (1/2) (V / Omega R)^2 C_DP, V = mu Omega R / cos alpha_R."""
    return 0.5 * (mu / math.cos(alpha_R)) ** 2 * C_DP


# --------------------------------------------------------------------------------------
# the fold of the propulsive branch (docs/trim.md, "The propulsive fold")
# --------------------------------------------------------------------------------------
def _fold_coefficients(mu: np.ndarray) -> tuple[np.ndarray, ...]:
    """D, P, Q, R, E, G of docs/trim.md (F1)-(F4): the zero-flap-moment cyclic and the
    thrust and H-force integrals of a rigid blade with no first-harmonic flapping."""
    D = 1.0 / 8.0 + 3.0 * mu**2 / 16.0
    P = 1.0 / 3.0 + mu**2 / 2.0 - mu**2 / (6.0 * D)
    Q = 1.0 / 4.0 + mu**2 / 4.0 - mu**2 / (8.0 * D)
    R = 1.0 / 2.0 - mu**2 / (8.0 * D)
    E = 1.0 / 2.0 - 1.0 / (12.0 * D)
    G = 1.0 / 4.0 - 1.0 / (16.0 * D)
    return D, P, Q, R, E, G


def _branch_drag(
    mu: float, alpha: np.ndarray, C_W: float, sigma_a: float, delta: float, twist: float
) -> np.ndarray:
    """C_DP of the reduced propulsive trim at advance ratio ``mu`` and disk tilt ``alpha``
    (an array): the parasite drag that the balance (F5)-(F8) of docs/trim.md needs for
    that tilt.  Solved by a few alternations of the inflow Newton step and the (linear)
    H-force balance, vectorised over ``alpha``."""
    D, P, Q, R, E, G = _fold_coefficients(np.asarray(mu, dtype=float))
    ca, sa = np.cos(alpha), np.sin(alpha)
    mt = mu * np.tan(alpha)
    C_D = np.zeros_like(alpha)
    lam = mt + C_W / (2.0 * math.hypot(mu, 1e-3))
    for _ in range(50):
        C_T = C_W * ca + C_D * sa
        for _ in range(50):  # lambda = mu tan(alpha) + C_T / (2 sqrt(mu^2 + lambda^2))
            root = np.sqrt(mu**2 + lam**2)
            step = (lam - mt - C_T / (2.0 * root)) / (1.0 + C_T * lam / (2.0 * root**3))
            lam = lam - step
            if np.max(np.abs(step)) <= 1e-15:
                break
        # H-force balance (F8), linear in C_D once lambda is known: C_H,rotor(C_T(C_D))
        # = C_W sin(alpha) - C_D cos(alpha), with theta_0 = (2 C_T/(sigma a) - ...)/P
        k = 0.5 * sigma_a * mu * lam
        h0 = 0.25 * sigma_a * mu * delta + k * (
            (-twist * Q + lam * R) / P * E + twist * G + lam / (16.0 * D)
        )
        h1 = k * (2.0 / sigma_a) * E / P  # d C_H,rotor / d C_T
        # C_T = C_W ca + C_D sa:  h0 + h1 (C_W ca + C_D sa) = C_W sa - C_D ca
        new = (C_W * sa - h0 - h1 * C_W * ca) / (ca + h1 * sa)
        done = np.max(np.abs(new - C_D)) <= 1e-16 + 1e-13 * np.max(np.abs(new))
        C_D = new
        if done:
            break
    return 2.0 * C_D * ca**2 / mu**2


def fold_parasite_drag(
    mu: float,
    C_W: float,
    *,
    sigma: float,
    lift_slope: float = 2.0 * math.pi,
    cd0: float = 0.01,
    pretwist: float = 0.0,
) -> tuple[float, float]:
    """The largest parasite drag C_DP with a propulsive trim at ``mu`` and ``C_W``, and
    the disk tilt alpha_R (rad) at which that trim folds (docs/trim.md, "The propulsive
    fold": the reduced model of a rigid blade, no first-harmonic flapping relative to the
    hub, uniform momentum inflow, attached-flow loads everywhere (F = 1), level flight,
    no hub offsets).

    Returns ``(0.0, nan)`` when not even C_DP = 0 trims (the rotor's own H-force exceeds
    what any tilt balances).
    """
    mu, C_W = float(mu), float(C_W)
    sa, delta = sigma * lift_slope, cd0 / lift_slope
    alpha = np.radians(np.linspace(0.0, 60.0, 121))
    for _ in range(3):  # the grid's maximum, then finer grids around it
        cdp = _branch_drag(mu, alpha, C_W, sa, delta, pretwist)
        i = min(max(int(np.nanargmax(cdp)), 1), alpha.size - 2)
        h = alpha[1] - alpha[0]
        alpha = np.linspace(alpha[i] - h, alpha[i] + h, 21)
    cdp = _branch_drag(mu, alpha, C_W, sa, delta, pretwist)
    i = min(max(int(np.nanargmax(cdp)), 1), alpha.size - 2)
    # the vertex of the parabola through the three highest points
    y0, y1, y2 = cdp[i - 1 : i + 2]
    h = alpha[1] - alpha[0]
    curv = y0 - 2.0 * y1 + y2
    shift = 0.5 * h * (y0 - y2) / curv if curv < 0 else 0.0
    best = float(y1 - 0.25 * (y0 - y2) * shift / h)
    if not best > 0.0:
        return 0.0, float("nan")
    return best, float(alpha[i] + shift)


@attrs.frozen
class PropulsiveFold:
    """Where the propulsive trim branch folds (:func:`propulsive_fold`).

    Attributes
    ----------
    mu : float
        Advance ratio of the fold: no propulsive trim exists beyond it.
    alpha_R : float
        Disk tilt at the fold, rad.
    C_W, C_DP : float
        The weight and parasite-drag coefficients it is for.
    """

    mu: float
    alpha_R: float
    C_W: float
    C_DP: float


def propulsive_fold(
    C_W: float,
    C_DP: float,
    *,
    sigma: float,
    lift_slope: float = 2.0 * math.pi,
    cd0: float = 0.01,
    pretwist: float = 0.0,
) -> PropulsiveFold:
    """The advance ratio at which the propulsive trim branch folds, for weight
    coefficient ``C_W`` and parasite drag ``C_DP`` (docs/trim.md, "The propulsive fold").

    The root in mu of :func:`fold_parasite_drag` (mu, C_W) = C_DP.  Against rotorlab's full
    trim (elastic flap mode, numerical load integrals; continuation in the disk tilt,
    ``tests/trim/test_fold.py``) the fold is 0.0015-0.0065 in mu earlier (conservative) for
    C_W in [0.003, 0.008], C_DP in [0.005, 0.02], twist 0 and -8 deg, 2 and 4 blades,
    c_d0 0.01 and 0.02; the tilt at the fold within 0.2 deg.

    Parameters
    ----------
    C_W, C_DP : float
        Weight coefficient and parasite drag C_DP = f / (pi R^2).
    sigma : float
        Solidity n_b c / (pi R).
    lift_slope, cd0 : float
        Lift slope a (per rad) and profile drag c_d0.
    pretwist : float
        Linear twist from root to tip, rad.
    """
    from scipy.optimize import brentq  # only where a fold is asked for

    kw = dict(sigma=sigma, lift_slope=lift_slope, cd0=cd0, pretwist=pretwist)

    def excess(mu: float) -> float:
        return fold_parasite_drag(mu, C_W, **kw)[0] - C_DP

    lo, hi = 0.02, 0.02
    # C_DP_max(mu) falls from infinity at mu = 0: bracket the crossing on a geometric grid
    while hi < 2.0 and excess(hi) > 0.0:
        lo, hi = hi, hi * 1.25
    if hi >= 2.0:
        return PropulsiveFold(mu=float("inf"), alpha_R=float("nan"), C_W=C_W, C_DP=C_DP)
    mu_f = float(brentq(excess, lo, hi, xtol=1e-8)) if lo < hi else lo
    return PropulsiveFold(
        mu=mu_f, alpha_R=fold_parasite_drag(mu_f, C_W, **kw)[1], C_W=float(C_W), C_DP=float(C_DP)
    )


def rigid_one_per_rev(ctx: TrimContext) -> bool:
    """True for a rigid (eta = x) flap mode at exactly 1/rev: the hub-moment equations are
    then identically satisfied (aero first-harmonic moment = I_b (nu^2 - 1) beta_1 = 0)."""
    if getattr(ctx.model, "motion", None) is not None:
        return False  # prescribed motion: the moments depend on the cyclic directly
    mode = ctx.model.mode
    return bool(getattr(mode, "rigid", False)) and abs(mode.frequency - 1.0) < 1e-9


def degenerate_error(procedure: str, ctx: TrimContext) -> TrimError:
    return TrimError(
        f"{procedure} trim is degenerate for a rigid flap mode at exactly 1/rev: the zero hub "
        "moment conditions (Eqs. 10-11) are implied by the flap equation itself (first-harmonic "
        "aerodynamic moment = I_b (nu^2 - 1) beta_1 = 0), so theta_1c and theta_1s are "
        "undetermined. Use a flap frequency nu != 1 (e.g. RigidFlapMode(frequency=1.1)) or an "
        "elastic flap mode.",
        residuals={},
        last_iterate={},
        worst_equation="pitching moment",
        iterations=0,
        frequency=ctx.model.mode.frequency,
    )


@attrs.frozen(kw_only=True)
class PropulsiveTrim(TrimProcedure):
    """Propulsive trim: force and moment equilibrium of the helicopter (see module doc)."""

    name: ClassVar[str] = "propulsive"
    unknown_names: ClassVar[tuple[str, ...]] = (
        "theta_0",
        "theta_1c",
        "theta_1s",
        "alpha_R",
        "lambda_0",
    )
    equation_names: ClassVar[tuple[str, ...]] = (
        "vertical force",
        "horizontal force",
        "pitching moment",
        "rolling moment",
        "inflow",
    )

    def check(self, ctx: TrimContext) -> None:
        if rigid_one_per_rev(ctx):
            raise degenerate_error(self.name, ctx)

    def validity(self, ctx: TrimContext, controls: dict, loads) -> list[str]:
        """The base checks, plus a disk tilt within the pitch limit and positive thrust
        (a propulsive trim with C_T <= 0 has the rotor pushing the aircraft down: not the
        physical branch of the balance)."""
        reasons = super().validity(ctx, controls, loads)
        alpha = float(controls["alpha_R"])
        if not abs(alpha) <= self.pitch_limit:
            reasons.append(
                f"alpha_R = {math.degrees(alpha):.4g} deg is beyond the pitch limit "
                f"{math.degrees(self.pitch_limit):.4g} deg"
            )
        if not loads.C_T > 0.0:
            reasons.append(f"the thrust is not positive (C_T = {loads.C_T:.4g})")
        return reasons

    def failure_hint(self, ctx: TrimContext, z: np.ndarray) -> str:
        """Where this point lies against the fold of the propulsive branch, when the fold
        estimate of docs/trim.md applies (uniform inflow, attached-flow loads everywhere
        F = 1, level flight, no hub offsets, no higher-harmonic pitch) and the point is at
        or beyond it; else nothing."""
        fold = self.fold(ctx)
        if fold is None:
            return ""
        mu, kw = ctx.model.mu, self._fold_inputs(ctx)
        beyond = mu - fold.mu
        where = (
            f"with C_W = {fold.C_W:g} and C_DP = {fold.C_DP:g} the branch of propulsive trim "
            f"solutions folds at mu = {fold.mu:.4f} (disk tilt {math.degrees(fold.alpha_R):.1f} "
            "deg; docs/trim.md, 'The propulsive fold': the full model folds 0.0015-0.0065 later)"
        )
        if beyond > 0.0:
            cdp_max, _ = fold_parasite_drag(mu, fold.C_W, **kw)
            ratio = (
                f"; its C_DP is {fold.C_DP / cdp_max:.3g} times the largest, {cdp_max:.3g}, that "
                "trims at this mu and C_W"
                if cdp_max > 0
                else "; at this mu not even C_DP = 0 trims"
            )
            return (
                f"No propulsive trim exists here: {where}, and this point is {beyond:.4f} "
                f"beyond it in mu{ratio}"
            )
        if beyond > -0.01:
            return (
                f"This point is at the fold of the propulsive branch ({where}; it is "
                f"{-beyond:.4f} before it in mu), where the solution is lost; a smaller mu or "
                "C_DP, or a larger C_W, moves away from it"
            )
        return ""

    @staticmethod
    def _fold_inputs(ctx: TrimContext) -> dict[str, float]:
        m = ctx.model
        twist = m.geometry.at(np.array([0.0, 1.0])).pretwist
        return {
            "sigma": float(m.sigma),
            "lift_slope": float(m.aero.lift_slope),
            "cd0": float(m.aero.cd0),
            "pretwist": float(twist[1] - twist[0]),
        }

    def fold(self, ctx: TrimContext) -> PropulsiveFold | None:
        """The fold of the propulsive branch for this context's C_W and C_DP
        (:func:`propulsive_fold`), or None where its derivation does not apply: inflow not
        uniform, reverse-flow factor F != 1, a flight-path angle, hub offsets,
        higher-harmonic pitch or aerodynamics without ``lift_slope`` and ``cd0``."""
        m = ctx.model
        aero = m.aero
        applies = (
            getattr(m.inflow, "name", None) == "uniform"
            and getattr(aero, "reverse_flow", None) == 1
            and getattr(aero, "tip_loss", 1.0) == 1.0
            and hasattr(aero, "lift_slope")
            and hasattr(aero, "cd0")
            and ctx.flight.flight_path_angle == 0.0
            and ctx.rotor.hub_height == 0.0
            and ctx.rotor.cg_offset == 0.0
            and not np.any(np.asarray(m.pitch_fixed.higher_harmonic, dtype=float))
            and getattr(m, "motion", None) is None
        )
        if not applies:
            return None
        return propulsive_fold(ctx.flight.C_W, ctx.rotor.parasite_drag, **self._fold_inputs(ctx))

    def scales(self, ctx: TrimContext):
        cw = ctx.flight.C_W
        return np.array([0.1, 0.05, 0.05, 0.05, 0.05]), np.full(5, cw)

    def initial_guess(self, ctx: TrimContext) -> np.ndarray:
        """First-order forward flight: alpha from the drag balance, lambda from Eq. 32, and
        theta_0, theta_1s of the rigid blade without first-harmonic flapping relative to
        the hub (zero hub moments), docs/trim.md (F1)-(F2) with C_T = C_W: in hover the
        exact BEMT solution (zero iterations); forward, a start with about half the
        residual of a zero cyclic (mu = 0.3: 3.6e-4 against 7.0e-4 of C_W), 34 of the
        paper sweep's 253 evaluations fewer."""
        m = ctx.model
        mu, cw, gam = m.mu, ctx.flight.C_W, ctx.flight.flight_path_angle
        c_h = 0.25 * m.sigma * m.aero.cd0 * mu
        alpha = math.atan2(
            parasite_drag(mu, 0.0, ctx.rotor.parasite_drag) + c_h + cw * math.sin(gam),
            cw * math.cos(gam),
        )
        lam = m.inflow.solve(mu, alpha, cw).lambda_0
        D, P, Q, R, _E, _G = _fold_coefficients(mu)
        root, tip = m.geometry.at(np.array([0.0, 1.0])).pretwist
        twist = float(tip - root)
        theta0 = (cw / m.scale - twist * Q + lam * R) / P
        theta1s = -(theta0 * mu / 3.0 + twist * mu / 4.0 - lam * mu / 4.0) / D
        return np.array([theta0, 0.0, theta1s, alpha, lam])

    def load_arguments(self, ctx: TrimContext, z: np.ndarray) -> tuple:
        th0, th1c, th1s, alpha, lam0 = (float(v) for v in z)
        return th0, th1c, th1s, alpha, lam0

    def evaluate(self, ctx: TrimContext, z: np.ndarray):
        th0, th1c, th1s, alpha, lam0 = (float(v) for v in z)
        m = ctx.model
        f = ctx.flight
        L = m.loads(th0, th1c, th1s, alpha, lam0)
        ca, sa = math.cos(alpha), math.sin(alpha)
        cd = parasite_drag(m.mu, alpha, ctx.rotor.parasite_drag)
        r = np.array(
            [
                L.C_T * ca + L.C_H * sa - f.C_W * math.cos(f.flight_path_angle),
                L.C_T * sa - L.C_H * ca - cd - f.C_W * math.sin(f.flight_path_angle),
                -L.C_Mp + ctx.rotor.hub_height * L.C_H - ctx.rotor.cg_offset * L.C_T,
                L.C_Mr,
                momentum_residual(lam0, m.mu, alpha, L.C_T),
            ]
        )
        controls = dict(
            theta_0=th0,
            theta_1c=th1c,
            theta_1s=th1s,
            alpha_R=alpha,
            lambda_0=lam0,
            C_T=L.C_T,
            C_D=cd,
        )
        return r, controls, L
