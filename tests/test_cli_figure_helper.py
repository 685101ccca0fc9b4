"""``rotorlab sweep``'s figure helper (``rotorlab.cli._figure.FigureProcess``, issue 15):
a forked child that imports matplotlib while the command computes and then draws the
figure.  It must draw exactly the figure the command's own process draws (the same PNG,
byte for byte), and anything wrong with it must leave the drawing to the command."""

from __future__ import annotations

import os
import signal
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from rotorlab.cli._figure import FigureProcess  # noqa: E402
from rotorlab.plotting import save_figure  # noqa: E402
from tests.plotting.test_panel_layout import _results  # noqa: E402

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="fork: Linux")

TITLE = "soft-inplane: stability sweep"


def _drawn_by_the_helper(res, tmp_path) -> bytes:
    """The PNG the helper draws of ``res`` (it must say it saved it)."""
    helper = FigureProcess.start()
    try:
        helper.request(res, "stability", TITLE, tmp_path / "helper.png", dpi=120)
        assert helper.draw()
    finally:
        helper.close()
    return (tmp_path / "helper.png").read_bytes()


def _drawn_here(res, tmp_path) -> bytes:
    fig = res.plot("stability", title=TITLE)
    save_figure(fig, tmp_path / "here.png", dpi=120)
    plt.close(fig)
    return (tmp_path / "here.png").read_bytes()


def test_the_helper_draws_the_figure_this_process_draws(tmp_path):
    res = _results(2, True)
    assert _drawn_by_the_helper(res, tmp_path) == _drawn_here(res, tmp_path)


def test_the_helper_draws_a_sweeps_figure_from_its_records(tmp_path):
    """A sweep's results have no DataFrame (the command's process imports no pandas): the
    helper builds the table from the records and draws the figure drawn here."""
    from rotorlab.runner import run_sweep

    res = run_sweep("soft-inplane", {"mu": [0.0, 0.1, 0.2]}, workers=1, progress=False)
    assert not res.has_table
    png = _drawn_by_the_helper(res, tmp_path)
    assert not res.has_table  # the records were sent, not a table
    assert png == _drawn_here(res, tmp_path)


def test_a_dead_or_failing_helper_leaves_the_figure_to_the_command(tmp_path):
    res = _results(2, False)
    helper = FigureProcess.start()
    os.kill(helper.pid, signal.SIGKILL)
    helper.request(res, "stability", TITLE, tmp_path / "a.png", dpi=120)
    assert not helper.draw()
    helper.close()
    assert not (tmp_path / "a.png").exists()
    helper = FigureProcess.start()  # a figure it cannot draw (no such kind): "failed"
    helper.request(res, "no-such-figure", TITLE, tmp_path / "b.png", dpi=120)
    assert not helper.draw()
    helper.close()
    assert not (tmp_path / "b.png").exists()


def test_a_helper_given_nothing_to_draw_is_ended():
    helper = FigureProcess.start()
    helper.close()  # SIGTERM and reaped: no child left behind
    with pytest.raises(ChildProcessError):
        os.waitpid(helper.pid, os.WNOHANG)
