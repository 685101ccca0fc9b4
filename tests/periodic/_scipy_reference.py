"""Independent references for the periodic-solver tests: tight-tolerance scipy integration.

``scipy.integrate.solve_ivp`` (DOP853, an adaptive explicit Runge-Kutta method of order 8,
Hairer, Norsett and Wanner) shares no code with rotorlab's solvers: it samples ``A(psi)``
where its own error control puts the steps.  With ``rtol=1e-12`` the monodromy is good to
about 1e-11 relative on the test systems used here.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from rotorlab.periodic import LinearPeriodicSystem


def scipy_monodromy(
    system: LinearPeriodicSystem, *, rtol: float = 1e-12, atol: float = 1e-14
) -> np.ndarray:
    """``Phi(T)`` by integrating ``Phi' = A(psi) Phi``, ``Phi(0) = I`` with DOP853.

    The error control is relative to the size of the result: where ``Phi(T)`` has decayed
    below 1 (a strongly damped system: ``random_periodic(1, 0, 291974, damping=0.5)`` has
    the multiplier 3.1e-10), an absolute tolerance of 1e-14 would allow a relative error of
    3e-5 in it, far above the solvers' own 1e-12; the integration is then repeated with
    ``atol`` scaled by ``max |Phi(T)|``, so the reference keeps its relative accuracy
    (``rtol``) on the entries that determine the dominant multiplier.
    """
    n = system.n

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        return (system.A(t) @ y.reshape(n, n)).ravel()

    def solve(tol: float) -> np.ndarray:
        sol = solve_ivp(
            rhs, (0.0, system.period), np.eye(n).ravel(), method="DOP853", rtol=rtol, atol=tol
        )
        assert sol.success, sol.message
        return sol.y[:, -1].reshape(n, n)

    phi = solve(atol)
    size = float(np.max(np.abs(phi)))
    if 0.0 < size < 1.0:
        phi = solve(atol * size)
    return phi


def scipy_multipliers(system: LinearPeriodicSystem, **kw) -> np.ndarray:
    """Eigenvalues of :func:`scipy_monodromy`."""
    return np.linalg.eigvals(scipy_monodromy(system, **kw))


def scipy_floquet(system: LinearPeriodicSystem, **kw) -> tuple[np.ndarray, np.ndarray]:
    """The multipliers of :func:`scipy_monodromy` and their condition numbers
    ``kappa_i = 1 / |y_i^H x_i|`` (unit left and right eigenvectors; Wilkinson): a change
    ``dPhi`` of the monodromy moves multiplier ``i`` by up to ``kappa_i ||dPhi||``."""
    import scipy.linalg

    w, vl, vr = scipy.linalg.eig(scipy_monodromy(system, **kw), left=True, right=True)
    return w, 1.0 / np.abs(np.sum(vl.conj() * vr, axis=0))


def scipy_trajectory(
    system: LinearPeriodicSystem,
    q0: np.ndarray,
    psi: np.ndarray,
    *,
    rtol: float = 1e-12,
    atol: float = 1e-14,
) -> np.ndarray:
    """``q(psi)`` of ``q' = A q + f`` from ``q(0) = q0`` (DOP853, dense output), ``(m, n)``."""
    sol = solve_ivp(
        system.rhs,
        (0.0, float(np.max(psi))),
        np.asarray(q0, dtype=float),
        method="DOP853",
        rtol=rtol,
        atol=atol,
        t_eval=np.asarray(psi, dtype=float),
    )
    assert sol.success, sol.message
    return sol.y.T


def scipy_periodic_q0(system: LinearPeriodicSystem, **kw) -> np.ndarray:
    """The periodic initial condition ``(I - Phi)^-1 x_p(T)`` from scipy integrations:
    ``x_p`` is the response from rest, so ``q(T) = Phi q0 + x_p(T) = q0``."""
    Phi = scipy_monodromy(system, **kw)
    xp = scipy_trajectory(system, np.zeros(system.n), np.array([0.0, system.period]), **kw)[-1]
    return np.linalg.solve(np.eye(system.n) - Phi, xp)


