"""The plan of a sweep: its effective case file, from whatever the caller gave."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np

from rotorlab._checks import check_int
from rotorlab.analysis.pipeline import Analysis
from rotorlab.cases import CaseFile, case_to_dict, load, parse, settings_to_dict
from rotorlab.errors import InputError, RotorlabWarning
from rotorlab.parameters import RotorCase

__all__ = ["plan_sweep"]


def note(text: str) -> None:
    """A :class:`~rotorlab.errors.RotorlabWarning` of the sweep (what it changed or
    waits for), attributed to the caller's caller."""
    warnings.warn(text, RotorlabWarning, stacklevel=3)


def _case_file(case: Any) -> Any:
    if isinstance(case, CaseFile):
        return case
    if isinstance(case, Analysis):  # a Python-built analysis: its case and its settings
        data = {**case_to_dict(case.case), **settings_to_dict(case.settings)}
        return parse(data, source=case.case.name)
    if isinstance(case, RotorCase):
        return parse(case_to_dict(case), source=case.name)
    if isinstance(case, dict):
        return parse(case)
    return load(case)


def plan_sweep(
    case: Any = "soft-inplane",
    parameters: dict[str, Any] | None = None,
    *,
    kind: str | None = None,
    max_points: int | None = None,
) -> Any:
    """The effective case file of a sweep: ``case`` with its ``[sweep]`` replaced by
    ``parameters`` (name -> values, a ``START:STOP:STEP`` string or a
    ``{start, stop, step}`` table) and ``kind``; validated.

    Raises
    ------
    InputError
        No parameter to sweep, unknown parameter names (with the close matches), bad
        values, more than ``max_points`` points.
    """
    cf = _case_file(case)
    data = dict(cf.data)
    sweep = dict(data.get("sweep", {}))
    if parameters:
        sweep = {"kind": sweep.get("kind", "stability")}
        for name, values in parameters.items():
            if isinstance(values, np.ndarray | tuple):
                values = [v.item() if isinstance(v, np.generic) else v for v in values]
            sweep[name] = values
    if kind is not None:
        sweep["kind"] = kind
    data["sweep"] = sweep
    eff = parse(data, source=cf.source)
    if not eff.sweep.parameters:
        raise InputError(
            "nothing to sweep: give parameters (e.g. --mu 0:0.4:0.05 or --param "
            "lag_frequency=0.6:0.8:0.05) or a [sweep] section in the case file",
            parameter="sweep",
        )
    if max_points is not None:
        max_points = check_int("max_points", max_points, minimum=1)
    if max_points is not None and eff.sweep.size > max_points:
        raise InputError(
            f"the sweep has {eff.sweep.size} points, more than the cap of {max_points}; use a "
            "coarser grid or raise the cap with --max-points N",
            points=eff.sweep.size,
            max_points=max_points,
        )
    return eff
