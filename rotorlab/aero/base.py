"""The :class:`Aerodynamics` interface: sectional loads for given section flow.

A model implements one hook, :meth:`Aerodynamics.loads`, which maps the flow seen by a
blade section (:class:`SectionFlow`: velocities, pitch, pitch rate, geometry) to the
sectional loads (:class:`SectionalLoads`).  The kinematics -- how the velocities follow
from the flight condition, the inflow and the blade's deflections -- belong to the caller:
the trim uses the seed paper's Eqs. 8-9 (:meth:`Aerodynamics.sectional_loads`), the
equations of motion their second-order deformed-blade kinematics
(:mod:`rotorlab.equations`).  So a researcher's aerodynamics plugin (a stall model, a
different pitch-rate term) changes every analysis without editing any of them.

Normalisation (``docs/theory/inflow_aero_trim.md`` section 2): velocities by Omega R,
lengths by R, forces per unit length by rho_A a b (Omega R)^2 (b the local semichord, a the
lift-curve slope), moments per unit length by rho_A a b (Omega R)^2 R.  In the blade
equations (masses by m0) the loads are multiplied by rho_A a b_ref R / m0 = gamma I_b /
(2 m0 R^3) (= gamma / 6 for a uniform blade) and by the chord ratio b / b_ref.

Derivatives: the equations of motion need the loads' derivatives with respect to the flow
variables (:meth:`Aerodynamics.load_derivatives`).  By default they are taken by the
complex-step method (exact to round-off, no derivatives to write); a model may override the
hook with its analytic derivatives (the quasi-steady model does).  A model that keeps the
default must accept complex velocity, pitch and rate arrays and be analytic in them: use
numpy arithmetic, ``np.where`` with masks computed from real parts, and avoid ``abs``,
``np.real``, ``np.maximum``/``np.clip`` of complex values (use ``np.where(z.real > c, z, c)``
instead).  Either way the derivatives are probed against a central difference when a model
is built, and a model whose derivatives are wrong (not complex-safe, or a wrong analytic
override) is refused with a :class:`~rotorlab.errors.PluginError` that says so.
"""

from __future__ import annotations

import weakref
from abc import ABC, abstractmethod
from typing import Any, ClassVar

import attrs
import numpy as np
from numpy.typing import ArrayLike

from rotorlab.errors import InputError, PluginError

__all__ = [
    "CS_STEP",
    "FLOW_VARIABLES",
    "LOAD_NAMES",
    "Aerodynamics",
    "BladeMotion",
    "SectionFlow",
    "SectionalLoads",
    "trim_section_flow",
    "ProbeCache",
    "check_load_derivatives",
    "probe_load_derivatives",
]

#: The loads of :class:`SectionalLoads` that enter the equations of motion, in the row order
#: of :meth:`Aerodynamics.load_derivatives`.
LOAD_NAMES = ("p_z", "p_y", "q_x")
#: The flow variables of :class:`SectionFlow` the loads depend on, in the column order of
#: :meth:`Aerodynamics.load_derivatives`.
FLOW_VARIABLES = ("U_T", "U_P", "U_R", "theta", "theta_dot")
#: Complex-step increment (any value far below the round-off of the real part works).
CS_STEP = 1e-30


_FLOAT = np.dtype(float)


def _arr(value: Any) -> np.ndarray:
    """An array of float, or of complex when the value is complex (complex step)."""
    arr = np.asarray(value)
    # (the dtype tests first: most values already are float or complex arrays)
    if arr.dtype == _FLOAT or arr.dtype.kind == "c":
        return arr
    return np.asarray(arr, dtype=float)


def broadcast_view(value: Any, shape: tuple) -> np.ndarray:
    """``np.broadcast_to(value, shape)``: a read-only view of ``value`` with ``shape``,
    without broadcast_to's cost when ``value`` is an array of that shape already (the
    loads' usual case)."""
    if isinstance(value, np.ndarray) and value.shape == shape:
        out = value.view()
        out.flags.writeable = False
        return out
    return np.broadcast_to(value, shape)


def common_shape(*shapes: tuple) -> tuple:
    """``np.broadcast_shapes(*shapes)``, the first shape itself when all are equal."""
    first = shapes[0]
    if all(s == first for s in shapes[1:]):
        return tuple(first)
    return np.broadcast_shapes(*shapes)


