"""The parsed case file, :class:`CaseFile` (a case, its analysis settings, its sweep), and
the doors to one: :func:`load` (a path or a shipped name), :func:`loads` (text),
:func:`parse` (TOML data), :func:`get_case` (the case alone).

This is the top of :mod:`rotorlab.cases`: it builds on ``_reading`` (data -> objects),
``_writing`` (objects -> data), ``_changes`` (changed data) and ``_named`` (the shipped
files), none of which imports it.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any

import attrs

from rotorlab.cases._changes import with_values
from rotorlab.cases._named import available, is_case_file, named_text
from rotorlab.cases._reading import read, read_named, toml_data
from rotorlab.cases._sweeps import SweepSpec
from rotorlab.cases._values import CaseFileError, _show
from rotorlab.cases._writing import case_to_dict, dumps, settings_to_dict

__all__ = ["CaseFile", "get_case", "load", "loads", "paper_blade", "parse"]


@attrs.frozen(kw_only=True, eq=False)
class CaseFile:
    """A parsed, validated case file: the objects it describes and its data.

    Attributes
    ----------
    name : str
    description : str
    case : RotorCase
        Blade, aerodynamics, rotor parameters, damping and flight condition.
    settings : AnalysisSettings
        How it is analysed (:class:`~rotorlab.analysis.AnalysisSettings`: the trim, the
        model, the solver, k ...).
    sweep : SweepSpec
    data : dict
        The complete, self-contained TOML data (``base`` merged in, paths absolute):
        ``dumps(data)`` is a file that loads to the same case.
    source : str
        Where it came from (file path, shipped name or ``"<string>"``).
    text : str or None
        The file's text as read.
    body : BodyModel or None
        The ``[body]`` section's body (the rotor on its body, issue 16).
    inflow_dynamics : InflowDynamics or None
        The ``[inflow_dynamics]`` section's inflow states.
    """

    name: str
    description: str
    case: Any
    settings: Any
    sweep: SweepSpec
    data: dict
    source: str = "<string>"
    text: str | None = None
    body: Any = None
    inflow_dynamics: Any = None

    @property
    def is_rotor(self) -> bool:
        """Whether the case describes the rotor on its body (a ``[body]`` or an
        ``[inflow_dynamics]`` section): its :meth:`analysis` is then a
        :class:`~rotorlab.analysis.RotorAnalysis`."""
        return self.body is not None or self.inflow_dynamics is not None

    @classmethod
    def from_objects(cls, case: Any, settings: Any = None, *, source: str | None = None):
        """The case file of a case and settings built in Python (default settings when
        None): its data is written from the objects and read back, so ``parse`` of
        ``to_toml()`` gives the same objects."""
        data = case_to_dict(case)
        if settings is not None:
            data.update(settings_to_dict(settings))
        return parse(data, source=source or case.name)

    def analysis(self, **overrides: Any) -> Any:
        """The :class:`~rotorlab.analysis.Analysis` of this case and its settings
        (``overrides``: flat case parameters applied to every run):
        ``Analysis.from_settings(case, settings)``, the door every other one goes through;
        for a rotor case (:attr:`is_rotor`) :meth:`rotor_analysis`."""
        # start-up: rotorlab.analysis (scipy) only when an analysis is asked for: importing
        # rotorlab.cases (every command's first import, `rotorlab case show`) stays light
        from rotorlab.analysis import Analysis

        if self.is_rotor:
            return self.rotor_analysis(**overrides)
        case = self.case.with_overrides(**overrides) if overrides else self.case
        return Analysis.from_settings(case, self.settings)

    def rotor_analysis(self, **overrides: Any) -> Any:
        """The :class:`~rotorlab.analysis.RotorAnalysis` of this case: its ``n_blades``
        blades with its settings, on its ``[body]`` (default a fixed hub), with its
        ``[inflow_dynamics]`` (default none): ``RotorAnalysis.from_settings``."""
        from rotorlab.analysis import RotorAnalysis  # start-up: see analysis()

        case = self.case.with_overrides(**overrides) if overrides else self.case
        return RotorAnalysis.from_settings(
            case, self.settings, body=self.body, inflow_dynamics=self.inflow_dynamics
        )

    def trim(self, **overrides: Any) -> Any:
        """The trim of this case with its settings: ``solve_trim(case, settings.trim)``."""
        from rotorlab.trim import solve_trim  # start-up: see analysis()

        case = self.case.with_overrides(**overrides) if overrides else self.case
        return solve_trim(case, self.settings.trim)

    def modes(self) -> Any:
        """The blade's rotating modes with the settings' mode counts and basis."""
        return self.case.blade.rotating_modes(*self.settings.counts, basis=self.settings.basis)

    def to_toml(self) -> str:
        """The complete case file text (:func:`~rotorlab.cases.dumps` of :attr:`data`)."""
        return dumps(self.data)

    def with_values(self, values: dict[str, Any]) -> CaseFile:
        """This case with flat parameters (``mu``, ``lag_frequency``, ``cd0`` ...) or
        dotted key paths (``trim.procedure``, ``solver.options.steps``) changed, parts
        named in place of the case's by the carry-options rule; validated again."""
        return parse(with_values(self.data, values), source=self.source)


