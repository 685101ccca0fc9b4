"""The Galerkin blade models: :class:`GalerkinBladeModel` implements the one hook of
:class:`~rotorlab.models.base.AeroelasticModel` with :class:`rotorlab.equations.Assembly`;
its registered forms are ``cflt`` (coupled flap-lag-torsion), ``flap-lag`` (the same
equations with the torsion deleted, the GJ -> infinity limit) and ``flap`` (the flapping
blade alone).

References
----------
Seed paper, sections 3.1 and 3.3 (Eqs. 17-31).
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.aero.base import Aerodynamics, BladeMotion, check_load_derivatives
from rotorlab.aero.geometry import SpanGeometry
from rotorlab.blade.base import Blade
from rotorlab.equations.aero_states import AeroStates
from rotorlab.equations.assembly import Assembly
from rotorlab.equations.hub import HubAssembly
from rotorlab.errors import InputError
from rotorlab.inflow import get_inflow
from rotorlab.models.base import FAMILIES, AeroelasticModel
from rotorlab.parameters import ModalDamping

__all__ = ["CoupledFlapLagTorsion", "Flap", "FlapLag", "GalerkinBladeModel"]


@attrs.define(slots=False, eq=False, repr=False, kw_only=True)
class GalerkinBladeModel(AeroelasticModel):
    """The moderate-deflection flap-lag-torsion equations of a hingeless blade, reduced by
    Galerkin's method over its rotating modes (:mod:`rotorlab.equations`).

    Parameters
    ----------
    blade : Blade
        The blade (sections, hub offset, precone).
    aerodynamics : Aerodynamics
        Sectional loads (the case's, normally).
    trim : TrimResult
        The trim state: advance ratio, control pitch, inflow.
    n_blades, lock_number, coupling : float
        Rotor parameters (:class:`rotorlab.parameters.RotorParameters`); n_blades does not
        enter the isolated-blade equations.
    damping : ModalDamping
        Viscous damping per mode (fraction of critical).
    modes : tuple of int
        (N_F, N_L, N_T); each >= 1 for ``cflt`` (N_T = 0 for ``flap-lag``).
    basis : int
        Non-rotating functions per family in the modes' Galerkin solution (paper: 5).
    inflow : InflowModel, optional
        Replace the trim's inflow distribution (its constants are recomputed for the trim's
        C_T and alpha_R); default the trim's.
    quadrature : int
        Structural span quadrature points.
    aero_points : tuple of int
        Gauss points per azimuth on the reversed-flow, main and tip pieces of the span.
    check_aerodynamics : bool
        Probe the aerodynamics' derivatives (complex-step safety, or an analytic
        ``load_derivatives``) against a central difference on construction.
    spin : float
        Rotor speed over the nominal speed (1 in every analysis; 0 gives the non-rotating
        beam of the invariance tests).
    """

    name: ClassVar[str] = "galerkin"

    # -- the inputs (from the case and the trim) ----------------------------------------------
    blade: Any = option(kind="part", is_option=False, doc="the blade (a Blade)")
    aerodynamics: Any = option(kind="part", is_option=False, doc="the sectional aerodynamics")
    trim: Any = option(None, kind="part", is_option=False, doc="the trim state")
    lock_number: float = option(
        kind="number", low=0.0, high=1000.0, is_option=False, doc="Lock number gamma"
    )
    coupling: float = option(
        1.0, low=0.0, high=1.0, is_option=False, doc="elastic coupling constant R_C"
    )
    damping: Any = option(None, kind="any", is_option=False, doc="modal damping (ModalDamping)")
    # -- the options --------------------------------------------------------------------------
    modes: Any = option(
        None,
        kind="any",
        doc="mode counts, one per family of the model (default: the model's default_modes)",
    )
    basis: int = option(
        5, kind="integer", low=1, high=40, doc="non-rotating functions of the modes' Galerkin"
    )
    inflow: Any = option(
        None, kind="part", doc="an inflow model replacing the trim's distribution (optional)"
    )
    quadrature: int = option(
        96, kind="integer", low=4, high=4096, doc="structural span quadrature points"
    )
    aero_points: tuple[int, ...] = option(
        (8, 14, 6),
        kind="integers",
        low=1,
        high=1000,
        doc="Gauss points on the reversed-flow, main and tip pieces of the span",
    )
    check_aerodynamics: bool = option(
        True, kind="bool", doc="probe the aerodynamics for complex-step safety"
    )
    spin: float = option(1.0, low=0.0, high=10.0, doc="rotor speed over the nominal speed")
    aero_stations: int = option(
        8, kind="integer", low=1, high=256, doc="span stations of the aerodynamic states"
    )
    # -- built on construction --------------------------------------------------------------
    counts: tuple[int, int, int] = attrs.field(init=False)
    labels: tuple[str, ...] = attrs.field(init=False)
    modal_frequencies: np.ndarray = attrs.field(init=False)
    modal_masses: np.ndarray = attrs.field(init=False)
    rotating_modes: Any = attrs.field(init=False)
    inflow_state: Any = attrs.field(init=False)
    load_factor: float = attrs.field(init=False)
    assembly: Any = attrs.field(init=False)
    aero_states: Any = attrs.field(init=False)

    def __attrs_post_init__(self) -> None:
        blade, aerodynamics, trim = self.blade, self.aerodynamics, self.trim
        if not isinstance(blade, Blade):
            raise InputError(f"blade must be a rotorlab.blade.Blade, got {blade!r}")
        if not isinstance(aerodynamics, Aerodynamics):
            raise InputError(
                f"aerodynamics must be a rotorlab.aero.Aerodynamics, got {aerodynamics!r}"
            )
        if trim is None:
            raise InputError(
                "trim is missing: the model needs a trim result (rotorlab.trim.trim(...)) for "
                "the advance ratio, the control pitch and the inflow",
                parameter="trim",
            )
        for attr in ("mu", "pitch", "inflow_state"):
            if not hasattr(trim, attr):
                raise InputError(
                    f"trim must be a rotorlab.trim.TrimResult (it has no {attr!r}), got {trim!r}",
                    parameter="trim",
                )
        counts = self.mode_counts(self.default_modes if self.modes is None else self.modes)
        basis = self.basis
        for fam, k in zip(FAMILIES, counts, strict=True):
            if k > basis:
                raise InputError(
                    f"modes: {k} {fam} modes requested but the Galerkin basis has only "
                    f"{basis} functions (raise basis= or lower the count)",
                    parameter="modes",
                )
        if self.damping is None:
            self.damping = ModalDamping()
        if not isinstance(self.damping, ModalDamping):
            raise InputError(f"damping must be a ModalDamping, got {self.damping!r}")
        self.counts = counts
        rm = blade.rotating_modes(*counts, basis=basis)
        self.rotating_modes = rm
        eta = np.concatenate([self.damping.of(f, k) for f, k in zip(FAMILIES, counts, strict=True)])
        geometry = SpanGeometry(blade)
        inflow_fn = trim.inflow_state if self.inflow is None else _inflow_state(self.inflow, trim)
        self.inflow_state = inflow_fn
        # rho_A a b_ref R / m0 = gamma I_b / 2, I_b = int_0^l m x0^2 dx0 about the root
        I_b = blade.flap_inertia()
        self.load_factor = 0.5 * self.lock_number * I_b
        self.assembly = Assembly(
            rm,
            aerodynamics=aerodynamics,
            geometry=geometry,
            load_factor=self.load_factor,
            coupling=self.coupling,
            mu=float(trim.mu),
            inflow=inflow_fn,
            pitch=trim.pitch,
            damping=eta,
            quadrature=self.quadrature,
            aero_points=self.aero_points,
            spin=self.spin,
        )
        self.labels = tuple(
            f"{fam} {i + 1}" for fam, k in zip(FAMILIES, counts, strict=True) for i in range(k)
        )
        self.modal_frequencies = self.assembly.modal_frequencies.copy()
        self.modal_masses = np.concatenate(
            [np.diag(rm[f].integrals.mass) for f, k in zip(FAMILIES, counts, strict=True)]
        )
        self.aero_states = None
        if int(getattr(aerodynamics, "n_states", 0)) > 0:
            self.aero_states = AeroStates(self.assembly, self.aero_stations)
        if self.check_aerodynamics and self.lock_number > 0:
            check_load_derivatives(aerodynamics)

    @property
    def n_aero_states(self) -> int:
        return 0 if self.aero_states is None else self.aero_states.n_r

    @property
    def aero_state_labels(self) -> tuple[str, ...]:
        if self.aero_states is None:
            return ()
        st = self.aero_states
        return tuple(f"aero {s + 1}.{k + 1}" for s in range(st.S) for k in range(st.n_a))

    def state_equations(self, psi, z, r, *, jacobian: bool = True):
        psi = self._grid(psi)
        return self.aero_states.equations(psi, z, r, jacobian=jacobian)

    def reference_states(self, psi):
        psi = self._grid(psi)
        return self.aero_states.reference_states(psi).reshape(psi.size, -1)

    @property
    def mu(self) -> float:
        return float(self.trim.mu)

    def blade_motion(self, response: Any):
        """The blade motion of a periodic response as ``motion(x, psi) -> BladeMotion``
        (x span stations, psi azimuths, broadcast): what ``rotorlab.trim.trim(motion=...)``
        needs for "perfect matching" of the trim with the aeroelastic equilibrium."""
        a = self.assembly
        n = self.n_dof

        def motion(x, psi):
            x = np.asarray(x, dtype=float)
            psi = np.asarray(psi, dtype=float)
            shape = np.broadcast_shapes(x.shape, psi.shape)
            xb = np.broadcast_to(x, shape)
            pb = np.broadcast_to(psi, shape)
            # the response on the distinct azimuths, the shapes on the stations
            ps, inv = np.unique(pb, return_inverse=True)
            y = np.asarray(response(ps)).reshape(ps.size, -1)[:, : 2 * n][inv.reshape(shape)]
            shapes = a._shapes(xb)

            def field(f, k, rate):
                o = (n if rate else 0) + a.offsets[f]
                return np.einsum("...i,...i->...", shapes[(f, k)], y[..., o : o + a.counts[f]])

            return BladeMotion(
                w=field("w", 0, False),
                w_x=field("w", 1, False),
                w_dot=field("w", 0, True),
                v=field("v", 0, False),
                v_x=field("v", 1, False),
                v_dot=field("v", 0, True),
                phi=field("p", 0, False),
                phi_dot=field("p", 0, True),
            )

        return motion

    def hub_coupling(self, psi: Any, z: Any) -> Any:
        """See :meth:`AeroelasticModel.hub_coupling` (:class:`rotorlab.equations.hub.
        HubAssembly` over this model's assembly)."""
        hub = self.__dict__.get("_hub_assembly")
        if hub is None:
            lfs = float(self.trim.mu) * math.tan(float(getattr(self.trim, "alpha_R", 0.0)))
            hub = HubAssembly(
                self.assembly,
                lift_slope=float(self.aerodynamics.lift_slope),
                free_stream_inflow=lfs,
            )
            self.__dict__["_hub_assembly"] = hub
        psi = self._grid(psi)
        return hub.coupling(psi, np.asarray(z, dtype=float).reshape(psi.size, 3 * self.n_dof))

    def generalized_forces(self, psi, z, *, linear: bool = False, full_jacobian: bool = True):
        psi = self._grid(psi)
        z = np.asarray(z, dtype=float).reshape(psi.size, 3 * self.n_dof)
        if self.aero_states is not None:
            # the aerodynamics, with its states, comes from state_equations
            a = self.assembly
            n = self.n_dof
            if linear:
                G, J = a.structural(psi)
                J = J.copy()
            else:
                G, J = a.structural(psi, z)
            J[:, np.arange(n), n + np.arange(n)] -= a.damping_coefficients
            return G + a.damping_force(np.zeros_like(z) if linear else z), J
        if linear:
            a = self.assembly
            F, K = a.structural(psi)
            Ga, Ja = a.aero_jacobian(psi, np.zeros_like(z))
            J = K + Ja
            n = self.n_dof
            J[:, np.arange(n), n + np.arange(n)] -= a.damping_coefficients
            return F + Ga, J
        return self.assembly.forces(psi, z, aero_jacobian=full_jacobian)

    def __repr__(self) -> str:
        nf, nl, nt = self.counts
        return (
            f"<{type(self).__name__} {self.name!r} modes=({nf}, {nl}, {nt}) mu={self.mu:.4g} "
            f"gamma={self.lock_number:.4g}>"
        )


@attrs.define(slots=False, eq=False, repr=False, kw_only=True)
class CoupledFlapLagTorsion(GalerkinBladeModel):
    """Coupled flap-lag-torsion (``cflt``): N_F, N_L, N_T >= 1 rotating modes."""

    name: ClassVar[str] = "cflt"


@attrs.define(slots=False, eq=False, repr=False, kw_only=True)
class FlapLag(GalerkinBladeModel):
    """Flap-lag (``flap-lag``): the same equations with the torsion deleted (phi = 0), the
    GJ -> infinity limit of ``cflt``; ``modes`` = (N_F, N_L) or (N_F, N_L, 0)."""

    name: ClassVar[str] = "flap-lag"
    families: ClassVar[tuple[str, ...]] = ("flap", "lag")
    default_modes: ClassVar[tuple[int, ...]] = (2, 2)


class Flap(GalerkinBladeModel):
    """Flap (``flap``): the flapping blade alone (v = phi = 0), the limit of stiff lag and
    torsion -- the trim's blade, and the classic flap-inflow rotor of dynamic-inflow
    studies; ``modes`` = (N_F,) or (N_F, 0, 0)."""

    name: ClassVar[str] = "flap"
    families: ClassVar[tuple[str, ...]] = ("flap",)
    default_modes: ClassVar[tuple[int, ...]] = (2,)


def _inflow_state(inflow: Any, trim: Any):
    model = get_inflow(inflow)
    return model.solve(float(trim.mu), float(trim.alpha_R), float(trim.C_T))
