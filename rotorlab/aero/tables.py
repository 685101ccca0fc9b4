"""Airfoil tables: c_l, c_d, c_m against angle of attack and Mach number, in the C81 format.

C81 is the table format comprehensive rotor codes exchange (named after the Bell C81 code).
A file holds one airfoil: a header line with the name in columns 1-30 and six two-column
integers, the numbers of Mach numbers and angles of attack of the lift, drag and moment
tables (ML, NL, MD, ND, MM, NM); then the three tables in that order, each one line of Mach
numbers (columns 8 on, seven columns each) followed by one line per angle of attack (the
angle, deg, in columns 1-7, then the coefficient at each Mach number, seven columns each).
More than nine Mach numbers continue on the next line, which starts with seven blanks.
Fields are read by position (as the format is defined), so a table written with four
decimals (``-0.0123``) and one with three read alike; :func:`write_c81` writes the angles
with two decimals and each coefficient with as many decimals as fit in seven columns.

:class:`AirfoilTable` interpolates each coefficient by a tensor-product cubic spline: a
not-a-knot cubic spline in the angle of attack (periodic when the table spans a full turn
and its ends agree, as a table for reversed flow does) and a not-a-knot cubic spline in the
Mach number through the values of the angle splines, constant beyond the table's Mach
range.  The interpolant is twice continuously differentiable in both variables, so the
equations' Jacobians are continuous, and it is evaluated with complex arguments for the
complex step (the interval is found from the real part; the cubic is analytic in the
offset).

:class:`TableAerodynamics` is the strip theory of such a table (:mod:`rotorlab.aero.base`):
with the section's resultant velocity V = sqrt(U_T^2 + U_P^2), inflow angle
phi = atan2(U_P, U_T) and angle of attack

    alpha = theta - phi + (1 - x_A) b theta_dot U_T / V^2      (three-quarter-chord pitch rate)

at the local Mach number M = M_tip V, the loads per unit length by rho_A a b (Omega R)^2
(a the lift slope the Lock number is defined with) are

    p_z = (V / a)(c_l U_T - c_d U_P) + (b/2) U_T theta_dot
    p_y = -(V / a)(c_l U_P + c_d U_T) - (b/2) U_P theta_dot
    q_x = 2 b V^2 c_m / a + x_A b (V / a)(c_l U_T - c_d U_P) - (1/2)(1 - x_A) b^2 U_T theta_dot

(lift normal to the resultant velocity, drag along it, c_m about the quarter chord, and the
quasi-steady model's non-circulatory pitch-rate terms).  With the linear table c_l = a alpha,
c_d = c_d0, c_m = 0 these are the quasi-steady loads up to terms of second order in the
inflow angle.  The table covers reversed flow by itself (alpha near +-180 deg), so the
reversed-flow factor F does not apply.

References
----------
C81 format: R. G. Carlson, R. H. Blackwell, G. L. Commerford and P. H. Mirick, "Dynamic
stall modeling and correlation with experimental data on airfoils and rotors", NASA
CR-2172, 1974 (as used by the C81 and CAMRAD codes); W. Johnson, *Rotorcraft
Aeromechanics*, Cambridge, 2013, ch. 7 (section loads from tables).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.aero.base import Aerodynamics, SectionalLoads, SectionFlow
from rotorlab.aero.quasisteady import loads_with_reversed_flow
from rotorlab.errors import InputError

__all__ = [
    "SHIPPED_TABLES",
    "AirfoilTable",
    "CoefficientTable",
    "TableAerodynamics",
    "read_c81",
    "write_c81",
]

#: the tables shipped with rotorlab (``rotorlab/aero/data``), by name
SHIPPED_TABLES = {"naca0012": "naca0012.c81"}
_FIELD = 7
_PER_LINE = 9
COEFFICIENTS = ("cl", "cd", "cm")


class _Spline1D:
    """A not-a-knot (or periodic) cubic spline basis on knots, evaluated at complex points.

    ``weights(x)`` gives the (..., n) weights w with ``f(x) = w @ f_knots`` for every data
    vector f; ``coefficients(values)`` the piecewise cubic of given knot values.
    """

    def __init__(self, knots: np.ndarray, periodic: bool = False) -> None:
        # start-up: scipy.interpolate only for a table's spline
        from scipy.interpolate import CubicSpline

        self.knots = np.asarray(knots, dtype=float)
        self.periodic = periodic
        n = self.knots.size
        self.n = n
        eye = np.eye(n)
        if n == 1:
            self.basis = None
        else:
            bc = "periodic" if periodic else ("not-a-knot" if n > 2 else "not-a-knot")
            if periodic:
                eye = eye.copy()
                eye[-1] = eye[0]
            self.basis = CubicSpline(self.knots, eye, axis=0, bc_type=bc).c  # (4, n-1, n)
            if periodic:  # the last knot's value is the first one's
                self.basis[:, :, 0] += self.basis[:, :, -1]
                self.basis[:, :, -1] = 0.0

    def locate(self, x: Any) -> tuple[np.ndarray, Any]:
        """Interval index and offset of the (wrapped or clamped) points."""
        t = self.knots
        xr = np.real(x)
        if self.periodic:
            span = t[-1] - t[0]
            shift = np.floor((xr - t[0]) / span) * span
            x = x - shift
            xr = xr - shift
        else:
            x = np.where(xr < t[0], t[0] + 0.0 * x, x)
            x = np.where(xr > t[-1], t[-1] + 0.0 * x, x)
            xr = np.real(x)
        i = np.clip(np.searchsorted(t, xr, side="right") - 1, 0, self.n - 2)
        return i, x - t[i]

    def weights(self, x: Any) -> np.ndarray:
        """Cardinal weights (..., n) of the points ``x``."""
        return self.evaluate(self.basis, x)

    def coefficients(self, values: np.ndarray) -> np.ndarray:
        """The spline's piecewise cubic (4, n - 1, ...) through knot ``values`` (n, ...)."""
        return np.tensordot(self.basis, values, axes=([2], [0]))

    def evaluate(self, coefficients: np.ndarray | None, x: Any) -> np.ndarray:
        """The piecewise cubic ``coefficients`` (4, n - 1, ...) at the points ``x``:
        shape x.shape + the trailing shape (cardinal weights when they are the basis)."""
        x = np.asarray(x)
        if coefficients is None:
            return np.ones(x.shape + (1,))
        i, d = self.locate(x)
        c = coefficients[:, i]  # (4, ...x, ...)
        d = d.reshape(d.shape + (1,) * (c.ndim - 1 - d.ndim))
        return ((c[0] * d + c[1]) * d + c[2]) * d + c[3]


