"""Writing a file so that a reader never sees half of it, and a crash never leaves a file half-written.

A write that fails (a full disk, `File too large`) is one line naming the file, and the file is as it was.
The checks below it refuse, before any work, a path that could not be written at all (too long a name, under a
file, a folder where a file goes, no permission).

What a killed run leaves behind is found and removed by the next (`remove_dead_parts`, `remove_stale_temps`):
a recording being written is `<file>.<host>-<pid>.part`, dead when that process no longer runs on this host;
an atomic write's temp file `.<file>.<random>.tmp` lives for milliseconds, dead when older than `STALE_TMP_S`
(a concurrent writer's fresh one is left alone). A run that ends normally, fails or is stopped with Ctrl-C
removes its own partial files.
"""

from __future__ import annotations

import contextlib
import os
import re
import socket
import tempfile
import time
from pathlib import Path
from typing import IO, Callable

from blendbench.errors import BlendbenchError

TEMP_ROOM = len("..XXXXXXXX.tmp")  # what atomic_write's temp file adds to a name: `.<name>.<mkstemp's 8 characters>.tmp`
ROOM_BESIDE = 64  # bytes of path a writer may add beside a file: its temp file, a lock, a folder of records


def current_umask() -> int:
    """The process's umask (read by setting it and putting it back: os has no getter)."""
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _fsync_folder(folder: Path) -> None:
    """Make a rename in `folder` durable (a no-op where folders cannot be opened, as on Windows)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def atomic_write(path: str | os.PathLike, write: Callable[[IO], None], mode: str = "wb") -> None:
    """Create or replace `path` with what `write(file)` writes, all or nothing.

    The data goes to a temporary file in the same folder (made if missing); it is
    flushed and fsynced, given the mode a plain `open` would give it (0o666 less
    the umask), then replaces `path` in one `os.replace`, and the folder is fsynced
    so the rename survives a crash. On any error the temporary file is removed; an
    OSError becomes a one-line BlendbenchError naming `path`.
    """
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as err:
        raise _unwritten(path, err) from None
    try:
        os.chmod(tmp, 0o666 & ~current_umask())  # mkstemp makes it private (0600)
        with os.fdopen(fd, mode, **({"newline": ""} if "b" not in mode else {})) as file:
            write(file)
            file.flush()
            os.fsync(file.fileno())
        os.replace(tmp, path)
        _fsync_folder(path.parent)
    except BaseException as err:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(err, OSError):
            raise _unwritten(path, err) from None
        raise


def _unwritten(path: Path, err: OSError) -> BlendbenchError:
    return BlendbenchError(f"{path} could not be written ({err.strerror or err}): it is as it was before this write")


def check_name_lengths(path: str | os.PathLike, what: str) -> None:
    """Refuse, on one line, a path its file system cannot hold with the files written beside it: a name or the whole too long."""
    path = Path(os.path.abspath(path))
    name_max, path_max = _limits(path)
    for folder in path.parts[1:-1]:
        if len(os.fsencode(folder)) > name_max:
            raise BlendbenchError(f"{what} {path} cannot be written: a folder's name is longer than the {name_max} bytes a name may have here")
    if len(os.fsencode(path.name)) + TEMP_ROOM > name_max:
        raise BlendbenchError(f"{what} {path} cannot be written: its name is longer than the {name_max - TEMP_ROOM} bytes allowed here"
                              f" ({name_max} less {TEMP_ROOM} for its temp file)")
    if len(os.fsencode(str(path))) + ROOM_BESIDE > path_max:
        raise BlendbenchError(f"{what} {path} cannot be written: the path is longer than the {path_max - ROOM_BESIDE} bytes allowed here")


def _limits(path: Path) -> tuple[int, int]:
    """The longest name and path (bytes) of the file system holding `path`'s nearest existing folder (255, 4096 if unknown)."""
    folder = path.parent
    while not os.path.isdir(folder) and folder != folder.parent:
        folder = folder.parent
    try:
        return os.pathconf(folder, "PC_NAME_MAX"), os.pathconf(folder, "PC_PATH_MAX")
    except (OSError, ValueError):
        return 255, 4096


def _nearest_existing(path: Path) -> Path:
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def _check_creatable(path: Path, what: str) -> None:
    """`path` does not exist yet: its nearest existing ancestor must be a folder we may write in."""
    ancestor = _nearest_existing(path.parent)
    if not ancestor.is_dir():
        raise BlendbenchError(f"{what} {path} cannot be written: {ancestor} is a file, not a folder")
    if not os.access(ancestor, os.W_OK | os.X_OK):
        raise BlendbenchError(f"{what} {path} cannot be written: no write permission in {ancestor}")


def check_writable_file(path: str | os.PathLike, what: str) -> None:
    """Refuse, on one line, a file path (`what` names it: 'leaderboard', ...) that cannot be created or replaced."""
    path = Path(os.path.realpath(path))
    if path.is_dir():
        raise BlendbenchError(f"{what} {path} cannot be written: it is a folder, expected a file path")
    if path.exists():
        if not os.access(path.parent, os.W_OK | os.X_OK):
            raise BlendbenchError(f"{what} {path} cannot be replaced: no write permission in {path.parent}")
        return
    _check_creatable(path, what)


def check_writable_folder(path: str | os.PathLike, what: str) -> None:
    """Refuse, on one line, a folder path (`what` names it) that cannot be created or written in."""
    path = Path(os.path.realpath(path))
    if path.exists():
        if not path.is_dir():
            raise BlendbenchError(f"{what} {path} cannot be written: it is a file, expected a folder")
        if not os.access(path, os.W_OK | os.X_OK):
            raise BlendbenchError(f"{what} {path} cannot be written: no write permission")
        return
    _check_creatable(path, what)


STALE_TMP_S = 600.0
PART_RE = re.compile(r"^(?P<name>.+)\.(?P<host>[^.]+)-(?P<pid>\d+)\.part$")


def part_path(path: Path) -> Path:
    """Where this process writes `path` before moving it into place."""
    return path.with_name(f"{path.name}.{_host()}-{os.getpid()}.part")


def remove_dead_parts(folder: Path, recursive: bool = False) -> list[Path]:
    """Remove the `.part` files under `folder` whose writer (on this host) no longer runs; the paths removed."""
    if not folder.is_dir():
        return []
    removed = []
    for part in folder.rglob("*.part") if recursive else folder.glob("*.part"):
        match = PART_RE.match(part.name)
        if match and match["host"] == _host() and not _alive(int(match["pid"])):
            with contextlib.suppress(FileNotFoundError):
                part.unlink()
                removed.append(part)
    return removed


def remove_stale_temps(path: Path) -> list[Path]:
    """Remove the atomic writes' temp files of `path` (`.<name>.*.tmp` beside it) older than `STALE_TMP_S`.

    The name may be a glob pattern: `store / "run-*.parquet"` stands for every run file of a per-episode folder.
    """
    if not path.parent.is_dir():
        return []
    removed = []
    for tmp in path.parent.glob(f".{path.name}.*.tmp"):
        with contextlib.suppress(FileNotFoundError):
            if time.time() - tmp.stat().st_mtime > STALE_TMP_S:
                tmp.unlink()
                removed.append(tmp)
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _host() -> str:
    return socket.gethostname().split(".")[0].replace("-", "_") or "host"
