"""Batched small-matrix kernels shared by the periodic solvers (plain numpy).

Everything works on stacks ``(N, n, n)`` so that the Python overhead is paid once per
period, not once per step.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rotorlab.errors import ConvergenceError, SingularPeriodicSystemError, StepSizeError

__all__ = [
    "MAX_STEPS",
    "check_liouville",
    "affine_period_map",
    "balanced_step_norm",
    "check_finite_result",
    "check_step",
    "step_limit",
    "expm_batched",
    "matvec",
    "as_columns",
    "check_unique_periodic",
    "column_sums",
    "compose_affine",
    "rk_gill_affine_maps",
    "rk_gill_step_maps",
    "taylor_expm",
    "tree_product",
]

SQRT2 = np.sqrt(2.0)
#: Gill's fourth-order Runge-Kutta tableau (Gill 1951): matrix a and weights b (the nodes
#: are the step's start, its midpoint twice and its end, see :func:`rk_gill_step_maps`).
GILL_A21 = 0.5
GILL_A31, GILL_A32 = (SQRT2 - 1.0) / 2.0, (2.0 - SQRT2) / 2.0
GILL_A42, GILL_A43 = -SQRT2 / 2.0, 1.0 + SQRT2 / 2.0
GILL_B = np.array([1.0 / 6.0, (2.0 - SQRT2) / 6.0, (2.0 + SQRT2) / 6.0, 1.0 / 6.0])


def step_limit(order: int) -> float:
    """The largest accepted ``h rho(A)`` of a fixed-step method of order ``p``.

    A step of a ``p``-th order explicit method (a Taylor polynomial of degree ``p`` of the
    step exponential, Runge-Kutta-Gill, RK4, DOP853's eighth-order formula) is, for a
    frozen ``A``, a polynomial ``R(hA)`` that agrees with ``exp(hA)`` to
    ``(h lambda)^(p+1) / (p+1)!``.  The limit is the ``z = h |lambda|`` where this local
    error reaches ``1/60`` of the step factor:
    ``z_max = ((p + 1)! / 60)^(1 / (p + 1))`` -- 1.15 for ``p = 4``, 2.63 for ``p = 8``,
    0.46 for ``p = 2``; well inside the stability regions (RK4 and the degree-4 Taylor
    polynomial are stable to ``|z| = 2.79`` on the negative real axis).  Beyond it the
    error per step grows like ``z^(p+1)`` and soon the scheme is unstable: a damped mode
    is returned with the wrong sign of its real part, or the response overflows.
    """
    p = int(order)
    return float((math.factorial(p + 1) / 60.0) ** (1.0 / (p + 1)))


def _spectral_step(system: Any, h: float, psi_extra: Any, samples: int) -> tuple[float, float]:
    """``h max |lambda(A(psi))|`` over ``samples`` equally spaced azimuths and ``psi_extra``,
    and the azimuth where it is largest."""
    T = system.period
    psi = np.arange(samples) * (T / samples)
    if psi_extra is not None:
        psi = np.append(psi, np.atleast_1d(np.asarray(psi_extra, dtype=float)))
    A = system.A_grid(psi)
    if not np.all(np.isfinite(A)):
        raise ConvergenceError(
            "the system matrix A(psi) is not finite at some azimuth", psi=psi.tolist()
        )
    rho = np.abs(np.linalg.eigvals(A)).max(axis=-1)
    k = int(np.argmax(rho))
    return float(h * rho[k]), float(psi[k])


#: Most steps per period a fixed-step solver takes (the bound of every ``steps`` option,
#: checked before anything of that size is allocated).
MAX_STEPS = 100_000


def balanced_step_norm(matrices: np.ndarray, *, within: float | None = None) -> float:
    """An upper bound of ``max_k rho(X_k)`` for a stack ``X (N, n, n)``: the 1-norm of
    ``D^-1 M D`` with ``M = max_k |X_k|`` entrywise, which bounds every
    ``||D^-1 X_k D||_1`` (similar matrices share their eigenvalues, and every induced norm
    bounds the spectral radius).

    ``D`` balances ``M`` (LAPACK ``gebal`` through :func:`scipy.linalg.matrix_balance`,
    scaling only: powers of 2, so the scaled entries are exact); a non-finite stack gives
    ``inf``.  With ``within``, the balancing of the last stack of the same size is tried
    first (any positive diagonal ``D`` gives a valid bound, and the systems a point's
    solvers check one after another are alike): its bound is returned when it is within
    ``within``, else ``M`` is balanced afresh.

    References
    ----------
    Parlett, B. N. and Reinsch, C., "Balancing a matrix for calculation of eigenvalues and
    eigenvectors", Numerische Mathematik 13, 1969, 293-304.
    """
    X = np.asarray(matrices, dtype=float)
    if X.ndim != 3:
        return math.inf
    # |X_k| <= M entrywise for every k, so ||D^-1 X_k D||_1 <= ||D^-1 M D||_1: one n x n
    # bound for the stack (the stack is read once)
    M = np.maximum(X.max(axis=0), -X.min(axis=0))
    if not np.all(np.isfinite(M)):
        return math.inf
    if within is not None:
        last = _LAST_BALANCE.get(M.shape[0])
        if last is not None:
            bound = _scaled_norm(M, last)
            if bound <= within:
                return bound
    # start-up: scipy.linalg (~0.1 s) is not imported with rotorlab.periodic
    from scipy.linalg import matrix_balance

    _, (d, _perm) = matrix_balance(M, permute=False, separate=True)
    _LAST_BALANCE[M.shape[0]] = d
    return _scaled_norm(M, d)


#: The last balancing vector of each matrix size (:func:`balanced_step_norm`'s first try).
_LAST_BALANCE: dict[int, np.ndarray] = {}


def _scaled_norm(M: np.ndarray, d: np.ndarray) -> float:
    """||D^-1 M D||_1 for D = diag(d)."""
    ratio = d[None, :] / d[:, None]  # (D^-1 M D)_ij = M_ij d_j / d_i
    return float((M * ratio).sum(axis=0).max())


def check_step(
    system: Any,
    steps: int,
    norm_step: float,
    *,
    limit: float,
    method: str,
    option: str = "steps",
    psi_worst: Any = None,
    samples: int = 32,
    matrices: np.ndarray | None = None,
) -> float:
    """Refuse a fixed step that is too large for the system (stiff or fast modes).

    ``norm_step = h max_k ||A(psi_k)||_1`` (the step diagnostic every fixed-step solver
    records) bounds ``h rho(A)``; when it is within ``limit`` the step is accepted at no
    cost.  Otherwise, given the step matrices ``matrices = h A(psi_k)``, the bound of
    :func:`balanced_step_norm` (the same norm after one diagonal similarity, which leaves the
    eigenvalues alone) is tried, at the cost of one pass over them: a second-order system
    in first-order form has entries ``omega^2`` beside ones, so its plain norm overstates
    ``rho`` by about ``omega``, the balanced one hardly.  Only when that too exceeds
    ``limit`` is ``h rho(A)`` itself computed from the eigenvalues of ``A`` at ``samples``
    equally spaced azimuths and at ``psi_worst`` (where the norm is largest), and a value
    above ``limit`` raises.

    Returns
    -------
    float
        The first bound within the limit (``norm_step``, then the balanced norm), else the
        measured ``h rho(A)``.

    Raises
    ------
    StepSizeError
        Naming the option, its value, ``h rho(A)`` found, the limit and a step count
        that would do (``needed_steps`` in the diagnostics).
    ConvergenceError
        When ``A`` is not finite.
    """
    if not np.isfinite(norm_step):
        raise ConvergenceError(
            f"{method}: the system matrix A(psi) is not finite on the step grid "
            f"(h max ||A||_1 = {norm_step})",
            steps=steps,
        )
    if norm_step <= limit:
        return float(norm_step)
    if matrices is not None:
        balanced = balanced_step_norm(matrices, within=limit)
        if balanced <= limit:
            return balanced
    h = system.period / steps
    hr, where = _spectral_step(system, h, psi_worst, samples)
    if hr > limit:
        need = int(math.ceil(steps * hr / limit))
        if need > MAX_STEPS:
            raise StepSizeError(
                f"{method}: this system cannot be resolved with a fixed step: the largest "
                f"eigenvalue modulus of A is {hr / h:.4g} per unit azimuth (at psi = "
                f"{where:.4g}), so {option} >= {need} would be needed, more than the "
                f"{MAX_STEPS} a solver takes (is a stiffness or frequency of the system "
                "unphysically large?)",
                steps=steps,
                step_spectral_radius=hr,
                limit=limit,
                needed_steps=need,
                option=option,
            )
        raise StepSizeError(
            f"{method}: {option} = {steps} is too few for this system: the largest "
            f"eigenvalue modulus of A is {hr / h:.4g} per unit azimuth (at psi = {where:.4g}), "
            f"so h rho(A) = {hr:.3g} exceeds the method's limit {limit:.3g} (beyond it the "
            f"marching is inaccurate or unstable, e.g. a stiff flap equation with a large Lock "
            f"number or flap frequency); use {option} >= {need}",
            steps=steps,
            step_spectral_radius=hr,
            limit=limit,
            needed_steps=need,
            option=option,
        )
    return hr


def check_liouville(
    method: str,
    real_parts: Any,
    mean_trace: float,
    rtol: float,
    atol: float = 1e-9,
    resolved: float = 0.0,
) -> float:
    """Refuse Floquet exponents that break Liouville's formula.

    For any linear periodic system the exponents' real parts sum to the mean trace of A,
    ``sum_i Re lambda_i = (1/T) int_0^T tr A dpsi`` (``det Phi(T) = exp int tr A``), whatever
    the system.  A solver whose arithmetic cannot resolve the system (a stiffness of 1e30,
    a monodromy spanning hundreds of orders of magnitude) breaks it; a sound result keeps
    it to its discretisation error.  Accepted: a discrepancy within ``rtol`` times
    ``max(|mean tr A|, sum_i |Re lambda_i|)`` plus ``atol`` (per unit azimuth, for systems
    whose trace is zero).  Real parts of magnitude at most ``resolved`` (the solver's
    round-off level for them) do not enlarge that scale: round-off noise of +-1e72 on
    exponents of modulus 1e81 must not excuse a sum that misses the trace -1 by 2e71
    (hypothesis found that with harmonic balance on a stiffness of 1e162).

    Returns
    -------
    float
        The discrepancy ``sum_i Re lambda_i - mean tr A``.

    Raises
    ------
    ConvergenceError
        When the discrepancy exceeds the tolerance; diagnostics ``exponent_sum``,
        ``mean_trace``, ``discrepancy``.
    """
    re = np.asarray(real_parts, dtype=float)
    total = float(np.sum(re))
    gap = total - float(mean_trace)
    big = np.abs(re)[np.abs(re) > resolved]
    scale = max(abs(float(mean_trace)), float(np.sum(big)))
    if not abs(gap) <= rtol * scale + atol:
        raise ConvergenceError(
            f"{method}: the exponents cannot be trusted: their real parts sum to {total:.6g} "
            f"per unit azimuth, but Liouville's formula requires the mean trace of A, "
            f"{float(mean_trace):.6g} (a discrepancy of {gap:.3g}, more than {rtol:g} of "
            f"{scale:.3g}); the solver's arithmetic does not resolve this system (e.g. an "
            "unphysically large stiffness, or modes whose multipliers span more orders of "
            "magnitude than floating point holds)",
            exponent_sum=total,
            mean_trace=float(mean_trace),
            discrepancy=gap,
        )
    return gap


def check_finite_result(method: str, **arrays: Any) -> None:
    """Raise :class:`ConvergenceError` naming the first non-finite result array."""
    for name, value in arrays.items():
        arr = np.asarray(value)
        if not np.all(np.isfinite(arr)):
            bad = int(np.size(arr) - np.count_nonzero(np.isfinite(arr)))
            raise ConvergenceError(
                f"{method}: the result {name} is not finite ({bad} of {arr.size} entries are "
                "NaN or infinite): the computation overflowed",
                array=name,
            )


def column_sums(X: np.ndarray) -> np.ndarray:
    """The column sums of ``|X_k|`` for a stack ``X (N, n, m)``: ``(N, m)``, whose row
    maxima are the 1-norms ``||X_k||_1``.

    Summed over a leading axis of a transposed copy: numpy's sum over the middle axis of
    ``(N, n, m)`` runs one short inner loop per column (``N m`` of them) and costs twice
    as much for the 4..14-state stacks of a sweep; the sums are the same numbers (the rows
    added one after the other in both).
    """
    return np.ascontiguousarray(np.abs(X).transpose(1, 0, 2)).sum(axis=0)


def matvec(A: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Batched matrix-vector product ``A[m] @ v[m]`` for ``(M, n, n)`` and ``(M, n)``."""
    return (A @ v[..., None])[..., 0]


def taylor_expm(X: np.ndarray, order: int) -> np.ndarray:
    r"""Truncated Taylor series :math:`\sum_{k=0}^{p} X^k / k!` of a stack ``(N, n, n)``.

    Horner form ``I + X (I + X/2 (I + X/3 (... (I + X/p))))``: ``p - 1`` batched products.
    """
    n = X.shape[-1]
    eye = np.eye(n)
    if order == 0:
        return np.broadcast_to(eye, X.shape).copy()
    B = eye + X / order
    for k in range(order - 1, 0, -1):
        B = eye + (X / k) @ B
    return B


#: Taylor degree and scaled-norm bound of :func:`expm_batched`: for alpha <= 0.8 the
#: truncation error of the degree-16 Taylor series is below
#: sum_{k > 16} 0.8^k / k! = 6.8e-17 < 2^-53 (relative to ||e^X|| >= e^-0.8 it is < 1.5e-16).
_EXPM_DEGREE = 16
_EXPM_THETA = 0.8
_INV_FACT = np.array([1.0 / math.factorial(k) for k in range(_EXPM_DEGREE + 1)])


def expm_batched(X: np.ndarray) -> np.ndarray:
    """Matrix exponentials of a stack ``(N, n, n)`` by scaling and squaring.

    The degree-16 Taylor polynomial by the Paterson-Stockmeyer scheme (powers
    ``X^2, X^3, X^4``, then Horner in ``X^4``: 6 batched products), with one scaling
    ``2^-s`` for the stack chosen from ``alpha = max(d_4, d_5)``,
    ``d_p = max_j ||X_j^p||_1^(1/p)`` (Al-Mohy and Higham 2009, Theorem 4.2: the truncation
    error is bounded by the scalar series at ``alpha``; one more product for ``X^5``,
    skipped when the bound ``d_5 <= (||X^2|| ||X^3||)^(1/5)`` already gives the ``s`` of
    ``d_4``) so that ``alpha / 2^s <= 0.8``; then ``s`` batched squarings.  The powers live in one
    preallocated ``(4, N, n, n)`` buffer and each Horner block
    ``c_0 I + c_1 X + c_2 X^2 + c_3 X^3`` is one pass over it (a ``(3,) @ (3, N n^2)``
    product), which keeps the kernel arithmetic-bound: at ``n = 60`` about 100 us per
    matrix against 130-170 us for ``scipy.linalg.expm``'s compiled Pade loop (measured,
    ``benchmarks/README.md``).  The tests compare it with ``scipy.linalg.expm`` and
    high-precision ``mpmath``.

    References
    ----------
    Al-Mohy, A. H. and Higham, N. J., "A new scaling and squaring algorithm for the matrix
    exponential", SIAM J. Matrix Anal. Appl. 31(3), 2009, 970-989.
    Paterson, M. S. and Stockmeyer, L. J., "On the number of nonscalar multiplications
    necessary to evaluate polynomials", SIAM J. Comput. 2(1), 1973, 60-66.
    """
    X = np.asarray(X, dtype=float)
    N, n = X.shape[0], X.shape[-1]
    if N == 0:
        return X.copy()
    nn = n * n
    P = np.empty((4, N, n, n))  # X, X^2, X^3, X^4
    P[0] = X
    np.matmul(X, X, out=P[1])
    np.matmul(P[1], X, out=P[2])
    np.matmul(P[1], P[1], out=P[3])

    def norm(Q: np.ndarray) -> float:  # max_j ||Q_j||_1
        return float(np.max(column_sums(Q)))

    def squarings(alpha: float) -> int:
        return 0 if alpha <= _EXPM_THETA else int(np.ceil(np.log2(alpha / _EXPM_THETA)))

    n4 = norm(P[3])
    # d_5 <= (||X^2|| ||X^3||)^(1/5): when that bound asks for the squarings d_4 does,
    # d_5 cannot ask for more and X^5 is not needed (the same s, the same result)
    bound = max(n4 ** (1.0 / 4), (norm(P[1]) * norm(P[2])) ** (1.0 / 5))
    if not np.isfinite(bound):
        raise ConvergenceError(
            "matrix exponential: the matrices are too large to exponentiate (the powers of "
            f"a matrix of norm {norm(X):.3g} overflow floating point): the system's "
            "stiffness or frequency is beyond what a step resolves",
            norm=norm(X),
        )
    s = squarings(bound)
    if s > squarings(n4 ** (1.0 / 4)):  # alpha = max(d_4, d_5) of the theorem
        s = squarings(max(n4 ** (1.0 / 4), norm(P[3] @ X) ** (1.0 / 5)))
    if s:
        f = 0.5**s
        for p in range(4):
            P[p] *= f ** (p + 1)
    flat = P.reshape(4, N * nn)
    c = _INV_FACT
    E = np.empty((N, n, n))
    B = np.empty((N, n, n))
    Ed = E.reshape(N, nn)[:, :: n + 1]
    # E = c16 X^4 + (c12 I + c13 X + c14 X^2 + c15 X^3), then E <- E X^4 + block(j)
    np.dot(c[13:17], flat, out=E.reshape(-1))
    Ed += c[12]
    for j in (2, 1, 0):
        np.matmul(E, P[3], out=B)
        np.dot(c[4 * j + 1 : 4 * j + 4], flat[:3], out=E.reshape(-1))
        E += B
        Ed += c[4 * j]
    for _ in range(s):
        np.matmul(E, E, out=B)
        E, B = B, E
    return E


def tree_product(M: np.ndarray) -> np.ndarray:
    """The ordered product ``M[N-1] @ ... @ M[1] @ M[0]`` by pairwise (tree) reduction.

    ``N - 1`` matrix products in ``ceil(log2 N)`` batched calls.
    """
    M = np.asarray(M)
    while M.shape[0] > 1:
        N = M.shape[0]
        half = N // 2
        P = M[1 : 2 * half : 2] @ M[0 : 2 * half : 2]
        M = np.concatenate([P, M[2 * half :]], axis=0) if N % 2 else P
    return M[0]


def affine_period_map(E: np.ndarray, g: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Compose the step maps ``x_{j+1} = E_j x_j + g_j`` over all steps.

    Returns ``(Phi, p)`` with ``x_N = Phi x_0 + p`` (``p = 0`` when ``g`` is ``None``),
    by a tree product of the augmented ``(n + 1) x (n + 1)`` matrices ``[[E, g], [0, 1]]``;
    for forcing columns ``g (N, n, r)`` (``r`` forcings of one system) the augmented
    matrices are ``[[E, g], [0, I_r]]`` and ``p`` is ``(n, r)``.
    """
    N, n, _ = E.shape
    if g is None:
        return tree_product(E), np.zeros(n)
    if g.ndim == 3:
        r = g.shape[-1]
        aug = np.zeros((N, n + r, n + r))
        aug[:, :n, :n] = E
        aug[:, :n, n:] = g
        aug[:, n:, n:] = np.eye(r)
        P = tree_product(aug)
        return P[:n, :n], P[:n, n:]
    aug = np.zeros((N, n + 1, n + 1))
    aug[:, :n, :n] = E
    aug[:, :n, n] = g
    aug[:, n, n] = 1.0
    P = tree_product(aug)
    return P[:n, :n], P[:n, n]


def rk_gill_step_maps(
    A0: np.ndarray,
    Am: np.ndarray,
    A1: np.ndarray,
    f0: np.ndarray,
    fm: np.ndarray,
    f1: np.ndarray,
    h: float,
) -> tuple[np.ndarray, np.ndarray]:
    r"""One Runge-Kutta-Gill step of ``q' = A q + f`` as an affine map, for all steps at once.

    For a linear system each step is exactly ``q_{j+1} = R_j q_j + r_j``; the stage
    derivatives ``k_i = K_i q + c_i`` are built as matrices (Gill 1951, coefficients
    ``GILL_*``; stage 1 at the step start, stages 2-3 at the midpoint, stage 4 at the end).

    Parameters
    ----------
    A0, Am, A1
        ``(M, n, n)``: ``A`` at the start, midpoint and end of each step.
    f0, fm, f1
        ``(M, n)``: ``f`` at the same points (or ``(M, n, r)``: ``r`` forcing columns,
        each its own forced system with the same ``A``; then ``r`` is ``(M, n, r)``).
    h
        Step length.

    Returns
    -------
    R : numpy.ndarray
        ``(M, n, n)``.
    r : numpy.ndarray
        ``(M, n)``.
    """
    n = A0.shape[-1]
    G = rk_gill_affine_maps(A0, Am, A1, *(as_columns(f) for f in (f0, fm, f1)), h)
    return G[..., :n], (G[..., n] if f0.ndim == 2 else G[..., n:])


def as_columns(f: np.ndarray) -> np.ndarray:
    """Forcing vectors ``(M, n)`` as one column ``(M, n, 1)``; columns ``(M, n, r)`` as
    they are."""
    return f[..., None] if f.ndim == 2 else f


def rk_gill_affine_maps(
    A0: np.ndarray,
    Am: np.ndarray,
    A1: np.ndarray,
    F0: np.ndarray,
    Fm: np.ndarray,
    F1: np.ndarray,
    h: float,
) -> np.ndarray:
    r"""The Runge-Kutta-Gill step maps of :func:`rk_gill_step_maps` as one array
    ``G = [R | r]`` of shape ``(M, n, n + c)`` for ``c`` forcing columns ``F (M, n, c)``:
    ``q_{j+1} = G_j [q_j; I_c]``.

    Each stage derivative is the affine map ``k_i = K_i [q; I_c]`` (``K_1 = [A_0 | F_0]``,
    ``K_i = A Y_i + [0 | F]`` with ``Y_i`` the stage's argument as a map): the matrix and
    the forcing of a stage in one product, 3 batched products in all.
    """
    n = A0.shape[-1]
    h = float(h)

    def plus_eye(X: np.ndarray) -> np.ndarray:
        """``[I | 0] + X`` in place: only the diagonal changes (a full pass saved)."""
        X.reshape(X.shape[0], -1)[:, :: X.shape[-1] + 1] += 1.0
        return X

    def stage(A: np.ndarray, Y: np.ndarray, F: np.ndarray) -> np.ndarray:
        K = A @ Y
        K[..., n:] += F
        return K

    K1 = np.concatenate([A0, F0], axis=-1)
    K2 = stage(Am, plus_eye((h * GILL_A21) * K1), Fm)
    K3 = stage(Am, plus_eye(h * (GILL_A31 * K1 + GILL_A32 * K2)), Fm)
    K4 = stage(A1, plus_eye(h * (GILL_A42 * K2 + GILL_A43 * K3)), F1)
    b1, b2, b3, b4 = (float(b) for b in GILL_B)
    return plus_eye(h * (b1 * K1 + b2 * K2 + b3 * K3 + b4 * K4))


def compose_affine(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
    """The affine map ``X o Y`` of maps ``[Phi | p] (..., n, n + c)`` acting on
    ``[q; I_c]``: ``[X_Phi Y_Phi | X_Phi Y_p + X_p]`` (batched over leading axes)."""
    n = X.shape[-2]
    out = X[..., :n] @ Y
    out[..., n:] += X[..., n:]
    return out


def check_unique_periodic(
    M: np.ndarray, method: str, *, rtol: float, what: str = "I - Phi(T)"
) -> float:
    """Refuse a monodromy with a multiplier at (or numerically near) 1.

    The forced periodic response is unique only when ``det(I - M) != 0`` (seed paper,
    after Eq. 22).  The measure is ``sigma_min(I - M) / (1 + ||M||_2)``, the distance of
    ``I - M`` from singularity relative to the size of its two terms (about ``|1 - mu|``
    for the multiplier ``mu`` closest to 1); below ``rtol`` the error is raised and reports
    that multiplier.

    Returns
    -------
    float
        The measure ``sigma_min(I - M) / (1 + ||M||_2)``.
    """
    n = M.shape[0]
    if not np.all(np.isfinite(M)):
        raise ConvergenceError(
            f"{method}: the period map in {what} is not finite (the marching overflowed), so "
            "no periodic solution can be formed",
            rcond=float("nan"),
        )
    # the singular values of I - M and of M in one call (numpy.linalg.norm(M, 2) is the
    # largest singular value of M, computed the same way)
    sv = np.linalg.svd(np.stack([np.eye(n) - M, M]), compute_uv=False)
    measure = float(sv[0, -1]) / (1.0 + float(sv[1, 0]))
    if not measure >= rtol:
        mu = np.linalg.eigvals(M)
        k = int(np.argmin(np.abs(1.0 - mu)))
        raise SingularPeriodicSystemError(
            f"{method}: det({what}) is numerically zero, so the forced system has no unique "
            f"periodic solution: the multiplier closest to 1 is {mu[k]:.12g} "
            f"(|1 - mu| = {abs(1.0 - mu[k]):.3g}); sigma_min({what}) / (1 + ||Phi||) = "
            f"{measure:.3g} < singular_tol = {rtol:.3g}",
            closest_multiplier=complex(mu[k]),
            distance_from_one=float(abs(1.0 - mu[k])),
            rcond=measure,
            singular_tol=rtol,
        )
    return measure
