r"""Transition-matrix solvers: the seed paper's method and a fourth-order Magnus variant.

``"transition-matrix"`` (:class:`TransitionMatrixSolver`), seed paper section 3.3 and its
Ref. 23 (Friedmann, Hammond and Woo, 1977):

* the period is cut into ``N = steps`` equal steps ``h = T / N``; on step ``j`` the matrix
  ``A`` is held constant at a sample point (``sampling="midpoint"``, the default:
  ``psi_j + h/2``; or ``"endpoint"``: ``psi_j``);
* each step's exponential ``exp(A_j h)`` is replaced by its Taylor polynomial of degree
  ``taylor_order`` (the paper: 4);
* ``Phi(T) = E_{N-1} ... E_1 E_0`` (tree product).

Holding ``A`` constant is a second-order approximation with midpoint sampling (first-order
with end-point sampling), whatever the Taylor degree >= 2: the global error of ``Phi(T)`` is
``O(h^2)`` (``O(h)``).  See ``docs/theory/periodic.md``.

Periodic response of ``q' = A q + f``:

* ``initial_condition="consistent"`` (default): the fixed point of the discrete
  Runge-Kutta-Gill one-period map, ``q0 = (I - M_rk)^{-1} p_rk``, exactly periodic for the
  marching scheme and fourth-order accurate;
* ``initial_condition="eq23"``: the paper's Eq. (23), ``q0 = (I - Phi)^{-1} Phi
  int_0^T Phi(s)^{-1} f(s) ds``, with the integrand held constant on each step (so
  ``Phi(T) Phi(s_j)^{-1} = Phi(T, s_j)`` is summed, no inverses), second-order accurate;

then Runge-Kutta-Gill marching with ``response_steps`` steps per period (paper: 126) until
successive periods agree to ``tol`` (paper: compare ``q(0), q(2 pi), q(4 pi), q(6 pi)``).

``"magnus4"`` (:class:`Magnus4Solver`): each step's propagator is
``exp(Omega_j)`` with the fourth-order Magnus expansion on two Gauss points,
``Omega = h/2 (A_1 + A_2) + sqrt(3)/12 h^2 [A_2, A_1]`` (Iserles and Norsett 1999;
Blanes, Casas, Oteo and Ros 2009, Eq. 253), so ``Phi(T)`` is fourth-order in ``h``.

References
----------
Seed paper, section 3.3, Eqs. (18)-(23).
Friedmann, P. P., Hammond, C. E. and Woo, T.-H., "Efficient numerical treatment of periodic
systems with application to stability problems", Int. J. Numer. Meth. Engng 11, 1977,
1117-1136 (the seed's Ref. 23).
Gill, S., "A process for the step-by-step integration of differential equations in an
automatic digital computing machine", Proc. Cambridge Phil. Soc. 47, 1951, 96-108.
Blanes, S., Casas, F., Oteo, J. A. and Ros, J., "The Magnus expansion and some of its
applications", Physics Reports 470, 2009, 151-238.
"""

from __future__ import annotations

import math
from abc import abstractmethod
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._checks import check_int, check_positive
from rotorlab._fields import option
from rotorlab.errors import ConvergenceError, InputError
from rotorlab.periodic._linalg import (
    MAX_STEPS,
    affine_period_map,
    as_columns,
    check_finite_result,
    check_step,
    check_unique_periodic,
    column_sums,
    compose_affine,
    expm_batched,
    matvec,
    rk_gill_affine_maps,
    step_limit,
    taylor_expm,
    tree_product,
)
from rotorlab.periodic.base import PeriodicSolver
from rotorlab.periodic.floquet import FloquetResult
from rotorlab.periodic.response import PeriodicResponse, hermite_interpolant
from rotorlab.periodic.system import LinearPeriodicSystem

__all__ = ["Magnus4Solver", "Magnus6Solver", "TransitionMatrixSolver", "rk_gill_response"]

_INITIAL_CONDITIONS = ("consistent", "eq23")

#: Largest accepted h rho(A) of the Magnus solvers: the Magnus series converges for
#: int ||A|| < pi over a step (Blanes, Casas, Oteo and Ros 2009, sec. 2.7.2).
_MAGNUS_LIMIT = math.pi


