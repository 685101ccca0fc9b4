"""Real parts of the Floquet exponents against a sweep parameter, per mode and k (the
seed paper's stability plots, Figs. 12-26).  matplotlib is imported inside the functions."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rotorlab.plotting._style import (
    MARKERS,
    OKABE_ITO,
    YLABELS,
    group_style,
    k_style,
    label_panel,
    legend_below,
    panel_grid,
    place_panels,
    suptitle,
)

__all__ = ["MARKERS", "OKABE_ITO", "PARAMETER_LABELS", "plot_stability"]

#: axis labels (with units) of the usual sweep parameters
PARAMETER_LABELS = {
    "mu": "advance ratio \u03bc",  # Unicode, no mathtext (rotorlab.plotting._style.YLABELS)
    "C_W": r"weight coefficient $C_W$",
    "lock_number": r"Lock number $\gamma$",
    "theta_0": r"collective $\theta_0$ (rad)",
    "lag_stiffness": r"lag stiffness $EI_2/(m_0\Omega^2R^4)$",
}


def plot_stability(
    sweeps: Any,
    *,
    modes: Sequence[str] | None = None,
    k: Sequence[int] | None = None,
    labels: Sequence[str] | None = None,
    title: str | None = None,
    part: str = "real",
) -> Any:
    """One panel per mode: the real part (per rev; < 0 stable) of its least damped exponent
    against the swept parameter, one line per k (and per sweep when several are given, e.g.
    cflt against flap-lag), in the style of every stability figure
    (:mod:`rotorlab.plotting._style`: colour and marker = k, line style = sweep, one legend
    below the panels).

    Parameters
    ----------
    sweeps : StabilitySweep or sequence of them
    modes : sequence of str, optional
        The modes to draw (default all of the first sweep).
    k : sequence of int, optional
        The quasilinearization indices to draw (default all).
    labels : sequence of str, optional
        A legend label per sweep (default: the model names).
    part : {"real", "imag", "damping_ratio"}
        What to draw.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt  # start-up: matplotlib

    if not isinstance(sweeps, list | tuple):
        sweeps = [sweeps]
    first = next((r for r in sweeps[0].results if r is not None), None)
    if first is None:
        raise ValueError("no converged point to plot")
    if modes is None:
        modes = list(first.model.labels)
    ks = sorted(k) if k is not None else sorted(first.stability)
    if labels is None:
        labels = [next((r.model.name for r in s.results if r is not None), "?") for s in sweeps]
    fig, axes = panel_grid(plt, len(modes))

    xlabel = PARAMETER_LABELS.get(sweeps[0].parameter, sweeps[0].parameter)
    for ax, mode in zip(axes.ravel(), modes, strict=False):
        for si, sw in enumerate(sweeps):
            for kk in ks:
                x, y = sw.curve(mode, kk, part)
                if x.size == 0:
                    continue
                ax.plot(x, y, ms=3.5, lw=1.1, **k_style(kk), **group_style(si))
        if part == "real":
            ax.axhline(0.0, color="0.5", lw=0.7)
        label_panel(ax, mode, xlabel, YLABELS[part])
        ax.grid(alpha=0.3)
    for ax in axes.ravel()[len(modes) :]:
        ax.set_visible(False)
    rows = legend_below(fig, ks, list(labels) if len(sweeps) > 1 else [])
    place_panels(fig, axes, rows, suptitle(fig, title))
    return fig