@attrs.frozen(eq=False, slots=False)
class CoefficientTable:
    """One coefficient tabulated on (alpha, Mach).

    Attributes
    ----------
    alpha : numpy.ndarray, shape (n_alpha,)
        Angles of attack, deg, increasing.
    mach : numpy.ndarray, shape (n_mach,)
        Mach numbers, increasing.
    values : numpy.ndarray, shape (n_alpha, n_mach)
    """

    alpha: np.ndarray = attrs.field(converter=lambda v: np.asarray(v, dtype=float))
    mach: np.ndarray = attrs.field(converter=lambda v: np.asarray(v, dtype=float))
    values: np.ndarray = attrs.field(converter=lambda v: np.asarray(v, dtype=float))

    def __attrs_post_init__(self) -> None:
        a, m, v = self.alpha, self.mach, self.values
        if a.ndim != 1 or m.ndim != 1 or v.shape != (a.size, m.size):
            raise InputError(
                f"a coefficient table needs alpha (n_a,), mach (n_m,) and values (n_a, n_m), "
                f"got shapes {a.shape}, {m.shape}, {v.shape}"
            )
        if a.size < 4 or np.any(np.diff(a) <= 0) or np.any(np.diff(m) <= 0):
            raise InputError(
                "a coefficient table needs at least 4 increasing angles of attack and "
                f"increasing Mach numbers, got alpha {a.tolist()} and mach {m.tolist()}"
            )
        if not np.all(np.isfinite(v)):
            raise InputError("a coefficient table's values must be finite")
        span = a[-1] - a[0]
        periodic = abs(span - 360.0) < 1e-9 and np.allclose(v[0], v[-1], atol=1e-12)
        spline = _Spline1D(np.radians(a), periodic)
        object.__setattr__(self, "_alpha_spline", spline)
        object.__setattr__(self, "_mach_spline", _Spline1D(m))
        # the angle spline of every Mach row, (4, n_a - 1, n_m); a single angle knot set
        # has no spline (CoefficientTable needs four)
        object.__setattr__(self, "_alpha_coefficients", spline.coefficients(v))

    @property
    def periodic(self) -> bool:
        """True when the table spans a full turn with equal ends (periodic spline)."""
        return self._alpha_spline.periodic

    def __call__(self, alpha: Any, mach: Any) -> np.ndarray:
        """The interpolated coefficient at angles ``alpha`` (rad) and Mach numbers ``mach``
        (broadcast; float or complex)."""
        alpha, mach = np.broadcast_arrays(np.asarray(alpha), np.asarray(mach))
        rows = self._alpha_spline.evaluate(self._alpha_coefficients, alpha)  # (..., n_m)
        wm = self._mach_spline.weights(mach)  # (..., n_m)
        return np.sum(rows * wm, axis=-1)


