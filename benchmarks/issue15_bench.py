"""Benchmark: issue 15's targets, measured side by side in one run.

Run ``python benchmarks/issue15_bench.py`` (``--repeat N``, ``--json``, ``--quick`` skips
the command-line rows, ``--big`` adds the 201-point memory row, ``--workers-only`` runs only
the 1- vs 2-worker rows, ``--dask-map`` adds the 1000-point map on a LocalCluster).  It
prints the machine's load (``os.getloadavg``) before and after: on a loaded machine the
wall-clock rows are upper bounds, the CPU rows (``time.process_time``, one BLAS thread)
much less affected.

Rows:

* the paper's 21-point sweep (soft in-plane, propulsive, mu = 0:0.4:0.02, k = 0, 1, 2)
  through ``Analysis.sweep``: CPU seconds, best of ``--repeat`` after a warm-up (target
  <= 0.5 s);
* one Floquet evaluation of the same system with ``scipy.integrate.solve_ivp`` (DOP853,
  rtol 1e-8, atol 1e-10, the k = 2 system at mu = 0.3, 12 states): the sweep's cost in
  these evaluations (target <= 15), as the ratio of the two best-of-N rows and as the
  median over adjacent pairs (each sweep beside the best of 5 evaluations just after it:
  the VM's speed drifts between rows measured seconds apart);
* the memory a sweep's result keeps per point (tracemalloc after a ``gc.collect``: the
  slope between an 11- and a 31-point result; target < 0.5 MiB), and with ``--big`` the
  peak of a 201-point sweep (target < 400 MiB);
* ``rotorlab --help`` wall time in a fresh process (target < 0.3 s; ``--cli-only``: only
  this row and the next, best and median, bytecode cached);
* the README's main job ``rotorlab sweep --out DIR`` (9 points, table and figure) wall time
  including start-up (target < 3 s on an idle machine);
* ``rotorlab sweep --mu 0:0.4:0.02 --no-plot`` with 1 and 2 workers, run in turn
  (1, 2, 1, 2, ...): the medians of the sweep times the command reports (0.01 s
  resolution), of the same sweep through ``run_sweep`` in a fresh process (ms; what the
  command times) and of the whole command's wall time, and their ratios (target >= 1.7
  on 2 idle cores); and the same ``run_sweep`` on the 4x finer grid (81 points,
  mu = 0:0.4:0.005), where the sweep's fixed serial work (warm start, fork, table) is a
  smaller share;
* beside them, what the machine gives two processes that share nothing: the warm 21-point
  API sweep (three times) alone and in two processes at once, in turn, and the ceiling
  ``2 x alone / pair`` that this sets on any 2-worker speed-up;
* with ``--dask-map``: a 1000-point two-parameter map (mu = 0:0.39:0.01 x C_W =
  0.004:0.0064:0.0001, k = 0, 1, 2) on a ``distributed.LocalCluster`` of 1 and 2 worker
  processes (one thread each; the workers warmed by a 2-point sweep first): points per
  second, the per-point overhead (workers x wall - the points' own compute time, as a
  share of the compute), and the CPU per point of the workers and of the sweep's process
  (scheduler, client and point files: what bounds the throughput of a larger cluster).
  Run it under ``nice``.
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import gc  # noqa: E402
import json  # noqa: E402
import re  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

MIB = 2.0**20


def cpu_best(fn, repeat: int) -> float:
    """Best CPU time (s) of ``repeat`` runs after one warm-up."""
    fn()
    best = float("inf")
    for _ in range(repeat):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def wall_best(cmd: list[str], repeat: int, env: dict[str, str]) -> tuple[float, str]:
    """Best wall time (s) of a command in fresh processes, and its last output."""
    best, out = float("inf"), ""
    for _ in range(repeat):
        t = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
        best = min(best, time.perf_counter() - t)
        out = proc.stdout + proc.stderr
    return best, out


def sweep_seconds(text: str) -> float:
    """The sweep time the command prints ('21 points (0 failed) in 1.92 s: ...')."""
    found = re.findall(r"points \(\d+ failed\) in ([0-9.]+) s", text)
    if not found:
        raise RuntimeError(f"no sweep time in the output: {text[-500:]!r}")
    return float(found[-1])


_SWEEP_21 = ["sweep", "--mu", "0:0.4:0.02", "--no-plot", "--no-progress"]

_RUN_SWEEP = """
import resource, sys, time
import rotorlab.analysis  # what the command has imported when it starts its clock
from rotorlab.cases import load
from rotorlab.runner import run_sweep
cf = load("soft-inplane")
def cpu(who):
    ru = resource.getrusage(who)
    return ru.ru_utime + ru.ru_stime
