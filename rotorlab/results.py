"""Results of sweeps as tidy tables: ``results.csv`` with a JSON sidecar of provenance.

A sweep folder (``rotorlab sweep --out DIR``, :func:`rotorlab.runner.run_sweep`)
holds

============================  ============================================================
``results.csv``               the tidy table: one row per point and (per kind) k and mode,
                              state and harmonic, or mode; failed points one row each with
                              their ``error``
``results.json``              the sidecar: kind, swept parameters, columns and units,
                              failures and the provenance (rotorlab version, the case file
                              that ran, solver and settings, plugin versions, git
                              revision when rotorlab runs from a git checkout, runs)
``case.toml``                 the effective case file (what ran; ``--case`` takes it)
``sweep.json``, ``points/``   the plan and one JSON file per finished point (resume)
============================  ============================================================

>>> from rotorlab import results
>>> res = results.load("results")  # doctest: +SKIP
>>> res.table.query("k == 2 and mode == 'lag 1'")[["mu", "real"]]  # doctest: +SKIP
"""

from __future__ import annotations

import email.parser
import json
import os
import platform
import subprocess
import sys
from collections import Counter
from importlib.metadata import PackageNotFoundError, distribution, entry_points
from pathlib import Path
from typing import Any

import attrs
import numpy as np

import rotorlab
from rotorlab._folder import ROWS, SIDE_FILES, os_failure, read_points, write_atomic
from rotorlab._tabletext import column_kind, csv_text, json_number, missing
from rotorlab.cases import dumps, loads, settings_to_dict
from rotorlab.errors import InputError, SweepDataError
from rotorlab.registry import registries

__all__ = [
    "COLUMNS",
    "SIDE_FILES",
    "Results",
    "assemble",
    "crossing_rows",
    "failed",
    "load",
    "provenance",
    "save",
    "table_rows",
]

#: columns of the table that the point files do not hold: kind -> column -> (type, meaning)
_TABLE_ONLY: dict[str, dict[str, tuple[str, str]]] = {
    "stability": {"unstable": ("bool", "real > 0: the mode grows (see the sidecar's crossings)")},
}
#: every column of each kind after the swept parameters -> (type, meaning); the types of
#: the point files' columns are their schema, :data:`rotorlab._folder.ROWS`
_TYPES: dict[str, dict[str, tuple[str, str]]] = {
    kind: {**cols, **_TABLE_ONLY.get(kind, {})} for kind, cols in ROWS.items()
}
#: columns of each kind after the swept parameters -> unit / meaning
COLUMNS: dict[str, dict[str, str]] = {
    kind: {col: meaning for col, (_, meaning) in cols.items()} for kind, cols in _TYPES.items()
}
_ERROR = {"error": "ErrorName: message of a failed point (empty, read as NaN, when it succeeded)"}
#: the column types :func:`rotorlab._tabletext.csv_text` writes as :func:`_types` makes them
_CSV_TYPES: dict[str, dict[str, str]] = {
    kind: {
        **{c: t for c, (t, _) in cols.items() if t in ("integer", "bool", "text")},
        "error": "error",
    }
    for kind, cols in _TYPES.items()
}


def _known_kind(kind: Any) -> None:
    """Refuse a table kind that is not one of :data:`COLUMNS`."""
    if not isinstance(kind, str) or kind not in COLUMNS:
        raise InputError(
            f"kind: got {kind!r}; expected one of {', '.join(map(repr, COLUMNS))}",
            parameter="kind",
        )


def _pandas() -> Any:
    """The pandas module, imported on first use."""
    import pandas  # start-up: pandas (~0.35 s) only where a table is built or read

    return pandas


