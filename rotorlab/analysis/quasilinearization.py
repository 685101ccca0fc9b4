"""The nonlinear periodic equilibrium by quasilinearization (seed Eqs. 25-29).

Starting from the periodic response y^0 of the k = 0 system (every nonlinear term deleted,
Eq. 18), each step solves the linear periodic problem of the Newton linearisation about the
current iterate,

    y^(k+1)' = A^k(psi) y^(k+1) + f^k(psi),                          (Eq. 25)

with A^k, f^k of Eqs. 27-28 (:meth:`AeroelasticModel.quasilinear_system`), until
max over psi of ``|y^(k+1) - y^k| < eps`` (Eq. 29).  It is Newton's method in function space, so
near the solution the error squares each step (the measured rates are recorded).

Stability (Eqs. 30-31) at index k is the Floquet analysis of the perturbation system about
y^(k-1) (k >= 1; k = 0 is the system with the nonlinear terms deleted): k = 1 linearised
about the linear response, k = 2 about the first quasilinearization iterate, as the seed's
section 4.2 reads them.
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_int, check_positive
from rotorlab._threads import with_limited_blas
from rotorlab.errors import (
    ConvergenceError,
    QuasilinearizationError,
    SingularPeriodicSystemError,
)
from rotorlab.periodic import DEFAULT_SOLVER, get_solver

__all__ = ["Equilibrium", "Iterate", "quasilinearize"]


@attrs.frozen(kw_only=True, eq=False)
class Iterate:
    """One periodic iterate y^k(psi) and the system it solves.

    Attributes
    ----------
    k : int
        Iteration index (0: the linear response).
    response : PeriodicResponse
        y^k on the solver's nodes, callable at any azimuth.
    system : LinearPeriodicSystem
        The linear periodic system y^k solves (k = 0: the linear system; k >= 1: the
        quasilinear system about y^(k-1)); its ``A(psi) y + f(psi)`` is y^k'.
    change : float
        max over psi and states of ``|y^k - y^(k-1)|`` (NaN for k = 0).
    """

    k: int
    response: Any
    system: Any
    change: float

    def rates(self, psi: Any) -> np.ndarray:
        """y^k'(psi) from the system it solves (exact to the response's accuracy)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        y = np.asarray(self.response(psi)).reshape(psi.size, -1)
        A = self.system.A_grid(psi)
        f = self.system.f_grid(psi)
        return np.einsum("mij,mj->mi", A, y) + f


@attrs.frozen(kw_only=True, eq=False)
class Equilibrium:
    """The result of :func:`quasilinearize`.

    Attributes
    ----------
    iterates : tuple of Iterate
        y^0, y^1, ... (the last is the converged equilibrium).
    converged : bool
        Eq. 29 holds for the last iterate (or its change is at the round-off floor).
    tolerance : float
        eps of Eq. 29.
    history : tuple of float
        ``max |y^(k+1) - y^k|`` for k = 0, 1, ...
    rates : tuple of float
        log(d_(k+1)) / log(d_k) of successive changes (2 for quadratic convergence).
    stopped_for : int or None
        Set when the iteration stopped, before converging, because the iterates the
        stability index ``stopped_for`` needs (y^0 ... y^(stopped_for - 1)) existed
        (``quasilinearize(k_max=...)``); :meth:`resume` iterates on to convergence.
    """

    iterates: tuple[Iterate, ...]
    converged: bool
    tolerance: float
    history: tuple[float, ...]
    model: Any = attrs.field(repr=False)
    samples: int | None = None
    stopped_for: int | None = None
    settings: dict[str, Any] = attrs.field(factory=dict, repr=False)
    _resumed: list = attrs.field(factory=list, repr=False, init=False)

    @property
    def response(self) -> Any:
        """The final periodic response."""
        return self.iterates[-1].response

    @property
    def k(self) -> int:
        """Index of the final iterate."""
        return self.iterates[-1].k

    @property
    def rates(self) -> tuple[float, ...]:
        h = [d for d in self.history if d > 0]
        return tuple(
            float(np.log(b) / np.log(a))
            for a, b in zip(h[:-1], h[1:], strict=False)
            if 0 < a < 1 and 0 < b < 1
        )

    def system(self, k: int):
        """The perturbation system of stability index k (homogeneous).

        k = 0: the system with the nonlinear terms deleted; k >= 1: linearised about
        y^(k-1).  Beyond the last iterate of a converged equilibrium the iterates repeat to
        the tolerance, so k past it is linearised about the last one.
        """
        k = check_int("k", k, minimum=0)
        n = len(self.iterates)
        if k < n:
            return self.iterates[k].system.homogeneous()
        if k - 1 < n or self.converged:
            last = self.iterates[min(k - 1, n - 1)]
            return self.model.quasilinear_system(
                last.response, last.rates, self.samples
            ).homogeneous()
        raise QuasilinearizationError(
            f"stability index k = {k} needs the iterate y^{k - 1}, but only "
            f"y^0 ... y^{n - 1} were computed and the iteration did not converge",
            history=list(self.history),
        )

    def resume(self) -> Equilibrium:
        """The equilibrium iterated on to convergence (Eq. 29) from the last iterate, with
        the settings it was computed with; itself when already converged.

        Raises
        ------
        QuasilinearizationError
            As :func:`quasilinearize`.
        """
        if self.converged:
            return self
        if not self._resumed:
            opts = dict(self.settings)
            solver = opts.pop("solver")
            self._resumed.append(
                _iterate(
                    self.model,
                    solver,
                    list(self.iterates),
                    list(self.history),
                    tol=self.tolerance,
                    samples=self.samples,
                    k_max=None,
                    **opts,
                )
            )
        return self._resumed[0]

    def to_dict(self) -> dict[str, Any]:
        out = {
            "iterations": len(self.iterates) - 1,
            "converged": self.converged,
            "tolerance": self.tolerance,
            "history": list(self.history),
            "final_change": self.history[-1] if self.history else None,
        }
        if self.stopped_for is not None:
            out["stopped_for_k"] = self.stopped_for
        return out


