"""rotorlab: rotor blade aeroelastic stability and response in forward flight.

The numerical core (``rotorlab.periodic``, ``rotorlab.blade``, ``rotorlab.inflow``,
``rotorlab.aero``, ``rotorlab.trim``) works on plain numpy arrays in the nondimensional
form of ``docs/theory.md``; dimensional inputs are accepted as pint quantities at the public
constructors only (``rotorlab.units``).

Every part (blade, aerodynamics, inflow model, trim procedure, periodic solver, aeroelastic
model) is an attrs class whose fields are its options; :func:`rotorlab.option` declares one
(its check, range, documentation and case-file form; ``docs/plugins.md``).
"""

from typing import Any

from rotorlab.errors import (
    ConvergenceError,
    InputError,
    PluginError,
    RotorlabError,
    SingularPeriodicSystemError,
    TrimError,
)

__version__ = "0.1.0"

__all__ = [
    "ConvergenceError",
    "InputError",
    "PluginError",
    "RotorlabError",
    "SingularPeriodicSystemError",
    "TrimError",
    "__version__",
    "option",
]


def __getattr__(name: str) -> Any:
    """``rotorlab.option``, imported on first use: rotorlab._fields imports numpy, and the
    ``rotorlab`` command's start-up (``rotorlab --help``) needs none (issue 15)."""
    if name == "option":
        from rotorlab._fields import option  # start-up: numpy, through rotorlab._fields

        globals()["option"] = option
        return option
    raise AttributeError(f"module 'rotorlab' has no attribute {name!r}")
