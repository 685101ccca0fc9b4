"""Modal response of the periodic equilibrium against azimuth (the seed's Figs. 6-11)."""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorlab.plotting._style import OKABE_ITO

__all__ = ["plot_response"]

_UNITS = {"flap": r"tip $w/R$", "lag": r"tip lag $h$ ($-v/R$)", "torsion": r"tip $\phi$ (rad)"}


def _family_axes(states: list[str], width: float, height: float) -> tuple[list[str], Any, Any]:
    """The families (flap, lag, torsion) of ``states`` and a figure with one panel each,
    sharing the azimuth axis."""
    import matplotlib.pyplot as plt  # start-up: matplotlib

    families = [f for f in ("flap", "lag", "torsion") if any(s.startswith(f) for s in states)]
    fig, axes = plt.subplots(
        len(families),
        1,
        figsize=(width, height * len(families)),
        layout="constrained",
        sharex=True,
        squeeze=False,
    )
    return families, fig, axes


def _finish_family_axes(
    fig: Any, axes: Any, families: list[str], legend_size: float, title: str | None
) -> Any:
    """Units, grid and legend per panel; the azimuth axis in degrees; the title."""
    for ax, fam in zip(axes[:, 0], families, strict=True):
        ax.set(ylabel=_UNITS[fam])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=legend_size, ncol=2)
    axes[-1, 0].set(xlabel=r"azimuth $\psi$ (deg)", xticks=np.arange(0, 361, 60))
    if title:
        fig.suptitle(title)
    return fig


def plot_response(
    result: Any,
    *,
    iterates: Any = (0, -1),
    states: Any = None,
    n_psi: int = 181,
    title: str | None = None,
) -> Any:
    """The modal coordinates of the periodic equilibrium against psi, one panel per family,
    for the quasilinearization iterates ``iterates`` (default: k = 0 and the last).

    Parameters
    ----------
    result : AnalysisResult
        With an equilibrium (some k >= 1 computed).
    iterates : sequence of int
        Iterate indices (negative counts from the last).
    states : sequence of str, optional
        Modal coordinates to draw (default every one, e.g. ``"flap 1"``).
    """
    eq = result.equilibrium
    if eq is None:
        raise ValueError("the result has no equilibrium: run the analysis with some k >= 1")
    labels = list(result.model.labels)
    states = labels if states is None else list(states)
    families, fig, axes = _family_axes(states, 6.4, 2.4)
    psi = np.linspace(0.0, 2 * np.pi, n_psi)
    idx = [eq.iterates[i] for i in iterates]
    for ax, fam in zip(axes[:, 0], families, strict=True):
        for si, s in enumerate(x for x in states if x.startswith(fam)):
            j = labels.index(s)
            for li, it in enumerate(idx):
                y = np.asarray(it.response(psi))[:, j]
                ax.plot(
                    np.degrees(psi),
                    y,
                    color=OKABE_ITO[si % len(OKABE_ITO)],
                    ls=("-", "--", ":", "-.")[li % 4],
                    label=f"{s}, k = {it.k}",
                )
    return _finish_family_axes(fig, axes, families, 8, title)
