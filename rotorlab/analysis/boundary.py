"""Stability boundaries: the parameter value where a mode's real part crosses zero, found by
bracketing and root finding (Brent's method), not read off a grid.

>>> from rotorlab.analysis import Analysis, stability_boundary
>>> a = Analysis(get_case("stiff-inplane"), k=(0,))
>>> b = stability_boundary(a, "lag 1", "lock_number", (5.5, 40.0), k=0)  # doctest: +SKIP
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import attrs
import numpy as np
from scipy.optimize import brentq

from rotorlab.errors import ConvergenceError, InputError, RotorlabError

__all__ = ["StabilityBoundary", "sign_changes", "stability_boundary"]


@attrs.frozen(kw_only=True, eq=False)
class StabilityBoundary:
    """A zero crossing of the real part of one mode's exponent.

    Attributes
    ----------
    mode : str
    k : int
    parameter : str
    value : float
        The parameter where zeta = 0 (to ``xtol``).
    bracket : tuple of float
        The sign-changing interval the root was found in.
    direction : str
        ``"destabilising"`` when zeta goes from < 0 to > 0 with increasing parameter.
    evaluations : int
        Analysis points computed by the root finder (the scan excluded).
    """

    mode: str
    k: int
    parameter: str
    value: float
    bracket: tuple[float, float]
    direction: str
    evaluations: int

    def to_dict(self) -> dict[str, Any]:
        return attrs.asdict(self)


def _zeta(analysis: Any, mode: str, k: int, parameter: str, value: float, fixed: dict) -> float:
    res = analysis.run(**{parameter: float(value)}, **fixed)
    if k not in res.stability:
        raise InputError(f"the analysis does not compute k = {k} (its k are {analysis.k})")
    return float(res.stability[k].least_damped(mode).real)


def stability_boundary(
    analysis: Any,
    mode: str,
    parameter: str,
    interval: Sequence[float] | None = None,
    *,
    k: int = 0,
    scan: Sequence[float] | None = None,
    zetas: Sequence[float] | None = None,
    xtol: float = 1e-5,
    **fixed: Any,
) -> list[StabilityBoundary]:
    """Every zero crossing of mode ``mode``'s least damped real part at index ``k``.

    Parameters
    ----------
    analysis : Analysis
        The pipeline (its ``k`` must include ``k``).
    mode : str
        E.g. ``"lag 1"``.
    parameter : str
        A flat case parameter (``"mu"``, ``"lock_number"``, ``"C_W"``, ...).
    interval : (lo, hi), optional
        Bracket to search; with ``scan`` absent it is scanned at 9 equally spaced values.
    scan : sequence of float, optional
        The values to scan for sign changes (e.g. a finished sweep's grid).
    zetas : sequence of float, optional
        The real parts at the ``scan`` values when they are known (a finished sweep's
        table: :meth:`rotorlab.results.Results.refine_crossings`); they are then not
        recomputed, only the roots inside the sign-changing brackets.
    xtol : float
        Absolute tolerance of the root in the parameter.
    **fixed
        Further overrides for every point.

    Returns
    -------
    list of StabilityBoundary
        One per sign change of the scan (empty when the mode keeps its sign).

    Raises
    ------
    ConvergenceError
        When a point inside a bracket fails (trim, quasilinearization), with the value.
    """
    values, zetas = _scan(analysis, mode, k, parameter, interval, scan, zetas, fixed)
    return [
        _boundary(analysis, mode, k, parameter, bracket, xtol, fixed)
        for bracket in sign_changes(values, zetas)
    ]


def _scan(analysis, mode, k, parameter, interval, scan, zetas, fixed):
    """(values, zetas) of :func:`stability_boundary`'s scan: the values given (or 9 across
    ``interval``) and their real parts (given, or computed; NaN where a point fails)."""
    if scan is None:
        if interval is None:
            raise InputError("stability_boundary needs an interval (lo, hi) or scan values")
        lo, hi = (float(v) for v in interval)
        if not hi > lo:
            raise InputError(f"interval must be (lo, hi) with hi > lo, got {interval!r}")
        scan = np.linspace(lo, hi, 9)
    values = np.asarray(scan, dtype=float)
    if values.ndim != 1 or values.size < 2 or not np.all(np.diff(values) > 0):
        raise InputError("scan values must be increasing, at least two")
    if zetas is None:
        known = []
        for v in values:
            try:
                known.append(_zeta(analysis, mode, k, parameter, v, fixed))
            except RotorlabError:
                known.append(np.nan)
        return values, np.asarray(known)
    zetas = np.asarray(zetas, dtype=float)
    if zetas.shape != values.shape:
        raise InputError(
            f"zetas must give one real part per scan value ({values.size}), got shape "
            f"{zetas.shape}",
            parameter="zetas",
        )
    return values, zetas


def _boundary(analysis, mode, k, parameter, bracket, xtol, fixed) -> StabilityBoundary:
    """The root of the real part inside one sign-changing ``bracket`` of
    :func:`sign_changes` (Brent's method)."""
    lo, hi, a, b, direction = bracket
    count = [0]

    def f(v: float) -> float:
        count[0] += 1
        try:
            return _zeta(analysis, mode, k, parameter, v, fixed)
        except RotorlabError as exc:
            raise ConvergenceError(
                f"stability_boundary: the point {parameter} = {v:.6g} failed: {exc}",
                value=v,
            ) from exc

    if a == 0.0:
        root = lo
    elif b == 0.0:
        root = hi
    else:
        try:
            root = brentq(f, lo, hi, xtol=xtol)
        except ValueError:  # the given zetas and the analysis disagree in sign
            raise ConvergenceError(
                f"stability_boundary: {mode!r} (k = {k}) has real parts {a:g} and {b:g} "
                f"at {parameter} = {lo:g} and {hi:g} as given, but the analysis does not "
                "change sign there (another labelling of the modes?)",
                mode=mode,
                bracket=(lo, hi),
            ) from None
    return StabilityBoundary(
        mode=mode,
        k=k,
        parameter=parameter,
        value=float(root),
        bracket=(lo, hi),
        direction=direction,
        evaluations=count[0],
    )


def sign_changes(values: Any, zetas: Any) -> list[tuple[float, float, float, float, str]]:
    """The brackets where ``zetas`` (real parts at increasing ``values``) changes sign:
    ``(low, high, zeta_low, zeta_high, direction)``, direction ``"destabilising"`` when
    zeta grows through zero; NaN (a failed point) brackets nothing.  A zero at a value is
    one crossing, in the bracket that ends there (the first bracket for a zero at the
    first value)."""
    v = np.asarray(values, dtype=float)
    z = np.asarray(zetas, dtype=float)
    out = []
    for i in range(v.size - 1):
        a, b = z[i], z[i + 1]
        # the signs, not the product: two tiny real parts of one sign multiply to 0.0
        if not (np.isfinite(a) and np.isfinite(b)) or np.sign(a) * np.sign(b) > 0:
            continue
        if a == 0.0 and (i > 0 or b == 0.0):
            continue  # reported by the bracket that ends at this zero
        out.append(
            (float(v[i]), float(v[i + 1]), float(a), float(b),
             "destabilising" if a < b else "stabilising")
        )  # fmt: skip
    return out
