"""The generated kinematics with their set-up constants computed once
(``aero_kinematics_constants`` + ``aero_kinematics_from`` / ``aero_kinematics_jacobian_from``,
:mod:`rotorlab.equations.hoisting`) give the values of ``aero_kinematics`` and
``aero_kinematics_jacobian`` bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from rotorlab.equations import _generated as gen


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_set_up_constants_give_the_same_values(seed):
    rng = np.random.default_rng(seed)
    shape = (5, 7)
    J = {name: rng.normal(scale=0.1, size=shape) for name in gen.AERO_JETS}
    p = {
        "x0": rng.uniform(0.0, 1.0, shape),
        "e1": np.full(shape, 0.05),
        "sb": np.full(shape, np.sin(0.03)),
        "cb": np.full(shape, np.cos(0.03)),
        "spin": np.ones(shape),
    }
    psi = rng.uniform(0.0, 2 * np.pi, shape)
    args = (p, 0.3, np.sin(psi), np.cos(psi), rng.normal(scale=0.05, size=shape))
    C = gen.aero_kinematics_constants(*args)
    for a, b in zip(gen.aero_kinematics(J, *args), gen.aero_kinematics_from(J, C[0]), strict=True):
        assert np.array_equal(a, b)
    ref = gen.aero_kinematics_jacobian(J, *args)
    got = gen.aero_kinematics_jacobian_from(J, C[1])
    assert ref.keys() == got.keys()
    for key in ref:
        assert ref[key].keys() == got[key].keys()
        for jet in ref[key]:
            assert np.array_equal(
                np.broadcast_to(ref[key][jet], shape), np.broadcast_to(got[key][jet], shape)
            )
