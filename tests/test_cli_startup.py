"""Start-up of the ``rotorlab`` command (issue 15: ``rotorlab --help`` under 0.3 s, nothing
heavy imported before it is needed).  Checked by what is imported, not by a timing: the
top-level help lists every sub-command without importing its module (the help lines are
read from the modules' sources), and the text is the one the modules' docstrings give."""

from __future__ import annotations

import importlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from rotorlab.cli.main import SUBCOMMANDS, _docstring, build_parser

HEAVY = ("numpy", "scipy", "pandas", "matplotlib", "pint", "attrs")


def _imported_by(code: str) -> list[str]:
    """The heavy top-level packages a fresh interpreter has imported after ``code``."""
    probe = f"import sys\n{code}\nprint(','.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    out = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True
    ).stdout.strip()
    return [m for m in out.split(",") if m]


def test_top_level_help_imports_nothing_heavy():
    code = (
        "from rotorlab.cli.main import main\n"
        "import contextlib, io\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        "        main(['--help'])\n"
        "    except SystemExit:\n"
        "        pass\n"
    )
    assert _imported_by(code) == []
    assert _imported_by("import rotorlab") == []


def test_rotorlab_option_is_there_on_first_use():
    """``rotorlab.option`` (imported lazily by ``rotorlab/__init__.py``) is the one in
    ``rotorlab._fields``, by attribute and by ``from rotorlab import option``."""
    import rotorlab
    from rotorlab import _fields, option

    assert rotorlab.option is _fields.option is option
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        rotorlab.nothing  # noqa: B018


@pytest.mark.parametrize("module_name", sorted(SUBCOMMANDS.values()))
def test_help_lines_read_from_source_are_the_module_docstrings(module_name):
    assert _docstring(module_name) == importlib.import_module(module_name).__doc__


def test_the_top_level_help_is_the_same_with_every_subcommand_built():
    lazy = build_parser("").format_help()
    assert lazy == build_parser().format_help()
    for name in SUBCOMMANDS:
        assert build_parser(name).format_help() == lazy


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="/proc and POSIX signals")
def test_ctrl_c_ends_the_command_in_one_line():
    """Ctrl-C while a command computes in its own process (here a stability sweep, during
    its start-up or its computation): exit status 130 and one line, no traceback."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "rotorlab.cli.main", "stability", "--mu", "0:0.4:0.01"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    maps = Path(f"/proc/{proc.pid}/maps")
    deadline = time.monotonic() + 60
    while "_multiarray_umath" not in maps.read_text() and time.monotonic() < deadline:
        time.sleep(0.02)  # until the command runs (numpy loaded: inside main())
    proc.send_signal(signal.SIGINT)
    _out, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert err.strip() == "rotorlab: interrupted (stability)", err


def test_ctrl_c_inside_an_exec_string_still_ends_with_130(tmp_path):
    """The rare failure of the test above (status -2 after the one line, seen once under
    load): under ``python -m``, CPython ends the process by SIGINT when a KeyboardInterrupt
    was raised inside an exec'd or eval'd string (e.g. a namedtuple made while numpy
    imports), even though the command handled it.  Made deterministic here: the command's
    body raises the interrupt from ``exec``; the status must still be 130."""
    probe = tmp_path / "probe_ctrl_c.py"
    probe.write_text(
        "import sys\n"
        "import rotorlab.cli.main as m\n"
        "def body(argv, console=False):\n"
        "    exec('raise KeyboardInterrupt')\n"
        "m._main = body\n"
        "sys.argv = ['rotorlab', 'stability']\n"
        "sys.exit(m.main())\n"
    )
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), *sys.path]))
    proc = subprocess.run(
        [sys.executable, "-m", "probe_ctrl_c"], cwd=tmp_path, env=env,
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert proc.returncode == 130, (proc.returncode, proc.stderr)
    assert proc.stderr.strip() == "rotorlab: interrupted (stability)", proc.stderr
