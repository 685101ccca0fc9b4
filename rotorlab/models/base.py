"""The :class:`AeroelasticModel` interface: the one hook of a model and everything built on it.

An aeroelastic model is a second-order system in the modal coordinates q of a blade,

    G(q, q', q'', psi) = 0        (generalised forces: structure, inertia, aerodynamics,
                                   damping; affine in q''),

written in the seed paper's first-order form (Eqs. 17 and 26) with y = (q, q'):

    y' = Z(psi) + L(psi) y + N1(y, psi) + N2(y, y', psi).

The one hook a model implements is :meth:`AeroelasticModel.generalized_forces` (G and its
Jacobian dG/d(q, q', q'') on a grid of azimuths); everything else -- the full nonlinear
right-hand side, the k = 0 linear system (nonlinear terms deleted), the perturbation system
about a periodic response and the quasilinearization step of Eqs. 25-28 -- is built on it
here.

:class:`~rotorlab.models.galerkin.GalerkinBladeModel` (``rotorlab/models/galerkin.py``)
implements the hook with :class:`rotorlab.equations.Assembly`; its registered forms are
``cflt`` (coupled flap-lag-torsion), ``flap-lag`` (the same equations with the torsion
deleted, the GJ -> infinity limit) and ``flap``.

References
----------
Seed paper, sections 3.1 and 3.3 (Eqs. 17-31).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, ClassVar

import numpy as np

from rotorlab._checks import check_int
from rotorlab.errors import InputError, PluginError
from rotorlab.periodic import LinearPeriodicSystem

__all__ = ["FAMILIES", "AeroelasticModel"]

FAMILIES = ("flap", "lag", "torsion")


class AeroelasticModel(ABC):
    """A blade model with generalised forces G(q, q', q'', psi) (see module docstring).

    A model is an attrs class whose init fields are the inputs it is built from (the blade,
    the aerodynamics, the trim, the Lock number, the coupling R_C, the damping: declared
    with ``is_option=False``) and its options (:func:`rotorlab.option`); it implements
    :meth:`generalized_forces` and provides what the rest of rotorlab reads
    (:attr:`requires`, checked by the registry; the per-instance values are attrs fields
    with ``init=False`` set on construction, or properties):

    ``name`` (class attribute)
        The registry name, recorded in results and case files.
    ``families`` (class attribute)
        The mode families it has, a sub-tuple of ``("flap", "lag", "torsion")``
        (:attr:`has_torsion`).
    ``default_modes`` (class attribute)
        Mode counts used when none are given, one per family.
    ``counts``
        (N_F, N_L, N_T) of this instance (0 for a family it does not have).
    ``labels``
        One per modal coordinate, e.g. ``"lag 1"``.
    ``modal_frequencies``
        The uncoupled rotating frequency of each coordinate, per rev (labels exponents and
        resolves their frequencies).
    ``modal_masses``
        Generalised masses (the energy measure that labels exponents).

    and :meth:`mode_counts` (the check of a ``modes`` option, used before any model is
    built), :attr:`state_labels`, and optionally :meth:`blade_motion` (perfect matching).
    """

    name: ClassVar[str] = "model"
    families: ClassVar[tuple[str, ...]] = FAMILIES
    default_modes: ClassVar[tuple[int, ...]] = (2, 2, 2)
    #: What the rest of rotorlab reads from every model besides the hook (checked by the
    #: registry): attribute -> why.
    requires: ClassVar[dict[str, str]] = {
        "name": "the model's name, recorded in results and case files",
        "counts": "(N_F, N_L, N_T) of the instance: results, tables and the CLI",
        "labels": "one label per modal coordinate (e.g. 'lag 1'): labelled exponents",
        "modal_frequencies": "uncoupled rotating frequency per coordinate, per rev",
        "modal_masses": "generalised mass per coordinate (the labelling energy measure)",
    }
    labels: tuple[str, ...]
    counts: tuple[int, int, int]
    modal_frequencies: np.ndarray
    modal_masses: np.ndarray

    @property
    def has_torsion(self) -> bool:
        """True when the model has torsion modes."""
        return "torsion" in self.families

    @classmethod
    def mode_counts(cls, modes: Any) -> tuple[int, int, int]:
        """(N_F, N_L, N_T) of a ``modes`` option (a sequence of counts, one per family of
        :attr:`families`, or three; or ``"2,2,2"``), checked for this model: every family it
        has at least one mode, the others none.

        Raises
        ------
        InputError
            Naming what is wrong with ``modes``.
        """
        return _mode_counts(modes, families=cls.families, model=cls.name)

    def blade_motion(self, response: Any):
        """The blade motion of a periodic response, ``motion(x, psi) -> BladeMotion``: what
        :func:`rotorlab.trim.trim` (``motion=``) needs for "perfect matching" of the trim
        with the aeroelastic equilibrium.  A model that cannot give it leaves this default,
        which refuses by name."""
        raise PluginError(
            f"the aeroelastic model {self.name!r} ({type(self).__name__}) does not give the "
            "blade motion of its response (blade_motion), which perfect matching needs",
            model=self.name,
        )

    @property
    def n_dof(self) -> int:
        """Number of modal coordinates."""
        return len(self.labels)

    @property
    def n_aero_states(self) -> int:
        """Number of aerodynamic states r (0 for an aerodynamics without states, such as the
        quasi-steady one; ``docs/theory/aerodynamics.md`` section 6)."""
        return 0

    @property
    def n_states(self) -> int:
        """Number of first-order states y = (q, q', r)."""
        return 2 * self.n_dof + self.n_aero_states

    @property
    def state_labels(self) -> tuple[str, ...]:
        """Labels of y = (q, q', r): ``"flap 1"`` ... then ``"flap 1 rate"`` ..., then the
        aerodynamic states (``"aero 3.2"``: station 3, state 2)."""
        return self.labels + tuple(f"{lab} rate" for lab in self.labels) + self.aero_state_labels

    @property
    def aero_state_labels(self) -> tuple[str, ...]:
        """Labels of the aerodynamic states (none by default)."""
        return ()

    def state_equations(
        self, psi: np.ndarray, z: np.ndarray, r: np.ndarray, *, jacobian: bool = True
    ) -> dict[str, np.ndarray]:
        """The hook of a model with aerodynamic states: on a grid ``psi`` (m,), modal jets
        ``z`` (m, 3n) and states ``r`` (m, n_r), the generalised forces ``G`` (m, n) and the
        state rates ``E`` (m, n_r); with ``jacobian`` also ``J`` = dG/dz, ``G_r`` = dG/dr,
        ``E_z`` = dE/dz, ``E_r`` = dE/dr (``docs/theory/aerodynamics.md`` section 6)."""
        raise InputError(f"{type(self).__name__} has no aerodynamic states")

    def reference_states(self, psi: np.ndarray) -> np.ndarray:
        """The aerodynamic states of the k = 0 linearisation, (m, n_r)."""
        raise InputError(f"{type(self).__name__} has no aerodynamic states")

    # -- the hook -------------------------------------------------------------------------
    @abstractmethod
    def generalized_forces(
        self, psi: np.ndarray, z: np.ndarray, *, linear: bool = False, full_jacobian: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """G and dG/dz on a grid: ``psi`` (m,), ``z = (q, q', q'')`` (m, 3 n) -> ``G`` (m, n),
        ``J`` (m, n, 3 n).  With ``linear=True``, the linear part about z = 0 (forcing and
        Jacobian at the undeformed blade; G then is the forcing G(0)).  With
        ``full_jacobian=False`` only the q'' columns of J need be right (what
        :meth:`accelerations` uses)."""

    # -- optional hook: the blade on a moving hub ----------------------------------------------
    def hub_coupling(self, psi: Any, z: Any) -> Any:
        """The blade's hub-motion terms, hub loads and rotor outputs, linearised about the
        blade jets ``z = (q, q', q'')`` (m, 3n) at azimuths ``psi`` (m,) with the hub at rest
        and the inflow unperturbed: a :class:`rotorlab.equations.hub.HubCoupling`.

        Needed only on a moving hub (a body) or with dynamic inflow; a model without it
        still makes a rotor on a fixed hub (:mod:`rotorlab.rotor`).

        Raises
        ------
        PluginError
            The default: this model does not provide the hook.
        """
        raise PluginError(
            f"the aeroelastic model {type(self).__name__} ({self.name!r}) has no hub coupling "
            "(AeroelasticModel.hub_coupling): it can make a rotor on a fixed hub without "
            "dynamic inflow, not one on a body or with inflow states",
            model=self.name,
        )

    # -- second-order pieces ----------------------------------------------------------------
    def _grid(self, psi: Any) -> np.ndarray:
        arr = np.atleast_1d(np.asarray(psi, dtype=float))
        if arr.ndim != 1 or not np.all(np.isfinite(arr)):
            raise InputError(f"psi must be finite azimuths (rad), got {psi!r}")
        return arr

    def accelerations(
        self, psi: Any, q: np.ndarray, qd: np.ndarray, r: np.ndarray | None = None
    ) -> np.ndarray:
        """q'' from G(q, q', q'', r) = 0 (affine in q''): (m, n) for (m, n) inputs (``r``
        (m, n_r) the aerodynamic states of a model that has them).

        Raises
        ------
        InputError
            When the generalised mass matrix dG/dq'' is singular (a deflection beyond the
            range of the moderate-deflection equations).
        """
        psi = self._grid(psi)
        n = self.n_dof
        q = np.asarray(q, dtype=float).reshape(psi.size, n)
        qd = np.asarray(qd, dtype=float).reshape(psi.size, n)
        z = np.concatenate([q, qd, np.zeros_like(q)], axis=1)
        G, J = self.generalized_forces(psi, z, full_jacobian=False)
        if self.n_aero_states:
            if r is None:
                raise InputError("accelerations: this model's loads need its aerodynamic states r")
            G = G + self.state_equations(psi, z, r, jacobian=False)["G"]
        M = J[:, :, 2 * n :]
        try:
            return -np.linalg.solve(M, G[..., None])[..., 0]
        except np.linalg.LinAlgError as exc:
            raise InputError(
                "the generalised mass matrix is singular at this state: the deflections are "
                "beyond the moderate-deflection equations' range",
                max_state=float(np.max(np.abs(z))),
            ) from exc

    def rhs(self, psi: Any, y: np.ndarray) -> np.ndarray:
        """The full nonlinear first-order equations y' = F(psi, y), y = (q, q', r).

        ``psi`` scalar with ``y`` (2n,) gives (2n,); ``psi`` (m,) with ``y`` (m, 2n) gives
        (m, 2n).
        """
        scalar = np.ndim(psi) == 0
        psi_a = self._grid(psi)
        n = self.n_dof
        Y = np.asarray(y, dtype=float).reshape(psi_a.size, self.n_states)
        if self.n_aero_states:
            r = Y[:, 2 * n :]
            z = np.concatenate([Y[:, : 2 * n], np.zeros((psi_a.size, n))], axis=1)
            qdd = self.accelerations(psi_a, Y[:, :n], Y[:, n : 2 * n], r)
            E = self.state_equations(psi_a, z, r, jacobian=False)["E"]
            out = np.concatenate([Y[:, n : 2 * n], qdd, E], axis=1)
        else:
            qdd = self.accelerations(psi_a, Y[:, :n], Y[:, n:])
            out = np.concatenate([Y[:, n:], qdd], axis=1)
        return out[0] if scalar else out

    def _first_order(self, G: np.ndarray, J: np.ndarray, z: np.ndarray):
        """A (m, 2n, 2n) and f (m, 2n) of the Newton linearisation about z: the linear
        periodic system whose solution is the next quasilinearization iterate (Eqs. 25-28)."""
        m, n = G.shape
        K, C, M = J[:, :, :n], J[:, :, n : 2 * n], J[:, :, 2 * n :]
        Minv = np.linalg.inv(M)
        A = np.zeros((m, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n] = -Minv @ K
        A[:, n:, n:] = -Minv @ C
        # G(z) + J (z_new - z) = 0  ->  q''_new = -M^-1 [G - J z + K q_new + C q'_new]
        r = G - np.einsum("mij,mj->mi", J, z)
        f = np.zeros((m, 2 * n))
        f[:, n:] = -np.einsum("mij,mj->mi", Minv, r)
        return A, f

    def _first_order_states(self, d: dict, z: np.ndarray, r: np.ndarray):
        """A (m, N, N) and f (m, N) of the Newton linearisation about (z, r) for a model with
        aerodynamic states (``docs/theory/aerodynamics.md`` section 6, (S4)); ``d`` holds
        G, J (structure and aerodynamics), G_r, E, E_z, E_r at (z, r)."""
        G, J = d["G"], d["J"]
        m, n = G.shape
        nr = self.n_aero_states
        N = 2 * n + nr
        K, C, M = J[:, :, :n], J[:, :, n : 2 * n], J[:, :, 2 * n :]
        Minv = np.linalg.inv(M)
        A = np.zeros((m, N, N))
        A[:, :n, n : 2 * n] = np.eye(n)
        A[:, n : 2 * n, :n] = -Minv @ K
        A[:, n : 2 * n, n : 2 * n] = -Minv @ C
        A[:, n : 2 * n, 2 * n :] = -Minv @ d["G_r"]
        A[:, 2 * n :, : 2 * n] = d["E_z"][:, :, : 2 * n]
        A[:, 2 * n :, 2 * n :] = d["E_r"]
        f = np.zeros((m, N))
        res = G - np.einsum("mij,mj->mi", J, z) - np.einsum("mij,mj->mi", d["G_r"], r)
        f[:, n : 2 * n] = -np.einsum("mij,mj->mi", Minv, res)
        f[:, 2 * n :] = (
            d["E"] - np.einsum("mij,mj->mi", d["E_z"], z) - np.einsum("mij,mj->mi", d["E_r"], r)
        )
        return A, f

    def _state_terms(self, psi: np.ndarray, z: np.ndarray, r: np.ndarray, *, linear: bool):
        """G, J of the structure (``generalized_forces``, which for a model with aerodynamic
        states leaves the aerodynamics out) plus the aerodynamic-state terms, summed."""
        G, J = self.generalized_forces(psi, z, linear=linear)
        d = self.state_equations(psi, z, r)
        d["G"] = G + d["G"]
        d["J"] = J + d["J"]
        return d

    # -- linear periodic systems -------------------------------------------------------------
    def linear_system(self, samples: int | None = None):
        """The k = 0 system y' = Z(psi) + L(psi) y: every nonlinear term deleted (linearised
        about the undeformed blade at the trim pitch), as a vectorised
        :class:`~rotorlab.periodic.LinearPeriodicSystem`.

        Parameters
        ----------
        samples : int, optional
            Evaluate the coefficients only on ``samples`` equally spaced azimuths and
            interpolate them by their Fourier series (``LinearPeriodicSystem.from_samples``):
            much cheaper for solvers that ask for many azimuths, accurate to the decay of
            the coefficients' harmonics (``docs/validation/equations.md`` records it: 64
            samples change the paper cases' exponents by < 2e-10 and their responses by
            < 4e-8).  Default: exact evaluation at every azimuth asked for.
        """
        n = self.n_dof

        def compute(arr):
            z = np.zeros((arr.size, 3 * n))
            if self.n_aero_states:
                r = self.reference_states(arr)
                return self._first_order_states(self._state_terms(arr, z, r, linear=True), z, r)
            G, J = self.generalized_forces(arr, z, linear=True)
            return self._first_order(G, J, z)

        return self._system(compute, samples, f"{self.name} k = 0")

    def _system(self, compute, samples: int | None, name: str):
        if samples is not None:
            N = check_int("samples", samples, minimum=8)
            psi = 2 * np.pi * np.arange(N) / N
            A, f = compute(psi)
            return LinearPeriodicSystem.from_samples(A, f, name=f"{name} ({N} samples)")
        cache = _GridCache()

        def coeffs(psi):
            arr = self._grid(psi)
            return cache.get(arr, lambda: compute(arr))

        def A(psi):
            out = coeffs(psi)[0]
            return out if np.ndim(psi) else out[0]

        def f(psi):
            out = coeffs(psi)[1]
            return out if np.ndim(psi) else out[0]

        return LinearPeriodicSystem(A, f, vectorized=True, name=name)

    def _state_on(self, response: Any, psi: np.ndarray, rates: Any = None) -> np.ndarray:
        """z = (q, q', q'') of a periodic response at azimuths ``psi``."""
        n = self.n_dof
        Y = np.asarray(response(psi), dtype=float).reshape(psi.size, self.n_states)
        y, r = Y[:, : 2 * n], Y[:, 2 * n :]
        if rates is not None:
            qdd = np.asarray(rates(psi), dtype=float).reshape(psi.size, -1)[:, n : 2 * n]
        else:
            qdd = self.accelerations(psi, y[:, :n], y[:, n:], r if r.size else None)
        z = np.concatenate([y, qdd], axis=1)
        return (z, r) if self.n_aero_states else z

    def quasilinear_system(self, response: Any, rates: Any = None, samples: int | None = None):
        """The linear periodic system of one quasilinearization step about ``response``
        (Eqs. 25-28): y' = A^k(psi) y + f^k(psi).

        Parameters
        ----------
        response : callable
            y^k(psi) -> (m, 2n) (e.g. a :class:`~rotorlab.periodic.PeriodicResponse`).
        rates : callable, optional
            y^k'(psi); default: q'' from the nonlinear equations at (q, q') of the response.
        samples : int, optional
            Fourier-sampled coefficients, as in :meth:`linear_system`.
        """

        def compute(arr):
            if self.n_aero_states:
                z, r = self._state_on(response, arr, rates)
                return self._first_order_states(self._state_terms(arr, z, r, linear=False), z, r)
            z = self._state_on(response, arr, rates)
            G, J = self.generalized_forces(arr, z)
            return self._first_order(G, J, z)

        return self._system(compute, samples, f"{self.name} quasilinear step")

    def linearized_about(self, response: Any, rates: Any = None, samples: int | None = None):
        """The perturbation system Delta y' = A(psi) Delta y about a periodic response
        (Eqs. 30-31), as a homogeneous :class:`~rotorlab.periodic.LinearPeriodicSystem`."""
        return self.quasilinear_system(response, rates, samples).homogeneous()

    # -- the seed's first-order form ------------------------------------------------------------
    def first_order_terms(self, psi: Any, y: np.ndarray, yp: np.ndarray) -> dict[str, np.ndarray]:
        """Z, L y, N1, N2 of Eq. 26 and the Jacobians dN1/dy, dN2/dy, dN2/dy' at one azimuth.

        With M0 = dG/dq'' at the undeformed blade and G_L the linear part of G:
        Z + L y = (q', -M0^-1 G_L(q, q', 0)), N1 = (0, -M0^-1 [G(q, q', 0) - G_L(q, q', 0)]),
        N2 = (0, -M0^-1 [G(q, q', q'') - G(q, q', 0) - M0 q'']), q'' taken from y'.
        """
        psi_a = self._grid(psi)
        if psi_a.size != 1:
            raise InputError("first_order_terms takes one azimuth")
        if self.n_aero_states:
            raise InputError(
                "first_order_terms is the seed's Eq. 26 split of a model without aerodynamic "
                "states; this model's aerodynamics has states (use rhs and the systems)"
            )
        n = self.n_dof
        y = np.asarray(y, dtype=float).ravel()
        yp = np.asarray(yp, dtype=float).ravel()
        q, qd, qdd = y[:n], y[n:], yp[n:]
        zero = np.zeros((1, 3 * n))
        G0, J0 = self.generalized_forces(psi_a, zero, linear=True)
        M0inv = np.linalg.inv(J0[0][:, 2 * n :])
        z0 = np.concatenate([q, qd, np.zeros(n)])[None, :]
        z1 = np.concatenate([q, qd, qdd])[None, :]
        Ga, Ja = self.generalized_forces(psi_a, z0)
        Gb, Jb = self.generalized_forces(psi_a, z1)
        lin = G0[0] + J0[0][:, : 2 * n] @ y
        out = {}
        out["Z"] = np.concatenate([np.zeros(n), -M0inv @ G0[0]])
        Lmat = np.zeros((2 * n, 2 * n))
        Lmat[:n, n:] = np.eye(n)
        Lmat[n:, :] = -M0inv @ J0[0][:, : 2 * n]
        out["L"] = Lmat
        out["N1"] = np.concatenate([np.zeros(n), -M0inv @ (Ga[0] - lin)])
        out["N2"] = np.concatenate(
            [np.zeros(n), -M0inv @ (Gb[0] - Ga[0] - J0[0][:, 2 * n :] @ qdd)]
        )
        dN1 = np.zeros((2 * n, 2 * n))
        dN1[n:, :] = -M0inv @ (Ja[0][:, : 2 * n] - J0[0][:, : 2 * n])
        dN2 = np.zeros((2 * n, 2 * n))
        dN2[n:, :] = -M0inv @ (Jb[0][:, : 2 * n] - Ja[0][:, : 2 * n])
        dN2p = np.zeros((2 * n, 2 * n))
        dN2p[n:, n:] = -M0inv @ (Jb[0][:, 2 * n :] - J0[0][:, 2 * n :])
        out["dN1_dy"], out["dN2_dy"], out["dN2_dyp"] = dN1, dN2, dN2p
        return out


class _GridCache:
    """The coefficients of a periodic system on the few azimuth grids a solver asks for
    (step midpoints, response nodes ...), so no grid is evaluated twice."""

    def __init__(self, maxsize: int = 6) -> None:
        self.maxsize = maxsize
        self._store: dict[bytes, Any] = {}

    def get(self, psi: np.ndarray, compute) -> Any:
        key = psi.tobytes()
        if key in self._store:
            value = self._store.pop(key)
        else:
            value = compute()
            if len(self._store) >= self.maxsize:
                self._store.pop(next(iter(self._store)))
        self._store[key] = value
        return value


def _mode_counts(
    modes: Any, *, families: tuple[str, ...] = FAMILIES, model: str = "model"
) -> tuple[int, int, int]:
    """(N_F, N_L, N_T) of ``modes`` for a model with mode ``families`` (see
    :meth:`AeroelasticModel.mode_counts`)."""
    names = ", ".join(f"N_{f[0].upper()}" for f in families)
    if isinstance(modes, str):
        parts: list[Any] = modes.split(",")
    else:
        try:
            parts = list(modes)
        except TypeError:
            raise InputError(
                f"modes must be mode counts ({names}), got {modes!r}", parameter="modes"
            ) from None
    if len(parts) == len(families) and len(parts) != 3:
        given = dict(zip(families, parts, strict=True))
        parts = [given.get(f, 0) for f in FAMILIES]
    if len(parts) != 3:
        raise InputError(
            f"modes: expected {len(families)} mode counts ({names}) for the {model} model, "
            f"got {modes!r}",
            parameter="modes",
        )
    out = []
    for fam, v in zip(FAMILIES, parts, strict=True):
        if isinstance(v, str):
            try:
                v = int(v.strip())
            except ValueError:
                raise InputError(
                    f"modes: the {fam} count must be an integer, got {v!r}", parameter="modes"
                ) from None
        out.append(check_int(f"modes ({fam} count)", v, minimum=0))
    counts = dict(zip(FAMILIES, out, strict=True))
    absent = [f for f in FAMILIES if f not in families and counts[f] != 0]
    if absent:
        raise InputError(
            f"modes: the {model} model has no {' or '.join(absent)} modes, got "
            + ", ".join(f"N_{f[0].upper()} = {counts[f]}" for f in absent),
            parameter="modes",
        )
    empty = [f for f in families if counts[f] < 1]
    if empty:
        raise InputError(
            f"modes: the {model} model needs at least one mode per family ({names}), got "
            f"{tuple(counts[f] for f in families)}",
            parameter="modes",
        )
    return out[0], out[1], out[2]
