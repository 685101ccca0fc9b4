"""Plugin registry: lazy loading, type checks, duplicate refusal, did-you-mean, resolution.

Reference: docs/plugins.md (behaviour specified by the foundation issue, item 5).
"""

from __future__ import annotations

import pytest

from rotorlab.errors import PluginError
from rotorlab.registry import get_registry, registries

EXPECTED_BUILTINS = {
    "rotorlab.periodic_solvers": {"transition-matrix", "hsu-cheng", "harmonic-balance"},
    "rotorlab.blades": {"uniform", "tabulated"},
    "rotorlab.inflow": {"uniform", "glauert", "drees"},
    "rotorlab.aerodynamics": {"quasi-steady"},
    "rotorlab.trim": {"propulsive", "moment"},
    "rotorlab.models": {"cflt", "flap-lag"},
    "rotorlab.bodies": {"hub-springs", "pitch-roll"},
    "rotorlab.inflow_dynamics": {"pitt-peters"},
}


@pytest.mark.parametrize("group", sorted(EXPECTED_BUILTINS))
def test_builtins_register_through_entry_points_and_load(group):
    reg = get_registry(group)
    assert EXPECTED_BUILTINS[group] <= set(reg.names())
    for name in reg.names():
        cls = reg.get(name)
        assert issubclass(cls, reg.interface)


def test_every_group_has_a_registry():
    assert set(registries()) == set(EXPECTED_BUILTINS)


def test_unknown_name_suggests_close_matches():
    reg = get_registry("rotorlab.inflow")
    with pytest.raises(PluginError, match="did you mean 'glauert'"):
        reg.get("glauret")


def test_unknown_group_suggests():
    with pytest.raises(PluginError, match="rotorlab.inflow"):
        get_registry("rotorlab.inflows")


def test_duplicate_name_is_refused():
    reg = get_registry("rotorlab.periodic_solvers")
    cls = reg.get("transition-matrix")

    class Copy(cls):
        pass

    with pytest.raises(PluginError, match="already registered"):
        reg.register("transition-matrix", Copy)


def test_non_subclass_is_refused():
    reg = get_registry("rotorlab.periodic_solvers")
    with pytest.raises(PluginError, match="must be a subclass"):
        reg.register("not-a-solver", dict)


def test_runtime_registration_round_trip():
    reg = get_registry("rotorlab.periodic_solvers")
    base = reg.get("transition-matrix")

    @reg.register("my-tm")
    class MyTM(base):
        pass

    try:
        assert "my-tm" in reg.names()
        assert isinstance(reg.resolve("my-tm"), MyTM)
    finally:
        reg.unregister("my-tm")
    assert "my-tm" not in reg.names()


def test_name_class_or_instance_are_accepted():
    reg = get_registry("rotorlab.periodic_solvers")
    cls = reg.get("transition-matrix")
    by_name = reg.resolve("transition-matrix")
    by_class = reg.resolve(cls)
    assert type(by_name) is cls and type(by_class) is cls
    assert reg.resolve(by_name) is by_name
    with pytest.raises(PluginError, match="cannot be applied"):
        reg.resolve(by_name, steps=10)
    with pytest.raises(PluginError, match="name, a class or an instance"):
        reg.resolve(3.0)


def _fresh(group: str):
    """A new registry of ``group`` (nothing loaded yet), as the process's own would be."""
    from rotorlab.registry import Registry

    reg = get_registry(group)
    return Registry(group, reg._interface_path, reg.kind)


def test_name_of_imports_only_the_plugin_whose_entry_point_names_the_class():
    """A case file names its parts (rotorlab.cases.settings_to_dict): finding the name of
    one class imports no other plugin of the group (it imported every one, e.g. the
    scipy-ivp plugin with scipy.integrate, before)."""
    from rotorlab.periodic.transition import TransitionMatrixSolver

    reg = _fresh("rotorlab.periodic_solvers")
    assert reg.name_of(TransitionMatrixSolver) == "transition-matrix"
    assert list(reg._loaded) == ["transition-matrix"]
    assert reg.name_of(TransitionMatrixSolver()) == "transition-matrix"


def test_name_of_a_class_registered_by_a_re_export_path(monkeypatch):
    """An entry point naming a re-export (``package:Class``, not the class's own module)
    is still found, by importing the group's plugins to compare; an unregistered class
    has no name."""
    from importlib.metadata import EntryPoint

    from rotorlab.blade.uniform import UniformBlade

    reg = _fresh("rotorlab.blades")
    eps = dict(reg._discover())
    eps["uniform"] = EntryPoint("uniform", "rotorlab.blade:UniformBlade", reg.group)
    monkeypatch.setattr(reg, "_entry_points", eps)
    assert UniformBlade.__module__ == "rotorlab.blade.uniform"
    assert reg.name_of(UniformBlade) == "uniform"

    class Unregistered(UniformBlade):
        pass

    assert reg.name_of(Unregistered) is None
