"""Entry point of the ``rotorlab`` command.

Each sub-command lives in its own module of :mod:`rotorlab.cli` and exposes
``add_arguments(parser)`` and ``run(args) -> int``; the module docstring's first line is the
sub-command's help.  A :class:`rotorlab.errors.RotorlabError` raised by a sub-command is
reported in one line naming what failed, with exit status 2.
"""

from __future__ import annotations

import argparse
import ast
import gc
import importlib
import os
import re
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path

from rotorlab import __version__
from rotorlab._threads import limit_before_import, limit_process, limited_blas
from rotorlab.errors import RotorlabError, RotorlabWarning

#: sub-command name -> module implementing it
SUBCOMMANDS: dict[str, str] = {
    "demo": "rotorlab.cli.demo",
    "modes": "rotorlab.cli.modes",
    "trim": "rotorlab.cli.trim",
    "stability": "rotorlab.cli.stability",
    "reproduce": "rotorlab.cli.reproduce",
    "plugins": "rotorlab.cli.plugins",
    "sweep": "rotorlab.cli.sweep",
    "response": "rotorlab.cli.response",
    "plot": "rotorlab.cli.plot",
    "case": "rotorlab.cli.case",
}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The argument parser, complete for the sub-command ``command`` (None: every
    sub-command, as the documentation's reference uses it).

    Only ``command``'s module is imported and given its options: the others are listed
    with the first line of their module docstring, read from the source file, so that
    ``rotorlab --help`` imports neither numpy nor the physics (issue 15: under 0.3 s).
    """
    parser = argparse.ArgumentParser(
        prog="rotorlab",
        description="Rotor blade aeroelastic stability and response in forward flight.",
    )
    parser.add_argument("--version", action="version", version=f"rotorlab {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, module_name in SUBCOMMANDS.items():
        if command is None or name == command:
            module = importlib.import_module(module_name)
            text = plain_text(module.__doc__ or "")
        else:
            module, text = None, plain_text(_docstring(module_name))
        doc = text.splitlines()
        p = sub.add_parser(
            name,
            help=doc[0] if doc else name,
            description=text,
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        if module is not None:
            module.add_arguments(p)
            p.set_defaults(_run=module.run)
    return parser


def _docstring(module_name: str) -> str:
    """The docstring of a sub-command's module, read from its source without importing it
    (the sub-commands' modules sit next to this one and begin with their docstring; only
    that literal is evaluated, not the whole module parsed)."""
    text = Path(__file__).with_name(module_name.rsplit(".", 1)[-1] + ".py").read_text("utf-8")
    quote = text[:3]
    if quote not in ('"""', "'''"):
        return ""
    return ast.literal_eval(text[: text.index(quote, 3) + 3])


def _command(argv: Sequence[str]) -> str | None:
    """The sub-command named on the command line (the first word that is not an option:
    the top level takes no option with a value), or None."""
    return next((a for a in argv if not a.startswith("-")), None)


_ROLE = re.compile(r":[a-z]+:`~?([^`<]*?)(?:\s*<[^>]*>)?`")


def plain_text(doc: str) -> str:
    """A module docstring as plain help text: ``code`` and Sphinx role markup (a role with
    its target) to words, ``Examples::`` to ``Examples:``, the rules of an RST table
    dropped."""

    def role(m: re.Match) -> str:
        text = m.group(1).strip()
        return text.rsplit(".", 1)[-1] if "." in text and " " not in text else text

    out = []
    for line in doc.strip().splitlines():
        if set(line.strip()) <= {"=", " "} and line.strip():
            continue  # an RST table rule
        line = _ROLE.sub(role, line).replace("``", "")
        out.append(line[:-2] + ":" if line.endswith("::") else line)
    return "\n".join(out)


def _note(command: str):
    """A ``warnings.showwarning`` that prints a RotorlabWarning as ``rotorlab CMD: note:
    ...`` (and any other warning as Python does)."""
    default = warnings.showwarning

    def show(message, category, filename, lineno, file=None, line=None):
        if issubclass(category, RotorlabWarning):
            print(f"rotorlab {command}: note: {message}", file=sys.stderr)
        else:
            default(message, category, filename, lineno, file, line)

    return show


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``rotorlab`` command (``argv``: its arguments; None: this process is the
    command, ``sys.argv``); returns the exit status."""
    if argv is None:
        # the process is the command: its BLAS libraries load with one thread (numpy is
        # imported as the parser is built, after this)
        limit_before_import()
        try:
            status = _main(sys.argv[1:], console=True)
        except KeyboardInterrupt:
            # Ctrl-C outside a sweep's own handling (during start-up, or in a command that
            # computes in this process): one line and the status of a tool ended by SIGINT,
            # not a traceback of whatever was running (only when the process is the command)
            print(
                f"rotorlab: interrupted ({_command(sys.argv[1:]) or 'start-up'})", file=sys.stderr
            )
            if getattr(sys.modules.get("__main__"), "__spec__", None) is not None:
                # run as `python -m rotorlab.cli.main`: CPython ends such a process by SIGINT
                # (status -2, not 130) whenever the interrupt was raised inside an exec'd or
                # eval'd string -- a namedtuple or dataclass being made while a module
                # imports -- though it was handled here (its "unhandled KeyboardInterrupt"
                # flag is set by the string's code and never cleared); so the status is
                # given to the operating system now, the output flushed first
                sys.stdout.flush()
                sys.stderr.flush()
                os._exit(130)
            return 130
        # the process ends next: the interpreter's final garbage collections would walk
        # every object the command made (~0.1-0.3 s after a sweep and its figure); frozen
        # objects are left to the operating system (not done for an in-process call, whose
        # caller lives on)
        gc.freeze()
        return status
    return _main(list(argv))


def _main(argv: list[str], console: bool = False) -> int:
    parser = build_parser(_command(argv) or "")
    args = parser.parse_args(argv)
    args._console = console  # the process is the command (rotorlab.cli.sweep's figure helper)
    try:
        with warnings.catch_warnings():
            # a RotorlabWarning (a value changed, a damaged point file recomputed) is one
            # note line on stderr
            warnings.simplefilter("always", RotorlabWarning)
            warnings.showwarning = _note(args.command)
            if console:
                # the process is the command: one BLAS thread for all of it, also for the
                # libraries (numpy's, scipy's OpenBLAS) its sub-command imports later --
                # a block limit entered before they load would leave them unlimited
                limit_process()
            with limited_blas():  # every sub-command: one BLAS thread (rotorlab._threads)
                status = int(args._run(args) or 0)
            sys.stdout.flush()  # a closed pipe shows here, inside the handler below
            return status
    except RotorlabError as exc:
        print(f"rotorlab {args.command}: error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # the reader of our output went away (| head): end quietly with the status of a
        # tool ended by SIGPIPE; stdout is pointed at /dev/null so the interpreter's final
        # flush does not raise again
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