@attrs.frozen(kw_only=True, eq=False)
class Results:
    """A sweep's tidy table and its provenance.

    Attributes
    ----------
    kind : str
        ``"stability"``, ``"response"``, ``"trim"`` or ``"modes"``.
    parameters : list of str
        The swept parameters (the first columns of the table).
    table : pandas.DataFrame
        The tidy table (columns: the parameters, those of :data:`COLUMNS` for the kind,
        ``error``): given (``table=``, as :func:`load` does), else built from the records
        on first use (:func:`assemble`; pandas is imported then, not before: a sweep
        writes its folder and prints its summary from :attr:`rows`).
    provenance : dict
        See :func:`provenance`.
    records : list of dict
        The per-point records (:func:`rotorlab.runner.compute_point`; empty when
        loaded from a folder without its ``points/``).
    directory : Path or None
        The folder it was saved to or loaded from.
    """

    kind: str = attrs.field(validator=lambda _results, _field, kind: _known_kind(kind))
    parameters: list[str]
    provenance: dict[str, Any]
    records: list[dict[str, Any]] = attrs.field(factory=list)
    directory: Path | None = None
    _table: Any = None
    _rows: list[dict[str, Any]] | None = attrs.field(default=None, init=False, repr=False)

    @property
    def table(self) -> Any:
        """The tidy table as a pandas DataFrame (see the class; built once, on first use)."""
        if self._table is None:
            object.__setattr__(self, "_table", _frame(self.rows, self.kind, self.parameters))
        return self._table

    @property
    def has_table(self) -> bool:
        """Whether :attr:`table` exists (given, or built by a use): else reading it
        imports pandas and builds it from the records."""
        return self._table is not None

    @property
    def rows(self) -> list[dict[str, Any]]:
        """The rows of :attr:`table` without pandas: one dict per row, column -> value (a
        missing value is absent, None or NaN), from the records (:func:`table_rows`), or
        from the table when one was given."""
        if self._rows is None:
            rows = (
                table_rows(self.records, self.kind, self.parameters)
                if self._table is None
                else self._table.to_dict("records")
            )
            object.__setattr__(self, "_rows", rows)
        return self._rows

    @property
    def failures(self) -> Any:
        """The rows of the failed points (parameters and ``error``)."""
        t = self.table
        return t[t["error"].notna()][[*self.parameters, "error"]]

    @property
    def ok(self) -> Any:
        """The rows of the points that succeeded (``error`` is NaN)."""
        t = self.table
        return t[t["error"].isna()]

    @property
    def crossings(self) -> Any:
        """Where a mode's real part changes sign between neighbouring values of the first
        swept parameter (a stability table; for every value of the others and every k):
        one row per crossing with ``mode``, ``k``, the other parameters' values, the
        bracket ``low``, ``high``, ``direction`` (``"destabilising"`` when zeta goes from
        < 0 to > 0 as the parameter grows) and ``estimate``, the zero of the straight line
        between the two tabulated points.  :meth:`refine_crossings` finds the roots with
        the analysis itself (:func:`rotorlab.analysis.stability_boundary`)."""
        return _crossing_frame(self.crossing_rows, self.parameters)

    @property
    def crossing_rows(self) -> list[dict[str, Any]]:
        """The rows of :attr:`crossings` without pandas (:func:`crossing_rows`)."""
        return crossing_rows(self.rows, self.kind, self.parameters)

    def refine_crossings(self, xtol: float = 1e-5) -> Any:
        """:attr:`crossings` with each root found by Brent's method on the analysis of the
        case that ran (:func:`rotorlab.analysis.stability_boundary` on the bracket, the
        tabulated real parts reused): a column ``value``, the parameter where zeta = 0 to
        ``xtol``, and ``evaluations``, the analysis points computed."""
        return _refine(self, xtol)

    def plot(self, kind: str | None = None, **kwargs: Any) -> Any:
        """The figure of this table (see :func:`rotorlab.plotting.tables.plot_results`)."""
        from rotorlab.plotting.tables import plot_results  # start-up: matplotlib

        return plot_results(self, kind=kind, **kwargs)


def _columns(kind: str, parameters: list[str]) -> list[str]:
    """The table's columns: the swept parameters, those of the kind, ``error``."""
    return [*parameters, *COLUMNS[kind], "error"]


