"""Recompute the seed paper's figures (section 4.2, Figs. 6-26) from rotorlab's analysis.

``rotorlab reproduce fig15`` draws one figure (``--out DIR``, default ``paper-figures``),
``rotorlab reproduce all`` every one; each figure's data is written as ``figN.csv`` beside
it.  ``--fast`` uses 5 advance ratios instead of 21 (the test suite's setting).  The paper's
settings are listed in :mod:`rotorlab.reproduce`; ``docs/validation/paper.md`` compares the
figures with the paper's statements.

Examples::

    rotorlab reproduce fig15 --fast
    rotorlab reproduce all --out paper-figures --format pdf
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

from rotorlab.errors import InputError

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab reproduce``."""
    parser.add_argument("figure", help="fig6 ... fig26, or all")
    parser.add_argument("--out", default="paper-figures", help="output directory")
    parser.add_argument("--fast", action="store_true", help="5 advance ratios instead of 21")
    parser.add_argument(
        "--format", dest="fmt", default="png", choices=("png", "pdf", "svg"), help="image format"
    )


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab reproduce``; returns the exit status."""
    import matplotlib  # start-up: matplotlib; not for --help

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotorlab import reproduce  # start-up: the whole analysis (scipy); not for --help

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {args.out!r} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--out {args.out!r}: cannot create the directory ({exc})") from exc
    if args.figure == "all":
        names = list(reproduce.FIGURES)
    else:
        names = [args.figure]  # compute() checks the name
    for name in names:
        fig, rows = reproduce.compute(name, fast=args.fast)
        path = out / f"{name}.{args.fmt}"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        keys = sorted({k for r in rows for k in r})
        with open(out / f"{name}.csv", "w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=keys)
            writer.writeheader()
            writer.writerows(rows)
        print(f"saved {path}", file=sys.stderr)
    return 0
