"""The converged periodic equilibrium of one point (quasilinearization, seed Eqs. 25-29).

Trims the case, builds the aeroelastic model and iterates the quasilinearization from the
linear (k = 0) response to convergence (Eq. 29).  Prints, per state of y = (q, q') (modal
coordinates: tip flap and lag displacement / R, tip twist in rad; then their rates), the
Fourier coefficients of the converged response (mean, cos and sin of each harmonic).
``--json`` prints one object: ``trim`` (the keys of ``rotorlab trim --json``),
``equilibrium`` (iterations, history, final change), ``psi`` (the azimuth grid, rad),
``states`` (each state on the grid) and ``harmonics`` (per state ``cos`` and ``sin``, n =
0 ... --harmonics).  ``--plot PATH`` saves the modal response against psi (k = 0 and the
converged iterate).

Examples::

    rotorlab response --mu 0.3
    rotorlab response --case stiff-inplane --mu 0.35 --json
    rotorlab response --case my-rotor.toml --plot response.png
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np

from rotorlab._checks import check_int
from rotorlab.cli._common import check_output_path, parse_number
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
    "flight",
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab response``."""
    add_case_option(parser)
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument(
        "--plot",
        default=None,
        metavar="PATH",
        help="save the modal response against psi (format from the extension)",
    )
    parser.add_argument(
        "--harmonics", type=int, default=6, metavar="N", help="harmonics reported (default 6)"
    )
    parser.add_argument(
        "--n-psi",
        dest="n_psi",
        type=int,
        default=72,
        metavar="M",
        help="azimuths of the JSON grid (default 72)",
    )
    parser.add_argument(
        "--mu", default=None, metavar="MU", help="advance ratio (default: the case's)"
    )
    add_steps(parser, STEPS)


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab response``; returns the exit status."""
    # start-up: the analysis and the runner (scipy, the physics); not for --help
    from rotorlab.analysis import AnalysisResult
    from rotorlab.runner import response_harmonics, solve_response

    harmonics = check_int("--harmonics", args.harmonics, minimum=0)
    n_psi = check_int("--n-psi", args.n_psi, minimum=4)
    if harmonics > 64 or n_psi > 100_000:
        raise InputError("--harmonics is at most 64 and --n-psi at most 100000")
    check_output_path(args.plot, "--plot")
    point = {"mu": parse_number(args.mu, "--mu")} if args.mu is not None else None
    cf = case_from_args(args, STEPS, point)
    tr, model, eq = solve_response(cf)
    rows = response_harmonics(eq, model, harmonics)
    table: dict[str, dict[str, list[float]]] = {}
    for r in rows:
        h = table.setdefault(r["state"], {"cos": [], "sin": []})
        h["cos"].append(r["cos"])
        h["sin"].append(r["sin"])
    if args.json:
        psi = 2 * np.pi * np.arange(n_psi) / n_psi
        y = np.asarray(eq.response(psi)).reshape(n_psi, -1)
        print(
            json.dumps(
                {
                    "case": cf.name,
                    "model": model.name,
                    "modes": list(getattr(model, "counts", ())),
                    "trim": tr.to_dict(),
                    "equilibrium": eq.to_dict(),
                    "psi": psi.tolist(),
                    "states": {s: y[:, i].tolist() for i, s in enumerate(model.state_labels)},
                    "harmonics": table,
                },
                indent=2,
            )
        )
    else:
        shown = min(harmonics, 3)
        print(
            f"# {cf.name}: {model.name} {tuple(model.counts)}, {tr.procedure} trim, mu = "
            f"{tr.mu:.4f}, theta_0 = {math.degrees(tr.theta_0):.3f} deg; converged "
            f"response in {len(eq.iterates) - 1} quasilinearization steps (last change "
            f"{eq.history[-1]:.2e})"
        )
        head = ["mean"] + [f"{n}{t}" for n in range(1, shown + 1) for t in ("c", "s")]
        print(f"{'state':<16}" + "".join(f"{h:>12}" for h in head))
        for state, h in table.items():
            vals = [h["cos"][0]] + [h[p][n] for n in range(1, shown + 1) for p in ("cos", "sin")]
            print(f"{state:<16}" + "".join(f"{v:12.4e}" for v in vals))
        if shown < harmonics:
            print(f"# harmonics {shown + 1}..{harmonics}: --json")
    if args.plot:
        result = AnalysisResult(
            parameters={},
            trim=tr,
            model=model,
            equilibrium=eq,
            stability={},
            solver=cf.settings.solver_name,
        )
        fig = result.plot(title=f"{cf.name}: converged response, mu = {tr.mu:g}")
        save_figure(fig, args.plot, dpi=120)
        print(f"saved {args.plot}", file=sys.stderr)
    return 0
