"""Typed trim results: :class:`TrimResult` and the flap harmonics :class:`FlapHarmonics`."""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

__all__ = ["FlapHarmonics", "TrimResult"]


@attrs.frozen(kw_only=True, eq=False)
class FlapHarmonics:
    """Fourier coefficients of the trim flap response g_1T(psi) (tip deflection / R).

    g_1T = beta_0 + sum_n (cos[n] cos n psi + sin[n] sin n psi).

    Attributes
    ----------
    cos : numpy.ndarray
        (n + 1,) ``cos[0] = beta_0``, ``cos[n] = beta_nc``.
    sin : numpy.ndarray
        (n + 1,) ``sin[0] = 0``, ``sin[n] = beta_ns``.

    Items are also reachable by name: ``h["beta_1c"]``, ``h.beta_2s`` ...
    """

    cos: np.ndarray
    sin: np.ndarray

    @property
    def n_harmonics(self) -> int:
        return int(self.cos.size - 1)

    @property
    def beta_0(self) -> float:
        return float(self.cos[0])

    @property
    def beta_1c(self) -> float:
        return float(self.cos[1])

    @property
    def beta_1s(self) -> float:
        return float(self.sin[1])

    @property
    def complex(self) -> np.ndarray:
        """c_n (n >= 0) of g = sum_{n=-N}^{N} c_n e^{i n psi}, c_{-n} = conj(c_n)."""
        c = 0.5 * (self.cos - 1j * self.sin)
        c[0] = self.cos[0]
        return c

    def __getitem__(self, name: str) -> float:
        if name == "beta_0":
            return self.beta_0
        if isinstance(name, str) and name.startswith("beta_") and name[-1] in "cs":
            try:
                n = int(name[5:-1])
            except ValueError:
                n = -1
            if 1 <= n <= self.n_harmonics:
                return float((self.cos if name[-1] == "c" else self.sin)[n])
        raise KeyError(
            f"{name!r}: expected 'beta_0' or 'beta_<n>c'/'beta_<n>s', n <= {self.n_harmonics}"
        )

    def __getattr__(self, name: str) -> float:
        if name.startswith("beta_"):
            try:
                return self[name]
            except KeyError as exc:
                raise AttributeError(str(exc)) from None
        raise AttributeError(name)

    def __call__(self, psi: Any) -> np.ndarray:
        """Evaluate the truncated series at ``psi`` (rad)."""
        psi = np.asarray(psi, dtype=float)
        n = np.arange(self.cos.size)
        ang = np.multiply.outer(psi, n)
        return np.cos(ang) @ self.cos + np.sin(ang) @ self.sin

    def to_dict(self) -> dict[str, float]:
        out = {"beta_0": self.beta_0}
        for n in range(1, self.n_harmonics + 1):
            out[f"beta_{n}c"] = float(self.cos[n])
            out[f"beta_{n}s"] = float(self.sin[n])
        return out

    @classmethod
    def from_samples(cls, g: np.ndarray, n_harmonics: int) -> FlapHarmonics:
        """From samples on a uniform grid psi_j = 2 pi j / m over one period (FFT)."""
        g = np.asarray(g, dtype=float)
        m = g.size
        c = np.fft.rfft(g) / m
        n = min(n_harmonics, (m - 1) // 2)
        cos = np.zeros(n_harmonics + 1)
        sin = np.zeros(n_harmonics + 1)
        cos[0] = c[0].real
        cos[1 : n + 1] = 2.0 * c[1 : n + 1].real
        sin[1 : n + 1] = -2.0 * c[1 : n + 1].imag
        return cls(cos=cos, sin=sin)


# name -> (unit, description) of every scalar field, for to_dict() and the docs.
FIELD_UNITS: dict[str, str] = {
    "mu": "1",
    "C_W": "1",
    "theta_0": "rad",
    "theta_1c": "rad",
    "theta_1s": "rad",
    "alpha_R": "rad",
    "lambda_0": "1",
    "lambda_c": "1",
    "lambda_s": "1",
    "lambda_i": "1",
    "C_T": "1",
    "C_H": "1",
    "C_Y": "1",
    "C_Q": "1",
    "C_Mp": "1",
    "C_Mr": "1",
    "C_D": "1",
    "flight_path_angle": "rad",
}


@attrs.frozen(kw_only=True, eq=False)
class TrimResult:
    """A converged (or best-effort) trim state.  Angles in rad, coefficients by
    rho_A pi R^2 (Omega R)^2 (moments by an extra R).

    Attributes
    ----------
    procedure : str
        ``"propulsive"`` or ``"moment"``.
    inflow : str
        Registry name (or class name) of the inflow model used.
    mu, C_W : float
        Advance ratio; weight coefficient (propulsive target; for moment trim the case's
        value, unused).
    theta_0, theta_1c, theta_1s : float
        Collective and cyclic pitch of Eq. 3, rad (theta_1s > 0: more pitch on the
        advancing side, psi = 90 deg).
    alpha_R : float
        Rotor angle of attack, rad, positive for a forward (nose-down) disk tilt.
    lambda_0, lambda_c, lambda_s, lambda_i : float
        Inflow constants of Eq. 2 (positive down) and the mean induced inflow.
    C_T, C_H, C_Y, C_Q : float
        Thrust (along the shaft, up), in-plane force (positive aft), side force (positive
        toward the advancing side), torque.
    C_Mp, C_Mr : float
        Aerodynamic hub moments of Eqs. 10 and 11 (times n_b); zero at trim.
    C_D : float
        Parasite drag D_P / (rho pi R^2 (Omega R)^2) = mu^2 C_DP / (2 cos^2 alpha_R)
        (propulsive trim; 0 for moment trim).
    flight_path_angle : float
        gamma_F, rad (climb positive).
    converged : bool
        True when every residual is below the tolerance.
    iterations : int
        Newton iterations.
    residuals : dict
        Equation name -> residual (force-coefficient units).
    flap_harmonics : FlapHarmonics
        Fourier coefficients of g_1T.
    flap_response : rotorlab.periodic.PeriodicResponse
        The periodic response of the 2-state flap system, q = (g_1T, g_1T').
    flap_frequency : float
        Rotating frequency of the flap mode used, per rev.
    solver : str
        The periodic solver used for Eq. 12.
    case : str
        Name of the case.
    pitch : rotorlab.aero.PitchSchedule
        The control part of the pitch of Eq. 3 at the trim (collective, cyclic, theta_H).
    geometry : rotorlab.aero.SpanGeometry
        The blade's section geometry used (its pretwist completes theta_G).
    inflow_state : rotorlab.inflow.InflowState
        The Eq. 2 constants at the trim (callable: lambda(x, psi)).
    diagnostics : dict
        Jacobian condition number, superposition check, ...
    """

    procedure: str
    inflow: str
    mu: float
    C_W: float
    theta_0: float
    theta_1c: float
    theta_1s: float
    alpha_R: float
    lambda_0: float
    lambda_c: float
    lambda_s: float
    lambda_i: float
    C_T: float
    C_H: float
    C_Y: float
    C_Q: float
    C_Mp: float
    C_Mr: float
    C_D: float
    flight_path_angle: float
    converged: bool
    iterations: int
    residuals: dict[str, float]
    flap_harmonics: FlapHarmonics
    flap_response: Any = attrs.field(repr=False)
    flap_frequency: float
    solver: str
    case: str = ""
    pitch: Any = attrs.field(default=None, repr=False)
    geometry: Any = attrs.field(default=None, repr=False)
    inflow_state: Any = attrs.field(default=None, repr=False)
    diagnostics: dict[str, Any] = attrs.field(factory=dict, repr=False)

    def inflow_ratio(self, x: Any, psi: Any) -> np.ndarray:
        """lambda(x, psi) of Eq. 2 at the trim (positive down), broadcast over x and psi."""
        x = np.asarray(x, dtype=float)
        psi = np.asarray(psi, dtype=float)
        return self.lambda_0 + x * (self.lambda_c * np.cos(psi) + self.lambda_s * np.sin(psi))

    def theta(self, x: Any, psi: Any) -> np.ndarray:
        """theta_G(x, psi) of Eq. 3 at the trim (the blade's pretwist and theta_H
        included), rad, broadcast over ``x`` and ``psi``."""
        x = np.asarray(x, dtype=float)
        twist = self.geometry.at(x).pretwist if self.geometry is not None else 0.0 * x
        return twist + self.pitch.theta(psi)

    @property
    def beta_0(self) -> float:
        return self.flap_harmonics.beta_0

    @property
    def beta_1c(self) -> float:
        return self.flap_harmonics.beta_1c

    @property
    def beta_1s(self) -> float:
        return self.flap_harmonics.beta_1s

    def g(self, psi: Any) -> np.ndarray:
        """g_1T(psi) from the periodic response (interpolated by the solver's interpolant)."""
        out = np.asarray(self.flap_response(psi))
        return out[..., 0]

    def to_dict(self) -> dict[str, Any]:
        """A JSON-able dict: every scalar (angles in rad), residuals, flap harmonics."""
        out: dict[str, Any] = {"procedure": self.procedure, "inflow": self.inflow}
        if self.case:
            out["case"] = self.case
        for name in FIELD_UNITS:
            out[name] = float(getattr(self, name))
        out["converged"] = bool(self.converged)
        out["iterations"] = int(self.iterations)
        out["residuals"] = {k: float(v) for k, v in self.residuals.items()}
        out["flap_harmonics"] = self.flap_harmonics.to_dict()
        out["flap_frequency"] = float(self.flap_frequency)
        out["solver"] = self.solver
        out["units"] = dict(FIELD_UNITS)
        return out

    def quantities(self) -> dict[str, Any]:
        """The scalar fields as pint quantities (angles in degrees), for display."""
        from rotorlab.units import Q_  # start-up: pint (~0.7 s to import) only for display

        out = {}
        for name, unit in FIELD_UNITS.items():
            q = Q_(float(getattr(self, name)), "radian" if unit == "rad" else "dimensionless")
            out[name] = q.to("degree") if unit == "rad" else q
        return out