@attrs.frozen(eq=False)
class AirfoilTable:
    """c_l, c_d and c_m of one airfoil (:class:`CoefficientTable` each).

    Attributes
    ----------
    name : str
        At most 30 characters (the C81 header).
    cl, cd, cm : CoefficientTable
        Lift, drag and quarter-chord pitching moment (nose up) coefficients.
    source : str
        Where the numbers come from (kept in memory; C81 files have no place for it).
    """

    name: str
    cl: CoefficientTable
    cd: CoefficientTable
    cm: CoefficientTable
    source: str = ""

    def coefficients(self, alpha: Any, mach: Any) -> tuple[Any, Any, Any]:
        """(c_l, c_d, c_m) at ``alpha`` (rad) and ``mach``."""
        return self.cl(alpha, mach), self.cd(alpha, mach), self.cm(alpha, mach)

    @classmethod
    def shipped(cls, name: str) -> AirfoilTable:
        """A table shipped with rotorlab by name (:data:`SHIPPED_TABLES`)."""
        if name not in SHIPPED_TABLES:
            raise InputError(
                f"no shipped airfoil table {name!r}; shipped: {', '.join(SHIPPED_TABLES)} "
                "(or give the path of a C81 file)",
                parameter="table",
            )
        return read_c81(Path(__file__).with_name("data") / SHIPPED_TABLES[name])

    @classmethod
    def load(cls, table: Any) -> AirfoilTable:
        """A table from an AirfoilTable, a shipped name or a C81 file path."""
        if isinstance(table, AirfoilTable):
            return table
        if isinstance(table, str) and table in SHIPPED_TABLES:
            return cls.shipped(table)
        if isinstance(table, str | Path):
            return read_c81(table)
        raise InputError(
            f"table must be an AirfoilTable, a shipped name ({', '.join(SHIPPED_TABLES)}) or "
            f"a C81 file path, got {table!r}",
            parameter="table",
        )


# -- C81 ------------------------------------------------------------------------------------
def _fields(line: str, start: int, count: int, where: str) -> list[float]:
    out = []
    for j in range(count):
        text = line[start + j * _FIELD : start + (j + 1) * _FIELD]
        try:
            out.append(float(text))
        except ValueError:
            raise InputError(
                f"C81 {where}: field {j + 1} (columns {start + j * _FIELD + 1}-"
                f"{start + (j + 1) * _FIELD}) is {text!r}, not a number"
            ) from None
    return out


