"""The blade on a moving hub: hub-motion Jacobians, hub loads and rotor outputs.

:mod:`rotorlab.equations.hub_derivation` derives, from the blade's own energies, the
equations of a blade whose hub translates by d and whose shaft turns by the small rotation
a (both in the hub rotating frame of the blade: X radial, Y in the direction of rotation, Z
up), with the inflow perturbed by delta lambda = l0 + X l1 + Y l2 at the section's position (X, Y)
in the disk plane (tables in
:mod:`rotorlab.equations._generated_hub`).  This module evaluates them over the blade's
rotating modes for the linearisation a rotor needs: about a blade state z (the blade's
periodic equilibrium, or the undeformed blade) with the hub at rest and the inflow at its
equilibrium value,

* ``blade_hub``, ``blade_inflow``: d G_blade / d(h, h', h'') and d G_blade / d(l0, l1, l2) (the
  hub-motion and inflow terms of the blade's equations);
* ``hub``, ``hub_blade``, ``hub_hub``, ``hub_inflow``: the generalised hub loads of the
  blade G_hub (six: conjugate to d and a; force summation of the inertial and aerodynamic
  loads) and their Jacobians;
* ``outputs``, ``outputs_blade``, ``outputs_hub``, ``outputs_inflow``: the blade's thrust
  distribution, the aerodynamic force along the tilted shaft FZ and its first moments over
  the disk MX = r_Y FZ, MY = -r_X FZ (about the blade's radial axis X and in-plane axis Y of
  the tilted frame), as this blade's contributions to C_T and the moment coefficients (by
  rho pi R^2 (Omega R)^2, and R), and their Jacobians.

The blade-blade block d G_blade / dz is the model's own (:meth:`AeroelasticModel.
generalized_forces`): with the hub at rest the two derivations coincide (tested).

The hub columns are ordered (h, h', h'') with h = (hX, hY, hZ, aX, aY, aZ); G_hub has the
sign of the blade's G (the equations are G = 0): the force the blade exerts on the hub is
-(G_hub's d-part) minus nothing else -- see ``docs/theory/rotor.md`` for the signs.
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import attrs
import numpy as np

from rotorlab.blade.base import _cache_of
from rotorlab.equations import _generated_hub as gh
from rotorlab.equations.galerkin import _triple, galerkin_tensors

__all__ = ["HUB_COORDINATES", "HubCoupling", "HubAssembly"]

#: the hub-motion coordinates of one blade, hub rotating frame
HUB_COORDINATES = ("hX", "hY", "hZ", "aX", "aY", "aZ")
_NH = len(HUB_COORDINATES)


@attrs.frozen(kw_only=True, eq=False)
class HubCoupling:
    """The blade's hub-coupling terms on an azimuth grid (see the module docstring).

    Shapes: m azimuths, n blade coordinates; hub columns 18 = (h, h', h''), inflow columns
    3 = (l0, l1, l2), outputs 3 = (C_T, C_MX, C_MY) contributions of this blade.
    """

    psi: np.ndarray
    blade_hub: np.ndarray
    blade_inflow: np.ndarray
    hub: np.ndarray
    hub_blade: np.ndarray
    hub_hub: np.ndarray
    hub_inflow: np.ndarray
    outputs: np.ndarray
    outputs_blade: np.ndarray
    outputs_hub: np.ndarray
    outputs_inflow: np.ndarray


def _sparse_triple(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """sum_x a[x, i] b[x, j] c[x, k] over the non-zero columns only (a hub test row, a hub
    jet and a family's jets each fill a few of the extended columns)."""
    ia, ib, ic = (np.flatnonzero(np.any(v != 0.0, axis=0)) for v in (a, b, c))
    out = np.zeros((a.shape[1], b.shape[1], c.shape[1]))
    if ia.size and ib.size and ic.size:
        out[np.ix_(ia, ib, ic)] = _triple(a[:, ia], b[:, ib], c[:, ic])
    return out


def _has_hub_jet(jets: tuple) -> bool:
    return any(j[:3] in _HUB_PREFIXES for j in jets)


_HUB_PREFIXES = {f + "_" for f in HUB_COORDINATES}


def _coupling_tables() -> Any:
    """The hub tables without the blade-only terms (terms of the blade's equations that
    hold no hub jet are the blade's own assembly's; with a hub at rest they are all it has)."""
    hub_tests = {f"{f}0" for f in HUB_COORDINATES}
    local = {
        te: terms if te in hub_tests else [t for t in terms if _has_hub_jet(t[1])]
        for te, terms in gh.LOCAL.items()
    }
    names = ("TIME", "G2", "G2_T", "G2_TT", "G3", "G3_T", "DG2", "DG3")
    out = SimpleNamespace(**{k: getattr(gh, k) for k in names}, LOCAL=local)
    # the non-local variation int N delta u' has blade test rows only (u is the blade's own):
    # keep the hub-motion terms of the axial force N
    out.EU2 = [t for t in gh.EU2 if _has_hub_jet(t[1])]
    out.EU3 = [t for t in gh.EU3 if _has_hub_jet(t[1])]
    return out


def _sparse_quadratic(Qt: np.ndarray) -> Any:
    """Q (r, ne, 3 ne, 3 ne) as a sparse matrix, rows (r, k) x columns (i, j), so that
    Q_z[m, i, j] = sum_{r,k} a_r(psi_m) Q[r, i, j, k] z_k[m] is one sparse product (the
    coupling terms fill ~0.4 % of Q)."""
    # start-up: scipy.sparse (~0.1 s) only when a hub is coupled
    from scipy import sparse

    r, ne, nz = Qt.shape[0], Qt.shape[1], Qt.shape[2]
    ir, i, j, k = np.nonzero(Qt)
    return sparse.csr_matrix((Qt[ir, i, j, k], (ir * nz + k, i * nz + j)), shape=(r * nz, ne * nz))


class HubAssembly:
    """The hub-coupled equations of one :class:`~rotorlab.equations.Assembly` (the same
    blade, modes, aerodynamics, flight condition and quadrature).

    Parameters
    ----------
    assembly : rotorlab.equations.Assembly
        The blade's assembly (its structural quadrature, section parameters, aerodynamic
        span rule and loads are shared).
    lift_slope : float
        The lift-curve slope a the loads are normalised by (rho_A a b (Omega R)^2), to
        express the outputs as rotor coefficients.
    free_stream_inflow : float
        lambda_fs = mu tan(alpha_R): the part of the inflow that is the free stream (fixed
        in space when the shaft tilts); the rest is induced and normal to the disk.
    """

    def __init__(self, assembly: Any, *, lift_slope: float, free_stream_inflow: float) -> None:
        self.assembly = assembly
        self.n = assembly.n
        self.ne = assembly.n + _NH
        self.lift_slope = float(lift_slope)
        self.lfs = float(free_stream_inflow)
        self._build_structure()

    # -- structure ----------------------------------------------------------------------------
    def _columns(self, name: str) -> int:
        """Column of a hub jet in z_ext = (q, h, q', h', q'', h'')."""
        f, _k, t = name.split("_")
        return int(t) * self.ne + self.n + HUB_COORDINATES.index(f)

    def _extended_jets(self, blade_jets: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Jet matrices over z_ext: the blade's padded, the hub's constant selectors."""
        n, ne = self.n, self.ne
        some = next(iter(blade_jets.values()))
        out = {}
        for name, B in blade_jets.items():
            Be = np.zeros(B.shape[:-1] + (3 * ne,))
            for t in range(3):
                Be[..., t * ne : t * ne + n] = B[..., t * n : (t + 1) * n]
            out[name] = Be
        for name in gh.HUB_JETS:
            Be = np.zeros(some.shape[:-1] + (3 * ne,))
            Be[..., self._columns(name)] = 1.0
            out[name] = Be
        return out

    def _extended_tests(self, blade_tests: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        some = next(iter(blade_tests.values()))
        out = {}
        for name, T in blade_tests.items():
            Te = np.zeros(T.shape[:-1] + (self.ne,))
            Te[..., : self.n] = T
            out[name] = Te
        for j, f in enumerate(HUB_COORDINATES):
            Te = np.zeros(some.shape[:-1] + (self.ne,))
            Te[..., self.n + j] = 1.0
            out[f"{f}0"] = Te
        return out

    def _build_structure(self) -> None:
        """The structural-inertial tensors of the hub-extended weak form, shared (per blade,
        modes, coupling, spin and quadrature) like the assembly's own."""
        a = self.assembly
        key = a.structure_key("equations.hub_structure")
        cache = _cache_of(a.blade)
        if key not in cache:
            tensors = self.tensors(_coupling_tables())
            cache[key] = (tensors, _sparse_quadratic(tensors[3]))
        (self.time_monomials, self.F, self.K, self.Q), self._Q_sparse = cache[key]

    def structural(self, psi: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The hub-coupling part of the structural-inertial forces, G_ext (m, n + 6) and
        dG_ext/dz_ext (m, n + 6, 3 (n + 6)), at the blade jets z (m, 3n) with the hub at
        rest: every term of the hub rows, and the terms of the blade rows that contain a hub
        jet (the blade-only terms are the blade's own assembly's)."""
        tensors = (self.time_monomials, self.F, self.K, self.Q)
        return self.evaluate(tensors, psi, self.extend(z), Q_sparse=self._Q_sparse)

    def evaluate(self, tensors: tuple, psi: np.ndarray, ze: np.ndarray, Q_sparse: Any = None):
        """sum_r a_r(psi) (F_r + K_r z + Q_r(z, z)) and its Jacobian at extended jets ``ze``
        (m, 3 (n + 6)) for ``tensors`` = (time monomials, F, K, Q); ``Q_sparse`` is Q as
        :func:`_sparse_quadratic` lays it out (built here when not given)."""
        monomials, F, Kt, Qt = tensors
        A = self.assembly.time_functions(psi, monomials)
        m, ne = A.shape[0], self.ne
        r = A.shape[1]
        K = (A @ Kt.reshape(r, -1)).reshape(m, ne, 3 * ne)
        # Q_z[m, i, j] = sum_{r,k} a_r Q[r, i, j, k] z_k: Q is sparse (the coupling terms
        # fill ~0.4 % of it), so as one sparse product over the pairs (r, k)
        P = (A[:, :, None] * ze[:, None, :]).reshape(m, r * 3 * ne)
        S = _sparse_quadratic(Qt) if Q_sparse is None else Q_sparse
        Qz = np.asarray(S.T @ P.T).T.reshape(m, ne, 3 * ne)
        G = A @ F + ((K + Qz) @ ze[:, :, None])[:, :, 0]
        return G, K + 2.0 * Qz

    def tensors(self, tables: Any = None) -> tuple:
        """(time monomials, F, K, Q) of ``tables`` (default the full hub tables, blade-only
        terms included: what the tests compare with an exact evaluation)."""
        a = self.assembly
        x = a.quad.nodes
        shapes = a._shapes(x)
        B = self._extended_jets(a._jet_matrices(shapes))
        Tm = self._extended_tests(a._test_matrices(shapes))
        coef = gh.spatial_coefficients(a.params)
        keys, F, K, Q = galerkin_tensors(
            gh if tables is None else tables,
            coef,
            a.length * a.quad.weights,
            a.cumulative,
            B,
            Tm,
            self.ne,
            triple=_sparse_triple,
        )
        return np.array(keys, dtype=int).reshape(-1, len(gh.TIME)), F, K, Q

    def extend(self, z: np.ndarray) -> np.ndarray:
        """z_ext = (q, 0, q', 0, q'', 0) for blade jets z = (q, q', q'') (m, 3n)."""
        n, ne = self.n, self.ne
        z = np.asarray(z, dtype=float)
        ze = np.zeros(z.shape[:-1] + (3 * ne,))
        for t in range(3):
            ze[..., t * ne : t * ne + n] = z[..., t * n : (t + 1) * n]
        return ze

    # -- aerodynamics ------------------------------------------------------------------------
    def aerodynamic(self, psi: np.ndarray, z: np.ndarray):
        """Aerodynamic rows (blade and hub, m x (n + 6)) and outputs (m x 3), with their
        Jacobians over (z_ext, l0, l1, l2), at blade jets z with the hub at rest and the
        inflow unperturbed."""
        a, n, ne = self.assembly, self.n, self.ne
        S, J, L0, dL, shape = a.section_load_derivatives(psi, z)
        m, X = shape
        zero = np.zeros(shape)
        Je = dict(J)
        for name in gh.HUB_JETS + gh.INFLOW_JETS:
            Je.setdefault(name, zero)
        p = dict(S["params"])
        p["lfs"] = self.lfs + zero
        Je.update(p)  # the projections' moment arms read the geometry with the jets
        dK = gh.aero_kinematics_jacobian(Je, p, a.mu, S["spsi"], S["cpsi"], S["lam"])
        names = list(gh.AERO_JETS)
        index = {k: i for i, k in enumerate(names)}
        na = len(names)
        dflow = np.zeros((5, na) + shape)
        for f, key in enumerate(("U_T", "U_P", "U_R")):
            for jn, v in dK[key].items():
                dflow[f, index[jn]] = v
        dflow[3, index["p_0_0"]] = 1.0
        dflow[4, index["p_0_1"]] = 1.0
        for jn, v in dK["THD"].items():
            dflow[4, index[jn]] += v
        loads = ("p_y", "p_z", "q_x")
        # d load / d aero jet on the nodes, (m, x, a)
        dLj = {k: np.moveaxis(np.sum(dL[k][:, None] * dflow, axis=0), 0, -1) for k in loads}
        ncol = 3 * ne + len(gh.INFLOW_JETS)
        # the aero jets over (z_ext, l0, l1, l2): a blade jet is its jet matrix over the blade
        # columns (q, q', q''); a hub or inflow jet is one column
        blade_B = a.jet_matrices(S)
        blade_a = [i for i, jn in enumerate(names) if jn in blade_B]
        Bb = np.stack([blade_B[names[i]] for i in blade_a], axis=2)  # (m, x, ab, 3n)
        Bb = Bb.reshape(m, X * len(blade_a), 3 * n)
        blade_cols = np.array([t * ne + i for t in range(3) for i in range(n)])
        single_a = [i for i, jn in enumerate(names) if jn not in blade_B]
        single_cols = np.array(
            [
                self._columns(names[i])
                if names[i] in gh.HUB_JETS
                else 3 * ne + gh.INFLOW_JETS.index(names[i])
                for i in single_a
            ]
        )
        scale = a.load_factor * S["ratio"] * S["W"]
        blade_tests = dict(a.weighted_tests(S))

        def rows(proj, dproj, weight):
            """sum over the nodes of the densities times their weights, and the Jacobian."""
            keys = list(proj)
            nt = len(keys)
            dens = np.zeros(shape + (nt, 1))
            ddens = np.zeros(shape + (nt, na))  # (m, x, t, a)
            for t, te in enumerate(keys):
                for load, c in proj[te].items():
                    dens[:, :, t, 0] += c * L0[load]
                    ddens[:, :, t, :] += np.asarray(c)[..., None] * dLj[load]
                    for jn, dc in dproj[te][load].items():
                        ddens[:, :, t, index[jn]] += dc * L0[load]
            Wt = np.stack([weight(te) for te in keys], axis=-1)  # (m, x, r, t)
            nr = Wt.shape[2]
            G = (Wt @ dens).sum(axis=1)[..., 0]
            # the Jacobian of sum_x Wt[m, x] dens[m, x] through the jets: C[m, x] (r, a)
            C = Wt @ ddens
            Jac = np.zeros((m, nr, ncol))
            Cb = C[..., blade_a].transpose(0, 2, 1, 3).reshape(m, nr, -1)
            Jac[:, :, blade_cols] = Cb @ Bb
            Jac[:, :, single_cols] += C[..., single_a].sum(axis=1)
            return G, Jac

        def weight_rows(te):
            out = np.zeros(shape + (ne,))
            if te in blade_tests:
                out[..., :n] = blade_tests[te]
            else:
                out[..., n + HUB_COORDINATES.index(te[:-1])] = scale
            return out

        Ga, Ja = rows(gh.aero_projection(Je), gh.aero_projection_jacobian(Je), weight_rows)
        coefficient = self.lift_slope * a.geometry.reference_semichord / np.pi
        out_scale = coefficient * S["ratio"] * S["W"]
        order = ("FZ", "MX", "MY")

        def weight_out(te):
            out = np.zeros(shape + (3,))
            out[..., order.index(te)] = out_scale
            return out

        outs = gh.aero_outputs(Je)
        douts = gh.aero_outputs_jacobian(Je)
        Go, Jo = rows({k: outs[k] for k in order}, douts, weight_out)
        return Ga, Ja, Go, Jo

    # -- the coupling ---------------------------------------------------------------------------
    def coupling(self, psi: Any, z: Any) -> HubCoupling:
        """The hub-coupling terms at azimuths ``psi`` (m,) and blade jets ``z`` (m, 3n)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        z = np.asarray(z, dtype=float).reshape(psi.size, 3 * self.n)
        n, ne = self.n, self.ne
        Gs, Js = self.structural(psi, z)
        Ga, Ja, Go, Jo = self.aerodynamic(psi, z)
        J = np.zeros(Ja.shape)
        J[..., : 3 * ne] = Js
        J = J + Ja
        hub_cols = np.array([t * ne + n + j for t in range(3) for j in range(_NH)])
        blade_cols = np.array([t * ne + i for t in range(3) for i in range(n)])
        inflow_cols = 3 * ne + np.arange(len(gh.INFLOW_JETS))
        G = Gs + Ga
        return HubCoupling(
            psi=psi,
            blade_hub=J[:, :n][:, :, hub_cols],
            blade_inflow=J[:, :n][:, :, inflow_cols],
            hub=G[:, n:],
            hub_blade=J[:, n:][:, :, blade_cols],
            hub_hub=J[:, n:][:, :, hub_cols],
            hub_inflow=J[:, n:][:, :, inflow_cols],
            outputs=Go,
            outputs_blade=Jo[:, :, blade_cols],
            outputs_hub=Jo[:, :, hub_cols],
            outputs_inflow=Jo[:, :, inflow_cols],
        )