#: Changes below this many ulps of the largest state are round-off: the iterates are equal
#: to the precision of the arithmetic (a converged iteration continued only moves them by
#: rounding noise, which can grow from one step to the next without meaning anything).
ROUND_OFF_ULPS = 1000.0

#: Most azimuths of the convergence check (``n_check``), checked before the grid exists.
MAX_CHECK = 4096


@with_limited_blas
def quasilinearize(
    model: Any,
    solver: Any = None,
    *,
    tol: float = 1e-8,
    max_iter: int = 12,
    min_iter: int = 2,
    n_check: int = 64,
    divergence: float = 1.0,
    samples: int | None = None,
    k_max: int | None = None,
) -> Equilibrium:
    """The nonlinear periodic equilibrium of ``model`` by quasilinearization.

    Parameters
    ----------
    model : AeroelasticModel
        The model (e.g. ``rotorlab.models.get_model("cflt", ...)``).
    solver : str or PeriodicSolver, optional
        Periodic solver of each linear step (default :data:`rotorlab.periodic.DEFAULT_SOLVER`
        with its class defaults: the RK-Gill response on 126 steps); any registered name or
        instance.
    tol : float
        eps of Eq. 29 on max over psi and states of ``|y^(k+1) - y^k|`` (states: tip
        deflections / R, tip twist in rad, and their rates per rev).  A change below
        :data:`ROUND_OFF_ULPS` ulps of the largest state counts as converged whatever
        ``tol`` (the iterates then agree to round-off).
    max_iter : int
        Iteration limit.
    min_iter : int
        Iterations done even when the change is below ``tol`` earlier.  Not needed for
        stability at any k: :meth:`Equilibrium.system` linearises a k past the last
        iterate of a converged equilibrium about that iterate (the later ones repeat it).
    n_check : int
        Equally spaced azimuths where the change is measured (4 ... ``MAX_CHECK`` = 4096).
    divergence : float
        A change larger than this (or growing three times in a row while above ``tol``)
        is divergence (for a model with aerodynamic states, the change of the deflections
        and their rates).
    samples : int, optional
        Evaluate each linear system on this many equally spaced azimuths and interpolate
        by Fourier series (:meth:`AeroelasticModel.linear_system`); default exact.
    k_max : int, optional
        The largest stability index the caller needs: the iteration stops (unconverged,
        ``Equilibrium.stopped_for = k_max``) as soon as y^0 ... y^(k_max - 1) exist, since
        the k_max system is the one about y^(k_max - 1) (:meth:`Equilibrium.system` builds
        it); it stops earlier when Eq. 29 holds.  :meth:`Equilibrium.resume` iterates on
        to convergence.  Default: iterate to convergence.

    Raises
    ------
    QuasilinearizationError
        Divergence, a stall or the iteration limit; ``diagnostics`` has ``history`` and
        ``iterates``.
    SingularPeriodicSystemError
        A linear step has no unique periodic solution (a Floquet multiplier at 1).
    """
    tol = check_positive("tol", tol)
    max_iter = check_int("max_iter", max_iter, minimum=1)
    min_iter = check_int("min_iter", min_iter, minimum=0)
    # bounded before the check grid is allocated (10**9 azimuths were 8 GB)
    n_check = check_int("n_check", n_check, minimum=4, maximum=MAX_CHECK)
    if k_max is not None:
        k_max = check_int("k_max", k_max, minimum=1)
    if solver is None:  # the default solver with its class defaults
        solver = get_solver(DEFAULT_SOLVER)
    elif not hasattr(solver, "periodic_response"):
        solver = get_solver(solver)
    system0 = model.linear_system(samples)
    response0 = _solve(solver, system0, 0, [], [])
    iterates = [Iterate(k=0, response=response0, system=system0, change=np.nan)]
    return _iterate(
        model,
        solver,
        iterates,
        [],
        tol=tol,
        max_iter=max_iter,
        min_iter=min_iter,
        n_check=n_check,
        divergence=divergence,
        samples=samples,
        k_max=k_max,
    )


