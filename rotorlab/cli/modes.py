"""Rotating uncoupled blade modes (flap, lag, torsion) of a case, by Galerkin's method.

Prints the frequencies per rev of each family (--json for machine-readable output, with
--shapes N the mode shapes at N span stations), and with --plot PATH saves the fan
(Campbell) diagram to PATH and the mode shapes next to it (<stem>-shapes<suffix>).  The
mode counts and the basis are the case's (--case NAME|FILE, default soft-inplane: 2-2-2 on
5 functions); --modes and --basis change them.

Examples:

    rotorlab modes --json
    rotorlab modes --case stiff-inplane --modes 3,2,2 --basis 12 --plot fan.png
    rotorlab modes --set lag_frequency=0.65 --set I_m2=0.0008

--set NAME=VALUE changes the blade: NAME is a sectional parameter of the blade (I_m2, k_A,
hub_offset, flap_stiffness ...; the stiffnesses are kept, so the frequencies move), or
flap_frequency, lag_frequency, torsion_frequency (a new target: that family's stiffness is
found on the --basis, the others kept).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np

from rotorlab._checks import check_int
from rotorlab._fields import option_values
from rotorlab.cli._common import check_output_path
from rotorlab.cli._flags import add_case_option, add_steps, case_from_args
from rotorlab.cli.main import main as rotorlab_main
from rotorlab.errors import InputError
from rotorlab.plotting import save_figure

__all__ = ["STEPS", "add_arguments", "run"]

#: the steps this command runs (their flags: rotorlab.cli._flags); the model's flags are
#: its --modes and --basis
STEPS = ("blade", "model", "flight")

#: Largest number of span stations of --shapes.
MAX_SHAPES = 10_000


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the ``modes`` options to ``parser``."""
    add_case_option(parser)
    parser.add_argument("--json", action="store_true", help="print JSON instead of a table")
    parser.add_argument(
        "--shapes",
        type=int,
        default=0,
        metavar="N",
        help=f"also report the mode shapes at N equally spaced span stations (2 .. {MAX_SHAPES})",
    )
    parser.add_argument(
        "--plot",
        metavar="PATH",
        help="save the fan diagram to PATH and the mode shapes to <stem>-shapes<suffix>",
    )
    add_steps(parser, STEPS)


def _report(cf: Any, shapes: int) -> dict[str, Any]:
    blade = cf.case.blade
    modes = cf.modes()
    out: dict[str, Any] = {
        "case": cf.name,
        "basis": modes.basis,
        "frequencies_per_rev": modes.frequencies(),
        "blade": {
            k: list(v) if isinstance(v, tuple) else v for k, v in option_values(blade).items()
        },
    }
    if shapes:
        x = np.linspace(0.0, 1.0, shapes)
        out["shapes"] = {"x": x.tolist()}
        for fam in ("flap", "lag", "torsion"):
            out["shapes"][fam] = modes[fam].shape(x).tolist()
    return out


def _print_table(report: dict[str, Any], stream: Any) -> None:
    print(f"case {report['case']}: rotating uncoupled modes, basis {report['basis']}", file=stream)
    for fam, freqs in report["frequencies_per_rev"].items():
        values = "  ".join(f"{w:10.5f}" for w in freqs) or "-"
        print(f"  {fam:8s} per rev: {values}", file=stream)
    if "shapes" in report:
        x = report["shapes"]["x"]
        for fam in ("flap", "lag", "torsion"):
            for i, row in enumerate(report["shapes"][fam]):
                print(f"  {fam} mode {i + 1}:", file=stream)
                for xi, yi in zip(x, row, strict=True):
                    print(f"    x = {xi:6.3f}  {yi: .6f}", file=stream)


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab modes``; returns the exit status."""
    shapes = check_int("--shapes", args.shapes, minimum=0)
    if shapes == 1 or shapes > MAX_SHAPES:
        raise InputError(f"--shapes takes 2 .. {MAX_SHAPES} stations, got {shapes}")
    check_output_path(args.plot, "--plot")
    cf = case_from_args(args, STEPS)
    report = _report(cf, shapes)
    if args.plot:
        # start-up: rotorlab.plotting.modes imports rotorlab.blade (scipy); only for --plot
        from rotorlab.plotting.modes import plot_fan_diagram, plot_mode_shapes

        counts = cf.settings.counts
        path = Path(args.plot)
        fan = plot_fan_diagram(
            cf.case.blade,
            flap=max(counts[0], 1),
            lag=max(counts[1], 1),
            torsion=max(counts[2], 1),
            basis=cf.settings.basis,
        )
        save_figure(fan, path)
        shapes_path = path.with_name(f"{path.stem}-shapes{path.suffix or '.png'}")
        save_figure(plot_mode_shapes(cf.modes()), shapes_path)
        report["plots"] = {"fan_diagram": str(path), "mode_shapes": str(shapes_path)}
    if args.json:
        json.dump(report, sys.stdout, indent=2)
        print()
    else:
        _print_table(report, sys.stdout)
        for what, where in report.get("plots", {}).items():
            print(f"  saved {what}: {where}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """``python -m rotorlab.cli.modes``: this sub-command on its own."""
    return rotorlab_main(["modes", *(sys.argv[1:] if argv is None else argv)])


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
