"""The trim's doors: :func:`trim` (keywords), :func:`solve_trim` (settings) and
:func:`sweep` (also behind ``rotorlab trim``).

Every door builds one :class:`~rotorlab.trim.settings.TrimSettings` and goes through
:func:`solve_trim`, which is :func:`build_trim_model` (the flap-equation model of the case
with the settings' parts) and the procedure's Newton solve:

    trim(case, procedure, inflow, **keywords)
        = solve_trim(case.with_parts(...).with_overrides(...), TrimSettings.build(...))

A case is a :class:`~rotorlab.parameters.RotorCase` object: names and files of cases are
resolved above this layer (:func:`rotorlab.cases.get_case`, :func:`rotorlab.cases.load`).
"""

from __future__ import annotations

import difflib
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_options
from rotorlab._fields import option_fields
from rotorlab._threads import with_limited_blas
from rotorlab.aero.geometry import SpanGeometry
from rotorlab.aero.pitch import PitchSchedule
from rotorlab.errors import InputError, SingularPeriodicSystemError, TrimError
from rotorlab.parameters import RotorCase, override_names
from rotorlab.periodic import PeriodicResponse
from rotorlab.periodic.response import spline_interpolant
from rotorlab.registry import plugin_getter
from rotorlab.trim.base import TrimContext, TrimProcedure
from rotorlab.trim.model import TrimModel, close
from rotorlab.trim.modes import flap_mode_of
from rotorlab.trim.result import FlapHarmonics, TrimResult
from rotorlab.trim.settings import PART_GROUPS, TrimSettings

__all__ = [
    "TrimSweep",
    "build_trim_model",
    "check_case",
    "get_trim",
    "solve_trim",
    "sweep",
    "trim",
]

#: A trim procedure from a registered name (``"propulsive"``, ``"moment"``), a class or an
#: instance; unknown names raise :class:`~rotorlab.errors.UnknownModelError`.
get_trim = plugin_getter("rotorlab.trim")
get_trim.__name__ = "get_trim"


def check_case(case: Any) -> RotorCase:
    """``case`` if it is a :class:`~rotorlab.parameters.RotorCase`; a case name or file is
    an :class:`~rotorlab.errors.InputError` that says what to call (names and files are
    resolved by :mod:`rotorlab.cases`, above the physics)."""
    if isinstance(case, RotorCase):
        return case
    if isinstance(case, str) or hasattr(case, "__fspath__"):
        raise InputError(
            f"case must be a RotorCase object, got {case!r}: resolve a case name or file "
            f"first, e.g. rotorlab.cases.get_case({str(case)!r})",
            parameter="case",
        )
    raise InputError(
        f"case must be a rotorlab.parameters.RotorCase, got {case!r}", parameter="case"
    )


def route_options(
    case: RotorCase, overrides: dict[str, Any], settings: TrimSettings
) -> tuple[dict[str, Any], dict[str, dict[str, Any]]]:
    """Split flat keywords into case parameters and the options of exactly one of the
    settings' parts (procedure, inflow model, solver): ``trim(inflow="my-inflow", k=1.2)``.

    Raises
    ------
    InputError
        A name two parts take (give it in that part's ``*_options``), or one that is
        neither a case parameter nor an option of a part (with the close matches).
    """
    names = override_names(case)
    accepted = {p: list(option_fields(getattr(settings, p))) for p in PART_GROUPS}
    case_values: dict[str, Any] = {}
    routed: dict[str, dict[str, Any]] = {p: {} for p in PART_GROUPS}
    for key, value in overrides.items():
        if key in names:
            case_values[key] = value
            continue
        takers = [p for p, opts in accepted.items() if key in opts]
        if len(takers) == 1:
            routed[takers[0]][key] = value
        elif len(takers) > 1:
            raise InputError(
                f"{key!r} is an option of the {' and the '.join(takers)}: pass it as "
                + " or ".join(f"{t}_options={{{key!r}: ...}}" for t in takers),
                parameter=key,
            )
        else:
            known = sorted(names)
            pool = known + [o for opts in accepted.values() for o in opts]
            close = difflib.get_close_matches(key, pool, n=3)
            hint = f" (did you mean {' or '.join(map(repr, close))}?)" if close else ""
            listed = "; ".join(
                f"{p} options: {', '.join(o) or 'none'}" for p, o in accepted.items()
            )
            raise InputError(
                f"unknown case parameter {key!r}{hint}: it is neither a parameter of the case "
                f"(known: {', '.join(known)}) nor an option of the inflow model, the trim "
                f"procedure or the periodic solver ({listed})",
                parameter=key,
            )
    return case_values, routed


