"""The sweep's table without pandas (issue 15): ``results.csv`` and the sidecar's crossings
written from the rows are the text pandas wrote, and a sweep's process never imports
pandas unless a DataFrame is asked for.

The independent reference is pandas itself: for random records of every kind (failed
points, text with commas, quotes and line ends, integer, float and mixed parameters, NaN
values) the text of :func:`rotorlab.results._table_text` is
``assemble(...).to_csv(index=False)``, and the crossings are those the table's pandas
``groupby`` finds (the implementation before issue 15, kept here as the reference)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotorlab import results
from rotorlab._folder import ROWS
from rotorlab._tabletext import json_number
from rotorlab.analysis.boundary import sign_changes

_TEXT = st.text(alphabet=st.sampled_from(list("ab ,\"\n\r;'x1é")), min_size=1, max_size=8)
_FLOAT = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [0.0, -0.0, 0.05, 1e-5, 1e16, 9999999999999998.0, 1e-15, 2.5e-16, 0.1 + 0.2]
)
_CELL = {
    "number": _FLOAT | st.integers(-5, 5),
    "integer": st.integers(-3, 40),
    "bool": st.booleans(),
    "text": _TEXT,
}
_PARAMETER = {
    "float": st.floats(-1.0, 1.0, allow_nan=False) | st.sampled_from([0.0, 0.05, 1e-7]),
    "int": st.integers(-3, 3),
    "mixed": st.integers(0, 2) | st.sampled_from([0.5, 1.5, 2.0]),
    "nan": st.just(math.nan) | st.floats(0.0, 1.0),
}


def _row(kind: str) -> st.SearchStrategy:
    cols = {c: _CELL[t] for c, (t, _) in ROWS[kind].items()}
    if kind == "stability":  # a real part decides `unstable`: no NaN there
        # (tiny real parts included: 1e-200 * 1e-200 underflowed to 0.0 in sign_changes,
        # which took it for a zero crossing, fixed by comparing signs)
        cols["real"] = st.floats(-1.0, 1.0) | st.sampled_from([0.0, -0.0, 1e-200, -1e-200])
        cols["mode"] = st.sampled_from(["flap 1", "lag 1", 'lag "2", x'])
        cols["k"] = st.integers(0, 2)
    return st.fixed_dictionaries(cols)


@st.composite
def _records(draw: st.DrawFn) -> tuple[str, list[str], list[dict]]:
    kind = draw(st.sampled_from(list(ROWS)))
    names = draw(st.lists(st.sampled_from(["mu", "C_W", "n_blades", "lock, number"]),
                          min_size=1, max_size=2, unique=True))  # fmt: skip
    styles = {p: draw(st.sampled_from(list(_PARAMETER))) for p in names}
    records = []
    for index in range(draw(st.integers(0, 6))):
        values = {p: draw(_PARAMETER[styles[p]]) for p in names}
        if draw(st.integers(0, 4)) == 0:
            error = draw(st.sampled_from(["", None]) | _TEXT)
            records.append({"index": index, "status": "failed", "values": values,
                            "error": error})  # fmt: skip
        else:
            rows = draw(st.lists(_row(kind), min_size=1, max_size=4))
            records.append({"index": index, "status": "ok", "values": values, "rows": rows})
    return kind, names, records


def _reference_crossings(table: pd.DataFrame, parameters: list[str]) -> pd.DataFrame:
    """The crossings as rotorlab found them with pandas before issue 15."""
    cols = ["mode", "k", *parameters[1:], "low", "high", "direction", "estimate"]
    x, keys, out = parameters[0], ["mode", "k", *parameters[1:]], []
    ok = table[table["error"].isna()]
    for key, rows in ok.groupby(keys, sort=True, dropna=False):
        rows = rows.sort_values(x, kind="stable")
        for lo, hi, zlo, zhi, d in sign_changes(
            rows[x].to_numpy(float), rows["real"].to_numpy(float)
        ):
            est = lo if zlo == 0.0 else (hi if zhi == 0.0 else lo - zlo * (hi - lo) / (zhi - zlo))
            out.append({**dict(zip(keys, key, strict=True)), "low": lo, "high": hi,
                        "direction": d, "estimate": float(est)})  # fmt: skip
    frame = pd.DataFrame(out, columns=cols)
    if not frame.empty:
        frame["k"] = pd.array(frame["k"], dtype="Int64")
    return frame


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_records())
def test_the_table_text_is_pandas_to_csv(drawn):
    kind, parameters, records = drawn
    res = results.Results(kind=kind, parameters=parameters, records=records, provenance={})
    text = results._table_text(res)  # from the rows: no DataFrame yet
    assert res._table is None
    table = results.assemble(records, kind, parameters)
    assert text == table.to_csv(index=False)
    pd.testing.assert_frame_equal(res.table, table)
    if kind == "stability":
        reference = _reference_crossings(table, parameters)
        pd.testing.assert_frame_equal(res.crossings, reference)
        pd.testing.assert_frame_equal(results.crossings(table, kind, parameters), reference)
        expected = json.loads(reference.to_json(orient="records")) if len(reference) else []
        assert results._crossings_json(res) == expected


@settings(max_examples=2000, deadline=None)
@given(
    st.floats(allow_nan=True, allow_infinity=True) | st.floats(-1.0, 1.0) | st.floats(-1e-9, 1e-9)
)
def test_a_crossing_number_is_what_pandas_json_wrote(v):
    expected = json.loads(pd.DataFrame({"x": [v]}).to_json(orient="records"))[0]["x"]
    got = json_number(v)
    assert got == expected or (got is None and expected is None)
    assert str(got) == str(expected)  # -0.0 too


def test_a_loaded_table_gives_the_same_rows_and_text(tmp_path):
    """A folder loaded back: its rows (from the DataFrame) give the crossings and the
    summary as the sweep's own (from the records) did, and saving it writes the same
    files."""
    from rotorlab.runner import run_sweep

    res = run_sweep("soft-inplane", {"mu": [0.0, 0.1, 0.2]}, out=tmp_path / "a", workers=1,
                    progress=False)  # fmt: skip
    back = results.load(tmp_path / "a")
    assert back.crossing_rows == res.crossing_rows
    assert results._crossings_json(back) == results._crossings_json(res)
    assert results._table_text(back) == (tmp_path / "a" / "results.csv").read_text()
    assert [results.failed(r) for r in back.rows] == [results.failed(r) for r in res.rows]


_PROBE = """
import sys
from rotorlab.runner import run_sweep
res = run_sweep("soft-inplane", {{"mu": [0.0, 0.1, 0.2]}}, out=sys.argv[1], workers={w},
                progress=False)
