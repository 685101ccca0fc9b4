"""Case files (rotorlab.cases): the shipped cases are the paper's configurations, a file
round-trips (show -> load -> dump -> load), dimensional values convert as hand
arithmetic says, and every bad key or value is a CaseFileError naming its key path and the
expected form.

Independent values: the shipped cases (the only definition of the paper's cases) are
compared with the values the seed paper states in its section 4.1; the dimensional
conversions with plain arithmetic
in this file (EI / (m0 Omega^2 R^4), 425 rpm = 425 * 2 pi / 60 rad/s); a retargeted lag
frequency with the target itself, through the blade's own rotating modes.
"""

from __future__ import annotations

import math

import attrs
import pytest

from rotorlab import cases
from rotorlab._fields import option_values as _init_options
from rotorlab.cases import get_case
from rotorlab.errors import InputError


def _same_case(a, b) -> None:
    assert a.blade == b.blade  # attrs equality of every sectional value and stiffness
    assert type(a.aerodynamics) is type(b.aerodynamics)
    assert _init_options(a.aerodynamics) == _init_options(b.aerodynamics)
    assert a.rotor == b.rotor
    assert a.damping == b.damping
    assert a.flight == b.flight


@pytest.mark.parametrize(("name", "lag"), [("soft-inplane", 0.732), ("stiff-inplane", 1.417)])
def test_shipped_case_is_the_paper_configuration(name, lag):
    """The shipped TOML -- the only definition of the paper's cases, which get_case reads --
    states the seed paper's section 4.1: a uniform blade whose first rotating frequencies
    on a 5-mode Galerkin basis are flap 1.125, lag 0.732 (soft) or 1.417 (stiff), torsion
    3.176 per rev, b / R = 0.0275, no pretwist or offsets, e1 = beta_p = 0; 4 blades,
    gamma = 5.5, C_DP = 0.01, full coupling R_C = 1; a = 2 pi, c_d0 = 0.01, B = 1 and the
    exact quasi-steady reversed flow F = -1 (docs/theory.md, Choices); C_W = 0.005 and
    theta_0 = 8.2 deg; propulsive trim, uniform inflow, 2-2-2 modes, the transition matrix
    with 252 steps and a 126-step response, k = 0, 1, 2."""
    from rotorlab.aero.quasisteady import QuasiSteadyAerodynamics

    cf = cases.load(name)
    c = cf.case
    _same_case(c, get_case(name))
    f = c.blade.rotating_modes(flap=1, lag=1, torsion=1, basis=5).frequencies()
    assert [f["flap"][0], f["lag"][0], f["torsion"][0]] == pytest.approx(
        [1.125, lag, 3.176], rel=1e-12
    )
    assert c.blade.chord == 2 * 0.0275 and c.blade.pretwist == 0.0
    assert (c.blade.X_I, c.blade.X_A, c.blade.X_II) == (0.0, 0.0, 0.0)
    assert (c.blade.hub_offset, c.blade.precone) == (0.0, 0.0)
    assert (c.rotor.n_blades, c.rotor.lock_number, c.rotor.parasite_drag) == (4, 5.5, 0.01)
    assert c.rotor.coupling == 1.0
    assert c.aerodynamics == QuasiSteadyAerodynamics(
        lift_slope=2 * math.pi, cd0=0.01, tip_loss=1.0, reverse_flow=-1
    )
    assert c.flight.C_W == 0.005 and math.degrees(c.flight.theta_0) == pytest.approx(8.2, abs=0.01)
    s = cf.settings
    assert (s.trim.procedure.name, s.trim.inflow.name, s.model_name) == (
        "propulsive",
        "uniform",
        "cflt",
    )
    assert s.effective_modes == (2, 2, 2) and s.basis == 5 and s.k == (0, 1, 2)
    # the defaults (benchmarks/README.md, "Issue 15"; the paper's method is
    # solver = "transition-matrix", 252 / 126 steps)
    assert (s.solver.name, s.solver.steps, s.solver.response_steps, s.samples) == (
        "magnus4",
        64,
        126,
        32,
    )
    assert cf.sweep.parameters == {"mu": (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4)}


