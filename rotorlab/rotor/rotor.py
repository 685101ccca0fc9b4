"""N blades on a hub: the linear periodic system of a rotor about its periodic equilibrium.

A :class:`Rotor` is N aeroelastic models (:class:`~rotorlab.models.AeroelasticModel`; the
same model N times for identical blades, or N models with the same coordinates for
dissimilar ones), optionally on a body (:class:`~rotorlab.body.BodyModel`) and with
inflow states (:class:`~rotorlab.inflow.dynamic.InflowDynamics`).  Blade m sits at
psi_m = psi + 2 pi m / N.  About a linearisation point of each blade -- its periodic
equilibrium z_m(psi_m) (the isolated blade's: with the hub at rest the blade equations are
the isolated blade's, so blade m's equilibrium is the isolated blade's at its own azimuth),
or the undeformed blade for k = 0 -- the perturbation equations are

    blade m:   J_m(psi_m) dz_m + H_m(psi_m) dh_m + B_m dl_m = 0,
    body:      -M_b b'' - C_b b' - K_b b + T^T sum_m S_m^T dG_hub,m = 0,
    inflow:    M_nu nu' + L^-1 nu = sum_m R_m dF_m,

with dz_m = (dq_m, dq_m', dq_m''); the hub motion seen by blade m, dh_m = (h, h', h'') of
h = S(psi_m) T b (S rotates the fixed-frame hub motion (x, y, z, alpha_x, alpha_y,
alpha_z) into blade m's hub rotating frame, T the body's hub-motion matrix, and h', h''
carry the derivatives of S); the inflow perturbation blade m sees, dl_m = (nu_0, nu_s sin
psi_m + nu_c cos psi_m, nu_s cos psi_m - nu_c sin psi_m), the states' field at the section's
disk position; G_hub,m its generalised hub loads and F_m its aerodynamic outputs
(shaft force and hub moments) turned into the fixed-frame forcing (C_T, C_1s, C_1c) by R_m.
J_m is the model's :meth:`~rotorlab.models.AeroelasticModel.generalized_forces` Jacobian,
H, B, G_hub and F come from :meth:`~rotorlab.models.AeroelasticModel.hub_coupling`
(:mod:`rotorlab.equations.hub`).  The first-order states are (q_blades, b, q_blades', b',
nu) (the layout of :class:`~rotorlab.rotor.Multiblade`); ``docs/theory/rotor.md`` derives
every block.

The equilibrium here keeps the body at rest: the periodic hub loads of the equilibrium
(N/rev for identical blades) would shake the body, and that forced response, which the
linearisation would then be taken about, is left out (it is of the size of the hub
vibration; the body's steady deflection under the mean loads is the datum of its
coordinates).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_int
from rotorlab.body.base import BodyModel
from rotorlab.errors import InputError
from rotorlab.inflow.dynamic import InflowDynamics
from rotorlab.models.base import AeroelasticModel
from rotorlab.periodic import LinearPeriodicSystem
from rotorlab.rotor.multiblade import Multiblade

__all__ = ["Rotor", "hub_rotation"]


def hub_rotation(psi: np.ndarray, derivative: int = 0) -> np.ndarray:
    """S(psi) (m, 6, 6) or its psi-derivatives: the fixed-frame hub motion (x, y, z,
    alpha_x, alpha_y, alpha_z) in a blade's hub rotating components at azimuth psi."""
    psi = np.atleast_1d(np.asarray(psi, dtype=float))
    c, s = np.cos(psi), np.sin(psi)
    R = np.zeros((psi.size, 3, 3))
    if derivative == 0:
        R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = c, s, -s, c, 1.0
    elif derivative == 1:
        R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1] = -s, c, -c, -s
    elif derivative == 2:
        R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1] = -c, -s, s, -c
    else:  # pragma: no cover
        raise ValueError("derivative must be 0, 1 or 2")
    S = np.zeros((psi.size, 6, 6))
    S[:, :3, :3] = R
    S[:, 3:, 3:] = R
    return S


