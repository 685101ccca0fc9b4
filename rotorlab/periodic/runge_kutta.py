r"""Exponential-free fixed-step explicit Runge-Kutta solver, batched over steps.

``"runge-kutta"`` (:class:`RungeKuttaSolver`).  For the linear system
``q' = A(psi) q + f(psi)`` one step of an explicit ``s``-stage Runge-Kutta method with
tableau ``(a, b, c)`` is exactly an affine map ``q_{k+1} = M_k q_k + m_k``:

.. math::

    Y_i = I + h \sum_{j<i} a_{ij} K_j,\qquad K_i = A(\psi_k + c_i h)\, Y_i,\qquad
    M_k = I + h \sum_i b_i K_i,

with the same recursion on vectors for the forced increment ``m_k`` (stage vectors
``y_i = h sum_j a_ij k_j``, ``k_i = A_i y_i + f_i``, ``m_k = h sum_i b_i k_i``).  The
stage matrices of *all* steps are built at once: one batched ``(N, n, n)`` product per
stage, no matrix exponential.  ``Phi(T) = M_{N-1} ... M_0`` by
:func:`~rotorlab.periodic._linalg.tree_product`; the periodic response is the exact fixed
point of the discrete period map (:func:`~rotorlab.periodic._linalg.affine_period_map`),
marched over one period.

Tableaux (:data:`TABLEAUX`): ``"dop853"`` (the eighth-order 12-stage formula of Dormand
and Prince, the propagating formula of ``DOP853``), ``"rk4"`` (the classical fourth-order
method).  The global error of ``Phi(T)`` is ``O(h^p)``, ``p`` the order.

Two implementation details matter for speed at ``n ~ 60`` (see ``benchmarks/README.md``):

* the steps are processed in blocks whose stage matrices fit in the L2 cache
  (``block_bytes``), so that the stage combinations ``I + h sum_j a_ij K_j`` are
  cache-bound rather than memory-bound;
* rows of ``A`` that are the same unit vector ``e_j`` at every sample (the kinematic rows
  ``q_i' = q_j`` of a second-order system in first-order form) are detected
  (``kinematic="auto"``) and their stage products are copies of rows of ``Y_i``: the
  result is the same (``1.0 * y + 0.0 * z`` is exact), the products cost ``n_var / n``.

References
----------
Dormand, J. R. and Prince, P. J., "A family of embedded Runge-Kutta formulae", J. Comput.
Appl. Math. 6, 1980, 19-26; Prince, P. J. and Dormand, J. R., "High order embedded
Runge-Kutta formulae", J. Comput. Appl. Math. 7, 1981, 67-75.
Hairer, E., Norsett, S. P. and Wanner, G., *Solving Ordinary Differential Equations I*,
2nd ed., Springer, 1993, section II.5 and the code ``DOP853`` (coefficients of its
eighth-order formula, 30 digits).
Kutta, W., "Beitrag zur naeherungsweisen Integration totaler Differentialgleichungen",
Z. Math. Phys. 46, 1901, 435-453 (classical RK4).
Butcher, J. C., *Numerical Methods for Ordinary Differential Equations*, 3rd ed., Wiley,
2016, section 3.1 (order conditions, rooted trees).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.errors import InputError
from rotorlab.periodic._linalg import (
    MAX_STEPS,
    affine_period_map,
    check_finite_result,
    check_step,
    check_unique_periodic,
    step_limit,
    tree_product,
)
from rotorlab.periodic.base import PeriodicSolver
from rotorlab.periodic.floquet import FloquetResult
from rotorlab.periodic.response import PeriodicResponse, hermite_interpolant
from rotorlab.periodic.system import LinearPeriodicSystem

__all__ = ["TABLEAUX", "ButcherTableau", "RungeKuttaSolver", "rk_step_maps"]


@dataclass(frozen=True, eq=False)
class ButcherTableau:
    """An explicit Runge-Kutta tableau.

    Attributes
    ----------
    name
        Key in :data:`TABLEAUX`.
    a
        ``(s, s)`` strictly lower-triangular stage matrix.
    b
        ``(s,)`` weights.
    c
        ``(s,)`` nodes (fractions of the step, ``c_i = sum_j a_ij``).
    order
        Classical order ``p`` (global error ``O(h^p)``).
    reference
        Where the coefficients come from.
    """

    name: str
    a: np.ndarray
    b: np.ndarray
    c: np.ndarray
    order: int
    reference: str
    #: Per stage, the first and one-past-last nonzero column of ``a`` (computed).
    spans: tuple[tuple[int, int], ...] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        a = np.asarray(self.a, dtype=float)
        s = a.shape[0]
        if a.shape != (s, s) or np.any(np.triu(a) != 0.0):
            raise InputError(f"tableau {self.name!r}: a must be strictly lower triangular")
        spans = []
        for i in range(s):
            nz = np.nonzero(a[i, :i])[0]
            spans.append((int(nz[0]), int(nz[-1]) + 1) if nz.size else (0, 0))
        object.__setattr__(self, "spans", tuple(spans))

    @property
    def stages(self) -> int:
        """Number of stages ``s``."""
        return int(self.b.size)


def _rk4() -> ButcherTableau:
    a = np.zeros((4, 4))
    a[1, 0] = a[2, 1] = 0.5
    a[3, 2] = 1.0
    return ButcherTableau(
        "rk4",
        a,
        np.array([1.0, 2.0, 2.0, 1.0]) / 6.0,
        np.array([0.0, 0.5, 0.5, 1.0]),
        4,
        "Kutta (1901): the classical fourth-order method",
    )


def _dop853() -> ButcherTableau:
    # length: a data table -- the a, b, c of the 12 stages to 30 digits, as published.
    # Eighth-order propagating formula of DOP853 (Hairer, Norsett and Wanner 1993; Prince
    # and Dormand 1981), stages 1-12, coefficients to 30 digits as published with DOP853.
    a = np.zeros((12, 12))
    a[1, 0] = 5.26001519587677318785587544488e-2
    a[2, :2] = [1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2]
    a[3, [0, 2]] = [2.95875854768068491816892993775e-2, 8.87627564304205475450678981324e-2]
    a[4, [0, 2, 3]] = [
        2.41365134159266685502369798665e-1,
        -8.84549479328286085344864962717e-1,
        9.24834003261792003115737966543e-1,
    ]
    a[5, [0, 3, 4]] = [
        3.7037037037037037037037037037e-2,
        1.70828608729473871279604482173e-1,
        1.25467687566822425016691814123e-1,
    ]
    a[6, [0, 3, 4, 5]] = [
        3.7109375e-2,
        1.70252211019544039314978060272e-1,
        6.02165389804559606850219397283e-2,
        -1.7578125e-2,
    ]
    a[7, [0, 3, 4, 5, 6]] = [
        3.70920001185047927108779319836e-2,
        1.70383925712239993810214054705e-1,
        1.07262030446373284651809199168e-1,
        -1.53194377486244017527936158236e-2,
        8.27378916381402288758473766002e-3,
    ]
    a[8, [0, 3, 4, 5, 6, 7]] = [
        6.24110958716075717114429577812e-1,
        -3.36089262944694129406857109825,
        -8.68219346841726006818189891453e-1,
        2.75920996994467083049415600797e1,
        2.01540675504778934086186788979e1,
        -4.34898841810699588477366255144e1,
    ]
    a[9, [0, 3, 4, 5, 6, 7, 8]] = [
        4.77662536438264365890433908527e-1,
        -2.48811461997166764192642586468,
        -5.90290826836842996371446475743e-1,
        2.12300514481811942347288949897e1,
        1.52792336328824235832596922938e1,
        -3.32882109689848629194453265587e1,
        -2.03312017085086261358222928593e-2,
    ]
    a[10, [0, 3, 4, 5, 6, 7, 8, 9]] = [
        -9.3714243008598732571704021658e-1,
        5.18637242884406370830023853209,
        1.09143734899672957818500254654,
        -8.14978701074692612513997267357,
        -1.85200656599969598641566180701e1,
        2.27394870993505042818970056734e1,
        2.49360555267965238987089396762,
        -3.0467644718982195003823669022,
    ]
    a[11, [0, 3, 4, 5, 6, 7, 8, 9, 10]] = [
        2.27331014751653820792359768449,
        -1.05344954667372501984066689879e1,
        -2.00087205822486249909675718444,
        -1.79589318631187989172765950534e1,
        2.79488845294199600508499808837e1,
        -2.85899827713502369474065508674,
        -8.87285693353062954433549289258,
        1.23605671757943030647266201528e1,
        6.43392746015763530355970484046e-1,
    ]
    b = np.zeros(12)
    b[[0, 5, 6, 7, 8, 9, 10, 11]] = [
        5.42937341165687622380535766363e-2,
        4.45031289275240888144113950566,
        1.89151789931450038304281599044,
        -5.8012039600105847814672114227,
        3.1116436695781989440891606237e-1,
        -1.52160949662516078556178806805e-1,
        2.01365400804030348374776537501e-1,
        4.47106157277725905176885569043e-2,
    ]
    c = np.array(
        [
            0.0,
            0.526001519587677318785587544488e-01,
            0.789002279381515978178381316732e-01,
            0.118350341907227396726757197510,
            0.281649658092772603273242802490,
            0.333333333333333333333333333333,
            0.25,
            0.307692307692307692307692307692,
            0.651282051282051282051282051282,
            0.6,
            0.857142857142857142857142857142,
            1.0,
        ]
    )
    return ButcherTableau(
        "dop853",
        a,
        b,
        c,
        8,
        "Prince and Dormand (1981); Hairer, Norsett and Wanner (1993), DOP853 eighth-order formula",
    )


#: The available tableaux, by name.
TABLEAUX: dict[str, ButcherTableau] = {t.name: t for t in (_dop853(), _rk4())}

#: Stage and sample matrices of one block of steps are kept below this size (measured best
#: on the development machine, 2 MB L2 cache per core: 1.4 - 2.8 MB; see
#: benchmarks/README.md).
_BLOCK_BYTES = 2_800_000
#: ``kinematic="auto"`` uses the kinematic rows from this size on (below it the extra
#: slicing costs more than the saved arithmetic).
_KINEMATIC_MIN_N = 32


def _runs(rows: np.ndarray, cols: np.ndarray | None = None) -> list[tuple[int, int, int]]:
    """Group ascending ``rows`` (with ``cols``) into runs ``(row0, col0, length)`` in which
    both advance by one."""
    cols = rows if cols is None else cols
    out: list[tuple[int, int, int]] = []
    for r, c in zip(rows.tolist(), cols.tolist(), strict=True):
        if out and out[-1][0] + out[-1][2] == r and out[-1][1] + out[-1][2] == c:
            r0, c0, L = out[-1]
            out[-1] = (r0, c0, L + 1)
        else:
            out.append((r, c, 1))
    return out


def rk_step_maps(
    system: LinearPeriodicSystem,
    steps: int,
    tableau: ButcherTableau,
    *,
    forced: bool = False,
    kinematic: bool = True,
    block_bytes: int = _BLOCK_BYTES,
) -> tuple[np.ndarray, np.ndarray | None, dict[str, Any]]:
    r"""Affine step maps ``q_{k+1} = M_k q_k + m_k`` of an explicit Runge-Kutta method.

    Parameters
    ----------
    system
        The periodic system; ``A`` (and ``f``) are evaluated once on all stage azimuths
        ``psi_k + c_i h`` (distinct nodes only; ``c = 1`` reuses the next step's ``c = 0``).
    steps
        ``N``, steps per period, ``h = T / N``.
    tableau
        The Runge-Kutta tableau.
    forced
        Also build the forced increments ``m_k``.
    kinematic
        Exploit rows of ``A`` that are a constant unit vector (rows ``q_i' = q_j``: their
        stage products are copies), for ``n >= 32``.  Unit rows of ``A(0)`` are candidates,
        confirmed exactly on every block's samples (a block where one differs is done
        densely).
    block_bytes
        Size bound (bytes) of one block's stage and sample matrices.

    Returns
    -------
    M : numpy.ndarray
        ``(N, n, n)``.
    m : numpy.ndarray or None
        ``(N, n)`` (``None`` unless ``forced``).
    diagnostics : dict
        ``steps``, ``tableau``, ``order``, ``evaluations``, ``kinematic_rows``,
        ``block_steps``, ``max_step_norm`` (``h max_k ||A(psi_k)||_1`` over the step starts,
        an upper bound of ``h |lambda(A)|`` there) and ``psi_max_step_norm`` (where).
    """
    # length: 32 of its lines are the numpydoc docstring; the rest is one blocked kernel
    # whose buffers, stage tables and kinematic-row runs are shared by its two loops
    N, n, T = steps, system.n, system.period
    h = T / N
    s = tableau.stages
    a, b, c = tableau.a, tableau.b, tableau.c
    # distinct nodes in [0, 1); a stage at c = 1 uses node 0 of the next step
    nodes: list[float] = [0.0]
    stage_node: list[tuple[int, int]] = []
    for ci in c.tolist():
        key, shift = (0.0, 1) if ci == 1.0 else (ci, 0)
        if key not in nodes:
            nodes.append(key)
        stage_node.append((nodes.index(key), shift))
    U = len(nodes)
    # step-major azimuths psi[k U + u] = (k + c_u) h, k < N, plus psi[N U] = T: the points of
    # steps k0 .. k1-1 and node 0 of step k1 are the contiguous slice [k0 U, k1 U + 1)
    psi = np.append((np.arange(N)[:, None] + np.asarray(nodes)[None, :]).ravel() * h, T)

    block = max(1, min(N, int(block_bytes // ((s + U + 1) * n * n * 8))))
    nn = n * n
    Kbuf = np.empty((s, block * nn))
    Ybuf = np.empty(block * nn)
    M = np.empty((N, n, n))
    Mflat = M.reshape(N, nn)
    ha = h * a
    hb = h * b
    spans = tableau.spans
    bnz = np.nonzero(b)[0]
    blo, bhi = int(bnz[0]), int(bnz[-1]) + 1
    m_out = np.empty((N, n)) if forced else None
    kf = np.empty((s, block, n))

    # candidate kinematic rows: unit rows of A(0), confirmed on every block's samples
    rows = cols = np.zeros(0, dtype=int)
    A_first = system.A_grid(psi[:1])[0]
    if kinematic and n >= _KINEMATIC_MIN_N:
        nz = A_first != 0.0
        rows = np.nonzero((nz.sum(axis=1) == 1) & (A_first.max(axis=1) == 1.0))[0]
        cols = np.argmax(nz[rows], axis=1) if rows.size else rows
    kin_runs = _runs(rows, cols)
    cand_runs = _runs(rows)
    var_runs = [(r0, L) for r0, _, L in _runs(np.setdiff1d(np.arange(n), rows))]
    blocks_kinematic = 0
    max_norm = 0.0
    psi_max_norm = 0.0

    for k0 in range(0, N, block):
        k1 = min(N, k0 + block)
        L = k1 - k0
        Ab = system.A_grid(psi[k0 * U : k1 * U + 1])
        starts = np.abs(Ab[::U]).sum(axis=1).max(axis=-1)
        j = int(np.argmax(starts))
        if not starts[j] <= max_norm:  # also records a NaN norm
            max_norm = float(starts[j])
            psi_max_norm = float(psi[(k0 + j) * U]) if k0 + j < N else 0.0
        use_kin = bool(rows.size) and all(
            (Ab[:, r0 : r0 + rl, :] == A_first[r0 : r0 + rl]).all() for r0, _, rl in cand_runs
        )
        blocks_kinematic += use_kin
        Kv = Kbuf[:, : L * nn]
        Y = Ybuf[: L * nn].reshape(L, n, n)
        diagY = Ybuf[: L * nn].reshape(L, nn)[:, :: n + 1]
        for i in range(s):
            u, sh = stage_node[i]
            Ai = Ab[sh * U + u : (sh + L) * U : U]
            Ki = Kv[i].reshape(L, n, n)
            j0, j1 = spans[i]
            if j1 == 0:  # Y_i = I: K_i = A_i
                Ki[...] = Ai
                continue
            np.dot(ha[i, j0:j1], Kv[j0:j1], out=Ybuf[: L * nn])
            diagY += 1.0
            if not use_kin:
                np.matmul(Ai, Y, out=Ki)
            else:
                for r0, rl in var_runs:
                    np.matmul(Ai[:, r0 : r0 + rl, :], Y, out=Ki[:, r0 : r0 + rl, :])
                for r0, c0, rl in kin_runs:
                    Ki[:, r0 : r0 + rl, :] = Y[:, c0 : c0 + rl, :]
        np.dot(hb[blo:bhi], Kv[blo:bhi], out=Mflat[k0:k1].reshape(-1))
        Mflat[k0:k1, :: n + 1] += 1.0
        if m_out is not None:
            fb = system.f_grid(psi[k0 * U : k1 * U + 1])
            for i in range(s):
                u, sh = stage_node[i]
                Ai = Ab[sh * U + u : (sh + L) * U : U]
                fi = fb[sh * U + u : (sh + L) * U : U]
                j0, j1 = spans[i]
                if j1 == 0:
                    kf[i, :L] = fi
                    continue
                y = np.tensordot(ha[i, j0:j1], kf[j0:j1, :L], axes=1)
                kf[i, :L] = (Ai @ y[..., None])[..., 0] + fi
            m_out[k0:k1] = np.tensordot(hb, kf[:, :L], axes=1)
    diag = {
        "steps": N,
        "tableau": tableau.name,
        "order": tableau.order,
        "evaluations": int(psi.size),
        "kinematic_rows": int(rows.size) if blocks_kinematic else 0,
        "block_steps": block,
        "max_step_norm": h * max_norm,
        "psi_max_step_norm": psi_max_norm,
    }
    return M, m_out, diag


@attrs.frozen(kw_only=True)
class RungeKuttaSolver(PeriodicSolver):
    r"""Fixed-step explicit Runge-Kutta monodromy and response (registered ``"runge-kutta"``).

    The step maps of all ``steps`` steps are built as batched products (one per stage,
    :func:`rk_step_maps`), ``Phi(T)`` is their ordered product; no matrix exponential.

    Parameters
    ----------
    tableau
        ``"dop853"`` (default; eighth order, 12 stages, 11 products per step) or ``"rk4"``
        (fourth order, 4 stages, 3 products per step).
    steps
        Steps per period for ``Phi(T)`` (default 24: exponent error 3e-6 per rev for the
        benchmark's modes up to 5/rev, 2.5e-12 for the rigid flap at mu = 0.3; the error falls as
        ``h^8``, see ``benchmarks/README.md``).
    response_steps
        Steps per period for the periodic response (its nodes; default 128).
    kinematic
        ``"auto"`` (default): detect rows of ``A`` that are a constant unit vector and
        copy instead of multiplying them; ``"off"``: dense products everywhere (the same
        result).
    singular_tol
        Smallest acceptable ``sigma_min(I - M) / (1 + ||M||)`` of the discrete period map
        for the response (see :func:`~rotorlab.periodic._linalg.check_unique_periodic`).
    step_limit
        Largest accepted ``h rho(A)`` (default :func:`~rotorlab.periodic._linalg.step_limit`
        of the tableau's order: 2.63 for dop853, 1.15 for rk4); a larger one raises
        :class:`~rotorlab.errors.StepSizeError` naming a step count that would do.

    Notes
    -----
    Cost of ``floquet``: ``N (s - 1)`` batched products of ``n x n`` matrices (times
    ``n_var / n`` with kinematic rows), ``N - 1`` products of the tree, ``~N s`` evaluations
    of ``A`` (distinct nodes only).  Error of ``Phi(T)``: ``O(h^p)``.  An explicit method is
    only stable for ``h lambda`` inside its stability region (on the imaginary axis
    ``|h lambda| <= 2.83`` for RK4, ``<= 5.96`` for DOP853's eighth-order formula, from the
    stability functions of the tableaux): for
    ``max |lambda| h`` above it the result is garbage, flagged by the diagnostic
    ``max_step_norm`` (an upper bound of ``h |lambda|``).
    """

    name: ClassVar[str] = "runge-kutta"

    tableau: str = option(
        "dop853", kind="name", choices=tuple(sorted(TABLEAUX)), doc="Butcher tableau"
    )
    steps: int = option(
        24, kind="integer", low=1, high=MAX_STEPS, doc="steps per period for Phi(T)"
    )
    response_steps: int = option(
        128, kind="integer", low=1, high=MAX_STEPS, doc="steps per period of the periodic response"
    )
    kinematic: str = option(
        "auto", kind="name", choices=("auto", "off"), doc="copy kinematic rows of A"
    )
    singular_tol: float = option(
        1e-6, low=0.0, low_open=True, doc="smallest accepted sigma_min(I - M) / (1 + |M|)"
    )
    step_limit: float | None = option(
        None, low=0.0, low_open=True, optional=True, doc="largest accepted h rho(A) of a step"
    )

    def _maps(self, system: LinearPeriodicSystem, steps: int, forced: bool):
        tab = TABLEAUX[self.tableau]
        M, m, diag = rk_step_maps(
            system, steps, tab, forced=forced, kinematic=self.kinematic == "auto"
        )
        diag["step_spectral_bound"] = check_step(
            system,
            steps,
            diag["max_step_norm"],
            limit=step_limit(tab.order) if self.step_limit is None else self.step_limit,
            method=self.name,
            option="response_steps" if forced else "steps",
            psi_worst=diag["psi_max_step_norm"],
        )
        return M, m, diag

    def monodromy(self, system: LinearPeriodicSystem) -> np.ndarray:
        """The approximate monodromy ``Phi(T)``, ``(n, n)``."""
        system = self._check_system(system)
        M, _, _ = self._maps(system, self.steps, False)
        return tree_product(M)

    def floquet(self, system: LinearPeriodicSystem) -> FloquetResult:
        system = self._check_system(system)
        M, _, diag = self._maps(system, self.steps, False)
        return FloquetResult.from_monodromy(tree_product(M), system.period, self.name, **diag)

    def periodic_response(self, system: LinearPeriodicSystem) -> PeriodicResponse:
        """The periodic response at ``response_steps`` nodes per period.

        ``q_0`` is the exact fixed point of the discrete period map
        ``q_N = Phi_h q_0 + p_h`` (``Phi_h, p_h`` composed from the affine step maps), so the
        returned nodal values are exactly periodic for the scheme and ``O(h^p)`` accurate;
        between the nodes a cubic Hermite interpolant with the ODE slopes ``A q + f``.
        """
        system = self._check_system(system)
        N = self.response_steps
        M, m, diag = self._maps(system, N, True)
        assert m is not None
        Phi, p = affine_period_map(M, m)
        diag["rcond"] = check_unique_periodic(
            Phi, self.name, rtol=self.singular_tol, what="I - Phi_h (discrete period map)"
        )
        q = np.linalg.solve(np.eye(system.n) - Phi, p)
        traj = np.empty((N, system.n))
        for k in range(N):
            traj[k] = q
            q = M[k] @ q + m[k]
        check_finite_result(self.name, q=traj)
        T = system.period
        psi = np.arange(N) * (T / N)
        closure = float(np.max(np.abs(q - traj[0])))
        scale = float(np.max(np.abs(traj)))
        diag.update(
            response_steps=N,
            initial_condition="fixed point of the discrete period map",
            periods=1,
            period_differences=[closure / scale if scale > 0 else 0.0],
        )
        Ag = system.A_grid(psi)
        dq = (Ag @ traj[..., None])[..., 0] + system.f_grid(psi)
        return PeriodicResponse(
            psi=psi,
            q=traj,
            period=T,
            method=self.name,
            interpolant=hermite_interpolant(psi, traj, dq, T),
            diagnostics=diag,
        )