# --------------------------------------------------------------------------------------
# the doors: files, names, data
# --------------------------------------------------------------------------------------
def load(spec: Any) -> CaseFile:
    """Load a case file by path, or a shipped case by name (``"soft-inplane"``).

    Raises
    ------
    CaseFileError
        A missing or unreadable file, a TOML syntax error (with its line), or any invalid
        key or value (with the key path and the expected form).
    """
    if isinstance(spec, CaseFile):
        return spec
    if is_case_file(spec):
        path = Path(spec)
        try:
            st = path.stat()
        except OSError as exc:
            raise CaseFileError(
                f"case file {str(path)!r}: cannot read it ({exc.strerror or exc})", key="case"
            ) from None
        if not path.is_file():
            raise CaseFileError(f"case file {str(path)!r} is not a file", key="case")
        return _load_file(str(path.resolve()), st.st_mtime_ns, st.st_size)
    if isinstance(spec, str):
        return load_named(spec)
    raise CaseFileError(
        f"a case is a shipped case name ({', '.join(available())}) or a .toml path, got "
        f"{_show(spec)}",
        key="case",
    )


@functools.lru_cache(maxsize=32)
def _load_file(path: str, _mtime: int, _size: int) -> CaseFile:
    try:
        raw = Path(path).read_bytes()
    except OSError as exc:
        raise CaseFileError(f"case file {path!r}: cannot read it ({exc})", key="case") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise CaseFileError(
            f"case file {path!r} is not UTF-8 text (byte {exc.start})", key="case"
        ) from None
    return loads(text, source=path, base_dir=str(Path(path).parent))


@functools.lru_cache(maxsize=8)
def load_named(name: str) -> CaseFile:
    """A shipped case (cached: its blade instance, and so its modes, is shared)."""
    text = named_text(name)
    return attrs.evolve(CaseFile(**read_named(name)), text=text)


def loads(text: str, *, source: str = "<string>", base_dir: str | None = None) -> CaseFile:
    """Parse and validate the text of a case file.

    Parameters
    ----------
    text : str
        TOML.
    source : str
        Named in error messages.
    base_dir : str, optional
        Folder relative paths (``blade.file``) are taken from (default: the current one).
    """
    data = toml_data(text, source)
    cf = parse(data, source=source, base_dir=base_dir)
    return attrs.evolve(cf, text=text)


def parse(data: Any, *, source: str = "<string>", base_dir: str | None = None) -> CaseFile:
    """Validate TOML data (a dict, e.g. from :func:`tomllib.loads`) and build the case
    and its settings (:func:`rotorlab.cases._reading.read`).

    Raises
    ------
    CaseFileError
        With the key path of the first problem found.
    """
    return CaseFile(**read(data, source=source, base_dir=base_dir))


def get_case(name: Any, **overrides: Any) -> Any:
    """The :class:`~rotorlab.parameters.RotorCase` of a shipped case by name
    (``"soft-inplane"``, ``"stiff-inplane"``) or of a case file by path, with flat
    parameters overridden (:meth:`~rotorlab.parameters.RotorCase.with_overrides`).

    The shipped case files are the only definition of the paper's cases (section 4.1 of
    the seed paper; ``rotorlab case show NAME`` prints one).  The same blade instance is
    returned for the same blade values, so its cache of rotating modes is shared.

    Raises
    ------
    CaseFileError
        An unknown name (with the close matches) or an invalid file.
    """
    case = load(name).case
    return case.with_overrides(**overrides) if overrides else case


def paper_blade(name: str) -> Any:
    """The paper's uniform blade of the shipped case ``name`` (stiffnesses from the target
    frequencies of section 4.1 with Galerkin over 5 non-rotating modes)."""
    return get_case(name).blade
