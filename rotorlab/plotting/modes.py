"""Figures of rotating blade modes: mode shapes and the fan (Campbell) diagram.

matplotlib is imported inside the functions only; they draw on the Agg-safe object API
(``matplotlib.figure.Figure``), never open a window, and return the figure for the caller to
save.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorlab.blade.modes import FAMILIES, fan_diagram
from rotorlab.errors import InputError
from rotorlab.plotting._style import OKABE_ITO as _OKABE

__all__ = ["plot_fan_diagram", "plot_mode_shapes"]

_LETTER = {"flap": "F", "lag": "L", "torsion": "T"}
#: Okabe & Ito's colours (rotorlab.plotting.stability.OKABE_ITO) and a line style per
#: family, so the families stay apart in grey print too
_COLOURS = {"flap": "#0072B2", "lag": "#D55E00", "torsion": "#009E73"}
_STYLES = {"flap": "-", "lag": "--", "torsion": "-."}
_SHAPE_SYMBOL = {"flap": r"\eta", "lag": r"\gamma", "torsion": r"\phi"}


def _spread(values: list[float], gap: float) -> list[float]:
    """Sorted label heights pushed apart to at least ``gap``, then shifted back so that their
    mean is unchanged (labels stay beside their curves)."""
    out: list[float] = []
    for v in values:
        out.append(max(v, out[-1] + gap) if out else v)
    shift = (sum(values) - sum(out)) / len(out) if out else 0.0
    return [o + shift for o in out]


def _figure(**kwargs: Any) -> Any:
    from matplotlib.figure import Figure  # start-up: matplotlib

    return Figure(**kwargs)


def plot_mode_shapes(
    modes: Any,
    families: tuple[str, ...] = FAMILIES,
    *,
    derivative: int = 0,
    points: int = 201,
    figure: Any = None,
) -> Any:
    """Rotating mode shapes of each family against the span, one panel per family.

    Parameters
    ----------
    modes
        A :class:`rotorlab.blade.modes.RotatingModes`.
    families
        Families to draw (``'flap'``, ``'lag'``, ``'torsion'``); empty families are skipped.
    derivative
        Derivative order to draw (0: the shapes, 1: slopes, 2: curvatures).
    points
        Span stations per curve.
    figure
        An existing matplotlib Figure to draw into (default: a new one).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fams = [f for f in families if f in FAMILIES and len(modes[f]) > 0]
    unknown = [f for f in families if f not in FAMILIES]
    if unknown:
        raise InputError(f"families must be among {FAMILIES}, got {unknown}")
    if not fams:
        raise InputError("no modes to plot: every requested family is empty")
    fig = figure if figure is not None else _figure(figsize=(4.0 * len(fams), 3.4))
    axes = fig.subplots(1, len(fams), squeeze=False)[0]
    x = np.linspace(0.0, 1.0, points)
    suffix = {0: "", 1: "'", 2: "''"}.get(derivative, f"^({derivative})")
    for ax, fam in zip(axes, fams, strict=True):
        fam_modes = modes[fam]
        shapes = fam_modes.shape(x, derivative)
        for i, (y, w) in enumerate(zip(shapes, fam_modes.frequencies, strict=True)):
            ax.plot(x, y, color=_OKABE[i % len(_OKABE)], ls=("-", "--", ":", "-.")[i % 4],
                    label=f"{i + 1}{_LETTER[fam]}: {w:.3f}/rev")  # fmt: skip
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_xlabel(r"span $x = x_0/\ell$")
        ax.set_ylabel(f"${_SHAPE_SYMBOL[fam]}{suffix}(x)$")
        ax.set_title(f"{fam} modes (basis {fam_modes.basis_size})")
        ax.legend(fontsize="small")
    fig.tight_layout()
    return fig


def plot_fan_diagram(
    blade: Any,
    speed_ratios: Any = None,
    *,
    flap: int = 3,
    lag: int = 2,
    torsion: int = 2,
    basis: int = 8,
    per_rev_lines: int = 8,
    data: dict[str, np.ndarray] | None = None,
    figure: Any = None,
) -> Any:
    """Fan (Campbell) diagram: rotating frequencies against rotor speed, with per-rev lines.

    Frequencies and rotor speed are both in units of the blade's nominal rotor speed Omega,
    so the n-per-rev lines are ``omega = n Omega_r`` and the nominal operating point is at
    speed ratio 1 (dashed vertical line).

    Parameters
    ----------
    blade
        A :class:`rotorlab.blade.base.Blade`.
    speed_ratios
        Rotor speeds / Omega (default 0 to 1.2 in 25 steps).
    flap, lag, torsion, basis
        Modes per family and Galerkin basis size.
    per_rev_lines
        Number of n-per-rev lines drawn (n = 1 .. per_rev_lines).
    data
        Precomputed :func:`rotorlab.blade.modes.fan_diagram` output (skips the solve).
    figure
        An existing matplotlib Figure to draw into.

    Returns
    -------
    matplotlib.figure.Figure
    """
    if data is None:
        speeds = np.linspace(0.0, 1.2, 25) if speed_ratios is None else speed_ratios
        data = fan_diagram(blade, speeds, flap=flap, lag=lag, torsion=torsion, basis=basis)
    s = data["speed_ratio"]
    fig = figure if figure is not None else _figure(figsize=(6.4, 5.2))
    ax = fig.add_subplot(1, 1, 1)
    top = max(float(np.max(data[f])) for f in FAMILIES if data[f].size) * 1.08
    for n in range(1, per_rev_lines + 1):
        ax.plot(s, n * s, color="0.75", lw=0.7, ls="-", zorder=1)
        # label each n/rev line inside the plot: where it leaves through the top, or at
        # 72 % of the speed range, clear of the mode labels beyond the right edge and of
        # the nominal-speed line
        x_end = min(0.72 * float(s[-1]), 0.95 * top / n)
        ax.annotate(
            f"{n}/rev",
            (x_end, n * x_end),
            fontsize="x-small",
            color="0.4",
            ha="right",
            va="bottom",
            bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
            zorder=2,
        )
    labels = []
    for fam in FAMILIES:
        freqs = data[fam]
        for i in range(freqs.shape[1]):
            ax.plot(s, freqs[:, i], color=_COLOURS[fam], ls=_STYLES[fam], lw=1.6, zorder=3)
            labels.append((float(freqs[-1, i]), f"{i + 1}{_LETTER[fam]}", _COLOURS[fam]))
    labels.sort()
    heights = _spread([y for y, _, _ in labels], 0.035 * top)
    for (y, text, colour), y_text in zip(labels, heights, strict=True):
        ax.annotate(
            text,
            (s[-1], y),
            xytext=(s[-1] * 1.01, y_text),
            textcoords="data",
            color=colour,
            fontsize="small",
            va="center",
        )
    ax.axvline(1.0, color="k", ls="--", lw=0.8)
    ax.set_xlim(float(s[0]), float(s[-1]) * 1.08)
    ax.set_ylim(0.0, top)
    ax.set_xlabel(r"rotor speed $\Omega_r/\Omega$")
    ax.set_ylabel(r"rotating frequency $\omega/\Omega$")
    ax.set_title("Fan diagram (F flap, L lag, T torsion; dashed: nominal speed)")
    fig.tight_layout()
    return fig