@attrs.frozen(kw_only=True)
class BladeMotion:
    """Elastic blade motion at the load points, nondimensional (broadcastable arrays).

    Attributes
    ----------
    w, w_x, w_dot : array_like
        Flap displacement w/R (positive up), slope dw/dx and rate dw/dpsi.
    v, v_x, v_dot : array_like
        Lag displacement v/R (positive toward the leading edge), slope and rate.
    phi, phi_dot : array_like
        Elastic twist (rad, nose up) and its rate.
    """

    w: Any = attrs.field(default=0.0, converter=_arr)
    w_x: Any = attrs.field(default=0.0, converter=_arr)
    w_dot: Any = attrs.field(default=0.0, converter=_arr)
    v: Any = attrs.field(default=0.0, converter=_arr)
    v_x: Any = attrs.field(default=0.0, converter=_arr)
    v_dot: Any = attrs.field(default=0.0, converter=_arr)
    phi: Any = attrs.field(default=0.0, converter=_arr)
    phi_dot: Any = attrs.field(default=0.0, converter=_arr)


@attrs.frozen(kw_only=True)
class SectionFlow:
    """The flow seen by blade sections (broadcastable arrays; float, or complex under the
    complex step).

    Attributes
    ----------
    x : array_like
        Span stations (by R), real.
    U_T : array_like
        Tangential air velocity in the plane of the section, from the leading edge toward
        the trailing edge (by Omega R; x + mu sin psi for the rigid blade).
    U_P : array_like
        Air velocity perpendicular to U_T in the section plane, positive *down* through the
        disk (lambda + ... ).
    U_R : array_like
        Radial air velocity along the (deformed) blade axis, positive outward (not used by
        the quasi-steady model; available to yawed-flow models).
    theta : array_like
        Pitch of the chord relative to the U_T direction, rad (theta_G + elastic twist).
    theta_dot : array_like
        Its rate d theta / d psi.
    semichord : array_like
        b / R, real.
    ac_offset : array_like
        x_A: aerodynamic centre ahead of the elastic axis, in semichords, real.
    reversed : array_like of bool
        True in the reversed-flow region x < -mu sin psi (rigid-blade boundary).
    """

    x: Any = attrs.field(converter=_arr)
    U_T: Any = attrs.field(converter=_arr)
    U_P: Any = attrs.field(converter=_arr)
    theta: Any = attrs.field(converter=_arr)
    theta_dot: Any = attrs.field(converter=_arr)
    semichord: Any = attrs.field(converter=_arr)
    ac_offset: Any = attrs.field(default=0.0, converter=_arr)
    U_R: Any = attrs.field(default=0.0, converter=_arr)
    reversed: Any = attrs.field(default=False, converter=lambda v: np.asarray(v, dtype=bool))


@attrs.frozen(kw_only=True)
class SectionalLoads:
    """Sectional aerodynamic loads (see module docstring for the normalisation).

    Attributes
    ----------
    p_z : numpy.ndarray
        Normal force (lift), positive up, perpendicular to U_T (seed Eq. 4 / Appendix B
        p_zA).
    p_y : numpy.ndarray
        In-plane force along U_T, positive toward the leading edge (direction of rotation),
        with profile drag (seed Eq. 7 / Appendix B p_yA).
    q_x : numpy.ndarray
        Pitching moment about the elastic axis, positive nose up (Appendix B q_xA).
    U_T, U_P : numpy.ndarray
        The tangential and perpendicular air velocities used.
    reversed : numpy.ndarray of bool
        True in the reversed-flow region.
    """

    p_z: np.ndarray
    p_y: np.ndarray
    q_x: np.ndarray
    U_T: np.ndarray
    U_P: np.ndarray
    reversed: np.ndarray


