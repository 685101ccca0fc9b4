"""The documentation site built once per test session, tutorials executed: shared by
``tests/test_docs_build.py`` (the build, its pages and API reference) and
``tests/test_tutorials.py`` (every tutorial runs), so that CI executes each tutorial once.

The build is ``sphinx-build -W -b html docs OUT`` with myst-nb executing the tutorials
(``docs/conf.py``: in a temporary folder each, a tutorial that raises fails the build),
its execution cache in a fresh temporary folder: a test never reuses outputs cached by an
earlier build (they were computed with the rotorlab of that build).  Modules that use the
fixture put their tests in the ``docs_site`` xdist group, so that ``pytest -n auto --dist
loadgroup`` builds it on one worker only; the fixture is registered once, by
``tests/conftest.py`` (a test module that imported it would define a second session fixture
of its own, built again).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
GROUP = pytest.mark.xdist_group("docs_site")


@pytest.fixture(scope="session")
def docs_site(tmp_path_factory):
    """The built site's folder (one build, tutorials executed, per session)."""
    out = tmp_path_factory.mktemp("html")
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONWARNINGS="ignore::DeprecationWarning")
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-q", "-b", "html"]
        + ["-D", f"nb_execution_cache_path={out / '.jupyter_cache'}"]
        + ["-d", str(out / ".doctrees"), str(DOCS), str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=1800,
    )
    assert proc.returncode == 0, "sphinx-build -W failed:\n" + proc.stderr[-6000:]
    return out