assert len(res.records) == 3
print("pandas" in sys.modules)
res.table
print("pandas" in sys.modules)
"""


@pytest.mark.parametrize("workers", [1, 2])
def test_run_sweep_with_a_folder_imports_no_pandas(tmp_path, workers):
    code = textwrap.dedent(_PROBE.format(w=workers))
    out = subprocess.run([sys.executable, "-c", code, str(tmp_path)], capture_output=True,
                         text=True, check=True).stdout.split()  # fmt: skip
    assert out == ["False", "True"]  # until the DataFrame is asked for
    assert (tmp_path / "results.csv").is_file()


def test_the_sweep_command_imports_no_pandas(tmp_path):
    code = (
        "import sys\n"
        "from rotorlab.cli.main import main\n"
        "try:\n"
        f"    main(['sweep', '--mu', '0:0.2:0.1', '--no-plot', '--no-progress', '--workers', '1',"
        f" '--out', {str(tmp_path)!r}])\n"
        "except SystemExit:\n"
        "    pass\n"
        "print('pandas' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout  # fmt: skip
    assert out.splitlines()[-1] == "False"
    assert "least damped mode per point" in out


def test_the_summary_lines_are_the_tables(tmp_path):
    """The command's summary from the rows is the one the DataFrame gave (the same sort,
    grouping and formatting), on a sweep with crossings."""
    from rotorlab.cli import sweep as cli_sweep
    from rotorlab.runner import run_sweep

    res = run_sweep("soft-inplane", {"mu": "0:0.4:0.1"}, out=tmp_path, workers=1,
                    progress=False)  # fmt: skip
    ok = res.ok
    kmax = int(ok["k"].max())
    top = ok[ok["k"] == kmax].sort_values("real", ascending=False, kind="stable")
    top = top.groupby(res.parameters, sort=True).head(1).sort_values(res.parameters)
    expected = [f"{r['mu']:10.4g} {r['mode']:<10} {r['real']:+11.6f} {r['imag']:9.5f}"
                for _, r in top.iterrows()]  # fmt: skip
    lines = cli_sweep._summary(res)
    assert lines[2 : 2 + len(expected)] == expected
    crossing = [ln for ln in lines if "becomes" in ln]
    assert len(crossing) == len(res.crossings) > 0
    unstable = {(m, int(k)) for (m, k), g in ok.groupby(["mode", "k"]) if g["unstable"].all()}
    assert sum("every point" in ln for ln in lines) == len(
        unstable - {(c["mode"], int(c["k"])) for _, c in res.crossings.iterrows()}
    )
    assert np.isfinite([c["estimate"] for c in res.crossing_rows]).all()


@pytest.mark.parametrize("kind", ["bogus", 3, float("nan")])
def test_an_unknown_table_kind_is_a_named_error(kind):
    """A table kind outside ``results.COLUMNS`` is refused by name (it was a KeyError of
    the column table, or, for a given table, accepted)."""
    from rotorlab.errors import InputError

    with pytest.raises(InputError, match="kind: got"):
        results.table_rows([], kind, ["mu"])
    with pytest.raises(InputError, match="expected one of 'stability'"):
        results.Results(kind=kind, parameters=["mu"], provenance={})
