"""BLAS threads for small-matrix work: one by default, so the cores are not oversubscribed.

rotorlab's numerical kernels are many small dense products and solves (2 x 2 to ~60 x 60
batched over a few hundred steps, a harmonic-balance system of a few hundred unknowns).
A multi-threaded BLAS (OpenBLAS, MKL) spends more time waking and synchronising its threads
on such matrices than computing: on 2 cores a harmonic-balance trim point runs several times
slower with the default thread count than with one, and a sweep on a loaded machine 2.6
times slower (``benchmarks/README.md``, "Threads").  So every public entry point runs under
a BLAS thread limit (threadpoolctl), by default 1: :func:`rotorlab.trim.trim`, the
:class:`~rotorlab.analysis.Analysis` doors (``run``, ``sweep``, ``match``),
:func:`~rotorlab.analysis.quasilinearize`, :func:`~rotorlab.models.get_model`,
:func:`~rotorlab.models.floquet_stability`, every periodic solver's hooks (a plugin's
too), and, for the whole process, the ``rotorlab`` command (its BLAS libraries load with
the limit: :func:`limit_before_import`) and the sweep workers (:func:`limit_process`).

Large dense problems are the exception: the eigen-decomposition or LU factorisation of a
harmonic-balance matrix of ``(2 H + 1) n`` >= :data:`SMALL_MATRIX` unknowns does profit
from the threads (measured on 2 cores: 540 unknowns 1.8 times faster with both; 294
unknowns 6.6 times *slower*), so a solver hook whose dense size (the solver's
``_dense_size(system)``, default ``system.n``) reaches it runs with the thread count the
process had before rotorlab limited it, also inside a limited call.

The environment variable ``ROTORLAB_BLAS_THREADS`` sets the limit: a positive integer, or
``0`` (or ``none``) to leave the BLAS thread pool as it is.  The limit is set once per call
tree (nested entry points cost nothing) and restored when the outermost returns.  Without
threadpoolctl installed nothing is limited.
"""

from __future__ import annotations

import functools
import os
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

from rotorlab.errors import InputError

__all__ = [
    "BLAS_VARIABLES",
    "ENV_VAR",
    "SMALL_MATRIX",
    "available_cpus",
    "blas_thread_limit",
    "limit_before_import",
    "limit_process",
    "limited_blas",
    "with_limited_blas",
]

#: Name of the environment variable that sets the BLAS thread limit.
ENV_VAR = "ROTORLAB_BLAS_THREADS"
#: Dense problem size (unknowns) from which a solver hook keeps all BLAS threads.
SMALL_MATRIX = 400

_UNLIMITED = object()  # the state "the process's own thread count"
_state = threading.local()
_controller: Any = None
_process: dict[str, Any] = {}  # the process-wide limit of limit_process: "limit", "original"
F = TypeVar("F", bound=Callable[..., Any])


def blas_thread_limit() -> int | None:
    """The BLAS thread limit from ``ROTORLAB_BLAS_THREADS`` (default 1; None: no limit).

    Raises
    ------
    InputError
        For a value that is not an integer >= 0 or ``none``.
    """
    text = os.environ.get(ENV_VAR, "1").strip().lower()
    if text in ("0", "none", ""):
        return None
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 1:
        raise InputError(
            f"{ENV_VAR} must be a positive integer, or 0 / none for no limit, got {text!r}",
            parameter=ENV_VAR,
        )
    return n


def _get_controller() -> Any:
    """threadpoolctl's controller of the BLAS libraries loaded now.  It knows only the
    libraries loaded when it was made (numpy's OpenBLAS, later scipy's own), so it is made
    again when modules have been imported since (a cheap test: the number of modules)."""
    global _controller
    if _controller is None or (_controller and _controller[1] != len(sys.modules)):
        try:
            # start-up: `rotorlab --help` imports this module; threadpoolctl only when a
            # limit is applied
            from threadpoolctl import ThreadpoolController
        except ImportError:  # pragma: no cover - threadpoolctl is a dependency
            _controller = False
        else:
            count = len(sys.modules)
            _controller = (ThreadpoolController(), count)
    # (a controller of no library is falsy: False means no threadpoolctl)
    return _controller[0] if _controller else False


def _blas_threads(controller: Any) -> int:
    """The largest thread count of the BLAS libraries loaded now."""
    counts = [lib.num_threads for lib in controller.lib_controllers if lib.user_api == "blas"]
    return max(counts, default=1)


