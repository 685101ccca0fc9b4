"""How a case is analysed: :class:`AnalysisSettings`, the one object every door builds.

``Analysis(case, **keywords)``, a case file's ``[trim]``, ``[model]``, ``[analysis]`` and
``[solver]`` sections (:mod:`rotorlab.cases`), the command line's flags and a sweep's
points all hold one :class:`AnalysisSettings`, and
:meth:`rotorlab.analysis.Analysis.from_settings` is the one constructor they go through.
The trim's settings are a :class:`~rotorlab.trim.TrimSettings` inside it.
"""

from __future__ import annotations

import warnings
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_known, check_options
from rotorlab._fields import option, option_fields, unknown_options
from rotorlab.errors import InputError, OptionsNotCarried
from rotorlab.periodic import DEFAULT_SOLVER
from rotorlab.registry import carry_part, get_registry
from rotorlab.trim.settings import TrimSettings

__all__ = ["AnalysisSettings", "k_list"]

#: The model used when none is named (a registered name).
DEFAULT_MODEL = "cflt"
#: Largest quasilinearization index accepted (the equilibrium is converged far below it).
MAX_K = 20


def k_list(k: Any) -> tuple[int, ...]:
    """Stability indices from ``0``, ``(0, 1, 2)`` or ``"0,1,2"``: sorted, distinct,
    each in [0, MAX_K].

    Raises
    ------
    InputError
        For anything else, naming ``k`` and the value.
    """
    if isinstance(k, str):
        parts: list[Any] = [p for p in k.replace(" ", "").split(",") if p]
    else:
        if isinstance(k, np.ndarray):
            parts = list(k.ravel())
        else:
            parts = list(k) if isinstance(k, list | tuple | range) else [k]
    out = []
    for p in parts:
        if isinstance(p, bool | np.bool_):
            v = None
        elif isinstance(p, str):
            v = int(p) if p.lstrip("+-").isdigit() else None
        elif isinstance(p, int | np.integer):
            v = int(p)
        elif isinstance(p, float | np.floating) and float(p).is_integer():
            v = int(p)
        else:
            v = None
        if v is None or not 0 <= v <= MAX_K:
            raise InputError(
                f"k must be integers in [0, {MAX_K}] (e.g. 0,1,2), got {k!r}", parameter="k"
            )
        out.append(v)
    if not out:
        raise InputError(f"k must list at least one index, got {k!r}", parameter="k")
    return tuple(sorted(set(out)))


def _model_class(value: Any) -> type:
    return get_registry("rotorlab.models").class_of(value)


def _solver(value: Any) -> Any:
    return get_registry("rotorlab.periodic_solvers").resolve(value)


def _modes(value: Any) -> Any:
    if value is None:
        return None
    if isinstance(value, str):
        value = value.split(",")
    try:
        items = list(value)
    except TypeError:
        raise InputError(
            f"modes must be mode counts such as (2, 2, 2), got {value!r}", parameter="modes"
        ) from None
    out = []
    for v in items:
        if isinstance(v, str) and v.strip().lstrip("+").isdigit():
            v = int(v)
        if isinstance(v, bool) or not isinstance(v, int | np.integer):
            raise InputError(f"modes must be integers, got {value!r}", parameter="modes")
        out.append(int(v))
    return tuple(out)


