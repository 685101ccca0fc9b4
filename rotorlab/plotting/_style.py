"""One style for every stability figure (the API's ``StabilitySweep.plot`` and the
``rotorlab plot`` / ``rotorlab sweep`` table figures draw alike).

* Colour and marker mean k (the quasilinearization index, by value), in every panel and
  figure: Okabe & Ito's colour-blind-safe palette.
* Line style means the value of a second swept parameter (or, for several API sweeps,
  the sweep): solid, dashed, dotted, dash-dot, then the same with open markers.
* One legend below the panels, built from proxy handles (not drawn in any panel): first
  the k entries, then the line-style entries, in short symbols (``\\omega_{L1} = 0.65``),
  so that it fits the figure's width instead of being clipped at both ends.

matplotlib is imported inside the functions.
"""

from __future__ import annotations

import textwrap
from typing import Any

#: Okabe & Ito's colour-blind-safe palette (Color Universal Design, 2008).
OKABE_ITO = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442")
MARKERS = ("o", "s", "^", "D", "v", "x")
LINESTYLES = ("-", "--", ":", "-.")

#: the swept parameters as short symbols (legends); the axis labels are in
#: :data:`rotorlab.plotting.tables._LABELS`
SYMBOLS = {
    "mu": r"$\mu$",
    "C_W": r"$C_W$",
    "lock_number": r"$\gamma$",
    "theta_0": r"$\theta_0$",
    "alpha_R": r"$\alpha_R$",
    "lag_frequency": r"$\omega_{L1}$",
    "flap_frequency": r"$\omega_{F1}$",
    "torsion_frequency": r"$\omega_{T1}$",
    "damping_lag": r"$\eta_{L1}$",
    "damping_flap": r"$\eta_{F1}$",
    "damping_torsion": r"$\eta_{T1}$",
    "cd0": r"$c_{d0}$",
    "coupling": r"$R_C$",
    "semichord": r"$b/R$",
    "chord": r"$c/R$",
}

#: axis labels in plain Unicode (no mathtext: its parser costs about 0.1 s on a figure's
#: first draw, a tenth of the main job's figure)
YLABELS = {
    "real": "\u03b6 (1/rev; < 0 stable)",
    "imag": "\u03c9 (per rev)",
    "damping_ratio": "damping ratio \u2212\u03b6/|\u03bb|",
}


def symbol(parameter: str) -> str:
    """The short symbol of a swept parameter (its name when it has none)."""
    return SYMBOLS.get(parameter, parameter)


def k_style(k: int) -> dict[str, Any]:
    """Colour and marker of the quasilinearization index ``k`` (by its value, so that k = 2
    has one colour in every figure, whichever other k are drawn)."""
    return {"color": OKABE_ITO[k % len(OKABE_ITO)], "marker": MARKERS[k % len(MARKERS)]}


def group_style(gi: int) -> dict[str, Any]:
    """Line style of the ``gi``-th value of the second parameter (or sweep); from the
    fifth on, the styles repeat with open markers."""
    style: dict[str, Any] = {"ls": LINESTYLES[gi % len(LINESTYLES)]}
    if gi >= len(LINESTYLES):
        style["mfc"] = "none"
    return style


