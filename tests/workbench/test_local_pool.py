"""The local workers' schedule (issue 15 item 4): the worker held back for the sweep's own
work, the workers' exit overlapped with the table and waited for when the sweep returns
(or when it fails) -- none of which changes a number or the folder."""

from __future__ import annotations

import json
import multiprocessing as mp
import threading
import time

import pytest

from rotorlab.errors import FolderError
from rotorlab.runner import local, run_sweep, sweep
from rotorlab.runner.local import _LocalPool

#: 6 points of the k = 0 case (conftest.K0_CASE): more points than workers
MUS = [0.0, 0.1, 0.15, 0.2, 0.25, 0.3]


def _point_files(folder) -> dict[str, dict]:
    out = {}
    for path in sorted((folder / "points").glob("*.json")):
        rec = json.loads(path.read_text())
        rec.pop("elapsed")
        rec.pop("pid")
        out[path.name] = rec
    return out


def test_the_folder_does_not_depend_on_the_worker_count(tmp_path, case_file):
    """Two workers (one held back for a while, the points in the order they finish) and
    one give the same point files (name, values, every number) and the same table bytes."""
    one = run_sweep(case_file, {"mu": MUS}, out=tmp_path / "w1", workers=1, progress=False)
    two = run_sweep(case_file, {"mu": MUS}, out=tmp_path / "w2", workers=2, progress=False)
    files = _point_files(tmp_path / "w1")
    assert list(files) == [f"{i:05d}.json" for i in range(len(MUS))]
    assert files == _point_files(tmp_path / "w2")
    for name in ("results.csv",):
        assert (tmp_path / "w1" / name).read_bytes() == (tmp_path / "w2" / name).read_bytes()
    assert [r["index"] for r in one.records] == [r["index"] for r in two.records]
    assert [r["values"]["mu"] for r in two.records] == MUS
    assert len({r["pid"] for r in two.records}) == 2


def test_the_workers_are_gone_when_the_sweep_returns(tmp_path, case_file):
    """The workers exit while the table is written (_LocalPool.release); the sweep waits
    for them before it returns."""
    run_sweep(case_file, {"mu": MUS}, out=tmp_path / "s", workers=2, progress=False)
    assert mp.active_children() == []


def test_the_workers_end_when_the_sweep_fails_after_they_started(tmp_path, case_file, monkeypatch):
    """The workers compute while this process makes the provenance; a failure then (here:
    a disk error as the point files are opened) ends them, and the error is the sweep's."""
    started = []
    real = _LocalPool.__init__

    def init(self, *args, **kwargs):
        real(self, *args, **kwargs)
        started.append(self)

    def fail(*args, **kwargs):
        assert started, "the workers start before the point files are written"
        raise FolderError("no space left on device")

    monkeypatch.setattr(_LocalPool, "__init__", init)
    monkeypatch.setattr(sweep, "PointWriter", fail)
    with pytest.raises(FolderError, match="no space"):
        run_sweep(case_file, {"mu": MUS}, out=tmp_path / "s", workers=2, progress=False)
    assert mp.active_children() == []


def test_a_signal_while_the_workers_are_forked_ends_them(tmp_path, case_file, monkeypatch):
    """SIGINT just after the fork, before the sweep holds the pool (here: as
    _LocalPool.__init__ unfreezes the objects it froze for the fork): the sweep raises
    SweepInterrupted and ends its workers, the held one included (it used to wait for its
    gate for ever, and the sweep's exit for it: a hung ``rotorlab sweep``, seen once in
    test_faults_process's SIGINT-at-the-fork case)."""
    import gc
    import os
    import signal

    real = gc.unfreeze

    def unfreeze() -> None:
        os.kill(os.getpid(), signal.SIGINT)  # handled at the next bytecode of this thread
        real()

    monkeypatch.setattr(local.gc, "unfreeze", unfreeze)
    monkeypatch.setattr(local, "available_cpus", lambda: 2)
    monkeypatch.setattr(sweep, "available_cpus", lambda: 2)  # one worker held
    with pytest.raises(sweep.SweepInterrupted):
        run_sweep(case_file, {"mu": MUS}, out=tmp_path / "s", workers=2, progress=False)
    assert mp.active_children() == []


def test_a_held_worker_takes_no_point_before_it_may_go(case_file):
    """With one worker held (the sweep's own work still running), every point is computed
    by the other; once released (or stopped) the pool ends without waiting for go()."""
    from rotorlab.runner import plan_sweep

    cf = plan_sweep(case_file, {"mu": MUS})
    items = [
        {"index": i, "kind": "stability", "case": cf.data, "values": v}
        for i, v in enumerate(cf.sweep.points())
    ]
    pool = _LocalPool(2, None, warm=items[0], held=1)
    try:
        pool.submit(items)
        recs = list(pool.records())
        assert len(recs) == len(items)
        assert len({r["pid"] for r in recs}) == 1
        pool.release()  # the held worker is let go, reads its exit request and ends
        pool.close()
    finally:
        pool.stop()
    assert mp.active_children() == []


def test_the_held_worker_goes_when_the_sweeps_own_work_is_done(tmp_path, case_file, monkeypatch):
    """In a sweep, the held worker goes once the provenance is made: both workers compute."""
    made = threading.Event()
    real = sweep._Provenance.start

    def start(self, then=None):
        def after():
            made.set()
            if then is not None:
                then()

        real(self, then=after)

    monkeypatch.setattr(sweep._Provenance, "start", start)
    monkeypatch.setattr(local, "available_cpus", lambda: 2)
    monkeypatch.setattr(sweep, "available_cpus", lambda: 2)
    res = run_sweep(case_file, {"mu": MUS * 2}, workers=2, progress=False)
    assert made.is_set()
    assert len({r["pid"] for r in res.records}) == 2


def test_starved_is_a_running_thread_without_its_share_of_a_core(case_file):
    """_Provenance.starved: a thread that waits (no CPU) for more than STARVED_AFTER s is
    starved; an ended thread never is."""
    from rotorlab.runner import plan_sweep

    prov = sweep._Provenance(plan_sweep(case_file, {"mu": MUS}), None)
    hold = threading.Event()
    prov.thread = threading.Thread(target=hold.wait, daemon=True)
    prov.begun = time.perf_counter()
    prov.thread.start()
    assert not prov.starved()  # too early to tell
    time.sleep(prov.STARVED_AFTER * 1.5)
    assert prov.starved()
    hold.set()
    prov.thread.join()
    assert not prov.starved()