class Aerodynamics(ABC):
    """Strip-theory aerodynamics of a blade section.

    One hook, :meth:`loads`, and one optional hook, :meth:`load_derivatives` (default: the
    complex step of :meth:`loads`).  A model is an attrs class whose fields are its options
    (:func:`rotorlab.option`), and provides the section constants the rest of rotorlab reads
    (:attr:`requires`, checked by the registry):

    ``lift_slope`` : float
        a, per rad: the trim's load scale sigma a / 2 and its closed-form start, and the
        normalisation of every load (forces by rho_A a b (Omega R)^2).
    ``cd0`` : float
        The profile drag coefficient, in the propulsive trim's closed-form start (the loads
        themselves carry the model's drag).
    ``tip_loss`` : float
        B: the lift acts on 0 <= x <= B; the span quadratures of the trim and the equations
        of motion split at x = B.

    ``affine_lift`` (class attribute): True when ``p_z`` is an affine function of
    (theta, theta_dot, U_P) at fixed (x, U_T) -- true of the quasi-steady model -- which
    lets the trim superpose unit-input responses of its flap equation; a model that leaves
    it False is trimmed with the loads it actually gives (a nonlinear periodic solve).  The
    declaration is checked by a probe of the loads.

    *Aerodynamic states* (``docs/theory/aerodynamics.md`` section 6).  A model may carry
    ``n_states`` > 0 states per span section (shed-wake lag, dynamic stall); it then also
    provides ``state_rates(flow, states)`` (d states / d psi, shape of ``states``, whose last
    axis has ``n_states`` entries), ``steady_states(flow)`` (the states of a steady section,
    where the rates vanish) and ``loads(flow, states)`` (``loads(flow)`` alone: the loads at
    the steady states, which the trim reads).  The equations of motion carry the states at
    fixed span stations like the structural states.  The quasi-steady model has none.

    ``name`` is the registry name, recorded in case files.
    """

    name: ClassVar[str] = "aerodynamics"
    #: What the rest of rotorlab reads from every aerodynamics besides the hook (checked by
    #: the registry): attribute -> why.
    requires: ClassVar[dict[str, str]] = {
        "name": "the model's name, written to case files",
        "lift_slope": "a, per rad: the trim's load scale sigma a / 2 and closed-form start",
        "cd0": "the profile drag coefficient of the propulsive trim's closed-form start",
        "tip_loss": "B: the span quadratures of the trim and the equations split at x = B",
    }
    affine_lift: ClassVar[bool] = False
    #: states per span section (0: the loads depend on the section's current flow only)
    n_states: ClassVar[int] = 0

    @abstractmethod
    def loads(self, flow: SectionFlow) -> SectionalLoads:
        """Sectional loads for the section flow ``flow`` (broadcast over its arrays)."""

    def load_derivatives(self, flow: SectionFlow) -> tuple[SectionalLoads, np.ndarray]:
        """The loads for a real flow and their derivatives with respect to the flow variables.

        Parameters
        ----------
        flow : SectionFlow
            Real arrays (one common broadcast shape ``S``).

        Returns
        -------
        loads : SectionalLoads
            :meth:`loads` of ``flow`` (real).
        derivatives : numpy.ndarray
            ``(3, 5) + S``: ``derivatives[i, j]`` is d ``LOAD_NAMES[i]`` / d
            ``FLOW_VARIABLES[j]`` (p_z, p_y, q_x by U_T, U_P, U_R, theta, theta_dot), with
            the masks (reversed flow, tip loss) held fixed.

        Notes
        -----
        Default: the complex-step method (Squire and Trapp 1998) in one batched call of
        :meth:`loads` on six copies of the flow, the real one and each flow variable stepped
        by ``i h`` (``h = CS_STEP``): exact to round-off for a complex-safe model.  Override
        it with the analytic derivatives where they are simple (e.g.
        :class:`~rotorlab.aero.QuasiSteadyAerodynamics`); the override is checked against a
        central difference when a model is built.

        References
        ----------
        Squire, W. and Trapp, G., "Using complex variables to estimate derivatives of real
        functions", SIAM Review 40(1), 1998, 110-112.
        """
        base = [np.asarray(getattr(flow, name), dtype=float) for name in FLOW_VARIABLES]
        shape = np.broadcast_shapes(*(b.shape for b in base), np.shape(flow.reversed))
        stepped = np.empty((6, 5) + shape, dtype=complex)
        for f in range(5):
            stepped[:, f] = np.broadcast_to(base[f], shape)
            stepped[f + 1, f] += 1j * CS_STEP
        loads = self.loads(
            attrs.evolve(
                flow,
                U_T=stepped[:, 0],
                U_P=stepped[:, 1],
                U_R=stepped[:, 2],
                theta=stepped[:, 3],
                theta_dot=stepped[:, 4],
            )
        )
        values = {
            k: np.broadcast_to(np.asarray(getattr(loads, k)), (6,) + shape) for k in LOAD_NAMES
        }
        derivatives = np.stack([values[k][1:].imag / CS_STEP for k in LOAD_NAMES])
        real = SectionalLoads(
            p_z=values["p_z"][0].real,
            p_y=values["p_y"][0].real,
            q_x=values["q_x"][0].real,
            U_T=np.broadcast_to(base[0], shape),
            U_P=np.broadcast_to(base[1], shape),
            reversed=np.broadcast_to(np.asarray(flow.reversed, dtype=bool), shape),
        )
        return real, derivatives

    def sectional_loads(
        self,
        x: ArrayLike,
        psi: ArrayLike,
        *,
        mu: float,
        theta: ArrayLike,
        theta_dot: ArrayLike,
        inflow: ArrayLike,
        motion: BladeMotion | None = None,
        semichord: ArrayLike,
        ac_offset: ArrayLike = 0.0,
        precone: float = 0.0,
    ) -> SectionalLoads:
        """Loads with the seed paper's section velocities (Eqs. 8-9, first order in the
        motion), as the trim uses them:

            U_T = x + mu sin psi + v_dot + mu cos psi v_x
            U_P = lambda + w_dot + mu cos psi (w_x + beta_p)

        Parameters
        ----------
        x, psi : array_like
            Span positions (0..1) and azimuths (rad), broadcastable against each other.
        mu : float
            Advance ratio.
        theta, theta_dot : array_like
            Rigid pitch theta_G (Eq. 3, rad, pretwist included) and d theta_G / d psi.
        inflow : array_like
            lambda(x, psi), positive down (Eq. 2).
        motion : BladeMotion, optional
            Elastic motion; rigid undeformed blade when omitted.
        semichord, ac_offset : array_like
            b / R and x_A (semichords) at ``x`` (see :class:`~rotorlab.aero.SpanGeometry`).
        precone : float
            beta_p, rad.
        """
        return self.loads(
            trim_section_flow(
                x,
                psi,
                mu=mu,
                theta=theta,
                theta_dot=theta_dot,
                inflow=inflow,
                motion=motion,
                semichord=semichord,
                ac_offset=ac_offset,
                precone=precone,
            )
        )