@attrs.frozen(kw_only=True)
class AnalysisSettings:
    """Everything an analysis needs besides the case.

    Attributes
    ----------
    trim : TrimSettings
        How each point is trimmed (procedure, inflow, the flap equation's solver ...).
    model : type
        The aeroelastic model class (``"cflt"``, ``"flap-lag"`` or a plugin, by name or
        class; group ``rotorlab.models``).
    model_options : dict
        Further options of the model (its fields other than its inputs, ``modes`` and
        ``basis``: ``quadrature``, ``aero_points``, ``inflow`` ...).
    modes : tuple of int or None
        Mode counts, one per family of the model; None: the model's ``default_modes``.
    basis : int
        Galerkin basis of the rotating modes (paper: 5); also the basis of a blade rebuilt
        from target frequencies.
    solver : PeriodicSolver
        Periodic solver of the equilibrium and stability (default
        :data:`rotorlab.periodic.DEFAULT_SOLVER`: magnus4, 64 steps; the paper's method is
        ``"transition-matrix"``).
    k : tuple of int
        Stability indices (0: nonlinear terms deleted; k >= 1: about y^(k-1)).
    tol, max_iter : float, int
        Quasilinearization stopping rule (Eq. 29) and iteration limit.
    samples : int or None
        Evaluate the periodic systems on this many equally spaced azimuths and interpolate
        them by Fourier series (default 32: on the paper cases within 1.4e-7 of 64
        samples, which are within 2e-10 of exact evaluation, ``docs/validation/equations.md``;
        benchmarks/README.md, "Issue 15"); None: exactly at every azimuth a solver asks for.
    converge : bool or None
        Whether the equilibrium is iterated until Eq. 29 holds when the requested k need
        fewer iterates (the exponents are the same either way: stability at k is about
        y^(k - 1)).  None: :meth:`~rotorlab.analysis.Analysis.run` converges, a sweep stops
        at what k needs; True or False applies to both.  (A run policy: a case file does
        not carry it.)
    perfect_matching : bool
        Iterate the trim against the aeroelastic equilibrium
        (:meth:`~rotorlab.analysis.Analysis.match`).
    matching_tol, matching_iter : float, int
        Its stopping rule on the controls (rad) and iteration limit.
    """

    trim: TrimSettings = option(factory=TrimSettings, kind="part", doc="the trim's settings")
    model: type = option(
        factory=lambda: _model_class(DEFAULT_MODEL),
        kind="part",
        converter=_model_class,
        doc="aeroelastic model",
    )
    model_options: dict = option(factory=dict, kind="any", converter=dict, doc="model options")
    modes: tuple[int, ...] | None = option(
        None, kind="part", converter=_modes, doc="mode counts (None: the model's default)"
    )
    basis: int = option(
        5, kind="integer", low=1, high=40, doc="Galerkin basis of the rotating modes"
    )
    solver: Any = option(
        factory=lambda: _solver(DEFAULT_SOLVER),
        kind="part",
        converter=_solver,
        doc="periodic solver of the equilibrium and stability",
    )
    k: tuple[int, ...] = option((0, 1, 2), kind="part", converter=k_list, doc="stability indices")
    tol: float = option(
        1e-8, low=0.0, high=1.0, low_open=True, doc="quasilinearization tolerance (Eq. 29)"
    )
    max_iter: int = option(
        12, kind="integer", low=1, high=200, doc="quasilinearization iteration limit"
    )
    samples: int | None = option(
        32,
        kind="integer",
        low=8,
        high=4096,
        optional=True,
        doc="Fourier samples of the periodic systems (None: exact)",
    )
    converge: bool | None = option(
        None,
        kind="bool",
        optional=True,
        doc="iterate the equilibrium to Eq. 29 when k needs fewer iterates (None: run yes, "
        "sweeps no)",
    )
    perfect_matching: bool = option(False, kind="bool", doc="iterate trim and equilibrium")
    matching_tol: float = option(
        1e-7, low=0.0, low_open=True, doc="perfect matching tolerance on the controls, rad"
    )
    matching_iter: int = option(
        25, kind="integer", low=1, high=1000, doc="perfect matching iteration limit"
    )

    def __attrs_post_init__(self) -> None:
        _check_model_options(self.model, self.model_options)
        counts = self.model.mode_counts(self.effective_modes)
        for fam, n in zip(("flap", "lag", "torsion"), counts, strict=True):
            if n > self.basis:
                raise InputError(
                    f"modes: {n} {fam} modes but basis = {self.basis}; expected at most "
                    "basis modes per family",
                    parameter="modes",
                )

    @property
    def effective_modes(self) -> tuple[int, ...]:
        """The mode counts used: :attr:`modes`, or the model's ``default_modes``."""
        return tuple(self.model.default_modes if self.modes is None else self.modes)

    @property
    def counts(self) -> tuple[int, int, int]:
        """(N_F, N_L, N_T) of the effective modes."""
        return self.model.mode_counts(self.effective_modes)

    @property
    def model_name(self) -> str:
        return str(getattr(self.model, "name", self.model.__name__))

    @property
    def solver_name(self) -> str:
        return str(getattr(self.solver, "name", type(self.solver).__name__))

    def model_keywords(self) -> dict[str, Any]:
        """The keywords :func:`rotorlab.models.get_model` takes for these settings."""
        return {"modes": self.effective_modes, "basis": self.basis, **self.model_options}

    def with_model(
        self,
        model: Any = None,
        model_options: dict[str, Any] | None = None,
        modes: Any = None,
    ) -> AnalysisSettings:
        """These settings with the model replaced or its options changed, by the
        carry-options rule (:func:`rotorlab.registry.carry_part`): the same model keeps its
        options; another model keeps the options both declare that these settings set,
        and the mode counts when it can take them (else its ``default_modes``), and says
        which it could not carry."""
        options = dict(model_options or {})
        cls = self.model if model is None else _model_class(model)
        if cls is self.model:
            merged = {**self.model_options, **options}
            new_modes = self.modes if modes is None else modes
            return attrs.evolve(self, model_options=merged, modes=new_modes)
        accepted = set(_option_names(cls))
        carried = {k: v for k, v in self.model_options.items() if k in accepted}
        lost = {k: v for k, v in self.model_options.items() if k not in accepted}
        new_modes = modes
        if modes is None and self.modes is not None:
            try:
                cls.mode_counts(self.modes)
                new_modes = self.modes
            except InputError:
                lost["modes"] = self.modes
        if lost:
            listed = ", ".join(f"{k} = {v!r}" for k, v in lost.items())
            warnings.warn(
                OptionsNotCarried(
                    f"the aeroelastic model {cls.name!r} replaces {self.model_name!r} and "
                    f"cannot take its option(s) {listed}; they are dropped",
                    lost,
                ),
                stacklevel=2,
            )
        return attrs.evolve(self, model=cls, model_options={**carried, **options}, modes=new_modes)

    def with_solver(self, solver: Any = None, options: dict[str, Any] | None = None):
        """These settings with the stability solver replaced or its options changed (the
        carry-options rule)."""
        if solver is None and not options:
            return self
        reg = get_registry("rotorlab.periodic_solvers")
        return attrs.evolve(self, solver=carry_part(reg, self.solver, solver, options))

    @classmethod
    def build(cls, base: AnalysisSettings | None = None, **keywords: Any) -> AnalysisSettings:
        """Settings from the keywords of :class:`~rotorlab.analysis.Analysis` (``model``,
        ``model_options``, ``modes``, ``basis``, ``solver``, ``solver_options``, ``k``,
        ``tol``, ``max_iter``, ``samples``, ``converge``, ``perfect_matching``, ``matching_tol``,
        ``matching_iter``; ``procedure``, ``procedure_options``, ``inflow``,
        ``inflow_options`` and ``trim_options`` -- the keywords of
        :meth:`TrimSettings.build` -- for the trim), applied to ``base``.  A keyword that is
        None is not given, except ``samples=None`` (exact evaluation)."""
        s = base if base is not None else cls()
        kw = dict(keywords)
        check_known("analysis setting", kw, _BUILD_KEYWORDS)
        for name in ("model_options", "solver_options", "trim_options"):
            if kw.get(name) is not None:
                kw[name] = check_options(name, kw[name])
        trim_kw = dict(kw.pop("trim_options", None) or {})
        for name in ("procedure", "procedure_options", "inflow", "inflow_options"):
            if kw.get(name) is not None:
                trim_kw[name] = kw.pop(name)
            kw.pop(name, None)
        if trim_kw:
            s = attrs.evolve(s, trim=TrimSettings.build(s.trim, **trim_kw))
        s = s.with_model(
            kw.pop("model", None), kw.pop("model_options", None), kw.pop("modes", None)
        )
        s = s.with_solver(kw.pop("solver", None), kw.pop("solver_options", None))
        samples_given = "samples" in kw
        samples = kw.pop("samples", None)
        changes = {k: v for k, v in kw.items() if v is not None}
        if samples_given:
            changes["samples"] = samples
        return attrs.evolve(s, **changes) if changes else s


def _option_names(model: type) -> list[str]:
    return [n for n in option_fields(model) if n not in ("modes", "basis")]


def _check_model_options(model: type, options: dict[str, Any]) -> None:
    if "modes" in options or "basis" in options:
        raise InputError(
            "modes and basis are settings of the analysis, not model_options: give modes= "
            "and basis=",
            parameter="model_options",
        )
    accepted = _option_names(model)
    unknown = [k for k in options if k not in accepted]
    if unknown:
        raise unknown_options(unknown, accepted, f"the model {model.name!r}")


_BUILD_KEYWORDS = (
    "model",
    "model_options",
    "modes",
    "basis",
    "solver",
    "solver_options",
    "k",
    "tol",
    "max_iter",
    "samples",
    "converge",
    "perfect_matching",
    "matching_tol",
    "matching_iter",
    "procedure",
    "procedure_options",
    "inflow",
    "inflow_options",
    "trim_options",
)
