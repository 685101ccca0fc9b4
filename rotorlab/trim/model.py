"""The rotor trim model: blade-element loads of the first-flap-mode blade for given controls.

:class:`TrimModel` assembles, for one flight condition, everything the trim equations need:

* the azimuth grid psi_j = 2 pi j / N and, per azimuth, the span quadrature split at the
  reversed-flow boundary (:func:`rotorlab.aero.span_quadrature`);
* the steady flap equation (seed Eq. 12) projected on the flap mode (Eq. 16),

      M g'' + nu^2 M g = (gamma I_b / 2) int_0^1 eta p_z dx,

  whose right side is affine in the controls u = (theta_0, theta_1c, theta_1s, lambda_0,
  lambda_c, lambda_s, 1) and in (g, g').  It is solved as the periodic response of the
  first-order system q = (g, g'), q' = A(psi) q + f(psi), with a rotorlab periodic solver.
  Because the system is linear, the response to the seven unit forcings is computed once
  per flight condition (one solve of the block-diagonal 14-state system) and the flap
  response for any controls is their superposition (exact for a linear system).  This
  fast path is taken only for aerodynamics that declare ``affine_lift = True`` (checked
  by a probe of the loads); for any other model Eq. 12 is solved with the loads the model
  actually gives, by Newton's method on its Fourier collocation
  (:mod:`rotorlab.trim.nonlinear`), for every set of controls; an aerodynamics with states
  (``n_states`` > 0) has its flap equation solved together with its state equations at the
  span stations (:mod:`rotorlab.trim.states`; superposed unit responses when it is affine);
* the rotor force and moment coefficients (seed Eqs. 5, 6, 10, 11) for given controls.

All quantities are nondimensional (``docs/theory/inflow_aero_trim.md``).
"""

from __future__ import annotations

import math
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_int, check_scalar
from rotorlab.aero.base import (
    Aerodynamics,
    BladeMotion,
    trim_section_flow,
)
from rotorlab.aero.geometry import SectionGeometry, SpanGeometry
from rotorlab.aero.pitch import PitchSchedule
from rotorlab.aero.quadrature import SpanQuadrature, span_quadrature
from rotorlab.errors import InputError, SingularPeriodicSystemError, TrimError
from rotorlab.inflow.base import InflowModel, InflowState
from rotorlab.periodic.system import LinearPeriodicSystem
from rotorlab.trim.affine import check_affine_lift
from rotorlab.trim.modes import FlapMode
from rotorlab.trim.nonlinear import solve_flap_collocation

__all__ = ["RotorLoads", "TrimModel"]

#: Fewest azimuth points of the nonlinear (non-affine aerodynamics) flap solve.
MIN_COLLOCATION_POINTS = 64


#: Names of the columns of the control vector u (the last is the fixed pitch input:
#: twist and higher-harmonic pitch).
CONTROL_NAMES = ("theta_0", "theta_1c", "theta_1s", "lambda_0", "lambda_c", "lambda_s", "fixed")


@attrs.frozen(kw_only=True)
class RotorLoads:
    """Rotor coefficients for one set of controls (by rho pi R^2 (Omega R)^2 [R]).

    Attributes
    ----------
    C_T : float
        Thrust along the shaft, up (seed Eq. 5 times n_b).
    C_H : float
        In-plane force, positive aft (drag) (Eq. 6).
    C_Y : float
        In-plane side force, positive toward the advancing side (psi = 90 deg).
    C_Q : float
        Aerodynamic torque (power), positive when the rotor absorbs power.
    C_Mp, C_Mr : float
        Azimuthal means of the aerodynamic root flap moment times cos psi and sin psi
        (Eqs. 10, 11 times n_b): C_Mp > 0 is more lift aft (a nose-down hub moment), C_Mr > 0
        more lift on the advancing side (psi = 90 deg).
    g, g_dot : numpy.ndarray
        First-flap-mode response and its rate on the azimuth grid.
    inflow : InflowState
        The Eq. 2 constants used.
    aero_states : numpy.ndarray or None
        An aerodynamics' states (N, S, n_a) at its span stations on the azimuth grid (None
        without states).
    """

    C_T: float
    C_H: float
    C_Y: float
    C_Q: float
    C_Mp: float
    C_Mr: float
    g: np.ndarray
    g_dot: np.ndarray
    inflow: InflowState
    aero_states: np.ndarray | None = None


