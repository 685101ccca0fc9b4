r"""Harmonic balance (Fourier-Galerkin) response and Hill's method for Floquet exponents.

With ``omega = 2 pi / T`` and the truncated series
``q(psi) = sum_{k=-H}^{H} Q_k e^{i k omega psi}``,
``A(psi) = sum_m Ahat_m e^{i m omega psi}``, ``f(psi) = sum_m fhat_m e^{i m omega psi}``,
the Galerkin projection of ``q' = A q + f`` on ``e^{-i k omega psi}``, ``|k| <= H``, is

.. math::

    i k \omega\, Q_k - \sum_{l=-H}^{H} \hat A_{k-l} Q_l = \hat f_k,
    \qquad\text{i.e.}\qquad (D - \mathcal{T}) Q = F,

with ``D = diag(i k omega I_n)`` and the block-Toeplitz ``T_{kl} = Ahat_{k-l}``.

Hill's method substitutes the Floquet form ``q = e^{lambda psi} sum_k p_k e^{i k omega psi}``
into the homogeneous equation: ``lambda`` is an eigenvalue of the Hill matrix
``T - D`` (size ``(2H + 1) n``).  The infinite Hill matrix repeats every exponent shifted by
``i k omega`` (eigenvector shifted by ``k`` blocks); the truncated one does so approximately,
and its eigenvectors near the truncation edge are spurious.

Selection of the ``n`` physical exponents (option ``selection``):

* ``"central"`` (default): the ``n`` eigenvalues whose eigenvectors carry the largest
  fraction of their energy ``|p_0|^2 / sum_k |p_k|^2`` in the central block ``k = 0``.  For
  each family ``lambda + i k omega`` this picks the member whose Floquet mode is dominated
  by its mean harmonic, the one least affected by truncation.
* ``"centroid"``: the ``n`` eigenvalues whose eigenvectors have the harmonic-index
  centroid ``sum_k k |p_k|^2 / sum_k |p_k|^2`` closest to zero (the "most symmetric"
  eigenvectors of Lazarus and Thomas 2010).

The selected imaginary parts are reported by :meth:`FloquetResult.frequencies` (without a
hint) as :attr:`~rotorlab.periodic.floquet.FloquetResult.natural_frequencies`;
:attr:`~rotorlab.periodic.floquet.FloquetResult.exponents` holds, as for every solver, the
principal values, and ``multipliers = exp(lambda T)``.  The eigenvectors are the Floquet
modes at ``psi = 0``, ``p(0) = sum_k p_k``.  No monodromy is formed
(:attr:`~rotorlab.periodic.floquet.FloquetResult.monodromy` is ``None``).

For smooth (analytic) ``A`` the Fourier coefficients of the Floquet modes decay
geometrically, and so does the error of the selected exponents in ``H`` (spectral
convergence).  For systems given as callables, the coefficients of ``A`` and ``f`` come from
an FFT of ``samples`` samples (aliasing above ``samples / 2``).

References
----------
Hill, G. W., "On the part of the motion of the lunar perigee which is a function of the mean
motions of the sun and moon", Acta Mathematica 8, 1886, 1-36.
Lazarus, A. and Thomas, O., "A harmonic-based method for computing the stability of periodic
solutions of dynamical systems", Comptes Rendus Mecanique 338, 2010, 510-517.
Peters, D. A. and Hohenemser, K. H., J. AHS 16(2), 1971 (Floquet theory for rotors).
Seed paper, section 3.3 ("harmonic balance ... ten harmonics were retained").
"""

from __future__ import annotations

import warnings
from typing import ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.errors import InputError, SingularPeriodicSystemError
from rotorlab.periodic._linalg import MAX_STEPS, check_finite_result, check_liouville
from rotorlab.periodic.base import PeriodicSolver
from rotorlab.periodic.floquet import FloquetResult, _normalise_columns, _sort_order
from rotorlab.periodic.response import PeriodicResponse
from rotorlab.periodic.system import LinearPeriodicSystem

__all__ = ["MAX_DENSE", "MAX_HARMONICS", "HarmonicBalanceSolver"]

#: Most harmonics H of the harmonic-balance solver.
MAX_HARMONICS = 200
#: Largest Galerkin / Hill matrix, (2 H + 1) n rows, that the solver factorises (4096:
#: 268 MB of complex entries), checked before the matrix is built.
MAX_DENSE = 4096