def _harmonics_from(resp: Any, n_harmonics: int) -> FlapHarmonics:
    nodes = np.asarray(resp.psi, dtype=float)
    m = nodes.size
    uniform = close(nodes, 2.0 * np.pi * np.arange(m) / m)
    if uniform and m > 2 * n_harmonics:
        g = np.asarray(resp.q)[:, 0]
    else:
        m = max(256, 4 * n_harmonics + 4)
        g = np.asarray(resp(2.0 * np.pi * np.arange(m) / m))[:, 0]
    return FlapHarmonics.from_samples(g, n_harmonics)


def _superposed_response(model: TrimModel, u: np.ndarray) -> Any:
    """The 2-state response (g, g') for controls ``u`` from the unit responses."""
    resp = model.unit_response
    k = u.size
    P = np.zeros((2 * k, 2))
    P[:k, 0] = u
    P[k:, 1] = u
    base = resp.interpolant

    def interp(x):
        return np.asarray(base(x)) @ P

    return PeriodicResponse(
        psi=np.asarray(resp.psi),
        q=np.asarray(resp.q) @ P,
        period=resp.period,
        method=f"{resp.method} (superposition of unit-forcing responses)",
        interpolant=interp,
        diagnostics=dict(resp.diagnostics),
    )


def _collocation_response(model: TrimModel, loads: Any) -> Any:
    """(g, g') of the nonlinear flap solve on its collocation grid, with the trigonometric
    interpolant through the nodes."""
    psi = model.psi.copy()
    q = np.column_stack([loads.g, loads.g_dot])
    n = psi.size
    coef = np.fft.rfft(q, axis=0) / n
    weight = np.full(coef.shape[0], 2.0)
    weight[0] = 1.0
    if n % 2 == 0:
        weight[-1] = 1.0  # the Nyquist term: its cosine only
    k = np.arange(coef.shape[0])

    def series(x: Any) -> np.ndarray:
        x = np.atleast_1d(np.asarray(x, dtype=float))
        return np.real(np.exp(1j * np.outer(x, k)) @ (weight[:, None] * coef))

    return PeriodicResponse(
        psi=psi,
        q=q,
        period=2.0 * np.pi,
        method=model.flap_method,
        interpolant=series,
        diagnostics=dict(model.flap_diagnostics),
    )


def _prescribed_tip_response(model: TrimModel) -> Any:
    """(w_tip, w_tip') of a prescribed motion on the load grid, periodic spline."""
    q = np.column_stack([model.g_fixed, model.g_dot_fixed])
    return PeriodicResponse(
        psi=model.psi.copy(),
        q=q,
        period=2.0 * np.pi,
        method="prescribed motion (tip flap displacement)",
        interpolant=spline_interpolant(model.psi, q, 2.0 * np.pi),
        diagnostics={},
    )


@with_limited_blas
def build_trim_model(case: RotorCase, settings: TrimSettings) -> TrimModel:
    """The trim's flap-equation model of ``case`` with the parts of ``settings``: the
    case's aerodynamics and blade geometry, the settings' inflow, flap mode and solver."""
    c = check_case(case)
    pitch = settings.pitch
    fixed = (
        PitchSchedule(higher_harmonic=pitch.higher_harmonic)
        if pitch is not None
        else PitchSchedule()
    )
    return TrimModel(
        aero=c.aerodynamics,
        geometry=SpanGeometry(c.blade),
        inflow=settings.inflow,
        mode=flap_mode_of(c, settings.flap_mode),
        solver=settings.solver,
        mu=c.flight.mu,
        n_blades=c.rotor.n_blades,
        lock_number=c.rotor.lock_number,
        pitch_fixed=fixed,
        n_psi=settings.n_psi,
        span_points=settings.span_points,
        motion=settings.motion,
        aero_stations=settings.aero_stations,
    )


