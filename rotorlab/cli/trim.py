"""Propulsive or moment trim of a case (seed section 3.2), one point or a sweep in mu.

One point prints the trim variables (--json: one JSON object with theta_0, theta_1c,
theta_1s, alpha_R in radians, lambda_0, C_T, converged, residuals, flap harmonics ...).
--mu START:STOP:STEP (or a,b,c) trims at each advance ratio, each starting from the
previous one (a failing point is recorded and the sweep goes on); --inflow all runs every
installed inflow model; --plot PATH saves the trim curves (like the seed's Figs. 4-5).
Every setting is the case's (--case NAME|FILE, default soft-inplane: propulsive trim,
uniform inflow, the transition matrix); the flags change it.

Examples:

    rotorlab trim --mu 0.3 --json
    rotorlab trim --procedure moment --mu 0.2 --theta_0 8.2deg --alpha_R 0
    rotorlab trim --mu 0:0.4:0.05 --inflow all --plot fig4.png
    rotorlab trim --mu 0.3 --set C_W=0.006 --set n_blades=2 --rigid-flap 1.1
    rotorlab trim --mu 0.3 --trim-solver runge-kutta --trim-solver-option tableau=rk4
    rotorlab trim --mu 0.3 --inflow glauert --inflow-option k_x=1.0
    rotorlab trim --mu 0.3 --procedure-option pitch_limit=0.6

--set NAME=VALUE changes any flat case parameter (C_W, n_blades, cd0, parasite_drag,
reverse_flow, tip_loss, lock_number ...); angles (theta_0, alpha_R, flight_path_angle,
pretwist) take units, e.g. 8.2deg; the per-mode damping takes a list,
--set damping_lag=0.005,0.0008.  Values are read strictly (no decimal commas, no
expressions, finite numbers only); a sweep of more than --max-points (default 201) points
and a --plot path that cannot be written are refused before any work.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import Any

from rotorlab._checks import check_int
from rotorlab.cli._common import (
    DEFAULT_MAX_POINTS,
    check_output_path,
    is_range,
    mu_values,
)
from rotorlab.cli._flags import add_case_option, add_steps, case_from_args
from rotorlab.errors import InputError
from rotorlab.plotting import save_figure
from rotorlab.plotting.trim import plot_trim_sweep
from rotorlab.registry import get_registry

__all__ = ["STEPS", "add_arguments", "run"]

#: the steps this command runs (their flags: rotorlab.cli._flags)
STEPS = ("blade", "aerodynamics", "inflow", "procedure", "trim solver", "flight")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab trim``."""
    add_case_option(parser)
    parser.add_argument(
        "--mu",
        default=None,
        metavar="MU|START:STOP:STEP",
        help="advance ratio V cos(alpha_R) / (Omega R); a range or a list sweeps it "
        "(default: the case's, soft-inplane: 0)",
    )
    parser.add_argument(
        "--max-points",
        type=int,
        default=DEFAULT_MAX_POINTS,
        metavar="N",
        help="largest --mu range accepted (default %(default)s)",
    )
    parser.add_argument("--plot", default=None, metavar="PATH", help="save the sweep's curves")
    parser.add_argument("--json", action="store_true", help="print JSON")
    add_steps(
        parser, STEPS, more_help={"--inflow": "; all: every installed model (with a --mu range)"}
    )


def _table(res: Any) -> str:
    deg = 180.0 / math.pi
    rows = [
        ("procedure", res.procedure, ""),
        ("inflow", res.inflow, ""),
        ("mu", f"{res.mu:.4f}", ""),
        ("theta_0", f"{res.theta_0 * deg:.4f}", "deg"),
        ("theta_1c", f"{res.theta_1c * deg:.4f}", "deg"),
        ("theta_1s", f"{res.theta_1s * deg:.4f}", "deg"),
        ("alpha_R", f"{res.alpha_R * deg:.4f}", "deg (forward tilt)"),
        ("lambda_0", f"{res.lambda_0:.6f}", ""),
        ("C_T", f"{res.C_T:.6e}", ""),
        ("C_H", f"{res.C_H:.6e}", "(aft)"),
        ("beta_0", f"{res.beta_0:.6f}", "(tip w/R)"),
        ("beta_1c", f"{res.beta_1c:.6f}", ""),
        ("beta_1s", f"{res.beta_1s:.6f}", ""),
        ("converged", str(res.converged), f"in {res.iterations} iterations"),
        ("max |residual|", f"{max(abs(v) for v in res.residuals.values()):.2e}", ""),
    ]
    return "\n".join(f"{a:>15}  {b:<14} {c}" for a, b, c in rows)


def _sweep_table(s: Any) -> list[str]:
    deg = 180.0 / math.pi
    lines = [
        f"# {s.procedure} trim, {s.inflow} inflow",
        f"{'mu':>6} {'theta_0':>9} {'theta_1c':>9} {'theta_1s':>9} {'alpha_R':>9} "
        f"{'lambda_0':>9} {'C_T':>10} {'iter':>4}",
        f"{'':>6} {'(deg)':>9} {'(deg)':>9} {'(deg)':>9} {'(deg)':>9}",
    ]
    for r in s.results:
        lines.append(
            f"{r.mu:6.3f} {r.theta_0 * deg:9.4f} {r.theta_1c * deg:9.4f} "
            f"{r.theta_1s * deg:9.4f} {r.alpha_R * deg:9.4f} {r.lambda_0:9.5f} "
            f"{r.C_T:10.6f} {r.iterations:4d}"
        )
    for m, msg in s.failures.items():
        lines.append(f"{m:6.3f} FAILED: {msg}")
    return lines


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab trim``; returns the exit status (0, or 1 when a point failed)."""
    from rotorlab.trim import sweep  # start-up: rotorlab.trim (scipy); not for --help

    max_points = check_int("--max-points", args.max_points, minimum=1)
    check_output_path(args.plot, "--plot")
    mus = mu_values(args.mu, max_points)
    many = mus is not None and is_range(args.mu)
    if args.plot and not many:
        raise InputError("--plot draws a sweep: give a range, --mu START:STOP:STEP")
    every = args.inflow == "all"
    if every and not many:
        raise InputError("--inflow all needs a --mu range (one point uses one inflow model)")
    if every:
        args.inflow = None
    cf = case_from_args(args, STEPS, {"mu": mus[0]} if mus is not None and not many else None)
    if not many:
        res = cf.trim()
        print(json.dumps(res.to_dict(), indent=2) if args.json else _table(res))
        return 0 if res.converged else 1
    base = cf.settings.trim
    inflows = get_registry("rotorlab.inflow").names() if every else [None]
    sweeps = [
        sweep(cf.case, mu=mus, settings=base.with_parts(inflow=name) if name else base)
        for name in inflows
    ]
    if args.json:
        print(json.dumps({"sweeps": [s.to_dict() for s in sweeps]}, indent=2))
    else:
        for s in sweeps:
            print("\n".join(_sweep_table(s)))
    if args.plot:
        fig = plot_trim_sweep(sweeps, title=f"{cf.name}: {sweeps[0].procedure} trim")
        save_figure(fig, args.plot, dpi=120)
        print(f"saved {args.plot}", file=sys.stderr)
    return 1 if any(s.failures for s in sweeps) else 0
