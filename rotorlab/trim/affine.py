"""The probe of an aerodynamics' ``affine_lift`` declaration, on which the trim's
superposition of unit flap responses rests (:class:`rotorlab.trim.model.TrimModel`)."""

from __future__ import annotations

import numpy as np

from rotorlab.aero.base import Aerodynamics, ProbeCache, SectionFlow
from rotorlab.errors import PluginError

__all__ = ["check_affine_lift", "probe_affine_lift"]

_AFFINE_PROBED = ProbeCache()


def check_affine_lift(aero: Aerodynamics) -> None:
    """:func:`probe_affine_lift` once per model instance (the probe flow is fixed)."""
    _AFFINE_PROBED.get(aero, probe_affine_lift)


def probe_affine_lift(aero: Aerodynamics) -> bool:
    """Probe a model that declares ``affine_lift = True``: p_z must be affine in theta,
    theta_dot and U_P at fixed (x, U_T).

    The probe evaluates the loads at three equally spaced values of each input (a spread of
    up to 40 deg of pitch and 0.3 of inflow, both flow directions) and compares the middle
    value with the mean of the outer two.

    Raises
    ------
    PluginError
        When the declaration is false, naming the input and the deviation found: the
        trim's superposition of unit responses would be silently wrong.
    """
    x = np.array([0.3, 0.6, 0.9, 0.95])
    U_T = np.array([0.5, 0.9, -0.2, 1.2])
    base = dict(x=x, U_T=U_T, U_P=0.05, theta=0.1, theta_dot=0.02, semichord=0.03)
    spreads = {"theta": 0.35, "theta_dot": 0.2, "U_P": 0.15}
    n_states = int(getattr(aero, "n_states", 0))
    if n_states == 0:
        directions = {name: {name: d} for name, d in spreads.items()}
        functions = {"lift p_z": lambda flow, _st: aero.loads(flow).p_z}
    else:
        # a model with states: its lift and its state rates, in the flow inputs, in each
        # state and along all of them at once (a product of two inputs is not affine)
        r0 = np.asarray(aero.steady_states(SectionFlow(**base, reversed=U_T < 0)), dtype=float)
        spreads.update({f"state {k + 1}": 0.2 for k in range(n_states)})
        directions = {name: {name: d} for name, d in spreads.items()}
        directions["all inputs at once"] = dict(spreads)
        functions = {
            "lift p_z": lambda flow, st: aero.loads(flow, st).p_z,
            "state rates": lambda flow, st: aero.state_rates(flow, st),
        }
    for what, func in functions.items():
        for name, step in directions.items():
            vals = []
            for k in (-1.0, 0.0, 1.0):
                kw = dict(base)
                for key, d in step.items():
                    if not key.startswith("state"):
                        kw[key] = kw[key] + k * d
                flow = SectionFlow(**kw, reversed=U_T < 0)
                st = None
                if n_states:
                    st = r0.copy()
                    for key, d in step.items():
                        if key.startswith("state"):
                            st[..., int(key.split()[1]) - 1] += k * d
                vals.append(np.asarray(func(flow, st)))
            dev = np.max(np.abs(vals[1] - 0.5 * (vals[0] + vals[2])))
            size = max(float(np.max(np.abs(vals[0] - vals[2]))), 1e-12)
            if not dev <= 1e-9 * size:
                raise PluginError(
                    f"{type(aero).__name__} declares affine_lift = True but its {what} is not "
                    f"affine in {name}: the midpoint of the spread deviates by {dev:.3g} from "
                    f"the mean of its ends (the ends differ by {size:.3g}); the trim would "
                    "superpose unit responses wrongly.  Leave affine_lift False (the trim then "
                    "solves the flap equation with the actual loads)",
                    model=type(aero).__name__,
                    input=name,
                    deviation=float(dev),
                )
    return True
