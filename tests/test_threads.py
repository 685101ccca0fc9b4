"""Small-matrix work runs with one BLAS thread by default (rotorlab/_threads.py)."""

from __future__ import annotations

import numpy as np
import pytest
from threadpoolctl import threadpool_info

from rotorlab._threads import blas_thread_limit, limited_blas
from rotorlab.errors import InputError
from rotorlab.periodic import LinearPeriodicSystem, get_solver
from rotorlab.periodic.transition import TransitionMatrixSolver


def _blas_threads() -> set[int]:
    return {d["num_threads"] for d in threadpool_info() if d["user_api"] == "blas"}


def test_limit_from_the_environment(monkeypatch):
    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    assert blas_thread_limit() == 1
    monkeypatch.setenv("ROTORLAB_BLAS_THREADS", "2")
    assert blas_thread_limit() == 2
    monkeypatch.setenv("ROTORLAB_BLAS_THREADS", "none")
    assert blas_thread_limit() is None
    monkeypatch.setenv("ROTORLAB_BLAS_THREADS", "many")
    with pytest.raises(InputError, match="ROTORLAB_BLAS_THREADS must be a positive integer"):
        blas_thread_limit()


def test_block_runs_with_one_thread_and_restores(monkeypatch):
    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    before = _blas_threads()
    with limited_blas():
        assert _blas_threads() <= {1}
        with limited_blas():  # nested: no second limit, still one thread
            assert _blas_threads() <= {1}
    assert _blas_threads() == before


def test_solver_hooks_of_any_subclass_are_limited(monkeypatch):
    """A plugin solver's floquet runs under the limit without doing anything itself."""
    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    seen = []

    class Probe(TransitionMatrixSolver):
        name = "probe"

        def floquet(self, system):
            seen.append(_blas_threads())
            return super().floquet(system)

    system = LinearPeriodicSystem(lambda psi: np.array([[0.0, 1.0], [-1.0, -0.1]]))
    Probe().floquet(system)
    assert seen and seen[0] <= {1}
    assert get_solver("transition-matrix").floquet(system).exponents.real == pytest.approx(
        [-0.05, -0.05], abs=1e-4
    )


def test_large_dense_problems_keep_the_threads(monkeypatch):
    """A harmonic-balance matrix of (2H + 1) n >= SMALL_MATRIX unknowns factorises faster
    with every BLAS thread; smaller ones run with one."""
    from rotorlab._threads import SMALL_MATRIX
    from rotorlab.periodic.harmonic_balance import HarmonicBalanceSolver

    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    seen = []

    class Probe(HarmonicBalanceSolver):
        name = "probe-hb"

        def floquet(self, system):
            seen.append(_blas_threads())
            return super().floquet(system)

    before = _blas_threads()
    system = LinearPeriodicSystem(lambda psi: np.array([[0.0, 1.0], [-1.0, -0.1]]))
    Probe(harmonics=2).floquet(system)
    big = SMALL_MATRIX // 2 + 1  # harmonics with (2H + 1) 2 >= SMALL_MATRIX
    Probe(harmonics=big // 2 + 1).floquet(system)
    assert seen[0] <= {1} and seen[1] == before


def _record_threads(monkeypatch, log):
    """Wrap the hot paths outside the solver hooks (Fourier synthesis of the sampled
    systems, the iterate's rates, the first-order form, the structural and aerodynamic
    assembly) so that each call appends the BLAS thread counts in force to ``log`` (a
    file: forked workers write it too)."""
    import os

    from rotorlab.analysis.quasilinearization import Iterate
    from rotorlab.equations.assembly import Assembly
    from rotorlab.models.base import AeroelasticModel

    def wrap(cls, name):
        original = getattr(cls, name)

        def probe(*args, **kwargs):
            with open(log, "a") as fh:
                fh.write(f"{os.getpid()} {name} {max(_blas_threads())}\n")
            return original(*args, **kwargs)

        monkeypatch.setattr(cls, name, probe)

    wrap(LinearPeriodicSystem, "A_grid")
    wrap(Iterate, "rates")
    wrap(AeroelasticModel, "_first_order")
    wrap(Assembly, "structural")
    wrap(Assembly, "aero_jacobian")


def _records(log):
    """The (pid, hot path, threads) lines of the probes."""
    with open(log) as fh:
        return [line.split() for line in fh.read().splitlines()]


@pytest.fixture
def two_blas_threads():
    """The BLAS of this process with two threads (as on the 2-core development machine),
    so that a hot path running unlimited is seen."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(2, user_api="blas"):
        if max(_blas_threads()) < 2:  # pragma: no cover - a single-thread BLAS build
            pytest.skip("this BLAS cannot run two threads: nothing to limit")
        yield


def test_the_api_runs_its_hot_paths_with_one_blas_thread(monkeypatch, tmp_path, two_blas_threads):
    """Issue 15: outside the solver hooks rotorlab's BLAS work (A_grid, Iterate.rates, the
    first-order form, the assembly) ran with every thread.  Through Analysis.run every
    one of them now runs with one, and the caller's thread count is back afterwards."""
    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case

    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    log = tmp_path / "threads.log"
    _record_threads(monkeypatch, log)
    Analysis(get_case("soft-inplane"), k=(0, 1, 2), modes=(1, 1, 1)).run(mu=0.2)
    rows = _records(log)
    assert {name for _pid, name, _n in rows} == {
        "A_grid",
        "rates",
        "_first_order",
        "structural",
        "aero_jacobian",
    }
    assert all(int(n) == 1 for _pid, _name, n in rows), rows
    assert max(_blas_threads()) == 2