def table_rows(
    records: list[dict[str, Any]], kind: str, parameters: list[str]
) -> list[dict[str, Any]]:
    """The tidy rows of point records (in the order given), without pandas: each record's
    rows with its parameter values in front and ``error`` None; a failed point one row of
    its parameter values and its ``error``.  A stability row also says whether its real
    part is positive (``unstable``)."""
    _known_kind(kind)
    rows = []
    for rec in records:
        values = {p: rec["values"].get(p) for p in parameters}
        if rec["status"] != "ok":
            rows.append({**values, "error": rec.get("error") or "failed"})
            continue
        for r in rec["rows"]:
            row = {**values, **r, "error": None}
            if kind == "stability":
                row["unstable"] = bool(r["real"] > 0.0)
            rows.append(row)
    return rows


def assemble(records: list[dict[str, Any]], kind: str, parameters: list[str]) -> Any:
    """The tidy table (a DataFrame) of point records, in the order given: the rows of
    :func:`table_rows` (a failed point is one row with its ``error``, NaN on the rows of
    the points that succeeded) in the types of :func:`_types`."""
    return _frame(table_rows(records, kind, parameters), kind, parameters)


def _frame(rows: list[dict[str, Any]], kind: str, parameters: list[str]) -> Any:
    pd = _pandas()
    return _types(pd.DataFrame(rows, columns=_columns(kind, parameters)), kind)


def _types(table: Any, kind: str) -> Any:
    """The table's columns in their types: integers as ``Int64``, ``unstable`` and
    ``converged`` as ``boolean`` (both nullable: a failed point's row has none), text as
    ``object`` with "" on a failed row, ``error`` as ``object``, NaN when there is none
    (:mod:`rotorlab._tabletext` writes the same text without pandas)."""
    pd = _pandas()
    err = table["error"].astype(object)
    table["error"] = err.where(err.notna() & (err.astype(str) != ""), np.nan)
    for col, (typ, _) in _TYPES[kind].items():
        if col not in table.columns:
            continue
        if typ == "integer":
            table[col] = pd.array(table[col], dtype="Int64")
        elif typ == "bool":
            table[col] = pd.array(table[col], dtype="boolean")
        elif typ == "text":
            table[col] = table[col].astype(object).where(table[col].notna(), "")
    return table


def failed(row: dict[str, Any]) -> bool:
    """Whether a row of :attr:`Results.rows` is a failed point's (its ``error`` a message)."""
    err = row.get("error")
    return not missing(err) and str(err) != ""


def _key(v: Any) -> tuple:
    """A sort key of a cell with missing values last (as pandas sorts and groups)."""
    return (True, 0) if missing(v) else (False, v)


def crossing_rows(rows: list[dict[str, Any]], kind: str, parameters: list[str]) -> list[dict]:
    """The sign changes of :attr:`Results.crossings` from the tidy rows (:attr:`Results.rows`)
    without pandas: one dict per crossing, its keys the columns of the DataFrame, in the
    order of its rows (by mode, k and the other parameters, then along the first)."""
    if kind != "stability" or not parameters:
        return []
    # start-up: rotorlab.analysis (scipy, ~0.7 s) only where crossings are found
    from rotorlab.analysis.boundary import sign_changes

    x, others = parameters[0], parameters[1:]
    # a parameter's value as its column holds it (int64, float64 or object)
    cast = {"int": int, "float": float, "object": lambda v: v}
    kinds = {p: cast[column_kind(r.get(p) for r in rows)] for p in others}
    nan = float("nan")  # one object: the points without a value are one line, as in pandas
    lines: dict[tuple, list[dict[str, Any]]] = {}
    for r in rows:
        if failed(r):
            continue
        k = r.get("k")
        key = (r.get("mode"), None if missing(k) else int(k),
               *(nan if missing(r.get(p)) else kinds[p](r.get(p)) for p in others))  # fmt: skip
        lines.setdefault(key, []).append(r)
    out = []
    for key in sorted(lines, key=lambda key: tuple(_key(v) for v in key)):
        line = sorted(lines[key], key=lambda r: _key(r.get(x)))  # stable, as pandas'
        xs, zs = ([np.nan if missing(r.get(c)) else float(r[c]) for r in line] for c in (x, "real"))
        for lo, hi, zlo, zhi, direction in sign_changes(xs, zs):
            est = lo if zlo == 0.0 else (hi if zhi == 0.0 else lo - zlo * (hi - lo) / (zhi - zlo))
            out.append({"mode": key[0], "k": key[1], **dict(zip(others, key[2:], strict=True)),
                        "low": lo, "high": hi, "direction": direction,
                        "estimate": float(est)})  # fmt: skip
    return out


