"""The shipped case files (``rotorlab/cases/*.toml``: the only definition of the paper's
cases): their names and their text.  The doors from a name to objects (:func:`get_case`,
:func:`~rotorlab.cases.load`) are in :mod:`rotorlab.cases._casefile`."""

from __future__ import annotations

import difflib
import os
from importlib import resources
from pathlib import Path
from typing import Any

from rotorlab.cases._values import CaseFileError

__all__ = ["available", "available_cases", "is_case_file", "named_text"]


def _shipped() -> Any:
    return resources.files("rotorlab") / "cases"


def available() -> list[str]:
    """Names of the shipped case files (``rotorlab/cases/*.toml``)."""
    return sorted(p.name[: -len(".toml")] for p in _shipped().iterdir() if p.name.endswith(".toml"))


def available_cases() -> list[str]:
    """Names accepted by :func:`get_case` (the shipped case files)."""
    return available()


def named_text(name: str) -> str:
    """The text of a shipped case file (what ``rotorlab case show NAME`` prints).

    Raises
    ------
    CaseFileError
        For an unknown name, with the close matches.
    """
    names = available()
    if not isinstance(name, str) or name not in names:
        close = difflib.get_close_matches(str(name), names, n=2)
        hint = f"; did you mean {' or '.join(map(repr, close))}?" if close else ""
        raise CaseFileError(
            f"unknown case {name!r}{hint} Shipped cases: {', '.join(names)}; or give the path "
            "of a .toml case file",
            key="case",
        )
    return (_shipped() / f"{name}.toml").read_text(encoding="utf-8")


def is_case_file(spec: Any) -> bool:
    """True when ``spec`` names a TOML case file (a path ending in .toml, or an existing
    file that is not a shipped name)."""
    if isinstance(spec, os.PathLike):
        return True
    if not isinstance(spec, str):
        return False
    return spec.lower().endswith(".toml") or (
        ("/" in spec or os.sep in spec) and Path(spec).is_file()
    )
