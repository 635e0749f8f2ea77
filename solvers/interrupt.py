"""Stopping promptly: Ctrl-C and SIGTERM must end a run even inside CasADi.

CasADi polls Python's signal handlers while it evaluates and turns a pending KeyboardInterrupt into a
``RuntimeError`` whose message names it.  Code that catches ``RuntimeError`` to fall back to another method (or
records a failed study case) calls ``reraise_interrupt`` first, so an interrupt is never mistaken for a numerical
failure.
"""

from __future__ import annotations

import signal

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


def stop_pool(ex) -> None:
    """Cancel a ProcessPoolExecutor's queued work and end its workers now (a plain shutdown waits for every
    running task)."""
    ex.shutdown(wait=False, cancel_futures=True)
    for proc in list((getattr(ex, "_processes", None) or {}).values()):
        proc.terminate()


def ignore_in_worker() -> None:
    """Pool workers leave interrupts to the parent, which terminates them (no tracebacks from every worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
