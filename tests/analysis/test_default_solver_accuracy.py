"""The default analysis settings against a tight general integrator (issue 15: defaults
chosen by accuracy per cost, the accuracy each default gives stated and enforced).

Reference: the ``scipy-ivp`` solver plugin (``scipy.integrate.solve_ivp``, DOP853, rtol
1e-12, atol 1e-14) with 256 Fourier samples: a different method for the periodic response
and the monodromy matrix than either built-in setting compared here.  The point is the
paper's worst case for the defaults (stiff in-plane, propulsive trim, mu = 0.4; measured
over the paper's points in ``benchmarks/README.md``, "The sweep, item 1").  Claimed in
``docs/periodic_solvers.md`` and ``docs/validation/periodic.md``: the defaults (magnus4,
64 steps, 126-step RK-Gill response, 32 samples) give every k = 0, 1, 2 exponent within
3.7e-6 of the reference; the paper's method (transition matrix 252 steps, 126-step
response, 64 samples) within 1.8e-4.
"""

from __future__ import annotations

import numpy as np
import pytest

from rotorlab.analysis import Analysis
from rotorlab.cases import get_case

PAPER_METHOD = {
    "solver": "transition-matrix",
    "solver_options": {"steps": 252, "response_steps": 126},
    "samples": 64,
}


def _exponents(result) -> dict[int, np.ndarray]:
    return {
        k: np.array([complex(e.real, e.imag) for e in st.exponents])
        for k, st in result.stability.items()
    }


def _largest_error(result, reference) -> float:
    """Largest distance of an exponent from the nearest reference exponent, k = 0, 1, 2."""
    got, ref = _exponents(result), _exponents(reference)
    return max(float(np.min(np.abs(ref[k] - z))) for k in ref for z in got[k])


@pytest.mark.slow
def test_the_defaults_are_within_their_stated_accuracy_of_a_tight_integrator():
    case = get_case("stiff-inplane")
    run = {"mu": 0.4}
    reference = Analysis(
        case,
        k=(0, 1, 2),
        solver="scipy-ivp",
        solver_options={"rtol": 1e-12, "atol": 1e-14},
        samples=256,
    ).run(**run)
    default = Analysis(case, k=(0, 1, 2)).run(**run)
    paper = Analysis(case, k=(0, 1, 2), **PAPER_METHOD).run(**run)
    e_default = _largest_error(default, reference)
    e_paper = _largest_error(paper, reference)
    assert e_default < 3.7e-6, e_default  # docs/periodic_solvers.md: within 3.7e-6
    assert e_paper < 1.8e-4, e_paper  # the paper's method: 1.75e-4 over the paper's points
    assert e_default < e_paper / 40  # "47x closer" (benchmarks/README.md)
