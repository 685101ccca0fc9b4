"""Running a sweep: :func:`run_sweep` -- the plan, the folder, the points on an executor,
the table.

The executor is the sweep's own process (``workers=1``), local worker processes
(:mod:`rotorlab.runner.local`, the default) or a Dask cluster
(:mod:`rotorlab.runner.cluster`).  Each finished point is written to the folder at once;
SIGINT, SIGTERM and SIGHUP stop the sweep after the point being written, end the workers
and raise :class:`SweepInterrupted`; every run (or resume) is logged in the folder's plan.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from rotorlab import results as _results
from rotorlab._checks import check_int
from rotorlab._folder import PLAN, FolderLock, critical, defer_or_run
from rotorlab._threads import with_limited_blas
from rotorlab.errors import ClusterError, FolderError, InputError, SweepDataError
from rotorlab.runner.cluster import _DaskPool, _scheduler_address
from rotorlab.runner.folder import PointWriter, log_run, make_folder, prepare_folder
from rotorlab.runner.local import _LocalPool, _serial, available_cpus
from rotorlab.runner.plan import note, plan_sweep
from rotorlab.runner.tracking import track_records

__all__ = ["SweepInterrupted", "run_sweep"]


class SweepInterrupted(KeyboardInterrupt):
    """The sweep was stopped by a signal (SIGINT, i.e. Ctrl-C, SIGTERM or SIGHUP) after
    its finished points were saved and its worker processes ended; ``signum`` is the
    signal's number (the command exits with status 128 + signum)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = int(signum)


_SIGNALS = tuple(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name)
)


