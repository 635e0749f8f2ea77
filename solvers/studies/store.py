"""Where a study's finished cases live: ``DIR/cases.jsonl``, one line per case, appended and flushed as each
finishes; a torn last line is cut off; ``DIR/.lock`` keeps a second run out of the folder.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import sys
from pathlib import Path

from railhunt.solvers.studies.schema import StudyError


class StudyInterrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM stopped a study; finished cases are stored."""


class CaseStore:
    """``DIR/cases.jsonl`` under an exclusive lock: read finished cases, append one record per line."""
    #: lock files this process holds: a POSIX record lock does not keep out a second store in the same process
    _held: set[str] = set()

    def __init__(self, outdir: Path):
        self.path = outdir / "cases.jsonl"
        key = str((outdir / ".lock").resolve())
        if key in CaseStore._held:
            raise StudyError(f"--out {outdir} is in use by another running study (pid {os.getpid()}); wait for it "
                             f"to finish or choose another --out")
        self._lock = open(outdir / ".lock", "a+")  # noqa: SIM115 - held for the store's lifetime
        self._key = key
        self._lock.seek(0)
        before = self._lock.read().strip()
        try:
            # a POSIX record lock belongs to this process alone: pool workers forked from it do not hold it, so
            # the lock dies with its owner even when workers outlive it (flock's was shared with them)
            fcntl.lockf(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as e:
            if e.errno not in (errno.EACCES, errno.EAGAIN):
                raise
            self._lock.close()
            raise StudyError(f"--out {outdir} is in use by another running study (pid {before or '?'}); wait for "
                             f"it to finish or choose another --out") from None
        if before and before != str(os.getpid()):
            print(f"note: --out {outdir}: the run that held it (pid {before}) is gone; taking it over, its finished "
                  f"cases are kept", file=sys.stderr)
        self._lock.seek(0)
        self._lock.truncate()
        self._lock.write(str(os.getpid()))
        self._lock.flush()
        CaseStore._held.add(key)
        self._repair()

    def _repair(self) -> None:
        """Cut a torn last line (a run killed mid-write), so the next record starts on a line of its own."""
        if not self.path.exists():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            keep = data.rfind(b"\n") + 1
            with open(self.path, "r+b") as fh:
                fh.truncate(keep)

    def finished(self) -> dict[str, dict]:
        done: dict[str, dict] = {}
        if self.path.exists():
            for line in self.path.read_text().splitlines():
                try:
                    rec = json.loads(line)
                except ValueError:
                    continue  # a damaged line: that case is recomputed
                if isinstance(rec, dict) and rec.get("ok") and "key" in rec:
                    done[rec["key"]] = rec
        return done

    def append(self, rec: dict) -> None:
        line = (json.dumps(rec) + "\n").encode()
        fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)

    def close(self) -> None:
        """Release the lock; the pid is cleared, so only a run that died leaves one behind."""
        self._lock.seek(0)
        self._lock.truncate()
        self._lock.flush()
        self._lock.close()
        CaseStore._held.discard(self._key)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
