"""List the installed plugins of every interface (entry-point groups).

Built-in models are listed too: they register through the same entry points as third-party
packages.  With ``--json`` one JSON object ``{group: {name: "module:Class"}}`` is printed
(plus ``"clashes"`` and ``"broken"`` when there are any).  A name registered by two
installed distributions is reported with both; only that name is unusable, and the exit
status is 1.
"""

from __future__ import annotations

import argparse
import json

from rotorlab.errors import PluginError
from rotorlab.registry import registries


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab plugins``."""
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument(
        "--check",
        action="store_true",
        help="also import every plugin and check that it subclasses its interface",
    )


def run(args: argparse.Namespace) -> int:
    """List (and optionally load) every registered plugin; name clashes are reported with
    both distributions (exit status 1 when there is one, or when ``--check`` fails)."""
    regs = registries()
    table = {group: reg.describe() for group, reg in regs.items()}
    clashes = {group: reg.clashes() for group, reg in regs.items()}
    broken: dict[str, dict[str, str]] = {}
    if args.check:
        for group, reg in regs.items():
            for name in reg.names():
                try:
                    reg.get(name)
                except PluginError as exc:
                    broken.setdefault(group, {})[name] = str(exc)
    status = 1 if any(clashes.values()) or broken else 0
    if args.json:
        out: dict = dict(table)
        if any(clashes.values()):
            out["clashes"] = {g: c for g, c in clashes.items() if c}
        if broken:
            out["broken"] = broken
        print(json.dumps(out, indent=2))
        return status
    for group, entries in table.items():
        print(f"{group} ({regs[group].kind}):")
        names = list(entries) + list(clashes[group])
        width = max((len(n) for n in names), default=0)
        for name, path in entries.items():
            note = f"  BROKEN: {broken[group][name]}" if name in broken.get(group, {}) else ""
            print(f"  {name:<{width}}  {path}{note}")
        for name, origins in clashes[group].items():
            print(
                f"  {name:<{width}}  NAME CLASH, unusable: registered by {' and by '.join(origins)}"
            )
    return status