@contextmanager
def _signals_interrupt() -> Iterator[None]:
    """SIGINT, SIGTERM and SIGHUP raise :class:`SweepInterrupted` in the sweep (in the
    main thread only: elsewhere Python cannot install handlers), deferred past a file
    being written in that thread (:func:`rotorlab._folder.critical`; the point files are
    written by another thread, which the sweep lets finish before it stops); the previous
    handlers are restored afterwards."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: Any) -> None:
        def fire() -> None:
            raise SweepInterrupted(signum)

        defer_or_run(fire)

    old = {}
    try:
        for s in _SIGNALS:
            old[s] = signal.signal(s, handler)
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


@with_limited_blas
def run_sweep(
    case: Any = "soft-inplane",
    parameters: dict[str, Any] | None = None,
    *,
    kind: str | None = None,
    out: str | os.PathLike | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    resume: bool = False,
    overwrite: bool = False,
    progress: bool = True,
    max_points: int | None = None,
    command: list[str] | None = None,
) -> Any:
    """Run a sweep of a case over one or more parameters.

    Parameters
    ----------
    case : str, path, CaseFile, Analysis, RotorCase or dict
        A shipped case name, a ``.toml`` case file, an :class:`~rotorlab.analysis.Analysis`
        built in Python (its case and its settings, written to the sweep's case file and
        read back identically), or a case built in Python (with the default settings).
    parameters : dict, optional
        Parameter name -> values (list, ``"START:STOP:STEP"`` or ``{"start", "stop",
        "step"}``); several make a grid (Cartesian product, the last varying fastest).
        Names: any flat case parameter (``mu``, ``C_W``, ``damping_lag``, ``cd0``,
        ``lock_number`` ...) and ``flap_frequency``, ``lag_frequency``,
        ``torsion_frequency`` (the blade rebuilt from target rotating frequencies).
        Default: the case file's ``[sweep]``.
    kind : {"stability", "response", "trim", "modes"}, optional
        What each point computes (default: the case file's ``sweep.kind``).
    out : path, optional
        Folder for the per-point files, ``results.csv`` and ``results.json``; without
        it nothing is written and nothing can be resumed.  One sweep at a time holds a
        folder (a second one is refused while the first runs).  A folder that already
        holds this very sweep, complete, is not computed again: its table and sidecar are
        rewritten from its point files.
    workers : int, optional
        Local worker processes (default: the CPUs available); never more than the points
        to compute or the CPUs available (a larger request is reduced, with a
        :class:`~rotorlab.errors.RotorlabWarning`); 1 computes in this process.
    scheduler : str, optional
        Address of a Dask ``distributed`` scheduler (``tcp://host:8786``); the points
        run on its workers (which must have rotorlab installed).
    resume : bool
        Continue the sweep in ``out``: finished points are kept, not recomputed; a point
        file that is damaged (not a valid point record) is computed again and a damaged
        ``sweep.json`` rebuilt, each with a warning.
    overwrite : bool
        Discard a sweep already in ``out`` and start again.
    progress : bool
        Show a progress bar (tqdm, on stderr).
    max_points : int, optional
        Refuse a grid larger than this before any work.
    command : list of str, optional
        The command line, recorded in the provenance.

    Returns
    -------
    rotorlab.results.Results
        The tidy table, the per-point records and the provenance.

    Raises
    ------
    InputError
        Bad case, parameters, folder or options -- all before any point is computed.
    FolderError
        The folder cannot be written (full disk, read-only) or another sweep holds it;
        the points finished before are kept.
    SweepInterrupted
        SIGINT (Ctrl-C), SIGTERM or SIGHUP: raised after the worker processes have ended
        and the finished points are saved (resume with ``resume=True``); a
        ``KeyboardInterrupt``.

    Notes
    -----
    Worker processes never outlive the sweep: they end with it whatever ends it (a
    signal, an error, SIGKILL of the sweep: on Linux the kernel kills them,
    ``PR_SET_PDEATHSIG``).
    """
    workers, scheduler = _check_options(workers, scheduler, resume, overwrite, out)
    with _signals_interrupt():
        cf = plan_sweep(case, parameters, kind=kind, max_points=max_points)
        out_path = Path(out) if out is not None else None
        if out_path is None:
            return _execute(cf, None, None, workers, scheduler, False, False, progress, command)
        make_folder(out_path)
        with FolderLock(out_path, command) as lock:
            return _execute(
                cf, out_path, lock, workers, scheduler, resume, overwrite, progress, command
            )


def _check_options(
    workers: Any, scheduler: Any, resume: bool, overwrite: bool, out: Any
) -> tuple[int | None, str | None]:
    """The options of :func:`run_sweep` that need no case (InputError naming a bad one);
    returns ``workers`` as an int and ``scheduler`` as ``SCHEME://HOST:PORT``."""
    if workers is not None:
        workers = check_int("workers", workers, minimum=1)
    if scheduler is not None and (not isinstance(scheduler, str) or not scheduler.strip()):
        raise InputError(
            f"scheduler must be an address such as tcp://127.0.0.1:8786, got {scheduler!r}",
            parameter="scheduler",
        )
    if scheduler is not None:
        scheduler = _scheduler_address(scheduler)
    if resume and overwrite:
        raise InputError("resume and overwrite exclude each other", parameter="resume")
    if resume and out is None:
        raise InputError(
            "resume needs the output folder of the sweep (--out DIR)", parameter="resume"
        )
    return workers, scheduler


def _execute(
    cf: Any,
    out_path: Path | None,
    lock: FolderLock | None,
    workers: int | None,
    scheduler: str | None,
    resume: bool,
    overwrite: bool,
    progress: bool,
    command: list[str] | None,
) -> Any:
    """The body of :func:`run_sweep` (the folder, if any, locked): the points to do, on
    their executor, logged as a run of the folder; then the results (local workers are
    waited for last: they exit while the table is written)."""
    points = cf.sweep.points()
    done: dict[int, dict] = {}
    complete = False
    if out_path is not None:
        done, complete = prepare_folder(out_path, cf, points, resume, overwrite)
    todo = [
        {"index": i, "kind": cf.sweep.kind, "case": cf.data, "values": values}
        for i, values in enumerate(points)
        if i not in done
    ]
    mode, n_workers = _executor(workers, scheduler, len(todo), complete)
    prov = _Provenance(cf, command)
    pool = None
    try:
        if mode == "processes":
            # a signal while the workers are forked is raised once `pool` holds them, so
            # that they are ended (else a held worker, never let go, kept the sweep's exit
            # waiting for it: a SIGINT just after the fork hung `rotorlab sweep`)
            with critical():
                pool = _local_pool(n_workers, lock.fd if lock is not None else None, todo)
            prov.start(then=pool.go)  # after the fork; a held worker goes when it is made
        return _run_points(
            cf, todo, mode, n_workers, pool, scheduler, out_path, done, complete, points,
            progress, command, prov,
        )  # fmt: skip
    except BaseException:
        if pool is not None:
            pool.stop()
        raise
    finally:
        if pool is not None:
            pool.close()  # the workers exited while the table was written


def _local_pool(n_workers: int, fd: int | None, todo: list[dict]) -> _LocalPool:
    """The local workers for ``todo``, forked warm from its first point; where they take
    every CPU, one waits for this process's own work (:class:`_LocalPool`)."""
    held = 1 if n_workers >= available_cpus() and len(todo) > n_workers else 0
    return _LocalPool(n_workers, fd, warm=todo[0], held=held)


def _run_points(
    cf: Any,
    todo: list[dict],
    mode: str,
    n_workers: int,
    pool: _LocalPool | None,
    scheduler: str | None,
    out_path: Path | None,
    done: dict[int, dict],
    complete: bool,
    points: list[dict],
    progress: bool,
    command: list[str] | None,
    prov: _Provenance,
) -> Any:
    """The points of ``todo`` on their executor (``pool``: the local workers), logged as a
    run of the folder; then the results."""
    records = dict(done)
    started = time.time()
    stopped: str | None = None
    runs: list[dict[str, Any]] = []
    try:
        bar = (len(points), progress and not complete)
        _compute(todo, mode, pool, scheduler, out_path, records, bar, prov)
    except SweepInterrupted as exc:
        stopped = signal.Signals(exc.signum).name
        raise
    except (ClusterError, FolderError) as exc:
        stopped = type(exc).__name__
        if out_path is None:
            raise
        raise type(exc)(
            f"{exc}; the {len(records)} finished points are saved in {str(out_path)!r}: run "
            "the sweep again with --resume to compute the rest",
            **exc.diagnostics,
        ) from None
    except KeyboardInterrupt:
        stopped = "SIGINT"
        raise
    except BaseException as exc:
        stopped = type(exc).__name__
        raise
    finally:
        if out_path is not None and (out_path / PLAN).exists():
            run = {
                "started": _iso(started),
                "finished": _iso(time.time()),
                "wall_time_s": round(time.time() - started, 3),
                "computed": len(records) - len(done),
                "skipped": len(done),
                "executor": mode,
                "workers": n_workers if mode == "processes" else (1 if mode == "serial" else None),
                "scheduler": scheduler,
                "interrupted": stopped is not None,
                "stopped_by": stopped,
                "command": list(command) if command is not None else None,
            }
            try:
                runs = log_run(out_path, run)
            except (FolderError, SweepDataError):
                if stopped is None:
                    raise
    return _results_of(cf, records, prov.result(runs), out_path)


def _executor(
    workers: int | None, scheduler: str | None, todo: int, complete: bool
) -> tuple[str, int]:
    """(mode, local workers) for ``todo`` points: ``"dask"``, ``"processes"``,
    ``"serial"`` or ``"none"`` (the folder held this very sweep, complete)."""
    cpus = available_cpus()
    wanted = workers if workers is not None else cpus
    n_workers = max(1, min(wanted, cpus, todo))
    if workers is not None and workers > cpus and todo > cpus:
        note(
            f"workers = {workers} asks for more processes than the {cpus} CPUs available; "
            f"the sweep uses {cpus}"
        )
    mode = "dask" if scheduler else ("serial" if n_workers == 1 or todo <= 1 else "processes")
    return ("none" if complete else mode), n_workers


def _compute(
    todo: list[dict],
    mode: str,
    local: _LocalPool | None,
    scheduler: str | None,
    out_path: Path | None,
    records: dict[int, dict],
    bar: tuple[int, bool],
    prov: _Provenance,
) -> None:
    """The points of ``todo`` on their executor (``local``: the local workers, started),
    each put in ``records`` and written to the folder (if any: by a
    :class:`~rotorlab.runner.folder.PointWriter`) as it finishes; the executor's workers
    end (the local ones are let go: :meth:`_LocalPool.release`, waited for by the caller),
    and the finished points reach the disk, whatever ends this.  While workers elsewhere
    compute, this process makes the provenance (``prov``)."""
    progress = None
    pool: Any = None
    writer = None
    try:
        if mode == "dask":
            pool = _DaskPool(todo, scheduler)
            stream = pool.records()
        elif mode == "processes" and local is not None:
            pool = local
            pool.submit(todo)
            stream = pool.records()
        else:
            stream = _serial(todo)
        progress = _progress_bar(bar[0], len(records), bar[1])
        if pool is not None and todo:
            # after the fork: the workers compute, this process makes the provenance
            prov.start(then=getattr(pool, "go", None))
        if out_path is not None and todo:
            writer = PointWriter(out_path, records)  # threads after the fork, too
        # a worker held back (_LocalPool) goes when this process's own work is done, or
        # when that work turns out to have no core of its own (a loaded machine), or when
        # the other workers alone would leave it nothing but the last points
        held = pool if pool is local and pool is not None and pool.gate is not None else None
        left = len(todo)
        for rec in stream:
            if writer is not None:
                writer.put(rec)  # raises the failure of an earlier point's file
            records[rec["index"]] = rec
            left -= 1
            if held is not None and (left <= held.workers or prov.starved()):
                held.go()
                held = None
            if progress is not None:
                progress.update(1)
                if rec["status"] != "ok":
                    progress.set_postfix_str(
                        f"{sum(r['status'] != 'ok' for r in records.values())} failed"
                    )
        if pool is local and pool is not None:
            pool.release()  # the workers exit while the last point files are synced
            pool = None
        if writer is not None:
            writer.close()  # every point on disk (or the error of the one that is not)
            writer = None
        if pool is not None:
            pool.close()
            pool = None
    finally:
        if pool is not None:
            pool.stop()
        if writer is not None:
            writer.close(check=False)  # the finished points reach the disk
        if progress is not None:
            progress.close()


class _Provenance:
    """A sweep's provenance (:func:`rotorlab.results.provenance`: the plugin scan, the
    versions, the git revision; about 0.03 s of CPU -- the table needs no pandas, which
    this thread used to import too).  Made in a thread of this process while worker
    processes or a cluster compute the points (:meth:`start`), else when the points are
    done (:meth:`result`)."""

    #: :meth:`starved`: below this share of a core, after at least STARVED_AFTER seconds
    STARVED_SHARE, STARVED_AFTER = 0.5, 0.1

    def __init__(self, cf: Any, command: list[str] | None) -> None:
        self.cf, self.command = cf, command
        self.thread: threading.Thread | None = None
        self.value: dict[str, Any] | None = None
        self.begun = 0.0

    def start(self, then: Callable[[], None] | None = None) -> None:
        """Make the provenance in a thread (once), then call ``then``."""
        if self.thread is not None:
            return

        def make() -> None:
            try:
                self.value = _results.provenance(self.cf, command=self.command)
            except Exception:  # noqa: BLE001 - result() makes it again and raises there
                self.value = None
            finally:
                if then is not None:
                    then()

        self.thread = threading.Thread(target=make, name="rotorlab-provenance", daemon=True)
        self.begun = time.perf_counter()
        self.thread.start()

    def starved(self) -> bool:
        """Whether the thread, still running, has had less than :data:`STARVED_SHARE` of a
        core since it began (after :data:`STARVED_AFTER` s): other work takes the cores,
        so a worker held back for it (:class:`~rotorlab.runner.local._LocalPool`) would
        only give the sweep a smaller share of the machine."""
        wall = time.perf_counter() - self.begun
        if self.thread is None or wall < self.STARVED_AFTER or not self.thread.is_alive():
            return False
        try:  # the thread's time on a CPU, ns (Linux); an ended thread has no file
            with open(f"/proc/self/task/{self.thread.native_id}/schedstat") as fh:
                cpu = 1e-9 * int(fh.read().split()[0])
        except (OSError, ValueError, IndexError):  # elsewhere: never starved
            return False
        return cpu < self.STARVED_SHARE * wall

    def result(self, runs: list[dict[str, Any]]) -> dict[str, Any]:
        """The provenance, with the folder's log of ``runs``."""
        if self.thread is not None:
            self.thread.join()
        prov = self.value
        if prov is None:
            prov = _results.provenance(self.cf, command=self.command)
        prov["runs"] = list(runs)
        return prov


def _results_of(
    cf: Any, records: dict[int, dict], prov: dict[str, Any], out_path: Path | None
) -> Any:
    """The :class:`rotorlab.results.Results` of the finished points (saved to the folder,
    if any): the tidy table with tracked mode labels, and the provenance ``prov``."""
    ordered = [records[i] for i in sorted(records)]
    if cf.sweep.kind == "stability":
        # tracking relabels the rows: copies of them (the records keep the points' own
        # labels, as their files do); the rest of a record (its vectors) is only read
        ordered = [{**rec, "rows": [dict(row) for row in rec["rows"]]} for rec in ordered]
        prov["mode_tracking"] = {
            "method": "MAC of the Floquet eigenvectors at psi = 0, along "
            f"{list(cf.sweep.parameters)[0]!r}",
            "relabelled": track_records(ordered, list(cf.sweep.parameters)),
        }
    # the table (a DataFrame) is built from the records on first use: the folder is
    # written from the rows, without pandas (issue 15: ~0.3 s of this process's CPU)
    res = _results.Results(
        kind=cf.sweep.kind,
        parameters=list(cf.sweep.parameters),
        provenance=prov,
        records=ordered,
        directory=out_path,
    )
    if out_path is not None:
        _results.save(res, out_path)
    return res


def _iso(t: float) -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%S%z", time.localtime(t))


def _progress_bar(total: int, initial: int, enabled: bool) -> Any:
    if not enabled:
        return None
    from tqdm import tqdm  # start-up: tqdm (~50 ms) only when a bar is shown

    return tqdm(
        total=total,
        initial=initial,
        desc="sweep",
        unit="point",
        file=sys.stderr,
        dynamic_ncols=True,
        mininterval=0.2,
    )