class Rotor:
    """N blades, an optional body and optional inflow states (module docstring).

    Parameters
    ----------
    blades : AeroelasticModel or sequence of AeroelasticModel
        One model (N identical blades) or N models (dissimilar blades: the same coordinate
        labels, any parameters: one blade with another lag damper, stiffness or mass ...).
    n_blades : int, optional
        N, for one model (default the model's ``n_blades`` if it has one); with a sequence,
        its length.
    body : BodyModel, optional
        The body the hub sits on (default: a fixed hub).
    inflow : InflowDynamics, optional
        Inflow states (default: none; the blades' inflow stays the trim's).
    """

    def __init__(
        self,
        blades: Any,
        *,
        n_blades: int | None = None,
        body: Any = None,
        inflow: Any = None,
    ) -> None:
        if isinstance(blades, AeroelasticModel):
            if n_blades is None:
                raise InputError(
                    "n_blades is missing: a rotor of one model needs N", parameter="n_blades"
                )
            N = check_int("n_blades", n_blades, minimum=2)
            self.models: tuple[Any, ...] = (blades,)
            self.blade_model = (0,) * N
        elif (
            isinstance(blades, Sequence)
            and blades
            and all(isinstance(b, AeroelasticModel) for b in blades)
        ):
            N = len(blades)
            if n_blades is not None and n_blades != N:
                raise InputError(
                    f"n_blades = {n_blades!r} but {N} blade models were given", parameter="n_blades"
                )
            check_int("n_blades", N, minimum=2)
            models: list[Any] = []
            index: list[int] = []
            for b in blades:
                for i, m in enumerate(models):
                    if m is b:
                        index.append(i)
                        break
                else:
                    models.append(b)
                    index.append(len(models) - 1)
            labels = {tuple(m.labels) for m in models}
            if len(labels) != 1:
                raise InputError(
                    "dissimilar blades must share their coordinates (the same modes of the same "
                    f"families), got {sorted(labels)}",
                    parameter="blades",
                )
            self.models = tuple(models)
            self.blade_model = tuple(index)
        else:
            raise InputError(
                f"blades must be an AeroelasticModel or a sequence of them, got {blades!r}",
                parameter="blades",
            )
        for m in self.models:
            if getattr(m, "n_aero_states", 0):
                raise InputError(
                    f"the blade model {m!r} has aerodynamic states ({m.aerodynamics!r}): the "
                    "rotor's system carries the blades' q and q' only (quasi-steady "
                    "aerodynamics); aerodynamic states in a rotor are not built yet",
                    parameter="blades",
                )
        if body is not None and not isinstance(body, BodyModel):
            raise InputError(
                f"body must be a rotorlab.body.BodyModel, got {body!r}", parameter="body"
            )
        if inflow is not None and not isinstance(inflow, InflowDynamics):
            raise InputError(
                f"inflow must be a rotorlab.inflow.dynamic.InflowDynamics, got {inflow!r}",
                parameter="inflow",
            )
        self.n_blades = N
        self.body = body
        self.inflow = inflow
        self.model = self.models[0]
        self.n_dof = self.model.n_dof
        nb = 0 if body is None else body.n_dof
        ni = 0 if inflow is None else inflow.n_states
        self.multiblade = Multiblade(n_blades=N, n_dof=self.n_dof, n_fixed=nb, n_first_order=ni)
        if inflow is not None:
            state = self.model.trim.inflow_state
            self._inflow_matrices = inflow.matrices(
                float(self.model.mu), float(state.lambda_0), float(state.lambda_i)
            )

    # -- properties ----------------------------------------------------------------------------
    @property
    def identical(self) -> bool:
        """True when every blade is the same model (the fixed-frame system then has the
        blade passage 2 pi / N as its period, and in hover constant coefficients)."""
        return len(self.models) == 1

    @property
    def n_states(self) -> int:
        return self.multiblade.n_states

    @property
    def mu(self) -> float:
        return float(self.model.mu)

    @property
    def hover(self) -> bool:
        """mu = 0: every blade's coefficients are constant in its own frame."""
        return all(float(m.mu) == 0.0 for m in self.models)

    # -- the blades' terms ---------------------------------------------------------------------
    def _blade_terms(self, model: Any, psi: np.ndarray, state: Any, coupled: bool):
        """(J, coupling) of one model at its azimuths psi about ``state`` (None: the k = 0
        linearisation about the undeformed blade; else a callable z(psi) -> (m, 3n))."""
        if state is None:
            z = np.zeros((psi.size, 3 * model.n_dof))
            _G, J = model.generalized_forces(psi, z, linear=True)
        else:
            z = np.asarray(state(psi), dtype=float).reshape(psi.size, 3 * model.n_dof)
            _G, J = model.generalized_forces(psi, z)
        return J, (model.hub_coupling(psi, z) if coupled else None)

    def coefficients(self, psi: Any, states: Sequence[Any] | None = None) -> np.ndarray:
        """The rotating-frame first-order matrix A(psi) (m, n_states, n_states).

        Parameters
        ----------
        psi : array
            Rotor azimuths (blade 0's).
        states : sequence, optional
            One linearisation point per distinct model (``self.models``): None for the
            undeformed blade (k = 0) or a callable z(psi) -> (m, 3n) on the blade's own
            azimuths.
        """
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        states = [None] * len(self.models) if states is None else list(states)
        if len(states) != len(self.models):
            raise InputError(
                f"states: one linearisation point per blade model ({len(self.models)}), got "
                f"{len(states)}",
                parameter="states",
            )
        N, n = self.n_blades, self.n_dof
        body, inflow = self.body, self.inflow
        coupled = body is not None or inflow is not None
        nb = 0 if body is None else body.n_dof
        ni = 0 if inflow is None else inflow.n_states
        ns = N * n + nb
        m = psi.size
        blocks = _Blocks(m, ns, ni)
        # every blade's azimuths, each model evaluated once on all of its blades' azimuths
        psi_b = psi[:, None] + 2.0 * np.pi * np.arange(N)[None, :] / N  # (m, N)
        terms: dict[int, tuple[Any, Any]] = {}
        for i, model in enumerate(self.models):
            blades = [b for b in range(N) if self.blade_model[b] == i]
            grid = psi_b[:, blades].T.ravel()
            J, cp = self._blade_terms(model, grid, states[i], coupled)
            for j, b in enumerate(blades):
                sl = slice(j * m, (j + 1) * m)
                terms[b] = (J[sl], _slice_coupling(cp, sl))
        bs = slice(N * n, ns)
        Tb = None
        if body is not None:
            Mb, Cb, Kb = (np.asarray(a, dtype=float) for a in body.matrices())
            Tb = np.asarray(body.hub_motion(), dtype=float)
            blocks.M[:, bs, bs] -= Mb
            blocks.C[:, bs, bs] -= Cb
            blocks.K[:, bs, bs] -= Kb
            blocks.K[:, bs, bs] += self._prestress(states, body, Tb, self._grid_mean(psi, terms))
        for b in range(N):
            J, cp = terms[b]
            rb = slice(b * n, (b + 1) * n)
            blocks.K[:, rb, rb] += J[:, :, :n]
            blocks.C[:, rb, rb] += J[:, :, n : 2 * n]
            blocks.M[:, rb, rb] += J[:, :, 2 * n :]
            if cp is None:
                continue
            frames = None
            if inflow is not None:
                frames = _inflow_frames(psi_b[:, b], ni)
                blocks.add_blade_inflow(cp, rb, n, *frames)
            if body is not None:
                blocks.add_blade_body(cp, rb, bs, n, psi_b[:, b], Tb, frames)
        return self._first_order(blocks, ns)

    def _first_order(self, blocks: _Blocks, ns: int) -> np.ndarray:
        """A(psi) of the second-order blocks (and the inflow states' equations)."""
        m = blocks.M.shape[0]
        A = np.zeros((m, self.n_states, self.n_states))
        A[:, :ns, ns : 2 * ns] = np.eye(ns)
        try:
            Minv = np.linalg.inv(blocks.M)
        except np.linalg.LinAlgError as exc:
            raise InputError(
                "the rotor's mass matrix is singular (a body coordinate without inertia, or a "
                "blade deflection beyond the equations' range)"
            ) from exc
        A[:, ns : 2 * ns, :ns] = -Minv @ blocks.K
        A[:, ns : 2 * ns, ns : 2 * ns] = -Minv @ blocks.C
        if self.inflow is not None:
            Mn, Ln = self._inflow_matrices
            Mni = np.linalg.inv(Mn)
            A[:, ns : 2 * ns, 2 * ns :] = -Minv @ blocks.E
            A[:, 2 * ns :, :ns] = Mni @ blocks.Fu
            A[:, 2 * ns :, ns : 2 * ns] = Mni @ blocks.Fud
            A[:, 2 * ns :, 2 * ns :] = Mni @ (blocks.Fn - np.linalg.inv(Ln))
        return A

    def mean_hub_loads(self, states: Sequence[Any] | None = None) -> np.ndarray:
        """The mean (over a revolution) of the blades' generalised hub loads in the fixed
        hub axes, (F_x, F_y, F_z, M_x, M_y, M_z): the steady loads the hub carries."""
        states = [None] * len(self.models) if states is None else list(states)
        samples = 1 if self.hover else 32
        psi = 2.0 * np.pi * np.arange(samples) / samples
        N = self.n_blades
        total = np.zeros(6)
        for i, model in enumerate(self.models):
            blades = [b for b in range(N) if self.blade_model[b] == i]
            pb = (psi[None, :] + 2.0 * np.pi * np.array(blades)[:, None] / N).ravel()
            z = (
                np.zeros((pb.size, 3 * model.n_dof))
                if states[i] is None
                else np.asarray(states[i](pb), dtype=float).reshape(pb.size, -1)
            )
            G = model.hub_coupling(pb, z).hub  # (m, 6) rotating components
            total += np.sum(np.einsum("mji,mj->mi", hub_rotation(pb), G), axis=0) / samples
        return total

    def _grid_mean(self, psi: np.ndarray, terms: dict) -> np.ndarray | None:
        """:meth:`mean_hub_loads` from the couplings just evaluated, when ``psi`` is a
        uniform grid over the revolution (the sampled systems' and the hover matrix's: the
        mean over it is the revolution's for every harmonic below the grid's Nyquist
        limit); None otherwise."""
        m = psi.size
        grid = psi[0] + 2.0 * np.pi * np.arange(m) / m
        if not (self.hover or m >= 32) or not np.allclose(psi, grid, rtol=0.0, atol=1e-12):
            return None
        total = np.zeros(6)
        for b in range(self.n_blades):
            cp = terms[b][1]
            total += np.einsum("mji,mj->i", hub_rotation(cp.psi), cp.hub) / m
        return total

    def _prestress(
        self,
        states: Sequence[Any] | None,
        body: Any,
        Tb: np.ndarray,
        F0: np.ndarray | None = None,
    ) -> np.ndarray:
        """The body's stiffness from the steady hub loads F0 (:meth:`mean_hub_loads`): their
        work on the second-order hub motion, sum_i F0_i H_i (``BodyModel.
        hub_motion_hessian``), and, for a body that turns without a yaw coordinate, the
        body-fixed anti-torque Q = -F0_z-moment that holds it in yaw (the tail rotor's):
        its virtual work Q (delta a_z - (a_x delta a_y - a_y delta a_x) / 2) on the shaft's
        rotation vector cancels the first-order roll-pitch coupling of the rotor's torque
        reaction (``docs/theory/rotor.md``, section 4)."""
        H = np.asarray(body.hub_motion_hessian(), dtype=float)
        rot = Tb[3:6]
        turns = not np.allclose(rot, 0.0)
        if not turns and not np.any(H):
            return np.zeros((Tb.shape[1], Tb.shape[1]))
        F0 = self.mean_hub_loads(states) if F0 is None else F0
        K = np.einsum("i,ijk->jk", F0, H)
        if turns and np.allclose(rot[2], 0.0):
            Q = -F0[5]
            G = np.zeros((3, 3))
            G[0, 1], G[1, 0] = 0.5 * Q, -0.5 * Q
            K = K + rot.T @ G @ rot
        return K

    # -- systems ---------------------------------------------------------------------------------
    def system(self, states: Sequence[Any] | None = None, samples: int | None = 64):
        """The rotating-frame perturbation system (period 2 pi) about ``states`` (see
        :meth:`coefficients`), Fourier-sampled on ``samples`` azimuths (a multiple of N:
        every blade's azimuth then lies on the same grid) or evaluated exactly (None)."""
        if samples is not None:
            samples = check_int("samples", samples, minimum=8)
            psi = 2.0 * np.pi * np.arange(samples) / samples
            return LinearPeriodicSystem.from_samples(
                self.coefficients(psi, states), name=f"rotor ({samples} samples)"
            )

        def A(psi):
            out = self.coefficients(psi, states)
            return out if np.ndim(psi) else out[0]

        return LinearPeriodicSystem(A, vectorized=True, name="rotor")

    def fixed_frame_system(self, states: Sequence[Any] | None = None, samples: int | None = 64):
        """The perturbation system in multiblade coordinates (period 2 pi; for identical
        blades the blade passage 2 pi / N repeats it, see :class:`Multiblade`)."""
        mb = self.multiblade
        if samples is not None:
            samples = check_int("samples", samples, minimum=8)
            psi = 2.0 * np.pi * np.arange(samples) / samples
            A = self.coefficients(psi, states)
            F = mb.constant_matrix(A, psi)
            return LinearPeriodicSystem.from_samples(
                F, name=f"rotor, fixed frame ({samples} samples)"
            )
        return mb.fixed_frame(self.system(states, None))

    def constant_matrix(self, states: Sequence[Any] | None = None) -> np.ndarray:
        """The fixed-frame matrix of identical blades in hover (constant coefficients: the
        rotating-frame matrix at psi = 0 transformed; any other azimuth gives the same)."""
        if not (self.identical and self.hover):
            raise InputError(
                "constant coefficients need identical blades in hover (mu = 0); use the "
                "Floquet analysis of the periodic system",
                parameter="mu",
            )
        return self.multiblade.constant_matrix(self.coefficients(np.array([0.0]), states)[0], 0.0)


