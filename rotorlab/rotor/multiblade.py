"""Multiblade (Coleman) coordinates: states, equations and Floquet results in the fixed frame.

Blade m of N (m = 0 ... N - 1) sits at azimuth psi_m = psi + 2 pi m / N.  Each blade
coordinate q (a modal coordinate of the blade, the same for every blade) is written in the
fixed frame as

    q_m = q_0 + sum_{k=1}^{K} (q_kc cos k psi_m + q_ks sin k psi_m) + q_d (-1)^m,

with K = (N - 1) / 2 for odd N and K = (N - 2) / 2 for even N, and the differential
coordinate q_d for even N only: N coordinates for N blades.  q_0 is the *collective*, q_1c
and q_1s the *cyclic* (the only ones that exert net in-plane hub forces and tilting hub
moments), q_kc, q_ks for k >= 2 and q_d the *reactionless* ones.  The inverse is

    q_0 = (1/N) sum q_m,   q_kc = (2/N) sum q_m cos k psi_m,   q_ks = (2/N) sum q_m sin k psi_m,
    q_d = (1/N) sum q_m (-1)^m.

In matrix form q_rot = T(psi) x (blade-major q_rot, component-major x = (x_0, x_1c, x_1s,
..., x_d), each component holding all the blade's coordinates); the first-order states map
as (q, q')_rot = [[T, 0], [T', T]] (x, x'), so the fixed-frame states are the multiblade
coordinates and their own rates.  A linear system y' = A(psi) y + f(psi) in rotating blade
coordinates becomes

    x' = P^-1 (A P - P') x + P^-1 f,     P = [[T, 0], [T', T]]  (identity on fixed-frame states).

Properties used throughout (each tested).  Shifting psi by tau = 2 pi / N moves blade m to
where blade m + 1 was: the rows of T(psi + tau) are those of T(psi) permuted, except that the
differential coordinate changes sign ((-1)^(m+1) = -(-1)^m).  So for N identical blades the
fixed-frame system satisfies A_F(psi + tau) = S A_F(psi) S, S = diag(+1, ..., -1 on the
differential coordinates and their rates): for odd N (no differential) it has period
2 pi / N; for even N its monodromy over one revolution is G^N with G = S Phi(tau), Phi the
transition matrix over tau, so the eigenvalues of G are the fixed-frame multipliers
(:meth:`Multiblade.sign_flip`), the exponents ln(mu_G) / tau being defined modulo N/rev for
odd N and N/2 per rev for even N (the true period of an even rotor's fixed-frame system is
2 tau).  In hover the fixed-frame system has constant coefficients (S A_F S = A_F), so the
eigenvalues of one matrix are the exact exponents.  P(psi) is periodic with 2 pi, so the
multipliers over one revolution are unchanged (a Lyapunov-Floquet transformation) and the
exponents agree with the rotating frame's modulo 1/rev; the fixed frame picks the branch the
fixed-frame motion has.  A blade mode of rotating frequency omega
appears as a collective and a differential mode at omega, and a cyclic pair at omega + 1
(advancing) and omega - 1 (regressing) in the fixed frame.

Regressing or advancing.  For the exponent with fixed-frame frequency omega_F > 0
(motion e^(i omega_F psi)) and the cyclic components (c, s) of its eigenvector, the
pattern q_m = Re[(c cos psi_m + s sin psi_m) e^(i omega_F psi)] whirls in the direction of
rotation when |c + i s| > |c - i s|, against it otherwise; its signed whirl rate omega_w
(+omega_F or -omega_F) is the rotating frequency plus 1: the mode is *advancing* when
omega_w > 1 and *regressing* when omega_w < 1 (slower than the rotor: for a soft in-plane
lag mode, nu_zeta < 1, the regressing mode whirls forward at 1 - nu_zeta).

References
----------
R. P. Coleman and A. M. Feingold, "Theory of self-excited mechanical oscillations of
helicopter rotors with hinged blades", NACA Report 1351, 1958 (the transformation).
W. Johnson, *Helicopter Theory*, Princeton, 1980, secs. 8.4 and 12.4 (multiblade
coordinates; reactionless modes; regressing and advancing modes).  K. H. Hohenemser and
S.-K. Yin, "Some applications of the method of multiblade coordinates", J. AHS 17(3), 1972.
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_int
from rotorlab.errors import InputError
from rotorlab.periodic import FloquetResult, LinearPeriodicSystem

__all__ = ["Multiblade"]


def _positive_int(name: str, minimum: int):
    def v(_i: Any, _a: Any, value: Any) -> None:
        check_int(name, value, minimum=minimum)

    return v


@attrs.frozen(kw_only=True)
class Multiblade:
    """The Coleman transformation of a rotor's states.

    Attributes
    ----------
    n_blades : int
        N >= 2.
    n_dof : int
        Coordinates per blade (the same for every blade).
    n_fixed : int
        Second-order coordinates already in the fixed frame (the body's), transformed by the
        identity.
    n_first_order : int
        First-order states already in the fixed frame (the inflow's).

    The state layout (rotating and fixed alike) is ``(q_blades, b, q_blades', b', nu)``:
    N * n_dof blade coordinates (blade-major in the rotating frame, component-major in the
    fixed frame), the body's coordinates b, their rates, then the first-order states.
    """

    n_blades: int = attrs.field(validator=_positive_int("n_blades", 2))
    n_dof: int = attrs.field(default=1, validator=_positive_int("n_dof", 1))
    n_fixed: int = attrs.field(default=0, validator=_positive_int("n_fixed", 0))
    n_first_order: int = attrs.field(default=0, validator=_positive_int("n_first_order", 0))

    # -- the components -------------------------------------------------------------------------
    @property
    def harmonics(self) -> int:
        """K, the highest cyclic harmonic."""
        N = self.n_blades
        return (N - 1) // 2 if N % 2 else (N - 2) // 2

    @property
    def components(self) -> tuple[str, ...]:
        """Names of the multiblade components: ``("0", "1c", "1s", ..., "d")``."""
        out = ["0"]
        for k in range(1, self.harmonics + 1):
            out += [f"{k}c", f"{k}s"]
        if self.n_blades % 2 == 0:
            out.append("d")
        return tuple(out)

    @property
    def n_second_order(self) -> int:
        """Second-order coordinates: N * n_dof + n_fixed."""
        return self.n_blades * self.n_dof + self.n_fixed

    @property
    def n_states(self) -> int:
        return 2 * self.n_second_order + self.n_first_order

    def azimuths(self, psi: Any) -> np.ndarray:
        """psi_m = psi + 2 pi m / N, shape ``psi.shape + (N,)``."""
        psi = np.asarray(psi, dtype=float)
        return psi[..., None] + 2.0 * np.pi * np.arange(self.n_blades) / self.n_blades

    # -- the transformation ---------------------------------------------------------------------
    def coleman(self, psi: Any, derivative: int = 0) -> np.ndarray:
        """T(psi) (N x N) or its ``derivative``-th psi-derivative; q_rot = T x.  A grid of
        azimuths gives ``psi.shape + (N, N)``."""
        derivative = check_int("derivative", derivative, minimum=0)
        pm = self.azimuths(psi)
        cols = []
        for name in self.components:
            if name == "0":
                cols.append(np.ones_like(pm) if derivative == 0 else np.zeros_like(pm))
            elif name == "d":
                sign = (-1.0) ** np.arange(self.n_blades)
                cols.append(np.broadcast_to(sign, pm.shape) * (derivative == 0))
            else:
                k = int(name[:-1])
                # d^j/dpsi^j of cos(k psi_m), sin(k psi_m): shift the phase by j pi / 2
                phase = derivative * np.pi / 2 - (np.pi / 2 if name[-1] == "s" else 0.0)
                cols.append(k**derivative * np.cos(k * pm + phase))
        return np.stack(cols, axis=-1)

    def coleman_inverse(self, psi: Any) -> np.ndarray:
        """T(psi)^-1 in closed form (the rows are the inverse sums of the module docstring)."""
        T = self.coleman(psi)
        weights = np.array([1.0 if c in ("0", "d") else 2.0 for c in self.components])
        return np.swapaxes(T, -1, -2) * (weights / self.n_blades)[:, None]

    def _kron(self, T: np.ndarray) -> np.ndarray:
        """T (..., N, N) (x) I_n: the blade-coordinate blocks, for a grid of azimuths too."""
        n = self.n_dof
        out = T[..., :, None, :, None] * np.eye(n)[:, None, :]
        return out.reshape(T.shape[:-2] + (T.shape[-2] * n, T.shape[-1] * n))

    def to_rotating(self, psi: Any) -> np.ndarray:
        """P(psi): rotating states y = P x (fixed-frame states x), (n_states, n_states); a
        grid of azimuths gives psi.shape + (n_states, n_states)."""
        psi = np.asarray(psi, dtype=float)
        T = self._kron(self.coleman(psi))
        Td = self._kron(self.coleman(psi, 1))
        return self._first_order(T, Td)

    def to_rotating_rate(self, psi: Any) -> np.ndarray:
        """P'(psi), the psi-derivative of :meth:`to_rotating`."""
        psi = np.asarray(psi, dtype=float)
        Td = self._kron(self.coleman(psi, 1))
        Tdd = self._kron(self.coleman(psi, 2))
        P = self._first_order(Td, Tdd)
        # the fixed-frame blocks are constant
        for sl in self._fixed_slices():
            P[..., sl, sl] = 0.0
        return P

    def to_fixed(self, psi: Any) -> np.ndarray:
        """P(psi)^-1: fixed-frame states x = P^-1 y."""
        psi = np.asarray(psi, dtype=float)
        Ti = self._kron(self.coleman_inverse(psi))
        Td = self._kron(self.coleman(psi, 1))
        # [[T, 0], [T', T]]^-1 = [[Ti, 0], [-Ti T' Ti, Ti]]
        return self._first_order(Ti, -Ti @ Td @ Ti)

    def _fixed_slices(self) -> list[slice]:
        nb = self.n_blades * self.n_dof
        ns = self.n_second_order
        return [slice(nb, ns), slice(ns + nb, 2 * ns), slice(2 * ns, self.n_states)]

    def _first_order(self, T: np.ndarray, Td: np.ndarray) -> np.ndarray:
        nb = self.n_blades * self.n_dof
        ns = self.n_second_order
        P = np.zeros(T.shape[:-2] + (self.n_states, self.n_states))
        P[..., :nb, :nb] = T
        P[..., ns : ns + nb, :nb] = Td
        P[..., ns : ns + nb, ns : ns + nb] = T
        for sl in self._fixed_slices():
            P[..., sl, sl] = np.eye(sl.stop - sl.start)
        return P

    # -- systems --------------------------------------------------------------------------------
    def fixed_frame(self, system: Any, *, period: float | None = None) -> Any:
        """The linear periodic system in multiblade coordinates,
        x' = P^-1 (A P - P') x + P^-1 f.

        Parameters
        ----------
        system : LinearPeriodicSystem
            The rotor's system in rotating blade coordinates (layout of the class docstring).
        period : float, optional
            The period of the fixed-frame system: 2 pi / N for identical blades (the caller
            knows the blades are identical; the transformation itself is 2 pi-periodic),
            default ``system.period``.
        """
        if system.n != self.n_states:
            raise InputError(
                f"the system has {system.n} states, the multiblade layout {self.n_states}",
                parameter="system",
            )

        def A(psi):
            arr = np.atleast_1d(np.asarray(psi, dtype=float))
            P, Pd, Pi = self.to_rotating(arr), self.to_rotating_rate(arr), self.to_fixed(arr)
            out = Pi @ (system.A_grid(arr) @ P - Pd)
            return out if np.ndim(psi) else out[0]

        def f(psi):
            arr = np.atleast_1d(np.asarray(psi, dtype=float))
            out = np.einsum("mij,mj->mi", self.to_fixed(arr), system.f_grid(arr))
            return out if np.ndim(psi) else out[0]

        return LinearPeriodicSystem(
            A,
            f,
            period=system.period if period is None else period,
            vectorized=True,
            name=f"{getattr(system, 'name', 'rotor')} (multiblade)",
        )

    def constant_matrix(self, A: np.ndarray, psi: float = 0.0) -> np.ndarray:
        """The fixed-frame matrix P^-1 (A P - P') at one azimuth (or at each of a grid of
        azimuths, A (m, n, n)): for identical blades in hover, the constant coefficient
        matrix of the rotor."""
        P, Pd, Pi = self.to_rotating(psi), self.to_rotating_rate(psi), self.to_fixed(psi)
        return Pi @ (np.asarray(A, dtype=float) @ P - Pd)

    def fixed_frame_vectors(self, vectors: Any, psi: float = 0.0) -> np.ndarray:
        """Rotating-frame state vectors (columns) at ``psi`` in multiblade coordinates."""
        return self.to_fixed(psi) @ np.asarray(vectors)

    def sign_flip(self) -> np.ndarray:
        """S: the diagonal (n_states,) of +-1 with -1 on the differential coordinates and
        their rates (all +1 for odd N); A_F(psi + 2 pi / N) = S A_F(psi) S for identical
        blades."""
        S = np.ones(self.n_states)
        if self.n_blades % 2 == 0:
            d = self.components.index("d") * self.n_dof
            ns = self.n_second_order
            S[d : d + self.n_dof] = -1.0
            S[ns + d : ns + d + self.n_dof] = -1.0
        return S

    def fixed_frame_floquet(self, system: Any, solver: Any) -> Any:
        """Floquet analysis of a fixed-frame system of identical blades over one blade
        passage tau = 2 pi / N: the multipliers of G = S Phi(tau) (module docstring).

        Parameters
        ----------
        system : LinearPeriodicSystem
            :meth:`fixed_frame` of the rotating system (its period is set to tau here).
        solver : PeriodicSolver
            Any solver that forms the monodromy (harmonic balance does not).
        """
        tau = 2.0 * np.pi / self.n_blades
        sys_tau = LinearPeriodicSystem(
            lambda psi: system.A_grid(np.atleast_1d(psi)) if np.ndim(psi) else system.A(psi),
            period=tau,
            vectorized=True,
            name=getattr(system, "name", "rotor"),
        )
        fl = solver.floquet(sys_tau)
        if fl.monodromy is None:
            raise InputError(
                f"the periodic solver {getattr(solver, 'name', solver)!r} forms no monodromy; "
                "the blade-passage analysis of an identical-blade rotor needs one (use "
                "transition-matrix, magnus4, magnus6 or runge-kutta)",
                parameter="solver",
            )
        G = self.sign_flip()[:, None] * fl.monodromy
        return FloquetResult.from_monodromy(
            G, tau, f"{fl.method} (fixed frame, 2 pi / {self.n_blades})", **fl.diagnostics
        )

    # -- reading eigenvectors ---------------------------------------------------------------------
    def component_index(self, component: str, dof: int) -> int:
        """Index of the multiblade coordinate (component, blade coordinate) in x."""
        return self.components.index(component) * self.n_dof + dof

    def whirl(self, vector: Any, dof: int, k: int = 1) -> tuple[float, float]:
        """Advancing and regressing amplitudes |c + i s| / 2, |c - i s| / 2 of the cyclic
        harmonic ``k`` of blade coordinate ``dof`` in a fixed-frame eigenvector (the one with
        positive frequency; see the module docstring)."""
        v = np.asarray(vector)
        c = v[self.component_index(f"{k}c", dof)]
        s = v[self.component_index(f"{k}s", dof)]
        return float(abs(c + 1j * s)) / 2.0, float(abs(c - 1j * s)) / 2.0
