"""Fixed-frame stability of a rotor: exponents labelled by multiblade mode, body and inflow.

Each exponent of the rotor's fixed-frame (multiblade) system belongs to the coordinate
group holding most of its eigenvector's energy:

* blade coordinate j (of rotating frequency omega_j and generalised mass M_j) in each
  multiblade component: the *collective* (q_0) and the *differential* (q_d) with the energy
  N M_j (omega_j^2 |x|^2 + |x'|^2), each owning two exponents; the *cyclic* pair of harmonic
  k (q_kc, q_ks together) with (N/2) M_j (...), owning four: two *regressing* and two
  *advancing* (by the whirl rule of :mod:`rotorlab.rotor.multiblade`: the pattern whirls
  slower than the rotor, or faster), named "regressing lag 1", "advancing flap 1",
  "cyclic 2 regressing lag 1" for k >= 2;
* each body coordinate, M_ii (omega_i^2 |b|^2 + |b'|^2) with the body's own frequency
  (1/rev for a free coordinate), two exponents;
* the inflow states, |nu|^2: the uniform state (one exponent) and the two moment states
  together (two: `InflowDynamics.mode_groups`).

The assignment maximises the total energy fraction, every group getting exactly its number
of exponents and both members of a conjugate pair the same group (a small integer program
where the one-by-one Hungarian assignment would split a pair).  Frequencies are those of
the fixed frame: exact for the constant-coefficient hover system; for a Floquet analysis
over the blade passage (identical blades) or the revolution (dissimilar blades) each is
resolved to the branch nearest the frequency of the same mode in the azimuth-averaged
fixed-frame system, as :mod:`rotorlab.models.stability` does for a blade.

The numbers of exponents are those of uncoupled coordinates, except that the body's
coordinates share theirs: where the body is strongly coupled to the rotor (a free pitch-roll
body in forward flight, whose pitch owns its divergence, its attitude and a mode coupled
with the regressing flap while the roll owns one) each may hold one exponent more or less
than its own two, their total kept.  Where the counts still force it, an exponent takes
another group's name with a small ``energy_fraction``: read the fraction with the name.
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np
from scipy.optimize import Bounds, LinearConstraint, linear_sum_assignment, milp

from rotorlab.errors import ConvergenceError
from rotorlab.models.stability import ExponentTable, ModalExponent
from rotorlab.periodic import damping_ratio

__all__ = [
    "RotorExponent",
    "RotorStabilityResult",
    "label_rotor_modes",
    "mode_names",
    "rotor_stability",
]


@attrs.frozen(kw_only=True)
class RotorExponent(ModalExponent):
    """One exponent of the rotor in the fixed frame: a :class:`~rotorlab.models.
    ModalExponent` whose ``mode`` is a fixed-frame mode (``"regressing lag 1"``,
    ``"collective flap 1"``, ``"hub x"``, ``"inflow 0"`` ...) and whose ``imag`` is the
    fixed-frame frequency (per rev), with

    Attributes
    ----------
    whirl : float
        Signed whirl rate of a cyclic mode (+: with the rotor), NaN otherwise.
    """

    whirl: float = float("nan")


@attrs.frozen(kw_only=True, eq=False)
class RotorStabilityResult(ExponentTable):
    """The labelled fixed-frame exponents of a rotor at one linearisation point
    (``of``, ``least_damped``, ``upper``, ``is_stable`` as for a blade).

    Attributes
    ----------
    exponents : tuple of RotorExponent
    k : int
    method : str
        ``"constant coefficients"`` (hover, identical blades), ``"Floquet, blade
        passage"`` (identical blades) or ``"Floquet, revolution"``.
    eigenvalues : numpy.ndarray
        The exponents (per rev) with their fixed-frame frequencies, in the order of
        ``vectors``.
    vectors : numpy.ndarray
        Fixed-frame eigenvectors (at psi = 0), one column per eigenvalue (each exponent's
        ``index``); :attr:`eigenvectors` has them in the order of :attr:`exponents`.
    floquet : FloquetResult or None
    """

    exponents: tuple[RotorExponent, ...]
    k: int
    method: str
    eigenvalues: np.ndarray
    vectors: np.ndarray
    floquet: Any = None

    @property
    def eigenvectors(self) -> np.ndarray:
        """Fixed-frame eigenvectors, one column per exponent of :attr:`exponents` (what mode
        tracking across a sweep compares)."""
        return self.vectors[:, [e.index for e in self.exponents]]

    def to_dict(self) -> dict[str, Any]:
        return {
            "k": self.k,
            "method": self.method,
            "exponents": [e.to_dict() for e in self.exponents],
        }


def _groups(rotor: Any) -> list[dict[str, Any]]:
    """The coordinate groups of the fixed-frame states (module docstring)."""
    mb = rotor.multiblade
    N, n = rotor.n_blades, rotor.n_dof
    ns = mb.n_second_order
    model = rotor.model
    w2 = np.maximum(np.asarray(model.modal_frequencies, dtype=float) ** 2, 1e-12)
    M = np.asarray(model.modal_masses, dtype=float)
    comps = mb.components
    out = []
    for j, lab in enumerate(model.labels):
        k = 1
        while f"{k}c" in comps:
            idx = [comps.index(f"{k}c") * n + j, comps.index(f"{k}s") * n + j]
            out.append(
                dict(
                    name=lab,
                    kind="cyclic",
                    k=k,
                    dof=j,
                    pos=idx,
                    mult=4,
                    w=0.5 * N * M[j],
                    w2=w2[j],
                )
            )
            k += 1
        for c, kind in (("0", "collective"), ("d", "differential")):
            if c in comps:
                out.append(
                    dict(
                        name=f"{kind} {lab}",
                        kind=kind,
                        k=0,
                        dof=j,
                        pos=[comps.index(c) * n + j],
                        mult=2,
                        w=N * M[j],
                        w2=w2[j],
                    )
                )
    if rotor.body is not None:
        Mb = np.diag(np.asarray(rotor.body.matrices()[0], dtype=float))
        fb = rotor.body.frequencies()
        for i, lab in enumerate(rotor.body.labels):
            f2 = fb[i] ** 2 if fb[i] > 0 else 1.0
            out.append(
                dict(name=lab, kind="body", k=0, dof=i, pos=[N * n + i], mult=2, w=Mb[i], w2=f2)
            )
    if rotor.inflow is not None:
        groups = tuple(getattr(rotor.inflow, "mode_groups", ()))
        covered = sorted(i for _lab, states in groups for i in states)
        if covered != list(range(rotor.inflow.n_states)):
            # mode groups that do not partition the states: one group per state
            groups = tuple((lab, (i,)) for i, lab in enumerate(rotor.inflow.labels))
        for lab, states in groups:
            pos = [2 * ns + i for i in states]
            out.append(
                dict(name=lab, kind="inflow", k=0, dof=0, pos=pos, mult=len(pos), w=1.0, w2=None)
            )
    return out


def _pairs(eigenvectors: np.ndarray) -> list[tuple[int, ...]]:
    """The exponents as conjugate pairs (i, j) and single exponents (i,), from the
    eigenvectors: v_j is conj(v_i) up to a phase, |v_i^T v_j| = |v_i| |v_j|, and a real
    eigenvalue's vector is its own conjugate.  (The eigenvectors pair the exponents of a
    Floquet analysis too, whose frequencies are known only modulo the branch spacing.)"""
    V = np.asarray(eigenvectors, dtype=complex)
    norms = np.linalg.norm(V, axis=0)
    Vn = V / np.where(norms > 0, norms, 1.0)
    G = np.abs(Vn.T @ Vn)
    tol = 1e-6
    left = list(range(V.shape[1]))
    out: list[tuple[int, ...]] = []
    while left:
        i = left.pop(0)
        if G[i, i] >= 1.0 - tol:
            out.append((i,))
            continue
        cands = [j for j in left if G[i, j] >= 1.0 - tol]
        if cands:
            j = max(cands, key=lambda j: G[i, j])
            left.remove(j)
            out.append((i, j))
        else:
            out.append((i,))
    return out


def _assign_groups(rotor: Any, eigenvectors: Any) -> tuple[list[dict], np.ndarray, np.ndarray]:
    """The coordinate groups, the group of each exponent and its energy share (the
    assignment of the module docstring; independent of the frequency branch).

    The assignment maximises the total energy fraction with every group getting exactly
    its number of exponents and the two members of a conjugate pair (:func:`_pairs`; their
    fractions are equal) one group.  The exponents are assigned one by one first (Hungarian
    method); only if that splits a pair is the paired problem solved as a small integer
    program (``scipy.optimize.milp``).  Where no paired assignment exists (a group of odd
    size and no real exponent for it) the one-by-one assignment stands."""
    V = np.asarray(eigenvectors, dtype=complex)
    ns = rotor.multiblade.n_second_order
    groups = _groups(rotor)
    E = np.zeros((len(groups), V.shape[1]))
    for g, grp in enumerate(groups):
        for i in grp["pos"]:
            if grp["w2"] is None:
                E[g] += grp["w"] * np.abs(V[i]) ** 2
            else:
                E[g] += grp["w"] * (grp["w2"] * np.abs(V[i]) ** 2 + np.abs(V[ns + i]) ** 2)
    frac = E / np.where(E.sum(axis=0) > 0, E.sum(axis=0), 1.0)
    n = V.shape[1]
    # the exponents one by one first: when that splits no pair it is the optimum of the
    # paired problem too (which restricts it), and the integer program is not needed
    cols = [g for g, grp in enumerate(groups) for _ in range(grp["mult"])]
    rows, owner = linear_sum_assignment(-frac[cols].T)
    group_of = np.empty(n, dtype=int)
    group_of[rows] = np.asarray(cols)[owner]
    items = _pairs(V)
    if any(len(it) == 2 and group_of[it[0]] != group_of[it[1]] for it in items):
        pool = [g for g, grp in enumerate(groups) if grp["kind"] == "body"]
        paired = _assign_items(frac, [grp["mult"] for grp in groups], items, pool)
        if paired is not None:
            group_of = paired
    share = frac[group_of, np.arange(n)]
    return groups, group_of, share


def _assign_items(
    frac: np.ndarray,
    mult: list[int],
    items: list[tuple[int, ...]],
    pool: list[int] = (),
) -> np.ndarray | None:
    """The group of each exponent maximising sum frac[group, exponent] with group g
    holding mult[g] exponents and each item (a conjugate pair or a single exponent) in one
    group; None when that is infeasible.  The groups of ``pool`` (the body's coordinates)
    hold their total together, each within one exponent of its own number (a coupled
    body's pitch can own its divergence, its attitude and a mode shared with the rotor
    while the roll owns one).  x[item, group] binary, row-major."""
    n_items, n_groups = len(items), len(mult)
    if sum(mult) != sum(len(it) for it in items):
        return None
    gain = np.array([[frac[g, list(it)].sum() for g in range(n_groups)] for it in items])
    one = np.kron(np.eye(n_items), np.ones(n_groups))  # each item in one group
    size = np.array([len(it) for it in items], dtype=float)
    fill = np.kron(size[None, :], np.eye(n_groups))  # the exponents of each group
    lo = np.asarray(mult, float)
    hi = lo.copy()
    constraints = [LinearConstraint(one, 1.0, 1.0)]
    if len(pool) > 1:
        pool = list(pool)
        lo[pool] = np.maximum(lo[pool] - 1.0, 0.0)
        hi[pool] += 1.0
        total = float(sum(mult[g] for g in pool))
        constraints.append(LinearConstraint(fill[pool].sum(axis=0), total, total))
    res = milp(
        -gain.ravel(),
        constraints=[
            *constraints,
            LinearConstraint(fill, lo, hi),
        ],
        integrality=np.ones(n_items * n_groups),
        bounds=Bounds(0.0, 1.0),
    )
    if res.x is None or not res.success:
        return None
    chosen = np.argmax(res.x.reshape(n_items, n_groups), axis=1)
    group_of = np.empty(frac.shape[1], dtype=int)
    for it, g in zip(items, chosen, strict=True):
        group_of[list(it)] = g
    return group_of


def _cyclic_name(grp: dict, sense: str) -> str:
    prefix = "" if grp["k"] == 1 else f"cyclic {grp['k']} "
    return f"{prefix}{sense} {grp['name']}"


def label_rotor_modes(rotor: Any, eigenvalues: Any, eigenvectors: Any):
    """(names, energy fractions, whirl rates) of the eigenvalues of a constant fixed-frame
    matrix (module docstring); a cyclic mode's whirl is read from the member with
    imag >= 0."""
    lam = np.asarray(eigenvalues, dtype=complex)
    V = np.asarray(eigenvectors, dtype=complex)
    groups, group_of, share = _assign_groups(rotor, V)
    names, whirl = [], []
    for e in range(lam.size):
        grp = groups[group_of[e]]
        if grp["kind"] != "cyclic":
            names.append(grp["name"])
            whirl.append(float("nan"))
            continue
        v = V[:, e] if lam[e].imag >= 0 else np.conj(V[:, e])
        adv, reg = rotor.multiblade.whirl(v, grp["dof"], grp["k"])
        signed = abs(lam[e].imag) if adv >= reg else -abs(lam[e].imag)
        names.append(_cyclic_name(grp, "regressing" if signed < grp["k"] else "advancing"))
        whirl.append(float(signed))
    return names, [float(x) for x in share], whirl


def _label_periodic(rotor: Any, lam: np.ndarray, V: np.ndarray, A0: np.ndarray, branch: float):
    """Names, resolved frequencies, shares and whirl rates of Floquet exponents: each takes
    its coordinate group by energy, then, within the group, the name and frequency branch
    of the nearest mode of the azimuth-averaged system (where the whirl rule holds)."""
    lam0, V0 = np.linalg.eig(A0)
    names0, _s, whirl0 = label_rotor_modes(rotor, lam0, V0)
    groups, group_of, share = _assign_groups(rotor, V)
    _g, group0, _s0 = _assign_groups(rotor, V0)
    spacing = 2.0 * np.pi / branch
    names, omega, whirl = [], np.empty(lam.size), []
    for e in range(lam.size):
        cands = [
            (names0[j], abs(lam0[j].imag), whirl0[j])
            for j in range(lam0.size)
            if group0[j] == group_of[e]
        ] or [(groups[group_of[e]]["name"], abs(lam[e].imag), float("nan"))]
        best = None
        for name, f, w in cands:
            for sgn in (1.0, -1.0):
                jj = np.round((sgn * f - lam[e].imag) / spacing)
                cand = lam[e].imag + jj * spacing
                d = abs(cand - sgn * f)
                if best is None or d < best[0] - 1e-12:
                    best = (d, name, cand, w)
        names.append(best[1])
        omega[e] = best[2]
        whirl.append(best[3] if np.isnan(best[3]) else float(np.sign(best[3]) * abs(best[2])))
    return names, omega, [float(x) for x in share], whirl


def rotor_stability(
    rotor: Any, system: Any, *, k: int = 0, solver: Any = None
) -> RotorStabilityResult:
    """Labelled fixed-frame exponents of a rotor's perturbation system.

    Parameters
    ----------
    rotor : Rotor
    system : numpy.ndarray or LinearPeriodicSystem
        The constant fixed-frame matrix (identical blades in hover: its eigenvalues are the
        exponents), or the fixed-frame periodic system (:meth:`Rotor.fixed_frame_system`):
        Floquet over the blade passage 2 pi / N for identical blades, over the revolution
        otherwise.
    k : int
        The quasilinearization index (recorded).
    solver : PeriodicSolver
        For a periodic system (one that forms the monodromy).
    """
    if isinstance(system, np.ndarray):
        lam, V = np.linalg.eig(system)
        method, fl, period = "constant coefficients", None, None
    else:
        if solver is None:
            raise ConvergenceError("a periodic rotor system needs a periodic solver")
        if rotor.identical:
            fl = rotor.multiblade.fixed_frame_floquet(system, solver)
            method = "Floquet, blade passage"
        else:
            fl = solver.floquet(system.homogeneous())
            method = "Floquet, revolution"
        lam, V, period = np.asarray(fl.exponents), fl.eigenvectors, fl.period
        branch = period
        if rotor.identical and rotor.n_blades % 2 == 0:
            # G = S Phi(tau) flips the differential coordinate: a mode of mostly
            # differential motion (odd under S) appears shifted by N/2 per rev
            S = rotor.multiblade.sign_flip()
            parity = np.real(np.sum(np.conj(V) * S[:, None] * V, axis=0)) / np.sum(
                np.abs(V) ** 2, axis=0
            )
            lam = lam + 1j * np.where(parity < 0.0, 0.5 * rotor.n_blades, 0.0)
    if not np.all(np.isfinite(lam)):
        raise ConvergenceError("non-finite rotor exponents", exponents=lam)
    if period is None:
        names, share, whirl = label_rotor_modes(rotor, lam, V)
    else:
        # names and frequency branches from the azimuth-averaged fixed-frame system
        psi = np.linspace(0.0, branch, 32, endpoint=False)
        A0 = np.mean(system.A_grid(psi), axis=0)
        names, omega, share, whirl = _label_periodic(rotor, lam, V, A0, branch)
        lam = lam.real + 1j * omega
    zr = damping_ratio(lam)
    out = [
        RotorExponent(
            mode=names[i],
            k=int(k),
            real=float(lam[i].real),
            imag=float(lam[i].imag),
            damping_ratio=float(zr[i]),
            energy_fraction=share[i],
            whirl=whirl[i],
            index=i,
        )
        for i in range(lam.size)
    ]
    order = {nm: j for j, nm in enumerate(mode_names(rotor))}
    out.sort(key=lambda e: (order.get(e.mode, len(order)), -e.imag))
    return RotorStabilityResult(
        exponents=tuple(out), k=int(k), method=method, eigenvalues=lam, vectors=V, floquet=fl
    )


def mode_names(rotor: Any) -> list[str]:
    """Every mode name a rotor's exponents can carry, in the order results list them."""
    out = []
    for grp in _groups(rotor):
        if grp["kind"] == "cyclic":
            prefix = "" if grp["k"] == 1 else f"cyclic {grp['k']} "
            out += [f"{prefix}regressing {grp['name']}", f"{prefix}advancing {grp['name']}"]
        else:
            out.append(grp["name"])
    return out
