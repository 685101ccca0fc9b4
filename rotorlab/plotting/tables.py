"""Figures of a results table (:mod:`rotorlab.results`, ``rotorlab plot DIR``): stability
curves, frequencies and damping ratios against the swept parameter, the complex plane,
the response against azimuth, trim curves and rotating frequencies.  One function per
kind; matplotlib is imported inside the functions."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from rotorlab.errors import InputError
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
    symbol,
)
from rotorlab.plotting.complex_plane import plot_complex_plane
from rotorlab.plotting.response import _family_axes, _finish_family_axes
from rotorlab.plotting.stability import PARAMETER_LABELS

__all__ = [
    "FIGURES",
    "plot_modes_table",
    "plot_response_table",
    "plot_results",
    "plot_stability_table",
    "plot_trim_table",
]

_LABELS = {
    **PARAMETER_LABELS,
    "lag_frequency": r"first lag frequency $\omega_{L1}$ (per rev)",
    "flap_frequency": r"first flap frequency $\omega_{F1}$ (per rev)",
    "torsion_frequency": r"first torsion frequency $\omega_{T1}$ (per rev)",
    "damping_lag": r"lag structural damping $\eta_{L1}$ (fraction of critical)",
    "damping_flap": r"flap structural damping $\eta_{F1}$ (fraction of critical)",
    "damping_torsion": r"torsion structural damping $\eta_{T1}$ (fraction of critical)",
    "theta_0": r"collective $\theta_0$ (rad)",
    "alpha_R": r"rotor angle $\alpha_R$ (rad)",
    "cd0": r"profile drag $c_{d0}$",
    "coupling": r"elastic coupling $R_C$",
    "semichord": r"semichord $b/R$",
    "chord": r"chord $c/R$",
}


def _suptitle(fig: Any, title: str | None) -> None:
    suptitle(fig, title)


def _xlabel(parameter: str) -> str:
    return _LABELS.get(parameter, parameter)


def _split(res: Any) -> tuple[Any, list[str]]:
    """(the rows that succeeded, the swept parameters)."""
    t = res.table
    ok = t[t["error"].isna()]
    if ok.empty:
        raise InputError("every point of these results failed: nothing to draw")
    return ok, list(res.parameters)


def _groups(ok: Any, x: str, params: list[str]) -> list[tuple[str, Any]]:
    """(label, rows) per combination of the parameters other than ``x``."""
    others = [p for p in params if p != x]
    if not others:
        return [("", ok)]
    out = []
    for key, rows in ok.groupby(others, sort=True):
        key = key if isinstance(key, tuple) else (key,)
        text = ", ".join(f"{symbol(p)} = {v:g}" for p, v in zip(others, key, strict=True))
        out.append((text, rows))
    return out


def plot_stability_table(
    res: Any,
    *,
    part: str = "real",
    x: str | None = None,
    k: Sequence[int] | None = None,
    modes: Sequence[str] | None = None,
    title: str | None = None,
) -> Any:
    """One panel per mode: ``part`` (``"real"``, ``"imag"`` or ``"damping_ratio"``) of its
    least damped exponent against the parameter ``x`` (default the first swept one), one
    line per k (and per value of the other swept parameters); the paper's stability plots.
    """
    import matplotlib.pyplot as plt  # start-up: matplotlib

    ok, params = _split(res)
    x = x or params[0]
    if x not in params:
        raise InputError(f"x must be one of the swept parameters {params}, got {x!r}")
    ks = sorted(int(v) for v in ok["k"].dropna().unique()) if k is None else sorted(k)
    modes = list(dict.fromkeys(ok["mode"])) if modes is None else list(modes)
    fig, axes = panel_grid(plt, len(modes))
    groups = _groups(ok, x, params)
    for ax, mode in zip(axes.ravel(), modes, strict=False):
        for gi, (_, rows) in enumerate(groups):
            for kk in ks:
                sel = rows[(rows["mode"] == mode) & (rows["k"] == kk)].sort_values(x)
                if sel.empty:
                    continue
                ax.plot(sel[x], sel[part], ms=3.5, lw=1.1, **k_style(kk), **group_style(gi))
        if part == "real":
            ax.axhline(0.0, color="0.5", lw=0.7)
        label_panel(ax, mode, _xlabel(x), YLABELS[part])
        ax.grid(alpha=0.3)
    for ax in axes.ravel()[len(modes) :]:
        ax.set_visible(False)
    rows = legend_below(fig, ks, [g for g, _ in groups if g])
    place_panels(fig, axes, rows, suptitle(fig, title))
    return fig


def plot_trim_table(res: Any, *, x: str | None = None, title: str | None = None) -> Any:
    """Trim controls, inflow and coning against the swept parameter (the paper's Figs. 4-5
    from a table)."""
    import matplotlib.pyplot as plt  # start-up: matplotlib

    ok, params = _split(res)
    x = x or params[0]
    deg = 180.0 / math.pi
    panels = (
        ("theta_0", r"$\theta_0$ (deg)", deg),
        ("theta_1c", r"$\theta_{1c}$ (deg)", deg),
        ("theta_1s", r"$\theta_{1s}$ (deg)", deg),
        ("alpha_R", r"$\alpha_R$ (deg, forward tilt)", deg),
        ("lambda_0", r"inflow $\lambda_0$", 1.0),
        ("beta_0", r"coning $\beta_0$ (tip $w/R$)", 1.0),
    )
    fig, axes = plt.subplots(3, 2, figsize=(9.5, 8.0), layout="constrained", sharex=True)
    for ax, (col, label, scale) in zip(axes.ravel(), panels, strict=True):
        for gi, (glabel, rows) in enumerate(_groups(ok, x, params)):
            rows = rows.sort_values(x)
            ax.plot(
                rows[x],
                rows[col].astype(float) * scale,
                marker=MARKERS[gi % len(MARKERS)],
                ms=3.5,
                color=OKABE_ITO[gi % len(OKABE_ITO)],
                label=glabel or None,
            )
        ax.set(ylabel=label)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set(xlabel=_xlabel(x))
    if len(params) > 1:
        axes[0, 0].legend(fontsize=7)
    _suptitle(fig, title)
    return fig


def plot_modes_table(res: Any, *, x: str | None = None, title: str | None = None) -> Any:
    """Rotating uncoupled frequencies (per rev) of every mode against the swept parameter,
    with the integer per-rev lines (a fan diagram over the parameter)."""
    import matplotlib.pyplot as plt  # start-up: matplotlib

    ok, params = _split(res)
    x = x or params[0]
    fig, ax = plt.subplots(figsize=(6.8, 4.6), layout="constrained")
    styles = {"flap": "-", "lag": "--", "torsion": ":"}
    top = float(np.nanmax(ok["frequency"].astype(float)))
    for n in range(1, int(math.ceil(top)) + 1):
        ax.axhline(n, color="0.8", lw=0.6)
    for mi, mode in enumerate(dict.fromkeys(ok["mode"])):
        for gi, (glabel, rows) in enumerate(_groups(ok, x, params)):
            sel = rows[rows["mode"] == mode].sort_values(x)
            fam = str(sel["family"].iloc[0]) if len(sel) else "flap"
            ax.plot(
                sel[x],
                sel["frequency"],
                ls=styles.get(fam, "-"),
                marker=MARKERS[gi % len(MARKERS)],
                ms=3,
                color=OKABE_ITO[mi % len(OKABE_ITO)],
                label=", ".join(s for s in (mode, glabel) if s),
            )
    ax.set(xlabel=_xlabel(x), ylabel=r"rotating frequency (per rev)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    _suptitle(fig, title)
    return fig


def plot_response_table(
    res: Any, *, states: Sequence[str] | None = None, n_psi: int = 181, title: str | None = None
) -> Any:
    """The converged response against azimuth, rebuilt from the table's harmonics: one
    panel per family (the modal coordinates, i.e. tip displacements / R and tip twist),
    one line per point."""
    ok, params = _split(res)
    coords = [s for s in dict.fromkeys(ok["state"]) if not str(s).endswith(" rate")]
    states = coords if states is None else list(states)
    families, fig, axes = _family_axes(states, 6.8, 2.5)
    psi = np.linspace(0.0, 2.0 * np.pi, n_psi)
    points = ok.groupby(params, sort=True) if params else [((), ok)]
    for pi, (key, rows) in enumerate(points):
        key = key if isinstance(key, tuple) else (key,)
        plabel = ", ".join(f"{p} = {v:g}" for p, v in zip(params, key, strict=True))
        for ax, fam in zip(axes[:, 0], families, strict=True):
            for si, s in enumerate(x for x in states if x.startswith(fam)):
                h = rows[rows["state"] == s]
                y = np.zeros_like(psi)
                for _, r in h.iterrows():
                    n = int(r["harmonic"])
                    y += float(r["cos"]) * np.cos(n * psi) + float(r["sin"]) * np.sin(n * psi)
                ax.plot(
                    np.degrees(psi),
                    y,
                    color=OKABE_ITO[pi % len(OKABE_ITO)],
                    ls=("-", "--", ":", "-.")[si % 4],
                    label=f"{s}, {plabel}",
                )
    return _finish_family_axes(fig, axes, families, 6, title)


def _complex(res: Any, **kw: Any) -> Any:
    return plot_complex_plane(res, parameter=res.parameters[0], **kw)


#: results kind -> figure kind -> function (the first is the default)
FIGURES: dict[str, dict[str, Any]] = {
    "stability": {
        "stability": plot_stability_table,
        "frequency": lambda r, **kw: plot_stability_table(r, part="imag", **kw),
        "damping": lambda r, **kw: plot_stability_table(r, part="damping_ratio", **kw),
        "complex": _complex,
    },
    "response": {"response": plot_response_table},
    "trim": {"trim": plot_trim_table},
    "modes": {"modes": plot_modes_table},
}


def plot_results(res: Any, kind: str | None = None, **kwargs: Any) -> Any:
    """The figure ``kind`` of a :class:`rotorlab.results.Results` (default: the first of
    :data:`FIGURES` for its table: real parts for stability)."""
    figures = FIGURES[res.kind]
    kind = kind or next(iter(figures))
    if kind not in figures:
        raise InputError(
            f"--kind {kind!r} does not apply to {res.kind} results; choose "
            f"{' or '.join(map(repr, figures))}",
            parameter="kind",
        )
    return figures[kind](res, **kwargs)
