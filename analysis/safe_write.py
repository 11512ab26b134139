"""Atomic replacement of a results file: a temporary in the same directory, fsync, rename."""
from __future__ import annotations

import json
import os
import pathlib
import tempfile


def replace_text(path, text: str) -> None:
    """Writes text to path so that a reader sees the old file or the new one, never half."""
    path = pathlib.Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.tmp.")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def replace_json(path, value) -> None:
    replace_text(path, json.dumps(value, indent=2) + "\n")
