"""Compressibility of attached flow: local Mach number, Prandtl-Glauert and Karman-Tsien.

A blade section at span x and azimuth psi meets the air at the local Mach number

    M = M_tip |U_T|,   U_T = x + mu sin psi + ...   (M = M_tip (x + mu sin psi), rigid blade)

(M_tip = Omega R / a_sound the tip Mach number in hover, a case parameter; U_T the section's
tangential velocity by Omega R, :class:`~rotorlab.aero.base.SectionFlow`).  Linearised
subsonic theory (Prandtl 1922, Glauert 1928) scales every pressure, hence the lift-curve
slope, by 1/beta, beta = sqrt(1 - M^2).  Karman and Tsien's rule (von Karman 1941; Tsien
1939), Cp = Cp0 / (beta + M^2 Cp0 / (2 (1 + beta))), is the hodograph correction that keeps the
pressure's dependence on its own size; applied to the two surfaces of a thin symmetric
section carrying the mean pressures -+c_l0/2 it gives

    c_l = c_l0 beta / (beta^2 - (m c_l0 / 4)^2),   m = M^2 / (1 + beta),

which tends to Prandtl-Glauert's c_l0 / beta at small lift and grows faster with lift.
Both theories hold only while the flow stays subsonic everywhere on the section, i.e. below
the *critical Mach number* M_cr, where the minimum pressure reaches the sonic value

    Cp*(M) = (2 / (g M^2)) [((2 + (g - 1) M^2) / (g + 1))^(g / (g - 1)) - 1],   g = 1.4.

M_cr follows from the section's incompressible minimum pressure coefficient Cp_min0 by
solving Cp_rule(M) = Cp*(M) (:func:`critical_mach_number`); a local Mach number at or beyond
it is refused by name (:class:`CompressibilityError`): the linearised scaling is no result
there, an airfoil table (:mod:`rotorlab.aero.tables`) is.

The functions take float or complex arrays (complex step: :mod:`rotorlab.aero.base`).

References
----------
H. Glauert, "The effect of compressibility on the lift of an aerofoil", Proc. R. Soc. A 118,
1928.  Th. von Karman, "Compressibility effects in aerodynamics", J. Aeronaut. Sci. 8(9),
1941.  H. S. Tsien, "Two-dimensional subsonic flow of compressible fluids", J. Aeronaut.
Sci. 6(10), 1939.  J. D. Anderson, *Fundamentals of Aerodynamics*, 5th ed., McGraw-Hill,
2011, secs. 11.4-11.6 (the rules and Cp*; Example 11.4: M_cr of the NACA 0012).
J. G. Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., 2006, sec. 7.7.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorlab.errors import InputError

__all__ = [
    "RULES",
    "CompressibilityError",
    "compressible_lift_factor",
    "critical_mach_number",
    "karman_tsien",
    "local_mach",
    "prandtl_glauert",
    "sonic_pressure_coefficient",
]

#: ratio of specific heats of air
GAMMA = 1.4
#: the compressibility rules by name
RULES = ("prandtl-glauert", "karman-tsien")


class CompressibilityError(InputError):
    """A local Mach number at or beyond the critical Mach number of a linearised rule."""


def local_mach(U_T: Any, tip_mach: float) -> Any:
    """M = M_tip |U_T| (analytic: computed from U_T^2 so that the complex step passes)."""
    return tip_mach * np.sqrt(U_T * U_T)


def prandtl_glauert(M: Any) -> Any:
    """beta = sqrt(1 - M^2)."""
    return np.sqrt(1.0 - M * M)


def karman_tsien(cp0: Any, M: Any) -> Any:
    """Cp of the Karman-Tsien rule for the incompressible Cp0 at Mach number M."""
    beta = prandtl_glauert(M)
    return cp0 / (beta + M * M / (1.0 + beta) * cp0 / 2.0)


def sonic_pressure_coefficient(M: Any) -> Any:
    """Cp* where the local flow is sonic for the free-stream Mach number M (isentropic)."""
    g = GAMMA
    return 2.0 / (g * M * M) * (((2.0 + (g - 1.0) * M * M) / (g + 1.0)) ** (g / (g - 1.0)) - 1.0)


def critical_mach_number(cp_min0: float, rule: str = "karman-tsien") -> float:
    """M_cr of a section with incompressible minimum pressure coefficient ``cp_min0`` < 0:
    the root of Cp_rule(M) = Cp*(M) in (0, 1) (Anderson 2011, sec. 11.6)."""
    # start-up: scipy.optimize (~0.2 s) only for a critical Mach number
    from scipy.optimize import brentq

    cp0 = float(cp_min0)
    if not (np.isfinite(cp0) and cp0 < 0.0):
        raise InputError(
            f"cp_min0 must be a negative pressure coefficient, got {cp_min0!r}",
            parameter="cp_min0",
        )
    rule = check_rule(rule)

    def gap(M: float) -> float:
        cp = cp0 / prandtl_glauert(M) if rule == "prandtl-glauert" else karman_tsien(cp0, M)
        return float(cp - sonic_pressure_coefficient(M))

    # the first sign change on a grid brackets the root (Karman-Tsien's Cp has a pole
    # before M = 1, beyond which its sign flips: the root lies below it)
    grid = np.linspace(0.01, 0.999, 999)
    values = np.array([gap(M) for M in grid])
    i = int(np.argmax(values < 0.0))
    return float(brentq(gap, grid[i - 1], grid[i], xtol=1e-15, rtol=1e-15))


def check_rule(rule: Any) -> str:
    """``rule`` as one of :data:`RULES`, or a named error."""
    if rule not in RULES:
        raise InputError(
            f"compressibility rule must be one of {', '.join(RULES)}, got {rule!r}",
            parameter="rule",
        )
    return rule


def compressible_lift_factor(
    M: Any, rule: str, *, critical_mach: float, scaled_lift: Any = 0.0, x: Any = None
) -> Any:
    """c_l / c_l0 of the rule at local Mach number M.

    ``scaled_lift`` is M^2 c_l0 (c_l0 the incompressible lift coefficient; the product stays
    finite where the section's velocity and M vanish), used by Karman-Tsien only.

    Raises
    ------
    CompressibilityError
        Where the real part of M reaches ``critical_mach``, naming the largest M, its span
        station and the limit.
    """
    Mr = np.real(M)
    if np.any(Mr >= critical_mach):
        i = np.unravel_index(int(np.argmax(Mr)), np.shape(Mr))
        where = ""
        if x is not None:
            where = f" at x = {float(np.broadcast_to(x, np.shape(Mr))[i]):.4g}"
        raise CompressibilityError(
            f"local Mach number M = {float(Mr[i]):.4f}{where} is at or beyond the critical "
            f"Mach number {critical_mach:.4f}: the {rule} scaling holds only for subsonic "
            "flow over the whole section; lower tip_mach or mu, or use an airfoil table "
            "(aerodynamics 'table')",
            parameter="tip_mach",
            mach=float(Mr[i]),
            critical_mach=float(critical_mach),
        )
    beta = prandtl_glauert(M)
    if rule == "prandtl-glauert":
        return 1.0 / beta
    m_cl0 = scaled_lift / (1.0 + beta)
    return beta / (beta * beta - (m_cl0 / 4.0) ** 2)
