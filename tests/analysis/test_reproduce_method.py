"""rotorlab reproduce computes every figure with the paper's method (seed paper section
4.1: the transition-matrix method, 252 steps per period, a 126-step Runge-Kutta-Gill
response), whatever rotorlab's defaults (chosen by accuracy per cost, issue 15)."""

from __future__ import annotations

import pytest

from rotorlab import reproduce


@pytest.mark.parametrize(
    ("case", "procedure", "options"),
    [
        ("soft-inplane", "propulsive", {}),
        ("stiff-inplane", "moment", dict(reproduce.MOMENT)),
        ("soft-inplane", "propulsive", {"model": "flap-lag"}),
    ],
)
def test_the_figures_use_the_papers_method(case, procedure, options):
    s = reproduce.paper_analysis(case, procedure, **options).settings
    assert s.solver.name == "transition-matrix"
    assert (s.solver.steps, s.solver.response_steps) == (252, 126)
    assert s.samples == 64
    assert s.k == (0, 1, 2)
