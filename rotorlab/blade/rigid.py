"""A rigid, centrally hinged, spring-restrained blade: the rigid limit of the elastic blade.

The blade is rigid in bending and torsion, hinged at the hub offset, with root springs in
flap, lag and pitch.  Its "modes" are rigid rotations: w = beta x0, v = -zeta x0 (zeta
positive lag), phi = f (a rigid pitch rotation), each 1 at the tip like the elastic modes,
so the same equations of motion (:mod:`rotorlab.equations`) apply with the strain energy
replaced by the springs'.  This is the classic model of Ormiston and Hodges (J. AHS 17(2),
1972) and of Johnson (*Helicopter Theory*, 1980, ch. 12): with a uniform mass it gives
nu_beta^2 = 1 + k_beta / I_b and nu_zeta^2 = k_zeta / I_b (the centrifugal flap stiffness of
a rigid blade is I_b, the lag one 0: tension and -m v cancel).

The spring axes turn with the pitch by the elastic coupling R_C of the rotor (R_C = 1: blade
springs, all flexibility outboard of the pitch bearing), the potential being

    1/2 [k_lag (v'c + w's)^2 + k_flap (v's - w'c)^2],   c, s = cos, sin(R_C theta_G),

(the root slopes v' = -zeta, w' = beta in place of the elastic curvatures), plus
1/2 k_pitch f^2.
"""

from __future__ import annotations

from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.blade.base import Blade, _targets
from rotorlab.blade.sections import Sections
from rotorlab.errors import InputError

__all__ = ["RigidBlade"]


class _RigidFamily:
    """A family of at most one rigid mode (shape x for bending, 1 for pitch)."""

    def __init__(self, name: str, n: int, frequency: float, mass: float, length: float) -> None:
        self.name = name
        self.n = n
        self.frequencies = np.array([frequency] * n)
        self._mass = mass
        self.length = length

    def __len__(self) -> int:
        return self.n

    @property
    def n_modes(self) -> int:
        return self.n

    def shape(self, x: Any, d: int = 0) -> np.ndarray:
        x = np.atleast_1d(np.asarray(x, dtype=float))
        if self.n == 0:
            return np.zeros((0, x.size))
        if self.name == "torsion":
            return (np.ones_like(x) if d == 0 else np.zeros_like(x))[None, :]
        # bending: x (span coordinate), its x-derivative 1, higher 0
        out = {0: x, 1: np.ones_like(x)}.get(d, np.zeros_like(x))
        return out[None, :]

    @property
    def integrals(self) -> Any:
        fam = self

        class _I:
            mass = np.array([[fam._mass]]) if fam.n else np.zeros((0, 0))

        return _I()


class _RigidModes:
    """The rotating "modes" of a rigid blade, with the root-spring stiffness."""

    def __init__(self, blade: RigidBlade, counts: tuple[int, int, int]) -> None:
        self.blade = blade
        self.basis = 1
        self.speed_ratio = 1.0
        ell = blade.length
        # generalised masses over the span coordinate x (int ... dx, as the elastic modes')
        m = blade.mass
        Ib = m * ell**3 / 3.0  # about the hinge, with the shapes 1 at the tip: int m x^2 dx * l^2
        self.flap = _RigidFamily("flap", counts[0], blade.flap_frequency, m / 3.0, ell)
        self.lag = _RigidFamily("lag", counts[1], blade.lag_frequency, m / 3.0, ell)
        self.torsion = _RigidFamily(
            "torsion", counts[2], blade.pitch_frequency, blade.I_m2 + blade.I_m3, ell
        )
        self.I_b = Ib

    def __getitem__(self, name: str) -> Any:
        return getattr(self, name)

    def root_stiffness(self, cos_rc: np.ndarray, sin_rc: np.ndarray, offsets, counts) -> Any:
        """Spring stiffness on the modal coordinates (m, n, n) for the pitch functions of
        the coupling (cos, sin of R_C theta_G), see the module docstring."""
        b = self.blade
        n = sum(counts.values())
        m = cos_rc.size
        K = np.zeros((m, n, n))
        # root slopes per unit modal coordinate: w' = g / l, v' = -h / l (shapes 1 at the tip)
        ell = b.length
        kb, kz = b.flap_spring, b.lag_spring
        c, s = cos_rc, sin_rc
        if counts["w"] and counts["v"]:
            iw, iv = offsets["w"], offsets["v"]
            # energy 1/2 [kz (v'c + w's)^2 + kb (v's - w'c)^2], v' = -h/l, w' = g/l
            K[:, iw, iw] = (kz * s * s + kb * c * c) / ell**2
            K[:, iv, iv] = (kz * c * c + kb * s * s) / ell**2
            cross = -(kz - kb) * s * c / ell**2
            K[:, iw, iv] = cross
            K[:, iv, iw] = cross
        elif counts["w"]:
            K[:, offsets["w"], offsets["w"]] = kb / ell**2
        elif counts["v"]:
            K[:, offsets["v"], offsets["v"]] = kz / ell**2
        if counts["p"]:
            K[:, offsets["p"], offsets["p"]] = b.pitch_spring
        return K


