"""A blade with uniform sectional properties along the span (the seed paper's blades).

Three ways to build one:

* :meth:`UniformBlade.nondimensional` (or the class itself): nondimensional stiffnesses
  EI / (m0 Omega^2 R^4) and the further sectional parameters as keywords;
* :meth:`UniformBlade.from_dimensional`: pint quantities in any consistent units
  (ft, rpm, slug, lbf ...), converted once;
* :meth:`UniformBlade.from_rotating_frequencies`: the stiffnesses that give target first
  rotating frequencies (per rev), e.g. the paper's soft-in-plane blade
  ``from_rotating_frequencies(flap=1.125, lag=0.732, torsion=3.176)``.

Default sectional values (the paper leaves them open, ``docs/theory/blade.md`` section 5):
chordwise mass radius of gyration k_m2 / R = 0.025 (I_m2 = k_m2^2), thickness-wise
k_m1 / R = 0 (I_m3 = 0, thin section), polar radius of gyration of the area
k_A = 1.5 k_m = 0.0375 R, chord c / R = 2 b / R = 0.055, offsets, pretwist, hub offset and
precone zero.
"""

from __future__ import annotations

import difflib
import math
from functools import lru_cache
from typing import Any, ClassVar

import attrs
import numpy as np
import scipy.linalg
from scipy.optimize import brentq

from rotorlab._checks import check_int, check_scalar
from rotorlab._fields import option
from rotorlab.blade.base import Blade, ReferenceScales, _span, _targets
from rotorlab.blade.modes import Quadrature, _family_matrices
from rotorlab.blade.sections import (
    FAMILY_STIFFNESS,
    SECTION_FIELDS,
    SECTION_SPECS,
    Sections,
    validate_sections,
)
from rotorlab.errors import InputError

__all__ = ["UniformBlade", "DEFAULT_SECTION"]

#: Documented defaults of the sectional parameters the seed paper does not give.
DEFAULT_SECTION: dict[str, float] = {
    "mass": 1.0,
    "I_m2": 0.025**2,
    "I_m3": 0.0,
    "k_A": 1.5 * 0.025,
    "X_I": 0.0,
    "X_A": 0.0,
    "X_II": 0.0,
    "pretwist": 0.0,
    "chord": 2 * 0.0275,
}


def _section_value(owner: str, name: str, value: Any) -> float:
    """One sectional value, checked against :data:`~rotorlab.blade.sections.SECTION_SPECS`
    (its messages name the property and its reference)."""
    if isinstance(value, bool | str | bytes):
        raise InputError(f"{owner}.{name} must be a real number, got {value!r}", parameter=name)
    try:
        x = float(np.asarray(value, dtype=float))
    except (TypeError, ValueError) as exc:
        raise InputError(
            f"{owner}.{name} must be a real number, got {value!r}", parameter=name
        ) from exc
    validate_sections({name: x}, owner=owner)
    return x


def _section_field(name: str, default: Any = attrs.NOTHING) -> Any:
    spec = SECTION_SPECS[name]
    return option(
        default,
        kind=spec.kind,
        low=spec.low,
        high=spec.high,
        low_open=spec.low_open,
        high_open=spec.high_open,
        doc=spec.doc,
        check=_section_value,
    )


