"""The rotor on its body: trim -> each blade's periodic equilibrium -> fixed-frame stability.

>>> from rotorlab.analysis import RotorAnalysis
>>> from rotorlab.cases import get_case
>>> ra = RotorAnalysis(get_case("soft-inplane"), body="pitch-roll", k=(0,))  # doctest: +SKIP
>>> res = ra.run(mu=0.0)                                                     # doctest: +SKIP
>>> res.stability[0].least_damped("regressing lag 1")                        # doctest: +SKIP

A :class:`RotorAnalysis` is a blade :class:`~rotorlab.analysis.Analysis` (every option of
it: the case, trim, model, modes, solver, k, samples ...) plus the rotor's parts: the number
of blades (default the case's), a body (name, class or instance, group ``rotorlab.bodies``),
inflow dynamics (``"pitt-peters"``, group ``rotorlab.inflow_dynamics``) and, for dissimilar
blades, per-blade changes of the case (``blade_changes=[{"damping_lag": (0.0, 0.0)}, {}, {},
{}]``: blade 0 without its lag damper).  Each point:

1. trims the rotor (the nominal blade's trim: every blade flies the same controls);
2. finds each distinct blade's periodic equilibrium by quasilinearization (the isolated
   blade's: with the hub at rest the blade equations are the isolated blade's), as the
   blade analysis does;
3. for each stability index k builds the rotor's perturbation system about the blades'
   iterate y^(k-1) (k = 0: the undeformed blades) -- :class:`rotorlab.rotor.Rotor` -- and its
   labelled fixed-frame exponents: the eigenvalues of the constant fixed-frame matrix for
   identical blades in hover, Floquet over the blade passage 2 pi / N for identical blades
   in forward flight, over the revolution for dissimilar blades
   (:func:`rotorlab.rotor.rotor_stability`).

``rotor_speed`` (Omega / Omega_case) is a parameter of every point, for the ground-resonance
picture against rotor speed: :func:`rotorlab.rotor.at_rotor_speed` rescales the blade's
and the body's nondimensional stiffnesses and damping.  Sweeps (``sweep``) are
:func:`rotorlab.analysis.stability_sweep` over rotor points: tidy rows, modes followed by
eigenvector correlation, ``plot()`` and the complex-plane root locus as for the blade.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_int
from rotorlab.analysis.pipeline import Analysis, _plain
from rotorlab.analysis.sweep import stability_sweep
from rotorlab.errors import InputError
from rotorlab.registry import get_registry
from rotorlab.rotor import Rotor, rotor_stability
from rotorlab.rotor.speed import at_rotor_speed
from rotorlab.trim import solve_trim

__all__ = ["RotorAnalysis", "RotorAnalysisResult"]


@attrs.frozen(kw_only=True, eq=False)
class RotorAnalysisResult:
    """One rotor analysis point.

    Attributes
    ----------
    parameters : dict
        The point's case overrides (``{"mu": 0.2}``).
    trim : TrimResult
    rotor : Rotor
        The blades, body and inflow states.
    equilibria : tuple
        Each distinct blade model's :class:`~rotorlab.analysis.quasilinearization.
        Equilibrium` (None when only k = 0 was asked for).
    stability : dict
        k -> :class:`~rotorlab.rotor.RotorStabilityResult`.
    solver : str
    """

    parameters: dict[str, Any]
    trim: Any
    rotor: Any
    equilibria: tuple[Any, ...]
    stability: dict[int, Any]
    solver: str = ""

    @property
    def model(self) -> Any:
        """The nominal blade's model (blade 0)."""
        return self.rotor.model

    @property
    def exponents(self) -> list[Any]:
        return [e for k in sorted(self.stability) for e in self.stability[k].exponents]

    def rows(self) -> list[dict[str, Any]]:
        """Tidy rows: one per k and exponent, with the point's parameters and the method."""
        out = []
        for k in sorted(self.stability):
            st = self.stability[k]
            for e in st.exponents:
                row = dict(self.parameters)
                row.update(e.to_dict())
                row["energy_fraction"] = e.energy_fraction
                row["whirl"] = e.whirl
                row["method"] = st.method
                out.append(row)
        return out

    def to_dataframe(self) -> Any:
        import pandas as pd  # start-up: pandas (~1 s to import) only for a DataFrame

        return pd.DataFrame(self.rows())

    def to_dict(self) -> dict[str, Any]:
        """JSON-able: the rotor's parts, the trim and every exponent."""
        r = self.rotor
        return {
            "model": r.model.name,
            "modes": list(getattr(r.model, "counts", ())),
            "n_blades": r.n_blades,
            "identical_blades": r.identical,
            "body": None if r.body is None else r.body.name,
            "inflow_dynamics": None if r.inflow is None else r.inflow.name,
            "solver": self.solver,
            "parameters": dict(self.parameters),
            "trim": self.trim.to_dict(),
            "stability": {str(k): st.to_dict() for k, st in sorted(self.stability.items())},
        }


class RotorAnalysis:
    """The rotor's analysis point by point (module docstring).

    Parameters
    ----------
    case : RotorCase
        The configuration (its blade, aerodynamics, rotor parameters, damping).
    n_blades : int, optional
        N (default the case's ``n_blades``).
    body : str, class or BodyModel, optional
        The body (default a fixed hub); ``body_options`` for a name or class.
    inflow_dynamics : str, class or InflowDynamics, optional
        Inflow states (default none); ``inflow_dynamics_options`` for a name or class.
    blade_changes : sequence of dict, optional
        N dicts of case overrides, one per blade (dissimilar blades; ``{}`` for a nominal
        blade): e.g. a lag damper out, another lag frequency (``lag_frequency``) or mass.
    **options
        Everything :class:`~rotorlab.analysis.Analysis` takes (``procedure``, ``inflow``,
        ``model``, ``modes``, ``basis``, ``solver``, ``solver_options``, ``k``, ``tol``,
        ``max_iter``, ``samples``, ``model_options``, ``trim_options`` and flat case
        overrides).
    """

    def __init__(
        self,
        case: Any,
        *,
        n_blades: int | None = None,
        body: Any = None,
        body_options: dict | None = None,
        inflow_dynamics: Any = None,
        inflow_dynamics_options: dict | None = None,
        blade_changes: Sequence[dict] | None = None,
        **options: Any,
    ) -> None:
        if options.get("perfect_matching"):
            raise InputError(
                "perfect matching is not available for a rotor analysis (the trim is the "
                "nominal blade's)",
                parameter="perfect_matching",
            )
        self._setup(
            Analysis(case, **options),
            n_blades=n_blades,
            body=body,
            body_options=body_options,
            inflow_dynamics=inflow_dynamics,
            inflow_dynamics_options=inflow_dynamics_options,
            blade_changes=blade_changes,
        )

    @classmethod
    def from_settings(
        cls,
        case: Any,
        settings: Any,
        *,
        n_blades: int | None = None,
        body: Any = None,
        body_options: dict | None = None,
        inflow_dynamics: Any = None,
        inflow_dynamics_options: dict | None = None,
        blade_changes: Sequence[dict] | None = None,
    ) -> RotorAnalysis:
        """The rotor analysis of ``case`` with the blade analysis's ``settings``
        (:class:`~rotorlab.analysis.AnalysisSettings`: trim, model, solver, k ...) and the
        rotor's parts: the door a case file and the command line go through
        (:meth:`rotorlab.cases.CaseFile.analysis`)."""
        out = cls.__new__(cls)
        out._setup(
            Analysis.from_settings(case, settings),
            n_blades=n_blades,
            body=body,
            body_options=body_options,
            inflow_dynamics=inflow_dynamics,
            inflow_dynamics_options=inflow_dynamics_options,
            blade_changes=blade_changes,
        )
        return out

    def _setup(
        self,
        analysis: Any,
        *,
        n_blades: int | None,
        body: Any,
        body_options: dict | None,
        inflow_dynamics: Any,
        inflow_dynamics_options: dict | None,
        blade_changes: Sequence[dict] | None,
    ) -> None:
        if getattr(getattr(analysis, "settings", None), "perfect_matching", False):
            raise InputError(
                "perfect matching is not available for a rotor analysis (the trim is the "
                "nominal blade's)",
                parameter="perfect_matching",
            )
        self.analysis = analysis
        N = self.analysis.case.rotor.n_blades if n_blades is None else n_blades
        self.n_blades = check_int("n_blades", int(N) if float(N) == int(N) else N, minimum=2)
        self.body = (
            None
            if body is None
            else get_registry("rotorlab.bodies").resolve(body, **(body_options or {}))
        )
        self.inflow_dynamics = (
            None
            if inflow_dynamics is None
            else get_registry("rotorlab.inflow_dynamics").resolve(
                inflow_dynamics, **(inflow_dynamics_options or {})
            )
        )
        if blade_changes is not None:
            changes = [dict(c) for c in blade_changes]
            if len(changes) != self.n_blades:
                raise InputError(
                    f"blade_changes needs one dict per blade ({self.n_blades}), got {len(changes)}",
                    parameter="blade_changes",
                )
            self.blade_changes: tuple[dict, ...] | None = tuple(changes)
        else:
            self.blade_changes = None

    @property
    def k(self) -> tuple[int, ...]:
        return self.analysis.k

    @property
    def solver(self) -> Any:
        return self.analysis.solver

    def _case(self, overrides: dict[str, Any]) -> tuple[Any, Any]:
        """The point's case and body (``rotor_speed`` applied)."""
        over = dict(overrides)
        speed = over.pop("rotor_speed", None)
        case = self.analysis.case_for(**over)
        body = self.body
        if speed is not None:
            case, body = at_rotor_speed(case, body, speed)
        return case, body

    def build(self, **overrides: Any) -> tuple[Any, Any, tuple[Any, ...]]:
        """The trim, the rotor and the distinct blade models of one point."""
        a = self.analysis
        case, body = self._case(overrides)
        tr = solve_trim(case, a.settings.trim)

        def model_of(c):
            return a._model(c, tr)

        nominal = model_of(case)
        if self.blade_changes is None or not any(self.blade_changes):
            blades: Any = nominal
        else:
            cache: dict[str, Any] = {}
            blades = []
            for change in self.blade_changes:
                key = repr(sorted(change.items()))
                if key not in cache:
                    cache[key] = (
                        nominal if not change else model_of(self._case({**overrides, **change})[0])
                    )
                blades.append(cache[key])
        rotor = Rotor(blades, n_blades=self.n_blades, body=body, inflow=self.inflow_dynamics)
        return tr, rotor, rotor.models

    def run(self, **overrides: Any) -> RotorAnalysisResult:
        """One point (``overrides``: flat case parameters, ``rotor_speed``, the blade
        analysis's target frequencies)."""
        a = self.analysis
        tr, rotor, models = self.build(**overrides)
        kmax = max(self.k)
        equilibria = tuple(a._equilibrium(m, kmax) for m in models) if kmax >= 1 else ()
        stability = {}
        for k in self.k:
            states = None if k == 0 else [_linearisation_point(eq, k) for eq in equilibria]
            if rotor.identical and rotor.hover:
                system = rotor.constant_matrix(states)
                stability[k] = rotor_stability(rotor, system, k=k)
            else:
                samples = a.samples if a.samples is not None else 64
                samples = int(np.ceil(samples / rotor.n_blades) * rotor.n_blades)
                system = rotor.fixed_frame_system(states, samples)
                stability[k] = rotor_stability(rotor, system, k=k, solver=a.solver)
        params = {key: _plain(v) for key, v in overrides.items()}
        return RotorAnalysisResult(
            parameters=params,
            trim=tr,
            rotor=rotor,
            equilibria=equilibria,
            stability=stability,
            solver=a.solver_name,
        )

    def sweep(self, parameter: str, values: Any, **options: Any) -> Any:
        """:func:`rotorlab.analysis.stability_sweep` of rotor points over ``values``."""
        return stability_sweep(self, parameter, values, **options)


def _linearisation_point(equilibrium: Any, k: int):
    """z(psi) = (q, q', q'') of the iterate y^(k-1) (the last one beyond a converged
    equilibrium), on the blade's own azimuths."""
    it = equilibrium.iterates[min(k - 1, len(equilibrium.iterates) - 1)]
    n = equilibrium.model.n_dof

    def z(psi):
        psi = np.atleast_1d(np.asarray(psi, dtype=float))
        y = np.asarray(it.response(psi), dtype=float).reshape(psi.size, -1)
        qdd = np.asarray(it.rates(psi), dtype=float).reshape(psi.size, -1)[:, n : 2 * n]
        return np.concatenate([y[:, : 2 * n], qdd], axis=1)

    return z
