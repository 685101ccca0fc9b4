"""A sweep's output folder: created, or checked against the sweep and resumed; its plan
and its log of runs.

With an output folder, every finished point is written at once as its own JSON file
(``points/00012.json``, by a :class:`PointWriter`: a killed sweep leaves whole files
only), and the tidy table and its provenance sidecar (:mod:`rotorlab.results`)
are assembled from those files.  ``resume=True`` skips the points whose files exist, so an
interrupted sweep (Ctrl-C, a killed process, a lost cluster) loses no finished point and
redoes none.  The low-level I/O (atomic writes, the lock, reading point files) is
:mod:`rotorlab._folder`, shared with :mod:`rotorlab.results`.
"""

from __future__ import annotations

import json
import os
import queue
import threading
from pathlib import Path
from typing import Any

from rotorlab._folder import (
    CASE,
    LOCK,
    PLAN,
    POINTS_FOLDER,
    SIDE_FILES,
    os_failure,
    point_path,
    read_plan,
    remove_stale_temporaries,
    write_atomic,
    write_atomic_many,
)
from rotorlab._folder import read_points as _read_points
from rotorlab.cases import dumps
from rotorlab.errors import InputError, SweepDataError
from rotorlab.runner.plan import note

__all__ = ["PointWriter", "read_points"]


def read_points(out: str | os.PathLike) -> dict[int, dict[str, Any]]:
    """Every valid finished point of the sweep folder ``out``: index -> record.

    Point files that are not valid point records (see :func:`rotorlab._folder.check_point`)
    are left out; :func:`run_sweep` with ``resume=True`` computes those points again and
    :func:`rotorlab.results.load` names them.
    """
    return _read_points(out)[0]


def make_folder(out: Path) -> None:
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {str(out)!r} is a file; give a folder", parameter="out")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise os_failure(f"--out {str(out)!r}: cannot create the folder", out, exc) from None


def prepare_folder(
    out: Path, cf: Any, points: list[dict], resume: bool, overwrite: bool
) -> tuple[dict[int, dict], bool]:
    """Create or check the sweep folder (holding its lock).

    Returns the valid finished points that belong to this sweep and whether the folder
    already held this very sweep, complete (re-running it redraws its outputs).
    """
    text = dumps(cf.data)
    remove_stale_temporaries(out)
    if (out / PLAN).exists() or (out / CASE).exists():
        if overwrite:
            _clear(out)
        else:
            return _existing(out, cf, text, points, resume)
    elif resume and any(p.name != LOCK for p in out.iterdir()):
        raise InputError(
            f"--resume: {str(out)!r} holds no rotorlab sweep ({PLAN} is missing)",
            parameter="resume",
        )
    _new_plan(out, cf, text)
    return {}, False


def _new_plan(out: Path, cf: Any, text: str, runs: list | None = None) -> None:
    try:
        (out / POINTS_FOLDER).mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise os_failure(
            f"--out {str(out)!r}: cannot create {POINTS_FOLDER}/", out / POINTS_FOLDER, exc
        ) from None
    write_atomic(out / CASE, text)
    plan = {
        "format": 1,
        "kind": cf.sweep.kind,
        "parameters": {k: list(v) for k, v in cf.sweep.parameters.items()},
        "points": cf.sweep.size,
        "runs": list(runs or []),
    }
    write_atomic(out / PLAN, json.dumps(plan, indent=1))


def _existing(
    out: Path, cf: Any, text: str, points: list[dict], resume: bool
) -> tuple[dict[int, dict], bool]:
    """The folder holds a sweep: check it against this one (see :func:`prepare_folder`)."""
    try:
        old_text = (out / CASE).read_text(encoding="utf-8")
    except OSError:
        old_text = None
    except UnicodeDecodeError:
        old_text = ""
    try:
        read_plan(out)
        plan_problem = None
    except SweepDataError as exc:
        plan_problem = exc
    good, bad = _read_points(out)
    misplaced = [i for i, rec in good.items() if i >= len(points) or rec["values"] != points[i]]
    same = old_text == text
    if not resume:
        if same and plan_problem is None and not bad and not misplaced:
            if len(good) == len(points):
                return good, True
        damage = []
        if bad:
            damage.append(f"{len(bad)} damaged point files, which --resume computes again")
        if plan_problem is not None:
            damage.append(f"a damaged {PLAN}, which --resume rebuilds from {CASE}")
        if old_text is None:
            damage.append(f"no {CASE}")
        raise InputError(
            f"{str(out)!r} already holds a sweep ({len(good)} of {len(points)} points done"
            + (f"; {'; '.join(damage)}" if damage else "")
            + ("" if same or old_text is None else
               f"; its {CASE} differs from this sweep: {_first_difference(old_text, text)}")
            + "): add --resume to continue it, --overwrite to start again, or choose "
            "another --out folder",
            parameter="out",
        )  # fmt: skip
    if old_text is None:
        raise InputError(
            f"--resume: {str(out)!r} has no readable {CASE}, so it cannot tell which sweep "
            "its points belong to; --overwrite starts again",
            parameter="resume",
        )
    if not same:
        raise InputError(
            f"--resume: the sweep in {str(out)!r} was started with another case or grid "
            f"(its {CASE} differs: {_first_difference(old_text, text)}); resume it "
            f"with the same options, or with --case {str(out / CASE)!r}",
            parameter="resume",
        )
    for i in misplaced:
        planned = points[i] if i < len(points) else "no point"
        raise InputError(
            f"--resume: the finished point {i} in {str(out)!r} has the values "
            f"{good[i]['values']}, but the grid puts {planned} there; the folder does "
            "not belong to this sweep",
            parameter="resume",
        )
    if plan_problem is not None:
        note(f"{plan_problem}: rebuilt (its log of earlier runs is lost)")
        _new_plan(out, cf, text)
    for path, problem in sorted(bad.items()):
        note(f"{str(path)!r} {problem}: --resume computes that point again")
    return good, False


