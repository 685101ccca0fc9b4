"""Dask sweeps send their points in batches (issue 15: the per-point overhead of a task
shared by a batch): the batch sizes, and a LocalCluster sweep whose tasks are batches and
whose table is the serial sweep's.

Machinery checks: the same Analysis runs on both sides, so the tables must be identical.
"""

from __future__ import annotations

import pandas as pd
import pytest

distributed = pytest.importorskip("distributed")

import rotorlab.runner.cluster as runner_cluster  # noqa: E402
from rotorlab.runner import dask_batches, run_sweep  # noqa: E402

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

#: sizes of the batches computed (a module-level function and list: the task's function
#: is pickled by reference, so the worker threads of this process call this one)
SIZES: list[int] = []
_REAL = runner_cluster.compute_points


def _counting(items):
    SIZES.append(len(items))
    return _REAL(items)


@pytest.mark.parametrize(
    ("points", "workers", "size", "count"),
    [
        (8, 2, 1, 8),  # few points: one per task, as before batching
        (21, 2, 3, 7),  # the paper sweep: ceil(21 / 8) = 3
        (21, 0, 6, 4),  # no worker yet: batched as for one
        (1000, 2, 16, 63),  # the two-parameter map: capped at DASK_MAX_BATCH
        (1000, 64, 4, 250),  # a large cluster: ceil(1000 / 256) = 4
    ],
)
def test_batches_cover_every_point_once_in_order(points, workers, size, count):
    items = [{"index": i} for i in range(points)]
    batches = dask_batches(items, workers)
    assert [it["index"] for b in batches for it in b] == list(range(points))
    assert len(batches) == count
    assert {len(b) for b in batches[:-1]} <= {size} and 1 <= len(batches[-1]) <= size
    assert runner_cluster.DASK_TASKS_PER_WORKER == 4 and runner_cluster.DASK_MAX_BATCH == 16


def test_a_local_cluster_sweep_runs_batches_and_equals_serial(tmp_path, monkeypatch):
    """10 points on 2 workers: 5 tasks of 2 points (worker threads in this process, so
    the patched counter sees every task); the table equals the serial sweep's and every
    point file is written; a client of the caller's on the same cluster still works after
    the sweep (it closed every client of the process before)."""
    params = {"mu": [round(0.04 * i, 2) for i in range(10)]}
    serial = run_sweep("soft-inplane", params, kind="stability", workers=1, progress=False)
    SIZES.clear()
    monkeypatch.setattr(runner_cluster, "compute_points", _counting)
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=False,
        host="127.0.0.1",
        dashboard_address=":0",  # any free port: two clusters at once (xdist) both start
        protocol="tcp",
    ) as cluster:
        with distributed.Client(cluster.scheduler_address) as client:
            client.wait_for_workers(2, timeout=30)
            res = run_sweep("soft-inplane", params, scheduler=cluster.scheduler_address,
                            out=tmp_path, progress=False)  # fmt: skip
            # the caller's own client still works: the sweep closes only its own
            assert client.submit(sum, [1, 2]).result(timeout=30) == 3
    assert sorted(SIZES) == [2, 2, 2, 2, 2]
    pd.testing.assert_frame_equal(res.table, serial.table)
    assert res.provenance["runs"][-1]["executor"] == "dask"
    assert len(list((tmp_path / "points").glob("*.json"))) == 10
