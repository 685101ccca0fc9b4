"""Floquet exponents against a sweep parameter (matplotlib imported inside the function)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

__all__ = ["plot_exponents"]


def plot_exponents(
    x: Any,
    series: Mapping[str, Any],
    *,
    xlabel: str = r"advance ratio $\mu$",
    reference: complex | None = None,
    reference_label: str = "analytic",
    title: str | None = None,
) -> Any:
    """Real part and frequency of one exponent per series against ``x``.

    Parameters
    ----------
    x
        ``(m,)`` sweep values (e.g. advance ratio).
    series
        Label -> ``(m,)`` complex exponents ``zeta + i omega`` (1/rev, per rev).
    reference
        A constant exponent drawn as a horizontal line on both panels (e.g. hover analytic).
    title
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt  # start-up: matplotlib

    x = np.asarray(x, dtype=float)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6), layout="constrained")
    for (label, lam), style in zip(series.items(), ("o-", "x--", "s:", "^-."), strict=False):
        lam = np.asarray(lam, dtype=complex)
        ax1.plot(x, lam.real, style, label=label)
        ax2.plot(x, lam.imag, style, label=label)
    if reference is not None:
        for ax, value in ((ax1, reference.real), (ax2, reference.imag)):
            ax.axhline(value, color="0.6", lw=0.8, label=reference_label)
    # a real part that is constant to round-off (e.g. Liouville-fixed) is drawn flat, not
    # magnified into discretisation noise by matplotlib's autoscale offset
    zetas = np.concatenate([np.asarray(v, dtype=complex).real for v in series.values()])
    centre, half = zetas.mean(), max(np.ptp(zetas), 0.1 * abs(zetas.mean()), 1e-3)
    ax1.set_ylim(centre - half, centre + half)
    ax1.ticklabel_format(axis="y", useOffset=False)
    ax1.set(xlabel=xlabel, ylabel=r"$\zeta$ (real part, 1/rev)")
    ax2.set(xlabel=xlabel, ylabel=r"$\omega$ (per rev)")
    ax1.legend()
    if title:
        fig.suptitle(title)
    return fig
