"""The first flap mode used by the trim (seed Eq. 16: w = R eta_1(x) g_1(psi)).

A flap mode supplies its rotating frequency nu (per rev), its shape eta(x) with slope and
curvature (1 at the tip), and the blade mass distribution m(x) (by m0) that weights the
generalised mass M = int m eta^2 dx and the flap inertia I_b = int m x^2 dx of the Lock
number.  :class:`RigidFlapMode` is the textbook rigid blade (eta = x); :class:`BladeFlapMode`
wraps the first rotating flap mode of a :class:`rotorlab.blade.base.Blade`.
"""

from __future__ import annotations

import functools
import weakref
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import attrs
import numpy as np
from numpy.polynomial import Chebyshev

from rotorlab._checks import check_int
from rotorlab._fields import option
from rotorlab._gauss import gauss_legendre
from rotorlab.blade.modes import MAX_BASIS
from rotorlab.errors import InputError

__all__ = ["BladeFlapMode", "FlapMode", "RigidFlapMode", "flap_mode_of"]

_GAUSS_POINTS = 48
#: Largest rotating flap frequency accepted, per rev (a blade's first flap mode is 1-1.2;
#: the bound only keeps nu^2 and the step counts it calls for finite).
MAX_FREQUENCY = 1000.0


class FlapMode(ABC):
    """One rotating flap mode: frequency, shape and mass weighting."""

    frequency: float
    rigid: bool = False

    @abstractmethod
    def shape(self, x: np.ndarray, d: int = 0) -> np.ndarray:
        """eta(x) (d = 0), eta'(x) (d = 1) or eta''(x) (d = 2), same shape as ``x``."""

    def mass(self, x: np.ndarray) -> np.ndarray:
        """Mass per length m(x) / m0 (uniform blade: 1)."""
        return np.ones_like(np.asarray(x, dtype=float))

    def _integral(self, f) -> float:
        t, w = gauss_legendre(_GAUSS_POINTS)
        x = 0.5 * (t + 1.0)
        return float(0.5 * np.sum(w * f(x)))

    @property
    def generalised_mass(self) -> float:
        """M = int_0^1 m eta^2 dx."""
        return self._integral(lambda x: self.mass(x) * self.shape(x) ** 2)

    @property
    def flap_inertia(self) -> float:
        """I_b / (m0 R^3) = int_0^1 m x^2 dx (the inertia in the Lock number)."""
        return self._integral(lambda x: self.mass(x) * x**2)


@attrs.frozen
class RigidFlapMode(FlapMode):
    """Rigid, spring-restrained flapping blade: eta = x, eta' = 1, eta'' = 0, frequency nu.

    With uniform unit mass the generalised mass is 1/3 and the flap equation is the
    textbook ``g'' + nu^2 g = gamma int_0^1 x (L / (rho a c (Omega R)^2)) dx``
    (Johnson, *Helicopter Theory*, ch. 5 and sec. 9.4 for nu != 1).

    Parameters
    ----------
    frequency : float
        Rotating flap frequency nu, per rev (1 for a centrally hinged blade), 0 < nu <= 1000.
    """

    rigid: ClassVar[bool] = True

    frequency: float = option(
        1.0,
        kind="frequency",
        low=0.0,
        high=MAX_FREQUENCY,
        low_open=True,
        doc="rotating flap frequency nu, per rev",
    )

    def shape(self, x: np.ndarray, d: int = 0) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if d == 0:
            return x.copy()
        if d == 1:
            return np.ones_like(x)
        if d == 2:
            return np.zeros_like(x)
        raise InputError(f"derivative order d must be 0, 1 or 2, got {d!r}")


