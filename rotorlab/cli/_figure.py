"""The figure of ``rotorlab sweep``, drawn by a helper process that imports matplotlib while
the sweep's own process reads the case and computes (issue 15: the main job in < 3 s).

matplotlib and pandas cost about 2.7e9 instructions (~0.9 s) to import, as much as
everything the sweep's process does before its workers start, and that process is
single-threaded then: the second core is idle.  :class:`FigureProcess` forks a child at
the start of the command (before the physics is imported, so the fork is light); the
child imports what the figure needs and waits; once the points are done the command sends
it the records (the table is built there: the command's own process never imports
pandas) and the child draws and saves the figure, the same function
(:func:`rotorlab.plotting.tables.plot_results`) and the same atomic write
(:func:`rotorlab.plotting.save_figure`) as in one process.  Anything wrong with the child
(it died, it failed, it cannot be forked) makes :meth:`FigureProcess.draw` return False and
the command draws in its own process, so a figure error is reported as it always was.

The child ignores Ctrl-C (the command handles it and ends the child), ends when its parent
is gone, and leaves with ``os._exit`` (no atexit handler of the parent runs twice).
"""

from __future__ import annotations

import os
import signal
import sys
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

__all__ = ["FigureProcess"]

#: what the table reads of a point's record (rotorlab.results.table_rows)
_TABLE_KEYS = ("values", "status", "error", "rows")


class FigureProcess:
    """A forked child that draws one figure of a results table (see the module)."""

    def __init__(self, pid: int, requests: Connection, replies: Connection) -> None:
        self.pid = pid
        self.requests = requests
        self.replies = replies
        self.sent = False

    @classmethod
    def start(cls) -> FigureProcess | None:
        """Fork the child (None where fork is not the platform's way: only Linux)."""
        if not sys.platform.startswith("linux"):
            return None
        req_r, req_w = os.pipe()
        rep_r, rep_w = os.pipe()
        parent = os.getpid()
        try:
            pid = os.fork()
        except OSError:
            for fd in (req_r, req_w, rep_r, rep_w):
                os.close(fd)
            return None
        if pid == 0:  # the child: draw on request, never return into the command
            try:
                os.close(req_w)
                os.close(rep_r)
                _serve(Connection(req_r, writable=False), Connection(rep_w, readable=False), parent)
            finally:
                os._exit(0)
        os.close(req_r)
        os.close(rep_w)
        return cls(pid, Connection(req_w, readable=False), Connection(rep_r, writable=False))

    def request(self, res: Any, kind: str, title: str, path: Path, dpi: int) -> None:
        """Ask for figure ``kind`` of the results ``res`` saved to ``path`` (the reply is
        read by :meth:`draw`, so that the command can go on meanwhile)."""
        # a sweep's results have no DataFrame yet: the child builds it (this process never
        # imports pandas) from the records, what the table reads of each
        data = (
            {"table": res.table}
            if res.has_table
            else {"records": [{k: r[k] for k in _TABLE_KEYS if k in r} for r in res.records]}
        )
        try:
            self.requests.send((res.kind, list(res.parameters), data, kind, title, path, dpi))
            self.sent = True
        except (OSError, ValueError):
            self.sent = False

    def draw(self) -> bool:
        """Wait for the figure asked for; True when the child saved it."""
        if not self.sent:
            return False
        try:
            return self.replies.recv() == "saved"
        except (EOFError, OSError):
            return False

    def close(self) -> None:
        """End the child (at once if it was given nothing to draw) and reap it."""
        if not self.sent:
            try:
                os.kill(self.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        self.requests.close()
        self.replies.close()
        try:
            os.waitpid(self.pid, 0)
        except ChildProcessError:
            pass


def _serve(requests: Connection, replies: Connection, parent: int) -> None:
    """The child: import what the figure needs, wait for one request while the parent
    lives, draw it, reply ``"saved"`` (or ``"failed"``: the parent then draws it)."""
    for name in ("SIGINT", "SIGHUP"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), signal.SIG_IGN)
    try:
        # the point of this process: the heavy imports (matplotlib, pandas, the plotting
        # code) happen here, in the forked child, while the parent computes the sweep
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot  # noqa: F401 - imported here, while the parent computes
        import pandas  # noqa: F401 - the table is built here (or arrives as a DataFrame)
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        from rotorlab.plotting import save_figure
        from rotorlab.results import Results

        warm = Figure(figsize=(1, 1))  # the font and the text layout, loaded once now
        warm.text(0.5, 0.5, "0.1 \u03b6 \u03bc k = 0")
        FigureCanvasAgg(warm).draw()
    except BaseException:  # noqa: BLE001 - the parent draws the figure itself
        return
    while not requests.poll(1.0):
        if os.getppid() != parent:
            return
    try:
        kind, parameters, data, figure, title, path, dpi = requests.recv()
    except (EOFError, OSError):
        return
    try:
        res = Results(kind=kind, parameters=parameters, provenance={}, **data)
        save_figure(res.plot(figure, title=title), path, dpi=dpi)
        answer = "saved"
    except BaseException:  # noqa: BLE001 - the parent draws it and reports any error
        answer = "failed"
    try:
        replies.send(answer)
    except OSError:
        pass
