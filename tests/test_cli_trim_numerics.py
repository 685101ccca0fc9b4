"""The trim's numerical settings through every door (issue 13): each flag of the command
line's ``trim solver`` step (``rotorlab.cli._flags``, shared by every sub-command that runs
the trim) is the case file's ``[trim]`` key and the :class:`~rotorlab.trim.TrimSettings`
field of the same name.

The doors must agree exactly -- the trim bit for bit, the Floquet exponents bit for bit --
and each setting must change the answer (so that a flag that is read but dropped fails).
Nothing is compared with rotorlab's own earlier output.
"""

from __future__ import annotations

import contextlib
import io
import json

import attrs
import pytest

from rotorlab import cases
from rotorlab.analysis import Analysis, AnalysisSettings
from rotorlab.cli.main import main
from rotorlab.trim import TrimSettings, solve_trim

MU = 0.3

#: flag, its text, TrimSettings field = case-file key, value, aerodynamics (None: the
#: case's); the stations matter only to an aerodynamics with states
NUMERICS = [
    ("--trim-n-psi", "12", "n_psi", 12, None),
    ("--trim-span-points", "5,10,4", "span_points", (5, 10, 4), None),
    ("--trim-harmonics", "4", "n_harmonics", 4, None),
    ("--trim-aero-stations", "5", "aero_stations", 5, "unsteady"),
]


def _cli(argv: list[str]) -> dict:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv)
    assert status == 0, err.getvalue()
    return json.loads(out.getvalue())


def _case_file(tmp_path, key: str, value, aero: str | None = None) -> str:
    """The shipped soft in-plane case with ``[trim] key = value`` (and the aerodynamics
    ``aero``), as a file."""
    value = list(value) if isinstance(value, tuple) else value
    changes = {f"trim.{key}": value, **({"aerodynamics.model": aero} if aero else {})}
    text = cases.load("soft-inplane").with_values(changes).to_toml()
    assert f"{key} = " in text
    path = tmp_path / "case.toml"
    path.write_text(text)
    return str(path)


def _jsonable(d: dict) -> dict:
    return json.loads(json.dumps(d))


@pytest.mark.parametrize(("flag", "text", "field", "value", "aero"), NUMERICS)
def test_trim_flag_is_the_case_file_key_and_the_settings_field(
    tmp_path, flag, text, field, value, aero
):
    case = cases.get_case("soft-inplane").with_overrides(mu=MU)
    if aero:
        case = case.with_parts(aerodynamics=aero)
    settings = attrs.evolve(TrimSettings(), **{field: value})
    assert getattr(settings, field) == value
    python = _jsonable(solve_trim(case, settings).to_dict())
    aero_flag = ["--aero", aero] if aero else []
    by_flag = _cli(["trim", "--mu", str(MU), *aero_flag, flag, text, "--json"])
    path = _case_file(tmp_path, field, value, aero)
    by_file = _cli(["trim", "--case", path, "--mu", str(MU), "--json"])
    for d in (python, by_flag, by_file):
        d.pop("case", None)  # the case's name: the file's own
    assert by_flag == python
    assert by_file == python
    default = _jsonable(solve_trim(case, TrimSettings()).to_dict())
    default.pop("case", None)
    assert default != python  # the setting changes the trim


@pytest.mark.parametrize(("flag", "text", "field", "value", "aero"), NUMERICS[:2])
def test_trim_flag_gives_the_exponents_of_the_settings_field(
    tmp_path, flag, text, field, value, aero
):
    case = cases.get_case("soft-inplane")
    base = AnalysisSettings.build(k=(0,))
    settings = attrs.evolve(base, trim=attrs.evolve(base.trim, **{field: value}))
    assert getattr(settings.trim, field) == value
    stability = Analysis.from_settings(case, settings).run(mu=MU).stability
    python = [(e.mode, e.real, e.imag) for e in stability[0].exponents]
    path = _case_file(tmp_path, field, value)
    for argv in (
        ["stability", "--mu", str(MU), "--k", "0", flag, text, "--json"],
        ["stability", "--case", path, "--mu", str(MU), "--k", "0", "--json"],
    ):
        got = [(e["mode"], e["real"], e["imag"]) for e in _cli(argv)["exponents"]]
        assert got == python, argv
    default = Analysis.from_settings(case, base).run(mu=MU).stability[0].exponents
    assert [(e.mode, e.real, e.imag) for e in default] != python


@pytest.mark.parametrize(
    ("flag", "text", "shown"),
    [("--trim-n-psi", "2", "got 2;"), ("--trim-span-points", "5,0,4", "got 0;")],
)
def test_an_out_of_range_trim_flag_names_the_key_and_shows_the_integer(flag, text, shown):
    """A bad integer is refused by name and shown as the user typed it (2, not 2.0), with
    the range the key admits ([trim] n_psi: 3 ... 4096 in TrimSettings)."""
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        status = main(["trim", "--mu", str(MU), flag, text])
    assert status != 0
    message = err.getvalue()
    assert shown in message, message
    assert "expected" in message and "integer" in message and "in [" in message, message
    assert ".0;" not in message, message


@pytest.mark.parametrize(("text", "shown"), [("2.5", "as an integer"), ("1,2", "as an integer")])
def test_a_trim_flag_that_is_not_an_integer_is_refused_as_such(text, shown):
    """--trim-n-psi takes an integer: 2.5 (a number) and 1,2 (a list) are refused by the
    flag's name, saying that an integer was expected."""
    err = io.StringIO()
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(err):
        status = main(["trim", "--mu", str(MU), "--trim-n-psi", text])
    assert status != 0
    message = err.getvalue()
    assert "--trim-n-psi" in message and shown in message and repr(text) in message, message
