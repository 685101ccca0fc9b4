"""Galerkin assembly of the flap-lag-torsion equations over the blade's rotating modes.

The weak form derived in :mod:`rotorlab.equations.derivation` (tables in
:mod:`rotorlab.equations._generated`) is projected on N_F flap, N_L lag and N_T torsion
rotating modes

    w = sum_i g_i eta_i(x),   v = -sum_j h_j gamma_j(x),   phi = sum_k f_k phi_k(x)

(x = x0 / l; shapes 1 at the tip, so g and h are tip deflections over R, f the tip twist;
h > 0 is a lag, as in the seed's Eq. 1).  With the modal jets z = (q, q', q'') the
generalised forces of the structural and inertial terms are

    G_S(z, psi) = sum_r a_r(psi) [F_r + K_r z + Q_r(z, z)],

a_r(psi) the time monomials (cos theta_c, sin theta_c, ..., theta_c', theta_c'') and F_r,
K_r, Q_r constant vectors, matrices and 3-tensors computed once by span quadrature (the
non-local axial field u through a spectral cumulative-integration matrix).  The
aerodynamic generalised forces G_A(z, psi) are evaluated at every azimuth on a span
quadrature split at the reversed-flow boundary and the tip-loss station, from the
:class:`~rotorlab.aero.base.Aerodynamics` object's loads at the second-order section
kinematics; their Jacobian by the chain rule from the model's derivatives with respect to
the flow (:meth:`~rotorlab.aero.Aerodynamics.load_derivatives`: analytic for the
quasi-steady model, the complex step of a plugin model's loads by default).  Viscous modal
damping adds -2 eta_i omega_i M_i q_i'.  The equations of motion are
G(q, q', q'', psi) = G_S + G_A + G_D = 0, affine in q''.
"""

from __future__ import annotations

import math
import weakref
from functools import cached_property
from typing import Any

import numpy as np

from rotorlab._gauss import gauss_legendre
from rotorlab.aero.base import FLOW_VARIABLES, LOAD_NAMES, SectionFlow, broadcast_view
from rotorlab.blade.base import _cache_of
from rotorlab.blade.modes import ModeFamily
from rotorlab.blade.sections import span_stations
from rotorlab.equations import _generated as gen
from rotorlab.equations.galerkin import SpanRule, cumulative_matrix, galerkin_tensors
from rotorlab.errors import InputError

# SpanRule, cumulative_matrix and galerkin_tensors live in rotorlab.equations.galerkin (the
# structural quadrature and tensors); re-exported here, where they were first defined
__all__ = ["Assembly", "SpanRule", "cumulative_matrix", "galerkin_tensors"]

FAMILY_OF = {"w": "flap", "v": "lag", "p": "torsion"}
SIGN = {"w": 1.0, "v": -1.0, "p": 1.0}


