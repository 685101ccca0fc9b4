"""Every tutorial runs, top to bottom, in a fresh folder: executed once per session by the
documentation build (tests/docs_site.py: myst-nb runs its cells in order in a new Python
kernel in a temporary folder, and a tutorial that raises fails the build), the same code
a new user runs with ``python tutorials/NAME.py``; a tutorial the site does not include is
run with ``python`` itself.  Executing them once serves both the docs and this check (CI
time: they were run twice)."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.docs_site import GROUP

TUTORIALS = sorted((Path(__file__).parents[1] / "tutorials").glob("*.py"))
IN_SITE = re.compile(r"^[0-9][0-9]_.*\.py$")  # docs/conf.py include_patterns


def _script_only(source: str) -> list[str]:
    """What would run differently as a script than in a kernel: ``__file__``, IPython
    magics or ``get_ipython``, ``sys.argv``."""
    found = []
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and node.id in ("__file__", "get_ipython"):
            found.append(node.id)
        if isinstance(node, ast.Attribute) and node.attr == "argv":
            found.append("sys.argv")
    found += [line for line in source.splitlines() if line.lstrip().startswith(("%", "!"))]
    return found


@pytest.mark.slow
@GROUP
@pytest.mark.parametrize("path", TUTORIALS, ids=[p.stem for p in TUTORIALS])
def test_tutorial_runs(path, tmp_path, request):
    source = path.read_text()
    assert not _script_only(source), f"{path.name} would run differently as a script"
    if not IN_SITE.match(path.name):
        env = dict(os.environ, MPLBACKEND="Agg")
        proc = subprocess.run([sys.executable, str(path)], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=300)  # fmt: skip
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-4000:]
        return
    site = request.getfixturevalue("docs_site")  # the build raised on any failing cell
    page = site / "tutorials" / f"{path.stem}.html"
    assert page.exists(), f"{path.name} was not executed in the docs build"
    text = page.read_text()
    assert "cell_output" in text, f"{path.name}: no outputs"
    assert "Traceback (most recent call last)" not in text, f"{path.name} raised"


@pytest.mark.parametrize("path", TUTORIALS, ids=[p.stem for p in TUTORIALS])
def test_tutorial_opens_as_a_notebook(path):
    """Each tutorial is a percent-format script that jupytext opens as a notebook: a
    markdown title cell "Tutorial N: ..." (N its file number), prose and code cells, and
    the command that runs it."""
    import jupytext

    notebook = jupytext.read(path, fmt="py:percent")
    kinds = [cell.cell_type for cell in notebook.cells]
    assert kinds[0] == "markdown" and "code" in kinds and kinds.count("markdown") >= 3
    title = notebook.cells[0].source.splitlines()[0]
    number = int(path.stem.split("_")[0])
    assert title.startswith(f"# Tutorial {number}: "), title
    assert f"python tutorials/{path.name}" in notebook.cells[0].source
