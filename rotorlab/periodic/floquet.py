r"""Floquet results and utilities: exponents, frequency ambiguity, damping ratios.

Conventions (used by every solver)
----------------------------------
* The **monodromy** ``Phi(T)`` maps ``q(0)`` to ``q(T)`` for ``q' = A(psi) q``.  Its
  eigenvalues are the characteristic **multipliers** ``mu_k``; its eigenvectors are the Floquet
  modes at ``psi = 0`` (columns of :attr:`FloquetResult.eigenvectors`, unit 2-norm, largest
  component real and positive).
* The characteristic **exponents** are ``lambda_k = ln(mu_k) / T = zeta_k + i omega_k`` in
  units of 1/(unit azimuth), i.e. *per rev* frequencies for ``psi = Omega t`` (for
  ``T = 2 pi`` this is the seed paper's ``lambda_k = ln(mu_k) / (2 pi)``, Eq. 31).
  :attr:`FloquetResult.exponents` uses the principal logarithm, so
  ``-Omega_T / 2 < omega_k <= Omega_T / 2`` with ``Omega_T = 2 pi / T`` (1/rev for
  ``T = 2 pi``).
* The imaginary part is defined only modulo ``Omega_T``: :func:`resolve_frequencies` picks the
  representative by a documented rule (a hint per exponent, or the dominant coordinate of the
  eigenvector and a frequency per coordinate).
* Exponents, multipliers and eigenvectors are **sorted** by decreasing real part (least
  stable first); exponents with equal real parts (to 1e-10; complex-conjugate pairs) by
  increasing imaginary part.

References
----------
Seed paper, Eq. (31) and section 3.3.  Peters, D. A. and Hohenemser, K. H., "Application of
the Floquet transition matrix to problems of lifting rotor stability", J. American
Helicopter Society 16(2), 1971, 25-33 (exponents, frequency ambiguity, damping).
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from rotorlab.errors import ConvergenceError, InputError

__all__ = [
    "FloquetResult",
    "damping_ratio",
    "exponents_from_multipliers",
    "match_multipliers",
    "resolve_frequencies",
]


def exponents_from_multipliers(multipliers: Any, period: float) -> np.ndarray:
    """Principal characteristic exponents ``ln(mu) / T`` (per unit azimuth).

    Raises
    ------
    ConvergenceError
        When a multiplier is exactly zero (a singular step matrix: the step is too large
        for the exponential's approximation).
    """
    mu = np.asarray(multipliers, dtype=complex)
    if np.any(mu == 0):
        raise ConvergenceError(
            "a Floquet multiplier is exactly 0 (singular monodromy): the step is too large "
            "for the step exponential's approximation; increase the number of steps",
            multipliers=mu,
        )
    return np.log(mu) / float(period)


def _normalise_columns(V: np.ndarray) -> np.ndarray:
    V = np.asarray(V, dtype=complex)
    norms = np.linalg.norm(V, axis=0)
    norms[norms == 0] = 1.0
    V = V / norms
    idx = np.argmax(np.abs(V), axis=0)
    phase = V[idx, np.arange(V.shape[1])]
    phase = phase / np.abs(np.where(phase == 0, 1.0, phase))
    phase[phase == 0] = 1.0
    return V / phase


def _sort_order(exponents: np.ndarray) -> np.ndarray:
    # real parts equal to 1e-10 (per unit azimuth) count as ties, so that a conjugate pair
    # computed with different rounding is still ordered by its imaginary parts
    return np.lexsort((exponents.imag, -np.round(exponents.real, 10)))


def damping_ratio(exponents: Any) -> np.ndarray:
    r"""Damping ratio ``-zeta / |lambda|`` of each exponent ``lambda = zeta + i omega``.

    Depends on the chosen frequency representative, so pass resolved exponents (e.g.
    ``zeta + 1j * result.frequencies(hint)``).  For a real exponent it is ``+1`` (decaying)
    or ``-1`` (growing); for ``lambda = 0`` it is 0.
    """
    lam = np.asarray(exponents, dtype=complex)
    mag = np.abs(lam)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 0.0)
    return out


def resolve_frequencies(
    exponents: Any,
    period: float = 2.0 * np.pi,
    *,
    hint: Any = None,
    eigenvectors: Any = None,
    coordinate_frequencies: Any = None,
) -> np.ndarray:
    r"""Resolve the frequency ambiguity ``omega_k`` (modulo ``Omega_T = 2 pi / T``).

    Notes
    -----
    Each exponent's candidates are ``omega_k + j Omega_T`` for integer ``j``.  Given a
    target ``h_k >= 0`` (the expected frequency of the mode, per rev), the candidate
    closest to ``+h_k`` *or* ``-h_k`` is chosen; so a complex-conjugate pair maps to
    ``(+omega, -omega)`` and keeps its sign pairing.  Ties go to the smaller ``|omega|``.
    The targets come from

    1. ``hint``: one expected frequency per exponent (``NaN`` = keep the principal value); or
    2. ``eigenvectors`` + ``coordinate_frequencies``: the expected frequency of each state
       coordinate (e.g. the rotating natural frequency of the modal coordinate it belongs
       to); exponent ``k`` takes the frequency of the coordinate where its eigenvector
       ``eigenvectors[:, k]`` has its largest magnitude (its *dominant coordinate*).  For a
       second-order system in state form ``[q, q']`` pass the modal frequencies twice
       (``np.tile(freqs, 2)``).
    3. neither: the principal value (``|omega_k| <= Omega_T / 2``) is returned.

    Parameters
    ----------
    exponents
        ``(n,)`` complex exponents (any representatives).
    period
        The period ``T`` (rad).
    hint
        ``(n,)`` expected frequencies (per unit azimuth), ``NaN`` for none.
    eigenvectors
        ``(n, n)`` eigenvectors, column ``k`` for exponent ``k``.
    coordinate_frequencies
        ``(n,)`` expected frequency of each state coordinate.

    Returns
    -------
    numpy.ndarray
        ``(n,)`` resolved frequencies ``omega_k`` (per unit azimuth, per rev for
        ``T = 2 pi``).

    Examples
    --------
    >>> import numpy as np
    >>> lam = np.array([-0.1 + 0.125j, -0.1 - 0.125j])   # a 1.125/rev mode, seen mod 1/rev
    >>> resolve_frequencies(lam, hint=[1.1, 1.1])
    array([ 1.125, -1.125])
    """
    lam = np.asarray(exponents, dtype=complex).ravel()
    n = lam.size
    Om = 2.0 * np.pi / float(period)
    principal = lam.imag - Om * np.round(lam.imag / Om)
    if hint is not None:
        target = np.asarray(hint, dtype=float).ravel()
        if target.shape != (n,):
            raise InputError(f"hint must have shape ({n},), one frequency per exponent")
    elif coordinate_frequencies is not None:
        if eigenvectors is None:
            raise InputError("coordinate_frequencies needs the eigenvectors")
        cf = np.asarray(coordinate_frequencies, dtype=float).ravel()
        V = np.asarray(eigenvectors)
        if V.ndim != 2 or V.shape[1] != n or cf.shape != (V.shape[0],):
            raise InputError(
                f"coordinate_frequencies must have one entry per state ({V.shape[0]}), and "
                f"eigenvectors shape (n_states, {n}); got {cf.shape} and {V.shape}"
            )
        target = cf[np.argmax(np.abs(V), axis=0)]
    else:
        return principal
    # every exponent's six candidates at once, (n, sign, j - 1 / j / j + 1) in the order of
    # the rule (+h first): the nearest to +-h, a tie (to rounding) to the smaller |omega|
    h = np.abs(target)
    signed = np.array([1.0, -1.0])[None, :] * h[:, None]  # (n, 2)
    j = np.round((signed - principal[:, None]) / Om)
    jj = j[:, :, None] + np.array([-1.0, 0.0, 1.0])  # (n, 2, 3)
    cand = (principal[:, None, None] + jj * Om).reshape(n, 6)
    dist = np.abs(cand - np.repeat(signed, 3, axis=1))
    near = dist <= dist.min(axis=1, keepdims=True) + 1e-9 * Om
    pick = np.argmin(np.where(near, np.abs(cand), np.inf), axis=1)
    chosen = cand[np.arange(n), pick]
    return np.where(np.isfinite(h), chosen, principal)


def match_multipliers(a: Any, b: Any) -> np.ndarray:
    """Permutation ``p`` with ``b[p]`` closest to ``a`` (minimum total distance).

    Useful for comparing the multipliers of two solvers, whose sorting may differ when
    real parts tie to rounding.
    """
    # start-up: scipy.optimize (~0.2 s) only when multipliers are matched
    from scipy.optimize import linear_sum_assignment

    a = np.asarray(a, dtype=complex).ravel()
    b = np.asarray(b, dtype=complex).ravel()
    cost = np.abs(a[:, None] - b[None, :])
    _, col = linear_sum_assignment(cost)
    return col


@attrs.frozen(eq=False)
class FloquetResult:
    r"""Floquet analysis of a linear periodic system.

    Attributes
    ----------
    multipliers : numpy.ndarray
        ``(n,)`` complex characteristic multipliers ``mu_k`` (eigenvalues of the monodromy).
    exponents : numpy.ndarray
        ``(n,)`` complex exponents ``ln(mu_k) / T`` (principal log): real part ``zeta_k``
        (decay rate per unit azimuth, < 0 is stable), imaginary part ``omega_k`` (per rev
        for ``T = 2 pi``), ``|omega_k| <= pi / T``.
    eigenvectors : numpy.ndarray
        ``(n, n)`` complex, column ``k`` is the Floquet mode of exponent ``k`` at ``psi = 0``.
    monodromy : numpy.ndarray or None
        ``(n, n)`` real monodromy ``Phi(T)``; ``None`` for methods that do not form it
        (harmonic balance).
    period : float
        ``T`` (rad).
    method : str
        Name of the solver.
    natural_frequencies : numpy.ndarray or None
        A method's own frequency representatives (harmonic balance: Hill's centred
        exponents), used by :meth:`frequencies` when no hint is given.
    diagnostics : dict
        Method-specific figures (steps, step norms, timings, ...).
    """

    multipliers: np.ndarray
    exponents: np.ndarray
    _eigenvectors: np.ndarray | None = attrs.field(alias="eigenvectors")
    monodromy: np.ndarray | None
    period: float
    method: str
    natural_frequencies: np.ndarray | None = None
    diagnostics: dict[str, Any] = attrs.field(factory=dict)
    #: the monodromy's eigenvectors in the order of the multipliers, not yet normalised
    #: (:meth:`from_monodromy`; :attr:`eigenvectors` normalises them on first access)
    _raw_eigenvectors: np.ndarray | None = attrs.field(
        default=None, alias="raw_eigenvectors", repr=False
    )

    @classmethod
    def from_monodromy(
        cls, monodromy: np.ndarray, period: float, method: str, **diagnostics: Any
    ) -> FloquetResult:
        """Eigen-decompose a monodromy matrix into a sorted result.

        One ``numpy.linalg.eig`` gives the multipliers and the eigenvectors (LAPACK
        ``geev`` returns the same eigenvalues with or without the vectors: the Schur
        form's diagonal is computed alike, the vectors come after it); the vectors are
        normalised on the first access of :attr:`eigenvectors`.
        """
        M = np.asarray(monodromy, dtype=float)
        if not np.all(np.isfinite(M)):
            raise ConvergenceError(
                f"{method}: the monodromy matrix is not finite (overflow: the system grows "
                "too fast for this step, or the step exponential's approximation is unstable)",
                **diagnostics,
            )
        mu, V = np.linalg.eig(M)
        mu = mu.astype(complex)
        lam = exponents_from_multipliers(mu, period)
        order = _sort_order(lam)
        return cls(
            multipliers=mu[order],
            exponents=lam[order],
            eigenvectors=None,  # normalised from raw_eigenvectors on first access
            monodromy=M,
            period=float(period),
            method=method,
            diagnostics=dict(diagnostics),
            raw_eigenvectors=V[:, order],
        )

    @property
    def eigenvectors(self) -> np.ndarray:
        """``(n, n)`` Floquet modes at ``psi = 0``, column ``k`` for multiplier ``k``.

        For monodromy-based results they are normalised on first access, then cached;
        each column is the eigenvector of the monodromy whose eigenvalue is
        ``multipliers[k]`` (or, for a result made with a monodromy but without its
        eigenvectors, closest to it).
        """
        if self._eigenvectors is None:
            if self._raw_eigenvectors is not None:
                V = _normalise_columns(self._raw_eigenvectors)
                object.__setattr__(self, "_eigenvectors", V)
                object.__setattr__(self, "_raw_eigenvectors", None)
                return V
            if self.monodromy is None:
                raise ConvergenceError(f"{self.method}: no eigenvectors and no monodromy")
            mu, V = np.linalg.eig(self.monodromy)
            col = match_multipliers(self.multipliers, mu)
            object.__setattr__(self, "_eigenvectors", _normalise_columns(V[:, col]))
        return self._eigenvectors

    @property
    def n(self) -> int:
        """Number of exponents."""
        return self.exponents.size

    @property
    def spectral_radius(self) -> float:
        """``max |mu_k|``: < 1 means asymptotically stable."""
        return float(np.max(np.abs(self.multipliers)))

    @property
    def is_stable(self) -> bool:
        """True when every ``zeta_k < 0`` (all multipliers inside the unit circle)."""
        return bool(np.all(self.exponents.real < 0))

    def frequencies(self, hint: Any = None, coordinate_frequencies: Any = None) -> np.ndarray:
        """Resolved frequencies ``omega_k`` (per rev); see :func:`resolve_frequencies`.

        Without a hint or coordinate frequencies, the method's own representatives
        (:attr:`natural_frequencies`) when it has them, else the principal values.
        """
        if hint is None and coordinate_frequencies is None and self.natural_frequencies is not None:
            return np.asarray(self.natural_frequencies, dtype=float).copy()
        return resolve_frequencies(
            self.exponents,
            self.period,
            hint=hint,
            eigenvectors=self.eigenvectors,
            coordinate_frequencies=coordinate_frequencies,
        )

    def resolved_exponents(
        self, hint: Any = None, coordinate_frequencies: Any = None
    ) -> np.ndarray:
        """``zeta_k + i omega_k`` with the frequencies of :meth:`frequencies`."""
        return self.exponents.real + 1j * self.frequencies(hint, coordinate_frequencies)

    @property
    def damping_ratio(self) -> np.ndarray:
        """Damping ratios ``-zeta / |lambda|`` with the default frequencies of
        :meth:`frequencies` (principal values unless the method provides its own); use
        :meth:`damping_ratios` with a hint for modes above ``Omega_T / 2``."""
        return damping_ratio(self.resolved_exponents())

    def damping_ratios(self, hint: Any = None, coordinate_frequencies: Any = None) -> np.ndarray:
        """Damping ratios with frequencies resolved by ``hint`` / ``coordinate_frequencies``."""
        return damping_ratio(self.resolved_exponents(hint, coordinate_frequencies))

    def __repr__(self) -> str:
        lam = ", ".join(f"{z.real:.4g}{z.imag:+.4g}j" for z in self.exponents[:6])
        more = ", ..." if self.n > 6 else ""
        return f"<FloquetResult {self.method} n={self.n} exponents=[{lam}{more}]>"
