"""The :class:`Blade` interface: sectional properties along the span, and rotating modes.

A blade model is an attrs class whose fields are its options (:func:`rotorlab.option`),
overrides one hook, :meth:`Blade.sections` (the nondimensional sectional properties at given
span stations), and provides the attributes ``name``, ``hub_offset`` and ``precone``
(:attr:`Blade.requires`, checked by the registry) and optionally ``reference``.  Everything
else -- centrifugal tension, the rotating uncoupled modes and their integrals -- is built on
that hook here and in :mod:`rotorlab.blade.modes`.

Register a new blade model in the entry-point group ``rotorlab.blades``.

References
----------
Seed paper, section 3.1 (modal substitution) and section 4.1 (e); ``docs/theory/blade.md``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import Spec
from rotorlab._gauss import gauss_legendre
from rotorlab.blade.modes import check_mode_request, first_frequency_scale, solve_rotating_modes
from rotorlab.blade.sections import FAMILY_STIFFNESS, Sections
from rotorlab.blade.sections import span_stations as _span
from rotorlab.errors import InputError

if TYPE_CHECKING:  # pragma: no cover
    from rotorlab.blade.modes import RotatingModes

__all__ = ["FAMILY_STIFFNESS", "TARGET_FREQUENCY", "Blade", "ReferenceScales"]

#: Gauss-Legendre points per segment used for the tension integral.
_TENSION_POINTS = 24
#: Gauss-Legendre points per segment of the flap inertia and the reference chord.
_INERTIA_POINTS = 48
_CHORD_POINTS = 64
#: A target first rotating frequency of :meth:`Blade.with_rotating_frequencies`.
TARGET_FREQUENCY = Spec(
    "frequency", 0.0, 100.0, low_open=True, doc="target first rotating frequency, per rev"
)


@attrs.frozen(kw_only=True)
class ReferenceScales:
    """The dimensional scales a blade was made nondimensional with (SI units).

    Attributes
    ----------
    radius : float
        R, m.
    rotor_speed : float
        Omega, rad/s.
    mass_per_length : float
        m0, kg/m.
    """

    radius: float
    rotor_speed: float
    mass_per_length: float

    @property
    def stiffness(self) -> float:
        """m0 Omega^2 R^4, N m^2 (the unit of EI and GJ)."""
        return self.mass_per_length * self.rotor_speed**2 * self.radius**4

    @property
    def inertia(self) -> float:
        """m0 R^2, kg m (the unit of I_m2, I_m3 per length)."""
        return self.mass_per_length * self.radius**2

    @property
    def tension(self) -> float:
        """m0 Omega^2 R^2, N (the unit of the centrifugal tension)."""
        return self.mass_per_length * self.rotor_speed**2 * self.radius**2


class Blade(ABC):
    """A rotor blade: nondimensional sectional properties as functions of the span coordinate.

    The span coordinate ``x = x0 / l`` runs over the elastic length from the blade root
    (x = 0, at the hub offset e1 from the axis of rotation) to the tip (x = 1); the radial
    station is ``r / R = e1 + (1 - e1) x`` (:meth:`radial_position`).

    Subclasses are attrs classes whose fields are their options, implement
    :meth:`sections` and provide the attributes (what the rest of rotorlab reads, checked by
    the registry: :attr:`requires`)

    ``name`` : str (class attribute)
        The registry name, written to case files.
    ``hub_offset`` : float
        e1 / R, 0 <= e1 < 1 (paper: 0): the rotating modes and the equations of motion;
        the trim refuses e1 != 0.
    ``precone`` : float
        beta_p, rad (paper: 0): the equations of motion; the trim refuses beta_p != 0.

    and optionally ``reference`` (:class:`ReferenceScales` or None: the dimensional scales,
    when the blade was built from dimensional data).
    """

    name: ClassVar[str] = "blade"
    #: What the rest of rotorlab reads from every blade besides the hook (checked by the
    #: registry): attribute -> why.
    requires: ClassVar[dict[str, str]] = {
        "name": "the blade's name, written to case files",
        "hub_offset": "e1 / R: the rotating modes and the equations of motion",
        "precone": "beta_p, rad: the equations of motion (the trim refuses beta_p != 0)",
    }
    hub_offset: float
    precone: float
    reference: ReferenceScales | None = None

    # -- the hook -------------------------------------------------------------------------
    @abstractmethod
    def sections(self, x: np.ndarray) -> Sections:
        """Sectional properties at the span stations ``x`` (nondimensional, 0 <= x <= 1)."""

    def breakpoints(self) -> np.ndarray:
        """Stations where the properties may have kinks (quadrature splits there).

        Default: the blade ends only, ``[0, 1]``.
        """
        return np.array([0.0, 1.0])

    # -- derived geometry -----------------------------------------------------------------
    @property
    def radius(self) -> float:
        """R / R = 1 (the nondimensional radius; the dimensional one is in ``reference``)."""
        return 1.0

    @property
    def length(self) -> float:
        """Elastic length l / R = 1 - e1."""
        return 1.0 - float(self.hub_offset)

    def radial_position(self, x: np.ndarray) -> np.ndarray:
        """r / R = e1 + l x at span stations ``x``."""
        return self.hub_offset + self.length * np.asarray(x, dtype=float)

    # -- convenience accessors (each a function of the span coordinate) -------------------
    def mass_per_length(self, x: np.ndarray) -> np.ndarray:
        """m(x) / m0."""
        return self.sections(_span(x)).mass

    def flap_stiffness(self, x: np.ndarray) -> np.ndarray:
        """EI_3(x) / (m0 Omega^2 R^4) (out-of-plane bending)."""
        return self.sections(_span(x)).flap_stiffness

    def lag_stiffness(self, x: np.ndarray) -> np.ndarray:
        """EI_2(x) / (m0 Omega^2 R^4) (in-plane bending)."""
        return self.sections(_span(x)).lag_stiffness

    def torsion_stiffness(self, x: np.ndarray) -> np.ndarray:
        """GJ(x) / (m0 Omega^2 R^4)."""
        return self.sections(_span(x)).torsion_stiffness

    def tension(self, x: np.ndarray) -> np.ndarray:
        """Centrifugal tension T(x) / (m0 Omega^2 R^2) at zero deflection.

        ``T(x) = l * integral_x^1 m(s) (e1 + l s) ds`` (axial equilibrium ``T' + p_xI = 0``
        with ``p_xI = m Omega^2 r`` and ``T(1) = 0``), evaluated by Gauss-Legendre quadrature
        on each segment between :meth:`breakpoints` (exact for piecewise polynomial m of
        degree <= 2 * 24 - 2).
        """
        x = _span(x)
        flat = np.atleast_1d(x).ravel()
        bp = self.breakpoints()
        t, w = gauss_legendre(_TENSION_POINTS)
        # segment [max(x, a), max(x, b)] for every station and every segment [a, b]
        lo = np.maximum(flat[:, None], bp[None, :-1])
        hi = np.maximum(flat[:, None], bp[None, 1:])
        half = (hi - lo) / 2.0
        s = (lo + hi)[..., None] / 2.0 + half[..., None] * t
        m = self.sections(s.ravel()).mass.reshape(s.shape)
        integrand = m * (self.hub_offset + self.length * s)
        out = self.length * np.sum(integrand * w * half[..., None], axis=(-1, -2))
        return out.reshape(np.shape(x))

    def flap_inertia(self) -> float:
        """I_b / (m0 R^3) = int_0^l m x0^2 dx0: the flapping inertia about the blade root,
        which defines the Lock number gamma = rho_A a c R^4 / I_b (the one I_b of rotorlab:
        the equations of motion and the trim read it here).  Gauss-Legendre on each segment
        between :meth:`breakpoints` (exact for piecewise polynomial m of degree <= 93)."""
        cache = _cache_of(self)
        if "flap_inertia" not in cache:
            t, w = gauss_legendre(_INERTIA_POINTS)
            bp = np.asarray(self.breakpoints(), dtype=float)
            ell = self.length
            total = 0.0
            for a, b in zip(bp[:-1], bp[1:], strict=True):
                x = 0.5 * (a + b) + 0.5 * (b - a) * t
                m = self.sections(x).mass
                total += 0.5 * (b - a) * float(np.sum(w * m * (ell * x) ** 2)) * ell
            cache["flap_inertia"] = total
        return cache["flap_inertia"]

    @property
    def reference_chord(self) -> float:
        """Thrust-weighted chord c_ref / R = int c r^2 dr / int r^2 dr over the blade (the
        chord of a uniform blade): it defines the Lock number and the solidity."""
        cache = _cache_of(self)
        if "reference_chord" not in cache:
            t, w = gauss_legendre(_CHORD_POINTS)
            total, weight = 0.0, 0.0
            bp = np.asarray(self.breakpoints(), dtype=float)
            for a, b in zip(bp[:-1], bp[1:], strict=True):
                x = 0.5 * (a + b) + 0.5 * (b - a) * t
                r = self.radial_position(x)
                c = self.sections(x).chord
                total += float(np.sum(w * c * r**2)) * 0.5 * (b - a)
                weight += float(np.sum(w * r**2)) * 0.5 * (b - a)
            cache["reference_chord"] = total / weight
        return cache["reference_chord"]

    # -- a blade from target frequencies -------------------------------------------------
    def with_rotating_frequencies(
        self,
        *,
        basis: int = 5,
        flap: float | None = None,
        lag: float | None = None,
        torsion: float | None = None,
    ) -> Blade:
        """This blade with the stiffness of each family given scaled so that its first
        rotating frequency (Galerkin over ``basis`` non-rotating modes: give the analysis's
        basis) is the target, per rev; the other families and every other sectional value
        are kept.  The one "blade from target frequencies" of rotorlab (sweeps of
        ``lag_frequency``, case files, ``rotorlab modes --set lag_frequency=``).

        The base implementation scales the family's stiffness distribution by one factor
        (:meth:`scale_stiffness`; the frequency grows monotonically with it, Rayleigh
        quotient, so the factor is unique) found by a bracketed root search;
        :class:`~rotorlab.blade.UniformBlade` inverts its stiffnesses directly (the same
        search), :class:`~rotorlab.blade.RigidBlade` sets its frequencies.

        Raises
        ------
        InputError
            A target outside what any stiffness gives, or a blade that cannot scale its
            stiffness (named).
        """
        out: Blade = self
        for family, target in _targets(flap=flap, lag=lag, torsion=torsion).items():
            out = first_frequency_scale(out, family, target, basis)
        return out

    def scale_stiffness(self, family: str, factor: float) -> Blade:
        """This blade with the stiffness of ``family`` (``"flap"``, ``"lag"``,
        ``"torsion"``) multiplied by ``factor`` everywhere (what
        :meth:`with_rotating_frequencies` varies).  The default refuses by name: a blade
        model that can implements it."""
        raise InputError(
            f"{type(self).__name__} cannot be rebuilt from target frequencies: it does not "
            f"scale its {family} stiffness (implement Blade.scale_stiffness or "
            "Blade.with_rotating_frequencies)",
            parameter=f"{family}_frequency",
        )

    # -- rotating modes -------------------------------------------------------------------
    def rotating_modes(
        self,
        flap: int = 2,
        lag: int = 2,
        torsion: int = 2,
        basis: int = 5,
        *,
        quadrature: int | None = None,
        speed_ratio: float = 1.0,
    ) -> RotatingModes:
        """Rotating uncoupled flap, lag and torsion modes by Galerkin's method (cached).

        Parameters
        ----------
        flap, lag, torsion
            Number of modes kept in each family (each <= ``basis``; 0 allowed).
        basis
            Number of non-rotating uniform-beam modes in each Galerkin expansion
            (paper: 5).
        quadrature
            Gauss-Legendre points over the span (default ``max(96, 12 * basis)``, split at
            :meth:`breakpoints`).
        speed_ratio
            Rotor speed over the nominal speed Omega the blade is nondimensionalised with
            (1 = nominal); frequencies are then per rev of the nominal speed.  Used by the
            fan diagram.

        Returns
        -------
        RotatingModes
            ``.flap``, ``.lag``, ``.torsion`` mode families.  The same object is returned
            for the same arguments.
        """
        flap, lag, torsion, basis, quadrature, speed_ratio = check_mode_request(
            flap, lag, torsion, basis, quadrature, speed_ratio
        )
        key = (flap, lag, torsion, basis, quadrature, speed_ratio)
        cache = _cache_of(self)
        if key not in cache:
            cache[key] = solve_rotating_modes(
                self,
                flap=flap,
                lag=lag,
                torsion=torsion,
                basis=basis,
                quadrature=quadrature,
                speed_ratio=speed_ratio,
            )
        return cache[key]


def _targets(**given: Any) -> dict[str, float]:
    """The target frequencies given (not None), checked against :data:`TARGET_FREQUENCY`."""
    return {
        family: TARGET_FREQUENCY.convert(f"{family}_frequency", value)
        for family, value in given.items()
        if value is not None
    }


def _cache_of(blade: Any) -> dict:
    """The per-instance result cache (created on first use, also for frozen attrs classes)."""
    cache = getattr(blade, "_cache", None)
    if cache is None:
        cache = {}
        try:
            object.__setattr__(blade, "_cache", cache)
        except (AttributeError, TypeError):  # pragma: no cover - blade without a slot for it
            pass
    return cache
