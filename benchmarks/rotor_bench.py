"""Benchmark: one stability point of the rotor on its body (issue 16, item 8).

Run ``python benchmarks/rotor_bench.py`` (``--repeat N``, ``--json``, ``--profile``).  BLAS
is limited to one thread (the targets say "one core").  The rotor: the paper's soft
in-plane blade (cflt, 2-2-2 modes on 5 functions), N = 4, on the ``pitch-roll`` body with
the three Pitt-Peters inflow states: 4 x 12 + 2 x 2 + 3 = 55 states.  Targets:

* one stability point in hover (constant coefficients; trim, the blade's k = 0 system, the
  hub coupling, the 55 x 55 fixed-frame matrix, its eigenvalues and labels) < 50 ms;
* one stability point in forward flight at k = 2 (mu = 0.3: trim, the blade's
  quasilinearization to y^1, the rotor's 64-sample periodic system in multiblade
  coordinates, Floquet over the blade passage with the default transition matrix, labels)
  < 1 s.

The PASS/FAIL status is judged on the process's CPU time (one core's work: on the shared
2-core machine the wall time mostly measures the other jobs); both are printed.  Each
timing is the best of ``--repeat`` runs after one warm-up run (the blade's rotating
modes, its structural tensors and its hub-coupling tensors are built once per blade, as in
a sweep over the flight condition).
"""

from __future__ import annotations

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402


def best(fn, repeat: int) -> tuple[float, float]:
    """(wall, CPU) seconds of the fastest of ``repeat`` runs after a warm-up: on the shared
    machine the process's CPU time is the steadier figure of the two."""
    fn()
    times = []
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        fn()
        times.append((time.perf_counter() - t, time.process_time() - c))
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--profile", action="store_true", help="cProfile both points")
    args = parser.parse_args()

    from rotorlab.analysis import RotorAnalysis
    from rotorlab.cases import get_case

    case = get_case("soft-inplane")
    body = {"inertia_x": 1.81, "inertia_y": 7.19, "height": 0.30}
    hover = RotorAnalysis(
        case, body="pitch-roll", body_options=body, inflow_dynamics="pitt-peters", k=(0,)
    )
    forward = RotorAnalysis(
        case, body="pitch-roll", body_options=body, inflow_dynamics="pitt-peters", k=(2,)
    )
    n_states = hover.run(mu=0.0).rotor.n_states

    def hover_point():
        hover.run(mu=0.0)

    def forward_point():
        forward.run(mu=0.3)

    if args.profile:
        import cProfile
        import pstats

        for fn in (hover_point, forward_point):
            fn()
            prof = cProfile.Profile()
            prof.enable()
            fn()
            prof.disable()
            pstats.Stats(prof).sort_stats("cumulative").print_stats(25)

    hover_wall, hover_cpu = best(hover_point, args.repeat)
    forward_wall, forward_cpu = best(forward_point, max(1, args.repeat // 2))
    results = {
        "states": n_states,
        "hover_point_s": hover_wall,
        "hover_point_cpu_s": hover_cpu,
        "forward_k2_point_s": forward_wall,
        "forward_k2_point_cpu_s": forward_cpu,
        "load_average": os.getloadavg()[0],
    }
    targets = {"hover_point_s": 0.050, "forward_k2_point_s": 1.0}
    if args.json:
        info = {"results": results, "targets": targets, "python": platform.python_version()}
        print(json.dumps(info))
        return
    print(f"rotor on a pitch-roll body with Pitt-Peters inflow: {n_states} states")
    print(f"load average {results['load_average']:.1f} (2 cores)")
    for key, target in targets.items():
        wall, cpu = results[key], results[key.replace("_s", "_cpu_s")]
        status = "PASS" if cpu < target else "FAIL"
        print(
            f"{key:22s} {1e3 * wall:8.1f} ms wall {1e3 * cpu:8.1f} ms CPU   "
            f"target < {1e3 * target:.0f} ms   {status}"
        )


if __name__ == "__main__":
    main()
