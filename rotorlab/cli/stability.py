"""Floquet stability of the blade about its periodic equilibrium (seed sections 3.3, 4.2).

Trims the case, builds its aeroelastic model, finds the nonlinear periodic equilibrium by
quasilinearization when some k >= 1 is asked for, and prints the Floquet exponents of
every mode for each k (k = 0: nonlinear terms deleted; k >= 1: linearised about the
(k-1)-th iterate).  Every setting is the case's (--case NAME|FILE, default soft-inplane:
k = 0, 1, 2, propulsive trim, 2-2-2 cflt modes, the transition matrix); the flags change
it.  --json prints one object with "exponents" (a list of "mode", "k", "real", "imag",
"damping_ratio"; per rev, imag on the mode's own frequency branch), "trim" (the keys of
rotorlab trim --json), "equilibrium" (iterations, history) and, with --response, the
converged response per state on the azimuth grid.  --mu START:STOP:STEP sweeps the advance
ratio (a failing point is recorded and the sweep goes on) and --plot PATH draws it.

Examples:

    rotorlab stability --mu 0.3
    rotorlab stability --case stiff-inplane --mu 0.3 --k 0 --json
    rotorlab stability --model flap-lag --mu 0.3
    rotorlab stability --procedure moment --theta_0 8.2deg --alpha_R 0 --mu 0.3
    rotorlab stability --mu 0.3 --set damping_lag=0.005,0.0008 --solver magnus6
    rotorlab stability --case my-rotor.toml
    rotorlab stability --case stiff-inplane --mu 0:0.4:0.02 --k 0 --plot k0.png
    rotorlab stability --rotor --mu 0.3                       # 4 blades on a fixed hub
    rotorlab stability --body pitch-roll --inflow-dynamics pitt-peters --mu 0.2 --k 2
    rotorlab stability --body pitch-roll --body-option inertia_x=1.8 --mu 0.2
    rotorlab stability --case rotor-on-body.toml              # a case with [body]
    rotorlab stability --body hub-springs --rotor-speed 0.5:1.2:0.05 --k 0 --plot gr.png

The rotor (--rotor, --body, --inflow-dynamics, or a case file's [body] or
[inflow_dynamics] section) prints the fixed-frame exponents of the multiblade system
(collective, differential, regressing and advancing cyclic blade modes, the body's
coordinates, the inflow states) with --json giving RotorAnalysisResult.to_dict().
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

from rotorlab._checks import grid_count
from rotorlab.cli._common import (
    DEFAULT_MAX_POINTS,
    check_output_path,
    is_range,
    mu_values,
    parse_number,
)
from rotorlab.cli._flags import add_case_option, add_steps, case_from_args
from rotorlab.errors import InputError
from rotorlab.plotting import save_figure

__all__ = ["STEPS", "add_arguments", "run"]

#: the steps this command runs (their flags: rotorlab.cli._flags)
STEPS = (
    "blade",
    "aerodynamics",
    "inflow",
    "procedure",
    "trim solver",
    "model",
    "solver",
    "analysis",
    "rotor",
    "flight",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab stability``."""
    add_case_option(parser)
    parser.add_argument(
        "--mu",
        default=None,
        metavar="MU|START:STOP:STEP",
        help="advance ratio V cos(alpha_R) / (Omega R); a range sweeps it (default: the "
        "case's, soft-inplane: 0)",
    )
    parser.add_argument(
        "--response", action="store_true", help="include the converged response (with --json)"
    )
    parser.add_argument(
        "--plot", default=None, metavar="PATH", help="with a --mu range: save the real parts"
    )
    parser.add_argument(
        "--max-points",
        type=int,
        default=DEFAULT_MAX_POINTS,
        metavar="N",
        help="largest --mu range accepted (default %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument(
        "--rotor-speed",
        default=None,
        metavar="S|START:STOP:STEP",
        help="rotor speed over the case's (a rotor analysis: blade and body stiffness / S^2, "
        "damping / S); a range sweeps it, the ground-resonance picture",
    )
    parser.add_argument(
        "--rotor",
        action="store_true",
        help="the whole rotor (n_blades blades, fixed-frame multiblade exponents) instead of "
        "one blade; implied by --body, --inflow-dynamics and a case's [body] or "
        "[inflow_dynamics]",
    )
    add_steps(parser, STEPS)