def test_hot_paths_run_with_one_blas_thread_inside_a_worker(
    monkeypatch, tmp_path, two_blas_threads
):
    """The same inside sweep worker processes (forked, so they inherit the probes): every
    hot path of every point ran with one BLAS thread, in processes other than this one.
    The parent's warm start (runner.points._warm: the shared blade, modes and structural tensors,
    built once before the fork, with the first point's k = 0 system) runs with one thread
    too, and computes no point: the quasilinearization's rates are the workers' alone."""
    import multiprocessing as mp
    import os

    from rotorlab import runner
    from rotorlab.runner import local

    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    monkeypatch.setattr(local, "_mp_context", lambda: mp.get_context("fork"))
    log = tmp_path / "threads.log"
    _record_threads(monkeypatch, log)
    res = runner.run_sweep(
        "soft-inplane",
        {"mu": [0.1, 0.3]},
        kind="stability",
        out=tmp_path / "sweep",
        workers=2,
        progress=False,
    )
    assert len(res.ok) > 0
    rows = _records(log)
    workers = {name for pid, name, _n in rows if int(pid) != os.getpid()}
    parent = {name for pid, name, _n in rows if int(pid) == os.getpid()}
    assert workers >= {"A_grid", "rates", "aero_jacobian"}
    assert "rates" not in parent, parent  # no quasilinearization (no point) in the parent
    assert all(int(n) == 1 for _pid, _name, n in rows)