@with_limited_blas
def solve_trim(case: RotorCase, settings: TrimSettings | None = None) -> TrimResult:
    """Trim ``case`` with ``settings`` (default: the defaults): the one function every door
    of the trim goes through.

    Raises
    ------
    InputError
        Bad settings for this case (a start without every unknown of the procedure ...).
    TrimError
        The trim did not converge or is degenerate; ``.diagnostics`` has the residuals, the
        last iterate, the worst equation and the iterations.
    """
    c = check_case(case)
    s = settings if settings is not None else TrimSettings()
    proc: TrimProcedure = s.procedure
    model = build_trim_model(c, s)
    ctx = TrimContext(model=model, rotor=c.rotor, flight=c.flight)
    z0 = None
    if s.start is not None:
        missing = [k for k in proc.unknown_names if k not in s.start]
        if missing:
            raise InputError(
                f"start must give every unknown of {proc.name} trim {proc.unknown_names}, "
                f"missing {missing}",
                parameter="start",
            )
        z0 = np.array([float(s.start[k]) for k in proc.unknown_names])
    sol = proc.solve(ctx, start=z0)
    return _result(c, s, model, sol)


def _result(c: RotorCase, s: TrimSettings, model: TrimModel, sol: Any) -> TrimResult:
    """The :class:`TrimResult` of a converged Newton solution."""
    L = sol.loads
    ctl = sol.controls
    u = model.controls_vector(ctl["theta_0"], ctl["theta_1c"], ctl["theta_1s"], L.inflow)
    if s.motion is not None:
        response = _prescribed_tip_response(model)
        solver_name = "none"
    elif model.unit_response is not None:
        response = _superposed_response(model, u)
        solver_name = getattr(s.solver, "name", type(s.solver).__name__)
    else:
        response = _collocation_response(model, L)
        solver_name = response.method
    diagnostics = dict(sol.diagnostics)
    diagnostics["n_psi"] = int(model.psi.size)
    diagnostics["unknowns"] = sol.unknowns
    if model.states is not None:
        diagnostics["aero_states"] = {
            "stations": model.states.x.copy(),
            "psi": model.psi.copy(),
            "states": L.aero_states,
        }
    return TrimResult(
        procedure=s.procedure.name,
        inflow=s.inflow.name,
        mu=c.flight.mu,
        C_W=c.flight.C_W,
        theta_0=ctl["theta_0"],
        theta_1c=ctl["theta_1c"],
        theta_1s=ctl["theta_1s"],
        alpha_R=ctl["alpha_R"],
        lambda_0=L.inflow.lambda_0,
        lambda_c=L.inflow.lambda_c,
        lambda_s=L.inflow.lambda_s,
        lambda_i=L.inflow.lambda_i,
        C_T=ctl["C_T"],
        C_H=L.C_H,
        C_Y=L.C_Y,
        C_Q=L.C_Q,
        C_Mp=L.C_Mp,
        C_Mr=L.C_Mr,
        C_D=ctl["C_D"],
        flight_path_angle=c.flight.flight_path_angle,
        converged=sol.converged,
        iterations=sol.iterations,
        residuals=sol.residuals,
        flap_harmonics=_harmonics_from(response, s.n_harmonics),
        flap_response=response,
        flap_frequency=model.mode.frequency,
        solver=solver_name,
        case=c.name,
        pitch=attrs.evolve(
            model.pitch_fixed,
            theta_0=ctl["theta_0"],
            theta_1c=ctl["theta_1c"],
            theta_1s=ctl["theta_1s"],
        ),
        inflow_state=L.inflow,
        geometry=model.geometry,
        diagnostics=diagnostics,
    )