#: imaginary parts within this of a multiple of 1/2 per rev are printed as locked
_LOCK = 1e-7


def _locked(imag: float) -> bool:
    return abs(2.0 * imag - round(2.0 * imag)) < _LOCK


def table(result: Any) -> str:
    """The exponent table of one analysis point (units in the header; a frequency locked
    to a multiple of 1/2 rev is marked and explained)."""
    counts = tuple(result.model.counts)
    lines = [
        f"# {result.model.name} {counts}, {result.trim.procedure} trim, "
        f"mu = {result.trim.mu:.4f}, theta_0 = {math.degrees(result.trim.theta_0):.3f} deg",
        f"{'k':>2} {'mode':<10} {'real (1/rev)':>13} {'imag (1/rev)':>13} {'damping':>9}",
    ]
    locked = False
    for k in sorted(result.stability):
        for e in result.stability[k].upper():
            mark = " *" if _locked(e.imag) else ""
            locked = locked or bool(mark)
            lines.append(
                f"{k:>2} {e.mode:<10} {e.real:+13.6f} {e.imag:13.5f} {e.damping_ratio:9.5f}{mark}"
            )
    if locked:
        lines.append(
            "# * frequency locked to a multiple of 1/2 per rev: the mode's multipliers are "
            "real, so its frequency is the branch's (not resolved) and the pair of real "
            "parts may differ"
        )
    if result.equilibrium is not None:
        eq = result.equilibrium
        steps = len(eq.iterates) - 1
        last = f", last change {eq.history[-1]:.2e}" if eq.history else ""
        note = (
            f" (stopped: k <= {eq.stopped_for} needs y^0 ... y^{eq.stopped_for - 1} only)"
            if eq.stopped_for is not None
            else ""
        )
        lines.append(f"# equilibrium: {steps} quasilinearization steps{last}{note}")
    return "\n".join(lines)


def rotor_table(result: Any) -> str:
    """The fixed-frame exponent table of one rotor point (RotorAnalysisResult)."""
    r = result.rotor
    parts = ", ".join(
        x
        for x in (
            f"{r.n_blades} {'identical' if r.identical else 'dissimilar'} blades",
            None if r.body is None else f"body {r.body.name}",
            None if r.inflow is None else f"inflow states {r.inflow.name}",
        )
        if x
    )
    lines = [
        f"# rotor: {result.model.name} {tuple(result.model.counts)}, {parts}; "
        f"{result.trim.procedure} trim, mu = {result.trim.mu:.4f}",
        f"{'k':>2} {'mode':<28} {'real (1/rev)':>13} {'imag (1/rev)':>13} {'damping':>9}",
    ]
    for k in sorted(result.stability):
        st = result.stability[k]
        lines.append(f"# k = {k}: {st.method}, frequencies in the fixed frame")
        for e in st.upper():
            lines.append(
                f"{k:>2} {e.mode:<28} {e.real:+13.6f} {e.imag:13.5f} {e.damping_ratio:9.5f}"
            )
    return "\n".join(lines)


def _analysis(args: argparse.Namespace, cf: Any) -> Any:
    """The blade's analysis, or the rotor's (--rotor, or a rotor case)."""
    return cf.rotor_analysis() if getattr(args, "rotor", False) else cf.analysis()


