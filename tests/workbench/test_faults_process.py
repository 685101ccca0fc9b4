"""Faults of a sweep's process life, with real processes and real signals.

A sweep (``rotorlab sweep`` or :func:`rotorlab.runner.run_sweep` in a child
Python) is started with worker processes and killed by a drawn signal -- SIGINT (Ctrl-C),
SIGTERM (what ``timeout`` and batch schedulers send), SIGHUP (a closed terminal) or SIGKILL
-- at a drawn moment, with the workers forked or started by a fork server.  Each case must
end with

* no process of the sweep's tree left running (workers, fork server, resource tracker):
  every one has exited within a few seconds (a zombie waiting for PID 1 to reap it has
  exited);
* the exit status 128 + signal (the command) or death by the signal (SIGKILL);
* only whole, valid point files (:func:`rotorlab._folder.check_point`) and, except after
  SIGKILL, no temporary file;
* a resumed sweep that computes exactly the points not on disk and gives the table of an
  uninterrupted sweep (a check of the machinery, not of the physics: both run the same
  Analysis).

Also: the worker count is bounded by the points and the CPUs; one sweep per folder at a
time (a second is refused while the first runs, and may start once the first was killed).

Size: ``ROTORLAB_FAULT_EXAMPLES`` drawn kill cases (default 4: one per signal, what CI runs;
each starts a fresh Python, ~5-10 s on the shared 2-core machine), drawn over the moment
of the kill and the launcher; the larger run recorded in
``docs/validation/robustness.md`` is::

    ROTORLAB_FAULT_EXAMPLES=40 python -m pytest tests/workbench/test_faults_process.py -s
"""

from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import warnings
from collections import Counter
from pathlib import Path

import pandas as pd
import pytest

from rotorlab._folder import check_point
from rotorlab.errors import FolderError, RotorlabWarning
from rotorlab.runner import run_sweep

pytestmark = pytest.mark.skipif(
    not sys.platform.startswith("linux"), reason="reads the process tree from /proc"
)

EXAMPLES = int(os.environ.get("ROTORLAB_FAULT_EXAMPLES", "4"))
#: long enough that every moment below falls inside the sweep: without pandas in the
#: sweep's process (issue 15) 6 points ended within 0.2 s of the workers' start; with the
#: cheaper points of session 6 (a point ~11-16 ms, the command's BLAS limited from its
#: start) 11 points ended ~0.1 s after it, and a SIGKILL sent at (0 points, 0.1 s) found
#: the command exiting with status 0 (fresh-clone CI of 0186ab5).  41 points: the latest
#: moment, (2 points, 0.1 s), leaves ~25 points (~0.2 s) to compute on the fastest machine
MUS = [round(0.01 * i, 2) for i in range(41)]
GRID = {"mu": MUS}
KILLS: Counter = Counter()
EXE = shutil.which("rotorlab")
SIGNALS = ("SIGINT", "SIGTERM", "SIGHUP", "SIGKILL")
LAUNCHERS = ("command", "run_sweep, fork", "run_sweep, fork server")
#: when the signal is sent: once this many point files exist, plus this many seconds
MOMENTS = ((0, 0.0), (0, 0.1), (1, 0.0), (2, 0.1), (4, 0.0))


def _kill_cases(n: int) -> list[tuple[str, str, tuple[int, float]]]:
    """``n`` cases drawn (seeded) from every signal x launcher x moment; each run of four
    covers the four signals, and the first three the three launchers."""
    rng = random.Random(14)
    cases = []
    for i in range(n):
        sig = SIGNALS[i % 4]
        launcher = LAUNCHERS[i % 3] if i < 4 else rng.choice(LAUNCHERS)
        moment = MOMENTS[(i * 2) % len(MOMENTS)] if i < 4 else rng.choice(MOMENTS)
        cases.append((sig, launcher, moment))
    return cases


