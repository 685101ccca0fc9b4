"""Deprecated: the old import path of the paper's cases.  Import from :mod:`rotorlab.cases`
(``get_case``, ``available_cases``, ``paper_blade``) and :mod:`rotorlab.parameters`
(``RotorCase``, ``RotorParameters``, ``ModalDamping``, ``FlightCondition``) instead.

Each name taken from here is the same object as at its new place, and taking it warns with
a :class:`DeprecationWarning` that names the new import (``from rotorlab.configurations
import get_case`` -> ``from rotorlab.cases import get_case``).  The paper's cases are the
shipped case files of :mod:`rotorlab.cases` (their only definition; ``rotorlab case show
soft-inplane``).

References
----------
Seed paper, section 4.1 ("Assumptions and numerical values used in the computations").
"""

from __future__ import annotations

import warnings
from typing import Any

from rotorlab import cases, parameters

#: name -> the module it is imported from now
MOVED = {
    "available_cases": cases,
    "get_case": cases,
    "paper_blade": cases,
    "FlightCondition": parameters,
    "ModalDamping": parameters,
    "RotorCase": parameters,
    "RotorParameters": parameters,
}

#: nothing is exported: a name is taken only by asking for it (and then warns), so
#: ``import *``, the API reference and dir() never touch the old names
__all__: list[str] = []


def __getattr__(name: str) -> Any:
    module = MOVED.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    warnings.warn(
        f"rotorlab.configurations is deprecated: use `from {module.__name__} import {name}`",
        DeprecationWarning,
        stacklevel=2,
    )
    return getattr(module, name)