def trim_section_flow(
    x: ArrayLike,
    psi: ArrayLike,
    *,
    mu: float,
    theta: ArrayLike,
    theta_dot: ArrayLike,
    inflow: ArrayLike,
    motion: BladeMotion | None = None,
    semichord: ArrayLike,
    ac_offset: ArrayLike = 0.0,
    precone: float = 0.0,
) -> SectionFlow:
    """The section flow of the seed paper's Eqs. 8-9 (first order in the motion), which the
    trim uses (parameters of :meth:`Aerodynamics.sectional_loads`)."""
    m = motion if motion is not None else _RIGID
    x = np.asarray(x, dtype=float)
    psi = np.asarray(psi, dtype=float)
    s, c = np.sin(psi), np.cos(psi)
    return SectionFlow(
        x=x,
        U_T=x + mu * s + m.v_dot + mu * c * m.v_x,
        U_P=np.asarray(inflow) + m.w_dot + mu * c * (m.w_x + precone),
        theta=np.asarray(theta) + m.phi,
        theta_dot=np.asarray(theta_dot) + m.phi_dot,
        semichord=semichord,
        ac_offset=ac_offset,
        reversed=x < -mu * s,
    )


#: The undeformed blade's motion (every field zero), the trim's default.
_RIGID = BladeMotion()


class ProbeCache:
    """The results of probes that depend on a model instance alone (its code and options,
    not the flight condition), so a sweep probes each model once: keyed weakly by the
    instance (by value for hashable attrs classes), unhashable instances are probed
    every time."""

    def __init__(self) -> None:
        self._results: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def get(self, instance: Any, probe: Any) -> Any:
        """``probe(instance)``, computed once per instance (exceptions are not cached)."""
        try:
            return self._results[instance]
        except (KeyError, TypeError):
            pass
        value = probe(instance)
        try:
            self._results[instance] = value
        except TypeError:  # unhashable or not weakly referenceable: not cached
            pass
        return value


_DERIVATIVES_PROBED = ProbeCache()


def check_load_derivatives(aero: Aerodynamics, *, rtol: float = 1e-4) -> float:
    """:func:`probe_load_derivatives` once per model instance (the probe flow is fixed)."""
    return _DERIVATIVES_PROBED.get(aero, lambda a: probe_load_derivatives(a, rtol=rtol))


