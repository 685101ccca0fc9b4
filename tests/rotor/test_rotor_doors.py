"""The rotor on its body through every door: Python (RotorAnalysis), a case file's [body]
and [inflow_dynamics] sections (CaseFile.analysis, `rotorlab case check`, `rotorlab
stability --case FILE`) and the command line's flags (`rotorlab stability --rotor`,
--body, --body-option, --inflow-dynamics) give the same exponents.

Independent source: the Python door's own computation (each door builds the same
RotorAnalysis from its own input form: the exponents must agree bit for bit, and the
options must reach the parts rather than their defaults).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest

from rotorlab import cases
from rotorlab.analysis import RotorAnalysis
from rotorlab.cases import get_case

EXE = shutil.which("rotorlab")
BODY = {"inertia_x": 1.81, "inertia_y": 7.19, "height": 0.3}
TOML = """format = 1
base = "soft-inplane"

[analysis]
k = [0]

[body]
name = "pitch-roll"
inertia_x = 1.81
inertia_y = 7.19
height = 0.3

[inflow_dynamics]
name = "pitt-peters"
"""


def _run(*args, cwd=None):
    cmd = [EXE, *args] if EXE else [sys.executable, "-m", "rotorlab.cli.main", *args]
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)


def _table(exponents):
    """(mode, real, imag) sorted: what the doors are compared by."""
    return sorted((e["mode"], e["real"], e["imag"]) for e in exponents)


def _python(mu, **extra):
    ra = RotorAnalysis(
        get_case("soft-inplane"),
        body="pitch-roll",
        body_options=BODY,
        inflow_dynamics="pitt-peters",
        k=(0,),
        **extra,
    )
    res = ra.run(mu=mu)
    return res, _table(e.to_dict() for e in res.stability[0].exponents)


def _same(a, b):
    assert [m for m, _r, _i in a] == [m for m, _r, _i in b]
    np.testing.assert_allclose([r for _m, r, _i in a], [r for _m, r, _i in b], rtol=0, atol=1e-12)
    np.testing.assert_allclose([i for _m, _r, i in a], [i for _m, _r, i in b], rtol=0, atol=1e-12)


@pytest.fixture(scope="module")
def hover():
    return _python(0.0)


def test_a_case_file_with_a_body_is_a_rotor_analysis(tmp_path, hover):
    """[body] + [inflow_dynamics]: CaseFile.analysis() is a RotorAnalysis with those parts
    (their options, not the defaults), its exponents the Python door's; the file dumps and
    reads back to the same data; `rotorlab case check` accepts it."""
    path = tmp_path / "rotor-on-body.toml"
    path.write_text(TOML)
    cf = cases.load(str(path))
    assert cf.is_rotor
    assert cf.body.inertia_x == 1.81 and cf.body.height == 0.3
    ra = cf.analysis()
    assert isinstance(ra, RotorAnalysis)
    res = ra.run(mu=0.0)
    _same(_table(e.to_dict() for e in res.stability[0].exponents), hover[1])
    assert cases.loads(cf.to_toml()).data == cf.data
    check = _run("case", "check", str(path))
    assert check.returncode == 0, check.stderr
    assert "body pitch-roll" in check.stdout and "inflow states pitt-peters" in check.stdout


def test_the_command_line_flags_and_the_case_file_give_the_python_exponents(tmp_path, hover):
    """`rotorlab stability --body ... --inflow-dynamics ... --json` and `rotorlab stability
    --case FILE --json`: the same fixed-frame exponents as the Python door, the parts
    recorded in the JSON."""
    flags = ["--body", "pitch-roll"]
    for k, v in BODY.items():
        flags += ["--body-option", f"{k}={v}"]
    out = _run(
        "stability", *flags, "--inflow-dynamics", "pitt-peters", "--mu", "0", "--k", "0", "--json"
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["body"] == "pitch-roll" and data["inflow_dynamics"] == "pitt-peters"
    _same(_table(data["stability"]["0"]["exponents"]), hover[1])
    path = tmp_path / "rotor-on-body.toml"
    path.write_text(TOML)
    out = _run("stability", "--case", str(path), "--mu", "0", "--json")
    assert out.returncode == 0, out.stderr
    _same(_table(json.loads(out.stdout)["stability"]["0"]["exponents"]), hover[1])
    # the table form names the rotor's modes in the fixed frame
    text = _run("stability", "--case", str(path), "--mu", "0")
    assert text.returncode == 0 and "regressing lag 1" in text.stdout and "body roll" in text.stdout


def test_rotor_flag_alone_is_the_rotor_on_a_fixed_hub_in_forward_flight():
    """`rotorlab stability --rotor --mu 0.3 --k 0`: N blades on a fixed hub, Floquet over
    the blade passage, the Python door's exponents."""
    res = RotorAnalysis(get_case("soft-inplane"), k=(0,)).run(mu=0.3)
    want = _table(e.to_dict() for e in res.stability[0].exponents)
    out = _run("stability", "--rotor", "--mu", "0.3", "--k", "0", "--json")
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["body"] is None and data["stability"]["0"]["method"] == "Floquet, blade passage"
    _same(_table(data["stability"]["0"]["exponents"]), want)


