"""A sweep's points on a Dask ``distributed`` cluster (``scheduler=ADDRESS``).

The points go to the cluster in batches (:func:`dask_batches`), each one task of
:func:`rotorlab.runner.points.compute_points`; every wait is bounded and every fault of
the cluster is a :class:`~rotorlab.errors.ClusterError` (see :class:`_DaskPool`).  The
bounds are this module's ``DASK_*`` constants (set them here, e.g.
``rotorlab.runner.cluster.DASK_CONNECT_TIMEOUT = 30``).
"""

from __future__ import annotations

import logging
import socket
import threading
import time
from collections.abc import Iterator
from typing import Any

from rotorlab.errors import ClusterError, InputError
from rotorlab.runner.plan import note
from rotorlab.runner.points import compute_points

__all__ = [
    "DASK_ANSWER_TIMEOUT",
    "DASK_CONNECT_TIMEOUT",
    "DASK_MAX_BATCH",
    "DASK_NOTE_AFTER",
    "DASK_NO_WORKER_TIMEOUT",
    "DASK_POLL",
    "DASK_TASKS_PER_WORKER",
    "dask_batches",
]

#: Dask: how long connecting to the scheduler (TCP connection and handshake) and each of
#: its answers may take, in s, before the sweep gives up with a ClusterError
DASK_CONNECT_TIMEOUT = 10.0
#: Dask: how long a scheduler may take to answer mid-sweep, in s (it may be busy), before
#: the sweep gives up with a ClusterError
DASK_ANSWER_TIMEOUT = 30.0
#: Dask: how long a sweep waits, in s, while the scheduler has no worker, before it gives
#: up (it says what it waits for after DASK_NOTE_AFTER s)
DASK_NO_WORKER_TIMEOUT = 120.0
#: Dask: after how many s without a worker the sweep says that it is waiting
DASK_NOTE_AFTER = 5.0
#: Dask: how often, in s, a sweep with nothing finished asks the scheduler how it is
DASK_POLL = 1.0
#: Dask: the points go to the cluster in batches, about this many per worker (the
#: workers the scheduler has when the sweep starts; one when it has none yet)
DASK_TASKS_PER_WORKER = 4
#: Dask: most points in one batch (finished points reach the folder batch by batch)
DASK_MAX_BATCH = 16

_DASK_SCHEMES = ("tcp", "tls", "ws", "wss")