def _crossing_frame(rows: list[dict[str, Any]], parameters: list[str]) -> Any:
    """:func:`crossing_rows` as the DataFrame of :attr:`Results.crossings` (``k`` Int64)."""
    pd = _pandas()
    cols = ["mode", "k", *parameters[1:], "low", "high", "direction", "estimate"]
    frame = pd.DataFrame(rows, columns=cols)
    if not frame.empty:
        frame["k"] = pd.array(frame["k"], dtype="Int64")
    return frame


def crossings(table: Any, kind: str, parameters: list[str]) -> Any:
    """See :attr:`Results.crossings` (the same for a bare table)."""
    return _crossing_frame(crossing_rows(table.to_dict("records"), kind, parameters), parameters)


def _refine(res: Results, xtol: float) -> Any:
    """:meth:`Results.refine_crossings`."""
    # start-up: rotorlab.analysis (scipy, ~0.7 s) only where crossings are refined
    from rotorlab.analysis.boundary import stability_boundary

    frame = res.crossings.copy()
    if frame.empty:
        return frame.assign(value=[], evaluations=[])
    cf = loads(res.provenance["case"]["toml"], source="refine_crossings")
    x = res.parameters[0]
    values, evals = [], []
    for _, row in frame.iterrows():
        fixed = {p: row[p] for p in res.parameters[1:]}
        analysis = _PointAnalysis(cf, fixed)
        zlo = _table_real(res.table, x, row, row["low"])
        zhi = _table_real(res.table, x, row, row["high"])
        (b,) = stability_boundary(
            analysis, row["mode"], x, scan=[row["low"], row["high"]], zetas=[zlo, zhi],
            k=int(row["k"]), xtol=xtol,
        )  # fmt: skip
        values.append(b.value)
        evals.append(b.evaluations)
    return frame.assign(value=values, evaluations=evals)


def _table_real(table: Any, x: str, row: Any, at: float) -> float:
    t = table[(table["mode"] == row["mode"]) & (table["k"] == row["k"]) & (table[x] == at)]
    for p in [c for c in row.index if c not in ("mode", "k", "low", "high", "direction",
                                                  "estimate")]:  # fmt: skip
        t = t[t[p] == row[p]]
    return float(t["real"].iloc[0])


class _PointAnalysis:
    """What :func:`rotorlab.analysis.stability_boundary` calls: ``run(**{x: v})`` on the
    case file of a sweep with the other swept parameters fixed (the runner's path,
    ``CaseFile.with_values``, so ``lag_frequency`` and the like work)."""

    def __init__(self, cf: Any, fixed: dict) -> None:
        self.cf, self.fixed = cf, fixed
        self.k = cf.settings.k

    def run(self, **values: Any) -> Any:
        v = {**self.fixed, **{name: float(val) for name, val in values.items()}}
        return self.cf.with_values(v).analysis().run()


def _git_start() -> list[subprocess.Popen] | None:
    """The two git commands that say the HEAD of the git checkout rotorlab runs from and
    whether it has changes, started at once (None where git cannot run):
    :func:`provenance` scans the plugins while they run (issue 15: ~13 ms of waiting)."""
    here = str(Path(__file__).resolve().parent)
    commands = (["rev-parse", "HEAD"], ["status", "--porcelain", "--untracked-files=no"])
    try:
        return [
            subprocess.Popen(
                ["git", "-C", here, *args],
                stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL,
                text=True,
            )
            for args in commands
        ]
    except OSError:
        return None