def _speed_values(text: Any, max_points: int) -> list[float] | None:
    """The rotor speeds of ``--rotor-speed`` (over the case's): one value, ``a,b,c`` or
    ``START:STOP:STEP`` (the stop included when on the grid), each > 0; None when not given."""
    if text is None:
        return None
    t = str(text).strip()
    if t.count(":") == 2:
        start, stop, step = (
            parse_number(v, f"--rotor-speed {label}")
            for v, label in zip(t.split(":"), ("START", "STOP", "STEP"), strict=True)
        )
        n = grid_count(start, stop, step, max_points)
        values = [start + i * step for i in range(n)]
    else:
        values = [parse_number(v, "--rotor-speed") for v in t.split(",")]
        if len(values) > max_points:
            raise InputError(
                f"--rotor-speed: {len(values)} values, more than --max-points {max_points}",
                parameter="--rotor-speed",
            )
    for v in values:
        if not (math.isfinite(v) and 0.0 < v <= 10.0):
            raise InputError(
                f"--rotor-speed expects speeds over the case's in (0, 10], got {v!r}",
                parameter="--rotor-speed",
            )
    return values


def _sweep(args: argparse.Namespace, cf: Any, mus: list[float], parameter: str = "mu") -> int:
    if args.response:
        raise InputError(f"--response is for one point, not with a {parameter} range")
    analysis = _analysis(args, cf)

    def progress(done: int, total: int) -> None:
        print(f"\r{done}/{total} points", end="", file=sys.stderr, flush=True)

    sw = analysis.sweep(parameter, mus, progress=progress)
    print(file=sys.stderr)
    if args.json:
        print(
            json.dumps(
                {
                    "parameter": parameter,
                    "rows": sw.rows(),
                    "failures": {f"{k:g}": v for k, v in sw.failures.items()},
                },
                indent=2,
            )
        )
    else:
        name = "mu" if parameter == "mu" else "speed"
        print(f"{name:>6} {'k':>2} {'mode':<10} {'real (1/rev)':>13} {'imag (1/rev)':>13}")
        for mu, res in zip(sw.values, sw.results, strict=True):
            if res is None:
                print(f"{mu:6.3f} FAILED: {sw.failures[mu]}")
                continue
            for k in sorted(res.stability):
                for e in res.stability[k].upper():
                    print(f"{mu:6.3f} {k:>2} {e.mode:<10} {e.real:+13.6f} {e.imag:13.5f}")
    if args.plot:
        blade = getattr(analysis, "analysis", analysis)  # a RotorAnalysis's blade analysis
        fig = sw.plot(title=f"{cf.name}: {blade.procedure} trim, {blade.model}")
        save_figure(fig, args.plot, dpi=120)
        print(f"saved {args.plot}", file=sys.stderr)
    return 1 if sw.failures else 0


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab stability``; returns the exit status."""
    if args.response and not args.json:
        raise InputError("--response is a JSON output: add --json")
    check_output_path(args.plot, "--plot")
    mus = mu_values(args.mu, args.max_points)
    sweep = mus is not None and is_range(args.mu)
    speeds = _speed_values(args.rotor_speed, args.max_points)
    speed_sweep = speeds is not None and is_range(args.rotor_speed)
    if speeds is not None:
        if sweep:
            raise InputError(
                "--rotor-speed and a --mu range: sweep one of them", parameter="--rotor-speed"
            )
        args.rotor = True
    if args.plot and not (sweep or speed_sweep):
        raise InputError("--plot draws a sweep: give a range, --mu START:STOP:STEP")
    cf = case_from_args(args, STEPS, {"mu": mus[0]} if mus is not None and not sweep else None)
    if sweep:
        return _sweep(args, cf, mus)
    if speed_sweep:
        return _sweep(args, cf, speeds, "rotor_speed")
    analysis = _analysis(args, cf)
    result = analysis.run(**({} if speeds is None else {"rotor_speed": speeds[0]}))
    from rotorlab.analysis import RotorAnalysis  # start-up: the analysis (scipy); not for --help

    if isinstance(analysis, RotorAnalysis):
        if args.response:
            raise InputError("--response is for a blade analysis, not for the rotor")
        print(json.dumps(result.to_dict(), indent=2) if args.json else rotor_table(result))
        return 0
    if args.json:
        print(json.dumps(result.to_dict(response=args.response), indent=2))
    else:
        print(table(result))
    return 0
