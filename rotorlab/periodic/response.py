"""The periodic response of a forced linear periodic system, with interpolation.

A :class:`PeriodicResponse` holds the solution on one period (``psi`` excludes the end point
``T``, where ``q(T) = q(0)``) and evaluates it anywhere by a periodic interpolant: a cubic
Hermite spline through the nodes with the slopes ``q' = A q + f`` (fourth-order accurate)
when the solver provides them, else a periodic cubic spline, or the Fourier series itself
(harmonic balance).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import attrs
import numpy as np

from rotorlab.errors import InputError

__all__ = ["PeriodicResponse", "hermite_interpolant", "spline_interpolant"]


class _PeriodicHermite:
    """Cubic Hermite interpolation through ``(x_j, q_j)`` with slopes ``dq_j`` on one
    period (the first node repeated at ``x_0 + T``): on ``[x_j, x_j + h_j]``, ``t = (x -
    x_j) / h_j``, ``q = (2t^3 - 3t^2 + 1) q_j + (t^3 - 2t^2 + t) h_j dq_j + (-2t^3 + 3t^2)
    q_{j+1} + (t^3 - t^2) h_j dq_{j+1}`` (de Boor 2001, ch. IV).  The caller passes ``x``
    within ``[x_0, x_0 + T]``."""

    def __init__(self, psi: np.ndarray, q: np.ndarray, dq: np.ndarray, period: float) -> None:
        self.x = np.append(psi, psi[0] + period)
        self.q = np.vstack([q, q[:1]])
        self.dq = np.vstack([dq, dq[:1]])
        h = np.diff(self.x)
        self.h = h
        self.uniform = bool(np.all(np.abs(h - h[0]) <= 1e-12 * abs(h[0])))

    def __call__(self, x: Any) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        flat = x.ravel()
        last = self.h.size - 1
        if self.uniform:
            j = np.floor((flat - self.x[0]) / self.h[0]).astype(int)
        else:
            j = np.searchsorted(self.x, flat, side="right") - 1
        j = np.clip(j, 0, last)
        h = self.h[j][:, None]
        t = ((flat - self.x[j]) / self.h[j])[:, None]
        t2 = t * t
        t3 = t2 * t
        out = (
            (2 * t3 - 3 * t2 + 1) * self.q[j]
            + (t3 - 2 * t2 + t) * h * self.dq[j]
            + (3 * t2 - 2 * t3) * self.q[j + 1]
            + (t3 - t2) * h * self.dq[j + 1]
        )
        return out.reshape(x.shape + self.q.shape[1:])


def hermite_interpolant(
    psi: np.ndarray, q: np.ndarray, dq: np.ndarray, period: float
) -> Callable[[np.ndarray], np.ndarray]:
    """Periodic cubic Hermite interpolant through ``(psi, q)`` with slopes ``dq`` (the
    nodes increasing within one period); evaluated at ``x`` in ``[psi_0, psi_0 + T]``."""
    return _PeriodicHermite(
        np.asarray(psi, dtype=float),
        np.asarray(q, dtype=float),
        np.asarray(dq, dtype=float),
        float(period),
    )


def spline_interpolant(
    psi: np.ndarray, q: np.ndarray, period: float
) -> Callable[[np.ndarray], np.ndarray]:
    """Periodic cubic spline through ``(psi, q)``."""
    # start-up: scipy.interpolate only for a spline interpolant
    from scipy.interpolate import CubicSpline

    x = np.append(psi, psi[0] + period)
    return CubicSpline(x, np.vstack([q, q[:1]]), axis=0, bc_type="periodic")


@attrs.frozen(eq=False)
class PeriodicResponse:
    """The periodic solution ``q(psi)`` of ``q' = A(psi) q + f(psi)`` over one period.

    Attributes
    ----------
    psi : numpy.ndarray
        ``(m,)`` azimuths (rad) of the nodes, ``0 <= psi < T`` (the end point is omitted).
    q : numpy.ndarray
        ``(m, n)`` state at the nodes.
    period : float
        ``T`` (rad).
    method : str
        Name of the solver.
    diagnostics : dict
        Method-specific figures (periods marched and their differences, conditioning of
        ``I - Phi(T)``, ...).

    Calling the result, ``resp(psi)``, interpolates: a scalar gives ``(n,)``, an array of
    shape ``(k,)`` gives ``(k, n)``; ``psi`` is taken modulo ``T``.
    """

    psi: np.ndarray
    q: np.ndarray
    period: float
    method: str
    interpolant: Callable[[np.ndarray], np.ndarray] = attrs.field(repr=False)
    diagnostics: dict[str, Any] = attrs.field(factory=dict)

    @property
    def n(self) -> int:
        """Number of states."""
        return self.q.shape[1]

    def __call__(self, psi: Any) -> np.ndarray:
        arr = np.asarray(psi, dtype=float)
        if arr.ndim > 1:
            raise InputError(f"psi must be a scalar or a 1-D array, got shape {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise InputError(f"psi must be finite, got {psi!r}")
        x = self.psi[0] + np.mod(np.atleast_1d(arr) - self.psi[0], self.period)
        out = np.asarray(self.interpolant(x), dtype=float)
        return out[0] if arr.ndim == 0 else out

    def harmonics(self, harmonics: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Real Fourier coefficients of the response: ``q(psi) ~ q0 + sum_k [qc_k cos(k w psi)
        + qs_k sin(k w psi)]``, ``w = 2 pi / T``.

        Computed by the discrete Fourier transform of the response sampled at ``M`` equally
        spaced azimuths through :meth:`__call__` (``M = max(len(psi), 4 harmonics + 4)``;
        exact for a harmonic-balance response up to its truncation).

        Returns
        -------
        q0 : numpy.ndarray
            ``(n,)`` mean.
        qc, qs : numpy.ndarray
            ``(harmonics, n)`` cosine and sine coefficients, row ``k - 1`` for harmonic ``k``.
        """
        if isinstance(harmonics, bool) or not isinstance(harmonics, int | np.integer):
            raise InputError(f"harmonics must be an integer >= 0, got {harmonics!r}")
        K = int(harmonics)
        if K < 0:
            raise InputError(f"harmonics must be an integer >= 0, got {harmonics!r}")
        M = max(self.psi.size, 4 * K + 4)
        x = np.arange(M) * (self.period / M)
        c = np.fft.rfft(self(x), axis=0) / M
        return c[0].real, 2.0 * c[1 : K + 1].real, -2.0 * c[1 : K + 1].imag

    def amplitude(self) -> np.ndarray:
        """Half the peak-to-peak value of each state over the nodes, ``(n,)``."""
        return 0.5 * (self.q.max(axis=0) - self.q.min(axis=0))

    def mean(self) -> np.ndarray:
        """Mean of each state over the period (node average; the nodes are equally spaced
        for the built-in solvers), ``(n,)``."""
        return self.q.mean(axis=0)

    def __repr__(self) -> str:
        return f"<PeriodicResponse {self.method} m={self.psi.size} n={self.n}>"
