"""Noticing that a hatch set on disk changed (the preview window's hot reload), by polling.

A signature is the folder's identity and every file's name, size, modification time and inode,
in the folder and its ``mips/`` subfolder. Regenerating a set replaces the folder (a new inode);
saving a level from an editor changes that file's size or time. Polling a few dozen ``stat``
calls twice a second costs nothing, works on every platform and file system, and needs no
dependency.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

Signature = tuple


def folder_signature(folder: str | os.PathLike) -> Signature | None:
    """What changes when anything in a set's folder changes; ``None`` while it cannot be read
    (being replaced, removed, no permission).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> before = folder_signature(d)
    >>> _ = (d / "hatch_0.png").write_bytes(b"x")
    >>> folder_signature(d) != before
    True
    """
    root = Path(folder)
    try:
        st = os.stat(root)
        entries = [(st.st_ino, st.st_dev)]
        for sub in (root, root / "mips"):
            if sub != root and not sub.is_dir():
                continue
            for e in sorted(os.scandir(sub), key=lambda e: e.name):
                if e.is_file(follow_symlinks=True):
                    s = e.stat()
                    entries.append((sub.name if sub != root else "", e.name, s.st_size, s.st_mtime_ns, s.st_ino))
        return tuple(entries)
    except OSError:
        return None


def file_signature(path: str | os.PathLike) -> Signature | None:
    """What changes when a file is saved (its identity, size and time); ``None`` while it cannot be read.

    Editors that save by writing a new file and renaming it over the old one change the inode;
    those that write in place change the size or time.
    """
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_ino, st.st_dev, st.st_size, st.st_mtime_ns)


class ChangeWatcher:
    """Says when a folder (or, with ``signature=file_signature``, a file) has changed and then held
    still for one poll (a writer has finished).

    Call `poll` at a steady interval; it returns ``True`` once per settled change.
    """

    def __init__(self, folder: str | os.PathLike, signature: Callable[[Path], Signature | None] = folder_signature):
        self.folder = Path(folder)
        self.signature = signature
        self.shown = signature(self.folder)
        self._last = self.shown

    def poll(self) -> bool:
        now = self.signature(self.folder)
        settled = now is not None and now == self._last and now != self.shown
        self._last = now
        if settled:
            self.shown = now
        return settled