def _git_answer(procs: list[subprocess.Popen] | None) -> dict[str, Any] | None:
    """What the git commands of :func:`_git_start` said: ``{"revision", "modified"}``, or
    None (not a git checkout, or no git)."""
    if procs is None:
        return None
    answers = []
    for proc in procs:
        try:
            out, _ = proc.communicate(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            out = None
        answers.append(out if proc.returncode == 0 else None)
    rev, dirty = answers
    if rev is None or dirty is None:
        return None
    rev = rev.strip()
    return {"revision": rev, "modified": bool(dirty.strip())} if rev else None


def _headers(dist: Any) -> Any:
    """A distribution's metadata headers (``Name``, ``Version``: what ``dist.metadata``
    gives) parsed without the long description that follows them (issue 15: a third of
    the time of ``dist.version``)."""
    text = dist.read_text("METADATA") or dist.read_text("PKG-INFO") or dist.read_text("")
    return email.parser.Parser().parsestr(text or "", headersonly=True)


def _plugins() -> dict[str, dict[str, str]]:
    """Every registered part: group -> name -> "object (distribution version)" (one scan
    of the installed distributions' entry points; each distribution's metadata read once)."""
    eps = entry_points()
    origins: dict[str, str] = {}
    out: dict[str, dict[str, str]] = {}
    for group in registries():
        for ep in eps.select(group=group):
            dist = getattr(ep, "dist", None)
            key = str(getattr(dist, "_path", "")) or None
            if dist is None:
                origin = "?"
            elif key is not None and key in origins:
                origin = origins[key]
            else:
                head = _headers(dist)
                origin = f"{head['Name']} {head['Version']}"
                if key is not None:
                    origins[key] = origin
            out.setdefault(group, {})[ep.name] = f"{ep.value} ({origin})"
    return {g: dict(sorted(v.items())) for g, v in sorted(out.items())}


def _versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for pkg in ("numpy", "scipy", "pint", "pandas", "matplotlib", "attrs", "tqdm", "distributed"):
        try:
            out[pkg] = _headers(distribution(pkg))["Version"]
        except PackageNotFoundError:
            continue
    return out


def provenance(
    cf: Any, *, runs: list[dict] | None = None, command: list[str] | None = None
) -> dict[str, Any]:
    """Everything needed to know what produced a table.

    Keys: ``rotorlab`` (version), ``case`` (the effective case file text, its source and
    name), ``settings`` (solver, model, trim and analysis settings), ``sweep`` (kind,
    parameters and values), ``plugins`` (every registered part with its distribution and
    version), ``versions`` (Python and the numerical libraries), ``git`` (revision and
    whether the checkout is modified, when rotorlab runs from one; else null),
    ``platform``, ``command`` and ``runs`` (each run or resume of the sweep: start,
    finish, wall time, points computed and skipped, executor).
    """
    git = _git_start()  # the git commands run while the plugins are scanned
    try:
        s, plugins, versions = settings_to_dict(cf.settings), _plugins(), _versions()
    finally:
        revision = _git_answer(git)  # waited for (and reaped) whatever happens
    return {
        "rotorlab": rotorlab.__version__,
        "case": {"name": cf.name, "source": cf.source, "toml": dumps(cf.data)},
        "settings": s,
        "sweep": {
            "kind": cf.sweep.kind,
            "parameters": {k: list(v) for k, v in cf.sweep.parameters.items()},
            "points": cf.sweep.size,
        },
        "plugins": plugins,
        "versions": versions,
        "git": revision,
        "platform": {
            "system": platform.system(),
            "machine": platform.machine(),
            "executable": sys.executable,
        },
        "command": list(command) if command is not None else None,
        "runs": list(runs or []),
    }


def _folder(directory: Any) -> Path:
    """``directory`` as a Path (a path string or os.PathLike, not empty)."""
    if not isinstance(directory, str | os.PathLike) or not str(directory).strip():
        raise InputError(
            f"directory must be the path of a results folder (a str or Path), got {directory!r}",
            parameter="directory",
        )
    return Path(directory)


def _table_text(res: Results) -> str:
    """The text of ``results.csv``: ``res.table.to_csv(index=False)`` -- floats as the
    shortest text that reads back to the same number (Python's repr) -- written by pandas
    when the table was given or built, else from :attr:`Results.rows` without pandas
    (:func:`rotorlab._tabletext.csv_text`: the same text)."""
    if res.has_table:
        return res.table.to_csv(index=False)
    return csv_text(_columns(res.kind, res.parameters), res.rows, _CSV_TYPES[res.kind])


def save(res: Results, directory: str | Path) -> tuple[Path, Path]:
    """Write ``results.csv`` and its sidecar ``results.json`` into ``directory``.

    Returns
    -------
    (Path, Path)
        The CSV and the JSON.
    """
    d = _folder(directory)
    try:
        d.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise os_failure(f"cannot create the results folder {str(d)!r}", d, exc) from None
    csv_path, json_path = d / SIDE_FILES[0], d / SIDE_FILES[1]
    write_atomic(csv_path, _table_text(res))
    failures = [
        {"index": r["index"], "values": r["values"], "error": r.get("error", "")}
        for r in res.records
        if r.get("status") != "ok"
    ]
    side = {
        "format": 1,
        "kind": res.kind,
        "parameters": list(res.parameters),
        "columns": {
            **{p: "swept parameter" for p in res.parameters},
            **COLUMNS[res.kind],
            **_ERROR,
        },
        "points": len(res.records),
        "failed": failures,
        "crossings": _crossings_json(res),
        "provenance": res.provenance,
    }
    write_atomic(json_path, json.dumps(side, indent=1, default=str))
    return csv_path, json_path


def _crossings_json(res: Results) -> list[dict[str, Any]]:
    """The sidecar's ``crossings``: :attr:`Results.crossing_rows` as
    ``json.loads(res.crossings.to_json(orient="records"))`` gave them, without pandas."""
    return [{c: _json_value(v) for c, v in row.items()} for row in res.crossing_rows]


def _json_value(v: Any) -> Any:
    """A cell of the crossings as ``DataFrame.to_json`` wrote it and :func:`json.loads`
    read it back (their floats rounded to 10 decimals: :func:`rotorlab._tabletext.json_number`)."""
    if missing(v):
        return None
    if isinstance(v, bool | str):
        return v
    kind = column_kind([v])
    if kind == "int":
        return int(v)
    return json_number(v) if kind == "float" else v


_RESUME = "'rotorlab sweep --out {d} --resume' rewrites the table and sidecar from the point files"


def load(directory: str | Path) -> Results:
    """Load a results folder written by ``rotorlab sweep`` (or :func:`save`), checked as
    data: the sidecar's fields, the table's columns and the type of every cell (a number
    column holding text, an integer column holding 2.5, a mode without a name, NaN where a
    point succeeded), every point file against its schema, and the table against the
    point files (a stale ``results.csv``).

    Raises
    ------
    InputError
        When the folder, its ``results.csv`` or ``results.json`` is missing.
    SweepDataError
        When a file is not what rotorlab wrote: the message names the file and what is
        wrong, and says what ``--resume`` does about it.
    """
    pd = _pandas()
    d = _folder(directory)
    csv_path, json_path = d / SIDE_FILES[0], d / SIDE_FILES[1]
    if not d.is_dir():
        raise InputError(f"results folder {str(d)!r} does not exist", parameter="directory")
    for p in (csv_path, json_path):
        if not p.is_file():
            hint = (
                " (an unfinished sweep? rotorlab sweep --out DIR --resume finishes it)"
                if (d / "sweep.json").is_file()
                else ""
            )
            raise InputError(
                f"{str(p)!r} is missing: not a rotorlab results folder{hint}", parameter="directory"
            )
    resume = _RESUME.format(d=d)
    side = _read_sidecar(json_path, resume)
    kind, parameters = side["kind"], side["parameters"]
    try:
        table = pd.read_csv(csv_path, keep_default_na=False, na_values=[""])
    except (OSError, ValueError, UnicodeDecodeError) as exc:
        problem = f"cannot be read as CSV ({' '.join(str(exc).split())})"
        raise _bad(csv_path, problem, resume) from None
    missing = [c for c in (*parameters, *COLUMNS[kind], "error") if c not in table.columns]
    if missing:
        raise _bad(csv_path, f"lacks the columns {missing}", resume)
    _check_cells(table, kind, parameters, csv_path, resume)
    table = _types(table, kind)
    points, bad = read_points(d)
    if bad:
        path, problem = sorted(bad.items())[0]
        more = f" (and {len(bad) - 1} more point files)" if len(bad) > 1 else ""
        raise _bad(
            path,
            f"{problem}{more}",
            f"'rotorlab sweep --out {d} --resume' computes that point again and rewrites the table",
        )
    records = [points[i] for i in sorted(points)]
    if records:
        _check_against_points(table, kind, parameters, records, csv_path, resume)
    return Results(
        kind=kind,
        parameters=parameters,
        table=table,
        provenance=side.get("provenance", {}),
        records=records,
        directory=d,
    )


def _bad(path: Path, problem: str, action: str) -> Any:
    return SweepDataError(
        f"{str(path)!r} {problem}: {action}", path=str(path), problem=problem, parameter="directory"
    )


def _read_sidecar(path: Path, resume: str) -> dict[str, Any]:
    try:
        side = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise _bad(path, f"is not valid JSON ({' '.join(str(exc).split())})", resume) from None
    if not isinstance(side, dict):
        raise _bad(path, f"is {type(side).__name__}, expected a JSON object", resume)
    for key in ("format", "kind", "parameters"):
        if key not in side:
            raise _bad(path, f"has no {key!r}", resume)
    if side["format"] != 1:
        raise _bad(path, f"has format {side['format']!r}; this rotorlab reads format 1", resume)
    if side["kind"] not in COLUMNS:
        raise _bad(path, f"kind is {side['kind']!r}, expected one of {', '.join(COLUMNS)}", resume)
    params = side["parameters"]
    if not isinstance(params, list) or not params or not all(isinstance(p, str) for p in params):
        raise _bad(path, f"parameters is {params!r}, expected a list of names", resume)
    if not isinstance(side.get("provenance", {}), dict):
        raise _bad(path, "has a provenance that is not an object", resume)
    return side


def _shown(v: Any) -> str:
    """A cell as the message shows it: its text, or "an empty cell"."""
    pd = _pandas()
    if v is None or (not isinstance(v, str) and pd.isna(v)):
        return "an empty cell"
    return repr(v.item() if hasattr(v, "item") else v)


def _check_cells(table: Any, kind: str, parameters: list[str], path: Path, resume: str) -> None:
    """Every cell of the table of its column's type: the swept parameters finite numbers;
    on the rows of points that succeeded (no ``error``) every column of the kind of its
    type (numbers finite); on a failed point's row an error message."""
    pd = _pandas()

    def where(i: int) -> str:
        return f"row {int(i) + 2}"  # the header is line 1

    err = table["error"]
    failed = err.notna() & (err.astype(str) != "")
    for p in parameters:
        col = pd.to_numeric(table[p], errors="coerce")
        bad = table.index[col.isna() | ~col.map(lambda v: pd.notna(v) and abs(v) < float("inf"))]
        if len(bad):
            i = bad[0]
            raise _bad(
                path,
                f"{where(i)}: the swept parameter {p} is {_shown(table.at[i, p])}, expected a "
                "finite number",
                resume,
            )
    ok = table[~failed]
    for col, (typ, _) in _TYPES[kind].items():
        values = ok[col]
        if typ in ("number", "integer"):
            num = pd.to_numeric(values, errors="coerce")
            finite = num.map(lambda v: pd.notna(v) and abs(v) < float("inf"))
            if typ == "integer":
                finite &= num.map(lambda v: pd.notna(v) and float(v).is_integer())
            bad = values.index[~finite]
            expected = "an integer" if typ == "integer" else "a finite number"
        elif typ == "bool":
            bad = values.index[~values.map(lambda v: v is True or v is False or
                                           str(v) in ("True", "False"))]  # fmt: skip
            expected = "True or False"
        else:
            bad = values.index[~values.map(lambda v: isinstance(v, str) and v.strip() != "")]
            expected = "a name"
        if len(bad):
            i = bad[0]
            shown = _shown(table.at[i, col])
            raise _bad(path, f"{where(i)}: {col} is {shown}, expected {expected}", resume)
    if kind == "stability":
        real = pd.to_numeric(ok["real"])
        flag = ok["unstable"].map(lambda v: v is True or str(v) == "True")
        wrong = ok.index[flag != (real > 0.0)]
        if len(wrong):
            i = wrong[0]
            raise _bad(
                path,
                f"{where(i)}: unstable is {_shown(table.at[i, 'unstable'])} but real is "
                f"{_shown(table.at[i, 'real'])} (unstable means real > 0)",
                resume,
            )


def _check_against_points(
    table: Any, kind: str, parameters: list[str], records: list[dict], path: Path, resume: str
) -> None:
    """The table holds exactly the rows of the point files, value for value (a table left
    from an earlier run, or edited, is stale).  Stability mode labels are not compared:
    the table carries labels tracked along the first parameter, the point files their own."""
    cols = [c for c in ROWS[kind] if not (kind == "stability" and c == "mode")]
    types = [ROWS[kind][c][0] for c in cols]

    def cell(v: Any, typ: str) -> Any:
        if typ in ("number", "integer"):
            return float(v)
        return bool(v) if typ == "bool" else str(v)

    def cells(row: Any) -> tuple:
        return tuple(cell(row[c], t) for c, t in zip(cols, types, strict=True))

    def point_key(values: dict) -> tuple:
        return tuple(float(values.get(p, "nan")) for p in parameters)

    expected: Counter = Counter()
    owner: dict[tuple, int] = {}
    for rec in records:
        key = point_key(rec["values"])
        owner[key] = rec["index"]
        if rec["status"] != "ok":
            expected[(key, "failed", rec.get("error") or "failed")] += 1
            continue
        for r in rec["rows"]:
            expected[(key, "ok", cells(r))] += 1
    err = table["error"]
    found: Counter = Counter()
    first: dict[tuple, int] = {}
    for i, (pos, row) in enumerate(table.iterrows()):
        key = tuple(float(row[p]) for p in parameters)
        if isinstance(err.iloc[i], str):
            entry = (key, "failed", err.iloc[i])
        else:
            entry = (key, "ok", cells(row))
        found[entry] += 1
        first.setdefault(entry, pos)
    if found == expected:
        return
    extra = found - expected
    if extra:
        entry = min(extra, key=lambda e: first[e])
        values = ", ".join(f"{p} = {v:g}" for p, v in zip(parameters, entry[0], strict=True))
        where = (
            f"the point file of point {owner[entry[0]]} holds other values"
            if entry[0] in owner
            else "no point file holds that point"
        )
        problem = f"row {int(first[entry]) + 2} ({values}) does not match the point files: {where}"
    else:
        entry = next(iter(expected - found))
        problem = (
            f"lacks rows of point {owner[entry[0]]} "
            f"({', '.join(f'{p} = {v:g}' for p, v in zip(parameters, entry[0], strict=True))})"
        )
    raise _bad(path, f"is stale: {problem}", resume)
