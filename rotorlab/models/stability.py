"""Floquet stability of an aeroelastic model, each exponent labelled by its mode.

The Floquet exponents lambda_k = zeta_k + i omega_k (Eq. 31) of a periodic system in
y = (q, q') are found by any :class:`~rotorlab.periodic.base.PeriodicSolver`.  Two things
make them readable:

* **Labels.**  Exponent k belongs to the modal coordinate that carries most of the energy
  of its Floquet eigenvector, ``E_j = M_j (omega_j^2 |q_j|^2 + |q_j'|^2)`` (M_j the generalised
  mass and omega_j the uncoupled rotating frequency of coordinate j, which makes the
  measure independent of the units of flap, lag and torsion coordinates).  Each coordinate
  owns exactly two exponents (a conjugate pair, or two real ones): the assignment that
  maximises the total energy fraction is found by the Hungarian method.
* **Frequencies.**  omega_k is defined only modulo 1/rev.  It is resolved to the branch
  nearest the frequency of the same mode in the azimuth-averaged system (eigenvalues of
  the mean of A(psi), labelled the same way), so an exponent reports its mode's own
  frequency, not its principal value.  In hover the averaged system is the system.
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np
from scipy.optimize import linear_sum_assignment

from rotorlab._threads import with_limited_blas
from rotorlab.errors import ConvergenceError
from rotorlab.periodic.floquet import damping_ratio, resolve_frequencies

__all__ = [
    "ExponentTable",
    "ModalExponent",
    "StabilityResult",
    "floquet_stability",
    "label_exponents",
    "structural_columns",
]


def _energies(model: Any, V: np.ndarray) -> np.ndarray:
    n = model.n_dof
    q, qd = V[:n], V[n : 2 * n]
    w2 = np.maximum(np.asarray(model.modal_frequencies, dtype=float) ** 2, 1e-12)
    M = np.asarray(model.modal_masses, dtype=float)
    E = M[:, None] * (w2[:, None] * np.abs(q) ** 2 + np.abs(qd) ** 2)
    tot = E.sum(axis=0, keepdims=True)
    return E / np.where(tot > 0, tot, 1.0)


def structural_columns(
    model: Any, exponents: np.ndarray, A0: np.ndarray, *, period: float | None = None
) -> np.ndarray:
    """The 2n of the N = 2n + n_r ``exponents`` that belong to the structure, for a model
    with aerodynamic states r.

    References from the azimuth-averaged system A0 (blocks s: structure, r: states): the
    structure's eigenvalues with the states eliminated quasi-statically (the Schur complement
    A_ss - A_sr A_rr^-1 A_rs: the states at their steady value, i.e. the quasi-steady loads)
    and the states' own eigenvalues (A_rr).  Each exponent is assigned to one reference by
    least total distance (Hungarian), measured between Floquet multipliers exp(T lambda)
    when ``period`` T is given (the exponents' frequencies are defined only modulo 2 pi / T)
    and between the eigenvalues themselves otherwise; those assigned to the structure's
    references are returned (sorted indices)."""
    n2 = 2 * model.n_dof
    Ass, Asr, Ars, Arr = A0[:n2, :n2], A0[:n2, n2:], A0[n2:, :n2], A0[n2:, n2:]
    structure = np.linalg.eigvals(Ass - Asr @ np.linalg.solve(Arr, Ars))
    refs = np.concatenate([structure, np.linalg.eigvals(Arr)])
    lam = np.asarray(exponents)
    if period is not None:
        lam, refs = np.exp(period * lam), np.exp(period * refs)
    cost = np.abs(lam[:, None] - refs[None, :])
    rows, cols = linear_sum_assignment(cost)
    return np.sort(rows[cols < n2])


def label_exponents(model: Any, eigenvectors: np.ndarray) -> np.ndarray:
    """Index of the modal coordinate of each exponent (columns of ``eigenvectors``)."""
    return _labels(_energies(model, np.asarray(eigenvectors)))


def _labels(frac: np.ndarray) -> np.ndarray:
    """:func:`label_exponents` from the energy fractions ``(n_dof, 2 n_dof)``."""
    n = frac.shape[0]
    cost = -np.concatenate([frac, frac], axis=0).T  # exponents x (each coordinate twice)
    rows, cols = linear_sum_assignment(cost)
    out = np.empty(frac.shape[1], dtype=int)
    out[rows] = cols % n
    return out


@attrs.frozen(kw_only=True)
class ModalExponent:
    """One Floquet exponent with its mode.

    Attributes
    ----------
    mode : str
        The modal coordinate it belongs to (``"lag 1"``).
    k : int
        Quasilinearization index of the equilibrium it was computed about (0: linear).
    real : float
        zeta, decay rate per rev (< 0 stable).
    imag : float
        omega, per rev, on the mode's own frequency branch.
    damping_ratio : float
        ``-zeta / |zeta + i omega|``.
    energy_fraction : float
        Share of the eigenvector's modal energy in ``mode`` (1: a pure mode).
    index : int
        Column of the exponent's eigenvector in ``StabilityResult.floquet.eigenvectors``.
    """

    mode: str
    k: int
    real: float
    imag: float
    damping_ratio: float
    energy_fraction: float
    index: int = -1

    def to_dict(self) -> dict[str, Any]:
        return {
            "mode": self.mode,
            "k": self.k,
            "real": self.real,
            "imag": self.imag,
            "damping_ratio": self.damping_ratio,
        }


class ExponentTable:
    """Reading a set of labelled exponents (``self.exponents``, each with ``mode``, ``real``
    and ``imag``): shared by the blade's and the rotor's stability results."""

    exponents: tuple[Any, ...]

    def of(self, mode: str) -> tuple[Any, ...]:
        """The exponents of one mode (usually a conjugate pair)."""
        return tuple(e for e in self.exponents if e.mode == mode)

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes, in the order of the exponents."""
        return tuple(dict.fromkeys(e.mode for e in self.exponents))

    def least_damped(self, mode: str | None = None) -> Any:
        """The exponent of ``mode`` (default: of all) with the largest real part (imag >= 0
        on ties)."""
        cands = self.exponents if mode is None else self.of(mode)
        if not cands:
            raise KeyError(mode)
        top = max(e.real for e in cands)
        # a conjugate pair ties to rounding: take the member with imag >= 0
        near = [e for e in cands if e.real >= top - 1e-9 * (1.0 + abs(top))]
        return max(near, key=lambda e: e.imag)

    def upper(self) -> tuple[Any, ...]:
        """One exponent per mode: its least damped, with imag >= 0 (the oscillating one)."""
        return tuple(self.least_damped(mode) for mode in self.modes)

    @property
    def is_stable(self) -> bool:
        return all(e.real < 0 for e in self.exponents)


@attrs.frozen(kw_only=True, eq=False)
class StabilityResult(ExponentTable):
    """Labelled Floquet exponents of one linear periodic system of a model.

    Attributes
    ----------
    exponents : tuple of ModalExponent
        One per exponent, in the order of the model's labels, each pair with imag >= 0
        first.
    floquet : FloquetResult
        The raw result of the periodic solver.
    k : int
        The quasilinearization index.
    aero : tuple of ModalExponent
        The exponents of the aerodynamic states (mode ``"aero"``; none for an aerodynamics
        without states): heavily damped, listed apart so that the structural table keeps
        its modes (:func:`structural_columns`).
    """

    exponents: tuple[ModalExponent, ...]
    floquet: Any
    k: int
    aero: tuple[ModalExponent, ...] = ()

    @property
    def eigenvectors(self) -> np.ndarray:
        """Floquet eigenvectors at psi = 0, one column per exponent of :attr:`exponents`."""
        return self.floquet.eigenvectors[:, [e.index for e in self.exponents]]

    def to_dict(self) -> dict[str, Any]:
        return {"k": self.k, "exponents": [e.to_dict() for e in self.exponents]}


def _averaged_frequencies(model: Any, system: Any, labels: np.ndarray, n_avg: int = 64):
    """The frequency of each labelled mode in the azimuth-averaged system (the mean of a
    Fourier system, else the mean over ``n_avg`` equally spaced azimuths)."""
    A0 = system.mean_A() if system.is_fourier else None
    if A0 is None:
        psi = 2 * np.pi * np.arange(n_avg) / n_avg * (system.period / (2 * np.pi))
        A0 = np.mean(system.A_grid(psi), axis=0)
    lam, V = np.linalg.eig(A0)
    if getattr(model, "n_aero_states", 0):
        cols = structural_columns(model, lam, A0)
        lam, V = lam[cols], V[:, cols]
    lab0 = label_exponents(model, V)
    freq = np.full(model.n_dof, -np.inf)
    np.maximum.at(freq, lab0, np.abs(lam.imag))  # each mode's largest |imag|
    freq[freq == -np.inf] = np.nan  # a mode without an exponent
    return freq


@with_limited_blas
def floquet_stability(model: Any, system: Any, solver: Any, *, k: int = 0) -> StabilityResult:
    """Floquet exponents of ``system`` (a homogeneous or forced linear periodic system of
    ``model``'s states) with the labels and frequency branches of the module docstring."""
    fl = solver.floquet(system.homogeneous())
    lam = np.asarray(fl.exponents)
    if not np.all(np.isfinite(lam)):
        raise ConvergenceError(
            f"{fl.method}: non-finite Floquet exponents", exponents=lam, **fl.diagnostics
        )
    V = fl.eigenvectors
    aero: list[ModalExponent] = []
    index = np.arange(lam.size)
    if getattr(model, "n_aero_states", 0):
        psi = 2 * np.pi * np.arange(64) / 64 * (system.period / (2 * np.pi))
        A0 = np.mean(system.A_grid(psi), axis=0)
        cols = structural_columns(model, lam, A0, period=fl.period)
        rest = np.setdiff1d(index, cols)
        aero = [
            ModalExponent(
                mode="aero",
                k=int(k),
                real=float(lam[i].real),
                imag=float(lam[i].imag),
                damping_ratio=float(damping_ratio(lam[i])),
                energy_fraction=float("nan"),
                index=int(i),
            )
            for i in rest
        ]
        aero.sort(key=lambda e: -e.real)
        lam, V, index = lam[cols], V[:, cols], index[cols]
    frac = _energies(model, V)
    labels = _labels(frac)
    avg = _averaged_frequencies(model, system, labels)
    hint = np.where(np.isfinite(avg[labels]), avg[labels], model.modal_frequencies[labels])
    omega = resolve_frequencies(lam, fl.period, hint=hint)
    zr = damping_ratio(lam.real + 1j * omega)
    out = []
    for idx in range(lam.size):
        j = labels[idx]
        out.append(
            ModalExponent(
                mode=model.labels[j],
                k=int(k),
                real=float(lam[idx].real),
                imag=float(omega[idx]),
                damping_ratio=float(zr[idx]),
                energy_fraction=float(frac[j, idx]),
                index=int(index[idx]),
            )
        )
    order = {lab: i for i, lab in enumerate(model.labels)}
    out.sort(key=lambda e: (order[e.mode], -e.imag))
    return StabilityResult(exponents=tuple(out), floquet=fl, k=int(k), aero=tuple(aero))
