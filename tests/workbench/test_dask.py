"""Sweeps on real Dask ``distributed`` clusters: the same table as the serial sweep, and
every fault of the cluster a named error (or a note saying what the sweep waits for),
bounded in time, with the finished points kept and ``--resume`` offered.

Clusters:

* a ``LocalCluster`` on loopback (2 workers, ``processes=False``: worker threads in this
  process -- the scheduler, the TCP transport and the serialisation are the real ones);
* real ``dask scheduler`` and ``dask worker`` processes (each in its own session, killed
  by the test: SIGKILL of the scheduler, of every worker, SIGSTOP of the scheduler);
* listeners that are not Dask schedulers: one that accepts and never answers, one that
  closes at once, servers that answer with HTTP, an SSH banner or binary junk;
* addresses a user might type (hypothesis): malformed, unknown hosts, closed ports.

The bounds are :data:`rotorlab.runner.cluster.DASK_CONNECT_TIMEOUT` (10 s; 5 s here),
:data:`~rotorlab.runner.cluster.DASK_ANSWER_TIMEOUT` (30 s; 5 s here) and
:data:`~rotorlab.runner.cluster.DASK_NO_WORKER_TIMEOUT` (120 s; 4 s here), patched down so
the suite stays fast; each test asserts its wait against them.

Machinery checks, not independent physics: the same Analysis runs on both sides of each
comparison, so the tables must be identical.

Size: ``ROTORLAB_FAULT_EXAMPLES`` (default 3: one per fault) mid-sweep cases and 25 drawn addresses
(CI); the larger run recorded in ``docs/validation/robustness.md`` is::

    ROTORLAB_FAULT_EXAMPLES=40 ROTORLAB_FUZZ_EXAMPLES=500 \\
        python -m pytest tests/workbench/test_dask.py -s
"""

from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import warnings
from collections import Counter
from pathlib import Path

import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

distributed = pytest.importorskip("distributed")

import rotorlab.runner.cluster as runner_cluster  # noqa: E402
from rotorlab.errors import ClusterError, InputError, RotorlabWarning  # noqa: E402
from rotorlab.runner import run_sweep  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

EXAMPLES = int(os.environ.get("ROTORLAB_FAULT_EXAMPLES", "3"))
FUZZ = int(os.environ.get("ROTORLAB_FUZZ_EXAMPLES", "25"))
CONNECT = 5.0  # s, DASK_CONNECT_TIMEOUT in these tests
ANSWER = 5.0  # s, DASK_ANSWER_TIMEOUT in these tests
NO_WORKER = 4.0  # s, DASK_NO_WORKER_TIMEOUT in these tests
MUS = [round(0.04 * i, 2) for i in range(8)]
#: more points for the tests that must kill the workers while points are still to do: 8
#: points in 4 batches of 2 can all be done before the kill once a point takes ~40 ms
MUS_MANY = [round(0.4 * i / 23, 4) for i in range(24)]
FAULTS: Counter = Counter()
DASK = shutil.which("dask")


@pytest.fixture
def fast_bounds(monkeypatch):
    monkeypatch.setattr(runner_cluster, "DASK_CONNECT_TIMEOUT", CONNECT)
    monkeypatch.setattr(runner_cluster, "DASK_ANSWER_TIMEOUT", ANSWER)
    monkeypatch.setattr(runner_cluster, "DASK_NO_WORKER_TIMEOUT", NO_WORKER)
    monkeypatch.setattr(runner_cluster, "DASK_NOTE_AFTER", 1.0)
    monkeypatch.setattr(runner_cluster, "DASK_POLL", 0.2)


@pytest.fixture(scope="module")
def reference(case_file):
    return run_sweep(case_file, {"mu": MUS}, workers=1, progress=False).table


@pytest.fixture(scope="module")
def reference_many(case_file):
    return run_sweep(case_file, {"mu": MUS_MANY}, workers=1, progress=False).table


