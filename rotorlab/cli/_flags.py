"""The command line's flags, declared once per step, and the one door they go through.

A sub-command that runs a step takes that step's flags (:data:`STEPS`); every flag's
default is ``None`` = "the case's".  :func:`case_from_args` loads ``--case NAME|FILE``
(default ``soft-inplane``) as a :class:`~rotorlab.cases.CaseFile` and applies the flags as
changes of its data (:meth:`~rotorlab.cases.CaseFile.with_values`: a part named in place of
the case's by the carry-options rule), so ``rotorlab stability --case FILE``, the same case
given as flags, ``rotorlab sweep --case FILE`` and ``Analysis.from_settings`` compute one
case one way.

============  =====================================================================
step          flags
============  =====================================================================
blade         ``--blade NAME|CSV``, ``--blade-option KEY=VALUE``
aerodynamics  ``--aero NAME``, ``--aero-option KEY=VALUE``
inflow        ``--inflow NAME``, ``--inflow-option KEY=VALUE``
procedure     ``--procedure NAME``, ``--procedure-option KEY=VALUE``
trim solver   ``--trim-solver NAME``, ``--trim-solver-option KEY=VALUE``, ``--rigid-flap NU``,
              ``--trim-n-psi``, ``--trim-span-points``, ``--trim-harmonics``,
              ``--trim-aero-stations`` (the trim's numerical settings)
model         ``--model NAME``, ``--model-option KEY=VALUE``, ``--modes``, ``--basis``
solver        ``--solver NAME``, ``--solver-option KEY=VALUE``, ``--samples``
analysis      ``--k``, ``--tol``, ``--max-iter``
rotor         ``--body NAME``, ``--body-option KEY=VALUE``, ``--inflow-dynamics NAME``,
              ``--inflow-dynamics-option KEY=VALUE`` (the rotor on its body, issue 16)
flight        ``--mu``, ``--theta_0``, ``--alpha_R``, ``--set NAME=VALUE``
============  =====================================================================
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable, Iterable
from typing import Any

import attrs

from rotorlab.cli._common import parse_ints, parse_options, parse_set, parse_value
from rotorlab.errors import InputError
from rotorlab.registry import get_registry

__all__ = ["CASE_HELP", "STEPS", "add_case_option", "add_steps", "case_changes", "case_from_args"]

CASE_HELP = (
    "a shipped case (soft-inplane, stiff-inplane) or a TOML case file; default: "
    "soft-inplane, the paper's soft in-plane rotor"
)


def _names(group: str) -> str:
    """The installed names of a part group in a help text: a marker that
    :class:`HelpFormatter` expands when the help is printed (reading the names scans every
    installed distribution's entry points, once per group: a command not asked for its help
    then scans only the groups it uses)."""
    return "{installed:" + group + "}"


_INSTALLED = re.compile(r"\{installed:([\w.]+)\}")


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """The sub-commands' help formatter (the one ``rotorlab.cli.main`` gives them), with the
    installed names of a part group in place of each ``{installed:GROUP}`` marker."""

    def _expand_help(self, action: argparse.Action) -> str:
        text = super()._expand_help(action)
        return _INSTALLED.sub(lambda m: ", ".join(get_registry(m.group(1)).names()), text)


@attrs.frozen
class Flag:
    """One flag: its spelling, its help, how it changes the case data.

    ``change(value) -> {key path or flat name: value}``; ``repeat`` flags collect
    ``KEY=VALUE`` items (``--aero-option cd0=0``) and their change gets the parsed dict.
    """

    flag: str
    dest: str
    help: str
    change: Callable[[Any], dict[str, Any]]
    metavar: str | None = None
    repeat: bool = False
    order: int = 1  # 0: names of parts (first), 1: options and values, 2: --set


def _part(key: str) -> Callable[[Any], dict[str, Any]]:
    return lambda v: {key: v}


def _options(prefix: str) -> Callable[[Any], dict[str, Any]]:
    return lambda opts: {f"{prefix}{k}": _plain(v) for k, v in opts.items()}


def _plain(v: Any) -> Any:
    return list(v) if isinstance(v, tuple) else v


def _one(text: str, option: str, kind: type | tuple[type, ...] = (int, float)) -> Any:
    v = parse_value(text, option)
    if isinstance(v, bool | tuple) or not isinstance(v, kind):
        what = "an integer" if kind is int else "one number"  # 2.5 is a number, not an int
        raise InputError(f"{option}: cannot read {text!r} as {what}", parameter=option)
    return v


def _angle(option: str, key: str) -> Callable[[Any], dict[str, Any]]:
    def change(text: Any) -> dict[str, Any]:
        v = parse_value(text, option)
        if isinstance(v, tuple | bool):
            raise InputError(f"{option} takes one angle, got {text!r}", parameter=option)
        return {key: v}

    return change


def _blade(value: str) -> dict[str, Any]:
    if str(value).lower().endswith(".csv"):
        return {"blade.kind": "tabulated", "blade.file": value}
    return {"blade.kind": value}


def _steps() -> dict[str, list[Flag]]:
    """Every flag of every step: one declaration table (long because it is the whole list
    of the command line's flags, each with its help and its change of the case; splitting
    it would scatter the one place a flag is declared)."""
    # over 100 lines by design: one table literal, a Flag per command-line flag (issue 13)
    kv = "KEY=VALUE"
    return {
        "blade": [
            Flag(
                "--blade",
                "blade",
                "blade model (group rotorlab.blades: " + _names("rotorlab.blades") + ") or a "
                ".csv table; default: the case's",
                _blade,
                metavar="NAME|CSV",
                order=0,
            ),
            Flag(
                "--blade-option",
                "blade_options",
                "option of the blade, repeatable (e.g. chord=0.06)",
                _options("blade."),
                metavar=kv,
                repeat=True,
            ),
        ],
        "aerodynamics": [
            Flag(
                "--aero",
                "aero",
                "aerodynamics (" + _names("rotorlab.aerodynamics") + "); default: the case's",
                _part("aerodynamics.model"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--aero-option",
                "aero_options",
                "option of the aerodynamics, repeatable (e.g. cd0=0.012)",
                _options("aerodynamics."),
                metavar=kv,
                repeat=True,
            ),
        ],
        "inflow": [
            Flag(
                "--inflow",
                "inflow",
                "inflow model of the trim (" + _names("rotorlab.inflow") + "); default: the case's",
                _part("trim.inflow"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--inflow-option",
                "inflow_options",
                "option of the inflow model, repeatable (e.g. k_x=1.0)",
                _options("trim.inflow_options."),
                metavar=kv,
                repeat=True,
            ),
        ],
        "procedure": [
            Flag(
                "--procedure",
                "procedure",
                "trim procedure (" + _names("rotorlab.trim") + "); default: the case's",
                _part("trim.procedure"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--procedure-option",
                "procedure_options",
                "option of the trim procedure, repeatable (e.g. pitch_limit=0.6)",
                _options("trim.procedure_options."),
                metavar=kv,
                repeat=True,
            ),
        ],
        "trim solver": [
            Flag(
                "--trim-solver",
                "trim_solver",
                "periodic solver of the trim's flap equation ("
                + _names("rotorlab.periodic_solvers")
                + "); default: the case's",
                _part("trim.solver"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--trim-solver-option",
                "trim_solver_options",
                "option of the trim's solver, repeatable (e.g. steps=504)",
                _options("trim.solver_options."),
                metavar=kv,
                repeat=True,
            ),
            Flag(
                "--rigid-flap",
                "rigid_flap",
                "trim with a rigid flap mode (eta = x) of frequency NU, per rev",
                lambda v: {"trim.rigid_flap": _one(v, "--rigid-flap")},
                metavar="NU",
            ),
            # the trim's numerical settings: TrimSettings' fields = the case file's [trim]
            # keys (its iteration's tolerances are the procedure's: --procedure-option tol=)
            Flag(
                "--trim-n-psi",
                "trim_n_psi",
                "azimuths of the trim's load integrals ([trim] n_psi)",
                lambda v: {"trim.n_psi": _one(v, "--trim-n-psi", int)},
                metavar="N",
            ),
            Flag(
                "--trim-span-points",
                "trim_span_points",
                "Gauss points of the trim's span integrals on the reversed-flow, main and tip "
                "pieces, e.g. 8,16,6 ([trim] span_points)",
                lambda v: {"trim.span_points": parse_ints(v, "--trim-span-points")},
                metavar="R,M,T",
            ),
            Flag(
                "--trim-harmonics",
                "trim_harmonics",
                "harmonics of the flap response the trim reports ([trim] n_harmonics)",
                lambda v: {"trim.n_harmonics": _one(v, "--trim-harmonics", int)},
                metavar="N",
            ),
            Flag(
                "--trim-aero-stations",
                "trim_aero_stations",
                "span stations at which an aerodynamics with states carries them in the trim "
                "([trim] aero_stations)",
                lambda v: {"trim.aero_stations": _one(v, "--trim-aero-stations", int)},
                metavar="N",
            ),
        ],
        "model": [
            Flag(
                "--model",
                "model",
                "aeroelastic model (" + _names("rotorlab.models") + "); default: the case's",
                _part("model.name"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--model-option",
                "model_options",
                "option of the model, repeatable (e.g. aero_points=10,16,8)",
                _options("model.options."),
                metavar=kv,
                repeat=True,
            ),
            Flag(
                "--modes",
                "modes",
                "mode counts N_F,N_L,N_T (flap-lag: N_F,N_L); default: the case's",
                lambda v: {"model.modes": parse_ints(v, "--modes")},
                metavar="COUNTS",
            ),
            Flag(
                "--basis",
                "basis",
                "Galerkin basis of the rotating modes (non-rotating functions per family)",
                lambda v: {"model.basis": _one(v, "--basis", int)},
                metavar="N",
            ),
        ],
        "solver": [
            Flag(
                "--solver",
                "solver",
                "periodic solver of the equilibrium and stability ("
                + _names("rotorlab.periodic_solvers")
                + "); default: the case's",
                _part("solver.name"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--solver-option",
                "solver_options",
                "option of that solver, repeatable (e.g. steps=504)",
                _options("solver.options."),
                metavar=kv,
                repeat=True,
            ),
            Flag(
                "--samples",
                "samples",
                "azimuths at which the periodic systems are sampled and Fourier-interpolated "
                "(0: exact at every solver azimuth)",
                lambda v: {"solver.samples": _one(v, "--samples", int)},
                metavar="N",
            ),
        ],
        "analysis": [
            Flag(
                "--k",
                "k",
                "stability indices, e.g. 0,1,2 (0: nonlinear terms deleted; k >= 1: about "
                "the (k-1)-th iterate)",
                lambda v: {"analysis.k": parse_ints(v, "--k")},
                metavar="K",
            ),
            Flag(
                "--tol",
                "tol",
                "quasilinearization tolerance on max |y^(k+1) - y^k| (Eq. 29)",
                lambda v: {"analysis.tol": float(_one(v, "--tol"))},
                metavar="TOL",
            ),
            Flag(
                "--max-iter",
                "max_iter",
                "quasilinearization iteration limit",
                lambda v: {"analysis.max_iter": _one(v, "--max-iter", int)},
                metavar="N",
            ),
        ],
        "rotor": [
            Flag(
                "--body",
                "body",
                "the rotor on a body (" + _names("rotorlab.bodies") + "): a rotor analysis; "
                "default: the case's [body] (none: a fixed hub)",
                _part("body.name"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--body-option",
                "body_options",
                "option of the body, repeatable (e.g. inertia_x=1.8)",
                _options("body."),
                metavar=kv,
                repeat=True,
            ),
            Flag(
                "--inflow-dynamics",
                "inflow_dynamics",
                "inflow states of the rotor (" + _names("rotorlab.inflow_dynamics") + "): a "
                "rotor analysis; default: the case's [inflow_dynamics] (none)",
                _part("inflow_dynamics.name"),
                metavar="NAME",
                order=0,
            ),
            Flag(
                "--inflow-dynamics-option",
                "inflow_dynamics_options",
                "option of the inflow states, repeatable (e.g. apparent_mass=0.679)",
                _options("inflow_dynamics."),
                metavar=kv,
                repeat=True,
            ),
        ],
        "flight": [
            Flag(
                "--theta_0",
                "theta_0",
                "collective pitch of moment trim: rad, or with a unit (8.2deg)",
                _angle("--theta_0", "theta_0"),
                metavar="ANGLE",
            ),
            Flag(
                "--alpha_R",
                "alpha_R",
                "rotor angle of attack of moment trim: rad, or with a unit (2deg)",
                _angle("--alpha_R", "alpha_R"),
                metavar="ANGLE",
            ),
            Flag(
                "--set",
                "overrides",
                "change a case parameter, repeatable: C_W=0.006, n_blades=2, cd0=0.012, "
                "pretwist=-8deg, lag_frequency=0.7, damping_lag=0.005,0.0008, or a key path "
                "(solver.options.steps=504)",
                parse_set_items,
                metavar="NAME=VALUE",
                repeat=True,
                order=2,
            ),
        ],
    }


def parse_set_items(items: dict[str, Any]) -> dict[str, Any]:
    return {k: _plain(v) for k, v in items.items()}


#: step -> its flags (built on first use)
STEPS: dict[str, list[Flag]] = {}


def steps() -> dict[str, list[Flag]]:
    if not STEPS:
        STEPS.update(_steps())
    return STEPS


def add_case_option(parser: argparse.ArgumentParser) -> None:
    """``--case NAME|FILE`` (default: the shipped soft in-plane case)."""
    parser.add_argument("--case", default=None, metavar="NAME|FILE", help=CASE_HELP)


def add_steps(
    parser: argparse.ArgumentParser,
    names: Iterable[str],
    more_help: dict[str, str] | None = None,
) -> None:
    """The flags of the steps ``names`` (each default None: the case's); ``more_help``
    adds a command's own words to a flag's help."""
    table = steps()
    more = more_help or {}
    parser.formatter_class = HelpFormatter  # the installed names, read when help is printed
    for name in names:
        g = parser.add_argument_group(f"{name} (default: the case's)")
        for f in table[name]:
            text = f.help + more.get(f.flag, "")
            kw: dict[str, Any] = {"dest": f.dest, "default": None, "help": text}
            if f.metavar:
                kw["metavar"] = f.metavar
            if f.repeat:
                kw["action"] = "append"
            g.add_argument(f.flag, **kw)


def case_changes(args: argparse.Namespace, names: Iterable[str]) -> dict[str, Any]:
    """The changes of the case data the flags of ``args`` ask for (parts first, then
    options and values, then ``--set``), in the form of :meth:`CaseFile.with_values`."""
    table = steps()
    ordered: list[tuple[int, dict[str, Any]]] = []
    for name in names:
        for f in table[name]:
            value = getattr(args, f.dest, None)
            if value is None:
                continue
            if f.repeat:
                value = parse_set(value) if f.dest == "overrides" else parse_options(value, f.flag)
            ordered.append((f.order, f.change(value)))
    out: dict[str, Any] = {}
    for _order, change in sorted(ordered, key=lambda item: item[0]):
        out.update(change)
    if "model.name" in out:  # the model first: carrying its options reads the whole case
        out = {"model.name": out.pop("model.name"), **out}
    return out


def case_from_args(
    args: argparse.Namespace, names: Iterable[str], extra: dict[str, Any] | None = None
) -> Any:
    """The :class:`~rotorlab.cases.CaseFile` of ``--case`` (default soft-inplane) with the
    flags of the steps ``names`` (and ``extra`` changes) applied, validated.  A part's
    option that could not be carried is printed as a note by the command."""
    from rotorlab import cases  # start-up: rotorlab.cases (the parts, the schema); not for --help

    cf = cases.load(getattr(args, "case", None) or "soft-inplane")
    changes = case_changes(args, list(names))
    changes.update(extra or {})
    return cf.with_values(changes) if changes else cf
