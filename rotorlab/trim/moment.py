"""Moment (wind-tunnel) trim, seed section 3.2 (b).

Given mu, theta_0 and alpha_R; unknowns z = (C_T, theta_1c, theta_1s, lambda_0).
Equations: the thrust definition C_T - C_T(aero) = 0, zero aerodynamic hub pitching and
rolling moments (Eqs. 10, 11: C_Mp = C_Mr = 0) and the inflow relation (Eq. 32); the flap
response g_1T from Eq. 12.  No force equilibrium (the rotor is held by the balance).
"""

from __future__ import annotations

from typing import ClassVar

import attrs
import numpy as np

from rotorlab.inflow.base import momentum_residual
from rotorlab.trim.base import TrimContext, TrimProcedure
from rotorlab.trim.propulsive import degenerate_error, rigid_one_per_rev

__all__ = ["MomentTrim"]


@attrs.frozen(kw_only=True)
class MomentTrim(TrimProcedure):
    """Moment trim: zero hub moments at prescribed collective and disk angle."""

    name: ClassVar[str] = "moment"
    unknown_names: ClassVar[tuple[str, ...]] = ("C_T", "theta_1c", "theta_1s", "lambda_0")
    equation_names: ClassVar[tuple[str, ...]] = (
        "thrust",
        "pitching moment",
        "rolling moment",
        "inflow",
    )

    def check(self, ctx: TrimContext) -> None:
        if rigid_one_per_rev(ctx):
            raise degenerate_error(self.name, ctx)

    def _hover_estimate(self, ctx: TrimContext) -> tuple[float, float]:
        m = ctx.model
        mu, th0, alpha = m.mu, ctx.flight.theta_0, ctx.flight.alpha_R
        ct = m.scale * th0 * (1.0 / 3.0 + 0.5 * mu**2)
        lam = m.inflow.solve(mu, alpha, ct).lambda_0
        for _ in range(30):  # fixed point on the first-order thrust relation (contracting)
            ct_new = m.scale * (th0 * (1.0 / 3.0 + 0.5 * mu**2) - 0.5 * lam)
            lam = m.inflow.solve(mu, alpha, 0.5 * (ct + ct_new)).lambda_0
            ct = 0.5 * (ct + ct_new)
        return ct, lam

    def scales(self, ctx: TrimContext):
        ct, _ = self._hover_estimate(ctx)
        s = max(abs(ct), 1e-4)
        return np.array([s, 0.05, 0.05, 0.05]), np.full(4, s)

    def initial_guess(self, ctx: TrimContext) -> np.ndarray:
        ct, lam = self._hover_estimate(ctx)
        return np.array([ct, 0.0, 0.0, lam])

    def load_arguments(self, ctx: TrimContext, z: np.ndarray) -> tuple:
        _ct, th1c, th1s, lam0 = (float(v) for v in z)
        return ctx.flight.theta_0, th1c, th1s, ctx.flight.alpha_R, lam0

    def evaluate(self, ctx: TrimContext, z: np.ndarray):
        ct, th1c, th1s, lam0 = (float(v) for v in z)
        m = ctx.model
        th0, alpha = ctx.flight.theta_0, ctx.flight.alpha_R
        L = m.loads(th0, th1c, th1s, alpha, lam0)
        r = np.array(
            [
                ct - L.C_T,
                L.C_Mp,
                L.C_Mr,
                momentum_residual(lam0, m.mu, alpha, ct),
            ]
        )
        controls = dict(
            theta_0=th0, theta_1c=th1c, theta_1s=th1s, alpha_R=alpha, lambda_0=lam0, C_T=ct, C_D=0.0
        )
        return r, controls, L
