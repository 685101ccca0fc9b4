"""The sweep folder on disk: atomic writes, the folder lock, and the schema of its files.

A sweep folder (``rotorlab sweep --out DIR``) is data that outlives the process that wrote
it -- it is resumed, plotted and loaded later, perhaps by another version of rotorlab, and
it may have been edited, truncated by a full disk or half-copied.  This module is the one
place that writes and reads it, below both :mod:`rotorlab.runner` (which writes
the points) and :mod:`rotorlab.results` (which loads the table):

* :func:`write_atomic` -- temporary file, flush, fsync, rename, fsync of the folder: a kill
  at any moment leaves the old file or the whole new one.  A full disk, a read-only folder
  or a missing permission is a :class:`~rotorlab.errors.FolderError` naming the file and
  the reason, and the temporary file is removed.
* :class:`FolderLock` -- one sweep per folder at a time (an exclusive ``flock`` on
  ``DIR/.lock``, released by the kernel when the process ends, however it ends).
* :data:`ROWS` and :func:`check_point` -- the schema of a point file (``points/NNNNN.json``),
  :func:`check_plan` that of ``sweep.json``; :func:`read_points` and :func:`read_plan` check
  on read and say which file is bad, what is wrong with it and what ``--resume`` does
  about it (a damaged point is computed again; a damaged plan is rebuilt from
  ``case.toml``).

Ground level: the standard library and :mod:`rotorlab.errors` only.
"""

from __future__ import annotations

import errno
import json
import math
import os
import socket
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: the folder lock is a no-op
    fcntl = None

from rotorlab.errors import FolderError, SweepDataError

__all__ = [
    "CASE",
    "FORMAT",
    "KINDS",
    "LOCK",
    "PLAN",
    "POINTS_FOLDER",
    "ROWS",
    "SIDE_FILES",
    "FolderLock",
    "check_plan",
    "check_point",
    "critical",
    "os_failure",
    "point_path",
    "read_plan",
    "read_points",
    "remove_stale_temporaries",
    "write_atomic",
]

#: Folder of the per-point files inside a sweep's output folder.
POINTS_FOLDER = "points"
#: The plan: kind, parameters and their values, number of points, the log of runs.
PLAN = "sweep.json"
#: The effective case file (what ran; ``--case`` takes it).
CASE = "case.toml"
#: The lock file of a running sweep.
LOCK = ".lock"
#: Files of a results folder besides the points (removed by ``--overwrite``).
SIDE_FILES = ("results.csv", "results.json")
#: Version of the folder's file formats.
FORMAT = 1
#: The kinds of sweep.
KINDS = ("stability", "response", "trim", "modes")

#: The columns of each kind's rows (after the swept parameters): name -> (type, meaning).
#: Types: ``"integer"``, ``"number"`` (finite float), ``"text"``, ``"bool"``.
ROWS: dict[str, dict[str, tuple[str, str]]] = {
    "stability": {
        "k": ("integer", "quasilinearization index (0: nonlinear terms deleted)"),
        "mode": ("text", "mode label"),
        "real": ("number", "zeta, 1/rev (< 0 stable)"),
        "imag": ("number", "omega, per rev (the mode's own branch)"),
        "damping_ratio": ("number", "-zeta / |zeta + i omega|"),
    },
    "response": {
        "state": (
            "text",
            "state of y = (q, q'): modal coordinate (tip displacement / R, rad) or rate",
        ),
        "harmonic": ("integer", "n (0: mean)"),
        "cos": ("number", "coefficient of cos(n psi)"),
        "sin": ("number", "coefficient of sin(n psi)"),
    },
    "trim": {
        "theta_0": ("number", "rad"),
        "theta_1c": ("number", "rad"),
        "theta_1s": ("number", "rad"),
        "alpha_R": ("number", "rad (forward tilt)"),
        "lambda_0": ("number", "inflow ratio"),
        "C_T": ("number", "thrust coefficient"),
        "C_H": ("number", "H-force coefficient (aft)"),
        "C_Q": ("number", "torque coefficient"),
        "C_D": ("number", "drag coefficient"),
        "beta_0": ("number", "coning, tip w / R"),
        "beta_1c": ("number", "tip w / R"),
        "beta_1s": ("number", "tip w / R"),
        "converged": ("bool", "bool"),
        "iterations": ("integer", "Newton iterations"),
    },
    "modes": {
        "mode": ("text", "mode label"),
        "family": ("text", "flap, lag or torsion"),
        "frequency": ("number", "rotating uncoupled frequency, per rev"),
    },
}