c0, k0 = cpu(resource.RUSAGE_SELF), cpu(resource.RUSAGE_CHILDREN)
t = time.perf_counter()
grid = sys.argv[3] if len(sys.argv) > 3 else "0:0.4:0.02"
run_sweep(cf, {"mu": grid}, out=sys.argv[1], workers=int(sys.argv[2]),
          overwrite=True, progress=False)
wall = time.perf_counter() - t
# the sweep's process and its (ended, waited-for) workers: CPU seconds, user + system
print(wall, cpu(resource.RUSAGE_SELF) - c0, cpu(resource.RUSAGE_CHILDREN) - k0)
"""


_PAIR = """
import sys, time
import numpy as np
from rotorlab.analysis import Analysis
from rotorlab.cases import get_case
an = Analysis(get_case("soft-inplane"), k=(0, 1, 2))
mus = np.round(np.linspace(0.0, 0.4, 21), 4)
an.sweep("mu", mus)  # warm: the modes, the tensors, the lazy imports
go = float(sys.argv[1])
while time.time() < go:  # both copies of a pair start their clocks together
    time.sleep(0.001)
t = time.perf_counter()
for _ in range(3):
    an.sweep("mu", mus)
print(time.perf_counter() - t)
"""


def pair_rows(env: dict[str, str], repeat: int) -> dict[str, float]:
    """What the machine itself gives two processes: the warm 21-point API sweep (three
    times) in one process alone, and in two processes started together, in turn.  Nothing
    is shared between the two copies (no fork, no parent, no files), so their slowdown is
    the machine's (two vCPUs sharing a host's cache, memory and cores); ``2 x alone / pair``
    bounds any 2-worker speed-up before a sweep's own serial work."""
    alone: list[float] = []
    pair: list[float] = []

    def start(go: float) -> subprocess.Popen:
        cmd = [sys.executable, "-c", _PAIR, repr(go)]
        return subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=env)

    for _ in range(max(1, min(repeat, 3))):
        for copies, out in ((1, alone), (2, pair)):
            go = time.time() + 4.0  # after the imports and the warm-up sweep
            procs = [start(go) for _ in range(copies)]
            walls = [float(p.communicate()[0].split()[-1]) for p in procs]
            out.append(float(np.mean(walls)))
    a, b = float(np.median(alone)), float(np.median(pair))
    return {
        "warm 21-point API sweep x 3, one process alone [s wall]": a,
        "the same, two processes at once: each [s wall]": b,
        "2-worker ceiling set by the machine (2 x alone / pair)": 2.0 * a / b,
    }


def _mean_point_seconds(folder: Path) -> float:
    """The mean of the points' own ``elapsed`` (s) in a sweep folder's point files: the
    time of a point inside its worker, without the sweep's fixed work."""
    times = [json.loads(f.read_text())["elapsed"] for f in (folder / "points").glob("*.json")]
    return float(np.mean(times))


