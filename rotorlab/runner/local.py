"""Local worker processes for a sweep's points, and the sweep's own process for one.

Workers are forked from the sweep when it has one thread (they inherit its imports and,
after :func:`rotorlab.runner.points._warm`, the blade's modes and structural tensors), else
started by a fork server that imports rotorlab once.  A worker never outlives the sweep
(:func:`_die_with_sweep`), ignores Ctrl-C (the sweep handles it and ends the workers), and
runs one BLAS thread.

The schedule of 2 workers on 2 cores (issue 15 item 4): the sweep's own work while the
workers compute -- the provenance (the plugin scan, the versions, two git commands: ~0.03 s
of CPU, 0.03-0.05 s of wall; until session 5 also the pandas import, ~0.3 s, which the
sweep no longer does) -- runs beside one worker while the other waits for it
(:class:`_LocalPool`), so that two things share the two cores instead of three; and the
workers exit while the sweep writes its table (:meth:`_LocalPool.release`) instead of
before.  Without pandas the hold is short, and was measured again (the 21-point paper
sweep through ``run_sweep`` with a folder, a fresh process each, held and not held in
turn, medians; 2026-12-21 on the shared machine): held 0.36, 0.59, 0.56 s against not
held 0.39, 0.62, 0.65 s in runs of 5, 9 and 15 pairs -- kept.  The points are taken in
grid order: their cost hardly depends on mu (best of 3 in one process, mu = 0 ... 0.4:
36-47 ms, no trend), so no order balances the last point better.
"""

from __future__ import annotations

import ctypes
import gc
import multiprocessing as mp
import os
import select
import signal
import sys
import threading
import time
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from rotorlab._threads import available_cpus, limit_process
from rotorlab.errors import RotorlabError
from rotorlab.runner.points import _warm, compute_point

__all__ = ["available_cpus"]


def _serial(items: list[dict]) -> Iterator[dict]:
    for item in items:
        yield compute_point(item)


#: modules the fork server imports once, so that a new worker starts warm
_PRELOAD = [
    "rotorlab.runner",
    "rotorlab.cases",
    "rotorlab.analysis",
    "rotorlab.models",
    "rotorlab.trim",
    "rotorlab.equations.assembly",
    "rotorlab.periodic",
    "rotorlab.blade",
    "rotorlab.inflow",
]


def _mp_context() -> Any:
    """fork when this process has one thread (fast: the workers inherit the imports, and
    forking is safe without other threads); else a fork server that imports rotorlab once."""
    methods = mp.get_all_start_methods()
    if "fork" in methods and threading.active_count() == 1:
        return mp.get_context("fork")
    if "forkserver" in methods:
        ctx = mp.get_context("forkserver")
        ctx.set_forkserver_preload(_PRELOAD)
        return ctx
    return mp.get_context("spawn")  # pragma: no cover - platforms without fork


#: ``prctl`` option: the signal a process gets when its parent dies (linux/prctl.h)
_PR_SET_PDEATHSIG = 1


def _die_with_sweep(sweep: int, forked: bool) -> None:
    """End this worker process when the sweep ``sweep`` (a pid) ends, however it ends
    (SIGKILL included).

    A worker forked by the sweep (``forked``) asks the kernel for SIGKILL when its parent
    dies (Linux, ``prctl(PR_SET_PDEATHSIG)``).  A worker started by a fork server has the
    fork server as its parent, and the fork server lives as long as any of its workers
    does (each holds the server's "alive" pipe), so the worker watches the sweep itself:
    a daemon thread waits on a pidfd of the sweep (Linux >= 5.3; elsewhere it polls the
    pid twice a second) and ends the worker when the sweep is gone -- then the fork server
    sees its pipe close and ends too.  If the sweep died before any of this was armed,
    the worker ends at once.
    """
    armed = False
    if forked and sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            armed = libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):  # pragma: no cover - no prctl in this libc
            armed = False
    if forked and os.getppid() != sweep:
        os._exit(1)  # the sweep died before the death signal was armed
    if armed:
        return
    wait = _pidfd_waiter(sweep)
    threading.Thread(target=wait, name="rotorlab-sweep-watch", daemon=True).start()


def _pidfd_waiter(pid: int) -> Any:
    """A function that returns -- by ending this process -- once process ``pid`` ended."""
    try:
        fd = os.pidfd_open(pid)
    except ProcessLookupError:
        os._exit(1)
    except (AttributeError, OSError):  # pragma: no cover - no pidfd: poll the pid
        fd = None

    def wait() -> None:
        if fd is not None:
            poller = select.poll()
            poller.register(fd, select.POLLIN)
            while not poller.poll():  # pragma: no cover - returns when pid ends
                pass
        else:  # pragma: no cover - platforms without pidfd
            while True:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                except PermissionError:
                    pass
                time.sleep(0.5)
        os._exit(1)

    return wait


