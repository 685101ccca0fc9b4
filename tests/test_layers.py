"""The layers of ``docs/architecture.md`` hold: import-linter's contracts in
``pyproject.toml`` (``[tool.importlinter]``) are kept -- no package imports a layer above
its own, there are no import circles between layers, and the numerical core imports
neither pint nor matplotlib itself (issue 13, "a layered house, written down and
enforced")."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = ROOT / "pyproject.toml"


def test_import_linter_contracts_are_kept():
    cli = pytest.importorskip("importlinter.cli")
    status = cli.lint_imports(config_filename=str(PYPROJECT), no_cache=True, no_logo=True)
    assert status == 0, "import-linter: a contract is broken (run `lint-imports` for the report)"


def test_the_documented_layers_are_the_contract():
    """docs/architecture.md lists the same layers, top to bottom, as the contract checks."""
    tomllib = pytest.importorskip("tomllib")
    config = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["tool"]["importlinter"]
    # the package's layers (the one layers contract without containers; the other is
    # rotorlab.cases' own modules)
    (layers,) = (
        c["layers"]
        for c in config["contracts"]
        if c["type"] == "layers" and not c.get("containers")
    )
    page = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    block = page.split("## Layers", 1)[1].split("```", 2)[1]
    documented = [
        re.split(r"\s{2,}", line.strip())[0]
        for line in block.splitlines()
        if line.strip().startswith("rotorlab")
    ]
    assert documented == layers


def test_importing_the_layers_defers_the_heavy_modules():
    """The function-local imports that stay defer a heavy module (docs/architecture.md,
    "Function-local imports"): importing the case layer imports no scipy (the physics
    comes with the first case built), and importing every layer up to the workbench imports
    none of scipy.interpolate, pint, pandas, matplotlib, dask, sympy (each only where it is
    used)."""
    probe = (
        "import sys\n"
        "import rotorlab.cases\n"
        "print(','.join(m for m in ('scipy',) if m in sys.modules))\n"
        "import rotorlab.reproduce, rotorlab.analysis, rotorlab.rotor, rotorlab.parameters\n"
        "heavy = ('scipy.interpolate', 'pint', 'pandas', 'matplotlib', 'dask', 'sympy')\n"
        "print(','.join(m for m in heavy"
        " if m in sys.modules))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True
    ).stdout
    cases, layers = out.splitlines()
    assert cases == "", f"import rotorlab.cases imported {cases}"
    assert layers == "", f"importing the layers imported {layers}"