def worker_rows(exe: str, env: dict[str, str], tmp: str, repeat: int) -> dict[str, float]:
    """The 21-point sweep with 1 and 2 local workers, in turn: medians and ratios; and the
    CPU accounting of the ``run_sweep`` runs (the sweep's process and its workers), with
    the speed-up it bounds on 2 idle cores: the 1-worker run's CPU over the larger of the
    2-worker run's CPU shared by 2 cores and the CPU of its sweep's process alone (which
    the workers cannot share: its pandas import, provenance and table) -- an upper bound
    that leaves out the file system's waits and the serial stretches."""
    reported: dict[int, list[float]] = {1: [], 2: []}
    api: dict[int, list[float]] = {1: [], 2: []}
    own: dict[int, list[float]] = {1: [], 2: []}
    kids: dict[int, list[float]] = {1: [], 2: []}
    whole: dict[int, list[float]] = {1: [], 2: []}
    point: dict[int, list[float]] = {1: [], 2: []}
    for _ in range(repeat):
        for w in (1, 2):
            cmd = [exe, *_SWEEP_21, "--workers", str(w), "--out", f"{tmp}/w{w}", "--overwrite"]
            t = time.perf_counter()
            proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
            whole[w].append(time.perf_counter() - t)
            reported[w].append(sweep_seconds(proc.stdout + proc.stderr))
            cmd = [sys.executable, "-c", _RUN_SWEEP, f"{tmp}/a{w}", str(w)]
            proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
            wall, parent, children = (float(x) for x in proc.stdout.split()[-3:])
            api[w].append(wall)
            point[w].append(_mean_point_seconds(Path(f"{tmp}/a{w}")))
            own[w].append(parent)
            kids[w].append(children)
    rows = {}
    for w in (1, 2):
        rows[f"21-point CLI sweep, {w} worker(s) [s, as reported]"] = float(np.median(reported[w]))
    rows["2 workers / 1 worker speed-up"] = float(np.median(reported[1]) / np.median(reported[2]))
    for w in (1, 2):
        rows[f"21-point run_sweep in a fresh process, {w} worker(s) [s]"] = float(np.median(api[w]))
    pairs = np.array(api[1]) / np.array(api[2])
    rows["2 workers / 1 worker speed-up, run_sweep (median of pairs)"] = float(np.median(pairs))
    for w in (1, 2):
        rows[f"21-point run_sweep, {w} worker(s): CPU of the sweep's process [s]"] = float(
            np.median(own[w])
        )
        rows[f"21-point run_sweep, {w} worker(s): CPU of its workers [s]"] = float(
            np.median(kids[w])
        )
    for w in (1, 2):
        rows[f"21-point run_sweep, {w} worker(s): a point's own time, mean [ms]"] = 1e3 * float(
            np.median(point[w])
        )
    rows["2-worker ceiling set by a point's own time (2 x 1-worker / 2-worker)"] = float(
        2.0 * np.median(point[1]) / np.median(point[2])
    )
    one = np.array(own[1]) + np.array(kids[1])
    bound = np.maximum((np.array(own[2]) + np.array(kids[2])) / 2.0, np.array(own[2]))
    rows["2 workers / 1 worker speed-up bounded by the CPU (idle 2 cores; median)"] = float(
        np.median(one / bound)
    )
    for w in (1, 2):
        rows[f"21-point CLI sweep, {w} worker(s) [s wall, whole command]"] = float(
            np.median(whole[w])
        )
    rows["2 workers / 1 worker speed-up, whole command"] = float(
        np.median(whole[1]) / np.median(whole[2])
    )
    # the 4x finer grid: the fixed serial part of a sweep (~0.1 s) a quarter of the share
    fine: dict[int, list[float]] = {1: [], 2: []}
    for _ in range(max(1, min(repeat, 3))):
        for w in (1, 2):
            cmd = [sys.executable, "-c", _RUN_SWEEP, f"{tmp}/f{w}", str(w), "0:0.4:0.005"]
            proc = subprocess.run(cmd, capture_output=True, text=True, env=env, check=True)
            fine[w].append(float(proc.stdout.split()[-3]))
    for w in (1, 2):
        rows[f"81-point run_sweep in a fresh process, {w} worker(s) [s]"] = float(
            np.median(fine[w])
        )
    rows["2 workers / 1 worker speed-up, 81-point run_sweep (median of pairs)"] = float(
        np.median(np.array(fine[1]) / np.array(fine[2]))
    )
    return rows


