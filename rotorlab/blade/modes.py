"""Rotating uncoupled modes of a blade by Galerkin's method over non-rotating uniform-beam modes.

At zero pitch and zero deflection the three families decouple (``docs/theory/blade.md``
section 3).  In the nondimensional span coordinate x = x0 / l (l / R = 1 - e1; ' = d/dx):

flap  ``(EI_3 w'')'' / l^4 - (T w')' / l^2 + m w_psipsi = 0``
lag   ``(EI_2 v'')'' / l^4 - (T v')' / l^2 - m v + m v_psipsi = 0``
torsion ``-((GJ + k_A^2 T) phi')' / l^2 + (I_m2 - I_m3) phi + (I_m2 + I_m3) phi_psipsi = 0``

with the centrifugal tension ``T(x) = l int_x^1 m (e1 + l s) ds`` (Blade.tension).  Each is
solved with the trial functions of :mod:`rotorlab.blade.basis` (cantilever modes for bending,
``sin((2k-1) pi x / 2)`` for torsion): the weak forms give the symmetric matrices

``K_kl = int EI B_k'' B_l'' / l^4 + T B_k' B_l' / l^2 [- m B_k B_l]``,  ``M_kl = int m B_k B_l``

(torsion: ``K_kl = int (GJ + k_A^2 T) B_k' B_l' / l^2 + (I_m2 - I_m3) B_k B_l``,
``M_kl = int (I_m2 + I_m3) B_k B_l``), and ``K c = omega^2 M c`` gives the frequencies per
rev and the coefficients ``c`` of the rotating modes.  Shapes are normalised to 1 at the tip.

All integrals are over the nondimensional span x in [0, 1] with x-derivatives, computed by
Gauss-Legendre quadrature (:class:`Quadrature`); see :class:`FamilyIntegrals` for each
definition.

References
----------
Seed paper, section 4.1 (e): "Galerkin's method based upon five non-rotating modes of a
uniform beam in bending and torsion", mode shapes at zero pitch.
"""

from __future__ import annotations

import math
from functools import cached_property
from typing import Any

import attrs
import numpy as np
import scipy.linalg
from scipy.optimize import brentq

from rotorlab._checks import check_finite, check_int, check_positive, check_range, check_scalar
from rotorlab._gauss import gauss_legendre
from rotorlab.blade.basis import cantilever_modes, torsion_modes
from rotorlab.blade.sections import FAMILY_STIFFNESS, Sections, span_stations
from rotorlab.errors import ConvergenceError, InputError

__all__ = [
    "FAMILIES",
    "FamilyIntegrals",
    "ModeFamily",
    "Quadrature",
    "RotatingModes",
    "coupled_bending_frequencies",
    "fan_diagram",
    "solve_rotating_modes",
]

#: The three mode families.
FAMILIES = ("flap", "lag", "torsion")


class Quadrature:
    """Composite Gauss-Legendre rule over the span [0, 1], split at given breakpoints.

    Parameters
    ----------
    points
        Total number of nodes (distributed over the segments in proportion to their
        length, at least 16 per segment).
    breakpoints
        Increasing stations including 0 and 1.

    Attributes
    ----------
    nodes : numpy.ndarray
        (n,) span stations.
    weights : numpy.ndarray
        (n,) weights; ``sum(f(nodes) * weights)`` approximates ``int_0^1 f dx``.
    """

    def __init__(self, points: int, breakpoints: np.ndarray | None = None) -> None:
        bp = np.array([0.0, 1.0]) if breakpoints is None else np.asarray(breakpoints, float)
        nodes, weights = [], []
        for a, b in zip(bp[:-1], bp[1:], strict=True):
            if b <= a:
                continue
            n = max(16, int(math.ceil(points * (b - a))))
            t, w = gauss_legendre(n)
            nodes.append((a + b) / 2 + (b - a) / 2 * t)
            weights.append((b - a) / 2 * w)
        self.nodes = np.concatenate(nodes)
        self.weights = np.concatenate(weights)
        self.nodes.setflags(write=False)
        self.weights.setflags(write=False)

    def integrate(self, values: np.ndarray) -> np.ndarray:
        """``int_0^1 f dx`` for ``values = f(nodes)`` of shape (..., n) -> (...)."""
        values = np.asarray(values)
        if values.shape[-1:] != self.nodes.shape:
            raise InputError(
                f"values to integrate must have the quadrature nodes on their last axis "
                f"(length {self.nodes.size}), got shape {values.shape}"
            )
        return values @ self.weights

    def gram(self, a: np.ndarray, b: np.ndarray, weight: np.ndarray | None = None) -> np.ndarray:
        """``G_ij = int w a_i b_j dx`` for a (n_a, n) and b (n_b, n) on the nodes."""
        wt = self.weights if weight is None else self.weights * weight
        return (a * wt) @ b.T