def _read_block(lines: list[str], pos: int, n_mach: int, n_alpha: int, name: str, path: str):
    def take(where: str) -> str:
        nonlocal pos
        if pos >= len(lines):
            raise InputError(f"C81 file {path}: ends inside the {name} table ({where})")
        pos += 1
        return lines[pos - 1]

    mach: list[float] = []
    while len(mach) < n_mach:
        k = min(_PER_LINE, n_mach - len(mach))
        mach += _fields(take("Mach numbers"), _FIELD, k, f"file {path}, {name} Mach numbers")
    alpha, rows = [], []
    for r in range(n_alpha):
        line = take(f"row {r + 1}")
        where = f"file {path}, {name} table row {r + 1}"
        alpha.append(_fields(line, 0, 1, where)[0])
        k = min(_PER_LINE, n_mach)
        row = _fields(line, _FIELD, k, where)
        while len(row) < n_mach:
            k = min(_PER_LINE, n_mach - len(row))
            row += _fields(take(f"row {r + 1} continued"), _FIELD, k, where)
        rows.append(row)
    try:
        table = CoefficientTable(alpha=alpha, mach=mach, values=rows)
    except InputError as exc:
        raise InputError(f"C81 file {path}, {name} table: {exc}") from None
    return table, pos


def read_c81(path: Any) -> AirfoilTable:
    """Read a C81 airfoil table (module docstring for the format).

    Raises
    ------
    InputError
        Naming the file, the table, the row and the columns of a field that is missing or
        not a number.
    """
    path = Path(path)
    try:
        lines = path.read_text().splitlines()
    except OSError as exc:
        raise InputError(
            f"cannot read the C81 file {path}: {exc} (the shipped tables are "
            f"{', '.join(SHIPPED_TABLES)})",
            parameter="table",
        ) from exc
    if not lines:
        raise InputError(f"C81 file {path} is empty", parameter="table")
    head = lines[0]
    name = head[:30].strip()
    try:
        counts = [int(head[30 + 2 * j : 32 + 2 * j]) for j in range(6)]
    except ValueError:
        raise InputError(
            f"C81 file {path}: the header must hold the name in columns 1-30 and six "
            f"two-column integers ML NL MD ND MM NM, got {head!r}"
        ) from None
    pos = 1
    tables = []
    for j, coef in enumerate(COEFFICIENTS):
        table, pos = _read_block(lines, pos, counts[2 * j], counts[2 * j + 1], coef, str(path))
        tables.append(table)
    return AirfoilTable(name, *tables, source=str(path))


def _fmt(value: float) -> str:
    for decimals in (4, 3, 2, 1, 0):
        text = f"{value:{_FIELD}.{decimals}f}"
        if len(text) == _FIELD:
            return text
    raise InputError(f"C81: the value {value!r} does not fit in seven columns")


def _wrapped(first: str, values: list[float]) -> list[str]:
    lines = []
    for start in range(0, max(len(values), 1), _PER_LINE):
        chunk = "".join(_fmt(v) for v in values[start : start + _PER_LINE])
        lines.append((first if start == 0 else " " * _FIELD) + chunk)
    return lines


def write_c81(table: AirfoilTable, path: Any) -> None:
    """Write ``table`` as a C81 file (angles with two decimals, coefficients with as many
    decimals as fit in seven columns)."""
    blocks = [table.cl, table.cd, table.cm]
    counts = []
    for b in blocks:
        if b.mach.size > 99 or b.alpha.size > 99:
            raise InputError("C81 holds at most 99 Mach numbers and 99 angles per table")
        counts += [b.mach.size, b.alpha.size]
    name = table.name[:30].ljust(30)
    out = [name + "".join(f"{c:2d}" for c in counts)]
    for b in blocks:
        out += _wrapped(" " * _FIELD, b.mach.tolist())
        for a, row in zip(b.alpha, b.values, strict=True):
            out += _wrapped(f"{a:{_FIELD}.2f}", row.tolist())
    Path(path).write_text("\n".join(out) + "\n")


