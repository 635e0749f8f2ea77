"""Stopping promptly: Ctrl-C and SIGTERM must end a run even inside CasADi.

CasADi polls Python's signal handlers while it evaluates and turns a pending KeyboardInterrupt into a
``RuntimeError`` whose message names it.  Code that catches ``RuntimeError`` to fall back to another method (or
records a failed study case) calls ``reraise_interrupt`` first, so an interrupt is never mistaken for a numerical
failure.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys

_requested = False


def request() -> None:
    global _requested
    _requested = True


def requested() -> bool:
    return _requested


def check() -> None:
    """Raise KeyboardInterrupt if an interrupt was requested: after a buffered CasADi evaluation, which reports
    an interrupt it met only by its return code, if at all."""
    if _requested:
        raise KeyboardInterrupt("interrupted")


def reraise_interrupt(e: BaseException) -> None:
    """Raise KeyboardInterrupt if ``e`` is (or was caused by) an interrupt; otherwise return."""
    if _requested or "KeyboardInterrupt" in str(e) or isinstance(e, KeyboardInterrupt):
        raise KeyboardInterrupt from e


def _on_signal(signum, frame):
    request()
    raise KeyboardInterrupt(signal.Signals(signum).name)


def install_handlers() -> None:
    """SIGINT and SIGTERM both raise KeyboardInterrupt in the main thread (and mark the interrupt)."""
    signal.signal(signal.SIGINT, _on_signal)
    signal.signal(signal.SIGTERM, _on_signal)


def stop_pool(ex, grace_s: float = 1.0) -> None:
    """Cancel a ProcessPoolExecutor's queued work and end its workers now (a plain shutdown waits for every
    running task, and so does the interpreter's exit).  The workers are taken before ``shutdown``, which drops
    the executor's list of them (so terminating after it reached none, and Ctrl-C on a pooled study waited for
    its running cases: 3.6 s on the wheelset's, the length of a case on others); one that is still alive after
    ``grace_s`` s is killed."""
    procs = list((getattr(ex, "_processes", None) or {}).values())
    for proc in procs:
        proc.terminate()
    ex.shutdown(wait=False, cancel_futures=True)
    for proc in procs:
        proc.join(grace_s)
        if proc.is_alive():
            proc.kill()
            proc.join(grace_s)


def _die_with_parent() -> None:
    """Ask Linux to kill this process when its parent dies (prctl PR_SET_PDEATHSIG), so that pool workers do not
    outlive a study killed with SIGKILL; elsewhere a no-op."""
    if not sys.platform.startswith("linux"):
        return
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return


def ignore_in_worker(parent_pid: int | None = None) -> None:
    """Pool workers leave interrupts to the parent, which terminates them (no tracebacks from every worker), and
    die with it.  ``parent_pid``: the parent's pid, to catch a parent that died before the worker started."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _die_with_parent()
    if parent_pid is not None and os.getppid() != parent_pid:
        os._exit(1)
