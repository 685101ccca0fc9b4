"""How a trim is computed: :class:`TrimSettings`, the one object every door builds.

:func:`rotorlab.trim.trim` (its keywords), a case file's ``[trim]`` section
(:mod:`rotorlab.cases`), the command line's flags (:mod:`rotorlab.cli`) and an
:class:`~rotorlab.analysis.AnalysisSettings` all hold the same :class:`TrimSettings`, and
:func:`rotorlab.trim.solve_trim` is the one function that trims a case with it.

The parts (trim procedure, inflow model, the flap equation's periodic solver) are held as
instances: their options are their fields, so the settings' defaults are the parts' own
defaults (one declaration each).  A part named in place of the settings' part follows the
carry-options rule of :func:`rotorlab.registry.carry_part` (:meth:`TrimSettings.with_parts`).
"""

from __future__ import annotations

import math
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_known, check_options
from rotorlab._fields import option
from rotorlab.errors import InputError
from rotorlab.periodic import DEFAULT_SOLVER
from rotorlab.registry import carry_part, get_registry
from rotorlab.trim.modes import FlapMode, RigidFlapMode

__all__ = ["PART_GROUPS", "TrimSettings"]

#: The parts of a trim and their entry-point groups.
PART_GROUPS = {
    "procedure": "rotorlab.trim",
    "inflow": "rotorlab.inflow",
    "solver": "rotorlab.periodic_solvers",
}

#: The default part of each group (a registered name; its options are the class's defaults).
DEFAULT_PARTS = {"procedure": "propulsive", "inflow": "uniform", "solver": DEFAULT_SOLVER}


def _part(group: str) -> Any:
    def convert(value: Any) -> Any:
        return get_registry(group).resolve(value)

    return convert


def _part_field(part: str, doc: str) -> Any:
    group = PART_GROUPS[part]
    return option(
        factory=lambda: get_registry(group).resolve(DEFAULT_PARTS[part]),
        kind="part",
        converter=_part(group),
        doc=doc,
    )


def _flap_mode(value: Any) -> Any:
    if value is None:
        return None
    if not isinstance(value, FlapMode):
        raise InputError(
            "flap_mode must be a rotorlab.trim.FlapMode (e.g. RigidFlapMode(frequency=1.15)) "
            f"or None (the blade's first rotating flap mode), got {value!r}",
            parameter="flap_mode",
        )
    return value


def _start(value: Any) -> Any:
    if value is None:
        return None
    given = check_options("start", value)
    bad = {
        k: v
        for k, v in given.items()
        if isinstance(v, bool)
        or not isinstance(v, int | float | np.integer | np.floating)
        or not math.isfinite(v)
    }
    if bad:
        raise InputError(
            f"start must give each unknown as a finite number (rad or a ratio), got {bad}",
            parameter="start",
        )
    return {k: float(v) for k, v in given.items()}