def test_dask_local_cluster_equals_serial(tmp_path):
    params = {"mu": [0.0, 0.2, 0.4]}
    serial = run_sweep("soft-inplane", params, kind="stability", workers=1, progress=False)
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=False,
        host="127.0.0.1",
        dashboard_address=":0",  # any free port: two clusters at once (xdist) both start
        protocol="tcp",
    ) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        res = run_sweep("soft-inplane", params, scheduler=cluster.scheduler_address,
                        out=tmp_path, progress=False)  # fmt: skip
    pd.testing.assert_frame_equal(res.table, serial.table)
    assert res.provenance["runs"][-1]["executor"] == "dask"
    assert len(list((tmp_path / "points").glob("*.json"))) == 3


# --------------------------------------------------------------------------------------
# addresses and listeners that are not schedulers
# --------------------------------------------------------------------------------------
def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


_HOSTS = st.sampled_from(["127.0.0.1", "localhost", "[::1]", "no-such-host.invalid", "256.0.0.1",
                          "", "a b", "::1", "h/x", "999999999999"])  # fmt: skip
_PORTS = st.one_of(
    st.just("CLOSED"),
    st.integers(-5, 10**6).map(str),
    st.text("0123456789", min_size=1, max_size=6000),
    st.sampled_from(["", "port", "8786/x", "1e3", "0x10", "８７８６"]),
)
_SCHEMES = st.sampled_from(["tcp://", "", "tls://", "inproc://", "ucx://", "http://", "tcp:/"])


@settings(
    max_examples=FUZZ, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(scheme=_SCHEMES, host=_HOSTS, port=_PORTS, extra=st.sampled_from(["", ":", "/", " "]))
def test_any_address_is_refused_by_name_quickly(scheme, host, port, extra, fast_bounds):
    """A typed address that is not a scheduler's -- malformed, an unknown host, a closed
    port -- is an InputError (before any folder is made) or a ClusterError naming it, in
    at most the connect bound (plus start-up slack); never another exception."""
    if port == "CLOSED":
        port = str(_closed_port())
    address = f"{scheme}{host}:{port}{extra}"
    t0 = time.monotonic()
    with pytest.raises((InputError, ClusterError)) as info:
        run_sweep("soft-inplane", {"mu": [0.0]}, scheduler=address, progress=False)
    waited = time.monotonic() - t0
    assert waited < 2 * CONNECT + 5, (address, waited)
    msg = str(info.value)
    assert "\n" not in msg and "scheduler" in msg, msg
    FAULTS[f"address refused ({type(info.value).__name__})"] += 1


class _Listener:
    """A TCP server on loopback that is not a Dask scheduler: ``reply`` bytes are sent
    to each connection (None: never answer; b"": close at once)."""

    def __init__(self, reply: bytes | None) -> None:
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.address = f"tcp://127.0.0.1:{self.sock.getsockname()[1]}"
        self.reply = reply
        self.conns: list[socket.socket] = []
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            if self.reply == b"":
                c.close()
                continue
            self.conns.append(c)
            if self.reply:
                try:
                    c.sendall(self.reply)
                except OSError:
                    pass

    def close(self) -> None:
        self.sock.close()
        for c in self.conns:
            c.close()


LISTENERS = {
    "accepts and never answers": None,
    "closes at once": b"",
    "an HTTP server": b"HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n",
    "an SSH server": b"SSH-2.0-OpenSSH_9.6\r\n",
    "zero bytes": b"\x00" * 64,
    "0xff bytes": b"\xff" * 64,
}


@pytest.mark.parametrize("what", list(LISTENERS))
def test_a_listener_that_is_not_a_scheduler_is_a_named_error(what, fast_bounds, tmp_path):
    """Each is a ClusterError within the connect bound, and no Client is left behind to
    time out at exit (the issue's traceback from Client.__del__ after 20-30 s)."""
    lst = _Listener(LISTENERS[what])
    try:
        t0 = time.monotonic()
        with pytest.raises(ClusterError, match="--scheduler") as info:
            run_sweep("soft-inplane", {"mu": [0.0]}, scheduler=lst.address, out=tmp_path,
                      progress=False)  # fmt: skip
        waited = time.monotonic() - t0
    finally:
        lst.close()
    assert waited < CONNECT + 4, waited
    if LISTENERS[what] is None:
        assert "did not answer" in str(info.value)
    live = [c for c in distributed.Client._instances if c.status not in ("closed", "newly-created")]
    assert not live
    assert (tmp_path / "sweep.json").is_file()  # the folder is a sweep: --resume continues
    FAULTS[f"listener: {what}"] += 1


# --------------------------------------------------------------------------------------
# real scheduler and worker processes
# --------------------------------------------------------------------------------------
class _Cluster:
    """``dask scheduler`` and ``dask worker`` processes, each in its own session."""

    def __init__(self, tmp: Path, workers: int = 1) -> None:
        self.tmp = tmp
        file = tmp / "scheduler.json"
        self.scheduler = self._spawn(
            [
                DASK,
                "scheduler",
                "--host",
                "127.0.0.1",
                "--port",
                "0",
                "--no-dashboard",
                "--scheduler-file",
                str(file),
            ]  # fmt: skip
        )
        t0 = time.monotonic()
        while not file.is_file() or not file.read_text().strip():
            if time.monotonic() - t0 > 60 or self.scheduler.poll() is not None:
                raise RuntimeError("the Dask scheduler did not start")
            time.sleep(0.05)
        import json

        self.address = json.loads(file.read_text())["address"]
        self.workers = [self.add_worker() for _ in range(workers)]
        self.wait_for_workers(workers)

    def wait_for_workers(self, n: int, timeout: float = 120.0) -> None:
        t0 = time.monotonic()
        while runner_cluster._probe_scheduler(self.address).get("n_workers", 0) < n:
            if time.monotonic() - t0 > timeout:
                raise RuntimeError(f"fewer than {n} Dask workers after {timeout} s")
            time.sleep(0.1)

    def _spawn(self, argv: list[str]) -> subprocess.Popen:
        return subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)  # fmt: skip

    def add_worker(self) -> subprocess.Popen:
        return self._spawn(
            [DASK, "worker", self.address, "--nworkers", "1", "--nthreads", "1",
             "--no-dashboard", "--death-timeout", "20", "--local-directory", str(self.tmp)]
        )  # fmt: skip

    def kill(self, proc: subprocess.Popen, sig: int = signal.SIGKILL) -> None:
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            pass

    def close(self) -> None:
        for p in [*self.workers, self.scheduler]:
            self.kill(p, signal.SIGCONT)
            self.kill(p)
            p.wait()


