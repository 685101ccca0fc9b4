"""A blade whose sectional properties are given at stations along the span and interpolated.

Build one from arrays (:meth:`TabulatedBlade.nondimensional`, :meth:`from_dimensional`) or
from a CSV file with a header row of column names and a second row of units
(:meth:`TabulatedBlade.from_csv`)::

    x,   mass, flap_stiffness, lag_stiffness, torsion_stiffness, I_m2
    1,   kg/m, N*m**2,         N*m**2,        N*m**2,            kg*m
    0.0, 10.0, 2.0e5,          7.0e5,         4.0e4,             0.04
    ...

The first column is the span station: ``x`` (dimensionless, 0 = root, 1 = tip) or ``r``
(a length from the axis of rotation: the first row is the blade root, so e1 = r_0 / R, and
the last the tip).  Units ``1``, ``-`` or ``dimensionless`` mean "already nondimensional".
Missing columns take the defaults of :data:`rotorlab.blade.uniform.DEFAULT_SECTION`.

Between stations the properties are interpolated linearly (default) or by monotone cubic
Hermite (PCHIP); quadratures split at the stations so the kinks of the linear interpolant
cost no accuracy.
"""

from __future__ import annotations

import csv
import difflib
from collections.abc import Mapping
from pathlib import Path
from typing import Any, ClassVar

import attrs
import numpy as np

from rotorlab._fields import option
from rotorlab.blade.base import Blade, ReferenceScales, _span
from rotorlab.blade.sections import (
    FAMILY_STIFFNESS,
    SECTION_FIELDS,
    Sections,
    validate_sections,
)
from rotorlab.blade.uniform import DEFAULT_SECTION
from rotorlab.errors import InputError

__all__ = ["TabulatedBlade", "DIMENSIONAL_UNITS"]

#: SI unit each sectional field is converted to before nondimensionalising (see from_dimensional)
DIMENSIONAL_UNITS: dict[str, str] = {
    "mass": "kg/m",
    "flap_stiffness": "N*m**2",
    "lag_stiffness": "N*m**2",
    "torsion_stiffness": "N*m**2",
    "I_m2": "kg*m",
    "I_m3": "kg*m",
    "k_A": "m",
    "X_I": "m",
    "X_A": "m",
    "X_II": "m",
    "pretwist": "rad",
    "chord": "m",
}

_ALIASES = {
    "mass_per_length": "mass",
    "EI_flap": "flap_stiffness",
    "EI_3": "flap_stiffness",
    "EI_lag": "lag_stiffness",
    "EI_2": "lag_stiffness",
    "GJ": "torsion_stiffness",
    "theta_B": "pretwist",
}

_INTERPOLATIONS = ("linear", "pchip")
_NONDIM_UNITS = ("", "1", "-", "dimensionless", "nondimensional")


def _freeze(a: Any) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


def _arrays_eq(a: Mapping[str, np.ndarray], b: Mapping[str, np.ndarray]) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a)


