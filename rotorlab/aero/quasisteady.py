"""Quasi-steady strip theory of the seed paper (Eqs. 4, 7-9; Appendix B), reversed flow.

With the section flow of :class:`~rotorlab.aero.base.SectionFlow` (U_T, U_P, pitch theta
and its rate theta_dot, semichord b, aerodynamic-centre offset x_A in semichords) and the
three-quarter-chord normal velocity of Greenberg's quasi-steady theory (C(k) = 1, elastic
axis x_A semichords behind the aerodynamic centre)

    Q = U_T theta - U_P + (1 - x_A) b theta_dot,

the loads per unit length, by rho_A a b (Omega R)^2 (moment by an extra R), are

    p_z = U_T Q + (b/2) U_T theta_dot                         (Eq. 4: circulatory + U theta')
        = U_T^2 theta - U_T U_P + (3/2 - x_A) b U_T theta_dot
    p_y = -U_P (Q + (b/2) theta_dot) - (C_d0 / a) U_T^2        (Eq. 7: induced + profile drag)
    q_x = b [ x_A U_T Q - (1/2)(1 - x_A) b U_T theta_dot ]     (Appendix B q_xA)

In the reversed-flow region (``flow.reversed``, x < -mu sin psi) every load is multiplied
by F (symbol list: -1 negative lift-curve slope, 0 no loads, 1 reversed flow ignored);
F = -1 reproduces the exact sign of lift and drag of a section in reversed flow.  Tip loss:
the lift-derived terms act on 0 <= x <= B only; profile drag acts on the whole span.

The model is polynomial in the flow, hence complex-step safe, and p_z is affine in
(theta, theta_dot, U_P) at fixed U_T (``affine_lift = True``).  Its derivatives with respect
to the flow (:meth:`QuasiSteadyAerodynamics.load_derivatives`, what the equations of motion
need) are written out (with c = C_d0 / a, b_3 = (3/2 - x_A) b, Q_b = Q + b theta_dot / 2):

    dp_z = (Q + U_T theta + b theta_dot / 2) dU_T - U_T dU_P + U_T^2 dtheta + b_3 U_T dtheta_dot
    dp_y = -(U_P theta + 2 c U_T) dU_T - (Q_b - U_P) dU_P - U_P U_T dtheta - b_3 U_P dtheta_dot
    dq_x = b [(x_A (Q + U_T theta) - (1 - x_A) b theta_dot / 2) dU_T - x_A U_T dU_P
              + x_A U_T^2 dtheta + (x_A - 1/2)(1 - x_A) b U_T dtheta_dot]

(none depends on U_R), the lift-derived terms masked by the tip loss, all times F where the
flow is reversed.

References
----------
Seed paper, Eqs. 4-9, Appendix B.  J. M. Greenberg, NACA TN 1326, 1947.  W. Johnson,
*Helicopter Theory*, 1980, secs. 5.2, 10.
"""

from __future__ import annotations

from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.aero.base import (
    Aerodynamics,
    SectionalLoads,
    SectionFlow,
    broadcast_view,
    common_shape,
)

__all__ = [
    "QuasiSteadyAerodynamics",
    "attached_flow_loads",
    "loads_with_reversed_flow",
    "three_quarter_chord_velocity",
]


def _integral(value: Any) -> Any:
    """-1.0 -> -1: F is an integer, written as a float by some callers."""
    if isinstance(value, float | np.floating) and float(value).is_integer():
        return int(value)
    return value