@pytest.mark.parametrize("name", ["soft-inplane", "stiff-inplane"])
def test_round_trip_show_load_dump_load(name, tmp_path):
    """show -> file -> load -> dumps -> load gives the same data and the same case; a
    case built in Python (case_to_dict) loads back to itself."""
    path = tmp_path / "case.toml"
    path.write_text(cases.named_text(name))
    one = cases.load(path)
    two = cases.loads(cases.dumps(one.data))
    assert two.data == one.data
    _same_case(two.case, one.case)
    assert two.settings == one.settings and two.sweep == one.sweep
    built = get_case(name).with_overrides(C_W=0.006, damping_lag=(0.005, 0.0008), cd0=0.012)
    back = cases.parse(cases.case_to_dict(built))
    _same_case(back.case, built)


def test_base_changes_only_the_given_keys():
    cf = cases.loads('base = "stiff-inplane"\n[flight]\nmu = 0.3\n[sweep]\nC_W = [0.005, 0.006]')
    ref = get_case("stiff-inplane")
    assert cf.case.blade == ref.blade and cf.case.rotor == ref.rotor
    assert cf.case.flight == attrs.evolve(ref.flight, mu=0.3)
    assert cf.sweep.parameters == {"C_W": (0.005, 0.006)}  # the file's grid replaces the base's


def test_dimensional_blade_converts_once():
    """A BO-105-like blade in SI units: each nondimensional value equals the hand
    arithmetic of this test (R = 4.91 m, Omega = 425 rpm, m0 = 6.46 kg/m)."""
    text = """
    [blade]
    kind = "uniform"
    radius = "4.91 m"
    rotor_speed = "425 rpm"
    mass_per_length = "6.46 kg/m"
    flap_stiffness = "2.0e5 N*m**2"
    lag_stiffness = "7.0e5 N*m^2"
    torsion_stiffness = "4.0e4 N*m**2"
    chord = "0.27 m"
    I_m2 = "0.04 kg*m"
    pretwist = "-8 deg"
    [flight]
    theta_0 = "8.2 deg"
    """
    cf = cases.loads(text)
    R, om, m0 = 4.91, 425 * 2 * math.pi / 60, 6.46
    b = cf.case.blade
    assert b.flap_stiffness == pytest.approx(2.0e5 / (m0 * om**2 * R**4), rel=1e-12)
    assert b.lag_stiffness == pytest.approx(7.0e5 / (m0 * om**2 * R**4), rel=1e-12)
    assert b.chord == pytest.approx(0.27 / R, rel=1e-12)
    assert b.I_m2 == pytest.approx(0.04 / (m0 * R**2), rel=1e-12)
    assert b.pretwist == pytest.approx(-8 * math.pi / 180, rel=1e-12)
    assert cf.case.flight.theta_0 == pytest.approx(8.2 * math.pi / 180, rel=1e-12)
    assert b.reference is not None and b.reference.rotor_speed == pytest.approx(om)


def test_frequency_in_hz_is_cycles_per_second():
    """8 Hz on a 425 rpm rotor is 8 / (425 / 60) = 1.1294 per rev (not 2 pi less)."""
    cf = cases.loads('base = "soft-inplane"\n[blade]\nrotor_speed = "425 rpm"\nflap = "8.0 Hz"')
    modes = cf.case.blade.rotating_modes(flap=1, lag=1, torsion=1, basis=5)
    assert modes.flap.frequencies[0] == pytest.approx(8.0 / (425 / 60), rel=1e-9)


def test_lag_frequency_retargets_a_uniform_blade():
    """with_values(lag_frequency=...) on a stiffness-form blade rebuilds it from target
    frequencies: lag moves to the target, flap and torsion stay."""
    data = cases.case_to_dict(get_case("soft-inplane"))
    cf = cases.parse(cases.with_values(data, {"lag_frequency": 0.65}))
    modes = cf.case.blade.rotating_modes(flap=1, lag=1, torsion=1, basis=5)
    assert modes.lag.frequencies[0] == pytest.approx(0.65, abs=1e-10)
    assert modes.flap.frequencies[0] == pytest.approx(1.125, abs=1e-10)
    assert modes.torsion.frequencies[0] == pytest.approx(3.176, abs=1e-10)


