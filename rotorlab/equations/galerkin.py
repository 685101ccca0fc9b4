"""The span quadrature and the Galerkin tensors of the equations' weak form.

:class:`SpanRule` is the composite Gauss-Legendre rule over the span that keeps its
segments (the blade's property kinks), with the spectral cumulative-integration matrix the
non-local axial field needs; :func:`galerkin_tensors` projects a generated weak-form table
set (:mod:`rotorlab.equations._generated`, or the hub's ``_generated_hub``) on the modal
jets and test functions sampled on that rule's nodes,

    G(z, psi) = sum_r a_r(psi) [F_r + K_r z + Q_r(z, z)],

with the constant vectors F_r, matrices K_r and symmetric 3-tensors Q_r of the time
monomials a_r.  :class:`rotorlab.equations.assembly.Assembly` (the blade) and
:class:`rotorlab.equations.hub.HubAssembly` (the blade on a moving hub) build their
structural tensors with it.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from rotorlab._gauss import gauss_legendre

__all__ = ["SpanRule", "cumulative_matrix", "galerkin_tensors"]

#: The non-local fields of a table set: name -> the attribute of its definition
#: (U(x) = int_0^x g, g = sum a_r (lin_r z + z quad_r z)).
_NONLOCAL_TABLES = {"U2_0": "G2", "U2_1": "G2_T", "U2_2": "G2_TT", "U3_0": "G3", "U3_1": "G3_T"}


class SpanRule:
    """Composite Gauss-Legendre rule over the span [0, 1] that keeps its segments, with the
    spectral cumulative-integration matrix the non-local axial field needs.

    Parameters
    ----------
    points
        Total nodes, distributed over the segments in proportion to their length (at least
        16 per segment), as :class:`rotorlab.blade.modes.Quadrature` does.
    breakpoints
        Increasing stations including 0 and 1 (the blade's property kinks).
    """

    def __init__(self, points: int, breakpoints: Any) -> None:
        bp = np.asarray(breakpoints, dtype=float)
        nodes, weights, self.segments = [], [], []
        start = 0
        for a, b in zip(bp[:-1], bp[1:], strict=True):
            if b <= a:
                continue
            k = max(16, int(math.ceil(points * (b - a))))
            t, w = gauss_legendre(k)
            nodes.append(0.5 * (a + b) + 0.5 * (b - a) * t)
            weights.append(0.5 * (b - a) * w)
            self.segments.append((start, k, float(a), float(b)))
            start += k
        self.nodes = np.concatenate(nodes)
        self.weights = np.concatenate(weights)

    def cumulative(self) -> np.ndarray:
        """C with ``(C f)_n = int_0^{x_n} f dx`` for ``f`` sampled on the nodes.

        On each segment the integrand is replaced by its Legendre interpolant on the
        segment's Gauss nodes (exact for polynomials of degree < nodes per segment) and
        integrated exactly; earlier segments contribute their full Gauss sums.
        """
        n = self.nodes.size
        C = np.zeros((n, n))
        done = np.zeros(n)
        for start, k, a, b in self.segments:
            t, wt = gauss_legendre(k)
            V = np.polynomial.legendre.legvander(t, k - 1)  # V[j, p] = P_p(t_j)
            # Vint[j, p] = int_{-1}^{t_j} P_p: every degree's integral at once (the columns of
            # the identity as coefficient series; the trailing zeros leave each Clenshaw sum
            # as it is for the degree alone)
            Vint = np.polynomial.legendre.legval(
                t, np.polynomial.legendre.legint(np.eye(k), lbnd=-1.0, axis=0)
            ).T
            # Legendre coefficients of the interpolant: diag((2p+1)/2) V^T diag(w) f
            proj = ((2 * np.arange(k) + 1) / 2.0)[:, None] * (V.T * wt[None, :])
            sl = slice(start, start + k)
            C[sl, sl] = 0.5 * (b - a) * (Vint @ proj)
            C[sl, :] += done[None, :]
            done[sl] = self.weights[sl]
        return C


def cumulative_matrix(points: int = 96, breakpoints: Any = (0.0, 1.0)) -> np.ndarray:
    """The cumulative-integration matrix of :class:`SpanRule` (convenience)."""
    return SpanRule(points, breakpoints).cumulative()


def galerkin_tensors(
    tables: Any,
    coef: np.ndarray,
    W: np.ndarray,
    C: np.ndarray,
    B: dict[str, np.ndarray],
    Tm: dict[str, np.ndarray],
    n: int,
    triple: Any = None,
) -> tuple[list[tuple], np.ndarray, np.ndarray, np.ndarray]:
    """The Galerkin tensors of a weak-form table set: G = sum_r a_r (F_r + K_r z + Q_r(z, z)).

    Parameters
    ----------
    tables : module
        Generated tables (:mod:`rotorlab.equations._generated` or ``_generated_hub``):
        ``LOCAL``, ``G2``, ``G2_T``, ``G2_TT``, ``G3``, ``G3_T``, ``EU2``, ``EU3``, ``DG2``,
        ``DG3``.
    coef : numpy.ndarray
        The spatial coefficients on the span nodes, (N_COEFFICIENTS, nx).
    W, C : numpy.ndarray
        Quadrature weights (int ... dx0) and the cumulative-integration matrix
        (int_0^x0 ... dx0) on the nodes.
    B : dict
        Jet name -> (nx, n3) matrix, jet value = B @ z.
    Tm : dict
        Test jet name -> (nx, n) test-function matrix.
    n : int
        Number of equations (rows).
    triple : callable, optional
        ``sum_x a[x, i] b[x, j] c[x, k]`` (default a dense BLAS product; the hub-coupled
        tables, whose jets and tests are mostly zero columns, pass a sparse one).

    Returns
    -------
    keys, F, K, Q
        The time monomials (exponents over ``tables.TIME``) and the stacked vectors
        (r, n), matrices (r, n, n3) and symmetric 3-tensors (r, n, n3, n3).
    """
    stores: tuple[dict, dict, dict] = ({}, {}, {})  # F, K, Q by time monomial
    _triple_ = _triple if triple is None else triple
    _local_terms(tables, coef, W, C, B, Tm, _triple_, stores)
    _nonlocal_variations(tables, coef, W, W[None, :] - C, B, Tm, _triple_, stores)
    F, K, Q = stores
    keys = sorted(set(F) | set(K) | set(Q))
    n3 = next(iter(B.values())).shape[-1]
    Fa = np.array([F.get(k, np.zeros(n)) for k in keys])
    Ka = np.array([K.get(k, np.zeros((n, n3))) for k in keys])
    Qa = np.array([Q.get(k, np.zeros((n, n3, n3))) for k in keys])
    # symmetrise the quadratic forms in (j, k)
    return keys, Fa, Ka, 0.5 * (Qa + Qa.transpose(0, 1, 3, 2))


def _add(store: dict, key: tuple, value: np.ndarray) -> None:
    """Accumulate ``value`` on ``store[key]`` (a new key starts at ``value``)."""
    if key in store:
        store[key] = store[key] + value
    else:
        store[key] = value


def _tsum(a: tuple, b: tuple) -> tuple:
    """The exponents of the product of two time monomials."""
    return tuple(i + j for i, j in zip(a, b, strict=True))


def _local_terms(tables, coef, W, C, B, Tm, triple, stores) -> None:
    """The local terms of the weak form (``tables.LOCAL``) into ``stores`` = (F, K, Q); a
    term with a non-local field U(x) = int_0^x g (C @ g on the nodes) takes g's linear and
    quadratic maps of z from the field's own table."""
    F, K, Q = stores
    for te, terms in tables.LOCAL.items():
        Wt = W[:, None] * Tm[te]  # (nx, n)
        for tm, jets, ci in terms:
            c = coef[ci]
            nl = [j for j in jets if j.startswith("U")]
            if nl:
                if len(jets) != 1:
                    raise AssertionError(f"non-local jet with another jet in {te}")
                omega = C.T @ (c[:, None] * Wt)  # (nx, n): sum_x W c T C[x, xi]
                for tm2, jets2, ci2 in getattr(tables, _NONLOCAL_TABLES[nl[0]]):
                    c2 = coef[ci2]
                    key = _tsum(tm, tm2)
                    if len(jets2) == 1:
                        _add(K, key, omega.T @ (c2[:, None] * B[jets2[0]]))
                    elif len(jets2) == 2:
                        _add(Q, key, triple(omega * c2[:, None], B[jets2[0]], B[jets2[1]]))
                    else:  # pragma: no cover
                        raise AssertionError("constant term in a non-local field")
                continue
            cw = c[:, None] * Wt
            if len(jets) == 0:
                _add(F, tm, cw.sum(axis=0))
            elif len(jets) == 1:
                _add(K, tm, cw.T @ B[jets[0]])
            else:
                _add(Q, tm, triple(cw, B[jets[0]], B[jets[1]]))


def _nonlocal_variations(tables, coef, W, tail, B, Tm, triple, stores) -> None:
    """The variation of the non-local fields, int N(x) dg/d(te) T_te dx0 with
    N = tail @ E_U (``tail`` = int_x0^l ... dx0), into ``stores`` = (F, K, Q)."""
    F, K, Q = stores
    for EU, DG in ((tables.EU2, tables.DG2), (tables.EU3, tables.DG3)):
        for te, dterms in DG.items():
            Wt = W[:, None] * Tm[te]
            for tm2, jets2, ci2 in dterms:
                c2 = coef[ci2]
                for tm1, jets1, ci1 in EU:
                    c1 = coef[ci1]
                    key = _tsum(tm1, tm2)
                    base = Wt * c2[:, None]  # (nx, n)
                    if not jets1 and not jets2:
                        _add(F, key, base.T @ (tail @ c1))
                    elif jets1 and not jets2:
                        _add(K, key, (tail.T @ base).T @ (c1[:, None] * B[jets1[0]]))
                    elif jets2 and not jets1:
                        _add(K, key, (base * (tail @ c1)[:, None]).T @ B[jets2[0]])
                    else:
                        inner = tail @ (c1[:, None] * B[jets1[0]])  # (nx, 3n)
                        _add(Q, key, triple(base, inner, B[jets2[0]]))


def _triple(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """sum_x a[x, i] b[x, j] c[x, k] -> (i, j, k), as one BLAS product."""
    nx, ni = a.shape
    nj, nk = b.shape[1], c.shape[1]
    ab = (a[:, :, None] * b[:, None, :]).reshape(nx, ni * nj)
    return (ab.T @ c).reshape(ni, nj, nk)