@attrs.frozen(kw_only=True)
class RigidBlade(Blade):
    """Rigid, centrally hinged blade with root springs (uniform mass), nondimensional.

    Attributes
    ----------
    flap_frequency, lag_frequency : float
        Rotating flap and lag frequencies nu_beta (>= 1) and nu_zeta (> 0), per rev; they
        fix the springs k_beta = I_b (nu_beta^2 - 1), k_zeta = I_b nu_zeta^2.
    pitch_frequency : float
        Rotating pitch (rigid torsion) frequency, per rev (used by ``cflt`` only).
    mass : float
        m / m0 (1).
    I_m2, I_m3, chord, X_A : float
        Section constants (as :class:`~rotorlab.blade.UniformBlade`).
    precone : float
        beta_p, rad.

    The hub offset is 0 (central hinge).  Use ``blade.rotating_modes(flap=1, lag=1,
    torsion=0)`` (at most one mode per family).
    """

    name: ClassVar[str] = "rigid"

    flap_frequency: float = option(
        kind="frequency",
        low=1.0,
        high=1000.0,
        doc="rotating flap frequency (>= 1: a spring-restrained hinged blade; 1 articulated)",
    )
    lag_frequency: float = option(
        kind="frequency", low=0.0, high=1000.0, low_open=True, doc="rotating lag frequency"
    )
    pitch_frequency: float = option(
        5.0, kind="frequency", low=0.0, high=1000.0, low_open=True, doc="rotating pitch frequency"
    )
    mass: float = option(1.0, kind="mass", low=0.0, high=1e12, low_open=True, doc="m / m0")
    I_m2: float = option(
        0.025**2, kind="inertia", low=0.0, high=0.25, low_open=True, doc="I_m2 / (m0 R^2)"
    )
    I_m3: float = option(0.0, kind="inertia", low=0.0, high=0.25, doc="I_m3 / (m0 R^2)")
    chord: float = option(0.055, kind="length", low=0.0, high=0.5, low_open=True, doc="c / R")
    X_A: float = option(0.0, kind="length", low=-0.5, high=0.5, doc="X_A / R")
    precone: float = option(0.0, kind="angle", low=-0.35, high=0.35, doc="precone beta_p")
    hub_offset: float = attrs.field(default=0.0, init=False)
    reference: Any = option(None, kind="any", is_option=False, eq=False)
    _cache: dict = attrs.field(init=False, factory=dict, repr=False, eq=False, hash=False)

    @property
    def I_b(self) -> float:
        """int m r^2 dr = m / 3."""
        return self.mass / 3.0

    @property
    def flap_spring(self) -> float:
        return self.I_b * (self.flap_frequency**2 - 1.0)

    @property
    def lag_spring(self) -> float:
        return self.I_b * self.lag_frequency**2

    @property
    def pitch_spring(self) -> float:
        """k such that the rigid pitch mode has ``pitch_frequency``: (I_m2 + I_m3) nu^2
        minus the propeller stiffness (I_m2 - I_m3), integrated over the span."""
        return (self.I_m2 + self.I_m3) * self.pitch_frequency**2 - (self.I_m2 - self.I_m3)

    def sections(self, x: np.ndarray) -> Sections:
        x = np.asarray(x, dtype=float)
        one = np.ones_like(x)
        return Sections(
            x=x,
            mass=self.mass * one,
            flap_stiffness=one,  # never used: the rigid shapes have no curvature
            lag_stiffness=one,
            torsion_stiffness=one,
            I_m2=self.I_m2 * one,
            I_m3=self.I_m3 * one,
            k_A=0.0 * one,
            X_I=0.0 * one,
            X_A=self.X_A * one,
            X_II=0.0 * one,
            pretwist=0.0 * one,
            chord=self.chord * one,
        )

    def with_rotating_frequencies(
        self,
        *,
        basis: int = 5,
        flap: float | None = None,
        lag: float | None = None,
        torsion: float | None = None,
    ) -> RigidBlade:
        """The rigid blade's rotating frequencies are its fields (``torsion`` is the pitch
        frequency); ``basis`` does not enter (one rigid mode per family)."""
        t = _targets(flap=flap, lag=lag, torsion=torsion)
        names = {"flap": "flap_frequency", "lag": "lag_frequency", "torsion": "pitch_frequency"}
        return attrs.evolve(self, **{names[f]: v for f, v in t.items()}) if t else self

    def rotating_modes(self, flap: int = 1, lag: int = 1, torsion: int = 0, basis: int = 1, **_):
        counts = (int(flap), int(lag), int(torsion))
        if max(counts) > 1:
            raise InputError(
                f"a rigid blade has at most one mode per family, got {counts}", parameter="modes"
            )
        key = ("rigid", counts)
        if key not in self._cache:
            self._cache[key] = _RigidModes(self, counts)
        return self._cache[key]
