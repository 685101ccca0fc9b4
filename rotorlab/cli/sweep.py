"""A sweep of a case over one or more parameters: the tidy table, its provenance and a plot.

The main job: ``rotorlab sweep --out results`` runs the stability sweep of the embedded
default (the paper's soft in-plane rotor, propulsive trim, mu = 0 ... 0.4 by 0.05, k = 0, 1,
2) with a progress bar, in parallel over the local CPUs, and writes
``results/results.csv`` (one row per mu, k and mode: ``mu, k, mode, real, imag,
damping_ratio, unstable, error``), ``results/results.json`` (provenance), ``results/case.toml`` (the
case that ran) and ``results/stability.png``.

Examples::

    rotorlab sweep --out results
    rotorlab sweep --case soft-inplane --procedure propulsive --mu 0:0.4:0.02 --k 0,1,2 --out DIR
    rotorlab sweep --case my-rotor.toml --out DIR            # the file's [sweep] section
    rotorlab sweep --param lag_frequency=0.6:0.8:0.05 --set mu=0.3 --k 0 --out DIR
    rotorlab sweep --mu 0:0.4:0.1 --param C_W=0.005,0.0075 --kind trim --out DIR
    rotorlab sweep --out DIR --resume                       # after Ctrl-C or a killed run
    rotorlab sweep --out DIR --scheduler tcp://127.0.0.1:8786   # on a Dask cluster

Parameters: any flat case parameter (``mu``, ``C_W``, ``lock_number``, ``cd0``,
``damping_lag`` ...) and ``flap_frequency``, ``lag_frequency``, ``torsion_frequency`` (the
blade rebuilt from the target rotating frequency); several make a grid.  Values:
``START:STOP:STEP``, ``a,b,c`` or one value.  Every finished point is written to
``DIR/points/`` at once; ``--resume`` skips those; a failing point is recorded with its
error (exit status 1) and the sweep goes on.
"""

from __future__ import annotations

import argparse
import signal
import sys
import time
from pathlib import Path
from typing import Any

from rotorlab.cli._common import DEFAULT_MAX_POINTS, parse_spec
from rotorlab.cli._figure import FigureProcess
from rotorlab.cli._flags import add_case_option, add_steps, case_from_args
from rotorlab.errors import InputError
from rotorlab.plotting import save_figure
from rotorlab.plotting.tables import FIGURES

__all__ = ["STEPS", "add_arguments", "run"]

#: the steps every point runs (their flags: rotorlab.cli._flags)
STEPS = (
    "blade",
    "aerodynamics",
    "inflow",
    "procedure",
    "trim solver",
    "model",
    "solver",
    "analysis",
    "flight",
)

_FORMATS = ("png", "pdf", "svg")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Options of ``rotorlab sweep``."""
    add_case_option(parser)
    parser.add_argument(
        "--kind",
        default=None,
        choices=("stability", "response", "trim", "modes"),
        help="what each point computes (default: the case's sweep.kind, stability)",
    )
    parser.add_argument(
        "--mu",
        dest="mu_spec",
        default=None,
        metavar="SPEC",
        help="advance ratios, e.g. 0:0.4:0.05",
    )
    parser.add_argument(
        "--param",
        action="append",
        metavar="NAME=SPEC",
        help="another swept parameter (repeatable), e.g. lag_frequency=0.6:0.8:0.05",
    )
    parser.add_argument(
        "--out", default="results", metavar="DIR", help="output folder (default %(default)s)"
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue the sweep in --out (finished points are kept)",
    )
    parser.add_argument(
        "--overwrite", action="store_true", help="discard a sweep already in --out and start again"
    )
    parser.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="local worker processes (default: the CPUs; 1: in this process)",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run the points on the Dask distributed scheduler at ADDRESS",
    )
    parser.add_argument(
        "--max-points",
        type=int,
        default=DEFAULT_MAX_POINTS,
        metavar="N",
        help="largest grid accepted (default %(default)s)",
    )
    parser.add_argument(
        "--format", default="png", choices=_FORMATS, help="format of the figure (default png)"
    )
    parser.add_argument("--no-plot", action="store_true", help="do not draw the figure")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_steps(parser, STEPS)


def _parameters(args: argparse.Namespace) -> dict[str, Any]:
    params: dict[str, Any] = {}
    if args.mu_spec is not None:
        params["mu"] = parse_spec(args.mu_spec, "--mu")
    for item in args.param or []:
        name, sep, spec = item.partition("=")
        name = name.strip()
        if not sep or not name or not spec.strip():
            raise InputError(
                f"--param expects NAME=SPEC (e.g. C_W=0.005,0.006), got {item!r}",
                parameter="--param",
            )
        if name in params:
            raise InputError(f"--param {name} is given twice", parameter="--param")
        params[name] = parse_spec(spec, f"--param {name}")
    return params


def _outcomes(res: Any) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """The table's rows of the points that succeeded and of those that failed
    (``Results.ok``'s and ``Results.failures``', without pandas)."""
    from rotorlab.results import failed  # start-up: as run_sweep in _sweep

    ok: list[dict[str, Any]] = []
    bad: list[dict[str, Any]] = []
    for r in res.rows:
        (bad if failed(r) else ok).append(r)
    return ok, bad


def _summary(res: Any) -> list[str]:
    """The least damped mode of every point at the largest k, from the table's rows (no
    pandas: the sweep's process never imports it), then :func:`_stability_lines`."""
    if res.kind != "stability":
        return []
    ok, _ = _outcomes(res)
    if not ok:
        return []
    kmax = max(int(r["k"]) for r in ok)
    lines = [f"# least damped mode per point (k = {kmax})"]
    top: dict[tuple, dict[str, Any]] = {}  # per point, its first row of the largest real
    for r in sorted((r for r in ok if int(r["k"]) == kmax), key=lambda r: r["real"], reverse=True):
        top.setdefault(tuple(r[p] for p in res.parameters), r)
    head = " ".join(f"{p:>10}" for p in res.parameters)
    lines.append(f"{head} {'mode':<10} {'real':>11} {'imag':>9}")
    for point in sorted(top):
        r = top[point]
        vals = " ".join(f"{v:10.4g}" for v in point)
        lines.append(f"{vals} {r['mode']:<10} {r['real']:+11.6f} {r['imag']:9.5f}")
    return lines + _stability_lines(res, ok)