def _solve(solver: Any, system: Any, k: int, history: list, iterates: list) -> Any:
    """The periodic response of one linear step, the solver's failures named."""
    try:
        return solver.periodic_response(system)
    except SingularPeriodicSystemError as exc:
        exc.diagnostics.setdefault("iteration", k)
        raise
    except ConvergenceError as exc:
        raise QuasilinearizationError(
            f"quasilinearization step {k}: the periodic solver failed: {exc}",
            iteration=k,
            history=list(history),
            iterates=list(iterates),
            **exc.diagnostics,
        ) from exc


def _iterate(
    model: Any,
    solver: Any,
    iterates: list[Iterate],
    history: list[float],
    *,
    tol: float,
    max_iter: int,
    min_iter: int,
    n_check: int,
    divergence: float,
    samples: int | None,
    k_max: int | None,
) -> Equilibrium:
    """Quasilinearization steps from the last of ``iterates`` (see :func:`quasilinearize`)."""
    psi = 2 * np.pi * np.arange(n_check) / n_check
    settings = dict(
        solver=solver, max_iter=max_iter, min_iter=min_iter, n_check=n_check, divergence=divergence
    )

    def result(converged: bool, stopped_for: int | None = None) -> Equilibrium:
        return Equilibrium(
            iterates=tuple(iterates),
            converged=converged,
            tolerance=tol,
            history=tuple(history),
            model=model,
            samples=samples,
            stopped_for=stopped_for,
            settings=settings,
        )

    while len(history) < max_iter:
        if k_max is not None and len(iterates) >= k_max:
            return result(False, k_max)
        k = len(iterates) - 1
        prev = iterates[-1]
        system = model.quasilinear_system(prev.response, prev.rates, samples)
        resp = _solve(solver, system, k + 1, history, iterates)
        y_new = np.asarray(resp(psi))
        if not np.all(np.isfinite(y_new)) or not np.all(np.isfinite(np.asarray(resp.q))):
            raise QuasilinearizationError(
                f"quasilinearization step {k + 1} returned a non-finite response",
                history=history,
                iterates=iterates,
            )
        y_old = np.asarray(prev.response(psi))
        change = float(np.max(np.abs(y_new - y_old)))
        # the divergence test is on the deflections (the moderate-deflection range); an
        # aerodynamic state (an angle of a nearly stopped section) may change more
        n2 = 2 * int(getattr(model, "n_dof", 0))
        deflection = (
            float(np.max(np.abs(y_new[..., :n2] - y_old[..., :n2])))
            if getattr(model, "n_aero_states", 0)
            else change
        )
        floor = ROUND_OFF_ULPS * np.finfo(float).eps * float(np.max(np.abs(y_new)))
        history.append(change)
        iterates.append(Iterate(k=k + 1, response=resp, system=system, change=change))
        if deflection > divergence:
            raise QuasilinearizationError(
                f"quasilinearization diverged: max |y^{k + 1} - y^{k}| = {change:.3g} "
                f"(limit {divergence:g}); the deflections leave the moderate-deflection range",
                history=history,
                iterates=iterates,
            )
        growing = len(history) >= 4 and history[-1] > history[-2] > history[-3] > history[-4]
        if growing and change > max(tol, floor):
            raise QuasilinearizationError(
                f"quasilinearization diverges: the change grew three times in a row to "
                f"{change:.3g}",
                history=history,
                iterates=iterates,
            )
        if change < max(tol, floor) and len(history) >= min_iter:
            return result(True)
    raise QuasilinearizationError(
        f"quasilinearization did not reach max |y^(k+1) - y^k| < {tol:g} in {max_iter} "
        f"iterations (last change {history[-1]:.3g}; stalled at the periodic solver's accuracy "
        "if the changes stopped falling: raise its steps or loosen tol)",
        history=history,
        iterates=iterates,
    )