def available_cpus() -> int:
    """The CPUs this process may run on (its affinity mask where the platform has one)."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except (AttributeError, OSError):  # pragma: no cover - macOS, Windows
        return max(os.cpu_count() or 1, 1)


#: The variables from which the BLAS libraries read their thread count when they load.
BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")


def limit_before_import() -> None:
    """Have the BLAS libraries of this process load with the limit of :func:`limit_process`
    (for a program rotorlab owns, before it imports numpy: the ``rotorlab`` command).

    Each variable of :data:`BLAS_VARIABLES` the user did not set is set to the limit.
    OpenBLAS then starts no thread pool as numpy and scipy load (each pool thread spins
    ~0.1 s of CPU before it sleeps), and a library loaded at any moment has the limit.
    The thread count the process would have had -- what large dense problems get back
    (:func:`limited_blas`) -- is recorded as the user's variable, or else the CPUs
    available (OpenBLAS's default).  An invalid ``ROTORLAB_BLAS_THREADS`` is left to
    :func:`limit_process`, which raises the error where the command reports it.
    Measured (issue 15, session 6, 6 alternating pairs on the idle 2-core machine, nothing
    set by the user): the README's main job 2.00 -> 1.66 s of CPU, 1.21 -> 1.13 s wall."""
    try:
        n = blas_thread_limit()
    except InputError:
        return
    if n is None:
        return
    given = [os.environ.get(var, "").strip() for var in BLAS_VARIABLES]
    counts = [int(v) for v in given if v.isdigit() and int(v) > 0]
    _process.setdefault("original", counts[0] if counts else available_cpus())
    for var in BLAS_VARIABLES:
        os.environ.setdefault(var, str(n))


def limit_process() -> int | None:
    """Limit the BLAS threads of the whole process to ``ROTORLAB_BLAS_THREADS`` (default
    1), for programs rotorlab owns: the ``rotorlab`` command and the sweep workers.
    Idempotent; returns the limit (None: none set).  :func:`limited_blas` then has nothing
    to do, except for large dense problems, which get the process's original threads."""
    n = blas_thread_limit()
    if n is None:
        return None
    if _process.get("limit") == n and _process.get("modules") == len(sys.modules):
        return n
    controller = _get_controller()  # made anew if modules (maybe a BLAS) were imported
    if controller is False:  # no threadpoolctl
        return None
    # with no BLAS library loaded yet (the command limits its process before numpy is
    # imported) the limit is recorded all the same: limited_blas applies it to the
    # libraries loaded since (else numpy's OpenBLAS kept its default threads for the
    # whole command, and a sweep's forked workers restarted its thread pool: issue 15)
    if any(lib.user_api == "blas" for lib in controller.lib_controllers):
        _process.setdefault("original", _blas_threads(controller))
    for lib in controller.lib_controllers:
        # only where the count differs: a forked worker inherits the sweep's limit, and
        # setting it again makes OpenBLAS start the thread pool its fork handler shut down,
        # whose new threads spin ~0.1 s each before they sleep (issue 15)
        if lib.user_api == "blas" and lib.num_threads != n:
            lib.set_num_threads(n)  # kept: not a context
    _process.update(limit=n, modules=len(sys.modules))
    return n


@contextmanager
def limited_blas(size: int | None = None) -> Iterator[None]:
    """Run the block with the BLAS thread limit (re-entrant: inner uses are free).

    Parameters
    ----------
    size : int, optional
        Size of the dense problem of the block; from :data:`SMALL_MATRIX` on, the block runs
        with the thread count the process had before rotorlab limited it (also inside a
        limited block or a limited process).
    """
    outer = getattr(_state, "limit", None)  # set by an enclosing block of this thread
    if "limit" in _process:
        limit_process()  # again if a library was loaded since (also inside a block)
    current = outer if outer is not None else _process.get("limit")
    small = size is None or size < SMALL_MATRIX
    want = blas_thread_limit() if small else _UNLIMITED
    if want is None or want == current or (want is _UNLIMITED and current is None):
        yield  # no limit asked, already in force, or never limited
        return
    controller = _get_controller()
    if not controller:
        yield
        return
    if want is _UNLIMITED:
        limits = _process.get("original") or getattr(_state, "original", None)
    else:
        if current is None:  # the outermost limit: remember what it replaces
            _state.original = _blas_threads(controller)
        limits = want
    if limits is None:  # pragma: no cover - a limit always records the original first
        yield
        return
    _state.limit = want
    try:
        with controller.limit(limits=limits, user_api="blas"):
            yield
    finally:
        _state.limit = outer


def with_limited_blas(func: F) -> F:
    """Decorator: call ``func`` under :func:`limited_blas`.  For a method ``(self,
    system, ...)`` whose object has ``_dense_size(system)``, that is the problem size."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        size = None
        if len(args) >= 2 and hasattr(args[0], "_dense_size"):
            try:
                size = int(args[0]._dense_size(args[1]))
            except Exception:  # a bad system is reported by the hook itself
                size = None
        with limited_blas(size):
            return func(*args, **kwargs)

    wrapper.__rotorlab_limited__ = True  # type: ignore[attr-defined]
    return wrapper  # type: ignore[return-value]