_TYPE_TEXT = {
    "integer": "an integer",
    "number": "a finite number",
    "text": "a string",
    "bool": "true or false",
}


# --------------------------------------------------------------------------------------
# signals and critical sections
# --------------------------------------------------------------------------------------
_critical = threading.local()


@contextmanager
def critical() -> Iterator[None]:
    """A section that a signal handler of :mod:`rotorlab.runner` does not
    interrupt: the handler notes the signal and raises when the section ends, so a
    SIGTERM never leaves a half-written temporary file."""
    depth = getattr(_critical, "depth", 0)
    _critical.depth = depth + 1
    try:
        yield
    finally:
        _critical.depth = depth
        pending = getattr(_critical, "pending", None)
        if depth == 0 and pending is not None:
            _critical.pending = None
            pending()


def defer_or_run(action: Any) -> None:
    """Run ``action`` now, or at the end of the current :func:`critical` section."""
    if getattr(_critical, "depth", 0) > 0:
        _critical.pending = action
    else:
        action()


# --------------------------------------------------------------------------------------
# writing
# --------------------------------------------------------------------------------------
def _reason(exc: OSError) -> str:
    name = errno.errorcode.get(exc.errno or 0, "")
    text = exc.strerror or str(exc)
    return f"{text} ({name})" if name else text


def os_failure(what: str, path: str | os.PathLike, exc: OSError) -> FolderError:
    """The :class:`~rotorlab.errors.FolderError` of an operating-system failure:
    ``"{what} ({reason} ({ERRNO}))"``, with the path and errno as diagnostics."""
    return FolderError(f"{what} ({_reason(exc)})", path=str(path), errno=exc.errno)


