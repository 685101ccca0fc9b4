"""Floquet analysis of a rigid flapping blade in forward flight (the quick-start demo).

The blade obeys the classical rigid-flap equation with Lock number gamma and rotating flap
frequency nu (per rev):

    beta'' + (gamma/8)(1 + 4/3 mu sin psi) beta'
           + [nu^2 + (gamma/8)(4/3 mu cos psi + mu^2 sin 2 psi)] beta = 0

(Johnson, "Helicopter Theory", 1980, sec. 5.x; uniform inflow, no reversed flow).  For each
advance ratio the characteristic exponents are computed with the paper's transition-matrix
method and, as an independent check, with a second solver; the table is printed and the real
part and frequency of the flap exponent against mu are saved as a plot.
"""

from __future__ import annotations

import argparse
import math
from typing import Any

import numpy as np

from rotorlab._checks import check_int, check_positive, check_range
from rotorlab.cli._common import (
    DEFAULT_MAX_POINTS,
    check_output_path,
    check_points,
    finite_float,
    parse_options,
)
from rotorlab.plotting import save_figure
from rotorlab.plotting.floquet import plot_exponents


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab demo``."""
    parser.add_argument("--lock-number", type=finite_float, default=5.5, help="gamma (default 5.5)")
    parser.add_argument(
        "--nu", type=finite_float, default=1.125, help="rotating flap frequency, per rev (1.125)"
    )
    parser.add_argument("--mu-max", type=finite_float, default=0.5, help="largest advance ratio")
    parser.add_argument("--points", type=int, default=11, help="number of advance ratios")
    parser.add_argument(
        "--max-points",
        type=int,
        default=DEFAULT_MAX_POINTS,
        metavar="N",
        help="largest --points accepted (default %(default)s)",
    )
    parser.add_argument(
        "--solver-option",
        dest="solver_options",
        action="append",
        metavar="KEY=VALUE",
        help="option of --solver (repeatable), e.g. steps=504",
    )
    parser.add_argument(
        "--solver",
        default=None,
        help="periodic solver name (default: rotorlab's default solver, "
        "rotorlab.periodic.DEFAULT_SOLVER)",
    )
    parser.add_argument(
        "--check-solver", default="harmonic-balance", help="second solver for the check column"
    )
    parser.add_argument(
        "--plot", default="rotorlab-demo.png", help="where to save the plot ('' for none)"
    )


def flap_exponents(
    lock_number: float, nu: float, mus: np.ndarray, solver: str, **options: Any
) -> np.ndarray:
    """The flap exponent (upper half plane, frequency near nu) for each advance ratio."""
    # start-up: rotorlab.periodic (the solvers and their registry); not for --help
    from rotorlab.periodic import get_solver
    from rotorlab.periodic.examples import rigid_flap

    s = get_solver(solver, **options)
    out = np.empty(len(mus), dtype=complex)
    for i, mu in enumerate(mus):
        fl = s.floquet(rigid_flap(lock_number=lock_number, nu=nu, mu=float(mu)))
        # omega is known only modulo 1/rev: resolve both exponents of the pair towards nu
        # and keep the one that lands nearest (the other is its conjugate image).
        lam = fl.resolved_exponents(hint=np.full(fl.n, nu))
        out[i] = lam[int(np.argmin(np.abs(lam.imag - nu)))]
    return out


def run(args: argparse.Namespace) -> int:
    """Print the exponent table and save the plot."""
    gamma = check_positive("lock_number", args.lock_number, allow_zero=True)
    nu = check_positive("nu", args.nu)
    mu_max = check_range("mu_max", args.mu_max, 0.0, 1.0)
    n = check_int("points", args.points, minimum=2)
    check_points(n, f"--points {n}", check_int("--max-points", args.max_points, minimum=2))
    check_output_path(args.plot, "--plot")
    options = parse_options(args.solver_options, "--solver-option")
    if args.solver is None:
        from rotorlab.periodic import DEFAULT_SOLVER  # start-up: rotorlab.periodic

        args.solver = DEFAULT_SOLVER
    mus = np.linspace(0.0, mu_max, n)
    main = flap_exponents(gamma, nu, mus, args.solver, **options)
    check = flap_exponents(gamma, nu, mus, args.check_solver)
    hover = complex(-gamma / 16, math.sqrt(max(nu**2 - (gamma / 16) ** 2, 0.0)))
    print(f"Rigid flapping blade: gamma = {gamma:g}, nu = {nu:g}/rev")
    print(f"hover, analytic: zeta = {hover.real:.6f}, omega = {hover.imag:.6f} /rev")
    print(
        f"{'mu':>6} {'zeta (' + args.solver + ')':>28} {'omega':>10} "
        f"{'|diff| vs ' + args.check_solver:>28}"
    )
    for mu, a, b in zip(mus, main, check, strict=True):
        print(f"{mu:6.3f} {a.real:28.8f} {a.imag:10.6f} {abs(a - b):28.2e}")
    if args.plot:
        import matplotlib  # start-up: matplotlib, only for --plot

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig = plot_exponents(
            mus,
            {args.solver: main, args.check_solver: check},
            reference=hover,
            reference_label="hover, analytic",
            title=f"Rigid flapping blade, Floquet exponent ($\\gamma$={gamma:g}, $\\nu$={nu:g})",
        )
        save_figure(fig, args.plot, dpi=120)
        plt.close(fig)
        print(f"plot saved to {args.plot}")
    return 0
