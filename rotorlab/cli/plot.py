"""Draw a results folder (``rotorlab sweep --out DIR``): stability curves and more.

``--kind`` chooses the figure; the default is the first of the results' kind:

==========  ===================================================================
results     figures (``--kind``)
==========  ===================================================================
stability   ``stability`` (real parts against the swept parameter, per mode and
            k: the paper's stability plots), ``frequency``, ``damping``,
            ``complex`` (the exponents on the complex plane)
response    ``response`` (modal response against psi, from the harmonics)
trim        ``trim`` (trim curves)
modes       ``modes`` (rotating frequencies against the parameter)
==========  ===================================================================

The format follows the file extension of ``--out`` (png, pdf, svg ...; default
``DIR/<kind>.png``).

Examples::

    rotorlab plot results
    rotorlab plot results --kind complex --out roots.svg
    rotorlab plot results --k 2 --out k2.pdf
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rotorlab.cli._common import check_output_path, parse_ints
from rotorlab.errors import InputError
from rotorlab.plotting import save_figure
from rotorlab.plotting.tables import FIGURES

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab plot``."""
    parser.add_argument("directory", metavar="DIR", help="results folder of rotorlab sweep")
    parser.add_argument(
        "--kind",
        default=None,
        help="stability | frequency | damping | complex | response | trim | modes",
    )
    parser.add_argument(
        "--out",
        default=None,
        metavar="PATH",
        help="figure file (format from the extension; default DIR/<kind>.png)",
    )
    parser.add_argument("--k", default=None, help="stability: the k to draw, e.g. 0,2")
    parser.add_argument(
        "--x",
        default=None,
        metavar="PARAM",
        help="the swept parameter on the x axis (default the first)",
    )
    parser.add_argument("--title", default=None, help="figure title")


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab plot``; returns the exit status."""
    # start-up: rotorlab.results (the cases; pandas on use); not for --help
    from rotorlab import results

    res = results.load(args.directory)
    figures = FIGURES[res.kind]
    kind = args.kind or next(iter(figures))
    if kind not in figures:
        raise InputError(
            f"--kind {kind!r} does not apply to {res.kind} results; choose "
            f"{' or '.join(map(repr, figures))}",
            parameter="--kind",
        )
    out = Path(args.out) if args.out else Path(args.directory) / f"{kind}.png"
    check_output_path(str(out), "--out")
    kw: dict = {"title": args.title}
    if args.k is not None:
        if res.kind != "stability":
            raise InputError("--k applies to stability results", parameter="--k")
        kw["k"] = parse_ints(args.k, "--k")
    if args.x is not None:
        if kind == "complex" or res.kind == "response":
            raise InputError(f"--x does not apply to --kind {kind}", parameter="--x")
        if args.x not in res.parameters:
            raise InputError(
                f"--x {args.x!r}: the swept parameters are {res.parameters}", parameter="--x"
            )
        kw["x"] = args.x
    fig = res.plot(kind, **kw)
    save_figure(fig, out, dpi=120)
    print(f"saved {out}")
    return 0