def _shapes_on(mode: FlapMode, quad: SpanQuadrature) -> tuple[np.ndarray, np.ndarray]:
    """The mode's shape and slope on a span quadrature's nodes, evaluated once for all the
    azimuths without reversed flow (their nodes are the same, row for row) and gathered
    back: the values of ``mode.shape(quad.x, d)``, d = 0, 1."""
    x = quad.x
    plain = quad.x_rf == 0.0
    if np.count_nonzero(plain) < 2:
        return mode.shape(x, 0), mode.shape(x, 1)
    first = int(np.argmax(plain))
    rows = np.concatenate([x[first : first + 1], x[~plain]])
    out = []
    for d in (0, 1):
        values = mode.shape(rows, d)
        full = np.empty_like(x)
        full[plain] = values[0]
        full[~plain] = values[1:]
        out.append(full)
    return out[0], out[1]


_NO_PITCH = PitchSchedule()  # no control or higher-harmonic pitch


def close(a: np.ndarray, b: np.ndarray, rtol: float = 1e-5, atol: float = 1e-12) -> bool:
    """``np.allclose(a, b, rtol, atol)`` of finite arrays, without its overhead."""
    return bool(np.all(np.abs(a - b) <= atol + rtol * np.abs(b)))


def _mirror_rows(psi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows ``r`` of the azimuths ``psi`` and, for every azimuth, its row ``back``
    (``psi[r[back[j]]]`` has the sine of ``psi[j]``): on a uniform grid from 0 with an even
    number of points, psi_j and pi - psi_j (index m/2 - j mod m) share a row, about half the
    points; otherwise every azimuth is its own row."""
    m = psi.size
    j = np.arange(m)
    step = 2.0 * np.pi / m if m else 0.0
    if m < 4 or m % 2 or psi[0] != 0.0 or not close(psi, step * j, rtol=0.0):
        return j, j
    rep = np.minimum(j, (m // 2 - j) % m)  # the smaller index of each mirror pair
    rows = np.unique(rep)
    return rows, np.searchsorted(rows, rep)


class TrimModel:
    """Blade-element rotor model for one flight condition (see module docstring).

    Parameters
    ----------
    aero : Aerodynamics
        Sectional loads (normally :class:`~rotorlab.aero.QuasiSteadyAerodynamics`).
    geometry : SpanGeometry
        The blade's chord, aerodynamic-centre offset and pretwist along the span.
    inflow : InflowModel
        Inflow model (Eq. 2 constants).
    mode : FlapMode
        The first flap mode.
    solver : rotorlab.periodic.base.PeriodicSolver
        Periodic-response solver for the flap equation.
    mu : float
        Advance ratio.
    n_blades : int
        Number of blades.
    lock_number : float
        gamma = rho a c R^4 / I_b.
    pitch_fixed : PitchSchedule
        Higher-harmonic pitch (theta_0 = theta_1c = theta_1s = 0 there); the built-in
        twist is the blade's (``geometry``).
    n_psi : int
        Minimum number of azimuth points of the load integrals (uniform, even).
    span_points : tuple of int
        Gauss points on the reversed-flow, main and tip pieces of the span.
    motion : callable, optional
        Prescribed blade motion ``motion(x, psi) -> BladeMotion`` (arrays broadcast over
        ``x`` of shape (m, n) and ``psi`` of shape (m, 1)), e.g. the periodic response of the
        full aeroelastic equations for "perfect matching" (trim and aeroelastic response
        iterated until the controls stop changing; the seed paper did not iterate).  Eq. 12
        is then not solved: the loads use this motion, independent of the controls, and g is
        its tip flap displacement.
    aero_stations : int
        Span stations of an aerodynamics with states (``aero.n_states`` > 0; default 8, as
        the equations of motion): the flap equation is then solved together with the state
        equations at the stations (:mod:`rotorlab.trim.states`).
    """

    def __init__(
        self,
        *,
        aero: Aerodynamics,
        geometry: SpanGeometry,
        inflow: InflowModel,
        mode: FlapMode,
        solver: Any,
        mu: float,
        n_blades: int,
        lock_number: float,
        pitch_fixed: PitchSchedule | None = None,
        n_psi: int = 40,
        span_points: tuple[int, int, int] = (8, 16, 6),
        motion: Any = None,
        aero_stations: int = 8,
    ) -> None:
        self.aero = aero
        self.geometry = geometry
        self.inflow = inflow
        self.mode = mode
        self.solver = solver
        self.mu = float(mu)
        self.n_blades = int(n_blades)
        self.lock_number = float(lock_number)
        self.pitch_fixed = pitch_fixed if pitch_fixed is not None else PitchSchedule()
        self.n_psi = check_int("n_psi", n_psi, minimum=3, maximum=4096)  # as trim()
        self.span_points = tuple(
            check_int("span_points", n, minimum=1, maximum=4096) for n in span_points
        )
        self.sigma = 2.0 * self.n_blades * geometry.reference_semichord / math.pi
        self.scale = 0.5 * self.sigma * aero.lift_slope  # (sigma a / 2)
        self.M = mode.generalised_mass
        self.load_factor = 0.5 * self.lock_number * mode.flap_inertia  # rho a b R / m0
        self.motion = motion
        self.affine = bool(getattr(aero, "affine_lift", False))
        if self.affine and motion is None:
            check_affine_lift(aero)
        self.flap_diagnostics: dict[str, Any] = {}
        # loads computed ahead, in one batch, for the calls about to come (prefetch_loads)
        self._prefetched: dict[tuple, RotorLoads] = {}
        self._g_start: np.ndarray | None = None
        # flap coefficients: on the solver's response grid, and the last other grid
        self._coef_grid: tuple[np.ndarray, tuple] | None = None
        self._coef_last: tuple[bytes, tuple] | None = None
        self._span_kept: tuple[np.ndarray, tuple] | None = None  # that grid's _span_grid
        with_states = int(getattr(aero, "n_states", 0)) > 0
        if motion is not None:
            self._prescribed_response()
        elif self.affine and not with_states:
            self._unit_response()
        else:
            self._collocation_grid()
        self.quad, self._geo, self._eta, self._eta_x = self._load_span_grid()
        pc = self.psi[:, None]
        # cos psi, sin psi and the fixed (higher-harmonic) pitch and its rate on the grid
        higher = PitchSchedule(higher_harmonic=self.pitch_fixed.higher_harmonic)
        fixed = (higher.theta(pc), higher.theta_dot(pc)) if higher != _NO_PITCH else None
        fixed = fixed or (np.zeros_like(pc),) * 2  # no theta_H: its series is exactly 0
        self._pitch_grid = (np.cos(pc), np.sin(pc), *fixed)
        self._load_weights = self._coefficient_weights()
        self._fixed_motion = None
        if motion is not None:
            pc = self.psi[:, None]
            self._fixed_motion = motion(self.quad.x, pc)
            if not isinstance(self._fixed_motion, BladeMotion):
                raise InputError(
                    f"motion(x, psi) must return a rotorlab.aero.BladeMotion, got "
                    f"{type(self._fixed_motion).__name__}"
                )
            tip = motion(np.ones((self.psi.size, 1)), pc)
            self.g_fixed = np.broadcast_to(tip.w, (self.psi.size, 1))[:, 0].copy()
            self.g_dot_fixed = np.broadcast_to(tip.w_dot, (self.psi.size, 1))[:, 0].copy()
        #: the aerodynamic states (None for a model without)
        self.states = None
        if with_states:
            # start-up: trim.states imports scipy.linalg, needed only by models with states
            from rotorlab.trim.states import TrimStates

            self.states = TrimStates(self, aero_stations)
            if motion is not None:
                self._station_motion = motion(self.states._xs, pc)
            elif self.affine:
                self.G, self.R = self.states.unit_responses()
                self.G_dot = self.states._D @ self.G

    @property
    def flap_method(self) -> str:
        """How the flap equation is solved when not by superposed periodic responses."""
        n = self.psi.size
        if self.states is None:
            return f"nonlinear flap: Newton on {n}-point Fourier collocation"
        if self.affine and self.motion is None:
            return (
                f"flap and aerodynamic states: {n}-point Fourier collocation (superposed "
                "unit responses)"
            )
        return f"flap and aerodynamic states: Newton on {n}-point Fourier collocation"

    # -- quadrature and unit loads --------------------------------------------------------
    def _quadrature(self, psi: np.ndarray) -> SpanQuadrature:
        n_rev, n_main, n_tip = self.span_points
        return span_quadrature(
            psi,
            self.mu,
            tip_loss=self.aero.tip_loss,
            n_reversed=n_rev,
            n_main=n_main,
            n_tip=n_tip,
        )

    def _basis_inputs(self, x: np.ndarray, psi: np.ndarray):
        """theta, theta_dot, lambda for the seven control columns, shape (7, m, n)."""
        c, s = np.cos(psi), np.sin(psi)
        one, zero = np.ones_like(x), np.zeros_like(x)
        # the fixed pitch input: the blade's pretwist plus the higher-harmonic control
        fixed_th = self.geometry.at(x).pretwist + self.pitch_fixed.theta(psi) * one
        fixed_thd = self.pitch_fixed.theta_dot(psi) * one
        theta = np.stack([one, c * one, s * one, zero, zero, zero, fixed_th])
        theta_dot = np.stack([zero, -s * one, c * one, zero, zero, zero, fixed_thd])
        lam = np.stack([zero, zero, zero, one, x * c, x * s, zero])
        return theta, theta_dot, lam

    def flap_coefficients(self, psi: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Generalised aerodynamic flap terms at azimuths ``psi`` (shape (m,)):

        int eta p_z dx = sum_k u_k F[:, k] - C g' - K g, returns (F (m, 7), C (m,), K (m,)).
        Computed from the sectional loads by their affinity in the inputs and the motion:
        p_z = p_0 + a_theta theta + a_rate theta_dot + a_P U_P at fixed (x, U_T), the
        coefficients a the loads' derivatives at the rigid blade (one call of the model's
        analytic :meth:`~rotorlab.aero.Aerodynamics.load_derivatives` when it has one, else
        the loads at unit pitch, unit pitch rate and unit U_P: four evaluations, exact for an
        affine model), the unit controls' and the motion's inputs combined with them
        (U_P = lambda + w_dot + mu cos psi w_x); the controls' factors of psi alone (cos psi,
        sin psi, the higher-harmonic pitch) multiply the span integrals.
        """
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        return self._flap_coefficients_on(psi, *self._span_grid(psi))

    def _span_grid(self, psi: np.ndarray) -> tuple[np.ndarray, SpanQuadrature, Any, Any, Any]:
        """The span quadrature at azimuths ``psi``, the blade's geometry on its nodes and
        the flap mode's shape and slope there, on the rows ``psi[rows]`` of
        :func:`_mirror_rows` (row ``rows[back[j]]`` stands for ``psi[j]``; each row depends
        on its azimuth's sin psi alone): returns ``back`` and those four."""
        rows, back = _mirror_rows(psi)
        quad = self._quadrature(psi[rows])
        eta, eta_x = _shapes_on(self.mode, quad)
        return back, quad, self.geometry.at(quad.x), eta, eta_x

    def _flap_coefficients_on(self, psi, back, quad, geo, eta, eta_x):
        """:meth:`flap_coefficients` at ``psi`` with that grid's :meth:`_span_grid`: the
        span integrals on its rows (they depend on sin psi alone: the rigid blade's U_T
        and reversed-flow span), the factors of cos psi and sin psi on every azimuth."""
        x = quad.x
        a_theta, a_rate, a_P = self._load_slopes(x, quad.psi[:, None], geo)
        weight = eta * geo.chord_ratio * quad.weights
        i_theta, i_rate, i_P, i_Px, i_twist, C, K = np.sum(
            np.stack(
                [
                    a_theta,
                    a_rate,
                    a_P,
                    a_P * x,
                    a_theta * geo.pretwist,
                    a_P * eta,  # g' = 1: U_P = eta
                    a_P * eta_x,  # g = 1: U_P = mu cos psi eta_x (mu cos psi outside)
                ]
            )
            * weight,
            axis=-1,
        )[:, back]
        c, s = np.cos(psi), np.sin(psi)
        higher = self.pitch_fixed
        fixed = i_twist
        if higher != _NO_PITCH:  # (with none, the series below are exactly 0)
            fixed = fixed + higher.theta(psi) * i_theta + higher.theta_dot(psi) * i_rate
        F = np.stack(
            [i_theta, c * i_theta - s * i_rate, s * i_theta + c * i_rate, i_P, c * i_Px, s * i_Px]
            + [fixed * np.ones_like(psi)],
            axis=1,
        )
        return F, -C, -(self.mu * c) * K

    def _load_slopes(self, x: np.ndarray, pc: np.ndarray, geo: Any):
        """dp_z / d(theta, theta_dot, U_P) at the rigid blade (zero pitch, rate and inflow)
        on the nodes ``x`` (m, n) at azimuths ``pc`` (m, 1): the analytic derivatives of the
        aerodynamics when it overrides ``load_derivatives`` (one evaluation), else the
        differences of four evaluations of its loads (exact for an affine model; the default
        complex step would cost five complex evaluations)."""
        zero = np.zeros_like(x)
        analytic = type(self.aero).load_derivatives is not Aerodynamics.load_derivatives
        if analytic:
            flow = trim_section_flow(
                x,
                pc,
                mu=self.mu,
                theta=zero,
                theta_dot=zero,
                inflow=zero,
                semichord=geo.semichord,
                ac_offset=geo.ac_offset,
            )
            _loads, D = self.aero.load_derivatives(flow)
            dp = np.broadcast_to(np.asarray(D, dtype=float)[0], (5,) + x.shape)
            return dp[3], dp[4], dp[1]
        one = np.ones_like(x)
        # rows: reference (all zero), unit theta, unit theta_dot, unit U_P (inflow)
        loads = self.aero.sectional_loads(
            x,
            pc,
            mu=self.mu,
            theta=np.stack([zero, one, zero, zero]),
            theta_dot=np.stack([zero, zero, one, zero]),
            inflow=np.stack([zero, zero, zero, one]),
            semichord=geo.semichord,
            ac_offset=geo.ac_offset,
        )
        p_z = np.asarray(loads.p_z, dtype=float)
        return p_z[1] - p_z[0], p_z[2] - p_z[0], p_z[3] - p_z[0]

    def _flap_matrix(self):
        """A(psi) of the homogeneous 2-state flap equation (g, g'), vectorised over psi."""
        nu2 = self.mode.frequency**2
        c = self.load_factor / self.M
        coeffs = self._coefficients

        def A(psi):
            arr, (_F, C, K) = coeffs(psi)
            out = np.zeros((arr.size, 2, 2))
            out[:, 0, 1] = 1.0
            out[:, 1, 0] = -(nu2 + c * K)
            out[:, 1, 1] = -c * C
            return out if np.ndim(psi) else out[0]

        return A

    def flap_system(self, u: np.ndarray | None = None):
        """The periodic flap system q' = A q + f; with ``u`` (7,) the forced 2-state system,
        without it the 14-state block system of the seven unit forcings."""
        nu2 = self.mode.frequency**2
        c = self.load_factor / self.M
        coeffs = self._coefficients

        if u is None:
            k = len(CONTROL_NAMES)
            eye = np.eye(k)

            def A(psi):
                arr, (_F, C, K) = coeffs(psi)
                out = np.zeros((arr.size, 2 * k, 2 * k))
                out[:, :k, k:] = eye
                out[:, k:, :k] = (-(nu2 + c * K))[:, None, None] * eye
                out[:, k:, k:] = (-c * C)[:, None, None] * eye
                return out if np.ndim(psi) else out[0]

            def f(psi):
                arr, (F, _C, _K) = coeffs(psi)
                out = np.zeros((arr.size, 2 * k))
                out[:, k:] = c * F
                return out if np.ndim(psi) else out[0]

        else:
            uu = np.asarray(u, dtype=float)
            A = self._flap_matrix()

            def f(psi):
                arr, (F, _C, _K) = coeffs(psi)
                out = np.zeros((arr.size, 2))
                out[:, 1] = c * (F @ uu)
                return out if np.ndim(psi) else out[0]

        return LinearPeriodicSystem(A, f, vectorized=True, name="trim flap equation (Eq. 12)")

    def _coefficients(self, psi: Any) -> tuple[np.ndarray, tuple]:
        """``psi`` as a 1-D array and :meth:`flap_coefficients` there: rows of the solver's
        response grid when it was computed (:meth:`_unit_response`; the coefficients of
        an azimuth do not depend on the others), else the last grid asked for, else
        computed."""
        arr = np.atleast_1d(np.asarray(psi, dtype=float))
        grid = self._coef_grid
        if grid is not None and arr.ndim == 1:
            nodes, values = grid
            idx = np.minimum(np.searchsorted(nodes, arr), nodes.size - 1)
            if np.array_equal(nodes[idx], arr):
                return arr, tuple(v[idx] for v in values)
        key = arr.tobytes()
        if self._coef_last is None or self._coef_last[0] != key:
            self._coef_last = (key, self.flap_coefficients(arr))
        return arr, self._coef_last[1]

    def _periodic_response(self, system, forcing: Any = None):
        try:
            if forcing is not None:
                return self.solver.periodic_response_columns(system, forcing)
            return self.solver.periodic_response(system)
        except SingularPeriodicSystemError as exc:
            raise TrimError(
                "the steady flap equation (Eq. 12) has no unique periodic solution: a Floquet "
                "multiplier of the flap mode is at 1 (e.g. nu = 1/rev with no aerodynamic "
                "damping, gamma = 0)",
                mu=self.mu,
                frequency=self.mode.frequency,
                lock_number=self.lock_number,
                **exc.diagnostics,
            ) from exc

    def _unit_response(self) -> None:
        """Solve the 14-state unit-forcing system once and choose the load azimuth grid.

        When the solver's nodes are uniform, the load grid is every ``stride``-th node (the
        largest stride leaving an even number >= ``n_psi`` of points), so the flap response
        enters the loads without interpolation; otherwise the response is interpolated on a
        uniform grid of ``n_psi`` points.
        """
        k = len(CONTROL_NAMES)
        grid = getattr(self.solver, "response_grid", None)
        if callable(grid):  # the coefficients once, on the grid the solver will ask for
            nodes = np.asarray(grid(), dtype=float)
            self._span_kept = (nodes, self._span_grid(nodes))
            self._coef_grid = (nodes, self._flap_coefficients_on(nodes, *self._span_kept[1]))
        resp = None
        if callable(getattr(self.solver, "periodic_response_columns", None)):
            # one 2-state flap system with the seven unit forcings as columns: the step
            # matrices once (2 x 2) instead of the 14-state block system
            resp = self._periodic_response(*self._unit_columns())
        if resp is None:
            resp = self._periodic_response(self.flap_system())
        nodes = np.asarray(resp.psi, dtype=float)
        m = nodes.size
        step = 2.0 * np.pi / m
        uniform = m > 0 and close(nodes, nodes[0] + step * np.arange(m))
        uniform = uniform and abs(nodes[0]) < 1e-12
        strides = [s for s in range(1, m + 1) if m % s == 0 and (m // s) % 2 == 0]
        strides = [s for s in strides if m // s >= self.n_psi]
        if uniform and strides:
            stride = max(strides)
            self.psi = nodes[::stride].copy()
            q = np.asarray(resp.q)[::stride]
        else:
            self.psi = 2.0 * np.pi * np.arange(self.n_psi) / self.n_psi
            q = np.asarray(resp(self.psi))
        self.G = q[:, :k]  # g per unit control, (N, 7)
        self.G_dot = q[:, k:]
        self.unit_response = resp
        self._coef_grid = None  # not kept with the model (a sweep keeps its trims)

    def _load_span_grid(self) -> tuple[SpanQuadrature, Any, np.ndarray, np.ndarray]:
        """:meth:`_span_grid` on the load grid, every azimuth's row: taken from the
        response grid's when the load azimuths are among its nodes, else computed."""
        kept, self._span_kept = self._span_kept, None
        if kept is not None:
            nodes, (back, *parts) = kept
            idx = np.minimum(np.searchsorted(nodes, self.psi), nodes.size - 1)
            if np.array_equal(nodes[idx], self.psi):
                return self._load_span_grid_of(self.psi, (back[idx], *parts))
        return self._load_span_grid_of(self.psi, self._span_grid(self.psi))

    @staticmethod
    def _load_span_grid_of(psi, parts) -> tuple[SpanQuadrature, Any, np.ndarray, np.ndarray]:
        """The full rows ``back`` of a :meth:`_span_grid`'s ``parts`` at azimuths ``psi``."""
        back, quad, geo, eta, eta_x = parts
        rows = SpanQuadrature(
            psi=psi, x=quad.x[back], weights=quad.weights[back], x_rf=quad.x_rf[back]
        )
        sections = (geo.semichord, geo.ac_offset, geo.pretwist, geo.chord_ratio)
        return rows, SectionGeometry(*(v[back] for v in sections)), eta[back], eta_x[back]

    def _unit_columns(self) -> tuple[Any, Any]:
        """The homogeneous 2-state flap system and the forcing of the seven unit controls
        as columns, ``forcing(psi) -> (m, 2, 7)`` (the 14-state system of
        :meth:`flap_system` is these seven systems side by side)."""
        c = self.load_factor / self.M
        coeffs = self._coefficients
        A = self._flap_matrix()

        def forcing(psi):
            arr, (F, _C, _K) = coeffs(psi)
            out = np.zeros((arr.size, 2, F.shape[1]))
            out[:, 1] = c * F
            return out

        system = LinearPeriodicSystem(A, vectorized=True, name="trim flap equation (Eq. 12)")
        return system, forcing

    def _prescribed_response(self) -> None:
        """No flap equation: a uniform grid of n_psi (even) points, no unit responses."""
        n = self.n_psi + (self.n_psi % 2)
        self.psi = 2.0 * np.pi * np.arange(n) / n
        self.G = np.zeros((n, len(CONTROL_NAMES)))
        self.G_dot = np.zeros_like(self.G)
        self.unit_response = None

    def _collocation_grid(self) -> None:
        """Non-affine aerodynamics: a uniform grid of max(n_psi, 64) (even) points, which
        are also the collocation points of the nonlinear flap solve."""
        n = max(self.n_psi + (self.n_psi % 2), MIN_COLLOCATION_POINTS)
        self.psi = 2.0 * np.pi * np.arange(n) / n
        self.G = np.zeros((n, len(CONTROL_NAMES)))
        self.G_dot = np.zeros_like(self.G)
        self.unit_response = None

    def _nonlinear_flap(self, theta_pitch, theta_rate, inflow) -> tuple[np.ndarray, np.ndarray]:
        """g, g' on the grid for the given pitch and inflow arrays (shape of the quadrature
        nodes), from the model's actual loads (Newton on the Fourier collocation)."""
        weight = self._eta * self._geo.chord_ratio

        def generalised_load(g: np.ndarray, g_dot: np.ndarray) -> np.ndarray:
            loads = self._section_loads(
                theta_pitch, theta_rate, inflow, self._flap_motion(g, g_dot)
            )
            return self.quad.integrate(weight * np.asarray(loads.p_z, dtype=float))

        g, g_dot, diag = solve_flap_collocation(
            generalised_load,
            n=self.psi.size,
            frequency=self.mode.frequency,
            load_coefficient=self.load_factor / self.M,
            start=self._g_start,
        )
        self._g_start = g
        self.flap_diagnostics = diag
        return g, g_dot

    def _flap_motion(self, g: np.ndarray, g_dot: np.ndarray) -> BladeMotion:
        """The blade motion of the flap mode's response ``g(psi)``, ``g'(psi)``."""
        return BladeMotion(
            w=self._eta * g[:, None], w_x=self._eta_x * g[:, None], w_dot=self._eta * g_dot[:, None]
        )

    def _section_loads(self, theta: np.ndarray, theta_dot: np.ndarray, inflow: np.ndarray, motion):
        """The aerodynamics' sectional loads on the quadrature grid for this pitch, inflow
        and motion (the blade's chord and aerodynamic-centre offset)."""
        return self.aero.sectional_loads(
            self.quad.x,
            self.psi[:, None],
            mu=self.mu,
            theta=theta,
            theta_dot=theta_dot,
            inflow=inflow,
            motion=motion,
            semichord=self._geo.semichord,
            ac_offset=self._geo.ac_offset,
        )

    def flap_response(self, u: np.ndarray):
        """The periodic response object of the 2-state flap system for controls ``u``."""
        return self._periodic_response(self.flap_system(u))

    # -- loads ------------------------------------------------------------------------------
    def controls_vector(
        self, theta_0: float, theta_1c: float, theta_1s: float, state: InflowState
    ) -> np.ndarray:
        return np.array(
            [theta_0, theta_1c, theta_1s, state.lambda_0, state.lambda_c, state.lambda_s, 1.0]
        )

    def loads(
        self,
        theta_0: float,
        theta_1c: float,
        theta_1s: float,
        alpha_R: float,
        lambda_0: float,
    ) -> RotorLoads:
        """Rotor coefficients for the given controls, inflow constant and disk tilt."""
        key = (theta_0, theta_1c, theta_1s, alpha_R, lambda_0)
        if key in self._prefetched:
            return self._prefetched.pop(key)
        theta_0, theta_1c, theta_1s = (
            check_scalar(name, v)
            for name, v in (("theta_0", theta_0), ("theta_1c", theta_1c), ("theta_1s", theta_1s))
        )
        state = self.inflow.state(self.mu, alpha_R, lambda_0)
        u = self.controls_vector(theta_0, theta_1c, theta_1s, state)
        x = self.quad.x
        pc = self.psi[:, None]
        geo = self._geo
        # Eq. 3 on the load grid: the controls' first harmonic plus the fixed higher-harmonic
        # pitch (PitchSchedule.theta and theta_dot, summed in their order)
        cos1, sin1, fixed_theta, fixed_rate = self._pitch_grid
        theta_pitch = geo.pretwist + (theta_0 + theta_1c * cos1 + theta_1s * sin1 + fixed_theta)
        theta_rate = (-theta_1c * sin1 + theta_1s * cos1 + fixed_rate) * np.ones_like(x)
        inflow = state(x, pc)
        r = None
        if self.states is not None:
            pitch = attrs.evolve(
                self.pitch_fixed, theta_0=theta_0, theta_1c=theta_1c, theta_1s=theta_1s
            )
            g, g_dot, motion, loads, r = self._with_states(
                u, pitch, state, theta_pitch, theta_rate, inflow
            )
            w_x = np.broadcast_to(motion.w_x, x.shape)
        else:
            if self._fixed_motion is not None:
                g, g_dot = self.g_fixed, self.g_dot_fixed
            elif self.affine:
                g = self.G @ u
                g_dot = self.G_dot @ u
            else:
                g, g_dot = self._nonlinear_flap(theta_pitch, theta_rate, inflow)
            if self._fixed_motion is not None:
                motion = self._fixed_motion
                w_x = np.broadcast_to(motion.w_x, x.shape)
            else:
                motion = self._flap_motion(g, g_dot)
                w_x = motion.w_x
            loads = self._section_loads(theta_pitch, theta_rate, inflow, motion)
        return self._rotor_loads(loads, w_x, g, g_dot, state, r)

    def _coefficient_weights(self) -> np.ndarray:
        """The weights ``W`` (3 m n, 6) of the rotor coefficients (C_T, C_H, C_Y, C_Q, C_Mp,
        C_Mr) in the sectional loads (p_z, p_y, w_x p_z) on the load grid (m azimuths, n
        span nodes, flattened): seed Eqs. 5, 6, 10, 11 as azimuthal means (sigma a / 2)
        (1/m) sum_j of the span integrals of p_z, -p_y sin psi - w_x p_z cos psi,
        p_y cos psi - w_x p_z sin psi, -p_y x, p_z x cos psi and p_z x sin psi (chord
        ratio c / c_ref times the quadrature weights)."""
        x = self.quad.x
        c, s = self._pitch_grid[0], self._pitch_grid[1]  # cos psi, sin psi, (m, 1)
        w = (self.scale / self.psi.size) * self._geo.chord_ratio * self.quad.weights
        zero = np.zeros_like(w)
        W = np.stack(
            [
                [w, zero, zero, zero, w * x * c, w * x * s],  # p_z
                [zero, -w * s, w * c, -w * x, zero, zero],  # p_y
                [zero, -w * c, -w * s, zero, zero, zero],  # w_x p_z
            ]
        )  # (3, 6, m, n)
        return np.moveaxis(W, 1, -1).reshape(-1, 6)

    def _rotor_loads(self, loads, w_x, g, g_dot, state, r, batch: bool = False) -> Any:
        """The rotor coefficients from the sectional loads on the load grid (with
        ``batch``: a leading axis of several controls, a list of RotorLoads)."""
        # the six coefficients are weighted sums of p_z, p_y and w_x p_z over the grid:
        # one product with the weights of _load_weights (rows: the controls)
        p_z = loads.p_z
        parts = np.stack(np.broadcast_arrays(p_z, loads.p_y, w_x * p_z), axis=-3)
        means = (parts.reshape(-1, self._load_weights.shape[0]) @ self._load_weights).T
        if not batch:
            g, g_dot, state = g[None], g_dot[None], [state]
        out = [
            RotorLoads(
                C_T=float(means[0, i]),
                C_H=float(means[1, i]),
                C_Y=float(means[2, i]),
                C_Q=float(means[3, i]),
                C_Mp=float(means[4, i]),
                C_Mr=float(means[5, i]),
                g=g[i],
                g_dot=g_dot[i],
                inflow=state[i],
                aero_states=r,
            )
            for i in range(len(state))
        ]
        return out if batch else out[0]

    def prefetch_loads(self, controls: list[tuple]) -> None:
        """Compute :meth:`loads` for several sets of arguments ``(theta_0, theta_1c,
        theta_1s, alpha_R, lambda_0)`` in one vectorised pass and keep them for the calls
        with exactly those arguments (each served once): the columns of the trim's
        finite-difference Jacobian.  Only for the superposed unit responses (affine
        aerodynamics without states or prescribed motion); otherwise nothing is kept and
        :meth:`loads` computes each call.  The results are those of the single calls (the
        same operations, elementwise)."""
        self._prefetched = {}
        if self.states is not None or self._fixed_motion is not None or not self.affine:
            return
        if len(controls) < 2:
            return
        th0, th1c, th1s = (
            np.array([check_scalar(name, c[i]) for c in controls])[:, None, None]
            for i, name in enumerate(("theta_0", "theta_1c", "theta_1s"))
        )
        states = [self.inflow.state(self.mu, c[3], c[4]) for c in controls]
        x = self.quad.x
        pc = self.psi[:, None]
        geo = self._geo
        cos1, sin1, fixed_theta, fixed_rate = self._pitch_grid
        theta_pitch = geo.pretwist + (th0 + th1c * cos1 + th1s * sin1 + fixed_theta)
        theta_rate = (-th1c * sin1 + th1s * cos1 + fixed_rate) * np.ones_like(x)
        inflow = np.stack([np.broadcast_to(st(x, pc), x.shape) for st in states])
        us = [
            self.controls_vector(float(c[0]), float(c[1]), float(c[2]), st)
            for c, st in zip(controls, states, strict=True)
        ]
        g = np.stack([self.G @ u for u in us])  # (k, N): the single calls' products
        g_dot = np.stack([self.G_dot @ u for u in us])
        motion = BladeMotion(
            w=self._eta * g[:, :, None],
            w_x=self._eta_x * g[:, :, None],
            w_dot=self._eta * g_dot[:, :, None],
        )
        loads = self._section_loads(theta_pitch, theta_rate, inflow, motion)
        results = self._rotor_loads(loads, motion.w_x, g, g_dot, states, None, batch=True)
        self._prefetched = {tuple(c): res for c, res in zip(controls, results, strict=True)}

    def _with_states(self, u, pitch, state, theta, theta_rate, inflow):
        """g, g', the blade motion, the sectional loads and the states (N, S, n_a) of an
        aerodynamics with states (:mod:`rotorlab.trim.states`)."""
        st = self.states
        inputs = st.inputs(theta, theta_rate, inflow, pitch, state)
        if self._fixed_motion is not None:
            g, g_dot = self.g_fixed, self.g_dot_fixed
            motion = self._fixed_motion
            r = st.prescribed(inputs, self._station_motion)
        else:
            if self.affine:
                g, g_dot, r = self.G @ u, self.G_dot @ u, self.R @ u
            else:
                g, g_dot, r = st.solve(inputs)
            motion = self._flap_motion(g, g_dot)
        self.flap_diagnostics = dict(st.diagnostics)
        return g, g_dot, motion, st.loads(inputs, motion, r), r
