"""The cache's folder: private to its user, holding only files whose digest dynsym
recorded (compiled simulations) or that their library checks (pint's unit definitions,
in ``units/``), and never a reason for a run to fail.

The folder is ``$DYNSYM_CACHE``, else ``$XDG_CACHE_HOME/dynsym``, else ``~/.cache/dynsym``,
created with mode 0700. A folder that another user owns or that the group or others may
write is refused (whoever can write it could plant a module a later run imports, or edit
the digests): dynsym then works in a private temporary folder of its own process, removed
at exit, and says so in one line on standard error. It does the same when the folder
cannot be created or written (read-only, a full disk).

Every file kept there (a compiled module, a prepared entry) is written under a temporary
name in the folder and renamed into place, and the SHA-256 of its bytes is recorded in
``NAME.sha256`` beside it, written the same way (writers take turns on ``.lock``, so a
file and its digest always belong together). :func:`read` gives a file's bytes only when
they match the recorded digest: a planted, edited, truncated or partial file is a miss,
which the caller rebuilds. Temporary files and folders are named ``.tmp-PID-...``;
:func:`sweep` removes those of processes that no longer run (a compile that was killed).

Examples
--------
>>> import os, tempfile
>>> os.environ["DYNSYM_CACHE"] = os.path.join(tempfile.mkdtemp(), "cache")
>>> path = folder() / "entry.json"
>>> _ = keep(path, b"{}")
>>> read(path), oct(folder().stat().st_mode & 0o777)
(b'{}', '0o700')
>>> _ = path.write_bytes(b'{"edited": 1}')
>>> read(path) is None
True
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import stat
import sys
from pathlib import Path

#: The suffix of a file's recorded digest.
DIGEST = ".sha256"
#: The prefix of temporary files and folders (followed by the writer's process id).
TEMPORARY = ".tmp-"


def location() -> tuple[Path, str]:
    """The configured folder and what configured it (the variable a user can set)."""
    explicit = os.environ.get("DYNSYM_CACHE")
    if explicit:
        return Path(explicit), "DYNSYM_CACHE"
    base = os.environ.get("XDG_CACHE_HOME")
    if base:
        return Path(base) / "dynsym", "XDG_CACHE_HOME"
    return Path.home() / ".cache" / "dynsym", "the default (set DYNSYM_CACHE)"


def unsafe(path: Path) -> str | None:
    """Why the existing folder ``path`` must not be trusted, or ``None``."""
    status = path.stat()
    if not stat.S_ISDIR(status.st_mode):
        return "it is not a folder"
    if status.st_uid != os.geteuid():
        return f"it belongs to another user (uid {status.st_uid})"
    if status.st_mode & 0o022:
        return f"other users can write it (mode {stat.S_IMODE(status.st_mode):04o})"
    return None


def _refusal(path: Path) -> tuple[str, str] | None:
    """Why the folder ``path`` cannot be used, once created, and how to mend that; or
    ``None``."""
    try:
        path.mkdir(mode=0o700, parents=True, exist_ok=True)
        reason = unsafe(path)
    except OSError as exc:
        return f"it cannot be created ({exc.strerror})", ""
    return None if reason is None else (reason, f"chmod 700 {path}, or ")


def folder() -> Path:
    """The private folder to use: the configured one, or when it cannot be used (see the
    module's description) a private temporary one, with one warning line on stderr."""
    path, variable = location()
    refusal = _refusal(path)
    return path if refusal is None else fallback(path, refusal[0], variable, refusal[1])


def private(name: str) -> Path | None:
    """The folder ``name`` in the configured folder, when that can be used, else ``None``,
    silently: for what is only faster when kept (pint's parsed unit definitions), which a
    run does without rather than warn.

    Examples
    --------
    >>> import os, tempfile
    >>> os.environ["DYNSYM_CACHE"] = os.path.join(tempfile.mkdtemp(), "cache")
    >>> private("units").name, oct(private("units").stat().st_mode & 0o777)
    ('units', '0o700')
    """
    path, _ = location()
    if _refusal(path) is not None or _refusal(path / name) is not None:
        return None
    return path / name


@functools.cache
def fallback(path: Path, reason: str, variable: str, fix: str = "") -> Path:
    """The private temporary folder used instead of ``path`` (``reason`` says why), after
    saying so once on stderr; it is removed when the process ends."""
    import atexit
    import shutil
    import tempfile

    print(f"dynsym: warning: not using the compile cache {path} ({variable}): {reason}; "
          f"compiling in a private temporary folder instead (to keep modules: {fix}set "
          f"DYNSYM_CACHE to a folder of your own)", file=sys.stderr)
    temporary = Path(tempfile.mkdtemp(prefix="dynsym-cache-"))
    atexit.register(shutil.rmtree, temporary, True)
    return temporary


def digest(data: bytes) -> str:
    """The SHA-256 of ``data`` in hexadecimal."""
    return hashlib.sha256(data).hexdigest()


def read(path: Path) -> bytes | None:
    """The bytes of the file ``path``, or ``None`` when it is missing, unreadable or not
    what was recorded in its digest."""
    try:
        data = Path(path).read_bytes()
        recorded = Path(str(path) + DIGEST).read_text(encoding="ascii").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return data if digest(data) == recorded else None


def temporary_name(directory: Path) -> str:
    """A prefix for a temporary file or folder of this process in ``directory``."""
    return str(Path(directory) / f"{TEMPORARY}{os.getpid()}-")


@contextlib.contextmanager
def _turn(directory: Path):
    import fcntl

    with open(Path(directory) / ".lock", "a") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        yield


def _replace_with(path: Path, data: bytes) -> None:
    import tempfile

    handle, temporary = tempfile.mkstemp(prefix=Path(temporary_name(path.parent)).name,
                                         dir=path.parent)
    try:
        with os.fdopen(handle, "wb") as out:
            out.write(data)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def keep(path: Path, data: bytes | None = None, source: Path | None = None) -> Path:
    """Put ``data`` (or the file ``source``, renamed) at ``path`` and record its digest,
    both atomically.

    Raises
    ------
    OSError
        When the folder cannot be written (the caller falls back or does without).
    """
    path = Path(path)
    path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
    recorded = digest(Path(source).read_bytes() if data is None else data)
    with _turn(path.parent):
        if data is None:
            os.replace(source, path)
        else:
            _replace_with(path, data)
        _replace_with(Path(str(path) + DIGEST), recorded.encode("ascii"))
    return path


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def sweep(directory: Path) -> list[Path]:
    """Remove the temporary files and folders that processes no longer running left in
    ``directory`` and its folders (``prepared``); return them."""
    import shutil

    removed = []
    for path in [*Path(directory).glob(TEMPORARY + "*"),
                 *Path(directory).glob(f"*/{TEMPORARY}*")]:
        pid = path.name[len(TEMPORARY):].partition("-")[0]
        if pid.isdigit() and not _running(int(pid)):
            if path.is_dir() and not path.is_symlink():
                shutil.rmtree(path, ignore_errors=True)
            else:
                with contextlib.suppress(OSError):
                    path.unlink()
            removed.append(path)
    return removed