@attrs.frozen
class QuasiSteadyAerodynamics(Aerodynamics):
    """Greenberg quasi-steady strip theory with profile drag, tip loss and reversed flow.

    Parameters
    ----------
    lift_slope : float
        a, per rad, 0.1 <= a <= 20 (paper 2 pi).
    cd0 : float
        Profile drag coefficient, 0 <= c_d0 <= 1 (paper 0.01).
    tip_loss : float
        B in [0.5, 1] (paper 1).
    reverse_flow : int
        F in {-1, 0, 1} (paper symbol list; default 1, reversed flow ignored; the paper's
        cases use -1, see :func:`rotorlab.cases.get_case`).

    The semichord and the aerodynamic-centre offset are the blade's (they arrive in the
    :class:`~rotorlab.aero.base.SectionFlow`), precone enters the kinematics.
    """

    name: ClassVar[str] = "quasi-steady"
    affine_lift: ClassVar[bool] = True

    # thin-airfoil theory gives 2 pi per rad, measured sections 5.5-6.5; the bounds keep
    # C_d0 / a and the loads finite
    lift_slope: float = option(
        2 * np.pi, kind="per_angle", low=0.1, high=20.0, doc="lift-curve slope a, per rad"
    )
    cd0: float = option(0.01, low=0.0, high=1.0, doc="profile drag coefficient c_d0")
    tip_loss: float = option(1.0, low=0.5, high=1.0, doc="tip-loss factor B")
    reverse_flow: int = option(
        1,
        kind="integer",
        choices=(-1, 0, 1),
        converter=_integral,
        doc="reversed-flow factor F: -1 exact, 0 no loads, 1 ignored",
    )

    def loads(self, flow: SectionFlow) -> SectionalLoads:
        """Loads of the module docstring for ``flow``."""
        return attached_flow_loads(self, flow, three_quarter_chord_velocity(flow))

    def load_derivatives(self, flow: SectionFlow) -> tuple[SectionalLoads, np.ndarray]:
        """The loads and their analytic derivatives by (U_T, U_P, U_R, theta, theta_dot)
        (module docstring); see :meth:`rotorlab.aero.Aerodynamics.load_derivatives`.

        A subclass that overrides :meth:`loads` gets the complex-step default instead (these
        derivatives are those of this class's loads only).
        """
        if type(self).loads is not QuasiSteadyAerodynamics.loads:
            return super().load_derivatives(flow)
        Q = three_quarter_chord_velocity(flow)
        loads = attached_flow_loads(self, flow, Q)  # self.loads(flow), Q computed once
        shape = loads.p_z.shape
        x = flow.x
        U_T, U_P, th, thd = flow.U_T, flow.U_P, flow.theta, flow.theta_dot
        b = flow.semichord
        xa = flow.ac_offset
        b3 = (1.5 - xa) * b
        on = x <= self.tip_loss
        lift = _masked(on)
        D = np.empty((3, 5) + shape)
        D[:, 2] = 0.0  # no load depends on U_R; every other entry is written below
        # p_z
        D[0, 0] = lift(Q + U_T * th + 0.5 * b * thd)
        D[0, 1] = lift(-U_T)
        D[0, 3] = lift(U_T * U_T)
        D[0, 4] = lift(b3 * U_T)
        # p_y: induced drag on the lifting span, profile drag everywhere
        drag = 2.0 * (self.cd0 / self.lift_slope) * U_T
        D[1, 0] = lift(-U_P * th) - drag
        D[1, 1] = lift(U_P - Q - 0.5 * b * thd)
        D[1, 3] = lift(-U_P * U_T)
        D[1, 4] = lift(-b3 * U_P)
        # q_x
        D[2, 0] = lift(b * (xa * (Q + U_T * th) - 0.5 * (1.0 - xa) * b * thd))
        D[2, 1] = lift(-b * xa * U_T)
        D[2, 3] = lift(b * xa * U_T * U_T)
        D[2, 4] = lift(b * b * (xa - 0.5) * (1.0 - xa) * U_T)
        if self.reverse_flow != 1:
            # F D where the flow is reversed: D times a factor F or 1 per node, in place (the
            # values of np.where(reversed, F * D, D) without two more arrays of D's size)
            D *= np.where(loads.reversed, float(self.reverse_flow), 1.0)
        return loads, D


def _full(value: Any, shape: tuple) -> Any:
    """``value`` broadcast to ``shape`` (itself when it has that shape already)."""
    return value if np.shape(value) == shape else broadcast_view(value, shape)


def _masked(on: Any) -> Any:
    """``value -> np.where(on, value, 0.0)``, the identity where ``on`` holds everywhere (no
    tip loss: the same values without the selection)."""
    if np.all(on):
        return lambda value: value
    return lambda value: np.where(on, value, 0.0)


def three_quarter_chord_velocity(flow: SectionFlow) -> Any:
    """Q = U_T theta - U_P + (1 - x_A) b theta_dot: the air's velocity normal to the chord
    at the three-quarter-chord point (by Omega R; Greenberg's quasi-steady downwash)."""
    return (
        flow.U_T * flow.theta - flow.U_P + (1.0 - flow.ac_offset) * flow.semichord * flow.theta_dot
    )


def attached_flow_loads(aero: Any, flow: SectionFlow, Q_c: Any) -> SectionalLoads:
    """The attached-flow loads of the module docstring with the circulatory downwash ``Q_c``.

    ``Q_c = Q`` gives the quasi-steady model; an unsteady model passes the downwash lagged by
    its shed wake (:mod:`rotorlab.aero.unsteady`), a compressible one Q scaled by 1/beta
    (:mod:`rotorlab.aero.compressibility`).  The circulatory lift U_T Q_c acts at the
    aerodynamic centre, the non-circulatory pitch-rate terms (b/2) U_T theta_dot and
    -(1/2)(1 - x_A) b^2 U_T theta_dot are Greenberg's; ``aero`` supplies ``cd0``,
    ``lift_slope``, ``tip_loss`` and ``reverse_flow``.
    """
    x = flow.x
    U_T, U_P, thd = flow.U_T, flow.U_P, flow.theta_dot
    b = flow.semichord
    xa = flow.ac_offset
    lift = _masked(x <= aero.tip_loss)
    p_z = lift(U_T * Q_c + 0.5 * b * U_T * thd)
    induced = lift(-U_P * (Q_c + 0.5 * b * thd))
    p_y = induced - (aero.cd0 / aero.lift_slope) * U_T**2
    q_x = lift(b * (xa * U_T * Q_c - 0.5 * (1.0 - xa) * b * U_T * thd))
    return loads_with_reversed_flow(aero.reverse_flow, flow, p_z, p_y, q_x)


def loads_with_reversed_flow(
    F: int, flow: SectionFlow, p_z: Any, p_y: Any, q_x: Any
) -> SectionalLoads:
    """The loads with the reversed-flow factor F applied where ``flow.reversed``."""
    shape = common_shape(p_z.shape, p_y.shape, q_x.shape, flow.reversed.shape)
    rev = broadcast_view(flow.reversed, shape)
    if F != 1:
        # each load times a factor F where reversed, 1 elsewhere: the values of
        # np.where(rev, F * load, load) with one selection for the three loads
        factor = np.where(rev, float(F), 1.0)
        p_z = p_z * factor
        p_y = p_y * factor
        q_x = q_x * factor
    return SectionalLoads(
        p_z=_full(p_z, shape),
        p_y=_full(p_y, shape),
        q_x=_full(q_x, shape),
        U_T=broadcast_view(flow.U_T, shape),
        U_P=broadcast_view(flow.U_P, shape),
        reversed=rev,
    )
