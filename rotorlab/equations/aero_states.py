"""Aerodynamic states in the Galerkin equations: per-station state equations and the loads.

An :class:`~rotorlab.aero.base.Aerodynamics` with ``n_states`` > 0 (shed-wake lag, dynamic
stall, :mod:`rotorlab.aero.unsteady`) carries at each of S fixed span stations x_s (the
Gauss-Legendre points of [0, 1] in the elastic span coordinate) its states r_s, with

    r_s' = E(flow(x_s; q, q', psi), r_s)                                  (aerodynamics.state_rates)
    loads(x, psi) = L(flow(x; q, q', psi), r(x, psi)),  r(x) = sum_s l_s(x) r_s

(l_s the Lagrange polynomials through the stations; the loads are integrated on the
assembly's span quadrature split at the reversed-flow boundary, as for every model).  The
flow is the assembly's second-order deformed-blade kinematics.  :meth:`AeroStates.equations`
gives the aerodynamic generalised forces and the state rates with every Jacobian the
first-order system needs (``docs/theory/aerodynamics.md`` section 6): d/dz of both through
the flow (complex step in the five flow variables, the generated kinematics derivatives, the
mode shapes) and d/dr (complex step in the states).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from rotorlab._checks import check_int
from rotorlab.aero.base import SectionFlow
from rotorlab.aero.stations import lagrange_basis, state_stations
from rotorlab.equations import _generated as gen
from rotorlab.errors import InputError

__all__ = ["AeroStates", "lagrange_basis"]

CS_STEP = 1e-30
_FLOW = ("U_T", "U_P", "U_R")
_LOADS = ("p_y", "p_z", "q_x")


class AeroStates:
    """The aerodynamic-state part of one :class:`~rotorlab.equations.assembly.Assembly`.

    Parameters
    ----------
    assembly : Assembly
        The blade's equations (its aerodynamics must have ``n_states`` > 0).
    stations : int
        S, the span stations carrying the states (Gauss-Legendre points of [0, 1]).
    """

    def __init__(self, assembly: Any, stations: int = 8) -> None:
        self.assembly = assembly
        self.aero = assembly.aero
        self.n_a = int(getattr(self.aero, "n_states", 0))
        if self.n_a <= 0:
            raise InputError(f"the aerodynamics {self.aero!r} has no states")
        self.S = check_int("aero_stations", stations, minimum=2)
        self.stations = state_stations(self.S)
        self.n_r = self.S * self.n_a
        self._cache: dict[tuple, dict] = {}

    # -- set-ups ----------------------------------------------------------------------------
    def _setup(self, psi: np.ndarray, where: str) -> dict[str, Any]:
        key = (where, psi.tobytes())
        if key not in self._cache:
            a = self.assembly
            if where == "nodes":
                setup = dict(a.aero_setup(psi))
                setup["P"] = lagrange_basis(self.stations, setup["x"])  # (m, X, S)
            else:
                x = np.broadcast_to(self.stations, (psi.size, self.S)).copy()
                setup = a.section_setup(psi, x, np.zeros_like(x))
            if len(self._cache) > 8:
                self._cache.clear()
            self._cache[key] = setup
        return self._cache[key]

    def _flow_values(self, setup: dict[str, Any], z: np.ndarray):
        a = self.assembly
        J = a.jets_at(setup, z)
        U = gen.aero_kinematics(
            J, setup["params"], a.mu, setup["spsi"], setup["cpsi"], setup["lam"]
        )
        base = [U[0], U[1], U[2], setup["theta"] + J["p_0_0"], setup["theta_dot"] + J["p_0_1"]]
        return J, base

    def _flow(self, setup: dict[str, Any], values: list):
        return SectionFlow(
            x=setup["radial"],
            U_T=values[0],
            U_P=values[1],
            U_R=values[2],
            theta=values[3],
            theta_dot=values[4],
            semichord=setup["semichord"],
            ac_offset=setup["ac_offset"],
            reversed=setup["reversed"],
        )

    def _dflow(self, setup: dict[str, Any], J: dict, shape: tuple) -> tuple[np.ndarray, list]:
        """d flow_f / d jet_a, (5, n_jets) + shape, and the jet names."""
        a = self.assembly
        dK = gen.aero_kinematics_jacobian(
            J, setup["params"], a.mu, setup["spsi"], setup["cpsi"], setup["lam"]
        )
        names = setup["jet_names"]
        index = {n: i for i, n in enumerate(names)}
        dflow = np.zeros((5, len(names)) + shape)
        for f, key in enumerate(_FLOW):
            for name, v in dK[key].items():
                dflow[f, index[name]] = v
        dflow[3, index["p_0_0"]] = 1.0
        dflow[4, index["p_0_1"]] = 1.0
        return dflow, names

    def reference_states(self, psi: Any) -> np.ndarray:
        """The steady states of the undeformed blade at the stations, (m, S, n_a): the
        linearisation point of the k = 0 system."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        St = self._setup(psi, "stations")
        _J, base = self._flow_values(St, np.zeros((psi.size, 3 * self.assembly.n)))
        return np.asarray(self.aero.steady_states(self._flow(St, base)), dtype=float)

    # -- the equations ------------------------------------------------------------------------
    def equations(
        self, psi: Any, z: np.ndarray, r: np.ndarray, *, jacobian: bool = True
    ) -> dict[str, np.ndarray]:
        """Aerodynamic generalised forces and state rates at modal jets ``z`` (m, 3n) and
        states ``r`` (m, S n_a).

        Returns
        -------
        dict
            ``G`` (m, n) and ``E`` (m, S n_a); with ``jacobian``: ``J`` = dG/dz (m, n, 3n),
            ``G_r`` = dG/dr (m, n, S n_a), ``E_z`` = dE/dz (m, S n_a, 3n; zero q'' columns),
            ``E_r`` = dE/dr (m, S n_a, S n_a; block diagonal over the stations).
        """
        a = self.assembly
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        m, n = psi.size, a.n
        z = np.asarray(z, dtype=float).reshape(m, 3 * n)
        R = np.asarray(r, dtype=float).reshape(m, self.S, self.n_a)
        out = self._forces(psi, z, R, jacobian)
        out.update(self._rates(psi, z, R, jacobian))
        return out

    def _complex_rows(self, base: list, states: np.ndarray, jacobian: bool):
        """The flow and the states with each variable stepped by i h in its own row."""
        shape = np.broadcast_shapes(*(np.shape(b) for b in base))
        nv = 5 + self.n_a if jacobian else 0
        dtype = complex if jacobian else float
        flow = np.empty((1 + nv, 5) + shape, dtype=dtype)
        for f in range(5):
            flow[:, f] = np.broadcast_to(base[f], shape)
        st = np.empty((1 + nv,) + states.shape, dtype=dtype)
        st[:] = states
        if jacobian:
            for f in range(5):
                flow[f + 1, f] += 1j * CS_STEP
            for k in range(self.n_a):
                st[6 + k, ..., k] += 1j * CS_STEP
        return flow, st, shape

    def _forces(self, psi, z, R, jacobian):
        S = self._setup(psi, "nodes")
        P = S["P"]
        J, base = self._flow_values(S, z)
        rn = np.einsum("mxs,msa->mxa", P, R)
        flow, st, shape = self._complex_rows(base, rn, jacobian)
        loads = self.aero.loads(self._flow(S, list(flow.transpose(1, 0, 2, 3))), st)
        L = {k: np.asarray(getattr(loads, k)) for k in _LOADS}
        L0 = {k: L[k][0].real for k in _LOADS}
        proj = gen.aero_projection(J)
        tests = self.assembly.dense_tests(S, tuple(proj))  # (t, m, x, n), weighted
        dens = np.stack(
            [
                np.broadcast_to(sum(c * L0[load] for load, c in coefs.items()), shape)
                for coefs in proj.values()
            ]
        )
        out = {"G": np.einsum("tmx,tmxi->mi", dens, tests)}
        if not jacobian:
            return out
        dL = {k: L[k][1:].imag / CS_STEP for k in _LOADS}  # (5 + n_a, m, x)
        dflow, names = self._dflow(S, J, shape)
        index = {nm: i for i, nm in enumerate(names)}
        dproj = gen.aero_projection_jacobian(J)
        ddens = np.zeros((len(proj), len(names)) + shape)
        ddens_r = np.zeros((len(proj), self.n_a) + shape)
        for t, (te, coefs) in enumerate(proj.items()):
            for load, c in coefs.items():
                ddens[t] += c * np.sum(dL[load][:5, None] * dflow, axis=0)
                ddens_r[t] += c * dL[load][5:]
                for nm, dc in dproj[te][load].items():
                    ddens[t, index[nm]] += dc * L0[load]
        C = np.einsum("tmxi,tamx->mxia", tests, ddens)
        out["J"] = np.einsum("mxia,amxk->mik", C, self.assembly.dense_jets(S))
        G_r = np.einsum("tmxi,tamx,mxs->misa", tests, ddens_r, P)
        out["G_r"] = G_r.reshape(psi.size, -1, self.n_r)
        return out

    def _rates(self, psi, z, R, jacobian):
        St = self._setup(psi, "stations")
        J, base = self._flow_values(St, z)
        flow, st, shape = self._complex_rows(base, R, jacobian)
        rates = np.asarray(
            self.aero.state_rates(self._flow(St, list(flow.transpose(1, 0, 2, 3))), st)
        )
        m = psi.size
        out = {"E": rates[0].real.reshape(m, self.n_r)}
        if not jacobian:
            return out
        dE = rates[1:].imag / CS_STEP  # (5 + n_a, m, S, n_a)
        dflow, _names = self._dflow(St, J, shape)
        # d rate / d jet, then through the jets' mode shapes
        dEj = np.einsum("fmsa,fjms->jmsa", dE[:5], dflow)
        E_z = np.einsum("jmsa,jmsk->msak", dEj, self.assembly.dense_jets(St))
        out["E_z"] = E_z.reshape(m, self.n_r, -1)
        E_r = np.zeros((m, self.S, self.n_a, self.S, self.n_a))
        idx = np.arange(self.S)
        E_r[:, idx, :, idx, :] = dE[5:].transpose(2, 1, 3, 0)  # (S, m, a, b)
        out["E_r"] = E_r.reshape(m, self.n_r, self.n_r)
        return out