@attrs.frozen(kw_only=True)
class HarmonicBalanceSolver(PeriodicSolver):
    """Fourier-Galerkin periodic response and Hill's-method Floquet exponents
    (registered as ``"harmonic-balance"``).

    Parameters
    ----------
    harmonics
        Number of harmonics ``H`` retained (default 10, as the seed paper's "ten
        harmonics"); the unknowns are ``(2 H + 1) n``.
    samples
        Samples of a callable system per period for its Fourier coefficients (default
        ``8 H + 4``: Hill's matrix needs ``A`` up to harmonic ``2 H``).  Ignored for Fourier
        systems, whose coefficients are used exactly.
    points
        Number of equally spaced azimuths of the returned response (default 128); the
        response can be evaluated anywhere (exactly, as its Fourier series).
    selection
        ``"central"`` (default) or ``"centroid"``: how the ``n`` physical exponents are
        chosen among Hill's ``(2 H + 1) n`` eigenvalues (module docstring).
    singular_tol
        Smallest acceptable reciprocal condition number of the Galerkin matrix ``D - T``.
    liouville_tol
        Largest accepted violation of Liouville's formula by the selected exponents,
        relative to ``max(|mean tr A|, sum |Re lambda|)`` plus 1e-9 per unit azimuth
        (default 0.1: it catches a result the eigenproblem could not resolve, e.g. the
        stiffness 1e30 of ``A = [[0, 1], [-1e30, -0.2]]``, whose exponents' real parts -0.1
        came out as 0, or a truncation so short that the exponents are wrong by their own
        size -- one harmonic on the rigid flapping blade at mu = 0.5 breaks it by 35 % --
        not the truncation error of a usable series: two harmonics there are 2 % off;
        compare harmonic counts for accuracy).  The Hill matrix may have at most
        :data:`MAX_DENSE` rows, ``harmonics`` at most :data:`MAX_HARMONICS`.

    Notes
    -----
    Cost: one dense complex solve (response) or eigen-decomposition (Floquet) of size
    ``(2 H + 1) n``: ``O(H^3 n^3)``.  Error: spectral (geometric in ``H``) for analytic
    systems.
    """

    name: ClassVar[str] = "harmonic-balance"

    harmonics: int = option(
        10, kind="integer", low=0, high=MAX_HARMONICS, doc="harmonics H retained"
    )
    samples: int | None = option(
        None,
        kind="integer",
        low=1,
        high=MAX_STEPS,
        optional=True,
        doc="samples per period of a callable A",
    )
    points: int = option(
        128, kind="integer", low=1, high=MAX_STEPS, doc="azimuths of the returned response"
    )
    selection: str = option(
        "central",
        kind="name",
        choices=("central", "centroid"),
        doc="how the physical exponents are chosen among Hill's eigenvalues",
    )
    singular_tol: float = option(
        1e-12, low=0.0, low_open=True, doc="smallest accepted rcond of the Galerkin matrix"
    )
    liouville_tol: float = option(
        0.1,
        low=0.0,
        low_open=True,
        doc="largest accepted |sum Re lambda - mean tr A|, relative (Liouville's formula)",
    )

    def __attrs_post_init__(self) -> None:
        if self.samples is not None and self.samples < 4 * self.harmonics + 1:
            raise InputError(
                f"samples must be >= 4 * harmonics + 1 = {4 * self.harmonics + 1} (Hill's "
                f"matrix uses A up to harmonic 2 * harmonics), got {self.samples}",
                parameter="samples",
            )

    def _dense_size(self, system: LinearPeriodicSystem) -> int:
        """(2 H + 1) n: the Galerkin and Hill matrices' size."""
        return (2 * self.harmonics + 1) * int(system.n)

    # -- the Galerkin / Hill operators -----------------------------------------------------
    def _coefficients(self, system: LinearPeriodicSystem):
        size = self._dense_size(system)
        if size > MAX_DENSE:
            raise InputError(
                f"{self.name}: the Hill matrix would have (2 harmonics + 1) n = {size} rows "
                f"(harmonics = {self.harmonics}, n = {system.n} states), more than the "
                f"{MAX_DENSE} this solver factorises; use at most "
                f"{max((MAX_DENSE // system.n - 1) // 2, 0)} harmonics for this system",
                parameter="harmonics",
            )
        H = self.harmonics
        samples = self.samples if self.samples is not None else 8 * H + 4
        A_hat, f_hat = system.fourier_coefficients(2 * H, samples=max(samples, 4 * H + 1))
        return A_hat, f_hat[H : 3 * H + 1]

    def _hill(self, system: LinearPeriodicSystem, A_hat: np.ndarray) -> np.ndarray:
        H, n = self.harmonics, system.n
        k = np.arange(-H, H + 1)
        blocks = A_hat[(k[:, None] - k[None, :]) + 2 * H]  # (2H+1, 2H+1, n, n)
        Hm = blocks.transpose(0, 2, 1, 3).reshape((2 * H + 1) * n, (2 * H + 1) * n).copy()
        Hm[np.diag_indices_from(Hm)] -= 1j * system.omega * np.repeat(k, n)
        return Hm

    # -- hooks ---------------------------------------------------------------------------
    def floquet(self, system: LinearPeriodicSystem) -> FloquetResult:
        system = self._check_system(system)
        H, n = self.harmonics, system.n
        A_hat, _ = self._coefficients(system)
        hill = self._hill(system, A_hat)
        check_finite_result(self.name, hill_matrix=hill)
        # Entries that are round-off to the eigenproblem are flushed to zero: a coefficient
        # of, say, 1e-122 makes geev rescale rows by extreme powers of two, and the
        # back-transformed eigenvectors of the shifted copies then look central (hypothesis
        # found it with a damped Mathieu equation of stiffness 5.6e-122).  "Round-off" is
        # judged where LAPACK's backward error lives, on the balanced matrix
        # B = D^-1 Hill D: an entry below eps ||B|| there is flushed.  (Judged on Hill
        # itself, eps max|Hill| flushed the damping 0.06 of a stiffness 1e15 -- the Hill
        # entries then span 1e15 -- and the decaying modes came out neutral; hypothesis
        # found that too.)
        hill[_round_off(hill)] = 0.0
        lam, V = np.linalg.eig(hill)
        P = V.reshape(2 * H + 1, n, -1)
        energy = np.sum(np.abs(P) ** 2, axis=1)  # (2H+1, nev)
        total = energy.sum(axis=0)
        central = energy[H] / total
        if self.selection == "central":
            ranking = np.argsort(-central, kind="stable")
        else:
            k = np.arange(-H, H + 1)
            centroid = (k @ energy) / total
            ranking = np.argsort(np.abs(centroid), kind="stable")
        chosen = _one_per_family(lam, P, ranking, n, system.omega)
        lam_sel = lam[chosen]
        # Liouville: the physical exponents' real parts sum to the mean trace of A
        # (to the truncation error); an eigenproblem that cannot resolve the system breaks
        # it.  An eigenvalue is resolved to no better than the eigenproblem's backward
        # error, eps ||Hill|| (more when ill-conditioned), so a real part below that is
        # round-off and does not widen the tolerance (stiffness 1e162: real parts of
        # +-1e72, moduli 1e81, ||Hill|| ~ 1e162, summing 2e71 away from the trace -1; a
        # rotor blade's Hill matrix has a norm of ~1e2: nothing changes there).
        resolved = float(np.finfo(float).eps * np.linalg.norm(hill, 1))
        check_liouville(
            self.name,
            lam_sel.real,
            float(np.trace(A_hat[2 * H]).real),
            self.liouville_tol,
            resolved=resolved,
        )
        modes0 = P[:, :, chosen].sum(axis=0)  # p(0) = sum_k p_k
        T = system.period
        Om = system.omega
        principal = lam_sel.real + 1j * (lam_sel.imag - Om * np.round(lam_sel.imag / Om))
        with np.errstate(under="ignore", over="ignore"):
            mu = np.exp(principal * T)
        order = _sort_order(principal)
        return FloquetResult(
            multipliers=mu[order],
            exponents=principal[order],
            eigenvectors=_normalise_columns(modes0[:, order]),
            monodromy=None,
            period=T,
            method=self.name,
            natural_frequencies=lam_sel.imag[order],
            diagnostics={
                "harmonics": H,
                "central_energy": central[chosen][order],
                "hill_eigenvalues": lam,
            },
        )

    def periodic_response(self, system: LinearPeriodicSystem) -> PeriodicResponse:
        # start-up: scipy.linalg (~0.1 s) only when this solver runs
        from scipy.linalg import LinAlgWarning, get_lapack_funcs, lu_factor, lu_solve

        system = self._check_system(system)
        H, n = self.harmonics, system.n
        A_hat, f_hat = self._coefficients(system)
        G = -self._hill(system, A_hat)
        anorm = float(np.max(np.abs(G).sum(axis=0)))
        with warnings.catch_warnings():
            # an exactly singular G is reported below, with the condition number
            warnings.simplefilter("ignore", LinAlgWarning)
            lu, piv = lu_factor(G, check_finite=False)
        (gecon,) = get_lapack_funcs(("gecon",), (lu,))
        rcond, _ = gecon(lu, anorm, norm="1")
        if not rcond >= self.singular_tol:
            lam = np.linalg.eigvals(-G)
            j = int(np.argmin(np.abs(lam - 1j * system.omega * np.round(lam.imag / system.omega))))
            mu = np.exp(lam[j] * system.period)
            raise SingularPeriodicSystemError(
                f"{self.name}: the Galerkin matrix D - T is numerically singular (reciprocal "
                f"condition number {rcond:.3g} < singular_tol = {self.singular_tol:.3g}), so "
                "there is no unique periodic solution: Hill's eigenvalue closest to an integer "
                f"multiple of i omega is {lam[j]:.6g}, multiplier {mu:.12g} "
                f"(|1 - mu| = {abs(1 - mu):.3g})",
                rcond=float(rcond),
                closest_multiplier=complex(mu),
                distance_from_one=float(abs(1 - mu)),
                singular_tol=self.singular_tol,
            )
        Q = lu_solve((lu, piv), f_hat.reshape(-1), check_finite=False).reshape(2 * H + 1, n)
        check_finite_result(self.name, coefficients=Q)
        k = np.arange(-H, H + 1)
        om = system.omega

        def series(psi: np.ndarray) -> np.ndarray:
            psi = np.atleast_1d(np.asarray(psi, dtype=float))
            return np.real(np.exp(1j * om * np.outer(psi, k)) @ Q)

        psi = np.arange(self.points) * (system.period / self.points)
        scale = float(np.max(np.abs(Q))) or 1.0
        tail = float(np.max(np.abs(Q[[0, -1]]))) / scale
        return PeriodicResponse(
            psi=psi,
            q=series(psi),
            period=system.period,
            method=self.name,
            interpolant=series,
            diagnostics={"harmonics": H, "rcond": float(rcond), "coefficients": Q, "tail": tail},
        )


