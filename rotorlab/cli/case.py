"""Case files: list the shipped cases, print one as a starting file, validate a file.

Examples::

    rotorlab case list
    rotorlab case show soft-inplane > my-rotor.toml     # a complete, commented case file
    rotorlab case show --out my-rotor.toml               # the default (soft-inplane)
    rotorlab case check my-rotor.toml                    # exit 0 and a summary, or one error

``docs/workbench.md`` lists every key of a case file.  Any command takes ``--case FILE``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rotorlab.errors import InputError

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab case``."""
    sub = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    sub.add_parser("list", help="the shipped case names")
    show = sub.add_parser("show", help="print a case as a complete case file")
    show.add_argument(
        "name",
        nargs="?",
        default="soft-inplane",
        metavar="NAME|FILE",
        help="shipped case name or case file (default soft-inplane)",
    )
    show.add_argument("--out", default=None, metavar="FILE", help="write it to FILE")
    show.add_argument("--force", action="store_true", help="overwrite an existing --out")
    check = sub.add_parser("check", help="validate case files")
    check.add_argument("files", nargs="+", metavar="FILE", help="case file(s) or names")


def _summary(cf) -> str:
    modes = cf.case.blade.rotating_modes(flap=1, lag=1, torsion=1, basis=cf.settings.basis)
    f = {fam: float(modes[fam].frequencies[0]) for fam in ("flap", "lag", "torsion")}
    s = cf.settings
    sweep = (
        f"{cf.sweep.size} {cf.sweep.kind} points over {', '.join(cf.sweep.parameters)}"
        if cf.sweep.parameters
        else "no sweep"
    )
    rotor = ""
    if cf.is_rotor:
        parts = [f"{cf.case.rotor.n_blades} blades"]
        if cf.body is not None:
            parts.append(f"body {cf.body.name}")
        if cf.inflow_dynamics is not None:
            parts.append(f"inflow states {cf.inflow_dynamics.name}")
        rotor = f"; the rotor: {', '.join(parts)}"
    return (
        f"OK {cf.name}: first rotating frequencies flap {f['flap']:.4f}, lag {f['lag']:.4f}, "
        f"torsion {f['torsion']:.4f} per rev; {s.trim.procedure.name} trim, "
        f"{s.trim.inflow.name} inflow; {s.model_name} {s.effective_modes}; "
        f"k = {','.join(map(str, s.k))}; {s.solver_name}; {sweep}{rotor}"
    )


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab case``; returns the exit status."""
    from rotorlab import cases  # start-up: rotorlab.cases (the parts, the schema); not for --help

    if args.action == "list":
        for name in cases.available():
            cf = cases.load(name)
            print(f"{name:16s} {cf.description}")
        return 0
    if args.action == "show":
        if cases.is_case_file(args.name):
            text = cases.load(args.name).to_toml()
        else:
            text = cases.named_text(args.name)
        if args.out is None:
            print(text, end="")
            return 0
        out = Path(args.out)
        if out.exists() and not args.force:
            raise InputError(
                f"--out {args.out!r} exists; add --force to overwrite it", parameter="--out"
            )
        try:
            out.write_text(text, encoding="utf-8")
        except OSError as exc:
            raise InputError(
                f"--out {args.out!r}: cannot write it ({exc.strerror or exc})", parameter="--out"
            ) from None
        print(f"wrote {out}")
        return 0
    for spec in args.files:
        cf = cases.load(spec)
        print(f"{spec}: {_summary(cf)}")
    return 0