def trim(
    case: RotorCase,
    procedure: Any = None,
    inflow: Any = None,
    *,
    settings: TrimSettings | None = None,
    flap_mode: Any = None,
    rigid_flap: float | None = None,
    solver: Any = None,
    aerodynamics: Any = None,
    blade: Any = None,
    pitch: PitchSchedule | None = None,
    n_psi: int | None = None,
    span_points: tuple[int, int, int] | None = None,
    n_harmonics: int | None = None,
    tol: float | None = None,
    max_iter: int | None = None,
    start: dict[str, float] | None = None,
    motion: Any = None,
    aero_stations: int | None = None,
    procedure_options: dict[str, Any] | None = None,
    inflow_options: dict[str, Any] | None = None,
    solver_options: dict[str, Any] | None = None,
    aerodynamics_options: dict[str, Any] | None = None,
    blade_options: dict[str, Any] | None = None,
    **overrides: Any,
) -> TrimResult:
    """Trim the rotor of ``case`` (seed section 3.2): :class:`TrimSettings` from these
    keywords, then :func:`solve_trim`.

    Parameters
    ----------
    case : RotorCase
        The configuration (``rotorlab.cases.get_case("soft-inplane")``, a case file's
        ``.case``, or one built in Python).
    procedure : str, class or TrimProcedure, optional
        ``"propulsive"`` (default; given mu, C_W: solves theta_0, theta_1c, theta_1s,
        alpha_R, lambda_0) or ``"moment"`` (given mu, theta_0, alpha_R: solves C_T,
        theta_1c, theta_1s, lambda_0).
    inflow : str, class or InflowModel, optional
        ``"uniform"`` (default), ``"glauert"``, ``"drees"`` or a plugin (entry-point group
        ``rotorlab.inflow``).
    settings : TrimSettings, optional
        The settings the keywords change (default: the defaults).
    flap_mode : FlapMode, optional
        The first flap mode; default the blade's first rotating flap mode (Galerkin, 5
        cantilever modes).  ``RigidFlapMode(frequency=nu)`` gives the textbook rigid blade;
        ``rigid_flap=nu`` is the same.
    solver : str or PeriodicSolver, optional
        Periodic solver of the flap equation (default
        :data:`rotorlab.periodic.DEFAULT_SOLVER`) for an aerodynamics that declares
        ``affine_lift`` (superposed unit responses); the flap equation of any other model is
        solved with its actual loads by Newton's method on the Fourier collocation
        (:mod:`rotorlab.trim.nonlinear`), and ``solver`` is unused.
    aerodynamics : str, class or Aerodynamics, optional
        Replaces the case's aerodynamics (by the carry-options rule,
        :func:`rotorlab.registry.carry_part`: naming the case's own keeps its options).
        The section geometry (chord, X_A, pretwist) is always the blade's.
    blade : str, class, Blade or path, optional
        Replaces the case's blade: a registered name (group ``rotorlab.blades``), a class,
        an instance or a ``.csv`` table (see :meth:`RotorCase.with_parts`).
    pitch : PitchSchedule, optional
        Higher-harmonic pitch theta_H (its theta_0/1c/1s are ignored: they are trim
        variables or, for moment trim, ``theta_0`` of the case).  The built-in twist is the
        blade's pretwist.
    n_psi : int, optional
        Minimum number of azimuth points of the load integrals (default 40; with a
        non-affine aerodynamics also the collocation points of the flap solve, at least 64).
    span_points : tuple of 3 int, optional
        Gauss points on the reversed-flow, main and tip pieces of the span (default
        (8, 16, 6): spectral for the smooth quasi-steady loads; a model with kinks along
        the span, such as stall, converges only algebraically and may want more).
    n_harmonics : int, optional
        Harmonics of g_1T reported in ``flap_harmonics`` (default 10).
    tol, max_iter : optional
        Newton tolerance (force-coefficient units) and iteration limit: options of the
        procedure (defaults 1e-12, 40).
    start : dict, optional
        Starting values of the procedure's unknowns by name (e.g. another result's
        ``diagnostics["unknowns"]``); default the closed-form start.
    motion : callable, optional
        Prescribed blade motion ``motion(x, psi) -> rotorlab.aero.BladeMotion`` for
        "perfect matching" with an aeroelastic response (docs/theory/reading.md sec. 5): the
        trim equations are solved with the loads of this motion and Eq. 12 is not solved; the
        reported g_1T is its tip flap displacement.  With an aerodynamics with states, the
        states of this motion are solved for (their periodic state equations at the
        stations).
    aero_stations : int, optional
        Span stations at which an aerodynamics with states (``n_states`` > 0: ``unsteady``,
        ``dynamic-stall``) carries them in the trim's flap equation (default 8, as the
        equations of motion; docs/theory/aerodynamics.md section 7).
    procedure_options, inflow_options, solver_options, aerodynamics_options, blade_options
        Options of each part (``solver_options={"steps": 504}`` keeps the solver's other
        options; options without the part change the settings' or the case's own).
    **overrides
        Any flat case parameter (``mu=0.3``, ``C_W=0.006``, ``n_blades=2``, ``cd0=0``,
        ``reverse_flow=-1``, ``tip_loss=0.97``, ``lock_number=8``, ``theta_0=0.1432`` or
        ``"8.2deg"``, ``alpha_R=...``, the options of the case's aerodynamics and blade);
        angles accept pint quantities or strings.  A name that is no case parameter but an
        option of exactly one of the inflow model, the procedure and the periodic solver
        goes to that part (``trim(case, inflow="my-inflow", k=1.2)``).

    Returns
    -------
    TrimResult

    Raises
    ------
    InputError
        Bad parameters (C_W <= 0, mu < 0, a case name instead of a case, unknown names ->
        :class:`~rotorlab.errors.UnknownModelError`).
    TrimError
        The trim did not converge or is degenerate; ``.diagnostics`` has the residuals, the
        last iterate, the worst equation and the iterations.
    """
    # Length: the keyword door's signature (27 lines: every TrimSettings field and part
    # option is a keyword) and its numpydoc docstring (88 lines); the code below is 34
    # lines -- build the settings, route the overrides to their owners, solve_trim.
    base = check_case(case).with_parts(
        blade=blade,
        blade_options=check_options("blade_options", blade_options),
        aerodynamics=aerodynamics,
        aerodynamics_options=check_options("aerodynamics_options", aerodynamics_options),
    )
    s = TrimSettings.build(
        settings,
        procedure=procedure,
        procedure_options=procedure_options,
        inflow=inflow,
        inflow_options=inflow_options,
        solver=solver,
        solver_options=solver_options,
        tol=tol,
        max_iter=max_iter,
        flap_mode=flap_mode,
        rigid_flap=rigid_flap,
        n_psi=n_psi,
        span_points=span_points,
        n_harmonics=n_harmonics,
        start=start,
        motion=motion,
        aero_stations=aero_stations,
        pitch=pitch,
    )
    case_values, routed = route_options(base, overrides, s)
    s = s.with_parts(
        procedure_options=routed["procedure"],
        inflow_options=routed["inflow"],
        solver_options=routed["solver"],
    )
    c = base.with_overrides(**case_values) if case_values else base
    return solve_trim(c, s)


