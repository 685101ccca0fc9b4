"""One case, one answer (issue 13, "Done when"): a case drawn at random gives the same
result through every door -- bit-identical exponents, or the same named error.

The doors: the Python ``Analysis(case, **keywords)``; ``rotorlab stability --case FILE``
with the case written to a file (``CaseFile.from_objects(...).to_toml()``);
``rotorlab stability`` with the same case given as flags on the shipped base case; and
``rotorlab sweep --case FILE`` (one point).  The drawn case varies every part a door can
name (aerodynamics, inflow, procedure, model, solver, the trim's solver), their options,
the mode counts and basis, k, the Fourier samples, a blade value, the advance ratio and
the trim's numerical settings (``n_psi``, ``span_points``).

Nothing here compares rotorlab with its own earlier output: each door must equal the
others exactly, which is what "one case, one answer" means.  A second test writes every
registered part with options away from their defaults into a case file and through
``with_overrides`` and reads it back unchanged.
"""

from __future__ import annotations

import contextlib
import io
import json

import attrs
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotorlab import cases
from rotorlab._fields import NUMERIC_KINDS, option_defaults, option_fields, spec_of
from rotorlab.analysis import Analysis, AnalysisSettings
from rotorlab.cli.main import main
from rotorlab.errors import RotorlabError
from rotorlab.registry import get_registry, registries

# -- the drawn case ----------------------------------------------------------------------
AERO = st.one_of(
    st.fixed_dictionaries(
        {"name": st.just("quasi-steady")},
        optional={
            "cd0": st.sampled_from([0.0, 0.008, 0.012]),
            "tip_loss": st.sampled_from([0.97, 1.0]),
            "reverse_flow": st.sampled_from([-1, 0, 1]),
        },
    ),
    st.fixed_dictionaries(
        {"name": st.just("compressible")},
        optional={"tip_mach": st.sampled_from([0.3, 0.5])},
    ),
)
INFLOW = st.one_of(
    st.fixed_dictionaries({"name": st.sampled_from(["uniform", "drees", "pitt-peters"])}),
    st.fixed_dictionaries({"name": st.just("glauert")}, optional={"k_x": st.just(1.0)}),
)
SOLVER = st.one_of(
    st.fixed_dictionaries(
        {"name": st.just("transition-matrix")},
        optional={"steps": st.sampled_from([96, 126]), "sampling": st.just("endpoint")},
    ),
    st.fixed_dictionaries({"name": st.just("magnus4")}, optional={"steps": st.just(64)}),
)
MODEL = st.one_of(
    st.fixed_dictionaries(
        {"name": st.just("cflt"), "modes": st.sampled_from([(1, 1, 1), (2, 1, 1)])},
        optional={"aero_points": st.just((6, 10, 4))},
    ),
    st.fixed_dictionaries(
        {"name": st.just("flap-lag"), "modes": st.sampled_from([(1, 1), (2, 2)])}
    ),
)
CASES = st.fixed_dictionaries(
    {
        "base": st.sampled_from(["soft-inplane", "stiff-inplane"]),
        "mu": st.sampled_from([0.0, 0.15, 0.3]),
        "aero": AERO,
        "inflow": INFLOW,
        "procedure": st.sampled_from(["propulsive", "moment"]),
        "model": MODEL,
        "basis": st.sampled_from([4, 5]),
        "solver": SOLVER,
        "k": st.sampled_from([(0,), (0, 1)]),
        "samples": st.sampled_from([0, 32]),
        "chord": st.sampled_from([None, 0.05]),
        "trim_solver": st.sampled_from([None, "harmonic-balance"]),
        "trim_numerics": st.sampled_from([{}, {"n_psi": 12}, {"span_points": (5, 10, 4)}]),
    }
)


def _opts(part: dict) -> dict:
    return {k: v for k, v in part.items() if k not in ("name", "modes")}


