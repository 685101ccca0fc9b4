"""One object that composes blade -> modes -> trim -> equilibrium -> stability.

>>> from rotorlab.analysis import Analysis
>>> from rotorlab.cases import get_case
>>> result = Analysis(get_case("soft-inplane"), procedure="propulsive").run(mu=0.3)
>>> [round(e.real, 4) for e in result.stability[2].upper() if e.mode == "lag 1"]  # doctest: +SKIP
[-0.0068]

Every part is replaceable by name or instance: the trim procedure and inflow (names,
classes, instances), the model (``"cflt"``, ``"flap-lag"``), the periodic solver (name with
options, or instance), the aerodynamics and the blade (through the case, or
``aerodynamics=``, ``blade=``), each by the carry-options rule.  Case parameters are
overridden by their flat names at construction or per run (``run(mu=0.3, C_W=0.006,
damping_lag=(0.005, 0.0008))``).  The keywords build one :class:`AnalysisSettings`;
:meth:`Analysis.from_settings` is the constructor every door uses.
"""

from __future__ import annotations

from typing import Any

import attrs
import numpy as np

from rotorlab._checks import check_options
from rotorlab._threads import with_limited_blas
from rotorlab.aero.pitch import PitchSchedule
from rotorlab.analysis.quasilinearization import quasilinearize
from rotorlab.analysis.settings import AnalysisSettings
from rotorlab.analysis.sweep import stability_sweep
from rotorlab.errors import ConvergenceError, InputError, RotorlabError
from rotorlab.models import floquet_stability, get_model
from rotorlab.models.operating import OperatingPoint
from rotorlab.trim.api import check_case, solve_trim

__all__ = ["Analysis", "AnalysisResult", "AnalysisSettings"]


@attrs.frozen(kw_only=True, eq=False)
class AnalysisResult:
    """Everything one analysis point produced.

    Attributes
    ----------
    parameters : dict
        The case overrides of this point (e.g. ``{"mu": 0.3}``).
    trim : TrimResult
    model : AeroelasticModel
    equilibrium : Equilibrium or None
        The quasilinearization (None when only k = 0 was asked for).
    stability : dict
        k -> StabilityResult.
    """

    parameters: dict[str, Any]
    trim: Any
    model: Any
    equilibrium: Any
    stability: dict[int, Any]
    solver: str = ""
    matching: Any = None

    @property
    def exponents(self) -> list[Any]:
        """Every labelled exponent, all k."""
        return [e for k in sorted(self.stability) for e in self.stability[k].exponents]

    def rows(self) -> list[dict[str, Any]]:
        """Tidy rows: one per k and exponent, with the point's parameters."""
        out = []
        for e in self.exponents:
            row = dict(self.parameters)
            row.update(e.to_dict())
            row["energy_fraction"] = e.energy_fraction
            out.append(row)
        return out

    def to_dataframe(self) -> Any:
        """The tidy table of :meth:`rows` as a pandas DataFrame."""
        import pandas as pd  # start-up: pandas (~1 s to import) only for a DataFrame

        return pd.DataFrame(self.rows())

    def to_dict(self, *, response: bool = False, n_psi: int = 72) -> dict[str, Any]:
        """JSON-able: the trim (the keys of ``rotorlab trim --json``), every exponent,
        the equilibrium's iteration record and, with ``response``, the converged response
        per state on ``n_psi`` equally spaced azimuths."""
        out: dict[str, Any] = {
            "model": self.model.name,
            "modes": list(getattr(self.model, "counts", ())),
            "solver": self.solver,
            "parameters": dict(self.parameters),
            "trim": self.trim.to_dict(),
            "exponents": [e.to_dict() for e in self.exponents],
        }
        eq = self.equilibrium
        if response and eq is not None:
            eq = eq.resume()  # the converged equilibrium, also when stopped for the k asked
        if eq is not None:
            out["equilibrium"] = eq.to_dict()
        if response:
            psi = 2 * np.pi * np.arange(n_psi) / n_psi
            if eq is None:
                src, k_src = quasilinearize(self.model, k_max=1).iterates[0].response, 0
            else:
                src, k_src = eq.response, eq.k
            y = np.asarray(src(psi))
            out["response"] = {
                "psi": psi.tolist(),
                "states": {lab: y[:, i].tolist() for i, lab in enumerate(self.model.state_labels)},
                "k": int(k_src),
            }
        return out

    def plot(self, **kwargs: Any) -> Any:
        """The modal response of the equilibrium's iterates against psi (one panel per
        family; default k = 0 and the last: the converged one, or y^(k_max - 1) of a sweep's
        point, see ``Analysis(converge=...)``)."""
        # start-up: the figure side (matplotlib) only when a figure is drawn; the physics
        # reaches rotorlab.plotting (outside the layers) only from plot() methods
        from rotorlab.plotting.response import plot_response

        return plot_response(self, **kwargs)


