"""A sweep's tidy table as text without pandas: ``results.csv`` and the sidecar's numbers
exactly as pandas wrote them (issue 15: the sweep's process imports no pandas).

A sweep's process used to import pandas (~0.3 s of CPU, as long as ten of the paper
sweep's 21 points) only to write ``DataFrame.to_csv(index=False)`` and
``DataFrame.to_json(orient="records")``.  This module writes the same text from the rows
(one dict per row, column -> value, a missing key or None or NaN a missing value), and
:mod:`rotorlab.results` builds the DataFrame itself only when it is asked for.  The rules
are pandas' own, each a column's type after :func:`rotorlab.results._types`:

=================  ==========================================================================
``"integer"``      ``Int64``: ``str(int(v))``; missing: empty
``"bool"``         ``boolean``: ``True`` / ``False``; missing: empty
``"text"``         object with ``""`` where missing: ``str(v)``
``"error"``        object, NaN where missing or ``""``: ``str(v)``
``None``           the column pandas infers from the values: all integers (and none missing)
                   ``int64``, ``str(v)``; all real numbers ``float64``, ``repr(float(v))``
                   (numpy's shortest repr, the same text), missing empty; anything else
                   object, ``str(v)``, missing empty
=================  ==========================================================================

and the CSV dialect pandas hands to :mod:`csv` (``,``, ``"`` doubled, minimal quoting, the
line ends ``os.linesep``).  ``tests/workbench/test_table_text.py`` compares the text with
pandas' for random records of every kind (a hypothesis property).

Ground level: the standard library and numpy only.
"""

from __future__ import annotations

import csv
import io
import numbers
import os
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

__all__ = ["column_kind", "csv_text", "json_number", "missing"]


def missing(v: Any) -> bool:
    """Whether a cell is missing: None, NaN (float or numpy) or pandas' NA (whose
    comparison has no truth value)."""
    if v is None:
        return True
    try:
        return bool(v != v)
    except TypeError:  # pandas.NA
        return True


def _integer(v: Any) -> bool:
    return isinstance(v, numbers.Integral) and not isinstance(v, bool | np.bool_)


def _real(v: Any) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, bool | np.bool_)


def column_kind(values: Iterable[Any]) -> str:
    """The dtype pandas infers for a column of these cells: ``"int"`` (all integers, none
    missing), ``"float"`` (all real numbers, some missing or not integers), ``"object"``
    (anything else, or every cell missing)."""
    values = list(values)
    present = [v for v in values if not missing(v)]
    if not present:
        return "object"
    if len(present) == len(values) and all(_integer(v) for v in present):
        return "int"
    return "float" if all(_real(v) for v in present) else "object"


def _text(v: Any) -> str:
    return "" if missing(v) else str(v)


def _formatter(typ: str | None, values: list[Any]) -> Callable[[Any], str]:
    """The text of one cell of a column of type ``typ`` (see the module)."""
    if typ == "integer":
        return lambda v: "" if missing(v) else str(int(v))
    if typ == "bool":
        return lambda v: "" if missing(v) else ("True" if v else "False")
    if typ == "error":
        return lambda v: "" if missing(v) or str(v) == "" else str(v)
    if typ in (None, "text") and column_kind(values) == "float":
        return lambda v: "" if missing(v) else repr(float(v))
    return _text  # text, int64 and object columns


def csv_text(columns: list[str], rows: list[dict[str, Any]], types: dict[str, str]) -> str:
    """``DataFrame(rows, columns=columns).to_csv(index=False)`` after the column types of
    ``types`` (column -> ``"integer"``, ``"bool"``, ``"text"`` or ``"error"``; the other
    columns as pandas infers them), without pandas."""
    fmts = [_formatter(types.get(c), [r.get(c) for r in rows]) for c in columns]
    buf = io.StringIO()
    # pandas' CSV dialect: QUOTE_MINIMAL, '"' doubled, no escape character, os.linesep
    writer = csv.writer(buf, lineterminator=os.linesep)
    writer.writerow(columns)
    writer.writerows([f(r.get(c)) for f, c in zip(fmts, columns, strict=True)] for r in rows)
    return buf.getvalue()


#: pandas' JSON writer (ujson) writes a double in fixed notation with this many decimals
_DECIMALS = 10


def json_number(v: float) -> float | None:
    """``v`` as ``DataFrame.to_json`` wrote it (default ``double_precision=10``) read back
    by :func:`json.loads`: None for NaN and the infinities; ``"%.10g"`` above 1e16 - 1 and
    below 1e-15; else fixed notation rounded to 10 decimals the way pandas' ujson rounds
    (``(v - whole) * 1e10`` truncated, the rest compared with 0.5: a tie rounds up after
    an odd digit or a 0), which is the number the sidecar has always held."""
    v = float(v)
    if v != v or v in (float("inf"), float("-inf")):
        return None
    neg, a = v < 0.0, abs(v)
    if a > 1e16 - 1 or (a != 0.0 and a < 1e-15):
        return float(f"%.{_DECIMALS}g" % v)
    whole = int(a)
    tmp = (a - whole) * 10.0**_DECIMALS
    frac = int(tmp)
    diff = tmp - frac
    if diff > 0.5 or (diff == 0.5 and (frac == 0 or frac & 1)):
        frac += 1
    if frac >= 10**_DECIMALS:
        frac, whole = 0, whole + 1
    return float(f"{'-' if neg else ''}{whole}.{frac:0{_DECIMALS}d}")
