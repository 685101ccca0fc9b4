"""Mode labels of a sweep's table, tracked along its first parameter.

Each point labels its own exponents (energy labelling of
:func:`rotorlab.models.floquet_stability`) and stores, per k, the Floquet eigenvector of
each labelled exponent; the table then carries labels *tracked* along the first swept
parameter (for every combination of the others) by eigenvector correlation, as
:func:`rotorlab.analysis.track_modes` does for :meth:`~rotorlab.analysis.Analysis.sweep`,
so a mode's curve stays continuous where frequencies cross or lock.  The point files keep
their own labels; the sidecar's ``mode_tracking`` lists every label that tracking changed.
"""

from __future__ import annotations

import json
from types import SimpleNamespace
from typing import Any

import numpy as np

from rotorlab.analysis.sweep import track_modes

__all__ = ["track_records"]


class _Tracked:
    """What :func:`rotorlab.analysis.track_modes` reads of a stability result."""

    def __init__(self, data: dict[str, Any]) -> None:
        self.eigenvectors = (np.asarray(data["re"]) + 1j * np.asarray(data["im"])).T
        self.exponents = [SimpleNamespace(mode=lab) for lab in data["labels"]]


def track_records(records: list[dict[str, Any]], parameters: list[str]) -> list[dict[str, Any]]:
    """Relabel the stability rows of ``records`` (grid order) by MAC tracking.

    Tracking runs along ``parameters[0]`` through the points that share the values of the
    other parameters, separately for every k; a failed point, or one without stored
    vectors (a folder from an older rotorlab), restarts the chain.  The records' rows are
    changed in place; returns the changes as ``{"index", "k", "own", "tracked"}`` dicts.
    """
    lines: dict[tuple, list[dict[str, Any]]] = {}
    for rec in records:
        key = tuple(json.dumps(rec["values"].get(p)) for p in parameters[1:])
        lines.setdefault(key, []).append(rec)
    changes: list[dict[str, Any]] = []
    for line in lines.values():
        ks = sorted({k for r in line for k in r.get("modal_vectors", {})}, key=int)
        for k in ks:
            seq = [
                _Tracked(r["modal_vectors"][k])
                if r["status"] == "ok" and k in r.get("modal_vectors", {})
                else None
                for r in line
            ]
            for rec, mapping in zip(line, track_modes(seq), strict=True):
                for row in rec["rows"]:
                    if str(row["k"]) != k or row["mode"] not in mapping:
                        continue
                    new = mapping[row["mode"]]
                    if new != row["mode"]:
                        changes.append(
                            {"index": rec["index"], "k": int(k), "own": row["mode"], "tracked": new}
                        )
                        row["mode"] = new
    return changes