class _Blocks:
    """The second-order rotor matrices on m azimuths: M q'' + C q' + K q + E nu = 0 for
    the blades and the body (ns coordinates), the inflow states' forcing Fu q + Fud q' +
    Fn nu (ni states); :meth:`Rotor.coefficients` adds each blade's terms."""

    def __init__(self, m: int, ns: int, ni: int) -> None:
        self.M = np.zeros((m, ns, ns))
        self.C = np.zeros((m, ns, ns))
        self.K = np.zeros((m, ns, ns))
        self.E = np.zeros((m, ns, ni))
        self.Fu = np.zeros((m, ni, ns))
        self.Fud = np.zeros((m, ni, ns))
        self.Fn = np.zeros((m, ni, ni))

    def add_blade_inflow(self, cp: Any, rb: slice, n: int, Lam: np.ndarray, R: np.ndarray):
        """Blade rows ``rb``: its inflow Jacobian and its loads' share of the inflow
        forcing."""
        self.E[:, rb] += cp.blade_inflow @ Lam
        ob = R @ cp.outputs_blade
        self.Fu[:, :, rb] += ob[:, :, :n]
        self.Fud[:, :, rb] += ob[:, :, n : 2 * n]
        self.Fn += R @ cp.outputs_inflow @ Lam

    def add_blade_body(
        self,
        cp: Any,
        rb: slice,
        bs: slice,
        n: int,
        pb: np.ndarray,
        Tb: np.ndarray,
        frames: tuple[np.ndarray, np.ndarray] | None,
    ):
        """Blade rows ``rb`` and body rows ``bs``: the hub motion in the blade's equations,
        the blade's hub loads in the body's (and in the inflow forcing when ``frames``)."""
        S0, S1, S2 = (hub_rotation(pb, d) @ Tb for d in (0, 1, 2))  # (m, 6, nb)
        H = cp.blade_hub
        H0, H1, H2 = H[:, :, :6], H[:, :, 6:12], H[:, :, 12:]
        self.K[:, rb, bs] += H0 @ S0 + H1 @ S1 + H2 @ S2
        self.C[:, rb, bs] += H1 @ S0 + 2.0 * H2 @ S1
        self.M[:, rb, bs] += H2 @ S0
        St = np.swapaxes(S0, 1, 2)  # (m, nb, 6): T^T S^T
        HB = cp.hub_blade
        self.K[:, bs, rb] += St @ HB[:, :, :n]
        self.C[:, bs, rb] += St @ HB[:, :, n : 2 * n]
        self.M[:, bs, rb] += St @ HB[:, :, 2 * n :]
        HH = cp.hub_hub
        A0, A1, A2 = HH[:, :, :6], HH[:, :, 6:12], HH[:, :, 12:]
        self.K[:, bs, bs] += St @ (A0 @ S0 + A1 @ S1 + A2 @ S2)
        self.C[:, bs, bs] += St @ (A1 @ S0 + 2.0 * A2 @ S1)
        self.M[:, bs, bs] += St @ (A2 @ S0)
        if frames is not None:
            Lam, R = frames
            self.E[:, bs] += St @ cp.hub_inflow @ Lam
            O = R @ cp.outputs_hub
            O0, O1 = O[:, :, :6], O[:, :, 6:12]
            self.Fu[:, :, bs] += O0 @ S0 + O1 @ S1
            self.Fud[:, :, bs] += O1 @ S0