@attrs.frozen(kw_only=True)
class UniformBlade(Blade):
    """Uniform blade, nondimensional parameters (lengths / R, frequencies / Omega, mass / m0).

    Attributes
    ----------
    flap_stiffness : float
        EI_3 / (m0 Omega^2 R^4), out-of-plane bending stiffness (> 0).
    lag_stiffness : float
        EI_2 / (m0 Omega^2 R^4), in-plane bending stiffness (> 0).
    torsion_stiffness : float
        GJ / (m0 Omega^2 R^4) (> 0).
    mass : float
        m / m0 (default 1: m0 is the blade's mass per length).
    I_m2 : float
        Chordwise mass moment of inertia per length, int rho eta^2 dA / (m0 R^2)
        (default 0.025^2).
    I_m3 : float
        Thickness-wise mass moment of inertia per length, int rho zeta^2 dA / (m0 R^2)
        (default 0).
    k_A : float
        Polar radius of gyration of the cross-sectional area / R (default 0.0375).
    X_I, X_A, X_II : float
        Mass-centre, aerodynamic-centre and tension-centre offsets ahead of the elastic
        axis / R (default 0; ``|X| <= chord``).
    pretwist : float
        Built-in twist theta_B, rad, linear from 0 at the root to ``pretwist`` at the tip
        (default 0).  Not used by the uncoupled modes (zero pitch and twist, as the paper).
    chord : float
        c / R = 2 b / R (default 0.055, the paper's b / R = 0.0275).
    hub_offset : float
        e1 / R, 0 <= e1 < 0.9 (default 0).
    precone : float
        beta_p, rad, ``|beta_p| <= 0.35`` (default 0).
    reference : ReferenceScales or None
        Dimensional scales when built by :meth:`from_dimensional`.
    """

    name: ClassVar[str] = "uniform"

    flap_stiffness: float = _section_field("flap_stiffness")
    lag_stiffness: float = _section_field("lag_stiffness")
    torsion_stiffness: float = _section_field("torsion_stiffness")
    mass: float = _section_field("mass", DEFAULT_SECTION["mass"])
    I_m2: float = _section_field("I_m2", DEFAULT_SECTION["I_m2"])
    I_m3: float = _section_field("I_m3", DEFAULT_SECTION["I_m3"])
    k_A: float = _section_field("k_A", DEFAULT_SECTION["k_A"])
    X_I: float = _section_field("X_I", DEFAULT_SECTION["X_I"])
    X_A: float = _section_field("X_A", DEFAULT_SECTION["X_A"])
    X_II: float = _section_field("X_II", DEFAULT_SECTION["X_II"])
    pretwist: float = _section_field("pretwist", DEFAULT_SECTION["pretwist"])
    chord: float = _section_field("chord", DEFAULT_SECTION["chord"])
    hub_offset: float = option(
        0.0, kind="length", low=0.0, high=0.9, high_open=True, doc="hub offset e1 / R"
    )
    precone: float = option(0.0, kind="angle", low=-0.35, high=0.35, doc="precone beta_p")
    reference: ReferenceScales | None = option(
        None,
        kind="any",
        is_option=False,
        eq=False,
        doc="dimensional scales (radius, rotor speed, m0) of a blade built from them",
    )
    _cache: dict = attrs.field(init=False, factory=dict, repr=False, eq=False, hash=False)

    def __attrs_post_init__(self) -> None:
        validate_sections(
            {k: getattr(self, k) for k in SECTION_FIELDS if k not in ("mass",)},
            owner=type(self).__name__,
        )

    # -- the Blade hook -------------------------------------------------------------------
    def sections(self, x: np.ndarray) -> Sections:
        """Uniform sectional properties at stations ``x`` (pretwist linear in x)."""
        x = np.asarray(x, dtype=float)
        full = {k: np.full(x.shape, float(getattr(self, k))) for k in SECTION_FIELDS}
        full["pretwist"] = self.pretwist * x
        return Sections(x=x, **full)

    def tension(self, x: np.ndarray) -> np.ndarray:
        """T / (m0 Omega^2 R^2) = m l [e1 (1 - x) + l (1 - x^2) / 2] (closed form)."""
        x = _span(x)
        ell = self.length
        return self.mass * ell * (self.hub_offset * (1.0 - x) + ell * (1.0 - x * x) / 2.0)

    # -- constructors ---------------------------------------------------------------------
    @classmethod
    def nondimensional(
        cls,
        flap_stiffness: float,
        lag_stiffness: float,
        torsion_stiffness: float,
        **sectional: Any,
    ) -> UniformBlade:
        """A uniform blade from nondimensional parameters.

        Parameters
        ----------
        flap_stiffness, lag_stiffness, torsion_stiffness
            EI_3, EI_2, GJ over m0 Omega^2 R^4.
        **sectional
            Any further attribute of :class:`UniformBlade` (``I_m2``, ``I_m3``, ``k_A``,
            ``X_I``, ``X_A``, ``X_II``, ``pretwist``, ``chord``, ``hub_offset``,
            ``precone``, ``mass``), with the documented defaults.
        """
        _known(sectional, cls)
        return cls(
            flap_stiffness=flap_stiffness,
            lag_stiffness=lag_stiffness,
            torsion_stiffness=torsion_stiffness,
            **sectional,
        )

    @classmethod
    def from_dimensional(
        cls,
        *,
        radius: Any,
        rotor_speed: Any,
        mass_per_length: Any,
        EI_flap: Any,
        EI_lag: Any,
        GJ: Any,
        I_m2: Any = None,
        I_m3: Any = None,
        k_A: Any = None,
        chord: Any = None,
        X_I: Any = 0.0,
        X_A: Any = 0.0,
        X_II: Any = 0.0,
        pretwist: Any = 0.0,
        hub_offset: Any = 0.0,
        precone: Any = 0.0,
    ) -> UniformBlade:
        """A uniform blade from dimensional data (pint quantities, converted once).

        Plain numbers are taken in SI units (m, rad/s, kg/m, N m^2, kg m, rad).

        Parameters
        ----------
        radius
            R, length.
        rotor_speed
            Omega, angular velocity (rpm, rad/s ...).
        mass_per_length
            m, mass / length (kg/m, slug/ft ...); becomes the mass unit m0.
        EI_flap, EI_lag, GJ
            EI_3, EI_2, GJ, force x length^2 (N m^2, lbf ft^2 ...).
        I_m2, I_m3
            Mass moments of inertia per length, mass x length (kg m^2 / m); default: the
            nondimensional defaults times m0 R^2.
        k_A
            Polar radius of gyration of the area, length; default 0.0375 R.
        chord
            c, length; default 0.055 R.
        X_I, X_A, X_II
            Offsets ahead of the elastic axis, length.
        pretwist, precone
            Angles (rad, deg ...).
        hub_offset
            e1, length.
        """
        # start-up: pint (~0.7 s to import) only for a blade built from quantities
        from rotorlab.units import magnitude

        r = magnitude(radius, "radius", "m")
        om = magnitude(rotor_speed, "rotor_speed", "rad/s")
        m0 = magnitude(mass_per_length, "mass_per_length", "kg/m")
        for name, v in (("radius", r), ("rotor_speed", om), ("mass_per_length", m0)):
            if not (np.isscalar(v) and np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be a finite scalar > 0, got {v!r}")
        ref = ReferenceScales(radius=r, rotor_speed=om, mass_per_length=m0)

        def length(v: Any, name: str) -> float:
            return magnitude(v, name, "m") / r

        kw: dict[str, Any] = {
            "flap_stiffness": magnitude(EI_flap, "EI_flap", "N*m**2") / ref.stiffness,
            "lag_stiffness": magnitude(EI_lag, "EI_lag", "N*m**2") / ref.stiffness,
            "torsion_stiffness": magnitude(GJ, "GJ", "N*m**2") / ref.stiffness,
            "X_I": length(X_I, "X_I"),
            "X_A": length(X_A, "X_A"),
            "X_II": length(X_II, "X_II"),
            "pretwist": magnitude(pretwist, "pretwist", "rad"),
            "precone": magnitude(precone, "precone", "rad"),
            "hub_offset": length(hub_offset, "hub_offset"),
        }
        if I_m2 is not None:
            kw["I_m2"] = magnitude(I_m2, "I_m2", "kg*m") / ref.inertia
        if I_m3 is not None:
            kw["I_m3"] = magnitude(I_m3, "I_m3", "kg*m") / ref.inertia
        if k_A is not None:
            kw["k_A"] = length(k_A, "k_A")
        if chord is not None:
            kw["chord"] = length(chord, "chord")
        return cls(reference=ref, **kw)

    @classmethod
    def from_rotating_frequencies(
        cls,
        flap: float,
        lag: float,
        torsion: float,
        *,
        basis: int = 5,
        **sectional: Any,
    ) -> UniformBlade:
        """The uniform blade whose first rotating frequencies are the targets (per rev).

        Each stiffness (EI_3 from ``flap``, EI_2 from ``lag``, GJ from ``torsion``) is found
        by a bracketed root search on the first Galerkin eigenvalue of its family with the
        same ``basis`` that :meth:`rotating_modes` uses, so that
        ``blade.rotating_modes(basis=basis)`` reproduces the targets to ~1e-12.  The
        frequency grows monotonically with the stiffness (Rayleigh quotient), so the root is
        unique.

        Parameters
        ----------
        flap, lag, torsion
            Target first rotating frequencies per rev (paper, soft in-plane: 1.125, 0.732,
            3.176; stiff in-plane: lag 1.417).
        basis
            Galerkin basis size (paper: 5).
        **sectional
            Further sectional parameters, as :meth:`nondimensional`.

        Raises
        ------
        InputError
            When a target is below what a vanishing stiffness gives (the centrifugal
            frequency: flap 1 per rev, lag 0, torsion sqrt((I_m2 - I_m3)/(I_m2 + I_m3))
            for e1 = 0 without k_A) or above what any stiffness up to 1e8 gives.
        """
        _known(sectional, cls)
        trial = cls(flap_stiffness=1.0, lag_stiffness=1.0, torsion_stiffness=1.0, **sectional)
        targets = {}
        for family, target in {"flap": flap, "lag": lag, "torsion": torsion}.items():
            value = check_scalar(family, target)
            if value <= 0:
                raise InputError(f"target {family} frequency must be > 0 per rev, got {value!r}")
            targets[family] = value
        return _with_frequencies(trial, basis, targets)

    def with_rotating_frequencies(
        self,
        *,
        basis: int = 5,
        flap: float | None = None,
        lag: float | None = None,
        torsion: float | None = None,
    ) -> UniformBlade:
        """This blade with the stiffness of each family given found (as in
        :meth:`from_rotating_frequencies`, on ``basis``) so that its first rotating
        frequency is the target; everything else kept (see
        :meth:`rotorlab.blade.Blade.with_rotating_frequencies`)."""
        return _with_frequencies(self, basis, _targets(flap=flap, lag=lag, torsion=torsion))

    def scale_stiffness(self, family: str, factor: float) -> UniformBlade:
        """The stiffness of ``family`` times ``factor``."""
        field = FAMILY_STIFFNESS[family]
        return attrs.evolve(self, **{field: getattr(self, field) * factor})


def _with_frequencies(blade: UniformBlade, basis: int, targets: dict[str, float]) -> UniformBlade:
    n_basis = check_int("basis", basis, minimum=1)
    found = {}
    for family, target in targets.items():
        field = FAMILY_STIFFNESS[family]
        found[field] = _invert(blade, family, field, target, n_basis)
    return attrs.evolve(blade, **found) if found else blade


def _known(kwargs: dict[str, Any], cls: type) -> None:
    names = {a.name for a in attrs.fields(cls) if a.init} - {
        "flap_stiffness",
        "lag_stiffness",
        "torsion_stiffness",
        "reference",
    }
    unknown = sorted(set(kwargs) - names)
    if unknown:
        hints = []
        for u in unknown:
            close = difflib.get_close_matches(u, sorted(names), n=1)
            hints.append(f"{u!r}" + (f" (did you mean {close[0]!r}?)" if close else ""))
        raise InputError(
            f"unknown sectional parameter(s) {', '.join(hints)}; known: {', '.join(sorted(names))}"
        )


def _first_frequency(blade: UniformBlade, family: str, n_basis: int) -> float:
    quad = _quadrature_for(n_basis)
    stiff, mass = _family_matrices(
        family,
        n_basis,
        quad,
        blade.sections(quad.nodes),
        blade.tension(quad.nodes),
        blade.length,
        1.0,
    )
    lam = scipy.linalg.eigh(stiff, mass, eigvals_only=True, subset_by_index=[0, 0])[0]
    return math.copysign(math.sqrt(abs(lam)), lam)


@lru_cache(maxsize=8)
def _quadrature_for(n_basis: int) -> Any:
    return Quadrature(max(96, 12 * n_basis))


def _invert(trial: UniformBlade, family: str, field: str, target: float, n_basis: int) -> float:
    def residual(log_k: float) -> float:
        blade = attrs.evolve(trial, **{field: math.exp(log_k)})
        return _first_frequency(blade, family, n_basis) - target

    lo, hi = math.log(1e-12), math.log(1e8)
    r_lo, r_hi = residual(lo), residual(hi)
    if r_lo >= 0:
        raise InputError(
            f"target {family} frequency {target!r} per rev is not above the frequency "
            f"{target + r_lo:.6g} per rev of a blade with vanishing {field}: no stiffness "
            f"gives it",
            parameter=family,
        )
    if r_hi <= 0:
        raise InputError(
            f"target {family} frequency {target!r} per rev needs {field} > 1e8; not supported",
            parameter=family,
        )
    # start from a tight bracket so brentq is quick: scan decades
    grid = np.linspace(lo, hi, 21)
    prev = lo
    for g in grid[1:]:
        if residual(g) > 0:
            hi = g
            lo = prev
            break
        prev = g
    log_k = brentq(residual, lo, hi, xtol=1e-14, rtol=1e-15, maxiter=200)
    return math.exp(log_k)
