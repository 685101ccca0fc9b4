"""The stability panel figures are laid out once, with fixed margins
(``rotorlab.plotting._style.place_panels``) instead of matplotlib's constrained layout
(issue 15: the figure of ``rotorlab sweep``).  What the constrained layout guaranteed is
checked on the drawn figure: every panel with its tick labels, axis labels and title, the
legend and the figure title lie inside the figure and overlap nothing else.

The tables are synthetic (the layout is under test, not the values): magnitudes from 1e-1
down to 1e-6 (tick labels of several widths, and matplotlib's offset text above a panel),
one panel up to six, with and without a second swept parameter (legend rows) and a long
figure title (wrapped to two lines).
"""

from __future__ import annotations

import itertools

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from rotorlab.plotting.tables import plot_stability_table  # noqa: E402
from rotorlab.results import Results  # noqa: E402

MODES = ("flap 1", "flap 2", "lag 1", "lag 2", "torsion 1", "torsion 2")


def _results(n_modes: int, second: bool) -> Results:
    mus = np.linspace(0.0, 0.4, 9)
    cws = (0.005, 0.006, 0.007) if second else (None,)
    rows = []
    for (i, mode), k, cw, mu in itertools.product(enumerate(MODES[:n_modes]), (0, 1, 2), cws, mus):
        scale = 10.0 ** -(i + 1)
        real = -scale * (1.0 + 3.0 * mu**2 + 0.1 * k) + (scale * 1e-3 if cw else 0.0)
        row = {"mu": mu, "k": k, "mode": mode, "real": real, "imag": 1.0 + i + 0.01 * mu}
        row["damping_ratio"] = -real / abs(complex(real, row["imag"]))
        if cw is not None:
            row["C_W"] = cw
        row["error"] = np.nan
        rows.append(row)
    parameters = ["mu", "C_W"] if second else ["mu"]
    table = pd.DataFrame(rows)
    return Results(kind="stability", parameters=parameters, table=table, provenance={})


def _overlap(a, b) -> bool:
    return a.x0 < b.x1 and b.x0 < a.x1 and a.y0 < b.y1 and b.y0 < a.y1


@pytest.mark.parametrize(
    ("n_modes", "second", "title"),
    [
        (6, False, "soft-inplane: stability sweep"),
        (6, True, "a long title " * 12),
        (3, True, None),
        (1, False, "lag 1"),
    ],
)
@pytest.mark.parametrize("part", ["real", "damping_ratio"])
def test_panels_labels_legend_and_title_fit_without_overlap(n_modes, second, title, part):
    res = _results(n_modes, second)
    fig = plot_stability_table(res, part=part, title=title)
    try:
        assert fig.get_layout_engine() is None  # one draw, no layout passes
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        page = fig.bbox
        boxes = [ax.get_tightbbox(renderer) for ax in fig.axes if ax.get_visible()]
        assert len(boxes) == n_modes
        extra = [leg.get_window_extent(renderer) for leg in fig.legends]
        if title:
            extra.append(fig._suptitle.get_window_extent(renderer))
        assert len(fig.legends) == 1  # k = 0, 1, 2 (and the values of C_W)
        for box in boxes + extra:
            assert page.x0 <= box.x0 and box.x1 <= page.x1, (box, page)
            assert page.y0 <= box.y0 and box.y1 <= page.y1, (box, page)
        for a, b in itertools.combinations(boxes + extra, 2):
            assert not _overlap(a, b), (a, b)
        for ax in fig.axes:  # within a panel: the power of ten above it and its title
            offset = ax.yaxis.get_offset_text()
            if offset.get_text():
                box = offset.get_window_extent(renderer)
                assert not _overlap(box, ax.title.get_window_extent(renderer)), ax.title
                assert box.x1 - box.x0 > 0
    finally:
        plt.close(fig)


def test_a_layout_engines_figure_keeps_its_title_clear_of_the_axes():
    """The figures still drawn with the constrained layout (the complex plane here) get
    their title placed by it, above the axes."""
    res = _results(3, True)
    fig = res.plot("complex", title="soft-inplane: complex plane")
    try:
        assert fig.get_layout_engine() is not None
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        title = fig._suptitle.get_window_extent(renderer)
        for ax in fig.axes:
            assert not _overlap(title, ax.get_tightbbox(renderer))
        assert title.y1 <= fig.bbox.y1
    finally:
        plt.close(fig)
