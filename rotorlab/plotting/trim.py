"""Trim curves against advance ratio, like the seed paper's Figs. 4 (propulsive) and 5
(moment): one panel per trim variable, one line per inflow model.

matplotlib is imported inside the functions only (Agg-safe ``Figure`` API, no window).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from rotorlab.errors import InputError

__all__ = ["PANELS", "plot_trim_sweep"]

#: variables plotted per procedure: (field, label, scale to the plotted unit)
PANELS: dict[str, tuple[tuple[str, str, float], ...]] = {
    "propulsive": (
        ("theta_0", r"$\theta_0$ [deg]", 180.0 / math.pi),
        ("theta_1c", r"$\theta_{1c}$ [deg]", 180.0 / math.pi),
        ("theta_1s", r"$\theta_{1s}$ [deg]", 180.0 / math.pi),
        ("alpha_R", r"$\alpha_R$ [deg] (forward tilt)", 180.0 / math.pi),
        ("lambda_0", r"$\lambda_0$", 1.0),
        ("beta_0", r"$\beta_0$ (coning, tip $w/R$)", 1.0),
    ),
    "moment": (
        ("C_T", r"$C_T$", 1.0),
        ("theta_1c", r"$\theta_{1c}$ [deg]", 180.0 / math.pi),
        ("theta_1s", r"$\theta_{1s}$ [deg]", 180.0 / math.pi),
        ("lambda_0", r"$\lambda_0$", 1.0),
        ("C_H", r"$C_H$ (aft)", 1.0),
        ("beta_0", r"$\beta_0$ (coning, tip $w/R$)", 1.0),
    ),
}

_STYLE = {"uniform": "-o", "glauert": "--s", "drees": ":^"}


def plot_trim_sweep(sweeps: Sequence[Any], *, title: str | None = None, figure: Any = None) -> Any:
    """Trim variables against mu for one or more :class:`rotorlab.trim.TrimSweep`.

    Parameters
    ----------
    sweeps : sequence of TrimSweep
        Same procedure, typically uniform vs Glauert vs Drees inflow.
    title : str, optional
        Figure title.
    figure : matplotlib.figure.Figure, optional
        Drawn into (cleared); a new 3 x 2 figure otherwise.

    Returns
    -------
    matplotlib.figure.Figure
    """
    sweeps = list(sweeps)
    if not sweeps:
        raise InputError("plot_trim_sweep needs at least one sweep, got none")
    procs = {s.procedure for s in sweeps}
    if len(procs) != 1 or next(iter(procs)) not in PANELS:
        raise InputError(
            f"all sweeps must share one procedure among {sorted(PANELS)}, got {sorted(procs)}"
        )
    panels = PANELS[next(iter(procs))]
    if figure is None:
        from matplotlib.figure import Figure  # start-up: matplotlib

        figure = Figure(figsize=(9.0, 9.0), layout="constrained")
    else:
        figure.clear()
    axes = figure.subplots(3, 2, sharex=True).ravel()
    for s in sweeps:
        mu = np.array([r.mu for r in s.results])
        for ax, (field, label, scale) in zip(axes, panels, strict=True):
            y = np.array([getattr(r, field) for r in s.results], dtype=float) * scale
            ax.plot(mu, y, _STYLE.get(s.inflow, "-x"), label=s.inflow, markersize=4)
            ax.set_ylabel(label)
        for m in s.failures:
            for ax in axes:
                ax.axvline(m, color="0.8", linewidth=0.8, zorder=0)
    for ax in axes:
        ax.grid(True, linewidth=0.4)
    for ax in axes[-2:]:
        ax.set_xlabel(r"advance ratio $\mu$")
    axes[0].legend(title="inflow")
    figure.suptitle(title or f"{next(iter(procs))} trim")
    return figure