BASE = 'base = "soft-inplane"\n'
ERRORS = [
    # (text, key path, words the message must contain)
    (BASE + "[flight]\nmu = 1.5", "flight.mu", ["1.5", "[0, 1]"]),
    (BASE + "[flight]\nmu = nan", "flight.mu", ["nan", "finite"]),
    (BASE + "[flight]\nmu = '0.3'", "flight.mu", ["a number"]),
    (BASE + "[rotor]\nlock_numbr = 5", "rotor.lock_numbr", ["did you mean 'lock_number'"]),
    (BASE + "[rotor]\nC_W = 0.005", "rotor.C_W", ["key of [flight]"]),
    (BASE + "[flight]\ntheta_0 = '8.2 m'", "flight.theta_0", ["[length]", "'8.2 deg'"]),
    (BASE + "[flight]\ntheta_0 = '8,2 deg'", "flight.theta_0", ["decimal comma"]),
    (BASE + "[blade]\nchord = '0.27 m'", "blade.chord", ["blade.radius"]),
    (BASE + "[blade]\nlag = 0.0001", "blade.lag", ["no stiffness gives it"]),
    (BASE + "[blade]\nX_A = 1.0", "blade.X_A", ["chord"]),
    ("[blade]\nkind = 'uniform'\nflap_stiffness = 0.01", "blade.lag_stiffness", ["missing"]),
    ("[flight]\nmu = 0.1", "blade", ["missing [blade]"]),
    (BASE + "[blade]\nkind = 'uniforn'", "blade.kind", ["did you mean 'uniform'"]),
    (BASE + "[trim]\ninflow = 'glauret'", "trim.inflow", ["did you mean 'glauert'"]),
    (BASE + "[trim]\nspan_points = [816, 6]", "trim.span_points", ["three integers"]),
    (BASE + "[solver.options]\nstep = 3", "solver.options.step", ["steps"]),
    (BASE + "[model]\nmodes = [2, 2]", "model.modes", ["3 mode counts"]),
    (BASE + "[model]\nmodes = [6, 2, 2]", "model.modes", ["basis"]),
    (BASE + "[damping]\nlag = [0.005, 2]", "damping.lag[1]", ["[0, 1]"]),
    (BASE + "[sweep]\nmoo = [1, 2]", "sweep.moo", ["unknown sweep parameter"]),
    (BASE + "[sweep]\nmu = {start = 0, stop = 0.4}", "sweep.mu", ["step"]),
    (BASE + "[sweep]\nmu = [0.1, 2.0]", "sweep.mu[1]", ["[0, 1]"]),
    (BASE + "[sweep]\nkind = 'stabilty'", "sweep.kind", ["did you mean 'stability'"]),
    (BASE + "[flight\nmu = 0.1", "case", ["not valid TOML", "line 2"]),
    (BASE + "colour = 'red'", "colour", ["unknown key"]),
    ('base = "soft-inplan"', "base", ["did you mean 'soft-inplane'"]),
]


@pytest.mark.parametrize(("text", "path", "words"), ERRORS, ids=[e[1] for e in ERRORS])
def test_bad_case_files_name_the_key(text, path, words):
    with pytest.raises(cases.CaseFileError) as info:
        cases.loads(text, source="my.toml")
    msg = str(info.value)
    assert isinstance(info.value, InputError)
    assert "\n" not in msg
    assert info.value.diagnostics["key"] == path, msg
    if path != "case":
        assert msg.startswith(f"{path}: "), msg
    for w in words:
        assert w in msg, msg


def test_missing_file_and_unknown_name():
    with pytest.raises(cases.CaseFileError, match="cannot read it"):
        cases.load("no/such/case.toml")
    with pytest.raises(cases.CaseFileError, match="did you mean 'soft-inplane'"):
        cases.load("soft-inplan")


def test_the_documented_full_example_loads():
    """docs/workbench.md's full case file is valid and means what its comments say."""
    import re
    from pathlib import Path

    page = (Path(__file__).parents[2] / "docs" / "workbench.md").read_text()
    block = re.search(r"```toml\n(.*?)```", page, re.S).group(1)
    cf = cases.loads(block)
    assert cf.case.blade.chord == pytest.approx(0.27 / 4.91, rel=1e-12)
    assert cf.case.damping.lag == (0.005, 0.0008)
    assert cf.case.flight.theta_0 == pytest.approx(math.radians(8.2), rel=1e-12)
    assert cf.sweep.size == 9