# -- the strip theory of a table -------------------------------------------------------------
def _inflow_angle(U_T: Any, U_P: Any, V: Any) -> Any:
    """atan2(U_P, U_T) by half-angle formulas with a denominator >= V (analytic)."""
    fwd = np.real(U_T) >= 0.0
    a = 2.0 * np.arctan(U_P / np.where(fwd, V + U_T, V - U_T))
    return np.where(fwd, a, math.pi - a)


@attrs.frozen
class TableAerodynamics(Aerodynamics):
    """Strip theory of an airfoil table (module docstring).

    Parameters
    ----------
    table : str, path or AirfoilTable
        A shipped table name (``"naca0012"``), a C81 file or a table.
    tip_mach : float
        M_tip = Omega R / a_sound in [0, 1) (BO-105: 0.64); the tables' Mach numbers are
        looked up at M = M_tip V.
    lift_slope : float
        The a of the Lock number and of the loads' normalisation, per rad (default 2 pi,
        the paper's); it does not change the table's lift.
    tip_loss : float
        B: lift and moment on 0 <= x <= B, drag on the whole span.
    """

    name: ClassVar[str] = "table"
    affine_lift: ClassVar[bool] = False
    #: the table covers reversed flow itself; the loads change form at the reversal line
    reverse_flow: ClassVar[int] = -1

    table: Any = option(
        "naca0012",
        kind="part",
        doc="a shipped table name ('naca0012'), a C81 file or an AirfoilTable",
    )
    tip_mach: float = option(
        0.64, low=0.0, high=0.999, doc="tip Mach number M_tip = Omega R / a_sound"
    )
    lift_slope: float = option(
        2 * np.pi, kind="per_angle", low=0.1, high=20.0, doc="a of the normalisation, per rad"
    )
    tip_loss: float = option(1.0, low=0.5, high=1.0, doc="tip-loss factor B")
    #: the table itself (read once from ``table``)
    airfoil: AirfoilTable = attrs.field(init=False, eq=False, repr=False)

    def __attrs_post_init__(self) -> None:
        object.__setattr__(self, "airfoil", AirfoilTable.load(self.table))

    @property
    def cd0(self) -> float:
        """c_d at zero angle of attack and the three-quarter radius's hover Mach number
        0.75 M_tip (what the trim's starting estimate of the profile H-force reads)."""
        return float(self.airfoil.cd(0.0, 0.75 * self.tip_mach))

    def loads(self, flow: SectionFlow) -> SectionalLoads:
        """Loads of the module docstring for ``flow``."""
        U_T, U_P, thd = flow.U_T, flow.U_P, flow.theta_dot
        b, xa = flow.semichord, flow.ac_offset
        V2 = U_T * U_T + U_P * U_P
        V = np.sqrt(V2)
        alpha = flow.theta - _inflow_angle(U_T, U_P, V) + (1.0 - xa) * b * thd * U_T / V2
        cl, cd, cm = self.airfoil.coefficients(alpha, self.tip_mach * V)
        a = self.lift_slope
        lift_on = np.real(flow.x) <= self.tip_loss
        cl = np.where(lift_on, cl, 0.0)
        cm = np.where(lift_on, cm, 0.0)
        nc = np.where(lift_on, 0.5 * b * thd, 0.0)
        normal = V / a * (cl * U_T - cd * U_P)
        p_z = normal + nc * U_T
        p_y = -V / a * (cl * U_P + cd * U_T) - nc * U_P
        q_x = 2.0 * b * V2 * cm / a + xa * b * normal - (1.0 - xa) * b * nc * U_T
        return loads_with_reversed_flow(1, flow, p_z, p_y, q_x)

    def __repr__(self) -> str:
        return (
            f"TableAerodynamics(table={self.airfoil.name!r}, tip_mach={self.tip_mach}, "
            f"lift_slope={self.lift_slope:.6g}, tip_loss={self.tip_loss})"
        )