_SCRIPT = f"""
import sys, threading, time
if sys.argv[3] == "forkserver":
    # a second thread makes the runner start its workers from a fork server
    threading.Thread(target=time.sleep, args=(1e6,), daemon=True).start()
from rotorlab.runner import run_sweep
try:
    run_sweep(sys.argv[1], {{"mu": {MUS!r}}}, kind="stability", out=sys.argv[2], workers=2,
              progress=False)
except KeyboardInterrupt as exc:
    sys.exit(128 + getattr(exc, "signum", 2))
"""


def _children() -> dict[int, list[int]]:
    """ppid -> pids of every process, from /proc."""
    tree: dict[int, list[int]] = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            stat = Path(f"/proc/{d}/stat").read_text()
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        tree.setdefault(ppid, []).append(int(d))
    return tree


def _descendants(pid: int) -> set[int]:
    tree, out, todo = _children(), set(), [pid]
    while todo:
        for c in tree.get(todo.pop(), []):
            if c not in out:
                out.add(c)
                todo.append(c)
    return out


def _running(pid: int) -> bool:
    """The process exists and has not exited (a zombie has exited)."""
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    state = next(line.split()[1] for line in status.splitlines() if line.startswith("State:"))
    return state not in ("Z", "X")


def _start(case: Path, out: Path, start: str, command: bool) -> subprocess.Popen:
    if command and EXE:
        argv = [EXE, "sweep", "--case", str(case), "--mu", ",".join(map(str, MUS)),
                "--out", str(out), "--workers", "2", "--no-progress", "--no-plot"]  # fmt: skip
    else:
        argv = [sys.executable, "-c", _SCRIPT, str(case), str(out), start]
    return subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def _wait_for_workers(proc: subprocess.Popen, n: int, timeout: float = 120.0) -> set[int]:
    """The sweep's descendants once ``n`` worker processes run its points (the fork
    server and the resource tracker are helpers, not workers)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        tree = _children()
        helpers = {p for p in tree.get(proc.pid, []) if "multiprocessing" in _cmdline(p)}
        workers = [p for p in tree.get(proc.pid, []) if p not in helpers]
        workers += [w for h in helpers for w in tree.get(h, [])]
        if len(workers) >= n:
            return _descendants(proc.pid)
        if proc.poll() is not None:
            pytest.fail(f"the sweep ended early: {proc.returncode} {proc.communicate()[1]}")
        time.sleep(0.05)
    pytest.fail("the sweep's workers did not start")


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_text().replace("\0", " ")
    except OSError:
        return ""


@pytest.fixture(scope="module")
def reference(case_file, tmp_path_factory):
    """The uninterrupted sweep's table (computed here, serially)."""
    return run_sweep(case_file, GRID, out=tmp_path_factory.mktemp("ref"), workers=1,
                     progress=False).table  # fmt: skip


def _wait_for_points(proc: subprocess.Popen, out: Path, n: int, timeout: float = 120.0) -> None:
    t0 = time.monotonic()
    while len(list((out / "points").glob("*.json"))) < n and time.monotonic() - t0 < timeout:
        if proc.poll() is not None:
            return
        time.sleep(0.02)