def test_bad_rotor_input_is_a_named_error(tmp_path):
    """A [body] without its name, a misspelt body, an unknown option: the case-file error
    names the key and what was expected; on the command line too."""
    for text, where in (
        ("[body]\ninertia_x = 2.0\n", "body.name: missing"),
        ('[body]\nname = "pitch-rol"\n', "did you mean 'pitch-roll'"),
        ('[body]\nname = "pitch-roll"\ninertia = 3\n', "body.inertia: unknown key"),
    ):
        with pytest.raises(cases.CaseFileError, match=where):
            cases.loads('format = 1\nbase = "soft-inplane"\n' + text)
    out = _run("stability", "--body", "pitch-rol", "--mu", "0", "--k", "0")
    assert out.returncode != 0 and "pitch-roll" in out.stderr


def test_a_sweep_of_a_rotor_case_file(tmp_path, hover):
    """`rotorlab sweep --case FILE --out DIR` of a rotor case: every point computed (no
    failure), the first point's rows the Python door's exponents (``upper()``: one of each
    conjugate pair, as tables list them)."""
    import csv

    path = tmp_path / "rotor-sweep.toml"
    path.write_text(
        TOML.replace(
            'name = "pitt-peters"\n', 'name = "pitt-peters"\n\n[sweep]\nkind = "stability"\n'
        )
        + "mu = {start = 0.0, stop = 0.1, step = 0.1}\n"
    )
    out = _run("sweep", "--case", str(path), "--out", str(tmp_path / "sw"), "--workers", "1")
    assert out.returncode == 0, out.stderr
    with open(tmp_path / "sw" / "results.csv") as f:
        rows = [r for r in csv.DictReader(f) if float(r["mu"]) == 0.0]
    assert all(r["error"] == "" for r in rows)
    got = sorted((r["mode"], float(r["real"]), float(r["imag"])) for r in rows)
    want = sorted((e.mode, e.real, e.imag) for e in hover[0].stability[0].upper())
    assert len(got) == len(want)
    _same(got, want)


def test_a_rotor_speed_sweep_from_the_command_line():
    """`rotorlab stability --body hub-springs --rotor-speed 0.9,1.0 --k 0 --json`: the rows
    of the Python door's RotorAnalysis.sweep("rotor_speed", ...) (the ground-resonance
    picture); a speed <= 0 is a named error."""
    sw = RotorAnalysis(get_case("soft-inplane"), body="hub-springs", k=(0,)).sweep(
        "rotor_speed", [0.9, 1.0]
    )
    want = sorted((r["rotor_speed"], r["mode"], r["real"], r["imag"]) for r in sw.rows())
    out = _run(
        "stability", "--body", "hub-springs", "--rotor-speed", "0.9,1.0", "--k", "0", "--json"
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert data["parameter"] == "rotor_speed" and not data["failures"]
    got = sorted((r["rotor_speed"], r["mode"], r["real"], r["imag"]) for r in data["rows"])
    assert [g[:2] for g in got] == [w[:2] for w in want]
    np.testing.assert_allclose([g[2:] for g in got], [w[2:] for w in want], rtol=0, atol=1e-12)
    bad = _run("stability", "--rotor-speed", "0,1", "--k", "0")
    assert bad.returncode != 0 and "--rotor-speed" in bad.stderr