def dask_map_rows(tmp: str) -> dict[str, float]:
    """The 1000-point two-parameter map on a LocalCluster of 1 and 2 worker processes."""
    import distributed

    from rotorlab.runner import run_sweep

    grid = {
        "mu": [round(0.01 * i, 2) for i in range(40)],
        "C_W": [round(0.004 + 0.0001 * i, 4) for i in range(25)],
    }
    rows = {}
    for w in (1, 2):
        with distributed.LocalCluster(
            n_workers=w,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=":0",
        ) as cluster:
            address = cluster.scheduler_address
            with distributed.Client(address) as client:
                client.wait_for_workers(w, timeout=60)
                warm = {"mu": [0.1, 0.2]}
                run_sweep("soft-inplane", warm, scheduler=address, progress=False)
                cpu0 = client.run(time.process_time)
                parent0 = time.process_time()
                t = time.perf_counter()
                res = run_sweep("soft-inplane", grid, scheduler=address, out=f"{tmp}/map{w}",
                                progress=False)  # fmt: skip
                wall = time.perf_counter() - t
                parent = time.process_time() - parent0
                cpu = sum(c - cpu0[a] for a, c in client.run(time.process_time).items())
        assert len(res.records) == 1000 and not len(res.failures), res.failures
        compute = sum(r["elapsed"] for r in res.records)
        rows[f"1000-point map, LocalCluster, {w} worker(s) [points/s]"] = 1000 / wall
        rows[f"1000-point map, {w} worker(s): per-point overhead [% of compute]"] = (
            100.0 * (w * wall - compute) / compute
        )
        rows[f"1000-point map, {w} worker(s): compute per point [ms]"] = compute  # s/1000 pts
        # CPU per point: the workers' (compute and their share of Dask) and this process's
        # (scheduler, client, point files): the latter bounds the throughput of any cluster
        rows[f"1000-point map, {w} worker(s): workers' CPU per point [ms]"] = cpu
        rows[f"1000-point map, {w} worker(s): sweep process CPU per point [ms]"] = parent
    rows["1000-point map: throughput 2 workers / 1"] = (
        rows["1000-point map, LocalCluster, 2 worker(s) [points/s]"]
        / rows["1000-point map, LocalCluster, 1 worker(s) [points/s]"]
    )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--quick", action="store_true", help="skip the command-line rows")
    parser.add_argument("--big", action="store_true", help="add the 201-point memory row")
    parser.add_argument("--workers-only", action="store_true", help="only the worker rows")
    parser.add_argument("--dask-map", action="store_true", help="add the 1000-point Dask map")
    parser.add_argument("--cli-only", action="store_true", help="only --help and the main job")
    args = parser.parse_args()
    load_before = os.getloadavg()
    if args.workers_only:
        return report(args, load_before, *scaling_rows(args))
    if args.cli_only:
        return report(args, load_before, *cli_rows(args.repeat))

    from scipy.integrate import solve_ivp

    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case

    case = get_case("soft-inplane")
    analysis = Analysis(case, k=(0, 1, 2))
    mus = np.round(np.linspace(0.0, 0.4, 21), 4)

    def sweep():
        sw = analysis.sweep("mu", mus)
        assert not sw.failures, sw.failures
        return sw

    rows: dict[str, float] = {}
    targets: dict[str, tuple[str, float]] = {}
    rows["21-point sweep, k = 0, 1, 2, API [s CPU]"] = cpu_best(sweep, args.repeat)
    targets["21-point sweep, k = 0, 1, 2, API [s CPU]"] = ("<=", 0.5)

    # the same system, one Floquet evaluation by solve_ivp (the peers' way)
    point = analysis.run(mu=0.3)
    system = point.equilibrium.system(2)
    n = system.n

    def ivp():
        def rhs(psi, y):
            return (system.A(psi) @ y.reshape(n, n)).ravel()

        sol = solve_ivp(
            rhs, (0.0, system.period), np.eye(n).ravel(), method="DOP853", rtol=1e-8, atol=1e-10
        )
        return np.linalg.eigvals(sol.y[:, -1].reshape(n, n))

    t_ivp = cpu_best(ivp, args.repeat)
    rows["solve_ivp DOP853 Floquet evaluation, k = 2, mu = 0.3 [ms CPU]"] = 1e3 * t_ivp
    key = "sweep cost in solve_ivp evaluations"
    rows[key] = rows["21-point sweep, k = 0, 1, 2, API [s CPU]"] / t_ivp
    targets[key] = ("<=", 15.0)
    # the same ratio from adjacent pairs: each sweep beside the best of 5 evaluations just
    # after it, so that the VM's drift in speed (~25 % within minutes here) between the two
    # best-of-N rows above does not enter the ratio
    pairs = []
    for _ in range(args.repeat):
        t = time.process_time()
        sweep()
        t_sweep = time.process_time() - t
        pairs.append(t_sweep / cpu_best(ivp, 5))
    key = "sweep cost in solve_ivp evaluations, median of adjacent pairs"
    rows[key] = float(np.median(pairs))
    targets[key] = ("<=", 15.0)

    # memory kept per point by a sweep's result: the slope between a 11- and a 31-point
    # result (what grows with the points; the bounded caches of the last few grids are
    # in both and cancel)
    def retained(count: int) -> tuple[float, int]:
        gc.collect()
        tracemalloc.start()
        base = tracemalloc.get_traced_memory()[0]
        kept = analysis.sweep("mu", np.round(np.linspace(0.0, 0.4, count), 5))
        gc.collect()
        held = tracemalloc.get_traced_memory()[0] - base
        tracemalloc.stop()
        return held, len(kept.results)

    small, big_ = retained(11), retained(31)
    key = "memory retained per sweep point [MiB]"
    rows[key] = (big_[0] - small[0]) / MIB / (big_[1] - small[1])
    targets[key] = ("<", 0.5)
    if args.big:
        gc.collect()
        tracemalloc.start()
        base = tracemalloc.get_traced_memory()[0]
        big = analysis.sweep("mu", np.round(np.linspace(0.0, 0.4, 201), 5))
        peak = tracemalloc.get_traced_memory()[1] - base
        tracemalloc.stop()
        key = "201-point sweep, peak traced memory [MiB]"
        rows[key] = peak / MIB
        targets[key] = ("<", 400.0)
        del big

    if not args.quick:
        more, more_targets = cli_rows(args.repeat)
        rows.update(more)
        targets.update(more_targets)
        more, more_targets = scaling_rows(args)
        rows.update(more)
        targets.update(more_targets)
    report(args, load_before, rows, targets)