def multiplier_error(mu: np.ndarray, mu_ref: np.ndarray) -> float:
    """Largest ``|mu - mu_ref|`` after matching the two sets (assignment on distances)."""
    from rotorlab.periodic import match_multipliers

    p = match_multipliers(mu_ref, mu)
    return float(np.max(np.abs(np.asarray(mu)[p] - mu_ref)))


def exponent_error(mu: np.ndarray, mu_ref: np.ndarray, period: float) -> float:
    """Largest exponent error ``|ln(mu / mu_ref)| / T`` after matching (free of the
    ``2 pi i`` ambiguity of the logarithm)."""
    from rotorlab.periodic import match_multipliers

    p = match_multipliers(mu_ref, mu)
    return float(np.max(np.abs(np.log(np.asarray(mu)[p] / mu_ref)))) / period


#: Condition number above which a multiplier is compared through its cluster's mean
#: (:func:`scaled_multiplier_error` with ``kappa``): the O(1) test systems have 1-5.
ILL_CONDITIONED = 100.0


def scaled_multiplier_error(
    mu: np.ndarray, mu_ref: np.ndarray, period: float, kappa: np.ndarray | None = None
) -> float:
    """``max |mu - mu_ref| / (T max |mu_ref|)`` after matching.

    Equal to the exponent error for the dominant multiplier, and the well-conditioned
    measure for the others (and, for a nearly repeated multiplier, the error of the
    cluster's mean, see below): eigenvalues of a computed monodromy carry absolute errors of
    order ``eps ||Phi||`` (backward stability), so a strongly damped multiplier far below
    the spectral radius has an exponent that no method, the reference included, resolves
    to the same relative accuracy.  With the reference's condition numbers ``kappa``
    (:func:`scipy_floquet`), a multiplier with ``kappa > ILL_CONDITIONED`` is compared
    through the mean of it and its nearest neighbour: two multipliers about to collide
    (a Mathieu equation at the edge of an instability tongue: -0.9933 and -1.0067, kappa
    835) each move by up to kappa times a method's monodromy error, their mean by at most
    that error.
    """
    from rotorlab.periodic import match_multipliers

    p = match_multipliers(mu_ref, mu)
    rho = float(np.max(np.abs(mu_ref)))
    err = float(np.max(np.abs(np.asarray(mu)[p] - mu_ref))) / (period * rho)
    # A (nearly) defective monodromy -- a Jordan block, e.g. a critically damped mode --
    # determines its repeated eigenvalue only to sqrt(eps ||Phi||): each multiplier of the
    # pair is ill-conditioned, their mean (and every symmetric function) is not.  There the
    # well-conditioned measure compares the means of the clustered multipliers.
    mu_ref = np.asarray(mu_ref)
    gap = np.abs(mu_ref[:, None] - mu_ref[None, :])
    np.fill_diagonal(gap, np.inf)
    if mu_ref.size > 1 and np.min(gap) < 1e-6 * rho:
        order = np.argsort(mu_ref.real + 1e-3 * mu_ref.imag)
        ref_sorted = mu_ref[order]
        got_sorted = np.asarray(mu)[p][order]  # matched to the reference, same order
        clusters = _clusters(ref_sorted, 1e-6 * rho)
        err = max(
            abs(np.mean(got_sorted[c]) - np.mean(ref_sorted[c])) / (period * rho) for c in clusters
        )
    elif kappa is not None and mu_ref.size > 1 and np.max(kappa) > ILL_CONDITIONED:
        got = np.asarray(mu)[p]  # matched to the reference
        pairs = [
            sorted((i, int(np.argmin(gap[i])))) if kappa[i] > ILL_CONDITIONED else [i]
            for i in range(mu_ref.size)
        ]
        err = max(abs(np.mean(got[c]) - np.mean(mu_ref[c])) / (period * rho) for c in pairs)
    return err


def _clusters(values: np.ndarray, tol: float) -> list[list[int]]:
    """Index groups of sorted values closer than ``tol`` to a neighbour."""
    groups: list[list[int]] = [[0]]
    for i in range(1, values.size):
        if abs(values[i] - values[groups[-1][-1]]) < tol:
            groups[-1].append(i)
        else:
            groups.append([i])
    return groups
