"""The seed paper's results (section 4.2, Figs. 6-26) recomputed, one function per figure.

``rotorlab reproduce FIG`` (``FIG`` = ``fig6`` ... ``fig26`` or ``all``; ``--fast`` for 5
advance ratios instead of 21) draws each figure and writes its data as a tidy CSV next to
it.  The settings are the paper's (section 4.1): uniform blades, uniform inflow, C_W = 0.005
propulsive trim or theta_0 = 8.2 deg, alpha_R = 0 moment trim, two modes per family on a
5-function basis, transition matrix with 252 steps and a 126-step RK-Gill response,
reversed flow F = -1, structural damping zero unless stated (Figs. 12-13 also with 0.005 in
the first lag mode and 0.0008 in the second).  ``docs/validation/paper.md`` sets each of the
paper's stated findings beside these figures.
"""

from __future__ import annotations

import csv
import difflib
import functools
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from rotorlab.analysis import Analysis
from rotorlab.cases import get_case
from rotorlab.errors import InputError
from rotorlab.plotting.response import plot_response
from rotorlab.plotting.stability import plot_stability

__all__ = ["FIGURES", "PAPER_METHOD", "compute", "figure", "mu_grid", "paper_analysis"]

_PAPER_DAMPING = (0.005, 0.0008)
MOMENT = {"theta_0": 0.1432, "alpha_R": 0.0}
#: The paper's periodic method (section 4.1: transition matrix with 252 steps, a 126-step
#: RK-Gill response; 64 Fourier samples of the systems, within 2e-10 of exact evaluation),
#: pinned for every figure: rotorlab's defaults are chosen by accuracy per cost instead
#: (``rotorlab.periodic.DEFAULT_SOLVER``; benchmarks/README.md, "Issue 15").
PAPER_METHOD: dict[str, Any] = {
    "solver": "transition-matrix",
    "solver_options": {"steps": 252, "response_steps": 126},
    "samples": 64,
}


def paper_analysis(case: str, procedure: str = "propulsive", **options: Any) -> Analysis:
    """The Analysis of a figure: the shipped case with the paper's method
    (:data:`PAPER_METHOD`), k = 0, 1, 2, and ``options``."""
    return Analysis(get_case(case), procedure=procedure, k=(0, 1, 2), **PAPER_METHOD, **options)


def mu_grid(fast: bool) -> list[float]:
    """The advance ratios of the stability figures: 0 ... 0.4 in 0.02 (fast: 0.1)."""
    step = 0.1 if fast else 0.02
    return [round(v, 4) for v in np.arange(0.0, 0.4 + 1e-9, step)]


@functools.lru_cache(maxsize=32)
def _sweep(case: str, procedure: str, model: str, damping: bool, fast: bool) -> Any:
    kw: dict[str, Any] = dict(MOMENT) if procedure == "moment" else {}
    if damping:
        kw["damping_lag"] = _PAPER_DAMPING
    a = paper_analysis(case, procedure, model=model, **kw)
    return a.sweep("mu", mu_grid(fast))


@functools.lru_cache(maxsize=8)
def _point(case: str, mu: float) -> Any:
    return paper_analysis(case).run(mu=mu)


#: figure -> (kind, settings)
FIGURES: dict[str, tuple[str, dict[str, Any]]] = {
    "fig6": ("response", {"mu": 0.2, "states": ("flap 1",)}),
    "fig7": ("response", {"mu": 0.2, "states": ("lag 1",)}),
    "fig8": ("response", {"mu": 0.2, "states": ("torsion 1",)}),
    "fig9": ("response", {"mu": 0.4, "states": ("flap 1", "flap 2")}),
    "fig10": ("response", {"mu": 0.4, "states": ("lag 1",)}),
    "fig11": ("response", {"mu": 0.4, "states": ("torsion 1",)}),
    "fig12": ("damping", {"case": "soft-inplane", "modes": ("lag 1",)}),
    "fig13": ("damping", {"case": "soft-inplane", "modes": ("lag 2",)}),
    "fig14": (
        "stability",
        {
            "case": "soft-inplane",
            "procedure": "propulsive",
            "modes": ("flap 1", "flap 2", "torsion 1", "torsion 2"),
        },
    ),
    "fig15": (
        "stability",
        {"case": "stiff-inplane", "procedure": "propulsive", "modes": ("lag 1",)},
    ),
    "fig16": (
        "stability",
        {"case": "stiff-inplane", "procedure": "propulsive", "modes": ("lag 2",)},
    ),
    "fig17": (
        "stability",
        {"case": "stiff-inplane", "procedure": "propulsive", "modes": ("flap 1", "flap 2")},
    ),
    "fig18": (
        "stability",
        {"case": "stiff-inplane", "procedure": "propulsive", "modes": ("torsion 1", "torsion 2")},
    ),
    "fig19": (
        "stability",
        {"case": "soft-inplane", "procedure": "moment", "modes": ("lag 1", "lag 2")},
    ),
    "fig20": (
        "stability",
        {
            "case": "soft-inplane",
            "procedure": "moment",
            "modes": ("flap 1", "flap 2", "torsion 1", "torsion 2"),
        },
    ),
    "fig21": (
        "stability",
        {"case": "stiff-inplane", "procedure": "moment", "modes": ("lag 1", "lag 2")},
    ),
    "fig22": (
        "stability",
        {"case": "stiff-inplane", "procedure": "moment", "modes": ("flap 1", "flap 2")},
    ),
    "fig23": (
        "stability",
        {"case": "stiff-inplane", "procedure": "moment", "modes": ("torsion 1", "torsion 2")},
    ),
    "fig24": ("comparison", {"modes": ("lag 1",)}),
    "fig25": ("comparison", {"modes": ("lag 2",)}),
    "fig26": ("comparison", {"modes": ("flap 1", "flap 2")}),
}