def rk_gill_response(
    system: LinearPeriodicSystem,
    steps: int,
    *,
    q0: np.ndarray | None = None,
    tol: float = 1e-8,
    max_periods: int = 50,
    min_periods: int = 1,
    singular_tol: float = 1e-6,
    method: str = "rk-gill",
    limit: float | None = None,
    forcing: Any = None,
) -> PeriodicResponse:
    """Periodic response by Runge-Kutta-Gill marching at ``steps`` steps per period.

    Parameters
    ----------
    system
        The forced system.
    steps
        Number of RK-Gill steps per period (``h = T / steps``).
    q0
        Initial condition; ``None`` uses the fixed point of the discrete one-period map
        (exactly periodic).
    tol
        Convergence: ``max |q(kT) - q((k-1)T)| <= tol * max |q|`` over the last period.
    max_periods, min_periods
        Bounds on the number of periods marched.
    singular_tol
        Singularity threshold of ``I - M_rk`` (see
        :func:`~rotorlab.periodic._linalg.check_unique_periodic`).
    method
        Name reported in the result.
    limit
        Largest accepted ``h rho(A)`` (default :func:`~rotorlab.periodic._linalg.step_limit`
        of order 4: 1.15; RK-Gill is unstable on the real axis beyond ``h |lambda| = 2.79``).
    forcing
        Optional ``forcing(psi) -> (m, n, r)`` on a 1-D grid: ``r`` forcing columns that
        replace ``system.f``, each the forcing of its own response (one system with ``r``
        right-hand sides: the step matrices are built once).  The result's ``q`` is then
        ``(M, n r)``, column ``i r + j`` the state ``i`` of the response to column ``j``;
        only with ``q0=None``.

    Raises
    ------
    StepSizeError
        When ``steps`` is too few for the system (stiff or fast modes), with a step count
        that would do.
    SingularPeriodicSystemError, ConvergenceError
    """
    # length: 37 of the function's lines are the numpydoc docstring (the march is
    # _march_periods, the forcing check _forcing_columns)
    if not isinstance(system, LinearPeriodicSystem):
        raise InputError(f"system must be a LinearPeriodicSystem, got {system!r}")
    M = check_int("steps", steps, minimum=1)
    tol = check_positive("tol", tol)
    max_periods = check_int("max_periods", max_periods, minimum=1)
    min_periods = check_int("min_periods", min_periods, minimum=1)
    if q0 is not None:
        if forcing is not None:
            raise InputError("q0 cannot be given with forcing columns (the fixed point is used)")
        q0 = np.asarray(q0, dtype=float)
        if q0.shape != (system.n,) or not np.all(np.isfinite(q0)):
            raise InputError(f"q0 must be a finite array of shape ({system.n},), got {q0!r}")
    T = system.period
    h = T / M
    grid = np.arange(2 * M) * (0.5 * h)
    Ag = system.A_grid(grid)
    fg = system.f_grid(grid) if forcing is None else _forcing_columns(system, forcing, grid)
    A0, Am = Ag[0::2], Ag[1::2]
    norms = column_sums(A0).max(axis=-1)
    worst = int(np.argmax(norms))
    diag_step = check_step(
        system,
        M,
        h * float(norms[worst]),
        limit=step_limit(4) if limit is None else float(limit),
        method=method,
        option="response_steps",
        psi_worst=grid[2 * worst],
        matrices=h * Ag,
    )
    check_finite_result(method, f=fg)
    n = system.n
    F0, Fm = as_columns(fg[0::2]), as_columns(fg[1::2])
    A1 = np.concatenate([A0[1:], A0[:1]])  # the next step's start (np.roll by -1)
    F1 = np.concatenate([F0[1:], F0[:1]])
    maps = _BlockMaps(rk_gill_affine_maps(A0, Am, A1, F0, Fm, F1, h))
    diagnostics: dict[str, Any] = {"response_steps": M, "response_step_norm": diag_step}
    if q0 is None:
        period_map = maps.ends[-1]  # [M_rk | p_rk]
        M_rk = period_map[:, :n]
        diagnostics["rcond"] = check_unique_periodic(
            M_rk, method, rtol=singular_tol, what="I - M_rk (Runge-Kutta-Gill period map)"
        )
        q0 = np.linalg.solve(np.eye(n) - M_rk, period_map[:, n:])
        diagnostics["initial_condition"] = "consistent"
    else:
        q0 = q0[:, None]
    traj, diffs = _march_periods(
        maps,
        q0,
        tol=tol,
        max_periods=max_periods,
        min_periods=min_periods,
        method=method,
        step_bound=diag_step,
    )
    diagnostics.update(periods=len(diffs), period_differences=diffs)
    check_finite_result(method, q=traj)
    # (M, n) for one forcing, else the columns' responses side by side, (M, n r)
    dq = (A0 @ traj + F0).reshape(M, -1)
    out = traj.reshape(M, -1).copy()
    if forcing is not None:
        diagnostics["forcing_columns"] = int(fg.shape[-1])
    psi = grid[0::2]
    return PeriodicResponse(
        psi=psi,
        q=out,
        period=T,
        method=method,
        interpolant=hermite_interpolant(psi, out.copy(), dq, T),
        diagnostics=diagnostics,
    )


