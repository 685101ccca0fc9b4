"""The :class:`TrimProcedure` interface and its damped quasi-Newton solver.

A procedure names its unknowns and equations (``unknown_names``, ``equation_names``) and
implements two hooks: :meth:`TrimProcedure.initial_guess` (a closed-form start) and
:meth:`TrimProcedure.evaluate` (the residuals of the trim equations for an unknown vector,
the controls dict with the keys :data:`CONTROL_KEYS` and the rotor loads).  The shared
:meth:`TrimProcedure.solve` is a Newton iteration on scaled variables with a backtracking
line search on the scaled residual norm.  Its Jacobian is a forward finite difference
(step 1e-6 of each variable's scale; the residuals are smooth, mostly affine or quadratic,
in the unknowns, so it is accurate to ~1e-6 relative) at the start, then updated by
Broyden's rank-one formula after every full step that at least halves the residual norm
(an iteration then costs one evaluation of the residuals instead of n + 1); after a damped
step, a step that halved the norm less, or an update that leaves the matrix singular, the
next iteration takes a fresh finite-difference Jacobian.  The solution is set by the
residual tolerance alone.  On the paper's propulsive trims (mu = 0.1 ... 0.4) this takes
11 to 17 evaluations of the residuals, where Newton with a central-difference Jacobian at
every iteration took 34 to 45.

References
----------
Broyden, C. G., "A class of methods for solving nonlinear simultaneous equations",
Mathematics of Computation 19(92), 1965, 577-593.
Dennis, J. E. and Schnabel, R. B., *Numerical Methods for Unconstrained Optimization and
Nonlinear Equations*, SIAM, 1996, chapter 8.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.errors import PluginError, TrimError
from rotorlab.trim.model import RotorLoads, TrimModel

__all__ = [
    "CONTROL_KEYS",
    "DEFLECTION_LIMIT",
    "PITCH_LIMIT",
    "TrimContext",
    "TrimProcedure",
    "TrimSolution",
]

#: The keys of the controls dict :meth:`TrimProcedure.evaluate` returns (checked): the
#: collective and cyclic pitch theta_0, theta_1c, theta_1s (rad), the disk angle alpha_R
#: (rad, forward tilt), the constant inflow lambda_0, the thrust coefficient C_T and the
#: parasite-drag coefficient C_D (0 where the procedure has none).  The trim result and the
#: aeroelastic model are built from them.
CONTROL_KEYS = ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0", "C_T", "C_D")

#: Default largest |pitch| of a trim solution, rad (30 deg): the strip theory of the seed's
#: Eqs. 4-9 takes sin theta = theta and cos theta = 1 (4.5 % error in the lift at 30 deg)
#: and attached flow (a NACA 0012 section stalls near 12-15 deg; the retreating blade sees
#: theta_0 + |theta_1s| + the inflow angle).
PITCH_LIMIT = float(np.radians(30.0))
#: Default largest tip flap displacement |g_1T| / R: the moderate-deflection ordering of
#: the seed's equations (slopes of order epsilon, 0.1 - 0.2; a rigid blade flapping to
#: 0.2 R at the tip has beta = 11.5 deg).
DEFLECTION_LIMIT = 0.2


def _newton_step(Js: np.ndarray, r: np.ndarray, rs: np.ndarray, xs: np.ndarray):
    """The quasi-Newton step ``-Js^-1 (r / rs)`` in the unknowns' units, or None when the
    scaled Jacobian is singular or the step is not finite."""
    try:
        dz = -np.linalg.solve(Js, r / rs) * xs
    except np.linalg.LinAlgError:
        return None
    return dz if np.all(np.isfinite(dz)) else None


@attrs.frozen(kw_only=True)
class TrimContext:
    """What a procedure needs: the model and the case's rotor and flight parameters."""

    model: TrimModel
    rotor: Any  # rotorlab.parameters.RotorParameters
    flight: Any  # rotorlab.parameters.FlightCondition


@attrs.frozen(kw_only=True)
class TrimSolution:
    """Raw Newton output: unknowns, residuals, loads at the solution, controls."""

    unknowns: dict[str, float]
    residuals: dict[str, float]
    controls: dict[str, float]
    loads: RotorLoads
    iterations: int
    converged: bool
    diagnostics: dict[str, Any]


