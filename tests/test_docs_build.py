"""The documentation builds with Sphinx, warnings as errors, so a broken page fails CI.

``sphinx-build -W -b html docs <tmp>`` is what a reader's build runs (``docs/conf.py``: MyST
pages, numpydoc API reference, the tutorials read by jupytext).  A broken cross-reference,
a page left out of every toctree, a docstring that is not valid reStructuredText, a
tutorial that is not valid percent format: each is a warning, so each fails here.  The
other tests check what the build alone would not: every tutorial and every public package
has its page, and every page under ``docs/`` is a source of the build.
"""

from __future__ import annotations

import ast
import inspect
import pkgutil
import re
from pathlib import Path

import pytest

import rotorlab
from tests.docs_site import GROUP

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
TUTORIALS = sorted((ROOT / "tutorials").glob("[0-9][0-9]_*.py"))


pytestmark = GROUP  # the site is built once per session, on one xdist worker


@pytest.fixture
def html(request):
    """The built site (tests/docs_site.py: one build per session, shared with
    tests/test_tutorials.py)."""
    return request.getfixturevalue("docs_site")


@pytest.mark.slow
def test_sphinx_build_has_no_warnings(html):
    assert (html / "index.html").exists()
    assert (html / "api" / "index.html").exists()


@pytest.mark.slow
def test_every_tutorial_is_rendered(html):
    """Each ``tutorials/NN_*.py`` is a page, with its prose, its code and, executed, its
    outputs: printed numbers, and every figure the script saves shown in the page."""
    assert TUTORIALS
    for path in TUTORIALS:
        page = html / "tutorials" / f"{path.stem}.html"
        assert page.exists(), f"{path.name} was not rendered"
        text = page.read_text()
        title = re.search(r"^# # (.+)$", path.read_text(), re.M)
        assert title, f"{path.name} has no '# # Title' markdown heading"
        assert "highlight-ipython3" in text, f"{path.name}: code cells not highlighted"
        assert "cell_output" in text, f"{path.name}: not executed (no outputs)"
        saved = path.read_text().count(".savefig(")
        assert text.count("<img") >= saved, f"{path.name}: a saved figure is not shown"


@pytest.mark.slow
def test_api_reference_documents_the_public_api(html):
    """Every class and function a public package exports (``__all__``) has an entry."""
    text = "".join(p.read_text() for p in (html / "api").glob("*.html"))
    missing = []
    for package in PUBLIC_PACKAGES:
        module = __import__(f"rotorlab.{package}", fromlist=["__all__"])
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if not (inspect.isclass(obj) or inspect.isfunction(obj)):
                continue  # constants and instances are described in the module's text
            if not getattr(obj, "__module__", "").startswith("rotorlab"):
                continue  # re-exported from elsewhere (pint's Quantity as Q_)
            if f'id="rotorlab.{package}.{name}"' not in text:
                missing.append(f"rotorlab.{package}.{name}")
    assert not missing, f"not in the API reference: {missing}"


PUBLIC_PACKAGES = sorted(
    m.name for m in pkgutil.iter_modules(rotorlab.__path__) if not m.name.startswith("_")
)


@pytest.mark.slow
def test_every_public_module_is_in_the_api_reference(html):
    """Each public module of ``rotorlab`` has its entry (a hand-written page of
    ``docs/api/`` or, until it has one, the automatic "Other modules" page)."""
    text = "".join(p.read_text() for p in (html / "api").glob("*.html"))
    missing = [m for m in PUBLIC_PACKAGES if f'id="module-rotorlab.{m}"' not in text]
    assert not missing, f"public modules missing from the API reference: {missing}"


def test_every_page_is_a_source_of_the_build():
    """Every markdown page under ``docs/`` matches ``include_patterns`` of ``docs/conf.py``
    (a page outside them would silently not be built)."""
    from fnmatch import fnmatch

    tree = ast.parse((DOCS / "conf.py").read_text())
    (patterns,) = [
        ast.literal_eval(node.value)
        for node in tree.body
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "include_patterns"
    ]
    pages = [
        p.relative_to(DOCS).as_posix()
        for p in DOCS.rglob("*.md")
        if "_build" not in p.parts and "tutorials" not in p.parts
    ]
    orphans = [
        p
        for p in pages
        if not any(fnmatch(p, pat) and p.count("/") == pat.count("/") for pat in patterns)
    ]
    assert not orphans, f"pages under docs/ that the build ignores: {orphans}"
