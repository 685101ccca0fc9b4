"""The sweep machinery (rotorlab.runner, rotorlab.results).

Two kinds of checks, kept apart:

* Physics, against an independent source: the k = 0 exponents of a sweep point at mu = 0.3
  equal the independent linear reference (tests/reference/cflt_linear_values.json, its own
  sympy derivation and DOP853 integration), and a lag_frequency sweep puts the first lag
  frequency on each target.
* Machinery: serial, parallel (local processes) and resumed runs give identical tables,
  and the same numbers as ``Analysis.run`` called in this process.  That comparison is NOT
  independent of the sweep's physics (both run the same Analysis); it checks that the work
  items, the worker processes, the per-point files and the table assembly lose and change
  nothing.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from rotorlab import cases, results
from rotorlab.cases import get_case
from rotorlab.errors import InputError
from rotorlab.runner import read_points, run_sweep

REF = json.loads((Path(__file__).parents[1] / "reference" / "cflt_linear_values.json").read_text())
MUS = [0.0, 0.3]


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    return run_sweep("soft-inplane", {"mu": MUS}, out=out, workers=1, progress=False)


def test_table_contract(serial):
    """One row per mu, k and mode with the issue's columns, and the sidecar's provenance."""
    t = serial.table
    assert list(t.columns) == [
        "mu", "k", "mode", "real", "imag", "damping_ratio", "unstable", "error"
    ]  # fmt: skip
    assert len(t) == len(MUS) * 3 * 6
    assert set(t["k"]) == {0, 1, 2}
    assert t["error"].isna().all()  # NaN, not "", where a point has no error
    assert (t["unstable"] == (t["real"] > 0)).all()
    side = json.loads((serial.directory / "results.json").read_text())
    prov = side["provenance"]
    assert prov["rotorlab"] == "0.1.0"
    assert "[blade]" in prov["case"]["toml"]
    assert prov["settings"]["solver"]["name"] == "magnus4"  # the shipped case's (default)
    assert "transition-matrix" in prov["plugins"]["rotorlab.periodic_solvers"]
    assert {"python", "numpy", "scipy"} <= set(prov["versions"])
    assert "git" in prov and prov["runs"][-1]["computed"] == len(MUS)


def test_k0_exponents_against_the_independent_reference(serial):
    """Independent source: the sweep's k = 0 exponents at mu = 0.3 (soft in-plane,
    propulsive, 2-2-2) equal the linear reference's to the transition matrix's accuracy
    (252 steps, second order: ~1e-4 on the 8.8/rev torsion mode; tolerance 5e-4 as in
    tests/test_cli_stability.py)."""
    ref = next(
        s for s in REF["sets"]
        if s["case"] == "soft-inplane" and s["inputs"]["mu"] == 0.3 and s["modes"] == [2, 2, 2]
    )  # fmt: skip
    rows = serial.table.query("mu == 0.3 and k == 0")
    assert len(rows) == 6
    for _, e in rows.iterrows():
        cands = [r for r in ref["exponents"] if r["mode"] == e["mode"]]
        best = min(abs(complex(r["real"], r["imag_resolved"]) - complex(e["real"], e["imag"]))
                   for r in cands)  # fmt: skip
        assert best < 5e-4, (e["mode"], best)


def test_parallel_and_in_process_runs_are_identical(serial, tmp_path):
    """Machinery check (not independent physics): two worker processes give the serial
    table bit for bit, and the serial table equals Analysis.run called here."""
    par = run_sweep("soft-inplane", {"mu": MUS}, out=tmp_path, workers=2, progress=False)
    pd.testing.assert_frame_equal(par.table, serial.table)
    assert len({r["pid"] for r in par.records}) == 2
    analysis = cases.load("soft-inplane").analysis()
    for mu in MUS:
        res = analysis.run(mu=mu)
        for k in (0, 1, 2):
            for e in res.stability[k].upper():
                row = serial.table.query(f"mu == {mu} and k == {k} and mode == '{e.mode}'")
                assert row["real"].item() == e.real and row["imag"].item() == e.imag


def test_results_load_round_trip(serial):
    back = results.load(serial.directory)
    pd.testing.assert_frame_equal(back.table, serial.table)
    assert back.kind == "stability" and back.parameters == ["mu"]
    assert back.provenance == json.loads(json.dumps(serial.provenance, default=str))
    assert [r["index"] for r in back.records] == [0, 1]


def test_resume_keeps_finished_points(serial, tmp_path):
    """Delete one point file of a finished sweep: --resume recomputes that point only
    (the other file is untouched) and the table is the same."""
    import shutil

    out = tmp_path / "sweep"
    shutil.copytree(serial.directory, out)
    kept = (out / "points" / "00000.json").read_bytes()
    (out / "points" / "00001.json").unlink()
    with pytest.raises(InputError, match="--resume"):
        run_sweep("soft-inplane", {"mu": MUS}, out=out, workers=1, progress=False)
    res = run_sweep("soft-inplane", {"mu": MUS}, out=out, workers=1, resume=True, progress=False)
    assert (out / "points" / "00000.json").read_bytes() == kept
    pd.testing.assert_frame_equal(res.table, serial.table)
    assert res.provenance["runs"][-1]["computed"] == 1
    assert res.provenance["runs"][-1]["skipped"] == 1
    with pytest.raises(InputError, match="another case or grid"):
        run_sweep("soft-inplane", {"mu": [0.0, 0.2]}, out=out, resume=True, progress=False)


def test_failed_point_is_recorded_and_the_sweep_goes_on(tmp_path):
    """C_W = 0.5 needs theta_0 of ~430 deg: the trim leaves its range of validity
    (TrimError); that point is a row with its error, the other point is computed."""
    res = run_sweep("soft-inplane", {"C_W": [0.005, 0.5]}, kind="trim", out=tmp_path,
                    workers=1, progress=False)  # fmt: skip
    t = res.table
    assert len(t) == 2
    assert pd.isna(t.loc[0, "error"]) and t.loc[0, "converged"]
    assert t.loc[1, "error"].startswith("TrimError")
    assert len(res.failures) == 1
    assert json.loads((tmp_path / "results.json").read_text())["failed"][0]["values"] == {
        "C_W": 0.5
    }
    assert results.load(tmp_path).failures["C_W"].tolist() == [0.5]


def test_lag_frequency_sweep_puts_the_lag_mode_on_target(tmp_path):
    """The named parameter lag_frequency rebuilds the blade from target frequencies:
    the modes sweep reports lag 1 on each target, flap 1 unchanged (independent: the
    targets themselves)."""
    targets = [0.6, 0.7, 0.8]
    res = run_sweep("soft-inplane", {"lag_frequency": targets}, kind="modes", workers=1,
                    progress=False)  # fmt: skip
    t = res.table
    assert t.query("mode == 'lag 1'")["frequency"].tolist() == pytest.approx(targets, abs=1e-10)
    assert t.query("mode == 'flap 1'")["frequency"].tolist() == pytest.approx(
        [1.125] * 3, abs=1e-10
    )


def test_grid_of_two_parameters_and_response_kind():
    """Two parameters make a grid (last fastest); the response kind tabulates harmonics."""
    res = run_sweep("soft-inplane", {"mu": [0.2], "damping_lag": [0.0, 0.01]}, kind="response",
                    workers=1, progress=False)  # fmt: skip
    t = res.table
    assert [r["values"] for r in res.records] == [
        {"mu": 0.2, "damping_lag": 0.0},
        {"mu": 0.2, "damping_lag": 0.01},
    ]
    assert list(t.columns) == ["mu", "damping_lag", "state", "harmonic", "cos", "sin", "error"]
    assert len(t) == 2 * 12 * 7


def test_bad_sweeps_are_refused_before_any_work(tmp_path):
    with pytest.raises(InputError, match="did you mean 'lag_frequency'"):
        run_sweep("soft-inplane", {"lag_freqency": [0.7]}, progress=False)
    with pytest.raises(InputError, match=r"sweep.mu\[0\]"):
        run_sweep("soft-inplane", {"mu": [1.5]}, progress=False)
    with pytest.raises(InputError, match="more than the cap"):
        run_sweep("soft-inplane", {"mu": "0:1:0.001"}, max_points=201, progress=False)
    with pytest.raises(InputError, match="nothing to sweep"):
        run_sweep(cases.loads('base = "soft-inplane"\n[sweep]\nkind = "trim"').data | {
            "sweep": {"kind": "trim"}}, progress=False)  # fmt: skip
    assert read_points(tmp_path) == {}


def test_resume_from_the_folder_keeps_the_grid_order(tmp_path):
    """A grid given as a range and a list, resumed from DIR/case.toml (what ``rotorlab
    sweep --out DIR --resume`` does): the written case keeps the parameter order, so
    each finished point keeps its place in the grid."""
    params = {"mu": {"start": 0.0, "stop": 0.1, "step": 0.1}, "lag_frequency": [0.65, 0.73]}
    first = run_sweep("soft-inplane", params, kind="modes", out=tmp_path, workers=1,
                      progress=False)  # fmt: skip
    assert first.parameters == ["mu", "lag_frequency"]
    (tmp_path / "points" / "00002.json").unlink()
    again = run_sweep(tmp_path / "case.toml", None, out=tmp_path, workers=1, resume=True,
                      progress=False)  # fmt: skip
    assert again.parameters == ["mu", "lag_frequency"]
    pd.testing.assert_frame_equal(again.table, first.table)
    assert again.provenance["runs"][-1]["computed"] == 1


def _synthetic(index, values, labels, vectors, k="2", status="ok"):
    import numpy as np

    V = np.asarray(vectors, dtype=complex)
    return {
        "index": index,
        "values": values,
        "status": status,
        "rows": [{"k": int(k), "mode": lab, "real": -0.1, "imag": 1.0} for lab in labels]
        if status == "ok"
        else [],
        "modal_vectors": {k: {"labels": labels, "re": V.real.tolist(), "im": V.imag.tolist()}}
        if status == "ok"
        else {},
    }


def test_tracking_follows_the_eigenvectors_along_the_first_parameter():
    """Machinery, on made-up records: where two points' own labels swap but their
    eigenvectors do not, the table keeps each eigenvector's first label; tracking runs along
    the first parameter for each value of the second, and a failed point restarts it."""
    from rotorlab.runner.tracking import track_records

    e1, e2 = [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]
    grid = []
    for i, (mu, lf) in enumerate([(0.0, 0.6), (0.0, 0.7), (0.1, 0.6), (0.1, 0.7)]):
        swapped = mu == 0.1 and lf == 0.6  # only this point's own labels are swapped
        labels = ["lag 2", "lag 1"] if swapped else ["lag 1", "lag 2"]
        grid.append(_synthetic(i, {"mu": mu, "lag_frequency": lf}, labels, [e1, e2]))
    changes = track_records(grid, ["mu", "lag_frequency"])
    assert sorted((c["index"], c["own"], c["tracked"]) for c in changes) == [
        (2, "lag 1", "lag 2"),
        (2, "lag 2", "lag 1"),
    ]
    assert [r["mode"] for r in grid[2]["rows"]] == ["lag 1", "lag 2"]
    # a failed point between the two restarts the chain: the third keeps its own labels
    line = [
        _synthetic(0, {"mu": 0.0}, ["lag 1", "lag 2"], [e1, e2]),
        _synthetic(1, {"mu": 0.1}, [], [], status="failed"),
        _synthetic(2, {"mu": 0.2}, ["lag 2", "lag 1"], [e1, e2]),
    ]
    assert track_records(line, ["mu"]) == []


def test_tracked_table_equals_the_analysis_sweep(tmp_path):
    """Machinery: the runner's tracked labels (from the vectors stored in the point files,
    each point computed in its own work item) equal those of Analysis.sweep, which tracks
    the in-memory results; the point files keep their own labels."""
    from rotorlab.analysis import Analysis

    mus = [0.0, 0.15, 0.3]
    res = run_sweep("soft-inplane", {"mu": mus}, out=tmp_path / "t", workers=1, progress=False)
    sw = Analysis(get_case("soft-inplane"), k=(0, 1, 2)).sweep("mu", mus)
    want = sorted(
        (mu, k, e.mode, round(e.real, 9))
        for mu, r in zip(mus, sw.results, strict=True)
        for k in r.stability
        for e in r.stability[k].upper()
    )
    got = sorted(
        (row.mu, int(row.k), row.mode, round(row.real, 9)) for row in res.table.itertuples()
    )
    assert got == want
    side = json.loads((tmp_path / "t" / "results.json").read_text())
    assert side["provenance"]["mode_tracking"]["method"].startswith("MAC")
    assert all("modal_vectors" in p for p in read_points(tmp_path / "t").values())