@attrs.frozen(kw_only=True)
class TrimProcedure(ABC):
    """A trim procedure: unknowns, equations and a Newton solve.

    A procedure is an attrs class whose fields are its options (these, and any of its own,
    declared with :func:`rotorlab.option`); it sets ``name``, ``unknown_names`` and
    ``equation_names`` and implements the two hooks :meth:`initial_guess` and
    :meth:`evaluate` (whose controls dict has the keys :data:`CONTROL_KEYS`).  The optional
    hooks :meth:`scales`, :meth:`check`, :meth:`validity` and :meth:`failure_hint` have
    defaults.

    Parameters
    ----------
    tol : float
        Convergence tolerance on every residual (force-coefficient units, like C_T):
        default 1e-12 (C_W = 0.005: 2e-10 relative).
    max_iter : int
        Maximum Newton iterations.
    fd_step : float
        Relative forward-difference step of the Jacobian (times each unknown's scale).
    pitch_limit : float
        Largest accepted ``|theta_0|``, ``|theta_1c|``, ``|theta_1s|`` (and ``|alpha_R|`` of
        propulsive trim), rad (default :data:`PITCH_LIMIT`, 30 deg).
    deflection_limit : float
        Largest accepted tip flap displacement ``max |g_1T| / R`` over the revolution (default
        :data:`DEFLECTION_LIMIT`, 0.2).

    A converged solution outside these bounds (or, for propulsive trim, with C_T <= 0) is
    not returned: :meth:`solve` raises a :class:`~rotorlab.errors.TrimError` giving the
    reason (see :meth:`validity` and ``docs/trim.md``, "Range of validity").
    """

    name: ClassVar[str] = "trim"
    unknown_names: ClassVar[tuple[str, ...]] = ()
    equation_names: ClassVar[tuple[str, ...]] = ()
    #: What the rest of rotorlab reads from every procedure besides the hooks (checked by
    #: the registry): attribute -> why.
    requires: ClassVar[dict[str, str]] = {
        "name": "the procedure's name, recorded in trim results",
        "unknown_names": "names of the unknowns (the start= keyword, diagnostics)",
        "equation_names": "names of the equations (residuals, the worst equation)",
    }

    tol: float = option(
        1e-12, low=0.0, low_open=True, doc="Newton tolerance on every residual (like C_T)"
    )
    max_iter: int = option(40, kind="integer", low=1, doc="largest number of Newton iterations")
    fd_step: float = option(
        1e-6, low=0.0, low_open=True, doc="relative finite-difference step of the Jacobian"
    )
    pitch_limit: float = option(
        PITCH_LIMIT, kind="angle", low=0.0, low_open=True, doc="largest accepted |pitch|, rad"
    )
    deflection_limit: float = option(
        DEFLECTION_LIMIT,
        low=0.0,
        low_open=True,
        doc="largest accepted tip flap displacement |g_1T| / R",
    )

    # -- hooks -----------------------------------------------------------------------------
    @abstractmethod
    def initial_guess(self, ctx: TrimContext) -> np.ndarray:
        """Closed-form starting point (hover momentum theory, first-order forward flight)."""

    @abstractmethod
    def evaluate(self, ctx: TrimContext, z: np.ndarray) -> tuple[np.ndarray, dict, RotorLoads]:
        """Residual vector, the controls dict and the loads for unknowns ``z``."""

    def scales(self, ctx: TrimContext) -> tuple[np.ndarray, np.ndarray]:
        """Typical magnitudes of the unknowns and of the residuals (Newton scaling)."""
        n = len(self.unknown_names)
        return np.full(n, 0.1), np.full(len(self.equation_names), 0.005)

    def failure_hint(self, ctx: TrimContext, z: np.ndarray) -> str:
        """Extra explanation appended to a non-convergence message (default: none)."""
        return ""

    def check(self, ctx: TrimContext) -> None:
        """Refuse degenerate problems before iterating (default: nothing)."""
        return None

    def load_arguments(self, ctx: TrimContext, z: np.ndarray) -> tuple | None:
        """The arguments ``(theta_0, theta_1c, theta_1s, alpha_R, lambda_0)`` with which
        :meth:`evaluate` calls ``ctx.model.loads`` for the unknowns ``z``, or None (the
        default: not known).  When given, the finite-difference Jacobian's columns are
        computed in one vectorised pass (:meth:`TrimModel.prefetch_loads`)."""
        return None

    def validity(self, ctx: TrimContext, controls: dict, loads: RotorLoads) -> list[str]:
        """Why a converged solution lies outside the trim model's range of validity
        (empty when it is inside): pitch beyond ``pitch_limit`` (the small-angle,
        attached-flow strip theory of the seed's Eqs. 4-9), a tip flap displacement beyond
        ``deflection_limit`` (the moderate-deflection ordering), non-finite loads.
        Subclasses extend the list (propulsive trim: C_T <= 0)."""
        reasons = []
        deg = 180.0 / np.pi
        for name in ("theta_0", "theta_1c", "theta_1s"):
            v = float(controls[name])
            if not abs(v) <= self.pitch_limit:
                reasons.append(
                    f"{name} = {v * deg:.4g} deg is beyond the pitch limit "
                    f"{self.pitch_limit * deg:.4g} deg"
                )
        g = np.asarray(loads.g, dtype=float)
        peak = float(np.max(np.abs(g))) if g.size else 0.0
        if not peak <= self.deflection_limit:
            reasons.append(
                f"the tip flap displacement reaches |g_1T| = {peak:.4g} R, beyond moderate "
                f"deflections (limit {self.deflection_limit:g} R)"
            )
        values = [loads.C_T, loads.C_H, loads.C_Y, loads.C_Q, loads.C_Mp, loads.C_Mr]
        if not np.all(np.isfinite(values)):
            reasons.append("the rotor loads are not finite")
        return reasons

    # -- the solver --------------------------------------------------------------------------
    def _jacobian(self, ctx, z, xs, r) -> np.ndarray:
        """Forward-difference Jacobian at ``z`` (residuals ``r`` there), step ``fd_step``
        times each unknown's scale: ``n`` evaluations, accurate to ~1e-6 relative (the
        residuals' curvature times the step), ample for the Newton direction; the solution
        is set by the residuals alone."""
        steps, points = [], []
        for i in range(z.size):
            h = self.fd_step * xs[i]
            zp = z.copy()
            zp[i] += h
            steps.append(h)
            points.append(zp)
        arguments = [self.load_arguments(ctx, zp) for zp in points]
        batched = all(a is not None for a in arguments)
        if batched:  # the loads of every column in one pass, served to evaluate()
            ctx.model.prefetch_loads(arguments)
        try:
            cols = [
                (self.evaluate(ctx, zp)[0] - r) / h for zp, h in zip(points, steps, strict=True)
            ]
        finally:
            if batched:
                ctx.model.prefetch_loads([])
        return np.column_stack(cols)

    def _fail(self, message: str, ctx, z, r, it, **extra) -> TrimError:
        res = dict(zip(self.equation_names, map(float, r), strict=True))
        worst = max(res, key=lambda k: abs(res[k]))
        hint = self.failure_hint(ctx, z)
        return TrimError(
            f"{self.name} trim at mu = {ctx.model.mu:g}: {message}; worst equation "
            f"{worst!r} (residual {res[worst]:.3e}, tolerance {self.tol:.1e})"
            + (f". {hint}" if hint else ""),
            residuals=res,
            last_iterate=dict(zip(self.unknown_names, map(float, z), strict=True)),
            worst_equation=worst,
            iterations=it,
            **extra,
        )

    def solve(self, ctx: TrimContext, start: np.ndarray | None = None) -> TrimSolution:
        """Solve the trim equations by damped Newton iteration.

        Raises
        ------
        TrimError
            When the iteration does not converge, the Jacobian is singular, or the problem
            is degenerate (see :meth:`check`); diagnostics: residuals, last iterate, worst
            equation, iterations.
        """
        self.check(ctx)
        xs, rs = self.scales(ctx)
        z, r, controls, loads = self._start(ctx, start)
        cond = float("nan")
        it = 0
        history = [float(np.max(np.abs(r)))]
        Js = None  # the scaled Jacobian: finite differences, or Broyden-updated
        evaluations = 1
        jacobians = 0
        while history[-1] > self.tol:  # the largest |residual| of the iterate
            if it >= self.max_iter:
                raise self._fail(
                    f"no convergence in {self.max_iter} Newton iterations",
                    ctx,
                    z,
                    r,
                    it,
                    history=history,
                )
            it += 1
            dz = None
            if Js is not None:  # a Broyden update: solve, or refresh if it is singular
                dz = _newton_step(Js, r, rs, xs)
                if dz is None:
                    Js = None
            if Js is None:
                Js, cond = self._scaled_jacobian(ctx, z, xs, rs, r, it)
                evaluations += z.size
                jacobians += 1
                dz = -np.linalg.solve(Js, r / rs) * xs
            t, ok, z_new, r_new, c_new, l_new, used, norms = self._line_search(
                ctx, z, dz, r, rs, it
            )
            evaluations += used
            if t == 1.0 and ok and norms[1] <= 0.5 * norms[0]:
                # Broyden's update of the scaled Jacobian with the step just taken
                step = (z_new - z) / xs
                change = (r_new - r) / rs
                Js = Js + np.outer(change - Js @ step, step) / float(step @ step)
            else:
                Js = None
            z, r, controls, loads = z_new, r_new, c_new, l_new
            history.append(float(np.max(np.abs(r))))
        if it and Js is not None:
            # one more quasi-Newton step past the tolerance (one evaluation): Broyden's
            # iterates converge superlinearly, so it lands well inside it, as a full Newton
            # step would; kept only if it lowers the residual
            dz = _newton_step(Js, r, rs, xs)
            if dz is not None:
                r_new, c_new, l_new = self.evaluate(ctx, z + dz)
                evaluations += 1
                if np.all(np.isfinite(r_new)) and np.linalg.norm(r_new / rs) < np.linalg.norm(
                    r / rs
                ):
                    z, r, controls, loads = z + dz, r_new, c_new, l_new
                    history.append(float(np.max(np.abs(r))))
        reasons = self.validity(ctx, controls, loads)
        if reasons:
            raise self._fail(
                "the equations closed, but the solution leaves the range of validity of the "
                f"trim model ({'; '.join(reasons)}; see docs/trim.md, 'Range of validity')",
                ctx,
                z,
                r,
                it,
                reasons=reasons,
                outside_validity=True,
            )
        return TrimSolution(
            unknowns=dict(zip(self.unknown_names, map(float, z), strict=True)),
            residuals=dict(zip(self.equation_names, map(float, r), strict=True)),
            controls=controls,
            loads=loads,
            iterations=it,
            converged=True,
            diagnostics={
                "condition_number": cond,
                "history": history,
                "evaluations": evaluations,
                "jacobians": jacobians,
            },
        )

    def _start(self, ctx: TrimContext, start: np.ndarray | None):
        """The starting unknowns (``start`` or :meth:`initial_guess`) and their residuals,
        controls and loads, checked (the controls' keys, finite residuals)."""
        z = np.asarray(self.initial_guess(ctx) if start is None else start, dtype=float)
        r, controls, loads = self.evaluate(ctx, z)
        missing = [k for k in CONTROL_KEYS if k not in controls]
        if missing:
            raise PluginError(
                f"trim procedure {self.name!r}: evaluate() returned controls without "
                f"{', '.join(missing)} (the controls dict has the keys {CONTROL_KEYS})",
                missing=missing,
            )
        if not np.all(np.isfinite(r)):
            raise self._fail("the starting point gives non-finite residuals", ctx, z, r, 0)
        return z, r, controls, loads

    def _scaled_jacobian(self, ctx, z, xs, rs, r, it) -> tuple[np.ndarray, float]:
        """The finite-difference Jacobian in scaled variables and its condition number;
        a singular (or non-finite) one raises, naming the equations and unknowns of its
        smallest singular vectors."""
        J = self._jacobian(ctx, z, xs, r)
        Js = J * xs[None, :] / rs[:, None]
        try:
            u, sv, vt = np.linalg.svd(Js)
        except np.linalg.LinAlgError:  # pragma: no cover - non-finite Jacobian
            raise self._fail("the Jacobian is not finite", ctx, z, r, it) from None
        cond = float(sv[0] / sv[-1]) if sv[-1] > 0 else float("inf")
        if not np.isfinite(cond) or cond > 1e12:
            eqs = [self.equation_names[i] for i in np.argsort(-np.abs(u[:, -1]))[:2]]
            unk = [self.unknown_names[i] for i in np.argsort(-np.abs(vt[-1]))[:2]]
            raise self._fail(
                f"the trim Jacobian is singular (condition number {cond:.2e}): the "
                f"equations {eqs} do not determine the unknowns {unk}",
                ctx,
                z,
                r,
                it,
                condition_number=cond,
            )
        return Js, cond

    def _line_search(self, ctx, z, dz, r, rs, it):
        """Backtracking on the scaled residual norm: the step ``t dz`` (t = 1, 1/2, ...
        1/64) that lowers it by the Armijo factor, or the last tried; returns t, whether
        its residuals are finite, the new unknowns, residuals, controls and loads, the
        evaluations used and the scaled norms before and after.  A non-finite last try
        raises."""
        norm0 = np.linalg.norm(r / rs)
        t = 1.0
        used = 0
        while True:
            z_new = z + t * dz
            r_new, c_new, l_new = self.evaluate(ctx, z_new)
            used += 1
            ok = np.all(np.isfinite(r_new))
            norm = np.linalg.norm(r_new / rs)
            if ok and norm <= (1.0 - 1e-4 * t) * norm0:
                break
            if t < 1.0 / 64.0:
                if not ok:
                    raise self._fail("the Newton step left the valid range", ctx, z, r, it)
                break
            t *= 0.5
        return t, ok, z_new, r_new, c_new, l_new, used, (norm0, norm)