#: Most functions of a Galerkin basis (the uniform-beam modes stay well conditioned to
#: about 40; the matrices are 3 basis x 3 basis), checked before anything is allocated.
MAX_BASIS = 40
#: Most span quadrature points of a Galerkin solve.
MAX_QUADRATURE = 4096
#: Largest rotor speed over the nominal one (a blade nondimensionalised with a small
#: nominal speed is swept far beyond 1; 1e300 overflowed the centrifugal terms).
MAX_SPEED_RATIO = 1000.0


def check_mode_request(
    flap: Any, lag: Any, torsion: Any, basis: Any, quadrature: Any, speed_ratio: Any
) -> tuple[int, int, int, int, int | None, float]:
    """The arguments of :meth:`rotorlab.blade.base.Blade.rotating_modes`, checked before
    anything is computed or cached: each count an integer in ``[0, basis]``, ``basis`` in
    ``[1, MAX_BASIS]``, ``quadrature`` None or in ``[16, MAX_QUADRATURE]``, ``speed_ratio``
    a finite number in ``[0, MAX_SPEED_RATIO]``; an :class:`~rotorlab.errors.InputError`
    naming the argument and what it must be otherwise (``flap=[1]`` is "flap must be an
    integer", not "unhashable type")."""
    n_basis = check_int("basis", basis, minimum=1, maximum=MAX_BASIS)
    counts = []
    for name, value in (("flap", flap), ("lag", lag), ("torsion", torsion)):
        n = check_int(name, value, minimum=0, maximum=MAX_BASIS)
        if n > n_basis:
            raise InputError(
                f"{name} = {n} modes requested but the Galerkin basis has only "
                f"basis = {n_basis} functions; increase basis",
                parameter=name,
            )
        counts.append(n)
    quad = (
        None
        if quadrature is None
        else check_int("quadrature", quadrature, minimum=16, maximum=MAX_QUADRATURE)
    )
    if isinstance(speed_ratio, str | bytes):
        raise InputError(
            f"speed_ratio must be a number (rotor speed / nominal speed), got the text "
            f"{speed_ratio!r}",
            parameter="speed_ratio",
        )
    speed = check_range("speed_ratio", speed_ratio, 0.0, MAX_SPEED_RATIO)
    return counts[0], counts[1], counts[2], n_basis, quad, speed


def _span_quadrature(blade: Any, n_basis: int, quadrature: int | None):
    """The span quadrature of a Galerkin solve over ``n_basis`` functions (default
    ``max(96, 12 n_basis)`` Gauss points, split at the blade's breakpoints), with the
    sectional properties and the tension on its nodes."""
    n_quad = (
        max(96, 12 * n_basis)
        if quadrature is None
        else check_int("quadrature", quadrature, minimum=16, maximum=MAX_QUADRATURE)
    )
    quad = Quadrature(n_quad, blade.breakpoints())
    return quad, blade.sections(quad.nodes), np.array(blade.tension(quad.nodes), dtype=float)


