"""Output files written whole or not at all, as the command-line tools write
their drawings: a failed or interrupted write never leaves a truncated file
where a good one was."""

import os
import tempfile
from pathlib import Path


def write_text_atomically(path, text):
    """Writes ``text`` (UTF-8) to a temporary file beside ``path``, then
    renames it onto ``path``. Returns ``path`` as a ``pathlib.Path``."""
    path = Path(path)
    descriptor, temporary = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".tmp")
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8", newline="") as file:
            file.write(text)
        # mkstemp makes the file private (0600); a drawing is a normal file.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return path