def cli_rows(repeat: int) -> tuple[dict[str, float], dict[str, tuple]]:
    """Issue 15 item 3: ``rotorlab --help`` and the README's main job, whole fresh processes
    (best and median of ``repeat`` after one warm-up run that caches the bytecode: the
    environment's PYTHONDONTWRITEBYTECODE is dropped, a user's machine caches it)."""
    import statistics

    exe = shutil.which("rotorlab")
    if exe is None:
        raise SystemExit("the rotorlab command is not on PATH (activate the venv)")
    env = dict(os.environ)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.pop(var, None)  # the command limits its own threads (issue 15 item 2)
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    rows: dict[str, float] = {}
    targets: dict[str, tuple] = {}
    with tempfile.TemporaryDirectory() as tmp:
        jobs = {
            "rotorlab --help": ([exe, "--help"], 0.3),
            "main job: rotorlab sweep --out DIR (9 points, table, figure)": (
                [exe, "sweep", "--out", f"{tmp}/main", "--overwrite", "--no-progress"],
                3.0,
            ),
        }
        for name, (cmd, target) in jobs.items():
            wall_best(cmd, 1, env)  # warm-up: the bytecode cache
            times = [wall_best(cmd, 1, env)[0] for _ in range(max(3, repeat))]
            rows[f"{name} [s wall, best]"] = min(times)
            rows[f"{name} [s wall, median]"] = statistics.median(times)
            targets[f"{name} [s wall, median]"] = ("<", target)
    return rows, targets


def scaling_rows(args: argparse.Namespace) -> tuple[dict[str, float], dict[str, tuple]]:
    """Issue 15 item 4: the worker rows, and with ``--dask-map`` the Dask map's."""
    exe = shutil.which("rotorlab")
    if exe is None:
        raise SystemExit("the rotorlab command is not on PATH (activate the venv)")
    env = dict(os.environ)
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env.pop(var, None)  # the command limits its own threads (issue 15 item 2)
    with tempfile.TemporaryDirectory() as tmp:
        rows = worker_rows(exe, env, tmp, args.repeat)
        rows.update(pair_rows(env, args.repeat))
        if args.dask_map:
            rows.update(dask_map_rows(tmp))
    targets: dict[str, tuple] = {"2 workers / 1 worker speed-up": (">=", 1.7)}
    return rows, targets


def report(args: argparse.Namespace, load_before: tuple, rows: dict, targets: dict) -> None:
    """Print the rows (or their JSON) with the load before and after."""
    load_after = os.getloadavg()
    if args.json:
        out = {"load": [load_before, load_after], "rows": rows, "python": sys.version}
        print(json.dumps(out, indent=2))
        return
    print(f"load average before {load_before[0]:.2f}, after {load_after[0]:.2f} (2-core machine)")
    for name, value in rows.items():
        status = ""
        if name in targets:
            op, target = targets[name]
            ok = {"<": value < target, "<=": value <= target, ">=": value >= target}[op]
            status = f"target {op} {target:g}   {'PASS' if ok else 'FAIL'}"
        print(f"{name:<70} {value:10.3f}   {status}")


if __name__ == "__main__":
    main()