class BladeFlapMode(FlapMode):
    """Flap mode ``index`` of ``blade.rotating_modes(flap=index + 1, lag=0, torsion=0)``.

    Parameters
    ----------
    blade : rotorlab.blade.base.Blade
        The blade (its rotating modes are cached on the blade).
    index : int
        Mode number, 0 for the first (fundamental) flap mode the seed's trim uses.
    basis : int
        Non-rotating modes in the Galerkin expansion (paper: 5).
    """

    def __init__(self, blade: Any, index: int = 0, basis: int = 5) -> None:
        self.index = check_int("index", index, minimum=0)
        self.basis = check_int("basis", basis, minimum=1, maximum=MAX_BASIS)
        if float(getattr(blade, "hub_offset", 0.0)) != 0.0:
            raise InputError(
                "the trim assumes e_1 = 0 (seed section 4.1); blade.hub_offset = "
                f"{blade.hub_offset!r}"
            )
        if float(getattr(blade, "precone", 0.0)) != 0.0:
            raise InputError(
                "the trim's flap equation assumes no precone (seed section 4.1: beta_p = 0); "
                f"blade.precone = {blade.precone!r}"
            )
        self.blade = blade
        modes = blade.rotating_modes(flap=self.index + 1, lag=0, torsion=0, basis=self.basis)
        self._family = modes.flap
        self.frequency = float(modes.flap.frequencies[self.index])

        # Chebyshev interpolants (degree 48 on [0, 1]) of eta, eta', eta'' from the blade's
        # exact shapes: the mode is a combination of cantilever modes (entire functions),
        # so the interpolants agree with them to ~1e-13 and are ~50x cheaper to evaluate.
        # The trailing coefficients below 1e-14 of the largest (the rounding plateau,
        # degree ~25 on: they change the values by ~1e-13) are dropped, halving the cost.
        self._cheb = []
        for d in (0, 1, 2):
            cheb = Chebyshev.interpolate(self._exact(d), deg=48, domain=[0.0, 1.0])
            self._cheb.append(cheb.trim(1e-14 * float(np.max(np.abs(cheb.coef)))))

    def _exact(self, d: int):
        def f(x: np.ndarray) -> np.ndarray:
            x = np.asarray(x, dtype=float)
            return self._family.shape(x.ravel(), d)[self.index].reshape(x.shape)

        return f

    def shape(self, x: np.ndarray, d: int = 0) -> np.ndarray:
        if d not in (0, 1, 2):
            raise InputError(f"derivative order d must be 0, 1 or 2, got {d!r}")
        return self._cheb[d](np.asarray(x, dtype=float))

    def mass(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        return np.asarray(self.blade.mass_per_length(x.ravel()), dtype=float).reshape(x.shape)

    @functools.cached_property
    def generalised_mass(self) -> float:
        """M = int_0^1 m eta^2 dx, computed once (the blade and its mode do not change; every
        trim of a sweep reads it)."""
        return FlapMode.generalised_mass.fget(self)

    @property
    def flap_inertia(self) -> float:
        """The blade's I_b / (m0 R^3) (:meth:`rotorlab.blade.Blade.flap_inertia`)."""
        return float(self.blade.flap_inertia())

    def __repr__(self) -> str:
        name = type(self.blade).__name__
        return f"BladeFlapMode({name}, index={self.index}, nu={self.frequency:.6g})"


_BLADE_MODES: weakref.WeakKeyDictionary[Any, BladeFlapMode] = weakref.WeakKeyDictionary()


def flap_mode_of(case: Any, flap_mode: Any = None) -> FlapMode:
    """The flap mode a trim uses: ``flap_mode`` if given, else the blade's first mode."""
    if flap_mode is not None:
        if not isinstance(flap_mode, FlapMode):
            raise InputError(
                "flap_mode must be a rotorlab.trim.FlapMode (e.g. RigidFlapMode(frequency=1.15)),"
                f" got {flap_mode!r}"
            )
        return flap_mode
    blade = case.blade
    try:
        cached = _BLADE_MODES.get(blade)
    except TypeError:  # blade not weak-referenceable / hashable
        return BladeFlapMode(blade)
    if cached is None:
        cached = BladeFlapMode(blade)
        try:
            _BLADE_MODES[blade] = cached
        except TypeError:
            pass
    return cached