def test_a_large_problem_inside_a_limited_call_gets_the_threads_back(monkeypatch, two_blas_threads):
    """A harmonic-balance problem of SMALL_MATRIX unknowns or more runs with the caller's
    threads also inside a limited entry point (or a limited process), and the limit is in
    force again after it."""
    from rotorlab._threads import SMALL_MATRIX, limit_process
    from rotorlab.periodic.harmonic_balance import HarmonicBalanceSolver

    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    seen = []

    class Probe(HarmonicBalanceSolver):
        name = "probe-hb-nested"

        def floquet(self, system):
            seen.append(max(_blas_threads()))
            return super().floquet(system)

    system = LinearPeriodicSystem(lambda psi: np.array([[0.0, 1.0], [-1.0, -0.1]]))
    big = Probe(harmonics=SMALL_MATRIX // 4 + 1)
    with limited_blas():
        big.floquet(system)
        seen.append(max(_blas_threads()))
    assert seen == [2, 1]
    import rotorlab._threads as threads

    monkeypatch.setattr(threads, "_process", {})
    from threadpoolctl import threadpool_limits

    with threadpool_limits(2, user_api="blas"):
        limit_process()
        assert max(_blas_threads()) == 1
        big.floquet(system)
        assert seen[-1] == 2 and max(_blas_threads()) == 1


def _point_then_threads(item):
    """In a worker: compute the point, then (OS threads, Python threads) of the process."""
    import os
    import threading

    from rotorlab.runner.points import compute_point

    rec = compute_point(item)
    return rec["status"], len(os.listdir("/proc/self/task")), threading.active_count()


@pytest.mark.skipif(not __import__("os").path.isdir("/proc/self/task"), reason="Linux /proc")
def test_a_forked_worker_starts_no_blas_thread_pool(monkeypatch, two_blas_threads):
    """Issue 15: OpenBLAS shuts its thread pool down at a fork, and a worker that set its
    thread count again (to the 1 it had inherited) made OpenBLAS start the pool anew: one
    thread per BLAS library, each spinning ~0.1 s of CPU before it slept -- ~0.15 s per
    worker, on the cores the points needed (2 workers: 0.68-0.77 s of CPU for the 21-point
    sweep, 0.56-0.64 s without).  A worker forked by a sweep (run under the limit) now
    computes its points with no thread but its Python ones."""
    import multiprocessing as mp

    from rotorlab.cases import load
    from rotorlab.runner import local

    monkeypatch.delenv("ROTORLAB_BLAS_THREADS", raising=False)
    monkeypatch.setattr(local, "_mp_context", lambda: mp.get_context("fork"))
    cf = load("soft-inplane")
    item = {"index": 0, "kind": "stability", "case": cf.data, "values": {"mu": 0.2}}
    with limited_blas():  # as run_sweep runs (with_limited_blas)
        pool = local._LocalPool(2, None, warm=item)
        try:
            answers = [pool.pool.submit(_point_then_threads, item).result() for _ in range(2)]
        finally:
            pool.close()
    for status, os_threads, py_threads in answers:
        assert status == "ok"
        assert os_threads == py_threads, (os_threads, py_threads)


_COMMAND_THREADS = """
import os, sys
for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "ROTORLAB_BLAS_THREADS"):
    os.environ.pop(var, None)
from rotorlab.cli.main import main
assert "numpy" not in sys.modules  # the sub-command imports it, after the limit is set
sys.argv = ["rotorlab", "modes"]
status = main()  # the process is the command (as the console script calls it)
from threadpoolctl import threadpool_info
print(status, sorted(d["num_threads"] for d in threadpool_info() if d["user_api"] == "blas"))
"""


def test_the_command_limits_the_blas_libraries_its_sub_command_loads():
    """The ``rotorlab`` command limits its whole process before its sub-command imports
    numpy and scipy (``limit_process``, recorded with no BLAS library loaded yet).  It used
    to enter a block limit at that moment, which threadpoolctl applied to no library: with
    nothing set by the user, numpy's OpenBLAS ran the whole command with its default
    threads, and a sweep's forked workers restarted its thread pool (issue 15, session 6:
    the main job 2.00 -> 1.66 s of CPU, the 2-worker 21-point sweep 0.36 -> 0.295 s).  A
    fresh process, as the command runs; on a machine where OpenBLAS starts with one
    thread anyway the check cannot fail."""
    import os
    import subprocess
    import sys

    proc = subprocess.run(
        [sys.executable, "-c", _COMMAND_THREADS],
        capture_output=True,
        text=True,
        check=True,
        env={k: v for k, v in os.environ.items() if not k.endswith("NUM_THREADS")},
    )
    status, counts = proc.stdout.strip().splitlines()[-1].split(" ", 1)
    assert status == "0", proc.stdout + proc.stderr
    assert counts == "[1, 1]", f"BLAS threads after the command: {counts}"


def test_limit_before_import_sets_only_what_the_user_did_not(monkeypatch):
    """``limit_before_import`` (the command, before numpy loads): each BLAS variable the
    user did not set gets the limit; the thread count large problems get back is the
    user's variable, else the CPUs available; no limit asked (``ROTORLAB_BLAS_THREADS=0``)
    or an invalid one (reported later by ``limit_process``) sets nothing."""
    import os

    from rotorlab import _threads as threads

    def run(**env: str) -> tuple[dict[str, str | None], object]:
        for var in (*threads.BLAS_VARIABLES, threads.ENV_VAR):
            monkeypatch.delenv(var, raising=False)
        for var, value in env.items():
            monkeypatch.setenv(var, value)
        monkeypatch.setattr(threads, "_process", {})
        threads.limit_before_import()
        return {v: os.environ.get(v) for v in threads.BLAS_VARIABLES}, threads._process.get(
            "original"
        )

    got, original = run()
    assert got == dict.fromkeys(threads.BLAS_VARIABLES, "1")
    assert original == threads.available_cpus()
    got, original = run(OMP_NUM_THREADS="3", ROTORLAB_BLAS_THREADS="2")
    assert got == {"OPENBLAS_NUM_THREADS": "2", "MKL_NUM_THREADS": "2", "OMP_NUM_THREADS": "3"}
    assert original == 3
    for value in ("0", "none", "two"):
        got, original = run(ROTORLAB_BLAS_THREADS=value)
        assert got == dict.fromkeys(threads.BLAS_VARIABLES) and original is None, value
    with pytest.raises(InputError, match="ROTORLAB_BLAS_THREADS"):
        threads.limit_process()  # the invalid value's error, where the command reports it