_UNSET: Any = object()


class Analysis:
    """Blade -> modes -> trim -> equilibrium -> stability, every part replaceable.

    ``Analysis(case, **keywords)`` builds an :class:`AnalysisSettings` from its keywords
    (and changes the case by the part and flat-parameter keywords);
    :meth:`from_settings` is the one constructor every door uses (a case file's
    :meth:`~rotorlab.cases.CaseFile.analysis`, the command line, a sweep's points).

    Parameters
    ----------
    case : RotorCase
        The configuration: ``rotorlab.cases.get_case("soft-inplane")``, a case file's
        ``.case``, or one built in Python (names and files are resolved by
        :mod:`rotorlab.cases`).
    settings : AnalysisSettings, optional
        The settings the keywords below change (default: the defaults).
    procedure, inflow : str, class or instance, optional
        The trim procedure (``"propulsive"``, ``"moment"``) and inflow model (``"uniform"``,
        ``"glauert"``, ``"drees"``, plugins), by the carry-options rule
        (:func:`rotorlab.registry.carry_part`).
    procedure_options, inflow_options : dict, optional
        Their options.
    model : str or class, optional
        ``"cflt"`` (default) or ``"flap-lag"`` (group ``rotorlab.models``).
    model_options : dict, optional
        Further options of the model (``quadrature``, ``aero_points``, ``inflow`` ...).
    modes : tuple of int, optional
        Mode counts, one per family of the model (default: the model's, (2, 2, 2) or
        (2, 2)).
    basis : int, optional
        Galerkin basis of the rotating modes (paper: 5).
    solver : str or PeriodicSolver, optional
        Periodic solver of the equilibrium and stability (default
        :data:`rotorlab.periodic.DEFAULT_SOLVER`: magnus4, 64 steps, the paper's 126-step
        RK-Gill response; the paper's method is ``"transition-matrix"``, 252 / 126 steps).
    solver_options : dict, optional
        Its options (with the default solver, its other defaults stay).
    k : int or sequence of int, optional
        Stability indices to compute (default 0, 1, 2; 0: nonlinear terms deleted; k >= 1:
        about y^(k-1)).
    tol, max_iter : float, int, optional
        Quasilinearization stopping rule (Eq. 29, default 1e-8) and limit (12).
    converge : bool or None, optional
        Whether the equilibrium is iterated until Eq. 29 holds when the requested k need
        fewer iterates.  Stability at k is about y^(k - 1), so the exponents are the same
        either way; stopping once y^0 ... y^(k_max - 1) exist saves the further
        quasilinearization steps (the result's equilibrium then has ``stopped_for =
        k_max``; ``equilibrium.resume()`` iterates on to convergence).  Default None:
        :meth:`run` converges (its equilibrium is the converged periodic response), a
        sweep (:meth:`sweep`, ``rotorlab sweep``) stops at what k needs (its product is the
        exponents); True or False applies to both.
    trim_options : dict, optional
        Further keywords of :func:`rotorlab.trim.trim` for the trim step (``solver``,
        ``solver_options``, ``flap_mode``, ``rigid_flap``, ``n_psi``, ``tol`` ...).
    samples : int or None, optional
        Evaluate the periodic systems on this many equally spaced azimuths and interpolate
        them by Fourier series (default 64: about 8 times fewer evaluations of the
        aeroelastic Jacobian; on the paper cases it changes the exponents by < 2e-10 and
        the response by < 4e-8, far below the transition matrix's own step error, see
        ``docs/validation/equations.md``); None evaluates exactly at every azimuth the
        solver asks for.
    perfect_matching : bool, optional
        Iterate the trim against the aeroelastic equilibrium (:meth:`match`).
    matching_tol, matching_iter : float, int, optional
        Its stopping rule on the controls (rad) and iteration limit.
    aerodynamics, blade : optional
        Replace the case's part (name, class, instance; a ``.csv`` blade table), by the
        carry-options rule, for the trim and the equations alike.
    aerodynamics_options, blade_options : dict, optional
        Their options (without the part: the case's own part's).
    **overrides
        Flat case parameters applied to every run (``C_W=0.006``, ``damping_lag=...``,
        ``theta_0="8.2deg"``).
    """

    def __init__(
        self,
        case: Any,
        *,
        settings: AnalysisSettings | None = None,
        procedure: Any = None,
        procedure_options: dict | None = None,
        inflow: Any = None,
        inflow_options: dict | None = None,
        model: Any = None,
        model_options: dict | None = None,
        modes: Any = None,
        basis: int | None = None,
        solver: Any = None,
        solver_options: dict | None = None,
        k: Any = None,
        tol: float | None = None,
        max_iter: int | None = None,
        converge: bool | None = None,
        trim_options: dict | None = None,
        samples: Any = _UNSET,
        perfect_matching: bool | None = None,
        matching_tol: float | None = None,
        matching_iter: int | None = None,
        aerodynamics: Any = None,
        aerodynamics_options: dict | None = None,
        blade: Any = None,
        blade_options: dict | None = None,
        **overrides: Any,
    ) -> None:
        keywords: dict[str, Any] = {
            "procedure": procedure,
            "procedure_options": procedure_options,
            "inflow": inflow,
            "inflow_options": inflow_options,
            "model": model,
            "model_options": model_options,
            "modes": modes,
            "basis": basis,
            "solver": solver,
            "solver_options": solver_options,
            "k": k,
            "tol": tol,
            "max_iter": max_iter,
            "converge": converge,
            "trim_options": trim_options,
            "perfect_matching": perfect_matching,
            "matching_tol": matching_tol,
            "matching_iter": matching_iter,
        }
        if samples is not _UNSET:
            keywords["samples"] = samples
        built = AnalysisSettings.build(settings, **keywords)
        base = check_case(case).with_parts(
            blade=blade,
            blade_options=check_options("blade_options", blade_options),
            aerodynamics=aerodynamics,
            aerodynamics_options=check_options("aerodynamics_options", aerodynamics_options),
        )
        self._setup(base.with_overrides(**overrides) if overrides else base, built)

    @classmethod
    def from_settings(cls, case: Any, settings: AnalysisSettings) -> Analysis:
        """The analysis of ``case`` with ``settings``: the one constructor every door uses."""
        out = cls.__new__(cls)
        out._setup(check_case(case), settings)
        return out

    def _setup(self, case: Any, settings: AnalysisSettings) -> None:
        if not isinstance(settings, AnalysisSettings):
            raise InputError(
                f"settings must be a rotorlab.analysis.AnalysisSettings, got {settings!r}",
                parameter="settings",
            )
        self.case = case
        self.settings = settings

    def __repr__(self) -> str:
        s = self.settings
        return (
            f"<Analysis {self.case.name!r}: {s.trim.procedure.name} trim, "
            f"{s.trim.inflow.name} inflow, {s.model_name} {s.effective_modes}, "
            f"{s.solver_name}, k = {s.k}>"
        )

    # -- the settings, by name ---------------------------------------------------------------
    @property
    def procedure(self) -> str:
        """Name of the trim procedure."""
        return str(self.settings.trim.procedure.name)

    @property
    def inflow(self) -> str:
        """Name of the trim's inflow model."""
        return str(self.settings.trim.inflow.name)

    @property
    def model(self) -> str:
        """Name of the aeroelastic model."""
        return self.settings.model_name

    @property
    def modes(self) -> tuple[int, ...]:
        return self.settings.effective_modes

    @property
    def basis(self) -> int:
        return self.settings.basis

    @property
    def solver(self) -> Any:
        """The periodic solver of the equilibrium and stability."""
        return self.settings.solver

    @property
    def k(self) -> tuple[int, ...]:
        return self.settings.k

    @property
    def tol(self) -> float:
        return self.settings.tol

    @property
    def max_iter(self) -> int:
        return self.settings.max_iter

    @property
    def samples(self) -> int | None:
        return self.settings.samples

    @property
    def converge(self) -> bool | None:
        """The equilibrium's run policy (:class:`AnalysisSettings` ``converge``)."""
        return self.settings.converge

    @property
    def model_options(self) -> dict[str, Any]:
        return dict(self.settings.model_options)

    @property
    def solver_name(self) -> str:
        return self.settings.solver_name

    def case_for(self, **overrides: Any) -> Any:
        """The case of one point: flat case parameters, plus the target first rotating
        frequencies ``flap_frequency``, ``lag_frequency``, ``torsion_frequency`` (per rev),
        which rebuild the blade by :meth:`~rotorlab.blade.Blade.with_rotating_frequencies`
        on the analysis's basis (every other sectional value kept) -- the "lag frequency"
        of a sweep."""
        targets = {
            f: overrides.pop(f"{f}_frequency")
            for f in ("flap", "lag", "torsion")
            if f"{f}_frequency" in overrides
        }
        case = self.case.with_overrides(**overrides) if overrides else self.case
        if targets:
            blade = case.blade.with_rotating_frequencies(basis=self.basis, **targets)
            case = attrs.evolve(case, blade=blade)
        return case

    def _model(self, case: Any, trim: Any) -> Any:
        return get_model(
            self.settings.model, case=case, trim=trim, **self.settings.model_keywords()
        )

    def build(self, **overrides: Any) -> tuple[Any, Any]:
        """The trim and the model of one point (``overrides``: see :meth:`case_for`)."""
        case = self.case_for(**overrides)
        tr = solve_trim(case, self.settings.trim)
        return tr, self._model(case, tr)

    @with_limited_blas
    def sweep(self, parameter: str, values: Any, **options: Any) -> Any:
        """:func:`rotorlab.analysis.stability_sweep` of this analysis over ``values``."""
        return stability_sweep(self, parameter, values, **options)

    def _equilibrium(self, model: Any, kmax: int, converge: bool = True) -> Any:
        """The quasilinearization for stability up to ``kmax``: iterated to convergence, or
        stopped at the iterates ``kmax`` needs."""
        return quasilinearize(
            model,
            self.solver,
            tol=self.tol,
            max_iter=max(self.max_iter, kmax),
            min_iter=0,
            samples=self.samples,
            k_max=None if converge else kmax,
        )

    @with_limited_blas
    def match(self, **overrides: Any) -> tuple[Any, Any, Any, list[dict[str, float]]]:
        """ "Perfect matching" (seed section 4.2, not used by the paper's results): the trim
        unknowns z for which the trim, solved with the loads of the aeroelastic equilibrium's
        own motion (``trim(motion=...)``, Eq. 12 replaced by that motion), returns z itself.

        The fixed point z = T(z) is found by Broyden's method on T(z) - z (the plain
        iteration z <- T(z) spirals: with the motion frozen the trim over-corrects the
        cyclic, to which the near-resonant flapping responds strongly).  Each evaluation of
        T builds the model at the controls z, its equilibrium, and one trim.  Stops when
        |T(z) - z| < ``matching_tol`` (rad, and inflow units).  Returns the final trim,
        model, equilibrium and the history of the unknowns.
        """
        case = self.case_for(**dict(overrides))
        tr0, _model0 = self.build(**overrides)
        names = list(tr0.diagnostics["unknowns"])
        inflow_model = self.settings.trim.inflow

        def operating_point(z: np.ndarray) -> Any:
            d = dict(zip(names, z, strict=True))
            theta_0 = d.get("theta_0", tr0.theta_0)
            alpha = d.get("alpha_R", tr0.alpha_R)
            pitch = PitchSchedule(
                theta_0=theta_0,
                theta_1c=d["theta_1c"],
                theta_1s=d["theta_1s"],
                higher_harmonic=tr0.pitch.higher_harmonic,
            )
            state = inflow_model.state(tr0.mu, alpha, d["lambda_0"])
            return OperatingPoint(
                mu=tr0.mu,
                pitch=pitch,
                inflow_state=state,
                alpha_R=alpha,
                C_T=d.get("C_T", tr0.C_T),
            )

        def T(z: np.ndarray) -> tuple[np.ndarray, Any, Any]:
            model = self._model(case, operating_point(z))
            eq = self._equilibrium(model, 2)
            matched = attrs.evolve(
                self.settings.trim,
                motion=model.blade_motion(eq.response),
                start=dict(zip(names, z, strict=True)),
            )
            res = solve_trim(case, matched)
            return np.array([res.diagnostics["unknowns"][k] for k in names]), res, eq

        z = np.array([tr0.diagnostics["unknowns"][k] for k in names])
        history = [dict(zip(names, map(float, z), strict=True))]
        tz, res, _eq = T(z)
        r = tz - z
        B = -np.eye(z.size)  # Jacobian of r(z) = T(z) - z, Broyden-updated
        for _ in range(self.settings.matching_iter):
            dz = -np.linalg.solve(B, r)
            # a trust region: a Broyden step larger than the last plain step is cut back,
            # and a step whose equilibrium or trim fails is halved
            limit = max(float(np.max(np.abs(r))), 1e-6)
            big = float(np.max(np.abs(dz)))
            if big > 2.0 * limit:
                dz *= 2.0 * limit / big
            for _half in range(6):
                z_new = z + dz
                try:
                    tz_new, res_new, _eq = T(z_new)
                    break
                except RotorlabError:
                    dz *= 0.5
            else:
                raise ConvergenceError(
                    "perfect matching: no step from the current controls gives a converged "
                    "equilibrium and trim",
                    history=history,
                )
            r_new = tz_new - z_new
            history.append(dict(zip(names, map(float, z_new), strict=True)))
            dr = r_new - r
            B = B + np.outer(dr - B @ dz, dz) / float(dz @ dz)
            z, r, res = z_new, r_new, res_new
            if np.max(np.abs(r)) < self.settings.matching_tol:
                model = self._model(case, res)
                return res, model, self._equilibrium(model, max(self.k)), history
        raise ConvergenceError(
            f"perfect matching did not converge in {self.settings.matching_iter} iterations "
            f"(last |T(z) - z| = {np.max(np.abs(r)):.3g})",
            history=history,
        )

    @with_limited_blas
    def run(self, **overrides: Any) -> AnalysisResult:
        """One analysis point: trim, quasilinearization (when some k >= 1) and the labelled
        Floquet exponents for every k of ``self.k`` (with ``perfect_matching``, the trim is
        first iterated against the equilibrium, :meth:`match`).  The equilibrium is
        converged unless the analysis says ``converge=False``."""
        return self._run(overrides, self.settings.converge is not False)

    def _run(self, overrides: dict[str, Any], converge: bool) -> AnalysisResult:
        """:meth:`run`, the equilibrium converged or stopped at what max(k) needs (the
        sweeps' points: ``converge=self.settings.converge is True``)."""
        kmax = max(self.k)
        stability: dict[int, Any] = {}
        eq = None
        matching = None
        if self.settings.perfect_matching:
            tr, model, eq, matching = self.match(**overrides)
        else:
            tr, model = self.build(**overrides)
            if kmax >= 1:
                eq = self._equilibrium(model, kmax, converge)
        for k in self.k:
            system = eq.system(k) if eq is not None else model.linear_system(self.samples)
            stability[k] = floquet_stability(model, system, self.solver, k=k)
        params = {key: _plain(v) for key, v in overrides.items()}
        return AnalysisResult(
            parameters=params,
            trim=tr,
            model=model,
            equilibrium=eq,
            stability=stability,
            solver=self.solver_name,
            matching=matching,
        )


def _plain(v: Any) -> Any:
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, tuple | list):
        return [_plain(x) for x in v]
    return v