def write_atomic(path: str | os.PathLike, content: str | bytes | Callable[[Any], None]) -> None:
    """Write ``content`` (text, bytes, or a function that writes to a binary file object,
    e.g. ``lambda fh: fig.savefig(fh, format="png")``) to ``path`` so that a kill at any
    moment leaves the old file or the whole new one: temporary file, flush, fsync,
    rename, fsync of the folder.

    Raises
    ------
    FolderError
        The file cannot be written (full disk, read-only file system, permissions); the
        temporary file is removed and the old file, if any, is unchanged.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with critical():
        try:
            with open(tmp, "wb") as fh:
                if callable(content):
                    content(fh)
                else:
                    fh.write(content.encode("utf-8") if isinstance(content, str) else content)
                fh.flush()
                os.fsync(fh.fileno())
            os.replace(tmp, path)
        except OSError as exc:
            try:
                tmp.unlink(missing_ok=True)
            except OSError:  # pragma: no cover - the folder itself went away
                pass
            raise os_failure(f"cannot write {str(path)!r}", path, exc) from None
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
        _fsync_folder(path.parent)


def _fsync_folder(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # pragma: no cover - folders that cannot be opened (some platforms)
        return
    try:
        os.fsync(fd)
    except OSError:  # pragma: no cover
        pass
    finally:
        os.close(fd)


def write_atomic_many(files: list[tuple[Path, str]], renamed: list | None = None) -> None:
    """:func:`write_atomic` for several text files of one folder at once: every file is
    written to its temporary file and fsynced, then all are renamed and the folder is
    fsynced once.  A kill at any moment leaves, for each file, nothing or the whole new
    file (a file gets its name only after its content is on disk), as
    :func:`write_atomic` does; a group saves the folder's fsync per file (and the journal
    commits that the files' fsyncs share).

    Each file, once in place under its name, is appended to ``renamed`` (if given).

    Raises
    ------
    FolderError
        A file cannot be written (full disk, read-only file system, permissions): no
        temporary file is left; the files renamed before it are in place.
    """
    if not files:
        return
    pending: list[tuple[Path, Path]] = []  # (temporary file, its name), not yet renamed
    current = Path(files[0][0])  # the file being written, fsynced or renamed
    with critical():
        try:
            handles = []
            try:
                for path, content in files:
                    current = Path(path)
                    tmp = current.with_name(f".{current.name}.{os.getpid()}.tmp")
                    pending.append((tmp, current))
                    fh = open(tmp, "wb")  # noqa: SIM115 - closed below, after its fsync
                    handles.append(fh)
                    fh.write(content.encode("utf-8"))
                    fh.flush()
                for fh, (_, name) in zip(handles, pending, strict=True):
                    current = name  # named by the error if this fsync fails
                    os.fsync(fh.fileno())
            finally:
                for fh in handles:
                    fh.close()
            while pending:
                tmp, current = pending[0]
                os.replace(tmp, current)
                pending.pop(0)
                if renamed is not None:
                    renamed.append(current)
        except OSError as exc:
            _remove(tmp for tmp, _ in pending)
            raise os_failure(f"cannot write {str(current)!r}", current, exc) from None
        except BaseException:
            _remove(tmp for tmp, _ in pending)
            raise
        _fsync_folder(current.parent)


def _remove(paths: Any) -> None:
    for p in paths:
        try:
            p.unlink(missing_ok=True)
        except OSError:  # pragma: no cover - the folder itself went away
            pass


def remove_stale_temporaries(out: str | os.PathLike) -> list[Path]:
    """Remove the temporary files of :func:`write_atomic` left in the folder ``out`` and
    its ``points/`` by a process that was killed while writing (call it holding the
    folder's lock: then no other process is writing there).  Returns the files removed."""
    removed = []
    for folder in (Path(out), Path(out) / POINTS_FOLDER):
        if not folder.is_dir():
            continue
        for p in folder.glob(".*.tmp"):
            try:
                p.unlink()
                removed.append(p)
            except OSError:  # pragma: no cover - reported by the next write
                pass
    return removed


# --------------------------------------------------------------------------------------
# the lock
# --------------------------------------------------------------------------------------
class FolderLock:
    """One sweep per folder at a time: an exclusive, non-blocking ``flock`` on
    ``DIR/.lock``, held while the sweep runs.

    The kernel releases the lock when the process ends (also by SIGKILL), so a lock is
    never stale.  The file records the holder (pid, host, start, command) for the message
    another sweep gets.  Worker processes forked by the sweep inherit the lock's file
    descriptor; :attr:`fd` lets them close their copy (:mod:`rotorlab.runner`),
    which does not release the parent's lock.  On platforms without ``fcntl`` the lock is
    a no-op.
    """

    def __init__(self, out: str | os.PathLike, command: list[str] | None = None) -> None:
        self.path = Path(out) / LOCK
        self.command = command
        self.fd: int | None = None

    def acquire(self) -> FolderLock:
        if fcntl is None:  # pragma: no cover - Windows
            return self
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
        except OSError as exc:
            raise os_failure(
                f"--out {str(self.path.parent)!r}: cannot write there", self.path, exc
            ) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as exc:
            holder = _read_holder(fd)
            os.close(fd)
            if exc.errno not in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                raise os_failure(  # pragma: no cover - file systems without locks
                    f"--out {str(self.path.parent)!r}: cannot lock {str(self.path)!r}",
                    self.path,
                    exc,
                ) from None
            raise FolderError(
                f"--out {str(self.path.parent)!r} is in use by another sweep ({holder}); "
                "wait for it to end, or choose another --out folder",
                path=str(self.path),
                holder=holder,
            ) from None
        info = {
            "pid": os.getpid(),
            "host": socket.gethostname(),
            "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
            "command": self.command if self.command is not None else sys.argv,
        }
        try:
            os.ftruncate(fd, 0)
            os.pwrite(fd, json.dumps(info).encode(), 0)
        except OSError as exc:
            os.close(fd)
            raise os_failure(
                f"--out {str(self.path.parent)!r}: cannot write there", self.path, exc
            ) from None
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is None:
            return
        fd, self.fd = self.fd, None
        try:
            os.ftruncate(fd, 0)
        except OSError:  # pragma: no cover - read-only by now
            pass
        os.close(fd)

    def __enter__(self) -> FolderLock:
        return self.acquire()

    def __exit__(self, *exc: Any) -> None:
        self.release()


def _read_holder(fd: int) -> str:
    try:
        info = json.loads(os.pread(fd, 4096, 0).decode() or "{}")
    except (OSError, ValueError):
        info = {}
    if not isinstance(info, dict) or "pid" not in info:
        return "a process that holds its lock"
    cmd = info.get("command")
    cmd_text = f", {' '.join(map(str, cmd))!r}" if isinstance(cmd, list) else ""
    host, started = info.get("host", "?"), info.get("started", "?")
    return f"pid {info['pid']} on {host}, started {started}{cmd_text}"


# --------------------------------------------------------------------------------------
# the schema
# --------------------------------------------------------------------------------------
def _value_problem(value: Any, kind: str) -> str | None:
    """Why ``value`` is not of the schema type ``kind`` (None when it is)."""
    if kind == "integer":
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif kind == "number":
        ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    elif kind == "text":
        ok = isinstance(value, str)
    else:
        ok = isinstance(value, bool)
    if ok:
        return None
    return f"is {value!r}, expected {_TYPE_TEXT[kind]}"


def check_point(rec: Any, index: int | None = None) -> str | None:
    """What is wrong with the point record ``rec`` (None when it is a valid point).

    A valid record is a JSON object with ``index`` (an integer >= 0, the file's own number
    when ``index`` is given), ``values`` (parameter name -> number), ``kind`` (one of
    :data:`KINDS`), ``status`` (``"ok"`` or ``"failed"``); an ok point has at least one
    row, each with every column of :data:`ROWS` for its kind and of its type (numbers
    finite); a failed point has a non-empty ``error`` string.
    """
    if not isinstance(rec, dict):
        return f"is {type(rec).__name__}, expected a JSON object"
    for key in ("index", "values", "kind", "status"):
        if key not in rec:
            return f"has no {key!r}"
    i = rec["index"]
    if isinstance(i, bool) or not isinstance(i, int) or i < 0:
        return f"index is {i!r}, expected an integer >= 0"
    if index is not None and i != index:
        return f"index is {i}, but the file is that of point {index}"
    values = rec["values"]
    if not isinstance(values, dict) or not all(isinstance(k, str) for k in values):
        return f"values is {values!r}, expected an object of parameter values"
    for name, v in values.items():
        if _value_problem(v, "number") is not None:
            return f"values.{name} is {v!r}, expected a finite number"
    kind = rec["kind"]
    if kind not in KINDS:
        return f"kind is {kind!r}, expected one of {', '.join(KINDS)}"
    status = rec["status"]
    if status == "failed":
        err = rec.get("error")
        if not isinstance(err, str) or not err.strip():
            return f"is a failed point with error {err!r}, expected its error message"
        return None
    if status != "ok":
        return f"status is {status!r}, expected 'ok' or 'failed'"
    rows = rec.get("rows")
    if not isinstance(rows, list) or not rows:
        return f"is an ok point with rows {rows!r}, expected at least one row"
    vectors = rec.get("modal_vectors", {})
    if not isinstance(vectors, dict):
        return "modal_vectors is not an object"
    for k, v in vectors.items():
        problem = _vectors_problem(v)
        if problem:
            return f"modal_vectors.{k} {problem}"
    for j, row in enumerate(rows):
        if not isinstance(row, dict):
            return f"rows[{j}] is {row!r}, expected an object"
        for col, (typ, _) in ROWS[kind].items():
            if col not in row:
                return f"rows[{j}] has no {col!r}"
            problem = _value_problem(row[col], typ)
            if problem is not None:
                return f"rows[{j}].{col} {problem}"
    return None


def _vectors_problem(v: Any) -> str | None:
    """What is wrong with one k's stored Floquet eigenvectors (labels, re, im)."""
    if not isinstance(v, dict) or not all(key in v for key in ("labels", "re", "im")):
        return "is not an object with labels, re and im"
    labels, re, im = v["labels"], v["re"], v["im"]
    if not isinstance(labels, list) or not all(isinstance(x, str) for x in labels):
        return "labels is not a list of names"
    for name, part in (("re", re), ("im", im)):
        if not isinstance(part, list) or len(part) != len(labels):
            return f"{name} does not hold one vector per label"
        lengths = {len(col) if isinstance(col, list) else -1 for col in part}
        if len(lengths) > 1 or -1 in lengths:
            return f"{name} holds vectors of different lengths"
        if not all(_value_problem(x, "number") is None for col in part for x in col):
            return f"{name} holds a value that is not a finite number"
    if len({len(c) for c in re} | {len(c) for c in im}) > 1:
        return "re and im have different lengths"
    return None


def point_path(out: str | os.PathLike, index: int) -> Path:
    """The file of point ``index`` in the sweep folder ``out``."""
    return Path(out) / POINTS_FOLDER / f"{index:05d}.json"


def read_points(out: str | os.PathLike) -> tuple[dict[int, dict[str, Any]], dict[Path, str]]:
    """The finished points of the sweep folder ``out``, checked against the schema.

    Returns
    -------
    (dict, dict)
        index -> record of the valid point files, and file -> what is wrong with it for
        every point file that is not valid (unreadable, not JSON, not a point record,
        a row missing a column or holding NaN where a number must be).  Files whose name
        is not ``NNNNN.json`` are not point files and are ignored.
    """
    folder = Path(out) / POINTS_FOLDER
    good: dict[int, dict[str, Any]] = {}
    bad: dict[Path, str] = {}
    if not folder.is_dir():
        return good, bad
    for p in sorted(folder.glob("*.json")):
        if not (p.stem.isdigit() and len(p.stem) >= 5):
            continue
        try:
            rec = json.loads(p.read_text(encoding="utf-8"))
        except OSError as exc:
            bad[p] = f"cannot be read ({_reason(exc)})"
            continue
        except ValueError as exc:
            bad[p] = f"is not valid JSON ({exc})"
            continue
        problem = check_point(rec, int(p.stem))
        if problem is None:
            good[rec["index"]] = rec
        else:
            bad[p] = problem
    return good, bad


def check_plan(plan: Any) -> str | None:
    """What is wrong with the plan ``sweep.json`` (None when it is valid)."""
    if not isinstance(plan, dict):
        return f"is {type(plan).__name__}, expected a JSON object"
    for key in ("format", "kind", "parameters", "points"):
        if key not in plan:
            return f"has no {key!r}"
    if plan["format"] != FORMAT:
        return f"has format {plan['format']!r}; this rotorlab reads format {FORMAT}"
    if plan["kind"] not in KINDS:
        return f"kind is {plan['kind']!r}, expected one of {', '.join(KINDS)}"
    params = plan["parameters"]
    if not isinstance(params, dict) or not params:
        return f"parameters is {params!r}, expected an object of parameter -> values"
    size = 1
    for name, values in params.items():
        if not isinstance(values, list) or not values:
            return f"parameters.{name} is {values!r}, expected a list of values"
        size *= len(values)
    pts = plan["points"]
    if isinstance(pts, bool) or not isinstance(pts, int) or pts != size:
        return f"points is {pts!r}, but its parameters make {size} points"
    runs = plan.get("runs", [])
    if not isinstance(runs, list) or not all(isinstance(r, dict) for r in runs):
        return f"runs is {runs!r}, expected a list of objects"
    return None


def read_plan(out: str | os.PathLike) -> dict[str, Any]:
    """The plan ``DIR/sweep.json``, checked.

    Raises
    ------
    SweepDataError
        The file cannot be read, is not JSON or not a plan (the message says that
        ``--resume`` rebuilds it from ``case.toml``).
    """
    path = Path(out) / PLAN
    try:
        plan = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        problem = f"cannot be read ({_reason(exc)})"
    except ValueError as exc:
        problem = f"is not valid JSON ({exc})"
    else:
        problem = check_plan(plan)
        if problem is None:
            return plan
    raise SweepDataError(
        f"{str(path)!r} {problem}: the plan of the sweep is damaged; --resume rebuilds it "
        f"from {CASE} and keeps every valid finished point",
        path=str(path),
        problem=problem,
    )