def _forcing_columns(system: LinearPeriodicSystem, forcing: Any, grid: np.ndarray) -> np.ndarray:
    """``forcing(grid)`` checked to be ``(m, n, r)`` (:func:`rk_gill_response`)."""
    fg = np.asarray(forcing(grid), dtype=float)
    if fg.ndim != 3 or fg.shape[:2] != (grid.size, system.n):
        raise InputError(
            f"forcing evaluated on {grid.size} azimuths must have shape ({grid.size}, "
            f"{system.n}, r), got {fg.shape}"
        )
    return fg


class _BlockMaps:
    """The affine maps of a period of steps ``q_{j+1} = G_j [q_j; I_c]`` (``G (M, n, n + c)``,
    :func:`~rotorlab.periodic._linalg.rk_gill_affine_maps`), composed for marching by
    blocks of about sqrt(M) steps.

    ``within[b, i]``: from the start of block ``b`` to its state ``i`` (``i < B``), built
    for all blocks at once in ``B`` batched products; ``ends[b]``: from the period's start
    to the end of block ``b`` (the blocks' own maps composed in sequence, ``ends[-1]`` the
    period map ``[M | p]``).  A period's states from ``q_0`` are then two batched products
    (:meth:`march`) instead of ``M`` steps; the products are associated differently than
    in a step-by-step march, which changes the states at the rounding level.
    """

    def __init__(self, G: np.ndarray) -> None:
        M, n, nc = G.shape
        B = max(1, round(math.sqrt(M)))
        nb = -(-M // B)
        pad = nb * B - M
        if pad:  # identity steps without forcing leave the state alone
            G = np.concatenate([G, np.broadcast_to(np.eye(n, nc), (pad, n, nc))])
        Gb = G.reshape(nb, B, n, nc)
        P = np.empty((nb, B + 1, n, nc))
        P[:, 0] = np.eye(n, nc)
        for i in range(B):
            P[:, i + 1] = compose_affine(Gb[:, i], P[:, i])
        ends = np.empty((nb, n, nc))
        ends[0] = P[0, B]
        for b in range(1, nb):
            ends[b] = compose_affine(P[b, B], ends[b - 1])
        self.steps, self.n = M, n
        self.within, self.ends = P[:, :B], ends

    def march(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The states ``q_0 .. q_{M-1}`` ``(M, n, c)`` and ``q_M`` ``(n, c)`` from ``q``
        ``(n, c)``."""
        n = self.n
        ends = self.ends
        starts = np.concatenate([q[None], ends[:-1, :, :n] @ q + ends[:-1, :, n:]])
        W = self.within
        traj = W[..., :n] @ starts[:, None] + W[..., n:]
        return traj.reshape((-1,) + q.shape)[: self.steps], ends[-1, :, :n] @ q + ends[-1, :, n:]


def _march_periods(
    maps: _BlockMaps,
    q0: np.ndarray,
    *,
    tol: float,
    max_periods: int,
    min_periods: int,
    method: str,
    step_bound: float,
) -> tuple[np.ndarray, list[float]]:
    """March period after period from ``q0`` ``(n, c)`` until successive periods agree to
    ``tol`` (relative to max |q|): the last period's states ``(M, n, c)`` and the relative
    differences of every period.

    Raises
    ------
    ConvergenceError
        A non-finite march (overflow), or no agreement in ``max_periods``.
    """
    M = maps.steps
    q = np.asarray(q0, dtype=float)
    diffs: list[float] = []
    for period in range(1, max_periods + 1):
        start = q
        traj, q = maps.march(q)
        scale = max(float(np.max(np.abs(traj))), float(np.max(np.abs(q))))
        diff = float(np.max(np.abs(q - start)))
        rel = diff / scale if scale > 0 else 0.0
        diffs.append(rel)
        if not np.isfinite(rel):
            raise ConvergenceError(
                f"{method}: the marched response is not finite after {period} period(s) "
                "(overflow): the system is unstable or too stiff for the step "
                f"(response_steps = {M}, h rho(A) <= {step_bound:.3g})",
                period_differences=diffs,
                response_steps=M,
            )
        if period >= min_periods and rel <= tol:
            return traj, diffs
    raise ConvergenceError(
        f"{method}: the periodic response did not converge in {len(diffs)} periods: relative "
        f"period-to-period differences max|q(kT) - q((k-1)T)| / max|q| = "
        f"{', '.join(f'{d:.3g}' for d in diffs[-4:])} (last {min(4, len(diffs))}), tol = {tol:g}. "
        "A lightly damped system converges slowly from an inexact start: use "
        "initial_condition='consistent', or raise max_periods",
        period_differences=diffs,
        tol=tol,
        max_periods=max_periods,
    )


def _periods(inst: Any) -> None:
    if inst.min_periods > inst.max_periods:
        raise InputError(
            f"min_periods ({inst.min_periods}) must be <= max_periods ({inst.max_periods})",
            parameter="min_periods",
        )


@attrs.frozen(kw_only=True)
class _SteppedTransitionSolver(PeriodicSolver):
    """Shared machinery: Phi(T) from per-step propagators, response by RK-Gill."""

    name: ClassVar[str] = "stepped-transition"

    steps: int = option(
        252, kind="integer", low=1, high=MAX_STEPS, doc="steps per period for Phi(T)"
    )
    response_steps: int = option(
        126, kind="integer", low=1, high=MAX_STEPS, doc="RK-Gill steps per period for the response"
    )
    initial_condition: str = option(
        "consistent",
        kind="name",
        choices=_INITIAL_CONDITIONS,
        doc="start of the marched response: the RK-Gill fixed point or Eq. 23",
    )
    tol: float = option(
        1e-8, low=0.0, low_open=True, doc="period-to-period tolerance of the response"
    )
    max_periods: int = option(50, kind="integer", low=1, high=10_000, doc="most periods marched")
    min_periods: int = option(1, kind="integer", low=1, high=10_000, doc="fewest periods marched")
    singular_tol: float = option(
        1e-6, low=0.0, low_open=True, doc="smallest accepted sigma_min(I - Phi) / (1 + |Phi|)"
    )
    step_limit: float | None = option(
        None, low=0.0, low_open=True, optional=True, doc="largest accepted h rho(A) of a step"
    )

    def __attrs_post_init__(self) -> None:
        _periods(self)

    @abstractmethod
    def _step_maps(
        self, system: LinearPeriodicSystem, forced: bool
    ) -> tuple[np.ndarray, np.ndarray | None, dict[str, Any]]:
        """Per-step propagators ``E (N, n, n)``, forced increments ``g (N, n)`` (or None)
        and diagnostics, for ``x_{j+1} = E_j x_j + g_j``."""

    def monodromy(self, system: LinearPeriodicSystem) -> np.ndarray:
        """The approximate monodromy ``Phi(T)``, ``(n, n)``."""
        system = self._check_system(system)
        E, _, _ = self._step_maps(system, forced=False)
        return tree_product(E)

    def floquet(self, system: LinearPeriodicSystem) -> FloquetResult:
        system = self._check_system(system)
        E, _, diag = self._step_maps(system, forced=False)
        return FloquetResult.from_monodromy(tree_product(E), system.period, self.name, **diag)

    def periodic_response(self, system: LinearPeriodicSystem) -> PeriodicResponse:
        system = self._check_system(system)
        q0 = None
        extra: dict[str, Any] = {}
        if self.initial_condition == "eq23":
            E, g, diag = self._step_maps(system, forced=True)
            Phi, p = affine_period_map(E, g)
            extra["rcond_I_minus_Phi"] = check_unique_periodic(
                Phi, self.name, rtol=self.singular_tol
            )
            q0 = np.linalg.solve(np.eye(system.n) - Phi, p)
            extra.update(diag, initial_condition="eq23", eq23_q0=q0.copy())
        resp = rk_gill_response(
            system,
            self.response_steps,
            q0=q0,
            tol=self.tol,
            max_periods=self.max_periods,
            min_periods=self.min_periods,
            singular_tol=self.singular_tol,
            method=self.name,
            limit=self.step_limit,
        )
        resp.diagnostics.update(extra)
        return resp

    def periodic_response_columns(self, system: LinearPeriodicSystem, forcing: Any) -> Any:
        """The periodic responses of one system to ``r`` forcing columns at once
        (``forcing(psi) -> (m, n, r)``, replacing ``system.f``): the RK-Gill response of
        :meth:`periodic_response` with its step matrices built once, ``q`` of the result
        ``(M, n r)`` (column ``i r + j``: state ``i`` of the response to column ``j``).
        None when ``initial_condition = 'eq23'`` (its start needs each forcing's own
        transition map) or when a subclass replaced :meth:`periodic_response` (the columns
        would not be its responses): the caller then solves the block system."""
        if self.initial_condition != "consistent":
            return None
        if type(self).periodic_response is not _SteppedTransitionSolver.periodic_response:
            return None
        system = self._check_system(system)
        return rk_gill_response(
            system,
            self.response_steps,
            tol=self.tol,
            max_periods=self.max_periods,
            min_periods=self.min_periods,
            singular_tol=self.singular_tol,
            method=self.name,
            limit=self.step_limit,
            forcing=forcing,
        )

    def response_grid(self) -> np.ndarray:
        """The azimuths where :meth:`periodic_response` evaluates ``A`` and ``f`` (the
        RK-Gill step ends and midpoints over one period of 2 pi)."""
        h = 2.0 * np.pi / self.response_steps
        return np.arange(2 * self.response_steps) * (0.5 * h)

    def _check_step(self, system, Xs: np.ndarray, psi: np.ndarray, default: float) -> float:
        """:func:`~rotorlab.periodic._linalg.check_step` on the step matrices ``Xs``
        (``~ h A`` at the sample azimuths ``psi``)."""
        norms = column_sums(Xs).max(axis=-1)
        worst = int(np.argmax(norms))
        return check_step(
            system,
            self.steps,
            float(norms[worst]),
            limit=default if self.step_limit is None else self.step_limit,
            method=self.name,
            psi_worst=psi[worst],
            matrices=Xs,
        )


@attrs.frozen(kw_only=True)
class TransitionMatrixSolver(_SteppedTransitionSolver):
    r"""The seed paper's transition-matrix method (registered as ``"transition-matrix"``).

    Parameters
    ----------
    steps
        Steps per period for ``Phi(T)`` (paper: 252).
    response_steps
        Runge-Kutta-Gill steps per period for the response (paper: 126).
    sampling
        Where ``A`` is sampled on each step: ``"midpoint"`` (default; second order) or
        ``"endpoint"`` (the step's start; first order).
    taylor_order
        Degree of the Taylor polynomial replacing each step's exponential (paper: 4).
    initial_condition
        ``"consistent"`` (default; fixed point of the RK-Gill period map) or ``"eq23"``
        (the paper's Eq. 23 from ``Phi(T)``).
    tol
        Relative period-to-period tolerance of the marched response.
    max_periods, min_periods
        Bounds on the periods marched (paper: converged "within two or three revolutions").
    singular_tol
        Smallest acceptable ``sigma_min(I - Phi) / (1 + ||Phi||)`` for ``Phi = M_rk`` (or
        ``Phi(T)`` with ``eq23``): about ``|1 - mu|`` for the multiplier closest to 1.  The
        default 1e-6 refuses responses amplified more than ~1e6 times, where the
        discretisation error of the multipliers (1e-5 .. 1e-8 at usual steps) exceeds the
        distance of ``mu`` from 1 and the result would be meaningless.
    step_limit
        Largest accepted ``h rho(A)`` of a step (default: the Taylor degree's
        :func:`~rotorlab.periodic._linalg.step_limit`, 1.15 for the paper's degree 4, which
        also bounds the RK-Gill response steps).  A system too stiff or too fast for
        ``steps`` (or ``response_steps``) raises :class:`~rotorlab.errors.StepSizeError`
        with a step count that would do, instead of returning exponents whose real part
        can have the wrong sign.

    Notes
    -----
    Cost: ``N`` evaluations of ``A`` and ``N (taylor_order - 1) + N - 1`` products of
    ``n x n`` matrices for ``Phi(T)``; the response adds ``2 M`` evaluations of ``A`` and
    ``~4 M`` products.  Error of ``Phi(T)``: ``O(h^2)`` (midpoint) or ``O(h)`` (endpoint),
    plus ``O(h^p)`` from a Taylor degree ``p``.
    """

    name: ClassVar[str] = "transition-matrix"

    sampling: str = option(
        "midpoint",
        kind="name",
        choices=("midpoint", "endpoint"),
        doc="where A is sampled on each step",
    )
    taylor_order: int = option(
        4, kind="integer", low=1, high=30, doc="degree of the Taylor polynomial of each step"
    )

    def _step_maps(self, system, forced):
        N = self.steps
        h = system.period / N
        offset = 0.5 if self.sampling == "midpoint" else 0.0
        psi = (np.arange(N) + offset) * h
        Ah = system.A_grid(psi) * h
        measured = self._check_step(system, Ah, psi, step_limit(self.taylor_order))
        E = taylor_expm(Ah, self.taylor_order)
        diag = {
            "steps": N,
            "sampling": self.sampling,
            "taylor_order": self.taylor_order,
            "max_step_norm": float(np.max(column_sums(Ah))),
            "step_spectral_bound": measured,
        }
        g = None
        if forced:
            fh = system.f_grid(psi) * h
            # The integrand Phi(T, s) f(s) of Eq. (23), held at the step's sample point:
            # Phi(psi_{j+1}, s_j) = exp(A_j (psi_{j+1} - s_j)), Taylor as for the steps.
            carry = E if offset == 0.0 else taylor_expm(Ah * (1.0 - offset), self.taylor_order)
            g = matvec(carry, fh)
        return E, g, diag


def _inherited_order(cls: type, fields: list) -> list:
    """attrs field transformer: a redefined field (a subclass's own default) keeps its
    place in the inherited order (attrs would move it last), so option listings read the
    same for every stepped solver."""
    order = {a.name: i for i, a in enumerate(attrs.fields(_SteppedTransitionSolver))}
    return sorted(fields, key=lambda a: order.get(a.name, len(order)))


@attrs.frozen(kw_only=True, field_transformer=_inherited_order)
class Magnus4Solver(_SteppedTransitionSolver):
    r"""Fourth-order Magnus transition matrix (registered as ``"magnus4"``).

    Each step ``[psi_j, psi_j + h]`` samples ``A`` (and ``f``) at the two Gauss-Legendre
    points ``psi_j + (1/2 -+ sqrt(3)/6) h`` and propagates with
    ``exp(h/2 (A_1 + A_2) + sqrt(3)/12 h^2 [A_2, A_1])`` (batched scaling and squaring,
    :func:`~rotorlab.periodic._linalg.expm_batched`).
    The forcing is carried by the same expansion on the augmented system
    ``[q; 1]' = [[A, f], [0, 0]] [q; 1]``, so ``Phi(T)`` and Eq. (23) are fourth-order.

    Parameters are those of :class:`TransitionMatrixSolver` without ``sampling`` and
    ``taylor_order``, but 64 ``steps`` by default (rotorlab's default solver,
    :data:`rotorlab.periodic.DEFAULT_SOLVER`); the default ``step_limit`` of ``Phi(T)`` is
    pi (the Magnus series' convergence bound), that of the RK-Gill response steps 1.15.

    Notes
    -----
    Cost: ``2 N`` evaluations of ``A``, ``2 N`` products for the commutators, ``N``
    matrix exponentials and ``N - 1`` products.  Error of ``Phi(T)``: ``O(h^4)``.
    """

    name: ClassVar[str] = "magnus4"

    #: a fourth-order method: 64 steps (error ~ h^4) are 47 times more accurate on the
    #: paper's systems than the second-order paper method at 252 (benchmarks/README.md)
    steps: int = option(
        64, kind="integer", low=1, high=MAX_STEPS, doc="steps per period for Phi(T)"
    )

    def _step_maps(self, system, forced):
        N = self.steps
        n = system.n
        h = system.period / N
        c = np.sqrt(3.0) / 6.0
        base = np.arange(N) * h
        psi = np.concatenate([base + (0.5 - c) * h, base + (0.5 + c) * h])
        Ag = system.A_grid(psi)
        A1, A2 = Ag[:N], Ag[N:]
        k = np.sqrt(3.0) / 12.0 * h * h
        Om = 0.5 * h * (A1 + A2) + k * (A2 @ A1 - A1 @ A2)
        self._check_step(system, h * A1, psi[:N], _MAGNUS_LIMIT)
        diag = {"steps": N, "max_step_norm": float(np.max(column_sums(Om)))}
        if not forced:
            return expm_batched(Om), None, diag
        fg = system.f_grid(psi)
        f1, f2 = fg[:N], fg[N:]
        aug = np.zeros((N, n + 1, n + 1))
        aug[:, :n, :n] = Om
        aug[:, :n, n] = 0.5 * h * (f1 + f2) + k * (matvec(A2, f1) - matvec(A1, f2))
        X = expm_batched(aug)
        return X[:, :n, :n], X[:, :n, n], diag


def _augment(A: np.ndarray, f: np.ndarray) -> np.ndarray:
    N, n, _ = A.shape
    out = np.zeros((N, n + 1, n + 1))
    out[:, :n, :n] = A
    out[:, :n, n] = f
    return out


@attrs.frozen(kw_only=True)
class Magnus6Solver(_SteppedTransitionSolver):
    r"""Sixth-order Magnus transition matrix (registered as ``"magnus6"``).

    Each step samples ``A`` at the three Gauss-Legendre points
    ``psi_j + (1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10) h`` (values ``A_1, A_2, A_3``) and
    propagates with ``exp(Omega)`` (Blanes, Casas, Oteo and Ros 2009, section 5.4):

    .. math::

        \alpha_1 = h A_2,\quad \alpha_2 = \frac{\sqrt{15}\,h}{3}(A_3 - A_1),\quad
        \alpha_3 = \frac{10 h}{3}(A_3 - 2A_2 + A_1),

        C_1 = [\alpha_1, \alpha_2],\quad
        C_2 = -\frac{1}{60}[\alpha_1, 2\alpha_3 + C_1],

        \Omega = \alpha_1 + \frac{1}{12}\alpha_3
        + \frac{1}{240}[-20\alpha_1 - \alpha_3 + C_1,\ \alpha_2 + C_2].

    The forcing rides on the augmented system ``[[A, f], [0, 0]]``.  Parameters are those
    of :class:`Magnus4Solver`.

    Notes
    -----
    Cost per step: 3 evaluations of ``A``, 6 products for the commutators, one
    exponential, one product.  Error of ``Phi(T)``: ``O(h^6)``; for smooth, moderately
    oscillatory systems it reaches 1e-8 with a few tens of steps per period.
    """

    name: ClassVar[str] = "magnus6"

    def _step_maps(self, system, forced):
        N = self.steps
        n = system.n
        h = system.period / N
        c = np.sqrt(15.0) / 10.0
        base = np.arange(N) * h
        psi = np.concatenate([base + (0.5 - c) * h, base + 0.5 * h, base + (0.5 + c) * h])
        Ag = system.A_grid(psi)
        if forced:
            Ag = _augment(Ag, system.f_grid(psi))
        A1, A2, A3 = Ag[:N], Ag[N : 2 * N], Ag[2 * N :]
        self._check_step(system, h * A2[:, :n, :n], psi[N : 2 * N], _MAGNUS_LIMIT)
        a1 = h * A2
        a2 = (np.sqrt(15.0) * h / 3.0) * (A3 - A1)
        a3 = (10.0 * h / 3.0) * (A3 - 2.0 * A2 + A1)

        def comm(X: np.ndarray, Y: np.ndarray) -> np.ndarray:
            return X @ Y - Y @ X

        C1 = comm(a1, a2)
        C2 = comm(a1, 2.0 * a3 + C1) / -60.0
        Om = a1 + a3 / 12.0 + comm(-20.0 * a1 - a3 + C1, a2 + C2) / 240.0
        diag = {"steps": N, "max_step_norm": float(np.max(column_sums(Om)))}
        X = expm_batched(Om)
        if not forced:
            return X, None, diag
        return X[:, :n, :n], X[:, :n, n], diag