def _wait_points(out: Path, n: int, box: dict, timeout: float = 120) -> None:
    t0 = time.monotonic()
    while len(list((out / "points").glob("*.json"))) < n:
        if "ended" in box:
            pytest.fail(f"the sweep ended before {n} points: {box.get('error')!r}")
        if time.monotonic() - t0 > timeout:
            pytest.fail(f"fewer than {n} points after {timeout} s")
        time.sleep(0.05)


def _sweep_in_thread(case_file: Path, out: Path, address: str, mus=MUS) -> dict:
    box: dict = {}

    def run() -> None:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RotorlabWarning)
            t0 = time.monotonic()
            try:
                box["result"] = run_sweep(case_file, {"mu": mus}, scheduler=address, out=out,
                                          progress=False)  # fmt: skip
            except BaseException as exc:  # noqa: BLE001 - the test looks at it
                box["error"] = exc
            box["ended"] = time.monotonic()
            box["started"] = t0
            box["notes"] = [str(w.message) for w in caught]

    box["thread"] = threading.Thread(target=run)
    box["thread"].start()
    return box


#: fault -> (what the test does to the cluster, the error's words, its bound in s)
CLUSTER_FAULTS = {
    "scheduler killed": ("kill scheduler", "lost the Dask scheduler", CONNECT + 6),
    "scheduler stopped": ("stop scheduler", "has not answered", ANSWER + CONNECT + 6),
    "every worker killed": ("kill workers", "has had no worker", NO_WORKER + 6),
}


