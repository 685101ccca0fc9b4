"""Shared pytest configuration.

Hypothesis under CI (``CI`` set in the environment): reproducible but not blind.  Every
property test draws its examples from one seed derived from the commit under test (the
first 8 hex digits of ``git rev-parse HEAD``, as an integer), so a CI run is reproducible
and each new commit explores new examples; the seed is printed in the log's header with
the command that replays it (``--hypothesis-seed=N``, which also overrides the derived
seed).  Without a git checkout the seed falls back to 0 (said in the header).  Locally
(no ``CI``) each run draws fresh examples and the example database (``.hypothesis/``)
replays the failures found.  A failure found this way is fixed and then kept as an
``@example`` of its test.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest
from hypothesis import settings

# The documentation site (built once per session, tutorials executed) is registered here, in
# one place: a fixture imported into two test modules is two fixture definitions, each with
# its own session instance -- the site was built twice, ~65 s each (issue 15, item 5).
from tests.docs_site import docs_site  # noqa: F401 - registers the shared fixture

settings.register_profile("ci", derandomize=False, print_blob=True, database=None)

_SEED: dict[str, object] = {}


def _commit() -> str | None:
    """The commit of the checkout under test (None without git)."""
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            cwd=Path(__file__).parent,
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    sha = out.stdout.strip()
    return sha if len(sha) >= 8 else None


def commit_seed(sha: str | None) -> int:
    """The hypothesis seed of a commit: its first 8 hex digits as an integer (0 without)."""
    return int(sha[:8], 16) if sha else 0


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config: pytest.Config) -> None:
    # before hypothesis's own pytest_configure, which reads --hypothesis-seed
    if not os.environ.get("CI"):
        return
    settings.load_profile("ci")
    given = config.getoption("hypothesis_seed", default=None)
    if given is not None:
        _SEED.update(seed=given, source="given on the command line")
        return
    sha = _commit()
    seed = commit_seed(sha)
    config.option.hypothesis_seed = str(seed)
    _SEED.update(
        seed=seed, source=f"from commit {sha[:12]}" if sha else "no git checkout: fallback 0"
    )


def pytest_report_header(config: pytest.Config) -> str | None:
    if not _SEED:
        return None
    return (
        f"hypothesis seed {_SEED['seed']} ({_SEED['source']}); replay a failure with "
        f"CI=1 python -m pytest --hypothesis-seed={_SEED['seed']} NODEID"
    )
