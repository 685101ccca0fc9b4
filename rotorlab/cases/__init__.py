"""Case names and case files: the one door from data to objects (a layer above the physics).

A case file has the sections ``[blade]``, ``[aerodynamics]``, ``[rotor]``, ``[damping]``,
``[flight]`` (the :class:`~rotorlab.parameters.RotorCase`), ``[trim]``, ``[model]``,
``[analysis]``, ``[solver]`` (the :class:`~rotorlab.analysis.AnalysisSettings` of
:class:`~rotorlab.analysis.Analysis`) and ``[sweep]`` (the :class:`SweepSpec` of
``rotorlab sweep``).  The keys of each section, their kinds, ranges and defaults are the
fields of the class it builds (declared once, with :func:`rotorlab.option`; see
:mod:`rotorlab.cases._schema`).  Every value is a plain number in the nondimensional form
of ``docs/theory.md`` (lengths / R, frequencies per rev, angles in rad, mass / m0, stiffness
/ (m0 Omega^2 R^4)) or a string with a unit (``"8.2 deg"``, ``"0.27 m"``, ``"425 rpm"``),
which is converted once here (pint, :mod:`rotorlab.units`); a dimensional blade value needs
the blade's reference scales ``radius``, ``rotor_speed`` and ``mass_per_length``.  ``base =
"soft-inplane"`` starts from a shipped case and changes only the keys the file gives.

The shipped case files (``rotorlab/cases/*.toml``) are the only definition of the paper's
cases: :func:`get_case` reads them.  Every door to an analysis goes through
:meth:`CaseFile.analysis` = ``Analysis.from_settings(case, settings)``; the command line
builds its :class:`CaseFile` from ``--case`` and its flags (:meth:`CaseFile.with_values`),
and a Python-built case and settings are written and read back identically
(:func:`case_to_dict`, :func:`settings_to_dict`, :meth:`CaseFile.from_objects`).

Every problem is a :class:`CaseFileError` (an :class:`~rotorlab.errors.InputError`) whose
message starts with the key path (``flight.mu``), says what was found and what is expected;
unknown keys get the close matches ("did you mean 'lock_number'?").  ``docs/workbench.md``
lists every key.

The package, bottom to top (a module imports only those before it; ``tests/test_layers.py``
holds it): ``_values`` (kinds of value, quantities), ``_schema`` (sections from fields),
``_named`` (the shipped files), ``_sweeps`` (flat names, ``[sweep]``), ``_reading`` (data ->
objects), ``_writing`` (objects -> data -> text), ``_changes`` (changed data, the
carry-options rule), ``_casefile`` (:class:`CaseFile` and the doors: :func:`load`,
:func:`loads`, :func:`parse`, :func:`get_case`).

>>> from rotorlab import cases
>>> cf = cases.load("soft-inplane")
>>> cf.case.rotor.lock_number, cf.settings.trim.procedure.name, cf.sweep.parameters["mu"][-1]
(5.5, 'propulsive', 0.4)
>>> cases.loads(cases.dumps(cf.data)).data == cf.data
True
"""

from __future__ import annotations

from rotorlab.cases._casefile import CaseFile, get_case, load, loads, paper_blade, parse
from rotorlab.cases._changes import with_values
from rotorlab.cases._named import available, available_cases, is_case_file, named_text
from rotorlab.cases._schema import SECTIONS
from rotorlab.cases._sweeps import (
    FREQUENCY_PARAMETERS,
    MAX_SWEEP_POINTS,
    SWEEP_KINDS,
    SweepSpec,
    flat_path,
    sweep_parameter_names,
)
from rotorlab.cases._values import FORMAT, CaseFileError
from rotorlab.cases._writing import case_to_dict, dumps, settings_to_dict

__all__ = [
    "FORMAT",
    "FREQUENCY_PARAMETERS",
    "MAX_SWEEP_POINTS",
    "SECTIONS",
    "SWEEP_KINDS",
    "CaseFile",
    "CaseFileError",
    "SweepSpec",
    "available",
    "available_cases",
    "case_to_dict",
    "dumps",
    "flat_path",
    "get_case",
    "is_case_file",
    "load",
    "loads",
    "named_text",
    "paper_blade",
    "parse",
    "settings_to_dict",
    "sweep_parameter_names",
    "with_values",
]