def test_case_data_is_copied_as_deepcopy_copies_it():
    """copy_data (the parse's and with_values' copy of case data) gives what
    copy.deepcopy gives: equal data, no table or array shared with the original, a table
    met twice copied once, and other objects deep-copied (a tuple holding a list)."""
    import copy
    import datetime

    import numpy as np

    from rotorlab.cases._values import copy_data

    shared = [1.0, 2.0]
    inner = {"x": [shared, "s"]}
    data = {
        "a": inner,
        "b": inner,
        "c": shared,
        "t": (shared, [3]),
        "d": datetime.date(2026, 12, 21),
        "n": np.float64(0.5),
        "z": [None, True, 3, -0.0, "u"],
    }
    got, ref = copy_data(data), copy.deepcopy(data)
    assert got == ref and repr(got) == repr(ref)
    assert got["a"] is got["b"] and got["a"]["x"][0] is got["c"] is got["t"][0]
    assert got["a"] is not inner and got["c"] is not shared and got["t"][1] is not data["t"][1]
    assert type(got["n"]) is np.float64
    got["c"].append(9.0)
    assert shared == [1.0, 2.0]


def test_case_files_share_their_immutable_parts_and_check_them_again(monkeypatch):
    """Two case files with the same part options share the part instance (as they share
    their blade), so what is kept per instance -- the aerodynamics' probes -- is computed
    once for the points of a sweep; other options give another part; a shared part's
    class is checked again each time (one that no longer meets its contract is refused
    with the error a new one gets); a mutable part is never shared."""
    from rotorlab.cases import _reading
    from rotorlab.inflow.base import InflowModel
    from rotorlab.registry import get_registry

    data = cases.load("soft-inplane").data
    a = cases.parse(cases.with_values(data, {"mu": 0.1}))
    b = cases.parse(cases.with_values(data, {"mu": 0.2}))
    c = cases.parse(cases.with_values(data, {"cd0": 0.02, "trim.inflow": "glauert"}))
    assert a.case.aerodynamics is b.case.aerodynamics
    assert a.settings.trim.inflow is b.settings.trim.inflow
    assert a.settings.solver is b.settings.solver
    assert c.case.aerodynamics is not a.case.aerodynamics and c.case.aerodynamics.cd0 == 0.02

    def inflow_class(decorate, name):  # an inflow plugin with one option, k_x
        body = {
            "__annotations__": {"k_x": float},
            "name": name,
            "k_x": 0.5,
            "coefficients": lambda self, mu, lambda_0: (self.k_x, 0.0),
        }
        # the class named as an identifier (attrs < 25 makes a helper class from the name)
        return decorate(type(name.title().replace("-", ""), (InflowModel,), body))

    Frozen = inflow_class(attrs.frozen, "shared-frozen")
    Mutable = inflow_class(attrs.define, "shared-mutable")

    reg = get_registry("rotorlab.inflow")
    reg.register("shared-frozen", Frozen)
    reg.register("shared-mutable", Mutable)
    try:
        for name, shared in (("shared-frozen", True), ("shared-mutable", False)):
            changed = {"trim.inflow": name, "trim.inflow_options.k_x": 0.7}
            one, two = (cases.parse(cases.with_values(data, changed)) for _ in range(2))
            assert (one.settings.trim.inflow is two.settings.trim.inflow) is shared, name
            assert two.settings.trim.inflow.k_x == 0.7
        broken = cases.with_values(data, {**changed, "trim.inflow": "shared-frozen"})
        monkeypatch.setattr(Frozen, "name", InflowModel.name)  # the placeholder again
        with pytest.raises(cases.CaseFileError, match="does not set 'name'") as shared_error:
            cases.parse(broken)
        monkeypatch.setattr(_reading, "_PARTS", {})  # the part built anew
        with pytest.raises(cases.CaseFileError) as new_error:
            cases.parse(broken)
        assert str(shared_error.value) == str(new_error.value)
    finally:
        reg.unregister("shared-frozen")
        reg.unregister("shared-mutable")
