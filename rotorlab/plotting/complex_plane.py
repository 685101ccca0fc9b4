"""Floquet exponents on the complex plane (real part against frequency), one colour per
mode, one marker per k; a sweep draws each mode's path (a root locus).  matplotlib is
imported inside the function."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from rotorlab.plotting._style import OKABE_ITO, group_style, k_style, suptitle, symbol

__all__ = ["exponent_table", "plot_complex_plane"]


def exponent_table(data: Any) -> Any:
    """A tidy table (``k``, ``mode``, ``real``, ``imag`` and any parameter columns) of
    ``data``: a :class:`rotorlab.results.Results`, a pandas DataFrame with those columns,
    an :class:`~rotorlab.analysis.AnalysisResult`, a :class:`~rotorlab.analysis.StabilitySweep`
    or a :class:`~rotorlab.models.StabilityResult` (every exponent, both members of a pair)."""
    import pandas as pd  # start-up: pandas

    if hasattr(data, "table") and hasattr(data, "kind"):
        if data.kind != "stability":
            raise ValueError(f"a {data.kind} table has no Floquet exponents")
        t = data.table
        return t[t["error"].isna()]
    if isinstance(data, pd.DataFrame):
        return data
    if hasattr(data, "rows"):
        return pd.DataFrame(data.rows())
    if hasattr(data, "exponents") and hasattr(data, "k"):
        return pd.DataFrame([e.to_dict() for e in data.exponents])
    raise TypeError(f"cannot draw Floquet exponents of {type(data).__name__}")


def plot_complex_plane(
    data: Any,
    *,
    k: Sequence[int] | None = None,
    modes: Sequence[str] | None = None,
    parameter: str | None = None,
    title: str | None = None,
) -> Any:
    """Floquet exponents zeta + i omega on the complex plane.

    Parameters
    ----------
    data
        See :func:`exponent_table`.
    k : sequence of int, optional
        Quasilinearization indices to draw (default all).
    modes : sequence of str, optional
        Modes to draw (default all, in the table's order).
    parameter : str, optional
        The sweep parameter along which each mode's exponents are joined (default the
        first column that is not an exponent column, if any); its first and last values
        are annotated.

    Returns
    -------
    matplotlib.figure.Figure
        x: real part zeta (1/rev, < 0 stable), y: frequency omega (per rev).
    """
    import matplotlib.pyplot as plt  # start-up: matplotlib

    t = exponent_table(data)
    if t.empty:
        raise ValueError("no exponent to draw")
    # a rotor's rows (RotorAnalysisResult) also carry "whirl" and "method"
    known = {"k", "mode", "real", "imag", "damping_ratio", "energy_fraction", "error", "index",
             "unstable", "member", "label", "whirl", "method"}  # fmt: skip
    # sweep parameters are numbers: any other column a table carries (a label, a method
    # name, a flag) neither joins nor groups the exponents
    numeric = [c for c in t.columns if c not in known and _is_number_column(t[c])]
    if parameter is None:
        parameter = next(iter(numeric), None)
    joined = parameter is not None and parameter in t.columns
    others = [c for c in numeric if c != parameter]
    ks = sorted(int(x) for x in t["k"].dropna().unique()) if k is None else sorted(k)
    all_modes = list(dict.fromkeys(t["mode"]))
    modes = all_modes if modes is None else list(modes)
    groups = list(t.groupby(others, sort=True)) if others else [((), t)]
    fig, ax = plt.subplots(figsize=(7.2, 5.4), layout="constrained")
    starts = []
    for mi, mode in enumerate(modes):
        colour = OKABE_ITO[mi % len(OKABE_ITO)]
        for gi, (_, rows) in enumerate(groups):
            for ki, kk in enumerate(ks):
                sel = rows[(rows["mode"] == mode) & (rows["k"] == kk)]
                if sel.empty:
                    continue
                if joined:
                    sel = sel.sort_values(parameter, kind="stable")
                style = {**k_style(kk), **group_style(gi), "color": colour}
                if not joined:
                    style["ls"] = "none"
                ax.plot(sel["real"], sel["imag"], ms=4, lw=0.9, **style)
                if joined and len(sel) > 1 and gi == 0 and ki == 0:
                    starts.append((float(sel["real"].iloc[0]), float(sel["imag"].iloc[0])))
    if starts:  # the first value of the parameter: a ring around each mode's first point
        xs, ys = zip(*starts, strict=True)
        ax.scatter(xs, ys, s=70, facecolors="none", edgecolors="0.25", linewidths=0.8,
                   zorder=3)  # fmt: skip
    _real_axis(ax, t[t["mode"].isin(modes)], modes)
    handles, labels = _legend_entries(modes, ks, groups, others, t[parameter] if starts else None)
    fig.legend(handles, labels, loc="outside lower center", ncol=min(len(labels), 5),
               fontsize=8, frameon=False)  # fmt: skip
    suptitle(fig, title)
    return fig


def _real_axis(ax: Any, drawn: Any, modes: list[str]) -> None:
    """The real axis (linear, or symmetric-log when lightly damped modes sit next to well
    damped ones: :func:`_linear_threshold`), its zero line, the labels and the grid."""
    ax.axvline(0.0, color="0.5", lw=0.7)
    xlabel = r"real part $\zeta$ (1/rev; < 0 stable)"
    light = _linear_threshold(drawn, modes)
    if light is not None:
        ax.set_xscale("symlog", linthresh=light, linscale=1.5)
        real = drawn["real"].to_numpy(float)
        lo, hi = float(np.nanmin(real)), float(np.nanmax(real))
        ax.set_xlim(min(1.6 * lo, -light), max(1.6 * hi, light))  # a margin of the log part
        xlabel += f"; symmetric log scale, linear within $\\pm${light:g}"
    ax.set(xlabel=xlabel, ylabel=r"frequency $\omega$ (per rev)")
    ax.grid(alpha=0.3)


def _legend_entries(
    modes: list[str], ks: list[int], groups: list, others: list[str], ring: Any
) -> tuple[list, list[str]]:
    """Proxy handles and labels of the complex plane's legend: a colour per mode, a marker
    per k (when several), a line style per value of the other parameters (when several),
    and the ring of the first value of the joining parameter (``ring``: its column, None
    when nothing is ringed)."""
    from matplotlib.lines import Line2D  # start-up: matplotlib

    handles = [Line2D([], [], color=OKABE_ITO[i % len(OKABE_ITO)], lw=2) for i in range(len(modes))]
    labels = list(modes)
    if len(ks) > 1:
        handles += [Line2D([], [], ls="none", ms=4, **{**k_style(kk), "color": "0.25"})
                    for kk in ks]  # fmt: skip
        labels += [f"k = {kk}" for kk in ks]
    if len(groups) > 1:
        handles += [Line2D([], [], color="0.35", **group_style(i)) for i in range(len(groups))]
        labels += [
            ", ".join(
                f"{symbol(p)} = {v:g}" for p, v in zip(others, np.atleast_1d(key), strict=True)
            )  # fmt: skip
            for key, _ in groups
        ]
    if ring is not None:
        handles.append(Line2D([], [], ls="none", marker="o", ms=8, mfc="none", color="0.25"))
        labels.append(f"{symbol(ring.name)} = {ring.min():g} (curves run to {ring.max():g})")
    return handles, labels


def _is_number_column(col: Any) -> bool:
    from pandas.api.types import is_bool_dtype, is_numeric_dtype  # start-up: pandas

    return is_numeric_dtype(col) and not is_bool_dtype(col)


def _linear_threshold(t: Any, modes: list[str]) -> float | None:
    """The linear range of a symmetric-log real axis when some modes are lightly damped
    next to well damped ones (all of a mode's |zeta| below a tenth of the largest): the
    power of ten just below the light modes' largest |zeta|, so that they spread over the
    linear middle of the axis and its first decade instead of being squashed at zeta = 0;
    None when a linear axis shows every mode."""
    span = float(np.nanmax(np.abs(t["real"].to_numpy(float)))) if len(t) else 0.0
    if not span > 0.0:
        return None
    reach = [float(np.nanmax(np.abs(t[t["mode"] == m]["real"].to_numpy(float))))
             for m in modes if (t["mode"] == m).any()]  # fmt: skip
    light = [r for r in reach if 0.0 < r < 0.1 * span]
    if not light:
        return None
    return float(10.0 ** math.floor(math.log10(max(light))))
