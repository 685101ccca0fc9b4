"""Instructions of one measured region of a Python run, counted by callgrind.

On a virtual machine whose CPU time per instruction drifts (benchmarks/README.md, "Issue 15")
and that exposes no hardware counters to ``perf stat``, the user-space instructions of a
region are the stable figure.  callgrind counts them; instrumentation is switched on only
around the region (valgrind's client requests, through a four-line C library built here
on first use), so the imports and the warm-up run at callgrind's ~50x slow-down without
being counted::

    python benchmarks/instructions.py sweep     # the 21-point k = 0, 1, 2 sweep (warm)
    python benchmarks/instructions.py ivp       # one solve_ivp DOP853 Floquet evaluation

Needs valgrind (with its headers, ``valgrind/callgrind.h``) and a C compiler.  Each command
re-runs itself under ``valgrind --tool=callgrind --instr-atstart=no`` and prints the count.
"""

from __future__ import annotations

import ctypes
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

_SOURCE = """#include <valgrind/callgrind.h>
void region_on(void) { CALLGRIND_ZERO_STATS; CALLGRIND_START_INSTRUMENTATION; }
void region_off(void) { CALLGRIND_STOP_INSTRUMENTATION; CALLGRIND_DUMP_STATS; }
"""


def _library() -> ctypes.CDLL:
    """The client-request library, compiled once into the temporary folder."""
    lib = Path(tempfile.gettempdir()) / "rotorlab-callgrind-region.so"
    if not lib.exists():
        src = lib.with_suffix(".c")
        src.write_text(_SOURCE)
        subprocess.run(["cc", "-O1", "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    return ctypes.CDLL(str(lib))


def _sweep_region(lib: ctypes.CDLL, repeat: int) -> None:
    import numpy as np

    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case

    analysis = Analysis(get_case("soft-inplane"), k=(0, 1, 2))
    mus = np.round(np.linspace(0.0, 0.4, 21), 4)
    analysis.sweep("mu", mus)  # warm: modes, tensors, caches
    lib.region_on()
    for _ in range(repeat):
        analysis.sweep("mu", mus)
    lib.region_off()


def _ivp_region(lib: ctypes.CDLL, repeat: int) -> None:
    import numpy as np
    from scipy.integrate import solve_ivp

    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case

    system = Analysis(get_case("soft-inplane"), k=(0, 1, 2)).run(mu=0.3).equilibrium.system(2)
    n = system.n

    def once() -> None:
        def rhs(psi, y):
            return (system.A(psi) @ y.reshape(n, n)).ravel()

        sol = solve_ivp(
            rhs, (0.0, system.period), np.eye(n).ravel(), method="DOP853", rtol=1e-8, atol=1e-10
        )
        np.linalg.eigvals(sol.y[:, -1].reshape(n, n))

    once()  # warm
    lib.region_on()
    for _ in range(repeat):
        once()
    lib.region_off()


_REGIONS = {"sweep": (_sweep_region, 1), "ivp": (_ivp_region, 3)}


def main() -> None:
    what = sys.argv[1] if len(sys.argv) > 1 else "sweep"
    if what not in _REGIONS:
        raise SystemExit(f"usage: {sys.argv[0]} {{{'|'.join(_REGIONS)}}}")
    region, repeat = _REGIONS[what]
    if os.environ.get("ROTORLAB_IN_CALLGRIND"):
        region(_library(), repeat)
        return
    _library()  # compiled outside valgrind
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "callgrind.out"
        proc = subprocess.run(
            [
                "valgrind",
                "--tool=callgrind",
                "--instr-atstart=no",
                f"--callgrind-out-file={out}",
                sys.executable,
                __file__,
                what,
            ],
            env={**os.environ, "ROTORLAB_IN_CALLGRIND": "1"},
            capture_output=True,
            text=True,
            check=True,
        )
        found = re.findall(r"Collected : (\d+)", proc.stderr)
    if not found:
        raise SystemExit(f"no count in valgrind's output: {proc.stderr[-500:]}")
    total = int(found[-1])
    print(f"{what}: {total / repeat:.4g} instructions per run ({repeat} run(s) counted)")


if __name__ == "__main__":
    main()
