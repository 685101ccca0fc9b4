"""Sweeps over one or more parameters of a case file, in parallel, resumable.

Each point of the grid is a picklable work item -- the case data of
:mod:`rotorlab.cases` (a dict), the values of the swept parameters and the kind of work
(``"stability"``, ``"response"``, ``"trim"``, ``"modes"``) -- computed by
:func:`compute_point` in a worker: a local process (:class:`ProcessPoolExecutor`, the
default), a Dask ``distributed`` cluster (``scheduler=ADDRESS``) or in-process
(``workers=1``).  Stability and response points run :meth:`rotorlab.analysis.Analysis.run`
and :func:`rotorlab.analysis.quasilinearize` of the point's case; nothing here adds physics.

With an output folder, every finished point is written at once as its own JSON file
(``points/00012.json``: written to a temporary file, flushed to disk, then renamed, so a
killed sweep leaves whole files only; by a thread of the sweep, which computes on), and
the tidy table and its provenance sidecar (:mod:`rotorlab.results`) are assembled from
those files.  ``resume=True`` skips the points whose files exist, so an interrupted
sweep (Ctrl-C, a killed process, a lost cluster) loses no finished point and redoes none.
A point that fails (trim not converged, no periodic solution, quasilinearization
diverged, bad input for that value) is recorded with its error and the sweep goes on.
Mode labels are tracked along the first swept parameter (:mod:`rotorlab.runner.tracking`).

The package, by concern (each module's names are re-exported here where public):

================================  ========================================================
:mod:`rotorlab.runner.points`     one point: the work item, :func:`compute_point`, the
                                  record; :func:`solve_response`, :func:`response_harmonics`
:mod:`rotorlab.runner.plan`       the plan: :func:`plan_sweep` (the effective case file)
:mod:`rotorlab.runner.folder`     the output folder: created or checked and resumed, the run
                                  log; :func:`read_points`
:mod:`rotorlab.runner.local`      local worker processes; :func:`available_cpus`
:mod:`rotorlab.runner.cluster`    a Dask cluster: :func:`dask_batches`, the ``DASK_*``
                                  bounds (set them in that module)
:mod:`rotorlab.runner.tracking`   mode labels tracked along the first parameter
:mod:`rotorlab.runner.sweep`      :func:`run_sweep`: the plan, the folder, the executor, the
                                  table
================================  ========================================================

>>> from rotorlab.runner import run_sweep
>>> res = run_sweep("soft-inplane", {"mu": [0.0, 0.2]}, workers=1,
...                 progress=False)  # doctest: +SKIP
>>> res.table.columns.tolist()  # doctest: +SKIP
['mu', 'k', 'mode', 'real', 'imag', 'damping_ratio', 'unstable', 'error']
"""

from __future__ import annotations

from rotorlab._folder import POINTS_FOLDER, point_path
from rotorlab.runner.cluster import dask_batches
from rotorlab.runner.folder import read_points
from rotorlab.runner.local import available_cpus
from rotorlab.runner.plan import plan_sweep
from rotorlab.runner.points import (
    compute_point,
    compute_points,
    response_harmonics,
    solve_response,
)
from rotorlab.runner.sweep import SweepInterrupted, run_sweep

__all__ = [
    "POINTS_FOLDER",
    "SweepInterrupted",
    "available_cpus",
    "compute_point",
    "compute_points",
    "dask_batches",
    "plan_sweep",
    "point_path",
    "read_points",
    "response_harmonics",
    "run_sweep",
    "solve_response",
]
