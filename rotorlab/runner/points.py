"""One sweep point: the work item a worker computes, and the record it returns.

A work item is picklable -- the case data of :mod:`rotorlab.cases` (a dict), the values
of the swept parameters and the kind of work (``"stability"``, ``"response"``,
``"trim"``, ``"modes"``) -- and :func:`compute_point` turns it into a JSON-able record in
any worker (a local process, a Dask worker, or the sweep's own process).  Stability and
response points run :meth:`rotorlab.analysis.Analysis.run` and
:func:`rotorlab.analysis.quasilinearize` of the point's case; nothing here adds physics.
A point that fails (trim not converged, no periodic solution, quasilinearization
diverged, bad input for that value) is a record with its error, never an exception.
"""

from __future__ import annotations

import os
import time
import traceback
from typing import Any

import numpy as np

from rotorlab._threads import limited_blas
from rotorlab.analysis.quasilinearization import quasilinearize
from rotorlab.cases import parse, with_values
from rotorlab.errors import RotorlabError

__all__ = ["compute_point", "compute_points", "response_harmonics", "solve_response"]


def solve_response(cf: Any) -> tuple[Any, Any, Any]:
    """(trim, model, equilibrium) of a case file's point: the converged periodic
    equilibrium by quasilinearization (Eqs. 25-29) with the case's solver and tolerance."""
    analysis = cf.analysis()
    tr, model = analysis.build()
    eq = quasilinearize(
        model,
        analysis.solver,
        tol=analysis.tol,
        max_iter=analysis.max_iter,
        min_iter=0,
        samples=analysis.samples,
    )
    return tr, model, eq


def response_harmonics(
    equilibrium: Any, model: Any, harmonics: int = 6, n_psi: int = 64
) -> list[dict[str, Any]]:
    """Fourier coefficients of every state of the converged response,
    y(psi) = sum_n cos_n cos(n psi) + sin_n sin(n psi) (n = 0: the mean), from ``n_psi``
    equally spaced samples; one row per state and harmonic."""
    n_psi = max(int(n_psi), 2 * int(harmonics) + 2)
    psi = 2.0 * np.pi * np.arange(n_psi) / n_psi
    y = np.asarray(equilibrium.response(psi)).reshape(n_psi, -1)
    c = np.fft.rfft(y, axis=0) / n_psi
    rows = []
    for j, state in enumerate(model.state_labels):
        for n in range(int(harmonics) + 1):
            cos = float(c[n, j].real) if n == 0 else float(2.0 * c[n, j].real)
            sin = 0.0 if n == 0 else float(-2.0 * c[n, j].imag)
            rows.append({"state": state, "harmonic": n, "cos": cos, "sin": sin})
    return rows