class FamilyIntegrals:
    """The integrals of one mode family that the equations of motion need (computed once).

    All are ``int_0^1 (...) dx`` over the nondimensional span with ``' = d/dx``, with the
    tip-normalised rotating modes eta_i (flap and lag) or phi_i (torsion), sectional
    properties of :mod:`rotorlab.blade.sections` and the tension T of
    :meth:`~rotorlab.blade.base.Blade.tension`.  Each is an (n, n) symmetric array.

    Bending families (flap uses EI = EI_3, lag EI = EI_2):

    ``mass``       int m eta_i eta_j dx (generalised mass)
    ``bending``    int EI eta_i'' eta_j'' dx
    ``tension``    int T eta_i' eta_j' dx
    ``stiffness``  bending / l^4 + speed^2 tension / l^2 [- speed^2 mass for lag]

    Torsion:

    ``mass``       int (I_m2 + I_m3) phi_i phi_j dx (generalised torsional inertia)
    ``bending``    int GJ phi_i' phi_j' dx (torsional stiffness)
    ``tension``    int k_A^2 T phi_i' phi_j' dx
    ``propeller``  int (I_m2 - I_m3) phi_i phi_j dx
    ``stiffness``  (bending + speed^2 tension) / l^2 + speed^2 propeller

    ``stiffness = diag(frequencies^2) mass`` holds to rounding: the modes are orthogonal in
    both (``l = 1 - e1``; ``speed`` is the speed ratio, 1 at the nominal rotor speed).
    """

    def __init__(self, family: ModeFamily) -> None:
        self._f = family

    @cached_property
    def mass(self) -> np.ndarray:
        f = self._f
        s = f.sections
        w = s.polar_inertia if f.name == "torsion" else s.mass
        return _sym(f.quadrature.gram(f.at_nodes(0), f.at_nodes(0), w))

    @cached_property
    def bending(self) -> np.ndarray:
        f = self._f
        s = f.sections
        if f.name == "torsion":
            return _sym(f.quadrature.gram(f.at_nodes(1), f.at_nodes(1), s.torsion_stiffness))
        ei = s.bending_stiffness(f.name)
        return _sym(f.quadrature.gram(f.at_nodes(2), f.at_nodes(2), ei))

    @cached_property
    def tension(self) -> np.ndarray:
        f = self._f
        w = f.tension_at_nodes * (f.sections.k_A**2 if f.name == "torsion" else 1.0)
        return _sym(f.quadrature.gram(f.at_nodes(1), f.at_nodes(1), w))

    @cached_property
    def propeller(self) -> np.ndarray:
        f = self._f
        s = f.sections
        return _sym(f.quadrature.gram(f.at_nodes(0), f.at_nodes(0), s.I_m2 - s.I_m3))

    @cached_property
    def stiffness(self) -> np.ndarray:
        f = self._f
        ell, s2 = f.length, f.speed_ratio**2
        if f.name == "torsion":
            return (self.bending + s2 * self.tension) / ell**2 + s2 * self.propeller
        k = self.bending / ell**4 + s2 * self.tension / ell**2
        return k - s2 * self.mass if f.name == "lag" else k


def _sym(a: np.ndarray) -> np.ndarray:
    out = (a + a.T) / 2.0
    out.setflags(write=False)
    return out