class Assembly:
    """The discretised equations of one blade, aerodynamics and flight condition.

    Parameters
    ----------
    modes : rotorlab.blade.modes.RotatingModes
        The blade's rotating modes (their counts per family are the model's N_F, N_L, N_T).
    aerodynamics : rotorlab.aero.Aerodynamics
        Sectional loads.
    geometry : rotorlab.aero.SpanGeometry
        Chord, aerodynamic-centre offset and pretwist of the blade.
    load_factor : float
        rho_A a b_ref R / m0 = gamma I_b / 2 (loads in the mass units of the equations).
    coupling : float
        R_C.
    mu : float
        Advance ratio.
    inflow : callable
        lambda(x, psi) (x the span coordinate, broadcast).
    pitch : PitchSchedule
        The control pitch theta_c(psi) (collective, cyclic, higher harmonic).
    damping : sequence of float
        Viscous damping fraction of critical per modal coordinate (N_F + N_L + N_T).
    quadrature : int
        Structural span quadrature points.
    aero_points : tuple of int
        Gauss points on the reversed-flow, main and tip pieces of the aerodynamic span
        quadrature (per azimuth).
    spin : float
        Rotor speed over the nominal speed (1; 0 gives the non-rotating beam, for tests).
    """

    def __init__(
        self,
        modes: Any,
        *,
        aerodynamics: Any,
        geometry: Any,
        load_factor: float,
        coupling: float,
        mu: float,
        inflow: Any,
        pitch: Any,
        damping: Any,
        quadrature: int = 96,
        aero_points: tuple[int, int, int] = (8, 14, 6),
        spin: float = 1.0,
    ) -> None:
        self.spin = float(spin)
        self.modes = modes
        self.blade = modes.blade
        self.aero = aerodynamics
        self.geometry = geometry
        self.load_factor = float(load_factor)
        self.coupling = float(coupling)
        self.mu = float(mu)
        self.inflow = inflow
        self.pitch = pitch
        self.counts = {f: len(modes[FAMILY_OF[f]]) for f in ("w", "v", "p")}
        self.n = sum(self.counts.values())
        offsets, o = {}, 0
        for f in ("w", "v", "p"):
            offsets[f] = o
            o += self.counts[f]
        self.offsets = offsets
        self.length = float(self.blade.length)
        self.e1 = float(self.blade.hub_offset)
        self.beta_p = float(self.blade.precone)
        self.aero_points = tuple(int(v) for v in aero_points)
        self.quad = SpanRule(int(quadrature), self.blade.breakpoints())
        damping = np.asarray(damping, dtype=float)
        if damping.shape != (self.n,):
            raise InputError(f"damping must have one value per mode ({self.n}), got {damping!r}")
        freqs = np.concatenate([modes[FAMILY_OF[f]].frequencies for f in ("w", "v", "p")])
        masses = np.concatenate(
            [np.diag(modes[FAMILY_OF[f]].integrals.mass) for f in ("w", "v", "p")]
        )
        # mass in the physical span: int m S^2 dx0 = l int m S^2 dx
        self.modal_frequencies = freqs
        self.damping_coefficients = 2.0 * damping * freqs * masses * self.length
        self._build_structure()

    # -- structural quadrature and tensors ------------------------------------------------
    def _shapes(self, x: np.ndarray, needed: Any = None) -> dict[tuple[str, int], np.ndarray]:
        """(f, k) -> (n_points, n_f) shape derivatives d^k/dx0^k (with the sign of v), for
        every field and order of the generated tables or the ``needed`` (f, k) only."""
        flat = np.asarray(x, dtype=float).ravel()
        # the shapes are evaluated once per distinct station (the aerodynamic nodes repeat on
        # every azimuth without reversed flow) and gathered back
        nodes, back = np.unique(flat, return_inverse=True)
        out = {}
        bases: dict[tuple, np.ndarray] = {}
        for f, kmax in gen_fields().items():
            fam = self.modes[FAMILY_OF[f]]
            for k in range(kmax + 1):
                if needed is not None and (f, k) not in needed:
                    continue
                if self.counts[f]:
                    s = _family_shape(fam, nodes, k, bases)[:, back].T * (SIGN[f] / self.length**k)
                else:
                    s = np.zeros((flat.size, 0))
                out[(f, k)] = s.reshape(np.shape(x) + (self.counts[f],))
        return out

    def _jet_matrices(self, shapes, names: Any = gen.JETS) -> dict[str, np.ndarray]:
        """jet name -> (..., 3n) matrix B with jet value = B @ z."""
        n = self.n
        out = {}
        for name in names:
            f, k, t = name.split("_")
            k, t = int(k), int(t)
            s = shapes[(f, k)]
            B = np.zeros(s.shape[:-1] + (3 * n,))
            o = t * n + self.offsets[f]
            B[..., o : o + self.counts[f]] = s
            out[name] = B
        return out

    def _test_matrices(self, shapes, names: Any = gen.TEST_JETS) -> dict[str, np.ndarray]:
        """test jet name -> (n_points, n) test-function matrix (rows of the equations)."""
        n = self.n
        out = {}
        for name in names:
            f, k = name[0], int(name[1:])
            s = shapes[(f, k)]
            T = np.zeros(s.shape[:-1] + (n,))
            o = self.offsets[f]
            T[..., o : o + self.counts[f]] = s
            out[name] = T
        return out

    def section_parameters(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """The parameters of the generated coefficients at span stations x (0..1)."""
        s = self.blade.sections(x)
        theta_B = np.asarray(self.geometry.at(x).pretwist, dtype=float)
        rc = self.coupling
        x0 = self.length * np.asarray(x, dtype=float)
        one = np.ones_like(x0)
        p = {
            "m": s.mass,
            "EI2": s.lag_stiffness,
            "EI3": s.flap_stiffness,
            "GJ": s.torsion_stiffness,
            "Im2": s.I_m2,
            "Im3": s.I_m3,
            "XI": s.X_I,
            "XII": s.X_II,
            "x0": x0,
            "e1": self.e1 * one,
            "sb": math.sin(self.beta_p) * one,
            "cb": math.cos(self.beta_p) * one,
            "cB": np.cos(theta_B),
            "sB": np.sin(theta_B),
            "cBr": np.cos(rc * theta_B),
            "sBr": np.sin(rc * theta_B),
            "RC": rc * one,
            "spin": self.spin * one,
            "kA2T": 0.0 * one,
        }
        return {k: np.asarray(v, dtype=float) for k, v in p.items()}, s

    def structure_key(self, kind: str) -> tuple:
        """The blade-cache key of tensors that depend on the blade, the modes, the coupling,
        the spin and the quadrature only (``kind`` names what is cached)."""
        return (
            kind,
            tuple(self.counts[f] for f in ("w", "v", "p")),
            int(self.modes.basis),
            float(self.modes.speed_ratio),
            self.coupling,
            self.spin,
            self.quad.nodes.size,
        )

    def _build_structure(self) -> None:
        """The structural tensors, shared by every Assembly of the same blade, modes,
        coupling, spin and quadrature (they depend on nothing else: a sweep over the flight
        condition builds them once)."""
        key = self.structure_key("equations.structure")
        cache = _cache_of(self.blade)
        if key not in cache:
            self._compute_structure()
            cache[key] = {
                k: getattr(self, k)
                for k in (
                    "cumulative",
                    "tail",
                    "tension",
                    "params",
                    "time_monomials",
                    "F",
                    "K",
                    "Q",
                    "Q_rows",
                    "Q_compact",
                )
            }
        else:
            for k, v in cache[key].items():
                setattr(self, k, v)

    def _compute_structure(self) -> None:
        quad = self.quad
        x = quad.nodes
        W = self.length * quad.weights  # int ... dx0
        p, s = self.section_parameters(x)
        C = self.length * quad.cumulative()  # int_0^x0 ... dx0
        self.cumulative = C
        tail = W[None, :] - C  # int_x0^l ... dx0
        self.tail = tail
        # steady centrifugal tension (zeroth order of the axial force) for k_A^2 T
        cb = p["cb"]
        T0 = tail @ (p["m"] * cb * (p["e1"] + cb * p["x0"])) * self.spin**2
        self.tension = T0
        p["kA2T"] = s.k_A**2 * T0
        self.params = p
        coef = gen.spatial_coefficients(p)
        shapes = self._shapes(x)
        B = self._jet_matrices(shapes)
        Tm = self._test_matrices(shapes)
        keys, self.F, self.K, self.Q = galerkin_tensors(gen, coef, W, C, B, Tm, self.n)
        self.time_monomials = np.array(keys, dtype=int).reshape(-1, len(gen.TIME))
        # the monomials that carry quadratic terms (a third of them for the paper's blades)
        self.Q_rows = np.nonzero(np.abs(self.Q).reshape(len(keys), -1).max(axis=1) > 0)[0]
        self.Q_compact = np.ascontiguousarray(self.Q[self.Q_rows])

    # -- time functions ----------------------------------------------------------------------
    def time_functions(self, psi: np.ndarray, monomials: np.ndarray | None = None) -> np.ndarray:
        """a_r(psi), (m, n_monomials), of this assembly's time monomials (or of
        ``monomials``, exponents over the generated ``TIME``, e.g. the hub tables')."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        monomials = self.time_monomials if monomials is None else monomials
        th = self.pitch.theta(psi)
        base = {
            "cc": np.cos(th),
            "sc": np.sin(th),
            "ccr": np.cos(self.coupling * th),
            "scr": np.sin(self.coupling * th),
            "thd": self.pitch.theta_dot(psi),
            "thdd": self.pitch.theta_ddot(psi),
        }
        cols = [base[name] for name in gen.TIME]
        A = np.ones((psi.size, monomials.shape[0]))
        for j, col in enumerate(cols):
            powers = monomials[:, j]
            if np.any(powers):
                A *= col[:, None] ** powers[None, :]
        return A

    def _linear_structure_on(self, psi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The time functions A (m, r), the structural forcing F (m, n) and the linear
        Jacobian K (m, n, 3n) on the azimuths ``psi``, kept for the last grid (a point's
        three systems are all assembled on the same samples: they are computed once);
        read-only."""
        key = np.atleast_1d(np.asarray(psi, dtype=float)).tobytes()
        last = self.__dict__.get("_time_last")
        if last is None or last[0] != key:
            A = self.time_functions(psi)
            m, n, n3 = A.shape[0], self.n, 3 * self.n
            K = (A @ self.K.reshape(A.shape[1], n * n3)).reshape(m, n, n3)
            root = getattr(self.modes, "root_stiffness", None)
            if root is not None:  # a rigid blade's root springs (rotorlab.blade.rigid)
                th = self.coupling * self.pitch.theta(np.atleast_1d(psi))
                K[:, :, :n] -= root(np.cos(th), np.sin(th), self.offsets, self.counts)
            F = A @ self.F
            for arr in (A, F, K):
                arr.setflags(write=False)
            last = self.__dict__["_time_last"] = (key, A, F, K)
        return last[1:]

    # -- aerodynamic quadrature ----------------------------------------------------------------
    def aero_quadrature(self, psi: np.ndarray):
        """Span nodes and weights per azimuth, split where the rigid blade's flow reverses
        (U_T = e1 + x0 cos beta_p + mu sin psi = 0) and at the tip-loss station."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        ell, e1, cb = self.length, self.e1, math.cos(self.beta_p)
        x_rf = np.clip((-self.mu * np.sin(psi) - e1) / (cb * ell), 0.0, 1.0)
        B = float(getattr(self.aero, "tip_loss", 1.0))
        x_b = min(max((B - e1) / ell, 0.0), 1.0)
        n_rev, n_main, n_tip = self.aero_points
        a = np.minimum(x_rf, x_b)
        pieces = [(np.zeros_like(psi), a, n_rev), (a, np.full_like(psi, x_b), n_main)]
        if x_b < 1.0:
            c = np.clip(x_rf, x_b, 1.0)
            pieces += [(np.full_like(psi, x_b), c, n_tip), (c, np.ones_like(psi), n_tip)]
        xs, ws = [], []
        for lo, hi, k in pieces:
            t, w = gauss_legendre(k)
            half = 0.5 * (hi - lo)[:, None]
            xs.append(lo[:, None] + half * (t[None, :] + 1.0))
            ws.append(half * w[None, :])
        return np.concatenate(xs, axis=1), np.concatenate(ws, axis=1) * ell

    # -- aerodynamic generalised forces ------------------------------------------------------
    def aero_setup(self, psi: np.ndarray) -> dict[str, Any]:
        """Everything the aerodynamic forces need on an azimuth grid (the last few grids of
        any assembly are kept, :data:`_AERO_SETUP_COUNT`)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        key = (id(self), psi.tobytes())
        hit = _AERO_SETUPS.pop(key, None)
        if hit is not None and hit[0]() is self:
            _AERO_SETUPS[key] = hit  # most recently used last
            return hit[1]
        setup = self.section_setup(psi, *self.aero_quadrature(psi))
        if len(_AERO_SETUPS) >= _AERO_SETUP_COUNT:
            _AERO_SETUPS.pop(next(iter(_AERO_SETUPS)))
        _AERO_SETUPS[key] = (weakref.ref(self), setup)
        return setup

    def section_setup(self, psi: np.ndarray, x: np.ndarray, W: np.ndarray) -> dict[str, Any]:
        """The section data of :meth:`aero_setup` at span stations ``x`` (m, X) with span
        weights ``W`` (m, X) (zero weights: stations where only the flow is needed)."""
        # only the shape derivatives the aerodynamic jets and virtual-work projections use
        shapes = self._shapes(x, needed=_AERO_SHAPES)
        geo = self.geometry.at(x)
        pc = psi[:, None]
        th_c = self.pitch.theta(psi)[:, None]
        thd_c = self.pitch.theta_dot(psi)[:, None]
        rc = self.blade.radial_position(x)
        one = np.ones_like(x)
        scale = self.load_factor * geo.chord_ratio * W
        setup = dict(
            psi=psi,
            x=x,
            W=W,
            semichord=geo.semichord,
            ac_offset=geo.ac_offset,
            ratio=geo.chord_ratio,
            theta=geo.pretwist + th_c * one,
            theta_dot=thd_c * one,
            lam=np.asarray(self.inflow(rc, pc), dtype=float) * one,
            spsi=np.sin(pc) * one,
            cpsi=np.cos(pc) * one,
            radial=rc,
            reversed=(self.e1 + self.length * x * math.cos(self.beta_p) + self.mu * np.sin(pc))
            < 0.0,
            params={
                "x0": self.length * x,
                "e1": self.e1 * one,
                "sb": math.sin(self.beta_p) * one,
                "cb": math.cos(self.beta_p) * one,
                "spin": self.spin * one,
            },
        )
        # each jet is one family's shape values times a block of count_f coordinates of z:
        # (name, first column, shape values (m, x, count_f)); the contractions use them
        # instead of the (m, x, 3n) jet matrices, which are zero outside that block
        blocks = []
        for name in gen.AERO_JETS:
            f, k, t = name.split("_")
            col = int(t) * self.n + self.offsets[f]
            blocks.append((name, col, np.ascontiguousarray(shapes[(f, int(k))])))
        setup["jet_blocks"] = blocks
        # whether the jets' column blocks cover every q and q' column of the Jacobian
        covered = {col + j for _name, col, sh in blocks for j in range(sh.shape[-1])}
        setup["jets_cover"] = covered == set(range(2 * self.n))
        # each jet's shape values (m, count_f, t x) repeated over the t test jets of the
        # projections, the factor of the Jacobian's products (aero_jacobian) laid out as the
        # densities' derivatives (m, t x): one long loop per row
        nt, X = len(_AERO_TESTS), x.shape[1]
        setup["jet_shapes_tiled"] = [
            np.ascontiguousarray(
                np.broadcast_to(
                    b[2].transpose(0, 2, 1)[:, :, None, :], b[2].shape[:1] + (b[2].shape[2], nt, X)
                )
            ).reshape(x.shape[0], b[2].shape[2], nt * X)
            for b in blocks
        ]
        setup["jet_names"] = [b[0] for b in blocks]
        setup["jet_index"] = {a: i for i, a in enumerate(setup["jet_names"])}
        # the weighted test functions as (m, n, t x), t the test jets of the projections,
        # for one batched product per azimuth
        # (each test jet's shape values times the weights in the rows of its family)
        m, X = x.shape
        by_node = np.zeros((m, self.n, len(_AERO_TESTS), X))
        for t, name in enumerate(_AERO_TESTS):
            f = name[0]
            o = self.offsets[f]
            weighted = shapes[(f, int(name[1:]))] * scale[..., None]  # (m, x, count_f)
            by_node[:, o : o + self.counts[f], t] = weighted.transpose(0, 2, 1)
        setup["tests_by_node"] = by_node.reshape(m, self.n, len(_AERO_TESTS) * X)
        return setup

    def dense_jets(self, setup: dict[str, Any]) -> np.ndarray:
        """The jet matrices of a set-up as one dense array (a, m, x, 3n) in the order of
        ``setup["jet_names"]`` (zero outside each jet's block of coordinates; built once per
        set-up, for contractions written over every coordinate)."""
        if "dense_jets" not in setup:
            m, X = setup["x"].shape
            out = np.zeros((len(setup["jet_blocks"]), m, X, 3 * self.n))
            for a, (_name, col, shape) in enumerate(setup["jet_blocks"]):
                out[a, :, :, col : col + shape.shape[-1]] = shape
            setup["dense_jets"] = out
        return setup["dense_jets"]

    def jet_matrices(self, setup: dict[str, Any]) -> dict[str, np.ndarray]:
        """The aerodynamic jets' matrices of a set-up, name -> (m, x, 3n) (views of
        :meth:`dense_jets`)."""
        return dict(zip(setup["jet_names"], self.dense_jets(setup), strict=True))

    def weighted_tests(self, setup: dict[str, Any]) -> dict[str, np.ndarray]:
        """Every test jet's function matrix of a set-up times the aerodynamic weights, name ->
        (m, x, n) (built once per set-up, for tables with test jets beyond the blade's
        aerodynamic projections, e.g. the hub's)."""
        if "weighted_tests" not in setup:
            x = setup["x"]
            scale = self.load_factor * setup["ratio"] * setup["W"]
            tests = self._test_matrices(self._shapes(x))
            setup["weighted_tests"] = {k: v * scale[..., None] for k, v in tests.items()}
        return setup["weighted_tests"]

    def dense_tests(self, setup: dict[str, Any], order: tuple) -> np.ndarray:
        """The weighted test functions of a set-up as (t, m, x, n) for the test jets
        ``order`` (the aerodynamic projections' keys)."""
        if tuple(order) != _AERO_TESTS:  # pragma: no cover - fixed by the generated tables
            raise AssertionError(f"test jets {order} are not the aerodynamic projections'")
        m, X = setup["x"].shape
        t = len(_AERO_TESTS)
        return setup["tests_by_node"].reshape(m, self.n, t, X).transpose(2, 0, 3, 1)

    def jets_at(self, setup: dict[str, Any], z: np.ndarray) -> dict[str, np.ndarray]:
        """Jet values on the aerodynamic nodes: z (..., m, 3n) -> name -> (..., m, n_a)."""
        out = {}
        for name, col, shape in setup["jet_blocks"]:
            zb = z[..., col : col + shape.shape[-1]]  # (..., m, count)
            if zb.ndim == 2:
                out[name] = (shape @ zb[:, :, None])[..., 0]
            else:
                out[name] = np.einsum("mxj,...mj->...mx", shape, zb)
        return out

    def section_flow(self, S: dict[str, Any], J: dict[str, np.ndarray]) -> Any:
        """The :class:`~rotorlab.aero.SectionFlow` at the aerodynamic nodes of the set-up
        ``S`` for the jets ``J`` (the generated kinematics, pitch plus elastic twist)."""
        U_T, U_P, U_R = gen.aero_kinematics_from(J, self._kinematics_constants(S)[0])
        return SectionFlow(
            x=S["radial"],
            U_T=U_T,
            U_P=U_P,
            U_R=U_R,
            theta=S["theta"] + J["p_0_0"],
            theta_dot=S["theta_dot"] + J["p_0_1"],
            semichord=S["semichord"],
            ac_offset=S["ac_offset"],
            reversed=S["reversed"],
        )

    def _kinematics_constants(self, S: dict[str, Any]) -> tuple:
        """The jet-independent parts of the generated kinematics and their Jacobian on the
        set-up ``S`` (``aero_kinematics_constants``), computed once per set-up: the
        ``aero_kinematics_from`` and ``aero_kinematics_jacobian_from`` of the jets then give
        the values of ``aero_kinematics`` and ``aero_kinematics_jacobian``."""
        if "kinematics" not in S:
            S["kinematics"] = gen.aero_kinematics_constants(
                S["params"], self.mu, S["spsi"], S["cpsi"], S["lam"]
            )
        return S["kinematics"]

    def _aero_from_jets(self, S: dict[str, Any], J: dict[str, np.ndarray]) -> np.ndarray:
        """Aerodynamic generalised forces from the jets on the aerodynamic nodes."""
        loads = self.aero.loads(self.section_flow(S, J))
        proj = gen.aero_projection(J)
        if tuple(proj) != _AERO_TESTS:  # pragma: no cover - fixed by the generated tables
            raise AssertionError("the aerodynamic projections changed order")
        dens = []
        for coefs in proj.values():
            d = 0.0
            for load, c in coefs.items():
                d = d + c * getattr(loads, load)
            dens.append(np.broadcast_to(d, loads.p_z.shape))
        X = loads.p_z.shape[-1]
        tests = S["tests_by_node"]  # (m, n, t x)
        # G[..., m, i] = sum_{t, x} tests[m, i, t x] dens[t, ..., m, x]
        dens = np.moveaxis(np.stack(dens), 0, -2)  # (..., m, t, x)
        return (tests @ dens.reshape(dens.shape[:-2] + (len(proj) * X, 1)))[..., 0]

    def aero_forces(self, psi: np.ndarray, z: np.ndarray) -> np.ndarray:
        """Aerodynamic generalised forces (..., m, n) for modal jets z (..., m, 3n)."""
        S = self.aero_setup(psi)
        return self._aero_from_jets(S, self.jets_at(S, z))

    def aero_jacobian(self, psi: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Aerodynamic forces (m, n) and their Jacobian (m, n, 3n) w.r.t. z.

        Chain rule through the section flow: the loads' derivatives with respect to the five
        flow variables (U_T, U_P, U_R, theta, theta_dot) come from the aerodynamics
        (:meth:`~rotorlab.aero.Aerodynamics.load_derivatives`: analytic for the quasi-steady
        model, by default the complex step, exact to round-off for any complex-safe model),
        the kinematics and the virtual-work projections (polynomials in the jets) by their
        generated symbolic derivatives, the jets by the mode shapes.  The loads depend on q
        and q' only; the q'' columns are zero.
        """
        S, J, loads, D = self._flow_derivatives(psi, z)
        shape = D.shape[2:]
        L0 = {
            k: broadcast_view(np.asarray(getattr(loads, k), dtype=float), shape) for k in LOAD_NAMES
        }
        dK = gen.aero_kinematics_jacobian_from(J, self._kinematics_constants(S)[1])
        index = S["jet_index"]
        # d load / d jet_a = sum_f d load / d flow_f  d flow_f / d jet_a (sparse in (f, a)),
        # all three loads at once: dL[a] is (3, m, x) in the order of LOAD_NAMES; a flow
        # variable the loads do not depend on (U_R for the quasi-steady model) is skipped
        dL = np.zeros((len(index), 3) + shape)
        for f, key in enumerate(FLOW_VARIABLES):
            Df = D[:, f]
            if key == "theta":
                dL[index["p_0_0"]] += Df
            elif key == "theta_dot":
                dL[index["p_0_1"]] += Df
            elif Df.any():
                for a, v in dK[key].items():
                    dL[index[a]] += Df * v
        row = {k: i for i, k in enumerate(LOAD_NAMES)}
        proj = gen.aero_projection(J)
        if tuple(proj) != _AERO_TESTS:  # pragma: no cover - fixed by the generated tables
            raise AssertionError("the aerodynamic projections changed order")
        dproj = gen.aero_projection_jacobian(J)
        # densities of the virtual work per test jet t and their jet derivatives
        nt = len(proj)
        m, X = shape
        dens = np.empty((m, nt, X))
        ddens = np.empty((len(index), m, nt, X))  # (a, m, t, x): contiguous per jet
        for t, (te, coefs) in enumerate(proj.items()):
            d = 0.0
            dd = 0.0
            for load, c in coefs.items():
                d = d + c * L0[load]
                dd = dd + c * dL[:, row[load]]
            ddens[:, :, t] = dd
            for load in coefs:
                for a, dc in dproj[te][load].items():
                    ddens[index[a], :, t] += dc * L0[load]
            dens[:, t] = d
        tests = S["tests_by_node"]  # (m, n, t x)
        forces = (tests @ dens.reshape(m, nt * X, 1))[:, :, 0]
        # E[m, k, t, x] = sum_a ddens[a, m, t, x] B[a, m, x, k] over the q and q' columns k
        # (the loads have no q'' terms: those columns of the Jacobian are zero): each jet
        # fills the block of its family's coordinates with its shape values (x innermost:
        # long loops), the first jet of a block by a product into it
        n2 = 2 * self.n
        # (not zeroed when the jets' blocks cover every column: each is written first)
        E = (np.empty if S["jets_cover"] else np.zeros)((m, n2, nt * X))
        ddens = ddens.reshape(len(index), m, 1, nt * X)
        filled = set()
        for a, (_name, col, sh) in enumerate(S["jet_blocks"]):
            if not sh.shape[-1]:  # a family without modes (flap-lag's torsion)
                continue
            block = E[:, col : col + sh.shape[-1]]
            product = (S["jet_shapes_tiled"][a], ddens[a])
            if col in filled:
                block += np.multiply(*product)
            else:
                np.multiply(*product, out=block)
                filled.add(col)
        # jac[m, i, k] = sum_{t, x} tests[m, i, t x] E[m, k, t x]
        jac = np.zeros((m, self.n, 3 * self.n))
        jac[:, :, :n2] = tests @ E.transpose(0, 2, 1)
        return forces, jac

    def _flow_derivatives(self, psi: np.ndarray, z: np.ndarray):
        """The set-up, the jets, the section loads and their derivatives (3, 5, m, x) by the
        flow variables (:meth:`~rotorlab.aero.Aerodynamics.load_derivatives`)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        z = np.asarray(z, dtype=float).reshape(psi.size, 3 * self.n)
        S = self.aero_setup(psi)
        J = self.jets_at(S, z)
        loads, D = self.aero.load_derivatives(self.section_flow(S, J))
        return S, J, loads, np.asarray(D, dtype=float)

    def section_load_derivatives(self, psi: np.ndarray, z: np.ndarray):
        """The section loads on the aerodynamic nodes and their derivatives with respect to
        the five flow variables (U_T, U_P, U_R, theta, theta_dot), from the aerodynamics'
        :meth:`~rotorlab.aero.Aerodynamics.load_derivatives` (analytic for the quasi-steady
        model, the complex step by default).

        Returns
        -------
        setup, jets, loads, derivatives, shape
            :meth:`aero_setup` of ``psi``, the jet values (:meth:`jets_at`), the loads
            ``{p_y, p_z, q_x}`` (m, x) and their derivatives (5, m, x), and (m, x).
        """
        S, J, loads, D = self._flow_derivatives(psi, z)
        shape = D.shape[2:]
        L0 = {
            k: broadcast_view(np.asarray(getattr(loads, k), dtype=float), shape) for k in LOAD_NAMES
        }
        dL = {k: D[i] for i, k in enumerate(LOAD_NAMES)}
        return S, J, L0, dL, shape

    # -- the equations -------------------------------------------------------------------------
    def structural(self, psi: np.ndarray, z: np.ndarray | None = None, *, jacobian: bool = True):
        """Structural-inertial forces (m, n) and Jacobian (m, n, 3n) at modal jets z (m, 3n)."""
        A, F, K = self._linear_structure_on(psi)
        m, n, n3 = A.shape[0], self.n, 3 * self.n
        if z is None:
            return F, K
        # Q(z, z) with the time functions applied after contracting z (BLAS products), over
        # the monomials that have quadratic terms
        rq = self.Q_rows.size
        Qz_r = (self.Q_compact.reshape(rq * n * n3, n3) @ z.T).reshape(rq, n * n3, m)
        Qz = np.einsum("rm,rkm->mk", A[:, self.Q_rows].T, Qz_r).reshape(m, n, n3)
        G = F + ((K + Qz) @ z[:, :, None])[:, :, 0]
        return (G, K + 2.0 * Qz) if jacobian else (G, None)

    def damping_force(self, z: np.ndarray) -> np.ndarray:
        n = self.n
        return -self.damping_coefficients * z[..., n : 2 * n]

    def forces(
        self, psi: np.ndarray, z: np.ndarray, *, aero_jacobian: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """Total generalised force G(z, psi) (m, n) and its Jacobian dG/dz (m, n, 3n).

        With ``aero_jacobian=False`` the aerodynamic columns of the Jacobian are left out
        (zero): enough for dG/dq'' (the aerodynamics has no acceleration terms), which is
        all the nonlinear right-hand side needs.
        """
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        z = np.asarray(z, dtype=float).reshape(psi.size, 3 * self.n)
        Gs, Js = self.structural(psi, z)
        if aero_jacobian:
            Ga, Ja = self.aero_jacobian(psi, z)
            J = Js + Ja
        else:
            Ga, J = self.aero_forces(psi, z), Js
        G = Gs + Ga + self.damping_force(z)
        n = self.n
        J[:, np.arange(n), n + np.arange(n)] -= self.damping_coefficients
        return G, J

    @cached_property
    def zero_state(self) -> np.ndarray:
        return np.zeros(3 * self.n)


#: The aerodynamic set-ups kept (least recently used dropped first), keyed by assembly and
#: azimuth grid: a point's few grids stay while it is computed, a sweep's finished points
#: hold none (they were most of the memory a retained result kept).
_AERO_SETUP_COUNT = 8
_AERO_SETUPS: dict[tuple, tuple] = {}

#: The test jets of the aerodynamic virtual work (the keys of the generated projections).
_AERO_TESTS = tuple(gen.aero_projection({"v_1_0": 0.0, "w_1_0": 0.0}))
#: The (field, x-derivative) shapes the aerodynamic jets and test jets need.
_AERO_SHAPES = frozenset(
    [(a.split("_")[0], int(a.split("_")[1])) for a in gen.AERO_JETS]
    + [(t[0], int(t[1:])) for t in _AERO_TESTS]
)


def _family_shape(fam: Any, nodes: np.ndarray, k: int, bases: dict) -> np.ndarray:
    """``fam.shape(nodes, k)``, (count, nodes), with the non-rotating basis functions of a
    :class:`~rotorlab.blade.modes.ModeFamily` evaluated once for the families that share
    them (flap and lag: the same cantilever functions, kept in ``bases``): mode i is
    ``sum_j coefficients[j, i] B_j(x)``, the same products as ``shape``."""
    if not isinstance(fam, ModeFamily):  # e.g. a rigid blade's modes
        return fam.shape(nodes, k)
    key = (*fam.basis_key, k)
    if key not in bases:
        bases[key] = fam.basis(np.atleast_1d(span_stations(nodes)), k)
    return fam.coefficients.T @ bases[key]


def gen_fields() -> dict[str, int]:
    """The local fields and their highest x0-derivative in the generated tables."""
    kmax: dict[str, int] = {}
    for name in gen.JETS:
        f, k, _t = name.split("_")
        kmax[f] = max(kmax.get(f, 0), int(k))
    return kmax