@attrs.frozen(kw_only=True, eq=False)
class TrimSweep:
    """Trim results over advance ratio for one procedure and inflow model.

    Attributes
    ----------
    procedure, inflow : str
        Names used.
    mu : tuple of float
        The requested advance ratios.
    results : tuple of TrimResult
        Converged points, in order of ``mu``.
    failures : dict
        mu -> the :class:`TrimError` (or InputError) message of the points that failed;
        a sweep records each failure and goes on.
    """

    procedure: str
    inflow: str
    mu: tuple[float, ...]
    results: tuple[TrimResult, ...]
    failures: dict[float, str]

    def column(self, name: str) -> np.ndarray:
        """One scalar field over the converged points (e.g. ``"theta_0"``)."""
        return np.array([getattr(r, name) for r in self.results], dtype=float)

    def plot(self, *others: TrimSweep, **kwargs: Any) -> Any:
        """Figs. 4-5 style figure of this sweep (and ``others``), see
        :func:`rotorlab.plotting.trim.plot_trim_sweep`."""
        # start-up: the figure side (matplotlib) only when a figure is drawn; the physics
        # reaches rotorlab.plotting (outside the layers) only from plot() methods
        from rotorlab.plotting.trim import plot_trim_sweep

        return plot_trim_sweep([self, *others], **kwargs)

    def to_dict(self) -> dict[str, Any]:
        return {
            "procedure": self.procedure,
            "inflow": self.inflow,
            "mu": list(self.mu),
            "points": [r.to_dict() for r in self.results],
            "failures": {f"{k:g}": v for k, v in self.failures.items()},
        }


def sweep(
    case: RotorCase,
    procedure: Any = None,
    inflow: Any = None,
    mu: Any = (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4),
    **options: Any,
) -> TrimSweep:
    """Trim at each advance ratio of ``mu`` (seed Figs. 4-5); failures are recorded.

    Each point starts from the previous converged one (continuation), falling back to the
    closed-form start.  ``options`` are the keywords of :func:`trim` (``flap_mode=``,
    ``solver=``, case parameters ...).
    """
    base = check_case(case)
    results = []
    failures: dict[float, str] = {}
    mus = tuple(float(m) for m in np.atleast_1d(np.asarray(mu, dtype=float)))
    previous: dict[str, float] | None = None
    for m in mus:
        res = None
        # continuation: start from the previous converged point, else the closed form
        for start in ([previous] if previous is not None else []) + [None]:
            try:
                res = trim(base, procedure, inflow, mu=m, start=start, **options)
                break
            except (TrimError, SingularPeriodicSystemError) as exc:
                failures[m] = f"{type(exc).__name__}: {exc}"
        if res is None:
            previous = None
            continue
        failures.pop(m, None)
        previous = res.diagnostics["unknowns"]
        results.append(res)
    names = TrimSettings.build(procedure=procedure, inflow=inflow)
    return TrimSweep(
        procedure=results[0].procedure if results else names.procedure.name,
        inflow=results[0].inflow if results else names.inflow.name,
        mu=mus,
        results=tuple(results),
        failures=failures,
    )
