"""An exclusive lock on a basin store, so that a second run cannot write into it at the same time.

The lock is a file next to the store (``<store>.lock``) holding an ``fcntl.flock`` for the life of
the writing process, and naming that process (pid, host, start time) for the message a second writer
gets. The operating system drops the flock when the process dies, however it dies, so a lock file
left by a killed run is recognised as stale (its pid no longer runs, or nobody holds the flock) and
taken over with a warning.
"""

from __future__ import annotations

import json
import os
import socket
import time
import warnings
from pathlib import Path
from .._validation import ShiprollWarning

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows: pid/host check only
    fcntl = None


def lock_path(store) -> Path:
    """``<store>.lock``, next to the store folder."""
    return Path(str(Path(store)).rstrip("/\\") + ".lock")


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    except (OverflowError, ValueError):
        return False
    return True


def _holder(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return {}


class StoreLock:
    """Exclusive writer lock of one store; ``acquire()`` raises ``ValueError`` naming the holder.

    ``kind`` names the store in messages ("basin store", "seaway store").
    """

    def __init__(self, store, kind="basin store"):
        self.store = Path(store)
        self.kind = str(kind)
        self.path = lock_path(store)
        self._fd = None

    def _refuse(self, holder):
        who = (f"process {holder.get('pid', '?')} on host {holder.get('host', '?')} (since {holder.get('started', '?')})"
               if holder else "another process")
        raise ValueError(f"the {self.kind} {self.store} is in use by {who}; wait until that run ends or choose another "
                         f"store path (if no run uses it, delete {self.path})")

    def acquire(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        me = {"pid": os.getpid(), "host": socket.gethostname(),
              "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
        for _ in range(5):
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            if fcntl is not None:
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except OSError:
                    os.close(fd)
                    self._refuse(_holder(self.path))
            try:
                same = os.fstat(fd).st_ino == os.stat(self.path).st_ino
            except FileNotFoundError:
                same = False
            if not same:          # the file was replaced while we opened it: try again
                os.close(fd)
                continue
            old = _holder(self.path)
            if old and (old.get("pid"), old.get("host")) != (me["pid"], me["host"]):
                if fcntl is None and old.get("host") == me["host"] and _pid_alive(int(old.get("pid", -1))):
                    os.close(fd)
                    self._refuse(old)
                warnings.warn(f"took over the stale lock of the {self.kind} {self.store}, {self.path}, left by process {old.get('pid')} on host "
                              f"{old.get('host')}, which no longer holds it", ShiprollWarning, stacklevel=4)
            os.ftruncate(fd, 0)
            os.write(fd, json.dumps(me).encode())
            os.fsync(fd)
            self._fd = fd
            return
        raise ValueError(f"could not lock the {self.kind} {self.store}: {self.path} keeps being replaced; "
                         "make sure only one run uses this store")

    def release(self) -> None:
        if self._fd is None:
            return
        try:
            os.unlink(self.path)
        except FileNotFoundError:
            pass
        os.close(self._fd)       # closing drops the flock
        self._fd = None

    def __enter__(self):
        self.acquire()
        return self

    def __exit__(self, *exc):
        self.release()