def _first_difference(a: str, b: str) -> str:
    for i, (x, y) in enumerate(zip(a.splitlines(), b.splitlines(), strict=False)):
        if x != y:
            return f"line {i + 1}: {x.strip()!r} then, now {y.strip()!r}"
    return "its length"


def _clear(out: Path) -> None:
    """Remove what a sweep wrote in ``out`` (and nothing else)."""
    folder = out / POINTS_FOLDER
    try:
        if folder.is_dir():
            for p in folder.iterdir():
                if p.suffix in (".json", ".tmp"):
                    p.unlink()
        for name in (PLAN, CASE, *SIDE_FILES):
            (out / name).unlink(missing_ok=True)
        for p in out.glob("stability*.png"):
            p.unlink()
    except OSError as exc:
        raise os_failure(
            f"--overwrite: cannot remove the old sweep in {str(out)!r}", out, exc
        ) from None


def log_run(out: Path, run: dict[str, Any]) -> list[dict[str, Any]]:
    plan = read_plan(out)
    plan.setdefault("runs", []).append(run)
    write_atomic(out / PLAN, json.dumps(plan, indent=1))
    return plan["runs"]


#: most point files one group of :class:`PointWriter` writes (and fsyncs) at once
WRITE_GROUP = 64


class PointWriter:
    """Writes the finished points' files in a thread of the sweep's process, so that the
    sweep goes on computing (or collecting) while the disk syncs.

    Each point file is written as :func:`rotorlab._folder.write_atomic` writes one
    (temporary file, fsync, rename: never a partial file under its name), in order; the
    points that finished while the disk was busy are written as one group with one fsync
    of the folder (:func:`rotorlab._folder.write_atomic_many`).  :meth:`close` returns once
    every point handed to :meth:`put` is on disk.  After a failure (a full disk) nothing
    more is written, the points not written are taken out of ``records`` (the sweep then
    reports the points saved) and the error is raised by the next :meth:`put` or by
    :meth:`close`.
    """

    def __init__(self, out: Path, records: dict[int, dict]) -> None:
        self.out, self.records = out, records
        self.queue: queue.SimpleQueue = queue.SimpleQueue()
        self.unwritten: list[int] = []
        self.error: BaseException | None = None
        self.thread = threading.Thread(target=self._run, name="rotorlab-points", daemon=True)
        self.thread.start()

    def put(self, rec: dict[str, Any]) -> None:
        """Write ``rec``'s point file (soon); raises the error of an earlier write."""
        self._check()
        self.queue.put(rec)

    def close(self, check: bool = True) -> None:
        """Wait until every point put is written (or left out after a failure); raise the
        failure, if any, when ``check``."""
        self.queue.put(None)
        self.thread.join()
        if check:
            self._check()
        else:
            self._forget()

    def _check(self) -> None:
        if self.error is not None:
            self._forget()
            raise self.error

    def _forget(self) -> None:
        for index in self.unwritten:
            self.records.pop(index, None)

    def _run(self) -> None:
        done = False
        while not done:
            group = [self.queue.get()]
            while len(group) < WRITE_GROUP:
                try:
                    group.append(self.queue.get_nowait())
                except queue.Empty:
                    break
            done = group[-1] is None
            recs = [r for r in group if r is not None]
            if not recs:
                continue
            if self.error is not None:  # nothing more is written after a failure
                self.unwritten.extend(r["index"] for r in recs)
                continue
            renamed: list[Path] = []
            try:
                files = [(point_path(self.out, r["index"]), json.dumps(r)) for r in recs]
                write_atomic_many(files, renamed)
            except BaseException as exc:  # noqa: BLE001 - raised in the sweep's thread
                self.unwritten.extend(r["index"] for r in recs[len(renamed) :])
                self.error = exc