@attrs.frozen(kw_only=True)
class TrimSettings:
    """Everything a trim needs besides the case (seed section 3.2).

    Attributes
    ----------
    procedure : TrimProcedure
        ``propulsive`` (given mu, C_W) or ``moment`` (given mu, theta_0, alpha_R), a plugin;
        its options (``tol``, ``max_iter``, ``pitch_limit`` ...) are its fields.
    inflow : InflowModel
        ``uniform``, ``glauert``, ``drees`` or a plugin, with its options.
    solver : PeriodicSolver
        The periodic solver of the flap equation (default
        :data:`rotorlab.periodic.DEFAULT_SOLVER`) of an aerodynamics that declares
        ``affine_lift``; any other model's flap equation is solved on its Fourier
        collocation and the solver is unused.
    flap_mode : FlapMode or None
        The first flap mode; None: the blade's first rotating flap mode (Galerkin, 5
        cantilever modes).  ``RigidFlapMode(frequency=nu)`` gives the textbook rigid blade.
    n_psi : int
        Minimum number of azimuth points of the load integrals (with a non-affine
        aerodynamics also the collocation points of the flap solve, at least 64).
    span_points : tuple of 3 int
        Gauss points on the reversed-flow, main and tip pieces of the span.
    n_harmonics : int
        Harmonics of g_1T reported in ``flap_harmonics``.
    start : dict or None
        Starting values of the procedure's unknowns by name; None: the closed-form start.
    motion : callable or None
        Prescribed blade motion ``motion(x, psi) -> BladeMotion`` ("perfect matching").
    aero_stations : int
        Span stations at which an aerodynamics with states (``n_states`` > 0: ``unsteady``,
        ``dynamic-stall``) carries them in the trim's flap equation (default 8, as the
        equations of motion; docs/theory/aerodynamics.md section 7).
    pitch : PitchSchedule or None
        Higher-harmonic pitch theta_H (its theta_0/1c/1s are ignored).
    """

    procedure: Any = _part_field("procedure", "trim procedure")
    inflow: Any = _part_field("inflow", "inflow model of the trim")
    solver: Any = _part_field("solver", "periodic solver of the trim's flap equation")
    flap_mode: Any = option(
        None, kind="any", converter=_flap_mode, doc="flap mode (None: the blade's first)"
    )
    n_psi: int = option(
        40,
        kind="integer",
        low=3,  # 3 azimuths resolve the 1/rev pitch (1 and 2: a singular Jacobian)
        high=4096,
        doc="azimuths of the load integrals",
    )
    span_points: tuple[int, ...] = option(
        (8, 16, 6),
        kind="integers",
        low=1,
        high=1000,
        doc="Gauss points on the reversed-flow, main and tip pieces of the span",
    )
    n_harmonics: int = option(10, kind="integer", low=0, high=200, doc="harmonics of g_1T reported")
    start: dict | None = option(
        None, kind="any", converter=_start, doc="starting values of the unknowns"
    )
    motion: Any = option(None, kind="any", doc="prescribed blade motion (perfect matching)")
    aero_stations: int = option(
        8,
        kind="integer",
        low=1,
        high=256,
        doc="span stations at which an aerodynamics with states carries them in the trim",
    )
    pitch: Any = option(None, kind="any", doc="higher-harmonic pitch theta_H")

    def __attrs_post_init__(self) -> None:
        if len(self.span_points) != 3:
            raise InputError(
                "span_points must be three integers (Gauss points on the reversed-flow, main "
                f"and tip pieces of the span), got {self.span_points!r}",
                parameter="span_points",
            )

    def with_parts(
        self,
        *,
        procedure: Any = None,
        procedure_options: dict[str, Any] | None = None,
        inflow: Any = None,
        inflow_options: dict[str, Any] | None = None,
        solver: Any = None,
        solver_options: dict[str, Any] | None = None,
    ) -> TrimSettings:
        """These settings with parts replaced or their options changed, each by the
        carry-options rule (:func:`rotorlab.registry.carry_part`): a part named without
        options that is the settings' part keeps its options; options alone change the
        settings' part; another part keeps every option the two share."""
        changes = self._part_changes(
            procedure=(procedure, procedure_options),
            inflow=(inflow, inflow_options),
            solver=(solver, solver_options),
        )
        return attrs.evolve(self, **changes) if changes else self

    def _part_changes(self, **given: tuple[Any, dict[str, Any] | None]) -> dict[str, Any]:
        """The parts :meth:`with_parts` puts in place: part -> the new part, for each part
        given as ``(spec, options)`` with a spec or options."""
        changes: dict[str, Any] = {}
        for part, (spec, options) in given.items():
            if spec is None and not options:
                continue
            reg = get_registry(PART_GROUPS[part])
            changes[part] = carry_part(reg, getattr(self, part), spec, options)
        return changes

    @classmethod
    def build(cls, base: TrimSettings | None = None, **keywords: Any) -> TrimSettings:
        """Settings from the keywords of :func:`rotorlab.trim.trim` (``procedure``,
        ``procedure_options``, ``inflow``, ``inflow_options``, ``solver``,
        ``solver_options``, ``tol`` and ``max_iter`` (options of the procedure),
        ``flap_mode``, ``rigid_flap`` (a rigid flap mode of that frequency), ``n_psi``,
        ``span_points``, ``n_harmonics``, ``start``, ``motion``, ``aero_stations``,
        ``pitch``), applied to ``base`` (default: the defaults).  A keyword that is None is
        not given."""
        settings = base if base is not None else cls()
        kw = {k: v for k, v in keywords.items() if v is not None}
        check_known("trim setting", kw, _BUILD_KEYWORDS)
        for name in ("procedure_options", "inflow_options", "solver_options"):
            if name in kw:
                kw[name] = check_options(name, kw[name])
        proc_options = dict(kw.pop("procedure_options", None) or {})
        for name in ("tol", "max_iter"):
            if name in kw:
                proc_options.setdefault(name, kw.pop(name))
        changes = settings._part_changes(
            procedure=(kw.pop("procedure", None), proc_options),
            inflow=(kw.pop("inflow", None), kw.pop("inflow_options", None)),
            solver=(kw.pop("solver", None), kw.pop("solver_options", None)),
        )
        if "rigid_flap" in kw:
            if "flap_mode" in kw:
                raise InputError("give flap_mode or rigid_flap, not both", parameter="rigid_flap")
            kw["flap_mode"] = RigidFlapMode(frequency=kw.pop("rigid_flap"))
        # the new parts and the other settings in one evolve: the same settings as
        # with_parts and then an evolve of the rest (carry_part has checked the parts)
        changes.update(kw)
        return attrs.evolve(settings, **changes) if changes else settings

    @property
    def rigid_flap(self) -> float | None:
        """The frequency of a rigid flap mode (``RigidFlapMode``), else None."""
        mode = self.flap_mode
        return float(mode.frequency) if isinstance(mode, RigidFlapMode) else None


_BUILD_KEYWORDS = (
    "procedure",
    "procedure_options",
    "inflow",
    "inflow_options",
    "solver",
    "solver_options",
    "tol",
    "max_iter",
    "flap_mode",
    "rigid_flap",
    "n_psi",
    "span_points",
    "n_harmonics",
    "start",
    "motion",
    "aero_stations",
    "pitch",
)