def _worker_init(
    sweep: int,
    forked: bool,
    close_fds: tuple[int, ...] = (),
    gate: tuple[Any, Any, int] | None = None,
) -> None:
    """Set up a worker process: it dies with the sweep (:func:`_die_with_sweep`); it
    ignores SIGINT (Ctrl-C reaches the whole process group: the sweep handles it and ends
    the workers); it closes its inherited copy of the folder lock's descriptor (so that
    only the sweep holds the lock); one BLAS thread for the whole process (the workers
    already use every core, and the small matrices of a point are slower with a
    multi-threaded BLAS: rotorlab._threads.limit_process).  With a ``gate`` (event,
    counter, workers that go at once) the workers that come later than the first ones
    wait for the event before their first point (:class:`_LocalPool`)."""
    _die_with_sweep(sweep, forked)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for fd in close_fds:
        try:
            os.close(fd)
        except OSError:
            pass
    limit_process()
    if gate is not None:
        event, started, first = gate
        with started.get_lock():
            started.value += 1
            later = started.value > first
        if later:
            event.wait()


class _LocalPool:
    """Local worker processes for the points: started (:meth:`__init__`), then given the
    points (:meth:`submit`), their records collected (:meth:`records`), let go once the
    last record is in (:meth:`release`) and waited for (:meth:`close`); :meth:`stop` ends
    them at once."""

    def __init__(
        self, workers: int, lock_fd: int | None, warm: dict | None = None, held: int = 0
    ) -> None:
        """Start ``workers`` processes now, forked warm (:func:`_warm` of the work item
        ``warm`` first) where they are forked; ``held`` of them wait for :meth:`go` before
        their first point.

        The sweep's process has work of its own while the workers compute -- the
        provenance (:class:`rotorlab.runner.sweep._Provenance`, 0.03-0.05 s) -- and where
        the workers already take every core, three things would share two cores.  So one
        worker waits for it (``held``), and the cores run two things at a time (issue 15;
        measured in the module's docstring)."""
        ctx = _mp_context()
        fork = ctx.get_start_method() == "fork"
        if fork and warm is not None:
            _warm(warm)  # the forked workers start warm (issue 15)
        self.workers = workers
        self.gate = ctx.Event() if held > 0 else None
        gate = (self.gate, ctx.Value("i", 0), workers - held) if self.gate is not None else None
        self.pool = ProcessPoolExecutor(
            max_workers=workers,
            mp_context=ctx,
            initializer=_worker_init,
            initargs=(
                os.getpid(),
                fork,
                (lock_fd,) if fork and lock_fd is not None else (),
                gate,
            ),
        )
        # the executor forks all its workers at the first submit: a no-op task starts
        # them now, before any other thread of this process exists (a fork then sees one
        # thread: the provenance's thread starts after this).  Around the fork the objects
        # alive now are frozen (gc.freeze, as its documentation advises before a fork): a
        # worker's garbage collections then leave them alone, instead of writing to every
        # inherited page (a full collection in a worker: 3558 copy-on-write page faults
        # without, 82 with); this process unfreezes them at once
        gc.freeze()
        try:
            self.pool.submit(int)
        finally:
            gc.unfreeze()
        self.futures: list[Any] = []
        self.procs: list[Any] = []
        self.manager: threading.Thread | None = None

    def submit(self, items: list[dict]) -> None:
        """Queue every point now."""
        self.futures = [self.pool.submit(compute_point, item) for item in items]

    def records(self) -> Iterator[dict]:
        for fut in as_completed(self.futures):
            try:
                yield fut.result()
            except BrokenProcessPool:
                raise RotorlabError(
                    "a worker process died (killed or out of memory); the finished points "
                    "are saved: run the sweep again with --resume"
                ) from None

    def go(self) -> None:
        """Let the held workers start (the sweep's own work is done, or the sweep ends)."""
        if self.gate is not None:
            self.gate.set()

    def _processes(self) -> list[Any]:
        return list((getattr(self.pool, "_processes", None) or {}).values())

    def release(self) -> None:
        """Every record is in: tell the workers to exit, without waiting for them (they
        exit while the sweep writes its last files; :meth:`close` waits)."""
        self.go()  # a held worker reads its exit request only once it goes
        self.procs = self._processes()
        self.manager = getattr(self.pool, "_executor_manager_thread", None)
        self.pool.shutdown(wait=False)  # the executor's thread sends the exit requests

    def stop(self) -> None:
        """End the workers now (a point in progress is lost; it is computed again on
        resume) and wait for them to be gone."""
        procs = self.procs or self._processes()
        self.pool.shutdown(wait=False, cancel_futures=True)
        self.go()
        for p in procs:
            if p.is_alive():
                p.kill()
        for p in procs:
            p.join(timeout=10)

    def close(self) -> None:
        """Wait until the workers have exited."""
        procs = self.procs or self._processes()
        self.go()
        self.pool.shutdown(wait=True)
        if self.manager is not None:  # released: the executor's thread joins the workers
            self.manager.join()
        for p in procs:
            p.join()