def _round_off(M: np.ndarray) -> np.ndarray:
    """Mask of the entries of ``M`` below eps ||B|| in its balanced form B = D^-1 M D
    (LAPACK's diagonal scaling, ``scipy.linalg.matrix_balance``)."""
    # start-up: scipy.linalg (~0.1 s) only when this solver runs
    from scipy.linalg import get_lapack_funcs

    absm = np.abs(M)
    if not np.any(absm):
        return np.zeros(M.shape, dtype=bool)
    (gebal,) = get_lapack_funcs(("gebal",), (M,))
    _, _, _, scale, info = gebal(M, permute=0, scale=1)
    if info != 0 or not np.all(np.isfinite(scale)) or np.any(scale <= 0):  # pragma: no cover
        scale = np.ones(M.shape[0])
    B = absm * (scale[None, :] / scale[:, None])
    return B < np.finfo(float).eps * float(np.max(B))


def _one_per_family(
    lam: np.ndarray, P: np.ndarray, ranking: np.ndarray, n: int, omega: float
) -> np.ndarray:
    """Walk ``ranking`` and keep ``n`` eigenpairs, skipping shifted copies of kept ones.

    A candidate ``(lambda_c, p_c)`` is a copy of a kept ``(lambda_a, p_a)`` when
    ``lambda_c = lambda_a - i s omega`` for a nonzero integer ``s`` (to ``0.05 omega``: the
    truncation perturbs the copies at small ``H``) and its blocks are those of ``p_a``
    shifted by ``s`` (``|sum_k <p_a[k], p_c[k + s]>| > 0.5`` for unit vectors).  Exponents
    whose multipliers coincide but whose Floquet modes differ (e.g. the eigenvalues ``0.3i``
    and ``1.3i`` of a constant ``A``) are both kept.
    """
    nb = P.shape[0]
    kept: list[int] = []
    for c in ranking:
        if len(kept) == n:
            break
        copy = False
        for a in kept:
            d = lam[a] - lam[c]
            s = int(np.round(d.imag / omega))
            if s == 0 or abs(s) >= nb:
                continue
            if abs(d - 1j * s * omega) > 0.05 * omega:
                continue
            pa, pc = P[:, :, a], P[:, :, c]
            if s > 0:
                ov = np.vdot(pa[: nb - s], pc[s:])
            else:
                ov = np.vdot(pa[-s:], pc[: nb + s])
            if abs(ov) > 0.5:
                copy = True
                break
        if not copy:
            kept.append(int(c))
    return np.array(kept, dtype=int)