_TITLES = {
    "response": "Soft in-plane response, propulsive trim, C_W = 0.005, mu = {mu}",
    "damping": "Soft in-plane stability, propulsive trim, C_W = 0.005 (dashed: eta_SL = 0.005, "
    "0.0008)",
    "stability": "{case}, {procedure} trim",
    "comparison": "Soft in-plane, propulsive trim: CFLT (solid) and flap-lag (dashed)",
}


def compute(name: str, fast: bool = False) -> tuple[Any, list[dict[str, Any]]]:
    """The figure ``name`` and its data rows (tidy: one row per curve point)."""
    if name not in FIGURES:
        close = difflib.get_close_matches(name, list(FIGURES), n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise InputError(f"unknown figure {name!r}{hint} Figures: fig6 ... fig26, all")
    kind, spec = FIGURES[name]
    title = _TITLES[kind].format(**spec)
    rows: list[dict[str, Any]] = []
    if kind == "response":
        res = _point("soft-inplane", spec["mu"])
        iterates = res.equilibrium.iterates
        drawn = (0, 2 if len(iterates) > 2 else -1)
        fig = plot_response(res, iterates=drawn, states=spec["states"], title=f"{name}: {title}")
        psi = np.linspace(0, 2 * np.pi, 73)
        # the data of every iterate drawn, and the converged one (docs/validation/paper.md)
        for it in dict.fromkeys([iterates[i] for i in drawn] + [iterates[-1]]):
            y = np.asarray(it.response(psi))
            for s in spec["states"]:
                j = res.model.labels.index(s)
                rows += [
                    {"psi_deg": float(np.degrees(p)), "state": s, "k": it.k, "value": float(v)}
                    for p, v in zip(psi, y[:, j], strict=True)
                ]
        return fig, rows
    if kind == "damping":
        sws = [
            _sweep(spec["case"], "propulsive", "cflt", False, fast),
            _sweep(spec["case"], "propulsive", "cflt", True, fast),
        ]
        labels = ["no structural damping", "paper damping"]
    elif kind == "comparison":
        sws = [
            _sweep("soft-inplane", "propulsive", "cflt", False, fast),
            _sweep("soft-inplane", "propulsive", "flap-lag", False, fast),
        ]
        labels = ["CFLT", "flap-lag"]
    else:
        sws = [_sweep(spec["case"], spec["procedure"], "cflt", False, fast)]
        labels = ["CFLT"]
    fig = plot_stability(sws, modes=list(spec["modes"]), labels=labels, title=f"{name}: {title}")
    for sw, lab in zip(sws, labels, strict=True):
        for mode in spec["modes"]:
            for k in (0, 1, 2):
                x, y = sw.curve(mode, k)
                rows += [
                    {"series": lab, "mode": mode, "k": k, "mu": float(a), "real": float(b)}
                    for a, b in zip(x, y, strict=True)
                ]
        for mu, msg in sw.failures.items():
            rows.append({"series": lab, "mu": mu, "error": msg})
    return fig, rows


def figure(name: str, fast: bool = False) -> Any:
    """The matplotlib figure of ``name`` (see :func:`compute`)."""
    return compute(name, fast)[0]


def reproduce_all(
    out: Any, fast: bool = False, fmt: str = "png", progress: Callable[[str], None] | None = None
) -> list[str]:
    """Every figure into directory ``out`` (``figN.<fmt>`` and ``figN.csv``)."""
    import matplotlib.pyplot as plt  # start-up: matplotlib (~0.5 s) only to save figures

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    for name in FIGURES:
        fig, rows = compute(name, fast)
        path = out / f"{name}.{fmt}"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        keys = sorted({k for r in rows for k in r})
        with open(out / f"{name}.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)
        written.append(str(path))
        if progress is not None:
            progress(name)
    return written
