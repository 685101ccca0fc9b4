"""``rotorlab.configurations`` is a deprecated import path (issue 13, "write no second
version beside it"): each of its names is the object of ``rotorlab.cases`` /
``rotorlab.parameters`` and warns, naming the new import."""

from __future__ import annotations

import importlib

import pytest

import rotorlab.cases
import rotorlab.parameters


@pytest.mark.parametrize(
    "name, module",
    [
        ("get_case", rotorlab.cases),
        ("available_cases", rotorlab.cases),
        ("paper_blade", rotorlab.cases),
        ("RotorCase", rotorlab.parameters),
        ("RotorParameters", rotorlab.parameters),
        ("ModalDamping", rotorlab.parameters),
        ("FlightCondition", rotorlab.parameters),
    ],
)
def test_each_old_name_warns_and_is_the_new_object(name, module):
    old = importlib.import_module("rotorlab.configurations")
    new_import = f"from {module.__name__} import {name}"
    with pytest.warns(DeprecationWarning, match=new_import):
        obj = getattr(old, name)
    assert obj is getattr(module, name)


def test_an_unknown_name_is_an_attribute_error():
    old = importlib.import_module("rotorlab.configurations")
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        old.nothing  # noqa: B018


def test_nothing_is_exported_so_listing_the_module_does_not_warn():
    """``import *``, dir() and the API reference (which reads every public module's
    ``__all__``) take no old name, so they do not warn."""
    old = importlib.import_module("rotorlab.configurations")
    assert old.__all__ == []
    assert not set(old.MOVED) & set(dir(old))