def _trim_summary(tr: Any) -> dict[str, Any]:
    d = tr.to_dict()
    out = {k: d[k] for k in ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0", "C_T")}
    out["converged"] = bool(tr.converged)
    return out


def _stability(cf: Any) -> tuple[list[dict], dict]:
    analysis = cf.analysis()
    if not hasattr(analysis, "_run"):  # the rotor on its body (RotorAnalysis)
        return _rotor_stability(analysis)
    # a sweep's point: the equilibrium stops at what max(k) needs (Analysis(converge=...))
    result = analysis._run({}, analysis.converge is True)
    rows, vectors = _exponent_record(result.stability)
    extra: dict[str, Any] = {"trim": _trim_summary(result.trim)}
    if result.equilibrium is not None:
        extra["equilibrium"] = result.equilibrium.to_dict()
    extra["modal_vectors"] = vectors
    return rows, extra


def _exponent_record(stability: dict[int, Any]) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The rows and the modal vectors of a point's exponents (a blade's or a rotor's
    results alike: both are ExponentTables), from one ``upper()`` of each k."""
    upper = {k: st.upper() for k, st in stability.items()}
    vectors = {str(k): _modal_vectors(stability[k], upper[k]) for k in stability}
    return _exponent_rows(upper), vectors


def _exponent_rows(upper: dict[int, tuple[Any, ...]]) -> list[dict[str, Any]]:
    """One table row per exponent of non-negative frequency (``upper``: k -> the
    exponents of ``ExponentTable.upper()``), for every stability index k."""
    return [
        {
            "k": int(k),
            "mode": e.mode,
            "real": float(e.real),
            "imag": float(e.imag),
            "damping_ratio": float(e.damping_ratio),
        }
        for k in sorted(upper)
        for e in upper[k]
    ]


def _rotor_stability(analysis: Any) -> tuple[list[dict], dict]:
    """A point of a rotor case ([body] / [inflow_dynamics]): the fixed-frame exponents."""
    result = analysis.run()
    rows, vectors = _exponent_record(result.stability)
    return rows, {"trim": _trim_summary(result.trim), "modal_vectors": vectors}


def _modal_vectors(st: Any, upper: tuple[Any, ...]) -> dict[str, Any]:
    """The Floquet eigenvector (at psi = 0) of each row's exponent (``upper``: those of
    ``st.upper()``), for MAC tracking (a rotor's: its fixed-frame eigenvectors)."""
    vectors = st.vectors if hasattr(st, "vectors") else st.floquet.eigenvectors
    V = vectors[:, [e.index for e in upper]]
    return {
        "labels": [e.mode for e in upper],
        "re": _nine_digits(V.real.T),
        "im": _nine_digits(V.imag.T),
    }


def _nine_digits(rows: np.ndarray) -> list[list[float]]:
    """Each row of a 2-d array as a list of its numbers rounded to 9 significant digits,
    ``float(f"{x:.9g}")`` of each (what a point file records of an eigenvector).

    Speed: the numbers are formatted by one ``str.format`` call and read back by
    ``map(float, ...)`` rather than by one f-string and one ``float`` per component (the
    same text and so the same numbers, twice as fast: a point records ~430 of them)."""
    flat = rows.ravel().tolist()
    values = list(map(float, ("{:.9g} " * len(flat)).format(*flat).split()))
    n = rows.shape[1]
    return [values[i : i + n] for i in range(0, len(values), n)] if n else [[] for _ in rows]


def _response(cf: Any) -> tuple[list[dict], dict]:
    tr, model, eq = solve_response(cf)
    return response_harmonics(eq, model), {"trim": _trim_summary(tr), "equilibrium": eq.to_dict()}


_TRIM_COLUMNS = (
    "theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0", "C_T", "C_H", "C_Q", "C_D",
)  # fmt: skip


def _trim(cf: Any) -> tuple[list[dict], dict]:
    tr = cf.trim()
    d = tr.to_dict()
    row: dict[str, Any] = {k: float(d[k]) for k in _TRIM_COLUMNS}
    row.update(
        beta_0=d["flap_harmonics"]["beta_0"],
        beta_1c=d["flap_harmonics"]["beta_1c"],
        beta_1s=d["flap_harmonics"]["beta_1s"],
    )
    row.update(converged=bool(tr.converged), iterations=int(tr.iterations))
    return [row], {}


def _modes(cf: Any) -> tuple[list[dict], dict]:
    modes = cf.modes()
    rows = []
    for fam, freqs in modes.frequencies().items():
        for i, w in enumerate(freqs):
            rows.append({"mode": f"{fam} {i + 1}", "family": fam, "frequency": float(w)})
    return rows, {}


_KINDS = {"stability": _stability, "response": _response, "trim": _trim, "modes": _modes}


def _warm(item: dict[str, Any]) -> None:
    """Build here, before the workers are forked from this process (they inherit it), what
    the points of a sweep share: the lazy imports, the blade's rotating modes and structural
    tensors, the trim's flap mode (cached per blade; the blade is one object for every point
    with the same blade parameters), from the first point to do.  Nothing is recorded: a
    failure here is left to that point's worker, which computes and records it."""
    try:
        with limited_blas():
            cf = parse(with_values(item["case"], item["values"]), source="warm start")
            if item["kind"] in ("stability", "response"):
                _tr, model = cf.analysis().build()
                model.linear_system(cf.analysis().samples)  # the structural tensors
            else:
                _KINDS[item["kind"]](cf)
    except Exception:  # noqa: BLE001 - the point's worker computes and records it
        pass


def compute_point(item: dict[str, Any]) -> dict[str, Any]:
    """Compute one sweep point (run in a worker process or on a Dask worker).

    Parameters
    ----------
    item : dict
        ``{"index": int, "kind": str, "case": dict (case data), "values": {name: value}}``.

    Returns
    -------
    dict
        JSON-able record: ``index``, ``values``, ``kind``, ``status`` (``"ok"`` or
        ``"failed"``), ``rows`` (the point's tidy rows without the parameter columns),
        ``error`` (``"ErrorName: message"`` of a failed point), ``elapsed`` (s), ``pid``
        and the point's ``trim`` and ``equilibrium`` summaries where there are any.
    """
    with limited_blas():  # a Dask worker too: one BLAS thread for the point's small matrices
        return _compute_point(item)


def compute_points(items: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """:func:`compute_point` of each item in turn: one Dask task for a batch of points
    (:data:`rotorlab.runner.cluster.DASK_TASKS_PER_WORKER`), so that the scheduler's and
    the transport's cost per task is shared by the batch."""
    return [compute_point(item) for item in items]


def _compute_point(item: dict[str, Any]) -> dict[str, Any]:
    t0 = time.perf_counter()
    record: dict[str, Any] = {
        "index": int(item["index"]),
        "values": dict(item["values"]),
        "kind": item["kind"],
        "status": "ok",
        "rows": [],
        "error": "",
    }
    try:
        cf = parse(with_values(item["case"], item["values"]), source=f"point {item['index']}")
        rows, extra = _KINDS[item["kind"]](cf)
        record["rows"] = rows
        record.update(extra)
    except (Exception, SystemExit) as exc:  # noqa: BLE001 - any failure of a point is
        # recorded: also a plugin that calls sys.exit(); only KeyboardInterrupt (Ctrl-C,
        # SweepInterrupted) and the interpreter's own exits end the sweep
        record["status"] = "failed"
        record["rows"] = []
        record["error"] = _error_text(exc)
        if not isinstance(exc, RotorlabError):
            record["traceback"] = "".join(traceback.format_exception(exc))
    record["elapsed"] = time.perf_counter() - t0
    record["pid"] = os.getpid()
    return record


def _error_text(exc: BaseException) -> str:
    """``"ErrorName: message"`` on one line; for an exception that is not one of
    rotorlab's named errors (a plugin's own ``ZeroDivisionError``, a bug), also where it
    was raised, so that its author can find it."""
    text = f"{type(exc).__name__}: {exc}"
    if not isinstance(exc, RotorlabError) and exc.__traceback__ is not None:
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        text += f" (raised in {frame.name}, {frame.filename}:{frame.lineno})"
    return " ".join(text.split())