def _canonical(name: str) -> str:
    key = name.strip()
    key = _ALIASES.get(key, key)
    if key not in SECTION_FIELDS:
        close = difflib.get_close_matches(key, list(SECTION_FIELDS) + list(_ALIASES), n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise InputError(
            f"unknown sectional property {name!r}{hint} Known: {', '.join(SECTION_FIELDS)}"
        )
    return key


@attrs.frozen(kw_only=True, eq=False)
class TabulatedBlade(Blade):
    """Sectional properties tabulated at span stations and interpolated (nondimensional).

    Attributes
    ----------
    stations : numpy.ndarray
        Increasing span stations x = x0 / l, from 0 (root) to 1 (tip), at least 2.
    values : dict of str to numpy.ndarray
        Every field of :class:`~rotorlab.blade.sections.Sections` (same references as
        :class:`~rotorlab.blade.uniform.UniformBlade`) at the stations.
    interpolation : str
        ``"linear"`` (default) or ``"pchip"``.
    hub_offset : float
        e1 / R.
    precone : float
        beta_p, rad.
    reference : ReferenceScales or None
        Dimensional scales when built from dimensional data.
    """

    name: ClassVar[str] = "tabulated"

    stations: np.ndarray = attrs.field(converter=_freeze)
    values: dict = attrs.field()
    interpolation: str = option(
        "linear", kind="name", choices=_INTERPOLATIONS, doc="interpolation between stations"
    )
    hub_offset: float = option(
        0.0, kind="length", low=0.0, high=0.9, high_open=True, doc="hub offset e1 / R"
    )
    precone: float = option(0.0, kind="angle", low=-0.35, high=0.35, doc="precone beta_p")
    reference: ReferenceScales | None = option(
        None, kind="any", is_option=False, doc="dimensional scales of the table"
    )
    _cache: dict = attrs.field(init=False, factory=dict, repr=False)
    _interp: Any = attrs.field(init=False, default=None, repr=False)

    def __attrs_post_init__(self) -> None:
        x = self.stations
        if x.ndim != 1 or x.size < 2:
            raise InputError(f"stations must be a 1-D array of >= 2 span stations, got {x!r}")
        if not np.all(np.isfinite(x)) or abs(x[0]) > 1e-12 or abs(x[-1] - 1) > 1e-12:
            raise InputError(
                f"stations must run from 0 (root) to 1 (tip), got {x[0]!r} ... {x[-1]!r}"
            )
        if np.any(np.diff(x) <= 0):
            raise InputError(f"stations must be strictly increasing, got {x!r}")
        full = {}
        for key, arr in dict(self.values).items():
            name = _canonical(key)
            a = np.broadcast_to(np.asarray(arr, dtype=float), x.shape).copy()
            full[name] = a
        for name in SECTION_FIELDS:
            if name not in full:
                if name in ("flap_stiffness", "lag_stiffness", "torsion_stiffness"):
                    raise InputError(f"TabulatedBlade needs the column {name!r} (no default)")
                full[name] = np.full(x.shape, DEFAULT_SECTION[name])
        validate_sections(full, x=x, owner="TabulatedBlade")
        frozen = {k: _freeze(full[k]) for k in SECTION_FIELDS}
        object.__setattr__(self, "values", frozen)
        object.__setattr__(self, "_interp", self._build_interpolants())

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TabulatedBlade):
            return NotImplemented
        return (
            np.array_equal(self.stations, other.stations)
            and _arrays_eq(self.values, other.values)
            and self.interpolation == other.interpolation
            and self.hub_offset == other.hub_offset
            and self.precone == other.precone
        )

    __hash__ = None  # type: ignore[assignment]

    def _build_interpolants(self) -> Any:
        if self.interpolation == "pchip":
            # start-up: scipy.interpolate (~0.18e9 instructions to import) only for a pchip
            # table; rotorlab.blade is imported by every command, most with a uniform blade
            from scipy.interpolate import PchipInterpolator

            stacked = np.array([self.values[k] for k in SECTION_FIELDS])
            return PchipInterpolator(self.stations, stacked, axis=1, extrapolate=False)
        return None

    # -- the Blade hook -------------------------------------------------------------------
    def sections(self, x: np.ndarray) -> Sections:
        """Interpolated sectional properties at stations ``x``."""
        xs = _span(x)
        if self.interpolation == "pchip":
            flat = self._interp(xs.ravel())
            data = {k: flat[i].reshape(xs.shape) for i, k in enumerate(SECTION_FIELDS)}
        else:
            data = {k: np.interp(xs, self.stations, self.values[k]) for k in SECTION_FIELDS}
        return Sections(x=xs, **data)

    def breakpoints(self) -> np.ndarray:
        """The stations (the interpolant's knots)."""
        return np.asarray(self.stations)

    # -- constructors ---------------------------------------------------------------------
    def scale_stiffness(self, family: str, factor: float) -> TabulatedBlade:
        """The table with the stiffness column of ``family`` times ``factor`` at every
        station (so :meth:`~rotorlab.blade.Blade.with_rotating_frequencies` keeps the shape
        of the distribution and scales it to the target frequency)."""
        field = FAMILY_STIFFNESS[family]
        values = dict(self.values)
        values[field] = np.asarray(self.values[field], dtype=float) * factor
        return attrs.evolve(self, values=values)

    @classmethod
    def nondimensional(
        cls,
        stations: Any,
        *,
        interpolation: str = "linear",
        hub_offset: float = 0.0,
        precone: float = 0.0,
        **values: Any,
    ) -> TabulatedBlade:
        """A tabulated blade from nondimensional arrays (or scalars, broadcast) by field name.

        Field names are those of :class:`~rotorlab.blade.sections.Sections` (``mass``,
        ``flap_stiffness``, ``lag_stiffness``, ``torsion_stiffness``, ``I_m2``, ...).
        """
        return cls(
            stations=stations,
            values=values,
            interpolation=interpolation,
            hub_offset=hub_offset,
            precone=precone,
        )

    @classmethod
    def from_uniform(cls, blade: Any, stations: Any = (0.0, 1.0), **options: Any) -> TabulatedBlade:
        """A tabulated copy of a uniform blade (its sections at ``stations``)."""
        x = np.asarray(stations, dtype=float)
        s = blade.sections(x)
        values = {k: getattr(s, k) for k in SECTION_FIELDS}
        return cls(
            stations=x,
            values=values,
            hub_offset=blade.hub_offset,
            precone=blade.precone,
            reference=blade.reference,
            **options,
        )

    @classmethod
    def from_dimensional(
        cls,
        stations: Any,
        *,
        radius: Any,
        rotor_speed: Any,
        reference_mass: Any = None,
        interpolation: str = "linear",
        hub_offset: Any = 0.0,
        precone: Any = 0.0,
        **values: Any,
    ) -> TabulatedBlade:
        """A tabulated blade from dimensional arrays (pint quantities, converted once).

        Parameters
        ----------
        stations
            Span stations x0 / l (dimensionless, 0 .. 1).
        radius, rotor_speed
            R (length) and Omega (angular velocity).
        reference_mass
            m0 (mass / length); default the mass per length at the root station.
        hub_offset
            e1, length.
        precone
            beta_p, angle.
        **values
            Sectional arrays by field name (or alias: ``mass_per_length``, ``EI_flap``,
            ``EI_lag``, ``GJ``), each a pint quantity of the dimension of
            :data:`DIMENSIONAL_UNITS` (plain numbers are read in those SI units).
        """
        # start-up: pint (~0.7 s to import) only for a blade built from quantities
        from rotorlab.units import magnitude

        r = magnitude(radius, "radius", "m")
        om = magnitude(rotor_speed, "rotor_speed", "rad/s")
        canon = {_canonical(k): v for k, v in values.items()}
        if "mass" not in canon:
            raise InputError("TabulatedBlade.from_dimensional needs mass (mass per length)")
        mass = np.asarray(magnitude(canon["mass"], "mass", "kg/m"), dtype=float)
        m0 = (
            float(np.atleast_1d(mass)[0])
            if reference_mass is None
            else magnitude(reference_mass, "reference_mass", "kg/m")
        )
        for name, v in (("radius", r), ("rotor_speed", om), ("reference_mass", m0)):
            if not (np.isscalar(v) and np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be a finite scalar > 0, got {v!r}")
        ref = ReferenceScales(radius=r, rotor_speed=om, mass_per_length=m0)
        scale = {
            "kg/m": m0,
            "N*m**2": ref.stiffness,
            "kg*m": ref.inertia,
            "m": r,
            "rad": 1.0,
        }
        nondim = {}
        for name, value in canon.items():
            unit = DIMENSIONAL_UNITS[name]
            nondim[name] = np.asarray(magnitude(value, name, unit), dtype=float) / scale[unit]
        return cls(
            stations=stations,
            values=nondim,
            interpolation=interpolation,
            hub_offset=magnitude(hub_offset, "hub_offset", "m") / r,
            precone=magnitude(precone, "precone", "rad"),
            reference=ref,
        )

    @classmethod
    def from_csv(
        cls,
        path: str | Path,
        *,
        radius: Any = None,
        rotor_speed: Any = None,
        reference_mass: Any = None,
        interpolation: str = "linear",
        precone: Any = 0.0,
    ) -> TabulatedBlade:
        """Read a table of stations from CSV (header row of names, then a units row).

        Parameters
        ----------
        path
            The CSV file.
        radius
            R (length).  Needed for dimensional columns; with an ``r`` station column it
            defaults to the last station (the tip).
        rotor_speed
            Omega (angular velocity), needed for dimensional columns.
        reference_mass, interpolation, precone
            As :meth:`from_dimensional`.
        """
        path = Path(path)
        names, units, data = _read_table(path)
        columns = dict(zip(names[1:], data[:, 1:].T, strict=True))
        col_units = dict(zip(names[1:], units[1:], strict=True))
        dimensional = any(u.lower() not in _NONDIM_UNITS for u in units[1:])
        stations, hub, radius = _stations(path, names[0], units[0], data[:, 0], radius)
        if not dimensional:
            return cls.nondimensional(
                stations,
                interpolation=interpolation,
                hub_offset=hub,
                precone=precone,
                **columns,
            )
        if radius is None or rotor_speed is None:
            raise InputError(
                f"blade table {str(path)!r} has dimensional columns: give radius and rotor_speed"
            )
        # start-up: pint (~0.7 s to import) only for a dimensional table
        from rotorlab.units import Q_

        return cls.from_dimensional(
            stations,
            radius=radius,
            rotor_speed=rotor_speed,
            reference_mass=reference_mass,
            interpolation=interpolation,
            hub_offset=Q_(hub * _radius_m(radius), "m"),
            precone=precone,
            **_quantities(path, columns, col_units),
        )


def _read_table(path: Path) -> tuple[list[str], list[str], np.ndarray]:
    """The column names, the units row and the numbers of a blade table's CSV file."""
    try:
        with path.open(newline="") as fh:
            rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
    except OSError as exc:
        raise InputError(f"cannot read blade table {str(path)!r}: {exc}") from exc
    if len(rows) < 4:
        raise InputError(
            f"blade table {str(path)!r} needs a header row, a units row and >= 2 stations"
        )
    names = [c.strip() for c in rows[0]]
    units = [c.strip() for c in rows[1]]
    if len(units) != len(names):
        raise InputError(
            f"blade table {str(path)!r}: the units row has {len(units)} entries for "
            f"{len(names)} columns"
        )
    try:
        data = np.array([[float(c) for c in row] for row in rows[2:]], dtype=float)
    except ValueError as exc:
        raise InputError(f"blade table {str(path)!r}: non-numeric entry ({exc})") from exc
    if data.shape[1] != len(names):
        raise InputError(f"blade table {str(path)!r}: ragged rows")
    return names, units, data


def _stations(
    path: Path, name: str, unit: str, column: np.ndarray, radius: Any
) -> tuple[np.ndarray, float, Any]:
    """The span stations x0 / l of a table's first column (``x``, or ``r`` with its unit),
    the hub offset e1 / R and the radius (an ``r`` column's tip when none is given)."""
    if name == "x":
        return column, 0.0, radius
    if name != "r":
        raise InputError(
            f"blade table {str(path)!r}: the first column must be 'x' (span fraction) or "
            f"'r' (radial station), got {name!r}"
        )
    # start-up: pint (~0.7 s to import) only for a table of radial stations with a unit
    from rotorlab.units import Q_, magnitude

    r_st = Q_(column, unit)
    if radius is None:
        radius = r_st[-1]
    r_m = r_st.to("m").magnitude
    rad_m = magnitude(radius, "radius", "m")
    stations = (r_m - r_m[0]) / (r_m[-1] - r_m[0])
    hub = r_m[0] / rad_m
    if abs(r_m[-1] - rad_m) > 1e-9 * rad_m:
        raise InputError(
            f"blade table {str(path)!r}: the last station r = {r_m[-1]!r} m must be the "
            f"tip, radius = {rad_m!r} m"
        )
    return stations, hub, radius


def _quantities(path: Path, columns: dict, col_units: dict) -> dict[str, Any]:
    """The columns of a dimensional table as pint quantities, by canonical field name."""
    from rotorlab.units import Q_  # start-up: pint, see TabulatedBlade.from_csv

    quantities: dict[str, Any] = {}
    for name, col in columns.items():
        unit = col_units[name]
        canon = _canonical(name)
        if unit.lower() in _NONDIM_UNITS:
            raise InputError(
                f"blade table {str(path)!r}: column {name!r} has no unit in a dimensional "
                f"table; expected a unit of {DIMENSIONAL_UNITS[canon]}"
            )
        try:
            quantities[canon] = Q_(col, unit)
        except Exception as exc:  # pint raises several types for bad unit strings
            raise InputError(
                f"blade table {str(path)!r}: cannot read unit {unit!r} of column {name!r}"
            ) from exc
    return quantities


def _radius_m(radius: Any) -> float:
    from rotorlab.units import magnitude  # start-up: pint, see TabulatedBlade.from_csv

    return magnitude(radius, "radius", "m")
