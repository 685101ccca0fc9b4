"""The paper cases' exponents and trims, written to a JSON file, and two such files compared.

A speed change must leave the numbers alone (issue 15: "the exponents unchanged to
1e-8").  This script is the check a speed change is landed with: run it before and after,
then compare::

    python benchmarks/exponent_baseline.py write before.json
    ... the change ...
    python benchmarks/exponent_baseline.py write after.json
    python benchmarks/exponent_baseline.py compare before.json after.json

It is not a validation (the tests compare with independent references); it says whether a
change moved any number, and by how much.  What is written: for the two shipped cases, both
trim procedures (the moment trim with the paper's theta_0 = 0.1432, alpha_R = 0), the cflt
and flap-lag models, mu = 0, 0.1, ..., 0.4 with the paper's method pinned
(:data:`rotorlab.reproduce.PAPER_METHOD`), k = 0, 1, 2: every labelled exponent and the
trim's controls; and the same with rotorlab's default settings (the 21-point soft in-plane
sweep of issue 15's benchmark, mu = 0:0.4:0.02).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

_CONTROLS = ("theta_0", "theta_1c", "theta_1s", "alpha_R", "lambda_0")


def _record(sweep) -> dict:
    out = {}
    for r in sweep.results:
        mu = round(float(r.trim.mu), 6)
        out[f"mu={mu}"] = {
            "trim": [float(getattr(r.trim, c)) for c in _CONTROLS],
            "exponents": sorted(
                [e.mode, e.k, e.index, float(e.real), float(e.imag)]
                for k in sorted(r.stability)
                for e in r.stability[k].exponents
            ),
        }
    return out


def write(path: str) -> None:
    from rotorlab.analysis import Analysis
    from rotorlab.cases import get_case
    from rotorlab.reproduce import MOMENT, mu_grid, paper_analysis

    data: dict[str, dict] = {}
    for case in ("soft-inplane", "stiff-inplane"):
        for procedure in ("propulsive", "moment"):
            for model in ("cflt", "flap-lag"):
                kw = dict(MOMENT) if procedure == "moment" else {}
                a = paper_analysis(case, procedure, model=model, **kw)
                data[f"paper {case} {procedure} {model}"] = _record(a.sweep("mu", mu_grid(True)))
    a = Analysis(get_case("soft-inplane"), k=(0, 1, 2))
    data["defaults soft-inplane propulsive cflt"] = _record(
        a.sweep("mu", np.round(np.linspace(0.0, 0.4, 21), 4))
    )
    with open(path, "w") as fh:
        json.dump(data, fh, indent=0)
    count = sum(len(p["exponents"]) for s in data.values() for p in s.values())
    print(f"{path}: {len(data)} sweeps, {count} exponents")


def _read(path: str) -> dict:
    try:
        with open(path) as fh:
            return json.load(fh)
    except (OSError, ValueError) as exc:
        raise SystemExit(f"{path}: not a baseline written by this script ({exc})") from None


def compare(a_path: str, b_path: str) -> float:
    a, b = _read(a_path), _read(b_path)
    worst = 0.0
    for name in a:
        sweep_worst = 0.0
        for pt, va in a[name].items():
            vb = b.get(name, {}).get(pt)
            if vb is None:
                print(f"{name} {pt}: not in {b_path}")
                sweep_worst = np.inf
                continue
            if [e[:3] for e in va["exponents"]] != [e[:3] for e in vb["exponents"]]:
                print(f"{name} {pt}: the labels differ")
                sweep_worst = np.inf
                continue
            ea = np.array([e[3:] for e in va["exponents"]])
            eb = np.array([e[3:] for e in vb["exponents"]])
            d = max(
                float(np.max(np.abs(ea - eb))),
                float(np.max(np.abs(np.subtract(va["trim"], vb["trim"])))),
            )
            sweep_worst = max(sweep_worst, d)
        print(f"{name:45s} largest difference {sweep_worst:.3g}")
        worst = max(worst, sweep_worst)
    print(f"largest difference of any exponent or trim control: {worst:.3g}")
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    sub.add_parser("write").add_argument("out")
    c = sub.add_parser("compare")
    c.add_argument("a")
    c.add_argument("b")
    c.add_argument("--tolerance", type=float, default=1e-8)
    args = parser.parse_args()
    if args.cmd == "compare" and not args.tolerance >= 0.0:  # also refuses NaN
        parser.error(f"--tolerance: got {args.tolerance!r}; expected a number >= 0")
    if args.cmd == "write":
        write(args.out)
    else:
        sys.exit(0 if compare(args.a, args.b) <= args.tolerance else 1)


if __name__ == "__main__":
    main()
