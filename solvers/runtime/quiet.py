"""Silence CasADi's report of a failed evaluation where the caller handles the failure.

CasADi prints every input of a function whose evaluation failed (dozens of lines per failed CVODES call)
through Python's ``sys.stderr`` before raising; where the caller turns that failure into a status (a failed
shooting, a shorter continuation step), those lines are noise on the command line.  The exception itself
passes through unchanged."""

from __future__ import annotations

import contextlib
import io


def failure_dumps_silenced() -> contextlib.AbstractContextManager:
    """A context in which writes to ``sys.stderr`` (CasADi's input dumps among them) are discarded."""
    return contextlib.redirect_stderr(io.StringIO())