class ModeFamily:
    """The rotating modes of one family (``'flap'``, ``'lag'`` or ``'torsion'``).

    Attributes
    ----------
    name : str
        The family.
    frequencies : numpy.ndarray
        (n,) natural frequencies per rev (of the nominal rotor speed), ascending.
    coefficients : numpy.ndarray
        (basis, n) Galerkin eigenvectors: mode i is ``sum_k coefficients[k, i] B_k(x)`` over
        the non-rotating basis functions B_k (unit tip value each), scaled so that the mode
        is 1 at the tip (so each column sums to 1).
    integrals : FamilyIntegrals
        Generalised masses, stiffness and tension integrals (cached).
    """

    def __init__(
        self,
        name: str,
        frequencies: np.ndarray,
        coefficients: np.ndarray,
        *,
        quadrature: Quadrature,
        sections: Sections,
        tension: np.ndarray,
        length: float,
        speed_ratio: float,
    ) -> None:
        self.name = name
        self.frequencies = frequencies
        self.coefficients = coefficients
        self.quadrature = quadrature
        self.sections = sections
        self.tension_at_nodes = tension
        self.length = length
        self.speed_ratio = speed_ratio
        self._node_values: dict[int, np.ndarray] = {}
        for arr in (frequencies, coefficients):
            arr.setflags(write=False)

    def __len__(self) -> int:
        return int(self.frequencies.size)

    def __repr__(self) -> str:
        freqs = ", ".join(f"{w:.4f}" for w in self.frequencies)
        return f"ModeFamily({self.name!r}, frequencies per rev = [{freqs}])"

    @property
    def n_modes(self) -> int:
        """Number of modes kept."""
        return len(self)

    @property
    def basis_size(self) -> int:
        """Number of non-rotating basis functions of the Galerkin expansion."""
        return int(self.coefficients.shape[0])

    @property
    def max_derivative(self) -> int:
        """Highest derivative order :meth:`shape` accepts (bending 4, torsion 2)."""
        return 2 if self.name == "torsion" else 4

    @property
    def basis_key(self) -> tuple[Any, int]:
        """What :meth:`basis` depends on besides ``(x, d)``: its function family
        (torsion or cantilever modes) and size -- families with equal keys (flap and lag)
        have the same basis values, which a caller may evaluate once for both."""
        fn = torsion_modes if self.name == "torsion" else cantilever_modes
        return fn, self.basis_size

    def basis(self, x: np.ndarray, d: int = 0) -> np.ndarray:
        """The non-rotating basis functions (basis, len(x)) and their derivatives."""
        fn, size = self.basis_key
        return fn(size, x, d)

    def shape(self, x: Any, d: int = 0) -> np.ndarray:
        """Mode shapes (or their ``d``-th x-derivatives) at span stations ``x``.

        Parameters
        ----------
        x
            Stations x0 / l in [0, 1] (scalar or 1-D).
        d
            Derivative order with respect to x: 0, 1, 2 (bending also 3, 4; torsion 0 to 2).

        Returns
        -------
        numpy.ndarray
            (n_modes, len(x)); each mode is 1 at the tip for ``d = 0``.
        """
        if (
            isinstance(d, bool)
            or not isinstance(d, int | np.integer)
            or not (0 <= d <= self.max_derivative)
        ):
            raise InputError(
                f"derivative order d must be an integer in 0..{self.max_derivative} for the "
                f"{self.name} modes, got {d!r}"
            )
        xs = np.atleast_1d(span_stations(x))
        if xs.ndim != 1:
            raise InputError(f"x must be a scalar or a 1-D array, got shape {xs.shape}")
        return self.coefficients.T @ self.basis(xs, int(d))

    def at_nodes(self, d: int = 0) -> np.ndarray:
        """:meth:`shape` on the quadrature nodes (n_modes, n_nodes), cached per ``d``."""
        if d not in self._node_values:
            arr = self.shape(self.quadrature.nodes, d)
            arr.setflags(write=False)
            self._node_values[d] = arr
        return self._node_values[d]

    @cached_property
    def integrals(self) -> FamilyIntegrals:
        """Generalised masses and stiffness integrals (see :class:`FamilyIntegrals`)."""
        return FamilyIntegrals(self)