def legend_below(fig: Any, ks: list[int], group_labels: list[str]) -> int:
    """One legend below the panels: the k entries (colour and marker), then the group
    entries (line style, in grey); nothing when there is a single entry in all.  Returns
    its number of rows (0: no legend), for :func:`place_panels`."""
    from matplotlib.lines import Line2D  # start-up: matplotlib

    k_labels = [f"k = {k}" for k in ks]
    handles = [Line2D([], [], ms=4, lw=1.2, **k_style(k)) for k in ks]
    handles += [
        Line2D([], [], color="0.35", lw=1.2, **group_style(i)) for i in range(len(group_labels))
    ]
    labels = [*k_labels, *group_labels]
    if len(labels) < 2:
        return 0
    width = fig.get_figwidth()
    per_row = max(1, min(len(labels), int(width / 1.45)))
    fig.legend(handles, labels, loc="lower center", ncol=per_row, fontsize=8,
               frameon=False, handlelength=2.6, borderaxespad=0.3)  # fmt: skip
    return -(-len(labels) // per_row)


def panel_grid(plt: Any, n_panels: int) -> tuple[Any, Any]:
    """The figure and axes (2 columns, squeezed off) of ``n_panels`` stability panels: 5.2 x
    2.9 in per panel, a lone panel 6.4 x 4.0 in (a journal column at 110 dpi: 704 x 440 px;
    the paper figures were 572 x 319).  No layout engine: :func:`place_panels` gives the
    fixed margins once the legend and title are known."""
    ncol = min(2, n_panels)
    nrow = -(-n_panels // ncol)
    size = (6.4, 4.0) if n_panels == 1 else (5.2 * ncol, 2.9 * nrow)
    return plt.subplots(nrow, ncol, figsize=size, squeeze=False)


#: the panel figures' fixed margins (inches): matplotlib's constrained layout of the main
#: job's figure (y tick labels of up to 7 characters, one line of axis label, a panel
#: title) rounded up.  A fixed layout draws the figure once; the constrained layout
#: measured every tick label in extra passes, 60 % of the figure's cost (issue 15).
MARGINS = {
    "left": 0.92,  # y tick labels and the y label
    "right": 0.15,
    "wspace": 0.95,  # the next column's y tick labels and y label
    "top": 0.36,  # a panel title
    "hspace": 0.8,  # x tick labels, x label, the next row's panel title
    "bottom": 0.62,  # x tick labels and x label
    "title_line": 0.27,  # per line of the figure title
    "legend_row": 0.24,  # per row of the legend below the panels
}


def label_panel(ax: Any, title: str, xlabel: str, ylabel: str) -> None:
    """A panel's title, axis labels and ticks, kept inside the fixed :data:`MARGINS`: at
    most about five ticks per axis (each tick is five artists, the largest part of a
    panel's drawing); y tick labels of at most 7 characters (below 1e-3 the values are
    written in units of a power of ten shown above the axis); the title at a fixed height
    (y = 1: just above the frame, where matplotlib's automatic placement puts it when no
    tick label is on top), which spares the measurement of every tick label at each
    draw."""
    from matplotlib.ticker import MaxNLocator  # start-up: matplotlib

    ax.set_title(title, y=1.0)
    ax.set(xlabel=xlabel, ylabel=ylabel)
    ax.xaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]))
    ax.yaxis.set_major_locator(MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]))
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))


def place_panels(fig: Any, axes: Any, legend_rows: int = 0, title_lines: int = 0) -> None:
    """Position the grid of ``axes`` with the fixed :data:`MARGINS` (inches, whatever the
    figure's size), leaving room for ``legend_rows`` of legend below and ``title_lines`` of
    figure title above."""
    m = MARGINS
    nrow, ncol = axes.shape
    width, height = fig.get_size_inches()
    top = m["top"] + m["title_line"] * title_lines
    bottom = m["bottom"] + m["legend_row"] * legend_rows
    panel_w = (width - m["left"] - m["right"] - (ncol - 1) * m["wspace"]) / ncol
    panel_h = (height - top - bottom - (nrow - 1) * m["hspace"]) / nrow
    fig.subplots_adjust(
        left=m["left"] / width,
        right=1.0 - m["right"] / width,
        bottom=bottom / height,
        top=1.0 - top / height,
        wspace=m["wspace"] / panel_w,
        hspace=m["hspace"] / panel_h,
    )


def suptitle(fig: Any, title: str | None) -> int:
    """The figure's title, wrapped to its width (a long title was clipped at both ends);
    returns its number of lines."""
    if not title:
        return 0
    chars = max(20, int(fig.get_figwidth() * 9.5))  # ~9.5 characters per inch at 12 pt
    text = textwrap.fill(title, width=chars)
    if fig.get_layout_engine() is None:  # the fixed layout (place_panels): at the top edge
        fig.suptitle(text, y=1.0 - 0.08 / fig.get_figheight(), va="top")
    else:  # a layout engine places it (and makes room only for a title it places)
        fig.suptitle(text)
    return text.count("\n") + 1