def _cluster_cases(n: int) -> list[tuple[str, int]]:
    """(fault, finished points before it): every fault once, then cycling the moment."""
    faults = list(CLUSTER_FAULTS)
    return [(faults[i % len(faults)], (1, 3, 2, 5)[i % 4]) for i in range(max(n, len(faults)))]


@pytest.mark.skipif(DASK is None, reason="needs the dask command")
@pytest.mark.parametrize("case", _cluster_cases(EXAMPLES), ids=lambda c: f"{c[0]}-after-{c[1]}")
def test_a_cluster_fault_mid_sweep_is_named_bounded_and_resumable(
    case, fast_bounds, case_file, reference_many, tmp_path
):
    """Mid-sweep, the scheduler is killed or stopped (SIGSTOP), or every worker is
    killed: the sweep ends with a ClusterError that says so, within its bound (the
    missing workers announced by a note first), with the finished points on disk and
    --resume offered; resumed (here by local processes), the table equals the serial
    sweep's."""
    fault, after = case
    action, words, bound = CLUSTER_FAULTS[fault]
    out = tmp_path / "out"
    cluster = _Cluster(tmp_path)
    try:
        box = _sweep_in_thread(case_file, out, cluster.address, mus=MUS_MANY)
        _wait_points(out, after, box)
        t0 = time.monotonic()
        if action == "kill scheduler":
            cluster.kill(cluster.scheduler)
        elif action == "stop scheduler":
            cluster.kill(cluster.scheduler, signal.SIGSTOP)
        else:
            for w in cluster.workers:
                cluster.kill(w)
        box["thread"].join(bound + 30)
        assert not box["thread"].is_alive(), "the sweep hangs"
        waited = box["ended"] - t0
    finally:
        cluster.close()
    exc = box.get("error")
    assert isinstance(exc, ClusterError), exc
    msg = str(exc)
    assert words in msg and "--resume" in msg and "\n" not in msg, msg
    assert waited < bound, (fault, waited)
    if action == "kill workers":
        assert any("waiting for a Dask worker" in n for n in box["notes"]), box["notes"]
    done = len(list((out / "points").glob("*.json")))
    assert done >= after
    FAULTS[f"{fault} (waited {waited:.1f} s <= {bound:g})"] += 1
    assert done < len(MUS_MANY), "every point was done before the fault: no test"
    res = run_sweep(case_file, {"mu": MUS_MANY}, out=out, workers=1, resume=True,
                    progress=False)  # fmt: skip
    assert res.provenance["runs"][-1]["skipped"] == done
    pd.testing.assert_frame_equal(res.table, reference_many)


@pytest.mark.skipif(DASK is None, reason="needs the dask command")
def test_a_worker_that_comes_back_in_time_lets_the_sweep_finish(
    fast_bounds, monkeypatch, case_file, reference_many, tmp_path
):
    """Every worker killed and a new one started (a worker needs a few seconds to start:
    the no-worker bound is 120 s here): the sweep notes that it waits, then finishes
    with the serial sweep's table."""
    monkeypatch.setattr(runner_cluster, "DASK_NO_WORKER_TIMEOUT", 120.0)
    out = tmp_path / "out"
    cluster = _Cluster(tmp_path)
    try:
        box = _sweep_in_thread(case_file, out, cluster.address, mus=MUS_MANY)
        _wait_points(out, 2, box)
        for w in cluster.workers:
            cluster.kill(w)
        done_at_kill = len(list((out / "points").glob("*.json")))
        time.sleep(1.5)  # past DASK_NOTE_AFTER
        cluster.workers.append(cluster.add_worker())
        box["thread"].join(300)
    finally:
        cluster.close()
    assert done_at_kill < len(MUS_MANY), "every point was done before the kill: no test"
    assert "result" in box, box.get("error")
    pd.testing.assert_frame_equal(box["result"].table, reference_many)
    assert any("waiting for a Dask worker" in n for n in box["notes"]), box["notes"]
    FAULTS["every worker killed, one back in time"] += 1


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    if FAULTS:
        print("\nDask fault cases:", dict(sorted(FAULTS.items())))
    for p in sys.modules.get("distributed", distributed).Client._instances:
        assert p.status in ("closed", "newly-created")