class RotatingModes:
    """Rotating uncoupled modes of a blade: three families plus the quadrature to use them.

    Attributes
    ----------
    blade : Blade
        The blade the modes belong to.
    flap, lag, torsion : ModeFamily
        The families (a family with 0 modes has empty arrays).
    quadrature : Quadrature
        Gauss-Legendre nodes and weights over the span; ``nodes``/``weights`` and
        :meth:`integrate` let later code form any product of modes and derivatives,
        e.g. ``modes.integrate(m * x * modes.flap.at_nodes(1)[i] * modes.lag.at_nodes(0)[j])``.
    sections : Sections
        Sectional properties on the quadrature nodes.
    tension : numpy.ndarray
        T / (m0 Omega^2 R^2) on the quadrature nodes.
    basis : int
        Non-rotating basis functions per family.
    speed_ratio : float
        Rotor speed / nominal rotor speed the modes were computed at.
    """

    def __init__(
        self,
        blade: Any,
        families: dict[str, ModeFamily],
        quadrature: Quadrature,
        sections: Sections,
        tension: np.ndarray,
        basis: int,
        speed_ratio: float,
    ) -> None:
        self.blade = blade
        self.flap = families["flap"]
        self.lag = families["lag"]
        self.torsion = families["torsion"]
        self.quadrature = quadrature
        self.sections = sections
        self.tension = tension
        self.basis = basis
        self.speed_ratio = speed_ratio

    def __repr__(self) -> str:
        return f"RotatingModes(basis={self.basis}, {self.flap!r}, {self.lag!r}, {self.torsion!r})"

    def __getitem__(self, family: str) -> ModeFamily:
        if family not in FAMILIES:
            raise InputError(f"mode family must be one of {FAMILIES}, got {family!r}")
        return getattr(self, family)

    @property
    def nodes(self) -> np.ndarray:
        """Quadrature nodes over the span, (n_nodes,)."""
        return self.quadrature.nodes

    @property
    def weights(self) -> np.ndarray:
        """Quadrature weights, (n_nodes,)."""
        return self.quadrature.weights

    def integrate(self, values: np.ndarray) -> np.ndarray:
        """``int_0^1 f dx`` for ``values = f(nodes)`` of shape (..., n_nodes)."""
        return self.quadrature.integrate(values)

    def gram(
        self,
        family_a: str,
        d_a: int,
        family_b: str,
        d_b: int,
        weight: np.ndarray | float | None = None,
    ) -> np.ndarray:
        """``G_ij = int_0^1 w(x) a_i^(d_a)(x) b_j^(d_b)(x) dx`` over two (possibly different)
        mode families, an (n_a, n_b) array.

        Parameters
        ----------
        family_a, family_b
            ``'flap'``, ``'lag'`` or ``'torsion'``.
        d_a, d_b
            x-derivative orders.
        weight
            w on the quadrature nodes (e.g. ``modes.sections.mass * modes.blade.
            radial_position(modes.nodes)``), a scalar, or None for 1.

        Examples
        --------
        ``modes.gram("flap", 1, "lag", 0, modes.sections.mass)`` is int m eta_i' gamma_j dx.
        """
        a = self[family_a].at_nodes(d_a)
        b = self[family_b].at_nodes(d_b)
        w = None if weight is None else np.broadcast_to(np.asarray(weight, float), self.nodes.shape)
        return self.quadrature.gram(a, b, w)

    def frequencies(self) -> dict[str, list[float]]:
        """Frequencies per rev of each family as plain lists (JSON-ready)."""
        return {name: [float(w) for w in self[name].frequencies] for name in FAMILIES}