def _python(d: dict):
    """The Python door."""
    overrides = {"mu": d["mu"]}
    trim = {"solver": d["trim_solver"]} if d["trim_solver"] else {}
    trim.update(d["trim_numerics"])  # n_psi, span_points: TrimSettings' fields
    if d["chord"] is not None:
        overrides["chord"] = d["chord"]
    return Analysis(
        cases.get_case(d["base"]),
        aerodynamics=d["aero"]["name"],
        aerodynamics_options=_opts(d["aero"]),
        inflow=d["inflow"]["name"],
        inflow_options=_opts(d["inflow"]),
        procedure=d["procedure"],
        model=d["model"]["name"],
        model_options=_opts(d["model"]),
        modes=d["model"]["modes"],
        basis=d["basis"],
        solver=d["solver"]["name"],
        solver_options=_opts(d["solver"]),
        k=d["k"],
        samples=d["samples"] or None,
        trim_options=trim or None,
        **overrides,
    )


def _kv(flag: str, options: dict) -> list[str]:
    out = []
    for k, v in options.items():
        text = ",".join(map(str, v)) if isinstance(v, tuple) else str(v)
        out += [flag, f"{k}={text}"]
    return out


def _flags(d: dict) -> list[str]:
    """The same case as flags on the shipped base case."""
    args = ["--case", d["base"], "--mu", str(d["mu"])]
    args += ["--aero", d["aero"]["name"], *_kv("--aero-option", _opts(d["aero"]))]
    args += ["--inflow", d["inflow"]["name"], *_kv("--inflow-option", _opts(d["inflow"]))]
    args += ["--procedure", d["procedure"], "--model", d["model"]["name"]]
    args += _kv("--model-option", _opts(d["model"]))
    args += ["--modes", ",".join(map(str, d["model"]["modes"])), "--basis", str(d["basis"])]
    args += ["--solver", d["solver"]["name"], *_kv("--solver-option", _opts(d["solver"]))]
    args += ["--k", ",".join(map(str, d["k"])), "--samples", str(d["samples"])]
    if d["chord"] is not None:
        args += ["--set", f"chord={d['chord']}"]
    if d["trim_solver"]:
        args += ["--trim-solver", d["trim_solver"]]
    for key, value in d["trim_numerics"].items():  # the trim's numerical settings
        flag = {"n_psi": "--trim-n-psi", "span_points": "--trim-span-points"}[key]
        args += [flag, ",".join(map(str, value)) if isinstance(value, tuple) else str(value)]
    return args


