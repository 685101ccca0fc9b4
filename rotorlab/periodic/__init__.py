"""Linear periodic systems, periodic solvers and Floquet analysis.

>>> import numpy as np
>>> from rotorlab.periodic import LinearPeriodicSystem, get_solver
>>> system = LinearPeriodicSystem(lambda psi: np.array([[0.0, 1.0], [-1.0, -0.1]]))
>>> fl = get_solver("transition-matrix", steps=252).floquet(system)
>>> bool(np.allclose(fl.exponents.real, -0.05, atol=1e-4))
True

Solvers are registered in the entry-point group ``rotorlab.periodic_solvers``
(:func:`available_solvers` lists them); see ``docs/periodic_solvers.md``.
"""

from rotorlab.periodic.base import PeriodicSolver
from rotorlab.periodic.floquet import (
    FloquetResult,
    damping_ratio,
    exponents_from_multipliers,
    match_multipliers,
    resolve_frequencies,
)
from rotorlab.periodic.response import PeriodicResponse
from rotorlab.periodic.system import LinearPeriodicSystem
from rotorlab.registry import get_registry, plugin_getter

get_solver = plugin_getter("rotorlab.periodic_solvers")
get_solver.__name__ = "get_solver"

#: The periodic solver rotorlab uses when none is named (the trim's flap equation, the
#: equilibrium and stability, case files): the fourth-order Magnus transition matrix with
#: its class defaults (64 steps, the paper's 126-step RK-Gill response), chosen by accuracy
#: per cost (benchmarks/README.md, "Issue 15"): on the paper's points its exponents are
#: within 3.7e-6 of scipy's DOP853 at rtol 1e-12, where the seed paper's 252-step
#: transition matrix is within 1.8e-4, for fewer operations.  The paper's method is one
#: setting away: ``solver="transition-matrix"`` (its class defaults are the paper's 252 /
#: 126 steps).  The one definition.
DEFAULT_SOLVER = "magnus4"


def available_solvers() -> list[str]:
    """Names of the installed periodic solvers (entry-point group
    ``rotorlab.periodic_solvers``)."""
    return get_registry("rotorlab.periodic_solvers").names()


__all__ = [
    "DEFAULT_SOLVER",
    "FloquetResult",
    "LinearPeriodicSystem",
    "PeriodicResponse",
    "PeriodicSolver",
    "available_solvers",
    "damping_ratio",
    "exponents_from_multipliers",
    "get_solver",
    "match_multipliers",
    "resolve_frequencies",
]