@pytest.mark.parametrize("case", _kill_cases(EXAMPLES), ids=lambda c: f"{c[0]}-{c[1]}-{c[2]}")
def test_a_killed_sweep_leaves_no_process_and_loses_no_point(
    case, case_file, reference, tmp_path_factory
):
    signame, launcher, (after_points, delay) = case
    out = tmp_path_factory.mktemp("killed")
    proc = _start(case_file, out, "forkserver" if "server" in launcher else "fork",
                  launcher == "command")  # fmt: skip
    tree = _wait_for_workers(proc, 2)
    _wait_for_points(proc, out, after_points)
    time.sleep(delay)
    tree |= _descendants(proc.pid)
    if proc.poll() is not None:
        pytest.fail(f"the sweep ended before the signal: {proc.communicate()[1]}")
    sig = getattr(signal, signame)
    t0 = time.monotonic()
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    status = proc.returncode
    ended = time.monotonic() - t0
    deadline = time.monotonic() + 10
    while any(_running(p) for p in tree) and time.monotonic() < deadline:
        time.sleep(0.05)
    left = [(p, _cmdline(p)) for p in tree if _running(p)]
    for p, _ in left:  # do not leave them behind even when the test fails
        os.kill(p, signal.SIGKILL)
    assert not left, (case, left)
    if sig == signal.SIGKILL:
        assert status == -signal.SIGKILL
    else:
        assert status == 128 + sig, (case, status, err)
        assert "Traceback" not in err, err
        assert ended < 15, ended  # the workers are ended, not waited for
    files = sorted((out / "points").glob("*.json"))
    for f in files:
        assert check_point(json.loads(f.read_text()), int(f.stem)) is None, f
    if sig != signal.SIGKILL:
        assert not list(out.rglob("*.tmp"))
    KILLS[f"{signame} ({launcher})"] += 1
    KILLS[f"points on disk after {signame}"] += len(files)
    # the lock died with the sweep: resume at once, computing exactly the missing points
    res = run_sweep(case_file, GRID, out=out, workers=1, resume=True, progress=False)
    assert res.provenance["runs"][-1]["skipped"] == len(files)
    assert res.provenance["runs"][-1]["computed"] == len(GRID["mu"]) - len(files)
    pd.testing.assert_frame_equal(res.table, reference)


def test_worker_count_is_bounded_by_the_points_and_the_cpus(tmp_path):
    """workers = 100000 on a 2-point sweep starts at most min(2, CPUs) processes, says so
    when the request exceeds the CPUs, and computes both points."""
    from rotorlab.runner import available_cpus

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = run_sweep("soft-inplane", {"lag_frequency": [0.6, 0.7, 0.8]}, kind="modes",
                        workers=100_000, progress=False)  # fmt: skip
    pids = {r["pid"] for r in res.records}
    assert len(pids) <= min(3, available_cpus())
    assert os.getpid() not in pids or available_cpus() == 1
    notes = [str(w.message) for w in caught if issubclass(w.category, RotorlabWarning)]
    if available_cpus() < 3:
        assert any("100000" in n and "CPUs" in n for n in notes), notes
    res = run_sweep("soft-inplane", {"lag_frequency": [0.6, 0.7]}, kind="modes",
                    workers=100_000, progress=False)  # fmt: skip
    assert len({r["pid"] for r in res.records}) <= min(2, available_cpus())


def test_one_sweep_per_folder(case_file, tmp_path):
    """While a sweep runs in a folder, a second one there (new, --resume or --overwrite)
    is a FolderError naming the first one's pid; the folder is untouched; after the
    first was killed (SIGKILL: no clean-up at all), the kernel has dropped its lock and a
    resume proceeds."""
    out = tmp_path / "busy"
    proc = _start(case_file, out, "fork", command=False)
    try:
        tree = _wait_for_workers(proc, 2)
        for kw in ({}, {"resume": True}, {"overwrite": True}):
            with pytest.raises(FolderError, match=f"in use by another sweep \\(pid {proc.pid} "):
                run_sweep(case_file, GRID, out=out, workers=1, progress=False, **kw)
        assert (out / "sweep.json").is_file()  # --overwrite removed nothing
    finally:
        proc.kill()
        proc.communicate()
    deadline = time.monotonic() + 10
    while any(_running(p) for p in tree) and time.monotonic() < deadline:
        time.sleep(0.05)
    res = run_sweep("soft-inplane", {"mu": GRID["mu"][:2]}, kind="modes", out=tmp_path / "x",
                    workers=1, progress=False)  # fmt: skip
    assert len(res.records) == 2
    done = len(list((out / "points").glob("*.json")))
    res = run_sweep(case_file, GRID, out=out, workers=1, resume=True, progress=False)
    assert res.provenance["runs"][-1]["skipped"] == done


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    if KILLS:
        print("\nkill cases:", dict(sorted(KILLS.items())))
