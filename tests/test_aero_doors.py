"""Every aerodynamics part of issue 17 through every door, by name with options (issue 17,
item 6): Python, ``rotorlab stability --aero NAME --aero-option KEY=VALUE``, a case file's
``[aerodynamics]`` section (``rotorlab case check`` and ``rotorlab stability --case FILE``),
``rotorlab sweep --case FILE`` and ``rotorlab plot`` of its folder.

What is checked is that the doors deliver the same part with the same options: each door's
k = 0 exponents equal the Python API's (``RotorCase.with_parts``) to the digits the JSON and
CSV files carry, and the option is not silently dropped (the exponents differ from the
part's defaults).  The physics of each part is verified in ``tests/aero``.  Slow: six
commands per part (about 10 s per part on an idle machine, most of it the commands' start).
"""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys

import pytest

EXE = shutil.which("rotorlab")
MU = 0.1
#: name -> (options as Python values, as CLI strings, as TOML lines)
PARTS = {
    "compressible": (
        {"tip_mach": 0.5, "rule": "karman-tsien"},
        ["tip_mach=0.5", "rule=karman-tsien"],
        ["tip_mach = 0.5", 'rule = "karman-tsien"'],
    ),
    "table": (
        {"table": "naca0012", "tip_mach": 0.5},
        ["table=naca0012", "tip_mach=0.5"],
        ['table = "naca0012"', "tip_mach = 0.5"],
    ),
    "unsteady": (
        {"indicial": "leishman-beddoes"},
        ["indicial=leishman-beddoes"],
        ['indicial = "leishman-beddoes"'],
    ),
    "dynamic-stall": (
        {"tip_mach": 0.3},
        ["tip_mach=0.3"],
        ["tip_mach = 0.3"],
    ),
}


def _run(*args, cwd=None):
    cmd = [EXE, *args] if EXE else [sys.executable, "-m", "rotorlab.cli.main", *args]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)


def _python(name, options):
    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case
    from rotorlab.errors import OptionsNotCarried

    if name == "table":  # a table covers reversed flow itself: the case's F is dropped, saying so
        with pytest.warns(OptionsNotCarried, match="reverse_flow"):
            case = get_case("soft-inplane").with_parts(
                aerodynamics=name, aerodynamics_options=options
            )
    else:
        case = get_case("soft-inplane").with_parts(aerodynamics=name, aerodynamics_options=options)
    res = Analysis(case, k=0).run(mu=MU)
    return _by_mode((e.mode, e.real, e.imag) for e in res.stability[0].exponents)


def _by_mode(items):
    """mode -> the (real, imag) of its exponents with imag >= 0 (one of each conjugate
    pair, as the tables list them), sorted."""
    out: dict[str, list] = {}
    for mode, real, imag in items:
        if float(imag) >= 0.0:
            out.setdefault(mode, []).append((float(real), float(imag)))
    return {m: sorted(v) for m, v in out.items()}


def _from_json(text):
    data = json.loads(text)
    return _by_mode((e["mode"], e["real"], e["imag"]) for e in data["exponents"])


def _case_file(tmp_path, name, lines):
    out = _run("case", "show", "soft-inplane")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    i = text.index("[aerodynamics]")
    j = text.index("\n[", i + 5)
    keep = [] if name == "table" else ["reverse_flow = -1"]
    section = "\n".join(["[aerodynamics]", f'model = "{name}"', *keep, *lines])
    path = tmp_path / f"{name}.toml"
    path.write_text(text[:i] + section + "\n" + text[j:])
    return path


def _same(a, b):
    assert a.keys() == b.keys()
    for key in a:
        assert len(a[key]) == len(b[key]), key
        for x, y in zip(a[key], b[key], strict=True):
            assert x == pytest.approx(y, rel=1e-9, abs=1e-12), key


@pytest.mark.slow
@pytest.mark.parametrize("name", list(PARTS))
def test_aero_part_through_every_door(name, tmp_path):
    """Python, the CLI's --aero/--aero-option, a case file (checked, run, swept, plotted):
    the same k = 0 exponents; and the options reach the part (not its defaults)."""
    options, flags, lines = PARTS[name]
    ref = _python(name, options)
    defaults = _python(name, {})
    assert any(abs(ref[m][0][0] - defaults[m][0][0]) > 1e-6 for m in ref), (
        "the options changed nothing"
    )

    args = ["--mu", str(MU), "--k", "0", "--json"]
    cli = _run("stability", "--aero", name, *sum((["--aero-option", f] for f in flags), []), *args)
    assert cli.returncode == 0, cli.stderr
    _same(_from_json(cli.stdout), ref)

    path = _case_file(tmp_path, name, lines)
    check = _run("case", "check", str(path))
    assert check.returncode == 0 and "OK" in check.stdout, check.stderr
    by_case = _run("stability", "--case", str(path), *args)
    assert by_case.returncode == 0, by_case.stderr
    _same(_from_json(by_case.stdout), ref)

    out = tmp_path / "sweep"
    sweep = _run(
        "sweep", "--case", str(path), "--mu", str(MU), "--k", "0", "--out", str(out),
        "--no-progress", "--workers", "1", "--no-plot",
    )  # fmt: skip
    assert sweep.returncode == 0, sweep.stderr
    with open(out / "results.csv") as fh:
        rows = [r for r in csv.DictReader(fh) if not r["error"]]
    swept = _by_mode((r["mode"], r["real"], r["imag"]) for r in rows)
    _same(swept, ref)
    plot = _run("plot", str(out), "--out", str(tmp_path / "stability.png"))
    assert plot.returncode == 0, plot.stderr
    assert (tmp_path / "stability.png").stat().st_size > 1000
    recorded = (out / "case.toml").read_text()
    assert f'model = "{name}"' in recorded