def probe_load_derivatives(aero: Aerodynamics, *, rtol: float = 1e-4) -> float:
    """Probe ``aero.load_derivatives`` against central differences of ``aero.loads``.

    The probe flow (fixed, seeded) covers what the equations of motion meet: span stations
    from the root to the tip (across a tip-loss station), tangential velocities of both
    signs with the reversed-flow mask on part of them, inflow, pitch and pitch rate of both
    signs, the blade's range of semichords and offsets.  The tangential velocities reach
    1.45 (the advancing tip at mu = 0.45) or, for a part that refuses that flow with an
    :class:`~rotorlab.errors.InputError` (compressibility beyond the critical Mach number),
    the largest of 1.45 * 0.85**n it accepts.  Central differences with a step
    of 1e-6 times each variable's spread are accurate to ~1e-10 of the derivatives for a
    smooth model.

    Returns
    -------
    float
        The largest difference, relative to the largest derivative.

    Raises
    ------
    PluginError
        When the difference exceeds ``rtol`` or the derivatives are not finite: with the
        default (complex-step) ``load_derivatives`` the loads are not complex-step safe;
        with an analytic override, it does not match the loads.
    """
    rng = np.random.default_rng(20261221)
    shape = (6, 11)
    spread = {"U_T": 1.0, "U_P": 0.2, "U_R": 0.5, "theta": 0.4, "theta_dot": 0.4}
    unit_U_T = rng.uniform(-0.45 / 1.45, 1.0, shape)
    base = {
        "x": np.broadcast_to(np.linspace(0.02, 1.0, shape[1]), shape),
        "U_P": rng.uniform(-0.05, 0.15, shape),
        "U_R": rng.uniform(-0.4, 0.4, shape),
        "theta": rng.uniform(-0.15, 0.35, shape),
        "theta_dot": rng.uniform(-0.2, 0.2, shape),
        "semichord": rng.uniform(0.02, 0.06, shape),
        "ac_offset": rng.uniform(0.0, 0.2, shape),
    }
    # The largest tangential velocity is that of the advancing tip at mu = 0.45.  A part
    # whose theory holds only for slower flow (compressibility below the critical Mach
    # number) refuses it with an InputError, in the analysis as here: the probe then shrinks
    # its U_T range (by 0.85 at a time, to at most 0.2 of it) into the part's domain.
    for top in 1.45 * 0.85 ** np.arange(11):
        U_T = top * unit_U_T
        flow = SectionFlow(U_T=U_T, reversed=U_T < 0.1 * top / 1.45, **base)
        try:
            _, D = aero.load_derivatives(flow)
            break
        except InputError:
            if top * 0.85 < 0.2 * 1.45:
                raise
    D = np.asarray(D, dtype=float)
    # every +-h perturbation in one batched call: axis 0 is (variable j, sign)
    steps = np.array([1e-6 * spread[name] for name in FLOW_VARIABLES])
    stacked = {}
    for j, name in enumerate(FLOW_VARIABLES):
        values = np.broadcast_to(getattr(flow, name), shape)
        offsets = np.zeros((len(FLOW_VARIABLES), 2))
        offsets[j] = (steps[j], -steps[j])
        stacked[name] = values[None, None] + offsets[:, :, None, None]
    loads = aero.loads(attrs.evolve(flow, **stacked))
    fd = np.empty_like(D)
    for i, load in enumerate(LOAD_NAMES):
        value = np.broadcast_to(np.asarray(getattr(loads, load)), (len(FLOW_VARIABLES), 2) + shape)
        fd[i] = (value[:, 0] - value[:, 1]) / (2 * steps[:, None, None])
    scale = max(float(np.max(np.abs(fd))), 1e-300)
    err = float(np.max(np.abs(D - fd))) / scale if np.all(np.isfinite(D)) else np.inf
    if not err <= rtol:
        raise PluginError(
            f"the aerodynamics {aero!r} has wrong derivatives: its load_derivatives differ from "
            f"central differences of its loads by {err:.2e} (relative to the largest). With "
            "the default (complex-step) load_derivatives the loads are not complex-step safe: "
            "use numpy arithmetic and np.where with masks from real parts; avoid abs, "
            "np.real, np.maximum/np.clip of complex values (see rotorlab.aero.base). With an "
            "analytic load_derivatives, it does not match the loads",
            relative_difference=err,
        )
    return err
