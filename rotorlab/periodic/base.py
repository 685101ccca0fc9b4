"""The periodic-solver interface: :class:`PeriodicSolver`.

A solver has two hooks: :meth:`PeriodicSolver.floquet` (characteristic multipliers and
exponents of ``q' = A(psi) q``) and :meth:`PeriodicSolver.periodic_response` (the periodic
solution of ``q' = A(psi) q + f(psi)``).  Solvers are registered by entry point in the group
``rotorlab.periodic_solvers`` and obtained with :func:`rotorlab.periodic.get_solver`; a
third-party package registers its own the same way (see ``docs/periodic_solvers.md``)::

    [project.entry-points."rotorlab.periodic_solvers"]
    my-solver = "my_package.solvers:MySolver"

A solver is an attrs class whose fields are its options (``get_solver(name, **options)``;
declare them with :func:`rotorlab.option` to get their checks and case-file schema),
as ``plugins/rotorlab-ivp`` shows.  What the rest of rotorlab reads from a solver: its
``name`` (recorded in results), :meth:`PeriodicSolver.options` (provenance, ``repr``) and
the two hooks.
"""

from __future__ import annotations

import functools
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from rotorlab._fields import option_values
from rotorlab._threads import with_limited_blas
from rotorlab.errors import ConvergenceError, InputError
from rotorlab.periodic.floquet import FloquetResult
from rotorlab.periodic.response import PeriodicResponse
from rotorlab.periodic.system import LinearPeriodicSystem

__all__ = ["PeriodicSolver"]


def _guarded(func: Any) -> Any:
    """Run a solver hook so that it returns a finite result or raises a named error
    (every solver, plugins too): floating-point overflow inside it is not a warning (the
    result is checked instead); a ``numpy.linalg.LinAlgError`` (a singular solve, an
    eigenproblem that did not converge) becomes a
    :class:`~rotorlab.errors.ConvergenceError` naming the solver; a Floquet result with a
    non-finite exponent (a multiplier that under- or overflowed) or a response that is
    not finite is a ConvergenceError saying so."""

    @functools.wraps(func)
    def hook(self: Any, system: Any, *args: Any, **kwargs: Any) -> Any:
        name = getattr(self, "name", type(self).__name__)
        try:
            with np.errstate(over="ignore", invalid="ignore", divide="ignore", under="ignore"):
                out = func(self, system, *args, **kwargs)
        except ConvergenceError as exc:
            if str(exc).startswith(f"{name}:"):
                raise
            raise type(exc)(f"{name}: {exc}", **exc.diagnostics) from None
        except np.linalg.LinAlgError as exc:
            raise ConvergenceError(
                f"{name}: a linear-algebra step failed ({exc}): the system is singular or "
                "too ill-conditioned for this solver",
                solver=name,
            ) from None
        if isinstance(out, FloquetResult):
            lam = np.asarray(out.exponents)
            if not np.all(np.isfinite(lam)):
                mult = np.abs(np.asarray(out.multipliers))
                raise ConvergenceError(
                    f"{name}: an exponent is not finite (multiplier moduli from "
                    f"{np.min(mult):.3g} to {np.max(mult):.3g}: a mode so damped or so "
                    "unstable that its multiplier under- or overflows floating point)",
                    solver=name,
                )
        elif isinstance(out, PeriodicResponse):
            if not np.all(np.isfinite(np.asarray(out.q))):
                raise ConvergenceError(f"{name}: the periodic response is not finite", solver=name)
        return out

    return hook


class PeriodicSolver(ABC):
    """Abstract periodic solver.

    Subclasses are attrs classes whose fields are their options (validated by the fields,
    with :class:`~rotorlab.errors.InputError` naming the option), set :attr:`name` and
    implement the two hooks.  :meth:`options` returns the options for ``repr`` and
    provenance.  The registry refuses a class that is not an attrs class, misses a hook or
    keeps the placeholder name (:func:`rotorlab.registry.contract_problems`).
    """

    #: Registered name (the entry-point name of the built-ins).
    name: ClassVar[str] = "periodic-solver"
    #: What the rest of rotorlab reads from every solver besides the hooks (checked by the
    #: registry): attribute -> why.
    requires: ClassVar[dict[str, str]] = {
        "name": "the solver's name, recorded in every result and provenance",
    }

    def __init_subclass__(cls, **kwargs: Any) -> None:
        # every solver's hooks (plugins' too) run with the BLAS thread limit of
        # rotorlab._threads (small matrices are slower with a multi-threaded BLAS) and
        # under _guarded: a finite result or a named error
        super().__init_subclass__(**kwargs)
        for hook in ("floquet", "periodic_response"):
            func = cls.__dict__.get(hook)
            if func is not None and not getattr(func, "__rotorlab_limited__", False):
                if not getattr(func, "__isabstractmethod__", False):
                    setattr(cls, hook, with_limited_blas(_guarded(func)))

    @abstractmethod
    def floquet(self, system: LinearPeriodicSystem) -> FloquetResult:
        """Floquet analysis of the homogeneous part ``q' = A(psi) q`` of ``system``.

        Returns
        -------
        FloquetResult
            Multipliers, exponents (per unit azimuth, principal branch), eigenvectors
            and the monodromy where the method forms one.
        """

    @abstractmethod
    def periodic_response(self, system: LinearPeriodicSystem) -> PeriodicResponse:
        """The periodic solution of ``q' = A(psi) q + f(psi)``.

        Raises
        ------
        SingularPeriodicSystemError
            When ``det(I - Phi(T))`` is numerically zero (a multiplier at 1).
        ConvergenceError
            When the method's convergence check fails.
        """

    def options(self) -> dict[str, Any]:
        """The solver's options (its attrs fields) and their values."""
        return option_values(self)

    def _dense_size(self, system: Any) -> int:
        """Size of the largest dense matrix a hook factorises for ``system`` (decides the
        BLAS thread limit, :mod:`rotorlab._threads`; default the state count)."""
        return int(system.n)

    @staticmethod
    def _check_system(system: Any) -> LinearPeriodicSystem:
        if not isinstance(system, LinearPeriodicSystem):
            raise InputError(
                "system must be a rotorlab.periodic.LinearPeriodicSystem, got "
                f"{type(system).__name__}: {system!r}"
            )
        return system
