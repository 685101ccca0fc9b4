"""A prescribed operating point: the controls and inflow a model is linearised at, without
a trim (for parameter studies at fixed controls and for tests with closed-form answers)."""

from __future__ import annotations

import math
from typing import Any

import attrs

from rotorlab._checks import check_range, check_scalar
from rotorlab.aero.pitch import PitchSchedule
from rotorlab.inflow.base import InflowState

__all__ = ["OperatingPoint"]


@attrs.frozen(kw_only=True)
class OperatingPoint:
    """What an aeroelastic model reads from a trim: advance ratio, control pitch, inflow.

    A :class:`~rotorlab.trim.TrimResult` is one; this class prescribes them directly.

    Attributes
    ----------
    mu : float
        Advance ratio.
    pitch : rotorlab.aero.PitchSchedule
        Collective, cyclic and higher-harmonic pitch (rad).
    inflow_state : rotorlab.inflow.InflowState
        lambda(x, psi) = lambda_0 + x (lambda_c cos psi + lambda_s sin psi), positive down.
    alpha_R, C_T : float
        Disk tilt (rad) and thrust coefficient (used only to recompute another inflow
        model's distribution).
    """

    mu: float
    pitch: Any
    inflow_state: Any
    alpha_R: float = 0.0
    C_T: float = 0.0

    @classmethod
    def prescribed(
        cls,
        *,
        mu: float = 0.0,
        theta_0: float = 0.0,
        theta_1c: float = 0.0,
        theta_1s: float = 0.0,
        lambda_0: float = 0.0,
        lambda_c: float = 0.0,
        lambda_s: float = 0.0,
        higher_harmonic: Any = None,
        alpha_R: float = 0.0,
        C_T: float = 0.0,
    ) -> OperatingPoint:
        """An operating point from plain numbers (angles in rad)."""
        mu = check_range("mu", mu, 0.0, 1.0)
        pitch = PitchSchedule(
            theta_0=check_range("theta_0", theta_0, -1.0, 1.0),
            theta_1c=check_range("theta_1c", theta_1c, -1.0, 1.0),
            theta_1s=check_range("theta_1s", theta_1s, -1.0, 1.0),
            higher_harmonic=higher_harmonic,
        )
        lambda_0 = check_scalar("lambda_0", lambda_0)
        alpha_R = check_scalar("alpha_R", alpha_R)
        state = InflowState(
            lambda_0=lambda_0,
            lambda_c=check_scalar("lambda_c", lambda_c),
            lambda_s=check_scalar("lambda_s", lambda_s),
            lambda_i=lambda_0 - mu * math.tan(alpha_R),
            mu=mu,
            alpha_R=alpha_R,
        )
        return cls(mu=mu, pitch=pitch, inflow_state=state, alpha_R=alpha_R, C_T=C_T)
