"""Stability over a parameter: one :class:`~rotorlab.analysis.Analysis` point per value.

A point that fails (trim not converged, no periodic solution, quasilinearization
diverged, bad input for that value) is recorded with its error and the sweep goes on.
Modes are followed from one value to the next by the correlation (modal assurance
criterion) of their Floquet eigenvectors, so a mode keeps its name where frequencies cross
or lock on n/2 per rev (:func:`track_modes`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import attrs
import numpy as np
from scipy.optimize import linear_sum_assignment

from rotorlab._threads import with_limited_blas
from rotorlab.errors import RotorlabError

__all__ = ["StabilitySweep", "mac", "stability_sweep", "track_modes"]


def mac(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion ``|a_i^H b_j|^2 / (|a_i|^2 |b_j|^2)`` between the columns of
    two eigenvector matrices (n, p) and (n, q) -> (p, q)."""
    num = np.abs(a.conj().T @ b) ** 2
    den = np.outer(np.sum(np.abs(a) ** 2, axis=0), np.sum(np.abs(b) ** 2, axis=0))
    return num / np.where(den > 0, den, 1.0)


def track_modes(results: Sequence[Any]) -> list[dict[str, str]]:
    """Relabel the modes of consecutive stability results by eigenvector correlation.

    For each pair of neighbouring points the exponents' Floquet eigenvectors (at psi = 0)
    are compared by the MAC and matched one to one (Hungarian method); a mode's name then
    follows its best match.  Returns, per point, a map from the point's own label to the
    tracked label.  The first point keeps its labels.
    """
    maps: list[dict[str, str]] = []
    prev = None
    for res in results:
        if res is None:
            maps.append({})
            prev = None
            continue
        V = res.eigenvectors
        labels = [e.mode for e in res.exponents]
        if prev is None:
            maps.append({lab: lab for lab in labels})
        else:
            Vp, labp, mp = prev
            score = mac(Vp, V)
            r, c = linear_sum_assignment(-score)
            new: dict[str, str] = {}
            votes: dict[str, dict[str, float]] = {}
            for i, j in zip(r, c, strict=True):
                votes.setdefault(labels[j], {}).setdefault(mp.get(labp[i], labp[i]), 0.0)
                votes[labels[j]][mp.get(labp[i], labp[i])] += score[i, j]
            taken: set[str] = set()
            for lab in sorted(votes, key=lambda s: -max(votes[s].values())):
                for cand, _v in sorted(votes[lab].items(), key=lambda kv: -kv[1]):
                    if cand not in taken:
                        new[lab] = cand
                        taken.add(cand)
                        break
                else:
                    new[lab] = lab
            maps.append(new)
        prev = (V, labels, maps[-1])
    return maps


@attrs.frozen(kw_only=True, eq=False)
class StabilitySweep:
    """Labelled Floquet exponents over the values of one parameter.

    Attributes
    ----------
    parameter : str
        The swept case parameter (``"mu"``, ``"C_W"``, ``"lag_stiffness"`` ...).
    values : tuple
        Its values, in order.
    results : tuple
        One :class:`~rotorlab.analysis.AnalysisResult` per value (None where it failed).
    failures : dict
        value -> ``"ErrorName: message"`` of the points that failed.
    """

    parameter: str
    values: tuple[Any, ...]
    results: tuple[Any, ...]
    failures: dict[Any, str]
    tracked: bool = True

    def rows(self) -> list[dict[str, Any]]:
        """Tidy rows: one per value, k and exponent (``parameter``, ``k``, ``mode``, ``real``,
        ``imag``, ``damping_ratio``, ``energy_fraction``); failed values get one row with
        ``error``."""
        out: list[dict[str, Any]] = []
        for value, res in zip(self.values, self.results, strict=True):
            if res is None:
                out.append({self.parameter: value, "error": self.failures.get(value, "")})
                continue
            for row in res.rows():
                row[self.parameter] = value
                out.append(row)
        return out

    def to_dataframe(self) -> Any:
        import pandas as pd  # start-up: pandas (~1 s to import) only for a DataFrame

        return pd.DataFrame(self.rows())

    def curve(self, mode: str, k: int, part: str = "real") -> tuple[np.ndarray, np.ndarray]:
        """(values, part) of the least damped exponent of ``mode`` at index ``k``."""
        xs, ys = [], []
        for value, res in zip(self.values, self.results, strict=True):
            if res is None or k not in res.stability:
                continue
            try:
                e = res.stability[k].least_damped(mode)
            except KeyError:
                continue
            xs.append(float(value))
            ys.append(getattr(e, part))
        return np.array(xs), np.array(ys)

    def plot(self, **kwargs: Any) -> Any:
        """Real parts against the parameter, one panel per mode, one line per k."""
        from rotorlab.plotting.stability import plot_stability  # start-up: see Analysis.plot

        return plot_stability(self, **kwargs)