def _stability_lines(res: Any, ok: list[dict[str, Any]]) -> list[str]:
    """Which modes cross zero and where (the table's sign changes along the first
    parameter, results.Results.crossing_rows), and the modes unstable without a crossing.
    The estimate is the straight line's zero between the two points, which a curved
    real part can put far off (the soft in-plane lag 2 at k = 2 on the 0.05 grid: 0.0068,
    where ``Results.refine_crossings`` finds 0.0166), so it is called linear.  ``ok``: the
    rows of the points that succeeded (:func:`_outcomes`)."""
    x = res.parameters[0]
    crossings = res.crossing_rows
    lines = []
    for c in crossings:
        others = ", ".join(f"{p} = {c[p]:g}" for p in res.parameters[1:])
        what = "becomes unstable" if c["direction"] == "destabilising" else "becomes stable"
        lines.append(
            f"# {c['mode']} (k = {c['k']}) {what} between {x} = {c['low']:g} and "
            f"{c['high']:g} (linear estimate {c['estimate']:.4g})"
            + (f" at {others}" if others else "")
        )
    crossing = {(c["mode"], int(c["k"])) for c in crossings}
    modes: dict[tuple[str, int], bool] = {}  # (mode, k) -> unstable at every point
    for r in ok:
        key = (r["mode"], int(r["k"]))
        modes[key] = modes.get(key, True) and bool(r["unstable"])
    for (mode, k), unstable in sorted(modes.items()):
        if (mode, k) not in crossing and unstable:
            lines.append(f"# {mode} (k = {k}) is unstable at every point of the sweep")
    return lines


def run(args: argparse.Namespace) -> int:
    """Run ``rotorlab sweep``; returns the exit status (0, or 1 when a point failed)."""
    helper = (
        FigureProcess.start() if getattr(args, "_console", False) and not args.no_plot else None
    )
    try:
        return _sweep(args, helper)
    finally:
        if helper is not None:
            helper.close()


def _sweep(args: argparse.Namespace, helper: FigureProcess | None) -> int:
    # start-up: the runner and the analysis (scipy); not for --help
    from rotorlab.runner import run_sweep

    out = Path(args.out)
    if args.resume and args.case is None and (out / "case.toml").is_file():
        args.case = str(out / "case.toml")  # resume what the folder holds
    cf = case_from_args(args, STEPS)
    params = _parameters(args)
    if args.resume and args.case == str(out / "case.toml") and not params:
        params = None  # the folder's own grid
    t0 = time.perf_counter()
    try:
        res = run_sweep(
            cf,
            params or None,
            kind=args.kind,
            out=out,
            workers=args.workers,
            scheduler=args.scheduler,
            resume=args.resume,
            overwrite=args.overwrite,
            progress=not args.no_progress,
            max_points=args.max_points,
            command=["rotorlab", *sys.argv[1:]],
        )
    except KeyboardInterrupt as exc:
        from rotorlab.runner import read_points  # start-up: as run_sweep above

        signum = getattr(exc, "signum", int(signal.SIGINT))
        done = len(read_points(out))
        print(
            f"rotorlab sweep: interrupted ({signal.Signals(signum).name}): {done} finished "
            f"points are saved in {str(out)!r}; 'rotorlab sweep --out {out} --resume' "
            "continues",
            file=sys.stderr,
        )
        return 128 + signum
    wall = time.perf_counter() - t0
    _, failures = _outcomes(res)
    failed = len(failures)
    n = len(res.records)
    figure = None
    if not args.no_plot and n > failed:
        kind = next(iter(FIGURES[res.kind]))
        figure = out / f"{kind}.{args.format}"
        title = f"{cf.name}: {res.kind} sweep"
        if helper is not None:  # drawn by the helper while this process writes the summary
            helper.request(res, kind, title, figure, dpi=120)
        summary = _summary(res)
        if helper is None or not helper.draw():
            save_figure(res.plot(kind, title=title), figure, dpi=120)
    else:
        summary = _summary(res)
    for line in summary:
        print(line)
    written = ", ".join(str(out / f) for f in ("results.csv", "results.json"))
    last = res.provenance["runs"][-1] if res.provenance.get("runs") else {}
    if last.get("executor") == "none":
        print(
            f"the sweep in {str(out)!r} was already complete with these settings ({n} points, "
            f"{failed} failed): nothing computed; redrawn: {written}"
            + (f", {figure}" if figure else "")
        )
    else:
        print(
            f"{n} points ({failed} failed) in {wall:.2f} s: {written}"
            + (f", {figure}" if figure else "")
        )
    for row in failures:
        vals = ", ".join(f"{p} = {row[p]:g}" for p in res.parameters)
        print(f"FAILED {vals}: {row['error']}", file=sys.stderr)
    return 1 if failed else 0