def _family_matrices(
    name: str,
    n_basis: int,
    quad: Quadrature,
    sections: Sections,
    tension: np.ndarray,
    length: float,
    speed_ratio: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Galerkin stiffness and mass matrices over the non-rotating basis."""
    x, s2 = quad.nodes, speed_ratio**2
    if name == "torsion":
        b0, b1 = torsion_modes(n_basis, x, 0), torsion_modes(n_basis, x, 1)
        stiff = quad.gram(
            b1, b1, (sections.torsion_stiffness + s2 * sections.k_A**2 * tension) / length**2
        )
        stiff = stiff + quad.gram(b0, b0, s2 * (sections.I_m2 - sections.I_m3))
        mass = quad.gram(b0, b0, sections.polar_inertia)
    else:
        b0 = cantilever_modes(n_basis, x, 0)
        b1 = cantilever_modes(n_basis, x, 1)
        b2 = cantilever_modes(n_basis, x, 2)
        ei = sections.bending_stiffness(name)
        weight0 = -s2 * sections.mass if name == "lag" else 0.0
        stiff = quad.gram(b2, b2, ei / length**4) + quad.gram(b1, b1, s2 * tension / length**2)
        if name == "lag":
            stiff = stiff + quad.gram(b0, b0, weight0)
        mass = quad.gram(b0, b0, sections.mass)
    return (stiff + stiff.T) / 2.0, (mass + mass.T) / 2.0


def _solve_family(
    name: str,
    n_modes: int,
    n_basis: int,
    quad: Quadrature,
    sections: Sections,
    tension: np.ndarray,
    length: float,
    speed_ratio: float,
) -> tuple[np.ndarray, np.ndarray]:
    stiff, mass = _family_matrices(name, n_basis, quad, sections, tension, length, speed_ratio)
    if n_modes == 0:
        return np.zeros(0), np.zeros((n_basis, 0))
    lam, vec = scipy.linalg.eigh(stiff, mass, subset_by_index=[0, n_modes - 1])
    if lam[0] <= 0:
        raise InputError(
            f"the {name} eigenproblem has a non-positive eigenvalue omega^2 = {lam[0]:.6g}: the "
            f"blade is statically unstable in {name} at speed ratio {speed_ratio} (check the "
            f"stiffness and inertia parameters)",
            family=name,
            eigenvalues=lam,
        )
    tip = vec.sum(axis=0)  # every basis function is 1 at the tip
    scale = np.max(np.abs(vec), axis=0)
    if np.any(np.abs(tip) < 1e-10 * scale):
        raise ConvergenceError(
            f"a rotating {name} mode has (numerically) zero tip displacement and cannot be "
            "normalised to 1 at the tip",
            family=name,
            tip=tip,
        )
    return np.sqrt(lam), vec / tip


def solve_rotating_modes(
    blade: Any,
    *,
    flap: int = 2,
    lag: int = 2,
    torsion: int = 2,
    basis: int = 5,
    quadrature: int | None = None,
    speed_ratio: float = 1.0,
) -> RotatingModes:
    """Solve the three uncoupled rotating eigenproblems (see the module docstring).

    Prefer :meth:`rotorlab.blade.base.Blade.rotating_modes`, which caches the result.

    Raises
    ------
    InputError
        For mode counts larger than ``basis``, a bad speed ratio, or a statically unstable
        family.
    """
    (f, lg, t, n_basis, quadrature, speed) = check_mode_request(
        flap, lag, torsion, basis, quadrature, speed_ratio
    )
    counts = {"flap": f, "lag": lg, "torsion": t}
    quad, sections, tension = _span_quadrature(blade, n_basis, quadrature)
    # the cached result is shared by every caller: make its arrays read-only
    for arr in [tension, *(getattr(sections, a.name) for a in attrs.fields(Sections))]:
        if isinstance(arr, np.ndarray):
            arr.setflags(write=False)
    families = {}
    for name in FAMILIES:
        freqs, coeffs = _solve_family(
            name, counts[name], n_basis, quad, sections, tension, blade.length, speed
        )
        families[name] = ModeFamily(
            name,
            freqs,
            coeffs,
            quadrature=quad,
            sections=sections,
            tension=tension,
            length=blade.length,
            speed_ratio=speed,
        )
    return RotatingModes(blade, families, quad, sections, tension, n_basis, speed)


def fan_diagram(
    blade: Any,
    speed_ratios: Any,
    *,
    flap: int = 3,
    lag: int = 2,
    torsion: int = 2,
    basis: int = 8,
) -> dict[str, np.ndarray]:
    """Rotating frequencies against rotor speed (the data of a fan / Campbell diagram).

    Parameters
    ----------
    blade
        The blade (nondimensionalised with its nominal rotor speed Omega).
    speed_ratios
        Rotor speeds Omega_r / Omega, 1-D, >= 0.
    flap, lag, torsion, basis
        Modes per family and Galerkin basis size.

    Returns
    -------
    dict
        ``"speed_ratio"`` (k,) and, per family, an array (k, n) of frequencies in units of
        the nominal rotor speed (omega / Omega); divide by the speed ratio for per rev.
    """
    speeds = check_finite("speed_ratios", speed_ratios).reshape(-1)
    if np.ndim(speed_ratios) > 1 or speeds.size == 0 or speeds.size > 1000:
        raise InputError(
            f"speed_ratios must be a 1-D array of 1 to 1000 rotor speeds, got {speeds.size}",
            parameter="speed_ratios",
        )
    if np.any(speeds < 0) or np.any(speeds > MAX_SPEED_RATIO):
        raise InputError(
            f"speed_ratios must lie in [0, {MAX_SPEED_RATIO:g}], got {speeds}",
            parameter="speed_ratios",
        )
    out: dict[str, np.ndarray] = {"speed_ratio": speeds}
    rows: dict[str, list[np.ndarray]] = {name: [] for name in FAMILIES}
    for s in speeds:
        modes = solve_rotating_modes(
            blade, flap=flap, lag=lag, torsion=torsion, basis=basis, speed_ratio=float(s)
        )
        for name in FAMILIES:
            rows[name].append(modes[name].frequencies)
    for name in FAMILIES:
        out[name] = np.array(rows[name]).reshape(speeds.size, -1)
    return out


def coupled_bending_frequencies(
    blade: Any,
    pitch: float = 0.0,
    *,
    n_modes: int = 4,
    basis: int = 8,
    speed_ratio: float = 1.0,
    include_pretwist: bool = True,
    quadrature: int | None = None,
) -> np.ndarray:
    """Frequencies of the flap-lag coupled bending modes at a pitch angle (per nominal rev).

    The uncoupled families are the paper's zero-pitch modes; at a pitch theta(x) = pitch +
    theta_B(x) the principal axes of the section rotate and the Appendix B bending stiffness
    terms couple flap w and lag v:

    ``EI_vv = EI_2 cos^2 theta + EI_3 sin^2 theta``, ``EI_ww = EI_2 sin^2 theta + EI_3 cos^2
    theta``, ``EI_vw = (EI_2 - EI_3) sin theta cos theta``,

    with the same tension terms on both and the -m Omega^2 v term on lag.  Galerkin over
    ``basis`` cantilever modes for each of w and v gives a 2 basis x 2 basis symmetric
    eigenproblem.  Without rotation and pretwist the frequencies do not depend on the pitch
    (a rigid rotation of the principal axes; docs/theory/reading.md sec. 8), which the tests
    check.
    The sign of the coupling term (axis conventions) does not affect the frequencies.

    Parameters
    ----------
    blade
        The blade.
    pitch
        Collective pitch theta_G at the pitch bearing, rad (R_C = 1: the full pitch rotates
        the section).
    n_modes
        Number of (lowest) frequencies returned.
    basis
        Cantilever modes per displacement.
    speed_ratio
        Rotor speed / nominal speed.
    include_pretwist
        Add the blade's built-in twist theta_B(x) to the pitch.
    quadrature
        Gauss-Legendre points (default ``max(96, 12 * basis)``).

    Returns
    -------
    numpy.ndarray
        (n_modes,) frequencies, ascending, in units of the nominal rotor speed.
    """
    theta0 = check_scalar("pitch", pitch)
    n_basis = check_int("basis", basis, minimum=1)
    n = check_int("n_modes", n_modes, minimum=1)
    if n > 2 * n_basis:
        raise InputError(f"n_modes = {n} exceeds the 2 * basis = {2 * n_basis} unknowns")
    speed = check_positive("speed_ratio", speed_ratio, allow_zero=True)
    quad, s, tension = _span_quadrature(blade, n_basis, quadrature)
    theta = theta0 + (s.pretwist if include_pretwist else 0.0)
    c, sn = np.cos(theta), np.sin(theta)
    ei_vv = s.lag_stiffness * c**2 + s.flap_stiffness * sn**2
    ei_ww = s.lag_stiffness * sn**2 + s.flap_stiffness * c**2
    ei_vw = (s.lag_stiffness - s.flap_stiffness) * sn * c
    x, ell, s2 = quad.nodes, blade.length, speed**2
    b0, b1, b2 = (cantilever_modes(n_basis, x, d) for d in (0, 1, 2))
    g = quad.gram
    k_t = g(b1, b1, s2 * tension / ell**2)
    m_b = g(b0, b0, s.mass)
    k_ww = g(b2, b2, ei_ww / ell**4) + k_t
    k_vv = g(b2, b2, ei_vv / ell**4) + k_t - s2 * m_b
    k_vw = g(b2, b2, ei_vw / ell**4)
    stiff = np.block([[k_ww, k_vw], [k_vw.T, k_vv]])
    zeros = np.zeros_like(m_b)
    mass = np.block([[m_b, zeros], [zeros, m_b]])
    lam = scipy.linalg.eigh(
        (stiff + stiff.T) / 2, (mass + mass.T) / 2, eigvals_only=True, subset_by_index=[0, n - 1]
    )
    if lam[0] <= 0:
        raise InputError(
            f"the coupled bending eigenproblem has a non-positive eigenvalue {lam[0]:.6g} at "
            f"pitch {theta0!r}: statically unstable",
            eigenvalues=lam,
        )
    return np.sqrt(lam)


def first_frequency_scale(blade: Any, family: str, target: float, basis: int) -> Any:
    """``blade.scale_stiffness(family, c)`` with the factor c for which the first rotating
    ``family`` frequency (Galerkin over ``basis`` modes) is ``target`` per rev: a bracketed
    root search on log c (the frequency grows monotonically with the stiffness), bounded so
    that the scaled stiffness stays within (1e-12, 1e8] of its units at its largest.

    Raises
    ------
    InputError
        When no stiffness in that range gives the target (below the centrifugal frequency
        of a vanishing stiffness, or above what 1e8 gives).
    """
    field = FAMILY_STIFFNESS[family]
    x = np.linspace(0.0, 1.0, 65)
    peak = float(np.max(getattr(blade.sections(x), field)))
    counts = {f: int(f == family) for f in ("flap", "lag", "torsion")}

    def residual(log_c: float) -> float:
        scaled = blade.scale_stiffness(family, math.exp(log_c))
        modes = scaled.rotating_modes(**counts, basis=basis)
        return float(modes[family].frequencies[0]) - target

    lo, hi = math.log(1e-12 / peak), math.log(1e8 / peak)
    r_lo, r_hi = residual(lo), residual(hi)
    if r_lo >= 0:
        raise InputError(
            f"target {family} frequency {target!r} per rev is not above the frequency "
            f"{target + r_lo:.6g} per rev of a blade with vanishing {field}: no stiffness "
            "gives it",
            parameter=f"{family}_frequency",
        )
    if r_hi <= 0:
        raise InputError(
            f"target {family} frequency {target!r} per rev needs {field} > 1e8; not supported",
            parameter=f"{family}_frequency",
        )
    log_c = brentq(residual, lo, hi, xtol=1e-14, rtol=1e-15, maxiter=200)
    return blade.scale_stiffness(family, math.exp(log_c))
