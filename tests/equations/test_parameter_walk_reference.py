"""The stability walk checked by value: at hover with the trim held still, each case
parameter that the independent linear reference (``tests/reference/cflt_linear.py``) has
as an input changes rotorlab's k = 0 exponents to the reference's exponents with the same
change, not merely "by more than 1e-7" (``test_parameter_walk_stability.py``).

The reference gets the independent paper blade (``tests/reference/paper_blade.py``) with the
changed section value and the independent hover trim's inputs (``paper_inputs``); rotorlab
gets its paper case with ``with_overrides`` and the same inputs as an ``OperatingPoint``.
Hover is a constant system: rotorlab's one-harmonic harmonic balance and the reference's
eigenvalues of A are exact, so the tolerance is rounding, 1e-10 (measured <= 2.2e-12), and
every change is at least 1.2e-4 (lift slope), a million times the tolerance.

The aerodynamic-centre offset X_A is walked too (the reference's option x_a, in
semichords).  Not walked here: the mass per length (the paper blade's Rayleigh-Ritz
matrices are those of unit mass), the centre-of-mass and tension offsets X_I, X_II,
pretwist, modal damping, hub offset and precone (not inputs of the reference: it refuses
X_I, X_II and pretwist), the coupling R_C (tests/equations/test_structural_coupling.py)
and the reversed-flow factor (no reversed flow in hover).
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np
import pytest

from rotorlab.cases import get_case
from rotorlab.models import OperatingPoint, floquet_stability, get_model
from rotorlab.periodic import get_solver
from tests._parameter_changes import CHANGED
from tests.reference import cflt_linear as cl
from tests.reference.paper_blade import paper_inputs

CASE = get_case("soft-inplane")
MODES = (2, 2, 2)

#: case parameter -> the paper blade's field
BLADE_FIELDS = {
    "flap_stiffness": "EI3",
    "lag_stiffness": "EI2",
    "torsion_stiffness": "GJ",
    "I_m2": "I_m2",
    "I_m3": "I_m3",
    "k_A": "k_A",
}
#: case parameters that are the reference's own inputs
INPUTS = ("lock_number", "lift_slope", "cd0", "tip_loss")
WALKED = (*BLADE_FIELDS, *INPUTS, "semichord", "chord", "X_A")


@functools.lru_cache(maxsize=1)
def _hover():
    blade, inputs = paper_inputs("soft-inplane", 0.0)
    inputs = {k: v for k, v in inputs.items() if "not an input" not in k}
    return blade, inputs


def _ours(case) -> np.ndarray:
    _, inp = _hover()
    op = OperatingPoint.prescribed(
        mu=0.0, theta_0=inp["theta_0"], theta_1c=0.0, theta_1s=0.0, lambda_0=inp["lambda_0"]
    )
    model = get_model("cflt", case=case, trim=op, modes=MODES, basis=5)
    st = floquet_stability(
        model, model.linear_system(), get_solver("harmonic-balance", harmonics=1)
    )
    return np.array([complex(e.real, e.imag) for e in st.exponents])


def _reference(blade, inputs, **options) -> np.ndarray:
    n_f, n_l, n_t = MODES
    out = cl.reference_exponents(
        blade, n_flap=n_f, n_lag=n_l, n_torsion=n_t, method="eigen", **inputs, **options
    )
    return np.array([complex(r["real"], r["imag_resolved"]) for r in out])


def _scalar(value) -> float:
    return float(np.ravel(value)[0])


def _changed_reference(name: str) -> np.ndarray:
    blade, inputs = _hover()
    value = CHANGED[name]
    if name in BLADE_FIELDS:
        blade = dataclasses.replace(blade, **{BLADE_FIELDS[name]: _scalar(value)}, _modes={})
    elif name in INPUTS:
        inputs = dict(inputs, **{name: _scalar(value)})
    elif name == "X_A":  # the reference takes the aerodynamic centre in semichords
        return _reference(blade, inputs, x_a=_scalar(value) / inputs["semichord"])
    else:  # semichord, or the chord = 2 b
        b = _scalar(value) / (2.0 if name == "chord" else 1.0)
        blade = dataclasses.replace(blade, semichord=b, _modes={})
        inputs = dict(inputs, semichord=b)
    return _reference(blade, inputs)


def _distance(a: np.ndarray, b: np.ndarray) -> float:
    """Largest distance from an exponent of ``a`` to its nearest in ``b`` and back."""
    d = np.abs(a[:, None] - b[None, :])
    return float(max(d.min(axis=1).max(), d.min(axis=0).max()))


@pytest.fixture(scope="module")
def base():
    return _ours(CASE)


def test_unchanged_case_is_the_reference(base):
    blade, inputs = _hover()
    assert base.size == 2 * sum(MODES)
    assert _distance(base, _reference(blade, inputs)) < 1e-10


def test_walk_names_are_case_parameters():
    assert set(WALKED) <= set(CHANGED)


@pytest.mark.parametrize("name", WALKED)
def test_parameter_changes_the_exponents_as_the_reference_does(name, base):
    ours = _ours(CASE.with_overrides(**{name: CHANGED[name]}))
    assert _distance(ours, _changed_reference(name)) < 1e-10, name
    assert _distance(ours, base) > 1e-4, name  # the change is 1e6 x the tolerance