def _cli(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(argv)
    return status, out.getvalue(), err.getvalue()


def _named_error(stderr: str) -> str:
    """``TrimError`` of ``rotorlab CMD: error: TrimError: ...``."""
    return stderr.split("error: ", 1)[1].split(":", 1)[0]


def _exponents(stability: dict, upper: bool = False) -> list[tuple]:
    return [
        (k, e.mode, e.real, e.imag)
        for k in sorted(stability)
        for e in (stability[k].upper() if upper else stability[k].exponents)
    ]


@settings(
    max_examples=6,
    deadline=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)
@given(d=CASES)
def test_every_door_gives_one_answer(d, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("door")
    analysis = _python(d)
    try:
        stability = analysis.run().stability
        ref, upper, error = _exponents(stability), _exponents(stability, upper=True), None
    except RotorlabError as exc:
        ref, upper, error = None, None, type(exc).__name__
    path = tmp / "case.toml"
    path.write_text(cases.CaseFile.from_objects(analysis.case, analysis.settings).to_toml())
    for argv in (
        ["stability", "--case", str(path), "--json"],
        ["stability", *_flags(d), "--json"],
    ):
        status, out, err = _cli(argv)
        if error is None:
            assert status == 0, err
            got = [(e["k"], e["mode"], e["real"], e["imag"]) for e in json.loads(out)["exponents"]]
            assert got == ref, argv
        else:
            assert status == 2 and _named_error(err) == error, (argv, err)
    out_dir = tmp / "sweep"
    status, _out, err = _cli(
        ["sweep", "--case", str(path), "--mu", str(d["mu"]), "--out", str(out_dir)]
        + ["--workers", "1", "--no-plot", "--no-progress"]
    )
    (record,) = (json.loads(p.read_text()) for p in (out_dir / "points").glob("*.json"))
    if error is None:
        assert status == 0 and record["status"] == "ok", err
        assert [(r["k"], r["mode"], r["real"], r["imag"]) for r in record["rows"]] == upper
    else:
        assert record["status"] == "failed" and record["error"].startswith(error), record


def test_the_shipped_defaults_are_the_defaults():
    """Defaults are one set: the shipped paper cases state the settings' own defaults
    (every door starts from the same settings)."""
    for name in cases.available():
        s = cases.load(name).settings
        assert s.effective_modes == AnalysisSettings().effective_modes  # stated as (2, 2, 2)
        assert attrs.evolve(s, modes=None) == AnalysisSettings(), name


# -- every registered part round-trips ---------------------------------------------------
def _away(field: attrs.Attribute, default):
    """A value of ``field`` other than its default, inside its declared range (None when
    none can be drawn without knowing the part: an array, a table, another part)."""
    spec = spec_of(field)
    if spec.choices is not None:
        others = [c for c in spec.choices if c != default]
        return others[0] if others else None
    if spec.kind == "bool":
        return not default
    if spec.kind == "integer":
        lo = int(spec.low) if spec.low is not None else 0
        hi = int(spec.high) if spec.high is not None else lo + 100
        value = (default + 1) if isinstance(default, int) and default + 1 <= hi else lo
        return value if value != default else None
    if spec.kind in NUMERIC_KINDS and isinstance(default, int | float):
        lo = spec.low if spec.low is not None else default - 1.0
        hi = spec.high if spec.high is not None else default + 1.0
        value = 0.75 * default + 0.25 * hi if default < hi else 0.75 * default + 0.25 * lo
        return value if value != default and lo <= value <= hi else None
    return None


def _parts():
    for group, reg in registries().items():
        for name in reg.names():
            yield group, name, reg.get(name)


#: a part of each registered blade to change one option of (their required options given)
_BLADES = {
    "uniform": lambda: cases.get_case("soft-inplane").blade,
    "rigid": lambda: get_registry("rotorlab.blades").resolve(
        "rigid", flap_frequency=1.1, lag_frequency=0.7
    ),
}


def _ids(value):
    return value if isinstance(value, str) else getattr(value, "__name__", str(value))


@pytest.mark.parametrize(("group", "name", "cls"), list(_parts()), ids=_ids)
def test_every_part_round_trips_its_options(group, name, cls):
    """Each option of each registered part, set away from its default, survives
    ``with_overrides`` (the case's parts) and a case file (dumps -> loads), and keeps every
    other option.  (A tabulated blade is a CSV file in a case file: tests/blade.)"""
    base = cases.load("soft-inplane")
    defaults = option_defaults(cls)
    reg = get_registry(group)
    if group == "rotorlab.blades" and name not in _BLADES:
        pytest.skip("a tabulated blade is written as its CSV file")
    checked = 0
    for option, field in option_fields(cls).items():
        if option in ("modes", "basis") or option not in defaults:
            continue
        value = _away(field, defaults[option])
        if value is None:
            continue
        case, s = base.case, base.settings
        try:
            if group == "rotorlab.blades":
                before = _BLADES[name]()
                part = attrs.evolve(before, **{option: value})
            elif group != "rotorlab.models":
                before = reg.resolve(name)
                part = reg.resolve(name, **{option: value})
        except RotorlabError:
            continue  # this value needs other options (a cross-field rule): not drawable
        if group in ("rotorlab.aerodynamics", "rotorlab.blades"):
            what = "aerodynamics" if group == "rotorlab.aerodynamics" else "blade"
            case = attrs.evolve(case, **{what: before})
            assert getattr(case.with_overrides(**{option: value}), what) == part, option
            case = attrs.evolve(case, **{what: part})
        elif group == "rotorlab.models":
            s = attrs.evolve(s, model=cls, model_options={option: value}, modes=cls.default_modes)
        elif group == "rotorlab.periodic_solvers":
            s = attrs.evolve(s, solver=part, trim=attrs.evolve(s.trim, solver=part))
        elif group == "rotorlab.trim":
            s = attrs.evolve(s, trim=attrs.evolve(s.trim, procedure=part))
        elif group == "rotorlab.inflow":
            s = attrs.evolve(s, trim=attrs.evolve(s.trim, inflow=part))
        back = cases.loads(cases.CaseFile.from_objects(case, s).to_toml())
        assert back.case.blade == case.blade and back.case.aerodynamics == case.aerodynamics
        assert back.settings == s, (name, option)
        checked += 1
    assert checked or not defaults, f"no option of {name} was drawn"
