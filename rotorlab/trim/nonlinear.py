"""The steady flap response (seed Eq. 12) for aerodynamics that are not affine in the motion.

With a model whose lift is nonlinear in the pitch or in the flap motion (stall, a lift
clipped at a maximum angle, a plugin's table), the response of

    M g'' + nu^2 M g = (gamma I_b / 2) int_0^1 eta p_z(x, psi; u, g, g') dx        (Eq. 12/16)

is no longer the superposition of unit-input responses.  It is computed here with the actual
loads by Newton's method on the Fourier-collocation (harmonic-balance) equations: the
unknowns are the values g_j = g(psi_j) on the uniform grid psi_j = 2 pi j / N, the
derivatives are those of the trigonometric interpolant (spectral differentiation matrices
D and D^2 = D D, the Nyquist mode dropped), and the residual

    r_j = (D^2 g)_j + nu^2 g_j - (load_factor / M) Q_j(g_j, (D g)_j)

is driven to zero.  The loads at azimuth psi_j depend on the motion there only (strip
theory, quasi-steady), so the Jacobian is ``D^2 + nu^2 I - c (diag(dQ/dg) + diag(dQ/dg') D)``
with the two diagonals from central differences of the loads.  Newton's iteration is damped
by a backtracking line search on ``||r||``.

For a smooth model the error falls geometrically with N (spectral accuracy); a lift with
kinks (stall) makes the loads only Lipschitz in psi and along the span, so both this
collocation and the span quadrature converge algebraically.  Measured against a
tight-tolerance time integration (``tests/trim/test_nonlinear_trim.py``, lift clipped at
8 deg, mu = 0.3): g to 3.0e-4 of its amplitude with 64 points and 16 Gauss points on the
main span piece, 2.2e-6 with 256 points and 128 span points.

References
----------
Seed paper, Eq. 12 and section 3.2.  Boyd, J. P., *Chebyshev and Fourier Spectral Methods*,
2nd ed., Dover, 2001, ch. 4 and sec. 10.2 (Fourier collocation and its differentiation
matrices).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from typing import Any

import numpy as np

from rotorlab.errors import TrimError

__all__ = ["fourier_differentiation", "solve_flap_collocation"]


@lru_cache(maxsize=8)
def fourier_differentiation(n: int) -> np.ndarray:
    """The (n, n) first-derivative matrix of the trigonometric interpolant on the uniform
    grid psi_j = 2 pi j / n (period 2 pi), Nyquist mode dropped for even n (read-only)."""
    k = np.fft.fftfreq(n, d=1.0 / n)
    if n % 2 == 0:
        k[n // 2] = 0.0
    D = np.real(np.fft.ifft(1j * k[:, None] * np.fft.fft(np.eye(n), axis=0), axis=0))
    D.setflags(write=False)
    return D


def solve_flap_collocation(
    generalised_load: Callable[[np.ndarray, np.ndarray], np.ndarray],
    *,
    n: int,
    frequency: float,
    load_coefficient: float,
    start: np.ndarray | None = None,
    tol: float = 1e-12,
    max_iter: int = 40,
    fd_step: float = 1e-7,
) -> tuple[np.ndarray, np.ndarray, dict[str, Any]]:
    """Periodic solution g of ``g'' + nu^2 g = c Q(psi, g, g')`` on ``n`` uniform azimuths.

    Parameters
    ----------
    generalised_load : callable
        ``Q(g, g_dot) -> (n,)``: the generalised flap load ``int eta p_z dx`` at the grid
        azimuths for the motion values ``g, g_dot`` (each ``(n,)``) there.
    n : int
        Collocation points (even).
    frequency : float
        nu, per rev.
    load_coefficient : float
        c = (gamma I_b / 2) / M.
    start : numpy.ndarray, optional
        Starting values of g (default zero).
    tol : float
        Convergence: ``max |r| <= tol * (1 + nu^2 max |g| + c max |Q|)`` and the last Newton
        correction below ``tol`` relative to ``max |g|``.
    max_iter : int
        Newton iterations.
    fd_step : float
        Step of the central differences of Q in g and g' (times ``1 + |g|``).

    Returns
    -------
    g, g_dot : numpy.ndarray
        ``(n,)`` each.
    diagnostics : dict
        ``iterations``, ``residual`` (max |r|), ``history``.

    Raises
    ------
    TrimError
        When Newton's iteration does not converge or meets a non-finite load, with the
        residual history.
    """
    D = fourier_differentiation(n)
    D2 = D @ D
    nu2 = float(frequency) ** 2
    c = float(load_coefficient)
    g = np.zeros(n) if start is None else np.array(start, dtype=float)

    def residual(gv: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        gd = D @ gv
        Q = np.asarray(generalised_load(gv, gd), dtype=float)
        r = D2 @ gv + nu2 * gv - c * Q
        scale = 1.0 + nu2 * float(np.max(np.abs(gv))) + abs(c) * float(np.max(np.abs(Q)))
        return r, gd, Q, scale

    r, gd, Q, scale = residual(g)
    history = [float(np.max(np.abs(r)))]
    step_size = np.inf
    for it in range(1, max_iter + 1):
        if not np.all(np.isfinite(r)):
            break
        if history[-1] <= tol * scale and step_size <= tol * (1.0 + np.max(np.abs(g))):
            return g, gd, {"iterations": it - 1, "residual": history[-1], "history": history}
        hg = fd_step * (1.0 + np.abs(g))
        hd = fd_step * (1.0 + np.abs(gd))
        dQ_dg = (generalised_load(g + hg, gd) - generalised_load(g - hg, gd)) / (2.0 * hg)
        dQ_dgd = (generalised_load(g, gd + hd) - generalised_load(g, gd - hd)) / (2.0 * hd)
        J = D2 + nu2 * np.eye(n) - c * (np.diag(dQ_dg) + dQ_dgd[:, None] * D)
        try:
            dg = -np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            break
        t, trial = _backtrack(residual, g, dg, float(np.linalg.norm(r)))
        g = g + t * dg
        r, gd, Q, scale = trial
        step_size = float(np.max(np.abs(t * dg)))
        history.append(float(np.max(np.abs(r))))
    raise TrimError(
        "the flap equation (Eq. 12) with the non-affine aerodynamics did not converge by "
        f"Newton's method on its {n}-point Fourier collocation: max residual "
        f"{history[-1]:.3e} after {len(history) - 1} iterations (tolerance "
        f"{tol * scale:.1e}); the loads may be discontinuous in the flap motion",
        residuals={"flap equation": history[-1]},
        last_iterate={},
        worst_equation="flap equation",
        iterations=len(history) - 1,
        history=history,
    )


def _backtrack(residual: Callable, g: np.ndarray, dg: np.ndarray, norm0: float):
    """The step fraction t (1, 1/2, ... down to 1/512) of the Newton correction ``dg`` at
    which ||r|| decreases sufficiently (Armijo, 1e-4), or the last tried, and ``residual``
    there."""
    t = 1.0
    while True:
        trial = residual(g + t * dg)
        if (
            np.all(np.isfinite(trial[0]))
            and np.linalg.norm(trial[0]) <= (1.0 - 1e-4 * t) * norm0 + 1e-300
        ):
            break
        if t < 1.0 / 256.0:
            break
        t *= 0.5
    return t, trial
