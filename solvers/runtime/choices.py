"""Checking a string option against its allowed values, one message for every analysis.

The allowed values themselves live beside the code that implements them (``simulate.METHODS``,
``continuation.PARAMETRISATIONS``, ``studies.schema.METHODS`` ...): the checks and the command line's choices read
those tuples, so a value is written once."""

from __future__ import annotations


def one_of(option: str, value, allowed: tuple) -> None:
    """Raise ``ValueError`` naming ``option`` unless ``value`` is one of ``allowed``."""
    if value not in allowed:
        raise ValueError(f"{option} must be one of {', '.join(map(str, allowed))}, not {value!r}")
