"""Matplotlib figures of rotorlab results (matplotlib is imported inside each function).

:func:`save_figure` writes any of them the way a sweep folder is written: atomically (a
full disk or a read-only folder is a :class:`~rotorlab.errors.FolderError` naming the
file, and leaves no partial image).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from rotorlab._folder import write_atomic

__all__ = ["save_figure"]


def save_figure(fig: Any, path: str | os.PathLike, **kwargs: Any) -> Path:
    """Save the matplotlib figure ``fig`` to ``path`` (the format from its extension;
    ``kwargs`` go to ``Figure.savefig``, e.g. ``dpi``) through a temporary file and a
    rename, so that the old file or the whole new one is there, never a partial image.

    Raises
    ------
    FolderError
        The file cannot be written (full disk, read-only file system, permissions).
    """
    path = Path(path)
    fmt = kwargs.pop("format", None) or (path.suffix[1:].lower() or "png")
    write_atomic(path, lambda fh: fig.savefig(fh, format=fmt, **kwargs))
    return path