def dask_batches(items: list[dict[str, Any]], n_workers: int) -> list[list[dict[str, Any]]]:
    """The points in consecutive batches of equal size (the last shorter): about
    :data:`DASK_TASKS_PER_WORKER` batches per worker (at least one point, at most
    :data:`DASK_MAX_BATCH` per batch), so that every worker keeps busy to the end while
    the overhead of a task is paid once per batch."""
    per_batch = -(-len(items) // (DASK_TASKS_PER_WORKER * max(1, int(n_workers))))
    per_batch = max(1, min(DASK_MAX_BATCH, per_batch))
    return [items[i : i + per_batch] for i in range(0, len(items), per_batch)]


def _scheduler_address(address: str) -> str:
    """The Dask address ``SCHEME://HOST:PORT`` (``tcp://`` when no scheme is given), or
    an InputError saying what an address looks like."""
    text = address.strip()
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    host, colon, port = rest.rpartition(":")
    problem = None
    if scheme not in _DASK_SCHEMES:
        problem = f"the protocol {scheme!r} is not one of {', '.join(_DASK_SCHEMES)}"
    elif not (colon and host and port.isascii() and port.isdigit() and len(port) <= 5) or not (
        1 <= int(port) <= 65535
    ):
        problem = "expected HOST:PORT with a port in [1, 65535]"
    elif host.startswith("[") != host.endswith("]") or (":" in host and not host.startswith("[")):
        problem = "a host with ':' is an IPv6 address and needs brackets, e.g. [::1]:8786"
    elif not host.strip("[]") or any(c.isspace() or c in "/?#@" for c in host):
        problem = f"{host!r} is not a host name or address"
    if problem:
        raise InputError(
            f"--scheduler {address!r}: {problem}; expected an address such as tcp://127.0.0.1:8786",
            parameter="scheduler",
        )
    return f"{scheme}://{host}:{int(port)}"


def _bounded(func: Any, timeout: float) -> Any:
    """``func()`` in a daemon thread, for at most ``timeout`` s (then TimeoutError; the
    thread is left to end by itself: it holds nothing of the sweep)."""
    box: dict[str, Any] = {}

    def run() -> None:
        try:
            box["value"] = func()
        except BaseException as exc:  # noqa: BLE001 - handed to the caller
            box["error"] = exc

    t = threading.Thread(target=run, name="rotorlab-dask-probe", daemon=True)
    t.start()
    t.join(timeout)
    if t.is_alive():
        raise TimeoutError(f"no answer within {timeout:g} s")
    if "error" in box:
        raise box["error"]
    return box["value"]


def _reachable(address: str) -> None:
    """A quick look before the Dask handshake: the host name resolves and something
    listens on the port (a refused connection or an unknown host is answered at once,
    not after the connect timeout)."""
    host, _, port = address.partition("://")[2].rpartition(":")
    host = host.strip("[]")
    try:
        infos = _bounded(lambda: socket.getaddrinfo(host, int(port), type=socket.SOCK_STREAM),
                         DASK_CONNECT_TIMEOUT)  # fmt: skip
    except (OSError, TimeoutError) as exc:
        raise ClusterError(
            f"--scheduler {address!r}: the host {host!r} is not known here ({exc})",
            address=address,
        ) from None
    family, kind, proto, _, sockaddr = infos[0]
    try:
        with socket.socket(family, kind, proto) as sock:
            sock.settimeout(DASK_CONNECT_TIMEOUT)
            sock.connect(sockaddr)
    except ConnectionRefusedError:
        raise ClusterError(
            f"--scheduler {address!r}: nothing listens there (connection refused); start "
            f"one with: dask scheduler --host {host} --port {port}",
            address=address,
        ) from None
    except OSError as exc:
        raise ClusterError(
            f"--scheduler {address!r}: cannot reach it ({exc.strerror or exc}; waited at "
            f"most {DASK_CONNECT_TIMEOUT:g} s)",
            address=address,
        ) from None


def _probe_scheduler(address: str) -> dict[str, Any]:
    """Connect to ``address`` and ask for its identity, all within
    :data:`DASK_CONNECT_TIMEOUT`; ClusterError when nothing (or not a scheduler) answers."""
    import asyncio  # start-up: asyncio (~80 ms) only for a Dask sweep

    from distributed.comm import connect  # start-up: distributed (~1 s), Dask only

    async def identity() -> Any:
        comm = await connect(address, timeout=DASK_CONNECT_TIMEOUT)
        try:
            await comm.write({"op": "identity", "reply": True})
            return await comm.read()
        finally:
            comm.abort()

    def run() -> Any:
        return asyncio.run(asyncio.wait_for(identity(), DASK_CONNECT_TIMEOUT + 1.0))

    t0 = time.monotonic()
    _reachable(address)
    try:
        info = _bounded(run, DASK_CONNECT_TIMEOUT + 3.0)
    except TimeoutError:
        raise ClusterError(
            f"--scheduler {address!r}: something accepts connections there but did not answer "
            f"as a Dask scheduler within {DASK_CONNECT_TIMEOUT:g} s (is it a Dask "
            "scheduler, and not overloaded?)",
            address=address,
            waited_s=round(time.monotonic() - t0, 2),
        ) from None
    except Exception as exc:  # noqa: BLE001 - closed, reset, or not Dask's protocol
        what = (
            "cannot connect to a Dask scheduler there"
            if isinstance(exc, OSError)
            else "something listens there but does not speak Dask's protocol"
        )
        raise ClusterError(
            f"--scheduler {address!r}: {what} ({type(exc).__name__}: "
            f"{' '.join(str(exc).split())[:200]}; waited {time.monotonic() - t0:.1f} s)",
            address=address,
            waited_s=round(time.monotonic() - t0, 2),
        ) from None
    if not isinstance(info, dict) or info.get("type") != "Scheduler":
        kind = info.get("type") if isinstance(info, dict) else type(info).__name__
        raise ClusterError(
            f"--scheduler {address!r}: the server there is a Dask {kind}, not a scheduler; "
            "give the scheduler's address (dask scheduler prints it)",
            address=address,
        )
    return info


class _DaskPool:
    """The points on a Dask cluster; every wait bounded, every fault a ClusterError.

    Faults and answers: an address that is not one is an InputError; nothing listening,
    an unknown host or a listener that never answers is a ClusterError after at most
    :data:`DASK_CONNECT_TIMEOUT` s (checked with a probe before any Client exists, so a
    failed connection leaves no Client behind to time out at exit); a scheduler that
    goes away mid-sweep is a ClusterError at once, one that stops answering after
    :data:`DASK_ANSWER_TIMEOUT` s; a scheduler without workers is waited for with a note
    after :data:`DASK_NOTE_AFTER` s and given up after :data:`DASK_NO_WORKER_TIMEOUT` s;
    a task that ends in an error on the cluster (``compute_point`` itself records every
    exception of a point, so this is a worker-level failure such as ``KilledWorker``) is
    recorded as a failed point.
    """

    def __init__(self, items: list[dict], address: str) -> None:
        try:
            from distributed import Client  # start-up: distributed (~1 s), Dask only
        except ImportError as exc:  # pragma: no cover - distributed is a dependency
            raise InputError(f"--scheduler needs the 'distributed' package ({exc})") from None
        self.address = _scheduler_address(address)
        self.items = {item["index"]: item for item in items}
        _probe_scheduler(self.address)
        self._quiet = _quiet_dask_logs()
        others = set(getattr(Client, "_instances", ()))  # the caller's own clients
        try:
            self.client = Client(self.address, timeout=DASK_CONNECT_TIMEOUT, set_as_default=False)
        except Exception as exc:  # noqa: BLE001 - the scheduler went away since the probe
            _forget_clients([c for c in getattr(Client, "_instances", ()) if c not in others])
            self._quiet()
            raise ClusterError(
                f"--scheduler {self.address!r}: the Dask scheduler stopped answering while "
                f"connecting ({type(exc).__name__}: {' '.join(str(exc).split())[:200]})",
                address=self.address,
            ) from None
        try:
            workers = len(self.client.scheduler_info().get("workers") or {})
        except Exception:  # noqa: BLE001 - batch as for one worker; _health reports faults
            workers = 1
        batches = dask_batches(items, workers)
        self.futures = self.client.map(compute_points, batches, pure=False)
        #: future key -> the point indices of its batch
        self.index = {
            f.key: [item["index"] for item in batch]
            for f, batch in zip(self.futures, batches, strict=True)
        }

    def _health(self, done: int, total: int, since: dict[str, float]) -> None:
        """Ask the scheduler how it is (bounded); raise or note what the sweep waits for."""
        now = time.monotonic()
        try:
            info = self.client.sync(
                self.client.scheduler.identity, callback_timeout=DASK_ANSWER_TIMEOUT
            )
        except Exception as exc:  # noqa: BLE001 - lost, closed or not answering
            lost = isinstance(exc, TimeoutError)
            raise ClusterError(
                f"the Dask scheduler at {self.address!r} "
                + (
                    f"has not answered for {DASK_ANSWER_TIMEOUT:g} s"
                    if lost
                    else f"went away ({type(exc).__name__}: {' '.join(str(exc).split())[:160]})"
                )
                + f", after {done} of {total} points",
                address=self.address,
            ) from None
        n = info.get("n_workers", len(info.get("workers") or {}))
        if n:
            since.pop("no_workers", None)
            since.pop("noted", None)
            return
        t0 = since.setdefault("no_workers", now)
        waited = now - t0
        if waited >= DASK_NO_WORKER_TIMEOUT:
            raise ClusterError(
                f"the Dask scheduler at {self.address!r} has had no worker for "
                f"{waited:.0f} s ({done} of {total} points done): start workers "
                f"(dask worker {self.address})",
                address=self.address,
                waited_s=round(waited, 1),
            )
        if waited >= DASK_NOTE_AFTER and "noted" not in since:
            since["noted"] = now
            note(
                f"waiting for a Dask worker: the scheduler at {self.address!r} has none "
                f"({done} of {total} points done; the sweep gives up after "
                f"{DASK_NO_WORKER_TIMEOUT:g} s without one)"
            )

    def records(self) -> Iterator[dict]:
        from distributed import wait  # start-up: distributed (~1 s), Dask only

        pending = set(self.futures)
        total = len(self.items)  # points (a task is a batch of them)
        done = 0
        since: dict[str, float] = {}
        while pending:
            try:
                with self.client.as_current():
                    finished, _ = wait(
                        list(pending), timeout=DASK_POLL, return_when="FIRST_COMPLETED"
                    )
            except TimeoutError:
                finished = set()
            except Exception as exc:  # noqa: BLE001 - FuturesCancelledError: scheduler lost
                reason = " ".join(str(exc).split())
                raise ClusterError(
                    f"lost the Dask scheduler at {self.address!r} after {done} "
                    f"of {total} points ({type(exc).__name__}: {reason[:160]})",
                    address=self.address,
                ) from None
            if not finished:
                self._health(done, total, since)
                continue
            for fut in finished:
                pending.discard(fut)
                for record in self._records(fut, done, total):
                    done += 1
                    yield record

    def _records(self, fut: Any, done: int, total: int) -> list[dict]:
        """The records of one finished batch (``done`` of ``total`` points before it)."""
        indices = self.index[fut.key]
        if fut.status == "finished":
            return fut.result()
        if fut.status == "cancelled":
            which = f"point {indices[0]}" if len(indices) == 1 else f"points {indices}"
            raise ClusterError(
                f"the Dask scheduler at {self.address!r} cancelled {which} (the "
                f"scheduler went away or restarted), after {done} of {total} points",
                address=self.address,
            )
        exc = fut.exception()  # a worker-level failure: the batch's task killed workers
        return [
            {
                "index": index,
                "values": dict(self.items[index]["values"]),
                "kind": self.items[index]["kind"],
                "status": "failed",
                "rows": [],
                "error": " ".join(f"{type(exc).__name__}: {exc}".split()),
                "elapsed": None,
                "pid": None,
            }
            for index in indices
        ]

    def stop(self) -> None:
        """Cancel the points still to do and close the client, bounded in time."""
        client = self.client
        try:
            _bounded(lambda: client.cancel(self.futures, force=True), 3.0)
        except Exception:  # noqa: BLE001 - the scheduler may be gone already
            pass
        self.close()

    def close(self) -> None:
        client = self.client
        try:
            _bounded(lambda: client.close(timeout=3), 5.0)
        except Exception:  # noqa: BLE001 - the scheduler may be gone already
            pass
        _forget_clients([client])
        self._quiet()


def _quiet_dask_logs() -> Any:
    """Silence distributed's own log records (their tracebacks of a lost connection) while
    the sweep runs: the sweep reports each fault once, as a ClusterError.  Returns the
    function that restores the previous levels."""
    names = [
        n for n in logging.root.manager.loggerDict if n.split(".")[0] in ("distributed", "tornado")
    ]
    loggers = [logging.getLogger(n) for n in ("distributed", "tornado", *names)]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL + 1)

    def restore() -> None:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)

    return restore


def _forget_clients(clients: list[Any]) -> None:
    """Mark the sweep's Dask ``clients`` that are not closed as closed, and stop their
    event loops, so that none tries to close itself again at exit (Client.__del__ waits
    twice the connect timeout for a scheduler that is gone, then prints a traceback).  The
    caller's own clients are left alone."""
    for client in clients:
        if client.status not in ("closed", "newly-created"):
            client.status = "closed"
            try:
                client._loop_runner.stop()
            except Exception:  # noqa: BLE001, S110 - best effort at giving up a client
                pass
