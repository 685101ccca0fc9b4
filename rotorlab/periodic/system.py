"""Linear periodic systems ``q'(psi) = A(psi) q(psi) + f(psi)`` with ``A(psi + T) = A(psi)``.

A :class:`LinearPeriodicSystem` is what every :class:`~rotorlab.periodic.base.PeriodicSolver`
consumes.  It is built either from Python callables (``A(psi) -> (n, n)``,
``f(psi) -> (n,)``) or from Fourier coefficients (:meth:`LinearPeriodicSystem.from_fourier`,
:meth:`LinearPeriodicSystem.from_cos_sin`); the latter is evaluated on a whole grid of azimuths
with one matrix product (:meth:`LinearPeriodicSystem.A_grid`), which is what makes the solvers
fast.

The independent variable is the azimuth ``psi = Omega t`` (radians, nondimensional time); the
period ``T`` defaults to ``2 pi`` (one rotor revolution).  Everything here is plain numpy: a
pint quantity is refused with a message that says how to convert it
(:func:`rotorlab.units.magnitude`).

References
----------
Seed paper, section 3.3, Eqs. (18)-(19) (``Z(psi)`` is ``f``, ``L(psi)`` is ``A``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from rotorlab.errors import InputError

__all__ = ["LinearPeriodicSystem"]

ArrayFunc = Callable[[Any], Any]

#: The trigonometric tables of :meth:`LinearPeriodicSystem._trig` kept (least recently
#: used dropped first): a transition-matrix analysis meets about six grids.
_TRIG_TABLE_COUNT = 16
_TRIG_TABLES: dict[tuple, np.ndarray] = {}


def _refuse_quantity(name: str, value: Any) -> None:
    if hasattr(value, "magnitude") and hasattr(value, "units"):
        raise InputError(
            f"{name} must be a plain number (azimuth in radians), got the quantity {value!r}; "
            "convert it with rotorlab.units.magnitude(value, name, 'radian') first"
        )


def _check_period(period: Any) -> float:
    _refuse_quantity("period", period)
    if isinstance(period, bool) or np.ndim(period) != 0:
        raise InputError(f"period must be a real scalar > 0, got {period!r}")
    try:
        value = float(period)
    except (TypeError, ValueError) as exc:
        raise InputError(f"period must be a real scalar > 0, got {period!r}") from exc
    if not np.isfinite(value) or value <= 0.0:
        raise InputError(f"period must be finite and > 0 (radians of azimuth), got {period!r}")
    return value


def _real_array(name: str, value: Any, psi: Any = None) -> np.ndarray:
    _refuse_quantity(name, value)
    where = "" if psi is None else f" at psi={psi!r}"
    if np.iscomplexobj(value):
        raise InputError(f"{name} must be real{where}, got a complex array")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must return a real array{where}, got {value!r}") from exc
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite{where}, got {value!r}")
    return arr


class LinearPeriodicSystem:
    r"""The linear periodic system :math:`q' = A(\psi)\,q + f(\psi)`, period :math:`T`.

    Parameters
    ----------
    A
        The system matrix: a callable ``A(psi) -> (n, n)`` real array for a scalar azimuth
        ``psi`` (rad), or a constant ``(n, n)`` array.  With ``vectorized=True`` the callable
        must also accept a 1-D array of ``m`` azimuths and return ``(m, n, n)``.
    f
        The forcing: ``None`` (homogeneous system), a callable ``f(psi) -> (n,)`` (``(m, n)``
        for an array when ``vectorized=True``) or a constant ``(n,)`` array.
    period
        The period ``T`` of ``A`` and ``f`` in radians of azimuth (default ``2 pi``, one
        revolution); a plain finite number > 0.
    vectorized
        Whether the callables accept arrays of azimuths (see above).
    name
        Optional label used in ``repr`` and in result diagnostics.

    Raises
    ------
    InputError
        When ``A(0)`` is not a finite, real, square matrix, ``f(0)`` is not a finite real
        vector of length ``n``, or ``period`` is not a finite number > 0.

    Notes
    -----
    Construction calls ``A(0.0)`` and ``f(0.0)`` once to check them.  Periodicity of the
    callables is the caller's promise; it is not checked.

    Attributes
    ----------
    n : int
        Number of states.
    period : float
        Period ``T`` (rad).
    omega : float
        Fundamental frequency ``2 pi / T`` (per unit azimuth; 1 for ``T = 2 pi``).

    Examples
    --------
    >>> import numpy as np
    >>> sys = LinearPeriodicSystem(lambda psi: np.array([[0.0, 1.0], [-1.0 - 0.1 * np.cos(psi),
    ...                                                      -0.2]]))
    >>> sys.n, sys.period == 2 * np.pi
    (2, True)
    """

    def __init__(
        self,
        A: ArrayFunc | np.ndarray,
        f: ArrayFunc | np.ndarray | None = None,
        period: float = 2.0 * np.pi,
        *,
        vectorized: bool = False,
        name: str | None = None,
    ) -> None:
        self.period = _check_period(period)
        self.omega = 2.0 * np.pi / self.period
        self.name = name
        self._fourier: dict[str, np.ndarray] | None = None
        if not callable(A):
            a0 = self._check_matrix(_real_array("A", A))
            if not callable(f):
                self._init_fourier(a0, None, None, f, None, None)
                return
            if vectorized:

                def A(psi, _a0=a0):
                    return np.broadcast_to(_a0, np.shape(psi) + _a0.shape)

            else:

                def A(psi, _a0=a0):
                    return _a0

        self._A = A
        a0 = self._check_matrix(_real_array("A", A(0.0), 0.0))
        self.n = a0.shape[0]
        self._vectorized = bool(vectorized)
        if f is None:
            self._f: ArrayFunc | None = None
            self._f_const: np.ndarray | None = None
        elif callable(f):
            self._f = f
            self._f_const = None
            self._check_vector(_real_array("f", f(0.0), 0.0), "f")
        else:
            self._f = None
            self._f_const = self._check_vector(_real_array("f", f), "f")
        if self._vectorized:
            probe = np.array([0.0, 0.5 * self.period])
            self._check_grid_A(np.asarray(A(probe)), probe)
            if self._f is not None:
                self._check_grid_f(np.asarray(self._f(probe)), probe)
        self.is_forced = f is not None

    # -- construction from Fourier coefficients -------------------------------------------
    @classmethod
    def from_cos_sin(
        cls,
        A0: Any,
        A_cos: Any = None,
        A_sin: Any = None,
        f0: Any = None,
        f_cos: Any = None,
        f_sin: Any = None,
        period: float = 2.0 * np.pi,
        *,
        name: str | None = None,
    ) -> LinearPeriodicSystem:
        r"""A system given by real Fourier series (vectorised evaluation).

        .. math::

            A(\psi) = A_0 + \sum_{k=1}^{K} \left[A^c_k \cos(k\omega\psi)
                      + A^s_k \sin(k\omega\psi)\right],\qquad \omega = 2\pi/T,

        and the same for ``f`` (with its own number of harmonics).

        Parameters
        ----------
        A0
            Mean of ``A``, shape ``(n, n)``.
        A_cos, A_sin
            Cosine and sine coefficients, shape ``(K, n, n)``; row ``k - 1`` multiplies
            ``cos(k omega psi)``.  ``None`` means zero; if only one is given the other is zero.
        f0, f_cos, f_sin
            The same for the forcing: shapes ``(n,)`` and ``(K_f, n)``; all ``None`` for a
            homogeneous system.
        period
            ``T`` in radians (default ``2 pi``).
        name
            Optional label.
        """
        obj = cls.__new__(cls)
        obj.period = _check_period(period)
        obj.omega = 2.0 * np.pi / obj.period
        obj.name = name
        a0 = obj._check_matrix(_real_array("A0", A0), "A0")
        obj._init_fourier(a0, A_cos, A_sin, f0, f_cos, f_sin)
        return obj

    @classmethod
    def from_fourier(
        cls,
        A_coeffs: Any,
        f_coeffs: Any = None,
        period: float = 2.0 * np.pi,
        *,
        name: str | None = None,
        rtol: float = 1e-12,
    ) -> LinearPeriodicSystem:
        r"""A system given by complex exponential Fourier coefficients.

        .. math::

            A(\psi) = \sum_{k=-K}^{K} \hat A_k\, e^{i k \omega \psi},\qquad
            f(\psi) = \sum_{k=-K_f}^{K_f} \hat f_k\, e^{i k \omega \psi}.

        Parameters
        ----------
        A_coeffs
            Shape ``(2K + 1, n, n)``, complex; ``A_coeffs[K + k]`` is :math:`\hat A_k`
            (harmonic ``k`` runs from ``-K`` to ``K``).  ``A`` must be real, i.e.
            :math:`\hat A_{-k} = \overline{\hat A_k}`.
        f_coeffs
            Shape ``(2K_f + 1, n)`` with the same layout, or ``None``.
        period
            ``T`` in radians (default ``2 pi``).
        name
            Optional label.
        rtol
            Tolerance of the conjugate-symmetry check, relative to the largest coefficient.

        Raises
        ------
        InputError
            When the layout is wrong (even first dimension, non-square blocks) or the
            coefficients do not describe a real ``A`` (``f``).
        """
        a0, ac, as_ = _exp_to_cos_sin("A_coeffs", A_coeffs, rtol, matrix=True)
        if f_coeffs is None:
            f0 = fc = fs = None
        else:
            f0, fc, fs = _exp_to_cos_sin("f_coeffs", f_coeffs, rtol, matrix=False)
        return cls.from_cos_sin(a0, ac, as_, f0, fc, fs, period, name=name)

    @classmethod
    def from_samples(
        cls,
        A_samples: Any,
        f_samples: Any = None,
        period: float = 2.0 * np.pi,
        *,
        harmonics: int | None = None,
        name: str | None = None,
    ) -> LinearPeriodicSystem:
        r"""A Fourier system interpolating samples on a uniform azimuth grid.

        Parameters
        ----------
        A_samples
            ``(M, n, n)`` values ``A(psi_j)`` at ``psi_j = j T / M``, ``j = 0..M-1``.
        f_samples
            ``(M, n)`` values of ``f`` at the same azimuths, or ``None``.
        period
            ``T`` (rad).
        harmonics
            Harmonics kept (default ``(M - 1) // 2``, the most a grid of ``M`` points
            resolves without the Nyquist term; must not exceed it).

        Notes
        -----
        The coefficients are the discrete Fourier transform of the samples, so a
        trigonometric polynomial of degree ``<= harmonics`` is reproduced exactly and higher
        harmonics are aliased.  For an even ``M`` the Nyquist harmonic ``M / 2`` is dropped.
        Useful when ``A`` is only known on a grid (e.g. linearised about a computed periodic
        response).
        """
        a = _real_array("A_samples", A_samples)
        if a.ndim != 3 or a.shape[1] != a.shape[2] or a.shape[0] < 1:
            raise InputError(f"A_samples must have shape (M, n, n), got {a.shape}")
        M, n = a.shape[0], a.shape[1]
        Kmax = (M - 1) // 2
        K = Kmax if harmonics is None else int(harmonics)
        if not 0 <= K <= Kmax:
            raise InputError(
                f"harmonics must lie in [0, {Kmax}] for {M} samples, got {harmonics!r}"
            )

        def cs(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            c = np.fft.rfft(x, axis=0) / M
            return c[0].real, 2.0 * c[1 : K + 1].real, -2.0 * c[1 : K + 1].imag

        a0, ac, as_ = cs(a)
        f0 = fc = fs = None
        if f_samples is not None:
            fv = _real_array("f_samples", f_samples)
            if fv.shape != (M, n):
                raise InputError(f"f_samples must have shape ({M}, {n}), got {fv.shape}")
            f0, fc, fs = cs(fv)
        return cls.from_cos_sin(a0, ac, as_, f0, fc, fs, period, name=name)

    def _init_fourier(self, a0, a_cos, a_sin, f0, f_cos, f_sin) -> None:
        n = a0.shape[0]
        self.n = n
        ac, as_ = _pair("A_cos", a_cos, "A_sin", a_sin, (n, n))
        self._vectorized = True
        self._A = None
        self._f = None
        self._f_const = None
        forced = f0 is not None or f_cos is not None or f_sin is not None
        if f0 is None:
            f0a = np.zeros(n)
        else:
            f0a = self._check_vector(_real_array("f0", f0), "f0")
        fc, fs = _pair("f_cos", f_cos, "f_sin", f_sin, (n,))
        # one copy of the coefficients: the rows [A0; A^c; A^s] that A_grid multiplies, the
        # named blocks views into them
        K = ac.shape[0]
        rows = np.concatenate([a0.reshape(1, n * n), ac.reshape(-1, n * n), as_.reshape(-1, n * n)])
        f_rows = np.concatenate([f0a[None, :], fc, fs])
        Kf = fc.shape[0]
        self._fourier = {
            "A0": rows[0].reshape(n, n),
            "Ac": rows[1 : K + 1].reshape(K, n, n),
            "As": rows[K + 1 :].reshape(K, n, n),
            "f0": f_rows[0],
            "fc": f_rows[1 : Kf + 1],
            "fs": f_rows[Kf + 1 :],
            "A_rows": rows,
            "f_rows": f_rows,
        }
        self.is_forced = forced

    # -- checks ---------------------------------------------------------------------------
    def _check_matrix(self, a: np.ndarray, name: str = "A") -> np.ndarray:
        if a.ndim != 2 or a.shape[0] != a.shape[1] or a.shape[0] == 0:
            raise InputError(
                f"{name} must be a square (n, n) matrix with n >= 1, got shape {a.shape}"
            )
        return a

    def _check_vector(self, v: np.ndarray, name: str) -> np.ndarray:
        if v.shape != (self.n,):
            raise InputError(
                f"{name} must have shape ({self.n},) to match A of shape ({self.n}, {self.n}), "
                f"got shape {v.shape}"
            )
        return v

    def _check_grid_A(self, a: np.ndarray, psi: np.ndarray) -> np.ndarray:
        if a.shape != (psi.size, self.n, self.n):
            raise InputError(
                f"A evaluated on {psi.size} azimuths must have shape "
                f"({psi.size}, {self.n}, {self.n}), got {a.shape}"
            )
        if np.iscomplexobj(a):
            raise InputError("A must be real, got a complex array")
        if not np.all(np.isfinite(a)):
            bad = psi[np.nonzero(~np.all(np.isfinite(a), axis=(1, 2)))[0][0]]
            raise InputError(f"A must be finite, got a non-finite entry at psi={bad!r}")
        return np.asarray(a, dtype=float)

    def _check_grid_f(self, v: np.ndarray, psi: np.ndarray) -> np.ndarray:
        if v.shape != (psi.size, self.n):
            raise InputError(
                f"f evaluated on {psi.size} azimuths must have shape ({psi.size}, {self.n}), "
                f"got {v.shape}"
            )
        if np.iscomplexobj(v):
            raise InputError("f must be real, got a complex array")
        if not np.all(np.isfinite(v)):
            bad = psi[np.nonzero(~np.all(np.isfinite(v), axis=1))[0][0]]
            raise InputError(f"f must be finite, got a non-finite entry at psi={bad!r}")
        return np.asarray(v, dtype=float)

    # -- evaluation -----------------------------------------------------------------------
    @property
    def is_fourier(self) -> bool:
        """True when the system was built from Fourier coefficients."""
        return self._fourier is not None

    @property
    def vectorized(self) -> bool:
        """True when :meth:`A_grid` evaluates all azimuths at once (no Python loop)."""
        return self._vectorized

    def mean_A(self) -> np.ndarray | None:
        """The mean of ``A`` over a period, ``(n, n)``: its zeroth Fourier coefficient for a
        Fourier system, None for a callable one (average its samples)."""
        fo = self._fourier
        return None if fo is None else fo["A0"].copy()

    def A(self, psi: float) -> np.ndarray:
        """``A(psi)``, shape ``(n, n)``, for a scalar azimuth (rad)."""
        return self.A_grid(np.array([float(psi)]))[0]

    def f(self, psi: float) -> np.ndarray:
        """``f(psi)``, shape ``(n,)`` (zeros for a homogeneous system)."""
        return self.f_grid(np.array([float(psi)]))[0]

    def rhs(self, psi: float, q: np.ndarray) -> np.ndarray:
        """The right-hand side ``A(psi) q + f(psi)`` (for general-purpose integrators)."""
        return self.A(psi) @ q + self.f(psi)

    def A_grid(self, psi: Any) -> np.ndarray:
        """``A`` on a 1-D grid of azimuths: shape ``(m, n, n)``.

        Vectorised for Fourier systems and ``vectorized=True`` callables; a loop over the
        callable otherwise.  Each result is checked for shape and finiteness.
        """
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        if psi.ndim != 1:
            raise InputError(f"psi must be a scalar or a 1-D array, got shape {psi.shape}")
        fo = self._fourier
        if fo is not None:
            # one product [1, cos k w psi, sin k w psi] @ [A0; A^c; A^s] (a single large
            # allocation: large temporaries cost page faults)
            return (self._trig(psi, fo["Ac"].shape[0]) @ fo["A_rows"]).reshape(
                psi.size, self.n, self.n
            )
        if self._vectorized:
            return self._check_grid_A(np.asarray(self._A(psi)), psi)
        return self._check_grid_A(self._each(self._A, psi, "A", (self.n, self.n)), psi)

    def f_grid(self, psi: Any) -> np.ndarray:
        """``f`` on a 1-D grid of azimuths: shape ``(m, n)`` (zeros when unforced)."""
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        if psi.ndim != 1:
            raise InputError(f"psi must be a scalar or a 1-D array, got shape {psi.shape}")
        m, n = psi.size, self.n
        fo = self._fourier
        if fo is not None:
            return self._trig(psi, fo["fc"].shape[0]) @ fo["f_rows"]
        if self._f_const is not None:
            return np.broadcast_to(self._f_const, (m, n)).copy()
        if self._f is None:
            return np.zeros((m, n))
        if self._vectorized:
            return self._check_grid_f(np.asarray(self._f(psi)), psi)
        return self._check_grid_f(self._each(self._f, psi, "f", (self.n,)), psi)

    @staticmethod
    def _each(func: ArrayFunc, psi: np.ndarray, name: str, shape: tuple[int, ...]) -> np.ndarray:
        """``func`` at each azimuth, every value checked for its shape (a callable whose
        shape changes inside the period is refused at the first azimuth where it does)."""
        out = np.empty((psi.size, *shape))
        for i, p in enumerate(psi):
            v = _real_array(name, func(float(p)), float(p))
            if v.shape != shape:
                raise InputError(
                    f"{name} must keep its shape {shape} over the period: at psi={float(p)!r} "
                    f"it has shape {v.shape}",
                    parameter=name,
                )
            out[i] = v
        return out

    def _trig(self, psi: np.ndarray, K: int) -> np.ndarray:
        """``(m, 2K + 1)`` rows ``[1, cos(k w psi), sin(k w psi)]``, k = 1..K (read-only;
        the few grids a solver uses are kept: every system of an analysis meets the same
        step and sample azimuths)."""
        key = (psi.tobytes(), K, self.omega)
        out = _TRIG_TABLES.pop(key, None)
        if out is None:
            out = np.empty((psi.size, 2 * K + 1))
            out[:, 0] = 1.0
            if K:
                theta = np.outer(psi, self.omega * np.arange(1, K + 1))
                np.cos(theta, out=out[:, 1 : K + 1])
                np.sin(theta, out=out[:, K + 1 :])
            out.setflags(write=False)
            if len(_TRIG_TABLES) >= _TRIG_TABLE_COUNT:
                _TRIG_TABLES.pop(next(iter(_TRIG_TABLES)))
        _TRIG_TABLES[key] = out  # most recently used last
        return out

    # -- Fourier coefficients -------------------------------------------------------------
    def fourier_coefficients(
        self, harmonics: int, samples: int | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        r"""Complex exponential coefficients of ``A`` and ``f`` up to harmonic ``harmonics``.

        Exact (zero-padded or truncated) for Fourier systems; otherwise from the FFT of
        ``samples`` equally spaced samples (default ``4 * harmonics + 4``; at least
        ``2 * harmonics + 1``), which aliases harmonics above ``samples / 2`` onto the
        retained ones.

        Returns
        -------
        A_hat : numpy.ndarray
            Shape ``(2 H + 1, n, n)``; ``A_hat[H + k]`` multiplies ``exp(i k omega psi)``.
        f_hat : numpy.ndarray
            Shape ``(2 H + 1, n)``.
        """
        H = int(harmonics)
        n = self.n
        fo = self._fourier
        if fo is not None:
            A_hat = np.zeros((2 * H + 1, n, n), dtype=complex)
            f_hat = np.zeros((2 * H + 1, n), dtype=complex)
            A_hat[H] = fo["A0"]
            f_hat[H] = fo["f0"]
            for hat, c, s in ((A_hat, fo["Ac"], fo["As"]), (f_hat, fo["fc"], fo["fs"])):
                K = min(H, c.shape[0])
                if K:
                    ck = 0.5 * (c[:K] - 1j * s[:K])
                    hat[H + 1 : H + 1 + K] = ck
                    hat[H - K : H][::-1] = np.conj(ck)
            return A_hat, f_hat
        M = int(samples) if samples is not None else 4 * H + 4
        if M < 2 * H + 1:
            raise InputError(
                f"samples must be >= 2 * harmonics + 1 = {2 * H + 1} to resolve {H} harmonics, "
                f"got {M}"
            )
        psi = np.arange(M) * (self.period / M)
        Ah = np.fft.fft(self.A_grid(psi), axis=0) / M
        fh = np.fft.fft(self.f_grid(psi), axis=0) / M
        k = np.arange(-H, H + 1)
        return Ah[k % M], fh[k % M]

    # -- transformations ------------------------------------------------------------------
    def shifted(self, offset: float) -> LinearPeriodicSystem:
        """The same system seen from azimuth ``offset``: ``A_s(psi) = A(psi + offset)``.

        The Floquet multipliers do not depend on ``offset`` (the monodromy matrices are
        similar); the eigenvectors do.
        """
        offset = float(offset)
        fo = self._fourier
        if fo is not None:
            K = fo["Ac"].shape[0]
            Kf = fo["fc"].shape[0]

            def rot(c, s, kk):
                ph = self.omega * offset * np.arange(1, kk + 1)
                shape = (kk,) + (1,) * (c.ndim - 1)
                cs, sn = np.cos(ph).reshape(shape), np.sin(ph).reshape(shape)
                return c * cs + s * sn, s * cs - c * sn

            ac, as_ = rot(fo["Ac"], fo["As"], K)
            fc, fs = rot(fo["fc"], fo["fs"], Kf)
            return LinearPeriodicSystem.from_cos_sin(
                fo["A0"],
                ac,
                as_,
                fo["f0"] if self.is_forced else None,
                fc if self.is_forced else None,
                fs if self.is_forced else None,
                self.period,
                name=self.name,
            )
        A, f, vec = self._A, self._f, self._vectorized
        f_const = self._f_const
        f_new = None
        if f is not None:

            def f_new(psi):
                return f(psi + offset)

        elif f_const is not None:
            f_new = f_const
        return LinearPeriodicSystem(
            lambda psi: A(psi + offset), f_new, self.period, vectorized=vec, name=self.name
        )

    def homogeneous(self) -> LinearPeriodicSystem:
        """The homogeneous system ``q' = A q`` (forcing removed): itself when it has no
        forcing; a Fourier system shares its (already checked) coefficients of ``A``."""
        fo = self._fourier
        if fo is not None:
            if not self.is_forced:
                return self
            out = LinearPeriodicSystem.__new__(LinearPeriodicSystem)
            out.period, out.omega, out.name, out.n = self.period, self.omega, self.name, self.n
            out._vectorized, out._A, out._f, out._f_const = True, None, None, None
            f_rows = np.zeros((1, self.n))
            out._fourier = {
                **{key: fo[key] for key in ("A0", "Ac", "As", "A_rows")},
                "f0": f_rows[0],
                "fc": f_rows[1:1],
                "fs": f_rows[1:],
                "f_rows": f_rows,
            }
            out.is_forced = False
            return out
        return LinearPeriodicSystem(
            self._A, None, self.period, vectorized=self._vectorized, name=self.name
        )

    def __repr__(self) -> str:
        kind = "fourier" if self.is_fourier else ("vectorized" if self._vectorized else "callable")
        label = f" {self.name!r}" if self.name else ""
        return (
            f"<LinearPeriodicSystem{label} n={self.n} period={self.period:.6g} {kind}"
            f"{' forced' if self.is_forced else ''}>"
        )


def _pair(cname: str, c: Any, sname: str, s: Any, block: tuple[int, ...]):
    arrs = []
    for name, v in ((cname, c), (sname, s)):
        if v is None:
            arrs.append(None)
            continue
        a = _real_array(name, v)
        if a.ndim != 1 + len(block) or a.shape[1:] != block:
            raise InputError(
                f"{name} must have shape (K,) + {block} (row k-1 is harmonic k), got {a.shape}"
            )
        arrs.append(a)
    c_arr, s_arr = arrs
    if c_arr is None and s_arr is None:
        z = np.zeros((0,) + block)
        return z, z.copy()
    if c_arr is None:
        c_arr = np.zeros_like(s_arr)
    if s_arr is None:
        s_arr = np.zeros_like(c_arr)
    if c_arr.shape != s_arr.shape:
        raise InputError(
            f"{cname} and {sname} must have the same shape, got {c_arr.shape} and {s_arr.shape}"
        )
    return c_arr, s_arr


def _exp_to_cos_sin(name: str, coeffs: Any, rtol: float, *, matrix: bool):
    _refuse_quantity(name, coeffs)
    try:
        c = np.asarray(coeffs, dtype=complex)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be a numeric array, got {coeffs!r}") from exc
    nd = 3 if matrix else 2
    layout = "(2K + 1, n, n)" if matrix else "(2K + 1, n)"
    if c.ndim != nd or c.shape[0] % 2 == 0 or (matrix and c.shape[1] != c.shape[2]):
        raise InputError(f"{name} must have shape {layout} (harmonics -K..K), got {c.shape}")
    if not np.all(np.isfinite(c)):
        raise InputError(f"{name} must be finite")
    K = (c.shape[0] - 1) // 2
    scale = max(float(np.max(np.abs(c))), np.finfo(float).tiny)
    asym = float(np.max(np.abs(c[::-1] - np.conj(c))))
    if asym > rtol * scale:
        raise InputError(
            f"{name} must describe a real function: coefficient -k must be the conjugate of "
            f"coefficient k; largest mismatch {asym:.3g} (relative {asym / scale:.3g} > {rtol:g})"
        )
    c0 = c[K].real
    ck = c[K + 1 :]
    return c0, 2.0 * ck.real, -2.0 * ck.imag