def _inflow_frames(pb: np.ndarray, ni: int) -> tuple[np.ndarray, np.ndarray]:
    """(Lam, R) at a blade's azimuths pb: its inflow (l0, l1, l2) from the inflow states,
    and (C_T, C_1s, C_1c) from its (FZ, MX, MY)."""
    m = pb.size
    # l0 = nu_0, l1 = nu_s sin + nu_c cos, l2 = nu_s cos - nu_c sin (psi_m)
    Lam = np.zeros((m, 3, ni))
    Lam[:, 0, 0] = 1.0
    Lam[:, 1, 1], Lam[:, 1, 2] = np.sin(pb), np.cos(pb)
    Lam[:, 2, 1], Lam[:, 2, 2] = np.cos(pb), -np.sin(pb)
    # (C_T, C_1s, C_1c) from (FZ, MX, MY) of this blade
    R = np.zeros((m, 3, 3))
    R[:, 0, 0] = 1.0
    R[:, 1, 1], R[:, 1, 2] = np.cos(pb), -np.sin(pb)
    R[:, 2, 1], R[:, 2, 2] = -np.sin(pb), -np.cos(pb)
    return Lam, R


def _slice_coupling(cp: Any, sl: slice) -> Any:
    if cp is None:
        return None
    return attrs.evolve(cp, **{f.name: getattr(cp, f.name)[sl] for f in attrs.fields(type(cp))})