@with_limited_blas
def stability_sweep(
    analysis: Any,
    parameter: str,
    values: Sequence[Any],
    *,
    progress: Callable[[int, int], None] | None = None,
    track: bool = True,
    **fixed: Any,
) -> StabilitySweep:
    """Run ``analysis`` at each value of ``parameter`` (a flat case parameter).

    Parameters
    ----------
    analysis : Analysis
    parameter : str
        E.g. ``"mu"``.
    values : sequence
        The values, in sweep order.
    progress : callable, optional
        Called as ``progress(done, total)`` after each point.
    track : bool
        Relabel modes by eigenvector correlation between neighbouring points.
    **fixed
        Further overrides for every point.

    Each point's equilibrium stops at the iterates the largest k needs (y^0 ... y^(k - 1):
    the exponents are those of the converged iteration) unless the analysis was built with
    ``converge=True``; ``result.equilibrium.resume()`` converges one.  Any other analysis
    object (one without ``Analysis._run``, e.g. :class:`~rotorlab.analysis.RotorAnalysis`)
    is run point by point through its ``run``.
    """
    results: list[Any] = []
    failures: dict[Any, str] = {}
    vals = tuple(values)
    for i, v in enumerate(vals):
        try:
            # the exponents are the product: the equilibrium stops at what max(k) needs
            # unless the analysis asks to converge it (Analysis(converge=...)); an analysis
            # without that choice (e.g. RotorAnalysis) runs as run() does
            run = getattr(analysis, "_run", None)
            if run is None:
                results.append(analysis.run(**{parameter: v}, **fixed))
            else:
                results.append(run({parameter: v, **fixed}, analysis.converge is True))
        except (RotorlabError, np.linalg.LinAlgError) as exc:
            results.append(None)
            failures[v] = f"{type(exc).__name__}: {exc}"
        if progress is not None:
            progress(i + 1, len(vals))
    if track:
        results = _apply_tracking(results)
    return StabilitySweep(
        parameter=parameter,
        values=vals,
        results=tuple(results),
        failures=failures,
        tracked=track,
    )


def _apply_tracking(results: list[Any]) -> list[Any]:
    """Rename the exponents of every k by MAC tracking across the sweep (per k)."""
    ks = sorted({k for r in results if r is not None for k in r.stability})
    out = list(results)
    for k in ks:
        seq = [r.stability.get(k) if r is not None else None for r in out]
        maps = track_modes(seq)
        for r, m in zip(out, maps, strict=True):
            if r is None or k not in r.stability or not m:
                continue
            st = r.stability[k]
            # only the exponents whose label changes are rebuilt (most keep theirs)
            renamed = tuple(
                e if m.get(e.mode, e.mode) == e.mode else attrs.evolve(e, mode=m[e.mode])
                for e in st.exponents
            )
            if any(a is not b for a, b in zip(renamed, st.exponents, strict=True)):
                r.stability[k] = attrs.evolve(st, exponents=renamed)
    return out
